//! The report: the paper's Table III (per policy and track: completed runs / N (%), average lap
//! time over completed runs, average progress) as text and JSON, plus the compiled-vs-tract
//! lap-time comparison.

use std::fmt::Write as _;
use std::path::PathBuf;

use serde::Serialize;

use crate::model::ModelMeta;
use crate::run::{CellResult, EvalConfig};

/// A model's preprocessing and output maps as used, for the JSON.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ModelInfo {
    /// The policy spec.
    pub policy: String,
    /// Network inputs.
    pub beams: usize,
    /// Decimation of the 1081-beam scan.
    pub decimation: usize,
    /// Clip distance, m.
    pub range_max_m: f32,
    /// Input scale.
    pub input_scale: f32,
    /// `[offset, scale]` of the steering map, rad.
    pub steering_map: [f32; 2],
    /// `[offset, scale]` of the speed map, m/s.
    pub speed_map: [f32; 2],
    /// Metadata keys that were missing and took their defaults.
    pub defaulted: Vec<String>,
}

impl ModelInfo {
    /// From a spec label and its metadata.
    pub fn new(policy: &str, meta: &ModelMeta) -> ModelInfo {
        ModelInfo {
            policy: policy.to_string(),
            beams: meta.contract.beams,
            decimation: meta.contract.decimation,
            range_max_m: meta.contract.range_max_m,
            input_scale: meta.contract.input_scale,
            steering_map: [meta.contract.steering.offset, meta.contract.steering.scale],
            speed_map: [meta.contract.speed.offset, meta.contract.speed.scale],
            defaulted: meta.missing.iter().map(|k| k.to_string()).collect(),
        }
    }
}

/// Compiled vs tract on one track, for the same ONNX file.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Comparison {
    /// Track name.
    pub track: String,
    /// The compiled policy.
    pub compiled: String,
    /// The tract policy.
    pub tract: String,
    /// `100 * (compiled - tract) / tract` of the mean lap times (None unless both completed runs).
    pub lap_time_diff_pct: Option<f64>,
    /// Completed runs, compiled and tract.
    pub completed: [usize; 2],
    /// Mean progress, compiled minus tract.
    pub progress_diff: f64,
}

/// Everything one invocation measured.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Report {
    /// The settings.
    pub settings: EvalConfig,
    /// Control rate, Hz.
    pub control_hz: f64,
    /// Track folders, in order.
    pub tracks: Vec<PathBuf>,
    /// The model policies' preprocessing.
    pub models: Vec<ModelInfo>,
    /// One cell per policy and track.
    pub cells: Vec<CellResult>,
    /// Compiled vs tract, per track and model file.
    pub comparisons: Vec<Comparison>,
    /// Warnings (e.g. missing metadata).
    pub warnings: Vec<String>,
}

/// Pairs every `compiled:` and `int8:` cell with every `tract:` cell of the same track and ONNX file.
pub fn compare(cells: &[CellResult]) -> Vec<Comparison> {
    let mut out = Vec::new();
    for c in cells.iter().filter(|c| c.policy.starts_with("compiled:") || c.policy.starts_with("int8:")) {
        for t in cells.iter().filter(|t| {
            t.policy.starts_with("tract:")
                && t.track == c.track
                && t.onnx.is_some()
                && t.onnx == c.onnx
        }) {
            let diff = match (c.mean_lap_time_s, t.mean_lap_time_s) {
                (Some(a), Some(b)) if b > 0.0 => Some(100.0 * (a - b) / b),
                _ => None,
            };
            out.push(Comparison {
                track: c.track.clone(),
                compiled: c.policy.clone(),
                tract: t.policy.clone(),
                lap_time_diff_pct: diff,
                completed: [c.completed, t.completed],
                progress_diff: c.mean_progress - t.mean_progress,
            });
        }
    }
    out
}

/// The Table III layout as fixed-width text, then one line per comparison.
pub fn table(report: &Report) -> String {
    let policy_w = report
        .cells
        .iter()
        .map(|c| c.policy.len())
        .chain(std::iter::once("policy".len()))
        .max()
        .unwrap_or(6);
    let track_w = report
        .cells
        .iter()
        .map(|c| c.track.len())
        .chain(std::iter::once("track".len()))
        .max()
        .unwrap_or(5);
    let mut s = String::new();
    let _ = writeln!(
        s,
        "{:pw$}  {:tw$}  {:>14}  {:>12}  {:>12}",
        "policy",
        "track",
        "completed",
        "avg lap (s)",
        "avg progress",
        pw = policy_w,
        tw = track_w
    );
    for c in &report.cells {
        let completed = format!("{}/{} ({:.0}%)", c.completed, c.runs_total, c.completed_pct);
        let lap = c
            .mean_lap_time_s
            .map_or_else(|| "-".to_string(), |t| format!("{t:.2}"));
        let _ = writeln!(
            s,
            "{:pw$}  {:tw$}  {:>14}  {:>12}  {:>11.1}%",
            c.policy,
            c.track,
            completed,
            lap,
            100.0 * c.mean_progress,
            pw = policy_w,
            tw = track_w
        );
    }
    for cmp in &report.comparisons {
        let diff = cmp.lap_time_diff_pct.map_or_else(
            || "n/a (needs completed runs of both)".to_string(),
            |d| format!("{d:+.2}%"),
        );
        let _ = writeln!(
            s,
            "{}: {} vs {}: lap time {diff}, completed {} vs {}, progress {:+.1} points",
            cmp.track,
            cmp.compiled,
            cmp.tract,
            cmp.completed[0],
            cmp.completed[1],
            100.0 * cmp.progress_diff
        );
    }
    s
}

/// The report as pretty JSON.
pub fn to_json(report: &Report) -> String {
    // Serialising plain data (strings, numbers, options, vectors) cannot fail; non-finite
    // floats become null.
    serde_json::to_string_pretty(report).unwrap_or_else(|e| format!("{{\"error\": \"{e}\"}}"))
}
