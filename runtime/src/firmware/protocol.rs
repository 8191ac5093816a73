//! The serial protocol between the car computer (the host) and a tinylidar board (the device).
//!
//! `no_std`, no allocation: usable on the device and from `std` host tools alike. Every message
//! is one frame; the host sends [`HostMessage`]s, the device answers each valid one with exactly
//! one [`DeviceMessage`] and stays silent on anything malformed (it only counts it, see
//! [`Stats`]).
//!
//! # Framing
//!
//! ```text
//! frame   = 0x00  COBS(payload ++ crc32_le(payload))  0x00
//! payload = version: u8 (= PROTOCOL_VERSION)  type: u8  body (little-endian fields)
//! ```
//!
//! - COBS (Consistent Overhead Byte Stuffing, Cheshire & Baker 1999) removes every 0x00 from the
//!   bytes between the delimiters, so 0x00 always marks a frame boundary and a receiver that lost
//!   bytes resynchronises at the next one. The leading 0x00 ends any partial frame a lost byte
//!   left behind, so the frame after a damaged one is never swallowed. Empty frames (two 0x00 in
//!   a row) are ignored.
//! - CRC-32 is the IEEE / zlib one (reflected polynomial 0xEDB88320, initial value and final XOR
//!   0xFFFFFFFF; `crc32(b"123456789") == 0xCBF43926`), over the payload, appended little-endian.
//! - A payload with another version byte is dropped (counted as `bad_version`), so host and device
//!   must agree on [`PROTOCOL_VERSION`]; a [`DeviceMessage::ModelInfo`] reply carries it in its
//!   header like every reply.
//! - Largest frame: [`MAX_FRAME`] bytes (a [`MAX_BEAMS`]-beam scan); longer ones are dropped
//!   (`too_long`).
//!
//! # Messages
//!
//! Offsets are in the payload (before COBS); all multi-byte fields are little-endian, `f32` is
//! IEEE 754 binary32. Every message has exactly the length given; any other length is dropped
//! (`bad_length`).
//!
//! Host to device:
//!
//! | type | message | offset | field | type | meaning |
//! |---|---|---|---|---|---|
//! | 0x01 | `Hello` | - | (no body; payload is 2 bytes) | | asks for `ModelInfo` |
//! | 0x02 | `Scan` | 2 | `seq` | u32 | echoed in the reply |
//! | | | 6 | `stamp_us` | u64 | host time of the scan, microseconds (informational) |
//! | | | 14 | `angle_min_rad` | f32 | angle of beam 0 (ROS `LaserScan` convention) |
//! | | | 18 | `angle_increment_rad` | f32 | angle between beams |
//! | | | 22 | `range_min_m` | f32 | ranges at or below this are invalid |
//! | | | 26 | `beams` | u16 | number of ranges, `n` |
//! | | | 28 | `ranges_mm` | u16 x n | ranges in millimetres, 0 = no return (see [`range_to_mm`]) |
//! | 0x03 | `GetStats` | - | (no body; payload is 2 bytes) | | asks for `Stats` |
//! | 0x04 | `GetActuator` | - | (no body; payload is 2 bytes) | | asks for `Actuator` |
//!
//! A `Scan` payload is `28 + 2 n` bytes. Device to host:
//!
//! | type | message | offset | field | type | meaning |
//! |---|---|---|---|---|---|
//! | 0x81 | `ModelInfo` | 2 | `sensor_beams` | u16 | beams a `Scan` must have |
//! | | | 4 | `input_len` | u16 | the model's input length |
//! | | | 6 | `decimation` | u8 | every n-th beam of the 1081-beam Hokuyo layout |
//! | | | 7 | `precision` | u8 | 0 = fp32, 1 = int8 ([`Precision`]) |
//! | | | 8 | `source_sha256` | 32 bytes | SHA-256 of the source ONNX model |
//! | | | 40 | `weights_sha256` | 32 bytes | SHA-256 of the generated weights file |
//! | | | 72 | `name_len` | u8 | at most [`MODEL_NAME_MAX`] |
//! | | | 73 | `name` | UTF-8 x name_len | the source model's file name |
//! | 0x82 | `Command` | 2 | `seq` | u32 | the scan's `seq` |
//! | | | 6 | `steering_rad` | f32 | commanded steering angle, left positive |
//! | | | 10 | `speed_mps` | f32 | commanded speed |
//! | | | 14 | `fail_safe` | u8 | 0, or why the command is neutral ([`fail_safe_code`](mod@fail_safe_code)) |
//! | | | 15 | `outputs` | f32 x 2 | the model's raw outputs (steering, speed) |
//! | | | 23 | `inference_us` | u32 | time spent in the model, device clock |
//! | 0x83 | `Stats` | 2 | 14 counters | u32 x 14 | in the order of the [`Stats`] fields |
//! | 0x84 | `Rejected` | 2 | `seq` | u32 | the scan's `seq` |
//! | | | 6 | `reason` | u8 | why the scan was refused ([`reject_reason`]) |
//! | 0x85 | `Actuator` | 2 | `now_us` | u64 | device clock when asked |
//! | | | 10 | `steering_rad` | f32 | what the servo gets now |
//! | | | 14 | `speed_mps` | f32 | what the ESC gets now |
//! | | | 18 | `fail_safe` | u8 | 0, or why it is neutral now (e.g. `SCAN_TIMEOUT`) |
//! | | | 19 | `last_scan_us` | u64 | device time the last valid scan was taken up; `u64::MAX` if none |
//!
//! Payload lengths: `ModelInfo` 73 + name_len, `Command` 27, `Stats` 58, `Rejected` 7,
//! `Actuator` 27.
//!
//! # Use
//!
//! The host encodes with [`encode_scan`] (or [`HostMessage::encode`]) and decodes replies with a
//! [`FrameDecoder`] and [`DeviceMessage::parse`]; the device does the reverse
//! ([`Firmware`](super::Firmware) does all of it).
//!
//! ```
//! use tinylidar_runtime::firmware::protocol::*;
//!
//! let mut frame = [0u8; MAX_FRAME];
//! let header = ScanHeader::new(7, 1_000, -2.356_194_5, 0.004_363_323, 0.06);
//! let n = encode_scan(&header, &[1500, 0, 2250], &mut frame).unwrap();
//!
//! let mut decoder = FrameDecoder::new();
//! let mut bytes = &frame[..n];
//! let payload = decoder.decode(&mut bytes).unwrap().unwrap();
//! let HostMessage::Scan(scan) = HostMessage::parse(payload).unwrap() else { panic!() };
//! assert_eq!(scan.header, header);
//! assert_eq!(scan.ranges_mm.iter().collect::<Vec<_>>(), [1500, 0, 2250]);
//! ```

