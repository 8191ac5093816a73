//! mlp256_l.onnx compiled to fp32 by tinylidar-compile 0.1.0: do not edit by hand.
//!
//! - Source model: `mlp256_l.onnx`, sha256 `7a1636df5df6d63d6c30069496b2934b14e25ebf723a99cf30d0858b1a91df55`
//! - Input: 1081 positions x 1 channels, channels-last (`[position][channel]`); output: 2 values
//! - Parameters: 343,298; multiply-accumulates per inference: 342,784
//! - RAM: 2,048 B of scratch (the caller's [`Scratch`]) + 4324 B input + 8 B output (f32)
//! - Flash: 1,387,528 B of constants plus code; the weight matrices (1,385,472 B, 14,336 B of them the zero padding of the kernel's packing) are in `mlp256_l_tiled.weights.bin` (sha256 `c1c4d70b080e45e1b2a09f7cecec8e47c722f35b111f6ebf75aa801f62c93543`), next to this file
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
//! | flatten1 | Flatten | 1081x1 | 1081 | 0 | 0 | 0 |
//! | dense1 | Dense relu | 1081 | 256 | 276992 | 276736 | 1107968 |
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
pub const SOURCE_MODEL: &str = "mlp256_l.onnx";
/// sha256 of the ONNX model's bytes.
pub const SOURCE_SHA256: &str = "7a1636df5df6d63d6c30069496b2934b14e25ebf723a99cf30d0858b1a91df55";
/// `"int8"` or `"fp32"`: which arithmetic [`predict`] runs (drivers report it).
pub const PRECISION: &str = "fp32";
/// Scan positions the model takes.
pub const INPUT_LEN: usize = 1081;
/// Values per scan position (1 for a plain range scan).
pub const INPUT_CHANNELS: usize = 1;
/// Values [`predict`] returns.
pub const OUTPUT_LEN: usize = 2;
/// Trainable parameters of the (float) model.
pub const PARAMS: usize = 343298;
/// Multiply-accumulates per inference.
pub const MACS: usize = 342784;
/// Bytes of weights, biases and requantization constants in flash.
pub const WEIGHT_BYTES: usize = 1373192;
/// Bytes of [`Scratch`], the only RAM the model needs besides its input and output.
pub const SCRATCH_BYTES: usize = core::mem::size_of::<Scratch>();
/// Elements of the first scratch buffer (the largest activation written there).
pub const PING_LEN: usize = 256;
/// Elements of the second scratch buffer.
pub const PONG_LEN: usize = 256;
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
pub const WEIGHTS_FILE: &str = "mlp256_l_tiled.weights.bin";
/// sha256 of [`WEIGHTS_FILE`]'s bytes.
pub const WEIGHTS_SHA256: &str = "c1c4d70b080e45e1b2a09f7cecec8e47c722f35b111f6ebf75aa801f62c93543";
/// Bytes of [`WEIGHTS_FILE`].
pub const WEIGHTS_LEN: usize = 1385472;
/// Bytes aligned to a cache line: every layer's weights start on one.
#[repr(C, align(64))]
struct CacheAligned([u8; WEIGHTS_LEN]);
/// The weight matrices of every layer, one after another (each layer's `*_WEIGHT_AT`), in
/// flash. A file of another length does not compile.
static WEIGHTS: CacheAligned = CacheAligned(
    *include_bytes!("mlp256_l_tiled.weights.bin"),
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
///flatten1: Flatten 1081x1 -> 1081 (ONNX node `sequential_3_1/dense_12_1/MatMul`) is free: channels-last data is already in flatten order.
#[allow(dead_code)]
const FLATTEN1_LEN: usize = 1081;
const DENSE1_OUT_CHANNELS: usize = 256;
/// Inputs per output row (kernel taps x input channels, or input features).
const DENSE1_ROW_LEN: usize = 1081;
/// Byte offset of the weights in [`WEIGHTS`]: `[tap][block][lane]` little-endian f32, blocks of
/// `tiled::LANES` output channels (zero past the channels).
const DENSE1_WEIGHT_AT: usize = 0;
static DENSE1_WEIGHT: &[u8] = weights(
    DENSE1_WEIGHT_AT,
    tiled::packed_f32_len(DENSE1_OUT_CHANNELS, DENSE1_ROW_LEN),
);
static DENSE1_BIAS: [f32; DENSE1_OUT_CHANNELS] = [
    -0.0017113511, -0.00029377954, -0.0016028835, -0.001475887, -0.0017240158, -0.0019632513,
    -0.0024135408, -0.001555534, -0.0011823198, 0.00017364007, -0.0021775393, 0.0, -0.0012968428,
    -0.0007577864, -0.002101519, 0.0032987404, -0.004948619, -0.00052153517, 0.00063039246,
    0.001716651, 0.00046349145, 0.0, 0.0021332284, 0.0013269694, -0.0023369603, -0.0027691594,
    -0.0014107198, -0.0020374015, 0.0022052308, -0.00007944737, -0.0014993638, 0.0026066268,
    -0.0039122673, -0.0013977237, -0.0007497559, -0.0013938318, 0.0018209972, 0.002435539,
    -0.00059312314, 0.00437985, 0.004105249, -0.0009901569, 0.003970104, 0.0034297737,
    -0.0009525987, -0.0012282394, -0.0052958936, 0.0064135497, -0.0010743862, -0.0027636325,
    -0.0015283482, 0.0034562885, -0.0020275107, -0.002214933, -0.00030769798, 0.0016996562,
    0.004737224, -0.0014714941, -0.0006260851, 0.0005965337, -0.004017523, 0.0004424549,
    -0.0015484751, 0.00082436315, -0.0011650368, -0.0016480148, 0.0043239472, -0.0021371937,
    -0.0015681103, -0.0012677602, -0.002976059, -0.00030500267, -0.0047147037, -0.0005716768,
    -0.0035659783, -0.003671562, -0.004364817, 0.0041556805, 0.0005484523, 0.0, -0.0016076097,
    -0.0016228893, -0.00221447, -0.001602585, 0.0010370415, 0.000024576964, -0.003789466,
    -0.00035022447, -0.002762399, -0.0010551149, 0.0015256222, -0.0037589318, 0.0016127856,
    0.00047819814, -0.0025140678, 0.0012367906, 0.0014798231, -0.00006591048, -0.00070007675,
    -0.0013541499, -0.0025990547, 0.0033773042, -0.002108162, -0.0027985827, -0.00091756566,
    -0.0018954112, -0.0016943134, -0.0016798242, -0.0028010542, -0.0009110833, -0.000527738,
    0.002652884, -0.0016603349, -0.0016387167, 0.0037699498, -0.0018765136, -0.008464117,
    -0.0015474797, -0.0018640696, 0.0, 0.0037298515, -0.0018425053, -0.0031732693, 0.0033950421,
    -0.0010359219, 0.0, 0.0000052366013, 0.0030357293, -0.0004657814, 0.004006572, 0.0029441505,
    0.0004984355, 0.0011771951, 0.002468067, -0.0013869406, -0.001539972, 0.0015328602,
    -0.0024113958, 0.0044160155, 0.001911931, 0.0026878342, 0.0036908365, -0.0014914577,
    0.001411157, 0.0031023286, -0.00042528415, -0.0026590917, 0.0009933632, 0.0010209129,
    0.0005206733, -0.0025530886, 0.0028816692, 0.0034803918, 0.0020912373, 0.00048421015,
    -0.0012892729, -0.0018529929, 0.0007186512, -0.0013254269, -0.0019962206, -0.0014587216,
    -0.0012551417, -0.0009989925, -0.0021955248, 0.0004990973, 0.00026340064, -0.0053280685,
    -0.0024524557, 0.0012595475, 0.0001819293, -0.0015705847, -0.0021746682, -0.00028915834,
    -0.00081800733, 0.0, -0.0034526163, -0.005186921, -0.000935925, -0.00061231566, 0.0029193452,
    0.0023323924, 0.0010923409, 0.0011579694, -0.0039100284, 0.00017212171, -0.0010802906,
    0.0011286819, -0.0015036421, -0.0008021565, 0.00078284787, 0.0031766146, -0.0014391568,
    -0.0025607364, -0.0010935434, -0.0022095027, 0.00072527543, -0.0031405522, 0.0009549465,
    -0.003542974, -0.0022777505, -0.0043264376, 0.0013173107, -0.002922049, 0.0008694987,
    -0.0012779299, -0.0008759819, -0.0010066994, -0.0005126181, 0.0033603196, -0.0032929487,
    -0.0024322653, -0.001270255, -0.00225195, 0.0, -0.0010323841, 0.0, 0.0016733386, 0.00044714747,
    -0.004461368, -0.0010621457, -0.0005446425, 0.0019233113, -0.0018732423, 0.0010190891,
    -0.0023792721, 0.0009209816, -0.00033941047, 0.0040710415, -0.0024728158, -0.00070037786,
    -0.0001759567, -0.0012863751, 0.0030786083, -0.0003927294, -0.0019181396, 0.0013080399,
    0.0021330477, -0.0010049677, 0.0, -0.0006400134, 0.00040861356, -0.0013459339, 0.004211574,
    0.001890887, -0.0031159082, -0.0023457506, -0.0020015717, -0.00036070254, 0.00036649016,
    -0.0007837316, -0.0024107543, -0.0022775598, -0.003278372, -0.0010389747, 0.0028586867,
    -0.00052019226,
];
/// Whether the kernel applies the ReLU after the bias.
const DENSE1_RELU: bool = true;
/// dense1: Dense 1081 -> 256, relu (ONNX node `sequential_3_1/dense_12_1/MatMul`).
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
const DENSE2_WEIGHT_AT: usize = 1106944;
static DENSE2_WEIGHT: &[u8] = weights(
    DENSE2_WEIGHT_AT,
    tiled::packed_f32_len(DENSE2_OUT_CHANNELS, DENSE2_ROW_LEN),
);
static DENSE2_BIAS: [f32; DENSE2_OUT_CHANNELS] = [
    0.0056124027, -0.0021914712, -0.0026855455, 0.004942052, 0.0026461657, -0.0019308528,
    0.00018817832, 0.001053267, -0.0042078174, 0.002240803, 0.00009420877, -0.00062453246, 0.0,
    -0.0007357117, -0.0024910336, 0.0, -0.003556238, 0.0044007073, -0.0031468195, 0.0009149201,
    -0.004769355, -0.0009717236, -0.000028534823, -0.0000742263, 0.004100709, -0.00042722278,
    0.000077098906, -0.0035458126, 0.0022172097, 0.003096119, -0.0027437217, -0.00055656914,
    -0.00039014523, 0.0013568335, 0.0028302695, 0.0014809291, 0.00047664763, 0.0015898031,
    -0.0012060406, -0.00050866685, -0.0027441266, 0.0011158901, -0.0013487582, -0.00094449345,
    -0.002909045, -0.0018192562, -0.001766621, 0.0016520235, -0.0012853645, -0.0027658925,
    -0.005669845, 0.0017070986, -0.002155681, 0.0017694706, -0.0025690887, -0.002435901,
    0.0012947075, 0.0031792757, -0.0012204181, 0.0015703262, -0.0013205225, -0.0057005156,
    -0.0027606767, -0.002320621, -0.00390621, -0.0015817477, 0.004691738, -0.0015055526,
    -0.0012032562, -0.0014936777, -0.00043176577, 0.0033749726, -0.0004238459, -0.00087044627,
    -0.003888254, 0.0016824958, 0.0, -0.00088492804, -0.00056900375, 0.0010444074, 0.0,
    -0.0015183883, -0.002096531, -0.0012098546, -0.0032008209, -0.0011703715, -0.000036457182,
    -0.00046309482, -0.0018257207, -0.00075366895, -0.0015655368, -0.00069467665, -0.0012176945,
    -0.001566889, -0.0039708056, 0.002828961, 0.000022740378, 0.0013096926, 0.000672556,
    0.004001936, 0.002942962, -0.002662286, -0.0026769016, -0.0017598614, 0.001063099,
    -0.0010207455, 0.0011528201, 0.002523693, 0.0016509087, 0.0009557109, -0.0017398304,
    0.00052537775, 0.0035556608, -0.0022880961, -0.002812915, -0.000894564, 0.00335314, 0.002922206,
    -0.0024142063, 0.0009204792, 0.002740447, -0.001543688, -0.0017189342, 0.00052470027,
    -0.000102228085, -0.0032737688, -0.0020123504, 0.0025057984, -0.0029370675, -0.002781542,
    -0.00077117176, 0.0005413169, -0.0020519837, -0.0030740232, 0.0012489818, -0.0016582474,
    -0.001530647, -0.0026603625, 0.0013362544, -0.0047518034, -0.0011538783, -0.002646856,
    -0.0037545734, -0.0013852735, 0.0017889349, 0.002831549, -0.0020764372, -0.0014145935,
    -0.0029535322, -0.0020162195, -0.00046402268, -0.000085072475, -0.0018954291, -0.0030974394,
    -0.0038778505, -0.0059167175, -0.0011869676, -0.0002710029, -0.0019264197, 0.0028032442,
    -0.00060803816, -0.0014225163, -0.002634263, -0.002662643, -0.0035752724, -0.0006831902,
    -0.0016083171, 0.0007171637, -0.00040548263, -0.0022742166, -0.0046336064, 0.0005773643,
    0.0011246752, -0.0040867506, -0.0017157038, 0.00023076494, 0.00005237823, 0.0004444554,
    0.0016444157, 0.0076424396, 0.0016888885, 0.0033567585, -0.0015886971, 0.0, -0.0026985966, 0.0,
    0.0045480784, -0.0024337918, -0.0022571713, 0.0019429637, -0.002325054, 0.0014110629,
    -0.000860131, -0.0026718918, -0.0023471797, -0.0048492397, -0.0004533873, 0.0037282538,
    -0.00043297664, 0.00041669767, 0.0019432489, -0.0033676175, -0.00006851329, 0.0027431506,
    -0.0035285794, 0.00085148815, -0.0045513064, -0.0054842886, -0.00032637067, -0.0027782626,
    -0.00067440886, 0.0028196368, -0.0020349284, 0.0022315732, 0.003396843, -0.000039890696,
    -0.0026686855, 0.0025263883, 0.0018213778, -0.0026622254, 0.0024610178, -0.002377355,
    -0.0027002196, -0.0039717634, 0.00040729274, -0.0039090356, -0.00002453193, 0.00009804822,
    -0.00065756124, -0.001859216, 0.00037277033, 0.0003477452, -0.0040251333, 0.000969522,
    0.002562676, 0.0014468869, 0.0027089415, -0.0011033097, 0.0013011115, -0.0002033762,
    0.0015784967, -0.0023741662, -0.0013966784, -0.0003966158, 0.0031729417, -0.001136549,
    -0.0022642072, -0.0014364821, -0.0021589876, 0.0006375997, -0.00579313, -0.0023128607,
    -0.0014759939, 0.003189345, -0.0025098152, 0.002751923,
];
/// Whether the kernel applies the ReLU after the bias.
const DENSE2_RELU: bool = true;
/// dense2: Dense 256 -> 256, relu (ONNX node `sequential_3_1/dense_13_1/MatMul`).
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
const DENSE3_WEIGHT_AT: usize = 1369088;
static DENSE3_WEIGHT: &[u8] = weights(
    DENSE3_WEIGHT_AT,
    tiled::packed_f32_len(DENSE3_OUT_CHANNELS, DENSE3_ROW_LEN),
);
static DENSE3_BIAS: [f32; DENSE3_OUT_CHANNELS] = [0.0042398325, 0.0016960434];
/// Whether the kernel applies the ReLU after the bias.
const DENSE3_RELU: bool = false;
/// dense3: Dense 256 -> 2, tanh (ONNX node `sequential_3_1/dense_14_1/MatMul`).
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
