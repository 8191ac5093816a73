//! Damaged models never make the compiler panic.
//!
//! Deterministic, structured mutations of the bundled float and QDQ models (what a user's damaged or
//! hand-edited file looks like: a dropped node input or output, an emptied or grown initializer
//! shape, a swapped op type, a NaN / infinite / zero / negative scale, flipped bytes, a truncated
//! file) go through the import, and where the import accepts them through the compile (fp32, int8
//! calibrated or the file's own quantization) and the IR interpreter. Each must end in `Ok` or an
//! error, never a panic.
//!
//! `import::guard` catches panics inside tract (a dependency we cannot fix), but our own code must
//! not rely on it: a panic hook records every panic's location, and any panic located in tinylidar's
//! own source (even one a guard caught) fails the test, as does any panic that escapes.

use std::panic::{self, AssertUnwindSafe};
use std::path::Path;
use std::sync::Mutex;

use prost::Message;
use tinylidar_compile::quantize::from_file::Runtime;
use tinylidar_compile::plan::Plan;
use tinylidar_compile::{codegen, compile, import, ir, quantize, Quantization};
use tract_onnx::pb;
use tract_onnx::pb::tensor_proto::DataType;

/// The small bundled models: Keras/tf2onnx float, PyTorch-style float, and tf2onnx QDQ from an int8
/// .tflite.
const MODELS: &[&str] = &[
    "models/tinylidarnet_s.onnx",
    "models/mlp256_s.onnx",
    "tests/data/models/tiny_cnn.onnx",
    "models/quantized/tinylidarnet_s_int8_qdq.onnx",
    "models/quantized/mlp256_s_int8_qdq.onnx",
];
/// Nodes and initializers mutated per model (spread evenly over the graph), and byte flips and
/// truncations per model: bounds that keep the test well under a minute.
const NODES_PER_MODEL: usize = 10;
const INITIALIZERS_PER_MODEL: usize = 8;
const SCALES_PER_MODEL: usize = 4;
const BYTE_FLIPS_PER_MODEL: usize = 16;
const TRUNCATIONS_PER_MODEL: usize = 6;

/// Where every panic happened: (file, line, message).
static PANICS: Mutex<Vec<(String, u32, String)>> = Mutex::new(Vec::new());

/// A panic location inside this workspace (cargo names workspace sources by relative path;
/// dependencies and the standard library by absolute path).
fn is_ours(file: &str) -> bool {
    !Path::new(file).is_absolute()
}

struct Mutant {
    label: String,
    bytes: Vec<u8>,
}

fn root() -> &'static Path {
    Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/.."))
}

/// `count` indices spread evenly over `0..len`.
fn spread(len: usize, count: usize) -> Vec<usize> {
    if len <= count {
        return (0..len).collect();
    }
    (0..count).map(|i| i * len / count).collect()
}

/// A fixed xorshift sequence: the byte positions are the same on every run.
fn xorshift(state: &mut u64) -> u64 {
    *state ^= *state << 13;
    *state ^= *state >> 7;
    *state ^= *state << 17;
    *state
}

fn graph(model: &mut pb::ModelProto) -> &mut pb::GraphProto {
    model.graph.as_mut().expect("the bundled models have a graph")
}

/// The op a node is swapped to: a plausible neighbour that changes what its inputs mean.
fn swapped(op: &str) -> &'static str {
    match op {
        "Conv" => "MatMul",
        "MatMul" => "Conv",
        "Gemm" => "Add",
        "Add" => "Gemm",
        "Relu" => "Tanh",
        "Tanh" => "Relu",
        "QuantizeLinear" => "DequantizeLinear",
        "DequantizeLinear" => "QuantizeLinear",
        "Reshape" => "Transpose",
        "Transpose" => "Squeeze",
        "Squeeze" => "Unsqueeze",
        "Unsqueeze" => "Reshape",
        _ => "Identity",
    }
}

fn set_floats(tensor: &mut pb::TensorProto, values: Vec<f32>) {
    tensor.raw_data.clear();
    tensor.float_data = values;
}

