//! The small maths kernels every generated module carries: a dot product, ReLU and, when the
//! model needs it, tanh. `core` has no `tanh` or `exp` for `f32` (they live in std), so the module
//! brings its own.

use proc_macro2::TokenStream;
use quote::quote;

use crate::ir::{Activation, Op};
use crate::plan::PingPongPlan;

/// Lanes of the dot product's partial sums. Eight independent accumulators let LLVM vectorise the
/// loop (float addition is not associative, so it will not reorder a single running sum).
pub const DOT_LANES: usize = 8;

pub fn emit_helpers(plan: &PingPongPlan) -> TokenStream {
    let uses = |wanted: Activation| plan.graph.nodes.iter().any(|node| node.op.activation() == wanted);
    let uses_dense_or_conv = plan.graph.nodes.iter().any(|node| !matches!(node.op, Op::Flatten { .. }));
    let dot = uses_dense_or_conv.then(emit_dot);
    let relu = uses(Activation::Relu).then(emit_relu);
    let tanh = uses(Activation::Tanh).then(emit_tanh);
    quote! { #dot #relu #tanh }
}

fn emit_dot() -> TokenStream {
    let lanes = proc_macro2::Literal::usize_unsuffixed(DOT_LANES);
    quote! {
        /// Bytes of one f32 weight in [`WEIGHTS`] (little-endian).
        const F32_BYTES: usize = 4;

        /// Lanes of partial sums in [`dot`]; independent sums let the loop vectorise.
        const DOT_LANES: usize = #lanes;

        /// The f32 whose little-endian bytes start `bytes` (an unaligned load on little-endian targets).
        /// Callers pass `chunks_exact(F32_BYTES)` chunks; `first_chunk` rather than indexing leaves no
        /// panic path where the optimiser cannot see that length (a shorter slice would read 0.0).
        #[inline(always)]
        fn f32_at(bytes: &[u8]) -> f32 {
            match bytes.first_chunk::<F32_BYTES>() {
                Some(bytes) => f32::from_le_bytes(*bytes),
                None => 0.0,
            }
        }

        /// Dot product of `a` with the little-endian f32 weights `w` (`4 * a.len()` bytes).
        #[inline(always)]
        fn dot(a: &[f32], w: &[u8]) -> f32 {
            let mut lanes = [0.0f32; DOT_LANES];
            let a_chunks = a.chunks_exact(DOT_LANES);
            let w_chunks = w.chunks_exact(DOT_LANES * F32_BYTES);
            let tail: f32 = a_chunks.remainder().iter().zip(w_chunks.remainder().chunks_exact(F32_BYTES)).map(|(x, y)| x * f32_at(y)).sum();
            for (x, y) in a_chunks.zip(w_chunks) {
                for ((lane, x), y) in lanes.iter_mut().zip(x).zip(y.chunks_exact(F32_BYTES)) {
                    *lane += x * f32_at(y);
                }
            }
            lanes.iter().sum::<f32>() + tail
        }
    }
}

fn emit_relu() -> TokenStream {
    quote! {
        /// max(x, 0).
        #[inline(always)]
        fn relu(x: f32) -> f32 {
            if x > 0.0 { x } else { 0.0 }
        }
    }
}

pub(super) fn emit_tanh() -> TokenStream {
    quote! {
        /// Beyond this |x|, tanh(x) rounds to +-1 in f32 (1 - tanh(9) = 3e-8 < half an ulp of 1).
        const TANH_SATURATION: f32 = 9.0;

        /// tanh(x) = 1 - 2 / (exp(2x) + 1) for x >= 0, odd symmetry otherwise. Absolute error below
        /// 3e-7 over all finite inputs (the compiler's tests sweep it against std's tanh).
        pub fn tanh(x: f32) -> f32 {
            let magnitude = if x < 0.0 { -x } else { x };
            let t = if magnitude >= TANH_SATURATION {
                1.0
            } else {
                1.0 - 2.0 / (exp(2.0 * magnitude) + 1.0)
            };
            if x < 0.0 { -t } else { t }
        }

        const LOG2_E: f32 = core::f32::consts::LOG2_E;
        /// ln 2 split in a high part exact in f32 and a low correction (Cody-Waite reduction).
        const LN_2_HIGH: f32 = 0.693_145_75;
        const LN_2_LOW: f32 = 1.428_606_8e-6;
        /// Taylor coefficients 1/n! of exp on the reduced range |r| <= ln(2)/2.
        const EXP_TAYLOR: [f32; 7] = [1.0, 1.0, 0.5, 1.0 / 6.0, 1.0 / 24.0, 1.0 / 120.0, 1.0 / 720.0];
        /// f32 exponent bias and mantissa width, to build 2^k from its bits.
        const F32_EXPONENT_BIAS: i32 = 127;
        const F32_MANTISSA_BITS: u32 = 23;

        /// exp(x) for 0 <= x <= 2 * TANH_SATURATION: x = k ln 2 + r, exp(r) by a degree-6 Taylor
        /// polynomial (relative error below 2e-7 for |r| <= 0.35), times 2^k built from bits.
        fn exp(x: f32) -> f32 {
            let k = (x * LOG2_E + 0.5) as i32;
            let r = (x - k as f32 * LN_2_HIGH) - k as f32 * LN_2_LOW;
            let mut polynomial = 0.0f32;
            for coefficient in EXP_TAYLOR.iter().rev() {
                polynomial = polynomial * r + coefficient;
            }
            let scale = f32::from_bits(((k + F32_EXPONENT_BIAS) as u32) << F32_MANTISSA_BITS);
            polynomial * scale
        }
    }
}
