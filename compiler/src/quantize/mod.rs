//! int8 post-training quantization in the TFLite int8 scheme.
//!
//! ```text
//! ir::Graph + calibrate::Ranges --quantize()--> QGraph --reference::run()--> int8 outputs
//! ```
//!
//! The scheme (TensorFlow Lite's int8 spec, what TensorFlow Lite Micro runs on the paper's boards):
//! - weights int8, symmetric, one scale per output channel, values in [-127, 127];
//! - activations int8, asymmetric, one scale and zero point per tensor; every range is widened to
//!   contain 0 so that 0.0 is exactly representable (the zero point is an integer);
//! - bias int32 at scale `s_in * s_w[c]`, with the input zero point folded in at compile time:
//!   `bias'[c] = round(b[c] / (s_in s_w[c])) - z_in * sum_k w_q[c][k]`, so the inner loop is a plain
//!   i8 x i8 -> i32 dot product;
//! - requantization `y = clamp(z_out + M[c](acc), lo, hi)` with `M[c] = s_in s_w[c] / s_out` as an
//!   int32 multiplier and shift ([`fixed::QuantizedMultiplier`]), gemmlowp rounding;
//! - ReLU fused as the clamp `lo = max(-128, z_out)`; the final tanh is applied after dequantizing
//!   the two int8 outputs (float at the boundary only), or from a lookup table.
//!
//! Flatten disappears: channels-last data is already in flatten order.

pub mod bias_correction;
pub mod calibrate;
pub mod fixed;
pub mod from_file;
pub mod reference;

use crate::ir::{Activation, Graph, Op, Shape, Source};
use crate::metadata::Metadata;
use calibrate::Ranges;
use fixed::{ExactScale, QuantizedMultiplier};

/// Largest magnitude of a symmetric int8 weight (TFLite leaves -128 unused for weights).
pub const WEIGHT_MAX: i32 = 127;
/// The int8 range of activations.
pub const ACTIVATION_MIN: i32 = -128;
pub const ACTIVATION_MAX: i32 = 127;

/// Scale and zero point of an int8 tensor: `real = scale * (q - zero_point)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct QuantParams {
    pub scale: f32,
    pub zero_point: i32,
}

impl QuantParams {
    /// Asymmetric int8 parameters covering `[min, max]` (widened to contain 0), TFLite's rule:
    /// `scale = (max - min) / 255`, `zero_point = round(-128 - min / scale)` clamped to int8.
    /// A range of zero width (a constant-zero tensor) gets `scale = 1`, documented fallback: every
    /// value of such a tensor is 0, which that scale represents exactly.
    pub fn from_range(min: f32, max: f32) -> QuantParams {
        let (min, max) = (min.min(0.0), max.max(0.0));
        let span = max - min;
        if !(span > 0.0 && span.is_finite()) {
            return QuantParams { scale: 1.0, zero_point: 0 };
        }
        let scale = span / (ACTIVATION_MAX - ACTIVATION_MIN) as f32;
        let zero_point = (ACTIVATION_MIN as f32 - min / scale).round() as i32;
        QuantParams { scale, zero_point: zero_point.clamp(ACTIVATION_MIN, ACTIVATION_MAX) }
    }

    /// `q = clamp(round(x / scale) + zero_point)`, rounding half away from zero as TFLite's
    /// `Quantize` does. NaN maps to the zero point (the value 0.0).
    pub fn quantize(&self, x: f32) -> i8 {
        let q = (x / self.scale).round();
        let q = if q.is_nan() { 0 } else { q.clamp(-1e9, 1e9) as i32 };
        (q + self.zero_point).clamp(ACTIVATION_MIN, ACTIVATION_MAX) as i8
    }

    pub fn dequantize(&self, q: i8) -> f32 {
        self.scale * (q as i32 - self.zero_point) as f32
    }
}

