//! `tinylidar-footprint`: what a firmware ELF costs on the board. Flash and static RAM by section
//! ([`Footprint`]), and a sound worst-case stack bound of Thumb (ARMv6-M, Cortex-M0+) code
//! ([`stack_bound`], [`StackAnalysis`]).
//!
//! ```no_run
//! let elf = std::path::Path::new("target/thumbv6m-none-eabi/release/firmware");
//! let footprint = tinylidar_footprint::Footprint::of_elf(elf)?;
//! println!("flash {} B (.text {} B)", footprint.flash(), footprint.section(".text"));
//! let bound = tinylidar_footprint::stack_bound(elf, "entry")?;
//! println!("stack <= {} B", bound.bytes);
//! # Ok::<(), tinylidar_footprint::Error>(())
//! ```
//!
//! The ELF is read with the `object` crate, symbols demangled with `rustc-demangle`.
//!
//! The stack bound is the maximum, over every call chain from the entry point, of the sum of
//! the frames. Frame sizes come from LLVM's `.stack_sizes` section (`-Z emit-stack-sizes`), the
//! call graph from decoding the linked code ([`thumb`]: BL, and B leaving the function as a tail
//! call), with the `$t` / `$d` mapping symbols telling code from literal pools, so the decoding
//! is exact. Functions LLVM gives no size for (precompiled compiler-builtins) are bounded by
//! their code: the sum of every SP decrement (`push`, `sub sp, #imm`), which is at least the frame
//! when the code never sets SP from a register (a frame-pointer epilogue `mov sp, rN` right
//! before its `pop` only frees stack). Indirect calls or branches, recursion, or a call target
//! that is not a function start are errors: the bound would not be sound. Interrupts are not
//! included (a Cortex-M0+ exception pushes 32 B more, plus its handler's own stack).

use std::collections::BTreeMap;
use std::fmt;
use std::path::{Path, PathBuf};

use object::{Object, ObjectSection, ObjectSymbol, SectionFlags, SectionKind};

pub mod stack;
pub mod thumb;

pub use stack::{Frame, Function, Program, StackAnalysis, StackBound};

/// What can go wrong reading or analysing a firmware image; each names the culprit.
#[derive(Debug)]
#[non_exhaustive]
pub enum Error {
    /// The file could not be read.
    Io {
        /// The file.
        path: PathBuf,
        /// The operating system's reason.
        source: std::io::Error,
    },
    /// The bytes are not an ELF `object` can read.
    Elf(object::Error),
    /// A well-formed ELF this tool does not analyse (architecture, no symbol table, ...).
    Unsupported(String),
    /// The stack bound cannot be established soundly (recursion, indirect calls, unknown frames).
    Unsound(String),
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::Io { path, source } => write!(f, "{}: {source}", path.display()),
            Error::Elf(e) => write!(f, "unreadable ELF: {e}"),
            Error::Unsupported(why) | Error::Unsound(why) => f.write_str(why),
        }
    }
}

impl std::error::Error for Error {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            Error::Io { source, .. } => Some(source),
            Error::Elf(e) => Some(e),
            _ => None,
        }
    }
}

impl From<object::Error> for Error {
    fn from(e: object::Error) -> Self {
        Error::Elf(e)
    }
}

fn read(path: &Path) -> Result<Vec<u8>, Error> {
    std::fs::read(path).map_err(|source| Error::Io { path: path.to_path_buf(), source })
}

/// One section header, as far as size accounting needs it.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Section {
    /// `.text`, `.rodata`, ...
    pub name: String,
    /// Load address.
    pub address: u64,
    /// Bytes.
    pub size: u64,
    /// `SHF_ALLOC`: part of the image at run time.
    pub alloc: bool,
    /// `SHF_WRITE`: lives in RAM.
    pub write: bool,
    /// `SHT_NOBITS` (`.bss`): takes RAM, no bytes in the file or in flash.
    pub nobits: bool,
}

/// Flash and static RAM of an image, by section.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Footprint {
    /// Every section, in header order.
    pub sections: Vec<Section>,
}

impl Footprint {
    /// Reads the section headers of the ELF at `path` (any architecture).
    pub fn of_elf(path: &Path) -> Result<Footprint, Error> {
        Footprint::parse(&read(path)?)
    }

    /// Reads the section headers of an ELF in memory.
    pub fn parse(data: &[u8]) -> Result<Footprint, Error> {
        Ok(Footprint { sections: sections(&object::File::parse(data)?) })
    }

    /// Flash: every allocated section with contents (`.text`, `.rodata`, `.ARM.exidx`, the
    /// `.data` image).
    pub fn flash(&self) -> u64 {
        self.sections.iter().filter(|s| s.alloc && !s.nobits).map(|s| s.size).sum()
    }

