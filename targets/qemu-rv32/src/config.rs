//! The runtime configuration, derived at compile time from the generated model's constants (its
//! metadata: the beam layout it was trained on, the clip range, the output maps), so nothing here is
//! repeated by hand.

use tinylidar_runtime::BeamLayout;

use crate::model;

/// The model's beams, after any decimation: what received scans are resampled onto.
pub const MODEL_LAYOUT: BeamLayout = BeamLayout::new(model::SCAN_BEAMS, model::SCAN_ANGLE_MIN_RAD, model::SCAN_ANGLE_INCREMENT_RAD);

/// Ranges beyond this are clipped, metres.
pub const RANGE_MAX_M: f32 = model::SCAN_RANGE_MAX_M;

/// The model's input: one range per beam.
pub const INPUT_VALUES: usize = model::INPUT_LEN * model::INPUT_CHANNELS;

const _: () = assert!(model::INPUT_CHANNELS == 1 && model::SCAN_BEAMS == model::INPUT_LEN, "the model takes one range per beam");
const _: () = assert!(model::OUTPUT_LEN == 2, "the command side maps two outputs: steering and speed");
