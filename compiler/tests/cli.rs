//! The command line, run as a user runs it.

use std::path::Path;
use std::process::Command;

fn compiler() -> Command {
    let mut command = Command::new(env!("CARGO_BIN_EXE_tinylidar-compile"));
    command.current_dir(Path::new(env!("CARGO_MANIFEST_DIR")).join(".."));
    command
}

#[test]
fn compiles_a_model_prints_the_report_and_writes_the_module() {
    let out = Path::new(env!("CARGO_TARGET_TMPDIR")).join("cli_tiny_cnn.rs");
    let json = Path::new(env!("CARGO_TARGET_TMPDIR")).join("cli_tiny_cnn.json");
    let output = compiler()
        .args(["tests/data/models/tiny_cnn.onnx", "-o"])
        .arg(&out)
        .arg("--report-json")
        .arg(&json)
        .output()
        .expect("runs");
    let stdout = String::from_utf8_lossy(&output.stdout);
    assert!(output.status.success(), "{stdout}\n{}", String::from_utf8_lossy(&output.stderr));
    // tiny_cnn: conv 3x(1x3)+3 = 12, conv 2x(3x2)+2 = 14, dense 4x10+4 = 44, dense 2x4+2 = 10 -> 80.
    assert!(stdout.contains("total: 80 params"), "{stdout}");
    assert!(stdout.contains("check: IR vs tract on 400 bundled recorded scans"), "{stdout}");
    let module = std::fs::read_to_string(&out).expect("module written");
    assert!(module.contains("pub fn predict"));
    let report: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&json).expect("json written")).expect("valid JSON");
    assert_eq!(report["params"], 80);
}

#[test]
fn bad_model_exits_with_a_clear_error() {
    let output = compiler().args(["tests/data/models/unsupported_ops.onnx", "--no-check", "-o", "/dev/null"]).output().expect("runs");
    assert_eq!(output.status.code(), Some(1));
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(stderr.starts_with("error: tests/data/models/unsupported_ops.onnx: 2 node(s) cannot be compiled"), "{stderr}");
    assert!(!stderr.contains("panicked"), "{stderr}");
}

#[test]
fn metadata_override_with_a_typo_is_rejected() {
    let output = compiler()
        .args(["tests/data/models/tiny_cnn.onnx", "--no-check", "-o", "/dev/null", "--meta", "tinylidar.output.sped.scale=2"])
        .output()
        .expect("runs");
    assert_eq!(output.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&output.stderr).contains("unknown metadata key `tinylidar.output.sped.scale`"));
}

#[test]
fn scans_subcommand_summarises_a_recording() {
    let output = compiler().args(["scans", "scans/tests/fixtures/ros2_sqlite"]).output().expect("runs");
    let stdout = String::from_utf8_lossy(&output.stdout);
    assert!(output.status.success(), "{stdout}\n{}", String::from_utf8_lossy(&output.stderr));
    assert!(stdout.contains("mean rate"), "{stdout}");
}

#[test]
fn missing_recording_names_the_path() {
    let output = compiler().args(["scans", "no/such/recording.bag"]).output().expect("runs");
    assert_eq!(output.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&output.stderr).contains("no/such/recording.bag"));
}

/// `--scans` reads a ROS 1 bag (written by the rosbags Python package), repairs its NaN/inf/0 ranges,
/// decimates its 1081-beam scans onto the S model's 271 beams and cross-checks against tract.
#[test]
fn cross_checks_on_a_recorded_bag() {
    let output = compiler()
        .args(["models/tinylidarnet_s.onnx", "-o", "/dev/null", "--scans", "scans/tests/fixtures/ros1_multi.bag", "--topic", "/scan"])
        .output()
        .expect("runs");
    let stdout = String::from_utf8_lossy(&output.stdout);
    assert!(output.status.success(), "{stdout}\n{}", String::from_utf8_lossy(&output.stderr));
    assert!(stdout.contains("check: IR vs tract on 20 recorded scans of scans/tests/fixtures/ros1_multi.bag"), "{stdout}");
}

#[test]
fn ambiguous_topic_lists_the_candidates() {
    let output = compiler()
        .args(["models/tinylidarnet_s.onnx", "-o", "/dev/null", "--scans", "scans/tests/fixtures/ros1_multi.bag"])
        .output()
        .expect("runs");
    assert_eq!(output.status.code(), Some(1));
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(stderr.contains("/scan") && stderr.contains("/scan_rear"), "{stderr}");
}

#[test]
fn prequantized_model_compiles_with_its_own_scales_and_is_checked_against_tract() {
    let out = Path::new(env!("CARGO_TARGET_TMPDIR")).join("cli_tinylidarnet_s_qdq.rs");
    let output = compiler().args(["models/quantized/tinylidarnet_s_int8_qdq.onnx", "--runtime", "tflm", "-o"]).arg(&out).output().expect("runs");
    let stdout = String::from_utf8_lossy(&output.stdout);
    assert!(output.status.success(), "{stdout}\n{}", String::from_utf8_lossy(&output.stderr));
    assert!(stdout.contains("is pre-quantized (QDQ): compiled with its own scales") && stdout.contains("TensorFlow Lite Micro"), "{stdout}");
    assert!(!stdout.contains("calibrated with"), "no calibration for a pre-quantized model: {stdout}");
    assert!(stdout.contains("check: int8 vs tract running models/quantized/tinylidarnet_s_int8_qdq.onnx on 400 bundled recorded scans"), "{stdout}");
    let module = std::fs::read_to_string(&out).expect("module written");
    assert!(module.contains("pub fn output_int8") && !module.contains("fn requantize_f64"), "TFLM: gemmlowp everywhere");

    let output = compiler().args(["models/quantized/tinylidarnet_s_int8_qdq.onnx", "--precision", "fp32", "-o", "/dev/null"]).output().expect("runs");
    assert_eq!(output.status.code(), Some(1));
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(stderr.contains("is pre-quantized (QDQ)") && stderr.contains("compile the float model"), "{stderr}");
}
