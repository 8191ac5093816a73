//! The firmware core against references written here: wire bytes computed with Python's
//! `struct` and `zlib.crc32` and a textbook COBS encoder (the hex strings below), a bitwise
//! CRC-32, a plain COBS decoder, and hand-computed pipeline results. The model is a probe that
//! records its input and returns outputs the test chooses.

use std::cell::RefCell;
use std::rc::Rc;

use proptest::prelude::*;
use tinylidar_runtime::firmware::embedded_io;
use tinylidar_runtime::firmware::protocol::{
    self, crc32, encode_scan, fail_safe_code, reject_reason, CommandReply, DeviceMessage,
    ActuatorState, FrameDecoder, FrameError, HostMessage, ModelInfo, ModelName, ParseError, Precision,
    Rejected, ScanHeader, Stats, MAX_FRAME, MAX_REPLY_FRAME,
};
use tinylidar_runtime::firmware::{Clock, Firmware, FirmwareError, Model};
use tinylidar_runtime::{Command, LinearMap, ModelContract};

fn hex(s: &str) -> Vec<u8> {
    (0..s.len())
        .step_by(2)
        .map(|i| u8::from_str_radix(&s[i..i + 2], 16).unwrap())
        .collect()
}

/// Python: `struct.pack('<BBIQfffH', 1, 2, 0x01020304, 1_000_000, -0.2, 0.1, 0.05, 5)
/// + struct.pack('<5H', 1000, 0, 3000, 12000, 2500)`, framed as `00 cobs(p + crc32_le(p)) 00`.
const SCAN_FRAME: &str = "000a01020403020140420f010101010ecdcc4cbecdcccc3dcdcc4c3d0503e803010bb80be02ec409b55d49ff00";
/// Python: a `Hello` payload `01 01`, framed.
const HELLO_FRAME: &str = "000701012813c52f00";
/// Python: `struct.pack('<BBIffBffI', 1, 0x82, 7, 0.25, 1.5, 0, 0.125, -0.5, 1234)`, framed.
const COMMAND_FRAME: &str = "00040182070101010103803e0103c03f010101023e010104bfd20401050c3efe8b00";
/// Python: `struct.pack('<BBQffBQ', 1, 0x85, 1_200_000, 0.25, 2.5, 0, 1_000_000)`, framed.
const ACTUATOR_FRAME: &str = "00060185804f1201010101010103803e010320400440420f010101010546590e5200";
/// Python: a `GetActuator` payload `01 04`, framed.
const GET_ACTUATOR_FRAME: &str = "00070104a7e7af5f00";

const SCAN_RANGES_MM: [u16; 5] = [1000, 0, 3000, 12000, 2500];
const SCAN_HEADER: ScanHeader = ScanHeader::new(0x0102_0304, 1_000_000, -0.2, 0.1, 0.05);

/// A 5-beam model behind the 5-beam sensor layout of the frames above: range_max 10 m, input
/// scale 0.5, steering = 0.5 * out0, speed = 2 + 2 * out1.
fn contract() -> ModelContract {
    ModelContract::from_values(
        5,
        1,
        -0.2,
        0.1,
        10.0,
        0.5,
        LinearMap::new(0.0, 0.5),
        LinearMap::new(2.0, 2.0),
    )
}

/// Records the inputs it is given and returns `outputs`.
#[derive(Clone)]
struct Probe {
    outputs: Rc<RefCell<[f32; 2]>>,
    inputs: Rc<RefCell<Vec<Vec<f32>>>>,
    input_len: u16,
}

impl Probe {
    fn new() -> Self {
        Probe {
            outputs: Rc::new(RefCell::new([0.5, 0.25])),
            inputs: Rc::new(RefCell::new(Vec::new())),
            input_len: 5,
        }
    }
    fn calls(&self) -> usize {
        self.inputs.borrow().len()
    }
}

impl Model for Probe {
    fn info(&self) -> ModelInfo {
        ModelInfo {
            source_sha256: [0xAB; 32],
            weights_sha256: [0xCD; 32],
            input_len: self.input_len,
            decimation: 1,
            precision: Precision::Int8,
            name: ModelName::new("probe.onnx"),
        }
    }
    fn predict(&mut self, input: &[f32]) -> Option<[f32; 2]> {
        self.inputs.borrow_mut().push(input.to_vec());
        Some(*self.outputs.borrow())
    }
}

