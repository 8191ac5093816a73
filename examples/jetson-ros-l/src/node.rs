//! The node's loop, the same for every transport: scans in from a [`ScanSource`], commands out
//! through a [`DriveSink`], the fail-safe and the status line.
//!
//! A transport is a [`ScanSource`] that hands over each scan as an [`Arrival`] (ROS 2: the
//! subscription itself, read on the loop's thread; ROS 1: a channel fed by a receiving task), and
//! a [`DriveSink`] that publishes. The loop takes scans in
//! arrival order. When it falls behind, at most `queue_depth` scans wait: older ones are dropped
//! and counted, so the newest scan always wins. Once no valid scan has arrived for the scan
//! timeout, it publishes neutral commands (steering 0, speed 0) every `fail_safe_period`.

use std::collections::VecDeque;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::{Receiver, RecvTimeoutError};
use std::time::{Duration, Instant, SystemTime, UNIX_EPOCH};

use tinylidar_runtime::Command;

use crate::driver::Driver;
use crate::msgs::{AckermannDrive, AckermannDriveStamped, Header, LaserScan, Time};
use crate::params::Params;
use crate::stats::Window;

/// A scan as the transport received it.
#[derive(Debug, Clone)]
pub struct Arrival {
    pub scan: LaserScan,
    /// When the transport had it: the start of the latency the status line reports.
    pub received: Instant,
}

/// Where scans come from: the transport's side of the loop.
pub trait ScanSource {
    /// Waits at most `timeout` for a scan, then moves every scan that has arrived into `queue`,
    /// oldest first. False once the transport has closed: no scan will come again.
    fn wait(&mut self, timeout: Duration, queue: &mut VecDeque<Arrival>) -> bool;

    /// Scans that were published but never arrived, since the last call; `None` if the transport
    /// cannot tell.
    fn take_missed(&mut self) -> Option<u64> {
        None
    }
}

/// A transport whose receiving thread or task sends each scan into a channel (ROS 1's).
impl ScanSource for Receiver<Arrival> {
    fn wait(&mut self, timeout: Duration, queue: &mut VecDeque<Arrival>) -> bool {
        let open = match self.recv_timeout(timeout) {
            Ok(arrival) => {
                queue.push_back(arrival);
                true
            }
            Err(RecvTimeoutError::Timeout) => true,
            Err(RecvTimeoutError::Disconnected) => false,
        };
        queue.extend(self.try_iter());
        open
    }
}

/// Where commands go.
pub trait DriveSink {
    fn publish(&mut self, drive: &AckermannDriveStamped) -> Result<(), String>;
}

/// How long the loop waits for a scan before it checks the fail-safe, the log and the stop flag
/// again, at most.
const IDLE_WAKEUP: Duration = Duration::from_millis(50);

/// Runs until `stop` is set or the transport closes the channel; returns the whole run's counts.
pub fn run(mut driver: Driver, params: &Params, scans: &mut dyn ScanSource, sink: &mut dyn DriveSink, stop: &AtomicBool) -> Window {
    let start = Instant::now();
    let micros = |at: Instant| u64::try_from(at.saturating_duration_since(start).as_micros()).unwrap_or(u64::MAX);
    let mut queue: VecDeque<Arrival> = VecDeque::with_capacity(params.queue_depth + 1);
    let (mut window, mut total) = (Window::default(), Window::default());
    let mut window_start = start;
    let mut next_fail_safe = start;
    let mut channel_open = true;
    // Whether the fail-safe has the car: logged when it takes over and when scans bring it back.
    let mut failing = false;

    while channel_open && !stop.load(Ordering::Relaxed) {
        let now = Instant::now();
        let wait = IDLE_WAKEUP.min(next_fail_safe.saturating_duration_since(now)).min((window_start + params.log_period).saturating_duration_since(now));
        channel_open = scans.wait(wait, &mut queue);
        if let Some(missed) = scans.take_missed() {
            *window.counters.missed.get_or_insert(0) += missed;
        }
        while queue.len() > params.queue_depth {
            queue.pop_front();
            window.counters.received += 1;
            window.counters.dropped += 1;
        }

        while let Some(arrival) = queue.pop_front() {
            window.counters.received += 1;
            match driver.decide(&arrival.scan, micros(arrival.received)) {
                Ok(decision) => {
                    let drive = drive_message(&params.drive_frame_id, arrival.scan.header.stamp, decision.command.command);
                    match sink.publish(&drive) {
                        Ok(()) => {
                            window.counters.commanded += 1;
                            window.latency.push(arrival.received.elapsed());
                            window.inference.push(decision.inference);
                        }
                        Err(error) => {
                            window.counters.publish_errors += 1;
                            eprintln!("tinylidar-ros: publishing a command failed: {error}");
                        }
                    }
                    if failing {
                        eprintln!("tinylidar-ros: valid scans again: driving");
                        failing = false;
                    }
                    // The watchdog is checked again right after the queue is empty.
                    next_fail_safe = Instant::now();
                }
                Err(rejection) => {
                    window.counters.rejected += 1;
                    // The first rejection of a window is logged at once, the rest in the status line.
                    if window.last_rejection.is_none() {
                        eprintln!("tinylidar-ros: scan stamped {}.{:09} rejected: {rejection}", arrival.scan.header.stamp.sec, arrival.scan.header.stamp.nanosec);
                    }
                    window.last_rejection = Some(rejection.to_string());
                }
            }
        }

        let now = Instant::now();
        if now >= next_fail_safe {
            if let Err(reason) = driver.watchdog(micros(now)) {
                let drive = drive_message(&params.drive_frame_id, wall_clock(), Command::NEUTRAL);
                match sink.publish(&drive) {
                    Ok(()) => window.counters.fail_safe += 1,
                    Err(error) => {
                        window.counters.publish_errors += 1;
                        eprintln!("tinylidar-ros: publishing the fail-safe command failed: {error}");
                    }
                }
                if !failing {
                    eprintln!("tinylidar-ros: fail-safe: {reason}; publishing neutral commands");
                    failing = true;
                }
                next_fail_safe = now + params.fail_safe_period;
            } else {
                // Checked again when the last scan's timeout runs out.
                next_fail_safe = now + Duration::from_micros(driver.commands().scan_timeout_us);
            }
        }
        if now >= window_start + params.log_period {
            eprintln!("tinylidar-ros: {}", window.line(now - window_start));
            total.absorb(std::mem::take(&mut window));
            window_start = now;
        }
    }
    total.absorb(window);
    total
}

