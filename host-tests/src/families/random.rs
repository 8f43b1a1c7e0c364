//! Random conic programs with a known answer, for property tests.
//!
//! [`feasible`] builds a problem around a chosen primal-dual optimal point:
//! pick `x0`, `y0`, a complementary pair `s0 in K`, `z0 in K*` with
//! `s0'z0 = 0`, then set `b = A x0`, `h = G x0 + s0` and
//! `c = -P x0 - A'y0 - G'z0`. The KKT conditions hold at `(x0, y0, z0, s0)`,
//! so the problem is feasible, bounded, and its optimal value is
//! `1/2 x0'P x0 + c'x0`, whatever the rank of `P` or `A`.
//!
//! [`primal_infeasible`] and [`dual_infeasible`] build problems around a
//! chosen certificate instead.

use super::SplitMix64;
use crate::conic_checks::{dot, mul_add, mul_t_add, p_mul};
use codegen::socp::{Csc, SocpProblem};

/// Shape and conditioning of a random problem.
#[derive(Clone, Debug)]
pub struct RandomSpec {
    /// Seed of every random choice.
    pub seed: u64,
    /// Variables.
    pub n: usize,
    /// Independent equality rows (at most `n`).
    pub p: usize,
    /// Extra equality rows that duplicate or combine the others (rank
    /// deficiency with a consistent right-hand side).
    pub dependent_rows: usize,
    /// Nonnegative-orthant rows.
    pub l: usize,
    /// Second-order cone sizes.
    pub q: Vec<usize>,
    /// `true` for an LP (no `P`).
    pub lp: bool,
    /// Rank of `P = M M'` (clamped to `1..=n`); below `n` makes `P` singular.
    pub p_rank: usize,
    /// Fraction of stored entries in `A`, `G` and `M`.
    pub density: f64,
    /// Rows of `A` and `G` (cones blockwise) and columns are scaled by
    /// `10^u`, `u` uniform in `[-scaling, scaling]` (0: no scaling).
    pub scaling: f64,
}

/// A problem with its known optimum.
#[derive(Clone, Debug)]
pub struct KnownOptimum {
    /// The problem.
    pub problem: SocpProblem,
    /// Its optimal value.
    pub objective: f64,
    /// An optimal primal point.
    pub x: Vec<f64>,
}

fn sparse_random(rng: &mut SplitMix64, rows: usize, cols: usize, density: f64) -> Vec<f64> {
    let mut dense = vec![0.0; rows * cols];
    for r in 0..rows {
        for v in &mut dense[r * cols..(r + 1) * cols] {
            if rng.uniform() < density {
                *v = rng.normal();
            }
        }
        // At least one entry per row keeps every row meaningful.
        if cols > 0 && dense[r * cols..(r + 1) * cols].iter().all(|&v| v == 0.0) {
            dense[r * cols + rng.below(cols)] = rng.normal();
        }
    }
    dense
}

fn dense_to_upper(n: usize, dense: &[f64]) -> Csc {
    let mut t = Vec::new();
    for j in 0..n {
        for i in 0..=j {
            let v = dense[i * n + j];
            if v != 0.0 {
                t.push((i, j, v));
            }
        }
    }
    Csc::from_triplets(n, n, &t)
}