/// A clock that advances by `step` microseconds on every read.
struct Steps {
    now: u64,
    step: u64,
}

impl Clock for Steps {
    fn now_us(&mut self) -> u64 {
        let t = self.now;
        self.now += self.step;
        t
    }
}

/// The board's transmit side: collects bytes.
#[derive(Default)]
struct Tx(Vec<u8>);

impl embedded_io::ErrorType for Tx {
    type Error = core::convert::Infallible;
}

impl embedded_io::Write for Tx {
    fn write(&mut self, buf: &[u8]) -> Result<usize, Self::Error> {
        self.0.extend_from_slice(buf);
        Ok(buf.len())
    }
    fn flush(&mut self) -> Result<(), Self::Error> {
        Ok(())
    }
}

type Fw = Firmware<Probe, 5, 5>;

fn firmware() -> (Fw, Probe) {
    let probe = Probe::new();
    (Fw::new(probe.clone(), contract()).unwrap(), probe)
}

/// Feeds `bytes` at a clock starting at `now` and returns every reply, decoded.
fn exchange(fw: &mut Fw, bytes: &[u8], now: u64) -> Vec<DeviceMessage> {
    let mut tx = Tx::default();
    fw.receive(bytes, &mut Steps { now, step: 0 }, &mut tx).unwrap();
    let mut decoder = FrameDecoder::new();
    let mut rest = tx.0.as_slice();
    let mut replies = Vec::new();
    while let Some(frame) = decoder.decode(&mut rest) {
        replies.push(DeviceMessage::parse(frame.expect("replies are valid frames")).unwrap());
    }
    replies
}

fn scan_frame(seq: u32, ranges_mm: &[u16]) -> Vec<u8> {
    let mut out = vec![0u8; MAX_FRAME];
    let header = ScanHeader { seq, ..SCAN_HEADER };
    let n = encode_scan(&header, ranges_mm, &mut out).unwrap();
    out.truncate(n);
    out
}

fn only_command(replies: &[DeviceMessage]) -> CommandReply {
    match replies {
        [DeviceMessage::Command(c)] => *c,
        other => panic!("expected one Command, got {other:?}"),
    }
}

/// Bitwise reference CRC-32 (reflected 0xEDB88320), one bit at a time.
fn reference_crc32(bytes: &[u8]) -> u32 {
    let mut crc = 0xFFFF_FFFFu32;
    for &b in bytes {
        crc ^= u32::from(b);
        for _ in 0..8 {
            crc = if crc & 1 == 1 { (crc >> 1) ^ 0xEDB8_8320 } else { crc >> 1 };
        }
    }
    !crc
}

/// Plain COBS decoding of the bytes between two delimiters (Cheshire & Baker's description).
fn reference_cobs_decode(stuffed: &[u8]) -> Option<Vec<u8>> {
    let mut out = Vec::new();
    let mut i = 0;
    while i < stuffed.len() {
        let code = stuffed[i] as usize;
        if code == 0 || i + code > stuffed.len() {
            return None;
        }
        out.extend_from_slice(&stuffed[i + 1..i + code]);
        i += code;
        if code < 0xFF && i < stuffed.len() {
            out.push(0);
        }
    }
    Some(out)
}

#[test]
fn crc32_has_the_standard_check_value() {
    assert_eq!(crc32(b"123456789"), 0xCBF4_3926);
    assert_eq!(crc32(b""), 0);
}

