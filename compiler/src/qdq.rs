//! Independent check of the int8 model: export a [`QGraph`] as a QDQ ONNX model (int8 weights and
//! int32 biases with per-channel DequantizeLinear, QuantizeLinear / DequantizeLinear around every
//! activation, float Conv / Gemm / Relu between them, the layout onnxruntime's `quantize_static`
//! writes) and run it in tract.
//!
//! tract computes each layer in float and rounds at every QuantizeLinear half to even (the ONNX
//! rule), where our integer kernels round `acc * M` with gemmlowp's rule. So the two agree to
//! about one int8 step, not bit for bit; [`QdqAgreement`] counts how many outputs are identical.

use std::path::Path;

use prost::Message;
use tract_onnx::pb;
use tract_onnx::prelude::*;

use crate::quantize::{QGraph, QKind};

/// ONNX opset of the exported file (per-axis QuantizeLinear / DequantizeLinear need 13).
pub const OPSET: i64 = 13;
/// ONNX IR version matching opset 13.
const IR_VERSION: i64 = 7;

/// Errors of the QDQ export and its run in tract.
#[derive(Debug, thiserror::Error)]
pub enum QdqError {
    #[error("cannot write {path}: {source}")]
    Write { path: String, source: std::io::Error },
    #[error("tract cannot load the QDQ model: {0}")]
    Load(String),
    #[error("tract failed on scan {index} of the QDQ model: {reason}")]
    Run { index: usize, reason: String },
}

struct Builder {
    nodes: Vec<pb::NodeProto>,
    initializers: Vec<pb::TensorProto>,
}

