//! Runs the generated model crate's SCvx solve once from its default
//! parameters and guess (a cold start), inside the measured region, and
//! prints the result bit patterns and measurements over semihosting. Exit
//! status 0 when SCvx converges, 1 otherwise.
//!
//! The output lines up to `end-result` are exactly those of `host.rs`.
#![no_std]
#![no_main]

use case::solver::Solver;
use core::mem::MaybeUninit;
use cortex_m_rt::entry;
use harness::hprintln;
use solver_core::scvx::NoObserver;

#[entry]
fn main() -> ! {
    // cortex-m-rt turns this into a `&'static mut`: the solver lives in
    // static RAM. `Solver::new` is not a `const fn`, so it is written in at
    // run time (before the measured region).
    static mut SOLVER: MaybeUninit<Solver> = MaybeUninit::uninit();
    let ticking = harness::start_ticks();
    let solver: &mut Solver = core::hint::black_box(SOLVER.write(Solver::new()));
    let probe = harness::probe_stack();
    let (summary, stack) = harness::measure(|| solver.solve(&mut NoObserver));
    hprintln!("status {}", summary.status.as_str());
    hprintln!("iterations {}", summary.iterations);
    hprintln!("objective {:#x}", summary.objective.to_bits());
    hprintln!("final_time {:#x}", summary.final_time.to_bits());
    for (i, v) in solver.states().iter().enumerate() {
        hprintln!("x {} {:#x}", i, v.to_bits());
    }
    for (i, v) in solver.controls().iter().enumerate() {
        hprintln!("u {} {:#x}", i, v.to_bits());
    }
    hprintln!("end-result");
    harness::print_measurements(case::solver::SOLVER_BYTES, ticking, &probe, &stack);
    let converged = summary.status.as_str() == "Converged";
    harness::exit(converged && !stack.exhausted)
}
