//! The report of a memory plan, fp32 or int8: per-layer op, shapes, parameters, MACs, flash and
//! RAM, the totals and (int8) how the model was quantized. One type, printed once as a terminal
//! table or written as JSON.

use std::fmt;

use serde::Serialize;

use crate::ir::Op;
use crate::plan::{ArenaPlan, Location, PingPongPlan, Plan};
use crate::quantize::{Candidate, QKind, QLayer, ScaleOrigin};

/// Bytes of one fp32 value.
const F32_BYTES: usize = 4;

/// One row of the report.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LayerReport {
    /// ONNX node the layer came from.
    pub onnx_node: String,
    /// e.g. `Conv1d k10 s4 relu`.
    pub op: String,
    pub input: String,
    pub output: String,
    pub params: usize,
    pub macs: usize,
    /// Bytes of the layer's constants in flash: weights, biases and (int8) requantization constants.
    pub flash_bytes: usize,
    /// Bytes of RAM the layer's output occupies (0 for Flatten, which moves nothing).
    pub output_ram_bytes: usize,
    /// int8 only: the output quantization and where the layer reads and writes in the arena.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub int8: Option<Int8Layer>,
}

/// The int8 facts of one layer.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Int8Layer {
    pub output_scale: f32,
    pub output_zero_point: i32,
    /// Arena byte ranges `[start, end)`.
    pub reads: [usize; 2],
    pub writes: [usize; 2],
    /// The output overwrites the input row by row.
    pub in_place: bool,
    /// How the int32 accumulator is scaled (see [`Requantization::describe`]).
    pub requantization: &'static str,
}

/// How an int8 model was quantized.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct QuantizationReport {
    /// Where the scales came from (calibration method and scans, or the QDQ file's own).
    pub scales: String,
    pub input_scale: f32,
    pub input_zero_point: i32,
    /// Quantization of the last layer's int8 output (before the output activation).
    pub output_scale: f32,
    pub output_zero_point: i32,
    /// What `predict` applies to the int8 outputs.
    pub output_stage: String,
    /// Bytes of the one-row stack buffer a convolution uses.
    pub row_buffer_bytes: usize,
    /// Calibration methods tried (int8 vs float on the calibration scans), the chosen one first;
    /// empty for a pre-quantized model or a fixed method.
    pub candidates: Vec<CandidateReport>,
}

/// How one calibration method did, in model output units.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CandidateReport {
    pub method: String,
    pub mean_abs_error: f64,
    pub max_abs_error: f64,
}

/// Totals and memory of a compiled model.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Report {
    pub model: String,
    pub sha256: String,
    /// `fp32` or `int8`.
    pub precision: &'static str,
    pub input_len: usize,
    pub input_channels: usize,
    pub output_len: usize,
    pub layers: Vec<LayerReport>,
    pub params: usize,
    pub macs: usize,
    /// Bytes of weights, biases and requantization constants (flash).
    pub weight_bytes: usize,
    /// Bytes of the caller's `Scratch` (RAM): the two fp32 buffers, or the int8 arena.
    pub scratch_bytes: usize,
    /// Bytes of the f32 scan `predict` takes and of the f32 outputs it returns.
    pub input_bytes: usize,
    pub output_bytes: usize,
    /// int8 only.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub quantization: Option<QuantizationReport>,
}

fn op_label(op: &Op) -> String {
    match op {
        Op::Conv1d(conv) => conv_label(conv.kernel, conv.stride, conv.dilation, conv.activation.name()),
        Op::Flatten { .. } => "Flatten".to_string(),
        Op::Dense(dense) => format!("Dense {}", dense.activation.name()),
    }
}

fn conv_label(kernel: usize, stride: usize, dilation: usize, activation: &str) -> String {
    let dilation = if dilation == 1 { String::new() } else { format!(" d{dilation}") };
    format!("Conv1d k{kernel} s{stride}{dilation} {activation}")
}

impl Report {
    /// The report of `plan`; `candidates` are the calibration methods tried (int8), if any.
    pub fn new(plan: &Plan, candidates: &[Candidate]) -> Report {
        match plan {
            Plan::Fp32(plan) => Report::fp32(plan),
            Plan::Int8(plan) => Report::int8(plan, candidates),
        }
    }

