//! Import: an ONNX file becomes our [`Graph`], through tract.
//!
//! tract-onnx parses the file, types it and declutters it (folding exporter noise such as
//! tf2onnx's NHWC transposes). We then walk tract's typed graph in evaluation order and lower each
//! op into the IR while tracking, for every tensor, which of its axes is the sequence (time), which
//! is the channel, which are size-1 padding axes, and in which order a Flatten laid out its features.
//! That is what makes a Keras/tf2onnx export (`[N, len, 1]`, Unsqueeze + Conv 1xk + Squeeze,
//! Transpose + Reshape, MatMul + Add) and a PyTorch-style export (`[N, 1, len]`, Conv 1D, Flatten,
//! Gemm) lower to the same IR: Dense weights after a channels-first Flatten are permuted into our
//! channels-last order here, once, at compile time.
//!
//! Supported ONNX ops: Conv (1D, or 2D with a 1xk / kx1 kernel on a 1-high input; group 1; no
//! padding; any stride and dilation), MatMul and Gemm with constant weights, Add of a constant bias,
//! Relu, Tanh, Flatten, Reshape, Transpose, Squeeze, Unsqueeze, Identity, Constant. The batch
//! dimension is fixed to 1. Everything else is an error that names the node, its op and what is
//! supported; all unsupported nodes are listed at once. tract types stay inside this module.

use std::panic::{self, AssertUnwindSafe};
use std::path::{Path, PathBuf};

use sha2::{Digest, Sha256};
use tract_onnx::pb;
use tract_onnx::prelude::*;
use tract_onnx::tract_hir::internal::DimLike;
use tract_onnx::tract_core::ops::binary::TypedBinOp;
use tract_onnx::tract_core::ops::change_axes::AxisOp;
use tract_onnx::tract_core::ops::cnn::conv::{Conv, KernelFormat};
use tract_onnx::tract_core::ops::cnn::PaddingSpec;
use tract_onnx::tract_core::ops::einsum::EinSum;
use tract_onnx::tract_core::ops::element_wise::ElementWiseOp;
use tract_onnx::tract_core::ops::konst::Const;
use tract_onnx::tract_core::ops::nn::DataFormat;
use tract_onnx::tract_core::ops::source::TypedSource;

pub mod prequantized;

use crate::codegen::helpers::hex;
use crate::ir::{conv_out_len, Activation, Conv1d, Dense, Graph, Node, Op, Shape, Source};

/// ONNX ops the importer accepts (checked on the file before tract runs, so every unsupported node is
/// reported at once, by its ONNX name).
pub const SUPPORTED_ONNX_OPS: &[&str] =
    &["Conv", "MatMul", "Gemm", "Add", "Relu", "Tanh", "Flatten", "Reshape", "Transpose", "Squeeze", "Unsqueeze", "Identity", "Constant"];

/// One node the importer cannot lower.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Unsupported {
    pub node: String,
    pub op: String,
    pub reason: String,
}

impl std::fmt::Display for Unsupported {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "node `{}` ({}): {}", self.node, self.op, self.reason)
    }
}

/// Why a model could not be imported. Every variant names the file.
#[derive(Debug, thiserror::Error)]
pub enum ImportError {
    #[error("cannot read {path}: {source}")]
    Read { path: PathBuf, source: std::io::Error },
    #[error("{path} is not an ONNX model: {reason}")]
    NotOnnx { path: PathBuf, reason: String },
    #[error("{path}: {reason}")]
    Input { path: PathBuf, reason: String },
    #[error("{path}: {source}")]
    Metadata { path: PathBuf, source: crate::metadata::MetadataError },
    #[error("{path}: tract could not {stage} the model: {reason}")]
    Tract { path: PathBuf, stage: &'static str, reason: String },
    #[error("{path}: {count} node(s) cannot be compiled:\n{list}\nsupported: TinyLidarNet-style 1D CNNs and MLPs ({supported})",
        count = problems.len(),
        list = problems.iter().map(|p| format!("  - {p}")).collect::<Vec<_>>().join("\n"),
        supported = SUPPORTED_ONNX_OPS.join(", "))]
    Unsupported { path: PathBuf, problems: Vec<Unsupported> },
}

/// An imported model: the float graph, and for a pre-quantized (QDQ) file its own quantization.
#[derive(Debug, Clone)]
pub struct Imported {
    pub graph: Graph,
    /// `Some` for a QDQ file: `graph` is then the float model its quantization was made for.
    pub quantization: Option<prequantized::FileQuantization>,
}

/// Reads and lowers an ONNX file (a QDQ file lowers to the float model behind it).
pub fn import_path(path: &Path) -> Result<Graph, ImportError> {
    import(path).map(|imported| imported.graph)
}

/// Reads and lowers an ONNX file, keeping a QDQ file's quantization.
pub fn import(path: &Path) -> Result<Imported, ImportError> {
    let bytes = std::fs::read(path).map_err(|source| ImportError::Read { path: path.to_path_buf(), source })?;
    let file_name = path.file_name().map_or_else(|| path.display().to_string(), |n| n.to_string_lossy().into_owned());
    import_model(&bytes, &file_name, path)
}

