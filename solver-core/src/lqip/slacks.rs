//! Slacks and multipliers of the elementwise bounds of one block of
//! stage vectors (`x_1..x_H` or `u_0..u_{H-1}`).
//!
//! Upper bound `v + s_u = ub`, lower bound `v - s_l = lb`, multipliers
//! `z_u, z_l >= 0`. An absent bound keeps `s = z = 0` and takes no part in
//! any sum.

use super::Bounds;
use crate::float::Float;

/// Iterate, step and residuals of the bounds of one block.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Slacks<T, const N: usize, const H: usize> {
    pub su: [[T; N]; H],
    pub sl: [[T; N]; H],
    pub zu: [[T; N]; H],
    pub zl: [[T; N]; H],
    dsu: [[T; N]; H],
    dsl: [[T; N]; H],
    dzu: [[T; N]; H],
    dzl: [[T; N]; H],
    /// `v + s_u - ub`.
    ru: [[T; N]; H],
    /// `lb - v + s_l`.
    rl: [[T; N]; H],
}

/// Largest `a <= 1` with `v + a dv >= 0`.
#[inline(always)]
fn ratio<T: Float>(v: T, dv: T, a: T) -> T {
    if dv < T::ZERO {
        let t = -v / dv;
        if t < a {
            return t;
        }
    }
    a
}

impl<T: Float, const N: usize, const H: usize> Slacks<T, N, H> {
    pub const ZERO: Self = Slacks {
        su: [[T::ZERO; N]; H],
        sl: [[T::ZERO; N]; H],
        zu: [[T::ZERO; N]; H],
        zl: [[T::ZERO; N]; H],
        dsu: [[T::ZERO; N]; H],
        dsl: [[T::ZERO; N]; H],
        dzu: [[T::ZERO; N]; H],
        dzl: [[T::ZERO; N]; H],
        ru: [[T::ZERO; N]; H],
        rl: [[T::ZERO; N]; H],
    };

    /// Initial point from the least-squares primal `v`: raw slacks
    /// `s = h - Gv`, raw multipliers `-s`, each shifted by [`shift`].
    pub fn init(&mut self, b: &Bounds<T, N>, v: &[[T; N]; H], s_shift: T, z_shift: T) {
        for k in 0..H {
            for i in 0..N {
                if let Some(ub) = b.upper[i] {
                    let s = ub - v[k][i];
                    self.su[k][i] = s + s_shift;
                    self.zu[k][i] = -s + z_shift;
                } else {
                    self.su[k][i] = T::ZERO;
                    self.zu[k][i] = T::ZERO;
                }
                if let Some(lb) = b.lower[i] {
                    let s = v[k][i] - lb;
                    self.sl[k][i] = s + s_shift;
                    self.zl[k][i] = -s + z_shift;
                } else {
                    self.sl[k][i] = T::ZERO;
                    self.zl[k][i] = T::ZERO;
                }
            }
        }
    }

    /// Smallest raw slack `h - Gv` over the present bounds (`T::MAX` when
    /// there is none).
    pub fn min_raw(b: &Bounds<T, N>, v: &[[T; N]; H]) -> (T, T) {
        let mut min_s = T::MAX;
        let mut min_z = T::MAX;
        for row in v {
            for i in 0..N {
                if let Some(ub) = b.upper[i] {
                    let s = ub - row[i];
                    min_s = min_s.min(s);
                    min_z = min_z.min(-s);
                }
                if let Some(lb) = b.lower[i] {
                    let s = row[i] - lb;
                    min_s = min_s.min(s);
                    min_z = min_z.min(-s);
                }
            }
        }
        (min_s, min_z)
    }

    /// Residuals of the bound rows at `v`; returns their infinity norm
    /// and `|ub|, |lb|` norm; adds `z_u - z_l` to `rd` and returns the norm
    /// of that term.
    pub fn residuals(&mut self, b: &Bounds<T, N>, v: &[[T; N]; H], rd: &mut [[T; N]; H]) -> T {
        let mut res = T::ZERO;
        for k in 0..H {
            for i in 0..N {
                if let Some(ub) = b.upper[i] {
                    let r = v[k][i] + self.su[k][i] - ub;
                    self.ru[k][i] = r;
                    res = res.max(r.abs());
                    rd[k][i] += self.zu[k][i];
                }
                if let Some(lb) = b.lower[i] {
                    let r = lb - v[k][i] + self.sl[k][i];
                    self.rl[k][i] = r;
                    res = res.max(r.abs());
                    rd[k][i] -= self.zl[k][i];
                }
            }
        }
        res
    }

    /// `sum s z`, `sum ub z_u - lb z_l` (the bound part of `h'z`) and the
    /// infinity norm of the slacks.
    pub fn measures(&self, b: &Bounds<T, N>) -> (T, T, T) {
        let mut gap = T::ZERO;
        let mut hz = T::ZERO;
        let mut s_norm = T::ZERO;
        for k in 0..H {
            for i in 0..N {
                if let Some(ub) = b.upper[i] {
                    gap += self.su[k][i] * self.zu[k][i];
                    hz += ub * self.zu[k][i];
                    s_norm = s_norm.max(self.su[k][i]);
                }
                if let Some(lb) = b.lower[i] {
                    gap += self.sl[k][i] * self.zl[k][i];
                    hz -= lb * self.zl[k][i];
                    s_norm = s_norm.max(self.sl[k][i]);
                }
            }
        }
        (gap, hz, s_norm)
    }

