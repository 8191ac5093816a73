//! mlp256_s.onnx compiled to fp32 by tinylidar-compile 0.1.0: do not edit by hand.
//!
//! - Source model: `mlp256_s.onnx`, sha256 `62d2c20fd4a0249d80fcdd5db7caad276bceafaea92cee55ffced10288d17259`
//! - Input: 271 positions x 1 channels, channels-last (`[position][channel]`); output: 2 values
//! - Parameters: 135,938; multiply-accumulates per inference: 135,424
//! - RAM: 2,048 B of scratch (the caller's [`Scratch`]) + 1084 B input + 8 B output (f32)
//! - Flash: 558,088 B of constants plus code; the weight matrices (556,032 B, 14,336 B of them the zero padding of the kernel's packing) are in `mlp256_s_tiled.weights.bin` (sha256 `8a47e32c736483bab91eccb83ffffa385adb5bd6d142bbf1b40d22a3aec17d8d`), next to this file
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
//! | flatten1 | Flatten | 271x1 | 271 | 0 | 0 | 0 |
//! | dense1 | Dense relu | 271 | 256 | 69632 | 69376 | 278528 |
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
pub const SOURCE_MODEL: &str = "mlp256_s.onnx";
/// sha256 of the ONNX model's bytes.
pub const SOURCE_SHA256: &str = "62d2c20fd4a0249d80fcdd5db7caad276bceafaea92cee55ffced10288d17259";
/// `"int8"` or `"fp32"`: which arithmetic [`predict`] runs (drivers report it).
pub const PRECISION: &str = "fp32";
/// Scan positions the model takes.
pub const INPUT_LEN: usize = 271;
/// Values per scan position (1 for a plain range scan).
pub const INPUT_CHANNELS: usize = 1;
/// Values [`predict`] returns.
pub const OUTPUT_LEN: usize = 2;
/// Trainable parameters of the (float) model.
pub const PARAMS: usize = 135938;
/// Multiply-accumulates per inference.
pub const MACS: usize = 135424;
/// Bytes of weights, biases and requantization constants in flash.
pub const WEIGHT_BYTES: usize = 543752;
/// Bytes of [`Scratch`], the only RAM the model needs besides its input and output.
pub const SCRATCH_BYTES: usize = core::mem::size_of::<Scratch>();
/// Elements of the first scratch buffer (the largest activation written there).
pub const PING_LEN: usize = 256;
/// Elements of the second scratch buffer.
pub const PONG_LEN: usize = 256;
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
pub const WEIGHTS_FILE: &str = "mlp256_s_tiled.weights.bin";
/// sha256 of [`WEIGHTS_FILE`]'s bytes.
pub const WEIGHTS_SHA256: &str = "8a47e32c736483bab91eccb83ffffa385adb5bd6d142bbf1b40d22a3aec17d8d";
/// Bytes of [`WEIGHTS_FILE`].
pub const WEIGHTS_LEN: usize = 556032;
/// Bytes aligned to a cache line: every layer's weights start on one.
#[repr(C, align(64))]
struct CacheAligned([u8; WEIGHTS_LEN]);
/// The weight matrices of every layer, one after another (each layer's `*_WEIGHT_AT`), in
/// flash. A file of another length does not compile.
static WEIGHTS: CacheAligned = CacheAligned(
    *include_bytes!("mlp256_s_tiled.weights.bin"),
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
///flatten1: Flatten 271x1 -> 271 (ONNX node `sequential_5_1/dense_18_1/MatMul`) is free: channels-last data is already in flatten order.
#[allow(dead_code)]
const FLATTEN1_LEN: usize = 271;
const DENSE1_OUT_CHANNELS: usize = 256;
/// Inputs per output row (kernel taps x input channels, or input features).
const DENSE1_ROW_LEN: usize = 271;
/// Byte offset of the weights in [`WEIGHTS`]: `[tap][block][lane]` little-endian f32, blocks of
/// `tiled::LANES` output channels (zero past the channels).
const DENSE1_WEIGHT_AT: usize = 0;
static DENSE1_WEIGHT: &[u8] = weights(
    DENSE1_WEIGHT_AT,
    tiled::packed_f32_len(DENSE1_OUT_CHANNELS, DENSE1_ROW_LEN),
);
static DENSE1_BIAS: [f32; DENSE1_OUT_CHANNELS] = [
    -0.00020244798, -0.0006060487, -0.00092133996, -0.0015053942, -0.002452037, -0.0051509794,
    -0.0005370554, 0.00029505437, -0.000270635, -0.0020122526, -0.003305849, -0.0033578423,
    0.0004185969, 0.0009936928, -0.005176597, -0.000013808244, -0.0027818938, -0.0024205535,
    0.003874961, 0.0040317816, 0.0038273633, -0.0032376244, -0.0026754094, 0.0022462122,
    -0.0019838996, -0.0012258831, 0.0009600693, -0.00031538968, 0.0013754461, -0.0018521118,
    -0.0013840923, -0.0021089916, -0.0005700045, -0.0029537445, 0.0021485616, -0.0015869038,
    -0.0011597736, 0.0047978377, 0.0003904928, -0.002893314, 0.00005415941, 0.0030030643,
    -0.00011575501, 0.0009836047, -0.003936887, 0.00033277183, -0.00361943, 0.00038494653,
    -0.0025308179, 0.0019129545, -0.0008645411, 0.0061134826, 0.00056935824, -0.005918177,
    0.0004838837, -0.00042430664, 0.0012856829, -0.0026645742, -0.002778607, -0.0045499997, 0.0,
    -0.00043554557, -0.0007990445, 0.0048014307, -0.0018871593, 0.0014344851, 0.0, 0.0024059932,
    0.00068778003, 0.0062372317, 0.004893104, 0.00022283664, -0.0032598705, -0.003454971,
    -0.0042890585, 0.008042813, 0.009061924, 0.0, -0.0019585558, -0.0021258637, -0.0019536472,
    -0.0020587568, -0.0014217192, 0.00021753329, -0.002042216, 0.0038237213, -0.0028371685, 0.0,
    -0.0011143108, -0.0032800804, -0.003094674, 0.004402828, 0.0055964515, 0.001423787,
    -0.0036558101, 0.0007848065, -0.0021444764, 0.0053118174, -0.0035778102, 0.008544724,
    0.0023626878, 0.0, 0.0012563689, -0.0005241668, -0.0025791537, -0.00006513765, -0.003290218,
    0.0, -0.0035926625, -0.00051981694, 0.0012633381, -0.0005370701, 0.0029141011, -0.0019579898,
    0.0029061502, -0.0045989603, -0.00056003634, -0.0022287206, 0.0005359934, -0.0010878147, 0.0,
    0.006237833, -0.0016721507, 0.0005498272, 0.000827254, 0.0021349941, -0.0028950088,
    -0.00011674361, 0.0027465425, -0.00083009363, 0.0061918423, 0.004327941, 0.000080307334,
    0.0024124577, 0.0031873083, 0.0, 0.0057395627, -0.000019979274, -0.0034961854, -0.0032746217,
    0.00023105061, -0.00453703, -0.0010407178, 0.0027350786, 0.00093523593, -0.0009073328,
    -0.0007686044, 0.0009832525, -0.0009500944, -0.0031457138, 0.0013925603, -0.0015232163,
    0.00019862765, 0.0008758826, -0.005288052, 0.0026988306, 0.0051369495, -0.0027044825,
    0.006411307, -0.0018847027, -0.0037423468, -0.00030943917, -0.0036699108, -0.0036343753,
    -0.0021022123, 0.002545776, -0.0041883225, -0.0051124897, 0.0052770586, 0.00077283784,
    -0.0012479653, -0.0023895053, -0.00011308937, 0.00080152333, 0.0053273016, -0.0016217303,
    -0.0030216977, -0.008038789, -0.001616717, 0.0, 0.0015495133, -0.003794615, -0.0010710703,
    -0.0024509942, -0.0011466277, 0.0070931586, -0.003434733, -0.00556643, 0.0029845955,
    -0.00014122845, -0.0044521093, 0.00018162989, 0.002235804, 0.0006228157, -0.00185349,
    -0.0011490445, -0.0023610152, -0.0010213279, 0.0021347206, 0.0026180027, -0.004673895,
    0.0013153924, -0.0013149107, 0.003047803, -0.0030867525, 0.0010057817, -0.000554049,
    0.0038525474, -0.00001813293, -0.00056325685, 0.0018288813, 0.00014062574, 0.0000023131013, 0.0,
    0.0006876791, -0.0029787994, -0.0014974918, 0.00819174, -0.0026691651, 0.0018870396,
    -0.0059869075, -0.0014521658, -0.0014106117, -0.0018490994, -0.00012043226, -0.0037186434,
    0.0021587277, 0.0015282063, -0.004122272, -0.0013199408, 0.0014433849, -0.00075095677,
    -0.008220072, 0.0028473015, 0.00392835, 0.002753511, -0.0024768605, 0.0, 0.0007099015,
    -0.0023535134, -0.0025775128, -0.0051065166, 0.0031294995, 0.0043469006, -0.0012671152,
    0.0016031419, -0.003107348, 0.0009078468, 0.0, -0.00085138937, 0.0007343525, -0.00037900498,
    -0.00080691243, 0.0054253144, 0.0, -0.0027016255,
];
/// Whether the kernel applies the ReLU after the bias.
const DENSE1_RELU: bool = true;
/// dense1: Dense 271 -> 256, relu (ONNX node `sequential_5_1/dense_18_1/MatMul`).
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
const DENSE2_WEIGHT_AT: usize = 277504;
static DENSE2_WEIGHT: &[u8] = weights(
    DENSE2_WEIGHT_AT,
    tiled::packed_f32_len(DENSE2_OUT_CHANNELS, DENSE2_ROW_LEN),
);
static DENSE2_BIAS: [f32; DENSE2_OUT_CHANNELS] = [
    -0.0073263785, -0.00302333, -0.0035272886, 0.002845039, 0.0035088197, -0.001424508, 0.001511707,
    0.008816024, -0.0032866711, 0.0040778085, 0.0010526851, -0.0051075476, 0.0, 0.008355057,
    0.004731694, 0.0, -0.0043555894, 0.003517617, -0.0033443584, -0.004294989, -0.0055343206,
    -0.00046390717, -0.0018694397, 0.00096284447, 0.0034632287, -0.001500915, -0.0013789878,
    -0.00021513633, -0.0024626243, 0.0015705918, -0.0032725034, -0.0029707733, -0.001292979,
    -0.0020734225, -0.00022386531, 0.001334213, -0.0011886571, 0.001538121, -0.0040159416,
    -0.0041360976, -0.0017419598, 0.0015287902, -0.0019364062, 0.0039291563, -0.0019923928,
    -0.0034848491, -0.0048830034, 0.0018749142, -0.004976771, -0.0032503726, 0.000799315,
    0.0016012149, -0.002411174, -0.0071999365, 0.0024470692, 0.008277499, -0.00081175717,
    0.0038279127, 0.0053381547, 0.0033546747, -0.00060754374, 0.0021877328, -0.0034168235,
    0.00018849476, -0.002336441, 0.005102537, 0.0028069045, -0.0024416316, 0.001937401,
    -0.0021014754, -0.0012628745, 0.0045580585, 0.0011140666, -0.00012389944, -0.0015544924,
    -0.004667333, -0.003982401, 0.0033188146, -0.004547101, 0.00045203243, 0.001830433,
    -0.0017277065, -0.002534979, -0.0069952635, -0.003636561, -0.00007207429, 0.0042779692,
    -0.00036161314, -0.0013330535, -0.0034434304, -0.0048516374, -0.0019424174, -0.0041488,
    -0.00033870837, -0.0019921758, 0.0010103822, 0.0022030799, 0.0026077742, 0.0020514305,
    0.0037286894, 0.00083237916, -0.0060039866, -0.0039452566, -0.004586879, -0.006644991,
    -0.00012710721, -0.0019600263, 0.0016803832, -0.003017717, 0.0013142655, 0.011913103,
    -0.001727392, 0.0035059862, -0.0020935799, -0.0037607406, 0.0020057124, -0.0020807518,
    0.0036799326, -0.005201872, -0.00037330267, 0.0034361095, -0.00060083007, 0.0046564713,
    0.004683634, -0.0005673936, 0.008064632, -0.0034164246, 0.0031981915, 0.0007756894,
    -0.0035142028, -0.0051866462, -0.00077395927, -0.0026653945, -0.0011024958, -0.0041195354,
    -0.0026254766, -0.0019001593, -0.00586832, 0.00033266176, 0.0010923895, -0.0036978256,
    -0.003137354, -0.000039913437, 0.0015130513, 0.0005209778, 0.002136716, -0.0004639834,
    0.0022999304, -0.0021299245, -0.0014943971, -0.0019524789, 0.0017322592, -0.0016840905,
    -0.004356103, -0.0039663236, -0.005342737, -0.0017913949, 0.0031593158, -0.0019843464,
    0.0033887436, -0.003315817, 0.000811998, -0.0030961502, -0.0035032446, -0.004941354,
    0.0059415866, -0.0026945877, -0.00006247022, -0.002904133, -0.004435655, 0.0011128633,
    0.0014202329, -0.0005015977, 0.0, -0.0045526796, -0.0018223786, -0.002629414, 0.001495785,
    0.011033992, -0.003006697, 0.0032116997, 0.0028575312, -0.0018388116, -0.007425486,
    -0.0018241417, 0.00035445162, 0.003811098, 0.0, -0.0044743847, 0.001773372, -0.0020594737,
    0.004944112, -0.00186926, -0.0028615536, -0.0026170632, -0.005843399, 0.0021855545, 0.0,
    0.002086084, 0.0005307972, 0.0018327547, -0.004427878, -0.0025766518, 0.0034581672,
    -0.0014491708, 0.00085556466, -0.002554047, -0.0019453284, -0.0022639912, -0.00036103436,
    0.003791148, 0.004043672, -0.0022869732, 0.002709258, 0.002698735, 0.0034269653, -0.0017621059,
    -0.00002467513, 0.000102421036, -0.000331619, -0.001978895, -0.0035078248, -0.0035394556,
    -0.0016228479, 0.0030506134, -0.002046677, -0.0016114251, -0.0010523415, -0.0035354833,
    0.001290334, -0.0028124393, -0.0004984985, -0.0029559685, -0.0026118862, 0.007411203,
    0.0017426726, 0.002253407, -0.0034652995, -0.002047684, 0.0011271649, 0.00124688, 0.0021789626,
    0.00082477246, 0.001734681, 0.0013201266, -0.0025741344, -0.0029088005, -0.0036688999,
    -0.0026139831, 0.0015715824, -0.0032181544, -0.0049150717, 0.0, 0.0015688714, 0.0027762412,
    0.0014147655,
];
/// Whether the kernel applies the ReLU after the bias.
const DENSE2_RELU: bool = true;
/// dense2: Dense 256 -> 256, relu (ONNX node `sequential_5_1/dense_19_1/MatMul`).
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
const DENSE3_WEIGHT_AT: usize = 539648;
static DENSE3_WEIGHT: &[u8] = weights(
    DENSE3_WEIGHT_AT,
    tiled::packed_f32_len(DENSE3_OUT_CHANNELS, DENSE3_ROW_LEN),
);
static DENSE3_BIAS: [f32; DENSE3_OUT_CHANNELS] = [0.0044873795, 0.0022754094];
/// Whether the kernel applies the ReLU after the bias.
const DENSE3_RELU: bool = false;
/// dense3: Dense 256 -> 2, tanh (ONNX node `sequential_5_1/dense_20_1/MatMul`).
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
