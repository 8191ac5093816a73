//! No panic is reachable on the firmware's protocol and inference paths, proven at link time: the
//! test writes a `no_std` binary for `thumbv6m-none-eabi` (RP2040's Cortex-M0+) whose entry point
//! runs `Firmware::new`, `Firmware::poll` (decoder, parser, scan pipeline, generated model,
//! command mapping, reply encoder, writer) and `actuator_command` for every bundled TinyLidarNet
//! and MLP model, fp32 and int8 (int8 in both kernel shapes), on inputs the optimiser cannot see (`black_box`). Its panic
//! handler calls a function that does not exist, so the link fails if any panic survived
//! optimisation. Built `--release` (opt-level "s" and 3, with and without LTO: what a board crate
//! would use), and for `riscv32imc-unknown-none-elf` (the ESP32-C3) with targets/esp32c3's
//! profile; the error names the undefined symbol and the function that still panics.
//!
//! Needs the targets: `rustup target add thumbv6m-none-eabi riscv32imc-unknown-none-elf` (.ci/run
//! installs them).

use std::path::Path;
use std::process::Command;

/// Every model the check links.
const MODELS: [&str; 18] = [
    // The Cortex-M0 shape `--target pico` builds (its assembly kernel on thumbv6m).
    "tinylidarnet_l_int8_m0",
    "tinylidarnet_m_int8_m0",
    "tinylidarnet_s_int8_m0",
    "mlp256_l_int8_m0",
    "mlp256_m_int8_m0",
    "mlp256_s_int8_m0",
    "tinylidarnet_l_int8",
    "tinylidarnet_m_int8",
    "tinylidarnet_s_int8",
    "tinylidarnet_l",
    "tinylidarnet_m",
    "tinylidarnet_s",
    "mlp256_l_int8",
    "mlp256_m_int8",
    "mlp256_s_int8",
    "mlp256_l",
    "mlp256_m",
    "mlp256_s",
];

/// The binary's entry point and I/O stand-ins; `{models}` and `{arms}` are filled in per model.
const MAIN: &str = r#"#![no_std]
#![no_main]

use core::hint::black_box;
use tinylidar_runtime::firmware::{embedded_io, Clock, Firmware, Model};
use tinylidar_runtime::ModelContract;

{models}

/// A timer whose readings the optimiser cannot predict.
struct Timer;
impl Clock for Timer {
    fn now_us(&mut self) -> u64 {
        black_box(0)
    }
}

/// A serial port delivering unknown bytes in unknown amounts (even more than asked for).
struct Port;
impl embedded_io::ErrorType for Port {
    type Error = embedded_io::ErrorKind;
}
impl embedded_io::Read for Port {
    fn read(&mut self, buf: &mut [u8]) -> Result<usize, Self::Error> {
        buf.iter_mut().for_each(|b| *b = black_box(0));
        if black_box(false) {
            return Err(embedded_io::ErrorKind::Other);
        }
        Ok(black_box(buf.len()))
    }
}
impl embedded_io::ReadReady for Port {
    fn read_ready(&mut self) -> Result<bool, Self::Error> {
        Ok(black_box(true))
    }
}
impl embedded_io::Write for Port {
    fn write(&mut self, buf: &[u8]) -> Result<usize, Self::Error> {
        Ok(black_box(buf.len()))
    }
    fn flush(&mut self) -> Result<(), Self::Error> {
        Ok(())
    }
}

fn run<M: Model, const MODEL_BEAMS: usize>(model: M, contract: ModelContract) -> ! {
    let contract = black_box(contract);
    let Ok(mut fw) = Firmware::<M, 1081, MODEL_BEAMS>::new(model, contract) else {
        loop {}
    };
    loop {
        let _ = fw.poll(&mut Port, &mut Timer);
        black_box(fw.actuator_command(black_box(0)));
        black_box(fw.stats());
    }
}

#[no_mangle]
pub extern "C" fn _start() -> ! {
    match black_box(0u8) {
{arms}
        _ => loop {},
    }
}

#[panic_handler]
fn panic(_: &core::panic::PanicInfo) -> ! {
    extern "Rust" {
        fn a_panic_is_reachable_on_the_firmware_path() -> !;
    }
    unsafe { a_panic_is_reachable_on_the_firmware_path() }
}
"#;

#[test]
fn no_panic_is_reachable_from_the_firmware_core() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let modules = root.join("models/generated/modules");
    let crate_dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("firmware-no-panic");
    std::fs::create_dir_all(crate_dir.join("src")).expect("temp dir");

    let (mut models, mut arms) = (String::new(), String::new());
    for (i, module) in MODELS.iter().enumerate() {
        let path = modules.join(format!("{module}.rs"));
        models.push_str(&format!(
            "#[path = {path:?}]\n#[allow(dead_code)]\nmod {module};\ntinylidar_runtime::firmware_model!(Model{i} = {module});\n"
        ));
        arms.push_str(&format!(
            "        {i} => run::<Model{i}, {{ {module}::INPUT_LEN }}>(Model{i}::new(), tinylidar_runtime::model_contract!({module})),\n"
        ));
    }
    let main = MAIN.replace("{models}", &models).replace("{arms}", &arms);
    std::fs::write(crate_dir.join("src/main.rs"), main).expect("write main.rs");

    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    // thumbv6m (the Pico, qemu-m0) at both optimisation levels; riscv32imc (the ESP32-C3) with the
    // targets/esp32c3 profile: opt-level 3, fat LTO.
    for (target, opt_level, lto) in [
        ("thumbv6m-none-eabi", "\"s\"", "true"),
        ("thumbv6m-none-eabi", "3", "false"),
        ("riscv32imc-unknown-none-elf", "3", "\"fat\""),
    ] {
        let manifest = format!(
            "[package]\nname = \"firmware-no-panic\"\nversion = \"0.0.0\"\nedition = \"2021\"\npublish = false\n\n\
             [dependencies]\ntinylidar-runtime = {{ path = {:?} }}\n\n\
             [profile.release]\npanic = \"abort\"\nopt-level = {opt_level}\nlto = {lto}\ncodegen-units = 1\n\n[workspace]\n",
            root.join("runtime").display().to_string()
        );
        std::fs::write(crate_dir.join("Cargo.toml"), manifest).expect("write Cargo.toml");
        let output = Command::new(&cargo)
            .args(["build", "--release", "--offline", "--target", target])
            .current_dir(&crate_dir)
            .env("CARGO_TARGET_DIR", crate_dir.join("target"))
            .env_remove("RUSTFLAGS")
            .output()
            .expect("cargo runs");
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert!(
            output.status.success(),
            "{target}, opt-level {opt_level}, lto {lto}: the firmware binary did not link (an undefined \
             `a_panic_is_reachable_on_the_firmware_path` means a panic is reachable; is the \
             {target} target installed?):\n{stderr}"
        );
    }
}
