//! Host build of the same solve as `firmware.rs`, printing the same result
//! lines (up to `end-result`) on stdout.

fn main() {
    let mut solver = Box::new(case::Solver::new());
    let info = std::hint::black_box(&mut *solver).solve();
    println!("status {}", info.status.as_str());
    println!("iterations {}", info.iterations);
    println!("objective {:#x}", info.objective.to_bits());
    for (i, v) in solver.x().iter().enumerate() {
        println!("x {} {:#x}", i, v.to_bits());
    }
    println!("end-result");
}
