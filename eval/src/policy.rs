//! Policy specs from the command line (`expert`, `tract:<model.onnx>`, `compiled:<name>`,
//! `int8:<name>`) and
//! the [`Policy`] each one builds for a track.

use std::fmt;
use std::path::PathBuf;

use tinylidar_sim::episode::Policy;
use tinylidar_sim::expert::{Expert, ExpertConfig};
use tinylidar_sim::lidar::LidarConfig;
use tinylidar_sim::sim::{Action, Observation, SimConfig};
use tinylidar_sim::track::Track;

use crate::error::EvalError;
use crate::model::{ModelMeta, ModelPolicy};
use tinylidar::{models, CompiledInt8Model, CompiledModel};

/// A policy as named on the command line.
#[derive(Clone)]
pub enum PolicySpec {
    /// The simulator's pure-pursuit expert (drives from the pose, ignores the scan).
    Expert,
    /// A float ONNX model run by tract.
    Tract(PathBuf),
    /// A generated module compiled into this binary.
    Compiled(&'static CompiledModel),
    /// A generated int8 module compiled into this binary.
    Int8(&'static CompiledInt8Model),
}

impl PartialEq for PolicySpec {
    fn eq(&self, other: &Self) -> bool {
        self.label() == other.label()
    }
}

impl fmt::Debug for PolicySpec {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "PolicySpec({})", self.label())
    }
}

/// Names of the models compiled into this binary, comma-separated.
pub fn compiled_names() -> String {
    models::MODELS
        .iter()
        .map(|m| m.name)
        .collect::<Vec<_>>()
        .join(", ")
}

impl PolicySpec {
    /// Parses `expert`, `tract:<path>`, `compiled:<name>` or `int8:<name>`. A tract path must
    /// exist; a compiled name must be one of [`compiled_names`].
    pub fn parse(spec: &str) -> Result<PolicySpec, EvalError> {
        let bad = |reason: String| EvalError::PolicySpec {
            spec: spec.to_string(),
            reason,
        };
        if spec == "expert" {
            return Ok(PolicySpec::Expert);
        }
        match spec.split_once(':') {
            Some(("tract", path)) => {
                let path = PathBuf::from(path);
                if path.is_file() {
                    Ok(PolicySpec::Tract(path))
                } else {
                    Err(bad(format!("{} is not a file", path.display())))
                }
            }
            Some(("compiled", name)) => CompiledModel::named(name)
                .map(PolicySpec::Compiled)
                .ok_or_else(|| EvalError::UnknownModel {
                    spec: spec.to_string(),
                    name: name.to_string(),
                    known: compiled_names(),
                }),
            Some(("int8", name)) => CompiledInt8Model::named(name)
                .map(PolicySpec::Int8)
                .ok_or_else(|| EvalError::UnknownModel {
                    spec: spec.to_string(),
                    name: name.to_string(),
                    known: compiled_names(),
                }),
            _ => Err(bad(
                "expected `expert`, `tract:<model.onnx>`, `compiled:<name>` or `int8:<name>`".to_string(),
            )),
        }
    }

    /// The spec as the user would write it (the table's row label).
    pub fn label(&self) -> String {
        match self {
            PolicySpec::Expert => "expert".to_string(),
            PolicySpec::Tract(p) => format!("tract:{}", p.display()),
            PolicySpec::Compiled(m) => format!("compiled:{}", m.name),
            PolicySpec::Int8(m) => format!("int8:{}", m.name),
        }
    }

    /// Whether the policy reads the LiDAR (the expert does not, so its runs skip scanning).
    pub fn needs_scan(&self) -> bool {
        !matches!(self, PolicySpec::Expert)
    }

    /// The ONNX file behind a model policy, canonicalised (pairs compiled with tract runs).
    pub fn onnx_file(&self) -> Option<PathBuf> {
        let p = match self {
            PolicySpec::Expert => return None,
            PolicySpec::Tract(p) => p.clone(),
            PolicySpec::Compiled(m) => PathBuf::from(m.onnx),
            PolicySpec::Int8(m) => PathBuf::from(m.onnx),
        };
        Some(p.canonicalize().unwrap_or(p))
    }

    /// Builds the policy for `track` with the simulator settings `sim`.
    pub fn build(&self, track: &Track, sim: &SimConfig) -> Result<AnyPolicy, EvalError> {
        match self {
            PolicySpec::Expert => Ok(AnyPolicy::Expert(Expert::new(
                &track.centerline,
                &sim.vehicle,
                ExpertConfig::default(),
            ))),
            PolicySpec::Tract(path) => Ok(AnyPolicy::Model(Box::new(ModelPolicy::tract(
                path,
                lidar_of(sim)?,
            )?))),
            PolicySpec::Compiled(m) => Ok(AnyPolicy::Model(Box::new(ModelPolicy::compiled(
                m,
                lidar_of(sim)?,
            )?))),
            PolicySpec::Int8(m) => Ok(AnyPolicy::Model(Box::new(ModelPolicy::compiled_int8(m, lidar_of(sim)?)?))),
        }
    }

    /// The model's preprocessing and output maps (None for the expert), read once for the
    /// warnings and the report.
    pub fn meta(&self) -> Result<Option<ModelMeta>, EvalError> {
        match self {
            PolicySpec::Expert => Ok(None),
            PolicySpec::Tract(path) => {
                let graph = tinylidar_compile::import::import_path(path)?;
                let input_len = graph.source.input_shape.iter().product();
                ModelMeta::from_metadata(path, &graph.source.metadata, input_len).map(Some)
            }
            PolicySpec::Compiled(m) => ModelMeta::from_contract(m.name, m.contract).map(Some),
            PolicySpec::Int8(m) => ModelMeta::from_contract(m.name, m.contract).map(Some),
        }
    }
}

fn lidar_of(sim: &SimConfig) -> Result<&LidarConfig, EvalError> {
    sim.lidar.as_ref().ok_or(EvalError::Config {
        field: "lidar",
        value: "off".into(),
        reason: "model policies need the simulated LiDAR".into(),
    })
}

/// One of the policies, behind the simulator's [`Policy`] interface.
pub enum AnyPolicy {
    /// The pure-pursuit expert.
    Expert(Expert),
    /// A network through the runtime.
    Model(Box<ModelPolicy>),
}

impl AnyPolicy {
    /// Takes the first failure the model had while driving, if any.
    pub fn take_error(&mut self) -> Option<String> {
        match self {
            AnyPolicy::Expert(_) => None,
            AnyPolicy::Model(m) => m.error.take(),
        }
    }

    /// Steps on which the runtime's fail-safe command was sent.
    pub fn fail_safe_steps(&self) -> usize {
        match self {
            AnyPolicy::Expert(_) => 0,
            AnyPolicy::Model(m) => m.fail_safe_steps,
        }
    }
}

impl Policy for AnyPolicy {
    fn act(&mut self, obs: &Observation) -> Action {
        match self {
            AnyPolicy::Expert(e) => e.act(obs),
            AnyPolicy::Model(m) => m.act(obs),
        }
    }

    fn reset(&mut self) {
        match self {
            AnyPolicy::Expert(e) => Policy::reset(e),
            AnyPolicy::Model(m) => m.reset(),
        }
    }
}
