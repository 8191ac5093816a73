//! Flash footprint and worst-case stack bound of the generated int8 TinyLidarNet L module on the
//! Raspberry Pi Pico's target, `thumbv6m-none-eabi` (RP2040, Cortex-M0+), measured on firmware
//! that really links it.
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
//! Flash is measured from the linked ELF: every allocated section with contents (`.text`,
//! `.rodata`, `.ARM.exidx`, the `.data` image), parsed in Rust (no llvm tools needed).
//!
//! The stack bound is the maximum, over every call chain from the entry point, of the sum of
//! the frames: frame sizes come from LLVM's `.stack_sizes` section (`-Z emit-stack-sizes`); the
//! call graph from decoding the linked code (BL, and B leaving the function as a tail call),
//! with the mapping symbols (`$t` code / `$d` literal pools) telling code from data, so the
//! decoding is exact. Functions LLVM gives no size for (compiler-builtins: precompiled in the
//! sysroot without the flag, and kept out of LTO; `core` is recompiled by fat LTO and has
//! sizes) are bounded by their code: the sum of every SP decrement (`push`, `sub sp, #imm`) in
//! the function, which is at least the frame since that code has a fixed frame (a
//! frame-pointer epilogue `mov sp, rN` right before its `pop` only frees stack); a function
//! without LLVM's size that sets SP from a register any other way fails the test instead. The
//! same prologue bound is checked to be >= LLVM's size on every function that has both (it is
//! equal on all of them today). Indirect calls or branches, recursion, or a call target that
//! is not a function start fail the test: the bound would not be sound. Interrupts are not
//! included (a Cortex-M0+ exception pushes 32 B more, plus its handler's own stack), nor is
//! the panic handler of a real firmware (here `loop {}`).
//!
//! `-Z emit-stack-sizes` is unstable: the inner build sets `RUSTC_BOOTSTRAP=1` for itself only,
//! so the stack bound is measured on the very code the stable toolchain links (the flag adds a
//! non-allocated section and changes no code). Without the section the test fails.
//!
//! Needs the target (`rustup target add thumbv6m-none-eabi`, which .ci/run installs). Print the
//! table with `cargo test --test footprint -- --nocapture`.

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::Path;
use std::process::Command;

