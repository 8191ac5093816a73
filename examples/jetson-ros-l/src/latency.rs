//! `tinylidar-ros latency`: the node's end-to-end latency on this machine, measured, not assumed.
//!
//! The node runs in this process with its ROS 2 transport; a second DDS participant (its own
//! ros2-client context, as a separate program would have) publishes recorded scans at a fixed
//! rate on the scan topic and subscribes to the drive topic, over the loopback network. It matches
//! every command to its scan by the header stamp the node copies, and prints p50 / p99 / max of
//! (a) scan published -> command received by the peer (both DDS hops and the node), (b) scan
//! arrival at the node -> command published (the node: preprocessing, model, mapping, publish),
//! and (c) the model alone, with lost and reordered commands counted.

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{mpsc, Arc};
use std::time::{Duration, Instant};

use ros2_client::{Context, ContextOptions, MessageTypeName, NodeName, NodeOptions};

use crate::driver::Driver;
use crate::msgs::{type_name, AckermannDriveStamped, LaserScan, Time};
use crate::params::Params;
use crate::ros2;
use crate::stats::Samples;

/// Stamps of the measured scans start here (seconds), far from real clocks, so a command is
/// matched to its scan by its stamp and the fail-safe's wall-clock stamps never match.
const FIRST_STAMP_SEC: i32 = 1_000_000;
/// The warm-up scan's stamp: resent until the node answers it (both directions are matched).
const WARM_UP_STAMP_SEC: i32 = 999_999;
/// How long to wait for discovery, and for the last commands after the last scan.
const DISCOVERY_TIMEOUT: Duration = Duration::from_secs(20);
const DRAIN_TIMEOUT: Duration = Duration::from_secs(2);

pub struct Run {
    pub scans: usize,
    pub rate_hz: f64,
    pub domain_id: u16,
}

