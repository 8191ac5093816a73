//! The worst-case stack bound over the call graph of a decoded [`Program`].

use std::collections::BTreeMap;

use crate::thumb;
use crate::Error;

/// A function symbol: start address (Thumb bit cleared), size, demangled name (aliases joined
/// with ` = `).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Function {
    /// Start address.
    pub address: u32,
    /// Bytes of code (and literal pools).
    pub size: u32,
    /// Demangled name.
    pub name: String,
}

/// What the stack analysis reads: the functions, the bytes of the image, the mapping symbols
/// and LLVM's frame sizes. [`crate::Firmware`] fills it from an ELF.
#[derive(Debug, Clone, Default)]
pub struct Program {
    /// Every function in `.text`, by start address.
    pub functions: BTreeMap<u32, Function>,
    /// `$t` / `$d` mapping symbols in `.text`: (address, is code), sorted by address.
    pub mapping: Vec<(u32, bool)>,
    /// (load address, bytes) of every allocated section with contents.
    pub code: Vec<(u32, Vec<u8>)>,
    /// LLVM's frame size per function start (`.stack_sizes`), if the image has the section.
    pub llvm_frames: Option<BTreeMap<u32, usize>>,
}

impl Program {
    /// The function called `name` (or having it as an alias).
    pub fn function(&self, name: &str) -> Option<&Function> {
        self.functions.values().find(|f| f.name == name || f.name.split(" = ").any(|n| n == name))
    }

    /// The bytes `[address, address + len)` if one section holds them all.
    pub fn bytes_at(&self, address: u32, len: u32) -> Option<&[u8]> {
        self.code.iter().find_map(|(start, bytes)| {
            let from = usize::try_from(address.checked_sub(*start)?).ok()?;
            bytes.get(from..from.checked_add(len as usize)?)
        })
    }

    /// Whether `address` is code, by the last mapping symbol at or before it.
    fn is_code(&self, address: u32, function: &str) -> Result<bool, String> {
        let i = self.mapping.partition_point(|&(a, _)| a <= address);
        match i.checked_sub(1).and_then(|i| self.mapping.get(i)) {
            Some(&(_, code)) => Ok(code),
            None => Err(format!("{function}: no $t/$d mapping symbol before {address:#x}: cannot tell code from data")),
        }
    }

    /// Decodes one function's code.
    pub fn decode(&self, function: &Function) -> Result<thumb::Decoded, Error> {
        let code = self
            .bytes_at(function.address, function.size)
            .ok_or_else(|| Error::Unsound(format!("{}: code not in the image", function.name)))?;
        thumb::decode(function.address, code, &|at| self.is_code(at, &function.name))
            .map_err(|e| Error::Unsound(if e.starts_with(&function.name) { e } else { format!("{}: {e}", function.name) }))
    }
}

/// The frame of one reachable function.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Frame {
    /// From `.stack_sizes`.
    pub llvm: Option<usize>,
    /// Sum of the SP decrements in the code, if SP is never set from a register.
    pub prologue: Option<usize>,
    /// Functions it calls (tail calls included), by start address.
    pub callees: Vec<u32>,
}

impl Frame {
    /// The frame used for the bound: LLVM's size, else the prologue bound.
    pub fn bytes(&self) -> usize {
        // StackAnalysis::new admits only frames with one of the two.
        self.llvm.or(self.prologue).unwrap_or(0)
    }
}

/// A bound and the chain that reaches it.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct StackBound {
    /// Worst-case stack of one call, bytes.
    pub bytes: usize,
    /// (function, its frame) from the root down the deepest chain.
    pub chain: Vec<(String, usize)>,
}

/// The call graph below an entry point with every function's frame.
#[derive(Debug, Clone)]
pub struct StackAnalysis {
    /// Every function reachable from the entry point, by start address.
    pub frames: BTreeMap<u32, Frame>,
    /// What the analysis noticed and accepted (far branches, frame-pointer epilogues, ...), by
    /// function address.
    pub notes: Vec<(u32, String)>,
}