/// A point of the cone `R_+^l x Q^{q_1} x ...` and a point of its dual with
/// `s'z = 0`: each orthant row and each cone is active (`s = 0`), inactive
/// (`z = 0`), or (for cones of size at least 2) on the boundary of both.
fn complementary_pair(rng: &mut SplitMix64, l: usize, q: &[usize]) -> (Vec<f64>, Vec<f64>) {
    let mut s = Vec::new();
    let mut z = Vec::new();
    for _ in 0..l {
        if rng.uniform() < 0.5 {
            s.push(0.0);
            z.push(rng.range(0.1, 2.0));
        } else {
            s.push(rng.range(0.1, 2.0));
            z.push(0.0);
        }
    }
    for &size in q {
        let v: Vec<f64> = (1..size).map(|_| rng.normal()).collect();
        let norm = v.iter().map(|x| x * x).sum::<f64>().sqrt();
        let choice = rng.uniform();
        let interior = |rng: &mut SplitMix64| norm + rng.range(0.1, 2.0);
        if choice < 0.3 || size == 1 && choice < 0.5 {
            // s interior, z = 0.
            s.push(interior(rng));
            s.extend_from_slice(&v);
            z.extend(std::iter::repeat_n(0.0, size));
        } else if choice < 0.6 || size == 1 {
            // z interior, s = 0.
            s.extend(std::iter::repeat_n(0.0, size));
            z.push(interior(rng));
            z.extend_from_slice(&v);
        } else {
            // Both on the boundary: s = (|v|, v), z = a (|v|, -v).
            let a = rng.range(0.2, 3.0);
            s.push(norm);
            s.extend_from_slice(&v);
            z.push(a * norm);
            z.extend(v.iter().map(|x| -a * x));
        }
    }
    (s, z)
}

/// A random feasible, bounded problem with known optimal value.
pub fn feasible(spec: &RandomSpec) -> KnownOptimum {
    let mut rng = SplitMix64::new(spec.seed);
    let n = spec.n.max(1);
    let p_indep = spec.p.min(n);
    let m = spec.l + spec.q.iter().sum::<usize>();

    // P = M M' of the requested rank.
    let p_dense = if spec.lp {
        None
    } else {
        let rank = spec.p_rank.clamp(1, n);
        let mf = sparse_random(&mut rng, n, rank, spec.density.max(0.3));
        let mut pd = vec![0.0; n * n];
        for i in 0..n {
            for j in 0..n {
                pd[i * n + j] = (0..rank).map(|k| mf[i * rank + k] * mf[j * rank + k]).sum();
            }
        }
        Some(pd)
    };

    // A: independent random rows, then dependent ones.
    let mut a_dense = sparse_random(&mut rng, p_indep, n, spec.density);
    let dependent = if p_indep == 0 { 0 } else { spec.dependent_rows };
    for _ in 0..dependent {
        let i = rng.below(p_indep);
        let j = rng.below(p_indep);
        let (alpha, beta) = if rng.uniform() < 0.5 {
            (1.0, 0.0)
        } else {
            (rng.normal(), rng.normal())
        };
        let row: Vec<f64> = (0..n)
            .map(|k| alpha * a_dense[i * n + k] + beta * a_dense[j * n + k])
            .collect();
        a_dense.extend(row);
    }
    let p = p_indep + dependent;
    let mut g_dense = sparse_random(&mut rng, m, n, spec.density);

    // Scalings: rows of A, rows of G (one factor per cone), columns.
    let pick = |rng: &mut SplitMix64| {
        if spec.scaling > 0.0 {
            10f64.powf(rng.range(-spec.scaling, spec.scaling))
        } else {
            1.0
        }
    };
    for i in 0..p {
        let f = pick(&mut rng);
        a_dense[i * n..(i + 1) * n].iter_mut().for_each(|v| *v *= f);
    }
    let mut blocks: Vec<(usize, usize)> = (0..spec.l).map(|i| (i, 1)).collect();
    let mut start = spec.l;
    for &size in &spec.q {
        blocks.push((start, size));
        start += size;
    }
    for &(start, size) in &blocks {
        let f = pick(&mut rng);
        g_dense[start * n..(start + size) * n]
            .iter_mut()
            .for_each(|v| *v *= f);
    }
    let col: Vec<f64> = (0..n).map(|_| pick(&mut rng)).collect();
    for r in 0..p {
        for k in 0..n {
            a_dense[r * n + k] *= col[k];
        }
    }
    for r in 0..m {
        for k in 0..n {
            g_dense[r * n + k] *= col[k];
        }
    }
    let p_upper = p_dense.map(|mut pd| {
        for i in 0..n {
            for j in 0..n {
                pd[i * n + j] *= col[i] * col[j];
            }
        }
        dense_to_upper(n, &pd)
    });

    let a = Csc::from_dense(p, n, &a_dense);
    let g = Csc::from_dense(m, n, &g_dense);
    let x0: Vec<f64> = (0..n).map(|_| rng.normal()).collect();
    let y0: Vec<f64> = (0..p).map(|_| rng.normal()).collect();
    let (s0, z0) = complementary_pair(&mut rng, spec.l, &spec.q);

    let mut b = vec![0.0; p];
    mul_add(&a, &x0, &mut b);
    let mut h = s0.clone();
    mul_add(&g, &x0, &mut h);
    let mut problem = SocpProblem {
        n,
        m,
        p,
        l: spec.l,
        q: spec.q.clone(),
        p_upper,
        c: vec![0.0; n],
        a,
        b,
        g,
        h,
    };
    let mut minus_c = p_mul(&problem, &x0);
    mul_t_add(&problem.a, &y0, &mut minus_c);
    mul_t_add(&problem.g, &z0, &mut minus_c);
    problem.c = minus_c.iter().map(|v| -v).collect();
    let objective = 0.5 * dot(&x0, &p_mul(&problem, &x0)) + dot(&problem.c, &x0);
    KnownOptimum {
        problem,
        objective,
        x: x0,
    }
}

