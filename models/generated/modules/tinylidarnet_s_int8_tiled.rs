//! tinylidarnet_s.onnx compiled to int8 by tinylidar-compile 0.1.0: do not edit by hand.
//!
//! - Source model: `tinylidarnet_s.onnx`, sha256 `7df74e30a549edd794bf3e4395d1f600ea3c264e09a5db266e44c22ae2285d61`
//! - Input: 271 positions x 1 channels, channels-last (`[position][channel]`); output: 2 values
//! - Parameters: 54,286; multiply-accumulates per inference: 240,752
//! - RAM: 1,855 B of scratch (the caller's [`Scratch`]) + 1084 B input + 8 B output (f32), + a 64 B row buffer on the stack
//! - Flash: 64,380 B of constants plus code; the weight matrices (59,604 B, 5,716 B of them the zero padding of the kernel's packing) are in `tinylidarnet_s_int8_tiled.weights.bin` (sha256 `e4e96da45070b343da75dfa4b1b7cd054660d268cc30367c12e3c687732c938a`), next to this file
//! - Input `scan` quantized `q = clamp(round(x / 3.9215688e-2) - 128, -128, 127)` (round half away from zero); output `controls`
//! - Calibration: min/max + bias correction over 400 scans (bundled recorded scans); the output is int8 at scale 8.630887e-3, zero point -87, then tanh in f32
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
//! | conv1 | Conv1d k10 s4 relu | 271x1 | 66x24 | 264 | 15840 | 528 | 3.250337e-2 | -128 | 0..271 | 271..1855 | no |
//! | conv2 | Conv1d k8 s4 relu | 66x24 | 15x36 | 6948 | 103680 | 7344 | 2.5903577e-2 | -128 | 271..1855 | 271..811 | yes |
//! | conv3 | Conv1d k4 s2 relu | 15x36 | 6x48 | 6960 | 41472 | 7488 | 2.5078807e-2 | -128 | 271..811 | 1567..1855 | no |
//! | conv4 | Conv1d k3 s1 relu | 6x48 | 4x64 | 9280 | 36864 | 9984 | 1.1162882e-2 | -128 | 1567..1855 | 0..256 | no |
//! | conv5 | Conv1d k3 s1 relu | 4x64 | 2x64 | 12352 | 24576 | 13056 | 1.0236507e-2 | -128 | 0..256 | 1727..1855 | no |
//! | dense1 | Dense relu | 128 | 100 | 12900 | 12800 | 14000 | 7.859494e-3 | -128 | 1727..1855 | 0..100 | no |
//! | dense2 | Dense relu | 100 | 50 | 5050 | 5000 | 5600 | 4.987502e-3 | -128 | 0..100 | 1805..1855 | no |
//! | dense3 | Dense relu | 50 | 10 | 510 | 500 | 620 | 5.1530953e-3 | -128 | 1805..1855 | 0..10 | no |
//! | dense4 | Dense tanh | 10 | 2 | 22 | 20 | 44 | 8.630887e-3 | -87 | 0..10 | 1853..1855 | no |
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
pub const SOURCE_MODEL: &str = "tinylidarnet_s.onnx";
/// sha256 of the ONNX model's bytes.
pub const SOURCE_SHA256: &str = "7df74e30a549edd794bf3e4395d1f600ea3c264e09a5db266e44c22ae2285d61";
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
pub const WEIGHT_BYTES: usize = 58664;
/// Bytes of [`Scratch`], the only RAM the model needs besides its input and output.
pub const SCRATCH_BYTES: usize = core::mem::size_of::<Scratch>();
/// Bytes of the activation arena ([`Scratch`]).
pub const ARENA_BYTES: usize = 1855;
/// The input quantization: `q = round(x / INPUT_QUANT_SCALE) + INPUT_ZERO_POINT`.
pub const INPUT_QUANT_SCALE: f32 = 0.039215688;
pub const INPUT_ZERO_POINT: i32 = -128;
/// The int8 output's real value is `OUTPUT_QUANT_SCALE * (q - OUTPUT_ZERO_POINT)` (before tanh).
pub const OUTPUT_QUANT_SCALE: f32 = 0.008630887;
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
/// Beams of the scan the model takes. From the model's metadata (`tinylidar.scan.beams`).
pub const SCAN_BEAMS: usize = 271;
/// The model takes every n-th beam of a 1081-beam Hokuyo UST-10LX scan. From the model's metadata (`tinylidar.scan.decimation`).
pub const SCAN_DECIMATION: usize = 4;
/// Angle of the first beam. From the model's metadata (`tinylidar.scan.angle_min_rad`).
pub const SCAN_ANGLE_MIN_RAD: f32 = -2.3561945;
/// Angle between the model's beams. From the model's metadata (`tinylidar.scan.angle_increment_rad`).
pub const SCAN_ANGLE_INCREMENT_RAD: f32 = 0.017453292;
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
pub const WEIGHTS_FILE: &str = "tinylidarnet_s_int8_tiled.weights.bin";
/// sha256 of [`WEIGHTS_FILE`]'s bytes.
pub const WEIGHTS_SHA256: &str = "e4e96da45070b343da75dfa4b1b7cd054660d268cc30367c12e3c687732c938a";
/// Bytes of [`WEIGHTS_FILE`].
pub const WEIGHTS_LEN: usize = 59604;
/// Bytes aligned to a cache line: every layer's weights start on one.
#[repr(C, align(64))]
struct CacheAligned([u8; WEIGHTS_LEN]);
/// The weight matrices of every layer, one after another (each layer's `*_WEIGHT_AT`), in
/// flash. A file of another length does not compile.
static WEIGHTS: CacheAligned = CacheAligned(
    *include_bytes!("tinylidarnet_s_int8_tiled.weights.bin"),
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
    129, -95, 136, 96, 148, -13, -10, 54, 253, -235, 85, 92, 92, 119, 82, -87, -176, -455, -45, -85,
    -8, -214, 582, 206,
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
/// conv1: Conv1d 271x1 -> 66x24, k10 s4 d1, relu (ONNX node `sequential_2_1/conv1d_10_1/convolution`). Reads arena 0..271, writes 271..1855.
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
    54, -4, 68, -31, -88, 104, 48, -24, 5, 170, 96, -304, 68, 271, 198, 209, 406, 45, -105, -97,
    408, 63, 176, 259, -20, -151, 327, -222, 97, -125, -171, -76, -246, -324, 453, 92,
];
/// Requantization multipliers (Q31) and shifts per output channel: s_in s_w[c] / s_out.
const CONV2_MULTIPLIER: [i32; CONV2_OUT_CHANNELS] = [
    1479967379, 1599923196, 1587188091, 1683216219, 1524680861, 1214540082, 1212005058,
    1261947834, 1714954000, 1646020674, 1756373325, 1546422940, 1453667286, 1550253541,
    1452347857, 1611209257, 1525013650, 1276497616, 1412683541, 1614150870, 1319244563,
    1769382595, 1253906863, 1444499379, 2141413854, 1320305406, 1367074645, 1407191245,
    1406344658, 1515409359, 1254309036, 1333593579, 1599973789, 1497726595, 1331583357,
    1716259777,
];
const CONV2_SHIFT: [i32; CONV2_OUT_CHANNELS] = [
    -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9,
    -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9,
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
/// conv2: Conv1d 66x24 -> 15x36, k8 s4 d1, relu (ONNX node `sequential_2_1/conv1d_11_1/convolution`). Reads arena 271..1855, writes 271..811; in place: a stored row never reaches input a later row reads (out_channels <= stride * in_channels).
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
    -500, -46, -705, -296, -84, -100, -100, 124, 85, 391, -204, 351, -3, 377, 409, -49, 342, -231,
    421, 169, -188, 554, 61, -41, -83, 167, -22, -307, 17, 40, 55, 62, -213, 257, -359, 514, 238,
    -238, 111, 993, -157, 249, -216, 87, 54, 498, 546, 30,
];
/// Requantization multipliers (Q31) and shifts per output channel: s_in s_w[c] / s_out.
const CONV3_MULTIPLIER: [i32; CONV3_OUT_CHANNELS] = [
    1408972537, 1500317704, 1297573297, 1283302862, 1298201954, 1379737700, 1336416464,
    1224271430, 1412831337, 1313877776, 1195319256, 1425627371, 1280883692, 1481611903,
    1518997723, 1243296516, 1311575611, 1605802285, 1401767381, 1280564142, 1342511060,
    1345609391, 1492485478, 1450240824, 1187714695, 1357808895, 1361547781, 1281491327,
    1231742327, 1198517009, 1319601260, 1247588699, 1578632429, 1352437882, 1272918728,
    1478756970, 1402556275, 1232586353, 1380647698, 1329497277, 1225762092, 1386491361,
    1515554061, 1473258507, 1740471200, 1243879296, 1469100648, 1545318001,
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
/// conv3: Conv1d 15x36 -> 6x48, k4 s2 d1, relu (ONNX node `sequential_2_1/conv1d_12_1/convolution`). Reads arena 271..811, writes 1567..1855.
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
    387, -9, -52, -178, -169, -125, 195, 201, 29, 209, 98, -409, 68, -234, 18, -16, -52, -147, -91,
    -49, -208, 97, 433, -212, -2, -135, -211, 316, 280, -71, 284, 756, -66, 188, 356, -12, -9, 20,
    77, 221, 169, 81, -67, -471, -172, -383, 555, 461, -183, -451, -60, 154, -214, -550, -79, 162,
    109, 261, -54, 96, -737, 107, -35, -151,
];
/// Requantization multipliers (Q31) and shifts per output channel: s_in s_w[c] / s_out.
const CONV4_MULTIPLIER: [i32; CONV4_OUT_CHANNELS] = [
    1482647136, 1318023385, 1750878034, 1766102458, 1544024782, 1470565112, 1433159563,
    1381342115, 1529363129, 1457466966, 1320910711, 1538086647, 1544744565, 1303805306,
    1632180758, 1380467046, 1387147825, 1474310541, 1546901469, 1295636362, 1289169390,
    1346547540, 1641195151, 1321414674, 1392864676, 1680297638, 1473439497, 1381004079,
    1474269706, 1429395011, 1596142308, 1399101594, 1291717529, 1462531469, 1688435237,
    1404819452, 1392239072, 1407411877, 1752749814, 1560567849, 1270757131, 1291818178,
    1299953332, 1411794845, 1513228265, 1371278242, 1353042694, 1486966695, 1540924512,
    1477949713, 1514144169, 1371324541, 1442350811, 1533318195, 1438488773, 1445949293,
    1288005027, 1416962872, 1422082445, 1281766815, 1431393752, 1338284706, 1547763166,
    1283496392,
];
const CONV4_SHIFT: [i32; CONV4_OUT_CHANNELS] = [
    -8, -8, -8, -8, -8, -8, -8, -8, -8, -8, -8, -8, -8, -8, -8, -8, -8, -8, -8, -8, -8, -8, -8, -8,
    -8, -8, -8, -8, -8, -8, -8, -8, -8, -8, -8, -8, -8, -8, -8, -8, -8, -8, -8, -8, -8, -8, -8, -8,
    -8, -8, -8, -8, -8, -8, -8, -8, -8, -8, -8, -8, -8, -8, -8, -8,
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
/// conv4: Conv1d 6x48 -> 4x64, k3 s1 d1, relu (ONNX node `sequential_2_1/conv1d_13_1/convolution`). Reads arena 1567..1855, writes 0..256.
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
    -291, -1091, 244, 581, 431, -48, -329, 261, 645, 69, -595, 493, 2751, 13, -298, -58, -842, 125,
    -34, 283, -112, -285, 591, 774, 1275, 124, 633, -378, 649, -147, -529, 1943, 205, -462, 277,
    279, 274, 161, -86, -42, 349, 411, 526, 570, 753, -317, -332, 384, 1342, 450, 66, 107, -387,
    293, 451, -33, 853, 823, -675, 130, -461, -683, 278, -151,
];
/// Requantization multipliers (Q31) and shifts per output channel: s_in s_w[c] / s_out.
const CONV5_MULTIPLIER: [i32; CONV5_OUT_CHANNELS] = [
    1311352347, 1316119547, 1273892986, 1413470336, 1399765597, 1166967597, 1165566735,
    1210370848, 1373224467, 1478389288, 1566443947, 1290473846, 1231569275, 1217598768,
    1344641089, 1319243429, 1750469611, 1175776859, 1576400168, 1269052086, 1179759878,
    1207591598, 1354553900, 1289310556, 1330382482, 1204051618, 1347311184, 1302570024,
    1221337655, 1410807918, 1632149033, 1253716032, 1178508651, 1224258582, 1504464627,
    1235569602, 1174165506, 1217110504, 1422534060, 1177183444, 1276042434, 1336988556,
    1177132077, 1238419900, 1447463976, 1195695444, 1319650454, 1250505330, 1418076736,
    1443952610, 1247540434, 1170813126, 1670135043, 1182239163, 1727615583, 1536095673,
    1651613412, 1495236892, 1243098882, 1281512158, 1155084703, 1335570247, 1426388522,
    1179914677,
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
/// conv5: Conv1d 4x64 -> 2x64, k3 s1 d1, relu (ONNX node `sequential_2_1/conv1d_14_1/convolution`). Reads arena 0..256, writes 1727..1855.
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
const DENSE1_IN_FEATURES: usize = 128;
const DENSE1_READ_AT: usize = 1727;
const DENSE1_WRITE_AT: usize = 0;
const DENSE1_OUT_CHANNELS: usize = 100;
const DENSE1_ROW_LEN: usize = 128;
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
    -104, 540, 240, -48, -111, -54, 1341, 227, -54, -472, 842, -20, -152, -425, 284, -134, -224,
    464, -372, -41, -213, -339, -129, -562, 271, 21, -36, -152, 161, -307, -346, -75, 141, -41, 214,
    -28, 455, 49, -160, -423, 68, 32, 811, -75, 531, -275, -580, 8, 171, 323, 436, -173, 87, -100,
    -63, 164, -254, -465, 380, 66, 843, 38, 141, -349, -580, 392, 81, 73, -353, 59, -456, -259,
    -254, -369, 70, 336, 1274, -75, -303, 278, -8, 100, -245, -220, -400, 121, 46, -129, 486, -141,
    36, -544, 106, 543, -89, 136, 558, 365, 169, 541,
];
/// Requantization multipliers (Q31) and shifts per output channel: s_in s_w[c] / s_out.
const DENSE1_MULTIPLIER: [i32; DENSE1_OUT_CHANNELS] = [
    1806514330, 1822944144, 1921376155, 1815529289, 2115913875, 2128150879, 1089600150,
    2018180888, 1135628536, 1086940925, 1930579665, 1958387415, 1792419820, 2070755393,
    2033603928, 1890647108, 1815341738, 1991541623, 1982649031, 1978569919, 1811187105,
    1827006585, 1940524377, 1948673099, 1826266050, 1175828083, 1147261125, 1816283161,
    1918599064, 1974399448, 1818356560, 1817233754, 1201865934, 1819206458, 2015387793,
    1875077028, 2064659397, 1818758169, 1829004797, 1196137205, 2008304028, 1781650049,
    1838650928, 1866760093, 1888121086, 1833226282, 1941644682, 1808089760, 1910455010,
    1901269171, 2018497475, 1926065767, 2051329928, 1776563162, 1816441538, 1858140576,
    1837074164, 1904252151, 1999842220, 1115617246, 1900898404, 1917226690, 1796653641,
    2094748269, 1787060358, 2048923272, 1829115327, 1823123693, 1830561388, 1904855983,
    2135815302, 1824330022, 2000599260, 1807844860, 1789856787, 1074299228, 2113894824,
    1814008374, 1876695636, 2113068932, 1803099066, 1177093094, 2082810347, 1981340508,
    1922323080, 1778558206, 2116700256, 1108384440, 1826338570, 1819401511, 1854161824,
    1135328288, 1808695258, 1935683056, 1820300757, 1968842933, 1820609508, 1916549338,
    1825913787, 1155803788,
];
const DENSE1_SHIFT: [i32; DENSE1_OUT_CHANNELS] = [
    -9, -9, -9, -9, -9, -9, -8, -9, -8, -8, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9,
    -9, -8, -8, -9, -9, -9, -9, -9, -8, -9, -9, -9, -9, -9, -9, -8, -9, -9, -9, -9, -9, -9, -9, -9,
    -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -8, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9,
    -9, -9, -9, -8, -9, -9, -9, -9, -9, -8, -9, -9, -9, -9, -9, -8, -9, -9, -9, -8, -9, -9, -9, -9,
    -9, -9, -9, -8,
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
/// dense1: Dense 128 -> 100, relu (ONNX node `sequential_2_1/dense_8_1/MatMul`). Reads arena 1727..1855, writes 0..100.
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
const DENSE2_WRITE_AT: usize = 1805;
const DENSE2_OUT_CHANNELS: usize = 50;
const DENSE2_ROW_LEN: usize = 100;
/// Blocks of `tiled::LANES` output channels (the last one zero-padded).
const DENSE2_BLOCKS: usize = DENSE2_OUT_CHANNELS.div_ceil(tiled::LANES);
/// Byte offset of the weights in [`WEIGHTS`]: int8, symmetric per output channel, packed
/// `[group][block][lane][tiled::GROUP]` (zero past the row and the channels).
const DENSE2_WEIGHT_AT: usize = 52352;
static DENSE2_WEIGHT: &[u8] = weights(
    DENSE2_WEIGHT_AT,
    tiled::packed_len(DENSE2_OUT_CHANNELS, DENSE2_ROW_LEN),
);
/// int32 biases at scale s_in * s_w[c], the input zero point folded in, minus
/// `128 * sum(w[c])` (the inputs' offset).
const DENSE2_BIAS: [i32; DENSE2_OUT_CHANNELS] = [
    178, -322, 386, 491, -2, -623, -127, 69, 346, 197, -128, 589, -267, -121, -1395, -853, -297, 3,
    -229, 174, -1006, 346, -350, 683, 551, 151, -348, 121, -133, 566, -32, -186, 299, -227, -537,
    -426, 327, -338, 116, -1413, 1806, -138, 396, -5, 531, 197, 623, 287, -132, 377,
];
/// Requantization multipliers (Q31) and shifts per output channel: s_in s_w[c] / s_out.
const DENSE2_MULTIPLIER: [i32; DENSE2_OUT_CHANNELS] = [
    1348183952, 1348941564, 1354975636, 1322388422, 1345802193, 1356439930, 1399127532,
    1395485103, 1391270430, 1381142206, 1344190956, 1339016863, 1340243142, 1379669340,
    1430662338, 1407855303, 1391411726, 1333631482, 1360972896, 1579321772, 1431369020,
    1511121030, 1364197287, 1587314623, 1434356001, 1496295852, 1361682805, 1363752825,
    1384492463, 1453321220, 1360480630, 1397224424, 1564882863, 1652028755, 1404008040,
    1322856383, 1448965756, 1362849883, 1378796553, 1400490669, 1470622456, 1351117683,
    1369346973, 1341944341, 1437375256, 1344768948, 1422882491, 1383962073, 1441117832,
    1359915950,
];
const DENSE2_SHIFT: [i32; DENSE2_OUT_CHANNELS] = [
    -8, -8, -8, -8, -8, -8, -8, -8, -8, -8, -8, -8, -8, -8, -8, -8, -8, -8, -8, -8, -8, -8, -8, -8,
    -8, -8, -8, -8, -8, -8, -8, -8, -8, -8, -8, -8, -8, -8, -8, -8, -8, -8, -8, -8, -8, -8, -8, -8,
    -8, -8,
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
/// dense2: Dense 100 -> 50, relu (ONNX node `sequential_2_1/dense_9_1/MatMul`). Reads arena 0..100, writes 1805..1855.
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
const DENSE3_READ_AT: usize = 1805;
const DENSE3_WRITE_AT: usize = 0;
const DENSE3_OUT_CHANNELS: usize = 10;
const DENSE3_ROW_LEN: usize = 50;
/// Blocks of `tiled::LANES` output channels (the last one zero-padded).
const DENSE3_BLOCKS: usize = DENSE3_OUT_CHANNELS.div_ceil(tiled::LANES);
/// Byte offset of the weights in [`WEIGHTS`]: int8, symmetric per output channel, packed
/// `[group][block][lane][tiled::GROUP]` (zero past the row and the channels).
const DENSE3_WEIGHT_AT: usize = 58752;
static DENSE3_WEIGHT: &[u8] = weights(
    DENSE3_WEIGHT_AT,
    tiled::packed_len(DENSE3_OUT_CHANNELS, DENSE3_ROW_LEN),
);
/// int32 biases at scale s_in * s_w[c], the input zero point folded in, minus
/// `128 * sum(w[c])` (the inputs' offset).
const DENSE3_BIAS: [i32; DENSE3_OUT_CHANNELS] = [
    -210, 319, 921, 345, 416, -225, 225, 644, -264, 267,
];
/// Requantization multipliers (Q31) and shifts per output channel: s_in s_w[c] / s_out.
const DENSE3_MULTIPLIER: [i32; DENSE3_OUT_CHANNELS] = [
    1308923766, 1281656664, 1323975883, 1305249657, 1322163048, 1301464173, 1314686235,
    1351557535, 1324259584, 1261221791,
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
/// dense3: Dense 50 -> 10, relu (ONNX node `sequential_2_1/dense_10_1/MatMul`). Reads arena 1805..1855, writes 0..10.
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
const DENSE4_WRITE_AT: usize = 1853;
const DENSE4_OUT_CHANNELS: usize = 2;
const DENSE4_ROW_LEN: usize = 10;
/// Output channels of the narrower last block.
const DENSE4_LAST_LANES: usize = 2;
/// Byte offset of the weights in [`WEIGHTS`]: offset-binary (`w + VALUE_OFFSET`), symmetric per
/// output channel, in blocks of [`CHANNEL_BLOCK`] output channels, `[row][lane]` inside a block.
const DENSE4_WEIGHT_AT: usize = 59584;
static DENSE4_WEIGHT: &[u8] = weights(
    DENSE4_WEIGHT_AT,
    DENSE4_OUT_CHANNELS * DENSE4_ROW_LEN,
);
/// int32 biases at scale s_in * s_w[c], the input zero point folded in, minus
/// `VALUE_OFFSET * sum(w[c])` (the weights' offset).
static DENSE4_BIAS: [i32; DENSE4_OUT_CHANNELS] = [129, 119];
/// Requantization multipliers (Q31) and shifts per output channel: s_in s_w[c] / s_out.
const DENSE4_MULTIPLIER: [i32; DENSE4_OUT_CHANNELS] = [1664494957, 1615795468];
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
/// dense4: Dense 10 -> 2, tanh (ONNX node `sequential_2_1/dense_11_1/MatMul`). Reads arena 0..10, writes 1853..1855.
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
