//! Linear MPC of the Crazyflie quadrotor about hover (the TinyMPC example
//! model at 50 Hz, see `shared/problems/linear_mpc.md`), stagewise
//! variables `[u_0, x_1, u_1, x_2, ..., u_{N-2}, x_{N-1}]`:
//!
//! ```text
//! minimize   sum_{k=1}^{N-1} 1/2 (x_k - r)'Q(x_k - r) + sum_{k=0}^{N-2} 1/2 u_k'R u_k
//! subject to x_{k+1} = A x_k + B u_k,  x_0 given,
//!            |u_k| <= 0.5,  |x_k| <= 5  (elementwise)
//! ```
//!
//! The constant `1/2 r'Qr` per stage is left out of the objective.

use super::{Rows, Size, SplitMix64, assemble};
use codegen::socp::SocpProblem;

/// State dimension.
pub const NX: usize = 12;
/// Input dimension.
pub const NU: usize = 4;

/// State transition matrix, row-major.
pub const A: [[f64; NX]; NX] = [
    [
        1.0, 0.0, 0.0, 0.0, 0.003924, 0.0, 0.02, 0.0, 0.0, 0.0, 0.0000131, 0.0,
    ],
    [
        0.0, 1.0, 0.0, -0.003924, 0.0, 0.0, 0.0, 0.02, 0.0, -0.0000131, 0.0, 0.0,
    ],
    [0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.02, 0.0, 0.0, 0.0],
    [0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.01, 0.0, 0.0],
    [0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.01, 0.0],
    [0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.01],
    [
        0.0, 0.0, 0.0, 0.0, 0.3924, 0.0, 1.0, 0.0, 0.0, 0.0, 0.001962, 0.0,
    ],
    [
        0.0, 0.0, 0.0, -0.3924, 0.0, 0.0, 0.0, 1.0, 0.0, -0.001962, 0.0, 0.0,
    ],
    [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0],
    [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0],
    [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0],
    [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0],
];

/// Input matrix, row-major.
pub const B: [[f64; NU]; NX] = [
    [-0.0000181, 0.0000199, 0.0000182, -0.0000200],
    [0.0000180, 0.0000198, -0.0000180, -0.0000198],
    [0.0008409, 0.0008409, 0.0008409, 0.0008409],
    [-0.0275355, -0.0303234, 0.0275663, 0.0302926],
    [-0.0276707, 0.0304278, 0.0277570, -0.0305141],
    [0.0019748, -0.0007224, -0.0027844, 0.0015320],
    [-0.0036193, 0.0039800, 0.0036306, -0.0039912],
    [0.0036016, 0.0039663, -0.0036057, -0.0039623],
    [0.0840857, 0.0840857, 0.0840857, 0.0840857],
    [-5.5070921, -6.0646807, 5.5132527, 6.0585201],
    [-5.5341404, 6.0855684, 5.5513900, -6.1028180],
    [0.3949542, -0.1444728, -0.5568752, 0.3063938],
];

/// Diagonal of the state weight `Q`.
pub const Q_DIAG: [f64; NX] = [
    100.0, 100.0, 100.0, 4.0, 4.0, 400.0, 4.0, 4.0, 4.0, 2.0408163, 2.0408163, 4.0,
];
/// Diagonal of the input weight `R`.
pub const R_DIAG: [f64; NU] = [4.0; NU];
/// Input bound (deviation from the hover command).
pub const U_MAX: f64 = 0.5;
/// State bound.
pub const X_MAX: f64 = 5.0;

/// Initial state of the cold-solve hover scenario.
pub const HOVER_X0: [f64; NX] = [0.0, 1.0, 0.0, 0.2, 0.0, 0.0, 0.1, 0.0, 0.0, 0.0, 0.0, 0.0];
/// Reference of the cold-solve hover scenario (hover at 2 m).
pub const HOVER_REFERENCE: [f64; NX] = [0.0, 0.0, 2.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0];

/// Variables per stage (one input and the next state).
pub const STAGE: usize = NX + NU;

/// Horizon (number of state knots `N`) of each size: 144, 464 and 2864
/// variables.
pub fn horizon(size: Size) -> usize {
    match size {
        Size::Small => 10,
        Size::Medium => 30,
        Size::Large => 180,
    }
}

/// The family instance of `size`: the cold-solve hover scenario.
pub fn instance(size: Size) -> SocpProblem {
    hover(horizon(size), &HOVER_X0, &HOVER_REFERENCE)
}

/// The hover scenario with the initial state perturbed by a seeded uniform
/// offset of at most `0.2` in each entry.
pub fn perturbed(horizon: usize, seed: u64) -> SocpProblem {
    let mut rng = SplitMix64::new(seed);
    let mut x0 = HOVER_X0;
    for v in &mut x0 {
        *v += rng.range(-0.2, 0.2);
    }
    hover(horizon, &x0, &HOVER_REFERENCE)
}

/// The MPC QP with `horizon` state knots (`horizon >= 2`), initial state
/// `x0` and constant reference `reference`.
pub fn hover(horizon: usize, x0: &[f64; NX], reference: &[f64; NX]) -> SocpProblem {
    let stages = horizon.saturating_sub(1).max(1);
    let n = STAGE * stages;
    let u_at = |k: usize| STAGE * k;
    let x_at = |k: usize| STAGE * (k - 1) + NU; // state x_k, k >= 1

    let mut p_upper = Vec::with_capacity(n);
    let mut c = vec![0.0; n];
    for k in 0..stages {
        for (i, &r) in R_DIAG.iter().enumerate() {
            p_upper.push((u_at(k) + i, u_at(k) + i, r));
        }
        for (i, &q) in Q_DIAG.iter().enumerate() {
            let j = x_at(k + 1) + i;
            p_upper.push((j, j, q));
            c[j] = -q * reference[i];
        }
    }

    // x_{k+1} - A x_k - B u_k = 0, with A x_0 moved to the right-hand side.
    let mut eq = Rows::new();
    for k in 0..stages {
        for i in 0..NX {
            let mut row = vec![(x_at(k + 1) + i, 1.0)];
            for (j, &bij) in B[i].iter().enumerate() {
                if bij != 0.0 {
                    row.push((u_at(k) + j, -bij));
                }
            }
            let mut rhs = 0.0;
            for (j, &aij) in A[i].iter().enumerate() {
                if aij == 0.0 {
                    continue;
                }
                if k == 0 {
                    rhs += aij * x0[j];
                } else {
                    row.push((x_at(k) + j, -aij));
                }
            }
            eq.push(&row, rhs);
        }
    }

    // Two-sided boxes on every variable, stagewise.
    let mut orthant = Rows::new();
    for j in 0..n {
        let bound = if j % STAGE < NU { U_MAX } else { X_MAX };
        orthant.push(&[(j, 1.0)], bound);
        orthant.push(&[(j, -1.0)], bound);
    }

    assemble(n, &p_upper, c, eq, orthant, Vec::new())
}

/// The constant `sum_{k=1}^{N-1} 1/2 r'Qr` left out of [`hover`]'s
/// objective.
pub fn reference_constant(horizon: usize, reference: &[f64; NX]) -> f64 {
    let per_stage: f64 = Q_DIAG
        .iter()
        .zip(reference)
        .map(|(q, r)| 0.5 * q * r * r)
        .sum();
    per_stage * horizon.saturating_sub(1) as f64
}