use core::fmt;

use crate::command::Command;
use crate::error::{FailSafe, ScanError};

/// The version byte every payload starts with.
pub const PROTOCOL_VERSION: u8 = 1;
/// The frame delimiter.
pub const DELIMITER: u8 = 0x00;
/// Bytes of the payload header: version and message type.
pub const HEADER_LEN: usize = 2;
/// Bytes of the CRC-32 after the payload.
pub const CRC_LEN: usize = 4;
/// Most beams a `Scan` may carry (the Hokuyo UST-10LX's 1081).
pub const MAX_BEAMS: usize = crate::contract::HOKUYO_UST10LX.beams;
/// Payload bytes of a `Scan` before its ranges.
pub const SCAN_FIXED_LEN: usize = 28;
/// Longest payload: a `Scan` of [`MAX_BEAMS`] beams.
pub const MAX_PAYLOAD: usize = SCAN_FIXED_LEN + 2 * MAX_BEAMS;
/// Longest model name in `ModelInfo`, bytes.
pub const MODEL_NAME_MAX: usize = 32;
/// Payload bytes of `ModelInfo` before the name.
pub const MODEL_INFO_FIXED_LEN: usize = 73;
/// Payload bytes of `Command`.
pub const COMMAND_LEN: usize = 27;
/// Payload bytes of `Stats`.
pub const STATS_LEN: usize = HEADER_LEN + 4 * Stats::COUNTERS;
/// Payload bytes of `Rejected`.
pub const REJECTED_LEN: usize = 7;
/// Payload bytes of `Actuator`.
pub const ACTUATOR_LEN: usize = 27;
/// Longest device-to-host payload (`ModelInfo` with a full name).
pub const MAX_REPLY_PAYLOAD: usize = MODEL_INFO_FIXED_LEN + MODEL_NAME_MAX;

/// COBS adds one code byte per started run of 254 non-zero bytes (and one at the start).
const COBS_MAX_RUN: usize = 254;

/// Bytes of a whole frame (both delimiters included) for a payload of `payload_len` bytes, at most.
pub const fn max_frame_len(payload_len: usize) -> usize {
    let stuffed = payload_len.saturating_add(CRC_LEN);
    // Code bytes, then the two delimiters.
    let codes = match stuffed.checked_div(COBS_MAX_RUN) {
        Some(full_runs) => full_runs.saturating_add(1),
        None => stuffed,
    };
    stuffed.saturating_add(codes).saturating_add(2)
}

/// Longest frame on the wire, both delimiters included (a [`MAX_BEAMS`]-beam scan).
pub const MAX_FRAME: usize = max_frame_len(MAX_PAYLOAD);
/// Longest device-to-host frame: a transmit buffer of this size holds any reply.
pub const MAX_REPLY_FRAME: usize = max_frame_len(MAX_REPLY_PAYLOAD);
/// Bytes a [`FrameDecoder`] holds: the longest payload and its CRC.
pub const MAX_DECODED: usize = MAX_PAYLOAD + CRC_LEN;

/// Message type bytes (payload offset 1).
pub mod message_type {
    /// Host -> device: ask for `ModelInfo`.
    pub const HELLO: u8 = 0x01;
    /// Host -> device: one scan, answered by `Command` or `Rejected`.
    pub const SCAN: u8 = 0x02;
    /// Host -> device: ask for `Stats`.
    pub const GET_STATS: u8 = 0x03;
    /// Host -> device: ask for `Actuator`.
    pub const GET_ACTUATOR: u8 = 0x04;
    /// Device -> host: the model the board runs.
    pub const MODEL_INFO: u8 = 0x81;
    /// Device -> host: the command for a scan.
    pub const COMMAND: u8 = 0x82;
    /// Device -> host: the counters.
    pub const STATS: u8 = 0x83;
    /// Device -> host: a scan the pipeline refused.
    pub const REJECTED: u8 = 0x84;
    /// Device -> host: what the actuators get now.
    pub const ACTUATOR: u8 = 0x85;
}

/// `Rejected.reason` values: why the device refused a scan (it sent no command for it, and the
/// fail-safe watchdog was not fed).
pub mod reject_reason {
    /// The scan's beam count is not the board's `sensor_beams` (see `ModelInfo`).
    pub const BEAM_COUNT: u8 = 1;
    /// No range of the scan is valid (all 0 or at or below `range_min_m`).
    pub const NO_VALID_BEAM: u8 = 2;
    /// `angle_min_rad` or `angle_increment_rad` is not finite or out of range.
    pub const LAYOUT: u8 = 3;
    /// `range_min_m` is not finite, negative, or not below the model's clip range.
    pub const RANGE_MIN: u8 = 4;
    /// The model refused its input (a firmware bug: the input length did not match).
    pub const MODEL: u8 = 5;
    /// Any other pipeline error.
    pub const OTHER: u8 = 255;
}

/// The `reject_reason` code of a pipeline error.
pub fn reject_reason_of(error: &ScanError) -> u8 {
    match error {
        ScanError::ScanLength { .. } | ScanError::SensorBeams { .. } => reject_reason::BEAM_COUNT,
        ScanError::NoValidBeam { .. } => reject_reason::NO_VALID_BEAM,
        ScanError::LayoutBeams { .. }
        | ScanError::LayoutAngleMin { .. }
        | ScanError::LayoutIncrement { .. } => reject_reason::LAYOUT,
        ScanError::RangeMin { .. } | ScanError::RangeMax { .. } => reject_reason::RANGE_MIN,
        ScanError::OutputLength { .. }
        | ScanError::OutOfViewFill { .. }
        | ScanError::Decimation { .. } => reject_reason::OTHER,
    }
}

