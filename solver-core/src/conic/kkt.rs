//! The quasi-definite KKT system: assembly into the static pattern,
//! regularized factorization and refined solves.

use super::cones::{Cones, HessEntry};
use super::ldl;
use super::linalg::{larger, norm_inf};
use super::pattern::{KktPattern, NO_PARENT};
use crate::float::Float;

/// Borrowed storage of the KKT system.
pub(crate) struct Kkt<'p, 'w, F> {
    pub pat: &'p KktPattern<'p>,
    /// Regularized KKT values (what is factored).
    pub kval: &'w mut [F],
    /// Unregularized diagonal, by permuted position (for refinement).
    pub diag_true: &'w mut [F],
    pub lx: &'w mut [F],
    pub d: &'w mut [F],
    pub dinv: &'w mut [F],
    pub work: &'w mut [F],
    /// Right-hand side(s) in the extended permuted layout (see [`Bounds`]),
    /// `2 (n + p + m)` (two interleaved for pair solves).
    pub bperm: &'w mut [F],
    /// Solution(s), extended permuted layout, `2 (n + p + m)`.
    pub xperm: &'w mut [F],
    /// Refinement residual(s), `2 (n + p + m)`.
    pub res: &'w mut [F],
    /// Refinement candidate(s), `2 (n + p + m)`.
    pub corr: &'w mut [F],
    /// `G` value of each eliminated bound row (scaled data).
    pub bound_g: &'w mut [F],
    /// Scaling `h = w^2` of each eliminated bound row (unregularized).
    pub bound_h: &'w mut [F],
    /// `g / (h + eps)` of each eliminated bound row.
    pub bound_q: &'w mut [F],
    /// `1 / (h + eps)` of each eliminated bound row.
    pub bound_r: &'w mut [F],
    /// Unregularized diagonal of `P`, by variable.
    pub pdiag: &'w mut [F],
    /// Static regularization in force.
    pub eps: F,
}

/// Refinement settings.
#[derive(Clone, Copy)]
pub(crate) struct Refine<F> {
    pub enable: bool,
    pub reltol: F,
    pub abstol: F,
    pub max_iter: usize,
    pub stop_ratio: F,
}

impl<'p, 'w, F: Float> Kkt<'p, 'w, F> {
    fn set_diag(&mut self, natural: usize, true_value: F, reg: F) {
        if let (Some(&slot), Some(&k)) =
            (self.pat.diag_map.get(natural), self.pat.iperm.get(natural))
        {
            if let Some(v) = self.kval.get_mut(slot) {
                *v = true_value + reg;
            }
            if let Some(v) = self.diag_true.get_mut(k) {
                *v = true_value;
            }
        }
    }

    /// Writes the data blocks (`P`, `A'`, `G'`) and the constant diagonals.
    /// The static regularization is `eps_const + eps_prop * max |P_jj|`.
    pub fn assemble(
        &mut self,
        p_vals: &[F],
        a_vals: &[F],
        g_vals: &[F],
        eps_const: F,
        eps_prop: F,
    ) {
        let dims = self.pat.dims;
        for v in self.kval.iter_mut() {
            *v = F::ZERO;
        }
        for (slot, v) in self.pat.p_map.iter().zip(p_vals) {
            if let Some(k) = self.kval.get_mut(*slot) {
                *k += *v;
            }
        }
        for (slot, v) in self.pat.a_map.iter().zip(a_vals) {
            if let Some(k) = self.kval.get_mut(*slot) {
                *k = *v;
            }
        }
        for (slot, v) in self.pat.g_map.iter().zip(g_vals) {
            if let Some(k) = self.kval.get_mut(*slot) {
                *k = *v;
            }
        }
        let mut dmax = F::ZERO;
        for i in 0..dims.n {
            if let Some(v) = self.pat.diag_map.get(i).and_then(|s| self.kval.get(*s)) {
                dmax = dmax.max(v.abs());
            }
        }
        self.eps = eps_const + eps_prop * dmax;
        let eps = self.eps;
        for i in 0..dims.n {
            let v = self
                .pat
                .diag_map
                .get(i)
                .and_then(|s| self.kval.get(*s))
                .copied()
                .unwrap_or(F::ZERO);
            if let Some(d) = self.pdiag.get_mut(i) {
                *d = v;
            }
            self.set_diag(i, v, eps);
        }
        for i in dims.n..dims.natural_dim() {
            self.set_diag(i, F::ZERO, -eps);
        }
        for (g, &t) in self.bound_g.iter_mut().zip(self.pat.bound_nz) {
            *g = g_vals.get(t).copied().unwrap_or(F::ZERO);
        }
    }

