//! What the QEMU end-to-end tests (tests/qemu_m0.rs, tests/qemu_rv32.rs) share: a [`Board`] is a
//! target template plus how QEMU runs it (the per-architecture differences, as data); the checks
//! are the same for every board.
//!
//! - [`s_int8_matches_the_reference_and_drops_broken_frames`]: TinyLidarNet S, compiled to int8 as
//!   the CLI compiles it and emitted with `--target <board>`: all 400 recorded scans, every reply
//!   bit for bit the one the firmware core gives on the host with the compiler's int8 reference
//!   interpreter; then a corrupted and a truncated frame get no reply and are counted in the board's
//!   Stats, and the link still works; then, with no scans sent, the board's actuator state
//!   (GetActuator) keeps the last command while it is within the scan timeout and is neutral with
//!   SCAN_TIMEOUT after it (the fail-safe, on the board's own clock).
//! - [`l_int8_matches_the_host_module`]: TinyLidarNet L int8 (its committed generated module,
//!   emitted the same way): as many scans as fit a time budget, checked against the firmware core
//!   on the host running the workspace's host build of the same module.
//!
//! The firmware crates are release builds (opt-level 3, fat LTO): they link only if no panic path
//! is reachable (runtime/panic-never), so these builds are also that proof. Built with `--offline`
//! (.ci/run fetches the templates' dependencies) in one target folder per board, so the board's
//! dependencies compile once; the builds are serialised and each ELF is copied out of it. QEMU must
//! be installed: the tests fail, naming the package, if it is not.

use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::sync::Mutex;
use std::time::{Duration, Instant};

use tinylidar_compile::hil::{self, HilOptions, HostReference, Link};
use tinylidar_compile::{check, codegen, emit, plan, quantize, Quantization};
use tinylidar_runtime::firmware::protocol::{fail_safe_code, DeviceMessage, HostMessage, Stats};
use tinylidar_runtime::Command as DriveCommand;

const RECORDING: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/models/data/recorded_scans.mcap");

/// A target template and the QEMU that runs its firmware with the UART on stdin/stdout.
pub struct Board {
    /// The template: `targets/<target>/`, emitted with `--target <target>`.
    pub target: &'static str,
    /// The Rust target triple its .cargo/config.toml selects.
    pub triple: &'static str,
    /// The firmware binary's name.
    pub firmware: &'static str,
    /// The QEMU binary and the Debian package that has it.
    pub qemu: &'static str,
    pub qemu_package: &'static str,
    /// QEMU's arguments before `-kernel ELF`: the machine, `-icount shift=0`, the UART on stdio.
    pub qemu_args: &'static [&'static str],
}

/// Serialises the builds of a board's crates: they share a target folder and the ELF's path in it.
static BUILD: Mutex<()> = Mutex::new(());

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

fn recording() -> tinylidar_scans::Recording {
    tinylidar_scans::open(RECORDING).and_then(|bag| bag.read_scans(None, |_, _| {})).expect("bundled recording")
}

/// QEMU running a firmware, killed on drop (so on every exit path, a failed assertion included).
pub struct Qemu(Child);

impl Drop for Qemu {
    fn drop(&mut self) {
        let _ = self.0.kill();
        let _ = self.0.wait();
    }
}

impl Board {
    fn require_qemu(&self) {
        let found = Command::new(self.qemu).arg("--version").output().is_ok_and(|o| o.status.success());
        assert!(found, "{} is not installed: `apt-get install {}` (Debian/Ubuntu; .ci/run does this)", self.qemu, self.qemu_package);
    }

