//! The model contract: what a model declares about the scan it takes and the commands its
//! outputs mean, and the sensor the bundled models were trained on. Defined once, here.
//!
//! - The compiler reads the [`key`]s from the ONNX `metadata_props` (written by
//!   `models/train.py`), fills in the [`default`]s, and prints the resolved values as constants
//!   of the generated module (`SCAN_BEAMS`, `SCAN_DECIMATION`, `SCAN_ANGLE_MIN_RAD`,
//!   `SCAN_ANGLE_INCREMENT_RAD`, `SCAN_RANGE_MAX_M`, `INPUT_SCALE`, `STEERING_OFFSET_RAD`,
//!   `STEERING_SCALE_RAD`, `SPEED_OFFSET_MPS`, `SPEED_SCALE_MPS`).
//! - A driver or host tool turns those constants back into a [`ModelContract`] with
//!   [`model_contract!`](crate::model_contract), and configures the scan pipeline and command
//!   mapper from it ([`ModelContract::scan_config`], [`ModelContract::command_config`]).
//! - The simulator models [`HOKUYO_UST10LX`]; [`BeamLayout::HOKUYO_UST10LX`] is its layout.
//!
//! | key | meaning | default when absent |
//! |---|---|---|
//! | `tinylidar.scan.beams` | beams the model takes | the model's input length |
//! | `tinylidar.scan.decimation` | every n-th beam of the 1081-beam Hokuyo scan | [`default::decimation`]: 1081 / 541 / 361 / 271 beams -> 1 / 2 / 3 / 4, else 1 |
//! | `tinylidar.scan.angle_min_rad` | angle of the first beam | -135 deg |
//! | `tinylidar.scan.angle_increment_rad` | angle between model beams | 0.25 deg x decimation |
//! | `tinylidar.scan.range_max_m` | ranges are clipped here | 10 m |
//! | `tinylidar.input.scale` | the network's input is range x scale | 1 |
//! | `tinylidar.output.steering.offset` / `.scale` | steering_rad = offset + scale x output 0 | 0 / 1 ([`default::STEERING`]) |
//! | `tinylidar.output.speed.offset` / `.scale` | speed_mps = offset + scale x output 1 | 0 / 1 ([`default::SPEED`]) |

use crate::command::{CommandConfig, LinearMap};
use crate::layout::BeamLayout;
use crate::pipeline::ScanConfig;

/// The metadata keys (ONNX `metadata_props`).
pub mod key {
    /// Every key of the contract starts with this; other keys under it are rejected by the
    /// compiler (a typo must not silently fall back to a default).
    pub const PREFIX: &str = "tinylidar.";
    /// Beams the model takes (after decimation).
    pub const SCAN_BEAMS: &str = "tinylidar.scan.beams";
    /// The model takes every n-th beam of the full sensor scan.
    pub const SCAN_DECIMATION: &str = "tinylidar.scan.decimation";
    /// Angle of the model's first beam, radians.
    pub const SCAN_ANGLE_MIN_RAD: &str = "tinylidar.scan.angle_min_rad";
    /// Angle between the model's beams, radians.
    pub const SCAN_ANGLE_INCREMENT_RAD: &str = "tinylidar.scan.angle_increment_rad";
    /// Ranges are clipped to this before the model, metres.
    pub const SCAN_RANGE_MAX_M: &str = "tinylidar.scan.range_max_m";
    /// The network's input is range (m) times this.
    pub const INPUT_SCALE: &str = "tinylidar.input.scale";
    /// `steering_rad = offset + scale * output[0]`.
    pub const STEERING_OFFSET: &str = "tinylidar.output.steering.offset";
    /// See [`STEERING_OFFSET`].
    pub const STEERING_SCALE: &str = "tinylidar.output.steering.scale";
    /// `speed_mps = offset + scale * output[1]`.
    pub const SPEED_OFFSET: &str = "tinylidar.output.speed.offset";
    /// See [`SPEED_OFFSET`].
    pub const SPEED_SCALE: &str = "tinylidar.output.speed.scale";
    /// Informational (what the model was trained on): carried to reports, not part of the
    /// contract's values.
    pub const TRAINING_DATA: &str = "tinylidar.training.data";

