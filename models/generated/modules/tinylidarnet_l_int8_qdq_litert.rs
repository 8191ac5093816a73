//! tinylidarnet_l_int8_qdq.onnx compiled to int8 by tinylidar-compile 0.1.0: do not edit by hand.
//!
//! - Source model: `tinylidarnet_l_int8_qdq.onnx`, sha256 `b349089eaa83d6d164db6c571afdd9788535542aeb5bc9b6eb604b3aec39dcda`
//! - Input: 1081 positions x 1 channels, channels-last (`[position][channel]`); output: 2 values
//! - Parameters: 220,686; multiply-accumulates per inference: 1,546,960
//! - RAM: 7,513 B of scratch (the caller's [`Scratch`]) + 4324 B input + 8 B output (f32), + a 64 B row buffer on the stack
//! - Flash: 225,968 B of constants plus code; the weight matrices (220,288 B) are in `tinylidarnet_l_int8_qdq_litert.weights.bin` (sha256 `2c27e415aff8914801865fd95312335d8f0f7296ff4a2445f0b38001d60f90cd`), next to this file
//! - Input `serving_default_scan:0` quantized `q = clamp(round(x / 3.9215688e-2) - 128, -128, 127)` (round half away from zero); output `StatefulPartitionedCall_1:0_prequant`
//! - Scales: the pre-quantized model's own scales and zero points, integer results as LiteRT's reference kernels (BUILTIN_REF); the output is int8 at scale 9.420926e-3, zero point -87, then tanh by the model's own int8 table (`TANH_INT8`, output scale 7.8125e-3, zero point 0), dequantized to f32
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
//! | conv1 | Conv1d k10 s4 relu | 1081x1 | 268x24 | 264 | 64320 | 528 | 3.244514e-2 | -128 | 0..1081 | 1081..7513 | no |
//! | conv2 | Conv1d k8 s4 relu | 268x24 | 66x36 | 6948 | 456192 | 7344 | 3.118348e-2 | -128 | 1081..7513 | 1081..3457 | yes |
//! | conv3 | Conv1d k4 s2 relu | 66x36 | 32x48 | 6960 | 221184 | 7488 | 2.8702416e-2 | -128 | 1081..3457 | 5977..7513 | no |
//! | conv4 | Conv1d k3 s1 relu | 32x48 | 30x64 | 9280 | 276480 | 9984 | 1.6940659e-2 | -128 | 5977..7513 | 0..1920 | no |
//! | conv5 | Conv1d k3 s1 relu | 30x64 | 28x64 | 12352 | 344064 | 13056 | 1.2558399e-2 | -128 | 0..1920 | 5721..7513 | no |
//! | dense1 | Dense relu | 1792 | 100 | 179300 | 179200 | 180800 | 7.312728e-3 | -128 | 5721..7513 | 0..100 | no |
//! | dense2 | Dense relu | 100 | 50 | 5050 | 5000 | 5800 | 6.762993e-3 | -128 | 0..100 | 7463..7513 | no |
//! | dense3 | Dense relu | 50 | 10 | 510 | 500 | 660 | 7.040405e-3 | -128 | 7463..7513 | 0..10 | no |
//! | dense4 | Dense tanh | 10 | 2 | 22 | 20 | 52 | 9.420926e-3 | -87 | 0..10 | 7511..7513 | no |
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
pub const SOURCE_MODEL: &str = "tinylidarnet_l_int8_qdq.onnx";
/// sha256 of the ONNX model's bytes.
pub const SOURCE_SHA256: &str = "b349089eaa83d6d164db6c571afdd9788535542aeb5bc9b6eb604b3aec39dcda";
/// `"int8"` or `"fp32"`: which arithmetic [`predict`] runs (drivers report it).
pub const PRECISION: &str = "int8";
/// Scan positions the model takes.
pub const INPUT_LEN: usize = 1081;
/// Values per scan position (1 for a plain range scan).
pub const INPUT_CHANNELS: usize = 1;
/// Values [`predict`] returns.
pub const OUTPUT_LEN: usize = 2;
/// Trainable parameters of the (float) model.
pub const PARAMS: usize = 220686;
/// Multiply-accumulates per inference.
pub const MACS: usize = 1546960;
/// Bytes of weights, biases and requantization constants in flash.
pub const WEIGHT_BYTES: usize = 225968;
/// Bytes of [`Scratch`], the only RAM the model needs besides its input and output.
pub const SCRATCH_BYTES: usize = core::mem::size_of::<Scratch>();
/// Bytes of the activation arena ([`Scratch`]).
pub const ARENA_BYTES: usize = 7513;
/// The input quantization: `q = round(x / INPUT_QUANT_SCALE) + INPUT_ZERO_POINT`.
pub const INPUT_QUANT_SCALE: f32 = 0.039215688;
pub const INPUT_ZERO_POINT: i32 = -128;
/// The int8 output's real value is `OUTPUT_QUANT_SCALE * (q - OUTPUT_ZERO_POINT)` (before tanh).
pub const OUTPUT_QUANT_SCALE: f32 = 0.009420926;
pub const OUTPUT_ZERO_POINT: i32 = -87;
/// Where the quantized input and the int8 outputs live in the arena.
const INPUT_AT: usize = 0;
const OUTPUT_AT: usize = 7511;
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
    -12063, -11795, -11525, -11254, -10981, -10706, -10429, -10151, -9871, -9589, -9306, -9022,
    -8736, -8448, -8160, -7869, -7578, -7285, -6991, -6696, -6399, -6102, -5803, -5504, -5203,
    -4902, -4600, -4297, -3993, -3689, -3384, -3078, -2772, -2465, -2158, -1850, -1542, -1234, -926,
    -617, -309, 0, 309, 617, 926, 1234, 1542, 1850, 2158, 2465, 2772, 3078, 3384, 3689, 3993, 4297,
    4600, 4902, 5203, 5504, 5803, 6102, 6399, 6696, 6991, 7285, 7578, 7869, 8160, 8448, 8736, 9022,
    9306, 9589, 9871, 10151, 10429, 10706, 10981, 11254, 11525, 11795, 12063, 12328, 12592, 12855,
    13115, 13373, 13629, 13884, 14136, 14386, 14634, 14880, 15124, 15366, 15606, 15844, 16079,
    16312, 16543, 16772, 16999, 17224, 17446, 17666, 17884, 18099, 18313, 18524, 18733, 18940,
    19144, 19346, 19546, 19744, 19939, 20133, 20324, 20513, 20699, 20884, 21066, 21246, 21424,
    21599, 21773, 21944, 22113, 22280, 22445, 22608, 22769, 22927, 23084, 23238, 23391, 23541,
    23689, 23836, 23980, 24122, 24263, 24401, 24538, 24673, 24805, 24936, 25065, 25192, 25318,
    25441, 25563, 25683, 25801, 25917, 26032, 26145, 26256, 26366, 26474, 26580, 26685, 26788,
    26890, 26990, 27088, 27185, 27281, 27375, 27467, 27558, 27648, 27736, 27823, 27908, 27993,
    28075, 28157, 28237, 28316, 28393, 28469, 28545, 28618, 28691, 28762, 28833, 28902, 28970,
    29037, 29102, 29167, 29231, 29293, 29354, 29415, 29474, 29533, 29590, 29647, 29702, 29757,
    29810, 29863, 29915, 29966, 30016, 30065, 30114, 30161, 30208, 30254, 30299, 30343, 30387,
    30430, 30472, 30513, 30554, 30594, 30633, 30672, 30710, 30747, 30783, 30819, 30855, 30889,
    30923, 30957, 30990, 31022, 31054, 31085, 31115, 31145, 31175, 31204, 31233, 31261, 31288,
    31315, 31341, 31368, 31393, 31418, 31443, 31467, 31491, 31514, 31537, 31560, 31582, 31604,
    31625,
];
/// The source model's own int8 quantization of the tanh output:
/// `real = ACTIVATION_OUTPUT_SCALE * (q - ACTIVATION_OUTPUT_ZERO_POINT)`.
pub const ACTIVATION_OUTPUT_SCALE: f32 = 0.0078125;
pub const ACTIVATION_OUTPUT_ZERO_POINT: i32 = 0;
/// The int8 tanh output for every int8 output code (`TANH_INT8[q + 128]`): the table TFLite's
/// int8 TANH builds (`LUTPopulateInt8`, f32 arithmetic, rounding half away from zero).
static TANH_INT8: [i8; 256] = [
    -47, -46, -45, -44, -43, -42, -41, -40, -39, -37, -36, -35, -34, -33, -32, -31, -30, -28, -27,
    -26, -25, -24, -23, -22, -20, -19, -18, -17, -16, -14, -13, -12, -11, -10, -8, -7, -6, -5, -4,
    -2, -1, 0, 1, 2, 4, 5, 6, 7, 8, 10, 11, 12, 13, 14, 16, 17, 18, 19, 20, 22, 23, 24, 25, 26, 27,
    28, 30, 31, 32, 33, 34, 35, 36, 37, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53,
    54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 66, 67, 68, 69, 70, 71, 72, 72, 73, 74, 75,
    76, 76, 77, 78, 79, 79, 80, 81, 82, 82, 83, 84, 84, 85, 86, 86, 87, 88, 88, 89, 90, 90, 91, 91,
    92, 93, 93, 94, 94, 95, 95, 96, 96, 97, 97, 98, 98, 99, 99, 100, 100, 101, 101, 102, 102, 103,
    103, 103, 104, 104, 105, 105, 105, 106, 106, 107, 107, 107, 108, 108, 108, 109, 109, 109, 110,
    110, 110, 111, 111, 111, 112, 112, 112, 112, 113, 113, 113, 113, 114, 114, 114, 114, 115, 115,
    115, 115, 116, 116, 116, 116, 116, 117, 117, 117, 117, 117, 118, 118, 118, 118, 118, 119, 119,
    119, 119, 119, 119, 120, 120, 120, 120, 120, 120, 120, 121, 121, 121, 121, 121, 121, 121, 121,
    122, 122, 122, 122, 122, 122, 122, 122, 122, 123, 123, 123, 123, 123, 123, 123, 123, 123, 123,
    123, 124,
];
/// Beams of the scan the model takes. Default: the model carries no `tinylidar.scan.beams`.
pub const SCAN_BEAMS: usize = 1081;
/// The model takes every n-th beam of a 1081-beam Hokuyo UST-10LX scan. Default: the model carries no `tinylidar.scan.decimation`.
pub const SCAN_DECIMATION: usize = 1;
/// Angle of the first beam. Default: the model carries no `tinylidar.scan.angle_min_rad`.
pub const SCAN_ANGLE_MIN_RAD: f32 = -2.3561945;
/// Angle between the model's beams. Default: the model carries no `tinylidar.scan.angle_increment_rad`.
pub const SCAN_ANGLE_INCREMENT_RAD: f32 = 0.004363323;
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
pub const WEIGHTS_FILE: &str = "tinylidarnet_l_int8_qdq_litert.weights.bin";
/// sha256 of [`WEIGHTS_FILE`]'s bytes.
pub const WEIGHTS_SHA256: &str = "2c27e415aff8914801865fd95312335d8f0f7296ff4a2445f0b38001d60f90cd";
/// Bytes of [`WEIGHTS_FILE`].
pub const WEIGHTS_LEN: usize = 220288;
/// The weight matrices of every layer, one after another (each layer's `*_WEIGHT_AT`), in
/// flash. A file of another length does not compile.
static WEIGHTS: [u8; WEIGHTS_LEN] = *include_bytes!(
    "tinylidarnet_l_int8_qdq_litert.weights.bin"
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
const CONV1_IN_LEN: usize = 1081;
const CONV1_IN_CHANNELS: usize = 1;
const CONV1_OUT_LEN: usize = 268;
const CONV1_KERNEL: usize = 10;
const CONV1_STRIDE: usize = 4;
const CONV1_DILATION: usize = 1;
const CONV1_READ_AT: usize = 0;
const CONV1_WRITE_AT: usize = 1081;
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
    1495, 7595, 84289, 27107, 11179, -75648, 24973, 11193, 21513, 950, 45633, 483, 5296, 28185,
    42241, 46749, 30882, 8536, 10428, 12224, -17439, -9854, -18354, -1472,
];
/// Requantization multipliers (Q31) and shifts per output channel: s_in s_w[c] / s_out.
const CONV1_MULTIPLIER: [i32; CONV1_OUT_CHANNELS] = [
    1574467940, 1452431887, 1664388542, 1578357675, 1537962729, 1351809796, 1582088057,
    1638830965, 1217489719, 1372662778, 1455295890, 1582286087, 1595537516, 1687213620,
    1557968516, 1652884724, 1555431416, 1654522336, 1547817178, 1602184040, 1305324977,
    1307918855, 1412036942, 1321041411,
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
/// conv1: Conv1d 1081x1 -> 268x24, k10 s4 d1, relu (ONNX node `functional_1_1/sequential_1/conv1d_1/Relu;functional_1_1/sequential_1/conv1d_1/BiasAdd;functional_1_1/sequential_1/conv1d_1/convolution/Squeeze;functional_1_1/sequential_1/conv1d_1/Squeeze;functional_1_1/sequential_1/conv1d_1/convolution1_prequant`). Reads arena 0..1081, writes 1081..7513.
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
const CONV2_IN_LEN: usize = 268;
const CONV2_IN_CHANNELS: usize = 24;
const CONV2_OUT_LEN: usize = 66;
const CONV2_KERNEL: usize = 8;
const CONV2_STRIDE: usize = 4;
const CONV2_DILATION: usize = 1;
const CONV2_READ_AT: usize = 1081;
const CONV2_WRITE_AT: usize = 1081;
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
    253148, 249941, 144323, 171047, -51081, -92648, -324868, -49239, 24037, -5630, 167255, 89196,
    325003, 155195, 470693, -33211, 27324, -141940, -44438, 131303, 177293, 157042, 277326, 132902,
    198571, -185153, 102586, 124814, 145893, 116040, 185173, -38244, 467839, 141880, 124522, -88098,
];
/// Requantization multipliers (Q31) and shifts per output channel: s_in s_w[c] / s_out.
const CONV2_MULTIPLIER: [i32; CONV2_OUT_CHANNELS] = [
    2133842859, 1220883765, 1196727663, 1208138821, 1135874946, 2005154861, 2009975933,
    1095615198, 1238877417, 1147158652, 2019846745, 1182816473, 2046528582, 2027854652,
    1092611151, 1121469263, 1213988300, 2092815003, 2146243535, 2028695543, 1243564511,
    1457834263, 1222294261, 1135400563, 1136396341, 2133245685, 2024148953, 1202861612,
    1115621382, 2081076225, 1104810261, 2043014660, 2074608663, 2028171618, 1091124743,
    1096938796,
];
const CONV2_SHIFT: [i32; CONV2_OUT_CHANNELS] = [
    -10, -9, -9, -9, -9, -10, -10, -9, -9, -9, -10, -9, -10, -10, -9, -9, -9, -10, -10, -10, -9, -9,
    -9, -9, -9, -10, -10, -9, -9, -10, -9, -10, -10, -10, -9, -9,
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
/// conv2: Conv1d 268x24 -> 66x36, k8 s4 d1, relu (ONNX node `functional_1_1/sequential_1/conv1d_1_2/Relu;functional_1_1/sequential_1/conv1d_1_2/BiasAdd;functional_1_1/sequential_1/conv1d_1_2/convolution/Squeeze;functional_1_1/sequential_1/conv1d_1_2/Squeeze;functional_1_1/sequential_1/conv1d_1_2/convolution1_prequant`). Reads arena 1081..7513, writes 1081..3457; in place: a stored row never reaches input a later row reads (out_channels <= stride * in_channels).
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
const CONV3_IN_LEN: usize = 66;
const CONV3_IN_CHANNELS: usize = 36;
const CONV3_OUT_LEN: usize = 32;
const CONV3_KERNEL: usize = 4;
const CONV3_STRIDE: usize = 2;
const CONV3_DILATION: usize = 1;
const CONV3_READ_AT: usize = 1081;
const CONV3_WRITE_AT: usize = 5977;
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
    -20621, -14883, -139599, -14837, 86460, -1207, 91371, -96553, 7827, 182714, -8915, 106582,
    114127, -2173, -194432, 46683, -62648, -38439, -260530, -133740, 74673, 53183, -47062, -32944,
    -220288, 244789, -132911, -45289, -35419, -21116, 62131, 250665, -140802, 1319, 176888, -2843,
    -116713, 23638, 84662, -87697, -42554, -44320, -44941, -100505, -39046, 39979, 45056, 65142,
];
/// Requantization multipliers (Q31) and shifts per output channel: s_in s_w[c] / s_out.
const CONV3_MULTIPLIER: [i32; CONV3_OUT_CHANNELS] = [
    1306785071, 1598117147, 1393022685, 1350707879, 1515489785, 1373298898, 1272175269,
    1298667602, 1345531206, 1450287614, 1432206038, 1436963433, 1321230529, 1350829005,
    1255692100, 1370235308, 1280323055, 1313604235, 1222789176, 1287990512, 1386891891,
    1260624438, 1317932755, 1397508348, 1249296110, 1340701915, 1351173606, 1442834734,
    1271234499, 1262799267, 1297273342, 1336582687, 1433552599, 1352690938, 1338087225,
    1242812786, 1422575131, 1340426706, 1279849541, 1323733967, 1350197791, 1453375401,
    1383801322, 1331281690, 1288903053, 1319247748, 1461325437, 1328362310,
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
/// conv3: Conv1d 66x36 -> 32x48, k4 s2 d1, relu (ONNX node `functional_1_1/sequential_1/conv1d_2_1/Relu;functional_1_1/sequential_1/conv1d_2_1/BiasAdd;functional_1_1/sequential_1/conv1d_2_1/convolution/Squeeze;functional_1_1/sequential_1/conv1d_2_1/Squeeze;functional_1_1/sequential_1/conv1d_2_1/convolution1_prequant`). Reads arena 1081..3457, writes 5977..7513.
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
const CONV4_IN_LEN: usize = 32;
const CONV4_IN_CHANNELS: usize = 48;
const CONV4_OUT_LEN: usize = 30;
const CONV4_KERNEL: usize = 3;
const CONV4_STRIDE: usize = 1;
const CONV4_DILATION: usize = 1;
const CONV4_READ_AT: usize = 5977;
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
    49577, -106946, 116643, -110788, 92261, -6379, -80771, 164741, 136987, -91677, -18611, -34678,
    -49533, 106909, 135882, -40694, -104213, 1879, -2210, -165583, 80449, 23247, 117595, -6089,
    -50218, 83855, 92790, 9099, -123070, 127329, 192381, -15689, 9789, 140287, -137875, 106877,
    206587, -63790, -181771, 117863, -273152, -181376, 2583, 123067, 160083, 458, -22200, 165426,
    -96042, -16715, 159533, 93433, 35822, 152517, 178482, 211974, -130329, 44340, -72800, -4065,
    99932, 13958, -6350, -135424,
];
/// Requantization multipliers (Q31) and shifts per output channel: s_in s_w[c] / s_out.
const CONV4_MULTIPLIER: [i32; CONV4_OUT_CHANNELS] = [
    2054085793, 1143443601, 1086376608, 1183066276, 2140556146, 1959115465, 2097381368,
    2112547473, 1991123859, 1924151576, 1082975013, 1188754650, 1117146461, 2106737544,
    1472115237, 1941874137, 1152993658, 1127889950, 1998923997, 1085940050, 2129749764,
    2041979714, 2050530004, 2065545168, 1954656198, 2017576060, 2115528992, 1935850592,
    2075522241, 2064430894, 2045750421, 1975136686, 1936747997, 2080775684, 1996186890,
    2048731290, 2052935735, 2021165898, 1916614500, 1075010053, 1916682380, 1948448747,
    1085919881, 2135816900, 2075676869, 1148512487, 1991194992, 1173810619, 1129575025,
    2058673881, 2103913472, 1077175276, 1984806021, 1966057018, 1987949542, 1975201313,
    1934463496, 2079113164, 2120981304, 1957347763, 2030923933, 2054724257, 1306170086,
    1937744295,
];
const CONV4_SHIFT: [i32; CONV4_OUT_CHANNELS] = [
    -9, -8, -8, -8, -9, -9, -9, -9, -9, -9, -8, -8, -8, -9, -8, -9, -8, -8, -9, -8, -9, -9, -9, -9,
    -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -8, -9, -9, -8, -9, -9, -8, -9, -8,
    -8, -9, -9, -8, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -8, -9,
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
/// conv4: Conv1d 32x48 -> 30x64, k3 s1 d1, relu (ONNX node `functional_1_1/sequential_1/conv1d_3_1/Relu;functional_1_1/sequential_1/conv1d_3_1/BiasAdd;functional_1_1/sequential_1/conv1d_3_1/convolution/Squeeze;functional_1_1/sequential_1/conv1d_3_1/Squeeze;functional_1_1/sequential_1/conv1d_3_1/convolution1_prequant`). Reads arena 5977..7513, writes 0..1920.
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
const CONV5_IN_LEN: usize = 30;
const CONV5_IN_CHANNELS: usize = 64;
const CONV5_OUT_LEN: usize = 28;
const CONV5_KERNEL: usize = 3;
const CONV5_STRIDE: usize = 1;
const CONV5_DILATION: usize = 1;
const CONV5_READ_AT: usize = 0;
const CONV5_WRITE_AT: usize = 5721;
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
    -23546, 147758, 21187, 14448, -68735, -201216, -266112, -152596, -140174, -11108, -24671,
    -26970, -91408, 95353, -136697, -44954, -20931, -101242, 147687, -8916, -32141, 111928, 8155,
    -66314, 142804, 78861, 183962, 36870, -15686, 44516, 44348, -33046, -161792, -21685, -183964,
    289259, 33435, 15769, 38903, -225024, -76549, 35562, -82009, 7753, -40342, -121642, -192000,
    87897, 112848, 77273, -5099, -235520, 65638, -75639, 10833, 190062, 45824, -5655, -71253,
    187964, 117350, -95364, -97996, 117917,
];
/// Requantization multipliers (Q31) and shifts per output channel: s_in s_w[c] / s_out.
const CONV5_MULTIPLIER: [i32; CONV5_OUT_CHANNELS] = [
    1727365323, 1719502473, 1525082137, 1462642260, 1456073194, 1443544918, 1441812046,
    1591732640, 1480917021, 1957531769, 1524372999, 2028806604, 1462638634, 1596608373,
    1507867888, 1660554931, 1728277515, 1576017992, 1482139840, 1729263264, 1534385709,
    1757185029, 1721482085, 1940730881, 1601859654, 1475951502, 1612839809, 1509760304,
    1499142919, 1501924045, 1495753146, 1911773467, 1457821261, 1553669874, 1651806307,
    1633713362, 1697594998, 1580326346, 1457127663, 1453790899, 1638256023, 1784131234,
    1565368146, 1840915620, 1560924595, 1448720399, 1450936908, 1518320032, 1550787221,
    1836650087, 1507515650, 1452207210, 1716544020, 1612228055, 1453049473, 1567081680,
    1459015072, 1477075901, 1798765685, 1459142326, 1530937748, 1739303772, 1785427780,
    1740917333,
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
/// conv5: Conv1d 30x64 -> 28x64, k3 s1 d1, relu (ONNX node `functional_1_1/sequential_1/conv1d_4_1/Relu;functional_1_1/sequential_1/conv1d_4_1/BiasAdd;functional_1_1/sequential_1/conv1d_4_1/convolution/Squeeze;functional_1_1/sequential_1/conv1d_4_1/Squeeze;functional_1_1/sequential_1/conv1d_4_1/convolution1_prequant`). Reads arena 0..1920, writes 5721..7513.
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
const DENSE1_IN_FEATURES: usize = 1792;
const DENSE1_READ_AT: usize = 5721;
const DENSE1_WRITE_AT: usize = 0;
const DENSE1_OUT_CHANNELS: usize = 100;
const DENSE1_ROW_LEN: usize = 1792;
/// Byte offset of the weights in [`WEIGHTS`]: `[out_channel][row]` int8 (read `w as i8`),
/// symmetric per output channel.
const DENSE1_WEIGHT_AT: usize = 35568;
static DENSE1_WEIGHT: &[u8] = weights(
    DENSE1_WEIGHT_AT,
    DENSE1_OUT_CHANNELS * DENSE1_ROW_LEN,
);
/// int32 biases at scale s_in * s_w[c], the input zero point folded in.
static DENSE1_BIAS: [i32; DENSE1_OUT_CHANNELS] = [
    -52749, -166219, -433784, 370861, 720040, 127949, 256995, -12909, 291301, 255501, -188203,
    455180, -114485, -316266, -321792, 308011, 229197, -260867, -478359, 457750, -265405, -139695,
    198703, -413181, -133918, -580088, -213919, 442827, -439625, 39898, -458904, 173295, -104001,
    187762, 54502, 93224, 191796, -30867, -151927, -827891, 307770, 58157, -484538, 166064, 652487,
    -51268, 270818, -260096, 57762, 284463, 687167, -38820, -107751, -454261, 201211, -74522,
    112305, 535357, 236364, -84128, 86167, -69734, 209492, 333132, 218722, -27318, -731048, 148310,
    277261, 717832, -485509, -21996, -611363, -159700, 446454, -94770, 92660, -207968, 219275,
    383488, -459351, -376726, -147245, 393993, -10987, -834291, 21239, -346652, -227522, -178999,
    141050, 160550, -105647, -441393, -437907, -73385, -725196, 260174, -197229, 315574,
];
/// Requantization factors s_in s_w[c] / s_out per output channel as the exact f64
/// values `mantissa * 2^-shift` (see [`requantize_f64`]).
static DENSE1_SCALE_MANTISSA: [u64; DENSE1_OUT_CHANNELS] = [
    7932812495882535, 7370977692693437, 7113171734993018, 7344653585686487,
    4922371981671010, 4674055112435839, 6761500602989668, 5456302853418139,
    5801125006246975, 7931347458807983, 6626423078331863, 8967767607389504,
    5289653733704417, 6965145366286420, 7019563795015952, 6322577247229150,
    4582530401703549, 5308637903549316, 7732791601825256, 7585474701985157,
    7796114118375730, 7789380848548514, 5341868613907721, 7427595060015043,
    4810911149690754, 4515317100726010, 7132833565158744, 6273351909325552,
    4592037929905418, 6470764502637768, 6133120478282133, 7027204299884930,
    8414108983418228, 5306804993729173, 8010028892983636, 7342290533438485,
    5490002394080137, 5956961064406049, 5447798446888461, 6044737437676673,
    6602630747162998, 6217651918900849, 7176304322256294, 5987223438161864,
    8580963706195276, 6612999411065075, 8637470435097154, 9006929920025520,
    7094476608019656, 5479378339825857, 5173750308178709, 7799348448179081,
    5636992910582042, 5842097640025774, 7183304968264517, 7088900892658833,
    6677490084930500, 7427318924959141, 5540230853655927, 8048225885407536,
    4887478929056207, 5658567402428797, 4621322536626896, 6389312037041370,
    7670461143105000, 7118486989074067, 4592993108262394, 7389530372701401,
    5274224284086663, 4812734378649171, 8937653673513489, 5715146968290330,
    7244059751490495, 6663630317892622, 5479251105643171, 8275734433852560,
    5903964339370008, 5804598591632986, 5933668911093033, 8015771948954296,
    7346073906399731, 4982253643367976, 5708488379396429, 5783747398455195,
    6769400647151588, 7175664002402125, 7480759586654336, 5248749326951117,
    5155505571772319, 7960796640178805, 6517846682152572, 5177057935935129,
    4839164514141694, 7232324242111374, 6936023029247209, 8119619013683676,
    7639249122913195, 5712347355277822, 6102434451577448, 5834027950286940,
];
static DENSE1_SCALE_SHIFT: [u32; DENSE1_OUT_CHANNELS] = [
    63, 62, 63, 62, 62, 61, 62, 62, 62, 62, 62, 63, 62, 62, 63, 62, 62, 62, 63, 62, 62,
    63, 62, 63, 62, 62, 63, 62, 62, 62, 62, 62, 62, 62, 63, 62, 62, 62, 62, 62, 62, 62,
    63, 62, 63, 62, 63, 63, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62,
    62, 62, 62, 62, 62, 62, 62, 62, 62, 63, 62, 62, 63, 62, 62, 62, 63, 63, 62, 62, 62,
    62, 63, 63, 62, 62, 63, 62, 62, 62, 62, 62, 62, 63, 62, 62, 62,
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
/// dense1: Dense 1792 -> 100, relu (ONNX node `functional_1_1/sequential_1/dense_1/MatMul;functional_1_1/sequential_1/dense_1/Relu;functional_1_1/sequential_1/dense_1/BiasAdd_prequant_Gemm__16`). Reads arena 5721..7513, writes 0..100.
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
const DENSE2_WRITE_AT: usize = 7463;
const DENSE2_OUT_CHANNELS: usize = 50;
const DENSE2_ROW_LEN: usize = 100;
/// Byte offset of the weights in [`WEIGHTS`]: `[out_channel][row]` int8 (read `w as i8`),
/// symmetric per output channel.
const DENSE2_WEIGHT_AT: usize = 214768;
static DENSE2_WEIGHT: &[u8] = weights(
    DENSE2_WEIGHT_AT,
    DENSE2_OUT_CHANNELS * DENSE2_ROW_LEN,
);
/// int32 biases at scale s_in * s_w[c], the input zero point folded in.
static DENSE2_BIAS: [i32; DENSE2_OUT_CHANNELS] = [
    -27099, 5998, 69900, 86154, -19514, 45653, 245283, -50169, 30568, 39714, -66249, 93669, -9679,
    39561, -86000, -29125, -56448, 44744, -81280, 18383, 8623, 16859, 76950, 100064, -1109, -19799,
    -8282, -126464, -118141, -44937, 3483, -100603, 93521, -79144, -77814, -34755, 52867, -101924,
    6589, 38847, -212060, 49662, -96885, -93800, -137446, 38968, 158016, -50538, -4751, 6160,
];
/// Requantization factors s_in s_w[c] / s_out per output channel as the exact f64
/// values `mantissa * 2^-shift` (see [`requantize_f64`]).
static DENSE2_SCALE_MANTISSA: [u64; DENSE2_OUT_CHANNELS] = [
    7857262842010355, 7950257781234285, 8006669505782645, 7586818500295133,
    7857012641824297, 8593686744165565, 8331687674623818, 7691135143065892,
    7843688756278134, 8890317350829457, 7884399983768219, 7309213556967331,
    7751768923190117, 8044771917411609, 7868695423133836, 8205369089273539,
    8036357412314379, 7623140485078067, 7795369933803625, 8206160325592788,
    7852854442444410, 7614287694272081, 7761205127422990, 8013903832276035,
    8255872374161353, 8376373079547200, 8247377758563714, 7879974168876098,
    7909832745604354, 7907936216583819, 7884206093136796, 8162754947143321,
    7753105839729539, 7886822455639260, 7774365308903101, 8286042685228154,
    7665222879249053, 7954069415623275, 7816766984053976, 7844230953433071,
    8028252900023075, 8185666550260085, 8057364359258393, 8631144788726028,
    7774034417705763, 7688786396075661, 7780260977324452, 7854746907888837,
    7957520552760428, 8159859939422045,
];
static DENSE2_SCALE_SHIFT: [u32; DENSE2_OUT_CHANNELS] = [
    62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62,
    62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62,
    62, 62, 62, 62, 62, 62, 62, 62,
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
/// dense2: Dense 100 -> 50, relu (ONNX node `functional_1_1/sequential_1/dense_1_2/MatMul;functional_1_1/sequential_1/dense_1_2/Relu;functional_1_1/sequential_1/dense_1_2/BiasAdd_prequant_Gemm__18`). Reads arena 0..100, writes 7463..7513.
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
const DENSE3_READ_AT: usize = 7463;
const DENSE3_WRITE_AT: usize = 0;
const DENSE3_OUT_CHANNELS: usize = 10;
const DENSE3_ROW_LEN: usize = 50;
/// Byte offset of the weights in [`WEIGHTS`]: `[out_channel][row]` int8 (read `w as i8`),
/// symmetric per output channel.
const DENSE3_WEIGHT_AT: usize = 219768;
static DENSE3_WEIGHT: &[u8] = weights(
    DENSE3_WEIGHT_AT,
    DENSE3_OUT_CHANNELS * DENSE3_ROW_LEN,
);
/// int32 biases at scale s_in * s_w[c], the input zero point folded in.
static DENSE3_BIAS: [i32; DENSE3_OUT_CHANNELS] = [
    -2117, -6403, -121532, -34678, 95308, 7704, -43855, -18450, 66105, 110232,
];
/// Requantization factors s_in s_w[c] / s_out per output channel as the exact f64
/// values `mantissa * 2^-shift` (see [`requantize_f64`]).
static DENSE3_SCALE_MANTISSA: [u64; DENSE3_OUT_CHANNELS] = [
    5539224465697931, 5343588381871107, 5335096591334996, 5365116973874626,
    5421056244350842, 6043781017921249, 6374021728790313, 5462471386510012,
    5482708108278321, 5535341119242391,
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
/// dense3: Dense 50 -> 10, relu (ONNX node `functional_1_1/sequential_1/dense_2_1/MatMul;functional_1_1/sequential_1/dense_2_1/Relu;functional_1_1/sequential_1/dense_2_1/BiasAdd_prequant_Gemm__20`). Reads arena 7463..7513, writes 0..10.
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
const DENSE4_WRITE_AT: usize = 7511;
const DENSE4_OUT_CHANNELS: usize = 2;
const DENSE4_ROW_LEN: usize = 10;
/// Byte offset of the weights in [`WEIGHTS`]: `[out_channel][row]` int8 (read `w as i8`),
/// symmetric per output channel.
const DENSE4_WEIGHT_AT: usize = 220268;
static DENSE4_WEIGHT: &[u8] = weights(
    DENSE4_WEIGHT_AT,
    DENSE4_OUT_CHANNELS * DENSE4_ROW_LEN,
);
/// int32 biases at scale s_in * s_w[c], the input zero point folded in.
static DENSE4_BIAS: [i32; DENSE4_OUT_CHANNELS] = [-27327, 36935];
/// Requantization factors s_in s_w[c] / s_out per output channel as the exact f64
/// values `mantissa * 2^-shift` (see [`requantize_f64`]).
static DENSE4_SCALE_MANTISSA: [u64; DENSE4_OUT_CHANNELS] = [
    8742389281846427, 8483755970617017,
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
/// dense4: Dense 10 -> 2, tanh (ONNX node `functional_1_1/sequential_1/dense_3_1/MatMul;functional_1_1/sequential_1/dense_3_1/BiasAdd_prequant_Gemm__22`). Reads arena 0..10, writes 7511..7513.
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
