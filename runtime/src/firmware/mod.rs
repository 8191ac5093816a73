//! The board-independent firmware core: a board reads bytes from its serial port, hands them to
//! [`Firmware::receive`] (or calls [`Firmware::poll`]), and drives its servo and ESC from
//! [`Firmware::actuator_command`]. Everything else (framing, scan pipeline, model call, command
//! mapping, the fail-safe, counters) is here, the same on every board and on the host.
//!
//! - [`protocol`]: the wire format, with its byte tables.
//! - [`pulse`]: the servo's and ESC's 50 Hz RC pulses for a command, with their calibration.
//! - [`Model`]: the generated module behind a two-method trait ([`firmware_model!`](crate::firmware_model) writes it).
//! - [`Clock`]: monotonic microseconds from the board's timer.
//!
//! What happens to a `Scan` message, in order:
//!
//! 1. Its beam count must be the firmware's `SENSOR_BEAMS` (else `Rejected`, `BEAM_COUNT`).
//! 2. Millimetres become metres ([`protocol::range_from_mm`]; 0 is "no return").
//! 3. The [`ScanPipeline`] configured from the [`ModelContract`] (no temporal median: each scan
//!    stands alone, as `tinylidar-host` runs it) interpolates invalid beams, clips, resamples
//!    from the scan's layout onto the model's and decimates; the scan's `range_min_m` applies.
//!    An error is answered with `Rejected` and its [reject reason](mod@protocol::reject_reason).
//! 4. The input is multiplied by the contract's `input_scale`, and [`Model::predict`] runs,
//!    timed with the [`Clock`].
//! 5. The [`CommandMapper`] maps and clamps the two outputs; the scan feeds its watchdog at the
//!    time the scan was taken up, and the reply is the command at that same time, so a reply
//!    depends on the scan alone (a host can compute it exactly: [`Firmware::expected_reply`]).
//! 6. The command becomes the actuators' until the next valid scan; once no valid scan arrived
//!    for longer than the contract's scan timeout, [`Firmware::actuator_command`] is
//!    [`Command::NEUTRAL`] (the fail-safe). A rejected scan does not feed the watchdog.
//!
//! ```
//! use tinylidar_runtime::firmware::{protocol, Clock, Firmware, Model};
//! use tinylidar_runtime::firmware::protocol::{ModelInfo, ModelName, Precision};
//! use tinylidar_runtime::ModelContract;
//!
//! /// A stand-in model: steers by the mean of its 3 inputs.
//! struct Mean;
//! impl Model for Mean {
//!     fn info(&self) -> ModelInfo {
//!         ModelInfo { source_sha256: [0; 32], weights_sha256: [0; 32], input_len: 3,
//!             decimation: 1, precision: Precision::Fp32, name: ModelName::new("mean") }
//!     }
//!     fn predict(&mut self, input: &[f32]) -> Option<[f32; 2]> {
//!         let sum: f32 = input.iter().sum();
//!         Some([sum / input.len() as f32, 0.5])
//!     }
//! }
//! struct Ticks(u64);
//! impl Clock for Ticks {
//!     fn now_us(&mut self) -> u64 { self.0 += 10; self.0 }
//! }
//!
//! // A 3-beam model and sensor (the contract of a generated module comes from `model_contract!`).
//! let contract = ModelContract::from_values(3, 1, -0.1, 0.1, 10.0, 0.1,
//!     tinylidar_runtime::LinearMap::new(0.0, 1.0), tinylidar_runtime::LinearMap::new(0.0, 2.0));
//! let mut fw = Firmware::<Mean, 3, 3>::new(Mean, contract).unwrap();
//!
//! let mut frame = [0u8; protocol::MAX_FRAME];
//! let header = protocol::ScanHeader::new(1, 0, -0.1, 0.1, 0.0);
//! let n = protocol::encode_scan(&header, &[1000, 2000, 3000], &mut frame).unwrap();
//! let mut tx: Vec<u8> = Vec::new();
//! fw.receive(&frame[..n], &mut Ticks(0), &mut tx).unwrap();
//!
//! let mut decoder = protocol::FrameDecoder::new();
//! let reply = decoder.decode(&mut tx.as_slice()).unwrap().unwrap();
//! let protocol::DeviceMessage::Command(c) = protocol::DeviceMessage::parse(reply).unwrap() else { panic!() };
//! // Inputs 1, 2, 3 m scaled by 0.1: mean 0.2 -> steering 0.2 rad; speed 2 * 0.5 = 1 m/s.
//! assert_eq!((c.seq, c.command.speed_mps), (1, 1.0));
//! assert!((c.command.steering_rad - 0.2).abs() < 1e-6);
//! assert_eq!(fw.actuator_command(20), c.command);
//! ```

