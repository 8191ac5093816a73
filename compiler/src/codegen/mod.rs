//! Code generation: a memory [`Plan`] becomes one standalone Rust module.
//!
//! Tokens are built with `quote`, parsed into a `syn::File` and printed with prettyplease. One
//! `emit_*` function per construct; numbers become tokens only in [`helpers`]. The emitted module
//! uses `core` only (no alloc, no std, no unsafe), keeps weights in `static` arrays (flash on an MCU)
//! and runs fixed-shape loops whose bounds are named constants.

pub mod helpers;
pub mod int8;
mod math;

use proc_macro2::{Ident, Span, TokenStream};
use quote::quote;

use crate::ir::{Activation, Conv1d, Dense, Node, NodeId, Op, Source};
use crate::metadata::{Entry, Metadata, Origin};
use crate::plan::{Location, Plan, Step};
use crate::report::Report;
pub use helpers::WeightText;
use helpers::{f32_array, f32_vector, usize_literal};

/// Code generation options.
#[derive(Debug, Clone, Default)]
pub struct Options {
    pub weights: WeightText,
}

/// The generated module: its syntax tree and its printed text.
#[derive(Clone)]
pub struct Module {
    pub file: syn::File,
    pub text: String,
}

impl std::fmt::Debug for Module {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Module").field("text_len", &self.text.len()).finish_non_exhaustive()
    }
}

/// Errors of the code generator. They indicate a compiler bug, not bad user input: the plan was
/// validated before it got here.
#[derive(Debug, thiserror::Error)]
pub enum CodegenError {
    #[error("generated tokens do not parse as a Rust file ({0}); this is a tinylidar bug, please report it")]
    Parse(#[from] syn::Error),
    #[error("cannot generate code: {what}")]
    Unsupported { what: String },
}

/// Generates the module for `plan`.
pub fn generate(plan: &Plan, report: &Report, options: &Options) -> Result<Module, CodegenError> {
    let names = LayerNames::new(plan);
    let header = emit_header(plan, report, &names);
    let consts = emit_model_consts(plan, report);
    let metadata = emit_metadata(&plan.graph.metadata);
    let scratch = emit_scratch(plan);
    let predict = emit_predict(plan, &names);
    let layers = plan.steps.iter().map(|step| emit_layer(plan.graph.node(step.node), &names.of(step.node), options));
    let helpers = math::emit_helpers(plan);
    let tokens = quote! {
        #header
        #consts
        #metadata
        #scratch
        #predict
        #(#layers)*
        #helpers
    };
    let file: syn::File = syn::parse2(tokens)?;
    let text = prettyplease::unparse(&file);
    Ok(Module { file, text })
}

/// Per-node identifiers: `conv1`, `conv2`, `flatten1`, `dense1`, ... counted per kind, so the
/// names match how people describe these networks.
struct LayerNames(Vec<String>);

impl LayerNames {
    fn new(plan: &Plan) -> Self {
        let mut counts = std::collections::HashMap::new();
        let names = plan
            .graph
            .nodes
            .iter()
            .map(|node| {
                let kind = match node.op {
                    Op::Conv1d(_) => "conv",
                    Op::Flatten { .. } => "flatten",
                    Op::Dense(_) => "dense",
                };
                let count = counts.entry(kind).or_insert(0usize);
                *count += 1;
                format!("{kind}{count}")
            })
            .collect();
        LayerNames(names)
    }

