//! Corners of a closed centerline: where it turns, by how much, how tightly, and how long the
//! straight before each one is. The training set's coverage of real race tracks is measured with
//! it (`track-coverage`): a model that never saw an acute hairpin at the end of a long straight
//! arrives there at full speed.
//!
//! The centerline is resampled every [`CornerConfig::step_m`], with the heading of a chord of
//! [`CornerConfig::chord_m`] centred on each sample; its curvature at a sample is the heading
//! change over a window of [`CornerConfig::window_m`] centred on it, divided by the window (so a
//! polyline's kinks count as the arc they approximate). A corner is a maximal run of
//! samples that turn the same way with a radius of curvature below
//! [`CornerConfig::corner_radius_m`]; a chicane is two corners, one each way. Runs whose heading
//! change is below [`CornerConfig::min_angle_deg`] are bends, not corners, and are dropped.

use crate::centerline::Centerline;

/// How corners are told from straights.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CornerConfig {
    /// Resampling step along the centerline, m.
    pub step_m: f64,
    /// Length of the chord whose direction is the heading at a sample, m: it averages out the
    /// pixel steps of a centerline traced from a map (about +-0.03 m: +-3 deg over 1 m).
    pub chord_m: f64,
    /// Curvature window, m: longer than the vertex spacing of a race map's centerline (about
    /// 0.1-0.5 m), shorter than its tightest corners (about 1 m radius, 3 m of arc for a hairpin).
    pub window_m: f64,
    /// A sample turning with a smaller radius than this is in a corner, m.
    pub corner_radius_m: f64,
    /// Turns below this heading change are not counted, degrees.
    pub min_angle_deg: f64,
}

impl Default for CornerConfig {
    fn default() -> Self {
        CornerConfig { step_m: 0.1, chord_m: 1.0, window_m: 1.0, corner_radius_m: 20.0, min_angle_deg: 20.0 }
    }
}

/// One corner.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Corner {
    /// Arc length where it begins, m.
    pub start_s_m: f64,
    /// Its length along the centerline, m.
    pub length_m: f64,
    /// Heading change, radians, positive to the left (counter-clockwise).
    pub angle_rad: f64,
    /// The tightest radius of curvature in it, m.
    pub min_radius_m: f64,
    /// Arc length from the end of the previous corner to its start: the straight (or the bends)
    /// it is approached on, m. The whole lap minus the corner when it is the only one.
    pub straight_before_m: f64,
}

/// Angle normalised into `(-pi, pi]`.
fn wrap_angle(a: f64) -> f64 {
    let a = a.rem_euclid(std::f64::consts::TAU);
    if a > std::f64::consts::PI {
        a - std::f64::consts::TAU
    } else {
        a
    }
}

/// The corners of `centerline` in driving order, starting after its longest straight run.
pub fn corners(centerline: &Centerline, cfg: &CornerConfig) -> Vec<Corner> {
    let length = centerline.length_m();
    let n = ((length / cfg.step_m).round() as usize).max(3);
    let step = length / n as f64;
    // Heading along a chord centred on the sample, not the segment's: a centerline traced from
    // a raster (the gym map's) is a staircase of 0 / 45 / 90 deg segments.
    let half_chord = cfg.chord_m / 2.0;
    let heading: Vec<f64> = (0..n)
        .map(|i| {
            let s = i as f64 * step;
            let ((a, _), (b, _)) = (centerline.sample(s - half_chord), centerline.sample(s + half_chord));
            (b[1] - a[1]).atan2(b[0] - a[0])
        })
        .collect();
    // Heading change from sample i to i + 1, so that sums over runs never wrap.
    let turn: Vec<f64> = (0..n).map(|i| wrap_angle(heading[(i + 1) % n] - heading[i])).collect();
    let half = ((cfg.window_m / step / 2.0).round() as usize).clamp(1, n / 2);
    // Curvature over the window [i - half, i + half], from the prefix sums of `turn`.
    let mut prefix = vec![0.0; 2 * n + 1];
    for i in 0..2 * n {
        prefix[i + 1] = prefix[i] + turn[i % n];
    }
    let window_turn = |i: usize| {
        let start = (i + n - half) % n;
        prefix[start + 2 * half] - prefix[start]
    };
    let curvature: Vec<f64> = (0..n).map(|i| window_turn(i) / (2 * half) as f64 / step).collect();
    let threshold = 1.0 / cfg.corner_radius_m;
    // -1, 0 or +1: which way the sample turns, if tightly enough to be in a corner.
    let side: Vec<i8> = curvature
        .iter()
        .map(|&k| if k > threshold { 1 } else if k < -threshold { -1 } else { 0 })
        .collect();

    // Start the scan at a straight sample (any, if the loop is all corner: a circle).
    let Some(first_straight) = side.iter().position(|&s| s == 0) else {
        let angle: f64 = turn.iter().sum();
        let tightest = curvature.iter().fold(0.0f64, |m, k| m.max(k.abs()));
        return vec![Corner { start_s_m: 0.0, length_m: length, angle_rad: angle, min_radius_m: 1.0 / tightest, straight_before_m: 0.0 }];
    };
    let mut runs: Vec<(usize, usize)> = Vec::new(); // [start, end) in samples after `first_straight`
    let mut i = 0;
    while i < n {
        let s = side[(first_straight + i) % n];
        if s == 0 {
            i += 1;
            continue;
        }
        let start = i;
        while i < n && side[(first_straight + i) % n] == s {
            i += 1;
        }
        runs.push((start, i));
    }
    let mut found: Vec<Corner> = Vec::new();
    // The runs kept as corners, [start, end) as in `runs`.
    let mut kept: Vec<(usize, usize)> = Vec::new();
    for &(start, end) in &runs {
        let at = |k: usize| (first_straight + k) % n;
        let angle: f64 = (start..end).map(|k| turn[at(k)]).sum();
        if angle.abs().to_degrees() < cfg.min_angle_deg {
            continue;
        }
        let tightest = (start..end).fold(0.0f64, |m, k| m.max(curvature[at(k)].abs()));
        found.push(Corner {
            start_s_m: at(start) as f64 * step,
            length_m: (end - start) as f64 * step,
            angle_rad: angle,
            min_radius_m: 1.0 / tightest,
            straight_before_m: kept.last().map_or(0.0, |&(_, e)| (start - e) as f64 * step),
        });
        kept.push((start, end));
    }
    // The first corner's approach is the end of the lap: from the last corner round to it.
    if let (Some(first), Some(&(first_start, _)), Some(&(_, last_end))) = (found.first_mut(), kept.first(), kept.last()) {
        first.straight_before_m = (first_start + n - last_end) as f64 * step;
    }
    found
}

