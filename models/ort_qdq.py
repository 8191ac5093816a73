#!/usr/bin/env python3
"""An onnxruntime `quantize_static` QDQ fixture (issue 5, item 6: the second QDQ dialect).

Quantizes models/tinylidarnet_l_torch.onnx (the PyTorch-layout export of the trained L: Conv with
bias, Flatten, Gemm) with onnxruntime's static quantizer, QDQ format, int8 activations and per-channel
int8 weights, min/max calibration on the 400 recorded scans (clipped to [0, 10] m), after
`quant_pre_process`. Writes

  models/quantized/tinylidarnet_l_torch_ort_qdq.onnx   the QDQ model
  models/quantized/tinylidarnet_l_torch_ort_outputs.bin onnxruntime's float outputs on every scan:
      8 bytes magic `TLORTOUT`, u32 rows, u32 outputs, then rows x outputs f32 (little-endian)

onnxruntime runs the file in float between the Q/DQ pairs, so it is an independent reference within
a few int8 steps, not a bit-exact one (the .tflite fixtures are the bit-exact ones).

Run (from the repository root):  /opt/tlvenv/bin/python models/ort_qdq.py
Needs onnx, onnxruntime 1.32, numpy, mcap, mcap-ros2-support (all in /opt/tlvenv).
"""
import os
import struct
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)

import tflite_int8  # noqa: E402  (scan loading, shared with the TFLite references)

SOURCE = os.path.join(HERE, "tinylidarnet_l_torch.onnx")
OUT_DIR = os.path.join(HERE, "quantized")
QDQ = os.path.join(OUT_DIR, "tinylidarnet_l_torch_ort_qdq.onnx")
OUTPUTS = os.path.join(OUT_DIR, "tinylidarnet_l_torch_ort_outputs.bin")
MAGIC = b"TLORTOUT"


def main():
    import onnx
    import onnxruntime as ort
    from onnxruntime.quantization import CalibrationDataReader, QuantFormat, QuantType, quantize_static
    from onnxruntime.quantization.shape_inference import quant_pre_process

    scans = tflite_int8.load_scans()
    proto = onnx.load(SOURCE)
    input_name = proto.graph.input[0].name
    # [N, 1, 1081]: the torch layout, every beam.
    x = np.ascontiguousarray(scans[:, None, :], dtype=np.float32)

    class Reader(CalibrationDataReader):
        def __init__(self):
            self.rows = iter([{input_name: x[i:i + 1]} for i in range(len(x))])

        def get_next(self):
            return next(self.rows, None)

    pre = QDQ + ".pre.onnx"
    quant_pre_process(SOURCE, pre, skip_optimization=False, skip_symbolic_shape=True)
    quantize_static(pre, QDQ, Reader(), quant_format=QuantFormat.QDQ, per_channel=True,
                    activation_type=QuantType.QInt8, weight_type=QuantType.QInt8)
    os.remove(pre)
    model = onnx.load(QDQ)
    ops = sorted({n.op_type for n in model.graph.node})
    print(f"{QDQ}: {len(model.graph.node)} nodes, ops {ops}")

    session = ort.InferenceSession(QDQ, providers=["CPUExecutionProvider"])
    outputs = np.concatenate([session.run(None, {input_name: x[i:i + 1]})[0] for i in range(len(x))])
    with open(OUTPUTS, "wb") as f:
        f.write(MAGIC + struct.pack("<II", outputs.shape[0], outputs.shape[1]))
        f.write(outputs.astype("<f4").tobytes())
    print(f"{OUTPUTS}: {outputs.shape[0]} rows x {outputs.shape[1]} outputs")


if __name__ == "__main__":
    main()
