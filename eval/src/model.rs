//! Model policies: a network (tract or the generated Rust) between the runtime's scan pipeline
//! and its command mapper, exactly as a driver wires them (`tinylidar-runtime`).
//!
//! Per control step: the simulated 1081-beam scan goes through [`ScanPipeline`] (invalid-beam
//! interpolation, clip at `range_max_m`, decimation; no temporal median, the training
//! demonstrations have none), is multiplied by the input scale, runs through the network, and
//! the two outputs go through [`CommandMapper`] (declared [`LinearMap`]s, clamps, fail-safe on
//! non-finite outputs; its watchdog is fed with the simulated clock).
//!
//! The preprocessing and output maps are the model's [`ModelContract`]
//! (`tinylidar_runtime::contract`): for a generated module, the constants it was compiled with
//! ([`CompiledModel::contract`]); for a `tract:` policy, the ONNX `metadata_props` resolved by
//! the compiler's own metadata module ([`ModelMeta::from_metadata`]), so both read the same
//! keys with the same defaults.

use std::path::Path;

use tinylidar_compile::check::TractReference;
use tinylidar_compile::metadata::Metadata;
use tinylidar_runtime::contract::{key, HOKUYO_UST10LX};
use tinylidar_runtime::{
    BeamLayout, CommandConfig, CommandMapper, ModelContract, ScanPipeline,
};
use tinylidar_sim::episode::Policy;
use tinylidar_sim::lidar::{LidarConfig, UST10LX_BEAMS};
use tinylidar_sim::sim::{Action, Observation};

use crate::error::EvalError;
use tinylidar::{CompiledInt8Model, CompiledModel};

/// Metadata key: beams the network takes (1081, 541 or 271).
pub const KEY_BEAMS: &str = key::SCAN_BEAMS;
/// Metadata key: keep every n-th beam of the 1081-beam Hokuyo scan.
pub const KEY_DECIMATION: &str = key::SCAN_DECIMATION;
/// Metadata key: clip distance, m.
pub const KEY_RANGE_MAX_M: &str = key::SCAN_RANGE_MAX_M;
/// Metadata key: ranges are multiplied by this before the network.
pub const KEY_INPUT_SCALE: &str = key::INPUT_SCALE;
/// Metadata keys: `steering_rad = offset + scale * output[0]`.
pub const KEY_STEERING_OFFSET: &str = key::STEERING_OFFSET;
/// See [`KEY_STEERING_OFFSET`].
pub const KEY_STEERING_SCALE: &str = key::STEERING_SCALE;
/// Metadata keys: `speed_mps = offset + scale * output[1]`.
pub const KEY_SPEED_OFFSET: &str = key::SPEED_OFFSET;
/// See [`KEY_SPEED_OFFSET`].
pub const KEY_SPEED_SCALE: &str = key::SPEED_SCALE;

/// The keys whose absence [`ModelMeta::missing`] reports: every contract key but the two scan
/// angles, whose defaults follow from the decimation (the Hokuyo layout a model trained on its
/// scans has anyway); a defaulted map, scale or clip distance changes how the car drives.
pub const WARNED_KEYS: [&str; 8] = [
    KEY_BEAMS,
    KEY_DECIMATION,
    KEY_RANGE_MAX_M,
    KEY_INPUT_SCALE,
    KEY_STEERING_OFFSET,
    KEY_STEERING_SCALE,
    KEY_SPEED_OFFSET,
    KEY_SPEED_SCALE,
];

/// What the closed loop needs to know about a model: its contract, checked against the
/// closed loop's 1081-beam Hokuyo scan.
#[derive(Debug, Clone, PartialEq)]
pub struct ModelMeta {
    /// Scan layout, clip distance, input scale and output maps; its decimation takes its
    /// beam count from the 1081-beam scan.
    pub contract: ModelContract,
    /// Keys of [`WARNED_KEYS`] that were absent and took their defaults (always empty for a
    /// generated module: the compiler reported them when it compiled it).
    pub missing: Vec<&'static str>,
}