use tinylidar::models::tinylidarnet_l_int8 as model;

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
/// Code (`.text` + `.ARM.exidx`) of each firmware, by opt-level. Measured (rustc 1.95, fat LTO):
/// int8 5356 B ("s"), 5626 B ("z"), 9066 B (3); int8_q15 some 20-40 B more; f32 8060 / 8320 /
/// 11856 B (soft-float from compiler-builtins: about 2.1 KB more). The limits leave 35-60 %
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
/// Measured: `predict_quantized` 528 B ("s"), 520 B ("z"), 712 B (3); `predict` 572 / 540 /
/// 780 B. The inlined layers' frame (the 64 B row buffer, `dot_i8`'s 32 i32 lanes, spills)
/// dominates, then memcpy or the soft-float chain. 1 KiB leaves at least 30 % margin and is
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
        "tinylidarnet_l_int8 on thumbv6m-none-eabi ({}; panic=abort, codegen-units=1, fat LTO)\n\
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
            let data = std::fs::read(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
            let elf = Elf::parse(&data).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
            let label = format!("{firmware} opt-level {opt_level}");
            let mut fail = |message: String| failures.push(format!("{label}: {message}"));

            // Flash and RAM.
            let section = |name: &str| {
                elf.sections
                    .iter()
                    .find(|s| s.name == name)
                    .map_or(0, |s| s.size as usize)
            };
            let flash: usize = elf
                .sections
                .iter()
                .filter(|s| s.flags & SHF_ALLOC != 0 && s.kind != SHT_NOBITS)
                .map(|s| s.size as usize)
                .sum();
            let ram: usize = elf
                .sections
                .iter()
                .filter(|s| s.flags & SHF_ALLOC != 0 && s.flags & SHF_WRITE != 0)
                .map(|s| s.size as usize)
                .sum();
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
                    elf.sections.iter().map(|s| &s.name).collect::<Vec<_>>()
                ));
            }
            let code = text + exidx;
            let functions = elf.functions();
            let runtime_lib: usize = functions
                .values()
                .filter(|f| is_runtime_library(&f.name))
                .map(|f| f.size as usize)
                .sum();
            let ratio = flash as f64 / (model::WEIGHT_BYTES + code) as f64;

            // The stack bound.
            let analysis = match StackAnalysis::new(&elf, &functions) {
                Ok(analysis) => analysis,
                Err(e) => panic!("{label}: {e}"),
            };
            let mut bounds = Vec::new();
            for root in [wrapper, "entry"] {
                match analysis.bound(root) {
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
            let weight_statics: usize = elf
                .rodata_symbols()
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
                    // Only the precompiled sysroot may lack LLVM's size: the firmware and the
                    // generated module are compiled with -Z emit-stack-sizes.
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
    is_runtime_library(name) || name.starts_with("core::")
}

fn write_firmware_crate(crate_dir: &Path) {
    let src = crate_dir.join("src");
    std::fs::create_dir_all(src.join("bin")).expect("temp dir");
    let mut manifest = String::from(
        "[package]\nname = \"footprint-fw\"\nversion = \"0.0.0\"\nedition = \"2021\"\npublish = false\n\n\
         [lib]\npath = \"src/lib.rs\"\n\n",
    );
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
    let module = Path::new(env!("CARGO_MANIFEST_DIR")).join("models/generated/modules/tinylidarnet_l_int8.rs");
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

// ---------------------------------------------------------------------------------------------
// ELF32 little-endian reader: section headers and the symbol table, all this test needs.

const SHT_SYMTAB: u32 = 2;
const SHT_NOBITS: u32 = 8;
const SHF_WRITE: u32 = 1;
const SHF_ALLOC: u32 = 2;
const STT_FUNC: u8 = 2;

struct Section {
    name: String,
    kind: u32,
    flags: u32,
    addr: u32,
    offset: u32,
    size: u32,
    link: u32,
}

struct Symbol {
    name: String,
    value: u32,
    size: u32,
    kind: u8,
    section: u16,
}

struct Function {
    address: u32,
    size: u32,
    name: String,
}

struct Elf<'a> {
    data: &'a [u8],
    sections: Vec<Section>,
    symbols: Vec<Symbol>,
}

fn u16_at(data: &[u8], at: usize) -> Result<u16, String> {
    data.get(at..at + 2)
        .map(|b| u16::from_le_bytes([b[0], b[1]]))
        .ok_or_else(|| format!("ELF truncated at {at}"))
}

fn u32_at(data: &[u8], at: usize) -> Result<u32, String> {
    data.get(at..at + 4)
        .map(|b| u32::from_le_bytes([b[0], b[1], b[2], b[3]]))
        .ok_or_else(|| format!("ELF truncated at {at}"))
}

fn c_str(data: &[u8], at: usize) -> String {
    let bytes = data.get(at..).unwrap_or(&[]);
    let end = bytes.iter().position(|&b| b == 0).unwrap_or(bytes.len());
    String::from_utf8_lossy(&bytes[..end]).into_owned()
}

impl<'a> Elf<'a> {
    fn parse(data: &'a [u8]) -> Result<Self, String> {
        if data.get(..6) != Some(&[0x7f, b'E', b'L', b'F', 1, 1]) {
            return Err("not a 32-bit little-endian ELF".into());
        }
        if u16_at(data, 18)? != 40 {
            return Err("not an ARM ELF".into());
        }
        let (shoff, shentsize, shnum, shstrndx) = (
            u32_at(data, 32)? as usize,
            u16_at(data, 46)? as usize,
            u16_at(data, 48)? as usize,
            u16_at(data, 50)? as usize,
        );
        let mut sections = Vec::new();
        let mut names = Vec::new();
        for i in 0..shnum {
            let at = shoff + i * shentsize;
            names.push(u32_at(data, at)? as usize);
            sections.push(Section {
                name: String::new(),
                kind: u32_at(data, at + 4)?,
                flags: u32_at(data, at + 8)?,
                addr: u32_at(data, at + 12)?,
                offset: u32_at(data, at + 16)?,
                size: u32_at(data, at + 20)?,
                link: u32_at(data, at + 24)?,
            });
        }
        let strings = sections.get(shstrndx).ok_or("no section name table")?.offset as usize;
        for (section, name) in sections.iter_mut().zip(names) {
            section.name = c_str(data, strings + name);
        }
        let mut symbols = Vec::new();
        if let Some(symtab) = sections.iter().find(|s| s.kind == SHT_SYMTAB) {
            let strtab = sections
                .get(symtab.link as usize)
                .ok_or("no symbol string table")?
                .offset as usize;
            for i in 0..symtab.size as usize / 16 {
                let at = symtab.offset as usize + i * 16;
                symbols.push(Symbol {
                    name: c_str(data, strtab + u32_at(data, at)? as usize),
                    value: u32_at(data, at + 4)?,
                    size: u32_at(data, at + 8)?,
                    kind: data[at + 12] & 0xf,
                    section: u16_at(data, at + 14)?,
                });
            }
        }
        if symbols.is_empty() {
            return Err("no symbol table (stripped?)".into());
        }
        Ok(Elf {
            data,
            sections,
            symbols,
        })
    }

    fn section_index(&self, name: &str) -> Option<usize> {
        self.sections.iter().position(|s| s.name == name)
    }

    /// Functions in `.text` by start address (the Thumb bit cleared); aliases merged.
    fn functions(&self) -> BTreeMap<u32, Function> {
        let text = self.section_index(".text").map(|i| i as u16);
        let mut functions: BTreeMap<u32, Function> = BTreeMap::new();
        for symbol in self
            .symbols
            .iter()
            .filter(|s| s.kind == STT_FUNC && Some(s.section) == text)
        {
            let address = symbol.value & !1;
            let name = demangle(&symbol.name);
            let entry = functions.entry(address).or_insert(Function {
                address,
                size: symbol.size,
                name: name.clone(),
            });
            entry.size = entry.size.max(symbol.size);
            if !entry.name.contains(&name) {
                entry.name = format!("{} = {name}", entry.name);
            }
        }
        functions
    }

    /// `$t` / `$d` mapping symbols in `.text`: (address, is code), sorted.
    fn mapping_symbols(&self) -> Vec<(u32, bool)> {
        let text = self.section_index(".text").map(|i| i as u16);
        let mut map: Vec<(u32, bool)> = self
            .symbols
            .iter()
            .filter(|s| Some(s.section) == text)
            .filter_map(|s| {
                let kind = s.name.split('.').next()?;
                match kind {
                    "$t" => Some((s.value, true)),
                    "$d" => Some((s.value, false)),
                    _ => None,
                }
            })
            .collect();
        map.sort();
        map
    }

    /// (demangled name, size) of every data symbol in `.rodata`.
    fn rodata_symbols(&self) -> Vec<(String, usize)> {
        let rodata = self.section_index(".rodata").map(|i| i as u16);
        self.symbols
            .iter()
            .filter(|s| Some(s.section) == rodata && s.size > 0)
            .map(|s| (demangle(&s.name), s.size as usize))
            .collect()
    }

    /// The bytes at a virtual address of an allocated section with contents.
    fn bytes_at(&self, address: u32, len: u32) -> Option<&[u8]> {
        let section = self.sections.iter().find(|s| {
            s.flags & SHF_ALLOC != 0 && s.kind != SHT_NOBITS && s.addr <= address && address + len <= s.addr + s.size
        })?;
        let start = (section.offset + address - section.addr) as usize;
        self.data.get(start..start + len as usize)
    }

    /// LLVM's frame sizes: `.stack_sizes` is (u32 function address, ULEB128 bytes) pairs.
    fn stack_sizes(&self) -> Option<BTreeMap<u32, usize>> {
        let section = self.sections.iter().find(|s| s.name == ".stack_sizes")?;
        let bytes = self
            .data
            .get(section.offset as usize..(section.offset + section.size) as usize)?;
        let mut sizes = BTreeMap::new();
        let mut at = 0;
        while at + 4 <= bytes.len() {
            let address = u32::from_le_bytes([bytes[at], bytes[at + 1], bytes[at + 2], bytes[at + 3]]) & !1;
            at += 4;
            let (mut value, mut shift) = (0usize, 0);
            loop {
                let byte = *bytes.get(at)?;
                at += 1;
                value |= ((byte & 0x7f) as usize) << shift;
                shift += 7;
                if byte & 0x80 == 0 {
                    break;
                }
            }
            // Entries of functions the linker discarded keep address 0.
            if address != 0 {
                sizes.insert(address, value);
            }
        }
        Some(sizes)
    }
}

// ---------------------------------------------------------------------------------------------
// ARMv6-M (Thumb) decoding of what matters for the stack: calls, branches leaving a function,
// indirect control flow and stack-pointer updates.

#[derive(Default)]
struct Decoded {
    /// (call site, target) of every BL, and of every B whose target is outside the function
    /// (a tail call: counted as a call, which can only make the bound larger).
    calls: Vec<(u32, u32)>,
    /// Indirect calls and branches (BLX Rm, BX Rm other than LR, MOV/ADD PC).
    indirect: Vec<(u32, String)>,
    /// Bytes of every push and `sub sp, #imm` in the function.
    sp_decrements: usize,
    /// Instructions that set SP from a register (frame-pointer epilogues, large frames).
    sp_register_writes: Vec<u32>,
    /// BLs whose target is inside the function itself.
    far_branches: usize,
    /// Epilogues restoring SP from the frame pointer.
    sp_restores: usize,
}

fn sign_extend(value: u32, bits: u32) -> i32 {
    ((value << (32 - bits)) as i32) >> (32 - bits)
}

fn decode_function(elf: &Elf, map: &[(u32, bool)], function: &Function) -> Result<Decoded, String> {
    let (start, end) = (function.address, function.address + function.size);
    let code = elf
        .bytes_at(start, function.size)
        .ok_or_else(|| format!("{}: code not in the image", function.name))?;
    let halfword = |at: u32| u16::from_le_bytes([code[(at - start) as usize], code[(at - start) as usize + 1]]);
    let is_code = |at: u32| -> Result<bool, String> {
        let i = map.partition_point(|&(address, _)| address <= at);
        match i.checked_sub(1) {
            Some(i) => Ok(map[i].1),
            None => Err(format!(
                "{}: no $t/$d mapping symbol before {at:#x}: cannot tell code from data",
                function.name
            )),
        }
    };
    let mut decoded = Decoded::default();
    let mut at = start;
    while at + 2 <= end {
        if !is_code(at)? {
            at += 2;
            continue;
        }
        let h = halfword(at);
        if matches!(h >> 11, 0b11101..=0b11111) {
            // 32-bit instruction: on ARMv6-M BL, or MSR/MRS/barriers/UDF.W.
            if at + 4 > end {
                return Err(format!("{}: 32-bit instruction cut at {at:#x}", function.name));
            }
            let h2 = halfword(at + 2);
            if h & 0xf800 == 0xf000 && h2 & 0xd000 == 0xd000 {
                let s = ((h >> 10) & 1) as u32;
                let (j1, j2) = (((h2 >> 13) & 1) as u32, ((h2 >> 11) & 1) as u32);
                let (i1, i2) = (1 ^ j1 ^ s, 1 ^ j2 ^ s);
                let offset =
                    (s << 24) | (i1 << 23) | (i2 << 22) | (((h & 0x3ff) as u32) << 12) | (((h2 & 0x7ff) as u32) << 1);
                let target = at.wrapping_add(4).wrapping_add(sign_extend(offset, 25) as u32);
                if target >= start && target < end {
                    // LLVM's far branch inside a large Thumb-1 function (tBfar), not a call.
                    decoded.far_branches += 1;
                } else {
                    decoded.calls.push((at, target));
                }
            } else if h & 0xfff0 == 0xf380 && h2 & 0xd000 == 0x8000 {
                // MSR: could switch or set a stack pointer.
                decoded.sp_register_writes.push(at);
            }
            at += 4;
            continue;
        }
        let rm = ((h >> 3) & 0xf) as u32;
        let rdn = ((((h >> 7) & 1) << 3) | (h & 7)) as u32;
        if h & 0xff87 == 0x4780 {
            decoded.indirect.push((at, format!("blx r{rm}")));
        } else if h & 0xff87 == 0x4700 && rm != 14 {
            decoded.indirect.push((at, format!("bx r{rm}")));
        } else if h & 0xff00 == 0x4600 || h & 0xff00 == 0x4400 {
            // MOV / ADD (register), high registers allowed.
            let op = if h & 0xff00 == 0x4600 { "mov" } else { "add" };
            let next = (at + 4 <= end && is_code(at + 2)?).then(|| halfword(at + 2));
            if rdn == 15 {
                decoded.indirect.push((at, format!("{op} pc, r{rm}")));
            } else if rdn == 13 && op == "mov" && next.is_some_and(|n| n & 0xfe00 == 0xbc00) {
                // `mov sp, rN; pop {..}`: Thumb1FrameLowering's epilogue restoring SP from the
                // frame pointer before the pop, which only frees stack.
                decoded.sp_restores += 1;
            } else if rdn == 13 {
                decoded.sp_register_writes.push(at);
            }
        } else if h & 0xfe00 == 0xb400 {
            decoded.sp_decrements += 4 * ((h & 0xff).count_ones() as usize + ((h >> 8) & 1) as usize);
        } else if h & 0xff80 == 0xb080 {
            decoded.sp_decrements += 4 * (h & 0x7f) as usize;
        } else if (h & 0xf000 == 0xd000 && (h >> 8) & 0xf < 0xe) || h & 0xf800 == 0xe000 {
            // B<cond> (T1) or B (T2): a target outside the function is a tail call.
            let target = if h & 0xf800 == 0xe000 {
                at.wrapping_add(4)
                    .wrapping_add(sign_extend(((h & 0x7ff) as u32) << 1, 12) as u32)
            } else {
                at.wrapping_add(4)
                    .wrapping_add(sign_extend(((h & 0xff) as u32) << 1, 9) as u32)
            };
            if target < start || target >= end {
                decoded.calls.push((at, target));
            }
        }
        at += 2;
    }
    Ok(decoded)
}

// ---------------------------------------------------------------------------------------------
// The stack bound over the call graph.

struct Frame {
    /// From `.stack_sizes`.
    llvm: Option<usize>,
    /// Sum of the SP decrements in the code, if SP is never set from a register.
    prologue: Option<usize>,
    callees: Vec<u32>,
}

struct StackBound {
    bytes: usize,
    /// (function, its frame) from the root down the deepest chain.
    chain: Vec<(String, usize)>,
}

struct StackAnalysis<'a> {
    functions: &'a BTreeMap<u32, Function>,
    /// Every function reachable from `entry`.
    frames: BTreeMap<u32, Frame>,
    notes: Vec<(u32, String)>,
}

