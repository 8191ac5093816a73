//! Target crates: `tinylidar-compile MODEL --target T --out DIR` writes a complete crate to DIR, the
//! template `targets/T/` with the generated model in place of the template's default one.
//!
//! A template is real Rust that CI builds as it is in the repository: a standalone crate (its own
//! `[workspace]`) that includes its model as `src/model/model.rs`, with a committed default model
//! there. Emission
//!
//! 1. refuses a non-empty DIR that is not a crate emitted before (one without [`MARKER`]);
//! 2. copies the template, except its `target/` folder and its default model (`src/model/`);
//! 3. rewrites the template's path dependencies that leave the crate (`path = "../../runtime"`) to
//!    absolute paths into the tinylidar source tree: the runtime is not on crates.io;
//! 4. writes the generated module as `src/model/model.rs` through [`write_module`] (so whatever it
//!    writes beside the module, such as a weights file, lands there too);
//! 5. writes [`MARKER`], which says what was emitted from what.
//!
//! The model's configuration (beam layout, clip range, output maps) travels as constants inside the
//! generated module; each template derives its runtime configuration from them at compile time.

use std::path::{Path, PathBuf};

use super::{write_module, EmitError};
use crate::codegen::Module;

/// The file that marks a folder as an emitted crate (and so safe to emit into again).
pub const MARKER: &str = "tinylidar-target.toml";
/// Where a template keeps its model module, relative to the crate root.
pub const MODEL_DIR: &str = "src/model";
/// The model module's file inside [`MODEL_DIR`].
pub const MODEL_FILE: &str = "model.rs";

/// What to emit.
#[derive(Debug, Clone)]
pub struct TargetSpec<'a> {
    /// Template name: a folder of `<source_tree>/targets/`.
    pub target: &'a str,
    /// The tinylidar source tree: the templates and the crates they depend on.
    pub source_tree: &'a Path,
    /// The model file the module was compiled from (recorded in [`MARKER`]).
    pub model: &'a Path,
}

