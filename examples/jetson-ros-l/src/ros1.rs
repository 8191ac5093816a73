//! The ROS 1 transport (feature `ros1`): roslibrust's native ROS 1 client, interoperable with
//! roscpp/rospy nodes under a Noetic `roscore` (XML-RPC to the master, TCPROS between nodes).
//!
//! Why roslibrust (`roslibrust_ros1`): it is the maintained pure-Rust ROS 1 client (releases
//! through 2025; its CI runs against a real Noetic master and rospy), it needs no ROS install or
//! generated-message workspace at build time (a message is any serde type that states its ROS type
//! name, md5sum and definition, as below), and its TCPROS is on par with roscpp. rosrust, the
//! older alternative, has had no release since 2022 and its message macros read `.msg` files from
//! a ROS installation at build time. The cost: roslibrust brings tokio, hyper and reqwest (with
//! native-tls, so the build links the system's OpenSSL: libssl-dev on Debian, present on JetPack).
//!
//! The ROS 1 wire format is the messages' fields in order, little-endian, with u32 lengths before
//! strings and arrays; serde's derive on the structs below is the whole of it. They differ from
//! [`crate::msgs`] (ROS 2) only in the header: `seq` and ROS 1's unsigned `time`.

use std::sync::atomic::AtomicBool;
use std::sync::mpsc;
use std::time::{Duration, Instant};

use roslibrust_common::RosMessageType;
use roslibrust_ros1::{NodeHandle, Publisher, Subscriber};
use serde::{Deserialize, Serialize};

use crate::driver::Driver;
use crate::msgs;
use crate::node::{self, Arrival, DriveSink};
use crate::params::Params;

/// The master when neither `--master-uri` nor `ROS_MASTER_URI` names one (roscore's default).
pub const DEFAULT_MASTER_URI: &str = "http://localhost:11311";

/// Scans roslibrust buffers between its TCPROS reader and our receiving task. The node loop has
/// its own bounded queue (`queue_depth`, newest wins); this only absorbs a burst while the task
/// is between two reads, so it is generous rather than tight.
const SCAN_BUFFER: usize = 64;
/// Commands buffered for each subscriber connection before roslibrust drops the oldest.
const DRIVE_BUFFER: usize = 16;
/// The receiving task reports dropped or undecodable scans at most this often.
const ERROR_LOG_PERIOD: Duration = Duration::from_secs(1);

/// ROS 1 `time`: unsigned seconds and nanoseconds since the epoch.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct Time {
    pub secs: u32,
    pub nsecs: u32,
}

/// `std_msgs/Header` (ROS 1: with `seq`).
#[derive(Debug, Clone, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct Header {
    pub seq: u32,
    pub stamp: Time,
    pub frame_id: String,
}

/// `sensor_msgs/LaserScan` as ROS 1 sends it.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct LaserScan {
    pub header: Header,
    pub angle_min: f32,
    pub angle_max: f32,
    pub angle_increment: f32,
    pub time_increment: f32,
    pub scan_time: f32,
    pub range_min: f32,
    pub range_max: f32,
    pub ranges: Vec<f32>,
    pub intensities: Vec<f32>,
}

/// `ackermann_msgs/AckermannDriveStamped` as ROS 1 sends it (the drive part is the same as ROS 2's).
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct AckermannDriveStamped {
    pub header: Header,
    pub drive: msgs::AckermannDrive,
}

/// The definition separator of ROS 1's concatenated message text (`gendeps --cat`).
macro_rules! dependency {
    ($name:literal, $text:expr) => {
        concat!("\n================================================================================\nMSG: ", $name, "\n", $text)
    };
}

/// `std_msgs/Header`'s definition, which both messages include (a macro: `concat!` takes literals).
macro_rules! header_definition {
    () => {
        "uint32 seq\ntime stamp\nstring frame_id\n"
    };
}

// The md5sums are ROS's: genmsg's `compute_md5` gives them both for the upstream .msg files and
// for these comment-free definitions. rospy refuses a connection whose md5sum differs, so the
// interop test (tests/jetson_ros1.rs) checks them against Debian's sensor_msgs and a genpy class
// generated from the upstream ackermann_msgs .msg files (tests/ros/msg/).
impl RosMessageType for LaserScan {
    const ROS_TYPE_NAME: &'static str = "sensor_msgs/LaserScan";
    const MD5SUM: &'static str = "90c7ef2dc6895d81024acba2ac42f369";
    const DEFINITION: &'static str = concat!(
        "Header header\n",
        "float32 angle_min\nfloat32 angle_max\nfloat32 angle_increment\n",
        "float32 time_increment\nfloat32 scan_time\n",
        "float32 range_min\nfloat32 range_max\n",
        "float32[] ranges\nfloat32[] intensities\n",
        dependency!("std_msgs/Header", header_definition!()),
    );
}