impl<'a> StackAnalysis<'a> {
    /// Decodes every function reachable from `entry`; fails on what would make a bound unsound.
    fn new(elf: &Elf, functions: &'a BTreeMap<u32, Function>) -> Result<Self, String> {
        let llvm = elf.stack_sizes().ok_or(
            "the ELF has no .stack_sizes section: -Z emit-stack-sizes did not apply, so there is no stack bound",
        )?;
        let map = elf.mapping_symbols();
        if map.is_empty() {
            return Err("no $t/$d mapping symbols in .text: cannot tell code from literal pools".into());
        }
        let entry = functions
            .values()
            .find(|f| f.name == "entry")
            .ok_or("no `entry` function")?
            .address;
        let mut frames = BTreeMap::new();
        let mut notes = Vec::new();
        let mut work = vec![entry];
        while let Some(address) = work.pop() {
            if frames.contains_key(&address) {
                continue;
            }
            let function = &functions[&address];
            let decoded = decode_function(elf, &map, function)?;
            if let Some((at, what)) = decoded.indirect.first() {
                return Err(format!(
                    "indirect control flow `{what}` at {at:#x} in {}: the call graph is not known",
                    function.name
                ));
            }
            let mut callees = Vec::new();
            for &(at, target) in &decoded.calls {
                if !functions.contains_key(&target) {
                    return Err(format!(
                        "{} calls {target:#x} at {at:#x}, which is not a function start",
                        function.name
                    ));
                }
                if !callees.contains(&target) {
                    callees.push(target);
                    work.push(target);
                }
            }
            let prologue = decoded.sp_register_writes.is_empty().then_some(decoded.sp_decrements);
            let llvm = llvm.get(&address).copied();
            if llvm.is_none() && prologue.is_none() {
                return Err(format!(
                    "{} has no LLVM stack size and sets SP from a register at {:#x?}: its frame is not known",
                    function.name, decoded.sp_register_writes
                ));
            }
            if !decoded.sp_register_writes.is_empty() {
                notes.push((
                    address,
                    format!("{} sets SP from a register; its LLVM frame size is used", function.name),
                ));
            }
            if decoded.far_branches > 0 {
                notes.push((
                    address,
                    format!(
                        "{}: {} BL far branches inside the function (not calls)",
                        function.name, decoded.far_branches
                    ),
                ));
            }
            if decoded.sp_restores > 0 {
                notes.push((
                    address,
                    format!(
                        "{}: {} frame-pointer epilogues `mov sp, rN; pop`",
                        function.name, decoded.sp_restores
                    ),
                ));
            }
            frames.insert(
                address,
                Frame {
                    llvm,
                    prologue,
                    callees,
                },
            );
        }
        Ok(StackAnalysis {
            functions,
            frames,
            notes,
        })
    }

