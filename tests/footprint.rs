//! Flash footprint and worst-case stack bound of the generated int8 TinyLidarNet L module on the
//! Raspberry Pi Pico's target, `thumbv6m-none-eabi` (RP2040, Cortex-M0+), measured on firmware
//! that really links it. The module is the Cortex-M0 shape `--target pico` builds
//! (`tinylidarnet_l_int8_m0`, with tinylidar-runtime's assembly kernel).
//!
//! The test writes a small firmware crate into `CARGO_TARGET_TMPDIR`: a `no_std` library holding
//! the committed generated module (`#[path]`), and three `#![no_main]` binaries, each an `entry`
//! that runs one entry point of the model forever on inputs in RAM (opaque to the optimiser
//! through `black_box`, results written with `write_volatile`):
//!
//! - `int8`: `predict_quantized` only (integer-only firmware);
//! - `int8_q15`: `predict_quantized` then `output_q15` (FPU-free firmware with the tanh table);
//! - `f32`: `predict` (float in and out: soft-float helpers from compiler-builtins).
//!
//! Each entry point sits in an `#[inline(never)]` wrapper (`fw_predict_quantized`, ...) so its
//! stack bound is that of one call. The binaries are linked by rust-lld with a minimal linker
//! script (RP2040 memory map: 2 MiB flash at 0x1000_0000, 264 KiB RAM at 0x2000_0000; no
//! boot2, vector table or runtime, which a real firmware adds around the model), `--gc-sections`,
//! with a typical flash-bound release profile: `panic = "abort"`, `codegen-units = 1`, fat LTO,
//! at opt-level "s", "z" and 3.
//!
//! Flash (every allocated section with contents: `.text`, `.rodata`, `.ARM.exidx`, the `.data`
//! image) and the stack bound are measured from the linked ELF by the `tinylidar-footprint` tool
//! crate (no llvm tools needed; its documentation says how the bound is made sound). Functions
//! LLVM gives no size for (compiler-builtins: precompiled in the sysroot without the flag, and
//! kept out of LTO; `core` is recompiled by fat LTO and has sizes) are bounded by their prologue
//! code; that prologue bound is checked here to be >= LLVM's size on every function that has
//! both (it is equal on all of them today). The panic handler of a real firmware is not included
//! (here `loop {}`).
//!
//! `-Z emit-stack-sizes` is unstable: the inner build sets `RUSTC_BOOTSTRAP=1` for itself only,
//! so the stack bound is measured on the very code the stable toolchain links (the flag adds a
//! non-allocated section and changes no code). Without the section the test fails.
//!
//! Needs the target (`rustup target add thumbv6m-none-eabi`, which .ci/run installs). Print the
//! table with `cargo test --test footprint -- --nocapture`.

use std::fmt::Write as _;
use std::path::Path;
use std::process::Command;

use tinylidar::models::tinylidarnet_l_int8_m0 as model;
use tinylidar_footprint::{Firmware, StackAnalysis};

