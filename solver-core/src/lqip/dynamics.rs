//! The products with the dynamics matrices `A` and `B` that the method
//! uses, behind one trait: [`Dense`] forms them from the model's arrays at
//! run time; a generated crate implements them as straight-line code over
//! the nonzeros of its fixed `A` and `B`.

use super::{Model, axpy, mul_rows};
use crate::float::Float;

/// The products with `A` (`NX x NX`) and `B` (`NX x NU`) of one model.
///
/// Every method is a pure function of its argument and of the matrices
/// fixed by [`Dynamics::prepare`]; the Riccati recursion and the residuals
/// call nothing else that touches `A` or `B`.
pub trait Dynamics<T: Float, const NX: usize, const NU: usize> {
    /// Takes `A` and `B` from `model` (or checks them against fixed
    /// ones). False when these products are not those of `model`'s `A`
    /// and `B`; the solve then ends [`super::Status::InvalidInput`].
    fn prepare(&mut self, model: &Model<T, NX, NU>) -> bool;

    /// `A x`.
    fn a_x(&self, x: &[T; NX]) -> [T; NX];

    /// `A' v`.
    fn at_x(&self, v: &[T; NX]) -> [T; NX];

    /// `B u`.
    fn b_u(&self, u: &[T; NU]) -> [T; NX];

    /// `B' v`.
    fn bt_x(&self, v: &[T; NX]) -> [T; NU];

    /// `B' M` (rows of the `NU x NX` result).
    fn bt_m(&self, m: &[[T; NX]; NX]) -> [[T; NX]; NU];

    /// `M B` for an `NU x NX` matrix `M`.
    fn m_b(&self, m: &[[T; NX]; NU]) -> [[T; NU]; NU];

    /// `out = A' S A` for a symmetric `S` (both triangles written).
    fn at_s_a(&self, s: &[[T; NX]; NX], out: &mut [[T; NX]; NX]);
}

/// The products formed from the model's dense arrays (copied by
/// [`Dynamics::prepare`] at the start of every solve); exact zeros of `A`
/// are skipped in `A' S A`.
#[derive(Clone, Copy, Debug)]
pub struct Dense<T, const NX: usize, const NU: usize> {
    a: [[T; NX]; NX],
    at: [[T; NX]; NX],
    b: [[T; NU]; NX],
    bt: [[T; NX]; NU],
}

impl<T: Float, const NX: usize, const NU: usize> Dense<T, NX, NU> {
    /// Zero matrices, replaced by the first [`Dynamics::prepare`].
    pub const ZERO: Self = Dense {
        a: [[T::ZERO; NX]; NX],
        at: [[T::ZERO; NX]; NX],
        b: [[T::ZERO; NU]; NX],
        bt: [[T::ZERO; NX]; NU],
    };
}

/// `out = A' M` with `at = A'`, skipping exact zeros of `A'`.
#[inline(always)]
fn at_times<T: Float, const NX: usize, const C: usize>(
    at: &[[T; NX]; NX],
    m: &[[T; C]; NX],
    out: &mut [[T; C]; NX],
) {
    for (out_row, at_row) in out.iter_mut().zip(at) {
        *out_row = [T::ZERO; C];
        for (a, m_row) in at_row.iter().zip(m) {
            if *a != T::ZERO {
                axpy(out_row, *a, m_row);
            }
        }
    }
}

impl<T: Float, const NX: usize, const NU: usize> Dynamics<T, NX, NU> for Dense<T, NX, NU> {
    fn prepare(&mut self, model: &Model<T, NX, NU>) -> bool {
        self.a = model.a;
        self.at = super::transpose(&model.a);
        self.b = model.b;
        self.bt = super::transpose(&model.b);
        true
    }

    #[inline(always)]
    fn a_x(&self, x: &[T; NX]) -> [T; NX] {
        mul_rows(&self.at, x)
    }

    #[inline(always)]
    fn at_x(&self, v: &[T; NX]) -> [T; NX] {
        mul_rows(&self.a, v)
    }

    #[inline(always)]
    fn b_u(&self, u: &[T; NU]) -> [T; NX] {
        mul_rows(&self.bt, u)
    }

    #[inline(always)]
    fn bt_x(&self, v: &[T; NX]) -> [T; NU] {
        mul_rows(&self.b, v)
    }

    #[inline(always)]
    fn bt_m(&self, m: &[[T; NX]; NX]) -> [[T; NX]; NU] {
        let mut out = [[T::ZERO; NX]; NU];
        for (out_row, bt_row) in out.iter_mut().zip(&self.bt) {
            for (b, m_row) in bt_row.iter().zip(m) {
                axpy(out_row, *b, m_row);
            }
        }
        out
    }

    #[inline(always)]
    fn m_b(&self, m: &[[T; NX]; NU]) -> [[T; NU]; NU] {
        let mut out = [[T::ZERO; NU]; NU];
        for (out_row, m_row) in out.iter_mut().zip(m) {
            *out_row = mul_rows(&self.b, m_row);
        }
        out
    }

    fn at_s_a(&self, s: &[[T; NX]; NX], out: &mut [[T; NX]; NX]) {
        // A'S, transposed to S A (S symmetric), then A'(S A)
        let mut ats = [[T::ZERO; NX]; NX];
        at_times(&self.at, s, &mut ats);
        let mut sa = [[T::ZERO; NX]; NX];
        for (i, row) in ats.iter().enumerate() {
            for (j, v) in row.iter().enumerate() {
                sa[j][i] = *v;
            }
        }
        at_times(&self.at, &sa, out);
    }
}