pub mod protocol;
pub mod pulse;

use core::fmt;

pub use embedded_io;
use embedded_io::{Read, ReadReady, Write};

use crate::command::{Command, CommandConfig, CommandMapper};
use crate::contract::ModelContract;
use crate::error::{CommandError, ScanError};
use crate::layout::BeamLayout;
use crate::pipeline::ScanPipeline;
use protocol::{
    fail_safe_code_of, reject_reason, reject_reason_of, ActuatorState, CommandReply, DeviceMessage,
    FrameDecoder, HostMessage, ModelInfo, Rejected, Scan, Stats, MAX_BEAMS, MAX_REPLY_FRAME,
};

/// The model a board runs, behind the generated module's `predict`.
pub trait Model {
    /// What the board reports in `ModelInfo`.
    fn info(&self) -> ModelInfo;
    /// Runs the model on `input` (the pipeline's output in the model's layout, already scaled
    /// by the contract's input scale) and returns its two outputs (steering, speed); `None` if
    /// `input` is not the model's input length.
    fn predict(&mut self, input: &[f32]) -> Option<[f32; 2]>;
}

/// A monotonic clock in microseconds (the RP2040 timer, SysTick, `std::time::Instant`, ...).
pub trait Clock {
    /// Microseconds since some fixed start; never decreases.
    fn now_us(&mut self) -> u64;
}

