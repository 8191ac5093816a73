//! The `qemu-m0` target end to end: the firmware core and a generated model built for
//! thumbv6m-none-eabi (the RP2040's instruction set), run by `qemu-system-arm -M mps2-an385
//! -icount shift=0` with UART0 on a pipe, driven by the `tinylidar-compile hil` code path.
//! The checks, shared with tests/qemu_rv32.rs, are described in tests/qemu/mod.rs: S int8 on all 400
//! recorded scans against the compiler's int8 reference, broken frames dropped and counted, the
//! fail-safe on the board's SysTick clock; L int8 against the host build of the same module within
//! a time budget. Beside those, the template's `kernels` binary checks the runtime's Thumb-1
//! assembly kernels against their portable twins on the core itself (the host tests only run the
//! twins).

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

/// How long the `kernels` binary may take under QEMU (it needs about a second).
const KERNELS_TIMEOUT: Duration = Duration::from_secs(60);
/// Its checks: 11 row lengths, each `dot_block` for 8 and 4 lanes, `dot_blocks` for 1 to 4 blocks
/// and `dot_blocks_relu` for 1 to 4 blocks (targets/qemu-m0/src/bin/kernels.rs).
const KERNEL_CHECKS: &str = "110";

#[test]
fn the_runtimes_thumb1_kernels_match_their_portable_twins_under_qemu() {
    let output = qemu::run_template_bin(&QEMU_M0, "kernels", KERNELS_TIMEOUT);
    assert_eq!(output.last().map(String::as_str), Some("done"), "the kernels binary finished: {output:?}");
    let mismatches: Vec<&String> = output.iter().filter(|l| l.starts_with("mismatch")).collect();
    assert!(mismatches.is_empty(), "assembly and twin differ: {mismatches:?}");
    let summary = output.iter().find_map(|l| l.strip_prefix("kernels ")).expect("a summary line");
    assert_eq!(summary, format!("{KERNEL_CHECKS} 0"), "checks made and mismatches");
}
