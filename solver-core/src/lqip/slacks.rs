//! Slacks and multipliers of the elementwise bounds of one block of
//! stage vectors (`x_1..x_H` or `u_0..u_{H-1}`).
//!
//! Upper bound `v + s_u = ub`, lower bound `v - s_l = lb`, multipliers
//! `z_u, z_l >= 0`. An absent bound has mask 0 and keeps `s = 1`, `z = 0`,
//! zero residuals and a zero step, so every loop below is branch-free and
//! the absent rows drop out of every sum.

use super::Bounds;
use super::boxqp::{Sides, StageBox};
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
    /// `1 / s_u`, `1 / s_l` of the current iterate (set by
    /// [`Slacks::diagonal`]).
    isu: [[T; N]; H],
    isl: [[T; N]; H],
    /// Active marks (1 or 0) of the upper and lower rows during a polish.
    au: [[T; N]; H],
    al: [[T; N]; H],
    /// Stages whose active set the last [`Slacks::polish_multipliers`]
    /// (or [`Slacks::set_stage_sides`]) changed.
    changed: [bool; H],
    /// Rows that the last [`Slacks::polish_multipliers`] made active (1),
    /// and rows whose entry [`Slacks::set_stage_sides`] declined once in
    /// this polish (1): it keeps them the next time.
    added_u: [[bool; N]; H],
    added_l: [[bool; N]; H],
    declined_u: [[bool; N]; H],
    declined_l: [[bool; N]; H],
    /// No row is active, and the last [`Slacks::polish_point`] violated
    /// no bound.
    none_active: bool,
    violated: bool,
    /// 1 where the upper (lower) bound is present, else 0.
    mu: [T; N],
    ml: [T; N],
    /// Bound values, 0 where absent.
    ub: [T; N],
    lb: [T; N],
}

