"""An independent ROS 2 peer for the tinylidar-ros node, written with Eclipse Cyclone DDS
(PyPI `cyclonedds`), which is also what `rmw_cyclonedds_cpp` uses under ROS 2.

It speaks the ROS 2 wire conventions directly: topic `rt/<name>`, type names
`<package>::msg::dds_::<Name>_`, plain (XCDR1) CDR, the messages' fields in IDL order. It publishes
LaserScans as a LiDAR driver does (sensor-data QoS: best effort, keep last 5) and subscribes to the
commands as a motor controller does (reliable, as the node publishes them).

    python ros2_peer.py --scans IN.jsonl --out OUT.jsonl --rate 40 [--count N] [--linger 0.5] [--timeout 60]

IN.jsonl (written by tests/jetson_ros.rs): one scan per line. Every float is given as its IEEE
754 bits so nothing is rounded on the way: scalars as an unsigned integer, `ranges` and
`intensities` as the hex of their little-endian f32 bytes.

    {"sec": 1000, "nanosec": 0, "frame_id": "laser", "angle_min": <u32>, "angle_max": <u32>,
     "angle_increment": <u32>, "time_increment": <u32>, "scan_time": <u32>, "range_min": <u32>,
     "range_max": <u32>, "ranges": "<hex>", "intensities": "<hex>", "answered": true}

`answered` says whether the node is expected to answer the scan (false for deliberately bad ones);
the peer sends the scans at `--rate` (`--count N`: N scans, the file's over and over, the c-th
repetition's stamps `c * <scans in the file>` seconds later, so every stamp stays unique), and stops once every answered scan has its command (matched
by header stamp, which the node copies from the scan) or no further one has come for
`SETTLE_S`, then records `--linger` seconds more: the fail-safe's neutral commands once scans stop.

Before the first scan it waits for discovery both ways: its scan writer must have matched the
node's reader (publication-matched status) and its command reader the node's writer. That still
does not prove the node has matched *our writer* (DDS matching is one-sided, and RustDDS drops
data from writers it has not matched yet), so it then sends a handshake scan, stamped
`HANDSHAKE_SEC`, every `HANDSHAKE_PERIOD_S` until one is answered. The test's scans must not use
that stamp.

OUT.jsonl: one line per received command, in arrival order:

    {"sec": .., "nanosec": .., "frame_id": "..", "steering_angle": <u32>, "speed": <u32>,
     "steering_angle_velocity": <u32>, "acceleration": <u32>, "jerk": <u32>,
     "after_last_scan_s": <seconds since the last scan was written, negative before>}

and the last line is a summary: {"summary": {...}} (scans sent, worst send lateness, stalls:
writes so late that the schedule moved, ...).
Exit status 0 when every answered scan got its command, 1 when some did not (a node that cannot
keep up drops scans; the output says which were answered), 2 on a setup error.
"""

import argparse
import copy
import dataclasses
import json
import struct
import sys
import threading
import time
from dataclasses import dataclass

from cyclonedds.core import Policy, Qos, ReadCondition, SampleState, ViewState, InstanceState, WaitSet
from cyclonedds.domain import DomainParticipant
from cyclonedds.idl import IdlStruct
from cyclonedds.idl.types import float32, int32, sequence, uint32
from cyclonedds.pub import DataWriter
from cyclonedds.sub import DataReader
from cyclonedds.topic import Topic
from cyclonedds.util import duration

# Stamp of the handshake scans (sec; nanosec counts the attempts).
HANDSHAKE_SEC = 1
HANDSHAKE_PERIOD_S = 0.1
# How long discovery may take before the peer gives up.
DISCOVERY_TIMEOUT_S = 20.0
# A write later than this many periods (the machine was busy) moves the schedule instead of
# catching up with a burst: a burst is a sensor the node cannot keep up with, which is not what a
# rate test measures. The node's queue (4 scans by default) absorbs the catch-up below it.
CATCH_UP_PERIODS = 2
# After the last scan, the peer stops waiting for missing commands once none has come for this long.
SETTLE_S = 1.0
# The receiving thread looks at its stop flag this often.
RECEIVE_WAKEUP_MS = 50


# --- the ROS 2 messages, as rosidl generates them for DDS -------------------------------------

@dataclass
class Time(IdlStruct, typename="builtin_interfaces::msg::dds_::Time_"):
    sec: int32
    nanosec: uint32


@dataclass
class Header(IdlStruct, typename="std_msgs::msg::dds_::Header_"):
    stamp: Time
    frame_id: str


