//! Minimum-snap timings: the closed form for 10 segments in 3-D, the
//! corridor QP (16 samples per segment, boxes the unconstrained path
//! leaves), one time-allocation run, and the flatness guess of the race.
//!
//! ```text
//! cargo bench -p host-tests --bench polynomial -- --quick
//! ```

use criterion::{Criterion, criterion_group, criterion_main};
use solver_core::conic::Settings;
use solver_core::polynomial::qp::solve_corridor_qp;
use solver_core::polynomial::time_alloc::{TimeAllocation, allocate_time};
use solver_core::polynomial::{
    Basis, ClosedFormWorkspace, PiecewisePolynomial, PolyError, solve_closed_form,
};
use std::hint::black_box;

const SEG: usize = 10;

fn waypoints() -> Vec<[f64; 3]> {
    (0..=SEG)
        .map(|k| {
            let t = k as f64;
            [
                4.0 * (0.9 * t).cos() + 2.0 * t,
                3.0 * (1.3 * t).sin(),
                2.0 + (0.5 * t).sin(),
            ]
        })
        .collect()
}

const DURATIONS: [f64; SEG] = [1.0, 1.4, 0.8, 2.0, 1.2, 0.9, 1.1, 1.6, 0.7, 1.3];

fn bench(c: &mut Criterion) {
    let basis = Basis::<f64, 8>::new().unwrap();
    let wp = waypoints();
    let bc = [[0.0; 3]; 3];
    let mut work = ClosedFormWorkspace::<f64, SEG, 8, 3>::new();
    let mut poly = PiecewisePolynomial::new();
    c.bench_function("closed_form_10_segments_3d", |b| {
        b.iter(|| {
            solve_closed_form(
                &basis,
                black_box(&DURATIONS),
                black_box(&wp),
                &bc,
                &bc,
                &mut work,
                &mut poly,
            )
            .unwrap()
        })
    });
    c.bench_function("basis_and_closed_form_10_segments_3d", |b| {
        b.iter(|| {
            let basis = Basis::<f64, 8>::new().unwrap();
            solve_closed_form(&basis, &DURATIONS, &wp, &bc, &bc, &mut work, &mut poly).unwrap()
        })
    });
    let lo: Vec<[f64; 3]> = (0..SEG)
        .map(|i| std::array::from_fn(|a| wp[i][a].min(wp[i + 1][a]) - 0.2))
        .collect();
    let up: Vec<[f64; 3]> = (0..SEG)
        .map(|i| std::array::from_fn(|a| wp[i][a].max(wp[i + 1][a]) + 0.2))
        .collect();
    let settings = Settings::default();
    let mut index = vec![0usize; 16];
    let mut float = vec![0.0f64; 16];
    let mut run = |index: &mut Vec<usize>, float: &mut Vec<f64>, samples: usize| loop {
        let corridor = (samples > 0).then_some((&lo[..], &up[..]));
        match solve_corridor_qp(
            &basis, &DURATIONS, &wp, &bc, &bc, corridor, samples, &settings, index, float,
            &mut poly,
        ) {
            Ok(info) => return info,
            Err(PolyError::Storage(n)) => index.resize(n, 0),
            Err(PolyError::FloatStorage(n)) => float.resize(n, 0.0),
            Err(e) => panic!("{e:?}"),
        }
    };
    for samples in [0, 16] {
        let info = run(&mut index, &mut float, samples);
        println!(
            "corridor QP, {samples} samples per segment: {} interior-point iterations",
            info.iterations
        );
        c.bench_function(&format!("corridor_qp_{samples}_samples"), |b| {
            b.iter(|| run(&mut index, &mut float, samples))
        });
    }
    let alloc = TimeAllocation {
        time_weight: 50.0,
        ..TimeAllocation::default()
    };
    c.bench_function("time_allocation_10_segments", |b| {
        b.iter(|| {
            let mut d = [1.0; SEG];
            allocate_time(
                &basis,
                &mut d,
                &wp,
                &bc,
                &bc,
                &alloc,
                &mut work,
                &mut poly,
                &mut [],
            )
            .unwrap()
        })
    });
    let params = quadrotor_racing::model::Params::DEFAULT;
    c.bench_function("race_flatness_guess_at_24_s", |b| {
        b.iter(|| host_tests::flat_guess::race_guess(&params, 24.0).unwrap())
    });
}

criterion_group! {
    name = benches;
    config = Criterion::default().measurement_time(std::time::Duration::from_secs(2));
    targets = bench
}
criterion_main!(benches);
