//! Exact multiple-shooting discretization with fixed-step RK4.
//!
//! Over one interval of normalized time `tau in [0, dtau]` with the control
//! interpolated between the node values `u0` and `u1`
//! (`u = lm(tau) u0 + lp(tau) u1`; first-order hold `lm = 1 - tau/dtau`,
//! `lp = tau/dtau`; zero-order hold `lm = 1`, `lp = 0`) and a constant
//! time-dilation factor `s`, the integrator advances together
//!
//! ```text
//! x'   = f(x, u, s)              x(0)   = x0
//! Phi' = A Phi                   Phi(0) = I
//! Bm'  = A Bm + B lm             Bm(0)  = 0
//! Bp'  = A Bp + B lp             Bp(0)  = 0
//! S'   = A S + df/ds             S(0)   = 0
//! ```
//!
//! with `A = df/dx`, `B = df/du` evaluated along the trajectory. RK4 applied
//! to this augmented system gives exactly the derivative of the RK4 flow map,
//! so `x(dtau) = Phi x0 + Bm u0 + Bp u1 + S s + z` linearizes the very map
//! whose value is returned. The affine term `z` follows from the returned
//! matrices (see [`affine_term`]).
//!
//! Only the structural nonzeros of `A` and `B` are touched: the products
//! walk the generated sparsity tables, and each row of the variational
//! state skips the leading columns of `Phi` that its sparsity keeps zero
//! ([`Terms::generic`]). A generated model replaces that loop by a
//! straight-line product over the structural nonzeros of the augmented
//! state ([`Dynamics::variational`]), with the same bits.

use crate::Float;

/// Control interpolation within an interval.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Hold {
    /// First-order hold: linear between the two node values.
    Foh,
    /// Zero-order hold: the first node's value over the whole interval.
    Zoh,
}

/// Sizes and sparsity of the dynamics Jacobians.
#[derive(Clone, Copy, Debug)]
pub struct Structure<'a> {
    /// State dimension.
    pub nx: usize,
    /// Control dimension.
    pub nu: usize,
    /// Row of each stored entry of `df/dx`.
    pub a_rows: &'a [usize],
    /// Column of each stored entry of `df/dx`.
    pub a_cols: &'a [usize],
    /// Row of each stored entry of `df/du`.
    pub b_rows: &'a [usize],
    /// Column of each stored entry of `df/du`.
    pub b_cols: &'a [usize],
}

impl Structure<'_> {
    /// Columns of one row of the interval result: `[x | Phi | Bm | Bp | S]`.
    pub const fn width(&self) -> usize {
        2 + self.nx + 2 * self.nu
    }

    /// Floats of one interval result (`nx` rows of [`Structure::width`]).
    pub const fn result_len(&self) -> usize {
        self.nx * self.width()
    }

    /// Floats of scratch space that [`integrate`] needs.
    pub const fn scratch_len(&self) -> usize {
        4 * self.result_len() + 3 * self.nx + self.nu + self.a_rows.len() + self.b_rows.len()
    }

    fn valid(&self) -> bool {
        let ok_a = self.a_rows.len() == self.a_cols.len()
            && self.a_rows.iter().all(|&r| r < self.nx)
            && self.a_cols.iter().all(|&c| c < self.nx);
        let ok_b = self.b_rows.len() == self.b_cols.len()
            && self.b_rows.iter().all(|&r| r < self.nx)
            && self.b_cols.iter().all(|&c| c < self.nu);
        ok_a && ok_b && self.nx > 0
    }
}

/// The dilated dynamics with Jacobians: `f`, `A` (values at the structure's
/// `a_rows`/`a_cols`), `B` and `df/ds`; false when it cannot evaluate.
pub trait Dynamics<F> {
    /// Evaluates `f(x, u, s)` and its derivatives into the output slices.
    #[allow(clippy::too_many_arguments)]
    fn eval(
        &self,
        x: &[F],
        u: &[F],
        s: F,
        f: &mut [F],
        a: &mut [F],
        b: &mut [F],
        ds: &mut [F],
    ) -> bool;

