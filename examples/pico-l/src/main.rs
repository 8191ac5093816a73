//! `tinylidar-pico`: Raspberry Pi Pico firmware that drives an RC car from a tinylidar model.
//!
//! The car computer sends each LiDAR scan over a UART in the framed protocol of
//! `tinylidar_runtime::firmware` (COBS frames with a CRC-32); the firmware runs the scan through
//! the runtime's scan pipeline and the generated model (`src/model/model.rs`), answers with the
//! command, and puts the latest command on the steering servo and the ESC. Without a valid scan
//! for the model's scan timeout, both go to neutral (straight, stopped): the fail-safe.
//!
//! Wiring (Pico pin numbers in brackets):
//!
//! | signal | GPIO | peripheral | connect to |
//! |---|---|---|---|
//! | UART TX | GP0 (1) | UART0 TX | car computer's RX (3.3 V logic; a USB-UART adapter) |
//! | UART RX | GP1 (2) | UART0 RX | car computer's TX |
//! | steering | GP16 (21) | PWM slice 0 A | servo signal |
//! | throttle | GP17 (22) | PWM slice 0 B | ESC signal |
//! | ground | GND (3, 23, ...) | | common ground of the car computer, servo and ESC |
//!
//! UART: [`BAUD_RATE`] (921 600 baud), 8 data bits, no parity, 1 stop bit. A full 1081-beam scan
//! frame is about 2.2 KB, some 24 ms on the wire. PWM: 50 Hz, 1-2 ms pulses (calibration in
//! [`actuators`]). Latency: the RP2040 timer (1 µs ticks) times each inference; the `Stats`
//! message reports it.
//!
//! The firmware answers one frame at a time: while the model runs, the UART's 32-byte receive
//! FIFO is not read, so the car computer should send the next scan after the previous command
//! came back (a frame that overflowed the FIFO fails its CRC and is counted, never acted on).
//! The hardware watchdog resets the chip if the main loop stops ([`WATCHDOG_TIMEOUT_US`]): after
//! a reset the PWM pins are inputs, and the servo and ESC see no pulses.
#![no_std]
#![no_main]

mod actuators;

// The panic handler: a release build links only if no panic path is reachable.
use tinylidar_panic_never as _;

// The generated module's whole API (int8 entry points, metadata constants) stays available to
// whoever edits this firmware; it uses a part of it.
#[allow(dead_code)]
#[path = "model/model.rs"]
mod model;

use core::convert::Infallible;
use core::mem::MaybeUninit;

use embedded_hal::pwm::SetDutyCycle;
use embedded_io::{Read, ReadReady};
use rp2040_hal::clocks::Clock as _;
use rp2040_hal::fugit::{MicrosDurationU32, RateExtU32};
use rp2040_hal::uart::{DataBits, StopBits, UartConfig, UartDevice, UartPeripheral, ValidUartPinout, Writer};
use rp2040_hal::{self as hal, pac};
use tinylidar_runtime::contract::HOKUYO_UST10LX;
use tinylidar_runtime::firmware::{Clock, Firmware};
use tinylidar_runtime::ModelContract;

/// The second-stage bootloader, the first 256 bytes of flash (memory.x): the boot ROM runs it to
/// set up the Pico's W25Q16JV QSPI flash for execute-in-place.
#[link_section = ".boot2"]
#[used]
pub static BOOT2: [u8; 256] = rp2040_boot2::BOOT_LOADER_W25Q080;

/// The Pico's crystal.
const XTAL_FREQ_HZ: u32 = 12_000_000;
/// The system clock `init_clocks_and_plls` sets up (and the PWM divider below assumes).
const SYS_CLOCK_HZ: u32 = 125_000_000;
/// The UART link to the car computer.
const BAUD_RATE: u32 = 921_600;
/// The PWM counts at 1 MHz, so a duty value is a pulse width in microseconds.
const PWM_TICK_HZ: u32 = 1_000_000;
/// System clock cycles per PWM tick: 125.
const PWM_DIVIDER: u8 = {
    let divider = SYS_CLOCK_HZ / PWM_TICK_HZ;
    assert!(SYS_CLOCK_HZ % PWM_TICK_HZ == 0 && divider >= 1 && divider <= 255, "an integer 8-bit divider");
    divider as u8
};
/// How often the servo and ESC pulses are updated from `actuator_command`: once per RC frame.
const CONTROL_PERIOD_US: u64 = actuators::PERIOD_US as u64;
/// The watchdog resets the chip when the main loop has not come round for this long. Longer
/// than the slowest inference of a bundled model (float TinyLidarNet L, soft-float) with
/// margin; the hardware allows at most 8.3 s.
const WATCHDOG_TIMEOUT_US: u32 = 4_000_000;
/// Bytes taken from the UART per read: its receive FIFO's depth.
const RX_CHUNK: usize = 32;