    /// The keys that set a [`ModelContract`](super::ModelContract) value, in its field order.
    pub const CONTRACT: [&str; 10] = [
        SCAN_BEAMS,
        SCAN_DECIMATION,
        SCAN_ANGLE_MIN_RAD,
        SCAN_ANGLE_INCREMENT_RAD,
        SCAN_RANGE_MAX_M,
        INPUT_SCALE,
        STEERING_OFFSET,
        STEERING_SCALE,
        SPEED_OFFSET,
        SPEED_SCALE,
    ];
    /// Every key a model may carry: [`CONTRACT`] and [`TRAINING_DATA`].
    pub const KNOWN: [&str; 11] = [
        SCAN_BEAMS,
        SCAN_DECIMATION,
        SCAN_ANGLE_MIN_RAD,
        SCAN_ANGLE_INCREMENT_RAD,
        SCAN_RANGE_MAX_M,
        INPUT_SCALE,
        STEERING_OFFSET,
        STEERING_SCALE,
        SPEED_OFFSET,
        SPEED_SCALE,
        TRAINING_DATA,
    ];
}

/// A scanning LiDAR: beam layout, range and scan rate, exact (`f64`; the `f32` views are
/// [`Sensor::layout`] and the [`ModelContract`] fields).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[non_exhaustive]
pub struct Sensor {
    /// Beams per scan.
    pub beams: usize,
    /// Angle of beam 0, radians (ROS `LaserScan` convention: 0 ahead, counter-clockwise positive).
    pub angle_min_rad: f64,
    /// Angle between neighbouring beams, radians.
    pub angle_increment_rad: f64,
    /// Maximum range, metres.
    pub range_max_m: f64,
    /// Scans per second.
    pub scan_hz: f64,
}

/// Degrees to radians in `f64`, as `-135.0 * PI / 180.0` (the order the values were always
/// computed in, so every derived constant keeps its bits).
const fn radians(degrees: f64) -> f64 {
    degrees * core::f64::consts::PI / 180.0
}

/// Hokuyo UST-10LX, the sensor of the F1TENTH car and of the paper's training data: 1081 beams
/// over 270 deg (-135 deg to +135 deg in 0.25 deg steps), 10 m range, 40 Hz.
pub const HOKUYO_UST10LX: Sensor = Sensor {
    beams: 1081,
    angle_min_rad: radians(-135.0),
    angle_increment_rad: radians(0.25),
    range_max_m: 10.0,
    scan_hz: 40.0,
};

impl Sensor {
    /// Field of view from the first to the last beam, radians (`increment * (beams - 1)`).
    pub const fn fov_rad(&self) -> f64 {
        self.angle_increment_rad * self.beams.saturating_sub(1) as f64
    }

    /// The beam layout in `f32`, as the scan pipeline takes it.
    pub const fn layout(&self) -> BeamLayout {
        BeamLayout::new(
            self.beams,
            self.angle_min_rad as f32,
            self.angle_increment_rad as f32,
        )
    }

    /// Beams left after keeping every `decimation`-th beam, first and last kept
    /// (`(beams - 1) / decimation + 1`); `None` unless `decimation` >= 1 divides `beams - 1`.
    pub const fn decimated_beams(&self, decimation: usize) -> Option<usize> {
        let Some(gaps) = self.beams.checked_sub(1) else {
            return None;
        };
        match (gaps.checked_rem(decimation), gaps.checked_div(decimation)) {
            (Some(0), Some(kept)) => Some(kept.saturating_add(1)),
            _ => None,
        }
    }
}

/// The defaults for a model that declares nothing (and only for such a model: the bundled models
/// carry all their keys, see models/README.md).
pub mod default {
    use super::HOKUYO_UST10LX;
    use crate::command::LinearMap;

    /// Largest decimation [`decimation`] infers from a beam count.
    pub const MAX_INFERRED_DECIMATION: usize = 4;

    /// The decimation of the Hokuyo scan that gives `beams`, trying 1 to
    /// [`MAX_INFERRED_DECIMATION`] (1081 -> 1, 541 -> 2, 361 -> 3, 271 -> 4); 1 for any other count.
    pub const fn decimation(beams: usize) -> usize {
        let mut step = 1;
        while step <= MAX_INFERRED_DECIMATION {
            if let Some(kept) = HOKUYO_UST10LX.decimated_beams(step) {
                if kept == beams {
                    return step;
                }
            }
            step = step.saturating_add(1);
        }
        1
    }

    /// Angle of the first beam: the Hokuyo's, radians.
    pub const ANGLE_MIN_RAD: f64 = HOKUYO_UST10LX.angle_min_rad;

    /// Angle between model beams: the Hokuyo's step times the decimation, radians.
    pub const fn angle_increment_rad(decimation: usize) -> f64 {
        HOKUYO_UST10LX.angle_increment_rad * decimation as f64
    }

    /// Clip distance: the Hokuyo's range, metres.
    pub const RANGE_MAX_M: f64 = HOKUYO_UST10LX.range_max_m;