/// `Command.fail_safe` values.
pub mod fail_safe_code {
    /// The command is the model's, mapped and clamped.
    pub const NONE: u8 = 0;
    /// No valid scan yet (only in `Actuator`: a `Command` always follows a valid scan).
    pub const NO_SCAN_YET: u8 = 1;
    /// The last valid scan is older than the timeout (only in `Actuator`).
    pub const SCAN_TIMEOUT: u8 = 2;
    /// The device clock went backwards.
    pub const CLOCK_WENT_BACKWARDS: u8 = 3;
    /// A model output was NaN or infinite: the command is neutral.
    pub const NON_FINITE_OUTPUT: u8 = 4;
}

/// The [`fail_safe_code`](mod@fail_safe_code) of a fail-safe reason (`None` -> [`fail_safe_code::NONE`]).
pub fn fail_safe_code_of(reason: Option<&FailSafe>) -> u8 {
    match reason {
        None => fail_safe_code::NONE,
        Some(FailSafe::NoScanYet) => fail_safe_code::NO_SCAN_YET,
        Some(FailSafe::ScanTimeout { .. }) => fail_safe_code::SCAN_TIMEOUT,
        Some(FailSafe::ClockWentBackwards { .. }) => fail_safe_code::CLOCK_WENT_BACKWARDS,
        Some(FailSafe::NonFiniteOutput { .. }) => fail_safe_code::NON_FINITE_OUTPUT,
    }
}

/// Millimetres per metre: ranges travel as whole millimetres.
pub const MM_PER_M: f32 = 1000.0;

/// A range in metres as the protocol's millimetres, for the host side: rounded to the nearest
/// millimetre, saturating at 65.535 m; NaN, infinities, zero and negative ranges become 0
/// ("no return"), which the device treats as invalid.
pub fn range_to_mm(range_m: f32) -> u16 {
    if !(range_m.is_finite() && range_m > 0.0) {
        return 0;
    }
    // `as` saturates; +0.5 then truncation rounds half up for positive values.
    (range_m * MM_PER_M + 0.5) as u16
}

/// A protocol range in metres, as the device computes it: `mm / 1000` in `f32` (exactly
/// rounded); 0 stays 0.0, an invalid range.
pub fn range_from_mm(mm: u16) -> f32 {
    f32::from(mm) / MM_PER_M
}

// ---------------------------------------------------------------------------------------------
// CRC-32

/// Reflected IEEE 802.3 polynomial.
const CRC32_POLY: u32 = 0xEDB8_8320;

/// The byte-wise table of the reflected CRC-32 (1 KiB of flash, one lookup per byte).
static CRC32_TABLE: [u32; 256] = crc32_table();

// Evaluated at compile time; `n < 256` by the loop condition (`get_mut` is not `const`).
#[allow(clippy::indexing_slicing)]
const fn crc32_table() -> [u32; 256] {
    let mut table = [0u32; 256];
    let mut n = 0;
    while n < 256 {
        let mut c = n as u32;
        let mut bit = 0u32;
        while bit < 8 {
            c = if c & 1 != 0 {
                CRC32_POLY ^ (c >> 1)
            } else {
                c >> 1
            };
            bit = bit.wrapping_add(1);
        }
        table[n] = c;
        n = n.wrapping_add(1);
    }
    table
}

/// A running CRC-32 (IEEE / zlib).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Crc32(u32);

impl Default for Crc32 {
    fn default() -> Self {
        Self::new()
    }
}

impl Crc32 {
    /// The CRC of no bytes so far.
    pub const fn new() -> Self {
        Crc32(0xFFFF_FFFF)
    }
    /// Adds bytes.
    pub fn update(&mut self, bytes: &[u8]) {
        for &b in bytes {
            let index = usize::from((self.0 as u8) ^ b);
            self.0 = CRC32_TABLE.get(index).copied().unwrap_or(0) ^ (self.0 >> 8);
        }
    }
    /// The CRC of the bytes added.
    pub const fn finish(self) -> u32 {
        !self.0
    }
}

/// CRC-32 (IEEE / zlib) of `bytes`.
pub fn crc32(bytes: &[u8]) -> u32 {
    let mut crc = Crc32::new();
    crc.update(bytes);
    crc.finish()
}

// ---------------------------------------------------------------------------------------------
// Encoding

/// Why a frame could not be encoded.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[non_exhaustive]
pub enum EncodeError {
    /// The output buffer is too small; [`max_frame_len`] of the payload length always suffices.
    BufferTooSmall {
        /// Length of the buffer passed in.
        capacity: usize,
    },
    /// A scan has more than [`MAX_BEAMS`] ranges (a device could not receive it).
    TooManyBeams {
        /// The scan's beam count.
        beams: usize,
    },
    /// A model name longer than [`MODEL_NAME_MAX`] bytes.
    NameTooLong {
        /// Its length in bytes.
        len: usize,
    },
}

impl fmt::Display for EncodeError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            EncodeError::BufferTooSmall { capacity } => {
                write!(f, "a {capacity}-byte buffer is too small for the frame")
            }
            EncodeError::TooManyBeams { beams } => {
                write!(
                    f,
                    "a scan of {beams} beams is over the protocol's {MAX_BEAMS}"
                )
            }
            EncodeError::NameTooLong { len } => {
                write!(f, "a model name of {len} bytes is over {MODEL_NAME_MAX}")
            }
        }
    }
}

impl core::error::Error for EncodeError {}

/// Writes one frame into a buffer: COBS-stuffs the bytes pushed and keeps their CRC.
struct FrameWriter<'a> {
    out: &'a mut [u8],
    /// Next byte to write.
    pos: usize,
    /// Where the code byte of the current COBS block goes.
    code_pos: usize,
    /// Code of the current block: 1 + its non-zero bytes so far.
    code: u8,
    crc: Crc32,
}

