//! The generated model crate's SCvx solve with nothing else that could
//! panic: built with the `panic-never` feature, it links only when no panic
//! path is reachable from construction and solve.
#![no_std]
#![no_main]

use case::solver::Solver;
use core::mem::MaybeUninit;
use cortex_m_rt::entry;
use solver_core::scvx::NoObserver;

#[entry]
fn main() -> ! {
    static mut SOLVER: MaybeUninit<Solver> = MaybeUninit::uninit();
    let solver: &mut Solver = core::hint::black_box(SOLVER.write(Solver::new()));
    let summary = core::hint::black_box(solver.solve(&mut NoObserver));
    core::hint::black_box(solver.states());
    harness::exit(summary.status.as_str() == "Converged")
}
