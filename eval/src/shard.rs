//! Sharding an evaluation over machines and merging the shards back into one report.
//!
//! The runs of an evaluation are numbered in the report's order: tracks outer, then policies,
//! then the seeded runs, so run `k` is run `k % runs` of policy `(k / runs) % policies` on
//! track `k / (runs * policies)`. Shard `i/n` (1-based `i`, `1 <= i <= n`) makes the runs with
//! `k % n == i - 1`: every shard gets a share of every cell, so shards take about the same time.
//!
//! A shard file ([`ShardReport::to_json`]) holds the settings, the tracks and policies with
//! fingerprints of their contents, and its runs. [`merge`] checks that the shards belong to one
//! evaluation (same settings, tracks, models; each run exactly once) and builds the report a
//! single unsharded run gives. Floats in a shard file are decimal strings (Rust's shortest
//! round-trip form): serde_json's default float parser may be 1 ulp off, and the merged report
//! must equal the unsharded one bit for bit.

use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};
use tinylidar_sim::expert::ExpertConfig;
use tinylidar_sim::track::Track;

use crate::error::EvalError;
use crate::policy::PolicySpec;
use crate::report::{compare, ModelInfo, Report};
use crate::run::{CellResult, EvalConfig, LoadedTrack, RunResult, TERMINATIONS};

/// The `format` tag of a shard file.
pub const SHARD_FORMAT: &str = "tinylidar-eval shard v1";

/// Which share of the runs an invocation makes: shard `index` of `count`, 1-based.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Shard {
    /// 1-based shard number, `1..=count`.
    pub index: usize,
    /// Number of shards, at least 1.
    pub count: usize,
}

impl Shard {
    /// All runs: shard 1 of 1.
    pub const WHOLE: Shard = Shard { index: 1, count: 1 };

    /// Parses `i/n` (1-based: `1/3`, `2/3`, `3/3`); the error names `--shard` and the value.
    pub fn parse(value: &str) -> Result<Shard, EvalError> {
        let bad = |reason: &str| EvalError::Config {
            field: "--shard",
            value: value.to_string(),
            reason: reason.to_string(),
        };
        let (i, n) = value
            .split_once('/')
            .ok_or_else(|| bad("expected i/n, e.g. 1/3 (i from 1 to n)"))?;
        let number = |s: &str| s.trim().parse::<usize>().ok();
        let (Some(index), Some(count)) = (number(i), number(n)) else {
            return Err(bad("expected i/n with whole numbers, e.g. 1/3 (i from 1 to n)"));
        };
        if count == 0 {
            return Err(bad("the number of shards n must be at least 1"));
        }
        if index == 0 || index > count {
            return Err(bad("shard i is 1-based and must be from 1 to n"));
        }
        Ok(Shard { index, count })
    }

    /// Whether run `k` (in the report's order) belongs to this shard.
    pub fn contains(&self, k: usize) -> bool {
        k % self.count == self.index - 1
    }
}

impl std::fmt::Display for Shard {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}/{}", self.index, self.count)
    }
}

/// A track as a shard records it: the merge requires equal names and fingerprints (the folder
/// may differ between machines; the merged report takes the first shard's).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TrackInfo {
    /// Track name (its folder's name).
    pub name: String,
    /// The folder.
    pub dir: PathBuf,
    /// FNV-1a 64 of the loaded map grid and centerline, hex.
    pub fingerprint: String,
}

/// A policy as a shard records it: the merge requires equal labels and fingerprints (the ONNX
/// path may differ between machines; the merged report takes the first shard's).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PolicyInfo {
    /// The policy as given on the command line.
    pub label: String,
    /// The ONNX file behind a model policy, canonicalised.
    pub onnx: Option<PathBuf>,
    /// FNV-1a 64, hex: of the ONNX file (`tract:`), of the contract and the outputs on fixed
    /// probe scans (`compiled:`, `int8:`), of the expert's settings (`expert`).
    pub fingerprint: String,
}