    /// Writes the derivative `dv = A v[:, 1..] + [f | 0 | B lm | B lp | ds]`
    /// of the augmented state `v` (both [`Structure::result_len`] floats,
    /// row by row) from the evaluated `terms`. On entry `dv` holds zeros or
    /// what the previous call of this method wrote into it, and the result
    /// must not depend on which: an entry that is written at all is
    /// written at every call, one that the sparsity keeps zero may be left
    /// untouched.
    ///
    /// The default is [`Terms::generic`], a loop over the sparsity tables.
    /// An override (a generated straight-line product) must give the same
    /// bits: every entry summed from zero (the `S` column from `ds`), the
    /// `A` terms in the order of the structure's entries, then the `B`
    /// term.
    ///
    /// # Errors
    /// [`DiscretizeError::Length`] when a slice has the wrong length.
    fn variational(
        &self,
        terms: &Terms<'_, F>,
        v: &[F],
        dv: &mut [F],
    ) -> Result<(), DiscretizeError>
    where
        F: Float,
    {
        terms.generic(v, dv)
    }
}

/// One evaluation of the dynamics along the augmented state, the input of
/// [`Dynamics::variational`].
#[derive(Clone, Copy, Debug)]
pub struct Terms<'a, F> {
    /// `f(x, u, s)`.
    pub f: &'a [F],
    /// `df/dx` at the structure's `a_rows`/`a_cols`.
    pub a: &'a [F],
    /// `df/du` at the structure's `b_rows`/`b_cols`.
    pub b: &'a [F],
    /// `df/ds`.
    pub ds: &'a [F],
    /// Weight of the interval's first control (`1 - sigma` under
    /// first-order hold, 1 under zero-order hold).
    pub lm: F,
    /// Weight of the interval's second control (`sigma`, or 0).
    pub lp: F,
    /// First-order hold: `Bp` is integrated (it stays zero otherwise).
    pub foh: bool,
    st: &'a Structure<'a>,
    pattern: &'a Pattern,
}

/// Why an interval could not be integrated.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DiscretizeError {
    /// A slice has the wrong length or the structure is inconsistent.
    Length,
    /// The dynamics reported a failure.
    Dynamics,
    /// The integration produced NaN or infinity.
    NonFinite,
}

/// Integrates one interval of normalized length `dtau` in `substeps` RK4
/// steps and writes `[x | Phi | Bm | Bp | S]` row by row into `out`
/// ([`Structure::result_len`] floats). With [`Hold::Zoh`], `Bp` is zero and
/// `u1` is ignored.
///
/// # Errors
/// [`DiscretizeError`] on wrong slice lengths, a failing model evaluation
/// or a non-finite result; `out` then holds no meaningful values.
#[allow(clippy::too_many_arguments)]
pub fn integrate<F: Float, D: Dynamics<F>>(
    st: &Structure<'_>,
    dynamics: &D,
    hold: Hold,
    substeps: usize,
    dtau: F,
    x0: &[F],
    u0: &[F],
    u1: &[F],
    s: F,
    scratch: &mut [F],
    out: &mut [F],
) -> Result<(), DiscretizeError> {
    let pattern = Pattern::new(st, hold).ok_or(DiscretizeError::Length)?;
    integrate_in(
        st, &pattern, dynamics, substeps, dtau, x0, u0, u1, s, scratch, out,
    )
}

