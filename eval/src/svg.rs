//! Hand-written SVG plots, as in the paper's figures: each run's trajectory on the map coloured by
//! speed, and speed over time. World `y` points up, so it is flipped into SVG's downward `y`.
//!
//! Structure (what tests and readers can rely on): every run is one `<g class="run">` in the
//! trajectory plot (holding one `<path>` per speed band it passes through) and one
//! `<path class="run">` in the speed plot.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use tinylidar_sim::track::Track;

use crate::error::EvalError;
use crate::run::CellResult;

/// Width of the trajectory plot's drawing area, px.
const MAP_PLOT_WIDTH_PX: f64 = 900.0;
/// Margin around the track in the trajectory plot, m.
const MAP_MARGIN_M: f64 = 1.5;
/// Speed plot size, px.
const SPEED_PLOT_SIZE_PX: (f64, f64) = (900.0, 360.0);
/// Colour bands of the speed scale, slow (dark blue) to fast (yellow), viridis-like.
const SPEED_COLOURS: [&str; 10] = [
    "#440154", "#482878", "#3e4989", "#31688e", "#26828e", "#1f9e89", "#35b779", "#6ece58",
    "#b5de2b", "#fde725",
];
/// Line colours of the runs in the speed plot.
const RUN_COLOURS: [&str; 10] = [
    "#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f",
    "#bcbd22", "#17becf",
];

/// Escapes text for XML content and attribute values.
pub fn xml_escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// The highest speed any run of `cell` reached (at least 1 m/s, so the scale is never empty).
fn speed_max(cell: &CellResult) -> f64 {
    cell.runs
        .iter()
        .flat_map(|r| r.trace.iter().map(|p| p[3]))
        .filter(|v| v.is_finite())
        .fold(1.0, f64::max)
}

