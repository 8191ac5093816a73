//! Pre-quantized models: a QDQ ONNX file (float ops between QuantizeLinear / DequantizeLinear, as
//! tf2onnx writes for an int8 .tflite and onnxruntime's `quantize_static` writes) is split into
//!
//! - the float model the quantization was made for (int8 weight and bias initializers replaced by
//!   their dequantized values, activation Q/DQ pairs removed), which the ordinary importer lowers
//!   into our IR, and
//! - [`FileQuantization`]: the file's own scales and zero points, and its exact integer weights and
//!   biases, per computing layer in execution order. The quantize stage builds the integer model
//!   from these instead of calibrating.
//!
//! Only what an int8 TFLite-style model needs is accepted: int8 symmetric weights (per tensor or per
//! output channel), int32 biases with zero point 0, int8 (or uint8) activations with one scale per
//! tensor, layout ops (Reshape, Transpose, ...) allowed between a QuantizeLinear and its
//! DequantizeLinear. Anything else is an error naming the tensor or node.

use std::collections::HashMap;

use tract_onnx::pb;
use tract_onnx::pb::tensor_proto::DataType;

/// Scale and zero point of one int8 tensor, as the file gives them (uint8 zero points are shifted
/// by -128, the same real values on int8 codes).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TensorQuant {
    pub scale: f32,
    pub zero_point: i32,
}

/// The file's quantization of one computing node (Conv, Gemm or MatMul).
#[derive(Debug, Clone, PartialEq)]
pub struct LayerQuant {
    /// ONNX node name (or its output tensor's, for unnamed nodes).
    pub node: String,
    /// One weight scale per output channel (a per-tensor scale is repeated).
    pub weight_scales: Vec<f32>,
    /// The int8 weights in the file's own layout (for the on-grid check).
    pub weight_count: usize,
    /// int32 bias values and their scales per output channel; `None` without a bias.
    pub bias: Option<(Vec<i32>, Vec<f32>)>,
    pub input: TensorQuant,
    /// The quantization after this node's bias and ReLU.
    pub output: TensorQuant,
}

/// What a QDQ file says about its quantization.
#[derive(Debug, Clone, PartialEq)]
pub struct FileQuantization {
    pub input: TensorQuant,
    /// Whether the file's input tensor itself is int8 (tf2onnx from a .tflite) rather than float
    /// followed by a QuantizeLinear.
    pub int8_input: bool,
    pub layers: Vec<LayerQuant>,
    /// Quantization of the final activation's output (a TFLite TANH's int8 output), if the file
    /// quantizes it.
    pub output: Option<TensorQuant>,
}

/// ONNX ops that only move int8 values around: allowed between a QuantizeLinear and its
/// DequantizeLinear.
const LAYOUT_OPS: &[&str] = &["Reshape", "Transpose", "Squeeze", "Unsqueeze", "Flatten", "Identity"];
/// ONNX ops whose weights the file must quantize.
const COMPUTING_OPS: &[&str] = &["Conv", "Gemm", "MatMul"];

/// Whether the graph holds any QuantizeLinear / DequantizeLinear node.
pub fn is_qdq(graph: &pb::GraphProto) -> bool {
    graph.node.iter().any(|n| matches!(n.op_type.as_str(), "QuantizeLinear" | "DequantizeLinear"))
}

/// An integer or float initializer's values.
#[derive(Debug, Clone)]
struct Constant {
    data_type: i32,
    dims: Vec<i64>,
    ints: Vec<i64>,
    floats: Vec<f32>,
}

