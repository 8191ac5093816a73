//! The `jetson-ros` target (`targets/jetson-ros/`, the ROS node), as a user builds it for a Jetson.
//!
//! - `examples/jetson-ros-l/` is the crate `tinylidar-compile models/tinylidarnet_l.onnx --target
//!   jetson-ros --out DIR` writes today from the repository's root, up to the source tree's absolute
//!   path (committed as `../..`). The model in it is the committed tiled L int8 module
//!   (`models/generated/modules/tinylidarnet_l_int8_tiled.rs`: `--target jetson-ros` gives the
//!   tiled shape), which compiler/tests/generated_modules.rs checks against a fresh compile; here it
//!   goes through the real emitter again instead of a second calibration. Refresh with
//!   `TINYLIDAR_BLESS=1 cargo test --test jetson`.
//! - The node crate's own unit tests pass on the example (with both transports).
//! - The example cross-builds for aarch64 (`aarch64-unknown-linux-musl`: a static binary that runs
//!   on any JetPack), and `tinylidar-ros replay` under `qemu-aarch64` prints, for every bundled
//!   recorded scan, exactly the command the x86-64 build prints, and both equal what the
//!   workspace's own build of the L int8 module computes on the scans as the compiler preprocesses
//!   them, through the runtime's command mapping with the module's maps. Needs the
//!   `aarch64-unknown-linux-musl` target, `gcc-aarch64-linux-gnu` and `qemu-user` (`.ci/run`
//!   installs them) and the crate's dependencies fetched.

mod emitted;
mod ros;

use std::path::Path;
use std::process::Command;

use ros::jetson::{build_example, expected_l_commands, parse_replay};

const RECORDING: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/models/data/recorded_scans.mcap");

#[test]
fn examples_jetson_ros_l_is_what_the_compiler_emits_today() {
    let model = "models/tinylidarnet_l.onnx";
    let emitted = emitted::emit_relocated("jetson-ros", &emitted::l_int8_as_model("tinylidarnet_l_int8_tiled"), model);
    emitted::assert_example_is("jetson-ros-l", &emitted, model, "jetson");
}

#[test]
fn the_node_crates_unit_tests_pass_on_the_example() {
    let stdout = ros::jetson::test_example();
    // `--quiet` prints one line per test binary: the crate has tests, and they ran.
    assert!(stdout.contains("test result: ok") && !stdout.contains(" 0 passed"), "{stdout}");
}

#[test]
fn aarch64_build_replays_the_recorded_scans_bit_identical_to_the_host() {
    let expected = expected_l_commands();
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
