//! The committed conic files `generated/problems/linear_mpc*.json` are the
//! builder's canonical QP (cold hover data) bit for bit. `TRAJGEN_BLESS=1`
//! rewrites them from the builder.

use std::path::PathBuf;

use codegen::socp::SocpProblem;
use host_tests::mpc::{self, HORIZONS};

fn file(stem: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../generated/problems")
        .join(format!("{stem}.json"))
}

#[test]
fn committed_files_are_the_builder_output() {
    let bless = std::env::var_os("TRAJGEN_BLESS").is_some();
    for (horizon, stem) in HORIZONS {
        let built = mpc::hover_qp(horizon);
        let path = file(stem);
        if bless {
            std::fs::write(&path, built.to_json_string()).expect("write problem file");
        }
        let text = std::fs::read_to_string(&path).expect("committed problem file");
        let read = SocpProblem::from_json_str(&text).expect("valid problem file");
        assert_eq!(read, built, "{} differs from the builder", path.display());
    }
}

#[test]
fn sizes_are_the_documented_ones() {
    // n = 16(N-1), p = 12(N-1), 32(N-1) one-sided box rows
    for (horizon, n, p) in [(10, 144, 108), (20, 304, 228), (30, 464, 348)] {
        let qp = mpc::hover_qp(horizon);
        assert_eq!((qp.n, qp.p, qp.m, qp.l), (n, p, 2 * n, 2 * n));
        assert!(qp.q.is_empty());
        assert_eq!(mpc::num_variables(horizon), n);
        assert_eq!(mpc::num_equalities(horizon), p);
    }
}

#[test]
fn constant_reference_matches_the_family_builder() {
    // the family's hover builder is an independent construction of the same QP
    for horizon in [10, 20] {
        let ours = mpc::hover_qp(horizon);
        let family =
            host_tests::families::mpc::hover(horizon, &mpc::HOVER_X0, &mpc::HOVER_REFERENCE);
        assert_eq!(ours, family);
    }
}