    /// Folds the eliminated bound rows into the factored diagonal of their
    /// variables, `P_jj + eps + sum g^2 / (h + eps)`: the pivots a
    /// factorization of the full system would reach after eliminating the
    /// bound rows (regularized by `-eps`) first. `diag_true` keeps the full
    /// system's `P_jj`, which refinement works against.
    fn apply_bounds(&mut self) {
        let eps = self.eps;
        let pat = self.pat;
        for &j in pat.bound_col {
            let v = self.pdiag.get(j).copied().unwrap_or(F::ZERO);
            if let Some(k) = pat.diag_map.get(j).and_then(|&s| self.kval.get_mut(s)) {
                *k = v + eps;
            }
        }
        for ((((&j, &g), &h), q), r) in pat
            .bound_col
            .iter()
            .zip(self.bound_g.iter())
            .zip(self.bound_h.iter())
            .zip(self.bound_q.iter_mut())
            .zip(self.bound_r.iter_mut())
        {
            *r = F::ONE / (h + eps);
            *q = g * *r;
            if let Some(v) = pat.diag_map.get(j).and_then(|&s| self.kval.get_mut(s)) {
                *v += g * *q;
            }
        }
    }

    /// Writes `-W'W` (the Nesterov-Todd scaling of the current iterate) into
    /// the conic block.
    pub fn update_cones(&mut self, cones: &Cones<'_>, w: &[F], eta: &[F]) {
        let base = self.pat.dims.n + self.pat.dims.p;
        let eps = self.eps;
        let pat = self.pat;
        let kval = &mut *self.kval;
        let diag_true = &mut *self.diag_true;
        cones.hessian_blocks(w, eta, |entry, h| match entry {
            HessEntry::Diag(i) => {
                let natural = base + i;
                if let (Some(&slot), Some(&k)) = (pat.diag_map.get(natural), pat.iperm.get(natural))
                {
                    if let Some(v) = kval.get_mut(slot) {
                        *v = -h - eps;
                    }
                    if let Some(v) = diag_true.get_mut(k) {
                        *v = -h;
                    }
                }
            }
            HessEntry::Off(t) => {
                if let Some(v) = pat.soc_map.get(t).and_then(|s| kval.get_mut(*s)) {
                    *v = -h;
                }
            }
        });
        for (h, &row) in self.bound_h.iter_mut().zip(pat.bound_row) {
            let wi = w.get(row).copied().unwrap_or(F::ONE);
            *h = wi * wi;
        }
        self.apply_bounds();
    }

    /// Sets the conic block to `-I` (initial point).
    pub fn identity_cones(&mut self) {
        let base = self.pat.dims.n + self.pat.dims.p;
        let eps = self.eps;
        for i in 0..self.pat.dims.m {
            self.set_diag(base + i, -F::ONE, -eps);
        }
        for slot in self.pat.soc_map {
            if let Some(v) = self.kval.get_mut(*slot) {
                *v = F::ZERO;
            }
        }
        for h in self.bound_h.iter_mut() {
            *h = F::ONE;
        }
        self.apply_bounds();
    }

    /// Sets the static regularization to `eps` on every diagonal entry
    /// (`+eps` on the primal rows, `-eps` on the others), keeping the
    /// unregularized values that refinement works against.
    pub fn set_static_regularization(&mut self, eps: F) {
        let n = self.pat.dims.n;
        self.eps = eps;
        for ((w, &i), t) in self
            .pat
            .kkt_colptr
            .windows(2)
            .zip(self.pat.perm)
            .zip(self.diag_true.iter())
        {
            // the column ends with its diagonal
            if let Some(v) = w[1].checked_sub(1).and_then(|s| self.kval.get_mut(s)) {
                *v = if i < n { *t + eps } else { *t - eps };
            }
        }
        self.apply_bounds();
    }