impl<'a> FrameWriter<'a> {
    /// Largest COBS code: a block of 254 non-zero bytes with no zero after it.
    const FULL_BLOCK: u8 = 0xFF;

    /// Starts a frame (the leading delimiter) with `message_type`'s header.
    fn start(out: &'a mut [u8], message_type: u8) -> Result<Self, EncodeError> {
        let capacity = out.len();
        match out.first_mut() {
            Some(first) => *first = DELIMITER,
            None => return Err(EncodeError::BufferTooSmall { capacity }),
        }
        let mut w = FrameWriter {
            out,
            pos: 2,
            code_pos: 1,
            code: 1,
            crc: Crc32::new(),
        };
        w.bytes(&[PROTOCOL_VERSION, message_type])?;
        Ok(w)
    }

    fn put(&mut self, at: usize, byte: u8) -> Result<(), EncodeError> {
        let capacity = self.out.len();
        let slot = self
            .out
            .get_mut(at)
            .ok_or(EncodeError::BufferTooSmall { capacity })?;
        *slot = byte;
        Ok(())
    }

    /// Ends the current COBS block with its code and opens the next one at `pos`.
    fn close_block(&mut self) -> Result<(), EncodeError> {
        self.put(self.code_pos, self.code)?;
        self.code_pos = self.pos;
        self.pos = self.pos.saturating_add(1);
        self.code = 1;
        Ok(())
    }

    /// Stuffs one byte, not touching the CRC.
    fn stuff(&mut self, byte: u8) -> Result<(), EncodeError> {
        if byte == 0 {
            return self.close_block();
        }
        self.put(self.pos, byte)?;
        self.pos = self.pos.saturating_add(1);
        self.code = self.code.saturating_add(1);
        if self.code == Self::FULL_BLOCK {
            self.close_block()?;
        }
        Ok(())
    }

    /// Adds payload bytes.
    fn bytes(&mut self, bytes: &[u8]) -> Result<(), EncodeError> {
        self.crc.update(bytes);
        bytes.iter().try_for_each(|&b| self.stuff(b))
    }

    fn u8(&mut self, v: u8) -> Result<(), EncodeError> {
        self.bytes(&[v])
    }
    fn u16(&mut self, v: u16) -> Result<(), EncodeError> {
        self.bytes(&v.to_le_bytes())
    }
    fn u32(&mut self, v: u32) -> Result<(), EncodeError> {
        self.bytes(&v.to_le_bytes())
    }
    fn u64(&mut self, v: u64) -> Result<(), EncodeError> {
        self.bytes(&v.to_le_bytes())
    }
    fn f32(&mut self, v: f32) -> Result<(), EncodeError> {
        self.bytes(&v.to_le_bytes())
    }

    /// Appends the CRC, closes the last block, writes the end delimiter; returns the frame length.
    fn finish(mut self) -> Result<usize, EncodeError> {
        let crc = self.crc.finish();
        crc.to_le_bytes().iter().try_for_each(|&b| self.stuff(b))?;
        self.put(self.code_pos, self.code)?;
        self.put(self.pos, DELIMITER)?;
        Ok(self.pos.saturating_add(1))
    }
}

// ---------------------------------------------------------------------------------------------
// Decoding

/// Why a received frame was dropped.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[non_exhaustive]
pub enum FrameError {
    /// The COBS structure is broken: a block is cut short by the delimiter.
    Cobs,
    /// The CRC does not match, or the frame is too short to hold one.
    Crc,
    /// The frame is longer than [`MAX_DECODED`] bytes after unstuffing.
    TooLong,
}

impl fmt::Display for FrameError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            FrameError::Cobs => "broken COBS stuffing",
            FrameError::Crc => "CRC mismatch",
            FrameError::TooLong => "frame too long",
        })
    }
}

impl core::error::Error for FrameError {}

/// Reassembles frames from received bytes: unstuffs COBS as the bytes arrive, and at each
/// delimiter yields the payload if the CRC matches, or the reason it was dropped. Any error
/// resynchronises at the next 0x00. Holds [`MAX_DECODED`] bytes.
#[derive(Debug, Clone)]
pub struct FrameDecoder {
    buf: [u8; MAX_DECODED],
    /// Unstuffed bytes in `buf`.
    len: usize,
    /// Data bytes left in the current COBS block (0: the next byte is a code byte).
    remaining: u8,
    /// The current block ends with an implied zero, written if another block follows.
    zero_pending: bool,
    /// A byte arrived since the last delimiter.
    started: bool,
    /// The frame overflowed `buf`: skip to the next delimiter.
    overflowed: bool,
}

impl Default for FrameDecoder {
    fn default() -> Self {
        Self::new()
    }
}

impl FrameDecoder {
    /// A decoder waiting for a frame.
    pub const fn new() -> Self {
        FrameDecoder {
            buf: [0; MAX_DECODED],
            len: 0,
            remaining: 0,
            zero_pending: false,
            started: false,
            overflowed: false,
        }
    }

    /// Forgets any partial frame.
    pub fn reset(&mut self) {
        self.len = 0;
        self.remaining = 0;
        self.zero_pending = false;
        self.started = false;
        self.overflowed = false;
    }

    fn store(&mut self, byte: u8) {
        match self.buf.get_mut(self.len) {
            Some(slot) => {
                *slot = byte;
                self.len = self.len.saturating_add(1);
            }
            None => self.overflowed = true,
        }
    }

