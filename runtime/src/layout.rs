//! Beam layouts: how many beams a scan has and at which angles.
//!
//! Beam `i` points at `angle_min_rad + i * angle_increment_rad` (ROS `sensor_msgs/LaserScan`
//! convention: 0 rad straight ahead, counter-clockwise positive).

use crate::error::{LayoutRole, ScanError};

/// Degrees to radians, as an `f32` constant.
const RAD_PER_DEG: f32 = core::f32::consts::PI / 180.0;

/// Beam count and angles of a scan. Small and `Copy`; build it with the `const fn`s.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct BeamLayout {
    /// Number of beams.
    pub beams: usize,
    /// Angle of beam 0, radians.
    pub angle_min_rad: f32,
    /// Angle between neighbouring beams, radians (may be negative for clockwise sensors).
    pub angle_increment_rad: f32,
}

impl BeamLayout {
    /// Largest beam count accepted (keeps beam indices exact in `f32`).
    pub const MAX_BEAMS: usize = 65_536;
    /// Smallest accepted `|angle_increment_rad|` (about 0.0006 degrees).
    pub const MIN_INCREMENT_RAD: f32 = 1.0e-5;

    /// Hokuyo UST-10LX, the model's layout: 1081 beams, -135 deg to +135 deg in 0.25 deg steps
    /// ([`contract::HOKUYO_UST10LX`](crate::contract::HOKUYO_UST10LX) in `f32`).
    pub const HOKUYO_UST10LX: BeamLayout = crate::contract::HOKUYO_UST10LX.layout();
    /// SICK TiM571-style layout: 811 beams, -135 deg to +135 deg in 1/3 deg steps.
    pub const SICK_TIM571: BeamLayout = BeamLayout::from_degrees(811, -135.0, 1.0 / 3.0);
    /// f1tenth_gym's simulated lidar: 1080 beams over a 4.7 rad field of view centred ahead
    /// (`angle_min = -fov / 2`, `increment = fov / (beams - 1)`, as its `ScanSimulator2D`).
    pub const F1TENTH_GYM: BeamLayout = BeamLayout::new(1080, -4.7 / 2.0, 4.7 / 1079.0);
    /// RPLidar-style 360 one-degree bins, 0 deg to 359 deg; covers the full circle, so the
    /// gap from 359 deg back to 0 deg is interpolated too.
    pub const RPLIDAR_360_BINS: BeamLayout = BeamLayout::from_degrees(360, 0.0, 1.0);

    /// A layout from radians.
    pub const fn new(beams: usize, angle_min_rad: f32, angle_increment_rad: f32) -> Self {
        BeamLayout {
            beams,
            angle_min_rad,
            angle_increment_rad,
        }
    }

    /// A layout from degrees (converted to radians in `f32`).
    pub const fn from_degrees(beams: usize, angle_min_deg: f32, angle_increment_deg: f32) -> Self {
        BeamLayout::new(
            beams,
            angle_min_deg * RAD_PER_DEG,
            angle_increment_deg * RAD_PER_DEG,
        )
    }

    /// Angle of beam `index` in radians (also defined past the last beam).
    pub fn angle_of(&self, index: usize) -> f32 {
        self.angle_min_rad + index as f32 * self.angle_increment_rad
    }

    /// Checks the layout is usable: 1..=[`Self::MAX_BEAMS`] beams, finite `angle_min_rad`
    /// within +-4 pi, finite increment with magnitude in [[`Self::MIN_INCREMENT_RAD`], 2 pi].
    pub fn validate(&self, role: LayoutRole) -> Result<(), ScanError> {
        if self.beams == 0 || self.beams > Self::MAX_BEAMS {
            return Err(ScanError::LayoutBeams {
                role,
                beams: self.beams,
            });
        }
        let four_pi = 2.0 * core::f32::consts::TAU;
        if self.angle_min_rad.is_nan() || self.angle_min_rad.abs() > four_pi {
            return Err(ScanError::LayoutAngleMin {
                role,
                angle_min_rad: self.angle_min_rad,
            });
        }
        let step = self.angle_increment_rad.abs();
        if !(Self::MIN_INCREMENT_RAD..=core::f32::consts::TAU).contains(&step) {
            return Err(ScanError::LayoutIncrement {
                role,
                angle_increment_rad: self.angle_increment_rad,
            });
        }
        Ok(())
    }

