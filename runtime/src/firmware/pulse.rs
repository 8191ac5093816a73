//! Servo and ESC pulses: a steering angle or a speed to the width of a 50 Hz RC pulse, the same on
//! every board (a board only owns the PWM peripheral that produces the pulse).
//!
//! Both take the hobby-RC signal: one pulse every 20 ms, 1.0 ms to 2.0 ms wide, 1.5 ms the
//! centre (straight ahead / neutral throttle). Each channel has a [`Calibration`]: the pulse at
//! the centre, the pulse change at full deflection, the value (rad or m/s) that full deflection
//! means, and the direction (a servo mounted the other way round, an ESC wired in reverse).
//! Measure them on the car: trim `centre_us` until it drives straight at 0 rad, then set
//! `full_scale` to the steering angle the wheels reach at `centre_us + range_us`.
//!
//! ```
//! use tinylidar_runtime::firmware::pulse::{Actuators, Calibration, Direction};
//! use tinylidar_runtime::Command;
//!
//! // Checked at compile time: every pulse these can produce is within 1-2 ms.
//! const CAR: Actuators = Actuators::new(
//!     Calibration { centre_us: 1_480, range_us: 400, full_scale: 0.4, direction: Direction::Reversed },
//!     Calibration::standard(5.0),
//! );
//! let command = Command { steering_rad: 0.2, speed_mps: 5.0 };
//! assert_eq!(CAR.pulses_us(&command), (1_280, 2_000));
//! ```

use crate::command::{DEFAULT_SPEED_MAX_MPS, STEERING_LIMIT_RAD};
use crate::Command;

/// The narrowest pulse an RC servo or ESC accepts, microseconds.
pub const PULSE_MIN_US: u16 = 1_000;
/// The widest pulse, microseconds.
pub const PULSE_MAX_US: u16 = 2_000;
/// The pulse at the centre of the range: straight ahead, neutral throttle.
pub const PULSE_CENTRE_US: u16 = 1_500;
/// One pulse every 20 ms: the RC frame rate, 50 Hz.
pub const PERIOD_US: u16 = 20_000;

/// Which way a channel turns for a positive value.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Direction {
    /// A positive value widens the pulse.
    Normal,
    /// A positive value narrows the pulse (servo mounted mirrored, ESC reversed).
    Reversed,
}

/// How one channel's value maps onto its pulse width.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Calibration {
    /// Pulse at value 0, microseconds.
    pub centre_us: u16,
    /// Pulse change at full deflection (`value = ±full_scale`), microseconds.
    pub range_us: u16,
    /// The value full deflection means (rad for steering, m/s for throttle); larger values are
    /// clamped to it.
    pub full_scale: f32,
    /// Which way a positive value moves the pulse.
    pub direction: Direction,
}

impl Calibration {
    /// The whole 1-2 ms range around 1.5 ms, full deflection at `full_scale`, not reversed.
    pub const fn standard(full_scale: f32) -> Self {
        Calibration {
            centre_us: PULSE_CENTRE_US,
            range_us: PULSE_MAX_US - PULSE_CENTRE_US,
            full_scale,
            direction: Direction::Normal,
        }
    }

    /// The pulse for `value`, whole microseconds (the PWM's tick; the fraction is dropped). A
    /// value beyond `±full_scale` gives the pulse at full deflection; a non-finite one the centre.
    pub fn pulse_us(&self, value: f32) -> u16 {
        if !value.is_finite() {
            return self.centre_us;
        }
        // Not `f32::clamp`: its assert is a panic path the firmware's link check would reject.
        let fraction = value / self.full_scale;
        let fraction = if fraction > 1.0 {
            1.0
        } else if fraction < -1.0 {
            -1.0
        } else {
            fraction
        };
        let fraction = match self.direction {
            Direction::Normal => fraction,
            Direction::Reversed => -fraction,
        };
        // |offset| <= range_us <= centre_us, so the sum stays in 0..=u16::MAX; `as` saturates.
        let offset_us = (fraction * f32::from(self.range_us)) as i32;
        (i32::from(self.centre_us) + offset_us) as u16
    }

    /// Whether every pulse this channel can produce is one a servo or ESC accepts.
    const fn is_valid(&self) -> bool {
        self.range_us <= self.centre_us
            && self.centre_us - self.range_us >= PULSE_MIN_US
            && self.centre_us as u32 + self.range_us as u32 <= PULSE_MAX_US as u32
            && self.full_scale > 0.0
    }
}

