//! `tinylidar-compile`: the command line. See `tinylidar-compile --help`.

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use anyhow::{Context, Result};
use clap::{Args, Parser, Subcommand};
use indicatif::{ProgressBar, ProgressStyle};
use tinylidar_compile::check::{self, model_inputs};
use tinylidar_compile::quantize::from_file::Runtime;
use tinylidar_compile::{codegen, emit, ir, metadata, plan, quantize, Quantization};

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
/// your recording with --scans) and writes `<model name>.rs` and, next to it, the weights file it
/// includes, `<model name>.weights.bin`.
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
    /// Hardware in the loop: compile MODEL to int8 as `--target` does, check that the board runs
    /// that model (its ModelInfo hashes), stream RECORDING's scans to it as Scan frames and check
    /// every reply bit for bit against the firmware core run on the host with the int8 reference
    /// interpreter; print the latency table.
    Hil(HilArgs),
}

#[derive(Debug, Args)]
struct HilArgs {
    /// The ONNX model the board's crate was emitted from.
    model: PathBuf,
    /// The board: `tcp:HOST:PORT` (e.g. QEMU's `-serial tcp:127.0.0.1:PORT,server=on`), `unix:PATH`,
    /// or a serial device already in raw mode (`stty -F DEV 115200 raw -echo`).
    #[arg(long)]
    port: String,
    /// The scans to stream (ROS 1 .bag, ROS 2 bag folder or .db3, .mcap).
    recording: PathBuf,
    /// LaserScan topic in RECORDING (default: the only one).
    #[arg(long)]
    topic: Option<String>,
    /// Calibrate on this recording instead of the bundled scans (as the crate was compiled).
    #[arg(long, value_name = "RECORDING")]
    scans: Option<PathBuf>,
    /// The `--target` the board's crate was emitted with: its kernels decide the layout of the
    /// weights whose hash the board reports (pico and qemu-m0 pack them for the Cortex-M0).
    #[arg(long, default_value = "pico")]
    target: String,
    /// int8 calibration, as for compiling.
    #[arg(long, default_value = "best", value_parser = parse_choice)]
    calibration: quantize::Choice,
    /// Stream at most this many scans.
    #[arg(long)]
    max_scans: Option<usize>,
    /// Seconds to wait for one reply.
    #[arg(long, default_value_t = 10.0)]
    timeout: f64,
    /// The board is QEMU with `-icount shift=N`: also print executed instructions.
    #[arg(long, value_name = "N")]
    icount_shift: Option<u32>,
}

