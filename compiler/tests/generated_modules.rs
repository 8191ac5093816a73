//! The committed generated modules (`models/generated/modules/`, the `tinylidar-models` crate that
//! the workspace tests build and run) are exactly what the compiler writes today.
//!
//! The test compiles every bundled model again, as the files were made, into a scratch folder and
//! compares it with the committed one byte for byte (bindgen keeps its expectations this way). After
//! a deliberate change to the compiler or a model, rewrite the files and review the diff:
//!
//! ```text
//! TINYLIDAR_BLESS=1 cargo test -p tinylidar-compile --test generated_modules
//! git diff --stat models/generated
//! ```
//!
//! It lives in the compiler's tests, not the workspace root's, because those link the models crate:
//! a compiler change that breaks the committed modules' build must not stop them being rewritten.

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

use tinylidar_compile::codegen::{self, Module};
use tinylidar_compile::{compile, emit, Quantization};
use tinylidar_compile::quantize::{self, from_file::Runtime};

const BLESS: &str = "TINYLIDAR_BLESS";

/// The workspace root (this crate is `compiler/`).
fn root() -> &'static Path {
    Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/.."))
}

fn committed_dir() -> PathBuf {
    root().join("models/generated/modules")
}

/// `*.onnx` directly in `folder` whose file name ends with `suffix`, sorted.
fn onnx_files(folder: &Path, suffix: &str) -> Vec<PathBuf> {
    let entries = std::fs::read_dir(folder).unwrap_or_else(|e| panic!("{}: {e}", folder.display()));
    let mut files: Vec<PathBuf> = entries
        .map(|entry| entry.expect("readable folder entry").path())
        .filter(|path| path.file_name().is_some_and(|n| n.to_string_lossy().ends_with(suffix)))
        .collect();
    files.sort();
    files
}

/// Compiles every bundled model the way the committed modules are made and writes each module
/// (through `emit::write_module`: the `.rs` text and its `.weights.bin`) into `out`. The one place
/// that knows how:
/// - every `models/*.onnx` and `tests/data/models/tiny_cnn.onnx` in fp32 (`<name>`) and in int8
///   (`<name>_int8`, calibrated on the bundled recorded scans with the default method choice, as
///   the CLI does without `--scans`);
/// - every `models/quantized/<name>_int8_qdq.onnx` with its own scales, once per TFLite runtime
///   (`<name>_int8_qdq_litert`, `<name>_int8_qdq_tflm`);
/// - every float-in/float-out fixture `models/quantized/<name>_int8_floatio_qdq.onnx` for LiteRT
///   (`<name>_int8_floatio_qdq_litert`).
///
/// Models are compiled on parallel threads: calibration dominates and every model is independent.
/// The models that also get a Cortex-M0-shaped int8 module (`<name>_int8_m0`, the same plan) and
/// tiled fp32 and int8 ones (`<name>_tiled`, `<name>_int8_tiled`, the host and Jetson loops): the
/// bundled ones, which `--target pico` builds, and the tiny test model (the templates' default, and
/// the one with a dilated convolution).
const CORTEX_M0_MODELS: [&str; 8] =
    ["mlp256_l", "mlp256_m", "mlp256_s", "tinylidarnet_l", "tinylidarnet_l_torch", "tinylidarnet_m", "tinylidarnet_s", "tiny_cnn"];

