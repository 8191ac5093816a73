//! Hardware in the loop: stream a recording's scans to a board running the firmware core
//! (`tinylidar_runtime::firmware`) over a serial link, and check every reply bit for bit against the
//! same firmware core run on the host with the same model.
//!
//! The host side of the check is a [`Firmware`] with a host [`Model`]: for `tinylidar-compile hil`
//! the compiler's int8 reference interpreter ([`HostReference`], which the generated modules are
//! tested bit-exact against, followed by the generated modules' own output stage), or any other model, such as the host build of the generated module
//! itself. For every scan the host encodes one `Scan` frame, sends it, parses those same bytes
//! back and asks its own firmware for the [`expected_reply`](Firmware::expected_reply); the
//! board's reply must agree in everything but `inference_us` ([`protocol::CommandReply::same_decision`]:
//! floats compared bitwise).
//!
//! Links: `tcp:HOST:PORT`, `unix:PATH`, or a serial device path. A serial device must already be
//! in raw mode at the right rate (`stty -F /dev/ttyACM0 115200 raw -echo`); QEMU's
//! `-serial tcp:127.0.0.1:PORT,server=on` needs nothing.

use std::io::{Read, Write};
use std::sync::mpsc::{self, Receiver, RecvTimeoutError};
use std::time::{Duration, Instant};

use tinylidar_runtime::firmware::protocol::{
    self, DeviceMessage, FrameDecoder, HostMessage, ModelInfo, ModelName, Precision, ScanHeader, Stats,
};
use tinylidar_runtime::firmware::{Firmware, Model};

use crate::ir::Activation;
use crate::quantize::{reference, QGraph};

/// The scans' sensor: the firmware is built for a Hokuyo UST-10LX (1081 beams).
pub const SENSOR_BEAMS: usize = tinylidar_runtime::contract::HOKUYO_UST10LX.beams;

