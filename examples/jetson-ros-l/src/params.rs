//! The node's parameters: built-in defaults (the model's own output maps and the runtime's
//! limits), overridden by a parameter file, overridden by the command line.
//!
//! The parameter file has the ROS 2 layout, so one file can serve `ros2 run`-style launch files
//! too:
//!
//! ```yaml
//! tinylidar_ros:              # the node's name, or /** for every node
//!   ros__parameters:
//!     speed_max_mps: 3.0
//! ```
//!
//! Every name below is a key in that file and a `--long-option` (with `-` for `_`).

use std::collections::BTreeMap;
use std::path::Path;
use std::time::Duration;

use serde::Deserialize;
use tinylidar_runtime::{CommandConfig, LinearMap, DEFAULT_SCAN_TIMEOUT_US, DEFAULT_SPEED_MAX_MPS, DEFAULT_SPEED_MIN_MPS, STEERING_LIMIT_RAD};

use crate::model;

/// The node's name when none is given.
pub const DEFAULT_NODE_NAME: &str = "tinylidar_ros";
/// Scans waiting beyond this many are dropped, oldest first (the newest scan wins).
pub const DEFAULT_QUEUE_DEPTH: usize = 4;
/// How often the fail-safe repeats its neutral command while no scans arrive: the Hokuyo's 40 Hz.
pub const DEFAULT_FAIL_SAFE_PERIOD_MS: u64 = 25;
/// How often the node logs its rate, latency and drop counts.
pub const DEFAULT_LOG_PERIOD_MS: u64 = 1_000;

/// Parameters that may be set; `None` = not given at this level.
#[derive(Debug, Clone, Default, PartialEq, clap::Args, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Overrides {
    /// Node name [default: tinylidar_ros].
    #[arg(long)]
    pub node_name: Option<String>,
    /// Node namespace [default: /].
    #[arg(long)]
    pub namespace: Option<String>,
    /// LaserScan topic to subscribe to [default: /scan].
    #[arg(long)]
    pub scan_topic: Option<String>,
    /// AckermannDriveStamped topic to publish on [default: /drive].
    #[arg(long)]
    pub drive_topic: Option<String>,
    /// frame_id of the published commands [default: base_link].
    #[arg(long)]
    pub drive_frame_id: Option<String>,
    /// Scans waiting beyond this many are dropped, oldest first [default: 4].
    #[arg(long)]
    pub queue_depth: Option<usize>,
    /// Lowest speed command, m/s [default: 0].
    #[arg(long, allow_negative_numbers = true)]
    pub speed_min_mps: Option<f32>,
    /// Highest speed command, m/s [default: 8].
    #[arg(long, allow_negative_numbers = true)]
    pub speed_max_mps: Option<f32>,
    /// Steering commands are clamped to +- this, radians [default: 0.4189].
    #[arg(long)]
    pub steering_limit_rad: Option<f32>,
    /// Steering = offset + scale * model output 0: the offset, radians [default: the model's].
    #[arg(long, allow_negative_numbers = true)]
    pub steering_offset_rad: Option<f32>,
    /// The steering map's scale, radians [default: the model's].
    #[arg(long, allow_negative_numbers = true)]
    pub steering_scale_rad: Option<f32>,
    /// Speed = offset + scale * model output 1: the offset, m/s [default: the model's].
    #[arg(long, allow_negative_numbers = true)]
    pub speed_offset_mps: Option<f32>,
    /// The speed map's scale, m/s [default: the model's].
    #[arg(long, allow_negative_numbers = true)]
    pub speed_scale_mps: Option<f32>,
    /// Without a valid scan for this long the node commands neutral, ms [default: 200].
    #[arg(long)]
    pub scan_timeout_ms: Option<u64>,
    /// Period of the fail-safe's neutral commands, ms [default: 25].
    #[arg(long)]
    pub fail_safe_period_ms: Option<u64>,
    /// Period of the status log line, ms [default: 1000].
    #[arg(long)]
    pub log_period_ms: Option<u64>,
}

/// Every parameter, resolved.
#[derive(Debug, Clone, PartialEq)]
pub struct Params {
    pub node_name: String,
    pub namespace: String,
    pub scan_topic: String,
    pub drive_topic: String,
    pub drive_frame_id: String,
    pub queue_depth: usize,
    pub commands: CommandConfig,
    pub fail_safe_period: Duration,
    pub log_period: Duration,
}

