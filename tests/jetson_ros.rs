//! The `jetson-ros` node (`tinylidar-ros ros2` of examples/jetson-ros-l: TinyLidarNet L in int8)
//! against an independent ROS 2 peer.
//!
//! The peer, `tests/ros/ros2_peer.py`, is written with Eclipse Cyclone DDS (PyPI `cyclonedds`,
//! the DDS under ROS 2's `rmw_cyclonedds_cpp`) using the ROS 2 wire names (`rt/scan`,
//! `sensor_msgs::msg::dds_::LaserScan_`, `rt/drive`, `ackermann_msgs::msg::dds_::
//! AckermannDriveStamped_`): nothing of the node's ros2-client/RustDDS stack is on its side. It
//! publishes scans with sensor-data QoS (best effort) at a fixed rate and records every command.
//!
//! - 40 Hz: 10,000 scans (the recorded scans of models/data/recorded_scans.mcap, cycled), 250 s at
//!   the sensor's rate. Every scan gets exactly one command, in order, bit for bit the host int8
//!   result: the workspace's own build of the same generated module
//!   (`tinylidar::models::tinylidarnet_l_int8`) on the scans as the compiler preprocesses them
//!   (`check::model_inputs`, the runtime's steps), outputs through the runtime's CommandMapper
//!   with the module's maps, as tests/targets.rs computes it. Then the scans stop: the node's
//!   fail-safe publishes neutral commands, none earlier than the scan timeout.
//! - 400 Hz: 10,000 scans (the recording, cycled). The same checks; no scan may be lost or
//!   dropped by the node's queue (its status lines count drops) while the peer keeps its rate
//!   (on a machine too busy for that, drops must match the node's count and are reported:
//!   [`check_drops`]).
//! - Bad scans between good ones (no beams, half the beams, NaN / inf / zero ranges, absurd angle
//!   fields): each is answered exactly when the host reference accepts it (after the node's range_max
//!   rule, [`beyond_range_max_is_range_max`]), with its result; the others are counted as rejected
//!   in the node's status lines; the node neither panics nor stops.
//!
//! Node and peer run in one private network namespace (`unshare -rn`, see [`NAMESPACE_SCRIPT`]),
//! so nothing leaves the machine and no other DDS participant interferes. The node is the example's
//! release build, `--offline` (.ci/run fetches its dependencies), in the target folder tests/jetson.rs
//! builds it in too (tests/ros/jetson.rs).
//!
//! Needs: unprivileged user and network namespaces (`unshare -rn`), `ip` (iproute2) with veth
//! support, and a Python with `cyclonedds==11.0.1` ($TINYLIDAR_PYTHON, else `python3`). Any of
//! them missing FAILS the tests with what to install; nothing is skipped.

mod ros;

use std::collections::HashMap;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::{Mutex, OnceLock};

use ros::jetson::{build_example, root};
use serde_json::{json, Value};
use tinylidar::models::tinylidarnet_l_int8 as model;
use tinylidar_compile::{check, import};
use tinylidar_runtime::{CommandConfig, CommandMapper, LinearMap};
use tinylidar_scans::{Recording, Scan, Stamp};

/// The model inside examples/jetson-ros-l (its workspace build is `model` above): its metadata says
/// how scans are preprocessed.
const MODEL_ONNX: &str = "models/tinylidarnet_l.onnx";
const RECORDING: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/models/data/recorded_scans.mcap");
const PEER: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/ros/ros2_peer.py");
const PIP_INSTALL: &str = "-m pip install cyclonedds==11.0.1";

/// The scans' stamps number them from here (the node copies a scan's stamp into its command, which
/// is how a command is matched to its scan). Far from the wall clock, which stamps the fail-safe's
/// commands, and from the peer's handshake stamp ([`HANDSHAKE_SEC`]).
const FIRST_STAMP_SEC: i32 = 1_000;
/// `ros2_peer.py`'s HANDSHAKE_SEC: its discovery handshake scans, answered but not ours.
const HANDSHAKE_SEC: i32 = 1;

/// The node's fail-safe settings, given on its command line so the checks own them.
const SCAN_TIMEOUT_MS: u64 = 200;
const FAIL_SAFE_PERIOD_MS: u64 = 25;
/// The node's status line period: short, so the last window is printed before the node is stopped.
const LOG_PERIOD_MS: u64 = 200;
/// How long the peer keeps recording after the last command it waited for: the fail-safe's time.
const LINGER_S: f64 = 1.0;

