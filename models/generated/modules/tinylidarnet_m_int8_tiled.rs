//! tinylidarnet_m.onnx compiled to int8 by tinylidar-compile 0.1.0: do not edit by hand.
//!
//! - Source model: `tinylidarnet_m.onnx`, sha256 `96283260211f2722cd5ac30dc96fe7eb96f762c058849d2a048d4d7dc014da50`
//! - Input: 541 positions x 1 channels, channels-last (`[position][channel]`); output: 2 values
//! - Parameters: 111,886; multiply-accumulates per inference: 687,680
//! - RAM: 3,733 B of scratch (the caller's [`Scratch`]) + 2164 B input + 8 B output (f32), + a 64 B row buffer on the stack
//! - Flash: 128,892 B of constants plus code; the weight matrices (124,116 B, 12,628 B of them the zero padding of the kernel's packing) are in `tinylidarnet_m_int8_tiled.weights.bin` (sha256 `5d9911826eb1b616bf6b56242ea9fd72a4840bbede8b53e885e8babf0501cb25`), next to this file
//! - Input `scan` quantized `q = clamp(round(x / 3.9215688e-2) - 128, -128, 127)` (round half away from zero); output `controls`
//! - Calibration: min/max + bias correction over 400 scans (bundled recorded scans); the output is int8 at scale 8.993305e-3, zero point -88, then tanh in f32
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
//! | conv1 | Conv1d k10 s4 relu | 541x1 | 133x24 | 264 | 31920 | 528 | 3.2953225e-2 | -128 | 0..541 | 541..3733 | no |
//! | conv2 | Conv1d k8 s4 relu | 133x24 | 32x36 | 6948 | 221184 | 7344 | 2.8807284e-2 | -128 | 541..3733 | 541..1693 | yes |
//! | conv3 | Conv1d k4 s2 relu | 32x36 | 15x48 | 6960 | 103680 | 7488 | 2.8074052e-2 | -128 | 541..1693 | 3013..3733 | no |
//! | conv4 | Conv1d k3 s1 relu | 15x48 | 13x64 | 9280 | 119808 | 9984 | 1.3096245e-2 | -128 | 3013..3733 | 0..832 | no |
//! | conv5 | Conv1d k3 s1 relu | 13x64 | 11x64 | 12352 | 135168 | 13056 | 9.865994e-3 | -128 | 0..832 | 3029..3733 | no |
//! | dense1 | Dense relu | 704 | 100 | 70500 | 70400 | 71600 | 6.657761e-3 | -128 | 3029..3733 | 0..100 | no |
//! | dense2 | Dense relu | 100 | 50 | 5050 | 5000 | 5600 | 5.812533e-3 | -128 | 0..100 | 3683..3733 | no |
//! | dense3 | Dense relu | 50 | 10 | 510 | 500 | 620 | 5.6822863e-3 | -128 | 3683..3733 | 0..10 | no |
//! | dense4 | Dense tanh | 10 | 2 | 22 | 20 | 44 | 8.993305e-3 | -88 | 0..10 | 3731..3733 | no |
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
pub const SOURCE_MODEL: &str = "tinylidarnet_m.onnx";
/// sha256 of the ONNX model's bytes.
pub const SOURCE_SHA256: &str = "96283260211f2722cd5ac30dc96fe7eb96f762c058849d2a048d4d7dc014da50";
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
pub const WEIGHT_BYTES: usize = 116264;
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
/// Beams of the scan the model takes. From the model's metadata (`tinylidar.scan.beams`).
pub const SCAN_BEAMS: usize = 541;
/// The model takes every n-th beam of a 1081-beam Hokuyo UST-10LX scan. From the model's metadata (`tinylidar.scan.decimation`).
pub const SCAN_DECIMATION: usize = 2;
/// Angle of the first beam. From the model's metadata (`tinylidar.scan.angle_min_rad`).
pub const SCAN_ANGLE_MIN_RAD: f32 = -2.3561945;
/// Angle between the model's beams. From the model's metadata (`tinylidar.scan.angle_increment_rad`).
pub const SCAN_ANGLE_INCREMENT_RAD: f32 = 0.008726646;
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
pub const WEIGHTS_FILE: &str = "tinylidarnet_m_int8_tiled.weights.bin";
/// sha256 of [`WEIGHTS_FILE`]'s bytes.
pub const WEIGHTS_SHA256: &str = "5d9911826eb1b616bf6b56242ea9fd72a4840bbede8b53e885e8babf0501cb25";
/// Bytes of [`WEIGHTS_FILE`].
pub const WEIGHTS_LEN: usize = 124116;
/// Bytes aligned to a cache line: every layer's weights start on one.
#[repr(C, align(64))]
struct CacheAligned([u8; WEIGHTS_LEN]);
/// The weight matrices of every layer, one after another (each layer's `*_WEIGHT_AT`), in
/// flash. A file of another length does not compile.
static WEIGHTS: CacheAligned = CacheAligned(
    *include_bytes!("tinylidarnet_m_int8_tiled.weights.bin"),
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
    792, 55, 93, 108, 38, -13, 43, -49, -163, 64, 30, 124, -152, -60, -77, -192, -82, -554, -69, 27,
    906, 189, 8, 323,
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
/// conv1: Conv1d 541x1 -> 133x24, k10 s4 d1, relu (ONNX node `sequential_1_1/conv1d_5_1/convolution`). Reads arena 0..541, writes 541..3733.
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
    -5, 930, 10, 103, 417, -3, 132, 106, 3, -130, -322, 240, 129, -103, 31, 754, 830, 148, 289, 82,
    114, -178, -5, 310, -147, 193, 144, -306, 601, -420, 77, -8, -109, -344, 267, -143,
];
/// Requantization multipliers (Q31) and shifts per output channel: s_in s_w[c] / s_out.
const CONV2_MULTIPLIER: [i32; CONV2_OUT_CHANNELS] = [
    1340486088, 1397596572, 1241964607, 1231078883, 1335808499, 1110594286, 1104921396,
    1103330230, 1144280658, 1222499301, 1438173844, 1272445954, 1257949030, 1149616120,
    1419107976, 1440284367, 1451571726, 1198115907, 1184015347, 1233907311, 1208019142,
    1499290866, 1143797320, 1261274121, 1337496303, 1207996300, 1187169491, 1191969269,
    1208667497, 1133729727, 1292067200, 1212007597, 1148034619, 1163107859, 1170559042,
    1143177883,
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
/// conv2: Conv1d 133x24 -> 32x36, k8 s4 d1, relu (ONNX node `sequential_1_1/conv1d_6_1/convolution`). Reads arena 541..3733, writes 541..1693; in place: a stored row never reaches input a later row reads (out_channels <= stride * in_channels).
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
    -231, 22, -142, 645, -102, -116, 91, 242, 90, -156, -4, 195, 367, -206, 76, 17, -91, 453, 99,
    -90, -20, 602, -122, 89, -91, 40, -11, 335, -122, -15, 17, 304, -30, 7, 63, -179, 96, -186,
    -225, 190, -108, 99, -116, -52, 30, 683, 616, 96,
];
/// Requantization multipliers (Q31) and shifts per output channel: s_in s_w[c] / s_out.
const CONV3_MULTIPLIER: [i32; CONV3_OUT_CHANNELS] = [
    1590684970, 1432103178, 1239820985, 1333191334, 1285025989, 1470280276, 1484506964,
    1200637799, 1229537742, 1290013085, 1440581505, 1414567564, 1258953994, 1240771778,
    1216925129, 1305223139, 1212252205, 1300280305, 1151978867, 1385445914, 1272002797,
    1351736319, 1262581427, 1438853293, 1179930644, 1514389090, 1306076869, 1403159892,
    1218656230, 1208922658, 1295565351, 1269647291, 1245790791, 1196120911, 1308760208,
    1182260933, 1355964778, 1232306716, 1229552321, 1210619479, 1261051412, 1324892947,
    1339375754, 1157763347, 1370417245, 1457603699, 1452931169, 1498367336,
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
/// conv3: Conv1d 32x36 -> 15x48, k4 s2 d1, relu (ONNX node `sequential_1_1/conv1d_7_1/convolution`). Reads arena 541..1693, writes 3013..3733.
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
    -21, -13, 218, -213, -312, 189, -206, -293, 119, -23, 67, -174, 132, -3, 122, -107, 51, 342,
    -86, 181, -94, 18, 279, 273, -287, 335, -166, 136, 227, -137, 410, -88, -99, -87, 813, -42,
    -168, -29, 63, -136, 81, 87, -36, -94, 0, 355, 33, 61, 139, -6, 242, -105, 52, 61, 141, -3,
    -104, 275, 53, 411, 74, -36, 6, 581,
];
/// Requantization multipliers (Q31) and shifts per output channel: s_in s_w[c] / s_out.
const CONV4_MULTIPLIER: [i32; CONV4_OUT_CHANNELS] = [
    1291782576, 1250135387, 1303974958, 1283039276, 1265932843, 1508517064, 1305045765,
    1264776975, 1351473377, 1349242174, 1351619352, 1256672180, 1609379810, 1268392749,
    1860666035, 1438253330, 1382400011, 1576939503, 1261893959, 1239525549, 1227733776,
    1376655793, 1364089829, 1275712102, 1289990397, 1262967647, 1280998363, 1221331434,
    1381006796, 1355049364, 1303915416, 1273340687, 1233051042, 1410771662, 1355629974,
    1334605251, 1326239237, 1200294501, 1212709551, 1233622460, 1212523926, 1232619839,
    1239373262, 1229357616, 1319043222, 1320436438, 1281663896, 1547444636, 1315479994,
    1253103326, 1271143234, 1403366425, 1220633660, 1333974977, 1248365023, 1278991886,
    1228981427, 1483737177, 1376032105, 1287657396, 1336364366, 1318549732, 1253606283,
    1293045319,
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
/// conv4: Conv1d 15x48 -> 13x64, k3 s1 d1, relu (ONNX node `sequential_1_1/conv1d_8_1/convolution`). Reads arena 3013..3733, writes 0..832.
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
    125, 138, 386, -21, 1231, 109, 99, 427, 219, 613, 179, 0, 118, 45, 267, -163, 141, 506, -535,
    312, 101, 88, 109, 205, -451, -287, -144, -580, -122, -176, 108, 787, 180, -46, 299, 147, -222,
    -626, -213, -183, -79, -171, -186, 899, 114, -263, 457, 337, -639, 257, 913, 1767, 1005, -14,
    546, 107, 889, -219, 607, 241, -36, -159, -124, -18,
];
/// Requantization multipliers (Q31) and shifts per output channel: s_in s_w[c] / s_out.
const CONV5_MULTIPLIER: [i32; CONV5_OUT_CHANNELS] = [
    1473731867, 1475590839, 1567032539, 1765142658, 1641360343, 1420496714, 1476984941,
    1489593195, 1540086869, 1554414770, 1466158181, 1453042749, 1894563737, 1684607235,
    1864283776, 1620927278, 1671156573, 1599437550, 1609705650, 1619538953, 1442199168,
    1818769960, 1426613602, 1425040161, 1434114736, 1516717949, 1534762266, 1462276614,
    1574417626, 1440496682, 1514315778, 1796184150, 1434545115, 1561866122, 1583969051,
    1478419651, 1103286797, 1696946354, 1474496626, 1430579104, 1467881226, 1521169391,
    1504979119, 1822728666, 1560362768, 1718260056, 1581791839, 1556813543, 1949159520,
    1702329235, 1703999609, 1474108894, 1581980947, 1927701565, 1411610483, 1807576197,
    1566759496, 1510093544, 1578829479, 1504049378, 1415410578, 1538389310, 1466532660,
    1436967675,
];
const CONV5_SHIFT: [i32; CONV5_OUT_CHANNELS] = [
    -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9,
    -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -8, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9,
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
/// conv5: Conv1d 13x64 -> 11x64, k3 s1 d1, relu (ONNX node `sequential_1_1/conv1d_9_1/convolution`). Reads arena 0..832, writes 3029..3733.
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
const DENSE1_IN_FEATURES: usize = 704;
const DENSE1_READ_AT: usize = 3029;
const DENSE1_WRITE_AT: usize = 0;
const DENSE1_OUT_CHANNELS: usize = 100;
const DENSE1_ROW_LEN: usize = 704;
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
    -1193, -250, -267, 36, 34, -1305, -400, 718, 1052, -1221, 15, 421, 527, -416, -887, -492, 240,
    -675, 656, -201, -243, -316, -384, -1109, 917, -511, 1266, -61, 527, 150, -122, -702, 116, -430,
    -320, -898, 828, 207, 351, 29, 416, -817, -829, 432, 162, -421, -678, 369, 1433, -76, 665, -87,
    631, -67, 754, -286, 48, 564, 265, -111, 1019, 623, -2, -475, 958, 176, -1283, -363, 384, 108,
    -13, -668, -425, -1448, 43, 554, -140, 389, -21, -354, -43, 286, -280, -678, 380, 902, -523,
    -1902, 954, 223, 89, -327, -70, -239, 2357, 1630, -447, -696, 513, 351,
];
/// Requantization multipliers (Q31) and shifts per output channel: s_in s_w[c] / s_out.
const DENSE1_MULTIPLIER: [i32; DENSE1_OUT_CHANNELS] = [
    1509493325, 1166031801, 1237899073, 1104643807, 1642611926, 1381075290, 1579630046,
    1712488121, 1462842743, 1263434899, 1144742730, 1511020158, 1106501442, 1468681203,
    1171229710, 1918271505, 1589458150, 1398306622, 1121441624, 1510358932, 1269948432,
    1573285994, 1413179941, 1617308552, 1324788562, 1220108847, 1559906787, 1422997422,
    1703171776, 1883783045, 1485562859, 1528278424, 1614276510, 1447942869, 1536113745,
    1499169776, 1437652704, 1353353870, 1335782441, 1106089836, 1331655374, 1533224627,
    1566785360, 1618332448, 1258246570, 1116813231, 1427262862, 1434114310, 1457070198,
    1324615384, 1490014849, 1111390551, 1424901530, 1157930454, 1656179200, 1568017808,
    1491571936, 1936693840, 1530102012, 1406062846, 2068715993, 1361066467, 1380983295,
    1706781774, 1259477311, 1797029461, 1284690587, 1507185293, 1536949287, 1281686238,
    1524455699, 1547838463, 1404735272, 1734795112, 1957256340, 1593728426, 1105429274,
    1520827017, 1285876848, 1489307720, 1158430072, 1487078026, 1224337963, 1453555040,
    1309270234, 1206484764, 1971215684, 1551822322, 1461823875, 1107914372, 1415611740,
    1302774912, 1286596022, 1140016557, 1783688286, 1310656514, 1568414999, 1168029706,
    1507838742, 1128457525,
];
const DENSE1_SHIFT: [i32; DENSE1_OUT_CHANNELS] = [
    -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9,
    -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9,
    -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9,
    -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9,
    -9, -9, -9, -9,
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
/// dense1: Dense 704 -> 100, relu (ONNX node `sequential_1_1/dense_4_1/MatMul`). Reads arena 3029..3733, writes 0..100.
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
const DENSE2_WRITE_AT: usize = 3683;
const DENSE2_OUT_CHANNELS: usize = 50;
const DENSE2_ROW_LEN: usize = 100;
/// Blocks of `tiled::LANES` output channels (the last one zero-padded).
const DENSE2_BLOCKS: usize = DENSE2_OUT_CHANNELS.div_ceil(tiled::LANES);
/// Byte offset of the weights in [`WEIGHTS`]: int8, symmetric per output channel, packed
/// `[group][block][lane][tiled::GROUP]` (zero past the row and the channels).
const DENSE2_WEIGHT_AT: usize = 116864;
static DENSE2_WEIGHT: &[u8] = weights(
    DENSE2_WEIGHT_AT,
    tiled::packed_len(DENSE2_OUT_CHANNELS, DENSE2_ROW_LEN),
);
/// int32 biases at scale s_in * s_w[c], the input zero point folded in, minus
/// `128 * sum(w[c])` (the inputs' offset).
const DENSE2_BIAS: [i32; DENSE2_OUT_CHANNELS] = [
    -357, -232, 415, 359, -354, 57, -143, 1017, 411, -394, 175, -157, 287, 178, 5, 229, 335, -241,
    127, -39, -308, -106, -173, -264, 483, 113, -302, -172, -38, 7, 134, -292, 469, -69, 307, -1042,
    -99, 265, 111, -254, 1588, 115, 134, 758, 580, 0, -174, 144, 1063, 459,
];
/// Requantization multipliers (Q31) and shifts per output channel: s_in s_w[c] / s_out.
const DENSE2_MULTIPLIER: [i32; DENSE2_OUT_CHANNELS] = [
    1953952589, 2023599961, 1946028152, 2069507743, 1956002826, 1987362632, 1077231860,
    2084530306, 1152862293, 1105614687, 2073481251, 1895158103, 1976317535, 1984564374,
    1200456931, 2067583740, 1963833284, 2012137604, 1968788660, 1142355706, 2039658932,
    2006524668, 1973898419, 2014391047, 2063196636, 1962384014, 1078552258, 1991801049,
    2018330247, 1241472528, 1976341140, 1996477860, 2057669616, 1961688628, 1963483759,
    1995365360, 2028122682, 1949606830, 1977911806, 1971343539, 2050838180, 2001159656,
    1981340939, 1167497357, 2017651135, 2146291507, 2008496321, 1114426427, 1997333494,
    2063990839,
];
const DENSE2_SHIFT: [i32; DENSE2_OUT_CHANNELS] = [
    -9, -9, -9, -9, -9, -9, -8, -9, -8, -8, -9, -9, -9, -9, -8, -9, -9, -9, -9, -8, -9, -9, -9, -9,
    -9, -9, -8, -9, -9, -8, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -8, -9, -9, -9, -8,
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
/// dense2: Dense 100 -> 50, relu (ONNX node `sequential_1_1/dense_5_1/MatMul`). Reads arena 0..100, writes 3683..3733.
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
const DENSE3_READ_AT: usize = 3683;
const DENSE3_WRITE_AT: usize = 0;
const DENSE3_OUT_CHANNELS: usize = 10;
const DENSE3_ROW_LEN: usize = 50;
/// Blocks of `tiled::LANES` output channels (the last one zero-padded).
const DENSE3_BLOCKS: usize = DENSE3_OUT_CHANNELS.div_ceil(tiled::LANES);
/// Byte offset of the weights in [`WEIGHTS`]: int8, symmetric per output channel, packed
/// `[group][block][lane][tiled::GROUP]` (zero past the row and the channels).
const DENSE3_WEIGHT_AT: usize = 123264;
static DENSE3_WEIGHT: &[u8] = weights(
    DENSE3_WEIGHT_AT,
    tiled::packed_len(DENSE3_OUT_CHANNELS, DENSE3_ROW_LEN),
);
/// int32 biases at scale s_in * s_w[c], the input zero point folded in, minus
/// `128 * sum(w[c])` (the inputs' offset).
const DENSE3_BIAS: [i32; DENSE3_OUT_CHANNELS] = [
    -74, 173, -52, -99, 386, -106, 260, 388, -253, 170,
];
/// Requantization multipliers (Q31) and shifts per output channel: s_in s_w[c] / s_out.
const DENSE3_MULTIPLIER: [i32; DENSE3_OUT_CHANNELS] = [
    1404189595, 1397905551, 1401355530, 1472711526, 1380999489, 1468911561, 1484194827,
    1460174993, 1393325481, 1469056898,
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
/// dense3: Dense 50 -> 10, relu (ONNX node `sequential_1_1/dense_6_1/MatMul`). Reads arena 3683..3733, writes 0..10.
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
const DENSE4_WRITE_AT: usize = 3731;
const DENSE4_OUT_CHANNELS: usize = 2;
const DENSE4_ROW_LEN: usize = 10;
/// Output channels of the narrower last block.
const DENSE4_LAST_LANES: usize = 2;
/// Byte offset of the weights in [`WEIGHTS`]: offset-binary (`w + VALUE_OFFSET`), symmetric per
/// output channel, in blocks of [`CHANNEL_BLOCK`] output channels, `[row][lane]` inside a block.
const DENSE4_WEIGHT_AT: usize = 124096;
static DENSE4_WEIGHT: &[u8] = weights(
    DENSE4_WEIGHT_AT,
    DENSE4_OUT_CHANNELS * DENSE4_ROW_LEN,
);
/// int32 biases at scale s_in * s_w[c], the input zero point folded in, minus
/// `VALUE_OFFSET * sum(w[c])` (the weights' offset).
static DENSE4_BIAS: [i32; DENSE4_OUT_CHANNELS] = [111, 25];
/// Requantization multipliers (Q31) and shifts per output channel: s_in s_w[c] / s_out.
const DENSE4_MULTIPLIER: [i32; DENSE4_OUT_CHANNELS] = [1776217064, 1709732883];
const DENSE4_SHIFT: [i32; DENSE4_OUT_CHANNELS] = [-8, -8];
/// The same, in pieces for 32-bit arithmetic (every channel saturates int8 at
/// [`SPLIT_ACC_MAX`], which the compiler checked).
static DENSE4_SPLIT_MULTIPLIER: [SplitMultiplier; DENSE4_OUT_CHANNELS] = split_multipliers(
    &DENSE4_MULTIPLIER,
    &DENSE4_SHIFT,
);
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
/// dense4: Dense 10 -> 2, tanh (ONNX node `sequential_1_1/dense_7_1/MatMul`). Reads arena 0..10, writes 3731..3733.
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
