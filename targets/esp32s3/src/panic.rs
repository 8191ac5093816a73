//! The panic handler: reset the chip.
//!
//! After a reset the LEDC pins are inputs until the firmware has started again, so the servo and
//! the ESC see no pulses (an ESC without pulses stops the motor): the same safe state as the
//! fail-safe's neutral command, reached without trusting the state that panicked.
//!
//! Unlike the Pico's firmware, this image cannot prove at link time that no panic is reachable
//! (a handler calling an undefined symbol, so that the link fails if a panic survives the
//! optimiser): esp-hal 1.2 keeps panic paths of its own that no optimiser can remove, such as
//! the check in `esp_hal::init` that it runs only once, the trap and exception handlers (which
//! report a CPU exception by panicking) and its GPIO interrupt dispatch (measured with that
//! handler: about 30 calls into `core::panicking`, all in esp-hal, esp-rom-sys and `core`'s
//! formatting). The paths that run per frame outside esp-hal, the firmware core and the
//! generated model, are proven panic-free by the tinylidar repository's
//! tests/firmware_no_panic.rs for the ESP32-C3's instruction set (riscv32imc, with this crate's
//! profile) and the Cortex-M0+'s; not for the ESP32-S3's Xtensa, which upstream Rust cannot build.

#[panic_handler]
fn panic(_: &core::panic::PanicInfo) -> ! {
    esp_hal::system::software_reset()
}