/// Everything but the runs: what every shard of one evaluation shares.
#[derive(Debug, Clone, PartialEq)]
pub struct Header {
    /// The settings.
    pub settings: EvalConfig,
    /// Control rate, Hz.
    pub control_hz: f64,
    /// The tracks, in order.
    pub tracks: Vec<TrackInfo>,
    /// The policies, in order.
    pub policies: Vec<PolicyInfo>,
    /// The model policies' preprocessing.
    pub models: Vec<ModelInfo>,
    /// Warnings (e.g. missing metadata).
    pub warnings: Vec<String>,
}

impl Header {
    /// Runs of the whole evaluation (all shards).
    pub fn total_runs(&self) -> usize {
        self.tracks.len() * self.policies.len() * self.settings.runs
    }

    /// `(track, policy, index)` of run `k`.
    pub fn slot(&self, k: usize) -> (usize, usize, usize) {
        let runs = self.settings.runs;
        let policies = self.policies.len();
        (k / (runs * policies), (k / runs) % policies, k % runs)
    }

    /// The report from all runs, `runs[k]` being run `k`.
    pub fn report(&self, runs: Vec<RunResult>) -> Report {
        let per_cell = self.settings.runs;
        let mut runs = runs.into_iter();
        let mut cells = Vec::new();
        for track in &self.tracks {
            for policy in &self.policies {
                let cell_runs: Vec<RunResult> = runs.by_ref().take(per_cell).collect();
                cells.push(CellResult::from_runs(
                    policy.label.clone(),
                    policy.onnx.clone(),
                    &track.name,
                    cell_runs,
                ));
            }
        }
        let comparisons = compare(&cells);
        Report {
            settings: self.settings.clone(),
            control_hz: self.control_hz,
            tracks: self.tracks.iter().map(|t| t.dir.clone()).collect(),
            models: self.models.clone(),
            cells,
            comparisons,
            warnings: self.warnings.clone(),
        }
    }
}

/// The runs one shard made, with the header of the evaluation.
#[derive(Debug, Clone, PartialEq)]
pub struct ShardReport {
    /// Which shard.
    pub shard: Shard,
    /// The evaluation.
    pub header: Header,
    /// `(k, run)` in increasing `k`.
    pub runs: Vec<(usize, RunResult)>,
}

/// 64-bit FNV-1a, enough to tell different models or maps apart (not a security hash).
#[derive(Debug, Clone, Copy)]
struct Fnv(u64);

impl Fnv {
    const OFFSET_BASIS: u64 = 0xcbf2_9ce4_8422_2325;
    const PRIME: u64 = 0x0000_0100_0000_01b3;

    fn new() -> Fnv {
        Fnv(Self::OFFSET_BASIS)
    }

    fn bytes(&mut self, bytes: &[u8]) -> &mut Fnv {
        for &b in bytes {
            self.0 = (self.0 ^ u64::from(b)).wrapping_mul(Self::PRIME);
        }
        self
    }

    fn f64s(&mut self, values: &[f64]) -> &mut Fnv {
        for v in values {
            self.bytes(&v.to_le_bytes());
        }
        self
    }

    fn hex(&self) -> String {
        format!("{:016x}", self.0)
    }
}

/// Fingerprint of a loaded track: its name, map grid and centerline.
pub fn track_fingerprint(track: &Track) -> String {
    let map = &track.map;
    let c = &track.centerline;
    let mut h = Fnv::new();
    h.bytes(track.name.as_bytes())
        .bytes(&(map.width() as u64).to_le_bytes())
        .bytes(&(map.height() as u64).to_le_bytes())
        .f64s(&[map.resolution_m()])
        .f64s(&map.origin());
    let obstacles: Vec<u8> = map.obstacle().iter().map(|&o| u8::from(o)).collect();
    h.bytes(&obstacles);
    for p in c.points() {
        h.f64s(p);
    }
    h.f64s(c.width_left_m()).f64s(c.width_right_m());
    h.hex()
}

