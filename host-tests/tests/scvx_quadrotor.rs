//! The generated SCvx solver of the quadrotor gate race.

use quadrotor_racing::solver::Solver;
use solver_core::scvx::{IterationRecord, Observer, Status};

/// Runs `f` on a thread with a stack large enough for a `Solver`.
fn big_stack<T: Send + 'static>(f: impl FnOnce() -> T + Send + 'static) -> T {
    std::thread::Builder::new()
        .stack_size(256 << 20)
        .spawn(f)
        .unwrap()
        .join()
        .unwrap()
}

#[derive(Default)]
struct Table(Vec<IterationRecord<f64>>);

impl Observer<f64> for Table {
    fn on_iteration(&mut self, r: &IterationRecord<f64>) {
        eprintln!(
            "{:3} obj {:10.5} tf {:9.5} step {:9.2e} vc {:9.2e} vb {:9.2e} defect {:9.2e} w {:7.3} {:?} {}",
            r.iteration,
            r.objective,
            r.final_time,
            r.step,
            r.virtual_control,
            r.virtual_buffer,
            r.defect,
            r.weight,
            r.conic_status,
            r.conic_iterations
        );
        self.0.push(*r);
    }
}

#[test]
fn race_converges_to_the_published_time() {
    big_stack(|| {
        let mut s = Box::new(Solver::new());
        let mut t = Table::default();
        let sum = s.solve(&mut t);
        eprintln!("{sum:?}");
        assert_eq!(sum.status, Status::Converged);
        let rel = (sum.final_time - 23.5961).abs() / 23.5961;
        assert!(rel < 0.01, "final time {} ({rel:.2e} off)", sum.final_time);
    });
}
