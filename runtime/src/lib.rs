//! `tinylidar-runtime`: the scan preprocessing and command mapping every tinylidar driver
//! links (ESP32-S3, RP2040 Pico, the Jetson ROS node, and host tools), so a number measured
//! on the host holds on the car. `no_std`, no allocation, no panics on any input, and no `unsafe` but the call into one
//! assembly kernel ([`kernels`], Cortex-M0 only).
//!
//! # Scan side, in order
//!
//! 1. **Invalid beams** (NaN, +-inf, 0, at or below `range_min`) are replaced as ROS
//!    `laser_filters::InterpolationFilter` does: each run gets the mean of its two valid
//!    neighbours; at the edges the nearest valid beam is copied. No valid beam -> error.
//!    See [`mod@filter`] for what matches ROS and what differs deliberately.
//! 2. **Temporal median** over the last `MEDIAN_K` scans (5 on the car), a const-generic
//!    ring buffer; before `K` scans have arrived it uses those there are ([`mod@median`]).
//! 3. **Clip** at `range_max` (10 m by default). Always on: it also makes every value finite.
//! 4. **Angular resampling** from the sensor's [`BeamLayout`] to the model's (Hokuyo
//!    UST-10LX: 1081 beams, -135 deg, 0.25 deg steps) by linear interpolation in angle, with
//!    wrap-around for full-circle sensors; unseen model angles get `range_max` and are
//!    counted ([`mod@resample`]). An identical layout passes ranges through bit for bit.
//! 5. **Decimation** for the M/S variants: every 2nd/4th beam, keeping the first and last
//!    (1081 -> 541 -> 271).
//!
//! [`ScanPipeline`] runs all five; each step is also a plain function ([`interpolate_invalid`],
//! [`TemporalMedian`], [`clip`], [`resample()`], [`decimate`]) for host tools.
//!
//! # Command side
//!
//! [`CommandMapper`] de-normalises the model's two `tanh` outputs with declared
//! [`LinearMap`]s, clamps them to the car's limits (steering +-[`STEERING_LIMIT_RAD`]) and
//! falls back to [`Command::NEUTRAL`] on non-finite outputs or when no valid scan has
//! arrived within the watchdog timeout (timestamps in microseconds, supplied by the caller).
//!
//! # Wiring in a driver
//!
//! ```
//! use tinylidar_runtime::{
//!     BeamLayout, CommandConfig, CommandMapper, LinearMap, ScanConfig, ScanPipeline,
//!     STEERING_LIMIT_RAD,
//! };
//!
//! # fn main() -> Result<(), Box<dyn std::error::Error>> {
//! // An RPLidar (360 one-degree bins) feeding TinyLidarNet-M (Hokuyo layout / 2 = 541 inputs).
//! let config = ScanConfig::new().with_range_min_m(0.15).with_decimation(2);
//! let mut pipeline = ScanPipeline::<360, 541, 5>::new(config)?;
//! // The maps the model declares: steering = 0.4189 * out, speed = 4 + 4 * out (0..8 m/s).
//! let mut commands = CommandMapper::new(CommandConfig::new(
//!     LinearMap::new(0.0, STEERING_LIMIT_RAD),
//!     LinearMap::from_tanh_range(0.0, 8.0),
//! ))?;
//! let mut model_input = [0.0f32; 541];
//!
//! // For each scan from the sensor, stamped with a monotonic clock:
//! let (ranges, now_us) = ([2.5f32; 360], 1_000_000u64);
//! match pipeline.process(&ranges, &BeamLayout::RPLIDAR_360_BINS, &mut model_input) {
//!     Ok(report) => {
//!         commands.feed_scan(now_us);
//!         assert_eq!(report.out_of_view, 0); // a full circle sees every model angle
//!     }
//!     Err(e) => {
//!         // Log `e` (it names the culprit); keep commanding: the watchdog stops the car.
//!         let _ = e;
//!     }
//! }
//! assert!(model_input.iter().all(|&r| r == 2.5));
//!
//! // Run the model on `model_input`; say it returned steering 0.5 and speed 0.5:
//! let out = commands.command(0.5, 0.5, now_us + 5_000);
//! assert_eq!(out.fail_safe, None);
//! assert_eq!(out.command.speed_mps, 6.0); // 4 + 4 * 0.5
//! // Send out.command.steering_rad to the servo and out.command.speed_mps to the ESC.
//!
//! // No scan for longer than the timeout (200 ms by default): neutral command.
//! let late = commands.command(0.5, 0.5, now_us + 300_000);
//! assert!(late.fail_safe.is_some());
//! assert_eq!(late.command, tinylidar_runtime::Command::NEUTRAL);
//! # Ok(())
//! # }
//! ```
//!
//! # Model contract
//!
//! What a model declares (scan layout, clip distance, input scale, output maps), the metadata
//! keys that carry it, their defaults and the Hokuyo UST-10LX layout are defined once in
//! [`mod@contract`]; [`model_contract!`] reads a generated module's constants back into a
//! [`ModelContract`], whose [`ModelContract::scan_config`] and [`ModelContract::command_config`]
//! configure the two sides above.
//!
//! # Firmware core
//!
//! [`mod@firmware`] is what a board's firmware is built from: the framed serial protocol
//! ([`firmware::protocol`], byte tables included), the [`firmware::Model`] and
//! [`firmware::Clock`] traits, and [`firmware::Firmware`], which answers scans with commands
//! and keeps the fail-safe.
//!
//! # Features
//!
//! `defmt`: derives `defmt::Format` for the error, report and config types and the protocol's
//! messages.
#![no_std]
// `deny`, not `forbid`: one module, `kernels::cortex_m0`, calls its assembly loop.
#![deny(unsafe_code)]
#![warn(missing_docs)]
#![cfg_attr(
    not(test),
    deny(
        clippy::indexing_slicing,
        clippy::unwrap_used,
        clippy::expect_used,
        clippy::panic,
        clippy::arithmetic_side_effects,
        clippy::unreachable,
        clippy::todo
    )
)]

pub mod command;
pub mod contract;
pub mod error;
pub mod filter;
pub mod firmware;
pub mod kernels;
pub mod layout;
pub mod median;
pub mod pipeline;
pub mod resample;
pub mod text;

pub use command::{
    map_outputs, Command, CommandConfig, CommandMapper, CommandOutput, LinearMap,
    DEFAULT_SCAN_TIMEOUT_US, DEFAULT_SPEED_MAX_MPS, DEFAULT_SPEED_MIN_MPS, STEERING_LIMIT_RAD,
};
pub use contract::{ModelContract, Sensor};
pub use error::{Channel, CommandError, FailSafe, LayoutRole, ScanError};
pub use filter::{clip, clip_range, interpolate_invalid, is_valid_range};
pub use layout::BeamLayout;
pub use median::{median_in_place, TemporalMedian};
pub use pipeline::{OutOfViewFill, ScanConfig, ScanPipeline, ScanReport, DEFAULT_RANGE_MAX_M};
pub use resample::{decimate, decimated_len, resample, SNAP_TOLERANCE_BEAMS};
