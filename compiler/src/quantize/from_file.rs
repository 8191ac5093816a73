//! Quantization taken from the file: a pre-quantized (QDQ) model's own scales, zero points, int8
//! weights and int32 biases become the [`QGraph`], with no calibration.
//!
//! A model converted from an int8 .tflite reproduces a TFLite runtime bit for bit. LiteRT's
//! reference kernels (`OpResolverType.BUILTIN_REF`) and TensorFlow Lite Micro compute the same
//! CONV_2D (gemmlowp) and TANH (a 256-entry table here) but requantize FULLY_CONNECTED differently
//! (LiteRT: the f64 product rounded half away from zero; TFLM: gemmlowp), so the runtime to match
//! is a choice ([`Runtime`]), measured in `models/quantized/README.md`.

use std::str::FromStr;

use super::{assemble, check_activation, float_layer, FloatLayer, OutputTables, QGraph, QKind, QuantParams, QuantizeError, Requantization, ScaleOrigin, ACTIVATION_MAX, ACTIVATION_MIN};
use crate::import::prequantized::{FileQuantization, TensorQuant};
use crate::ir::{Activation, Graph, Op};

/// The TFLite runtime whose integer results a pre-quantized model must reproduce.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Runtime {
    /// LiteRT with `OpResolverType.BUILTIN_REF` (the default).
    LiteRtReference,
    /// TensorFlow Lite Micro, what the paper's boards run.
    TfliteMicro,
}

impl Runtime {
    pub fn name(self) -> &'static str {
        match self {
            Runtime::LiteRtReference => "LiteRT's reference kernels (BUILTIN_REF)",
            Runtime::TfliteMicro => "TensorFlow Lite Micro",
        }
    }

    /// Short lower-case name, as the CLI's `--runtime` takes it: `litert` or `tflm`.
    pub fn tag(self) -> &'static str {
        match self {
            Runtime::LiteRtReference => "litert",
            Runtime::TfliteMicro => "tflm",
        }
    }

    /// How this runtime requantizes a FULLY_CONNECTED (Dense) layer.
    pub fn dense_requantization(self) -> Requantization {
        match self {
            Runtime::LiteRtReference => Requantization::RoundedDouble,
            Runtime::TfliteMicro => Requantization::Gemmlowp,
        }
    }
}

impl FromStr for Runtime {
    type Err = String;

    fn from_str(text: &str) -> Result<Self, String> {
        match text {
            "litert" | "litert-ref" => Ok(Runtime::LiteRtReference),
            "tflm" => Ok(Runtime::TfliteMicro),
            other => Err(format!("unknown runtime `{other}`: expected `litert` (LiteRT BUILTIN_REF) or `tflm` (TensorFlow Lite Micro)")),
        }
    }
}

/// Why a file's quantization cannot be used.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum FromFileError {
    #[error("the file quantizes {found} Conv / Gemm / MatMul nodes, but the model lowers to {expected} computing layers")]
    LayerCount { found: usize, expected: usize },
    #[error("layer {layer} (quantized node `{node}`): {reason}")]
    Layer { layer: String, node: String, reason: String },
    #[error(transparent)]
    Quantize(#[from] QuantizeError),
}

/// A weight within this many int8 steps of an integer is on the file's grid (its float value is the
/// f32 rounding of `scale * q`, far closer than this).
const ON_GRID: f32 = 1e-3;
/// Relative tolerance between a bias scale and `s_in * s_w[c]` (TFLite computes it in float32).
const BIAS_SCALE_TOLERANCE: f64 = 1e-6;

fn params(q: TensorQuant) -> QuantParams {
    QuantParams { scale: q.scale, zero_point: q.zero_point }
}

