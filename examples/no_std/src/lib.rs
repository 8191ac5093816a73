//! A generated model in a `no_std` crate, with the shared runtime around it: what firmware runs once
//! per LiDAR scan, without the board support (the UART that delivers the ranges, the PWM that drives
//! servo and ESC).
//!
//! `src/model/model.rs` is `tinylidar-compile tests/data/models/tiny_cnn.onnx -o model.rs` as it is
//! (a 16-beam toy model, so the file stays small); put any generated module there. Its constants
//! configure the runtime at compile time: the beam layout the model was trained on, its clip range,
//! its output maps. Build it for the RP2040's Cortex-M0+:
//!
//! ```text
//! cargo build --release --target thumbv6m-none-eabi --manifest-path examples/no_std/Cargo.toml
//! ```
#![no_std]
#![forbid(unsafe_code)]

#[path = "model/model.rs"]
pub mod model;

use tinylidar_runtime::{BeamLayout, Command, CommandConfig, CommandError, CommandMapper, LinearMap, ScanConfig, ScanError, ScanPipeline};

/// The sensor: a Hokuyo UST-10LX (1081 beams, -135 to +135 degrees).
pub const SENSOR: BeamLayout = BeamLayout::HOKUYO_UST10LX;
/// Beams per sensor scan.
pub const SENSOR_BEAMS: usize = 1081;
/// Scans in the temporal median, as on the car.
pub const MEDIAN_K: usize = 5;

/// The model's own beams (after any decimation) are what the sensor's scan is resampled onto.
const SCAN: ScanConfig =
    ScanConfig::new().with_model_layout(BeamLayout::new(model::SCAN_BEAMS, model::SCAN_ANGLE_MIN_RAD, model::SCAN_ANGLE_INCREMENT_RAD)).with_range_max_m(model::SCAN_RANGE_MAX_M);
const COMMANDS: CommandConfig = CommandConfig::new(
    LinearMap::new(model::STEERING_OFFSET_RAD, model::STEERING_SCALE_RAD),
    LinearMap::new(model::SPEED_OFFSET_MPS, model::SPEED_SCALE_MPS),
);
const _: () = assert!(model::INPUT_CHANNELS == 1 && model::OUTPUT_LEN == 2);

/// Why the driver could not start: the model's metadata gives an unusable configuration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SetupError {
    /// The scan side (layout, ranges).
    Scan(ScanError),
    /// The command side (output maps, limits).
    Command(CommandError),
}

/// Scan in, command out. About 26 KB (the median's history): keep it in a `static` cell on a
/// microcontroller rather than on the stack.
pub struct Driver {
    pipeline: ScanPipeline<SENSOR_BEAMS, { model::INPUT_LEN }, MEDIAN_K>,
    commands: CommandMapper,
    scratch: model::Scratch,
    input: [f32; model::INPUT_LEN],
    last_output: [f32; model::OUTPUT_LEN],
}

impl Driver {
    /// A driver that has seen no scan yet (it commands the fail-safe until the first one).
    pub fn new() -> Result<Self, SetupError> {
        Ok(Driver {
            pipeline: ScanPipeline::new(SCAN).map_err(SetupError::Scan)?,
            commands: CommandMapper::new(COMMANDS).map_err(SetupError::Command)?,
            scratch: model::Scratch::new(),
            input: [0.0; model::INPUT_LEN],
            last_output: [0.0; model::OUTPUT_LEN],
        })
    }

    /// One sensor scan, stamped with a monotonic clock in microseconds, to the command to send.
    /// A scan the preprocessing rejects (no valid beam) is skipped; the watchdog turns the command
    /// neutral if no valid scan arrives within its timeout.
    pub fn step(&mut self, ranges: &[f32; SENSOR_BEAMS], now_us: u64) -> Command {
        if self.pipeline.process(ranges, &SENSOR, &mut self.input).is_ok() {
            self.input.iter_mut().for_each(|r| *r *= model::INPUT_SCALE);
            self.last_output = model::predict(&self.input, &mut self.scratch);
            self.commands.feed_scan(now_us);
        }
        let [steering, speed] = self.last_output;
        self.commands.command(steering, speed, now_us).command
    }
}