/// Largest `a' <= a` with `v + a' dv >= 0`.
#[inline(always)]
fn ratio<T: Float>(v: T, dv: T, a: T) -> T {
    // `v + a dv >= 0` already holds for most entries: no division then
    if v + a * dv >= T::ZERO { a } else { -v / dv }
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
        isu: [[T::ZERO; N]; H],
        isl: [[T::ZERO; N]; H],
        au: [[T::ZERO; N]; H],
        al: [[T::ZERO; N]; H],
        changed: [false; H],
        added_u: [[false; N]; H],
        added_l: [[false; N]; H],
        declined_u: [[false; N]; H],
        declined_l: [[false; N]; H],
        none_active: true,
        violated: false,
        mu: [T::ZERO; N],
        ml: [T::ZERO; N],
        ub: [T::ZERO; N],
        lb: [T::ZERO; N],
    };

    /// Takes the masks and values of `b`.
    pub fn set_bounds(&mut self, b: &Bounds<T, N>) {
        for i in 0..N {
            (self.mu[i], self.ub[i]) = match b.upper[i] {
                Some(v) => (T::ONE, v),
                None => (T::ZERO, T::ZERO),
            };
            (self.ml[i], self.lb[i]) = match b.lower[i] {
                Some(v) => (T::ONE, v),
                None => (T::ZERO, T::ZERO),
            };
        }
    }

    /// Smallest raw slack `h - Gv` over the present bounds and the
    /// smallest raw multiplier `-(h - Gv)` (`T::MAX` when there is none).
    pub fn min_raw(&self, v: &[[T; N]; H]) -> (T, T) {
        let mut min_s = T::MAX;
        let mut min_z = T::MAX;
        for row in v {
            for i in 0..N {
                if self.mu[i] > T::ZERO {
                    let s = self.ub[i] - row[i];
                    min_s = min_s.min(s);
                    min_z = min_z.min(-s);
                }
                if self.ml[i] > T::ZERO {
                    let s = row[i] - self.lb[i];
                    min_s = min_s.min(s);
                    min_z = min_z.min(-s);
                }
            }
        }
        (min_s, min_z)
    }

    /// Initial point from the least-squares primal `v`: raw slacks
    /// `s = h - Gv` and raw multipliers `-s`, shifted by `s_shift` and
    /// `z_shift`.
    pub fn init(&mut self, v: &[[T; N]; H], s_shift: T, z_shift: T) {
        for k in 0..H {
            for i in 0..N {
                let s = self.ub[i] - v[k][i];
                self.su[k][i] = self.mu[i] * (s + s_shift - T::ONE) + T::ONE;
                self.zu[k][i] = self.mu[i] * (z_shift - s);
                let s = v[k][i] - self.lb[i];
                self.sl[k][i] = self.ml[i] * (s + s_shift - T::ONE) + T::ONE;
                self.zl[k][i] = self.ml[i] * (z_shift - s);
                self.dsu[k][i] = T::ZERO;
                self.dsl[k][i] = T::ZERO;
                self.dzu[k][i] = T::ZERO;
                self.dzl[k][i] = T::ZERO;
            }
        }
    }

    /// Start from the multipliers of the last solution shifted one stage
    /// and the slacks `h - Gv` of the shifted primal `v`, both raised to at
    /// least `floor` on the present bounds.
    pub fn shift_start(&mut self, v: &[[T; N]; H], floor: T) {
        super::solver::shift_stages(&mut self.zu);
        super::solver::shift_stages(&mut self.zl);
        for k in 0..H {
            for i in 0..N {
                let s = (self.ub[i] - v[k][i]).max(floor);
                self.su[k][i] = self.mu[i] * (s - T::ONE) + T::ONE;
                self.zu[k][i] = self.mu[i] * self.zu[k][i].max(floor);
                let s = (v[k][i] - self.lb[i]).max(floor);
                self.sl[k][i] = self.ml[i] * (s - T::ONE) + T::ONE;
                self.zl[k][i] = self.ml[i] * self.zl[k][i].max(floor);
                self.dsu[k][i] = T::ZERO;
                self.dsl[k][i] = T::ZERO;
                self.dzu[k][i] = T::ZERO;
                self.dzl[k][i] = T::ZERO;
            }
        }
    }

    /// Residuals of the bound rows at `v` (their infinity norm is
    /// returned); adds `z_u - z_l` to `rd`.
    pub fn residuals(&mut self, v: &[[T; N]; H], rd: &mut [[T; N]; H]) -> T {
        let mut res = [T::ZERO; N];
        for k in 0..H {
            for i in 0..N {
                let ru = self.mu[i] * (v[k][i] + self.su[k][i] - self.ub[i]);
                let rl = self.ml[i] * (self.lb[i] - v[k][i] + self.sl[k][i]);
                self.ru[k][i] = ru;
                self.rl[k][i] = rl;
                res[i] = res[i].max(ru.abs()).max(rl.abs());
                rd[k][i] += self.zu[k][i] - self.zl[k][i];
            }
        }
        lane_max(&res)
    }

    /// `sum s z`, `sum ub z_u - lb z_l` (the bound part of `h'z`) and the
    /// infinity norm of the present slacks.
    pub fn measures(&self) -> (T, T, T) {
        let mut gap = [T::ZERO; N];
        let mut hz = [T::ZERO; N];
        let mut s_norm = [T::ZERO; N];
        for k in 0..H {
            for i in 0..N {
                gap[i] += self.su[k][i] * self.zu[k][i] + self.sl[k][i] * self.zl[k][i];
                hz[i] += self.ub[i] * self.zu[k][i] - self.lb[i] * self.zl[k][i];
                s_norm[i] = s_norm[i]
                    .max(self.mu[i] * self.su[k][i])
                    .max(self.ml[i] * self.sl[k][i]);
            }
        }
        (lane_sum(&gap), lane_sum(&hz), lane_max(&s_norm))
    }

    /// Barrier diagonal `z_u / s_u + z_l / s_l`; keeps the inverse slacks
    /// for [`Slacks::linear_term`] and [`Slacks::recover`].
    pub fn diagonal(&mut self, d: &mut [[T; N]; H]) {
        for k in 0..H {
            for i in 0..N {
                let iu = T::ONE / self.su[k][i];
                let il = T::ONE / self.sl[k][i];
                self.isu[k][i] = iu;
                self.isl[k][i] = il;
                d[k][i] = self.zu[k][i] * iu + self.zl[k][i] * il;
            }
        }
    }

    /// Writes the Newton system's linear term `g = rd + (z_u r_u - rc_u) / s_u
    /// - (z_l r_l - rc_l) / s_l`, with `rc = s z - sigma_mu` (plus `ds dz`
    /// of the stored step when `corrector`) on the present rows.
    pub fn linear_term(&self, rd: &[[T; N]; H], sigma_mu: T, corrector: bool, g: &mut [[T; N]; H]) {
        let c = if corrector { T::ONE } else { T::ZERO };
        for k in 0..H {
            for i in 0..N {
                let cu = self.su[k][i] * self.zu[k][i] + c * self.dsu[k][i] * self.dzu[k][i]
                    - self.mu[i] * sigma_mu;
                let cl = self.sl[k][i] * self.zl[k][i] + c * self.dsl[k][i] * self.dzl[k][i]
                    - self.ml[i] * sigma_mu;
                g[k][i] = rd[k][i] + (self.zu[k][i] * self.ru[k][i] - cu) * self.isu[k][i]
                    - (self.zl[k][i] * self.rl[k][i] - cl) * self.isl[k][i];
            }
        }
    }

    /// Slack and multiplier steps for the primal step `dv` (same
    /// `sigma_mu` and `corrector` as [`Slacks::linear_term`]).
    pub fn recover(&mut self, dv: &[[T; N]; H], sigma_mu: T, corrector: bool) {
        let c = if corrector { T::ONE } else { T::ZERO };
        for k in 0..H {
            for i in 0..N {
                let cu = self.su[k][i] * self.zu[k][i] + c * self.dsu[k][i] * self.dzu[k][i]
                    - self.mu[i] * sigma_mu;
                let cl = self.sl[k][i] * self.zl[k][i] + c * self.dsl[k][i] * self.dzl[k][i]
                    - self.ml[i] * sigma_mu;
                let dsu = self.mu[i] * (-self.ru[k][i] - dv[k][i]);
                let dsl = self.ml[i] * (-self.rl[k][i] + dv[k][i]);
                self.dzu[k][i] = (-cu - self.zu[k][i] * dsu) * self.isu[k][i];
                self.dzl[k][i] = (-cl - self.zl[k][i] * dsl) * self.isl[k][i];
                self.dsu[k][i] = dsu;
                self.dsl[k][i] = dsl;
            }
        }
    }

    /// Largest step `a <= amax` keeping every slack and multiplier
    /// nonnegative.
    pub fn max_step(&self, amax: T) -> T {
        let mut a = [amax; N];
        for k in 0..H {
            for i in 0..N {
                a[i] = ratio(self.su[k][i], self.dsu[k][i], a[i]);
                a[i] = ratio(self.zu[k][i], self.dzu[k][i], a[i]);
                a[i] = ratio(self.sl[k][i], self.dsl[k][i], a[i]);
                a[i] = ratio(self.zl[k][i], self.dzl[k][i], a[i]);
            }
        }
        a.iter().fold(amax, |m, v| m.min(*v))
    }

    /// `sum (s + a ds)(z + a dz)`.
    pub fn gap_after(&self, a: T) -> T {
        let mut g = [T::ZERO; N];
        for k in 0..H {
            for i in 0..N {
                g[i] += (self.su[k][i] + a * self.dsu[k][i]) * (self.zu[k][i] + a * self.dzu[k][i])
                    + (self.sl[k][i] + a * self.dsl[k][i]) * (self.zl[k][i] + a * self.dzl[k][i]);
            }
        }
        lane_sum(&g)
    }

    /// Takes the step `a`.
    pub fn update(&mut self, a: T) {
        for k in 0..H {
            for i in 0..N {
                self.su[k][i] += a * self.dsu[k][i];
                self.zu[k][i] += a * self.dzu[k][i];
                self.sl[k][i] += a * self.dsl[k][i];
                self.zl[k][i] += a * self.dzl[k][i];
            }
        }
    }
}

