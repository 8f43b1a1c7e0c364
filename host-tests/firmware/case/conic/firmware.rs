//! Runs the generated crate's solve on its default data once, inside the
//! measured region, and prints the result bit patterns and measurements over
//! semihosting. Exit status 0 when the solve succeeds, 1 otherwise.
//!
//! The output lines up to `end-result` are exactly those of `host.rs`.
#![no_std]
#![no_main]

use cortex_m_rt::entry;
use harness::hprintln;

#[entry]
fn main() -> ! {
    // cortex-m-rt turns this into a `&'static mut`: the solver lives in
    // static RAM, never on the stack.
    static mut SOLVER: case::Solver = case::Solver::new();
    let solver: &mut case::Solver = core::hint::black_box(SOLVER);
    let ticking = harness::start_ticks();
    let probe = harness::probe_stack();
    let (info, stack) = harness::measure(|| solver.solve());
    hprintln!("status {}", info.status.as_str());
    hprintln!("iterations {}", info.iterations);
    hprintln!("objective {:#x}", info.objective.to_bits());
    for (i, v) in solver.x().iter().enumerate() {
        hprintln!("x {} {:#x}", i, v.to_bits());
    }
    hprintln!("end-result");
    harness::print_measurements(case::STORAGE_BYTES, ticking, &probe, &stack);
    harness::exit(info.status.is_solved() && !stack.exhausted)
}
