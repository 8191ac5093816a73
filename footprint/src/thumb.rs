//! ARMv6-M (Thumb) decoding of what matters for the stack: calls, branches leaving a function,
//! indirect control flow and stack-pointer updates. Encodings: ARMv6-M Architecture Reference
//! Manual, A6.7.

/// What one function's code does to the call graph and the stack.
#[derive(Debug, Default, Clone, PartialEq, Eq)]
pub struct Decoded {
    /// (call site, target) of every BL, and of every B whose target is outside the function
    /// (a tail call: counted as a call, which can only make the bound larger).
    pub calls: Vec<(u32, u32)>,
    /// Indirect calls and branches (BLX Rm, BX Rm other than LR, MOV/ADD PC), with the site.
    pub indirect: Vec<(u32, String)>,
    /// Bytes of every push and `sub sp, #imm` in the function.
    pub sp_decrements: usize,
    /// Instructions that set SP from a register (other than a frame-pointer epilogue), or MSR.
    pub sp_register_writes: Vec<u32>,
    /// BLs whose target is inside the function itself (LLVM's far branches, not calls).
    pub far_branches: usize,
    /// Epilogues `mov sp, rN; pop {..}` restoring SP from the frame pointer.
    pub sp_restores: usize,
}

fn sign_extend(value: u32, bits: u32) -> i32 {
    ((value << (32 - bits)) as i32) >> (32 - bits)
}