/// The firmware binaries: name, the wrapper symbol of the entry point, and the source of its
/// `entry`.
const FIRMWARES: &[(&str, &str, &str)] = &[
    (
        "int8",
        "fw_predict_quantized",
        r#"
static INPUT: Ram<[i8; N]> = Ram(UnsafeCell::new([0; N]));
static OUTPUT: Ram<[i8; model::OUTPUT_LEN]> = Ram(UnsafeCell::new([0; model::OUTPUT_LEN]));

#[no_mangle]
#[inline(never)]
pub fn fw_predict_quantized(scan: &[i8; N], scratch: &mut model::Scratch) -> [i8; model::OUTPUT_LEN] {
    model::predict_quantized(scan, scratch)
}

#[no_mangle]
pub extern "C" fn entry() -> ! {
    loop {
        // SAFETY: single-threaded, no interrupts: nothing else touches these statics.
        let (scan, scratch) = unsafe { (&*black_box(INPUT.0.get()), &mut *black_box(SCRATCH.0.get())) };
        let out = fw_predict_quantized(scan, scratch);
        unsafe { core::ptr::write_volatile(OUTPUT.0.get(), out) };
    }
}
"#,
    ),
    (
        "int8_q15",
        "fw_predict_q15",
        r#"
static INPUT: Ram<[i8; N]> = Ram(UnsafeCell::new([0; N]));
static OUTPUT: Ram<[i16; model::OUTPUT_LEN]> = Ram(UnsafeCell::new([0; model::OUTPUT_LEN]));

#[no_mangle]
#[inline(never)]
pub fn fw_predict_q15(scan: &[i8; N], scratch: &mut model::Scratch) -> [i16; model::OUTPUT_LEN] {
    model::output_q15(&model::predict_quantized(scan, scratch))
}

#[no_mangle]
pub extern "C" fn entry() -> ! {
    loop {
        // SAFETY: single-threaded, no interrupts: nothing else touches these statics.
        let (scan, scratch) = unsafe { (&*black_box(INPUT.0.get()), &mut *black_box(SCRATCH.0.get())) };
        let out = fw_predict_q15(scan, scratch);
        unsafe { core::ptr::write_volatile(OUTPUT.0.get(), out) };
    }
}
"#,
    ),
    (
        "f32",
        "fw_predict",
        r#"
static INPUT: Ram<[f32; N]> = Ram(UnsafeCell::new([0.0; N]));
static OUTPUT: Ram<[f32; model::OUTPUT_LEN]> = Ram(UnsafeCell::new([0.0; model::OUTPUT_LEN]));

#[no_mangle]
#[inline(never)]
pub fn fw_predict(scan: &[f32; N], scratch: &mut model::Scratch) -> [f32; model::OUTPUT_LEN] {
    model::predict(scan, scratch)
}

#[no_mangle]
pub extern "C" fn entry() -> ! {
    loop {
        // SAFETY: single-threaded, no interrupts: nothing else touches these statics.
        let (scan, scratch) = unsafe { (&*black_box(INPUT.0.get()), &mut *black_box(SCRATCH.0.get())) };
        let out = fw_predict(scan, scratch);
        unsafe { core::ptr::write_volatile(OUTPUT.0.get(), out) };
    }
}
"#,
    ),
];

/// Cargo profiles of the firmware crate: (profile, its directory under target/<triple>/, opt-level).
const PROFILES: &[(&str, &str, &str)] = &[
    ("release", "release", "s"),
    ("fw-z", "fw-z", "z"),
    ("fw-3", "fw-3", "3"),
];

/// Limits asserted below, with their reasons.
///
/// Code (`.text` + `.ARM.exidx`) of each firmware, by opt-level. Measured (rustc 1.95, fat LTO,
/// the Cortex-M0 shape with its assembly kernels): int8 5514 B ("s"), 6832 B ("z"), 8870 B (3);
/// int8_q15 some 20-40 B more; f32 8336 / 9616 / 11556 B (soft-float from compiler-builtins: about
/// 2.7 KB more). The limits leave 35-60 %
/// margin for codegen and toolchain changes while still catching a blow-up (say, a layer
/// unrolled, or a second copy of the layer loops).
fn code_limit(firmware: &str, opt_level: &str) -> usize {
    match (firmware, opt_level) {
        ("int8" | "int8_q15", "s" | "z") => 8 * 1024,
        ("int8" | "int8_q15", _) => 14 * 1024,
        (_, "s" | "z") => 12 * 1024,
        (_, _) => 19 * 1024,
    }
}

/// Worst-case stack of one call of an entry point (its wrapper and everything below it).
/// Measured: `predict_quantized` 632 B ("s"), 696 B ("z"), 664 B (3); `predict` 676 / 748 /
/// 732 B. The inlined layers' frame (the 64 B row buffer, a row of block sums, spills) dominates,
/// then the assembly kernels' 40-56 B or the soft-float chain. 1 KiB leaves at least 30 % margin and is
/// still tiny next to the RP2040's 264 KiB (the 7.5 KB arena is the caller's `Scratch`, not
/// stack).
const STACK_LIMIT: usize = 1024;

/// Allowed deviation of the read-only data from `WEIGHT_BYTES`, and of flash from the issue's
/// target "weight bytes plus code": 5 %.
const TOLERANCE: f64 = 0.05;