/// Probe scans for a compiled model's fingerprint: ranges of 1 to 6 m in a fixed pattern.
const PROBE_SCANS: usize = 3;
const PROBE_MIN_M: f32 = 1.0;
const PROBE_STEP_M: f32 = 0.1;
const PROBE_LEVELS: usize = 50;

fn probe_fingerprint(label: &str, contract: &impl std::fmt::Debug, input_len: usize, run: impl Fn(&[f32]) -> Vec<f32>) -> String {
    let mut h = Fnv::new();
    h.bytes(label.as_bytes()).bytes(format!("{contract:?}").as_bytes());
    for p in 0..PROBE_SCANS {
        // Coprime strides give each probe a different, non-constant scan.
        let scan: Vec<f32> = (0..input_len)
            .map(|i| PROBE_MIN_M + ((i * 7 + p * 13) % PROBE_LEVELS) as f32 * PROBE_STEP_M)
            .collect();
        for out in run(&scan) {
            h.bytes(&out.to_le_bytes());
        }
    }
    h.hex()
}

/// Fingerprint of a policy (see [`PolicyInfo::fingerprint`]).
pub fn policy_fingerprint(spec: &PolicySpec) -> Result<String, EvalError> {
    Ok(match spec {
        PolicySpec::Expert => {
            let mut h = Fnv::new();
            h.bytes(format!("expert {:?}", ExpertConfig::default()).as_bytes());
            h.hex()
        }
        PolicySpec::Tract(path) => {
            let bytes = std::fs::read(path).map_err(|source| EvalError::Read {
                path: path.clone(),
                source,
            })?;
            let mut h = Fnv::new();
            h.bytes(&bytes);
            h.hex()
        }
        PolicySpec::Compiled(m) => probe_fingerprint(&spec.label(), &m.contract, m.input_len, |s| m.run(s)),
        PolicySpec::Int8(m) => probe_fingerprint(&spec.label(), &m.contract, m.input_len, |s| m.run(s)),
    })
}

/// The header of an evaluation of `specs` on `tracks` with `cfg`.
pub fn header(specs: &[PolicySpec], tracks: &[LoadedTrack], cfg: &EvalConfig) -> Result<Header, EvalError> {
    let (models, warnings) = crate::inspect_models(specs)?;
    let policies = specs
        .iter()
        .map(|s| {
            Ok(PolicyInfo {
                label: s.label(),
                onnx: s.onnx_file(),
                fingerprint: policy_fingerprint(s)?,
            })
        })
        .collect::<Result<Vec<_>, EvalError>>()?;
    Ok(Header {
        settings: cfg.clone(),
        control_hz: 1.0 / tinylidar_sim::sim::CONTROL_PERIOD_S,
        tracks: tracks
            .iter()
            .map(|t| TrackInfo {
                name: t.track.name.clone(),
                dir: t.dir.clone(),
                fingerprint: track_fingerprint(&t.track),
            })
            .collect(),
        policies,
        models,
        warnings,
    })
}

// The file format: the same data with every float as an exact decimal string.

fn x64(v: f64) -> String {
    format!("{v:?}")
}

fn x32(v: f32) -> String {
    format!("{v:?}")
}

#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct FileSettings {
    runs: usize,
    laps: usize,
    timeout_s: String,
    noise_sigma_m: String,
    seed: u64,
}

#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct FileModel {
    policy: String,
    beams: usize,
    decimation: usize,
    range_max_m: String,
    input_scale: String,
    steering_map: [String; 2],
    speed_map: [String; 2],
    defaulted: Vec<String>,
}

#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct FileRun {
    /// Run number `k` in the report's order.
    run: usize,
    track: String,
    policy: String,
    index: usize,
    seed: u64,
    termination: String,
    completed: bool,
    lap_times_s: Vec<String>,
    progress: String,
    time_s: String,
    start_pose: [String; 3],
    fail_safe_steps: usize,
    wall_s: String,
}

