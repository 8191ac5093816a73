//! The Thumb-1 (ARMv6-M) loops of [`super::dot_block`] for 8 and 4 lanes and of
//! [`super::dot_blocks`] (a row of 8-lane blocks).
//!
//! Why assembly: ARMv6-M has 8 low registers, MULS only on low registers, no multiply-accumulate
//! and LDRB's immediate form only up to offset 31. rustc keeps at most five or six running sums in
//! registers and spills the rest, about 5 instructions per MAC; this loop keeps eight and issues
//! `LDRB w; MULS; ADD` per MAC plus one LDRB per input (3.2 instructions per MAC for 8 lanes).
//!
//! Register use of both loops (AAPCS: r4-r11 saved and restored):
//! - r0: input pointer, r1: weight pointer, r12: the input pointer's end;
//! - r4: the current input byte, r5: the weight byte and then the product;
//! - r2, r3, r6, r7 (and r8-r11 for 8 lanes): the running sums, loaded from and stored back to
//!   `sums`, whose pointer waits on the stack.
//!
//! Each step takes [`M0_TAPS_PER_STEP`] inputs. Weights of one step for 8 lanes span 64 bytes, past
//! LDRB's immediate reach, so the weight pointer advances by 32 halfway through. The loop body is
//! longer than a conditional branch reaches, so the exit test is `beq` forward plus `b` back.
//!
//! [`steps`] is the only caller; `super::dot_block_portable` is the twin the tests compare with.


// The loops below are the only code here; `steps` states what they read and write.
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

    @ fn tinylidar_m0_dot8(x: *const u8, w: *const u8, taps: u32, sums: *mut [i32; 8])
    .section .text.tinylidar_m0_dot8, "ax", %progbits
    .global tinylidar_m0_dot8
    .type tinylidar_m0_dot8, %function
    .p2align 2
    .thumb_func
tinylidar_m0_dot8:
    TL_ENTER
    @ lr = the end of the whole 16-tap steps.
    lsrs r2, r2, #4
    lsls r2, r2, #4
    adds r2, r0, r2
    mov lr, r2
    movs r2, #0
    mov r8, r2
    mov r9, r2
    mov r10, r2
    mov r11, r2
    cmp r0, lr
    bne 1f
    b 3f
1:
    TL_QUAD8 0
    TL_QUAD8 4
    TL_QUAD8 8
    TL_QUAD8 12
    adds r0, #16
    cmp r0, lr
    beq 3f
    b 1b
3:
    @ One 8-tap step if at least 8 taps remain.
    mov r4, r12
    subs r4, r4, r0
    cmp r4, #8
    bge 7f
    b 4f
7:
    TL_QUAD8 0
    TL_QUAD8 4
    adds r0, #8
4:
    @ The last taps one at a time.
    cmp r0, r12
    beq 6f
5:
    TL_TAP8 0, 0
    adds r0, #1
    adds r1, #8
    cmp r0, r12
    bne 5b
6:
    pop {{r4}}
    str r2, [r4, #0]
    str r3, [r4, #4]
    str r6, [r4, #8]
    str r7, [r4, #12]
    mov r5, r8
    str r5, [r4, #16]
    mov r5, r9
    str r5, [r4, #20]
    mov r5, r10
    str r5, [r4, #24]
    mov r5, r11
    str r5, [r4, #28]
    TL_LEAVE
    .size tinylidar_m0_dot8, . - tinylidar_m0_dot8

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

    @ Stores the 8 sums at the block pointer [sp, #8] and advances it by one block.
    .macro TL_STORE8
        ldr r4, [sp, #8]
        str r2, [r4, #0]
        str r3, [r4, #4]
        str r6, [r4, #8]
        str r7, [r4, #12]
        mov r5, r8
        str r5, [r4, #16]
        mov r5, r9
        str r5, [r4, #20]
        mov r5, r10
        str r5, [r4, #24]
        mov r5, r11
        str r5, [r4, #28]
        adds r4, #32
        str r4, [sp, #8]
    .endm

    @ fn tinylidar_m0_dot8_blocks(x: *const u8, w: *const u8, taps: u32, sums: *mut [[i32; 8]; blocks],
    @     blocks: u32) -> u32: `blocks` consecutive 8-lane blocks of weights over the same inputs, and
    @     the sum of the inputs (taken during block 0). blocks >= 1.
    @ Frame: [sp] x, [sp, #4] taps, [sp, #8] the next block's sums, [sp, #12] blocks left,
    @ [sp, #16] the input sum; above it r8-r11, then r4-r7 and lr, then the fifth argument.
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
    sub sp, #20
    str r0, [sp, #0]
    str r2, [sp, #4]
    str r3, [sp, #8]
    ldr r4, [sp, #56]
    str r4, [sp, #12]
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
    TL_STORE8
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
    TL_STORE8
    ldr r4, [sp, #12]
    subs r4, #1
    str r4, [sp, #12]
    beq 39f
    b 30b
39:
    ldr r0, [sp, #16]
    add sp, #20
    TL_LEAVE
    .size tinylidar_m0_dot8_blocks, . - tinylidar_m0_dot8_blocks
"#
);
}

extern "C" {
    fn tinylidar_m0_dot8(x: *const u8, w: *const u8, taps: u32, sums: *mut [i32; 8]);
    fn tinylidar_m0_dot4(x: *const u8, w: *const u8, taps: u32, sums: *mut [i32; 4]);
    fn tinylidar_m0_dot8_blocks(x: *const u8, w: *const u8, taps: u32, sums: *mut [i32; 8], blocks: u32) -> u32;
}

/// Sets `sums` to the dot products of `x` with `w` (`LANES` weights per input, as many inputs as
/// both hold) with the assembly loop for 8 or 4 lanes and returns true; false for other lane
/// counts (or a row longer than u32 taps), leaving `sums` alone.
#[inline(always)]
pub fn sums<const LANES: usize>(x: &[u8], w: &[u8], sums: &mut [i32; LANES]) -> bool {
    let taps = x.len().min(w.len() / LANES);
    let Ok(taps) = u32::try_from(taps) else { return false };
    let sums_ptr = sums.as_mut_ptr();
    // SAFETY: the loop reads x[..taps] and w[..taps * LANES], both in bounds by `taps` above, and
    // writes exactly the LANES i32 of `sums`; it restores every register AAPCS asks it to keep.
    #[allow(unsafe_code)]
    match LANES {
        8 => unsafe { tinylidar_m0_dot8(x.as_ptr(), w.as_ptr(), taps, sums_ptr.cast()) },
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
    let sum = unsafe { tinylidar_m0_dot8_blocks(x.as_ptr(), w.as_ptr(), taps, sums.as_mut_ptr().cast(), blocks) };
    Some(sum as i32)
}
