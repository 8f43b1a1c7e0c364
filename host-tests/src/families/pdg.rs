//! 3-DoF powered-descent guidance as a second-order cone program, in the
//! lossless-convexification form of Acikmese and Ploen with the control as a
//! thrust acceleration (constant mass).
//!
//! Nodes `k = 0..N` with `dt = t_f / N`; stagewise variables
//! `[r_k (3), v_k (3), T_k (3), Gamma_k (1)]` for `k < N`, then `[r_N, v_N]`:
//!
//! ```text
//! minimize   sum_k dt Gamma_k + 1/2 w sum_k ||T_k||^2
//! subject to r_{k+1} = r_k + dt v_k + dt^2/2 (T_k + g)
//!            v_{k+1} = v_k + dt (T_k + g)
//!            r_0, v_0 given,  r_N = 0,  v_N = 0
//!            ||T_k|| <= Gamma_k,  rho_min <= Gamma_k <= rho_max
//!            ||(T_k,x, T_k,y)|| <= tan(theta_point) T_k,z      (pointing)
//!            ||(r_k,x, r_k,y)|| <= tan(theta_glide) r_k,z  for 0 < k < N (glide slope)
//! ```
//!
//! Rows of `G`: the `2N` bounds on `Gamma` (orthant), then per node the
//! thrust cone (size 4) and the pointing cone (size 3), then the glide-slope
//! cones (size 3).

use super::{Rows, Size, SplitMix64, assemble};
use codegen::socp::SocpProblem;

/// Parameters of a powered-descent instance (SI units, accelerations in
/// m/s^2).
#[derive(Clone, Debug)]
pub struct PoweredDescent {
    /// Number of intervals `N`.
    pub intervals: usize,
    /// Final time.
    pub final_time: f64,
    /// Gravity vector.
    pub gravity: [f64; 3],
    /// Smallest thrust acceleration.
    pub rho_min: f64,
    /// Largest thrust acceleration.
    pub rho_max: f64,
    /// Largest angle between the thrust and the vertical, degrees.
    pub pointing_deg: f64,
    /// Glide-slope half angle from the vertical, degrees.
    pub glide_slope_deg: f64,
    /// Initial position (`z` up, landing site at the origin).
    pub r0: [f64; 3],
    /// Initial velocity.
    pub v0: [f64; 3],
    /// Weight `w` of the quadratic thrust regularization.
    pub regularization: f64,
}

impl PoweredDescent {
    /// A Mars-like landing from about 1.5 km altitude, with `intervals`
    /// intervals and the initial state perturbed by the seed (seed 0 is the
    /// nominal case).
    pub fn mars(intervals: usize, seed: u64) -> Self {
        let mut rng = SplitMix64::new(seed);
        let mut r0 = [1500.0, 400.0, 1500.0];
        let mut v0 = [-50.0, 10.0, -40.0];
        if seed != 0 {
            for v in &mut r0 {
                *v *= rng.range(0.9, 1.1);
            }
            for v in &mut v0 {
                *v *= rng.range(0.9, 1.1);
            }
        }
        PoweredDescent {
            intervals: intervals.max(1),
            final_time: 60.0,
            gravity: [0.0, 0.0, -3.71],
            rho_min: 3.0,
            rho_max: 12.0,
            pointing_deg: 40.0,
            glide_slope_deg: 70.0,
            r0,
            v0,
            regularization: 1e-2,
        }
    }

    /// Number of variables, `10 N + 6`.
    pub fn num_variables(&self) -> usize {
        10 * self.intervals + 6
    }

    /// The conic program.
    pub fn problem(&self) -> SocpProblem {
        let nn = self.intervals;
        let n = self.num_variables();
        let dt = self.final_time / nn as f64;
        let node = |k: usize| 10 * k;
        let r = |k: usize, i: usize| node(k) + i;
        let v = |k: usize, i: usize| node(k) + 3 + i;
        let t = |k: usize, i: usize| node(k) + 6 + i;
        let gamma = |k: usize| node(k) + 9;

        let mut c = vec![0.0; n];
        let mut p_upper = Vec::new();
        for k in 0..nn {
            c[gamma(k)] = dt;
            for i in 0..3 {
                p_upper.push((t(k, i), t(k, i), self.regularization));
            }
        }

        let mut eq = Rows::new();
        for i in 0..3 {
            eq.push(&[(r(0, i), 1.0)], self.r0[i]);
        }
        for i in 0..3 {
            eq.push(&[(v(0, i), 1.0)], self.v0[i]);
        }
        let half_dt2 = 0.5 * dt * dt;
        for k in 0..nn {
            for i in 0..3 {
                eq.push(
                    &[
                        (r(k, i), -1.0),
                        (v(k, i), -dt),
                        (t(k, i), -half_dt2),
                        (r(k + 1, i), 1.0),
                    ],
                    half_dt2 * self.gravity[i],
                );
            }
            for i in 0..3 {
                eq.push(
                    &[(v(k, i), -1.0), (t(k, i), -dt), (v(k + 1, i), 1.0)],
                    dt * self.gravity[i],
                );
            }
        }
        for i in 0..3 {
            eq.push(&[(r(nn, i), 1.0)], 0.0);
        }
        for i in 0..3 {
            eq.push(&[(v(nn, i), 1.0)], 0.0);
        }

        let mut orthant = Rows::new();
        for k in 0..nn {
            orthant.push(&[(gamma(k), 1.0)], self.rho_max);
            orthant.push(&[(gamma(k), -1.0)], -self.rho_min);
        }

        let tan_point = self.pointing_deg.to_radians().tan();
        let tan_glide = self.glide_slope_deg.to_radians().tan();
        let mut cones = Vec::new();
        for k in 0..nn {
            let mut thrust = Rows::new();
            thrust.push(&[(gamma(k), -1.0)], 0.0);
            for i in 0..3 {
                thrust.push(&[(t(k, i), -1.0)], 0.0);
            }
            cones.push(thrust);
            let mut pointing = Rows::new();
            pointing.push(&[(t(k, 2), -tan_point)], 0.0);
            pointing.push(&[(t(k, 0), -1.0)], 0.0);
            pointing.push(&[(t(k, 1), -1.0)], 0.0);
            cones.push(pointing);
        }
        for k in 1..nn {
            let mut glide = Rows::new();
            glide.push(&[(r(k, 2), -tan_glide)], 0.0);
            glide.push(&[(r(k, 0), -1.0)], 0.0);
            glide.push(&[(r(k, 1), -1.0)], 0.0);
            cones.push(glide);
        }

        assemble(n, &p_upper, c, eq, orthant, cones)
    }
}

/// Intervals of each size: 156, 606 and 2906 variables.
pub fn intervals(size: Size) -> usize {
    match size {
        Size::Small => 15,
        Size::Medium => 60,
        Size::Large => 290,
    }
}

/// The family instance of `size` (nominal initial state).
pub fn instance(size: Size) -> SocpProblem {
    PoweredDescent::mars(intervals(size), 0).problem()
}