/// Implements [`Model`] for a generated module: `firmware_model!(pub Net = model);`
/// declares `pub struct Net` holding the module's `Scratch`, with `Net::new()` (`const`, so it
/// can initialise a `static`) and the trait impl. The module's hashes, lengths, name and
/// `PRECISION` go into [`Model::info`]; a module with
/// more than one input channel or other than two outputs does not compile.
#[macro_export]
macro_rules! firmware_model {
    ($(#[$attr:meta])* $vis:vis $name:ident = $($module:ident)::+) => {
        $(#[$attr])*
        $vis struct $name {
            scratch: $($module)::+::Scratch,
        }

        impl $name {
            /// The model with zeroed scratch.
            $vis const fn new() -> Self {
                $name { scratch: $($module)::+::Scratch::new() }
            }
        }

        impl $crate::firmware::Model for $name {
            fn info(&self) -> $crate::firmware::protocol::ModelInfo {
                const _: () = ::core::assert!(
                    $($module)::+::INPUT_CHANNELS == 1 && $($module)::+::OUTPUT_LEN == 2
                        && $($module)::+::INPUT_LEN <= u16::MAX as usize
                        && $($module)::+::SCAN_DECIMATION <= u8::MAX as usize,
                    "the firmware takes one range per input and maps two outputs"
                );
                const SOURCE: [u8; 32] = match $crate::firmware::protocol::sha256_from_hex($($module)::+::SOURCE_SHA256) {
                    ::core::option::Option::Some(hash) => hash,
                    ::core::option::Option::None => ::core::panic!("SOURCE_SHA256 is not 64 hex digits"),
                };
                const PRECISION: $crate::firmware::protocol::Precision = match $crate::firmware::protocol::Precision::from_name($($module)::+::PRECISION) {
                    ::core::option::Option::Some(precision) => precision,
                    ::core::option::Option::None => ::core::panic!("PRECISION is neither \"int8\" nor \"fp32\""),
                };
                const WEIGHTS: [u8; 32] = match $crate::firmware::protocol::sha256_from_hex($($module)::+::WEIGHTS_SHA256) {
                    ::core::option::Option::Some(hash) => hash,
                    ::core::option::Option::None => ::core::panic!("WEIGHTS_SHA256 is not 64 hex digits"),
                };
                $crate::firmware::protocol::ModelInfo {
                    source_sha256: SOURCE,
                    weights_sha256: WEIGHTS,
                    input_len: $($module)::+::INPUT_LEN as u16,
                    decimation: $($module)::+::SCAN_DECIMATION as u8,
                    precision: PRECISION,
                    name: $crate::firmware::protocol::ModelName::new($($module)::+::SOURCE_MODEL),
                }
            }

            fn predict(&mut self, input: &[f32]) -> ::core::option::Option<[f32; 2]> {
                let input: &[f32; $($module)::+::INPUT_LEN] = input.try_into().ok()?;
                let [steering, speed] = $($module)::+::predict(input, &mut self.scratch);
                ::core::option::Option::Some([steering, speed])
            }
        }
    };
}

/// Why [`Firmware::new`] refused its configuration.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[non_exhaustive]
pub enum FirmwareError {
    /// The contract's scan side does not fit `SENSOR_BEAMS` / `MODEL_BEAMS`.
    Scan(ScanError),
    /// The command side's configuration is invalid.
    Command(CommandError),
    /// The model's input length is not `MODEL_BEAMS`.
    ModelInputLen {
        /// `MODEL_BEAMS`.
        expected: usize,
        /// What the model reports.
        actual: usize,
    },
    /// `SENSOR_BEAMS` is over the protocol's [`MAX_BEAMS`] (or zero).
    SensorBeams {
        /// `SENSOR_BEAMS`.
        beams: usize,
    },
}

impl fmt::Display for FirmwareError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            FirmwareError::Scan(e) => write!(f, "scan side: {e}"),
            FirmwareError::Command(e) => write!(f, "command side: {e}"),
            FirmwareError::ModelInputLen { expected, actual } => write!(
                f,
                "the model takes {actual} inputs but the firmware was built for MODEL_BEAMS = {expected}"
            ),
            FirmwareError::SensorBeams { beams } => write!(
                f,
                "SENSOR_BEAMS = {beams} must be between 1 and the protocol's {MAX_BEAMS}"
            ),
        }
    }
}

impl core::error::Error for FirmwareError {}

/// A clock that always reads one value: what [`Firmware::expected_reply`] runs with.
struct FixedClock(u64);

impl Clock for FixedClock {
    fn now_us(&mut self) -> u64 {
        self.0
    }
}

/// Everything but the frame decoder (so a decoded payload, which borrows the decoder, can be
/// handled while the rest changes).
struct Core<M, const SENSOR_BEAMS: usize, const MODEL_BEAMS: usize> {
    model: M,
    info: ModelInfo,
    contract: ModelContract,
    pipeline: ScanPipeline<SENSOR_BEAMS, MODEL_BEAMS, 0>,
    mapper: CommandMapper,
    ranges_m: [f32; SENSOR_BEAMS],
    input: [f32; MODEL_BEAMS],
    last_command: Command,
    /// When the last valid scan was taken up (the mapper's watchdog holds the same time).
    last_scan_us: Option<u64>,
    stats: Stats,
    latency_total_us: u64,
}

/// The firmware: protocol, scan pipeline, model, command mapping and fail-safe for a sensor of
/// `SENSOR_BEAMS` beams and a model of `MODEL_BEAMS` inputs.
///
/// Memory: about `8 * SENSOR_BEAMS + 4 * MODEL_BEAMS` bytes plus the
/// [`MAX_DECODED`](protocol::MAX_DECODED)-byte frame buffer and the model (its scratch); put it in
/// a `static` cell on a microcontroller.
pub struct Firmware<M: Model, const SENSOR_BEAMS: usize, const MODEL_BEAMS: usize> {
    decoder: FrameDecoder,
    core: Core<M, SENSOR_BEAMS, MODEL_BEAMS>,
}