#[test]
fn encoders_write_the_python_reference_bytes() {
    assert_eq!(scan_frame(0x0102_0304, &SCAN_RANGES_MM), hex(SCAN_FRAME));
    let mut out = [0u8; MAX_REPLY_FRAME];
    let n = HostMessage::Hello.encode(&mut out).unwrap();
    assert_eq!(out[..n], hex(HELLO_FRAME)[..]);
    let command = DeviceMessage::Command(CommandReply {
        seq: 7,
        command: Command { steering_rad: 0.25, speed_mps: 1.5 },
        fail_safe: 0,
        outputs: [0.125, -0.5],
        inference_us: 1234,
    });
    let n = command.encode(&mut out).unwrap();
    assert_eq!(out[..n], hex(COMMAND_FRAME)[..]);
    let actuator = DeviceMessage::Actuator(ActuatorState {
        now_us: 1_200_000,
        command: Command { steering_rad: 0.25, speed_mps: 2.5 },
        fail_safe: 0,
        last_scan_us: 1_000_000,
    });
    let n = actuator.encode(&mut out).unwrap();
    assert_eq!(out[..n], hex(ACTUATOR_FRAME)[..]);
    let n = HostMessage::GetActuator.encode(&mut out).unwrap();
    assert_eq!(out[..n], hex(GET_ACTUATOR_FRAME)[..]);
    // And the decoder reads the reference bytes back.
    let frame = hex(COMMAND_FRAME);
    let payload = FrameDecoder::new().decode(&mut frame.as_slice()).unwrap().unwrap().to_vec();
    assert_eq!(DeviceMessage::parse(&payload), Ok(command));
}

#[test]
fn every_message_round_trips() {
    let mut out = vec![0u8; MAX_FRAME];
    let info = Probe::new().info();
    let device = [
        DeviceMessage::ModelInfo { info, sensor_beams: 1081 },
        DeviceMessage::ModelInfo {
            info: ModelInfo { name: ModelName::new("n_exactly_thirty_two_bytes_long_"), ..info },
            sensor_beams: 5,
        },
        DeviceMessage::Command(CommandReply {
            seq: u32::MAX,
            command: Command::NEUTRAL,
            fail_safe: fail_safe_code::NON_FINITE_OUTPUT,
            outputs: [f32::NAN, f32::NEG_INFINITY],
            inference_us: 0,
        }),
        DeviceMessage::Stats(Stats {
            frames_ok: 1,
            bad_crc: 2,
            bad_cobs: 3,
            too_long: 4,
            bad_version: 5,
            unknown_type: 6,
            bad_length: 7,
            scans_rejected: 8,
            inferences: 9,
            fail_safe_commands: 10,
            latency_last_us: 11,
            latency_min_us: 12,
            latency_max_us: 13,
            latency_mean_us: u32::MAX,
        }),
        DeviceMessage::Rejected(Rejected { seq: 3, reason: reject_reason::NO_VALID_BEAM }),
        DeviceMessage::Actuator(ActuatorState {
            now_us: u64::MAX - 1,
            command: Command::NEUTRAL,
            fail_safe: fail_safe_code::SCAN_TIMEOUT,
            last_scan_us: u64::MAX,
        }),
    ];
    for message in device {
        let n = message.encode(&mut out).unwrap();
        assert!(n <= MAX_REPLY_FRAME);
        let payload = FrameDecoder::new().decode(&mut &out[..n]).unwrap().unwrap().to_vec();
        let back = DeviceMessage::parse(&payload).unwrap();
        // NaN != NaN: compare the encodings.
        let mut again = vec![0u8; MAX_FRAME];
        let m = back.encode(&mut again).unwrap();
        assert_eq!(out[..n], again[..m], "{message:?}");
    }
    for message in [HostMessage::Hello, HostMessage::GetStats, HostMessage::GetActuator] {
        let n = message.encode(&mut out).unwrap();
        let payload = FrameDecoder::new().decode(&mut &out[..n]).unwrap().unwrap().to_vec();
        assert_eq!(HostMessage::parse(&payload), Ok(message));
    }
    // A name cut at 32 bytes keeps whole characters: 31 ASCII bytes then a 2-byte 'e'.
    let name = format!("{}\u{e9}", "a".repeat(31));
    assert_eq!(ModelName::new(&name).as_str(), "a".repeat(31));
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn crc32_matches_the_bitwise_reference(bytes in prop::collection::vec(any::<u8>(), 0..600)) {
        prop_assert_eq!(crc32(&bytes), reference_crc32(&bytes));
    }

    /// Scans of any size up to the maximum, with zero-heavy or zero-free ranges (long COBS runs),
    /// survive encode -> decode, and the stuffing is what a plain COBS decoder reads.
    #[test]
    fn scans_round_trip(
        ranges in prop_oneof![
            prop::collection::vec(any::<u16>(), 0..=protocol::MAX_BEAMS),
            prop::collection::vec(prop_oneof![Just(0u16), Just(0x0101)], 0..=protocol::MAX_BEAMS),
            prop::collection::vec(0x0101u16..=0xFFFF, 100..=protocol::MAX_BEAMS),
        ],
        seq in any::<u32>(), stamp in any::<u64>(), a in any::<f32>(), i in any::<f32>(), r in any::<f32>(),
    ) {
        let header = ScanHeader::new(seq, stamp, a, i, r);
        let mut out = vec![0u8; MAX_FRAME];
        let n = encode_scan(&header, &ranges, &mut out).unwrap();
        let frame = &out[..n];
        prop_assert!(frame[0] == 0 && frame[n - 1] == 0 && !frame[1..n - 1].contains(&0));
        let unstuffed = reference_cobs_decode(&frame[1..n - 1]).unwrap();
        let (payload, crc) = unstuffed.split_at(unstuffed.len() - 4);
        prop_assert_eq!(u32::from_le_bytes(crc.try_into().unwrap()), reference_crc32(payload));

        let mut decoder = FrameDecoder::new();
        let decoded = decoder.decode(&mut &frame[..]).unwrap().unwrap();
        prop_assert_eq!(decoded, payload);
        let HostMessage::Scan(scan) = HostMessage::parse(decoded).unwrap() else {
            return Err(TestCaseError::fail("not a scan"));
        };
        prop_assert_eq!(scan.header.seq, seq);
        prop_assert_eq!(scan.header.stamp_us, stamp);
        prop_assert_eq!(scan.header.angle_min_rad.to_bits(), a.to_bits());
        prop_assert_eq!(scan.header.angle_increment_rad.to_bits(), i.to_bits());
        prop_assert_eq!(scan.header.range_min_m.to_bits(), r.to_bits());
        prop_assert_eq!(scan.ranges_mm.iter().collect::<Vec<_>>(), ranges);
    }

    /// Any bytes: no panic, and after a frame boundary the next valid frame is answered.
    #[test]
    fn garbage_never_panics_and_the_next_frame_is_answered(
        garbage in prop_oneof![
            prop::collection::vec(any::<u8>(), 0..3000),
            prop::collection::vec(prop_oneof![Just(0u8), Just(1), Just(2), Just(0xFF), any::<u8>()], 0..600),
            // Pieces of real frames, shuffled together.
            prop::collection::vec(prop::sample::select(hex(SCAN_FRAME)), 0..200),
        ],
    ) {
        let (mut fw, probe) = firmware();
        let mut tx = Tx::default();
        let mut clock = Steps { now: 0, step: 1 };
        fw.receive(&garbage, &mut clock, &mut tx).unwrap();
        let calls = probe.calls();
        let replies = exchange(&mut fw, &scan_frame(99, &SCAN_RANGES_MM), 10_000);
        prop_assert_eq!(only_command(&replies).seq, 99);
        prop_assert_eq!(probe.calls(), calls + 1);
    }
}