    /// Emits `module` (compiled from `model`) as this board's crate in a fresh folder.
    fn emit(&self, module: &codegen::Module, model: &Path, name: &str) -> PathBuf {
        let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("emitted-{}-{name}", self.target));
        let _ = std::fs::remove_dir_all(&dir);
        let spec = emit::target::TargetSpec { target: self.target, source_tree: root(), model };
        emit::target::emit_crate(&spec, module, &dir).unwrap_or_else(|e| panic!("emits the {} crate: {e}", self.target));
        dir
    }

    /// Builds the firmware of the crate in `dir` (release, offline) and returns a copy of its ELF
    /// beside the crate.
    fn build_firmware(&self, dir: &Path) -> PathBuf {
        let _lock = BUILD.lock().unwrap_or_else(|e| e.into_inner());
        let built = self.build_bin(dir, self.firmware);
        let elf = dir.with_extension("elf");
        std::fs::copy(built, &elf).expect("the ELF is there");
        elf
    }

    /// Builds binary `bin` of the crate in `dir` (release, offline) in the board's target folder
    /// and returns its ELF there. The caller holds [`BUILD`].
    fn build_bin(&self, dir: &Path, bin: &str) -> PathBuf {
        let target_dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("{}-build", self.target));
        let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
        let started = Instant::now();
        // From the crate's folder: its .cargo/config.toml selects the target triple.
        let build = Command::new(cargo)
            .args(["build", "--release", "--quiet", "--offline", "--bin", bin])
            .current_dir(dir)
            .env("CARGO_TARGET_DIR", &target_dir)
            .env_remove("RUSTFLAGS")
            .env_remove("CARGO_ENCODED_RUSTFLAGS")
            .env_remove("CARGO_BUILD_TARGET")
            .output()
            .expect("cargo runs");
        let stderr = String::from_utf8_lossy(&build.stderr);
        assert!(
            build.status.success(),
            "building {} failed (`tinylidar_panic_is_reachable` undefined = a panic path survives; see runtime/panic-never; \
             a missing target: `rustup target add {}`):\n{stderr}",
            dir.display(),
            self.triple
        );
        assert!(!stderr.contains("warning"), "builds without warnings:\n{stderr}");
        eprintln!("{}: built {} of {} in {:.1?}", self.target, bin, dir.display(), started.elapsed());
        target_dir.join(self.triple).join("release").join(bin)
    }

    /// Starts the firmware under QEMU with the UART on a pipe, and the link to it.
    fn start(&self, elf: &Path) -> (Qemu, Link) {
        let mut child = Command::new(self.qemu)
            .args(self.qemu_args)
            .arg("-kernel")
            .arg(elf)
            .stdin(Stdio::piped())
            .stdout(Stdio::piped())
            .stderr(Stdio::inherit())
            .spawn()
            .unwrap_or_else(|e| panic!("{} starts: {e}", self.qemu));
        let (stdout, stdin) = (child.stdout.take().expect("piped"), child.stdin.take().expect("piped"));
        (Qemu(child), Link::new(stdout, stdin))
    }
}

fn drops(s: &Stats) -> u32 {
    s.bad_crc + s.bad_cobs + s.too_long + s.bad_version + s.unknown_type + s.bad_length
}

/// The S check (see the module docs).
pub fn s_int8_matches_the_reference_and_drops_broken_frames(board: &Board) {
    board.require_qemu();
    // Compiled as `tinylidar-compile models/tinylidarnet_s.onnx --target <board>` compiles it
    // (calibration on the bundled scans, `best`).
    let model = root().join("models/tinylidarnet_s.onnx");
    let graph = tinylidar_compile::import::import_path(&model).expect("imports");
    let recording = recording();
    let inputs = check::model_inputs(&recording, &graph.metadata).expect("preprocess");
    let calibrate = Quantization::Calibrate { scans: &inputs, choice: quantize::Choice::Best, source: "bundled recorded scans", progress: &mut |_, _| {} };
    let options = codegen::Options::named("model").with_kernels(codegen::Kernels::for_target(board.target));
    let compiled = tinylidar_compile::compile(graph, calibrate, &options).expect("int8");
    let dir = board.emit(&compiled.module, &model, "tinylidarnet_s");
    let elf = board.build_firmware(&dir);
    let plan::Plan::Int8(plan) = compiled.plan else { panic!("int8 plan") };
    let contract = plan.graph.metadata.contract();
    let host = HostReference::new(plan.graph, &compiled.module.weights).expect("host model");

    let (_qemu, mut link) = board.start(&elf);
    let options = HilOptions::default();
    let result = tinylidar_compile::with_host_firmware!(host, contract, |firmware| check_s(&mut link, firmware, &recording, &options));
    result.expect("the hil run");
}

