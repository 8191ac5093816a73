//! The generated modules of every bundled model, committed as files the way bindgen keeps its
//! expectations, and seen through one uniform descriptor per precision.
//!
//! `modules/` holds what `tinylidar-compile` writes for:
//! - every `models/*.onnx` and `tests/data/models/tiny_cnn.onnx`, in fp32 (`<name>`) and in int8
//!   (`<name>_int8`, calibrated on `models/data/recorded_scans.mcap` with the default method
//!   choice, as the CLI does without `--scans`);
//! - every pre-quantized fixture `models/quantized/<name>_int8_qdq.onnx`, compiled with its own
//!   scales once per TFLite runtime it reproduces (`<name>_int8_qdq_litert`, `<name>_int8_qdq_tflm`).
//!
//! Nothing here is edited by hand. `compiler/tests/generated_modules.rs` compiles every model
//! again and compares the output byte for byte with `modules/`; after a change to the compiler or a
//! model, review the diff and rewrite the files with
//! `TINYLIDAR_BLESS=1 cargo test -p tinylidar-compile --test generated_modules`.

/// A generated fp32 module seen through one uniform, test-friendly interface.
pub struct CompiledModel {
    /// Module name (`tinylidarnet_l`).
    pub name: &'static str,
    /// Absolute path of the ONNX file it was compiled from.
    pub onnx: &'static str,
    /// Input values per scan.
    pub input_len: usize,
    /// Output values.
    pub output_len: usize,
    /// The model contract the module declares (its `SCAN_*`, `INPUT_SCALE`, `STEERING_*`,
    /// `SPEED_*` constants).
    pub contract: tinylidar_runtime::ModelContract,
    /// Calls the generated `predict` with a fresh scratch; `scan.len()` must be `input_len` and
    /// `out.len()` must be `output_len`.
    pub predict: fn(scan: &[f32], out: &mut [f32]),
    /// Wall time of `rounds` passes of the generated `predict` over `scans` with one reused
    /// scratch (for the benchmark; every scan must have `input_len` values).
    pub time: fn(scans: &[Vec<f32>], rounds: usize) -> std::time::Duration,
}

impl CompiledModel {
    /// Looks a model up by module name.
    pub fn named(name: &str) -> Option<&'static CompiledModel> {
        models::MODELS.iter().find(|m| m.name == name)
    }

    /// Runs the generated code on one scan.
    pub fn run(&self, scan: &[f32]) -> Vec<f32> {
        let mut out = vec![0.0; self.output_len];
        (self.predict)(scan, &mut out);
        out
    }
}

/// A generated int8 module seen through one uniform interface.
pub struct CompiledInt8Model {
    /// Name of the float model (`tinylidarnet_l`); the module is `models::<name>_int8`.
    pub name: &'static str,
    /// Absolute path of the ONNX file it was compiled from.
    pub onnx: &'static str,
    pub input_len: usize,
    pub output_len: usize,
    pub arena_bytes: usize,
    /// The model contract the module declares (its metadata constants).
    pub contract: tinylidar_runtime::ModelContract,
    /// The generated `predict` (f32 in, dequantized + activated f32 out), fresh scratch.
    pub predict: fn(scan: &[f32], out: &mut [f32]),
    /// The generated `predict_quantized` (int8 in, raw int8 out), fresh scratch.
    pub predict_quantized: fn(scan: &[i8], out: &mut [i8]),
    /// The generated input quantizer.
    pub quantize_input: fn(f32) -> i8,
    /// Wall time of `rounds` passes of the generated f32 `predict` over `scans`, one scratch.
    pub time: fn(scans: &[Vec<f32>], rounds: usize) -> std::time::Duration,
    /// Wall time of `rounds` passes of the generated `predict_quantized` (int8 in, raw int8 out:
    /// what an interpreter's invoke does) over `scans`, one scratch.
    pub time_quantized: fn(scans: &[Vec<i8>], rounds: usize) -> std::time::Duration,
}

impl CompiledInt8Model {
    /// Looks an int8 module up by the float model's name.
    pub fn named(name: &str) -> Option<&'static CompiledInt8Model> {
        models::INT8_MODELS.iter().find(|m| m.name == name)
    }

    pub fn run(&self, scan: &[f32]) -> Vec<f32> {
        let mut out = vec![0.0; self.output_len];
        (self.predict)(scan, &mut out);
        out
    }

    pub fn run_quantized(&self, scan: &[i8]) -> Vec<i8> {
        let mut out = vec![0; self.output_len];
        (self.predict_quantized)(scan, &mut out);
        out
    }
}

