//! Emitted crates on disk, for the tests that hold a committed example against what `--target`
//! writes today (tests/pico.rs, tests/esp32.rs, tests/jetson.rs).

#![allow(dead_code)] // each test binary uses a part

use std::path::Path;

use tinylidar_compile::{codegen, emit};

pub fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// Every file under `dir` (but `target/`), relative path -> bytes, sorted.
pub fn files(dir: &Path) -> Vec<(String, Vec<u8>)> {
    fn walk(base: &Path, dir: &Path, out: &mut Vec<(String, Vec<u8>)>) {
        for entry in std::fs::read_dir(dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display())).map(|e| e.expect("entry")) {
            let path = entry.path();
            let relative = path.strip_prefix(base).expect("inside").to_string_lossy().into_owned();
            if relative == "target" {
                continue;
            }
            if path.is_dir() {
                walk(base, &path, out);
            } else {
                out.push((relative, std::fs::read(&path).expect("readable")));
            }
        }
    }
    let mut out = Vec::new();
    walk(dir, dir, &mut out);
    out.sort();
    out
}

/// The emitted crate's files as they are committed: the source tree's absolute path (in the
/// manifest's path dependencies and the marker) becomes `../..`, the way back from `examples/*`.
pub fn relocated(files: Vec<(String, Vec<u8>)>, source_tree: &str) -> Vec<(String, Vec<u8>)> {
    files
        .into_iter()
        .map(|(name, bytes)| {
            if name == "Cargo.toml" || name == emit::target::MARKER {
                let text = String::from_utf8(bytes).expect("UTF-8").replace(source_tree, "../..");
                (name, text.into_bytes())
            } else {
                (name, bytes)
            }
        })
        .collect()
}

/// Emits `target` for `module` (compiled from `model`, the path as the CLI records it when run from
/// the repository's root) into a fresh temporary folder; the crate's files, relocated.
pub fn emit_relocated(target: &str, module: &codegen::Module, model: &str) -> Vec<(String, Vec<u8>)> {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("emitted-{target}-{}", Path::new(model).file_stem().expect("stem").to_string_lossy()));
    let _ = std::fs::remove_dir_all(&dir);
    let source_tree = root().canonicalize().expect("source tree");
    let spec = emit::target::TargetSpec { target, source_tree: &source_tree, model: Path::new(model) };
    emit::target::emit_crate(&spec, module, &dir).unwrap_or_else(|e| panic!("--target {target} for {model}: {e}"));
    relocated(files(&dir), source_tree.to_str().expect("UTF-8 path"))
}

/// Asserts that `examples/<example>` holds exactly `emitted` (what `--target` writes for `model`).
/// With `TINYLIDAR_BLESS` set it first rewrites the example; `test` names the test binary that does.
pub fn assert_example_is(example: &str, emitted: &[(String, Vec<u8>)], model: &str, test: &str) {
    let dir = root().join("examples").join(example);
    if std::env::var_os("TINYLIDAR_BLESS").is_some() {
        let _ = std::fs::remove_dir_all(&dir);
        for (name, bytes) in emitted {
            let path = dir.join(name);
            std::fs::create_dir_all(path.parent().expect("parent")).expect("mkdir");
            std::fs::write(path, bytes).expect("write");
        }
    }
    let committed = files(&dir);
    let names = |files: &[(String, Vec<u8>)]| files.iter().map(|(n, _)| n.clone()).collect::<Vec<_>>();
    let refresh = format!("refresh it with TINYLIDAR_BLESS=1 cargo test --test {test}");
    assert_eq!(names(&committed), names(emitted), "examples/{example} has the files --target writes; {refresh}");
    for ((name, committed), (_, emitted)) in committed.iter().zip(emitted) {
        assert!(committed == emitted, "examples/{example}/{name} differs from what --target writes for {model} today; {refresh}");
    }
}

/// The portable int8 TinyLidarNet L module as `--target` embeds it for the targets that get the
/// portable loops (esp32, jetson-ros): the committed `models/generated/modules/tinylidarnet_l_int8.rs`
/// (which compiler/tests/generated_modules.rs holds against a fresh compile, the one calibration of
/// L these tests pay for) under the name `--target` gives it, `model`. The name only names the
/// weights file, so renaming that file is the whole difference; the examples these tests compare
/// with were written by real compiles, so a missed difference fails them.
pub fn l_int8_portable_as_model() -> codegen::Module {
    l_int8_as_model("tinylidarnet_l_int8")
}

/// The committed L int8 module of another shape (`tinylidarnet_l_int8_tiled`), renamed `model`
/// as `--target` names it.
pub fn l_int8_as_model(module: &str) -> codegen::Module {
    let dir = root().join("models/generated/modules");
    let text = std::fs::read_to_string(dir.join(format!("{module}.rs"))).expect("the committed L int8 module");
    let text = text.replace(&format!("{module}.weights.bin"), "model.weights.bin");
    codegen::Module {
        name: "model".into(),
        file: syn::parse_file(&text).expect("the L module parses"),
        text,
        weights: std::fs::read(dir.join(format!("{module}.weights.bin"))).expect("its weights"),
    }
}
