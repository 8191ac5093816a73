//! `tinylidar-qemu-bench`: the paper's Pico column on the instruction stream, and the same for the
//! ESP32-C3's. Executed instructions of one inference of a generated module, counted under QEMU
//! with `-icount shift=0`, per inference and per MAC, with a time estimate for the chip and, for
//! the Cortex-M0, TFLM + CMSIS-NN beside it. A benchmark, not a test: it prints a table per
//! architecture.
//!
//! ```text
//! cargo run --bin tinylidar-qemu-bench [-- --arch m0|rv32|all --module PATH.rs ... --scan N]
//! ```
//!
//! - `m0` (default): ARMv6-M (thumbv6m-none-eabi, the RP2040's Cortex-M0+), the `qemu-m0`
//!   template on `qemu-system-arm -M mps2-an385`; SysTick counts, 40 instructions per tick.
//! - `rv32`: RV32IMC (riscv32imc-unknown-none-elf, the ESP32-C3), the `qemu-rv32` template on
//!   `qemu-system-riscv32 -M virt`; `minstret` counts, 1 instruction per tick.
//!
//! Every module (default: the committed TinyLidarNet L, M, S int8 and L fp32 in
//! models/generated/modules/; any generated module works) is emitted as the architecture's crate
//! through the compiler's `--target` emission, its `bench` binary built (release: opt-level 3, fat
//! LTO) and run under QEMU. The board times `predict_quantized` (int8: integers only, on the
//! quantized scan) and `predict` (float in and out) on one recorded scan with its counter, which it
//! calibrates against a loop of exactly two instructions per iteration at two lengths. The boards'
//! sides are targets/qemu-m0/src/bin/bench.rs and targets/qemu-rv32/src/bin/bench.rs; they speak
//! the same lines, so everything here but [`Arch`] is shared.

use std::io::{BufRead, BufReader, Write};
use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode, Stdio};

use clap::Parser;
use tinylidar_compile::codegen::Module;
use tinylidar_compile::emit;

/// An architecture: the template that runs the bench, how QEMU runs it, and the chip the time is
/// estimated for. The per-architecture differences are data here.
struct Arch {
    /// The table's heading.
    title: &'static str,
    /// The template (`targets/<target>/`) and its Rust target triple.
    target: &'static str,
    triple: &'static str,
    /// The QEMU binary, its Debian package, and its arguments before `-kernel ELF` (the machine,
    /// `-icount shift=0`, the UART on stdio).
    qemu: &'static str,
    qemu_package: &'static str,
    qemu_args: &'static [&'static str],
    /// What the board's counter is.
    counter: &'static str,
    /// The chip of the time estimate, its clock, and the cycles per instruction assumed (and why).
    chip: &'static str,
    chip_hz: f64,
    cpi: f64,
    cpi_reason: &'static str,
    /// Measured rows of other runtimes, shown beside L int8.
    baselines: &'static [Baseline],
    /// The committed modules measured when no `--module` is given: the ones this architecture's
    /// `--target` builds, first.
    default_modules: &'static [&'static str],
}

/// Another runtime's instruction count for TinyLidarNet L int8, counted the same way.
struct Baseline {
    what: &'static str,
    instructions: f64,
    /// What was measured on the chip itself, if anything.
    measured: &'static str,
}

const M0: Arch = Arch {
    title: "ARMv6-M executed instructions per inference, qemu-system-arm -M mps2-an385 -icount shift=0 (thumbv6m-none-eabi, opt-level 3, fat LTO)",
    target: "qemu-m0",
    triple: "thumbv6m-none-eabi",
    qemu: "qemu-system-arm",
    qemu_package: "qemu-system-arm",
    qemu_args: &["-M", "mps2-an385", "-icount", "shift=0", "-nographic", "-monitor", "none", "-chardev", "stdio,id=uart0,signal=off", "-serial", "chardev:uart0"],
    counter: "SysTick tick",
    chip: "RP2040",
    chip_hz: 133e6,
    // The Cortex-M0+ runs ALU ops and MULS in 1 cycle, loads, stores and taken branches in 2; the
    // inner loops are about a third loads and branches.
    cpi: 1.3,
    cpi_reason: "Cortex-M0+: ALU ops and MULS 1 cycle, loads, stores and taken branches 2; the inner loops are about a third loads and branches; \
                 code and weights assumed to hit SRAM or the XIP cache (misses cost more)",
    // Issue 11's table (not rerun here); the paper measured 196 ms on a Pico.
    baselines: &[Baseline { what: "TFLM + CMSIS-NN (-O3), L int8, issue 11", instructions: 11.79e6, measured: "paper, measured on a Pico: 196 ms" }],
    default_modules: &["tinylidarnet_l_int8_m0", "tinylidarnet_m_int8_m0", "tinylidarnet_s_int8_m0", "tinylidarnet_l_int8", "tinylidarnet_l"],
};

