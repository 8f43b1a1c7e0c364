//! The generated crate's solve with nothing else that could panic: built
//! with the `panic-never` feature, it links only when no panic path is
//! reachable from the solve.
#![no_std]
#![no_main]

use cortex_m_rt::entry;

#[entry]
fn main() -> ! {
    static mut SOLVER: case::Solver = case::Solver::new();
    let solver: &mut case::Solver = core::hint::black_box(SOLVER);
    let info = core::hint::black_box(solver.solve());
    core::hint::black_box(solver.x());
    harness::exit(info.status.is_solved())
}
