//! mlp256_s_int8_qdq.onnx compiled to int8 by tinylidar-compile 0.1.0: do not edit by hand.
//!
//! - Source model: `mlp256_s_int8_qdq.onnx`, sha256 `aec266d99827c5a47a2ef1694de99bdb4b16a87e26c8521f56dbfa138c52183f`
//! - Input: 271 positions x 1 channels, channels-last (`[position][channel]`); output: 2 values
//! - Parameters: 135,938; multiply-accumulates per inference: 135,424
//! - RAM: 527 B of scratch (the caller's [`Scratch`]) + 1084 B input + 8 B output (f32), + a 0 B row buffer on the stack
//! - Flash: 141,848 B of constants plus code; the weight matrices (135,424 B) are in `mlp256_s_int8_qdq_tflm.weights.bin` (sha256 `70ac4e1ed2b4ae90ef0c9eb0d213facbc1630b6ec75897d93902d7e751ce73ae`), next to this file
//! - Input `serving_default_scan:0` quantized `q = clamp(round(x / 3.9215688e-2) - 128, -128, 127)` (round half away from zero); output `StatefulPartitionedCall_1:0_prequant`
//! - Scales: the pre-quantized model's own scales and zero points, integer results as TensorFlow Lite Micro; the output is int8 at scale 1.1414865e-2, zero point -70, then tanh by the model's own int8 table (`TANH_INT8`, output scale 7.8125e-3, zero point 0), dequantized to f32
//!
//! Scheme: TensorFlow Lite int8. Weights symmetric per output channel in [-127, 127]; activations
//! asymmetric per tensor; int32 bias at scale s_in * s_w[c] with the input zero point folded in, so
//! `acc = bias[c] + sum(x * w)` over raw int8 values. Requantization, gemmlowp's rounding:
//! `y = clamp(zero_point + rounding_divide_by_pot(saturating_rounding_doubling_high_mul(acc << max(shift, 0),
//! multiplier[c]), max(-shift, 0)))`, where the high multiply rounds to nearest with ties toward +infinity
//! (`(a*b + 2^30) / 2^31`, truncating division, negative products nudged by `1 - 2^30`) and the
//! division by 2^n rounds to nearest with ties away from zero. ReLU is the clamp at the zero point.
//!
//! Layers:
//!
//! | layer | op | input | output | params | MACs | flash B | output scale | zero point | reads | writes | in place |
//! |---|---|---|---|---|---|---|---|---|---|---|---|
//! | dense1 | Dense relu | 271 | 256 | 69632 | 69376 | 72448 | 4.8260044e-2 | -128 | 0..271 | 271..527 | no |
//! | dense2 | Dense relu | 256 | 256 | 65792 | 65536 | 68608 | 3.3951603e-2 | -128 | 271..527 | 0..256 | no |
//! | dense3 | Dense tanh | 256 | 2 | 514 | 512 | 536 | 1.1414865e-2 | -70 | 0..256 | 525..527 | no |
//!
//! Uses `core` only: no heap, no std, no unsafe. Call [`predict`] with a scan and a [`Scratch`]
//! the caller owns (a `static` cell on an MCU keeps it off a small stack).
#![forbid(unsafe_code)]
#![allow(
    clippy::excessive_precision,
    clippy::unreadable_literal,
    clippy::approx_constant
)]
/// File name of the ONNX model this module was compiled from.
pub const SOURCE_MODEL: &str = "mlp256_s_int8_qdq.onnx";
/// sha256 of the ONNX model's bytes.
pub const SOURCE_SHA256: &str = "aec266d99827c5a47a2ef1694de99bdb4b16a87e26c8521f56dbfa138c52183f";
/// `"int8"` or `"fp32"`: which arithmetic [`predict`] runs (drivers report it).
pub const PRECISION: &str = "int8";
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
pub const WEIGHT_BYTES: usize = 141848;
/// Bytes of [`Scratch`], the only RAM the model needs besides its input and output.
pub const SCRATCH_BYTES: usize = core::mem::size_of::<Scratch>();
/// Bytes of the activation arena ([`Scratch`]).
pub const ARENA_BYTES: usize = 527;
/// The input quantization: `q = round(x / INPUT_QUANT_SCALE) + INPUT_ZERO_POINT`.
pub const INPUT_QUANT_SCALE: f32 = 0.039215688;
pub const INPUT_ZERO_POINT: i32 = -128;
/// The int8 output's real value is `OUTPUT_QUANT_SCALE * (q - OUTPUT_ZERO_POINT)` (before tanh).
pub const OUTPUT_QUANT_SCALE: f32 = 0.011414865;
pub const OUTPUT_ZERO_POINT: i32 = -70;
/// Where the quantized input and the int8 outputs live in the arena.
const INPUT_AT: usize = 0;
const OUTPUT_AT: usize = 525;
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
    -18996, -18746, -18493, -18236, -17977, -17713, -17447, -17178, -16905, -16629, -16349, -16067,
    -15781, -15492, -15200, -14905, -14607, -14306, -14001, -13694, -13384, -13071, -12755, -12436,
    -12115, -11791, -11464, -11134, -10802, -10467, -10130, -9791, -9449, -9105, -8759, -8410,
    -8060, -7708, -7353, -6997, -6639, -6280, -5919, -5556, -5192, -4827, -4461, -4093, -3724,
    -3354, -2984, -2613, -2241, -1868, -1495, -1122, -748, -374, 0, 374, 748, 1122, 1495, 1868,
    2241, 2613, 2984, 3354, 3724, 4093, 4461, 4827, 5192, 5556, 5919, 6280, 6639, 6997, 7353, 7708,
    8060, 8410, 8759, 9105, 9449, 9791, 10130, 10467, 10802, 11134, 11464, 11791, 12115, 12436,
    12755, 13071, 13384, 13694, 14001, 14306, 14607, 14905, 15200, 15492, 15781, 16067, 16349,
    16629, 16905, 17178, 17447, 17713, 17977, 18236, 18493, 18746, 18996, 19243, 19486, 19726,
    19963, 20197, 20427, 20654, 20878, 21098, 21316, 21530, 21741, 21949, 22153, 22355, 22553,
    22749, 22941, 23130, 23316, 23499, 23679, 23857, 24031, 24202, 24371, 24537, 24699, 24860,
    25017, 25172, 25324, 25473, 25620, 25764, 25905, 26044, 26181, 26315, 26446, 26575, 26702,
    26827, 26949, 27069, 27187, 27302, 27415, 27526, 27635, 27742, 27847, 27950, 28051, 28150,
    28247, 28342, 28435, 28527, 28616, 28704, 28790, 28875, 28958, 29039, 29118, 29196, 29272,
    29347, 29420, 29492, 29562, 29631, 29699, 29765, 29830, 29893, 29955, 30016, 30075, 30134,
    30191, 30247, 30301, 30355, 30408, 30459, 30509, 30558, 30607, 30654, 30700, 30745, 30790,
    30833, 30875, 30917, 30957, 30997, 31036, 31074, 31111, 31148, 31183, 31218, 31252, 31286,
    31319, 31351, 31382, 31412, 31442, 31472, 31500, 31528, 31556, 31583, 31609, 31635, 31660,
    31684, 31708, 31732, 31755, 31777, 31799, 31821, 31842, 31863, 31883, 31902, 31922, 31941,
    31959, 31977, 31995, 32012, 32029, 32045,
];
/// The source model's own int8 quantization of the tanh output:
/// `real = ACTIVATION_OUTPUT_SCALE * (q - ACTIVATION_OUTPUT_ZERO_POINT)`.
pub const ACTIVATION_OUTPUT_SCALE: f32 = 0.0078125;
pub const ACTIVATION_OUTPUT_ZERO_POINT: i32 = 0;
/// The int8 tanh output for every int8 output code (`TANH_INT8[q + 128]`): the table TFLite's
/// int8 TANH builds (`LUTPopulateInt8`, f32 arithmetic, rounding half away from zero).
static TANH_INT8: [i8; 256] = [
    -74, -73, -72, -71, -70, -69, -68, -67, -66, -65, -64, -63, -62, -61, -59, -58, -57, -56, -55,
    -53, -52, -51, -50, -49, -47, -46, -45, -43, -42, -41, -40, -38, -37, -36, -34, -33, -31, -30,
    -29, -27, -26, -25, -23, -22, -20, -19, -17, -16, -15, -13, -12, -10, -9, -7, -6, -4, -3, -1, 0,
    1, 3, 4, 6, 7, 9, 10, 12, 13, 15, 16, 17, 19, 20, 22, 23, 25, 26, 27, 29, 30, 31, 33, 34, 36,
    37, 38, 40, 41, 42, 43, 45, 46, 47, 49, 50, 51, 52, 53, 55, 56, 57, 58, 59, 61, 62, 63, 64, 65,
    66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 82, 83, 84, 85, 86, 87, 87,
    88, 89, 90, 90, 91, 92, 93, 93, 94, 95, 95, 96, 96, 97, 98, 98, 99, 100, 100, 101, 101, 102,
    102, 103, 103, 104, 104, 105, 105, 106, 106, 107, 107, 108, 108, 108, 109, 109, 110, 110, 110,
    111, 111, 111, 112, 112, 112, 113, 113, 113, 114, 114, 114, 115, 115, 115, 115, 116, 116, 116,
    117, 117, 117, 117, 117, 118, 118, 118, 118, 119, 119, 119, 119, 119, 120, 120, 120, 120, 120,
    120, 121, 121, 121, 121, 121, 121, 122, 122, 122, 122, 122, 122, 122, 122, 123, 123, 123, 123,
    123, 123, 123, 123, 123, 124, 124, 124, 124, 124, 124, 124, 124, 124, 124, 124, 125, 125, 125,
    125, 125, 125, 125, 125, 125, 125,
];
/// Beams of the scan the model takes. Default: the model carries no `tinylidar.scan.beams`.
pub const SCAN_BEAMS: usize = 271;
/// The model takes every n-th beam of a 1081-beam Hokuyo UST-10LX scan. Default: the model carries no `tinylidar.scan.decimation`.
pub const SCAN_DECIMATION: usize = 4;
/// Angle of the first beam. Default: the model carries no `tinylidar.scan.angle_min_rad`.
pub const SCAN_ANGLE_MIN_RAD: f32 = -2.3561945;
/// Angle between the model's beams. Default: the model carries no `tinylidar.scan.angle_increment_rad`.
pub const SCAN_ANGLE_INCREMENT_RAD: f32 = 0.017453292;
/// Ranges are clipped to this before the model sees them. Default: the model carries no `tinylidar.scan.range_max_m`.
pub const SCAN_RANGE_MAX_M: f32 = 10.0;
/// The model's input is range (m) times this. Default: the model carries no `tinylidar.input.scale`.
pub const INPUT_SCALE: f32 = 1.0;
/// steering (rad) = STEERING_OFFSET_RAD + STEERING_SCALE_RAD * output[0]. Default: the model carries no `tinylidar.output.steering.offset`.
pub const STEERING_OFFSET_RAD: f32 = 0.0;
/// See [`STEERING_OFFSET_RAD`]. Default: the model carries no `tinylidar.output.steering.scale`.
pub const STEERING_SCALE_RAD: f32 = 1.0;
/// speed (m/s) = SPEED_OFFSET_MPS + SPEED_SCALE_MPS * output[1]. Default: the model carries no `tinylidar.output.speed.offset`.
pub const SPEED_OFFSET_MPS: f32 = 0.0;
/// See [`SPEED_OFFSET_MPS`]. Default: the model carries no `tinylidar.output.speed.scale`.
pub const SPEED_SCALE_MPS: f32 = 1.0;
/// The file next to this module that holds the weight matrices (see [`WEIGHTS`]).
pub const WEIGHTS_FILE: &str = "mlp256_s_int8_qdq_tflm.weights.bin";
/// sha256 of [`WEIGHTS_FILE`]'s bytes.
pub const WEIGHTS_SHA256: &str = "70ac4e1ed2b4ae90ef0c9eb0d213facbc1630b6ec75897d93902d7e751ce73ae";
/// Bytes of [`WEIGHTS_FILE`].
pub const WEIGHTS_LEN: usize = 135424;
/// The weight matrices of every layer, one after another (each layer's `*_WEIGHT_AT`), in
/// flash. A file of another length does not compile.
static WEIGHTS: [u8; WEIGHTS_LEN] = *include_bytes!(
    "mlp256_s_int8_qdq_tflm.weights.bin"
);
/// `len` bytes of [`WEIGHTS`] from byte `at`, sliced at compile time.
const fn weights(at: usize, len: usize) -> &'static [u8] {
    WEIGHTS.split_at(at).1.split_at(len).0
}
/// Working memory of [`predict`]: one arena; every layer's input and output offsets in it are
/// fixed at compile time (see the layer table above).
pub struct Scratch {
    arena: [i8; ARENA_BYTES],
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
        *q = quantize_input(x);
    }
    let raw = run(&mut scratch.arena);
    let mut out = [0.0f32; OUTPUT_LEN];
    for (y, &q) in out.iter_mut().zip(&raw) {
        *y = ACTIVATION_OUTPUT_SCALE
            * (TANH_INT8[(q as i32 - INT8_MIN) as usize] as i32
                - ACTIVATION_OUTPUT_ZERO_POINT) as f32;
    }
    out
}
/// Runs the model on an already-quantized scan (see [`quantize_input`]) and returns the raw
/// int8 outputs (before the output activation): integer arithmetic only.
pub fn predict_quantized(
    scan: &[i8; INPUT_LEN * INPUT_CHANNELS],
    scratch: &mut Scratch,
) -> [i8; OUTPUT_LEN] {
    scratch.arena[INPUT_AT..INPUT_AT + INPUT_LEN * INPUT_CHANNELS].copy_from_slice(scan);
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
/// The source model's int8 tanh output (see [`ACTIVATION_OUTPUT_SCALE`]) for
/// [`predict_quantized`]'s outputs, by table lookup: what the pre-quantized model's own
/// int8 output tensor holds.
pub fn output_int8(raw: &[i8; OUTPUT_LEN]) -> [i8; OUTPUT_LEN] {
    let mut out = [0i8; OUTPUT_LEN];
    for (y, &q) in out.iter_mut().zip(raw) {
        *y = TANH_INT8[(q as i32 - INT8_MIN) as usize];
    }
    out
}
/// The layers in order, on the arena; returns the int8 outputs.
fn run(arena: &mut [i8; ARENA_BYTES]) -> [i8; OUTPUT_LEN] {
    dense1(arena);
    dense2(arena);
    dense3(arena);
    let mut raw = [0i8; OUTPUT_LEN];
    raw.copy_from_slice(&arena[OUTPUT_AT..OUTPUT_AT + OUTPUT_LEN]);
    raw
}
const DENSE1_IN_FEATURES: usize = 271;
const DENSE1_READ_AT: usize = 0;
const DENSE1_WRITE_AT: usize = 271;
const DENSE1_OUT_CHANNELS: usize = 256;
const DENSE1_ROW_LEN: usize = 271;
/// Byte offset of the weights in [`WEIGHTS`]: `[out_channel][row]` int8 (read `w as i8`),
/// symmetric per output channel.
const DENSE1_WEIGHT_AT: usize = 0;
static DENSE1_WEIGHT: &[u8] = weights(
    DENSE1_WEIGHT_AT,
    DENSE1_OUT_CHANNELS * DENSE1_ROW_LEN,
);
/// int32 biases at scale s_in * s_w[c], the input zero point folded in.
static DENSE1_BIAS: [i32; DENSE1_OUT_CHANNELS] = [
    1530, -358802, 485, -28717, -189385, 44136, -184336, -187511, 71032, -149693, -60898, 179994,
    -26612, -225762, -164761, -322432, -79825, 295736, 165494, 300412, 244465, 116766, -255953,
    44226, 19653, 125275, -32356, 68854, 123945, -21685, -242473, -259134, -108305, -44761, -210879,
    28497, 73949, -242032, 106508, -134487, -29950, 188636, 217341, 251806, 153609, -49910, -24431,
    48779, -265675, -165829, 166118, 2746, 127249, -144688, 383630, 238707, 194726, 8242, 83886,
    68987, -377216, 132083, 60776, -28145, 11208, 126508, -451840, 163400, 324245, -78666, 322962,
    -154105, -80092, -145893, -194046, -17176, 43400, -317312, 10438, -256575, 265669, -110270,
    159829, -110458, 113091, 33007, -21973, -198272, -208929, -103140, -77658, -58752, 372774,
    -160085, 36116, -46825, -186433, -4578, -201833, -173066, -18618, -263808, -185691, -353808,
    -23245, -36610, -96867, -385536, 85268, 12272, 109862, -255632, -112937, 50629, 122456, 59254,
    -64785, 3646, 103824, -305826, -320896, -50632, 46670, 131728, 45721, -53954, 74027, -140035,
    19918, -130713, 94648, 164613, 62594, 232137, 2528, -157824, 231085, 79487, 115605, -344289,
    -110585, 161657, -272288, -186287, -166373, -88091, 146793, 73373, -47260, 142878, 62249,
    -148526, 93574, 119450, -235419, 264913, 51738, 146991, 125247, -94905, -212207, 35063, 287888,
    -196333, -16959, 195277, -9213, -96273, 123546, 67607, -97445, 96953, 237437, 16536, -23015,
    -6192, 94885, 40718, -265393, -244096, 65839, -54770, 78816, 312, 203741, -112432, -36713,
    -51613, -8359, -56580, 79608, 77829, -152765, -161645, 104775, -306595, -157511, 8417, -188865,
    14926, 129267, -27609, 87001, 61276, -1372, -227426, -379153, 349301, -13825, 106351, -213834,
    -123132, -122496, -316672, -149867, -405720, -163117, -106760, 16304, 211385, 70092, -28587,
    222933, -36919, 178300, 30225, 48063, 52013, 125827, -169896, -111573, 31978, 21644, 4437,
    -47627, 183380, -94537, -285568, 103958, -153415, 45618, -178070, 120028, 19328, -104100, 46897,
    -405852, -102630, -248576, -163098, 201878, -270731, 200041, 81697, -310784, -26578,
];
/// Requantization multipliers (Q31) and shifts per output channel: s_in s_w[c] / s_out.
const DENSE1_MULTIPLIER: [i32; DENSE1_OUT_CHANNELS] = [
    1506968154, 1505587087, 1529801837, 1533218204, 1537544466, 1541045915, 1542968675,
    1508128196, 1510909468, 1508651375, 1534905377, 1503386616, 1594685879, 1509582279,
    1540680210, 1635089006, 1567441685, 1521539981, 1501818536, 1476748394, 1542228735,
    1506068661, 1506699908, 1550034500, 1535587694, 1520240251, 1542611394, 1488857537,
    1515282639, 1578300920, 1531676439, 1544384585, 1516988118, 1511065590, 1501935341,
    1530056249, 1502651357, 1518137239, 1521509090, 1523167556, 1614067207, 1494525549,
    1517107836, 1504558411, 1505449999, 1570501397, 1484627070, 1538301359, 1536972193,
    1485089610, 1522490648, 1499975761, 1539539722, 1530005387, 1554761622, 1525476511,
    1539675769, 1548958915, 1535986267, 1553272383, 1487277496, 1531396648, 1499867381,
    1533958767, 1527652747, 1493641138, 1485750500, 1521920040, 1521360977, 1565059818,
    1530371093, 1561923866, 1611941832, 1558358242, 1550054574, 1578817754, 1565315583,
    1500169951, 1540409155, 1526007907, 1506191187, 1524010363, 1519850624, 1531459367,
    1518902973, 1564665822, 1516480957, 1493321926, 1515778151, 1495715859, 1573953232,
    1565963159, 1532058578, 1507667840, 1543372344, 1545464331, 1496641771, 1533178160,
    1549072288, 1582957731, 1528075139, 1501259993, 1566505684, 1494350185, 1531946245,
    1512250907, 1518255397, 1499641051, 1509546499, 1525047359, 1511241681, 1485765374,
    1524583363, 1521320621, 1509431046, 1515356695, 1512671114, 1531181239, 1519347207,
    1462942300, 1498580756, 1548401620, 1516530363, 1546562174, 1507087143, 1559171717,
    1554843375, 1551766502, 1608288422, 1505831098, 1536699371, 1487577777, 1507919549,
    1513964395, 1512356999, 1490208961, 1510307033, 1555498441, 1495840777, 1536283220,
    1487030572, 1530373901, 1485874482, 1534006821, 1559417185, 1511960818, 1517754892,
    1530936916, 1562888054, 1459310212, 1543534186, 1520509226, 1514302953, 1525229899,
    1557998986, 1519512482, 1515833589, 1524350689, 1529347306, 1509327139, 1534923892,
    1597067019, 1499213979, 1520341663, 1512241442, 1508675089, 1524756542, 1603026576,
    1560191864, 1506856965, 1536658702, 1535199210, 1492875196, 1503357492, 1587232611,
    1544114987, 1512255691, 1514859728, 1507258138, 1498983073, 1492005554, 1516318803,
    1540551755, 1544668433, 1508897778, 1551392060, 1496032782, 1616749148, 1526926018,
    1517769766, 1493497810, 1507745641, 1519115053, 1510712366, 1482445633, 1511253331,
    1521536549, 1521529580, 1551561599, 1529333264, 1514386578, 1548656345, 1522481287,
    1507017767, 1532276898, 1520294442, 1505342867, 1505939790, 1587758494, 1505957264,
    1532711667, 1490261175, 1508803960, 1498824872, 1517030347, 1536134275, 1513005511,
    1507187514, 1515305626, 1517500480, 1512262036, 1522732579, 1490519019, 1523499977,
    1487719961, 1522720098, 1558412016, 1561645011, 1498229405, 1507808360, 1528710234,
    1544978596, 1532248295, 1530371093, 1535255585, 1489937282, 1538406618, 1496670166,
    1500496131, 1515748611, 1496254015, 1554694951, 1544676546, 1543746162, 1582058862,
    1505665616, 1537984747, 1591422409, 1488267895, 1515462371, 1504209140, 1552149785,
    1573716190, 1537501509, 1498518453, 1506179121,
];
const DENSE1_SHIFT: [i32; DENSE1_OUT_CHANNELS] = [
    -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10,
    -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10,
    -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10,
    -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10,
    -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10,
    -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10,
    -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10,
    -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10,
    -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10,
    -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10,
    -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10,
    -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10,
    -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10, -10,
    -10, -10, -10, -10, -10, -10, -10, -10, -10,
];
/// The same, in pieces for 32-bit arithmetic (every channel saturates int8 at
/// [`SPLIT_ACC_MAX`], which the compiler checked).
static DENSE1_SPLIT_MULTIPLIER: [SplitMultiplier; DENSE1_OUT_CHANNELS] = split_multipliers(
    &DENSE1_MULTIPLIER,
    &DENSE1_SHIFT,
);
const DENSE1_OUTPUT_ZERO_POINT: i32 = -128;
/// Output clamp: the fused ReLU (the zero point) and int8's top.
const DENSE1_CLAMP_MIN: i32 = -128;
const DENSE1_CLAMP_MAX: i32 = 127;
const _: () = assert!(DENSE1_ROW_LEN == DENSE1_IN_FEATURES);
const _: () = assert!(
    DENSE1_READ_AT + DENSE1_IN_FEATURES <= ARENA_BYTES && DENSE1_WRITE_AT +
    DENSE1_OUT_CHANNELS <= ARENA_BYTES
);
const _: () = assert!(
    DENSE1_WRITE_AT + DENSE1_OUT_CHANNELS <= DENSE1_READ_AT || DENSE1_READ_AT +
    DENSE1_IN_FEATURES <= DENSE1_WRITE_AT
);
/// dense1: Dense 271 -> 256, relu (ONNX node `functional_1_1/sequential_1/dense_1/MatMul;functional_1_1/sequential_1/dense_1/Relu;functional_1_1/sequential_1/dense_1/BiasAdd_prequant_Gemm__0`). Reads arena 0..271, writes 271..527.
fn dense1(arena: &mut [i8; ARENA_BYTES]) {
    for c in 0..DENSE1_OUT_CHANNELS {
        let acc = DENSE1_BIAS[c]
            + dot_i8(
                &arena[DENSE1_READ_AT..DENSE1_READ_AT + DENSE1_IN_FEATURES],
                &DENSE1_WEIGHT[c * DENSE1_ROW_LEN..][..DENSE1_ROW_LEN],
            );
        arena[DENSE1_WRITE_AT + c] = requantize_split(
            acc,
            &DENSE1_SPLIT_MULTIPLIER[c],
            DENSE1_OUTPUT_ZERO_POINT,
            DENSE1_CLAMP_MIN,
            DENSE1_CLAMP_MAX,
        );
    }
}
const DENSE2_IN_FEATURES: usize = 256;
const DENSE2_READ_AT: usize = 271;
const DENSE2_WRITE_AT: usize = 0;
const DENSE2_OUT_CHANNELS: usize = 256;
const DENSE2_ROW_LEN: usize = 256;
/// Byte offset of the weights in [`WEIGHTS`]: `[out_channel][row]` int8 (read `w as i8`),
/// symmetric per output channel.
const DENSE2_WEIGHT_AT: usize = 69376;
static DENSE2_WEIGHT: &[u8] = weights(
    DENSE2_WEIGHT_AT,
    DENSE2_OUT_CHANNELS * DENSE2_ROW_LEN,
);
/// int32 biases at scale s_in * s_w[c], the input zero point folded in.
static DENSE2_BIAS: [i32; DENSE2_OUT_CHANNELS] = [
    -194856, -54089, -35152, 141248, 357455, 17886, 146590, 51246, -257100, -32164, 154137, -115048,
    -400512, 72129, -69010, -411648, 88473, 107343, 266419, -242535, -118918, 6517, -187694, 222102,
    164178, -32549, 15710, 75643, 22854, 137254, -94280, 77889, 39905, -142641, -168197, 253728,
    -104091, 73252, 162083, -149602, -94378, -129371, -26543, 92252, -200496, -261715, -70772,
    198059, 115084, 215734, -315372, 201381, -7094, -315818, 15412, 154812, 25965, -255146, -25731,
    190800, 99826, -39883, 127663, 253956, -103992, -23182, 13890, -25913, -151636, -223666, -11166,
    27114, -78695, -161027, -138405, -248814, -331487, -109747, -119656, -90485, 25644, -28330,
    99013, -45601, -41687, -60290, -181025, 45175, 114016, -6353, -81136, 59605, -244310, -75016,
    -88494, -127849, 43188, 6972, -4177, 36314, -92524, -208520, 221222, -110957, 97762, 77821,
    -122416, -52569, -127304, 81695, -78974, -109094, 183380, -96305, -105174, -253781, -154927,
    282713, -113022, 197752, -39217, -53390, -3347, -66080, -56333, 10036, 77871, 276302, 131986,
    362539, -121856, -17298, 329923, 361318, -199268, 328516, 155602, 43770, -54776, -104680,
    -227929, 61621, 153727, 101665, -49524, 193458, 90485, 62000, 47056, 104414, -4398, 60584,
    -51496, 245271, -283743, -7168, 147287, -14264, 26832, 56528, 337714, 135571, 104886, -60370,
    76688, -137602, 260160, -99842, -23484, 145690, -221415, 12321, 174068, -368256, -245224,
    -79402, -59200, -156893, 77437, -102344, 283341, 175557, 17109, -22563, -158250, -149368,
    178777, -220672, -95075, 48295, -14897, 288494, -161453, -336453, -126646, -107136, 78644,
    -228736, 1585, -85620, 138668, -24420, 33221, 345938, -7714, 44563, -298552, -164526, -189622,
    -15368, 205022, 112607, -7605, 284481, 188865, 21834, -93483, 14719, -87806, -41608, 25937,
    -199116, 337196, 70105, -18998, -54191, 4570, -12953, -80979, -24545, 57405, 282484, 172986,
    76610, 218913, 427, 112053, -311891, -51376, 1691, 30494, -112971, 265745, -226390, -204513,
    24648, 249149, -142168, 59204, 211876, -75468, -118643, -192128, 21925, -34752, 297889,
];
/// Requantization multipliers (Q31) and shifts per output channel: s_in s_w[c] / s_out.
const DENSE2_MULTIPLIER: [i32; DENSE2_OUT_CHANNELS] = [
    1412892593, 1340336020, 1420971901, 1434190214, 1440933235, 1348680421, 1610129289,
    1643949378, 1402948088, 1432240503, 1364302666, 1589511957, 1331042874, 1400675791,
    1395996741, 1325112505, 1374987865, 1445253219, 1403174517, 1351793753, 1333639486,
    1355575547, 1328600186, 1431478614, 1362034463, 1325453922, 1332632790, 1372353500,
    1366588245, 1350188735, 1479609223, 1528671022, 1360974276, 1368275956, 1339456049,
    1340754400, 1420496482, 1401249642, 1391444141, 1362213951, 1345704729, 1333083010,
    1347606315, 1377724574, 1349489798, 1357368513, 1362133168, 1397382334, 1387849204,
    1431489985, 1316062617, 1383091281, 1457269883, 1368932774, 1522404421, 1425154700,
    1410020519, 1444018457, 1385174356, 1350085482, 1386920926, 1346520292, 1359846588,
    1398680231, 1353321626, 1454594035, 1372537718, 1380276973, 1442280075, 1357643612,
    1370873205, 1392171735, 1461649454, 1507386229, 1368224193, 1373876006, 1355468109,
    1404622790, 1420219018, 1345874573, 1348428883, 1334877341, 1384779265, 1405070099,
    1348789405, 1487390144, 1457589650, 1352605495, 1356821317, 1376663022, 1405804424,
    1453582700, 1569593835, 1378582712, 1404507711, 1426153845, 1369123633, 1400753572,
    1420271963, 1340547803, 1364839037, 1427434729, 1418387298, 1358135588, 1365683984,
    1375742659, 1328564253, 1390210562, 1355743299, 1362502878, 1496906717, 1458715427,
    1345060011, 1375790238, 1421775638, 1493749809, 1422127973, 1333680059, 1336247014,
    1480820606, 1402337848, 1343131497, 1382418089, 1575718429, 1462934615, 1449211499,
    1371227631, 1327578026, 1368418782, 1340301633, 1314905181, 1358133132, 1406086528,
    1349113356, 1336552316, 1420228206, 1325585923, 1416480890, 1357616047, 1486600507,
    1348760112, 1359100345, 1450383581, 1473957410, 1362379065, 1376009662, 1313763756,
    1547700712, 1427469663, 1439098968, 1387451747, 1398343544, 1370268060, 1339690211,
    1352773612, 1354028205, 1406194512, 1419726951, 1329294029, 1366861889, 1382446472,
    1351581152, 1363692245, 1378174976, 1431516640, 1521916720, 1364751795, 1338458451,
    1576707658, 1402731120, 1452619671, 1382019268, 1381277846, 1328649129, 1414743599,
    1410006873, 1338403777, 1392638603, 1412936169, 1350556717, 1350539341, 1337012270,
    1371800937, 1477078566, 1409187216, 1386714875, 1383164604, 1330820629, 1466579405,
    1467226033, 1362863308, 1451478155, 1355111135, 1345931249, 1566568472, 1479259982,
    1356542124, 1329794466, 1383498471, 1447563451, 1361357541, 1426960311, 1415587364,
    1359511084, 1379454769, 1435445172, 1487493033, 1358253215, 1347542726, 1448991620,
    1311910021, 1382145719, 1388353370, 1355789877, 1335379597, 1491604327, 1336083901,
    1564025807, 1413957602, 1366693772, 1358065085, 1490552783, 1359541650, 1345784420,
    1327344501, 1406138110, 1363790312, 1362033099, 1380401241, 1353126037, 1363756926,
    1388734361, 1358303795, 1371683128, 1494166370, 1324585413, 1369607421, 1356166137,
    1389952748, 1339085884, 1353396587, 1329771814, 1535048336, 1331681679, 1393723170,
    1488777102, 1407627593, 1348407414, 1405137964, 1405255227, 1379073506, 1384655907,
    1330882672, 1389567663, 1395866105, 1381263382,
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
/// The same, in pieces for 32-bit arithmetic (every channel saturates int8 at
/// [`SPLIT_ACC_MAX`], which the compiler checked).
static DENSE2_SPLIT_MULTIPLIER: [SplitMultiplier; DENSE2_OUT_CHANNELS] = split_multipliers(
    &DENSE2_MULTIPLIER,
    &DENSE2_SHIFT,
);
const DENSE2_OUTPUT_ZERO_POINT: i32 = -128;
/// Output clamp: the fused ReLU (the zero point) and int8's top.
const DENSE2_CLAMP_MIN: i32 = -128;
const DENSE2_CLAMP_MAX: i32 = 127;
const _: () = assert!(DENSE2_ROW_LEN == DENSE2_IN_FEATURES);
const _: () = assert!(
    DENSE2_READ_AT + DENSE2_IN_FEATURES <= ARENA_BYTES && DENSE2_WRITE_AT +
    DENSE2_OUT_CHANNELS <= ARENA_BYTES
);
const _: () = assert!(
    DENSE2_WRITE_AT + DENSE2_OUT_CHANNELS <= DENSE2_READ_AT || DENSE2_READ_AT +
    DENSE2_IN_FEATURES <= DENSE2_WRITE_AT
);
/// dense2: Dense 256 -> 256, relu (ONNX node `functional_1_1/sequential_1/dense_1_2/MatMul;functional_1_1/sequential_1/dense_1_2/Relu;functional_1_1/sequential_1/dense_1_2/BiasAdd_prequant_Gemm__2`). Reads arena 271..527, writes 0..256.
fn dense2(arena: &mut [i8; ARENA_BYTES]) {
    for c in 0..DENSE2_OUT_CHANNELS {
        let acc = DENSE2_BIAS[c]
            + dot_i8(
                &arena[DENSE2_READ_AT..DENSE2_READ_AT + DENSE2_IN_FEATURES],
                &DENSE2_WEIGHT[c * DENSE2_ROW_LEN..][..DENSE2_ROW_LEN],
            );
        arena[DENSE2_WRITE_AT + c] = requantize_split(
            acc,
            &DENSE2_SPLIT_MULTIPLIER[c],
            DENSE2_OUTPUT_ZERO_POINT,
            DENSE2_CLAMP_MIN,
            DENSE2_CLAMP_MAX,
        );
    }
}
const DENSE3_IN_FEATURES: usize = 256;
const DENSE3_READ_AT: usize = 0;
const DENSE3_WRITE_AT: usize = 525;
const DENSE3_OUT_CHANNELS: usize = 2;
const DENSE3_ROW_LEN: usize = 256;
/// Byte offset of the weights in [`WEIGHTS`]: `[out_channel][row]` int8 (read `w as i8`),
/// symmetric per output channel.
const DENSE3_WEIGHT_AT: usize = 134912;
static DENSE3_WEIGHT: &[u8] = weights(
    DENSE3_WEIGHT_AT,
    DENSE3_OUT_CHANNELS * DENSE3_ROW_LEN,
);
/// int32 biases at scale s_in * s_w[c], the input zero point folded in.
static DENSE3_BIAS: [i32; DENSE3_OUT_CHANNELS] = [-272020, -64075];
/// Requantization multipliers (Q31) and shifts per output channel: s_in s_w[c] / s_out.
const DENSE3_MULTIPLIER: [i32; DENSE3_OUT_CHANNELS] = [2007197714, 2060465770];
const DENSE3_SHIFT: [i32; DENSE3_OUT_CHANNELS] = [-8, -8];
/// The same, in pieces for 32-bit arithmetic (every channel saturates int8 at
/// [`SPLIT_ACC_MAX`], which the compiler checked).
static DENSE3_SPLIT_MULTIPLIER: [SplitMultiplier; DENSE3_OUT_CHANNELS] = split_multipliers(
    &DENSE3_MULTIPLIER,
    &DENSE3_SHIFT,
);
const DENSE3_OUTPUT_ZERO_POINT: i32 = -70;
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
/// dense3: Dense 256 -> 2, tanh (ONNX node `functional_1_1/sequential_1/dense_2_1/MatMul;functional_1_1/sequential_1/dense_2_1/BiasAdd_prequant_Gemm__4`). Reads arena 0..256, writes 525..527.
fn dense3(arena: &mut [i8; ARENA_BYTES]) {
    for c in 0..DENSE3_OUT_CHANNELS {
        let acc = DENSE3_BIAS[c]
            + dot_i8(
                &arena[DENSE3_READ_AT..DENSE3_READ_AT + DENSE3_IN_FEATURES],
                &DENSE3_WEIGHT[c * DENSE3_ROW_LEN..][..DENSE3_ROW_LEN],
            );
        arena[DENSE3_WRITE_AT + c] = requantize_split(
            acc,
            &DENSE3_SPLIT_MULTIPLIER[c],
            DENSE3_OUTPUT_ZERO_POINT,
            DENSE3_CLAMP_MIN,
            DENSE3_CLAMP_MAX,
        );
    }
}
/// Lanes of partial sums in [`dot_i8`]. Products are formed in i16 (|x w| <= 128 * 128 fits)
/// and summed in independent i32 lanes: that shape vectorises on baseline SSE2 / NEON, where a
/// single i32 running sum of i32 products does not (integer sums are exact in any order).
const DOT_I8_LANES: usize = 32;
/// Integer dot product of int8 `x` with int8 weights `w` (stored as bytes): products summed in
/// i32 (no overflow: |x w| <= 2^14 and rows are far shorter than 2^31 / 2^14).
#[inline(always)]
fn dot_i8(x: &[i8], w: &[u8]) -> i32 {
    let mut lanes = [0i32; DOT_I8_LANES];
    let x_chunks = x.chunks_exact(DOT_I8_LANES);
    let w_chunks = w.chunks_exact(DOT_I8_LANES);
    let tail: i32 = x_chunks
        .remainder()
        .iter()
        .zip(w_chunks.remainder())
        .map(|(&a, &b)| a as i32 * b as i8 as i32)
        .sum();
    for (xs, ws) in x_chunks.zip(w_chunks) {
        for ((lane, &a), &b) in lanes.iter_mut().zip(xs).zip(ws) {
            *lane += (a as i16 * b as i8 as i16) as i32;
        }
    }
    lanes.iter().sum::<i32>() + tail
}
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
/// Round half away from zero without std (`f32::round` lives in std): truncate, then look at
/// the exact fractional part. Saturates beyond the i32 range; NaN gives 0.
fn round_half_away_from_zero(v: f32) -> i32 {
    let truncated = v as i32;
    let fraction = v - truncated as f32;
    if fraction >= 0.5 {
        truncated.saturating_add(1)
    } else if fraction <= -0.5 {
        truncated.saturating_sub(1)
    } else {
        truncated
    }
}
