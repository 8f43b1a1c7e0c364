//! Discretization of one interval on the variational equations, by an
//! adaptive Dormand-Prince 5(4) integrator or by classical fixed-step RK4.
//!
//! Over normalized time `tau in [0, dtau]` with the control interpolated
//! between the node values (first-order hold: `u = (1 - sigma) u0 +
//! sigma u1`, `sigma = tau / dtau`; zero-order hold: `u = u0`), it advances
//! the state together with `Phi' = A Phi`, `Bm' = A Bm + B (1 - sigma)`,
//! `Bp' = A Bp + B sigma`, `S' = A S + df/ds` (ZOH: `Bm' = A Bm + B`,
//! `Bp = 0`), all dense, with the error of every component controlled. The
//! adaptive result approximates the exact flow map and its derivatives, so
//! its difference from the generated crate's fixed-step RK4 is that
//! method's truncation error; the fixed-step result with the same substeps
//! is the same numerical method implemented independently (dense, dual
//! numbers), so the generated crate must agree with it to rounding.

use super::problem::{Hold, Integrator, Problem};

/// The discretization of one interval.
#[derive(Clone, Debug)]
pub struct Interval {
    /// Propagated state `x(t_{k+1})`.
    pub xprop: Vec<f64>,
    /// State transition matrix, `phi[i][j]`.
    pub phi: Vec<Vec<f64>>,
    /// Control matrix of the node at the start of the interval.
    pub bm: Vec<Vec<f64>>,
    /// Control matrix of the node at the end of the interval (zero for ZOH).
    pub bp: Vec<Vec<f64>>,
    /// Dilation column.
    pub sd: Vec<f64>,
    /// Accepted integration steps.
    pub steps: usize,
}

/// Why an interval could not be integrated.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum IntegrateError {
    /// The dynamics or their derivatives left the finite numbers.
    NonFinite,
    /// The step-size control did not reach the end of the interval within
    /// its step budget.
    StepLimit,
}

const C: [f64; 7] = [0.0, 0.2, 0.3, 0.8, 8.0 / 9.0, 1.0, 1.0];
const A: [[f64; 6]; 7] = [
    [0.0; 6],
    [0.2, 0.0, 0.0, 0.0, 0.0, 0.0],
    [3.0 / 40.0, 9.0 / 40.0, 0.0, 0.0, 0.0, 0.0],
    [44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0, 0.0, 0.0, 0.0],
    [
        19372.0 / 6561.0,
        -25360.0 / 2187.0,
        64448.0 / 6561.0,
        -212.0 / 729.0,
        0.0,
        0.0,
    ],
    [
        9017.0 / 3168.0,
        -355.0 / 33.0,
        46732.0 / 5247.0,
        49.0 / 176.0,
        -5103.0 / 18656.0,
        0.0,
    ],
    [
        35.0 / 384.0,
        0.0,
        500.0 / 1113.0,
        125.0 / 192.0,
        -2187.0 / 6784.0,
        11.0 / 84.0,
    ],
];
/// Fifth-order weights minus the embedded fourth-order ones.
const E: [f64; 7] = [
    71.0 / 57600.0,
    0.0,
    -71.0 / 16695.0,
    71.0 / 1920.0,
    -17253.0 / 339200.0,
    22.0 / 525.0,
    -1.0 / 40.0,
];

/// Step attempts per interval before the integration gives up.
const MAX_STEPS: usize = 20_000;