/// Each run's trajectory over the track's walls, coloured by speed.
pub fn trajectory_svg(track: &Track, cell: &CellResult) -> String {
    let cl = &track.centerline;
    let wmax = cl
        .width_left_m()
        .iter()
        .chain(cl.width_right_m())
        .fold(0.0f64, |a, &b| a.max(b));
    let (mut x0, mut y0, mut x1, mut y1) = (f64::MAX, f64::MAX, f64::MIN, f64::MIN);
    for p in cl.points() {
        x0 = x0.min(p[0]);
        y0 = y0.min(p[1]);
        x1 = x1.max(p[0]);
        y1 = y1.max(p[1]);
    }
    let pad = wmax + MAP_MARGIN_M;
    let (x0, y0, x1, y1) = (x0 - pad, y0 - pad, x1 + pad, y1 + pad);
    let k = MAP_PLOT_WIDTH_PX / (x1 - x0).max(1e-6);
    let (w, h) = ((x1 - x0) * k, (y1 - y0) * k);
    let legend_h = 60.0;
    let px = |x: f64| (x - x0) * k;
    let py = |y: f64| (y1 - y) * k;

    let mut s = String::new();
    let _ = writeln!(
        s,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{w:.0}" height="{:.0}" viewBox="0 0 {w:.1} {:.1}">"#,
        h + legend_h,
        h + legend_h
    );
    let _ = writeln!(
        s,
        "<title>{} on {}: trajectories coloured by speed</title>",
        xml_escape(&cell.policy),
        xml_escape(&cell.track)
    );
    let _ = writeln!(
        s,
        r##"<rect x="0" y="0" width="{w:.1}" height="{:.1}" fill="#ffffff"/>"##,
        h + legend_h
    );

    // Walls: obstacle cells next to free space, merged into horizontal runs per grid row.
    let map = &track.map;
    let res = map.resolution_m();
    let obstacle = map.obstacle();
    let (mw, mh) = (map.width(), map.height());
    let is_obs = |r: usize, c: usize| obstacle.get(r * mw + c).copied().unwrap_or(true);
    let mut walls = String::new();
    for r in 0..mh {
        let mut run_start: Option<(usize, f64, f64)> = None;
        for c in 0..=mw {
            let boundary = c < mw && is_obs(r, c) && {
                let (cx, cy) = map.cell_center(r, c);
                cx >= x0
                    && cx <= x1
                    && cy >= y0
                    && cy <= y1
                    && ((r > 0 && !is_obs(r - 1, c))
                        || (r + 1 < mh && !is_obs(r + 1, c))
                        || (c > 0 && !is_obs(r, c - 1))
                        || (c + 1 < mw && !is_obs(r, c + 1)))
            };
            match (boundary, run_start) {
                (true, None) => {
                    let (cx, cy) = map.cell_center(r, c);
                    run_start = Some((c, cx - res / 2.0, cy + res / 2.0));
                }
                (false, Some((c0, sx, sy))) => {
                    let len = (c - c0) as f64 * res * k;
                    let _ = write!(
                        walls,
                        "M{:.1} {:.1}h{len:.1}v{:.2}h{:.1}z",
                        px(sx),
                        py(sy),
                        res * k,
                        -len
                    );
                    run_start = None;
                }
                _ => {}
            }
        }
    }
    let _ = writeln!(
        s,
        r##"<path class="walls" fill="#333333" stroke="none" d="{walls}"/>"##
    );

    // Centerline, dashed.
    let mut d = String::new();
    for (i, p) in cl.points().iter().enumerate() {
        let _ = write!(
            d,
            "{}{:.1} {:.1}",
            if i == 0 { "M" } else { "L" },
            px(p[0]),
            py(p[1])
        );
    }
    let _ = writeln!(
        s,
        r##"<path class="centerline" fill="none" stroke="#bbbbbb" stroke-width="1" stroke-dasharray="4 4" d="{d}Z"/>"##
    );

    let vmax = speed_max(cell);
    let band = |v: f64| {
        let b = (v.max(0.0) / vmax * SPEED_COLOURS.len() as f64) as usize;
        b.min(SPEED_COLOURS.len() - 1)
    };
    for run in &cell.runs {
        let _ = writeln!(
            s,
            r#"<g class="run" data-seed="{}" data-termination="{}">"#,
            run.seed, run.termination
        );
        let mut bands: Vec<String> = vec![String::new(); SPEED_COLOURS.len()];
        for pair in run.trace.windows(2) {
            let (a, b) = (pair[0], pair[1]);
            let _ = write!(
                bands[band(0.5 * (a[3] + b[3]))],
                "M{:.1} {:.1}L{:.1} {:.1}",
                px(a[1]),
                py(a[2]),
                px(b[1]),
                py(b[2])
            );
        }
        if run.trace.len() < 2 {
            if let Some(p) = run.trace.first() {
                let _ = write!(bands[band(p[3])], "M{:.1} {:.1}l0 0", px(p[1]), py(p[2]));
            }
        }
        for (colour, d) in SPEED_COLOURS.iter().zip(&bands) {
            if !d.is_empty() {
                let _ = writeln!(
                    s,
                    r#"<path fill="none" stroke="{colour}" stroke-width="2" stroke-linecap="round" d="{d}"/>"#
                );
            }
        }
        if let Some(p) = run.trace.first() {
            let _ = writeln!(
                s,
                r##"<circle class="start" cx="{:.1}" cy="{:.1}" r="4" fill="#2ca02c"/>"##,
                px(p[1]),
                py(p[2])
            );
        }
        if let Some(p) = run.trace.last() {
            if run.termination == "collision" {
                let _ = writeln!(
                    s,
                    r##"<path class="crash" stroke="#d62728" stroke-width="2" d="M{:.1} {:.1}l8 8m0 -8l-8 8"/>"##,
                    px(p[1]) - 4.0,
                    py(p[2]) - 4.0
                );
            }
        }
        let _ = writeln!(s, "</g>");
    }

    // Legend: the speed scale.
    let bw = 40.0;
    for (i, colour) in SPEED_COLOURS.iter().enumerate() {
        let _ = writeln!(
            s,
            r#"<rect x="{:.1}" y="{:.1}" width="{bw}" height="14" fill="{colour}"/>"#,
            10.0 + i as f64 * bw,
            h + 12.0
        );
    }
    let _ = writeln!(
        s,
        r#"<text x="10" y="{:.1}" font-family="sans-serif" font-size="12">0 m/s</text><text x="{:.1}" y="{:.1}" font-family="sans-serif" font-size="12" text-anchor="end">{vmax:.1} m/s</text>"#,
        h + 42.0,
        10.0 + SPEED_COLOURS.len() as f64 * bw,
        h + 42.0
    );
    let _ = writeln!(
        s,
        r#"<text x="{:.1}" y="{:.1}" font-family="sans-serif" font-size="12">{}: {}/{} completed; green dot start, red cross collision</text>"#,
        20.0 + SPEED_COLOURS.len() as f64 * bw,
        h + 24.0,
        xml_escape(&cell.policy),
        cell.completed,
        cell.runs_total
    );
    s.push_str("</svg>\n");
    s
}

/// A "nice" tick step for a range of `span` units with about `n` ticks.
fn tick_step(span: f64, n: f64) -> f64 {
    let raw = (span / n).max(1e-9);
    let mag = 10f64.powf(raw.log10().floor());
    let f = raw / mag;
    mag * if f <= 1.0 {
        1.0
    } else if f <= 2.0 {
        2.0
    } else if f <= 5.0 {
        5.0
    } else {
        10.0
    }
}