#[test]
fn a_scan_is_preprocessed_scaled_and_mapped() {
    let (mut fw, probe) = firmware();
    let replies = exchange(&mut fw, &hex(SCAN_FRAME), 5_000);
    // mm -> m: 1, 0 (invalid), 3, 12, 2.5; beam 1 interpolated to (1 + 3) / 2 = 2, beam 3
    // clipped to 10; times the input scale 0.5.
    assert_eq!(probe.inputs.borrow().as_slice(), [vec![0.5, 1.0, 1.5, 5.0, 1.25]]);
    let c = only_command(&replies);
    // Outputs 0.5, 0.25: steering 0.5 * 0.5 = 0.25 rad, speed 2 + 2 * 0.25 = 2.5 m/s.
    let expected = Command { steering_rad: 0.25, speed_mps: 2.5 };
    assert_eq!((c.seq, c.command, c.fail_safe, c.outputs), (0x0102_0304, expected, 0, [0.5, 0.25]));
    assert_eq!(fw.actuator_command(5_000), expected);
    assert_eq!(fw.stats().inferences, 1);
    assert_eq!(fw.stats().frames_ok, 1);
}

#[test]
fn hello_and_get_stats_are_answered() {
    let (mut fw, _) = firmware();
    let replies = exchange(&mut fw, &hex(HELLO_FRAME), 0);
    assert_eq!(replies, [DeviceMessage::ModelInfo { info: Probe::new().info(), sensor_beams: 5 }]);

    // A clock stepping 7 us per read: the inference (two reads around predict) takes 7 us.
    let mut tx = Tx::default();
    let mut clock = Steps { now: 100, step: 7 };
    for seq in 0..3 {
        fw.receive(&scan_frame(seq, &SCAN_RANGES_MM), &mut clock, &mut tx).unwrap();
    }
    fw.receive(&[0xAA, 0x00], &mut clock, &mut tx).unwrap(); // one broken frame
    let mut out = [0u8; MAX_REPLY_FRAME];
    let n = HostMessage::GetStats.encode(&mut out).unwrap();
    let replies = exchange(&mut fw, &out[..n], 0);
    let [DeviceMessage::Stats(s)] = replies.as_slice() else { panic!("{replies:?}") };
    // Frames: Hello, 3 scans, GetStats itself.
    assert_eq!((s.frames_ok, s.inferences, s.bad_cobs, s.dropped()), (5, 3, 1, 1));
    assert_eq!(
        (s.latency_last_us, s.latency_min_us, s.latency_max_us, s.latency_mean_us),
        (7, 7, 7, 7)
    );
}

