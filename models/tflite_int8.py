#!/usr/bin/env python3
"""TensorFlow Lite / LiteRT int8 references for the committed models (issue 5, items 5 and 6).

For each model (default: the six tinylidarnet_{l,m,s}, mlp256_{l,m,s}):
  1. rebuild the Keras model (make_models.keras_model) and load the weights from the committed
     models/<name>.onnx (tf2onnx layout); check Keras == onnxruntime on the recorded scans (<= 1e-5);
  2. quantize it with tf.lite.TFLiteConverter, full integer int8 (optimizations DEFAULT,
     TFLITE_BUILTINS_INT8, int8 input and output), representative dataset = the 400 scans of
     models/data/recorded_scans.mcap, clipped to [0, 10] m and decimated as the model's metadata says;
     write models/quantized/<name>_int8.tflite and check that a second conversion is byte-identical;
  3. run LiteRT (ai_edge_litert) on all scans with the default resolver (XNNPACK) and with the
     reference kernels (BUILTIN_REF), one thread, and compare both with fp32 onnxruntime in physical
     units (steering degrees, speed m/s, from the tinylidar.output.* metadata);
  4. write the fixtures of item 6: <name>_int8_qdq.onnx (tf2onnx --tflite, QuantizeLinear /
     DequantizeLinear kept), <name>_int8_litert_ref.bin (int8 input, BUILTIN_REF int8 output and the
     int8 input of TANH for every scan; format in models/quantized/README.md) and
     <name>_int8_params.json (every tensor's scales / zero points, the ops, the TANH lookup table);
  5. write models/quantized/tflite_int8_report.json and print the accuracy table;
  6. (with tinylidarnet_l, or alone with --floatio) the float-I/O fixture of issue 10 item 6: the same
     conversion with float input and output (QUANTIZE ... TANH, DEQUANTIZE, as the paper's
     TLN_L_int8.tflite), <name>_int8_floatio.tflite, its QDQ export and <name>_int8_floatio_litert_ref.bin
     (float inputs, BUILTIN_REF float outputs, the int8 values in between), plus measurements of how
     QUANTIZE and DEQUANTIZE compute (models/quantized/FLOATIO.md).

Input quantization (documented, and checked against TFLite's own QUANTIZE kernel on a float-input
conversion of the same model): q = clamp(round_half_away_from_zero(x / s) + z, -128, 127), with
x / s computed in float32 (TFLite's AffineQuantize: TfLiteRound = std::round on float).

Run (from the repository root):
    /opt/tlvenv/bin/python models/tflite_int8.py [--models NAME ...] [--out models/quantized] [--floatio]
Needs: tensorflow-cpu 2.21, keras 3.15.1 (3.16 names the tensors differently), tf2onnx 1.17, onnx, onnxruntime, numpy, mcap, mcap-ros2-support,
ai-edge-litert 2.3.0 (all in /opt/tlvenv).
"""
import argparse
import hashlib
import json
import math
import os
import struct
import subprocess
import sys
import tempfile
import time

# Same pinning as train.py / make_models.py: tf2onnx and the converter iterate Python sets.
# (Only when run as a script; litert_bench.py imports this module for its --fp32 conversion.)
if __name__ == "__main__" and os.environ.get("PYTHONHASHSEED") != "0":
    os.environ["PYTHONHASHSEED"] = "0"
    os.execv(sys.executable, [sys.executable] + sys.argv)
os.environ.setdefault("TF_CPP_MIN_LOG_LEVEL", "3")

import numpy as np  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)

SCANS_PATH = os.path.join(HERE, "data", "recorded_scans.mcap")
SCAN_TOPIC = "/scan"
HOKUYO_BEAMS = 1081
EXPECTED_SCANS = 400
RANGE_MAX_M = 10.0
ALL_MODELS = ["tinylidarnet_l", "tinylidarnet_m", "tinylidarnet_s", "mlp256_l", "mlp256_m", "mlp256_s"]
# Models that get the item-6 fixtures (QDQ ONNX, LiteRT reference rows, params JSON): the three CNNs and
# the smallest MLP (a Gemm-only chain); the larger MLPs would add ~1.6 MB for no new op.
FIXTURE_MODELS = {"tinylidarnet_l", "tinylidarnet_m", "tinylidarnet_s", "mlp256_s"}
KERAS_ONNX_TOLERANCE = 1e-5
# Issue 5 item 7: accuracy targets of int8 vs fp32 for TinyLidarNet L/M/S (only reported here).
TARGET_STEER_MAE_DEG = 0.5
TARGET_STEER_MAX_DEG = 2.0
TARGET_SPEED_MAE_M_S = 0.05
SEED = 20261212

# TensorFlow Lite Micro's Python interpreter (pip package tflite-micro) lives in its own venv; it runs
# this same file in --tflm-worker mode (numpy + tflite_micro only).
TFLM_PYTHON = os.environ.get("TINYLIDAR_TFLM_PYTHON", "/opt/tflmvenv/bin/python")

REF_MAGIC = b"TLI8REF\0"
REF_VERSION = 1


class ReferenceError(Exception):
    """A check failed or an input is malformed; the message names the culprit."""


# ---------------------------------------------------------------------------------------------
# Inputs


def load_scans(path=SCANS_PATH):
    """All /scan ranges of `path` as float32 [n, 1081] in metres, clipped to [0, RANGE_MAX_M]."""
    from mcap_ros2.reader import read_ros2_messages
    if not os.path.exists(path):
        raise ReferenceError(f"{path}: recorded scans not found")
    rows = []
    for i, m in enumerate(read_ros2_messages(path, topics=[SCAN_TOPIC])):
        ranges = np.asarray(m.ros_msg.ranges, dtype=np.float32)
        if ranges.shape != (HOKUYO_BEAMS,):
            raise ReferenceError(f"{path}: message {i} on {SCAN_TOPIC} has {ranges.size} ranges, want {HOKUYO_BEAMS}")
        if not np.all(np.isfinite(ranges)):
            beam = int(np.argwhere(~np.isfinite(ranges))[0][0])
            raise ReferenceError(f"{path}: message {i} on {SCAN_TOPIC}: beam {beam} is {ranges[beam]}, not finite")
        rows.append(ranges)
    if len(rows) != EXPECTED_SCANS:
        raise ReferenceError(f"{path}: {len(rows)} messages on {SCAN_TOPIC}, want {EXPECTED_SCANS}")
    return np.clip(np.stack(rows), 0.0, RANGE_MAX_M).astype(np.float32)


def onnx_metadata(path):
    import onnx
    proto = onnx.load(path)
    return proto, {p.key: p.value for p in proto.metadata_props}


def meta_float(meta, key, path):
    if key not in meta:
        raise ReferenceError(f"{path}: metadata_props has no {key}")
    try:
        return float(meta[key])
    except ValueError:
        raise ReferenceError(f"{path}: metadata {key} = {meta[key]!r} is not a number") from None


def model_inputs(scans, decimation, beams, path):
    """[n, beams, 1] float32: every `decimation`-th beam, first beam kept."""
    x = scans[:, ::decimation]
    if x.shape[1] != beams:
        raise ReferenceError(f"{path}: decimation {decimation} gives {x.shape[1]} beams, metadata says {beams}")
    return np.ascontiguousarray(x[:, :, None], dtype=np.float32)


# ---------------------------------------------------------------------------------------------
# Keras model from the ONNX weights


def onnx_layers(proto, path):
    """[(op, weight, bias)] for every Conv / MatMul in graph order, bias from the Add that follows."""
    from onnx import numpy_helper
    inits = {i.name: numpy_helper.to_array(i) for i in proto.graph.initializer}
    layers = []
    for node in proto.graph.node:
        if node.op_type in ("Conv", "MatMul"):
            if len(node.input) != 2 or node.input[1] not in inits:
                raise ReferenceError(f"{path}: node {node.name} ({node.op_type}) has no constant weight as its 2nd input")
            layers.append([node.op_type, inits[node.input[1]], None, node.name])
        elif node.op_type == "Add":
            consts = [n for n in node.input if n in inits]
            if len(consts) != 1 or not layers or layers[-1][2] is not None:
                raise ReferenceError(f"{path}: node {node.name} (Add) is not a bias add after a Conv/MatMul")
            layers[-1][2] = inits[consts[0]].reshape(-1)
    for op, w, b, name in layers:
        if b is None:
            raise ReferenceError(f"{path}: node {name} ({op}) has no bias Add after it")
    return layers


def keras_from_onnx(kind, beams, proto, path):
    import make_models
    import tensorflow as tf
    model = make_models.keras_model(kind, beams)
    keras_layers = [l for l in model.layers if l.get_weights()]
    layers = onnx_layers(proto, path)
    if len(layers) != len(keras_layers):
        raise ReferenceError(f"{path}: {len(layers)} Conv/MatMul layers, the {kind} architecture has {len(keras_layers)}")
    for klayer, (op, w, b, name) in zip(keras_layers, layers):
        kernel, bias = klayer.get_weights()
        if op == "Conv":
            if w.ndim != 4 or w.shape[2] != 1:
                raise ReferenceError(f"{path}: node {name} (Conv) weight shape {list(w.shape)}, want [out, in, 1, k]")
            w = np.transpose(w[:, :, 0, :], (2, 1, 0))  # [out, in, k] -> Keras Conv1D [k, in, out]
        if w.shape != kernel.shape or b.shape != bias.shape:
            raise ReferenceError(f"{path}: node {name} ({op}) weight {list(w.shape)} / bias {list(b.shape)} do not fit "
                                 f"Keras layer {klayer.name} {list(kernel.shape)} / {list(bias.shape)}")
        klayer.set_weights([w.astype(np.float32), b.astype(np.float32)])
    # A batch-1 functional wrapper: static shapes, so the converter emits a plain RESHAPE for Flatten.
    inp = tf.keras.Input((beams, 1), batch_size=1, name="scan")
    return model, tf.keras.Model(inp, model(inp))


def run_onnx(path, x):
    import onnxruntime as ort
    opts = ort.SessionOptions()
    opts.intra_op_num_threads = 1
    sess = ort.InferenceSession(path, opts, providers=["CPUExecutionProvider"])
    name = sess.get_inputs()[0].name
    return np.concatenate([sess.run(None, {name: x[i:i + 1]})[0] for i in range(len(x))])


# ---------------------------------------------------------------------------------------------
# Conversion


def convert(fixed_model, x, int8_io=True):
    import tensorflow as tf

    def representative():
        for i in range(len(x)):
            yield [x[i:i + 1]]

    import contextlib
    import io
    conv = tf.lite.TFLiteConverter.from_keras_model(fixed_model)
    conv.optimizations = [tf.lite.Optimize.DEFAULT]
    conv.representative_dataset = representative
    conv.target_spec.supported_ops = [tf.lite.OpsSet.TFLITE_BUILTINS_INT8]
    if int8_io:
        conv.inference_input_type = tf.int8
        conv.inference_output_type = tf.int8
    with contextlib.redirect_stdout(io.StringIO()):  # Keras prints the exported signature
        return conv.convert()


def sha256_bytes(data):
    return hashlib.sha256(data).hexdigest()


def sha256(path):
    with open(path, "rb") as f:
        return sha256_bytes(f.read())


# ---------------------------------------------------------------------------------------------
# LiteRT


