//! Runs a short closed loop of the generated linear-MPC crate (see
//! `closed_loop.rs`) inside the measured region, and prints the result bit
//! patterns and measurements over semihosting. Exit status 0 when every
//! step is solved, 1 otherwise.
//!
//! The output lines up to `end-result` are exactly those of `host.rs`.
#![no_std]
#![no_main]

mod closed_loop;

use cortex_m_rt::entry;
use harness::hprintln;

#[entry]
fn main() -> ! {
    // cortex-m-rt turns this into a `&'static mut`: the solver lives in
    // static RAM, never on the stack.
    static mut SOLVER: case::Solver = case::new_solver();
    let solver: &mut case::Solver = core::hint::black_box(SOLVER);
    let ticking = harness::start_ticks();
    let probe = harness::probe_stack();
    let (steps, stack) = harness::measure(|| closed_loop::run(solver));
    let status = closed_loop::status(&steps);
    hprintln!("status {}", status);
    hprintln!("iterations {}", closed_loop::iterations(&steps));
    hprintln!("objective {:#x}", closed_loop::objective(&steps).to_bits());
    for (k, s) in steps.iter().flatten().enumerate() {
        for (j, v) in s.u0.iter().enumerate() {
            hprintln!("u {} {:#x}", k * case::NU + j, v.to_bits());
        }
    }
    hprintln!("end-result");
    for (k, s) in steps.iter().flatten().enumerate() {
        hprintln!(
            "step {} {} {}",
            k,
            s.info.status.as_str(),
            s.info.iterations
        );
    }
    hprintln!("steps {}", closed_loop::STEPS);
    harness::print_measurements(case::STORAGE_BYTES, ticking, &probe, &stack);
    harness::exit(status == "Solved" && !stack.exhausted)
}
