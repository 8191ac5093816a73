//! `tinylidar-host`: runs the generated model on a recorded drive and prints one command per scan.
//!
//! ```text
//! tinylidar-host <RECORDING> [--topic TOPIC]
//! ```
//!
//! RECORDING is a ROS 1 `.bag`, a ROS 2 bag folder (or its `.db3`) or an `.mcap` file with a
//! `sensor_msgs/LaserScan` topic (`--topic` picks one if there are several). Each scan goes through
//! the shared runtime's preprocessing, as on the car: invalid ranges interpolated, clipped at the
//! model's range, resampled from the sensor's beam layout onto the model's, scaled by the model's
//! input scale (no temporal median: every scan stands alone). The model's two outputs go through the
//! runtime's command mapping (de-normalised, clamped, a watchdog on the scan stamps). Output: a `#`
//! header, then `scan time_s steering_rad speed_mps [fail-safe reason]` per scan, floats printed
//! exactly (shortest round-trip form). Scans the preprocessing rejects are reported on stderr.

// The generated module's whole API (int8 entry points, metadata constants) stays available to
// whoever edits this driver; this binary uses a part of it.
#[allow(dead_code)]
#[path = "model/model.rs"]
mod model;

mod config;

use std::io::Write as _;
use std::process::ExitCode;

use tinylidar_runtime::{clip, interpolate_invalid, resample, BeamLayout, CommandMapper};
use tinylidar_scans::{ReadOptions, Recording, Scan};

fn main() -> ExitCode {
    match run() {
        Ok(()) => ExitCode::SUCCESS,
        // `tinylidar-host drive.mcap | head` closes our output early: not an error.
        Err(error) if error.downcast_ref::<std::io::Error>().is_some_and(|e| e.kind() == std::io::ErrorKind::BrokenPipe) => ExitCode::SUCCESS,
        Err(error) => {
            eprintln!("error: {error}");
            ExitCode::FAILURE
        }
    }
}

fn run() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let (mut recording, mut options) = (None, ReadOptions::default());
    while let Some(arg) = args.next() {
        match arg.as_str() {
            "--topic" => options = options.with_topic(args.next().ok_or("--topic needs a topic name")?),
            "-h" | "--help" => {
                println!("usage: tinylidar-host <RECORDING> [--topic TOPIC]\nruns {} on the recording's scans", model::SOURCE_MODEL);
                return Ok(());
            }
            _ if recording.is_none() && !arg.starts_with('-') => recording = Some(arg),
            _ => return Err(format!("unexpected argument `{arg}`; usage: tinylidar-host <RECORDING> [--topic TOPIC]").into()),
        }
    }
    let path = recording.ok_or("usage: tinylidar-host <RECORDING> [--topic TOPIC]")?;
    let recording = tinylidar_scans::read(&path, &options)?;
    drive(&recording)
}

/// Runs every scan of `recording` through preprocessing, the model and the command mapping.
fn drive(recording: &Recording) -> Result<(), Box<dyn std::error::Error>> {
    let mut mapper = CommandMapper::new(config::COMMANDS).map_err(|e| format!("the model's output maps: {e}"))?;
    // The Scratch (the model's only RAM besides input and output) is reused across scans.
    let mut scratch = Box::new(model::Scratch::new());
    let mut input = [0.0f32; model::INPUT_LEN * model::INPUT_CHANNELS];
    let first_us = recording.scans.first().map_or(0, stamp_us);
    let mut out = std::io::stdout().lock();
    writeln!(out, "# {} on {} ({}, {} scans)", model::SOURCE_MODEL, recording.path.display(), recording.topic, recording.scans.len())?;
    writeln!(out, "# scan time_s steering_rad speed_mps")?;
    for (index, scan) in recording.scans.iter().enumerate() {
        // The watchdog's clock: microseconds since the first scan's stamp.
        let now_us = u64::try_from(stamp_us(scan) - first_us).unwrap_or(0);
        if let Err(error) = preprocess(scan, &mut input) {
            eprintln!("scan {index}: skipped: {error}");
            continue;
        }
        mapper.feed_scan(now_us);
        let [steering, speed] = model::predict(&input, &mut scratch);
        let command = mapper.command(steering, speed, now_us);
        let (time_s, steering_rad, speed_mps) = (scan.stamp.as_secs_f64(), command.command.steering_rad, command.command.speed_mps);
        match command.fail_safe {
            None => writeln!(out, "{index} {time_s} {steering_rad} {speed_mps}")?,
            Some(reason) => writeln!(out, "{index} {time_s} {steering_rad} {speed_mps} fail-safe: {reason}")?,
        }
    }
    Ok(())
}

fn stamp_us(scan: &Scan) -> i128 {
    i128::from(scan.stamp.sec) * 1_000_000 + i128::from(scan.stamp.nanosec / 1_000)
}

/// One recorded scan onto the model's input, with the runtime's steps.
fn preprocess(scan: &Scan, input: &mut [f32; model::INPUT_LEN * model::INPUT_CHANNELS]) -> Result<(), tinylidar_runtime::ScanError> {
    let mut ranges = scan.ranges.clone();
    interpolate_invalid(&mut ranges, scan.range_min)?;
    clip(&mut ranges, config::RANGE_MAX_M)?;
    let sensor = BeamLayout::new(ranges.len(), scan.angle_min, scan.angle_increment);
    resample(&ranges, &sensor, input, &config::MODEL_LAYOUT, config::RANGE_MAX_M)?;
    input.iter_mut().for_each(|r| *r *= model::INPUT_SCALE);
    Ok(())
}