    /// Takes one byte. At a delimiter that ends a non-empty frame, returns the CRC-checked
    /// payload (CRC removed) or why the frame was dropped; otherwise `None`.
    pub fn push(&mut self, byte: u8) -> Option<Result<&[u8], FrameError>> {
        if byte != DELIMITER {
            self.started = true;
            if self.overflowed {
                return None;
            }
            if self.remaining == 0 {
                // A code byte: the previous block's implied zero is real, since a block follows.
                if self.zero_pending {
                    self.store(0);
                }
                self.remaining = byte.saturating_sub(1);
                self.zero_pending = byte != FrameWriter::FULL_BLOCK;
            } else {
                self.store(byte);
                self.remaining = self.remaining.saturating_sub(1);
            }
            return None;
        }
        // A delimiter: the frame (if any) is complete.
        let (started, overflowed, remaining, len) =
            (self.started, self.overflowed, self.remaining, self.len);
        self.reset();
        if !started {
            return None;
        }
        if overflowed {
            return Some(Err(FrameError::TooLong));
        }
        if remaining != 0 {
            return Some(Err(FrameError::Cobs));
        }
        let Some(payload_len) = len.checked_sub(CRC_LEN) else {
            return Some(Err(FrameError::Crc));
        };
        let (payload, crc) = self.buf.get(..len)?.split_at(payload_len);
        let expected = crc.first_chunk::<CRC_LEN>().map(|c| u32::from_le_bytes(*c));
        if expected != Some(crc32(payload)) {
            return Some(Err(FrameError::Crc));
        }
        Some(Ok(payload))
    }

    /// Takes bytes from the front of `bytes` up to and including the end of the next complete
    /// frame and returns that frame's outcome (as [`push`](Self::push)); `None` once `bytes` is
    /// used up with no frame completed (a partial frame stays buffered for the next call).
    pub fn decode(&mut self, bytes: &mut &[u8]) -> Option<Result<&[u8], FrameError>> {
        // Find the frame end first so the borrow of `self` in the result is the only one.
        while let Some((&byte, rest)) = bytes.split_first() {
            *bytes = rest;
            if byte == DELIMITER && self.started {
                return self.push(byte);
            }
            let _ = self.push(byte);
        }
        None
    }
}

/// Reads little-endian fields from the front of a payload.
struct Reader<'a>(&'a [u8]);

impl<'a> Reader<'a> {
    fn take<const N: usize>(&mut self) -> Result<[u8; N], ParseError> {
        let (head, rest) = self
            .0
            .split_first_chunk::<N>()
            .ok_or(ParseError::BadLength)?;
        self.0 = rest;
        Ok(*head)
    }
    fn u8(&mut self) -> Result<u8, ParseError> {
        self.take::<1>().map(|[b]| b)
    }
    fn u16(&mut self) -> Result<u16, ParseError> {
        self.take().map(u16::from_le_bytes)
    }
    fn u32(&mut self) -> Result<u32, ParseError> {
        self.take().map(u32::from_le_bytes)
    }
    fn u64(&mut self) -> Result<u64, ParseError> {
        self.take().map(u64::from_le_bytes)
    }
    fn f32(&mut self) -> Result<f32, ParseError> {
        self.take().map(f32::from_le_bytes)
    }
    fn slice(&mut self, len: usize) -> Result<&'a [u8], ParseError> {
        if len > self.0.len() {
            return Err(ParseError::BadLength);
        }
        let (head, rest) = self.0.split_at(len);
        self.0 = rest;
        Ok(head)
    }
    /// The header; checks the version.
    fn header(payload: &'a [u8]) -> Result<(u8, Self), ParseError> {
        let mut r = Reader(payload);
        let version = r.u8()?;
        let message_type = r.u8()?;
        if version != PROTOCOL_VERSION {
            return Err(ParseError::BadVersion { version });
        }
        Ok((message_type, r))
    }
    /// Succeeds if every byte was read.
    fn end(&self) -> Result<(), ParseError> {
        if self.0.is_empty() {
            Ok(())
        } else {
            Err(ParseError::BadLength)
        }
    }
}

/// Why a CRC-checked payload is not a valid message.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[non_exhaustive]
pub enum ParseError {
    /// The version byte is not [`PROTOCOL_VERSION`].
    BadVersion {
        /// The version received.
        version: u8,
    },
    /// The message type is not one this side receives.
    UnknownType {
        /// The type byte received.
        message_type: u8,
    },
    /// The payload is not the message's length.
    BadLength,
    /// A field holds a value outside its set (a `precision` byte, a non-UTF-8 name).
    BadValue,
}

impl fmt::Display for ParseError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            ParseError::BadVersion { version } => {
                write!(f, "protocol version {version}, expected {PROTOCOL_VERSION}")
            }
            ParseError::UnknownType { message_type } => {
                write!(f, "unknown message type {message_type:#04x}")
            }
            ParseError::BadLength => f.write_str("payload length does not match the message"),
            ParseError::BadValue => f.write_str("a field holds an invalid value"),
        }
    }
}

impl core::error::Error for ParseError {}

// ---------------------------------------------------------------------------------------------
// Messages

/// The fixed fields of a `Scan` message.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct ScanHeader {
    /// Sequence number, echoed in the reply.
    pub seq: u32,
    /// Host time of the scan, microseconds (informational: the device's watchdog uses its own clock).
    pub stamp_us: u64,
    /// Angle of beam 0, radians.
    pub angle_min_rad: f32,
    /// Angle between beams, radians.
    pub angle_increment_rad: f32,
    /// Ranges at or below this are invalid, metres.
    pub range_min_m: f32,
}

impl ScanHeader {
    /// A header from its fields.
    pub const fn new(
        seq: u32,
        stamp_us: u64,
        angle_min_rad: f32,
        angle_increment_rad: f32,
        range_min_m: f32,
    ) -> Self {
        ScanHeader {
            seq,
            stamp_us,
            angle_min_rad,
            angle_increment_rad,
            range_min_m,
        }
    }
}

/// A scan's ranges as received: little-endian `u16` millimetres, read in place.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct RangesMm<'a>(&'a [u8]);

impl<'a> RangesMm<'a> {
    /// Number of ranges.
    pub fn len(&self) -> usize {
        self.0.len() / 2
    }
    /// Whether there are none.
    pub fn is_empty(&self) -> bool {
        self.0.is_empty()
    }
    /// The ranges in order, millimetres.
    pub fn iter(&self) -> impl Iterator<Item = u16> + 'a {
        self.0
            .chunks_exact(2)
            .filter_map(|c| c.first_chunk::<2>())
            .map(|c| u16::from_le_bytes(*c))
    }
}

/// A received `Scan` message.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Scan<'a> {
    /// Its fixed fields.
    pub header: ScanHeader,
    /// Its ranges.
    pub ranges_mm: RangesMm<'a>,
}

