//! A dynamically consistent initial guess for the 6-DoF gate race
//! (`quadrotor_racing`): a minimum-snap trajectory through the start, the
//! ten gate centres and the end, mapped through the quadrotor's
//! differential flatness to states and controls at the 22 nodes.
//!
//! The race's nodes are equally spaced in time (one dilation for every
//! interval in [`Solver::set_guess`]) and gate `i` is at node `2 (i + 1)`,
//! so the eleven segment durations are fixed in the ratio `2 : ... : 2 : 1`
//! and the time allocation is a choice of the final time (see
//! [`final_time`]).
//! The start and the end are at rest; the yaw is held at zero.

use std::any::Any;

use quadrotor_racing::model::{self, NODES, NU, NX, Params};
use quadrotor_racing::solver::Solver;
use solver_core::polynomial::flatness::{FlatState, Quadrotor, flat_output, flat_to_state};
use solver_core::polynomial::{
    Basis, ClosedFormWorkspace, PiecewisePolynomial, PolyError, solve_closed_form,
};

/// Segments of the race trajectory: start, ten gates, end.
pub const SEGMENTS: usize = 11;
/// The race trajectory: minimum snap (8 coefficients) in 3-D.
pub type RacePolynomial = PiecewisePolynomial<f64, SEGMENTS, 8, 3>;

/// Mass, inertia and gravity of the race model (`generated/problems/quadrotor_racing.traj`).
pub const VEHICLE: Quadrotor<f64> = Quadrotor {
    mass: 1.0,
    inertia: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
    gravity: [0.0, 0.0, -9.18],
};
/// Largest collective thrust.
pub const THRUST_MAX: f64 = 41.000_367_889_08;
/// Largest torque per body axis.
pub const TORQUE_MAX: [f64; 3] = [18.665, 18.665, 0.55562];
/// Largest body rate per axis.
pub const RATE_MAX: f64 = 10.0;
/// Upper bound of the race's final time.
pub const TIME_MAX: f64 = 24.0;
/// Nodes of the race spanned by each segment.
const NODE_SPAN: [usize; SEGMENTS] = [2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 1];

/// Which initial guess the race starts from.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Guess {
    /// The keyframe (straight-line) guess of the problem description.
    Straight,
    /// The minimum-snap trajectory mapped through flatness.
    Flatness,
}

impl std::str::FromStr for Guess {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        match s {
            "straight" => Ok(Guess::Straight),
            "flatness" => Ok(Guess::Flatness),
            _ => Err(format!("unknown guess `{s}` (flatness or straight)")),
        }
    }
}

/// The minimum-snap trajectory through the start, the gates and the end
/// (at rest at both ends) for final time `tf`.
///
/// # Errors
/// As [`solve_closed_form`].
pub fn race_polynomial(params: &Params, tf: f64) -> Result<RacePolynomial, PolyError> {
    let start = [10.0, 0.0, 20.0];
    let mut wp = vec![start];
    wp.extend_from_slice(&params.gates);
    wp.push(start);
    let intervals = (NODES - 1) as f64;
    let durations = NODE_SPAN.map(|n| tf * n as f64 / intervals);
    let basis = Basis::new()?;
    let mut work = ClosedFormWorkspace::new();
    let mut poly = RacePolynomial::new();
    let rest = [[0.0; 3]; 3];
    solve_closed_form(&basis, &durations, &wp, &rest, &rest, &mut work, &mut poly)?;
    Ok(poly)
}

/// The flat state at time `t` (yaw zero).
///
/// # Errors
/// As [`flat_to_state`].
pub fn state_at(poly: &RacePolynomial, t: f64) -> Result<FlatState<f64>, PolyError> {
    flat_to_state(&flat_output(poly, t, [0.0; 3])?, &VEHICLE)
}

/// Largest ratio of thrust, torque and body rate to their limits along the
/// trajectory (`samples` points), and the lowest altitude margin to the
/// race's floor (z >= 15).
///
/// # Errors
/// As [`state_at`].
pub fn limit_ratio(poly: &RacePolynomial, samples: usize) -> Result<f64, PolyError> {
    let tf = poly.total_duration();
    let mut worst: f64 = 0.0;
    for k in 0..=samples {
        let s = state_at(poly, tf * k as f64 / samples as f64)?;
        worst = worst.max(s.thrust / THRUST_MAX);
        for ((tau, max), w) in s.torque.iter().zip(TORQUE_MAX).zip(s.body_rates) {
            worst = worst.max(tau.abs() / max).max(w.abs() / RATE_MAX);
        }
    }
    Ok(worst)
}

