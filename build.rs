//! Compiles every model in `models/` and `tests/data/models/tiny_cnn.onnx` with the tinylidar
//! compiler library into OUT_DIR, so the workspace tests and benches build and run the generated
//! Rust itself (not a copy of it).
//!
//! Every model is compiled twice: fp32 (`<name>`) and int8 (`<name>_int8`, calibrated on the
//! bundled recorded scans `models/data/recorded_scans.mcap` with the default method choice, as the
//! CLI does without `--scans`).
//!
//! Each pre-quantized fixture `models/quantized/<name>_int8_qdq.onnx` is compiled with its own
//! scales, once per TFLite runtime to reproduce (`<name>_int8_qdq_litert`, `<name>_int8_qdq_tflm`).
//!
//! It writes `models.rs`, which `src/lib.rs` includes: one `#[path]` module per model (so each
//! generated file keeps its own `//!` header and inner attributes) and tables of them.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use tinylidar_compile::{codegen, emit, Quantization};

fn main() {
    let root = PathBuf::from(std::env::var("CARGO_MANIFEST_DIR").expect("cargo sets CARGO_MANIFEST_DIR"));
    let out = PathBuf::from(std::env::var("OUT_DIR").expect("cargo sets OUT_DIR"));
    let mut models: Vec<PathBuf> = std::fs::read_dir(root.join("models"))
        .expect("models/ exists")
        .filter_map(|entry| entry.ok().map(|e| e.path()))
        .filter(|path| path.extension().is_some_and(|e| e == "onnx"))
        .collect();
    models.sort();
    models.push(root.join("tests/data/models/tiny_cnn.onnx"));
    println!("cargo::rerun-if-changed=models");
    println!("cargo::rerun-if-changed=tests/data/models/tiny_cnn.onnx");

    let scans_path = root.join("models/data/recorded_scans.mcap");
    println!("cargo::rerun-if-changed={}", scans_path.display());
    let recording = tinylidar_scans::open(&scans_path)
        .and_then(|bag| bag.read_scans(None, |_, _| {}))
        .unwrap_or_else(|e| panic!("bundled recorded scans {}: {e}", scans_path.display()));

    let mut table = String::new();
    let mut int8_table = String::new();
    let mut modules = String::new();
    for model in &models {
        println!("cargo::rerun-if-changed={}", model.display());
        let name = emit::module_name(model);
        let graph = tinylidar_compile::import::import_path(model).unwrap_or_else(|e| panic!("tinylidar-compile failed on {}: {e}", model.display()));
        let compiled = match tinylidar_compile::compile(graph.clone(), Quantization::Float, &codegen::Options::named(&name)) {
            Ok(compiled) => compiled,
            Err(error) => panic!("tinylidar-compile failed on {}: {error}", model.display()),
        };
        let file = out.join(format!("{name}.rs"));
        emit::write_module(&compiled.module, &file).expect("OUT_DIR is writable");
        writeln!(modules, "#[path = {:?}]\npub mod {name};", file.display().to_string()).unwrap();
        write_entry(&mut table, &name, model);

        let inputs = tinylidar_compile::check::model_inputs(&recording, &graph.metadata)
            .unwrap_or_else(|e| panic!("{}: preprocessing the recorded scans: {e}", model.display()));
        let int8_name = format!("{name}_int8");
        let quantization = Quantization::Calibrate {
            scans: &inputs,
            choice: tinylidar_compile::quantize::Choice::Best,
            source: "bundled recorded scans",
            progress: &mut |_, _| {},
        };
        let int8 = tinylidar_compile::compile(graph, quantization, &codegen::Options::named(&int8_name))
            .unwrap_or_else(|e| panic!("tinylidar-compile int8 failed on {}: {e}", model.display()));
        let file = out.join(format!("{int8_name}.rs"));
        emit::write_module(&int8.module, &file).expect("OUT_DIR is writable");
        writeln!(modules, "#[path = {:?}]\npub mod {int8_name};", file.display().to_string()).unwrap();
        write_int8_entry(&mut int8_table, &name, &int8_name, model);
    }
    let prequantized_table = compile_prequantized(&root, &out, &mut modules);
    let source = format!(
        "{modules}\n/// Every compiled model, in file-name order.\npub const MODELS: &[CompiledModel] = &[\n{table}];\n\
         \n/// The int8 module of every model, in file-name order.\npub const INT8_MODELS: &[CompiledInt8Model] = &[\n{int8_table}];\n\
         \n/// Every pre-quantized fixture, once per runtime.\npub const PREQUANTIZED_MODELS: &[PrequantizedModel] = &[\n{prequantized_table}];\n"
    );
    std::fs::write(out.join("models.rs"), source).expect("OUT_DIR is writable");
}

