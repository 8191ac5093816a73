//! The Thumb-1 (ARMv6-M) loops of [`super::dot_block`] for 8 and 4 lanes and of
//! [`super::dot_blocks`] and [`super::dot_blocks_relu`] (a row of 8-lane blocks, its sums stored
//! or requantized).
//!
//! Why assembly: ARMv6-M has 8 low registers, MULS only on low registers, no multiply-accumulate
//! and LDRB's immediate form only up to offset 31. rustc keeps at most five or six running sums in
//! registers and spills the rest, about 5 instructions per MAC; this loop keeps eight and issues
//! `LDRB w; MULS; ADD` per MAC plus one LDRB per input (3.2 instructions per MAC for 8 lanes).
//!
//! Register use of the tap loops (AAPCS: r4-r11 saved and restored):
//! - r0: input pointer, r1: weight pointer, r12 and lr: ends of the input steps;
//! - r4: the current input byte, r5: the weight byte and then the product;
//! - r2, r3, r6, r7 (and r8-r11 for 8 lanes): the running sums.
//!
//! A step takes 16 inputs (8 in a row's first block, which also adds each input to the window sum
//! in lr). Weights of 4 inputs for 8 lanes fill LDRB's immediate reach of 32 bytes, so the weight
//! pointer advances by 32 every 4 inputs. The loop body is longer than a conditional branch
//! reaches, so the exit test is `beq` forward plus `b` back.
//!
//! At the end of a block the row routine either stores the 8 sums or, given a table of
//! `ReluChannel`s, spills them to its frame and requantizes them one lane after another
//! (TL_RELU_LANE: two LDMs load the channel, three MULS and the carries make gemmlowp's product,
//! the ReLU and the saturation are one compare each), storing 8 output bytes.
//!
//! [`sums`], [`blocks8`] and [`blocks8_relu`] are the only callers; `super::dot_block_portable`,
//! `super::dot_blocks_portable` and `super::dot_blocks_relu_portable` are the twins the QEMU tests
//! compare with.