fn decode(tensor: &pb::TensorProto) -> Result<Constant, String> {
    let name = &tensor.name;
    if let Some(d) = tensor.dims.iter().find(|&&d| d < 0) {
        return Err(format!("initializer `{name}` has a negative dimension {d} in shape {:?}", tensor.dims));
    }
    let count = tensor
        .dims
        .iter()
        .try_fold(1usize, |n, &d| usize::try_from(d).ok().and_then(|d| n.checked_mul(d)))
        .filter(|&n| n.checked_mul(8).is_some())
        .ok_or_else(|| format!("initializer `{name}` has an impossibly large shape {:?}", tensor.dims))?;
    let raw = &tensor.raw_data;
    let (mut ints, mut floats) = (Vec::new(), Vec::new());
    let dt = tensor.data_type;
    let bad_raw = |width: usize| format!("initializer `{name}` has {} raw bytes for {count} values of {width} bytes", raw.len());
    if dt == DataType::Float as i32 {
        floats = if raw.is_empty() {
            tensor.float_data.clone()
        } else {
            if raw.len() != 4 * count {
                return Err(bad_raw(4));
            }
            raw.chunks_exact(4).map(|b| f32::from_le_bytes([b[0], b[1], b[2], b[3]])).collect()
        };
    } else if dt == DataType::Int8 as i32 || dt == DataType::Uint8 as i32 {
        ints = if raw.is_empty() {
            tensor.int32_data.iter().map(|&v| v as i64).collect()
        } else {
            if raw.len() != count {
                return Err(bad_raw(1));
            }
            raw.iter().map(|&b| if dt == DataType::Int8 as i32 { b as i8 as i64 } else { b as i64 }).collect()
        };
    } else if dt == DataType::Int32 as i32 {
        ints = if raw.is_empty() {
            tensor.int32_data.iter().map(|&v| v as i64).collect()
        } else {
            if raw.len() != 4 * count {
                return Err(bad_raw(4));
            }
            raw.chunks_exact(4).map(|b| i32::from_le_bytes([b[0], b[1], b[2], b[3]]) as i64).collect()
        };
    } else if dt == DataType::Int64 as i32 {
        ints = if raw.is_empty() {
            tensor.int64_data.clone()
        } else {
            if raw.len() != 8 * count {
                return Err(bad_raw(8));
            }
            raw.chunks_exact(8).map(|b| i64::from_le_bytes([b[0], b[1], b[2], b[3], b[4], b[5], b[6], b[7]])).collect()
        };
    } else {
        return Err(format!("initializer `{name}` has ONNX data type {dt}, not float32, int8, uint8, int32 or int64"));
    }
    let found = ints.len().max(floats.len());
    if found != count {
        return Err(format!("initializer `{name}` holds {found} values for shape {:?}", tensor.dims));
    }
    Ok(Constant { data_type: dt, dims: tensor.dims.clone(), ints, floats })
}

fn float_initializer(name: &str, dims: &[i64], values: Vec<f32>) -> pb::TensorProto {
    pb::TensorProto { name: name.to_string(), dims: dims.to_vec(), data_type: DataType::Float as i32, float_data: values, ..Default::default() }
}

fn attribute_int(node: &pb::NodeProto, name: &str) -> Option<i64> {
    node.attribute.iter().find(|a| a.name == name).map(|a| a.i)
}

/// A node's data input (input 0), or an error naming the node.
fn data_input(node: &pb::NodeProto) -> Result<&str, String> {
    node.input.first().filter(|n| !n.is_empty()).map(String::as_str).ok_or_else(|| format!("{} `{}` has no input", node.op_type, Rewriter::node_label(node)))
}

/// A node's output 0, or an error naming the node.
fn first_output(node: &pb::NodeProto) -> Result<&str, String> {
    node.output.first().filter(|n| !n.is_empty()).map(String::as_str).ok_or_else(|| format!("{} `{}` has no output", node.op_type, Rewriter::node_label(node)))
}

/// A Q/DQ node's scale(s) and zero point(s), zero points shifted onto int8 codes.
struct Params {
    scales: Vec<f32>,
    zero_points: Vec<i64>,
}

struct Rewriter {
    constants: HashMap<String, Constant>,
    /// Tensor -> the tensor it is now an alias of (removed Q/DQ nodes pass values through).
    alias: HashMap<String, String>,
}

impl Rewriter {
    fn resolve<'a>(&'a self, mut name: &'a str) -> &'a str {
        while let Some(next) = self.alias.get(name) {
            name = next;
        }
        name
    }

    /// Records that tensor `output` of the Q/DQ node `label` passes `input` through, refusing what
    /// would make [`Rewriter::resolve`] loop: a tensor written twice, or a cycle of Q/DQ nodes.
    fn alias_to(&mut self, output: String, input: String, label: &str) -> Result<(), String> {
        if self.alias.contains_key(&output) {
            return Err(format!("`{label}`: tensor `{output}` is produced by more than one QuantizeLinear / DequantizeLinear"));
        }
        if self.resolve(&input) == output {
            return Err(format!("`{label}`: tensor `{output}` is computed from itself (a cycle of QuantizeLinear / DequantizeLinear nodes)"));
        }
        self.alias.insert(output, input);
        Ok(())
    }