/// Geometry of a quantized layer.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum QKind {
    Conv1d { in_len: usize, in_channels: usize, out_channels: usize, kernel: usize, stride: usize, dilation: usize },
    Dense { in_features: usize, out_features: usize },
}

impl QKind {
    pub fn out_channels(&self) -> usize {
        match *self {
            QKind::Conv1d { out_channels, .. } => out_channels,
            QKind::Dense { out_features, .. } => out_features,
        }
    }

    /// Weights per output channel.
    pub fn row_len(&self) -> usize {
        match *self {
            QKind::Conv1d { in_channels, kernel, .. } => in_channels * kernel,
            QKind::Dense { in_features, .. } => in_features,
        }
    }

    pub fn out_len(&self) -> usize {
        match *self {
            QKind::Conv1d { in_len, kernel, stride, dilation, .. } => crate::ir::conv_out_len(in_len, kernel, stride, dilation).unwrap_or(0),
            QKind::Dense { .. } => 1,
        }
    }

    pub fn input_elements(&self) -> usize {
        match *self {
            QKind::Conv1d { in_len, in_channels, .. } => in_len * in_channels,
            QKind::Dense { in_features, .. } => in_features,
        }
    }

    pub fn output_elements(&self) -> usize {
        self.out_len() * self.out_channels()
    }

    pub fn macs(&self) -> usize {
        self.output_elements() * self.row_len()
    }
}

/// How an int32 accumulator is scaled to the output's int8 step, `acc * M[c]` with
/// `M[c] = s_in s_w[c] / s_out`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Requantization {
    /// The Q31 multiplier and shift with gemmlowp's double rounding (SaturatingRoundingDoublingHighMul,
    /// then RoundingDivideByPOT): TFLite's CONV_2D, every TensorFlow Lite Micro kernel, and what our
    /// own quantizer uses everywhere.
    Gemmlowp,
    /// `round(f64(acc) * f64(M[c]))`, ties away from zero, with `M[c]` computed in f64: LiteRT's
    /// reference FULLY_CONNECTED (`OpResolverType.BUILTIN_REF`). The generated code reproduces the
    /// f64 product exactly in integers.
    RoundedDouble,
}

impl Requantization {
    /// Flash bytes of the constants one output channel needs.
    pub fn bytes_per_channel(self) -> usize {
        match self {
            Requantization::Gemmlowp => 4 + 4,
            Requantization::RoundedDouble => 8 + 4,
        }
    }

    pub fn describe(self) -> &'static str {
        match self {
            Requantization::Gemmlowp => "gemmlowp (Q31 multiplier, double rounding)",
            Requantization::RoundedDouble => "f64 product rounded half away from zero (LiteRT reference FULLY_CONNECTED)",
        }
    }
}

/// One integer layer: `y[t][c] = clamp(z_out + M[c](bias[c] + sum_k x[..] w[c][k]), lo, hi)`.
#[derive(Debug, Clone, PartialEq)]
pub struct QLayer {
    /// ONNX node name (for reports and errors).
    pub name: String,
    pub kind: QKind,
    /// Same layout as the float IR: `[out_channel][row]`.
    pub weight: Vec<i8>,
    /// Per output channel weight scale.
    pub weight_scale: Vec<f32>,
    /// int32 bias with the input zero point folded in.
    pub bias: Vec<i32>,
    /// Per output channel requantization `s_in s_w[c] / s_out`.
    pub requant: Vec<QuantizedMultiplier>,
    /// How `requant` is applied.
    pub requantization: Requantization,
    /// For [`Requantization::RoundedDouble`]: `s_in s_w[c] / s_out` per output channel as the exact
    /// f64 the runtime multiplies by (empty for gemmlowp layers).
    pub exact_scale: Vec<ExactScale>,
    pub input: QuantParams,
    pub output: QuantParams,
    /// Output clamp (the fused ReLU, or the full int8 range).
    pub clamp: (i8, i8),
    /// The float activation this layer had. ReLU is the clamp; Tanh is applied after dequantizing.
    pub activation: Activation,
}