fn generate(out: &Path) {
    let scans_path = root().join("models/data/recorded_scans.mcap");
    let recording = tinylidar_scans::read(&scans_path, &Default::default()).unwrap_or_else(|e| panic!("{}: {e}", scans_path.display()));
    let mut float_models = onnx_files(&root().join("models"), ".onnx");
    float_models.push(root().join("tests/data/models/tiny_cnn.onnx"));
    let fixtures = onnx_files(&root().join("models/quantized"), "_int8_qdq.onnx");
    let floatio_fixtures = onnx_files(&root().join("models/quantized"), "_int8_floatio_qdq.onnx");

    let write = |module: &Module, name: &str| {
        let path = out.join(format!("{name}.rs"));
        emit::write_module(module, &path).unwrap_or_else(|e| panic!("{e}"));
    };
    let float = |model: &Path| {
        let name = emit::module_name(model);
        let graph = tinylidar_compile::import::import_path(model).unwrap_or_else(|e| panic!("{}: {e}", model.display()));
        let inputs = tinylidar_compile::check::model_inputs(&recording, &graph.metadata)
            .unwrap_or_else(|e| panic!("{}: preprocessing the recorded scans: {e}", model.display()));
        let fp32 = compile(graph.clone(), Quantization::Float, &codegen::Options::named(&name)).unwrap_or_else(|e| panic!("{}: {e}", model.display()));
        write(&fp32.module, &name);
        if CORTEX_M0_MODELS.contains(&name.as_str()) {
            let tiled_name = format!("{name}_tiled");
            let options = codegen::Options::named(&tiled_name).with_kernels(codegen::Kernels::Tiled);
            let tiled = codegen::generate(&fp32.plan, &fp32.report, &options).unwrap_or_else(|e| panic!("{} in the tiled shape: {e}", model.display()));
            write(&tiled, &tiled_name);
        }
        let int8_name = format!("{name}_int8");
        let calibrate =
            Quantization::Calibrate { scans: &inputs, choice: quantize::Choice::Best, source: "bundled recorded scans", progress: &mut |_, _| {} };
        let int8 = compile(graph, calibrate, &codegen::Options::named(&int8_name)).unwrap_or_else(|e| panic!("{} in int8: {e}", model.display()));
        write(&int8.module, &int8_name);
        if CORTEX_M0_MODELS.contains(&name.as_str()) {
            let m0_name = format!("{int8_name}_m0");
            let options = codegen::Options::named(&m0_name).with_kernels(codegen::Kernels::CortexM0);
            let m0 = codegen::generate(&int8.plan, &int8.report, &options).unwrap_or_else(|e| panic!("{} in the Cortex-M0 shape: {e}", model.display()));
            write(&m0, &m0_name);
            let tiled_name = format!("{int8_name}_tiled");
            let options = codegen::Options::named(&tiled_name).with_kernels(codegen::Kernels::Tiled);
            let tiled = codegen::generate(&int8.plan, &int8.report, &options).unwrap_or_else(|e| panic!("{} in the tiled shape: {e}", model.display()));
            write(&tiled, &tiled_name);
        }
    };
    let prequantized = |file: &Path, runtimes: &[(Runtime, &str)]| {
        let imported = tinylidar_compile::import::import(file).unwrap_or_else(|e| panic!("{}: {e}", file.display()));
        let quantization = imported.quantization.as_ref().unwrap_or_else(|| panic!("{} has no QDQ quantization", file.display()));
        let stem = emit::module_name(file);
        for &(runtime, tag) in runtimes {
            let name = format!("{stem}_{tag}");
            let compiled = compile(imported.graph.clone(), Quantization::FromFile { file: quantization, runtime }, &codegen::Options::named(&name))
                .unwrap_or_else(|e| panic!("{} for {tag}: {e}", file.display()));
            write(&compiled.module, &name);
        }
    };
    const BOTH_RUNTIMES: &[(Runtime, &str)] = &[(Runtime::LiteRtReference, "litert"), (Runtime::TfliteMicro, "tflm")];
    std::thread::scope(|scope| {
        for model in &float_models {
            scope.spawn(move || float(model));
        }
        for file in &fixtures {
            scope.spawn(move || prequantized(file, BOTH_RUNTIMES));
        }
        for file in &floatio_fixtures {
            scope.spawn(move || prequantized(file, &BOTH_RUNTIMES[..1]));
        }
    });
}

/// File names in `folder` (empty if it does not exist).
fn file_names(folder: &Path) -> BTreeSet<String> {
    match std::fs::read_dir(folder) {
        Ok(entries) => entries.map(|e| e.expect("readable folder entry").file_name().to_string_lossy().into_owned()).collect(),
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => BTreeSet::new(),
        Err(e) => panic!("{}: {e}", folder.display()),
    }
}

/// Where two files first differ, for the failure message: `line N` of text, or `byte N`.
fn first_difference(a: &[u8], b: &[u8]) -> String {
    let at = a.iter().zip(b).position(|(x, y)| x != y).unwrap_or(a.len().min(b.len()));
    let line = 1 + a[..at].iter().filter(|&&c| c == b'\n').count();
    format!("first difference at byte {at} (line {line}); {} bytes committed, {} generated", a.len(), b.len())
}

