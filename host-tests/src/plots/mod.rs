//! Pictures of a solved trajectory, written as SVG files.
//!
//! [`write_all`] draws, from the nodes of the solution, a propagation of it
//! sampled densely in time ([`Sample`]) and the iteration rows of the solve:
//!
//! * `path.svg`: the position (the state block named `r`, `p`, `pos` or
//!   `position`, else the first states) in three orthographic projections
//!   (one for a planar position), propagated path, nodes and the markers
//!   (gates or waypoints: every parameter array whose elements have the
//!   position's size);
//! * `timeseries.svg`: speed (the norm of the block `v`), then every
//!   control block's components over time with their bounds;
//! * `violation.svg`: the worst path-constraint violation along the
//!   propagated trajectory;
//! * `convergence.svg`: trust-region step, virtual control, virtual buffer
//!   and nonlinear defect per iteration (log scale), and the objective.
//!
//! Every line series (data and bounds) is one SVG `polyline` of stroke width
//! 2 (axes, ticks and legend samples have width 1); a point series is a set
//! of `circle` elements (nodes, markers, iterations). [`Figure::lines`] and
//! [`Figure::points`] count the series of a file.

use plotters::coord::Shift;
use plotters::prelude::*;
use std::ops::Range;
use std::path::{Path, PathBuf};

/// A named group of components (a state or control block).
#[derive(Clone, Debug)]
pub struct Block {
    /// Name in the problem description.
    pub name: String,
    /// Components.
    pub range: Range<usize>,
}

/// A point of the propagated trajectory.
#[derive(Clone, Debug)]
pub struct Sample {
    /// Time, seconds.
    pub t: f64,
    /// State.
    pub x: Vec<f64>,
    /// Control (interpolated as the hold does).
    pub u: Vec<f64>,
    /// Worst path-constraint value (positive when violated).
    pub violation: f64,
}

/// One iteration of the solve, as drawn in the convergence picture.
#[derive(Clone, Copy, Debug)]
pub struct IterationPoint {
    /// Iteration, from 1.
    pub iteration: usize,
    /// Objective of the subproblem solution.
    pub objective: f64,
    /// Trust-region step.
    pub step: f64,
    /// Virtual control.
    pub virtual_control: f64,
    /// Virtual buffer.
    pub virtual_buffer: f64,
    /// Nonlinear defect of the reference.
    pub defect: f64,
}

/// Everything the pictures show.
#[derive(Clone, Debug)]
pub struct Solution {
    /// Problem name (titles).
    pub name: String,
    /// State dimension.
    pub nx: usize,
    /// Control dimension.
    pub nu: usize,
    /// Node states, node-major.
    pub x: Vec<f64>,
    /// Node controls, node-major.
    pub u: Vec<f64>,
    /// Node times, seconds.
    pub t: Vec<f64>,
    /// State blocks.
    pub states: Vec<Block>,
    /// Control blocks.
    pub controls: Vec<Block>,
    /// Lower state bounds.
    pub state_lower: Vec<Option<f64>>,
    /// Upper state bounds.
    pub state_upper: Vec<Option<f64>>,
    /// Lower control bounds.
    pub control_lower: Vec<Option<f64>>,
    /// Upper control bounds.
    pub control_upper: Vec<Option<f64>>,
    /// Marker sets in position coordinates: (name, points).
    pub markers: Vec<(String, Vec<Vec<f64>>)>,
    /// The propagated trajectory.
    pub samples: Vec<Sample>,
    /// The iterations.
    pub iterations: Vec<IterationPoint>,
}

/// One written picture and the series it holds.
#[derive(Clone, Debug)]
pub struct Figure {
    /// File written.
    pub path: PathBuf,
    /// Line series (each one `polyline` of stroke width 2).
    pub lines: usize,
    /// Point series (each a set of `circle` elements).
    pub points: usize,
}

const PALETTE: [RGBColor; 8] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(127, 127, 127),
];
const BOUND: RGBColor = RGBColor(90, 90, 90);

fn err(e: impl std::fmt::Display) -> String {
    e.to_string()
}

impl Solution {
    /// The position block: named `r`, `p`, `pos` or `position` with two or
    /// three components, else the first two or three states.
    pub fn position(&self) -> Range<usize> {
        let named = self.states.iter().find(|b| {
            matches!(b.name.as_str(), "r" | "p" | "pos" | "position")
                && (2..=3).contains(&b.range.len())
        });
        match named {
            Some(b) => b.range.clone(),
            None => 0..self.nx.min(3),
        }
    }

