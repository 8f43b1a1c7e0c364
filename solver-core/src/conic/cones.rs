//! Cone operations for `K = R_+^l x Q^{q_1} x ... x Q^{q_k}`.
//!
//! Vectors here are the `m` conic rows only (equality rows belong to the
//! zero cone and are handled by the caller). For the orthant the
//! Nesterov-Todd scaling is `W = diag(w)`, `w = sqrt(s / z)`; for a
//! second-order cone it is `W = eta [[a, b'], [b, I + b b' / (1 + a)]]`
//! with the scaling point `w_bar = (a, b)`, `a^2 - ||b||^2 = 1`. In both
//! cases `lambda = W z = W^{-1} s` and `W'W = W^2` is the block placed in
//! the KKT matrix.

use crate::float::Float;

/// An entry of the `W'W` block.
#[derive(Clone, Copy, Debug)]
pub(crate) enum HessEntry {
    /// Diagonal entry of a conic row.
    Diag(usize),
    /// The `t`-th strictly upper entry of the cone blocks.
    Off(usize),
}

/// The cone layout of the conic rows.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Cones<'a> {
    /// Orthant rows.
    pub l: usize,
    /// Second-order cone sizes.
    pub soc: &'a [usize],
}

impl<'a> Cones<'a> {
    /// Barrier degree: one per orthant row and one per second-order cone.
    pub fn degree(&self) -> usize {
        self.l + self.soc.len()
    }

    /// Calls `f(cone_index, offset, size)` for every second-order cone.
    #[inline]
    fn for_each_soc(&self, mut f: impl FnMut(usize, usize, usize)) {
        let mut off = self.l;
        for (k, &q) in self.soc.iter().enumerate() {
            f(k, off, q);
            off += q;
        }
    }

    /// Calls `f(cone_index, a_block, b_block, out_block)` for every
    /// second-order cone.
    #[inline]
    fn for_each_soc_blocks<F: Float>(
        &self,
        a: &[F],
        b: &[F],
        out: &mut [F],
        mut f: impl FnMut(usize, &[F], &[F], &mut [F]),
    ) {
        self.for_each_soc(|k, off, q| {
            if let (Some(ab), Some(bb), Some(ob)) = (
                a.get(off..off + q),
                b.get(off..off + q),
                out.get_mut(off..off + q),
            ) {
                f(k, ab, bb, ob);
            }
        });
    }

    /// Adds `a e` (the cone's identity element) to `v`.
    pub fn add_identity<F: Float>(&self, v: &mut [F], a: F) {
        for vi in v.iter_mut().take(self.l) {
            *vi += a;
        }
        self.for_each_soc(|_, off, _| {
            if let Some(v0) = v.get_mut(off) {
                *v0 += a;
            }
        });
    }

    /// Smallest margin (eigenvalue) over all cones and the sum of the
    /// positive margins.
    fn margins<F: Float>(&self, v: &[F]) -> (F, F) {
        let mut min = F::MAX;
        let mut pos = F::ZERO;
        for x in v.iter().take(self.l) {
            min = min.min(*x);
            pos += x.max(F::ZERO);
        }
        self.for_each_soc(|_, off, q| {
            if let Some((t, rest)) = v.get(off..off + q).and_then(|b| b.split_first()) {
                let a = *t - norm(rest);
                min = min.min(a);
                pos += a.max(F::ZERO);
            }
        });
        (min, pos)
    }

    /// Moves `v` into the interior by a common shift along `e`, so that the
    /// smallest margin becomes at least `max(1, 0.1 * mean positive margin)`.
    pub fn shift_to_cone<F: Float>(&self, v: &mut [F]) {
        if self.degree() == 0 {
            return;
        }
        let (min, pos) = self.margins(v);
        let target = F::ONE.max(F::from_f64(0.1) * pos / F::from_usize(self.degree()));
        if min <= F::ZERO {
            // two stages, so that a large negative margin does not cancel exactly
            self.add_identity(v, -min);
            self.add_identity(v, target);
        } else if min < target {
            self.add_identity(v, target - min);
        }
    }

