//! The `qemu-rv32` target end to end: the firmware core and a generated model built for
//! riscv32imc-unknown-none-elf (the ESP32-C3's instruction set), run by `qemu-system-riscv32 -M virt
//! -icount shift=0` with the 16550 UART on a pipe, driven by the `tinylidar-compile hil` code path.
//! The checks, shared with tests/qemu_m0.rs, are described in tests/qemu/mod.rs: S int8 on all 400
//! recorded scans against the compiler's int8 reference, broken frames dropped and counted, the
//! fail-safe on the board's mtime clock; L int8 against the host build of the same module within a
//! time budget.

mod qemu;

use std::time::Duration;

use qemu::Board;

const QEMU_RV32: Board = Board {
    target: "qemu-rv32",
    triple: "riscv32imc-unknown-none-elf",
    firmware: "tinylidar-qemu-rv32",
    qemu: "qemu-system-riscv32",
    qemu_package: "qemu-system-misc",
    qemu_args: &["-M", "virt", "-bios", "none", "-icount", "shift=0", "-nographic", "-monitor", "none", "-chardev", "stdio,id=uart0,signal=off", "-serial", "chardev:uart0"],
};

/// About how long the L run streams scans (S covers the whole recording; L adds the biggest model).
const L_BUDGET: Duration = Duration::from_secs(20);

#[test]
fn tinylidarnet_s_int8_under_qemu_rv32_matches_the_host_bit_for_bit_and_drops_broken_frames() {
    qemu::s_int8_matches_the_reference_and_drops_broken_frames(&QEMU_RV32);
}

#[test]
fn tinylidarnet_l_int8_under_qemu_rv32_matches_the_host_module_bit_for_bit() {
    qemu::l_int8_matches_the_host_module(&QEMU_RV32, L_BUDGET, 10);
}
