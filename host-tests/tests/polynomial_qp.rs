//! The corridor QP: without corridor it equals the closed form; with
//! boxes that the unconstrained trajectory leaves, the solution stays in
//! them at a dense resampling; the run-time KKT pattern equals the
//! generator's analysis for the same ordering.

#![allow(clippy::needless_range_loop)]

use solver_core::conic::Settings;
use solver_core::polynomial::qp::{Corridor, solve_corridor_qp};
use solver_core::polynomial::{
    Basis, ClosedFormWorkspace, PiecewisePolynomial, PolyError, solve_closed_form,
};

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

fn durations() -> [f64; SEG] {
    [1.0, 1.4, 0.8, 2.0, 1.2, 0.9, 1.1, 1.6, 0.7, 1.3]
}

fn qp(
    corridor: Option<Corridor<'_, f64, 3>>,
    samples: usize,
) -> Result<(PiecewisePolynomial<f64, SEG, 8, 3>, f64), PolyError> {
    let basis = Basis::<f64, 8>::new().unwrap();
    let bc = [[0.0; 3]; 3];
    let mut poly = PiecewisePolynomial::new();
    let mut index = vec![0usize; 16];
    let mut float = vec![0.0f64; 16];
    for _ in 0..8 {
        match solve_corridor_qp(
            &basis,
            &durations(),
            &waypoints(),
            &bc,
            &bc,
            corridor,
            samples,
            &Settings::default(),
            &mut index,
            &mut float,
            &mut poly,
        ) {
            Ok(info) => return Ok((poly, info.objective)),
            Err(PolyError::Storage(len)) => index.resize(len, 0),
            Err(PolyError::FloatStorage(len)) => float.resize(len, 0.0),
            Err(e) => return Err(e),
        }
    }
    panic!("storage sizes did not settle");
}

fn closed_form() -> (PiecewisePolynomial<f64, SEG, 8, 3>, f64) {
    let basis = Basis::<f64, 8>::new().unwrap();
    let bc = [[0.0; 3]; 3];
    let mut work = ClosedFormWorkspace::new();
    let mut poly = PiecewisePolynomial::new();
    let j = solve_closed_form(
        &basis,
        &durations(),
        &waypoints(),
        &bc,
        &bc,
        &mut work,
        &mut poly,
    )
    .unwrap();
    (poly, j)
}

#[test]
fn unconstrained_qp_equals_the_closed_form() {
    let (cf, j) = closed_form();
    let (q, obj) = qp(None, 0).unwrap();
    println!("closed form J = {j:.12e}, QP objective {obj:.12e}");
    assert!((obj - j).abs() < 1e-8 * j);
    let mut worst: f64 = 0.0;
    let tf = cf.total_duration();
    for k in 0..=2000 {
        let t = tf * k as f64 / 2000.0;
        for order in 0..4 {
            let a = cf.evaluate(t, order).unwrap();
            let b = q.evaluate(t, order).unwrap();
            for i in 0..3 {
                worst = worst.max((a[i] - b[i]).abs() / (1.0 + a[i].abs()));
            }
        }
    }
    println!("largest difference (orders 0..3, dense): {worst:.2e}");
    assert!(worst < 1e-8, "{worst:.3e}");
}

/// Per-segment boxes: the bounding box of the segment's two waypoints,
/// widened by `margin`.
fn boxes(margin: f64) -> (Vec<[f64; 3]>, Vec<[f64; 3]>) {
    let wp = waypoints();
    let lo = (0..SEG)
        .map(|i| std::array::from_fn(|a| wp[i][a].min(wp[i + 1][a]) - margin))
        .collect();
    let up = (0..SEG)
        .map(|i| std::array::from_fn(|a| wp[i][a].max(wp[i + 1][a]) + margin))
        .collect();
    (lo, up)
}

