//! The ROS 2 transport: ros2-client over RustDDS, interoperable with rclcpp/rclpy nodes on the
//! standard DDS wire (`rt/<topic>`, `<package>::msg::dds_::<Name>_` types), Humble and later.

use std::collections::{HashMap, VecDeque};
use std::hash::Hash;
use std::sync::atomic::AtomicBool;
use std::time::{Duration, Instant};

use mio::{Events, Poll, PollOpt, Ready, Token};
use ros2_client::{Context, ContextOptions, MessageInfo, MessageTypeName, Name, NodeName, NodeOptions, Publisher, Subscription};
use rustdds::policy::{Durability, History, Reliability};
use rustdds::{QosPolicies, QosPolicyBuilder, GUID};

use crate::driver::Driver;
use crate::msgs::{type_name, AckermannDriveStamped, LaserScan};
use crate::node::{self, Arrival, DriveSink, ScanSource};
use crate::params::Params;
use crate::stats::Window;

/// ROS 2's sensor-data profile (`rmw_qos_profile_sensor_data`): a late scan is worthless, so no
/// retransmissions; keep the last five.
pub fn sensor_data_qos() -> QosPolicies {
    QosPolicyBuilder::new()
        .reliability(Reliability::BestEffort)
        .history(History::KeepLast { depth: 5 })
        .durability(Durability::Volatile)
        .build()
}

/// ROS 2's default profile for the commands: reliable, keep the last ten.
pub fn command_qos() -> QosPolicies {
    QosPolicyBuilder::new()
        .reliability(Reliability::Reliable { max_blocking_time: rustdds::Duration::from_millis(100) })
        .history(History::KeepLast { depth: 10 })
        .durability(Durability::Volatile)
        .build()
}

/// How often [`take_each`] looks up from its subscription to ask whether to go on.
const RECEIVE_WAKEUP: Duration = Duration::from_millis(100);

/// A topic name as ros2-client wants it: `/scan` or `scan` -> namespace `/`, base `scan`;
/// `/car/scan` -> `/car`, `scan`.
pub fn topic_name(full: &str) -> Result<Name, String> {
    let absolute = if full.starts_with('/') { full.to_string() } else { format!("/{full}") };
    Name::parse(&absolute).map_err(|e| format!("topic name `{full}`: {e:?}"))
}

/// Runs the node on DDS domain `domain_id` until `stop` is set; returns the run's counts.
pub fn run(params: &Params, driver: Driver, domain_id: u16, stop: &AtomicBool) -> Result<Window, Box<dyn std::error::Error>> {
    let context = Context::with_options(ContextOptions::new().domain_id(domain_id)).map_err(|e| format!("starting DDS: {e:?}"))?;
    let mut ros_node = context
        .new_node(NodeName::new(&params.namespace, &params.node_name).map_err(|e| format!("node name: {e:?}"))?, NodeOptions::new())
        .map_err(|e| format!("creating the node: {e:?}"))?;
    let (scan_package, scan_type) = type_name::LASER_SCAN;
    let scan_topic = ros_node
        .create_topic(&topic_name(&params.scan_topic)?, MessageTypeName::new(scan_package, scan_type), &sensor_data_qos())
        .map_err(|e| format!("topic {}: {e:?}", params.scan_topic))?;
    let (drive_package, drive_type) = type_name::ACKERMANN_DRIVE_STAMPED;
    let drive_topic = ros_node
        .create_topic(&topic_name(&params.drive_topic)?, MessageTypeName::new(drive_package, drive_type), &command_qos())
        .map_err(|e| format!("topic {}: {e:?}", params.drive_topic))?;
    let subscription = ros_node.create_subscription::<LaserScan>(&scan_topic, None).map_err(|e| format!("subscribing to {}: {e:?}", params.scan_topic))?;
    let publisher = ros_node.create_publisher::<AckermannDriveStamped>(&drive_topic, None).map_err(|e| format!("publishing on {}: {e:?}", params.drive_topic))?;

    let mut scans = Ros2Scans::new(&subscription)?;
    let total = node::run(driver, params, &mut scans, &mut Ros2Sink(publisher), stop);
    if let Some(error) = scans.error {
        return Err(error.into());
    }
    eprintln!(
        "tinylidar-ros: stopped: {} commands, {} dropped, {} missed, {} rejected",
        total.counters.commanded,
        total.counters.dropped,
        total.counters.missed.unwrap_or(0),
        total.counters.rejected
    );
    Ok(total)
}

/// The scan subscription, read by the node's loop itself: a scan is taken on the thread that
/// answers it. A receiving thread that handed scans over a channel put one more wakeup of a
/// sleeping thread between arrival and command: without it, the node's p50 fell from 0.27-0.31 ms
/// to 0.23-0.28 ms (`tinylidar-ros latency`, L int8, 40 and 400 Hz, on a 2-core VM).
struct Ros2Scans<'a> {
    subscription: ReadySubscription<'a, LaserScan>,
    /// Why the subscription can no longer be read; the loop then stops.
    error: Option<String>,
    gaps: SequenceGaps<GUID>,
}

/// A subscription read when it has messages: mio's edge-triggered readiness, then every message
/// there is. Messages that do not decode are reported (at most once a second) and skipped. Both the
/// node's scan loop and [`take_each`] read their topics through it.
struct ReadySubscription<'a, M: 'static> {
    subscription: &'a Subscription<M>,
    /// The topic's role in the log line (`scan`, `drive`).
    what: &'static str,
    poll: Poll,
    events: Events,
    last_error_log: Option<Instant>,
}