impl ModelMeta {
    /// Reads the `tinylidar.*` keys of `metadata` for a model with `input_len` inputs with the
    /// compiler's metadata module (same keys, defaults and checks as `tinylidar-compile`), then
    /// checks the result fits the closed loop ([`ModelMeta::from_contract`]).
    pub fn from_metadata(
        model: &Path,
        metadata: &[(String, String)],
        input_len: usize,
    ) -> Result<ModelMeta, EvalError> {
        let resolved = Metadata::resolve(input_len, metadata, &[]).map_err(|source| {
            EvalError::ModelMetadata {
                model: model.to_path_buf(),
                source,
            }
        })?;
        let defaulted = resolved.defaulted_keys();
        let missing = WARNED_KEYS
            .into_iter()
            .filter(|k| defaulted.contains(k))
            .collect();
        let decimation_given = !defaulted.contains(&KEY_DECIMATION);
        Self::check(&model.display().to_string(), resolved.contract(), missing, decimation_given)
    }

    /// A model's declared contract (a generated module's constants), checked against the closed
    /// loop: the decimation must take the model's beam count from the 1081-beam scan.
    pub fn from_contract(model: &str, contract: ModelContract) -> Result<ModelMeta, EvalError> {
        Self::check(model, contract, Vec::new(), true)
    }

    fn check(
        model: &str,
        contract: ModelContract,
        missing: Vec<&'static str>,
        decimation_given: bool,
    ) -> Result<ModelMeta, EvalError> {
        let bad = |key: &str, value: &str, reason: String| EvalError::Metadata {
            model: model.into(),
            key: key.to_string(),
            value: value.to_string(),
            reason,
        };
        let (input_len, decimation) = (contract.beams, contract.decimation);
        let expected = HOKUYO_UST10LX.decimated_beams(decimation);
        if expected != Some(input_len) {
            if !decimation_given {
                return Err(EvalError::Model {
                    model: model.to_string(),
                    reason: format!(
                        "takes {input_len} inputs and has no `{KEY_DECIMATION}` metadata; \
                         without it only 1081, 541 or 271 inputs (every 1st, 2nd or 4th beam \
                         of the 1081-beam scan) are understood"
                    ),
                });
            }
            let reason = match expected {
                Some(beams) => format!("gives {beams} beams but the model takes {input_len} inputs"),
                None => format!("not a decimation of the {UST10LX_BEAMS}-beam scan"),
            };
            return Err(bad(KEY_DECIMATION, &decimation.to_string(), reason));
        }
        Ok(ModelMeta { contract, missing })
    }
}

/// A network that maps one preprocessed scan to its outputs.
pub trait Network {
    /// Runs the network on `input` (exactly the model's input length).
    fn infer(&mut self, input: &[f32]) -> Result<Vec<f32>, String>;
}

/// The float ONNX model run by tract ([`TractReference`]).
pub struct TractNetwork {
    reference: TractReference,
    calls: usize,
}

impl Network for TractNetwork {
    fn infer(&mut self, input: &[f32]) -> Result<Vec<f32>, String> {
        self.calls += 1;
        self.reference
            .run(self.calls - 1, input)
            .map_err(|e| e.to_string())
    }
}

/// The generated Rust module compiled into this binary.
pub struct CompiledNetwork {
    model: &'static CompiledModel,
}

impl Network for CompiledNetwork {
    fn infer(&mut self, input: &[f32]) -> Result<Vec<f32>, String> {
        if input.len() != self.model.input_len {
            return Err(format!(
                "scan has {} values, {} takes {}",
                input.len(),
                self.model.name,
                self.model.input_len
            ));
        }
        Ok(self.model.run(input))
    }
}

/// A generated int8 module compiled into this binary (its f32 `predict`: quantize, integer
/// layers, dequantize + tanh).
pub struct CompiledInt8Network {
    model: &'static CompiledInt8Model,
}

impl Network for CompiledInt8Network {
    fn infer(&mut self, input: &[f32]) -> Result<Vec<f32>, String> {
        if input.len() != self.model.input_len {
            return Err(format!("scan has {} values, {} int8 takes {}", input.len(), self.model.name, self.model.input_len));
        }
        Ok(self.model.run(input))
    }
}

