//! What is particular to the ESP32-S3 board: which pins carry which signal, and the CPU's cycle
//! counter. Everything else (src/main.rs, src/actuators.rs, src/panic.rs) is the same file in
//! targets/esp32c3, the ESP32-C3 build of this firmware (which is built and checked in CI).
//!
//! Pins, as on the Seeed Studio XIAO ESP32S3 (its pad names in brackets):
//!
//! | signal | GPIO | connect to |
//! |---|---|---|
//! | UART0 TX | GPIO43 (D6) | car computer's RX (3.3 V logic; a USB-UART adapter) |
//! | UART0 RX | GPIO44 (D7) | car computer's TX |
//! | steering | GPIO1 (D0) | servo signal |
//! | throttle | GPIO2 (D1) | ESC signal |
//!
//! The XIAO's USB-C port is the chip's own USB-Serial-JTAG (flashing, not this link). UART0 is
//! the port the ROM bootloader prints its start-up messages on (at 115 200 baud, before this
//! firmware switches it to its own rate): the car computer's frame decoder drops them as
//! malformed bytes.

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
            uart_tx: p.GPIO43.into(),
            uart_rx: p.GPIO44.into(),
            ledc: p.LEDC,
            steering: p.GPIO1.into(),
            throttle: p.GPIO2.into(),
            timg0: p.TIMG0,
        }
    }
}

/// The Xtensa core's cycle counter (special register CCOUNT) runs from reset: nothing to start.
pub fn start_cycle_counter() {
    // CCOUNT counts every CPU cycle from reset.
}

/// CPU cycles since reset, modulo 2^32.
#[inline]
pub fn cycle_count() -> u32 {
    esp_hal::xtensa_lx::timer::get_cycle_count()
}