impl RosMessageType for AckermannDriveStamped {
    const ROS_TYPE_NAME: &'static str = "ackermann_msgs/AckermannDriveStamped";
    const MD5SUM: &'static str = "1fd5d7f58889cefd44d29f6653240d0c";
    const DEFINITION: &'static str = concat!(
        "Header header\nAckermannDrive drive\n",
        dependency!("std_msgs/Header", header_definition!()),
        dependency!(
            "ackermann_msgs/AckermannDrive",
            "float32 steering_angle\nfloat32 steering_angle_velocity\nfloat32 speed\nfloat32 acceleration\nfloat32 jerk\n"
        ),
    );
}

impl From<LaserScan> for msgs::LaserScan {
    fn from(scan: LaserScan) -> Self {
        msgs::LaserScan {
            header: msgs::Header {
                // ROS 2's time is signed: stamps after 2038 saturate (the driver does not use them).
                stamp: msgs::Time { sec: i32::try_from(scan.header.stamp.secs).unwrap_or(i32::MAX), nanosec: scan.header.stamp.nsecs },
                frame_id: scan.header.frame_id,
            },
            angle_min: scan.angle_min,
            angle_max: scan.angle_max,
            angle_increment: scan.angle_increment,
            time_increment: scan.time_increment,
            scan_time: scan.scan_time,
            range_min: scan.range_min,
            range_max: scan.range_max,
            ranges: scan.ranges,
            intensities: scan.intensities,
        }
    }
}

/// `drive` with a ROS 1 header: sequence number `seq`, the same stamp (a stamp before 1970 cannot
/// come from a ROS 1 scan; it would become 0).
fn ros1_drive(drive: &msgs::AckermannDriveStamped, seq: u32) -> AckermannDriveStamped {
    let stamp = drive.header.stamp;
    AckermannDriveStamped {
        header: Header {
            seq,
            stamp: Time { secs: u32::try_from(stamp.sec).unwrap_or(0), nsecs: stamp.nanosec },
            frame_id: drive.header.frame_id.clone(),
        },
        drive: drive.drive,
    }
}

/// A graph name under the node's namespace, as ROS 1 resolves a relative name: `scan` in `/car`
/// is `/car/scan`; `/scan` stays `/scan`.
fn resolve(namespace: &str, name: &str) -> String {
    if name.starts_with('/') {
        name.to_string()
    } else {
        format!("{}/{name}", namespace.trim_end_matches('/'))
    }
}

/// Runs the node until the process is stopped. The master is `master_uri`, else
/// `ROS_MASTER_URI`, else [`DEFAULT_MASTER_URI`]; the address other nodes reach this one at
/// follows ROS's rules (`ROS_HOSTNAME`, `ROS_IP`, the host name).
pub fn run(params: &Params, driver: Driver, master_uri: Option<String>) -> Result<(), Box<dyn std::error::Error>> {
    let master_uri = master_uri.or_else(|| std::env::var("ROS_MASTER_URI").ok()).unwrap_or_else(|| DEFAULT_MASTER_URI.into());
    // roslibrust is async; its I/O runs on this runtime while the node loop keeps the main thread.
    let runtime = tokio::runtime::Builder::new_multi_thread().worker_threads(2).thread_name("ros1-io").enable_all().build()?;
    let node_name = resolve(&params.namespace, &params.node_name);
    let (scan_topic, drive_topic) = (resolve(&params.namespace, &params.scan_topic), resolve(&params.namespace, &params.drive_topic));
    let (handle, publisher, subscriber) = runtime.block_on(async {
        let handle = NodeHandle::new(&master_uri, &node_name).await.map_err(|e| format!("registering {node_name} with the ROS master at {master_uri}: {e}"))?;
        let publisher =
            handle.advertise::<AckermannDriveStamped>(&drive_topic, DRIVE_BUFFER, false).await.map_err(|e| format!("advertising {drive_topic}: {e}"))?;
        let subscriber = handle.subscribe::<LaserScan>(&scan_topic, SCAN_BUFFER).await.map_err(|e| format!("subscribing to {scan_topic}: {e}"))?;
        Ok::<_, String>((handle, publisher, subscriber))
    })?;
    eprintln!("tinylidar-ros: ROS 1 node {node_name} registered with {master_uri}");

    let (arrivals, mut scans) = mpsc::channel();
    let receiver = runtime.spawn(receive(subscriber, arrivals));
    let stop = AtomicBool::new(false);
    let mut sink = Ros1Sink { publisher, runtime: runtime.handle().clone(), seq: 0 };
    let total = node::run(driver, params, &mut scans, &mut sink, &stop);
    drop(scans);
    receiver.abort();
    drop(handle);
    eprintln!("tinylidar-ros: stopped: {} commands, {} dropped, {} rejected", total.counters.commanded, total.counters.dropped, total.counters.rejected);
    Ok(())
}