/// A random point of the interior of `R_+^l x Q^{q_1} x ...`.
fn interior_point(rng: &mut SplitMix64, l: usize, q: &[usize]) -> Vec<f64> {
    let mut v: Vec<f64> = (0..l).map(|_| rng.range(0.1, 2.0)).collect();
    for &size in q {
        let tail: Vec<f64> = (1..size).map(|_| rng.normal()).collect();
        let norm = tail.iter().map(|x| x * x).sum::<f64>().sqrt();
        v.push(norm + rng.range(0.1, 2.0));
        v.extend(tail);
    }
    v
}

/// A random primal-infeasible problem (`p >= 1`) with the certificate
/// `(y0, z0)`: `A'y0 + G'z0 = 0`, `z0 in int K*`, `b'y0 + h'z0 = -1`.
/// The dual is strictly feasible, so the problem is not also unbounded.
/// Returns the problem and the certificate.
pub fn primal_infeasible(
    seed: u64,
    n: usize,
    p: usize,
    l: usize,
    q: &[usize],
    lp: bool,
) -> (SocpProblem, Vec<f64>, Vec<f64>) {
    let mut rng = SplitMix64::new(seed);
    let n = n.max(1);
    let p = p.max(1);
    let m = l + q.iter().sum::<usize>();
    let mut a_dense = sparse_random(&mut rng, p, n, 0.6);
    let g_dense = sparse_random(&mut rng, m, n, 0.6);
    let mut y0: Vec<f64> = (0..p).map(|_| rng.normal()).collect();
    y0[p - 1] = if rng.uniform() < 0.5 { -1.0 } else { 1.0 };
    let z0 = interior_point(&mut rng, l, q);
    // Last row of A makes A'y0 + G'z0 = 0.
    for k in 0..n {
        let mut r: f64 = (0..m).map(|i| g_dense[i * n + k] * z0[i]).sum();
        r += (0..p - 1).map(|i| a_dense[i * n + k] * y0[i]).sum::<f64>();
        a_dense[(p - 1) * n + k] = -r / y0[p - 1];
    }
    let mut b: Vec<f64> = (0..p).map(|_| rng.normal()).collect();
    let h: Vec<f64> = (0..m).map(|_| rng.normal()).collect();
    let value = dot(&b[..p - 1], &y0[..p - 1]) + dot(&h, &z0);
    b[p - 1] = (-1.0 - value) / y0[p - 1];
    let p_upper = (!lp).then(|| {
        let d: Vec<(usize, usize, f64)> = (0..n).map(|i| (i, i, rng.range(0.5, 2.0))).collect();
        Csc::from_triplets(n, n, &d)
    });
    let mut problem = SocpProblem {
        n,
        m,
        p,
        l,
        q: q.to_vec(),
        p_upper,
        c: vec![0.0; n],
        a: Csc::from_dense(p, n, &a_dense),
        b,
        g: Csc::from_dense(m, n, &g_dense),
        h,
    };
    // c = -A'y1 - G'z1 with z1 in int K*: the dual is feasible, so the
    // problem is not also unbounded.
    let y1: Vec<f64> = (0..p).map(|_| rng.normal()).collect();
    let z1 = interior_point(&mut rng, l, q);
    let mut minus_c = vec![0.0; n];
    mul_t_add(&problem.a, &y1, &mut minus_c);
    mul_t_add(&problem.g, &z1, &mut minus_c);
    problem.c = minus_c.iter().map(|v| -v).collect();
    (problem, y0, z0)
}

