//! The `jetson-ros` target (`targets/jetson-ros/`, the ROS node), as a user builds it for a Jetson.
//!
//! - `examples/jetson-ros-l/` is the crate `tinylidar-compile models/tinylidarnet_l.onnx --target
//!   jetson-ros --out DIR` writes today from the repository's root, up to the source tree's absolute
//!   path (committed as `../..`). The model in it is the int8 L module of `examples/pico-l`, which
//!   tests/pico.rs checks against a fresh compile; here it goes through the real emitter again
//!   instead of a second calibration. Refresh with `TINYLIDAR_BLESS=1 cargo test --test jetson`.
//! - The example cross-builds for aarch64 (`aarch64-unknown-linux-musl`: a static binary that runs
//!   on any JetPack), and `tinylidar-ros replay` under `qemu-aarch64` prints, for every bundled
//!   recorded scan, exactly the command the x86-64 build prints, and both equal what the
//!   workspace's own build of the L int8 module computes on the scans as the compiler preprocesses
//!   them, through the runtime's command mapping with the module's maps. Needs the
//!   `aarch64-unknown-linux-musl` target, `gcc-aarch64-linux-gnu` and `qemu-user` (`.ci/run`
//!   installs them) and the crate's dependencies fetched.

mod ros;

use std::path::Path;
use std::process::Command;

use ros::jetson::{build_example, example_dir, expected_l_commands, files, parse_replay, relocated, root};
use tinylidar_compile::{codegen::Module, emit};

const RECORDING: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/models/data/recorded_scans.mcap");

#[test]
fn examples_jetson_ros_l_is_what_the_compiler_emits_today() {
    let pico_model = root().join("examples/pico-l/src/model");
    let text = std::fs::read_to_string(pico_model.join("model.rs")).expect("examples/pico-l has the L module");
    let module = Module {
        name: "model".into(),
        file: syn::parse_file(&text).expect("the L module parses"),
        text,
        weights: std::fs::read(pico_model.join("model.weights.bin")).expect("its weights"),
    };
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("emitted-jetson-ros-tinylidarnet_l");
    let _ = std::fs::remove_dir_all(&dir);
    let source_tree = root().canonicalize().expect("source tree");
    // The model path as the CLI records it when run from the repository's root.
    let spec = emit::target::TargetSpec { target: "jetson-ros", source_tree: &source_tree, model: Path::new("models/tinylidarnet_l.onnx") };
    emit::target::emit_crate(&spec, &module, &dir).expect("emits");
    let emitted = relocated(files(&dir), source_tree.to_str().expect("UTF-8 path"));

    let example = example_dir();
    if std::env::var_os("TINYLIDAR_BLESS").is_some() {
        let _ = std::fs::remove_dir_all(&example);
        for (name, bytes) in &emitted {
            let path = example.join(name);
            std::fs::create_dir_all(path.parent().expect("parent")).expect("mkdir");
            std::fs::write(path, bytes).expect("write");
        }
    }
    let committed = files(&example);
    let names = |files: &[(String, Vec<u8>)]| files.iter().map(|(n, _)| n.clone()).collect::<Vec<_>>();
    assert_eq!(names(&committed), names(&emitted), "examples/jetson-ros-l has the files --target jetson-ros writes; refresh it with TINYLIDAR_BLESS=1 cargo test --test jetson");
    for ((name, committed), (_, emitted)) in committed.iter().zip(&emitted) {
        assert!(committed == emitted, "examples/jetson-ros-l/{name} differs from what --target jetson-ros writes for models/tinylidarnet_l.onnx today; refresh it with TINYLIDAR_BLESS=1 cargo test --test jetson");
    }
}

#[test]
fn aarch64_build_replays_the_recorded_scans_bit_identical_to_the_host() {
    let expected = expected_l_commands(Path::new(RECORDING));
    let x86 = build_example(None);
    let aarch64 = build_example(Some(ros::jetson::AARCH64));
    let replay = |runner: Option<&str>, binary: &Path| {
        let mut command = match runner {
            Some(runner) => {
                let mut c = Command::new(runner);
                c.arg(binary);
                c
            }
            None => Command::new(binary),
        };
        let output = command.args(["replay", RECORDING]).output().unwrap_or_else(|e| panic!("running {} failed: {e}", runner.unwrap_or("the node")));
        let stdout = String::from_utf8_lossy(&output.stdout).into_owned();
        assert!(output.status.success(), "replay failed:\n{stdout}\n{}", String::from_utf8_lossy(&output.stderr));
        assert!(output.stderr.is_empty(), "no scan is rejected: {}", String::from_utf8_lossy(&output.stderr));
        parse_replay(&stdout)
    };
    let on_x86 = replay(None, &x86);
    let on_aarch64 = replay(Some("qemu-aarch64"), &aarch64);
    assert_eq!(on_x86.len(), expected.len(), "one command per recorded scan on x86-64");
    for (i, (got, want)) in on_x86.iter().zip(&expected).enumerate() {
        assert!(got.bits() == want.bits(), "scan {i}: x86-64 replay {got:?}, host int8 {want:?}");
    }
    assert_eq!(on_aarch64.len(), expected.len(), "one command per recorded scan on aarch64");
    for (i, (got, want)) in on_aarch64.iter().zip(&on_x86).enumerate() {
        assert!(got.bits() == want.bits(), "scan {i}: aarch64 (qemu) {got:?}, x86-64 {want:?}");
    }
}
