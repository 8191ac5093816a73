//! The Cortex-M0 shape of an int8 layer ([`super::Kernels::CortexM0`]): the same arithmetic as
//! [`super::int8`]'s one-dot-product-per-value loops, arranged for a core with 8 low registers and
//! no multiply-accumulate.
//!
//! - Output channels go in blocks of `M0_CHANNEL_BLOCK` (8, then one narrower block for the rest);
//!   `tinylidar_runtime::kernels::dot_block` computes a block's sums with each input byte loaded
//!   once ([`pack_weights`] stores a block's weights `[tap][lane]`, the order it reads them).
//! - Activations in the arena and weights in the weights file are offset-binary (`v + 128` as a
//!   `u8`), so the kernel's loads are single LDRB instructions. With `u = x + 128`, `v = w + 128`:
//!   `sum(x w) = sum(u v) - 128 sum(u) - 128 sum(w)`; the last term is folded into the biases at
//!   compile time ([`folded_biases`]), the middle one is one sum per window shared by every channel.
//! - Requantization is the portable one, per output value, on the corrected sum; its result is
//!   stored offset-binary. Layers whose requantization ends in the fused ReLU at int8's bottom and
//!   splits into 32-bit pieces ([`fused_relu`]: all of TinyLidarNet's and MLP256's hidden layers)
//!   hand it to the kernel instead, `kernels::dot_blocks_relu` with the runtime's
//!   `kernels::ReluChannel` per channel: on ARMv6-M the sums then never leave registers.

use proc_macro2::{Ident, TokenStream};
use quote::quote;

use super::helpers::{i32_vector, int_literal, usize_literal};
use super::int8::{emit_conv_bounds, emit_conv_disjoint, emit_conv_shape, emit_dense_bounds, emit_dense_shape, emit_output_consts, emit_requantization, layer_doc, uses_split};
use super::{const_ident, ident, CodegenError, WeightsFile};
use crate::plan::ArenaStep;
use crate::quantize::fixed::SPLIT_ACC_MAX;
use crate::quantize::{QKind, QLayer, Requantization};

/// Output channels per block: `tinylidar_runtime::kernels::M0_CHANNEL_BLOCK`, which the generated
/// module also checks at compile time.
pub const CHANNEL_BLOCK: usize = 8;

/// The offset of offset-binary values: `v + VALUE_OFFSET` is stored as a `u8`.
pub const VALUE_OFFSET: i32 = 128;

/// A layer's int8 weights `[out_channel][row]` as the kernel reads them: blocks of
/// [`CHANNEL_BLOCK`] output channels (the last one narrower when the channels do not divide),
/// `[row][lane]` inside a block, every value offset-binary.
pub fn pack_weights(weight: &[i8], out_channels: usize, row_len: usize) -> Vec<u8> {
    let mut packed = Vec::with_capacity(weight.len());
    for block in (0..out_channels).step_by(CHANNEL_BLOCK) {
        let lanes = CHANNEL_BLOCK.min(out_channels - block);
        for tap in 0..row_len {
            for lane in 0..lanes {
                packed.push((weight[(block + lane) * row_len + tap] as i32 + VALUE_OFFSET) as u8);
            }
        }
    }
    packed
}

/// The biases with the weights' offset folded in: `bias[c] - 128 sum_t w[c][t]`.
pub fn folded_biases(bias: &[i32], weight: &[i8], row_len: usize) -> Vec<i32> {
    bias.iter().zip(weight.chunks_exact(row_len)).map(|(&b, row)| b - VALUE_OFFSET * row.iter().map(|&w| w as i32).sum::<i32>()).collect()
}

/// Does `layer` take the fused row kernel (`kernels::dot_blocks_relu`)? When its requantization
/// is the split gemmlowp one and ends in int8's bottom as the ReLU (zero point and clamp -128, top
/// 127), so a stored output is `clamp(scaled, 0, 255)`, and it has a whole block of channels.
pub fn fused_relu(layer: &QLayer) -> bool {
    uses_split(layer) && layer.output.zero_point == i8::MIN as i32 && layer.clamp == (i8::MIN, i8::MAX) && layer.kind.out_channels() >= CHANNEL_BLOCK
}

