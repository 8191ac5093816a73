#!/usr/bin/env python3
"""Trains the six TinyLidarNet / MLP256 models on the committed expert demonstrations and exports them.

Recipe (TinyLidarNet paper, Zarrar et al.): behavioural cloning of an expert; inputs are LiDAR ranges
in metres clipped at 10 m; labels are the expert's steering angle in radians and its speed divided by
V_MAX_M_S (so in [0, 1]); Huber loss, Adam lr 5e-5, batch 64, 20 epochs, random 85/15 train/validation
split. The L / M / S models take every / every 2nd / every 4th beam of the 1081-beam scan.

Architectures and exporters come from make_models.py (one shared definition). Every model is exported
with tf2onnx exactly as make_models.py does (opset 13, canonical constant names, input `scan`
[N, beams, 1], output `controls` [N, 2]) and carries `tinylidar.*` metadata_props describing the
scan layout and the output scaling. tinylidarnet_l_torch.onnx carries the trained L weights in the
PyTorch layout.

Run (writes models/*.onnx and models/training_log.json, prints sha256):
    /opt/tlvenv/bin/python models/train.py [--epochs N] [--out DIR]
--epochs changes the recipe (for experiments only; the committed models use the default 20).
Needs: tensorflow-cpu, tf2onnx, onnx, numpy, mcap, mcap-ros2-support.
"""
import argparse
import hashlib
import json
import math
import os
import random
import sys
import time

# tf2onnx orders folded constants by iterating Python sets: pin the hash seed (as make_models.py does)
# so the exported bytes are reproducible.
if os.environ.get("PYTHONHASHSEED") != "0":
    os.environ["PYTHONHASHSEED"] = "0"
    os.execv(sys.executable, [sys.executable] + sys.argv)
os.environ.setdefault("TF_CPP_MIN_LOG_LEVEL", "3")

import numpy as np  # noqa: E402
import tensorflow as tf  # noqa: E402
from mcap_ros2.reader import read_ros2_messages  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import make_models  # noqa: E402

DATA_DIR = os.path.join(HERE, "data")
# train_00..02: the default generated tracks; train_04..11: the "technical" preset (narrow, tight
# corners like the F1TENTH race maps) with strong recovery perturbations. train_03 is held out.
TRAINING_FILES = [f"demo_train_{i:02}.mcap" for i in (0, 1, 2, 4, 5, 6, 7, 8, 9, 10, 11)]
SCAN_TOPIC, DRIVE_TOPIC = "/scan", "/drive"

SEED = 20261212
HOKUYO_BEAMS = 1081
ANGLE_MIN_RAD = -2.35619449  # -135 deg, the first beam
ANGLE_INCREMENT_DEG = 0.25
RANGE_MAX_M = 10.0
# Speed normalisation: the expert's speed cap (sim ExpertConfig::default().speed_max_m_s). Declared,
# not taken from the data, so the output scale does not depend on which laps were recorded; the
# loader checks that no label exceeds it.
V_MAX_M_S = 8.0
STEER_MAX_RAD = 0.4189  # vehicle limit; tanh covers it with margin

LEARNING_RATE = 5e-5
BATCH = 64
EPOCHS = 20
VAL_FRACTION = 0.15
DECIMATION = {"l": 1, "m": 2, "s": 4}