    /// Computes the Nesterov-Todd scaling at `(s, z)` into `w` (orthant `w_i`,
    /// cone scaling points), `eta` (per cone) and `lambda = W z`.
    /// Returns `false` when `s` or `z` is not strictly interior.
    pub fn update_scaling<F: Float>(
        &self,
        s: &[F],
        z: &[F],
        w: &mut [F],
        eta: &mut [F],
        lambda: &mut [F],
    ) -> bool {
        let mut ok = true;
        for (((si, zi), wi), li) in s
            .iter()
            .zip(z)
            .zip(w.iter_mut())
            .zip(lambda.iter_mut())
            .take(self.l)
        {
            if !(*si > F::ZERO && *zi > F::ZERO) {
                ok = false;
                *wi = F::ONE;
                *li = F::ONE;
                continue;
            }
            *wi = (*si / *zi).sqrt();
            *li = (*si * *zi).sqrt();
        }
        self.for_each_soc(|k, off, q| {
            let (Some(sb), Some(zb), Some(wb), Some(lb), Some(e)) = (
                s.get(off..off + q),
                z.get(off..off + q),
                w.get_mut(off..off + q),
                lambda.get_mut(off..off + q),
                eta.get_mut(k),
            ) else {
                ok = false;
                return;
            };
            let s_res = soc_residual(sb);
            let z_res = soc_residual(zb);
            if !(s_res > F::ZERO && z_res > F::ZERO) {
                ok = false;
                return;
            }
            let s_scale = s_res.sqrt();
            let z_scale = z_res.sqrt();
            *e = (s_scale / z_scale).sqrt();
            // s_bar' z_bar
            let mut sz = F::ZERO;
            for (a, b) in sb.iter().zip(zb) {
                sz += *a * *b;
            }
            sz /= s_scale * z_scale;
            let gamma = ((F::ONE + sz) * F::from_f64(0.5)).max(F::ZERO).sqrt();
            let inv = F::ONE / (gamma + gamma);
            let mut first = true;
            for ((wi, a), b) in wb.iter_mut().zip(sb).zip(zb) {
                let sbar = *a / s_scale;
                let zbar = *b / z_scale;
                *wi = if first {
                    (sbar + zbar) * inv
                } else {
                    (sbar - zbar) * inv
                };
                first = false;
            }
            // renormalize the scaling point onto the hyperboloid a^2 - ||b||^2 = 1
            if let Some((w0, w1)) = wb.split_first_mut() {
                let nb = norm(w1);
                *w0 = (F::ONE + nb * nb).sqrt();
            }
            mul_w_soc(wb, *e, zb, lb);
        });
        ok
    }

    /// `out = W v` (`inverse = false`) or `out = W^{-1} v`.
    pub fn mul_w<F: Float>(&self, w: &[F], eta: &[F], v: &[F], out: &mut [F], inverse: bool) {
        for ((o, wi), vi) in out.iter_mut().zip(w).zip(v).take(self.l) {
            *o = if inverse { *vi / *wi } else { *vi * *wi };
        }
        self.for_each_soc_blocks(w, v, out, |k, wb, vb, ob| {
            let e = eta.get(k).copied().unwrap_or(F::ONE);
            if inverse {
                mul_winv_soc(wb, e, vb, ob);
            } else {
                mul_w_soc(wb, e, vb, ob);
            }
        });
    }

    /// Jordan product `out = u o v`.
    pub fn circ<F: Float>(&self, u: &[F], v: &[F], out: &mut [F]) {
        for ((o, a), b) in out.iter_mut().zip(u).zip(v).take(self.l) {
            *o = *a * *b;
        }
        self.for_each_soc_blocks(u, v, out, |_, ub, vb, ob| {
            let mut d = F::ZERO;
            for (a, b) in ub.iter().zip(vb) {
                d += *a * *b;
            }
            let u0 = ub.first().copied().unwrap_or(F::ZERO);
            let v0 = vb.first().copied().unwrap_or(F::ZERO);
            for (i, ((o, a), b)) in ob.iter_mut().zip(ub).zip(vb).enumerate() {
                *o = if i == 0 { d } else { u0 * *b + v0 * *a };
            }
        });
    }

