//! The simulator: one car on one track, stepped at the control rate with the LiDAR scanned
//! after each control period.

use std::sync::Arc;

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

use crate::centerline::LapCounter;
use crate::collision::footprint_collides;
use crate::dynamics::{idx, Integrator, Vehicle, VehicleParams, PHYSICS_DT_S};
use crate::error::SimError;
use crate::lidar::{Lidar, LidarConfig};
use crate::track::Track;

/// Control period of the paper's setup, seconds: one command per Hokuyo scan (40 Hz, 0.025 s).
pub const CONTROL_PERIOD_S: f64 = 1.0 / tinylidar_runtime::contract::HOKUYO_UST10LX.scan_hz;

/// A driving command: desired steering angle and speed (what f1tenth_gym's `step` takes).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Action {
    /// Desired front steering angle, rad (positive = left).
    pub steer_rad: f64,
    /// Desired speed, m/s.
    pub speed_m_s: f64,
}

/// Simulator settings.
#[derive(Debug, Clone)]
pub struct SimConfig {
    /// Vehicle parameters (gym defaults).
    pub vehicle: VehicleParams,
    /// Integration scheme (gym default RK4).
    pub integrator: Integrator,
    /// The LiDAR; `None` skips scanning (faster, for expert-only runs).
    pub lidar: Option<LidarConfig>,
    /// Control period, s; must be a whole number of physics substeps.
    pub control_period_s: f64,
    /// Physics substep, s.
    pub physics_dt_s: f64,
}

impl Default for SimConfig {
    fn default() -> Self {
        SimConfig {
            vehicle: VehicleParams::default(),
            integrator: Integrator::Rk4,
            lidar: Some(LidarConfig::default()),
            control_period_s: CONTROL_PERIOD_S,
            physics_dt_s: PHYSICS_DT_S,
        }
    }
}

/// What a policy sees after each control period.
#[derive(Debug, Clone, Copy)]
pub struct Observation<'a> {
    /// Simulated time since reset, s.
    pub time_s: f64,
    /// Pose `(x, y, yaw)` of the car's reference point.
    pub pose: [f64; 3],
    /// Speed, m/s.
    pub speed_m_s: f64,
    /// Actual front steering angle, rad.
    pub steer_rad: f64,
    /// Yaw rate, rad/s.
    pub yaw_rate_rad_s: f64,
    /// The latest scan (empty when the LiDAR is off).
    pub scan: &'a [f32],
    /// Arc length on the centerline, m.
    pub s_m: f64,
    /// Lateral offset from the centerline, m (left positive).
    pub lateral_m: f64,
    /// Unwrapped progress since reset, m.
    pub progress_m: f64,
    /// Laps completed.
    pub laps: usize,
    /// Whether the car has hit a wall.
    pub collided: bool,
}

/// One car on one track.
#[derive(Debug, Clone)]
pub struct Simulator {
    track: Arc<Track>,
    config: SimConfig,
    substeps: usize,
    vehicle: Vehicle,
    lidar: Option<Lidar>,
    rng: ChaCha8Rng,
    substeps_done: u64,
    time_s: f64,
    scan: Vec<f32>,
    laps: LapCounter,
    lateral_m: f64,
    collided: bool,
}

impl Simulator {
    /// Build a simulator with the car at rest at the centerline's start.
    pub fn new(track: Arc<Track>, config: SimConfig) -> Result<Simulator, SimError> {
        let ratio = config.control_period_s / config.physics_dt_s;
        let substeps = ratio.round();
        if config.physics_dt_s.is_nan()
            || config.physics_dt_s <= 0.0
            || substeps < 1.0
            || (ratio - substeps).abs() > 1e-9
        {
            return Err(SimError::BadConfig {
                field: "control_period_s",
                value: config.control_period_s.to_string(),
                reason: format!(
                    "must be a positive whole multiple of physics_dt_s = {}",
                    config.physics_dt_s
                ),
            });
        }
        let lidar = config.lidar.clone().map(Lidar::new).transpose()?;
        let start = track.pose_at(0.0, 0.0, 0.0);
        let vehicle = Vehicle::new(
            config.vehicle,
            config.integrator,
            config.physics_dt_s,
            start,
        );
        let laps = LapCounter::new(&track.centerline, [start[0], start[1]]);
        let mut sim = Simulator {
            substeps: substeps as usize,
            vehicle,
            lidar,
            rng: ChaCha8Rng::seed_from_u64(0),
            substeps_done: 0,
            time_s: 0.0,
            scan: Vec::new(),
            laps,
            lateral_m: 0.0,
            collided: false,
            track,
            config,
        };
        sim.reset(start, 0)?;
        Ok(sim)
    }