    /// Factors; `None` on a non-finite pivot.
    pub fn factor(&mut self, dyn_eps: F, dyn_delta: F) -> Option<usize> {
        let n = self.pat.dims.n;
        let perm = self.pat.perm;
        let stats = ldl::factor(
            self.pat,
            self.kval,
            |k| perm.get(k).is_some_and(|&i| i < n),
            self.lx,
            self.d,
            self.dinv,
            self.work,
            dyn_eps,
            dyn_delta,
        )?;
        Some(stats.regularized)
    }

    /// `res = b - K_true x` in permuted ordering. Every column of the upper
    /// triangle ends with its diagonal, whose true value is in `diag_true`;
    /// column `j` only touches rows `r < j`, so `res[j]` is set from `b[j]`
    /// when column `j` is reached and later columns subtract from it.
    #[inline(never)]
    fn residual(
        pat: &KktPattern<'_>,
        kval: &[F],
        diag_true: &[F],
        x: &[F],
        b: &[F],
        res: &mut [F],
    ) {
        for (j, w) in pat.kkt_colptr.windows(2).enumerate() {
            let xj = x.get(j).copied().unwrap_or(F::ZERO);
            let off = w[1].saturating_sub(1).max(w[0]);
            let (Some(rows), Some(vals)) = (pat.kkt_rowval.get(w[0]..off), kval.get(w[0]..off))
            else {
                return;
            };
            let mut acc = diag_true.get(j).copied().unwrap_or(F::ZERO) * xj;
            for (r, v) in rows.iter().zip(vals) {
                if let Some(ri) = res.get_mut(*r) {
                    *ri -= *v * xj;
                }
                acc += *v * x.get(*r).copied().unwrap_or(F::ZERO);
            }
            if let Some(rj) = res.get_mut(j) {
                *rj = b.get(j).copied().unwrap_or(F::ZERO) - acc;
            }
        }
    }

    /// `res = b - K_true x` for two interleaved vectors (permuted ordering),
    /// in one sweep as [`Kkt::residual`].
    #[inline(never)]
    fn residual_pair(
        pat: &KktPattern<'_>,
        kval: &[F],
        diag_true: &[F],
        x: &[F],
        b: &[F],
        res: &mut [F],
    ) {
        for (j, w) in pat.kkt_colptr.windows(2).enumerate() {
            let (xa, xb) = match x.get(2 * j..2 * j + 2) {
                Some(p) => (p[0], p[1]),
                None => return,
            };
            let off = w[1].saturating_sub(1).max(w[0]);
            let (Some(rows), Some(vals)) = (pat.kkt_rowval.get(w[0]..off), kval.get(w[0]..off))
            else {
                return;
            };
            let d = diag_true.get(j).copied().unwrap_or(F::ZERO);
            let mut acc_a = d * xa;
            let mut acc_b = d * xb;
            for (r, v) in rows.iter().zip(vals) {
                let i = *r;
                if let Some(p) = res.get_mut(2 * i..2 * i + 2) {
                    p[0] -= *v * xa;
                    p[1] -= *v * xb;
                }
                if let Some(p) = x.get(2 * i..2 * i + 2) {
                    acc_a += *v * p[0];
                    acc_b += *v * p[1];
                }
            }
            if let (Some(p), Some(q)) = (res.get_mut(2 * j..2 * j + 2), b.get(2 * j..2 * j + 2)) {
                p[0] = q[0] - acc_a;
                p[1] = q[1] - acc_b;
            }
        }
    }

