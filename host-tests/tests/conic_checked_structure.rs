//! `conic::solve_checked`, the entry point that checks a pattern against the
//! problem structure once for a sequence of solves, gives bit for bit the
//! answers of `conic::solve`, and falls back to the full check (so a
//! malformed structure is still `InvalidInput`) whenever a problem does not
//! borrow the slices that were checked.

use codegen::socp::{SocpProblem, analyze};
use host_tests::families::{self, Size};
use solver_core::conic::{
    self, CheckedStructure, CscRef, Info, KktPattern, NoObserver, Problem, Settings, SolutionMut,
    Status,
};

/// The values of a problem, to be varied over its fixed structure.
struct Values {
    pv: Vec<f64>,
    av: Vec<f64>,
    gv: Vec<f64>,
    c: Vec<f64>,
    b: Vec<f64>,
    h: Vec<f64>,
}

impl Values {
    fn of(p: &SocpProblem) -> Self {
        Self {
            pv: p
                .p_upper
                .as_ref()
                .map(|m| m.nzval.clone())
                .unwrap_or_default(),
            av: p.a.nzval.clone(),
            gv: p.g.nzval.clone(),
            c: p.c.clone(),
            b: p.b.clone(),
            h: p.h.clone(),
        }
    }
}

fn problem<'a>(p: &'a SocpProblem, v: &'a Values) -> Problem<'a, f64> {
    Problem {
        p_upper: p.p_upper.as_ref().map(|m| CscRef {
            nrows: m.nrows,
            ncols: m.ncols,
            colptr: &m.colptr,
            rowval: &m.rowval,
            nzval: &v.pv,
        }),
        c: &v.c,
        a: CscRef {
            nrows: p.a.nrows,
            ncols: p.a.ncols,
            colptr: &p.a.colptr,
            rowval: &p.a.rowval,
            nzval: &v.av,
        },
        b: &v.b,
        g: CscRef {
            nrows: p.g.nrows,
            ncols: p.g.ncols,
            colptr: &p.g.colptr,
            rowval: &p.g.rowval,
            nzval: &v.gv,
        },
        h: &v.h,
    }
}

struct Answer {
    info: Info<f64>,
    xyzs: Vec<u64>,
}

fn run(
    pat: &KktPattern<'_>,
    checked: Option<&CheckedStructure<'_, '_>>,
    pr: &Problem<'_, f64>,
) -> Answer {
    let d = pat.dims;
    let mut work = vec![0.0; d.workspace_len()];
    let (mut x, mut y, mut z, mut s) = (
        vec![7.0; d.n],
        vec![7.0; d.p],
        vec![7.0; d.m],
        vec![7.0; d.m],
    );
    let mut out = SolutionMut {
        x: &mut x,
        y: &mut y,
        z: &mut z,
        s: &mut s,
    };
    let settings = Settings::default();
    let info = match checked {
        Some(c) => conic::solve_checked(c, pr, &settings, &mut work, &mut out, &mut NoObserver),
        None => conic::solve(pat, pr, &settings, &mut work, &mut out, &mut NoObserver),
    };
    let xyzs = [x, y, z, s].concat().iter().map(|v| v.to_bits()).collect();
    Answer { info, xyzs }
}

#[test]
fn checked_solves_equal_full_solves_bit_for_bit() {
    for (name, p) in families::all() {
        let small = [Size::Small, Size::Medium]
            .iter()
            .any(|s| name.ends_with(&format!("_{}", s.suffix())));
        if !small {
            continue;
        }
        let an = analyze(&p).expect("analysis");
        let pat = an.pattern();
        let mut v = Values::of(&p);
        let checked = CheckedStructure::new(&pat, &problem(&p, &v)).expect("valid structure");
        // the data of a sequence: the file's, then other right-hand sides
        for round in 0..3 {
            let pr = problem(&p, &v);
            let full = run(&pat, None, &pr);
            let once = run(&pat, Some(&checked), &pr);
            assert!(full.info.status.is_solved(), "{name} round {round}");
            assert_eq!(full.info.status, once.info.status, "{name} round {round}");
            assert_eq!(
                full.info.iterations, once.info.iterations,
                "{name} round {round}"
            );
            assert!(
                full.xyzs == once.xyzs,
                "{name} round {round}: answers differ"
            );
            for h in v.h.iter_mut() {
                *h *= 1.25;
            }
        }
    }
}

#[test]
fn a_structure_that_was_not_checked_is_checked_in_full() {
    let p = families::by_name("lp_s").expect("instance");
    let an = analyze(&p).expect("analysis");
    let pat = an.pattern();
    let v = Values::of(&p);
    let checked = CheckedStructure::new(&pat, &problem(&p, &v)).expect("valid structure");

    // the same structure in other slices: checked again, and valid
    let copy = p.clone();
    let same = run(&pat, Some(&checked), &problem(&copy, &v));
    let full = run(&pat, None, &problem(&p, &v));
    assert_eq!(same.info.status, full.info.status);
    assert!(same.xyzs == full.xyzs);

    // a row index moved in the copy: the fallback check rejects it
    let mut bad = p.clone();
    let j = (0..bad.g.ncols)
        .find(|&j| bad.g.colptr[j + 1] - bad.g.colptr[j] >= 2)
        .expect("a column of G with two entries");
    let t = bad.g.colptr[j];
    bad.g.rowval.swap(t, t + 1);
    let r = run(&pat, Some(&checked), &problem(&bad, &v));
    assert_eq!(r.info.status, Status::InvalidInput);
    assert!(
        CheckedStructure::new(&pat, &problem(&bad, &v)).is_err(),
        "a malformed structure must not be certified"
    );

    // the checked slices under another matrix size: checked in full, rejected
    let mut wider = problem(&p, &v);
    wider.g.ncols += 1;
    let r = run(&pat, Some(&checked), &wider);
    assert_eq!(r.info.status, Status::InvalidInput);

    // a non-finite value is still caught on the checked path
    let mut nan = Values::of(&p);
    nan.c[0] = f64::NAN;
    let r = run(&pat, Some(&checked), &problem(&p, &nan));
    assert_eq!(r.info.status, Status::InvalidInput);
    // and the outputs are cleared, not left from the caller
    assert!(r.xyzs.iter().all(|&b| b == 0.0f64.to_bits()));
}
