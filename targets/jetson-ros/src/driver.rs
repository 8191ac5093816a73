//! One scan in, one drive command out: the runtime's preprocessing, the generated model and the
//! runtime's command mapping, with no ROS in sight (both transports and `replay` share it).

use std::time::{Duration, Instant};

use tinylidar_runtime::{clip, interpolate_invalid, resample, BeamLayout, CommandConfig, CommandMapper, CommandOutput, FailSafe, ScanError};

use crate::model;
use crate::msgs::LaserScan;

/// The model's input: its beams after any decimation, one channel.
pub const MODEL_INPUTS: usize = model::INPUT_LEN * model::INPUT_CHANNELS;

/// The layout the model was trained on, after decimation: what every scan is resampled onto.
pub const MODEL_LAYOUT: BeamLayout = BeamLayout::new(model::SCAN_BEAMS, model::SCAN_ANGLE_MIN_RAD, model::SCAN_ANGLE_INCREMENT_RAD);

const _: () = assert!(model::INPUT_CHANNELS == 1 && model::SCAN_BEAMS == model::INPUT_LEN, "the model takes one range per beam");
const _: () = assert!(model::OUTPUT_LEN == 2, "the command side maps two outputs: steering and speed");

/// What the driver made of one scan.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Decision {
    /// The command to publish (neutral if the model's output was not finite).
    pub command: CommandOutput,
    /// The model's raw outputs (steering, speed) before the maps.
    pub outputs: [f32; 2],
    /// Time spent in the model alone.
    pub inference: Duration,
}

/// Why a scan was not used. The scan is dropped; the fail-safe covers a run of them.
#[derive(Debug, Clone, PartialEq)]
pub enum Rejection {
    /// The preprocessing refused it (wrong beam count for its angles, no valid beam, ...).
    Scan(ScanError),
    /// `range_max` is not a finite distance above `range_min`.
    RangeMax { range_min: f32, range_max: f32 },
}

impl std::fmt::Display for Rejection {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Rejection::Scan(error) => write!(f, "{error}"),
            Rejection::RangeMax { range_min, range_max } => {
                write!(f, "the scan's range_max ({range_max} m) is not a distance above its range_min ({range_min} m)")
            }
        }
    }
}

/// The model and its two sides, with buffers reused from scan to scan.
pub struct Driver {
    mapper: CommandMapper,
    /// The model's only RAM besides input and output, reused across scans.
    scratch: Box<model::Scratch>,
    input: Box<[f32; MODEL_INPUTS]>,
    ranges: Vec<f32>,
}

impl Driver {
    pub fn new(commands: CommandConfig) -> Result<Driver, tinylidar_runtime::CommandError> {
        Ok(Driver {
            mapper: CommandMapper::new(commands)?,
            scratch: Box::new(model::Scratch::new()),
            input: Box::new([0.0; MODEL_INPUTS]),
            ranges: Vec::new(),
        })
    }

    /// Runs one scan that arrived at `now_us` (the node's monotonic clock, microseconds).
    ///
    /// The scan's own layout (`angle_min`, `angle_increment`, number of ranges) is resampled onto
    /// the model's, so an 811- or 1080-beam sensor drives a 1081-input model. Finite ranges beyond
    /// the scan's `range_max` count as `range_max` (the sensor saw nothing nearer); ranges at or
    /// below `range_min`, NaN and +-inf are invalid and interpolated from their neighbours, as on
    /// every target (the runtime's rule); everything is clipped at the model's range.
    pub fn decide(&mut self, scan: &LaserScan, now_us: u64) -> Result<Decision, Rejection> {
        self.preprocess(scan)?;
        self.mapper.feed_scan(now_us);
        let started = Instant::now();
        let outputs = model::predict(&self.input, &mut self.scratch);
        let inference = started.elapsed();
        let command = self.mapper.command(outputs[0], outputs[1], now_us);
        Ok(Decision { command, outputs, inference })
    }

    /// `Ok` while the last valid scan is recent enough, else why the car must stop.
    pub fn watchdog(&self, now_us: u64) -> Result<(), FailSafe> {
        self.mapper.watchdog(now_us)
    }

    pub fn commands(&self) -> &CommandConfig {
        self.mapper.config()
    }