#[test]
fn every_bit_flip_of_a_scan_frame_is_dropped_and_counted() {
    let good = hex(SCAN_FRAME);
    for bit in 0..good.len() * 8 {
        let (mut fw, probe) = firmware();
        let mut bad = good.clone();
        bad[bit / 8] ^= 1 << (bit % 8);
        let replies = exchange(&mut fw, &bad, 1_000);
        if bit / 8 == 0 || bit / 8 == good.len() - 1 {
            // A flipped delimiter: the frame is only complete at the next 0x00.
            assert!(replies.is_empty(), "bit {bit}");
            let replies = exchange(&mut fw, &[0], 1_000);
            assert!(replies.is_empty(), "bit {bit}: {replies:?}");
        } else {
            assert!(replies.is_empty(), "bit {bit}: {replies:?}");
        }
        assert_eq!(probe.calls(), 0, "bit {bit}: the model ran");
        assert!(fw.stats().dropped() >= 1, "bit {bit}: not counted: {:?}", fw.stats());
        assert_eq!((fw.stats().frames_ok, fw.stats().scans_rejected), (0, 0), "bit {bit}");
        assert_eq!(fw.actuator_command(1_000), Command::NEUTRAL, "bit {bit}: acted on");
        // The next valid frame is answered.
        assert_eq!(only_command(&exchange(&mut fw, &good, 2_000)).seq, 0x0102_0304, "bit {bit}");
    }
}

#[test]
fn every_truncation_of_a_scan_frame_is_dropped_and_counted() {
    let good = hex(SCAN_FRAME);
    // Keep the leading delimiter and 1 ..= len - 3 stuffed bytes: data is missing.
    for keep in 2..good.len() - 1 {
        let (mut fw, probe) = firmware();
        let mut bytes = good[..keep].to_vec();
        bytes.extend_from_slice(&good); // the next frame's leading 0x00 ends the cut one
        let replies = exchange(&mut fw, &bytes, 1_000);
        assert_eq!(probe.calls(), 1, "keep {keep}: only the whole frame may run the model");
        assert_eq!(only_command(&replies).seq, 0x0102_0304, "keep {keep}");
        assert_eq!(fw.stats().dropped(), 1, "keep {keep}: {:?}", fw.stats());
        // Cut and closed by its own delimiter instead.
        let (mut fw, probe) = firmware();
        let mut bytes = good[..keep].to_vec();
        bytes.push(0);
        assert!(exchange(&mut fw, &bytes, 1_000).is_empty(), "keep {keep}");
        assert_eq!((probe.calls(), fw.stats().dropped()), (0, 1), "keep {keep}");
    }
    // Only the end delimiter lost: the data is whole, and the next frame's 0x00 completes it.
    let (mut fw, _) = firmware();
    let mut bytes = good[..good.len() - 1].to_vec();
    bytes.extend_from_slice(&scan_frame(5, &SCAN_RANGES_MM));
    let seqs: Vec<u32> = exchange(&mut fw, &bytes, 0).iter().map(|r| only_command(&[*r]).seq).collect();
    assert_eq!(seqs, [0x0102_0304, 5]);
}