/// The scans the car computer sends: the full Hokuyo UST-10LX scan (the pipeline resamples and
/// decimates it onto the model's beams).
const SENSOR_BEAMS: usize = HOKUYO_UST10LX.beams;
/// The model's beams.
const MODEL_BEAMS: usize = model::SCAN_BEAMS;
/// What the model declares about its input and outputs (beam layout, clip range, output maps).
const CONTRACT: ModelContract = tinylidar_runtime::model_contract!(model);

const _: () = assert!(model::INPUT_CHANNELS == 1 && model::INPUT_LEN == MODEL_BEAMS, "the model takes one range per beam");

// `PicoModel`: the generated module behind the firmware core's `Model` trait, with its scratch.
// The precision is what the ModelInfo reply reports; the generated module does not say (yet).
tinylidar_runtime::firmware_model!(PicoModel = model);

/// The firmware core for this board's sensor and model.
type PicoFirmware = Firmware<PicoModel, SENSOR_BEAMS, MODEL_BEAMS>;

/// The firmware's clock: the RP2040 timer, microseconds since boot (64 bits: no wrap-around).
struct TimerClock(hal::Timer);

impl Clock for TimerClock {
    fn now_us(&mut self) -> u64 {
        self.0.get_counter().ticks()
    }
}

/// The UART's transmit half as the firmware core's byte sink: writes every byte, waiting while
/// the transmit FIFO is full (a reply frame is at most `MAX_REPLY_FRAME` bytes, about 1 ms at
/// 921 600 baud). Byte by byte through embedded-hal-nb's one-word `write`, because the bulk paths
/// have panic paths the optimiser does not remove (the panic check, tinylidar-panic-never, found them):
/// embedded-io's default `write_all` slices the rest of the buffer by what `write` returned and
/// panics on `Ok(0)`, and the HAL's `write_raw` behind its `write`/`write_full_blocking` slices
/// `&data[bytes_written..]`.
struct UartTx<D: UartDevice, P: ValidUartPinout<D>>(Writer<D, P>);

impl<D: UartDevice, P: ValidUartPinout<D>> UartTx<D, P> {
    fn write_byte(&mut self, byte: u8) {
        // `Err` is only `WouldBlock` (the error type is `Infallible`): the FIFO is full.
        while embedded_hal_nb::serial::Write::write(&mut self.0, byte).is_err() {}
    }
}

impl<D: UartDevice, P: ValidUartPinout<D>> embedded_io::ErrorType for UartTx<D, P> {
    type Error = Infallible;
}

impl<D: UartDevice, P: ValidUartPinout<D>> embedded_io::Write for UartTx<D, P> {
    fn write(&mut self, buf: &[u8]) -> Result<usize, Infallible> {
        buf.iter().for_each(|&byte| self.write_byte(byte));
        Ok(buf.len())
    }

    fn write_all(&mut self, buf: &[u8]) -> Result<(), Infallible> {
        buf.iter().for_each(|&byte| self.write_byte(byte));
        Ok(())
    }

    fn flush(&mut self) -> Result<(), Infallible> {
        // Until the last byte has left the shift register.
        while embedded_hal_nb::serial::Write::flush(&mut self.0).is_err() {}
        Ok(())
    }
}

