//! Storage and evaluation of a piecewise polynomial in normalized time.

// Dense small-matrix loops index several arrays at once, as in the
// textbook algorithms.
#![allow(clippy::needless_range_loop)]

use crate::float::Float;

use super::PolyError;
use super::basis::{falling, powi};

/// `SEGMENTS` polynomials of `COEFFS` coefficients in `DIM` axes, each in
/// its normalized time `tau = (t - t_i) / T_i`.
#[derive(Clone, Copy, Debug)]
pub struct PiecewisePolynomial<F, const SEGMENTS: usize, const COEFFS: usize, const DIM: usize> {
    durations: [F; SEGMENTS],
    coeffs: [[[F; COEFFS]; DIM]; SEGMENTS],
}

impl<F: Float, const SEGMENTS: usize, const COEFFS: usize, const DIM: usize> Default
    for PiecewisePolynomial<F, SEGMENTS, COEFFS, DIM>
{
    fn default() -> Self {
        Self::new()
    }
}

impl<F: Float, const SEGMENTS: usize, const COEFFS: usize, const DIM: usize>
    PiecewisePolynomial<F, SEGMENTS, COEFFS, DIM>
{
    /// All coefficients zero, all durations one.
    pub const fn new() -> Self {
        PiecewisePolynomial {
            durations: [F::ONE; SEGMENTS],
            coeffs: [[[F::ZERO; COEFFS]; DIM]; SEGMENTS],
        }
    }

    /// A trajectory from its durations and normalized coefficients
    /// (`coeffs[segment][axis][k]` multiplies `tau^k`).
    ///
    /// # Errors
    /// [`PolyError::InvalidDuration`] for a non-positive or non-finite
    /// duration, [`PolyError::NonFinite`] for a non-finite coefficient.
    pub fn from_coefficients(
        durations: [F; SEGMENTS],
        coeffs: [[[F; COEFFS]; DIM]; SEGMENTS],
    ) -> Result<Self, PolyError> {
        check_durations(&durations)?;
        if !coeffs.iter().flatten().flatten().all(|c| c.is_finite()) {
            return Err(PolyError::NonFinite);
        }
        Ok(PiecewisePolynomial { durations, coeffs })
    }

    pub(crate) fn set(&mut self, durations: [F; SEGMENTS], coeffs: [[[F; COEFFS]; DIM]; SEGMENTS]) {
        self.durations = durations;
        self.coeffs = coeffs;
    }

    /// Segment durations.
    pub fn durations(&self) -> &[F; SEGMENTS] {
        &self.durations
    }

    /// Normalized coefficients, `[segment][axis][power]`.
    pub fn coefficients(&self) -> &[[[F; COEFFS]; DIM]; SEGMENTS] {
        &self.coeffs
    }

    /// Sum of the durations.
    pub fn total_duration(&self) -> F {
        let mut t = F::ZERO;
        for &d in &self.durations {
            t += d;
        }
        t
    }

    /// Start time of every segment.
    pub fn start_times(&self) -> [F; SEGMENTS] {
        let mut s = [F::ZERO; SEGMENTS];
        let mut t = F::ZERO;
        for (si, &d) in s.iter_mut().zip(&self.durations) {
            *si = t;
            t += d;
        }
        s
    }

    /// The segment containing time `t` and the normalized time in it;
    /// times before the start or after the end are clamped to the ends.
    ///
    /// # Errors
    /// [`PolyError::NonFinite`] for a NaN or infinite `t`;
    /// [`PolyError::Dimension`] when `SEGMENTS` is zero.
    pub fn locate(&self, t: F) -> Result<(usize, F), PolyError> {
        if !t.is_finite() {
            return Err(PolyError::NonFinite);
        }
        if SEGMENTS == 0 {
            return Err(PolyError::Dimension);
        }
        let mut start = F::ZERO;
        for (i, &d) in self.durations.iter().enumerate() {
            if t < start + d || i + 1 == SEGMENTS {
                let tau = ((t - start) / d).max(F::ZERO).min(F::ONE);
                return Ok((i, tau));
            }
            start += d;
        }
        Err(PolyError::Dimension)
    }

    /// Derivative of order `order` (0: position) in physical time of
    /// segment `segment` at normalized time `tau`.
    ///
    /// # Errors
    /// [`PolyError::Order`] for `order >= COEFFS`, [`PolyError::Dimension`]
    /// for a segment out of range, [`PolyError::NonFinite`] for `tau`.
    pub fn evaluate_segment(
        &self,
        segment: usize,
        tau: F,
        order: usize,
    ) -> Result<[F; DIM], PolyError> {
        if order >= COEFFS {
            return Err(PolyError::Order);
        }
        if !tau.is_finite() {
            return Err(PolyError::NonFinite);
        }
        let (Some(c), Some(&dur)) = (self.coeffs.get(segment), self.durations.get(segment)) else {
            return Err(PolyError::Dimension);
        };
        let scale = powi(F::ONE / dur, order);
        let mut out = [F::ZERO; DIM];
        for (o, ca) in out.iter_mut().zip(c.iter()) {
            let mut acc = F::ZERO;
            for k in (order..COEFFS).rev() {
                acc = acc * tau + falling::<F>(k, order) * ca[k];
            }
            *o = acc * scale;
        }
        Ok(out)
    }

    /// Derivative of order `order` at time `t` (clamped to the trajectory).
    ///
    /// # Errors
    /// As [`Self::locate`] and [`Self::evaluate_segment`].
    pub fn evaluate(&self, t: F, order: usize) -> Result<[F; DIM], PolyError> {
        let (i, tau) = self.locate(t)?;
        self.evaluate_segment(i, tau, order)
    }

    /// Derivatives of orders `0..K` at time `t`.
    ///
    /// # Errors
    /// As [`Self::evaluate`] (`K > COEFFS` gives [`PolyError::Order`]).
    pub fn derivatives<const K: usize>(&self, t: F) -> Result<[[F; DIM]; K], PolyError> {
        let (i, tau) = self.locate(t)?;
        let mut out = [[F::ZERO; DIM]; K];
        for (j, o) in out.iter_mut().enumerate() {
            *o = self.evaluate_segment(i, tau, j)?;
        }
        Ok(out)
    }
}

/// Every duration finite and positive.
pub(crate) fn check_durations<F: Float>(durations: &[F]) -> Result<(), PolyError> {
    if durations.iter().all(|&d| d.is_finite() && d > F::ZERO) {
        Ok(())
    } else {
        Err(PolyError::InvalidDuration)
    }
}