impl<M: Model, const SENSOR_BEAMS: usize, const MODEL_BEAMS: usize>
    Firmware<M, SENSOR_BEAMS, MODEL_BEAMS>
{
    /// The firmware for `model` with its `contract`: the pipeline from
    /// [`ModelContract::scan_config`], the mapper from [`ModelContract::command_config`] (default
    /// limits, scan timeout [`DEFAULT_SCAN_TIMEOUT_US`](crate::DEFAULT_SCAN_TIMEOUT_US)).
    pub fn new(model: M, contract: ModelContract) -> Result<Self, FirmwareError> {
        Self::with_command_config(model, contract, contract.command_config())
    }

    /// As [`new`](Self::new) with other command limits or another scan timeout.
    pub fn with_command_config(
        model: M,
        contract: ModelContract,
        commands: CommandConfig,
    ) -> Result<Self, FirmwareError> {
        if SENSOR_BEAMS == 0 || SENSOR_BEAMS > MAX_BEAMS {
            return Err(FirmwareError::SensorBeams {
                beams: SENSOR_BEAMS,
            });
        }
        let info = model.info();
        if usize::from(info.input_len) != MODEL_BEAMS {
            return Err(FirmwareError::ModelInputLen {
                expected: MODEL_BEAMS,
                actual: usize::from(info.input_len),
            });
        }
        let pipeline = ScanPipeline::new(contract.scan_config()).map_err(FirmwareError::Scan)?;
        let mapper = CommandMapper::new(commands).map_err(FirmwareError::Command)?;
        Ok(Firmware {
            decoder: FrameDecoder::new(),
            core: Core {
                model,
                info,
                contract,
                pipeline,
                mapper,
                ranges_m: [0.0; SENSOR_BEAMS],
                input: [0.0; MODEL_BEAMS],
                last_command: Command::NEUTRAL,
                last_scan_us: None,
                stats: Stats::default(),
                latency_total_us: 0,
            },
        })
    }

    /// Feeds bytes received from the host and writes a reply frame to `tx` for every complete,
    /// valid frame among them (`Hello` -> `ModelInfo`, `Scan` -> `Command` or `Rejected`,
    /// `GetStats` -> `Stats`, `GetActuator` -> `Actuator`). Malformed frames are counted in [`stats`](Self::stats) and get no
    /// reply. A partial frame at the end stays buffered for the next call. On a write error the
    /// remaining bytes are still processed (their replies are not sent) and the first error is
    /// returned.
    pub fn receive<W: Write, C: Clock>(
        &mut self,
        bytes: &[u8],
        clock: &mut C,
        tx: &mut W,
    ) -> Result<(), W::Error> {
        let mut result = Ok(());
        for &byte in bytes {
            let reply = match self.decoder.push(byte) {
                None => None,
                Some(Err(error)) => {
                    self.core.stats.count_frame_error(error);
                    None
                }
                Some(Ok(payload)) => self.core.handle(payload, clock),
            };
            if let (Some(reply), true) = (reply, result.is_ok()) {
                result = send(&reply, tx);
            }
        }
        result
    }

    /// Reads what `port` has ready (at most one chunk of [`POLL_CHUNK`] bytes) and passes it to
    /// [`receive`](Self::receive), answering on the same port; returns the number of bytes read
    /// (0 if none were ready). Call it from the main loop.
    pub fn poll<P: Read + ReadReady + Write, C: Clock>(
        &mut self,
        port: &mut P,
        clock: &mut C,
    ) -> Result<usize, P::Error> {
        if !port.read_ready()? {
            return Ok(0);
        }
        let mut chunk = [0u8; POLL_CHUNK];
        let n = port.read(&mut chunk)?;
        self.receive(chunk.get(..n).unwrap_or(&[]), clock, port)?;
        Ok(n)
    }

    /// What the servo and ESC get at `now_us` (the [`Clock`]'s time): the command of the last
    /// valid scan, or [`Command::NEUTRAL`] if no valid scan arrived within the scan timeout
    /// (age > timeout; exactly the timeout still drives), none arrived yet, or the clock went
    /// backwards.
    pub fn actuator_command(&self, now_us: u64) -> Command {
        self.core.actuator_state(now_us).command
    }

    /// [`actuator_command`](Self::actuator_command) with the reason for a neutral command and the
    /// time of the last valid scan (the `Actuator` reply to `GetActuator`).
    pub fn actuator_state(&self, now_us: u64) -> ActuatorState {
        self.core.actuator_state(now_us)
    }

    /// The counters.
    pub fn stats(&self) -> &Stats {
        &self.core.stats
    }

    /// What the model reports (the `ModelInfo` reply).
    pub fn model_info(&self) -> &ModelInfo {
        &self.core.info
    }

    /// The model contract in force.
    pub fn contract(&self) -> &ModelContract {
        &self.core.contract
    }

    /// The command-side configuration in force (its `scan_timeout_us` is the fail-safe's).
    pub fn command_config(&self) -> &CommandConfig {
        self.core.mapper.config()
    }

    /// Answers one scan as [`receive`](Self::receive) does (same state changes), with `clock`
    /// read once when the scan is taken up and around the model call.
    pub fn reply_to_scan<C: Clock>(&mut self, scan: &Scan<'_>, clock: &mut C) -> DeviceMessage {
        self.core.reply_to_scan(scan, clock)
    }

    /// The reply a board running this firmware (same model, contract and sizes) gives to
    /// `scan`: the host side of a hardware-in-the-loop check. It is computed by the same code,
    /// so it is the board's reply bit for bit, except `inference_us`, which is 0 here (compare
    /// with [`CommandReply::same_decision`]). Runs the model; updates this firmware's state as
    /// a received scan would.
    pub fn expected_reply(&mut self, scan: &Scan<'_>) -> DeviceMessage {
        self.core.reply_to_scan(scan, &mut FixedClock(0))
    }
}