/// Lowers ONNX bytes; `file_name` is recorded in the graph, `path` used in messages.
pub fn import_bytes(bytes: &[u8], file_name: &str, path: &Path) -> Result<Graph, ImportError> {
    import_model(bytes, file_name, path).map(|imported| imported.graph)
}

/// Lowers ONNX bytes, keeping a QDQ file's quantization.
pub fn import_model(bytes: &[u8], file_name: &str, path: &Path) -> Result<Imported, ImportError> {
    let path_buf = path.to_path_buf();
    let not_onnx = |reason: String| ImportError::NotOnnx { path: path_buf.clone(), reason };
    if bytes.is_empty() {
        return Err(not_onnx("the file is empty".into()));
    }
    let onnx = tract_onnx::onnx();
    let proto = guard(|| onnx.proto_model_for_read(&mut &bytes[..]))
        .map_err(|reason| not_onnx(format!("it does not decode as an ONNX protobuf ({reason})")))?;
    let graph_proto = proto.graph.as_ref().ok_or_else(|| not_onnx("it has no graph".into()))?;
    let (proto, quantization) = if prequantized::is_qdq(graph_proto) {
        let (float, quantization) = prequantized::split(&proto)
            .map_err(|reason| ImportError::Input { path: path_buf.clone(), reason: format!("pre-quantized (QDQ) model: {reason}") })?;
        (float, Some(quantization))
    } else {
        (proto, None)
    };
    let graph_proto = proto.graph.as_ref().ok_or_else(|| not_onnx("it has no graph".into()))?;
    if graph_proto.node.is_empty() {
        return Err(ImportError::Input { path: path_buf.clone(), reason: "the graph has no nodes".into() });
    }
    check_supported_ops(graph_proto).map_err(|problems| ImportError::Unsupported { path: path_buf.clone(), problems })?;
    let (input_name, input_shape) = input_spec(graph_proto).map_err(|reason| ImportError::Input { path: path_buf.clone(), reason })?;
    let output_name = match graph_proto.output.as_slice() {
        [single] => single.name.clone(),
        outputs => {
            return Err(ImportError::Input {
                path: path_buf.clone(),
                reason: format!("the model must have exactly one output, it has {}", outputs.len()),
            })
        }
    };

    let tract_error = |stage: &'static str| {
        let path = path_buf.clone();
        move |reason: String| ImportError::Tract { path, stage, reason }
    };
    let typed = guard(|| {
        let model = onnx.model_for_proto_model(&proto)?;
        model.with_input_fact(0, f32::fact(&input_shape).into())?.into_typed()
    })
    .map_err(tract_error("load and type"))?;
    let typed = guard(|| typed.into_decluttered()).map_err(tract_error("declutter"))?;

    let source = Source {
        file_name: file_name.to_string(),
        sha256: hex(&Sha256::digest(bytes)),
        input_name,
        output_name,
        input_shape: input_shape.clone(),
        metadata: proto.metadata_props.iter().map(|p| (p.key.clone(), p.value.clone())).collect(),
    };
    let graph = Lowering::new(&typed).run(source).map_err(|problems| ImportError::Unsupported { path: path_buf.clone(), problems })?;
    let graph = graph.with_metadata_overrides(&[]).map_err(|source| ImportError::Metadata { path: path_buf.clone(), source })?;
    graph.validate().map_err(|reason| ImportError::Input { path: path_buf, reason: format!("internal check failed after import: {reason}") })?;
    Ok(Imported { graph, quantization })
}

/// Runs a tract call, turning both its errors and any panic inside it into a message: malformed
/// files must never crash the compiler. The panic message is kept quiet on this thread only (a
/// hook installed once; other threads' panics still print as usual).
pub(crate) fn guard<T>(call: impl FnOnce() -> TractResult<T>) -> Result<T, String> {
    thread_local! {
        static INSIDE_GUARD: std::cell::Cell<bool> = const { std::cell::Cell::new(false) };
    }
    static QUIET_HOOK: std::sync::Once = std::sync::Once::new();
    QUIET_HOOK.call_once(|| {
        let default = panic::take_hook();
        panic::set_hook(Box::new(move |info| {
            if !INSIDE_GUARD.with(|inside| inside.get()) {
                default(info);
            }
        }));
    });
    INSIDE_GUARD.with(|inside| inside.set(true));
    let result = panic::catch_unwind(AssertUnwindSafe(call));
    INSIDE_GUARD.with(|inside| inside.set(false));
    match result {
        Ok(Ok(value)) => Ok(value),
        Ok(Err(error)) => Err(format!("{error:#}")),
        Err(payload) => {
            let what = payload
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| payload.downcast_ref::<String>().cloned())
                .unwrap_or_else(|| "unknown panic".into());
            Err(format!("tract panicked: {what}"))
        }
    }
}

fn check_supported_ops(graph: &pb::GraphProto) -> Result<(), Vec<Unsupported>> {
    let problems: Vec<Unsupported> = graph
        .node
        .iter()
        .filter(|node| !(node.domain.is_empty() || node.domain == "ai.onnx") || !SUPPORTED_ONNX_OPS.contains(&node.op_type.as_str()))
        .map(|node| Unsupported {
            node: node.name.clone(),
            op: if node.domain.is_empty() { node.op_type.clone() } else { format!("{}::{}", node.domain, node.op_type) },
            reason: "this op is not supported".into(),
        })
        .collect();
    if problems.is_empty() { Ok(()) } else { Err(problems) }
}