/// The car's two channels: the steering servo and the ESC.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Actuators {
    /// The steering servo: `Command::steering_rad`.
    pub steering: Calibration,
    /// The ESC: `Command::speed_mps`.
    pub throttle: Calibration,
}

impl Actuators {
    /// Both channels; in a `const` (as the boards use it) an out-of-range calibration is a
    /// compile error, so no pulse outside 1-2 ms can reach a servo.
    pub const fn new(steering: Calibration, throttle: Calibration) -> Self {
        assert!(steering.is_valid(), "steering: pulses within 1-2 ms and a positive full scale");
        assert!(throttle.is_valid(), "throttle: pulses within 1-2 ms and a positive full scale");
        Actuators { steering, throttle }
    }

    /// The two pulses, steering and throttle, for a command.
    pub fn pulses_us(&self, command: &Command) -> (u16, u16) {
        (self.steering.pulse_us(command.steering_rad), self.throttle.pulse_us(command.speed_mps))
    }
}

/// Full lock at the runtime's steering limit (the F1TENTH car's, 0.4189 rad), counter-clockwise
/// (left) = wider pulse; full throttle at the runtime's highest commanded speed. The ESC is open
/// loop (it sets motor power, not speed): calibrate the throttle's `full_scale` to the speed the
/// car reaches at full throttle, or lower `range_us` to cap the power.
pub const F1TENTH: Actuators =
    Actuators::new(Calibration::standard(STEERING_LIMIT_RAD), Calibration::standard(DEFAULT_SPEED_MAX_MPS));

#[cfg(test)]
mod tests {
    use super::*;

    const SERVO: Calibration = Calibration { centre_us: 1_500, range_us: 500, full_scale: 0.5, direction: Direction::Normal };

    #[test]
    fn centre_full_deflection_and_fractions() {
        assert_eq!(SERVO.pulse_us(0.0), 1_500);
        assert_eq!(SERVO.pulse_us(0.5), 2_000);
        assert_eq!(SERVO.pulse_us(-0.5), 1_000);
        // 0.1 / 0.5 of 500 us; the fraction of a microsecond is dropped towards the centre.
        assert_eq!(SERVO.pulse_us(0.1), 1_600);
        assert_eq!(SERVO.pulse_us(0.2501), 1_750);
        assert_eq!(SERVO.pulse_us(-0.2501), 1_250);
    }

    #[test]
    fn beyond_full_scale_clamps_and_non_finite_is_the_centre() {
        assert_eq!(SERVO.pulse_us(3.0), 2_000);
        assert_eq!(SERVO.pulse_us(-3.0), 1_000);
        assert_eq!(SERVO.pulse_us(f32::INFINITY), 1_500);
        assert_eq!(SERVO.pulse_us(f32::NEG_INFINITY), 1_500);
        assert_eq!(SERVO.pulse_us(f32::NAN), 1_500);
    }

    #[test]
    fn reversed_mirrors_around_an_off_centre_trim() {
        let trimmed = Calibration { centre_us: 1_450, range_us: 400, full_scale: 2.0, direction: Direction::Reversed };
        assert_eq!(trimmed.pulse_us(0.0), 1_450);
        assert_eq!(trimmed.pulse_us(2.0), 1_050);
        assert_eq!(trimmed.pulse_us(-1.0), 1_650);
    }

    #[test]
    fn validity_of_calibrations() {
        assert!(Calibration::standard(1.0).is_valid());
        assert!(!Calibration { centre_us: 1_500, range_us: 600, ..SERVO }.is_valid());
        assert!(!Calibration { centre_us: 1_800, range_us: 300, ..SERVO }.is_valid());
        assert!(!Calibration { centre_us: 100, range_us: 200, ..SERVO }.is_valid());
        assert!(!Calibration { full_scale: 0.0, ..SERVO }.is_valid());
        assert!(!Calibration { full_scale: f32::NAN, ..SERVO }.is_valid());
    }

    #[test]
    fn the_f1tenth_defaults_and_neutral() {
        assert_eq!(F1TENTH.pulses_us(&Command::NEUTRAL), (PULSE_CENTRE_US, PULSE_CENTRE_US));
        let full = Command { steering_rad: STEERING_LIMIT_RAD, speed_mps: DEFAULT_SPEED_MAX_MPS };
        assert_eq!(F1TENTH.pulses_us(&full), (PULSE_MAX_US, PULSE_MAX_US));
        let right = Command { steering_rad: -STEERING_LIMIT_RAD, speed_mps: 0.0 };
        assert_eq!(F1TENTH.pulses_us(&right), (PULSE_MIN_US, PULSE_CENTRE_US));
    }
}