/// Runs the benchmark and prints its table to stdout.
pub fn run(params: &Params, driver: Driver, recorded: &[LaserScan], run: &Run) -> Result<(), Box<dyn std::error::Error>> {
    if recorded.is_empty() {
        return Err("the recording has no scans".into());
    }
    if !(run.rate_hz.is_finite() && run.rate_hz > 0.0) {
        return Err(format!("--rate-hz must be a positive number of scans per second, not {}", run.rate_hz).into());
    }
    let stop = Arc::new(AtomicBool::new(false));
    let node = {
        let (params, stop, domain_id) = (params.clone(), Arc::clone(&stop), run.domain_id);
        std::thread::Builder::new().name("node".into()).spawn(move || ros2::run(&params, driver, domain_id, &stop).map_err(|e| e.to_string()))?
    };

    let context = Context::with_options(ContextOptions::new().domain_id(run.domain_id)).map_err(|e| format!("starting the peer's DDS: {e:?}"))?;
    let mut peer = context.new_node(NodeName::new("/", "tinylidar_latency_peer").map_err(|e| format!("{e:?}"))?, NodeOptions::new()).map_err(|e| format!("{e:?}"))?;
    let (scan_package, scan_type) = type_name::LASER_SCAN;
    let (drive_package, drive_type) = type_name::ACKERMANN_DRIVE_STAMPED;
    let scan_topic = peer.create_topic(&ros2::topic_name(&params.scan_topic)?, MessageTypeName::new(scan_package, scan_type), &ros2::sensor_data_qos()).map_err(|e| format!("{e:?}"))?;
    let drive_topic = peer.create_topic(&ros2::topic_name(&params.drive_topic)?, MessageTypeName::new(drive_package, drive_type), &ros2::command_qos()).map_err(|e| format!("{e:?}"))?;
    let scans = peer.create_publisher::<LaserScan>(&scan_topic, None).map_err(|e| format!("{e:?}"))?;
    let drives = peer.create_subscription::<AckermannDriveStamped>(&drive_topic, None).map_err(|e| format!("{e:?}"))?;

    // The peer's receiving side: every command with the time it came.
    let (received_tx, received) = mpsc::channel::<(Time, Instant)>();
    let receiving = Arc::new(AtomicBool::new(true));
    let receiver = {
        let receiving = Arc::clone(&receiving);
        std::thread::spawn(move || {
            ros2::take_each(&drives, "drive", &|| receiving.load(Ordering::Relaxed), |drive: AckermannDriveStamped| {
                received_tx.send((drive.header.stamp, Instant::now())).is_ok()
            })
        })
    };

    // Warm-up: until the node answers, discovery is not done.
    let started = Instant::now();
    let mut warm_up = recorded[0].clone();
    warm_up.header.stamp = Time { sec: WARM_UP_STAMP_SEC, nanosec: 0 };
    'discovery: loop {
        if started.elapsed() > DISCOVERY_TIMEOUT {
            return Err(format!("no answer from the node within {DISCOVERY_TIMEOUT:?}: DDS discovery failed (is multicast on the loopback interface allowed?)").into());
        }
        scans.publish(warm_up.clone()).map_err(|e| format!("{e:?}"))?;
        let wait_until = Instant::now() + Duration::from_millis(100);
        while let Ok((stamp, _)) = received.recv_timeout(wait_until.saturating_duration_since(Instant::now())) {
            if stamp.sec == WARM_UP_STAMP_SEC {
                break 'discovery;
            }
        }
    }
    // Let the warm-up's answers pass.
    std::thread::sleep(Duration::from_millis(300));
    received.try_iter().for_each(drop);

    let period = Duration::from_secs_f64(1.0 / run.rate_hz);
    let mut sent_at = Vec::with_capacity(run.scans);
    let first_send = Instant::now();
    for i in 0..run.scans {
        let due = first_send + period.mul_f64(i as f64);
        // Sleeping, not spinning: on a small machine the DDS threads need the cores.
        std::thread::sleep(due.saturating_duration_since(Instant::now()));
        let mut scan = recorded[i % recorded.len()].clone();
        scan.header.stamp = Time { sec: FIRST_STAMP_SEC + i32::try_from(i).unwrap_or(i32::MAX - FIRST_STAMP_SEC), nanosec: 0 };
        sent_at.push(Instant::now());
        scans.publish(scan).map_err(|e| format!("publishing scan {i}: {e:?}"))?;
    }
    let mut round_trip = Samples::default();
    let (mut answered, mut reordered, mut last_index) = (vec![false; run.scans], 0usize, None::<usize>);
    let drain_until = Instant::now() + DRAIN_TIMEOUT;
    while let Ok((stamp, at)) = received.recv_timeout(drain_until.saturating_duration_since(Instant::now())) {
        let Some(index) = stamp.sec.checked_sub(FIRST_STAMP_SEC).and_then(|i| usize::try_from(i).ok()).filter(|&i| i < run.scans) else {
            continue;
        };
        if last_index.is_some_and(|last| index <= last) {
            reordered += 1;
        }
        last_index = Some(index);
        answered[index] = true;
        round_trip.push(at - sent_at[index]);
        if answered.iter().all(|&a| a) {
            break;
        }
    }
    receiving.store(false, Ordering::Relaxed);
    receiver.join().map_err(|_| "the peer's receiving thread panicked")??;
    stop.store(true, Ordering::Relaxed);
    let mut node_window = node.join().map_err(|_| "the node's thread panicked")??;

    let lost = answered.iter().filter(|&&a| !a).count();
    let ms = |us: Option<u32>| us.map_or_else(|| "-".to_string(), |us| format!("{:.3}", f64::from(us) / 1e3));
    println!("# tinylidar-ros latency: {} on {}", crate::model_line(), cpu_name());
    println!("# {} scans at {} Hz over loopback DDS (domain {}), node and peer in one process", run.scans, run.rate_hz, run.domain_id);
    println!("{:<48} {:>9} {:>9} {:>9}", "milliseconds", "p50", "p99", "max");
    let row = |what: &str, samples: &mut Samples| {
        println!("{what:<48} {:>9} {:>9} {:>9}", ms(samples.quantile_us(0.5)), ms(samples.quantile_us(0.99)), ms(samples.quantile_us(1.0)));
    };
    row("scan published -> command received (peer)", &mut round_trip);
    row("scan arrival -> command published (node)", &mut node_window.latency);
    row("model inference", &mut node_window.inference);
    let c = &node_window.counters;
    println!(
        "commands lost {lost}, reordered {reordered}; node: dropped {} (queue full), missed {} (never taken from DDS), rejected {}",
        c.dropped,
        c.missed.unwrap_or(0),
        c.rejected
    );
    Ok(())
}

/// The CPU's model name from /proc/cpuinfo (Linux), for the table's header.
fn cpu_name() -> String {
    std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|info| info.lines().find_map(|l| l.split_once(':').filter(|(k, _)| k.trim() == "model name").map(|(_, v)| v.trim().to_string())))
        .unwrap_or_else(|| std::env::consts::ARCH.to_string())
}