/// The model input's name and its shape with a symbolic batch fixed to 1.
fn input_spec(graph: &pb::GraphProto) -> Result<(String, Vec<usize>), String> {
    let initializers: std::collections::HashSet<&str> = graph.initializer.iter().map(|i| i.name.as_str()).collect();
    let inputs: Vec<&pb::ValueInfoProto> = graph.input.iter().filter(|i| !initializers.contains(i.name.as_str())).collect();
    let input = match inputs.as_slice() {
        [single] => *single,
        other => return Err(format!("the model must have exactly one input (a scan), it has {}", other.len())),
    };
    let name = input.name.clone();
    let tensor = match input.r#type.as_ref().and_then(|t| t.value.as_ref()) {
        Some(pb::type_proto::Value::TensorType(tensor)) => tensor,
        _ => return Err(format!("input `{name}` is not a tensor")),
    };
    if tensor.elem_type != pb::tensor_proto::DataType::Float as i32 {
        return Err(format!("input `{name}` must be float32 (ONNX elem_type 1), found elem_type {}", tensor.elem_type));
    }
    let dims = tensor.shape.as_ref().map(|s| s.dim.as_slice()).ok_or_else(|| format!("input `{name}` has no shape"))?;
    let mut shape = Vec::with_capacity(dims.len());
    for (axis, dim) in dims.iter().enumerate() {
        use pb::tensor_shape_proto::dimension::Value;
        let size = match (&dim.value, axis) {
            (Some(Value::DimValue(v)), _) if *v > 0 => *v as usize,
            (Some(Value::DimValue(v)), _) => return Err(format!("input `{name}` axis {axis} has size {v}")),
            // A symbolic or unknown leading axis is the batch: we compile for one scan at a time.
            (Some(Value::DimParam(_)) | None, 0) => 1,
            (Some(Value::DimParam(p)), _) => {
                return Err(format!("input `{name}` axis {axis} has dynamic length `{p}`; tinylidar compiles for a fixed scan length"))
            }
            (None, _) => return Err(format!("input `{name}` axis {axis} has unknown length; tinylidar compiles for a fixed scan length")),
        };
        shape.push(size);
    }
    Ok((name, shape))
}

/// What one axis of a tract tensor means for us.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Role {
    /// Size 1 (including the batch axis).
    Unit,
    /// Sequence positions (len > 1).
    Time,
    /// Channels of a sequence (> 1).
    Channel,
    /// Features of a vector (> 1).
    Feature,
}

/// The order a vector's features are in, relative to our channels-last flatten order.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum FeatureOrder {
    /// Same order as ours.
    Ours,
    /// Flattened channels-first: source feature `c * len + t` is our feature `t * channels + c`.
    ChannelsFirst { len: usize, channels: usize },
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Value {
    Sequence { len: usize, channels: usize },
    Vector { len: usize, order: FeatureOrder },
}

/// The lowering state of one tract wire.
#[derive(Debug, Clone)]
struct Wire {
    roles: Vec<Role>,
    value: Value,
    /// IR node whose raw output this wire still is (bias and activation can be fused into it).
    producer: Option<usize>,
}

struct Lowering<'m> {
    model: &'m TypedModel,
    nodes: Vec<Node>,
    wires: std::collections::HashMap<OutletId, Wire>,
    input: Option<Shape>,
}

type Lowered<T> = Result<T, String>;

impl<'m> Lowering<'m> {
    fn new(model: &'m TypedModel) -> Self {
        Lowering { model, nodes: Vec::new(), wires: Default::default(), input: None }
    }

    fn run(mut self, source: Source) -> Result<Graph, Vec<Unsupported>> {
        let order = self.model.eval_order().map_err(|e| vec![problem("<graph>", "-", format!("{e:#}"))])?;
        for id in order {
            let node = self.model.node(id);
            if let Err(reason) = self.check_chain(node).and_then(|_| self.lower(node)) {
                return Err(vec![problem(&node.name, &node.op.name(), reason)]);
            }
        }
        let output = self.model.output_outlets().map_err(|e| vec![problem("<graph>", "-", format!("{e:#}"))])?;
        let [output] = output else {
            return Err(vec![problem("<graph>", "-", "the model must have exactly one output".into())]);
        };
        let wire = self.wires.get(output).cloned();
        let output_node = &self.model.node(output.node).name;
        match wire {
            Some(Wire { value: Value::Vector { order: FeatureOrder::Ours, .. }, .. }) => {}
            Some(Wire { value: Value::Vector { .. }, .. }) => {
                return Err(vec![problem(output_node, "output", "the model output is a channels-first flatten; end the model with a Dense layer".into())])
            }
            _ => return Err(vec![problem(output_node, "output", "the model output must be a vector produced by a Dense layer".into())]),
        }
        if !matches!(self.nodes.last().map(|n| &n.op), Some(Op::Dense(_))) {
            return Err(vec![problem(output_node, "output", "the model must end with a Dense layer".into())]);
        }
        let input = self.input.ok_or_else(|| vec![problem("<graph>", "-", "the model has no input".into())])?;
        // Defaults for now: the model's own metadata_props are resolved (and checked) by the caller.
        let metadata = crate::metadata::Metadata::resolve(input.elements(), &[], &[])
            .map_err(|e| vec![problem("<metadata>", "metadata_props", e.to_string())])?;
        Ok(Graph { source, metadata, input, nodes: self.nodes })
    }