    fn preprocess(&mut self, scan: &LaserScan) -> Result<(), Rejection> {
        if !(scan.range_max.is_finite() && scan.range_max > scan.range_min.max(0.0)) {
            return Err(Rejection::RangeMax { range_min: scan.range_min, range_max: scan.range_max });
        }
        self.ranges.clear();
        self.ranges.extend(scan.ranges.iter().map(|&r| if r.is_finite() && r > scan.range_max { scan.range_max } else { r }));
        // A negative range_min would let negative ranges through as valid.
        interpolate_invalid(&mut self.ranges, scan.range_min.max(0.0)).map_err(Rejection::Scan)?;
        clip(&mut self.ranges, model::SCAN_RANGE_MAX_M).map_err(Rejection::Scan)?;
        let sensor = BeamLayout::new(self.ranges.len(), scan.angle_min, scan.angle_increment);
        resample(&self.ranges, &sensor, &mut self.input[..], &MODEL_LAYOUT, model::SCAN_RANGE_MAX_M).map_err(Rejection::Scan)?;
        self.input.iter_mut().for_each(|r| *r *= model::INPUT_SCALE);
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use tinylidar_runtime::{LinearMap, STEERING_LIMIT_RAD};

    fn driver() -> Driver {
        Driver::new(CommandConfig::new(LinearMap::new(0.0, STEERING_LIMIT_RAD), LinearMap::new(4.0, 4.0))).unwrap()
    }

    /// A scan in the model's own layout, every beam at `range_m`.
    fn scan(range_m: f32) -> LaserScan {
        LaserScan {
            angle_min: model::SCAN_ANGLE_MIN_RAD,
            angle_increment: model::SCAN_ANGLE_INCREMENT_RAD,
            range_min: 0.02,
            range_max: 30.0,
            ranges: vec![range_m; model::SCAN_BEAMS],
            ..LaserScan::default()
        }
    }

    #[test]
    fn a_scan_in_the_model_layout_runs_the_model_on_its_ranges() {
        let mut d = driver();
        let decision = d.decide(&scan(2.0), 1_000).unwrap();
        let mut scratch = model::Scratch::new();
        let direct = model::predict(&[2.0 * model::INPUT_SCALE; MODEL_INPUTS], &mut scratch);
        assert_eq!(decision.outputs.map(f32::to_bits), direct.map(f32::to_bits));
        assert_eq!(decision.command.fail_safe, None);
        assert!(d.watchdog(1_000 + 200_000).is_ok());
        assert!(matches!(d.watchdog(1_000 + 200_001), Err(FailSafe::ScanTimeout { .. })));
    }

    #[test]
    fn bad_scans_are_rejected_with_the_reason_and_leave_the_watchdog_alone() {
        let mut d = driver();
        assert!(matches!(d.decide(&scan(f32::NAN), 0), Err(Rejection::Scan(ScanError::NoValidBeam { .. }))));
        let mut absurd = scan(2.0);
        absurd.angle_increment = 0.0;
        assert!(matches!(d.decide(&absurd, 0), Err(Rejection::Scan(_))));
        absurd.angle_increment = f32::NAN;
        assert!(matches!(d.decide(&absurd, 0), Err(Rejection::Scan(_))));
        let mut no_max = scan(2.0);
        no_max.range_max = f32::NAN;
        assert!(matches!(d.decide(&no_max, 0), Err(Rejection::RangeMax { .. })));
        assert!(matches!(d.decide(&LaserScan::default(), 0), Err(_)));
        assert_eq!(d.watchdog(0), Err(FailSafe::NoScanYet));
    }

    /// A wall pattern around the car: about 1 to 9 m, 8 waves over the circle (steep enough that a
    /// model beam read one sensor beam off would be 0.1 m or more away).
    fn room(angle_rad: f32) -> f32 {
        5.0 + 4.0 * (8.0 * angle_rad).sin()
    }

    /// The room as seen by a sensor of `beams` beams from the model's first angle, `increment_rad` apart.
    fn sensor_scan(beams: usize, increment_rad: f32) -> LaserScan {
        LaserScan {
            angle_min: model::SCAN_ANGLE_MIN_RAD,
            angle_increment: increment_rad,
            range_min: 0.02,
            range_max: 30.0,
            ranges: (0..beams).map(|i| room(model::SCAN_ANGLE_MIN_RAD + i as f32 * increment_rad)).collect(),
            ..LaserScan::default()
        }
    }

    /// An 811-beam sensor (270 deg in 1/3 deg steps) and a 1080-beam one (the model's layout
    /// without its last beam) both drive the 1081-input model: every model beam gets the room's
    /// range at its own angle (to within 2 mm: linear interpolation between 1/3 deg beams cuts
    /// the curve's peaks by up to 1.1 mm), the beam beyond the 1080-beam sensor's view gets the
    /// model's range limit ("nothing seen"), and the command is the model's on that input.
    #[test]
    fn other_beam_counts_are_resampled_onto_the_models_angles() {
        let field_of_view = (model::SCAN_BEAMS - 1) as f32 * model::SCAN_ANGLE_INCREMENT_RAD;
        let sensors = [("811 beams", 811, field_of_view / 810.0), ("1080 beams", 1080, model::SCAN_ANGLE_INCREMENT_RAD)];
        for (name, beams, increment) in sensors {
            let mut d = driver();
            let decision = d.decide(&sensor_scan(beams, increment), 0).unwrap_or_else(|e| panic!("{name}: {e}"));
            let seen_to = model::SCAN_ANGLE_MIN_RAD + (beams - 1) as f32 * increment;
            for (j, &input) in d.input.iter().enumerate() {
                let angle = model::SCAN_ANGLE_MIN_RAD + j as f32 * model::SCAN_ANGLE_INCREMENT_RAD;
                let range = input / model::INPUT_SCALE;
                let expected = if angle <= seen_to + 1e-4 { room(angle).min(model::SCAN_RANGE_MAX_M) } else { model::SCAN_RANGE_MAX_M };
                assert!((range - expected).abs() < 2e-3, "{name}: model beam {j} at {angle} rad reads {range} m, the room is {expected} m there");
            }
            let mut scratch = model::Scratch::new();
            assert_eq!(decision.outputs.map(f32::to_bits), model::predict(&d.input, &mut scratch).map(f32::to_bits), "{name}");
        }
    }

    #[test]
    fn ranges_beyond_the_sensors_range_max_count_as_range_max() {
        let mut near_sensor = scan(50.0);
        near_sensor.range_max = 6.0;
        let mut six = scan(6.0);
        six.range_max = 6.0;
        let (mut a, mut b) = (driver(), driver());
        assert_eq!(a.decide(&near_sensor, 0).unwrap().outputs, b.decide(&six, 0).unwrap().outputs);
    }
}
