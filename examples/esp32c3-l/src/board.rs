//! What is particular to the ESP32-C3 board: which pins carry which signal, and the CPU's cycle
//! counter. Everything else (src/main.rs, src/actuators.rs, src/panic.rs) is the same file in
//! targets/esp32s3, the ESP32-S3 build of this firmware.
//!
//! Pins, as on the ESP32-C3-DevKitM-1 (any ESP32-C3 board with these GPIOs free will do):
//!
//! | signal | GPIO | connect to |
//! |---|---|---|
//! | UART0 TX | GPIO21 | car computer's RX (on the DevKitM-1: its USB-UART bridge, the board's USB port) |
//! | UART0 RX | GPIO20 | car computer's TX (ditto) |
//! | steering | GPIO4 | servo signal |
//! | throttle | GPIO5 | ESC signal |
//!
//! UART0 on GPIO21/GPIO20 is the port the ROM bootloader prints its start-up messages on (at
//! 115 200 baud, before this firmware switches it to its own rate): the car computer's frame
//! decoder drops them as malformed bytes.

use esp_hal::gpio::AnyPin;
use esp_hal::peripherals::{Peripherals, LEDC, TIMG0, UART0};

/// The peripherals and pins the firmware uses, out of esp-hal's `Peripherals`.
pub struct Board {
    /// The UART to the car computer.
    pub uart: UART0<'static>,
    /// Its transmit and receive pins.
    pub uart_tx: AnyPin<'static>,
    pub uart_rx: AnyPin<'static>,
    /// The LED PWM controller that makes the servo and ESC pulses.
    pub ledc: LEDC<'static>,
    /// The steering servo's and the ESC's signal pins.
    pub steering: AnyPin<'static>,
    pub throttle: AnyPin<'static>,
    /// Timer group 0, for its watchdog.
    pub timg0: TIMG0<'static>,
}

impl Board {
    /// Takes this board's pins and peripherals.
    pub fn new(p: Peripherals) -> Self {
        Board {
            uart: p.UART0,
            uart_tx: p.GPIO21.into(),
            uart_rx: p.GPIO20.into(),
            ledc: p.LEDC,
            steering: p.GPIO4.into(),
            throttle: p.GPIO5.into(),
            timg0: p.TIMG0,
        }
    }
}

/// Starts the CPU's cycle counter: the ESP32-C3 has no standard RISC-V `mcycle`, but a
/// performance counter of its own (TRM, "Performance Counter"): CSR `mpcer` (0x7E0) selects the
/// event, bit 0 = clock cycles; `mpcmr` (0x7E1) bit 0 enables counting (bit 1 clear: wrap
/// around rather than saturate). The count is in `mpccr` (0x7E2).
pub fn start_cycle_counter() {
    // SAFETY: writes the core's own performance-counter CSRs, which nothing else in the firmware
    // or esp-hal configures; no memory is touched.
    unsafe { core::arch::asm!("csrwi 0x7E0, 1", "csrwi 0x7E1, 1", options(nomem, nostack)) }
}

/// CPU cycles since [`start_cycle_counter`], modulo 2^32.
#[inline]
pub fn cycle_count() -> u32 {
    let cycles: u32;
    // SAFETY: reads a CSR, no memory is touched.
    unsafe { core::arch::asm!("csrr {0}, 0x7E2", out(reg) cycles, options(nomem, nostack)) }
    cycles
}
