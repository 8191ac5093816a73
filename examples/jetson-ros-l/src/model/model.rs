//! tinylidarnet_l.onnx compiled to int8 by tinylidar-compile 0.1.0: do not edit by hand.
//!
//! - Source model: `tinylidarnet_l.onnx`, sha256 `c7910e7b14d4f735676d5f8b65621825e26a69c77b3d7bd5810c34ab58d333ed`
//! - Input: 1081 positions x 1 channels, channels-last (`[position][channel]`); output: 2 values
//! - Parameters: 220,686; multiply-accumulates per inference: 1,546,960
//! - RAM: 7,513 B of scratch (the caller's [`Scratch`]) + 4324 B input + 8 B output (f32), + a 64 B row buffer on the stack
//! - Flash: 250,748 B of constants plus code; the weight matrices (245,972 B, 25,684 B of them the zero padding of the kernel's packing) are in `model.weights.bin` (sha256 `4db386fa4aae7779ea7851cbad3d95db34120d20bd144e433def0653604e1c71`), next to this file
//! - Input `scan` quantized `q = clamp(round(x / 3.9215688e-2) - 128, -128, 127)` (round half away from zero); output `controls`
//! - Calibration: percentile 99.99 + bias correction over 400 scans (bundled recorded scans); the output is int8 at scale 9.420925e-3, zero point -87, then tanh in f32
//!
//! Scheme: TensorFlow Lite int8. Weights symmetric per output channel in [-127, 127]; activations
//! asymmetric per tensor; int32 bias at scale s_in * s_w[c] with the input zero point folded in, so
//! `acc = bias[c] + sum(x * w)` over raw int8 values. Requantization, gemmlowp's rounding:
//! `y = clamp(zero_point + rounding_divide_by_pot(saturating_rounding_doubling_high_mul(acc << max(shift, 0),
//! multiplier[c]), max(-shift, 0)))`, where the high multiply rounds to nearest with ties toward +infinity
//! (`(a*b + 2^30) / 2^31`, truncating division, negative products nudged by `1 - 2^30`) and the
//! division by 2^n rounds to nearest with ties away from zero. ReLU is the clamp at the zero point.
//!
//! Kernels: tiled shape (64-bit cores). Activations are stored offset-binary (`u = x + 128` as a `u8`), weights
//! int8 in blocks of 16 output channels and groups of 4 inputs; `sum(x w) = sum(u w) - 128 sum(w)`, the last
//! term folded into the biases. Layers ending in the fused ReLU run `tinylidar_runtime::kernels::tiled::relu_rows`,
//! tiles of 4 output rows x 16 channels with gemmlowp's requantization in 64-bit lanes (AVX-512 VNNI
//! intrinsics when the build enables them, else their portable twin); the other layers run the blocked loops of
//! the Cortex-M0 shape. The bits are those of the portable module.
//!
//! Layers:
//!
//! | layer | op | input | output | params | MACs | flash B | output scale | zero point | reads | writes | in place |
//! |---|---|---|---|---|---|---|---|---|---|---|---|
//! | conv1 | Conv1d k10 s4 relu | 1081x1 | 268x24 | 264 | 64320 | 528 | 3.2437347e-2 | -128 | 0..1081 | 1081..7513 | no |
//! | conv2 | Conv1d k8 s4 relu | 268x24 | 66x36 | 6948 | 456192 | 7344 | 3.1167915e-2 | -128 | 1081..7513 | 1081..3457 | yes |
//! | conv3 | Conv1d k4 s2 relu | 66x36 | 32x48 | 6960 | 221184 | 7488 | 2.798236e-2 | -128 | 1081..3457 | 5977..7513 | no |
//! | conv4 | Conv1d k3 s1 relu | 32x48 | 30x64 | 9280 | 276480 | 9984 | 1.6352106e-2 | -128 | 5977..7513 | 0..1920 | no |
//! | conv5 | Conv1d k3 s1 relu | 30x64 | 28x64 | 12352 | 344064 | 13056 | 1.2084822e-2 | -128 | 0..1920 | 5721..7513 | no |
//! | dense1 | Dense relu | 1792 | 100 | 179300 | 179200 | 180400 | 6.9175386e-3 | -128 | 5721..7513 | 0..100 | no |
//! | dense2 | Dense relu | 100 | 50 | 5050 | 5000 | 5600 | 6.736983e-3 | -128 | 0..100 | 7463..7513 | no |
//! | dense3 | Dense relu | 50 | 10 | 510 | 500 | 620 | 7.040408e-3 | -128 | 7463..7513 | 0..10 | no |
//! | dense4 | Dense tanh | 10 | 2 | 22 | 20 | 44 | 9.420925e-3 | -87 | 0..10 | 7511..7513 | no |
//!
//! Uses `core` and `tinylidar_runtime::kernels` only: no heap, no std, no unsafe here. Call [`predict`]
//! with a scan and a [`Scratch`] the caller owns (a `static` cell on an MCU keeps it off a small stack).
#![forbid(unsafe_code)]
#![allow(
    clippy::excessive_precision,
    clippy::unreadable_literal,
    clippy::approx_constant
)]
/// File name of the ONNX model this module was compiled from.
pub const SOURCE_MODEL: &str = "tinylidarnet_l.onnx";
/// sha256 of the ONNX model's bytes.
pub const SOURCE_SHA256: &str = "c7910e7b14d4f735676d5f8b65621825e26a69c77b3d7bd5810c34ab58d333ed";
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
pub const WEIGHT_BYTES: usize = 225064;
/// Bytes of [`Scratch`], the only RAM the model needs besides its input and output.
pub const SCRATCH_BYTES: usize = core::mem::size_of::<Scratch>();
/// Bytes of the activation arena ([`Scratch`]).
pub const ARENA_BYTES: usize = 7513;
/// The input quantization: `q = round(x / INPUT_QUANT_SCALE) + INPUT_ZERO_POINT`.
pub const INPUT_QUANT_SCALE: f32 = 0.039215688;
pub const INPUT_ZERO_POINT: i32 = -128;
/// The int8 output's real value is `OUTPUT_QUANT_SCALE * (q - OUTPUT_ZERO_POINT)` (before tanh).
pub const OUTPUT_QUANT_SCALE: f32 = 0.009420925;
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
/// Beams of the scan the model takes. From the model's metadata (`tinylidar.scan.beams`).
pub const SCAN_BEAMS: usize = 1081;
/// The model takes every n-th beam of a 1081-beam Hokuyo UST-10LX scan. From the model's metadata (`tinylidar.scan.decimation`).
pub const SCAN_DECIMATION: usize = 1;
/// Angle of the first beam. From the model's metadata (`tinylidar.scan.angle_min_rad`).
pub const SCAN_ANGLE_MIN_RAD: f32 = -2.3561945;
/// Angle between the model's beams. From the model's metadata (`tinylidar.scan.angle_increment_rad`).
pub const SCAN_ANGLE_INCREMENT_RAD: f32 = 0.004363323;
/// Ranges are clipped to this before the model sees them. From the model's metadata (`tinylidar.scan.range_max_m`).
pub const SCAN_RANGE_MAX_M: f32 = 10.0;
/// The model's input is range (m) times this. From the model's metadata (`tinylidar.input.scale`).
pub const INPUT_SCALE: f32 = 1.0;
/// steering (rad) = STEERING_OFFSET_RAD + STEERING_SCALE_RAD * output[0]. From the model's metadata (`tinylidar.output.steering.offset`).
pub const STEERING_OFFSET_RAD: f32 = 0.0;
/// See [`STEERING_OFFSET_RAD`]. From the model's metadata (`tinylidar.output.steering.scale`).
pub const STEERING_SCALE_RAD: f32 = 1.0;
/// speed (m/s) = SPEED_OFFSET_MPS + SPEED_SCALE_MPS * output[1]. From the model's metadata (`tinylidar.output.speed.offset`).
pub const SPEED_OFFSET_MPS: f32 = 0.0;
/// See [`SPEED_OFFSET_MPS`]. From the model's metadata (`tinylidar.output.speed.scale`).
pub const SPEED_SCALE_MPS: f32 = 8.0;
/// The file next to this module that holds the weight matrices (see [`WEIGHTS`]).
pub const WEIGHTS_FILE: &str = "model.weights.bin";
/// sha256 of [`WEIGHTS_FILE`]'s bytes.
pub const WEIGHTS_SHA256: &str = "4db386fa4aae7779ea7851cbad3d95db34120d20bd144e433def0653604e1c71";
/// Bytes of [`WEIGHTS_FILE`].
pub const WEIGHTS_LEN: usize = 245972;
/// Bytes aligned to a cache line: every layer's weights start on one.
#[repr(C, align(64))]
struct CacheAligned([u8; WEIGHTS_LEN]);
/// The weight matrices of every layer, one after another (each layer's `*_WEIGHT_AT`), in
/// flash. A file of another length does not compile.
static WEIGHTS: CacheAligned = CacheAligned(
    *include_bytes!("model.weights.bin"),
);
/// `len` bytes of [`WEIGHTS`] from byte `at`, sliced at compile time.
const fn weights(at: usize, len: usize) -> &'static [u8] {
    WEIGHTS.0.split_at(at).1.split_at(len).0
}
/// Working memory of [`predict`]: one arena; every layer's input and output offsets in it are
/// fixed at compile time (see the layer table above).
pub struct Scratch {
    arena: [u8; ARENA_BYTES],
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
        *q = to_offset_binary(quantize_input(x));
    }
    let raw = run(&mut scratch.arena);
    let mut out = [0.0f32; OUTPUT_LEN];
    for (y, &q) in out.iter_mut().zip(&raw) {
        *y = tanh(dequantize_output(q));
    }
    out
}
/// Runs the model on an already-quantized scan (see [`quantize_input`]) and returns the raw
/// int8 outputs (before the output activation): integer arithmetic only.
pub fn predict_quantized(
    scan: &[i8; INPUT_LEN * INPUT_CHANNELS],
    scratch: &mut Scratch,
) -> [i8; OUTPUT_LEN] {
    for (q, &x) in scratch
        .arena[INPUT_AT..INPUT_AT + INPUT_LEN * INPUT_CHANNELS]
        .iter_mut()
        .zip(scan)
    {
        *q = to_offset_binary(x);
    }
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
/// The layers in order, on the arena; returns the int8 outputs.
fn run(arena: &mut [u8; ARENA_BYTES]) -> [i8; OUTPUT_LEN] {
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
    for (q, &stored) in raw.iter_mut().zip(&arena[OUTPUT_AT..OUTPUT_AT + OUTPUT_LEN]) {
        *q = from_offset_binary(stored);
    }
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
/// Blocks of `tiled::LANES` output channels (the last one zero-padded).
const CONV1_BLOCKS: usize = CONV1_OUT_CHANNELS.div_ceil(tiled::LANES);
/// Byte offset of the weights in [`WEIGHTS`]: int8, symmetric per output channel, packed
/// `[group][block][lane][tiled::GROUP]` (zero past the row and the channels).
const CONV1_WEIGHT_AT: usize = 0;
static CONV1_WEIGHT: &[u8] = weights(
    CONV1_WEIGHT_AT,
    tiled::packed_len(CONV1_OUT_CHANNELS, CONV1_ROW_LEN),
);
/// int32 biases at scale s_in * s_w[c], the input zero point folded in, minus
/// `128 * sum(w[c])` (the inputs' offset).
const CONV1_BIAS: [i32; CONV1_OUT_CHANNELS] = [
    896, 94, 48, 143, 30, -13, 59, -21, 140, 71, -113, 925, -179, -5, 12, 69, 85, 102, -121, 59,
    613, 124, 383, -20,
];
/// Requantization multipliers (Q31) and shifts per output channel: s_in s_w[c] / s_out.
const CONV1_MULTIPLIER: [i32; CONV1_OUT_CHANNELS] = [
    1574846217, 1452780844, 1664788423, 1578736886, 1538332236, 1352134578, 1582468165,
    1639224706, 1217782230, 1372992570, 1455645535, 1582666242, 1595920856, 1687618985,
    1558342829, 1653281841, 1555805120, 1654919847, 1548189052, 1602568976, 1305638590,
    1308233092, 1412376194, 1321358800,
];
const CONV1_SHIFT: [i32; CONV1_OUT_CHANNELS] = [
    -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9,
];
/// Bias and requantization per block of channels as the kernel loads them.
static CONV1_CHANNELS: [tiled::ChannelBlock; CONV1_BLOCKS] = tiled::channel_blocks(
    &CONV1_BIAS,
    &CONV1_MULTIPLIER,
    &CONV1_SHIFT,
);
const CONV1_OUTPUT_ZERO_POINT: i32 = -128;
/// Output clamp: the fused ReLU (the zero point) and int8's top.
const CONV1_CLAMP_MIN: i32 = -128;
const CONV1_CLAMP_MAX: i32 = 127;
const _: () = assert!(
    CONV1_OUTPUT_ZERO_POINT == i8::MIN as i32 && CONV1_CLAMP_MIN == i8::MIN as i32 &&
    CONV1_CLAMP_MAX == i8::MAX as i32
);
const _: () = assert!(CONV1_ROW_LEN == CONV1_KERNEL * CONV1_IN_CHANNELS);
const _: () = assert!(
    (CONV1_OUT_LEN - 1) * CONV1_STRIDE + (CONV1_KERNEL - 1) * CONV1_DILATION <
    CONV1_IN_LEN
);
const _: () = assert!(CONV1_READ_AT + CONV1_IN_LEN * CONV1_IN_CHANNELS <= ARENA_BYTES);
const _: () = assert!(
    CONV1_WRITE_AT + CONV1_OUT_LEN * CONV1_OUT_CHANNELS <= ARENA_BYTES
);
const _: () = assert!(
    CONV1_WRITE_AT + CONV1_OUT_LEN * CONV1_OUT_CHANNELS <= CONV1_READ_AT || CONV1_READ_AT
    + CONV1_IN_LEN * CONV1_IN_CHANNELS <= CONV1_WRITE_AT
);
/// conv1: Conv1d 1081x1 -> 268x24, k10 s4 d1, relu (ONNX node `sequential_1/conv1d_1/convolution`). Reads arena 0..1081, writes 1081..7513.
fn conv1(arena: &mut [u8; ARENA_BYTES]) {
    let (input, output) = regions(
        arena,
        CONV1_READ_AT,
        CONV1_IN_LEN * CONV1_IN_CHANNELS,
        CONV1_WRITE_AT,
        CONV1_OUT_LEN * CONV1_OUT_CHANNELS,
    );
    tiled::relu_rows(
        input,
        CONV1_OUT_LEN,
        CONV1_STRIDE * CONV1_IN_CHANNELS,
        CONV1_ROW_LEN,
        CONV1_WEIGHT,
        &CONV1_CHANNELS,
        output,
        CONV1_OUT_CHANNELS,
    );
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
/// Blocks of `tiled::LANES` output channels (the last one zero-padded).
const CONV2_BLOCKS: usize = CONV2_OUT_CHANNELS.div_ceil(tiled::LANES);
/// Byte offset of the weights in [`WEIGHTS`]: int8, symmetric per output channel, packed
/// `[group][block][lane][tiled::GROUP]` (zero past the row and the channels).
const CONV2_WEIGHT_AT: usize = 384;
static CONV2_WEIGHT: &[u8] = weights(
    CONV2_WEIGHT_AT,
    tiled::packed_len(CONV2_OUT_CHANNELS, CONV2_ROW_LEN),
);
/// int32 biases at scale s_in * s_w[c], the input zero point folded in, minus
/// `128 * sum(w[c])` (the inputs' offset).
const CONV2_BIAS: [i32; CONV2_OUT_CHANNELS] = [
    -386, 545, -220, 577, 457, 106, 32, -86, 140, 291, 202, 44, 180, 239, 201, 409, 708, -234, 372,
    368, 880, 21, 83, 414, -81, 180, -104, -422, 665, 144, 93, -72, 108, 81, 571, -197,
];
/// Requantization multipliers (Q31) and shifts per output channel: s_in s_w[c] / s_out.
const CONV2_MULTIPLIER: [i32; CONV2_OUT_CHANNELS] = [
    2134395628, 1221200033, 1197037674, 1208451788, 1136169193, 2005674293, 2010496614,
    1095899016, 1239198347, 1147455822, 2020369984, 1183122880, 2047058733, 2028379965,
    1092894191, 1121759778, 1214302782, 2093357144, 2146799517, 2029221074, 1243886655,
    1458211913, 1222610895, 1135694687, 1136690723, 2133798299, 2024673306, 1203173211,
    1115910383, 2081615325, 1105096461, 2043543900, 2075146088, 2028697013, 1091407397,
    1097222956,
];
const CONV2_SHIFT: [i32; CONV2_OUT_CHANNELS] = [
    -10, -9, -9, -9, -9, -10, -10, -9, -9, -9, -10, -9, -10, -10, -9, -9, -9, -10, -10, -10, -9, -9,
    -9, -9, -9, -10, -10, -9, -9, -10, -9, -10, -10, -10, -9, -9,
];
/// Bias and requantization per block of channels as the kernel loads them.
static CONV2_CHANNELS: [tiled::ChannelBlock; CONV2_BLOCKS] = tiled::channel_blocks(
    &CONV2_BIAS,
    &CONV2_MULTIPLIER,
    &CONV2_SHIFT,
);
const CONV2_OUTPUT_ZERO_POINT: i32 = -128;
/// Output clamp: the fused ReLU (the zero point) and int8's top.
const CONV2_CLAMP_MIN: i32 = -128;
const CONV2_CLAMP_MAX: i32 = 127;
const _: () = assert!(
    CONV2_OUTPUT_ZERO_POINT == i8::MIN as i32 && CONV2_CLAMP_MIN == i8::MIN as i32 &&
    CONV2_CLAMP_MAX == i8::MAX as i32
);
const _: () = assert!(CONV2_ROW_LEN == CONV2_KERNEL * CONV2_IN_CHANNELS);
const _: () = assert!(
    (CONV2_OUT_LEN - 1) * CONV2_STRIDE + (CONV2_KERNEL - 1) * CONV2_DILATION <
    CONV2_IN_LEN
);
const _: () = assert!(CONV2_READ_AT + CONV2_IN_LEN * CONV2_IN_CHANNELS <= ARENA_BYTES);
const _: () = assert!(
    CONV2_WRITE_AT + CONV2_OUT_LEN * CONV2_OUT_CHANNELS <= ARENA_BYTES
);
const _: () = assert!(CONV2_OUT_CHANNELS <= CONV2_STRIDE * CONV2_IN_CHANNELS);
/// conv2: Conv1d 268x24 -> 66x36, k8 s4 d1, relu (ONNX node `sequential_1/conv1d_1_2/convolution`). Reads arena 1081..7513, writes 1081..3457; in place: a stored row never reaches input a later row reads (out_channels <= stride * in_channels).
fn conv2(arena: &mut [u8; ARENA_BYTES]) {
    let input_end = CONV2_READ_AT + CONV2_IN_LEN * CONV2_IN_CHANNELS;
    for first in (0..CONV2_OUT_LEN).step_by(tiled::TILE_ROWS) {
        let rows = tiled::TILE_ROWS.min(CONV2_OUT_LEN - first);
        let start = CONV2_READ_AT + first * CONV2_STRIDE * CONV2_IN_CHANNELS;
        let mut tile = [0u8; tiled::TILE_ROWS * CONV2_OUT_CHANNELS];
        let tile = &mut tile[..rows * CONV2_OUT_CHANNELS];
        tiled::relu_rows(
            &arena[start..input_end],
            rows,
            CONV2_STRIDE * CONV2_IN_CHANNELS,
            CONV2_ROW_LEN,
            CONV2_WEIGHT,
            &CONV2_CHANNELS,
            tile,
            CONV2_OUT_CHANNELS,
        );
        let at = CONV2_WRITE_AT + first * CONV2_OUT_CHANNELS;
        arena[at..at + tile.len()].copy_from_slice(tile);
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
/// Blocks of `tiled::LANES` output channels (the last one zero-padded).
const CONV3_BLOCKS: usize = CONV3_OUT_CHANNELS.div_ceil(tiled::LANES);
/// Byte offset of the weights in [`WEIGHTS`]: int8, symmetric per output channel, packed
/// `[group][block][lane][tiled::GROUP]` (zero past the row and the channels).
const CONV3_WEIGHT_AT: usize = 9600;
static CONV3_WEIGHT: &[u8] = weights(
    CONV3_WEIGHT_AT,
    tiled::packed_len(CONV3_OUT_CHANNELS, CONV3_ROW_LEN),
);
/// int32 biases at scale s_in * s_w[c], the input zero point folded in, minus
/// `128 * sum(w[c])` (the inputs' offset).
const CONV3_BIAS: [i32; CONV3_OUT_CHANNELS] = [
    -264, 661, -80, 227, 44, 253, -229, 39, 107, 89, 145, 106, 723, 109, -13, 16, 13, -22, 242, 30,
    -89, 392, 237, 114, -71, -7, -188, -158, 147, -245, -47, -48, -35, -84, 56, 122, 63, 545, 141,
    91, 41, 222, 181, 62, -358, 353, 864, 32,
];
/// Requantization multipliers (Q31) and shifts per output channel: s_in s_w[c] / s_out.
const CONV3_MULTIPLIER: [i32; CONV3_OUT_CHANNELS] = [
    1339742879, 1638422504, 1428155452, 1384773444, 1553711236, 1407934220, 1304260200,
    1331420683, 1379466212, 1486864632, 1468327029, 1473204408, 1354552659, 1384897624,
    1287361317, 1404793365, 1312613477, 1346734026, 1253628563, 1320474311, 1421870035,
    1292418050, 1351171713, 1432754245, 1280804016, 1374515123, 1385250916, 1479223786,
    1303295702, 1294647730, 1329991259, 1370292007, 1469707551, 1386806516, 1371834490,
    1274157180, 1458453225, 1374232974, 1312128020, 1357119235, 1384250491, 1490030294,
    1418701521, 1364857315, 1321409867, 1352519872, 1498180835, 1361864307,
];
const CONV3_SHIFT: [i32; CONV3_OUT_CHANNELS] = [
    -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9,
    -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9,
];
/// Bias and requantization per block of channels as the kernel loads them.
static CONV3_CHANNELS: [tiled::ChannelBlock; CONV3_BLOCKS] = tiled::channel_blocks(
    &CONV3_BIAS,
    &CONV3_MULTIPLIER,
    &CONV3_SHIFT,
);
const CONV3_OUTPUT_ZERO_POINT: i32 = -128;
/// Output clamp: the fused ReLU (the zero point) and int8's top.
const CONV3_CLAMP_MIN: i32 = -128;
const CONV3_CLAMP_MAX: i32 = 127;
const _: () = assert!(
    CONV3_OUTPUT_ZERO_POINT == i8::MIN as i32 && CONV3_CLAMP_MIN == i8::MIN as i32 &&
    CONV3_CLAMP_MAX == i8::MAX as i32
);
const _: () = assert!(CONV3_ROW_LEN == CONV3_KERNEL * CONV3_IN_CHANNELS);
const _: () = assert!(
    (CONV3_OUT_LEN - 1) * CONV3_STRIDE + (CONV3_KERNEL - 1) * CONV3_DILATION <
    CONV3_IN_LEN
);
const _: () = assert!(CONV3_READ_AT + CONV3_IN_LEN * CONV3_IN_CHANNELS <= ARENA_BYTES);
const _: () = assert!(
    CONV3_WRITE_AT + CONV3_OUT_LEN * CONV3_OUT_CHANNELS <= ARENA_BYTES
);
const _: () = assert!(
    CONV3_WRITE_AT + CONV3_OUT_LEN * CONV3_OUT_CHANNELS <= CONV3_READ_AT || CONV3_READ_AT
    + CONV3_IN_LEN * CONV3_IN_CHANNELS <= CONV3_WRITE_AT
);
/// conv3: Conv1d 66x36 -> 32x48, k4 s2 d1, relu (ONNX node `sequential_1/conv1d_2_1/convolution`). Reads arena 1081..3457, writes 5977..7513.
fn conv3(arena: &mut [u8; ARENA_BYTES]) {
    let (input, output) = regions(
        arena,
        CONV3_READ_AT,
        CONV3_IN_LEN * CONV3_IN_CHANNELS,
        CONV3_WRITE_AT,
        CONV3_OUT_LEN * CONV3_OUT_CHANNELS,
    );
    tiled::relu_rows(
        input,
        CONV3_OUT_LEN,
        CONV3_STRIDE * CONV3_IN_CHANNELS,
        CONV3_ROW_LEN,
        CONV3_WEIGHT,
        &CONV3_CHANNELS,
        output,
        CONV3_OUT_CHANNELS,
    );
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
/// Blocks of `tiled::LANES` output channels (the last one zero-padded).
const CONV4_BLOCKS: usize = CONV4_OUT_CHANNELS.div_ceil(tiled::LANES);
/// Byte offset of the weights in [`WEIGHTS`]: int8, symmetric per output channel, packed
/// `[group][block][lane][tiled::GROUP]` (zero past the row and the channels).
const CONV4_WEIGHT_AT: usize = 16512;
static CONV4_WEIGHT: &[u8] = weights(
    CONV4_WEIGHT_AT,
    tiled::packed_len(CONV4_OUT_CHANNELS, CONV4_ROW_LEN),
);
/// int32 biases at scale s_in * s_w[c], the input zero point folded in, minus
/// `128 * sum(w[c])` (the inputs' offset).
const CONV4_BIAS: [i32; CONV4_OUT_CHANNELS] = [
    11, 68, -175, 40, 206, 108, -218, -134, -19, 99, -117, 131, 175, 24, 551, 180, -23, 584, -277,
    357, 237, 347, 185, 246, -84, 27, 257, 126, 60, 12, -126, -55, -81, -30, 152, -173, -190, -90,
    -107, 235, 54, 45, 354, 185, -160, -86, 23, 794, -100, 64, -114, 119, 180, 9, 90, -125, -190,
    258, -86, 1, 133, 79, -105, 58,
];
/// Requantization multipliers (Q31) and shifts per output channel: s_in s_w[c] / s_out.
const CONV4_MULTIPLIER: [i32; CONV4_OUT_CHANNELS] = [
    2074632012, 1154881021, 1097243209, 1194900027, 1080983647, 1978711732, 2118360655,
    2133678461, 2011040293, 1943398114, 1093807589, 1200645299, 1128320841, 2127810417,
    1486840231, 1961297946, 1164526604, 1139171793, 2018918454, 1096802284, 1075526410,
    2062404840, 2071040655, 2086206011, 1974207861, 2037757086, 2136689803, 1955214150,
    2096282880, 2085080590, 2066213264, 1994893207, 1956120531, 2101588871, 2016153968,
    2069223949, 2073470450, 2041382832, 1935785647, 1085762959, 1935854206, 1967938320,
    1096781914, 1078590322, 2096439055, 1160000610, 2011112138, 1185551789, 1140873723,
    2079265992, 2124958097, 1087949840, 2004659262, 1985722719, 2007834226, 1994958481,
    1953813179, 2099909721, 2142196652, 1976926349, 2051238473, 2075276862, 1319235195,
    1957126795,
];
const CONV4_SHIFT: [i32; CONV4_OUT_CHANNELS] = [
    -9, -8, -8, -8, -8, -9, -9, -9, -9, -9, -8, -8, -8, -9, -8, -9, -8, -8, -9, -8, -8, -9, -9, -9,
    -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -8, -9, -9, -8, -8, -9, -8, -9, -8,
    -8, -9, -9, -8, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -8, -9,
];
/// Bias and requantization per block of channels as the kernel loads them.
static CONV4_CHANNELS: [tiled::ChannelBlock; CONV4_BLOCKS] = tiled::channel_blocks(
    &CONV4_BIAS,
    &CONV4_MULTIPLIER,
    &CONV4_SHIFT,
);
const CONV4_OUTPUT_ZERO_POINT: i32 = -128;
/// Output clamp: the fused ReLU (the zero point) and int8's top.
const CONV4_CLAMP_MIN: i32 = -128;
const CONV4_CLAMP_MAX: i32 = 127;
const _: () = assert!(
    CONV4_OUTPUT_ZERO_POINT == i8::MIN as i32 && CONV4_CLAMP_MIN == i8::MIN as i32 &&
    CONV4_CLAMP_MAX == i8::MAX as i32
);
const _: () = assert!(CONV4_ROW_LEN == CONV4_KERNEL * CONV4_IN_CHANNELS);
const _: () = assert!(
    (CONV4_OUT_LEN - 1) * CONV4_STRIDE + (CONV4_KERNEL - 1) * CONV4_DILATION <
    CONV4_IN_LEN
);
const _: () = assert!(CONV4_READ_AT + CONV4_IN_LEN * CONV4_IN_CHANNELS <= ARENA_BYTES);
const _: () = assert!(
    CONV4_WRITE_AT + CONV4_OUT_LEN * CONV4_OUT_CHANNELS <= ARENA_BYTES
);
const _: () = assert!(
    CONV4_WRITE_AT + CONV4_OUT_LEN * CONV4_OUT_CHANNELS <= CONV4_READ_AT || CONV4_READ_AT
    + CONV4_IN_LEN * CONV4_IN_CHANNELS <= CONV4_WRITE_AT
);
/// conv4: Conv1d 32x48 -> 30x64, k3 s1 d1, relu (ONNX node `sequential_1/conv1d_3_1/convolution`). Reads arena 5977..7513, writes 0..1920.
fn conv4(arena: &mut [u8; ARENA_BYTES]) {
    let (input, output) = regions(
        arena,
        CONV4_READ_AT,
        CONV4_IN_LEN * CONV4_IN_CHANNELS,
        CONV4_WRITE_AT,
        CONV4_OUT_LEN * CONV4_OUT_CHANNELS,
    );
    tiled::relu_rows(
        input,
        CONV4_OUT_LEN,
        CONV4_STRIDE * CONV4_IN_CHANNELS,
        CONV4_ROW_LEN,
        CONV4_WEIGHT,
        &CONV4_CHANNELS,
        output,
        CONV4_OUT_CHANNELS,
    );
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
/// Blocks of `tiled::LANES` output channels (the last one zero-padded).
const CONV5_BLOCKS: usize = CONV5_OUT_CHANNELS.div_ceil(tiled::LANES);
/// Byte offset of the weights in [`WEIGHTS`]: int8, symmetric per output channel, packed
/// `[group][block][lane][tiled::GROUP]` (zero past the row and the channels).
const CONV5_WEIGHT_AT: usize = 25728;
static CONV5_WEIGHT: &[u8] = weights(
    CONV5_WEIGHT_AT,
    tiled::packed_len(CONV5_OUT_CHANNELS, CONV5_ROW_LEN),
);
/// int32 biases at scale s_in * s_w[c], the input zero point folded in, minus
/// `128 * sum(w[c])` (the inputs' offset).
const CONV5_BIAS: [i32; CONV5_OUT_CHANNELS] = [
    59, 31, 255, 122, 115, -24, -177, 204, -75, 1340, 67, 230, -211, -5, -189, 98, 898, 713, 364,
    329, 947, 353, 1074, 326, 627, -105, -96, 97, 10, 243, 20, 102, 132, 116, 255, 233, 1406, 33,
    259, -91, 568, 122, 72, 325, 156, -141, -132, 185, 172, -59, 388, 80, 578, 405, 122, 43, -47,
    296, -155, -69, 174, -171, 238, -251,
];
/// Requantization multipliers (Q31) and shifts per output channel: s_in s_w[c] / s_out.
const CONV5_MULTIPLIER: [i32; CONV5_OUT_CHANNELS] = [
    1732692893, 1724805793, 1529785823, 1467153367, 1460564041, 1447997125, 1446258908,
    1596641890, 1485484492, 1963569223, 1529074497, 2035063885, 1467149730, 1601532661,
    1512518481, 1665676444, 1733607899, 1580878775, 1486711082, 1734596688, 1539118088,
    1762604570, 1726791511, 1946716518, 1606800138, 1480503658, 1617814159, 1514416733,
    1503766602, 1506556306, 1500366375, 1917669793, 1462317499, 1558461730, 1656900838,
    1638752090, 1702830751, 1585200416, 1461621762, 1458274707, 1643308762, 1789633883,
    1570196082, 1846593405, 1565738826, 1453188568, 1455411914, 1523002861, 1555570186,
    1842314716, 1512165156, 1456686133, 1721838215, 1617200517, 1457530994, 1571914901,
    1463514992, 1481631525, 1804313470, 1463642639, 1535659493, 1744668164, 1790934428,
    1746286701,
];
const CONV5_SHIFT: [i32; CONV5_OUT_CHANNELS] = [
    -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9,
    -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9,
    -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9,
];
/// Bias and requantization per block of channels as the kernel loads them.
static CONV5_CHANNELS: [tiled::ChannelBlock; CONV5_BLOCKS] = tiled::channel_blocks(
    &CONV5_BIAS,
    &CONV5_MULTIPLIER,
    &CONV5_SHIFT,
);
const CONV5_OUTPUT_ZERO_POINT: i32 = -128;
/// Output clamp: the fused ReLU (the zero point) and int8's top.
const CONV5_CLAMP_MIN: i32 = -128;
const CONV5_CLAMP_MAX: i32 = 127;
const _: () = assert!(
    CONV5_OUTPUT_ZERO_POINT == i8::MIN as i32 && CONV5_CLAMP_MIN == i8::MIN as i32 &&
    CONV5_CLAMP_MAX == i8::MAX as i32
);
const _: () = assert!(CONV5_ROW_LEN == CONV5_KERNEL * CONV5_IN_CHANNELS);
const _: () = assert!(
    (CONV5_OUT_LEN - 1) * CONV5_STRIDE + (CONV5_KERNEL - 1) * CONV5_DILATION <
    CONV5_IN_LEN
);
const _: () = assert!(CONV5_READ_AT + CONV5_IN_LEN * CONV5_IN_CHANNELS <= ARENA_BYTES);
const _: () = assert!(
    CONV5_WRITE_AT + CONV5_OUT_LEN * CONV5_OUT_CHANNELS <= ARENA_BYTES
);
const _: () = assert!(
    CONV5_WRITE_AT + CONV5_OUT_LEN * CONV5_OUT_CHANNELS <= CONV5_READ_AT || CONV5_READ_AT
    + CONV5_IN_LEN * CONV5_IN_CHANNELS <= CONV5_WRITE_AT
);
/// conv5: Conv1d 30x64 -> 28x64, k3 s1 d1, relu (ONNX node `sequential_1/conv1d_4_1/convolution`). Reads arena 0..1920, writes 5721..7513.
fn conv5(arena: &mut [u8; ARENA_BYTES]) {
    let (input, output) = regions(
        arena,
        CONV5_READ_AT,
        CONV5_IN_LEN * CONV5_IN_CHANNELS,
        CONV5_WRITE_AT,
        CONV5_OUT_LEN * CONV5_OUT_CHANNELS,
    );
    tiled::relu_rows(
        input,
        CONV5_OUT_LEN,
        CONV5_STRIDE * CONV5_IN_CHANNELS,
        CONV5_ROW_LEN,
        CONV5_WEIGHT,
        &CONV5_CHANNELS,
        output,
        CONV5_OUT_CHANNELS,
    );
}
const DENSE1_IN_FEATURES: usize = 1792;
const DENSE1_READ_AT: usize = 5721;
const DENSE1_WRITE_AT: usize = 0;
const DENSE1_OUT_CHANNELS: usize = 100;
const DENSE1_ROW_LEN: usize = 1792;
/// Blocks of `tiled::LANES` output channels (the last one zero-padded).
const DENSE1_BLOCKS: usize = DENSE1_OUT_CHANNELS.div_ceil(tiled::LANES);
/// Byte offset of the weights in [`WEIGHTS`]: int8, symmetric per output channel, packed
/// `[group][block][lane][tiled::GROUP]` (zero past the row and the channels).
const DENSE1_WEIGHT_AT: usize = 38016;
static DENSE1_WEIGHT: &[u8] = weights(
    DENSE1_WEIGHT_AT,
    tiled::packed_len(DENSE1_OUT_CHANNELS, DENSE1_ROW_LEN),
);
/// int32 biases at scale s_in * s_w[c], the input zero point folded in, minus
/// `128 * sum(w[c])` (the inputs' offset).
const DENSE1_BIAS: [i32; DENSE1_OUT_CHANNELS] = [
    -34, 314, 142, 876, -531, -809, 523, -260, 797, -245, 68, -71, -257, -25, 153, 197, -47, 408,
    -819, 441, -14, 150, -658, 164, -43, 65, -247, 469, 561, 699, -1046, -591, 1339, -645, -128,
    785, 225, 497, 5, -1545, 387, 447, -1483, -76, 309, 691, 556, -805, 193, -176, 341, -172, 1285,
    523, 701, 176, 1159, -160, -57, -609, 445, 212, 699, -893, 1012, 619, 617, 110, -438, 1311,
    -547, 65, -757, 228, 1247, 316, -167, 350, 97, 252, -537, -865, -1124, 224, 91, -56, 205, -1140,
    653, -691, 1006, -138, -67, 603, -367, -270, 436, 311, -462, 386,
];
/// Requantization multipliers (Q31) and shifts per output channel: s_in s_w[c] / s_out.
const DENSE1_MULTIPLIER: [i32; DENSE1_OUT_CHANNELS] = [
    1923982487, 1787718038, 1725191142, 1781333528, 1193846129, 1133620665, 1639898681,
    1323342905, 1406974251, 1923627165, 1607137691, 1087497520, 1282924707, 1689289607,
    1702487966, 1533444526, 1111422745, 1287529027, 1875470475, 1839741011, 1890828384,
    1889195332, 1295588628, 1801449716, 1166813007, 1095121186, 1729959818, 1521505672,
    1113728651, 1569385081, 1487494681, 1704341053, 2040713598, 1287084483, 1942710145,
    1780760406, 1331516214, 1444769906, 1321280291, 1466058724, 1601367224, 1507996490,
    1740502986, 1452109583, 2081181662, 1603881985, 2094886506, 1092246630, 1720656924,
    1328939512, 1254814102, 1891612821, 1367166518, 1416911537, 1742200886, 1719304620,
    1619523213, 1801382744, 1343698360, 1951974242, 1185383352, 1372399082, 1120831185,
    1549630030, 1860353174, 1726480275, 1113960315, 1792217707, 1279182530, 1167255203,
    1083845682, 1386121591, 1756936031, 1616161738, 1328908653, 2007152965, 1431916360,
    1407816716, 1439120750, 1944103035, 1781678005, 1208369511, 1384506652, 1402759577,
    1641814716, 1740347686, 1814343960, 1273003968, 1250389120, 1930769614, 1580804144,
    1255616316, 1173665429, 1754089762, 1682226429, 1969289554, 1852783176, 1385442588,
    1480052254, 1414954357,
];
const DENSE1_SHIFT: [i32; DENSE1_OUT_CHANNELS] = [
    -10, -9, -10, -9, -9, -8, -9, -9, -9, -9, -9, -9, -9, -9, -10, -9, -9, -9, -10, -9, -9, -10, -9,
    -10, -9, -9, -10, -9, -9, -9, -9, -9, -9, -9, -10, -9, -9, -9, -9, -9, -9, -9, -10, -9, -10, -9,
    -10, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9,
    -8, -9, -10, -9, -9, -10, -9, -9, -9, -10, -10, -9, -9, -9, -9, -10, -10, -9, -9, -10, -9, -9,
    -9, -9, -9, -9, -10, -9, -9, -9,
];
/// Bias and requantization per block of channels as the kernel loads them.
static DENSE1_CHANNELS: [tiled::ChannelBlock; DENSE1_BLOCKS] = tiled::channel_blocks(
    &DENSE1_BIAS,
    &DENSE1_MULTIPLIER,
    &DENSE1_SHIFT,
);
const DENSE1_OUTPUT_ZERO_POINT: i32 = -128;
/// Output clamp: the fused ReLU (the zero point) and int8's top.
const DENSE1_CLAMP_MIN: i32 = -128;
const DENSE1_CLAMP_MAX: i32 = 127;
const _: () = assert!(
    DENSE1_OUTPUT_ZERO_POINT == i8::MIN as i32 && DENSE1_CLAMP_MIN == i8::MIN as i32 &&
    DENSE1_CLAMP_MAX == i8::MAX as i32
);
const _: () = assert!(DENSE1_ROW_LEN == DENSE1_IN_FEATURES);
const _: () = assert!(
    DENSE1_READ_AT + DENSE1_IN_FEATURES <= ARENA_BYTES && DENSE1_WRITE_AT +
    DENSE1_OUT_CHANNELS <= ARENA_BYTES
);
const _: () = assert!(
    DENSE1_WRITE_AT + DENSE1_OUT_CHANNELS <= DENSE1_READ_AT || DENSE1_READ_AT +
    DENSE1_IN_FEATURES <= DENSE1_WRITE_AT
);
/// dense1: Dense 1792 -> 100, relu (ONNX node `sequential_1/dense_1/MatMul`). Reads arena 5721..7513, writes 0..100.
fn dense1(arena: &mut [u8; ARENA_BYTES]) {
    let (input, outputs) = regions(
        arena,
        DENSE1_READ_AT,
        DENSE1_IN_FEATURES,
        DENSE1_WRITE_AT,
        DENSE1_OUT_CHANNELS,
    );
    tiled::relu_rows(
        input,
        1,
        DENSE1_ROW_LEN,
        DENSE1_ROW_LEN,
        DENSE1_WEIGHT,
        &DENSE1_CHANNELS,
        outputs,
        DENSE1_OUT_CHANNELS,
    );
}
const DENSE2_IN_FEATURES: usize = 100;
const DENSE2_READ_AT: usize = 0;
const DENSE2_WRITE_AT: usize = 7463;
const DENSE2_OUT_CHANNELS: usize = 50;
const DENSE2_ROW_LEN: usize = 100;
/// Blocks of `tiled::LANES` output channels (the last one zero-padded).
const DENSE2_BLOCKS: usize = DENSE2_OUT_CHANNELS.div_ceil(tiled::LANES);
/// Byte offset of the weights in [`WEIGHTS`]: int8, symmetric per output channel, packed
/// `[group][block][lane][tiled::GROUP]` (zero past the row and the channels).
const DENSE2_WEIGHT_AT: usize = 238720;
static DENSE2_WEIGHT: &[u8] = weights(
    DENSE2_WEIGHT_AT,
    tiled::packed_len(DENSE2_OUT_CHANNELS, DENSE2_ROW_LEN),
);
/// int32 biases at scale s_in * s_w[c], the input zero point folded in, minus
/// `128 * sum(w[c])` (the inputs' offset).
const DENSE2_BIAS: [i32; DENSE2_OUT_CHANNELS] = [
    67, -51, 170, 81, -628, -161, 413, 518, 277, 78, -866, 90, 239, -238, -54, -176, -456, -167,
    105, 240, -82, 849, -69, 750, 76, 127, 290, 222, -169, -458, -41, 54, 320, -532, 112, -219, 195,
    -112, 111, 456, -104, -135, 193, -239, -283, 20, -169, -52, 230, 433,
];
/// Requantization multipliers (Q31) and shifts per output channel: s_in s_w[c] / s_out.
const DENSE2_MULTIPLIER: [i32; DENSE2_OUT_CHANNELS] = [
    1778922494, 1799977000, 1812748889, 1717692581, 1778865848, 1945652445, 1886334582,
    1741310376, 1775849255, 2012811056, 1785066475, 1654841473, 1755038158, 1821375460,
    1781510886, 1857735440, 1819470375, 1725916055, 1764909639, 1857914580, 1777924411,
    1723911740, 1757174561, 1814386776, 1869169630, 1896451575, 1867246407, 1784064449,
    1790824576, 1790395192, 1785022577, 1848087392, 1755340843, 1785614934, 1760154090,
    1876000335, 1735443713, 1800839973, 1769754035, 1775972011, 1817635474, 1853274690,
    1824226450, 1954133128, 1760079174, 1740778608, 1761488898, 1778352874, 1801621327,
    1847431948,
];
const DENSE2_SHIFT: [i32; DENSE2_OUT_CHANNELS] = [
    -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9,
    -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9,
    -9, -9,
];
/// Bias and requantization per block of channels as the kernel loads them.
static DENSE2_CHANNELS: [tiled::ChannelBlock; DENSE2_BLOCKS] = tiled::channel_blocks(
    &DENSE2_BIAS,
    &DENSE2_MULTIPLIER,
    &DENSE2_SHIFT,
);
const DENSE2_OUTPUT_ZERO_POINT: i32 = -128;
/// Output clamp: the fused ReLU (the zero point) and int8's top.
const DENSE2_CLAMP_MIN: i32 = -128;
const DENSE2_CLAMP_MAX: i32 = 127;
const _: () = assert!(
    DENSE2_OUTPUT_ZERO_POINT == i8::MIN as i32 && DENSE2_CLAMP_MIN == i8::MIN as i32 &&
    DENSE2_CLAMP_MAX == i8::MAX as i32
);
const _: () = assert!(DENSE2_ROW_LEN == DENSE2_IN_FEATURES);
const _: () = assert!(
    DENSE2_READ_AT + DENSE2_IN_FEATURES <= ARENA_BYTES && DENSE2_WRITE_AT +
    DENSE2_OUT_CHANNELS <= ARENA_BYTES
);
const _: () = assert!(
    DENSE2_WRITE_AT + DENSE2_OUT_CHANNELS <= DENSE2_READ_AT || DENSE2_READ_AT +
    DENSE2_IN_FEATURES <= DENSE2_WRITE_AT
);
/// dense2: Dense 100 -> 50, relu (ONNX node `sequential_1/dense_1_2/MatMul`). Reads arena 0..100, writes 7463..7513.
fn dense2(arena: &mut [u8; ARENA_BYTES]) {
    let (input, outputs) = regions(
        arena,
        DENSE2_READ_AT,
        DENSE2_IN_FEATURES,
        DENSE2_WRITE_AT,
        DENSE2_OUT_CHANNELS,
    );
    tiled::relu_rows(
        input,
        1,
        DENSE2_ROW_LEN,
        DENSE2_ROW_LEN,
        DENSE2_WEIGHT,
        &DENSE2_CHANNELS,
        outputs,
        DENSE2_OUT_CHANNELS,
    );
}
const DENSE3_IN_FEATURES: usize = 50;
const DENSE3_READ_AT: usize = 7463;
const DENSE3_WRITE_AT: usize = 0;
const DENSE3_OUT_CHANNELS: usize = 10;
const DENSE3_ROW_LEN: usize = 50;
/// Blocks of `tiled::LANES` output channels (the last one zero-padded).
const DENSE3_BLOCKS: usize = DENSE3_OUT_CHANNELS.div_ceil(tiled::LANES);
/// Byte offset of the weights in [`WEIGHTS`]: int8, symmetric per output channel, packed
/// `[group][block][lane][tiled::GROUP]` (zero past the row and the channels).
const DENSE3_WEIGHT_AT: usize = 245120;
static DENSE3_WEIGHT: &[u8] = weights(
    DENSE3_WEIGHT_AT,
    tiled::packed_len(DENSE3_OUT_CHANNELS, DENSE3_ROW_LEN),
);
/// int32 biases at scale s_in * s_w[c], the input zero point folded in, minus
/// `128 * sum(w[c])` (the inputs' offset).
const DENSE3_BIAS: [i32; DENSE3_OUT_CHANNELS] = [
    -483, 16, 323, -259, 159, -60, -106, 142, -62, 160,
];
/// Requantization multipliers (Q31) and shifts per output channel: s_in s_w[c] / s_out.
const DENSE3_MULTIPLIER: [i32; DENSE3_OUT_CHANNELS] = [
    1315574366, 1269110493, 1267093680, 1274223567, 1287509230, 1435407326, 1513840005,
    1297345391, 1302151643, 1314652065,
];
const DENSE3_SHIFT: [i32; DENSE3_OUT_CHANNELS] = [
    -8, -8, -8, -8, -8, -8, -8, -8, -8, -8,
];
/// Bias and requantization per block of channels as the kernel loads them.
static DENSE3_CHANNELS: [tiled::ChannelBlock; DENSE3_BLOCKS] = tiled::channel_blocks(
    &DENSE3_BIAS,
    &DENSE3_MULTIPLIER,
    &DENSE3_SHIFT,
);
const DENSE3_OUTPUT_ZERO_POINT: i32 = -128;
/// Output clamp: the fused ReLU (the zero point) and int8's top.
const DENSE3_CLAMP_MIN: i32 = -128;
const DENSE3_CLAMP_MAX: i32 = 127;
const _: () = assert!(
    DENSE3_OUTPUT_ZERO_POINT == i8::MIN as i32 && DENSE3_CLAMP_MIN == i8::MIN as i32 &&
    DENSE3_CLAMP_MAX == i8::MAX as i32
);
const _: () = assert!(DENSE3_ROW_LEN == DENSE3_IN_FEATURES);
const _: () = assert!(
    DENSE3_READ_AT + DENSE3_IN_FEATURES <= ARENA_BYTES && DENSE3_WRITE_AT +
    DENSE3_OUT_CHANNELS <= ARENA_BYTES
);
const _: () = assert!(
    DENSE3_WRITE_AT + DENSE3_OUT_CHANNELS <= DENSE3_READ_AT || DENSE3_READ_AT +
    DENSE3_IN_FEATURES <= DENSE3_WRITE_AT
);
/// dense3: Dense 50 -> 10, relu (ONNX node `sequential_1/dense_2_1/MatMul`). Reads arena 7463..7513, writes 0..10.
fn dense3(arena: &mut [u8; ARENA_BYTES]) {
    let (input, outputs) = regions(
        arena,
        DENSE3_READ_AT,
        DENSE3_IN_FEATURES,
        DENSE3_WRITE_AT,
        DENSE3_OUT_CHANNELS,
    );
    tiled::relu_rows(
        input,
        1,
        DENSE3_ROW_LEN,
        DENSE3_ROW_LEN,
        DENSE3_WEIGHT,
        &DENSE3_CHANNELS,
        outputs,
        DENSE3_OUT_CHANNELS,
    );
}
const DENSE4_IN_FEATURES: usize = 10;
const DENSE4_READ_AT: usize = 0;
const DENSE4_WRITE_AT: usize = 7511;
const DENSE4_OUT_CHANNELS: usize = 2;
const DENSE4_ROW_LEN: usize = 10;
/// Output channels of the narrower last block.
const DENSE4_LAST_LANES: usize = 2;
/// Byte offset of the weights in [`WEIGHTS`]: offset-binary (`w + VALUE_OFFSET`), symmetric per
/// output channel, in blocks of [`CHANNEL_BLOCK`] output channels, `[row][lane]` inside a block.
const DENSE4_WEIGHT_AT: usize = 245952;
static DENSE4_WEIGHT: &[u8] = weights(
    DENSE4_WEIGHT_AT,
    DENSE4_OUT_CHANNELS * DENSE4_ROW_LEN,
);
/// int32 biases at scale s_in * s_w[c], the input zero point folded in, minus
/// `VALUE_OFFSET * sum(w[c])` (the weights' offset).
static DENSE4_BIAS: [i32; DENSE4_OUT_CHANNELS] = [132, 47];
/// Requantization multipliers (Q31) and shifts per output channel: s_in s_w[c] / s_out.
const DENSE4_MULTIPLIER: [i32; DENSE4_OUT_CHANNELS] = [2084349064, 2022686047];
const DENSE4_SHIFT: [i32; DENSE4_OUT_CHANNELS] = [-8, -8];
/// The same, in pieces for 32-bit arithmetic (every channel saturates int8 at
/// [`SPLIT_ACC_MAX`], which the compiler checked).
static DENSE4_SPLIT_MULTIPLIER: [SplitMultiplier; DENSE4_OUT_CHANNELS] = split_multipliers(
    &DENSE4_MULTIPLIER,
    &DENSE4_SHIFT,
);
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
/// dense4: Dense 10 -> 2, tanh (ONNX node `sequential_1/dense_3_1/MatMul`). Reads arena 0..10, writes 7511..7513.
fn dense4(arena: &mut [u8; ARENA_BYTES]) {
    let (window, outputs) = regions(
        arena,
        DENSE4_READ_AT,
        DENSE4_IN_FEATURES,
        DENSE4_WRITE_AT,
        DENSE4_OUT_CHANNELS,
    );
    let input_offset = VALUE_OFFSET * kernels::sum_u8(window);
    let mut last_sums = [0i32; DENSE4_LAST_LANES];
    kernels::dot_block(window, DENSE4_WEIGHT, &mut last_sums);
    for (((y, sum), bias), split) in outputs
        .iter_mut()
        .zip(&last_sums)
        .zip(DENSE4_BIAS.iter())
        .zip(DENSE4_SPLIT_MULTIPLIER.iter())
    {
        let acc = bias + sum - input_offset;
        *y = to_offset_binary(
            requantize_split(
                acc,
                split,
                DENSE4_OUTPUT_ZERO_POINT,
                DENSE4_CLAMP_MIN,
                DENSE4_CLAMP_MAX,
            ),
        );
    }
}
use tinylidar_runtime::kernels;
/// Output channels per block of `kernels::dot_block` (how the weights were packed).
const CHANNEL_BLOCK: usize = 8;
const _: () = assert!(CHANNEL_BLOCK == kernels::M0_CHANNEL_BLOCK);
/// The accumulator up to which the compiler checked that each split channel saturates; the
/// runtime's `kernels::ReluChannel` must split at the same.
const _: () = assert!(kernels::SPLIT_ACC_MAX == 2097151);
/// Stored activations and weights are `v + VALUE_OFFSET`, as a `u8`.
const VALUE_OFFSET: i32 = 128;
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
fn regions(
    arena: &mut [u8; ARENA_BYTES],
    read_at: usize,
    read_len: usize,
    write_at: usize,
    write_len: usize,
) -> (&[u8], &mut [u8]) {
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
use tinylidar_runtime::kernels::tiled;
/// The blocks and groups the weights of the tiled layers were packed in.
const _: () = assert!(tiled::LANES == 16 && tiled::GROUP == 4);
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
/// Quotients beyond this saturate the int8 code whatever the zero point; clamping to it
/// keeps [`ROUNDING_MAGIC`]'s trick exact.
const QUOTIENT_LIMIT: f32 = 1024.0;
/// 1.5 * 2^23: `v + ROUNDING_MAGIC` has `v` rounded to the nearest integer (ties to even) in
/// its low mantissa bits, for `|v| <= QUOTIENT_LIMIT`.
const ROUNDING_MAGIC: f32 = 12582912.0;
/// Round half away from zero without std and without a float-to-int conversion: round to
/// nearest (ties to even) by [`ROUNDING_MAGIC`], read the integer from the bits, and move
/// the ties the wrong way. NaN gives 0; beyond +-[`QUOTIENT_LIMIT`] the limit.
#[inline(always)]
fn round_half_away_from_zero(v: f32) -> i32 {
    let v = if v.is_nan() { 0.0 } else { v.clamp(-QUOTIENT_LIMIT, QUOTIENT_LIMIT) };
    let shifted = v + ROUNDING_MAGIC;
    let nearest = shifted.to_bits() as i32 - ROUNDING_MAGIC.to_bits() as i32;
    let tie = v - (shifted - ROUNDING_MAGIC);
    nearest + (tie == 0.5 && v > 0.0) as i32 - (tie == -0.5 && v < 0.0) as i32
}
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
const EXP_TAYLOR: [f32; 7] = [
    1.0, 1.0, 0.5,
    1.0 / 6.0,
    1.0 / 24.0,
    1.0 / 120.0,
    1.0 / 720.0,
];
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
