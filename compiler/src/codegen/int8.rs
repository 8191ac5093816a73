//! int8 code generation: an [`ArenaPlan`] becomes one standalone, integer-only Rust module.
//!
//! Inside, every layer is an i8 x i8 -> i32 dot product per output value followed by the gemmlowp
//! requantization; float appears only at the boundary ([`predict`]'s quantize / dequantize + tanh).
//! The module also offers `predict_quantized` (int8 in, int8 out) and, for a tanh output, an
//! FPU-free Q15 lookup table, for MCUs without a floating-point unit.

use proc_macro2::{Literal, TokenStream};
use quote::quote;

use super::helpers::{f32_literal, i32_vector, int_literal, int_vector, usize_literal};
use super::{blocked, const_ident, ident, math, tiled, CodegenError, Kernels, WeightsFile};
use crate::ir::Activation;
use crate::plan::{ArenaPlan, ArenaStep};
use crate::quantize::fixed::{SplitMultiplier, F64_SIGNIFICANT_BITS, SPLIT_ACC_MAX, SPLIT_PIECE_BITS};
use crate::quantize::{QKind, QLayer, Requantization, ScaleOrigin, INT8_CODES, Q15_ONE};

/// Scratch, entry points, every layer and the integer kernels; the weight matrices go into
/// `weights`.
pub(super) fn emit_body(plan: &ArenaPlan, names: &[String], weights: &mut WeightsFile, kernels: Kernels) -> Result<TokenStream, CodegenError> {
    let scratch = emit_scratch(kernels);
    let entry = emit_entry_points(plan, names, kernels);
    let layers = plan
        .steps
        .iter()
        .map(|step| {
            let (layer, name) = (&plan.graph.layers[step.layer], &names[step.layer]);
            match kernels {
                Kernels::Portable => emit_layer(layer, step, name, weights),
                Kernels::CortexM0 => blocked::emit_layer(layer, step, name, weights),
                Kernels::Tiled => tiled::emit_layer(layer, step, name, weights),
            }
        })
        .collect::<Result<Vec<_>, _>>()?;
    let uses = |rule: Requantization| plan.graph.layers.iter().any(|l| l.requantization == rule);
    // Layers in the Cortex-M0 shape's fused ReLU form requantize with the runtime's
    // `kernels::ReluChannel`, not the module's split helpers; the tiled kernel's layers with its
    // `tiled::ChannelBlock`.
    let in_kernel = |l: &QLayer| match kernels {
        Kernels::Portable => false,
        Kernels::CortexM0 => blocked::fused_relu(l),
        Kernels::Tiled => tiled::tiled_relu(l),
    };
    let fused = |l: &QLayer| in_kernel(l) || (kernels == Kernels::Tiled && blocked::fused_relu(l));
    let split = plan.graph.layers.iter().any(|l| uses_split(l) && !fused(l));
    let wide = plan.graph.layers.iter().any(|l| l.requantization == Requantization::Gemmlowp && !uses_split(l) && !in_kernel(l));
    let fixed = emit_fixed_point(wide, split, kernels);
    let exact = uses(Requantization::RoundedDouble).then(emit_exact_f64_rounding);
    let tanh = (plan.graph.output_activation == Activation::Tanh && plan.graph.activation_output.is_none()).then(math::emit_tanh);
    Ok(quote! {
        #scratch
        #entry
        #(#layers)*
        #fixed
        #exact
        #tanh
    })
}

pub(super) fn describe(layer: &QLayer) -> String {
    match layer.kind {
        QKind::Conv1d { in_len, in_channels, out_channels, kernel, stride, dilation } => format!(
            "Conv1d {in_len}x{in_channels} -> {}x{out_channels}, k{kernel} s{stride} d{dilation}",
            layer.kind.out_len()
        ),
        QKind::Dense { in_features, out_features } => format!("Dense {in_features} -> {out_features}"),
    }
}

/// The doc line of a layer's function: what it computes, its ONNX node, its arena regions and,
/// in place, why that is safe.
pub(super) fn layer_doc(layer: &QLayer, step: &ArenaStep, name: &str) -> String {
    format!(
        " {name}: {}, {} (ONNX node `{}`). Reads arena {}..{}, writes {}..{}{}.",
        describe(layer),
        layer.activation.name(),
        layer.name,
        step.reads.offset,
        step.reads.end(),
        step.writes.offset,
        step.writes.end(),
        if step.in_place { "; in place: a stored row never reaches input a later row reads (out_channels <= stride * in_channels)" } else { "" }
    )
}

/// A layer's output zero point and clamp.
pub(super) fn emit_output_consts(layer: &QLayer, name: &str) -> TokenStream {
    let [zero_point, clamp_min, clamp_max] = ["OUTPUT_ZERO_POINT", "CLAMP_MIN", "CLAMP_MAX"].map(|what| const_ident(name, what));
    let zero_v = int_literal(layer.output.zero_point as i64);
    let [min_v, max_v] = [layer.clamp.0, layer.clamp.1].map(|v| int_literal(v as i64));
    let clamp_doc = if layer.activation == Activation::Relu { " Output clamp: the fused ReLU (the zero point) and int8's top." } else { " Output clamp: int8's range." };
    quote! {
        const #zero_point: i32 = #zero_v;
        #[doc = #clamp_doc]
        const #clamp_min: i32 = #min_v;
        const #clamp_max: i32 = #max_v;
    }
}

