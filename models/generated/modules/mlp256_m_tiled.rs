//! mlp256_m.onnx compiled to fp32 by tinylidar-compile 0.1.0: do not edit by hand.
//!
//! - Source model: `mlp256_m.onnx`, sha256 `1cd0ba65a8323d719ba0b0bbb767ac657b614805e9867b0395832e06aacc57cb`
//! - Input: 541 positions x 1 channels, channels-last (`[position][channel]`); output: 2 values
//! - Parameters: 205,058; multiply-accumulates per inference: 204,544
//! - RAM: 2,048 B of scratch (the caller's [`Scratch`]) + 2164 B input + 8 B output (f32)
//! - Flash: 834,568 B of constants plus code; the weight matrices (832,512 B, 14,336 B of them the zero padding of the kernel's packing) are in `mlp256_m_tiled.weights.bin` (sha256 `76c762fb3d3f44ac99c5167a9f8181cd0b639c556c6900b01377e2e94ef7a42e`), next to this file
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
//! | flatten1 | Flatten | 541x1 | 541 | 0 | 0 | 0 |
//! | dense1 | Dense relu | 541 | 256 | 138752 | 138496 | 555008 |
//! | dense2 | Dense relu | 256 | 256 | 65792 | 65536 | 263168 |
//! | dense3 | Dense tanh | 256 | 2 | 514 | 512 | 2056 |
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
pub const SOURCE_MODEL: &str = "mlp256_m.onnx";
/// sha256 of the ONNX model's bytes.
pub const SOURCE_SHA256: &str = "1cd0ba65a8323d719ba0b0bbb767ac657b614805e9867b0395832e06aacc57cb";
/// `"int8"` or `"fp32"`: which arithmetic [`predict`] runs (drivers report it).
pub const PRECISION: &str = "fp32";
/// Scan positions the model takes.
pub const INPUT_LEN: usize = 541;
/// Values per scan position (1 for a plain range scan).
pub const INPUT_CHANNELS: usize = 1;
/// Values [`predict`] returns.
pub const OUTPUT_LEN: usize = 2;
/// Trainable parameters of the (float) model.
pub const PARAMS: usize = 205058;
/// Multiply-accumulates per inference.
pub const MACS: usize = 204544;
/// Bytes of weights, biases and requantization constants in flash.
pub const WEIGHT_BYTES: usize = 820232;
/// Bytes of [`Scratch`], the only RAM the model needs besides its input and output.
pub const SCRATCH_BYTES: usize = core::mem::size_of::<Scratch>();
/// Elements of the first scratch buffer (the largest activation written there).
pub const PING_LEN: usize = 256;
/// Elements of the second scratch buffer.
pub const PONG_LEN: usize = 256;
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
pub const WEIGHTS_FILE: &str = "mlp256_m_tiled.weights.bin";
/// sha256 of [`WEIGHTS_FILE`]'s bytes.
pub const WEIGHTS_SHA256: &str = "76c762fb3d3f44ac99c5167a9f8181cd0b639c556c6900b01377e2e94ef7a42e";
/// Bytes of [`WEIGHTS_FILE`].
pub const WEIGHTS_LEN: usize = 832512;
/// Bytes aligned to a cache line: every layer's weights start on one.
#[repr(C, align(64))]
struct CacheAligned([u8; WEIGHTS_LEN]);
/// The weight matrices of every layer, one after another (each layer's `*_WEIGHT_AT`), in
/// flash. A file of another length does not compile.
static WEIGHTS: CacheAligned = CacheAligned(
    *include_bytes!("mlp256_m_tiled.weights.bin"),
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
    dense1(input, &mut scratch.ping);
    dense2(&scratch.ping, &mut scratch.pong);
    dense3(&scratch.pong, &mut output);
    output
}
const _: () = assert!(256 <= PING_LEN);
const _: () = assert!(256 <= PONG_LEN);
const _: () = assert!(2 == OUTPUT_LEN);
///flatten1: Flatten 541x1 -> 541 (ONNX node `sequential_4_1/dense_15_1/MatMul`) is free: channels-last data is already in flatten order.
#[allow(dead_code)]
const FLATTEN1_LEN: usize = 541;
const DENSE1_OUT_CHANNELS: usize = 256;
/// Inputs per output row (kernel taps x input channels, or input features).
const DENSE1_ROW_LEN: usize = 541;
/// Byte offset of the weights in [`WEIGHTS`]: `[tap][block][lane]` little-endian f32, blocks of
/// `tiled::LANES` output channels (zero past the channels).
const DENSE1_WEIGHT_AT: usize = 0;
static DENSE1_WEIGHT: &[u8] = weights(
    DENSE1_WEIGHT_AT,
    tiled::packed_f32_len(DENSE1_OUT_CHANNELS, DENSE1_ROW_LEN),
);
static DENSE1_BIAS: [f32; DENSE1_OUT_CHANNELS] = [
    -0.0037341649, -0.002578729, 0.00010411935, -0.0030434118, -0.0052219313, -0.0036714799,
    -0.0023421217, 0.000787748, -0.0016978438, -0.0056901965, -0.0019696034, -0.0015908058,
    -0.0030007793, -0.0051861196, -0.0022682548, -0.0026015104, -0.0023686704, -0.00060603954,
    0.0019459581, -0.0015310954, 0.00033723935, -0.0018842501, 0.0, -0.0018710297, -0.0043311184,
    0.001567861, 0.0016480697, -0.00073869986, -0.00047321778, 0.0, -0.0005151731, 0.0,
    -0.00027043064, -0.0066851843, 0.0013927821, 0.002347072, 0.0012597585, -0.0029637015,
    0.0022960885, -0.0009888842, 0.0029803293, 0.0021006383, 0.0066840868, -0.00035824592,
    -0.0015667897, 0.0014318748, -0.0013191744, 0.003085954, -0.0014821086, -0.0011171495,
    -0.0027411697, 0.0024597344, 0.0055945884, -0.0019605, 0.0002442925, -0.0006771382,
    0.0014173338, 0.0025726268, -0.00047953782, 0.00085665064, 0.0, 0.0032082638, -0.002387129,
    0.00008672113, -0.0030909025, 0.000056029705, 0.0022396424, -0.00030247695, -0.0015590052,
    -0.0014275645, 0.0019953826, -0.0016539571, -0.0004018536, -0.009922075, -0.0018225658,
    -0.00242345, 0.000834474, -0.0016260438, 0.0032565598, 0.0, 0.0003516964, -0.002346842,
    0.0017429871, -0.00036395714, 0.0009071022, 0.0028568464, -0.0019646252, 0.0, 0.0, 0.0025525172,
    0.00062434847, 0.0005377916, 0.004669455, 0.0037281807, -0.002170979, 0.0020222527,
    -0.0007071302, -0.0006098626, -0.000036666475, -0.0028767923, -0.0017870984, 0.0019447756,
    0.00036667497, -0.0043263137, 0.0016177836, -0.0010544561, -0.0024602788, -0.0014551257,
    -0.0039029086, -0.0062773265, 0.00033476477, 0.0013810843, 0.0005016627, -0.002278235,
    -0.0021341231, -0.0022650114, -0.0016121176, -0.0019940496, 0.0014590224, -0.0021528825,
    -0.00043295266, -0.001653955, -0.0028128875, 0.0014767206, -0.00032605338, 0.0018327524,
    0.000810112, -0.00014289594, -0.007433181, 0.003306421, -0.00249965, 0.0003097045,
    -0.0015278523, -0.0014205255, -0.0007194982, 0.002648783, -0.0005252625, -0.0018368389,
    -0.0023456886, -0.0022530004, 0.004312381, -0.0014390831, -0.0042069904, 0.0049586818,
    0.00327439, 0.0017061486, 0.0012708728, -0.0010487749, 0.0012612339, -0.0015892509,
    0.0036153272, -0.0016518083, 0.00023408758, -0.0006827278, -0.0053411545, 0.0022330573,
    -0.00078635104, 0.001819873, 0.0009619059, -0.0016296007, -0.0029706324, -0.0001359599,
    -0.0006311149, -0.00682938, 0.0018163486, -0.0012231385, -0.0007631599, 0.0014462727,
    0.00022956924, 0.001038002, -0.0032516674, 0.00091268914, 0.002640882, 0.0011463442, 0.0,
    -0.0010687598, -0.0017465443, 0.000063803986, 0.003059526, 0.0017401773, 0.0013239322,
    -0.00018402454, -0.0071404087, 0.0005179736, -0.0016793254, -0.0009379754, -0.0026675814,
    -0.0009461705, 0.0010830003, -0.0041482355, 0.0018517369, 0.0005170895, -0.000431684,
    0.0012137153, -0.0023510652, 0.0021144412, 0.0034525665, 0.0008917499, -0.0011684764,
    -0.0014572138, 0.0023325682, 0.0052973866, -0.0033426748, 0.0027486284, -0.0025524753,
    0.003535555, 0.0, -0.0011955366, 0.0024417457, -0.0009231837, -0.0008264561, -0.0010501213,
    -0.0034544934, 0.0005131259, -0.0025423167, -0.001103294, -0.000008759322, 0.0010174405,
    -0.002099361, -0.0023936238, -0.000024052923, 0.00046533413, -0.0032839652, -0.0015059332,
    0.00054210925, -0.0032806383, 0.003199306, -0.0008115034, -0.0010808702, 0.0, 0.000023302206,
    -0.0019655523, -0.00010456392, -0.001814992, 0.0019237953, 0.0039258027, -0.0015577503,
    -0.0013323189, -0.002638876, 0.0029183773, -0.0010089166, -0.00029957853, -0.00008860137,
    -0.000005203641, -0.0047308845, 0.00044564813, -0.0024497798, 0.0060496763, -0.0017545816,
    -0.0007625646, -0.0012579613, -0.00023297286, -0.00040460864, -0.0008980359, 0.008072636,
    0.0014995772,
];
/// Whether the kernel applies the ReLU after the bias.
const DENSE1_RELU: bool = true;
/// dense1: Dense 541 -> 256, relu (ONNX node `sequential_4_1/dense_15_1/MatMul`).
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
const DENSE2_OUT_CHANNELS: usize = 256;
/// Inputs per output row (kernel taps x input channels, or input features).
const DENSE2_ROW_LEN: usize = 256;
/// Byte offset of the weights in [`WEIGHTS`]: `[tap][block][lane]` little-endian f32, blocks of
/// `tiled::LANES` output channels (zero past the channels).
const DENSE2_WEIGHT_AT: usize = 553984;
static DENSE2_WEIGHT: &[u8] = weights(
    DENSE2_WEIGHT_AT,
    tiled::packed_f32_len(DENSE2_OUT_CHANNELS, DENSE2_ROW_LEN),
);
static DENSE2_BIAS: [f32; DENSE2_OUT_CHANNELS] = [
    0.0, -0.0020955873, -0.0023307728, 0.003627376, 0.004377311, -0.0017283792, -0.002728632,
    -0.0018263824, -0.0015178156, 0.0044489936, 0.00005849945, 0.009083429, 0.0, 0.0023437645,
    0.0022718036, 0.0, -0.0042586476, 0.0021103362, -0.0043323277, 0.0002751387, -0.0034115284,
    -0.0036494911, 0.0065185777, 0.00051297667, 0.0035895049, -0.0061440943, -0.0011428084,
    0.0060000657, -0.0015618816, 0.004223075, -0.002781405, -0.0028345964, -0.0020001086,
    0.00091155403, -0.0017291199, 0.0011263334, -0.0006156502, 0.0011032581, 0.0013501073,
    -0.00016438171, -0.0012666242, -0.0009013941, -0.0007435045, 0.0038130293, 0.0, -0.005236938,
    -0.0055702883, 0.001472309, -0.0014322079, -0.0032475223, -0.002615757, 0.0022557802,
    -0.0035158317, -0.0071136854, 0.002245645, -0.002222509, 0.0014832021, 0.00027051568,
    0.00004762603, 0.0035097701, -0.00085720216, -0.0008991308, -0.0034572994, -0.002015674,
    -0.0059768558, -0.0004986134, 0.0007093428, -0.0047895066, -0.0014140784, 0.004602711,
    -0.0047024805, 0.0034788623, -0.003057103, -0.0010251182, 0.0011559225, -0.0015462248, 0.0,
    0.0005626666, 0.0041377037, -0.00023441645, 0.0048058387, 0.0001991318, -0.0049567115,
    0.0014556093, -0.0064952923, 0.006092702, 0.0032702642, -0.000012004754, -0.005354436,
    -0.003829286, -0.0022530043, 0.00015568739, -0.00010448023, -0.002602133, -0.003762943,
    0.004224502, 0.0064713284, -0.000029342886, 0.0032652766, 0.0031130386, -0.00011126176,
    -0.0021169747, -0.0028779842, -0.006270019, -0.0037827857, 0.0034014243, -0.0027000215,
    -0.0022565033, -0.000054011794, 0.0010806965, -0.00066668534, -0.0061833328, 0.0038131857,
    -0.0021389432, -0.0023294427, 0.005939962, 0.0039615436, 0.003406514, -0.0029817813,
    -0.00041255608, 0.007519863, -0.004140364, 0.0043902337, 0.006645941, -0.0012649548,
    0.00033699928, -0.0049558524, 0.0039070444, -0.0015372478, -0.0034900121, -0.00036738857,
    -0.0013925524, -0.0023960397, -0.00055636227, -0.0011207683, -0.0015358129, -0.0013317575,
    -0.0029532565, 0.0048788674, -0.0025187097, -0.003499801, -0.0032836823, 0.000009056475,
    0.0005367604, -0.001248309, 0.0071619577, 0.0010699596, -0.0022287166, -0.00490443,
    -0.0021022833, -0.0012634082, 0.0007880269, -0.0005733857, -0.0016914476, 0.0, -0.00005513093,
    -0.0018322425, 0.0009650905, -0.0058848737, 0.0034777431, -0.0032882146, 0.000595675,
    -0.0023798954, -0.002533276, -0.00121092, 0.0010741932, -0.0023836347, 0.00058710953,
    -0.000055977813, 0.000116598174, -0.0016083725, 0.000653716, -0.00029379324, 0.0, -0.009228592,
    0.0023727252, -0.002533316, 0.003581432, 0.0065832175, -0.0022052664, 0.003415121, 0.0035303745,
    -0.0041424115, -0.0006762851, 0.00053771236, -0.0050209365, 0.0020070313, 0.008865444,
    -0.0020167478, -0.0007224873, 0.0031190282, 0.002218373, -0.0016141505, -0.0026987921,
    0.00022422223, -0.0038645493, 0.0030547772, 0.0, 0.0012350018, -0.0032923194, -0.0020025254,
    -0.0032146953, -0.00077674683, 0.0033972994, -0.0078581255, -0.0006675128, 0.00125878,
    -0.004253703, -0.00034394322, -0.00061487406, -0.00037490056, 0.0039020737, -0.009213493,
    0.0015188585, 0.0032548532, -0.0004274256, -0.0056118886, -0.00033814405, -0.004129333,
    -0.0035237828, -0.002775455, 0.0037529084, -0.0018410364, -0.0027191197, 0.0025474555,
    -0.0021813042, -0.0008595806, -0.0008834355, 0.00019370196, 0.004799874, -0.0024342355,
    -0.00028231548, -0.0043701045, -0.0019958, 0.0022644273, -0.0005987219, 0.0043561347,
    -0.0031473944, -0.002937019, 0.00085847516, 0.0038848892, -0.003321593, 0.0010983798,
    -0.0019544028, -0.002007735, -0.0003899888, -0.002696915, -0.0043810685, -0.00081386894,
    0.0011073316, -0.0015407996, -0.006042366, 0.0, 0.0007717807, -0.0018820195, 0.0033709477,
];
/// Whether the kernel applies the ReLU after the bias.
const DENSE2_RELU: bool = true;
/// dense2: Dense 256 -> 256, relu (ONNX node `sequential_4_1/dense_16_1/MatMul`).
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
const DENSE3_OUT_CHANNELS: usize = 2;
/// Inputs per output row (kernel taps x input channels, or input features).
const DENSE3_ROW_LEN: usize = 256;
/// Byte offset of the weights in [`WEIGHTS`]: `[tap][block][lane]` little-endian f32, blocks of
/// `tiled::LANES` output channels (zero past the channels).
const DENSE3_WEIGHT_AT: usize = 816128;
static DENSE3_WEIGHT: &[u8] = weights(
    DENSE3_WEIGHT_AT,
    tiled::packed_f32_len(DENSE3_OUT_CHANNELS, DENSE3_ROW_LEN),
);
static DENSE3_BIAS: [f32; DENSE3_OUT_CHANNELS] = [0.004438585, 0.0019066219];
/// Whether the kernel applies the ReLU after the bias.
const DENSE3_RELU: bool = false;
/// dense3: Dense 256 -> 2, tanh (ONNX node `sequential_4_1/dense_17_1/MatMul`).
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