impl QLayer {
    /// `M[c] = s_in s_w[c] / s_out` in f64, as TFLite computes it before splitting it into a Q31
    /// multiplier.
    pub fn effective_scale(&self, channel: usize) -> f64 {
        self.input.scale as f64 * self.weight_scale[channel] as f64 / self.output.scale as f64
    }

    /// Bytes of this layer's constants in flash: int8 weights, int32 biases, requantization constants.
    pub fn flash_bytes(&self) -> usize {
        self.weight.len() + 4 * self.bias.len() + self.requantization.bytes_per_channel() * self.requant.len()
    }
}

/// Where a quantized graph's scales came from.
#[derive(Debug, Clone, PartialEq)]
pub enum ScaleOrigin {
    /// Our calibration on recorded scans.
    Calibrated(calibrate::Summary),
    /// The source file's own (a pre-quantized QDQ model), computed to match `runtime`.
    File { runtime: from_file::Runtime },
}

impl ScaleOrigin {
    /// One line for headers and reports.
    pub fn describe(&self) -> String {
        match self {
            ScaleOrigin::Calibrated(c) => format!("calibrated with {} over {} scans ({})", c.describe_method(), c.scans, c.source),
            ScaleOrigin::File { runtime } => format!("the pre-quantized model's own scales and zero points, integer results as {}", runtime.name()),
        }
    }
}

/// A quantized model: the integer layers in execution order, the input quantization and what the
/// boundary applies to the dequantized outputs.
#[derive(Debug, Clone, PartialEq)]
pub struct QGraph {
    pub source: Source,
    pub metadata: Metadata,
    pub input_shape: Shape,
    pub input: QuantParams,
    pub layers: Vec<QLayer>,
    /// Tanh of the last layer, applied to the dequantized outputs (Identity otherwise).
    pub output_activation: Activation,
    /// How the activation ranges were chosen.
    pub scales: ScaleOrigin,
    /// int8 quantization of the final activation's output, when the source model defines one (a
    /// pre-quantized TFLite model's TANH output, scale 1/128): the module then also offers that int8
    /// output, by the 256-entry table LiteRT builds.
    pub activation_output: Option<QuantParams>,
    /// The output stage's lookup tables, built once here so the code generator only prints them.
    pub tables: OutputTables,
    /// Float parameters and MACs of the source graph (for reports).
    pub params: usize,
    pub macs: usize,
}

/// Entries of an output lookup table: one per int8 code (`table[q + 128]`).
pub const INT8_CODES: usize = 256;
/// Full scale of a Q15 fixed-point value (1.0 is 32767).
pub const Q15_ONE: i32 = 32767;

/// Lookup tables of the output stage, indexed by `q + 128` for an int8 output code `q`.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct OutputTables {
    /// For an output tanh: `round(Q15_ONE * tanh(dequantized q))`, the FPU-free output.
    pub tanh_q15: Option<Vec<i16>>,
    /// For an output tanh with its own int8 quantization ([`QGraph::activation_output`]): the int8
    /// tanh output, as TFLite's int8 TANH computes it.
    pub tanh_int8: Option<Vec<i8>>,
}

impl QGraph {
    pub fn input_len(&self) -> usize {
        self.input_shape.elements()
    }

    pub fn output_len(&self) -> usize {
        self.layers.last().map_or(0, |l| l.kind.output_elements())
    }

    pub fn output_params(&self) -> QuantParams {
        self.layers.last().map_or(self.input, |l| l.output)
    }

    /// Bytes of int8 weights, int32 biases and the per-channel requantization constants (an i32
    /// multiplier and shift, or a u64 mantissa and u32 shift), plus the activation output table.
    pub fn weight_bytes(&self) -> usize {
        let table = if self.activation_output.is_some() { 256 } else { 0 };
        table + self.layers.iter().map(QLayer::flash_bytes).sum::<usize>()
    }

