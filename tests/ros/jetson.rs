//! Building `examples/jetson-ros-l` (the ROS node with TinyLidarNet L in int8), and reading the
//! commands `tinylidar-ros replay` prints (what they must be: [`super::node::expected`]).

use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::Mutex;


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

/// What the node must command for each bundled recorded scan, indexed as `tinylidar-ros replay`
/// prints them: [`super::node::expected`] for the L example.
pub fn expected_l_commands() -> Vec<Drive> {
    super::node::expected(&super::node::l_example(), &super::node::recording())
        .iter()
        .enumerate()
        .map(|(scan, e)| Drive { scan, steering_rad: e.steering_rad, speed_mps: e.speed_mps })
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
