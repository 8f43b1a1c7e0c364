//! The exact discretization against central finite differences of the very
//! flow map it integrates, on the quadrotor dynamics (FOH and ZOH).

use quadrotor_racing::model::{self, NU, NX};
use quadrotor_racing::solver::Eval;
use solver_core::discretize::{Hold, Structure, affine_term, integrate};

fn structure() -> Structure<'static> {
    Structure {
        nx: NX,
        nu: NU,
        a_rows: &model::A_ROWS,
        a_cols: &model::A_COLS,
        b_rows: &model::B_ROWS,
        b_cols: &model::B_COLS,
    }
}

fn flow(hold: Hold, x0: &[f64], u0: &[f64], u1: &[f64], s: f64) -> Vec<f64> {
    let st = structure();
    let p = model::Params::DEFAULT;
    let mut scratch = vec![0.0; st.scratch_len()];
    let mut out = vec![0.0; st.result_len()];
    integrate(
        &st,
        &Eval(&p),
        hold,
        10,
        1.0 / 21.0,
        x0,
        u0,
        u1,
        s,
        &mut scratch,
        &mut out,
    )
    .unwrap();
    out
}

fn check(hold: Hold) {
    let st = structure();
    let w = st.width();
    let x0 = [
        12.0, -3.0, 21.0, 4.0, -2.0, 1.5, 0.9, 0.2, -0.3, 0.1, 0.4, -0.7, 0.2, 0.0,
    ];
    let u0 = [0.0, 0.0, 14.0, 0.3, -0.2, 0.05];
    let u1 = [0.0, 0.0, 9.0, -0.4, 0.1, -0.02];
    let s = 23.0;
    let base = flow(hold, &x0, &u0, &u1, s);
    let x_of = |r: &[f64]| (0..NX).map(|i| r[i * w]).collect::<Vec<_>>();
    let h = 1e-6;
    let mut worst: f64 = 0.0;
    let mut compare = |col: usize, plus: Vec<f64>, minus: Vec<f64>| {
        let (xp, xm) = (x_of(&plus), x_of(&minus));
        for i in 0..NX {
            let fd = (xp[i] - xm[i]) / (2.0 * h);
            let an = base[i * w + col];
            let err = (fd - an).abs() / (1.0 + an.abs());
            worst = worst.max(err);
            assert!(err < 1e-6, "{hold:?} row {i} col {col}: fd {fd} vs {an}");
        }
    };
    for j in 0..NX {
        let (mut p, mut m) = (x0, x0);
        p[j] += h;
        m[j] -= h;
        compare(
            1 + j,
            flow(hold, &p, &u0, &u1, s),
            flow(hold, &m, &u0, &u1, s),
        );
    }
    for j in 0..NU {
        let (mut p, mut m) = (u0, u0);
        p[j] += h;
        m[j] -= h;
        compare(
            1 + NX + j,
            flow(hold, &x0, &p, &u1, s),
            flow(hold, &x0, &m, &u1, s),
        );
        let (mut p, mut m) = (u1, u1);
        p[j] += h;
        m[j] -= h;
        compare(
            1 + NX + NU + j,
            flow(hold, &x0, &u0, &p, s),
            flow(hold, &x0, &u0, &m, s),
        );
    }
    compare(
        w - 1,
        flow(hold, &x0, &u0, &u1, s + h),
        flow(hold, &x0, &u0, &u1, s - h),
    );
    eprintln!("{hold:?}: worst relative difference {worst:.2e}");
    if hold == Hold::Zoh {
        for i in 0..NX {
            for j in 0..NU {
                assert_eq!(base[i * w + 1 + NX + NU + j], 0.0);
            }
        }
    }
    // the affine term closes the linearization at the reference exactly
    let mut z = vec![0.0; NX];
    assert!(affine_term(&st, &base, &x0, &u0, &u1, s, &mut z));
    for i in 0..NX {
        let row = &base[i * w..(i + 1) * w];
        let mut lin = z[i] + row[w - 1] * s;
        for j in 0..NX {
            lin += row[1 + j] * x0[j];
        }
        for j in 0..NU {
            lin += row[1 + NX + j] * u0[j] + row[1 + NX + NU + j] * u1[j];
        }
        assert!((lin - row[0]).abs() <= 1e-9 * (1.0 + row[0].abs()));
    }
}

#[test]
fn foh_matrices_are_the_derivatives_of_the_flow_map() {
    check(Hold::Foh);
}

#[test]
fn zoh_matrices_are_the_derivatives_of_the_flow_map() {
    check(Hold::Zoh);
}

#[test]
fn wrong_lengths_are_errors_not_panics() {
    let st = structure();
    let p = model::Params::DEFAULT;
    let mut scratch = vec![0.0; 3];
    let mut out = vec![0.0; st.result_len()];
    let x0 = [0.0; NX];
    let u = [0.0; NU];
    let r = integrate(
        &st,
        &Eval(&p),
        Hold::Foh,
        10,
        0.1,
        &x0,
        &u,
        &u,
        1.0,
        &mut scratch,
        &mut out,
    );
    assert!(r.is_err());
    let mut scratch = vec![0.0; st.scratch_len()];
    let r = integrate(
        &st,
        &Eval(&p),
        Hold::Foh,
        0,
        0.1,
        &x0,
        &u,
        &u,
        1.0,
        &mut scratch,
        &mut out,
    );
    assert!(r.is_err());
}
