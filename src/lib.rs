//! Workspace root package: the integration tests, examples and the bench binary.
//!
//! The generated modules of every bundled model live in the `tinylidar-models` crate
//! (`models/generated/`, committed and checked against the compiler by `compiler/tests/generated_modules.rs`);
//! they are re-exported here so `tests/` and `examples/` call `tinylidar::models::...` next to tract.

pub use tinylidar_models::{models, CompiledInt8Model, CompiledModel, PrequantizedModel};