/// Largest excursion of the trajectory out of its segment boxes, at
/// `per_segment` points per segment.
fn violation(
    poly: &PiecewisePolynomial<f64, SEG, 8, 3>,
    lo: &[[f64; 3]],
    up: &[[f64; 3]],
    per_segment: usize,
) -> f64 {
    let mut worst: f64 = f64::NEG_INFINITY;
    for i in 0..SEG {
        for s in 0..=per_segment {
            let p = poly
                .evaluate_segment(i, s as f64 / per_segment as f64, 0)
                .unwrap();
            for a in 0..3 {
                worst = worst.max(p[a] - up[i][a]).max(lo[i][a] - p[a]);
            }
        }
    }
    worst
}

/// Largest excursion at the QP's own sample points.
fn violation_at_samples(
    poly: &PiecewisePolynomial<f64, SEG, 8, 3>,
    lo: &[[f64; 3]],
    up: &[[f64; 3]],
    samples: usize,
) -> f64 {
    let mut worst: f64 = f64::NEG_INFINITY;
    for i in 0..SEG {
        for s in 1..=samples {
            let p = poly
                .evaluate_segment(i, s as f64 / (samples + 1) as f64, 0)
                .unwrap();
            for a in 0..3 {
                worst = worst.max(p[a] - up[i][a]).max(lo[i][a] - p[a]);
            }
        }
    }
    worst
}

#[test]
fn corridor_holds_where_the_unconstrained_trajectory_overshoots() {
    let margin = 0.2;
    let (lo, up) = boxes(margin);
    let (cf, j) = closed_form();
    let free = violation(&cf, &lo, &up, 2000);
    println!("unconstrained: out of the boxes by {free:.3} m");
    assert!(
        free > 0.1,
        "the unconstrained trajectory already stays in: {free}"
    );
    // between the samples the path may leave the box by a little, which
    // shrinks as the samples get denser
    let mut last = f64::INFINITY;
    for samples in [8, 16, 32] {
        let (q, obj) = qp(Some((&lo, &up)), samples).unwrap();
        let v = violation(&q, &lo, &up, 2000);
        let at_samples = violation_at_samples(&q, &lo, &up, samples);
        println!(
            "{samples} samples: cost {obj:.6e} (unconstrained {j:.6e}), at the samples {at_samples:.2e}, dense {v:.3e} m"
        );
        assert!(obj > j);
        assert!(at_samples < 1e-7);
        assert!(v < 0.6 * last, "{samples} samples: {v:.3e}");
        last = v;
    }
    // boxes tightened by that much give a path inside the original boxes
    let tight = 2e-3;
    let lo_t: Vec<[f64; 3]> = lo.iter().map(|b| b.map(|v| v + tight)).collect();
    let up_t: Vec<[f64; 3]> = up.iter().map(|b| b.map(|v| v - tight)).collect();
    let (q, _) = qp(Some((&lo_t, &up_t)), 32).unwrap();
    let v = violation(&q, &lo, &up, 5000);
    println!("32 samples, boxes tightened by {tight} m: dense violation of the boxes {v:.3e} m");
    assert!(v <= 0.0);
}

/// `k! / (k - j)!`.
fn falling(k: usize, j: usize) -> f64 {
    if j > k {
        0.0
    } else {
        ((k - j + 1)..=k).map(|v| v as f64).product()
    }
}