/// The header paragraph of a module in this shape.
pub(super) fn header_notes() -> Vec<String> {
    vec![
        String::new(),
        "Kernels: Cortex-M0 shape. Activations and weights are stored offset-binary (`u = x + 128` as a `u8`),".to_string(),
        "output channels go in blocks of 8 whose dot products `tinylidar_runtime::kernels::dot_block` computes".to_string(),
        "(assembly on ARMv6-M), and `sum(x w) = sum(u v) - 128 sum(u) - 128 sum(w)`, the last term folded into".to_string(),
        "the biases. Layers ending in the fused ReLU requantize inside the same kernel call".to_string(),
        "(`kernels::dot_blocks_relu`, each channel a `kernels::ReluChannel`). The bits are those of the portable module.".to_string(),
    ]
}

/// The helpers this shape's layers share.
pub(super) fn emit_helpers() -> TokenStream {
    let (block, offset) = (usize_literal(CHANNEL_BLOCK), int_literal(VALUE_OFFSET as i64));
    let acc_max = proc_macro2::Literal::u32_unsuffixed(SPLIT_ACC_MAX);
    quote! {
        use tinylidar_runtime::kernels;

        /// Output channels per block of `kernels::dot_block` (how the weights were packed).
        const CHANNEL_BLOCK: usize = #block;
        const _: () = assert!(CHANNEL_BLOCK == kernels::M0_CHANNEL_BLOCK);
        /// The accumulator up to which the compiler checked that each split channel saturates; the
        /// runtime's `kernels::ReluChannel` must split at the same.
        const _: () = assert!(kernels::SPLIT_ACC_MAX == #acc_max);
        /// Stored activations and weights are `v + VALUE_OFFSET`, as a `u8`.
        const VALUE_OFFSET: i32 = #offset;
        /// `v + 128` as a `u8` is `v`'s bits with the sign bit flipped.
        const SIGN_BIT: u8 = 0x80;

        /// An int8 value as the arena stores it.
        #[inline(always)]
        fn to_offset_binary(v: i8) -> u8 {
            v as u8 ^ SIGN_BIT
        }

        /// A layer's input and output, `read_len` bytes from `read_at` and `write_len` from
        /// `write_at`, for regions that do not overlap (the plan's rule for layers not in place;
        /// each layer asserts its bounds at compile time).
        #[inline(always)]
        fn regions(arena: &mut [u8; ARENA_BYTES], read_at: usize, read_len: usize, write_at: usize, write_len: usize) -> (&[u8], &mut [u8]) {
            if read_at < write_at {
                let (low, high) = arena.split_at_mut(write_at);
                (&low[read_at..read_at + read_len], &mut high[..write_len])
            } else {
                let (low, high) = arena.split_at_mut(read_at);
                (&high[..read_len], &mut low[write_at..write_at + write_len])
            }
        }

        /// The int8 value of a stored byte.
        #[inline(always)]
        fn from_offset_binary(stored: u8) -> i8 {
            (stored ^ SIGN_BIT) as i8
        }
    }
}

/// How a layer's channels are requantized in the blocked loop: the per-channel arrays, the names
/// their entries are bound to (references), and the call on `acc` that uses them.
struct ChannelRequant {
    arrays: Vec<Ident>,
    bindings: Vec<Ident>,
    call: TokenStream,
}

fn channel_requant(layer: &QLayer, name: &str) -> ChannelRequant {
    let [zero_point, clamp_min, clamp_max] = ["OUTPUT_ZERO_POINT", "CLAMP_MIN", "CLAMP_MAX"].map(|what| const_ident(name, what));
    let limits = quote! { #zero_point, #clamp_min, #clamp_max };
    let (arrays, bindings, call) = match layer.requantization {
        Requantization::Gemmlowp if uses_split(layer) => {
            (vec!["SPLIT_MULTIPLIER"], vec!["split"], quote! { requantize_split(acc, split, #limits) })
        }
        Requantization::Gemmlowp => (vec!["MULTIPLIER", "SHIFT"], vec!["multiplier", "shift"], quote! { requantize(acc, *multiplier, *shift, #limits) }),
        Requantization::RoundedDouble => {
            (vec!["SCALE_MANTISSA", "SCALE_SHIFT"], vec!["mantissa", "shift"], quote! { requantize_f64(acc, *mantissa, *shift, #limits) })
        }
    };
    ChannelRequant { arrays: arrays.into_iter().map(|a| const_ident(name, a)).collect(), bindings: bindings.into_iter().map(ident).collect(), call }
}

/// One output row: `outputs` (a `&mut [u8]` of the row) from `window`. The whole blocks of
/// [`CHANNEL_BLOCK`] channels come from one kernel call (which also sums the window), the narrower
/// last block from another; then each channel is corrected for the offsets, requantized and stored
/// offset-binary.
fn emit_row(layer: &QLayer, name: &str) -> TokenStream {
    if fused_relu(layer) {
        return emit_fused_row(layer, name);
    }
    let [weight, bias, row_len, blocks, last_lanes] = ["WEIGHT", "BIAS", "ROW_LEN", "BLOCKS", "LAST_LANES"].map(|what| const_ident(name, what));
    let requant = channel_requant(layer, name);
    let call = &requant.call;
    // `outputs.iter_mut().zip(sums).zip(BIAS.iter()).zip(SPLIT_MULTIPLIER.iter())` from channel
    // `first` on, and its pattern `(((y, sum), bias), split)`.
    let channels = |sums: TokenStream, first: Option<TokenStream>| {
        let from = |array: TokenStream| match &first {
            Some(first) => quote! { #array.iter().skip(#first) },
            None => quote! { #array.iter() },
        };
        let outputs = match &first {
            Some(first) => quote! { outputs.iter_mut().skip(#first) },
            None => quote! { outputs.iter_mut() },
        };
        let biases = from(quote! { #bias });
        let (mut iter, mut pattern) = (quote! { #outputs.zip(#sums).zip(#biases) }, quote! { ((y, sum), bias) });
        for (array, binding) in requant.arrays.iter().zip(&requant.bindings) {
            let entries = from(quote! { #array });
            iter = quote! { #iter.zip(#entries) };
            pattern = quote! { (#pattern, #binding) };
        }
        quote! {
            for #pattern in #iter {
                let acc = bias + sum - input_offset;
                *y = to_offset_binary(#call);
            }
        }
    };
    let whole = layer.kind.out_channels() / CHANNEL_BLOCK;
    let last = layer.kind.out_channels() % CHANNEL_BLOCK;
    let input_offset = if whole > 0 {
        quote! { let input_offset = VALUE_OFFSET * kernels::dot_blocks(window, #weight, &mut sums); }
    } else {
        quote! { let input_offset = VALUE_OFFSET * kernels::sum_u8(window); }
    };
    let whole_blocks = (whole > 0).then(|| {
        let requantize = channels(quote! { sums.as_flattened() }, None);
        quote! {
            let mut sums = [[0i32; CHANNEL_BLOCK]; #blocks];
            // sum(x w) = sum(u v) - VALUE_OFFSET sum(u) - VALUE_OFFSET sum(w); the last term is in the biases.
            #input_offset
            #requantize
        }
    });
    let last_block = (last > 0).then(|| {
        let first = (whole > 0).then(|| quote! { #blocks * CHANNEL_BLOCK });
        let requantize = channels(quote! { &last_sums }, first.clone());
        let weights = match &first {
            Some(first) => quote! { #weight.get(#first * #row_len..).unwrap_or(&[]) },
            None => quote! { #weight },
        };
        let offset = (whole == 0).then(|| {
            quote! {
                // sum(x w) = sum(u v) - VALUE_OFFSET sum(u) - VALUE_OFFSET sum(w); the last term is in the biases.
                #input_offset
            }
        });
        quote! {
            // The narrower last block.
            #offset
            let mut last_sums = [0i32; #last_lanes];
            kernels::dot_block(window, #weights, &mut last_sums);
            #requantize
        }
    });
    quote! {
        #whole_blocks
        #last_block
    }
}

/// One output row of a [`fused_relu`] layer: the whole blocks requantized by the kernel, then the
/// narrower last block (if any) by the same `ReluChannel`s.
fn emit_fused_row(layer: &QLayer, name: &str) -> TokenStream {
    let [weight, row_len, blocks, last_lanes, channels] = ["WEIGHT", "ROW_LEN", "BLOCKS", "LAST_LANES", "CHANNELS"].map(|what| const_ident(name, what));
    let offsets = quote! {
        // sum(x w) = sum(u v) - VALUE_OFFSET sum(u) - VALUE_OFFSET sum(w); the last term is in the biases.
    };
    if layer.kind.out_channels() % CHANNEL_BLOCK == 0 {
        return quote! {
            #offsets
            kernels::dot_blocks_relu(window, #weight, &#channels, outputs);
        };
    }
    quote! {
        #offsets
        let input_offset = VALUE_OFFSET * kernels::dot_blocks_relu(window, #weight, &#channels, outputs);
        // The narrower last block.
        let mut last_sums = [0i32; #last_lanes];
        kernels::dot_block(window, #weight.get(#blocks * CHANNEL_BLOCK * #row_len..).unwrap_or(&[]), &mut last_sums);
        let last = outputs.iter_mut().zip(#channels.iter()).skip(#blocks * CHANNEL_BLOCK);
        for ((y, channel), sum) in last.zip(&last_sums) {
            *y = channel.output(sum - input_offset);
        }
    }
}

pub(super) fn emit_layer(layer: &QLayer, step: &ArenaStep, name: &str, weights: &mut WeightsFile) -> Result<TokenStream, CodegenError> {
    let function = ident(name);
    let [read_at, write_at, weight, weight_at, bias, zero_point, clamp_min, clamp_max, out_channels, row_len, last_lanes] =
        ["READ_AT", "WRITE_AT", "WEIGHT", "WEIGHT_AT", "BIAS", "OUTPUT_ZERO_POINT", "CLAMP_MIN", "CLAMP_MAX", "OUT_CHANNELS", "ROW_LEN", "LAST_LANES"]
            .map(|what| const_ident(name, what));
    let channels = layer.kind.out_channels();
    let row = layer.kind.row_len();
    let [read_v, write_v, channels_v, row_v] = [step.reads.offset, step.writes.offset, channels, row].map(usize_literal);
    let at = usize_literal(weights.push_bytes(&pack_weights(&layer.weight, channels, row)));
    let biases = i32_vector(&folded_biases(&layer.bias, &layer.weight, row));
    let (requant_consts, _) = emit_requantization(layer, name)?;
    let output_consts = emit_output_consts(layer, name);
    let doc = layer_doc(layer, step, name);
    let blocks = const_ident(name, "BLOCKS");
    let blocks_const = (channels >= CHANNEL_BLOCK).then(|| {
        let whole = (fused_relu(layer) && channels % CHANNEL_BLOCK == 0).then(|| {
            quote! {
                // Every channel is in a whole block: the row kernel covers them all.
                const _: () = assert!(#blocks * CHANNEL_BLOCK == #out_channels);
            }
        });
        quote! {
            /// Whole blocks of [`CHANNEL_BLOCK`] output channels.
            const #blocks: usize = #out_channels / CHANNEL_BLOCK;
            #whole
        }
    });
    let last_const = (channels % CHANNEL_BLOCK != 0).then(|| {
        let lanes = usize_literal(channels % CHANNEL_BLOCK);
        quote! {
            /// Output channels of the narrower last block.
            const #last_lanes: usize = #lanes;
        }
    });
    let row_body = emit_row(layer, name);
    let bias_doc = quote! {
        /// int32 biases at scale s_in * s_w[c], the input zero point folded in, minus
        /// `VALUE_OFFSET * sum(w[c])` (the weights' offset).
    };
    let biases_and_requant = if fused_relu(layer) {
        let [multiplier, shift, channels] = ["MULTIPLIER", "SHIFT", "CHANNELS"].map(|what| const_ident(name, what));
        let multipliers = i32_vector(&layer.requant.iter().map(|r| r.multiplier).collect::<Vec<_>>());
        let shifts = i32_vector(&layer.requant.iter().map(|r| r.shift).collect::<Vec<_>>());
        quote! {
            #bias_doc
            const #bias: [i32; #out_channels] = #biases;
            /// Requantization multipliers (Q31) and shifts per output channel: s_in s_w[c] / s_out.
            const #multiplier: [i32; #out_channels] = #multipliers;
            const #shift: [i32; #out_channels] = #shifts;
            /// Bias and requantization per channel as the row kernel reads them (in 32-bit pieces:
            /// every channel saturates int8 at `kernels::SPLIT_ACC_MAX`, which the compiler checked).
            static #channels: [kernels::ReluChannel; #out_channels] = kernels::relu_channels(&#bias, &#multiplier, &#shift);
        }
    } else {
        quote! {
            #bias_doc
            static #bias: [i32; #out_channels] = #biases;
            #requant_consts
        }
    };
    let fused_assert = fused_relu(layer).then(|| {
        quote! {
            // The row kernel stores `clamp(scaled, 0, 255)`: right for this zero point and clamp only.
            const _: () = assert!(#zero_point == i8::MIN as i32 && #clamp_min == i8::MIN as i32 && #clamp_max == i8::MAX as i32);
        }
    });
    let common = quote! {
        const #read_at: usize = #read_v;
        const #write_at: usize = #write_v;
        const #out_channels: usize = #channels_v;
        const #row_len: usize = #row_v;
        #blocks_const
        #last_const
        /// Byte offset of the weights in [`WEIGHTS`]: offset-binary (`w + VALUE_OFFSET`), symmetric per
        /// output channel, in blocks of [`CHANNEL_BLOCK`] output channels, `[row][lane]` inside a block.
        const #weight_at: usize = #at;
        static #weight: &[u8] = weights(#weight_at, #out_channels * #row_len);
        #biases_and_requant
        #output_consts
        #fused_assert
    };
    Ok(match layer.kind {
        QKind::Conv1d { dilation, .. } => {
            let [in_len_c, in_channels_c, out_len_c, kernel_c, stride_c, dilation_c] =
                ["IN_LEN", "IN_CHANNELS", "OUT_LEN", "KERNEL", "STRIDE", "DILATION"].map(|what| const_ident(name, what));
            let (shape, bounds) = (emit_conv_shape(layer, name), emit_conv_bounds(name));
            let window = |input: TokenStream, start: TokenStream| {
                if dilation == 1 {
                    quote! { let window = &#input[#start..#start + #row_len]; }
                } else {
                    quote! {
                        // Dilated taps are not contiguous: gather them so the kernel reads one row.
                        let mut gathered = [0u8; #row_len];
                        for (tap, taps) in gathered.chunks_exact_mut(#in_channels_c).enumerate() {
                            let at = #start + tap * #dilation_c * #in_channels_c;
                            taps.copy_from_slice(&#input[at..at + #in_channels_c]);
                        }
                        let window = &gathered[..];
                    }
                }
            };
            let body = if step.in_place {
                let window = window(quote! { arena }, quote! { start });
                quote! {
                    const _: () = assert!(#out_channels <= #stride_c * #in_channels_c);

                    #[doc = #doc]
                    fn #function(arena: &mut [u8; ARENA_BYTES]) {
                        for position in 0..#out_len_c {
                            let start = #read_at + position * #stride_c * #in_channels_c;
                            // The whole output row is computed before it is stored (see the in-place rule).
                            let mut row = [0u8; #out_channels];
                            let outputs = &mut row[..];
                            #window
                            #row_body
                            let at = #write_at + position * #out_channels;
                            arena[at..at + #out_channels].copy_from_slice(&row);
                        }
                    }
                }
            } else {
                let window = window(quote! { input }, quote! { start });
                let disjoint = emit_conv_disjoint(name);
                quote! {
                    #disjoint

                    #[doc = #doc]
                    fn #function(arena: &mut [u8; ARENA_BYTES]) {
                        let (input, output) = regions(arena, #read_at, #in_len_c * #in_channels_c, #write_at, #out_len_c * #out_channels);
                        for (position, outputs) in output.chunks_exact_mut(#out_channels).enumerate() {
                            let start = position * #stride_c * #in_channels_c;
                            #window
                            #row_body
                        }
                    }
                }
            };
            quote! {
                #shape
                #common
                const _: () = assert!(#row_len == #kernel_c * #in_channels_c);
                #bounds
                #body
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
                fn #function(arena: &mut [u8; ARENA_BYTES]) {
                    let (window, outputs) = regions(arena, #read_at, #in_features_c, #write_at, #out_channels);
                    #row_body
                }
            }
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn packed_blocks_hold_each_tap_of_their_lanes_in_order() {
        // 10 channels (a block of 8 and one of 2), rows of 3: w[c][t] = 10 c + t.
        let weight: Vec<i8> = (0..10).flat_map(|c| (0..3).map(move |t| (10 * c + t) as i8)).collect();
        let packed = pack_weights(&weight, 10, 3);
        assert_eq!(packed.len(), 30);
        let stored = |c: i32, t: i32| (10 * c + t + VALUE_OFFSET) as u8;
        assert_eq!(&packed[..8], &(0..8).map(|c| stored(c, 0)).collect::<Vec<_>>()[..]);
        assert_eq!(&packed[8..16], &(0..8).map(|c| stored(c, 1)).collect::<Vec<_>>()[..]);
        assert_eq!(&packed[24..], &[stored(8, 0), stored(9, 0), stored(8, 1), stored(9, 1), stored(8, 2), stored(9, 2)]);
    }

    /// The compiler checked each split channel's saturation with its own `SplitMultiplier`; the
    /// runtime's `ReluChannel`, which the fused kernel uses, must be the same split and give the
    /// reference requantization's byte.
    #[test]
    fn the_runtimes_relu_channels_split_as_the_compiler_checked() {
        use crate::quantize::fixed::{QuantizedMultiplier, SplitMultiplier};
        use tinylidar_runtime::kernels::ReluChannel;
        let mut checked = 0;
        for real in [0.00031, 0.0021, 0.0047, 0.013, 0.029, 0.061, 0.097] {
            let q = QuantizedMultiplier::from_real(real);
            let Some(split) = SplitMultiplier::new(q) else { continue };
            let channel = ReluChannel::new(-5, q.multiplier, q.shift);
            assert_eq!(
                (channel.low, channel.middle, channel.high, channel.rounding, channel.shift),
                (split.low, split.middle, split.high, split.rounding, split.shift),
                "{real}"
            );
            for acc in (-300..200_000).step_by(7) {
                let want = (q.apply(acc) + i8::MIN as i32).clamp(i8::MIN as i32, i8::MAX as i32) - i8::MIN as i32;
                assert_eq!(channel.output(acc + 5) as i32, want, "{real}, acc {acc}");
            }
            checked += 1;
        }
        assert!(checked >= 5, "only {checked} scales have the split form");
    }

    #[test]
    fn folding_the_weight_offset_keeps_every_dot_product() {
        let (x, w, bias) = ([-128i8, -3, 0, 5, 127], [127i8, -127, 2, -1, 64], 1000);
        let exact = bias + x.iter().zip(&w).map(|(&a, &b)| a as i32 * b as i32).sum::<i32>();
        let folded = folded_biases(&[bias], &w, w.len())[0];
        let (u, v): (Vec<i32>, Vec<i32>) = (x.iter().map(|&a| a as i32 + VALUE_OFFSET).collect(), w.iter().map(|&b| b as i32 + VALUE_OFFSET).collect());
        let uv: i32 = u.iter().zip(&v).map(|(a, b)| a * b).sum();
        assert_eq!(folded + uv - VALUE_OFFSET * u.iter().sum::<i32>(), exact);
    }
}