#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct ShardFile {
    format: String,
    version: String,
    shard: String,
    total_runs: usize,
    settings: FileSettings,
    control_hz: String,
    tracks: Vec<TrackInfo>,
    policies: Vec<PolicyInfo>,
    models: Vec<FileModel>,
    warnings: Vec<String>,
    runs: Vec<FileRun>,
}

impl ShardReport {
    /// The shard file: pretty JSON, floats as exact decimal strings.
    pub fn to_json(&self) -> String {
        let h = &self.header;
        let file = ShardFile {
            format: SHARD_FORMAT.to_string(),
            version: env!("CARGO_PKG_VERSION").to_string(),
            shard: self.shard.to_string(),
            total_runs: h.total_runs(),
            settings: FileSettings {
                runs: h.settings.runs,
                laps: h.settings.laps,
                timeout_s: x64(h.settings.timeout_s),
                noise_sigma_m: x64(h.settings.noise_sigma_m),
                seed: h.settings.seed,
            },
            control_hz: x64(h.control_hz),
            tracks: h.tracks.clone(),
            policies: h.policies.clone(),
            models: h
                .models
                .iter()
                .map(|m| FileModel {
                    policy: m.policy.clone(),
                    beams: m.beams,
                    decimation: m.decimation,
                    range_max_m: x32(m.range_max_m),
                    input_scale: x32(m.input_scale),
                    steering_map: m.steering_map.map(x32),
                    speed_map: m.speed_map.map(x32),
                    defaulted: m.defaulted.clone(),
                })
                .collect(),
            warnings: h.warnings.clone(),
            runs: self
                .runs
                .iter()
                .map(|(k, r)| {
                    let (t, p, index) = h.slot(*k);
                    FileRun {
                        run: *k,
                        track: h.tracks[t].name.clone(),
                        policy: h.policies[p].label.clone(),
                        index,
                        seed: r.seed,
                        termination: r.termination.to_string(),
                        completed: r.completed,
                        lap_times_s: r.lap_times_s.iter().copied().map(x64).collect(),
                        progress: x64(r.progress),
                        time_s: x64(r.time_s),
                        start_pose: r.start_pose.map(x64),
                        fail_safe_steps: r.fail_safe_steps,
                        wall_s: x64(r.wall_s),
                    }
                })
                .collect(),
        };
        // Plain data (strings, integers, vectors) always serialises.
        serde_json::to_string_pretty(&file).unwrap_or_else(|e| format!("{{\"error\": \"{e}\"}}"))
    }