#[test]
fn int8_tinylidarnet_l_flash_footprint_and_stack_bound_on_thumbv6m() {
    let crate_dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("footprint-fw");
    write_firmware_crate(&crate_dir);
    let rustc = std::env::var("RUSTC").unwrap_or_else(|_| "rustc".into());
    let version = Command::new(&rustc)
        .arg("-V")
        .output()
        .map(|o| String::from_utf8_lossy(&o.stdout).trim().to_string());
    let mut table = format!(
        "tinylidarnet_l_int8_m0 on thumbv6m-none-eabi ({}; panic=abort, codegen-units=1, fat LTO)\n\
         WEIGHT_BYTES {} B, ARENA_BYTES {} B, SCRATCH_BYTES {} B\n\n",
        version.unwrap_or_else(|e| format!("rustc -V failed: {e}")),
        model::WEIGHT_BYTES,
        model::ARENA_BYTES,
        model::SCRATCH_BYTES
    );
    writeln!(
        table,
        "{:<9} {:>3} {:>7} {:>8} {:>6} {:>5} {:>8} {:>7} {:>6} {:>8} {:>6}  {:>5}",
        "firmware", "opt", ".text", ".rodata", "exidx", ".data", "flash", "code", "rt-lib", "flash/", "RAM", "stack"
    )
    .unwrap();
    writeln!(
        table,
        "{:<9} {:>3} {:>7} {:>8} {:>6} {:>5} {:>8} {:>7} {:>6} {:>8} {:>6}  {:>5}",
        "", "", "", "", "", "", "", "", "", "(W+code)", "static", "bound"
    )
    .unwrap();
    let mut details = String::new();
    let mut failures = Vec::new();

    for &(profile, dir, opt_level) in PROFILES {
        build_firmware(&crate_dir, profile);
        for &(firmware, wrapper, _) in FIRMWARES {
            let path = crate_dir.join("target/thumbv6m-none-eabi").join(dir).join(firmware);
            let fw = Firmware::of_elf(&path).unwrap_or_else(|e| panic!("{e}"));
            let label = format!("{firmware} opt-level {opt_level}");
            let mut fail = |message: String| failures.push(format!("{label}: {message}"));

            // Flash and RAM.
            let section = |name: &str| fw.footprint.section(name) as usize;
            let flash = fw.footprint.flash() as usize;
            let ram = fw.footprint.ram() as usize;
            let (text, rodata, exidx, data_image) = (
                section(".text"),
                section(".rodata"),
                section(".ARM.exidx"),
                section(".data"),
            );
            let other = flash - text - rodata - exidx - data_image;
            if other != 0 {
                fail(format!(
                    "{other} B of flash in unexpected sections: {:?}",
                    fw.footprint.sections.iter().map(|s| &s.name).collect::<Vec<_>>()
                ));
            }
            let code = text + exidx;
            let functions = &fw.program.functions;
            let runtime_lib: usize = functions
                .values()
                .filter(|f| is_runtime_library(&f.name))
                .map(|f| f.size as usize)
                .sum();
            let ratio = flash as f64 / (model::WEIGHT_BYTES + code) as f64;

            // The stack bound.
            let analysis = match StackAnalysis::new(&fw.program, "entry") {
                Ok(analysis) => analysis,
                Err(e) => panic!("{label}: {e}"),
            };
            let mut bounds = Vec::new();
            for root in [wrapper, "entry"] {
                match analysis.bound(&fw.program, root) {
                    Ok(bound) => bounds.push((root, bound)),
                    Err(e) => fail(format!("stack bound from {root}: {e}")),
                }
            }
            let wrapper_bound = bounds
                .iter()
                .find(|(root, _)| *root == wrapper)
                .map_or(usize::MAX, |(_, b)| b.bytes);
            writeln!(
                table,
                "{firmware:<9} {opt_level:>3} {text:>7} {rodata:>8} {exidx:>6} {data_image:>5} {flash:>8} {code:>7} {runtime_lib:>6} {ratio:>8.4} {ram:>6}  {wrapper_bound:>5}"
            )
            .unwrap();

            writeln!(details, "\n== {label}: {} B flash, {} B static RAM", flash, ram).unwrap();
            writeln!(details, "  functions linked (size B, frame B and where it comes from):").unwrap();
            for f in functions.values() {
                let info = analysis.frames.get(&f.address);
                let frame = match info {
                    Some(frame) => match (frame.llvm, frame.prologue) {
                        (Some(l), Some(p)) if l == p => format!("{l} (LLVM = prologue)"),
                        (Some(l), Some(p)) => format!("{l} (LLVM; prologue bound {p})"),
                        (Some(l), None) => format!("{l} (LLVM; SP moved by register)"),
                        (None, Some(p)) => format!("{p} (prologue bound, no LLVM size)"),
                        (None, None) => "unknown".into(),
                    },
                    None => "not reachable from entry".into(),
                };
                writeln!(
                    details,
                    "    {:#010x} {:>6}  {:<44} {}",
                    f.address, f.size, frame, f.name
                )
                .unwrap();
            }
            let weight_statics: u64 = fw
                .rodata_symbols
                .iter()
                .filter(|(name, _)| name.contains("::model::"))
                .map(|(_, size)| size)
                .sum();
            writeln!(
                details,
                "  .rodata: {rodata} B, of which the module's statics {weight_statics} B (WEIGHT_BYTES {}; tables the optimiser folded into code are not there)",
                model::WEIGHT_BYTES
            )
            .unwrap();
            for (root, bound) in &bounds {
                writeln!(details, "  stack bound from {root}: {} B, deepest chain:", bound.bytes).unwrap();
                for (name, frame) in &bound.chain {
                    writeln!(details, "    {frame:>5} B  {name}").unwrap();
                }
            }
            for (at, message) in &analysis.notes {
                writeln!(details, "  note at {at:#010x}: {message}").unwrap();
            }

            // What is asserted, and why.
            // The weights are linked exactly once: .rodata is WEIGHT_BYTES to within 5 % (no copy
            // of a table, no padding blow-up; and, downwards, the weights really are in the image,
            // so the firmware measures the real model, not one the optimiser could drop).
            let rodata_ratio = rodata as f64 / model::WEIGHT_BYTES as f64;
            if (rodata_ratio - 1.0).abs() > TOLERANCE {
                fail(format!(
                    ".rodata {rodata} B is {rodata_ratio:.4} x WEIGHT_BYTES {}, not within 5 %",
                    model::WEIGHT_BYTES
                ));
            }
            // The issue's target: flash within 5 % of the weight bytes plus code.
            if (ratio - 1.0).abs() > TOLERANCE {
                fail(format!(
                    "flash {flash} B is {ratio:.4} x (WEIGHT_BYTES + code {code} B), not within 5 %"
                ));
            }
            let limit = code_limit(firmware, opt_level);
            if code > limit {
                fail(format!("code {code} B exceeds its limit {limit} B"));
            }
            if wrapper_bound > STACK_LIMIT {
                fail(format!(
                    "stack bound of {wrapper} {wrapper_bound} B exceeds {STACK_LIMIT} B"
                ));
            }
            for (address, frame) in &analysis.frames {
                let name = &functions[address].name;
                match (frame.llvm, frame.prologue) {
                    // The prologue bound is what bounds the functions without LLVM sizes: it must
                    // never be below LLVM's own number where both exist.
                    (Some(l), Some(p)) if p < l => fail(format!("prologue bound {p} B < LLVM's frame {l} B in {name}")),
                    // Only the precompiled sysroot and the runtime's assembly may lack LLVM's
                    // size: the firmware and the generated module are compiled with
                    // -Z emit-stack-sizes.
                    (None, _) if !is_precompiled(name) => fail(format!("no .stack_sizes entry for {name}")),
                    _ => {}
                }
            }
        }
    }
    writeln!(
        table,
        "\nasserted: .rodata and flash/(W+code) within {:.0} % of 1; code <= {} / {} B (int8 s,z / 3), {} / {} B (f32 s,z / 3); \
         stack bound <= {STACK_LIMIT} B; no recursion, no indirect calls",
        TOLERANCE * 100.0,
        code_limit("int8", "s"),
        code_limit("int8", "3"),
        code_limit("f32", "s"),
        code_limit("f32", "3"),
    )
    .unwrap();
    println!("{table}{details}");
    assert!(
        failures.is_empty(),
        "footprint check failed:\n{}\n\n{table}",
        failures.join("\n")
    );
}

