//! `tinylidar-ros`: a ROS node that drives the car with a tinylidar-generated model.
//!
//! ```text
//! tinylidar-ros ros2 [--params-file FILE] [OPTIONS]   # subscribe /scan, publish /drive (ROS 2)
//! tinylidar-ros ros1 [--params-file FILE] [OPTIONS]   # the same on ROS 1 (feature `ros1`)
//! tinylidar-ros replay RECORDING [--topic TOPIC]      # recorded scans through the same path
//! tinylidar-ros info                                  # the model and the parameters in force
//! ```
//!
//! Every scan goes through the shared runtime's preprocessing (invalid ranges interpolated,
//! clipped at the model's range, resampled from the scan's own beam layout onto the model's),
//! the generated model and the runtime's command mapping (the model's output maps, clamped to the
//! speed and steering limits). Without a valid scan for the scan timeout the node publishes neutral
//! commands. Once a second it logs its rate, latency percentiles and drop counts to stderr.

// The generated module's whole API stays available to whoever edits this driver; the node uses a
// part of it.
#[allow(dead_code)]
#[path = "model/model.rs"]
mod model;

mod driver;
#[cfg(feature = "ros2")]
mod latency;
mod msgs;
mod node;
mod params;
#[cfg(feature = "ros1")]
mod ros1;
#[cfg(feature = "ros2")]
mod ros2;
mod stats;

use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Parser, Subcommand};

use crate::driver::Driver;
use crate::params::{Overrides, Params, DEFAULT_NODE_NAME};

#[derive(Parser)]
#[command(name = "tinylidar-ros", version, about = "LaserScan in, a tinylidar-generated model, AckermannDriveStamped out")]
struct Cli {
    #[command(subcommand)]
    command: Mode,
}

#[derive(Subcommand)]
enum Mode {
    /// Run as a ROS 2 node (DDS).
    #[cfg(feature = "ros2")]
    Ros2 {
        #[command(flatten)]
        node: NodeArgs,
        /// The DDS domain, as ROS 2's ROS_DOMAIN_ID.
        #[arg(long, env = "ROS_DOMAIN_ID", default_value_t = 0)]
        domain_id: u16,
    },
    /// Measure the node's end-to-end latency here: a DDS peer in this process publishes the
    /// recording's scans (cycled) at a fixed rate and times every command that comes back.
    #[cfg(feature = "ros2")]
    Latency {
        recording: PathBuf,
        /// The LaserScan topic, if the recording has several.
        #[arg(long)]
        topic: Option<String>,
        /// How many scans to send.
        #[arg(long, default_value_t = 10_000)]
        scans: usize,
        /// Scans per second.
        #[arg(long, default_value_t = 400.0)]
        rate_hz: f64,
        /// A DDS domain no other node uses (ROS 2 allows 0-232).
        #[arg(long, default_value_t = 77)]
        domain_id: u16,
        #[command(flatten)]
        node: NodeArgs,
    },
    /// Run as a ROS 1 node (ROS_MASTER_URI or --master-uri picks the master).
    #[cfg(feature = "ros1")]
    Ros1 {
        #[command(flatten)]
        node: NodeArgs,
        /// The ROS master [default: $ROS_MASTER_URI, else http://localhost:11311].
        #[arg(long)]
        master_uri: Option<String>,
    },
    /// Run recorded scans (ROS 1 bag, ROS 2 bag, MCAP) through the node's own path and print
    /// one command per scan: `scan time_s steering_rad speed_mps [fail-safe reason]`, floats
    /// printed exactly. The watchdog's clock is the scans' stamps.
    Replay {
        recording: PathBuf,
        /// The LaserScan topic, if the recording has several.
        #[arg(long)]
        topic: Option<String>,
        #[command(flatten)]
        node: NodeArgs,
    },
    /// Print the model and the parameters in force.
    Info(NodeArgs),
}

#[derive(clap::Args)]
struct NodeArgs {
    /// A ROS 2 style parameter file (YAML, `<node name or /**>: ros__parameters: {...}`).
    #[arg(long)]
    params_file: Option<PathBuf>,
    #[command(flatten)]
    overrides: Overrides,
}

impl NodeArgs {
    /// Defaults, overridden by the parameter file, overridden by the command line.
    fn params(self) -> Result<Params, Box<dyn std::error::Error>> {
        let from_file = match &self.params_file {
            Some(path) => {
                let node_name = self.overrides.node_name.clone().unwrap_or_else(|| DEFAULT_NODE_NAME.into());
                Overrides::from_file(path, &node_name)?
            }
            None => Overrides::default(),
        };
        Ok(self.overrides.over(from_file).resolve()?)
    }
}