    /// The layout left after keeping every `factor`-th beam, starting at beam 0 and ending at
    /// the last beam: `(beams - 1) / factor + 1` beams, `factor` times the increment.
    /// `factor` must be >= 1 and divide `beams - 1` (1081 -> 541 with 2, -> 271 with 4).
    pub fn decimated(&self, factor: usize) -> Result<BeamLayout, ScanError> {
        let err = ScanError::Decimation {
            factor,
            beams: self.beams,
        };
        let gaps = self.beams.checked_sub(1).ok_or(err)?;
        if gaps.checked_rem(factor) != Some(0) {
            return Err(err);
        }
        let kept_gaps = gaps.checked_div(factor).ok_or(err)?;
        Ok(BeamLayout::new(
            kept_gaps.saturating_add(1),
            self.angle_min_rad,
            self.angle_increment_rad * factor as f32,
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hokuyo_constants_match_the_datasheet() {
        let l = BeamLayout::HOKUYO_UST10LX;
        assert_eq!(l.beams, 1081);
        // -135 deg = -3 pi / 4 = -2.35619449 rad; 0.25 deg = pi / 720 = 0.00436332313 rad.
        assert!((l.angle_min_rad - -2.356_194_5).abs() < 1e-6);
        assert!((l.angle_increment_rad - 0.004_363_323).abs() < 1e-9);
        // Last beam: -135 + 1080 * 0.25 = +135 deg = 2.35619449 rad.
        assert!((l.angle_of(1080) - 2.356_194_5).abs() < 1e-5);
        assert_eq!(l.validate(LayoutRole::Model), Ok(()));
    }

    #[test]
    fn decimation_layouts_keep_first_and_last_beam() {
        let l = BeamLayout::HOKUYO_UST10LX;
        // (1081 - 1) / 2 + 1 = 541 and (1081 - 1) / 4 + 1 = 271.
        let m = l.decimated(2).unwrap();
        let s = l.decimated(4).unwrap();
        assert_eq!((m.beams, s.beams), (541, 271));
        assert!((m.angle_of(540) - l.angle_of(1080)).abs() < 1e-5);
        assert!((s.angle_of(270) - l.angle_of(1080)).abs() < 1e-5);
        assert_eq!(l.decimated(1).unwrap(), l);
        // 1080 is not divisible by 7; factor 0 is meaningless.
        assert_eq!(
            l.decimated(7),
            Err(ScanError::Decimation {
                factor: 7,
                beams: 1081
            })
        );
        assert!(l.decimated(0).is_err());
        assert!(BeamLayout::new(0, 0.0, 0.01).decimated(1).is_err());
    }

    #[test]
    fn validate_names_the_bad_field() {
        let role = LayoutRole::Sensor;
        assert_eq!(
            BeamLayout::new(0, 0.0, 0.01).validate(role),
            Err(ScanError::LayoutBeams { role, beams: 0 })
        );
        assert!(matches!(
            BeamLayout::new(10, f32::NAN, 0.01).validate(role),
            Err(ScanError::LayoutAngleMin { .. })
        ));
        assert!(matches!(
            BeamLayout::new(10, 0.0, 0.0).validate(role),
            Err(ScanError::LayoutIncrement { .. })
        ));
        assert!(matches!(
            BeamLayout::new(10, 0.0, f32::INFINITY).validate(role),
            Err(ScanError::LayoutIncrement { .. })
        ));
        assert_eq!(BeamLayout::new(10, 0.0, -0.01).validate(role), Ok(()));
    }
}
