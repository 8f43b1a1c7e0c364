//! Closed-form minimum snap / jerk: interpolation, boundary values, the
//! Euler-Lagrange continuity (orders up to 2D - 2 continuous at the
//! waypoints), stability over durations from 0.1 s to 100 s, and errors on
//! bad data.

#![allow(clippy::needless_range_loop)]

use solver_core::polynomial::{
    Basis, ClosedFormWorkspace, PiecewisePolynomial, PolyError, solve_closed_form,
};

const SEG: usize = 10;

fn waypoints() -> Vec<[f64; 3]> {
    (0..=SEG)
        .map(|k| {
            let t = k as f64;
            [
                5.0 * (0.7 * t).cos() + t,
                3.0 * (1.3 * t).sin(),
                2.0 + (0.4 * t * t).sin(),
            ]
        })
        .collect()
}

fn solve<const C: usize>(
    durations: [f64; SEG],
    wp: &[[f64; 3]],
    start: &[[f64; 3]],
    end: &[[f64; 3]],
) -> (PiecewisePolynomial<f64, SEG, C, 3>, f64) {
    let basis = Basis::<f64, C>::new().unwrap();
    let mut work = ClosedFormWorkspace::<f64, SEG, C, 3>::new();
    let mut poly = PiecewisePolynomial::new();
    let cost = solve_closed_form(&basis, &durations, wp, start, end, &mut work, &mut poly).unwrap();
    (poly, cost)
}

/// Largest jump of derivative `order` across the interior waypoints,
/// relative to the largest magnitude of that derivative on the two segments
/// that meet there (sampled densely).
fn max_relative_jump<const C: usize>(
    poly: &PiecewisePolynomial<f64, SEG, C, 3>,
    order: usize,
) -> f64 {
    let size = |i: usize| {
        (0..=200)
            .flat_map(|s| poly.evaluate_segment(i, s as f64 / 200.0, order).unwrap())
            .fold(1e-300f64, |m, v| m.max(v.abs()))
    };
    let mut worst: f64 = 0.0;
    for i in 0..SEG - 1 {
        let b = poly.evaluate_segment(i, 1.0, order).unwrap();
        let next = poly.evaluate_segment(i + 1, 0.0, order).unwrap();
        let scale = size(i).max(size(i + 1));
        for (x, y) in b.iter().zip(&next) {
            worst = worst.max((x - y).abs() / scale);
        }
    }
    worst
}

fn check_snap(durations: [f64; SEG], tol: [f64; 7]) {
    let wp = waypoints();
    let start = [[0.5, -0.2, 0.1], [0.0, 0.1, 0.0], [0.0, 0.0, 0.0]];
    let end = [[0.0; 3]; 3];
    let (poly, cost) = solve::<8>(durations, &wp, &start, &end);
    assert!(cost.is_finite() && cost > 0.0);
    // waypoints interpolated, boundary derivatives held
    // relative to the largest excursion of the segment (a 100 s segment
    // next to 0.1 s ones swings far out between its waypoints)
    let excursion = |i: usize| {
        (0..=100)
            .flat_map(|s| poly.evaluate_segment(i, s as f64 / 100.0, 0).unwrap())
            .fold(1.0f64, |m, v| m.max(v.abs()))
    };
    for (k, w) in wp.iter().enumerate() {
        for (i, tau) in [(k.wrapping_sub(1), 1.0), (k, 0.0)] {
            if i >= SEG {
                continue;
            }
            let p = poly.evaluate_segment(i, tau, 0).unwrap();
            let size = excursion(i);
            for (a, b) in p.iter().zip(w) {
                assert!(
                    (a - b).abs() < 1e-12 * size,
                    "waypoint {k}: {a} vs {b} (excursion {size:.3e})"
                );
            }
        }
    }
    for (j, s) in start.iter().enumerate() {
        let v = poly.evaluate_segment(0, 0.0, j + 1).unwrap();
        let e = poly.evaluate_segment(SEG - 1, 1.0, j + 1).unwrap();
        let size = (0..SEG)
            .flat_map(|i| poly.evaluate_segment(i, 0.0, j + 1).unwrap())
            .fold(1.0f64, |m, v| m.max(v.abs()));
        for a in 0..3 {
            assert!((v[a] - s[a]).abs() < 1e-9 * size, "start order {}", j + 1);
            assert!(
                (e[a] - end[j][a]).abs() < 1e-9 * size,
                "end order {}",
                j + 1
            );
        }
    }
    // orders 0..=6 continuous (0..=3 by construction, 4..=6 by optimality)
    for order in 0..=6 {
        let jump = max_relative_jump(&poly, order);
        println!("order {order}: relative jump {jump:.2e}");
        assert!(jump < tol[order], "order {order}: relative jump {jump:.3e}");
    }
    // order 7 is not continuous in general: the check can tell
    assert!(max_relative_jump(&poly, 7) > 1e-3);
}

#[test]
fn snap_is_continuous_to_order_six() {
    check_snap(
        [1.0, 1.5, 0.8, 2.0, 1.2, 0.9, 1.1, 1.7, 0.6, 1.3],
        [1e-9; 7],
    );
}