/// Compiles every `models/quantized/<name>_int8_qdq.onnx` with its own quantization, matching LiteRT's
/// reference kernels (`<name>_int8_qdq_litert`) and TensorFlow Lite Micro (`<name>_int8_qdq_tflm`).
fn compile_prequantized(root: &Path, out: &Path, modules: &mut String) -> String {
    use tinylidar_compile::quantize::from_file::Runtime;
    let folder = root.join("models/quantized");
    println!("cargo::rerun-if-changed={}", folder.display());
    let mut files: Vec<PathBuf> = std::fs::read_dir(&folder)
        .expect("models/quantized exists")
        .filter_map(|entry| entry.ok().map(|e| e.path()))
        .filter(|path| path.file_name().is_some_and(|n| n.to_string_lossy().ends_with("_int8_qdq.onnx")))
        .collect();
    files.sort();
    let mut table = String::new();
    // Float-in/float-out fixtures (`<name>_int8_floatio_qdq.onnx`): one module each, matching LiteRT
    // BUILTIN_REF, which tests/prequantized.rs runs by name.
    let mut floatio: Vec<PathBuf> = std::fs::read_dir(&folder)
        .expect("models/quantized exists")
        .filter_map(|entry| entry.ok().map(|e| e.path()))
        .filter(|path| path.file_name().is_some_and(|n| n.to_string_lossy().ends_with("_floatio_qdq.onnx")))
        .collect();
    floatio.sort();
    for file in &floatio {
        let imported = tinylidar_compile::import::import(file).unwrap_or_else(|e| panic!("importing {}: {e}", file.display()));
        let quantization = imported.quantization.as_ref().unwrap_or_else(|| panic!("{} has no QDQ quantization", file.display()));
        let module = format!("{}_litert", emit::module_name(file));
        let compiled = tinylidar_compile::compile(
            imported.graph.clone(),
            Quantization::FromFile { file: quantization, runtime: Runtime::LiteRtReference },
            &codegen::Options::named(&module),
        )
        .unwrap_or_else(|e| panic!("tinylidar-compile failed on {}: {e}", file.display()));
        let path = out.join(format!("{module}.rs"));
        emit::write_module(&compiled.module, &path).expect("OUT_DIR is writable");
        writeln!(modules, "#[path = {:?}]\npub mod {module};", path.display().to_string()).unwrap();
    }
    for file in &files {
        let imported = tinylidar_compile::import::import(file).unwrap_or_else(|e| panic!("importing {}: {e}", file.display()));
        let quantization = imported.quantization.as_ref().unwrap_or_else(|| panic!("{} has no QDQ quantization", file.display()));
        let stem = emit::module_name(file);
        let name = stem.trim_end_matches("_int8_qdq");
        for (runtime, tag) in [(Runtime::LiteRtReference, "litert"), (Runtime::TfliteMicro, "tflm")] {
            let module = format!("{stem}_{tag}");
            let compiled = tinylidar_compile::compile(
                imported.graph.clone(),
                Quantization::FromFile { file: quantization, runtime },
                &codegen::Options::named(&module),
            )
            .unwrap_or_else(|e| panic!("tinylidar-compile failed on {}: {e}", file.display()));
            let path = out.join(format!("{module}.rs"));
            emit::write_module(&compiled.module, &path).expect("OUT_DIR is writable");
            writeln!(modules, "#[path = {:?}]\npub mod {module};", path.display().to_string()).unwrap();
            writeln!(
                table,
                "    PrequantizedModel {{ name: {name:?}, runtime: {tag:?}, qdq: {qdq:?}, input_len: {m}::INPUT_LEN, output_len: {m}::OUTPUT_LEN, \
                 predict_quantized: |scan, out| {{ \
                 let scan: &[i8; {m}::INPUT_LEN] = scan.try_into().expect(\"scan length is INPUT_LEN\"); \
                 let mut scratch = Box::new({m}::Scratch::new()); \
                 out.copy_from_slice(&{m}::predict_quantized(scan, &mut scratch)); }}, \
                 output_int8: |raw, out| {{ \
                 let raw: &[i8; {m}::OUTPUT_LEN] = raw.try_into().expect(\"raw length is OUTPUT_LEN\"); \
                 out.copy_from_slice(&{m}::output_int8(raw)); }} }},",
                qdq = file.display().to_string(),
                m = module,
            )
            .unwrap();
        }
    }
    table
}

