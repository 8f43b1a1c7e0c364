//! The stage-wise Riccati interior-point method on linear MPC.

use host_tests::clarabel_ref;
use host_tests::mpc::riccati::RiccatiStep;
use host_tests::mpc::step::StepSolver;
use host_tests::mpc::{self, NU};
use solver_core::conic::Status;

#[test]
fn quick() {
    let mut s = RiccatiStep::<19>::new();
    let refs = vec![mpc::HOVER_REFERENCE; 19];
    let out = s.step(&mpc::HOVER_X0, &refs);
    let constant = mpc::reference_constant(20, &mpc::HOVER_REFERENCE);
    println!("{:?} {} {:?}", out.status, out.objective + constant, out.u0);
    let reference = clarabel_ref::solve_with(&mpc::hover_qp(20), &mpc::step_settings());
    let dz = s
        .solution()
        .iter()
        .zip(&reference.x)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    println!("dz {dz:e}");
    assert_eq!(out.status, Status::Solved);
    let _ = NU;
}