    fn node_label(node: &pb::NodeProto) -> String {
        if node.name.is_empty() { node.output.first().cloned().unwrap_or_default() } else { node.name.clone() }
    }

    /// `activation`: the node (de)quantizes an activation, whose default zero point type is uint8.
    fn params(&self, node: &pb::NodeProto, activation: bool) -> Result<Params, String> {
        let label = Self::node_label(node);
        let scale = node.input.get(1).and_then(|n| self.constants.get(n)).ok_or_else(|| format!("{} `{label}`: its scale is not a constant", node.op_type))?;
        if scale.floats.is_empty() || scale.floats.iter().any(|s| !(s.is_finite() && *s > 0.0)) {
            return Err(format!("{} `{label}`: scales must be positive finite float32 values, found {:?}", node.op_type, &scale.floats[..scale.floats.len().min(4)]));
        }
        let zero_points = match node.input.get(2).filter(|n| !n.is_empty()) {
            // ONNX's default zero point is 0 of the tensor's type: uint8 for activations (code
            // -128 on int8), the integer type itself for constants.
            None if activation => vec![-128; scale.floats.len()],
            None => vec![0; scale.floats.len()],
            Some(name) => {
                let zp = self.constants.get(name).ok_or_else(|| format!("{} `{label}`: its zero point is not a constant", node.op_type))?;
                let unsigned = zp.data_type == DataType::Uint8 as i32;
                if !(unsigned || zp.data_type == DataType::Int8 as i32 || zp.data_type == DataType::Int32 as i32) {
                    return Err(format!("{} `{label}`: zero point type {} is not int8, uint8 or int32", node.op_type, zp.data_type));
                }
                zp.ints.iter().map(|&z| if unsigned { z - 128 } else { z }).collect()
            }
        };
        if zero_points.len() != scale.floats.len() {
            return Err(format!("{} `{label}`: {} scales but {} zero points", node.op_type, scale.floats.len(), zero_points.len()));
        }
        Ok(Params { scales: scale.floats.clone(), zero_points })
    }
}

fn per_tensor(params: &Params, what: &str) -> Result<TensorQuant, String> {
    match (params.scales.as_slice(), params.zero_points.as_slice()) {
        ([scale], [zero_point]) if (-128..=127).contains(zero_point) => Ok(TensorQuant { scale: *scale, zero_point: *zero_point as i32 }),
        ([_], [zero_point]) => Err(format!("{what}: zero point {zero_point} is outside int8")),
        (scales, _) => Err(format!("{what}: {} scales; activations must have one scale per tensor", scales.len())),
    }
}

