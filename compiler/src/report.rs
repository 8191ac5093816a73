//! The per-layer report: op, shapes, parameters and MACs, in a terminal table and as JSON.

use std::fmt;

use serde::Serialize;

use crate::ir::Op;
use crate::plan::Plan;

/// Bytes of one fp32 value.
const F32_BYTES: usize = 4;

/// One row of the report.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct LayerReport {
    /// ONNX node the layer came from.
    pub onnx_node: String,
    /// e.g. `Conv1d k10 s4 relu`.
    pub op: String,
    pub input: String,
    pub output: String,
    pub params: usize,
    pub macs: usize,
}

/// Totals and memory of a compiled model.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct Report {
    pub model: String,
    pub sha256: String,
    pub precision: &'static str,
    pub input_len: usize,
    pub input_channels: usize,
    pub output_len: usize,
    pub layers: Vec<LayerReport>,
    pub params: usize,
    pub macs: usize,
    /// Bytes of weights and biases (flash).
    pub weight_bytes: usize,
    /// Bytes of the scratch arena (RAM).
    pub scratch_bytes: usize,
    pub input_bytes: usize,
    pub output_bytes: usize,
}

fn op_label(op: &Op) -> String {
    match op {
        Op::Conv1d(conv) => {
            let dilation = if conv.dilation == 1 { String::new() } else { format!(" d{}", conv.dilation) };
            format!("Conv1d k{} s{}{} {}", conv.kernel, conv.stride, dilation, conv.activation.name())
        }
        Op::Flatten { .. } => "Flatten".to_string(),
        Op::Dense(dense) => format!("Dense {}", dense.activation.name()),
    }
}

impl Report {
    pub fn new(plan: &Plan) -> Report {
        let graph = &plan.graph;
        let layers = graph
            .nodes
            .iter()
            .map(|node| LayerReport {
                onnx_node: node.name.clone(),
                op: op_label(&node.op),
                input: node.input.to_string(),
                output: node.output().to_string(),
                params: node.op.params(),
                macs: node.op.macs(),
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
        }
    }

    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).expect("invariant: the report has only strings and integers")
    }
}

/// `1546960` -> `1,546,960`.
pub fn thousands(n: usize) -> String {
    let digits = n.to_string();
    let mut out = String::new();
    for (i, c) in digits.chars().enumerate() {
        if i > 0 && (digits.len() - i) % 3 == 0 {
            out.push(',');
        }
        out.push(c);
    }
    out
}

impl fmt::Display for Report {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(f, "{} (sha256 {}), {}", self.model, &self.sha256[..self.sha256.len().min(12)], self.precision)?;
        let rows: Vec<[String; 6]> = self
            .layers
            .iter()
            .map(|l| [l.op.clone(), l.input.clone(), l.output.clone(), thousands(l.params), thousands(l.macs), l.onnx_node.clone()])
            .collect();
        let header = ["op", "input", "output", "params", "MACs", "ONNX node"].map(String::from);
        let mut widths = header.clone().map(|h| h.len());
        for row in &rows {
            for (w, cell) in widths.iter_mut().zip(row) {
                *w = (*w).max(cell.len());
            }
        }
        let line = |f: &mut fmt::Formatter<'_>, row: &[String; 6]| {
            writeln!(
                f,
                "  {:<w0$}  {:>w1$}  {:>w2$}  {:>w3$}  {:>w4$}  {}",
                row[0],
                row[1],
                row[2],
                row[3],
                row[4],
                row[5],
                w0 = widths[0],
                w1 = widths[1],
                w2 = widths[2],
                w3 = widths[3],
                w4 = widths[4]
            )
        };
        line(f, &header)?;
        for row in &rows {
            line(f, row)?;
        }
        writeln!(f, "  total: {} params, {} MACs", thousands(self.params), thousands(self.macs))?;
        write!(
            f,
            "  memory: {} B weights (flash), {} B scratch + {} B input + {} B output (RAM)",
            thousands(self.weight_bytes),
            thousands(self.scratch_bytes),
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

/// The int8 part of the report: calibration choice, memory, per-layer quantization.
pub fn int8_summary(plan: &crate::arena::ArenaPlan, candidates: &[crate::quantize::Candidate]) -> String {
    use std::fmt::Write as _;
    let graph = &plan.graph;
    let mut out = String::new();
    let _ = match &graph.scales {
        crate::quantize::ScaleOrigin::Calibrated(c) => writeln!(out, "int8 (TFLite scheme): calibrated with {} on {} {}", c.describe_method(), c.scans, c.source),
        origin => writeln!(out, "int8 (TFLite scheme): {}", origin.describe()),
    };
    let rounded: Vec<usize> =
        graph.layers.iter().enumerate().filter(|(_, l)| l.requantization != crate::quantize::Requantization::Gemmlowp).map(|(i, _)| i + 1).collect();
    if !rounded.is_empty() {
        let _ = writeln!(
            out,
            "  layers {:?} requantized as {}, the others gemmlowp",
            rounded,
            crate::quantize::Requantization::RoundedDouble.describe()
        );
    }
    if candidates.len() > 1 {
        for (i, c) in candidates.iter().enumerate() {
            let _ = writeln!(
                out,
                "  {} {:<18} int8 vs float on the calibration scans: mean |diff| {:.2e}, max {:.2e} (model output units)",
                if i == 0 { "chosen: " } else { "        " },
                c.method.name(),
                c.mean_abs_error,
                c.max_abs_error
            );
        }
    }
    let _ = writeln!(
        out,
        "  input: scale {:e}, zero point {}; output: scale {:e}, zero point {}, then {}",
        graph.input.scale,
        graph.input.zero_point,
        graph.output_params().scale,
        graph.output_params().zero_point,
        graph.output_activation.name()
    );
    let _ = writeln!(
        out,
        "  RAM: arena {} B (+ a {} B row buffer on the stack); flash: {} B of weights, biases, multipliers and shifts, plus code",
        plan.arena_bytes,
        plan.row_buffer_bytes(),
        graph.weight_bytes()
    );
    for step in &plan.steps {
        let layer = &graph.layers[step.layer];
        let _ = writeln!(
            out,
            "  {:<28} out scale {:.3e} zp {:>4}  arena {:>5}..{:<5} -> {:>5}..{:<5}{}",
            layer.name,
            layer.output.scale,
            layer.output.zero_point,
            step.reads.offset,
            step.reads.end(),
            step.writes.offset,
            step.writes.end(),
            if step.in_place { " in place" } else { "" }
        );
    }
    out.trim_end().to_string()
}