    fn fp32(plan: &PingPongPlan) -> Report {
        let graph = &plan.graph;
        let layers = graph
            .nodes
            .iter()
            .zip(&plan.steps)
            .map(|(node, step)| LayerReport {
                onnx_node: node.name.clone(),
                op: op_label(&node.op),
                input: node.input.to_string(),
                output: node.output().to_string(),
                params: node.op.params(),
                macs: node.op.macs(),
                flash_bytes: node.op.params() * F32_BYTES,
                output_ram_bytes: if step.writes == step.reads && step.writes != Location::Output { 0 } else { node.output().elements() * F32_BYTES },
                int8: None,
            })
            .collect();
        let (input_len, input_channels) = graph.input.positions_and_channels();
        let output_len = graph.output().elements();
        let params = graph.params();
        Report {
            model: graph.source.file_name.clone(),
            sha256: graph.source.sha256.clone(),
            precision: "fp32",
            input_len,
            input_channels,
            output_len,
            layers,
            params,
            macs: graph.macs(),
            weight_bytes: params * F32_BYTES,
            scratch_bytes: plan.declared_scratch_elements().iter().map(|n| n * F32_BYTES).sum(),
            input_bytes: input_len * input_channels * F32_BYTES,
            output_bytes: output_len * F32_BYTES,
            quantization: None,
        }
    }

    fn int8(plan: &ArenaPlan, candidates: &[Candidate]) -> Report {
        let graph = &plan.graph;
        let layers = plan
            .steps
            .iter()
            .map(|step| {
                let layer = &graph.layers[step.layer];
                let (op, input, output) = int8_shapes(layer);
                LayerReport {
                    onnx_node: layer.name.clone(),
                    op,
                    input,
                    output,
                    params: layer.weight.len() + layer.bias.len(),
                    macs: layer.kind.macs(),
                    flash_bytes: layer.flash_bytes(),
                    output_ram_bytes: step.writes.len,
                    int8: Some(Int8Layer {
                        output_scale: layer.output.scale,
                        output_zero_point: layer.output.zero_point,
                        reads: [step.reads.offset, step.reads.end()],
                        writes: [step.writes.offset, step.writes.end()],
                        in_place: step.in_place,
                        requantization: layer.requantization.describe(),
                    }),
                }
            })
            .collect();
        let (input_len, input_channels) = graph.input_shape.positions_and_channels();
        let output = graph.output_params();
        let output_stage = match graph.activation_output {
            Some(q) => format!(
                "{} as an int8 table (output scale {:e}, zero point {}), dequantized",
                graph.output_activation.name(),
                q.scale,
                q.zero_point
            ),
            None => format!("dequantized, then {} in f32", graph.output_activation.name()),
        };
        let scales = match &graph.scales {
            ScaleOrigin::Calibrated(c) => format!("calibrated with {} on {} {}", c.describe_method(), c.scans, c.source),
            origin => origin.describe(),
        };
        Report {
            model: graph.source.file_name.clone(),
            sha256: graph.source.sha256.clone(),
            precision: "int8",
            input_len,
            input_channels,
            output_len: graph.output_len(),
            layers,
            params: graph.params,
            macs: graph.macs,
            weight_bytes: graph.weight_bytes(),
            scratch_bytes: plan.arena_bytes,
            input_bytes: graph.input_len() * F32_BYTES,
            output_bytes: graph.output_len() * F32_BYTES,
            quantization: Some(QuantizationReport {
                scales,
                input_scale: graph.input.scale,
                input_zero_point: graph.input.zero_point,
                output_scale: output.scale,
                output_zero_point: output.zero_point,
                output_stage,
                row_buffer_bytes: plan.row_buffer_bytes(),
                candidates: if candidates.len() > 1 {
                    candidates
                        .iter()
                        .map(|c| CandidateReport { method: c.method.name(), mean_abs_error: c.mean_abs_error, max_abs_error: c.max_abs_error })
                        .collect()
                } else {
                    Vec::new()
                },
            }),
        }
    }

    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).expect("invariant: the report has only strings and numbers")
    }
}

/// Op label, input and output shape of an int8 layer.
fn int8_shapes(layer: &QLayer) -> (String, String, String) {
    let activation = layer.activation.name();
    match layer.kind {
        QKind::Conv1d { in_len, in_channels, out_channels, kernel, stride, dilation } => (
            conv_label(kernel, stride, dilation, activation),
            format!("{in_len}x{in_channels}"),
            format!("{}x{out_channels}", layer.kind.out_len()),
        ),
        QKind::Dense { in_features, out_features } => (format!("Dense {activation}"), in_features.to_string(), out_features.to_string()),
    }
}