const RV32: Arch = Arch {
    title: "RV32IMC executed instructions per inference, qemu-system-riscv32 -M virt -icount shift=0 (riscv32imc-unknown-none-elf, opt-level 3, fat LTO)",
    target: "qemu-rv32",
    triple: "riscv32imc-unknown-none-elf",
    qemu: "qemu-system-riscv32",
    qemu_package: "qemu-system-misc",
    qemu_args: &["-M", "virt", "-bios", "none", "-icount", "shift=0", "-nographic", "-monitor", "none", "-chardev", "stdio,id=uart0,signal=off", "-serial", "chardev:uart0"],
    counter: "minstret count",
    chip: "ESP32-C3",
    chip_hz: 160e6,
    // An assumption, not a measurement: the C3's core is in-order, single-issue, with a 1-cycle
    // 32 x 32 multiply; loads that hit SRAM or the flash cache do not stall a dependent ALU op much.
    cpi: 1.0,
    cpi_reason: "ESP32-C3: in-order single-issue RV32IMC core, 1-cycle MUL; assumed ~1 cycle per instruction with code and weights in SRAM or the \
                 flash cache (an assumption, not a measurement: cache misses, taken branches and load-use stalls add cycles)",
    baselines: &[],
    default_modules: &["tinylidarnet_l_int8", "tinylidarnet_m_int8", "tinylidarnet_s_int8", "tinylidarnet_l"],
};

#[derive(clap::ValueEnum, Clone, Copy, Debug, PartialEq)]
enum ArchChoice {
    /// ARMv6-M (RP2040's Cortex-M0+) on qemu-system-arm.
    M0,
    /// RV32IMC (ESP32-C3) on qemu-system-riscv32.
    Rv32,
    /// Both, one table each.
    All,
}

impl ArchChoice {
    fn archs(self) -> &'static [&'static Arch] {
        match self {
            ArchChoice::M0 => &[&M0],
            ArchChoice::Rv32 => &[&RV32],
            ArchChoice::All => &[&M0, &RV32],
        }
    }
}

#[derive(Parser, Debug)]
#[command(name = "tinylidar-qemu-bench", version)]
struct Args {
    /// Which instruction set: the Cortex-M0's, the ESP32-C3's, or both.
    #[arg(long, value_enum, default_value_t = ArchChoice::M0)]
    arch: ArchChoice,
    /// A generated module (`<name>.rs` with its `<name>.weights.bin` beside it); repeatable.
    /// Default: TinyLidarNet L, M, S int8 (for m0 in the Cortex-M0 shape `--target pico` builds,
    /// and L also in the portable shape) and L fp32 from models/generated/modules/.
    #[arg(long = "module", value_name = "PATH.rs")]
    modules: Vec<PathBuf>,
    /// The recording whose scan is fed to the model.
    #[arg(long, default_value = concat!(env!("CARGO_MANIFEST_DIR"), "/models/data/recorded_scans.mcap"))]
    recording: PathBuf,
    /// Which scan of the recording.
    #[arg(long, default_value_t = 0)]
    scan: usize,
    /// Where the crates are emitted and built, one folder per template (kept between runs, so a
    /// rerun builds only the model).
    #[arg(long, default_value = concat!(env!("CARGO_MANIFEST_DIR"), "/target/qemu-bench"))]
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
    let modules_of = |arch: &Arch| -> Vec<PathBuf> {
        if args.modules.is_empty() {
            arch.default_modules.iter().map(|name| root.join("models/generated/modules").join(format!("{name}.rs"))).collect()
        } else {
            args.modules.clone()
        }
    };
    let recording = tinylidar_scans::open(&args.recording)
        .and_then(|bag| bag.read_scans(None, |_, _| {}))
        .map_err(|e| format!("{}: {e}", args.recording.display()))?;
    let scan = recording.scans.get(args.scan).ok_or_else(|| format!("{} has {} scans", args.recording.display(), recording.scans.len()))?;
    for arch in args.arch.archs() {
        let modules = modules_of(arch);
        let mut results = Vec::new();
        for module in &modules {
            eprintln!("{}: building and running {} ...", arch.target, module.display());
            results.push(measure(arch, root, module, scan, &args.work_dir.join(arch.target))?);
        }
        print_table(arch, &results, &modules);
        println!();
    }
    Ok(())
}