/// The runtime pipeline for the three model widths (its output length is a const generic).
enum Pipeline {
    Full(ScanPipeline<UST10LX_BEAMS, 1081, 0>),
    Half(ScanPipeline<UST10LX_BEAMS, 541, 0>),
    Quarter(ScanPipeline<UST10LX_BEAMS, 271, 0>),
}

impl Pipeline {
    fn new(model: &str, meta: &ModelMeta) -> Result<Pipeline, EvalError> {
        let config = meta.contract.scan_config();
        let scan = |source| EvalError::Scan {
            model: model.to_string(),
            source,
        };
        Ok(match meta.contract.beams {
            1081 => Pipeline::Full(ScanPipeline::new(config).map_err(scan)?),
            541 => Pipeline::Half(ScanPipeline::new(config).map_err(scan)?),
            271 => Pipeline::Quarter(ScanPipeline::new(config).map_err(scan)?),
            other => {
                return Err(EvalError::Model {
                    model: model.to_string(),
                    reason: format!(
                        "takes {other} inputs; the closed loop supports 1081, 541 or 271"
                    ),
                })
            }
        })
    }

    fn process(
        &mut self,
        ranges: &[f32],
        sensor: &BeamLayout,
        out: &mut Vec<f32>,
    ) -> Result<(), String> {
        fn run<const M: usize>(
            p: &mut ScanPipeline<UST10LX_BEAMS, M, 0>,
            ranges: &[f32],
            sensor: &BeamLayout,
            out: &mut Vec<f32>,
        ) -> Result<(), String> {
            let mut buf = [0.0f32; M];
            p.process(ranges, sensor, &mut buf)
                .map_err(|e| e.to_string())?;
            out.clear();
            out.extend_from_slice(&buf);
            Ok(())
        }
        match self {
            Pipeline::Full(p) => run(p, ranges, sensor, out),
            Pipeline::Half(p) => run(p, ranges, sensor, out),
            Pipeline::Quarter(p) => run(p, ranges, sensor, out),
        }
    }

    fn reset(&mut self) {
        match self {
            Pipeline::Full(p) => p.reset(),
            Pipeline::Half(p) => p.reset(),
            Pipeline::Quarter(p) => p.reset(),
        }
    }
}

/// A network driving through the runtime's scan pipeline and command mapper.
pub struct ModelPolicy {
    /// Where the model came from (file path or compiled module name), for messages.
    pub label: String,
    /// Its preprocessing and output maps.
    pub meta: ModelMeta,
    network: Box<dyn Network>,
    pipeline: Pipeline,
    sensor: BeamLayout,
    command_config: CommandConfig,
    mapper: CommandMapper,
    fresh_mapper: CommandMapper,
    input: Vec<f32>,
    /// Raw network outputs of the last step.
    pub last_outputs: Vec<f32>,
    /// Steps on which the mapper commanded the fail-safe (non-finite output, no scan).
    pub fail_safe_steps: usize,
    /// The first failure while driving (the step then commands the fail-safe).
    pub error: Option<String>,
}

/// Sensor layout of the simulated LiDAR, as a driver would build it from a LaserScan message.
pub fn sensor_layout(lidar: &LidarConfig) -> BeamLayout {
    lidar.layout()
}

impl ModelPolicy {
    /// Wraps `network` with the pipeline and mapper that `meta` describes, for scans from
    /// `lidar` (which must have 1081 beams, the layout the models are trained on).
    pub fn new(
        label: &str,
        meta: ModelMeta,
        network: Box<dyn Network>,
        lidar: &LidarConfig,
    ) -> Result<ModelPolicy, EvalError> {
        let pipeline = Pipeline::new(label, &meta)?;
        if lidar.num_beams != UST10LX_BEAMS {
            return Err(EvalError::Model {
                model: label.to_string(),
                reason: format!(
                    "the simulated LiDAR has {} beams; the model pipeline expects {UST10LX_BEAMS}",
                    lidar.num_beams
                ),
            });
        }
        let command_config = meta.contract.command_config();
        let mapper = CommandMapper::new(command_config).map_err(|source| EvalError::Command {
            model: label.to_string(),
            source,
        })?;
        let mut policy = ModelPolicy {
            label: label.to_string(),
            meta,
            network,
            pipeline,
            sensor: sensor_layout(lidar),
            command_config,
            mapper,
            fresh_mapper: mapper,
            input: Vec::new(),
            last_outputs: Vec::new(),
            fail_safe_steps: 0,
            error: None,
        };
        // One inference on an empty-track scan checks the output count before any run.
        let probe = vec![lidar.max_range_m as f32; lidar.num_beams];
        let out = policy.outputs(&probe).map_err(|reason| EvalError::Model {
            model: label.to_string(),
            reason,
        })?;
        if out.len() < 2 {
            return Err(EvalError::Model {
                model: label.to_string(),
                reason: format!(
                    "has {} output(s); the closed loop needs 2 (steering, speed)",
                    out.len()
                ),
            });
        }
        Ok(policy)
    }

