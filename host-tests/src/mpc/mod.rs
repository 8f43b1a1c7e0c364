//! Linear MPC of the Crazyflie quadrotor about hover (the TinyMPC example at
//! 50 Hz, `shared/problems/linear_mpc.md`): the canonical QP with a
//! reference per knot, its runtime data (`b` from the measured state, `c`
//! from the reference window), the closed-loop scenarios and the per-step
//! solvers that run them.
//!
//! Decision vector `z = [u_0, x_1, u_1, ..., u_{N-2}, x_{N-1}]` (`N` state
//! knots, `N - 1` inputs):
//!
//! ```text
//! minimize   sum_{k=1}^{N-1} 1/2 (x_k - r_k)'Q(x_k - r_k) + sum_{k=0}^{N-2} 1/2 u_k'R u_k
//! subject to x_1 - B u_0 = A x_0,   x_{k+1} - A x_k - B u_k = 0  (k >= 1),
//!            |u_k| <= 0.5,  |x_k| <= 5  (elementwise, k = 1..N-1)
//! ```
//!
//! The constant `1/2 r_k'Q r_k` is left out of the objective. Only `b` (its
//! first `NX` rows) and `c` depend on the measured state and the reference;
//! everything else is structural, so one generated crate serves every step.

pub mod check;
pub mod generated;
pub mod report;
pub mod riccati;
pub mod scenario;
pub mod step;

pub use crate::families::mpc::{
    A, B, HOVER_REFERENCE, HOVER_X0, NU, NX, Q_DIAG, R_DIAG, STAGE, U_MAX, X_MAX,
    reference_constant,
};
use crate::families::{Rows, assemble};
use codegen::socp::SocpProblem;
use solver_core::conic::Settings;

/// The horizons of the committed problem files, with their file stems.
pub const HORIZONS: [(usize, &str); 3] = [
    (10, "linear_mpc_n10"),
    (20, "linear_mpc"),
    (30, "linear_mpc_n30"),
];

/// Number of variables `16 (N - 1)`.
pub fn num_variables(horizon: usize) -> usize {
    STAGE * stages(horizon)
}

/// Number of equality rows `12 (N - 1)`.
pub fn num_equalities(horizon: usize) -> usize {
    NX * stages(horizon)
}

/// Position of `u_k` in the decision vector.
pub fn u_index(k: usize) -> usize {
    STAGE * k
}

/// Position of `x_k` (`k >= 1`) in the decision vector.
pub fn x_index(k: usize) -> usize {
    STAGE * k.saturating_sub(1) + NU
}

fn stages(horizon: usize) -> usize {
    horizon.saturating_sub(1).max(1)
}

/// `A x`.
pub fn a_times(x: &[f64; NX]) -> [f64; NX] {
    let mut out = [0.0; NX];
    for (o, row) in out.iter_mut().zip(&A) {
        *o = row.iter().zip(x).map(|(a, v)| a * v).sum();
    }
    out
}

/// One simulation step `A x + B u`.
pub fn propagate(x: &[f64; NX], u: &[f64; NU]) -> [f64; NX] {
    let mut out = a_times(x);
    for (o, row) in out.iter_mut().zip(&B) {
        *o += row.iter().zip(u).map(|(b, v)| b * v).sum::<f64>();
    }
    out
}

/// Writes the equality right-hand side for the measured state `x0`: `A x0`
/// on the first block, zero elsewhere.
pub fn fill_b(x0: &[f64; NX], b: &mut [f64]) {
    b.fill(0.0);
    for (dst, v) in b.iter_mut().zip(a_times(x0)) {
        *dst = v;
    }
}