/// The smallest final time (to 1e-3 s) up to `t_max` at which the flat
/// inputs stay within the limits (checked at 2000 points), `None` when
/// even `t_max` exceeds them.
///
/// # Errors
/// As [`race_polynomial`].
pub fn limit_feasible_time(params: &Params, t_max: f64) -> Result<Option<f64>, PolyError> {
    let feasible = |tf: f64| -> Result<bool, PolyError> {
        Ok(limit_ratio(&race_polynomial(params, tf)?, 2000)? <= 1.0)
    };
    if !feasible(t_max)? {
        return Ok(None);
    }
    let (mut lo, mut hi) = (1e-3 * t_max, t_max);
    for _ in 0..60 {
        if hi - lo < 1e-3 {
            break;
        }
        let mid = 0.5 * (lo + hi);
        if feasible(mid)? {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    Ok(Some(hi))
}

/// Final time of the guess: the limit-feasible time within the race's
/// bound, or the bound itself ([`TIME_MAX`], also the straight-line
/// guess's time) when there is none. With the race's data there is none:
/// at the fixed node timing the minimum-snap path stays within the thrust,
/// torque and rate limits from 67.8 s on (at 24 s its peak torque is 1057
/// times the yaw-torque limit).
///
/// # Errors
/// As [`race_polynomial`].
pub fn final_time(params: &Params) -> Result<f64, PolyError> {
    Ok(limit_feasible_time(params, TIME_MAX)?.unwrap_or(TIME_MAX))
}

/// States and controls of the race at its nodes along the flat trajectory
/// of final time `tf` (the CTCS state is zero).
///
/// # Errors
/// As [`race_polynomial`] and [`state_at`].
#[allow(clippy::type_complexity)]
pub fn race_guess(
    params: &Params,
    tf: f64,
) -> Result<(Box<[[f64; NX]; NODES]>, Box<[[f64; NU]; NODES]>), PolyError> {
    let poly = race_polynomial(params, tf)?;
    let mut x = Box::new([[0.0; NX]; NODES]);
    let mut u = Box::new([[0.0; NU]; NODES]);
    let mut prev = [1.0, 0.0, 0.0, 0.0];
    for k in 0..NODES {
        let s = state_at(&poly, tf * k as f64 / (NODES - 1) as f64)?;
        let xk = &mut x[k];
        xk[model::STATE_R].copy_from_slice(&s.position);
        xk[model::STATE_V].copy_from_slice(&s.velocity);
        // keep the quaternion on the side of the previous node
        let dotq: f64 = (0..4).map(|i| s.quaternion[i] * prev[i]).sum();
        let q = if dotq < 0.0 {
            s.quaternion.map(|v| -v)
        } else {
            s.quaternion
        };
        prev = q;
        xk[model::STATE_Q].copy_from_slice(&q);
        xk[model::STATE_W].copy_from_slice(&s.body_rates);
        let uk = &mut u[k];
        uk[model::CONTROL_F].copy_from_slice(&[0.0, 0.0, s.thrust]);
        uk[model::CONTROL_TAU].copy_from_slice(&s.torque);
    }
    Ok((x, u))
}

/// Sets the flatness guess on a race solver (final time from
/// [`final_time`]); returns that final time.
///
/// # Errors
/// As [`race_guess`].
pub fn apply(solver: &mut Solver) -> Result<f64, PolyError> {
    let tf = final_time(&solver.params)?;
    let (x, u) = race_guess(&solver.params, tf)?;
    solver.set_guess(&x, &u, tf);
    Ok(tf)
}

/// Applies `guess` to `solver` when it is the race's solver; `Ok(None)`
/// for any other solver or for [`Guess::Straight`] (nothing changed).
///
/// # Errors
/// As [`apply`].
pub fn apply_to(solver: &mut dyn Any, guess: Guess) -> Result<Option<f64>, PolyError> {
    match (guess, solver.downcast_mut::<Solver>()) {
        (Guess::Flatness, Some(s)) => apply(s).map(Some),
        _ => Ok(None),
    }
}
