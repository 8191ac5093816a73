//! Fixed-point arithmetic of the TFLite int8 scheme (gemmlowp's rounding rules).
//!
//! A real multiplier `M` in (0, 1) is stored as an int32 `multiplier` in [2^30, 2^31) and a shift,
//! `M = multiplier * 2^(shift - 31)`. An int32 accumulator is rescaled by
//! `rounding_divide_by_pot(saturating_rounding_doubling_high_mul(acc << max(shift, 0), multiplier), max(-shift, 0))`
//! exactly as TFLite's `MultiplyByQuantizedMultiplier` does, so our results are comparable with
//! what TensorFlow Lite Micro computes on the paper's boards.
//!
//! These are the compiler-side definitions used by the quantizer and the reference interpreter.
//! The generated module carries its own copy, emitted as text by the code generator; the two are
//! tested against each other bit for bit on every recorded scan.

/// An int32 multiplier and a power-of-two shift standing for a positive real factor.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct QuantizedMultiplier {
    /// In [2^30, 2^31), or 0 for a zero factor.
    pub multiplier: i32,
    /// Left shift (positive) or right shift (negative) applied around the multiplication.
    pub shift: i32,
}

impl QuantizedMultiplier {
    /// TFLite's `QuantizeMultiplier`: split `real` into a Q31 mantissa and an exponent, rounding the
    /// mantissa to nearest. Factors too small to represent (below 2^-31) become zero.
    pub fn from_real(real: f64) -> QuantizedMultiplier {
        if !(real.is_finite() && real > 0.0) {
            return QuantizedMultiplier { multiplier: 0, shift: 0 };
        }
        let (mantissa, mut shift) = frexp(real);
        let mut q = (mantissa * (1i64 << 31) as f64).round() as i64;
        if q == 1i64 << 31 {
            q /= 2;
            shift += 1;
        }
        if shift < -31 {
            return QuantizedMultiplier { multiplier: 0, shift: 0 };
        }
        QuantizedMultiplier { multiplier: q as i32, shift }
    }

    /// The real factor this stands for.
    pub fn to_real(self) -> f64 {
        self.multiplier as f64 * 2f64.powi(self.shift - 31)
    }

    /// `MultiplyByQuantizedMultiplier(x, multiplier, shift)`.
    pub fn apply(self, x: i32) -> i32 {
        let left = self.shift.max(0);
        let right = (-self.shift).max(0);
        rounding_divide_by_pot(saturating_rounding_doubling_high_mul(x.wrapping_shl(left as u32), self.multiplier), right)
    }
}

/// Bits of each piece of a multiplier in [`SplitMultiplier`].
pub const SPLIT_PIECE_BITS: u32 = 11;
/// Largest accumulator magnitude [`SplitMultiplier`] computes with: a product of it and an 11-bit
/// piece plus the carries stays below 2^32.
pub const SPLIT_ACC_MAX: u32 = (1 << 21) - 1;
/// Largest right shift [`SplitMultiplier`] takes (its rounding term must stay below 2^31).
pub const SPLIT_MAX_RIGHT_SHIFT: i32 = 20;
/// Smallest result magnitude that clamps to an int8 limit from any zero point.
const SATURATED: i64 = 256;

/// [`QuantizedMultiplier::apply`] for a right shift without 64-bit products (ARMv6-M has no
/// 32x32->64 multiply): gemmlowp's two roundings are one,
/// `|y| = floor((|acc| M + 2^30 - [acc < 0] + 2^(30 + right)) / 2^(31 + right))` (for `right > 0`;
/// `2^30 - [acc < 0]` alone for `right = 0`), with `M` in three 11-bit pieces so every partial sum fits
/// 32 bits for `|acc| <= SPLIT_ACC_MAX`. Larger magnitudes are clamped to that: only multipliers
/// for which it already gives `|y| >= 256` are split, so the int8 result is the same.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct SplitMultiplier {
    pub low: u32,
    pub middle: u32,
    pub high: u32,
    /// The rounding terms above bit 22: `(2^30 + 2^(30 + right)) / 2^22`.
    pub rounding: u32,
    /// `31 + right - 22`.
    pub shift: u32,
}

