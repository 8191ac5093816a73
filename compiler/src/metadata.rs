//! Model metadata: the scan layout, preprocessing and output maps a model was trained with.
//!
//! They travel inside the ONNX file as `metadata_props` (written by `models/train.py`), can be
//! overridden on the command line (`--meta key=value`), and the code generator emits them as
//! constants beside the model, so a driver configures its preprocessing and command mapping from
//! the generated module instead of repeating numbers by hand.
//!
//! The keys, their defaults and the Hokuyo UST-10LX layout are the runtime's model contract
//! ([`tinylidar_runtime::contract`], which has the table); this module parses, checks and
//! records where each value came from.
//!
//! Other `tinylidar.*` keys are rejected (a typo must not silently fall back to a default); keys
//! outside the `tinylidar.` namespace are kept in the report but otherwise ignored.

use std::fmt;

use tinylidar_runtime::contract::{default, key, ModelContract};

/// Where a metadata value came from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Origin {
    Model,
    CommandLine,
    Default,
}

impl fmt::Display for Origin {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Origin::Model => "model",
            Origin::CommandLine => "command line",
            Origin::Default => "default",
        })
    }
}

/// A value with its origin.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Entry<T> {
    pub value: T,
    pub origin: Origin,
}

/// `physical = offset + scale * model_output`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LinearMap {
    pub offset: Entry<f64>,
    pub scale: Entry<f64>,
}

/// Everything a driver needs to feed the model and read its outputs.
#[derive(Debug, Clone, PartialEq)]
pub struct Metadata {
    pub beams: Entry<usize>,
    pub decimation: Entry<usize>,
    pub angle_min_rad: Entry<f64>,
    pub angle_increment_rad: Entry<f64>,
    pub range_max_m: Entry<f64>,
    pub input_scale: Entry<f64>,
    pub steering: LinearMap,
    pub speed: LinearMap,
    /// Keys outside the `tinylidar.` namespace, as found.
    pub other: Vec<(String, String)>,
}

/// A metadata key or value we cannot use.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum MetadataError {
    #[error("metadata `{key}` = `{value}` ({origin}): {reason}")]
    Value { key: String, value: String, origin: String, reason: String },
    #[error("unknown metadata key `{key}` ({origin}); known keys: {known}")]
    UnknownKey { key: String, origin: String, known: String },
    #[error("`--meta {0}` must be key=value")]
    Syntax(String),
}

/// Every key this module understands: the contract's and the informational
/// `tinylidar.training.data` (carried through to the report).
pub const KNOWN_KEYS: &[&str] = &key::KNOWN;

