//! `tinylidar-native-bench SCANS_DIR ROUNDS`: for every `SCANS_DIR/<model>.f32` (the model inputs of
//! the recorded scans, little-endian f32, one scan after another, written by `tinylidar-bench`),
//! the best-of-`ROUNDS` microseconds per inference of the generated int8 (portable and tiled shapes)
//! and fp32 `predict`, and of the tiled module's `predict_quantized` (int8 in and out), one line
//! per model: `<model> <int8 us> <tiled int8 us> <fp32 us> <tiled int8 quantized us> <tiled fp32
//! us>`. Built for baseline x86-64 and for the host CPU by `tinylidar-bench`.
//!
//! `tinylidar-native-bench --check DIR`: for every `DIR/<model>.i8` (quantized inputs, one scan of
//! `INPUT_LEN` bytes after another), runs the tiled int8 module's `predict_quantized` on each scan
//! and writes the raw int8 outputs to `DIR/<model>.<arch>.out`; for every `DIR/<model>.f32`
//! (little-endian f32 inputs) the tiled fp32 module's outputs to `DIR/<model>.<arch>.f32.out`. For
//! tests/native_kernels.rs to compare with the workspace's build: the same crate built for
//! AVX-512 VNNI and cross-built for aarch64 runs each kernel shape on the recorded scans.

use std::path::PathBuf;
use std::process::ExitCode;

use tinylidar_models::{CompiledInt8Model, CompiledModel};

