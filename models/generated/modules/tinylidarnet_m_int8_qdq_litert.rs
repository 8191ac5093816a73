//! tinylidarnet_m_int8_qdq.onnx compiled to int8 by tinylidar-compile 0.1.0: do not edit by hand.
//!
//! - Source model: `tinylidarnet_m_int8_qdq.onnx`, sha256 `2424d5da031cc97da3f609cc21627c95865d6c08f0786cf208b715fd194ecc66`
//! - Input: 541 positions x 1 channels, channels-last (`[position][channel]`); output: 2 values
//! - Parameters: 111,886; multiply-accumulates per inference: 687,680
//! - RAM: 3,733 B of scratch (the caller's [`Scratch`]) + 2164 B input + 8 B output (f32), + a 64 B row buffer on the stack
//! - Flash: 117,168 B of constants plus code; the weight matrices (111,488 B) are in `tinylidarnet_m_int8_qdq_litert.weights.bin` (sha256 `dcf97f7fa64266bfdd40c8d7d08430e40cfdfaea9e71627f35ffbd47e766cb77`), next to this file
//! - Input `serving_default_scan:0` quantized `q = clamp(round(x / 3.9215688e-2) - 128, -128, 127)` (round half away from zero); output `StatefulPartitionedCall_1:0_prequant`
//! - Scales: the pre-quantized model's own scales and zero points, integer results as LiteRT's reference kernels (BUILTIN_REF); the output is int8 at scale 8.993305e-3, zero point -88, then tanh by the model's own int8 table (`TANH_INT8`, output scale 7.8125e-3, zero point 0), dequantized to f32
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
//! | conv1 | Conv1d k10 s4 relu | 541x1 | 133x24 | 264 | 31920 | 528 | 3.2953225e-2 | -128 | 0..541 | 541..3733 | no |
//! | conv2 | Conv1d k8 s4 relu | 133x24 | 32x36 | 6948 | 221184 | 7344 | 2.8807282e-2 | -128 | 541..3733 | 541..1693 | yes |
//! | conv3 | Conv1d k4 s2 relu | 32x36 | 15x48 | 6960 | 103680 | 7488 | 2.807405e-2 | -128 | 541..1693 | 3013..3733 | no |
//! | conv4 | Conv1d k3 s1 relu | 15x48 | 13x64 | 9280 | 119808 | 9984 | 1.3096247e-2 | -128 | 3013..3733 | 0..832 | no |
//! | conv5 | Conv1d k3 s1 relu | 13x64 | 11x64 | 12352 | 135168 | 13056 | 9.865995e-3 | -128 | 0..832 | 3029..3733 | no |
//! | dense1 | Dense relu | 704 | 100 | 70500 | 70400 | 72000 | 6.657759e-3 | -128 | 3029..3733 | 0..100 | no |
//! | dense2 | Dense relu | 100 | 50 | 5050 | 5000 | 5800 | 5.8125313e-3 | -128 | 0..100 | 3683..3733 | no |
//! | dense3 | Dense relu | 50 | 10 | 510 | 500 | 660 | 5.6822863e-3 | -128 | 3683..3733 | 0..10 | no |
//! | dense4 | Dense tanh | 10 | 2 | 22 | 20 | 52 | 8.993305e-3 | -88 | 0..10 | 3731..3733 | no |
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
pub const SOURCE_MODEL: &str = "tinylidarnet_m_int8_qdq.onnx";
/// sha256 of the ONNX model's bytes.
pub const SOURCE_SHA256: &str = "2424d5da031cc97da3f609cc21627c95865d6c08f0786cf208b715fd194ecc66";
/// `"int8"` or `"fp32"`: which arithmetic [`predict`] runs (drivers report it).
pub const PRECISION: &str = "int8";
/// Scan positions the model takes.
pub const INPUT_LEN: usize = 541;
/// Values per scan position (1 for a plain range scan).
pub const INPUT_CHANNELS: usize = 1;
/// Values [`predict`] returns.
pub const OUTPUT_LEN: usize = 2;
/// Trainable parameters of the (float) model.
pub const PARAMS: usize = 111886;
/// Multiply-accumulates per inference.
pub const MACS: usize = 687680;
/// Bytes of weights, biases and requantization constants in flash.
pub const WEIGHT_BYTES: usize = 117168;
/// Bytes of [`Scratch`], the only RAM the model needs besides its input and output.
pub const SCRATCH_BYTES: usize = core::mem::size_of::<Scratch>();
/// Bytes of the activation arena ([`Scratch`]).
pub const ARENA_BYTES: usize = 3733;
/// The input quantization: `q = round(x / INPUT_QUANT_SCALE) + INPUT_ZERO_POINT`.
pub const INPUT_QUANT_SCALE: f32 = 0.039215688;
pub const INPUT_ZERO_POINT: i32 = -128;
/// The int8 output's real value is `OUTPUT_QUANT_SCALE * (q - OUTPUT_ZERO_POINT)` (before tanh).
pub const OUTPUT_QUANT_SCALE: f32 = 0.008993305;
pub const OUTPUT_ZERO_POINT: i32 = -88;
/// Where the quantized input and the int8 outputs live in the arena.
const INPUT_AT: usize = 0;
const OUTPUT_AT: usize = 3731;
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
    -11304, -11043, -10781, -10518, -10253, -9986, -9718, -9449, -9178, -8906, -8632, -8357, -8081,
    -7804, -7525, -7245, -6965, -6683, -6400, -6116, -5831, -5545, -5258, -4971, -4683, -4394,
    -4104, -3814, -3523, -3231, -2939, -2646, -2353, -2060, -1766, -1472, -1178, -884, -589, -295,
    0, 295, 589, 884, 1178, 1472, 1766, 2060, 2353, 2646, 2939, 3231, 3523, 3814, 4104, 4394, 4683,
    4971, 5258, 5545, 5831, 6116, 6400, 6683, 6965, 7245, 7525, 7804, 8081, 8357, 8632, 8906, 9178,
    9449, 9718, 9986, 10253, 10518, 10781, 11043, 11304, 11563, 11820, 12075, 12329, 12581, 12832,
    13080, 13327, 13572, 13815, 14057, 14296, 14534, 14770, 15004, 15235, 15465, 15694, 15920,
    16144, 16366, 16586, 16804, 17020, 17235, 17447, 17657, 17865, 18071, 18275, 18477, 18677,
    18875, 19071, 19265, 19457, 19646, 19834, 20020, 20203, 20385, 20565, 20742, 20918, 21091,
    21263, 21433, 21600, 21766, 21930, 22091, 22251, 22409, 22565, 22719, 22871, 23021, 23169,
    23316, 23460, 23603, 23744, 23883, 24020, 24156, 24289, 24421, 24551, 24680, 24806, 24931,
    25054, 25176, 25296, 25414, 25531, 25646, 25759, 25871, 25981, 26090, 26197, 26302, 26406,
    26509, 26610, 26710, 26808, 26904, 27000, 27094, 27186, 27277, 27367, 27456, 27543, 27629,
    27713, 27796, 27878, 27959, 28039, 28117, 28194, 28270, 28345, 28418, 28491, 28562, 28632,
    28701, 28770, 28836, 28902, 28967, 29031, 29094, 29156, 29217, 29277, 29336, 29394, 29451,
    29507, 29562, 29617, 29670, 29723, 29775, 29825, 29876, 29925, 29973, 30021, 30068, 30114,
    30160, 30204, 30248, 30291, 30334, 30376, 30417, 30457, 30497, 30536, 30574, 30612, 30649,
    30686, 30722, 30757, 30792, 30826, 30860, 30893, 30925, 30957, 30989, 31019, 31050, 31080,
    31109, 31138, 31166, 31194, 31221, 31248, 31275, 31301, 31326, 31351, 31376, 31400, 31424,
];
/// The source model's own int8 quantization of the tanh output:
/// `real = ACTIVATION_OUTPUT_SCALE * (q - ACTIVATION_OUTPUT_ZERO_POINT)`.
pub const ACTIVATION_OUTPUT_SCALE: f32 = 0.0078125;
pub const ACTIVATION_OUTPUT_ZERO_POINT: i32 = 0;
/// The int8 tanh output for every int8 output code (`TANH_INT8[q + 128]`): the table TFLite's
/// int8 TANH builds (`LUTPopulateInt8`, f32 arithmetic, rounding half away from zero).
static TANH_INT8: [i8; 256] = [
    -44, -43, -42, -41, -40, -39, -38, -37, -36, -35, -34, -33, -32, -30, -29, -28, -27, -26, -25,
    -24, -23, -22, -21, -19, -18, -17, -16, -15, -14, -13, -11, -10, -9, -8, -7, -6, -5, -3, -2, -1,
    0, 1, 2, 3, 5, 6, 7, 8, 9, 10, 11, 13, 14, 15, 16, 17, 18, 19, 21, 22, 23, 24, 25, 26, 27, 28,
    29, 30, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53,
    54, 55, 56, 57, 58, 59, 60, 60, 61, 62, 63, 64, 65, 66, 66, 67, 68, 69, 70, 71, 71, 72, 73, 74,
    74, 75, 76, 77, 77, 78, 79, 80, 80, 81, 82, 82, 83, 84, 84, 85, 86, 86, 87, 88, 88, 89, 89, 90,
    91, 91, 92, 92, 93, 93, 94, 94, 95, 95, 96, 96, 97, 97, 98, 98, 99, 99, 100, 100, 101, 101, 101,
    102, 102, 103, 103, 104, 104, 104, 105, 105, 105, 106, 106, 107, 107, 107, 108, 108, 108, 109,
    109, 109, 110, 110, 110, 110, 111, 111, 111, 112, 112, 112, 112, 113, 113, 113, 113, 114, 114,
    114, 114, 115, 115, 115, 115, 115, 116, 116, 116, 116, 117, 117, 117, 117, 117, 117, 118, 118,
    118, 118, 118, 118, 119, 119, 119, 119, 119, 119, 120, 120, 120, 120, 120, 120, 120, 121, 121,
    121, 121, 121, 121, 121, 121, 122, 122, 122, 122, 122, 122, 122, 122, 122, 122, 123, 123, 123,
];
/// Beams of the scan the model takes. Default: the model carries no `tinylidar.scan.beams`.
pub const SCAN_BEAMS: usize = 541;
/// The model takes every n-th beam of a 1081-beam Hokuyo UST-10LX scan. Default: the model carries no `tinylidar.scan.decimation`.
pub const SCAN_DECIMATION: usize = 2;
/// Angle of the first beam. Default: the model carries no `tinylidar.scan.angle_min_rad`.
pub const SCAN_ANGLE_MIN_RAD: f32 = -2.3561945;
/// Angle between the model's beams. Default: the model carries no `tinylidar.scan.angle_increment_rad`.
pub const SCAN_ANGLE_INCREMENT_RAD: f32 = 0.008726646;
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
pub const WEIGHTS_FILE: &str = "tinylidarnet_m_int8_qdq_litert.weights.bin";
/// sha256 of [`WEIGHTS_FILE`]'s bytes.
pub const WEIGHTS_SHA256: &str = "dcf97f7fa64266bfdd40c8d7d08430e40cfdfaea9e71627f35ffbd47e766cb77";
/// Bytes of [`WEIGHTS_FILE`].
pub const WEIGHTS_LEN: usize = 111488;
/// The weight matrices of every layer, one after another (each layer's `*_WEIGHT_AT`), in
/// flash. A file of another length does not compile.
static WEIGHTS: [u8; WEIGHTS_LEN] = *include_bytes!(
    "tinylidarnet_m_int8_qdq_litert.weights.bin"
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
const CONV1_IN_LEN: usize = 541;
const CONV1_IN_CHANNELS: usize = 1;
const CONV1_OUT_LEN: usize = 133;
const CONV1_KERNEL: usize = 10;
const CONV1_STRIDE: usize = 4;
const CONV1_DILATION: usize = 1;
const CONV1_READ_AT: usize = 0;
const CONV1_WRITE_AT: usize = 541;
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
    -603, 14189, 85487, 29957, 11149, -75648, 28603, 14575, 11639, 196, 47652, -3292, 1047, 27828,
    37432, 44545, 28871, 2683, 8275, 15533, -5001, -6084, -25470, 12000,
];
/// Requantization multipliers (Q31) and shifts per output channel: s_in s_w[c] / s_out.
const CONV1_MULTIPLIER: [i32; CONV1_OUT_CHANNELS] = [
    1545831297, 1369984599, 1647709314, 1587931557, 1513824717, 1330967098, 1541100684,
    1565312782, 1270753386, 1357781976, 1453851679, 1556408457, 1535005847, 1688405288,
    1511738623, 1595724212, 1501039298, 1554451383, 1547805585, 1597249902, 1396949671,
    1284552377, 1370888345, 1212351735,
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
/// conv1: Conv1d 541x1 -> 133x24, k10 s4 d1, relu (ONNX node `functional_1_1/sequential_1/conv1d_1/Relu;functional_1_1/sequential_1/conv1d_1/BiasAdd;functional_1_1/sequential_1/conv1d_1/convolution/Squeeze;functional_1_1/sequential_1/conv1d_1/Squeeze;functional_1_1/sequential_1/conv1d_1/convolution1_prequant`). Reads arena 0..541, writes 541..3733.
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
const CONV2_IN_LEN: usize = 133;
const CONV2_IN_CHANNELS: usize = 24;
const CONV2_OUT_LEN: usize = 32;
const CONV2_KERNEL: usize = 8;
const CONV2_STRIDE: usize = 4;
const CONV2_DILATION: usize = 1;
const CONV2_READ_AT: usize = 541;
const CONV2_WRITE_AT: usize = 541;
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
    253166, 226044, 127726, 55116, -43249, -88524, -325505, -16412, 59548, -62768, 183437, 94531,
    247034, 84527, 312988, 28111, 54756, -112316, -91097, 181206, 83500, 198452, 145555, 173237,
    287099, -173645, 146658, 82537, 35774, 35656, 206088, 61009, 417053, 159068, 61559, -21372,
];
/// Requantization multipliers (Q31) and shifts per output channel: s_in s_w[c] / s_out.
const CONV2_MULTIPLIER: [i32; CONV2_OUT_CHANNELS] = [
    1340486175, 1397596662, 1241964688, 1231078962, 1335808586, 1110594358, 1104921467,
    1103330302, 1144280732, 1222499380, 1438173937, 1272446036, 1257949111, 1149616195,
    1419108068, 1440284460, 1451571820, 1198115985, 1184015423, 1233907391, 1208019220,
    1499290963, 1143797394, 1261274203, 1337496389, 1207996378, 1187169568, 1191969346,
    1208667575, 1133729801, 1292067283, 1212007675, 1148034693, 1163107934, 1170559118,
    1143177957,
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
/// conv2: Conv1d 133x24 -> 32x36, k8 s4 d1, relu (ONNX node `functional_1_1/sequential_1/conv1d_1_2/Relu;functional_1_1/sequential_1/conv1d_1_2/BiasAdd;functional_1_1/sequential_1/conv1d_1_2/convolution/Squeeze;functional_1_1/sequential_1/conv1d_1_2/Squeeze;functional_1_1/sequential_1/conv1d_1_2/convolution1_prequant`). Reads arena 541..3733, writes 541..1693; in place: a stored row never reaches input a later row reads (out_channels <= stride * in_channels).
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
const CONV3_IN_LEN: usize = 32;
const CONV3_IN_CHANNELS: usize = 36;
const CONV3_OUT_LEN: usize = 15;
const CONV3_KERNEL: usize = 4;
const CONV3_STRIDE: usize = 2;
const CONV3_DILATION: usize = 1;
const CONV3_READ_AT: usize = 541;
const CONV3_WRITE_AT: usize = 3013;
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
    -22789, -77668, -157368, -15456, -5268, 37339, 126688, -98072, 35890, 112303, 29764, 23690,
    11426, 43871, -169479, 65768, -71046, -10502, -227990, -131660, 108254, 112, -101268, -82777,
    -220288, 189750, -160234, -77309, -57071, 56674, 66565, 239451, -177565, 3245, 104602, -39311,
    -128244, -81268, 104538, -56275, -42230, -22247, -30906, -35693, -26034, 46143, 97869, -3876,
];
/// Requantization multipliers (Q31) and shifts per output channel: s_in s_w[c] / s_out.
const CONV3_MULTIPLIER: [i32; CONV3_OUT_CHANNELS] = [
    1590684973, 1432103180, 1239820987, 1333191336, 1285025991, 1470280279, 1484506967,
    1200637801, 1229537744, 1290013087, 1440581507, 1414567566, 1258953996, 1240771780,
    1216925131, 1305223141, 1212252207, 1300280307, 1151978869, 1385445916, 1272002799,
    1351736322, 1262581429, 1438853295, 1179930646, 1514389093, 1306076871, 1403159895,
    1218656233, 1208922660, 1295565353, 1269647293, 1245790793, 1196120913, 1308760210,
    1182260935, 1355964781, 1232306719, 1229552323, 1210619481, 1261051414, 1324892949,
    1339375756, 1157763349, 1370417248, 1457603702, 1452931172, 1498367339,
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
/// conv3: Conv1d 32x36 -> 15x48, k4 s2 d1, relu (ONNX node `functional_1_1/sequential_1/conv1d_2_1/Relu;functional_1_1/sequential_1/conv1d_2_1/BiasAdd;functional_1_1/sequential_1/conv1d_2_1/convolution/Squeeze;functional_1_1/sequential_1/conv1d_2_1/Squeeze;functional_1_1/sequential_1/conv1d_2_1/convolution1_prequant`). Reads arena 541..1693, writes 3013..3733.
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
const CONV4_IN_LEN: usize = 15;
const CONV4_IN_CHANNELS: usize = 48;
const CONV4_OUT_LEN: usize = 13;
const CONV4_KERNEL: usize = 3;
const CONV4_STRIDE: usize = 1;
const CONV4_DILATION: usize = 1;
const CONV4_READ_AT: usize = 3013;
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
    -32878, -62749, 128666, -110843, 149206, 31185, -57999, 190551, 93360, -88512, 13289, -75890,
    -33767, 95467, 136942, -41446, -69543, -1504, -1210, -260611, 7239, -15179, 75763, -27667,
    -35857, 75075, -4240, 35004, -90994, 121108, 192727, -50702, -13856, 89195, -56904, 67910,
    173333, -142814, -181511, 124927, -273152, -181376, -46346, 8158, 211757, -38053, -79694,
    113150, -40231, -48302, 164000, 165758, -26225, 140563, 183688, 195450, -124160, 23465, -31784,
    61714, 107169, -9569, -22535, -45154,
];
/// Requantization multipliers (Q31) and shifts per output channel: s_in s_w[c] / s_out.
const CONV4_MULTIPLIER: [i32; CONV4_OUT_CHANNELS] = [
    1291782306, 1250135126, 1303974686, 1283039008, 1265932579, 1508516749, 1305045493,
    1264776711, 1351473095, 1349241893, 1351619070, 1256671918, 1609379474, 1268392484,
    1860665647, 1438253030, 1382399722, 1576939174, 1261893696, 1239525290, 1227733520,
    1376655506, 1364089544, 1275711836, 1289990128, 1262967384, 1280998096, 1221331179,
    1381006508, 1355049082, 1303915144, 1273340421, 1233050785, 1410771368, 1355629691,
    1334604973, 1326238961, 1200294251, 1212709298, 1233622202, 1212523674, 1232619581,
    1239373004, 1229357359, 1319042947, 1320436162, 1281663628, 1547444313, 1315479719,
    1253103065, 1271142969, 1403366132, 1220633406, 1333974699, 1248364762, 1278991619,
    1228981171, 1483736868, 1376031818, 1287657128, 1336364087, 1318549457, 1253606022,
    1293045049,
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
/// conv4: Conv1d 15x48 -> 13x64, k3 s1 d1, relu (ONNX node `functional_1_1/sequential_1/conv1d_3_1/Relu;functional_1_1/sequential_1/conv1d_3_1/BiasAdd;functional_1_1/sequential_1/conv1d_3_1/convolution/Squeeze;functional_1_1/sequential_1/conv1d_3_1/Squeeze;functional_1_1/sequential_1/conv1d_3_1/convolution1_prequant`). Reads arena 3013..3733, writes 0..832.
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
const CONV5_IN_LEN: usize = 13;
const CONV5_IN_CHANNELS: usize = 64;
const CONV5_OUT_LEN: usize = 11;
const CONV5_KERNEL: usize = 3;
const CONV5_STRIDE: usize = 1;
const CONV5_DILATION: usize = 1;
const CONV5_READ_AT: usize = 0;
const CONV5_WRITE_AT: usize = 3029;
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
    -79579, 72919, 56468, 1778, -12343, -201216, -243320, -133120, -54702, -71328, -12872, -27111,
    -35391, 44155, -166408, 12215, -9507, -96050, 102302, -87548, -95779, 100952, -79555, 9156,
    110497, 77186, 179914, 20120, -59467, 13550, 62554, 34467, -161792, 30863, -142176, 308154,
    50081, -31791, 54243, -225024, -181516, 58085, -134399, -29027, -9452, -115729, -144238, 75536,
    50837, 44072, 23963, -198881, 83244, 16334, 6024, 177916, 91537, -25642, -18371, 204908, -23414,
    -131335, -116169, -29374,
];
/// Requantization multipliers (Q31) and shifts per output channel: s_in s_w[c] / s_out.
const CONV5_MULTIPLIER: [i32; CONV5_OUT_CHANNELS] = [
    1473731937, 1475590910, 1567032614, 1765142742, 1641360421, 1420496782, 1476985012,
    1489593266, 1540086943, 1554414845, 1466158251, 1453042819, 1894563828, 1684607316,
    1864283865, 1620927355, 1671156653, 1599437626, 1609705727, 1619539030, 1442199237,
    1818770047, 1426613670, 1425040229, 1434114805, 1516718022, 1534762340, 1462276684,
    1574417701, 1440496751, 1514315851, 1796184236, 1434545184, 1561866196, 1583969126,
    1478419722, 1103286850, 1696946435, 1474496697, 1430579172, 1467881297, 1521169463,
    1504979191, 1822728753, 1560362843, 1718260139, 1581791915, 1556813617, 1949159613,
    1702329317, 1703999691, 1474108965, 1581981023, 1927701657, 1411610550, 1807576284,
    1566759571, 1510093616, 1578829554, 1504049450, 1415410646, 1538389383, 1466532730,
    1436967744,
];
const CONV5_SHIFT: [i32; CONV5_OUT_CHANNELS] = [
    -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9,
    -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -8, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9,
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
/// conv5: Conv1d 13x64 -> 11x64, k3 s1 d1, relu (ONNX node `functional_1_1/sequential_1/conv1d_4_1/Relu;functional_1_1/sequential_1/conv1d_4_1/BiasAdd;functional_1_1/sequential_1/conv1d_4_1/convolution/Squeeze;functional_1_1/sequential_1/conv1d_4_1/Squeeze;functional_1_1/sequential_1/conv1d_4_1/convolution1_prequant`). Reads arena 0..832, writes 3029..3733.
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
const DENSE1_IN_FEATURES: usize = 704;
const DENSE1_READ_AT: usize = 3029;
const DENSE1_WRITE_AT: usize = 0;
const DENSE1_OUT_CHANNELS: usize = 100;
const DENSE1_ROW_LEN: usize = 704;
/// Byte offset of the weights in [`WEIGHTS`]: `[out_channel][row]` int8 (read `w as i8`),
/// symmetric per output channel.
const DENSE1_WEIGHT_AT: usize = 35568;
static DENSE1_WEIGHT: &[u8] = weights(
    DENSE1_WEIGHT_AT,
    DENSE1_OUT_CHANNELS * DENSE1_ROW_LEN,
);
/// int32 biases at scale s_in * s_w[c], the input zero point folded in.
static DENSE1_BIAS: [i32; DENSE1_OUT_CHANNELS] = [
    -55287, -110351, -175803, 41600, 177124, 73282, -10670, -105250, 8842, 149346, -417620, 146465,
    -316082, 287780, -216309, 68383, 62486, -35293, -272828, 226082, -478987, 134281, 244269,
    -172823, -36320, -208469, 230570, 281374, -145622, -183003, 175238, 144718, 92308, -103905,
    -21820, -181113, -66669, -247178, 113184, -457856, 138955, 261065, 193601, -202743, -206020,
    -300533, 58936, -113905, 182032, 149596, 504511, -104143, -83687, -195282, -85767, 60651, 20216,
    54248, -119514, 25267, 140647, 170671, 26944, 338108, 25351, 149682, -333175, 173912, 217788,
    -12973, -49463, 125201, -189667, -45344, 177679, 125239, 65660, 93983, 339463, 132059, -217625,
    -131734, 121057, 169374, 51481, -460562, 56430, -55959, 91396, -194432, 249459, -163730, 8223,
    82448, 174251, 172664, -280082, 26745, -117915, -50368,
];
/// Requantization factors s_in s_w[c] / s_out per output channel as the exact f64
/// values `mantissa * 2^-shift` (see [`requantize_f64`]).
static DENSE1_SCALE_MANTISSA: [u64; DENSE1_OUT_CHANNELS] = [
    6331276259536919, 4890693678964842, 5192126974305901, 4633213671070949,
    6889616348957443, 5792651781694797, 6625451100699033, 7182698463993094,
    6135609465419252, 5299232035200043, 4801400809730964, 6337680263144463,
    4641005162384755, 6160097748299183, 4912495295569516, 8045816855670377,
    6666673169513404, 5864925252559287, 4703668848843317, 6334906878887565,
    5326551779517237, 6598842205157954, 5927308497838687, 6783486268673407,
    5556568043509742, 5117509333414748, 6542725726313317, 5968486014295518,
    7143622864118801, 7901161715358799, 6230904571464996, 6410066706058431,
    6770768957329027, 6073114839246001, 6442930434367074, 6287976141474408,
    6029954742878617, 5676379675447785, 5602679733564185, 4639278758530060,
    5585369551504065, 6430812590904958, 6571576560132060, 6787780797709188,
    5277470595274936, 4684255954622846, 5986376570370385, 6015113636561837,
    6111397645829417, 5555841680966269, 6249577578319168, 4661511578309502,
    5976472422173563, 4856714152773152, 6946521643203892, 6576745826973480,
    6256108476587921, 8123085759624099, 6417715391154763, 5897457224919816,
    8676827011495284, 5708728664911273, 5792265926455384, 7158764301060074,
    5282632701916038, 7537290677658133, 5388384882738793, 6321595668705614,
    6446434954634324, 5375783725755144, 6394033028599628, 6492107485735868,
    5891888975805063, 7276260801561637, 8209331168044423, 6684584012822508,
    4636508158795509, 6378813227243753, 5393360426382694, 6246611664231470,
    4858809704733184, 6237259647037026, 5135247536338382, 6096653997794756,
    5491479435876475, 5060365763613238, 8267880921630805, 6508817006547005,
    6131336019195522, 4646931421515458, 5937508203193121, 5464236067029350,
    5396376859661531, 4781577795147777, 7481333712165047, 5497293916324420,
    6578411766914371, 4899073500071526, 6324336434272169, 4733095680998834,
];
static DENSE1_SCALE_SHIFT: [u32; DENSE1_OUT_CHANNELS] = [
    62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62,
    62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62,
    62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62,
    62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62,
    62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62,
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
/// dense1: Dense 704 -> 100, relu (ONNX node `functional_1_1/sequential_1/dense_1/MatMul;functional_1_1/sequential_1/dense_1/Relu;functional_1_1/sequential_1/dense_1/BiasAdd_prequant_Gemm__16`). Reads arena 3029..3733, writes 0..100.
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
const DENSE2_WRITE_AT: usize = 3683;
const DENSE2_OUT_CHANNELS: usize = 50;
const DENSE2_ROW_LEN: usize = 100;
/// Byte offset of the weights in [`WEIGHTS`]: `[out_channel][row]` int8 (read `w as i8`),
/// symmetric per output channel.
const DENSE2_WEIGHT_AT: usize = 105968;
static DENSE2_WEIGHT: &[u8] = weights(
    DENSE2_WEIGHT_AT,
    DENSE2_OUT_CHANNELS * DENSE2_ROW_LEN,
);
/// int32 biases at scale s_in * s_w[c], the input zero point folded in.
static DENSE2_BIAS: [i32; DENSE2_OUT_CHANNELS] = [
    -26219, 15826, 71566, 77808, -5495, 57380, 222295, -45382, 26401, 42091, -35359, 90162, -12911,
    42946, -59862, -53144, -26396, 94968, -81280, 33156, 601, -1724, 55487, 108053, -2755, -31726,
    1287, -141171, -123591, 9350, 275, -96089, 90913, -47025, -82048, -64450, 45977, -86208, 10732,
    28186, -153708, 69317, -96411, -64922, -116763, 48212, 152119, -5377, -17651, 3464,
];
/// Requantization factors s_in s_w[c] / s_out per output channel as the exact f64
/// values `mantissa * 2^-shift` (see [`requantize_f64`]).
static DENSE2_SCALE_MANTISSA: [u64; DENSE2_OUT_CHANNELS] = [
    8195471492064589, 8487593756576867, 8162233992229019, 8680144957751950,
    8204070811170983, 8335603374118794, 4518238084261911, 8743154156330152,
    4835455122354945, 4637284293201188, 8696811058039528, 7948869536300288,
    8289276879204591, 8323866631808679, 5035081514174952, 8672075101871429,
    8236914134551518, 8439517142799908, 8257698487131397, 4791387301573879,
    8554949965078060, 8415974784914525, 8279130371391698, 8448968768562585,
    8653674256217779, 8230835453961794, 4523776232708148, 8354219448726050,
    8465490972921180, 5207113401853026, 8289375884523250, 8373835415557777,
    8630492253094721, 8227918794170488, 8235448117907522, 8369169251843580,
    8506563421607906, 8177244059453560, 8295963735323222, 8268414429261547,
    8601839129970977, 8393472290344997, 8310346563882965, 4896839034863481,
    8462642571455161, 9002199420312265, 8424244496251967, 4674243409114553,
    8377424204624204, 8657005385479746,
];
static DENSE2_SCALE_SHIFT: [u32; DENSE2_OUT_CHANNELS] = [
    62, 62, 62, 62, 62, 62, 61, 62, 61, 61, 62, 62, 62, 62, 61, 62, 62, 62, 62, 61, 62,
    62, 62, 62, 62, 62, 61, 62, 62, 61, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62,
    62, 61, 62, 62, 62, 61, 62, 62,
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
/// dense2: Dense 100 -> 50, relu (ONNX node `functional_1_1/sequential_1/dense_1_2/MatMul;functional_1_1/sequential_1/dense_1_2/Relu;functional_1_1/sequential_1/dense_1_2/BiasAdd_prequant_Gemm__18`). Reads arena 0..100, writes 3683..3733.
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
const DENSE3_READ_AT: usize = 3683;
const DENSE3_WRITE_AT: usize = 0;
const DENSE3_OUT_CHANNELS: usize = 10;
const DENSE3_ROW_LEN: usize = 50;
/// Byte offset of the weights in [`WEIGHTS`]: `[out_channel][row]` int8 (read `w as i8`),
/// symmetric per output channel.
const DENSE3_WEIGHT_AT: usize = 110968;
static DENSE3_WEIGHT: &[u8] = weights(
    DENSE3_WEIGHT_AT,
    DENSE3_OUT_CHANNELS * DENSE3_ROW_LEN,
);
/// int32 biases at scale s_in * s_w[c], the input zero point folded in.
static DENSE3_BIAS: [i32; DENSE3_OUT_CHANNELS] = [
    -7476, -560, -123978, -26839, 92218, 3815, -41579, -3881, 68510, 111101,
];
/// Requantization factors s_in s_w[c] / s_out per output channel as the exact f64
/// values `mantissa * 2^-shift` (see [`requantize_f64`]).
static DENSE3_SCALE_MANTISSA: [u64; DENSE3_OUT_CHANNELS] = [
    5889596149706043, 5863238965371258, 5877709221028992, 6176997866426706,
    5792329824976145, 6161059661572680, 6225162306517418, 6124415849330765,
    5844028766012364, 6161669247658683,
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
/// dense3: Dense 50 -> 10, relu (ONNX node `functional_1_1/sequential_1/dense_2_1/MatMul;functional_1_1/sequential_1/dense_2_1/Relu;functional_1_1/sequential_1/dense_2_1/BiasAdd_prequant_Gemm__20`). Reads arena 3683..3733, writes 0..10.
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
const DENSE4_WRITE_AT: usize = 3731;
const DENSE4_OUT_CHANNELS: usize = 2;
const DENSE4_ROW_LEN: usize = 10;
/// Byte offset of the weights in [`WEIGHTS`]: `[out_channel][row]` int8 (read `w as i8`),
/// symmetric per output channel.
const DENSE4_WEIGHT_AT: usize = 111468;
static DENSE4_WEIGHT: &[u8] = weights(
    DENSE4_WEIGHT_AT,
    DENSE4_OUT_CHANNELS * DENSE4_ROW_LEN,
);
/// int32 biases at scale s_in * s_w[c], the input zero point folded in.
static DENSE4_BIAS: [i32; DENSE4_OUT_CHANNELS] = [-26988, 36821];
/// Requantization factors s_in s_w[c] / s_out per output channel as the exact f64
/// values `mantissa * 2^-shift` (see [`requantize_f64`]).
static DENSE4_SCALE_MANTISSA: [u64; DENSE4_OUT_CHANNELS] = [
    7449994334858668, 7171139468942854,
];
static DENSE4_SCALE_SHIFT: [u32; DENSE4_OUT_CHANNELS] = [61, 61];
const DENSE4_OUTPUT_ZERO_POINT: i32 = -88;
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
/// dense4: Dense 10 -> 2, tanh (ONNX node `functional_1_1/sequential_1/dense_3_1/MatMul;functional_1_1/sequential_1/dense_3_1/BiasAdd_prequant_Gemm__22`). Reads arena 0..10, writes 3731..3733.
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