impl SplitMultiplier {
    /// The split form of `q`, if it has one: a right shift (or none), a positive multiplier, and a
    /// result that saturates int8 at [`SPLIT_ACC_MAX`].
    pub fn new(q: QuantizedMultiplier) -> Option<SplitMultiplier> {
        let right = -q.shift;
        if q.multiplier <= 0 || !(0..=SPLIT_MAX_RIGHT_SHIFT).contains(&right) {
            return None;
        }
        let m = q.multiplier as u32;
        let mask = (1 << SPLIT_PIECE_BITS) - 1;
        let division = if right > 0 { 1u32 << (30 + right - 22) } else { 0 };
        let split = SplitMultiplier {
            low: m & mask,
            middle: (m >> SPLIT_PIECE_BITS) & mask,
            high: m >> (2 * SPLIT_PIECE_BITS),
            rounding: (1 << (30 - 22)) + division,
            shift: (31 + right - 22) as u32,
        };
        let at_cap = |negative| (q.apply(if negative { -(SPLIT_ACC_MAX as i32) } else { SPLIT_ACC_MAX as i32 }) as i64).abs();
        (at_cap(false) >= SATURATED && at_cap(true) >= SATURATED).then_some(split)
    }

    /// The scaled accumulator, equal to `QuantizedMultiplier::apply` wherever that is below 256 in
    /// magnitude, and at least 256 in magnitude (same sign) elsewhere. The generated module's
    /// `requantize_split` is this computation.
    pub fn apply(self, acc: i32) -> i32 {
        let negative = acc < 0;
        let mask = (1 << SPLIT_PIECE_BITS) - 1;
        let magnitude = acc.unsigned_abs().min(SPLIT_ACC_MAX);
        let borrow = if negative { mask } else { 0 };
        let low = magnitude * self.low + borrow;
        let middle = magnitude * self.middle + borrow + (low >> SPLIT_PIECE_BITS);
        let high = magnitude * self.high + self.rounding - negative as u32 + (middle >> SPLIT_PIECE_BITS);
        let scaled = (high >> self.shift) as i32;
        if negative { -scaled } else { scaled }
    }
}

/// A positive f64 factor held exactly as integers, `value = mantissa * 2^-shift`, so that
/// `round(f64(acc) * value)` (LiteRT's reference FULLY_CONNECTED) can be reproduced without floating
/// point: the exact product `acc * mantissa` (at most 31 + 53 bits) is rounded to f64's 53
/// significant bits, ties to even, as the f64 multiply does, then to an integer, ties away from zero
/// as C's `round` does.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct ExactScale {
    /// The f64's significand, in [2^52, 2^53).
    pub mantissa: u64,
    /// Right shift; in [1, 127) for every factor this accepts.
    pub shift: u32,
}

/// Significant bits of an f64.
pub const F64_SIGNIFICANT_BITS: u32 = 53;

impl ExactScale {
    /// `None` for factors that are not positive normal f64 values in [2^-70, 2^40) (requantization
    /// factors are far inside).
    pub fn from_f64(value: f64) -> Option<ExactScale> {
        if !(value.is_normal() && value > 0.0 && (2f64.powi(-70)..2f64.powi(40)).contains(&value)) {
            return None;
        }
        let bits = value.to_bits();
        let exponent = ((bits >> 52) & 0x7ff) as i32 - 1075;
        let mantissa = (bits & ((1u64 << 52) - 1)) | (1u64 << 52);
        Some(ExactScale { mantissa, shift: (-exponent) as u32 })
    }

    pub fn to_f64(self) -> f64 {
        self.mantissa as f64 * 2f64.powi(-(self.shift as i32))
    }

    /// `round(f64(acc) * self)`, saturated to i32.
    pub fn apply(self, acc: i32) -> i32 {
        let exact = acc.unsigned_abs() as u128 * self.mantissa as u128;
        let rounded = round_to_significant_bits(exact, F64_SIGNIFICANT_BITS);
        let magnitude = (rounded + (1u128 << (self.shift - 1))) >> self.shift;
        let magnitude = magnitude.min(i32::MAX as u128) as i32;
        if acc < 0 { -magnitude } else { magnitude }
    }
}

/// `x` rounded to `bits` significant bits, ties to even (IEEE 754 round to nearest).
fn round_to_significant_bits(x: u128, bits: u32) -> u128 {
    let width = 128 - x.leading_zeros();
    if width <= bits {
        return x;
    }
    let dropped = width - bits;
    let half = 1u128 << (dropped - 1);
    let low = x & ((1u128 << dropped) - 1);
    let mut kept = x >> dropped;
    if low > half || (low == half && kept & 1 == 1) {
        kept += 1;
    }
    kept << dropped
}