/// A parameter file or value the node cannot use; the message names the culprit.
#[derive(Debug)]
pub struct ParamError(pub String);

impl std::fmt::Display for ParamError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for ParamError {}

/// One node's section of a ROS 2 parameter file.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct Section {
    #[serde(rename = "ros__parameters")]
    parameters: Overrides,
}

impl Overrides {
    /// Reads the section for `node_name` (or `/**`) of a ROS 2 parameter file.
    pub fn from_file(path: &Path, node_name: &str) -> Result<Overrides, ParamError> {
        let text = std::fs::read_to_string(path).map_err(|e| ParamError(format!("parameter file {}: {e}", path.display())))?;
        let sections: BTreeMap<String, Section> =
            serde_yaml_ng::from_str(&text).map_err(|e| ParamError(format!("parameter file {}: {e}", path.display())))?;
        let wanted = [node_name.to_string(), format!("/{node_name}"), "/**".to_string()];
        match wanted.iter().find_map(|key| sections.get(key)) {
            Some(section) => Ok(section.parameters.clone()),
            None => {
                let keys: Vec<&str> = sections.keys().map(String::as_str).collect();
                Err(ParamError(format!(
                    "parameter file {}: no section for node `{node_name}` or `/**` (it has: {})",
                    path.display(),
                    keys.join(", ")
                )))
            }
        }
    }

    /// `self` where given, else `lower`.
    pub fn over(self, lower: Overrides) -> Overrides {
        Overrides {
            node_name: self.node_name.or(lower.node_name),
            namespace: self.namespace.or(lower.namespace),
            scan_topic: self.scan_topic.or(lower.scan_topic),
            drive_topic: self.drive_topic.or(lower.drive_topic),
            drive_frame_id: self.drive_frame_id.or(lower.drive_frame_id),
            queue_depth: self.queue_depth.or(lower.queue_depth),
            speed_min_mps: self.speed_min_mps.or(lower.speed_min_mps),
            speed_max_mps: self.speed_max_mps.or(lower.speed_max_mps),
            steering_limit_rad: self.steering_limit_rad.or(lower.steering_limit_rad),
            steering_offset_rad: self.steering_offset_rad.or(lower.steering_offset_rad),
            steering_scale_rad: self.steering_scale_rad.or(lower.steering_scale_rad),
            speed_offset_mps: self.speed_offset_mps.or(lower.speed_offset_mps),
            speed_scale_mps: self.speed_scale_mps.or(lower.speed_scale_mps),
            scan_timeout_ms: self.scan_timeout_ms.or(lower.scan_timeout_ms),
            fail_safe_period_ms: self.fail_safe_period_ms.or(lower.fail_safe_period_ms),
            log_period_ms: self.log_period_ms.or(lower.log_period_ms),
        }
    }

