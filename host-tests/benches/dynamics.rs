//! f + df/dx + df/du of the 6-DoF quadrotor: emitted straight-line code
//! versus the interpreter of the same expression graph with dual numbers,
//! in the same run. Also prints the operation counts before and after CSE.

use codegen::problem::lower::Model;
use criterion::{Criterion, criterion_group, criterion_main};
use host_tests::interp_dual::{Point, dynamics_jacobian, dynamics_values};
use quadrotor_racing::model as quad;
use std::hint::black_box;

fn quadrotor_model() -> Model {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../generated/problems/quadrotor_racing.traj"
    );
    let spec = codegen::problem::parse_file(std::path::Path::new(path)).expect("quadrotor problem");
    codegen::problem::lower::lower(&spec)
}

fn bench(c: &mut Criterion) {
    let model = quadrotor_model();
    let ops = codegen::problem::emit::dynamics_op_counts(&model);
    println!(
        "quadrotor f + df/dx + df/du: {} arithmetic operations as expression trees (before CSE), {} after CSE",
        ops.before_cse, ops.after_cse
    );
    let x: [f64; quad::NX] = {
        let mut x = quad::STATE_GUESS[5];
        x[3..6].copy_from_slice(&[3.0, -2.0, 1.0]);
        x[6..10].copy_from_slice(&[0.9, 0.1, -0.2, 0.3]);
        x[10..13].copy_from_slice(&[0.4, -0.5, 0.6]);
        x
    };
    let u: [f64; quad::NU] = [0.0, 0.0, 12.0, 0.1, -0.2, 0.05];
    let s = 24.0;
    let p = quad::Params::DEFAULT;
    let mut group = c.benchmark_group("quadrotor_dynamics_jacobians");
    group.bench_function("emitted", |b| {
        let mut f = [0.0; quad::NX];
        let mut a = [0.0; quad::A_NNZ];
        let mut bm = [0.0; quad::B_NNZ];
        let mut ds = [0.0; quad::NX];
        b.iter(|| {
            quad::dynamics_jacobians(
                black_box(&x),
                black_box(&u),
                black_box(s),
                black_box(&p),
                &mut f,
                &mut a,
                &mut bm,
                &mut ds,
            );
            black_box((&f, &a, &bm, &ds));
        })
    });
    let (params, sizes) = model.param_defaults();
    group.bench_function("interpreter_num_dual", |b| {
        b.iter(|| {
            let pt = Point {
                x: black_box(&x),
                u: black_box(&u),
                s: black_box(s),
                params: &params,
                elem_sizes: &sizes,
                index: 0,
            };
            let f = dynamics_values(&model, &pt);
            let j = dynamics_jacobian(&model, &pt);
            black_box((f, j));
        })
    });
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
