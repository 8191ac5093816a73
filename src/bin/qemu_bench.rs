//! `tinylidar-qemu-bench`: the paper's Pico column on the ARMv6-M instruction stream. Executed
//! instructions of one inference of a generated module on the Cortex-M0 instruction set, counted
//! under QEMU (`qemu-system-arm -M mps2-an385 -icount shift=0`), per inference and per MAC, with an
//! RP2040 time estimate and TFLM + CMSIS-NN beside it. A benchmark, not a test: it prints a table.
//!
//! ```text
//! cargo run --bin tinylidar-qemu-bench [-- --module PATH.rs ... --scan N]
//! ```
//!
//! Every module (default: the committed TinyLidarNet L, M, S int8 and L fp32 in
//! models/generated/modules/; any generated module works) is emitted as a `qemu-m0` crate through
//! the compiler's `--target` emission, its `bench` binary built (release: opt-level 3, fat LTO) and
//! run under QEMU. The board times `predict_quantized` (int8: integers only, on the quantized scan)
//! and `predict` (float in and out) on one recorded scan with SysTick, which the board calibrates
//! against a loop of exactly two instructions per iteration at two lengths (40 instructions per tick
//! on this machine). See targets/qemu-m0/src/bin/bench.rs for the board side.

use std::io::{BufRead, BufReader, Write};
use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode, Stdio};

use clap::Parser;
use tinylidar_compile::codegen::Module;
use tinylidar_compile::emit;

/// Cycles per instruction assumed for the RP2040 estimate: the Cortex-M0+ runs ALU ops and MULS in
/// 1 cycle, loads, stores and taken branches in 2; the inner loops are about a third loads and
/// branches. Code and weights are assumed to hit SRAM or the XIP cache (misses cost more).
const RP2040_CPI: f64 = 1.3;
const RP2040_HZ: f64 = 133e6;
/// TFLM with CMSIS-NN kernels (-O3), TinyLidarNet L int8, one inference, counted the same way
/// (issue 11's table; not rerun here).
const TFLM_CMSIS_NN_L_INSTRUCTIONS: f64 = 11.79e6;
/// The paper's measured Pico latency of TinyLidarNet L int8 under TFLM.
const PAPER_PICO_L_MS: f64 = 196.0;

const DEFAULT_MODULES: [&str; 4] = ["tinylidarnet_l_int8", "tinylidarnet_m_int8", "tinylidarnet_s_int8", "tinylidarnet_l"];

#[derive(Parser, Debug)]
#[command(name = "tinylidar-qemu-bench", version)]
struct Args {
    /// A generated module (`<name>.rs` with its `<name>.weights.bin` beside it); repeatable.
    /// Default: TinyLidarNet L, M, S int8 and L fp32 from models/generated/modules/.
    #[arg(long = "module", value_name = "PATH.rs")]
    modules: Vec<PathBuf>,
    /// The recording whose scan is fed to the model.
    #[arg(long, default_value = concat!(env!("CARGO_MANIFEST_DIR"), "/models/data/recorded_scans.mcap"))]
    recording: PathBuf,
    /// Which scan of the recording.
    #[arg(long, default_value_t = 0)]
    scan: usize,
    /// Where the crates are emitted and built (kept between runs, so a rerun builds only the model).
    #[arg(long, default_value = concat!(env!("CARGO_MANIFEST_DIR"), "/target/qemu-m0-bench"))]
    work_dir: PathBuf,
}

/// What the board reported for one module.
#[derive(Debug)]
struct Measured {
    name: String,
    precision: String,
    macs: u64,
    instructions_per_tick: f64,
    predict_quantized: Option<f64>,
    predict: f64,
    /// The release build did not link: a panic path survives (measured with `reachable-panics`).
    panics: bool,
}

fn main() -> ExitCode {
    match run(Args::parse()) {
        Ok(()) => ExitCode::SUCCESS,
        Err(error) => {
            eprintln!("error: {error}");
            ExitCode::FAILURE
        }
    }
}

fn run(args: Args) -> Result<(), String> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let modules: Vec<PathBuf> = if args.modules.is_empty() {
        DEFAULT_MODULES.iter().map(|name| root.join("models/generated/modules").join(format!("{name}.rs"))).collect()
    } else {
        args.modules.clone()
    };
    let recording = tinylidar_scans::open(&args.recording)
        .and_then(|bag| bag.read_scans(None, |_, _| {}))
        .map_err(|e| format!("{}: {e}", args.recording.display()))?;
    let scan = recording.scans.get(args.scan).ok_or_else(|| format!("{} has {} scans", args.recording.display(), recording.scans.len()))?;
    let mut results = Vec::new();
    for module in &modules {
        eprintln!("building and running {} ...", module.display());
        results.push(measure(root, module, scan, &args.work_dir)?);
    }
    print_table(&results, &modules);
    Ok(())
}

