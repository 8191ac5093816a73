//! Building `examples/jetson-ros-l` (the ROS node with TinyLidarNet L in int8) and the commands it
//! must publish: the workspace's own build of the same generated module, on the scans as the
//! compiler preprocesses them, through the runtime's command mapping with the module's maps.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::Mutex;

use tinylidar::models::tinylidarnet_l_int8 as l_int8;
use tinylidar_compile::{check, import};
use tinylidar_runtime::{CommandConfig, CommandMapper, LinearMap};

/// The cross target for a Jetson: static, so it runs on JetPack 5's glibc 2.31 as on newer ones.
pub const AARCH64: &str = "aarch64-unknown-linux-musl";

/// The host build has both transports (ROS 2 by default, ROS 1 by feature), so the ROS 2 and ROS 1
/// tests and the replay share one build. The aarch64 build is the default (ROS 2) node: ROS 1's
/// client links the system OpenSSL, which a cross build does not have (build ROS 1 natively on
/// the Jetson; targets/jetson-ros/README.md).
const HOST_FEATURES: &[&str] = &["--features", "ros1"];

/// Serialises the builds of this test binary: they share a target folder.
static BUILD: Mutex<()> = Mutex::new(());

pub fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

pub fn example_dir() -> PathBuf {
    root().join("examples/jetson-ros-l")
}

/// One target folder for every build of the example (x86-64 and aarch64, by every test binary):
/// cargo runs test binaries one after another, so the second build of the same crate is a no-op.
pub fn build_dir() -> PathBuf {
    Path::new(env!("CARGO_TARGET_TMPDIR")).join("targets-build").join("jetson-ros-l")
}

/// Builds the example in release (for `target`, or the host) and returns the binary's path.
pub fn build_example(target: Option<&str>) -> PathBuf {
    let _lock = BUILD.lock().unwrap_or_else(|e| e.into_inner());
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let mut command = Command::new(cargo);
    command.args(["build", "--release", "--offline", "--quiet"]);
    match target {
        Some(target) => command.args(["--target", target]),
        None => command.args(HOST_FEATURES),
    };
    // From the crate's folder, as its README says: its .cargo/config.toml (the aarch64 linker)
    // applies only there.
    let output = command.current_dir(example_dir()).env("CARGO_TARGET_DIR", build_dir()).env_remove("RUSTFLAGS").output().expect("cargo runs");
    let stderr = String::from_utf8_lossy(&output.stderr);
    let hint = match target {
        Some(AARCH64) => " (needs `rustup target add aarch64-unknown-linux-musl` and gcc-aarch64-linux-gnu; .ci/run installs both)",
        _ => "",
    };
    assert!(output.status.success(), "building examples/jetson-ros-l{} failed{hint}:\n{stderr}", target.map(|t| format!(" for {t}")).unwrap_or_default());
    assert!(!stderr.contains("warning"), "builds without warnings:\n{stderr}");
    match target {
        Some(target) => build_dir().join(target).join("release/tinylidar-ros"),
        None => build_dir().join("release/tinylidar-ros"),
    }
}

/// Runs the node crate's own unit tests (parameters, driver, node loop, stats, the ROS 1 wire
/// format) on the example, in release so they reuse the dependencies of [`build_example`].
pub fn test_example() -> String {
    let _lock = BUILD.lock().unwrap_or_else(|e| e.into_inner());
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let output = Command::new(cargo)
        .args(["test", "--release", "--offline", "--quiet"])
        .args(HOST_FEATURES)
        .current_dir(example_dir())
        .env("CARGO_TARGET_DIR", build_dir())
        .env_remove("RUSTFLAGS")
        .output()
        .expect("cargo runs");
    let stdout = String::from_utf8_lossy(&output.stdout).into_owned();
    assert!(output.status.success(), "the node crate's unit tests failed:\n{stdout}\n{}", String::from_utf8_lossy(&output.stderr));
    stdout
}

/// One drive command: the scan it answers, steering (rad) and speed (m/s).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Drive {
    pub scan: usize,
    pub steering_rad: f32,
    pub speed_mps: f32,
}

impl Drive {
    /// Compared bit for bit: `-0.0` is not `0.0` here.
    pub fn bits(&self) -> (usize, u32, u32) {
        (self.scan, self.steering_rad.to_bits(), self.speed_mps.to_bits())
    }
}

/// What the node must command for each scan of `recording` (the watchdog on the scans' stamps,
/// as `tinylidar-ros replay` runs it).
pub fn expected_l_commands(recording: &Path) -> Vec<Drive> {
    let recording = tinylidar_scans::open(recording).and_then(|bag| bag.read_scans(None, |_, _| {})).expect("bundled recording");
    let graph = import::import_path(&root().join("models/tinylidarnet_l.onnx")).expect("the L model imports");
    let inputs = check::model_inputs(&recording, &graph.metadata).expect("the bundled scans preprocess");
    let maps = CommandConfig::new(
        LinearMap::new(l_int8::STEERING_OFFSET_RAD, l_int8::STEERING_SCALE_RAD),
        LinearMap::new(l_int8::SPEED_OFFSET_MPS, l_int8::SPEED_SCALE_MPS),
    );
    let mut mapper = CommandMapper::new(maps).expect("valid maps");
    let mut scratch = Box::new(l_int8::Scratch::new());
    let us = |s: &tinylidar_scans::Scan| i128::from(s.stamp.sec) * 1_000_000 + i128::from(s.stamp.nanosec / 1_000);
    let first = us(&recording.scans[0]);
    recording
        .scans
        .iter()
        .zip(&inputs)
        .enumerate()
        .map(|(scan, (recorded, input))| {
            let now_us = u64::try_from(us(recorded) - first).expect("stamps ascend");
            mapper.feed_scan(now_us);
            let [steering, speed] = l_int8::predict(input.as_slice().try_into().expect("INPUT_LEN"), &mut scratch);
            let command = mapper.command(steering, speed, now_us).command;
            Drive { scan, steering_rad: command.steering_rad, speed_mps: command.speed_mps }
        })
        .collect()
}

/// `tinylidar-ros replay`'s lines (`scan time_s steering_rad speed_mps`) after its `#` header.
pub fn parse_replay(stdout: &str) -> Vec<Drive> {
    stdout
        .lines()
        .filter(|l| !l.starts_with('#'))
        .map(|line| {
            let fields: Vec<&str> = line.split_whitespace().collect();
            assert!(fields.len() == 4, "a command line has four fields: {line:?}");
            Drive {
                scan: fields[0].parse().expect("scan index"),
                steering_rad: fields[2].parse().expect("steering"),
                speed_mps: fields[3].parse().expect("speed"),
            }
        })
        .collect()
}
