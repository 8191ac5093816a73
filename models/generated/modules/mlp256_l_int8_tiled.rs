//! mlp256_l.onnx compiled to int8 by tinylidar-compile 0.1.0: do not edit by hand.
//!
//! - Source model: `mlp256_l.onnx`, sha256 `7a1636df5df6d63d6c30069496b2934b14e25ebf723a99cf30d0858b1a91df55`
//! - Input: 1081 positions x 1 channels, channels-last (`[position][channel]`); output: 2 values
//! - Parameters: 343,298; multiply-accumulates per inference: 342,784
//! - RAM: 1,337 B of scratch (the caller's [`Scratch`]) + 4324 B input + 8 B output (f32), + a 0 B row buffer on the stack
//! - Flash: 349,720 B of constants plus code; the weight matrices (343,552 B, 768 B of them the zero padding of the kernel's packing) are in `mlp256_l_int8_tiled.weights.bin` (sha256 `90a78b89a1861614b2a2b9faae9b928286b6df1b6244e2dfb6d44ad0fb083ef6`), next to this file
//! - Input `scan` quantized `q = clamp(round(x / 3.9215688e-2) - 128, -128, 127)` (round half away from zero); output `controls`
//! - Calibration: min/max + bias correction over 400 scans (bundled recorded scans); the output is int8 at scale 9.215428e-3, zero point -76, then tanh in f32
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
//! | dense1 | Dense relu | 1081 | 256 | 276992 | 276736 | 279808 | 6.0574368e-2 | -128 | 0..1081 | 1081..1337 | no |
//! | dense2 | Dense relu | 256 | 256 | 65792 | 65536 | 68608 | 3.8517598e-2 | -128 | 1081..1337 | 0..256 | no |
//! | dense3 | Dense tanh | 256 | 2 | 514 | 512 | 536 | 9.215428e-3 | -76 | 0..256 | 1335..1337 | no |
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
pub const PRECISION: &str = "int8";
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
pub const WEIGHT_BYTES: usize = 348952;
/// Bytes of [`Scratch`], the only RAM the model needs besides its input and output.
pub const SCRATCH_BYTES: usize = core::mem::size_of::<Scratch>();
/// Bytes of the activation arena ([`Scratch`]).
pub const ARENA_BYTES: usize = 1337;
/// The input quantization: `q = round(x / INPUT_QUANT_SCALE) + INPUT_ZERO_POINT`.
pub const INPUT_QUANT_SCALE: f32 = 0.039215688;
pub const INPUT_ZERO_POINT: i32 = -128;
/// The int8 output's real value is `OUTPUT_QUANT_SCALE * (q - OUTPUT_ZERO_POINT)` (before tanh).
pub const OUTPUT_QUANT_SCALE: f32 = 0.009215428;
pub const OUTPUT_ZERO_POINT: i32 = -76;
/// Where the quantized input and the int8 outputs live in the arena.
const INPUT_AT: usize = 0;
const OUTPUT_AT: usize = 1335;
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
    -14601, -14358, -14113, -13866, -13617, -13367, -13114, -12859, -12603, -12345, -12085, -11823,
    -11560, -11294, -11027, -10759, -10489, -10217, -9943, -9669, -9392, -9114, -8835, -8554, -8272,
    -7989, -7704, -7418, -7131, -6843, -6554, -6263, -5972, -5679, -5386, -5092, -4797, -4501,
    -4204, -3907, -3609, -3310, -3011, -2711, -2411, -2111, -1810, -1509, -1207, -906, -604, -302,
    0, 302, 604, 906, 1207, 1509, 1810, 2111, 2411, 2711, 3011, 3310, 3609, 3907, 4204, 4501, 4797,
    5092, 5386, 5679, 5972, 6263, 6554, 6843, 7131, 7418, 7704, 7989, 8272, 8554, 8835, 9114, 9392,
    9669, 9943, 10217, 10489, 10759, 11027, 11294, 11560, 11823, 12085, 12345, 12603, 12859, 13114,
    13367, 13617, 13866, 14113, 14358, 14601, 14842, 15081, 15318, 15553, 15786, 16017, 16246,
    16472, 16697, 16919, 17140, 17358, 17574, 17788, 18000, 18210, 18418, 18623, 18826, 19028,
    19227, 19424, 19618, 19811, 20002, 20190, 20376, 20560, 20742, 20922, 21100, 21276, 21449,
    21621, 21790, 21958, 22123, 22286, 22448, 22607, 22764, 22919, 23073, 23224, 23373, 23520,
    23666, 23809, 23951, 24091, 24228, 24364, 24498, 24631, 24761, 24890, 25017, 25142, 25265,
    25387, 25506, 25625, 25741, 25856, 25969, 26080, 26190, 26298, 26405, 26510, 26614, 26716,
    26816, 26915, 27013, 27109, 27203, 27296, 27388, 27478, 27567, 27655, 27741, 27826, 27909,
    27992, 28073, 28152, 28231, 28308, 28384, 28459, 28532, 28605, 28676, 28746, 28815, 28883,
    28950, 29016, 29080, 29144, 29206, 29268, 29329, 29388, 29447, 29504, 29561, 29617, 29671,
    29725, 29778, 29831, 29882, 29932, 29982, 30031, 30078, 30126, 30172, 30217, 30262, 30306,
    30350, 30392, 30434, 30475, 30515, 30555, 30594, 30633, 30670, 30707, 30744, 30780, 30815,
    30850, 30884, 30917, 30950, 30982, 31014, 31045, 31076, 31106, 31135, 31164, 31193, 31221,
    31249,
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
pub const WEIGHTS_FILE: &str = "mlp256_l_int8_tiled.weights.bin";
/// sha256 of [`WEIGHTS_FILE`]'s bytes.
pub const WEIGHTS_SHA256: &str = "90a78b89a1861614b2a2b9faae9b928286b6df1b6244e2dfb6d44ad0fb083ef6";
/// Bytes of [`WEIGHTS_FILE`].
pub const WEIGHTS_LEN: usize = 343552;
/// Bytes aligned to a cache line: every layer's weights start on one.
#[repr(C, align(64))]
struct CacheAligned([u8; WEIGHTS_LEN]);
/// The weight matrices of every layer, one after another (each layer's `*_WEIGHT_AT`), in
/// flash. A file of another length does not compile.
static WEIGHTS: CacheAligned = CacheAligned(
    *include_bytes!("mlp256_l_int8_tiled.weights.bin"),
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
const DENSE1_IN_FEATURES: usize = 1081;
const DENSE1_READ_AT: usize = 0;
const DENSE1_WRITE_AT: usize = 1081;
const DENSE1_OUT_CHANNELS: usize = 256;
const DENSE1_ROW_LEN: usize = 1081;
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
    1636, -32, 71, 503, 144, 830, 754, 49, 1665, -285, 348, 804, -67, 434, -448, 960, -731, -758,
    580, -257, -866, 703, -1012, 461, -211, 920, 1095, 836, -48, 558, -499, 660, 1446, -340, 396,
    -146, -262, -1338, -684, 150, 912, -1486, 33, 1794, 847, -61, 162, -95, 320, -502, -221, -1621,
    -949, -41, -180, -1544, -349, -1425, -412, -685, -136, -921, -862, 661, -867, -869, 423, -245,
    -317, -638, 985, 1024, 367, 1384, 620, 643, -741, 823, -1, 584, 1496, -1120, 119, -51, 1366,
    -590, 1054, -232, 690, -556, -692, 227, -973, -1532, -1455, 454, -79, 460, 300, -202, 347, -604,
    -536, 556, -373, 1370, -50, -88, -2239, -1036, -613, 547, 791, -646, -459, 491, -933, -152,
    -236, 984, -338, -1327, 888, 809, -121, -566, -957, -443, 727, -360, 1911, 739, -810, 350, 1395,
    -260, -571, -713, -233, -1603, 364, 1025, 442, 340, 648, -382, 188, 826, -1259, 464, -1323,
    1483, 878, 227, -422, -1452, 778, -924, 828, -212, 379, 290, 26, 822, -428, -1797, -484, -1098,
    311, 558, 302, 11, -239, -55, 894, 1648, -167, 780, -488, -9, 621, 1365, 237, -533, 31, 919,
    -545, -1114, 1201, 571, 1533, 277, 66, -966, -922, 332, -342, -791, -1276, -891, 1034, -134, 69,
    -609, -709, -406, 258, -1050, 102, 79, -506, 665, 684, -292, 470, -747, 37, 1100, 2065, -816,
    -570, 131, -227, -898, -395, -1623, -209, -970, 903, 1145, 738, 1013, 186, 669, -914, -850,
    -351, -826, 289, 1366, -53, -117, 1701, 372, -1105, -575, -1067, 873, 14, 896, -647, 1045, -491,
    340, -54, -211,
];
/// Requantization multipliers (Q31) and shifts per output channel: s_in s_w[c] / s_out.
const DENSE1_MULTIPLIER: [i32; DENSE1_OUT_CHANNELS] = [
    1540367428, 1507388736, 1532984156, 1592136183, 1572388843, 1569512865, 1531109542,
    1520951722, 1545744825, 1552449583, 1548586993, 1497821756, 1531632929, 1525519343,
    1532770028, 1544158919, 1565825621, 1568363833, 1695884173, 1559562046, 1531999532,
    1500366598, 1537628513, 1595189330, 1564835362, 1541927977, 1532048092, 1546844137,
    1543879492, 1608247988, 1549502837, 1526408505, 1572195929, 1530354128, 1736154819,
    1529275533, 1537607962, 1594195756, 1558003818, 1526579210, 1653608647, 1541419838,
    1551444077, 1575904552, 1538154883, 1525869704, 1580451789, 1555417377, 1547282171,
    1574316326, 1560239400, 1554782285, 1546276996, 1552940487, 1556283170, 1527747633,
    1570678305, 1583446597, 1529772071, 1553322337, 1571557025, 1573405619, 1548527660,
    1648268541, 1667266930, 1633448299, 1548960888, 1516632203, 1560406128, 1553165056,
    1510799536, 1511633011, 1620090657, 1544271121, 1528763415, 1541312774, 1549541619,
    1545319055, 1653190998, 1501853395, 1548747257, 1577736407, 1600596558, 1536392636,
    1531781592, 1542587763, 1551931665, 1529222995, 1559493598, 1568444380, 1633385320,
    1577719503, 1577596528, 1511029409, 1547442436, 1551545671, 1561976787, 1542315960,
    1564938780, 1508340379, 1532639264, 1537014635, 1549066461, 1560579154, 1547558781,
    1524952865, 1538305204, 1570236956, 1527581071, 1542713721, 1553266816, 1523971390,
    1591099021, 1536385178, 1562753747, 1556199309, 1616568981, 1572494084, 1529438117,
    1498110464, 1579272096, 1535732519, 1550044621, 1558188445, 1543520347, 1500285057,
    1559794405, 1590115557, 1540497032, 1527929277, 1546185843, 1510222948, 1707154564,
    1546478528, 1574890262, 1537372288, 1563392153, 1796659232, 1594659313, 1528773525,
    1559295546, 1755781007, 1529462812, 1526163053, 1562617845, 1547027936, 1536976516,
    1542798576, 1561433180, 1509188438, 1576037139, 1612530879, 1541897979, 1532348567,
    1549188938, 1523281772, 1544805778, 1546378425, 1531660772, 1575552700, 1555170931,
    1597141341, 1534313341, 1563462424, 1518018732, 1532216643, 1661386366, 1636293616,
    1556131524, 1524513174, 1583732985, 1547574691, 1532550763, 1564905965, 1496372580,
    1569342657, 1530431857, 1616134593, 1579080508, 1555335007, 1536583727, 1580753756,
    1575709981, 1536626818, 1538538059, 1544750257, 1537855402, 1554530536, 1518932090,
    1523858360, 1556664855, 1570185910, 1525668006, 1518841931, 1580422123, 1523857863,
    1540233184, 1591599205, 1547821966, 1590312780, 1532625011, 1553710320, 1527029178,
    1528210528, 1522745292, 1532992609, 1550779484, 1529252827, 1564749015, 1592081325,
    1559130310, 1585649364, 1566944821, 1500848883, 1525093905, 1499626431, 1530603557,
    1535544577, 1539141827, 1533460144, 1533211046, 1546795411, 1554514460, 1520505401,
    1583149437, 1589393787, 1590058379, 1576098295, 1542265411, 1526566615, 1519843460,
    1547826441, 1556186713, 1539542903, 1585124983, 1546042483, 1578553972, 1523399277,
    1501518779, 1516983725, 1563798698, 1558043262, 1558550905, 1602992737, 1556961187,
    1565148102, 1546644262, 1570750068, 1529933164, 1515663158, 1564511519, 1585206855,
    1562722091, 1552039226, 1530574056, 1522454595,
];
const DENSE1_SHIFT: [i32; DENSE1_OUT_CHANNELS] = [
    -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11,
    -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11,
    -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11,
    -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11,
    -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11,
    -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11,
    -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11,
    -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11,
    -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11,
    -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11,
    -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11,
    -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11,
    -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11, -11,
    -11, -11, -11, -11, -11, -11, -11, -11, -11,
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
/// dense1: Dense 1081 -> 256, relu (ONNX node `sequential_3_1/dense_12_1/MatMul`). Reads arena 0..1081, writes 1081..1337.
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
const DENSE2_READ_AT: usize = 1081;
const DENSE2_WRITE_AT: usize = 0;
const DENSE2_OUT_CHANNELS: usize = 256;
const DENSE2_ROW_LEN: usize = 256;
/// Blocks of `tiled::LANES` output channels (the last one zero-padded).
const DENSE2_BLOCKS: usize = DENSE2_OUT_CHANNELS.div_ceil(tiled::LANES);
/// Byte offset of the weights in [`WEIGHTS`]: int8, symmetric per output channel, packed
/// `[group][block][lane][tiled::GROUP]` (zero past the row and the channels).
const DENSE2_WEIGHT_AT: usize = 277504;
static DENSE2_WEIGHT: &[u8] = weights(
    DENSE2_WEIGHT_AT,
    tiled::packed_len(DENSE2_OUT_CHANNELS, DENSE2_ROW_LEN),
);
/// int32 biases at scale s_in * s_w[c], the input zero point folded in, minus
/// `128 * sum(w[c])` (the inputs' offset).
const DENSE2_BIAS: [i32; DENSE2_OUT_CHANNELS] = [
    292, -79, -196, -198, 22, -53, 95, -56, -248, 200, 17, -11, 123, 219, -181, -366, 23, -51, -137,
    -72, -90, -176, -465, -182, 64, 73, 26, -85, 184, 216, 221, 43, 258, -34, -118, 160, 146, -125,
    -371, -41, 11, 37, -112, 31, 0, 33, -291, -163, -203, 147, -140, 175, -203, 168, -231, -146,
    353, -159, -183, -8, -201, -128, -135, -136, 14, -71, 120, -83, -333, -103, 238, 192, -192, -68,
    231, -184, 283, -45, -68, 22, -2, -43, -176, 491, -26, -22, 264, -162, 140, -297, -129, -201,
    -227, 142, 16, -16, 13, -141, -70, -138, 333, 147, -319, -430, -204, 121, -266, -16, -13, 81,
    -162, 61, -146, -242, -198, 69, 61, 46, 267, 33, 268, 268, 97, -173, 374, -149, -84, 215, -234,
    -8, 176, -173, 49, -266, 41, 31, 107, 236, 81, -211, -137, -214, 78, -12, 176, 19, 368, 264,
    -178, -345, -243, -152, 24, -212, 52, -150, 92, -107, -86, 133, -241, -55, -143, -74, 45, -8,
    -309, 160, 229, -164, -417, 61, 248, 138, 159, -120, 24, 27, -98, -92, -235, 48, 291, 407, 276,
    -2, -17, -397, -146, 256, -417, 231, 345, 6, 50, -372, -201, 484, 3, -110, -203, 258, -164,
    -112, -78, 158, -394, 47, 361, -248, -89, 201, -194, -98, 143, -17, -170, -346, -168, -95, 236,
    -259, -177, 200, 391, 87, -181, -223, -157, -122, 259, -228, -42, 16, 80, -106, -261, -138, 128,
    -385, -241, 45, 154, -260, 207, 227, -197, 15, -169, 74, -134, -182, 49, 56, 238, 106,
];
/// Requantization multipliers (Q31) and shifts per output channel: s_in s_w[c] / s_out.
const DENSE2_MULTIPLIER: [i32; DENSE2_OUT_CHANNELS] = [
    1504420124, 1484918566, 1509210616, 1530090462, 1494791532, 1495108678, 1471668722,
    1510743903, 1487623005, 1530859521, 1498234837, 1531186832, 1472632236, 1553498612,
    1499185870, 1466071025, 1497669089, 1532164436, 1504376442, 1509390475, 1542078468,
    1525389648, 1469929708, 1473051540, 1495541569, 1489523058, 1603234640, 1529173146,
    1570721777, 1531154221, 1532463062, 1566894094, 1534171277, 1620411406, 1512468525,
    1483072662, 1546015758, 1498036357, 1538989045, 1469927695, 1582432093, 1483348541,
    1526670004, 1467070671, 1569192314, 1505399942, 1477305069, 1530770245, 1499058851,
    1495421394, 1512082234, 1499413639, 1491248585, 1497869481, 1502099861, 1483245074,
    1469181886, 1574068660, 1469565258, 1496687559, 1543187821, 1530898372, 1464868973,
    1495693549, 1497886591, 1470483781, 1636955895, 1480154745, 1477421822, 1477867597,
    1499697872, 1512575716, 1473735752, 1506767461, 1528311087, 1524563420, 1468779189,
    1463009281, 1498909085, 1470300298, 1466729169, 1570965751, 1541321486, 1567716195,
    1590237829, 1602990767, 1566591946, 1505442718, 1509548192, 1484303902, 1480879419,
    1478578380, 1528665976, 1480843688, 1509760663, 1472086919, 1453601212, 1590645155,
    1475918930, 1487686918, 1473746018, 1537950246, 1468608186, 1471464405, 1477412562,
    1508703848, 1530976475, 1489410734, 1656722563, 1504633097, 1460287429, 1501341873,
    1486329766, 1532020810, 1479181671, 1508501845, 1531150699, 1469267739, 1519465143,
    1485483811, 1486446418, 1494431611, 1487029780, 1542590469, 1529852326, 1502331153,
    1521553208, 1540869773, 1488970495, 1509490823, 1662038443, 1559339980, 1502062621,
    1507313180, 1474962462, 1491893947, 1535265332, 1564106115, 1530935410, 1541057383,
    1493624708, 1456484002, 1542219175, 1476198936, 1552573546, 1484075932, 1513969604,
    1482782692, 1549497309, 1555106279, 1548700974, 1497092873, 1586304464, 1479705146,
    1523047545, 1494411180, 1520706146, 1674311286, 1505552224, 1536206602, 1461545240,
    1475859648, 1515404055, 1471683115, 1644975310, 1524683293, 1533808639, 1496692894,
    1477653617, 1438810533, 1485738755, 1478579487, 1524931896, 1548270498, 1527630498,
    1519622256, 1492669247, 1516286646, 1473366873, 1517954602, 1511408187, 1570269158,
    1617299439, 1472466165, 1511234366, 1471098143, 1633015385, 1479079109, 1525586417,
    1503649152, 1505102725, 1544853060, 1518821090, 1549055460, 1640696517, 1596379836,
    1507560676, 1601830787, 1510837909, 1506036749, 1467120895, 1584740378, 1485254733,
    1489900492, 1518373705, 1491637896, 1512913393, 1528137367, 1473298532, 1513255399,
    1464526867, 1652955370, 1514935533, 1470795290, 1494644786, 1510345434, 1471134175,
    1560023287, 1594528498, 1496180489, 1564860480, 1497551732, 1478640783, 1523901552,
    1449977343, 1485562216, 1466831328, 1522001499, 1518011469, 1515656583, 1485893855,
    1491926356, 1542723125, 1486997270, 1478026823, 1497937520, 1523053684, 1473166481,
    1599515054, 1487693258, 1560481039, 1535625354, 1510183087, 1488402532, 1572039575,
    1469780043, 1478033567, 1457096753, 1662019924, 1499723839, 1507127885, 1468974247,
    1471131961, 1593930240, 1506976811, 1534755545,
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
/// dense2: Dense 256 -> 256, relu (ONNX node `sequential_3_1/dense_13_1/MatMul`). Reads arena 1081..1337, writes 0..256.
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
const DENSE3_WRITE_AT: usize = 1335;
const DENSE3_OUT_CHANNELS: usize = 2;
const DENSE3_ROW_LEN: usize = 256;
/// Output channels of the narrower last block.
const DENSE3_LAST_LANES: usize = 2;
/// Byte offset of the weights in [`WEIGHTS`]: offset-binary (`w + VALUE_OFFSET`), symmetric per
/// output channel, in blocks of [`CHANNEL_BLOCK`] output channels, `[row][lane]` inside a block.
const DENSE3_WEIGHT_AT: usize = 343040;
static DENSE3_WEIGHT: &[u8] = weights(
    DENSE3_WEIGHT_AT,
    DENSE3_OUT_CHANNELS * DENSE3_ROW_LEN,
);
/// int32 biases at scale s_in * s_w[c], the input zero point folded in, minus
/// `VALUE_OFFSET * sum(w[c])` (the weights' offset).
static DENSE3_BIAS: [i32; DENSE3_OUT_CHANNELS] = [-119, 369];
/// Requantization multipliers (Q31) and shifts per output channel: s_in s_w[c] / s_out.
const DENSE3_MULTIPLIER: [i32; DENSE3_OUT_CHANNELS] = [1386260902, 1366526362];
const DENSE3_SHIFT: [i32; DENSE3_OUT_CHANNELS] = [-7, -7];
/// The same, in pieces for 32-bit arithmetic (every channel saturates int8 at
/// [`SPLIT_ACC_MAX`], which the compiler checked).
static DENSE3_SPLIT_MULTIPLIER: [SplitMultiplier; DENSE3_OUT_CHANNELS] = split_multipliers(
    &DENSE3_MULTIPLIER,
    &DENSE3_SHIFT,
);
const DENSE3_OUTPUT_ZERO_POINT: i32 = -76;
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
/// dense3: Dense 256 -> 2, tanh (ONNX node `sequential_3_1/dense_14_1/MatMul`). Reads arena 0..256, writes 1335..1337.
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
