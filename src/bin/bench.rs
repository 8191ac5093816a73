//! `tinylidar-bench`: host latency of one inference, measured side by side in one run on the same
//! recorded scans: tract (fp32, the ONNX file), our generated fp32 module, our generated int8
//! module, and LiteRT int8 (the TFLite converter's model, default resolver, one thread, timed by
//! `models/litert_bench.py` in the same run). Prints latency per model and the ratios.
//!
//! ```text
//! cargo run --release --bin tinylidar-bench [-- --rounds 5 --no-litert]
//! ```
//!
//! Each engine is timed over all 400 recorded scans, `--rounds` times, interleaved engine by
//! engine; the best round is reported (the least disturbed by other work on a shared machine).
//! Everything runs on one thread; no `target-cpu=native` is needed or used.

use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};
use std::time::{Duration, Instant};

use clap::Parser;
use tinylidar::{CompiledInt8Model, CompiledModel};
use tinylidar_compile::check::{model_inputs, TractReference};
use tinylidar_compile::import::import_path;

const PAPER_MODELS: [&str; 6] = ["tinylidarnet_l", "tinylidarnet_m", "tinylidarnet_s", "mlp256_l", "mlp256_m", "mlp256_s"];

#[derive(Parser, Debug)]
#[command(name = "tinylidar-bench", version)]
struct Args {
    /// Timed passes over the recorded scans per engine (the best is reported).
    #[arg(long, default_value_t = 5)]
    rounds: usize,
    /// Skip LiteRT (no Python needed).
    #[arg(long)]
    no_litert: bool,
    /// Python with ai-edge-litert for the LiteRT timing (default: $TINYLIDAR_PYTHON or /opt/tlvenv/bin/python).
    #[arg(long)]
    python: Option<PathBuf>,
}

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn per_inference(total: Duration, inferences: usize) -> f64 {
    total.as_secs_f64() * 1e6 / inferences as f64
}

/// Best-of-`rounds` microseconds per inference of `pass` (one pass = every scan once).
fn best(rounds: usize, scans: usize, mut pass: impl FnMut() -> Duration) -> f64 {
    (0..rounds.max(1)).map(|_| per_inference(pass(), scans)).fold(f64::INFINITY, f64::min)
}

/// LiteRT timings per model from `models/litert_bench.py --json`.
fn litert(python: &Path) -> Result<serde_json::Value, String> {
    let script = root().join("models/litert_bench.py");
    let output = Command::new(python)
        .arg(&script)
        .arg("--json")
        .output()
        .map_err(|e| format!("{}: {e} (pass --python or --no-litert)", python.display()))?;
    if !output.status.success() {
        return Err(format!("{} failed: {}", script.display(), String::from_utf8_lossy(&output.stderr).trim()));
    }
    serde_json::from_slice(&output.stdout).map_err(|e| format!("{}: unreadable JSON: {e}", script.display()))
}

fn run(args: Args) -> Result<(), String> {
    let recording = tinylidar_scans::read(root().join("models/data/recorded_scans.mcap"), &Default::default()).map_err(|e| e.to_string())?;
    let litert = if args.no_litert {
        None
    } else {
        let python = args
            .python
            .clone()
            .or_else(|| std::env::var_os("TINYLIDAR_PYTHON").map(PathBuf::from))
            .unwrap_or_else(|| PathBuf::from("/opt/tlvenv/bin/python"));
        eprintln!("timing LiteRT int8 with {} models/litert_bench.py ...", python.display());
        Some(litert(&python)?)
    };
    println!(
        "one inference, microseconds (best of {} passes over {} recorded scans, one thread)",
        args.rounds,
        recording.scans.len()
    );
    println!(
        "{:<16} {:>10} {:>10} {:>10} {:>10} {:>14} {:>14} {:>14}",
        "model", "tract f32", "ours f32", "ours int8", "LiteRT i8", "tract/int8", "LiteRT/int8", "tract/ours f32"
    );
    for name in PAPER_MODELS {
        let fp32 = CompiledModel::named(name).ok_or(format!("{name} is not compiled into this binary"))?;
        let int8 = CompiledInt8Model::named(name).ok_or(format!("{name} int8 is not compiled into this binary"))?;
        let graph = import_path(fp32.onnx.as_ref()).map_err(|e| e.to_string())?;
        let scans = model_inputs(&recording, &graph.metadata).map_err(|e| e.to_string())?;
        let tract = TractReference::load(fp32.onnx.as_ref(), &graph.source.input_shape).map_err(|e| e.to_string())?;
        let n = scans.len();
        // Warm up every engine once (page in weights, let tract settle its plan).
        for (i, scan) in scans.iter().enumerate().take(20) {
            tract.run(i, scan).map_err(|e| e.to_string())?;
        }
        (fp32.time)(&scans, 1);
        (int8.time)(&scans, 1);
        let mut tract_us = f64::INFINITY;
        let mut ours_us = f64::INFINITY;
        let mut int8_us = f64::INFINITY;
        for _ in 0..args.rounds.max(1) {
            tract_us = tract_us.min(best(1, n, || {
                let start = Instant::now();
                for (i, scan) in scans.iter().enumerate() {
                    std::hint::black_box(tract.run(i, scan).ok());
                }
                start.elapsed()
            }));
            ours_us = ours_us.min(per_inference((fp32.time)(&scans, 1), n));
            int8_us = int8_us.min(per_inference((int8.time)(&scans, 1), n));
        }
        let lite = litert.as_ref().and_then(|v| v["models"][name]["int8"]["invoke_us"]["median"].as_f64());
        let fmt = |v: Option<f64>| v.map_or("-".to_string(), |v| format!("{v:.1}"));
        let ratio = |a: Option<f64>, b: f64| a.map_or("-".to_string(), |a| format!("{:.2}x", a / b));
        println!(
            "{:<16} {:>10.1} {:>10.1} {:>10.1} {:>10} {:>14} {:>14} {:>14}",
            name,
            tract_us,
            ours_us,
            int8_us,
            fmt(lite),
            ratio(Some(tract_us), int8_us),
            ratio(lite, int8_us),
            ratio(Some(tract_us), ours_us)
        );
    }
    println!("ratios > 1 mean ours is faster; LiteRT = models/litert_bench.py invoke_us median (int8 already in the input tensor: no Python or quantization cost), ours = f32 in, quantize, run, dequantize");
    Ok(())
}

fn main() -> ExitCode {
    match run(Args::parse()) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("tinylidar-bench: error: {e}");
            ExitCode::FAILURE
        }
    }
}
