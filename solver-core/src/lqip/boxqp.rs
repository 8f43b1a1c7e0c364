//! The box-constrained quadratic program of one stage's inputs, which
//! predicts that stage's active bounds during a polish.
//!
//! ```text
//! minimize   g'd + 1/2 d'M d
//! subject to lo_i <= d_i <= hi_i   (for the bounds present)
//! ```
//!
//! with `M` symmetric positive definite and `N` small (the number of
//! inputs). Solved by the primal active-set method from the projection of
//! `d = 0` onto the box: every iteration solves the equality-constrained
//! problem of the free coordinates, then either steps to the first bound
//! it meets (which joins the working set) or, at the minimizer of the
//! working set, releases the bound with the most negative multiplier. The
//! objective decreases strictly between working sets, so no set repeats
//! and the method ends after finitely many iterations; a bound on them
//! guards against rounding.

use super::riccati::{backward_sub, cholesky, forward_sub};
use crate::float::Float;

/// Where each coordinate of a box-QP solution lies.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Sides<const N: usize> {
    /// At its upper bound.
    pub upper: [bool; N],
    /// At its lower bound.
    pub lower: [bool; N],
}

/// The bounds `lo`, `hi` of the box (present where `has_lo`, `has_hi`).
#[derive(Clone, Copy, Debug)]
pub(crate) struct StageBox<T, const N: usize> {
    pub lo: [T; N],
    pub hi: [T; N],
    pub has_lo: [bool; N],
    pub has_hi: [bool; N],
}

/// The sides of the bounds active at the minimizer and the minimizer, or
/// `None` when `M` is not positive definite on the free coordinates, the
/// data are not finite or the iteration bound is reached.
pub(crate) fn solve<T: Float, const N: usize>(
    m: &[[T; N]; N],
    g: &[T; N],
    b: &StageBox<T, N>,
) -> Option<(Sides<N>, [T; N])> {
    let mut d = [T::ZERO; N];
    let mut sides = Sides {
        upper: [false; N],
        lower: [false; N],
    };
    for i in 0..N {
        if b.has_lo[i] && b.has_hi[i] && b.lo[i] > b.hi[i] {
            return None;
        }
        if b.has_hi[i] && !(d[i] < b.hi[i]) {
            d[i] = b.hi[i];
            sides.upper[i] = true;
        } else if b.has_lo[i] && !(d[i] > b.lo[i]) {
            d[i] = b.lo[i];
            sides.lower[i] = true;
        }
    }
    for _ in 0..4 * N + 4 {
        let fixed = |i: usize| sides.upper[i] || sides.lower[i];
        // the minimizer over the free coordinates, the fixed ones held
        let mut k = *m;
        let mut rhs = [T::ZERO; N];
        for i in 0..N {
            if fixed(i) {
                k[i] = [T::ZERO; N];
                k[i][i] = T::ONE;
                rhs[i] = d[i];
                continue;
            }
            let mut r = -g[i];
            for j in 0..N {
                if fixed(j) {
                    r -= m[i][j] * d[j];
                    k[i][j] = T::ZERO;
                }
            }
            rhs[i] = r;
        }
        let mut inv = [T::ZERO; N];
        if !cholesky(&mut k, &mut inv) {
            return None;
        }
        forward_sub(&k, &inv, &mut rhs);
        backward_sub(&k, &inv, &mut rhs);
        let target = rhs;
        if !target.iter().all(|v| v.is_finite()) {
            return None;
        }
        // the largest step towards it that stays in the box
        let mut alpha = T::ONE;
        let mut blocking = None;
        for i in 0..N {
            if fixed(i) {
                continue;
            }
            let p = target[i] - d[i];
            if b.has_hi[i] && target[i] > b.hi[i] && p > T::ZERO {
                let a = (b.hi[i] - d[i]) / p;
                if a < alpha {
                    alpha = a;
                    blocking = Some((i, true));
                }
            }
            if b.has_lo[i] && target[i] < b.lo[i] && p < T::ZERO {
                let a = (b.lo[i] - d[i]) / p;
                if a < alpha {
                    alpha = a;
                    blocking = Some((i, false));
                }
            }
        }
        if let Some((i, upper)) = blocking {
            let alpha = alpha.max(T::ZERO);
            for j in 0..N {
                if !fixed(j) {
                    d[j] += alpha * (target[j] - d[j]);
                }
            }
            if upper {
                d[i] = b.hi[i];
                sides.upper[i] = true;
            } else {
                d[i] = b.lo[i];
                sides.lower[i] = true;
            }
            continue;
        }
        d = target;
        // multipliers of the fixed bounds from the gradient g + M d
        let mut worst = T::ZERO;
        let mut release = None;
        for i in 0..N {
            if !fixed(i) {
                continue;
            }
            let mut grad = g[i];
            for j in 0..N {
                grad += m[i][j] * d[j];
            }
            let z = if sides.upper[i] { -grad } else { grad };
            if z < worst {
                worst = z;
                release = Some(i);
            }
        }
        match release {
            None => return Some((sides, d)),
            Some(i) => {
                sides.upper[i] = false;
                sides.lower[i] = false;
            }
        }
    }
    None
}

