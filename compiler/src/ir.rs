//! The compiler's own intermediate representation: a chain of fixed-shape layers.
//!
//! TinyLidarNet and the MLP baselines are chains (every layer consumes the previous layer's output),
//! so the IR is an arena of [`Node`]s in execution order, addressed by [`NodeId`]. Every tensor is
//! laid out channels-last: a sequence of `len` positions with `channels` values each, stored as
//! `[position][channel]`. In that layout a stride-s Conv1d output is one contiguous dot product per
//! output value, and Flatten is free (the data is already in flatten order).
//!
//! Weights are stored in the order the generated code reads them:
//! - Conv1d: `[out_channel][kernel_tap][in_channel]`, i.e. one contiguous row per output channel
//!   that lines up with a contiguous input window.
//! - Dense: `[out_feature][in_feature]`, where `in_feature` follows our channels-last flatten order.

use std::fmt;

/// Index of a node in [`Graph::nodes`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct NodeId(pub usize);

impl fmt::Display for NodeId {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "#{}", self.0)
    }
}

/// Shape of an activation tensor (batch is always 1 and not stored).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Shape {
    /// A sequence of `len` positions with `channels` values each, stored `[len][channels]`.
    Sequence { len: usize, channels: usize },
    /// A flat feature vector.
    Vector { len: usize },
}

impl Shape {
    /// `(positions, channels)`: a vector is `len` positions of one channel.
    pub fn positions_and_channels(&self) -> (usize, usize) {
        match *self {
            Shape::Sequence { len, channels } => (len, channels),
            Shape::Vector { len } => (len, 1),
        }
    }

    /// Number of scalar values in the tensor.
    pub fn elements(&self) -> usize {
        match *self {
            Shape::Sequence { len, channels } => len * channels,
            Shape::Vector { len } => len,
        }
    }
}

impl fmt::Display for Shape {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            Shape::Sequence { len, channels } => write!(f, "{len}x{channels}"),
            Shape::Vector { len } => write!(f, "{len}"),
        }
    }
}

/// Activation fused into the layer that precedes it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum Activation {
    #[default]
    Identity,
    Relu,
    Tanh,
}

impl Activation {
    /// Applies the activation to one value (reference semantics for interpreters).
    pub fn apply(self, x: f32) -> f32 {
        match self {
            Activation::Identity => x,
            Activation::Relu => x.max(0.0),
            Activation::Tanh => x.tanh(),
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            Activation::Identity => "identity",
            Activation::Relu => "relu",
            Activation::Tanh => "tanh",
        }
    }
}

/// A 1D convolution with valid padding over a channels-last sequence.
#[derive(Debug, Clone, PartialEq)]
pub struct Conv1d {
    pub in_len: usize,
    pub in_channels: usize,
    pub out_channels: usize,
    pub kernel: usize,
    pub stride: usize,
    pub dilation: usize,
    /// `[out_channel][kernel_tap][in_channel]`.
    pub weight: Vec<f32>,
    /// `[out_channel]`.
    pub bias: Vec<f32>,
    pub activation: Activation,
}

impl Conv1d {
    /// Output length with valid padding: `(in_len - dilation * (kernel - 1) - 1) / stride + 1`.
    pub fn out_len(&self) -> usize {
        conv_out_len(self.in_len, self.kernel, self.stride, self.dilation).unwrap_or(0)
    }

    /// Length of one weight row (one output channel): `kernel * in_channels`.
    pub fn row_len(&self) -> usize {
        self.kernel * self.in_channels
    }
}

/// Output length of a valid-padding convolution, `None` when the kernel does not fit the input.
pub fn conv_out_len(in_len: usize, kernel: usize, stride: usize, dilation: usize) -> Option<usize> {
    if kernel == 0 || stride == 0 || dilation == 0 {
        return None;
    }
    let span = dilation.checked_mul(kernel - 1)?.checked_add(1)?;
    if span > in_len {
        return None;
    }
    Some((in_len - span) / stride + 1)
}

/// A fully connected layer.
#[derive(Debug, Clone, PartialEq)]
pub struct Dense {
    pub in_features: usize,
    pub out_features: usize,
    /// `[out_feature][in_feature]`.
    pub weight: Vec<f32>,
    /// `[out_feature]`.
    pub bias: Vec<f32>,
    pub activation: Activation,
}

/// The closed set of layers the compiler knows. Adding one makes every `match` list the places
/// (report, interpreter, code generator, quantizer) that must handle it.
#[derive(Debug, Clone, PartialEq)]
pub enum Op {
    Conv1d(Conv1d),
    /// Reinterprets a `len x channels` sequence as a vector; free in channels-last layout.
    Flatten { len: usize, channels: usize },
    Dense(Dense),
}

