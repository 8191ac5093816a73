//! Closed-loop evaluation of driving policies in `tinylidar-sim`, in the TinyLidarNet paper's
//! protocol (Table III): per track, N runs from seeded random starts, 40 Hz control, noisy
//! 1081-beam scans clipped at 10 m, a lap target and a timeout.
//!
//! Policies, all behind the simulator's `Policy` trait ([`policy::PolicySpec`]):
//! - `expert`: the simulator's pure pursuit, the baseline;
//! - `tract:<model.onnx>`: the float ONNX model run by tract;
//! - `compiled:<name>`: the generated Rust module compiled into this crate.
//!
//! Model policies preprocess and map outputs with `tinylidar-runtime`, the code a driver runs
//! ([`model`]). Results: [`run`] (per run and per cell), [`report`] (table, JSON, compiled vs
//! tract), [`svg`] (trajectory and speed plots). The CLI is `src/bin/eval.rs`
//! (`tinylidar-eval`). The generated modules come from the root `tinylidar` package.

pub mod error;
pub mod model;
pub mod policy;
pub mod report;
pub mod run;
pub mod svg;

pub use error::EvalError;
pub use policy::PolicySpec;
pub use report::Report;
pub use run::{EvalConfig, LoadedTrack};

use crate::report::{compare, ModelInfo};
use crate::run::{run_cell, RunProgress};

/// The preprocessing and output maps of every model policy, and a warning for each model that
/// lacks (some of) the `tinylidar.*` metadata, naming the defaulted keys.
pub fn inspect_models(specs: &[PolicySpec]) -> Result<(Vec<ModelInfo>, Vec<String>), EvalError> {
    let mut models = Vec::new();
    let mut warnings = Vec::new();
    for spec in specs {
        if let Some(meta) = spec.meta()? {
            if !meta.missing.is_empty() {
                warnings.push(format!(
                    "{}: metadata missing, using defaults for {} (decimation {}, input scale {}, steering = {} + {} * out[0] rad, speed = {} + {} * out[1] m/s)",
                    spec.label(),
                    meta.missing.join(", "),
                    meta.contract.decimation,
                    meta.contract.input_scale,
                    meta.contract.steering.offset,
                    meta.contract.steering.scale,
                    meta.contract.speed.offset,
                    meta.contract.speed.scale
                ));
            }
            models.push(ModelInfo::new(&spec.label(), &meta));
        }
    }
    Ok((models, warnings))
}

/// Runs every policy on every track (track by track) and gathers the report.
pub fn evaluate(
    specs: &[PolicySpec],
    tracks: &[LoadedTrack],
    cfg: &EvalConfig,
    progress: &mut dyn FnMut(RunProgress<'_>),
) -> Result<Report, EvalError> {
    cfg.validate()?;
    let (models, warnings) = inspect_models(specs)?;
    let mut cells = Vec::new();
    for track in tracks {
        for spec in specs {
            cells.push(run_cell(spec, track, cfg, progress)?);
        }
    }
    let comparisons = compare(&cells);
    Ok(Report {
        settings: cfg.clone(),
        control_hz: 1.0 / tinylidar_sim::sim::CONTROL_PERIOD_S,
        tracks: tracks.iter().map(|t| t.dir.clone()).collect(),
        models,
        cells,
        comparisons,
        warnings,
    })
}