    /// TinyLidarNet and MLPs are chains: every computed tensor feeds exactly one node (the output
    /// feeds none). A branch would need a memory plan we do not have.
    fn check_chain(&self, node: &TypedNode) -> Lowered<()> {
        if node.op_is::<Const>() {
            return Ok(());
        }
        let successors = node.outputs.iter().map(|o| o.successors.len()).sum::<usize>();
        if successors > 1 {
            let users: Vec<&str> = node.outputs.iter().flat_map(|o| o.successors.iter()).map(|s| self.model.node(s.node).name.as_str()).collect();
            return Err(format!("its output feeds {} nodes ({}); tinylidar compiles chains of layers, not branching graphs", users.len(), users.join(", ")));
        }
        Ok(())
    }

    fn shape_of(&self, outlet: OutletId) -> Lowered<Vec<usize>> {
        let fact = self.model.outlet_fact(outlet).map_err(|e| format!("{e:#}"))?;
        fact.shape.as_concrete().map(|s| s.to_vec()).ok_or_else(|| format!("tensor shape {:?} is not fixed", fact.shape))
    }

    fn konst(&self, outlet: OutletId) -> Option<Arc<Tensor>> {
        self.model.outlet_fact(outlet).ok().and_then(|f| f.konst.clone())
    }

    /// The activation input and the constant input of a binary node, whichever order they come in.
    fn split_const(&self, node: &TypedNode) -> Lowered<(OutletId, Arc<Tensor>)> {
        match node.inputs.as_slice() {
            [a, b] => match (self.konst(*a), self.konst(*b)) {
                (None, Some(k)) => Ok((*a, k)),
                (Some(k), None) => Ok((*b, k)),
                (Some(_), Some(_)) => Err("both inputs are constants (tract should have folded this)".into()),
                (None, None) => Err("both inputs are computed tensors; only a constant operand is supported".into()),
            },
            other => Err(format!("expected 2 inputs, found {}", other.len())),
        }
    }

    fn wire(&self, outlet: OutletId) -> Lowered<Wire> {
        self.wires.get(&outlet).cloned().ok_or_else(|| format!("its input `{}` is not a tensor we could lower", self.model.node(outlet.node).name))
    }

    fn lower(&mut self, node: &TypedNode) -> Lowered<()> {
        let out = OutletId::new(node.id, 0);
        if node.op_is::<Const>() {
            return Ok(());
        }
        if node.op_is::<TypedSource>() {
            let shape = self.shape_of(out)?;
            let long_axes: Vec<usize> = shape.iter().copied().filter(|&d| d > 1).collect();
            let [len] = long_axes.as_slice() else {
                return Err(format!("input shape {shape:?}: tinylidar takes one scan, i.e. exactly one axis longer than 1"));
            };
            let roles = shape.iter().map(|&d| if d > 1 { Role::Time } else { Role::Unit }).collect();
            self.input = Some(Shape::Sequence { len: *len, channels: 1 });
            self.wires.insert(out, Wire { roles, value: Value::Sequence { len: *len, channels: 1 }, producer: None });
            return Ok(());
        }
        let wire = if let Some(op) = node.op_as::<AxisOp>() {
            let input = self.wire(node.inputs[0])?;
            let in_shape = self.shape_of(node.inputs[0])?;
            self.lower_axis_op(node, op, input, &in_shape)?
        } else if let Some(conv) = node.op_as::<Conv>() {
            self.lower_conv(node, conv)?
        } else if let Some(einsum) = node.op_as::<EinSum>() {
            self.lower_einsum(node, einsum)?
        } else if let Some(bin) = node.op_as::<TypedBinOp>() {
            self.lower_binary(node, bin)?
        } else if let Some(ew) = node.op_as::<ElementWiseOp>() {
            let name = ew.0.name();
            match name.as_str() {
                "Tanh" => self.fuse_activation(node.inputs[0], Activation::Tanh)?,
                other => return Err(format!("element-wise {other} is not supported (Relu and Tanh are)")),
            }
        } else {
            return Err("this op is not supported by tinylidar".to_string());
        };
        // Our bookkeeping must agree with tract's own shape inference.
        let shape = self.shape_of(out)?;
        let expected: Vec<usize> = wire.roles.iter().zip(&shape).map(|(r, &d)| if *r == Role::Unit { 1 } else { d }).collect();
        if wire.roles.len() != shape.len() || expected != shape || !shape_matches(&wire, &shape) {
            return Err(format!("internal: lowered layout {:?}/{:?} disagrees with tract's shape {shape:?}", wire.roles, wire.value));
        }
        self.wires.insert(out, wire);
        Ok(())
    }