/// compiler-builtins (and its `__aeabi_*` / libgcc-named entry points).
fn is_runtime_library(name: &str) -> bool {
    (name.starts_with("__") && !name.starts_with("__rustc::")) || name.starts_with("compiler_builtins::")
}

/// Code that comes precompiled from the sysroot (`core`, compiler-builtins), so without
/// `-Z emit-stack-sizes`. Generic `core` code instantiated in the firmware is compiled with it.
fn is_precompiled(name: &str) -> bool {
    is_runtime_library(name) || name.starts_with("core::") || is_assembly(name)
}

/// tinylidar-runtime's Thumb-1 kernels (`kernels::cortex_m0`): hand-written assembly, which LLVM
/// gives no stack size, so their prologue bound (every SP decrement in them) bounds them.
fn is_assembly(name: &str) -> bool {
    name.starts_with("tinylidar_m0_")
}

fn write_firmware_crate(crate_dir: &Path) {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let src = crate_dir.join("src");
    std::fs::create_dir_all(src.join("bin")).expect("temp dir");
    let mut manifest = String::from(
        "[package]\nname = \"footprint-fw\"\nversion = \"0.0.0\"\nedition = \"2021\"\npublish = false\n\n\
         [lib]\npath = \"src/lib.rs\"\n\n",
    );
    // The Cortex-M0 module calls the runtime's kernels.
    writeln!(manifest, "[dependencies]\ntinylidar-runtime = {{ path = {:?} }}\n", root.join("runtime").display().to_string()).unwrap();
    for &(firmware, _, _) in FIRMWARES {
        writeln!(
            manifest,
            "[[bin]]\nname = \"{firmware}\"\npath = \"src/bin/{firmware}.rs\"\ntest = false\nbench = false\n"
        )
        .unwrap();
    }
    manifest.push_str(
        "[profile.release]\nopt-level = \"s\"\npanic = \"abort\"\ncodegen-units = 1\nlto = \"fat\"\ndebug = false\n\n\
         [profile.fw-z]\ninherits = \"release\"\nopt-level = \"z\"\n\n\
         [profile.fw-3]\ninherits = \"release\"\nopt-level = 3\n\n[workspace]\n",
    );
    std::fs::write(crate_dir.join("Cargo.toml"), manifest).expect("write Cargo.toml");
    let module = root.join("models/generated/modules/tinylidarnet_l_int8_m0.rs");
    std::fs::write(
        src.join("lib.rs"),
        format!(
            "#![no_std]\n#![forbid(unsafe_code)]\n#[path = {:?}]\npub mod model;\n",
            module.display().to_string()
        ),
    )
    .expect("write lib.rs");
    for &(firmware, _, body) in FIRMWARES {
        let source = format!(
            "//! Firmware-like binary around the model: see tests/footprint.rs.\n\
             #![no_std]\n#![no_main]\n\n\
             use core::cell::UnsafeCell;\nuse core::hint::black_box;\nuse footprint_fw::model;\n\n\
             const N: usize = model::INPUT_LEN * model::INPUT_CHANNELS;\n\n\
             /// A RAM static the single thread of this firmware owns.\nstruct Ram<T>(UnsafeCell<T>);\n\
             // SAFETY: one thread, no interrupts.\nunsafe impl<T> Sync for Ram<T> {{}}\n\n\
             static SCRATCH: Ram<model::Scratch> = Ram(UnsafeCell::new(model::Scratch::new()));\n{body}\n\
             #[panic_handler]\nfn panic(_: &core::panic::PanicInfo) -> ! {{\n    loop {{}}\n}}\n"
        );
        std::fs::write(src.join("bin").join(format!("{firmware}.rs")), source).expect("write firmware");
    }
    // The RP2040's memory map; code and read-only data in flash, statics in RAM.
    std::fs::write(
        crate_dir.join("link.x"),
        "MEMORY\n{\n  FLASH : ORIGIN = 0x10000000, LENGTH = 2048K\n  RAM : ORIGIN = 0x20000000, LENGTH = 264K\n}\n\
         ENTRY(entry)\nSECTIONS\n{\n  .text : ALIGN(4) { *(.text .text.*) } > FLASH\n\
         \x20 .rodata : ALIGN(4) { *(.rodata .rodata.*) } > FLASH\n\
         \x20 .data : ALIGN(4) { *(.data .data.*) } > RAM AT > FLASH\n\
         \x20 .bss (NOLOAD) : ALIGN(4) { *(.bss .bss.* COMMON) } > RAM\n\
         \x20 .stack_sizes (INFO) : { KEEP(*(.stack_sizes)) }\n}\n",
    )
    .expect("write link.x");
}

fn build_firmware(crate_dir: &Path, profile: &str) {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let link_script = crate_dir.join("link.x");
    let rustflags = [
        format!("-Clink-arg=-T{}", link_script.display()),
        "-Zemit-stack-sizes".into(),
    ]
    .join("\x1f");
    let output = Command::new(cargo)
        .args([
            "build",
            "--offline",
            "--target",
            "thumbv6m-none-eabi",
            "--bins",
            "--profile",
            profile,
        ])
        .current_dir(crate_dir)
        .env("CARGO_TARGET_DIR", crate_dir.join("target"))
        .env_remove("RUSTFLAGS")
        .env("CARGO_ENCODED_RUSTFLAGS", rustflags)
        // -Z emit-stack-sizes on the stable toolchain, for this build only (see the header).
        .env("RUSTC_BOOTSTRAP", "1")
        .output()
        .expect("cargo runs");
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(
        output.status.success(),
        "thumbv6m firmware build ({profile}) failed (is the target installed? `rustup target add thumbv6m-none-eabi`):\n{stderr}"
    );
    assert!(
        !stderr.contains("warning"),
        "the firmware builds without warnings:\n{stderr}"
    );
}