/// Splits a QDQ model into its float model and the file's quantization.
pub fn split(proto: &pb::ModelProto) -> Result<(pb::ModelProto, FileQuantization), String> {
    let graph = proto.graph.as_ref().ok_or("the model has no graph")?;
    let mut rewriter = Rewriter { constants: HashMap::new(), alias: HashMap::new() };
    for tensor in &graph.initializer {
        rewriter.constants.insert(tensor.name.clone(), decode(tensor)?);
    }
    for node in graph.node.iter().filter(|n| n.op_type == "Constant") {
        if let (Some(out), Some(value)) = (node.output.first(), node.attribute.iter().find(|a| a.name == "value").and_then(|a| a.t.as_ref())) {
            let mut value = value.clone();
            value.name = out.clone();
            rewriter.constants.insert(out.clone(), decode(&value)?);
        }
    }

    // Pass 1: weights and biases (DequantizeLinear of a constant) become float initializers; the
    // integers are kept for the quantize stage.
    let mut dequantized: HashMap<String, (Constant, Params, i64)> = HashMap::new();
    let mut new_initializers = Vec::new();
    let mut activation_q: HashMap<String, TensorQuant> = HashMap::new();
    let mut activation_dq: Vec<(String, TensorQuant, String)> = Vec::new();
    let mut kept_nodes = Vec::new();
    for node in &graph.node {
        let label = Rewriter::node_label(node);
        let of_constant = node.input.first().is_some_and(|x| rewriter.constants.contains_key(x));
        match (node.op_type.as_str(), of_constant) {
            ("DequantizeLinear", true) => {
                let values = rewriter.constants.get(data_input(node)?).cloned().ok_or_else(|| format!("DequantizeLinear `{label}`: its input is not a constant"))?;
                let output = first_output(node)?;
                let params = rewriter.params(node, false)?;
                let rank = values.dims.len() as i64;
                let axis = attribute_int(node, "axis").unwrap_or(1);
                let axis = if axis < 0 { axis + rank } else { axis };
                let floats = dequantize(&values, &params, axis).map_err(|e| format!("DequantizeLinear `{label}`: {e}"))?;
                new_initializers.push(float_initializer(output, &values.dims, floats));
                dequantized.insert(output.to_string(), (values, params, axis));
            }
            ("QuantizeLinear", _) => {
                let params = rewriter.params(node, true)?;
                let (input, output) = (data_input(node)?.to_string(), first_output(node)?.to_string());
                let quant = per_tensor(&params, &format!("QuantizeLinear `{label}`"))?;
                activation_q.insert(input.clone(), quant);
                rewriter.alias_to(output, input, &label)?;
            }
            ("DequantizeLinear", false) => {
                let params = rewriter.params(node, true)?;
                let quant = per_tensor(&params, &format!("DequantizeLinear `{label}`"))?;
                let (input, output) = (data_input(node)?.to_string(), first_output(node)?.to_string());
                rewriter.alias_to(output, input.clone(), &label)?;
                activation_dq.push((input, quant, label));
            }
            ("Constant", _) => {}
            _ => kept_nodes.push(node.clone()),
        }
    }
    for node in &mut kept_nodes {
        for input in &mut node.input {
            *input = rewriter.resolve(input).to_string();
        }
    }
    let producer: HashMap<&str, &pb::NodeProto> = kept_nodes.iter().flat_map(|n| n.output.iter().map(move |o| (o.as_str(), n))).collect();
    let consumers = |tensor: &str| -> Vec<&pb::NodeProto> { kept_nodes.iter().filter(|n| n.input.iter().any(|i| i == tensor)).collect() };

    // The graph input (float, or int8 as tf2onnx leaves a .tflite's).
    let initializer_names: std::collections::HashSet<&str> = graph.initializer.iter().map(|i| i.name.as_str()).collect();
    let inputs: Vec<&pb::ValueInfoProto> = graph.input.iter().filter(|i| !initializer_names.contains(i.name.as_str())).collect();
    let [input] = inputs.as_slice() else {
        return Err(format!("the model must have exactly one input (a scan), it has {}", inputs.len()));
    };
    let input_elem = match input.r#type.as_ref().and_then(|t| t.value.as_ref()) {
        Some(pb::type_proto::Value::TensorType(t)) => t.elem_type,
        _ => return Err(format!("input `{}` is not a tensor", input.name)),
    };
    let int8_input = input_elem == DataType::Int8 as i32 || input_elem == DataType::Uint8 as i32;

    // Where an int8 value came from: back through layout ops to a QuantizeLinear's input or the
    // graph input.
    // Bounded by the node count, so a (malformed) cycle of layout ops cannot hang us.
    let origin = |tensor: &str| -> String {
        let mut tensor = tensor.to_string();
        for _ in 0..kept_nodes.len() {
            match producer.get(tensor.as_str()).filter(|n| LAYOUT_OPS.contains(&n.op_type.as_str())).and_then(|n| n.input.first()) {
                Some(input) => tensor = input.clone(),
                None => break,
            }
        }
        tensor
    };
    // Every DequantizeLinear of an activation must read back what its QuantizeLinear wrote.
    let mut tensor_quant: HashMap<String, TensorQuant> = activation_q.clone();
    for (tensor, quant, label) in &activation_dq {
        let resolved = rewriter.resolve(tensor).to_string();
        let from = origin(&resolved);
        match tensor_quant.get(&from) {
            Some(q) if q == quant => {}
            Some(q) => {
                return Err(format!(
                    "DequantizeLinear `{label}` reads tensor `{from}` with scale {:e} / zero point {}, but it was quantized with {:e} / {}: requantizing between layers is not supported",
                    quant.scale, quant.zero_point, q.scale, q.zero_point
                ))
            }
            None if from == input.name && int8_input => {
                tensor_quant.insert(from, *quant);
            }
            None => return Err(format!("DequantizeLinear `{label}` reads `{from}`, which no QuantizeLinear produced")),
        }
    }
    let input_quant = *tensor_quant.get(&input.name).ok_or_else(|| format!("input `{}` is never quantized (no QuantizeLinear / DequantizeLinear on it)", input.name))?;

    // Per computing node: weights, bias, input and output quantization.
    let mut layers = Vec::new();
    for node in kept_nodes.iter().filter(|n| COMPUTING_OPS.contains(&n.op_type.as_str())) {
        let label = Rewriter::node_label(node);
        let weight_name = node.input.get(1).ok_or_else(|| format!("{} `{label}` has no weight input", node.op_type))?;
        let (weights, weight_params, axis) = dequantized
            .get(weight_name)
            .ok_or_else(|| format!("{} `{label}`: weight `{weight_name}` is not a DequantizeLinear of an int8 initializer; the file is not fully quantized", node.op_type))?;
        if weights.data_type != DataType::Int8 as i32 {
            return Err(format!("{} `{label}`: weights `{weight_name}` must be int8 (ONNX type 3), found type {}", node.op_type, weights.data_type));
        }
        if weight_params.zero_points.iter().any(|&z| z != 0) {
            return Err(format!("{} `{label}`: weights `{weight_name}` have non-zero zero points; only symmetric int8 weights are supported", node.op_type));
        }
        let channel_axis = match node.op_type.as_str() {
            "Conv" => 0,
            "Gemm" if attribute_int(node, "transB").unwrap_or(0) != 0 => 0,
            _ => weights.dims.len() as i64 - 1,
        };
        let out_channels = usize::try_from(channel_axis)
            .ok()
            .and_then(|axis| weights.dims.get(axis))
            .and_then(|&d| usize::try_from(d).ok())
            .ok_or_else(|| format!("{} `{label}`: weights `{weight_name}` of shape {:?} have no output-channel axis {channel_axis}", node.op_type, weights.dims))?;
        let output_name = first_output(node)?;
        let weight_scales = match weight_params.scales.as_slice() {
            [single] => vec![*single; out_channels],
            scales if scales.len() == out_channels && *axis == channel_axis => scales.to_vec(),
            scales => {
                return Err(format!(
                    "{} `{label}`: {} weight scales on axis {axis}; expected one per tensor or one per output channel (axis {channel_axis}, {out_channels} channels)",
                    node.op_type,
                    scales.len()
                ))
            }
        };
        let bias_name = match node.op_type.as_str() {
            "MatMul" => {
                let users = consumers(output_name);
                match users.as_slice() {
                    [add] if add.op_type == "Add" => add.input.iter().find(|i| *i != output_name).cloned(),
                    _ => None,
                }
            }
            _ => node.input.get(2).filter(|n| !n.is_empty()).cloned(),
        };
        let bias = match bias_name {
            None => None,
            Some(name) => {
                let (values, params, _) = dequantized
                    .get(&name)
                    .ok_or_else(|| format!("{} `{label}`: bias `{name}` is not a DequantizeLinear of an int32 initializer", node.op_type))?;
                if values.data_type != DataType::Int32 as i32 || params.zero_points.iter().any(|&z| z != 0) {
                    return Err(format!("{} `{label}`: bias `{name}` must be int32 with zero point 0", node.op_type));
                }
                let scales = match params.scales.as_slice() {
                    [single] => vec![*single; out_channels],
                    scales => scales.to_vec(),
                };
                if values.ints.len() != out_channels || scales.len() != out_channels {
                    return Err(format!("{} `{label}`: bias `{name}` has {} values for {out_channels} output channels", node.op_type, values.ints.len()));
                }
                Some((values.ints.iter().map(|&v| v as i32).collect(), scales))
            }
        };
        let data = origin(data_input(node)?);
        let input = *tensor_quant.get(&data).ok_or_else(|| format!("{} `{label}`: its input `{data}` is not quantized", node.op_type))?;
        // Forward through the fused bias Add and ReLU to the tensor the file quantizes.
        // At most a bias Add and a ReLU follow (a bound keeps a malformed cycle from hanging us).
        let mut tensor = output_name.to_string();
        let mut output = None;
        for _ in 0..=kept_nodes.len() {
            if let Some(q) = activation_q.get(&tensor) {
                output = Some(*q);
                break;
            }
            let users = consumers(&tensor);
            match users.as_slice() {
                [next] if matches!(next.op_type.as_str(), "Add" | "Relu") => tensor = first_output(next)?.to_string(),
                _ => break,
            }
        }
        let output = output.ok_or_else(|| format!("{} `{label}`: its output `{tensor}` is not quantized (no QuantizeLinear after its bias and ReLU)", node.op_type))?;
        layers.push(LayerQuant { node: label, weight_scales, weight_count: weights.ints.len(), bias, input, output });
    }
    if layers.is_empty() {
        return Err("the QDQ model has no Conv, Gemm or MatMul node".into());
    }

    // The float model: same nodes minus Q/DQ, dequantized initializers, float input and output.
    let used: std::collections::HashSet<&str> = kept_nodes.iter().flat_map(|n| n.input.iter().map(|s| s.as_str())).collect();
    let mut float_graph = graph.clone();
    float_graph.node = kept_nodes.clone();
    // Intermediate shape annotations describe the int8 tensors that are gone (and may carry a
    // symbolic batch that contradicts the fixed one we compile for).
    float_graph.value_info.clear();
    float_graph.initializer = graph
        .initializer
        .iter()
        .filter(|i| used.contains(i.name.as_str()) && !dequantized.contains_key(&i.name))
        .cloned()
        .chain(new_initializers.into_iter().filter(|i| used.contains(i.name.as_str())))
        .collect();
    for value in float_graph.input.iter_mut().filter(|v| v.name == input.name) {
        set_float(value);
    }
    let mut output_quant = None;
    for value in &mut float_graph.output {
        let resolved = rewriter.resolve(&value.name).to_string();
        if resolved != value.name {
            output_quant = activation_q.get(&resolved).copied();
            value.name = resolved;
        }
        set_float(value);
    }
    // The last layer's own output quantization is in `layers`; a separate output quantization only
    // exists after a final activation (tanh).
    if output_quant == layers.last().map(|l| l.output) {
        output_quant = None;
    }
    let mut float_model = proto.clone();
    float_model.graph = Some(float_graph);
    Ok((float_model, FileQuantization { input: input_quant, int8_input, layers, output: output_quant }))
}