    /// Fills what is not given with the defaults and checks the result.
    pub fn resolve(self) -> Result<Params, ParamError> {
        let commands = CommandConfig::new(
            LinearMap::new(
                self.steering_offset_rad.unwrap_or(model::STEERING_OFFSET_RAD),
                self.steering_scale_rad.unwrap_or(model::STEERING_SCALE_RAD),
            ),
            LinearMap::new(self.speed_offset_mps.unwrap_or(model::SPEED_OFFSET_MPS), self.speed_scale_mps.unwrap_or(model::SPEED_SCALE_MPS)),
        )
        .with_steering_limit_rad(self.steering_limit_rad.unwrap_or(STEERING_LIMIT_RAD))
        .with_speed_limits_mps(self.speed_min_mps.unwrap_or(DEFAULT_SPEED_MIN_MPS), self.speed_max_mps.unwrap_or(DEFAULT_SPEED_MAX_MPS))
        .with_scan_timeout_us(self.scan_timeout_ms.map_or(DEFAULT_SCAN_TIMEOUT_US, |ms| ms.saturating_mul(1_000)));
        commands.validate().map_err(|e| ParamError(format!("command parameters: {e}")))?;
        let queue_depth = self.queue_depth.unwrap_or(DEFAULT_QUEUE_DEPTH);
        if queue_depth == 0 {
            return Err(ParamError("queue_depth must be at least 1".into()));
        }
        let period = |name: &str, ms: Option<u64>, default_ms: u64| match ms.unwrap_or(default_ms) {
            0 => Err(ParamError(format!("{name} must be at least 1 ms"))),
            ms => Ok(Duration::from_millis(ms)),
        };
        Ok(Params {
            node_name: self.node_name.unwrap_or_else(|| DEFAULT_NODE_NAME.into()),
            namespace: self.namespace.unwrap_or_else(|| "/".into()),
            scan_topic: self.scan_topic.unwrap_or_else(|| "/scan".into()),
            drive_topic: self.drive_topic.unwrap_or_else(|| "/drive".into()),
            drive_frame_id: self.drive_frame_id.unwrap_or_else(|| "base_link".into()),
            queue_depth,
            commands,
            fail_safe_period: period("fail_safe_period_ms", self.fail_safe_period_ms, DEFAULT_FAIL_SAFE_PERIOD_MS)?,
            log_period: period("log_period_ms", self.log_period_ms, DEFAULT_LOG_PERIOD_MS)?,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn file(text: &str) -> tempfile_like::TempFile {
        tempfile_like::TempFile::new(text)
    }

    /// A file under the system temp folder, removed on drop (no extra dependency for one test).
    mod tempfile_like {
        pub struct TempFile(pub std::path::PathBuf);
        impl TempFile {
            pub fn new(text: &str) -> Self {
                static COUNTER: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
                let n = COUNTER.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                let path = std::env::temp_dir().join(format!("tinylidar-ros-params-{}-{n}.yaml", std::process::id()));
                std::fs::write(&path, text).expect("temp file");
                TempFile(path)
            }
        }
        impl Drop for TempFile {
            fn drop(&mut self) {
                let _ = std::fs::remove_file(&self.0);
            }
        }
    }

    #[test]
    fn command_line_beats_file_beats_defaults() {
        let f = file("tinylidar_ros:\n  ros__parameters:\n    speed_max_mps: 3.0\n    scan_topic: /lidar\n");
        let from_file = Overrides::from_file(&f.0, DEFAULT_NODE_NAME).unwrap();
        let cli = Overrides { speed_max_mps: Some(2.5), ..Overrides::default() };
        let p = cli.over(from_file).resolve().unwrap();
        assert_eq!(p.commands.speed_max_mps, 2.5);
        assert_eq!(p.scan_topic, "/lidar");
        assert_eq!(p.drive_topic, "/drive");
        assert_eq!(p.commands.steering_map, LinearMap::new(model::STEERING_OFFSET_RAD, model::STEERING_SCALE_RAD));
        assert_eq!(p.commands.scan_timeout_us, DEFAULT_SCAN_TIMEOUT_US);
    }

    #[test]
    fn wildcard_section_applies_and_a_typo_is_named() {
        let f = file("/**:\n  ros__parameters:\n    queue_depth: 1\n");
        assert_eq!(Overrides::from_file(&f.0, "other").unwrap().queue_depth, Some(1));
        let typo = file("/**:\n  ros__parameters:\n    sped_max_mps: 1.0\n");
        let e = Overrides::from_file(&typo.0, "x").unwrap_err().to_string();
        assert!(e.contains("sped_max_mps"), "{e}");
        let other = file("someone_else:\n  ros__parameters: {}\n");
        let e = Overrides::from_file(&other.0, "tinylidar_ros").unwrap_err().to_string();
        assert!(e.contains("someone_else") && e.contains("tinylidar_ros"), "{e}");
    }

    #[test]
    fn the_shipped_params_yaml_holds_the_defaults() {
        let shipped = Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/params.yaml"));
        let from_file = Overrides::from_file(shipped, DEFAULT_NODE_NAME).unwrap();
        assert_eq!(from_file.clone().resolve().unwrap(), Overrides::default().resolve().unwrap());
        assert!(from_file.scan_topic.is_some() && from_file.queue_depth.is_some(), "the file sets the values, not just the defaults");
    }

    #[test]
    fn bad_values_are_refused_with_their_name() {
        let e = Overrides { speed_min_mps: Some(5.0), speed_max_mps: Some(1.0), ..Overrides::default() }.resolve().unwrap_err();
        assert!(e.to_string().contains("speed"), "{e}");
        let e = Overrides { queue_depth: Some(0), ..Overrides::default() }.resolve().unwrap_err();
        assert!(e.to_string().contains("queue_depth"), "{e}");
        let e = Overrides { fail_safe_period_ms: Some(0), ..Overrides::default() }.resolve().unwrap_err();
        assert!(e.to_string().contains("fail_safe_period_ms"), "{e}");
    }
}
