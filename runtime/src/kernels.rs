//! Integer kernels that generated int8 modules call when they are compiled for a core where the
//! compiler's own loops are not the fastest shape: `--target pico` and `--target qemu-m0` (the
//! Cortex-M0+ of the RP2040, the channel-blocked kernels below), and `--target host` and
//! `--target jetson-ros` (64-bit application cores, [`tiled`]).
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
//!
//! # The fused ReLU row
//!
//! [`dot_blocks_relu`] is [`dot_blocks`] for the layers that end in the fused ReLU at int8's
//! bottom (all hidden layers of TinyLidarNet and MLP256): it also adds each channel's bias,
//! requantizes with gemmlowp's rounding in 32-bit pieces ([`ReluChannel`]; ARMv6-M has no 64-bit
//! product) and stores the offset-binary output bytes. On ARMv6-M this runs in the same assembly,
//! right after each block's sums, about 21 instructions for a positive output and 9 for one the
//! ReLU zeroes, against about 30 and 15 that rustc makes of the same arithmetic around a sums
//! array. Its twin is [`dot_blocks_relu_portable`]; the unit tests check [`ReluChannel::output`]
//! against gemmlowp's 64-bit formula.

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

/// Bits of each of the three pieces a Q31 multiplier is split into for [`ReluChannel`]: a
/// piece times an accumulator up to [`SPLIT_ACC_MAX`], plus carries, stays below 2^32.
pub const SPLIT_PIECE_BITS: u32 = 11;
/// The largest accumulator the split requantization multiplies; the compiler only splits channels
/// whose output saturates there, so larger ones give the same byte.
pub const SPLIT_ACC_MAX: u32 = (1 << (32 - SPLIT_PIECE_BITS)) - 1;
/// gemmlowp's nudge of the high multiply, 2^30.
const HIGH_MUL_NUDGE_BIT: u32 = 30;

/// One output channel of a layer whose requantization ends in the fused ReLU at int8's bottom
/// (output zero point -128, clamp -128..=127): its folded bias and its multiplier `M` (Q31) and
/// right shift `r` in the 32-bit pieces gemmlowp's rounding needs on a core without a 64-bit
/// product. Laid out as the Cortex-M0 row loop loads it (`#[repr(C)]`, two LDMs).
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ReluChannel {
    /// The int32 bias, offsets folded in (the module's header says which).
    pub bias: i32,
    /// Bits 0..11 of `M`.
    pub low: u32,
    /// Bits 11..22 of `M`.
    pub middle: u32,
    /// Bits 22..31 of `M`.
    pub high: u32,
    /// The high multiply's and the division's rounding terms, `2^30 + 2^(30 + r)` (only `2^30`
    /// for `r = 0`), over `2^(2 * SPLIT_PIECE_BITS)`.
    pub rounding: u32,
    /// `31 + r - 2 * SPLIT_PIECE_BITS`.
    pub shift: u32,
}

impl ReluChannel {
    /// The channel of `bias`, `multiplier` (Q31, positive) and `shift` (gemmlowp's exponent, `<= 0`:
    /// a right shift of `-shift`), at compile time.
    pub const fn new(bias: i32, multiplier: i32, shift: i32) -> Self {
        let m = multiplier as u32;
        let right = (-shift) as u32;
        let top = 2 * SPLIT_PIECE_BITS;
        let mask = (1 << SPLIT_PIECE_BITS) - 1;
        let division = if right > 0 { 1 << (HIGH_MUL_NUDGE_BIT + right - top) } else { 0 };
        ReluChannel {
            bias,
            low: m & mask,
            middle: (m >> SPLIT_PIECE_BITS) & mask,
            high: m >> top,
            rounding: (1 << (HIGH_MUL_NUDGE_BIT - top)) + division,
            shift: 31 + right - top,
        }
    }

