//! Model policies: a network (tract or the generated Rust) between the runtime's scan pipeline
//! and its command mapper, exactly as a driver wires them (`tinylidar-runtime`).
//!
//! Per control step: the simulated 1081-beam scan goes through [`ScanPipeline`] (invalid-beam
//! interpolation, clip at `range_max_m`, decimation; no temporal median, the training
//! demonstrations have none), is multiplied by the input scale, runs through the network, and
//! the two outputs go through [`CommandMapper`] (declared [`LinearMap`]s, clamps, fail-safe on
//! non-finite outputs; its watchdog is fed with the simulated clock).
//!
//! The preprocessing and output maps come from the model's ONNX `metadata_props`
//! ([`ModelMeta::from_metadata`]); missing keys take the documented defaults below and are
//! listed in [`ModelMeta::missing`] so the caller can warn.

use std::path::{Path, PathBuf};

use tinylidar_compile::check::TractReference;
use tinylidar_runtime::{
    decimated_len, BeamLayout, CommandConfig, CommandMapper, LinearMap, ScanConfig, ScanPipeline,
    DEFAULT_RANGE_MAX_M,
};
use tinylidar_sim::episode::Policy;
use tinylidar_sim::lidar::{LidarConfig, UST10LX_BEAMS};
use tinylidar_sim::sim::{Action, Observation};

use crate::eval::error::EvalError;
use crate::{CompiledInt8Model, CompiledModel};

/// Metadata key: beams the network takes (1081, 541 or 271).
pub const KEY_BEAMS: &str = "tinylidar.scan.beams";
/// Metadata key: keep every n-th beam of the 1081-beam Hokuyo scan.
pub const KEY_DECIMATION: &str = "tinylidar.scan.decimation";
/// Metadata key: clip distance, m.
pub const KEY_RANGE_MAX_M: &str = "tinylidar.scan.range_max_m";
/// Metadata key: ranges are multiplied by this before the network.
pub const KEY_INPUT_SCALE: &str = "tinylidar.input.scale";
/// Metadata keys: `steering_rad = offset + scale * output[0]`.
pub const KEY_STEERING_OFFSET: &str = "tinylidar.output.steering.offset";
/// See [`KEY_STEERING_OFFSET`].
pub const KEY_STEERING_SCALE: &str = "tinylidar.output.steering.scale";
/// Metadata keys: `speed_mps = offset + scale * output[1]`.
pub const KEY_SPEED_OFFSET: &str = "tinylidar.output.speed.offset";
/// See [`KEY_SPEED_OFFSET`].
pub const KEY_SPEED_SCALE: &str = "tinylidar.output.speed.scale";

/// Default steering map when the metadata has none: `steering_rad = output[0]` (then clamped to
/// the runtime's +-0.4189 rad).
pub const DEFAULT_STEERING_MAP: LinearMap = LinearMap::new(0.0, 1.0);
/// Default speed map when the metadata has none: tanh output -1..1 onto 0..8 m/s
/// (`speed_mps = 4 + 4 * output[1]`, the runtime's documented example and its speed limit).
pub const DEFAULT_SPEED_MAP: LinearMap = LinearMap::from_tanh_range(0.0, 8.0);
/// Default input scale: ranges in metres go to the network unchanged.
pub const DEFAULT_INPUT_SCALE: f32 = 1.0;

/// What the closed loop needs to know about a model, from its metadata or the defaults.
#[derive(Debug, Clone, PartialEq)]
pub struct ModelMeta {
    /// Network inputs (beams after decimation).
    pub beams: usize,
    /// Decimation of the 1081-beam scan (1, 2 or 4).
    pub decimation: usize,
    /// Clip distance, m.
    pub range_max_m: f32,
    /// Factor applied to the clipped ranges before the network.
    pub input_scale: f32,
    /// `steering_rad = offset + scale * output[0]`.
    pub steering: LinearMap,
    /// `speed_mps = offset + scale * output[1]`.
    pub speed: LinearMap,
    /// Keys that were absent and took their defaults.
    pub missing: Vec<&'static str>,
}

fn lookup<'a>(metadata: &'a [(String, String)], key: &str) -> Option<&'a str> {
    metadata
        .iter()
        .rev()
        .find(|(k, _)| k == key)
        .map(|(_, v)| v.as_str())
}