@dataclass
class LaserScan(IdlStruct, typename="sensor_msgs::msg::dds_::LaserScan_"):
    header: Header
    angle_min: float32
    angle_max: float32
    angle_increment: float32
    time_increment: float32
    scan_time: float32
    range_min: float32
    range_max: float32
    ranges: sequence[float32]
    intensities: sequence[float32]


@dataclass
class AckermannDrive(IdlStruct, typename="ackermann_msgs::msg::dds_::AckermannDrive_"):
    steering_angle: float32
    steering_angle_velocity: float32
    speed: float32
    acceleration: float32
    jerk: float32


@dataclass
class AckermannDriveStamped(IdlStruct, typename="ackermann_msgs::msg::dds_::AckermannDriveStamped_"):
    header: Header
    drive: AckermannDrive


# --- exact f32 values ---------------------------------------------------------------------------

def f32(bits):
    """The float whose f32 bits are `bits` (exact: every f32 is a double)."""
    return struct.unpack("<f", struct.pack("<I", bits))[0]


def bits(value):
    """The f32 bits of `value` (which came from an f32, so packing it is exact)."""
    return struct.unpack("<I", struct.pack("<f", value))[0]


def f32_array(hex_bytes):
    raw = bytes.fromhex(hex_bytes)
    return list(struct.unpack(f"<{len(raw) // 4}f", raw))


def scan_from_json(line):
    s = json.loads(line)
    scan = LaserScan(
        header=Header(stamp=Time(sec=s["sec"], nanosec=s["nanosec"]), frame_id=s["frame_id"]),
        angle_min=f32(s["angle_min"]),
        angle_max=f32(s["angle_max"]),
        angle_increment=f32(s["angle_increment"]),
        time_increment=f32(s["time_increment"]),
        scan_time=f32(s["scan_time"]),
        range_min=f32(s["range_min"]),
        range_max=f32(s["range_max"]),
        ranges=f32_array(s["ranges"]),
        intensities=f32_array(s["intensities"]),
    )
    return scan, bool(s["answered"])


# --- the peer -----------------------------------------------------------------------------------

class Commands:
    """Receives every AckermannDriveStamped on its own thread."""

    def __init__(self, reader):
        self.reader = reader
        self.lock = threading.Lock()
        self.received = []  # (AckermannDriveStamped, monotonic arrival time)
        self.stamps = set()
        self.stop = threading.Event()
        self.thread = threading.Thread(target=self._run, daemon=True)
        self.thread.start()

    def _run(self):
        waitset = WaitSet(self.reader.participant)
        condition = ReadCondition(self.reader, ViewState.Any | InstanceState.Any | SampleState.NotRead)
        waitset.attach(condition)
        while not self.stop.is_set():
            waitset.wait(duration(milliseconds=RECEIVE_WAKEUP_MS))
            while True:
                samples = self.reader.take(N=256, condition=condition)
                if not samples:
                    break
                now = time.monotonic()
                with self.lock:
                    for sample in samples:
                        self.received.append((sample, now))
                        self.stamps.add((sample.header.stamp.sec, sample.header.stamp.nanosec))

    def has(self, stamp):
        with self.lock:
            return stamp in self.stamps

    def missing(self, stamps):
        with self.lock:
            return [s for s in stamps if s not in self.stamps]

    def finish(self):
        self.stop.set()
        self.thread.join()
        return self.received