impl<T: Float, const N: usize, const H: usize> Slacks<T, N, H> {
    /// Starts a polish: the active rows are the present ones with `s < z`;
    /// the iterate's slacks and multipliers are kept in the step arrays
    /// for [`Slacks::polish_restore`].
    pub fn polish_start(&mut self) {
        for k in 0..H {
            for i in 0..N {
                self.au[k][i] = self.mu[i] * active(self.su[k][i], self.zu[k][i]);
                self.al[k][i] = self.ml[i] * active(self.sl[k][i], self.zl[k][i]);
            }
        }
        self.none_active = self.no_marks();
        self.declined_u = [[false; N]; H];
        self.declined_l = [[false; N]; H];
        self.dsu = self.su;
        self.dsl = self.sl;
        self.dzu = self.zu;
        self.dzl = self.zl;
    }

    /// Diagonal `d` and linear term `g` of the polishing step at `v`:
    /// `rho` on the active rows, whose linear term pulls `v` onto the
    /// bound, zero elsewhere; `rd` is the dual residual with the current
    /// multipliers, which `g` leaves out.
    pub fn polish_terms(
        &self,
        v: &[[T; N]; H],
        rd: &[[T; N]; H],
        rho: T,
        d: &mut [[T; N]; H],
        g: &mut [[T; N]; H],
    ) {
        for k in 0..H {
            for i in 0..N {
                let (au, al) = (self.au[k][i], self.al[k][i]);
                d[k][i] = rho * (au + al);
                g[k][i] = rd[k][i] - (self.zu[k][i] - self.zl[k][i])
                    + rho * (au * (v[k][i] - self.ub[i]) + al * (v[k][i] - self.lb[i]));
            }
        }
    }