impl Window {
    /// Adds `other`'s counts and samples to `self`.
    fn absorb(&mut self, mut other: Window) {
        let (c, o) = (&mut self.counters, &other.counters);
        c.received += o.received;
        c.commanded += o.commanded;
        c.rejected += o.rejected;
        c.dropped += o.dropped;
        c.fail_safe += o.fail_safe;
        c.publish_errors += o.publish_errors;
        if let Some(missed) = o.missed {
            *c.missed.get_or_insert(0) += missed;
        }
        self.latency.append(&mut other.latency);
        self.inference.append(&mut other.inference);
        if other.last_rejection.is_some() {
            self.last_rejection = other.last_rejection;
        }
    }
}

/// The command message: stamped with the scan it answers (so a consumer can match and time it),
/// or with the wall clock for the fail-safe's neutral commands.
pub fn drive_message(frame_id: &str, stamp: Time, command: Command) -> AckermannDriveStamped {
    AckermannDriveStamped {
        header: Header { stamp, frame_id: frame_id.to_string() },
        drive: AckermannDrive { steering_angle: command.steering_rad, speed: command.speed_mps, ..AckermannDrive::default() },
    }
}

fn wall_clock() -> Time {
    let since_epoch = SystemTime::now().duration_since(UNIX_EPOCH).unwrap_or_default();
    Time { sec: i32::try_from(since_epoch.as_secs()).unwrap_or(i32::MAX), nanosec: since_epoch.subsec_nanos() }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::driver::MODEL_LAYOUT;
    use crate::params::Overrides;
    use std::sync::mpsc;

    #[derive(Default)]
    struct Collect(Vec<AckermannDriveStamped>);
    impl DriveSink for Collect {
        fn publish(&mut self, drive: &AckermannDriveStamped) -> Result<(), String> {
            self.0.push(drive.clone());
            Ok(())
        }
    }

    fn scan(sec: i32, range_m: f32) -> Arrival {
        Arrival {
            scan: LaserScan {
                header: Header { stamp: Time { sec, nanosec: 0 }, frame_id: "laser".into() },
                angle_min: crate::model::SCAN_ANGLE_MIN_RAD,
                angle_increment: crate::model::SCAN_ANGLE_INCREMENT_RAD,
                range_max: 30.0,
                ranges: vec![range_m; MODEL_LAYOUT.beams],
                ..LaserScan::default()
            },
            received: Instant::now(),
        }
    }

    #[test]
    fn every_scan_queued_within_the_depth_is_answered_in_order_then_the_fail_safe_runs() {
        let params = Overrides { scan_timeout_ms: Some(20), fail_safe_period_ms: Some(5), ..Overrides::default() }.resolve().unwrap();
        let driver = Driver::new(params.commands).unwrap();
        let (tx, mut rx) = mpsc::channel();
        for sec in 1..=params.queue_depth as i32 {
            tx.send(scan(sec, sec as f32)).unwrap();
        }
        tx.send(scan(99, f32::NAN)).unwrap();
        let stop = AtomicBool::new(false);
        let mut sink = Collect::default();
        let stopper = std::thread::spawn(move || {
            std::thread::sleep(Duration::from_millis(150));
            drop(tx);
        });
        // Five scans queued, depth four: the oldest is dropped, the NaN scan is rejected.
        let total = run(driver, &params, &mut rx, &mut sink, &stop);
        stopper.join().unwrap();
        let stamps: Vec<i32> = sink.0.iter().take_while(|d| d.header.stamp.sec < 1_000).map(|d| d.header.stamp.sec).collect();
        assert_eq!(stamps, (2..=params.queue_depth as i32).collect::<Vec<_>>());
        assert_eq!((total.counters.dropped, total.counters.rejected), (1, 1));
        assert!(total.counters.fail_safe >= 5, "{:?}", total.counters);
        let neutral = sink.0.last().unwrap();
        assert_eq!((neutral.drive.steering_angle, neutral.drive.speed), (0.0, 0.0));
    }
}
