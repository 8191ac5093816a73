//! The ESP32 targets: `targets/esp32c3/` (RISC-V, built here with upstream stable Rust) and
//! `targets/esp32s3/` (Xtensa: needs Espressif's toolchain, not built here), built and compared as
//! a user gets them.
//!
//! - The ESP32-C3 template builds as it is in the repository (`cargo build --release`, its
//!   committed default model `tests/data/models/tiny_cnn.onnx` in int8), without warnings; the
//!   weights are in flash (`.rodata`, the DROM region), the firmware's state in internal SRAM.
//! - The ESP32-S3 crate is the ESP32-C3 crate but for its board files: `src/main.rs`,
//!   `src/actuators.rs`, `src/panic.rs`, the default model and `.gitignore` are identical, and its
//!   manifest differs only in the chip features and names. So all of the S3 firmware but
//!   `src/board.rs` and the build configuration is compiled here, as the C3's.
//! - `examples/esp32c3-l/` and `examples/esp32s3-l/` are the crates `tinylidar-compile
//!   models/tinylidarnet_l.onnx --target esp32c3|esp32s3 --out DIR` writes today from the
//!   repository's root (int8, calibrated on the bundled recorded scans as the CLI does without
//!   `--scans`), up to the source tree's absolute path, which the committed copies spell `../..`.
//!   The L module is `examples/pico-l`'s, which tests/pico.rs holds against a fresh compile; here
//!   it goes through the real emitter for each chip, without a second calibration;
//!   the C3 one builds, and its sizes are printed. Refresh both with `TINYLIDAR_BLESS=1 cargo test
//!   --test esp32`.
//! - Both templates are emitted for every bundled model (`models/*.onnx`, fp32): the crates hold
//!   the template's files and the model's module.
//! - Snapshots (snapshots/, `cargo insta review`) of what `--target esp32s3` and `--target esp32c3`
//!   write for tiny_cnn: the file list and every file's contents but the model's and Cargo.lock's.
//!
//! The C3 builds share one target folder of their own and run in one staging folder ([`staged`]);
//! they build a binary at the same path, so they are serialised by [`BUILD`]. Needs the `riscv32imc-unknown-none-elf` target and the
//! template's dependencies fetched (`.ci/run` does both).

mod emitted;

use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::Mutex;

use emitted::{emit_relocated, files};
use tinylidar_compile::{codegen, emit};
use tinylidar_footprint::Footprint;

/// Serialises the builds: they share a target folder and the binary's path in it.
static BUILD: Mutex<()> = Mutex::new(());

/// The ESP32-C3's flash (the DevKitM-1's and most modules': 4 MiB) and its data SRAM region as
/// esp-hal's linker script gives it to `.data`, `.bss` and the stack (313 KiB).
const C3_FLASH_BYTES: u64 = 4 * 1024 * 1024;
const C3_DRAM_BYTES: u64 = 313 * 1024;

/// Files the ESP32-S3 crate has of its own; every other file is the ESP32-C3 crate's.
const S3_OWN_FILES: [&str; 5] = ["Cargo.toml", "Cargo.lock", ".cargo/config.toml", "rust-toolchain.toml", "src/board.rs"];
/// ... and README.md, which says what is built where for each chip.
const S3_OWN_DOCS: &str = "README.md";

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

fn build_dir() -> PathBuf {
    Path::new(env!("CARGO_TARGET_TMPDIR")).join("targets-build").join("esp32c3")
}

fn elf() -> PathBuf {
    build_dir().join("riscv32imc-unknown-none-elf/release/tinylidar-esp32c3")
}

/// `cargo build --release --offline` in `dir` (the crate's `.cargo/config.toml` applies only when
/// cargo runs in its folder); the stderr, `Err` on failure.
fn build_release(dir: &Path) -> Result<String, String> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let output = Command::new(cargo)
        .args(["build", "--release", "--offline", "--quiet"])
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