/// Sets up the namespace and runs node and peer in it; the exit status is the peer's.
/// `$1` node binary, `$2` work folder, then the peer's arguments.
///
/// RustDDS uses no loopback interface (it leaves `lo` out of its locators and multicast
/// interfaces, and ignores loopback locators of others), so the namespace gets a veth pair: `tl0`,
/// with an address and the multicast route, carries the traffic (it is delivered locally, like on
/// `lo`); its peer end `tl1` only has to be up for the link to be. Cyclone DDS is pinned to `tl0`.
const NAMESPACE_SCRIPT: &str = r#"
set -eu
node="$1"; work="$2"; shift 2
ip link set lo up
ip link add tl0 type veth peer name tl1
ip addr add 10.231.0.1/24 dev tl0
ip link set tl1 up
ip link set tl0 up
ip route add 224.0.0.0/4 dev tl0
export CYCLONEDDS_URI='<CycloneDDS><Domain><General><Interfaces><NetworkInterface name="tl0"/></Interfaces></General></Domain></CycloneDDS>'
"$node" ros2 "--scan-timeout-ms=$SCAN_TIMEOUT_MS" "--fail-safe-period-ms=$FAIL_SAFE_PERIOD_MS" "--log-period-ms=$LOG_PERIOD_MS" 2> "$work/node.stderr" &
pid=$!
trap 'kill $pid 2>/dev/null || true' EXIT
set +e
"$PYTHON" "$PEER" "$@" 2> "$work/peer.stderr"
peer=$?
# Let the node print its last status line (its window is LOG_PERIOD_MS).
sleep 0.5
if kill -0 $pid 2>/dev/null; then echo alive > "$work/node.alive"; fi
exit $peer
"#;

/// One session at a time: two nodes on two cores would make each other miss the rate.
static SESSION: Mutex<()> = Mutex::new(());

fn python() -> String {
    std::env::var("TINYLIDAR_PYTHON").unwrap_or_else(|_| "python3".into())
}

/// Everything the sessions need, checked once: the failure says what is missing.
fn preflight() -> &'static Result<(), String> {
    static READY: OnceLock<Result<(), String>> = OnceLock::new();
    READY.get_or_init(|| {
        let python = python();
        match Command::new(&python).args(["-c", "import cyclonedds"]).output() {
            Ok(out) if out.status.success() => {}
            Ok(out) => return Err(format!("{python} has no cyclonedds ({}): install it with `{python} {PIP_INSTALL}` or set TINYLIDAR_PYTHON", String::from_utf8_lossy(&out.stderr).lines().last().unwrap_or(""))),
            Err(e) => return Err(format!("cannot run {python} ({e}): set TINYLIDAR_PYTHON to a Python with cyclonedds (`python {PIP_INSTALL}`)")),
        }
        let probe = "ip link set lo up && ip link add tl0 type veth peer name tl1";
        match Command::new("unshare").args(["-rn", "sh", "-c", probe]).output() {
            Ok(out) if out.status.success() => {}
            Ok(out) => {
                return Err(format!(
                    "`unshare -rn` with a veth pair failed ({}): the test needs unprivileged user and network namespaces \
                     (kernel.unprivileged_userns_clone=1, no seccomp block) and iproute2 (`apt-get install iproute2`)",
                    String::from_utf8_lossy(&out.stderr).trim()
                ))
            }
            Err(e) => return Err(format!("cannot run unshare (util-linux): {e}")),
        }
        Ok(())
    })
}

/// The example's x86-64 release build (shared with tests/jetson.rs), once the namespace and the
/// peer are known to work.
fn node_binary() -> &'static Path {
    static BINARY: OnceLock<PathBuf> = OnceLock::new();
    if let Err(why) = preflight() {
        panic!("the ROS 2 interop test cannot run: {why}");
    }
    BINARY.get_or_init(|| build_example(None))
}

/// The recorded scans.
fn recording() -> &'static Recording {
    static SCANS: OnceLock<Recording> = OnceLock::new();
    SCANS.get_or_init(|| tinylidar_scans::open(RECORDING).and_then(|bag| bag.read_scans(None, |_, _| {})).expect("bundled recording"))
}