/// Speed over time, one line per run.
pub fn speed_svg(cell: &CellResult) -> String {
    let (w, h) = SPEED_PLOT_SIZE_PX;
    let (ml, mr, mt, mb) = (55.0, 15.0, 30.0, 40.0);
    let tmax = cell
        .runs
        .iter()
        .flat_map(|r| r.trace.last().map(|p| p[0]))
        .fold(1.0f64, f64::max);
    let vmax = speed_max(cell);
    let px = |t: f64| ml + t / tmax * (w - ml - mr);
    let py = |v: f64| h - mb - v / vmax * (h - mt - mb);
    let mut s = String::new();
    let _ = writeln!(
        s,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" viewBox="0 0 {w} {h}">"#
    );
    let _ = writeln!(
        s,
        "<title>{} on {}: speed over time</title>",
        xml_escape(&cell.policy),
        xml_escape(&cell.track)
    );
    let _ = writeln!(
        s,
        r##"<rect x="0" y="0" width="{w}" height="{h}" fill="#ffffff"/>"##
    );
    let font = r#"font-family="sans-serif" font-size="11""#;
    let ts = tick_step(tmax, 10.0);
    let mut t = 0.0;
    while t <= tmax + 1e-9 {
        let _ = writeln!(
            s,
            r##"<line x1="{x:.1}" y1="{:.1}" x2="{x:.1}" y2="{:.1}" stroke="#dddddd"/><text x="{x:.1}" y="{:.1}" {font} text-anchor="middle">{t}</text>"##,
            mt,
            h - mb,
            h - mb + 14.0,
            x = px(t)
        );
        t += ts;
    }
    let vs = tick_step(vmax, 6.0);
    let mut v = 0.0;
    while v <= vmax + 1e-9 {
        let _ = writeln!(
            s,
            r##"<line x1="{:.1}" y1="{y:.1}" x2="{:.1}" y2="{y:.1}" stroke="#dddddd"/><text x="{:.1}" y="{:.1}" {font} text-anchor="end">{v}</text>"##,
            ml,
            w - mr,
            ml - 5.0,
            py(v) + 4.0,
            y = py(v)
        );
        v += vs;
    }
    let _ = writeln!(
        s,
        r#"<text x="{:.1}" y="{:.1}" {font} text-anchor="middle">time (s)</text><text x="14" y="{:.1}" {font} text-anchor="middle" transform="rotate(-90 14 {:.1})">speed (m/s)</text>"#,
        (ml + w - mr) / 2.0,
        h - 6.0,
        (mt + h - mb) / 2.0,
        (mt + h - mb) / 2.0
    );
    let _ = writeln!(
        s,
        r#"<text x="{ml}" y="18" font-family="sans-serif" font-size="13">{} on {}: speed over time, one line per run</text>"#,
        xml_escape(&cell.policy),
        xml_escape(&cell.track)
    );
    for (i, run) in cell.runs.iter().enumerate() {
        let mut d = String::new();
        for (j, p) in run.trace.iter().enumerate() {
            let _ = write!(
                d,
                "{}{:.1} {:.1}",
                if j == 0 { "M" } else { "L" },
                px(p[0]),
                py(p[3])
            );
        }
        if d.is_empty() {
            d.push_str("M0 0");
        }
        let _ = writeln!(
            s,
            r#"<path class="run" data-seed="{}" fill="none" stroke="{}" stroke-width="1.5" d="{d}"/>"#,
            run.seed,
            RUN_COLOURS[i % RUN_COLOURS.len()]
        );
    }
    s.push_str("</svg>\n");
    s
}

/// A file-name-safe stem for a policy label (`tract:models/x.onnx` -> `tract-x`).
pub fn policy_slug(label: &str) -> String {
    let short = match label.split_once(':') {
        Some((kind, rest)) => {
            let stem = Path::new(rest)
                .file_stem()
                .map_or_else(|| rest.to_string(), |s| s.to_string_lossy().into_owned());
            format!("{kind}-{stem}")
        }
        None => label.to_string(),
    };
    short
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || c == '-' || c == '_' {
                c
            } else {
                '_'
            }
        })
        .collect()
}

/// Writes `<policy>_<track>_trajectory.svg` and `<policy>_<track>_speed.svg` into `dir`
/// (created if needed); returns the files written.
pub fn write_plots(
    dir: &Path,
    track: &Track,
    cell: &CellResult,
) -> Result<Vec<PathBuf>, EvalError> {
    std::fs::create_dir_all(dir).map_err(|source| EvalError::Write {
        path: dir.to_path_buf(),
        source,
    })?;
    let stem = format!("{}_{}", policy_slug(&cell.policy), policy_slug(&cell.track));
    let mut written = Vec::new();
    for (suffix, text) in [
        ("trajectory", trajectory_svg(track, cell)),
        ("speed", speed_svg(cell)),
    ] {
        let path = dir.join(format!("{stem}_{suffix}.svg"));
        std::fs::write(&path, text).map_err(|source| EvalError::Write {
            path: path.clone(),
            source,
        })?;
        written.push(path);
    }
    Ok(written)
}