/// Writes the linear cost for the references `refs[k - 1] = r_k`
/// (`k = 1..N-1`): `-Q r_k` on `x_k`, zero on the inputs. Missing
/// references count as zero.
pub fn fill_c(refs: &[[f64; NX]], c: &mut [f64]) {
    c.fill(0.0);
    for (k, r) in refs.iter().enumerate() {
        let at = x_index(k + 1);
        for (i, (q, ri)) in Q_DIAG.iter().zip(r).enumerate() {
            if let Some(dst) = c.get_mut(at + i) {
                *dst = -q * ri;
            }
        }
    }
}

/// The canonical QP with `horizon` state knots (`horizon >= 2`), measured
/// state `x0` and references `refs[k - 1] = r_k`, `k = 1..N-1`.
///
/// The rows of `G` are two per variable, in decision-vector order: `z_j <=
/// bound`, then `-z_j <= bound`.
pub fn qp(horizon: usize, x0: &[f64; NX], refs: &[[f64; NX]]) -> SocpProblem {
    let stages = stages(horizon);
    let n = STAGE * stages;

    let mut p_upper = Vec::with_capacity(n);
    for k in 0..stages {
        for (i, &r) in R_DIAG.iter().enumerate() {
            p_upper.push((u_index(k) + i, u_index(k) + i, r));
        }
        for (i, &q) in Q_DIAG.iter().enumerate() {
            let j = x_index(k + 1) + i;
            p_upper.push((j, j, q));
        }
    }
    let mut c = vec![0.0; n];
    fill_c(refs, &mut c);

    let mut eq = Rows::new();
    let ax0 = a_times(x0);
    for k in 0..stages {
        for i in 0..NX {
            let mut row = vec![(x_index(k + 1) + i, 1.0)];
            for (j, &bij) in B[i].iter().enumerate() {
                if bij != 0.0 {
                    row.push((u_index(k) + j, -bij));
                }
            }
            if k > 0 {
                for (j, &aij) in A[i].iter().enumerate() {
                    if aij != 0.0 {
                        row.push((x_index(k) + j, -aij));
                    }
                }
            }
            eq.push(&row, if k == 0 { ax0[i] } else { 0.0 });
        }
    }

    let mut boxes = Rows::new();
    for j in 0..n {
        let bound = if j % STAGE < NU { U_MAX } else { X_MAX };
        boxes.push(&[(j, 1.0)], bound);
        boxes.push(&[(j, -1.0)], bound);
    }

    assemble(n, &p_upper, c, eq, boxes, Vec::new())
}

/// Settings of the per-step solves: the runtime's defaults with the gap
/// and feasibility tolerances at `1e-10`. At the defaults' `1e-8` the
/// saturated hover transient leaves `u_0` up to `2e-4` from the exact
/// optimum (the cost is flat along weakly active bounds); at `1e-10` it is
/// within `4e-7`, for one more iteration in the median step.
pub fn step_settings() -> Settings<f64> {
    Settings {
        tol_gap_abs: 1e-10,
        tol_gap_rel: 1e-10,
        tol_feas: 1e-10,
        ..Settings::default()
    }
}

/// The cold-solve hover problem of `horizon` knots.
pub fn hover_qp(horizon: usize) -> SocpProblem {
    let refs = vec![HOVER_REFERENCE; stages(horizon)];
    qp(horizon, &HOVER_X0, &refs)
}

/// The first input `u_0` of a decision vector.
pub fn first_input(z: &[f64]) -> [f64; NU] {
    let mut u = [0.0; NU];
    for (dst, v) in u.iter_mut().zip(z) {
        *dst = *v;
    }
    u
}

/// Number of inputs of `z` within `tol` of a bound, and the number of
/// inputs.
pub fn active_input_bounds(horizon: usize, z: &[f64], tol: f64) -> (usize, usize) {
    let mut active = 0;
    for k in 0..stages(horizon) {
        for i in 0..NU {
            let v = z.get(u_index(k) + i).copied().unwrap_or(0.0);
            if (v.abs() - U_MAX).abs() <= tol {
                active += 1;
            }
        }
    }
    (active, NU * stages(horizon))
}