def interpreter(content, resolver, preserve=False):
    from ai_edge_litert.interpreter import Interpreter, OpResolverType
    kind = {"default": OpResolverType.AUTO, "ref": OpResolverType.BUILTIN_REF}[resolver]
    it = Interpreter(model_content=content, num_threads=1, experimental_op_resolver_type=kind,
                     experimental_preserve_all_tensors=preserve)
    it.allocate_tensors()
    return it


def quantize_input(x, scale, zero_point):
    """TFLite AffineQuantize: round half away from zero of float32 x / scale, plus z, clamped."""
    v = np.asarray(x, dtype=np.float32) / np.float32(scale)
    r = np.sign(v) * np.floor(np.abs(v) + np.float32(0.5))
    return np.clip(r + zero_point, -128, 127).astype(np.int8)


def find_op(it, name, last=True):
    ops = [op for op in it._get_ops_details() if op["op_name"] == name]
    if not ops:
        return None
    return ops[-1] if last else ops[0]


def run_litert(content, xq, resolver, want_pretanh=False):
    """Int8 outputs [n, 2] (and the int8 TANH input [n, 2] if asked) for int8 inputs xq [n, beams, 1]."""
    it = interpreter(content, resolver, preserve=want_pretanh)
    inp, out = it.get_input_details()[0], it.get_output_details()[0]
    tanh = find_op(it, "TANH") if want_pretanh else None
    outs, pre = [], []
    for i in range(len(xq)):
        it.set_tensor(inp["index"], xq[i:i + 1])
        it.invoke()
        outs.append(it.get_tensor(out["index"]).reshape(-1).copy())
        if tanh is not None:
            pre.append(it.get_tensor(int(tanh["inputs"][0])).reshape(-1).copy())
    return np.stack(outs), (np.stack(pre) if pre else None)


def run_tflm(tflite_path, xq, pre_tensor):
    """Int8 outputs [n, 2] and pre-TANH values [n, 2] of TensorFlow Lite Micro on xq, via the worker."""
    if not os.path.exists(TFLM_PYTHON):
        raise ReferenceError(f"{TFLM_PYTHON}: no TFLM Python (make it with: python3 -m venv /opt/tflmvenv && "
                             "/opt/tflmvenv/bin/pip install tflite-micro==0.dev20261023182759; or set "
                             "TINYLIDAR_TFLM_PYTHON; or pass --no-tflm)")
    with tempfile.TemporaryDirectory() as tmp:
        src, dst = os.path.join(tmp, "in.npy"), os.path.join(tmp, "out.npz")
        np.save(src, xq)
        cmd = [TFLM_PYTHON, os.path.abspath(__file__), "--tflm-worker", tflite_path, src, dst, str(pre_tensor)]
        done = subprocess.run(cmd, capture_output=True, text=True)
        if done.returncode != 0:
            raise ReferenceError(f"{tflite_path}: TFLM worker failed ({' '.join(cmd)}):\n{done.stderr[-2000:]}")
        with np.load(dst) as z:
            return z["out"], z["pre"], str(z["version"])


def tflm_worker(tflite_path, src, dst, pre_tensor):
    """--tflm-worker: runs TFLM (kPreserveAllTensors) on the int8 inputs in `src`, writes `dst` (.npz)."""
    import importlib.metadata as md
    from tflite_micro import runtime
    with open(tflite_path, "rb") as f:
        content = f.read()
    it = runtime.Interpreter.from_bytes(content, intrepreter_config=runtime.InterpreterConfig.kPreserveAllTensors)
    xq = np.load(src)
    outs, pres = [], []
    for i in range(len(xq)):
        it.set_input(xq[i:i + 1], 0)
        it.invoke()
        outs.append(it.get_output(0).reshape(-1).copy())
        pres.append(it.GetTensor(pre_tensor, 0)["tensor_data"].reshape(-1).copy())
    np.savez(dst, out=np.stack(outs), pre=np.stack(pres), version=md.version("tflite-micro"))
    return 0


def quant(detail):
    p = detail["quantization_parameters"]
    return {"scales": [float(s) for s in p["scales"]], "zero_points": [int(z) for z in p["zero_points"]],
            "quantized_dimension": int(p["quantized_dimension"])}


def check_input_quantization(fixed_model, x, scale, zero_point, name):
    """Converts the model again with float input and compares our quantize_input with TFLite's QUANTIZE op."""
    content = convert(fixed_model, x, int8_io=False)
    it = interpreter(content, "ref", preserve=True)
    q = find_op(it, "QUANTIZE", last=False)
    if q is None:
        raise ReferenceError(f"{name}: the float-input conversion has no QUANTIZE op to check the input rounding against")
    qout = it._get_tensor_details(int(q["outputs"][0]), 0)
    got_scale, got_zp = quant(qout)["scales"][0], quant(qout)["zero_points"][0]
    if got_scale != scale or got_zp != zero_point:
        raise ReferenceError(f"{name}: float-input conversion quantizes the scan with scale {got_scale} / zero point "
                             f"{got_zp}, the int8 one with {scale} / {zero_point}")
    inp = it.get_input_details()[0]
    mismatches = 0
    for i in range(len(x)):
        it.set_tensor(inp["index"], x[i:i + 1])
        it.invoke()
        tq = it.get_tensor(int(q["outputs"][0])).reshape(-1)
        mismatches += int(np.count_nonzero(tq != quantize_input(x[i], scale, zero_point).reshape(-1)))
    return mismatches


def layer_options(content):
    """{op position: options} for CONV_2D / FULLY_CONNECTED, read from the flatbuffer: stride, padding,
    fused activation. Fails on anything the requantization check does not model."""
    from ai_edge_litert import schema_py_generated as fb
    model = fb.ModelT.InitFromObj(fb.Model.GetRootAsModel(content, 0))
    if len(model.subgraphs) != 1:
        raise ReferenceError(f"model has {len(model.subgraphs)} subgraphs, want 1")
    activations = {fb.ActivationFunctionType.NONE: "none", fb.ActivationFunctionType.RELU: "relu"}
    out = {}
    for i, op in enumerate(model.subgraphs[0].operators):
        code = model.operatorCodes[op.opcodeIndex].builtinCode
        o = op.builtinOptions
        if code not in (fb.BuiltinOperator.CONV_2D, fb.BuiltinOperator.FULLY_CONNECTED):
            continue
        if o.fusedActivationFunction not in activations:
            raise ReferenceError(f"op {i}: fused activation {o.fusedActivationFunction} is not NONE or RELU")
        entry = {"fused_activation": activations[o.fusedActivationFunction]}
        if code == fb.BuiltinOperator.CONV_2D:
            if o.padding != fb.Padding.VALID or o.strideH != 1 or o.dilationWFactor != 1 or o.dilationHFactor != 1:
                raise ReferenceError(f"op {i} (CONV_2D): padding {o.padding}, stride_h {o.strideH}, dilation "
                                     f"{o.dilationHFactor}x{o.dilationWFactor}: want VALID, 1, 1x1")
            entry.update({"padding": "VALID", "stride_w": int(o.strideW)})
        out[i] = entry
    return out


def tanh_lut_from_litert(content, resolver):
    """TFLite's int8 TANH on all 256 inputs, from a copy of the model cut down to its TANH op."""
    it = interpreter(tanh_only_model(content), resolver)
    it.set_tensor(it.get_input_details()[0]["index"], np.arange(-128, 128, dtype=np.int8).reshape(1, 256))
    it.invoke()
    return it.get_tensor(it.get_output_details()[0]["index"]).reshape(-1).astype(int)


def tanh_lut_from_tflm(content, out_dir_tmp):
    """TFLite Micro's int8 TANH on all 256 inputs (same cut-down model, run by the TFLM worker)."""
    path = os.path.join(out_dir_tmp, "tanh_only.tflite")
    with open(path, "wb") as f:
        f.write(tanh_only_model(content))
    out_tensor = int(find_op(interpreter(content, "ref"), "TANH")["outputs"][0])
    out, _, _ = run_tflm(path, np.arange(-128, 128, dtype=np.int8).reshape(1, 256), out_tensor)
    return out.reshape(-1).astype(int)


def tanh_only_model(content):
    """The model cut down to its TANH op, input and output widened to [1, 256] (flatbuffer bytes)."""
    import flatbuffers
    from ai_edge_litert import schema_py_generated as fb
    model = fb.ModelT.InitFromObj(fb.Model.GetRootAsModel(content, 0))
    sg = model.subgraphs[0]
    tanh_ops = [op for op in sg.operators if model.operatorCodes[op.opcodeIndex].builtinCode == fb.BuiltinOperator.TANH
                or model.operatorCodes[op.opcodeIndex].deprecatedBuiltinCode == fb.BuiltinOperator.TANH]
    if len(tanh_ops) != 1:
        raise ReferenceError(f"model has {len(tanh_ops)} TANH ops, want 1")
    op = tanh_ops[0]
    sg.operators = [op]
    sg.inputs, sg.outputs = [op.inputs[0]], [op.outputs[0]]
    for t in (op.inputs[0], op.outputs[0]):
        sg.tensors[t].shape = [1, 256]
        sg.tensors[t].shapeSignature = None
    model.signatureDefs = None
    builder = flatbuffers.Builder(1024)
    builder.Finish(model.Pack(builder), file_identifier=b"TFL3")
    return bytes(builder.Output())


def tanh_lut_formula(s_in, z_in, s_out, z_out):
    """detail::LUTPopulateInt8 (tflite/kernels/internal/common.h), float32 throughout."""
    v = np.arange(-128, 128, dtype=np.int32)
    deq = np.float32(s_in) * (v - z_in).astype(np.float32)
    t = np.tanh(deq.astype(np.float32)).astype(np.float32)
    r = t * (np.float32(1.0) / np.float32(s_out))
    r = np.sign(r) * np.floor(np.abs(r) + np.float32(0.5))
    return np.clip(r.astype(np.int64) + z_out, -128, 127).astype(int)


# ---------------------------------------------------------------------------------------------
# Requantization candidates (to say which rounding each LiteRT reference kernel uses)


def quantize_multiplier(real):
    """tflite QuantizeMultiplier: real = m * 2^shift, m in [0.5, 1) as Q31 int32."""
    if real == 0.0:
        return 0, 0
    q, shift = math.frexp(real)
    q_fixed = int(round_half_away(q * (1 << 31)))
    if q_fixed == (1 << 31):
        q_fixed //= 2
        shift += 1
    if shift < -31:
        return 0, 0
    return q_fixed, shift


def round_half_away(v):
    return math.floor(abs(v) + 0.5) * (1 if v >= 0 else -1)


def srdhm(a, b):
    """gemmlowp SaturatingRoundingDoublingHighMul on int64 numpy arrays."""
    a = np.asarray(a, dtype=np.int64)
    ab = a * np.int64(b)
    nudge = np.where(ab >= 0, 1 << 30, 1 - (1 << 30))
    x = ab + nudge
    res = np.where(x >= 0, x >> 31, -((-x) >> 31))  # C++ integer division truncates toward zero
    overflow = (a == -(1 << 31)) & (b == -(1 << 31))
    return np.where(overflow, (1 << 31) - 1, res)


def rdbpot(x, exponent):
    """gemmlowp RoundingDivideByPOT."""
    x = np.asarray(x, dtype=np.int64)
    mask = (1 << exponent) - 1
    remainder = x & mask
    threshold = (mask >> 1) + (x < 0)
    return (x >> exponent) + (remainder > threshold)


