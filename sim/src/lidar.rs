//! A 2D LiDAR simulated by ray marching on the distance field, as f1tenth_gym's
//! `ScanSimulator2D` does: from the sensor, step along each beam by the distance to the nearest
//! obstacle (sphere tracing) until it reaches an obstacle or the range passes the maximum. Gaussian noise (seeded) is added and the result clipped to `[0, max_range]`.
//!
//! Differences from the gym, on purpose: beam directions are exact (the gym looks sines up in a
//! 2000-entry table, a 0.18 deg quantisation); steps are shortened by the cell-quantisation error
//! and the last cells are walked exactly (see [`Lidar::trace`]), so rays cannot hop over the
//! one-pixel diagonal boundary lines of the austin/moscow maps (the gym steps the full stored
//! distance, lands up to a cell inside a wall, and can hop over such lines); leaving the map counts as
//! a hit (the gym reads a wrapped index there); noisy ranges are clipped to `[0, max_range]` (the
//! gym does not clip).
//!
//! Default layout: Hokuyo UST-10LX, 1081 beams over 270 deg (angle_min -135 deg, 0.25 deg
//! steps), 10 m range. [`LidarConfig::f1tenth_gym`] gives the gym's 1080 beams over 4.7 rad.

use rand::Rng;
use rand_distr::{Distribution, StandardNormal};
use tinylidar_runtime::contract::HOKUYO_UST10LX;

use crate::error::SimError;
use crate::map::DistanceMap;

/// Beam layout, range and noise of a simulated LiDAR.
#[derive(Debug, Clone, PartialEq)]
pub struct LidarConfig {
    /// Number of beams, evenly spaced from `-fov/2` to `+fov/2` inclusive.
    pub num_beams: usize,
    /// Field of view, rad.
    pub fov_rad: f64,
    /// Maximum range, m.
    pub max_range_m: f64,
    /// Standard deviation of the additive Gaussian range noise, m (0 for none).
    pub noise_sigma_m: f64,
    /// Sensor position ahead of the car's reference point along its heading, m.
    pub mount_offset_m: f64,
}

/// Hokuyo UST-10LX beam count (the model contract's sensor, `tinylidar_runtime::contract`).
pub const UST10LX_BEAMS: usize = HOKUYO_UST10LX.beams;
/// Hokuyo UST-10LX field of view, rad (270 deg).
pub const UST10LX_FOV_RAD: f64 = HOKUYO_UST10LX.fov_rad();
/// Hokuyo UST-10LX maximum range, m.
pub const UST10LX_MAX_RANGE_M: f64 = HOKUYO_UST10LX.range_max_m;
/// Lidar offset ahead of `base_link` used by f1tenth_gym_ros (`scan_distance_to_base_link`), m.
pub const F1TENTH_LIDAR_OFFSET_M: f64 = 0.275;
/// f1tenth_gym's default scan noise, m.
pub const GYM_NOISE_SIGMA_M: f64 = 0.01;

impl Default for LidarConfig {
    /// Hokuyo UST-10LX, gym noise (0.01 m), mounted 0.275 m ahead of the reference point (the
    /// f1tenth_gym_ros bridge's value; the gym itself defaults `lidar_dist` to 0).
    fn default() -> Self {
        LidarConfig {
            num_beams: UST10LX_BEAMS,
            fov_rad: UST10LX_FOV_RAD,
            max_range_m: UST10LX_MAX_RANGE_M,
            noise_sigma_m: GYM_NOISE_SIGMA_M,
            mount_offset_m: F1TENTH_LIDAR_OFFSET_M,
        }
    }
}

impl LidarConfig {
    /// f1tenth_gym's `ScanSimulator2D` layout: 1080 beams over 4.7 rad, 30 m range, 0.01 m noise,
    /// `lidar_dist` 0.
    pub fn f1tenth_gym() -> Self {
        LidarConfig {
            num_beams: 1080,
            fov_rad: 4.7,
            max_range_m: 30.0,
            noise_sigma_m: GYM_NOISE_SIGMA_M,
            mount_offset_m: 0.0,
        }
    }

    /// Same layout with another noise level.
    pub fn with_noise(mut self, sigma_m: f64) -> Self {
        self.noise_sigma_m = sigma_m;
        self
    }

    /// Angle between adjacent beams, rad (`fov / (n - 1)` as in the gym).
    pub fn angle_increment_rad(&self) -> f64 {
        if self.num_beams > 1 {
            self.fov_rad / (self.num_beams - 1) as f64
        } else {
            0.0
        }
    }

    /// Angle of the first beam relative to the heading, rad.
    pub fn angle_min_rad(&self) -> f64 {
        -self.fov_rad / 2.0
    }