/// Bin edges of the coverage histograms: heading change, degrees. Centred on the usual corners:
/// a 90 deg corner in 60-100, a 180 deg hairpin in 150-210, loops beyond.
pub const ANGLE_BINS_DEG: [f64; 6] = [20.0, 60.0, 100.0, 150.0, 210.0, f64::INFINITY];
/// Bin edges of the coverage histograms: tightest radius, m (the race maps' tightest are about 1 m).
pub const RADIUS_BINS_M: [f64; 6] = [0.0, 1.5, 3.0, 6.0, 12.0, f64::INFINITY];
/// An acute hairpin: at least this heading change (well beyond a right angle; the race maps'
/// hairpins turn 120-140 deg)...
pub const HAIRPIN_DEG: f64 = 110.0;
/// ...approached on at least this much straight, m.
pub const LONG_STRAIGHT_M: f64 = 15.0;

/// Corner counts of a set of tracks, by heading change, by radius, and of hairpins after long
/// straights.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct Coverage {
    /// Corners per [`ANGLE_BINS_DEG`] bin.
    pub by_angle: [usize; ANGLE_BINS_DEG.len() - 1],
    /// Corners per [`RADIUS_BINS_M`] bin.
    pub by_radius: [usize; RADIUS_BINS_M.len() - 1],
    /// Corners of at least [`HAIRPIN_DEG`] after at least [`LONG_STRAIGHT_M`] of straight.
    pub hairpins_after_straights: usize,
    /// All corners.
    pub corners: usize,
}

fn bin(edges: &[f64], v: f64) -> Option<usize> {
    edges.windows(2).position(|w| v >= w[0] && v < w[1])
}