/// [`integrate`] with the [`Pattern`] of `st` built by the caller (once for
/// every interval of a trajectory).
#[allow(clippy::too_many_arguments)]
pub(crate) fn integrate_in<F: Float, D: Dynamics<F>>(
    st: &Structure<'_>,
    pattern: &Pattern,
    dynamics: &D,
    substeps: usize,
    dtau: F,
    x0: &[F],
    u0: &[F],
    u1: &[F],
    s: F,
    scratch: &mut [F],
    out: &mut [F],
) -> Result<(), DiscretizeError> {
    let (nx, nu) = (st.nx, st.nu);
    let w = st.width();
    let len = st.result_len();
    if !st.valid()
        || substeps == 0
        || x0.len() != nx
        || u0.len() != nu
        || u1.len() != nu
        || out.len() != len
        || scratch.len() < st.scratch_len()
        || pattern.nx != nx
    {
        return Err(DiscretizeError::Length);
    }
    let mut rest = scratch;
    let (
        Some(v),
        Some(stage),
        Some(k),
        Some(acc),
        Some(f),
        Some(ds),
        Some(xs),
        Some(u),
        Some(a),
        Some(b),
    ) = (
        take(&mut rest, len),
        take(&mut rest, len),
        take(&mut rest, len),
        take(&mut rest, len),
        take(&mut rest, nx),
        take(&mut rest, nx),
        take(&mut rest, nx),
        take(&mut rest, nu),
        take(&mut rest, st.a_rows.len()),
        take(&mut rest, st.b_rows.len()),
    )
    else {
        return Err(DiscretizeError::Length);
    };

    // initial value: x0, identity, zeros
    for (r, &x0r) in x0.iter().enumerate() {
        let Some(row) = v.get_mut(r * w..(r + 1) * w) else {
            return Err(DiscretizeError::Length);
        };
        row.iter_mut().for_each(|e| *e = F::ZERO);
        if let Some(e) = row.first_mut() {
            *e = x0r;
        }
        if let Some(e) = row.get_mut(1 + r) {
            *e = F::ONE;
        }
    }
    // `k` holds zeros before the first derivative and every derivative's
    // result after it (see `Dynamics::variational`)
    k.iter_mut().for_each(|e| *e = F::ZERO);
    let h = dtau / F::from_usize(substeps);
    let half = F::from_f64(0.5);
    let two = F::ONE + F::ONE;
    let sixth = F::ONE / F::from_f64(6.0);
    let steps = F::from_usize(substeps);
    let ctx = Ctx {
        st,
        pattern,
        u0,
        u1,
        s,
        w,
    };
    let mut eval = Eval { f, ds, xs, u, a, b };
    for step in 0..substeps {
        let sigma0 = F::from_usize(step) / steps;
        let dsig = F::ONE / steps;
        // k1 at sigma0
        ctx.derivative(dynamics, v, sigma0, k, &mut eval)?;
        for (((ac, st), &vi), ki) in acc
            .iter_mut()
            .zip(stage.iter_mut())
            .zip(v.iter())
            .zip(k.iter())
        {
            *ac = *ki;
            *st = vi + half * h * *ki;
        }
        // k2 at the midpoint
        let mid = sigma0 + half * dsig;
        ctx.derivative(dynamics, stage, mid, k, &mut eval)?;
        for (((ac, st), &vi), ki) in acc
            .iter_mut()
            .zip(stage.iter_mut())
            .zip(v.iter())
            .zip(k.iter())
        {
            *ac += two * *ki;
            *st = vi + half * h * *ki;
        }
        // k3 at the midpoint
        ctx.derivative(dynamics, stage, mid, k, &mut eval)?;
        for (((ac, st), &vi), ki) in acc
            .iter_mut()
            .zip(stage.iter_mut())
            .zip(v.iter())
            .zip(k.iter())
        {
            *ac += two * *ki;
            *st = vi + h * *ki;
        }
        // k4 at the end
        ctx.derivative(dynamics, stage, sigma0 + dsig, k, &mut eval)?;
        for ((ac, vi), ki) in acc.iter_mut().zip(v.iter_mut()).zip(k.iter()) {
            *ac += *ki;
            *vi += h * sixth * *ac;
        }
    }
    if !v.iter().all(|e| e.is_finite()) {
        return Err(DiscretizeError::NonFinite);
    }
    out.iter_mut().zip(v.iter()).for_each(|(o, &e)| *o = e);
    Ok(())
}

/// Splits the first `n` floats off `rest`; `None` when it is shorter.
fn take<'a, F>(rest: &mut &'a mut [F], n: usize) -> Option<&'a mut [F]> {
    let r = core::mem::take(rest);
    let (a, b) = r.split_at_mut_checked(n)?;
    *rest = b;
    Some(a)
}

/// Rows of the augmented state whose first nonzero column a [`Pattern`]
/// tracks; rows beyond are taken as dense.
const TRACKED_ROWS: usize = 64;

