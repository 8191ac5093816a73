//! `tinylidar-esp32`: ESP32-C3 / ESP32-S3 firmware that drives an RC car from a tinylidar model.
//!
//! The car computer sends each LiDAR scan over a UART in the framed protocol of
//! `tinylidar_runtime::firmware` (COBS frames with a CRC-32); the firmware runs the scan through
//! the runtime's scan pipeline and the generated model (`src/model/model.rs`), answers with the
//! command, and puts the latest command on the steering servo and the ESC through the LED PWM
//! controller (LEDC). Without a valid scan for the model's scan timeout, both go to neutral
//! (straight, stopped): the fail-safe.
//!
//! This file is the same in targets/esp32c3 and targets/esp32s3; the chip's pins and cycle
//! counter are in `src/board.rs` (its doc has the wiring table).
//!
//! UART: [`BAUD_RATE`] (921 600 baud), 8 data bits, no parity, 1 stop bit. A full 1081-beam scan
//! frame is about 2.2 KB, some 24 ms on the wire. PWM: 50 Hz, 1-2 ms pulses (calibration in
//! [`actuators`]). Latency: the CPU's cycle counter times each inference (the firmware's clock,
//! [`CycleClock`]); the `Stats` message reports it.
//!
//! The model's weights are a `static` of the generated module, so they stay in flash (the
//! linker's DROM region, read through the cache), never copied to RAM; the firmware core's
//! buffers and the model's activation arena ([`FIRMWARE`]) are `.bss` in internal SRAM.
//!
//! The firmware answers one frame at a time: while the model runs, the UART's 128-byte receive
//! FIFO is not read, so the car computer should send the next scan after the previous command
//! came back (a frame that overflowed the FIFO fails its CRC and is counted, never acted on).
//! The timer-group watchdog resets the chip if the main loop stops ([`WATCHDOG_TIMEOUT_US`]):
//! after a reset the PWM pins are inputs, and the servo and ESC see no pulses.
#![no_std]
#![no_main]

mod actuators;
mod board;
mod panic;

// The generated module's whole API (int8 entry points, metadata constants) stays available to
// whoever edits this firmware; it uses a part of it.
#[allow(dead_code)]
#[path = "model/model.rs"]
mod model;

use core::mem::MaybeUninit;

use embedded_hal::pwm::SetDutyCycle;
use esp_hal::clock::CpuClock;
use esp_hal::gpio::DriveMode;
use esp_hal::ledc::channel::{self, ChannelIFace};
use esp_hal::ledc::timer::{self, TimerIFace};
use esp_hal::ledc::{LSGlobalClkSource, Ledc, LowSpeed};
use esp_hal::time::{Duration, Rate};
use esp_hal::timer::timg::{MwdtStage, TimerGroup};
use esp_hal::uart::{self, Uart};
use tinylidar_runtime::contract::HOKUYO_UST10LX;
use tinylidar_runtime::firmware::{Clock, Firmware};
use tinylidar_runtime::ModelContract;

use board::Board;

// The application descriptor the ESP-IDF second-stage bootloader checks before it starts the app.
esp_bootloader_esp_idf::esp_app_desc!();