#[test]
fn payload_errors_are_counted_by_kind() {
    let (mut fw, probe) = firmware();
    // Valid CRC, wrong contents: payloads framed by hand (COBS of bytes without zeros is
    // `len + 1` then the bytes), so the encoder under test is not involved.
    let frame = |payload: &[u8]| {
        let mut stuffed = payload.to_vec();
        stuffed.extend_from_slice(&reference_crc32(payload).to_le_bytes());
        assert!(!stuffed.contains(&0) && stuffed.len() < 254);
        let mut f = vec![0, stuffed.len() as u8 + 1];
        f.extend_from_slice(&stuffed);
        f.push(0);
        f
    };
    assert!(exchange(&mut fw, &frame(&[2, 1]), 0).is_empty()); // version 2
    assert!(exchange(&mut fw, &frame(&[1, 0x7F]), 0).is_empty()); // unknown type
    assert!(exchange(&mut fw, &frame(&[1, 1, 9]), 0).is_empty()); // Hello with a body
    assert!(exchange(&mut fw, &frame(&[1, 2, 1, 2, 3]), 0).is_empty()); // Scan cut short
    let s = *fw.stats();
    assert_eq!((s.bad_version, s.unknown_type, s.bad_length, s.frames_ok), (1, 1, 2, 0));
    assert_eq!(probe.calls(), 0);
    // Frames with no room for a CRC.
    assert!(exchange(&mut fw, &[0, 1, 0, 2, 7, 0], 0).is_empty());
    assert_eq!(fw.stats().bad_crc, 2);
}

#[test]
fn an_overlong_frame_is_dropped_and_the_decoder_recovers() {
    let (mut fw, _) = firmware();
    let mut bytes = vec![0u8];
    bytes.extend(std::iter::repeat_n(0x55, protocol::MAX_DECODED + 300));
    bytes.extend_from_slice(&hex(SCAN_FRAME));
    assert_eq!(only_command(&exchange(&mut fw, &bytes, 0)).seq, 0x0102_0304);
    assert_eq!((fw.stats().too_long, fw.stats().dropped()), (1, 1));
    // The decoder on its own says the same.
    let mut decoder = FrameDecoder::new();
    let long = vec![0x55u8; protocol::MAX_DECODED + 10];
    assert_eq!(decoder.decode(&mut &long[..]), None);
    assert_eq!(decoder.push(0), Some(Err(FrameError::TooLong)));
}

#[test]
fn refused_scans_get_rejected_with_the_reason() {
    let (mut fw, probe) = firmware();
    let reason = |fw: &mut Fw, header: ScanHeader, ranges: &[u16]| {
        let mut out = vec![0u8; MAX_FRAME];
        let n = encode_scan(&header, ranges, &mut out).unwrap();
        match exchange(fw, &out[..n], 0).as_slice() {
            [DeviceMessage::Rejected(r)] => (r.seq, r.reason),
            other => panic!("expected Rejected, got {other:?}"),
        }
    };
    let h = |seq| ScanHeader { seq, ..SCAN_HEADER };
    assert_eq!(reason(&mut fw, h(1), &[1000; 4]), (1, reject_reason::BEAM_COUNT));
    assert_eq!(reason(&mut fw, h(2), &[1000; 6]), (2, reject_reason::BEAM_COUNT));
    assert_eq!(reason(&mut fw, h(3), &[0; 5]), (3, reject_reason::NO_VALID_BEAM));
    // 0.04 m is at or below range_min 0.05: invalid, like no return.
    assert_eq!(reason(&mut fw, h(4), &[40, 50, 0, 40, 50]), (4, reject_reason::NO_VALID_BEAM));
    let nan_angle = ScanHeader { angle_min_rad: f32::NAN, ..h(5) };
    assert_eq!(reason(&mut fw, nan_angle, &SCAN_RANGES_MM), (5, reject_reason::LAYOUT));
    let zero_step = ScanHeader { angle_increment_rad: 0.0, ..h(6) };
    assert_eq!(reason(&mut fw, zero_step, &SCAN_RANGES_MM), (6, reject_reason::LAYOUT));
    for (seq, range_min_m) in [(7, f32::NAN), (8, -1.0), (9, 10.0)] {
        let bad_min = ScanHeader { range_min_m, ..h(seq) };
        assert_eq!(reason(&mut fw, bad_min, &SCAN_RANGES_MM), (seq, reject_reason::RANGE_MIN));
    }
    assert_eq!(probe.calls(), 0);
    assert_eq!((fw.stats().scans_rejected, fw.stats().inferences), (9, 0));
    // Rejected scans do not feed the watchdog: still no command.
    assert_eq!(fw.actuator_command(0), Command::NEUTRAL);
    // And the pipeline kept working: the next good scan is answered.
    assert_eq!(only_command(&exchange(&mut fw, &hex(SCAN_FRAME), 0)).seq, 0x0102_0304);
}

