//! Optimality and certificate checks of a conic solution against the
//! problem data, independent of the solver that produced it.
//!
//! Every residual is measured on the original (unscaled) data in the
//! infinity norm and compared with a tolerance relative to the data and the
//! iterate, so one tolerance serves instances of any scale.

use codegen::socp::{Csc, SocpProblem};

/// `y += M x`.
pub fn mul_add(m: &Csc, x: &[f64], y: &mut [f64]) {
    for (j, xj) in x.iter().enumerate().take(m.ncols) {
        for k in m.colptr[j]..m.colptr[j + 1] {
            y[m.rowval[k]] += m.nzval[k] * xj;
        }
    }
}

/// `y += M' x`.
pub fn mul_t_add(m: &Csc, x: &[f64], y: &mut [f64]) {
    for (j, yj) in y.iter_mut().enumerate().take(m.ncols) {
        for k in m.colptr[j]..m.colptr[j + 1] {
            *yj += m.nzval[k] * x[m.rowval[k]];
        }
    }
}

/// `value <= bound`, false when either is NaN (so a NaN residual fails).
pub fn within(value: f64, bound: f64) -> bool {
    value <= bound
}

/// `P x` from the upper triangle of `P` (zero for an LP).
pub fn p_mul(problem: &SocpProblem, x: &[f64]) -> Vec<f64> {
    let mut out = vec![0.0; problem.n];
    if let Some(p) = &problem.p_upper {
        for j in 0..p.ncols {
            for k in p.colptr[j]..p.colptr[j + 1] {
                let i = p.rowval[k];
                out[i] += p.nzval[k] * x[j];
                if i != j {
                    out[j] += p.nzval[k] * x[i];
                }
            }
        }
    }
    out
}

/// Largest absolute entry (0 for an empty slice).
pub fn norm_inf(v: &[f64]) -> f64 {
    v.iter().fold(0.0, |a, &b| a.max(b.abs()))
}

/// Dot product.
pub fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

fn matrix_norm(m: &Csc) -> f64 {
    norm_inf(&m.nzval)
}

/// How far `v` is outside the cone `R_+^l x Q^{q_1} x ...` (0 inside):
/// the largest of `-v_i` over the orthant and `||v_1..|| - v_0` over each
/// second-order cone.
pub fn cone_violation(problem: &SocpProblem, v: &[f64]) -> f64 {
    let mut worst: f64 = 0.0;
    for &vi in &v[..problem.l.min(v.len())] {
        worst = worst.max(-vi);
    }
    let mut start = problem.l;
    for &q in &problem.q {
        let block = &v[start..start + q];
        let tail: f64 = block[1..].iter().map(|x| x * x).sum::<f64>().sqrt();
        worst = worst.max(tail - block[0]);
        start += q;
    }
    worst
}

/// The objective `1/2 x'Px + c'x`.
pub fn objective(problem: &SocpProblem, x: &[f64]) -> f64 {
    0.5 * dot(x, &p_mul(problem, x)) + dot(&problem.c, x)
}

/// Residuals of a primal-dual point `(x, y, z, s)`.
#[derive(Clone, Debug)]
pub struct Residuals {
    /// `||Ax - b||`.
    pub equality: f64,
    /// `||Gx + s - h||`.
    pub conic: f64,
    /// `||Px + c + A'y + G'z||`.
    pub dual: f64,
    /// Distance of `s` outside `K`.
    pub s_cone: f64,
    /// Distance of `z` outside `K* = K`.
    pub z_cone: f64,
    /// `|s'z|`.
    pub complementarity: f64,
    /// Primal objective.
    pub objective: f64,
    /// Scale of the primal residuals: `1 + max(||b||, ||h||, ||A|| ||x||, ||G|| ||x||, ||s||)`.
    pub primal_scale: f64,
    /// Scale of the dual residual: `1 + max(||c||, ||P|| ||x||, ||A|| ||y||, ||G|| ||z||)`.
    pub dual_scale: f64,
}

impl Residuals {
    /// Evaluates every residual of `(x, y, z, s)` on `problem`.
    pub fn of(problem: &SocpProblem, x: &[f64], y: &[f64], z: &[f64], s: &[f64]) -> Self {
        let mut ax = vec![0.0; problem.p];
        mul_add(&problem.a, x, &mut ax);
        for (r, b) in ax.iter_mut().zip(&problem.b) {
            *r -= b;
        }
        let mut gx = vec![0.0; problem.m];
        mul_add(&problem.g, x, &mut gx);
        for ((r, si), h) in gx.iter_mut().zip(s).zip(&problem.h) {
            *r += si - h;
        }
        let px = p_mul(problem, x);
        let mut dual: Vec<f64> = px.iter().zip(&problem.c).map(|(a, b)| a + b).collect();
        mul_t_add(&problem.a, y, &mut dual);
        mul_t_add(&problem.g, z, &mut dual);
        let p_norm = problem.p_upper.as_ref().map_or(0.0, matrix_norm);
        let (a_norm, g_norm) = (matrix_norm(&problem.a), matrix_norm(&problem.g));
        let xn = norm_inf(x);
        let primal_scale = 1.0
            + [
                norm_inf(&problem.b),
                norm_inf(&problem.h),
                a_norm * xn,
                g_norm * xn,
                norm_inf(s),
            ]
            .into_iter()
            .fold(0.0, f64::max);
        let dual_scale = 1.0
            + [
                norm_inf(&problem.c),
                p_norm * xn,
                a_norm * norm_inf(y),
                g_norm * norm_inf(z),
            ]
            .into_iter()
            .fold(0.0, f64::max);
        Residuals {
            equality: norm_inf(&ax),
            conic: norm_inf(&gx),
            dual: norm_inf(&dual),
            s_cone: cone_violation(problem, s),
            z_cone: cone_violation(problem, z),
            complementarity: dot(s, z).abs(),
            objective: 0.5 * dot(x, &px) + dot(&problem.c, x),
            primal_scale,
            dual_scale,
        }
    }

