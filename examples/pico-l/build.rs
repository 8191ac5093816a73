//! Puts memory.x (the Pico's memory map) where the linker finds it: cortex-m-rt's link.x does
//! `INCLUDE memory.x`, and the crate's own folder is not on the linker's search path in every
//! build (a workspace, a different working directory). Relinks when memory.x changes.

use std::path::PathBuf;

fn main() {
    let out = PathBuf::from(std::env::var_os("OUT_DIR").expect("cargo sets OUT_DIR for build scripts"));
    std::fs::write(out.join("memory.x"), include_bytes!("memory.x")).expect("OUT_DIR is writable");
    println!("cargo:rustc-link-search={}", out.display());
    println!("cargo:rerun-if-changed=memory.x");
    println!("cargo:rerun-if-changed=build.rs");
}
