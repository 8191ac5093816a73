//! `tinylidar-compile`: the command line. See `tinylidar-compile --help`.

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use anyhow::{Context, Result};
use clap::{Args, Parser, Subcommand};
use indicatif::{ProgressBar, ProgressStyle};
use tinylidar_compile::check::{model_inputs, Agreement, TractReference};
use tinylidar_compile::import::prequantized::FileQuantization;
use tinylidar_compile::qdq::{FileOutput, TractQdqFile};
use tinylidar_compile::quantize::from_file::Runtime;
use tinylidar_compile::{codegen, emit, ir, metadata, quantize, report};

/// The project's standard recorded scans (400 Hokuyo UST-10LX scans recorded in the simulator on a
/// held-out track, see models/data/README.md), used when no --scans is given.
const BUNDLED_SCANS: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../models/data/recorded_scans.mcap");
/// The tinylidar source tree this compiler was built from: the `--target` templates and the crates
/// they depend on.
const SOURCE_TREE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/..");
/// The generated code must agree with tract to this absolute difference on every output.
const CHECK_TOLERANCE: f32 = 1e-4;

/// Compile a TinyLidarNet / MLP ONNX model into a standalone, allocation-free Rust module.
///
/// Prints a per-layer report, checks the lowered model against tract on scans (bundled ones, or
/// your recording with --scans) and writes `<model name>.rs`.
#[derive(Debug, Parser)]
#[command(version, about, args_conflicts_with_subcommands = true, subcommand_negates_reqs = true)]
struct Cli {
    #[command(subcommand)]
    command: Option<Command>,
    #[command(flatten)]
    compile: CompileArgs,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Summarise a recording: scan count, rate, geometry, share of invalid ranges, per LaserScan topic.
    Scans {
        /// A ROS 1 .bag, a ROS 2 bag folder (or its .db3), or an .mcap file.
        recording: PathBuf,
        /// Only this LaserScan topic.
        #[arg(long)]
        topic: Option<String>,
    },
}

#[derive(Debug, Args)]
struct CompileArgs {
    /// The ONNX model to compile.
    #[arg(required = true)]
    model: Option<PathBuf>,
    /// Where to write the generated module (default: `<model stem>.rs` in the current folder); with
    /// --target, the folder of the crate.
    #[arg(short, long, value_name = "FILE")]
    out: Option<PathBuf>,
    /// Write a complete crate instead of a module: the template `targets/<TARGET>/` with the
    /// generated module as its model, into the folder --out (e.g. `--target host`: a binary that runs
    /// the model on a recording and prints the commands).
    #[arg(long, requires = "out")]
    target: Option<String>,
    /// With --target: the tinylidar source tree holding the templates and the crates they depend on
    /// (default: the one this compiler was built from).
    #[arg(long, value_name = "DIR", requires = "target")]
    tinylidar_src: Option<PathBuf>,
    /// Also write the report as JSON to this file (`-` for standard output).
    #[arg(long, value_name = "FILE")]
    report_json: Option<PathBuf>,
    /// Cross-check on this recording (ROS 1 .bag, ROS 2 bag folder or .db3, .mcap) instead of the
    /// bundled scans. Scans are preprocessed as a driver does: invalid ranges interpolated, clipped,
    /// resampled onto the model's beam layout.
    #[arg(long, value_name = "RECORDING")]
    scans: Option<PathBuf>,
    /// LaserScan topic in --scans (default: the only one).
    #[arg(long, requires = "scans")]
    topic: Option<String>,
    /// Override model metadata, e.g. `--meta tinylidar.output.speed.scale=6.0` (repeatable).
    #[arg(long, value_name = "KEY=VALUE")]
    meta: Vec<String>,
    /// Skip the cross-check against tract.
    #[arg(long)]
    no_check: bool,
    /// Arithmetic of the generated module: int8 (TFLite int8 scheme, calibrated on the scans) or
    /// fp32 (the model's own float maths).
    #[arg(long, value_enum, default_value_t = Precision::Int8)]
    precision: Precision,
    /// int8 calibration: `best` (try min/max and percentile, keep the more accurate on the scans),
    /// `minmax`, `percentile` (99.99) or `percentile:P`.
    #[arg(long, default_value = "best", value_parser = parse_choice)]
    calibration: quantize::Choice,
    /// For a pre-quantized (QDQ) model: whose integer results to reproduce bit for bit, `litert`
    /// (LiteRT's reference kernels, BUILTIN_REF) or `tflm` (TensorFlow Lite Micro). They differ only
    /// in how FULLY_CONNECTED rounds.
    #[arg(long, default_value = "litert")]
    runtime: Runtime,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
enum Precision {
    Int8,
    Fp32,
}

fn parse_choice(text: &str) -> Result<quantize::Choice, String> {
    if text == "best" {
        Ok(quantize::Choice::Best)
    } else {
        text.parse().map(quantize::Choice::Fixed)
    }
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Some(Command::Scans { recording, topic }) => summarize(&recording, topic.as_deref()),
        None => compile(cli.compile),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(error) => {
            eprintln!("error: {error:#}");
            ExitCode::FAILURE
        }
    }
}

