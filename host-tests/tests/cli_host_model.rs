//! The host runtime of `trajgen solve` evaluates the same model as the
//! emitted crate: dynamics and Jacobians of the interpreter against the
//! generated `dynamics_jacobians` at pseudo-random points.

use host_tests::families::SplitMix64;
use host_tests::registry::source_path;
use host_tests::tool::host::HostProblem;

macro_rules! compare_model {
    ($name:literal, $krate:ident) => {{
        use $krate::model::{self, NU, NX};
        let host = HostProblem::from_file(&source_path($name)).expect($name);
        let p = model::Params::DEFAULT;
        let mut g = SplitMix64::new(11);
        let mut worst = 0.0f64;
        for _ in 0..50 {
            let x: [f64; NX] = core::array::from_fn(|_| g.range(-1.0, 1.0));
            let u: [f64; NU] = core::array::from_fn(|_| g.range(-1.0, 1.0));
            let s = g.range(0.5, 2.0);
            let (mut f, mut a, mut b, mut ds) = (
                [0.0; NX],
                [0.0; model::A_NNZ],
                [0.0; model::B_NNZ],
                [0.0; NX],
            );
            model::dynamics_jacobians(&x, &u, s, &p, &mut f, &mut a, &mut b, &mut ds);
            let (mut hf, mut ha, mut hb, mut hds) = (
                vec![0.0; NX],
                vec![0.0; model::A_NNZ],
                vec![0.0; model::B_NNZ],
                vec![0.0; NX],
            );
            assert!(host.dynamics_jacobians(
                &host.params,
                &x,
                &u,
                s,
                &mut hf,
                &mut ha,
                &mut hb,
                &mut hds
            ));
            for (e, h) in f
                .iter()
                .chain(&a)
                .chain(&b)
                .chain(&ds)
                .zip(hf.iter().chain(&ha).chain(&hb).chain(&hds))
            {
                worst = worst.max((e - h).abs() / e.abs().max(1.0));
            }
        }
        assert!(worst < 1e-12, "{}: largest difference {worst:e}", $name);
    }};
}

#[test]
fn every_registered_model_interprets_as_emitted() {
    macro_rules! each {
        ($name:literal, $krate:ident) => {
            compare_model!($name, $krate);
        };
    }
    host_tests::for_each_problem!(each);
}