#[test]
fn committed_modules_are_what_the_compiler_generates() {
    let committed = committed_dir();
    if std::env::var_os(BLESS).is_some() {
        if committed.exists() {
            std::fs::remove_dir_all(&committed).unwrap_or_else(|e| panic!("{}: {e}", committed.display()));
        }
        generate(&committed);
        println!("rewrote {} files in {}; review them with `git diff --stat models/generated`", file_names(&committed).len(), committed.display());
        return;
    }
    let fresh = Path::new(env!("CARGO_TARGET_TMPDIR")).join("generated_modules");
    if fresh.exists() {
        std::fs::remove_dir_all(&fresh).unwrap_or_else(|e| panic!("{}: {e}", fresh.display()));
    }
    generate(&fresh);

    let (want, have) = (file_names(&fresh), file_names(&committed));
    let mut problems: Vec<String> = Vec::new();
    for name in want.difference(&have) {
        problems.push(format!("{name}: generated but not committed"));
    }
    for name in have.difference(&want) {
        problems.push(format!("{name}: committed but no longer generated"));
    }
    for name in want.intersection(&have) {
        let (c, g) = (std::fs::read(committed.join(name)).expect("committed file reads"), std::fs::read(fresh.join(name)).expect("fresh file reads"));
        if c != g {
            problems.push(format!("{name}: differs, {}", first_difference(&c, &g)));
        }
    }
    assert!(
        problems.is_empty(),
        "models/generated/modules/ is not what the compiler generates today:\n  {}\n\
         If the change is intended, rewrite the files with `{BLESS}=1 cargo test -p tinylidar-compile --test generated_modules`, review \
         `git diff models/generated` and commit it (a new or removed model also needs its line in models/generated/lib.rs).",
        problems.join("\n  ")
    );
}

/// Every committed module is declared in the crate's table (a module file nobody includes would be
/// checked here but never built or run by the other tests).
#[test]
fn every_committed_module_is_declared_in_the_models_crate() {
    let lib_path = root().join("models/generated/lib.rs");
    let lib = std::fs::read_to_string(&lib_path).unwrap_or_else(|e| panic!("{}: {e}", lib_path.display()));
    let words: BTreeSet<&str> = lib.split(|c: char| !(c.is_ascii_alphanumeric() || c == '_')).collect();
    let modules: Vec<String> = file_names(&committed_dir()).into_iter().filter_map(|n| n.strip_suffix(".rs").map(str::to_string)).collect();
    assert_eq!(
        modules.len(),
        49,
        "8 float models in fp32 and int8, 4 pre-quantized fixtures for 2 runtimes, 1 float-I/O fixture, 8 Cortex-M0 shapes, 8 tiled fp32 and int8: {modules:?}"
    );
    let missing: Vec<&String> = modules.iter().filter(|m| !words.contains(m.as_str())).collect();
    assert!(missing.is_empty(), "modules not in the `bundled!` list of {}: {missing:?}", lib_path.display());
}

/// The committed int8 modules compute in integers, and of the two builds of each pre-quantized
/// fixture only the LiteRT one carries LiteRT's f64 Dense requantization (the TFLM one rounds as
/// TFLM does).
#[test]
fn committed_int8_modules_use_integer_kernels_and_their_runtimes_requantization() {
    let committed = committed_dir();
    let (mut int8, mut litert, mut tflm) = (0, 0, 0);
    for name in file_names(&committed) {
        let Some(module) = name.strip_suffix(".rs") else { continue };
        let text = std::fs::read_to_string(committed.join(&name)).unwrap_or_else(|e| panic!("{name}: {e}"));
        if module.ends_with("_int8") {
            assert!(!text.contains("f32_at") && text.contains("dot_i8"), "{module}: integer layers");
            int8 += 1;
        } else if module.ends_with("_int8_qdq_litert") || module.ends_with("_int8_qdq_tflm") {
            let is_litert = module.ends_with("_litert");
            assert!(text.contains("dot_i8"), "{module}: integer layers");
            assert_eq!(text.contains("fn requantize_f64"), is_litert, "{module}: LiteRT's Dense requantization only in the LiteRT build");
            if is_litert {
                litert += 1;
            } else {
                tflm += 1;
            }
        }
    }
    assert_eq!((int8, litert, tflm), (8, 4, 4), "int8 modules, LiteRT and TFLM builds of the fixtures");
}
