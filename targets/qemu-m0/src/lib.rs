//! The board layer for QEMU's `mps2-an385` machine, shared by the firmware (`src/main.rs`) and the
//! bench (`src/bin/bench.rs`): UART0 as an embedded-io byte stream, SysTick as the clock, and a
//! panic handler that makes any reachable panic a link error in release builds.
//!
//! The machine is an FPGA image with a Cortex-M3; this crate is built for `thumbv6m-none-eabi`, so
//! what runs is the Cortex-M0 / M0+ (RP2040) instruction stream. Under `-icount shift=0` QEMU
//! executes one instruction per virtual nanosecond, and SysTick, clocked by the 25 MHz core clock,
//! advances once per 40 ns: one tick = 40 instructions (the bench measures this).
#![no_std]

pub mod clock;
pub mod config;
pub mod uart;

// The panic handler: a release build links only if no panic path is reachable.
use tinylidar_panic_never as _;

/// The generated model (`tinylidar-compile MODEL --target qemu-m0` writes it here).
#[path = "model/model.rs"]
pub mod model;

pub use clock::SysTickClock;
pub use uart::Uart0;

/// The core (and APB) clock of the AN385 image, as QEMU models it (`SYSCLK_FRQ` in hw/arm/mps2.c).
pub const CORE_CLOCK_HZ: u32 = 25_000_000;
