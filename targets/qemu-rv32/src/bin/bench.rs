//! `bench`: executed instructions of one inference of the generated model, counted by the
//! `minstret` CSR under QEMU's `-icount shift=0`. Not a test: it prints numbers.
//!
//! The host (the workspace's `tinylidar-qemu-bench --arch rv32`, or anything speaking this) sends
//! one scan on the UART, little-endian:
//!
//! ```text
//! [beams: u16][angle_min_rad: f32][angle_increment_rad: f32][range_min_m: f32][ranges_m: f32; beams]
//! ```
//!
//! The board preprocesses it as the firmware does (invalid ranges interpolated, clipped, resampled
//! onto the model's beams, scaled), then answers with text lines `key value...`, the same lines as
//! the qemu-m0 bench:
//!
//! ```text
//! calibration <loop instructions A> <ticks A> <loop instructions B> <ticks B>
//! model <source model> <int8|fp32> <MACs>
//! empty <ticks>                        the counter read alone (subtract it)
//! predict_quantized <ticks>            int8 models only: integer inference on the quantized scan
//! predict <ticks>                      float in, float out (quantize, infer, dequantize, tanh)
//! outputs <f32 bits hex> <f32 bits hex>
//! done
//! ```
//!
//! or `error <reason>`. A tick is one count of `minstret`, which QEMU derives, under `-icount`,
//! from its instruction counter. The calibration times a loop of exactly two instructions per
//! iteration (`addi`, `bnez`) at two lengths, so the host gets instructions per tick (1 here)
//! measured rather than assumed.
#![no_std]
#![no_main]

use core::hint::black_box;

use tinylidar_qemu_rv32::config::{INPUT_VALUES, MODEL_LAYOUT, RANGE_MAX_M};
use tinylidar_qemu_rv32::{model, Uart};
use tinylidar_runtime::text::TextLine;
use tinylidar_runtime::{clip, interpolate_invalid, resample, BeamLayout};

/// The most beams a scan may have (a Hokuyo UST-10LX has 1081).
const MAX_BEAMS: usize = 2048;
/// Iterations of the two calibration loops: 2 instructions each.
const CALIBRATION_ITERATIONS: [u32; 2] = [100_000, 1_100_000];
const CALIBRATION_LOOP_INSTRUCTIONS: u32 = 2;
/// Bytes before the ranges: beams (u16) and three f32.
const HEADER_BYTES: usize = 2 + 3 * 4;
/// The longest line sent.
const LINE_BYTES: usize = 160;
type Line = TextLine<LINE_BYTES>;

#[riscv_rt::entry]
fn main() -> ! {
    let Some(mut uart) = Uart::take() else {
        // Taken here first; there is nothing to report to without the UART.
        loop {
            core::hint::spin_loop();
        }
    };
    if let Err(reason) = run(&mut uart) {
        let mut text = Line::new();
        text.push(b"error ");
        text.push(reason.as_bytes());
        send(&mut uart, &text);
    }
    uart.write_bytes(b"done\n");
    loop {
        core::hint::spin_loop();
    }
}

/// Instructions retired since reset, as QEMU counts them.
fn ticks() -> u64 {
    riscv::register::minstret::read64()
}

