//! The generated modules (fp32 and int8) build as a `no_std` library for `thumbv6m-none-eabi` (RP2040's Cortex-M0+),
//! with `#![forbid(unsafe_code)]`. The test writes a small crate around the committed generated
//! modules (`models/generated/modules/`) and runs `cargo build --target thumbv6m-none-eabi --release` on it.
//!
//! Needs the target: `rustup target add thumbv6m-none-eabi` (.ci/run installs it). Without it the
//! test fails and says so.

use std::path::Path;
use std::process::Command;

#[test]
fn generated_modules_build_for_thumbv6m() {
    let modules = Path::new(env!("CARGO_MANIFEST_DIR")).join("models/generated/modules");
    let crate_dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("thumbv6m-models");
    let src = crate_dir.join("src");
    std::fs::create_dir_all(&src).expect("temp dir");
    std::fs::write(
        crate_dir.join("Cargo.toml"),
        "[package]\nname = \"thumbv6m-models\"\nversion = \"0.0.0\"\nedition = \"2021\"\npublish = false\n\n[lib]\npath = \"src/lib.rs\"\n\n[workspace]\n",
    )
    .expect("write Cargo.toml");
    let mut lib = String::from("#![no_std]\n#![forbid(unsafe_code)]\n");
    for model in ["tinylidarnet_l", "tinylidarnet_s", "mlp256_s", "tiny_cnn", "tinylidarnet_l_int8", "tinylidarnet_s_int8", "mlp256_s_int8", "tiny_cnn_int8"] {
        lib.push_str(&format!("#[path = {:?}]\npub mod {model};\n", modules.join(format!("{model}.rs")).display().to_string()));
    }
    std::fs::write(src.join("lib.rs"), lib).expect("write lib.rs");
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let output = Command::new(cargo)
        .args(["build", "--release", "--offline", "--target", "thumbv6m-none-eabi"])
        .current_dir(&crate_dir)
        .env("CARGO_TARGET_DIR", crate_dir.join("target"))
        .env_remove("RUSTFLAGS")
        .output()
        .expect("cargo runs");
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(
        output.status.success(),
        "thumbv6m build failed (is the target installed? `rustup target add thumbv6m-none-eabi`):\n{stderr}"
    );
    assert!(!stderr.contains("warning"), "the generated code builds without warnings:\n{stderr}");
}