impl ModelMeta {
    /// Reads the `tinylidar.*` keys of `metadata` for a model with `input_len` inputs.
    /// Without `tinylidar.scan.decimation` the decimation follows from the input length
    /// (1081 -> 1, 541 -> 2, 271 -> 4); the other defaults are [`DEFAULT_INPUT_SCALE`],
    /// [`DEFAULT_RANGE_MAX_M`], [`DEFAULT_STEERING_MAP`] and [`DEFAULT_SPEED_MAP`].
    pub fn from_metadata(
        model: &Path,
        metadata: &[(String, String)],
        input_len: usize,
    ) -> Result<ModelMeta, EvalError> {
        let mut missing = Vec::new();
        let bad = |key: &str, value: &str, reason: String| EvalError::Metadata {
            model: model.to_path_buf(),
            key: key.to_string(),
            value: value.to_string(),
            reason,
        };
        let mut float = |key: &'static str, default: f32| -> Result<f32, EvalError> {
            match lookup(metadata, key) {
                None => {
                    missing.push(key);
                    Ok(default)
                }
                Some(v) => match v.trim().parse::<f32>() {
                    Ok(x) if x.is_finite() => Ok(x),
                    _ => Err(bad(key, v, "expected a finite number".into())),
                },
            }
        };
        let range_max_m = float(KEY_RANGE_MAX_M, DEFAULT_RANGE_MAX_M)?;
        let input_scale = float(KEY_INPUT_SCALE, DEFAULT_INPUT_SCALE)?;
        let steering = LinearMap::new(
            float(KEY_STEERING_OFFSET, DEFAULT_STEERING_MAP.offset)?,
            float(KEY_STEERING_SCALE, DEFAULT_STEERING_MAP.scale)?,
        );
        let speed = LinearMap::new(
            float(KEY_SPEED_OFFSET, DEFAULT_SPEED_MAP.offset)?,
            float(KEY_SPEED_SCALE, DEFAULT_SPEED_MAP.scale)?,
        );
        let integer = |key: &str| -> Result<Option<usize>, EvalError> {
            lookup(metadata, key)
                .map(|v| {
                    v.trim()
                        .parse::<usize>()
                        .map_err(|_| bad(key, v, "expected a positive integer".into()))
                })
                .transpose()
        };
        let decimation = match integer(KEY_DECIMATION)? {
            Some(d) => d,
            None => {
                missing.push(KEY_DECIMATION);
                (1..=4)
                    .find(|&d| decimated_len(UST10LX_BEAMS, d).ok() == Some(input_len))
                    .ok_or_else(|| EvalError::Model {
                        model: model.display().to_string(),
                        reason: format!(
                            "takes {input_len} inputs and has no `{KEY_DECIMATION}` metadata; \
                             without it only 1081, 541 or 271 inputs (every 1st, 2nd or 4th beam \
                             of the 1081-beam scan) are understood"
                        ),
                    })?
            }
        };
        let expected = decimated_len(UST10LX_BEAMS, decimation).map_err(|e| {
            bad(
                KEY_DECIMATION,
                &decimation.to_string(),
                format!("not a decimation of the {UST10LX_BEAMS}-beam scan: {e}"),
            )
        })?;
        if expected != input_len {
            return Err(bad(
                KEY_DECIMATION,
                &decimation.to_string(),
                format!("gives {expected} beams but the model takes {input_len} inputs"),
            ));
        }
        match integer(KEY_BEAMS)? {
            Some(b) if b != input_len => {
                return Err(bad(
                    KEY_BEAMS,
                    &b.to_string(),
                    format!("the model takes {input_len} inputs"),
                ))
            }
            Some(_) => {}
            None => missing.push(KEY_BEAMS),
        }
        Ok(ModelMeta {
            beams: input_len,
            decimation,
            range_max_m,
            input_scale,
            steering,
            speed,
            missing,
        })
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
        let config = ScanConfig::new()
            .with_range_max_m(meta.range_max_m)
            .with_decimation(meta.decimation);
        let scan = |source| EvalError::Scan {
            model: model.to_string(),
            source,
        };
        Ok(match meta.beams {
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
    BeamLayout::new(
        lidar.num_beams,
        lidar.angle_min_rad() as f32,
        lidar.angle_increment_rad() as f32,
    )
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
        let command_config = CommandConfig::new(meta.steering, meta.speed);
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

    /// A generated module compiled into this binary; its metadata is read from the ONNX file it
    /// was compiled from ([`CompiledModel::onnx`]).
    pub fn compiled(
        model: &'static CompiledModel,
        lidar: &LidarConfig,
    ) -> Result<ModelPolicy, EvalError> {
        let path = PathBuf::from(model.onnx);
        let graph = tinylidar_compile::import::import_path(&path)?;
        let meta = ModelMeta::from_metadata(&path, &graph.source.metadata, model.input_len)?;
        ModelPolicy::new(model.name, meta, Box::new(CompiledNetwork { model }), lidar)
    }

    /// A generated int8 module compiled into this binary; metadata from its ONNX file.
    pub fn compiled_int8(model: &'static CompiledInt8Model, lidar: &LidarConfig) -> Result<ModelPolicy, EvalError> {
        let path = PathBuf::from(model.onnx);
        let graph = tinylidar_compile::import::import_path(&path)?;
        let meta = ModelMeta::from_metadata(&path, &graph.source.metadata, model.input_len)?;
        ModelPolicy::new(&format!("{} int8", model.name), meta, Box::new(CompiledInt8Network { model }), lidar)
    }

    /// Preprocesses `ranges` and runs the network: the raw outputs.
    pub fn outputs(&mut self, ranges: &[f32]) -> Result<Vec<f32>, String> {
        self.pipeline
            .process(ranges, &self.sensor, &mut self.input)?;
        let scale = self.meta.input_scale;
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