/// What the node must publish for `scan`: the host int8 result as (steering, speed) f32 bits, or
/// `None` if the host preprocessing refuses the scan.
fn host_command(scan: &Scan) -> Option<(u32, u32)> {
    static METADATA: OnceLock<tinylidar_compile::metadata::Metadata> = OnceLock::new();
    let metadata = METADATA.get_or_init(|| import::import_path(&root().join(MODEL_ONNX)).expect("the model imports").metadata);
    let mut scan = scan.clone();
    beyond_range_max_is_range_max(&mut scan);
    let one = Recording { path: RECORDING.into(), topic: "/scan".into(), scans: vec![scan] };
    let input = check::model_inputs(&one, metadata).ok()?.pop().expect("one scan, one input");
    let [steering, speed] = model::predict(input.as_slice().try_into().expect("INPUT_LEN"), &mut Box::new(model::Scratch::new()));
    let mut mapper = CommandMapper::new(CommandConfig::new(
        LinearMap::new(model::STEERING_OFFSET_RAD, model::STEERING_SCALE_RAD),
        LinearMap::new(model::SPEED_OFFSET_MPS, model::SPEED_SCALE_MPS),
    )).expect("the model's maps are valid");
    // A scan that has just arrived: the watchdog is satisfied.
    mapper.feed_scan(0);
    let command = mapper.command(steering, speed, 0).command;
    Some((command.steering_rad.to_bits(), command.speed_mps.to_bits()))
}

/// The node's one step before the shared preprocessing (its documented rule,
/// targets/jetson-ros/src/driver.rs): a finite range above the scan's own `range_max` reads as
/// `range_max`. Non-finite ranges are left to the preprocessing, which calls them invalid and
/// interpolates, as every other target does. On the recorded scans this changes nothing.
fn beyond_range_max_is_range_max(scan: &mut Scan) {
    let range_max = scan.range_max;
    scan.ranges.iter_mut().filter(|r| r.is_finite() && **r > range_max).for_each(|r| *r = range_max);
}

/// The host result for every recorded scan, in order.
fn recorded_commands() -> &'static [(u32, u32)] {
    static COMMANDS: OnceLock<Vec<(u32, u32)>> = OnceLock::new();
    COMMANDS.get_or_init(|| recording().scans.iter().map(|s| host_command(s).expect("every recorded scan preprocesses")).collect())
}

/// A scan to send, stamped with its position, and what must come back.
struct Sent {
    scan: Scan,
    what: String,
    expected: Option<(u32, u32)>,
}

fn stamped(mut scan: Scan, k: usize) -> Scan {
    scan.stamp = Stamp { sec: i64::from(FIRST_STAMP_SEC) + k as i64, nanosec: 0 };
    scan
}

/// The first `n` scans of the recording, cycled.
fn cycled(n: usize) -> Vec<Sent> {
    let (scans, commands) = (&recording().scans, recorded_commands());
    (0..n)
        .map(|k| Sent { scan: stamped(scans[k % scans.len()].clone(), k), what: format!("recorded scan {}", k % scans.len()), expected: Some(commands[k % scans.len()]) })
        .collect()
}

fn hex_f32(values: &[f32]) -> String {
    values.iter().flat_map(|v| v.to_le_bytes()).fold(String::with_capacity(values.len() * 8), |mut s, b| {
        let _ = write!(s, "{b:02x}");
        s
    })
}

/// The peer's input format (see ros2_peer.py): floats as their bits.
fn scan_line(sent: &Sent) -> String {
    let s = &sent.scan;
    json!({
        "sec": i32::try_from(s.stamp.sec).expect("stamp fits"), "nanosec": s.stamp.nanosec, "frame_id": s.frame_id,
        "angle_min": s.angle_min.to_bits(), "angle_max": s.angle_max.to_bits(), "angle_increment": s.angle_increment.to_bits(),
        "time_increment": s.time_increment.to_bits(), "scan_time": s.scan_time.to_bits(),
        "range_min": s.range_min.to_bits(), "range_max": s.range_max.to_bits(),
        "ranges": hex_f32(&s.ranges), "intensities": hex_f32(&s.intensities),
        "answered": sent.expected.is_some(),
    })
    .to_string()
}

