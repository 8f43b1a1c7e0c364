//! The quasi-definite KKT system: assembly into the static pattern,
//! regularized factorization and refined solves.

use super::cones::{Cones, HessEntry};
use super::ldl;
use super::linalg::norm_inf;
use super::pattern::KktPattern;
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
    pub bperm: &'w mut [F],
    pub xperm: &'w mut [F],
    pub res: &'w mut [F],
    pub corr: &'w mut [F],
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
            self.set_diag(i, v, eps);
        }
        for i in dims.n..dims.kkt_dim() {
            self.set_diag(i, F::ZERO, -eps);
        }
    }

    /// Writes `-W'W` into the conic block (`scale` multiplies it; 1 in the
    /// iterations, used with an identity scaling for the initial point).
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
    }

    /// Sets the conic block to `-I` (initial point).
    pub fn identity_cones(&mut self, cones: &Cones<'_>) {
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
        let _ = cones;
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

    /// `res = b - K_true x` in permuted ordering.
    fn residual(
        pat: &KktPattern<'_>,
        kval: &[F],
        diag_true: &[F],
        x: &[F],
        b: &[F],
        res: &mut [F],
    ) {
        for (r, bi) in res.iter_mut().zip(b) {
            *r = *bi;
        }
        for (j, w) in pat.kkt_colptr.windows(2).enumerate() {
            let xj = x.get(j).copied().unwrap_or(F::ZERO);
            let (Some(rows), Some(vals)) = (pat.kkt_rowval.get(w[0]..w[1]), kval.get(w[0]..w[1]))
            else {
                return;
            };
            let mut acc = F::ZERO;
            for (r, v) in rows.iter().zip(vals) {
                let i = *r;
                if i == j {
                    acc += diag_true.get(j).copied().unwrap_or(F::ZERO) * xj;
                } else {
                    if let Some(ri) = res.get_mut(i) {
                        *ri -= *v * xj;
                    }
                    acc += *v * x.get(i).copied().unwrap_or(F::ZERO);
                }
            }
            if let Some(rj) = res.get_mut(j) {
                *rj -= acc;
            }
        }
    }

    /// Solves `K sol = rhs` (natural ordering) with iterative refinement
    /// against the unregularized matrix.
    pub fn solve(&mut self, rhs: &[F], sol: &mut [F], refine: &Refine<F>) {
        let pat = self.pat;
        for (b, &i) in self.bperm.iter_mut().zip(pat.perm) {
            *b = rhs.get(i).copied().unwrap_or(F::ZERO);
        }
        for (x, b) in self.xperm.iter_mut().zip(self.bperm.iter()) {
            *x = *b;
        }
        ldl::solve_in_place(pat, self.lx, self.dinv, self.xperm);
        if refine.enable {
            let normb = norm_inf(self.bperm);
            Self::residual(
                pat,
                self.kval,
                self.diag_true,
                self.xperm,
                self.bperm,
                self.res,
            );
            let mut norme = norm_inf(self.res);
            for _ in 0..refine.max_iter {
                if !(norme > refine.abstol + refine.reltol * normb) {
                    break;
                }
                let last = norme;
                for (c, r) in self.corr.iter_mut().zip(self.res.iter()) {
                    *c = *r;
                }
                ldl::solve_in_place(pat, self.lx, self.dinv, self.corr);
                // candidate x + dx, residual into res
                for (c, x) in self.corr.iter_mut().zip(self.xperm.iter()) {
                    *c += *x;
                }
                Self::residual(
                    pat,
                    self.kval,
                    self.diag_true,
                    self.corr,
                    self.bperm,
                    self.res,
                );
                norme = norm_inf(self.res);
                let ratio = last / norme;
                if !(ratio >= refine.stop_ratio) {
                    if ratio > F::ONE {
                        for (x, c) in self.xperm.iter_mut().zip(self.corr.iter()) {
                            *x = *c;
                        }
                    }
                    break;
                }
                for (x, c) in self.xperm.iter_mut().zip(self.corr.iter()) {
                    *x = *c;
                }
            }
        }
        for (x, &i) in self.xperm.iter().zip(pat.perm) {
            if let Some(s) = sol.get_mut(i) {
                *s = *x;
            }
        }
    }
}