def requantize_double(acc, multiplier, shift):
    left = max(shift, 0)
    right = max(-shift, 0)
    return rdbpot(srdhm(acc * (1 << left), multiplier), right)


def requantize_single(acc, multiplier, shift):
    """TFLITE_SINGLE_ROUNDING: one rounding of (acc * m) >> (31 - shift)."""
    total = 31 - shift
    prod = np.asarray(acc, dtype=np.int64) * np.int64(multiplier)
    return (prod + (np.int64(1) << (total - 1))) >> total


def check_requantization(content, xq):
    """Recomputes every CONV_2D and FULLY_CONNECTED of BUILTIN_REF from its captured int8 input, the int8
    weights and int32 bias (stride, VALID padding and fused ReLU from the op options), once with gemmlowp
    double rounding and once with single rounding; returns the mismatch count of each per op, plus a
    third candidate: round(double(acc) * s_in * s_w / s_out), which LiteRT's reference per-channel
    FULLY_CONNECTED uses (reference_integer_ops::FullyConnectedPerChannel, float-scale overload)."""
    it = interpreter(content, "ref", preserve=True)
    layers = [op for op in it._get_ops_details() if op["op_name"] in ("CONV_2D", "FULLY_CONNECTED")]
    inp = it.get_input_details()[0]
    captured = {op["index"]: ([], []) for op in layers}
    for i in range(len(xq)):
        it.set_tensor(inp["index"], xq[i:i + 1])
        it.invoke()
        for op in layers:
            captured[op["index"]][0].append(it.get_tensor(int(op["inputs"][0])).astype(np.int64))
            captured[op["index"]][1].append(it.get_tensor(int(op["outputs"][0])).astype(np.int64))
    options = layer_options(content)
    result = []
    for op in layers:
        opts = options[int(op["index"])]
        ti, tw, tb = (int(t) for t in op["inputs"])
        di, dw, do = (it._get_tensor_details(t, 0) for t in (ti, tw, int(op["outputs"][0])))
        s_in, z_in = quant(di)["scales"][0], quant(di)["zero_points"][0]
        s_out, z_out = quant(do)["scales"][0], quant(do)["zero_points"][0]
        s_w = quant(dw)["scales"]
        w = it.get_tensor(tw).astype(np.int64)
        b = it.get_tensor(tb).astype(np.int64) if tb >= 0 else np.zeros(w.shape[0], dtype=np.int64)
        x = np.stack(captured[op["index"]][0]) - z_in
        want = np.stack(captured[op["index"]][1])
        if op["op_name"] == "FULLY_CONNECTED":
            acc = x.reshape(len(x), -1) @ w.T + b  # w: [out, in]
            want = want.reshape(len(want), -1)
        else:
            # NHWC input [1, 1, W, Cin], filter [Cout, 1, k, Cin], VALID padding
            stride = opts["stride_w"]
            k = w.shape[2]
            xs = x[:, 0, 0]  # [n, W, Cin]
            w_out = want.shape[3]
            windows = np.stack([xs[:, p * stride:p * stride + k, :] for p in range(w_out)], axis=1)  # [n, Wout, k, Cin]
            acc = np.einsum("npkc,okc->npo", windows, w[:, 0]) + b
            want = want[:, 0, 0]
        relu = opts["fused_activation"] == "relu"
        mismatches = {}
        for label, fn in (("gemmlowp_double_rounding", requantize_double), ("single_rounding", requantize_single),
                          ("float64_round", None)):
            y = np.empty_like(acc)
            for c in range(w.shape[0]):
                # the kernel's double effective scale s_in * s_w[c] / s_out (per channel)
                effective = s_in * s_w[c if len(s_w) > 1 else 0] / s_out
                if fn is None:  # round(double(acc) * effective), std::round = half away from zero
                    v = acc[..., c].astype(np.float64) * effective
                    y[..., c] = (np.sign(v) * np.floor(np.abs(v) + 0.5)).astype(np.int64)
                else:
                    m, sh = quantize_multiplier(effective)
                    y[..., c] = fn(acc[..., c], m, sh)
            y = np.clip(y + z_out, z_out if relu else -128, 127)
            mismatches[label] = int(np.count_nonzero(y != want))
        result.append({"op_index": int(op["index"]), "op": op["op_name"], "output": do["name"],
                       "values": int(want.size), "mismatches": mismatches, **opts})
    return result


def emulate(content, xq, fc_rule, lut):
    """The whole int8 model in numpy from the .tflite's tensors: CONV_2D with gemmlowp double rounding,
    FULLY_CONNECTED with `fc_rule` ("gemmlowp_double_rounding" or "float64_round"), TANH by `lut`.
    Returns the int8 outputs [n, 2] and the TANH inputs [n, 2]: an executable statement of what each
    runtime computes, checked against it."""
    it = interpreter(content, "ref")
    options = layer_options(content)
    tensors = {}
    x = np.asarray(xq, dtype=np.int64).reshape(len(xq), -1)
    current = x
    pre = None
    for op in it._get_ops_details():
        name = op["op_name"]
        if name == "RESHAPE":
            shape = it._get_tensor_details(int(op["outputs"][0]), 0)["shape"]
            current = current.reshape((len(current),) + tuple(int(d) for d in shape[1:]))
            continue
        if name == "TANH":
            pre = current.reshape(len(current), -1)
            current = np.asarray(lut)[pre + 128]
            continue
        if name not in ("CONV_2D", "FULLY_CONNECTED"):
            raise ReferenceError(f"op {op['index']} ({name}) is not emulated")
        opts = options[int(op["index"])]
        ti, tw, tb = (int(t) for t in op["inputs"])
        di, dw, do = (it._get_tensor_details(t, 0) for t in (ti, tw, int(op["outputs"][0])))
        s_in, z_in = quant(di)["scales"][0], quant(di)["zero_points"][0]
        s_out, z_out = quant(do)["scales"][0], quant(do)["zero_points"][0]
        s_w = quant(dw)["scales"]
        w = tensors.setdefault(tw, it.get_tensor(tw).astype(np.int64))
        b = it.get_tensor(tb).astype(np.int64) if tb >= 0 else np.zeros(w.shape[0], dtype=np.int64)
        v = current - z_in
        if name == "FULLY_CONNECTED":
            acc = v.reshape(len(v), -1) @ w.T + b
            rule = fc_rule
        else:
            k, stride = w.shape[2], opts["stride_w"]
            xs = v.reshape(len(v), -1, w.shape[3])  # [n, W, Cin]
            w_out = (xs.shape[1] - k) // stride + 1
            windows = np.stack([xs[:, p * stride:p * stride + k, :] for p in range(w_out)], axis=1)
            acc = np.einsum("npkc,okc->npo", windows, w[:, 0]) + b
            rule = "gemmlowp_double_rounding"
        y = np.empty_like(acc)
        for c in range(w.shape[0]):
            effective = s_in * s_w[c if len(s_w) > 1 else 0] / s_out
            if rule == "float64_round":
                f = acc[..., c].astype(np.float64) * effective
                y[..., c] = (np.sign(f) * np.floor(np.abs(f) + 0.5)).astype(np.int64)
            else:
                m, sh = quantize_multiplier(effective)
                y[..., c] = requantize_double(acc[..., c], m, sh)
        lo = z_out if opts["fused_activation"] == "relu" else -128
        current = np.clip(y + z_out, lo, 127)
        if name == "CONV_2D":
            current = current.reshape((len(current), 1) + current.shape[1:])  # back to [n, 1, W, C]
    return current.reshape(len(current), -1), pre


# ---------------------------------------------------------------------------------------------
# Fixtures


def write_ref_bin(path, tflite_sha, xq, out_q, pre_q, in_qp, out_qp, pre_qp):
    n, beams = xq.shape[0], xq.shape[1]
    pre_len = 0 if pre_q is None else pre_q.shape[1]
    header = REF_MAGIC + struct.pack("<IIIII", REF_VERSION, n, beams, out_q.shape[1], pre_len)
    header += struct.pack("<fifi", in_qp[0], in_qp[1], out_qp[0], out_qp[1])
    header += struct.pack("<fi", *(pre_qp if pre_q is not None else (0.0, 0)))
    header += bytes.fromhex(tflite_sha)
    with open(path, "wb") as f:
        f.write(header)
        for i in range(n):
            f.write(xq[i].reshape(-1).astype(np.int8).tobytes())
            f.write(out_q[i].astype(np.int8).tobytes())
            if pre_q is not None:
                f.write(pre_q[i].astype(np.int8).tobytes())


RULES = {
    "gemmlowp_double_rounding": "RoundingDivideByPOT(SaturatingRoundingDoublingHighMul(acc * 2^max(shift, 0), "
                                "multiplier[c]), max(-shift, 0))",
    "single_rounding": "(acc * multiplier[c] + 2^(30 - shift)) >> (31 - shift)",
    "float64_round": "round(double(acc) * effective_scale[c]), half away from zero",
}


def params_json(content, tflite_name, tanh_lut, requant_check, tanh_lut_tflm=None):
    it = interpreter(content, "ref")
    tensors = []
    for d in sorted(it.get_tensor_details(), key=lambda d: d["index"]):
        tensors.append({"index": int(d["index"]), "name": d["name"], "shape": [int(s) for s in d["shape"]],
                        "dtype": np.dtype(d["dtype"]).name, **quant(d)})
    ops = [{"index": int(op["index"]), "op": op["op_name"], "inputs": [int(t) for t in op["inputs"]],
            "outputs": [int(t) for t in op["outputs"]]} for op in it._get_ops_details()]
    tanh = find_op(it, "TANH")
    ti, to = (it._get_tensor_details(int(tanh[k][0]), 0) for k in ("inputs", "outputs"))
    measured = {layer["op_index"]: layer["mismatches"] for layer in requant_check}
    layers = []
    for index, opts in sorted(layer_options(content).items()):
        op = it._get_op_details(index)
        t_in, t_w, t_b = (int(t) for t in op["inputs"])
        t_out = int(op["outputs"][0])
        s_in = quant(it._get_tensor_details(t_in, 0))["scales"][0]
        s_out = quant(it._get_tensor_details(t_out, 0))["scales"][0]
        s_w = quant(it._get_tensor_details(t_w, 0))["scales"]
        effective = [s_in * sw / s_out for sw in s_w]  # double, as the kernels compute it
        mult_shift = [quantize_multiplier(e) for e in effective]
        layers.append({
            "op_index": index, "op": op["op_name"], "input": t_in, "weights": t_w, "bias": t_b, "output": t_out,
            **opts,
            # the rules that reproduced BUILTIN_REF exactly on all recorded scans (check_requantization)
            "requantization_matching_ref": {rule: RULES[rule] for rule, count in measured[index].items() if count == 0},
            "effective_scale": effective,
            "multiplier": [m for m, _ in mult_shift], "shift": [sh for _, sh in mult_shift],
        })
    return {
        "model": tflite_name,
        "note": "Every tensor of the int8 .tflite as LiteRT reads it: scales / zero points (per output channel for "
                "weights, quantized_dimension = the channel axis), then the op list (tensor indices, -1 = absent). "
                "tanh.lut[i] = int8 TANH output for input i - 128 (LiteRT BUILTIN_REF, all 256 inputs; lut_tflm: the same "
                "for TensorFlow Lite Micro's fixed-point tanh). layers: per "
                "CONV_2D / FULLY_CONNECTED the options from the flatbuffer, the per-channel effective scale "
                "s_in * s_w[c] / s_out (double) and TFLite's QuantizeMultiplier of it (Q31 multiplier, shift), "
                "and the requantization rule(s) that reproduced BUILTIN_REF on every recorded scan (README.md).",
        "input": quant(it.get_input_details()[0]),
        "output": quant(it.get_output_details()[0]),
        "tanh": {"input": {**quant(ti), "tensor": int(tanh["inputs"][0])},
                 "output": {**quant(to), "tensor": int(tanh["outputs"][0])},
                 "lut": [int(v) for v in tanh_lut],
                 "lut_tflm": None if tanh_lut_tflm is None else [int(v) for v in tanh_lut_tflm]},
        "layers": layers,
        "tensors": tensors,
        "ops": ops,
    }


