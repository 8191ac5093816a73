//! tinylidarnet_s_int8_qdq.onnx compiled to int8 by tinylidar-compile 0.1.0: do not edit by hand.
//!
//! - Source model: `tinylidarnet_s_int8_qdq.onnx`, sha256 `feeee8061050b240e8b996311af016040559010c5a319416de406604a9c42160`
//! - Input: 271 positions x 1 channels, channels-last (`[position][channel]`); output: 2 values
//! - Parameters: 54,286; multiply-accumulates per inference: 240,752
//! - RAM: 1,855 B of scratch (the caller's [`Scratch`]) + 1084 B input + 8 B output (f32), + a 64 B row buffer on the stack
//! - Flash: 59,568 B of constants plus code; the weight matrices (53,888 B) are in `tinylidarnet_s_int8_qdq_litert.weights.bin` (sha256 `c8fc4b55bf6d1a14f8c12a99ade2bcc690cc40011567191344a3e4172464cdcc`), next to this file
//! - Input `serving_default_scan:0` quantized `q = clamp(round(x / 3.9215688e-2) - 128, -128, 127)` (round half away from zero); output `StatefulPartitionedCall_1:0_prequant`
//! - Scales: the pre-quantized model's own scales and zero points, integer results as LiteRT's reference kernels (BUILTIN_REF); the output is int8 at scale 8.630886e-3, zero point -87, then tanh by the model's own int8 table (`TANH_INT8`, output scale 7.8125e-3, zero point 0), dequantized to f32
//!
//! Scheme: TensorFlow Lite int8. Weights symmetric per output channel in [-127, 127]; activations
//! asymmetric per tensor; int32 bias at scale s_in * s_w[c] with the input zero point folded in, so
//! `acc = bias[c] + sum(x * w)` over raw int8 values. Requantization, gemmlowp's rounding:
//! `y = clamp(zero_point + rounding_divide_by_pot(saturating_rounding_doubling_high_mul(acc << max(shift, 0),
//! multiplier[c]), max(-shift, 0)))`, where the high multiply rounds to nearest with ties toward +infinity
//! (`(a*b + 2^30) / 2^31`, truncating division, negative products nudged by `1 - 2^30`) and the
//! division by 2^n rounds to nearest with ties away from zero. ReLU is the clamp at the zero point.
//!
//! Dense layers are requantized as LiteRT's reference FULLY_CONNECTED does it instead:
//! `y = clamp(zero_point + round(f64(acc) * f64(s_in s_w[c] / s_out)))`, ties away from zero, reproduced
//! exactly in integers by `requantize_f64` (the factor stored as its f64 mantissa and shift).
//!
//! Layers:
//!
//! | layer | op | input | output | params | MACs | flash B | output scale | zero point | reads | writes | in place |
//! |---|---|---|---|---|---|---|---|---|---|---|---|
//! | conv1 | Conv1d k10 s4 relu | 271x1 | 66x24 | 264 | 15840 | 528 | 3.250337e-2 | -128 | 0..271 | 271..1855 | no |
//! | conv2 | Conv1d k8 s4 relu | 66x24 | 15x36 | 6948 | 103680 | 7344 | 2.5903571e-2 | -128 | 271..1855 | 271..811 | yes |
//! | conv3 | Conv1d k4 s2 relu | 15x36 | 6x48 | 6960 | 41472 | 7488 | 2.5078801e-2 | -128 | 271..811 | 1567..1855 | no |
//! | conv4 | Conv1d k3 s1 relu | 6x48 | 4x64 | 9280 | 36864 | 9984 | 1.1162882e-2 | -128 | 1567..1855 | 0..256 | no |
//! | conv5 | Conv1d k3 s1 relu | 4x64 | 2x64 | 12352 | 24576 | 13056 | 1.0236508e-2 | -128 | 0..256 | 1727..1855 | no |
//! | dense1 | Dense relu | 128 | 100 | 12900 | 12800 | 14400 | 7.859493e-3 | -128 | 1727..1855 | 0..100 | no |
//! | dense2 | Dense relu | 100 | 50 | 5050 | 5000 | 5800 | 4.987502e-3 | -128 | 0..100 | 1805..1855 | no |
//! | dense3 | Dense relu | 50 | 10 | 510 | 500 | 660 | 5.1530953e-3 | -128 | 1805..1855 | 0..10 | no |
//! | dense4 | Dense tanh | 10 | 2 | 22 | 20 | 52 | 8.630886e-3 | -87 | 0..10 | 1853..1855 | no |
//!
//! Uses `core` only: no heap, no std, no unsafe. Call [`predict`] with a scan and a [`Scratch`]
//! the caller owns (a `static` cell on an MCU keeps it off a small stack).
#![forbid(unsafe_code)]
#![allow(
    clippy::excessive_precision,
    clippy::unreadable_literal,
    clippy::approx_constant
)]
/// File name of the ONNX model this module was compiled from.
pub const SOURCE_MODEL: &str = "tinylidarnet_s_int8_qdq.onnx";
/// sha256 of the ONNX model's bytes.
pub const SOURCE_SHA256: &str = "feeee8061050b240e8b996311af016040559010c5a319416de406604a9c42160";
/// `"int8"` or `"fp32"`: which arithmetic [`predict`] runs (drivers report it).
pub const PRECISION: &str = "int8";
/// Scan positions the model takes.
pub const INPUT_LEN: usize = 271;
/// Values per scan position (1 for a plain range scan).
pub const INPUT_CHANNELS: usize = 1;
/// Values [`predict`] returns.
pub const OUTPUT_LEN: usize = 2;
/// Trainable parameters of the (float) model.
pub const PARAMS: usize = 54286;
/// Multiply-accumulates per inference.
pub const MACS: usize = 240752;
/// Bytes of weights, biases and requantization constants in flash.
pub const WEIGHT_BYTES: usize = 59568;
/// Bytes of [`Scratch`], the only RAM the model needs besides its input and output.
pub const SCRATCH_BYTES: usize = core::mem::size_of::<Scratch>();
/// Bytes of the activation arena ([`Scratch`]).
pub const ARENA_BYTES: usize = 1855;
/// The input quantization: `q = round(x / INPUT_QUANT_SCALE) + INPUT_ZERO_POINT`.
pub const INPUT_QUANT_SCALE: f32 = 0.039215688;
pub const INPUT_ZERO_POINT: i32 = -128;
/// The int8 output's real value is `OUTPUT_QUANT_SCALE * (q - OUTPUT_ZERO_POINT)` (before tanh).
pub const OUTPUT_QUANT_SCALE: f32 = 0.008630886;
pub const OUTPUT_ZERO_POINT: i32 = -87;
/// Where the quantized input and the int8 outputs live in the arena.
const INPUT_AT: usize = 0;
const OUTPUT_AT: usize = 1853;
const _: () = assert!(INPUT_AT + INPUT_LEN * INPUT_CHANNELS <= ARENA_BYTES);
const _: () = assert!(OUTPUT_AT + OUTPUT_LEN <= ARENA_BYTES);
/// Limits of an int8 value, as i32 for clamping.
const INT8_MIN: i32 = i8::MIN as i32;
const INT8_MAX: i32 = i8::MAX as i32;
/// Q15 value of 1.0 in [`output_q15`].
pub const Q15_ONE: i32 = 32767;
/// tanh of every int8 output code in Q15 (`TANH_Q15[q + 128] = round(32767 tanh(dequantized q))`):
/// the FPU-free output stage.
static TANH_Q15: [i16; 256] = [
    -11134, -10883, -10631, -10377, -10122, -9866, -9608, -9349, -9088, -8827, -8564, -8300, -8034,
    -7768, -7501, -7232, -6962, -6692, -6420, -6148, -5875, -5601, -5326, -5050, -4774, -4496,
    -4219, -3940, -3661, -3382, -3102, -2821, -2540, -2259, -1977, -1695, -1413, -1131, -848, -566,
    -283, 0, 283, 566, 848, 1131, 1413, 1695, 1977, 2259, 2540, 2821, 3102, 3382, 3661, 3940, 4219,
    4496, 4774, 5050, 5326, 5601, 5875, 6148, 6420, 6692, 6962, 7232, 7501, 7768, 8034, 8300, 8564,
    8827, 9088, 9349, 9608, 9866, 10122, 10377, 10631, 10883, 11134, 11384, 11632, 11878, 12123,
    12366, 12608, 12848, 13087, 13323, 13559, 13792, 14024, 14254, 14483, 14709, 14934, 15157,
    15379, 15598, 15816, 16032, 16246, 16459, 16669, 16878, 17085, 17290, 17493, 17694, 17894,
    18091, 18287, 18481, 18673, 18863, 19051, 19237, 19421, 19604, 19785, 19963, 20140, 20315,
    20488, 20660, 20829, 20997, 21163, 21327, 21489, 21649, 21807, 21964, 22119, 22272, 22423,
    22573, 22720, 22866, 23011, 23153, 23294, 23433, 23570, 23706, 23840, 23972, 24103, 24232,
    24359, 24485, 24609, 24731, 24852, 24971, 25089, 25205, 25320, 25433, 25545, 25655, 25764,
    25871, 25977, 26081, 26184, 26286, 26386, 26485, 26582, 26678, 26773, 26866, 26958, 27049,
    27138, 27226, 27313, 27399, 27483, 27567, 27649, 27730, 27809, 27888, 27965, 28041, 28117,
    28191, 28264, 28335, 28406, 28476, 28545, 28612, 28679, 28745, 28809, 28873, 28936, 28998,
    29058, 29118, 29177, 29236, 29293, 29349, 29405, 29459, 29513, 29566, 29618, 29669, 29720,
    29770, 29819, 29867, 29914, 29961, 30007, 30052, 30097, 30141, 30184, 30227, 30268, 30310,
    30350, 30390, 30429, 30468, 30506, 30543, 30580, 30616, 30652, 30687, 30721, 30755, 30789,
    30821, 30854, 30886, 30917, 30948, 30978, 31008, 31037, 31066, 31094, 31122, 31150, 31177,
];
/// The source model's own int8 quantization of the tanh output:
/// `real = ACTIVATION_OUTPUT_SCALE * (q - ACTIVATION_OUTPUT_ZERO_POINT)`.
pub const ACTIVATION_OUTPUT_SCALE: f32 = 0.0078125;
pub const ACTIVATION_OUTPUT_ZERO_POINT: i32 = 0;
/// The int8 tanh output for every int8 output code (`TANH_INT8[q + 128]`): the table TFLite's
/// int8 TANH builds (`LUTPopulateInt8`, f32 arithmetic, rounding half away from zero).
static TANH_INT8: [i8; 256] = [
    -43, -43, -42, -41, -40, -39, -38, -37, -36, -34, -33, -32, -31, -30, -29, -28, -27, -26, -25,
    -24, -23, -22, -21, -20, -19, -18, -16, -15, -14, -13, -12, -11, -10, -9, -8, -7, -6, -4, -3,
    -2, -1, 0, 1, 2, 3, 4, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 18, 19, 20, 21, 22, 23, 24, 25,
    26, 27, 28, 29, 30, 31, 32, 33, 34, 36, 37, 38, 39, 40, 41, 42, 43, 43, 44, 45, 46, 47, 48, 49,
    50, 51, 52, 53, 54, 55, 56, 57, 57, 58, 59, 60, 61, 62, 63, 63, 64, 65, 66, 67, 68, 68, 69, 70,
    71, 71, 72, 73, 74, 74, 75, 76, 77, 77, 78, 79, 79, 80, 81, 81, 82, 83, 83, 84, 85, 85, 86, 86,
    87, 88, 88, 89, 89, 90, 90, 91, 92, 92, 93, 93, 94, 94, 95, 95, 96, 96, 97, 97, 98, 98, 98, 99,
    99, 100, 100, 101, 101, 101, 102, 102, 103, 103, 103, 104, 104, 105, 105, 105, 106, 106, 106,
    107, 107, 107, 108, 108, 108, 109, 109, 109, 110, 110, 110, 110, 111, 111, 111, 112, 112, 112,
    112, 113, 113, 113, 113, 114, 114, 114, 114, 114, 115, 115, 115, 115, 115, 116, 116, 116, 116,
    116, 117, 117, 117, 117, 117, 118, 118, 118, 118, 118, 118, 119, 119, 119, 119, 119, 119, 119,
    120, 120, 120, 120, 120, 120, 120, 121, 121, 121, 121, 121, 121, 121, 121, 121, 122, 122, 122,
];
/// Beams of the scan the model takes. Default: the model carries no `tinylidar.scan.beams`.
pub const SCAN_BEAMS: usize = 271;
/// The model takes every n-th beam of a 1081-beam Hokuyo UST-10LX scan. Default: the model carries no `tinylidar.scan.decimation`.
pub const SCAN_DECIMATION: usize = 4;
/// Angle of the first beam. Default: the model carries no `tinylidar.scan.angle_min_rad`.
pub const SCAN_ANGLE_MIN_RAD: f32 = -2.3561945;
/// Angle between the model's beams. Default: the model carries no `tinylidar.scan.angle_increment_rad`.
pub const SCAN_ANGLE_INCREMENT_RAD: f32 = 0.017453292;
/// Ranges are clipped to this before the model sees them. Default: the model carries no `tinylidar.scan.range_max_m`.
pub const SCAN_RANGE_MAX_M: f32 = 10.0;
/// The model's input is range (m) times this. Default: the model carries no `tinylidar.input.scale`.
pub const INPUT_SCALE: f32 = 1.0;
/// steering (rad) = STEERING_OFFSET_RAD + STEERING_SCALE_RAD * output[0]. Default: the model carries no `tinylidar.output.steering.offset`.
pub const STEERING_OFFSET_RAD: f32 = 0.0;
/// See [`STEERING_OFFSET_RAD`]. Default: the model carries no `tinylidar.output.steering.scale`.
pub const STEERING_SCALE_RAD: f32 = 1.0;
/// speed (m/s) = SPEED_OFFSET_MPS + SPEED_SCALE_MPS * output[1]. Default: the model carries no `tinylidar.output.speed.offset`.
pub const SPEED_OFFSET_MPS: f32 = 0.0;
/// See [`SPEED_OFFSET_MPS`]. Default: the model carries no `tinylidar.output.speed.scale`.
pub const SPEED_SCALE_MPS: f32 = 1.0;
/// The file next to this module that holds the weight matrices (see [`WEIGHTS`]).
pub const WEIGHTS_FILE: &str = "tinylidarnet_s_int8_qdq_litert.weights.bin";
/// sha256 of [`WEIGHTS_FILE`]'s bytes.
pub const WEIGHTS_SHA256: &str = "c8fc4b55bf6d1a14f8c12a99ade2bcc690cc40011567191344a3e4172464cdcc";
/// Bytes of [`WEIGHTS_FILE`].
pub const WEIGHTS_LEN: usize = 53888;
/// The weight matrices of every layer, one after another (each layer's `*_WEIGHT_AT`), in
/// flash. A file of another length does not compile.
static WEIGHTS: [u8; WEIGHTS_LEN] = *include_bytes!(
    "tinylidarnet_s_int8_qdq_litert.weights.bin"
);
/// `len` bytes of [`WEIGHTS`] from byte `at`, sliced at compile time.
const fn weights(at: usize, len: usize) -> &'static [u8] {
    WEIGHTS.split_at(at).1.split_at(len).0
}
/// Working memory of [`predict`]: one arena; every layer's input and output offsets in it are
/// fixed at compile time (see the layer table above).
pub struct Scratch {
    arena: [i8; ARENA_BYTES],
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
/// Runs the model on one scan (`[position][channel]` ranges, as the float model takes them)
/// and returns its [`OUTPUT_LEN`] outputs. Float is used only to quantize the input and to
/// dequantize the outputs.
pub fn predict(
    scan: &[f32; INPUT_LEN * INPUT_CHANNELS],
    scratch: &mut Scratch,
) -> [f32; OUTPUT_LEN] {
    for (q, &x) in scratch
        .arena[INPUT_AT..INPUT_AT + INPUT_LEN * INPUT_CHANNELS]
        .iter_mut()
        .zip(scan)
    {
        *q = quantize_input(x);
    }
    let raw = run(&mut scratch.arena);
    let mut out = [0.0f32; OUTPUT_LEN];
    for (y, &q) in out.iter_mut().zip(&raw) {
        *y = ACTIVATION_OUTPUT_SCALE
            * (TANH_INT8[(q as i32 - INT8_MIN) as usize] as i32
                - ACTIVATION_OUTPUT_ZERO_POINT) as f32;
    }
    out
}
/// Runs the model on an already-quantized scan (see [`quantize_input`]) and returns the raw
/// int8 outputs (before the output activation): integer arithmetic only.
pub fn predict_quantized(
    scan: &[i8; INPUT_LEN * INPUT_CHANNELS],
    scratch: &mut Scratch,
) -> [i8; OUTPUT_LEN] {
    scratch.arena[INPUT_AT..INPUT_AT + INPUT_LEN * INPUT_CHANNELS].copy_from_slice(scan);
    run(&mut scratch.arena)
}
/// `clamp(round(x / INPUT_QUANT_SCALE) + INPUT_ZERO_POINT, -128, 127)`, rounding half away
/// from zero; NaN becomes the code of 0.0.
pub fn quantize_input(x: f32) -> i8 {
    let q = round_half_away_from_zero(x / INPUT_QUANT_SCALE)
        .saturating_add(INPUT_ZERO_POINT);
    q.clamp(INT8_MIN, INT8_MAX) as i8
}
/// The real value of an int8 output code (before the output activation).
pub fn dequantize_output(q: i8) -> f32 {
    OUTPUT_QUANT_SCALE * (q as i32 - OUTPUT_ZERO_POINT) as f32
}
/// tanh of [`predict_quantized`]'s outputs in Q15 (`Q15_ONE` = 1.0), by table lookup:
/// no floating point at all.
pub fn output_q15(raw: &[i8; OUTPUT_LEN]) -> [i16; OUTPUT_LEN] {
    let mut out = [0i16; OUTPUT_LEN];
    for (y, &q) in out.iter_mut().zip(raw) {
        *y = TANH_Q15[(q as i32 - INT8_MIN) as usize];
    }
    out
}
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
/// The layers in order, on the arena; returns the int8 outputs.
fn run(arena: &mut [i8; ARENA_BYTES]) -> [i8; OUTPUT_LEN] {
    conv1(arena);
    conv2(arena);
    conv3(arena);
    conv4(arena);
    conv5(arena);
    dense1(arena);
    dense2(arena);
    dense3(arena);
    dense4(arena);
    let mut raw = [0i8; OUTPUT_LEN];
    raw.copy_from_slice(&arena[OUTPUT_AT..OUTPUT_AT + OUTPUT_LEN]);
    raw
}
const CONV1_IN_LEN: usize = 271;
const CONV1_IN_CHANNELS: usize = 1;
const CONV1_OUT_LEN: usize = 66;
const CONV1_KERNEL: usize = 10;
const CONV1_STRIDE: usize = 4;
const CONV1_DILATION: usize = 1;
const CONV1_READ_AT: usize = 0;
const CONV1_WRITE_AT: usize = 271;
const CONV1_OUT_CHANNELS: usize = 24;
const CONV1_ROW_LEN: usize = 10;
/// Byte offset of the weights in [`WEIGHTS`]: `[out_channel][row]` int8 (read `w as i8`),
/// symmetric per output channel.
const CONV1_WEIGHT_AT: usize = 0;
static CONV1_WEIGHT: &[u8] = weights(
    CONV1_WEIGHT_AT,
    CONV1_OUT_CHANNELS * CONV1_ROW_LEN,
);
/// int32 biases at scale s_in * s_w[c], the input zero point folded in.
static CONV1_BIAS: [i32; CONV1_OUT_CHANNELS] = [
    -1715, 7787, 84700, 30267, 14403, -75648, 30745, 10369, 23421, -3430, 45492, -50, 6513, 28271,
    41319, 45417, 29399, 983, 10188, 13310, -45936, -13875, -5768, 10564,
];
/// Requantization multipliers (Q31) and shifts per output channel: s_in s_w[c] / s_out.
const CONV1_MULTIPLIER: [i32; CONV1_OUT_CHANNELS] = [
    1573811964, 1479916264, 1660613608, 1603917686, 1547788226, 1349388020, 1583235802,
    1635710594, 1203931542, 1480036258, 1479544697, 1674453780, 1601934915, 1689017628,
    1522429634, 1647925355, 1509897976, 1629717649, 1588263538, 1607845856, 1638144311,
    1297747168, 1598134462, 1233955878,
];
const CONV1_SHIFT: [i32; CONV1_OUT_CHANNELS] = [
    -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9,
];
/// The same, in pieces for 32-bit arithmetic (every channel saturates int8 at
/// [`SPLIT_ACC_MAX`], which the compiler checked).
static CONV1_SPLIT_MULTIPLIER: [SplitMultiplier; CONV1_OUT_CHANNELS] = split_multipliers(
    &CONV1_MULTIPLIER,
    &CONV1_SHIFT,
);
const CONV1_OUTPUT_ZERO_POINT: i32 = -128;
/// Output clamp: the fused ReLU (the zero point) and int8's top.
const CONV1_CLAMP_MIN: i32 = -128;
const CONV1_CLAMP_MAX: i32 = 127;
const _: () = assert!(
    (CONV1_OUT_LEN - 1) * CONV1_STRIDE + (CONV1_KERNEL - 1) * CONV1_DILATION <
    CONV1_IN_LEN
);
const _: () = assert!(CONV1_READ_AT + CONV1_IN_LEN * CONV1_IN_CHANNELS <= ARENA_BYTES);
const _: () = assert!(
    CONV1_WRITE_AT + CONV1_OUT_LEN * CONV1_OUT_CHANNELS <= ARENA_BYTES
);
/// conv1: Conv1d 271x1 -> 66x24, k10 s4 d1, relu (ONNX node `functional_1_1/sequential_1/conv1d_1/Relu;functional_1_1/sequential_1/conv1d_1/BiasAdd;functional_1_1/sequential_1/conv1d_1/convolution/Squeeze;functional_1_1/sequential_1/conv1d_1/Squeeze;functional_1_1/sequential_1/conv1d_1/convolution1_prequant`). Reads arena 0..271, writes 271..1855.
fn conv1(arena: &mut [i8; ARENA_BYTES]) {
    for position in 0..CONV1_OUT_LEN {
        let start = CONV1_READ_AT + position * CONV1_STRIDE * CONV1_IN_CHANNELS;
        let mut row = [0i8; CONV1_OUT_CHANNELS];
        let window = &arena[start..start + CONV1_KERNEL * CONV1_IN_CHANNELS];
        for (c, y) in row.iter_mut().enumerate() {
            let acc = CONV1_BIAS[c]
                + dot_i8(window, &CONV1_WEIGHT[c * CONV1_ROW_LEN..][..CONV1_ROW_LEN]);
            *y = requantize_split(
                acc,
                &CONV1_SPLIT_MULTIPLIER[c],
                CONV1_OUTPUT_ZERO_POINT,
                CONV1_CLAMP_MIN,
                CONV1_CLAMP_MAX,
            );
        }
        let at = CONV1_WRITE_AT + position * CONV1_OUT_CHANNELS;
        arena[at..at + CONV1_OUT_CHANNELS].copy_from_slice(&row);
    }
}
const CONV2_IN_LEN: usize = 66;
const CONV2_IN_CHANNELS: usize = 24;
const CONV2_OUT_LEN: usize = 15;
const CONV2_KERNEL: usize = 8;
const CONV2_STRIDE: usize = 4;
const CONV2_DILATION: usize = 1;
const CONV2_READ_AT: usize = 271;
const CONV2_WRITE_AT: usize = 271;
const CONV2_OUT_CHANNELS: usize = 36;
const CONV2_ROW_LEN: usize = 192;
/// Byte offset of the weights in [`WEIGHTS`]: `[out_channel][row]` int8 (read `w as i8`),
/// symmetric per output channel.
const CONV2_WEIGHT_AT: usize = 240;
static CONV2_WEIGHT: &[u8] = weights(
    CONV2_WEIGHT_AT,
    CONV2_OUT_CHANNELS * CONV2_ROW_LEN,
);
/// int32 biases at scale s_in * s_w[c], the input zero point folded in.
static CONV2_BIAS: [i32; CONV2_OUT_CHANNELS] = [
    232423, 158608, 90759, 247833, 26412, -104378, -323456, -47296, 125119, 19474, 92189, -11535,
    212607, 79273, 253389, -38525, -20868, -130724, -91482, 1192, 90930, 113349, 242382, 137054,
    120599, -170166, 146197, 69476, 7226, 85370, 93612, 58602, 221466, 33567, 16801, -147466,
];
/// Requantization multipliers (Q31) and shifts per output channel: s_in s_w[c] / s_out.
const CONV2_MULTIPLIER: [i32; CONV2_OUT_CHANNELS] = [
    1479967698, 1599923541, 1587188434, 1683216582, 1524681190, 1214540344, 1212005320,
    1261948107, 1714954370, 1646021029, 1756373704, 1546423273, 1453667600, 1550253876,
    1452348170, 1611209605, 1525013979, 1276497892, 1412683846, 1614151218, 1319244847,
    1769382977, 1253907134, 1444499691, 2141414316, 1320305691, 1367074940, 1407191548,
    1406344961, 1515409686, 1254309307, 1333593867, 1599974134, 1497726918, 1331583644,
    1716260147,
];
const CONV2_SHIFT: [i32; CONV2_OUT_CHANNELS] = [
    -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9,
    -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9,
];
/// The same, in pieces for 32-bit arithmetic (every channel saturates int8 at
/// [`SPLIT_ACC_MAX`], which the compiler checked).
static CONV2_SPLIT_MULTIPLIER: [SplitMultiplier; CONV2_OUT_CHANNELS] = split_multipliers(
    &CONV2_MULTIPLIER,
    &CONV2_SHIFT,
);
const CONV2_OUTPUT_ZERO_POINT: i32 = -128;
/// Output clamp: the fused ReLU (the zero point) and int8's top.
const CONV2_CLAMP_MIN: i32 = -128;
const CONV2_CLAMP_MAX: i32 = 127;
const _: () = assert!(
    (CONV2_OUT_LEN - 1) * CONV2_STRIDE + (CONV2_KERNEL - 1) * CONV2_DILATION <
    CONV2_IN_LEN
);
const _: () = assert!(CONV2_READ_AT + CONV2_IN_LEN * CONV2_IN_CHANNELS <= ARENA_BYTES);
const _: () = assert!(
    CONV2_WRITE_AT + CONV2_OUT_LEN * CONV2_OUT_CHANNELS <= ARENA_BYTES
);
const _: () = assert!(CONV2_OUT_CHANNELS <= CONV2_STRIDE * CONV2_IN_CHANNELS);
/// conv2: Conv1d 66x24 -> 15x36, k8 s4 d1, relu (ONNX node `functional_1_1/sequential_1/conv1d_1_2/Relu;functional_1_1/sequential_1/conv1d_1_2/BiasAdd;functional_1_1/sequential_1/conv1d_1_2/convolution/Squeeze;functional_1_1/sequential_1/conv1d_1_2/Squeeze;functional_1_1/sequential_1/conv1d_1_2/convolution1_prequant`). Reads arena 271..1855, writes 271..811; in place: a stored row never reaches input a later row reads (out_channels <= stride * in_channels).
fn conv2(arena: &mut [i8; ARENA_BYTES]) {
    for position in 0..CONV2_OUT_LEN {
        let start = CONV2_READ_AT + position * CONV2_STRIDE * CONV2_IN_CHANNELS;
        let mut row = [0i8; CONV2_OUT_CHANNELS];
        let window = &arena[start..start + CONV2_KERNEL * CONV2_IN_CHANNELS];
        for (c, y) in row.iter_mut().enumerate() {
            let acc = CONV2_BIAS[c]
                + dot_i8(window, &CONV2_WEIGHT[c * CONV2_ROW_LEN..][..CONV2_ROW_LEN]);
            *y = requantize_split(
                acc,
                &CONV2_SPLIT_MULTIPLIER[c],
                CONV2_OUTPUT_ZERO_POINT,
                CONV2_CLAMP_MIN,
                CONV2_CLAMP_MAX,
            );
        }
        let at = CONV2_WRITE_AT + position * CONV2_OUT_CHANNELS;
        arena[at..at + CONV2_OUT_CHANNELS].copy_from_slice(&row);
    }
}
const CONV3_IN_LEN: usize = 15;
const CONV3_IN_CHANNELS: usize = 36;
const CONV3_OUT_LEN: usize = 6;
const CONV3_KERNEL: usize = 4;
const CONV3_STRIDE: usize = 2;
const CONV3_DILATION: usize = 1;
const CONV3_READ_AT: usize = 271;
const CONV3_WRITE_AT: usize = 1567;
const CONV3_OUT_CHANNELS: usize = 48;
const CONV3_ROW_LEN: usize = 144;
/// Byte offset of the weights in [`WEIGHTS`]: `[out_channel][row]` int8 (read `w as i8`),
/// symmetric per output channel.
const CONV3_WEIGHT_AT: usize = 7152;
static CONV3_WEIGHT: &[u8] = weights(
    CONV3_WEIGHT_AT,
    CONV3_OUT_CHANNELS * CONV3_ROW_LEN,
);
/// int32 biases at scale s_in * s_w[c], the input zero point folded in.
static CONV3_BIAS: [i32; CONV3_OUT_CHANNELS] = [
    -66382, -154663, -122006, -20560, -928, -82366, 130115, -91411, -11540, 121698, -99042, 45584,
    49933, -37059, -70188, 66696, -43069, -133401, -194423, -104962, 36181, -7720, -76408, -146698,
    -220288, 223473, -165205, -41879, -39884, 18319, 10234, 226076, -201582, 775, 34816, -10267,
    -72949, -1960, 85604, 5722, -133232, -75756, 43693, -100490, 28947, -47269, -6068, 16129,
];
/// Requantization multipliers (Q31) and shifts per output channel: s_in s_w[c] / s_out.
const CONV3_MULTIPLIER: [i32; CONV3_OUT_CHANNELS] = [
    1408972547, 1500317714, 1297573306, 1283302872, 1298201963, 1379737710, 1336416473,
    1224271438, 1412831347, 1313877785, 1195319265, 1425627381, 1280883701, 1481611913,
    1518997734, 1243296525, 1311575620, 1605802296, 1401767391, 1280564151, 1342511069,
    1345609400, 1492485488, 1450240834, 1187714703, 1357808904, 1361547791, 1281491336,
    1231742336, 1198517017, 1319601269, 1247588708, 1578632440, 1352437891, 1272918737,
    1478756980, 1402556285, 1232586361, 1380647708, 1329497286, 1225762101, 1386491370,
    1515554072, 1473258517, 1740471212, 1243879305, 1469100659, 1545318012,
];
const CONV3_SHIFT: [i32; CONV3_OUT_CHANNELS] = [
    -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9,
    -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9,
];
/// The same, in pieces for 32-bit arithmetic (every channel saturates int8 at
/// [`SPLIT_ACC_MAX`], which the compiler checked).
static CONV3_SPLIT_MULTIPLIER: [SplitMultiplier; CONV3_OUT_CHANNELS] = split_multipliers(
    &CONV3_MULTIPLIER,
    &CONV3_SHIFT,
);
const CONV3_OUTPUT_ZERO_POINT: i32 = -128;
/// Output clamp: the fused ReLU (the zero point) and int8's top.
const CONV3_CLAMP_MIN: i32 = -128;
const CONV3_CLAMP_MAX: i32 = 127;
const _: () = assert!(
    (CONV3_OUT_LEN - 1) * CONV3_STRIDE + (CONV3_KERNEL - 1) * CONV3_DILATION <
    CONV3_IN_LEN
);
const _: () = assert!(CONV3_READ_AT + CONV3_IN_LEN * CONV3_IN_CHANNELS <= ARENA_BYTES);
const _: () = assert!(
    CONV3_WRITE_AT + CONV3_OUT_LEN * CONV3_OUT_CHANNELS <= ARENA_BYTES
);
/// conv3: Conv1d 15x36 -> 6x48, k4 s2 d1, relu (ONNX node `functional_1_1/sequential_1/conv1d_2_1/Relu;functional_1_1/sequential_1/conv1d_2_1/BiasAdd;functional_1_1/sequential_1/conv1d_2_1/convolution/Squeeze;functional_1_1/sequential_1/conv1d_2_1/Squeeze;functional_1_1/sequential_1/conv1d_2_1/convolution1_prequant`). Reads arena 271..811, writes 1567..1855.
fn conv3(arena: &mut [i8; ARENA_BYTES]) {
    for position in 0..CONV3_OUT_LEN {
        let start = CONV3_READ_AT + position * CONV3_STRIDE * CONV3_IN_CHANNELS;
        let mut row = [0i8; CONV3_OUT_CHANNELS];
        let window = &arena[start..start + CONV3_KERNEL * CONV3_IN_CHANNELS];
        for (c, y) in row.iter_mut().enumerate() {
            let acc = CONV3_BIAS[c]
                + dot_i8(window, &CONV3_WEIGHT[c * CONV3_ROW_LEN..][..CONV3_ROW_LEN]);
            *y = requantize_split(
                acc,
                &CONV3_SPLIT_MULTIPLIER[c],
                CONV3_OUTPUT_ZERO_POINT,
                CONV3_CLAMP_MIN,
                CONV3_CLAMP_MAX,
            );
        }
        let at = CONV3_WRITE_AT + position * CONV3_OUT_CHANNELS;
        arena[at..at + CONV3_OUT_CHANNELS].copy_from_slice(&row);
    }
}
const CONV4_IN_LEN: usize = 6;
const CONV4_IN_CHANNELS: usize = 48;
const CONV4_OUT_LEN: usize = 4;
const CONV4_KERNEL: usize = 3;
const CONV4_STRIDE: usize = 1;
const CONV4_DILATION: usize = 1;
const CONV4_READ_AT: usize = 1567;
const CONV4_WRITE_AT: usize = 0;
const CONV4_OUT_CHANNELS: usize = 64;
const CONV4_ROW_LEN: usize = 144;
/// Byte offset of the weights in [`WEIGHTS`]: `[out_channel][row]` int8 (read `w as i8`),
/// symmetric per output channel.
const CONV4_WEIGHT_AT: usize = 14064;
static CONV4_WEIGHT: &[u8] = weights(
    CONV4_WEIGHT_AT,
    CONV4_OUT_CHANNELS * CONV4_ROW_LEN,
);
/// int32 biases at scale s_in * s_w[c], the input zero point folded in.
static CONV4_BIAS: [i32; CONV4_OUT_CHANNELS] = [
    -16759, -91701, 72568, -48947, 72944, -94613, -72328, 185034, 69296, -24156, -14525, -58510,
    -124203, 134057, 121861, -23394, 15166, -15841, -19312, -265027, 9558, -83967, 110692, -15389,
    32717, 118918, 77515, 35888, -54451, 99434, 136649, 55075, 13105, 97514, 1917, 71797, 166020,
    -48077, 6595, 71569, -273152, -181376, -48278, -20550, 128315, -129561, 3140, 136226, -83760,
    -8732, 159356, 170301, -8996, 119941, 208461, 151230, -127243, 96381, 20208, 19948, 16006,
    64226, 7551, -137354,
];
/// Requantization multipliers (Q31) and shifts per output channel: s_in s_w[c] / s_out.
const CONV4_MULTIPLIER: [i32; CONV4_OUT_CHANNELS] = [
    1482646806, 1318023091, 1750877644, 1766102065, 1544024438, 1470564784, 1433159244,
    1381341807, 1529362788, 1457466641, 1320910417, 1538086305, 1544744221, 1303805015,
    1632180394, 1380466738, 1387147516, 1474310212, 1546901124, 1295636073, 1289169102,
    1346547240, 1641194786, 1321414380, 1392864366, 1680297264, 1473439169, 1381003771,
    1474269378, 1429394693, 1596141952, 1399101282, 1291717242, 1462531143, 1688434860,
    1404819139, 1392238762, 1407411564, 1752749424, 1560567501, 1270756848, 1291817890,
    1299953043, 1411794530, 1513227928, 1371277937, 1353042393, 1486966364, 1540924169,
    1477949384, 1514143832, 1371324235, 1442350490, 1533317854, 1438488453, 1445948971,
    1288004740, 1416962557, 1422082128, 1281766529, 1431393433, 1338284408, 1547762821,
    1283496106,
];
const CONV4_SHIFT: [i32; CONV4_OUT_CHANNELS] = [
    -8, -8, -8, -8, -8, -8, -8, -8, -8, -8, -8, -8, -8, -8, -8, -8, -8, -8, -8, -8, -8, -8, -8, -8,
    -8, -8, -8, -8, -8, -8, -8, -8, -8, -8, -8, -8, -8, -8, -8, -8, -8, -8, -8, -8, -8, -8, -8, -8,
    -8, -8, -8, -8, -8, -8, -8, -8, -8, -8, -8, -8, -8, -8, -8, -8,
];
/// The same, in pieces for 32-bit arithmetic (every channel saturates int8 at
/// [`SPLIT_ACC_MAX`], which the compiler checked).
static CONV4_SPLIT_MULTIPLIER: [SplitMultiplier; CONV4_OUT_CHANNELS] = split_multipliers(
    &CONV4_MULTIPLIER,
    &CONV4_SHIFT,
);
const CONV4_OUTPUT_ZERO_POINT: i32 = -128;
/// Output clamp: the fused ReLU (the zero point) and int8's top.
const CONV4_CLAMP_MIN: i32 = -128;
const CONV4_CLAMP_MAX: i32 = 127;
const _: () = assert!(
    (CONV4_OUT_LEN - 1) * CONV4_STRIDE + (CONV4_KERNEL - 1) * CONV4_DILATION <
    CONV4_IN_LEN
);
const _: () = assert!(CONV4_READ_AT + CONV4_IN_LEN * CONV4_IN_CHANNELS <= ARENA_BYTES);
const _: () = assert!(
    CONV4_WRITE_AT + CONV4_OUT_LEN * CONV4_OUT_CHANNELS <= ARENA_BYTES
);
/// conv4: Conv1d 6x48 -> 4x64, k3 s1 d1, relu (ONNX node `functional_1_1/sequential_1/conv1d_3_1/Relu;functional_1_1/sequential_1/conv1d_3_1/BiasAdd;functional_1_1/sequential_1/conv1d_3_1/convolution/Squeeze;functional_1_1/sequential_1/conv1d_3_1/Squeeze;functional_1_1/sequential_1/conv1d_3_1/convolution1_prequant`). Reads arena 1567..1855, writes 0..256.
fn conv4(arena: &mut [i8; ARENA_BYTES]) {
    for position in 0..CONV4_OUT_LEN {
        let start = CONV4_READ_AT + position * CONV4_STRIDE * CONV4_IN_CHANNELS;
        let mut row = [0i8; CONV4_OUT_CHANNELS];
        let window = &arena[start..start + CONV4_KERNEL * CONV4_IN_CHANNELS];
        for (c, y) in row.iter_mut().enumerate() {
            let acc = CONV4_BIAS[c]
                + dot_i8(window, &CONV4_WEIGHT[c * CONV4_ROW_LEN..][..CONV4_ROW_LEN]);
            *y = requantize_split(
                acc,
                &CONV4_SPLIT_MULTIPLIER[c],
                CONV4_OUTPUT_ZERO_POINT,
                CONV4_CLAMP_MIN,
                CONV4_CLAMP_MAX,
            );
        }
        let at = CONV4_WRITE_AT + position * CONV4_OUT_CHANNELS;
        arena[at..at + CONV4_OUT_CHANNELS].copy_from_slice(&row);
    }
}
const CONV5_IN_LEN: usize = 4;
const CONV5_IN_CHANNELS: usize = 64;
const CONV5_OUT_LEN: usize = 2;
const CONV5_KERNEL: usize = 3;
const CONV5_STRIDE: usize = 1;
const CONV5_DILATION: usize = 1;
const CONV5_READ_AT: usize = 0;
const CONV5_WRITE_AT: usize = 1727;
const CONV5_OUT_CHANNELS: usize = 64;
const CONV5_ROW_LEN: usize = 192;
/// Byte offset of the weights in [`WEIGHTS`]: `[out_channel][row]` int8 (read `w as i8`),
/// symmetric per output channel.
const CONV5_WEIGHT_AT: usize = 23280;
static CONV5_WEIGHT: &[u8] = weights(
    CONV5_WEIGHT_AT,
    CONV5_OUT_CHANNELS * CONV5_ROW_LEN,
);
/// int32 biases at scale s_in * s_w[c], the input zero point folded in.
static CONV5_BIAS: [i32; CONV5_OUT_CHANNELS] = [
    -122070, 53242, 2177, 15176, 15136, -201216, -266112, -171242, -87563, -28951, -12469, 15987,
    52684, 43274, -129567, -17620, -20668, -177280, 108464, -86872, -80768, -15961, -70374, -5231,
    134145, 39607, 237122, -13, 155, 35588, 74769, -27533, -161792, -34944, -201879, 309452,
    -111360, 379, 118656, -229528, -165046, 84052, -82494, -24254, -70209, -109976, -132330, 82860,
    125712, 75237, -15756, -240797, 41364, -91080, 45623, 176419, 117845, 21278, -2409, 182371,
    2688, -85025, -38192, -26880,
];
/// Requantization multipliers (Q31) and shifts per output channel: s_in s_w[c] / s_out.
const CONV5_MULTIPLIER: [i32; CONV5_OUT_CHANNELS] = [
    1311352228, 1316119427, 1273892870, 1413470208, 1399765469, 1166967491, 1165566629,
    1210370738, 1373224342, 1478389153, 1566443804, 1290473729, 1231569162, 1217598657,
    1344640967, 1319243309, 1750469452, 1175776752, 1576400025, 1269051970, 1179759771,
    1207591488, 1354553777, 1289310439, 1330382361, 1204051508, 1347311062, 1302569906,
    1221337544, 1410807790, 1632148884, 1253715918, 1178508543, 1224258470, 1504464490,
    1235569489, 1174165399, 1217110393, 1422533930, 1177183337, 1276042318, 1336988434,
    1177131970, 1238419787, 1447463844, 1195695335, 1319650334, 1250505216, 1418076607,
    1443952478, 1247540320, 1170813019, 1670134891, 1182239055, 1727615426, 1536095534,
    1651613262, 1495236756, 1243098769, 1281512042, 1155084598, 1335570125, 1426388392,
    1179914569,
];
const CONV5_SHIFT: [i32; CONV5_OUT_CHANNELS] = [
    -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9,
    -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9,
    -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9,
];
/// The same, in pieces for 32-bit arithmetic (every channel saturates int8 at
/// [`SPLIT_ACC_MAX`], which the compiler checked).
static CONV5_SPLIT_MULTIPLIER: [SplitMultiplier; CONV5_OUT_CHANNELS] = split_multipliers(
    &CONV5_MULTIPLIER,
    &CONV5_SHIFT,
);
const CONV5_OUTPUT_ZERO_POINT: i32 = -128;
/// Output clamp: the fused ReLU (the zero point) and int8's top.
const CONV5_CLAMP_MIN: i32 = -128;
const CONV5_CLAMP_MAX: i32 = 127;
const _: () = assert!(
    (CONV5_OUT_LEN - 1) * CONV5_STRIDE + (CONV5_KERNEL - 1) * CONV5_DILATION <
    CONV5_IN_LEN
);
const _: () = assert!(CONV5_READ_AT + CONV5_IN_LEN * CONV5_IN_CHANNELS <= ARENA_BYTES);
const _: () = assert!(
    CONV5_WRITE_AT + CONV5_OUT_LEN * CONV5_OUT_CHANNELS <= ARENA_BYTES
);
/// conv5: Conv1d 4x64 -> 2x64, k3 s1 d1, relu (ONNX node `functional_1_1/sequential_1/conv1d_4_1/Relu;functional_1_1/sequential_1/conv1d_4_1/BiasAdd;functional_1_1/sequential_1/conv1d_4_1/convolution/Squeeze;functional_1_1/sequential_1/conv1d_4_1/Squeeze;functional_1_1/sequential_1/conv1d_4_1/convolution1_prequant`). Reads arena 0..256, writes 1727..1855.
fn conv5(arena: &mut [i8; ARENA_BYTES]) {
    for position in 0..CONV5_OUT_LEN {
        let start = CONV5_READ_AT + position * CONV5_STRIDE * CONV5_IN_CHANNELS;
        let mut row = [0i8; CONV5_OUT_CHANNELS];
        let window = &arena[start..start + CONV5_KERNEL * CONV5_IN_CHANNELS];
        for (c, y) in row.iter_mut().enumerate() {
            let acc = CONV5_BIAS[c]
                + dot_i8(window, &CONV5_WEIGHT[c * CONV5_ROW_LEN..][..CONV5_ROW_LEN]);
            *y = requantize_split(
                acc,
                &CONV5_SPLIT_MULTIPLIER[c],
                CONV5_OUTPUT_ZERO_POINT,
                CONV5_CLAMP_MIN,
                CONV5_CLAMP_MAX,
            );
        }
        let at = CONV5_WRITE_AT + position * CONV5_OUT_CHANNELS;
        arena[at..at + CONV5_OUT_CHANNELS].copy_from_slice(&row);
    }
}
const DENSE1_IN_FEATURES: usize = 128;
const DENSE1_READ_AT: usize = 1727;
const DENSE1_WRITE_AT: usize = 0;
const DENSE1_OUT_CHANNELS: usize = 100;
const DENSE1_ROW_LEN: usize = 128;
/// Byte offset of the weights in [`WEIGHTS`]: `[out_channel][row]` int8 (read `w as i8`),
/// symmetric per output channel.
const DENSE1_WEIGHT_AT: usize = 35568;
static DENSE1_WEIGHT: &[u8] = weights(
    DENSE1_WEIGHT_AT,
    DENSE1_OUT_CHANNELS * DENSE1_ROW_LEN,
);
/// int32 biases at scale s_in * s_w[c], the input zero point folded in.
static DENSE1_BIAS: [i32; DENSE1_OUT_CHANNELS] = [
    -41506, 9293, 226657, 116992, 215529, 7061, 63435, 65647, 83803, 93562, -37542, 38329, -222080,
    41985, 125878, 81293, 161244, 28776, -225772, -5609, -180274, -68601, 5376, -4758, -207519,
    -102440, 43407, -70144, 86208, -149169, -81408, -139904, 182379, -146940, -117688, -35241,
    103890, -94506, -12032, 4437, 61927, 29016, 42717, 125349, 259069, 106316, -38403, -217856,
    205939, -407, 157572, 118691, -58248, -45889, -150912, 10652, -68354, 156502, 116780, 39953,
    58781, 231152, -40448, 100228, 16989, 81275, -116480, 27934, -36569, -148510, -75701, 8704,
    15296, 60346, -86187, 64304, 66027, -101888, 106932, 3164, 46687, 14392, 170467, 74150, -181830,
    -132613, 22419, 9161, 46419, -191360, 133708, -64298, -79642, -122732, 162123, 75979, 68360,
    8320, -222848, -17491,
];
/// Requantization factors s_in s_w[c] / s_out per output channel as the exact f64
/// values `mantissa * 2^-shift` (see [`requantize_f64`]).
static DENSE1_SCALE_MANTISSA: [u64; DENSE1_OUT_CHANNELS] = [
    7577071868556865, 7645983517530255, 8058837379603144, 7614883353034461,
    8874787887763710, 8926113612842295, 4570115226174621, 8464865945328630,
    4763172309981220, 4558961624900425, 8097439706224876, 8214073888792560,
    7517955194610053, 8685379446139341, 8529554874842747, 7929950388112651,
    7614096706339365, 8353132746481769, 8315834505270129, 8298725464082929,
    7596670908749607, 7663022634566779, 8139150860585626, 8173329086194141,
    7659916603793788, 4931781463366508, 4811962934977077, 7618045323127992,
    8047189414583675, 8281233238550030, 7626741789747462, 7622032398199490,
    5040992148477763, 7630306522948882, 8453150853124513, 7864644727589580,
    8659810981203459, 7628426262537227, 7671403743266704, 5016964112581255,
    8423439382261128, 7472783494032389, 7711862556088862, 7829760967300753,
    7919355480802350, 7689109936700670, 8143849763510997, 7583679700795668,
    8013030767737349, 7974502560715333, 8466193804949952, 8078507043188068,
    8603903126531130, 7451447537936875, 7618709602559406, 7793608083677172,
    7705249129918005, 7987014088995640, 8387947981102934, 4679238855718285,
    7972947447604317, 8041433258500095, 7535713131915518, 8786012885308026,
    7495475978651000, 8593808876139663, 7671867340385681, 7646736600633026,
    7677932561215245, 7989546741733095, 8958260541873696, 7651796312175881,
    8391123236785094, 7582652515022250, 7507205055685253, 4505938491064200,
    8866319373875441, 7608504172768366, 7871433663378632, 8862855331450993,
    7562747207049551, 4937087307919740, 8735941599492553, 8310346158683635,
    8062809071361493, 7459815361048172, 8878086209951058, 4648902262947864,
    7660220773849225, 7631124635511782, 7776919985877037, 4761912976027561,
    7586219345948190, 8118844887229558, 7634896344199200, 8257927519129997,
    7636191339469704, 8038592240258163, 7658439106490022, 4847793468266046,
];
static DENSE1_SCALE_SHIFT: [u32; DENSE1_OUT_CHANNELS] = [
    62, 62, 62, 62, 62, 62, 61, 62, 61, 61, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62,
    62, 62, 62, 62, 61, 61, 62, 62, 62, 62, 62, 61, 62, 62, 62, 62, 62, 62, 61, 62, 62,
    62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 61, 62, 62, 62,
    62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 61, 62, 62, 62, 62, 62, 61, 62, 62,
    62, 62, 62, 61, 62, 62, 62, 61, 62, 62, 62, 62, 62, 62, 62, 61,
];
const DENSE1_OUTPUT_ZERO_POINT: i32 = -128;
/// Output clamp: the fused ReLU (the zero point) and int8's top.
const DENSE1_CLAMP_MIN: i32 = -128;
const DENSE1_CLAMP_MAX: i32 = 127;
const _: () = assert!(DENSE1_ROW_LEN == DENSE1_IN_FEATURES);
const _: () = assert!(
    DENSE1_READ_AT + DENSE1_IN_FEATURES <= ARENA_BYTES && DENSE1_WRITE_AT +
    DENSE1_OUT_CHANNELS <= ARENA_BYTES
);
const _: () = assert!(
    DENSE1_WRITE_AT + DENSE1_OUT_CHANNELS <= DENSE1_READ_AT || DENSE1_READ_AT +
    DENSE1_IN_FEATURES <= DENSE1_WRITE_AT
);
/// dense1: Dense 128 -> 100, relu (ONNX node `functional_1_1/sequential_1/dense_1/MatMul;functional_1_1/sequential_1/dense_1/Relu;functional_1_1/sequential_1/dense_1/BiasAdd_prequant_Gemm__16`). Reads arena 1727..1855, writes 0..100.
fn dense1(arena: &mut [i8; ARENA_BYTES]) {
    for c in 0..DENSE1_OUT_CHANNELS {
        let acc = DENSE1_BIAS[c]
            + dot_i8(
                &arena[DENSE1_READ_AT..DENSE1_READ_AT + DENSE1_IN_FEATURES],
                &DENSE1_WEIGHT[c * DENSE1_ROW_LEN..][..DENSE1_ROW_LEN],
            );
        arena[DENSE1_WRITE_AT + c] = requantize_f64(
            acc,
            DENSE1_SCALE_MANTISSA[c],
            DENSE1_SCALE_SHIFT[c],
            DENSE1_OUTPUT_ZERO_POINT,
            DENSE1_CLAMP_MIN,
            DENSE1_CLAMP_MAX,
        );
    }
}
const DENSE2_IN_FEATURES: usize = 100;
const DENSE2_READ_AT: usize = 0;
const DENSE2_WRITE_AT: usize = 1805;
const DENSE2_OUT_CHANNELS: usize = 50;
const DENSE2_ROW_LEN: usize = 100;
/// Byte offset of the weights in [`WEIGHTS`]: `[out_channel][row]` int8 (read `w as i8`),
/// symmetric per output channel.
const DENSE2_WEIGHT_AT: usize = 48368;
static DENSE2_WEIGHT: &[u8] = weights(
    DENSE2_WEIGHT_AT,
    DENSE2_OUT_CHANNELS * DENSE2_ROW_LEN,
);
/// int32 biases at scale s_in * s_w[c], the input zero point folded in.
static DENSE2_BIAS: [i32; DENSE2_OUT_CHANNELS] = [
    -18048, -5871, 72130, 93957, 1729, 46836, 251590, -81356, 21126, 74857, -50152, 90777, -26112,
    17186, -78259, -67589, -52505, 52289, -88303, 12566, 49939, -3090, 98105, 94780, -10221, -19905,
    -12762, -125225, -114033, 3025, 2560, -68786, 78715, -37821, -113039, -89404, 42026, -90752,
    13845, 61846, -185352, 37438, -90602, -122461, -125817, 45971, 137923, -25943, -21418, 493,
];
/// Requantization factors s_in s_w[c] / s_out per output channel as the exact f64
/// values `mantissa * 2^-shift` (see [`requantize_f64`]).
static DENSE2_SCALE_MANTISSA: [u64; DENSE2_OUT_CHANNELS] = [
    5654692673168606, 5657870329224135, 5683179056833606, 5546498391401440,
    5644702853492436, 5689320748562871, 5868365508284873, 5853088055395961,
    5835410440039120, 5792929594807947, 5637944835235894, 5616243119498827,
    5621386506077526, 5786751947172835, 6000632057511042, 5904972427532675,
    5836003077969604, 5593655196435305, 5708333385553265, 6624154842085523,
    6003596093184777, 6338100230436009, 5721857459268832, 6657679282675624,
    6016124399813721, 6275918932886128, 5711310957568024, 5719993251303348,
    5806981585823474, 6095670284834248, 5706268670536353, 5860383297186917,
    6563593675352026, 6929109992901321, 5888835839999356, 5548461160850010,
    6077402146600208, 5716206036891053, 5783091212946989, 5874082920325147,
    6168236917024612, 5666997630170643, 5743456806426900, 5628521849840129,
    6028788069852911, 5640369109311272, 5968001015428566, 5804756972778209,
    6044485572324244, 5703900233867701,
];
static DENSE2_SCALE_SHIFT: [u32; DENSE2_OUT_CHANNELS] = [
    61, 61, 61, 61, 61, 61, 61, 61, 61, 61, 61, 61, 61, 61, 61, 61, 61, 61, 61, 61, 61,
    61, 61, 61, 61, 61, 61, 61, 61, 61, 61, 61, 61, 61, 61, 61, 61, 61, 61, 61, 61, 61,
    61, 61, 61, 61, 61, 61, 61, 61,
];
const DENSE2_OUTPUT_ZERO_POINT: i32 = -128;
/// Output clamp: the fused ReLU (the zero point) and int8's top.
const DENSE2_CLAMP_MIN: i32 = -128;
const DENSE2_CLAMP_MAX: i32 = 127;
const _: () = assert!(DENSE2_ROW_LEN == DENSE2_IN_FEATURES);
const _: () = assert!(
    DENSE2_READ_AT + DENSE2_IN_FEATURES <= ARENA_BYTES && DENSE2_WRITE_AT +
    DENSE2_OUT_CHANNELS <= ARENA_BYTES
);
const _: () = assert!(
    DENSE2_WRITE_AT + DENSE2_OUT_CHANNELS <= DENSE2_READ_AT || DENSE2_READ_AT +
    DENSE2_IN_FEATURES <= DENSE2_WRITE_AT
);
/// dense2: Dense 100 -> 50, relu (ONNX node `functional_1_1/sequential_1/dense_1_2/MatMul;functional_1_1/sequential_1/dense_1_2/Relu;functional_1_1/sequential_1/dense_1_2/BiasAdd_prequant_Gemm__18`). Reads arena 0..100, writes 1805..1855.
fn dense2(arena: &mut [i8; ARENA_BYTES]) {
    for c in 0..DENSE2_OUT_CHANNELS {
        let acc = DENSE2_BIAS[c]
            + dot_i8(
                &arena[DENSE2_READ_AT..DENSE2_READ_AT + DENSE2_IN_FEATURES],
                &DENSE2_WEIGHT[c * DENSE2_ROW_LEN..][..DENSE2_ROW_LEN],
            );
        arena[DENSE2_WRITE_AT + c] = requantize_f64(
            acc,
            DENSE2_SCALE_MANTISSA[c],
            DENSE2_SCALE_SHIFT[c],
            DENSE2_OUTPUT_ZERO_POINT,
            DENSE2_CLAMP_MIN,
            DENSE2_CLAMP_MAX,
        );
    }
}
const DENSE3_IN_FEATURES: usize = 50;
const DENSE3_READ_AT: usize = 1805;
const DENSE3_WRITE_AT: usize = 0;
const DENSE3_OUT_CHANNELS: usize = 10;
const DENSE3_ROW_LEN: usize = 50;
/// Byte offset of the weights in [`WEIGHTS`]: `[out_channel][row]` int8 (read `w as i8`),
/// symmetric per output channel.
const DENSE3_WEIGHT_AT: usize = 53368;
static DENSE3_WEIGHT: &[u8] = weights(
    DENSE3_WEIGHT_AT,
    DENSE3_OUT_CHANNELS * DENSE3_ROW_LEN,
);
/// int32 biases at scale s_in * s_w[c], the input zero point folded in.
static DENSE3_BIAS: [i32; DENSE3_OUT_CHANNELS] = [
    8332, -3452, -118893, -40693, 81007, 13331, -53699, -19272, 71469, 115857,
];
/// Requantization factors s_in s_w[c] / s_out per output channel as the exact f64
/// values `mantissa * 2^-shift` (see [`requantize_f64`]).
static DENSE3_SCALE_MANTISSA: [u64; DENSE3_OUT_CHANNELS] = [
    5490024189230885, 5375657670362074, 5553157342686141, 5474613857195045,
    5545553762125719, 5458736387940328, 5514193733834690, 5668843173455649,
    5554347269528441, 5289947603644343,
];
static DENSE3_SCALE_SHIFT: [u32; DENSE3_OUT_CHANNELS] = [
    61, 61, 61, 61, 61, 61, 61, 61, 61, 61,
];
const DENSE3_OUTPUT_ZERO_POINT: i32 = -128;
/// Output clamp: the fused ReLU (the zero point) and int8's top.
const DENSE3_CLAMP_MIN: i32 = -128;
const DENSE3_CLAMP_MAX: i32 = 127;
const _: () = assert!(DENSE3_ROW_LEN == DENSE3_IN_FEATURES);
const _: () = assert!(
    DENSE3_READ_AT + DENSE3_IN_FEATURES <= ARENA_BYTES && DENSE3_WRITE_AT +
    DENSE3_OUT_CHANNELS <= ARENA_BYTES
);
const _: () = assert!(
    DENSE3_WRITE_AT + DENSE3_OUT_CHANNELS <= DENSE3_READ_AT || DENSE3_READ_AT +
    DENSE3_IN_FEATURES <= DENSE3_WRITE_AT
);
/// dense3: Dense 50 -> 10, relu (ONNX node `functional_1_1/sequential_1/dense_2_1/MatMul;functional_1_1/sequential_1/dense_2_1/Relu;functional_1_1/sequential_1/dense_2_1/BiasAdd_prequant_Gemm__20`). Reads arena 1805..1855, writes 0..10.
fn dense3(arena: &mut [i8; ARENA_BYTES]) {
    for c in 0..DENSE3_OUT_CHANNELS {
        let acc = DENSE3_BIAS[c]
            + dot_i8(
                &arena[DENSE3_READ_AT..DENSE3_READ_AT + DENSE3_IN_FEATURES],
                &DENSE3_WEIGHT[c * DENSE3_ROW_LEN..][..DENSE3_ROW_LEN],
            );
        arena[DENSE3_WRITE_AT + c] = requantize_f64(
            acc,
            DENSE3_SCALE_MANTISSA[c],
            DENSE3_SCALE_SHIFT[c],
            DENSE3_OUTPUT_ZERO_POINT,
            DENSE3_CLAMP_MIN,
            DENSE3_CLAMP_MAX,
        );
    }
}
const DENSE4_IN_FEATURES: usize = 10;
const DENSE4_READ_AT: usize = 0;
const DENSE4_WRITE_AT: usize = 1853;
const DENSE4_OUT_CHANNELS: usize = 2;
const DENSE4_ROW_LEN: usize = 10;
/// Byte offset of the weights in [`WEIGHTS`]: `[out_channel][row]` int8 (read `w as i8`),
/// symmetric per output channel.
const DENSE4_WEIGHT_AT: usize = 53868;
static DENSE4_WEIGHT: &[u8] = weights(
    DENSE4_WEIGHT_AT,
    DENSE4_OUT_CHANNELS * DENSE4_ROW_LEN,
);
/// int32 biases at scale s_in * s_w[c], the input zero point folded in.
static DENSE4_BIAS: [i32; DENSE4_OUT_CHANNELS] = [-27394, 36491];
/// Requantization factors s_in s_w[c] / s_out per output channel as the exact f64
/// values `mantissa * 2^-shift` (see [`requantize_f64`]).
static DENSE4_SCALE_MANTISSA: [u64; DENSE4_OUT_CHANNELS] = [
    6981398608717224, 6777138127260084,
];
static DENSE4_SCALE_SHIFT: [u32; DENSE4_OUT_CHANNELS] = [61, 61];
const DENSE4_OUTPUT_ZERO_POINT: i32 = -87;
/// Output clamp: int8's range.
const DENSE4_CLAMP_MIN: i32 = -128;
const DENSE4_CLAMP_MAX: i32 = 127;
const _: () = assert!(DENSE4_ROW_LEN == DENSE4_IN_FEATURES);
const _: () = assert!(
    DENSE4_READ_AT + DENSE4_IN_FEATURES <= ARENA_BYTES && DENSE4_WRITE_AT +
    DENSE4_OUT_CHANNELS <= ARENA_BYTES
);
const _: () = assert!(
    DENSE4_WRITE_AT + DENSE4_OUT_CHANNELS <= DENSE4_READ_AT || DENSE4_READ_AT +
    DENSE4_IN_FEATURES <= DENSE4_WRITE_AT
);
/// dense4: Dense 10 -> 2, tanh (ONNX node `functional_1_1/sequential_1/dense_3_1/MatMul;functional_1_1/sequential_1/dense_3_1/BiasAdd_prequant_Gemm__22`). Reads arena 0..10, writes 1853..1855.
fn dense4(arena: &mut [i8; ARENA_BYTES]) {
    for c in 0..DENSE4_OUT_CHANNELS {
        let acc = DENSE4_BIAS[c]
            + dot_i8(
                &arena[DENSE4_READ_AT..DENSE4_READ_AT + DENSE4_IN_FEATURES],
                &DENSE4_WEIGHT[c * DENSE4_ROW_LEN..][..DENSE4_ROW_LEN],
            );
        arena[DENSE4_WRITE_AT + c] = requantize_f64(
            acc,
            DENSE4_SCALE_MANTISSA[c],
            DENSE4_SCALE_SHIFT[c],
            DENSE4_OUTPUT_ZERO_POINT,
            DENSE4_CLAMP_MIN,
            DENSE4_CLAMP_MAX,
        );
    }
}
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
    let tail: i32 = x_chunks
        .remainder()
        .iter()
        .zip(w_chunks.remainder())
        .map(|(&a, &b)| a as i32 * b as i8 as i32)
        .sum();
    for (xs, ws) in x_chunks.zip(w_chunks) {
        for ((lane, &a), &b) in lanes.iter_mut().zip(xs).zip(ws) {
            *lane += (a as i16 * b as i8 as i16) as i32;
        }
    }
    lanes.iter().sum::<i32>() + tail
}
/// Bits of each multiplier piece in [`SplitMultiplier`].
const SPLIT_PIECE_BITS: u32 = 11;
const SPLIT_PIECE_MASK: u32 = (1 << SPLIT_PIECE_BITS) - 1;
/// Accumulator magnitudes are clamped to this (2^21 - 1): its products with 11-bit pieces,
/// plus carries, stay below 2^32, and every split channel's output saturates int8 there.
const SPLIT_ACC_MAX: u32 = 2097151;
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
const fn split_multipliers<const N: usize>(
    multipliers: &[i32; N],
    shifts: &[i32; N],
) -> [SplitMultiplier; N] {
    let mut split = [SplitMultiplier {
        low: 0,
        middle: 0,
        high: 0,
        rounding: 0,
        shift: 0,
    }; N];
    let mut c = 0;
    while c < N {
        let m = multipliers[c] as u32;
        let right = (-shifts[c]) as u32;
        let division = if right > 0 {
            1 << (HIGH_MUL_NUDGE_BIT + right - SPLIT_TOP)
        } else {
            0
        };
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
fn requantize_split(
    acc: i32,
    split: &SplitMultiplier,
    zero_point: i32,
    min: i32,
    max: i32,
) -> i8 {
    if acc <= 0 && zero_point <= min {
        return min as i8;
    }
    let negative = acc < 0;
    let magnitude = acc.unsigned_abs().min(SPLIT_ACC_MAX);
    let borrow = if negative { SPLIT_PIECE_MASK } else { 0 };
    let low = magnitude * split.low + borrow;
    let middle = magnitude * split.middle + borrow + (low >> SPLIT_PIECE_BITS);
    let high = magnitude * split.high + split.rounding - negative as u32
        + (middle >> SPLIT_PIECE_BITS);
    let scaled = (high >> split.shift) as i32;
    let y = if negative { zero_point - scaled } else { zero_point + scaled };
    (if y < min { min } else if y > max { max } else { y }) as i8
}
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
/// Significant bits of an f64, whose product [`requantize_f64`] reproduces.
const F64_SIGNIFICANT_BITS: u32 = 53;
/// `round(f64(acc) * mantissa * 2^-shift)` plus the zero point, clamped: what LiteRT's reference
/// FULLY_CONNECTED computes in f64, done in integers. The exact product (at most 84 bits) is
/// rounded to 53 significant bits with ties to even, as the f64 multiply rounds it, then to an
/// integer with ties away from zero, as C's `round` does.
#[inline(always)]
fn requantize_f64(
    acc: i32,
    mantissa: u64,
    shift: u32,
    zero_point: i32,
    min: i32,
    max: i32,
) -> i8 {
    let exact = acc.unsigned_abs() as u128 * mantissa as u128;
    let width = 128 - exact.leading_zeros();
    let product = if width > F64_SIGNIFICANT_BITS {
        let dropped = width - F64_SIGNIFICANT_BITS;
        let half = 1u128 << (dropped - 1);
        let low = exact & ((1u128 << dropped) - 1);
        let kept = exact >> dropped;
        let kept = if low > half || (low == half && kept & 1 == 1) {
            kept + 1
        } else {
            kept
        };
        kept << dropped
    } else {
        exact
    };
    let magnitude = (product + (1u128 << (shift - 1))) >> shift;
    let magnitude = if magnitude > 1 << 16 { 1 << 16 } else { magnitude as i32 };
    let y = if acc < 0 { -magnitude } else { magnitude } + zero_point;
    (if y < min { min } else if y > max { max } else { y }) as i8
}