    /// The stored (offset-binary) output byte for `dot`, the channel's dot product with the
    /// offsets of the inputs already taken off: `acc = dot + bias`; 0 (int8's -128, the ReLU) for
    /// `acc <= 0`; else gemmlowp's `floor((acc M + 2^30 + 2^(30 + r)) / 2^(31 + r))`, summed over
    /// the pieces with carries, up to 255.
    #[inline(always)]
    pub fn output(&self, dot: i32) -> u8 {
        let acc = dot.wrapping_add(self.bias);
        if acc <= 0 {
            return 0;
        }
        let magnitude = (acc as u32).min(SPLIT_ACC_MAX);
        let low = magnitude * self.low;
        let middle = magnitude * self.middle + (low >> SPLIT_PIECE_BITS);
        let high = magnitude * self.high + self.rounding + (middle >> SPLIT_PIECE_BITS);
        (high >> self.shift).min(u8::MAX as u32) as u8
    }
}

/// [`ReluChannel::new`] for every channel of a layer, at compile time.
pub const fn relu_channels<const N: usize>(biases: &[i32; N], multipliers: &[i32; N], shifts: &[i32; N]) -> [ReluChannel; N] {
    let mut channels = [ReluChannel { bias: 0, low: 0, middle: 0, high: 0, rounding: 0, shift: 0 }; N];
    let mut c = 0;
    while c < N {
        channels[c] = ReluChannel::new(biases[c], multipliers[c], shifts[c]);
        c += 1;
    }
    channels
}

/// One output row of a ReLU layer, whole blocks only: for each whole block of
/// [`M0_CHANNEL_BLOCK`] bytes of `out` (and as many `channels` and weight blocks), the 8-lane dot
/// products of `x` with that block of `w`, corrected by `-128 sum(x)` for the offset-binary inputs,
/// requantized by [`ReluChannel::output`] into `out`. Returns `sum(x)` for the caller's remaining
/// lanes. On ARMv6-M the sums never leave registers: the requantization runs in the same
/// assembly, 8 lanes unrolled.
#[inline(always)]
pub fn dot_blocks_relu(x: &[u8], w: &[u8], channels: &[ReluChannel], out: &mut [u8]) -> i32 {
    #[cfg(all(target_arch = "arm", not(target_feature = "v7")))]
    if let Some(sum) = cortex_m0::blocks8_relu(x, w, channels, out) {
        return sum;
    }
    dot_blocks_relu_portable(x, w, channels, out)
}

/// The portable twin of [`dot_blocks_relu`]' assembly: [`dot_block_portable`] per block, then
/// [`ReluChannel::output`] per lane. Blocks short of weights or channels are left alone.
#[inline(always)]
pub fn dot_blocks_relu_portable(x: &[u8], w: &[u8], channels: &[ReluChannel], out: &mut [u8]) -> i32 {
    let input_sum = sum_u8(x);
    let offset = input_sum.wrapping_mul(VALUE_OFFSET);
    let block_len = M0_CHANNEL_BLOCK * x.len();
    let blocks = out.chunks_exact_mut(M0_CHANNEL_BLOCK).zip(channels.chunks_exact(M0_CHANNEL_BLOCK));
    for (block, (out, channels)) in blocks.enumerate() {
        let Some(weights) = block.checked_mul(block_len).and_then(|at| w.get(at..at + block_len)) else { break };
        let mut sums = [0i32; M0_CHANNEL_BLOCK];
        dot_block_portable(x, weights, &mut sums);
        for ((y, &sum), channel) in out.iter_mut().zip(&sums).zip(channels) {
            *y = channel.output(sum.wrapping_sub(offset));
        }
    }
    input_sum
}

/// The offset of offset-binary bytes, `v + 128`.
const VALUE_OFFSET: i32 = 128;