/// A convolution's shape constants (`IN_LEN` .. `DILATION`).
pub(super) fn emit_conv_shape(layer: &QLayer, name: &str) -> TokenStream {
    let QKind::Conv1d { in_len, in_channels, kernel, stride, dilation, .. } = layer.kind else { return TokenStream::new() };
    let [in_len_c, in_channels_c, out_len_c, kernel_c, stride_c, dilation_c] =
        ["IN_LEN", "IN_CHANNELS", "OUT_LEN", "KERNEL", "STRIDE", "DILATION"].map(|what| const_ident(name, what));
    let [in_len_v, in_channels_v, out_len_v, kernel_v, stride_v, dilation_v] = [in_len, in_channels, layer.kind.out_len(), kernel, stride, dilation].map(usize_literal);
    quote! {
        const #in_len_c: usize = #in_len_v;
        const #in_channels_c: usize = #in_channels_v;
        const #out_len_c: usize = #out_len_v;
        const #kernel_c: usize = #kernel_v;
        const #stride_c: usize = #stride_v;
        const #dilation_c: usize = #dilation_v;
    }
}

/// A convolution's compile-time bounds: valid padding and both regions inside the arena.
pub(super) fn emit_conv_bounds(name: &str) -> TokenStream {
    let [in_len, in_channels, out_len, kernel, stride, dilation, read_at, write_at, out_channels] =
        ["IN_LEN", "IN_CHANNELS", "OUT_LEN", "KERNEL", "STRIDE", "DILATION", "READ_AT", "WRITE_AT", "OUT_CHANNELS"].map(|what| const_ident(name, what));
    quote! {
        // Valid padding: the last window ends inside the input; both regions fit the arena.
        const _: () = assert!((#out_len - 1) * #stride + (#kernel - 1) * #dilation < #in_len);
        const _: () = assert!(#read_at + #in_len * #in_channels <= ARENA_BYTES);
        const _: () = assert!(#write_at + #out_len * #out_channels <= ARENA_BYTES);
    }
}

/// A dense layer's shape constant (`IN_FEATURES`).
pub(super) fn emit_dense_shape(layer: &QLayer, name: &str) -> TokenStream {
    let QKind::Dense { in_features, .. } = layer.kind else { return TokenStream::new() };
    let in_features_c = const_ident(name, "IN_FEATURES");
    let in_v = usize_literal(in_features);
    quote! { const #in_features_c: usize = #in_v; }
}

/// A dense layer's compile-time bounds: the row is the input, both regions fit the arena and do
/// not overlap.
pub(super) fn emit_dense_bounds(name: &str) -> TokenStream {
    let [in_features, row_len, read_at, write_at, out_channels] = ["IN_FEATURES", "ROW_LEN", "READ_AT", "WRITE_AT", "OUT_CHANNELS"].map(|what| const_ident(name, what));
    quote! {
        const _: () = assert!(#row_len == #in_features);
        const _: () = assert!(#read_at + #in_features <= ARENA_BYTES && #write_at + #out_channels <= ARENA_BYTES);
        // Input and output regions are disjoint (a dense output reads all of its input).
        const _: () = assert!(#write_at + #out_channels <= #read_at || #read_at + #in_features <= #write_at);
    }
}

/// A convolution not in place: its input and output regions are disjoint.
pub(super) fn emit_conv_disjoint(name: &str) -> TokenStream {
    let [in_len, in_channels, out_len, read_at, write_at, out_channels] = ["IN_LEN", "IN_CHANNELS", "OUT_LEN", "READ_AT", "WRITE_AT", "OUT_CHANNELS"].map(|what| const_ident(name, what));
    quote! {
        // Input and output regions are disjoint (the plan's rule for a layer not in place).
        const _: () = assert!(#write_at + #out_len * #out_channels <= #read_at || #read_at + #in_len * #in_channels <= #write_at);
    }
}

/// The header lines particular to an int8 module: the input quantization, the scales' origin and
/// the scheme.
pub(super) fn header_notes(plan: &ArenaPlan, kernels: Kernels) -> Vec<String> {
    let graph = &plan.graph;
    let source = &graph.source;
    let output = graph.output_params();
    let mut lines = vec![
        format!(
            "- Input `{}` quantized `q = clamp(round(x / {:e}) {} {}, -128, 127)` (round half away from zero); output `{}`",
            source.input_name,
            graph.input.scale,
            if graph.input.zero_point < 0 { '-' } else { '+' },
            graph.input.zero_point.unsigned_abs(),
            source.output_name,
        ),
        format!(
            "- {}; the output is int8 at scale {:e}, zero point {}, then {}",
            match &graph.scales {
                ScaleOrigin::Calibrated(c) => format!("Calibration: {} over {} scans ({})", c.describe_method(), c.scans, c.source),
                origin => format!("Scales: {}", origin.describe()),
            },
            output.scale,
            output.zero_point,
            match graph.activation_output {
                Some(q) => format!(
                    "{} by the model's own int8 table (`TANH_INT8`, output scale {:e}, zero point {}), dequantized to f32",
                    graph.output_activation.name(),
                    q.scale,
                    q.zero_point
                ),
                None => format!("{} in f32", graph.output_activation.name()),
            }
        ),
        String::new(),
        "Scheme: TensorFlow Lite int8. Weights symmetric per output channel in [-127, 127]; activations".to_string(),
        "asymmetric per tensor; int32 bias at scale s_in * s_w[c] with the input zero point folded in, so".to_string(),
        "`acc = bias[c] + sum(x * w)` over raw int8 values. Requantization, gemmlowp's rounding:".to_string(),
        "`y = clamp(zero_point + rounding_divide_by_pot(saturating_rounding_doubling_high_mul(acc << max(shift, 0),".to_string(),
        "multiplier[c]), max(-shift, 0)))`, where the high multiply rounds to nearest with ties toward +infinity".to_string(),
        "(`(a*b + 2^30) / 2^31`, truncating division, negative products nudged by `1 - 2^30`) and the".to_string(),
        "division by 2^n rounds to nearest with ties away from zero. ReLU is the clamp at the zero point.".to_string(),
    ];
    match kernels {
        Kernels::Portable => {}
        Kernels::CortexM0 => lines.extend(blocked::header_notes()),
        Kernels::Tiled => lines.extend(tiled::header_notes()),
    }
    if graph.layers.iter().any(|l| l.requantization == Requantization::RoundedDouble) {
        lines.extend([
            String::new(),
            "Dense layers are requantized as LiteRT's reference FULLY_CONNECTED does it instead:".to_string(),
            "`y = clamp(zero_point + round(f64(acc) * f64(s_in s_w[c] / s_out)))`, ties away from zero, reproduced".to_string(),
            "exactly in integers by `requantize_f64` (the factor stored as its f64 mantissa and shift).".to_string(),
        ]);
    }
    lines
}

/// The constants particular to an int8 module: arena, quantization, output tables.
pub(super) fn emit_consts(plan: &ArenaPlan) -> TokenStream {
    let graph = &plan.graph;
    let arena = usize_literal(plan.arena_bytes);
    let input_at = usize_literal(plan.input.offset);
    let output_at = usize_literal(plan.output().offset);
    let input_scale = f32_literal(graph.input.scale);
    let input_zero = int_literal(graph.input.zero_point as i64);
    let output = graph.output_params();
    let output_scale = f32_literal(output.scale);
    let output_zero = int_literal(output.zero_point as i64);
    let lut = graph.tables.tanh_q15.as_ref().map(|table| {
        let items = table.iter().map(|&v| int_literal(v as i64));
        let codes = usize_literal(INT8_CODES);
        let one = int_literal(Q15_ONE as i64);
        quote! {
            /// Q15 value of 1.0 in [`output_q15`].
            pub const Q15_ONE: i32 = #one;
            /// tanh of every int8 output code in Q15 (`TANH_Q15[q + 128] = round(32767 tanh(dequantized q))`):
            /// the FPU-free output stage.
            static TANH_Q15: [i16; #codes] = [#(#items),*];
        }
    });
    let activation_table = graph.activation_table().zip(graph.activation_output).map(|(table, quant)| {
        let items = table.iter().map(|&v| int_literal(v as i64));
        let codes = usize_literal(INT8_CODES);
        let (scale, zero) = (f32_literal(quant.scale), int_literal(quant.zero_point as i64));
        quote! {
            /// The source model's own int8 quantization of the tanh output:
            /// `real = ACTIVATION_OUTPUT_SCALE * (q - ACTIVATION_OUTPUT_ZERO_POINT)`.
            pub const ACTIVATION_OUTPUT_SCALE: f32 = #scale;
            pub const ACTIVATION_OUTPUT_ZERO_POINT: i32 = #zero;
            /// The int8 tanh output for every int8 output code (`TANH_INT8[q + 128]`): the table TFLite's
            /// int8 TANH builds (`LUTPopulateInt8`, f32 arithmetic, rounding half away from zero).
            static TANH_INT8: [i8; #codes] = [#(#items),*];
        }
    });
    quote! {
        /// Bytes of the activation arena ([`Scratch`]).
        pub const ARENA_BYTES: usize = #arena;
        /// The input quantization: `q = round(x / INPUT_QUANT_SCALE) + INPUT_ZERO_POINT`.
        pub const INPUT_QUANT_SCALE: f32 = #input_scale;
        pub const INPUT_ZERO_POINT: i32 = #input_zero;
        /// The int8 output's real value is `OUTPUT_QUANT_SCALE * (q - OUTPUT_ZERO_POINT)` (before tanh).
        pub const OUTPUT_QUANT_SCALE: f32 = #output_scale;
        pub const OUTPUT_ZERO_POINT: i32 = #output_zero;
        /// Where the quantized input and the int8 outputs live in the arena.
        const INPUT_AT: usize = #input_at;
        const OUTPUT_AT: usize = #output_at;
        const _: () = assert!(INPUT_AT + INPUT_LEN * INPUT_CHANNELS <= ARENA_BYTES);
        const _: () = assert!(OUTPUT_AT + OUTPUT_LEN <= ARENA_BYTES);
        /// Limits of an int8 value, as i32 for clamping.
        const INT8_MIN: i32 = i8::MIN as i32;
        const INT8_MAX: i32 = i8::MAX as i32;
        #lut
        #activation_table
    }
}

/// The arena's element: raw int8 values, or their offset-binary bytes in the Cortex-M0 shape.
fn arena_element(kernels: Kernels) -> TokenStream {
    match kernels {
        Kernels::Portable => quote! { i8 },
        Kernels::CortexM0 | Kernels::Tiled => quote! { u8 },
    }
}

fn emit_scratch(kernels: Kernels) -> TokenStream {
    let element = arena_element(kernels);
    quote! {
        /// Working memory of [`predict`]: one arena; every layer's input and output offsets in it are
        /// fixed at compile time (see the layer table above).
        pub struct Scratch {
            arena: [#element; ARENA_BYTES],
        }

        impl Scratch {
            /// Zeroed scratch; `const` so it can live in a `static`.
            pub const fn new() -> Self {
                Scratch { arena: [0; ARENA_BYTES] }
            }
        }

        impl Default for Scratch {
            fn default() -> Self {
                Self::new()
            }
        }
    }
}

fn emit_entry_points(plan: &ArenaPlan, names: &[String], kernels: Kernels) -> TokenStream {
    let element = arena_element(kernels);
    let input = quote! { scratch.arena[INPUT_AT..INPUT_AT + INPUT_LEN * INPUT_CHANNELS] };
    let (store_scan, store_quantized, load_raw) = match kernels {
        Kernels::Portable => (
            quote! { *q = quantize_input(x); },
            quote! { #input.copy_from_slice(scan); },
            quote! { raw.copy_from_slice(&arena[OUTPUT_AT..OUTPUT_AT + OUTPUT_LEN]); },
        ),
        Kernels::CortexM0 | Kernels::Tiled => (
            quote! { *q = to_offset_binary(quantize_input(x)); },
            quote! {
                for (q, &x) in #input.iter_mut().zip(scan) {
                    *q = to_offset_binary(x);
                }
            },
            quote! {
                for (q, &stored) in raw.iter_mut().zip(&arena[OUTPUT_AT..OUTPUT_AT + OUTPUT_LEN]) {
                    *q = from_offset_binary(stored);
                }
            },
        ),
    };
    let calls = plan.steps.iter().map(|step| {
        let function = ident(&names[step.layer]);
        quote! { #function(arena); }
    });
    let finish = match (plan.graph.output_activation, plan.graph.activation_output) {
        // The model's own int8 tanh output, dequantized as its DEQUANTIZE does (with the TFLite
        // TANH output scale 2^-7 the product is exact, so f32 and LiteRT's f64 agree).
        (_, Some(_)) => quote! { ACTIVATION_OUTPUT_SCALE * (TANH_INT8[(q as i32 - INT8_MIN) as usize] as i32 - ACTIVATION_OUTPUT_ZERO_POINT) as f32 },
        (Activation::Tanh, None) => quote! { tanh(dequantize_output(q)) },
        _ => quote! { dequantize_output(q) },
    };
    let q15 = (plan.graph.output_activation == Activation::Tanh).then(|| {
        quote! {
            /// tanh of [`predict_quantized`]'s outputs in Q15 (`Q15_ONE` = 1.0), by table lookup:
            /// no floating point at all.
            pub fn output_q15(raw: &[i8; OUTPUT_LEN]) -> [i16; OUTPUT_LEN] {
                let mut out = [0i16; OUTPUT_LEN];
                for (y, &q) in out.iter_mut().zip(raw) {
                    *y = TANH_Q15[(q as i32 - INT8_MIN) as usize];
                }
                out
            }
        }
    });
    let int8_output = plan.graph.activation_output.is_some().then(|| {
        quote! {
            /// The source model's int8 tanh output (see [`ACTIVATION_OUTPUT_SCALE`]) for
            /// [`predict_quantized`]'s outputs, by table lookup: what the pre-quantized model's own
            /// int8 output tensor holds.
            pub fn output_int8(raw: &[i8; OUTPUT_LEN]) -> [i8; OUTPUT_LEN] {
                let mut out = [0i8; OUTPUT_LEN];
                for (y, &q) in out.iter_mut().zip(raw) {
                    *y = TANH_INT8[(q as i32 - INT8_MIN) as usize];
                }
                out
            }
        }
    });
    quote! {
        /// Runs the model on one scan (`[position][channel]` ranges, as the float model takes them)
        /// and returns its [`OUTPUT_LEN`] outputs. Float is used only to quantize the input and to
        /// dequantize the outputs.
        pub fn predict(scan: &[f32; INPUT_LEN * INPUT_CHANNELS], scratch: &mut Scratch) -> [f32; OUTPUT_LEN] {
            for (q, &x) in #input.iter_mut().zip(scan) {
                #store_scan
            }
            let raw = run(&mut scratch.arena);
            let mut out = [0.0f32; OUTPUT_LEN];
            for (y, &q) in out.iter_mut().zip(&raw) {
                *y = #finish;
            }
            out
        }

        /// Runs the model on an already-quantized scan (see [`quantize_input`]) and returns the raw
        /// int8 outputs (before the output activation): integer arithmetic only.
        pub fn predict_quantized(scan: &[i8; INPUT_LEN * INPUT_CHANNELS], scratch: &mut Scratch) -> [i8; OUTPUT_LEN] {
            #store_quantized
            run(&mut scratch.arena)
        }

        /// `clamp(round(x / INPUT_QUANT_SCALE) + INPUT_ZERO_POINT, -128, 127)`, rounding half away
        /// from zero; NaN becomes the code of 0.0.
        pub fn quantize_input(x: f32) -> i8 {
            let q = round_half_away_from_zero(x / INPUT_QUANT_SCALE).saturating_add(INPUT_ZERO_POINT);
            q.clamp(INT8_MIN, INT8_MAX) as i8
        }

        /// The real value of an int8 output code (before the output activation).
        pub fn dequantize_output(q: i8) -> f32 {
            OUTPUT_QUANT_SCALE * (q as i32 - OUTPUT_ZERO_POINT) as f32
        }

        #q15

        #int8_output

        /// The layers in order, on the arena; returns the int8 outputs.
        fn run(arena: &mut [#element; ARENA_BYTES]) -> [i8; OUTPUT_LEN] {
            #(#calls)*
            let mut raw = [0i8; OUTPUT_LEN];
            #load_raw
            raw
        }
    }
}

fn emit_layer(layer: &QLayer, step: &ArenaStep, name: &str, weights: &mut WeightsFile) -> Result<TokenStream, CodegenError> {
    let function = ident(name);
    let [read_at, write_at, weight, weight_at, bias, out_channels, row_len] =
        ["READ_AT", "WRITE_AT", "WEIGHT", "WEIGHT_AT", "BIAS", "OUT_CHANNELS", "ROW_LEN"].map(|what| const_ident(name, what));
    let channels = layer.kind.out_channels();
    let [read_v, write_v, channels_v, row_v] = [step.reads.offset, step.writes.offset, channels, layer.kind.row_len()].map(usize_literal);
    let at = usize_literal(weights.push_i8(&layer.weight));
    let biases = i32_vector(&layer.bias);
    let (requant_consts, requantize) = emit_requantization(layer, name)?;
    let output_consts = emit_output_consts(layer, name);
    let doc = layer_doc(layer, step, name);
    let common = quote! {
        const #read_at: usize = #read_v;
        const #write_at: usize = #write_v;
        const #out_channels: usize = #channels_v;
        const #row_len: usize = #row_v;
        /// Byte offset of the weights in [`WEIGHTS`]: `[out_channel][row]` int8 (read `w as i8`),
        /// symmetric per output channel.
        const #weight_at: usize = #at;
        static #weight: &[u8] = weights(#weight_at, #out_channels * #row_len);
        /// int32 biases at scale s_in * s_w[c], the input zero point folded in.
        static #bias: [i32; #out_channels] = #biases;
        #requant_consts
        #output_consts
    };
    Ok(match layer.kind {
        QKind::Conv1d { dilation, .. } => {
            let [in_channels_c, out_len_c, kernel_c, stride_c, dilation_c] =
                ["IN_CHANNELS", "OUT_LEN", "KERNEL", "STRIDE", "DILATION"].map(|what| const_ident(name, what));
            let accumulate = if dilation == 1 {
                quote! {
                    let window = &arena[start..start + #kernel_c * #in_channels_c];
                    for (c, y) in row.iter_mut().enumerate() {
                        let acc = #bias[c] + dot_i8(window, &#weight[c * #row_len..][..#row_len]);
                        *y = #requantize;
                    }
                }
            } else {
                quote! {
                    for (c, y) in row.iter_mut().enumerate() {
                        let mut acc = #bias[c];
                        for (tap, taps) in #weight[c * #row_len..][..#row_len].chunks_exact(#in_channels_c).enumerate() {
                            let at = start + tap * #dilation_c * #in_channels_c;
                            acc += dot_i8(&arena[at..at + #in_channels_c], taps);
                        }
                        *y = #requantize;
                    }
                }
            };
            let (shape, bounds) = (emit_conv_shape(layer, name), emit_conv_bounds(name));
            let in_place_check = step.in_place.then(|| quote! { const _: () = assert!(#out_channels <= #stride_c * #in_channels_c); });
            quote! {
                #shape
                #common
                #bounds
                #in_place_check

                #[doc = #doc]
                fn #function(arena: &mut [i8; ARENA_BYTES]) {
                    for position in 0..#out_len_c {
                        let start = #read_at + position * #stride_c * #in_channels_c;
                        // The whole output row is computed before it is stored (see the in-place rule).
                        let mut row = [0i8; #out_channels];
                        #accumulate
                        let at = #write_at + position * #out_channels;
                        arena[at..at + #out_channels].copy_from_slice(&row);
                    }
                }
            }
        }
        QKind::Dense { .. } => {
            let in_features_c = const_ident(name, "IN_FEATURES");
            let (shape, bounds) = (emit_dense_shape(layer, name), emit_dense_bounds(name));
            quote! {
                #shape
                #common
                #bounds

                #[doc = #doc]
                fn #function(arena: &mut [i8; ARENA_BYTES]) {
                    for c in 0..#out_channels {
                        let acc = #bias[c] + dot_i8(&arena[#read_at..#read_at + #in_features_c], &#weight[c * #row_len..][..#row_len]);
                        arena[#write_at + c] = #requantize;
                    }
                }
            }
        }
    })
}

/// The per-channel requantization constants of one layer and the expression that applies them to
/// `acc` for output channel `c`.
pub(super) fn emit_requantization(layer: &QLayer, name: &str) -> Result<(TokenStream, TokenStream), CodegenError> {
    let [zero_point, clamp_min, clamp_max, out_channels] = ["OUTPUT_ZERO_POINT", "CLAMP_MIN", "CLAMP_MAX", "OUT_CHANNELS"].map(|what| const_ident(name, what));
    Ok(match layer.requantization {
        Requantization::Gemmlowp => {
            let [multiplier, shift, split] = ["MULTIPLIER", "SHIFT", "SPLIT_MULTIPLIER"].map(|what| const_ident(name, what));
            let multipliers = i32_vector(&layer.requant.iter().map(|r| r.multiplier).collect::<Vec<_>>());
            let shifts = i32_vector(&layer.requant.iter().map(|r| r.shift).collect::<Vec<_>>());
            if uses_split(layer) {
                return Ok((
                    quote! {
                        /// Requantization multipliers (Q31) and shifts per output channel: s_in s_w[c] / s_out.
                        const #multiplier: [i32; #out_channels] = #multipliers;
                        const #shift: [i32; #out_channels] = #shifts;
                        /// The same, in pieces for 32-bit arithmetic (every channel saturates int8 at
                        /// [`SPLIT_ACC_MAX`], which the compiler checked).
                        static #split: [SplitMultiplier; #out_channels] = split_multipliers(&#multiplier, &#shift);
                    },
                    quote! { requantize_split(acc, &#split[c], #zero_point, #clamp_min, #clamp_max) },
                ));
            }
            (
                quote! {
                    /// Requantization multipliers (Q31) and shifts per output channel: s_in s_w[c] / s_out.
                    static #multiplier: [i32; #out_channels] = #multipliers;
                    static #shift: [i32; #out_channels] = #shifts;
                },
                quote! { requantize(acc, #multiplier[c], #shift[c], #zero_point, #clamp_min, #clamp_max) },
            )
        }
        Requantization::RoundedDouble => {
            let [mantissa, shift] = ["SCALE_MANTISSA", "SCALE_SHIFT"].map(|what| const_ident(name, what));
            let exact = &layer.exact_scale;
            if exact.len() != layer.requant.len() {
                return Err(CodegenError::Unsupported { what: format!("layer {}: {} exact scales for {} channels", layer.name, exact.len(), layer.requant.len()) });
            }
            let mantissas = int_vector(&exact.iter().map(|e| e.mantissa as i64).collect::<Vec<_>>());
            let shifts = int_vector(&exact.iter().map(|e| e.shift as i64).collect::<Vec<_>>());
            (
                quote! {
                    /// Requantization factors s_in s_w[c] / s_out per output channel as the exact f64
                    /// values `mantissa * 2^-shift` (see [`requantize_f64`]).
                    static #mantissa: [u64; #out_channels] = #mantissas;
                    static #shift: [u32; #out_channels] = #shifts;
                },
                quote! { requantize_f64(acc, #mantissa[c], #shift[c], #zero_point, #clamp_min, #clamp_max) },
            )
        }
    })
}

fn emit_fixed_point(gemmlowp: bool, split: bool, kernels: Kernels) -> TokenStream {
    let rounding = emit_input_rounding(kernels);
    let gemmlowp = gemmlowp.then(emit_gemmlowp);
    let split = split.then(emit_split);
    let dot = match kernels {
        Kernels::Portable => emit_dot_i8(),
        Kernels::CortexM0 => blocked::emit_helpers(),
        Kernels::Tiled => {
            let (blocked, tiled) = (blocked::emit_helpers(), tiled::emit_helpers());
            quote! { #blocked #tiled }
        }
    };
    quote! {
        #dot

        #gemmlowp
        #split
        #rounding
    }
}

/// The input quantizer's rounding: truncation and the fractional part (any core), or, in the tiled
/// shape, a form without float-to-int conversions, which LLVM does not vectorise (it converts one
/// value at a time, a third of the L model's time on an AVX-512 host).
fn emit_input_rounding(kernels: Kernels) -> TokenStream {
    if kernels == Kernels::Tiled {
        return quote! {
            /// Quotients beyond this saturate the int8 code whatever the zero point; clamping to it
            /// keeps [`ROUNDING_MAGIC`]'s trick exact.
            const QUOTIENT_LIMIT: f32 = 1024.0;
            /// 1.5 * 2^23: `v + ROUNDING_MAGIC` has `v` rounded to the nearest integer (ties to even) in
            /// its low mantissa bits, for `|v| <= QUOTIENT_LIMIT`.
            const ROUNDING_MAGIC: f32 = 12582912.0;

            /// Round half away from zero without std and without a float-to-int conversion: round to
            /// nearest (ties to even) by [`ROUNDING_MAGIC`], read the integer from the bits, and move
            /// the ties the wrong way. NaN gives 0; beyond +-[`QUOTIENT_LIMIT`] the limit.
            #[inline(always)]
            fn round_half_away_from_zero(v: f32) -> i32 {
                let v = if v.is_nan() { 0.0 } else { v.clamp(-QUOTIENT_LIMIT, QUOTIENT_LIMIT) };
                let shifted = v + ROUNDING_MAGIC;
                let nearest = shifted.to_bits() as i32 - ROUNDING_MAGIC.to_bits() as i32;
                let tie = v - (shifted - ROUNDING_MAGIC);
                nearest + (tie == 0.5 && v > 0.0) as i32 - (tie == -0.5 && v < 0.0) as i32
            }
        };
    }
    quote! {
        /// Round half away from zero without std (`f32::round` lives in std): truncate, then look at
        /// the exact fractional part. Saturates beyond the i32 range; NaN gives 0.
        fn round_half_away_from_zero(v: f32) -> i32 {
            let truncated = v as i32;
            let fraction = v - truncated as f32;
            if fraction >= 0.5 {
                truncated.saturating_add(1)
            } else if fraction <= -0.5 {
                truncated.saturating_sub(1)
            } else {
                truncated
            }
        }
    }
}

/// The portable kernel: one int8 dot product per output value.
fn emit_dot_i8() -> TokenStream {
    quote! {
        /// Lanes of partial sums in [`dot_i8`]. Products are formed in i16 (|x w| <= 128 * 128 fits)
        /// and summed in independent i32 lanes: that shape vectorises on baseline SSE2 / NEON, where a
        /// single i32 running sum of i32 products does not (integer sums are exact in any order).
        const DOT_I8_LANES: usize = 32;

        /// Integer dot product of int8 `x` with int8 weights `w` (stored as bytes): products summed in
        /// i32 (no overflow: |x w| <= 2^14 and rows are far shorter than 2^31 / 2^14).
        #[inline(always)]
        fn dot_i8(x: &[i8], w: &[u8]) -> i32 {
            let mut lanes = [0i32; DOT_I8_LANES];
            let x_chunks = x.chunks_exact(DOT_I8_LANES);
            let w_chunks = w.chunks_exact(DOT_I8_LANES);
            let tail: i32 = x_chunks.remainder().iter().zip(w_chunks.remainder()).map(|(&a, &b)| a as i32 * b as i8 as i32).sum();
            for (xs, ws) in x_chunks.zip(w_chunks) {
                for ((lane, &a), &b) in lanes.iter_mut().zip(xs).zip(ws) {
                    *lane += (a as i16 * b as i8 as i16) as i32;
                }
            }
            lanes.iter().sum::<i32>() + tail
        }
    }
}

/// Does a gemmlowp layer requantize in 32-bit pieces ([`SplitMultiplier`])? When every channel has
/// the split form.
pub(super) fn uses_split(layer: &QLayer) -> bool {
    layer.requantization == Requantization::Gemmlowp && layer.requant.iter().all(|&q| SplitMultiplier::new(q).is_some())
}

/// gemmlowp's requantization (TFLite's `MultiplyByQuantizedMultiplier`).
fn emit_gemmlowp() -> TokenStream {
    quote! {
        /// `acc * multiplier * 2^(shift - 31)` with gemmlowp rounding, plus the zero point, clamped.
        #[inline(always)]
        fn requantize(acc: i32, multiplier: i32, shift: i32, zero_point: i32, min: i32, max: i32) -> i8 {
            let left = if shift > 0 { shift } else { 0 };
            let right = if shift > 0 { 0 } else { -shift };
            let scaled = rounding_divide_by_pot(saturating_rounding_doubling_high_mul(acc.wrapping_shl(left as u32), multiplier), right);
            let y = scaled + zero_point;
            (if y < min { min } else if y > max { max } else { y }) as i8
        }

        /// High 32 bits of 2ab rounded to nearest (gemmlowp's nudge: ties toward +infinity);
        /// saturates i32::MIN^2.
        #[inline(always)]
        fn saturating_rounding_doubling_high_mul(a: i32, b: i32) -> i32 {
            if a == i32::MIN && b == i32::MIN {
                return i32::MAX;
            }
            let product = a as i64 * b as i64;
            let nudge: i64 = if product >= 0 { 1 << 30 } else { 1 - (1 << 30) };
            ((product + nudge) / (1i64 << 31)) as i32
        }

        /// x / 2^exponent rounded to nearest, ties away from zero.
        #[inline(always)]
        fn rounding_divide_by_pot(x: i32, exponent: i32) -> i32 {
            let mask = ((1i64 << exponent) - 1) as i32;
            let remainder = x & mask;
            let threshold = (mask >> 1) + if x < 0 { 1 } else { 0 };
            (x >> exponent) + if remainder > threshold { 1 } else { 0 }
        }
    }
}

/// gemmlowp's requantization for right shifts in 32-bit arithmetic (`SplitMultiplier` in the
/// compiler, which tests it against the 64-bit form).
fn emit_split() -> TokenStream {
    let [bits, acc_max] = [SPLIT_PIECE_BITS, SPLIT_ACC_MAX].map(Literal::u32_unsuffixed);
    quote! {
        /// Bits of each multiplier piece in [`SplitMultiplier`].
        const SPLIT_PIECE_BITS: u32 = #bits;
        const SPLIT_PIECE_MASK: u32 = (1 << SPLIT_PIECE_BITS) - 1;
        /// Accumulator magnitudes are clamped to this (2^21 - 1): its products with 11-bit pieces,
        /// plus carries, stay below 2^32, and every split channel's output saturates int8 there.
        const SPLIT_ACC_MAX: u32 = #acc_max;
        /// The bit above which `SplitMultiplier::rounding` and `SplitMultiplier::shift` count.
        const SPLIT_TOP: u32 = 2 * SPLIT_PIECE_BITS;
        /// gemmlowp's nudge of the high multiply, 2^30.
        const HIGH_MUL_NUDGE_BIT: u32 = 30;

        /// One channel's multiplier `M` (Q31) and right shift `r`, as [`requantize_split`] uses them.
        #[derive(Clone, Copy)]
        struct SplitMultiplier {
            /// Bits 0..11, 11..22 and 22..31 of `M`.
            low: u32,
            middle: u32,
            high: u32,
            /// gemmlowp's rounding terms `2^30 + 2^(30 + r)` (only `2^30` for `r = 0`) over 2^22.
            rounding: u32,
            /// `31 + r - 22`.
            shift: u32,
        }

        /// [`SplitMultiplier`] of every channel, at compile time.
        const fn split_multipliers<const N: usize>(multipliers: &[i32; N], shifts: &[i32; N]) -> [SplitMultiplier; N] {
            let mut split = [SplitMultiplier { low: 0, middle: 0, high: 0, rounding: 0, shift: 0 }; N];
            let mut c = 0;
            while c < N {
                let m = multipliers[c] as u32;
                let right = (-shifts[c]) as u32;
                let division = if right > 0 { 1 << (HIGH_MUL_NUDGE_BIT + right - SPLIT_TOP) } else { 0 };
                split[c] = SplitMultiplier {
                    low: m & SPLIT_PIECE_MASK,
                    middle: (m >> SPLIT_PIECE_BITS) & SPLIT_PIECE_MASK,
                    high: m >> SPLIT_TOP,
                    rounding: (1 << (HIGH_MUL_NUDGE_BIT - SPLIT_TOP)) + division,
                    shift: 31 + right - SPLIT_TOP,
                };
                c += 1;
            }
            split
        }

        /// gemmlowp's requantization (a right shift `r`) without 64-bit products, which ARMv6-M
        /// lacks: the high multiply's and the division's roundings are one,
        /// `|y| = floor((|acc| M + 2^30 - [acc < 0] + 2^(30 + r)) / 2^(31 + r))`, summed over the
        /// three pieces of `M` with carries; then the zero point and the clamp.
        #[inline(always)]
        fn requantize_split(acc: i32, split: &SplitMultiplier, zero_point: i32, min: i32, max: i32) -> i8 {
            // A ReLU whose floor is the zero point: nothing at or below zero gets above it.
            if acc <= 0 && zero_point <= min {
                return min as i8;
            }
            let negative = acc < 0;
            let magnitude = acc.unsigned_abs().min(SPLIT_ACC_MAX);
            // The `- [acc < 0]`, borrowed through the low pieces.
            let borrow = if negative { SPLIT_PIECE_MASK } else { 0 };
            let low = magnitude * split.low + borrow;
            let middle = magnitude * split.middle + borrow + (low >> SPLIT_PIECE_BITS);
            let high = magnitude * split.high + split.rounding - negative as u32 + (middle >> SPLIT_PIECE_BITS);
            let scaled = (high >> split.shift) as i32;
            let y = if negative { zero_point - scaled } else { zero_point + scaled };
            (if y < min { min } else if y > max { max } else { y }) as i8
        }
    }
}

/// LiteRT's reference FULLY_CONNECTED requantization, `round(f64(acc) * scale)`, in integers.
fn emit_exact_f64_rounding() -> TokenStream {
    let bits = Literal::u32_unsuffixed(F64_SIGNIFICANT_BITS);
    quote! {
        /// Significant bits of an f64, whose product [`requantize_f64`] reproduces.
        const F64_SIGNIFICANT_BITS: u32 = #bits;

        /// `round(f64(acc) * mantissa * 2^-shift)` plus the zero point, clamped: what LiteRT's reference
        /// FULLY_CONNECTED computes in f64, done in integers. The exact product (at most 84 bits) is
        /// rounded to 53 significant bits with ties to even, as the f64 multiply rounds it, then to an
        /// integer with ties away from zero, as C's `round` does.
        #[inline(always)]
        fn requantize_f64(acc: i32, mantissa: u64, shift: u32, zero_point: i32, min: i32, max: i32) -> i8 {
            let exact = acc.unsigned_abs() as u128 * mantissa as u128;
            let width = 128 - exact.leading_zeros();
            let product = if width > F64_SIGNIFICANT_BITS {
                let dropped = width - F64_SIGNIFICANT_BITS;
                let half = 1u128 << (dropped - 1);
                let low = exact & ((1u128 << dropped) - 1);
                let kept = exact >> dropped;
                let kept = if low > half || (low == half && kept & 1 == 1) { kept + 1 } else { kept };
                kept << dropped
            } else {
                exact
            };
            let magnitude = (product + (1u128 << (shift - 1))) >> shift;
            // Anything beyond 2^16 clamps the same way; this keeps the sum in i32.
            let magnitude = if magnitude > 1 << 16 { 1 << 16 } else { magnitude as i32 };
            let y = if acc < 0 { -magnitude } else { magnitude } + zero_point;
            (if y < min { min } else if y > max { max } else { y }) as i8
        }
    }
}
