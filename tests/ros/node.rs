//! The recorded scans and the commands the node must answer them with, stamps included (for the
//! ROS 1 interop test; the build is in [`super::jetson`]).

use tinylidar::models::tinylidarnet_l_int8 as l_int8;
use tinylidar_compile::{check, import};
use tinylidar_runtime::{CommandConfig, CommandMapper, LinearMap};

pub const RECORDING: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/models/data/recorded_scans.mcap");

/// A node crate and the workspace's own build of the model it carries.
pub struct Subject {
    /// The crate, relative to the repository root.
    pub crate_dir: &'static str,
    /// The ONNX model its generated module was compiled from (for the compiler's preprocessing).
    pub onnx: &'static str,
    /// The workspace's build of the same generated module: raw outputs for one model input.
    pub predict: fn(&[f32]) -> [f32; 2],
    /// The module's output maps (steering, speed).
    pub maps: (LinearMap, LinearMap),
}

/// examples/jetson-ros-l: what `--target jetson-ros` writes for TinyLidarNet L (its int8 module).
pub fn l_example() -> Subject {
    Subject {
        crate_dir: "examples/jetson-ros-l",
        onnx: "models/tinylidarnet_l.onnx",
        predict: |input| l_int8::predict(input.try_into().expect("INPUT_LEN"), &mut Box::new(l_int8::Scratch::new())),
        maps: (
            LinearMap::new(l_int8::STEERING_OFFSET_RAD, l_int8::STEERING_SCALE_RAD),
            LinearMap::new(l_int8::SPEED_OFFSET_MPS, l_int8::SPEED_SCALE_MPS),
        ),
    }
}

pub fn recording() -> tinylidar_scans::Recording {
    tinylidar_scans::open(RECORDING).and_then(|bag| bag.read_scans(None, |_, _| {})).expect("bundled recording")
}

/// The command the node must publish for a scan, with the scan's stamp (which it echoes).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Expected {
    pub stamp_sec: i64,
    pub stamp_nanosec: u32,
    pub steering_rad: f32,
    pub speed_mps: f32,
}

/// The host int8 result: every scan of `recording` preprocessed as the compiler preprocesses them
/// for the model, the workspace's build of the module, and the runtime's command mapping with the
/// module's maps and the default limits (the node's defaults).
pub fn expected(subject: &Subject, recording: &tinylidar_scans::Recording) -> Vec<Expected> {
    let graph = import::import_path(&super::jetson::root().join(subject.onnx)).expect("the model imports");
    let inputs = check::model_inputs(recording, &graph.metadata).expect("the recorded scans preprocess");
    let mut mapper = CommandMapper::new(CommandConfig::new(subject.maps.0, subject.maps.1)).expect("valid maps");
    recording
        .scans
        .iter()
        .zip(&inputs)
        .map(|(scan, input)| {
            // Scans arrive well within the watchdog's timeout; time plays no part in the command.
            mapper.feed_scan(0);
            let [steering, speed] = (subject.predict)(input);
            let command = mapper.command(steering, speed, 0).command;
            Expected { stamp_sec: scan.stamp.sec, stamp_nanosec: scan.stamp.nanosec, steering_rad: command.steering_rad, speed_mps: command.speed_mps }
        })
        .collect()
}
