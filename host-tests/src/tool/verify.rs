//! The comparison of a solve with the reference solver, as the main job and
//! `trajgen verify` print it.

use crate::reference::lockstep::{
    Capture, GeneratedRun, Report, RunComparison, Tolerances, compare_iterations, compare_runs,
};
use crate::reference::{self, Problem, Trajectory};
use solver_core::scvx::{IterationRecord, Layout, Observer, Phase, SubproblemRecord};
use std::path::Path;

/// Forwards everything to two observers (the live table and a capture).
pub struct Tee<'a, A, B>(pub &'a mut A, pub &'a mut B);

impl<A: Observer<f64>, B: Observer<f64>> Observer<f64> for Tee<'_, A, B> {
    fn on_iteration(&mut self, record: &IterationRecord<f64>) {
        self.0.on_iteration(record);
        self.1.on_iteration(record);
    }
    fn on_phase(&mut self, phase: Phase) {
        self.0.on_phase(phase);
        self.1.on_phase(phase);
    }
    fn on_subproblem(&mut self, data: &SubproblemRecord<'_, f64>) {
        self.0.on_subproblem(data);
        self.1.on_subproblem(data);
    }
}

/// A solve to check: its summary and returned trajectory.
#[derive(Clone, Debug)]
pub struct Solved {
    /// Status name.
    pub status: &'static str,
    /// Iterations.
    pub iterations: usize,
    /// Objective.
    pub objective: f64,
    /// Returned trajectory.
    pub trajectory: Trajectory,
}

/// The outcome of a comparison with the reference.
#[derive(Clone, Debug)]
pub struct Verdict {
    /// No quantity beyond its tolerance.
    pub passed: bool,
    /// Per-iteration lockstep comparison.
    pub lockstep: Report,
    /// Independent reference solve against the checked one.
    pub runs: RunComparison,
    /// Reference status.
    pub reference_status: &'static str,
    /// Reference objective.
    pub reference_objective: f64,
    /// Reference wall time, seconds.
    pub reference_time_s: f64,
}

/// Recomputes every captured iteration with the reference built from the
/// problem file `file` (at most `limit` of them) and solves it
/// independently with the reference.
///
/// # Errors
/// The reference's message for a file it cannot build.
pub fn verify(
    file: &Path,
    layout: &Layout<'_, f64>,
    capture: &Capture,
    solved: Solved,
    limit: Option<usize>,
) -> Result<Verdict, String> {
    let pb = Problem::from_file(file).map_err(|e| e.to_string())?;
    if (layout.nx, layout.nu, layout.nodes) != (pb.nx, pb.nu, pb.nodes) {
        return Err(format!(
            "{}: the reference has {} states, {} controls, {} nodes; the solver {}, {}, {}",
            file.display(),
            pb.nx,
            pb.nu,
            pb.nodes,
            layout.nx,
            layout.nu,
            layout.nodes
        ));
    }
    let tol = Tolerances::default();
    let lockstep = compare_iterations(&pb, layout, capture, &tol, limit);
    let refsol = reference::solve(&pb, None);
    let run = GeneratedRun {
        status: solved.status,
        iterations: solved.iterations,
        objective: solved.objective,
        trajectory: solved.trajectory,
        records: &capture.records,
    };
    let runs = compare_runs(&pb, &run, &refsol, &tol);
    Ok(Verdict {
        passed: lockstep.first.is_none() && runs.first.is_none(),
        lockstep,
        runs,
        reference_status: refsol.status.as_str(),
        reference_objective: refsol.objective,
        reference_time_s: refsol.wall_time.as_secs_f64(),
    })
}

impl Verdict {
    /// The verdict in a few lines.
    pub fn text(&self) -> String {
        use std::fmt::Write;
        let mut s = String::new();
        let w = &self.lockstep.worst;
        let _ = writeln!(
            s,
            "lockstep, {} iterations  largest relative differences: x_prop {:.1e}, Phi {:.1e}, Bm {:.1e}, Bp {:.1e}, S {:.1e}; scaled solution {:.1e}, virtual control {:.1e}",
            self.lockstep.iterations.len(),
            w.x_prop,
            w.phi,
            w.bm,
            w.bp,
            w.sd,
            w.solution,
            w.virtual_control
        );
        let _ = writeln!(
            s,
            "independent reference   {} after {} iterations (ours {}), objective {:.10e} (relative difference {:.1e}), trajectory difference {:.1e} scaled, {:.2} s",
            self.reference_status,
            self.runs.iterations.1,
            self.runs.iterations.0,
            self.reference_objective,
            self.runs.objective_rel,
            self.runs.trajectory,
            self.reference_time_s
        );
        match (&self.lockstep.first, &self.runs.first) {
            (None, None) => {
                let _ = writeln!(s, "verdict                 agrees with the reference");
            }
            (Some(d), _) => {
                let _ = writeln!(s, "verdict                 DIVERGES at {d}");
            }
            (None, Some(d)) => {
                let _ = writeln!(
                    s,
                    "verdict                 DIFFERS from the reference solve: {d}"
                );
            }
        }
        s
    }

    /// The verdict as JSON.
    pub fn json(&self) -> serde_json::Value {
        let w = &self.lockstep.worst;
        let first = self
            .lockstep
            .first
            .as_ref()
            .or(self.runs.first.as_ref())
            .map(|d| {
                serde_json::json!({
                    "iteration": d.iteration,
                    "quantity": d.quantity,
                    "location": d.location,
                    "error": d.error,
                    "tolerance": d.tolerance,
                })
            });
        serde_json::json!({
            "passed": self.passed,
            "lockstep_iterations": self.lockstep.iterations.len(),
            "max_discretization_rel": w.x_prop.max(w.phi).max(w.bm).max(w.bp).max(w.sd),
            "max_solution_scaled": w.solution,
            "reference_status": self.reference_status,
            "reference_iterations": self.runs.iterations.1,
            "reference_objective": self.reference_objective,
            "objective_rel": self.runs.objective_rel,
            "trajectory_scaled": self.runs.trajectory,
            "reference_time_s": self.reference_time_s,
            "first_divergence": first,
        })
    }
}