#[cfg(test)]
mod tests {
    extern crate std;
    use super::*;
    use std::vec;
    use std::vec::Vec;

    /// Brute force: every assignment of free / upper / lower, the one
    /// that satisfies the optimality conditions.
    fn brute(m: &[[f64; 3]; 3], g: &[f64; 3], b: &StageBox<f64, 3>) -> Sides<3> {
        for code in 0..27 {
            let mut c = code;
            let mut sides = Sides {
                upper: [false; 3],
                lower: [false; 3],
            };
            for i in 0..3 {
                match c % 3 {
                    1 => sides.upper[i] = true,
                    2 => sides.lower[i] = true,
                    _ => {}
                }
                c /= 3;
            }
            let fixed = |i: usize| sides.upper[i] || sides.lower[i];
            let mut d = [0.0; 3];
            for i in 0..3 {
                if sides.upper[i] {
                    d[i] = b.hi[i];
                }
                if sides.lower[i] {
                    d[i] = b.lo[i];
                }
            }
            // Gauss-Jordan on the free block
            let free: Vec<usize> = (0..3).filter(|&i| !fixed(i)).collect();
            let n = free.len();
            let mut a = vec![vec![0.0; n + 1]; n];
            for (r, &i) in free.iter().enumerate() {
                for (c, &j) in free.iter().enumerate() {
                    a[r][c] = m[i][j];
                }
                a[r][n] = -g[i]
                    - (0..3)
                        .filter(|&j| fixed(j))
                        .map(|j| m[i][j] * d[j])
                        .sum::<f64>();
            }
            for col in 0..n {
                let piv = a[col][col];
                for c in 0..=n {
                    a[col][c] /= piv;
                }
                for r in 0..n {
                    if r != col {
                        let f = a[r][col];
                        for c in 0..=n {
                            a[r][c] -= f * a[col][c];
                        }
                    }
                }
            }
            for (r, &i) in free.iter().enumerate() {
                d[i] = a[r][n];
            }
            let feasible = (0..3).all(|i| d[i] <= b.hi[i] + 1e-12 && d[i] >= b.lo[i] - 1e-12);
            let dual_ok = (0..3).all(|i| {
                let grad = g[i] + (0..3).map(|j| m[i][j] * d[j]).sum::<f64>();
                (!sides.upper[i] || grad <= 1e-12) && (!sides.lower[i] || grad >= -1e-12)
            });
            if feasible && dual_ok {
                return sides;
            }
        }
        panic!("no KKT point");
    }

    #[test]
    fn matches_the_enumerated_kkt_point() {
        // a deterministic spread of coupled problems
        let mut seed = 7u64;
        let mut next = move || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((seed >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
        };
        for _ in 0..2000 {
            let mut l = [[0.0; 3]; 3];
            for i in 0..3 {
                for j in 0..=i {
                    l[i][j] = next();
                }
                l[i][i] = l[i][i].abs() + 0.1;
            }
            let mut m = [[0.0; 3]; 3];
            for i in 0..3 {
                for j in 0..3 {
                    m[i][j] = (0..3).map(|k| l[i][k] * l[j][k]).sum();
                }
            }
            let g = [3.0 * next(), 3.0 * next(), 3.0 * next()];
            let mut b = StageBox {
                lo: [0.0; 3],
                hi: [0.0; 3],
                has_lo: [true; 3],
                has_hi: [true; 3],
            };
            for i in 0..3 {
                let (a, c) = (next(), next());
                b.lo[i] = a.min(c);
                b.hi[i] = a.max(c);
            }
            let (sides, _) = solve(&m, &g, &b).expect("solved");
            assert_eq!(sides, brute(&m, &g, &b), "m {m:?} g {g:?} box {b:?}");
        }
    }

    #[test]
    fn absent_bounds_and_a_start_outside_the_box() {
        // d = 0 violates the lower bound of coordinate 0; coordinate 1 is free
        let m = [[2.0, 1.0], [1.0, 2.0]];
        let g = [-4.0, 1.0];
        let b = StageBox {
            lo: [0.5, 0.0],
            hi: [1.0, 0.0],
            has_lo: [true, false],
            has_hi: [true, false],
        };
        // unconstrained d = (3, -2); with d_0 = 1: d_1 = -1, gradient of d_0 = -3 < 0
        let (sides, d) = solve(&m, &g, &b).expect("solved");
        assert_eq!(sides.upper, [true, false]);
        assert!((d[0] - 1.0).abs() < 1e-15 && (d[1] + 1.0).abs() < 1e-15);
        assert_eq!(sides.lower, [false, false]);
    }

    #[test]
    fn indefinite_hessian_is_refused() {
        let m = [[1.0, 2.0], [2.0, 1.0]];
        let b = StageBox {
            lo: [-1.0; 2],
            hi: [1.0; 2],
            has_lo: [true; 2],
            has_hi: [true; 2],
        };
        assert_eq!(solve(&m, &[0.1, 0.2], &b), None);
    }
}