def tf2onnx_qdq(tflite_path, onnx_path):
    cmd = [sys.executable, "-m", "tf2onnx.convert", "--tflite", tflite_path, "--output", onnx_path, "--opset", "13"]
    done = subprocess.run(cmd, capture_output=True, text=True)
    if done.returncode != 0:
        raise ReferenceError(f"{tflite_path}: tf2onnx failed ({' '.join(cmd)}):\n{done.stderr[-2000:]}")
    import make_models
    import onnx
    # tf2onnx numbers the names it makes up from a process-wide counter; renumber them (as train.py does)
    proto = make_models.canonical_names(make_models.canonical_constants(onnx.load(onnx_path)))
    # tf2onnx writes the absolute path of the .tflite here; keep only its name so the bytes do not
    # depend on where the script ran
    proto.graph.doc_string = f"converted from {os.path.basename(tflite_path)}: python -m tf2onnx.convert --tflite --opset 13"
    onnx.checker.check_model(proto)
    onnx.save(proto, onnx_path)
    ops = sorted({n.op_type for n in proto.graph.node})
    return proto, ops


def run_qdq(onnx_path, x, optimized, input_type="tensor(int8)"):
    """onnxruntime on a QDQ export, one thread, one scan at a time; `input_type` is the input the
    conversion must have: tensor(int8) for an int8-I/O model, tensor(float) for a float-I/O one."""
    import onnxruntime as ort
    opts = ort.SessionOptions()
    opts.intra_op_num_threads = 1
    if not optimized:
        opts.graph_optimization_level = ort.GraphOptimizationLevel.ORT_DISABLE_ALL
    sess = ort.InferenceSession(onnx_path, opts, providers=["CPUExecutionProvider"])
    i = sess.get_inputs()[0]
    if i.type != input_type:
        raise ReferenceError(f"{onnx_path}: input {i.name} is {i.type}, want {input_type}")
    return np.concatenate([sess.run(None, {i.name: x[k:k + 1]})[0].reshape(1, -1) for k in range(len(x))])


# ---------------------------------------------------------------------------------------------
# Accuracy


def physical_errors(q, qp, fp32, meta, path):
    """int8 output vs fp32 output, in degrees (steering) and m/s (speed)."""
    deq = (q.astype(np.float64) - qp[1]) * qp[0]
    steer_scale = meta_float(meta, "tinylidar.output.steering.scale", path)
    speed_scale = meta_float(meta, "tinylidar.output.speed.scale", path)
    # offsets cancel in the difference; read them anyway so a missing key is reported
    meta_float(meta, "tinylidar.output.steering.offset", path)
    meta_float(meta, "tinylidar.output.speed.offset", path)
    d = deq - fp32.astype(np.float64)
    steer_deg = np.abs(d[:, 0] * steer_scale) * 180.0 / math.pi
    speed = np.abs(d[:, 1] * speed_scale)
    return {"steering_mae_deg": float(steer_deg.mean()), "steering_max_deg": float(steer_deg.max()),
            "speed_mae_m_s": float(speed.mean()), "speed_max_m_s": float(speed.max())}


def step_histogram(a, b):
    d = np.abs(a.astype(int) - b.astype(int))
    values, counts = np.unique(d, return_counts=True)
    return {str(int(v)): int(c) for v, c in zip(values, counts)}


# ---------------------------------------------------------------------------------------------


def keras_for(name, scans, log):
    """The model's Keras rebuild from models/<name>.onnx, checked against onnxruntime, and its inputs:
    (path, meta, beams, decimation, x [n, beams, 1] float32, model, batch-1 model, fp32 outputs, error)."""
    import tensorflow as tf
    path = os.path.join(HERE, f"{name}.onnx")
    if not os.path.exists(path):
        raise ReferenceError(f"{path}: model not found")
    kind = name.rsplit("_", 1)[0]
    if kind not in ("tinylidarnet", "mlp256"):
        raise ReferenceError(f"{name}: unknown model kind {kind!r}")
    proto, meta = onnx_metadata(path)
    beams = int(meta_float(meta, "tinylidar.scan.beams", path))
    decimation = int(meta_float(meta, "tinylidar.scan.decimation", path))
    x = model_inputs(scans, decimation, beams, path)

    # Fresh Keras name counters, so the layer (and .tflite tensor) names do not depend on which models
    # this process converted before: the bytes of <name>_int8.tflite must not depend on --models.
    tf.keras.backend.clear_session()
    tf.keras.utils.set_random_seed(SEED)
    model, fixed = keras_from_onnx(kind, beams, proto, path)
    fp32 = run_onnx(path, x)
    keras_out = model.predict(x, batch_size=100, verbose=0)
    keras_err = float(np.max(np.abs(keras_out - fp32)))
    if keras_err > KERAS_ONNX_TOLERANCE:
        raise ReferenceError(f"{path}: Keras with the ONNX weights differs from onnxruntime by {keras_err:.3g} "
                             f"(> {KERAS_ONNX_TOLERANCE}) on {SCANS_PATH}")
    log(f"{name}: {beams} beams, decimation {decimation}, max |Keras - onnxruntime| {keras_err:.2e}")
    return path, meta, beams, decimation, x, model, fixed, fp32, keras_err


def process(name, scans, out_dir, log, use_tflm=True):
    t0 = time.time()
    path, meta, beams, decimation, x, model, fixed, fp32, keras_err = keras_for(name, scans, log)

    content = convert(fixed, x)
    again = convert(fixed, x)
    reproducible = content == again
    tflite_name = f"{name}_int8.tflite"
    tflite_path = os.path.join(out_dir, tflite_name)
    with open(tflite_path, "wb") as f:
        f.write(content)
    tflite_sha = sha256_bytes(content)
    log(f"{name}: converted ({len(content)} B, sha256 {tflite_sha[:16]}.., second conversion "
        f"{'identical' if reproducible else 'DIFFERS: ' + sha256_bytes(again)[:16]})")

    it = interpreter(content, "ref")
    in_d, out_d = it.get_input_details()[0], it.get_output_details()[0]
    in_qp = (quant(in_d)["scales"][0], quant(in_d)["zero_points"][0])
    out_qp = (quant(out_d)["scales"][0], quant(out_d)["zero_points"][0])
    xq = quantize_input(x, *in_qp)
    quantize_mismatch = check_input_quantization(fixed, x, in_qp[0], in_qp[1], name)
    if quantize_mismatch:
        raise ReferenceError(f"{name}: quantize_input differs from TFLite's QUANTIZE op in {quantize_mismatch} values")

    out_default, _ = run_litert(content, xq, "default")
    out_ref, pre_ref = run_litert(content, xq, "ref", want_pretanh=True)
    tanh_d = find_op(interpreter(content, "ref"), "TANH")
    it_ref = interpreter(content, "ref")
    ti = it_ref._get_tensor_details(int(tanh_d["inputs"][0]), 0)
    to = it_ref._get_tensor_details(int(tanh_d["outputs"][0]), 0)
    tanh_qp_in = (quant(ti)["scales"][0], quant(ti)["zero_points"][0])
    tanh_qp_out = (quant(to)["scales"][0], quant(to)["zero_points"][0])
    lut_ref = tanh_lut_from_litert(content, "ref")
    lut_default = tanh_lut_from_litert(content, "default")
    lut_formula = tanh_lut_formula(*tanh_qp_in, *tanh_qp_out)
    lut_on_scans = int(np.count_nonzero(lut_ref[pre_ref.astype(int) + 128] != out_ref))
    if lut_on_scans:
        raise ReferenceError(f"{name}: the cut-down TANH model disagrees with the full model on {lut_on_scans} outputs")
    requant_check = check_requantization(content, xq)
    emulated = {}
    for rule in ("float64_round", "gemmlowp_double_rounding"):
        out_e, pre_e = emulate(content, xq, rule, lut_ref)
        emulated[rule] = (out_e, pre_e)
    emulation = {"fc_float64_round_vs_ref": {
        "output_mismatches": int(np.count_nonzero(emulated["float64_round"][0] != out_ref)),
        "pre_tanh_mismatches": int(np.count_nonzero(emulated["float64_round"][1] != pre_ref))}}
    log(f"{name}: numpy emulation (conv gemmlowp, FC float64 round, TANH table) vs BUILTIN_REF: "
        f"{emulation['fc_float64_round_vs_ref']['output_mismatches']}/800 outputs differ")
    tflm = None
    if use_tflm:
        out_tflm, pre_tflm, tflm_version = run_tflm(tflite_path, xq, int(tanh_d["inputs"][0]))
        pre_same = np.all(pre_tflm == pre_ref, axis=1)
        tflm = {"version": tflm_version,
                "values_differing": int(np.count_nonzero(out_tflm != out_ref)),
                "step_histogram": step_histogram(out_tflm, out_ref),
                "pre_tanh_values_differing": int(np.count_nonzero(pre_tflm != pre_ref)),
                "pre_tanh_step_histogram": step_histogram(pre_tflm, pre_ref),
                # equal TANH input, different TANH output: TFLM's fixed-point tanh vs LiteRT's table
                "outputs_differing_with_equal_pre_tanh": int(np.count_nonzero((out_tflm != out_ref)[pre_same]))}
        with tempfile.TemporaryDirectory() as tmp:
            lut_tflm = tanh_lut_from_tflm(content, tmp)
        tflm["tanh_lut"] = [int(v) for v in lut_tflm]
        out_e, pre_e = emulated["gemmlowp_double_rounding"]
        emulation["all_gemmlowp_vs_tflm"] = {"output_mismatches": int(np.count_nonzero(out_e != out_tflm)),
                                             "pre_tanh_mismatches": int(np.count_nonzero(pre_e != pre_tflm))}
        log(f"{name}: numpy emulation (conv + FC gemmlowp, TANH table) vs TFLM: "
            f"{emulation['all_gemmlowp_vs_tflm']['output_mismatches']}/800 outputs differ")
        tflm["tanh_lut_vs_ref_mismatches"] = int(np.count_nonzero(lut_tflm != lut_ref))
        tflm["tanh_lut_vs_ref_step_histogram"] = step_histogram(lut_tflm, lut_ref)
        log(f"{name}: TFLM {tflm_version} vs BUILTIN_REF: {tflm['values_differing']}/800 outputs, "
            f"{tflm['pre_tanh_values_differing']}/800 pre-TANH values, {tflm['tanh_lut_vs_ref_mismatches']}/256 TANH "
            "table entries differ")

    report = {
        "onnx": os.path.basename(path), "onnx_sha256": sha256(path), "beams": beams, "decimation": decimation,
        "keras_vs_onnxruntime_max_abs": keras_err,
        "tflite": tflite_name, "tflite_sha256": tflite_sha, "tflite_bytes": len(content),
        "conversion_reproducible": reproducible,
        "input_quantization": {"scale": in_qp[0], "zero_point": in_qp[1],
                               "mismatches_vs_tflite_quantize_op": quantize_mismatch},
        "output_quantization": {"scale": out_qp[0], "zero_point": out_qp[1]},
        "tanh": {"input_scale": tanh_qp_in[0], "input_zero_point": tanh_qp_in[1],
                 "output_scale": tanh_qp_out[0], "output_zero_point": tanh_qp_out[1],
                 "lut_ref_vs_formula_mismatches": int(np.count_nonzero(lut_ref != lut_formula)),
                 "lut_ref_vs_default_mismatches": int(np.count_nonzero(lut_ref != lut_default))},
        "requantization_vs_ref": requant_check,
        "emulation": emulation,
        "accuracy_vs_fp32": {"default": physical_errors(out_default, out_qp, fp32, meta, path),
                             "builtin_ref": physical_errors(out_ref, out_qp, fp32, meta, path)},
        "default_vs_ref": {"scans_differing": int(np.count_nonzero(np.any(out_default != out_ref, axis=1))),
                           "values_differing": int(np.count_nonzero(out_default != out_ref)),
                           "step_histogram": step_histogram(out_default, out_ref)},
    }
    if tflm is not None:
        report["accuracy_vs_fp32"]["tflm"] = physical_errors(out_tflm, out_qp, fp32, meta, path)
        report["tflm_vs_ref"] = tflm

    if name in FIXTURE_MODELS:
        ref_name = f"{name}_int8_litert_ref.bin"
        write_ref_bin(os.path.join(out_dir, ref_name), tflite_sha, xq, out_ref, pre_ref, in_qp, out_qp, tanh_qp_in)
        if tflm is not None:
            write_ref_bin(os.path.join(out_dir, f"{name}_int8_tflm_ref.bin"), tflite_sha, xq, out_tflm, pre_tflm,
                          in_qp, out_qp, tanh_qp_in)
        params_name = f"{name}_int8_params.json"
        with open(os.path.join(out_dir, params_name), "w") as f:
            json.dump(params_json(content, tflite_name, lut_ref, requant_check,
                                  None if tflm is None else tflm["tanh_lut"]), f, indent=1)
            f.write("\n")
        qdq_name = f"{name}_int8_qdq.onnx"
        qdq_path = os.path.join(out_dir, qdq_name)
        qdq_proto, qdq_ops = tf2onnx_qdq(tflite_path, qdq_path)
        with tempfile.TemporaryDirectory() as tmp:
            again_path = os.path.join(tmp, qdq_name)
            tf2onnx_qdq(tflite_path, again_path)
            qdq_reproducible = sha256(again_path) == sha256(qdq_path)
        qdq = {}
        for label, optimized in (("ort_optimized", True), ("ort_no_optimization", False)):
            got = run_qdq(qdq_path, xq, optimized)
            if got.dtype != np.int8:
                raise ReferenceError(f"{qdq_path}: output is {got.dtype}, want int8")
            qdq[label] = {"bit_identical_values": int(np.count_nonzero(got == out_ref)), "values": int(out_ref.size),
                          "step_histogram": step_histogram(got, out_ref)}
        report["fixtures"] = {
            "litert_ref": ref_name, "litert_ref_bytes": os.path.getsize(os.path.join(out_dir, ref_name)),
            "params": params_name,
            "qdq_onnx": qdq_name, "qdq_onnx_sha256": sha256(qdq_path), "qdq_onnx_bytes": os.path.getsize(qdq_path),
            "qdq_reproducible": qdq_reproducible, "qdq_ops": qdq_ops, "qdq_vs_litert_ref": qdq,
        }
    log(f"{name}: done in {time.time() - t0:.0f} s")
    return report