    fn of(&self, id: NodeId) -> String {
        self.0[id.0].clone()
    }
}

pub(crate) fn ident(name: &str) -> Ident {
    Ident::new(name, Span::call_site())
}

pub(crate) fn const_ident(layer: &str, what: &str) -> Ident {
    ident(&format!("{}_{}", layer.to_ascii_uppercase(), what))
}

pub(crate) fn doc_lines(lines: &[String]) -> TokenStream {
    let lines = lines.iter().map(|line| {
        let line = if line.is_empty() { String::new() } else { format!(" {line}") };
        quote! { #![doc = #line] }
    });
    quote! { #(#lines)* }
}

fn emit_header(plan: &Plan, report: &Report, names: &LayerNames) -> TokenStream {
    let source = &plan.graph.source;
    let mut lines = vec![
        format!("{} compiled by tinylidar-compile {}: do not edit by hand.", source.file_name, env!("CARGO_PKG_VERSION")),
        String::new(),
        format!("- Source model: `{}`, sha256 `{}`", source.file_name, source.sha256),
        format!(
            "- Input `{}`: {} positions x {} channels, channels-last (`[position][channel]`); output `{}`: {} values",
            source.input_name,
            report.input_len,
            report.input_channels,
            source.output_name,
            report.output_len
        ),
        format!("- Parameters: {}; multiply-accumulates per inference: {}", report.params, report.macs),
        format!(
            "- RAM: {} B of scratch (the caller's [`Scratch`]) + {} B input + {} B output",
            report.scratch_bytes, report.input_bytes, report.output_bytes
        ),
        format!("- Flash: {} B of weights in `static` arrays, plus code", report.weight_bytes),
        "- Precision: fp32, the same maths as the ONNX model; only the summation order differs.".to_string(),
        String::new(),
        "Layers:".to_string(),
        String::new(),
        "| layer | op | input | output | params | MACs |".to_string(),
        "|---|---|---|---|---|---|".to_string(),
    ];
    for (id, layer) in plan.graph.ids().zip(&report.layers) {
        lines.push(format!(
            "| {} | {} | {} | {} | {} | {} |",
            names.of(id),
            layer.op,
            layer.input,
            layer.output,
            layer.params,
            layer.macs
        ));
    }
    lines.extend([
        String::new(),
        "Uses `core` only: no heap, no std, no unsafe. Call [`predict`] with a scan and a [`Scratch`]".to_string(),
        "the caller owns (put it in a `static` cell on an MCU: it is too large for a small stack).".to_string(),
    ]);
    let docs = doc_lines(&lines);
    quote! {
        #docs
        #![forbid(unsafe_code)]
        #![allow(clippy::excessive_precision, clippy::unreadable_literal, clippy::approx_constant)]
    }
}

/// The constants every generated module (fp32 or int8) starts with: where it came from and its
/// input and output sizes.
pub(crate) fn emit_source_consts(source: &Source, input_len: usize, input_channels: usize, output_len: usize) -> TokenStream {
    let (file, sha) = (&source.file_name, &source.sha256);
    let [input_len, input_channels, output_len] = [input_len, input_channels, output_len].map(usize_literal);
    quote! {
        /// File name of the ONNX model this module was compiled from.
        pub const SOURCE_MODEL: &str = #file;
        /// sha256 of the ONNX model's bytes.
        pub const SOURCE_SHA256: &str = #sha;
        /// Scan positions the model takes.
        pub const INPUT_LEN: usize = #input_len;
        /// Values per scan position (1 for a plain range scan).
        pub const INPUT_CHANNELS: usize = #input_channels;
        /// Values [`predict`] returns.
        pub const OUTPUT_LEN: usize = #output_len;
    }
}

fn emit_model_consts(plan: &Plan, report: &Report) -> TokenStream {
    let source_consts = emit_source_consts(&plan.graph.source, report.input_len, report.input_channels, report.output_len);
    let params = usize_literal(report.params);
    let macs = usize_literal(report.macs);
    let weight_bytes = usize_literal(report.weight_bytes);
    let [ping, pong] = plan.declared_scratch_elements().map(usize_literal);
    quote! {
        #source_consts
        /// Trainable parameters of the model.
        pub const PARAMS: usize = #params;
        /// Multiply-accumulates per inference.
        pub const MACS: usize = #macs;
        /// Bytes of weights and biases in flash.
        pub const WEIGHT_BYTES: usize = #weight_bytes;
        /// Elements of the first scratch buffer (the largest activation written there).
        pub const PING_LEN: usize = #ping;
        /// Elements of the second scratch buffer.
        pub const PONG_LEN: usize = #pong;
        /// Bytes of [`Scratch`], the only RAM the model needs besides its input and output.
        pub const SCRATCH_BYTES: usize = core::mem::size_of::<Scratch>();
    }
}

/// The scan layout and output maps as constants, so a driver configures itself from the module.
pub(crate) fn emit_metadata(metadata: &Metadata) -> TokenStream {
    let from = |origin: Origin, key: &str| match origin {
        Origin::Model => format!(" From the model's metadata (`{key}`)."),
        Origin::CommandLine => format!(" Set on the command line (`--meta {key}=...`)."),
        Origin::Default => format!(" Default: the model carries no `{key}`."),
    };
    let count = |name: &str, doc: &str, entry: Entry<usize>, key: &str| {
        let name = ident(name);
        let doc = format!(" {doc}{}", from(entry.origin, key));
        let value = usize_literal(entry.value);
        quote! { #[doc = #doc] pub const #name: usize = #value; }
    };
    let float = |name: &str, doc: &str, entry: Entry<f64>, key: &str| {
        let name = ident(name);
        let doc = format!(" {doc}{}", from(entry.origin, key));
        let value = helpers::f32_literal(entry.value as f32);
        quote! { #[doc = #doc] pub const #name: f32 = #value; }
    };
    let items = [
        count("SCAN_BEAMS", "Beams of the scan the model takes.", metadata.beams, "tinylidar.scan.beams"),
        count("SCAN_DECIMATION", "The model takes every n-th beam of a 1081-beam Hokuyo UST-10LX scan.", metadata.decimation, "tinylidar.scan.decimation"),
        float("SCAN_ANGLE_MIN_RAD", "Angle of the first beam.", metadata.angle_min_rad, "tinylidar.scan.angle_min_rad"),
        float("SCAN_ANGLE_INCREMENT_RAD", "Angle between the model's beams.", metadata.angle_increment_rad, "tinylidar.scan.angle_increment_rad"),
        float("SCAN_RANGE_MAX_M", "Ranges are clipped to this before the model sees them.", metadata.range_max_m, "tinylidar.scan.range_max_m"),
        float("INPUT_SCALE", "The model's input is range (m) times this.", metadata.input_scale, "tinylidar.input.scale"),
        float("STEERING_OFFSET_RAD", "steering (rad) = STEERING_OFFSET_RAD + STEERING_SCALE_RAD * output[0].", metadata.steering.offset, "tinylidar.output.steering.offset"),
        float("STEERING_SCALE_RAD", "See [`STEERING_OFFSET_RAD`].", metadata.steering.scale, "tinylidar.output.steering.scale"),
        float("SPEED_OFFSET_MPS", "speed (m/s) = SPEED_OFFSET_MPS + SPEED_SCALE_MPS * output[1].", metadata.speed.offset, "tinylidar.output.speed.offset"),
        float("SPEED_SCALE_MPS", "See [`SPEED_OFFSET_MPS`].", metadata.speed.scale, "tinylidar.output.speed.scale"),
    ];
    quote! { #(#items)* }
}

fn emit_scratch(_plan: &Plan) -> TokenStream {
    quote! {
        /// Working memory of [`predict`]: two buffers that layers write in turn (ping-pong). A layer's
        /// input is dead once it has run, so no activation needs a buffer of its own.
        pub struct Scratch {
            ping: [f32; PING_LEN],
            pong: [f32; PONG_LEN],
        }

        impl Scratch {
            /// Zeroed scratch; `const` so it can live in a `static`.
            pub const fn new() -> Self {
                Scratch { ping: [0.0; PING_LEN], pong: [0.0; PONG_LEN] }
            }
        }

        impl Default for Scratch {
            fn default() -> Self {
                Self::new()
            }
        }
    }
}

fn location_tokens(location: Location, reading: bool) -> TokenStream {
    match (location, reading) {
        (Location::Input, _) => quote! { input },
        (Location::Scratch(0), true) => quote! { &scratch.ping },
        (Location::Scratch(0), false) => quote! { &mut scratch.ping },
        (Location::Scratch(_), true) => quote! { &scratch.pong },
        (Location::Scratch(_), false) => quote! { &mut scratch.pong },
        (Location::Output, true) => quote! { &output },
        (Location::Output, false) => quote! { &mut output },
    }
}

fn emit_predict(plan: &Plan, names: &LayerNames) -> TokenStream {
    let calls = plan.steps.iter().filter(|step| !matches!(plan.graph.node(step.node).op, Op::Flatten { .. })).map(|step: &Step| {
        let function = ident(&names.of(step.node));
        let reads = location_tokens(step.reads, true);
        let writes = location_tokens(step.writes, false);
        quote! { #function(#reads, #writes); }
    });
    let fits = plan
        .steps
        .iter()
        .filter(|step| !matches!(plan.graph.node(step.node).op, Op::Flatten { .. }))
        .filter_map(|step| {
            let node = plan.graph.node(step.node);
            let elements = usize_literal(node.output().elements());
            match step.writes {
                Location::Scratch(0) => Some(quote! { const _: () = assert!(#elements <= PING_LEN); }),
                Location::Scratch(_) => Some(quote! { const _: () = assert!(#elements <= PONG_LEN); }),
                Location::Output => Some(quote! { const _: () = assert!(#elements == OUTPUT_LEN); }),
                Location::Input => None,
            }
        })
        .collect::<Vec<_>>();
    quote! {
        /// Runs the model on one scan (`[position][channel]`, as [`INPUT_LEN`] x [`INPUT_CHANNELS`]
        /// values) and returns its [`OUTPUT_LEN`] outputs.
        pub fn predict(scan: &[f32; INPUT_LEN * INPUT_CHANNELS], scratch: &mut Scratch) -> [f32; OUTPUT_LEN] {
            let input: &[f32] = scan;
            let mut output = [0.0f32; OUTPUT_LEN];
            #(#calls)*
            output
        }

        // Every layer's output fits the buffer the memory plan gave it.
        #(#fits)*
    }
}

fn emit_layer(node: &Node, name: &str, options: &Options) -> TokenStream {
    match &node.op {
        Op::Conv1d(conv) => emit_conv1d(node, conv, name, options),
        Op::Flatten { len, channels } => emit_flatten(node, *len, *channels, name),
        Op::Dense(dense) => emit_dense(node, dense, name, options),
    }
}

fn activation_call(activation: Activation, value: TokenStream) -> TokenStream {
    match activation {
        Activation::Identity => value,
        Activation::Relu => quote! { relu(#value) },
        Activation::Tanh => quote! { tanh(#value) },
    }
}

fn describe(node: &Node, what: String) -> String {
    format!(" {what} (ONNX node `{}`).", node.name)
}

fn emit_conv1d(node: &Node, conv: &Conv1d, name: &str, options: &Options) -> TokenStream {
    let function = ident(name);
    let [in_len, in_channels, out_len, out_channels, kernel, stride, dilation, weight, bias] =
        ["IN_LEN", "IN_CHANNELS", "OUT_LEN", "OUT_CHANNELS", "KERNEL", "STRIDE", "DILATION", "WEIGHT", "BIAS"].map(|what| const_ident(name, what));
    let [in_len_v, in_channels_v, out_len_v, out_channels_v, kernel_v, stride_v, dilation_v] =
        [conv.in_len, conv.in_channels, conv.out_len(), conv.out_channels, conv.kernel, conv.stride, conv.dilation].map(usize_literal);
    let weights = f32_array(&conv.weight, conv.row_len(), options.weights);
    let biases = f32_vector(&conv.bias, options.weights);
    let doc = describe(
        node,
        format!(
            "{name}: Conv1d {}x{} -> {}x{}, kernel {}, stride {}, dilation {}, {}",
            conv.in_len,
            conv.in_channels,
            conv.out_len(),
            conv.out_channels,
            conv.kernel,
            conv.stride,
            conv.dilation,
            conv.activation.name()
        ),
    );
    let activated = activation_call(conv.activation, quote! { acc });
    // With dilation 1 the receptive field of one output position is one contiguous run of
    // kernel * in_channels inputs, the same length and order as a weight row: one dot product.
    let body = if conv.dilation == 1 {
        quote! {
            for (position, out) in output.chunks_exact_mut(#out_channels).enumerate() {
                let start = position * #stride * #in_channels;
                let window = &input[start..start + #kernel * #in_channels];
                for ((y, row), b) in out.iter_mut().zip(&#weight).zip(&#bias) {
                    let acc = dot(window, row) + b;
                    *y = #activated;
                }
            }
        }
    } else {
        quote! {
            for (position, out) in output.chunks_exact_mut(#out_channels).enumerate() {
                for ((y, row), b) in out.iter_mut().zip(&#weight).zip(&#bias) {
                    let mut acc = *b;
                    for (tap, taps) in row.chunks_exact(#in_channels).enumerate() {
                        let start = (position * #stride + tap * #dilation) * #in_channels;
                        acc += dot(&input[start..start + #in_channels], taps);
                    }
                    *y = #activated;
                }
            }
        }
    };
    quote! {
        const #in_len: usize = #in_len_v;
        const #in_channels: usize = #in_channels_v;
        const #out_len: usize = #out_len_v;
        const #out_channels: usize = #out_channels_v;
        const #kernel: usize = #kernel_v;
        const #stride: usize = #stride_v;
        const #dilation: usize = #dilation_v;
        // Valid padding: the last window ends inside the input.
        const _: () = assert!((#out_len - 1) * #stride + (#kernel - 1) * #dilation < #in_len);

        /// Weights `[out_channel][kernel_tap * in_channel]`, one row per output channel.
        static #weight: [[f32; #kernel * #in_channels]; #out_channels] = #weights;
        static #bias: [f32; #out_channels] = #biases;

        #[doc = #doc]
        fn #function(input: &[f32], output: &mut [f32]) {
            let input = &input[..#in_len * #in_channels];
            let output = &mut output[..#out_len * #out_channels];
            #body
        }
    }
}

fn emit_flatten(node: &Node, len: usize, channels: usize, name: &str) -> TokenStream {
    let doc = format!(
        "{name}: Flatten {len}x{channels} -> {} (ONNX node `{}`) is free: channels-last data is already in flatten order.",
        len * channels,
        node.name
    );
    let marker = const_ident(name, "LEN");
    let value = usize_literal(len * channels);
    quote! {
        #[doc = #doc]
        #[allow(dead_code)]
        const #marker: usize = #value;
    }
}

fn emit_dense(node: &Node, dense: &Dense, name: &str, options: &Options) -> TokenStream {
    let function = ident(name);
    let [in_features, out_features, weight, bias] = ["IN_FEATURES", "OUT_FEATURES", "WEIGHT", "BIAS"].map(|what| const_ident(name, what));
    let [in_v, out_v] = [dense.in_features, dense.out_features].map(usize_literal);
    let weights = f32_array(&dense.weight, dense.in_features, options.weights);
    let biases = f32_vector(&dense.bias, options.weights);
    let doc = describe(node, format!("{name}: Dense {} -> {}, {}", dense.in_features, dense.out_features, dense.activation.name()));
    let activated = activation_call(dense.activation, quote! { acc });
    quote! {
        const #in_features: usize = #in_v;
        const #out_features: usize = #out_v;
        /// Weights `[out_feature][in_feature]`, inputs in channels-last flatten order.
        static #weight: [[f32; #in_features]; #out_features] = #weights;
        static #bias: [f32; #out_features] = #biases;

        #[doc = #doc]
        fn #function(input: &[f32], output: &mut [f32]) {
            let input = &input[..#in_features];
            for ((y, row), b) in output[..#out_features].iter_mut().zip(&#weight).zip(&#bias) {
                let acc = dot(input, row) + b;
                *y = #activated;
            }
        }
    }
}
