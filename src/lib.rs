//! Workspace root package: the generated modules of every bundled model, compiled for real.
//!
//! `build.rs` runs the tinylidar compiler over `models/*.onnx` (and the tiny test model); this crate
//! includes the generated Rust so `tests/` and `examples/` can call it next to tract.

/// A generated module seen through one uniform, test-friendly interface.
pub struct CompiledModel {
    /// Module name (`tinylidarnet_l`).
    pub name: &'static str,
    /// Absolute path of the ONNX file it was compiled from.
    pub onnx: &'static str,
    /// Input values per scan.
    pub input_len: usize,
    /// Output values.
    pub output_len: usize,
    /// The model contract the module declares (its `SCAN_*`, `INPUT_SCALE`, `STEERING_*`,
    /// `SPEED_*` constants).
    pub contract: tinylidar_runtime::ModelContract,
    /// Calls the generated `predict` with a fresh scratch; `scan.len()` must be `input_len` and
    /// `out.len()` must be `output_len`.
    pub predict: fn(scan: &[f32], out: &mut [f32]),
    /// Wall time of `rounds` passes of the generated `predict` over `scans` with one reused
    /// scratch (for the benchmark; every scan must have `input_len` values).
    pub time: fn(scans: &[Vec<f32>], rounds: usize) -> std::time::Duration,
}

impl CompiledModel {
    /// Looks a model up by module name.
    pub fn named(name: &str) -> Option<&'static CompiledModel> {
        models::MODELS.iter().find(|m| m.name == name)
    }

    /// Runs the generated code on one scan.
    pub fn run(&self, scan: &[f32]) -> Vec<f32> {
        let mut out = vec![0.0; self.output_len];
        (self.predict)(scan, &mut out);
        out
    }
}

/// A generated int8 module seen through one uniform interface.
pub struct CompiledInt8Model {
    /// Name of the float model (`tinylidarnet_l`); the module is `models::<name>_int8`.
    pub name: &'static str,
    /// Absolute path of the ONNX file it was compiled from.
    pub onnx: &'static str,
    pub input_len: usize,
    pub output_len: usize,
    pub arena_bytes: usize,
    /// The model contract the module declares (its metadata constants).
    pub contract: tinylidar_runtime::ModelContract,
    /// The generated `predict` (f32 in, dequantized + activated f32 out), fresh scratch.
    pub predict: fn(scan: &[f32], out: &mut [f32]),
    /// The generated `predict_quantized` (int8 in, raw int8 out), fresh scratch.
    pub predict_quantized: fn(scan: &[i8], out: &mut [i8]),
    /// The generated input quantizer.
    pub quantize_input: fn(f32) -> i8,
    /// Wall time of `rounds` passes of the generated f32 `predict` over `scans`, one scratch.
    pub time: fn(scans: &[Vec<f32>], rounds: usize) -> std::time::Duration,
}

/// One pre-quantized fixture (`models/quantized/<name>_int8_qdq.onnx`, tf2onnx from an int8
/// .tflite) compiled with its own scales by the build script, once per TFLite runtime to match.
pub struct PrequantizedModel {
    /// The float model's name (`tinylidarnet_s`).
    pub name: &'static str,
    /// `litert` (LiteRT BUILTIN_REF) or `tflm` (TensorFlow Lite Micro).
    pub runtime: &'static str,
    /// Absolute path of the QDQ file.
    pub qdq: &'static str,
    pub input_len: usize,
    pub output_len: usize,
    /// The generated `predict_quantized` (int8 in, raw int8 out: the input of TFLite's TANH).
    pub predict_quantized: fn(scan: &[i8], out: &mut [i8]),
    /// The generated `output_int8` (raw int8 in, the model's own int8 tanh output out).
    pub output_int8: fn(raw: &[i8], out: &mut [i8]),
}

impl CompiledInt8Model {
    /// Looks an int8 module up by the float model's name.
    pub fn named(name: &str) -> Option<&'static CompiledInt8Model> {
        models::INT8_MODELS.iter().find(|m| m.name == name)
    }

    pub fn run(&self, scan: &[f32]) -> Vec<f32> {
        let mut out = vec![0.0; self.output_len];
        (self.predict)(scan, &mut out);
        out
    }

    pub fn run_quantized(&self, scan: &[i8]) -> Vec<i8> {
        let mut out = vec![0; self.output_len];
        (self.predict_quantized)(scan, &mut out);
        out
    }
}

/// The generated modules, one per model (`models::tinylidarnet_l`, ...).
pub mod models {
    use super::{CompiledInt8Model, CompiledModel, PrequantizedModel};
    include!(concat!(env!("OUT_DIR"), "/models.rs"));
}