    fn lower_axis_op(&mut self, node: &TypedNode, op: &AxisOp, input: Wire, in_shape: &[usize]) -> Lowered<Wire> {
        let mut wire = input;
        match op {
            AxisOp::Add(axis) => {
                if *axis > wire.roles.len() {
                    return Err(format!("adds axis {axis} to a rank-{} tensor", wire.roles.len()));
                }
                wire.roles.insert(*axis, Role::Unit);
            }
            AxisOp::Rm(axis) => match wire.roles.get(*axis) {
                Some(Role::Unit) => {
                    wire.roles.remove(*axis);
                }
                _ => return Err(format!("removes axis {axis}, which is not of size 1")),
            },
            AxisOp::Move(from, to) => {
                if *from >= wire.roles.len() || *to >= wire.roles.len() {
                    return Err(format!("moves axis {from} to {to} in a rank-{} tensor", wire.roles.len()));
                }
                let role = wire.roles.remove(*from);
                wire.roles.insert(*to, role);
            }
            AxisOp::Reshape(at, from, to) => {
                let concrete = |dims: &[TDim]| dims.iter().map(|d| d.to_usize().map_err(|_| format!("reshape to symbolic dims {dims:?}"))).collect::<Lowered<Vec<usize>>>();
                let (from, to) = (concrete(from)?, concrete(to)?);
                let end = at + from.len();
                if end > wire.roles.len() || in_shape.get(*at..end) != Some(&from[..]) {
                    return Err(format!("reshape {from:?} -> {to:?} does not match the input shape {in_shape:?}"));
                }
                let replaced: Vec<Role> = wire.roles[*at..end].to_vec();
                let long_from: Vec<(usize, Role)> = from.iter().copied().zip(replaced.iter().copied()).filter(|(d, _)| *d > 1).collect();
                let long_to: Vec<usize> = to.iter().copied().filter(|&d| d > 1).collect();
                let new_roles: Vec<Role> = if long_from.iter().map(|(d, _)| *d).eq(long_to.iter().copied()) {
                    // Only size-1 axes change: keep the long axes' roles in order.
                    let mut roles = long_from.iter().map(|(_, r)| *r);
                    to.iter().map(|&d| if d > 1 { roles.next().unwrap_or(Role::Unit) } else { Role::Unit }).collect()
                } else {
                    // A flatten: a time axis and a channel axis merged into one feature axis.
                    match (wire.value, long_from.as_slice(), long_to.as_slice()) {
                        (Value::Sequence { len, channels }, [(_, first), (_, second)], [merged]) if *merged == len * channels => {
                            let order = match (first, second) {
                                (Role::Time, Role::Channel) => FeatureOrder::Ours,
                                (Role::Channel, Role::Time) => FeatureOrder::ChannelsFirst { len, channels },
                                _ => return Err(format!("reshape {from:?} -> {to:?} merges axes we cannot interpret")),
                            };
                            self.push_flatten(node, len, channels);
                            wire.value = Value::Vector { len: len * channels, order };
                            wire.producer = None;
                            to.iter().map(|&d| if d > 1 { Role::Feature } else { Role::Unit }).collect()
                        }
                        _ => return Err(format!("reshape {from:?} -> {to:?} is neither a flatten nor a change of size-1 axes")),
                    }
                };
                wire.roles.splice(*at..end, new_roles);
            }
        }
        // A flatten of a sequence with one long axis (e.g. an MLP's [len, 1] input) is implicit:
        // make it explicit when the sequence first meets a vector consumer (see `as_vector`).
        Ok(wire)
    }

    fn push_flatten(&mut self, node: &TypedNode, len: usize, channels: usize) {
        self.nodes.push(Node { name: onnx_name(&node.name), input: Shape::Sequence { len, channels }, op: Op::Flatten { len, channels } });
    }

