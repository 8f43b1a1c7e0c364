//! Differential flatness of the quadrotor in position and yaw.
//!
//! Model (the race's): `m r'' = R f + m g` with the body force `f = [0, 0,
//! c]` along the body z axis, `R = [x_B y_B z_B]` body to inertial, unit
//! quaternion `[qw, qx, qy, qz]` with `q' = q * [0, w] / 2` (`w` the body
//! rates) and `J w' = tau - w x J w`.
//!
//! From the flat outputs: `t = m (r'' - g)`, `c = |t|`, `z_B = t / c`,
//! `x_C = [cos psi, sin psi, 0]`, `y_B = z_B x x_C / |z_B x x_C|`,
//! `x_B = y_B x z_B`. The body rates are the entries of `R' R'`:
//! `w = [z_B . y_B', x_B . z_B', y_B . x_B']`, and their derivatives follow
//! by differentiating once more. Every quantity is carried with its first
//! two time derivatives (from jerk and snap of the position and the first
//! two derivatives of yaw), so the map is exact, not differenced.

// Dense small-matrix loops index several arrays at once, as in the
// textbook algorithms.
#![allow(clippy::needless_range_loop)]

use crate::float::Float;

use super::{PiecewisePolynomial, PolyError};

/// Flat outputs at one instant.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct FlatOutput<F> {
    /// Position.
    pub position: [F; 3],
    /// Velocity.
    pub velocity: [F; 3],
    /// Acceleration.
    pub acceleration: [F; 3],
    /// Jerk.
    pub jerk: [F; 3],
    /// Snap.
    pub snap: [F; 3],
    /// Yaw angle (rad), the heading of the body x axis projected on the
    /// horizontal plane.
    pub yaw: F,
    /// Yaw rate.
    pub yaw_rate: F,
    /// Yaw acceleration.
    pub yaw_acceleration: F,
}

/// Mass, inertia and gravity of the vehicle.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Quadrotor<F> {
    /// Mass.
    pub mass: F,
    /// Inertia matrix in the body frame.
    pub inertia: [[F; 3]; 3],
    /// Gravity vector in the inertial frame (e.g. `[0, 0, -9.81]`).
    pub gravity: [F; 3],
}

/// State and inputs that realize a flat output.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct FlatState<F> {
    /// Position.
    pub position: [F; 3],
    /// Velocity.
    pub velocity: [F; 3],
    /// Unit quaternion `[qw, qx, qy, qz]`, body to inertial, `qw >= 0`.
    pub quaternion: [F; 4],
    /// Body rates.
    pub body_rates: [F; 3],
    /// Body angular accelerations.
    pub body_angular_acceleration: [F; 3],
    /// Collective thrust (force along the body z axis).
    pub thrust: F,
    /// Body torques `J w' + w x J w`.
    pub torque: [F; 3],
}

/// A 3-vector with its first two time derivatives.
#[derive(Clone, Copy, Debug)]
struct Jet3<F> {
    v: [F; 3],
    d1: [F; 3],
    d2: [F; 3],
}