/// Numeric precision of the model a board runs.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[non_exhaustive]
pub enum Precision {
    /// 32-bit float weights and activations.
    Fp32,
    /// int8 weights and activations (TFLite scheme).
    Int8,
}

impl Precision {
    /// The wire byte.
    pub const fn code(self) -> u8 {
        match self {
            Precision::Fp32 => 0,
            Precision::Int8 => 1,
        }
    }
    /// From the wire byte.
    pub const fn from_code(code: u8) -> Option<Self> {
        match code {
            0 => Some(Precision::Fp32),
            1 => Some(Precision::Int8),
            _ => None,
        }
    }
}

/// A model name of at most [`MODEL_NAME_MAX`] bytes of UTF-8, stored inline.
#[derive(Clone, Copy, PartialEq, Eq)]
pub struct ModelName {
    bytes: [u8; MODEL_NAME_MAX],
    len: u8,
}

impl ModelName {
    /// `name`, cut at the last character boundary within [`MODEL_NAME_MAX`] bytes.
    pub fn new(name: &str) -> Self {
        let mut len = name.len().min(MODEL_NAME_MAX);
        while !name.is_char_boundary(len) {
            len = len.saturating_sub(1);
        }
        let mut bytes = [0u8; MODEL_NAME_MAX];
        if let (Some(dst), Some(src)) = (bytes.get_mut(..len), name.as_bytes().get(..len)) {
            dst.copy_from_slice(src);
        }
        ModelName {
            bytes,
            len: u8::try_from(len).unwrap_or(0),
        }
    }
    /// The name.
    pub fn as_str(&self) -> &str {
        let bytes = self.bytes.get(..usize::from(self.len)).unwrap_or(&[]);
        core::str::from_utf8(bytes).unwrap_or("")
    }
}

impl fmt::Debug for ModelName {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Debug::fmt(self.as_str(), f)
    }
}

#[cfg(feature = "defmt")]
impl defmt::Format for ModelName {
    fn format(&self, f: defmt::Formatter<'_>) {
        defmt::write!(f, "{=str}", self.as_str())
    }
}

/// What a board says about its model (`ModelInfo`, without the board's `sensor_beams`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct ModelInfo {
    /// SHA-256 of the source ONNX model.
    pub source_sha256: [u8; 32],
    /// SHA-256 of the generated weights file.
    pub weights_sha256: [u8; 32],
    /// The model's input length.
    pub input_len: u16,
    /// Every n-th beam of the Hokuyo layout.
    pub decimation: u8,
    /// fp32 or int8.
    pub precision: Precision,
    /// The source model's file name.
    pub name: ModelName,
}

/// A 64-digit hex SHA-256 (as the generated modules' `SOURCE_SHA256`) as bytes; `None` if it is
/// not 64 hex digits. `const`, so a driver can turn the module's constant into bytes at compile time.
// `const` rules out `get_mut`; `i < 32` by the loop condition.
#[allow(clippy::indexing_slicing)]
pub const fn sha256_from_hex(hex: &str) -> Option<[u8; 32]> {
    const fn digit(c: u8) -> Option<u8> {
        // Within each matched range the subtraction cannot wrap.
        match c {
            b'0'..=b'9' => Some(c.wrapping_sub(b'0')),
            b'a'..=b'f' => Some(c.wrapping_sub(b'a').wrapping_add(10)),
            b'A'..=b'F' => Some(c.wrapping_sub(b'A').wrapping_add(10)),
            _ => None,
        }
    }
    let mut rest = hex.as_bytes();
    if rest.len() != 64 {
        return None;
    }
    let mut out = [0u8; 32];
    let mut i = 0;
    while let Some(([hi, lo], tail)) = rest.split_first_chunk::<2>() {
        let (Some(hi), Some(lo)) = (digit(*hi), digit(*lo)) else {
            return None;
        };
        if i < out.len() {
            out[i] = (hi << 4) | lo;
        }
        i = i.wrapping_add(1);
        rest = tail;
    }
    Some(out)
}

/// The device's reply to a valid scan.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct CommandReply {
    /// The scan's `seq`.
    pub seq: u32,
    /// The command (neutral when `fail_safe` is not 0).
    pub command: Command,
    /// [`fail_safe_code`](mod@fail_safe_code): 0, or why the command is neutral.
    pub fail_safe: u8,
    /// The model's raw outputs (steering, speed), before mapping.
    pub outputs: [f32; 2],
    /// Time spent in the model, device microseconds (saturating).
    pub inference_us: u32,
}

impl CommandReply {
    /// Whether `self` and `other` are the same decision: equal `seq` and `fail_safe`, and every
    /// float bit for bit; `inference_us` (a timing) is ignored. What a hardware-in-the-loop check
    /// compares a board's reply with.
    pub fn same_decision(&self, other: &CommandReply) -> bool {
        let bits = |r: &CommandReply| {
            [
                r.command.steering_rad.to_bits(),
                r.command.speed_mps.to_bits(),
                r.outputs[0].to_bits(),
                r.outputs[1].to_bits(),
            ]
        };
        self.seq == other.seq && self.fail_safe == other.fail_safe && bits(self) == bits(other)
    }
}

/// What the servo and ESC get at `now_us` (the reply to `GetActuator`).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct ActuatorState {
    /// Device clock when the state was read, microseconds.
    pub now_us: u64,
    /// The command in force (neutral when `fail_safe` is not 0).
    pub command: Command,
    /// [`fail_safe_code`](mod@fail_safe_code): 0, or why the actuators are neutral.
    pub fail_safe: u8,
    /// Device time the last valid scan was taken up; `u64::MAX` if there was none.
    pub last_scan_us: u64,
}

/// A scan the device refused.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Rejected {
    /// The scan's `seq`.
    pub seq: u32,
    /// [`reject_reason`] code.
    pub reason: u8,
}

