//! The `pico` target (`targets/pico/`, Raspberry Pi Pico firmware), built as a user builds it.
//!
//! - The template builds as it is in the repository (`cargo build --release`, its committed
//!   default model `tests/data/models/tiny_cnn.onnx` in int8), without warnings. The release
//!   build links only if no panic path is left (tinylidar-panic-never).
//! - `examples/pico-l/` is the crate `tinylidar-compile models/tinylidarnet_l.onnx --target pico
//!   --out DIR` writes today from the repository's root (int8, calibrated on the bundled recorded
//!   scans as the CLI does without `--scans`), up to the source tree's absolute path, which the
//!   committed copy spells `../..`; and it builds. Refresh it with `TINYLIDAR_BLESS=1 cargo test
//!   --test pico`.
//! - The size table: the template with each committed generated module of every bundled model
//!   (`models/*.onnx`; int8 and fp32) in place of its default model, built in release: flash,
//!   static RAM (`.data` + `.bss` + `.uninit`), the RAM left for the stack, and the worst-case
//!   stack bound from `main` (the `tinylidar-footprint` tool; the build adds `-Z
//!   emit-stack-sizes`, allowed by `RUSTC_BOOTSTRAP=1`, which adds a non-allocated section and
//!   changes no code). Each must fit the Pico: flash <= 2 MiB, the stack bound <= the stack reserve that
//!   memory.x asserts at link time, static RAM + that reserve <= 264 KiB (the link checks this
//!   too). Print it with `cargo test --test pico -- --nocapture`.
//!
//! The crates share one target folder of their own (the running `cargo test` holds the
//! workspace's build lock), so the HAL and the runtime compile once; each model is a rebuild of
//! the firmware crate only. They all build a binary `tinylidar-pico` at the same path, so the
//! builds and reads of it are serialised by [`BUILD`], and all from one folder ([`staged`]): built
//! in place, a crate whose files are older than the previous build would get that build's ELF. Needs the `thumbv6m-none-eabi` target and
//! the template's dependencies fetched (`.ci/run` does both).

mod emitted;

use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::Mutex;
use std::time::Instant;

use emitted::files;
use tinylidar_compile::{check, codegen, quantize, Quantization};
use tinylidar_footprint::{Firmware, StackAnalysis};

/// Serialises the builds: they share a target folder and the binary's path in it.
static BUILD: Mutex<()> = Mutex::new(());

/// The Pico's flash (W25Q16JV) and SRAM.
const FLASH_BYTES: u64 = 2 * 1024 * 1024;
const RAM_BYTES: u64 = 264 * 1024;

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

fn build_dir() -> PathBuf {
    Path::new(env!("CARGO_TARGET_TMPDIR")).join("targets-build").join("pico")
}

fn elf() -> PathBuf {
    build_dir().join("thumbv6m-none-eabi/release/tinylidar-pico")
}

/// `cargo build --release` in `dir` (the crate's `.cargo/config.toml` applies only when cargo runs
/// in its folder), or with `stack_sizes`, `cargo rustc --release -- -Z emit-stack-sizes`. The
/// stderr on failure.
fn build_release(dir: &Path, stack_sizes: bool) -> Result<String, String> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let mut command = Command::new(cargo);
    if stack_sizes {
        command.args(["rustc", "--release", "--offline", "--quiet", "--", "-Z", "emit-stack-sizes"]);
    } else {
        command.args(["build", "--release", "--offline", "--quiet"]);
    }
    // On every build, not only the stack-size ones: cargo fingerprints RUSTC_BOOTSTRAP, and
    // switching it rebuilds every dependency (measured: about a minute per switch). Nothing here
    // may use it for nightly features: `assert_builds_clean` checks the sources have no `#![feature`.
    command.env("RUSTC_BOOTSTRAP", "1");
    let output = command
        .current_dir(dir)
        .env("CARGO_TARGET_DIR", build_dir())
        .env_remove("RUSTFLAGS")
        .env_remove("CARGO_ENCODED_RUSTFLAGS")
        .env_remove("CARGO_BUILD_TARGET")
        .output()
        .expect("cargo runs");
    let stderr = String::from_utf8_lossy(&output.stderr).into_owned();
    if output.status.success() {
        Ok(stderr)
    } else {
        Err(stderr)
    }
}