/// The S run: all scans, then the broken frames, then the fail-safe.
fn check_s<M: tinylidar_runtime::firmware::Model, const N: usize>(
    link: &mut Link,
    firmware: &mut tinylidar_runtime::firmware::Firmware<M, { hil::SENSOR_BEAMS }, N>,
    recording: &tinylidar_scans::Recording,
    options: &HilOptions,
) -> Result<(), hil::HilError> {
    let timeout = options.reply_timeout;
    let started = Instant::now();
    let report = hil::run(link, firmware, &recording.scans, options)?;
    eprintln!("S int8: {} scans in {:.1?}", report.scans, started.elapsed());
    assert_eq!(report.scans, recording.scans.len(), "every scan answered");
    assert!(report.mismatches.is_empty(), "replies differ from the host: {:#?}", &report.mismatches[..report.mismatches.len().min(3)]);
    assert_eq!(report.identical, 400);
    assert_eq!(report.stats.inferences, 400, "{:?}", report.stats);
    assert_eq!((drops(&report.stats), report.stats.scans_rejected), (0, 0), "{:?}", report.stats);
    assert!(report.inference_us.iter().all(|&us| us > 0), "inference time is measured");
    println!("{}", report.latency_table(Some(0)));

    // A corrupted frame (one byte changed, not into a delimiter) and a truncated one (its
    // second half lost; the next frame's leading delimiter ends it) get no reply and are
    // counted; the scan after them is answered as the host answers it.
    let mut corrupted = hil::scan_frame(1000, &recording.scans[0])?;
    let middle = corrupted.len() / 2;
    corrupted[middle] = if corrupted[middle] == 0x01 { 0x02 } else { corrupted[middle] ^ 0x01 };
    let truncated = hil::scan_frame(1001, &recording.scans[1])?;
    let truncated = &truncated[..truncated.len() / 2];
    let good = hil::scan_frame(1002, &recording.scans[2])?;
    link.send(&corrupted)?;
    link.send(truncated)?;
    link.send(&good)?;
    match link.receive(timeout)? {
        Some(DeviceMessage::Command(reply)) => assert_eq!(reply.seq, 1002, "no reply to the broken frames"),
        other => panic!("expected the command of scan 1002, got {other:?}"),
    }
    let after = hil::stats(link, timeout)?;
    assert_eq!(drops(&after), 2, "both broken frames are counted as dropped: {after:?}");
    assert_eq!(after.inferences, 401, "{after:?}");

    // The fail-safe, on the board's clock: after the last valid scan the actuators keep its
    // command while its age is within the scan timeout and are neutral (SCAN_TIMEOUT) once it is
    // older. No scan is sent meanwhile; the board's clock runs on in QEMU's virtual time.
    link.send(&hil::scan_frame(1003, &recording.scans[3])?)?;
    let last = match link.receive(timeout)? {
        Some(DeviceMessage::Command(reply)) => reply.command,
        other => panic!("expected the command of scan 1003, got {other:?}"),
    };
    let timeout_us = firmware.command_config().scan_timeout_us;
    let (mut driving, mut neutral) = (0, 0);
    let started = Instant::now();
    let deadline = started + Duration::from_secs(60);
    while neutral < 3 {
        assert!(Instant::now() < deadline, "the board's clock did not pass the scan timeout ({driving} readings within it)");
        let DeviceMessage::Actuator(state) = link.request(&HostMessage::GetActuator, "GetActuator", timeout)? else { panic!("expected Actuator") };
        let age = state.now_us - state.last_scan_us;
        if age <= timeout_us {
            assert_eq!((state.command, state.fail_safe), (last, fail_safe_code::NONE), "age {age} us: still driving");
            driving += 1;
        } else {
            assert_eq!((state.command, state.fail_safe), (DriveCommand::NEUTRAL, fail_safe_code::SCAN_TIMEOUT), "age {age} us > {timeout_us}: neutral");
            neutral += 1;
        }
    }
    assert!(driving > 0, "read at least once before the timeout");
    eprintln!("fail-safe: {driving} readings driving, then neutral, in {:.1?}", started.elapsed());
    Ok(())
}

// The committed L int8 modules, on the host: the same code the board runs, built for x86 (the
// Cortex-M0 shape with the portable twin of its assembly kernel).
tinylidar_runtime::firmware_model!(LHost = tinylidar::models::tinylidarnet_l_int8);
tinylidar_runtime::firmware_model!(LHostM0 = tinylidar::models::tinylidarnet_l_int8_m0);
tinylidar_runtime::firmware_model!(LHostTiled = tinylidar::models::tinylidarnet_l_int8_tiled);

