//! `tinylidar-eval`: closed-loop evaluation of driving policies in the simulator, reported in
//! the TinyLidarNet paper's Table III layout (completed runs / N, average lap time over completed
//! runs, average progress), with JSON and SVG plots.
//!
//! ```text
//! cargo run --release --bin tinylidar-eval -- \
//!     --policy expert --policy compiled:tinylidarnet_l --policy tract:models/tinylidarnet_l.onnx \
//!     --track gym --track austin --track moscow --runs 10 --json eval.json --plots plots/
//! ```
//!
//! A `--track` is a map folder (map YAML + `*centerline.csv`) or the name of one under
//! `--tracks-dir` (default `../shared/tracks` next to the repository). One line per run goes to
//! stderr; the table goes to stdout. Exit status 1 on any error, with a message naming the
//! culprit.

use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Instant;

use clap::Parser;
use tinylidar_eval::policy::compiled_names;
use tinylidar_eval::report::{table, to_json};
use tinylidar_eval::run::{load_track, resolve_track, RunProgress};
use tinylidar_eval::svg::write_plots;
use tinylidar_eval::{evaluate, inspect_models, EvalConfig, EvalError, PolicySpec};

/// Closed-loop evaluation of driving policies (Table III of the TinyLidarNet paper).
#[derive(Parser, Debug)]
#[command(name = "tinylidar-eval", version)]
struct Args {
    /// Policy: `expert`, `tract:<model.onnx>`, `compiled:<name>` (fp32) or `int8:<name>` (repeatable; default expert).
    #[arg(long = "policy", short = 'p')]
    policies: Vec<String>,
    /// Track folder, or a track name under --tracks-dir (repeatable; default gym, austin, moscow).
    #[arg(long = "track", short = 't')]
    tracks: Vec<String>,
    /// Where track names are looked up.
    #[arg(long, default_value = concat!(env!("CARGO_MANIFEST_DIR"), "/../../shared/tracks"))]
    tracks_dir: PathBuf,
    /// Runs per policy and track, from seeded random starts.
    #[arg(long, short = 'n', default_value_t = tinylidar_eval::run::DEFAULT_RUNS)]
    runs: usize,
    /// Laps a run must complete.
    #[arg(long, default_value_t = tinylidar_eval::run::DEFAULT_LAPS)]
    laps: usize,
    /// Time limit per run, simulated seconds.
    #[arg(long, default_value_t = tinylidar_eval::run::DEFAULT_TIMEOUT_S)]
    timeout_s: f64,
    /// Gaussian LiDAR range noise, m (default: f1tenth_gym's 0.01 m).
    #[arg(long = "noise-m", default_value_t = tinylidar_eval::run::DEFAULT_NOISE_SIGMA_M)]
    noise_m: f64,
    /// Seed of run 0 (run i uses seed + i; the same starts for every policy).
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// Write the full report as JSON here.
    #[arg(long)]
    json: Option<PathBuf>,
    /// Write trajectory and speed SVG plots into this folder.
    #[arg(long)]
    plots: Option<PathBuf>,
    /// List the models compiled into this binary and exit.
    #[arg(long)]
    list_models: bool,
}

fn main() -> ExitCode {
    let args = Args::parse();
    match run(args) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("tinylidar-eval: error: {e}");
            ExitCode::FAILURE
        }
    }
}

fn run(args: Args) -> Result<(), EvalError> {
    if args.list_models {
        println!("{}", compiled_names());
        return Ok(());
    }
    let cfg = EvalConfig {
        runs: args.runs,
        laps: args.laps,
        timeout_s: args.timeout_s,
        noise_sigma_m: args.noise_m,
        seed: args.seed,
    };
    cfg.validate()?;
    let policies = if args.policies.is_empty() {
        vec!["expert".to_string()]
    } else {
        args.policies
    };
    let specs = policies
        .iter()
        .map(|p| PolicySpec::parse(p))
        .collect::<Result<Vec<_>, _>>()?;
    let track_args = if args.tracks.is_empty() {
        vec!["gym".into(), "austin".into(), "moscow".into()]
    } else {
        args.tracks
    };
    let mut tracks = Vec::new();
    for t in &track_args {
        tracks.push(load_track(&resolve_track(t, &args.tracks_dir)?)?);
    }
    let (_, warnings) = inspect_models(&specs)?;
    for w in &warnings {
        eprintln!("warning: {w}");
    }
    let total = specs.len() * tracks.len() * cfg.runs;
    let mut done = 0usize;
    let t0 = Instant::now();
    let mut progress = |p: RunProgress<'_>| {
        done += 1;
        let r = p.run;
        let laps = if r.lap_times_s.is_empty() {
            String::new()
        } else {
            let v: Vec<String> = r.lap_times_s.iter().map(|t| format!("{t:.2}")).collect();
            format!(", laps {} s", v.join(" "))
        };
        eprintln!(
            "[{done}/{total}] {} on {} run {} (seed {}): {} at {:.2} s, progress {:.1}%{laps}{}, {:.2} s wall",
            p.policy,
            p.track,
            p.index + 1,
            r.seed,
            r.termination,
            r.time_s,
            100.0 * r.progress,
            if r.fail_safe_steps > 0 {
                format!(", {} fail-safe steps", r.fail_safe_steps)
            } else {
                String::new()
            },
            r.wall_s
        );
    };
    let report = evaluate(&specs, &tracks, &cfg, &mut progress)?;
    eprintln!("{total} runs in {:.1} s wall", t0.elapsed().as_secs_f64());
    print!("{}", table(&report));
    for w in &report.warnings {
        println!("warning: {w}");
    }
    if let Some(path) = &args.json {
        std::fs::write(path, to_json(&report)).map_err(|source| EvalError::Write {
            path: path.clone(),
            source,
        })?;
        eprintln!("wrote {}", path.display());
    }
    if let Some(dir) = &args.plots {
        let mut n = 0;
        for cell in &report.cells {
            if let Some(t) = tracks.iter().find(|t| t.track.name == cell.track) {
                n += write_plots(dir, &t.track, cell)?.len();
            }
        }
        eprintln!("wrote {n} plots into {}", dir.display());
    }
    Ok(())
}