# ---------------------------------------------------------------------------------------------
# Float-I/O fixture (issue 10 item 6): the int8 model with float input and output, as the paper's own
# TLN_L_int8.tflite (QUANTIZE, the int8 network, TANH, DEQUANTIZE). Layout in models/quantized/FLOATIO.md.

FLOATIO_MODEL = "tinylidarnet_l"
FLOATIO_MAGIC = b"TLF32REF"
FLOATIO_VERSION = 1
FLOATIO_HEADER = 80


def floatio_names(name=FLOATIO_MODEL):
    return f"{name}_int8_floatio.tflite", f"{name}_int8_floatio_qdq.onnx", f"{name}_int8_floatio_litert_ref.bin"


def single_op_model(content, builtin, length, quantization=None):
    """The model cut down to its one `builtin` op (fb.BuiltinOperator), input and output widened to
    [1, length]; `quantization` = (scale, zero point) replaces that of the op's int8 tensor (QUANTIZE's
    output, DEQUANTIZE's input), to probe the kernel's arithmetic at other scales."""
    import flatbuffers
    from ai_edge_litert import schema_py_generated as fb
    model = fb.ModelT.InitFromObj(fb.Model.GetRootAsModel(content, 0))
    sg = model.subgraphs[0]

    def code(op):
        c = model.operatorCodes[op.opcodeIndex]
        return c.builtinCode if c.builtinCode == builtin else c.deprecatedBuiltinCode
    ops = [op for op in sg.operators if code(op) == builtin]
    if len(ops) != 1:
        raise ReferenceError(f"model has {len(ops)} ops of builtin code {builtin}, want 1")
    op = ops[0]
    sg.operators = [op]
    sg.inputs, sg.outputs = [op.inputs[0]], [op.outputs[0]]
    for t in (op.inputs[0], op.outputs[0]):
        sg.tensors[t].shape = [1, length]
        sg.tensors[t].shapeSignature = None
    if quantization is not None:
        t = op.outputs[0] if builtin == fb.BuiltinOperator.QUANTIZE else op.inputs[0]
        sg.tensors[t].quantization.scale = [float(quantization[0])]
        sg.tensors[t].quantization.zeroPoint = [int(quantization[1])]
    model.signatureDefs = None
    builder = flatbuffers.Builder(1024)
    builder.Finish(model.Pack(builder), file_identifier=b"TFL3")
    return bytes(builder.Output())


def run_single(content, values):
    """Runs a single_op_model on `values` (1-D), in both resolvers: {resolver: output 1-D}."""
    out = {}
    for resolver in ("ref", "default"):
        it = interpreter(content, resolver)
        it.set_tensor(it.get_input_details()[0]["index"], values.reshape(1, -1))
        it.invoke()
        out[resolver] = it.get_tensor(it.get_output_details()[0]["index"]).reshape(-1).copy()
    return out


def half_away(v):
    return np.sign(v) * np.floor(np.abs(v) + v.dtype.type(0.5))


# Candidate rules for QUANTIZE (float32 x -> int8), each clamped to [-128, 127] after adding z.
QUANTIZE_RULES = {
    # TFLite reference_ops::AffineQuantize: TfLiteRound(val / static_cast<float>(scale)), std::round
    "f32_divide_round_half_away": lambda x, s, z: half_away(x / np.float32(s)),
    "f32_divide_round_half_even": lambda x, s, z: np.rint(x / np.float32(s)),
    "f64_divide_round_half_away": lambda x, s, z: half_away(x.astype(np.float64) / np.float64(np.float32(s))),
    "f32_multiply_inverse_round_half_away": lambda x, s, z: half_away(x * (np.float32(1) / np.float32(s))),
    "f32_multiply_inverse_round_half_even": lambda x, s, z: np.rint(x * (np.float32(1) / np.float32(s))),
}

# Candidate rules for DEQUANTIZE (int8 q -> float32).
DEQUANTIZE_RULES = {
    # TFLite reference_ops::Dequantize: static_cast<float>(double(scale) * (q - zero_point))
    "f64_multiply_then_f32": lambda q, s, z: (np.float64(np.float32(s)) * (q.astype(np.int64) - z)).astype(np.float32),
    "f32_multiply": lambda q, s, z: np.float32(s) * (q.astype(np.int64) - z).astype(np.float32),
}


def apply_quantize_rule(rule, x, s, z):
    x = np.asarray(x, dtype=np.float32)
    return np.clip(QUANTIZE_RULES[rule](x, s, z) + z, -128, 127).astype(np.int8)


def dequantize(q, s, z):
    """The DEQUANTIZE rule (both candidates give the same bits; see FLOATIO.md)."""
    return DEQUANTIZE_RULES["f64_multiply_then_f32"](np.asarray(q), s, z)


def bits_differ(a, b):
    """Count of float32 values whose bit patterns differ."""
    a = np.ascontiguousarray(a, dtype=np.float32).view(np.uint32)
    b = np.ascontiguousarray(b, dtype=np.float32).view(np.uint32)
    return int(np.count_nonzero(a != b))


def quantize_probe(s):
    """Float32 inputs on and next to the rounding ties (k + 0.5) * s, k = -140 .. 140 (both signs, beyond
    the clamp), 3 ulps either side: where the QUANTIZE candidates part."""
    k = np.arange(-140, 141, dtype=np.float32)
    ties = (k + np.float32(0.5)) * np.float32(s)
    vals = [ties]
    up, down = ties.copy(), ties.copy()
    for _ in range(3):
        up, down = np.nextafter(up, np.float32(np.inf)), np.nextafter(down, np.float32(-np.inf))
        vals += [up, down]
    return np.concatenate(vals).astype(np.float32)


def run_floatio(content, x):
    """BUILTIN_REF on the float inputs x [n, beams, 1] (all tensors kept): float32 outputs [n, 2] and the
    int8 QUANTIZE output [n, beams], TANH input [n, 2], TANH output [n, 2]; plus the default resolver's
    float32 outputs [n, 2]."""
    it = interpreter(content, "ref", preserve=True)
    inp, out = it.get_input_details()[0], it.get_output_details()[0]
    if inp["dtype"] != np.float32 or out["dtype"] != np.float32:
        raise ReferenceError(f"float-I/O model has {np.dtype(inp['dtype']).name} input / "
                             f"{np.dtype(out['dtype']).name} output, want float32 / float32")
    qop, tanh = find_op(it, "QUANTIZE", last=False), find_op(it, "TANH")
    if qop is None or tanh is None:
        raise ReferenceError("float-I/O model has no QUANTIZE or no TANH op")
    rows = {"out": [], "xq": [], "pre": [], "tanh": []}
    for i in range(len(x)):
        it.set_tensor(inp["index"], x[i:i + 1])
        it.invoke()
        rows["out"].append(it.get_tensor(out["index"]).reshape(-1).copy())
        rows["xq"].append(it.get_tensor(int(qop["outputs"][0])).reshape(-1).copy())
        rows["pre"].append(it.get_tensor(int(tanh["inputs"][0])).reshape(-1).copy())
        rows["tanh"].append(it.get_tensor(int(tanh["outputs"][0])).reshape(-1).copy())
    rows = {k: np.stack(v) for k, v in rows.items()}
    it = interpreter(content, "default")
    default = []
    for i in range(len(x)):
        it.set_tensor(it.get_input_details()[0]["index"], x[i:i + 1])
        it.invoke()
        default.append(it.get_tensor(it.get_output_details()[0]["index"]).reshape(-1).copy())
    rows["default_out"] = np.stack(default)
    return rows