#[test]
fn a_non_finite_model_output_gives_a_neutral_command_with_the_reason() {
    let (mut fw, probe) = firmware();
    exchange(&mut fw, &hex(SCAN_FRAME), 1_000);
    *probe.outputs.borrow_mut() = [f32::NAN, 0.0];
    let c = only_command(&exchange(&mut fw, &scan_frame(2, &SCAN_RANGES_MM), 2_000));
    assert_eq!((c.command, c.fail_safe), (Command::NEUTRAL, fail_safe_code::NON_FINITE_OUTPUT));
    assert!(c.outputs[0].is_nan());
    assert_eq!(fw.actuator_command(2_000), Command::NEUTRAL);
    assert_eq!(fw.stats().fail_safe_commands, 1);
}

#[test]
fn the_fail_safe_fires_exactly_after_the_contract_timeout() {
    let (mut fw, _) = firmware();
    let timeout = fw.command_config().scan_timeout_us;
    assert_eq!(timeout, tinylidar_runtime::DEFAULT_SCAN_TIMEOUT_US);
    assert_eq!(fw.actuator_command(0), Command::NEUTRAL, "no scan yet");
    let t0 = 1_000_000;
    let c = only_command(&exchange(&mut fw, &hex(SCAN_FRAME), t0)).command;
    assert_ne!(c, Command::NEUTRAL);
    assert_eq!(fw.actuator_command(t0), c);
    assert_eq!(fw.actuator_command(t0 + timeout), c, "exactly the timeout still drives");
    assert_eq!(fw.actuator_command(t0 + timeout + 1), Command::NEUTRAL);
    assert_eq!(fw.actuator_command(t0 - 1), Command::NEUTRAL, "clock went backwards");
    // A rejected scan later does not extend it; a valid one does.
    exchange(&mut fw, &scan_frame(1, &[0; 5]), t0 + 100_000);
    assert_eq!(fw.actuator_command(t0 + timeout + 1), Command::NEUTRAL);
    exchange(&mut fw, &hex(SCAN_FRAME), t0 + 150_000);
    assert_eq!(fw.actuator_command(t0 + 150_000 + timeout), c);
    assert_eq!(fw.actuator_command(t0 + 150_000 + timeout + 1), Command::NEUTRAL);

    // The same over the wire: `GetActuator` answers with the state at the device's clock.
    let ask = |fw: &mut Fw, now| match exchange(fw, &hex(GET_ACTUATOR_FRAME), now).as_slice() {
        [DeviceMessage::Actuator(a)] => *a,
        other => panic!("expected Actuator, got {other:?}"),
    };
    let (mut fw, _) = firmware();
    let a = ask(&mut fw, 5);
    assert_eq!((a.now_us, a.command, a.fail_safe, a.last_scan_us), (5, Command::NEUTRAL, fail_safe_code::NO_SCAN_YET, u64::MAX));
    exchange(&mut fw, &hex(SCAN_FRAME), t0);
    let a = ask(&mut fw, t0 + timeout);
    assert_eq!((a.now_us, a.command, a.fail_safe, a.last_scan_us), (t0 + timeout, c, 0, t0));
    let a = ask(&mut fw, t0 + timeout + 1);
    assert_eq!((a.command, a.fail_safe, a.last_scan_us), (Command::NEUTRAL, fail_safe_code::SCAN_TIMEOUT, t0));
    assert_eq!(fw.actuator_state(t0 + timeout + 1), a);

    // A configured timeout is the one in force.
    let probe = Probe::new();
    let config = contract().command_config().with_scan_timeout_us(50);
    let mut fw = Fw::with_command_config(probe, contract(), config).unwrap();
    exchange(&mut fw, &hex(SCAN_FRAME), 10);
    assert_eq!((fw.actuator_command(60), fw.actuator_command(61)), (c, Command::NEUTRAL));
}