fn floats_of(tensor: &pb::TensorProto) -> Vec<f32> {
    if tensor.raw_data.is_empty() {
        tensor.float_data.clone()
    } else {
        tensor.raw_data.chunks_exact(4).map(|b| f32::from_le_bytes([b[0], b[1], b[2], b[3]])).collect()
    }
}

fn mutants(path: &str) -> Vec<Mutant> {
    let bytes = std::fs::read(root().join(path)).expect("bundled model exists");
    let original = pb::ModelProto::decode(bytes.as_slice()).expect("bundled model decodes");
    let mut out = Vec::new();
    let mut push = |label: String, model: pb::ModelProto| out.push(Mutant { label: format!("{path}: {label}"), bytes: model.encode_to_vec() });
    let mutate = |edit: &dyn Fn(&mut pb::GraphProto)| {
        let mut model = original.clone();
        edit(graph(&mut model));
        model
    };
    let g = original.graph.as_ref().expect("graph");

    for n in spread(g.node.len(), NODES_PER_MODEL) {
        let node = &g.node[n];
        let name = format!("node {n} `{}` ({})", node.name, node.op_type);
        push(format!("{name}: last input dropped"), mutate(&|g| drop(g.node[n].input.pop())));
        push(format!("{name}: all inputs dropped"), mutate(&|g| g.node[n].input.clear()));
        push(format!("{name}: outputs dropped"), mutate(&|g| g.node[n].output.clear()));
        push(format!("{name}: input 0 names a missing tensor"), mutate(&|g| {
            if let Some(input) = g.node[n].input.first_mut() {
                *input = "no_such_tensor".into();
            }
        }));
        push(format!("{name}: output feeds its own input"), mutate(&|g| {
            let node = &mut g.node[n];
            if let (Some(input), Some(output)) = (node.input.first().cloned(), node.output.first_mut()) {
                *output = input;
            }
        }));
        let op = swapped(&node.op_type);
        push(format!("{name}: op swapped to {op}"), mutate(&|g| g.node[n].op_type = op.into()));
        push(format!("{name}: attributes dropped"), mutate(&|g| g.node[n].attribute.clear()));
    }

    for i in spread(g.initializer.len(), INITIALIZERS_PER_MODEL) {
        let name = format!("initializer `{}` {:?}", g.initializer[i].name, g.initializer[i].dims);
        push(format!("{name}: dims emptied"), mutate(&|g| g.initializer[i].dims.clear()));
        push(format!("{name}: dims grown by an axis of 2"), mutate(&|g| g.initializer[i].dims.push(2)));
        push(format!("{name}: first dim doubled"), mutate(&|g| {
            if let Some(d) = g.initializer[i].dims.first_mut() {
                *d *= 2;
            }
        }));
        push(format!("{name}: a zero dim"), mutate(&|g| g.initializer[i].dims.insert(0, 0)));
        push(format!("{name}: a negative dim"), mutate(&|g| g.initializer[i].dims.insert(0, -3)));
        push(format!("{name}: huge dims"), mutate(&|g| g.initializer[i].dims = vec![i64::MAX, 4]));
        push(format!("{name}: data halved"), mutate(&|g| {
            let t = &mut g.initializer[i];
            let keep = t.raw_data.len() / 2;
            t.raw_data.truncate(keep);
            let keep = t.float_data.len() / 2;
            t.float_data.truncate(keep);
            let keep = t.int32_data.len() / 2;
            t.int32_data.truncate(keep);
            let keep = t.int64_data.len() / 2;
            t.int64_data.truncate(keep);
        }));
        push(format!("{name}: data type changed"), mutate(&|g| {
            let t = &mut g.initializer[i];
            t.data_type = if t.data_type == DataType::Float as i32 { DataType::Int8 as i32 } else { DataType::Float as i32 };
        }));
        if g.initializer[i].data_type == DataType::Float as i32 {
            for bad in [f32::NAN, f32::INFINITY] {
                push(format!("{name}: first value {bad}"), mutate(&|g| {
                    let t = &mut g.initializer[i];
                    let mut values = floats_of(t);
                    if let Some(v) = values.first_mut() {
                        *v = bad;
                    }
                    set_floats(t, values);
                }));
            }
        }
    }

    // Q/DQ scales: input 1 of every QuantizeLinear / DequantizeLinear that is a float initializer.
    let mut scales: Vec<String> = g
        .node
        .iter()
        .filter(|n| matches!(n.op_type.as_str(), "QuantizeLinear" | "DequantizeLinear"))
        .filter_map(|n| n.input.get(1).cloned())
        .filter(|s| g.initializer.iter().any(|i| &i.name == s))
        .collect();
    scales.dedup();
    for s in spread(scales.len(), SCALES_PER_MODEL) {
        let scale = scales[s].clone();
        for bad in [0.0, -1.0, f32::NAN, f32::INFINITY, f32::MIN_POSITIVE / 1e6, 1e30] {
            push(format!("scale `{scale}` = {bad:e}"), mutate(&|g| {
                if let Some(t) = g.initializer.iter_mut().find(|t| t.name == scale) {
                    let count = floats_of(t).len();
                    set_floats(t, vec![bad; count]);
                }
            }));
        }
        push(format!("scale `{scale}`: emptied"), mutate(&|g| {
            if let Some(t) = g.initializer.iter_mut().find(|t| t.name == scale) {
                t.dims = vec![0];
                set_floats(t, Vec::new());
            }
        }));
    }

    push("graph outputs removed".into(), mutate(&|g| g.output.clear()));
    push("graph output duplicated".into(), mutate(&|g| {
        let first = g.output.first().cloned();
        g.output.extend(first);
    }));
    push("graph inputs removed".into(), mutate(&|g| g.input.clear()));
    push("graph input shape removed".into(), mutate(&|g| {
        for input in &mut g.input {
            if let Some(pb::type_proto::Value::TensorType(t)) = input.r#type.as_mut().and_then(|t| t.value.as_mut()) {
                t.shape = None;
            }
        }
    }));
    push("graph input elem type int64".into(), mutate(&|g| {
        for input in &mut g.input {
            if let Some(pb::type_proto::Value::TensorType(t)) = input.r#type.as_mut().and_then(|t| t.value.as_mut()) {
                t.elem_type = DataType::Int64 as i32;
            }
        }
    }));
    push("initializers removed".into(), mutate(&|g| g.initializer.clear()));
    push("nodes reversed".into(), mutate(&|g| g.node.reverse()));
    push("every node named the same".into(), mutate(&|g| g.node.iter_mut().for_each(|n| n.name = "same".into())));
    let mut garbage = original.clone();
    garbage.metadata_props.push(pb::StringStringEntryProto { key: "tinylidar.scan.beams".into(), value: "-7".into() });
    push("metadata beams = -7".into(), garbage);

    let mut state = 0x9e37_79b9_7f4a_7c15u64 ^ bytes.len() as u64;
    for _ in 0..BYTE_FLIPS_PER_MODEL {
        let at = (xorshift(&mut state) % bytes.len() as u64) as usize;
        let mut flipped = bytes.clone();
        flipped[at] ^= 0xff;
        out.push(Mutant { label: format!("{path}: byte {at} flipped"), bytes: flipped });
    }
    for k in 1..=TRUNCATIONS_PER_MODEL {
        let len = bytes.len() * k / (TRUNCATIONS_PER_MODEL + 1);
        out.push(Mutant { label: format!("{path}: truncated to {len} bytes"), bytes: bytes[..len].to_vec() });
    }
    out.push(Mutant { label: format!("{path}: last byte cut"), bytes: bytes[..bytes.len() - 1].to_vec() });
    out
}