    fn lower_conv(&mut self, node: &TypedNode, conv: &Conv) -> Lowered<Wire> {
        if conv.q_params.is_some() {
            return Err("quantized convolutions are not supported by the fp32 importer".into());
        }
        if conv.group != 1 {
            return Err(format!("group {} (grouped/depthwise convolution) is not supported; only group 1", conv.group));
        }
        let [data, kernel, bias] = node.inputs.as_slice() else {
            return Err(format!("expected data, kernel and bias inputs, found {}", node.inputs.len()));
        };
        let input = self.wire(*data)?;
        let Value::Sequence { len, channels } = input.value else {
            return Err("convolution over a flattened vector is not supported".into());
        };
        let in_shape = self.shape_of(*data)?;
        let spec = &conv.pool_spec;
        let rank = in_shape.len();
        let spatial_rank = spec.kernel_shape.len();
        let (channel_axis, first_spatial) = match spec.data_format {
            DataFormat::NCHW => (1, 2),
            DataFormat::NHWC => (rank - 1, 1),
            DataFormat::CHW => (0, 1),
            DataFormat::HWC => (rank - 1, 0),
        };
        if first_spatial + spatial_rank > rank || channel_axis >= rank {
            return Err(format!("data format {:?} does not fit input shape {in_shape:?}", spec.data_format));
        }
        let spatial: Vec<usize> = (first_spatial..first_spatial + spatial_rank).collect();
        if in_shape[channel_axis] != channels || !matches!(input.roles[channel_axis], Role::Channel | Role::Unit) {
            return Err(format!("channel axis {channel_axis} of input {in_shape:?} is not the sequence's channel axis"));
        }
        let time_slot = spatial.iter().position(|&a| input.roles[a] == Role::Time);
        let Some(time_slot) = time_slot else {
            return Err(format!("input {in_shape:?} has no spatial axis along the scan"));
        };
        let kernel_shape: Vec<usize> = spec.kernel_shape.to_vec();
        for (slot, &axis) in spatial.iter().enumerate() {
            if slot != time_slot && (kernel_shape[slot] != 1 || in_shape[axis] != 1) {
                return Err(format!(
                    "2D convolution with kernel {kernel_shape:?} on input {in_shape:?}: tinylidar compiles 1D convolutions (a 1xk kernel on a 1-high input)"
                ));
            }
        }
        let pick = |v: &Option<TVec<usize>>| v.as_ref().map_or(1, |v| v.get(time_slot).copied().unwrap_or(1));
        let (k, stride, dilation) = (kernel_shape[time_slot], pick(&spec.strides), pick(&spec.dilations));
        let zero_padding = match &spec.padding {
            PaddingSpec::Valid => true,
            PaddingSpec::Explicit(before, after) | PaddingSpec::ExplicitOnnxPool(before, after, _) => {
                before.iter().chain(after.iter()).all(|&p| p == 0)
            }
            PaddingSpec::SameUpper | PaddingSpec::SameLower => k == 1,
        };
        if !zero_padding {
            return Err(format!("padding {:?} is not supported; only valid (no) padding, as TinyLidarNet uses", spec.padding));
        }
        let out_len = conv_out_len(len, k, stride, dilation).ok_or_else(|| format!("kernel {k} (dilation {dilation}) is longer than the input length {len}"))?;
        let out_channels = spec.output_channels;

        // Kernel tensor -> [out][tap][in].
        let kernel = self.konst(*kernel).ok_or("the kernel is not a constant")?;
        let kernel = floats(&kernel, "kernel")?;
        let kshape = kernel.shape().to_vec();
        let (o_axis, i_axis, s_first) = match conv.kernel_fmt {
            KernelFormat::OIHW => (0, 1, 2),
            KernelFormat::HWIO => (spatial_rank + 1, spatial_rank, 0),
            KernelFormat::OHWI => (0, spatial_rank + 1, 1),
        };
        let taps_axis = s_first + time_slot;
        if kshape.len() != spatial_rank + 2 || kshape[o_axis] != out_channels || kshape[i_axis] != channels || kshape[taps_axis] != k {
            return Err(format!("kernel shape {kshape:?} ({:?}) does not match {channels} in / {out_channels} out channels", conv.kernel_fmt));
        }
        let mut weight = Vec::with_capacity(out_channels * k * channels);
        let mut index = vec![0usize; kshape.len()];
        for oc in 0..out_channels {
            for tap in 0..k {
                for ic in 0..channels {
                    index.iter_mut().for_each(|i| *i = 0);
                    index[o_axis] = oc;
                    index[i_axis] = ic;
                    index[taps_axis] = tap;
                    weight.push(kernel[index.as_slice()]);
                }
            }
        }
        let bias_tensor = self.konst(*bias).ok_or("the bias is not a constant")?;
        let bias = broadcast_vector(&floats(&bias_tensor, "bias")?, out_channels).ok_or_else(|| format!("bias shape {:?} does not broadcast to {out_channels} channels", bias_tensor.shape()))?;
        check_finite(&weight, "kernel")?;
        check_finite(&bias, "bias")?;

        self.nodes.push(Node {
            name: onnx_name(&node.name),
            input: Shape::Sequence { len, channels },
            op: Op::Conv1d(Conv1d { in_len: len, in_channels: channels, out_channels, kernel: k, stride, dilation, weight, bias, activation: Activation::Identity }),
        });
        let mut roles = input.roles.clone();
        roles[channel_axis] = if out_channels > 1 { Role::Channel } else { Role::Unit };
        roles[spatial[time_slot]] = if out_len > 1 { Role::Time } else { Role::Unit };
        Ok(Wire { roles, value: Value::Sequence { len: out_len, channels: out_channels }, producer: Some(self.nodes.len() - 1) })
    }