/// A random unbounded (dual-infeasible) problem with the ray `d`:
/// `P d = 0`, `A d = 0`, `-G d in int K`, `c'd = -1`, and a strictly
/// feasible point. `P` (rank `n - 1`, absent for an LP) and `A` are dense.
/// Returns the problem and the ray.
pub fn dual_infeasible(
    seed: u64,
    n: usize,
    p: usize,
    l: usize,
    q: &[usize],
    lp: bool,
) -> (SocpProblem, Vec<f64>) {
    let mut rng = SplitMix64::new(seed);
    let n = n.max(2);
    let p = p.min(n - 1);
    let m = l + q.iter().sum::<usize>();
    let d: Vec<f64> = (0..n).map(|_| rng.normal()).collect();
    let dd = dot(&d, &d);
    let project = |v: &mut [f64]| {
        let f = dot(v, &d) / dd;
        v.iter_mut().zip(&d).for_each(|(x, di)| *x -= f * di);
    };
    let mut a_dense = vec![0.0; p * n];
    for row in a_dense.chunks_mut(n) {
        row.iter_mut().for_each(|v| *v = rng.normal());
        project(row);
    }
    let k = interior_point(&mut rng, l, q);
    let mut g_dense = vec![0.0; m * n];
    for (row, ki) in g_dense.chunks_mut(n).zip(&k) {
        row.iter_mut().for_each(|v| *v = rng.normal());
        // Row r of G d = -k_r.
        let f = (dot(row, &d) + ki) / dd;
        row.iter_mut().zip(&d).for_each(|(x, di)| *x -= f * di);
    }
    let p_upper = (!lp).then(|| {
        let mut mf = vec![0.0; n * (n - 1)];
        for j in 0..n - 1 {
            let mut v: Vec<f64> = (0..n).map(|_| rng.normal()).collect();
            project(&mut v);
            for (i, vi) in v.iter().enumerate() {
                mf[i * (n - 1) + j] = *vi;
            }
        }
        let mut pd = vec![0.0; n * n];
        for i in 0..n {
            for j in 0..n {
                pd[i * n + j] = (0..n - 1)
                    .map(|t| mf[i * (n - 1) + t] * mf[j * (n - 1) + t])
                    .sum();
            }
        }
        dense_to_upper(n, &pd)
    });
    let mut c: Vec<f64> = (0..n).map(|_| rng.normal()).collect();
    let f = (dot(&c, &d) + 1.0) / dd;
    c.iter_mut().zip(&d).for_each(|(x, di)| *x -= f * di);
    let x0: Vec<f64> = (0..n).map(|_| rng.normal()).collect();
    let a = Csc::from_dense(p, n, &a_dense);
    let g = Csc::from_dense(m, n, &g_dense);
    let mut b = vec![0.0; p];
    mul_add(&a, &x0, &mut b);
    let mut h = interior_point(&mut rng, l, q);
    mul_add(&g, &x0, &mut h);
    let problem = SocpProblem {
        n,
        m,
        p,
        l,
        q: q.to_vec(),
        p_upper,
        c,
        a,
        b,
        g,
        h,
    };
    (problem, d)
}
