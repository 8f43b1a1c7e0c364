//! The flatness map inverted: integrating the 6-DoF rigid-body dynamics
//! with the thrust and torques it computes, from the flat initial state,
//! reproduces the polynomial path to integrator accuracy (fourth order).

#![allow(clippy::needless_range_loop)]

use solver_core::polynomial::flatness::{FlatState, Quadrotor, flat_output, flat_to_state};
use solver_core::polynomial::{
    Basis, ClosedFormWorkspace, PiecewisePolynomial, PolyError, solve_closed_form,
};

const SEG: usize = 4;

fn trajectory() -> PiecewisePolynomial<f64, SEG, 8, 3> {
    let wp = [
        [0.0, 0.0, 1.0],
        [2.0, 1.0, 2.0],
        [4.0, -1.0, 1.5],
        [5.0, 2.0, 3.0],
        [3.0, 3.0, 1.0],
    ];
    let start = [[0.0; 3]; 3];
    let end = [[0.5, 0.0, 0.0], [0.0; 3], [0.0; 3]];
    let basis = Basis::new().unwrap();
    let mut work = ClosedFormWorkspace::new();
    let mut poly = PiecewisePolynomial::new();
    solve_closed_form(
        &basis,
        &[1.5, 1.2, 1.8, 1.4],
        &wp,
        &start,
        &end,
        &mut work,
        &mut poly,
    )
    .unwrap();
    poly
}

/// Yaw and its first two derivatives.
fn yaw(t: f64) -> [f64; 3] {
    [
        0.4 * (0.8 * t).sin() + 0.1 * t,
        0.32 * (0.8 * t).cos() + 0.1,
        -0.256 * (0.8 * t).sin(),
    ]
}

fn vehicle() -> Quadrotor<f64> {
    Quadrotor {
        mass: 1.3,
        inertia: [[0.02, 0.001, 0.0], [0.001, 0.03, 0.002], [0.0, 0.002, 0.05]],
        gravity: [0.0, 0.0, -9.81],
    }
}

fn state_at(poly: &PiecewisePolynomial<f64, SEG, 8, 3>, t: f64) -> FlatState<f64> {
    flat_to_state(&flat_output(poly, t, yaw(t)).unwrap(), &vehicle()).unwrap()
}

fn dcm(q: &[f64]) -> [[f64; 3]; 3] {
    let (w, x, y, z) = (q[0], q[1], q[2], q[3]);
    [
        [
            1.0 - 2.0 * (y * y + z * z),
            2.0 * (x * y - w * z),
            2.0 * (x * z + w * y),
        ],
        [
            2.0 * (x * y + w * z),
            1.0 - 2.0 * (x * x + z * z),
            2.0 * (y * z - w * x),
        ],
        [
            2.0 * (x * z - w * y),
            2.0 * (y * z + w * x),
            1.0 - 2.0 * (x * x + y * y),
        ],
    ]
}

fn inv3(m: &[[f64; 3]; 3]) -> [[f64; 3]; 3] {
    let det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
        - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
        + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
    let mut r = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            let (a, b) = ((j + 1) % 3, (j + 2) % 3);
            let (c, d) = ((i + 1) % 3, (i + 2) % 3);
            r[i][j] = (m[a][c] * m[b][d] - m[a][d] * m[b][c]) / det;
        }
    }
    r
}

/// Rigid-body dynamics, state [r, v, q, w] (13), inputs thrust and torque.
fn rhs(x: &[f64; 13], thrust: f64, tau: &[f64; 3], out: &mut [f64; 13]) {
    let veh = vehicle();
    let r = dcm(&x[6..10]);
    for i in 0..3 {
        out[i] = x[3 + i];
        out[3 + i] = r[i][2] * thrust / veh.mass + veh.gravity[i];
    }
    let (q, w) = (&x[6..10], &x[10..13]);
    out[6] = -0.5 * (q[1] * w[0] + q[2] * w[1] + q[3] * w[2]);
    out[7] = 0.5 * (q[0] * w[0] + q[2] * w[2] - q[3] * w[1]);
    out[8] = 0.5 * (q[0] * w[1] + q[3] * w[0] - q[1] * w[2]);
    out[9] = 0.5 * (q[0] * w[2] + q[1] * w[1] - q[2] * w[0]);
    let j = veh.inertia;
    let jw = [0, 1, 2].map(|i| j[i][0] * w[0] + j[i][1] * w[1] + j[i][2] * w[2]);
    let gyro = [
        w[1] * jw[2] - w[2] * jw[1],
        w[2] * jw[0] - w[0] * jw[2],
        w[0] * jw[1] - w[1] * jw[0],
    ];
    let ji = inv3(&j);
    for i in 0..3 {
        out[10 + i] = (0..3).map(|k| ji[i][k] * (tau[k] - gyro[k])).sum();
    }
}