/// Builds `dir` in release and requires a clean build: success, no warnings, on stable Rust
/// (no `#![feature` in its sources; the build runs with RUSTC_BOOTSTRAP, see [`build_release`]).
fn assert_builds_clean(dir: &Path) {
    for (name, bytes) in files(dir) {
        if name.ends_with(".rs") {
            assert!(!String::from_utf8_lossy(&bytes).contains("#![feature"), "{name} uses a nightly feature");
        }
    }
    match build_release(dir, false) {
        Ok(stderr) => assert!(!stderr.contains("warning"), "{} builds without warnings:\n{stderr}", dir.display()),
        Err(stderr) => panic!(
            "{} failed to build (the target is `rustup target add thumbv6m-none-eabi`; an undefined \
             `tinylidar_panic_is_reachable` is a panic path, see targets/pico/README.md):\n{stderr}",
            dir.display()
        ),
    }
    assert!(elf().is_file(), "the ELF {} is there", elf().display());
}

#[test]
fn pico_template_builds_as_committed() {
    let _lock = BUILD.lock().unwrap_or_else(|e| e.into_inner());
    assert_builds_clean(&staged(&root().join("targets/pico"), &size_crate_dir()));
    let fw = Firmware::of_elf(&elf()).unwrap_or_else(|e| panic!("{e}"));
    // The firmware core and the model are linked, not optimised away: the model's weights file
    // is in flash, and the protocol's frame decoder is code.
    let weights = std::fs::metadata(root().join("targets/pico/src/model/model.weights.bin")).expect("weights").len();
    assert!(fw.footprint.section(".rodata") >= weights, "the weights are in .rodata");
    assert!(fw.program.functions.values().any(|f| f.name.contains("__cortex_m_rt_main")), "the firmware's main is linked");
}

#[test]
fn examples_pico_l_is_what_the_compiler_emits_today_and_builds() {
    let model = root().join("models/tinylidarnet_l.onnx");
    let graph = tinylidar_compile::import::import_path(&model).expect("imports");
    let recording = tinylidar_scans::open(root().join("models/data/recorded_scans.mcap"))
        .and_then(|bag| bag.read_scans(None, |_, _| {}))
        .expect("bundled recording");
    let inputs = check::model_inputs(&recording, &graph.metadata).expect("preprocess");
    let calibrate = Quantization::Calibrate { scans: &inputs, choice: quantize::Choice::Best, source: "bundled recorded scans", progress: &mut |_, _| {} };
    let options = codegen::Options::named("model").with_kernels(codegen::Kernels::for_target("pico"));
    let int8 = tinylidar_compile::compile(graph, calibrate, &options).expect("int8");
    let emitted = emitted::emit_relocated("pico", &int8.module, "models/tinylidarnet_l.onnx");
    emitted::assert_example_is("pico-l", &emitted, "models/tinylidarnet_l.onnx", "pico");
    let example = root().join("examples/pico-l");

    let _lock = BUILD.lock().unwrap_or_else(|e| e.into_inner());
    assert_builds_clean(&staged(&example, &size_crate_dir()));
    let fw = Firmware::of_elf(&elf()).unwrap_or_else(|e| panic!("{e}"));
    // The ELF is L's, not an earlier build's left in the shared target folder: its weights are in it.
    let weights = std::fs::metadata(example.join("src/model/model.weights.bin")).expect("weights").len();
    assert!(fw.footprint.section(".rodata") >= weights, "the L weights ({weights} B) are in .rodata");
    assert!(fw.footprint.flash() <= FLASH_BYTES && fw.footprint.ram() <= RAM_BYTES, "fits the Pico");
}