/// `1546960` -> `1,546,960`.
pub fn thousands(n: usize) -> String {
    let digits = n.to_string();
    let mut out = String::new();
    for (i, c) in digits.chars().enumerate() {
        if i > 0 && (digits.len() - i).is_multiple_of(3) {
            out.push(',');
        }
        out.push(c);
    }
    out
}

impl fmt::Display for Report {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(f, "{} (sha256 {}), {}", self.model, &self.sha256[..self.sha256.len().min(12)], self.precision)?;
        if let Some(q) = &self.quantization {
            writeln!(f, "  int8 (TFLite scheme): {}", q.scales)?;
            for (i, c) in q.candidates.iter().enumerate() {
                writeln!(
                    f,
                    "  {} {:<18} int8 vs float on the calibration scans: mean |diff| {:.2e}, max {:.2e} (model output units)",
                    if i == 0 { "chosen: " } else { "        " },
                    c.method,
                    c.mean_abs_error,
                    c.max_abs_error
                )?;
            }
            writeln!(
                f,
                "  input: scale {:e}, zero point {}; output: scale {:e}, zero point {}, then {}",
                q.input_scale, q.input_zero_point, q.output_scale, q.output_zero_point, q.output_stage
            )?;
        }
        let int8 = self.quantization.is_some();
        let rows: Vec<Vec<String>> = self
            .layers
            .iter()
            .map(|l| {
                let mut row = vec![l.op.clone(), l.input.clone(), l.output.clone(), thousands(l.params), thousands(l.macs), thousands(l.flash_bytes), thousands(l.output_ram_bytes)];
                if let Some(q) = &l.int8 {
                    row.push(format!("{:.3e}", q.output_scale));
                    row.push(q.output_zero_point.to_string());
                    row.push(format!("{}..{} -> {}..{}{}", q.reads[0], q.reads[1], q.writes[0], q.writes[1], if q.in_place { " in place" } else { "" }));
                }
                row.push(l.onnx_node.clone());
                row
            })
            .collect();
        let mut header: Vec<String> = ["op", "input", "output", "params", "MACs", "flash B", "RAM B"].map(String::from).to_vec();
        if int8 {
            header.extend(["out scale", "zp", "arena"].map(String::from));
        }
        header.push("ONNX node".to_string());
        let mut widths: Vec<usize> = header.iter().map(String::len).collect();
        for row in &rows {
            for (w, cell) in widths.iter_mut().zip(row) {
                *w = (*w).max(cell.len());
            }
        }
        let line = |f: &mut fmt::Formatter<'_>, row: &[String]| {
            let last = row.len() - 1;
            let cells: Vec<String> = row
                .iter()
                .zip(&widths)
                .enumerate()
                .map(|(i, (cell, &w))| match i {
                    0 => format!("{cell:<w$}"),
                    i if i == last => cell.clone(),
                    _ => format!("{cell:>w$}"),
                })
                .collect();
            writeln!(f, "  {}", cells.join("  "))
        };
        line(f, &header)?;
        for row in &rows {
            line(f, row)?;
        }
        writeln!(f, "  total: {} params, {} MACs", thousands(self.params), thousands(self.macs))?;
        let stack = self.quantization.as_ref().map_or(String::new(), |q| format!(" (+ a {} B row buffer on the stack)", thousands(q.row_buffer_bytes)));
        write!(
            f,
            "  memory: {} B weights (flash), {} B {}{} + {} B input + {} B output (RAM)",
            thousands(self.weight_bytes),
            thousands(self.scratch_bytes),
            if int8 { "arena" } else { "scratch" },
            stack,
            thousands(self.input_bytes),
            thousands(self.output_bytes)
        )
    }
}

#[cfg(test)]
mod tests {
    use super::thousands;

    #[test]
    fn thousands_groups_digits() {
        assert_eq!(thousands(0), "0");
        assert_eq!(thousands(999), "999");
        assert_eq!(thousands(1000), "1,000");
        assert_eq!(thousands(1546960), "1,546,960");
    }
}