    /// Static RAM: every allocated writable section (`.data`, `.bss`).
    pub fn ram(&self) -> u64 {
        self.sections.iter().filter(|s| s.alloc && s.write).map(|s| s.size).sum()
    }

    /// Size of the section called `name`, 0 if there is none.
    pub fn section(&self, name: &str) -> u64 {
        self.sections.iter().find(|s| s.name == name).map_or(0, |s| s.size)
    }
}

fn sections(file: &object::File<'_>) -> Vec<Section> {
    const SHF_WRITE: u64 = object::elf::SHF_WRITE as u64;
    const SHF_ALLOC: u64 = object::elf::SHF_ALLOC as u64;
    file.sections()
        .map(|s| {
            let flags = match s.flags() {
                SectionFlags::Elf { sh_flags } => sh_flags,
                _ => 0,
            };
            Section {
                name: s.name().unwrap_or("").to_string(),
                address: s.address(),
                size: s.size(),
                alloc: flags & SHF_ALLOC != 0,
                write: flags & SHF_WRITE != 0,
                nobits: s.kind() == SectionKind::UninitializedData || s.kind() == SectionKind::UninitializedTls,
            }
        })
        .collect()
}

/// A linked 32-bit ARM (Thumb) firmware: its sections, the functions and data symbols, and the
/// [`Program`] the stack analysis decodes.
#[derive(Debug, Clone)]
pub struct Firmware {
    /// Flash and RAM by section.
    pub footprint: Footprint,
    /// Code, functions, mapping symbols and LLVM frame sizes.
    pub program: Program,
    /// (demangled name, size) of every sized symbol in `.rodata`.
    pub rodata_symbols: Vec<(String, u64)>,
}

impl Firmware {
    /// Reads the ELF at `path`.
    pub fn of_elf(path: &Path) -> Result<Firmware, Error> {
        Firmware::parse(&read(path)?)
            .map_err(|e| match e {
                Error::Unsupported(why) => Error::Unsupported(format!("{}: {why}", path.display())),
                other => other,
            })
    }

    /// Reads an ELF in memory: it must be 32-bit little-endian ARM with a symbol table.
    pub fn parse(data: &[u8]) -> Result<Firmware, Error> {
        let file = object::File::parse(data)?;
        if file.architecture() != object::Architecture::Arm || file.is_64() || !file.is_little_endian() {
            return Err(Error::Unsupported(format!("not a 32-bit little-endian ARM ELF ({:?})", file.architecture())));
        }
        if file.symbols().next().is_none() {
            return Err(Error::Unsupported("no symbol table (stripped?)".into()));
        }
        let text = file.section_by_name(".text").map(|s| s.index());
        let rodata = file.section_by_name(".rodata").map(|s| s.index());
        let mut functions: BTreeMap<u32, Function> = BTreeMap::new();
        let mut mapping = Vec::new();
        let mut rodata_symbols = Vec::new();
        for symbol in file.symbols() {
            let Ok(raw) = symbol.name() else { continue };
            let section = symbol.section_index();
            // 32-bit ELF: values and sizes fit in u32.
            let (value, size) = (symbol.address() as u32, symbol.size() as u32);
            if section.is_some() && section == text {
                match raw.split('.').next() {
                    Some("$t") => mapping.push((value, true)),
                    Some("$d") => mapping.push((value, false)),
                    _ => {}
                }
                if symbol.kind() == object::SymbolKind::Text {
                    // The Thumb bit is set in function symbols; aliases are merged.
                    let address = value & !1;
                    let name = demangle(raw);
                    let entry = functions.entry(address).or_insert(Function { address, size, name: name.clone() });
                    entry.size = entry.size.max(size);
                    if !entry.name.contains(&name) {
                        entry.name = format!("{} = {name}", entry.name);
                    }
                }
            } else if section.is_some() && section == rodata && size > 0 {
                rodata_symbols.push((demangle(raw), u64::from(size)));
            }
        }
        mapping.sort_unstable();
        let mut code = Vec::new();
        for s in file.sections() {
            let alloc = matches!(s.flags(), SectionFlags::Elf { sh_flags } if sh_flags & object::elf::SHF_ALLOC as u64 != 0);
            if alloc && s.kind() != SectionKind::UninitializedData {
                code.push((s.address() as u32, s.data()?.to_vec()));
            }
        }
        let llvm_frames = match file.section_by_name(".stack_sizes") {
            Some(s) => Some(stack_sizes(s.data()?).ok_or_else(|| Error::Unsupported("truncated .stack_sizes section".into()))?),
            None => None,
        };
        Ok(Firmware {
            footprint: Footprint { sections: sections(&file) },
            program: Program { functions, mapping, code, llvm_frames },
            rodata_symbols,
        })
    }
}

