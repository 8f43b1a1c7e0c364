//! Segment durations by a gradient method on the closed-form cost.
//!
//! Minimizes `f(T) = J*(T) + k_T sum_i T_i` over `T_i >= T_min`, where
//! `J*(T)` is the optimal cost of [`solve_closed_form`]. The gradient is
//! analytic: the fixed derivatives do not depend on `T`, so by the envelope
//! theorem `dJ*/dT_i` is the partial derivative of the segment cost at the
//! optimal derivatives ([`ClosedFormWorkspace::cost_and_gradient`]). The
//! steps are taken in `ln T` (the cost spans decades in `T`), projected on
//! the lower bound and limited to a factor `e` per step, with an Armijo
//! backtracking line search, so `f`
//! decreases at every accepted step; the number of steps and of halvings
//! is bounded.

// The step update indexes durations and gradients together.
#![allow(clippy::needless_range_loop)]

use crate::float::Float;

use super::PolyError;
use super::basis::Basis;
use super::closed_form::{ClosedFormWorkspace, solve_closed_form};
use super::piecewise::{PiecewisePolynomial, check_durations};

/// Settings of [`allocate_time`].
#[derive(Clone, Copy, Debug)]
pub struct TimeAllocation<F> {
    /// Weight `k_T` of the total time.
    pub time_weight: F,
    /// Smallest segment duration `T_min` (> 0).
    pub min_duration: F,
    /// Gradient steps at most.
    pub max_steps: usize,
    /// Step halvings per line search at most.
    pub max_halvings: usize,
    /// Stop when `max_i |T_i df/dT_i| <= tolerance * f` over the segments
    /// not held at `T_min` (scale-free stationarity in `ln T`).
    pub tolerance: F,
}

impl<F: Float> Default for TimeAllocation<F> {
    fn default() -> Self {
        TimeAllocation {
            time_weight: F::ONE,
            min_duration: F::from_f64(1e-2),
            max_steps: 500,
            max_halvings: 40,
            tolerance: F::from_f64(1e-6),
        }
    }
}

/// How [`allocate_time`] ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum AllocationStatus {
    /// The stationarity tolerance was met.
    Converged,
    /// The step limit was reached; the durations are the best found.
    MaxSteps,
    /// No decrease was found along the gradient within the halvings; the
    /// durations are the best found (stationary to rounding).
    LineSearch,
}

/// Outcome of [`allocate_time`].
#[derive(Clone, Copy, Debug)]
pub struct AllocationReport<F> {
    /// How it ended.
    pub status: AllocationStatus,
    /// Accepted gradient steps.
    pub steps: usize,
    /// Final `f = J* + k_T sum T`.
    pub cost: F,
    /// Final stationarity measure `max_i |T_i df/dT_i| / f` (free segments).
    pub stationarity: F,
}