    /// The velocity block `v` (or `vel`, `velocity`), if any.
    pub fn velocity(&self) -> Option<Range<usize>> {
        self.states
            .iter()
            .find(|b| matches!(b.name.as_str(), "v" | "vel" | "velocity"))
            .map(|b| b.range.clone())
    }

    fn node(&self, k: usize) -> &[f64] {
        &self.x[k * self.nx..(k + 1) * self.nx]
    }

    fn nodes(&self) -> usize {
        self.t.len()
    }
}

/// Finite range of the values with a margin; a unit range around a constant.
fn span(values: impl IntoIterator<Item = f64>) -> Range<f64> {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in values.into_iter().filter(|v| v.is_finite()) {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    if !lo.is_finite() {
        return 0.0..1.0;
    }
    let pad = if hi > lo {
        0.05 * (hi - lo)
    } else {
        0.5 * lo.abs().max(1.0)
    };
    (lo - pad)..(hi + pad)
}

/// Writes the four pictures into `dir` (created if missing).
///
/// # Errors
/// A message for a directory or file that cannot be written.
pub fn write_all(sol: &Solution, dir: &Path) -> Result<Vec<Figure>, String> {
    std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let dir = &dir
        .canonicalize()
        .map_err(|e| format!("{}: {e}", dir.display()))?;
    Ok(vec![
        path_picture(sol, &dir.join("path.svg"))?,
        timeseries_picture(sol, &dir.join("timeseries.svg"))?,
        violation_picture(sol, &dir.join("violation.svg"))?,
        convergence_picture(sol, &dir.join("convergence.svg"))?,
    ])
}

/// The position in orthographic projections.
///
/// # Errors
/// A message when the file cannot be written.
pub fn path_picture(sol: &Solution, file: &Path) -> Result<Figure, String> {
    let pos = sol.position();
    let dims = pos.len();
    let views: Vec<(usize, usize)> = if dims >= 3 {
        vec![(0, 1), (0, 2), (1, 2)]
    } else {
        vec![(0, 1.min(dims.saturating_sub(1)))]
    };
    let axis = ["x", "y", "z"];
    let width = 440 * views.len() as u32;
    let root = SVGBackend::new(file, (width, 460)).into_drawing_area();
    root.fill(&WHITE).map_err(err)?;
    let root = root
        .titled(&format!("{}: path", sol.name), ("sans-serif", 20))
        .map_err(err)?;
    let panels = root.split_evenly((1, views.len()));
    let (mut lines, mut points) = (0, 0);
    for (panel, &(a, b)) in panels.iter().zip(&views) {
        let (ia, ib) = (pos.start + a, pos.start + b);
        let xs = sol
            .samples
            .iter()
            .map(|s| s.x[ia])
            .chain(sol.markers.iter().flat_map(|m| m.1.iter().map(|p| p[a])));
        let ys = sol
            .samples
            .iter()
            .map(|s| s.x[ib])
            .chain(sol.markers.iter().flat_map(|m| m.1.iter().map(|p| p[b])));
        let mut chart = ChartBuilder::on(panel)
            .caption(format!("{} - {}", axis[a], axis[b]), ("sans-serif", 16))
            .margin(12)
            .x_label_area_size(36)
            .y_label_area_size(52)
            .build_cartesian_2d(span(xs), span(ys))
            .map_err(err)?;
        chart
            .configure_mesh()
            .x_desc(axis[a])
            .y_desc(axis[b])
            .light_line_style(WHITE)
            .draw()
            .map_err(err)?;
        chart
            .draw_series(LineSeries::new(
                sol.samples.iter().map(|s| (s.x[ia], s.x[ib])),
                PALETTE[0].stroke_width(2),
            ))
            .map_err(err)?
            .label("propagated")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 16, y)], PALETTE[0]));
        lines += 1;
        chart
            .draw_series(PointSeries::of_element(
                (0..sol.nodes()).map(|k| (sol.node(k)[ia], sol.node(k)[ib])),
                3,
                PALETTE[1].filled(),
                &|c, s, st| Circle::new(c, s, st),
            ))
            .map_err(err)?
            .label("nodes")
            .legend(|(x, y)| Circle::new((x + 8, y), 3, PALETTE[1].filled()));
        points += 1;
        for (m, (name, pts)) in sol.markers.iter().enumerate() {
            let color = PALETTE[(3 + m) % PALETTE.len()];
            chart
                .draw_series(PointSeries::of_element(
                    pts.iter().map(|p| (p[a], p[b])),
                    7,
                    color.stroke_width(2),
                    &|c, s, st| Circle::new(c, s, st),
                ))
                .map_err(err)?
                .label(name.as_str())
                .legend(move |(x, y)| Circle::new((x + 8, y), 5, color.stroke_width(2)));
            points += 1;
        }
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .draw()
            .map_err(err)?;
    }
    root.present().map_err(err)?;
    Ok(Figure {
        path: file.to_path_buf(),
        lines,
        points,
    })
}