    fn frame(&self, address: u32) -> usize {
        let frame = &self.frames[&address];
        frame.llvm.or(frame.prologue).expect("checked in new")
    }

    /// Worst-case stack from the function called `root`: max over chains of the sum of frames.
    fn bound(&self, root: &str) -> Result<StackBound, String> {
        let root = self
            .functions
            .values()
            .find(|f| f.name == root)
            .ok_or_else(|| format!("no function {root}"))?
            .address;
        if !self.frames.contains_key(&root) {
            return Err("not reachable from entry".into());
        }
        let mut memo: BTreeMap<u32, (usize, Option<u32>)> = BTreeMap::new();
        let mut active = Vec::new();
        self.deepest(root, &mut memo, &mut active)?;
        let mut chain = Vec::new();
        let mut at = Some(root);
        while let Some(address) = at {
            chain.push((self.functions[&address].name.clone(), self.frame(address)));
            at = memo[&address].1;
        }
        Ok(StackBound {
            bytes: memo[&root].0,
            chain,
        })
    }

    fn deepest(
        &self,
        address: u32,
        memo: &mut BTreeMap<u32, (usize, Option<u32>)>,
        active: &mut Vec<u32>,
    ) -> Result<usize, String> {
        if let Some(&(bytes, _)) = memo.get(&address) {
            return Ok(bytes);
        }
        if let Some(i) = active.iter().position(|&a| a == address) {
            let cycle: Vec<&str> = active[i..].iter().map(|a| self.functions[a].name.as_str()).collect();
            return Err(format!(
                "recursion: {} -> {}",
                cycle.join(" -> "),
                self.functions[&address].name
            ));
        }
        active.push(address);
        let mut best = (0, None);
        for &callee in &self.frames[&address].callees {
            let bytes = self.deepest(callee, memo, active)?;
            if bytes > best.0 || best.1.is_none() {
                best = (bytes, Some(callee));
            }
        }
        active.pop();
        let total = self.frame(address) + best.0;
        memo.insert(address, (total, best.1));
        Ok(total)
    }
}