/// The CPU clock: the chip's fastest (ESP32-C3 160 MHz, ESP32-S3 240 MHz); esp-hal's presets
/// are named by their frequency in MHz.
const CPU_CLOCK: CpuClock = CpuClock::max();
const CPU_MHZ: u32 = CPU_CLOCK as u32;
/// The UART link to the car computer.
const BAUD_RATE: u32 = 921_600;
/// The RC frame rate the LEDC timer runs at: 50 Hz.
const PWM_FREQUENCY_HZ: u32 = 1_000_000 / actuators::PERIOD_US as u32;
/// The LEDC timer's duty resolution: 14 bits, the most both chips' LEDC offers at 50 Hz from the
/// 80 MHz APB clock (divider 97.7, within its 10.8-bit range). One step is 20 ms / 2^14 =
/// 1.22 µs, so a pulse is within 0.6 µs of the width the calibration asks for.
const PWM_DUTY: timer::config::Duty = timer::config::Duty::Duty14Bit;
const PWM_STEPS: u32 = 1 << PWM_DUTY as u32;
/// How often the servo and ESC pulses are updated from `actuator_command`: once per RC frame.
const CONTROL_PERIOD_US: u64 = actuators::PERIOD_US as u64;
/// The watchdog resets the chip when the main loop has not come round for this long. Longer
/// than the slowest inference of a bundled model (float TinyLidarNet L, soft-float on the
/// ESP32-C3) with margin.
const WATCHDOG_TIMEOUT_US: u64 = 4_000_000;
/// Bytes taken from the UART per read: its receive FIFO's depth.
const RX_CHUNK: usize = 128;

/// The scans the car computer sends: the full Hokuyo UST-10LX scan (the pipeline resamples and
/// decimates it onto the model's beams).
const SENSOR_BEAMS: usize = HOKUYO_UST10LX.beams;
/// The model's beams.
const MODEL_BEAMS: usize = model::SCAN_BEAMS;
/// What the model declares about its input and outputs (beam layout, clip range, output maps).
const CONTRACT: ModelContract = tinylidar_runtime::model_contract!(model);

const _: () = assert!(model::INPUT_CHANNELS == 1 && model::INPUT_LEN == MODEL_BEAMS, "the model takes one range per beam");

// `EspModel`: the generated module behind the firmware core's `Model` trait, with its scratch.
tinylidar_runtime::firmware_model!(EspModel = model);

/// The firmware core for this board's sensor and model.
type EspFirmware = Firmware<EspModel, SENSOR_BEAMS, MODEL_BEAMS>;

/// The firmware core's state: scan buffers, the frame decoder, the model's activation arena. A
/// static (`.bss`, internal SRAM) rather than a local of `main`, so that the static RAM the build
/// reports includes it; `MaybeUninit`, not `Option`: `None` is not all zeros, which would put the
/// whole buffer into `.data` (a copy in flash, copied at boot).
static mut FIRMWARE: MaybeUninit<EspFirmware> = MaybeUninit::uninit();

/// The firmware's clock: the CPU's 32-bit cycle counter, extended to 64 bits, in microseconds.
/// The extension sees every wrap-around as long as it is read at least once per 2^32 cycles
/// (26.8 s at 160 MHz, 17.9 s at 240 MHz); the main loop reads it every time round, and the
/// watchdog resets the chip long before a loop that slow (checked below).
struct CycleClock {
    /// The counter at the last reading.
    last: u32,
    /// Cycles counted since the clock was made.
    cycles: u64,
}

const _: () = assert!(WATCHDOG_TIMEOUT_US < (1u64 << 32) / CPU_MHZ as u64, "the watchdog fires before the cycle counter wraps twice unseen");

impl CycleClock {
    fn start() -> Self {
        board::start_cycle_counter();
        CycleClock { last: board::cycle_count(), cycles: 0 }
    }
}

impl Clock for CycleClock {
    fn now_us(&mut self) -> u64 {
        let now = board::cycle_count();
        self.cycles += u64::from(now.wrapping_sub(self.last));
        self.last = now;
        self.cycles / u64::from(CPU_MHZ)
    }
}