/// Optimizes `durations` in place (they are the starting point) and leaves
/// the trajectory at the final durations in `out`. When `trace` is not
/// empty, `trace[k]` receives `f` after step `k` (`trace[0]`: the start),
/// as far as it reaches.
///
/// # Errors
/// As [`solve_closed_form`]; [`PolyError::InvalidDuration`] also for a
/// non-positive or non-finite `min_duration` or `time_weight` below zero.
#[allow(clippy::too_many_arguments)]
pub fn allocate_time<F: Float, const SEGMENTS: usize, const COEFFS: usize, const DIM: usize>(
    basis: &Basis<F, COEFFS>,
    durations: &mut [F; SEGMENTS],
    waypoints: &[[F; DIM]],
    start: &[[F; DIM]],
    end: &[[F; DIM]],
    settings: &TimeAllocation<F>,
    work: &mut ClosedFormWorkspace<F, SEGMENTS, COEFFS, DIM>,
    out: &mut PiecewisePolynomial<F, SEGMENTS, COEFFS, DIM>,
    trace: &mut [F],
) -> Result<AllocationReport<F>, PolyError> {
    let tmin = settings.min_duration;
    let kt = settings.time_weight;
    if !(tmin > F::ZERO) || !tmin.is_finite() || !(kt >= F::ZERO) || !kt.is_finite() {
        return Err(PolyError::InvalidDuration);
    }
    check_durations(durations)?;
    for t in durations.iter_mut() {
        *t = t.max(tmin);
    }
    let eval = |t: &[F; SEGMENTS],
                work: &mut ClosedFormWorkspace<F, SEGMENTS, COEFFS, DIM>,
                out: &mut PiecewisePolynomial<F, SEGMENTS, COEFFS, DIM>,
                grad: &mut [F; SEGMENTS]|
     -> Result<F, PolyError> {
        solve_closed_form(basis, t, waypoints, start, end, work, out)?;
        let j = work.cost_and_gradient(basis, t, grad);
        let mut f = j;
        for (g, &ti) in grad.iter_mut().zip(t.iter()) {
            *g += kt;
            f += kt * ti;
        }
        Ok(f)
    };
    let stationarity = |t: &[F; SEGMENTS], g: &[F; SEGMENTS], f: F| {
        let mut worst = F::ZERO;
        for (&ti, &gi) in t.iter().zip(g.iter()) {
            // a segment at the bound with the gradient pushing down is stationary
            if ti <= tmin && gi > F::ZERO {
                continue;
            }
            worst = worst.max((ti * gi).abs());
        }
        worst / f.abs().max(F::EPSILON)
    };
    let mut grad = [F::ZERO; SEGMENTS];
    let mut f = eval(durations, work, out, &mut grad)?;
    if let Some(t0) = trace.first_mut() {
        *t0 = f;
    }
    let mut alpha = F::from_f64(0.1);
    let mut steps = 0;
    let mut status = AllocationStatus::MaxSteps;
    let c1 = F::from_f64(1e-4);
    let mut trial = *durations;
    let mut tgrad = [F::ZERO; SEGMENTS];
    while steps < settings.max_steps {
        if stationarity(durations, &grad, f) <= settings.tolerance {
            status = AllocationStatus::Converged;
            break;
        }
        let mut accepted = None;
        for _ in 0..settings.max_halvings {
            // projected step in ln T: T <- max(T exp(-alpha T g), T_min)
            let mut decrease = F::ZERO;
            for ((tr, &ti), &gi) in trial.iter_mut().zip(durations.iter()).zip(grad.iter()) {
                // at most a factor e per step
                let step = (alpha * ti * gi).max(-F::ONE).min(F::ONE);
                let y = ti * (-step).exp();
                *tr = y.max(tmin);
                // first-order decrease predicted along the projected step
                decrease += gi * (ti - *tr);
            }
            match eval(&trial, work, out, &mut tgrad) {
                Ok(ft) if ft.is_finite() && ft <= f - c1 * decrease && decrease >= F::ZERO => {
                    accepted = Some(ft);
                    break;
                }
                Ok(_) | Err(PolyError::Singular | PolyError::InvalidDuration) => {}
                Err(e) => return Err(e),
            }
            alpha *= F::from_f64(0.5);
        }
        let Some(ft) = accepted else {
            status = AllocationStatus::LineSearch;
            break;
        };
        // Barzilai-Borwein length for the next step in ln T:
        // alpha = s's / s'y, s = change of ln T, y = change of T df/dT
        let (mut ss, mut sy) = (F::ZERO, F::ZERO);
        for i in 0..SEGMENTS {
            let sv = (trial[i] / durations[i]).ln();
            let yv = trial[i] * tgrad[i] - durations[i] * grad[i];
            ss += sv * sv;
            sy += sv * yv;
        }
        *durations = trial;
        grad = tgrad;
        f = ft;
        steps += 1;
        if let Some(tk) = trace.get_mut(steps) {
            *tk = f;
        }
        alpha = if sy > F::ZERO && (ss / sy).is_finite() {
            ss / sy
        } else {
            alpha * F::from_f64(2.0)
        };
    }
    // leave `out` and `work` at the final durations
    let f = eval(durations, work, out, &mut grad)?;
    Ok(AllocationReport {
        status,
        steps,
        cost: f,
        stationarity: stationarity(durations, &grad, f),
    })
}