// The loops below are the only code here; the callers state what they read and write.
#[allow(unsafe_code)]
mod assembly {
core::arch::global_asm!(
    r#"
    .syntax unified
    .thumb

    @ One tap for 8 lanes: input byte at r0 + \xo, its 8 weights at r1 + \wo.
    .macro TL_TAP8 xo, wo
        ldrb r4, [r0, #\xo]
        ldrb r5, [r1, #(\wo + 0)]
        muls r5, r4, r5
        adds r2, r2, r5
        ldrb r5, [r1, #(\wo + 1)]
        muls r5, r4, r5
        adds r3, r3, r5
        ldrb r5, [r1, #(\wo + 2)]
        muls r5, r4, r5
        adds r6, r6, r5
        ldrb r5, [r1, #(\wo + 3)]
        muls r5, r4, r5
        adds r7, r7, r5
        ldrb r5, [r1, #(\wo + 4)]
        muls r5, r4, r5
        add r8, r8, r5
        ldrb r5, [r1, #(\wo + 5)]
        muls r5, r4, r5
        add r9, r9, r5
        ldrb r5, [r1, #(\wo + 6)]
        muls r5, r4, r5
        add r10, r10, r5
        ldrb r5, [r1, #(\wo + 7)]
        muls r5, r4, r5
        add r11, r11, r5
    .endm

    @ Four taps for 8 lanes from input offset \xo; the weights' 32 bytes, then r1 += 32.
    .macro TL_QUAD8 xo
        TL_TAP8 (\xo + 0), 0
        TL_TAP8 (\xo + 1), 8
        TL_TAP8 (\xo + 2), 16
        TL_TAP8 (\xo + 3), 24
        adds r1, #32
    .endm

    @ One tap for 4 lanes.
    .macro TL_TAP4 xo, wo
        ldrb r4, [r0, #\xo]
        ldrb r5, [r1, #(\wo + 0)]
        muls r5, r4, r5
        adds r2, r2, r5
        ldrb r5, [r1, #(\wo + 1)]
        muls r5, r4, r5
        adds r3, r3, r5
        ldrb r5, [r1, #(\wo + 2)]
        muls r5, r4, r5
        adds r6, r6, r5
        ldrb r5, [r1, #(\wo + 3)]
        muls r5, r4, r5
        adds r7, r7, r5
    .endm

    @ Saves r4-r11 and lr, keeps the sums pointer (r3) on the stack, sets r12 = x + taps and the
    @ low sums to zero.
    .macro TL_ENTER
        push {{r4, r5, r6, r7, lr}}
        mov r4, r8
        mov r5, r9
        mov r6, r10
        mov r7, r11
        push {{r4, r5, r6, r7}}
        push {{r3}}
        adds r4, r0, r2
        mov r12, r4
        movs r3, #0
        movs r6, #0
        movs r7, #0
    .endm

    .macro TL_LEAVE
        pop {{r4, r5, r6, r7}}
        mov r8, r4
        mov r9, r5
        mov r10, r6
        mov r11, r7
        pop {{r4, r5, r6, r7, pc}}
    .endm

    @ fn tinylidar_m0_dot4(x: *const u8, w: *const u8, taps: u32, sums: *mut [i32; 4])
    .section .text.tinylidar_m0_dot4, "ax", %progbits
    .global tinylidar_m0_dot4
    .type tinylidar_m0_dot4, %function
    .p2align 2
    .thumb_func
tinylidar_m0_dot4:
    TL_ENTER
    @ lr = the end of the whole 8-tap steps.
    lsrs r2, r2, #3
    lsls r2, r2, #3
    adds r2, r0, r2
    mov lr, r2
    movs r2, #0
    cmp r0, lr
    beq 4f
1:
    TL_TAP4 0, 0
    TL_TAP4 1, 4
    TL_TAP4 2, 8
    TL_TAP4 3, 12
    TL_TAP4 4, 16
    TL_TAP4 5, 20
    TL_TAP4 6, 24
    TL_TAP4 7, 28
    adds r1, #32
    adds r0, #8
    cmp r0, lr
    bne 1b
4:
    cmp r0, r12
    beq 6f
5:
    TL_TAP4 0, 0
    adds r0, #1
    adds r1, #4
    cmp r0, r12
    bne 5b
6:
    pop {{r4}}
    str r2, [r4, #0]
    str r3, [r4, #4]
    str r6, [r4, #8]
    str r7, [r4, #12]
    TL_LEAVE
    .size tinylidar_m0_dot4, . - tinylidar_m0_dot4

    @ TL_TAP8 plus the input byte added to lr (the window sum).
    .macro TL_TAP8S xo, wo
        ldrb r4, [r0, #\xo]
        add lr, lr, r4
        ldrb r5, [r1, #(\wo + 0)]
        muls r5, r4, r5
        adds r2, r2, r5
        ldrb r5, [r1, #(\wo + 1)]
        muls r5, r4, r5
        adds r3, r3, r5
        ldrb r5, [r1, #(\wo + 2)]
        muls r5, r4, r5
        adds r6, r6, r5
        ldrb r5, [r1, #(\wo + 3)]
        muls r5, r4, r5
        adds r7, r7, r5
        ldrb r5, [r1, #(\wo + 4)]
        muls r5, r4, r5
        add r8, r8, r5
        ldrb r5, [r1, #(\wo + 5)]
        muls r5, r4, r5
        add r9, r9, r5
        ldrb r5, [r1, #(\wo + 6)]
        muls r5, r4, r5
        add r10, r10, r5
        ldrb r5, [r1, #(\wo + 7)]
        muls r5, r4, r5
        add r11, r11, r5
    .endm

    .macro TL_ZERO8
        movs r2, #0
        movs r3, #0
        movs r6, #0
        movs r7, #0
        mov r8, r2
        mov r9, r2
        mov r10, r2
        mov r11, r2
    .endm

    @ Stores the 8 sums as 8 words at \base + \at, the high ones through \tmp.
    .macro TL_SAVE8 base, at, tmp
        str r2, [\base, #(\at + 0)]
        str r3, [\base, #(\at + 4)]
        str r6, [\base, #(\at + 8)]
        str r7, [\base, #(\at + 12)]
        mov \tmp, r8
        str \tmp, [\base, #(\at + 16)]
        mov \tmp, r9
        str \tmp, [\base, #(\at + 20)]
        mov \tmp, r10
        str \tmp, [\base, #(\at + 24)]
        mov \tmp, r11
        str \tmp, [\base, #(\at + 28)]
    .endm

    @ Stores the 8 sums at the block pointer [sp, #8] and advances it by one block.
    .macro TL_STORE8
        ldr r4, [sp, #8]
        TL_SAVE8 r4, 0, r5
        adds r4, #32
        str r4, [sp, #8]
    .endm

    @ One lane of TL_RELU8: the sum spilled at [sp, #(24 + 4 * \k)], the channel at r1 (advanced by
    @ its 24 bytes), 128 sum(x) in r0, SPLIT_ACC_MAX in r12; the byte goes to r2 + \k.
    .macro TL_RELU_LANE k
        ldr r4, [sp, #(24 + 4 * \k)]
        ldm r1!, {{r3, r5, r6, r7}}
        adds r4, r4, r3
        subs r4, r4, r0
        ble 1f
        cmp r4, r12
        bhi 2f
        muls r5, r4, r5
        muls r6, r4, r6
        muls r7, r4, r7
        lsrs r5, r5, #11
        adds r6, r6, r5
        lsrs r6, r6, #11
        adds r7, r7, r6
        ldm r1!, {{r3, r4}}
        adds r7, r7, r3
        lsrs r7, r7, r4
        cmp r7, #255
        bls 3f
        movs r7, #255
        b 3f
    1:
        movs r7, #0
        adds r1, #8
        b 3f
    2:
        movs r7, #255
        adds r1, #8
    3:
        strb r7, [r2, #\k]
    .endm

    @ Requantizes the 8 sums into 8 output bytes at [sp, #8] (then advanced by 8) with the channels
    @ at [sp, #20] (advanced by 8 channels); keeps the weight pointer r1.
    .macro TL_RELU8
        TL_SAVE8 sp, 24, r4
        mov r8, r1
        movs r4, #1
        lsls r4, r4, #21
        subs r4, #1
        mov r12, r4
        ldr r1, [sp, #20]
        ldr r2, [sp, #8]
        ldr r0, [sp, #16]
        lsls r0, r0, #7
        TL_RELU_LANE 0
        TL_RELU_LANE 1
        TL_RELU_LANE 2
        TL_RELU_LANE 3
        TL_RELU_LANE 4
        TL_RELU_LANE 5
        TL_RELU_LANE 6
        TL_RELU_LANE 7
        str r1, [sp, #20]
        adds r2, #8
        str r2, [sp, #8]
        mov r1, r8
    .endm

    @ The end of a block: its sums stored (no channels) or requantized.
    .macro TL_BLOCK_DONE
        ldr r4, [sp, #20]
        cmp r4, #0
        bne 61f
        TL_STORE8
        b 62f
    61:
        TL_RELU8
    62:
    .endm

    @ fn tinylidar_m0_dot8_blocks(x: *const u8, w: *const u8, taps: u32, out: *mut u8,
    @     blocks: u32, channels: *const ReluChannel) -> u32: `blocks` consecutive 8-lane blocks of
    @     weights over the same inputs, and the sum of the inputs (taken during block 0), which it
    @     returns. blocks >= 1. Without channels (null) `out` is `*mut [[i32; 8]; blocks]` and gets
    @     the sums; with them it gets `8 * blocks` bytes, the sums requantized (TL_RELU8).
    @ Frame: [sp] x, [sp, #4] taps, [sp, #8] the next block's output, [sp, #12] blocks left,
    @ [sp, #16] the input sum, [sp, #20] the next block's channels, [sp, #24] the 8 sums spilled;
    @ above it r8-r11, then r4-r7 and lr, then the fifth and sixth arguments.
    .section .text.tinylidar_m0_dot8_blocks, "ax", %progbits
    .global tinylidar_m0_dot8_blocks
    .type tinylidar_m0_dot8_blocks, %function
    .p2align 2
    .thumb_func
tinylidar_m0_dot8_blocks:
    push {{r4, r5, r6, r7, lr}}
    mov r4, r8
    mov r5, r9
    mov r6, r10
    mov r7, r11
    push {{r4, r5, r6, r7}}
    sub sp, #56
    str r0, [sp, #0]
    str r2, [sp, #4]
    str r3, [sp, #8]
    ldr r4, [sp, #92]
    str r4, [sp, #12]
    ldr r4, [sp, #96]
    str r4, [sp, #20]
    @ Block 0, 8 inputs per step, summing the inputs in lr: r12 = the end of the whole steps.
    lsrs r4, r2, #3
    lsls r4, r4, #3
    adds r4, r0, r4
    mov r12, r4
    TL_ZERO8
    mov lr, r2
    cmp r0, r12
    bne 20f
    b 23f
20:
    TL_TAP8S 0, 0
    TL_TAP8S 1, 8
    TL_TAP8S 2, 16
    TL_TAP8S 3, 24
    adds r1, #32
    TL_TAP8S 4, 0
    TL_TAP8S 5, 8
    TL_TAP8S 6, 16
    TL_TAP8S 7, 24
    adds r1, #32
    adds r0, #8
    cmp r0, r12
    beq 23f
    b 20b
23:
    @ The last inputs of block 0 one at a time: r12 = x + taps.
    ldr r4, [sp, #0]
    ldr r5, [sp, #4]
    adds r4, r4, r5
    mov r12, r4
    cmp r0, r12
    beq 26f
25:
    TL_TAP8S 0, 0
    adds r0, #1
    adds r1, #8
    cmp r0, r12
    bne 25b
26:
    mov r4, lr
    str r4, [sp, #16]
    TL_BLOCK_DONE
    ldr r4, [sp, #12]
    subs r4, #1
    str r4, [sp, #12]
    bne 30f
    b 39f
30:
    @ Every further block: 16 inputs per step (lr = their end), one step of 8, then single inputs.
    ldr r0, [sp, #0]
    ldr r2, [sp, #4]
    adds r4, r0, r2
    mov r12, r4
    lsrs r2, r2, #4
    lsls r2, r2, #4
    adds r2, r0, r2
    mov lr, r2
    TL_ZERO8
    cmp r0, lr
    bne 31f
    b 33f
31:
    TL_QUAD8 0
    TL_QUAD8 4
    TL_QUAD8 8
    TL_QUAD8 12
    adds r0, #16
    cmp r0, lr
    beq 33f
    b 31b
33:
    mov r4, r12
    subs r4, r4, r0
    cmp r4, #8
    bge 37f
    b 34f
37:
    TL_QUAD8 0
    TL_QUAD8 4
    adds r0, #8
34:
    cmp r0, r12
    beq 36f
35:
    TL_TAP8 0, 0
    adds r0, #1
    adds r1, #8
    cmp r0, r12
    bne 35b
36:
    TL_BLOCK_DONE
    ldr r4, [sp, #12]
    subs r4, #1
    str r4, [sp, #12]
    beq 39f
    b 30b
39:
    ldr r0, [sp, #16]
    add sp, #56
    TL_LEAVE
    .size tinylidar_m0_dot8_blocks, . - tinylidar_m0_dot8_blocks
"#
);
}

// The assembly's constants: TL_RELU_LANE shifts by 11 and TL_RELU8 builds 2^21 - 1, and LDM reads
// a channel as six words in field order.
const _: () = assert!(super::SPLIT_PIECE_BITS == 11 && super::SPLIT_ACC_MAX == (1 << 21) - 1);
const _: () = assert!(core::mem::size_of::<super::ReluChannel>() == 24 && core::mem::align_of::<super::ReluChannel>() == 4);

extern "C" {
    fn tinylidar_m0_dot4(x: *const u8, w: *const u8, taps: u32, sums: *mut [i32; 4]);
    fn tinylidar_m0_dot8_blocks(
        x: *const u8,
        w: *const u8,
        taps: u32,
        out: *mut u8,
        blocks: u32,
        channels: *const super::ReluChannel,
    ) -> u32;
}

/// Sets `sums` to the dot products of `x` with `w` (`LANES` weights per input, as many inputs as
/// both hold) with the assembly loop for 8 lanes (the row routine with one block) or 4 and returns
/// true; false for other lane counts (or a row longer than u32 taps), leaving `sums` alone.
#[inline(always)]
pub fn sums<const LANES: usize>(x: &[u8], w: &[u8], sums: &mut [i32; LANES]) -> bool {
    let taps = x.len().min(w.len() / LANES);
    let Ok(taps) = u32::try_from(taps) else { return false };
    let sums_ptr = sums.as_mut_ptr();
    // SAFETY: the loop reads x[..taps] and w[..taps * LANES], both in bounds by `taps` above, and
    // writes exactly the LANES i32 of `sums`; it restores every register AAPCS asks it to keep.
    #[allow(unsafe_code)]
    match LANES {
        8 => unsafe {
            tinylidar_m0_dot8_blocks(x.as_ptr(), w.as_ptr(), taps, sums_ptr.cast(), 1, core::ptr::null());
        },
        4 => unsafe { tinylidar_m0_dot4(x.as_ptr(), w.as_ptr(), taps, sums_ptr.cast()) },
        _ => return false,
    }
    true
}

/// Sets `sums[block]` to the 8-lane dot products of `x` with block `block` of `w` (the blocks one
/// after another, `8 * x.len()` bytes each) and returns `sum(x)`; None if `w` is shorter than that
/// or there are no blocks (`sums` then untouched).
#[inline(always)]
pub fn blocks8<const BLOCKS: usize>(x: &[u8], w: &[u8], sums: &mut [[i32; 8]; BLOCKS]) -> Option<i32> {
    let taps = x.len();
    if BLOCKS == 0 || w.len() / 8 / BLOCKS < taps {
        return None;
    }
    let (Ok(taps), Ok(blocks)) = (u32::try_from(taps), u32::try_from(BLOCKS)) else { return None };
    // SAFETY: the loop reads x[..taps] and w[..8 * taps * BLOCKS], both in bounds by the checks
    // above, and writes exactly the 8 * BLOCKS i32 of `sums`; it restores every register AAPCS asks
    // it to keep.
    #[allow(unsafe_code)]
    let sum = unsafe { tinylidar_m0_dot8_blocks(x.as_ptr(), w.as_ptr(), taps, sums.as_mut_ptr().cast(), blocks, core::ptr::null()) };
    Some(sum as i32)
}

/// Writes `out`'s whole 8-byte blocks as [`super::dot_blocks_relu`] does and returns `sum(x)`; None
/// if there is no whole block, or `w` or `channels` are shorter than the blocks need (`out` then
/// untouched).
#[inline(always)]
pub fn blocks8_relu(x: &[u8], w: &[u8], channels: &[super::ReluChannel], out: &mut [u8]) -> Option<i32> {
    let taps = x.len();
    let blocks = out.len() / 8;
    if blocks == 0 || channels.len() / 8 < blocks || w.len() / 8 / blocks < taps {
        return None;
    }
    let (Ok(taps), Ok(blocks)) = (u32::try_from(taps), u32::try_from(blocks)) else { return None };
    // SAFETY: the loop reads x[..taps], w[..8 * taps * blocks] and channels[..8 * blocks] (each a
    // `#[repr(C)]` ReluChannel, six words), all in bounds by the checks above, and writes exactly
    // out[..8 * blocks]; it restores every register AAPCS asks it to keep.
    #[allow(unsafe_code)]
    let sum = unsafe { tinylidar_m0_dot8_blocks(x.as_ptr(), w.as_ptr(), taps, out.as_mut_ptr(), blocks, channels.as_ptr()) };
    Some(sum as i32)
}
