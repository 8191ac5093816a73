//! Snapshots of the generated code (stored in snapshots/; review changes with `cargo insta review`):
//! the full text of the tiny test model, and every bundled model with its weight arrays summarised
//! as length + sha256 so the snapshot stays reviewable. The full text of the bundled models is
//! compiled and run against tract in tract_agreement.rs.

mod common;

use tinylidar_compile::codegen::{Options, WeightText};
use tinylidar_compile::compile_path;

fn settings() -> insta::Settings {
    let mut settings = insta::Settings::clone_current();
    settings.set_snapshot_path("../snapshots");
    settings.set_prepend_module_to_snapshot(true);
    settings
}

fn generated(relative: &str, weights: WeightText) -> String {
    compile_path(&common::repo_path(relative), &Options { weights }).expect("compiles").module.text
}

#[test]
fn tiny_model_full_text() {
    let text = generated("tests/data/models/tiny_cnn.onnx", WeightText::Full);
    settings().bind(|| insta::assert_snapshot!("tiny_cnn", text));
}

#[test]
fn bundled_models_with_summarised_weights() {
    for model in ["tinylidarnet_l", "tinylidarnet_m", "tinylidarnet_s", "mlp256_l", "mlp256_m", "mlp256_s", "tinylidarnet_l_torch"] {
        let text = generated(&format!("models/{model}.onnx"), WeightText::Summarised);
        assert!(text.contains("elided_weights!"), "{model}: weights are summarised");
        settings().bind(|| insta::assert_snapshot!(model, text));
    }
}

/// The int8 module, calibrated on the bundled recorded scans with the default method choice (as
/// build.rs and the CLI do).
fn generated_int8(relative: &str, weights: WeightText) -> String {
    use tinylidar_compile::quantize::Choice;
    let path = common::repo_path(relative);
    let graph = tinylidar_compile::import::import_path(&path).expect("imports");
    let scans = common::scans_for_model(&path);
    tinylidar_compile::compile_int8(&graph, &scans, Choice::Best, "bundled recorded scans", &Options { weights }, &mut |_, _| {})
        .expect("compiles to int8")
        .module
        .text
}

#[test]
fn tiny_model_int8_full_text() {
    let text = generated_int8("tests/data/models/tiny_cnn.onnx", WeightText::Full);
    settings().bind(|| insta::assert_snapshot!("tiny_cnn_int8", text));
}

#[test]
fn bundled_models_int8_with_summarised_weights() {
    for model in ["tinylidarnet_l", "tinylidarnet_m", "tinylidarnet_s", "mlp256_l", "mlp256_m", "mlp256_s"] {
        let text = generated_int8(&format!("models/{model}.onnx"), WeightText::Summarised);
        assert!(text.contains("elided_weights!"), "{model}: weights are summarised");
        assert!(!text.contains("f32; ROW") && text.contains("dot_i8"), "{model}: integer layers");
        settings().bind(|| insta::assert_snapshot!(format!("{model}_int8"), text));
    }
}

/// A pre-quantized fixture compiled with its own scales, once per TFLite runtime it reproduces (the
/// LiteRT one differs in its Dense requantization, `requantize_f64`).
#[test]
fn prequantized_fixtures_with_summarised_weights() {
    use tinylidar_compile::quantize::from_file::Runtime;
    for model in ["tinylidarnet_s", "mlp256_s"] {
        let path = common::repo_path(&format!("models/quantized/{model}_int8_qdq.onnx"));
        let imported = tinylidar_compile::import::import(&path).expect("imports");
        let file = imported.quantization.as_ref().expect("a QDQ file");
        for (runtime, tag) in [(Runtime::LiteRtReference, "litert"), (Runtime::TfliteMicro, "tflm")] {
            let text = tinylidar_compile::compile_prequantized(&imported.graph, file, runtime, &Options { weights: WeightText::Summarised })
                .expect("compiles")
                .module
                .text;
            assert_eq!(text.contains("fn requantize_f64"), runtime == Runtime::LiteRtReference, "{model} {tag}");
            settings().bind(|| insta::assert_snapshot!(format!("{model}_int8_qdq_{tag}"), text));
        }
    }
}
