//! Snapshots of the generated code (stored in snapshots/; review changes with `cargo insta review`):
//! the full text of every bundled model's module, fp32 and int8. The weight matrices are not in the
//! text but in the weights file next to it; the text carries that file's length and sha256
//! (`WEIGHTS_LEN`, `WEIGHTS_SHA256`), so a changed weight shows in the snapshot too. The modules
//! themselves are compiled and run against tract in tract_agreement.rs and int8.rs.

mod common;

use tinylidar_compile::codegen::Options;
use tinylidar_compile::{compile, compile_path, Quantization};

fn settings() -> insta::Settings {
    let mut settings = insta::Settings::clone_current();
    settings.set_snapshot_path("../snapshots");
    settings.set_prepend_module_to_snapshot(true);
    settings
}

fn generated(relative: &str) -> String {
    compile_path(&common::repo_path(relative), &Options::default()).expect("compiles").module.text
}

#[test]
fn tiny_model() {
    let text = generated("tests/data/models/tiny_cnn.onnx");
    settings().bind(|| insta::assert_snapshot!("tiny_cnn", text));
}

#[test]
fn bundled_models() {
    for model in ["tinylidarnet_l", "tinylidarnet_m", "tinylidarnet_s", "mlp256_l", "mlp256_m", "mlp256_s", "tinylidarnet_l_torch"] {
        let text = generated(&format!("models/{model}.onnx"));
        assert!(text.contains("include_bytes!") && text.len() < 64 * 1024, "{model}: weights are in the weights file");
        settings().bind(|| insta::assert_snapshot!(model, text));
    }
}

/// The int8 module, calibrated on the bundled recorded scans with the default method choice (as
/// build.rs and the CLI do).
fn generated_int8(relative: &str) -> String {
    use tinylidar_compile::quantize::Choice;
    let path = common::repo_path(relative);
    let graph = tinylidar_compile::import::import_path(&path).expect("imports");
    let scans = common::scans_for_model(&path);
    let quantization = Quantization::Calibrate { scans: &scans, choice: Choice::Best, source: "bundled recorded scans", progress: &mut |_, _| {} };
    compile(graph, quantization, &Options::default()).expect("compiles to int8").module.text
}

#[test]
fn tiny_model_int8() {
    let text = generated_int8("tests/data/models/tiny_cnn.onnx");
    settings().bind(|| insta::assert_snapshot!("tiny_cnn_int8", text));
}

#[test]
fn bundled_models_int8() {
    for model in ["tinylidarnet_l", "tinylidarnet_m", "tinylidarnet_s", "mlp256_l", "mlp256_m", "mlp256_s"] {
        let text = generated_int8(&format!("models/{model}.onnx"));
        assert!(!text.contains("f32_at") && text.contains("dot_i8"), "{model}: integer layers");
        settings().bind(|| insta::assert_snapshot!(format!("{model}_int8"), text));
    }
}

/// A pre-quantized fixture compiled with its own scales, once per TFLite runtime it reproduces (the
/// LiteRT one differs in its Dense requantization, `requantize_f64`).
#[test]
fn prequantized_fixtures() {
    use tinylidar_compile::quantize::from_file::Runtime;
    for model in ["tinylidarnet_s", "mlp256_s"] {
        let path = common::repo_path(&format!("models/quantized/{model}_int8_qdq.onnx"));
        let imported = tinylidar_compile::import::import(&path).expect("imports");
        let file = imported.quantization.as_ref().expect("a QDQ file");
        for (runtime, tag) in [(Runtime::LiteRtReference, "litert"), (Runtime::TfliteMicro, "tflm")] {
            let text = compile(imported.graph.clone(), Quantization::FromFile { file, runtime }, &Options::default()).expect("compiles").module.text;
            assert_eq!(text.contains("fn requantize_f64"), runtime == Runtime::LiteRtReference, "{model} {tag}");
            settings().bind(|| insta::assert_snapshot!(format!("{model}_int8_qdq_{tag}"), text));
        }
    }
}

/// The weights files build.rs wrote next to the modules are the ones the modules were generated
/// with: their sha256 is the header's `WEIGHTS_SHA256` (the length is checked by the compiler).
#[test]
fn weights_files_match_their_modules() {
    use tinylidar::models::{tinylidarnet_l, tinylidarnet_l_int8, tinylidarnet_s_int8_qdq_litert};
    for (file, sha256) in [
        (tinylidarnet_l::WEIGHTS_FILE, tinylidarnet_l::WEIGHTS_SHA256),
        (tinylidarnet_l_int8::WEIGHTS_FILE, tinylidarnet_l_int8::WEIGHTS_SHA256),
        (tinylidarnet_s_int8_qdq_litert::WEIGHTS_FILE, tinylidarnet_s_int8_qdq_litert::WEIGHTS_SHA256),
    ] {
        let path = std::path::Path::new(env!("OUT_DIR")).join(file);
        let bytes = std::fs::read(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        assert_eq!(tinylidar_compile::codegen::helpers::sha256_hex(&bytes), sha256, "{}", path.display());
    }
}

/// Issue 10's size bar for what the compiler writes for TinyLidarNet L (text + weights file): at
/// most 1 MiB in int8 and 2.5 MiB in fp32 (it was 2,725 KiB and 4,607 KiB of text with one literal
/// per line).
#[test]
fn generated_files_of_tinylidarnet_l_are_compact() {
    const MIB: usize = 1024 * 1024;
    let fp32 = compile_path(&common::repo_path("models/tinylidarnet_l.onnx"), &Options::default()).expect("compiles").module;
    let path = common::repo_path("models/tinylidarnet_l.onnx");
    let graph = tinylidar_compile::import::import_path(&path).expect("imports");
    let scans = common::scans_for_model(&path);
    let quantization =
        Quantization::Calibrate { scans: &scans, choice: tinylidar_compile::quantize::Choice::Best, source: "bundled recorded scans", progress: &mut |_, _| {} };
    let int8 = compile(graph, quantization, &Options::default()).expect("compiles to int8").module;
    println!("fp32: {} B text + {} B weights; int8: {} B text + {} B weights", fp32.text.len(), fp32.weights.len(), int8.text.len(), int8.weights.len());
    assert!(fp32.total_bytes() <= 5 * MIB / 2, "fp32: {} B", fp32.total_bytes());
    assert!(int8.total_bytes() <= MIB, "int8: {} B", int8.total_bytes());
}
