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
//! walk the generated sparsity tables.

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
    let h = dtau / F::from_usize(substeps);
    let half = F::from_f64(0.5);
    let two = F::ONE + F::ONE;
    let sixth = F::ONE / F::from_f64(6.0);
    let steps = F::from_usize(substeps);
    let ctx = Ctx {
        st,
        hold,
        u0,
        u1,
        s,
        w,
    };
    for step in 0..substeps {
        let sigma0 = F::from_usize(step) / steps;
        let dsig = F::ONE / steps;
        // k1 at sigma0
        ctx.derivative(dynamics, v, sigma0, k, f, ds, xs, u, a, b)?;
        for (((ac, st), &vi), &ki) in acc
            .iter_mut()
            .zip(stage.iter_mut())
            .zip(v.iter())
            .zip(k.iter())
        {
            *ac = ki;
            *st = vi + half * h * ki;
        }
        // k2 at the midpoint
        let mid = sigma0 + half * dsig;
        ctx.derivative(dynamics, stage, mid, k, f, ds, xs, u, a, b)?;
        for (((ac, st), &vi), &ki) in acc
            .iter_mut()
            .zip(stage.iter_mut())
            .zip(v.iter())
            .zip(k.iter())
        {
            *ac += two * ki;
            *st = vi + half * h * ki;
        }
        // k3 at the midpoint
        ctx.derivative(dynamics, stage, mid, k, f, ds, xs, u, a, b)?;
        for (((ac, st), &vi), &ki) in acc
            .iter_mut()
            .zip(stage.iter_mut())
            .zip(v.iter())
            .zip(k.iter())
        {
            *ac += two * ki;
            *st = vi + h * ki;
        }
        // k4 at the end
        ctx.derivative(dynamics, stage, sigma0 + dsig, k, f, ds, xs, u, a, b)?;
        for ((ac, vi), &ki) in acc.iter_mut().zip(v.iter_mut()).zip(k.iter()) {
            *ac += ki;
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

struct Ctx<'s, 'a, F> {
    st: &'s Structure<'a>,
    hold: Hold,
    u0: &'s [F],
    u1: &'s [F],
    s: F,
    w: usize,
}

impl<F: Float> Ctx<'_, '_, F> {
    /// Derivative of the augmented state `v` at interval fraction `sigma`.
    #[allow(clippy::too_many_arguments)]
    fn derivative<D: Dynamics<F>>(
        &self,
        dynamics: &D,
        v: &[F],
        sigma: F,
        dv: &mut [F],
        f: &mut [F],
        ds: &mut [F],
        xs: &mut [F],
        u: &mut [F],
        a: &mut [F],
        b: &mut [F],
    ) -> Result<(), DiscretizeError> {
        let (nx, nu, w) = (self.st.nx, self.st.nu, self.w);
        let (lm, lp) = match self.hold {
            Hold::Foh => (F::ONE - sigma, sigma),
            Hold::Zoh => (F::ONE, F::ZERO),
        };
        for ((uj, &a), &b) in u.iter_mut().zip(self.u0).zip(self.u1) {
            *uj = lm * a + lp * b;
        }
        for (r, xr) in xs.iter_mut().enumerate() {
            *xr = v.get(r * w).copied().unwrap_or(F::ZERO);
        }
        if !dynamics.eval(xs, u, self.s, f, a, b, ds) {
            return Err(DiscretizeError::Dynamics);
        }
        // dv = A * v[:, 1..] + [f | 0 | B lm | B lp | ds]
        for (r, (&fr, &dr)) in f.iter().zip(ds.iter()).enumerate() {
            let Some(row) = dv.get_mut(r * w..(r + 1) * w) else {
                return Err(DiscretizeError::Length);
            };
            row.iter_mut().for_each(|e| *e = F::ZERO);
            if let Some(e) = row.first_mut() {
                *e = fr;
            }
            if let Some(e) = row.last_mut() {
                *e = dr;
            }
        }
        for ((&r, &c), &val) in self.st.a_rows.iter().zip(self.st.a_cols).zip(a.iter()) {
            let (Some(dst), Some(src)) = (
                dv.get_mut(r * w + 1..(r + 1) * w),
                v.get(c * w + 1..(c + 1) * w),
            ) else {
                return Err(DiscretizeError::Length);
            };
            for (d, &e) in dst.iter_mut().zip(src) {
                *d += val * e;
            }
        }
        for ((&r, &c), &val) in self.st.b_rows.iter().zip(self.st.b_cols).zip(b.iter()) {
            if let Some(e) = dv.get_mut(r * w + 1 + nx + c) {
                *e += val * lm;
            }
            if let Some(e) = dv.get_mut(r * w + 1 + nx + nu + c) {
                *e += val * lp;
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