impl StackAnalysis {
    /// Decodes every function reachable from `entry`; fails on what would make a bound unsound.
    pub fn new(program: &Program, entry: &str) -> Result<StackAnalysis, Error> {
        let llvm = program.llvm_frames.as_ref().ok_or_else(|| {
            Error::Unsound("the ELF has no .stack_sizes section: -Z emit-stack-sizes did not apply, so there is no stack bound".into())
        })?;
        if program.mapping.is_empty() {
            return Err(Error::Unsound("no $t/$d mapping symbols in .text: cannot tell code from literal pools".into()));
        }
        let entry = program.function(entry).ok_or_else(|| Error::Unsound(format!("no `{entry}` function")))?.address;
        let mut frames = BTreeMap::new();
        let mut notes = Vec::new();
        let mut work = vec![entry];
        while let Some(address) = work.pop() {
            if frames.contains_key(&address) {
                continue;
            }
            let Some(function) = program.functions.get(&address) else { continue };
            let decoded = program.decode(function)?;
            if let Some((at, what)) = decoded.indirect.first() {
                return Err(Error::Unsound(format!(
                    "indirect control flow `{what}` at {at:#x} in {}: the call graph is not known",
                    function.name
                )));
            }
            let mut callees = Vec::new();
            for &(at, target) in &decoded.calls {
                if !program.functions.contains_key(&target) {
                    return Err(Error::Unsound(format!(
                        "{} calls {target:#x} at {at:#x}, which is not a function start",
                        function.name
                    )));
                }
                if !callees.contains(&target) {
                    callees.push(target);
                    work.push(target);
                }
            }
            let prologue = decoded.sp_register_writes.is_empty().then_some(decoded.sp_decrements);
            let llvm = llvm.get(&address).copied();
            if llvm.is_none() && prologue.is_none() {
                return Err(Error::Unsound(format!(
                    "{} has no LLVM stack size and sets SP from a register at {:#x?}: its frame is not known",
                    function.name, decoded.sp_register_writes
                )));
            }
            if !decoded.sp_register_writes.is_empty() {
                notes.push((address, format!("{} sets SP from a register; its LLVM frame size is used", function.name)));
            }
            if decoded.far_branches > 0 {
                notes.push((
                    address,
                    format!("{}: {} BL far branches inside the function (not calls)", function.name, decoded.far_branches),
                ));
            }
            if decoded.sp_restores > 0 {
                notes.push((
                    address,
                    format!("{}: {} frame-pointer epilogues `mov sp, rN; pop`", function.name, decoded.sp_restores),
                ));
            }
            frames.insert(address, Frame { llvm, prologue, callees });
        }
        Ok(StackAnalysis { frames, notes })
    }

    /// Worst-case stack from the function called `root` (reachable from the analysis' entry):
    /// the maximum over call chains of the sum of their frames.
    pub fn bound(&self, program: &Program, root: &str) -> Result<StackBound, Error> {
        let root = program.function(root).ok_or_else(|| Error::Unsound(format!("no function {root}")))?.address;
        if !self.frames.contains_key(&root) {
            return Err(Error::Unsound("not reachable from entry".into()));
        }
        let mut memo: BTreeMap<u32, (usize, Option<u32>)> = BTreeMap::new();
        let mut active = Vec::new();
        let bytes = self.deepest(program, root, &mut memo, &mut active)?;
        let mut chain = Vec::new();
        let mut at = Some(root);
        while let Some(address) = at {
            chain.push((name(program, address), self.frames.get(&address).map_or(0, Frame::bytes)));
            at = memo.get(&address).and_then(|&(_, next)| next);
        }
        Ok(StackBound { bytes, chain })
    }

    fn deepest(
        &self,
        program: &Program,
        address: u32,
        memo: &mut BTreeMap<u32, (usize, Option<u32>)>,
        active: &mut Vec<u32>,
    ) -> Result<usize, Error> {
        if let Some(&(bytes, _)) = memo.get(&address) {
            return Ok(bytes);
        }
        if let Some(i) = active.iter().position(|&a| a == address) {
            let cycle: Vec<String> = active[i..].iter().map(|&a| name(program, a)).collect();
            return Err(Error::Unsound(format!("recursion: {} -> {}", cycle.join(" -> "), name(program, address))));
        }
        let frame = self.frames.get(&address).ok_or_else(|| Error::Unsound(format!("{address:#x} was not analysed")))?;
        active.push(address);
        let mut best = (0, None);
        for &callee in &frame.callees {
            let bytes = self.deepest(program, callee, memo, active)?;
            if bytes > best.0 || best.1.is_none() {
                best = (bytes, Some(callee));
            }
        }
        active.pop();
        let total = frame.bytes() + best.0;
        memo.insert(address, (total, best.1));
        Ok(total)
    }
}

