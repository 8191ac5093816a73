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

/// The helpers the module's layers use; `in_kernel` tells the layers that run a runtime kernel
/// instead (the tiled shape), which need no dot product or ReLU here.
pub fn emit_helpers(plan: &PingPongPlan, in_kernel: impl Fn(&crate::ir::Node) -> bool) -> TokenStream {
    let own = |node: &&crate::ir::Node| !in_kernel(node);
    let uses = |wanted: Activation| plan.graph.nodes.iter().filter(own).any(|node| node.op.activation() == wanted);
    let uses_dense_or_conv = plan.graph.nodes.iter().filter(own).any(|node| !matches!(node.op, Op::Flatten { .. }));
    let tanh = plan.graph.nodes.iter().any(|node| node.op.activation() == Activation::Tanh);
    let dot = uses_dense_or_conv.then(emit_dot);
    let relu = uses(Activation::Relu).then(emit_relu);
    let tanh = tanh.then(emit_tanh);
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

/// The module's `tanh` and `exp`: the items of `codegen/tanh.rs` (see there), verbatim.
pub(super) fn emit_tanh() -> TokenStream {
    include_str!("tanh.rs").parse().expect("codegen/tanh.rs is Rust (the compiler compiles it as codegen::tanh)")
}
