//! ROS 1 interop of `targets/jetson-ros` (`tinylidar-ros ros1`, feature `ros1`) against an
//! independent ROS 1 stack: Debian's roscore (a real rosmaster) and a rospy peer
//! (tests/ros/ros1_peer.py), on loopback inside a private network namespace (`unshare -rn`), so
//! nothing leaks to or from the machine's network and parallel runs cannot meet.
//!
//! The peer publishes the 400 bundled recorded scans as sensor_msgs/LaserScan at a LiDAR's rate
//! and records every ackermann_msgs/AckermannDriveStamped it gets. Every scan must get exactly one
//! command, in order, stamped with the scan's stamp and bit for bit the host int8 result (the
//! workspace's build of the same generated module: tests/ros/node.rs). Other messages may only be
//! the fail-safe's neutral commands before the first scan and after the last.
//!
//! Needs (Debian; .ci/run installs them): ros-core, python3-rospy, python3-sensor-msgs,
//! python3-genpy, python3-genmsg, util-linux (unshare), iproute2 (ip). Without them it fails and
//! says what is missing. The node is built in release, `--no-default-features --features ros1`
//! (ROS 1 only: no DDS stack to compile), in its own target folder, kept between runs.

mod ros;

use ros::node;

use std::path::{Path, PathBuf};
use std::process::Command;

use node::Subject;

/// The crate under test: the bundled L model's example crate.
fn subject() -> Subject {
    node::l_example()
}

/// Debian's interpreter: rospy and the message classes are in its dist-packages, not a venv's.
const PYTHON: &str = "/usr/bin/python3";
/// Scans per second from the peer: a Hokuyo UST-10LX's 40 Hz, the F1TENTH car's LiDAR.
const SCAN_RATE_HZ: u32 = 40;
/// The master's port inside the namespace (nothing else is there).
const MASTER_PORT: u16 = 11311;
/// Checked in every reply: the node's `--drive-frame-id` reaches the message.
const DRIVE_FRAME_ID: &str = "tinylidar_test";

/// Runs in the new network namespace: loopback up, roscore, the node, the peer; the peer's exit
/// status is the script's. Everything it started is stopped on the way out.
const SCRIPT: &str = r#"
set -u
ip link set lo up || { echo "ros1 test: cannot bring up loopback in the namespace" >&2; exit 90; }
roscore -p "$MASTER_PORT" >"$LOGS/roscore.log" 2>&1 &
core=$!
node=
cleanup() {
    [ -n "$node" ] && kill "$node" 2>/dev/null
    # roslaunch shuts rosmaster and rosout down on SIGINT.
    kill -INT "$core" 2>/dev/null
    wait
}
trap cleanup EXIT
# The master is up once it answers getPid.
i=0
until "$PYTHON" -c "import xmlrpc.client as x; x.ServerProxy('$ROS_MASTER_URI').getPid('/probe')" 2>/dev/null; do
    i=$((i + 1))
    [ "$i" -gt 150 ] && { echo "ros1 test: roscore did not come up in 15 s (see $LOGS/roscore.log)" >&2; exit 91; }
    sleep 0.1
done
"$NODE" ros1 --master-uri "$ROS_MASTER_URI" --drive-frame-id "$DRIVE_FRAME_ID" >"$LOGS/node.log" 2>&1 &
node=$!
"$PYTHON" "$PEER" --scans "$SCANS" --out "$OUT" --msg-dir "$MSG_DIR" --rate "$RATE" --frame-id "$FRAME_ID" \
    --last-stamp "$LAST_STAMP" >"$LOGS/peer.log" 2>&1
status=$?
kill -0 "$node" 2>/dev/null || { echo "ros1 test: the node exited during the run (see $LOGS/node.log)" >&2; exit 92; }
exit $status
"#;

fn require(what: &str, command: &mut Command, install: &str) {
    let ok = command.output().is_ok_and(|o| o.status.success());
    assert!(ok, "{what} is missing: `apt-get install {install}` (Debian bookworm; .ci/run does this)");
}

/// The scans as the peer reads them (see tests/ros/ros1_peer.py): per scan, little-endian
/// u32 ranges_len, intensities_len, stamp secs, nsecs; seven f32 fields; ranges; intensities.
fn write_scans(recording: &tinylidar_scans::Recording, path: &Path) {
    let mut bytes = Vec::new();
    for scan in &recording.scans {
        let len = |v: &Vec<f32>| u32::try_from(v.len()).expect("a scan's length fits u32");
        let secs = u32::try_from(scan.stamp.sec).expect("ROS 1 stamps are unsigned 32-bit seconds");
        for word in [len(&scan.ranges), len(&scan.intensities), secs, scan.stamp.nanosec] {
            bytes.extend(word.to_le_bytes());
        }
        let fields = [scan.angle_min, scan.angle_max, scan.angle_increment, scan.time_increment, scan.scan_time, scan.range_min, scan.range_max];
        for value in fields.iter().chain(&scan.ranges).chain(&scan.intensities) {
            bytes.extend(value.to_le_bytes());
        }
    }
    std::fs::write(path, bytes).expect("writes the scans file");
}

/// One command as the peer wrote it.
#[derive(Debug, PartialEq)]
struct Received {
    stamp_sec: i64,
    stamp_nanosec: u32,
    frame_id: String,
    /// steering_angle, steering_angle_velocity, speed, acceleration, jerk.
    drive: [f32; 5],
}