    /// Reads a shard file; the error names `path` and what is wrong.
    pub fn from_json(path: &Path, text: &str) -> Result<ShardReport, EvalError> {
        let bad = |reason: String| EvalError::Merge {
            path: path.to_path_buf(),
            reason,
        };
        let file: ShardFile = serde_json::from_str(text)
            .map_err(|e| bad(format!("not a tinylidar-eval shard file ({SHARD_FORMAT}): {e}")))?;
        if file.format != SHARD_FORMAT {
            return Err(bad(format!("format `{}`, expected `{SHARD_FORMAT}`", file.format)));
        }
        let f64_of = |what: &str, s: &str| {
            s.parse::<f64>()
                .map_err(|_| bad(format!("{what} = `{s}` is not a number")))
        };
        let f32_of = |what: &str, s: &str| {
            s.parse::<f32>()
                .map_err(|_| bad(format!("{what} = `{s}` is not a number")))
        };
        let shard = Shard::parse(&file.shard).map_err(|e| bad(e.to_string()))?;
        let settings = EvalConfig {
            runs: file.settings.runs,
            laps: file.settings.laps,
            timeout_s: f64_of("settings.timeout_s", &file.settings.timeout_s)?,
            noise_sigma_m: f64_of("settings.noise_sigma_m", &file.settings.noise_sigma_m)?,
            seed: file.settings.seed,
        };
        settings.validate().map_err(|e| bad(e.to_string()))?;
        let mut models = Vec::new();
        for m in &file.models {
            let pair = |what: &str, v: &[String; 2]| -> Result<[f32; 2], EvalError> {
                Ok([f32_of(what, &v[0])?, f32_of(what, &v[1])?])
            };
            models.push(ModelInfo {
                policy: m.policy.clone(),
                beams: m.beams,
                decimation: m.decimation,
                range_max_m: f32_of("range_max_m", &m.range_max_m)?,
                input_scale: f32_of("input_scale", &m.input_scale)?,
                steering_map: pair("steering_map", &m.steering_map)?,
                speed_map: pair("speed_map", &m.speed_map)?,
                defaulted: m.defaulted.clone(),
            });
        }
        let header = Header {
            settings,
            control_hz: f64_of("control_hz", &file.control_hz)?,
            tracks: file.tracks,
            policies: file.policies,
            models,
            warnings: file.warnings,
        };
        if header.total_runs() != file.total_runs {
            return Err(bad(format!(
                "total_runs = {} but {} tracks x {} policies x {} runs = {}",
                file.total_runs,
                header.tracks.len(),
                header.policies.len(),
                header.settings.runs,
                header.total_runs()
            )));
        }
        let mut runs = Vec::with_capacity(file.runs.len());
        for r in &file.runs {
            if r.run >= header.total_runs() || !shard.contains(r.run) {
                return Err(bad(format!("run {} does not belong to shard {shard} of {} runs", r.run, header.total_runs())));
            }
            let (t, p, index) = header.slot(r.run);
            if r.track != header.tracks[t].name || r.policy != header.policies[p].label || r.index != index {
                return Err(bad(format!(
                    "run {} is {} on {} run {}, but run {} is {} on {} run {index}",
                    r.run, r.policy, r.track, r.index, r.run, header.policies[p].label, header.tracks[t].name
                )));
            }
            let termination = TERMINATIONS
                .iter()
                .copied()
                .find(|t| *t == r.termination)
                .ok_or_else(|| bad(format!("run {}: termination `{}` is none of {TERMINATIONS:?}", r.run, r.termination)))?;
            let what = format!("run {}", r.run);
            runs.push((
                r.run,
                RunResult {
                    seed: r.seed,
                    termination,
                    completed: r.completed,
                    lap_times_s: r
                        .lap_times_s
                        .iter()
                        .map(|s| f64_of(&what, s))
                        .collect::<Result<_, _>>()?,
                    progress: f64_of(&what, &r.progress)?,
                    time_s: f64_of(&what, &r.time_s)?,
                    start_pose: [
                        f64_of(&what, &r.start_pose[0])?,
                        f64_of(&what, &r.start_pose[1])?,
                        f64_of(&what, &r.start_pose[2])?,
                    ],
                    fail_safe_steps: r.fail_safe_steps,
                    wall_s: f64_of(&what, &r.wall_s)?,
                    trace: Vec::new(),
                },
            ));
        }
        Ok(ShardReport { shard, header, runs })
    }
}

/// The first difference between two headers that makes them different evaluations, if any
/// (folders and ONNX paths may differ: they depend on the machine).
fn header_mismatch(a: &Header, b: &Header) -> Option<String> {
    let (sa, sb) = (&a.settings, &b.settings);
    let fields: [(&str, String, String); 5] = [
        ("runs", sa.runs.to_string(), sb.runs.to_string()),
        ("laps", sa.laps.to_string(), sb.laps.to_string()),
        ("timeout_s", x64(sa.timeout_s), x64(sb.timeout_s)),
        ("noise_sigma_m", x64(sa.noise_sigma_m), x64(sb.noise_sigma_m)),
        ("seed", sa.seed.to_string(), sb.seed.to_string()),
    ];
    for (name, va, vb) in fields {
        if va != vb {
            return Some(format!("settings.{name} = {vb}, the first shard has {va}"));
        }
    }
    if a.control_hz != b.control_hz {
        return Some(format!("control_hz = {}, the first shard has {}", b.control_hz, a.control_hz));
    }
    let names = |t: &[TrackInfo]| t.iter().map(|t| t.name.clone()).collect::<Vec<_>>();
    if names(&a.tracks) != names(&b.tracks) {
        return Some(format!("tracks {:?}, the first shard has {:?}", names(&b.tracks), names(&a.tracks)));
    }
    for (ta, tb) in a.tracks.iter().zip(&b.tracks) {
        if ta.fingerprint != tb.fingerprint {
            return Some(format!(
                "track {} has fingerprint {} ({}), the first shard's has {} ({}): different maps",
                tb.name,
                tb.fingerprint,
                tb.dir.display(),
                ta.fingerprint,
                ta.dir.display()
            ));
        }
    }
    let labels = |p: &[PolicyInfo]| p.iter().map(|p| p.label.clone()).collect::<Vec<_>>();
    if labels(&a.policies) != labels(&b.policies) {
        return Some(format!("policies {:?}, the first shard has {:?}", labels(&b.policies), labels(&a.policies)));
    }
    for (pa, pb) in a.policies.iter().zip(&b.policies) {
        if pa.fingerprint != pb.fingerprint {
            return Some(format!(
                "policy {} has model fingerprint {}, the first shard's has {}: different models",
                pb.label, pb.fingerprint, pa.fingerprint
            ));
        }
    }
    if a.models != b.models {
        return Some("the models' preprocessing or output maps differ from the first shard's".to_string());
    }
    None
}