impl Metadata {
    /// Builds the metadata for a model with `input_len` beams from its `metadata_props` and
    /// command-line overrides (`key=value`, applied after the model's own values).
    pub fn resolve(input_len: usize, model: &[(String, String)], overrides: &[(String, String)]) -> Result<Metadata, MetadataError> {
        let mut given: Vec<(String, String, Origin)> = Vec::new();
        let mut other = Vec::new();
        for (name, value) in model {
            if name.starts_with(key::PREFIX) {
                given.push((name.clone(), value.clone(), Origin::Model));
            } else {
                other.push((name.clone(), value.clone()));
            }
        }
        for (name, value) in overrides {
            given.push((name.clone(), value.clone(), Origin::CommandLine));
        }
        for (name, _, origin) in &given {
            if !KNOWN_KEYS.contains(&name.as_str()) {
                return Err(MetadataError::UnknownKey { key: name.clone(), origin: origin.to_string(), known: KNOWN_KEYS.join(", ") });
            }
        }
        let lookup = |name: &str| given.iter().rev().find(|(k, _, _)| k == name);
        let float = |name: &str, fallback: f64| -> Result<Entry<f64>, MetadataError> {
            match lookup(name) {
                None => Ok(Entry { value: fallback, origin: Origin::Default }),
                Some((k, v, origin)) => match v.trim().parse::<f64>() {
                    Ok(x) if x.is_finite() => Ok(Entry { value: x, origin: *origin }),
                    _ => Err(value_error(k, v, *origin, "not a finite number")),
                },
            }
        };
        let count = |name: &str, fallback: usize| -> Result<Entry<usize>, MetadataError> {
            match lookup(name) {
                None => Ok(Entry { value: fallback, origin: Origin::Default }),
                Some((k, v, origin)) => match v.trim().parse::<usize>() {
                    Ok(n) if n > 0 => Ok(Entry { value: n, origin: *origin }),
                    _ => Err(value_error(k, v, *origin, "not a positive whole number")),
                },
            }
        };
        let beams = count(key::SCAN_BEAMS, input_len)?;
        if beams.value != input_len {
            return Err(value_error(key::SCAN_BEAMS, &beams.value.to_string(), beams.origin, &format!("the model's input has {input_len} values")));
        }
        let decimation = count(key::SCAN_DECIMATION, default::decimation(input_len))?;
        let metadata = Metadata {
            beams,
            decimation,
            angle_min_rad: float(key::SCAN_ANGLE_MIN_RAD, default::ANGLE_MIN_RAD)?,
            angle_increment_rad: float(key::SCAN_ANGLE_INCREMENT_RAD, default::angle_increment_rad(decimation.value))?,
            range_max_m: float(key::SCAN_RANGE_MAX_M, default::RANGE_MAX_M)?,
            input_scale: float(key::INPUT_SCALE, default::INPUT_SCALE)?,
            steering: LinearMap {
                offset: float(key::STEERING_OFFSET, f64::from(default::STEERING.offset))?,
                scale: float(key::STEERING_SCALE, f64::from(default::STEERING.scale))?,
            },
            speed: LinearMap {
                offset: float(key::SPEED_OFFSET, f64::from(default::SPEED.offset))?,
                scale: float(key::SPEED_SCALE, f64::from(default::SPEED.scale))?,
            },
            other,
        };
        for (entry, name) in [(metadata.range_max_m, key::SCAN_RANGE_MAX_M), (metadata.angle_increment_rad, key::SCAN_ANGLE_INCREMENT_RAD)] {
            if entry.value <= 0.0 {
                return Err(value_error(name, &entry.value.to_string(), entry.origin, "must be positive"));
            }
        }
        Ok(metadata)
    }

    /// The values as the runtime's [`ModelContract`], in `f32` as the generated module's constants
    /// hold them (the same `as f32` rounding the code generator prints).
    pub fn contract(&self) -> ModelContract {
        ModelContract::from_values(
            self.beams.value,
            self.decimation.value,
            self.angle_min_rad.value as f32,
            self.angle_increment_rad.value as f32,
            self.range_max_m.value as f32,
            self.input_scale.value as f32,
            tinylidar_runtime::LinearMap::new(self.steering.offset.value as f32, self.steering.scale.value as f32),
            tinylidar_runtime::LinearMap::new(self.speed.offset.value as f32, self.speed.scale.value as f32),
        )
    }

    /// The contract keys that took their default (the model and command line gave none).
    pub fn defaulted_keys(&self) -> Vec<&'static str> {
        let origins = [
            self.beams.origin,
            self.decimation.origin,
            self.angle_min_rad.origin,
            self.angle_increment_rad.origin,
            self.range_max_m.origin,
            self.input_scale.origin,
            self.steering.offset.origin,
            self.steering.scale.origin,
            self.speed.offset.origin,
            self.speed.scale.origin,
        ];
        key::CONTRACT.into_iter().zip(origins).filter(|(_, origin)| *origin == Origin::Default).map(|(k, _)| k).collect()
    }

    /// True when every value is a default (the model carried no tinylidar metadata).
    pub fn all_defaults(&self) -> bool {
        let counts = [self.beams.origin, self.decimation.origin];
        let floats = [
            self.angle_min_rad,
            self.angle_increment_rad,
            self.range_max_m,
            self.input_scale,
            self.steering.offset,
            self.steering.scale,
            self.speed.offset,
            self.speed.scale,
        ];
        counts.into_iter().chain(floats.map(|e| e.origin)).all(|origin| origin == Origin::Default)
    }
}