def floatio_quant(content):
    """((input s, z), (TANH input s, z), (TANH output s, z)) of the float-I/O model."""
    it = interpreter(content, "ref")
    qop, tanh = find_op(it, "QUANTIZE", last=False), find_op(it, "TANH")
    got = []
    for t in (int(qop["outputs"][0]), int(tanh["inputs"][0]), int(tanh["outputs"][0])):
        q = quant(it._get_tensor_details(t, 0))
        if len(q["scales"]) != 1 or len(q["zero_points"]) != 1:
            raise ReferenceError(f"float-I/O model: tensor {t} is not per-tensor quantized ({q})")
        got.append((q["scales"][0], q["zero_points"][0]))
    return tuple(got)


def same_int8_network(floatio, int8io):
    """Differences between the float-I/O model and the int8-I/O one from the ops between QUANTIZE and
    DEQUANTIZE: op names, tensor shapes, dtypes, quantization, constant data. [] = the same network."""
    a, b = interpreter(floatio, "ref"), interpreter(int8io, "ref")
    ops_a = a._get_ops_details()
    ops_b = b._get_ops_details()
    names_a = [op["op_name"] for op in ops_a]
    if names_a[:1] != ["QUANTIZE"] or names_a[-1:] != ["DEQUANTIZE"]:
        return [f"float-I/O ops {names_a} do not start with QUANTIZE and end with DEQUANTIZE"]
    inner = ops_a[1:-1]
    if [op["op_name"] for op in inner] != [op["op_name"] for op in ops_b]:
        return [f"ops {[op['op_name'] for op in inner]} vs {[op['op_name'] for op in ops_b]}"]
    diffs = []
    for oa, ob in zip(inner, ops_b):
        for ta, tb in zip(list(oa["inputs"]) + list(oa["outputs"]), list(ob["inputs"]) + list(ob["outputs"])):
            if (ta < 0) != (tb < 0):
                diffs.append(f"op {oa['index']} {oa['op_name']}: tensor {ta} vs {tb}")
                continue
            if ta < 0:
                continue
            da, db = a._get_tensor_details(int(ta), 0), b._get_tensor_details(int(tb), 0)
            if da["dtype"] != db["dtype"] or list(da["shape"]) != list(db["shape"]) or quant(da) != quant(db):
                diffs.append(f"op {oa['index']} {oa['op_name']}: tensor {da['name']} shape / dtype / quantization")
            elif int(ta) not in (int(t) for op in ops_a for t in op["outputs"]):  # a constant: compare its data
                try:
                    va, vb = a.get_tensor(int(ta)), b.get_tensor(int(tb))
                except ValueError:
                    continue  # the graph input's tensor holds no data before invoke
                if va.tobytes() != vb.tobytes():
                    diffs.append(f"op {oa['index']} {oa['op_name']}: constant {da['name']} data")
    return diffs


def write_floatio_bin(path, tflite_sha, x, rows, qp):
    """Layout: models/quantized/FLOATIO.md (version 1, little-endian, no padding)."""
    n, beams = x.shape[0], x.shape[1]
    out_len = rows["out"].shape[1]
    (s_in, z_in), (s_pre, z_pre), (s_t, z_t) = qp
    header = FLOATIO_MAGIC + struct.pack("<IIII", FLOATIO_VERSION, n, beams, out_len)
    header += struct.pack("<fififi", s_in, z_in, s_pre, z_pre, s_t, z_t)
    header += bytes.fromhex(tflite_sha)
    if len(header) != FLOATIO_HEADER:
        raise ReferenceError(f"{path}: header is {len(header)} bytes, the layout says {FLOATIO_HEADER}")
    with open(path, "wb") as f:
        f.write(header)
        f.write(np.ascontiguousarray(x.reshape(n, beams), dtype="<f4").tobytes())
        f.write(np.ascontiguousarray(rows["out"], dtype="<f4").tobytes())
        for k in ("xq", "pre", "tanh"):
            f.write(np.ascontiguousarray(rows[k], dtype=np.int8).tobytes())


def read_floatio_bin(path):
    """Parses a `_floatio_litert_ref.bin` (FLOATIO.md); returns the header dict and the five sections."""
    with open(path, "rb") as f:
        data = f.read()
    if len(data) < FLOATIO_HEADER or data[:8] != FLOATIO_MAGIC:
        raise ReferenceError(f"{path}: not a float-I/O reference file (magic {data[:8]!r}, {len(data)} bytes)")
    version, n, in_len, out_len = struct.unpack_from("<4I", data, 8)
    if version != FLOATIO_VERSION:
        raise ReferenceError(f"{path}: version {version}, this script reads {FLOATIO_VERSION}")
    s_in, z_in, s_pre, z_pre, s_t, z_t = struct.unpack_from("<fififi", data, 24)
    size = FLOATIO_HEADER + n * (4 * in_len + 4 * out_len + in_len + 2 * out_len)
    if len(data) != size:
        raise ReferenceError(f"{path}: {len(data)} bytes, header says {size}")
    o = FLOATIO_HEADER
    sections = {}
    for key, dtype, width in (("x", "<f4", in_len), ("out", "<f4", out_len), ("xq", np.int8, in_len),
                              ("pre", np.int8, out_len), ("tanh", np.int8, out_len)):
        count = n * width
        sections[key] = np.frombuffer(data, dtype=dtype, count=count, offset=o).reshape(n, width)
        o += count * np.dtype(dtype).itemsize
    head = {"n": n, "in_len": in_len, "out_len": out_len, "input": (s_in, z_in), "tanh_input": (s_pre, z_pre),
            "tanh_output": (s_t, z_t), "tflite_sha256": data[48:80].hex()}
    return head, sections


def floatio(scans, out_dir, log, name=FLOATIO_MODEL):
    """Converts `name` with float input and output (everything else as the int8 conversion), writes the
    .tflite, its tf2onnx QDQ export and the LiteRT BUILTIN_REF rows, and measures how QUANTIZE and
    DEQUANTIZE compute. Returns the report entry."""
    t0 = time.time()
    path, meta, beams, decimation, x, model, fixed, fp32, keras_err = keras_for(name, scans, log)
    content = convert(fixed, x, int8_io=False)
    again = convert(fixed, x, int8_io=False)
    if content != again:
        raise ReferenceError(f"{name}: two float-I/O conversions differ ({sha256_bytes(content)[:16]}.. vs "
                             f"{sha256_bytes(again)[:16]}..): the fixture would not be reproducible")
    int8io = convert(fixed, x, int8_io=True)
    tflite_name, qdq_name, ref_name = floatio_names(name)
    tflite_path = os.path.join(out_dir, tflite_name)
    with open(tflite_path, "wb") as f:
        f.write(content)
    tflite_sha = sha256_bytes(content)
    log(f"{name}: float-I/O conversion {len(content)} B, sha256 {tflite_sha[:16]}.., second conversion identical")
    network_diffs = same_int8_network(content, int8io)
    committed_int8 = os.path.join(out_dir, f"{name}_int8.tflite")
    int8io_is_committed = os.path.exists(committed_int8) and sha256(committed_int8) == sha256_bytes(int8io)
    log(f"{name}: between QUANTIZE and DEQUANTIZE the same network as the int8-I/O conversion: "
        f"{'yes' if not network_diffs else 'NO: ' + '; '.join(network_diffs[:5])}; that conversion is "
        f"{'byte-identical with' if int8io_is_committed else 'NOT the same bytes as'} {committed_int8}")

    qp = floatio_quant(content)
    (s_in, z_in), (s_pre, z_pre), (s_t, z_t) = qp
    rows = run_floatio(content, x)
    xr = x.reshape(len(x), -1)

    # QUANTIZE: the candidates on the recorded scans (BUILTIN_REF, captured in the full model) and, on a
    # cut-down QUANTIZE-only model in both resolvers, on and around every rounding tie.
    from ai_edge_litert import schema_py_generated as fb
    probe = quantize_probe(s_in)
    q_single = run_single(single_op_model(content, fb.BuiltinOperator.QUANTIZE, len(probe)), probe)
    q_scans = run_single(single_op_model(content, fb.BuiltinOperator.QUANTIZE, xr.size), xr.reshape(-1))
    quantize_rules = {}
    for rule in QUANTIZE_RULES:
        want_scans, want_probe = apply_quantize_rule(rule, xr, s_in, z_in), apply_quantize_rule(rule, probe, s_in, z_in)
        quantize_rules[rule] = {
            "ref_full_model_on_scans": int(np.count_nonzero(want_scans != rows["xq"])),
            **{f"{res}_quantize_only_on_scans": int(np.count_nonzero(want_scans.reshape(-1) != q_scans[res]))
               for res in ("ref", "default")},
            **{f"{res}_quantize_only_on_ties": int(np.count_nonzero(want_probe != q_single[res]))
               for res in ("ref", "default")}}
    # BUILTIN_REF is the reference the fixture is for; the default resolver's QUANTIZE (XNNPACK) is reported
    readme_rule = {k: v for k, v in quantize_rules["f32_divide_round_half_away"].items() if k.startswith("ref_")}
    if any(readme_rule.values()):
        raise ReferenceError(f"{name}: BUILTIN_REF's QUANTIZE does not follow the README's input rule: {readme_rule}")
    log(f"{name}: QUANTIZE mismatches per candidate rule (scans: {xr.size} values, ties probe: {probe.size}): "
        + "; ".join(f"{r} {v}" for r, v in quantize_rules.items()))

    # DEQUANTIZE: the candidates on the fixture's TANH outputs (both resolvers' float outputs; the default
    # resolver's int8 TANH output is not visible, so it is compared through the value) and on a cut-down
    # DEQUANTIZE-only model over all 256 int8 values at the model's scale and at non-power-of-two scales.
    q256 = np.arange(-128, 128, dtype=np.int8)
    scales = {"model (TANH output)": (s_t, z_t), "TANH input": (s_pre, z_pre), "input": (s_in, z_in),
              "0.1 / -3": (0.1, -3), "1 / 3 / 5": (1.0 / 3.0, 5)}
    dequantize_rules = {}
    for rule, fn in DEQUANTIZE_RULES.items():
        entry = {"ref_on_scans": bits_differ(fn(rows["tanh"], s_t, z_t), rows["out"])}
        for label, (s, z) in scales.items():
            got = run_single(single_op_model(content, fb.BuiltinOperator.DEQUANTIZE, 256, (s, z)), q256)
            for res in ("ref", "default"):
                entry[f"{res}_dequantize_only_256_at_{label}"] = bits_differ(fn(q256, np.float32(s), z), got[res])
        dequantize_rules[rule] = entry
    log(f"{name}: DEQUANTIZE bit mismatches per candidate rule: "
        + "; ".join(f"{r} {v}" for r, v in dequantize_rules.items()))
    if any(dequantize_rules["f64_multiply_then_f32"].values()):
        raise ReferenceError(f"{name}: DEQUANTIZE does not follow double(scale) * (q - z) rounded to float32")

    # the int8 fixture's rows: the same int8 inputs, TANH inputs and outputs?
    vs_int8_fixture = None
    int8_ref = os.path.join(out_dir, f"{name}_int8_litert_ref.bin")
    if os.path.exists(int8_ref):
        head8, rows8 = read_ref_bin(int8_ref)
        o = head8["in_len"]
        vs_int8_fixture = {
            "file": os.path.basename(int8_ref),
            "int8_inputs_differing": int(np.count_nonzero(rows8[:, :o] != rows["xq"])),
            "int8_outputs_differing": int(np.count_nonzero(rows8[:, o:o + head8["out_len"]] != rows["tanh"])),
            "pre_tanh_differing": int(np.count_nonzero(rows8[:, o + head8["out_len"]:] != rows["pre"]))}
        log(f"{name}: float-I/O BUILTIN_REF int8 values vs {int8_ref}: {vs_int8_fixture}")

    default_diff = bits_differ(rows["default_out"], rows["out"])
    steps = np.abs(np.round((rows["default_out"].astype(np.float64) - rows["out"]) / s_t)).astype(int)
    log(f"{name}: default resolver vs BUILTIN_REF float outputs: {default_diff}/{rows['out'].size} differ")

    write_floatio_bin(os.path.join(out_dir, ref_name), tflite_sha, x, rows, qp)
    qdq_path = os.path.join(out_dir, qdq_name)
    qdq_proto, qdq_ops = tf2onnx_qdq(tflite_path, qdq_path)
    with tempfile.TemporaryDirectory() as tmp:
        again_path = os.path.join(tmp, qdq_name)
        tf2onnx_qdq(tflite_path, again_path)
        qdq_reproducible = sha256(again_path) == sha256(qdq_path)
    qdq = {}
    for label, optimized in (("ort_optimized", True), ("ort_no_optimization", False)):
        got = run_qdq(qdq_path, x, optimized, input_type="tensor(float)")
        qdq[label] = {"bit_identical_values": rows["out"].size - bits_differ(got, rows["out"]),
                      "values": int(rows["out"].size),
                      "max_abs_difference": float(np.max(np.abs(got.astype(np.float64) - rows["out"])))}
    log(f"{name}: float-I/O QDQ ONNX ({', '.join(qdq_ops)}), reproducible {qdq_reproducible}, onnxruntime vs "
        f"BUILTIN_REF: {qdq}")
    log(f"{name}: float-I/O fixture done in {time.time() - t0:.0f} s")
    return {
        "model": name, "onnx_sha256": sha256(path),
        "tflite": tflite_name, "tflite_sha256": tflite_sha, "tflite_bytes": len(content),
        "conversion_reproducible": True,
        "ops": [op["op_name"] for op in interpreter(content, "ref")._get_ops_details()],
        "int8_network_differences_vs_int8_io": network_diffs,
        "int8_io_conversion_is_committed_file": int8io_is_committed,
        "quantization": {"input": {"scale": s_in, "zero_point": z_in},
                         "tanh_input": {"scale": s_pre, "zero_point": z_pre},
                         "tanh_output": {"scale": s_t, "zero_point": z_t}},
        "quantize_rule_mismatches": quantize_rules, "quantize_tie_probe_values": int(probe.size),
        "dequantize_rule_bit_mismatches": dequantize_rules,
        "vs_int8_fixture": vs_int8_fixture,
        "default_vs_ref": {"values_differing": default_diff, "values": int(rows["out"].size),
                           "step_histogram": {str(k): int(v) for k, v in zip(*np.unique(steps, return_counts=True))}},
        "accuracy_vs_fp32": {"builtin_ref": physical_errors(rows["tanh"], (s_t, z_t), fp32, meta, path)},
        "litert_ref": ref_name, "litert_ref_bytes": os.path.getsize(os.path.join(out_dir, ref_name)),
        "litert_ref_sha256": sha256(os.path.join(out_dir, ref_name)),
        "qdq_onnx": qdq_name, "qdq_onnx_sha256": sha256(qdq_path), "qdq_onnx_bytes": os.path.getsize(qdq_path),
        "qdq_reproducible": qdq_reproducible, "qdq_ops": qdq_ops, "qdq_vs_litert_ref": qdq,
    }