#[esp_hal::main]
fn main() -> ! {
    let peripherals = esp_hal::init(esp_hal::Config::default().with_cpu_clock(CPU_CLOCK));
    if esp_hal::clock::cpu_clock().as_mhz() != CPU_MHZ {
        // The cycle clock would run fast or slow.
        halt()
    }
    let board = Board::new(peripherals);
    let mut clock = CycleClock::start();

    let Ok(uart) = Uart::new(board.uart, uart::Config::default().with_baudrate(BAUD_RATE)) else {
        halt()
    };
    let (mut rx, mut tx) = uart.with_tx(board.uart_tx).with_rx(board.uart_rx).split();

    let Ok(firmware) = EspFirmware::new(EspModel::new(), CONTRACT) else {
        // The model's contract does not configure the pipeline: nothing to drive with.
        halt()
    };
    // SAFETY: `main` runs once, and this is the only reference to FIRMWARE ever made.
    let firmware = unsafe { (*core::ptr::addr_of_mut!(FIRMWARE)).write(firmware) };

    // One LEDC timer at 50 Hz; channel 0 steers, channel 1 is the throttle, both start at neutral.
    let mut ledc = Ledc::new(board.ledc);
    ledc.set_global_slow_clock(LSGlobalClkSource::APBClk);
    let mut pwm_timer = ledc.timer::<LowSpeed>(timer::Number::Timer0);
    let pwm_config = timer::config::Config {
        duty: PWM_DUTY,
        clock_source: timer::LSClockSource::APBClk,
        frequency: Rate::from_hz(PWM_FREQUENCY_HZ),
    };
    if pwm_timer.configure(pwm_config).is_err() {
        halt()
    }
    let mut steering = ledc.channel(channel::Number::Channel0, board.steering);
    let mut throttle = ledc.channel(channel::Number::Channel1, board.throttle);
    for output in [&mut steering, &mut throttle] {
        let config = channel::config::Config { timer: &pwm_timer, duty_pct: 0, drive_mode: DriveMode::PushPull };
        if output.configure(config).is_err() {
            halt()
        }
    }
    let neutral = actuators::ACTUATORS.pulses_us(&tinylidar_runtime::Command::NEUTRAL);
    set_pulse(&mut steering, neutral.0);
    set_pulse(&mut throttle, neutral.1);

    let mut watchdog = TimerGroup::new(board.timg0).wdt;
    watchdog.set_timeout(MwdtStage::Stage0, Duration::from_micros(WATCHDOG_TIMEOUT_US));
    watchdog.enable();
    let mut next_control_us = clock.now_us();
    loop {
        watchdog.feed();
        // Hand the received bytes to the firmware core; it answers every complete frame (a scan
        // runs the model here). On a UART error (overflow, framing) the bytes stay in the FIFO
        // for the next read; a frame they break then fails its CRC.
        let mut chunk = [0u8; RX_CHUNK];
        if let Ok(received) = rx.read_buffered(&mut chunk) {
            let bytes = chunk.get(..received).unwrap_or(&[]);
            // esp-hal's UART transmit error has no variant (yet; it is `non_exhaustive`): the
            // write cannot fail. Should one appear, the reply is lost and the car computer's
            // request times out; the scan's command still drives the outputs.
            let _ = firmware.receive(bytes, &mut clock, &mut tx);
        }
        let now_us = clock.now_us();
        if now_us >= next_control_us {
            let (steering_us, throttle_us) = actuators::ACTUATORS.pulses_us(&firmware.actuator_command(now_us));
            set_pulse(&mut steering, steering_us);
            set_pulse(&mut throttle, throttle_us);
            next_control_us = now_us + CONTROL_PERIOD_US;
        }
    }
}

/// Sets a channel's pulse width, rounded to the nearest LEDC step.
fn set_pulse(channel: &mut channel::Channel<'_, LowSpeed>, pulse_us: u16) {
    const PERIOD_US: u32 = actuators::PERIOD_US as u32;
    let steps = (u32::from(pulse_us) * PWM_STEPS + PERIOD_US / 2) / PERIOD_US;
    // A pulse is at most 2 ms of the 20 ms period, so `steps` fits in 16 bits. esp-hal's
    // `set_duty_cycle` clamps to the timer's range and returns `Ok` always.
    let _ = channel.set_duty_cycle(steps as u16);
}

/// Stops here for good: start-up failed before the PWM outputs were set up, so the servo and
/// ESC get no pulses (and the watchdog, not started yet, does not retry).
fn halt() -> ! {
    loop {
        core::hint::spin_loop();
    }
}
