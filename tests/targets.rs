//! The `targets/` templates and the `examples/no_std` crate, built and run as a user would.
//!
//! - The `host` template builds as it is in the repository (its committed default model is
//!   `tests/data/models/tiny_cnn.onnx` in int8), and `--target host` emission of TinyLidarNet S (int8)
//!   into a temporary folder builds; both run on the bundled recording, and every printed command
//!   must equal, exactly, what the workspace's own build of the same generated module
//!   (`tinylidar::models::*_int8`) gives on the same scans through the runtime's command mapping.
//! - `examples/no_std` builds for `thumbv6m-none-eabi` (.ci/run installs the target).
//!
//! The crates are built by a cargo subprocess with their own target folder (the running `cargo test`
//! holds the workspace's build lock), shared by all three and kept between runs. Cold, that folder
//! costs a build of the scans reader's dependencies (SQLite, zstd, lz4); warm, a few seconds.

use std::path::{Path, PathBuf};
use std::process::Command;

use tinylidar::models::{tiny_cnn_int8, tinylidarnet_s_int8};
use tinylidar_compile::{check, codegen, emit, import, quantize, Quantization};
use tinylidar_runtime::{CommandConfig, CommandMapper, LinearMap};

const RECORDING: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/models/data/recorded_scans.mcap");

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// The target dir for building the crate at `manifest`: one per crate. The template and an
/// emitted crate both build a binary `tinylidar-host`, and in a shared target dir a fresh (not
/// rebuilt) crate's binary path holds whichever of the two was built last.
fn build_dir(manifest: &Path) -> PathBuf {
    let name = manifest.parent().and_then(|d| d.file_name()).map_or_else(|| "crate".into(), |n| n.to_string_lossy().into_owned());
    Path::new(env!("CARGO_TARGET_TMPDIR")).join("targets-build").join(name)
}

fn cargo(args: &[&str], manifest: &Path) -> std::process::Output {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    Command::new(cargo)
        .args(args)
        .arg("--offline")
        .arg("--manifest-path")
        .arg(manifest)
        // From the crate's folder, as its README says: cargo reads the crate's `.cargo/config.toml`
        // (the host template's `target-cpu=native`) only from there.
        .current_dir(manifest.parent().expect("a manifest has a folder"))
        .env("CARGO_TARGET_DIR", build_dir(manifest))
        .env_remove("RUSTFLAGS")
        .output()
        .expect("cargo runs")
}

/// One command as the host binary prints it: scan index, stamp, steering, speed.
#[derive(Debug, PartialEq)]
struct Line {
    scan: usize,
    time_s: f64,
    steering_rad: f32,
    speed_mps: f32,
}

fn parse(stdout: &str) -> Vec<Line> {
    stdout
        .lines()
        .filter(|l| !l.starts_with('#'))
        .map(|l| {
            let fields: Vec<&str> = l.split_whitespace().collect();
            assert!(fields.len() >= 4, "a command line has four fields: {l}");
            Line {
                scan: fields[0].parse().expect("scan index"),
                time_s: fields[1].parse().expect("time"),
                steering_rad: fields[2].parse().expect("steering"),
                speed_mps: fields[3].parse().expect("speed"),
            }
        })
        .collect()
}

/// What the host binary must print: the workspace's build of the module on the scans as the
/// compiler preprocesses them, outputs through the runtime's command mapping with the module's maps.
fn expected(predict: &dyn Fn(&[f32]) -> [f32; 2], maps: (LinearMap, LinearMap), model: &Path) -> Vec<Line> {
    let recording = tinylidar_scans::open(RECORDING).and_then(|bag| bag.read_scans(None, |_, _| {})).expect("bundled recording");
    let graph = import::import_path(model).expect("bundled model imports");
    let inputs = check::model_inputs(&recording, &graph.metadata).expect("the bundled scans preprocess");
    let mut mapper = CommandMapper::new(CommandConfig::new(maps.0, maps.1)).expect("valid maps");
    let us = |s: &tinylidar_scans::Scan| i128::from(s.stamp.sec) * 1_000_000 + i128::from(s.stamp.nanosec / 1_000);
    let first = us(&recording.scans[0]);
    recording
        .scans
        .iter()
        .zip(&inputs)
        .enumerate()
        .map(|(scan_index, (scan, input))| {
            let now_us = u64::try_from(us(scan) - first).expect("stamps ascend");
            mapper.feed_scan(now_us);
            let [steering, speed] = predict(input);
            let command = mapper.command(steering, speed, now_us).command;
            Line { scan: scan_index, time_s: scan.stamp.as_secs_f64(), steering_rad: command.steering_rad, speed_mps: command.speed_mps }
        })
        .collect()
}