fn compile(args: CompileArgs) -> Result<()> {
    let model = args.model.clone().context("a model is required")?;
    let overrides = args.meta.iter().map(|m| metadata::parse_override(m)).collect::<Result<Vec<_>, _>>()?;
    let imported = tinylidar_compile::import::import(&model)?;
    let graph = imported.graph.with_metadata_overrides(&overrides).with_context(|| format!("{}", model.display()))?;
    if let Some(file) = &imported.quantization {
        return compile_prequantized(&args, &model, graph, file);
    }
    if graph.metadata.all_defaults() {
        println!("note: {} carries no tinylidar metadata; scan layout and output maps are defaults", model.display());
    }
    let compiled = tinylidar_compile::compile_graph(graph, &codegen::Options::default())?;
    println!("{}", compiled.report);
    let needs_scans = !args.no_check || args.precision == Precision::Int8;
    let scans = if needs_scans {
        Some(match &args.scans {
            Some(path) => (format!("recorded scans of {}", path.display()), recorded_inputs(path, args.topic.as_deref(), &compiled.plan.graph)?),
            None => (
                "bundled recorded scans".to_string(),
                recorded_inputs(Path::new(BUNDLED_SCANS), None, &compiled.plan.graph)
                    .context("the bundled scans (models/data/recorded_scans.mcap in the source tree) are missing; pass --scans <recording>")?,
            ),
        })
    } else {
        None
    };
    if let (false, Some((label, inputs))) = (args.no_check, &scans) {
        cross_check(&model, &compiled.plan.graph, label, inputs)?;
    }
    if let Some(path) = &args.report_json {
        let json = compiled.report.to_json();
        if path == Path::new("-") {
            println!("{json}");
        } else {
            std::fs::write(path, json + "\n").with_context(|| format!("cannot write {}", path.display()))?;
        }
    }
    let module = match (args.precision, &scans) {
        (Precision::Int8, Some((label, inputs))) => {
            if args.scans.is_none() {
                println!("note: calibrating on the bundled recorded scans (pass --scans <recording> to calibrate on your own)");
            }
            let progress = bar(0, "calibrating");
            let int8 = tinylidar_compile::compile_int8(&compiled.plan.graph, inputs, args.calibration, label, &codegen::Options::default(), &mut |done, total| {
                progress.set_length(total as u64);
                progress.set_position(done as u64);
            })
            .with_context(|| format!("int8 compilation of {}", model.display()))?;
            progress.finish_and_clear();
            println!("{}", report::int8_summary(&int8.plan, &int8.candidates));
            int8.module
        }
        _ => compiled.module,
    };
    write_output(&args, &model, &module)
}

/// Writes the module where --out says, or with --target the crate around it.
fn write_output(args: &CompileArgs, model: &Path, module: &codegen::Module) -> Result<()> {
    let Some(target) = &args.target else {
        let out = args.out.clone().unwrap_or_else(|| PathBuf::from(format!("{}.rs", emit::module_name(model))));
        emit::write_module(module, &out)?;
        println!("wrote {} ({} KiB)", out.display(), module.text.len() / 1024);
        return Ok(());
    };
    let dir = args.out.as_deref().context("--target needs --out <DIR>")?;
    let source_tree = args.tinylidar_src.clone().unwrap_or_else(|| PathBuf::from(SOURCE_TREE));
    let spec = emit::target::TargetSpec { target, source_tree: &source_tree, model };
    let emitted = emit::target::emit_crate(&spec, module, dir)?;
    println!("wrote the `{target}` crate to {} (model: {}); build it with `cargo build --release --manifest-path {}`", emitted.dir.display(), emitted.module.display(), emitted.manifest.display());
    Ok(())
}

/// A pre-quantized (QDQ) model: its own scales, no calibration; checked against tract running the
/// file itself.
fn compile_prequantized(args: &CompileArgs, model: &Path, graph: ir::Graph, file: &FileQuantization) -> Result<()> {
    anyhow::ensure!(
        args.precision == Precision::Int8,
        "{} is pre-quantized (QDQ): it compiles to int8 with its own scales; for fp32, compile the float model it was quantized from",
        model.display()
    );
    println!(
        "note: {} is pre-quantized (QDQ): compiled with its own scales and zero points, integer results as {} (no calibration{})",
        model.display(),
        args.runtime.name(),
        if args.calibration != quantize::Choice::Best { "; --calibration is ignored" } else { "" }
    );
    if graph.metadata.all_defaults() {
        println!("note: {} carries no tinylidar metadata; scan layout and output maps are defaults", model.display());
    }
    let compiled = tinylidar_compile::compile_prequantized(&graph, file, args.runtime, &codegen::Options::default())
        .with_context(|| format!("int8 compilation of {}", model.display()))?;
    println!("{}", report::int8_summary(&compiled.plan, &[]));
    if !args.no_check {
        let (label, inputs) = match &args.scans {
            Some(path) => (format!("recorded scans of {}", path.display()), recorded_inputs(path, args.topic.as_deref(), &graph)?),
            None => ("bundled recorded scans".to_string(), recorded_inputs(Path::new(BUNDLED_SCANS), None, &graph)?),
        };
        check_against_file(model, &graph, file, &compiled.plan.graph, &label, &inputs)?;
    }
    write_output(args, model, &compiled.module)
}