/// The device's counters (all wrap at `u32::MAX`). On the wire in field order.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Stats {
    /// Frames with a good CRC that parsed as a message (each got a reply).
    pub frames_ok: u32,
    /// Frames dropped for a CRC mismatch (or too short to hold a CRC).
    pub bad_crc: u32,
    /// Frames dropped for broken COBS stuffing.
    pub bad_cobs: u32,
    /// Frames dropped for being longer than [`MAX_FRAME`].
    pub too_long: u32,
    /// Payloads dropped for another protocol version.
    pub bad_version: u32,
    /// Payloads dropped for an unknown message type.
    pub unknown_type: u32,
    /// Payloads dropped for a wrong length.
    pub bad_length: u32,
    /// Scans answered with `Rejected`.
    pub scans_rejected: u32,
    /// Model runs (scans answered with `Command`).
    pub inferences: u32,
    /// `Command` replies with a fail-safe (non-finite model output).
    pub fail_safe_commands: u32,
    /// Inference time of the last model run, microseconds.
    pub latency_last_us: u32,
    /// Shortest inference time, microseconds (0 before the first run).
    pub latency_min_us: u32,
    /// Longest inference time, microseconds.
    pub latency_max_us: u32,
    /// Mean inference time over all runs, microseconds (rounded down).
    pub latency_mean_us: u32,
}

impl Stats {
    /// Number of `u32` counters on the wire.
    pub const COUNTERS: usize = 14;

    fn to_array(self) -> [u32; Self::COUNTERS] {
        [
            self.frames_ok,
            self.bad_crc,
            self.bad_cobs,
            self.too_long,
            self.bad_version,
            self.unknown_type,
            self.bad_length,
            self.scans_rejected,
            self.inferences,
            self.fail_safe_commands,
            self.latency_last_us,
            self.latency_min_us,
            self.latency_max_us,
            self.latency_mean_us,
        ]
    }

    fn from_array(c: [u32; Self::COUNTERS]) -> Self {
        let [frames_ok, bad_crc, bad_cobs, too_long, bad_version, unknown_type, bad_length, scans_rejected, inferences, fail_safe_commands, latency_last_us, latency_min_us, latency_max_us, latency_mean_us] =
            c;
        Stats {
            frames_ok,
            bad_crc,
            bad_cobs,
            too_long,
            bad_version,
            unknown_type,
            bad_length,
            scans_rejected,
            inferences,
            fail_safe_commands,
            latency_last_us,
            latency_min_us,
            latency_max_us,
            latency_mean_us,
        }
    }

    /// Frames and payloads dropped for any reason (the sum of the drop counters).
    pub fn dropped(&self) -> u32 {
        [
            self.bad_crc,
            self.bad_cobs,
            self.too_long,
            self.bad_version,
            self.unknown_type,
            self.bad_length,
        ]
        .iter()
        .fold(0u32, |sum, &c| sum.wrapping_add(c))
    }

    /// Counts a dropped frame.
    pub fn count_frame_error(&mut self, error: FrameError) {
        let counter = match error {
            FrameError::Cobs => &mut self.bad_cobs,
            FrameError::Crc => &mut self.bad_crc,
            FrameError::TooLong => &mut self.too_long,
        };
        *counter = counter.wrapping_add(1);
    }

    /// Counts a dropped payload.
    pub fn count_parse_error(&mut self, error: ParseError) {
        let counter = match error {
            ParseError::BadVersion { .. } => &mut self.bad_version,
            ParseError::UnknownType { .. } => &mut self.unknown_type,
            ParseError::BadLength | ParseError::BadValue => &mut self.bad_length,
        };
        *counter = counter.wrapping_add(1);
    }
}

/// A message from the host to the device.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum HostMessage<'a> {
    /// Asks for `ModelInfo`.
    Hello,
    /// One scan.
    Scan(Scan<'a>),
    /// Asks for `Stats`.
    GetStats,
    /// Asks for `Actuator`.
    GetActuator,
}

impl<'a> HostMessage<'a> {
    /// Parses a CRC-checked payload (as a [`FrameDecoder`] yields it).
    pub fn parse(payload: &'a [u8]) -> Result<Self, ParseError> {
        let (message_type, mut r) = Reader::header(payload)?;
        let message = match message_type {
            message_type::HELLO => HostMessage::Hello,
            message_type::GET_STATS => HostMessage::GetStats,
            message_type::GET_ACTUATOR => HostMessage::GetActuator,
            message_type::SCAN => {
                let header = ScanHeader {
                    seq: r.u32()?,
                    stamp_us: r.u64()?,
                    angle_min_rad: r.f32()?,
                    angle_increment_rad: r.f32()?,
                    range_min_m: r.f32()?,
                };
                let beams = usize::from(r.u16()?);
                let ranges = r.slice(beams.saturating_mul(2))?;
                HostMessage::Scan(Scan {
                    header,
                    ranges_mm: RangesMm(ranges),
                })
            }
            other => {
                return Err(ParseError::UnknownType {
                    message_type: other,
                })
            }
        };
        r.end()?;
        Ok(message)
    }

    /// Writes the message as a whole frame into `out`; returns the frame's length.
    pub fn encode(&self, out: &mut [u8]) -> Result<usize, EncodeError> {
        match self {
            HostMessage::Hello => FrameWriter::start(out, message_type::HELLO)?.finish(),
            HostMessage::GetStats => FrameWriter::start(out, message_type::GET_STATS)?.finish(),
            HostMessage::GetActuator => {
                FrameWriter::start(out, message_type::GET_ACTUATOR)?.finish()
            }
            HostMessage::Scan(scan) => {
                let mut w = start_scan(out, &scan.header, scan.ranges_mm.len())?;
                w.bytes(scan.ranges_mm.0)?;
                w.finish()
            }
        }
    }
}

fn start_scan<'o>(
    out: &'o mut [u8],
    h: &ScanHeader,
    beams: usize,
) -> Result<FrameWriter<'o>, EncodeError> {
    let count = u16::try_from(beams)
        .ok()
        .filter(|_| beams <= MAX_BEAMS)
        .ok_or(EncodeError::TooManyBeams { beams })?;
    let mut w = FrameWriter::start(out, message_type::SCAN)?;
    w.u32(h.seq)?;
    w.u64(h.stamp_us)?;
    w.f32(h.angle_min_rad)?;
    w.f32(h.angle_increment_rad)?;
    w.f32(h.range_min_m)?;
    w.u16(count)?;
    Ok(w)
}