/// A few deterministic scans of the model's input length (ranges between 0.5 and 10 m).
fn scans(graph: &ir::Graph) -> Vec<Vec<f32>> {
    let len = graph.input.elements();
    (0..4).map(|s| (0..len).map(|i| 0.5 + ((i * 7 + s * 13) % 96) as f32 / 10.0).collect()).collect()
}

/// Import, then (if accepted) compile and run the IR: `Ok(())` or the first error, as text.
fn run(mutant: &Mutant) -> Result<(), String> {
    let path = Path::new("mutant.onnx");
    let imported = import::import_model(&mutant.bytes, "mutant.onnx", path).map_err(|e| e.to_string())?;
    let graph = imported.graph;
    let options = codegen::Options::default();
    let inputs = scans(&graph);
    for scan in &inputs {
        ir::evaluate(&graph, scan);
    }
    match &imported.quantization {
        Some(file) => {
            for runtime in [Runtime::LiteRtReference, Runtime::TfliteMicro] {
                let compiled = compile(graph.clone(), Quantization::FromFile { file, runtime }, &options).map_err(|e| e.to_string())?;
                run_int8(&compiled.plan, &inputs);
            }
        }
        None => {
            // The fp32 module is not run, but generating it must not panic either.
            compile(graph.clone(), Quantization::Float, &options).map_err(|e| e.to_string())?;
            let calibrate = Quantization::Calibrate { scans: &inputs, choice: quantize::Choice::Best, source: "mutation test", progress: &mut |_, _| {} };
            let compiled = compile(graph, calibrate, &options).map_err(|e| e.to_string())?;
            run_int8(&compiled.plan, &inputs);
        }
    }
    Ok(())
}