/// `--check DIR`: the tiled modules' outputs on the inputs in `DIR`.
fn check(dir: &str) -> ExitCode {
    let mut checked = 0;
    for model in tinylidar_models::models::TILED_MODELS {
        let input = PathBuf::from(dir).join(format!("{}.i8", model.name));
        let Ok(bytes) = std::fs::read(&input) else { continue };
        if model.input_len == 0 || bytes.len() % model.input_len != 0 {
            eprintln!("tinylidar-native-bench: {} holds no whole scans of {} values", input.display(), model.input_len);
            return ExitCode::FAILURE;
        }
        let mut outputs = Vec::new();
        for scan in bytes.chunks_exact(model.input_len) {
            let scan: Vec<i8> = scan.iter().map(|&b| b as i8).collect();
            outputs.extend(model.run_quantized(&scan).iter().map(|&q| q as u8));
        }
        let output = PathBuf::from(dir).join(format!("{}.{}.out", model.name, std::env::consts::ARCH));
        if let Err(e) = std::fs::write(&output, outputs) {
            eprintln!("tinylidar-native-bench: {}: {e}", output.display());
            return ExitCode::FAILURE;
        }
        checked += 1;
    }
    for model in tinylidar_models::models::TILED_FP32_MODELS {
        let name = model.name.trim_end_matches("_tiled");
        let input = PathBuf::from(dir).join(format!("{name}.f32"));
        let Ok(bytes) = std::fs::read(&input) else { continue };
        if model.input_len == 0 || bytes.len() % (4 * model.input_len) != 0 {
            eprintln!("tinylidar-native-bench: {} holds no whole scans of {} values", input.display(), model.input_len);
            return ExitCode::FAILURE;
        }
        let values: Vec<f32> = bytes.chunks_exact(4).map(|b| f32::from_le_bytes([b[0], b[1], b[2], b[3]])).collect();
        let outputs: Vec<u8> = values.chunks_exact(model.input_len).flat_map(|scan| model.run(scan)).flat_map(f32::to_le_bytes).collect();
        let output = PathBuf::from(dir).join(format!("{name}.{}.f32.out", std::env::consts::ARCH));
        if let Err(e) = std::fs::write(&output, outputs) {
            eprintln!("tinylidar-native-bench: {}: {e}", output.display());
            return ExitCode::FAILURE;
        }
        checked += 1;
    }
    println!("{checked} tiled modules run, kernel {}", tinylidar_runtime::kernels::tiled::KERNEL);
    ExitCode::SUCCESS
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if let [flag, dir] = args.as_slice() {
        if flag == "--check" {
            return check(dir);
        }
    }
    let [dir, rounds] = args.as_slice() else {
        eprintln!("usage: tinylidar-native-bench SCANS_DIR ROUNDS");
        return ExitCode::FAILURE;
    };
    let Ok(rounds) = rounds.parse::<usize>() else {
        eprintln!("tinylidar-native-bench: ROUNDS must be a number, not {rounds:?}");
        return ExitCode::FAILURE;
    };
    let mut entries: Vec<PathBuf> = match std::fs::read_dir(dir) {
        Ok(entries) => entries.filter_map(|e| e.ok().map(|e| e.path())).filter(|p| p.extension().is_some_and(|e| e == "f32")).collect(),
        Err(e) => {
            eprintln!("tinylidar-native-bench: {dir}: {e}");
            return ExitCode::FAILURE;
        }
    };
    entries.sort();
    for path in entries {
        let name = path.file_stem().and_then(|s| s.to_str()).unwrap_or_default().to_string();
        let tiled = tinylidar_models::models::TILED_MODELS.iter().find(|m| m.name == name);
        let tiled_fp32 = tinylidar_models::models::TILED_FP32_MODELS.iter().find(|m| m.name.trim_end_matches("_tiled") == name);
        let (Some(int8), Some(tiled), Some(fp32), Some(tiled_fp32)) = (CompiledInt8Model::named(&name), tiled, CompiledModel::named(&name), tiled_fp32) else {
            eprintln!("tinylidar-native-bench: {name} is not a bundled model");
            return ExitCode::FAILURE;
        };
        let bytes = match std::fs::read(&path) {
            Ok(bytes) => bytes,
            Err(e) => {
                eprintln!("tinylidar-native-bench: {}: {e}", path.display());
                return ExitCode::FAILURE;
            }
        };
        let values: Vec<f32> = bytes.chunks_exact(4).map(|b| f32::from_le_bytes([b[0], b[1], b[2], b[3]])).collect();
        if int8.input_len == 0 || values.len() % int8.input_len != 0 {
            eprintln!("tinylidar-native-bench: {} holds no whole scans of {} values", path.display(), int8.input_len);
            return ExitCode::FAILURE;
        }
        let scans: Vec<Vec<f32>> = values.chunks_exact(int8.input_len).map(<[f32]>::to_vec).collect();
        // Warm up (page in the weights), then interleave the modules round by round.
        (int8.time)(&scans, 1);
        (tiled.time)(&scans, 1);
        (fp32.time)(&scans, 1);
        (tiled_fp32.time)(&scans, 1);
        let per = |d: std::time::Duration| d.as_secs_f64() * 1e6 / scans.len() as f64;
        let quantized: Vec<Vec<i8>> = scans.iter().map(|scan| scan.iter().map(|&x| (tiled.quantize_input)(x)).collect()).collect();
        (tiled.time_quantized)(&quantized, 1);
        let (mut int8_us, mut tiled_us, mut fp32_us, mut quantized_us, mut tiled_fp32_us) = (f64::INFINITY, f64::INFINITY, f64::INFINITY, f64::INFINITY, f64::INFINITY);
        for _ in 0..rounds.max(1) {
            tiled_fp32_us = tiled_fp32_us.min(per((tiled_fp32.time)(&scans, 1)));
            int8_us = int8_us.min(per((int8.time)(&scans, 1)));
            tiled_us = tiled_us.min(per((tiled.time)(&scans, 1)));
            fp32_us = fp32_us.min(per((fp32.time)(&scans, 1)));
            quantized_us = quantized_us.min(per((tiled.time_quantized)(&quantized, 1)));
        }
        println!("{name} {int8_us} {tiled_us} {fp32_us} {quantized_us} {tiled_fp32_us}");
    }
    ExitCode::SUCCESS
}