/// Emits, builds and runs the bench for one module.
fn measure(root: &Path, module_path: &Path, scan: &tinylidar_scans::Scan, work_dir: &Path) -> Result<Measured, String> {
    let name = module_path.file_stem().and_then(|s| s.to_str()).ok_or_else(|| format!("{}: not a module file name", module_path.display()))?.to_string();
    let text = std::fs::read_to_string(module_path).map_err(|e| format!("{}: {e}", module_path.display()))?;
    let weights_path = module_path.with_file_name(format!("{name}.weights.bin"));
    let weights = std::fs::read(&weights_path).map_err(|e| format!("{}: {e}", weights_path.display()))?;
    let file = syn::parse_file(&text).map_err(|e| format!("{}: not Rust: {e}", module_path.display()))?;
    let module = Module { name: name.clone(), file, text, weights };
    let dir = work_dir.join(&name);
    let spec = emit::target::TargetSpec { target: "qemu-m0", source_tree: root, model: module_path };
    emit::target::emit_crate(&spec, &module, &dir).map_err(|e| e.to_string())?;
    // One target folder for all modules: only the model's crate is rebuilt per module. Built from
    // the crate's folder, where its .cargo/config.toml selects thumbv6m-none-eabi.
    let build = |features: &[&str]| {
        Command::new(std::env::var("CARGO").unwrap_or_else(|_| "cargo".into()))
            .args(["build", "--release", "--quiet", "--bin", "bench"])
            .args(features)
            .current_dir(&dir)
            .env("CARGO_TARGET_DIR", work_dir.join("build"))
            .env_remove("RUSTFLAGS")
            .output()
            .map_err(|e| format!("cargo: {e}"))
    };
    let mut output = build(&[])?;
    let mut panics = false;
    // The link-time proof of panic freedom (runtime/panic-never) failed: measure anyway,
    // with a spinning panic handler, and say so in the table.
    if !output.status.success() && String::from_utf8_lossy(&output.stderr).contains(PANIC_SYMBOL) {
        panics = true;
        output = build(&["--features", "reachable-panics"])?;
    }
    if !output.status.success() {
        return Err(format!("building the bench for {name} failed:\n{}", String::from_utf8_lossy(&output.stderr)));
    }
    let elf = work_dir.join("build/thumbv6m-none-eabi/release/bench");
    let lines = run_qemu(&elf, scan)?;
    let mut measured = parse(&name, &lines)?;
    measured.panics = panics;
    Ok(measured)
}

/// The undefined symbol a reachable panic leaves in a release build of the template.
const PANIC_SYMBOL: &str = "tinylidar_panic_is_reachable";

/// Runs the bench ELF under QEMU with UART0 on stdin/stdout, sends the scan, returns the lines.
fn run_qemu(elf: &Path, scan: &tinylidar_scans::Scan) -> Result<Vec<String>, String> {
    let mut child = Command::new("qemu-system-arm")
        .args(["-M", "mps2-an385", "-icount", "shift=0", "-nographic", "-monitor", "none"])
        .args(["-chardev", "stdio,id=uart0,signal=off", "-serial", "chardev:uart0", "-kernel"])
        .arg(elf)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .spawn()
        .map_err(|e| format!("qemu-system-arm: {e} (Debian/Ubuntu: apt-get install qemu-system-arm)"))?;
    let beams = u16::try_from(scan.ranges.len()).map_err(|_| "too many beams".to_string())?;
    let mut message = Vec::with_capacity(14 + 4 * scan.ranges.len());
    message.extend_from_slice(&beams.to_le_bytes());
    for value in [scan.angle_min, scan.angle_increment, scan.range_min].iter().chain(&scan.ranges) {
        message.extend_from_slice(&value.to_le_bytes());
    }
    let mut stdin = child.stdin.take().ok_or("no stdin")?;
    stdin.write_all(&message).map_err(|e| format!("sending the scan: {e}"))?;
    let stdout = child.stdout.take().ok_or("no stdout")?;
    let mut lines = Vec::new();
    for line in BufReader::new(stdout).lines() {
        let line = line.map_err(|e| format!("reading the board: {e}"))?;
        let done = line == "done";
        lines.push(line);
        if done {
            break;
        }
    }
    let _ = child.kill();
    let _ = child.wait();
    if let Some(error) = lines.iter().find(|l| l.starts_with("error")) {
        return Err(format!("{}: the board said `{error}`", elf.display()));
    }
    Ok(lines)
}

