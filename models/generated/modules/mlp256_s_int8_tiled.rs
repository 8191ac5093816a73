//! mlp256_s.onnx compiled to int8 by tinylidar-compile 0.1.0: do not edit by hand.
//!
//! - Source model: `mlp256_s.onnx`, sha256 `62d2c20fd4a0249d80fcdd5db7caad276bceafaea92cee55ffced10288d17259`
//! - Input: 271 positions x 1 channels, channels-last (`[position][channel]`); output: 2 values
//! - Parameters: 135,938; multiply-accumulates per inference: 135,424
//! - RAM: 527 B of scratch (the caller's [`Scratch`]) + 1084 B input + 8 B output (f32), + a 0 B row buffer on the stack
//! - Flash: 141,848 B of constants plus code; the weight matrices (135,680 B, 256 B of them the zero padding of the kernel's packing) are in `mlp256_s_int8_tiled.weights.bin` (sha256 `538d7737faba9e378487adf3f38c6f996c4dd41b18547fdb02c90a217f7b84fe`), next to this file
//! - Input `scan` quantized `q = clamp(round(x / 3.9215688e-2) - 128, -128, 127)` (round half away from zero); output `controls`
//! - Calibration: percentile 99.99 + bias correction over 400 scans (bundled recorded scans); the output is int8 at scale 1.1414872e-2, zero point -70, then tanh in f32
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
//! | dense1 | Dense relu | 271 | 256 | 69632 | 69376 | 72448 | 4.5842137e-2 | -128 | 0..271 | 271..527 | no |
//! | dense2 | Dense relu | 256 | 256 | 65792 | 65536 | 68608 | 3.2785837e-2 | -128 | 271..527 | 0..256 | no |
//! | dense3 | Dense tanh | 256 | 2 | 514 | 512 | 536 | 1.1414872e-2 | -70 | 0..256 | 525..527 | no |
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
pub const WEIGHT_BYTES: usize = 141592;
/// Bytes of [`Scratch`], the only RAM the model needs besides its input and output.
pub const SCRATCH_BYTES: usize = core::mem::size_of::<Scratch>();
/// Bytes of the activation arena ([`Scratch`]).
pub const ARENA_BYTES: usize = 527;
/// The input quantization: `q = round(x / INPUT_QUANT_SCALE) + INPUT_ZERO_POINT`.
pub const INPUT_QUANT_SCALE: f32 = 0.039215688;
pub const INPUT_ZERO_POINT: i32 = -128;
/// The int8 output's real value is `OUTPUT_QUANT_SCALE * (q - OUTPUT_ZERO_POINT)` (before tanh).
pub const OUTPUT_QUANT_SCALE: f32 = 0.011414872;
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
pub const WEIGHTS_FILE: &str = "mlp256_s_int8_tiled.weights.bin";
/// sha256 of [`WEIGHTS_FILE`]'s bytes.
pub const WEIGHTS_SHA256: &str = "538d7737faba9e378487adf3f38c6f996c4dd41b18547fdb02c90a217f7b84fe";
/// Bytes of [`WEIGHTS_FILE`].
pub const WEIGHTS_LEN: usize = 135680;
/// Bytes aligned to a cache line: every layer's weights start on one.
#[repr(C, align(64))]
struct CacheAligned([u8; WEIGHTS_LEN]);
/// The weight matrices of every layer, one after another (each layer's `*_WEIGHT_AT`), in
/// flash. A file of another length does not compile.
static WEIGHTS: CacheAligned = CacheAligned(
    *include_bytes!("mlp256_s_int8_tiled.weights.bin"),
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
const DENSE1_IN_FEATURES: usize = 271;
const DENSE1_READ_AT: usize = 0;
const DENSE1_WRITE_AT: usize = 271;
const DENSE1_OUT_CHANNELS: usize = 256;
const DENSE1_ROW_LEN: usize = 271;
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
    -689, 310, -287, -740, -220, -294, 390, -415, 128, -141, -682, -141, -168, -167, -89, 87, -557,
    -2, -821, 421, -236, -56, -444, 719, -185, -864, 421, -175, 100, 410, 181, 268, 7, 111, 185,
    734, -176, 512, -510, -23, 418, -832, -141, -472, -239, -265, -556, -308, -507, -535, -250, 201,
    -308, 122, 326, -222, 276, 105, -160, 183, 380, 1, -138, -18, -529, -101, -17, -404, 433, 86,
    117, -68, 289, -217, 39, 724, 221, -133, 215, 621, 286, -387, 417, -148, 135, 146, -146, -135,
    -100, -198, -105, 118, -48, -390, -567, -180, 462, 106, -1024, 354, 58, -111, 516, -147, 41,
    502, 120, -392, -33, -266, -391, 106, 367, 239, 397, -152, 533, -385, -513, 113, -408, 253,
    -144, -171, 209, -9, 714, -48, 235, 61, 677, 455, 529, 516, 131, -182, 784, 112, -282, 703,
    -353, -92, -352, -29, -213, -286, -603, 603, -291, 501, -91, 352, -142, 33, -722, 252, -87,
    -114, -55, 628, -412, -109, -589, -231, -226, 302, -689, -342, -76, 501, 245, -618, 374, 373,
    -211, -286, -206, -83, -157, 25, 713, 329, 179, 86, 421, -291, 227, -315, 694, -82, -531, 234,
    500, -116, -758, -278, 123, 259, 121, -130, -491, 787, 125, 937, -344, 394, 673, -33, 319, 222,
    -277, 575, 514, -10, 297, 234, -475, 427, -381, -21, 18, 352, -244, 18, -30, -161, 484, -223,
    34, 202, -63, -70, -161, -162, 1137, 90, 107, 116, 540, 47, -560, -634, -285, 27, -431, 133,
    308, 351, -102, 376, 115, -677, 92, 3, 176, -586,
];
/// Requantization multipliers (Q31) and shifts per output channel: s_in s_w[c] / s_out.
const DENSE1_MULTIPLIER: [i32; DENSE1_OUT_CHANNELS] = [
    1586451992, 1584998082, 1610490020, 1614086581, 1618641027, 1622327158, 1624351332,
    1587673220, 1590601188, 1588223993, 1615862743, 1582681549, 1678796320, 1589203998,
    1621942164, 1721330477, 1650115152, 1601792399, 1581030762, 1554638315, 1623572365,
    1585505056, 1586169598, 1631789838, 1616581047, 1600424116, 1623975207, 1567386145,
    1595205018, 1661547149, 1612463496, 1625841924, 1597000452, 1590765544, 1581153728,
    1610757851, 1581907510, 1598210182, 1601759878, 1603505819, 1699199900, 1573353112,
    1597126484, 1583915150, 1584853764, 1653336246, 1562932546, 1619437842, 1618038571,
    1563419482, 1602793208, 1579090791, 1620741522, 1610704307, 1636766289, 1605936558,
    1620884745, 1630657523, 1617000643, 1635198501, 1565722766, 1612168948, 1578976695,
    1614866204, 1608227578, 1572422053, 1564115230, 1602192504, 1601603954, 1647607655,
    1611089300, 1644306300, 1696962424, 1640552610, 1631810971, 1662091243, 1647876910,
    1579295223, 1621656813, 1606495982, 1585634044, 1604393079, 1600013938, 1612234975,
    1599016304, 1647192878, 1596466541, 1572086005, 1595726665, 1574606204, 1656970146,
    1648558643, 1612865791, 1587188583, 1624776292, 1626978619, 1575580952, 1614044424,
    1630776875, 1666449579, 1608672248, 1580442759, 1649129783, 1573168499, 1612747533,
    1592013380, 1598334572, 1578738428, 1589166330, 1605484771, 1590950924, 1564130889,
    1604996302, 1601561469, 1589044788, 1595282981, 1592455750, 1611942178, 1599483969,
    1540104030, 1577622208, 1630070834, 1596518553, 1628134367, 1586577258, 1641408991,
    1636852354, 1633613194, 1693116318, 1585254963, 1617751359, 1566038886, 1587453568,
    1593817245, 1592125067, 1568808849, 1589966977, 1637541971, 1574737711, 1617313258,
    1565462818, 1611092257, 1564245752, 1614916792, 1641667406, 1591707991, 1597807669,
    1611684968, 1645321344, 1536280371, 1624946671, 1600707277, 1594173660, 1605676939,
    1640174405, 1599657961, 1595785028, 1604751355, 1610011515, 1588935400, 1615882233,
    1681303050, 1578288830, 1600530876, 1592003415, 1588248959, 1605178615, 1687576939,
    1642482944, 1586334939, 1617708545, 1616172074, 1571615712, 1582650889, 1670949934,
    1625558106, 1592018417, 1594759801, 1586757272, 1578045745, 1570700202, 1596295834,
    1621806934, 1626140743, 1588483393, 1633219002, 1574939843, 1702023298, 1607462518,
    1597823327, 1572271166, 1587270487, 1599239570, 1590393690, 1560636051, 1590963187,
    1601788786, 1601781449, 1633397483, 1609996732, 1594261696, 1630338994, 1602783353,
    1586504223, 1613095627, 1600481164, 1584740981, 1585369389, 1671503555, 1585387784,
    1613553327, 1568863817, 1588384626, 1577879199, 1597044908, 1617156458, 1592807785,
    1586682923, 1595229217, 1597539838, 1592025096, 1603047900, 1569135261, 1603855774,
    1566188569, 1603034760, 1640609220, 1644012737, 1577252325, 1587336515, 1609340841,
    1626467265, 1613065515, 1611089300, 1616231421, 1568522841, 1619548654, 1575610845,
    1579638608, 1595695568, 1575172745, 1636696101, 1626149284, 1625169827, 1665503300,
    1585080753, 1619104531, 1675360720, 1566765403, 1595394230, 1583547457, 1634016693,
    1656720600, 1618595805, 1577556619, 1585621343,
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
/// dense1: Dense 271 -> 256, relu (ONNX node `sequential_5_1/dense_18_1/MatMul`). Reads arena 0..271, writes 271..527.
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
const DENSE2_READ_AT: usize = 271;
const DENSE2_WRITE_AT: usize = 0;
const DENSE2_OUT_CHANNELS: usize = 256;
const DENSE2_ROW_LEN: usize = 256;
/// Blocks of `tiled::LANES` output channels (the last one zero-padded).
const DENSE2_BLOCKS: usize = DENSE2_OUT_CHANNELS.div_ceil(tiled::LANES);
/// Byte offset of the weights in [`WEIGHTS`]: int8, symmetric per output channel, packed
/// `[group][block][lane][tiled::GROUP]` (zero past the row and the channels).
const DENSE2_WEIGHT_AT: usize = 69632;
static DENSE2_WEIGHT: &[u8] = weights(
    DENSE2_WEIGHT_AT,
    tiled::packed_len(DENSE2_OUT_CHANNELS, DENSE2_ROW_LEN),
);
/// int32 biases at scale s_in * s_w[c], the input zero point folded in, minus
/// `128 * sum(w[c])` (the inputs' offset).
const DENSE2_BIAS: [i32; DENSE2_OUT_CHANNELS] = [
    -106, -272, -219, 72, -207, -50, -241, 439, -610, 151, 240, -47, 0, 252, 247, -110, 233, 533,
    200, -162, -63, -125, 73, 181, 164, 367, -62, 287, 281, 220, -169, -234, 633, -103, 151, 64,
    323, 110, -209, -293, -380, 15, -357, 145, -104, -290, 82, -29, -397, -149, -331, 129, -259,
    248, -293, 164, 305, 165, 191, 18, 157, 258, -254, 60, 31, -185, 123, -207, -164, -42, 27, -140,
    -479, -38, 55, -132, 28, 77, -234, -337, -138, -53, -113, -200, 6, 7, -84, -334, -18, 211, -171,
    311, -106, -4, -117, 101, 22, 326, -3, 159, -27, -199, 67, -26, -628, 283, 138, 285, -399, -97,
    639, -147, -53, 179, -177, 299, -213, -5, -158, -30, -108, -311, 82, 181, -323, 372, -140, 381,
    -15, 402, 21, -88, 213, 51, -32, 99, -175, -31, 289, -331, -29, -75, -82, 192, -255, 367, 198,
    -125, -46, 15, -150, 292, -401, -181, -279, -463, 72, 212, -222, 171, 7, 404, 56, 49, -16, 187,
    77, -129, 2, -96, 336, -108, 14, -16, -361, -204, -310, 163, -68, -160, 382, 81, -88, -467, -23,
    -52, -170, 141, 205, -68, -101, 259, 67, -138, -75, -227, 109, 52, 1, 82, -136, -147, 5, -97,
    -128, 152, -385, -292, 206, 273, 159, 413, 24, 189, 30, 39, 136, 82, -217, 85, -246, -378, -398,
    -329, 57, -88, -678, 133, 72, 294, 73, 6, 92, 20, 203, -163, -123, 67, -202, 142, 153, -280,
    145, 315, 54, -141, 99, 45, -340, -77, -12, 331, -3, 286, 108, 347,
];
/// Requantization multipliers (Q31) and shifts per output channel: s_in s_w[c] / s_out.
const DENSE2_MULTIPLIER: [i32; DENSE2_OUT_CHANNELS] = [
    1389825581, 1318453573, 1397772985, 1410775494, 1417408429, 1326661742, 1583842173,
    1617110111, 1380043430, 1408857615, 1342028937, 1563561441, 1309312147, 1377808231,
    1373205571, 1303478598, 1352539689, 1421657884, 1380266163, 1329724246, 1311866366,
    1333444298, 1306909339, 1408108164, 1339797765, 1303814441, 1310876106, 1349948332,
    1344277201, 1328145431, 1455452989, 1503713800, 1338754887, 1345937359, 1317587968,
    1318865122, 1397305328, 1378372713, 1368727298, 1339974322, 1323734631, 1311318976,
    1325605172, 1355231717, 1327457905, 1335207991, 1339894858, 1374568543, 1365191052,
    1408119350, 1294576459, 1360510807, 1433478363, 1346583453, 1497549508, 1401887495,
    1387000396, 1420443281, 1362559874, 1328043864, 1364277929, 1324536880, 1337645609,
    1375845250, 1331227175, 1430846201, 1350129543, 1357742446, 1418733279, 1335478599,
    1348492205, 1369443013, 1437786433, 1482776504, 1345886441, 1351445982, 1333338614,
    1381690791, 1397032393, 1323901703, 1326414311, 1313084012, 1362171233, 1382130797,
    1326768947, 1463106877, 1433792909, 1330522735, 1334669729, 1354187497, 1382853134,
    1429851377, 1543968504, 1356075846, 1381577590, 1402870328, 1346771196, 1377884742,
    1397084475, 1318661898, 1342556551, 1404130300, 1395230578, 1335962543, 1343387703,
    1353282160, 1306873992, 1367513858, 1333609311, 1340258532, 1472468082, 1434900307,
    1323100439, 1353328961, 1398563600, 1469362714, 1398910182, 1311906277, 1314431324,
    1456644594, 1379443153, 1321203410, 1359848605, 1549993107, 1439050611, 1425551541,
    1348840845, 1305903867, 1346077853, 1318419747, 1293437920, 1335960127, 1383130632,
    1327087609, 1314731641, 1397041431, 1303944287, 1393355295, 1335451485, 1462330133,
    1326740132, 1336911550, 1426704487, 1449893448, 1340136741, 1353544803, 1292315130,
    1522432810, 1404164663, 1415604108, 1364800084, 1375514060, 1347896939, 1317818307,
    1330688107, 1331922218, 1383236853, 1396548360, 1307591855, 1344546377, 1359876525,
    1329515115, 1341428481, 1355674766, 1408145569, 1497069770, 1342470733, 1316606657,
    1550966186, 1379830004, 1428904071, 1359456296, 1358726979, 1306957483, 1391646367,
    1386986973, 1316552875, 1369902259, 1389868445, 1328507405, 1328490313, 1315184086,
    1349404790, 1452963648, 1386180697, 1364075242, 1360582933, 1309093531, 1442635897,
    1443271968, 1340613078, 1427781191, 1332987468, 1323957453, 1540992533, 1455109450,
    1334395094, 1308084121, 1360911350, 1423930399, 1339131894, 1403663627, 1392476356,
    1337315582, 1356933665, 1412009964, 1463208087, 1336078250, 1325542621, 1425335251,
    1290491659, 1359580682, 1365686987, 1333655128, 1313578068, 1467252260, 1314270874,
    1538491380, 1390873202, 1344381006, 1335893191, 1466217883, 1337345650, 1323813022,
    1305674154, 1383181371, 1341524948, 1339796423, 1357864685, 1331034778, 1341492106,
    1366061757, 1336128004, 1349288905, 1469772474, 1302960112, 1347247086, 1334025245,
    1367260253, 1317223846, 1331300912, 1308061839, 1509986998, 1309940523, 1370969119,
    1464471192, 1384646537, 1326393192, 1382197554, 1382312903, 1356558626, 1362049889,
    1309154561, 1366881456, 1373077068, 1358712751,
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
/// dense2: Dense 256 -> 256, relu (ONNX node `sequential_5_1/dense_19_1/MatMul`). Reads arena 271..527, writes 0..256.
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
const DENSE3_WRITE_AT: usize = 525;
const DENSE3_OUT_CHANNELS: usize = 2;
const DENSE3_ROW_LEN: usize = 256;
/// Output channels of the narrower last block.
const DENSE3_LAST_LANES: usize = 2;
/// Byte offset of the weights in [`WEIGHTS`]: offset-binary (`w + VALUE_OFFSET`), symmetric per
/// output channel, in blocks of [`CHANNEL_BLOCK`] output channels, `[row][lane]` inside a block.
const DENSE3_WEIGHT_AT: usize = 135168;
static DENSE3_WEIGHT: &[u8] = weights(
    DENSE3_WEIGHT_AT,
    DENSE3_OUT_CHANNELS * DENSE3_ROW_LEN,
);
/// int32 biases at scale s_in * s_w[c], the input zero point folded in, minus
/// `VALUE_OFFSET * sum(w[c])` (the weights' offset).
static DENSE3_BIAS: [i32; DENSE3_OUT_CHANNELS] = [397, -100];
/// Requantization multipliers (Q31) and shifts per output channel: s_in s_w[c] / s_out.
const DENSE3_MULTIPLIER: [i32; DENSE3_OUT_CHANNELS] = [1938277228, 1989716236];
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
/// dense3: Dense 256 -> 2, tanh (ONNX node `sequential_5_1/dense_20_1/MatMul`). Reads arena 0..256, writes 525..527.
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