/// Why a hardware-in-the-loop run stopped. Every variant says what to check.
#[derive(Debug, thiserror::Error)]
pub enum HilError {
    #[error("cannot open {port}")]
    Open { port: String, source: std::io::Error },
    #[error("the link failed: {0}")]
    Io(#[from] std::io::Error),
    #[error("the board closed the link (after {replies} replies)")]
    Closed { replies: usize },
    #[error("no reply to {what} within {timeout:?}: is the firmware running on the other end of the port, at the right rate?")]
    Timeout { what: String, timeout: Duration },
    #[error("the board runs another model: {which} sha256 {board} on the board, {host} on the host (emit and flash the crate of this model)")]
    HashMismatch { which: &'static str, board: String, host: String },
    #[error("the board's model does not match the host's: {0}")]
    ModelMismatch(String),
    #[error("unexpected reply to {what}: {reply:?}")]
    Unexpected { what: String, reply: Box<DeviceMessage> },
    #[error("cannot encode {0}")]
    Encode(String),
}

/// A byte link with a read timeout: a reader thread feeds a channel.
pub struct Link {
    rx: Receiver<std::io::Result<Vec<u8>>>,
    tx: Box<dyn Write + Send>,
    decoder: FrameDecoder,
    pending: Vec<u8>,
    /// Bytes received that belonged to no valid frame (counted, as the board counts its own).
    pub bad_frames: usize,
}

impl Link {
    /// Over any reader/writer pair (a child's stdout/stdin, a socket's two halves).
    pub fn new(reader: impl Read + Send + 'static, writer: impl Write + Send + 'static) -> Self {
        let (send, rx) = mpsc::channel();
        std::thread::spawn(move || {
            let mut reader = reader;
            let mut buf = [0u8; 4096];
            loop {
                match reader.read(&mut buf) {
                    Ok(0) => break,
                    Ok(n) => {
                        if send.send(Ok(buf[..n].to_vec())).is_err() {
                            break;
                        }
                    }
                    Err(e) if e.kind() == std::io::ErrorKind::Interrupted => {}
                    Err(e) => {
                        let _ = send.send(Err(e));
                        break;
                    }
                }
            }
        });
        Link { rx, tx: Box::new(writer), decoder: FrameDecoder::new(), pending: Vec::new(), bad_frames: 0 }
    }

    /// `tcp:HOST:PORT`, `unix:PATH` or a serial device path (already raw, see the module docs).
    pub fn open(port: &str) -> Result<Self, HilError> {
        let open_error = |source| HilError::Open { port: port.to_string(), source };
        if let Some(address) = port.strip_prefix("tcp:") {
            let stream = std::net::TcpStream::connect(address).map_err(open_error)?;
            stream.set_nodelay(true).map_err(open_error)?;
            let reader = stream.try_clone().map_err(open_error)?;
            return Ok(Link::new(reader, stream));
        }
        #[cfg(unix)]
        if let Some(path) = port.strip_prefix("unix:") {
            let stream = std::os::unix::net::UnixStream::connect(path).map_err(open_error)?;
            let reader = stream.try_clone().map_err(open_error)?;
            return Ok(Link::new(reader, stream));
        }
        let device = std::fs::OpenOptions::new().read(true).write(true).open(port).map_err(open_error)?;
        let reader = device.try_clone().map_err(open_error)?;
        Ok(Link::new(reader, device))
    }

    /// Sends raw bytes (a frame, or deliberately broken ones).
    pub fn send(&mut self, bytes: &[u8]) -> Result<(), HilError> {
        self.tx.write_all(bytes)?;
        self.tx.flush()?;
        Ok(())
    }

    /// The next valid message from the board, waiting at most `timeout`; `Ok(None)` on timeout.
    pub fn receive(&mut self, timeout: Duration) -> Result<Option<DeviceMessage>, HilError> {
        let deadline = Instant::now() + timeout;
        loop {
            let mut consumed = 0;
            let mut found = None;
            {
                let mut rest = self.pending.as_slice();
                while let Some(frame) = self.decoder.decode(&mut rest) {
                    match frame.map_err(|_| ()).and_then(|payload| DeviceMessage::parse(payload).map_err(|_| ())) {
                        Ok(message) => {
                            found = Some(message);
                            break;
                        }
                        Err(()) => self.bad_frames += 1,
                    }
                }
                consumed += self.pending.len() - rest.len();
            }
            self.pending.drain(..consumed);
            if found.is_some() {
                return Ok(found);
            }
            let left = deadline.saturating_duration_since(Instant::now());
            match self.rx.recv_timeout(left) {
                Ok(Ok(bytes)) => self.pending.extend_from_slice(&bytes),
                Ok(Err(error)) => return Err(error.into()),
                Err(RecvTimeoutError::Timeout) => return Ok(None),
                Err(RecvTimeoutError::Disconnected) => return Err(HilError::Closed { replies: 0 }),
            }
        }
    }

    /// Sends `message` and waits for one reply.
    pub fn request(&mut self, message: &HostMessage<'_>, what: &str, timeout: Duration) -> Result<DeviceMessage, HilError> {
        let mut frame = [0u8; protocol::MAX_FRAME];
        let n = message.encode(&mut frame).map_err(|e| HilError::Encode(format!("{what}: {e:?}")))?;
        self.send(&frame[..n])?;
        self.receive(timeout)?.ok_or_else(|| HilError::Timeout { what: what.to_string(), timeout })
    }
}

/// The host model of `tinylidar-compile hil`: the int8 reference interpreter of the compiled
/// graph, with the hashes the generated module carries.
pub struct HostReference {
    graph: QGraph,
    info: ModelInfo,
}

impl HostReference {
    /// `weights` are the generated module's weights file bytes (what `WEIGHTS_SHA256` hashes).
    pub fn new(graph: QGraph, weights: &[u8]) -> Result<Self, HilError> {
        use sha2::Digest;
        let source_sha256 = protocol::sha256_from_hex(&graph.source.sha256).ok_or_else(|| HilError::ModelMismatch(format!("bad source hash {}", graph.source.sha256)))?;
        let weights_sha256: [u8; 32] = sha2::Sha256::digest(weights).into();
        let input_len = u16::try_from(graph.metadata.beams.value).map_err(|_| HilError::ModelMismatch("too many beams".into()))?;
        let decimation = u8::try_from(graph.metadata.decimation.value).map_err(|_| HilError::ModelMismatch("decimation over 255".into()))?;
        let info = ModelInfo { source_sha256, weights_sha256, input_len, decimation, precision: Precision::Int8, name: ModelName::new(&graph.source.file_name) };
        Ok(HostReference { graph, info })
    }
}

impl Model for HostReference {
    fn info(&self) -> ModelInfo {
        self.info.clone()
    }

    fn predict(&mut self, input: &[f32]) -> Option<[f32; 2]> {
        if input.len() != usize::from(self.info.input_len) {
            return None;
        }
        let raw = reference::run_quantized(&self.graph, &reference::quantize_input(&self.graph, input));
        let outputs = if self.graph.activation_table().is_some() {
            self.graph.finish(&raw)
        } else {
            // What the generated `predict` does after the integer layers: dequantize, then the
            // output activation with the module's own core-only tanh (the reference's `finish` uses
            // std's, which differs in the last bits).
            let params = self.graph.output_params();
            raw.iter()
                .map(|&q| match self.graph.output_activation {
                    Activation::Tanh => crate::codegen::tanh::tanh(params.dequantize(q)),
                    activation => activation.apply(params.dequantize(q)),
                })
                .collect()
        };
        Some([*outputs.first()?, *outputs.get(1)?])
    }
}

/// How a run goes.
#[derive(Debug, Clone)]
pub struct HilOptions {
    /// Waiting for one reply at most this long.
    pub reply_timeout: Duration,
    /// Stop streaming after this many scans (all if `None`).
    pub max_scans: Option<usize>,
    /// Stop streaming once this much time has passed (the scans sent so far are checked).
    pub time_budget: Option<Duration>,
}

impl Default for HilOptions {
    fn default() -> Self {
        HilOptions { reply_timeout: Duration::from_secs(10), max_scans: None, time_budget: None }
    }
}

/// One scan whose reply differs from the host's.
#[derive(Debug, Clone)]
pub struct Mismatch {
    pub seq: u32,
    pub board: DeviceMessage,
    pub host: DeviceMessage,
}

/// What a run found.
#[derive(Debug, Clone)]
pub struct HilReport {
    pub board: ModelInfo,
    /// Scans sent (each got one reply).
    pub scans: usize,
    /// Replies equal to the host's (`Command` up to `inference_us`, `Rejected` exactly).
    pub identical: usize,
    pub mismatches: Vec<Mismatch>,
    /// `inference_us` of every `Command` reply.
    pub inference_us: Vec<u32>,
    /// The board's counters after the run.
    pub stats: Stats,
}

/// Asks the board for its `ModelInfo` and checks it against the host model's.
pub fn hello(link: &mut Link, host: &ModelInfo, timeout: Duration) -> Result<ModelInfo, HilError> {
    match link.request(&HostMessage::Hello, "Hello", timeout)? {
        DeviceMessage::ModelInfo { info, sensor_beams } => {
            let hex = |h: &[u8; 32]| h.iter().map(|b| format!("{b:02x}")).collect::<String>();
            if info.source_sha256 != host.source_sha256 {
                return Err(HilError::HashMismatch { which: "source model", board: hex(&info.source_sha256), host: hex(&host.source_sha256) });
            }
            if info.weights_sha256 != host.weights_sha256 {
                return Err(HilError::HashMismatch { which: "weights", board: hex(&info.weights_sha256), host: hex(&host.weights_sha256) });
            }
            if (info.input_len, info.decimation, info.precision) != (host.input_len, host.decimation, host.precision) || usize::from(sensor_beams) != SENSOR_BEAMS {
                return Err(HilError::ModelMismatch(format!("board {info:?} for {sensor_beams} beams, host {host:?} for {SENSOR_BEAMS}")));
            }
            Ok(info)
        }
        reply => Err(HilError::Unexpected { what: "Hello".into(), reply: Box::new(reply) }),
    }
}

/// Asks the board for its counters.
pub fn stats(link: &mut Link, timeout: Duration) -> Result<Stats, HilError> {
    match link.request(&HostMessage::GetStats, "GetStats", timeout)? {
        DeviceMessage::Stats(stats) => Ok(stats),
        reply => Err(HilError::Unexpected { what: "GetStats".into(), reply: Box::new(reply) }),
    }
}

/// Microseconds of a scan's stamp.
fn stamp_us(scan: &tinylidar_scans::Scan) -> u64 {
    u64::from(scan.stamp.sec.max(0) as u32) * 1_000_000 + u64::from(scan.stamp.nanosec / 1_000)
}

/// The `Scan` frame of recorded scan `seq`.
pub fn scan_frame(seq: u32, scan: &tinylidar_scans::Scan) -> Result<Vec<u8>, HilError> {
    let header = ScanHeader::new(seq, stamp_us(scan), scan.angle_min, scan.angle_increment, scan.range_min);
    let ranges: Vec<u16> = scan.ranges.iter().map(|&r| protocol::range_to_mm(r)).collect();
    let mut frame = vec![0u8; protocol::MAX_FRAME];
    let n = protocol::encode_scan(&header, &ranges, &mut frame).map_err(|e| HilError::Encode(format!("scan {seq}: {e:?}")))?;
    frame.truncate(n);
    Ok(frame)
}

/// The host firmware's reply to a frame (decoded from the very bytes sent).
fn expected<M: Model, const MODEL_BEAMS: usize>(host: &mut Firmware<M, SENSOR_BEAMS, MODEL_BEAMS>, frame: &[u8], seq: u32) -> Result<DeviceMessage, HilError> {
    let mut decoder = FrameDecoder::new();
    let mut rest = frame;
    while let Some(payload) = decoder.decode(&mut rest) {
        if let Ok(Ok(HostMessage::Scan(scan))) = payload.map(HostMessage::parse) {
            return Ok(host.expected_reply(&scan));
        }
    }
    Err(HilError::Encode(format!("scan {seq}: the host cannot decode its own frame")))
}

/// Streams `scans` to the board, checking every reply against `host`.
pub fn run<M: Model, const MODEL_BEAMS: usize>(
    link: &mut Link,
    host: &mut Firmware<M, SENSOR_BEAMS, MODEL_BEAMS>,
    scans: &[tinylidar_scans::Scan],
    options: &HilOptions,
) -> Result<HilReport, HilError> {
    let board = hello(link, host.model_info(), options.reply_timeout)?;
    let started = Instant::now();
    let mut report = HilReport { board, scans: 0, identical: 0, mismatches: Vec::new(), inference_us: Vec::new(), stats: Stats::default() };
    for (index, scan) in scans.iter().enumerate().take(options.max_scans.unwrap_or(usize::MAX)) {
        if options.time_budget.is_some_and(|budget| started.elapsed() > budget) {
            break;
        }
        let seq = u32::try_from(index).unwrap_or(u32::MAX);
        let frame = scan_frame(seq, scan)?;
        link.send(&frame)?;
        let reply = link
            .receive(options.reply_timeout)
            .map_err(|e| match e {
                HilError::Closed { .. } => HilError::Closed { replies: index },
                e => e,
            })?
            .ok_or_else(|| HilError::Timeout { what: format!("scan {seq}"), timeout: options.reply_timeout })?;
        let want = expected(host, &frame, seq)?;
        report.scans += 1;
        let same = match (&reply, &want) {
            (DeviceMessage::Command(board), DeviceMessage::Command(host)) => {
                report.inference_us.push(board.inference_us);
                board.same_decision(host)
            }
            (DeviceMessage::Rejected(board), DeviceMessage::Rejected(host)) => board == host,
            _ => false,
        };
        if same {
            report.identical += 1;
        } else {
            report.mismatches.push(Mismatch { seq, board: reply, host: want });
        }
    }
    report.stats = stats(link, options.reply_timeout)?;
    Ok(report)
}

/// `p`-th percentile (nearest rank) of sorted `values`.
fn percentile(sorted: &[u32], p: f64) -> u32 {
    if sorted.is_empty() {
        return 0;
    }
    let rank = ((p / 100.0) * sorted.len() as f64).ceil() as usize;
    sorted[rank.clamp(1, sorted.len()) - 1]
}

impl HilReport {
    /// The latency table: `inference_us` percentiles; with `icount_shift` (QEMU's
    /// `-icount shift=N`: 2^N ns per instruction) also executed instructions.
    pub fn latency_table(&self, icount_shift: Option<u32>) -> String {
        let mut sorted = self.inference_us.clone();
        sorted.sort_unstable();
        let mut out = String::from("| inference | min | p50 | p90 | p99 | max |\n|---|---|---|---|---|---|\n");
        let row = |name: &str, f: &dyn Fn(u32) -> String| {
            let cells: Vec<String> = [0.0, 50.0, 90.0, 99.0, 100.0].iter().map(|&p| f(if p == 0.0 { sorted.first().copied().unwrap_or(0) } else { percentile(&sorted, p) })).collect();
            format!("| {name} | {} |\n", cells.join(" | "))
        };
        out += &row("us", &|us| us.to_string());
        if let Some(shift) = icount_shift {
            out += &row("instructions (icount)", &|us| format!("{:.2} M", f64::from(us) * 1e3 / f64::from(1u32 << shift.min(31)) / 1e6));
        }
        out
    }
}

/// Evaluates `body` (a `Result<_, HilError>`) with `fw` bound to a host firmware for `model` whose
/// `MODEL_BEAMS` is the model's input length: the firmware's sizes are const generics, so the
/// lengths of the bundled models are listed here.
#[macro_export]
macro_rules! with_host_firmware {
    ($model:expr, $contract:expr, |$fw:ident| $body:expr) => {{
        use $crate::hil::{HilError, SENSOR_BEAMS};
        use tinylidar_runtime::firmware::{Firmware, Model as _};
        let model = $model;
        let len = usize::from(model.info().input_len);
        macro_rules! arm {
            ($n:literal) => {{
                match Firmware::<_, SENSOR_BEAMS, $n>::new(model, $contract) {
                    Ok(mut firmware) => {
                        let $fw = &mut firmware;
                        $body
                    }
                    Err(e) => Err(HilError::ModelMismatch(format!("the host firmware refuses the model: {e:?}"))),
                }
            }};
        }
        match len {
            16 => arm!(16),
            271 => arm!(271),
            541 => arm!(541),
            1081 => arm!(1081),
            other => Err(HilError::ModelMismatch(format!("a model of {other} inputs: the host firmware is built for 16, 271, 541 or 1081 (add it to with_host_firmware!)"))),
        }
    }};
}