/// One received command.
#[derive(Debug)]
struct Drive {
    stamp: (i32, u32),
    steering: u32,
    speed: u32,
    /// Seconds after the peer wrote its last scan (negative: before).
    after_last_scan_s: f64,
}

struct Outcome {
    drives: Vec<Drive>,
    summary: Value,
    node_stderr: String,
    node_alive: bool,
}

/// What the node's status lines count: scans dropped from its queue, scans published but never
/// taken from DDS (gaps in the peer's sequence numbers), scans rejected.
#[derive(Debug, Default, Clone, Copy)]
struct NodeCounts {
    dropped: u64,
    missed: u64,
    rejected: u64,
}

impl Outcome {
    /// The node's status lines, summed.
    fn node_counts(&self) -> NodeCounts {
        let count = |line: &str, key: &str| -> u64 {
            let at = line.find(key).unwrap_or_else(|| panic!("no `{key}` in the status line {line}")) + key.len();
            line[at..].split(|c: char| !c.is_ascii_digit()).next().and_then(|n| n.parse().ok()).unwrap_or_else(|| panic!("a count after `{key}` in {line}"))
        };
        let lines: Vec<&str> = self.node_stderr.lines().filter(|l| l.contains(" Hz, latency")).collect();
        assert!(!lines.is_empty(), "the node printed no status line:\n{}", self.node_stderr);
        lines.iter().fold(NodeCounts::default(), |sum, l| NodeCounts {
            dropped: sum.dropped + count(l, "dropped "),
            missed: sum.missed + count(l, "missed "),
            rejected: sum.rejected + count(l, "rejected "),
        })
    }

    fn status_lines(&self) -> String {
        self.node_stderr.lines().filter(|l| !l.contains("0.0 Hz")).collect::<Vec<_>>().join("\n")
    }
}

/// Runs the node and the peer on `sent` at `rate_hz` in a fresh namespace. `sent` repeats after
/// its first `distinct` scans (the peer cycles them, see ros2_peer.py's `--count`).
fn session(name: &str, sent: &[Sent], distinct: usize, rate_hz: f64) -> Outcome {
    let node = node_binary();
    let _one_at_a_time = SESSION.lock().unwrap_or_else(|e| e.into_inner());
    let work = Path::new(env!("CARGO_TARGET_TMPDIR")).join("jetson-ros-interop").join(name);
    let _ = std::fs::remove_dir_all(&work);
    std::fs::create_dir_all(&work).expect("work folder");
    let scans = work.join("scans.jsonl");
    for (k, s) in sent.iter().enumerate().skip(distinct) {
        let first = &sent[k % distinct];
        let bits = |scan: &Scan| scan.ranges.iter().map(|r| r.to_bits()).collect::<Vec<u32>>();
        assert!(bits(&s.scan) == bits(&first.scan) && s.expected == first.expected, "{name}: scan {k} repeats scan {}", k % distinct);
        assert_eq!(s.scan.stamp.sec, first.scan.stamp.sec + (k / distinct * distinct) as i64, "{name}: the peer's stamps for repetitions");
    }
    let lines: String = sent[..distinct].iter().map(|s| scan_line(s) + "\n").collect();
    std::fs::write(&scans, lines).expect("scans written");
    let out_path = work.join("drives.jsonl");
    // Discovery plus the send time plus a margin: the peer's own timeout, so it reports what came.
    let timeout_s = 30.0 + sent.len() as f64 / rate_hz;
    let status = Command::new("unshare")
        .args(["-rn", "sh", "-c", NAMESPACE_SCRIPT, "sh"])
        .arg(node)
        .arg(&work)
        .arg("--scans")
        .arg(&scans)
        .arg("--out")
        .arg(&out_path)
        .args(["--count", &sent.len().to_string(), "--rate", &rate_hz.to_string(), "--linger", &LINGER_S.to_string(), "--timeout", &timeout_s.to_string()])
        .env("PYTHON", python())
        .env("PEER", PEER)
        .env("SCAN_TIMEOUT_MS", SCAN_TIMEOUT_MS.to_string())
        .env("FAIL_SAFE_PERIOD_MS", FAIL_SAFE_PERIOD_MS.to_string())
        .env("LOG_PERIOD_MS", LOG_PERIOD_MS.to_string())
        .status()
        .expect("unshare runs");
    let read = |file: &str| std::fs::read_to_string(work.join(file)).unwrap_or_default();
    let node_stderr = read("node.stderr");
    // 1 = some scans got no command: counted below, against the node's own drop count.
    assert!(
        matches!(status.code(), Some(0 | 1)),
        "{name}: the peer failed ({status}):\n{}\n-- node stderr --\n{node_stderr}\n-- peer summary --\n{}",
        read("peer.stderr"),
        read("drives.jsonl").lines().last().unwrap_or("")
    );
    let mut drives = Vec::new();
    let mut summary = Value::Null;
    for line in read("drives.jsonl").lines() {
        let v: Value = serde_json::from_str(line).expect("the peer writes JSON lines");
        if let Some(s) = v.get("summary") {
            summary = s.clone();
            continue;
        }
        let u32_of = |k: &str| u32::try_from(v[k].as_u64().unwrap_or_else(|| panic!("{k} in {line}"))).expect("f32 bits");
        drives.push(Drive {
            stamp: (i32::try_from(v["sec"].as_i64().expect("sec")).expect("i32 sec"), u32_of("nanosec")),
            steering: u32_of("steering_angle"),
            speed: u32_of("speed"),
            after_last_scan_s: v["after_last_scan_s"].as_f64().expect("arrival time"),
        });
    }
    assert!(!summary.is_null(), "{name}: the peer wrote no summary");
    Outcome { drives, summary, node_stderr, node_alive: work.join("node.alive").exists() }
}

