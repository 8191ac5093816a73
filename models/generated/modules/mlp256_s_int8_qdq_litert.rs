//! mlp256_s_int8_qdq.onnx compiled to int8 by tinylidar-compile 0.1.0: do not edit by hand.
//!
//! - Source model: `mlp256_s_int8_qdq.onnx`, sha256 `aec266d99827c5a47a2ef1694de99bdb4b16a87e26c8521f56dbfa138c52183f`
//! - Input: 271 positions x 1 channels, channels-last (`[position][channel]`); output: 2 values
//! - Parameters: 135,938; multiply-accumulates per inference: 135,424
//! - RAM: 527 B of scratch (the caller's [`Scratch`]) + 1084 B input + 8 B output (f32), + a 0 B row buffer on the stack
//! - Flash: 143,904 B of constants plus code; the weight matrices (135,424 B) are in `mlp256_s_int8_qdq_litert.weights.bin` (sha256 `70ac4e1ed2b4ae90ef0c9eb0d213facbc1630b6ec75897d93902d7e751ce73ae`), next to this file
//! - Input `serving_default_scan:0` quantized `q = clamp(round(x / 3.9215688e-2) - 128, -128, 127)` (round half away from zero); output `StatefulPartitionedCall_1:0_prequant`
//! - Scales: the pre-quantized model's own scales and zero points, integer results as LiteRT's reference kernels (BUILTIN_REF); the output is int8 at scale 1.1414865e-2, zero point -70, then tanh by the model's own int8 table (`TANH_INT8`, output scale 7.8125e-3, zero point 0), dequantized to f32
//!
//! Scheme: TensorFlow Lite int8. Weights symmetric per output channel in [-127, 127]; activations
//! asymmetric per tensor; int32 bias at scale s_in * s_w[c] with the input zero point folded in, so
//! `acc = bias[c] + sum(x * w)` over raw int8 values. Requantization, gemmlowp's rounding:
//! `y = clamp(zero_point + rounding_divide_by_pot(saturating_rounding_doubling_high_mul(acc << max(shift, 0),
//! multiplier[c]), max(-shift, 0)))`, where the high multiply rounds to nearest with ties toward +infinity
//! (`(a*b + 2^30) / 2^31`, truncating division, negative products nudged by `1 - 2^30`) and the
//! division by 2^n rounds to nearest with ties away from zero. ReLU is the clamp at the zero point.
//!
//! Dense layers are requantized as LiteRT's reference FULLY_CONNECTED does it instead:
//! `y = clamp(zero_point + round(f64(acc) * f64(s_in s_w[c] / s_out)))`, ties away from zero, reproduced
//! exactly in integers by `requantize_f64` (the factor stored as its f64 mantissa and shift).
//!
//! Layers:
//!
//! | layer | op | input | output | params | MACs | flash B | output scale | zero point | reads | writes | in place |
//! |---|---|---|---|---|---|---|---|---|---|---|---|
//! | dense1 | Dense relu | 271 | 256 | 69632 | 69376 | 73472 | 4.8260044e-2 | -128 | 0..271 | 271..527 | no |
//! | dense2 | Dense relu | 256 | 256 | 65792 | 65536 | 69632 | 3.3951603e-2 | -128 | 271..527 | 0..256 | no |
//! | dense3 | Dense tanh | 256 | 2 | 514 | 512 | 544 | 1.1414865e-2 | -70 | 0..256 | 525..527 | no |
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
pub const WEIGHT_BYTES: usize = 143904;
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
pub const WEIGHTS_FILE: &str = "mlp256_s_int8_qdq_litert.weights.bin";
/// sha256 of [`WEIGHTS_FILE`]'s bytes.
pub const WEIGHTS_SHA256: &str = "70ac4e1ed2b4ae90ef0c9eb0d213facbc1630b6ec75897d93902d7e751ce73ae";
/// Bytes of [`WEIGHTS_FILE`].
pub const WEIGHTS_LEN: usize = 135424;
/// The weight matrices of every layer, one after another (each layer's `*_WEIGHT_AT`), in
/// flash. A file of another length does not compile.
static WEIGHTS: [u8; WEIGHTS_LEN] = *include_bytes!(
    "mlp256_s_int8_qdq_litert.weights.bin"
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
/// Requantization factors s_in s_w[c] / s_out per output channel as the exact f64
/// values `mantissa * 2^-shift` (see [`requantize_f64`]).
static DENSE1_SCALE_MANTISSA: [u64; DENSE1_OUT_CHANNELS] = [
    6320682555097330, 6314889940195022, 6416453962651465, 6430783246359947,
    6448928902652056, 6463615044245015, 6471679683428934, 6325548124761846,
    6337213625777642, 6327742495371773, 6437859764384525, 6305660495935853,
    6688597362657762, 6331646991785063, 6462081166100979, 6858060359613023,
    6574326930979701, 6381801229791081, 6299083491698227, 6193931695107382,
    6468576154101097, 6316909808171952, 6319557449371087, 6501315901847260,
    6440721607565663, 6376349767536280, 6470181142068080, 6244721122697506,
    6355556033788454, 6619873863218037, 6424316615037691, 6477618444286377,
    6362709332971550, 6337868446907960, 6299573407840363, 6417521046252236,
    6302576598154228, 6367529095694905, 6381671661586081, 6388627772793892,
    6769888541725873, 6268494488903742, 6363211464297997, 6310575362594191,
    6314314954019299, 6587160290866824, 6226977258717870, 6452103541802839,
    6446528618935193, 6228917291740206, 6385788614955044, 6291354333826243,
    6457297612673971, 6417307716783399, 6521142891008287, 6398312232668598,
    6457868236283868, 6496804572527726, 6442393342789766, 6514896569260189,
    6238093948952893, 6423143084830791, 6290899754467288, 6433889393227279,
    6407440029144046, 6264784999182825, 6231689266065350, 6383395311343501,
    6381050432212615, 6564336655240669, 6418841594927435, 6551183519278582,
    6760974074719262, 6536228207374225, 6501400099367681, 6622041622176432,
    6565409410177013, 6292168824865752, 6460944281447009, 6400541067548542,
    6317423718426126, 6392162759881812, 6374715550378271, 6423406147550033,
    6370740816655200, 6562684115306195, 6360582145875327, 6263446127731162,
    6357634360147439, 6273487009233763, 6601638338069935, 6568125543659599,
    6425919421721761, 6323617253127744, 6473372795225580, 6482147223869211,
    6277370565331093, 6430615287575688, 6497280092202641, 6639405942929301,
    6409211667125540, 6296740793850253, 6570401057993870, 6267758960305663,
    6425448264612671, 6342840026922021, 6368024683172614, 6289950460143788,
    6331496919520687, 6396512238009242, 6338607029302116, 6231751650756646,
    6394566097394752, 6380881164658609, 6331012674714122, 6355866648475187,
    6344602503515283, 6422239597448453, 6372604068519017, 6136024741373926,
    6285503260541880, 6494467109758742, 6360789367752010, 6486751912097398,
    6321181632627699, 6539640170105883, 6521485788682125, 6508580446458891,
    6745650562259284, 6315913398137544, 6445384317919321, 6239353421706543,
    6324672994057370, 6350026917861970, 6343285008636162, 6250389404473804,
    6334686827651857, 6524233332638650, 6274010953389334, 6443638855332776,
    6237058275826060, 6418853373855162, 6232209283911679, 6434090943768390,
    6540669735640561, 6341623307313456, 6365925416497670, 6421214830736183,
    6555227617798268, 6120790661513358, 6474051610467935, 6377477927058600,
    6351446933037976, 6397277868311513, 6534721377138303, 6373297280228594,
    6357866884905906, 6393590191419721, 6414547521385981, 6330576854388214,
    6437937418056208, 6698584584600717, 6288159190616082, 6376775117704208,
    6342800327573015, 6327841961872581, 6395292464604599, 6723580778007674,
    6543918974666950, 6320216196810648, 6445213741595567, 6439092189230061,
    6261572405709365, 6305538344092756, 6657336088469660, 6476487667224562,
    6342860094724816, 6353782214524048, 6321898838449314, 6287190701002954,
    6257924864423162, 6359902021863224, 6461542389221603, 6478808988499994,
    6328775987215693, 6507009922761926, 6274816283040611, 6781137417705390,
    6404391904402185, 6365987801188966, 6264183837612153, 6323943573051446,
    6371630343826898, 6336386919553822, 6217827649413298, 6338655890039355,
    6381786833323859, 6381757604132832, 6507721020991385, 6414488626747345,
    6351797683330298, 6495535502129261, 6385749351862620, 6320890649487178,
    6426835124288408, 6376577057215758, 6313865609739334, 6316369286266247,
    6659541801750731, 6316442577372105, 6428658676803218, 6250608405278215,
    6328382483778287, 6286527154740986, 6362886453144041, 6443014135906650,
    6346005068427990, 6321602620229803, 6355652446493184, 6364858332896898,
    6342886706376348, 6386803347765917, 6251689885346208, 6390022048831532,
    6239949784454807, 6386750996976018, 6536453752027373, 6550013915380925,
    6284029585806228, 6324206635770688, 6411875449818227, 6480109905628980,
    6426715153728223, 6418841594927435, 6439328640297770, 6249249902280339,
    6452545033464319, 6277489663378113, 6293536925508443, 6357510463278011,
    6275744200791568, 6520863250538911, 6478843016513428, 6474940701383051,
    6635635813543418, 6315219313914802, 6450775576765738, 6674909376125541,
    6242247984131367, 6356309885162997, 6309110412990188, 6510188051965369,
    6600644109318439, 6448748728683487, 6285241942848969, 6317373112662557,
];
static DENSE1_SCALE_SHIFT: [u32; DENSE1_OUT_CHANNELS] = [
    63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63,
    63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63,
    63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63,
    63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63,
    63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63,
    63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63,
    63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63,
    63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63,
    63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63,
    63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63,
    63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63,
    63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63,
    63, 63, 63, 63,
];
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
        arena[DENSE1_WRITE_AT + c] = requantize_f64(
            acc,
            DENSE1_SCALE_MANTISSA[c],
            DENSE1_SCALE_SHIFT[c],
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
/// Requantization factors s_in s_w[c] / s_out per output channel as the exact f64
/// values `mantissa * 2^-shift` (see [`requantize_f64`]).
static DENSE2_SCALE_MANTISSA: [u64; DENSE2_OUT_CHANNELS] = [
    5926101056006489, 5621776731338328, 5959988130132935, 6015429750626419,
    6043712032195149, 5656775682754800, 6753371718975256, 6895223451593335,
    5884390776637285, 6007252072493328, 5722300130080449, 6666896359418748,
    5582798449703024, 5874860072810840, 5855234713670423, 5557924678714870,
    5767117102962140, 6061831358506558, 5885340489257352, 5669833945107768,
    5593689428937479, 5685695939213346, 5572553076636971, 6004056474585310,
    5712786596630823, 5559356688141592, 5589467042495672, 5756067774697019,
    5731886542240573, 5663102012702853, 6205930884232236, 6411710982259636,
    5708339850598579, 5738965316257236, 5618085863450059, 5623531543849251,
    5957994077038332, 5877266978076963, 5836139728391753, 5713539422263363,
    5644294726626888, 5591355402381855, 5652270557441371, 5778595690647741,
    5660170457033921, 5693216182696227, 5713200593494130, 5861046313877828,
    5821061466596989, 6004104170076474, 5519966699026556, 5801105291529855,
    6112232901057713, 5741720207826895, 6385426950988732, 5977532058038937,
    5914054701194067, 6056652391293958, 5809842342383323, 5662668937643080,
    5817167988262253, 5647715447253202, 5703609984130783, 5866490086457374,
    5676242311300623, 6101009579640824, 5756840441653883, 5789301229812548,
    6049361086168666, 5694370032018477, 5749858966439196, 5839191476698419,
    6130602151742823, 6322436088153739, 5738748206381455, 5762453628618045,
    5685245312212824, 5891414987012056, 5956830307053920, 5645007106482920,
    5655720658490243, 5598881369323676, 5808185210238306, 5893291136852500,
    5657232796342120, 6238566428670527, 6113574098269257, 5673238640049051,
    5690921075661393, 5774143221156557, 5896371120889936, 6096767733438623,
    6583353700222959, 5782194983192975, 5890932308641471, 5981722774674610,
    5742520728950599, 5875186309970405, 5957052377260781, 5622665012165775,
    5724549831007693, 5987095194799373, 5949147517337150, 5696433529748216,
    5728093796783176, 5770282938883671, 5572402358884892, 5830965721510234,
    5686399543099004, 5714751269302869, 6278481831316230, 6118295951894537,
    5641590583059828, 5770482496818703, 5963359247448439, 6265240799841121,
    5964837044546678, 5593859606449953, 5604626195843451, 6211011789515002,
    5881831245799436, 5633501809322267, 5798281718452920, 6609042110200201,
    6135992505372265, 6078433586635009, 5751345539507810, 5568265824327181,
    5739564371626261, 5621632500173047, 5515112061153874, 5696423227522124,
    5897554350634743, 5658591545494413, 5605906724390234, 5956868845010780,
    5559910337403029, 5941151463634413, 5694254418147894, 6235254453764068,
    5657109932756881, 5700480015218607, 6083349656300311, 6182225461995646,
    5714231960795070, 5771402829016213, 5510324578532751, 6491527288121729,
    5987241715348230, 6036018558688359, 5819394413789810, 5865077918354977,
    5747320803181389, 5619068009004117, 5673943770190426, 5679205918339617,
    5898007267018841, 5954766427760252, 5575463264725861, 5733034286539955,
    5798400766398866, 5668942230204957, 5719739836114741, 5780484813661782,
    6004215968307764, 6383381386763671, 5724183911199480, 5613901633401184,
    6613191236367579, 5883480746665867, 6092728497682888, 5796608942186800,
    5793499196162878, 5572758358030943, 5933864737276273, 5913997466604669,
    5613672313479665, 5841149662783667, 5926283825128631, 5664645438796934,
    5664572560086435, 5607835911616854, 5753750155390356, 6195316538846535,
    5910559575601536, 5816303745962353, 5801412832056883, 5581866289023706,
    6151279864200294, 6153992020609869, 5716263025590817, 6087940633497836,
    5683748055354190, 5645244820810883, 6570664410189640, 6204466060307593,
    5689750055962324, 5577562247901026, 5802813171677472, 6071521174491528,
    5709947379432786, 5985105338907992, 5937403742720675, 5702202776359467,
    5785852655019394, 6020693425031328, 6238997977474583, 5696926891908821,
    5652003844254780, 6077511346617853, 5502549450345087, 5797139316048549,
    5823176093893256, 5686594903830813, 5600987983777427, 6256241996132142,
    5603942051718188, 6559999698365269, 5930568024926987, 5732329156398579,
    5696137817702996, 6251831498673183, 5702330981839717, 5644628976628968,
    5567286349720628, 5897770697382665, 5720151162030543, 5712780873171883,
    5789822446139993, 5675421948852594, 5720011128068484, 5824774083629230,
    5697139041453520, 5753256030101893, 6266987981073457, 5555713897308416,
    5744549885926699, 5688173052242463, 5829884369334554, 5616533279821673,
    5676556719978379, 5577467238482627, 6438459376832517, 5585477791614678,
    5845698667948967, 6244383752336872, 5904018043597349, 5655630609402924,
    5893575783543770, 5894067619448658, 5784253520591632, 5807667809550154,
    5582126515623499, 5828269209221761, 5854686787867925, 5793438527498117,
];
static DENSE2_SCALE_SHIFT: [u32; DENSE2_OUT_CHANNELS] = [
    62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62,
    62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62,
    62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62,
    62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62,
    62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62,
    62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62,
    62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62,
    62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62,
    62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62,
    62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62,
    62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62,
    62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62,
    62, 62, 62, 62,
];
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
        arena[DENSE2_WRITE_AT + c] = requantize_f64(
            acc,
            DENSE2_SCALE_MANTISSA[c],
            DENSE2_SCALE_SHIFT[c],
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
/// Requantization factors s_in s_w[c] / s_out per output channel as the exact f64
/// values `mantissa * 2^-shift` (see [`requantize_f64`]).
static DENSE3_SCALE_MANTISSA: [u64; DENSE3_OUT_CHANNELS] = [
    8418797399089067, 8642219821705066,
];
static DENSE3_SCALE_SHIFT: [u32; DENSE3_OUT_CHANNELS] = [61, 61];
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
        arena[DENSE3_WRITE_AT + c] = requantize_f64(
            acc,
            DENSE3_SCALE_MANTISSA[c],
            DENSE3_SCALE_SHIFT[c],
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
/// Significant bits of an f64, whose product [`requantize_f64`] reproduces.
const F64_SIGNIFICANT_BITS: u32 = 53;
/// `round(f64(acc) * mantissa * 2^-shift)` plus the zero point, clamped: what LiteRT's reference
/// FULLY_CONNECTED computes in f64, done in integers. The exact product (at most 84 bits) is
/// rounded to 53 significant bits with ties to even, as the f64 multiply rounds it, then to an
/// integer with ties away from zero, as C's `round` does.
#[inline(always)]
fn requantize_f64(
    acc: i32,
    mantissa: u64,
    shift: u32,
    zero_point: i32,
    min: i32,
    max: i32,
) -> i8 {
    let exact = acc.unsigned_abs() as u128 * mantissa as u128;
    let width = 128 - exact.leading_zeros();
    let product = if width > F64_SIGNIFICANT_BITS {
        let dropped = width - F64_SIGNIFICANT_BITS;
        let half = 1u128 << (dropped - 1);
        let low = exact & ((1u128 << dropped) - 1);
        let kept = exact >> dropped;
        let kept = if low > half || (low == half && kept & 1 == 1) {
            kept + 1
        } else {
            kept
        };
        kept << dropped
    } else {
        exact
    };
    let magnitude = (product + (1u128 << (shift - 1))) >> shift;
    let magnitude = if magnitude > 1 << 16 { 1 << 16 } else { magnitude as i32 };
    let y = if acc < 0 { -magnitude } else { magnitude } + zero_point;
    (if y < min { min } else if y > max { max } else { y }) as i8
}