fn parse(name: &str, lines: &[String]) -> Result<Measured, String> {
    let field = |key: &str| -> Option<Vec<&str>> { lines.iter().find_map(|l| l.strip_prefix(key).filter(|r| r.starts_with(' ')).map(|r| r.split_whitespace().collect())) };
    let number = |text: &str| text.parse::<f64>().map_err(|_| format!("{name}: `{text}` is not a number in {lines:?}"));
    let calibration = field("calibration").ok_or_else(|| format!("{name}: no calibration line in {lines:?}"))?;
    let [instructions_a, ticks_a, instructions_b, ticks_b] = calibration.as_slice() else { return Err(format!("{name}: bad calibration {calibration:?}")) };
    let instructions_per_tick = (number(instructions_b)? - number(instructions_a)?) / (number(ticks_b)? - number(ticks_a)?);
    let model = field("model").ok_or_else(|| format!("{name}: no model line"))?;
    let [_, precision, macs] = model.as_slice() else { return Err(format!("{name}: bad model line {model:?}")) };
    let empty = number(field("empty").and_then(|f| f.first().copied()).ok_or("no empty line")?)?;
    let instructions = |key: &str| -> Result<Option<f64>, String> {
        field(key).and_then(|f| f.first().copied()).map(|t| number(t).map(|t| (t - empty) * instructions_per_tick)).transpose()
    };
    Ok(Measured {
        name: name.to_string(),
        precision: precision.to_string(),
        macs: number(macs)? as u64,
        instructions_per_tick,
        predict_quantized: instructions("predict_quantized")?,
        predict: instructions("predict")?.ok_or_else(|| format!("{name}: no predict line"))?,
        panics: false,
    })
}

fn millions(instructions: f64) -> String {
    format!("{:.2} M", instructions / 1e6)
}

fn rp2040_ms(instructions: f64) -> f64 {
    instructions * RP2040_CPI / RP2040_HZ * 1e3
}

fn print_table(results: &[Measured], modules: &[PathBuf]) {
    println!("ARMv6-M executed instructions per inference, qemu-system-arm -M mps2-an385 -icount shift=0 (thumbv6m-none-eabi, opt-level 3, fat LTO)");
    for (result, path) in results.iter().zip(modules) {
        println!("  {}: {} ({} instructions per SysTick tick, calibrated)", result.name, path.display(), result.instructions_per_tick);
    }
    println!();
    println!("| module | precision | MACs | predict_quantized | per MAC | predict (float in/out) | per MAC | RP2040 @133 MHz, CPI {RP2040_CPI} |");
    println!("|---|---|---|---|---|---|---|---|");
    for r in results {
        let timed = r.predict_quantized.unwrap_or(r.predict);
        let per_mac = |i: f64| format!("{:.2}", i / r.macs as f64);
        let (quantized, quantized_per_mac) = match r.predict_quantized {
            Some(i) => (millions(i), per_mac(i)),
            None => ("-".into(), "-".into()),
        };
        println!(
            "| {}{} | {} | {} | {} | {} | {} | {} | {:.1} ms |",
            r.name,
            if r.panics { " (panic path reachable!)" } else { "" },
            r.precision,
            r.macs,
            quantized,
            quantized_per_mac,
            millions(r.predict),
            per_mac(r.predict),
            rp2040_ms(timed)
        );
        if r.name.starts_with("tinylidarnet_l") && r.predict_quantized.is_some() {
            println!(
                "| TFLM + CMSIS-NN (-O3), L int8, issue 11 | int8 | {} | {} | {:.2} | - | - | {:.1} ms (paper, measured on a Pico: {PAPER_PICO_L_MS} ms) |",
                r.macs,
                millions(TFLM_CMSIS_NN_L_INSTRUCTIONS),
                TFLM_CMSIS_NN_L_INSTRUCTIONS / r.macs as f64,
                rp2040_ms(TFLM_CMSIS_NN_L_INSTRUCTIONS)
            );
        }
    }
    println!();
    if results.iter().any(|r| r.panics) {
        println!("(panic path reachable!): the release build of that module does not link with the panic-freedom proof; measured with --features reachable-panics.");
    }
    println!("RP2040 column: instructions x {RP2040_CPI} cycles / 133 MHz, of predict_quantized for int8 and predict for fp32 (fp32 on the M0+ is soft-float).");
}