impl Coverage {
    /// Adds the corners of one track.
    pub fn add(&mut self, corners: &[Corner]) {
        for c in corners {
            let degrees = c.angle_rad.abs().to_degrees();
            if let Some(b) = bin(&ANGLE_BINS_DEG, degrees) {
                self.by_angle[b] += 1;
            }
            if let Some(b) = bin(&RADIUS_BINS_M, c.min_radius_m) {
                self.by_radius[b] += 1;
            }
            if degrees >= HAIRPIN_DEG && c.straight_before_m >= LONG_STRAIGHT_M {
                self.hairpins_after_straights += 1;
            }
            self.corners += 1;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    fn closed(points: Vec<[f64; 2]>) -> Centerline {
        let n = points.len();
        Centerline::new("test", points, vec![1.0; n], vec![1.0; n]).expect("valid centerline")
    }

    /// A counter-clockwise stadium: straights of `straight` m, semicircles of radius `r`.
    fn stadium(straight: f64, r: f64) -> Centerline {
        let mut p = Vec::new();
        let spacing = 0.2;
        let steps = (straight / spacing) as usize;
        for i in 0..steps {
            p.push([i as f64 * spacing, -r]);
        }
        let arc = ((PI * r) / spacing) as usize;
        for i in 0..arc {
            let a = -PI / 2.0 + PI * i as f64 / arc as f64;
            p.push([straight + r * a.cos(), r * a.sin()]);
        }
        for i in 0..steps {
            p.push([straight - i as f64 * spacing, r]);
        }
        for i in 0..arc {
            let a = PI / 2.0 + PI * i as f64 / arc as f64;
            p.push([r * a.cos(), r * a.sin()]);
        }
        closed(p)
    }

    #[test]
    fn a_circle_is_one_full_turn_of_its_radius() {
        let r = 8.0;
        let circle = closed((0..400).map(|i| {
            let a = 2.0 * PI * i as f64 / 400.0;
            [r * a.cos(), r * a.sin()]
        }).collect());
        let found = corners(&circle, &CornerConfig::default());
        assert_eq!(found.len(), 1);
        assert!((found[0].angle_rad - 2.0 * PI).abs() < 1e-6, "{:?}", found[0]);
        assert!((found[0].min_radius_m - r).abs() < 0.05 * r, "{:?}", found[0]);
    }

    #[test]
    fn a_stadium_has_two_hairpins_after_its_straights() {
        let (straight, r) = (30.0, 5.0);
        let found = corners(&stadium(straight, r), &CornerConfig::default());
        assert_eq!(found.len(), 2, "{found:?}");
        for c in &found {
            assert!((c.angle_rad.to_degrees() - 180.0).abs() < 2.0, "{c:?}");
            assert!((c.min_radius_m - r).abs() < 0.1 * r, "{c:?}");
            // The window (1 m) blurs each end of a corner by half of it.
            assert!((c.straight_before_m - straight).abs() < 1.5, "{c:?}");
            assert!((c.length_m - PI * r).abs() < 1.5, "{c:?}");
        }
        let mut coverage = Coverage::default();
        coverage.add(&found);
        assert_eq!(coverage.hairpins_after_straights, 2);
        assert_eq!(coverage.by_angle, [0, 0, 0, 2, 0]);
        assert_eq!(coverage.by_radius, [0, 0, 2, 0, 0]);
    }

    #[test]
    fn clockwise_corners_are_negative_and_a_chicane_is_two_corners() {
        let reversed: Vec<[f64; 2]> = stadium(20.0, 3.0).points().iter().rev().copied().collect();
        let found = corners(&closed(reversed), &CornerConfig::default());
        assert_eq!(found.len(), 2);
        assert!(found.iter().all(|c| (c.angle_rad.to_degrees() + 180.0).abs() < 2.0), "{found:?}");

        // A loop with a chicane on its back straight: hairpin left (180 deg, r 4 m), 5 m, right
        // 45 deg then left 45 deg (r 5 m arcs, touching), 7.93 m to x = 0, and a left hairpin of
        // r 5.46 m that closes the loop exactly at the start, heading +x.
        let chicane_r = 5.0;
        let quarter = PI / 4.0;
        let lateral = 2.0 * chicane_r * (1.0 - quarter.cos());
        let along = 2.0 * chicane_r * quarter.sin();
        let pieces = [
            (20.0, 0.0),
            (PI * 4.0, PI),
            (5.0, 0.0),
            (chicane_r * quarter, -quarter),
            (chicane_r * quarter, quarter),
            (15.0 - along, 0.0),
            (PI * (8.0 + lateral) / 2.0, PI),
        ];
        let mut p: Vec<[f64; 2]> = Vec::new();
        let (mut pos, mut heading) = ([0.0f64, 0.0], 0.0f64);
        for (length, angle) in pieces {
            let steps = (length / 0.1f64).round() as usize;
            for _ in 0..steps {
                p.push(pos);
                // Midpoint rule: each chord points along the heading halfway through its step.
                let mid = heading + angle / steps as f64 / 2.0;
                pos = [pos[0] + length / steps as f64 * mid.cos(), pos[1] + length / steps as f64 * mid.sin()];
                heading += angle / steps as f64;
            }
        }
        assert!(pos[0].hypot(pos[1]) < 0.05, "the loop closes: ends at {pos:?}");
        let found = corners(&closed(p), &CornerConfig::default());
        let degrees: Vec<i64> = found.iter().map(|c| c.angle_rad.to_degrees().round() as i64).collect();
        assert_eq!(degrees.len(), 4, "{found:?}");
        let expected = [180, -45, 45, 180];
        // The chicane's arcs touch: the chord and the window blur the inflection, where a few
        // degrees of each arc cancel against the other.
        let tolerance = [2, 4, 4, 2];
        let matches = |shift: usize| (0..4).all(|i| (degrees[(i + shift) % 4] - expected[i]).abs() <= tolerance[i]);
        assert!((0..4).any(matches), "{degrees:?}");
    }

    #[test]
    fn gentle_bends_are_not_corners() {
        // A 40 m radius circle never turns tighter than the 20 m corner radius.
        let circle = closed((0..800).map(|i| {
            let a = 2.0 * PI * i as f64 / 800.0;
            [40.0 * a.cos(), 40.0 * a.sin()]
        }).collect());
        assert!(corners(&circle, &CornerConfig::default()).is_empty());
    }
}