/// Bytes [`Firmware::poll`] reads at most per call (a stack buffer).
pub const POLL_CHUNK: usize = 64;

/// Encodes `reply` and writes it to `tx`.
fn send<W: Write>(reply: &DeviceMessage, tx: &mut W) -> Result<(), W::Error> {
    let mut frame = [0u8; MAX_REPLY_FRAME];
    // Cannot fail: every reply fits MAX_REPLY_FRAME (a test encodes the longest one).
    let Ok(n) = reply.encode(&mut frame) else {
        return Ok(());
    };
    // Not `Write::write_all`: it panics if `write` returns `Ok(0)` (which the trait forbids
    // for a non-empty buffer) or a count over the buffer's length. Here such a writer loses the
    // rest of the frame, which the host sees as a missing reply.
    let mut rest = frame.get(..n).unwrap_or(&[]);
    while !rest.is_empty() {
        match tx.write(rest)? {
            0 => break,
            written => rest = rest.get(written..).unwrap_or(&[]),
        }
    }
    Ok(())
}

impl<M: Model, const SENSOR_BEAMS: usize, const MODEL_BEAMS: usize>
    Core<M, SENSOR_BEAMS, MODEL_BEAMS>
{
    /// The reply to one CRC-checked payload, or `None` (counted) if it is not a valid message.
    fn handle<C: Clock>(&mut self, payload: &[u8], clock: &mut C) -> Option<DeviceMessage> {
        let message = match HostMessage::parse(payload) {
            Ok(message) => message,
            Err(error) => {
                self.stats.count_parse_error(error);
                return None;
            }
        };
        self.stats.frames_ok = self.stats.frames_ok.wrapping_add(1);
        Some(match message {
            HostMessage::Hello => DeviceMessage::ModelInfo {
                info: self.info,
                // SENSOR_BEAMS <= MAX_BEAMS (checked in `new`), so this never saturates.
                sensor_beams: u16::try_from(SENSOR_BEAMS).unwrap_or(u16::MAX),
            },
            HostMessage::GetStats => DeviceMessage::Stats(self.stats),
            HostMessage::GetActuator => {
                DeviceMessage::Actuator(self.actuator_state(clock.now_us()))
            }
            HostMessage::Scan(scan) => self.reply_to_scan(&scan, clock),
        })
    }

    fn actuator_state(&self, now_us: u64) -> ActuatorState {
        let watchdog = self.mapper.watchdog(now_us);
        ActuatorState {
            now_us,
            command: if watchdog.is_ok() {
                self.last_command
            } else {
                Command::NEUTRAL
            },
            fail_safe: fail_safe_code_of(watchdog.err().as_ref()),
            last_scan_us: self.last_scan_us.unwrap_or(u64::MAX),
        }
    }

    fn reply_to_scan<C: Clock>(&mut self, scan: &Scan<'_>, clock: &mut C) -> DeviceMessage {
        let now_us = clock.now_us();
        let seq = scan.header.seq;
        let reject = |stats: &mut Stats, reason| {
            stats.scans_rejected = stats.scans_rejected.wrapping_add(1);
            DeviceMessage::Rejected(Rejected { seq, reason })
        };
        if let Err(error) = self.prepare_input(scan) {
            return reject(&mut self.stats, error);
        }
        let start_us = clock.now_us();
        let outputs = self.model.predict(&self.input);
        let inference_us =
            u32::try_from(clock.now_us().saturating_sub(start_us)).unwrap_or(u32::MAX);
        let Some([steering_out, speed_out]) = outputs else {
            return reject(&mut self.stats, reject_reason::MODEL);
        };
        self.mapper.feed_scan(now_us);
        self.last_scan_us = Some(now_us);
        let out = self.mapper.command(steering_out, speed_out, now_us);
        self.last_command = out.command;
        self.record_inference(inference_us, out.fail_safe.is_some());
        DeviceMessage::Command(CommandReply {
            seq,
            command: out.command,
            fail_safe: fail_safe_code_of(out.fail_safe.as_ref()),
            outputs: [steering_out, speed_out],
            inference_us,
        })
    }

    /// Steps 1 to 4 of the module docs: the model's input from a scan, or a reject reason.
    fn prepare_input(&mut self, scan: &Scan<'_>) -> Result<(), u8> {
        if scan.ranges_mm.len() != SENSOR_BEAMS {
            return Err(reject_reason::BEAM_COUNT);
        }
        for (m, mm) in self.ranges_m.iter_mut().zip(scan.ranges_mm.iter()) {
            *m = protocol::range_from_mm(mm);
        }
        let h = &scan.header;
        self.pipeline
            .set_range_min_m(h.range_min_m)
            .map_err(|e| reject_reason_of(&e))?;
        let sensor = BeamLayout::new(SENSOR_BEAMS, h.angle_min_rad, h.angle_increment_rad);
        self.pipeline
            .process(&self.ranges_m, &sensor, &mut self.input)
            .map_err(|e| reject_reason_of(&e))?;
        let scale = self.contract.input_scale;
        self.input.iter_mut().for_each(|x| *x *= scale);
        Ok(())
    }

    fn record_inference(&mut self, inference_us: u32, fail_safe: bool) {
        let s = &mut self.stats;
        s.inferences = s.inferences.wrapping_add(1);
        if fail_safe {
            s.fail_safe_commands = s.fail_safe_commands.wrapping_add(1);
        }
        s.latency_last_us = inference_us;
        s.latency_min_us = if s.inferences == 1 {
            inference_us
        } else {
            s.latency_min_us.min(inference_us)
        };
        s.latency_max_us = s.latency_max_us.max(inference_us);
        self.latency_total_us = self.latency_total_us.wrapping_add(u64::from(inference_us));
        let mean = self
            .latency_total_us
            .checked_div(u64::from(s.inferences))
            .unwrap_or(0);
        s.latency_mean_us = u32::try_from(mean).unwrap_or(u32::MAX);
    }
}