/// Builds the crate at `dir` and runs its binary on the bundled recording.
fn build_and_run(dir: &Path) -> String {
    let manifest = dir.join("Cargo.toml");
    let build = cargo(&["build", "--quiet"], &manifest);
    assert!(build.status.success(), "building {} failed:\n{}", dir.display(), String::from_utf8_lossy(&build.stderr));
    let run = Command::new(build_dir(&manifest).join("debug/tinylidar-host")).arg(RECORDING).output().expect("the host binary runs");
    let stdout = String::from_utf8_lossy(&run.stdout).into_owned();
    assert!(run.status.success(), "{stdout}\n{}", String::from_utf8_lossy(&run.stderr));
    assert!(run.stderr.is_empty(), "no scan is skipped: {}", String::from_utf8_lossy(&run.stderr));
    stdout
}

fn assert_same(printed: &[Line], expected: &[Line], what: &str) {
    assert_eq!(printed.len(), expected.len(), "{what}: one command per scan");
    for (p, e) in printed.iter().zip(expected) {
        assert_eq!(p, e, "{what}: scan {}", e.scan);
    }
    // The model must actually steer: not one constant command over the whole drive.
    assert!(printed.iter().any(|l| l.steering_rad != printed[0].steering_rad), "{what}: steering varies");
}

#[test]
fn host_template_and_emitted_host_crate_print_the_workspace_modules_commands() {
    // The template as it is in the repository, with its default model.
    let template = root().join("targets/host");
    let stdout = build_and_run(&template);
    let tiny = |input: &[f32]| tiny_cnn_int8::predict(input.try_into().expect("INPUT_LEN"), &mut Box::new(tiny_cnn_int8::Scratch::new()));
    let maps = (
        LinearMap::new(tiny_cnn_int8::STEERING_OFFSET_RAD, tiny_cnn_int8::STEERING_SCALE_RAD),
        LinearMap::new(tiny_cnn_int8::SPEED_OFFSET_MPS, tiny_cnn_int8::SPEED_SCALE_MPS),
    );
    assert_same(&parse(&stdout), &expected(&tiny, maps, &root().join("tests/data/models/tiny_cnn.onnx")), "template");

    // Emission: TinyLidarNet S compiled to int8 as the CLI compiles it for `--target host` without
    // --scans (the tiled shape, of the calibration its committed modules were made with), written as
    // a host crate into a fresh folder.
    let model = root().join("models/tinylidarnet_s.onnx");
    let graph = tinylidar_compile::import::import_path(&model).expect("imports");
    let recording = tinylidar_scans::open(RECORDING).and_then(|bag| bag.read_scans(None, |_, _| {})).expect("bundled recording");
    let inputs = check::model_inputs(&recording, &graph.metadata).expect("preprocess");
    let calibrate = Quantization::Calibrate { scans: &inputs, choice: quantize::Choice::Best, source: "bundled recorded scans", progress: &mut |_, _| {} };
    let options = codegen::Options::named("model").with_kernels(codegen::Kernels::for_target("host"));
    let int8 = tinylidar_compile::compile(graph, calibrate, &options).expect("int8");
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("emitted-host-tinylidarnet_s");
    // Emitting twice into the same folder is allowed (it is an emitted crate by then).
    let _ = std::fs::remove_dir_all(&dir);
    let spec = emit::target::TargetSpec { target: "host", source_tree: root(), model: &model };
    emit::target::emit_crate(&spec, &int8.module, &dir).expect("emits");
    let emitted = emit::target::emit_crate(&spec, &int8.module, &dir).expect("emits again into its own crate");
    let manifest = std::fs::read_to_string(&emitted.manifest).expect("manifest");
    assert!(!manifest.contains("\"../"), "path dependencies are absolute:\n{manifest}");
    let stdout = build_and_run(&dir);
    let s = |input: &[f32]| tinylidarnet_s_int8::predict(input.try_into().expect("INPUT_LEN"), &mut Box::new(tinylidarnet_s_int8::Scratch::new()));
    let maps = (
        LinearMap::new(tinylidarnet_s_int8::STEERING_OFFSET_RAD, tinylidarnet_s_int8::STEERING_SCALE_RAD),
        LinearMap::new(tinylidarnet_s_int8::SPEED_OFFSET_MPS, tinylidarnet_s_int8::SPEED_SCALE_MPS),
    );
    assert_same(&parse(&stdout), &expected(&s, maps, &model), "emitted tinylidarnet_s");
}

#[test]
fn no_std_example_builds_for_thumbv6m() {
    let manifest = root().join("examples/no_std/Cargo.toml");
    let build = cargo(&["build", "--quiet", "--release", "--target", "thumbv6m-none-eabi"], &manifest);
    let stderr = String::from_utf8_lossy(&build.stderr);
    assert!(build.status.success(), "examples/no_std failed to build (is the target installed? `rustup target add thumbv6m-none-eabi`):\n{stderr}");
    assert!(!stderr.contains("warning"), "builds without warnings:\n{stderr}");
}
