//! The generated int8 modules (compiled by build.rs, really built and run here) against the
//! compiler's reference int8 interpreter, bit for bit, and against tract's fp32 in physical units.

mod common;

use tinylidar::{models, CompiledInt8Model};
use tinylidar_compile::check::TractReference;
use tinylidar_compile::import::import_path;
use tinylidar_compile::quantize::{self, reference, Choice, QGraph};

/// The reference quantization of a bundled model, made the way build.rs makes the module's.
fn reference_graph(model: &CompiledInt8Model, scans: &[Vec<f32>]) -> QGraph {
    let graph = import_path(model.onnx.as_ref()).expect("bundled model imports");
    quantize::calibrate_and_quantize(&graph, scans, Choice::Best, "bundled recorded scans", &mut |_, _| {})
        .expect("bundled model quantizes")
        .graph
}

#[test]
fn generated_int8_is_bit_exact_with_the_reference_interpreter_on_every_recorded_scan() {
    assert_eq!(models::INT8_MODELS.len(), 8, "every bundled model has an int8 module");
    for model in models::INT8_MODELS {
        let scans = common::scans_for_model(model.onnx.as_ref());
        assert_eq!(scans.len(), common::RECORDED_SCANS);
        let graph = reference_graph(model, &scans);
        let mut mismatches = 0;
        let mut float_diff = 0.0f32;
        for (index, scan) in scans.iter().enumerate() {
            let want_input = reference::quantize_input(&graph, scan);
            let got_input: Vec<i8> = scan.iter().map(|&x| (model.quantize_input)(x)).collect();
            assert_eq!(got_input, want_input, "{} scan {index}: input quantization differs", model.name);
            let want = reference::run_quantized(&graph, &want_input);
            let got = model.run_quantized(&got_input);
            if got != want {
                mismatches += 1;
                eprintln!("{} scan {index}: generated {got:?}, reference {want:?}", model.name);
            }
            // The float boundary: same int8 codes, dequantized, then the module's own tanh.
            for (g, w) in model.run(scan).iter().zip(graph.finish(&want)) {
                float_diff = float_diff.max((g - w).abs());
            }
        }
        println!("{:<26} {} scans bit-exact, float outputs within {float_diff:e}", model.name, scans.len() - mismatches);
        assert_eq!(mismatches, 0, "{}: int8 outputs differ from the reference interpreter", model.name);
        assert!(float_diff <= 1e-6, "{}: dequantized outputs differ by {float_diff}", model.name);
    }
}

/// Inputs the recorded scans never contain still quantize identically: out-of-range, negative,
/// huge, infinite, NaN, and values exactly halfway between two codes.
#[test]
fn generated_input_quantization_matches_the_reference_on_edge_values() {
    for model in models::INT8_MODELS {
        let scans = common::scans_for_model(model.onnx.as_ref());
        let graph = reference_graph(model, &scans);
        let s = graph.input.scale;
        let mut values = vec![0.0, -0.0, -1.0, 10.0, 10.5, 1e6, -1e6, 3e9, f32::INFINITY, f32::NEG_INFINITY, f32::NAN, f32::MIN_POSITIVE];
        values.extend((0..=255).map(|k| (k as f32 + 0.5) * s));
        values.extend((0..2000).map(|k| k as f32 * 0.005 - 0.5));
        for v in values {
            assert_eq!((model.quantize_input)(v), graph.input.quantize(v), "{}: quantize({v})", model.name);
        }
    }
}

/// int8 vs tract fp32 on the recorded scans, in physical units from the model's metadata.
#[test]
fn int8_accuracy_against_tract_fp32_in_physical_units() {
    let mut lines = Vec::new();
    for model in models::INT8_MODELS {
        let graph = import_path(model.onnx.as_ref()).expect("bundled model imports");
        let tract = TractReference::load(model.onnx.as_ref(), &graph.source.input_shape).expect("tract loads");
        let maps = [graph.metadata.steering, graph.metadata.speed];
        let mut sum = [0.0f64; 2];
        let mut max = [0.0f64; 2];
        let scans = common::scans_for_model(model.onnx.as_ref());
        for (index, scan) in scans.iter().enumerate() {
            let want = tract.run(index, scan).expect("tract runs");
            let got = model.run(scan);
            for k in 0..2 {
                let err = ((got[k] - want[k]) as f64 * maps[k].scale.value).abs();
                sum[k] += err;
                max[k] = max[k].max(err);
            }
        }
        let n = scans.len() as f64;
        let (steer_mae, steer_max) = ((sum[0] / n).to_degrees(), max[0].to_degrees());
        let (speed_mae, speed_max) = (sum[1] / n, max[1]);
        let line = format!(
            "{:<26} steering MAE {steer_mae:.3} deg, max {steer_max:.3} deg; speed MAE {speed_mae:.4} m/s, max {speed_max:.4} m/s; arena {} B",
            model.name, model.arena_bytes
        );
        println!("{line}");
        lines.push((model.name, steer_mae, steer_max, speed_mae, line));
    }
    // Issue 5's targets, for the TinyLidarNet models.
    let failures: Vec<&String> = lines
        .iter()
        .filter(|(name, ..)| name.starts_with("tinylidarnet"))
        .filter(|(_, mae, max, speed, _)| !(*mae <= 0.5 && *max <= 2.0 && *speed <= 0.05))
        .map(|(.., line)| line)
        .collect();
    assert!(failures.is_empty(), "accuracy targets (steering MAE <= 0.5 deg, max <= 2 deg, speed MAE <= 0.05 m/s) missed:\n{failures:?}");
}

#[test]
fn tinylidarnet_l_int8_arena_fits_in_8_kib() {
    let model = CompiledInt8Model::named("tinylidarnet_l").expect("L is bundled");
    // The quantized scan (1081 B) next to conv1's output (268 x 24 = 6432 B); conv2 runs in place.
    assert_eq!(model.arena_bytes, 1081 + 268 * 24);
    assert!(model.arena_bytes <= 8 * 1024);
}
