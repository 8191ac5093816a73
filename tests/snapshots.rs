//! Snapshots of the generated code of the tiny test model (stored in snapshots/; review changes with
//! `cargo insta review`), in fp32 and int8. The bundled models' generated code is committed in full
//! (models/generated/modules/), compared with the compiler's output by compiler/tests/generated_modules.rs,
//! and run against tract and the references by the other tests.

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

/// The int8 module, calibrated on the bundled recorded scans with the default method choice (as the
/// CLI does, and as the committed modules were made).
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