    /// What a solve of `width` interleaved right-hand sides works with: the
    /// eliminated bounds, the values, the factor and the four solve buffers
    /// cut to `width (n + p + m)` entries.
    fn solve_parts(&mut self, width: usize) -> Option<SolveParts<'_, F>> {
        let len = width.checked_mul(self.pat.dims.natural_dim())?;
        Some(SolveParts {
            bounds: Bounds {
                pat: self.pat,
                g: self.bound_g,
                h: self.bound_h,
                q: self.bound_q,
                r: self.bound_r,
            },
            kval: self.kval,
            diag_true: self.diag_true,
            lx: self.lx,
            dinv: self.dinv,
            bperm: self.bperm.get_mut(..len)?,
            xperm: self.xperm.get_mut(..len)?,
            res: self.res.get_mut(..len)?,
            corr: self.corr.get_mut(..len)?,
        })
    }

    /// Solves `K sol1 = rhs1` and `K sol2 = rhs2` (natural ordering) in one
    /// pass over the factor per triangular solve, each refined as in
    /// [`Kkt::solve`].
    pub fn solve_pair(
        &mut self,
        rhs1: &[F],
        rhs2: &[F],
        sol1: &mut [F],
        sol2: &mut [F],
        refine: &Refine<F>,
    ) {
        let pat = self.pat;
        let Some(SolveParts {
            bounds,
            kval,
            diag_true,
            lx,
            dinv,
            bperm,
            xperm,
            res,
            corr,
        }) = self.solve_parts(2)
        else {
            return;
        };
        bounds.gather::<2>(rhs1, bperm, xperm, 0);
        bounds.gather::<2>(rhs2, bperm, xperm, 1);
        let inverse = |v: &mut [F]| {
            bounds.fold::<2>(v);
            ldl::solve_pair_in_place(pat, lx, dinv, v);
            bounds.recover::<2>(v);
        };
        let residual = |x: &[F], res: &mut [F]| {
            Self::residual_pair(pat, kval, diag_true, x, bperm, res);
            bounds.residual::<2>(x, bperm, res);
        };
        inverse(xperm);
        // the accepted solutions and the candidates trade buffers when both
        // candidates are taken
        let mut xcur = xperm;
        let mut xcand = corr;
        if refine.enable {
            let norms = |v: &[F]| {
                let mut n = [F::ZERO; 2];
                for p in v.chunks_exact(2) {
                    n[0] = larger(n[0], p[0].abs());
                    n[1] = larger(n[1], p[1].abs());
                }
                n
            };
            let nb = norms(bperm);
            let tol = [
                refine.abstol + refine.reltol * nb[0],
                refine.abstol + refine.reltol * nb[1],
            ];
            residual(xcur, res);
            let mut ne = norms(res);
            let mut active = [ne[0] > tol[0], ne[1] > tol[1]];
            for _ in 0..refine.max_iter {
                if !active[0] && !active[1] {
                    break;
                }
                // corrections in place of the residuals, candidates x + dx
                inverse(res);
                for ((c, x), d) in xcand.iter_mut().zip(xcur.iter()).zip(res.iter()) {
                    *c = *x + *d;
                }
                residual(xcand, res);
                let new = norms(res);
                let mut accept = [false; 2];
                for col in 0..2 {
                    if !active[col] {
                        continue;
                    }
                    let ratio = ne[col] / new[col];
                    accept[col] = if ratio >= refine.stop_ratio {
                        true
                    } else {
                        active[col] = false;
                        ratio > F::ONE
                    };
                    if accept[col] {
                        ne[col] = new[col];
                        if !(ne[col] > tol[col]) {
                            active[col] = false;
                        }
                    }
                }
                if accept[0] && accept[1] {
                    core::mem::swap(&mut xcur, &mut xcand);
                } else {
                    for col in (0..2).filter(|&c| accept[c]) {
                        for (x, c) in xcur.chunks_exact_mut(2).zip(xcand.chunks_exact(2)) {
                            x[col] = c[col];
                        }
                    }
                }
            }
        }
        bounds.scatter::<2>(xcur, sol1, 0);
        bounds.scatter::<2>(xcur, sol2, 1);
    }

    /// Solves `K sol = rhs` (natural ordering) with iterative refinement
    /// against the unregularized matrix (the full system, eliminated bound
    /// rows included).
    pub fn solve(&mut self, rhs: &[F], sol: &mut [F], refine: &Refine<F>) {
        let pat = self.pat;
        let Some(SolveParts {
            bounds,
            kval,
            diag_true,
            lx,
            dinv,
            bperm,
            xperm,
            res,
            corr,
        }) = self.solve_parts(1)
        else {
            return;
        };
        bounds.gather::<1>(rhs, bperm, xperm, 0);
        let inverse = |v: &mut [F]| {
            bounds.fold::<1>(v);
            ldl::solve_in_place(pat, lx, dinv, v);
            bounds.recover::<1>(v);
        };
        let residual = |x: &[F], res: &mut [F]| {
            Self::residual(pat, kval, diag_true, x, bperm, res);
            bounds.residual::<1>(x, bperm, res);
        };
        inverse(xperm);
        // the accepted solution and the candidate trade buffers, no copies
        let mut xcur = xperm;
        let mut xcand = corr;
        if refine.enable {
            let normb = norm_inf(bperm);
            let tol = refine.abstol + refine.reltol * normb;
            residual(xcur, res);
            let mut norme = norm_inf(res);
            for _ in 0..refine.max_iter {
                if !(norme > tol) {
                    break;
                }
                let last = norme;
                // correction in place of the residual, candidate x + dx
                inverse(res);
                for ((c, x), d) in xcand.iter_mut().zip(xcur.iter()).zip(res.iter()) {
                    *c = *x + *d;
                }
                residual(xcand, res);
                norme = norm_inf(res);
                let ratio = last / norme;
                if !(ratio >= refine.stop_ratio) {
                    if ratio > F::ONE {
                        core::mem::swap(&mut xcur, &mut xcand);
                    }
                    break;
                }
                core::mem::swap(&mut xcur, &mut xcand);
            }
        }
        bounds.scatter::<1>(xcur, sol, 0);
    }
}