/// Derivative of the augmented state `v` (rows `[x | Phi | Bm | Bp | S]`).
#[allow(clippy::too_many_arguments)]
fn derivative(
    pb: &Problem,
    hold: Hold,
    v: &[f64],
    sigma: f64,
    u0: &[f64],
    u1: &[f64],
    s: f64,
    dv: &mut [f64],
) -> bool {
    let (nx, nu) = (pb.nx, pb.nu);
    let w = 1 + nx + 2 * nu + 1;
    let (lm, lp) = match hold {
        Hold::Foh => (1.0 - sigma, sigma),
        Hold::Zoh => (1.0, 0.0),
    };
    let u: Vec<f64> = u0.iter().zip(u1).map(|(a, b)| lm * a + lp * b).collect();
    let x: Vec<f64> = (0..nx).map(|r| v[r * w]).collect();
    let lin = pb.f_jac(&x, &u, s);
    for r in 0..nx {
        for col in 1..w {
            let mut acc = 0.0;
            for (l, &arl) in lin.a[r].iter().enumerate() {
                if arl != 0.0 {
                    acc += arl * v[l * w + col];
                }
            }
            dv[r * w + col] = acc;
        }
        dv[r * w] = lin.f[r];
        for j in 0..nu {
            dv[r * w + 1 + nx + j] += lin.b[r][j] * lm;
            dv[r * w + 1 + nx + nu + j] += lin.b[r][j] * lp;
        }
        dv[r * w + w - 1] += lin.ds[r];
    }
    dv.iter().all(|e| e.is_finite())
}

/// Integrates one interval of normalized length `dtau` from `x0` with the
/// node controls `u0`, `u1` and dilation `s`.
///
/// # Errors
/// [`IntegrateError`] when the integration leaves the finite numbers or
/// needs more than its step budget.
pub fn interval(
    pb: &Problem,
    hold: Hold,
    dtau: f64,
    x0: &[f64],
    u0: &[f64],
    u1: &[f64],
    s: f64,
) -> Result<Interval, IntegrateError> {
    let (nx, nu) = (pb.nx, pb.nu);
    let w = 1 + nx + 2 * nu + 1;
    let len = nx * w;
    let (rtol, atol) = (pb.settings.integrator_rtol, pb.settings.integrator_atol);
    let mut v = vec![0.0; len];
    for r in 0..nx {
        v[r * w] = x0[r];
        v[r * w + 1 + r] = 1.0;
    }
    let mut k = vec![vec![0.0; len]; 7];
    let mut stage = vec![0.0; len];
    let mut next = vec![0.0; len];
    let mut t = 0.0;
    let mut h = dtau / 8.0;
    let mut steps = 0;
    if !derivative(pb, hold, &v, 0.0, u0, u1, s, &mut k[0]) {
        return Err(IntegrateError::NonFinite);
    }
    let mut tries = 0;
    while t < dtau * (1.0 - 1e-14) {
        tries += 1;
        if tries > MAX_STEPS {
            return Err(IntegrateError::StepLimit);
        }
        h = h.min(dtau - t);
        for st in 1..7 {
            for i in 0..len {
                let mut acc = 0.0;
                for (j, kj) in k.iter().enumerate().take(st) {
                    acc += A[st][j] * kj[i];
                }
                stage[i] = v[i] + h * acc;
            }
            let sigma = (t + C[st] * h) / dtau;
            let (head, tail) = k.split_at_mut(st);
            let _ = head;
            if !derivative(pb, hold, &stage, sigma, u0, u1, s, &mut tail[0]) {
                return Err(IntegrateError::NonFinite);
            }
        }
        // the last stage is evaluated at the fifth-order solution (FSAL)
        next.copy_from_slice(&stage);
        let mut err = 0.0;
        for i in 0..len {
            let mut e = 0.0;
            for (j, kj) in k.iter().enumerate() {
                e += E[j] * kj[i];
            }
            let sc = atol + rtol * v[i].abs().max(next[i].abs());
            let r = h * e / sc;
            err += r * r;
        }
        let err = (err / len as f64).sqrt();
        if !err.is_finite() {
            return Err(IntegrateError::NonFinite);
        }
        if err <= 1.0 {
            t += h;
            v.copy_from_slice(&next);
            let last = k[6].clone();
            k[0] = last;
            steps += 1;
        }
        let factor = if err == 0.0 {
            5.0
        } else {
            (0.9 * err.powf(-0.2)).clamp(0.2, 5.0)
        };
        h *= factor;
    }
    let row = |r: usize, a: usize, n: usize| v[r * w + a..r * w + a + n].to_vec();
    Ok(Interval {
        xprop: (0..nx).map(|r| v[r * w]).collect(),
        phi: (0..nx).map(|r| row(r, 1, nx)).collect(),
        bm: (0..nx).map(|r| row(r, 1 + nx, nu)).collect(),
        bp: (0..nx).map(|r| row(r, 1 + nx + nu, nu)).collect(),
        sd: (0..nx).map(|r| v[r * w + w - 1]).collect(),
        steps,
    })
}