/// Emits, builds and runs the bench for one module.
fn measure(arch: &Arch, root: &Path, module_path: &Path, scan: &tinylidar_scans::Scan, work_dir: &Path) -> Result<Measured, String> {
    let name = module_path.file_stem().and_then(|s| s.to_str()).ok_or_else(|| format!("{}: not a module file name", module_path.display()))?.to_string();
    let text = std::fs::read_to_string(module_path).map_err(|e| format!("{}: {e}", module_path.display()))?;
    let weights_path = module_path.with_file_name(format!("{name}.weights.bin"));
    let weights = std::fs::read(&weights_path).map_err(|e| format!("{}: {e}", weights_path.display()))?;
    let file = syn::parse_file(&text).map_err(|e| format!("{}: not Rust: {e}", module_path.display()))?;
    let module = Module { name: name.clone(), file, text, weights };
    let dir = work_dir.join(&name);
    let spec = emit::target::TargetSpec { target: arch.target, source_tree: root, model: module_path };
    emit::target::emit_crate(&spec, &module, &dir).map_err(|e| e.to_string())?;
    // One target folder for all modules: only the model's crate is rebuilt per module. Built from
    // the crate's folder, where its .cargo/config.toml selects the target triple.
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
    let elf = work_dir.join("build").join(arch.triple).join("release/bench");
    let lines = run_qemu(arch, &elf, scan)?;
    let mut measured = parse(&name, &lines)?;
    measured.panics = panics;
    Ok(measured)
}

/// The undefined symbol a reachable panic leaves in a release build of the template.
const PANIC_SYMBOL: &str = "tinylidar_panic_is_reachable";

/// Runs the bench ELF under QEMU with UART0 on stdin/stdout, sends the scan, returns the lines.
fn run_qemu(arch: &Arch, elf: &Path, scan: &tinylidar_scans::Scan) -> Result<Vec<String>, String> {
    let mut child = Command::new(arch.qemu)
        .args(arch.qemu_args)
        .arg("-kernel")
        .arg(elf)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .spawn()
        .map_err(|e| format!("{}: {e} (Debian/Ubuntu: apt-get install {})", arch.qemu, arch.qemu_package))?;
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

fn print_table(arch: &Arch, results: &[Measured], modules: &[PathBuf]) {
    let chip_ms = |instructions: f64| instructions * arch.cpi / arch.chip_hz * 1e3;
    let mhz = arch.chip_hz / 1e6;
    println!("{}", arch.title);
    for (result, path) in results.iter().zip(modules) {
        println!("  {}: {} ({} instructions per {}, calibrated)", result.name, path.display(), result.instructions_per_tick, arch.counter);
    }
    println!();
    println!("| module | precision | MACs | predict_quantized | per MAC | predict (float in/out) | per MAC | {} @{mhz} MHz, CPI {} |", arch.chip, arch.cpi);
    println!("|---|---|---|---|---|---|---|---|");
    let mut baselines_shown = false;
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
            chip_ms(timed)
        );
        if r.name.starts_with("tinylidarnet_l") && r.predict_quantized.is_some() && !baselines_shown {
            baselines_shown = true;
            for baseline in arch.baselines {
                println!(
                    "| {} | int8 | {} | {} | {:.2} | - | - | {:.1} ms ({}) |",
                    baseline.what,
                    r.macs,
                    millions(baseline.instructions),
                    baseline.instructions / r.macs as f64,
                    chip_ms(baseline.instructions),
                    baseline.measured
                );
            }
        }
    }
    println!();
    if results.iter().any(|r| r.panics) {
        println!("(panic path reachable!): the release build of that module does not link with the panic-freedom proof; measured with --features reachable-panics.");
    }
    println!(
        "{} column: instructions x {} cycles / {mhz} MHz, of predict_quantized for int8 and predict for fp32 (fp32 is soft-float on this core). CPI: {}.",
        arch.chip, arch.cpi, arch.cpi_reason
    );
}