    /// The beam layout in `f32`, as a driver builds it from the `LaserScan` message
    /// (`angle_min`, `angle_increment`) for the runtime's scan pipeline.
    pub fn layout(&self) -> tinylidar_runtime::BeamLayout {
        tinylidar_runtime::BeamLayout::new(self.num_beams, self.angle_min_rad() as f32, self.angle_increment_rad() as f32)
    }

    fn validate(&self) -> Result<(), SimError> {
        let bad = |field: &'static str, value: String, reason: &str| SimError::BadConfig {
            field,
            value,
            reason: reason.to_string(),
        };
        if self.num_beams == 0 {
            return Err(bad("num_beams", "0".into(), "must be >= 1"));
        }
        if !(self.fov_rad > 0.0 && self.fov_rad <= 2.0 * std::f64::consts::PI) {
            return Err(bad(
                "fov_rad",
                self.fov_rad.to_string(),
                "must be in (0, 2 pi]",
            ));
        }
        if !(self.max_range_m > 0.0 && self.max_range_m.is_finite()) {
            return Err(bad(
                "max_range_m",
                self.max_range_m.to_string(),
                "must be > 0",
            ));
        }
        if !(self.noise_sigma_m >= 0.0 && self.noise_sigma_m.is_finite()) {
            return Err(bad(
                "noise_sigma_m",
                self.noise_sigma_m.to_string(),
                "must be >= 0",
            ));
        }
        Ok(())
    }
}

/// A LiDAR with its precomputed beam directions.
#[derive(Debug, Clone)]
pub struct Lidar {
    /// Its configuration.
    pub config: LidarConfig,
    beam_cos: Vec<f64>,
    beam_sin: Vec<f64>,
}

/// Distance from any wall, in cells, at which the cell-by-cell walk hands back to sphere tracing.
const DDA_EXIT_CELLS: f64 = 3.0;

impl Lidar {
    /// Build a LiDAR; rejects invalid configurations.
    pub fn new(config: LidarConfig) -> Result<Lidar, SimError> {
        config.validate()?;
        let inc = config.angle_increment_rad();
        let a0 = config.angle_min_rad();
        let (beam_cos, beam_sin) = (0..config.num_beams)
            .map(|i| {
                let a = a0 + i as f64 * inc;
                (a.cos(), a.sin())
            })
            .unzip();
        Ok(Lidar {
            config,
            beam_cos,
            beam_sin,
        })
    }

    /// Beam angles relative to the heading, rad.
    pub fn beam_angles_rad(&self) -> Vec<f64> {
        let inc = self.config.angle_increment_rad();
        (0..self.config.num_beams)
            .map(|i| self.config.angle_min_rad() + i as f64 * inc)
            .collect()
    }

