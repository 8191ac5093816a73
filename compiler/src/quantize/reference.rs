//! The reference int8 interpreter: the integer semantics of a [`QGraph`] in the plainest loops,
//! written independently of the code generator. The generated module must agree with it bit for
//! bit on every scan.

use super::{QGraph, QKind, QLayer, Requantization};

/// Quantizes a float model input with the graph's input parameters.
pub fn quantize_input(graph: &QGraph, input: &[f32]) -> Vec<i8> {
    input.iter().map(|&x| graph.input.quantize(x)).collect()
}

/// Runs every layer on an already-quantized input; returns the int8 output of the last layer
/// (before the final activation).
pub fn run_quantized(graph: &QGraph, input: &[i8]) -> Vec<i8> {
    let mut x = input.to_vec();
    for layer in &graph.layers {
        x = run_layer(layer, &x);
    }
    x
}

/// Float in, float out: quantize, run, dequantize and apply the final activation.
pub fn run(graph: &QGraph, input: &[f32]) -> Vec<f32> {
    graph.finish(&run_quantized(graph, &quantize_input(graph, input)))
}

/// Outputs of every layer (for diagnosing disagreements layer by layer).
pub fn run_layers(graph: &QGraph, input: &[i8]) -> Vec<Vec<i8>> {
    let mut outputs = Vec::with_capacity(graph.layers.len());
    let mut x = input.to_vec();
    for layer in &graph.layers {
        x = run_layer(layer, &x);
        outputs.push(x.clone());
    }
    outputs
}

/// The int8 output of the final activation for int8 outputs, when the graph defines one (see
/// [`QGraph::activation_table`]).
pub fn activation_output(graph: &QGraph, raw: &[i8]) -> Option<Vec<i8>> {
    let table = graph.activation_table()?;
    Some(raw.iter().map(|&q| table[(q as i32 + 128) as usize]).collect())
}

fn requantize(layer: &QLayer, channel: usize, acc: i32) -> i8 {
    let scaled = match layer.requantization {
        Requantization::Gemmlowp => layer.requant[channel].apply(acc) as i64,
        // Plain f64, as LiteRT computes it (the generated code does this in integers).
        Requantization::RoundedDouble => (acc as f64 * layer.effective_scale(channel)).round() as i64,
    };
    (scaled + layer.output.zero_point as i64).clamp(layer.clamp.0 as i64, layer.clamp.1 as i64) as i8
}

/// One layer on its int8 input.
pub fn run_layer(layer: &QLayer, x: &[i8]) -> Vec<i8> {
    let channels = layer.kind.out_channels();
    accumulators(layer, x).iter().enumerate().map(|(i, &acc)| requantize(layer, i % channels, acc)).collect()
}

/// The int32 accumulators `bias[c] + sum(x * w)` of one layer, `[position][channel]`.
pub fn accumulators(layer: &QLayer, x: &[i8]) -> Vec<i32> {
    let row_len = layer.kind.row_len();
    match layer.kind {
        QKind::Conv1d { in_channels, out_channels, kernel, stride, dilation, .. } => {
            let out_len = layer.kind.out_len();
            let mut y = vec![0i32; out_len * out_channels];
            for t in 0..out_len {
                for c in 0..out_channels {
                    let mut acc = layer.bias[c];
                    for k in 0..kernel {
                        let position = t * stride + k * dilation;
                        for i in 0..in_channels {
                            let w = layer.weight[c * row_len + k * in_channels + i] as i32;
                            acc += x[position * in_channels + i] as i32 * w;
                        }
                    }
                    y[t * out_channels + c] = acc;
                }
            }
            y
        }
        QKind::Dense { in_features, out_features } => (0..out_features)
            .map(|o| {
                let row = &layer.weight[o * row_len..o * row_len + in_features];
                layer.bias[o] + x[..in_features].iter().zip(row).map(|(&x, &w)| x as i32 * w as i32).sum::<i32>()
            })
            .collect(),
    }
}