def load_demonstration(path):
    """Scans [n, 1081] (m) and labels [n, 2] (steering rad, speed m/s) paired by stamp."""
    scans, drives = {}, {}
    for i, m in enumerate(read_ros2_messages(path, topics=[SCAN_TOPIC, DRIVE_TOPIC])):
        msg, stamp = m.ros_msg, m.ros_msg.header.stamp
        key = stamp.sec * 1_000_000_000 + stamp.nanosec
        if m.channel.topic == SCAN_TOPIC:
            if len(msg.ranges) != HOKUYO_BEAMS:
                raise ValueError(f"{path}: message {i} on {SCAN_TOPIC} has {len(msg.ranges)} ranges, want {HOKUYO_BEAMS}")
            if abs(msg.angle_min - ANGLE_MIN_RAD) > 1e-6 or abs(math.degrees(msg.angle_increment) - ANGLE_INCREMENT_DEG) > 1e-6:
                raise ValueError(f"{path}: message {i}: angle_min {msg.angle_min} / increment {msg.angle_increment} "
                                 "is not the UST-10LX layout")
            scans[key] = np.asarray(msg.ranges, dtype=np.float32)
        else:
            drives[key] = (msg.drive.steering_angle, msg.drive.speed)
    if set(scans) != set(drives):
        raise ValueError(f"{path}: {len(scans)} scans and {len(drives)} drive commands do not pair up by stamp")
    keys = sorted(scans)
    x = np.stack([scans[k] for k in keys])
    y = np.asarray([drives[k] for k in keys], dtype=np.float32)
    if not np.all(np.isfinite(x)):
        bad = int(np.argwhere(~np.isfinite(x))[0][0])
        raise ValueError(f"{path}: scan {bad} holds a non-finite range")
    if y[:, 1].max() > V_MAX_M_S or y[:, 1].min() < 0:
        raise ValueError(f"{path}: speed labels span [{y[:, 1].min()}, {y[:, 1].max()}] m/s, outside [0, V_MAX {V_MAX_M_S}]")
    if np.abs(y[:, 0]).max() > STEER_MAX_RAD + 1e-4:
        raise ValueError(f"{path}: steering label {np.abs(y[:, 0]).max()} rad exceeds {STEER_MAX_RAD}")
    return x, y


def load_all():
    """All samples, targets (steering rad, speed / V_MAX) and the train / validation indices.

    As in the paper's train.py, each demonstration file is shuffled (seeded) and split 85/15 on its
    own, so every track contributes to both sets."""
    xs, ys, train_idx, val_idx = [], [], [], []
    offset = 0
    for i, name in enumerate(TRAINING_FILES):
        x, y = load_demonstration(os.path.join(DATA_DIR, name))
        order = np.random.default_rng([SEED, i]).permutation(len(x)) + offset
        n_train = int(round((1.0 - VAL_FRACTION) * len(x)))
        train_idx.append(order[:n_train])
        val_idx.append(order[n_train:])
        offset += len(x)
        xs.append(x)
        ys.append(y)
    x = np.clip(np.concatenate(xs), 0.0, RANGE_MAX_M)
    y = np.concatenate(ys)
    targets = np.stack([y[:, 0], y[:, 1] / V_MAX_M_S], axis=1).astype(np.float32)
    return x, targets, np.sort(np.concatenate(train_idx)), np.sort(np.concatenate(val_idx))


def check_export(path, x_nlc, want, channels_first=False):
    """Largest |onnxruntime - Keras| over `x_nlc` for the exported file; fails above 1e-4."""
    import onnxruntime as ort
    sess = ort.InferenceSession(path, providers=["CPUExecutionProvider"])
    feed = np.transpose(x_nlc, (0, 2, 1)) if channels_first else x_nlc
    got = sess.run(["controls"], {"scan": np.ascontiguousarray(feed, dtype=np.float32)})[0]
    err = float(np.max(np.abs(got - want)))
    if err > 1e-4:
        raise RuntimeError(f"{path}: onnxruntime differs from Keras by {err} on the validation scans")
    return err


def metadata(beams, decimation):
    return {
        "tinylidar.scan.beams": str(beams),
        "tinylidar.scan.angle_min_rad": f"{ANGLE_MIN_RAD}",
        "tinylidar.scan.angle_increment_rad": f"{math.radians(ANGLE_INCREMENT_DEG * decimation):.10g}",
        "tinylidar.scan.range_max_m": "10",
        "tinylidar.scan.decimation": str(decimation),
        "tinylidar.input.scale": "1",
        "tinylidar.output.steering.offset": "0",
        "tinylidar.output.steering.scale": "1",
        "tinylidar.output.speed.offset": "0",
        "tinylidar.output.speed.scale": f"{V_MAX_M_S:g}",
        "tinylidar.training.data": ",".join(TRAINING_FILES),
    }


def sha256(path):
    with open(path, "rb") as f:
        return hashlib.sha256(f.read()).hexdigest()