    /// Noise-free range along one world-frame direction `(c, s)` from `(x, y)`: the distance to
    /// the first obstacle cell the ray touches (or to the map edge), capped at the max range.
    ///
    /// Far from walls it sphere-traces: the value `d` at a cell is the distance between its
    /// centre and the nearest obstacle cell's centre; the ray point may sit half a cell diagonal
    /// from its cell centre and the obstacle cell extends as far from its own, so a step of
    /// `d - sqrt(2)` cells never enters an obstacle cell. Once that step would be under one
    /// cell it walks the grid cell by cell (Amanatides & Woo) until it enters an obstacle cell or
    /// reaches a cell `DDA_EXIT_CELLS` from any wall. The result is exact for the grid, so rays
    /// cannot hop over the one-pixel diagonal boundary lines of the austin/moscow maps.
    #[inline]
    pub fn trace(&self, map: &DistanceMap, x: f64, y: f64, c: f64, s: f64) -> f64 {
        let res = map.resolution_m();
        let inv_res = 1.0 / res;
        let max_t = self.config.max_range_m * inv_res;
        let (ox, oy) = map.world_to_grid(x, y);
        let (dx, dy) = map.world_dir_to_grid(c, s);
        let (w, h) = (map.width(), map.height());
        let dist = &map.dist_m();
        // Cell index of grid point (gx, gy), or None off the map.
        let cell_of = |gx: f64, gy: f64| -> Option<(i64, i64)> {
            if gx >= 0.0 && gy >= 0.0 && (gx as usize) < w && (gy as usize) < h {
                Some((gx as i64, gy as i64))
            } else {
                None
            }
        };
        let done = |t: f64| (t * res).min(self.config.max_range_m);
        // Ray parameter t is in cells along the unit direction.
        let mut t = 0.0f64;
        loop {
            // Sphere tracing.
            let (mut col, mut row) = loop {
                let Some((col, row)) = cell_of(ox + t * dx, oy + t * dy) else {
                    return done(t);
                };
                let d = dist[row as usize * w + col as usize] as f64 * inv_res;
                if d <= 0.0 {
                    return done(t);
                }
                let step = d - std::f64::consts::SQRT_2;
                if step < 1.0 {
                    break (col, row);
                }
                t += step;
                if t >= max_t {
                    return self.config.max_range_m;
                }
            };
            // Cell-by-cell walk from the current point.
            let (gx, gy) = (ox + t * dx, oy + t * dy);
            let step_c: i64 = if dx > 0.0 { 1 } else { -1 };
            let step_r: i64 = if dy > 0.0 { 1 } else { -1 };
            let mut t_c = if dx > 0.0 {
                t + ((col + 1) as f64 - gx) / dx
            } else if dx < 0.0 {
                t + (col as f64 - gx) / dx
            } else {
                f64::INFINITY
            };
            let mut t_r = if dy > 0.0 {
                t + ((row + 1) as f64 - gy) / dy
            } else if dy < 0.0 {
                t + (row as f64 - gy) / dy
            } else {
                f64::INFINITY
            };
            let dt_c = if dx != 0.0 {
                1.0 / dx.abs()
            } else {
                f64::INFINITY
            };
            let dt_r = if dy != 0.0 {
                1.0 / dy.abs()
            } else {
                f64::INFINITY
            };
            loop {
                if t_c < t_r {
                    t = t_c;
                    t_c += dt_c;
                    col += step_c;
                } else {
                    t = t_r;
                    t_r += dt_r;
                    row += step_r;
                }
                if t >= max_t {
                    return self.config.max_range_m;
                }
                if col < 0 || row < 0 || col as usize >= w || row as usize >= h {
                    return done(t);
                }
                let d = dist[row as usize * w + col as usize] as f64 * inv_res;
                if d <= 0.0 {
                    return done(t);
                }
                if d >= DDA_EXIT_CELLS {
                    // Back to sphere tracing, stepping from this cell's value so we always
                    // advance even if rounding puts the point in the previous cell.
                    t += d - std::f64::consts::SQRT_2;
                    if t >= max_t {
                        return self.config.max_range_m;
                    }
                    break;
                }
            }
        }
    }

    /// Scan from the car pose `(x, y, yaw)` of its reference point into `out`
    /// (`out.len()` must be `num_beams`). Noise is drawn from `rng` when `noise_sigma_m > 0`.
    pub fn scan_into<R: Rng + ?Sized>(
        &self,
        map: &DistanceMap,
        pose: [f64; 3],
        rng: &mut R,
        out: &mut [f32],
    ) {
        let (ch, sh) = (pose[2].cos(), pose[2].sin());
        let sx = pose[0] + self.config.mount_offset_m * ch;
        let sy = pose[1] + self.config.mount_offset_m * sh;
        let sigma = self.config.noise_sigma_m;
        let max_range = self.config.max_range_m;
        for (i, o) in out.iter_mut().enumerate().take(self.config.num_beams) {
            // Rotate the beam direction by the heading.
            let c = ch * self.beam_cos[i] - sh * self.beam_sin[i];
            let s = sh * self.beam_cos[i] + ch * self.beam_sin[i];
            let mut r = self.trace(map, sx, sy, c, s);
            if sigma > 0.0 {
                let n: f64 = StandardNormal.sample(rng);
                r = (r + sigma * n).clamp(0.0, max_range);
            }
            *o = r as f32;
        }
    }