// ---------------------------------------------------------------------------------------------
// Rust v0 symbol demangling (enough for readable names in the report; anything it does not
// understand is printed mangled).

fn demangle(symbol: &str) -> String {
    let base = symbol.split(".llvm.").next().unwrap_or(symbol);
    let Some(rest) = base.strip_prefix("_R") else {
        return symbol.to_string();
    };
    let mut parser = V0 {
        s: rest.as_bytes(),
        i: 0,
        depth: 0,
    };
    let mut out = String::new();
    match parser.path(&mut out) {
        Some(()) => out,
        None => symbol.to_string(),
    }
}

struct V0<'a> {
    s: &'a [u8],
    i: usize,
    depth: u32,
}

impl V0<'_> {
    fn peek(&self) -> Option<u8> {
        self.s.get(self.i).copied()
    }

    fn next(&mut self) -> Option<u8> {
        let c = self.peek()?;
        self.i += 1;
        Some(c)
    }

    fn eat(&mut self, c: u8) -> bool {
        let yes = self.peek() == Some(c);
        if yes {
            self.i += 1;
        }
        yes
    }

    fn base62(&mut self) -> Option<usize> {
        if self.eat(b'_') {
            return Some(0);
        }
        let mut value = 0usize;
        loop {
            let c = self.next()?;
            let digit = match c {
                b'0'..=b'9' => c - b'0',
                b'a'..=b'z' => c - b'a' + 10,
                b'A'..=b'Z' => c - b'A' + 36,
                b'_' => return value.checked_add(1),
                _ => return None,
            };
            value = value.checked_mul(62)?.checked_add(digit as usize)?;
        }
    }

    fn disambiguator(&mut self) -> Option<()> {
        if self.eat(b's') {
            self.base62()?;
        }
        Some(())
    }

    fn ident(&mut self, out: &mut String) -> Option<()> {
        self.disambiguator()?;
        let punycode = self.eat(b'u');
        let start = self.i;
        while self.peek()?.is_ascii_digit() {
            self.i += 1;
        }
        let len: usize = std::str::from_utf8(&self.s[start..self.i]).ok()?.parse().ok()?;
        self.eat(b'_');
        let ident = self.s.get(self.i..self.i + len)?;
        self.i += len;
        if punycode {
            out.push_str("punycode{");
        }
        out.push_str(std::str::from_utf8(ident).ok()?);
        if punycode {
            out.push('}');
        }
        Some(())
    }

    fn backref(&mut self, out: &mut String, what: fn(&mut Self, &mut String) -> Option<()>) -> Option<()> {
        let target = self.base62()?;
        if self.depth > 64 || target >= self.i {
            return None;
        }
        let saved = self.i;
        self.i = target;
        self.depth += 1;
        let result = what(self, out);
        self.depth -= 1;
        self.i = saved;
        result
    }

    fn path(&mut self, out: &mut String) -> Option<()> {
        match self.next()? {
            b'C' => self.ident(out),
            b'N' => {
                let namespace = self.next()?;
                self.path(out)?;
                let mut name = String::new();
                self.ident(&mut name)?;
                out.push_str("::");
                match namespace {
                    b'C' => write!(
                        out,
                        "{{closure{}}}",
                        if name.is_empty() {
                            String::new()
                        } else {
                            format!(":{name}")
                        }
                    )
                    .ok()?,
                    b'S' => write!(
                        out,
                        "{{shim{}}}",
                        if name.is_empty() {
                            String::new()
                        } else {
                            format!(":{name}")
                        }
                    )
                    .ok()?,
                    _ => out.push_str(&name),
                }
                Some(())
            }
            b'M' => {
                self.disambiguator()?;
                self.path(&mut String::new())?;
                out.push('<');
                self.ty(out)?;
                out.push('>');
                Some(())
            }
            b'X' => {
                self.disambiguator()?;
                self.path(&mut String::new())?;
                out.push('<');
                self.ty(out)?;
                out.push_str(" as ");
                self.path(out)?;
                out.push('>');
                Some(())
            }
            b'Y' => {
                out.push('<');
                self.ty(out)?;
                out.push_str(" as ");
                self.path(out)?;
                out.push('>');
                Some(())
            }
            b'I' => {
                self.path(out)?;
                out.push('<');
                let mut first = true;
                while !self.eat(b'E') {
                    if !first {
                        out.push_str(", ");
                    }
                    first = false;
                    self.generic_arg(out)?;
                }
                out.push('>');
                Some(())
            }
            b'B' => self.backref(out, Self::path),
            _ => None,
        }
    }

    fn generic_arg(&mut self, out: &mut String) -> Option<()> {
        if self.eat(b'L') {
            self.base62()?;
            out.push_str("'_");
            Some(())
        } else if self.eat(b'K') {
            self.constant(out)
        } else {
            self.ty(out)
        }
    }

    fn constant(&mut self, out: &mut String) -> Option<()> {
        if self.eat(b'B') {
            return self.backref(out, Self::constant);
        }
        if self.eat(b'p') {
            out.push('_');
            return Some(());
        }
        self.next()?; // the constant's type
        let negative = self.eat(b'n');
        let start = self.i;
        while self.peek()? != b'_' {
            self.i += 1;
        }
        let hex = std::str::from_utf8(&self.s[start..self.i]).ok()?;
        self.i += 1;
        let value = if hex.is_empty() {
            0
        } else {
            u128::from_str_radix(hex, 16).ok()?
        };
        write!(out, "{}{value}", if negative { "-" } else { "" }).ok()
    }

    fn ty(&mut self, out: &mut String) -> Option<()> {
        let basic = match self.peek()? {
            b'a' => "i8",
            b'b' => "bool",
            b'c' => "char",
            b'd' => "f64",
            b'e' => "str",
            b'f' => "f32",
            b'h' => "u8",
            b'i' => "isize",
            b'j' => "usize",
            b'l' => "i32",
            b'm' => "u32",
            b'n' => "i128",
            b'o' => "u128",
            b's' => "i16",
            b't' => "u16",
            b'u' => "()",
            b'v' => "...",
            b'x' => "i64",
            b'y' => "u64",
            b'z' => "!",
            b'p' => "_",
            _ => "",
        };
        if !basic.is_empty() {
            self.i += 1;
            out.push_str(basic);
            return Some(());
        }
        match self.peek()? {
            b'A' | b'S' => {
                let array = self.next()? == b'A';
                out.push('[');
                self.ty(out)?;
                if array {
                    out.push_str("; ");
                    self.constant(out)?;
                }
                out.push(']');
                Some(())
            }
            b'T' => {
                self.i += 1;
                out.push('(');
                let mut first = true;
                while !self.eat(b'E') {
                    if !first {
                        out.push_str(", ");
                    }
                    first = false;
                    self.ty(out)?;
                }
                out.push(')');
                Some(())
            }
            b'R' | b'Q' => {
                let mutable = self.next()? == b'Q';
                if self.eat(b'L') {
                    self.base62()?;
                }
                out.push_str(if mutable { "&mut " } else { "&" });
                self.ty(out)
            }
            b'P' | b'O' => {
                let mutable = self.next()? == b'O';
                out.push_str(if mutable { "*mut " } else { "*const " });
                self.ty(out)
            }
            b'F' => {
                self.i += 1;
                if self.eat(b'G') {
                    self.base62()?;
                }
                let unsafe_fn = self.eat(b'U');
                if self.eat(b'K') && !self.eat(b'C') {
                    self.ident(&mut String::new())?;
                }
                out.push_str(if unsafe_fn { "unsafe fn(" } else { "fn(" });
                let mut first = true;
                while !self.eat(b'E') {
                    if !first {
                        out.push_str(", ");
                    }
                    first = false;
                    self.ty(out)?;
                }
                out.push_str(") -> ");
                self.ty(out)
            }
            b'D' => {
                self.i += 1;
                if self.eat(b'G') {
                    self.base62()?;
                }
                out.push_str("dyn ");
                let mut first = true;
                while !self.eat(b'E') {
                    if !first {
                        out.push_str(" + ");
                    }
                    first = false;
                    self.path(out)?;
                    while self.eat(b'p') {
                        self.ident(&mut String::new())?;
                        self.ty(&mut String::new())?;
                    }
                }
                if self.eat(b'L') {
                    self.base62()?;
                }
                Some(())
            }
            b'B' => {
                self.i += 1;
                self.backref(out, Self::ty)
            }
            _ => self.path(out),
        }
    }
}