/// Distinct finite bounds of the components in `range`.
fn bounds_of(lower: &[Option<f64>], upper: &[Option<f64>], range: Range<usize>) -> Vec<f64> {
    let mut v: Vec<f64> = range
        .flat_map(|i| [lower[i], upper[i]])
        .flatten()
        .filter(|b| b.is_finite())
        .collect();
    v.sort_by(f64::total_cmp);
    v.dedup_by(|a, b| (*a - *b).abs() <= 1e-12 * a.abs().max(1.0));
    v
}

/// One panel of a time series: lines over the samples and bound lines.
fn series_panel(
    panel: &DrawingArea<SVGBackend<'_>, Shift>,
    title: &str,
    t: &[f64],
    series: &[(String, Vec<f64>)],
    bounds: &[f64],
    bound_label: &str,
) -> Result<usize, String> {
    let t_span = span(t.iter().copied());
    let y_span = span(
        series
            .iter()
            .flat_map(|s| s.1.iter().copied())
            .chain(bounds.iter().copied()),
    );
    let mut chart = ChartBuilder::on(panel)
        .caption(title, ("sans-serif", 16))
        .margin(10)
        .x_label_area_size(32)
        .y_label_area_size(60)
        .build_cartesian_2d(t_span.clone(), y_span)
        .map_err(err)?;
    chart
        .configure_mesh()
        .x_desc("t [s]")
        .light_line_style(WHITE)
        .draw()
        .map_err(err)?;
    let mut lines = 0;
    for (i, (name, v)) in series.iter().enumerate() {
        let color = PALETTE[i % PALETTE.len()];
        chart
            .draw_series(LineSeries::new(
                t.iter().copied().zip(v.iter().copied()),
                color.stroke_width(2),
            ))
            .map_err(err)?
            .label(name.as_str())
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 16, y)], color));
        lines += 1;
    }
    for (i, &b) in bounds.iter().enumerate() {
        let s = chart
            .draw_series(LineSeries::new(
                [(t_span.start, b), (t_span.end, b)],
                BOUND.stroke_width(2),
            ))
            .map_err(err)?;
        if i == 0 {
            s.label(bound_label)
                .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 16, y)], BOUND));
        }
        lines += 1;
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperRight)
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .draw()
        .map_err(err)?;
    Ok(lines)
}

/// Speed and every control block over time, with bounds.
///
/// # Errors
/// A message when the file cannot be written.
pub fn timeseries_picture(sol: &Solution, file: &Path) -> Result<Figure, String> {
    let t: Vec<f64> = sol.samples.iter().map(|s| s.t).collect();
    // (title, named series, bounds) per panel
    type Panel = (String, Vec<(String, Vec<f64>)>, Vec<f64>);
    let mut panels: Vec<Panel> = Vec::new();
    if let Some(v) = sol.velocity() {
        let speed = sol
            .samples
            .iter()
            .map(|s| s.x[v.clone()].iter().map(|c| c * c).sum::<f64>().sqrt())
            .collect();
        panels.push(("speed".into(), vec![("|v|".into(), speed)], Vec::new()));
    }
    for b in &sol.controls {
        let comps = b
            .range
            .clone()
            .map(|i| {
                let name = if b.range.len() == 1 {
                    b.name.clone()
                } else {
                    format!("{}[{}]", b.name, i - b.range.start)
                };
                (name, sol.samples.iter().map(|s| s.u[i]).collect())
            })
            .collect();
        let bounds = bounds_of(&sol.control_lower, &sol.control_upper, b.range.clone());
        panels.push((format!("control {}", b.name), comps, bounds));
    }
    let rows = panels.len().max(1);
    let root = SVGBackend::new(file, (900, 260 * rows as u32)).into_drawing_area();
    root.fill(&WHITE).map_err(err)?;
    let areas = root.split_evenly((rows, 1));
    let mut lines = 0;
    for (area, (title, series, bounds)) in areas.iter().zip(&panels) {
        lines += series_panel(area, title, &t, series, bounds, "bounds")?;
    }
    root.present().map_err(err)?;
    Ok(Figure {
        path: file.to_path_buf(),
        lines,
        points: 0,
    })
}