fn value_error(key: &str, value: &str, origin: Origin, reason: &str) -> MetadataError {
    MetadataError::Value { key: key.to_string(), value: value.to_string(), origin: origin.to_string(), reason: reason.to_string() }
}

/// Parses one `--meta key=value` argument.
pub fn parse_override(argument: &str) -> Result<(String, String), MetadataError> {
    match argument.split_once('=') {
        Some((key, value)) if !key.trim().is_empty() => Ok((key.trim().to_string(), value.trim().to_string())),
        _ => Err(MetadataError::Syntax(argument.to_string())),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn props(pairs: &[(&str, &str)]) -> Vec<(String, String)> {
        pairs.iter().map(|(k, v)| (k.to_string(), v.to_string())).collect()
    }

    #[test]
    fn defaults_follow_the_input_length() {
        // 541 beams = every 2nd beam of 1081: increment 2 x 0.25 deg = 0.5 deg = 0.00872665 rad.
        let m = Metadata::resolve(541, &[], &[]).expect("defaults");
        assert!(m.all_defaults());
        assert_eq!(m.decimation.value, 2);
        assert!((m.angle_increment_rad.value - 0.5f64.to_radians()).abs() < 1e-12);
        assert!((m.angle_min_rad.value + 135f64.to_radians()).abs() < 1e-12);
        assert_eq!(Metadata::resolve(271, &[], &[]).expect("defaults").decimation.value, 4);
        assert_eq!(Metadata::resolve(100, &[], &[]).expect("defaults").decimation.value, 1);
    }

    #[test]
    fn defaults_are_the_runtime_contract() {
        // The compiler resolves in f64; the runtime builds its defaults in f32 from the same
        // contract: both must give the constants a generated module prints, bit for bit.
        for beams in [1081, 541, 361, 271, 100] {
            let m = Metadata::resolve(beams, &[], &[]).expect("defaults");
            assert_eq!(m.contract(), ModelContract::defaults_for(beams), "{beams} beams");
            assert_eq!(m.defaulted_keys(), key::CONTRACT.to_vec());
        }
        let m = Metadata::resolve(271, &props(&[("tinylidar.output.speed.scale", "8")]), &[]).expect("resolves");
        assert_eq!(m.contract().speed, tinylidar_runtime::LinearMap::new(0.0, 8.0));
        assert!(!m.defaulted_keys().contains(&key::SPEED_SCALE));
    }

    #[test]
    fn model_values_and_command_line_overrides() {
        let model = props(&[("tinylidar.output.speed.scale", "6.5"), ("producer", "keras"), ("tinylidar.scan.range_max_m", "10")]);
        let overrides = props(&[("tinylidar.output.speed.scale", "4")]);
        let m = Metadata::resolve(1081, &model, &overrides).expect("resolves");
        assert_eq!(m.speed.scale, Entry { value: 4.0, origin: Origin::CommandLine });
        assert_eq!(m.range_max_m, Entry { value: 10.0, origin: Origin::Model });
        assert_eq!(m.other, props(&[("producer", "keras")]));
        assert!(!m.all_defaults());
    }

    #[test]
    fn bad_values_name_the_key() {
        let error = Metadata::resolve(1081, &props(&[("tinylidar.scan.range_max_m", "ten")]), &[]).expect_err("rejected");
        assert_eq!(error.to_string(), "metadata `tinylidar.scan.range_max_m` = `ten` (model): not a finite number");
        let error = Metadata::resolve(1081, &props(&[("tinylidar.scan.beams", "541")]), &[]).expect_err("rejected");
        assert!(error.to_string().contains("the model's input has 1081 values"), "{error}");
        let error = Metadata::resolve(1081, &[], &props(&[("tinylidar.output.speed.scael", "1")])).expect_err("rejected");
        assert!(error.to_string().starts_with("unknown metadata key `tinylidar.output.speed.scael` (command line)"), "{error}");
        assert!(parse_override("novalue").is_err());
        assert_eq!(parse_override("a.b = 2").expect("parses"), ("a.b".to_string(), "2".to_string()));
    }
}