/// The borrowed parts of one solve ([`Kkt::solve_parts`]).
struct SolveParts<'a, F> {
    bounds: Bounds<'a, F>,
    kval: &'a [F],
    diag_true: &'a [F],
    lx: &'a [F],
    dinv: &'a [F],
    bperm: &'a mut [F],
    xperm: &'a mut [F],
    res: &'a mut [F],
    corr: &'a mut [F],
}

/// The eliminated bound rows of a factored system, for solves over the
/// *extended* permuted layout: the `nk` factored positions, then one entry
/// per eliminated row, each `S` wide (1, or 2 for interleaved pairs).
///
/// The bound row `i` on variable `j` (entry `g`, scaling `h = w_i^2`)
/// contributes `g z_i` to row `j` and reads `g x_j - h z_i`.
struct Bounds<'a, F> {
    pat: &'a KktPattern<'a>,
    g: &'a [F],
    h: &'a [F],
    /// `g / (h + eps)` per row.
    q: &'a [F],
    /// `1 / (h + eps)` per row.
    r: &'a [F],
}

/// The `S` entries of position `k` (zeros when `k` is out of range, as for
/// the variable of an empty row).
#[inline(always)]
fn load<F: Float, const S: usize>(v: &[F], k: usize) -> [F; S] {
    let mut out = [F::ZERO; S];
    if let Some(x) = v.get(S.wrapping_mul(k)..).and_then(|t| t.get(..S)) {
        for (o, x) in out.iter_mut().zip(x) {
            *o = *x;
        }
    }
    out
}

/// The `S` entries of position `k`, if in range.
#[inline(always)]
fn entries<F, const S: usize>(v: &mut [F], k: usize) -> Option<&mut [F]> {
    v.get_mut(S.wrapping_mul(k)..).and_then(|t| t.get_mut(..S))
}