    /// Barrier diagonal `z_u / s_u + z_l / s_l`.
    pub fn diagonal(&self, b: &Bounds<T, N>, d: &mut [[T; N]; H]) {
        for k in 0..H {
            for i in 0..N {
                let mut v = T::ZERO;
                if b.upper[i].is_some() {
                    v += self.zu[k][i] / self.su[k][i];
                }
                if b.lower[i].is_some() {
                    v += self.zl[k][i] / self.sl[k][i];
                }
                d[k][i] = v;
            }
        }
    }

    /// Complementarity residuals `s z - sigma_mu` (plus `ds dz` of the
    /// stored step when `corrector`), for one entry.
    #[inline(always)]
    fn rc(&self, k: usize, i: usize, sigma_mu: T, corrector: bool) -> (T, T) {
        let mut cu = self.su[k][i] * self.zu[k][i] - sigma_mu;
        let mut cl = self.sl[k][i] * self.zl[k][i] - sigma_mu;
        if corrector {
            cu += self.dsu[k][i] * self.dzu[k][i];
            cl += self.dsl[k][i] * self.dzl[k][i];
        }
        (cu, cl)
    }

    /// Writes the Newton system's linear term `g = rd + (z_u r_u - rc_u) / s_u
    /// - (z_l r_l - rc_l) / s_l`.
    pub fn linear_term(
        &self,
        b: &Bounds<T, N>,
        rd: &[[T; N]; H],
        sigma_mu: T,
        corrector: bool,
        g: &mut [[T; N]; H],
    ) {
        for k in 0..H {
            for i in 0..N {
                let (cu, cl) = self.rc(k, i, sigma_mu, corrector);
                let mut v = rd[k][i];
                if b.upper[i].is_some() {
                    v += (self.zu[k][i] * self.ru[k][i] - cu) / self.su[k][i];
                }
                if b.lower[i].is_some() {
                    v -= (self.zl[k][i] * self.rl[k][i] - cl) / self.sl[k][i];
                }
                g[k][i] = v;
            }
        }
    }

    /// Slack and multiplier steps for the primal step `dv` (same
    /// `sigma_mu` and `corrector` as [`Slacks::linear_term`]).
    pub fn recover(&mut self, b: &Bounds<T, N>, dv: &[[T; N]; H], sigma_mu: T, corrector: bool) {
        for k in 0..H {
            for i in 0..N {
                let (cu, cl) = self.rc(k, i, sigma_mu, corrector);
                if b.upper[i].is_some() {
                    let ds = -self.ru[k][i] - dv[k][i];
                    self.dzu[k][i] = (-cu - self.zu[k][i] * ds) / self.su[k][i];
                    self.dsu[k][i] = ds;
                }
                if b.lower[i].is_some() {
                    let ds = -self.rl[k][i] + dv[k][i];
                    self.dzl[k][i] = (-cl - self.zl[k][i] * ds) / self.sl[k][i];
                    self.dsl[k][i] = ds;
                }
            }
        }
    }

    /// Largest step `a <= amax` keeping every slack and multiplier
    /// nonnegative.
    pub fn max_step(&self, b: &Bounds<T, N>, amax: T) -> T {
        let mut a = amax;
        for k in 0..H {
            for i in 0..N {
                if b.upper[i].is_some() {
                    a = ratio(self.su[k][i], self.dsu[k][i], a);
                    a = ratio(self.zu[k][i], self.dzu[k][i], a);
                }
                if b.lower[i].is_some() {
                    a = ratio(self.sl[k][i], self.dsl[k][i], a);
                    a = ratio(self.zl[k][i], self.dzl[k][i], a);
                }
            }
        }
        a
    }

    /// `sum (s + a ds)(z + a dz)`.
    pub fn gap_after(&self, b: &Bounds<T, N>, a: T) -> T {
        let mut g = T::ZERO;
        for k in 0..H {
            for i in 0..N {
                if b.upper[i].is_some() {
                    g +=
                        (self.su[k][i] + a * self.dsu[k][i]) * (self.zu[k][i] + a * self.dzu[k][i]);
                }
                if b.lower[i].is_some() {
                    g +=
                        (self.sl[k][i] + a * self.dsl[k][i]) * (self.zl[k][i] + a * self.dzl[k][i]);
                }
            }
        }
        g
    }

    /// Takes the step `a`.
    pub fn update(&mut self, b: &Bounds<T, N>, a: T) {
        for k in 0..H {
            for i in 0..N {
                if b.upper[i].is_some() {
                    self.su[k][i] += a * self.dsu[k][i];
                    self.zu[k][i] += a * self.dzu[k][i];
                }
                if b.lower[i].is_some() {
                    self.sl[k][i] += a * self.dsl[k][i];
                    self.zl[k][i] += a * self.dzl[k][i];
                }
            }
        }
    }
}

/// Shift of a raw initial vector with smallest entry `min`: none when
/// every entry is at least 1, else `1 - min`, so that the smallest becomes 1.
pub(crate) fn shift<T: Float>(min: T) -> T {
    if min >= T::ONE { T::ZERO } else { T::ONE - min }
}
