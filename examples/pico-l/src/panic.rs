//! The panic handler, and the build-time proof that the firmware has no panic path.
//!
//! In a release build (no debug assertions) the handler calls a function that exists nowhere,
//! [`tinylidar_pico_panic_is_reachable`]. The release profile links with fat LTO and
//! `--gc-sections`, so the handler, and the undefined symbol with it, is only in the image if
//! some code that can panic survived the optimiser: a bounds check, an `unwrap`, an overflow
//! assertion, in the board code, the HAL, the runtime or the generated model. Then the link
//! fails with "undefined symbol: tinylidar_pico_panic_is_reachable" (README.md, "No panics",
//! says how to find the function that panics).
//!
//! Debug builds keep overflow checks and unoptimised code, where panic paths do survive: there
//! the handler stops the core at a breakpoint (a debugger shows where), then halts.

#[cfg(not(debug_assertions))]
#[panic_handler]
fn panic(_: &core::panic::PanicInfo) -> ! {
    extern "Rust" {
        /// Defined nowhere on purpose: see the module documentation.
        fn tinylidar_pico_panic_is_reachable() -> !;
    }
    // SAFETY: never runs; the firmware links only if this call is unreachable.
    unsafe { tinylidar_pico_panic_is_reachable() }
}

#[cfg(debug_assertions)]
#[panic_handler]
fn panic(_: &core::panic::PanicInfo) -> ! {
    loop {
        cortex_m::asm::bkpt();
    }
}