    /// The float ONNX model at `path`, run by tract, with its metadata read from the file.
    pub fn tract(path: &Path, lidar: &LidarConfig) -> Result<ModelPolicy, EvalError> {
        let graph = tinylidar_compile::import::import_path(path)?;
        let shape = graph.source.input_shape.clone();
        let input_len = shape.iter().product();
        let meta = ModelMeta::from_metadata(path, &graph.source.metadata, input_len)?;
        let reference = TractReference::load(path, &shape)?;
        let network = TractNetwork {
            reference,
            calls: 0,
        };
        ModelPolicy::new(&path.display().to_string(), meta, Box::new(network), lidar)
    }

    /// A generated module compiled into this binary, with the contract it was compiled with
    /// ([`CompiledModel::contract`], the module's constants).
    pub fn compiled(
        model: &'static CompiledModel,
        lidar: &LidarConfig,
    ) -> Result<ModelPolicy, EvalError> {
        let meta = ModelMeta::from_contract(model.name, model.contract)?;
        ModelPolicy::new(model.name, meta, Box::new(CompiledNetwork { model }), lidar)
    }

    /// A generated int8 module compiled into this binary, with its module's contract.
    pub fn compiled_int8(model: &'static CompiledInt8Model, lidar: &LidarConfig) -> Result<ModelPolicy, EvalError> {
        let label = format!("{} int8", model.name);
        let meta = ModelMeta::from_contract(&label, model.contract)?;
        ModelPolicy::new(&label, meta, Box::new(CompiledInt8Network { model }), lidar)
    }

    /// Preprocesses `ranges` and runs the network: the raw outputs.
    pub fn outputs(&mut self, ranges: &[f32]) -> Result<Vec<f32>, String> {
        self.pipeline
            .process(ranges, &self.sensor, &mut self.input)?;
        let scale = self.meta.contract.input_scale;
        if scale != 1.0 {
            self.input.iter_mut().for_each(|r| *r *= scale);
        }
        self.network.infer(&self.input)
    }

    /// The command configuration in force (maps and limits).
    pub fn command_config(&self) -> &CommandConfig {
        &self.command_config
    }
}

fn seconds_to_us(time_s: f64) -> u64 {
    (time_s.max(0.0) * 1e6).round() as u64
}

impl Policy for ModelPolicy {
    fn act(&mut self, obs: &Observation) -> Action {
        let now_us = seconds_to_us(obs.time_s);
        match self.outputs(obs.scan) {
            Ok(out) => {
                self.mapper.feed_scan(now_us);
                self.last_outputs = out;
            }
            Err(reason) => {
                if self.error.is_none() {
                    self.error = Some(format!("at t = {:.3} s: {reason}", obs.time_s));
                }
                self.last_outputs = vec![f32::NAN, f32::NAN];
            }
        }
        let steer = self.last_outputs.first().copied().unwrap_or(f32::NAN);
        let speed = self.last_outputs.get(1).copied().unwrap_or(f32::NAN);
        let out = self.mapper.command(steer, speed, now_us);
        if out.fail_safe.is_some() {
            self.fail_safe_steps += 1;
        }
        Action {
            steer_rad: f64::from(out.command.steering_rad),
            speed_m_s: f64::from(out.command.speed_mps),
        }
    }

    fn reset(&mut self) {
        self.pipeline.reset();
        self.mapper = self.fresh_mapper;
        self.fail_safe_steps = 0;
        self.error = None;
        self.last_outputs.clear();
    }
}
