//! The unconstrained minimum-derivative trajectory in closed form.
//!
//! Richter, Bry and Roy's formulation: the unknowns are the endpoint
//! derivatives `d` of every segment (orders `0..D`, `D = COEFFS / 2`), the
//! segment coefficients follow as `c_i = A^-1 S_i d_i` (see
//! [`basis`](super::basis)) and the cost is
//! `J = sum_i d_i' H_i d_i`, `H_i = T_i^(1 - 2D) S_i H S_i`. The mapping `M`
//! sends the derivatives at the waypoints, shared by the two segments that
//! meet there (so orders `0..D` are continuous), to the per-segment vectors
//! `d_i`; the selection `C` orders them into fixed `d_F` (waypoint positions
//! and every derivative at the two ends) and free `d_P` (orders `1..D` at
//! the interior waypoints). With `R = C M' H M C'` (block diagonal `H`),
//! `J = [d_F; d_P]' R [d_F; d_P]` and the optimum is
//! `d_P* = -R_PP^-1 R_FP' d_F`.
//!
//! `R_PP` is block tridiagonal (one block of `D - 1` rows per interior
//! waypoint), so it is scaled to unit diagonal (which removes the powers of
//! `T_i` that make the raw matrix span many decades when durations differ)
//! and factored by a block Cholesky in `O(SEGMENTS * D^3)`; the axes share
//! the factor. At the optimum the derivatives of orders `D..2D-1` are
//! continuous as well (the Euler-Lagrange conditions).

// Dense small-matrix loops index several arrays at once, as in the
// textbook algorithms.
#![allow(clippy::needless_range_loop)]

use crate::float::Float;

use super::PolyError;
use super::basis::{Basis, powi};
use super::piecewise::{PiecewisePolynomial, check_durations};

/// Scratch storage of [`solve_closed_form`] (caller-owned, usable in a
/// `static`); after a solve it holds the optimal endpoint derivatives.
#[derive(Clone, Debug)]
pub struct ClosedFormWorkspace<F, const SEGMENTS: usize, const COEFFS: usize, const DIM: usize> {
    /// Derivatives of orders `0..D` at the start of each segment, per axis.
    deriv: [[[F; COEFFS]; DIM]; SEGMENTS],
    /// Derivatives at the last waypoint.
    last: [[F; COEFFS]; DIM],
    /// Diagonal blocks of `R_PP` (then their Cholesky factors), one per
    /// interior waypoint.
    diag: [[[F; COEFFS]; COEFFS]; SEGMENTS],
    /// Blocks coupling interior waypoints `k` and `k + 1` (then
    /// `L_k^-1` times them).
    off: [[[F; COEFFS]; COEFFS]; SEGMENTS],
    /// Right-hand sides `-R_FP' d_F`, per interior waypoint and axis.
    rhs: [[[F; COEFFS]; DIM]; SEGMENTS],
    /// Unit-diagonal scaling of the free derivatives.
    scale: [[F; COEFFS]; SEGMENTS],
}

impl<F: Float, const SEGMENTS: usize, const COEFFS: usize, const DIM: usize> Default
    for ClosedFormWorkspace<F, SEGMENTS, COEFFS, DIM>
{
    fn default() -> Self {
        Self::new()
    }
}