#[test]
fn expected_reply_is_the_received_reply() {
    let (mut board, _) = firmware();
    let (mut host, _) = firmware();
    let reply = only_command(&exchange(&mut board, &hex(SCAN_FRAME), 123_456));
    let frame = hex(SCAN_FRAME);
    let payload = FrameDecoder::new().decode(&mut frame.as_slice()).unwrap().unwrap().to_vec();
    let HostMessage::Scan(scan) = HostMessage::parse(&payload).unwrap() else { panic!() };
    let DeviceMessage::Command(expected) = host.expected_reply(&scan) else { panic!() };
    assert!(expected.same_decision(&reply));
    let other = CommandReply { outputs: [0.5, 0.2500001], ..expected };
    assert!(!other.same_decision(&reply));
}

#[test]
fn bad_configurations_are_refused() {
    let probe = Probe::new();
    assert!(matches!(
        Firmware::<Probe, 5, 4>::new(probe.clone(), contract()),
        Err(FirmwareError::ModelInputLen { expected: 4, actual: 5 })
    ));
    let short = Probe { input_len: 4, ..probe.clone() };
    assert!(matches!(
        Firmware::<Probe, 5, 4>::new(short, contract()),
        Err(FirmwareError::Scan(tinylidar_runtime::ScanError::OutputLength { .. }))
    ));
    assert!(matches!(
        Firmware::<Probe, 2000, 5>::new(probe.clone(), contract()),
        Err(FirmwareError::SensorBeams { beams: 2000 })
    ));
    let bad_map = contract().command_config().with_scan_timeout_us(0);
    assert!(matches!(
        Fw::with_command_config(probe, contract(), bad_map),
        Err(FirmwareError::Command(_))
    ));
}

#[test]
fn encoders_refuse_small_buffers_and_oversized_scans() {
    let full = scan_frame(1, &SCAN_RANGES_MM);
    for len in 0..full.len() {
        let mut out = vec![0u8; len];
        assert_eq!(
            encode_scan(&SCAN_HEADER, &SCAN_RANGES_MM, &mut out),
            Err(protocol::EncodeError::BufferTooSmall { capacity: len })
        );
    }
    let mut out = vec![0u8; 2 * MAX_FRAME];
    assert_eq!(
        encode_scan(&SCAN_HEADER, &[1; protocol::MAX_BEAMS + 1], &mut out),
        Err(protocol::EncodeError::TooManyBeams { beams: protocol::MAX_BEAMS + 1 })
    );
    // The largest scan fits MAX_FRAME: 28 + 2 * 1081 payload bytes, 4 CRC bytes, at most
    // ceil(2194 / 254) = 9 code bytes, 2 delimiters.
    assert_eq!(MAX_FRAME, 2190 + 4 + 9 + 2);
    let n = encode_scan(&SCAN_HEADER, &[0x0101; protocol::MAX_BEAMS], &mut out).unwrap();
    assert_eq!(n, MAX_FRAME);
    assert_eq!(
        DeviceMessage::parse(&[1, 0x83, 0, 0]),
        Err(ParseError::BadLength),
        "a short Stats payload"
    );
}

#[test]
fn range_conversions_round_and_mark_invalid() {
    use protocol::{range_from_mm, range_to_mm};
    assert_eq!([1.0, 0.0015, 0.0014, 65.6, -1.0, f32::NAN, f32::INFINITY].map(range_to_mm), [1000, 2, 1, 65535, 0, 0, 0]);
    assert_eq!(range_from_mm(2500), 2.5);
    assert_eq!(range_from_mm(0), 0.0);
}