def verify_floatio(out_dir, scans, log, name=FLOATIO_MODEL):
    """--verify for the float-I/O fixture: header sha256 = the .tflite's, stored inputs = the preprocessed
    recorded scans (bit for bit), stored int8 inputs = the README rule, LiteRT BUILTIN_REF on the stored
    float inputs reproduces every stored value (float outputs bit for bit), and the float outputs are the
    int8 TANH outputs dequantized. Returns the number of failed checks."""
    tflite_name, qdq_name, ref_name = floatio_names(name)
    paths = [os.path.join(out_dir, f) for f in (tflite_name, qdq_name, ref_name)]
    for p in paths:
        if not os.path.exists(p):
            raise ReferenceError(f"{p}: missing; run models/tflite_int8.py --floatio")
    tflite_path, qdq_path, ref_path = paths
    head, sec = read_floatio_bin(ref_path)
    with open(tflite_path, "rb") as f:
        content = f.read()
    problems = []
    if head["tflite_sha256"] != sha256_bytes(content):
        problems.append(f"header sha256 {head['tflite_sha256'][:16]}.. is not {tflite_path}'s {sha256_bytes(content)[:16]}..")
    _, meta = onnx_metadata(os.path.join(HERE, f"{name}.onnx"))
    decimation = int(meta_float(meta, "tinylidar.scan.decimation", name))
    x = model_inputs(scans, decimation, head["in_len"], ref_path)
    if bits_differ(x.reshape(head["n"], -1), sec["x"]):
        problems.append(f"{bits_differ(x.reshape(head['n'], -1), sec['x'])} stored float inputs differ from the recorded scans")
    if not np.array_equal(apply_quantize_rule("f32_divide_round_half_away", sec["x"], *head["input"]), sec["xq"]):
        problems.append("stored int8 inputs are not the float inputs quantized by the README rule")
    if floatio_quant(content) != (head["input"], head["tanh_input"], head["tanh_output"]):
        problems.append(f"header quantization {head['input']} {head['tanh_input']} {head['tanh_output']} is not the "
                        f".tflite's {floatio_quant(content)}")
    rows = run_floatio(content, np.ascontiguousarray(sec["x"].reshape(head["n"], head["in_len"], 1), dtype=np.float32))
    if bits_differ(rows["out"], sec["out"]):
        problems.append(f"BUILTIN_REF float outputs differ from the stored ones in {bits_differ(rows['out'], sec['out'])} values")
    for key in ("xq", "pre", "tanh"):
        if not np.array_equal(rows[key], sec[key]):
            problems.append(f"BUILTIN_REF {key} values differ from the stored ones")
    if bits_differ(dequantize(sec["tanh"], *head["tanh_output"]), sec["out"]):
        problems.append("stored float outputs are not the stored int8 TANH outputs dequantized")
    import onnx
    proto = onnx.load(qdq_path)
    if proto.graph.input[0].type.tensor_type.elem_type != onnx.TensorProto.FLOAT:
        problems.append(f"{qdq_path}: input is not float")
    for p in problems:
        log(f"FAIL {ref_path}: {p}")
    if not problems:
        log(f"ok   {ref_path}: {head['n']} rows reproduce (sha256, float inputs, int8 inputs, TANH in / out, "
            "float outputs bit for bit)")
    return len(problems)


def print_table(models, log):
    log("")
    log("int8 vs fp32 (onnxruntime) on the 400 recorded scans; default = LiteRT default resolver (XNNPACK), "
        "ref = BUILTIN_REF")
    log(f"{'model':<16}{'resolver':<9}{'steer MAE deg':>14}{'steer max deg':>14}{'speed MAE m/s':>14}"
        f"{'speed max m/s':>14}   default!=ref (values, steps)")
    for name, r in models.items():
        for res in ("default", "builtin_ref", "tflm"):
            if res not in r["accuracy_vs_fp32"]:
                continue
            a = r["accuracy_vs_fp32"][res]
            extra = ""
            if res == "default":
                dv = r["default_vs_ref"]
                extra = f"   {dv['values_differing']}/800 {dv['step_histogram']}"
            if res == "tflm":
                dv = r["tflm_vs_ref"]
                extra = f"   tflm!=ref {dv['values_differing']}/800 {dv['step_histogram']}"
            log(f"{name:<16}{res:<9}{a['steering_mae_deg']:>14.4f}{a['steering_max_deg']:>14.4f}"
                f"{a['speed_mae_m_s']:>14.4f}{a['speed_max_m_s']:>14.4f}{extra}")
    for name, r in models.items():
        fx = r.get("fixtures")
        if fx:
            q = fx["qdq_vs_litert_ref"]
            log(f"{name}: QDQ ONNX vs BUILTIN_REF bit-identical: optimized ORT "
                f"{q['ort_optimized']['bit_identical_values']}/{q['ort_optimized']['values']}, "
                f"no-optimization ORT {q['ort_no_optimization']['bit_identical_values']}/"
                f"{q['ort_no_optimization']['values']}")


def read_ref_bin(path):
    """Parses a `_litert_ref.bin` by its documented layout (README.md); returns header dict and rows."""
    with open(path, "rb") as f:
        data = f.read()
    if len(data) < 84 or data[:8] != REF_MAGIC:
        raise ReferenceError(f"{path}: not a litert_ref file (magic {data[:8]!r}, {len(data)} bytes)")
    version, n, in_len, out_len, pre_len = struct.unpack_from("<5I", data, 8)
    if version != REF_VERSION:
        raise ReferenceError(f"{path}: version {version}, this script reads {REF_VERSION}")
    s_in, z_in, s_out, z_out, s_pre, z_pre = struct.unpack_from("<fififi", data, 28)
    row = in_len + out_len + pre_len
    if len(data) != 84 + n * row:
        raise ReferenceError(f"{path}: {len(data)} bytes, header says {84 + n * row}")
    rows = np.frombuffer(data, dtype=np.int8, offset=84).reshape(n, row)
    return {"n": n, "in_len": in_len, "out_len": out_len, "pre_len": pre_len, "input": (s_in, z_in),
            "output": (s_out, z_out), "pre": (s_pre, z_pre), "tflite_sha256": data[52:84].hex()}, rows