impl<F: Float, const SEGMENTS: usize, const COEFFS: usize, const DIM: usize>
    ClosedFormWorkspace<F, SEGMENTS, COEFFS, DIM>
{
    /// Zeroed storage.
    pub const fn new() -> Self {
        ClosedFormWorkspace {
            deriv: [[[F::ZERO; COEFFS]; DIM]; SEGMENTS],
            last: [[F::ZERO; COEFFS]; DIM],
            diag: [[[F::ZERO; COEFFS]; COEFFS]; SEGMENTS],
            off: [[[F::ZERO; COEFFS]; COEFFS]; SEGMENTS],
            rhs: [[[F::ZERO; COEFFS]; DIM]; SEGMENTS],
            scale: [[F::ZERO; COEFFS]; SEGMENTS],
        }
    }

    /// Derivatives of orders `0..D` of `axis` at waypoint `k`
    /// (`0..=SEGMENTS`) after a solve.
    pub fn waypoint_derivatives(&self, k: usize, axis: usize) -> Option<&[F]> {
        let d = COEFFS / 2;
        let row = if k == SEGMENTS {
            self.last.get(axis)
        } else {
            self.deriv.get(k).and_then(|w| w.get(axis))
        }?;
        row.get(..d)
    }

    fn at(&self, k: usize, axis: usize, slot: usize) -> F {
        let row = if k == SEGMENTS {
            &self.last[axis]
        } else {
            &self.deriv[k][axis]
        };
        row[slot]
    }

    fn set_at(&mut self, k: usize, axis: usize, slot: usize, v: F) {
        if k == SEGMENTS {
            self.last[axis][slot] = v;
        } else {
            self.deriv[k][axis][slot] = v;
        }
    }

    /// Cost `J` and its gradient with respect to the durations at the
    /// derivatives held (after [`solve_closed_form`] with `durations`, the
    /// optimum, where by the envelope theorem this is the gradient of the
    /// optimal cost: the fixed values do not depend on the durations).
    pub fn cost_and_gradient(
        &self,
        basis: &Basis<F, COEFFS>,
        durations: &[F; SEGMENTS],
        grad: &mut [F; SEGMENTS],
    ) -> F {
        let d = COEFFS / 2;
        let mut cost = F::ZERO;
        for (i, (g, &dur)) in grad.iter_mut().zip(durations).enumerate() {
            let inv = F::ONE / dur;
            *g = F::ZERO;
            for axis in 0..DIM {
                for a in 0..COEFFS {
                    let (ka, sa) = if a < d { (i, a) } else { (i + 1, a - d) };
                    let xa = self.at(ka, axis, sa);
                    for b in 0..COEFFS {
                        let (kb, sb) = if b < d { (i, b) } else { (i + 1, b - d) };
                        let xb = self.at(kb, axis, sb);
                        // T^(1 - 2D + e_a + e_b), a negative power
                        let p = 2 * d - 1 - sa - sb;
                        let w = basis.h[a][b] * xa * xb;
                        let term = powi(inv, p) * w;
                        cost += term;
                        *g -= F::from_usize(p) * term * inv;
                    }
                }
            }
        }
        cost
    }
}

/// `T^(1 - 2D + e_a + e_b) H[a][b]`: the physical cost entry of a segment.
fn seg_entry<F: Float, const COEFFS: usize>(
    basis: &Basis<F, COEFFS>,
    inv_pow: &[F; COEFFS],
    inv: F,
    a: usize,
    b: usize,
) -> F {
    let d = COEFFS / 2;
    let (ea, eb) = (a % d, b % d);
    // 2D - 1 - e_a - e_b in 1..=2D-1; inv_pow holds powers 0..COEFFS
    let p = 2 * d - 1 - ea - eb;
    let ip = if p < COEFFS { inv_pow[p] } else { powi(inv, p) };
    basis.h[a][b] * ip
}