fn set_float(value: &mut pb::ValueInfoProto) {
    if let Some(pb::type_proto::Value::TensorType(t)) = value.r#type.as_mut().and_then(|t| t.value.as_mut()) {
        t.elem_type = DataType::Float as i32;
    }
}

/// `scale[c] * (q - zero_point[c])` along `axis` (one scale: per tensor).
fn dequantize(values: &Constant, params: &Params, axis: i64) -> Result<Vec<f32>, String> {
    if values.data_type == DataType::Float as i32 {
        return Err("it dequantizes a float32 initializer (QuantizeLinear's output types are int8, uint8 and int32)".into());
    }
    if let ([s], [z]) = (params.scales.as_slice(), params.zero_points.as_slice()) {
        return Ok(values.ints.iter().map(|&q| (*s as f64 * (q as f64 - *z as f64)) as f32).collect());
    }
    // `decode` checked that the dims are non-negative and their product fits.
    let dims: Vec<usize> = values.dims.iter().map(|&d| usize::try_from(d).unwrap_or(0)).collect();
    let axis = usize::try_from(axis).ok().filter(|a| *a < dims.len()).ok_or_else(|| format!("axis {axis} is outside a rank-{} tensor", dims.len()))?;
    let along = dims[axis];
    if along != params.scales.len() || params.zero_points.len() != along {
        return Err(format!("{} scales for {along} entries along axis {axis}", params.scales.len()));
    }
    let inner: usize = dims[axis + 1..].iter().product::<usize>().max(1);
    Ok(values
        .ints
        .iter()
        .enumerate()
        .map(|(i, &q)| {
            let c = (i / inner) % along;
            (params.scales[c] as f64 * (q as f64 - params.zero_points[c] as f64)) as f32
        })
        .collect())
}