fn write_entry(table: &mut String, name: &str, model: &Path) {
    writeln!(
        table,
        "    CompiledModel {{ name: {name:?}, onnx: {onnx:?}, input_len: {name}::INPUT_LEN, output_len: {name}::OUTPUT_LEN, \
         contract: tinylidar_runtime::model_contract!({name}), predict: |scan, out| {{ \
         let scan: &[f32; {name}::INPUT_LEN] = scan.try_into().expect(\"scan length is INPUT_LEN\"); \
         let mut scratch = Box::new({name}::Scratch::new()); \
         out.copy_from_slice(&{name}::predict(scan, &mut scratch)); }}, \
         time: |scans, rounds| {{ \
         let scans: Vec<&[f32; {name}::INPUT_LEN]> = scans.iter().map(|s| s.as_slice().try_into().expect(\"scan length is INPUT_LEN\")).collect(); \
         let mut scratch = Box::new({name}::Scratch::new()); \
         let start = std::time::Instant::now(); \
         for _ in 0..rounds {{ for scan in &scans {{ std::hint::black_box({name}::predict(std::hint::black_box(scan), &mut scratch)); }} }} \
         start.elapsed() }} }},",
        onnx = model.display().to_string(),
    )
    .unwrap();
}

fn write_int8_entry(table: &mut String, name: &str, int8_name: &str, model: &Path) {
    writeln!(
        table,
        "    CompiledInt8Model {{ name: {name:?}, onnx: {onnx:?}, input_len: {m}::INPUT_LEN, output_len: {m}::OUTPUT_LEN, arena_bytes: {m}::ARENA_BYTES, \
         contract: tinylidar_runtime::model_contract!({m}), \
         predict: |scan, out| {{ \
         let scan: &[f32; {m}::INPUT_LEN] = scan.try_into().expect(\"scan length is INPUT_LEN\"); \
         let mut scratch = Box::new({m}::Scratch::new()); \
         out.copy_from_slice(&{m}::predict(scan, &mut scratch)); }}, \
         predict_quantized: |scan, out| {{ \
         let scan: &[i8; {m}::INPUT_LEN] = scan.try_into().expect(\"scan length is INPUT_LEN\"); \
         let mut scratch = Box::new({m}::Scratch::new()); \
         out.copy_from_slice(&{m}::predict_quantized(scan, &mut scratch)); }}, \
         quantize_input: {m}::quantize_input, \
         time: |scans, rounds| {{ \
         let scans: Vec<&[f32; {m}::INPUT_LEN]> = scans.iter().map(|s| s.as_slice().try_into().expect(\"scan length is INPUT_LEN\")).collect(); \
         let mut scratch = Box::new({m}::Scratch::new()); \
         let start = std::time::Instant::now(); \
         for _ in 0..rounds {{ for scan in &scans {{ std::hint::black_box({m}::predict(std::hint::black_box(scan), &mut scratch)); }} }} \
         start.elapsed() }} }},",
        onnx = model.display().to_string(),
        m = int8_name,
    )
    .unwrap();
}