    /// The polished point's slacks at `v`: zero on the active rows,
    /// `max(h - Gv, 0)` on the other present rows; all multipliers zero.
    /// Returns the largest violation of an inactive present bound and the
    /// largest distance of `v` inside an active bound relative to
    /// `max(1, |bound|)` (where the penalty of the polishing step implies
    /// a negative multiplier).
    pub fn polish_point(&mut self, v: &[[T; N]; H]) -> (T, T) {
        let mut violation = [T::ZERO; N];
        let mut inside = [T::ZERO; N];
        for k in 0..H {
            for i in 0..N {
                let su = (self.ub[i] - v[k][i]).max(T::ZERO);
                let sl = (v[k][i] - self.lb[i]).max(T::ZERO);
                let over_u = (self.mu[i] - self.au[k][i]) * (v[k][i] - self.ub[i]);
                let over_l = (self.ml[i] - self.al[k][i]) * (self.lb[i] - v[k][i]);
                violation[i] = violation[i].max(over_u).max(over_l);
                let in_u = self.au[k][i] * (self.ub[i] - v[k][i]);
                let in_l = self.al[k][i] * (v[k][i] - self.lb[i]);
                inside[i] = inside[i].max(in_u).max(in_l);
                // absent rows keep s = 1
                self.su[k][i] = (self.mu[i] - self.au[k][i]) * su + T::ONE - self.mu[i];
                self.sl[k][i] = (self.ml[i] - self.al[k][i]) * sl + T::ONE - self.ml[i];
                self.zu[k][i] = T::ZERO;
                self.zl[k][i] = T::ZERO;
            }
        }
        let violation = lane_max(&violation);
        self.violated = violation > T::ZERO;
        for i in 0..N {
            inside[i] /= T::ONE.max(self.ub[i].abs()).max(self.lb[i].abs());
        }
        (violation, lane_max(&inside))
    }

    /// True when no row is marked active.
    fn no_marks(&self) -> bool {
        let mut n = [T::ZERO; N];
        for k in 0..H {
            for i in 0..N {
                n[i] += self.au[k][i] + self.al[k][i];
            }
        }
        lane_sum(&n) == T::ZERO
    }

    /// Multipliers of the polished point's active rows from its dual
    /// residual `rd` without bound multipliers, clipped at zero and added
    /// to `rd`, and the
    /// active set of the next polish: an active row stays active while its
    /// multiplier is positive, an inactive one becomes active when `v`
    /// violates it. Returns the last stage whose active set changed.
    pub fn polish_multipliers(&mut self, v: &[[T; N]; H], rd: &mut [[T; N]; H]) -> Option<usize> {
        if self.none_active && !self.violated {
            // the multipliers stay zero and no row enters
            self.changed = [false; H];
            self.added_u = [[false; N]; H];
            self.added_l = [[false; N]; H];
            return None;
        }
        let mut last = None;
        for k in 0..H {
            // branch-free over the rows, so the loop vectorizes
            let mut moved = [T::ZERO; N];
            for i in 0..N {
                let (au, al) = (self.au[k][i], self.al[k][i]);
                let zu = -rd[k][i];
                let zl = rd[k][i];
                self.zu[k][i] = au * zu.max(T::ZERO);
                self.zl[k][i] = al * zl.max(T::ZERO);
                rd[k][i] += self.zu[k][i] - self.zl[k][i];
                let next_u = self.mu[i]
                    * (au * mark(zu > T::ZERO) + (T::ONE - au) * mark(v[k][i] > self.ub[i]));
                let next_l = self.ml[i]
                    * (al * mark(zl > T::ZERO) + (T::ONE - al) * mark(v[k][i] < self.lb[i]));
                moved[i] = (next_u - au).abs() + (next_l - al).abs();
                self.added_u[k][i] = next_u > au;
                self.added_l[k][i] = next_l > al;
                self.au[k][i] = next_u;
                self.al[k][i] = next_l;
            }
            let changed = lane_sum(&moved) > T::ZERO;
            if changed {
                last = Some(k);
            }
            self.changed[k] = changed;
        }
        self.none_active = self.no_marks();
        last
    }

    /// True when the last [`Slacks::polish_multipliers`] changed the
    /// active set of stage `k`.
    pub fn stage_changed(&self, k: usize) -> bool {
        self.changed.get(k).copied().unwrap_or(false)
    }

    /// The last stage whose active set the last
    /// [`Slacks::polish_multipliers`] changed, after any
    /// [`Slacks::set_stage_sides`].
    pub fn last_changed(&self) -> Option<usize> {
        (0..H).rev().find(|&k| self.changed[k])
    }

