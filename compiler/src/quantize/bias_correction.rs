//! Bias correction: the int8 model's systematic error, measured on the calibration scans and
//! folded back into the int32 biases, one layer at a time.
//!
//! Rounding weights to int8 shifts each output channel's mean: `E[x_q * w_q]` is not `E[x * w]`.
//! For every computing layer in order, the mean over all calibration scans and positions of
//! `s_in s_w[c] * acc[c]` (the integer accumulator, on the int8 activations the already corrected
//! layers before it produce) minus the float model's pre-activation is subtracted from `bias[c]`,
//! rounded to the bias's integer step. Only the int32 biases change, so the TFLite int8 scheme, the
//! kernels and the reference semantics stay exactly the same (the technique of Nagel et al.,
//! "Data-Free Quantization Through Weight Equalization and Bias Correction", 2019, here with the
//! empirical means of the calibration data).

use super::{reference, QGraph};
use crate::ir::{self, Graph, Op};

/// Corrects `q`'s biases in place on `scans` (model inputs). `progress(done, total)` counts
/// layer-scan steps.
pub fn correct(q: &mut QGraph, graph: &Graph, scans: &[Vec<f32>], progress: &mut dyn FnMut(usize, usize)) {
    if scans.is_empty() {
        return;
    }
    let computing: Vec<&ir::Node> = graph.nodes.iter().filter(|n| !matches!(n.op, Op::Flatten { .. })).collect();
    debug_assert_eq!(computing.len(), q.layers.len(), "invariant: quantize keeps one layer per computing node");
    // Per scan: the float activations (the float model's own) and the int8 activations (the
    // corrected int8 model's) entering the current layer.
    let mut float: Vec<Vec<f32>> = scans.to_vec();
    let mut int8: Vec<Vec<i8>> = scans.iter().map(|s| reference::quantize_input(q, s)).collect();
    let total = computing.len() * scans.len();
    for (index, node) in computing.iter().enumerate() {
        let channels = q.layers[index].kind.out_channels();
        let mut error = vec![0.0f64; channels];
        let mut count = 0usize;
        let mut pre_float = Vec::with_capacity(scans.len());
        for (scan, (x_float, x_int8)) in float.iter().zip(&int8).enumerate() {
            let layer = &q.layers[index];
            let want = ir::preactivation(&node.op, x_float);
            let got = reference::accumulators(layer, x_int8);
            for (i, (&acc, &w)) in got.iter().zip(&want).enumerate() {
                let c = i % channels;
                error[c] += acc as f64 * layer.input.scale as f64 * layer.weight_scale[c] as f64 - w as f64;
            }
            count += got.len() / channels;
            pre_float.push(want);
            progress(index * scans.len() + scan + 1, total);
        }
        let layer = &mut q.layers[index];
        for (c, e) in error.iter().enumerate() {
            let step = layer.input.scale as f64 * layer.weight_scale[c] as f64;
            let shift = (e / count as f64 / step).round();
            layer.bias[c] = (layer.bias[c] as f64 - shift).clamp(i32::MIN as f64 / 2.0, i32::MAX as f64 / 2.0) as i32;
        }
        let activation = node.op.activation();
        for ((x_float, x_int8), pre) in float.iter_mut().zip(int8.iter_mut()).zip(pre_float) {
            *x_float = pre.into_iter().map(|v| activation.apply(v)).collect();
            *x_int8 = reference::run_layer(layer, x_int8);
        }
    }
}
