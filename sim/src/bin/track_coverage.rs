//! How well a set of training tracks covers real race tracks: histograms of the corners
//! (`tinylidar_sim::corners`: heading change, tightest radius, and the acute hairpins that come at
//! the end of a long straight) of the training set, beside the same for each compared track.
//!
//! `cargo run --release -p tinylidar-sim --bin track-coverage -- TRAIN_DIR... [--compare DIR]...
//! [--corners]`
//!
//! Each DIR is a track folder (map YAML + `*centerline.csv`). `--corners` also lists every corner
//! of every track. Only the centerlines are read: comparing against the evaluation tracks measures
//! the training data, it does not train on them.

use std::io::Write;
use std::path::PathBuf;
use std::process::ExitCode;

use tinylidar_sim::corners::{corners, CornerConfig, Coverage, ANGLE_BINS_DEG, HAIRPIN_DEG, LONG_STRAIGHT_M, RADIUS_BINS_M};
use tinylidar_sim::track::Track;

const USAGE: &str = "usage: track-coverage TRAIN_DIR... [--compare DIR]... [--corners]";

struct Args {
    training: Vec<PathBuf>,
    compare: Vec<PathBuf>,
    list_corners: bool,
}

fn parse_args() -> Result<Args, String> {
    let mut args = Args { training: Vec::new(), compare: Vec::new(), list_corners: false };
    let mut it = std::env::args().skip(1);
    while let Some(arg) = it.next() {
        match arg.as_str() {
            "--compare" => args.compare.push(PathBuf::from(it.next().ok_or("--compare needs a track folder")?)),
            "--corners" => args.list_corners = true,
            flag if flag.starts_with("--") => return Err(format!("unknown option `{flag}`")),
            dir => args.training.push(PathBuf::from(dir)),
        }
    }
    if args.training.is_empty() {
        return Err("name at least one training track folder".into());
    }
    Ok(args)
}

/// `lo-hi` labels of histogram bins.
fn labels(edges: &[f64]) -> Vec<String> {
    edges
        .windows(2)
        .map(|w| if w[1].is_infinite() { format!("{}+", w[0]) } else { format!("{}-{}", w[0], w[1]) })
        .collect()
}

/// Appends one formatted line to a report string.
macro_rules! say {
    ($out:expr, $($arg:tt)*) => {{
        $out.push_str(&format!($($arg)*));
        $out.push('\n');
    }};
}

fn row(name: &str, counts: &[usize], total: usize) -> String {
    let cells: Vec<String> = counts
        .iter()
        .map(|&c| if total == 0 { format!("{c:>10}") } else { format!("{:>4} {:>4.0}%", c, 100.0 * c as f64 / total as f64) })
        .collect();
    format!("{name:<28}{}{total:>8}", cells.join(""))
}

/// The whole report, written at once by `main` (so a closed pipe is one error to handle there).
fn run(args: &Args) -> Result<String, String> {
    let cfg = CornerConfig::default();
    let mut out = String::new();
    let mut groups: Vec<(String, Coverage)> = vec![(format!("training set ({} tracks)", args.training.len()), Coverage::default())];
    let analyse = |dir: &PathBuf, out: &mut String| -> Result<Coverage, String> {
        let track = Track::load_dir(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
        let found = corners(&track.centerline, &cfg);
        if args.list_corners {
            say!(out, "{} ({:.0} m, {} corners):", track.name, track.centerline.length_m(), found.len());
            for c in &found {
                say!(
                    out,
                    "  at {:7.1} m: {:+6.0} deg, radius {:5.1} m, {:5.1} m long, after {:5.1} m",
                    c.start_s_m,
                    c.angle_rad.to_degrees(),
                    c.min_radius_m,
                    c.length_m,
                    c.straight_before_m
                );
            }
        }
        let mut coverage = Coverage::default();
        coverage.add(&found);
        Ok(coverage)
    };
    for dir in &args.training {
        let one = analyse(dir, &mut out)?;
        let total = &mut groups[0].1;
        for (t, o) in total.by_angle.iter_mut().zip(one.by_angle) {
            *t += o;
        }
        for (t, o) in total.by_radius.iter_mut().zip(one.by_radius) {
            *t += o;
        }
        total.hairpins_after_straights += one.hairpins_after_straights;
        total.corners += one.corners;
    }
    for dir in &args.compare {
        let name = dir.file_name().map_or_else(|| dir.display().to_string(), |n| n.to_string_lossy().into_owned());
        let coverage = analyse(dir, &mut out)?;
        groups.push((name, coverage));
    }
    say!(
        out,
        "Corners: heading change of at least {} deg where the radius is below {} m (curvature over {} m).",
        cfg.min_angle_deg, cfg.corner_radius_m, cfg.window_m
    );
    let header = |title: &str, edges: &[f64]| {
        let cells: Vec<String> = labels(edges).iter().map(|l| format!("{l:>10}")).collect();
        format!("{title:<28}{}{:>8}", cells.join(""), "total")
    };
    say!(out, "\n{}", header("by heading change, deg", &ANGLE_BINS_DEG));
    for (name, c) in &groups {
        say!(out, "{}", row(name, &c.by_angle, c.corners));
    }
    say!(out, "\n{}", header("by tightest radius, m", &RADIUS_BINS_M));
    for (name, c) in &groups {
        say!(out, "{}", row(name, &c.by_radius, c.corners));
    }
    say!(out, "\nhairpins of {HAIRPIN_DEG} deg or more after {LONG_STRAIGHT_M} m or more of straight:");
    for (name, c) in &groups {
        say!(out, "{name:<28}{:>4}", c.hairpins_after_straights);
    }
    Ok(out)
}

fn main() -> ExitCode {
    let args = match parse_args() {
        Ok(a) => a,
        Err(e) => {
            eprintln!("track-coverage: {e}\n{USAGE}");
            return ExitCode::from(2);
        }
    };
    match run(&args) {
        Ok(report) => match std::io::stdout().lock().write_all(report.as_bytes()) {
            // `track-coverage ... | head`: the reader has what it wanted.
            Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => {
                eprintln!("track-coverage: writing the report: {e}");
                ExitCode::FAILURE
            }
            _ => ExitCode::SUCCESS,
        },
        Err(e) => {
            eprintln!("track-coverage: {e}");
            ExitCode::FAILURE
        }
    }
}