/// The one folder every firmware build of this file runs in (the example, and the template with
/// each committed module): two standalone crates of the same name share an artifact hash in one
/// target folder, and cargo judges freshness by file times, so building a second crate whose files
/// are older than the first one's build would reuse the first one's ELF. In one folder, a changed
/// file is rewritten (a new mtime) and cargo rebuilds.
fn size_crate_dir() -> PathBuf {
    Path::new(env!("CARGO_TARGET_TMPDIR")).join("pico-size")
}

/// Copies the crate `dir` into `stage` ([`stage_files`]).
fn staged(dir: &Path, stage: &Path) -> PathBuf {
    stage_files(files(dir), stage);
    stage.to_path_buf()
}

/// Writes `wanted` (relative path -> bytes) into `stage`, the manifest's path dependencies that
/// leave the crate (`"../../..."`) made absolute; rewrites only the files whose contents differ
/// (unchanged ones keep their mtime, so cargo rebuilds only what changed) and removes the rest.
fn stage_files(wanted: Vec<(String, Vec<u8>)>, stage: &Path) {
    let root_prefix = format!("\"{}/", root().canonicalize().expect("source tree").display());
    let wanted: Vec<(String, Vec<u8>)> = wanted
        .into_iter()
        .map(|(name, bytes)| {
            if name == "Cargo.toml" {
                (name, String::from_utf8(bytes).expect("UTF-8").replace("\"../../", &root_prefix).into_bytes())
            } else {
                (name, bytes)
            }
        })
        .collect();
    if stage.is_dir() {
        for (name, _) in files(stage) {
            if !wanted.iter().any(|(n, _)| *n == name) {
                std::fs::remove_file(stage.join(&name)).expect("remove a stale file");
            }
        }
    }
    for (name, bytes) in &wanted {
        let path = stage.join(name);
        std::fs::create_dir_all(path.parent().expect("parent")).expect("mkdir");
        if std::fs::read(&path).ok().as_ref() != Some(bytes) {
            std::fs::write(&path, bytes).expect("write");
        }
    }
}

/// The stack reserve memory.x asserts at link time (`STACK_RESERVE = <n>K;`), bytes.
fn stack_reserve() -> u64 {
    let memory_x = std::fs::read_to_string(root().join("targets/pico/memory.x")).expect("memory.x");
    let line = memory_x.lines().find(|l| l.starts_with("STACK_RESERVE")).expect("memory.x sets STACK_RESERVE");
    let value = line.split('=').nth(1).expect("STACK_RESERVE = ...").trim().trim_end_matches(';');
    let kib: u64 = value.strip_suffix('K').expect("in K").parse().expect("a number");
    kib * 1024
}

/// The template staged in `dir` ([`staged`]) with `module` (and its weights file, under its own
/// name) as its model.
fn template_with_module(dir: &Path, module: &Path) {
    let mut wanted: Vec<(String, Vec<u8>)> = files(&root().join("targets/pico")).into_iter().filter(|(name, _)| !name.starts_with("src/model/")).collect();
    let weights = module.with_extension("weights.bin");
    wanted.push(("src/model/model.rs".into(), std::fs::read(module).expect("module")));
    wanted.push((format!("src/model/{}", weights.file_name().expect("name").to_string_lossy()), std::fs::read(&weights).expect("weights")));
    stage_files(wanted, dir);
}

