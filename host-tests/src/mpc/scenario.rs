//! The closed-loop scenarios of `linear_mpc.md` and the simulation that
//! runs a [`StepSolver`] on them.

use std::f64::consts::PI;
use std::time::{Duration, Instant};

use super::step::{StepOutcome, StepSolver};
use super::{HOVER_REFERENCE, HOVER_X0, NX, propagate};

/// Closed-loop steps of every scenario.
pub const STEPS: usize = 200;

/// Rows of the figure-eight path (`linspace(-pi/2, 3pi/2, 501)` over 10 s).
pub const PATH_ROWS: usize = 501;

/// Offset added to the first path row's position to make the start.
pub const START_OFFSET: [f64; 3] = [0.1, -0.1, 0.1];

/// A closed-loop scenario.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Scenario {
    /// Figure-eight with the path's velocity in the reference.
    Fig8v,
    /// Figure-eight, position only (the notebook's reference; it lags).
    Fig8,
    /// Saturated recovery from the cold-solve start to hover at 2 m.
    Hover,
}

impl Scenario {
    /// Every scenario.
    pub const ALL: [Scenario; 3] = [Scenario::Fig8v, Scenario::Fig8, Scenario::Hover];

    /// Name used in reports (`fig8v`, `fig8`, `hover`).
    pub fn name(self) -> &'static str {
        match self {
            Scenario::Fig8v => "fig8v",
            Scenario::Fig8 => "fig8",
            Scenario::Hover => "hover",
        }
    }

    /// The scenario called `name`.
    pub fn from_name(name: &str) -> Option<Scenario> {
        Scenario::ALL.into_iter().find(|s| s.name() == name)
    }

    /// Reference rows: row `j` is the reference of step `j` (the path rows,
    /// or the hover target repeated).
    pub fn path(self) -> Vec<[f64; NX]> {
        match self {
            Scenario::Hover => vec![HOVER_REFERENCE; PATH_ROWS],
            Scenario::Fig8 | Scenario::Fig8v => {
                let w = 2.0 * PI / 10.0;
                (0..PATH_ROWS)
                    .map(|j| {
                        let t = -PI / 2.0 + 2.0 * PI * j as f64 / (PATH_ROWS - 1) as f64;
                        let mut r = [0.0; NX];
                        r[0] = t.cos() * t.sin();
                        r[1] = t.cos();
                        r[2] = 0.5;
                        if self == Scenario::Fig8v {
                            r[6] = w * (2.0 * t).cos();
                            r[7] = -w * t.sin();
                        }
                        r
                    })
                    .collect()
            }
        }
    }

    /// Initial state: the first path row with [`START_OFFSET`] on the
    /// position, or the cold-solve start for [`Scenario::Hover`].
    pub fn start(self) -> [f64; NX] {
        match self {
            Scenario::Hover => HOVER_X0,
            Scenario::Fig8 | Scenario::Fig8v => {
                let mut x = self.path()[0];
                for (v, d) in x.iter_mut().zip(START_OFFSET) {
                    *v += d;
                }
                x
            }
        }
    }
}

/// References `r_1..r_{N-1}` of step `k`: path rows `k + 1 ..= k + N - 1`
/// (row `k` belongs to the measured knot `x_0`), the last row repeated past
/// the end of the path.
pub fn window(path: &[[f64; NX]], k: usize, horizon: usize, out: &mut Vec<[f64; NX]>) {
    out.clear();
    let last = path.len().saturating_sub(1);
    for j in 1..horizon {
        let row = (k + j).min(last);
        out.push(path.get(row).copied().unwrap_or([0.0; NX]));
    }
}

/// Everything a closed-loop run produced.
#[derive(Clone, Debug)]
pub struct ClosedLoop {
    /// Simulated states `x_0..x_STEPS`.
    pub states: Vec<[f64; NX]>,
    /// Outcome of every step's solve.
    pub steps: Vec<StepOutcome>,
    /// Wall time of every step's solve call (data update included).
    pub times: Vec<Duration>,
    /// Position RMS of `x_k - path_k` over the simulated states
    /// `k = 1..=STEPS`.
    pub tracking_rms: f64,
}

impl ClosedLoop {
    /// Largest iteration count of any step.
    pub fn max_iterations(&self) -> usize {
        self.steps.iter().map(|s| s.iterations).max().unwrap_or(0)
    }

    /// Whether every step ended `Solved`.
    pub fn all_solved(&self) -> bool {
        self.steps
            .iter()
            .all(|s| s.status == solver_core::conic::Status::Solved)
    }
}

/// Runs `steps` closed-loop steps of `scenario`: at step `k` the solver gets
/// the measured state and the reference window, and the plant moves with
/// `x+ = A x + B u_0`.
pub fn simulate<S: StepSolver + ?Sized>(
    solver: &mut S,
    scenario: Scenario,
    steps: usize,
) -> ClosedLoop {
    let horizon = solver.horizon();
    let path = scenario.path();
    let mut x = scenario.start();
    let mut states = Vec::with_capacity(steps + 1);
    let mut outcomes = Vec::with_capacity(steps);
    let mut times = Vec::with_capacity(steps);
    let mut refs = Vec::with_capacity(horizon);
    let mut sq = 0.0;
    states.push(x);
    solver.restart();
    for k in 0..steps {
        window(&path, k, horizon, &mut refs);
        let t = Instant::now();
        let outcome = solver.step(&x, &refs);
        times.push(t.elapsed());
        x = propagate(&x, &outcome.u0);
        let target = path.get(k + 1).copied().unwrap_or([0.0; NX]);
        sq += (0..3).map(|i| (x[i] - target[i]).powi(2)).sum::<f64>();
        states.push(x);
        outcomes.push(outcome);
    }
    ClosedLoop {
        states,
        steps: outcomes,
        times,
        tracking_rms: (sq / steps.max(1) as f64).sqrt(),
    }
}

/// Median, 99th percentile and maximum of `times`, in seconds.
pub fn percentiles(times: &[Duration]) -> (f64, f64, f64) {
    let mut v: Vec<f64> = times.iter().map(Duration::as_secs_f64).collect();
    v.sort_by(f64::total_cmp);
    if v.is_empty() {
        return (f64::NAN, f64::NAN, f64::NAN);
    }
    let at = |q: f64| v[((q * (v.len() - 1) as f64).round() as usize).min(v.len() - 1)];
    (at(0.5), at(0.99), v[v.len() - 1])
}
