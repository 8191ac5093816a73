//! tinylidarnet_l_torch.onnx compiled to fp32 by tinylidar-compile 0.1.0: do not edit by hand.
//!
//! - Source model: `tinylidarnet_l_torch.onnx`, sha256 `1af51a82110e59fd82965ef5d123be4e1fa7e42716cbbe159e4108f50145bfd6`
//! - Input: 1081 positions x 1 channels, channels-last (`[position][channel]`); output: 2 values
//! - Parameters: 220,686; multiply-accumulates per inference: 1,546,960
//! - RAM: 35,232 B of scratch (the caller's [`Scratch`]) + 4324 B input + 8 B output (f32)
//! - Flash: 985,656 B of constants plus code; the weight matrices (984,064 B, 102,912 B of them the zero padding of the kernel's packing) are in `tinylidarnet_l_torch_tiled.weights.bin` (sha256 `6929049144623049f157fd2a419453543c6d9ec102395d7b8fc3df25928908ca`), next to this file
//! - Precision: fp32, the same maths as the ONNX model; only the summation order differs.
//!
//! Kernels: tiled shape (64-bit cores). Convolutions without dilation and dense layers run
//! `tinylidar_runtime::kernels::tiled::f32_rows`: tiles of 4 output rows x 16 channels, weights packed
//! `[tap][block of 16 channels][lane]`, products summed in tap order without fused multiply-adds (AVX-512
//! intrinsics when the build enables them, else their portable twin: the same bits either way).
//!
//! Layers:
//!
//! | layer | op | input | output | params | MACs | flash B |
//! |---|---|---|---|---|---|---|
//! | conv1 | Conv1d k10 s4 relu | 1081x1 | 268x24 | 264 | 64320 | 1056 |
//! | conv2 | Conv1d k8 s4 relu | 268x24 | 66x36 | 6948 | 456192 | 27792 |
//! | conv3 | Conv1d k4 s2 relu | 66x36 | 32x48 | 6960 | 221184 | 27840 |
//! | conv4 | Conv1d k3 s1 relu | 32x48 | 30x64 | 9280 | 276480 | 37120 |
//! | conv5 | Conv1d k3 s1 relu | 30x64 | 28x64 | 12352 | 344064 | 49408 |
//! | flatten1 | Flatten | 28x64 | 1792 | 0 | 0 | 0 |
//! | dense1 | Dense relu | 1792 | 100 | 179300 | 179200 | 717200 |
//! | dense2 | Dense relu | 100 | 50 | 5050 | 5000 | 20200 |
//! | dense3 | Dense relu | 50 | 10 | 510 | 500 | 2040 |
//! | dense4 | Dense tanh | 10 | 2 | 22 | 20 | 88 |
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
pub const SOURCE_MODEL: &str = "tinylidarnet_l_torch.onnx";
/// sha256 of the ONNX model's bytes.
pub const SOURCE_SHA256: &str = "1af51a82110e59fd82965ef5d123be4e1fa7e42716cbbe159e4108f50145bfd6";
/// `"int8"` or `"fp32"`: which arithmetic [`predict`] runs (drivers report it).
pub const PRECISION: &str = "fp32";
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
pub const WEIGHT_BYTES: usize = 882744;
/// Bytes of [`Scratch`], the only RAM the model needs besides its input and output.
pub const SCRATCH_BYTES: usize = core::mem::size_of::<Scratch>();
/// Elements of the first scratch buffer (the largest activation written there).
pub const PING_LEN: usize = 6432;
/// Elements of the second scratch buffer.
pub const PONG_LEN: usize = 2376;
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
pub const WEIGHTS_FILE: &str = "tinylidarnet_l_torch_tiled.weights.bin";
/// sha256 of [`WEIGHTS_FILE`]'s bytes.
pub const WEIGHTS_SHA256: &str = "6929049144623049f157fd2a419453543c6d9ec102395d7b8fc3df25928908ca";
/// Bytes of [`WEIGHTS_FILE`].
pub const WEIGHTS_LEN: usize = 984064;
/// Bytes aligned to a cache line: every layer's weights start on one.
#[repr(C, align(64))]
struct CacheAligned([u8; WEIGHTS_LEN]);
/// The weight matrices of every layer, one after another (each layer's `*_WEIGHT_AT`), in
/// flash. A file of another length does not compile.
static WEIGHTS: CacheAligned = CacheAligned(
    *include_bytes!("tinylidarnet_l_torch_tiled.weights.bin"),
);
/// `len` bytes of [`WEIGHTS`] from byte `at`, sliced at compile time.
const fn weights(at: usize, len: usize) -> &'static [u8] {
    WEIGHTS.0.split_at(at).1.split_at(len).0
}
use tinylidar_runtime::kernels::tiled;
/// Working memory of [`predict`]: two buffers that layers write in turn (ping-pong). A layer's
/// input is dead once it has run, so no activation needs a buffer of its own.
pub struct Scratch {
    ping: [f32; PING_LEN],
    pong: [f32; PONG_LEN],
}
impl Scratch {
    /// Zeroed scratch; `const` so it can live in a `static`.
    pub const fn new() -> Self {
        Scratch {
            ping: [0.0; PING_LEN],
            pong: [0.0; PONG_LEN],
        }
    }
}
impl Default for Scratch {
    fn default() -> Self {
        Self::new()
    }
}
/// Runs the model on one scan (`[position][channel]`, as [`INPUT_LEN`] x [`INPUT_CHANNELS`]
/// values) and returns its [`OUTPUT_LEN`] outputs.
pub fn predict(
    scan: &[f32; INPUT_LEN * INPUT_CHANNELS],
    scratch: &mut Scratch,
) -> [f32; OUTPUT_LEN] {
    let input: &[f32] = scan;
    let mut output = [0.0f32; OUTPUT_LEN];
    conv1(input, &mut scratch.ping);
    conv2(&scratch.ping, &mut scratch.pong);
    conv3(&scratch.pong, &mut scratch.ping);
    conv4(&scratch.ping, &mut scratch.pong);
    conv5(&scratch.pong, &mut scratch.ping);
    dense1(&scratch.ping, &mut scratch.pong);
    dense2(&scratch.pong, &mut scratch.ping);
    dense3(&scratch.ping, &mut scratch.pong);
    dense4(&scratch.pong, &mut output);
    output
}
const _: () = assert!(6432 <= PING_LEN);
const _: () = assert!(2376 <= PONG_LEN);
const _: () = assert!(1536 <= PING_LEN);
const _: () = assert!(1920 <= PONG_LEN);
const _: () = assert!(1792 <= PING_LEN);
const _: () = assert!(100 <= PONG_LEN);
const _: () = assert!(50 <= PING_LEN);
const _: () = assert!(10 <= PONG_LEN);
const _: () = assert!(2 == OUTPUT_LEN);
const CONV1_IN_LEN: usize = 1081;
const CONV1_IN_CHANNELS: usize = 1;
const CONV1_OUT_LEN: usize = 268;
const CONV1_OUT_CHANNELS: usize = 24;
const CONV1_KERNEL: usize = 10;
const CONV1_STRIDE: usize = 4;
const CONV1_DILATION: usize = 1;
const _: () = assert!(
    (CONV1_OUT_LEN - 1) * CONV1_STRIDE + (CONV1_KERNEL - 1) * CONV1_DILATION <
    CONV1_IN_LEN
);
/// Inputs per output row (kernel taps x input channels, or input features).
const CONV1_ROW_LEN: usize = 10;
/// Byte offset of the weights in [`WEIGHTS`]: `[tap][block][lane]` little-endian f32, blocks of
/// `tiled::LANES` output channels (zero past the channels).
const CONV1_WEIGHT_AT: usize = 0;
static CONV1_WEIGHT: &[u8] = weights(
    CONV1_WEIGHT_AT,
    tiled::packed_f32_len(CONV1_OUT_CHANNELS, CONV1_ROW_LEN),
);
static CONV1_BIAS: [f32; CONV1_OUT_CHANNELS] = [
    0.0397209, 0.0018498136, -0.003114344, 0.004615082, 0.0019646466, 0.0, 0.0006164635,
    0.002753049, 0.0049063056, 0.0021847303, -0.0027216775, 0.04048885, -0.0037741137, 0.0012694921,
    0.00005860218, 0.0014324234, 0.0015539982, 0.0043017995, -0.0031202007, -0.003008548,
    0.023447316, 0.0050149816, 0.013926028, -0.002507647,
];
/// Whether the kernel applies the ReLU after the bias.
const CONV1_RELU: bool = true;
const _: () = assert!(
    CONV1_DILATION == 1 && CONV1_ROW_LEN == CONV1_KERNEL * CONV1_IN_CHANNELS
);
/// conv1: Conv1d 1081x1 -> 268x24, kernel 10, stride 4, dilation 1, relu (ONNX node `/conv0/Conv`).
fn conv1(input: &[f32], output: &mut [f32]) {
    let input = &input[..CONV1_IN_LEN * CONV1_IN_CHANNELS];
    let output = &mut output[..CONV1_OUT_LEN * CONV1_OUT_CHANNELS];
    tiled::f32_rows(
        input,
        CONV1_OUT_LEN,
        CONV1_STRIDE * CONV1_IN_CHANNELS,
        CONV1_ROW_LEN,
        CONV1_WEIGHT,
        &CONV1_BIAS,
        CONV1_RELU,
        output,
        CONV1_OUT_CHANNELS,
    );
}
const CONV2_IN_LEN: usize = 268;
const CONV2_IN_CHANNELS: usize = 24;
const CONV2_OUT_LEN: usize = 66;
const CONV2_OUT_CHANNELS: usize = 36;
const CONV2_KERNEL: usize = 8;
const CONV2_STRIDE: usize = 4;
const CONV2_DILATION: usize = 1;
const _: () = assert!(
    (CONV2_OUT_LEN - 1) * CONV2_STRIDE + (CONV2_KERNEL - 1) * CONV2_DILATION <
    CONV2_IN_LEN
);
/// Inputs per output row (kernel taps x input channels, or input features).
const CONV2_ROW_LEN: usize = 192;
/// Byte offset of the weights in [`WEIGHTS`]: `[tap][block][lane]` little-endian f32, blocks of
/// `tiled::LANES` output channels (zero past the channels).
const CONV2_WEIGHT_AT: usize = 1280;
static CONV2_WEIGHT: &[u8] = weights(
    CONV2_WEIGHT_AT,
    tiled::packed_f32_len(CONV2_OUT_CHANNELS, CONV2_ROW_LEN),
);
static CONV2_BIAS: [f32; CONV2_OUT_CHANNELS] = [
    -0.008838821, 0.02066793, -0.0020871416, 0.023265915, 0.020313833, 0.0006879271, -0.00011714174,
    -0.0027074656, 0.0035629957, 0.008383634, 0.0024842017, -0.0006646431, 0.0040473635,
    0.005374109, 0.0011362529, 0.018473664, 0.024106614, -0.0034282305, 0.011031611, 0.0066467533,
    0.027561966, -0.00058019994, 0.0026868347, 0.017723147, -0.0068571386, 0.0057677235,
    -0.0056698895, -0.008265991, 0.01940521, 0.0021254302, 0.0066815475, -0.0028898946, 0.00374512,
    0.0016080646, 0.015178334, -0.0050319936,
];
/// Whether the kernel applies the ReLU after the bias.
const CONV2_RELU: bool = true;
const _: () = assert!(
    CONV2_DILATION == 1 && CONV2_ROW_LEN == CONV2_KERNEL * CONV2_IN_CHANNELS
);
/// conv2: Conv1d 268x24 -> 66x36, kernel 8, stride 4, dilation 1, relu (ONNX node `/conv1/Conv`).
fn conv2(input: &[f32], output: &mut [f32]) {
    let input = &input[..CONV2_IN_LEN * CONV2_IN_CHANNELS];
    let output = &mut output[..CONV2_OUT_LEN * CONV2_OUT_CHANNELS];
    tiled::f32_rows(
        input,
        CONV2_OUT_LEN,
        CONV2_STRIDE * CONV2_IN_CHANNELS,
        CONV2_ROW_LEN,
        CONV2_WEIGHT,
        &CONV2_BIAS,
        CONV2_RELU,
        output,
        CONV2_OUT_CHANNELS,
    );
}
const CONV3_IN_LEN: usize = 66;
const CONV3_IN_CHANNELS: usize = 36;
const CONV3_OUT_LEN: usize = 32;
const CONV3_OUT_CHANNELS: usize = 48;
const CONV3_KERNEL: usize = 4;
const CONV3_STRIDE: usize = 2;
const CONV3_DILATION: usize = 1;
const _: () = assert!(
    (CONV3_OUT_LEN - 1) * CONV3_STRIDE + (CONV3_KERNEL - 1) * CONV3_DILATION <
    CONV3_IN_LEN
);
/// Inputs per output row (kernel taps x input channels, or input features).
const CONV3_ROW_LEN: usize = 144;
/// Byte offset of the weights in [`WEIGHTS`]: `[tap][block][lane]` little-endian f32, blocks of
/// `tiled::LANES` output channels (zero past the channels).
const CONV3_WEIGHT_AT: usize = 38144;
static CONV3_WEIGHT: &[u8] = weights(
    CONV3_WEIGHT_AT,
    tiled::packed_f32_len(CONV3_OUT_CHANNELS, CONV3_ROW_LEN),
);
static CONV3_BIAS: [f32; CONV3_OUT_CHANNELS] = [
    -0.004824974, 0.025250815, 0.0017676228, 0.004896726, 0.0023679223, 0.0071929754, -0.004938876,
    0.0029553936, 0.005174292, 0.002203353, 0.006451614, 0.0032426503, 0.020381851, 0.00009453485,
    0.0, -0.0013342007, -0.00188789, -0.0013265096, 0.006572686, -0.0036323124, -0.0028692791,
    0.01048475, 0.005857794, 0.007571732, 0.0, 0.0018689558, -0.006156732, -0.008764872,
    0.0012128591, -0.0040929504, 0.0017273679, -0.0030289444, -0.000059937396, 0.0013758596,
    0.0041900612, 0.007438282, 0.0008494246, 0.02093352, 0.0018078749, 0.0038347945, 0.002459646,
    0.0036390359, 0.008767825, 0.0035799476, -0.013133467, 0.01028164, 0.02931029, -0.00033015007,
];
/// Whether the kernel applies the ReLU after the bias.
const CONV3_RELU: bool = true;
const _: () = assert!(
    CONV3_DILATION == 1 && CONV3_ROW_LEN == CONV3_KERNEL * CONV3_IN_CHANNELS
);
/// conv3: Conv1d 66x36 -> 32x48, kernel 4, stride 2, dilation 1, relu (ONNX node `/conv2/Conv`).
fn conv3(input: &[f32], output: &mut [f32]) {
    let input = &input[..CONV3_IN_LEN * CONV3_IN_CHANNELS];
    let output = &mut output[..CONV3_OUT_LEN * CONV3_OUT_CHANNELS];
    tiled::f32_rows(
        input,
        CONV3_OUT_LEN,
        CONV3_STRIDE * CONV3_IN_CHANNELS,
        CONV3_ROW_LEN,
        CONV3_WEIGHT,
        &CONV3_BIAS,
        CONV3_RELU,
        output,
        CONV3_OUT_CHANNELS,
    );
}
const CONV4_IN_LEN: usize = 32;
const CONV4_IN_CHANNELS: usize = 48;
const CONV4_OUT_LEN: usize = 30;
const CONV4_OUT_CHANNELS: usize = 64;
const CONV4_KERNEL: usize = 3;
const CONV4_STRIDE: usize = 1;
const CONV4_DILATION: usize = 1;
const _: () = assert!(
    (CONV4_OUT_LEN - 1) * CONV4_STRIDE + (CONV4_KERNEL - 1) * CONV4_DILATION <
    CONV4_IN_LEN
);
/// Inputs per output row (kernel taps x input channels, or input features).
const CONV4_ROW_LEN: usize = 144;
/// Byte offset of the weights in [`WEIGHTS`]: `[tap][block][lane]` little-endian f32, blocks of
/// `tiled::LANES` output channels (zero past the channels).
const CONV4_WEIGHT_AT: usize = 65792;
static CONV4_WEIGHT: &[u8] = weights(
    CONV4_WEIGHT_AT,
    tiled::packed_f32_len(CONV4_OUT_CHANNELS, CONV4_ROW_LEN),
);
static CONV4_BIAS: [f32; CONV4_OUT_CHANNELS] = [
    0.001293895, 0.0021671115, -0.0031295305, 0.0021761088, 0.003325388, 0.004503627, -0.004225933,
    0.00014675986, 0.0008398284, 0.002923865, -0.0017174147, 0.005037308, 0.0088993125,
    0.00094603235, 0.026576858, 0.004127925, -0.0007481014, 0.016360587, -0.0050012646, 0.010204306,
    0.0063469773, 0.010533281, 0.0028599044, 0.00583538, -0.0012655435, 0.00045149564, 0.008016315,
    0.004141819, -0.0019976983, 0.003071095, -0.000090276284, -0.0022198744, -0.0019994145,
    -0.00004261349, -0.000570903, -0.004124746, -0.004210284, -0.0014476508, -0.00032288927,
    0.007663708, 0.0, 0.0, 0.009329984, 0.006143724, -0.0014515611, -0.001915484, 0.0021996703,
    0.02958779, -0.0014555259, 0.0016775001, -0.002690243, 0.004018539, 0.007277565, -0.0017929198,
    0.0015180836, 0.0001887921, -0.0007409069, 0.005762912, 0.001038547, -0.002935233, 0.0028909422,
    0.00018821532, -0.0031359226, 0.0,
];
/// Whether the kernel applies the ReLU after the bias.
const CONV4_RELU: bool = true;
const _: () = assert!(
    CONV4_DILATION == 1 && CONV4_ROW_LEN == CONV4_KERNEL * CONV4_IN_CHANNELS
);
/// conv4: Conv1d 32x48 -> 30x64, kernel 3, stride 1, dilation 1, relu (ONNX node `/conv3/Conv`).
fn conv4(input: &[f32], output: &mut [f32]) {
    let input = &input[..CONV4_IN_LEN * CONV4_IN_CHANNELS];
    let output = &mut output[..CONV4_OUT_LEN * CONV4_OUT_CHANNELS];
    tiled::f32_rows(
        input,
        CONV4_OUT_LEN,
        CONV4_STRIDE * CONV4_IN_CHANNELS,
        CONV4_ROW_LEN,
        CONV4_WEIGHT,
        &CONV4_BIAS,
        CONV4_RELU,
        output,
        CONV4_OUT_CHANNELS,
    );
}
const CONV5_IN_LEN: usize = 30;
const CONV5_IN_CHANNELS: usize = 64;
const CONV5_OUT_LEN: usize = 28;
const CONV5_OUT_CHANNELS: usize = 64;
const CONV5_KERNEL: usize = 3;
const CONV5_STRIDE: usize = 1;
const CONV5_DILATION: usize = 1;
const _: () = assert!(
    (CONV5_OUT_LEN - 1) * CONV5_STRIDE + (CONV5_KERNEL - 1) * CONV5_DILATION <
    CONV5_IN_LEN
);
/// Inputs per output row (kernel taps x input channels, or input features).
const CONV5_ROW_LEN: usize = 192;
/// Byte offset of the weights in [`WEIGHTS`]: `[tap][block][lane]` little-endian f32, blocks of
/// `tiled::LANES` output channels (zero past the channels).
const CONV5_WEIGHT_AT: usize = 102656;
static CONV5_WEIGHT: &[u8] = weights(
    CONV5_WEIGHT_AT,
    tiled::packed_f32_len(CONV5_OUT_CHANNELS, CONV5_ROW_LEN),
);
static CONV5_BIAS: [f32; CONV5_OUT_CHANNELS] = [
    0.0026417864, 0.0034227488, 0.007863893, 0.0061424766, 0.000023080649, 0.0, 0.0, 0.0019654292,
    0.0019215705, 0.032103363, 0.00057342433, 0.0038474079, -0.0023983195, 0.0022093982,
    0.00012066243, 0.0043697483, 0.018898346, 0.0116303805, 0.0017412016, 0.0059316205, 0.015480453,
    0.008828573, 0.021927223, 0.008289197, 0.008570129, -0.0019430413, 0.0004709488, 0.000100896825,
    -0.0012004756, 0.0039028863, 0.001023584, 0.0023180256, 0.0, 0.0036057327, 0.00189039,
    0.0019882054, 0.027830068, 0.0004565669, 0.0062361723, 0.0, 0.011877614, -0.00045371635,
    0.0029820793, 0.0042226305, 0.0018937942, -0.0006869034, 0.0, 0.0015359718, 0.005943719,
    0.0018649735, 0.0025617126, 0.0, 0.012034109, 0.009585209, 0.0013466555, -0.00031568971, 0.0,
    0.003936928, -0.00175158, -0.0011356716, 0.0062596165, -0.0026300068, 0.0010626432,
    -0.0019708078,
];
/// Whether the kernel applies the ReLU after the bias.
const CONV5_RELU: bool = true;
const _: () = assert!(
    CONV5_DILATION == 1 && CONV5_ROW_LEN == CONV5_KERNEL * CONV5_IN_CHANNELS
);
/// conv5: Conv1d 30x64 -> 28x64, kernel 3, stride 1, dilation 1, relu (ONNX node `/conv4/Conv`).
fn conv5(input: &[f32], output: &mut [f32]) {
    let input = &input[..CONV5_IN_LEN * CONV5_IN_CHANNELS];
    let output = &mut output[..CONV5_OUT_LEN * CONV5_OUT_CHANNELS];
    tiled::f32_rows(
        input,
        CONV5_OUT_LEN,
        CONV5_STRIDE * CONV5_IN_CHANNELS,
        CONV5_ROW_LEN,
        CONV5_WEIGHT,
        &CONV5_BIAS,
        CONV5_RELU,
        output,
        CONV5_OUT_CHANNELS,
    );
}
///flatten1: Flatten 28x64 -> 1792 (ONNX node `/fc0/Gemm`) is free: channels-last data is already in flatten order.
#[allow(dead_code)]
const FLATTEN1_LEN: usize = 1792;
const DENSE1_OUT_CHANNELS: usize = 100;
/// Inputs per output row (kernel taps x input channels, or input features).
const DENSE1_ROW_LEN: usize = 1792;
/// Byte offset of the weights in [`WEIGHTS`]: `[tap][block][lane]` little-endian f32, blocks of
/// `tiled::LANES` output channels (zero past the channels).
const DENSE1_WEIGHT_AT: usize = 151808;
static DENSE1_WEIGHT: &[u8] = weights(
    DENSE1_WEIGHT_AT,
    tiled::packed_f32_len(DENSE1_OUT_CHANNELS, DENSE1_ROW_LEN),
);
static DENSE1_BIAS: [f32; DENSE1_OUT_CHANNELS] = [
    -0.0016919282, 0.0021192627, -0.0014009145, 0.009465712, 0.0013093398, -0.00076255394,
    0.006550467, -0.00093937526, 0.00093101733, 0.00016914787, 0.00088857784, -0.0008238382,
    -0.00044095964, -0.002584558, 0.0, -0.0034223837, 0.0005608823, -0.0010988314, -0.00092626654,
    0.00334807, -0.0007569381, -0.0010785455, -0.0050269766, -0.0007386784, -0.0012043216,
    -0.0008583979, -0.00090072, 0.0058380957, 0.0022656464, 0.007489129, -0.0027261965,
    -0.0016109447, 0.00597023, 0.0020379927, -0.00016285105, 0.0064303735, 0.0026844412,
    0.0022387812, 0.0022894163, -0.008464865, -0.002075506, 0.0017029893, -0.0010596424,
    0.0016665666, -0.0012612302, -0.00071377266, -0.0019616997, -0.0018302675, 0.0018225127,
    -0.00070308737, 0.0026160956, -0.0004394648, 0.0070880353, -0.001084317, 0.0057766386,
    -0.0017340749, 0.004588596, 0.005241007, 0.001790557, -0.003676209, 0.0031568592, -0.0020681145,
    0.00624404, -0.0057110996, 0.008971422, -0.0006110577, -0.00122208, 0.0025029476, 0.00010787458,
    0.004944417, -0.001879658, -0.0009814323, -0.0009356624, 0.00046992957, 0.006583569,
    0.0013547792, -0.000113208436, 0.0026481205, -0.0011051816, 0.00000074781155, -0.0012499681,
    -0.009277886, -0.007356016, 0.0012522473, 0.001598704, -0.0006551895, -0.0008109669,
    -0.0076937177, 0.0026012238, -0.002773058, 0.0012574825, -0.0017889442, -0.0013397874,
    0.00090052595, -0.0030259492, -0.0005234981, -0.0020093455, 0.0018681115, -0.0022893415,
    0.0028684926,
];
/// Whether the kernel applies the ReLU after the bias.
const DENSE1_RELU: bool = true;
/// dense1: Dense 1792 -> 100, relu (ONNX node `/fc0/Gemm`).
fn dense1(input: &[f32], output: &mut [f32]) {
    let input = &input[..DENSE1_ROW_LEN];
    let output = &mut output[..DENSE1_OUT_CHANNELS];
    tiled::f32_rows(
        input,
        1,
        DENSE1_ROW_LEN,
        DENSE1_ROW_LEN,
        DENSE1_WEIGHT,
        &DENSE1_BIAS,
        DENSE1_RELU,
        output,
        DENSE1_OUT_CHANNELS,
    );
}
const DENSE2_OUT_CHANNELS: usize = 50;
/// Inputs per output row (kernel taps x input channels, or input features).
const DENSE2_ROW_LEN: usize = 100;
/// Byte offset of the weights in [`WEIGHTS`]: `[tap][block][lane]` little-endian f32, blocks of
/// `tiled::LANES` output channels (zero past the channels).
const DENSE2_WEIGHT_AT: usize = 954624;
static DENSE2_WEIGHT: &[u8] = weights(
    DENSE2_WEIGHT_AT,
    tiled::packed_f32_len(DENSE2_OUT_CHANNELS, DENSE2_ROW_LEN),
);
static DENSE2_BIAS: [f32; DENSE2_OUT_CHANNELS] = [
    0.00042564268, 0.0027757504, 0.0016444268, 0.0029594426, -0.0050968756, -0.00054555695,
    0.0035564385, 0.005859185, 0.0011962964, -0.0012304874, -0.006759323, 0.0010819664, 0.000560311,
    -0.001403091, -0.0012920661, -0.00390975, -0.004521604, -0.00062055263, 0.0, 0.0009548735,
    -0.00092847896, 0.0095949955, -0.0012046676, 0.010150402, 0.0020724686, 0.0020734498,
    0.00046455383, -0.0000035879773, 0.00003314799, -0.00604496, 0.0032754773, 0.000056700585,
    0.0023803397, -0.003425952, 0.000118579024, -0.0008161202, 0.0029122944, -0.0019092755,
    0.0007014215, 0.0022010435, 0.00042373824, -0.001564236, 0.004667491, -0.0013111316,
    -0.0011605696, -0.0008089998, -0.00072916504, 0.0017253659, -0.00017211439, 0.0017196597,
];
/// Whether the kernel applies the ReLU after the bias.
const DENSE2_RELU: bool = true;
/// dense2: Dense 100 -> 50, relu (ONNX node `/fc1/Gemm`).
fn dense2(input: &[f32], output: &mut [f32]) {
    let input = &input[..DENSE2_ROW_LEN];
    let output = &mut output[..DENSE2_OUT_CHANNELS];
    tiled::f32_rows(
        input,
        1,
        DENSE2_ROW_LEN,
        DENSE2_ROW_LEN,
        DENSE2_WEIGHT,
        &DENSE2_BIAS,
        DENSE2_RELU,
        output,
        DENSE2_OUT_CHANNELS,
    );
}
const DENSE3_OUT_CHANNELS: usize = 10;
/// Inputs per output row (kernel taps x input channels, or input features).
const DENSE3_ROW_LEN: usize = 50;
/// Byte offset of the weights in [`WEIGHTS`]: `[tap][block][lane]` little-endian f32, blocks of
/// `tiled::LANES` output channels (zero past the channels).
const DENSE3_WEIGHT_AT: usize = 980224;
static DENSE3_WEIGHT: &[u8] = weights(
    DENSE3_WEIGHT_AT,
    tiled::packed_f32_len(DENSE3_OUT_CHANNELS, DENSE3_ROW_LEN),
);
static DENSE3_BIAS: [f32; DENSE3_OUT_CHANNELS] = [
    -0.0033263206, 0.002047133, 0.0031954846, -0.0040323576, 0.0033841208, -0.0019267964,
    0.0009480649, 0.001842775, -0.0011954086, 0.0025671248,
];
/// Whether the kernel applies the ReLU after the bias.
const DENSE3_RELU: bool = true;
/// dense3: Dense 50 -> 10, relu (ONNX node `/fc2/Gemm`).
fn dense3(input: &[f32], output: &mut [f32]) {
    let input = &input[..DENSE3_ROW_LEN];
    let output = &mut output[..DENSE3_OUT_CHANNELS];
    tiled::f32_rows(
        input,
        1,
        DENSE3_ROW_LEN,
        DENSE3_ROW_LEN,
        DENSE3_WEIGHT,
        &DENSE3_BIAS,
        DENSE3_RELU,
        output,
        DENSE3_OUT_CHANNELS,
    );
}
const DENSE4_OUT_CHANNELS: usize = 2;
/// Inputs per output row (kernel taps x input channels, or input features).
const DENSE4_ROW_LEN: usize = 10;
/// Byte offset of the weights in [`WEIGHTS`]: `[tap][block][lane]` little-endian f32, blocks of
/// `tiled::LANES` output channels (zero past the channels).
const DENSE4_WEIGHT_AT: usize = 983424;
static DENSE4_WEIGHT: &[u8] = weights(
    DENSE4_WEIGHT_AT,
    tiled::packed_f32_len(DENSE4_OUT_CHANNELS, DENSE4_ROW_LEN),
);
static DENSE4_BIAS: [f32; DENSE4_OUT_CHANNELS] = [0.0023124027, 0.002470908];
/// Whether the kernel applies the ReLU after the bias.
const DENSE4_RELU: bool = false;
/// dense4: Dense 10 -> 2, tanh (ONNX node `/fc3/Gemm`).
fn dense4(input: &[f32], output: &mut [f32]) {
    let input = &input[..DENSE4_ROW_LEN];
    let output = &mut output[..DENSE4_OUT_CHANNELS];
    tiled::f32_rows(
        input,
        1,
        DENSE4_ROW_LEN,
        DENSE4_ROW_LEN,
        DENSE4_WEIGHT,
        &DENSE4_BIAS,
        DENSE4_RELU,
        output,
        DENSE4_OUT_CHANNELS,
    );
    for y in output.iter_mut() {
        *y = tanh(*y);
    }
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
