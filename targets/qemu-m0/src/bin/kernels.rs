//! `kernels`: the runtime's Thumb-1 assembly kernels against their portable twins, on this core.
//! Not a benchmark and not part of the firmware: tests/qemu_m0.rs runs it under QEMU, because the
//! host tests only ever run the twins.
//!
//! For rows of every length class (empty, shorter than a step, whole steps, steps plus a tail) and
//! 1 to [`MAX_BLOCKS`] blocks of pseudo-random bytes it compares `dot_block` (8 and 4 lanes),
//! `dot_blocks` and `dot_blocks_relu` (the output bytes, the bytes after the blocks it must leave
//! alone, and the input sum) with the portable functions, then prints on UART0
//!
//! ```text
//! kernels <checks> <mismatches>
//! mismatch <kernel> <taps> <blocks>     the first few mismatches, if any
//! done
//! ```
#![no_std]
#![no_main]

use cortex_m_rt::entry;
use tinylidar_qemu_m0::Uart0;
use tinylidar_runtime::kernels::{self, ReluChannel, M0_CHANNEL_BLOCK};
use tinylidar_runtime::text::TextLine;

/// Row lengths: none, one, under a step of 8, one step, a step and one, under, at and past 16,
/// conv2 of TinyLidarNet L (192 = 12 steps of 16) and one past it.
const TAPS: [usize; 11] = [0, 1, 7, 8, 9, 15, 16, 17, 33, 192, 193];
const MAX_TAPS: usize = 193;
const MAX_BLOCKS: usize = 4;
/// Bytes past the blocks that `dot_blocks_relu` is handed and must not write.
const GUARD_BYTES: usize = 3;
const GUARD: u8 = 0xA5;
/// Mismatches reported one by one; the count covers all.
const REPORTED: u32 = 8;
const LINE_BYTES: usize = 96;
type Line = TextLine<LINE_BYTES>;

/// xorshift32: reproducible bytes without a dependency.
struct Bytes(u32);

impl Bytes {
    fn next(&mut self) -> u32 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 17;
        self.0 ^= self.0 << 5;
        self.0
    }
}

struct Tally<'a> {
    uart: &'a mut Uart0,
    checks: u64,
    mismatches: u32,
}

impl Tally<'_> {
    fn check(&mut self, same: bool, kernel: &[u8], taps: usize, blocks: usize) {
        self.checks += 1;
        if same {
            return;
        }
        self.mismatches += 1;
        if self.mismatches <= REPORTED {
            let mut text = Line::new();
            text.push(b"mismatch ");
            text.push(kernel);
            text.number(taps as u64);
            text.number(blocks as u64);
            send(self.uart, &text);
        }
    }
}

#[entry]
fn main() -> ! {
    let Some(mut uart) = Uart0::take() else {
        // Taken here first; there is nothing to report to without the UART.
        loop {
            core::hint::spin_loop();
        }
    };
    let mut bytes = Bytes(0x1234_5678);
    let mut x = [0u8; MAX_TAPS];
    let mut w = [0u8; MAX_TAPS * M0_CHANNEL_BLOCK * MAX_BLOCKS];
    // Biases, multipliers and shifts that put the requantized bytes on both sides of the ReLU and
    // between 0 and 255 for these row lengths.
    let channels: [ReluChannel; M0_CHANNEL_BLOCK * MAX_BLOCKS] = core::array::from_fn(|c| {
        let bias = (bytes.next() % 2_000_000) as i32 - 1_000_000;
        let multiplier = (1 << 30) + (bytes.next() >> 2) as i32;
        ReluChannel::new(bias, multiplier, -((c % 13) as i32))
    });
    let mut tally = Tally { uart: &mut uart, checks: 0, mismatches: 0 };
    for taps in TAPS {
        x.iter_mut().chain(w.iter_mut()).for_each(|b| *b = bytes.next() as u8);
        let (Some(x), Some(w8), Some(w4)) = (x.get(..taps), w.get(..taps * 8), w.get(..taps * 4)) else { continue };
        let (mut asm8, mut twin8) = ([0i32; 8], [0i32; 8]);
        kernels::dot_block::<8>(x, w8, &mut asm8);
        kernels::dot_block_portable::<8>(x, w8, &mut twin8);
        tally.check(asm8 == twin8, b"dot_block8", taps, 1);
        let (mut asm4, mut twin4) = ([0i32; 4], [0i32; 4]);
        kernels::dot_block::<4>(x, w4, &mut asm4);
        kernels::dot_block_portable::<4>(x, w4, &mut twin4);
        tally.check(asm4 == twin4, b"dot_block4", taps, 1);
        check_blocks::<1>(&mut tally, x, &w);
        check_blocks::<2>(&mut tally, x, &w);
        check_blocks::<3>(&mut tally, x, &w);
        check_blocks::<MAX_BLOCKS>(&mut tally, x, &w);
        for blocks in 1..=MAX_BLOCKS {
            let lanes = blocks * M0_CHANNEL_BLOCK;
            let (mut asm, mut twin) = ([GUARD; M0_CHANNEL_BLOCK * MAX_BLOCKS + GUARD_BYTES], [GUARD; M0_CHANNEL_BLOCK * MAX_BLOCKS + GUARD_BYTES]);
            let (Some(weights), Some(channels), Some(asm_out), Some(twin_out)) =
                (w.get(..taps * lanes), channels.get(..lanes), asm.get_mut(..lanes + GUARD_BYTES), twin.get_mut(..lanes + GUARD_BYTES))
            else {
                continue;
            };
            let asm_sum = kernels::dot_blocks_relu(x, weights, channels, asm_out);
            let twin_sum = kernels::dot_blocks_relu_portable(x, weights, channels, twin_out);
            tally.check(asm_sum == twin_sum && asm == twin, b"dot_blocks_relu", taps, blocks);
        }
    }
    let (checks, mismatches) = (tally.checks, tally.mismatches);
    let mut text = Line::new();
    text.push(b"kernels");
    text.number(checks);
    text.number(u64::from(mismatches));
    send(&mut uart, &text);
    uart.write_bytes(b"done\n");
    loop {
        core::hint::spin_loop();
    }
}

/// `dot_blocks` of `BLOCKS` blocks against its twin.
fn check_blocks<const BLOCKS: usize>(tally: &mut Tally, x: &[u8], w: &[u8]) {
    let Some(w) = w.get(..x.len() * M0_CHANNEL_BLOCK * BLOCKS) else { return };
    let (mut asm, mut twin) = ([[0i32; M0_CHANNEL_BLOCK]; BLOCKS], [[0i32; M0_CHANNEL_BLOCK]; BLOCKS]);
    let asm_sum = kernels::dot_blocks(x, w, &mut asm);
    let twin_sum = kernels::dot_blocks_portable(x, w, &mut twin);
    tally.check(asm_sum == twin_sum && asm == twin, b"dot_blocks", x.len(), BLOCKS);
}

/// Sends the line and its newline.
fn send(uart: &mut Uart0, text: &Line) {
    uart.write_bytes(text.as_bytes());
    uart.write_bytes(b"\n");
}
