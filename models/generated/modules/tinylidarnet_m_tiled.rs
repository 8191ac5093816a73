//! tinylidarnet_m.onnx compiled to fp32 by tinylidar-compile 0.1.0: do not edit by hand.
//!
//! - Source model: `tinylidarnet_m.onnx`, sha256 `96283260211f2722cd5ac30dc96fe7eb96f762c058849d2a048d4d7dc014da50`
//! - Input: 541 positions x 1 channels, channels-last (`[position][channel]`); output: 2 values
//! - Parameters: 111,886; multiply-accumulates per inference: 687,680
//! - RAM: 17,376 B of scratch (the caller's [`Scratch`]) + 2164 B input + 8 B output (f32)
//! - Flash: 498,232 B of constants plus code; the weight matrices (496,640 B, 50,688 B of them the zero padding of the kernel's packing) are in `tinylidarnet_m_tiled.weights.bin` (sha256 `8ef4b679109b58a6463cf16e4c8b990bfb995dfa2d40827a03deea13e95a68e6`), next to this file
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
//! | conv1 | Conv1d k10 s4 relu | 541x1 | 133x24 | 264 | 31920 | 1056 |
//! | conv2 | Conv1d k8 s4 relu | 133x24 | 32x36 | 6948 | 221184 | 27792 |
//! | conv3 | Conv1d k4 s2 relu | 32x36 | 15x48 | 6960 | 103680 | 27840 |
//! | conv4 | Conv1d k3 s1 relu | 15x48 | 13x64 | 9280 | 119808 | 37120 |
//! | conv5 | Conv1d k3 s1 relu | 13x64 | 11x64 | 12352 | 135168 | 49408 |
//! | flatten1 | Flatten | 11x64 | 704 | 0 | 0 | 0 |
//! | dense1 | Dense relu | 704 | 100 | 70500 | 70400 | 282000 |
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
pub const SOURCE_MODEL: &str = "tinylidarnet_m.onnx";
/// sha256 of the ONNX model's bytes.
pub const SOURCE_SHA256: &str = "96283260211f2722cd5ac30dc96fe7eb96f762c058849d2a048d4d7dc014da50";
/// `"int8"` or `"fp32"`: which arithmetic [`predict`] runs (drivers report it).
pub const PRECISION: &str = "fp32";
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
pub const WEIGHT_BYTES: usize = 447544;
/// Bytes of [`Scratch`], the only RAM the model needs besides its input and output.
pub const SCRATCH_BYTES: usize = core::mem::size_of::<Scratch>();
/// Elements of the first scratch buffer (the largest activation written there).
pub const PING_LEN: usize = 3192;
/// Elements of the second scratch buffer.
pub const PONG_LEN: usize = 1152;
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
pub const WEIGHTS_FILE: &str = "tinylidarnet_m_tiled.weights.bin";
/// sha256 of [`WEIGHTS_FILE`]'s bytes.
pub const WEIGHTS_SHA256: &str = "8ef4b679109b58a6463cf16e4c8b990bfb995dfa2d40827a03deea13e95a68e6";
/// Bytes of [`WEIGHTS_FILE`].
pub const WEIGHTS_LEN: usize = 496640;
/// Bytes aligned to a cache line: every layer's weights start on one.
#[repr(C, align(64))]
struct CacheAligned([u8; WEIGHTS_LEN]);
/// The weight matrices of every layer, one after another (each layer's `*_WEIGHT_AT`), in
/// flash. A file of another length does not compile.
static WEIGHTS: CacheAligned = CacheAligned(
    *include_bytes!("tinylidarnet_m_tiled.weights.bin"),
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
const _: () = assert!(3192 <= PING_LEN);
const _: () = assert!(1152 <= PONG_LEN);
const _: () = assert!(720 <= PING_LEN);
const _: () = assert!(832 <= PONG_LEN);
const _: () = assert!(704 <= PING_LEN);
const _: () = assert!(100 <= PONG_LEN);
const _: () = assert!(50 <= PING_LEN);
const _: () = assert!(10 <= PONG_LEN);
const _: () = assert!(2 == OUTPUT_LEN);
const CONV1_IN_LEN: usize = 541;
const CONV1_IN_CHANNELS: usize = 1;
const CONV1_OUT_LEN: usize = 133;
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
    0.031342622, 0.0044826325, 0.0055030477, 0.0063509964, 0.0063833003, 0.0, -0.0032083103,
    -0.00080649985, -0.0052235555, 0.0027695782, 0.0015529208, 0.0016888668, -0.0048231655,
    -0.0038227541, -0.0032534827, -0.006091218, -0.002585839, -0.03006824, -0.008023922,
    0.0021586344, 0.042500988, 0.0072507807, 0.00009977228, 0.012794164,
];
/// Whether the kernel applies the ReLU after the bias.
const CONV1_RELU: bool = true;
const _: () = assert!(
    CONV1_DILATION == 1 && CONV1_ROW_LEN == CONV1_KERNEL * CONV1_IN_CHANNELS
);
/// conv1: Conv1d 541x1 -> 133x24, kernel 10, stride 4, dilation 1, relu (ONNX node `sequential_1_1/conv1d_5_1/convolution`).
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
const CONV2_IN_LEN: usize = 133;
const CONV2_IN_CHANNELS: usize = 24;
const CONV2_OUT_LEN: usize = 32;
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
    -0.0006256006, 0.03265929, 0.0035644635, 0.0065844995, 0.013964126, 0.0015056256,
    -0.000020360301, 0.0028913117, 0.0008257055, -0.0015463866, -0.009138944, 0.0022210043,
    0.0040160147, -0.0024293645, 0.0010382736, 0.03197307, 0.032998133, 0.002122586, 0.009155974,
    -0.0013663531, 0.0054376065, -0.008021212, 0.0005707416, 0.014429166, -0.009152961, 0.005669076,
    0.003033764, -0.008721761, 0.018181302, -0.013066009, 0.0002599164, 0.002579601, 0.00086075993,
    -0.012794881, 0.0115087675, -0.0037030058,
];
/// Whether the kernel applies the ReLU after the bias.
const CONV2_RELU: bool = true;
const _: () = assert!(
    CONV2_DILATION == 1 && CONV2_ROW_LEN == CONV2_KERNEL * CONV2_IN_CHANNELS
);
/// conv2: Conv1d 133x24 -> 32x36, kernel 8, stride 4, dilation 1, relu (ONNX node `sequential_1_1/conv1d_6_1/convolution`).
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
const CONV3_IN_LEN: usize = 32;
const CONV3_IN_CHANNELS: usize = 36;
const CONV3_OUT_LEN: usize = 15;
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
    -0.010610658, 0.0057154233, -0.0058169053, 0.014168191, -0.0006421226, -0.0014041011,
    0.003656177, 0.0031881386, 0.0015673422, -0.0026639143, -0.0021948072, 0.0050003957,
    0.013443845, -0.005104506, 0.0037685265, -0.0007901309, -0.00018423397, 0.012556685,
    0.0031093694, -0.0027043507, -0.0011053515, 0.02154654, -0.00065114896, 0.0014463513, 0.0,
    0.0021063213, 0.0007231929, 0.009284612, -0.0074380264, 0.0030314345, 0.0043940865,
    0.0070946915, 0.0031466745, 0.0052823583, 0.0008707049, -0.00045682353, 0.0048368624,
    -0.007687089, -0.0052084485, 0.0053497786, 0.00032914462, 0.005190859, -0.0019753338,
    0.00056720676, -0.0017527796, 0.02138532, 0.021842003, -0.001364158,
];
/// Whether the kernel applies the ReLU after the bias.
const CONV3_RELU: bool = true;
const _: () = assert!(
    CONV3_DILATION == 1 && CONV3_ROW_LEN == CONV3_KERNEL * CONV3_IN_CHANNELS
);
/// conv3: Conv1d 32x36 -> 15x48, kernel 4, stride 2, dilation 1, relu (ONNX node `sequential_1_1/conv1d_7_1/convolution`).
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
const CONV4_IN_LEN: usize = 15;
const CONV4_IN_CHANNELS: usize = 48;
const CONV4_OUT_LEN: usize = 13;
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
    -0.0033799578, -0.00086953206, 0.0047744373, -0.0037607846, -0.0051265424, 0.0075137066,
    -0.0044483044, -0.008941124, 0.001560513, 0.0020509427, 0.0033657618, -0.003420999,
    0.0058824983, 0.00323517, 0.0048705246, -0.0034878172, 0.002919307, 0.0156446, -0.005591664,
    -0.000094551506, -0.0016649297, 0.001722019, 0.007897988, 0.0072011477, -0.008381789,
    0.009722222, -0.008286434, 0.0017476849, 0.00887492, -0.0034933668, 0.014644025, -0.0043180045,
    -0.004705933, -0.0007014394, 0.022491286, -0.0018586968, -0.0033851296, -0.002688366,
    -0.00021613846, -0.000025154979, 0.0, 0.0, -0.00030451, -0.004737667, 0.0014043237,
    0.0068941694, -0.0023805622, -0.00008137646, 0.0028029173, -0.0013711174, 0.0048434786,
    -0.00008045676, 0.0004325756, 0.0005966417, 0.004035762, -0.00019264944, 0.0, 0.0059696874,
    0.002872057, 0.016267732, 0.0010506568, 0.000985169, -0.00021228529, 0.012755516,
];
/// Whether the kernel applies the ReLU after the bias.
const CONV4_RELU: bool = true;
const _: () = assert!(
    CONV4_DILATION == 1 && CONV4_ROW_LEN == CONV4_KERNEL * CONV4_IN_CHANNELS
);
/// conv4: Conv1d 15x48 -> 13x64, kernel 3, stride 1, dilation 1, relu (ONNX node `sequential_1_1/conv1d_8_1/convolution`).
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
const CONV5_IN_LEN: usize = 13;
const CONV5_IN_CHANNELS: usize = 64;
const CONV5_OUT_LEN: usize = 11;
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
    -0.0028995129, 0.0028517726, 0.003879494, -0.0022536477, 0.018045241, 0.0, 0.0017972122,
    0.0017156904, 0.0011381807, 0.012057842, 0.0024253107, -0.0013436492, 0.0011087172,
    -0.00008306119, 0.006286732, 0.00079722865, 0.0033193962, 0.004793882, -0.0069608977,
    0.0056387596, -0.00045122567, 0.0014283428, -0.0008630056, -0.00076840166, -0.0012284707,
    -0.0017135333, -0.00074511115, -0.0064042336, 0.00075447955, -0.005195752, 0.0012231449,
    0.017068781, 0.0, 0.00021701807, 0.005907142, 0.0024689867, -0.0044157137, -0.0104565155,
    -0.003773097, 0.0, -0.0018393067, -0.0021155188, -0.003449829, 0.013030201, 0.0020670525,
    0.0017071827, 0.005710542, 0.0020084719, -0.008594853, 0.0025695034, 0.012150689, 0.022423448,
    0.013344984, 0.0013471842, 0.008204057, 0.004090575, 0.012834376, -0.0005698482, 0.008118602,
    0.0014610939, -0.001503542, -0.00009177164, 0.00072308443, -0.0008041857,
];
/// Whether the kernel applies the ReLU after the bias.
const CONV5_RELU: bool = true;
const _: () = assert!(
    CONV5_DILATION == 1 && CONV5_ROW_LEN == CONV5_KERNEL * CONV5_IN_CHANNELS
);
/// conv5: Conv1d 13x64 -> 11x64, kernel 3, stride 1, dilation 1, relu (ONNX node `sequential_1_1/conv1d_9_1/convolution`).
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
///flatten1: Flatten 11x64 -> 704 (ONNX node `sequential_1_1/dense_4_1/MatMul`) is free: channels-last data is already in flatten order.
#[allow(dead_code)]
const FLATTEN1_LEN: usize = 704;
const DENSE1_OUT_CHANNELS: usize = 100;
/// Inputs per output row (kernel taps x input channels, or input features).
const DENSE1_ROW_LEN: usize = 704;
/// Byte offset of the weights in [`WEIGHTS`]: `[tap][block][lane]` little-endian f32, blocks of
/// `tiled::LANES` output channels (zero past the channels).
const DENSE1_WEIGHT_AT: usize = 151808;
static DENSE1_WEIGHT: &[u8] = weights(
    DENSE1_WEIGHT_AT,
    tiled::packed_f32_len(DENSE1_OUT_CHANNELS, DENSE1_ROW_LEN),
);
static DENSE1_BIAS: [f32; DENSE1_OUT_CHANNELS] = [
    -0.013959395, -0.0010074439, -0.002358744, 0.0, 0.0022665788, -0.008010827, -0.0016634943,
    0.00097073097, 0.0034894345, -0.009043253, -0.00058319734, 0.002643427, -0.000333455,
    -0.0008170994, -0.004459302, -0.0026178928, 0.002672439, -0.0040398994, -0.00040915146,
    -0.003204411, -0.0020529577, -0.0035696968, -0.0018054937, -0.0115065975, 0.0023110586,
    -0.0015711992, 0.011273812, 0.0013598717, 0.0030701805, -0.0010405687, 0.0012062682,
    -0.0016436303, 0.003951275, 0.0025189028, -0.0005565604, -0.0057473704, 0.009080734,
    0.0009704495, 0.002331129, 0.0, 0.0006060428, -0.0016985507, -0.005459564, -0.003674628,
    -0.0014927718, -0.00079108676, -0.0072552757, -0.0020949577, 0.0080491025, 0.0007399651,
    0.0040345965, 0.0003324683, 0.0046290862, -0.0023714046, 0.0063479133, -0.0026344568,
    -0.0012262466, 0.00272497, 0.0015346785, 0.004792236, 0.015720628, 0.0046086516, -0.00053111464,
    -0.0033462427, 0.0039594066, 0.0033251483, -0.0009255998, -0.00036210805, 0.0005590023,
    0.0006411853, -0.0016893437, -0.001040386, -0.0019273626, -0.009743278, 0.00017974018,
    0.0029989881, -0.000029605695, 0.0026387873, 0.000054119482, -0.0014908733, -0.0010714382,
    -0.00019969656, -0.0011769058, -0.0019927565, 0.0012164882, 0.000802712, -0.00021731686,
    -0.008639277, 0.0011669854, 0.0, 0.0042734607, -0.0011541035, -0.001752693, -0.0025387912,
    0.022588218, 0.011108351, -0.0038206603, -0.004579094, 0.005600815, -0.0004390336,
];
/// Whether the kernel applies the ReLU after the bias.
const DENSE1_RELU: bool = true;
/// dense1: Dense 704 -> 100, relu (ONNX node `sequential_1_1/dense_4_1/MatMul`).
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
const DENSE2_WEIGHT_AT: usize = 467200;
static DENSE2_WEIGHT: &[u8] = weights(
    DENSE2_WEIGHT_AT,
    tiled::packed_f32_len(DENSE2_OUT_CHANNELS, DENSE2_ROW_LEN),
);
static DENSE2_BIAS: [f32; DENSE2_OUT_CHANNELS] = [
    -0.0050756196, 0.0008750386, 0.0014597059, 0.0026232135, -0.0025490297, -0.0009676077,
    -0.0019269418, 0.010517587, 0.0035219768, -0.0032392156, 0.00246499, 0.00049718475,
    0.0028535218, 0.0006942976, -0.001092031, -0.0002663008, 0.0010405553, -0.0014485801, 0.0,
    -0.0015034862, -0.0018047126, -0.0033533217, -0.0020138063, -0.0025027378, 0.0034529946,
    0.0015118446, -0.0013819851, -0.002555521, -0.0021230662, 0.00007777264, -0.002476613,
    -0.004995669, 0.0031466119, -0.0005117049, 0.0, -0.011501904, -0.0011047499, 0.0019832128,
    -0.00020760142, -0.0050672097, 0.016864536, 0.002087209, 0.00239535, 0.009155114, 0.0051714983,
    -0.0004972952, -0.0007699159, -0.000017033319, 0.008246764, 0.002878848,
];
/// Whether the kernel applies the ReLU after the bias.
const DENSE2_RELU: bool = true;
/// dense2: Dense 100 -> 50, relu (ONNX node `sequential_1_1/dense_5_1/MatMul`).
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
const DENSE3_WEIGHT_AT: usize = 492800;
static DENSE3_WEIGHT: &[u8] = weights(
    DENSE3_WEIGHT_AT,
    tiled::packed_f32_len(DENSE3_OUT_CHANNELS, DENSE3_ROW_LEN),
);
static DENSE3_BIAS: [f32; DENSE3_OUT_CHANNELS] = [
    -0.002609594, 0.0011515961, -0.0010702015, 0.00062325917, 0.0044883536, -0.0023191918,
    0.0022867827, 0.0051760674, -0.0014182613, 0.0018985969,
];
/// Whether the kernel applies the ReLU after the bias.
const DENSE3_RELU: bool = true;
/// dense3: Dense 50 -> 10, relu (ONNX node `sequential_1_1/dense_6_1/MatMul`).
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
const DENSE4_WEIGHT_AT: usize = 496000;
static DENSE4_WEIGHT: &[u8] = weights(
    DENSE4_WEIGHT_AT,
    tiled::packed_f32_len(DENSE4_OUT_CHANNELS, DENSE4_ROW_LEN),
);
static DENSE4_BIAS: [f32; DENSE4_OUT_CHANNELS] = [0.004297091, 0.0023911241];
/// Whether the kernel applies the ReLU after the bias.
const DENSE4_RELU: bool = false;
/// dense4: Dense 10 -> 2, tanh (ONNX node `sequential_1_1/dense_7_1/MatMul`).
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
