//! `tinylidar-qemu-rv32`: the firmware. The firmware core (`tinylidar_runtime::firmware`) speaks the
//! framed protocol on the UART: `Hello` -> `ModelInfo`, `Scan` -> `Command` (or `Rejected`),
//! `GetStats` -> `Stats`, `GetActuator` -> `Actuator`; inference time comes from mtime. The main
//! loop also asks the core, every pass, for the command the actuators would get now (the last
//! scan's, or neutral once no valid scan arrived within the scan timeout): this board has no servo
//! or ESC, an ESP32-C3 would write it to its LEDC PWM.
//!
//! Run it with `cargo run --release` (the UART on stdin/stdout, see .cargo/config.toml), or let the
//! host tool drive it: `tinylidar-compile hil MODEL.onnx --port tcp:127.0.0.1:PORT RECORDING`
//! against QEMU started with `-serial tcp:127.0.0.1:PORT,server=on`.
#![no_std]
#![no_main]

use tinylidar_qemu_rv32::{model, MtimeClock, Uart};
use tinylidar_runtime::contract::HOKUYO_UST10LX;
use tinylidar_runtime::firmware::Firmware;
use tinylidar_runtime::{firmware_model, model_contract};

/// The scans come from a Hokuyo UST-10LX (or a recording of one): 1081 beams.
const SENSOR_BEAMS: usize = HOKUYO_UST10LX.beams;

/// Cycles the main loop waits after a pass that found no received byte: 2 us at QEMU's one
/// instruction per virtual nanosecond, far below a byte's time on the wire (87 us at 115200 baud).
/// Why wait at all: under QEMU every UART or timer register read is slow in real time (it ends a
/// translation block), so a loop that does nothing but poll advances the virtual clock at a few
/// million instructions per second (measured: 6 M/s), and the fail-safe's 200 ms took ~40 s of
/// real time in tests/qemu_rv32.rs. Polling less often lets idle time run at the emulator's speed.
const IDLE_POLL_CYCLES: u32 = 2_000;

// The generated module behind the core's `Model` trait.
firmware_model!(Net = model);

#[riscv_rt::entry]
fn main() -> ! {
    let Some(mut uart) = Uart::take() else {
        // Taken here first.
        halt()
    };
    let mut clock = MtimeClock::new();
    // The contract and sizes are the module's own constants, so this fails only for a module this
    // sensor cannot feed; there is no one to tell but the host, which then sees no replies.
    let Ok(mut firmware) = Firmware::<Net, SENSOR_BEAMS, { model::INPUT_LEN }>::new(Net::new(), model_contract!(model)) else {
        halt()
    };
    loop {
        // The UART's error type is Infallible.
        let Ok(received) = firmware.poll(&mut uart, &mut clock);
        let command = firmware.actuator_command(clock.now_us());
        // Where a board sets its servo and ESC pulses; kept so the call is not optimised away.
        core::hint::black_box(command);
        if received == 0 {
            riscv::asm::delay(IDLE_POLL_CYCLES);
        }
    }
}

fn halt() -> ! {
    loop {
        core::hint::spin_loop();
    }
}
