//! Puts memory.x where riscv-rt's link.x finds it and passes link.x to the linker (here rather than
//! in .cargo/config.toml so that `--manifest-path` builds from another folder link too).
//!
//! It also tells the bench whether the model is int8: only an int8 module has `predict_quantized`
//! (cfg `model_int8`).

use std::path::PathBuf;

fn main() {
    let out = PathBuf::from(std::env::var_os("OUT_DIR").expect("cargo sets OUT_DIR"));
    std::fs::write(out.join("memory.x"), include_bytes!("memory.x")).expect("OUT_DIR is writable");
    println!("cargo:rustc-link-search={}", out.display());
    println!("cargo:rerun-if-changed=memory.x");
    println!("cargo:rustc-link-arg=-Tmemory.x");
    println!("cargo:rustc-link-arg=-Tlink.x");

    println!("cargo:rustc-check-cfg=cfg(model_int8)");
    println!("cargo:rerun-if-changed=src/model/model.rs");
    let model = std::fs::read_to_string("src/model/model.rs").expect("the model module is src/model/model.rs");
    if model.contains("pub fn predict_quantized(") {
        println!("cargo:rustc-cfg=model_int8");
    }
}
