//! Host build of the same closed loop as `firmware.rs`, printing the same
//! result lines (up to `end-result`) on stdout.

mod closed_loop;

fn main() {
    let mut solver = Box::new(case::new_solver());
    let steps = closed_loop::run(std::hint::black_box(&mut *solver));
    println!("status {}", closed_loop::status(&steps));
    println!("iterations {}", closed_loop::iterations(&steps));
    println!("objective {:#x}", closed_loop::objective(&steps).to_bits());
    for (k, s) in steps.iter().flatten().enumerate() {
        for (j, v) in s.u0.iter().enumerate() {
            println!("u {} {:#x}", k * case::NU + j, v.to_bits());
        }
    }
    println!("end-result");
}