/// Integrates with RK4 at `steps` steps over the trajectory; returns the
/// largest position and attitude errors against the polynomial.
fn integrate(poly: &PiecewisePolynomial<f64, SEG, 8, 3>, steps: usize) -> (f64, f64) {
    let tf = poly.total_duration();
    let h = tf / steps as f64;
    let s0 = state_at(poly, 0.0);
    let mut x = [0.0; 13];
    x[0..3].copy_from_slice(&s0.position);
    x[3..6].copy_from_slice(&s0.velocity);
    x[6..10].copy_from_slice(&s0.quaternion);
    x[10..13].copy_from_slice(&s0.body_rates);
    let (mut pos_err, mut att_err) = (0.0f64, 0.0f64);
    let f = |t: f64, x: &[f64; 13]| {
        let s = state_at(poly, t);
        let mut o = [0.0; 13];
        rhs(x, s.thrust, &s.torque, &mut o);
        o
    };
    for k in 0..steps {
        let t = k as f64 * h;
        let k1 = f(t, &x);
        let x2: [f64; 13] = std::array::from_fn(|i| x[i] + 0.5 * h * k1[i]);
        let k2 = f(t + 0.5 * h, &x2);
        let x3: [f64; 13] = std::array::from_fn(|i| x[i] + 0.5 * h * k2[i]);
        let k3 = f(t + 0.5 * h, &x3);
        let x4: [f64; 13] = std::array::from_fn(|i| x[i] + h * k3[i]);
        let k4 = f(t + h, &x4);
        for i in 0..13 {
            x[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        }
        let s = state_at(poly, t + h);
        for i in 0..3 {
            pos_err = pos_err.max((x[i] - s.position[i]).abs());
        }
        // attitude error: twice the vector part of conj(q_flat) * q
        let (a, b) = (s.quaternion, &x[6..10]);
        let v = [
            a[0] * b[1] - a[1] * b[0] - (a[2] * b[3] - a[3] * b[2]),
            a[0] * b[2] - a[2] * b[0] - (a[3] * b[1] - a[1] * b[3]),
            a[0] * b[3] - a[3] * b[0] - (a[1] * b[2] - a[2] * b[1]),
        ];
        att_err = att_err.max(2.0 * v.iter().map(|c| c * c).sum::<f64>().sqrt());
    }
    (pos_err, att_err)
}

#[test]
fn integrating_the_flat_inputs_reproduces_the_path() {
    let poly = trajectory();
    // the path is not trivial: attitude and rates vary
    let mut max_tilt = 0.0f64;
    for k in 0..100 {
        let s = state_at(&poly, k as f64 * poly.total_duration() / 100.0);
        let tilt = 2.0
            * (s.quaternion[1].powi(2) + s.quaternion[2].powi(2))
                .sqrt()
                .asin();
        max_tilt = max_tilt.max(tilt);
        let n: f64 = s.quaternion.iter().map(|v| v * v).sum();
        assert!((n - 1.0).abs() < 1e-14 && s.quaternion[0] >= 0.0);
    }
    assert!(max_tilt > 0.2, "tilt {max_tilt}");
    let (p1, a1) = integrate(&poly, 1000);
    let (p2, a2) = integrate(&poly, 2000);
    println!("1000 steps: position {p1:.3e} m, attitude {a1:.3e} rad; 2000: {p2:.3e}, {a2:.3e}");
    assert!(
        p2 < 1e-7 && a2 < 1e-8,
        "position {p2:.3e}, attitude {a2:.3e}"
    );
    // fourth order: halving the step divides the errors by about 16
    assert!(
        p1 / p2 > 12.0 && p1 / p2 < 20.0,
        "position ratio {}",
        p1 / p2
    );
    assert!(
        a1 / a2 > 12.0 && a1 / a2 < 20.0,
        "attitude ratio {}",
        a1 / a2
    );
}

#[test]
fn rates_and_torques_match_finite_differences() {
    let poly = trajectory();
    let h = 1e-5;
    for t in [0.3, 1.7, 2.9, 4.4, 5.5] {
        let (a, b, c) = (
            state_at(&poly, t - h),
            state_at(&poly, t),
            state_at(&poly, t + h),
        );
        // q' = q * [0, w] / 2
        let q = b.quaternion;
        let dq: Vec<f64> = (0..4)
            .map(|i| (c.quaternion[i] - a.quaternion[i]) / (2.0 * h))
            .collect();
        let w = b.body_rates;
        let expect = [
            -0.5 * (q[1] * w[0] + q[2] * w[1] + q[3] * w[2]),
            0.5 * (q[0] * w[0] + q[2] * w[2] - q[3] * w[1]),
            0.5 * (q[0] * w[1] + q[3] * w[0] - q[1] * w[2]),
            0.5 * (q[0] * w[2] + q[1] * w[1] - q[2] * w[0]),
        ];
        for i in 0..4 {
            assert!(
                (dq[i] - expect[i]).abs() < 1e-7,
                "t {t}: q'[{i}] {} vs {}",
                dq[i],
                expect[i]
            );
        }
        for i in 0..3 {
            let dw = (c.body_rates[i] - a.body_rates[i]) / (2.0 * h);
            assert!((dw - b.body_angular_acceleration[i]).abs() < 1e-6);
        }
    }
}

#[test]
fn singular_outputs_give_errors() {
    let veh = vehicle();
    let mut out = flat_output(&trajectory(), 1.0, [0.0; 3]).unwrap();
    // free fall: zero thrust
    out.acceleration = veh.gravity;
    assert_eq!(flat_to_state(&out, &veh), Err(PolyError::Singularity));
    out.acceleration = [f64::NAN, 0.0, 0.0];
    assert_eq!(flat_to_state(&out, &veh), Err(PolyError::NonFinite));
    // body z along the heading direction
    out.acceleration = [100.0, 0.0, -9.81];
    assert_eq!(flat_to_state(&out, &veh), Err(PolyError::Singularity));
    let bad = Quadrotor { mass: 0.0, ..veh };
    out.acceleration = [0.0; 3];
    assert_eq!(flat_to_state(&out, &bad), Err(PolyError::NonFinite));
}