    /// Input scale: ranges in metres go to the network unchanged.
    pub const INPUT_SCALE: f64 = 1.0;

    /// Steering map: the identity, `steering_rad = output[0]` (then clamped by the runtime to
    /// +-0.4189 rad).
    pub const STEERING: LinearMap = LinearMap::new(0.0, 1.0);

    /// Speed map: the identity, `speed_mps = output[1]`.
    ///
    /// Why the identity and not a guess at a training range such as `4 + 4 * output` (tanh onto
    /// 0..8 m/s) or `8 * output` (what models/train.py writes): a default applies only to a
    /// model that says nothing about its outputs, and the identity is the one map that assumes
    /// nothing about how it was trained. It is also the safe failure: a tanh output read as m/s
    /// drives at most 1 m/s, where a wrong guess at a wider range would send the car off at up
    /// to 8 m/s. The compiler warns about every defaulted key, and every model we ship carries
    /// its own map, so the default never decides a bundled model's speed.
    pub const SPEED: LinearMap = LinearMap::new(0.0, 1.0);
}

/// A model's contract: the scan it takes and what its two outputs mean. Every field is what the
/// model declared or the [`default`] for it; the generated module holds the same values as
/// constants (read them back with [`model_contract!`](crate::model_contract)).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[non_exhaustive]
pub struct ModelContract {
    /// Beams the model takes (its input length).
    pub beams: usize,
    /// The model takes every `decimation`-th beam of the full Hokuyo scan.
    pub decimation: usize,
    /// Angle of the model's first beam, radians.
    pub angle_min_rad: f32,
    /// Angle between the model's beams, radians.
    pub angle_increment_rad: f32,
    /// Ranges are clipped to this, metres.
    pub range_max_m: f32,
    /// The network's input is range (m) times this.
    pub input_scale: f32,
    /// `steering_rad = steering.offset + steering.scale * output[0]`.
    pub steering: LinearMap,
    /// `speed_mps = speed.offset + speed.scale * output[1]`.
    pub speed: LinearMap,
}

impl ModelContract {
    /// The contract of a model with `beams` inputs that declares nothing: every [`default`].
    pub const fn defaults_for(beams: usize) -> Self {
        let decimation = default::decimation(beams);
        ModelContract {
            beams,
            decimation,
            angle_min_rad: default::ANGLE_MIN_RAD as f32,
            angle_increment_rad: default::angle_increment_rad(decimation) as f32,
            range_max_m: default::RANGE_MAX_M as f32,
            input_scale: default::INPUT_SCALE as f32,
            steering: default::STEERING,
            speed: default::SPEED,
        }
    }

    /// A contract from every value, in the order of [`key::CONTRACT`] (what
    /// [`model_contract!`](crate::model_contract) calls with a generated module's constants).
    #[allow(clippy::too_many_arguments)]
    pub const fn from_values(
        beams: usize,
        decimation: usize,
        angle_min_rad: f32,
        angle_increment_rad: f32,
        range_max_m: f32,
        input_scale: f32,
        steering: LinearMap,
        speed: LinearMap,
    ) -> Self {
        ModelContract {
            beams,
            decimation,
            angle_min_rad,
            angle_increment_rad,
            range_max_m,
            input_scale,
            steering,
            speed,
        }
    }

    /// The undecimated layout the model's beams are taken from: `(beams - 1) * decimation + 1`
    /// beams from `angle_min_rad` in steps of `angle_increment_rad / decimation` (the Hokuyo's
    /// layout, bit for bit, for the defaults).
    pub fn full_layout(&self) -> BeamLayout {
        let decimation = self.decimation.max(1);
        let beams = self
            .beams
            .saturating_sub(1)
            .saturating_mul(decimation)
            .saturating_add(1);
        BeamLayout::new(
            beams,
            self.angle_min_rad,
            self.angle_increment_rad / decimation as f32,
        )
    }

    /// Scan-pipeline settings for this model: its full layout, clip distance and decimation
    /// (the other settings are the pipeline's defaults; add the sensor's `range_min` etc.).
    pub fn scan_config(&self) -> ScanConfig {
        ScanConfig::new()
            .with_model_layout(self.full_layout())
            .with_range_max_m(self.range_max_m)
            .with_decimation(self.decimation)
    }

    /// Command-mapper settings with this model's two maps and the default limits.
    pub fn command_config(&self) -> CommandConfig {
        CommandConfig::new(self.steering, self.speed)
    }
}