    /// Checks every residual against `tol` relative to its scale (the
    /// complementarity relative to `1 + |objective|`); the error lists the
    /// failures.
    ///
    /// # Errors
    /// A description of each residual above its bound.
    pub fn check(&self, tol: f64) -> Result<(), String> {
        let mut failures = Vec::new();
        let mut test = |name: &str, value: f64, scale: f64| {
            if !within(value, tol * scale) {
                failures.push(format!("{name} = {value:.3e} > {tol:.1e} * {scale:.3e}"));
            }
        };
        test("||Ax - b||", self.equality, self.primal_scale);
        test("||Gx + s - h||", self.conic, self.primal_scale);
        test("dist(s, K)", self.s_cone, self.primal_scale);
        test("||Px + c + A'y + G'z||", self.dual, self.dual_scale);
        test("dist(z, K*)", self.z_cone, self.dual_scale);
        test("|s'z|", self.complementarity, 1.0 + self.objective.abs());
        if failures.is_empty() {
            Ok(())
        } else {
            Err(failures.join("; "))
        }
    }
}

/// Relative objective gap `|ours - theirs| / max(1, |theirs|)`.
pub fn relative_gap(ours: f64, theirs: f64) -> f64 {
    (ours - theirs).abs() / theirs.abs().max(1.0)
}

/// Checks a certificate of primal infeasibility `(y, z)`:
/// `||A'y + G'z|| <= tol ||(y, z)||`, `z in K*`, `b'y + h'z < 0`, after
/// normalizing so that `b'y + h'z = -1`.
///
/// # Errors
/// What fails.
pub fn check_primal_infeasibility(
    problem: &SocpProblem,
    y: &[f64],
    z: &[f64],
    tol: f64,
) -> Result<(), String> {
    let value = dot(&problem.b, y) + dot(&problem.h, z);
    if !within(value, -f64::MIN_POSITIVE) {
        return Err(format!("b'y + h'z = {value:.3e} is not negative"));
    }
    let scale = -1.0 / value;
    let y: Vec<f64> = y.iter().map(|v| v * scale).collect();
    let z: Vec<f64> = z.iter().map(|v| v * scale).collect();
    let mut r = vec![0.0; problem.n];
    mul_t_add(&problem.a, &y, &mut r);
    mul_t_add(&problem.g, &z, &mut r);
    let size = 1.0 + norm_inf(&y).max(norm_inf(&z));
    let mut failures = Vec::new();
    if !within(norm_inf(&r), tol * size) {
        failures.push(format!("||A'y + G'z|| = {:.3e}", norm_inf(&r)));
    }
    let viol = cone_violation(problem, &z);
    if !within(viol, tol * size) {
        failures.push(format!("dist(z, K*) = {viol:.3e}"));
    }
    if failures.is_empty() {
        Ok(())
    } else {
        Err(failures.join("; "))
    }
}

/// Checks a certificate of dual infeasibility (unboundedness) `x`:
/// `Px = 0`, `Ax = 0`, `-Gx in K`, `c'x < 0`, after normalizing so that
/// `c'x = -1`.
///
/// # Errors
/// What fails.
pub fn check_dual_infeasibility(problem: &SocpProblem, x: &[f64], tol: f64) -> Result<(), String> {
    let value = dot(&problem.c, x);
    if !within(value, -f64::MIN_POSITIVE) {
        return Err(format!("c'x = {value:.3e} is not negative"));
    }
    let x: Vec<f64> = x.iter().map(|v| v / -value).collect();
    let size = 1.0 + norm_inf(&x);
    let px = p_mul(problem, &x);
    let mut ax = vec![0.0; problem.p];
    mul_add(&problem.a, &x, &mut ax);
    let mut minus_gx = vec![0.0; problem.m];
    mul_add(&problem.g, &x, &mut minus_gx);
    for v in &mut minus_gx {
        *v = -*v;
    }
    let mut failures = Vec::new();
    for (name, v) in [
        ("||Px||", norm_inf(&px)),
        ("||Ax||", norm_inf(&ax)),
        ("dist(-Gx, K)", cone_violation(problem, &minus_gx)),
    ] {
        if !within(v, tol * size) {
            failures.push(format!("{name} = {v:.3e}"));
        }
    }
    if failures.is_empty() {
        Ok(())
    } else {
        Err(failures.join("; "))
    }
}
