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

#[test]
fn target_host_writes_a_complete_crate_and_refuses_a_foreign_folder() {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("cli_target_host");
    let _ = std::fs::remove_dir_all(&dir);
    let output = compiler().args(["tests/data/models/tiny_cnn.onnx", "--no-check", "--target", "host", "--out"]).arg(&dir).output().expect("runs");
    let stdout = String::from_utf8_lossy(&output.stdout);
    assert!(output.status.success(), "{stdout}\n{}", String::from_utf8_lossy(&output.stderr));
    assert!(stdout.contains("wrote the `host` crate to"), "{stdout}");
    let manifest = std::fs::read_to_string(dir.join("Cargo.toml")).expect("Cargo.toml written");
    let runtime = Path::new(env!("CARGO_MANIFEST_DIR")).join("../runtime").canonicalize().expect("runtime");
    assert!(manifest.contains(&format!("path = \"{}\"", runtime.display())), "runtime dependency made absolute:\n{manifest}");
    assert!(!manifest.contains("\"../"), "no relative path left:\n{manifest}");
    for file in ["src/main.rs", "src/config.rs", "Cargo.lock", "tinylidar-target.toml"] {
        assert!(dir.join(file).is_file(), "{file} written");
    }
    let module = std::fs::read_to_string(dir.join("src/model/model.rs")).expect("model written");
    assert!(module.contains("tiny_cnn.onnx compiled to int8"), "the generated module is the model");
    // Named after the file it is written to (model.rs), not after the crate's folder, as the
    // template's committed default model is.
    assert!(dir.join("src/model/model.weights.bin").is_file() && module.contains("include_bytes!(\"model.weights.bin\")"), "weights file model.weights.bin");

    // Emitting again into an emitted crate is fine; into a foreign non-empty folder it is not.
    let again = compiler().args(["tests/data/models/tiny_cnn.onnx", "--no-check", "--precision", "fp32", "--target", "host", "--out"]).arg(&dir).output().expect("runs");
    assert!(again.status.success(), "{}", String::from_utf8_lossy(&again.stderr));
    let replaced = std::fs::read_to_string(dir.join("src/model/model.rs")).expect("model");
    assert!(replaced.contains("fn predict") && !replaced.contains("compiled to int8"), "the fp32 module replaced the int8 one");
    let foreign = dir.join("src");
    let refused = compiler().args(["tests/data/models/tiny_cnn.onnx", "--no-check", "--target", "host", "--out"]).arg(&foreign).output().expect("runs");
    assert_eq!(refused.status.code(), Some(1));
    let stderr = String::from_utf8_lossy(&refused.stderr);
    assert!(stderr.contains("refusing to write into") && stderr.contains("src"), "{stderr}");

    let unknown = compiler().args(["tests/data/models/tiny_cnn.onnx", "--no-check", "--target", "pico9", "--out"]).arg(dir.join("x")).output().expect("runs");
    assert_eq!(unknown.status.code(), Some(1));
    let stderr = String::from_utf8_lossy(&unknown.stderr);
    assert!(stderr.contains("unknown target `pico9`") && stderr.contains("available: ") && stderr.contains("host, jetson-ros, pico"), "{stderr}");
}

/// The template and example crates carry a committed copy of `tiny_cnn.onnx` compiled to int8 so
/// they build as they are; it must be what the compiler writes for them today (for a template, what
/// `--target` writes, which gives `pico` and `qemu-m0` the Cortex-M0 loops). To refresh one after a
/// code generator change: `cargo run -p tinylidar-compile -- tests/data/models/tiny_cnn.onnx
/// --target T --out /tmp/T` and copy `/tmp/T/src/model/` over `targets/T/src/model/`
/// (`-o examples/no_std/src/model/model.rs` for the no_std example).
#[test]
fn committed_default_models_are_current() {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("cli_default_model");
    let _ = std::fs::remove_dir_all(&dir);
    let output = compiler().args(["tests/data/models/tiny_cnn.onnx", "--no-check", "-o"]).arg(dir.join("model.rs")).output().expect("runs");
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    let plain = files(&dir);
    assert!(plain.iter().any(|(name, _)| name == "model.rs"), "model.rs written");
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let committed = |folder: &str| files(&root.join(folder));
    assert!(committed("examples/no_std/src/model") == plain, "examples/no_std/src/model is not what the compiler writes for tests/data/models/tiny_cnn.onnx today; regenerate it (see this test's doc)");
    for target in ["host", "pico", "qemu-m0", "qemu-rv32", "esp32c3", "esp32s3", "jetson-ros"] {
        let out = dir.join(format!("target-{target}"));
        let output = compiler().args(["tests/data/models/tiny_cnn.onnx", "--no-check", "--target", target, "--out"]).arg(&out).output().expect("runs");
        assert!(output.status.success(), "--target {target}: {}", String::from_utf8_lossy(&output.stderr));
        let folder = format!("targets/{target}/src/model");
        assert!(
            committed(&folder) == files(&out.join("src/model")),
            "{folder} is not what `--target {target}` writes for tests/data/models/tiny_cnn.onnx today; regenerate it (see this test's doc)"
        );
    }
}

/// The files of a folder, sorted by name, with their bytes.
fn files(dir: &Path) -> Vec<(String, Vec<u8>)> {
    let mut files: Vec<(String, Vec<u8>)> = std::fs::read_dir(dir)
        .expect("folder exists")
        .map(|e| e.expect("entry"))
        .map(|e| (e.file_name().to_string_lossy().into_owned(), std::fs::read(e.path()).expect("readable")))
        .collect();
    files.sort();
    files
}