    /// Put the car at rest at `pose`, reseed the scan noise, zero the clock and the lap counter,
    /// and take the first scan. Rejects a non-finite pose.
    pub fn reset(&mut self, pose: [f64; 3], noise_seed: u64) -> Result<(), SimError> {
        if !pose.iter().all(|v| v.is_finite()) {
            return Err(SimError::BadConfig {
                field: "pose",
                value: format!("{pose:?}"),
                reason: "must be finite".into(),
            });
        }
        self.vehicle.reset(pose);
        self.rng = ChaCha8Rng::seed_from_u64(noise_seed);
        self.substeps_done = 0;
        self.time_s = 0.0;
        self.laps = LapCounter::new(&self.track.centerline, [pose[0], pose[1]]);
        self.lateral_m = self.track.centerline.project([pose[0], pose[1]]).lateral_m;
        let p = &self.config.vehicle;
        self.collided = footprint_collides(&self.track.map, pose, p.length_m, p.width_m);
        self.rescan();
        Ok(())
    }

    fn rescan(&mut self) {
        if let Some(lidar) = &self.lidar {
            self.scan.resize(lidar.config.num_beams, 0.0);
            lidar.scan_into(
                &self.track.map,
                self.vehicle.pose(),
                &mut self.rng,
                &mut self.scan,
            );
        } else {
            self.scan.clear();
        }
    }

    /// Apply `action` for one control period (held over the physics substeps). A non-finite
    /// steering angle or speed is replaced by 0. After a collision the car stays stopped.
    pub fn step(&mut self, action: Action) {
        let p = self.config.vehicle;
        for _ in 0..self.substeps {
            if !self.collided {
                let steer = if action.steer_rad.is_finite() {
                    action.steer_rad
                } else {
                    0.0
                };
                let speed = if action.speed_m_s.is_finite() {
                    action.speed_m_s
                } else {
                    0.0
                };
                self.vehicle.step(steer, speed);
                let pose = self.vehicle.pose();
                if footprint_collides(&self.track.map, pose, p.length_m, p.width_m) {
                    self.collided = true;
                    self.vehicle.halt();
                }
            }
            self.substeps_done += 1;
        }
        // Counted, not summed, so the clock does not drift: 40 steps are exactly 1 s.
        self.time_s = self.substeps_done as f64 * self.config.physics_dt_s;
        let pose = self.vehicle.pose();
        let pr = self
            .laps
            .update(&self.track.centerline, [pose[0], pose[1]], self.time_s);
        self.lateral_m = pr.lateral_m;
        self.rescan();
    }

    /// The current observation.
    pub fn observation(&self) -> Observation<'_> {
        let s = &self.vehicle.state;
        Observation {
            time_s: self.time_s,
            pose: self.vehicle.pose(),
            speed_m_s: s[idx::V],
            steer_rad: s[idx::DELTA],
            yaw_rate_rad_s: s[idx::PSI_DOT],
            scan: &self.scan,
            s_m: self.laps.s_m(),
            lateral_m: self.lateral_m,
            progress_m: self.laps.progress_m,
            laps: self.laps.laps(),
            collided: self.collided,
        }
    }

    /// The track.
    pub fn track(&self) -> &Arc<Track> {
        &self.track
    }

    /// The configuration.
    pub fn config(&self) -> &SimConfig {
        &self.config
    }

    /// The vehicle (state, parameters).
    pub fn vehicle(&self) -> &Vehicle {
        &self.vehicle
    }

    /// The lap counter.
    pub fn lap_counter(&self) -> &LapCounter {
        &self.laps
    }

    /// The LiDAR, if enabled.
    pub fn lidar(&self) -> Option<&Lidar> {
        self.lidar.as_ref()
    }
}
