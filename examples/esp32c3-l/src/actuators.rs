//! This car's servo and ESC calibration. The pulse arithmetic (50 Hz, 1-2 ms, clamping, the
//! fail-safe's centre) is the runtime's, the same on every board:
//! `tinylidar_runtime::firmware::pulse`.
//!
//! Measure the calibration on the car: trim the steering's `centre_us` until it drives straight at
//! 0 rad, then set its `full_scale` to the steering angle the wheels reach at `centre_us +
//! range_us`; set the throttle's `full_scale` to the speed the car reaches at full throttle (the
//! ESC is open loop), or lower its `range_us` to cap the power. `Direction::Reversed` is for a
//! servo mounted the other way round or an ESC wired in reverse. An out-of-range calibration does
//! not compile.

pub use tinylidar_runtime::firmware::pulse::PERIOD_US;
use tinylidar_runtime::firmware::pulse::{Actuators, F1TENTH};

/// The F1TENTH defaults: full steering lock at the runtime's 0.4189 rad, full throttle at its
/// highest commanded speed, both over the whole 1-2 ms range around 1.5 ms.
pub const ACTUATORS: Actuators = F1TENTH;
