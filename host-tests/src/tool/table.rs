//! The live per-iteration table of an SCvx solve.

use solver_core::scvx::{IterationRecord, Observer, Phase};
use std::io::Write;
use std::time::{Duration, Instant};

/// One iteration: the runtime's record and the time spent in each phase.
#[derive(Clone, Copy, Debug)]
pub struct Row {
    /// The record of the iteration.
    pub record: IterationRecord<f64>,
    /// Discretization and linearization time, seconds.
    pub discretize_s: f64,
    /// Subproblem assembly and conic solve time, seconds.
    pub subproblem_s: f64,
}

/// Prints one line per SCvx iteration as it arrives (unless quiet) and keeps
/// every row with its time per phase.
#[derive(Debug)]
pub struct LiveTable {
    quiet: bool,
    since: Instant,
    current: Option<Phase>,
    discretize: Duration,
    subproblem: Duration,
    /// The rows so far.
    pub rows: Vec<Row>,
}

impl LiveTable {
    /// A table that prints to standard output unless `quiet`.
    pub fn new(quiet: bool) -> Self {
        LiveTable {
            quiet,
            since: Instant::now(),
            current: None,
            discretize: Duration::ZERO,
            subproblem: Duration::ZERO,
            rows: Vec::new(),
        }
    }

    /// Prints the column header (unless quiet).
    pub fn header(&self) {
        if !self.quiet {
            println!(
                "{:>4} {:>13} {:>10} {:>10} {:>10} {:>10} {:>8} {:>13} {:>9} {:>9}",
                "iter",
                "objective",
                "tf [s]",
                "tr step",
                "virt ctrl",
                "virt buf",
                "weight",
                "subproblem",
                "disc ms",
                "conic ms"
            );
        }
    }

    /// Total time per phase over all rows: (discretize, subproblem) seconds.
    pub fn phase_totals(&self) -> (f64, f64) {
        self.rows.iter().fold((0.0, 0.0), |(d, s), r| {
            (d + r.discretize_s, s + r.subproblem_s)
        })
    }
}

impl Observer<f64> for LiveTable {
    fn on_phase(&mut self, phase: Phase) {
        let now = Instant::now();
        match self.current {
            Some(Phase::Discretize) => self.discretize += now - self.since,
            Some(Phase::Subproblem) => self.subproblem += now - self.since,
            _ => {}
        }
        self.current = Some(phase);
        self.since = now;
    }

    fn on_iteration(&mut self, r: &IterationRecord<f64>) {
        // close the phase that is still open when the record arrives
        self.on_phase(Phase::Done);
        let row = Row {
            record: *r,
            discretize_s: self.discretize.as_secs_f64(),
            subproblem_s: self.subproblem.as_secs_f64(),
        };
        if !self.quiet {
            println!(
                "{:>4} {:>13.6e} {:>10.5} {:>10.3e} {:>10.3e} {:>10.3e} {:>8.3} {:>13} {:>9.3} {:>9.3}",
                r.iteration,
                r.objective,
                r.final_time,
                r.step,
                r.virtual_control,
                r.virtual_buffer,
                r.weight,
                format!("{} ({})", r.conic_status.as_str(), r.conic_iterations),
                row.discretize_s * 1e3,
                row.subproblem_s * 1e3,
            );
            let _ = std::io::stdout().flush();
        }
        self.discretize = Duration::ZERO;
        self.subproblem = Duration::ZERO;
        self.rows.push(row);
    }
}

/// An observer behind a trait object, so that one function can drive a
/// generic `solve` with different observers.
pub struct DynObserver<'a>(pub &'a mut dyn Observer<f64>);

impl Observer<f64> for DynObserver<'_> {
    fn on_iteration(&mut self, record: &IterationRecord<f64>) {
        self.0.on_iteration(record);
    }
    fn on_phase(&mut self, phase: Phase) {
        self.0.on_phase(phase);
    }
    fn on_subproblem(&mut self, data: &solver_core::scvx::SubproblemRecord<'_, f64>) {
        self.0.on_subproblem(data);
    }
}

/// Median of a sample (NaN when empty).
pub fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(|a, b| a.total_cmp(b));
    if v.is_empty() {
        f64::NAN
    } else {
        v[v.len() / 2]
    }
}