fn main() -> ExitCode {
    match run(Cli::parse()) {
        Ok(()) => ExitCode::SUCCESS,
        // `tinylidar-ros replay drive.mcap | head` closes our output early: not an error.
        Err(error) if error.downcast_ref::<std::io::Error>().is_some_and(|e| e.kind() == std::io::ErrorKind::BrokenPipe) => ExitCode::SUCCESS,
        Err(error) => {
            eprintln!("tinylidar-ros: error: {error}");
            ExitCode::FAILURE
        }
    }
}

fn run(cli: Cli) -> Result<(), Box<dyn std::error::Error>> {
    match cli.command {
        #[cfg(feature = "ros2")]
        Mode::Ros2 { node, domain_id } => {
            let params = node.params()?;
            announce(&params);
            // Runs until the process is stopped (Ctrl-C, or the launch system's SIGTERM).
            let never = std::sync::atomic::AtomicBool::new(false);
            ros2::run(&params, Driver::new(params.commands)?, domain_id, &never).map(drop)
        }
        #[cfg(feature = "ros2")]
        Mode::Latency { recording, topic, scans, rate_hz, domain_id, node } => {
            let params = node.params()?;
            let recorded: Vec<msgs::LaserScan> = read_recording(&recording, topic)?.scans.iter().map(msgs::LaserScan::from).collect();
            latency::run(&params, Driver::new(params.commands)?, &recorded, &latency::Run { scans, rate_hz, domain_id })
        }
        #[cfg(feature = "ros1")]
        Mode::Ros1 { node, master_uri } => {
            let params = node.params()?;
            announce(&params);
            ros1::run(&params, Driver::new(params.commands)?, master_uri)
        }
        Mode::Replay { recording, topic, node } => replay(&recording, topic, &node.params()?),
        Mode::Info(args) => {
            let params = args.params()?;
            println!("{}", model_line());
            println!("{params:#?}");
            Ok(())
        }
    }
}

fn model_line() -> String {
    format!(
        "model {} ({}, sha256 {}), {} inputs, decimation {}",
        model::SOURCE_MODEL,
        model::PRECISION,
        model::SOURCE_SHA256,
        model::INPUT_LEN,
        model::SCAN_DECIMATION
    )
}

fn announce(params: &Params) {
    eprintln!("tinylidar-ros: {}", model_line());
    eprintln!(
        "tinylidar-ros: node {}{} : {} -> {}; speed {}..{} m/s, steering +-{} rad, scan timeout {} ms",
        params.namespace.trim_end_matches('/'),
        format_args!("/{}", params.node_name),
        params.scan_topic,
        params.drive_topic,
        params.commands.speed_min_mps,
        params.commands.speed_max_mps,
        params.commands.steering_limit_rad,
        params.commands.scan_timeout_us / 1_000,
    );
}

fn read_recording(path: &std::path::Path, topic: Option<String>) -> Result<tinylidar_scans::Recording, tinylidar_scans::ScanReadError> {
    let mut options = tinylidar_scans::ReadOptions::default();
    if let Some(topic) = topic {
        options = options.with_topic(topic);
    }
    tinylidar_scans::read(path, &options)
}

/// Every scan of a recording through [`Driver`], one line each on stdout.
fn replay(path: &std::path::Path, topic: Option<String>, params: &Params) -> Result<(), Box<dyn std::error::Error>> {
    use std::io::Write as _;
    let recording = read_recording(path, topic)?;
    let mut driver = Driver::new(params.commands)?;
    let stamp_us = |scan: &tinylidar_scans::Scan| i128::from(scan.stamp.sec) * 1_000_000 + i128::from(scan.stamp.nanosec / 1_000);
    let first_us = recording.scans.first().map_or(0, stamp_us);
    let mut out = std::io::stdout().lock();
    writeln!(out, "# {} on {} ({}, {} scans)", model::SOURCE_MODEL, recording.path.display(), recording.topic, recording.scans.len())?;
    writeln!(out, "# scan time_s steering_rad speed_mps")?;
    for (index, recorded) in recording.scans.iter().enumerate() {
        let now_us = u64::try_from(stamp_us(recorded) - first_us).unwrap_or(0);
        let scan = msgs::LaserScan::from(recorded);
        let time_s = recorded.stamp.as_secs_f64();
        match driver.decide(&scan, now_us) {
            Ok(decision) => {
                let command = decision.command.command;
                match decision.command.fail_safe {
                    None => writeln!(out, "{index} {time_s} {} {}", command.steering_rad, command.speed_mps)?,
                    Some(reason) => writeln!(out, "{index} {time_s} {} {} fail-safe: {reason}", command.steering_rad, command.speed_mps)?,
                }
            }
            Err(rejection) => eprintln!("scan {index}: rejected: {rejection}"),
        }
    }
    Ok(())
}