    /// Inverse Jordan product: `out` with `lambda o out = v`.
    pub fn inv_circ<F: Float>(&self, lambda: &[F], v: &[F], out: &mut [F]) {
        for ((o, a), b) in out.iter_mut().zip(lambda).zip(v).take(self.l) {
            *o = *b / *a;
        }
        self.for_each_soc_blocks(lambda, v, out, |_, lb, vb, ob| {
            let l0 = lb.first().copied().unwrap_or(F::ONE);
            let v0 = vb.first().copied().unwrap_or(F::ZERO);
            let mut l1v1 = F::ZERO;
            for (a, b) in lb.iter().zip(vb).skip(1) {
                l1v1 += *a * *b;
            }
            let x0 = (l0 * v0 - l1v1) / soc_residual(lb);
            for (i, ((o, a), b)) in ob.iter_mut().zip(lb).zip(vb).enumerate() {
                *o = if i == 0 { x0 } else { (*b - x0 * *a) / l0 };
            }
        });
    }

    /// Largest `alpha <= alpha_max` with `x + alpha dx` in the cone.
    pub fn step_length<F: Float>(&self, x: &[F], dx: &[F], alpha_max: F) -> F {
        let mut alpha = alpha_max;
        for (xi, di) in x.iter().zip(dx).take(self.l) {
            if *di < F::ZERO {
                // `alpha.min(r)` up to ties (`r` on a NaN, as there), as
                // one compare and select
                let r = -*xi / *di;
                alpha = if alpha < r { alpha } else { r };
            }
        }
        self.for_each_soc(|_, off, q| {
            if let (Some(xb), Some(db)) = (x.get(off..off + q), dx.get(off..off + q)) {
                alpha = alpha.min(soc_step_length(xb, db, alpha_max));
            }
        });
        alpha.max(F::ZERO)
    }

    /// True when `x + alpha d` is strictly inside the cone as computed in
    /// floating point (the scaling update needs strictly interior points).
    pub fn interior_after<F: Float>(&self, x: &[F], d: &[F], alpha: F) -> bool {
        let mut ok = x
            .iter()
            .zip(d)
            .take(self.l)
            .all(|(xi, di)| *xi + alpha * *di > F::ZERO);
        self.for_each_soc(|_, off, q| {
            let (Some(xb), Some(db)) = (x.get(off..off + q), d.get(off..off + q)) else {
                ok = false;
                return;
            };
            let first = xb.first().copied().unwrap_or(F::ZERO)
                + alpha * db.first().copied().unwrap_or(F::ZERO);
            let mut rest = F::ZERO;
            for (xi, di) in xb.iter().zip(db).skip(1) {
                let v = *xi + alpha * *di;
                rest += v * v;
            }
            let rest = rest.sqrt();
            ok &= first > F::ZERO && (first - rest) * (first + rest) > F::ZERO;
        });
        ok
    }

    /// Writes the blocks of `W'W` through `sink`: orthant row `i` gives
    /// `(Diag(i), w_i^2)`; a cone gives `(Diag(row), value)` for its diagonal
    /// and `(Off(t), value)` for its `t`-th strictly upper entry overall
    /// (cone by cone, column by column).
    pub fn hessian_blocks<F: Float>(&self, w: &[F], eta: &[F], mut sink: impl FnMut(HessEntry, F)) {
        for (i, wi) in w.iter().enumerate().take(self.l) {
            sink(HessEntry::Diag(i), *wi * *wi);
        }
        let mut t = 0usize;
        self.for_each_soc(|k, o, q| {
            let Some(wb) = w.get(o..o + q) else {
                return;
            };
            let e = eta.get(k).copied().unwrap_or(F::ONE);
            let e2 = e * e;
            let two = F::ONE + F::ONE;
            // eta^2 (2 w w' - J)
            for (j, wj) in wb.iter().enumerate() {
                for wi in wb.iter().take(j) {
                    sink(HessEntry::Off(t), e2 * two * *wi * *wj);
                    t += 1;
                }
                let jj = if j == 0 { -F::ONE } else { F::ONE };
                sink(HessEntry::Diag(o + j), e2 * (two * *wj * *wj + jj));
            }
        });
    }
}