/// Copies the crate at `dir` to the one folder all C3 builds run in, rewriting only the files whose
/// contents differ (and removing files `dir` does not have), its runtime path dependency made
/// absolute. Building every crate from the same folder is what makes cargo rebuild when a file
/// changed: two crates of the same name, each its own workspace, get the same artifact hash in a
/// shared target folder, and cargo judges freshness by the files' times, so building a second
/// crate whose files are older than the first one's build would reuse the first one's ELF.
fn staged(dir: &Path) -> PathBuf {
    let stage = Path::new(env!("CARGO_TARGET_TMPDIR")).join("esp32c3-stage");
    let wanted: Vec<(String, Vec<u8>)> = files(dir)
        .into_iter()
        .map(|(name, bytes)| {
            if name == "Cargo.toml" {
                let runtime = root().join("runtime").canonicalize().expect("runtime");
                let text = String::from_utf8(bytes).expect("UTF-8").replace("\"../../runtime\"", &format!("{:?}", runtime.display().to_string()));
                (name, text.into_bytes())
            } else {
                (name, bytes)
            }
        })
        .collect();
    if stage.is_dir() {
        for (name, _) in files(&stage) {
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
    stage
}

/// Builds `dir` in release and requires a clean build (success, no warnings, no nightly feature),
/// then reads the ELF's sections.
fn assert_builds_clean(dir: &Path) -> Footprint {
    for (name, bytes) in files(dir) {
        if name.ends_with(".rs") {
            assert!(!String::from_utf8_lossy(&bytes).contains("#![feature"), "{name} uses a nightly feature");
        }
    }
    match build_release(&staged(dir)) {
        Ok(stderr) => assert!(!stderr.contains("warning"), "{} builds without warnings:\n{stderr}", dir.display()),
        Err(stderr) => panic!("{} failed to build (the target is `rustup target add riscv32imc-unknown-none-elf`):\n{stderr}", dir.display()),
    }
    Footprint::of_elf(&elf()).unwrap_or_else(|e| panic!("{}: {e}", elf().display()))
}

/// The ELF's sections that matter here: the weights are in `.rodata` (esp-hal's linker script puts
/// it in DROM, flash read through the cache) and not in `.data` (copied to RAM at boot); the
/// firmware's state is `.bss` (internal SRAM). Returns (flash image bytes, static DRAM bytes).
fn check_placement(fw: &Footprint, weights: u64, what: &str) -> (u64, u64) {
    assert!(fw.section(".rodata") >= weights, "{what}: the weights ({weights} B) are in .rodata ({} B)", fw.section(".rodata"));
    assert!(fw.section(".data") < 4096, "{what}: .data ({} B) holds no model data", fw.section(".data"));
    // What the ESP image carries (espflash writes these sections) and the DRAM the firmware's
    // statics take; the linker script gives the rest of DRAM to the stack.
    let flash: u64 = [".flash.appdesc", ".rodata", ".text", ".trap", ".rwtext", ".data"].iter().map(|s| fw.section(s)).sum();
    let dram = fw.section(".data") + fw.section(".bss") + fw.section(".noinit");
    assert!(flash <= C3_FLASH_BYTES && dram <= C3_DRAM_BYTES, "{what}: fits the ESP32-C3 (flash {flash} B, DRAM {dram} B)");
    (flash, dram)
}

#[test]
fn esp32c3_template_builds_as_committed() {
    let _lock = BUILD.lock().unwrap_or_else(|e| e.into_inner());
    let fw = assert_builds_clean(&root().join("targets/esp32c3"));
    let weights = std::fs::metadata(root().join("targets/esp32c3/src/model/model.weights.bin")).expect("weights").len();
    let (flash, dram) = check_placement(&fw, weights, "template");
    // The firmware core and the model are linked, not optimised away: the firmware's state (scan
    // buffers for 1081 beams, the frame decoder) is in .bss.
    assert!(fw.section(".bss") >= 8 * 1081, "the firmware core's buffers are in .bss ({} B)", fw.section(".bss"));
    println!("esp32c3 template (tiny_cnn int8): flash image {flash} B, static DRAM {dram} B");
}

#[test]
fn esp32s3_crate_is_the_esp32c3_crate_but_for_its_board_files() {
    let c3 = files(&root().join("targets/esp32c3"));
    let s3 = files(&root().join("targets/esp32s3"));
    let own = |name: &str| S3_OWN_FILES.contains(&name) || name == S3_OWN_DOCS;
    let shared = |files: &[(String, Vec<u8>)]| files.iter().filter(|(n, _)| !own(n)).cloned().collect::<Vec<_>>();
    let (c3_shared, s3_shared) = (shared(&c3), shared(&s3));
    let names = |files: &[(String, Vec<u8>)]| files.iter().map(|(n, _)| n.clone()).collect::<Vec<_>>();
    assert_eq!(names(&s3_shared), names(&c3_shared), "the same shared files");
    for ((name, c3), (_, s3)) in c3_shared.iter().zip(&s3_shared) {
        assert!(c3 == s3, "targets/esp32s3/{name} differs from targets/esp32c3/{name}: the shared files must be identical (edit both)");
    }
    for name in S3_OWN_FILES.iter().chain([&S3_OWN_DOCS]) {
        assert!(s3.iter().any(|(n, _)| n == name), "targets/esp32s3/{name} exists");
    }
    assert!(names(&s3_shared).contains(&"src/main.rs".to_string()) && names(&s3_shared).contains(&"src/panic.rs".to_string()), "main.rs and panic.rs are shared");

    // The manifests: the same dependencies, profiles and binary, but for the chip's features and
    // the crate's name (and the header comment saying which chip).
    let manifest = |dir: &str| {
        let text = std::fs::read_to_string(root().join(dir).join("Cargo.toml")).expect("manifest");
        let body = text.lines().skip_while(|l| l.starts_with('#')).collect::<Vec<_>>().join("\n");
        body.replace("esp32s3", "CHIP").replace("esp32c3", "CHIP").replace("ESP32-S3", "CHIP").replace("ESP32-C3", "CHIP")
    };
    assert_eq!(manifest("targets/esp32s3"), manifest("targets/esp32c3"), "the manifests differ only in the chip");
    // The S3 board file has the same items as the C3's (its own pins and cycle counter).
    let items = |dir: &str| {
        let text = std::fs::read_to_string(root().join(dir).join("src/board.rs")).expect("board.rs");
        text.lines().filter(|l| l.starts_with("pub ") || l.starts_with("    pub ")).map(str::to_string).collect::<Vec<_>>()
    };
    assert_eq!(items("targets/esp32s3"), items("targets/esp32c3"), "board.rs declares the same items on both chips");
    let toolchain = std::fs::read_to_string(root().join("targets/esp32s3/rust-toolchain.toml")).expect("rust-toolchain.toml");
    assert!(toolchain.contains("channel = \"esp\""), "the S3 builds with the esp toolchain");
}

#[test]
fn examples_esp32_l_are_what_the_compiler_emits_today() {
    let int8 = emitted::l_int8_portable_as_model();
    for target in ["esp32c3", "esp32s3"] {
        let emitted = emit_relocated(target, &int8, "models/tinylidarnet_l.onnx");
        emitted::assert_example_is(&format!("{target}-l"), &emitted, "models/tinylidarnet_l.onnx", "esp32");
    }

    // The C3 one builds and fits; the S3 one is the same firmware (the test above) for a
    // toolchain this machine does not have.
    let _lock = BUILD.lock().unwrap_or_else(|e| e.into_inner());
    let fw = assert_builds_clean(&root().join("examples/esp32c3-l"));
    let (flash, dram) = check_placement(&fw, int8.weights.len() as u64, "examples/esp32c3-l");
    println!(
        "examples/esp32c3-l (TinyLidarNet L int8): flash image {flash} B (.rodata {} B, .text {} B), static DRAM {dram} B (.bss {} B) of {C3_DRAM_BYTES} B",
        fw.section(".rodata"),
        fw.section(".text"),
        fw.section(".bss")
    );
}

#[test]
fn both_esp32_templates_are_emitted_for_every_bundled_model() {
    let mut models: Vec<PathBuf> = std::fs::read_dir(root().join("models"))
        .expect("models/")
        .map(|e| e.expect("entry").path())
        .filter(|p| p.extension().is_some_and(|e| e == "onnx"))
        .collect();
    models.sort();
    assert!(models.len() >= 6, "the bundled models: {models:?}");
    for model in &models {
        let relative = model.strip_prefix(root()).expect("inside").to_string_lossy().into_owned();
        let module = tinylidar_compile::compile_path(model, &codegen::Options::named("model")).unwrap_or_else(|e| panic!("{relative}: {e}")).module;
        for target in ["esp32c3", "esp32s3"] {
            let emitted = emit_relocated(target, &module, &relative);
            // The crate is the template (its manifest relocated as in the repository) with the
            // model's module and weights in src/model/.
            let template: Vec<_> = files(&root().join("targets").join(target)).into_iter().filter(|(n, _)| !n.starts_with("src/model/")).collect();
            let (model_files, crate_files): (Vec<_>, Vec<_>) =
                emitted.into_iter().filter(|(n, _)| n != emit::target::MARKER).partition(|(n, _)| n.starts_with("src/model/"));
            assert!(crate_files == template, "{relative} --target {target}: the crate's files are the template's");
            assert_eq!(
                model_files,
                vec![("src/model/model.rs".to_string(), module.text.clone().into_bytes()), ("src/model/model.weights.bin".to_string(), module.weights.clone())],
                "{relative} --target {target}: src/model/ is the model's module"
            );
        }
    }
}

/// What a snapshot shows of an emitted crate: every file's name and size, and the contents of all
/// but the model (snapshotted elsewhere) and Cargo.lock (what cargo resolved).
fn crate_listing(files: &[(String, Vec<u8>)]) -> String {
    let mut out = String::new();
    for (name, bytes) in files {
        out.push_str(&format!("{name} ({} B)\n", bytes.len()));
    }
    for (name, bytes) in files {
        if name.starts_with("src/model/") || name == "Cargo.lock" {
            continue;
        }
        out.push_str(&format!("\n===== {name}\n{}", String::from_utf8_lossy(bytes)));
    }
    out
}

#[test]
fn emitted_esp32_crates_snapshot() {
    let module = tinylidar_compile::compile_path(&root().join("tests/data/models/tiny_cnn.onnx"), &codegen::Options::named("model")).expect("compiles").module;
    let mut settings = insta::Settings::clone_current();
    settings.set_snapshot_path("../snapshots");
    settings.set_prepend_module_to_snapshot(true);
    for target in ["esp32s3", "esp32c3"] {
        let listing = crate_listing(&emit_relocated(target, &module, "tests/data/models/tiny_cnn.onnx"));
        settings.bind(|| insta::assert_snapshot!(format!("{target}_emitted_crate"), listing));
    }
}