#[derive(Debug, Args)]
struct CompileArgs {
    /// The ONNX model to compile.
    #[arg(required = true)]
    model: Option<PathBuf>,
    /// Where to write the generated module (default: `<model stem>.rs` in the current folder; its
    /// weights file goes next to it as `<module name>.weights.bin`); with --target, the folder of
    /// the crate.
    #[arg(short, long, value_name = "FILE")]
    out: Option<PathBuf>,
    /// Write a complete crate instead of a module: the template `targets/<TARGET>/` with the
    /// generated module as its model, into the folder --out (e.g. `--target host`: a binary that runs
    /// the model on a recording and prints the commands). `pico` and `qemu-m0` get the Cortex-M0
    /// int8 loops (channel-blocked, calling tinylidar-runtime's assembly kernel); the others the
    /// portable ones.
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
        Some(Command::Hil(args)) => hil(args),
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
    let out = args.out.clone().unwrap_or_else(|| PathBuf::from(format!("{}.rs", emit::module_name(&model))));
    // The module is named after the file it is written to; its weights file takes the same name.
    // With --target that file is the template's src/model/model.rs, whatever the folder is called.
    let module_file = if args.target.is_some() { PathBuf::from(emit::target::MODEL_FILE) } else { out.clone() };
    let kernels = args.target.as_deref().map_or(codegen::Kernels::Portable, codegen::Kernels::for_target);
    let options = codegen::Options::named(emit::module_name(&module_file)).with_kernels(kernels);
    if imported.quantization.is_some() {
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
    }
    if graph.metadata.all_defaults() {
        println!("note: {} carries no tinylidar metadata; scan layout and output maps are defaults", model.display());
    }
    let needs_scans = !args.no_check || (args.precision == Precision::Int8 && imported.quantization.is_none());
    let scans = if needs_scans { Some(scans(&args, &graph)?) } else { None };
    let compiled = match (&imported.quantization, &scans) {
        (Some(file), _) => {
            let compiled = tinylidar_compile::compile(graph.clone(), Quantization::FromFile { file, runtime: args.runtime }, &options)
                .with_context(|| format!("int8 compilation of {}", model.display()))?;
            if let (Some((label, inputs)), plan::Plan::Int8(plan)) = (&scans, &compiled.plan) {
                let progress = bar(inputs.len() as u64, "checking");
                let agreement = check::check_against_file(&model, &graph, file, &plan.graph, inputs, &mut |done, _| progress.set_position(done as u64))?;
                progress.finish_and_clear();
                println!(
                    "check: int8 vs tract running {} on {} {label}: {}/{} outputs identical ({:.1} %), max {:.1} int8 steps \
                     (tract computes in float between the Q/DQ pairs and rounds half to even, so a step or two apart is expected)",
                    model.display(),
                    agreement.scans,
                    agreement.identical,
                    agreement.outputs,
                    agreement.identical_percent(),
                    agreement.max_steps
                );
            }
            compiled
        }
        (None, scans) => {
            if let (false, Some((label, inputs))) = (args.no_check, scans) {
                let progress = bar(inputs.len() as u64, "checking");
                let agreement = check::cross_check(&model, &graph, inputs, &mut |done, _| progress.set_position(done as u64))?;
                progress.finish_and_clear();
                let diffs: Vec<String> = agreement.max_abs_diff.iter().map(|d| format!("{d:.1e}")).collect();
                println!("check: IR vs tract on {} {label}: max |diff| per output [{}]", agreement.scans, diffs.join(", "));
                anyhow::ensure!(
                    agreement.max() <= CHECK_TOLERANCE,
                    "the lowered model disagrees with tract by {} on scan {} (tolerance {CHECK_TOLERANCE})",
                    agreement.max(),
                    agreement.worst_scan
                );
            }
            match (args.precision, scans) {
                (Precision::Int8, Some((label, inputs))) => {
                    if args.scans.is_none() {
                        println!("note: calibrating on the bundled recorded scans (pass --scans <recording> to calibrate on your own)");
                    }
                    let progress = bar(0, "calibrating");
                    let mut update = |done: usize, total: usize| {
                        progress.set_length(total as u64);
                        progress.set_position(done as u64);
                    };
                    let quantization = Quantization::Calibrate { scans: inputs, choice: args.calibration, source: label, progress: &mut update };
                    let compiled = tinylidar_compile::compile(graph, quantization, &options).with_context(|| format!("int8 compilation of {}", model.display()))?;
                    progress.finish_and_clear();
                    compiled
                }
                _ => tinylidar_compile::compile(graph, Quantization::Float, &options)?,
            }
        }
    };
    println!("{}", compiled.report);
    if let Some(path) = &args.report_json {
        let json = compiled.report.to_json();
        if path == Path::new("-") {
            println!("{json}");
        } else {
            std::fs::write(path, json + "\n").with_context(|| format!("cannot write {}", path.display()))?;
        }
    }
    write_output(&args, &model, &compiled.module)
}

/// Writes the module (and its weights file) where --out says, or with --target the crate around it.
fn write_output(args: &CompileArgs, model: &Path, module: &codegen::Module) -> Result<()> {
    let Some(target) = &args.target else {
        let out = args.out.clone().unwrap_or_else(|| PathBuf::from(format!("{}.rs", emit::module_name(model))));
        emit::write_module(module, &out)?;
        println!(
            "wrote {} ({}) and {} ({})",
            out.display(),
            size(module.text.len()),
            emit::weights_path(module, &out).display(),
            size(module.weights.len())
        );
        return Ok(());
    };
    let dir = args.out.as_deref().context("--target needs --out <DIR>")?;
    let source_tree = args.tinylidar_src.clone().unwrap_or_else(|| PathBuf::from(SOURCE_TREE));
    let spec = emit::target::TargetSpec { target, source_tree: &source_tree, model };
    let emitted = emit::target::emit_crate(&spec, module, dir)?;
    println!(
        "wrote the `{target}` crate to {} (model: {}); build it with `cargo build --release --manifest-path {}`",
        emitted.dir.display(),
        emitted.module.display(),
        emitted.manifest.display()
    );
    Ok(())
}