/// Where the variational part `[Phi | Bm | Bp | S]` of the augmented state
/// can be nonzero, from the sparsity of `A` alone. Its row `r` evolves as
/// `sum_c A[r][c] row_c` plus the `B` and `df/ds` terms, so row `r` of
/// `Phi` can be nonzero only in the columns of the states that `r` reaches
/// through `A` (itself included). With `first[r]` the smallest of them,
/// the columns `1..1 + first[r]` of row `r` stay exactly zero through the
/// integration; a row reaches whatever the rows it depends on reach, so
/// `first[r] <= first[c]` for every entry `(r, c)` of `A`. `Bp` is zero
/// under [`Hold::Zoh`].
#[derive(Clone, Copy, Debug)]
pub(crate) struct Pattern {
    nx: usize,
    foh: bool,
    first: [u8; TRACKED_ROWS],
}

impl Pattern {
    /// The pattern of `st` under `hold`; `None` when the structure is
    /// inconsistent.
    pub(crate) fn new(st: &Structure<'_>, hold: Hold) -> Option<Self> {
        if !st.valid() {
            return None;
        }
        let mut first = [0; TRACKED_ROWS];
        for (r, f) in first.iter_mut().enumerate().take(st.nx) {
            *f = u8::try_from(r).unwrap_or(0);
        }
        // the minima only decrease, so the sweeps end
        loop {
            let mut changed = false;
            for (&r, &c) in st.a_rows.iter().zip(st.a_cols) {
                let src = first.get(c).copied().unwrap_or(0);
                if let Some(dst) = first.get_mut(r)
                    && src < *dst
                {
                    *dst = src;
                    changed = true;
                }
            }
            if !changed {
                break;
            }
        }
        Some(Self {
            nx: st.nx,
            foh: hold == Hold::Foh,
            first,
        })
    }

    /// The first column of row `r` of the augmented state past the state
    /// column that can be nonzero.
    fn start(&self, r: usize) -> usize {
        1 + usize::from(self.first.get(r).copied().unwrap_or(0))
    }
}

/// Scratch of one model evaluation.
struct Eval<'a, F> {
    f: &'a mut [F],
    ds: &'a mut [F],
    xs: &'a mut [F],
    u: &'a mut [F],
    a: &'a mut [F],
    b: &'a mut [F],
}

struct Ctx<'s, 'a, F> {
    st: &'s Structure<'a>,
    pattern: &'s Pattern,
    u0: &'s [F],
    u1: &'s [F],
    s: F,
    w: usize,
}

impl<F: Float> Ctx<'_, '_, F> {
    /// Derivative of the augmented state `v` at interval fraction `sigma`,
    /// written into `dv` (see [`Dynamics::variational`] for what it holds
    /// on entry).
    fn derivative<D: Dynamics<F>>(
        &self,
        dynamics: &D,
        v: &[F],
        sigma: F,
        dv: &mut [F],
        e: &mut Eval<'_, F>,
    ) -> Result<(), DiscretizeError> {
        let w = self.w;
        let (lm, lp) = if self.pattern.foh {
            (F::ONE - sigma, sigma)
        } else {
            (F::ONE, F::ZERO)
        };
        for ((uj, &a), &b) in e.u.iter_mut().zip(self.u0).zip(self.u1) {
            *uj = lm * a + lp * b;
        }
        for (r, xr) in e.xs.iter_mut().enumerate() {
            *xr = v.get(r * w).copied().unwrap_or(F::ZERO);
        }
        if !dynamics.eval(e.xs, e.u, self.s, e.f, e.a, e.b, e.ds) {
            return Err(DiscretizeError::Dynamics);
        }
        let terms = Terms {
            f: e.f,
            a: e.a,
            b: e.b,
            ds: e.ds,
            lm,
            lp,
            foh: self.pattern.foh,
            st: self.st,
            pattern: self.pattern,
        };
        dynamics.variational(&terms, v, dv)
    }
}