    fn lower_einsum(&mut self, node: &TypedNode, einsum: &EinSum) -> Lowered<Wire> {
        if einsum.q_params.is_some() {
            return Err("quantized matrix products are not supported by the fp32 importer".into());
        }
        let (data, weight) = self.split_const(node)?;
        let data_slot = if node.inputs[0] == data { 0 } else { 1 };
        let weight_slot = 1 - data_slot;
        let input = self.wire(data)?;
        let w = floats(&weight, "weight")?;
        let wshape = w.shape().to_vec();
        let not_dense = || format!("einsum `{}` is not a dense layer (a vector times a constant matrix)", einsum.axes);

        // What each weight axis is indexed by: a data axis it contracts with, the output features, or
        // nothing (size 1). tract folds a Flatten into the product ("mka,akn->n"), so several data
        // axes may be contracted at once.
        #[derive(Clone, Copy)]
        enum WeightAxis {
            Data(usize),
            Out,
            Unit,
        }
        let mut weight_axes = vec![WeightAxis::Unit; wshape.len()];
        let mut contracted_data = Vec::new();
        let mut out_features = None;
        for axis in einsum.axes.iter_all_axes() {
            let on = |slot: usize| axis.inputs.get(slot).and_then(|positions| positions.first().copied());
            let (d, wa, o) = (on(data_slot), on(weight_slot), axis.outputs[0].first().copied());
            match (d, wa, o) {
                (Some(d), Some(wa), None) => {
                    weight_axes[wa] = WeightAxis::Data(d);
                    contracted_data.push(d);
                }
                (None, Some(wa), Some(_)) if wshape[wa] > 1 => {
                    if out_features.replace(wshape[wa]).is_some() {
                        return Err(format!("{}: the weight has more than one output axis", not_dense()));
                    }
                    weight_axes[wa] = WeightAxis::Out;
                }
                (Some(d), _, _) if input.roles[d] == Role::Unit && wa.is_none_or(|wa| wshape[wa] == 1) => {}
                (None, Some(wa), _) if wshape[wa] == 1 => {}
                (None, None, Some(_)) => {}
                _ => return Err(not_dense()),
            }
        }
        let out_features = out_features.unwrap_or(1);
        let long_data: Vec<usize> = (0..input.roles.len()).filter(|&a| input.roles[a] != Role::Unit).collect();
        if let Some(axis) = long_data.iter().find(|a| !contracted_data.contains(a)) {
            return Err(format!("{}: input axis {axis} is not contracted (a dense layer per position is not supported; flatten first)", not_dense()));
        }
        let data_axis_of = |role: Role| input.roles.iter().position(|&r| r == role);

        // Our input features in channels-last order, and for each the source coordinates.
        let (in_features, coordinate): (usize, Box<dyn Fn(usize, usize) -> usize>) = match input.value {
            Value::Sequence { len, channels } => {
                self.push_flatten(node, len, channels);
                let (time_axis, channel_axis) = (data_axis_of(Role::Time), data_axis_of(Role::Channel));
                (len * channels, Box::new(move |feature, axis| {
                    if Some(axis) == time_axis {
                        feature / channels
                    } else if Some(axis) == channel_axis {
                        feature % channels
                    } else {
                        0
                    }
                }))
            }
            Value::Vector { len, order } => {
                let feature_axis = data_axis_of(Role::Feature);
                (len, Box::new(move |feature, axis| {
                    if Some(axis) != feature_axis {
                        return 0;
                    }
                    match order {
                        FeatureOrder::Ours => feature,
                        FeatureOrder::ChannelsFirst { len, channels } => (feature % channels) * len + feature / channels,
                    }
                }))
            }
        };
        let contracted_len: usize = weight_axes.iter().zip(&wshape).filter(|(a, _)| matches!(a, WeightAxis::Data(_))).map(|(_, d)| d).product();
        if contracted_len != in_features {
            return Err(format!("the weight contracts {contracted_len} values but the input has {in_features}"));
        }
        let mut index = vec![0usize; wshape.len()];
        let mut weights = Vec::with_capacity(out_features * in_features);
        for out in 0..out_features {
            for feature in 0..in_features {
                for (slot, axis) in weight_axes.iter().enumerate() {
                    index[slot] = match axis {
                        WeightAxis::Data(d) => coordinate(feature, *d),
                        WeightAxis::Out => out,
                        WeightAxis::Unit => 0,
                    };
                }
                weights.push(w[index.as_slice()]);
            }
        }
        check_finite(&weights, "weight")?;
        self.nodes.push(Node {
            name: onnx_name(&node.name),
            input: Shape::Vector { len: in_features },
            op: Op::Dense(Dense { in_features, out_features, weight: weights, bias: vec![0.0; out_features], activation: Activation::Identity }),
        });
        let shape = self.shape_of(OutletId::new(node.id, 0))?;
        let roles = shape.iter().map(|&d| if d > 1 { Role::Feature } else { Role::Unit }).collect();
        Ok(Wire { roles, value: Value::Vector { len: out_features, order: FeatureOrder::Ours }, producer: Some(self.nodes.len() - 1) })
    }

    fn lower_binary(&mut self, node: &TypedNode, bin: &TypedBinOp) -> Lowered<Wire> {
        let name = bin.0.name();
        let (data, constant) = self.split_const(node)?;
        let values = floats(&constant, "constant")?;
        match name {
            "Max" if values.iter().all(|&v| v == 0.0) => self.fuse_activation(data, Activation::Relu),
            "Mul" if values.iter().all(|&v| v == 1.0) => self.wire(data),
            "Add" => self.fuse_bias(data, &constant),
            "Max" => Err("max with a non-zero constant is not supported (ReLU is max(x, 0))".into()),
            "Min" => Err("min with a constant (Clip with a maximum, ReLU6) is not supported".into()),
            other => Err(format!("binary {other} is not supported (only a bias Add and ReLU)")),
        }
    }

    fn producer_node(&mut self, wire: &Wire, what: &str) -> Lowered<usize> {
        wire.producer.ok_or_else(|| format!("{what} must directly follow a Conv or Dense layer"))
    }