/// Solves the unconstrained problem and writes the trajectory to `out`;
/// returns the cost `J` summed over the axes.
///
/// `waypoints` has `SEGMENTS + 1` positions; `start` and `end` hold the
/// derivatives of orders `1..D` at the two ends (`D - 1` entries each,
/// e.g. velocity, acceleration and jerk for minimum snap).
///
/// # Errors
/// [`PolyError::Order`] for an invalid `COEFFS`, [`PolyError::Dimension`]
/// for wrong slice lengths or no segment, [`PolyError::InvalidDuration`],
/// [`PolyError::NonFinite`] for NaN/Inf data, [`PolyError::Singular`] when
/// the reduced system is not positive definite (rounding at extreme
/// duration ratios).
pub fn solve_closed_form<F: Float, const SEGMENTS: usize, const COEFFS: usize, const DIM: usize>(
    basis: &Basis<F, COEFFS>,
    durations: &[F; SEGMENTS],
    waypoints: &[[F; DIM]],
    start: &[[F; DIM]],
    end: &[[F; DIM]],
    work: &mut ClosedFormWorkspace<F, SEGMENTS, COEFFS, DIM>,
    out: &mut PiecewisePolynomial<F, SEGMENTS, COEFFS, DIM>,
) -> Result<F, PolyError> {
    if COEFFS < 2 || !COEFFS.is_multiple_of(2) {
        return Err(PolyError::Order);
    }
    let d = COEFFS / 2;
    let nf = d - 1;
    if SEGMENTS == 0 || waypoints.len() != SEGMENTS + 1 || start.len() != nf || end.len() != nf {
        return Err(PolyError::Dimension);
    }
    check_durations(durations)?;
    let finite = |s: &[[F; DIM]]| s.iter().flatten().all(|v| v.is_finite());
    if !finite(waypoints) || !finite(start) || !finite(end) {
        return Err(PolyError::NonFinite);
    }
    // powers of 1 / T_i
    let mut inv_pow = [[F::ONE; COEFFS]; SEGMENTS];
    for (ip, &dur) in inv_pow.iter_mut().zip(durations) {
        let inv = F::ONE / dur;
        for k in 1..COEFFS {
            ip[k] = ip[k - 1] * inv;
        }
    }
    let inv = |i: usize| F::ONE / durations[i];
    // fixed values, free ones zero
    for k in 0..=SEGMENTS {
        for axis in 0..DIM {
            for slot in 0..d {
                let v = if slot == 0 {
                    waypoints[k][axis]
                } else if k == 0 {
                    start[slot - 1][axis]
                } else if k == SEGMENTS {
                    end[slot - 1][axis]
                } else {
                    F::ZERO
                };
                work.set_at(k, axis, slot, v);
            }
        }
    }
    let interior = SEGMENTS - 1;
    // assemble R_PP (blocks) and -R_FP' d_F
    for ki in 0..interior {
        let k = ki + 1;
        let (l, r) = (k - 1, k);
        for a in 0..nf {
            for b in 0..nf {
                work.diag[ki][a][b] = seg_entry(basis, &inv_pow[l], inv(l), d + a + 1, d + b + 1)
                    + seg_entry(basis, &inv_pow[r], inv(r), a + 1, b + 1);
                work.off[ki][a][b] = if k + 1 < SEGMENTS {
                    seg_entry(basis, &inv_pow[r], inv(r), a + 1, d + b + 1)
                } else {
                    F::ZERO
                };
            }
            for axis in 0..DIM {
                let mut g = F::ZERO;
                for b in 0..COEFFS {
                    // segment l: waypoint k is its end (slot d + a + 1)
                    let (kb, sb) = if b < d { (l, b) } else { (k, b - d) };
                    g +=
                        seg_entry(basis, &inv_pow[l], inv(l), d + a + 1, b) * work.at(kb, axis, sb);
                    // segment r: waypoint k is its start (slot a + 1)
                    let (kb, sb) = if b < d { (k, b) } else { (k + 1, b - d) };
                    g += seg_entry(basis, &inv_pow[r], inv(r), a + 1, b) * work.at(kb, axis, sb);
                }
                work.rhs[ki][axis][a] = -g;
            }
        }
    }
    // unit-diagonal scaling
    for ki in 0..interior {
        for a in 0..nf {
            let dg = work.diag[ki][a][a];
            if !(dg > F::ZERO) || !dg.is_finite() {
                return Err(PolyError::Singular);
            }
            work.scale[ki][a] = F::ONE / dg.sqrt();
        }
    }
    for ki in 0..interior {
        for a in 0..nf {
            let sa = work.scale[ki][a];
            for b in 0..nf {
                work.diag[ki][a][b] *= sa * work.scale[ki][b];
                if ki + 1 < interior {
                    work.off[ki][a][b] *= sa * work.scale[ki + 1][b];
                }
            }
            for axis in 0..DIM {
                work.rhs[ki][axis][a] *= sa;
            }
        }
    }
    // block Cholesky, forward substitution
    for ki in 0..interior {
        if ki > 0 {
            // X = L_{k-1}^-1 O_{k-1}; U_k -= X'X; b_k -= X' z_{k-1}
            let lprev = work.diag[ki - 1];
            let mut x = work.off[ki - 1];
            for col in 0..nf {
                for i in 0..nf {
                    let mut s = x[i][col];
                    for j in 0..i {
                        s -= lprev[i][j] * x[j][col];
                    }
                    x[i][col] = s / lprev[i][i];
                }
            }
            work.off[ki - 1] = x;
            for a in 0..nf {
                for b in 0..nf {
                    let mut s = F::ZERO;
                    for j in 0..nf {
                        s += x[j][a] * x[j][b];
                    }
                    work.diag[ki][a][b] -= s;
                }
                for axis in 0..DIM {
                    let mut s = F::ZERO;
                    for j in 0..nf {
                        s += x[j][a] * work.rhs[ki - 1][axis][j];
                    }
                    work.rhs[ki][axis][a] -= s;
                }
            }
        }
        cholesky(&mut work.diag[ki], nf)?;
        let l = work.diag[ki];
        for axis in 0..DIM {
            let z = &mut work.rhs[ki][axis];
            for i in 0..nf {
                let mut s = z[i];
                for j in 0..i {
                    s -= l[i][j] * z[j];
                }
                z[i] = s / l[i][i];
            }
        }
    }
    // back substitution: x_k = L_k^-T (z_k - X_k x_{k+1})
    for ki in (0..interior).rev() {
        let l = work.diag[ki];
        for axis in 0..DIM {
            let mut z = work.rhs[ki][axis];
            if ki + 1 < interior {
                let x = &work.off[ki];
                let next = work.rhs[ki + 1][axis];
                for i in 0..nf {
                    let mut s = F::ZERO;
                    for j in 0..nf {
                        s += x[i][j] * next[j];
                    }
                    z[i] -= s;
                }
            }
            for i in (0..nf).rev() {
                let mut s = z[i];
                for j in i + 1..nf {
                    s -= l[j][i] * z[j];
                }
                z[i] = s / l[i][i];
            }
            work.rhs[ki][axis] = z;
        }
    }
    for ki in 0..interior {
        for axis in 0..DIM {
            for a in 0..nf {
                let v = work.rhs[ki][axis][a] * work.scale[ki][a];
                if !v.is_finite() {
                    return Err(PolyError::Singular);
                }
                work.set_at(ki + 1, axis, a + 1, v);
            }
        }
    }
    // coefficients c = A^-1 S d, and the cost
    let mut coeffs = [[[F::ZERO; COEFFS]; DIM]; SEGMENTS];
    let mut cost = F::ZERO;
    for (i, ci) in coeffs.iter_mut().enumerate() {
        let dur = durations[i];
        let mut tpow = [F::ONE; COEFFS];
        for k in 1..COEFFS {
            tpow[k] = tpow[k - 1] * dur;
        }
        for (axis, c) in ci.iter_mut().enumerate() {
            let mut dt = [F::ZERO; COEFFS];
            for s in 0..d {
                dt[s] = work.at(i, axis, s) * tpow[s];
                dt[d + s] = work.at(i + 1, axis, s) * tpow[s];
            }
            for (k, ck) in c.iter_mut().enumerate() {
                let mut acc = F::ZERO;
                for (s, &v) in dt.iter().enumerate() {
                    acc += basis.a_inv[k][s] * v;
                }
                *ck = acc;
            }
            let mut j = F::ZERO;
            for a in 0..COEFFS {
                for b in 0..COEFFS {
                    j += dt[a] * basis.h[a][b] * dt[b];
                }
            }
            cost += j * inv_pow[i][2 * d - 1];
        }
    }
    out.set(*durations, coeffs);
    Ok(cost)
}

/// In-place Cholesky `A = L L'` of the leading `n x n` block (lower
/// triangle written, upper left as is).
fn cholesky<F: Float, const N: usize>(a: &mut [[F; N]; N], n: usize) -> Result<(), PolyError> {
    for j in 0..n.min(N) {
        let mut s = a[j][j];
        for k in 0..j {
            s -= a[j][k] * a[j][k];
        }
        if !(s > F::ZERO) || !s.is_finite() {
            return Err(PolyError::Singular);
        }
        let ljj = s.sqrt();
        a[j][j] = ljj;
        for i in j + 1..n.min(N) {
            let mut t = a[i][j];
            for k in 0..j {
                t -= a[i][k] * a[j][k];
            }
            a[i][j] = t / ljj;
        }
    }
    Ok(())
}