    /// The box of the step `d` from the stage vector `v` of stage `k`
    /// (`lb - v <= d <= ub - v` on the present bounds) and the gradient
    /// of the polished point's cost without bound multipliers there, from
    /// the dual residual `rd` that [`Slacks::polish_multipliers`] left.
    pub fn stage_problem(&self, k: usize, v: &[T; N], rd: &[T; N]) -> (StageBox<T, N>, [T; N]) {
        let mut b = StageBox {
            lo: [T::ZERO; N],
            hi: [T::ZERO; N],
            has_lo: [false; N],
            has_hi: [false; N],
        };
        let mut g = *rd;
        if let (Some(zu), Some(zl)) = (self.zu.get(k), self.zl.get(k)) {
            for i in 0..N {
                b.lo[i] = self.lb[i] - v[i];
                b.hi[i] = self.ub[i] - v[i];
                b.has_lo[i] = self.ml[i] > T::ZERO;
                b.has_hi[i] = self.mu[i] > T::ZERO;
                g[i] = rd[i] - zu[i] + zl[i];
            }
        }
        (b, g)
    }

    /// True when stage `k` has no active bound and was not changed by the
    /// last [`Slacks::polish_multipliers`] (its factor has no penalty).
    pub fn stage_free(&self, k: usize) -> bool {
        let (Some(au), Some(al)) = (self.au.get(k), self.al.get(k)) else {
            return false;
        };
        !self.stage_changed(k) && au.iter().chain(al).all(|v| *v == T::ZERO)
    }

    /// True when `v + d` lies within the present bounds.
    pub fn within(&self, v: &[T; N], d: &[T; N]) -> bool {
        (0..N).all(|i| {
            let w = v[i] + d[i];
            !(self.mu[i] > T::ZERO && w > self.ub[i] || self.ml[i] > T::ZERO && w < self.lb[i])
        })
    }

    /// Makes the active set of stage `k` the bounds of `sides`, except
    /// that a row which the last [`Slacks::polish_multipliers`] added and
    /// `sides` leaves out stays out only the first time in a polish (so a
    /// prediction cannot hold the same violated row out round after round).
    pub fn set_stage_sides(&mut self, k: usize, sides: &Sides<N>) {
        if let (Some(au), Some(al), Some(changed)) = (
            self.au.get_mut(k),
            self.al.get_mut(k),
            self.changed.get_mut(k),
        ) {
            let mut moved = T::ZERO;
            for i in 0..N {
                let mut u = self.mu[i] * mark(sides.upper[i]);
                let mut l = self.ml[i] * mark(sides.lower[i]);
                let leave_u = self.added_u[k][i] && u == T::ZERO;
                let leave_l = self.added_l[k][i] && l == T::ZERO;
                if leave_u && self.declined_u[k][i] {
                    (u, l) = (T::ONE, T::ZERO);
                } else if leave_l && self.declined_l[k][i] {
                    (u, l) = (T::ZERO, T::ONE);
                } else {
                    self.declined_u[k][i] |= leave_u;
                    self.declined_l[k][i] |= leave_l;
                }
                moved += (u - au[i]).abs() + (l - al[i]).abs();
                au[i] = u;
                al[i] = l;
            }
            *changed |= moved > T::ZERO;
            self.none_active = self.no_marks();
        }
    }

    /// Restores the slacks and multipliers kept by [`Slacks::polish_start`].
    pub fn polish_restore(&mut self) {
        self.su = self.dsu;
        self.sl = self.dsl;
        self.zu = self.dzu;
        self.zl = self.dzl;
    }
}

/// 1 for `true`, 0 for `false`.
#[inline(always)]
fn mark<T: Float>(b: bool) -> T {
    if b { T::ONE } else { T::ZERO }
}

/// 1 when a slack is below its multiplier (the row is active), else 0.
#[inline(always)]
fn active<T: Float>(s: T, z: T) -> T {
    if s < z { T::ONE } else { T::ZERO }
}

/// Shift of a raw initial vector with smallest entry `min`: none when
/// every entry is at least 1, else `1 - min`, so that the smallest becomes 1.
pub(crate) fn shift<T: Float>(min: T) -> T {
    if min >= T::ONE { T::ZERO } else { T::ONE - min }
}

fn lane_max<T: Float, const N: usize>(v: &[T; N]) -> T {
    v.iter().fold(T::ZERO, |m, x| m.max(*x))
}

fn lane_sum<T: Float, const N: usize>(v: &[T; N]) -> T {
    v.iter().fold(T::ZERO, |s, x| s + *x)
}