/// The worst path-constraint violation along the propagated trajectory.
///
/// # Errors
/// A message when the file cannot be written.
pub fn violation_picture(sol: &Solution, file: &Path) -> Result<Figure, String> {
    let t: Vec<f64> = sol.samples.iter().map(|s| s.t).collect();
    let v: Vec<f64> = sol.samples.iter().map(|s| s.violation).collect();
    let worst = v.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let root = SVGBackend::new(file, (900, 340)).into_drawing_area();
    root.fill(&WHITE).map_err(err)?;
    let title = format!(
        "{}: path constraints along the propagated trajectory (worst {:.3e}, positive = violated)",
        sol.name, worst
    );
    let lines = series_panel(
        &root,
        &title,
        &t,
        &[("worst violation".into(), v)],
        &[0.0],
        "satisfied below 0",
    )?;
    root.present().map_err(err)?;
    Ok(Figure {
        path: file.to_path_buf(),
        lines,
        points: 0,
    })
}

/// Step, virtual control, virtual buffer and defect per iteration (log
/// scale) and the objective.
///
/// # Errors
/// A message when the file cannot be written.
pub fn convergence_picture(sol: &Solution, file: &Path) -> Result<Figure, String> {
    const FLOOR: f64 = 1e-16;
    let its = &sol.iterations;
    let n = its.len().max(1) as f64;
    let root = SVGBackend::new(file, (1100, 400)).into_drawing_area();
    root.fill(&WHITE).map_err(err)?;
    let root = root
        .titled(&format!("{}: convergence", sol.name), ("sans-serif", 20))
        .map_err(err)?;
    let (left, right) = root.split_horizontally(680);
    type Pick = fn(&IterationPoint) -> f64;
    let measures: [(&str, Pick); 4] = [
        ("trust-region step", |p| p.step),
        ("virtual control", |p| p.virtual_control),
        ("virtual buffer", |p| p.virtual_buffer),
        ("defect", |p| p.defect),
    ];
    let all = its
        .iter()
        .flat_map(|p| measures.iter().map(move |m| (m.1)(p).abs().max(FLOOR)));
    let (lo, hi) = all.fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), v| {
        (l.min(v), h.max(v))
    });
    let (lo, hi) = if lo.is_finite() {
        (lo / 3.0, hi * 3.0)
    } else {
        (FLOOR, 1.0)
    };
    let mut chart = ChartBuilder::on(&left)
        .margin(12)
        .x_label_area_size(32)
        .y_label_area_size(70)
        .build_cartesian_2d(0.5..n + 0.5, (lo..hi).log_scale())
        .map_err(err)?;
    chart
        .configure_mesh()
        .x_desc("iteration")
        .y_desc("log scale, zero drawn at 1e-16")
        .y_label_formatter(&|v| format!("{v:.0e}"))
        .x_label_formatter(&|v| format!("{v:.0}"))
        .light_line_style(WHITE)
        .draw()
        .map_err(err)?;
    let (mut lines, mut points) = (0, 0);
    for (i, (name, pick)) in measures.iter().enumerate() {
        let color = PALETTE[i];
        let data: Vec<(f64, f64)> = its
            .iter()
            .map(|p| (p.iteration as f64, pick(p).abs().max(FLOOR)))
            .collect();
        chart
            .draw_series(LineSeries::new(data.iter().copied(), color.stroke_width(2)))
            .map_err(err)?
            .label(*name)
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 16, y)], color));
        chart
            .draw_series(PointSeries::of_element(
                data,
                3,
                color.filled(),
                &|c, s, st| Circle::new(c, s, st),
            ))
            .map_err(err)?;
        lines += 1;
        points += 1;
    }
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .draw()
        .map_err(err)?;
    let mut chart = ChartBuilder::on(&right)
        .margin(12)
        .caption("objective", ("sans-serif", 16))
        .x_label_area_size(32)
        .y_label_area_size(70)
        .build_cartesian_2d(0.5..n + 0.5, span(its.iter().map(|p| p.objective)))
        .map_err(err)?;
    chart
        .configure_mesh()
        .x_desc("iteration")
        .x_label_formatter(&|v| format!("{v:.0}"))
        .light_line_style(WHITE)
        .draw()
        .map_err(err)?;
    let data: Vec<(f64, f64)> = its
        .iter()
        .map(|p| (p.iteration as f64, p.objective))
        .collect();
    chart
        .draw_series(LineSeries::new(
            data.iter().copied(),
            PALETTE[4].stroke_width(2),
        ))
        .map_err(err)?;
    chart
        .draw_series(PointSeries::of_element(
            data,
            3,
            PALETTE[4].filled(),
            &|c, s, st| Circle::new(c, s, st),
        ))
        .map_err(err)?;
    lines += 1;
    points += 1;
    root.present().map_err(err)?;
    Ok(Figure {
        path: file.to_path_buf(),
        lines,
        points,
    })
}