#[hal::entry]
fn main() -> ! {
    // cortex-m-rt turns a `static mut` of the entry function into a `&'static mut` (the entry
    // function runs once): the firmware's scan buffers and the model's scratch live in .bss,
    // counted in the static RAM, not on the stack. `MaybeUninit`, not `Option`: `None` is not
    // all zeros, which would put the whole buffer into .data (a copy in flash, copied at boot).
    static mut FIRMWARE: MaybeUninit<PicoFirmware> = MaybeUninit::uninit();
    // Not `Peripherals::take()`: it runs a critical section, and rp2040-hal's (on the SIO
    // spinlocks) has a panic path, `unreachable!` on a CPUID register value other than 0 or 1
    // (`Sio::core`), which the panic check (tinylidar-panic-never) rejects.
    // SAFETY: the entry function runs once, before anything else could take the peripherals.
    let mut pac = unsafe { pac::Peripherals::steal() };
    let mut watchdog = hal::Watchdog::new(pac.WATCHDOG);
    let Ok(clocks) = hal::clocks::init_clocks_and_plls(
        XTAL_FREQ_HZ,
        pac.XOSC,
        pac.CLOCKS,
        pac.PLL_SYS,
        pac.PLL_USB,
        &mut pac.RESETS,
        &mut watchdog,
    ) else {
        halt()
    };
    if clocks.system_clock.freq().to_Hz() != SYS_CLOCK_HZ {
        halt()
    }
    let sio = hal::Sio::new(pac.SIO);
    let pins = hal::gpio::Pins::new(pac.IO_BANK0, pac.PADS_BANK0, sio.gpio_bank0, &mut pac.RESETS);
    let mut clock = TimerClock(hal::Timer::new(pac.TIMER, &mut pac.RESETS, &clocks));

    // UART0 on GP0 (TX) / GP1 (RX), split so that the transmit half's error type is `Infallible`.
    let uart_pins = (pins.gpio0.into_function(), pins.gpio1.into_function());
    let Ok(uart) = UartPeripheral::new(pac.UART0, uart_pins, &mut pac.RESETS).enable(
        UartConfig::new(BAUD_RATE.Hz(), DataBits::Eight, None, StopBits::One),
        clocks.peripheral_clock.freq(),
    ) else {
        halt()
    };
    let (mut rx, tx) = uart.split();
    let mut tx = UartTx(tx);

    let Ok(firmware) = PicoFirmware::new(PicoModel::new(), CONTRACT) else {
        // The model's contract does not configure the pipeline: nothing to drive with.
        halt()
    };
    let firmware = FIRMWARE.write(firmware);

    // PWM slice 0: a 1 MHz counter wrapping every 20 ms; channel A steers, B is the throttle.
    let mut slices = hal::pwm::Slices::new(pac.PWM, &mut pac.RESETS);
    let pwm = &mut slices.pwm0;
    pwm.set_div_int(PWM_DIVIDER);
    pwm.set_div_frac(0);
    pwm.set_top(actuators::PERIOD_US - 1);
    let (steering, throttle) = (&mut pwm.channel_a, &mut pwm.channel_b);
    let neutral = actuators::ACTUATORS.pulses_us(&tinylidar_runtime::Command::NEUTRAL);
    set_pulse(steering, neutral.0);
    set_pulse(throttle, neutral.1);
    steering.output_to(pins.gpio16);
    throttle.output_to(pins.gpio17);
    pwm.enable();

    watchdog.start(MicrosDurationU32::micros(WATCHDOG_TIMEOUT_US));
    let mut next_control_us = clock.now_us();
    loop {
        watchdog.feed();
        // Hand the received bytes to the firmware core; it answers every complete frame (a scan
        // runs the model here). A byte with a UART error is dropped; its frame then fails the CRC.
        let mut chunk = [0u8; RX_CHUNK];
        if let Ok(true) = rx.read_ready() {
            if let Ok(received) = rx.read(&mut chunk) {
                let bytes = chunk.get(..received).unwrap_or(&[]);
                match firmware.receive(bytes, &mut clock, &mut tx) {
                    Ok(()) => {}
                    Err(never) => match never {},
                }
            }
        }
        let now_us = clock.now_us();
        if now_us >= next_control_us {
            let (steering_us, throttle_us) = actuators::ACTUATORS.pulses_us(&firmware.actuator_command(now_us));
            set_pulse(&mut pwm.channel_a, steering_us);
            set_pulse(&mut pwm.channel_b, throttle_us);
            next_control_us = now_us + CONTROL_PERIOD_US;
        }
    }
}

/// Sets a channel's pulse width; the PWM ticks are microseconds.
fn set_pulse(channel: &mut impl SetDutyCycle<Error = Infallible>, pulse_us: u16) {
    match channel.set_duty_cycle(pulse_us) {
        Ok(()) => {}
        Err(never) => match never {},
    }
}

/// Stops here for good: start-up failed before the PWM outputs were set up, so the servo and
/// ESC get no pulses (and the watchdog, not started yet, does not retry).
fn halt() -> ! {
    loop {
        cortex_m::asm::wfi();
    }
}