/// The L check (see the module docs): as many scans as fit `budget`, at least `min_scans`, with the
/// committed module of the loops the board's `--target` gets.
pub fn l_int8_matches_the_host_module(board: &Board, budget: Duration, min_scans: usize) {
    match codegen::Kernels::for_target(board.target) {
        codegen::Kernels::Portable => l_int8_run(board, "tinylidarnet_l_int8", LHost::new(), budget, min_scans),
        codegen::Kernels::CortexM0 => l_int8_run(board, "tinylidarnet_l_int8_m0", LHostM0::new(), budget, min_scans),
        codegen::Kernels::Tiled => l_int8_run(board, "tinylidarnet_l_int8_tiled", LHostTiled::new(), budget, min_scans),
    }
}

fn l_int8_run<H: tinylidar_runtime::firmware::Model>(board: &Board, name: &str, host: H, budget: Duration, min_scans: usize) {
    board.require_qemu();
    let path = root().join(format!("models/generated/modules/{name}.rs"));
    let text = std::fs::read_to_string(&path).expect("committed module");
    let weights = std::fs::read(path.with_file_name(format!("{name}.weights.bin"))).expect("its weights");
    let module = codegen::Module { name: name.into(), file: syn::parse_file(&text).expect("Rust"), text, weights };
    let dir = board.emit(&module, &root().join("models/tinylidarnet_l.onnx"), "tinylidarnet_l");
    let elf = board.build_firmware(&dir);
    assert_eq!(host.info().input_len, 1081);
    let contract = tinylidar_runtime::model_contract!(tinylidar::models::tinylidarnet_l_int8);
    let mut firmware = tinylidar_runtime::firmware::Firmware::<H, { hil::SENSOR_BEAMS }, 1081>::new(host, contract).expect("host firmware");
    let recording = recording();
    let (_qemu, mut link) = board.start(&elf);
    let options = HilOptions { time_budget: Some(budget), ..HilOptions::default() };
    let report = hil::run(&mut link, &mut firmware, &recording.scans, &options).expect("the hil run");
    assert!(report.mismatches.is_empty(), "replies differ from the host: {:#?}", &report.mismatches[..report.mismatches.len().min(3)]);
    assert!(report.scans >= min_scans, "only {} scans in {budget:?}", report.scans);
    assert_eq!((report.identical, report.stats.inferences as usize), (report.scans, report.scans), "{:?}", report.stats);
    println!("{} L int8 ({name}): {} scans bit-identical\n{}", board.target, report.scans, report.latency_table(Some(0)));
}

/// Builds binary `bin` of the board's template as it is in the repository (its default model) and
/// runs it under QEMU with nothing on its UART's input: its output lines up to `done`, or those
/// that came within `timeout`.
#[allow(dead_code, reason = "only the qemu-m0 template has such a binary (`kernels`)")]
pub fn run_template_bin(board: &Board, bin: &str, timeout: Duration) -> Vec<String> {
    use std::io::BufRead;
    board.require_qemu();
    let elf = {
        let _lock = BUILD.lock().unwrap_or_else(|e| e.into_inner());
        board.build_bin(&root().join("targets").join(board.target), bin)
    };
    let mut child = Command::new(board.qemu)
        .args(board.qemu_args)
        .arg("-kernel")
        .arg(&elf)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::inherit())
        .spawn()
        .unwrap_or_else(|e| panic!("{} starts: {e}", board.qemu));
    let stdout = child.stdout.take().expect("piped");
    let _qemu = Qemu(child);
    let (lines, received) = std::sync::mpsc::channel();
    std::thread::spawn(move || {
        for line in std::io::BufReader::new(stdout).lines().map_while(Result::ok) {
            if lines.send(line).is_err() {
                break;
            }
        }
    });
    let deadline = Instant::now() + timeout;
    let mut output = Vec::new();
    while let Ok(line) = received.recv_timeout(deadline.saturating_duration_since(Instant::now())) {
        let done = line == "done";
        output.push(line);
        if done {
            break;
        }
    }
    output
}