/// LLVM's frame sizes: `.stack_sizes` is (u32 function address, ULEB128 bytes) pairs. `None` if
/// an entry is cut off.
fn stack_sizes(bytes: &[u8]) -> Option<BTreeMap<u32, usize>> {
    let mut sizes = BTreeMap::new();
    let mut rest = bytes;
    while let Some((address, tail)) = rest.split_first_chunk::<4>() {
        let address = u32::from_le_bytes(*address) & !1;
        let (mut value, mut shift, mut used) = (0usize, 0u32, 0);
        loop {
            let byte = *tail.get(used)?;
            used += 1;
            value |= usize::from(byte & 0x7f).checked_shl(shift)?;
            shift += 7;
            if byte & 0x80 == 0 {
                break;
            }
        }
        rest = &tail[used..];
        // Entries of functions the linker discarded keep address 0.
        if address != 0 {
            sizes.insert(address, value);
        }
    }
    Some(sizes)
}

/// Demangles a Rust symbol (legacy or v0; the hash and any `.llvm.` suffix dropped); anything else
/// is returned as it is.
pub fn demangle(symbol: &str) -> String {
    format!("{:#}", rustc_demangle::demangle(symbol))
}

/// The worst-case stack of one call of `entry_symbol` in the firmware ELF at `path`, and its
/// deepest chain. See the crate documentation for what makes it sound and what fails.
pub fn stack_bound(path: &Path, entry_symbol: &str) -> Result<StackBound, Error> {
    let firmware = Firmware::of_elf(path)?;
    StackAnalysis::new(&firmware.program, entry_symbol)?.bound(&firmware.program, entry_symbol)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn section(name: &str, size: u64, alloc: bool, write: bool, nobits: bool) -> Section {
        Section { name: name.into(), address: 0, size, alloc, write, nobits }
    }

    #[test]
    fn flash_counts_allocated_contents_and_ram_the_writable_sections() {
        let footprint = Footprint {
            sections: vec![
                section(".text", 5000, true, false, false),
                section(".rodata", 225_000, true, false, false),
                section(".ARM.exidx", 16, true, false, false),
                section(".data", 8, true, true, false),
                section(".bss", 7_500, true, true, true),
                section(".stack_sizes", 300, false, false, false),
                section(".symtab", 4000, false, false, false),
            ],
        };
        // .text + .rodata + .ARM.exidx + the .data image: 5000 + 225000 + 16 + 8.
        assert_eq!(footprint.flash(), 230_024);
        // .data + .bss.
        assert_eq!(footprint.ram(), 7_508);
        assert_eq!(footprint.section(".rodata"), 225_000);
        assert_eq!(footprint.section(".nothing"), 0);
    }

    #[test]
    fn reads_a_real_elf_and_refuses_to_analyse_a_non_arm_one() {
        // This test binary itself: a host ELF with code.
        let exe = std::env::current_exe().unwrap();
        let footprint = Footprint::of_elf(&exe).unwrap();
        let text = footprint.section(".text");
        assert!(text > 1000, "{footprint:?}");
        assert!(footprint.flash() > text);
        let e = Firmware::of_elf(&exe).unwrap_err().to_string();
        assert!(e.contains("not a 32-bit little-endian ARM ELF") && e.contains(&exe.display().to_string()), "{e}");
        let e = Footprint::of_elf(Path::new("/no/such/firmware")).unwrap_err().to_string();
        assert!(e.contains("/no/such/firmware"), "{e}");
        assert!(matches!(Footprint::parse(b"\x7fELF not really"), Err(Error::Elf(_))));
    }

    #[test]
    fn stack_sizes_are_address_uleb128_pairs() {
        // 0x10000101 (Thumb bit) -> 24; 0 (discarded) -> 8; 0x10000200 -> 300 = 0xac 0x02.
        let bytes = [0x01, 0x01, 0x00, 0x10, 24, 0, 0, 0, 0, 8, 0x00, 0x02, 0x00, 0x10, 0xac, 0x02];
        let sizes = stack_sizes(&bytes).unwrap();
        assert_eq!(sizes.into_iter().collect::<Vec<_>>(), [(0x1000_0100, 24), (0x1000_0200, 300)]);
        assert_eq!(stack_sizes(&bytes[..15]), None);
    }

    #[test]
    fn demangles_v0_and_legacy_symbols() {
        assert_eq!(demangle("_RNvCs1234_7mycrate3foo"), "mycrate::foo");
        assert_eq!(demangle("_ZN7mycrate3foo17h0123456789abcdefE"), "mycrate::foo");
        assert_eq!(demangle("_RNvCs1234_7mycrate3foo.llvm.1234"), "mycrate::foo");
        assert_eq!(demangle("__aeabi_memcpy"), "__aeabi_memcpy");
        assert_eq!(demangle("entry"), "entry");
    }
}