impl<F: Float> Bounds<'_, F> {
    /// The factored position of each bound row's variable (`NO_PARENT` or
    /// out of range for an empty row).
    fn positions(&self) -> impl Iterator<Item = usize> + '_ {
        self.pat
            .bound_col
            .iter()
            .map(|&j| self.pat.iperm.get(j).copied().unwrap_or(NO_PARENT))
    }

    /// Splits an extended vector into its factored part and its bound rows.
    fn split<'v, const S: usize>(&self, v: &'v mut [F]) -> Option<(&'v mut [F], &'v mut [F])> {
        v.split_at_mut_checked(S * self.pat.dims.kkt_dim())
    }

    /// Column `col` of `b` and of `x` set to `rhs` in the extended layout.
    fn gather<const S: usize>(&self, rhs: &[F], b: &mut [F], x: &mut [F], col: usize) {
        let base = self.pat.dims.n + self.pat.dims.p;
        let (Some((bk, be)), Some((xk, xe))) = (self.split::<S>(b), self.split::<S>(x)) else {
            return;
        };
        for ((b, x), &i) in bk
            .chunks_exact_mut(S)
            .zip(xk.chunks_exact_mut(S))
            .zip(self.pat.perm)
        {
            if let (Some(b), Some(x)) = (b.get_mut(col), x.get_mut(col)) {
                *b = rhs.get(i).copied().unwrap_or(F::ZERO);
                *x = *b;
            }
        }
        for ((b, x), &row) in be
            .chunks_exact_mut(S)
            .zip(xe.chunks_exact_mut(S))
            .zip(self.pat.bound_row)
        {
            if let (Some(b), Some(x)) = (b.get_mut(col), x.get_mut(col)) {
                *b = rhs.get(base + row).copied().unwrap_or(F::ZERO);
                *x = *b;
            }
        }
    }

    /// `sol` (natural ordering) set to column `col` of `v`.
    fn scatter<const S: usize>(&self, v: &[F], sol: &mut [F], col: usize) {
        let base = self.pat.dims.n + self.pat.dims.p;
        let Some((kept, ext)) = v.split_at_checked(S * self.pat.dims.kkt_dim()) else {
            return;
        };
        for (x, &i) in kept.chunks_exact(S).zip(self.pat.perm) {
            if let (Some(s), Some(x)) = (sol.get_mut(i), x.get(col)) {
                *s = *x;
            }
        }
        for (x, &row) in ext.chunks_exact(S).zip(self.pat.bound_row) {
            if let (Some(s), Some(x)) = (sol.get_mut(base + row), x.get(col)) {
                *s = *x;
            }
        }
    }

    /// Folds the bound rows' right-hand sides into their variables:
    /// `v_j += g v_i / (h + eps)`.
    fn fold<const S: usize>(&self, v: &mut [F]) {
        let Some((kept, ext)) = self.split::<S>(v) else {
            return;
        };
        for ((e, k), &q) in ext.chunks_exact(S).zip(self.positions()).zip(self.q) {
            if let Some(x) = entries::<F, S>(kept, k) {
                for (x, e) in x.iter_mut().zip(e) {
                    *x += q * *e;
                }
            }
        }
    }

    /// Recovers the bound rows' multipliers after the reduced solve:
    /// `v_i = (g v_j - v_i) / (h + eps)`.
    fn recover<const S: usize>(&self, v: &mut [F]) {
        let Some((kept, ext)) = self.split::<S>(v) else {
            return;
        };
        for (((e, k), &q), &r) in ext
            .chunks_exact_mut(S)
            .zip(self.positions())
            .zip(self.q)
            .zip(self.r)
        {
            let x = load::<F, S>(kept, k);
            for (e, x) in e.iter_mut().zip(x) {
                *e = q * x - r * *e;
            }
        }
    }

    /// Completes `res = b - K x` over the kept rows with the bound rows'
    /// terms: `res_j -= g z_i` and `res_i = b_i - (g x_j - h z_i)`.
    fn residual<const S: usize>(&self, x: &[F], b: &[F], res: &mut [F]) {
        let nk = self.pat.dims.kkt_dim();
        let (Some((xk, xe)), Some((_, be)), Some((rk, re))) = (
            x.split_at_checked(S * nk),
            b.split_at_checked(S * nk),
            res.split_at_mut_checked(S * nk),
        ) else {
            return;
        };
        for (((((z, b), r), k), &g), &h) in xe
            .chunks_exact(S)
            .zip(be.chunks_exact(S))
            .zip(re.chunks_exact_mut(S))
            .zip(self.positions())
            .zip(self.g)
            .zip(self.h)
        {
            let xj = load::<F, S>(xk, k);
            for ((r, b), (z, xj)) in r.iter_mut().zip(b).zip(z.iter().zip(xj)) {
                *r = *b - (g * xj - h * *z);
            }
            if let Some(rj) = entries::<F, S>(rk, k) {
                for (rj, z) in rj.iter_mut().zip(z) {
                    *rj -= g * *z;
                }
            }
        }
    }
}