/// `frexp`: `x = mantissa * 2^exponent` with `mantissa` in [0.5, 1) for positive finite `x`.
fn frexp(x: f64) -> (f64, i32) {
    let mut exponent = x.log2().floor() as i32 + 1;
    let mut mantissa = x / 2f64.powi(exponent);
    // log2 can be off by one ulp near powers of two; settle the mantissa into [0.5, 1).
    while mantissa >= 1.0 {
        mantissa /= 2.0;
        exponent += 1;
    }
    while mantissa < 0.5 {
        mantissa *= 2.0;
        exponent -= 1;
    }
    (mantissa, exponent)
}

/// gemmlowp `SaturatingRoundingDoublingHighMul`: the high 32 bits of `2 a b`, rounded to nearest
/// (with gemmlowp's nudge, ties go toward +infinity), saturating the one overflow case
/// `a = b = i32::MIN`.
pub fn saturating_rounding_doubling_high_mul(a: i32, b: i32) -> i32 {
    if a == i32::MIN && b == i32::MIN {
        return i32::MAX;
    }
    let ab = a as i64 * b as i64;
    let nudge: i64 = if ab >= 0 { 1 << 30 } else { 1 - (1 << 30) };
    // Division, not a shift: C++ integer division truncates toward zero, and so does Rust's.
    ((ab + nudge) / (1i64 << 31)) as i32
}