#[inline]
fn norm<F: Float>(v: &[F]) -> F {
    let mut acc = F::ZERO;
    for x in v {
        acc += *x * *x;
    }
    acc.sqrt()
}

/// `x0^2 - ||x1||^2`, computed as `(x0 - ||x1||)(x0 + ||x1||)`.
#[inline]
fn soc_residual<F: Float>(x: &[F]) -> F {
    let Some((x0, x1)) = x.split_first() else {
        return F::ZERO;
    };
    let n1 = norm(x1);
    (*x0 - n1) * (*x0 + n1)
}

/// `out = W v` for one cone.
#[inline]
fn mul_w_soc<F: Float>(w: &[F], eta: F, v: &[F], out: &mut [F]) {
    let (a, v0) = (
        w.first().copied().unwrap_or(F::ONE),
        v.first().copied().unwrap_or(F::ZERO),
    );
    let mut bv = F::ZERO;
    for (b, x) in w.iter().zip(v).skip(1) {
        bv += *b * *x;
    }
    let c = v0 + bv / (F::ONE + a);
    if let Some(o0) = out.first_mut() {
        *o0 = eta * (a * v0 + bv);
    }
    for ((o, b), x) in out.iter_mut().zip(w).zip(v).skip(1) {
        *o = eta * (*x + c * *b);
    }
}

/// `out = W^{-1} v` for one cone.
#[inline]
fn mul_winv_soc<F: Float>(w: &[F], eta: F, v: &[F], out: &mut [F]) {
    let (a, v0) = (
        w.first().copied().unwrap_or(F::ONE),
        v.first().copied().unwrap_or(F::ZERO),
    );
    let mut bv = F::ZERO;
    for (b, x) in w.iter().zip(v).skip(1) {
        bv += *b * *x;
    }
    let c = -v0 + bv / (F::ONE + a);
    let ie = F::ONE / eta;
    if let Some(o0) = out.first_mut() {
        *o0 = ie * (a * v0 - bv);
    }
    for ((o, b), x) in out.iter_mut().zip(w).zip(v).skip(1) {
        *o = ie * (*x + c * *b);
    }
}

/// Largest `alpha <= alpha_max` keeping `x + alpha d` in one second-order cone,
/// `x` strictly interior: the smallest positive root of
/// `(x0 + alpha d0)^2 - ||x1 + alpha d1||^2 = 0`.
fn soc_step_length<F: Float>(x: &[F], d: &[F], alpha_max: F) -> F {
    let two = F::ONE + F::ONE;
    let a = soc_residual(d);
    let mut xd = F::ZERO;
    let mut first = true;
    for (xi, di) in x.iter().zip(d) {
        if first {
            xd += *xi * *di;
            first = false;
        } else {
            xd -= *xi * *di;
        }
    }
    let b = two * xd;
    let c = soc_residual(x).max(F::ZERO);
    if c == F::ZERO {
        return F::ZERO;
    }
    // the first component must stay nonnegative: this is the whole cone for
    // size one, where the discriminant below is zero up to rounding
    let (x0, d0) = (
        x.first().copied().unwrap_or(F::ZERO),
        d.first().copied().unwrap_or(F::ZERO),
    );
    let alpha_max = if d0 < F::ZERO {
        alpha_max.min(-x0 / d0)
    } else {
        alpha_max
    };
    let mut disc = b * b - two * two * a * c;
    if a < F::ZERO {
        // a < 0 < c makes the discriminant positive; only rounding can say otherwise
        disc = disc.max(F::ZERO);
    }
    if (a >= F::ZERO && b >= F::ZERO) || disc < F::ZERO {
        return alpha_max;
    }
    if a == F::ZERO {
        // linear: b alpha + c = 0 with b < 0
        return alpha_max.min(-c / b);
    }
    let sq = disc.sqrt();
    let t = if b >= F::ZERO {
        -(b + sq) / two
    } else {
        (-b + sq) / two
    };
    let r1 = t / a;
    let r2 = if t != F::ZERO { c / t } else { alpha_max };
    let mut alpha = alpha_max;
    for r in [r1, r2] {
        if r > F::ZERO && r < alpha {
            alpha = r;
        }
    }
    alpha
}