impl<F: Float> Terms<'_, F> {
    /// The derivative of [`Dynamics::variational`] by a loop over the
    /// structure's entries: runs of up to four entries of one row of `A`
    /// go through one pass over the columns that can be nonzero.
    ///
    /// # Errors
    /// [`DiscretizeError::Length`] when a slice has the wrong length.
    pub fn generic(&self, v: &[F], dv: &mut [F]) -> Result<(), DiscretizeError> {
        let (nx, nu) = (self.st.nx, self.st.nu);
        let w = self.st.width();
        if v.len() != self.st.result_len() || dv.len() != v.len() {
            return Err(DiscretizeError::Length);
        }
        // the sums below start from zero
        dv.iter_mut().for_each(|e| *e = F::ZERO);
        // dv = A * v[:, 1..] + [f | 0 | B lm | B lp | ds]
        for (r, (&fr, &dr)) in self.f.iter().zip(self.ds.iter()).enumerate() {
            let Some(row) = dv.get_mut(r * w..(r + 1) * w) else {
                return Err(DiscretizeError::Length);
            };
            if let Some(x) = row.first_mut() {
                *x = fr;
            }
            if let Some(x) = row.last_mut() {
                *x = dr;
            }
        }
        // Row c is zero before start(c) >= start(r). Up to four consecutive
        // entries of one row go through one pass, in their order: the sums
        // start at zero, so they are never -0, and adding the zeros of the
        // rows that start later changes no bit.
        let (rows, cols, vals) = (self.st.a_rows, self.st.a_cols, self.a);
        let mut k = 0;
        while let Some(&r) = rows.get(k) {
            let m = rows
                .get(k..)
                .unwrap_or(&[])
                .iter()
                .take(4)
                .take_while(|&&x| x == r)
                .count();
            let (Some(cs), Some(vs)) = (cols.get(k..k + m), vals.get(k..k + m)) else {
                return Err(DiscretizeError::Length);
            };
            k += m;
            let start = cs.iter().map(|&c| self.pattern.start(c)).min().unwrap_or(1);
            let src = |c: usize| {
                v.get(c * w + start..(c + 1) * w)
                    .ok_or(DiscretizeError::Length)
            };
            let dst = dv
                .get_mut(r * w + start..(r + 1) * w)
                .ok_or(DiscretizeError::Length)?;
            match (cs, vs) {
                (&[c0], &[a0]) => {
                    for (d, &x0) in dst.iter_mut().zip(src(c0)?) {
                        *d += a0 * x0;
                    }
                }
                (&[c0, c1], &[a0, a1]) => {
                    for ((d, &x0), &x1) in dst.iter_mut().zip(src(c0)?).zip(src(c1)?) {
                        *d = *d + a0 * x0 + a1 * x1;
                    }
                }
                (&[c0, c1, c2], &[a0, a1, a2]) => {
                    let it = dst.iter_mut().zip(src(c0)?).zip(src(c1)?).zip(src(c2)?);
                    for (((d, &x0), &x1), &x2) in it {
                        *d = *d + a0 * x0 + a1 * x1 + a2 * x2;
                    }
                }
                (&[c0, c1, c2, c3], &[a0, a1, a2, a3]) => {
                    let it = dst
                        .iter_mut()
                        .zip(src(c0)?)
                        .zip(src(c1)?)
                        .zip(src(c2)?)
                        .zip(src(c3)?);
                    for ((((d, &x0), &x1), &x2), &x3) in it {
                        *d = *d + a0 * x0 + a1 * x1 + a2 * x2 + a3 * x3;
                    }
                }
                _ => return Err(DiscretizeError::Length),
            }
        }
        for ((&r, &c), &val) in self.st.b_rows.iter().zip(self.st.b_cols).zip(self.b.iter()) {
            if let Some(x) = dv.get_mut(r * w + 1 + nx + c) {
                *x += val * self.lm;
            }
            if self.foh
                && let Some(x) = dv.get_mut(r * w + 1 + nx + nu + c)
            {
                *x += val * self.lp;
            }
        }
        Ok(())
    }
}

/// The affine term `z = x(dtau) - Phi x0 - Bm u0 - Bp u1 - S s` of one
/// interval result (`out` of [`integrate`]), written into `z` (`nx` floats).
/// Returns false on wrong lengths.
pub fn affine_term<F: Float>(
    st: &Structure<'_>,
    result: &[F],
    x0: &[F],
    u0: &[F],
    u1: &[F],
    s: F,
    z: &mut [F],
) -> bool {
    let (nx, nu, w) = (st.nx, st.nu, st.width());
    if result.len() != st.result_len()
        || x0.len() != nx
        || u0.len() != nu
        || u1.len() != nu
        || z.len() != nx
    {
        return false;
    }
    for (r, zr) in z.iter_mut().enumerate() {
        let Some(row) = result.get(r * w..(r + 1) * w) else {
            return false;
        };
        let (Some(&xr), Some(&sr)) = (row.first(), row.last()) else {
            return false;
        };
        let mut acc = xr - sr * s;
        let cols = row.get(1..).unwrap_or(&[]);
        let (phi, rest) = cols.split_at(nx.min(cols.len()));
        let (bm, bp) = rest.split_at(nu.min(rest.len()));
        for (&m, &e) in phi.iter().zip(x0) {
            acc -= m * e;
        }
        for ((&m, &p), (&a, &b)) in bm.iter().zip(bp).zip(u0.iter().zip(u1)) {
            acc -= m * a + p * b;
        }
        *zr = acc;
    }
    true
}