    /// For a graph whose final activation has its own int8 quantization ([`QGraph::activation_output`]):
    /// the activation's int8 output for every int8 input code (`table[q + 128]`), built the way
    /// TFLite's `LUTPopulateInt8` builds its TANH table, in f32:
    /// `clamp(round(tanh(s_in (q - z_in)) / s_out) + z_out)`, rounding half away from zero.
    pub fn activation_table(&self) -> Option<&[i8]> {
        self.tables.tanh_int8.as_deref()
    }

    /// Builds [`QGraph::tables`] from the output quantization; every constructor of a `QGraph`
    /// ends with it.
    pub fn with_output_tables(mut self) -> QGraph {
        let output = self.output_params();
        self.tables.tanh_q15 = (self.output_activation == Activation::Tanh).then(|| {
            (0..INT8_CODES).map(|i| ((output.dequantize((i as i32 - 128) as i8) as f64).tanh() * Q15_ONE as f64).round() as i16).collect()
        });
        self.tables.tanh_int8 = self.build_activation_table().map(|t| t.to_vec());
        self
    }

    fn build_activation_table(&self) -> Option<[i8; 256]> {
        let out = self.activation_output?;
        let input = self.output_params();
        let inverse_scale = 1.0f32 / out.scale;
        let mut table = [0i8; 256];
        for (i, entry) in table.iter_mut().enumerate() {
            let q = i as i32 - 128;
            let real = self.output_activation.apply(input.scale * (q - input.zero_point) as f32);
            let code = (real * inverse_scale).round() as i32 + out.zero_point;
            *entry = code.clamp(ACTIVATION_MIN, ACTIVATION_MAX) as i8;
        }
        Some(table)
    }

    /// The float outputs for int8 outputs, what the generated `predict` returns: for an int8
    /// activation output, its table entry dequantized (what LiteRT's DEQUANTIZE returns); otherwise
    /// dequantize, then the model's final activation in float.
    pub fn finish(&self, raw: &[i8]) -> Vec<f32> {
        if let (Some(table), Some(quant)) = (self.activation_table(), self.activation_output) {
            return raw.iter().map(|&q| quant.dequantize(table[(q as i32 + 128) as usize])).collect();
        }
        let out = self.output_params();
        raw.iter().map(|&q| self.output_activation.apply(out.dequantize(q))).collect()
    }
}

/// Quantization failures. Calibration problems are reported by [`calibrate`]; these are about the
/// graph.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum QuantizeError {
    #[error("layer {layer}: bias {value} of output channel {channel} does not fit an int32 at scale {scale:e} (input scale x weight scale); the weights or input range are degenerate")]
    BiasOverflow { layer: String, channel: usize, value: f64, scale: f64 },
    #[error("layer {layer}: activation {activation} cannot be quantized here (only ReLU and identity inside the network, tanh at the output)")]
    Activation { layer: String, activation: &'static str },
    #[error("layer {layer}: requantization factor {scale:e} of output channel {channel} is outside what the exact f64 rounding handles")]
    ExactScale { layer: String, channel: usize, scale: f64 },
    #[error("the calibration ranges were collected for a different graph ({found} tensors for {expected} layers)")]
    RangeCount { found: usize, expected: usize },
}

/// A computing float layer's geometry, weights, biases and activation, as the int8 layer needs them.
pub(crate) struct FloatLayer<'g> {
    pub kind: QKind,
    pub weight: &'g [f32],
    pub bias: &'g [f32],
    pub activation: Activation,
}