#[cfg(test)]
mod tests {
    use super::*;
    use prost::Message;

    fn fixture() -> pb::ModelProto {
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../models/quantized/tinylidarnet_s_int8_qdq.onnx");
        pb::ModelProto::decode(std::fs::read(path).expect("fixture exists").as_slice()).expect("fixture decodes")
    }

    fn graph_mut(model: &mut pb::ModelProto) -> &mut pb::GraphProto {
        model.graph.as_mut().expect("fixture has a graph")
    }

    /// The initializer feeding input `slot` of the first node of type `op` whose input 0 satisfies
    /// `pick`.
    fn initializer_of<'m>(model: &'m mut pb::ModelProto, op: &str, pick: impl Fn(&pb::NodeProto, &[pb::TensorProto]) -> bool, slot: usize) -> &'m mut pb::TensorProto {
        let graph = graph_mut(model);
        let name = graph.node.iter().find(|n| n.op_type == op && pick(n, &graph.initializer)).expect("node exists").input[slot].clone();
        graph.initializer.iter_mut().find(|i| i.name == name).expect("initializer exists")
    }

    fn is_weight(node: &pb::NodeProto, inits: &[pb::TensorProto]) -> bool {
        inits.iter().any(|i| i.name == node.input[0] && i.data_type == DataType::Int8 as i32 && i.dims.len() > 1)
    }

    #[test]
    fn the_fixture_splits_into_nine_layers_with_an_int8_input() {
        let (float, file) = split(&fixture()).expect("splits");
        assert_eq!(file.layers.len(), 9);
        assert!(file.int8_input);
        assert_eq!(file.input, TensorQuant { scale: 10.0 / 255.0, zero_point: -128 });
        assert_eq!(file.output, Some(TensorQuant { scale: 1.0 / 128.0, zero_point: 0 }));
        let graph = float.graph.unwrap();
        assert!(!is_qdq(&graph), "no Q/DQ left in the float model");
        assert!(graph.initializer.iter().all(|i| i.data_type == DataType::Float as i32 || i.data_type == DataType::Int64 as i32));
    }

    #[test]
    fn asymmetric_weights_are_rejected_by_name() {
        let mut model = fixture();
        let zero_point = initializer_of(&mut model, "DequantizeLinear", is_weight, 2);
        zero_point.raw_data.clear();
        zero_point.int32_data = vec![3; zero_point.dims.iter().product::<i64>().max(1) as usize];
        let error = split(&model).unwrap_err();
        assert!(error.contains("non-zero zero points") && error.contains("weights"), "{error}");
    }

    #[test]
    fn requantizing_between_layers_is_rejected() {
        let mut model = fixture();
        // The DequantizeLinear after the first conv's QuantizeLinear reads a different scale.
        let graph = graph_mut(&mut model);
        let q = graph.node.iter().find(|n| n.op_type == "QuantizeLinear").expect("a QuantizeLinear").output[0].clone();
        let dq = graph.node.iter_mut().find(|n| n.op_type == "DequantizeLinear" && n.input[0] == q).expect("its DequantizeLinear");
        dq.input[1] = "const_33".into(); // the input scale, 10/255, not the conv output's
        let error = split(&model).unwrap_err();
        assert!(error.contains("requantizing between layers is not supported"), "{error}");
    }

    #[test]
    fn float_weights_are_not_a_prequantized_model() {
        let mut model = fixture();
        // Replace the first conv weight's DequantizeLinear by an Identity of a float initializer.
        let graph = graph_mut(&mut model);
        let index = graph.node.iter().position(|n| n.op_type == "DequantizeLinear" && is_weight(n, &graph.initializer)).unwrap();
        let output = graph.node[index].output[0].clone();
        graph.node.remove(index);
        graph.initializer.push(float_initializer(&output, &[64, 64, 1, 3], vec![0.0; 64 * 64 * 3]));
        let error = split(&model).unwrap_err();
        assert!(error.contains("is not a DequantizeLinear of an int8 initializer"), "{error}");
    }

    #[test]
    fn non_positive_scales_are_rejected() {
        let mut model = fixture();
        let scale = initializer_of(&mut model, "DequantizeLinear", is_weight, 1);
        let count = scale.dims.iter().product::<i64>().max(1) as usize;
        scale.raw_data = [0.0f32].repeat(count).iter().flat_map(|v| v.to_le_bytes()).collect();
        let error = split(&model).unwrap_err();
        assert!(error.contains("scales must be positive finite"), "{error}");
    }
}