/// gemmlowp `RoundingDivideByPOT`: `x / 2^exponent` rounded to nearest, ties away from zero.
pub fn rounding_divide_by_pot(x: i32, exponent: i32) -> i32 {
    debug_assert!((0..=31).contains(&exponent));
    let mask = ((1i64 << exponent) - 1) as i32;
    let remainder = x & mask;
    let threshold = (mask >> 1) + i32::from(x < 0);
    (x >> exponent) + i32::from(remainder > threshold)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The split requantization gives the int8 result of gemmlowp's for every zero point, on a
    /// sweep of accumulators (all small ones, then a geometric walk to the i32 limits) and of
    /// multipliers and right shifts around the bundled models' (shift -8..-11) and beyond.
    #[test]
    fn split_requantization_matches_gemmlowp_after_the_clamp() {
        let clamp = |zero_point: i32, y: i32| (zero_point + y).clamp(-128, 127);
        let mut accs: Vec<i32> = (-70_000..=70_000).collect();
        let mut a = 70_000i64;
        while a < i32::MAX as i64 {
            for v in [a, a + 1, a * 3 / 2] {
                let v = v.min(i32::MAX as i64) as i32;
                accs.extend([v, -v]);
            }
            a = a * 9 / 8;
        }
        accs.push(i32::MIN);
        let mut checked = 0;
        for real in [0.9, 0.51, 3.1e-1, 0.75e-2, 1.3e-3, 2.01e-3, 7.77e-4, 4.4e-4, 1.9e-4, 6.1e-5, 2.4e-5, 1e-6] {
            let q = QuantizedMultiplier::from_real(real);
            let Some(split) = SplitMultiplier::new(q) else { continue };
            checked += 1;
            for &acc in &accs {
                for zero_point in [-128, -87, 0, 5, 127] {
                    assert_eq!(clamp(zero_point, split.apply(acc)), clamp(zero_point, q.apply(acc)), "real {real} {q:?} acc {acc} zp {zero_point}");
                }
            }
        }
        assert!(checked >= 8, "the sweep exercises the split form ({checked} multipliers)");
        // Left shifts and multipliers that do not saturate at the cap keep the 64-bit form.
        assert_eq!(SplitMultiplier::new(QuantizedMultiplier::from_real(3.0)), None);
        assert_eq!(SplitMultiplier::new(QuantizedMultiplier::from_real(1e-9)), None);
    }

    #[test]
    fn high_mul_matches_the_gemmlowp_definition_on_worked_values() {
        // 2 * a * b / 2^32 = a * b / 2^31, rounded: 2^30 * 2^30 / 2^31 = 2^29 exactly.
        assert_eq!(saturating_rounding_doubling_high_mul(1 << 30, 1 << 30), 1 << 29);
        // 3 * 2^30 / 2^31 = 1.5: (3 * 2^30 + 2^30) / 2^31 = 2. For -1.5 the nudge is 1 - 2^30:
        // (-3 * 2^30 + 1 - 2^30) / 2^31 = -2 + 2^-31, truncated toward zero: -1. gemmlowp's ties go
        // toward +infinity, not away from zero.
        assert_eq!(saturating_rounding_doubling_high_mul(3, 1 << 30), 2);
        assert_eq!(saturating_rounding_doubling_high_mul(-3, 1 << 30), -1);
        // 0.5 -> 1; -0.5 -> (-2^30 + 1 - 2^30) / 2^31 = -1 + 2^-31 -> 0.
        assert_eq!(saturating_rounding_doubling_high_mul(1, 1 << 30), 1);
        assert_eq!(saturating_rounding_doubling_high_mul(-1, 1 << 30), 0);
        // Not ties: b = 3 * 2^28 is 3/8 in Q31. -5 * 3/8 = -1.875 -> -2; -3 * 3/8 = -1.125 -> -1.
        assert_eq!(saturating_rounding_doubling_high_mul(-5, 3 << 28), -2);
        assert_eq!(saturating_rounding_doubling_high_mul(-3, 3 << 28), -1);
        assert_eq!(saturating_rounding_doubling_high_mul(i32::MIN, i32::MIN), i32::MAX);
    }

    #[test]
    fn divide_by_pot_rounds_half_away_from_zero() {
        // 5 / 2 = 2.5 -> 3, -5 / 2 = -2.5 -> -3, 7 / 4 = 1.75 -> 2, -7 / 4 -> -2, 6 / 4 = 1.5 -> 2.
        for (x, e, want) in [(5, 1, 3), (-5, 1, -3), (7, 2, 2), (-7, 2, -2), (6, 2, 2), (-6, 2, -2), (4, 2, 1), (123, 0, 123)] {
            assert_eq!(rounding_divide_by_pot(x, e), want, "{x} / 2^{e}");
        }
    }

    #[test]
    fn exact_scale_reproduces_the_f64_product_and_round() {
        // Ties of the final rounding: 3 * 0.5 = 1.5 -> 2, -1.5 -> -2 (away from zero).
        let half = ExactScale::from_f64(0.5).unwrap();
        assert_eq!((half.apply(3), half.apply(-3), half.apply(5), half.apply(-5)), (2, -2, 3, -3));
        // 5 x 0.3: the exact product of 5 and the f64 nearest 0.3 is just below 1.5, but the f64
        // multiply rounds it to 1.5, which then rounds to 2. Rounding the exact product would give 1:
        // the 53-bit step is what makes this LiteRT's result.
        let e = ExactScale::from_f64(0.3).unwrap();
        assert!((5 * e.mantissa as u128) < (3u128 << (e.shift - 1)), "exactly below 1.5");
        assert_eq!(5.0 * 0.3, 1.5);
        assert_eq!((e.apply(5), e.apply(-5)), (2, -2));
        // Against f64 itself on a sweep of accumulators and real requantization factors.
        let mut state = 0x2545_f491_4f6c_dd1du64;
        let mut next = || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            state
        };
        for _ in 0..200_000 {
            let acc = (next() >> 32) as u32 as i32 >> (next() % 24);
            let scale = f64::from_bits(0x3f00_0000_0000_0000 + (next() % 0x0090_0000_0000_0000));
            let exact = ExactScale::from_f64(scale).unwrap();
            assert_eq!(exact.to_f64(), scale);
            let want = (acc as f64 * scale).round().clamp(i32::MIN as f64, i32::MAX as f64) as i32;
            assert_eq!(exact.apply(acc), want, "acc {acc} x {scale:e}");
        }
        assert_eq!(ExactScale::from_f64(0.0), None);
        assert_eq!(ExactScale::from_f64(f64::NAN), None);
    }

    #[test]
    fn quantized_multiplier_round_trips_and_scales() {
        // 0.5 = 2^30 * 2^(0 - 31); 0.75 = 3 * 2^29 * 2^-31.
        assert_eq!(QuantizedMultiplier::from_real(0.5), QuantizedMultiplier { multiplier: 1 << 30, shift: 0 });
        assert_eq!(QuantizedMultiplier::from_real(0.75), QuantizedMultiplier { multiplier: 3 << 29, shift: 0 });
        assert_eq!(QuantizedMultiplier::from_real(0.25), QuantizedMultiplier { multiplier: 1 << 30, shift: -1 });
        for real in [0.003_f64, 0.0179, 0.49, 0.9999, 1.7, 3.0e-6] {
            let q = QuantizedMultiplier::from_real(real);
            assert!((q.to_real() - real).abs() <= real * 1e-9, "{real} -> {q:?}");
            assert!(q.multiplier >= 1 << 30, "{real}: mantissa {q:?} not normalised");
            // 1000 * real, to nearest: the fixed-point product agrees with f64 rounding.
            let want = (1000.0 * real).round() as i32;
            assert_eq!(q.apply(1000), want, "{real}");
        }
        assert_eq!(QuantizedMultiplier::from_real(0.0).apply(12345), 0);
    }
}