#[cfg(test)]
mod tests {
    extern crate std;
    use super::*;
    use std::vec;
    use std::vec::Vec;

    /// `f_r = s * (sum over A entries (r, c) of alpha_k sin(x_c)
    /// + sum over B entries (r, j) of beta_k u_j)` with its exact Jacobians.
    struct Sines<'a> {
        st: Structure<'a>,
    }

    fn alpha(k: usize) -> f64 {
        0.7 - 0.13 * k as f64
    }

    fn beta(k: usize) -> f64 {
        0.4 + 0.21 * k as f64
    }

    impl Dynamics<f64> for Sines<'_> {
        fn eval(
            &self,
            x: &[f64],
            u: &[f64],
            s: f64,
            f: &mut [f64],
            a: &mut [f64],
            b: &mut [f64],
            ds: &mut [f64],
        ) -> bool {
            ds.iter_mut().for_each(|e| *e = 0.0);
            for (k, (&r, &c)) in self.st.a_rows.iter().zip(self.st.a_cols).enumerate() {
                ds[r] += alpha(k) * x[c].sin();
                a[k] = s * alpha(k) * x[c].cos();
            }
            for (k, (&r, &c)) in self.st.b_rows.iter().zip(self.st.b_cols).enumerate() {
                ds[r] += beta(k) * u[c];
                b[k] = s * beta(k);
            }
            for (fr, &dr) in f.iter_mut().zip(ds.iter()) {
                *fr = s * dr;
            }
            true
        }
    }

    /// The textbook form: RK4 on the dense augmented state, every product
    /// over every column.
    #[allow(clippy::too_many_arguments)]
    fn dense(
        st: &Structure<'_>,
        d: &Sines<'_>,
        hold: Hold,
        substeps: usize,
        dtau: f64,
        x0: &[f64],
        u0: &[f64],
        u1: &[f64],
        s: f64,
    ) -> Vec<f64> {
        let (nx, nu, w) = (st.nx, st.nu, st.width());
        let deriv = |v: &[f64], sigma: f64| {
            let (lm, lp) = match hold {
                Hold::Foh => (1.0 - sigma, sigma),
                Hold::Zoh => (1.0, 0.0),
            };
            let u: Vec<f64> = u0.iter().zip(u1).map(|(a, b)| lm * a + lp * b).collect();
            let x: Vec<f64> = (0..nx).map(|r| v[r * w]).collect();
            let (mut f, mut ds) = (vec![0.0; nx], vec![0.0; nx]);
            let mut a = vec![0.0; st.a_rows.len()];
            let mut b = vec![0.0; st.b_rows.len()];
            assert!(d.eval(&x, &u, s, &mut f, &mut a, &mut b, &mut ds));
            let mut dv = vec![0.0; nx * w];
            for r in 0..nx {
                dv[r * w] = f[r];
                dv[r * w + w - 1] = ds[r];
            }
            for (k, (&r, &c)) in st.a_rows.iter().zip(st.a_cols).enumerate() {
                for j in 1..w {
                    dv[r * w + j] += a[k] * v[c * w + j];
                }
            }
            for (k, (&r, &c)) in st.b_rows.iter().zip(st.b_cols).enumerate() {
                dv[r * w + 1 + nx + c] += b[k] * lm;
                dv[r * w + 1 + nx + nu + c] += b[k] * lp;
            }
            dv
        };
        let mut v = vec![0.0; nx * w];
        for r in 0..nx {
            v[r * w] = x0[r];
            v[r * w + 1 + r] = 1.0;
        }
        let h = dtau / substeps as f64;
        let sixth = 1.0 / 6.0;
        for step in 0..substeps {
            let (s0, ds) = (step as f64 / substeps as f64, 1.0 / substeps as f64);
            let comb = |v: &[f64], k: &[f64], c: f64| -> Vec<f64> {
                v.iter().zip(k).map(|(a, b)| a + c * b).collect()
            };
            let k1 = deriv(&v, s0);
            let k2 = deriv(&comb(&v, &k1, 0.5 * h), s0 + 0.5 * ds);
            let k3 = deriv(&comb(&v, &k2, 0.5 * h), s0 + 0.5 * ds);
            let k4 = deriv(&comb(&v, &k3, h), s0 + ds);
            for i in 0..v.len() {
                let mut acc = k1[i];
                acc += 2.0 * k2[i];
                acc += 2.0 * k3[i];
                acc += k4[i];
                v[i] += h * sixth * acc;
            }
        }
        v
    }

    fn check(st: &Structure<'_>, hold: Hold) {
        let d = Sines { st: *st };
        let (nx, nu) = (st.nx, st.nu);
        let x0: Vec<f64> = (0..nx).map(|i| 0.3 + 0.17 * i as f64).collect();
        let u0: Vec<f64> = (0..nu).map(|j| 1.0 - 0.4 * j as f64).collect();
        let u1: Vec<f64> = (0..nu).map(|j| -0.5 + 0.3 * j as f64).collect();
        let (dtau, s) = (0.25, 1.7);
        let mut scratch = vec![f64::NAN; st.scratch_len()];
        let mut out = vec![f64::NAN; st.result_len()];
        integrate(
            st,
            &d,
            hold,
            4,
            dtau,
            &x0,
            &u0,
            &u1,
            s,
            &mut scratch,
            &mut out,
        )
        .unwrap();
        let want = dense(st, &d, hold, 4, dtau, &x0, &u0, &u1, s);
        for (i, (o, w)) in out.iter().zip(&want).enumerate() {
            assert_eq!(o.to_bits(), w.to_bits(), "{hold:?} entry {i}: {o} vs {w}");
        }
        // the skipped entries are structural zeros, the others not all zero
        assert!(want.iter().filter(|e| **e != 0.0).count() > 2 * nx);
    }

    #[test]
    fn skipping_the_zero_columns_changes_no_bit() {
        // rows 0 to 2 reach state 0 (themselves or through A), rows 3 to
        // 5 only states 3 to 5
        // (row 2 has five consecutive entries, row 4 three)
        let a_rows = [0, 0, 1, 2, 2, 2, 2, 2, 3, 4, 4, 4, 5];
        let a_cols = [3, 4, 0, 2, 1, 0, 5, 4, 3, 5, 3, 4, 3];
        let b_rows = [3, 5, 1];
        let b_cols = [0, 1, 1];
        let st = Structure {
            nx: 6,
            nu: 2,
            a_rows: &a_rows,
            a_cols: &a_cols,
            b_rows: &b_rows,
            b_cols: &b_cols,
        };
        let p = Pattern::new(&st, Hold::Foh).unwrap();
        let starts: Vec<usize> = (0..6).map(|r| p.start(r)).collect();
        assert_eq!(starts, [1, 1, 1, 4, 4, 4]);
        check(&st, Hold::Foh);
        check(&st, Hold::Zoh);
    }

    #[test]
    fn rows_beyond_the_tracked_ones_are_dense() {
        // a chain r -> r + 1 across the tracked rows, a tracked row that
        // reaches an untracked one and untracked rows reaching back
        let n = TRACKED_ROWS + 6;
        let mut a_rows = vec![];
        let mut a_cols = vec![];
        for r in 10..30 {
            a_rows.push(r);
            a_cols.push(r + 1);
        }
        a_rows.extend([5, n - 1, n - 2]);
        a_cols.extend([n - 2, 12, n - 1]);
        let st = Structure {
            nx: n,
            nu: 1,
            a_rows: &a_rows,
            a_cols: &a_cols,
            b_rows: &[20, n - 1],
            b_cols: &[0, 0],
        };
        let p = Pattern::new(&st, Hold::Foh).unwrap();
        assert_eq!(
            [p.start(5), p.start(10), p.start(31), p.start(n - 1)],
            [1, 11, 32, 1]
        );
        check(&st, Hold::Foh);
        check(&st, Hold::Zoh);
    }
}