fn dot<F: Float>(a: &[F; 3], b: &[F; 3]) -> F {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn cross<F: Float>(a: &[F; 3], b: &[F; 3]) -> [F; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn axpy<F: Float>(a: F, x: &[F; 3], y: &[F; 3]) -> [F; 3] {
    [a * x[0] + y[0], a * x[1] + y[1], a * x[2] + y[2]]
}

fn scale<F: Float>(a: F, x: &[F; 3]) -> [F; 3] {
    [a * x[0], a * x[1], a * x[2]]
}

impl<F: Float> Jet3<F> {
    fn cross(&self, o: &Self) -> Self {
        let two = F::from_f64(2.0);
        let d1a = cross(&self.d1, &o.v);
        let d1b = cross(&self.v, &o.d1);
        let d2a = cross(&self.d2, &o.v);
        let d2b = cross(&self.d1, &o.d1);
        let d2c = cross(&self.v, &o.d2);
        Jet3 {
            v: cross(&self.v, &o.v),
            d1: axpy(F::ONE, &d1a, &d1b),
            d2: axpy(F::ONE, &axpy(two, &d2b, &d2a), &d2c),
        }
    }

    /// The unit vector and its derivatives, `None` when the norm is below
    /// `tiny`.
    fn normalize(&self, tiny: F) -> Option<Self> {
        let n = dot(&self.v, &self.v).sqrt();
        if !(n > tiny) || !n.is_finite() {
            return None;
        }
        let n1 = dot(&self.v, &self.d1) / n;
        let n2 = (dot(&self.d1, &self.d1) + dot(&self.v, &self.d2) - n1 * n1) / n;
        let inv = F::ONE / n;
        let u = scale(inv, &self.v);
        // t = n u: t' = n' u + n u', t'' = n'' u + 2 n' u' + n u''
        let u1 = scale(inv, &axpy(-n1, &u, &self.d1));
        let two = F::from_f64(2.0);
        let u2 = scale(inv, &axpy(-n2, &u, &axpy(-two * n1, &u1, &self.d2)));
        Some(Jet3 {
            v: u,
            d1: u1,
            d2: u2,
        })
    }
}

/// Unit quaternion `[qw, qx, qy, qz]` (`qw >= 0`) of a rotation matrix
/// with columns `x, y, z` (Shepperd's method).
pub fn quaternion_from_axes<F: Float>(x: &[F; 3], y: &[F; 3], z: &[F; 3]) -> [F; 4] {
    // r[i][j]: row i, column j
    let r = [[x[0], y[0], z[0]], [x[1], y[1], z[1]], [x[2], y[2], z[2]]];
    let quarter = F::from_f64(0.25);
    let one = F::ONE;
    let two = F::from_f64(2.0);
    let tr = r[0][0] + r[1][1] + r[2][2];
    let q = if tr > r[0][0] && tr > r[1][1] && tr > r[2][2] {
        let s = (one + tr).sqrt() * two;
        [
            quarter * s,
            (r[2][1] - r[1][2]) / s,
            (r[0][2] - r[2][0]) / s,
            (r[1][0] - r[0][1]) / s,
        ]
    } else if r[0][0] >= r[1][1] && r[0][0] >= r[2][2] {
        let s = (one + r[0][0] - r[1][1] - r[2][2]).max(F::ZERO).sqrt() * two;
        [
            (r[2][1] - r[1][2]) / s,
            quarter * s,
            (r[0][1] + r[1][0]) / s,
            (r[0][2] + r[2][0]) / s,
        ]
    } else if r[1][1] >= r[2][2] {
        let s = (one + r[1][1] - r[0][0] - r[2][2]).max(F::ZERO).sqrt() * two;
        [
            (r[0][2] - r[2][0]) / s,
            (r[0][1] + r[1][0]) / s,
            quarter * s,
            (r[1][2] + r[2][1]) / s,
        ]
    } else {
        let s = (one + r[2][2] - r[0][0] - r[1][1]).max(F::ZERO).sqrt() * two;
        [
            (r[1][0] - r[0][1]) / s,
            (r[0][2] + r[2][0]) / s,
            (r[1][2] + r[2][1]) / s,
            quarter * s,
        ]
    };
    let n = (q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]).sqrt();
    let sign = if q[0] < F::ZERO { -one } else { one };
    let k = sign / n;
    [q[0] * k, q[1] * k, q[2] * k, q[3] * k]
}

/// The state and inputs of `vehicle` that fly the flat output `out`.
///
/// # Errors
/// [`PolyError::NonFinite`] for NaN/Inf data or a non-positive mass;
/// [`PolyError::Singularity`] when the thrust vanishes (free fall) or the
/// body z axis is parallel to the yaw direction.
pub fn flat_to_state<F: Float>(
    out: &FlatOutput<F>,
    vehicle: &Quadrotor<F>,
) -> Result<FlatState<F>, PolyError> {
    let vecs = [
        out.position,
        out.velocity,
        out.acceleration,
        out.jerk,
        out.snap,
        vehicle.gravity,
    ];
    let scalars = [out.yaw, out.yaw_rate, out.yaw_acceleration, vehicle.mass];
    if !vecs
        .iter()
        .flatten()
        .chain(scalars.iter())
        .all(|v| v.is_finite())
        || !vehicle.inertia.iter().flatten().all(|v| v.is_finite())
        || !(vehicle.mass > F::ZERO)
    {
        return Err(PolyError::NonFinite);
    }
    let m = vehicle.mass;
    let t = Jet3 {
        v: scale(m, &axpy(-F::ONE, &vehicle.gravity, &out.acceleration)),
        d1: scale(m, &out.jerk),
        d2: scale(m, &out.snap),
    };
    let g_scale = dot(&vehicle.gravity, &vehicle.gravity).sqrt().max(F::ONE) * m;
    let tiny = F::EPSILON.sqrt() * g_scale;
    let thrust = dot(&t.v, &t.v).sqrt();
    let zb = t.normalize(tiny).ok_or(PolyError::Singularity)?;
    let (s, c) = (out.yaw.sin(), out.yaw.cos());
    let (w1, w2) = (out.yaw_rate, out.yaw_acceleration);
    let xc = Jet3 {
        v: [c, s, F::ZERO],
        d1: [-s * w1, c * w1, F::ZERO],
        d2: [-s * w2 - c * w1 * w1, c * w2 - s * w1 * w1, F::ZERO],
    };
    let yb = zb
        .cross(&xc)
        .normalize(F::EPSILON.sqrt())
        .ok_or(PolyError::Singularity)?;
    let xb = yb.cross(&zb);
    let rates = [dot(&zb.v, &yb.d1), dot(&xb.v, &zb.d1), dot(&yb.v, &xb.d1)];
    let accel = [
        dot(&zb.d1, &yb.d1) + dot(&zb.v, &yb.d2),
        dot(&xb.d1, &zb.d1) + dot(&xb.v, &zb.d2),
        dot(&yb.d1, &xb.d1) + dot(&yb.v, &xb.d2),
    ];
    let jm = &vehicle.inertia;
    let jw = [
        dot(&jm[0], &rates),
        dot(&jm[1], &rates),
        dot(&jm[2], &rates),
    ];
    let gyro = cross(&rates, &jw);
    let torque = [
        dot(&jm[0], &accel) + gyro[0],
        dot(&jm[1], &accel) + gyro[1],
        dot(&jm[2], &accel) + gyro[2],
    ];
    Ok(FlatState {
        position: out.position,
        velocity: out.velocity,
        quaternion: quaternion_from_axes(&xb.v, &yb.v, &zb.v),
        body_rates: rates,
        body_angular_acceleration: accel,
        thrust,
        torque,
    })
}

/// The flat output of a 3-D trajectory at time `t` with a yaw given by
/// its value and first two derivatives.
///
/// # Errors
/// As [`PiecewisePolynomial::evaluate`]; [`PolyError::Order`] when the
/// polynomials have fewer than 5 coefficients (no snap).
pub fn flat_output<F: Float, const SEGMENTS: usize, const COEFFS: usize>(
    poly: &PiecewisePolynomial<F, SEGMENTS, COEFFS, 3>,
    t: F,
    yaw: [F; 3],
) -> Result<FlatOutput<F>, PolyError> {
    let (i, tau) = poly.locate(t)?;
    let e = |k: usize| -> Result<[F; 3], PolyError> {
        if k < COEFFS {
            poly.evaluate_segment(i, tau, k)
        } else {
            Ok([F::ZERO; 3])
        }
    };
    if COEFFS < 5 {
        return Err(PolyError::Order);
    }
    Ok(FlatOutput {
        position: e(0)?,
        velocity: e(1)?,
        acceleration: e(2)?,
        jerk: e(3)?,
        snap: e(4)?,
        yaw: yaw[0],
        yaw_rate: yaw[1],
        yaw_acceleration: yaw[2],
    })
}