def verify(out_dir, names, log, with_tflm=True):
    """Re-checks the committed files without converting anything: each models/<name>.onnx is the one the
    report was made from (a retrained model makes the fixtures stale), the sha256 in each
    `_litert_ref.bin` header matches its .tflite, the stored inputs are the recorded scans quantized by
    the documented rule, and LiteRT BUILTIN_REF on those inputs gives the stored outputs and pre-TANH
    values. Returns the number of failed checks."""
    scans = load_scans()
    failures = 0
    report_path = os.path.join(out_dir, "tflite_int8_report.json")
    if not os.path.exists(report_path):
        raise ReferenceError(f"{report_path}: missing; run models/tflite_int8.py")
    with open(report_path) as f:
        made_from = {k: v["onnx_sha256"] for k, v in json.load(f)["models"].items()}
    for name in names:
        onnx_path = os.path.join(HERE, f"{name}.onnx")
        if made_from.get(name) != sha256(onnx_path):
            log(f"FAIL {onnx_path}: sha256 {sha256(onnx_path)[:16]}.. is not the one {report_path} was made from "
                f"({str(made_from.get(name))[:16]}..): re-run models/tflite_int8.py")
            failures += 1
        if name not in FIXTURE_MODELS:
            continue
        ref_path = os.path.join(out_dir, f"{name}_int8_litert_ref.bin")
        tflite_path = os.path.join(out_dir, f"{name}_int8.tflite")
        for p in (ref_path, tflite_path):
            if not os.path.exists(p):
                raise ReferenceError(f"{p}: missing; run models/tflite_int8.py --models {name}")
        head, rows = read_ref_bin(ref_path)
        with open(tflite_path, "rb") as f:
            content = f.read()
        problems = []
        if head["tflite_sha256"] != sha256_bytes(content):
            problems.append(f"header sha256 {head['tflite_sha256'][:16]}.. is not {tflite_path}'s {sha256_bytes(content)[:16]}..")
        _, meta = onnx_metadata(os.path.join(HERE, f"{name}.onnx"))
        decimation = int(meta_float(meta, "tinylidar.scan.decimation", name))
        x = model_inputs(scans, decimation, head["in_len"], ref_path)
        xq = rows[:, :head["in_len"]].reshape(head["n"], head["in_len"], 1)
        want_q = quantize_input(x, *head["input"])
        if not np.array_equal(want_q, xq):
            problems.append(f"{int(np.count_nonzero(want_q != xq))} stored input values differ from the quantized recorded scans")
        out, pre = run_litert(content, np.ascontiguousarray(xq), "ref", want_pretanh=head["pre_len"] > 0)
        o = head["in_len"]
        if not np.array_equal(out, rows[:, o:o + head["out_len"]]):
            problems.append("BUILTIN_REF outputs differ from the stored ones")
        if head["pre_len"] and not np.array_equal(pre, rows[:, o + head["out_len"]:]):
            problems.append("BUILTIN_REF pre-TANH values differ from the stored ones")
        for p in problems:
            log(f"FAIL {ref_path}: {p}")
        if not problems:
            log(f"ok   {ref_path}: {head['n']} rows reproduce (sha256, inputs, outputs, pre-TANH)")
        failures += len(problems)
        tflm_path = os.path.join(out_dir, f"{name}_int8_tflm_ref.bin")
        if with_tflm:
            if not os.path.exists(tflm_path):
                raise ReferenceError(f"{tflm_path}: missing; run models/tflite_int8.py --models {name} (or --verify --no-tflm)")
            t_head, t_rows = read_ref_bin(tflm_path)
            pre_tensor = int(find_op(interpreter(content, "ref"), "TANH")["inputs"][0])
            t_out, t_pre, _ = run_tflm(tflite_path, np.ascontiguousarray(xq), pre_tensor)
            o = t_head["in_len"]
            ok = (t_head["tflite_sha256"] == sha256_bytes(content) and np.array_equal(t_rows[:, :o], rows[:, :o])
                  and np.array_equal(t_out, t_rows[:, o:o + t_head["out_len"]])
                  and np.array_equal(t_pre, t_rows[:, o + t_head["out_len"]:]))
            log(f"{'ok  ' if ok else 'FAIL'} {tflm_path}: TFLM {'reproduces' if ok else 'does not reproduce'} the rows")
            failures += 0 if ok else 1
    if FLOATIO_MODEL in names:
        failures += verify_floatio(out_dir, scans, log)
    return failures


def markdown(report, out_dir):
    """The README tables (files, accuracy, checks) from a written report."""
    lines = ["| file | bytes | sha256 |", "|---|---|---|"]
    names = sorted(f for f in os.listdir(out_dir) if f.endswith((".tflite", ".onnx", ".bin", ".json")))
    for f in names:
        path = os.path.join(out_dir, f)
        lines.append(f"| {f} | {os.path.getsize(path)} | {sha256(path)} |")
    for name, r in report["models"].items():
        lines.append(f"| (source) models/{r['onnx']} | {os.path.getsize(os.path.join(HERE, r['onnx']))} | {r['onnx_sha256']} |")
    lines.append(f"| (source) {report['scans']['file']} | {os.path.getsize(SCANS_PATH)} | {report['scans']['sha256']} |")
    lines += ["", "| model | runtime | steering MAE deg | steering max deg | speed MAE m/s | speed max m/s | "
              "issue 5 targets (TinyLidarNet) |", "|---|---|---|---|---|---|---|"]
    for name, r in report["models"].items():
        for res, label in (("default", "LiteRT default (XNNPACK)"), ("builtin_ref", "LiteRT BUILTIN_REF"),
                           ("tflm", "TFLite Micro")):
            if res not in r["accuracy_vs_fp32"]:
                continue
            a = r["accuracy_vs_fp32"][res]
            missed = [what for what, bad in (("steering MAE", a["steering_mae_deg"] > TARGET_STEER_MAE_DEG),
                                             ("steering max", a["steering_max_deg"] > TARGET_STEER_MAX_DEG),
                                             ("speed MAE", a["speed_mae_m_s"] > TARGET_SPEED_MAE_M_S)) if bad]
            target = ("-" if not name.startswith("tinylidarnet") else
                      "met" if not missed else "missed: " + ", ".join(missed))
            lines.append(f"| {name} | {label} | {a['steering_mae_deg']:.3f} | {a['steering_max_deg']:.3f} | "
                         f"{a['speed_mae_m_s']:.4f} | {a['speed_max_m_s']:.4f} | {target} |")
    lines += ["", "| model | default != REF (of 800 values) | steps (count) | TFLM != REF: outputs (steps) / pre-TANH / "
              "outputs with equal pre-TANH | QDQ ONNX in onnxruntime == REF | "
              "CONV_2D mismatches double / single rounding | FC mismatches double / single / float64 round | "
              "numpy emulation != REF / != TFLM |",
              "|---|---|---|---|---|---|---|---|"]
    for name, r in report["models"].items():
        d = r["default_vs_ref"]
        steps = ", ".join(f"{k}: {v}" for k, v in d["step_histogram"].items())
        fx = r.get("fixtures")
        qdq = (f"{fx['qdq_vs_litert_ref']['ort_optimized']['bit_identical_values']}/800 (no graph opt: "
               f"{fx['qdq_vs_litert_ref']['ort_no_optimization']['bit_identical_values']}/800)") if fx else "-"
        tot = {}
        for layer in r["requantization_vs_ref"]:
            t = tot.setdefault(layer["op"], {"values": 0})
            t["values"] += layer["values"]
            for k, v in layer["mismatches"].items():
                t[k] = t.get(k, 0) + v
        conv = tot.get("CONV_2D")
        conv_s = f"{conv['gemmlowp_double_rounding']} / {conv['single_rounding']} of {conv['values']}" if conv else "-"
        fc = tot["FULLY_CONNECTED"]
        fc_s = f"{fc['gemmlowp_double_rounding']} / {fc['single_rounding']} / {fc['float64_round']} of {fc['values']}"
        t = r.get("tflm_vs_ref")
        tflm_s = (f"{t['values_differing']} ({', '.join(f'{k}: {v}' for k, v in t['step_histogram'].items())}) / "
                  f"{t['pre_tanh_values_differing']} / {t['outputs_differing_with_equal_pre_tanh']}") if t else "-"
        e = r.get("emulation", {})
        emu = (f"{e['fc_float64_round_vs_ref']['output_mismatches']} / "
               f"{e['all_gemmlowp_vs_tflm']['output_mismatches'] if 'all_gemmlowp_vs_tflm' in e else '-'}") if e else "-"
        lines.append(f"| {name} | {d['values_differing']} | {steps} | {tflm_s} | {qdq} | {conv_s} | {fc_s} | {emu} |")
    return "\n".join(lines)


def versions():
    import importlib.metadata as md
    out = {}
    for pkg in ("tensorflow-cpu", "keras", "ai-edge-litert", "tf2onnx", "onnx", "onnxruntime", "numpy", "mcap", "mcap-ros2-support"):
        try:
            out[pkg] = md.version(pkg)
        except md.PackageNotFoundError:
            out[pkg] = None
    return out


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--models", nargs="+", default=ALL_MODELS, metavar="NAME", help="models (default: all six)")
    parser.add_argument("--out", default=os.path.join(HERE, "quantized"), help="output folder (default models/quantized)")
    parser.add_argument("--verify", action="store_true",
                        help="only re-check the written _litert_ref.bin fixtures against LiteRT (fast, converts nothing)")
    parser.add_argument("--markdown", action="store_true",
                        help="only print the README tables from the written report and files, convert nothing")
    parser.add_argument("--floatio", action="store_true",
                        help=f"only (re)make the float-I/O fixture of {FLOATIO_MODEL} (also part of the full run)")
    parser.add_argument("--no-tflm", action="store_true",
                        help="skip the TensorFlow Lite Micro comparison and _tflm_ref.bin (needs /opt/tflmvenv)")
    parser.add_argument("--tflm-worker", nargs=4, metavar=("TFLITE", "IN_NPY", "OUT_NPZ", "PRE_TENSOR"),
                        help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.tflm_worker:
        tflite_path, src, dst, pre = args.tflm_worker
        return tflm_worker(tflite_path, src, dst, int(pre))
    if args.verify:
        try:
            failures = verify(args.out, args.models, lambda m: print(m, flush=True), with_tflm=not args.no_tflm)
        except ReferenceError as e:
            print(f"error: {e}", file=sys.stderr)
            return 1
        return 1 if failures else 0
    if args.markdown:
        with open(os.path.join(args.out, "tflite_int8_report.json")) as f:
            print(markdown(json.load(f), args.out))
        return 0
    for name in args.models:
        if name not in ALL_MODELS:
            print(f"error: unknown model {name!r}; known: {', '.join(ALL_MODELS)}", file=sys.stderr)
            return 2
    import tensorflow as tf
    tf.config.threading.set_inter_op_parallelism_threads(1)
    tf.config.threading.set_intra_op_parallelism_threads(1)
    os.makedirs(args.out, exist_ok=True)

    def log(msg):
        print(msg, flush=True)

    try:
        scans = load_scans()
        models, floatio_entry = {}, None
        report_path = os.path.join(args.out, "tflite_int8_report.json")
        if os.path.exists(report_path) and (args.floatio or set(args.models) != set(ALL_MODELS)):
            with open(report_path) as f:
                old = json.load(f)
            models = old.get("models", {})  # keep the other models' entries
            floatio_entry = old.get("floatio")
        if not args.floatio:
            for name in args.models:
                models[name] = process(name, scans, args.out, log, use_tflm=not args.no_tflm)
            models = {k: models[k] for k in ALL_MODELS if k in models}
        if args.floatio or FLOATIO_MODEL in args.models:
            floatio_entry = floatio(scans, args.out, log)
    except ReferenceError as e:
        print(f"error: {e}", file=sys.stderr)
        return 1
    report = {"scans": {"file": os.path.relpath(SCANS_PATH, os.path.dirname(HERE)), "sha256": sha256(SCANS_PATH),
                        "count": int(len(scans)), "clip_m": [0.0, RANGE_MAX_M]},
              "versions": versions(), "models": models}
    if floatio_entry is not None:
        report["floatio"] = floatio_entry
    with open(report_path, "w") as f:
        json.dump(report, f, indent=1)
        f.write("\n")
    print_table(models, log)
    return 0


if __name__ == "__main__":
    sys.exit(main())