/// One pre-quantized fixture (`models/quantized/<name>_int8_qdq.onnx`, tf2onnx from an int8
/// .tflite) compiled with its own scales, once per TFLite runtime to match.
pub struct PrequantizedModel {
    /// The float model's name (`tinylidarnet_s`).
    pub name: &'static str,
    /// `litert` (LiteRT BUILTIN_REF) or `tflm` (TensorFlow Lite Micro).
    pub runtime: &'static str,
    /// Absolute path of the QDQ file.
    pub qdq: &'static str,
    pub input_len: usize,
    pub output_len: usize,
    /// The generated `predict_quantized` (int8 in, raw int8 out: the input of TFLite's TANH).
    pub predict_quantized: fn(scan: &[i8], out: &mut [i8]),
    /// The generated `output_int8` (raw int8 in, the model's own int8 tanh output out).
    pub output_int8: fn(raw: &[i8], out: &mut [i8]),
}

/// Absolute path of a file given relative to the workspace root (this crate is `models/generated`).
macro_rules! repo_file {
    ($relative:literal) => {
        concat!(env!("CARGO_MANIFEST_DIR"), "/../../", $relative)
    };
}

/// Wall time of `rounds` passes of `$m::predict` over `$scans`, one reused scratch.
macro_rules! time_predict {
    ($m:ident) => {
        |scans, rounds| {
            let scans: Vec<&[f32; $m::INPUT_LEN]> =
                scans.iter().map(|s| s.as_slice().try_into().expect("scan length is INPUT_LEN")).collect();
            let mut scratch = Box::new($m::Scratch::new());
            let start = std::time::Instant::now();
            for _ in 0..rounds {
                for scan in &scans {
                    std::hint::black_box($m::predict(std::hint::black_box(scan), &mut scratch));
                }
            }
            start.elapsed()
        }
    };
}

/// Wall time of `rounds` passes of `$m::predict_quantized` over `$scans`, one reused scratch.
macro_rules! time_predict_quantized {
    ($m:ident) => {
        |scans, rounds| {
            let scans: Vec<&[i8; $m::INPUT_LEN]> =
                scans.iter().map(|s| s.as_slice().try_into().expect("scan length is INPUT_LEN")).collect();
            let mut scratch = Box::new($m::Scratch::new());
            let start = std::time::Instant::now();
            for _ in 0..rounds {
                for scan in &scans {
                    std::hint::black_box($m::predict_quantized(std::hint::black_box(scan), &mut scratch));
                }
            }
            start.elapsed()
        }
    };
}

/// Calls `$m::$function` on a slice input with a fresh boxed scratch (the int8 L scratch is too
/// large for a test thread's stack in some configurations).
macro_rules! call_with_scratch {
    ($m:ident :: $function:ident, $input:ty) => {
        |input, out| {
            let input: &[$input; $m::INPUT_LEN] = input.try_into().expect("input length is INPUT_LEN");
            let mut scratch = Box::new($m::Scratch::new());
            out.copy_from_slice(&$m::$function(input, &mut scratch));
        }
    };
}

/// The fp32 descriptor of module `$m`, compiled from `$onnx` (relative to the workspace root).
macro_rules! fp32 {
    ($m:ident, $onnx:literal) => {
        CompiledModel {
            name: stringify!($m),
            onnx: repo_file!($onnx),
            input_len: $m::INPUT_LEN,
            output_len: $m::OUTPUT_LEN,
            contract: tinylidar_runtime::model_contract!($m),
            predict: call_with_scratch!($m::predict, f32),
            time: time_predict!($m),
        }
    };
}

/// The int8 descriptor of module `$m`, the int8 form of the float model `$name` in `$onnx`.
macro_rules! int8 {
    ($name:ident => $m:ident, $onnx:literal) => {
        CompiledInt8Model {
            name: stringify!($name),
            onnx: repo_file!($onnx),
            input_len: $m::INPUT_LEN,
            output_len: $m::OUTPUT_LEN,
            arena_bytes: $m::ARENA_BYTES,
            contract: tinylidar_runtime::model_contract!($m),
            predict: call_with_scratch!($m::predict, f32),
            predict_quantized: call_with_scratch!($m::predict_quantized, i8),
            quantize_input: $m::quantize_input,
            time: time_predict!($m),
            time_quantized: time_predict_quantized!($m),
        }
    };
}