/// The corridor QP assembled here from triplets, in physical-unit rows
/// (derivatives in s^-j, no row scaling), solved by Clarabel.
fn clarabel_corridor(lo: &[[f64; 3]], up: &[[f64; 3]], samples: usize) -> Vec<f64> {
    use codegen::socp::{Csc, SocpProblem};
    let (c, d) = (8usize, 4usize);
    let dur = durations();
    let wp = waypoints();
    let col = |a: usize, i: usize, k: usize| (a * SEG + i) * c + k;
    let n = 3 * SEG * c;
    let mut p = Vec::new();
    let mut a_t = Vec::new();
    let mut b = Vec::new();
    let mut g = Vec::new();
    let mut h = Vec::new();
    for ax in 0..3 {
        for i in 0..SEG {
            let w = 2.0 * dur[i].powi(1 - 2 * d as i32);
            for j in d..c {
                for k in j..c {
                    let q = falling(j, d) * falling(k, d) / (j + k + 1 - 2 * d) as f64;
                    p.push((col(ax, i, j), col(ax, i, k), w * q));
                }
            }
            // waypoints at both ends
            a_t.push((b.len(), col(ax, i, 0), 1.0));
            b.push(wp[i][ax]);
            for k in 0..c {
                a_t.push((b.len(), col(ax, i, k), 1.0));
            }
            b.push(wp[i + 1][ax]);
            // derivative j continuous at the end of segment i
            if i + 1 < SEG {
                for j in 1..d {
                    for k in j..c {
                        a_t.push((
                            b.len(),
                            col(ax, i, k),
                            falling(k, j) / dur[i].powi(j as i32),
                        ));
                    }
                    a_t.push((
                        b.len(),
                        col(ax, i + 1, j),
                        -falling(j, j) / dur[i + 1].powi(j as i32),
                    ));
                    b.push(0.0);
                }
            }
            for s in 1..=samples {
                let tau = s as f64 / (samples + 1) as f64;
                for k in 0..c {
                    g.push((h.len(), col(ax, i, k), tau.powi(k as i32)));
                    g.push((h.len() + 1, col(ax, i, k), -tau.powi(k as i32)));
                }
                h.push(up[i][ax]);
                h.push(-lo[i][ax]);
            }
        }
        // at rest at both ends
        for j in 1..d {
            a_t.push((
                b.len(),
                col(ax, 0, j),
                falling(j, j) / dur[0].powi(j as i32),
            ));
            b.push(0.0);
            for k in j..c {
                a_t.push((
                    b.len(),
                    col(ax, SEG - 1, k),
                    falling(k, j) / dur[SEG - 1].powi(j as i32),
                ));
            }
            b.push(0.0);
        }
    }
    let prob = SocpProblem {
        n,
        m: h.len(),
        p: b.len(),
        l: h.len(),
        q: vec![],
        p_upper: Some(Csc::from_triplets(n, n, &p)),
        c: vec![0.0; n],
        a: Csc::from_triplets(b.len(), n, &a_t),
        b,
        g: Csc::from_triplets(h.len(), n, &g),
        h,
    };
    let r = host_tests::clarabel_ref::solve(&prob);
    assert!(r.status.is_solved(), "{:?}", r.clarabel_status);
    r.x
}

#[test]
fn corridor_qp_agrees_with_clarabel() {
    let (lo, up) = boxes(0.2);
    let samples = 16;
    let (q, _) = qp(Some((&lo, &up)), samples).unwrap();
    let x = clarabel_corridor(&lo, &up, samples);
    let mut coeffs = [[[0.0; 8]; 3]; SEG];
    for i in 0..SEG {
        for a in 0..3 {
            coeffs[i][a].copy_from_slice(&x[(a * SEG + i) * 8..(a * SEG + i + 1) * 8]);
        }
    }
    let reference = PiecewisePolynomial::from_coefficients(durations(), coeffs).unwrap();
    let tf = q.total_duration();
    let mut worst: f64 = 0.0;
    for k in 0..=2000 {
        let t = tf * k as f64 / 2000.0;
        let (a, b) = (q.evaluate(t, 0).unwrap(), reference.evaluate(t, 0).unwrap());
        for i in 0..3 {
            worst = worst.max((a[i] - b[i]).abs());
        }
    }
    println!("corridor QP vs Clarabel: largest position difference {worst:.2e} m");
    assert!(worst < 1e-5, "{worst:.3e}");
}

