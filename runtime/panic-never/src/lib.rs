//! The panic handler of the tinylidar firmware templates, and the build-time proof that a firmware
//! has no panic path.
//!
//! In a release build the handler calls `tinylidar_panic_is_reachable`, a function that exists
//! nowhere. The templates link with fat LTO, one codegen unit and `--gc-sections`, so the handler,
//! and the undefined symbol with it, is only in the image if some code that can panic survived the
//! optimiser: a bounds check, an `unwrap`, an overflow assertion, in the board code, the HAL, the
//! runtime or the generated model. Then the link fails with an undefined reference to
//! `tinylidar_panic_is_reachable`, and the linker's "referenced by" lines name the caller. A green
//! release build therefore means no panic is left.
//!
//! Debug builds keep overflow checks and unoptimised code, where panic paths do survive, and so do
//! builds with the feature `reachable-panics` (for measuring or hunting such code): there the handler
//! stops the core (ARM: at a breakpoint, which a debugger shows; without one the core faults and
//! stays there) and spins.
//!
//! A crate with nothing but a `#[panic_handler]` is linked only if something names it, so a firmware
//! says `use tinylidar_panic_never as _;`.
#![no_std]

use core::panic::PanicInfo;

#[cfg(not(any(debug_assertions, feature = "reachable-panics")))]
#[panic_handler]
fn panic(_info: &PanicInfo) -> ! {
    extern "C" {
        /// Deliberately undefined: see the crate docs.
        fn tinylidar_panic_is_reachable() -> !;
    }
    // SAFETY: never runs: a build in which this call survives does not link.
    unsafe { tinylidar_panic_is_reachable() }
}

#[cfg(any(debug_assertions, feature = "reachable-panics"))]
#[panic_handler]
fn panic(_info: &PanicInfo) -> ! {
    #[cfg(target_arch = "arm")]
    // SAFETY: a breakpoint instruction; it touches no memory or registers.
    unsafe {
        core::arch::asm!("bkpt", options(nomem, nostack));
    }
    loop {
        core::hint::spin_loop();
    }
}