/// Decodes the function `[start, start + code.len())`. `is_code(address)` tells code from data
/// (the `$t` / `$d` mapping symbols); its error (no mapping symbol) is returned as is.
pub fn decode(start: u32, code: &[u8], is_code: &dyn Fn(u32) -> Result<bool, String>) -> Result<Decoded, String> {
    let end = start.checked_add(code.len() as u32).ok_or("function wraps the address space")?;
    let halfword = |at: u32| -> Option<u16> {
        let i = usize::try_from(at.checked_sub(start)?).ok()?;
        Some(u16::from_le_bytes([*code.get(i)?, *code.get(i + 1)?]))
    };
    let mut decoded = Decoded::default();
    let mut at = start;
    while let Some(h) = halfword(at) {
        if !is_code(at)? {
            at += 2;
            continue;
        }
        if matches!(h >> 11, 0b11101..=0b11111) {
            // 32-bit instruction: on ARMv6-M BL, or MSR/MRS/barriers/UDF.W.
            let h2 = halfword(at + 2).ok_or_else(|| format!("32-bit instruction cut at {at:#x}"))?;
            if h & 0xf800 == 0xf000 && h2 & 0xd000 == 0xd000 {
                // BL (T1): imm32 = SignExtend(S:I1:I2:imm10:imm11:0), I = NOT(J XOR S).
                let s = ((h >> 10) & 1) as u32;
                let (j1, j2) = (((h2 >> 13) & 1) as u32, ((h2 >> 11) & 1) as u32);
                let (i1, i2) = (1 ^ j1 ^ s, 1 ^ j2 ^ s);
                let offset =
                    (s << 24) | (i1 << 23) | (i2 << 22) | (((h & 0x3ff) as u32) << 12) | (((h2 & 0x7ff) as u32) << 1);
                let target = at.wrapping_add(4).wrapping_add(sign_extend(offset, 25) as u32);
                if target >= start && target < end {
                    decoded.far_branches += 1;
                } else {
                    decoded.calls.push((at, target));
                }
            } else if h & 0xfff0 == 0xf380 && h2 & 0xd000 == 0x8000 {
                // MSR: could switch or set a stack pointer.
                decoded.sp_register_writes.push(at);
            }
            at += 4;
            continue;
        }
        let rm = ((h >> 3) & 0xf) as u32;
        let rdn = ((((h >> 7) & 1) << 3) | (h & 7)) as u32;
        if h & 0xff87 == 0x4780 {
            decoded.indirect.push((at, format!("blx r{rm}")));
        } else if h & 0xff87 == 0x4700 && rm != 14 {
            decoded.indirect.push((at, format!("bx r{rm}")));
        } else if h & 0xff00 == 0x4600 || h & 0xff00 == 0x4400 {
            // MOV / ADD (register), high registers allowed.
            let op = if h & 0xff00 == 0x4600 { "mov" } else { "add" };
            let next = if at + 4 <= end && is_code(at + 2)? { halfword(at + 2) } else { None };
            if rdn == 15 {
                decoded.indirect.push((at, format!("{op} pc, r{rm}")));
            } else if rdn == 13 && op == "mov" && next.is_some_and(|n| n & 0xfe00 == 0xbc00) {
                // Thumb1FrameLowering's epilogue restoring SP from the frame pointer right
                // before the pop: it only frees stack.
                decoded.sp_restores += 1;
            } else if rdn == 13 {
                decoded.sp_register_writes.push(at);
            }
        } else if h & 0xfe00 == 0xb400 {
            // PUSH {registers, LR?}: 4 bytes per register.
            decoded.sp_decrements += 4 * ((h & 0xff).count_ones() as usize + ((h >> 8) & 1) as usize);
        } else if h & 0xff80 == 0xb080 {
            // SUB SP, SP, #imm7 * 4.
            decoded.sp_decrements += 4 * (h & 0x7f) as usize;
        } else if (h & 0xf000 == 0xd000 && (h >> 8) & 0xf < 0xe) || h & 0xf800 == 0xe000 {
            // B<cond> (T1) or B (T2): a target outside the function is a tail call.
            let target = if h & 0xf800 == 0xe000 {
                at.wrapping_add(4).wrapping_add(sign_extend(((h & 0x7ff) as u32) << 1, 12) as u32)
            } else {
                at.wrapping_add(4).wrapping_add(sign_extend(((h & 0xff) as u32) << 1, 9) as u32)
            };
            if target < start || target >= end {
                decoded.calls.push((at, target));
            }
        }
        at += 2;
    }
    Ok(decoded)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Little-endian bytes of Thumb halfwords.
    pub(crate) fn assemble(halfwords: &[u16]) -> Vec<u8> {
        halfwords.iter().flat_map(|h| h.to_le_bytes()).collect()
    }

    fn all_code(_: u32) -> Result<bool, String> {
        Ok(true)
    }

    #[test]
    fn bl_forward_and_backward() {
        // Hand-assembled (ARMv6-M ARM A6.7.13, BL T1):
        //   0x1000: bl 0x2000  offset +0xffc = S 0, imm10 0, imm11 0x7fe, J1 = J2 = 1 -> f000 fffe
        //   0x1004: bl 0x0800  offset -0x808: S 1, imm10 0x3ff, imm11 0x3fc, J1 = J2 = 1 -> f7ff fbfc
        let code = assemble(&[0xf000, 0xfffe, 0xf7ff, 0xfbfc]);
        let d = decode(0x1000, &code, &all_code).unwrap();
        assert_eq!(d.calls, [(0x1000, 0x2000), (0x1004, 0x0800)]);
        assert_eq!(d.far_branches, 0);
        // A BL into the function itself is a far branch, not a call: bl 0x1000 from 0x1004 (-8).
        //   S 1, imm10 0x3ff, imm11 0x7fc -> f7ff fffc
        let code = assemble(&[0xbf00, 0xbf00, 0xf7ff, 0xfffc]);
        let d = decode(0x1000, &code, &all_code).unwrap();
        assert_eq!((d.calls.len(), d.far_branches), (0, 1));
    }

    #[test]
    fn push_and_sub_sp_add_up() {
        // push {r4-r7, lr} (b5f0): 5 registers = 20 B; sub sp, #12 (b083): 12 B;
        // push {r0} (b401): 4 B; add sp, #12 (b003) and pop {r4-r7, pc} (bdf0) free stack only.
        let code = assemble(&[0xb5f0, 0xb083, 0xb401, 0xb003, 0xbdf0]);
        let d = decode(0x100, &code, &all_code).unwrap();
        assert_eq!(d.sp_decrements, 36);
        assert!(d.sp_register_writes.is_empty() && d.calls.is_empty() && d.indirect.is_empty());
    }

    #[test]
    fn branches_leaving_the_function_are_tail_calls() {
        // 0x200: b 0x300 (T2, imm11 = (0x300 - 0x204) / 2 = 0x7e) -> e07e
        // 0x202: beq 0x202 (T1, cond 0, imm8 = -4 / 2 = 0xfe) -> d0fe, stays inside
        // 0x204: bx lr (4770): a return, not indirect
        let code = assemble(&[0xe07e, 0xd0fe, 0x4770]);
        let d = decode(0x200, &code, &all_code).unwrap();
        assert_eq!(d.calls, [(0x200, 0x300)]);
        assert!(d.indirect.is_empty());
    }

    #[test]
    fn indirect_control_flow_and_sp_writes_are_reported() {
        // blx r3 (4798), bx r2 (4710), mov pc, r1 (468f), mov sp, r7 (46bd) + pop {r7, pc} (bd80),
        // mov sp, r2 (4695) followed by a nop (bf00), msr msp, r0 (f380 8808).
        let code = assemble(&[0x4798, 0x4710, 0x468f, 0x46bd, 0xbd80, 0x4695, 0xbf00, 0xf380, 0x8808]);
        let d = decode(0x400, &code, &all_code).unwrap();
        let what: Vec<&str> = d.indirect.iter().map(|(_, w)| w.as_str()).collect();
        assert_eq!(what, ["blx r3", "bx r2", "mov pc, r1"]);
        assert_eq!(d.indirect[0].0, 0x400);
        assert_eq!(d.sp_restores, 1);
        assert_eq!(d.sp_register_writes, [0x40a, 0x40e]);
    }

    #[test]
    fn literal_pools_are_skipped_and_cut_instructions_rejected() {
        // A literal pool word that would decode as blx r3 (4798) and a BL: data, so ignored.
        let code = assemble(&[0x4770, 0x4798, 0xf000, 0xf800]);
        let data_from_0x102 = |at: u32| Ok(at < 0x102);
        let d = decode(0x100, &code, &data_from_0x102).unwrap();
        assert!(d.indirect.is_empty() && d.calls.is_empty());
        // The first half of a BL as the last halfword.
        let e = decode(0x100, &assemble(&[0x4770, 0xf000]), &all_code).unwrap_err();
        assert!(e.contains("cut at 0x102"), "{e}");
    }
}
