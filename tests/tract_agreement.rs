//! The generated Rust (the committed modules in models/generated, really built and run here) against tract running the
//! ONNX file, on the project's recorded scans (models/data/recorded_scans.mcap). Bound: max |difference| <= 1e-4 on every output.

mod common;

use tinylidar::{models, CompiledModel};
use tinylidar_compile::check::{Agreement, TractReference};
use tinylidar_compile::import::import_path;

const TOLERANCE: f32 = 1e-4;

fn agreement_with_tract(model: &CompiledModel) -> Agreement {
    let graph = import_path(model.onnx.as_ref()).expect("bundled model imports");
    let reference = TractReference::load(model.onnx.as_ref(), &graph.source.input_shape).expect("tract loads the model");
    let mut agreement = Agreement::default();
    for (index, scan) in common::scans_for_model(model.onnx.as_ref()).iter().enumerate() {
        let expected = reference.run(index, scan).expect("tract runs");
        agreement.add(index, &expected, &model.run(scan));
    }
    agreement
}

#[test]
fn every_bundled_model_matches_tract_within_tolerance() {
    let mut failures = Vec::new();
    // The tiled fp32 modules (the host and Jetson loops) too: another summation order.
    for model in models::MODELS.iter().chain(models::TILED_FP32_MODELS) {
        let agreement = agreement_with_tract(model);
        println!("{:<26} {} scans, max |diff| {:?}", model.name, agreement.scans, agreement.max_abs_diff);
        assert_eq!(agreement.scans, common::RECORDED_SCANS, "{}: every committed scan was compared", model.name);
        assert_eq!(agreement.max_abs_diff.len(), model.output_len);
        if agreement.max() > TOLERANCE {
            failures.push(format!("{}: max |diff| {} on scan {}", model.name, agreement.max(), agreement.worst_scan));
        }
    }
    assert_eq!(models::MODELS.len(), 8, "six paper models, the torch-style L and the tiny test model");
    assert_eq!(models::TILED_FP32_MODELS.len(), 8, "each of them in the tiled shape");
    assert!(failures.is_empty(), "disagreement with tract:\n{}", failures.join("\n"));
}

/// Outputs that are saturated on the recorded scans (agreement on them would be weak evidence).
/// None of the retrained models has one (the first mlp256_m had its speed output stuck near 1);
/// the test checks the list stays true.
const SATURATED_OUTPUTS: &[(&str, usize)] = &[];

/// The outputs vary and are not saturated: a tanh stuck at +-1 would make any implementation "agree".
#[test]
fn outputs_vary_across_scans() {
    for model in models::MODELS {
        let outputs: Vec<Vec<f32>> = common::scans_for_model(model.onnx.as_ref()).iter().map(|s| model.run(s)).collect();
        for output in 0..model.output_len {
            let values: Vec<f32> = outputs.iter().map(|o| o[output]).collect();
            let (lo, hi) = values.iter().fold((f32::MAX, f32::MIN), |(lo, hi), &v| (lo.min(v), hi.max(v)));
            let saturated = hi - lo <= 1e-2 || hi >= 0.999 || lo <= -0.999;
            let listed = SATURATED_OUTPUTS.contains(&(model.name, output));
            assert_eq!(saturated, listed, "{} output {output} ranges {lo}..{hi}", model.name);
        }
    }
}

/// The Keras/tf2onnx export and the PyTorch-style export of the same weights lower to the same IR
/// (the Dense weights after the channels-first Flatten are permuted into our order) and so to code
/// with identical outputs.
#[test]
fn both_exporter_styles_lower_to_the_same_ir() {
    let keras = import_path(&common::repo_path("models/tinylidarnet_l.onnx")).expect("keras model imports");
    let torch = import_path(&common::repo_path("models/tinylidarnet_l_torch.onnx")).expect("torch model imports");
    assert_eq!(keras.input, torch.input);
    assert_eq!(keras.nodes.len(), torch.nodes.len());
    for (k, t) in keras.nodes.iter().zip(&torch.nodes) {
        assert_eq!(k.input, t.input, "{} vs {}", k.name, t.name);
        assert_eq!(k.op, t.op, "layer {} vs {}: same weights, same order", k.name, t.name);
    }
    let keras_module = CompiledModel::named("tinylidarnet_l").expect("compiled");
    let torch_module = CompiledModel::named("tinylidarnet_l_torch").expect("compiled");
    for scan in common::scans_for_model(&common::repo_path("models/tinylidarnet_l.onnx")) {
        assert_eq!(keras_module.run(&scan), torch_module.run(&scan));
    }
}