fn run(uart: &mut Uart) -> Result<(), &'static str> {
    let mut calibration = [0u64; 2];
    for (ticks_taken, &iterations) in calibration.iter_mut().zip(&CALIBRATION_ITERATIONS) {
        let start = ticks();
        counted_loop(iterations);
        *ticks_taken = ticks() - start;
    }
    let mut text = Line::new();
    text.push(b"calibration");
    for (ticks_taken, &iterations) in calibration.iter().zip(&CALIBRATION_ITERATIONS) {
        text.number(u64::from(iterations * CALIBRATION_LOOP_INSTRUCTIONS));
        text.number(*ticks_taken);
    }
    send(uart, &text);
    let precision: &[u8] = if cfg!(model_int8) { b"int8" } else { b"fp32" };
    let mut text = Line::new();
    text.push(b"model ");
    text.push(model::SOURCE_MODEL.as_bytes());
    text.push(b" ");
    text.push(precision);
    text.number(model::MACS as u64);
    send(uart, &text);

    let mut header = [0u8; HEADER_BYTES];
    uart.read_bytes(&mut header);
    let beams = usize::from(u16::from_le_bytes([header[0], header[1]]));
    let float = |at: usize| f32::from_le_bytes([header[at], header[at + 1], header[at + 2], header[at + 3]]);
    let (angle_min, angle_increment, range_min) = (float(2), float(6), float(10));
    let mut ranges = [0.0f32; MAX_BEAMS];
    let ranges = ranges.get_mut(..beams).ok_or("more beams than MAX_BEAMS")?;
    for range in ranges.iter_mut() {
        let mut bytes = [0u8; 4];
        uart.read_bytes(&mut bytes);
        *range = f32::from_le_bytes(bytes);
    }
    let mut input = [0.0f32; INPUT_VALUES];
    interpolate_invalid(ranges, range_min).map_err(|_| "the scan has no valid range")?;
    clip(ranges, RANGE_MAX_M).map_err(|_| "bad clip range")?;
    let sensor = BeamLayout::new(beams, angle_min, angle_increment);
    resample(ranges, &sensor, &mut input, &MODEL_LAYOUT, RANGE_MAX_M).map_err(|_| "the scan does not resample onto the model's beams")?;
    input.iter_mut().for_each(|r| *r *= model::INPUT_SCALE);

    let mut scratch = model::Scratch::new();
    let start = ticks();
    let end = ticks();
    report(uart, b"empty", end - start);
    #[cfg(model_int8)]
    {
        let mut quantized = [0i8; INPUT_VALUES];
        quantized.iter_mut().zip(&input).for_each(|(q, &x)| *q = model::quantize_input(x));
        let start = ticks();
        black_box(predict_quantized(black_box(&quantized), &mut scratch));
        let end = ticks();
        report(uart, b"predict_quantized", end - start);
    }
    let start = ticks();
    let outputs = black_box(predict(black_box(&input), &mut scratch));
    let end = ticks();
    report(uart, b"predict", end - start);
    let mut text = Line::new();
    text.push(b"outputs");
    outputs.iter().for_each(|y| text.hex(y.to_bits()));
    send(uart, &text);
    Ok(())
}

/// Not inlined, so the timed region is exactly the call.
#[cfg(model_int8)]
#[inline(never)]
fn predict_quantized(input: &[i8; INPUT_VALUES], scratch: &mut model::Scratch) -> [i8; model::OUTPUT_LEN] {
    model::predict_quantized(input, scratch)
}

#[inline(never)]
fn predict(input: &[f32; INPUT_VALUES], scratch: &mut model::Scratch) -> [f32; model::OUTPUT_LEN] {
    model::predict(input, scratch)
}

/// Exactly `CALIBRATION_LOOP_INSTRUCTIONS` instructions per iteration, `iterations` >= 1.
#[inline(never)]
fn counted_loop(iterations: u32) {
    // SAFETY: register-only arithmetic and a branch back to the label; no memory, no stack.
    unsafe {
        core::arch::asm!(
            "2:",
            "addi {n}, {n}, -1",
            "bnez {n}, 2b",
            n = inout(reg) iterations.max(1) => _,
            options(nomem, nostack),
        );
    }
}

fn report(uart: &mut Uart, what: &[u8], ticks_taken: u64) {
    let mut text = Line::new();
    text.push(what);
    text.number(ticks_taken);
    send(uart, &text);
}

/// Sends the line and its newline, byte by byte (embedded-io's `write_all` keeps a bounds check).
fn send(uart: &mut Uart, text: &Line) {
    uart.write_bytes(text.as_bytes());
    uart.write_bytes(b"\n");
}