/// Merges shard files (`(path, shard)`, any order) into the report of the whole evaluation.
/// Rejects, naming the file: different settings, tracks or models than the first file, a
/// different shard count, a shard given twice, a missing shard.
pub fn merge(shards: &[(PathBuf, ShardReport)]) -> Result<Report, EvalError> {
    let Some((first_path, first)) = shards.first() else {
        return Err(EvalError::Config {
            field: "merge",
            value: "no files".into(),
            reason: "give the shard files to merge".into(),
        });
    };
    let count = first.shard.count;
    let mut owner: Vec<Option<&Path>> = vec![None; count];
    for (path, s) in shards {
        let bad = |reason: String| EvalError::Merge {
            path: path.clone(),
            reason,
        };
        if let Some(reason) = header_mismatch(&first.header, &s.header) {
            return Err(bad(format!("{reason} ({}): not the same evaluation", first_path.display())));
        }
        if s.shard.count != count {
            return Err(bad(format!(
                "is shard {} but {} is shard {}: different shard counts",
                s.shard,
                first_path.display(),
                first.shard
            )));
        }
        if let Some(other) = owner[s.shard.index - 1] {
            return Err(bad(format!("is shard {}, as is {}: overlapping shards", s.shard, other.display())));
        }
        owner[s.shard.index - 1] = Some(path);
    }
    let missing: Vec<String> = owner
        .iter()
        .enumerate()
        .filter(|(_, o)| o.is_none())
        .map(|(i, _)| format!("{}/{count}", i + 1))
        .collect();
    if !missing.is_empty() {
        return Err(EvalError::Merge {
            path: first_path.clone(),
            reason: format!("shard(s) {} missing: give all {count} shards of this evaluation", missing.join(", ")),
        });
    }
    let total = first.header.total_runs();
    let mut runs: Vec<Option<RunResult>> = vec![None; total];
    for (path, s) in shards {
        for (k, r) in &s.runs {
            let Some(slot) = runs.get_mut(*k) else {
                return Err(EvalError::Merge {
                    path: path.clone(),
                    reason: format!("run {k} is beyond the evaluation's {total} runs"),
                });
            };
            if slot.replace(r.clone()).is_some() {
                return Err(EvalError::Merge {
                    path: path.clone(),
                    reason: format!("run {k} is given twice"),
                });
            }
        }
    }
    let mut all = Vec::with_capacity(total);
    for (k, r) in runs.into_iter().enumerate() {
        let shard = k % count;
        all.push(r.ok_or_else(|| EvalError::Merge {
            path: owner[shard].map(Path::to_path_buf).unwrap_or_else(|| first_path.clone()),
            reason: format!("run {k} is missing (shard {}/{count} must hold it)", shard + 1),
        })?);
    }
    Ok(first.header.report(all))
}