/// The descriptor of module `$m`, the fixture of `$name` compiled for `$runtime`.
macro_rules! prequantized {
    ($name:ident @ $runtime:literal => $m:ident, $qdq:literal) => {
        PrequantizedModel {
            name: stringify!($name),
            runtime: $runtime,
            qdq: repo_file!($qdq),
            input_len: $m::INPUT_LEN,
            output_len: $m::OUTPUT_LEN,
            predict_quantized: call_with_scratch!($m::predict_quantized, i8),
            output_int8: |raw, out| {
                let raw: &[i8; $m::OUTPUT_LEN] = raw.try_into().expect("raw length is OUTPUT_LEN");
                out.copy_from_slice(&$m::output_int8(raw));
            },
        }
    };
}

/// Declares every module file of `modules/` and the tables of them. One line per source model: its
/// fp32 and int8 modules; one line per pre-quantized fixture: its LiteRT and TFLM modules.
macro_rules! bundled {
    (
        float { $($name:ident $int8:ident $onnx:literal;)* }
        prequantized { $($qname:ident $litert:ident $tflm:ident $qdq:literal;)* }
        floatio { $($floatio:ident;)* }
        cortex_m0 { $($m0name:ident $m0:ident $m0onnx:literal;)* }
        tiled { $($tname:ident $tiled:ident $tonnx:literal;)* }
        tiled_fp32 { $($tfloat:ident $tfonnx:literal;)* }
    ) => {
        /// The generated modules, one per model (`models::tinylidarnet_l`, ...).
        #[path = "modules"]
        pub mod models {
            use super::{CompiledInt8Model, CompiledModel, PrequantizedModel};
            $(pub mod $name; pub mod $int8;)*
            $(pub mod $litert; pub mod $tflm;)*
            $(pub mod $floatio;)*
            $(pub mod $m0;)*
            $(pub mod $tiled;)*
            $(pub mod $tfloat;)*

            /// Every compiled model, in file-name order (the tiny test model last).
            pub const MODELS: &[CompiledModel] = &[$(fp32!($name, $onnx)),*];

            /// The int8 module of every model, in the same order.
            pub const INT8_MODELS: &[CompiledInt8Model] = &[$(int8!($name => $int8, $onnx)),*];

            /// The Cortex-M0-shaped int8 modules (`--target pico`'s loops; on the host their kernel
            /// is the assembly's portable twin), each compiled from the same calibration as the
            /// `INT8_MODELS` entry of the same name.
            pub const M0_MODELS: &[CompiledInt8Model] = &[$(int8!($m0name => $m0, $m0onnx)),*];

            /// The tiled int8 modules (the host and Jetson loops: AVX-512 VNNI intrinsics in a build
            /// that enables them, their portable twin otherwise), each compiled from the same
            /// calibration as the `INT8_MODELS` entry of the same name.
            pub const TILED_MODELS: &[CompiledInt8Model] = &[$(int8!($tname => $tiled, $tonnx)),*];

            /// The tiled fp32 modules (`<name>_tiled`: `tinylidar_runtime::kernels::tiled::f32_rows`,
            /// AVX-512 intrinsics or their portable twin, the same bits).
            pub const TILED_FP32_MODELS: &[CompiledModel] = &[$(fp32!($tfloat, $tfonnx)),*];

            /// Every pre-quantized fixture, once per runtime.
            pub const PREQUANTIZED_MODELS: &[PrequantizedModel] = &[
                $(
                    prequantized!($qname @ "litert" => $litert, $qdq),
                    prequantized!($qname @ "tflm" => $tflm, $qdq),
                )*
            ];
        }
    };
}