#[test]
fn run_time_pattern_equals_the_generator_analysis() {
    use codegen::socp::{Csc, Ordering, SocpProblem, analyze_with};
    use solver_core::polynomial::qp::{QpStructure, build_kkt_pattern};
    let mut state = 0x2545_f491_4f6c_dd1du64;
    let mut rnd = move |k: usize| {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state % k as u64) as usize
    };
    for case in 0..60 {
        let (n, p, m) = (1 + rnd(15), rnd(6), rnd(12));
        let mut tri = |rows: usize, cols: usize, upper: bool, density: usize| {
            let mut t = Vec::new();
            for j in 0..cols {
                for i in 0..rows {
                    if (!upper || i <= j) && rnd(100) < density {
                        t.push((i, j, 1.0));
                    }
                }
            }
            Csc::from_triplets(rows, cols, &t)
        };
        let pu = tri(n, n, true, 30);
        let a = tri(p, n, false, 30);
        let g = tri(m, n, false, 30);
        let prob = SocpProblem {
            n,
            m,
            p,
            l: m,
            q: vec![],
            p_upper: Some(pu.clone()),
            c: vec![0.0; n],
            a: a.clone(),
            b: vec![0.0; p],
            g: g.clone(),
            h: vec![1.0; m],
        };
        let nk = n + p + m;
        let mut perm: Vec<usize> = (0..nk).collect();
        if case % 2 == 1 {
            for i in (1..nk).rev() {
                perm.swap(i, rnd(i + 1));
            }
        }
        let reference = analyze_with(&prob, &Ordering::Given(perm.clone())).unwrap();
        let rp = reference.pattern();
        let s = QpStructure {
            n,
            p,
            m,
            p_colptr: &pu.colptr,
            p_rowval: &pu.rowval,
            a_colptr: &a.colptr,
            a_rowval: &a.rowval,
            g_colptr: &g.colptr,
            g_rowval: &g.rowval,
        };
        let mut buf = vec![0usize; 8];
        let need = match build_kkt_pattern(&s, Some(&perm), &mut buf) {
            Err(PolyError::Storage(len)) => len,
            other => panic!("{other:?}"),
        };
        let mut buf = vec![0usize; need];
        let need = match build_kkt_pattern(&s, Some(&perm), &mut buf) {
            Ok(_) => need,
            Err(PolyError::Storage(len)) => len,
            other => panic!("{other:?}"),
        };
        let mut buf = vec![0usize; need];
        let ours = build_kkt_pattern(&s, Some(&perm), &mut buf).unwrap();
        ours.check().unwrap();
        assert_eq!(ours.dims, rp.dims, "case {case}");
        for (name, x, y) in [
            ("perm", ours.perm, rp.perm),
            ("iperm", ours.iperm, rp.iperm),
            ("etree", ours.etree, rp.etree),
            ("kkt_colptr", ours.kkt_colptr, rp.kkt_colptr),
            ("kkt_rowval", ours.kkt_rowval, rp.kkt_rowval),
            ("p_map", ours.p_map, rp.p_map),
            ("a_map", ours.a_map, rp.a_map),
            ("g_map", ours.g_map, rp.g_map),
            ("diag_map", ours.diag_map, rp.diag_map),
            ("l_colptr", ours.l_colptr, rp.l_colptr),
            ("l_rowval", ours.l_rowval, rp.l_rowval),
            ("lrow_ptr", ours.lrow_ptr, rp.lrow_ptr),
            ("lrow_col", ours.lrow_col, rp.lrow_col),
            ("lrow_pos", ours.lrow_pos, rp.lrow_pos),
            ("l_snode", ours.l_snode, rp.l_snode),
        ] {
            assert_eq!(x, y, "case {case}: {name}");
        }
    }
}

#[test]
fn bad_corridors_give_errors() {
    let (mut lo, up) = boxes(0.2);
    lo[3][1] = up[3][1] + 1.0;
    assert_eq!(qp(Some((&lo, &up)), 8).unwrap_err(), PolyError::NonFinite);
    let (mut lo, up) = boxes(0.2);
    lo[3][2] = f64::NAN;
    assert_eq!(qp(Some((&lo, &up)), 8).unwrap_err(), PolyError::NonFinite);
    // a narrow box 50 m away from the segment's waypoints: eight samples in
    // it and the fixed ends leave no degree-7 polynomial (the solver's
    // certificate: PrimalInfeasible)
    let (mut lo, mut up) = boxes(0.2);
    lo[3][0] += 50.0;
    up[3][0] += 50.0;
    assert_eq!(
        qp(Some((&lo, &up)), 8).unwrap_err(),
        PolyError::Conic(solver_core::conic::Status::PrimalInfeasible)
    );
    assert_eq!(
        qp(Some((&lo[..SEG - 1], &up)), 8).unwrap_err(),
        PolyError::Dimension
    );
}
