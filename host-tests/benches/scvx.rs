//! SCvx benchmark: full cold-start solves of the generated quadrotor race,
//! brachistochrone, rocket descent and obstacle avoidance (from the guess of
//! the problem description, the problem's own weights and tolerances except
//! where the test suites document a change), with the split of each solve
//! between discretization (integration and constraint linearization) and
//! the subproblem (assembly and conic solve), measured through the
//! iteration observer's phase boundaries.
//!
//! Run with `cargo bench -p host-tests --bench scvx`.

use std::hint::black_box;
use std::time::{Duration, Instant};

use criterion::Criterion;
use solver_core::scvx::{IterationRecord, Observer, Phase, Status, Summary};

/// Accumulates the time spent in each phase.
#[derive(Default)]
struct Phases {
    last: Option<(Phase, Instant)>,
    discretize: Duration,
    subproblem: Duration,
    conic_iterations: usize,
}

impl Observer<f64> for Phases {
    fn on_iteration(&mut self, r: &IterationRecord<f64>) {
        self.conic_iterations += r.conic_iterations;
    }
    fn on_phase(&mut self, phase: Phase) {
        let now = Instant::now();
        if let Some((p, t)) = self.last {
            match p {
                Phase::Discretize => self.discretize += now - t,
                Phase::Subproblem => self.subproblem += now - t,
                Phase::Done => {}
            }
        }
        self.last = Some((phase, now));
    }
}

fn median(v: &mut [Duration]) -> Duration {
    v.sort_unstable();
    v[v.len() / 2]
}

struct Report {
    name: &'static str,
    summary: Summary<f64>,
    total: Duration,
    discretize: Duration,
    subproblem: Duration,
    conic_iterations: usize,
}

macro_rules! measure {
    ($name:literal, $krate:ident, $tune:expr) => {{
        let mut solver = Box::new($krate::solver::Solver::new());
        let tune: fn(&mut $krate::solver::Solver) = $tune;
        tune(&mut solver);
        let run = |solver: &mut $krate::solver::Solver| {
            solver.reset_guess();
            let mut ph = Phases::default();
            let t0 = Instant::now();
            let sum = solver.solve(&mut ph);
            (t0.elapsed(), sum, ph)
        };
        let _ = run(&mut solver); // warm-up
        let (mut tot, mut dis, mut sub) = (Vec::new(), Vec::new(), Vec::new());
        let mut last = None;
        for _ in 0..21 {
            let (t, sum, ph) = run(&mut solver);
            assert_eq!(sum.status, Status::Converged, "{}", $name);
            tot.push(t);
            dis.push(ph.discretize);
            sub.push(ph.subproblem);
            last = Some((sum, ph.conic_iterations));
        }
        let (summary, conic_iterations) = last.unwrap();
        (
            Report {
                name: $name,
                summary,
                total: median(&mut tot),
                discretize: median(&mut dis),
                subproblem: median(&mut sub),
                conic_iterations,
            },
            solver,
        )
    }};
}

fn main() {
    std::thread::Builder::new()
        .stack_size(64 << 20)
        .spawn(move || {
            let mut c = Criterion::default().configure_from_args();
            let mut reports = Vec::new();
            let (race, mut qs) = measure!("quadrotor_racing", quadrotor_racing, |_| {});
            let (brach, _) = measure!("brachistochrone", brachistochrone, |_| {});
            let (rocket, _) = measure!("powered_descent", powered_descent, |s| {
                s.settings.tol_defect = 1.0;
            });
            let (avoid, _) = measure!("obstacle_avoidance", obstacle_avoidance, |_| {});
            c.bench_function("scvx/quadrotor_racing cold start", |b| {
                b.iter(|| {
                    qs.reset_guess();
                    black_box(qs.solve(&mut solver_core::scvx::NoObserver))
                })
            });
            reports.push(race);
            reports.push(brach);
            reports.push(rocket);
            reports.push(avoid);
            c.final_summary();
            println!();
            println!(
                "| problem | iterations | conic iterations | objective | final time | solve (median) | discretization | subproblem | per iteration |"
            );
            println!("|---|---|---|---|---|---|---|---|---|");
            for r in &reports {
                let it = r.summary.iterations.max(1) as u32;
                println!(
                    "| {} | {} | {} | {:.6} | {:.6} | {:.3} ms | {:.3} ms | {:.3} ms | {:.3} ms |",
                    r.name,
                    r.summary.iterations,
                    r.conic_iterations,
                    r.summary.objective,
                    r.summary.final_time,
                    r.total.as_secs_f64() * 1e3,
                    r.discretize.as_secs_f64() * 1e3,
                    r.subproblem.as_secs_f64() * 1e3,
                    (r.total / it).as_secs_f64() * 1e3,
                );
            }
            println!(
                "Solver size: quadrotor_racing {} bytes, brachistochrone {} bytes",
                quadrotor_racing::solver::SOLVER_BYTES,
                brachistochrone::solver::SOLVER_BYTES
            );
        })
        .unwrap()
        .join()
        .unwrap();
}