/// Builds the integer model of `graph` (the float model behind the QDQ file) from `file`.
pub fn from_file(graph: &Graph, file: &FileQuantization, runtime: Runtime) -> Result<QGraph, FromFileError> {
    let computing: Vec<_> = graph.nodes.iter().filter(|n| !matches!(n.op, Op::Flatten { .. })).collect();
    if computing.len() != file.layers.len() {
        return Err(FromFileError::LayerCount { found: file.layers.len(), expected: computing.len() });
    }
    let input = params(file.input);
    let mut current = input;
    let mut layers = Vec::with_capacity(computing.len());
    let mut output_activation = Activation::Identity;
    let last = computing.len() - 1;
    for (index, (node, quant)) in computing.iter().zip(&file.layers).enumerate() {
        let fail = |reason: String| FromFileError::Layer { layer: node.name.clone(), node: quant.node.clone(), reason };
        let Some(FloatLayer { kind, weight, bias, activation }) = float_layer(&node.op) else { continue };
        if check_activation(&node.name, activation, index == last)? {
            output_activation = Activation::Tanh;
        }
        let channels = kind.out_channels();
        if quant.weight_scales.len() != channels || quant.weight_count != weight.len() {
            return Err(fail(format!(
                "{} weight scales and {} weights in the file, the layer has {channels} output channels and {} weights",
                quant.weight_scales.len(),
                quant.weight_count,
                weight.len()
            )));
        }
        if params(quant.input) != current {
            return Err(fail(format!(
                "its input is quantized with scale {:e} / zero point {}, but the previous tensor with {:e} / {}",
                quant.input.scale, quant.input.zero_point, current.scale, current.zero_point
            )));
        }
        let row_len = kind.row_len();
        let mut q_weight = Vec::with_capacity(weight.len());
        for (c, &s_w) in quant.weight_scales.iter().enumerate() {
            for (k, &w) in weight[c * row_len..(c + 1) * row_len].iter().enumerate() {
                let steps = w / s_w;
                let q = steps.round();
                if (steps - q).abs() > ON_GRID || !(ACTIVATION_MIN as f32..=ACTIVATION_MAX as f32).contains(&q) {
                    return Err(fail(format!("weight {k} of output channel {c} ({w}) is not an int8 multiple of its scale {s_w:e}")));
                }
                q_weight.push(q as i8);
            }
        }
        let q_bias: Vec<i64> = match &quant.bias {
            None => vec![0; channels],
            Some((values, scales)) => {
                for (c, (&s_b, &s_w)) in scales.iter().zip(&quant.weight_scales).enumerate() {
                    let expected = quant.input.scale as f64 * s_w as f64;
                    if ((s_b as f64 - expected) / expected).abs() > BIAS_SCALE_TOLERANCE {
                        return Err(fail(format!(
                            "bias scale {s_b:e} of output channel {c} is not input scale x weight scale ({expected:e}); the integer bias would be misread"
                        )));
                    }
                }
                // The float model's bias is the file's, dequantized: a mismatch means the layers were
                // paired up wrongly.
                for (c, ((&b, &s_b), &float)) in values.iter().zip(scales).zip(bias).enumerate() {
                    let want = b as f64 * s_b as f64;
                    if (float as f64 - want).abs() > 1e-6 * want.abs() + 1e-3 * s_b as f64 {
                        return Err(fail(format!("bias {c} of the float model ({float}) is not the file's int32 bias {b} x {s_b:e}")));
                    }
                }
                values.iter().map(|&b| b as i64).collect()
            }
        };
        let output = params(quant.output);
        let requantization = match kind {
            QKind::Conv1d { .. } => Requantization::Gemmlowp,
            QKind::Dense { .. } => runtime.dense_requantization(),
        };
        let layer = assemble(&node.name, kind, q_weight, quant.weight_scales.clone(), &q_bias, activation, current, output, requantization)?;
        current = output;
        layers.push(layer);
    }
    let activation_output = match (output_activation, file.output) {
        (Activation::Tanh, Some(q)) => Some(params(q)),
        _ => None,
    };
    Ok(QGraph {
        source: graph.source.clone(),
        metadata: graph.metadata.clone(),
        input_shape: graph.input,
        input,
        layers,
        output_activation,
        scales: ScaleOrigin::File { runtime },
        activation_output,
        tables: OutputTables::default(),
        params: graph.params(),
        macs: graph.macs(),
    }
    .with_output_tables())
}