/// Integrates one interval with `integrator`.
///
/// # Errors
/// [`IntegrateError`] as [`interval`].
#[allow(clippy::too_many_arguments)]
pub fn interval_with(
    pb: &Problem,
    integrator: Integrator,
    hold: Hold,
    dtau: f64,
    x0: &[f64],
    u0: &[f64],
    u1: &[f64],
    s: f64,
) -> Result<Interval, IntegrateError> {
    match integrator {
        Integrator::Adaptive => interval(pb, hold, dtau, x0, u0, u1, s),
        Integrator::Rk4 { substeps } => rk4(pb, hold, substeps, dtau, x0, u0, u1, s),
    }
}

/// Integrates one interval with `substeps` classical RK4 steps.
///
/// # Errors
/// [`IntegrateError::NonFinite`] when the integration leaves the finite
/// numbers, [`IntegrateError::StepLimit`] for zero substeps.
#[allow(clippy::too_many_arguments)]
pub fn rk4(
    pb: &Problem,
    hold: Hold,
    substeps: usize,
    dtau: f64,
    x0: &[f64],
    u0: &[f64],
    u1: &[f64],
    s: f64,
) -> Result<Interval, IntegrateError> {
    if substeps == 0 {
        return Err(IntegrateError::StepLimit);
    }
    let (nx, nu) = (pb.nx, pb.nu);
    let w = 1 + nx + 2 * nu + 1;
    let len = nx * w;
    let mut v = vec![0.0; len];
    for r in 0..nx {
        v[r * w] = x0[r];
        v[r * w + 1 + r] = 1.0;
    }
    let h = dtau / substeps as f64;
    let mut k = [
        vec![0.0; len],
        vec![0.0; len],
        vec![0.0; len],
        vec![0.0; len],
    ];
    let mut stage = vec![0.0; len];
    for step in 0..substeps {
        let s0 = step as f64 / substeps as f64;
        let ds = 1.0 / substeps as f64;
        let sig = [s0, s0 + 0.5 * ds, s0 + 0.5 * ds, s0 + ds];
        let frac = [0.5, 0.5, 1.0];
        for st in 0..4 {
            if st == 0 {
                stage.copy_from_slice(&v);
            } else {
                for i in 0..len {
                    stage[i] = v[i] + frac[st - 1] * h * k[st - 1][i];
                }
            }
            if !derivative(pb, hold, &stage, sig[st], u0, u1, s, &mut k[st]) {
                return Err(IntegrateError::NonFinite);
            }
        }
        for i in 0..len {
            v[i] += h / 6.0 * (k[0][i] + 2.0 * k[1][i] + 2.0 * k[2][i] + k[3][i]);
        }
    }
    let row = |r: usize, a: usize, n: usize| v[r * w + a..r * w + a + n].to_vec();
    Ok(Interval {
        xprop: (0..nx).map(|r| v[r * w]).collect(),
        phi: (0..nx).map(|r| row(r, 1, nx)).collect(),
        bm: (0..nx).map(|r| row(r, 1 + nx, nu)).collect(),
        bp: (0..nx).map(|r| row(r, 1 + nx + nu, nu)).collect(),
        sd: (0..nx).map(|r| v[r * w + w - 1]).collect(),
        steps: substeps,
    })
}
