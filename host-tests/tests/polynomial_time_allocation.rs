//! Time allocation: the analytic duration gradient against finite
//! differences of the closed form, monotone decrease of the cost, and a
//! stationary point at the end.

use solver_core::polynomial::time_alloc::{AllocationStatus, TimeAllocation, allocate_time};
use solver_core::polynomial::{
    Basis, ClosedFormWorkspace, PiecewisePolynomial, PolyError, solve_closed_form,
};

const SEG: usize = 6;

fn waypoints() -> Vec<[f64; 3]> {
    vec![
        [0.0, 0.0, 1.0],
        [4.0, 1.0, 2.0],
        [5.0, 5.0, 1.5],
        [1.0, 6.0, 3.0],
        [-3.0, 3.0, 1.0],
        [-2.0, -2.0, 2.0],
        [0.0, 0.0, 1.0],
    ]
}

/// `f(T) = J*(T) + k sum T` from the closed form alone.
fn total(d: &[f64; SEG], k: f64) -> f64 {
    let basis = Basis::<f64, 8>::new().unwrap();
    let mut work = ClosedFormWorkspace::<f64, SEG, 8, 3>::new();
    let mut poly = PiecewisePolynomial::new();
    let bc = [[0.0; 3]; 3];
    let j = solve_closed_form(&basis, d, &waypoints(), &bc, &bc, &mut work, &mut poly).unwrap();
    j + k * d.iter().sum::<f64>()
}

/// Central differences of `total` in each duration, Richardson-extrapolated
/// (truncation error of order h^4).
fn fd_gradient(d: &[f64; SEG], k: f64) -> [f64; SEG] {
    let central = |i: usize, h: f64| {
        let (mut a, mut b) = (*d, *d);
        a[i] += h;
        b[i] -= h;
        (total(&a, k) - total(&b, k)) / (2.0 * h)
    };
    std::array::from_fn(|i| {
        let h = 1e-3 * d[i];
        (4.0 * central(i, 0.5 * h) - central(i, h)) / 3.0
    })
}

#[test]
fn analytic_duration_gradient_matches_finite_differences() {
    let basis = Basis::<f64, 8>::new().unwrap();
    let mut work = ClosedFormWorkspace::<f64, SEG, 8, 3>::new();
    let mut poly = PiecewisePolynomial::new();
    let bc = [[0.0; 3]; 3];
    for d in [
        [1.0, 2.0, 0.5, 1.5, 3.0, 0.8],
        [0.2, 10.0, 1.0, 0.3, 5.0, 40.0],
    ] {
        solve_closed_form(&basis, &d, &waypoints(), &bc, &bc, &mut work, &mut poly).unwrap();
        let mut g = [0.0; SEG];
        work.cost_and_gradient(&basis, &d, &mut g);
        let fd = fd_gradient(&d, 0.0);
        for i in 0..SEG {
            let rel = (g[i] - fd[i]).abs() / fd[i].abs().max(1e-12);
            assert!(
                rel < 1e-6,
                "segment {i}: analytic {} vs fd {} ({rel:.2e})",
                g[i],
                fd[i]
            );
        }
    }
}

#[test]
fn cost_decreases_to_a_stationary_point() {
    let basis = Basis::<f64, 8>::new().unwrap();
    let mut work = ClosedFormWorkspace::<f64, SEG, 8, 3>::new();
    let mut poly = PiecewisePolynomial::new();
    let bc = [[0.0; 3]; 3];
    let k = 50.0;
    let mut d = [1.0; SEG];
    let settings = TimeAllocation {
        time_weight: k,
        ..TimeAllocation::default()
    };
    let mut trace = [f64::NAN; 501];
    let rep = allocate_time(
        &basis,
        &mut d,
        &waypoints(),
        &bc,
        &bc,
        &settings,
        &mut work,
        &mut poly,
        &mut trace,
    )
    .unwrap();
    println!("{rep:?}, durations {d:?}, start cost {}", trace[0]);
    assert_eq!(rep.status, AllocationStatus::Converged);
    assert!(rep.steps > 3);
    for w in trace[..=rep.steps].windows(2) {
        assert!(w[1] <= w[0], "cost rose: {} -> {}", w[0], w[1]);
    }
    assert!(rep.cost < 0.5 * trace[0]);
    assert!((rep.cost - total(&d, k)).abs() < 1e-12 * rep.cost);
    // stationary: finite differences of the closed form vanish relative to
    // the two terms they balance (k and dJ/dT)
    let fd = fd_gradient(&d, k);
    for i in 0..SEG {
        assert!(d[i] > settings.min_duration);
        assert!(fd[i].abs() < 1e-5 * k, "segment {i}: df/dT = {}", fd[i]);
    }
    // durations are not all equal: the allocation did something
    let (lo, hi) = d
        .iter()
        .fold((f64::MAX, 0.0f64), |(a, b), &t| (a.min(t), b.max(t)));
    assert!(hi > 1.2 * lo);
}

#[test]
fn bad_settings_give_errors() {
    let basis = Basis::<f64, 8>::new().unwrap();
    let mut work = ClosedFormWorkspace::<f64, SEG, 8, 3>::new();
    let mut poly = PiecewisePolynomial::new();
    let bc = [[0.0; 3]; 3];
    let mut d = [1.0; SEG];
    for s in [
        TimeAllocation {
            min_duration: 0.0,
            ..TimeAllocation::default()
        },
        TimeAllocation {
            time_weight: f64::NAN,
            ..TimeAllocation::default()
        },
    ] {
        let r = allocate_time(
            &basis,
            &mut d,
            &waypoints(),
            &bc,
            &bc,
            &s,
            &mut work,
            &mut poly,
            &mut [],
        );
        assert_eq!(r.unwrap_err(), PolyError::InvalidDuration);
    }
    d[2] = f64::NAN;
    let r = allocate_time(
        &basis,
        &mut d,
        &waypoints(),
        &bc,
        &bc,
        &TimeAllocation::default(),
        &mut work,
        &mut poly,
        &mut [],
    );
    assert_eq!(r.unwrap_err(), PolyError::InvalidDuration);
}
