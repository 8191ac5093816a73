//! The two ROS messages the node uses, as plain Rust structs.
//!
//! Field order and types follow the ROS 2 IDL of `sensor_msgs/msg/LaserScan` and
//! `ackermann_msgs/msg/AckermannDriveStamped` exactly: ROS 2 serializes a message as its fields in
//! order (CDR), so serde's derive is the whole wire format. ROS 1 differs only in the header (a
//! `seq` field and its own time type); its transport converts.

use serde::{Deserialize, Serialize};

/// `builtin_interfaces/msg/Time`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct Time {
    pub sec: i32,
    pub nanosec: u32,
}

/// `std_msgs/msg/Header` (ROS 2: no `seq`).
#[derive(Debug, Clone, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct Header {
    pub stamp: Time,
    pub frame_id: String,
}

/// `sensor_msgs/msg/LaserScan`.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct LaserScan {
    pub header: Header,
    /// Angle of the first beam, radians.
    pub angle_min: f32,
    /// Angle of the last beam, radians.
    pub angle_max: f32,
    /// Angle between beams, radians.
    pub angle_increment: f32,
    /// Time between beams, seconds.
    pub time_increment: f32,
    /// Time between scans, seconds.
    pub scan_time: f32,
    /// Ranges at or below this are not returns, metres.
    pub range_min: f32,
    /// Ranges above this are not returns, metres.
    pub range_max: f32,
    /// One range per beam, metres (NaN / inf / 0 for no return).
    pub ranges: Vec<f32>,
    pub intensities: Vec<f32>,
}

/// `ackermann_msgs/msg/AckermannDrive`.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct AckermannDrive {
    /// Radians, positive to the left.
    pub steering_angle: f32,
    /// Radians per second; 0 = as fast as possible.
    pub steering_angle_velocity: f32,
    /// Metres per second, forward.
    pub speed: f32,
    /// Metres per second squared; 0 = as fast as possible.
    pub acceleration: f32,
    /// Metres per second cubed; 0 = as fast as possible.
    pub jerk: f32,
}

/// `ackermann_msgs/msg/AckermannDriveStamped`.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct AckermannDriveStamped {
    pub header: Header,
    pub drive: AckermannDrive,
}

/// ROS type names, as `package`, `name` (ROS 2 adds `msg/`; DDS `package::msg::dds_::Name_`).
/// ROS 1 names its types in `concat!` literals (src/ros1.rs), so a ROS 1-only build leaves these unused.
#[cfg_attr(not(feature = "ros2"), allow(dead_code))]
pub mod type_name {
    pub const LASER_SCAN: (&str, &str) = ("sensor_msgs", "LaserScan");
    pub const ACKERMANN_DRIVE_STAMPED: (&str, &str) = ("ackermann_msgs", "AckermannDriveStamped");
}

impl From<&tinylidar_scans::Scan> for LaserScan {
    /// A recorded scan as the message it was (stamps beyond 2038 saturate).
    fn from(recorded: &tinylidar_scans::Scan) -> LaserScan {
        LaserScan {
            header: Header {
                stamp: Time { sec: i32::try_from(recorded.stamp.sec).unwrap_or(i32::MAX), nanosec: recorded.stamp.nanosec },
                frame_id: recorded.frame_id.clone(),
            },
            angle_min: recorded.angle_min,
            angle_max: recorded.angle_max,
            angle_increment: recorded.angle_increment,
            time_increment: recorded.time_increment,
            scan_time: recorded.scan_time,
            range_min: recorded.range_min,
            range_max: recorded.range_max,
            ranges: recorded.ranges.clone(),
            intensities: recorded.intensities.clone(),
        }
    }
}
