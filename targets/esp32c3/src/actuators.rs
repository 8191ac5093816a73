//! Servo and ESC pulses: a steering angle or a speed to the width of a 50 Hz RC pulse.
//!
//! Both take the hobby-RC signal: one pulse every 20 ms, 1.0 ms to 2.0 ms wide, 1.5 ms the
//! centre (straight ahead / neutral throttle). Each channel has a [`Calibration`]: the pulse at
//! the centre, the pulse change at full deflection, the value (rad or m/s) that full deflection
//! means, and the direction (a servo mounted the other way round, an ESC wired in reverse).
//! Measure them on the car: trim `centre_us` until it drives straight at 0 rad, then set
//! `full_scale` to the steering angle the wheels reach at `centre_us + range_us`.

use tinylidar_runtime::command::{DEFAULT_SPEED_MAX_MPS, STEERING_LIMIT_RAD};
use tinylidar_runtime::Command;

/// The narrowest pulse an RC servo or ESC accepts, microseconds.
pub const PULSE_MIN_US: u16 = 1_000;
/// The widest pulse, microseconds.
pub const PULSE_MAX_US: u16 = 2_000;
/// One pulse every 20 ms: the RC frame rate, 50 Hz.
pub const PERIOD_US: u16 = 20_000;

/// Which way a channel turns for a positive value.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Direction {
    /// A positive value widens the pulse.
    Normal,
    /// A positive value narrows the pulse (servo mounted mirrored, ESC reversed).
    #[allow(dead_code)] // a calibration choice: the committed calibrations use `Normal`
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

/// The steering servo: full lock at the runtime's steering limit (the F1TENTH car's, 0.4189 rad),
/// counter-clockwise (left) = wider pulse.
pub const STEERING: Calibration =
    Calibration { centre_us: 1_500, range_us: 500, full_scale: STEERING_LIMIT_RAD, direction: Direction::Normal };

/// The ESC: 1.5 ms is neutral (stopped), full throttle at the runtime's highest commanded speed.
/// Open loop: the ESC sets motor power, not speed; calibrate `full_scale` to the speed the car
/// reaches at full throttle, or lower `range_us` to cap the power.
pub const THROTTLE: Calibration =
    Calibration { centre_us: 1_500, range_us: 500, full_scale: DEFAULT_SPEED_MAX_MPS, direction: Direction::Normal };

// Every pulse the calibrations can produce is one the servo and ESC accept.
const _: () = {
    let mut i = 0;
    let channels = [STEERING, THROTTLE];
    while i < channels.len() {
        let c = channels[i];
        assert!(c.centre_us >= PULSE_MIN_US + c.range_us && c.centre_us + c.range_us <= PULSE_MAX_US, "pulses within 1-2 ms");
        assert!(c.full_scale > 0.0, "full deflection means a positive value");
        i += 1;
    }
};

impl Calibration {
    /// The pulse for `value`, whole microseconds (the PWM's tick; the fraction is dropped). A
    /// value beyond `±full_scale` gives the pulse at full deflection; a non-finite one the centre.
    pub fn pulse_us(&self, value: f32) -> u16 {
        if !value.is_finite() {
            return self.centre_us;
        }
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
}

/// The two pulses, steering and throttle, for a command.
pub fn pulses_us(command: &Command) -> (u16, u16) {
    (STEERING.pulse_us(command.steering_rad), THROTTLE.pulse_us(command.speed_mps))
}