/// The computing layer behind `op` (`None` for Flatten, which disappears in int8).
pub(crate) fn float_layer(op: &Op) -> Option<FloatLayer<'_>> {
    match op {
        Op::Conv1d(c) => Some(FloatLayer {
            kind: QKind::Conv1d {
                in_len: c.in_len,
                in_channels: c.in_channels,
                out_channels: c.out_channels,
                kernel: c.kernel,
                stride: c.stride,
                dilation: c.dilation,
            },
            weight: &c.weight,
            bias: &c.bias,
            activation: c.activation,
        }),
        Op::Dense(d) => Some(FloatLayer {
            kind: QKind::Dense { in_features: d.in_features, out_features: d.out_features },
            weight: &d.weight,
            bias: &d.bias,
            activation: d.activation,
        }),
        Op::Flatten { .. } => None,
    }
}

/// Tanh is only quantizable as the last layer's activation (applied after dequantizing); returns
/// whether this layer's activation is that output tanh.
pub(crate) fn check_activation(layer: &str, activation: Activation, is_last: bool) -> Result<bool, QuantizeError> {
    match activation {
        Activation::Tanh if is_last => Ok(true),
        Activation::Tanh => Err(QuantizeError::Activation { layer: layer.to_string(), activation: "tanh" }),
        Activation::Relu | Activation::Identity => Ok(false),
    }
}

/// Quantizes a validated float graph with the activation ranges from calibration.
pub fn quantize(graph: &Graph, ranges: &Ranges) -> Result<QGraph, QuantizeError> {
    let computing: Vec<_> = graph.nodes.iter().filter(|n| !matches!(n.op, Op::Flatten { .. })).collect();
    if ranges.layers.len() != computing.len() {
        return Err(QuantizeError::RangeCount { found: ranges.layers.len(), expected: computing.len() });
    }
    let input = QuantParams::from_range(ranges.input.0, ranges.input.1);
    let mut current = input;
    let mut layers = Vec::with_capacity(computing.len());
    let last = computing.len().saturating_sub(1);
    let mut output_activation = Activation::Identity;
    for (index, (node, &(lo, hi))) in computing.iter().zip(&ranges.layers).enumerate() {
        let Some(FloatLayer { kind, weight, bias, activation }) = float_layer(&node.op) else { continue };
        if check_activation(&node.name, activation, index == last)? {
            output_activation = Activation::Tanh;
        }
        let output = QuantParams::from_range(lo, hi);
        let layer = quantize_layer(&node.name, kind, weight, bias, activation, current, output)?;
        current = output;
        layers.push(layer);
    }
    Ok(QGraph {
        source: graph.source.clone(),
        metadata: graph.metadata.clone(),
        input_shape: graph.input,
        input,
        layers,
        output_activation,
        scales: ScaleOrigin::Calibrated(ranges.summary.clone()),
        activation_output: None,
        tables: OutputTables::default(),
        params: graph.params(),
        macs: graph.macs(),
    }
    .with_output_tables())
}

fn quantize_layer(
    name: &str,
    kind: QKind,
    weight: &[f32],
    bias: &[f32],
    activation: Activation,
    input: QuantParams,
    output: QuantParams,
) -> Result<QLayer, QuantizeError> {
    let row_len = kind.row_len();
    let channels = kind.out_channels();
    let mut q_weight = Vec::with_capacity(weight.len());
    let mut weight_scale = Vec::with_capacity(channels);
    let mut q_bias = Vec::with_capacity(channels);
    for c in 0..channels {
        let row = &weight[c * row_len..(c + 1) * row_len];
        let max_abs = row.iter().fold(0.0f32, |m, w| m.max(w.abs()));
        // An all-zero channel: any scale represents it; 1 keeps the multiplier finite.
        let s_w = if max_abs > 0.0 { max_abs / WEIGHT_MAX as f32 } else { 1.0 };
        q_weight.extend(row.iter().map(|w| ((w / s_w).round() as i32).clamp(-WEIGHT_MAX, WEIGHT_MAX) as i8));
        let bias_scale = input.scale as f64 * s_w as f64;
        let b = (bias[c] as f64 / bias_scale).round();
        // NaN fails this test too.
        if b.is_nan() || b.abs() >= i32::MAX as f64 / 2.0 {
            return Err(QuantizeError::BiasOverflow { layer: name.to_string(), channel: c, value: bias[c] as f64, scale: bias_scale });
        }
        q_bias.push(b as i64);
        weight_scale.push(s_w);
    }
    assemble(name, kind, q_weight, weight_scale, &q_bias, activation, input, output, Requantization::Gemmlowp)
}