/// The [`ModelContract`] of a generated module, from its constants: `model_contract!(models::tinylidarnet_l)`.
/// `const`, so it can fill a static table.
#[macro_export]
macro_rules! model_contract {
    ($($module:ident)::+) => {
        $crate::contract::ModelContract::from_values(
            $($module)::+::SCAN_BEAMS,
            $($module)::+::SCAN_DECIMATION,
            $($module)::+::SCAN_ANGLE_MIN_RAD,
            $($module)::+::SCAN_ANGLE_INCREMENT_RAD,
            $($module)::+::SCAN_RANGE_MAX_M,
            $($module)::+::INPUT_SCALE,
            $crate::LinearMap::new($($module)::+::STEERING_OFFSET_RAD, $($module)::+::STEERING_SCALE_RAD),
            $crate::LinearMap::new($($module)::+::SPEED_OFFSET_MPS, $($module)::+::SPEED_SCALE_MPS),
        )
    };
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hokuyo_matches_the_datasheet() {
        let s = HOKUYO_UST10LX;
        assert_eq!((s.beams, s.range_max_m, s.scan_hz), (1081, 10.0, 40.0));
        // 270 deg = 3 pi / 2; -135 deg = -3 pi / 4; 0.25 deg = pi / 720.
        assert!((s.fov_rad() - 1.5 * core::f64::consts::PI).abs() < 1e-12);
        assert!((s.angle_min_rad + 0.75 * core::f64::consts::PI).abs() < 1e-15);
        assert!((s.angle_increment_rad - core::f64::consts::PI / 720.0).abs() < 1e-18);
        // The f32 layout is the one built from degrees in f32, bit for bit.
        assert_eq!(s.layout(), BeamLayout::from_degrees(1081, -135.0, 0.25));
    }

    #[test]
    fn decimation_follows_the_beam_count() {
        // (1081 - 1) / d + 1 for d = 1, 2, 3, 4.
        let inferred: [usize; 5] = [1081, 541, 361, 271, 100].map(default::decimation);
        assert_eq!(inferred, [1, 2, 3, 4, 1]);
        assert_eq!(HOKUYO_UST10LX.decimated_beams(7), None); // 1080 is not a multiple of 7
        assert_eq!(HOKUYO_UST10LX.decimated_beams(0), None);
    }

    #[test]
    fn defaults_rebuild_the_hokuyo_layout() {
        for (beams, decimation) in [(1081, 1), (541, 2), (271, 4)] {
            let c = ModelContract::defaults_for(beams);
            assert_eq!(c.decimation, decimation);
            assert_eq!(c.full_layout(), BeamLayout::HOKUYO_UST10LX, "{beams} beams");
            let config = c.scan_config();
            assert_eq!(config.output_layout().map(|l| l.beams), Ok(beams));
            assert_eq!(config.range_max_m, 10.0);
        }
        let c = ModelContract::defaults_for(271);
        assert_eq!((c.input_scale, c.steering, c.speed), (1.0, LinearMap::new(0.0, 1.0), LinearMap::new(0.0, 1.0)));
        // 4 x 0.25 deg = 1 deg.
        assert!((c.angle_increment_rad - 1f32.to_radians()).abs() < 1e-7);
    }

    mod generated {
        // The constants a generated module carries (see compiler/src/codegen emit_metadata).
        pub const SCAN_BEAMS: usize = 541;
        pub const SCAN_DECIMATION: usize = 2;
        pub const SCAN_ANGLE_MIN_RAD: f32 = -2.356_194_5;
        pub const SCAN_ANGLE_INCREMENT_RAD: f32 = 0.008_726_646;
        pub const SCAN_RANGE_MAX_M: f32 = 10.0;
        pub const INPUT_SCALE: f32 = 0.1;
        pub const STEERING_OFFSET_RAD: f32 = 0.0;
        pub const STEERING_SCALE_RAD: f32 = 0.4189;
        pub const SPEED_OFFSET_MPS: f32 = 0.0;
        pub const SPEED_SCALE_MPS: f32 = 8.0;
    }

    #[test]
    fn the_macro_reads_a_generated_module() {
        const CONTRACT: ModelContract = crate::model_contract!(generated);
        assert_eq!((CONTRACT.beams, CONTRACT.decimation, CONTRACT.input_scale), (541, 2, 0.1));
        assert_eq!(CONTRACT.steering, LinearMap::new(0.0, 0.4189));
        assert_eq!(CONTRACT.speed, LinearMap::new(0.0, 8.0));
        assert_eq!(CONTRACT.command_config().speed_map, LinearMap::new(0.0, 8.0));
        assert_eq!(CONTRACT.full_layout().beams, 1081);
    }
}
