// The tanh (and the exp under it) every generated module with a float tanh output carries: `core`
// has no `tanh` or `exp` for `f32`. This file is the single source: the code generator emits its
// items verbatim into each module (`math::emit_tanh` parses this text), and the compiler itself
// compiles it as `codegen::tanh`, so host tools (the `hil` check) compute the board's bits with
// the very same operations. Only items with `///` docs here: plain comments (like this header)
// do not survive into the generated module, and inner `//!` docs would not splice into it.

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