/// The checks every session shares: at most one command per scan, in order, bit for bit; every
/// scan the host accepts answered (see [`check_drops`] for a machine too busy to keep the rate);
/// bad scans counted as rejected; no panic; the fail-safe after the scans stop, and only then.
/// Returns the number of neutral fail-safe commands after the last scan.
fn check(name: &str, sent: &[Sent], outcome: &Outcome) -> usize {
    assert!(outcome.node_alive, "{name}: the node died:\n{}", outcome.node_stderr);
    assert!(!outcome.node_stderr.contains("panicked"), "{name}: the node panicked:\n{}", outcome.node_stderr);
    let index: HashMap<(i32, u32), usize> = sent.iter().enumerate().map(|(k, s)| ((i32::try_from(s.scan.stamp.sec).expect("i32"), s.scan.stamp.nanosec), k)).collect();
    let neutral = (0.0f32.to_bits(), 0.0f32.to_bits());
    let mut answered: Vec<usize> = Vec::new();
    let mut fail_safe_while_driving = 0;
    let mut fail_safe_after = Vec::new();
    for d in &outcome.drives {
        if let Some(&k) = index.get(&d.stamp) {
            let expected = sent[k].expected.unwrap_or_else(|| panic!("{name}: scan {k} ({}) must be rejected but was answered: {d:?}", sent[k].what));
            assert_eq!(
                (d.steering, d.speed),
                expected,
                "{name}: scan {k} ({}): command (steering {}, speed {}) is not the host's (steering {}, speed {})",
                sent[k].what,
                f32::from_bits(d.steering),
                f32::from_bits(d.speed),
                f32::from_bits(expected.0),
                f32::from_bits(expected.1)
            );
            answered.push(k);
        } else if d.stamp.0 == HANDSHAKE_SEC {
            // The peer's discovery handshake.
        } else {
            // The fail-safe: stamped with the node's clock, neutral.
            assert_eq!((d.steering, d.speed), neutral, "{name}: a command that answers no scan is not neutral: {d:?}");
            if d.after_last_scan_s > 0.0 {
                fail_safe_after.push(d.after_last_scan_s);
            } else if !answered.is_empty() {
                fail_safe_while_driving += 1;
            }
        }
    }
    if let Some(w) = answered.windows(2).find(|w| w[0] >= w[1]) {
        panic!("{name}: scan {} answered after scan {}: out of order or twice", w[1], w[0]);
    }
    let want = sent.iter().filter(|s| s.expected.is_some()).count();
    let NodeCounts { dropped, missed, rejected } = outcome.node_counts();
    check_drops(name, want - answered.len(), dropped, missed, outcome);
    let refused = sent.iter().filter(|s| s.expected.is_none()).count() as u64;
    if outcome.summary["send_stalls"].as_u64() == Some(0) {
        assert_eq!(rejected, refused, "{name}: every scan the host refuses, and only those, is counted as rejected");
    } else {
        // A refused scan may have been dropped from the queue before it was looked at.
        assert!(rejected <= refused && rejected + dropped >= refused, "{name}: {rejected} rejected, {dropped} dropped, {refused} refused by the host");
    }
    // While scans flow well within the scan timeout, the watchdog must not fire.
    let worst_late_s = outcome.summary["worst_send_late_s"].as_f64().expect("summary");
    if worst_late_s < (SCAN_TIMEOUT_MS as f64 / 1e3) / 2.0 {
        assert_eq!(fail_safe_while_driving, 0, "{name}: fail-safe commands while scans arrived on time");
    }
    // Once they stop: neutral commands, the first no sooner than the timeout after the last scan
    // (a 10 ms allowance for the peer's own timing of its last write), about one per period after.
    assert!(sent.last().is_some_and(|s| s.expected.is_some()), "{name}: the last scan is a valid one, so the timeout runs from its writing");
    let timeout_s = SCAN_TIMEOUT_MS as f64 / 1e3;
    let first = fail_safe_after.first().copied().unwrap_or_else(|| panic!("{name}: no fail-safe command after the scans stopped:\n{}", outcome.status_lines()));
    assert!(first >= timeout_s - 0.010, "{name}: the first fail-safe command came {first:.3} s after the last scan, before the {timeout_s} s timeout");
    let expected_count = (LINGER_S - timeout_s) / (FAIL_SAFE_PERIOD_MS as f64 / 1e3);
    assert!(fail_safe_after.len() as f64 >= expected_count / 2.0, "{name}: {} fail-safe commands in {LINGER_S} s after the last command, period {FAIL_SAFE_PERIOD_MS} ms", fail_safe_after.len());
    fail_safe_after.len()
}

