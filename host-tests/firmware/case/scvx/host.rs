//! Host build of the same SCvx solve as `firmware.rs`, printing the same
//! result lines (up to `end-result`) on stdout.

use solver_core::scvx::NoObserver;

fn main() {
    let mut solver = Box::new(case::solver::Solver::new());
    let summary = std::hint::black_box(&mut *solver).solve(&mut NoObserver);
    println!("status {}", summary.status.as_str());
    println!("iterations {}", summary.iterations);
    println!("objective {:#x}", summary.objective.to_bits());
    println!("final_time {:#x}", summary.final_time.to_bits());
    for (i, v) in solver.states().iter().enumerate() {
        println!("x {} {:#x}", i, v.to_bits());
    }
    for (i, v) in solver.controls().iter().enumerate() {
        println!("u {} {:#x}", i, v.to_bits());
    }
    println!("end-result");
}