impl Op {
    pub fn kind(&self) -> &'static str {
        match self {
            Op::Conv1d(_) => "Conv1d",
            Op::Flatten { .. } => "Flatten",
            Op::Dense(_) => "Dense",
        }
    }

    pub fn output_shape(&self) -> Shape {
        match self {
            Op::Conv1d(conv) => Shape::Sequence { len: conv.out_len(), channels: conv.out_channels },
            Op::Flatten { len, channels } => Shape::Vector { len: len * channels },
            Op::Dense(dense) => Shape::Vector { len: dense.out_features },
        }
    }

    /// Trainable parameters (weights and biases).
    pub fn params(&self) -> usize {
        match self {
            Op::Conv1d(conv) => conv.weight.len() + conv.bias.len(),
            Op::Flatten { .. } => 0,
            Op::Dense(dense) => dense.weight.len() + dense.bias.len(),
        }
    }

    /// Multiply-accumulates per inference, as the TinyLidarNet paper counts them (bias adds and
    /// activations are not counted).
    pub fn macs(&self) -> usize {
        match self {
            Op::Conv1d(conv) => conv.out_len() * conv.out_channels * conv.kernel * conv.in_channels,
            Op::Flatten { .. } => 0,
            Op::Dense(dense) => dense.in_features * dense.out_features,
        }
    }

    pub fn activation(&self) -> Activation {
        match self {
            Op::Conv1d(conv) => conv.activation,
            Op::Flatten { .. } => Activation::Identity,
            Op::Dense(dense) => dense.activation,
        }
    }
}

/// One layer with the name of the ONNX node it came from (for reports and errors).
#[derive(Debug, Clone, PartialEq)]
pub struct Node {
    pub name: String,
    pub input: Shape,
    pub op: Op,
}

impl Node {
    pub fn output(&self) -> Shape {
        self.op.output_shape()
    }
}

/// Where a graph came from; recorded in reports and in the generated module's header.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Source {
    /// File name of the ONNX model (no directories, so outputs do not depend on where it lives).
    pub file_name: String,
    /// Lower-case hex sha256 of the ONNX file's bytes.
    pub sha256: String,
    /// ONNX input and output names, for messages.
    pub input_name: String,
    pub output_name: String,
    /// The ONNX input shape with the batch fixed to 1, e.g. `[1, 1081, 1]`.
    pub input_shape: Vec<usize>,
    /// `metadata_props` of the ONNX model, in file order.
    pub metadata: Vec<(String, String)>,
}

/// A whole model: input shape, layers in execution order, source information and the metadata a
/// driver needs (scan layout, output maps).
#[derive(Debug, Clone, PartialEq)]
pub struct Graph {
    pub source: Source,
    pub metadata: crate::metadata::Metadata,
    pub input: Shape,
    pub nodes: Vec<Node>,
}

impl Graph {
    pub fn output(&self) -> Shape {
        self.nodes.last().map_or(self.input, Node::output)
    }

    pub fn node(&self, id: NodeId) -> &Node {
        &self.nodes[id.0]
    }

    pub fn ids(&self) -> impl Iterator<Item = NodeId> {
        (0..self.nodes.len()).map(NodeId)
    }

    /// Re-resolves the metadata with command-line overrides (`key`, `value`) on top of the model's.
    pub fn with_metadata_overrides(mut self, overrides: &[(String, String)]) -> Result<Graph, crate::metadata::MetadataError> {
        self.metadata = crate::metadata::Metadata::resolve(self.input.elements(), &self.source.metadata, overrides)?;
        Ok(self)
    }

    pub fn params(&self) -> usize {
        self.nodes.iter().map(|n| n.op.params()).sum()
    }

    pub fn macs(&self) -> usize {
        self.nodes.iter().map(|n| n.op.macs()).sum()
    }

    /// Checks the internal invariants every later stage relies on. The importer only produces valid
    /// graphs; this guards graphs built by hand (tests, future importers).
    pub fn validate(&self) -> Result<(), String> {
        let mut shape = self.input;
        for node in &self.nodes {
            if node.input != shape {
                return Err(format!("node {} expects input {} but receives {}", node.name, node.input, shape));
            }
            match (&node.op, shape) {
                (Op::Conv1d(conv), Shape::Sequence { len, channels }) => {
                    if conv.in_len != len || conv.in_channels != channels {
                        return Err(format!("node {}: conv geometry does not match its input", node.name));
                    }
                    if conv_out_len(len, conv.kernel, conv.stride, conv.dilation).is_none() {
                        return Err(format!("node {}: kernel does not fit the input", node.name));
                    }
                    if conv.weight.len() != conv.out_channels * conv.row_len() || conv.bias.len() != conv.out_channels {
                        return Err(format!("node {}: conv weight or bias length is wrong", node.name));
                    }
                }
                (Op::Flatten { len, channels }, Shape::Sequence { len: l, channels: c }) => {
                    if *len != l || *channels != c {
                        return Err(format!("node {}: flatten geometry does not match its input", node.name));
                    }
                }
                (Op::Dense(dense), Shape::Vector { len }) => {
                    if dense.in_features != len
                        || dense.weight.len() != dense.in_features * dense.out_features
                        || dense.bias.len() != dense.out_features
                    {
                        return Err(format!("node {}: dense geometry does not match its input", node.name));
                    }
                }
                (op, shape) => return Err(format!("node {}: {} cannot take a {} input", node.name, op.kind(), shape)),
            }
            shape = node.output();
        }
        if !matches!(shape, Shape::Vector { .. }) {
            return Err(format!("the model output must be a vector, found {shape}"));
        }
        Ok(())
    }
}