/// `missing` answered scans got no command; the node counted `dropped` scans taken off its queue
/// (it keeps `queue_depth` waiting; the newest wins) and `missed` scans that DDS never handed it
/// (gaps in the peer's sequence numbers).
///
/// While the peer keeps its schedule the node must keep up: nothing dropped, missed or missing.
/// If the machine was too busy for the peer to keep the rate (its `send_stalls`: a write more than
/// two periods late; it then moves its schedule rather than send a burst), it was too busy for the
/// node as well, and a drop is the queue doing its job: allowed, said loudly, and every dropped or
/// missed scan must be a missing one.
fn check_drops(name: &str, missing: usize, dropped: u64, missed: u64, outcome: &Outcome) {
    let stalls = outcome.summary["send_stalls"].as_u64().expect("summary");
    if stalls == 0 {
        assert_eq!(
            (missing, dropped, missed),
            (0, 0, 0),
            "{name}: scans without a command / dropped by the node / missed before it, at a steady rate:\n{}",
            outcome.status_lines()
        );
    } else {
        let counted = (dropped + missed) as usize;
        assert!(counted <= missing, "{name}: the node counted {dropped} drops and {missed} missed scans but only {missing} scans got no command");
        if missing > 0 {
            eprintln!(
                "{name}: WARNING: the machine was overloaded ({stalls} send stalls): {missing} scan(s) got no command, {dropped} of them dropped by the node's queue, {missed} never handed to it by DDS, {} lost on the way back; the zero-drop check needs an unloaded machine",
                missing - counted
            );
        }
    }
}

fn report(name: &str, sent: &[Sent], outcome: &Outcome, fail_safe: usize) {
    let s = &outcome.summary;
    let NodeCounts { dropped, missed, rejected } = outcome.node_counts();
    eprintln!(
        "{name}: {} scans at {} Hz (discovery {:.1} s, sending {:.1} s, worst send lateness {:.1} ms, {} stalls), {} commands, {fail_safe} fail-safe after; node: dropped {dropped}, missed {missed}, rejected {rejected}",
        sent.len(),
        s["rate_hz"],
        s["discovery_s"].as_f64().unwrap_or(f64::NAN),
        s["send_s"].as_f64().unwrap_or(f64::NAN),
        s["worst_send_late_s"].as_f64().unwrap_or(f64::NAN) * 1e3,
        s["send_stalls"],
        outcome.drives.len()
    );
    eprintln!("{}", outcome.status_lines());
}