/// Why a crate could not be emitted. Every variant names the culprit.
#[derive(Debug, thiserror::Error)]
pub enum TargetError {
    #[error("unknown target `{target}`: {templates} has no such template (available: {available})")]
    UnknownTarget { target: String, templates: PathBuf, available: String },
    #[error("refusing to write into {dir}: it is not empty and not a crate emitted by tinylidar-compile (it has no {MARKER}); pass an empty or new folder")]
    NotEmitted { dir: PathBuf },
    #[error("template {template}: {reason}")]
    Template { template: PathBuf, reason: String },
    #[error("cannot write {path}: {source}")]
    Io { path: PathBuf, source: std::io::Error },
    #[error(transparent)]
    Module(#[from] EmitError),
}

/// What [`emit_crate`] wrote.
#[derive(Debug, Clone)]
pub struct EmittedCrate {
    /// The crate's folder.
    pub dir: PathBuf,
    /// Its Cargo.toml.
    pub manifest: PathBuf,
    /// The model module inside it.
    pub module: PathBuf,
    /// Template files copied.
    pub copied: usize,
}

/// The templates in `<source_tree>/targets/`: folders with a Cargo.toml, sorted.
pub fn available_targets(source_tree: &Path) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(source_tree.join("targets"))
        .into_iter()
        .flatten()
        .filter_map(|entry| entry.ok())
        .filter(|entry| entry.path().join("Cargo.toml").is_file())
        .map(|entry| entry.file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    names
}

/// Writes the template `spec.target` with `module` as its model into `dir` (see the module docs).
pub fn emit_crate(spec: &TargetSpec<'_>, module: &Module, dir: &Path) -> Result<EmittedCrate, TargetError> {
    let templates = spec.source_tree.join("targets");
    let template = templates.join(spec.target);
    if spec.target.is_empty() || spec.target.contains(['/', '\\']) || spec.target.starts_with('.') || !template.join("Cargo.toml").is_file() {
        let available = available_targets(spec.source_tree);
        let available = if available.is_empty() { "none".to_string() } else { available.join(", ") };
        return Err(TargetError::UnknownTarget { target: spec.target.to_string(), templates, available });
    }
    let template = template.canonicalize().map_err(|source| TargetError::Io { path: template.clone(), source })?;
    check_destination(dir)?;
    let io = |path: &Path| {
        let path = path.to_path_buf();
        move |source| TargetError::Io { path, source }
    };
    std::fs::create_dir_all(dir).map_err(io(dir))?;
    let model_dir = dir.join(MODEL_DIR);
    if model_dir.exists() {
        // A previous emission's model (and its sibling files) must not outlive it.
        std::fs::remove_dir_all(&model_dir).map_err(io(&model_dir))?;
    }
    let mut copied = 0;
    copy_template(&template, &template, dir, &mut copied)?;
    let manifest = dir.join("Cargo.toml");
    let text = std::fs::read_to_string(template.join("Cargo.toml")).map_err(io(&template))?;
    let text = absolute_path_dependencies(&text, &template).map_err(|reason| TargetError::Template { template: template.clone(), reason })?;
    std::fs::write(&manifest, text).map_err(io(&manifest))?;
    let module_path = model_dir.join(MODEL_FILE);
    write_module(module, &module_path)?;
    let marker = dir.join(MARKER);
    let note = format!(
        "# Written by tinylidar-compile: this crate was emitted from a template. Emitting into this folder\n\
         # again replaces the template's files and src/model/ (the model); other files are kept.\n\
         target = {:?}\ntemplate = {:?}\nmodel = {:?}\ncompiler = \"tinylidar-compile {}\"\n",
        spec.target,
        template.display().to_string(),
        spec.model.display().to_string(),
        env!("CARGO_PKG_VERSION"),
    );
    std::fs::write(&marker, note).map_err(io(&marker))?;
    Ok(EmittedCrate { dir: dir.to_path_buf(), manifest, module: module_path, copied })
}

/// `dir` may be missing, empty, or an emitted crate.
fn check_destination(dir: &Path) -> Result<(), TargetError> {
    if !dir.exists() || dir.join(MARKER).is_file() {
        return Ok(());
    }
    let mut entries = std::fs::read_dir(dir).map_err(|source| TargetError::Io { path: dir.to_path_buf(), source })?;
    if entries.next().is_none() {
        Ok(())
    } else {
        Err(TargetError::NotEmitted { dir: dir.to_path_buf() })
    }
}

/// Copies `from` (a folder inside `template`) into `to`, skipping the build folder, the default
/// model and the manifest (written separately, rewritten).
fn copy_template(template: &Path, from: &Path, to: &Path, copied: &mut usize) -> Result<(), TargetError> {
    let io = |path: &Path| {
        let path = path.to_path_buf();
        move |source| TargetError::Io { path, source }
    };
    let mut entries: Vec<_> = std::fs::read_dir(from).map_err(io(from))?.collect::<Result<_, _>>().map_err(io(from))?;
    entries.sort_by_key(|e| e.file_name());
    for entry in entries {
        let source = entry.path();
        let relative = source.strip_prefix(template).unwrap_or(&source);
        if [Path::new("target"), Path::new(MODEL_DIR), Path::new("Cargo.toml"), Path::new(MARKER)].contains(&relative) {
            continue;
        }
        let destination = to.join(entry.file_name());
        let kind = entry.file_type().map_err(io(&source))?;
        if kind.is_dir() {
            std::fs::create_dir_all(&destination).map_err(io(&destination))?;
            copy_template(template, &source, &destination, copied)?;
        } else if kind.is_file() {
            std::fs::copy(&source, &destination).map_err(io(&destination))?;
            *copied += 1;
        }
    }
    Ok(())
}

/// Rewrites every `path = "../..."` in a template's Cargo.toml (a dependency outside the crate,
/// relative to the template's folder) to that folder's absolute path, which must exist. Paths inside
/// the crate (`path = "src/main.rs"`) stay as they are.
fn absolute_path_dependencies(manifest: &str, template: &Path) -> Result<String, String> {
    let mut out = String::with_capacity(manifest.len());
    for line in manifest.split_inclusive('\n') {
        out.push_str(&rewrite_line(line, template)?);
    }
    Ok(out)
}

fn rewrite_line(line: &str, template: &Path) -> Result<String, String> {
    let mut rest = line;
    let mut out = String::new();
    while let Some(at) = rest.find("path") {
        let (before, after) = rest.split_at(at + "path".len());
        out.push_str(before);
        rest = after;
        // `path = "value"` with optional spaces, and `path` a whole key (not `some_path`).
        let key_start = before.len() - "path".len();
        let whole_key = before[..key_start].chars().next_back().is_none_or(|c| !(c.is_alphanumeric() || c == '_' || c == '-'));
        let value = rest.trim_start().strip_prefix('=').map(str::trim_start).and_then(|v| v.strip_prefix('"'));
        let (Some(value), true) = (value, whole_key) else { continue };
        let Some(end) = value.find('"') else { continue };
        let relative = &value[..end];
        if !relative.starts_with("../") {
            continue;
        }
        let target = template.join(relative);
        let absolute = target.canonicalize().map_err(|e| format!("dependency path `{relative}` ({}) does not exist: {e}", target.display()))?;
        let absolute = absolute.to_str().ok_or_else(|| format!("dependency path {} is not UTF-8", absolute.display()))?;
        out.push_str(&rest[..rest.len() - value.len()]);
        out.push_str(&absolute.replace('\\', "\\\\"));
        rest = &value[end..];
    }
    out.push_str(rest);
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn relative_dependencies_become_absolute_and_crate_paths_stay() {
        let root = Path::new(env!("CARGO_MANIFEST_DIR")).canonicalize().expect("manifest dir");
        let manifest = "[dependencies]\nrt = { path = \"../runtime\" }\nscans = {path=\"../scans\", version = \"0.1\"}\n\
                        [[bin]]\nname = \"x\"\npath = \"src/main.rs\"\nmy_path = \"../x\"\n";
        let rewritten = absolute_path_dependencies(manifest, &root).expect("rewrites");
        let workspace = root.parent().expect("workspace").display().to_string();
        assert!(rewritten.contains(&format!("rt = {{ path = \"{workspace}/runtime\" }}")), "{rewritten}");
        assert!(rewritten.contains(&format!("scans = {{path=\"{workspace}/scans\", version = \"0.1\"}}")), "{rewritten}");
        assert!(rewritten.contains("path = \"src/main.rs\"") && rewritten.contains("my_path = \"../x\""), "{rewritten}");
    }

    #[test]
    fn a_missing_dependency_is_named() {
        let root = Path::new(env!("CARGO_MANIFEST_DIR"));
        let error = absolute_path_dependencies("a = { path = \"../no_such_crate\" }\n", root).unwrap_err();
        assert!(error.contains("../no_such_crate"), "{error}");
    }
}