fn run_int8(plan: &Plan, inputs: &[Vec<f32>]) {
    let Plan::Int8(plan) = plan else { panic!("an int8 compilation planned fp32") };
    let q = &plan.graph;
    for scan in inputs {
        let raw = quantize::reference::run_quantized(q, &quantize::reference::quantize_input(q, scan));
        q.finish(&raw);
    }
}

#[test]
fn mutated_models_give_errors_not_panics() {
    // Let the import install its guard's hook first, so ours sees panics inside guards too.
    let tiny = std::fs::read(root().join("tests/data/models/tiny_cnn.onnx")).expect("tiny model");
    import::import_model(&tiny, "tiny_cnn.onnx", Path::new("tiny_cnn.onnx")).expect("the unmutated tiny model imports");
    let previous = panic::take_hook();
    panic::set_hook(Box::new(move |info| {
        let (file, line) = info.location().map_or(("<unknown>".to_string(), 0), |l| (l.file().to_string(), l.line()));
        let message = info
            .payload()
            .downcast_ref::<&str>()
            .map(|s| s.to_string())
            .or_else(|| info.payload().downcast_ref::<String>().cloned())
            .unwrap_or_default();
        PANICS.lock().unwrap_or_else(|e| e.into_inner()).push((file.clone(), line, message));
        if is_ours(&file) {
            previous(info);
        }
    }));

    let (mut total, mut errors, mut accepted) = (0usize, 0usize, 0usize);
    let mut failures = Vec::new();
    let started = std::time::Instant::now();
    for model in MODELS {
        for mutant in mutants(model) {
            total += 1;
            PANICS.lock().unwrap_or_else(|e| e.into_inner()).clear();
            let outcome = panic::catch_unwind(AssertUnwindSafe(|| run(&mutant)));
            let panics = std::mem::take(&mut *PANICS.lock().unwrap_or_else(|e| e.into_inner()));
            let ours: Vec<String> = panics.iter().filter(|(file, ..)| is_ours(file)).map(|(f, l, m)| format!("{f}:{l}: {m}")).collect();
            match outcome {
                Err(_) => failures.push(format!("{}: escaped panic {panics:?}", mutant.label)),
                Ok(_) if !ours.is_empty() => failures.push(format!("{}: panic in our code (caught by a guard) at {}", mutant.label, ours.join("; "))),
                Ok(Ok(())) => accepted += 1,
                Ok(Err(message)) => {
                    assert!(!message.trim().is_empty(), "{}: empty error message", mutant.label);
                    errors += 1;
                }
            }
        }
    }
    drop(panic::take_hook());
    println!(
        "mutations: {total}, errors: {errors}, accepted: {accepted}, panics in our code: {} ({:.1} s)",
        failures.len(),
        started.elapsed().as_secs_f64()
    );
    assert!(failures.is_empty(), "{} of {total} mutations panicked:\n{}", failures.len(), failures.join("\n"));
    assert!(errors > total / 2, "most mutations damage the model: only {errors} of {total} were rejected");
}
