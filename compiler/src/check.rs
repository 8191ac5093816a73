//! Check: the ONNX model run by tract, as the independent reference for everything we compute.
//!
//! tract here is an oracle, not part of the compilation: the model is loaded again from the file,
//! straight from ONNX (no lowering of ours involved), and run on scans. [`cross_check`] compares it
//! with our IR interpreter, [`check_against_file`] a pre-quantized file with our int8 interpreter
//! (the generated Rust is compared with both in the workspace tests).

use std::path::{Path, PathBuf};

use tract_onnx::prelude::*;

use crate::metadata::Metadata;

/// Errors of the reference run.
#[derive(Debug, thiserror::Error)]
pub enum CheckError {
    #[error("{path}: tract could not prepare the reference model: {reason}")]
    Load { path: PathBuf, reason: String },
    #[error("{path}: scan {index} has {actual} values, the model takes {expected}")]
    ScanLength { path: PathBuf, index: usize, expected: usize, actual: usize },
    #[error("{path}: tract failed on scan {index}: {reason}")]
    Run { path: PathBuf, index: usize, reason: String },
    #[error("{path}, topic {topic}, scan {index}: {reason}")]
    Preprocess { path: PathBuf, topic: String, index: usize, reason: String },
    #[error("cannot read scans from {path}: {reason}")]
    Scans { path: PathBuf, reason: String },
    #[error("no scans to check on")]
    NoScans,
    #[error(transparent)]
    Qdq(#[from] crate::qdq::QdqError),
}

/// The ONNX model, loaded and optimised by tract for batch 1.
pub struct TractReference {
    path: PathBuf,
    model: Arc<TypedRunnableModel>,
    input_shape: Vec<usize>,
}

impl TractReference {
    /// Loads `path` for input `input_shape` (batch included, e.g. `[1, 1081, 1]`).
    pub fn load(path: &Path, input_shape: &[usize]) -> Result<Self, CheckError> {
        let load = || -> TractResult<Arc<TypedRunnableModel>> {
            tract_onnx::onnx().model_for_path(path)?.with_input_fact(0, f32::fact(input_shape).into())?.into_optimized()?.into_runnable()
        };
        let model = load().map_err(|e| CheckError::Load { path: path.to_path_buf(), reason: format!("{e:#}") })?;
        Ok(TractReference { path: path.to_path_buf(), model, input_shape: input_shape.to_vec() })
    }

    /// Values one input takes.
    pub fn input_len(&self) -> usize {
        self.input_shape.iter().product()
    }

    /// Runs one scan (flat, in the model's own input order) and returns the flat output.
    pub fn run(&self, index: usize, scan: &[f32]) -> Result<Vec<f32>, CheckError> {
        if scan.len() != self.input_len() {
            return Err(CheckError::ScanLength { path: self.path.clone(), index, expected: self.input_len(), actual: scan.len() });
        }
        let run_error = |e: TractError| CheckError::Run { path: self.path.clone(), index, reason: format!("{e:#}") };
        let input = Tensor::from_shape(&self.input_shape, scan).map_err(run_error)?;
        let outputs = self.model.run(tvec!(input.into())).map_err(run_error)?;
        let view = outputs[0].to_plain_array_view::<f32>().map_err(run_error)?;
        Ok(view.iter().copied().collect())
    }
}

/// How closely two implementations agree over a set of scans.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Agreement {
    pub scans: usize,
    /// Largest absolute difference per output.
    pub max_abs_diff: Vec<f32>,
    /// Scan index of the overall largest difference.
    pub worst_scan: usize,
}

impl Agreement {
    /// The largest difference over all outputs.
    pub fn max(&self) -> f32 {
        self.max_abs_diff.iter().copied().fold(0.0, f32::max)
    }

    /// Accumulates one pair of outputs. A NaN anywhere counts as an infinite difference.
    pub fn add(&mut self, scan: usize, reference: &[f32], candidate: &[f32]) {
        if self.max_abs_diff.len() < reference.len() {
            self.max_abs_diff.resize(reference.len(), 0.0);
        }
        let before = self.max();
        for (slot, (r, c)) in self.max_abs_diff.iter_mut().zip(reference.iter().zip(candidate)) {
            let diff = (r - c).abs();
            let diff = if diff.is_nan() { f32::INFINITY } else { diff };
            *slot = slot.max(diff);
        }
        if reference.len() != candidate.len() {
            self.max_abs_diff.iter_mut().for_each(|d| *d = f32::INFINITY);
        }
        if self.max() > before {
            self.worst_scan = scan;
        }
        self.scans += 1;
    }
}


