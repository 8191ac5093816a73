//! mlp256_m.onnx compiled to int8 by tinylidar-compile 0.1.0: do not edit by hand.
//!
//! - Source model: `mlp256_m.onnx`, sha256 `1cd0ba65a8323d719ba0b0bbb767ac657b614805e9867b0395832e06aacc57cb`
//! - Input: 541 positions x 1 channels, channels-last (`[position][channel]`); output: 2 values
//! - Parameters: 205,058; multiply-accumulates per inference: 204,544
//! - RAM: 797 B of scratch (the caller's [`Scratch`]) + 2164 B input + 8 B output (f32), + a 0 B row buffer on the stack
//! - Flash: 211,480 B of constants plus code; the weight matrices (205,312 B, 768 B of them the zero padding of the kernel's packing) are in `mlp256_m_int8_tiled.weights.bin` (sha256 `ab4dfbc10c0cfb048b4597bf770b29d3da361b2de905b39704d81d9cc84d2af8`), next to this file
//! - Input `scan` quantized `q = clamp(round(x / 3.9215688e-2) - 128, -128, 127)` (round half away from zero); output `controls`
//! - Calibration: min/max + bias correction over 400 scans (bundled recorded scans); the output is int8 at scale 1.0640833e-2, zero point -59, then tanh in f32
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
//! | dense1 | Dense relu | 541 | 256 | 138752 | 138496 | 141568 | 5.5674136e-2 | -128 | 0..541 | 541..797 | no |
//! | dense2 | Dense relu | 256 | 256 | 65792 | 65536 | 68608 | 3.853608e-2 | -128 | 541..797 | 0..256 | no |
//! | dense3 | Dense tanh | 256 | 2 | 514 | 512 | 536 | 1.0640833e-2 | -59 | 0..256 | 795..797 | no |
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
pub const PRECISION: &str = "int8";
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
pub const WEIGHT_BYTES: usize = 210712;
/// Bytes of [`Scratch`], the only RAM the model needs besides its input and output.
pub const SCRATCH_BYTES: usize = core::mem::size_of::<Scratch>();
/// Bytes of the activation arena ([`Scratch`]).
pub const ARENA_BYTES: usize = 797;
/// The input quantization: `q = round(x / INPUT_QUANT_SCALE) + INPUT_ZERO_POINT`.
pub const INPUT_QUANT_SCALE: f32 = 0.039215688;
pub const INPUT_ZERO_POINT: i32 = -128;
/// The int8 output's real value is `OUTPUT_QUANT_SCALE * (q - OUTPUT_ZERO_POINT)` (before tanh).
pub const OUTPUT_QUANT_SCALE: f32 = 0.010640833;
pub const OUTPUT_ZERO_POINT: i32 = -59;
/// Where the quantized input and the int8 outputs live in the arena.
const INPUT_AT: usize = 0;
const OUTPUT_AT: usize = 795;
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
    -20500, -20287, -20070, -19851, -19629, -19404, -19176, -18945, -18712, -18475, -18236, -17994,
    -17749, -17501, -17251, -16997, -16741, -16482, -16220, -15956, -15688, -15418, -15145, -14870,
    -14592, -14311, -14027, -13741, -13453, -13161, -12868, -12572, -12273, -11972, -11669, -11363,
    -11055, -10745, -10433, -10119, -9802, -9484, -9163, -8841, -8517, -8191, -7863, -7534, -7203,
    -6870, -6536, -6200, -5864, -5525, -5186, -4846, -4504, -4161, -3818, -3474, -3128, -2783,
    -2436, -2089, -1742, -1394, -1046, -697, -349, 0, 349, 697, 1046, 1394, 1742, 2089, 2436, 2783,
    3128, 3474, 3818, 4161, 4504, 4846, 5186, 5525, 5864, 6200, 6536, 6870, 7203, 7534, 7863, 8191,
    8517, 8841, 9163, 9484, 9802, 10119, 10433, 10745, 11055, 11363, 11669, 11972, 12273, 12572,
    12868, 13161, 13453, 13741, 14027, 14311, 14592, 14870, 15145, 15418, 15688, 15956, 16220,
    16482, 16741, 16997, 17251, 17501, 17749, 17994, 18236, 18475, 18712, 18945, 19176, 19404,
    19629, 19851, 20070, 20287, 20500, 20711, 20919, 21124, 21327, 21526, 21723, 21917, 22108,
    22297, 22483, 22666, 22846, 23024, 23199, 23372, 23542, 23709, 23874, 24037, 24196, 24354,
    24509, 24661, 24811, 24958, 25104, 25246, 25387, 25525, 25661, 25795, 25926, 26056, 26183,
    26308, 26431, 26551, 26670, 26787, 26901, 27014, 27125, 27234, 27340, 27445, 27549, 27650,
    27749, 27847, 27943, 28037, 28130, 28221, 28310, 28398, 28484, 28568, 28651, 28732, 28812,
    28890, 28967, 29043, 29117, 29189, 29261, 29331, 29399, 29467, 29533, 29598, 29661, 29723,
    29785, 29845, 29903, 29961, 30018, 30073, 30128, 30181, 30233, 30285, 30335, 30384, 30433,
    30480, 30527, 30572, 30617, 30661, 30704, 30746, 30787, 30828, 30867, 30906, 30944, 30982,
    31018, 31054, 31089, 31124, 31157, 31190, 31223, 31255, 31286, 31316, 31346, 31375, 31404,
    31432, 31460, 31487, 31513, 31539,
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
pub const WEIGHTS_FILE: &str = "mlp256_m_int8_tiled.weights.bin";
/// sha256 of [`WEIGHTS_FILE`]'s bytes.
pub const WEIGHTS_SHA256: &str = "ab4dfbc10c0cfb048b4597bf770b29d3da361b2de905b39704d81d9cc84d2af8";
/// Bytes of [`WEIGHTS_FILE`].
pub const WEIGHTS_LEN: usize = 205312;
/// Bytes aligned to a cache line: every layer's weights start on one.
#[repr(C, align(64))]
struct CacheAligned([u8; WEIGHTS_LEN]);
/// The weight matrices of every layer, one after another (each layer's `*_WEIGHT_AT`), in
/// flash. A file of another length does not compile.
static WEIGHTS: CacheAligned = CacheAligned(
    *include_bytes!("mlp256_m_int8_tiled.weights.bin"),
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
    dense1(arena);
    dense2(arena);
    dense3(arena);
    let mut raw = [0i8; OUTPUT_LEN];
    for (q, &stored) in raw.iter_mut().zip(&arena[OUTPUT_AT..OUTPUT_AT + OUTPUT_LEN]) {
        *q = from_offset_binary(stored);
    }
    raw
}
const DENSE1_IN_FEATURES: usize = 541;
const DENSE1_READ_AT: usize = 0;
const DENSE1_WRITE_AT: usize = 541;
const DENSE1_OUT_CHANNELS: usize = 256;
const DENSE1_ROW_LEN: usize = 541;
/// Blocks of `tiled::LANES` output channels (the last one zero-padded).
const DENSE1_BLOCKS: usize = DENSE1_OUT_CHANNELS.div_ceil(tiled::LANES);
/// Byte offset of the weights in [`WEIGHTS`]: int8, symmetric per output channel, packed
/// `[group][block][lane][tiled::GROUP]` (zero past the row and the channels).
const DENSE1_WEIGHT_AT: usize = 0;
static DENSE1_WEIGHT: &[u8] = weights(
    DENSE1_WEIGHT_AT,
    tiled::packed_len(DENSE1_OUT_CHANNELS, DENSE1_ROW_LEN),
);
/// int32 biases at scale s_in * s_w[c], the input zero point folded in, minus
/// `128 * sum(w[c])` (the inputs' offset).
const DENSE1_BIAS: [i32; DENSE1_OUT_CHANNELS] = [
    -70, 102, 206, -326, -516, 506, -494, -106, -227, -905, -746, -292, -100, -43, 358, 273, 351,
    1186, 102, 431, -146, -417, 756, -684, -288, 1573, 928, 109, 582, -560, 200, 129, -917, -196,
    -474, -410, -512, 478, 219, -554, -387, 530, 166, 310, -856, 216, 443, 291, 1005, 304, -796,
    710, 571, -27, 15, 313, -217, -906, 564, 441, -622, 748, -75, -59, -443, -103, -353, 319, -150,
    54, 157, -1100, -377, -957, 321, -1, 948, 542, 174, -100, 295, -583, 1129, 305, 482, -566, -253,
    603, -1006, 1020, -218, -360, -233, 180, -335, 404, 295, -678, 711, -113, 401, 614, 418, 156,
    -12, 535, 583, 265, 99, -53, 321, -368, 486, 231, -123, -837, -345, -10, 161, -131, -117, -29,
    924, 361, -343, 444, 1247, -337, -254, 51, -392, -671, -106, -41, 499, 469, -501, 754, -290,
    -209, 724, 283, -506, 368, -349, -330, 284, 582, 160, -338, -29, -677, -351, -643, -640, 146,
    305, 294, -83, 364, -120, -347, -225, -216, -519, 349, -423, -244, 124, 187, -196, -146, 642,
    -697, 634, 397, -110, 804, -90, 328, -268, -74, 142, -38, 762, 183, 246, -72, 228, -824, -393,
    383, -887, -169, -1220, -321, 212, -1199, 287, -435, 131, 224, -477, 260, 36, 1188, -515, -868,
    -193, -241, -515, -859, -775, 219, -21, -99, 114, -783, 139, -184, 39, 654, -374, -368, 44,
    -1291, 52, -675, 356, 126, 520, 168, -744, -191, 783, 575, -70, -53, 348, 1217, -118, 495, 130,
    -487, -446, -354, 41, 168, -568, 237, -531, 501, -85, -169, 325, -985,
];
/// Requantization multipliers (Q31) and shifts per output channel: s_in s_w[c] / s_out.
const DENSE1_MULTIPLIER: [i32; DENSE1_OUT_CHANNELS] = [
    1096923232, 1081858674, 1083482374, 1103212918, 1109575725, 1126161200, 1078162724,
    1095511138, 1085444177, 1105906373, 1075379740, 1115767137, 2126170367, 1093609382,
    1086281497, 1092221722, 1081455206, 2133069449, 2124503300, 1077942643, 1106620354,
    1094061086, 2111418306, 1118160087, 1126708745, 2138562568, 1087476124, 1076897953,
    2136927778, 2114584202, 2121789108, 2111455813, 1098557571, 1132061664, 2139190626,
    1100775339, 1082261691, 2124943463, 1088259979, 2120042699, 2134197537, 1090627955,
    1129213945, 1086700383, 1079672101, 1092730317, 2132755690, 2118220375, 2144206615,
    2141694924, 1083379050, 1081636518, 1109109595, 1084208166, 1093328352, 1098636281,
    2145477698, 1095203059, 1076100664, 1113796138, 2113783036, 2129767591, 1111303922,
    2144274416, 1091125731, 1075039925, 1074999984, 1078623805, 1074176458, 1090328622,
    2120389637, 1096557991, 2132563288, 1095140668, 1079231487, 1093763737, 1079921846,
    1078228451, 1086499505, 2107268038, 1075473597, 1086545577, 2108049910, 2123364212,
    1083436122, 2138996600, 1081190675, 2112144278, 2114383505, 1086182140, 1079062797,
    2123265576, 1077774133, 1116554779, 2136458402, 1088057208, 2127214246, 1077762592,
    2123282526, 1091733323, 1104546933, 1107055469, 2146341075, 1116544411, 1087465846,
    1089152749, 1076200742, 1115055681, 2133597249, 1078095375, 2142638724, 1090716853,
    2146051660, 1078066072, 1078304367, 2118521331, 1084877698, 1085737379, 1080174836,
    1082023938, 1084826848, 1122015711, 1082858824, 1089253278, 1089267613, 1155300984,
    1077542330, 1082357081, 1083728422, 2118067463, 1077445317, 2117987941, 1079902281,
    1091843318, 2142756293, 1123607675, 1089575692, 2123426603, 2129572844, 2146012530,
    1082828621, 1111894744, 1124175325, 1092933539, 1098977989, 2138599894, 1093614792,
    1083529078, 1086948956, 2130340651, 1097716103, 1090943517, 1100532807, 1082018168,
    1090059944, 2135553190, 1087264968, 2143809007, 2143449087, 1084486672, 1091270619,
    1092681090, 2143417891, 1143441813, 1104998818, 2145649183, 1084126030, 1127594482,
    1107500771, 1083689834, 1124211480, 1091712946, 1075213304, 2144526505, 2104479193,
    1084928819, 1078580889, 2138776789, 2104350624, 1086714989, 1083130027, 1149091811,
    2128178422, 1088239242, 2140275437, 2145826619, 2137254519, 2132306511, 1083883228,
    2140460086, 1142448064, 2122892672, 1152924985, 1079756582, 1089268875, 2144808527,
    1147562959, 1082279363, 1077561354, 1097019974, 1123557275, 1093551048, 1081423018,
    1112379086, 1078236295, 1084445289, 2110898801, 1094104724, 1095197199, 1089263556,
    1085365917, 1087368112, 1077980240, 1107476879, 1076701854, 2139753408, 2138946651,
    1074671529, 1076399185, 1092641239, 2145808046, 1084506598, 2125594783, 2143716863,
    2122916475, 1112921041, 1076764966, 2124580116, 1138661323, 2115625736, 2114261067,
    1084957851, 1074832646, 2140947493, 1088958543, 1077974199, 1122324330, 1074326305,
    1090105385, 1074823540, 1092989619, 1081744801, 1089413132, 1099989680, 2138357723,
    1082728723, 1085005005, 1076756130, 1086708497, 1115301548, 2104751117, 2108367635,
    1083595977, 1091049906, 1094454998, 1078624797,
];
const DENSE1_SHIFT: [i32; DENSE1_OUT_CHANNELS] = [
    -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -11, -10, -10, -10, -10, -11, -11,
    -10, -10, -10, -11, -10, -10, -11, -10, -10, -11, -11, -11, -11, -10, -10, -11, -10, -10, -11,
    -10, -11, -11, -10, -10, -10, -10, -10, -11, -11, -11, -11, -10, -10, -10, -10, -10, -10, -11,
    -10, -10, -10, -11, -11, -10, -11, -10, -10, -10, -10, -10, -10, -11, -10, -11, -10, -10, -10,
    -10, -10, -10, -11, -10, -10, -11, -11, -10, -11, -10, -11, -11, -10, -10, -11, -10, -10, -11,
    -10, -11, -10, -11, -10, -10, -10, -11, -10, -10, -10, -10, -10, -11, -10, -11, -10, -11, -10,
    -10, -11, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -11, -10, -11, -10,
    -10, -11, -10, -10, -11, -11, -11, -10, -10, -10, -10, -10, -11, -10, -10, -10, -11, -10, -10,
    -10, -10, -10, -11, -10, -11, -11, -10, -10, -10, -11, -10, -10, -11, -10, -10, -10, -10, -10,
    -10, -10, -11, -11, -10, -10, -11, -11, -10, -10, -10, -11, -10, -11, -11, -11, -11, -10, -11,
    -10, -11, -10, -10, -10, -11, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -11, -10, -10,
    -10, -10, -10, -10, -10, -10, -11, -11, -10, -10, -10, -11, -10, -11, -11, -11, -10, -10, -11,
    -10, -11, -11, -10, -10, -11, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -11, -10, -10,
    -10, -10, -10, -11, -11, -10, -10, -10, -10,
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
/// dense1: Dense 541 -> 256, relu (ONNX node `sequential_4_1/dense_15_1/MatMul`). Reads arena 0..541, writes 541..797.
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
const DENSE2_IN_FEATURES: usize = 256;
const DENSE2_READ_AT: usize = 541;
const DENSE2_WRITE_AT: usize = 0;
const DENSE2_OUT_CHANNELS: usize = 256;
const DENSE2_ROW_LEN: usize = 256;
/// Blocks of `tiled::LANES` output channels (the last one zero-padded).
const DENSE2_BLOCKS: usize = DENSE2_OUT_CHANNELS.div_ceil(tiled::LANES);
/// Byte offset of the weights in [`WEIGHTS`]: int8, symmetric per output channel, packed
/// `[group][block][lane][tiled::GROUP]` (zero past the row and the channels).
const DENSE2_WEIGHT_AT: usize = 139264;
static DENSE2_WEIGHT: &[u8] = weights(
    DENSE2_WEIGHT_AT,
    tiled::packed_len(DENSE2_OUT_CHANNELS, DENSE2_ROW_LEN),
);
/// int32 biases at scale s_in * s_w[c], the input zero point folded in, minus
/// `128 * sum(w[c])` (the inputs' offset).
const DENSE2_BIAS: [i32; DENSE2_OUT_CHANNELS] = [
    287, 32, -26, -30, -374, -189, 186, -50, 38, -17, 158, 255, 105, 64, -58, -6, 47, 105, -126,
    -49, -360, -383, 233, 14, 231, -373, -91, -253, 21, 291, 189, -113, -175, 23, 141, 26, 126, 78,
    -272, -210, -62, 82, -450, -183, -246, -243, 304, 143, 239, -105, 189, 136, -348, 33, 97, 205,
    -8, -142, -14, -13, -148, 70, -277, -145, -241, -593, -124, -334, 206, 360, 160, -63, -40, 134,
    -118, -329, 88, 152, -85, 67, 417, 409, -178, 79, -42, 176, 481, -50, -238, 272, -58, 224, -194,
    -204, -264, 174, 13, -85, 141, -167, 47, -60, -134, 392, -123, 4, 121, 2, 62, -313, -12, 200,
    197, -105, -99, -109, -191, -115, -364, -354, 155, 167, 38, -178, -212, 140, -190, 191, -178,
    89, -205, 244, 124, -62, 541, -241, 27, 148, -225, -209, -1, 138, 161, -88, -142, 105, -4, 5,
    107, -396, -433, -241, -145, 193, -162, -366, -20, -247, -91, 271, -17, -141, 187, 75, 108, 15,
    -530, -73, 134, -131, 83, 295, -334, -105, 119, 268, 192, -25, 211, -242, -331, -15, 88, -240,
    -227, -237, -280, 226, 19, 74, -100, -32, 49, 138, -213, 140, 276, 81, -66, -282, 161, 425,
    -229, -54, 226, -104, 324, -368, -11, -190, -58, 261, -159, 125, -102, 298, -134, 32, -169, -33,
    -167, -60, -75, -106, -64, -64, -49, -306, -61, -220, 1, -198, -181, -60, 232, 139, 106, 162,
    -205, 197, -275, -143, 168, 182, -206, -229, 94, 225, 189, -275, 37, -208, -183, -132, 46, -247,
];
/// Requantization multipliers (Q31) and shifts per output channel: s_in s_w[c] / s_out.
const DENSE2_MULTIPLIER: [i32; DENSE2_OUT_CHANNELS] = [
    1353258783, 1456486671, 1409449762, 1385521098, 1371182928, 1383520301, 1406313802,
    1364400245, 1374264798, 1388674719, 1492731626, 1374029481, 1352852872, 1374434005,
    1428689003, 1346825330, 1357488113, 1407871704, 1446855678, 1431473328, 1337800892,
    1384722129, 1495176059, 1368097915, 1424276412, 1367762276, 1362303564, 1410686079,
    1433881516, 1381949547, 1510360353, 1447401854, 1345381158, 1349780064, 1371292127,
    1410168012, 1469638823, 1404463904, 1478080840, 1425966813, 1382063091, 1386986168,
    1332519615, 1359337919, 1350346675, 1403031566, 1344432399, 1402671979, 1383813130,
    1368496614, 1351706522, 1378533332, 1471581739, 1450333010, 1390988502, 1363877739,
    1416182424, 1395059074, 1363689947, 1408718753, 1449543010, 1396675689, 1385472278,
    1394118637, 1338226682, 1378046517, 1485481451, 1391206066, 1381118493, 1418469671,
    1564547022, 1482642481, 1393847075, 1446679906, 1406694008, 1372390767, 1349313221,
    1390620871, 1454672000, 1348586927, 1368614503, 1529458866, 1413262179, 1394613035,
    1406250188, 1456420190, 1445844969, 1410015264, 1376321443, 1456352323, 1397134304,
    1330297740, 1513227433, 1395929609, 1366824983, 1347651761, 1434286039, 1381272166,
    1438969268, 1424260971, 1398630718, 1362924080, 1385910088, 1341535640, 1409727520,
    1380417072, 1370043050, 1397614554, 1370709890, 1414898674, 1525437854, 1417584711,
    1355384312, 1405480437, 1403636734, 1429670955, 1425945916, 1362090345, 1432353479,
    1397798000, 1361399372, 1384129814, 1414040436, 1478526140, 1432226343, 1451076039,
    1379535349, 1391581095, 1405109015, 1393967553, 1375005053, 1365120528, 1481758816,
    1369704082, 1383104219, 1378898375, 1389646408, 1389274431, 1388711057, 1409684340,
    1380846653, 1382005209, 1414208441, 1407303337, 1527306892, 1402058675, 1356962926,
    1383508373, 1341752649, 1402379890, 1405103097, 1405012761, 1382839314, 1354664399,
    1353540701, 1374517683, 1401430854, 1354067831, 1391913313, 1393996124, 1391506015,
    1398089350, 1401975551, 1425211948, 1476494275, 1370781548, 1365373413, 1354209113,
    1454282825, 1355617688, 1358058792, 1380638428, 1364734312, 1350419905, 1369758173,
    1485058620, 1387065315, 1424129212, 1388014998, 1429301845, 1369605979, 1369066830,
    1423467087, 1367933794, 1379186118, 1376881674, 1415634861, 1423381374, 1377767742,
    1363163835, 1377768482, 1403297488, 1446124761, 1373995177, 1395740893, 1385862932,
    1399278233, 1351584009, 1385905835, 1381398655, 1390776855, 1428794133, 1396429554,
    1383341941, 1427062586, 1396724325, 1382995946, 1393849016, 1384297541, 1374790633,
    1365087519, 1459726004, 1391161222, 1358939498, 1377785033, 1407840544, 1346869805,
    1403854853, 1400286630, 1430623412, 1469260929, 1439740868, 1353353927, 1393540191,
    1390693269, 1348896584, 1358691883, 1453748854, 1393077971, 1389743864, 1368250571,
    1378741188, 1377092766, 1368521394, 1439508325, 1376268369, 1422931729, 1381335965,
    1390296697, 1384893740, 1408400775, 1396462101, 1431345175, 1376978297, 1365883344,
    1440665401, 1362240781, 1423807534, 1380387854, 1407364454, 1426995274, 1439179251,
    1352690046, 1399967727, 1376170082, 1408544092,
];
const DENSE2_SHIFT: [i32; DENSE2_OUT_CHANNELS] = [
    -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9,
    -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9,
    -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9,
    -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9,
    -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9,
    -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9,
    -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9,
    -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9,
    -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9,
    -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9,
    -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9, -9,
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
/// dense2: Dense 256 -> 256, relu (ONNX node `sequential_4_1/dense_16_1/MatMul`). Reads arena 541..797, writes 0..256.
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
const DENSE3_IN_FEATURES: usize = 256;
const DENSE3_READ_AT: usize = 0;
const DENSE3_WRITE_AT: usize = 795;
const DENSE3_OUT_CHANNELS: usize = 2;
const DENSE3_ROW_LEN: usize = 256;
/// Output channels of the narrower last block.
const DENSE3_LAST_LANES: usize = 2;
/// Byte offset of the weights in [`WEIGHTS`]: offset-binary (`w + VALUE_OFFSET`), symmetric per
/// output channel, in blocks of [`CHANNEL_BLOCK`] output channels, `[row][lane]` inside a block.
const DENSE3_WEIGHT_AT: usize = 204800;
static DENSE3_WEIGHT: &[u8] = weights(
    DENSE3_WEIGHT_AT,
    DENSE3_OUT_CHANNELS * DENSE3_ROW_LEN,
);
/// int32 biases at scale s_in * s_w[c], the input zero point folded in, minus
/// `VALUE_OFFSET * sum(w[c])` (the weights' offset).
static DENSE3_BIAS: [i32; DENSE3_OUT_CHANNELS] = [185, 81];
/// Requantization multipliers (Q31) and shifts per output channel: s_in s_w[c] / s_out.
const DENSE3_MULTIPLIER: [i32; DENSE3_OUT_CHANNELS] = [1186266159, 1228209486];
const DENSE3_SHIFT: [i32; DENSE3_OUT_CHANNELS] = [-7, -7];
/// The same, in pieces for 32-bit arithmetic (every channel saturates int8 at
/// [`SPLIT_ACC_MAX`], which the compiler checked).
static DENSE3_SPLIT_MULTIPLIER: [SplitMultiplier; DENSE3_OUT_CHANNELS] = split_multipliers(
    &DENSE3_MULTIPLIER,
    &DENSE3_SHIFT,
);
const DENSE3_OUTPUT_ZERO_POINT: i32 = -59;
/// Output clamp: int8's range.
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
/// dense3: Dense 256 -> 2, tanh (ONNX node `sequential_4_1/dense_17_1/MatMul`). Reads arena 0..256, writes 795..797.
fn dense3(arena: &mut [u8; ARENA_BYTES]) {
    let (window, outputs) = regions(
        arena,
        DENSE3_READ_AT,
        DENSE3_IN_FEATURES,
        DENSE3_WRITE_AT,
        DENSE3_OUT_CHANNELS,
    );
    let input_offset = VALUE_OFFSET * kernels::sum_u8(window);
    let mut last_sums = [0i32; DENSE3_LAST_LANES];
    kernels::dot_block(window, DENSE3_WEIGHT, &mut last_sums);
    for (((y, sum), bias), split) in outputs
        .iter_mut()
        .zip(&last_sums)
        .zip(DENSE3_BIAS.iter())
        .zip(DENSE3_SPLIT_MULTIPLIER.iter())
    {
        let acc = bias + sum - input_offset;
        *y = to_offset_binary(
            requantize_split(
                acc,
                split,
                DENSE3_OUTPUT_ZERO_POINT,
                DENSE3_CLAMP_MIN,
                DENSE3_CLAMP_MAX,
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