#[test]
fn every_bundled_model_fits_the_pico() {
    let reserve = stack_reserve();
    let mut stems: Vec<String> = std::fs::read_dir(root().join("models"))
        .expect("models/")
        .map(|e| e.expect("entry").path())
        .filter(|p| p.extension().is_some_and(|e| e == "onnx"))
        .map(|p| p.file_stem().expect("stem").to_string_lossy().into_owned())
        .collect();
    stems.sort();
    assert!(stems.len() >= 6, "the bundled models: {stems:?}");
    let crate_dir = size_crate_dir();
    let mut table = format!(
        "tinylidar-pico (targets/pico, release: opt-level 3, fat LTO) per bundled model; flash <= {} KiB, RAM {} KiB, stack reserve {} B (memory.x)\n\n\
         {:<22} {:>6} {:>9} {:>9} {:>8} {:>8} {:>8} {:>7}  {}\n",
        FLASH_BYTES / 1024,
        RAM_BYTES / 1024,
        reserve,
        "model",
        "prec",
        "flash B",
        "weights B",
        "RAM B",
        "stack B",
        "free B",
        "build s",
        "stack chain (deepest frames)"
    );
    let mut failures = Vec::new();
    let mut built = 0;
    let _lock = BUILD.lock().unwrap_or_else(|e| e.into_inner());
    for stem in &stems {
        // int8 in the Cortex-M0 shape: what `--target pico` builds.
        for (suffix, precision) in [("_int8_m0", "int8"), ("", "fp32")] {
            let module = root().join("models/generated/modules").join(format!("{stem}{suffix}.rs"));
            if !module.is_file() {
                failures.push(format!("{stem} {precision}: no committed module {}", module.display()));
                continue;
            }
            template_with_module(&crate_dir, &module);
            let started = Instant::now();
            if let Err(stderr) = build_release(&crate_dir, true) {
                failures.push(format!("{stem} {precision}: the firmware does not build:\n{stderr}"));
                continue;
            }
            let seconds = started.elapsed().as_secs_f64();
            built += 1;
            let fw = Firmware::of_elf(&elf()).unwrap_or_else(|e| panic!("{stem} {precision}: {e}"));
            let (flash, ram) = (fw.footprint.flash(), fw.footprint.ram());
            let weights = std::fs::metadata(module.with_extension("weights.bin")).expect("weights").len();
            let bound = StackAnalysis::new(&fw.program, "main").and_then(|analysis| analysis.bound(&fw.program, "main"));
            let (stack, chain) = match &bound {
                Ok(bound) => (
                    bound.bytes as u64,
                    bound.chain.iter().take(4).map(|(name, frame)| format!("{frame} {}", short(name))).collect::<Vec<_>>().join(" > "),
                ),
                Err(e) => {
                    failures.push(format!("{stem} {precision}: no stack bound: {e}"));
                    (u64::MAX, String::from("-"))
                }
            };
            let free = RAM_BYTES.saturating_sub(ram);
            writeln!(table, "{stem:<22} {precision:>6} {flash:>9} {weights:>9} {ram:>8} {stack:>8} {free:>8} {seconds:>7.1}  {chain}").unwrap();
            if flash > FLASH_BYTES {
                failures.push(format!("{stem} {precision}: flash {flash} B > {FLASH_BYTES} B"));
            }
            if ram + reserve > RAM_BYTES {
                failures.push(format!("{stem} {precision}: static RAM {ram} B + stack reserve {reserve} B > {RAM_BYTES} B"));
            }
            if stack > reserve {
                failures.push(format!("{stem} {precision}: stack bound {stack} B > the reserve {reserve} B"));
            }
            // The model's weights are in the image (the build measured the real model).
            if fw.footprint.section(".rodata") < weights {
                failures.push(format!("{stem} {precision}: .rodata {} B < the weights file {weights} B", fw.footprint.section(".rodata")));
            }
        }
    }
    writeln!(table, "\nRAM = .data + .bss + .uninit (the firmware core's buffers and the model's scratch are statics); free = RAM left for the stack; stack = worst case from main (interrupts not included)").unwrap();
    println!("{table}");
    assert!(failures.is_empty(), "{}\n\n{table}", failures.join("\n"));
    assert_eq!(built, 2 * stems.len());
}

/// A function name without its path and hash, for the table.
fn short(name: &str) -> &str {
    let name = name.rsplit_once("::h").filter(|(_, hash)| hash.len() == 16).map_or(name, |(n, _)| n);
    name.rsplit("::").next().unwrap_or(name)
}