#[test]
fn stable_with_durations_from_a_tenth_to_a_hundred_seconds() {
    // neighbours 0.1 s and 100 s apart (ratio 1000), and every decade
    // between. Measured jumps, relative to the derivative's largest value on
    // the two segments: 2e-13 (orders 0, 1), 2e-12, 9e-10, 1.6e-7, 8.9e-5
    // and 7.0e-3 (orders 2..6, all at a 0.1 s / 100 s joint): on the 100 s
    // segment the normalized coefficients are of the size of its excursion,
    // so its high derivatives at the joint carry that rounding.
    check_snap(
        [0.1, 100.0, 0.1, 1.0, 10.0, 100.0, 0.3, 30.0, 0.1, 100.0],
        [1e-12, 1e-12, 1e-11, 1e-8, 1e-6, 1e-3, 1e-2],
    );
    check_snap([100.0; SEG], [1e-9; 7]);
    check_snap([0.1; SEG], [1e-9; 7]);
}

#[test]
fn jerk_is_continuous_to_order_four() {
    let wp = waypoints();
    let bc = [[0.0; 3]; 2];
    let (poly, _) = solve::<6>(
        [1.0, 2.0, 0.5, 1.0, 1.0, 3.0, 1.0, 0.7, 1.0, 1.0],
        &wp,
        &bc,
        &bc,
    );
    for order in 0..=4 {
        assert!(max_relative_jump(&poly, order) < 1e-9, "order {order}");
    }
    assert!(max_relative_jump(&poly, 5) > 1e-3);
}

#[test]
fn scaling_time_scales_the_derivatives() {
    // p_a(t) = p(t / a): derivative j scales by a^-j, the cost by a^(1 - 2r)
    let wp = waypoints();
    let bc = [[0.0; 3]; 3];
    let d = [1.0, 1.5, 0.8, 2.0, 1.2, 0.9, 1.1, 1.7, 0.6, 1.3];
    let (p1, c1) = solve::<8>(d, &wp, &bc, &bc);
    let a = 7.0;
    let (p2, c2) = solve::<8>(d.map(|t| t * a), &wp, &bc, &bc);
    assert!((c2 / c1 - a.powi(-7)).abs() < 1e-10 * a.powi(-7));
    for t in [0.3, 2.2, 5.5, 11.0] {
        for j in 0..8 {
            let x = p1.evaluate(t, j).unwrap();
            let y = p2.evaluate(t * a, j).unwrap();
            for k in 0..3 {
                let s = a.powi(-(j as i32));
                assert!((y[k] - x[k] * s).abs() < 1e-9 * (1.0 + x[k].abs()) * s);
            }
        }
    }
}

#[test]
fn bad_data_gives_errors() {
    let basis = Basis::<f64, 8>::new().unwrap();
    let mut work = ClosedFormWorkspace::<f64, SEG, 8, 3>::new();
    let mut poly = PiecewisePolynomial::new();
    let wp = waypoints();
    let bc = [[0.0; 3]; 3];
    let d = [1.0; SEG];
    let mut run = |d: [f64; SEG], wp: &[[f64; 3]], s: &[[f64; 3]]| {
        solve_closed_form(&basis, &d, wp, s, &bc, &mut work, &mut poly)
    };
    let mut bad = d;
    bad[3] = 0.0;
    assert_eq!(run(bad, &wp, &bc), Err(PolyError::InvalidDuration));
    bad[3] = -1.0;
    assert_eq!(run(bad, &wp, &bc), Err(PolyError::InvalidDuration));
    bad[3] = f64::NAN;
    assert_eq!(run(bad, &wp, &bc), Err(PolyError::InvalidDuration));
    bad[3] = f64::INFINITY;
    assert_eq!(run(bad, &wp, &bc), Err(PolyError::InvalidDuration));
    let mut w2 = wp.clone();
    w2[4][1] = f64::NAN;
    assert_eq!(run(d, &w2, &bc), Err(PolyError::NonFinite));
    assert_eq!(run(d, &wp[..SEG], &bc), Err(PolyError::Dimension));
    assert_eq!(run(d, &wp, &bc[..2]), Err(PolyError::Dimension));
    let mut s2 = bc;
    s2[0][0] = f64::INFINITY;
    assert_eq!(run(d, &wp, &s2), Err(PolyError::NonFinite));
    assert!(matches!(Basis::<f64, 7>::new(), Err(PolyError::Order)));
    assert_eq!(poly.evaluate(f64::NAN, 0), Err(PolyError::NonFinite));
    assert_eq!(poly.evaluate(1.0, 8), Err(PolyError::Order));
    assert_eq!(
        poly.evaluate_segment(SEG, 0.5, 0),
        Err(PolyError::Dimension)
    );
}

#[test]
fn single_precision_agrees() {
    let wp = waypoints();
    let bc = [[0.0; 3]; 3];
    let d = [1.0, 1.5, 0.8, 2.0, 1.2, 0.9, 1.1, 1.7, 0.6, 1.3];
    let (p64, _) = solve::<8>(d, &wp, &bc, &bc);
    let basis = Basis::<f32, 8>::new().unwrap();
    let mut work = ClosedFormWorkspace::<f32, SEG, 8, 3>::new();
    let mut p32 = PiecewisePolynomial::<f32, SEG, 8, 3>::new();
    let wp32: Vec<[f32; 3]> = wp.iter().map(|w| w.map(|v| v as f32)).collect();
    let bc32 = [[0.0f32; 3]; 3];
    solve_closed_form(
        &basis,
        &d.map(|v| v as f32),
        &wp32,
        &bc32,
        &bc32,
        &mut work,
        &mut p32,
    )
    .unwrap();
    for k in 0..200 {
        let t = k as f64 * 0.0655;
        let a = p64.evaluate(t, 0).unwrap();
        let b = p32.evaluate(t as f32, 0).unwrap();
        for i in 0..3 {
            assert!((a[i] - b[i] as f64).abs() < 1e-4 * (1.0 + a[i].abs()));
        }
    }
}