/// A layer from its int8 weights, weight scales and int32 biases (at `s_in s_w[c]`): folds the input
/// zero point into the bias, derives the requantization and the clamp.
#[allow(clippy::too_many_arguments)]
pub(crate) fn assemble(
    name: &str,
    kind: QKind,
    weight: Vec<i8>,
    weight_scale: Vec<f32>,
    bias: &[i64],
    activation: Activation,
    input: QuantParams,
    output: QuantParams,
    requantization: Requantization,
) -> Result<QLayer, QuantizeError> {
    let row_len = kind.row_len();
    let mut folded_bias = Vec::with_capacity(bias.len());
    let mut requant = Vec::with_capacity(bias.len());
    for (c, (&b, &s_w)) in bias.iter().zip(&weight_scale).enumerate() {
        let zero_point_term = input.zero_point as i64 * weight[c * row_len..(c + 1) * row_len].iter().map(|&w| w as i64).sum::<i64>();
        let folded = b - zero_point_term;
        let bias_scale = input.scale as f64 * s_w as f64;
        let Ok(folded) = i32::try_from(folded) else {
            return Err(QuantizeError::BiasOverflow { layer: name.to_string(), channel: c, value: b as f64 * bias_scale, scale: bias_scale });
        };
        folded_bias.push(folded);
        requant.push(QuantizedMultiplier::from_real(bias_scale / output.scale as f64));
    }
    let lo = match activation {
        Activation::Relu => output.zero_point.max(ACTIVATION_MIN),
        _ => ACTIVATION_MIN,
    };
    let mut exact_scale = Vec::new();
    if requantization == Requantization::RoundedDouble {
        for (c, &s_w) in weight_scale.iter().enumerate() {
            let scale = input.scale as f64 * s_w as f64 / output.scale as f64;
            exact_scale.push(ExactScale::from_f64(scale).ok_or_else(|| QuantizeError::ExactScale { layer: name.to_string(), channel: c, scale })?);
        }
    }
    Ok(QLayer {
        name: name.to_string(),
        kind,
        weight,
        weight_scale,
        bias: folded_bias,
        requant,
        requantization,
        exact_scale,
        input,
        output,
        clamp: (lo as i8, ACTIVATION_MAX as i8),
        activation,
    })
}

pub use calibrate::calibrate;
pub use calibrate::Method as CalibrationMethod;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn asymmetric_params_follow_the_tflite_rule() {
        // [0, 10] m: scale 10/255, zero point -128 (0.0 is the lowest code).
        let p = QuantParams::from_range(0.0, 10.0);
        assert!((p.scale - 10.0 / 255.0).abs() < 1e-9);
        assert_eq!(p.zero_point, -128);
        assert_eq!(p.quantize(0.0), -128);
        assert_eq!(p.quantize(10.0), 127);
        assert_eq!(p.quantize(20.0), 127, "clamped");
        assert_eq!(p.quantize(f32::NAN), -128, "NaN is the value 0");
        // [-1, 3]: scale 4/255, zero point round(-128 + 63.75) = -64.
        let p = QuantParams::from_range(-1.0, 3.0);
        assert_eq!(p.zero_point, -64);
        // A range that excludes 0 is widened: [2, 5] behaves as [0, 5].
        assert_eq!(QuantParams::from_range(2.0, 5.0), QuantParams::from_range(0.0, 5.0));
        // Constant zero: the documented fallback.
        assert_eq!(QuantParams::from_range(0.0, 0.0), QuantParams { scale: 1.0, zero_point: 0 });
    }
}