/// The 40 Hz run, the Hokuyo's own rate: as many scans as the 400 Hz run, over 250 s (the recording,
/// cycled).
const SCANS_AT_40_HZ: usize = 10_000;

#[test]
fn ten_thousand_scans_at_40_hz_get_the_host_commands_then_the_fail_safe() {
    let sent = cycled(SCANS_AT_40_HZ);
    let outcome = session("40hz", &sent, recording().scans.len(), 40.0);
    let fail_safe = check("40 Hz", &sent, &outcome);
    report("40 Hz", &sent, &outcome, fail_safe);
}

#[test]
fn ten_thousand_scans_at_400_hz_none_lost_or_reordered() {
    let sent = cycled(10_000);
    let outcome = session("400hz", &sent, recording().scans.len(), 400.0);
    let fail_safe = check("400 Hz", &sent, &outcome);
    report("400 Hz", &sent, &outcome, fail_safe);
}

/// Bad versions of a recorded scan, each named.
fn bad_scans(good: &Scan) -> Vec<(&'static str, Scan)> {
    let with = |f: &dyn Fn(&mut Scan)| {
        let mut s = good.clone();
        f(&mut s);
        s
    };
    let n = good.ranges.len();
    vec![
        ("no beams", with(&|s| (s.ranges.clear(), s.intensities.clear()).1)),
        ("half the beams", with(&|s| (s.ranges.truncate(n / 2), s.intensities.truncate(n / 2)).1)),
        ("one beam", with(&|s| (s.ranges.truncate(1), s.intensities.truncate(1)).1)),
        ("every range NaN", with(&|s| s.ranges.fill(f32::NAN))),
        ("every range zero", with(&|s| s.ranges.fill(0.0))),
        ("every range +inf", with(&|s| s.ranges.fill(f32::INFINITY))),
        (
            "some ranges NaN, inf, zero, negative",
            with(&|s| {
                for (i, r) in s.ranges.iter_mut().enumerate() {
                    match i % 10 {
                        1 => *r = f32::NAN,
                        4 => *r = f32::INFINITY,
                        6 => *r = 0.0,
                        8 => *r = -1.0,
                        _ => {}
                    }
                }
            }),
        ),
        ("angle_increment 0", with(&|s| s.angle_increment = 0.0)),
        ("angle_increment NaN", with(&|s| s.angle_increment = f32::NAN)),
        ("angle_increment +inf", with(&|s| s.angle_increment = f32::INFINITY)),
        ("angle_increment 1e30", with(&|s| s.angle_increment = 1e30)),
        ("angle_min NaN", with(&|s| s.angle_min = f32::NAN)),
    ]
}

#[test]
fn bad_scans_are_rejected_and_counted_without_a_crash() {
    const GOOD: usize = 48;
    let (scans, commands) = (&recording().scans, recorded_commands());
    let bad = bad_scans(&scans[0]);
    let mut sent = Vec::new();
    for (i, (scan, command)) in scans.iter().zip(commands).take(GOOD).enumerate() {
        // A bad scan before every fourth good one: never long enough without a valid scan for
        // the fail-safe, and the last scan is a good one (the fail-safe's timeout counts from it).
        if i % 4 == 3 {
            let (what, scan) = &bad[(i / 4) % bad.len()];
            sent.push(Sent { scan: scan.clone(), what: (*what).into(), expected: host_command(scan) });
        }
        sent.push(Sent { scan: scan.clone(), what: format!("recorded scan {i}"), expected: Some(*command) });
    }
    let sent: Vec<Sent> = sent.into_iter().enumerate().map(|(k, s)| Sent { scan: stamped(s.scan, k), ..s }).collect();
    // These are no scans by any reading: the host reference must refuse them too.
    for refused in ["no beams", "every range NaN", "every range zero", "angle_increment 0", "angle_increment NaN"] {
        assert!(sent.iter().any(|s| s.what == refused && s.expected.is_none()), "the host reference accepts a scan with {refused}");
    }
    let outcome = session("bad", &sent, sent.len(), 40.0);
    let fail_safe = check("bad scans", &sent, &outcome);
    report("bad scans", &sent, &outcome, fail_safe);
    assert!(outcome.node_stderr.contains("rejected: "), "bad scans: the node logs a rejection with its reason:\n{}", outcome.node_stderr);
}
