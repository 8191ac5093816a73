//! tinylidar-compile: TinyLidarNet / MLP ONNX models in, allocation-free embedded Rust out.
//!
//! The pipeline, one module per stage, each handing its own data type to the next:
//!
//! ```text
//! import   ONNX file --(tract: load, type, declutter)--> ir::Graph (a QDQ file: its float model,
//!          plus import::prequantized::FileQuantization)
//! ir       ir::Graph: a chain of Conv1d / Flatten / Dense layers, channels-last, fused activations
//! plan     ir::Graph --> plan::Plan (fp32: ping-pong scratch buffers, sizes fixed at compile time)
//! quantize ir::Graph + recorded scans --(calibrate)--> quantize::QGraph (TFLite int8 scheme), or
//!          ir::Graph + a QDQ file's own quantization (import::prequantized) --> quantize::QGraph
//! arena    quantize::QGraph --> arena::ArenaPlan (int8: one arena, offsets fixed at compile time)
//! report   plan::Plan --> report::Report (per-layer params, MACs, RAM, flash)
//! codegen  plan::Plan + Report, or arena::ArenaPlan --> codegen::Module (quote -> prettyplease)
//! emit     codegen::Module --> files on disk
//! check    the ONNX file in tract vs our IR on recorded scans
//! ```
//!
//! A stage only reads what the previous one handed it; tract types never leave `import`.

pub mod arena;
pub mod check;
pub mod codegen;
pub mod emit;
pub mod import;
pub mod ir;
pub mod metadata;
pub mod plan;
pub mod qdq;
pub mod quantize;
pub mod report;

use std::path::Path;

/// Everything the compiler produces for one model.
#[derive(Debug, Clone)]
pub struct Compiled {
    pub plan: plan::Plan,
    pub report: report::Report,
    pub module: codegen::Module,
}

/// Errors of the whole pipeline, by stage.
#[derive(Debug, thiserror::Error)]
pub enum CompileError {
    #[error(transparent)]
    Import(#[from] import::ImportError),
    #[error(transparent)]
    Codegen(#[from] codegen::CodegenError),
}

/// Runs import -> plan -> report -> codegen on one ONNX file.
pub fn compile_path(path: &Path, options: &codegen::Options) -> Result<Compiled, CompileError> {
    let graph = import::import_path(path)?;
    Ok(compile_graph(graph, options)?)
}

/// Everything the compiler produces for one model in int8.
#[derive(Debug, Clone)]
pub struct CompiledInt8 {
    pub plan: arena::ArenaPlan,
    /// The calibration methods tried, the chosen one first.
    pub candidates: Vec<quantize::Candidate>,
    pub module: codegen::Module,
}

/// Errors of the int8 pipeline after import.
#[derive(Debug, thiserror::Error)]
pub enum Int8CompileError {
    #[error(transparent)]
    Int8(#[from] quantize::Int8Error),
    #[error(transparent)]
    FromFile(#[from] quantize::from_file::FromFileError),
    #[error(transparent)]
    Codegen(#[from] codegen::CodegenError),
}

/// Runs calibrate -> quantize -> arena plan -> int8 codegen on an imported graph. `scans` are
/// model inputs (see [`check::model_inputs`]); `source` says where they came from.
pub fn compile_int8(
    graph: &ir::Graph,
    scans: &[Vec<f32>],
    choice: quantize::Choice,
    source: &str,
    options: &codegen::Options,
    progress: &mut dyn FnMut(usize, usize),
) -> Result<CompiledInt8, Int8CompileError> {
    let quantized = quantize::calibrate_and_quantize(graph, scans, choice, source, progress)?;
    let plan = arena::plan(quantized.graph);
    let module = codegen::int8::generate(&plan, options)?;
    Ok(CompiledInt8 { plan, candidates: quantized.candidates, module })
}

/// Builds the int8 module of a pre-quantized (QDQ) model from the file's own quantization, with
/// integer results as `runtime` computes them: quantize (from the file) -> arena plan -> int8 codegen.
pub fn compile_prequantized(
    graph: &ir::Graph,
    file: &import::prequantized::FileQuantization,
    runtime: quantize::from_file::Runtime,
    options: &codegen::Options,
) -> Result<CompiledInt8, Int8CompileError> {
    let quantized = quantize::from_file::from_file(graph, file, runtime)?;
    let plan = arena::plan(quantized);
    let module = codegen::int8::generate(&plan, options)?;
    Ok(CompiledInt8 { plan, candidates: Vec::new(), module })
}

/// Runs plan -> report -> codegen on an imported graph.
pub fn compile_graph(graph: ir::Graph, options: &codegen::Options) -> Result<Compiled, codegen::CodegenError> {
    let plan = plan::plan(graph);
    let report = report::Report::new(&plan);
    let module = codegen::generate(&plan, &report, options)?;
    Ok(Compiled { plan, report, module })
}