fn parse(out: &str) -> Vec<Received> {
    out.lines()
        .map(|line| {
            let f: Vec<&str> = line.split(' ').collect();
            assert_eq!(f.len(), 8, "a command line has eight fields: {line}");
            let float = |s: &str| f32::from_bits(u32::from_str_radix(s, 16).expect("f32 bits in hex"));
            Received {
                stamp_sec: f[0].parse().expect("secs"),
                stamp_nanosec: f[1].parse().expect("nsecs"),
                frame_id: f[2].to_string(),
                drive: [float(f[3]), float(f[4]), float(f[5]), float(f[6]), float(f[7])],
            }
        })
        .collect()
}

fn is_neutral(r: &Received) -> bool {
    r.drive.iter().all(|v| v.to_bits() == 0)
}

fn tail(path: &Path) -> String {
    let text = std::fs::read_to_string(path).unwrap_or_default();
    let lines: Vec<&str> = text.lines().collect();
    format!("--- {} ---\n{}", path.display(), lines[lines.len().saturating_sub(25)..].join("\n"))
}

#[test]
fn ros1_node_answers_every_recorded_scan_from_rospy_with_the_host_int8_command() {
    require("unshare (util-linux)", Command::new("unshare").arg("--version"), "util-linux");
    require("ip (iproute2)", Command::new("ip").arg("-V"), "iproute2");
    require("roscore (Debian's ROS 1)", Command::new("sh").args(["-c", "command -v roscore"]), "ros-core");
    require(
        "rospy with sensor_msgs, genpy and genmsg",
        Command::new(PYTHON).args(["-c", "import rospy, sensor_msgs.msg, genpy.dynamic, genmsg.gentools"]),
        "python3-rospy python3-sensor-msgs python3-genpy python3-genmsg",
    );

    let subject = subject();
    let work = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("jetson-ros1");
    // The one host build of the example (both transports) that tests/jetson.rs and
    // tests/jetson_ros.rs use too.
    let binary = ros::jetson::build_example(None);

    let recording = node::recording();
    let expected = node::expected(&subject, &recording);
    let run = work.join("run");
    let _ = std::fs::remove_dir_all(&run);
    std::fs::create_dir_all(&run).expect("creates the run folder");
    let (scans, out) = (run.join("scans.bin"), run.join("drive.txt"));
    write_scans(&recording, &scans);
    let last = expected.last().expect("the recording has scans");

    let status = Command::new("unshare")
        .args(["-rn", "/bin/sh", "-c", SCRIPT])
        .env("ROS_MASTER_URI", format!("http://127.0.0.1:{MASTER_PORT}"))
        // Every node advertises itself at loopback, the only interface in the namespace.
        .env("ROS_IP", "127.0.0.1")
        .env_remove("ROS_HOSTNAME")
        .env("ROS_HOME", run.join("ros_home"))
        .env("MASTER_PORT", MASTER_PORT.to_string())
        .env("LOGS", &run)
        .env("PYTHON", PYTHON)
        .env("NODE", &binary)
        .env("PEER", ros::jetson::root().join("tests/ros/ros1_peer.py"))
        .env("MSG_DIR", ros::jetson::root().join("tests/ros/msg"))
        .env("SCANS", &scans)
        .env("OUT", &out)
        .env("RATE", SCAN_RATE_HZ.to_string())
        .env("FRAME_ID", &recording.scans[0].frame_id)
        .env("DRIVE_FRAME_ID", DRIVE_FRAME_ID)
        .env("LAST_STAMP", format!("{}.{:09}", last.stamp_sec, last.stamp_nanosec))
        .status()
        .expect("unshare runs");
    let logs = || [run.join("peer.log"), run.join("node.log"), run.join("roscore.log")].iter().map(|p| tail(p)).collect::<Vec<_>>().join("\n");
    assert!(status.success(), "the ROS 1 run failed ({status}):\n{}", logs());

    let received = parse(&std::fs::read_to_string(&out).expect("the peer wrote its output"));
    // Replies are the messages stamped like a scan; the rest must be the fail-safe's neutral
    // commands, and only while the node had no scan: before the first reply or after the last.
    let is_reply = |r: &Received| expected.iter().any(|e| (e.stamp_sec, e.stamp_nanosec) == (r.stamp_sec, r.stamp_nanosec));
    let first = received.iter().position(is_reply).unwrap_or_else(|| panic!("no reply to any scan:\n{}", logs()));
    let end = received.iter().rposition(is_reply).expect("a reply") + 1;
    for (at, r) in received.iter().enumerate().filter(|(_, r)| !is_reply(r)) {
        assert!(is_neutral(r), "message {at} answers no scan and is not neutral: {r:?}");
        assert!(at < first || at >= end, "fail-safe command {at} between the replies (the node lost scans?): {r:?}\n{}", logs());
    }
    let replies: Vec<&Received> = received[first..end].iter().collect();
    assert_eq!(replies.len(), expected.len(), "one command per scan, none lost or duplicated:\n{}", logs());
    for (scan, (r, e)) in replies.iter().zip(&expected).enumerate() {
        let want = Received {
            stamp_sec: e.stamp_sec,
            stamp_nanosec: e.stamp_nanosec,
            frame_id: DRIVE_FRAME_ID.into(),
            drive: [e.steering_rad, 0.0, e.speed_mps, 0.0, 0.0],
        };
        assert_eq!(r.drive.map(f32::to_bits), want.drive.map(f32::to_bits), "scan {scan}: command bits (steering, -, speed, -, -)");
        assert_eq!(**r, want, "scan {scan}: in order, stamped with its scan");
    }
    // The model must actually steer: not one constant command over the whole drive.
    assert!(expected.iter().any(|e| e.steering_rad != expected[0].steering_rad), "steering varies over the recording");
}
