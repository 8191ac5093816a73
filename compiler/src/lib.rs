//! tinylidar-compile: TinyLidarNet / MLP ONNX models in, allocation-free embedded Rust out.
//!
//! One pipeline whatever the precision, one module per stage, each handing its own data type to
//! the next ([`compile`] runs them in order):
//!
//! ```text
//! import    ONNX file --(tract: load, type, declutter)--> ir::Graph (a QDQ file: its float model,
//!           plus import::prequantized::FileQuantization)
//! ir        ir::Graph: a chain of Conv1d / Flatten / Dense layers, channels-last, fused activations
//! quantize  int8 only: ir::Graph + recorded scans (calibrate), or + a QDQ file's own quantization
//!           (from_file) --> quantize::QGraph (TFLite int8 scheme; every multiplier, shift, exact
//!           scale and output table computed here)
//! plan      ir::Graph or QGraph --> plan::Plan (fp32: ping-pong buffers; int8: one arena)
//! report    plan::Plan --> report::Report (per-layer params, MACs, flash, RAM; the quantization)
//! codegen   plan::Plan + Report --> codegen::Module (quote -> prettyplease; text + weights file)
//! emit      codegen::Module --> files on disk
//! check     tract on the ONNX file vs our IR / int8 interpreter on recorded scans
//! ```
//!
//! A stage only reads what the previous one handed it; tract types never leave `import`, `check`
//! and `qdq` (the QDQ writer and its tract oracle).

pub mod check;
pub mod codegen;
pub mod emit;
pub mod hil;
pub mod import;
pub mod ir;
pub mod metadata;
pub mod plan;
pub mod qdq;
pub mod quantize;
pub mod report;

use std::path::Path;

/// How the compiled module computes: the model's own float maths, or int8 with scales from
/// calibration or from the file.
pub enum Quantization<'a> {
    /// fp32: the same maths as the ONNX model.
    Float,
    /// int8, activation ranges calibrated on recorded scans (model inputs, see
    /// [`check::model_inputs`]); `source` says where they came from (it goes into the header).
    /// `progress(done, total)` is called as the scans are processed.
    Calibrate { scans: &'a [Vec<f32>], choice: quantize::Choice, source: &'a str, progress: &'a mut dyn FnMut(usize, usize) },
    /// int8 with a pre-quantized (QDQ) file's own scales, integer results as `runtime` computes them.
    FromFile { file: &'a import::prequantized::FileQuantization, runtime: quantize::from_file::Runtime },
}

/// Everything the compiler produces for one model.
#[derive(Debug, Clone)]
pub struct Compiled {
    pub plan: plan::Plan,
    pub report: report::Report,
    pub module: codegen::Module,
    /// The calibration methods tried, the chosen one first (empty unless calibrated).
    pub candidates: Vec<quantize::Candidate>,
}

/// Errors of the whole pipeline, by stage.
#[derive(Debug, thiserror::Error)]
pub enum CompileError {
    #[error(transparent)]
    Import(#[from] import::ImportError),
    #[error(transparent)]
    Calibrate(#[from] quantize::Int8Error),
    #[error(transparent)]
    FromFile(#[from] quantize::from_file::FromFileError),
    #[error(transparent)]
    Codegen(#[from] codegen::CodegenError),
}

/// Runs quantize (unless `Float`) -> plan -> report -> codegen on an imported graph.
pub fn compile(graph: ir::Graph, quantization: Quantization<'_>, options: &codegen::Options) -> Result<Compiled, CompileError> {
    let (plan, candidates) = match quantization {
        Quantization::Float => (plan::Plan::fp32(graph), Vec::new()),
        Quantization::Calibrate { scans, choice, source, progress } => {
            let quantized = quantize::calibrate_and_quantize(&graph, scans, choice, source, progress)?;
            (plan::Plan::int8(quantized.graph), quantized.candidates)
        }
        Quantization::FromFile { file, runtime } => (plan::Plan::int8(quantize::from_file::from_file(&graph, file, runtime)?), Vec::new()),
    };
    let report = report::Report::new(&plan, &candidates);
    let module = codegen::generate(&plan, &report, options)?;
    Ok(Compiled { plan, report, module, candidates })
}

/// [`compile`] of one ONNX file: fp32 for a float model, the file's own int8 (as LiteRT's
/// reference kernels compute) for a pre-quantized one.
pub fn compile_path(path: &Path, options: &codegen::Options) -> Result<Compiled, CompileError> {
    let imported = import::import(path)?;
    let quantization = match &imported.quantization {
        None => Quantization::Float,
        Some(file) => Quantization::FromFile { file, runtime: quantize::from_file::Runtime::LiteRtReference },
    };
    compile(imported.graph, quantization, options)
}