/// Turns recorded scans into model inputs with the same preprocessing a driver runs
/// (tinylidar-runtime): invalid ranges interpolated, clipped at the model's range_max, resampled from
/// the sensor's beam layout onto the model's, scaled by the model's input scale.
pub fn model_inputs(recording: &tinylidar_scans::Recording, metadata: &Metadata) -> Result<Vec<Vec<f32>>, CheckError> {
    use tinylidar_runtime::{clip, interpolate_invalid, resample, BeamLayout};
    let to = BeamLayout::new(metadata.beams.value, metadata.angle_min_rad.value as f32, metadata.angle_increment_rad.value as f32);
    let range_max = metadata.range_max_m.value as f32;
    let scale = metadata.input_scale.value as f32;
    recording
        .scans
        .iter()
        .enumerate()
        .map(|(index, scan)| {
            let error = |reason: String| CheckError::Preprocess { path: recording.path.clone(), topic: recording.topic.clone(), index, reason };
            let mut ranges = scan.ranges.clone();
            interpolate_invalid(&mut ranges, scan.range_min).map_err(|e| error(e.to_string()))?;
            clip(&mut ranges, range_max).map_err(|e| error(e.to_string()))?;
            let from = BeamLayout::new(ranges.len(), scan.angle_min, scan.angle_increment);
            let mut out = vec![0.0f32; to.beams];
            resample(&ranges, &from, &mut out, &to, range_max).map_err(|e| error(e.to_string()))?;
            out.iter_mut().for_each(|r| *r *= scale);
            Ok(out)
        })
        .collect()
}

/// The lowered model (our IR, evaluated in fp32) against tract running the ONNX file at `model` on
/// `inputs`. `progress(done, total)` is called after every scan.
pub fn cross_check(model: &Path, graph: &crate::ir::Graph, inputs: &[Vec<f32>], progress: &mut dyn FnMut(usize, usize)) -> Result<Agreement, CheckError> {
    if inputs.is_empty() {
        return Err(CheckError::NoScans);
    }
    let reference = TractReference::load(model, &graph.source.input_shape)?;
    let mut agreement = Agreement::default();
    for (index, scan) in inputs.iter().enumerate() {
        let expected = reference.run(index, scan)?;
        agreement.add(index, &expected, &crate::ir::evaluate(graph, scan));
        progress(index + 1, inputs.len());
    }
    Ok(agreement)
}

/// How our int8 model agrees with tract running a pre-quantized file, in int8 steps of the output.
#[derive(Debug, Clone, PartialEq)]
pub struct FileAgreement {
    pub scans: usize,
    /// Outputs within half a step (identical codes).
    pub identical: usize,
    pub outputs: usize,
    /// Largest difference, in int8 steps of the model's output.
    pub max_steps: f32,
}

impl FileAgreement {
    /// Share of identical outputs in percent.
    pub fn identical_percent(&self) -> f64 {
        100.0 * self.identical as f64 / self.outputs.max(1) as f64
    }
}

/// Our int8 model `q` (the reference interpreter, which the generated code matches bit for bit)
/// against tract running the QDQ file at `model` (float between its Q/DQ pairs, so a step or two
/// apart is expected) on `inputs`; `graph` is the float model behind the file. `progress(done,
/// total)` is called after every scan.
pub fn check_against_file(
    model: &Path,
    graph: &crate::ir::Graph,
    file: &crate::import::prequantized::FileQuantization,
    q: &crate::quantize::QGraph,
    inputs: &[Vec<f32>],
    progress: &mut dyn FnMut(usize, usize),
) -> Result<FileAgreement, CheckError> {
    use crate::qdq::{FileOutput, TractQdqFile};
    use crate::quantize::reference;
    if inputs.is_empty() {
        return Err(CheckError::NoScans);
    }
    let tract = TractQdqFile::load(model, &graph.source.input_shape, file.int8_input)?;
    let step = q.activation_output.unwrap_or(q.output_params()).scale;
    let mut agreement = FileAgreement { scans: inputs.len(), identical: 0, outputs: 0, max_steps: 0.0 };
    for (index, scan) in inputs.iter().enumerate() {
        let quantized = reference::quantize_input(q, scan);
        let raw = reference::run_quantized(q, &quantized);
        let steps: Vec<f32> = match tract.run(index, &quantized, scan)? {
            FileOutput::Int8(theirs) => {
                let ours = reference::activation_output(q, &raw).unwrap_or(raw);
                ours.iter().zip(&theirs).map(|(a, b)| (*a as f32 - *b as f32).abs()).collect()
            }
            FileOutput::Float(theirs) => q.finish(&raw).iter().zip(&theirs).map(|(a, b)| ((a - b) / step).abs()).collect(),
        };
        for s in steps {
            agreement.identical += usize::from(s < 0.5);
            agreement.outputs += 1;
            agreement.max_steps = agreement.max_steps.max(s);
        }
        progress(index + 1, inputs.len());
    }
    Ok(agreement)
}
