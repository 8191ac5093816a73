//! The panic handler. Release builds prove that no panic is reachable: the handler calls a function
//! that exists nowhere, so if any panic path (a failed bounds check, an overflow, an `unwrap`)
//! survives optimisation, linking fails with an undefined reference to
//! `tinylidar_panic_is_reachable`, and the error's "referenced by" line names the caller. With fat
//! LTO and one codegen unit (Cargo.toml) every path the optimiser cannot rule out stays, so a green
//! release build means none is left.
//!
//! Debug builds keep the checks (no optimiser to remove them) and spin instead, as do builds with
//! the feature `reachable-panics`: for measuring a module whose panic paths are known to survive
//! (the bench retries with it and says so), never for the firmware that is shipped.

use core::panic::PanicInfo;

#[cfg(not(any(debug_assertions, feature = "reachable-panics")))]
#[panic_handler]
fn panic(_info: &PanicInfo) -> ! {
    extern "C" {
        /// Deliberately undefined: see the module docs.
        fn tinylidar_panic_is_reachable() -> !;
    }
    // SAFETY: never runs: a build in which this call survives does not link.
    unsafe { tinylidar_panic_is_reachable() }
}

#[cfg(any(debug_assertions, feature = "reachable-panics"))]
#[panic_handler]
fn panic(_info: &PanicInfo) -> ! {
    loop {
        core::hint::spin_loop();
    }
}
