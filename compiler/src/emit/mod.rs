//! Emit: writes a generated module (its text and its weights file) to disk, alone
//! ([`write_module`]) or inside a complete crate made from a `targets/` template
//! ([`target::emit_crate`]).

use std::path::{Path, PathBuf};

pub mod target;

use crate::codegen::Module;

#[derive(Debug, thiserror::Error)]
#[error("cannot write {path}: {source}")]
pub struct EmitError {
    pub path: PathBuf,
    pub source: std::io::Error,
}

/// The module file name for a model: `models/tinylidarnet_l.onnx` -> `tinylidarnet_l.rs`, with
/// characters that cannot start or appear in a Rust module name replaced by `_`.
pub fn module_name(model: &Path) -> String {
    let stem = model.file_stem().map_or_else(|| "model".to_string(), |s| s.to_string_lossy().into_owned());
    let mut name: String = stem.chars().map(|c| if c.is_ascii_alphanumeric() || c == '_' { c.to_ascii_lowercase() } else { '_' }).collect();
    if name.is_empty() || name.starts_with(|c: char| c.is_ascii_digit()) {
        name.insert_str(0, "model_");
    }
    name
}

/// Writes the module text to `path` and its weights file next to it
/// ([`Module::weights_file_name`], which the text includes), creating parent folders.
pub fn write_module(module: &Module, path: &Path) -> Result<(), EmitError> {
    let error = |path: &Path| {
        let path = path.to_path_buf();
        move |source| EmitError { path, source }
    };
    if let Some(parent) = path.parent().filter(|p| !p.as_os_str().is_empty()) {
        std::fs::create_dir_all(parent).map_err(error(parent))?;
    }
    std::fs::write(path, &module.text).map_err(error(path))?;
    let weights = weights_path(module, path);
    std::fs::write(&weights, &module.weights).map_err(error(&weights))
}

/// Where [`write_module`] puts the weights file of `module` written to `path`: the same folder.
pub fn weights_path(module: &Module, path: &Path) -> PathBuf {
    path.with_file_name(module.weights_file_name())
}

#[cfg(test)]
mod tests {
    use super::module_name;
    use std::path::Path;

    #[test]
    fn module_names_are_rust_identifiers() {
        assert_eq!(module_name(Path::new("models/tinylidarnet_l.onnx")), "tinylidarnet_l");
        assert_eq!(module_name(Path::new("My-Model.v2.onnx")), "my_model_v2");
        assert_eq!(module_name(Path::new("3layers.onnx")), "model_3layers");
    }
}