/// Which calibration method to use.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Choice {
    /// Calibrate with every method in [`CANDIDATES`] and keep the one whose int8 outputs are
    /// closest to the float model's on the calibration scans (the default).
    Best,
    Fixed(calibrate::Method),
}

/// The methods [`Choice::Best`] compares.
pub const CANDIDATES: [calibrate::Method; 2] = [calibrate::Method::MinMax, calibrate::Method::Percentile(calibrate::Method::DEFAULT_PERCENTILE)];

/// How one calibration method did: int8 (reference interpreter) vs the float IR on the
/// calibration scans, in model output units.
#[derive(Debug, Clone, PartialEq)]
pub struct Candidate {
    pub method: calibrate::Method,
    pub mean_abs_error: f64,
    pub max_abs_error: f64,
}

/// A quantized graph and how its calibration was chosen.
#[derive(Debug, Clone, PartialEq)]
pub struct Quantized {
    pub graph: QGraph,
    /// Every method tried, the chosen one first.
    pub candidates: Vec<Candidate>,
}

/// Calibration or quantization failed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum Int8Error {
    #[error(transparent)]
    Calibration(#[from] calibrate::CalibrationError),
    #[error(transparent)]
    Quantize(#[from] QuantizeError),
}

/// Calibrates `graph` on `scans` and quantizes it, choosing the method as `choice` says.
/// `progress(done, total)` is called as scans are processed (calibration and scoring).
pub fn calibrate_and_quantize(
    graph: &Graph,
    scans: &[Vec<f32>],
    choice: Choice,
    source: &str,
    progress: &mut dyn FnMut(usize, usize),
) -> Result<Quantized, Int8Error> {
    let methods: Vec<calibrate::Method> = match choice {
        Choice::Best => CANDIDATES.to_vec(),
        Choice::Fixed(method) => vec![method],
    };
    // Per method: calibration, bias correction and (when choosing) scoring, one pass over the scans each.
    let total = scans.len() * methods.len() * if methods.len() > 1 { 3 } else { 2 };
    let mut done = 0;
    let float: Vec<Vec<f32>> = if methods.len() > 1 { scans.iter().map(|s| crate::ir::evaluate(graph, s)).collect() } else { Vec::new() };
    let mut results = Vec::new();
    for method in methods.iter().copied() {
        let ranges = calibrate::calibrate(graph, scans, method, source, &mut |_| {
            done += 1;
            progress(done, total);
        })?;
        let mut q = quantize(graph, &ranges)?;
        let before = done;
        bias_correction::correct(&mut q, graph, scans, &mut |step, steps| progress(before + step * scans.len() / steps.max(1), total));
        done = before + scans.len();
        if let ScaleOrigin::Calibrated(summary) = &mut q.scales {
            summary.bias_corrected = true;
        }
        let (mut sum, mut max, mut count) = (0.0f64, 0.0f64, 0usize);
        if methods.len() > 1 {
            for (scan, want) in scans.iter().zip(&float) {
                for (got, want) in reference::run(&q, scan).iter().zip(want) {
                    let err = (*got as f64 - *want as f64).abs();
                    sum += err;
                    max = max.max(err);
                    count += 1;
                }
                done += 1;
                progress(done, total);
            }
        }
        let candidate = Candidate { method, mean_abs_error: if count > 0 { sum / count as f64 } else { f64::NAN }, max_abs_error: max };
        results.push((q, candidate));
    }
    // Lowest mean error first (a single fixed method has NaN and stays alone).
    results.sort_by(|a, b| a.1.mean_abs_error.total_cmp(&b.1.mean_abs_error));
    let candidates = results.iter().map(|(_, c)| c.clone()).collect();
    let graph = results.into_iter().next().map(|(q, _)| q).ok_or(Int8Error::Calibration(calibrate::CalibrationError::Empty))?;
    Ok(Quantized { graph, candidates })
}