    /// Scan into a new vector.
    pub fn scan<R: Rng + ?Sized>(
        &self,
        map: &DistanceMap,
        pose: [f64; 3],
        rng: &mut R,
    ) -> Vec<f32> {
        let mut out = vec![0.0; self.config.num_beams];
        self.scan_into(map, pose, rng, &mut out);
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    /// A square room: 10 m x 10 m of free space inside a one-cell wall, 0.02 m cells, origin at
    /// (-5.02, -5.02) so the inner wall faces are at x, y = +-5 m.
    fn room() -> DistanceMap {
        let res = 0.02;
        let n = 502;
        let mut obstacle = vec![false; n * n];
        for r in 0..n {
            for c in 0..n {
                if r == 0 || c == 0 || r == n - 1 || c == n - 1 {
                    obstacle[r * n + c] = true;
                }
            }
        }
        DistanceMap::from_obstacles(n, n, res, [-5.02, -5.02, 0.0], obstacle)
    }

    /// Distance from (x, y) along direction angle `a` to the square |x|, |y| = 5 (analytic).
    fn analytic(x: f64, y: f64, a: f64) -> f64 {
        let (c, s) = (a.cos(), a.sin());
        let tx = if c > 1e-12 {
            (5.0 - x) / c
        } else if c < -1e-12 {
            (-5.0 - x) / c
        } else {
            f64::INFINITY
        };
        let ty = if s > 1e-12 {
            (5.0 - y) / s
        } else if s < -1e-12 {
            (-5.0 - y) / s
        } else {
            f64::INFINITY
        };
        tx.min(ty)
    }

    #[test]
    fn default_layout_is_the_model_contracts_hokuyo() {
        // The simulated scan must reach the runtime's pipeline in the model's own layout, so the
        // resampling step passes it through bit for bit.
        let layout = LidarConfig::default().layout();
        assert_eq!(layout, tinylidar_runtime::BeamLayout::HOKUYO_UST10LX);
        assert_eq!(UST10LX_FOV_RAD, 270.0 * std::f64::consts::PI / 180.0);
    }

    #[test]
    fn ranges_in_a_square_room_match_geometry() {
        let map = room();
        let cfg = LidarConfig {
            num_beams: UST10LX_BEAMS,
            fov_rad: UST10LX_FOV_RAD,
            max_range_m: 20.0,
            noise_sigma_m: 0.0,
            mount_offset_m: 0.275,
        };
        let lidar = Lidar::new(cfg).unwrap();
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(1);
        // Car reference at (1, -2) heading 30 deg; the sensor is 0.275 m ahead.
        let yaw = 30f64.to_radians();
        let scan = lidar.scan(&map, [1.0, -2.0, yaw], &mut rng);
        let (sx, sy) = (1.0 + 0.275 * yaw.cos(), -2.0 + 0.275 * yaw.sin());
        let angles = lidar.beam_angles_rad();
        // Straight ahead (beam 540) hits the wall x = 5 or y = 5 first.
        assert!((angles[540]).abs() < 1e-12);
        let mut worst: f64 = 0.0;
        for (i, &a) in angles.iter().enumerate() {
            let want = analytic(sx, sy, yaw + a);
            let err = scan[i] as f64 - want;
            worst = worst.max(err.abs());
            // The ray stops within one or two cells (0.02 m each) of the wall face.
            assert!(err.abs() < 0.05, "beam {i}: got {} want {want}", scan[i]);
        }
        assert!(worst > 0.0);
    }

    #[test]
    fn max_range_clips_and_noise_is_seeded_and_clipped() {
        let map = room();
        let mut cfg = LidarConfig {
            max_range_m: 3.0,
            noise_sigma_m: 0.0,
            mount_offset_m: 0.0,
            ..LidarConfig::default()
        };
        let lidar = Lidar::new(cfg.clone()).unwrap();
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(3);
        let scan = lidar.scan(&map, [0.0, 0.0, 0.0], &mut rng);
        // From the centre every wall is at least 5 m away: every beam reads max range.
        assert!(scan.iter().all(|&r| r == 3.0));
        cfg.noise_sigma_m = 0.5;
        let noisy = Lidar::new(cfg).unwrap();
        let a = noisy.scan(
            &map,
            [0.0, 0.0, 0.0],
            &mut rand_chacha::ChaCha8Rng::seed_from_u64(9),
        );
        let b = noisy.scan(
            &map,
            [0.0, 0.0, 0.0],
            &mut rand_chacha::ChaCha8Rng::seed_from_u64(9),
        );
        assert_eq!(a, b, "same seed, same scan");
        assert!(a.iter().all(|&r| (0.0..=3.0).contains(&r)));
        // About half the beams get positive noise and are clipped back to 3.0.
        let clipped = a.iter().filter(|&&r| r == 3.0).count();
        assert!(clipped > 400 && clipped < 680, "{clipped}");
    }

    #[test]
    fn gym_layout_has_its_increment() {
        let l = Lidar::new(LidarConfig::f1tenth_gym()).unwrap();
        let ang = l.beam_angles_rad();
        assert_eq!(ang.len(), 1080);
        assert!((ang[0] + 2.35).abs() < 1e-12 && (ang[1079] - 2.35).abs() < 1e-12);
        let h = Lidar::new(LidarConfig::default()).unwrap();
        let ang = h.beam_angles_rad();
        assert!((ang[0] + 135f64.to_radians()).abs() < 1e-12);
        assert!((ang[1] - ang[0] - 0.25f64.to_radians()).abs() < 1e-12);
        assert!(Lidar::new(LidarConfig {
            num_beams: 0,
            ..LidarConfig::default()
        })
        .is_err());
    }
}