fn attr_int(name: &str, value: i64) -> pb::AttributeProto {
    pb::AttributeProto { name: name.into(), r#type: pb::attribute_proto::AttributeType::Int as i32, i: value, ..Default::default() }
}

fn attr_ints(name: &str, values: &[i64]) -> pb::AttributeProto {
    pb::AttributeProto { name: name.into(), r#type: pb::attribute_proto::AttributeType::Ints as i32, ints: values.to_vec(), ..Default::default() }
}

fn tensor_type(elem: pb::tensor_proto::DataType, dims: &[usize]) -> Option<pb::TypeProto> {
    use pb::tensor_shape_proto::{dimension::Value, Dimension};
    Some(pb::TypeProto {
        value: Some(pb::type_proto::Value::TensorType(pb::type_proto::Tensor {
            elem_type: elem as i32,
            shape: Some(pb::TensorShapeProto {
                dim: dims.iter().map(|&d| Dimension { value: Some(Value::DimValue(d as i64)), ..Default::default() }).collect(),
            }),
        })),
        ..Default::default()
    })
}

impl Builder {
    fn node(&mut self, op: &str, name: &str, inputs: &[&str], output: &str, attributes: Vec<pb::AttributeProto>) {
        self.nodes.push(pb::NodeProto {
            input: inputs.iter().map(|s| s.to_string()).collect(),
            output: vec![output.to_string()],
            name: name.to_string(),
            op_type: op.to_string(),
            attribute: attributes,
            ..Default::default()
        });
    }

    fn floats(&mut self, name: &str, dims: &[usize], values: Vec<f32>) {
        self.initializers.push(pb::TensorProto {
            name: name.into(),
            dims: dims.iter().map(|&d| d as i64).collect(),
            data_type: pb::tensor_proto::DataType::Float as i32,
            float_data: values,
            ..Default::default()
        });
    }

    fn ints(&mut self, name: &str, dims: &[usize], elem: pb::tensor_proto::DataType, values: Vec<i32>) {
        self.initializers.push(pb::TensorProto {
            name: name.into(),
            dims: dims.iter().map(|&d| d as i64).collect(),
            data_type: elem as i32,
            int32_data: values,
            ..Default::default()
        });
    }

    fn int64s(&mut self, name: &str, values: Vec<i64>) {
        self.initializers.push(pb::TensorProto {
            name: name.into(),
            dims: vec![values.len() as i64],
            data_type: pb::tensor_proto::DataType::Int64 as i32,
            int64_data: values,
            ..Default::default()
        });
    }

    /// `x` (float) -> QuantizeLinear -> DequantizeLinear with per-tensor int8 parameters.
    fn requantize(&mut self, x: &str, name: &str, scale: f32, zero_point: i32) -> String {
        let (s, z, q, dq) = (format!("{name}_scale"), format!("{name}_zero_point"), format!("{name}_q"), format!("{name}_dq"));
        self.floats(&s, &[], vec![scale]);
        self.ints(&z, &[], pb::tensor_proto::DataType::Int8, vec![zero_point]);
        self.node("QuantizeLinear", &format!("{name}_quantize"), &[x, &s, &z], &q, vec![]);
        self.node("DequantizeLinear", &format!("{name}_dequantize"), &[&q, &s, &z], &dq, vec![]);
        dq
    }
}

/// The QDQ ONNX model of `graph`: input `scan_q` int8 `[1, values]` (the quantized scan), output
/// `raw_q` int8 `[1, outputs]` (the last layer's int8 output, before tanh).
pub fn to_onnx(graph: &QGraph) -> pb::ModelProto {
    use pb::tensor_proto::DataType;
    let mut b = Builder { nodes: Vec::new(), initializers: Vec::new() };
    let values = graph.input_len();
    let (in_scale, in_zero) = ("scan_scale", "scan_zero_point");
    b.floats(in_scale, &[], vec![graph.input.scale]);
    b.ints(in_zero, &[], DataType::Int8, vec![graph.input.zero_point]);
    b.node("DequantizeLinear", "scan_dequantize", &["scan_q", in_scale, in_zero], "scan", vec![]);
    let (positions, channels) = graph.input_shape.positions_and_channels();
    // Channels-last [1, len, channels] -> ONNX's NCW [1, channels, len].
    b.int64s("scan_shape", vec![1, positions as i64, channels as i64]);
    b.node("Reshape", "scan_reshape", &["scan", "scan_shape"], "scan_nlc", vec![]);
    b.node("Transpose", "scan_transpose", &["scan_nlc"], "scan_ncw", vec![attr_ints("perm", &[0, 2, 1])]);
    let mut current = "scan_ncw".to_string();
    let mut flat = false;
    let last = graph.layers.len().saturating_sub(1);
    for (index, layer) in graph.layers.iter().enumerate() {
        let name = format!("layer{index}");
        let out_channels = layer.kind.out_channels();
        let row = layer.kind.row_len();
        // Unfold the input zero point: the file carries the plain int32 bias round(b / (s_in s_w)).
        let bias: Vec<i32> = (0..out_channels)
            .map(|c| {
                let sum: i64 = layer.weight[c * row..(c + 1) * row].iter().map(|&w| w as i64).sum();
                (layer.bias[c] as i64 + layer.input.zero_point as i64 * sum) as i32
            })
            .collect();
        let (w, ws, wz, wdq) = (format!("{name}_weight_q"), format!("{name}_weight_scale"), format!("{name}_weight_zero_point"), format!("{name}_weight"));
        let (bq, bs, bz, bdq) = (format!("{name}_bias_q"), format!("{name}_bias_scale"), format!("{name}_bias_zero_point"), format!("{name}_bias"));
        b.floats(&ws, &[out_channels], layer.weight_scale.clone());
        b.ints(&wz, &[out_channels], DataType::Int8, vec![0; out_channels]);
        b.floats(&bs, &[out_channels], layer.weight_scale.iter().map(|s| s * layer.input.scale).collect());
        b.ints(&bz, &[out_channels], DataType::Int32, vec![0; out_channels]);
        b.ints(&bq, &[out_channels], DataType::Int32, bias);
        b.node("DequantizeLinear", &format!("{name}_bias_dequantize"), &[&bq, &bs, &bz], &bdq, vec![attr_int("axis", 0)]);
        let pre = format!("{name}_pre");
        match layer.kind {
            QKind::Conv1d { in_channels, kernel, stride, dilation, .. } => {
                // Our rows are [tap][in_channel]; ONNX Conv wants [out][in_channel][tap].
                let mut weight = Vec::with_capacity(layer.weight.len());
                for c in 0..out_channels {
                    for i in 0..in_channels {
                        for k in 0..kernel {
                            weight.push(layer.weight[c * row + k * in_channels + i] as i32);
                        }
                    }
                }
                b.ints(&w, &[out_channels, in_channels, kernel], DataType::Int8, weight);
                b.node("DequantizeLinear", &format!("{name}_weight_dequantize"), &[&w, &ws, &wz], &wdq, vec![attr_int("axis", 0)]);
                b.node(
                    "Conv",
                    &name,
                    &[&current, &wdq, &bdq],
                    &pre,
                    vec![attr_ints("kernel_shape", &[kernel as i64]), attr_ints("strides", &[stride as i64]), attr_ints("dilations", &[dilation as i64])],
                );
            }
            QKind::Dense { in_features, .. } => {
                if !flat {
                    // NCW back to channels-last before flattening: our dense weights read
                    // [position][channel] order.
                    let ncw = current.clone();
                    b.node("Transpose", &format!("{name}_to_nlc"), &[&ncw], &format!("{name}_nlc"), vec![attr_ints("perm", &[0, 2, 1])]);
                    b.node("Flatten", &format!("{name}_flatten"), &[&format!("{name}_nlc")], &format!("{name}_flat"), vec![attr_int("axis", 1)]);
                    current = format!("{name}_flat");
                    flat = true;
                }
                b.ints(&w, &[out_channels, in_features], DataType::Int8, layer.weight.iter().map(|&v| v as i32).collect());
                b.node("DequantizeLinear", &format!("{name}_weight_dequantize"), &[&w, &ws, &wz], &wdq, vec![attr_int("axis", 0)]);
                b.node("Gemm", &name, &[&current, &wdq, &bdq], &pre, vec![attr_int("transB", 1)]);
            }
        }
        let activated = if layer.activation == crate::ir::Activation::Relu {
            let relu = format!("{name}_relu");
            b.node("Relu", &relu, &[&pre], &relu, vec![]);
            relu
        } else {
            pre
        };
        if index == last {
            let (s, z) = (format!("{name}_out_scale"), format!("{name}_out_zero_point"));
            b.floats(&s, &[], vec![layer.output.scale]);
            b.ints(&z, &[], DataType::Int8, vec![layer.output.zero_point]);
            let raw = if flat { "raw_q".to_string() } else { format!("{name}_q") };
            b.node("QuantizeLinear", &format!("{name}_quantize"), &[&activated, &s, &z], &raw, vec![]);
            if !flat {
                // A conv ends the graph (tests only): flatten its int8 output channels-last.
                b.node("Transpose", "out_to_nlc", &[&raw], "out_nlc", vec![attr_ints("perm", &[0, 2, 1])]);
                b.node("Flatten", "out_flatten", &["out_nlc"], "raw_q", vec![attr_int("axis", 1)]);
            }
        } else {
            current = b.requantize(&activated, &format!("{name}_out"), layer.output.scale, layer.output.zero_point);
        }
    }
    let graph_proto = pb::GraphProto {
        node: b.nodes,
        name: format!("{} int8 (tinylidar QDQ)", graph.source.file_name),
        initializer: b.initializers,
        input: vec![pb::ValueInfoProto { name: "scan_q".into(), r#type: tensor_type(DataType::Int8, &[1, values]), ..Default::default() }],
        output: vec![pb::ValueInfoProto { name: "raw_q".into(), r#type: tensor_type(DataType::Int8, &[1, graph.output_len()]), ..Default::default() }],
        ..Default::default()
    };
    pb::ModelProto {
        ir_version: IR_VERSION,
        opset_import: vec![pb::OperatorSetIdProto { domain: String::new(), version: OPSET }],
        producer_name: "tinylidar-compile".into(),
        producer_version: env!("CARGO_PKG_VERSION").into(),
        doc_string: format!("int8 QDQ export of {} (sha256 {})", graph.source.file_name, graph.source.sha256),
        graph: Some(graph_proto),
        ..Default::default()
    }
}

/// Writes the QDQ model to `path`.
pub fn write(graph: &QGraph, path: &Path) -> Result<(), QdqError> {
    std::fs::write(path, to_onnx(graph).encode_to_vec()).map_err(|source| QdqError::Write { path: path.display().to_string(), source })
}

/// Our int8 outputs against tract running the QDQ export, over a set of scans.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct QdqAgreement {
    pub outputs: usize,
    pub identical: usize,
    /// Largest difference in int8 steps.
    pub max_steps: i32,
}

/// The QDQ model loaded in tract.
pub struct TractQdq {
    plan: std::sync::Arc<TypedRunnableModel>,
    values: usize,
}

impl TractQdq {
    pub fn load(graph: &QGraph) -> Result<TractQdq, QdqError> {
        let load = || -> TractResult<std::sync::Arc<TypedRunnableModel>> { tract_onnx::onnx().model_for_proto_model(&to_onnx(graph))?.into_optimized()?.into_runnable() };
        let plan = crate::import::guard(load).map_err(|e| QdqError::Load(format!("{e:#}")))?;
        Ok(TractQdq { plan, values: graph.input_len() })
    }

    /// int8 outputs for one quantized scan.
    pub fn run(&self, index: usize, scan: &[i8]) -> Result<Vec<i8>, QdqError> {
        let fail = |reason: String| QdqError::Run { index, reason };
        let input = Tensor::from_shape(&[1, self.values], scan).map_err(|e| fail(format!("{e:#}")))?;
        let outputs = self.plan.run(tvec!(input.into())).map_err(|e| fail(format!("{e:#}")))?;
        let view = outputs[0].to_plain_array_view::<i8>().map_err(|e| fail(format!("{e:#}")))?;
        Ok(view.iter().copied().collect())
    }
}

/// Compares `ours` (our int8 outputs per scan) with tract on the QDQ model for the same int8 inputs.
pub fn compare(tract: &TractQdq, inputs: &[Vec<i8>], ours: &[Vec<i8>]) -> Result<QdqAgreement, QdqError> {
    let mut agreement = QdqAgreement::default();
    for (index, (input, mine)) in inputs.iter().zip(ours).enumerate() {
        let theirs = tract.run(index, input)?;
        for (a, b) in mine.iter().zip(&theirs) {
            agreement.outputs += 1;
            agreement.identical += usize::from(a == b);
            agreement.max_steps = agreement.max_steps.max((*a as i32 - *b as i32).abs());
        }
    }
    Ok(agreement)
}

/// A pre-quantized QDQ file itself, run in tract: the independent check of a model compiled with
/// its own scales (tract computes in float between the Q/DQ pairs, so about one step per layer
/// apart, not bit for bit).
pub struct TractQdqFile {
    plan: std::sync::Arc<TypedRunnableModel>,
    shape: Vec<usize>,
    int8_input: bool,
}

/// What the file's output tensor holds.
#[derive(Debug, Clone, PartialEq)]
pub enum FileOutput {
    Int8(Vec<i8>),
    Float(Vec<f32>),
}

impl TractQdqFile {
    /// `input_shape`: the file's input shape (batch fixed to 1); `int8_input`: the file takes int8.
    pub fn load(path: &Path, input_shape: &[usize], int8_input: bool) -> Result<TractQdqFile, QdqError> {
        let load = || -> TractResult<std::sync::Arc<TypedRunnableModel>> {
            let fact = if int8_input { i8::fact(input_shape) } else { f32::fact(input_shape) };
            let onnx = tract_onnx::onnx();
            let mut proto = onnx.proto_model_for_path(path)?;
            // Shape annotations with a symbolic batch contradict the batch of 1 we run.
            if let Some(graph) = proto.graph.as_mut() {
                graph.value_info.clear();
            }
            onnx.model_for_proto_model(&proto)?.with_input_fact(0, fact.into())?.into_optimized()?.into_runnable()
        };
        let plan = crate::import::guard(load).map_err(|e| QdqError::Load(format!("{}: {e}", path.display())))?;
        Ok(TractQdqFile { plan, shape: input_shape.to_vec(), int8_input })
    }

    /// Runs one scan: `quantized` is fed to an int8 input, `float` to a float one.
    pub fn run(&self, index: usize, quantized: &[i8], float: &[f32]) -> Result<FileOutput, QdqError> {
        let fail = |reason: String| QdqError::Run { index, reason };
        let input = if self.int8_input { Tensor::from_shape(&self.shape, quantized) } else { Tensor::from_shape(&self.shape, float) };
        let outputs = self.plan.run(tvec!(input.map_err(|e| fail(format!("{e:#}")))?.into())).map_err(|e| fail(format!("{e:#}")))?;
        let output = &outputs[0];
        if let Ok(view) = output.to_plain_array_view::<i8>() {
            return Ok(FileOutput::Int8(view.iter().copied().collect()));
        }
        let floats = output.cast_to::<f32>().map_err(|e| fail(format!("{e:#}")))?;
        let view = floats.to_plain_array_view::<f32>().map_err(|e| fail(format!("{e:#}")))?;
        Ok(FileOutput::Float(view.iter().copied().collect()))
    }
}