def seed_everything(seed):
    random.seed(seed)
    np.random.seed(seed)
    tf.keras.utils.set_random_seed(seed)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--epochs", type=int, default=EPOCHS, help=f"epochs (recipe: {EPOCHS})")
    parser.add_argument("--out", default=HERE, help="output directory (default: models/)")
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)
    tf.config.experimental.enable_op_determinism()
    tf.config.threading.set_inter_op_parallelism_threads(1)
    tf.config.threading.set_intra_op_parallelism_threads(2)

    t0 = time.time()
    x, y, train_idx, val_idx = load_all()
    n, n_val = len(x), len(val_idx)
    print(f"{n} samples from {len(TRAINING_FILES)} files ({n - n_val} train / {n_val} val), loaded in {time.time() - t0:.1f} s")

    huber = tf.keras.losses.Huber()
    log = {"recipe": {"loss": "huber(delta=1)", "optimizer": "adam", "learning_rate": LEARNING_RATE, "batch": BATCH,
                      "epochs": args.epochs, "val_fraction": VAL_FRACTION, "seed": SEED, "v_max_m_s": V_MAX_M_S,
                      "range_clip_m": RANGE_MAX_M, "data": TRAINING_FILES, "samples": n, "train": n - n_val, "val": n_val},
           "models": {}}
    written = []
    for kind in ("tinylidarnet", "mlp256"):
        for variant, dec in DECIMATION.items():
            name = f"{kind}_{variant}"
            beams = len(range(0, HOKUYO_BEAMS, dec))
            xd = x[:, ::dec, None]
            seed_everything(SEED)
            model = make_models.keras_model(kind, beams)
            model.compile(optimizer=tf.keras.optimizers.Adam(learning_rate=LEARNING_RATE), loss=huber)
            t1 = time.time()
            hist = model.fit(xd[train_idx], y[train_idx], batch_size=BATCH, epochs=args.epochs,
                             validation_data=(xd[val_idx], y[val_idx]), shuffle=True, verbose=0)
            seconds = time.time() - t1
            train_loss = float(model.evaluate(xd[train_idx], y[train_idx], batch_size=256, verbose=0))
            val_loss = float(model.evaluate(xd[val_idx], y[val_idx], batch_size=256, verbose=0))
            pred = model.predict(xd[val_idx], batch_size=256, verbose=0)
            steer_mae = float(np.mean(np.abs(pred[:, 0] - y[val_idx, 0])))
            speed_mae = float(np.mean(np.abs(pred[:, 1] - y[val_idx, 1])) * V_MAX_M_S)
            meta = metadata(beams, dec)
            path = os.path.join(args.out, f"{name}.onnx")
            make_models.export_tf2onnx(model, beams, path, meta)
            written.append(path)
            onnx_err = check_export(path, xd[val_idx], pred)
            if name == "tinylidarnet_l":
                torch_path = os.path.join(args.out, f"{name}_torch.onnx")
                make_models.export_torch_style(model, beams, torch_path, meta)
                written.append(torch_path)
                torch_err = check_export(torch_path, xd[val_idx], pred, channels_first=True)
                print(f"{name}_torch: max |onnxruntime - Keras| {torch_err:.2e}")
            log["models"][name] = {
                "beams": beams, "decimation": dec, "params": int(model.count_params()),
                "epoch_train_loss": [round(float(v), 6) for v in hist.history["loss"]],
                "epoch_val_loss": [round(float(v), 6) for v in hist.history["val_loss"]],
                "final_train_loss": round(train_loss, 6), "final_val_loss": round(val_loss, 6),
                "val_steer_mae_rad": round(steer_mae, 5), "val_speed_mae_m_s": round(speed_mae, 4),
            }
            print(f"{name}: {beams} beams, {model.count_params()} params, {seconds:.1f} s, train {train_loss:.6f} "
                  f"val {val_loss:.6f} (val MAE steer {steer_mae:.4f} rad, speed {speed_mae:.3f} m/s), "
                  f"max |onnxruntime - Keras| {onnx_err:.2e}", flush=True)
    for path in written:
        log.setdefault("sha256", {})[os.path.basename(path)] = sha256(path)
    with open(os.path.join(args.out, "training_log.json"), "w") as f:
        json.dump(log, f, indent=1)
        f.write("\n")
    for path in written:
        print(f"{sha256(path)}  {os.path.basename(path)}")
    print(f"total {time.time() - t0:.1f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
