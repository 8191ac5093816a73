//! The `qemu-m0` target end to end: the firmware core and a generated model built for
//! thumbv6m-none-eabi (the RP2040's instruction set), run by `qemu-system-arm -M mps2-an385
//! -icount shift=0` with UART0 on a pipe, driven by the `tinylidar-compile hil` code path.
//! The checks, shared with tests/qemu_rv32.rs, are described in tests/qemu/mod.rs: S int8 on all 400
//! recorded scans against the compiler's int8 reference, broken frames dropped and counted, the
//! fail-safe on the board's SysTick clock; L int8 against the host build of the same module within
//! a time budget.

mod qemu;

use std::time::Duration;

use qemu::Board;

const QEMU_M0: Board = Board {
    target: "qemu-m0",
    triple: "thumbv6m-none-eabi",
    firmware: "tinylidar-qemu-m0",
    qemu: "qemu-system-arm",
    qemu_package: "qemu-system-arm",
    qemu_args: &["-M", "mps2-an385", "-icount", "shift=0", "-nographic", "-monitor", "none", "-chardev", "stdio,id=uart0,signal=off", "-serial", "chardev:uart0"],
};

/// About how long the L run streams scans.
const L_BUDGET: Duration = Duration::from_secs(60);

#[test]
fn tinylidarnet_s_int8_under_qemu_matches_the_host_bit_for_bit_and_drops_broken_frames() {
    qemu::s_int8_matches_the_reference_and_drops_broken_frames(&QEMU_M0);
}

#[test]
fn tinylidarnet_l_int8_under_qemu_matches_the_host_module_bit_for_bit() {
    qemu::l_int8_matches_the_host_module(&QEMU_M0, L_BUDGET, 20);
}
