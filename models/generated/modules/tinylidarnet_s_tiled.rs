//! tinylidarnet_s.onnx compiled to fp32 by tinylidar-compile 0.1.0: do not edit by hand.
//!
//! - Source model: `tinylidarnet_s.onnx`, sha256 `7df74e30a549edd794bf3e4395d1f600ea3c264e09a5db266e44c22ae2285d61`
//! - Input: 271 positions x 1 channels, channels-last (`[position][channel]`); output: 2 values
//! - Parameters: 54,286; multiply-accumulates per inference: 240,752
//! - RAM: 8,496 B of scratch (the caller's [`Scratch`]) + 1084 B input + 8 B output (f32)
//! - Flash: 240,184 B of constants plus code; the weight matrices (238,592 B, 23,040 B of them the zero padding of the kernel's packing) are in `tinylidarnet_s_tiled.weights.bin` (sha256 `3854207b0fbe9709e032ddd8bd76a1083bfc488ca7b8d61f6566b6e782a783ae`), next to this file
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
//! | conv1 | Conv1d k10 s4 relu | 271x1 | 66x24 | 264 | 15840 | 1056 |
//! | conv2 | Conv1d k8 s4 relu | 66x24 | 15x36 | 6948 | 103680 | 27792 |
//! | conv3 | Conv1d k4 s2 relu | 15x36 | 6x48 | 6960 | 41472 | 27840 |
//! | conv4 | Conv1d k3 s1 relu | 6x48 | 4x64 | 9280 | 36864 | 37120 |
//! | conv5 | Conv1d k3 s1 relu | 4x64 | 2x64 | 12352 | 24576 | 49408 |
//! | flatten1 | Flatten | 2x64 | 128 | 0 | 0 | 0 |
//! | dense1 | Dense relu | 128 | 100 | 12900 | 12800 | 51600 |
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
pub const SOURCE_MODEL: &str = "tinylidarnet_s.onnx";
/// sha256 of the ONNX model's bytes.
pub const SOURCE_SHA256: &str = "7df74e30a549edd794bf3e4395d1f600ea3c264e09a5db266e44c22ae2285d61";
/// `"int8"` or `"fp32"`: which arithmetic [`predict`] runs (drivers report it).
pub const PRECISION: &str = "fp32";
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
pub const WEIGHT_BYTES: usize = 217144;
/// Bytes of [`Scratch`], the only RAM the model needs besides its input and output.
pub const SCRATCH_BYTES: usize = core::mem::size_of::<Scratch>();
/// Elements of the first scratch buffer (the largest activation written there).
pub const PING_LEN: usize = 1584;
/// Elements of the second scratch buffer.
pub const PONG_LEN: usize = 540;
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
pub const WEIGHTS_FILE: &str = "tinylidarnet_s_tiled.weights.bin";
/// sha256 of [`WEIGHTS_FILE`]'s bytes.
pub const WEIGHTS_SHA256: &str = "3854207b0fbe9709e032ddd8bd76a1083bfc488ca7b8d61f6566b6e782a783ae";
/// Bytes of [`WEIGHTS_FILE`].
pub const WEIGHTS_LEN: usize = 238592;
/// Bytes aligned to a cache line: every layer's weights start on one.
#[repr(C, align(64))]
struct CacheAligned([u8; WEIGHTS_LEN]);
/// The weight matrices of every layer, one after another (each layer's `*_WEIGHT_AT`), in
/// flash. A file of another length does not compile.
static WEIGHTS: CacheAligned = CacheAligned(
    *include_bytes!("tinylidarnet_s_tiled.weights.bin"),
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
const _: () = assert!(1584 <= PING_LEN);
const _: () = assert!(540 <= PONG_LEN);
const _: () = assert!(288 <= PING_LEN);
const _: () = assert!(256 <= PONG_LEN);
const _: () = assert!(128 <= PING_LEN);
const _: () = assert!(100 <= PONG_LEN);
const _: () = assert!(50 <= PING_LEN);
const _: () = assert!(10 <= PONG_LEN);
const _: () = assert!(2 == OUTPUT_LEN);
const CONV1_IN_LEN: usize = 271;
const CONV1_IN_CHANNELS: usize = 1;
const CONV1_OUT_LEN: usize = 66;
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
    0.003601051, -0.00090649, 0.0045053707, 0.0028101837, 0.0030557476, 0.0, 0.0011471026,
    0.0062536304, 0.009007984, -0.010047966, 0.0022545664, 0.0038533185, 0.005358439, 0.0055426285,
    0.0046270164, -0.0011349419, -0.007547255, -0.020476542, -0.002418293, -0.00009256286,
    -0.0054072835, -0.0068691587, 0.02381281, 0.011805378,
];
/// Whether the kernel applies the ReLU after the bias.
const CONV1_RELU: bool = true;
const _: () = assert!(
    CONV1_DILATION == 1 && CONV1_ROW_LEN == CONV1_KERNEL * CONV1_IN_CHANNELS
);
/// conv1: Conv1d 271x1 -> 66x24, kernel 10, stride 4, dilation 1, relu (ONNX node `sequential_2_1/conv1d_10_1/convolution`).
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
const CONV2_IN_LEN: usize = 66;
const CONV2_IN_CHANNELS: usize = 24;
const CONV2_OUT_LEN: usize = 15;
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
    0.0035972502, 0.0005954967, 0.00024743855, -0.004104032, -0.0030307143, 0.0019909705, 0.0,
    -0.0019069567, 0.0025314325, 0.0056523355, 0.0064842193, -0.009876292, -0.000029367542,
    0.010863882, 0.011410323, 0.0049669286, 0.018242499, 0.0027730798, -0.0029959476, -0.0033468571,
    0.013483912, 0.0028680863, 0.006095912, 0.0075487364, -0.005321796, -0.005669596, 0.008918471,
    -0.0051786266, -0.002303058, -0.0047697746, -0.006267547, -0.00069859484, -0.008664175,
    -0.007951242, 0.013083932, 0.00994615,
];
/// Whether the kernel applies the ReLU after the bias.
const CONV2_RELU: bool = true;
const _: () = assert!(
    CONV2_DILATION == 1 && CONV2_ROW_LEN == CONV2_KERNEL * CONV2_IN_CHANNELS
);
/// conv2: Conv1d 66x24 -> 15x36, kernel 8, stride 4, dilation 1, relu (ONNX node `sequential_2_1/conv1d_11_1/convolution`).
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
const CONV3_IN_LEN: usize = 15;
const CONV3_IN_CHANNELS: usize = 36;
const CONV3_OUT_LEN: usize = 6;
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
    -0.01896021, -0.0013382663, -0.012010256, -0.006095648, -0.0009353161, -0.0019382888,
    -0.0018606031, 0.0030482635, 0.0034684415, 0.006768427, -0.0061605275, 0.008839768,
    0.00038223714, 0.01072195, 0.007331105, 0.00022415674, 0.009659337, -0.010279192, 0.012564779,
    0.0036742538, -0.0052282824, 0.014481257, -0.0040768576, -0.004579105, 0.0, 0.0035140458,
    0.0013209542, -0.015633944, 0.0014629363, 0.00392276, 0.0036672016, 0.0044521294, 0.000660947,
    0.0002302233, -0.0074412823, 0.020683285, 0.0044377353, -0.00831085, -0.0008842031, 0.02989453,
    -0.0031351652, 0.008732672, -0.0073051373, -0.00032337077, 0.0007546423, 0.017121147,
    0.0111202095, 0.0045332946,
];
/// Whether the kernel applies the ReLU after the bias.
const CONV3_RELU: bool = true;
const _: () = assert!(
    CONV3_DILATION == 1 && CONV3_ROW_LEN == CONV3_KERNEL * CONV3_IN_CHANNELS
);
/// conv3: Conv1d 15x36 -> 6x48, kernel 4, stride 2, dilation 1, relu (ONNX node `sequential_2_1/conv1d_12_1/convolution`).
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
const CONV4_IN_LEN: usize = 6;
const CONV4_IN_CHANNELS: usize = 48;
const CONV4_OUT_LEN: usize = 4;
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
    0.007966697, -0.0014205091, -0.0048329826, -0.0018240715, -0.008540248, -0.0006235349,
    -0.00022612282, 0.00566441, -0.0024774317, 0.008628855, 0.0018093968, -0.0084457835,
    -0.0013567907, -0.0057024537, 0.00015800906, 0.0044164206, 0.0017441608, 0.0009425649,
    0.0005153094, -0.001752195, -0.0011008014, 0.00001444093, 0.01612499, -0.004222872, 0.002184972,
    0.0045681624, -0.0054199486, 0.004936807, 0.006146879, 0.0030841674, 0.006527433, 0.01918476,
    0.0012916941, 0.010754444, 0.013068384, -0.003966677, 0.0037259278, 0.0014432822, 0.0069236914,
    0.004606361, 0.0, 0.0, -0.000571949, -0.0093490975, -0.006067714, -0.011383546, 0.012406138,
    0.016496088, -0.0015002162, -0.0123548135, -0.0040528714, 0.001706039, -0.0048062503,
    -0.007813252, -0.0014815944, 0.0018159659, -0.0002973279, 0.0072726565, 0.003220244,
    -0.0005260825, -0.018435098, 0.0026587632, -0.000041026527, -0.00025234232,
];
/// Whether the kernel applies the ReLU after the bias.
const CONV4_RELU: bool = true;
const _: () = assert!(
    CONV4_DILATION == 1 && CONV4_ROW_LEN == CONV4_KERNEL * CONV4_IN_CHANNELS
);
/// conv4: Conv1d 6x48 -> 4x64, kernel 3, stride 1, dilation 1, relu (ONNX node `sequential_2_1/conv1d_13_1/convolution`).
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
const CONV5_IN_LEN: usize = 4;
const CONV5_IN_CHANNELS: usize = 64;
const CONV5_OUT_LEN: usize = 2;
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
    -0.0026185326, -0.012619282, 0.0000071632485, 0.0076914625, 0.007085885, 0.0, 0.0,
    0.00024620976, 0.006402757, 0.00143969, -0.0045025256, 0.009069801, 0.030223282, 0.000109792876,
    -0.005193683, 0.00054423633, -0.007239155, 0.0, 0.002579731, 0.0019874359, 0.0, -0.0024364032,
    0.0067794, 0.0078917965, 0.012696496, -0.00082102837, 0.0072564236, -0.00480892, 0.00612474,
    -0.0033135081, 0.0002513918, 0.0252431, 0.0, -0.002917452, 0.005061598, 0.00529004, 0.0,
    -0.00006158024, 0.0033900721, -0.000258368, 0.0008820756, 0.0042316364, 0.0007189097,
    0.005182898, 0.0077534537, -0.0002643731, -0.0013011463, 0.003488998, 0.018795414, 0.0047974666,
    -0.0001345831, -0.00032098815, -0.005661336, 0.00061259797, 0.0029513226, 0.00049979787,
    0.013123682, 0.0021972165, -0.010108976, 0.0042323843, 0.0, -0.009954439, 0.0010596402, 0.0,
];
/// Whether the kernel applies the ReLU after the bias.
const CONV5_RELU: bool = true;
const _: () = assert!(
    CONV5_DILATION == 1 && CONV5_ROW_LEN == CONV5_KERNEL * CONV5_IN_CHANNELS
);
/// conv5: Conv1d 4x64 -> 2x64, kernel 3, stride 1, dilation 1, relu (ONNX node `sequential_2_1/conv1d_14_1/convolution`).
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
///flatten1: Flatten 2x64 -> 128 (ONNX node `sequential_2_1/dense_8_1/MatMul`) is free: channels-last data is already in flatten order.
#[allow(dead_code)]
const FLATTEN1_LEN: usize = 128;
const DENSE1_OUT_CHANNELS: usize = 100;
/// Inputs per output row (kernel taps x input channels, or input features).
const DENSE1_ROW_LEN: usize = 128;
/// Byte offset of the weights in [`WEIGHTS`]: `[tap][block][lane]` little-endian f32, blocks of
/// `tiled::LANES` output channels (zero past the channels).
const DENSE1_WEIGHT_AT: usize = 151808;
static DENSE1_WEIGHT: &[u8] = weights(
    DENSE1_WEIGHT_AT,
    tiled::packed_f32_len(DENSE1_OUT_CHANNELS, DENSE1_ROW_LEN),
);
static DENSE1_BIAS: [f32; DENSE1_OUT_CHANNELS] = [
    -0.002092748, 0.0043410184, 0.0030867418, 0.0, 0.0035172014, 0.0022616826, 0.019119276,
    0.0052952743, 0.0014855294, -0.006059432, 0.011836672, 0.0007961583, 0.0, -0.0075612976,
    0.006364436, 0.0019102938, -0.0021249554, 0.00511976, -0.0033391768, -0.0014859634,
    -0.00064575096, 0.00009562178, -0.0017722617, -0.0038767685, 0.0012602072, -0.00067242066,
    0.00025401998, 0.0, 0.006139212, -0.0043023843, 0.0, 0.0, 0.0018447852, 0.000047945756,
    -0.00080499204, 0.0011697881, 0.0049921535, 0.0011133606, 0.0, -0.011679919, -0.00036420452,
    -0.0005088067, 0.009633134, -0.001214666, 0.0051394748, -0.0023637712, -0.007146862, 0.0,
    0.0050713937, 0.0049051098, 0.009288263, -0.0030424083, 0.0036405397, -0.004076318, 0.0,
    0.0037679707, -0.00338669, -0.0023159182, 0.0042888094, 0.0002719182, 0.010831295, 0.0015408781,
    0.0, -0.005682719, -0.0069938605, 0.005547818, 0.0, 0.0003962126, -0.0028434242, -0.0004040341,
    -0.0047118515, 0.0, -0.006405623, -0.0042122495, 0.002724522, 0.0046743155, 0.017092597, 0.0,
    -0.0027327002, 0.007182877, -0.00042909372, 0.00094375724, -0.0023438563, -0.0012691303,
    -0.00800113, 0.0015580136, -0.005527728, -0.0049289577, 0.009441539, 0.0, 0.00101069,
    -0.0069159335, 0.0013236544, 0.0073583988, -0.0040180967, 0.0010528556, 0.005102699,
    -0.00000053097665, 0.0, 0.013431142,
];
/// Whether the kernel applies the ReLU after the bias.
const DENSE1_RELU: bool = true;
/// dense1: Dense 128 -> 100, relu (ONNX node `sequential_2_1/dense_8_1/MatMul`).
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
const DENSE2_WEIGHT_AT: usize = 209152;
static DENSE2_WEIGHT: &[u8] = weights(
    DENSE2_WEIGHT_AT,
    tiled::packed_f32_len(DENSE2_OUT_CHANNELS, DENSE2_ROW_LEN),
);
static DENSE2_BIAS: [f32; DENSE2_OUT_CHANNELS] = [
    0.0, -0.0044915765, 0.003953859, 0.0046696956, -0.00077003136, -0.008018505, -0.0007383186,
    -0.0009583834, 0.004925926, 0.0013208356, 0.00029215295, 0.004969668, 0.0, -0.002778646,
    -0.015612011, -0.011513002, -0.0051662936, -0.00075747276, -0.0013697044, 0.0039900765,
    -0.011384197, 0.0015087601, -0.0024567922, 0.0063967598, 0.0069138976, 0.0025994796,
    -0.004271403, -0.00050727767, 0.00019345804, 0.009508321, 0.0, -0.0006374332, 0.0053813304,
    -0.0028364728, -0.0050846105, -0.0037916177, 0.0022319998, 0.0, -0.001332245, -0.01760575,
    0.025504868, -0.0023732581, 0.0050483076, -0.0026872824, 0.006766147, -0.0013352564,
    0.0041685435, 0.0037288438, -0.0038938455, 0.0045037777,
];
/// Whether the kernel applies the ReLU after the bias.
const DENSE2_RELU: bool = true;
/// dense2: Dense 100 -> 50, relu (ONNX node `sequential_2_1/dense_9_1/MatMul`).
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
const DENSE3_WEIGHT_AT: usize = 234752;
static DENSE3_WEIGHT: &[u8] = weights(
    DENSE3_WEIGHT_AT,
    tiled::packed_f32_len(DENSE3_OUT_CHANNELS, DENSE3_ROW_LEN),
);
static DENSE3_BIAS: [f32; DENSE3_OUT_CHANNELS] = [
    -0.0014207055, 0.003120519, 0.00976424, 0.0048341053, 0.0045470074, -0.002887151, 0.0039027536,
    0.00719395, -0.0010328181, 0.0032280232,
];
/// Whether the kernel applies the ReLU after the bias.
const DENSE3_RELU: bool = true;
/// dense3: Dense 50 -> 10, relu (ONNX node `sequential_2_1/dense_10_1/MatMul`).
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
const DENSE4_WEIGHT_AT: usize = 237952;
static DENSE4_WEIGHT: &[u8] = weights(
    DENSE4_WEIGHT_AT,
    tiled::packed_f32_len(DENSE4_OUT_CHANNELS, DENSE4_ROW_LEN),
);
static DENSE4_BIAS: [f32; DENSE4_OUT_CHANNELS] = [0.0032909955, 0.0035222834];
/// Whether the kernel applies the ReLU after the bias.
const DENSE4_RELU: bool = false;
/// dense4: Dense 10 -> 2, tanh (ONNX node `sequential_2_1/dense_11_1/MatMul`).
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
