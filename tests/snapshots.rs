//! Snapshots of the generated code of the tiny test model (stored in snapshots/; review changes with
//! `cargo insta review`), in fp32 and int8. The bundled models' generated code is committed in full
//! (models/generated/modules/), compared with the compiler's output by
//! compiler/tests/generated_modules.rs, and run against tract and the references by the other tests.

mod common;

use tinylidar_compile::codegen::Options;
use tinylidar_compile::{compile, compile_path, Quantization};

fn settings() -> insta::Settings {
    let mut settings = insta::Settings::clone_current();
    settings.set_snapshot_path("../snapshots");
    settings.set_prepend_module_to_snapshot(true);
    settings
}

#[test]
fn tiny_model() {
    let text = compile_path(&common::repo_path("tests/data/models/tiny_cnn.onnx"), &Options::default()).expect("compiles").module.text;
    settings().bind(|| insta::assert_snapshot!("tiny_cnn", text));
}

/// The int8 module, calibrated on the bundled recorded scans with the default method choice (as the
/// CLI does, and as the committed modules were made).
#[test]
fn tiny_model_int8() {
    use tinylidar_compile::quantize::Choice;
    let path = common::repo_path("tests/data/models/tiny_cnn.onnx");
    let graph = tinylidar_compile::import::import_path(&path).expect("imports");
    let scans = common::scans_for_model(&path);
    let quantization = Quantization::Calibrate { scans: &scans, choice: Choice::Best, source: "bundled recorded scans", progress: &mut |_, _| {} };
    let text = compile(graph, quantization, &Options::default()).expect("compiles to int8").module.text;
    settings().bind(|| insta::assert_snapshot!("tiny_cnn_int8", text));
}

fn committed(file: &str) -> Vec<u8> {
    let path = common::repo_path("models/generated/modules").join(file);
    std::fs::read(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// The committed weights files are the ones the committed modules were generated with: their sha256
/// is the header's `WEIGHTS_SHA256` and their length `WEIGHTS_LEN` (which the module also asserts
/// at compile time).
#[test]
fn weights_files_match_their_modules() {
    use tinylidar::models::{tinylidarnet_l, tinylidarnet_l_int8, tinylidarnet_s_int8_qdq_litert};
    for (file, sha256, len) in [
        (tinylidarnet_l::WEIGHTS_FILE, tinylidarnet_l::WEIGHTS_SHA256, tinylidarnet_l::WEIGHTS_LEN),
        (tinylidarnet_l_int8::WEIGHTS_FILE, tinylidarnet_l_int8::WEIGHTS_SHA256, tinylidarnet_l_int8::WEIGHTS_LEN),
        (tinylidarnet_s_int8_qdq_litert::WEIGHTS_FILE, tinylidarnet_s_int8_qdq_litert::WEIGHTS_SHA256, tinylidarnet_s_int8_qdq_litert::WEIGHTS_LEN),
    ] {
        let bytes = committed(file);
        assert_eq!(bytes.len(), len, "{file}");
        assert_eq!(tinylidar_compile::codegen::helpers::sha256_hex(&bytes), sha256, "{file}");
    }
}

/// Issue 10's size bar for what the compiler writes for TinyLidarNet L (module text + weights file,
/// the committed files, which generated_modules.rs holds equal to the compiler's output): at most
/// 1 MiB in int8 and 2.5 MiB in fp32 (it was 2,725 KiB and 4,607 KiB of text, one literal per line).
#[test]
fn generated_files_of_tinylidarnet_l_are_compact() {
    use tinylidar::models::{tinylidarnet_l, tinylidarnet_l_int8};
    const MIB: usize = 1024 * 1024;
    let fp32 = committed("tinylidarnet_l.rs").len() + committed(tinylidarnet_l::WEIGHTS_FILE).len();
    let int8 = committed("tinylidarnet_l_int8.rs").len() + committed(tinylidarnet_l_int8::WEIGHTS_FILE).len();
    println!("tinylidarnet_l: fp32 {fp32} B, int8 {int8} B (module text + weights file)");
    assert!(fp32 <= 5 * MIB / 2, "fp32: {fp32} B");
    assert!(int8 <= MIB, "int8: {int8} B");
}
