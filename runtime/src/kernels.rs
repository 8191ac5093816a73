//! Integer kernels that generated int8 modules call when they are compiled for a core where the
//! compiler's own loops are not the fastest shape (`--target pico` and `--target qemu-m0`: the
//! Cortex-M0+ of the RP2040).
//!
//! # The channel-blocked dot product
//!
//! [`dot_block`] computes `LANES` dot products at once, `sums[lane] = sum_t x[t] * w[t][lane]` over
//! unsigned bytes, and [`dot_blocks`] a row of such blocks plus the input sum. Each loaded input
//! byte is shared by all lanes of a block, and the compiler packs the weights in the order the
//! loop reads them (`[tap][lane]` inside a block of output channels). Generated modules keep
//! activations and weights offset-binary (`v + 128`, a `u8`) for it and fold the offsets into
//! their biases (the module's header gives the identity), because on ARMv6-M an unsigned byte loads
//! in one instruction with an immediate offset while a signed one needs an index register.
//!
//! On `thumbv6m` the 8- and 4-lane blocks and rows of 8-lane blocks run hand-scheduled Thumb-1
//! loops (`kernels::cortex_m0`, built for ARMv6-M only): one LDRB per input, then LDRB, MULS, ADD
//! per multiply-accumulate, with the eight running sums in registers, about 3.2 instructions per
//! MAC where rustc's best loop needs 5; the row loop adds each input to the window sum during its
//! first block. Every other target and lane count uses the portable loops ([`dot_block_portable`],
//! [`dot_blocks_portable`]), the assembly's twins: the QEMU tests compare a module using this kernel under qemu-system-arm bit for
//! bit with the host build of the same module (the twin), which tests/int8.rs checks against the
//! reference interpreter on every recorded scan.

/// Output channels per block of the generated Cortex-M0 kernels: eight running sums fit the
/// Thumb-1 register file beside the two pointers, the input byte and the weight byte.
pub const M0_CHANNEL_BLOCK: usize = 8;

/// Sets `sums[lane] = sum_t x[t] * w[t * LANES + lane]` for `t` in `0..min(x.len(), w.len() / LANES)`,
/// in wrapping i32 arithmetic (rows of u8 x u8 products stay far below 2^31 for any layer the
/// compiler emits: 255 * 255 * 33,000 < 2^31).
#[inline(always)]
pub fn dot_block<const LANES: usize>(x: &[u8], w: &[u8], sums: &mut [i32; LANES]) {
    #[cfg(all(target_arch = "arm", not(target_feature = "v7")))]
    if cortex_m0::sums(x, w, sums) {
        return;
    }
    dot_block_portable(x, w, sums);
}

/// [`dot_block`] for `BLOCKS` consecutive blocks of [`M0_CHANNEL_BLOCK`] lanes over the same inputs
/// (`w` holds the blocks one after another, `M0_CHANNEL_BLOCK * x.len()` bytes each), and returns
/// `sum(x)`, which the offset-binary correction needs: one call per output row.
#[inline(always)]
pub fn dot_blocks<const BLOCKS: usize>(x: &[u8], w: &[u8], sums: &mut [[i32; M0_CHANNEL_BLOCK]; BLOCKS]) -> i32 {
    #[cfg(all(target_arch = "arm", not(target_feature = "v7")))]
    if let Some(sum) = cortex_m0::blocks8(x, w, sums) {
        return sum;
    }
    dot_blocks_portable(x, w, sums)
}

/// The portable twin of [`dot_blocks`]' assembly: [`dot_block_portable`] per block, then `sum(x)`.
#[inline(always)]
pub fn dot_blocks_portable<const BLOCKS: usize>(x: &[u8], w: &[u8], sums: &mut [[i32; M0_CHANNEL_BLOCK]; BLOCKS]) -> i32 {
    let block_len = M0_CHANNEL_BLOCK * x.len();
    for (block, sums) in sums.iter_mut().enumerate() {
        let weights = block.checked_mul(block_len).and_then(|at| w.get(at..)).unwrap_or(&[]);
        dot_block_portable(x, weights, sums);
    }
    sum_u8(x)
}

/// The portable twin of the assembly: sets `sums` to the same sums, one tap at a time.
#[inline(always)]
pub fn dot_block_portable<const LANES: usize>(x: &[u8], w: &[u8], sums: &mut [i32; LANES]) {
    *sums = [0; LANES];
    for (&input, taps) in x.iter().zip(w.chunks_exact(LANES)) {
        for (sum, &weight) in sums.iter_mut().zip(taps) {
            *sum = sum.wrapping_add(input as i32 * weight as i32);
        }
    }
}

/// `sum(x)`: the input sum the offset-binary correction needs once per window.
#[inline(always)]
pub fn sum_u8(x: &[u8]) -> i32 {
    x.iter().map(|&v| v as i32).sum()
}

#[cfg(all(target_arch = "arm", not(target_feature = "v7")))]
pub mod cortex_m0;

#[cfg(test)]
mod tests {
    use super::*;

    /// The kernel against the textbook double loop, for every lane count the compiler emits and
    /// rows that do and do not fill whole steps.
    #[test]
    fn blocked_sums_are_the_plain_dot_products() {
        fn check<const LANES: usize>(taps: usize) {
            let x: [u8; 64] = core::array::from_fn(|i| (i as u8).wrapping_mul(37).wrapping_add(11));
            let w: [u8; 64 * 8] = core::array::from_fn(|i| (i as u8).wrapping_mul(101).wrapping_add(3));
            let mut sums = [7i32; LANES];
            dot_block::<LANES>(&x[..taps], &w[..taps * LANES], &mut sums);
            for (lane, &sum) in sums.iter().enumerate() {
                let expected: i32 = (0..taps).map(|t| x[t] as i32 * w[t * LANES + lane] as i32).sum::<i32>();
                assert_eq!(sum, expected, "{LANES} lanes, {taps} taps, lane {lane}");
            }
        }
        for taps in [0, 1, 7, 8, 10, 16, 17, 64] {
            check::<8>(taps);
            check::<4>(taps);
            check::<2>(taps);
            check::<1>(taps);
        }
    }

    #[test]
    fn consecutive_blocks_are_single_blocks_and_the_input_sum_comes_along() {
        let x: [u8; 40] = core::array::from_fn(|i| (i as u8).wrapping_mul(53).wrapping_add(200));
        let w: [u8; 3 * 8 * 40] = core::array::from_fn(|i| (i as u8).wrapping_mul(29).wrapping_add(7));
        for taps in [0, 1, 8, 10, 16, 17, 33, 40] {
            let mut sums = [[-1i32; 8]; 3];
            let sum = dot_blocks::<3>(&x[..taps], &w[..3 * 8 * taps], &mut sums);
            assert_eq!(sum, x[..taps].iter().map(|&v| v as i32).sum::<i32>(), "{taps} taps");
            for (block, got) in sums.iter().enumerate() {
                let mut want = [0i32; 8];
                dot_block::<8>(&x[..taps], &w[block * 8 * taps..(block + 1) * 8 * taps], &mut want);
                assert_eq!(*got, want, "{taps} taps, block {block}");
            }
        }
    }

    #[test]
    fn a_short_weight_row_bounds_the_taps() {
        let mut sums = [0i32; 4];
        dot_block::<4>(&[1, 1, 1], &[1, 2, 3, 4, 5, 6, 7, 8], &mut sums);
        assert_eq!(sums, [6, 8, 10, 12]);
    }
}