def wait_until(condition, timeout_s, what):
    deadline = time.monotonic() + timeout_s
    while not condition():
        if time.monotonic() > deadline:
            raise TimeoutError(f"no {what} within {timeout_s} s")
        time.sleep(0.01)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--scans", required=True, help="scans to send, JSON lines (see the module doc)")
    ap.add_argument("--out", required=True, help="received commands, JSON lines")
    ap.add_argument("--rate", type=float, required=True, help="scans per second")
    ap.add_argument("--count", type=int, help="scans to send, cycling the file (default: the file once)")
    ap.add_argument("--scan-topic", default="rt/scan")
    ap.add_argument("--drive-topic", default="rt/drive")
    ap.add_argument("--linger", type=float, default=0.5, help="seconds to record after the last command")
    ap.add_argument("--timeout", type=float, default=60.0, help="give up after this many seconds")
    args = ap.parse_args()

    with open(args.scans) as f:
        scans = [scan_from_json(line) for line in f if line.strip()]
    count = len(scans) if args.count is None else args.count

    def nth(k):
        """The k-th scan to send and whether it is answered."""
        scan, answered = scans[k % len(scans)]
        repetition = k // len(scans)
        if repetition:
            stamp = Time(sec=scan.header.stamp.sec + repetition * len(scans), nanosec=scan.header.stamp.nanosec)
            scan = dataclasses.replace(scan, header=Header(stamp=stamp, frame_id=scan.header.frame_id))
        return scan, answered

    answered = [(s.header.stamp.sec, s.header.stamp.nanosec) for s, a in map(nth, range(count)) if a]
    if any(sec == HANDSHAKE_SEC for sec, _ in answered):
        print(f"ros2_peer: the scans must not use the handshake stamp sec={HANDSHAKE_SEC}", file=sys.stderr)
        return 2
    started = time.monotonic()

    participant = DomainParticipant(0)
    xcdr1 = Policy.DataRepresentation(use_cdrv0_representation=True)
    # As a LiDAR driver publishes under ROS 2's sensor-data profile.
    scan_qos = Qos(Policy.Reliability.BestEffort, Policy.History.KeepLast(5), Policy.Durability.Volatile, xcdr1)
    # Reliable like the node's writer; keep everything so a slow Python loop loses nothing.
    drive_qos = Qos(Policy.Reliability.Reliable(duration(milliseconds=100)), Policy.History.KeepAll,
                    Policy.Durability.Volatile, xcdr1)
    writer = DataWriter(participant, Topic(participant, args.scan_topic, LaserScan), qos=scan_qos)
    reader = DataReader(participant, Topic(participant, args.drive_topic, AckermannDriveStamped), qos=drive_qos)
    commands = Commands(reader)

    try:
        wait_until(lambda: writer.get_publication_matched_status().current_count > 0, DISCOVERY_TIMEOUT_S,
                   "subscriber on " + args.scan_topic)
        wait_until(lambda: reader.get_subscription_matched_status().current_count > 0, DISCOVERY_TIMEOUT_S,
                   "publisher on " + args.drive_topic)
        # A copy: the first scan itself is sent later with its own stamp.
        handshake, attempt = copy.deepcopy(scans[0][0]), 0
        deadline = time.monotonic() + DISCOVERY_TIMEOUT_S
        while True:
            attempt += 1
            handshake.header.stamp = Time(sec=HANDSHAKE_SEC, nanosec=attempt)
            writer.write(handshake)
            time.sleep(HANDSHAKE_PERIOD_S)
            if any(commands.has((HANDSHAKE_SEC, n)) for n in range(1, attempt + 1)):
                break
            if time.monotonic() > deadline:
                raise TimeoutError(f"no answer to {attempt} handshake scans within {DISCOVERY_TIMEOUT_S} s")
    except TimeoutError as e:
        print(f"ros2_peer: {e}", file=sys.stderr)
        commands.finish()
        return 2
    discovered = time.monotonic()

    # Paced on an absolute schedule, so small delays do not add up; see CATCH_UP_PERIODS.
    period = 1.0 / args.rate
    t0 = time.monotonic() + period
    worst_late, stalls = 0.0, 0
    for k in range(count):
        scan, _ = nth(k)
        due = t0 + k * period
        now = time.monotonic()
        if now < due:
            time.sleep(due - now)
        late = time.monotonic() - due
        worst_late = max(worst_late, late)
        if late > CATCH_UP_PERIODS * period:
            stalls += 1
            t0 += late
        writer.write(scan)
    last_scan = time.monotonic()

    deadline = started + args.timeout
    missing = commands.missing(answered)
    settled = time.monotonic() + SETTLE_S
    while missing and time.monotonic() < min(deadline, settled):
        time.sleep(0.01)
        still = commands.missing(answered)
        if len(still) < len(missing):
            settled = time.monotonic() + SETTLE_S
        missing = still
    time.sleep(args.linger)
    received = commands.finish()

    with open(args.out, "w") as out:
        for drive, at in received:
            d = drive.drive
            out.write(json.dumps({
                "sec": drive.header.stamp.sec, "nanosec": drive.header.stamp.nanosec,
                "frame_id": drive.header.frame_id,
                "steering_angle": bits(d.steering_angle), "speed": bits(d.speed),
                "steering_angle_velocity": bits(d.steering_angle_velocity),
                "acceleration": bits(d.acceleration), "jerk": bits(d.jerk),
                "after_last_scan_s": at - last_scan,
            }) + "\n")
        out.write(json.dumps({"summary": {
            "scans_sent": count, "rate_hz": args.rate, "handshake_scans": attempt,
            "discovery_s": discovered - started, "send_s": last_scan - t0,
            "worst_send_late_s": worst_late, "send_stalls": stalls, "commands_received": len(received), "missing": len(missing),
        }}) + "\n")
    if missing:
        print(f"ros2_peer: {len(missing)} of {len(answered)} scans got no command", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