#[cfg(all(target_arch = "arm", not(target_feature = "v7")))]
pub mod cortex_m0;
pub mod tiled;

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

    /// gemmlowp's requantization in 64-bit arithmetic (SaturatingRoundingDoublingHighMul, then
    /// RoundingDivideByPOT), the zero point -128 and the clamp, stored offset-binary: what
    /// `ReluChannel::output` must give without 64-bit products.
    fn gemmlowp_relu_byte(acc: i32, multiplier: i32, shift: i32) -> u8 {
        let product = acc as i64 * multiplier as i64;
        let nudge = if product >= 0 { 1 << 30 } else { 1 - (1 << 30) };
        let high = ((product + nudge) / (1i64 << 31)) as i32;
        let exponent = -shift;
        let mask = (1i32 << exponent) - 1;
        let remainder = high & mask;
        let threshold = (mask >> 1) + (high < 0) as i32;
        let divided = (high >> exponent) + (remainder > threshold) as i32;
        ((divided - 128).clamp(-128, 127) + 128) as u8
    }

    #[test]
    fn relu_channels_requantize_as_gemmlowp_does() {
        // Multipliers across Q31's range and right shifts whose output saturates by SPLIT_ACC_MAX
        // (the compiler's condition for the split form).
        for multiplier in [1 << 30, 1_217_782_230, 1_574_846_217, 2_134_395_628, i32::MAX] {
            for shift in -12..=0 {
                let bias = -777;
                let channel = ReluChannel::new(bias, multiplier, shift);
                let mut acc = -5000i32;
                while acc < SPLIT_ACC_MAX as i32 + 5000 {
                    let want = gemmlowp_relu_byte(acc, multiplier, shift);
                    assert_eq!(channel.output(acc - bias), want, "acc {acc}, M {multiplier}, shift {shift}");
                    acc += if acc.unsigned_abs() < 70_000 { 1 } else { 997 };
                }
                for acc in [SPLIT_ACC_MAX as i32, SPLIT_ACC_MAX as i32 + 1, i32::MAX - bias.abs()] {
                    assert_eq!(channel.output(acc - bias), 255, "saturated at {acc}, shift {shift}");
                }
            }
        }
    }

    #[test]
    fn fused_relu_rows_are_blocked_sums_requantized() {
        let x: [u8; 40] = core::array::from_fn(|i| (i as u8).wrapping_mul(53).wrapping_add(200));
        let w: [u8; 3 * 8 * 40] = core::array::from_fn(|i| (i as u8).wrapping_mul(29).wrapping_add(7));
        let channels: [ReluChannel; 24] = core::array::from_fn(|c| ReluChannel::new(-300_000 + 40_000 * c as i32, 1_500_000_000 + 20_000_000 * c as i32, -(c as i32 % 9)));
        for taps in [0, 1, 8, 10, 16, 17, 33, 40] {
            for blocks in 1..=3 {
                // One byte past the whole blocks: the kernel must leave it alone.
                let mut out = [0xA5u8; 25];
                let sum = dot_blocks_relu(&x[..taps], &w[..3 * 8 * taps], &channels[..8 * blocks], &mut out[..8 * blocks + 1]);
                assert_eq!(sum, x[..taps].iter().map(|&v| v as i32).sum::<i32>(), "{taps} taps");
                for block in 0..blocks {
                    let mut sums = [0i32; 8];
                    dot_block::<8>(&x[..taps], &w[block * 8 * taps..(block + 1) * 8 * taps], &mut sums);
                    for lane in 0..8 {
                        let c = block * 8 + lane;
                        assert_eq!(out[c], channels[c].output(sums[lane] - 128 * sum), "{taps} taps, channel {c}");
                    }
                }
                assert_eq!(out[8 * blocks], 0xA5, "{taps} taps, {blocks} blocks: the byte after the blocks");
            }
        }
        // Somewhere in there both ends of the ReLU and values between occur.
        let mut out = [0u8; 24];
        dot_blocks_relu(&x, &w, &channels, &mut out);
        assert!(out.contains(&0) && out.iter().any(|&v| v > 0 && v < 255), "{out:?}");
    }

    #[test]
    fn a_short_weight_row_bounds_the_taps() {
        let mut sums = [0i32; 4];
        dot_block::<4>(&[1, 1, 1], &[1, 2, 3, 4, 5, 6, 7, 8], &mut sums);
        assert_eq!(sums, [6, 8, 10, 12]);
    }
}