fn name(program: &Program, address: u32) -> String {
    program.functions.get(&address).map_or_else(|| format!("{address:#x}"), |f| f.name.clone())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn assemble(halfwords: &[u16]) -> Vec<u8> {
        halfwords.iter().flat_map(|h| h.to_le_bytes()).collect()
    }

    /// A program of functions laid out from 0x1000 on, each `(name, halfwords)`, all code.
    fn program(functions: &[(&str, &[u16])], llvm: &[(&str, usize)]) -> Program {
        let mut p = Program { mapping: vec![(0x1000, true)], ..Program::default() };
        let (mut address, mut bytes) = (0x1000u32, Vec::new());
        for (name, code) in functions {
            let code = assemble(code);
            p.functions.insert(address, Function { address, size: code.len() as u32, name: name.to_string() });
            address += code.len() as u32;
            bytes.extend(code);
        }
        p.code.push((0x1000, bytes));
        let by_name = |n: &str| p.functions.values().find(|f| f.name == n).unwrap().address;
        p.llvm_frames = Some(llvm.iter().map(|&(n, size)| (by_name(n), size)).collect());
        p
    }

    // Hand-assembled Thumb (ARMv6-M ARM A6.7), offsets from the layout in `program`:
    const PUSH_R4_LR: u16 = 0xb510; // push {r4, lr}: 8 B
    const POP_R4_PC: u16 = 0xbd10;
    const SUB_SP_16: u16 = 0xb084; // sub sp, #16
    const ADD_SP_16: u16 = 0xb004;
    const BX_LR: u16 = 0x4770;
    const NOP: u16 = 0xbf00;

    #[test]
    fn bound_is_the_deepest_chain() {
        // entry 0x1000: push; bl leaf_a; bl mid; pop                  -> LLVM says 8 B
        // leaf_a 0x100c: sub sp, #16; add sp, #16; bx lr             -> 16 B (prologue bound)
        // mid 0x1012: push; bl leaf_a; pop                           -> LLVM says 24 B
        // bl 0x100c from 0x1002: +6 -> f000 f803; bl 0x1012 from 0x1006: +8 -> f000 f804;
        // bl 0x100c from 0x1014: -12 -> f7ff fffa.
        let p = program(
            &[
                ("entry", &[PUSH_R4_LR, 0xf000, 0xf803, 0xf000, 0xf804, POP_R4_PC]),
                ("leaf_a", &[SUB_SP_16, ADD_SP_16, BX_LR]),
                ("mid", &[PUSH_R4_LR, 0xf7ff, 0xfffa, POP_R4_PC]),
            ],
            &[("entry", 8), ("mid", 24)],
        );
        let analysis = StackAnalysis::new(&p, "entry").unwrap();
        assert_eq!(analysis.frames[&0x100c], Frame { llvm: None, prologue: Some(16), callees: vec![] });
        assert_eq!(analysis.frames[&0x1012].llvm, Some(24));
        assert_eq!(analysis.frames[&0x1012].prologue, Some(8));
        // entry -> mid -> leaf_a = 8 + 24 + 16 = 48, deeper than entry -> leaf_a = 24.
        let bound = analysis.bound(&p, "entry").unwrap();
        assert_eq!(bound.bytes, 48);
        let chain: Vec<(&str, usize)> = bound.chain.iter().map(|(n, b)| (n.as_str(), *b)).collect();
        assert_eq!(chain, [("entry", 8), ("mid", 24), ("leaf_a", 16)]);
        assert_eq!(analysis.bound(&p, "mid").unwrap().bytes, 40);
    }

    #[test]
    fn recursion_is_rejected() {
        // a 0x1000: push; bl b (0x1006 from 0x1002: +0 -> f000 f800)
        // b 0x1006: push; bl a (0x1000 from 0x1008: -12 -> f7ff fffa)
        let p = program(
            &[("a", &[PUSH_R4_LR, 0xf000, 0xf800]), ("b", &[PUSH_R4_LR, 0xf7ff, 0xfffa])],
            &[("a", 8), ("b", 8)],
        );
        let analysis = StackAnalysis::new(&p, "a").unwrap();
        let e = analysis.bound(&p, "a").unwrap_err().to_string();
        assert_eq!(e, "recursion: a -> b -> a");
    }

    #[test]
    fn indirect_calls_and_unknown_frames_are_rejected() {
        // blx r3 (4798) in the callee of entry (bl +2 from 0x1002: f000 f801 -> 0x1008).
        let p = program(&[("entry", &[PUSH_R4_LR, 0xf000, 0xf801, POP_R4_PC]), ("f", &[PUSH_R4_LR, 0x4798, POP_R4_PC])], &[]);
        let e = StackAnalysis::new(&p, "entry").unwrap_err().to_string();
        assert!(e.contains("indirect control flow `blx r3` at 0x100a in f"), "{e}");
        // mov sp, r2 (4695) then a nop: SP from a register, no LLVM size: the frame is unknown.
        let p = program(&[("entry", &[0x4695, NOP, BX_LR])], &[]);
        let e = StackAnalysis::new(&p, "entry").unwrap_err().to_string();
        assert!(e.contains("entry has no LLVM stack size and sets SP from a register"), "{e}");
        // ... which LLVM's size makes known.
        let p = program(&[("entry", &[0x4695, NOP, BX_LR])], &[("entry", 32)]);
        let analysis = StackAnalysis::new(&p, "entry").unwrap();
        assert_eq!(analysis.bound(&p, "entry").unwrap().bytes, 32);
        assert_eq!(analysis.notes.len(), 1);
        // A call into the middle of a function (bl +2 from 0x1000 -> 0x1006, inside `g` at 0x1004).
        let p = program(&[("entry", &[0xf000, 0xf801]), ("g", &[NOP, NOP, BX_LR])], &[]);
        let e = StackAnalysis::new(&p, "entry").unwrap_err().to_string();
        assert!(e.contains("calls 0x1006 at 0x1000, which is not a function start"), "{e}");
        // No .stack_sizes at all.
        let mut p = program(&[("entry", &[BX_LR])], &[]);
        p.llvm_frames = None;
        assert!(StackAnalysis::new(&p, "entry").unwrap_err().to_string().contains(".stack_sizes"));
    }
}