/// `812 B`, `46 KiB`, `4.2 MiB`.
fn size(bytes: usize) -> String {
    const KIB: usize = 1024;
    match bytes {
        b if b < KIB => format!("{b} B"),
        b if b < KIB * KIB => format!("{} KiB", b.div_ceil(KIB)),
        b => format!("{:.1} MiB", b as f64 / (KIB * KIB) as f64),
    }
}

/// The scans to check and calibrate on: `--scans`, or the bundled recording; and where they came from.
fn scans(args: &CompileArgs, graph: &ir::Graph) -> Result<(String, Vec<Vec<f32>>)> {
    Ok(match &args.scans {
        Some(path) => (format!("recorded scans of {}", path.display()), recorded_inputs(path, args.topic.as_deref(), graph)?),
        None => (
            "bundled recorded scans".to_string(),
            recorded_inputs(Path::new(BUNDLED_SCANS), None, graph)
                .context("the bundled scans (models/data/recorded_scans.mcap in the source tree) are missing; pass --scans <recording>")?,
        ),
    })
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

fn hil(args: HilArgs) -> Result<()> {
    use tinylidar_compile::hil::{self, HilOptions, HostReference, Link};
    let imported = tinylidar_compile::import::import(&args.model)?;
    anyhow::ensure!(imported.quantization.is_none(), "{} is pre-quantized (QDQ); hil checks models calibrated by tinylidar-compile", args.model.display());
    let graph = imported.graph;
    let calibration_args = CompileArgs {
        model: Some(args.model.clone()),
        out: None,
        target: None,
        tinylidar_src: None,
        report_json: None,
        scans: args.scans.clone(),
        topic: None,
        meta: Vec::new(),
        no_check: true,
        precision: Precision::Int8,
        calibration: args.calibration,
        runtime: Runtime::LiteRtReference,
    };
    let (label, inputs) = scans(&calibration_args, &graph)?;
    let progress = bar(0, "calibrating");
    let mut update = |done: usize, total: usize| {
        progress.set_length(total as u64);
        progress.set_position(done as u64);
    };
    let quantization = Quantization::Calibrate { scans: &inputs, choice: args.calibration, source: &label, progress: &mut update };
    let options = codegen::Options::named("model").with_kernels(codegen::Kernels::for_target(&args.target));
    let compiled = tinylidar_compile::compile(graph, quantization, &options).with_context(|| format!("int8 compilation of {}", args.model.display()))?;
    progress.finish_and_clear();
    let plan::Plan::Int8(plan) = compiled.plan else { anyhow::bail!("not an int8 plan") };
    let contract = plan.graph.metadata.contract();
    let host = HostReference::new(plan.graph, &compiled.module.weights)?;
    let recording = tinylidar_scans::open(&args.recording)?.read_scans(args.topic.as_deref(), |_, _| {})?;
    let mut link = Link::open(&args.port)?;
    let options = HilOptions { reply_timeout: std::time::Duration::from_secs_f64(args.timeout), max_scans: args.max_scans, time_budget: None };
    let report = tinylidar_compile::with_host_firmware!(host, contract, |firmware| hil::run(&mut link, firmware, &recording.scans, &options))?;
    println!(
        "{} on the board ({}): {}/{} replies bit-identical to the host (int8 reference)",
        report.board.name.as_str(),
        args.port,
        report.identical,
        report.scans
    );
    for m in report.mismatches.iter().take(10) {
        println!("  scan {}: board {:?}\n           host  {:?}", m.seq, m.board, m.host);
    }
    let s = &report.stats;
    println!(
        "board stats: {} frames ok, {} bad CRC, {} bad COBS, {} too long, {} bad version, {} unknown type, {} bad length, {} scans rejected, {} inferences",
        s.frames_ok, s.bad_crc, s.bad_cobs, s.too_long, s.bad_version, s.unknown_type, s.bad_length, s.scans_rejected, s.inferences
    );
    print!("{}", report.latency_table(args.icount_shift));
    anyhow::ensure!(report.mismatches.is_empty(), "{} of {} replies differ from the host's", report.mismatches.len(), report.scans);
    Ok(())
}
