//! The runtime configuration, derived at compile time from the generated model's constants (its
//! metadata: the beam layout it was trained on, the clip range, the output maps), so nothing here is
//! repeated by hand.

use tinylidar_runtime::{BeamLayout, CommandConfig, LinearMap};

use crate::model;

/// The model's beams, after any decimation: what the recorded scans are resampled onto.
pub const MODEL_LAYOUT: BeamLayout = BeamLayout::new(model::SCAN_BEAMS, model::SCAN_ANGLE_MIN_RAD, model::SCAN_ANGLE_INCREMENT_RAD);

/// Ranges beyond this are clipped, metres.
pub const RANGE_MAX_M: f32 = model::SCAN_RANGE_MAX_M;

/// Model outputs to steering (rad) and speed (m/s), with the runtime's default limits and watchdog.
pub const COMMANDS: CommandConfig = CommandConfig::new(
    LinearMap::new(model::STEERING_OFFSET_RAD, model::STEERING_SCALE_RAD),
    LinearMap::new(model::SPEED_OFFSET_MPS, model::SPEED_SCALE_MPS),
);

const _: () = assert!(model::INPUT_CHANNELS == 1 && model::SCAN_BEAMS == model::INPUT_LEN, "the model takes one range per beam");
const _: () = assert!(model::OUTPUT_LEN == 2, "the command side maps two outputs: steering and speed");
