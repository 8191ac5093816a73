//! The board layer for QEMU's riscv32 `virt` machine, shared by the firmware (`src/main.rs`) and
//! the bench (`src/bin/bench.rs`): the 16550 UART as an embedded-io byte stream, the machine timer
//! (mtime) as the clock, and a panic handler that makes any reachable panic a link error in
//! release builds.
//!
//! `virt` is QEMU's generic RISC-V board; this crate is built for `riscv32imc-unknown-none-elf`, so
//! what runs is the ESP32-C3's instruction stream (RV32IMC: a 32 x 32 multiplier, no FPU, so f32 is
//! soft-float). Under `-icount shift=0` QEMU executes one instruction per virtual nanosecond, and
//! mtime, at 10 MHz, advances once per 100 instructions.
#![no_std]

pub mod clock;
pub mod config;
pub mod uart;

// The panic handler: a release build links only if no panic path is reachable.
use tinylidar_panic_never as _;

/// The generated model (`tinylidar-compile MODEL --target qemu-rv32` writes it here).
#[path = "model/model.rs"]
pub mod model;

pub use clock::MtimeClock;
pub use uart::Uart;