bundled! {
    float {
        mlp256_l mlp256_l_int8 "models/mlp256_l.onnx";
        mlp256_m mlp256_m_int8 "models/mlp256_m.onnx";
        mlp256_s mlp256_s_int8 "models/mlp256_s.onnx";
        tinylidarnet_l tinylidarnet_l_int8 "models/tinylidarnet_l.onnx";
        tinylidarnet_l_torch tinylidarnet_l_torch_int8 "models/tinylidarnet_l_torch.onnx";
        tinylidarnet_m tinylidarnet_m_int8 "models/tinylidarnet_m.onnx";
        tinylidarnet_s tinylidarnet_s_int8 "models/tinylidarnet_s.onnx";
        tiny_cnn tiny_cnn_int8 "tests/data/models/tiny_cnn.onnx";
    }
    prequantized {
        mlp256_s mlp256_s_int8_qdq_litert mlp256_s_int8_qdq_tflm "models/quantized/mlp256_s_int8_qdq.onnx";
        tinylidarnet_l tinylidarnet_l_int8_qdq_litert tinylidarnet_l_int8_qdq_tflm "models/quantized/tinylidarnet_l_int8_qdq.onnx";
        tinylidarnet_m tinylidarnet_m_int8_qdq_litert tinylidarnet_m_int8_qdq_tflm "models/quantized/tinylidarnet_m_int8_qdq.onnx";
        tinylidarnet_s tinylidarnet_s_int8_qdq_litert tinylidarnet_s_int8_qdq_tflm "models/quantized/tinylidarnet_s_int8_qdq.onnx";
    }
    // Float-in/float-out fixtures (`<name>_int8_floatio_qdq.onnx`), LiteRT BUILTIN_REF only:
    // tests/prequantized.rs runs them by name.
    floatio {
        tinylidarnet_l_int8_floatio_qdq_litert;
    }
    // The Cortex-M0 shape (`<name>_int8_m0`, what `--target pico` builds) of every bundled model
    // and of the tiny test model (its dilated convolution takes the shape's gather path).
    cortex_m0 {
        mlp256_l mlp256_l_int8_m0 "models/mlp256_l.onnx";
        mlp256_m mlp256_m_int8_m0 "models/mlp256_m.onnx";
        mlp256_s mlp256_s_int8_m0 "models/mlp256_s.onnx";
        tinylidarnet_l tinylidarnet_l_int8_m0 "models/tinylidarnet_l.onnx";
        tinylidarnet_l_torch tinylidarnet_l_torch_int8_m0 "models/tinylidarnet_l_torch.onnx";
        tinylidarnet_m tinylidarnet_m_int8_m0 "models/tinylidarnet_m.onnx";
        tinylidarnet_s tinylidarnet_s_int8_m0 "models/tinylidarnet_s.onnx";
        tiny_cnn tiny_cnn_int8_m0 "tests/data/models/tiny_cnn.onnx";
    }
    // The tiled shape (`<name>_int8_tiled`) of the same models: the host and Jetson loops.
    tiled {
        mlp256_l mlp256_l_int8_tiled "models/mlp256_l.onnx";
        mlp256_m mlp256_m_int8_tiled "models/mlp256_m.onnx";
        mlp256_s mlp256_s_int8_tiled "models/mlp256_s.onnx";
        tinylidarnet_l tinylidarnet_l_int8_tiled "models/tinylidarnet_l.onnx";
        tinylidarnet_l_torch tinylidarnet_l_torch_int8_tiled "models/tinylidarnet_l_torch.onnx";
        tinylidarnet_m tinylidarnet_m_int8_tiled "models/tinylidarnet_m.onnx";
        tinylidarnet_s tinylidarnet_s_int8_tiled "models/tinylidarnet_s.onnx";
        tiny_cnn tiny_cnn_int8_tiled "tests/data/models/tiny_cnn.onnx";
    }
    // The tiled fp32 modules (`<name>_tiled`) of the same models.
    tiled_fp32 {
        mlp256_l_tiled "models/mlp256_l.onnx";
        mlp256_m_tiled "models/mlp256_m.onnx";
        mlp256_s_tiled "models/mlp256_s.onnx";
        tinylidarnet_l_tiled "models/tinylidarnet_l.onnx";
        tinylidarnet_l_torch_tiled "models/tinylidarnet_l_torch.onnx";
        tinylidarnet_m_tiled "models/tinylidarnet_m.onnx";
        tinylidarnet_s_tiled "models/tinylidarnet_s.onnx";
        tiny_cnn_tiled "tests/data/models/tiny_cnn.onnx";
    }
}
