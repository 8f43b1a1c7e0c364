//! The generated crate's closed loop with nothing else that could panic:
//! built with the `panic-never` feature, it links only when no panic path is
//! reachable from the cold and the warm-started solves.
#![no_std]
#![no_main]

// the result accessors are for the measured runners
#[allow(dead_code)]
mod closed_loop;

use cortex_m_rt::entry;

#[entry]
fn main() -> ! {
    static mut SOLVER: case::Solver = case::new_solver();
    let solver: &mut case::Solver = core::hint::black_box(SOLVER);
    let steps = core::hint::black_box(closed_loop::run(solver));
    harness::exit(closed_loop::status(&steps) == "Solved")
}