/// Reference fp32 evaluation of the IR, in the obvious loop order. Used to cross-check the importer
/// against tract and as the float side of quantization.
pub fn evaluate(graph: &Graph, input: &[f32]) -> Vec<f32> {
    let mut x = input.to_vec();
    for node in &graph.nodes {
        x = preactivation(&node.op, &x);
        let activation = node.op.activation();
        x.iter_mut().for_each(|v| *v = activation.apply(*v));
    }
    x
}

/// One layer's output before its fused activation (what calibration needs for a final tanh).
pub fn preactivation(op: &Op, x: &[f32]) -> Vec<f32> {
    match op {
        Op::Conv1d(conv) => {
            let out_len = conv.out_len();
            let mut y = vec![0.0; out_len * conv.out_channels];
            for t in 0..out_len {
                for oc in 0..conv.out_channels {
                    let mut acc = conv.bias[oc];
                    for k in 0..conv.kernel {
                        let pos = t * conv.stride + k * conv.dilation;
                        for ic in 0..conv.in_channels {
                            acc += x[pos * conv.in_channels + ic] * conv.weight[(oc * conv.kernel + k) * conv.in_channels + ic];
                        }
                    }
                    y[t * conv.out_channels + oc] = acc;
                }
            }
            y
        }
        Op::Flatten { .. } => x.to_vec(),
        Op::Dense(dense) => (0..dense.out_features)
            .map(|o| {
                let row = &dense.weight[o * dense.in_features..(o + 1) * dense.in_features];
                row.iter().zip(x).fold(dense.bias[o], |acc, (w, v)| acc + w * v)
            })
            .collect(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Output lengths of the paper's TinyLidarNet L convolutions, worked by hand:
    /// (1081-10)/4+1 = 268, (268-8)/4+1 = 66, (66-4)/2+1 = 32, 32-3+1 = 30, 30-3+1 = 28.
    #[test]
    fn conv_output_lengths_follow_valid_padding() {
        let table = [
            (1081, 10, 4, 1, Some(268)),
            (268, 8, 4, 1, Some(66)),
            (66, 4, 2, 1, Some(32)),
            (32, 3, 1, 1, Some(30)),
            (30, 3, 1, 1, Some(28)),
            (10, 3, 1, 2, Some(6)), // span 5: positions 0..=5
            (4, 5, 1, 1, None),     // kernel longer than input
            (4, 2, 0, 1, None),     // zero stride
        ];
        for (len, kernel, stride, dilation, expected) in table {
            assert_eq!(conv_out_len(len, kernel, stride, dilation), expected, "len {len} k {kernel} s {stride} d {dilation}");
        }
    }

    #[test]
    fn evaluate_matches_hand_computed_conv_and_dense() {
        // Input 4x1 = [1, 2, 3, 4]; conv k2 s2 one channel, weights [1, -1], bias 0.5:
        // t0: 1 - 2 + 0.5 = -0.5 -> relu 0; t1: 3 - 4 + 0.5 = -0.5 -> 0. Make the second tap +1 instead:
        // t0: 1 + 2 + 0.5 = 3.5, t1: 3 + 4 + 0.5 = 7.5. Dense [2 -> 1] weights [1, -0.5], bias 1:
        // 3.5 - 3.75 + 1 = 0.75.
        let conv = Conv1d {
            in_len: 4,
            in_channels: 1,
            out_channels: 1,
            kernel: 2,
            stride: 2,
            dilation: 1,
            weight: vec![1.0, 1.0],
            bias: vec![0.5],
            activation: Activation::Relu,
        };
        let graph = Graph {
            metadata: crate::metadata::Metadata::resolve(4, &[], &[]).expect("defaults resolve"),
            source: Source {
                file_name: "hand.onnx".into(),
                sha256: String::new(),
                input_name: "x".into(),
                output_name: "y".into(),
                input_shape: vec![1, 4, 1],
                metadata: vec![],
            },
            input: Shape::Sequence { len: 4, channels: 1 },
            nodes: vec![
                Node { name: "conv".into(), input: Shape::Sequence { len: 4, channels: 1 }, op: Op::Conv1d(conv) },
                Node { name: "flatten".into(), input: Shape::Sequence { len: 2, channels: 1 }, op: Op::Flatten { len: 2, channels: 1 } },
                Node {
                    name: "dense".into(),
                    input: Shape::Vector { len: 2 },
                    op: Op::Dense(Dense {
                        in_features: 2,
                        out_features: 1,
                        weight: vec![1.0, -0.5],
                        bias: vec![1.0],
                        activation: Activation::Identity,
                    }),
                },
            ],
        };
        graph.validate().expect("hand-built graph is valid");
        assert_eq!(evaluate(&graph, &[1.0, 2.0, 3.0, 4.0]), vec![0.75]);
        assert_eq!(graph.params(), 3 + 3);
        assert_eq!(graph.macs(), 2 * 2 + 2);
    }
}