/// Our int8 model (the reference interpreter, which the generated code matches bit for bit) against
/// tract running the QDQ file in float between its Q/DQ pairs: reported in int8 steps of the output.
fn check_against_file(model: &Path, graph: &ir::Graph, file: &FileQuantization, q: &quantize::QGraph, label: &str, inputs: &[Vec<f32>]) -> Result<()> {
    use quantize::reference;
    anyhow::ensure!(!inputs.is_empty(), "no scans to check on");
    let tract = TractQdqFile::load(model, &graph.source.input_shape, file.int8_input)?;
    let step = q.activation_output.unwrap_or(q.output_params()).scale;
    let (mut identical, mut total, mut max_steps) = (0usize, 0usize, 0.0f32);
    let progress = bar(inputs.len() as u64, "checking");
    for (index, scan) in inputs.iter().enumerate() {
        let quantized = reference::quantize_input(q, scan);
        let raw = reference::run_quantized(q, &quantized);
        let steps: Vec<f32> = match tract.run(index, &quantized, scan)? {
            FileOutput::Int8(theirs) => {
                let ours = reference::activation_output(q, &raw).unwrap_or(raw);
                ours.iter().zip(&theirs).map(|(a, b)| (*a as f32 - *b as f32).abs()).collect()
            }
            FileOutput::Float(theirs) => q.finish(&raw).iter().zip(&theirs).map(|(a, b)| ((a - b) / step).abs()).collect(),
        };
        for s in steps {
            identical += usize::from(s < 0.5);
            total += 1;
            max_steps = max_steps.max(s);
        }
        progress.inc(1);
    }
    progress.finish_and_clear();
    println!(
        "check: int8 vs tract running {} on {} {label}: {identical}/{total} outputs identical ({:.1} %), max {max_steps:.1} int8 steps \
         (tract computes in float between the Q/DQ pairs and rounds half to even, so a step or two apart is expected)",
        model.display(),
        inputs.len(),
        100.0 * identical as f64 / total.max(1) as f64
    );
    Ok(())
}

fn bar(total: u64, what: &str) -> ProgressBar {
    let bar = ProgressBar::new(total);
    let style = ProgressStyle::with_template("{msg:>10} [{bar:40}] {pos}/{len} ({eta})").map(|s| s.progress_chars("=> "));
    if let Ok(style) = style {
        bar.set_style(style);
    }
    bar.set_message(what.to_string());
    bar
}

/// The lowered model (our IR, evaluated in fp32) against tract running the ONNX file itself.
fn cross_check(model: &Path, graph: &ir::Graph, label: &str, inputs: &[Vec<f32>]) -> Result<()> {
    anyhow::ensure!(!inputs.is_empty(), "no scans to check on");
    let reference = TractReference::load(model, &graph.source.input_shape)?;
    let mut agreement = Agreement::default();
    let progress = bar(inputs.len() as u64, "checking");
    for (index, scan) in inputs.iter().enumerate() {
        let expected = reference.run(index, scan)?;
        agreement.add(index, &expected, &ir::evaluate(graph, scan));
        progress.inc(1);
    }
    progress.finish_and_clear();
    let diffs: Vec<String> = agreement.max_abs_diff.iter().map(|d| format!("{d:.1e}")).collect();
    println!("check: IR vs tract on {} {label}: max |diff| per output [{}]", agreement.scans, diffs.join(", "));
    anyhow::ensure!(
        agreement.max() <= CHECK_TOLERANCE,
        "the lowered model disagrees with tract by {} on scan {} (tolerance {CHECK_TOLERANCE})",
        agreement.max(),
        agreement.worst_scan
    );
    Ok(())
}

/// A recording's scans, read with a progress bar and preprocessed onto the model's layout.
fn recorded_inputs(path: &Path, topic: Option<&str>, graph: &ir::Graph) -> Result<Vec<Vec<f32>>> {
    let bag = tinylidar_scans::open(path)?;
    let progress = bar(0, "reading");
    let recording = bag.read_scans(topic, |done, total| {
        progress.set_length(total);
        progress.set_position(done);
    })?;
    progress.finish_and_clear();
    Ok(model_inputs(&recording, &graph.metadata)?)
}

fn summarize(path: &Path, topic: Option<&str>) -> Result<()> {
    let bag = tinylidar_scans::open(path)?;
    let progress = bar(0, "reading");
    let update = |done: u64, total: u64| {
        progress.set_length(total);
        progress.set_position(done);
    };
    let recordings = match topic {
        Some(topic) => vec![bag.read_scans(Some(topic), update)?],
        None => bag.read_all_scans(update)?,
    };
    progress.finish_and_clear();
    anyhow::ensure!(!recordings.is_empty(), "{} has no LaserScan topic", path.display());
    for recording in &recordings {
        println!("{}", tinylidar_scans::summarize(recording));
    }
    Ok(())
}