impl<'a, M: 'static + serde::de::DeserializeOwned> ReadySubscription<'a, M> {
    fn new(subscription: &'a Subscription<M>, what: &'static str) -> Result<Self, String> {
        let poll = Poll::new().map_err(|e| format!("mio: {e}"))?;
        poll.register(subscription, Token(0), Ready::readable(), PollOpt::edge()).map_err(|e| format!("mio: {e}"))?;
        Ok(ReadySubscription { subscription, what, poll, events: Events::with_capacity(4), last_error_log: None })
    }

    /// Sleeps until the subscription is readable or `timeout` passes, then calls `handle` with
    /// every message there is until it returns false. Ok(false) if `handle` asked to stop.
    fn wait(&mut self, timeout: Duration, mut handle: impl FnMut(M, MessageInfo) -> bool) -> Result<bool, String> {
        self.poll.poll(&mut self.events, Some(timeout)).map_err(|e| format!("mio: {e}"))?;
        // Edge-triggered: take everything there is.
        loop {
            match self.subscription.take() {
                Ok(Some((message, info))) => {
                    if !handle(message, info) {
                        return Ok(false);
                    }
                }
                Ok(None) => return Ok(true),
                Err(error) => {
                    if self.last_error_log.is_none_or(|at| at.elapsed() >= Duration::from_secs(1)) {
                        eprintln!("tinylidar-ros: a message on the {} topic was dropped: {error}", self.what);
                        self.last_error_log = Some(Instant::now());
                    }
                }
            }
        }
    }
}

/// Counts the samples that never arrived, from each publisher's sequence numbers (DDS numbers a
/// writer's samples 1, 2, 3, ...). Only gaps between two samples that did arrive count: a
/// publisher that was running before the node started is not counted as missed before that.
#[derive(Debug)]
pub struct SequenceGaps<W> {
    last: HashMap<W, i64>,
    missed: u64,
}

impl<W: Eq + Hash> SequenceGaps<W> {
    pub fn new() -> Self {
        SequenceGaps { last: HashMap::new(), missed: 0 }
    }

    /// Sample `sequence` of `writer` arrived.
    pub fn saw(&mut self, writer: W, sequence: i64) {
        let last = self.last.entry(writer).or_insert(sequence - 1);
        // A repeat or an older sample (a late retransmission) fills no gap and makes none.
        if sequence > *last {
            self.missed += u64::try_from(sequence - *last - 1).unwrap_or(0);
            *last = sequence;
        }
    }

    /// The samples missed since the last call.
    pub fn take(&mut self) -> u64 {
        std::mem::take(&mut self.missed)
    }
}

impl<'a> Ros2Scans<'a> {
    fn new(subscription: &'a Subscription<LaserScan>) -> Result<Self, String> {
        Ok(Ros2Scans { subscription: ReadySubscription::new(subscription, "scan")?, error: None, gaps: SequenceGaps::new() })
    }
}

impl ScanSource for Ros2Scans<'_> {
    fn wait(&mut self, timeout: Duration, queue: &mut VecDeque<Arrival>) -> bool {
        let gaps = &mut self.gaps;
        let taken = self.subscription.wait(timeout, |scan, info| {
            let sample = info.sample_identity();
            gaps.saw(sample.writer_guid, i64::from(sample.sequence_number));
            queue.push_back(Arrival { scan, received: Instant::now() });
            true
        });
        if let Err(error) = taken {
            self.error = Some(format!("waiting for scans ({error})"));
            return false;
        }
        true
    }

    fn take_missed(&mut self) -> Option<u64> {
        Some(self.gaps.take())
    }
}

/// Calls `handle` with every message of `subscription` as it arrives, until `handle` returns
/// false or `keep_going` does (asked at least every [`RECEIVE_WAKEUP`]). Sleeps in the OS between messages (no spinning: the DDS threads need the cores).
/// Messages that do not decode are reported (at most once a second) and skipped.
pub fn take_each<M: 'static + serde::de::DeserializeOwned>(
    subscription: &Subscription<M>,
    what: &'static str,
    keep_going: &dyn Fn() -> bool,
    mut handle: impl FnMut(M) -> bool,
) -> Result<(), String> {
    let mut subscription = ReadySubscription::new(subscription, what)?;
    while keep_going() {
        if !subscription.wait(RECEIVE_WAKEUP, |message, _info| handle(message))? {
            return Ok(());
        }
    }
    Ok(())
}

struct Ros2Sink(Publisher<AckermannDriveStamped>);

impl DriveSink for Ros2Sink {
    fn publish(&mut self, drive: &AckermannDriveStamped) -> Result<(), String> {
        self.0.publish(drive.clone()).map_err(|e| format!("{e:?}"))
    }
}

#[cfg(test)]
mod tests {
    use super::SequenceGaps;

    #[test]
    fn gaps_between_arrived_samples_count_per_publisher() {
        let mut gaps = SequenceGaps::new();
        // Publisher "a" was already at 40 when the node started: nothing missed before it.
        for sequence in [40, 41, 44, 45] {
            gaps.saw("a", sequence);
        }
        gaps.saw("b", 1);
        gaps.saw("b", 3);
        assert_eq!(gaps.take(), 2 + 1);
        assert_eq!(gaps.take(), 0);
        // A repeat or a late sample neither fills nor makes a gap.
        gaps.saw("a", 45);
        gaps.saw("a", 42);
        gaps.saw("a", 46);
        assert_eq!(gaps.take(), 0);
    }
}