/// Hands every scan to the node loop the moment roslibrust has decoded it; ends when the loop is
/// gone or the subscription closes (which closes the channel, and so stops the loop).
async fn receive(mut subscriber: Subscriber<LaserScan>, arrivals: mpsc::Sender<Arrival>) {
    let mut last_error_log: Option<Instant> = None;
    while let Some(next) = subscriber.next().await {
        match next {
            Ok(scan) => {
                if arrivals.send(Arrival { scan: scan.into(), received: Instant::now() }).is_err() {
                    return;
                }
            }
            // Undecodable bytes, or scans roslibrust dropped because this task fell behind: said
            // (at most once a second), never fatal.
            Err(error) => {
                if last_error_log.is_none_or(|at| at.elapsed() >= ERROR_LOG_PERIOD) {
                    eprintln!("tinylidar-ros: scans on the scan topic were lost: {error}");
                    last_error_log = Some(Instant::now());
                }
            }
        }
    }
    eprintln!("tinylidar-ros: the scan subscription closed");
}

struct Ros1Sink {
    publisher: Publisher<AckermannDriveStamped>,
    runtime: tokio::runtime::Handle,
    /// The header's `seq`: consecutive over every command this node publishes.
    seq: u32,
}

impl DriveSink for Ros1Sink {
    fn publish(&mut self, drive: &msgs::AckermannDriveStamped) -> Result<(), String> {
        let message = ros1_drive(drive, self.seq);
        self.seq = self.seq.wrapping_add(1);
        // `publish` only queues the message for roslibrust's connection tasks, so this is quick.
        self.runtime.block_on(self.publisher.publish(&message)).map_err(|e| e.to_string())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn messages_serialize_as_ros1_does() {
        // Hand-laid ROS 1 bytes: u32 body length, then the fields in order, little-endian.
        let scan = LaserScan {
            header: Header { seq: 7, stamp: Time { secs: 1, nsecs: 2 }, frame_id: "l".into() },
            angle_min: 1.0,
            ranges: vec![2.0],
            ..LaserScan::default()
        };
        let mut want: Vec<u8> = Vec::new();
        for word in [7u32, 1, 2, 1] {
            want.extend(word.to_le_bytes());
        }
        want.push(b'l');
        want.extend(1.0f32.to_le_bytes());
        want.extend([0u8; 24]);
        want.extend(1u32.to_le_bytes());
        want.extend(2.0f32.to_le_bytes());
        want.extend(0u32.to_le_bytes());
        let mut framed = u32::try_from(want.len()).unwrap().to_le_bytes().to_vec();
        framed.extend(&want);
        assert_eq!(roslibrust_serde_rosmsg::to_vec(&scan).unwrap(), framed);
        let back: LaserScan = roslibrust_serde_rosmsg::from_slice(&framed).unwrap();
        assert_eq!(back, scan);
    }

    #[test]
    fn names_resolve_under_the_namespace() {
        assert_eq!(resolve("/", "scan"), "/scan");
        assert_eq!(resolve("/car", "scan"), "/car/scan");
        assert_eq!(resolve("/car/", "/drive"), "/drive");
    }

    #[test]
    fn drive_header_keeps_the_stamp() {
        let drive = node::drive_message("base_link", msgs::Time { sec: 5, nanosec: 6 }, tinylidar_runtime::Command::NEUTRAL);
        let ros1 = ros1_drive(&drive, 3);
        assert_eq!(ros1.header, Header { seq: 3, stamp: Time { secs: 5, nsecs: 6 }, frame_id: "base_link".into() });
        assert_eq!(ros1.drive, drive.drive);
    }
}