/// Writes a `Scan` frame from a header and ranges in millimetres into `out` (a [`MAX_FRAME`]
/// buffer always suffices); returns the frame's length. The host side's main encoder.
pub fn encode_scan(
    header: &ScanHeader,
    ranges_mm: &[u16],
    out: &mut [u8],
) -> Result<usize, EncodeError> {
    let mut w = start_scan(out, header, ranges_mm.len())?;
    ranges_mm.iter().try_for_each(|&mm| w.u16(mm))?;
    w.finish()
}

/// A message from the device to the host.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub enum DeviceMessage {
    /// The reply to `Hello`.
    ModelInfo {
        /// The model.
        info: ModelInfo,
        /// Beams a `Scan` must have (the firmware's `SENSOR_BEAMS`).
        sensor_beams: u16,
    },
    /// The reply to a valid `Scan`.
    Command(CommandReply),
    /// The reply to `GetStats`.
    Stats(Stats),
    /// The reply to a `Scan` the pipeline refused.
    Rejected(Rejected),
    /// The reply to `GetActuator`.
    Actuator(ActuatorState),
}

impl DeviceMessage {
    /// Writes the message as a whole frame into `out` (a [`MAX_REPLY_FRAME`] buffer always
    /// suffices); returns the frame's length.
    pub fn encode(&self, out: &mut [u8]) -> Result<usize, EncodeError> {
        match self {
            DeviceMessage::ModelInfo { info, sensor_beams } => {
                let name = info.name.as_str().as_bytes();
                let name_len = u8::try_from(name.len())
                    .ok()
                    .filter(|&n| usize::from(n) <= MODEL_NAME_MAX)
                    .ok_or(EncodeError::NameTooLong { len: name.len() })?;
                let mut w = FrameWriter::start(out, message_type::MODEL_INFO)?;
                w.u16(*sensor_beams)?;
                w.u16(info.input_len)?;
                w.u8(info.decimation)?;
                w.u8(info.precision.code())?;
                w.bytes(&info.source_sha256)?;
                w.bytes(&info.weights_sha256)?;
                w.u8(name_len)?;
                w.bytes(name)?;
                w.finish()
            }
            DeviceMessage::Command(c) => {
                let mut w = FrameWriter::start(out, message_type::COMMAND)?;
                w.u32(c.seq)?;
                w.f32(c.command.steering_rad)?;
                w.f32(c.command.speed_mps)?;
                w.u8(c.fail_safe)?;
                w.f32(c.outputs[0])?;
                w.f32(c.outputs[1])?;
                w.u32(c.inference_us)?;
                w.finish()
            }
            DeviceMessage::Stats(s) => {
                let mut w = FrameWriter::start(out, message_type::STATS)?;
                s.to_array().iter().try_for_each(|&c| w.u32(c))?;
                w.finish()
            }
            DeviceMessage::Rejected(r) => {
                let mut w = FrameWriter::start(out, message_type::REJECTED)?;
                w.u32(r.seq)?;
                w.u8(r.reason)?;
                w.finish()
            }
            DeviceMessage::Actuator(a) => {
                let mut w = FrameWriter::start(out, message_type::ACTUATOR)?;
                w.u64(a.now_us)?;
                w.f32(a.command.steering_rad)?;
                w.f32(a.command.speed_mps)?;
                w.u8(a.fail_safe)?;
                w.u64(a.last_scan_us)?;
                w.finish()
            }
        }
    }

    /// Parses a CRC-checked payload (as a [`FrameDecoder`] yields it).
    pub fn parse(payload: &[u8]) -> Result<Self, ParseError> {
        let (message_type, mut r) = Reader::header(payload)?;
        let message = match message_type {
            message_type::MODEL_INFO => {
                let sensor_beams = r.u16()?;
                let input_len = r.u16()?;
                let decimation = r.u8()?;
                let precision = Precision::from_code(r.u8()?).ok_or(ParseError::BadValue)?;
                let source_sha256 = r.take::<32>()?;
                let weights_sha256 = r.take::<32>()?;
                let name_len = usize::from(r.u8()?);
                if name_len > MODEL_NAME_MAX {
                    return Err(ParseError::BadValue);
                }
                let name =
                    core::str::from_utf8(r.slice(name_len)?).map_err(|_| ParseError::BadValue)?;
                DeviceMessage::ModelInfo {
                    info: ModelInfo {
                        source_sha256,
                        weights_sha256,
                        input_len,
                        decimation,
                        precision,
                        name: ModelName::new(name),
                    },
                    sensor_beams,
                }
            }
            message_type::COMMAND => {
                let seq = r.u32()?;
                let command = Command {
                    steering_rad: r.f32()?,
                    speed_mps: r.f32()?,
                };
                let fail_safe = r.u8()?;
                let outputs = [r.f32()?, r.f32()?];
                let inference_us = r.u32()?;
                DeviceMessage::Command(CommandReply {
                    seq,
                    command,
                    fail_safe,
                    outputs,
                    inference_us,
                })
            }
            message_type::STATS => {
                let mut counters = [0u32; Stats::COUNTERS];
                for c in counters.iter_mut() {
                    *c = r.u32()?;
                }
                DeviceMessage::Stats(Stats::from_array(counters))
            }
            message_type::REJECTED => DeviceMessage::Rejected(Rejected {
                seq: r.u32()?,
                reason: r.u8()?,
            }),
            message_type::ACTUATOR => DeviceMessage::Actuator(ActuatorState {
                now_us: r.u64()?,
                command: Command {
                    steering_rad: r.f32()?,
                    speed_mps: r.f32()?,
                },
                fail_safe: r.u8()?,
                last_scan_us: r.u64()?,
            }),
            other => {
                return Err(ParseError::UnknownType {
                    message_type: other,
                })
            }
        };
        r.end()?;
        Ok(message)
    }
}