    fn fuse_bias(&mut self, data: OutletId, constant: &Tensor) -> Lowered<Wire> {
        let mut wire = self.wire(data)?;
        let producer = self.producer_node(&wire, "a bias Add")?;
        let shape = self.shape_of(data)?;
        let (features, role) = match wire.value {
            Value::Sequence { channels, .. } => (channels, Role::Channel),
            Value::Vector { len, .. } => (len, Role::Feature),
        };
        // Broadcast check: the constant may vary only along the channel/feature axis.
        let cshape = constant.shape();
        if cshape.len() > shape.len() {
            return Err(format!("bias of shape {cshape:?} has more axes than the tensor {shape:?}"));
        }
        let offset = shape.len() - cshape.len();
        for (i, &d) in cshape.iter().enumerate() {
            let axis_role = wire.roles[offset + i];
            if d != 1 && !(axis_role == role && d == features) {
                return Err(format!("bias of shape {cshape:?} varies along axis {} of {shape:?}, which is not the channel axis", offset + i));
            }
        }
        let values = floats(constant, "bias")?;
        let flat: Vec<f32> = values.iter().copied().collect();
        let per_feature = broadcast_vector(&ndarray_from(flat), features).ok_or_else(|| format!("bias of shape {cshape:?} does not broadcast"))?;
        check_finite(&per_feature, "bias")?;
        let node = &mut self.nodes[producer];
        if node.op.activation() != Activation::Identity {
            return Err("a bias Add after the activation is not supported".into());
        }
        let bias = match &mut node.op {
            Op::Conv1d(conv) => &mut conv.bias,
            Op::Dense(dense) => &mut dense.bias,
            Op::Flatten { .. } => return Err("bias after Flatten".into()),
        };
        for (b, extra) in bias.iter_mut().zip(per_feature) {
            *b += extra;
        }
        wire.producer = Some(producer);
        Ok(wire)
    }

    fn fuse_activation(&mut self, data: OutletId, activation: Activation) -> Lowered<Wire> {
        let mut wire = self.wire(data)?;
        let producer = self.producer_node(&wire, activation.name())?;
        let node = &mut self.nodes[producer];
        let slot = match &mut node.op {
            Op::Conv1d(conv) => &mut conv.activation,
            Op::Dense(dense) => &mut dense.activation,
            Op::Flatten { .. } => return Err("activation after Flatten".into()),
        };
        if *slot != Activation::Identity {
            return Err(format!("{} after {} is not supported (one activation per layer)", activation.name(), slot.name()));
        }
        *slot = activation;
        // Nothing more can be fused once an activation ran.
        wire.producer = None;
        Ok(wire)
    }
}

fn shape_matches(wire: &Wire, shape: &[usize]) -> bool {
    let long: Vec<(Role, usize)> = wire.roles.iter().copied().zip(shape.iter().copied()).filter(|(r, _)| *r != Role::Unit).collect();
    match wire.value {
        Value::Sequence { len, channels } => long.iter().all(|&(r, d)| match r {
            Role::Time => d == len,
            Role::Channel => d == channels,
            _ => false,
        }),
        Value::Vector { len, .. } => long.iter().all(|&(r, d)| r == Role::Feature && d == len),
    }
}

fn problem(node: &str, op: &str, reason: String) -> Unsupported {
    Unsupported { node: onnx_name(node), op: op.to_string(), reason }
}

/// tract names the nodes it adds after the ONNX node they came from (`relu.low`, `conv.bias`, ...);
/// the ONNX name is what a user can find in Netron.
fn onnx_name(tract_name: &str) -> String {
    const TRACT_SUFFIXES: &[&str] = &[".low", ".high", ".bias", ".matmul", ".einsum", ".add", ".mul", ".reshape", ".kernel", ".ab"];
    let mut name = tract_name;
    for suffix in TRACT_SUFFIXES {
        if let Some(stripped) = name.strip_suffix(suffix) {
            name = stripped;
        }
    }
    name.to_string()
}

fn floats(tensor: &Tensor, what: &str) -> Lowered<tract_ndarray::ArrayD<f32>> {
    let cast = tensor.cast_to::<f32>().map_err(|e| format!("{what} is not convertible to f32: {e}"))?;
    let view = cast.to_plain_array_view::<f32>().map_err(|e| format!("{what}: {e}"))?;
    Ok(view.to_owned())
}

fn ndarray_from(values: Vec<f32>) -> tract_ndarray::ArrayD<f32> {
    let len = values.len();
    tract_ndarray::ArrayD::from_shape_vec(vec![len], values).expect("invariant: shape equals length")
}

/// A scalar, or a tensor with one element per feature (any number of size-1 axes), as a vector.
fn broadcast_vector(values: &tract_ndarray::ArrayD<f32>, features: usize) -> Option<Vec<f32>> {
    let flat: Vec<f32> = values.iter().copied().collect();
    match flat.len() {
        1 => Some(vec![flat[0]; features]),
        n if n == features => Some(flat),
        _ => None,
    }
}

fn check_finite(values: &[f32], what: &str) -> Lowered<()> {
    match values.iter().position(|v| !v.is_finite()) {
        None => Ok(()),
        Some(i) => Err(format!("{what} value {i} is {} (weights must be finite)", values[i])),
    }
}
