//! Lockstep comparison of a generated solver with the reference.
//!
//! A generated solve is observed through [`Capture`] (the
//! `Observer::on_subproblem` hook hands over the reference trajectory, the
//! discretization and the raw subproblem solution of every iteration). At
//! each captured iteration the reference recomputes, from the same
//! reference trajectory and trust-region weight, the discretization of
//! every interval and the subproblem solution, and [`compare_iterations`]
//! reports the first iteration and quantity whose difference exceeds its
//! tolerance. [`compare_runs`] compares two independent solves (iterations,
//! objective, final trajectory).
//!
//! # Tolerances and why
//!
//! * Discretization (`x_prop`, `Phi`, `Bm`, `Bp`, `S`), normwise relative
//!   per interval and matrix, against the reference's own fixed-step RK4
//!   with the generated crate's substeps: [`Tolerances::discretization`] =
//!   1e-9. Same method, independent implementation (dense matrices,
//!   dual-number Jacobians through the interpreter, against sparse emitted
//!   symbolic Jacobians): only rounding separates them (measured 1e-15 to
//!   1e-12 relative), while a wrong Jacobian entry changes these matrices at
//!   the 1e-4 level or more. The truncation error of RK4 itself is measured
//!   separately against the adaptive integrator (relative tolerance 1e-10)
//!   at the first and last iteration and reported as
//!   [`Report::truncation`] (from 1e-10 on smooth dynamics to 1e-4 where a
//!   CTCS integrand `max(0, g)^2` has a kink inside an interval).
//! * Subproblem solution (states, controls, dilations in scaled units),
//!   absolute in scaled units: at most `max(`[`Tolerances::solution`]`,
//!   sqrt(delta / w))` with `delta = `[`Tolerances::conic_gap`]` * max(1,
//!   |J|)`. The subproblem is strongly convex in these variables (`P = 2 w I`
//!   from the trust region, `w` the weight), so a feasible point whose
//!   objective is within `delta` of the optimum lies within `sqrt(delta / w)`
//!   of the minimizer; the generated interior-point solver stops at a
//!   relative gap of 1e-8 (`J` the subproblem objective, from the
//!   reference), or of 5e-5 when it reports `AlmostSolved` (accepted by the
//!   loop), the reference at 1e-10. The scaled virtual control follows
//!   from the dynamics rows, which mix a handful of O(1) scaled entries, and
//!   gets ten times that bound.
//! * Final trajectory of two independent solves (the reference with the
//!   same RK4 discretization), [`Tolerances::trajectory`] = 5e-3 scaled: the
//!   returned iterate is the last subproblem solution, accurate to the
//!   solution bound above, which reaches a few 1e-3 as the adapted weight
//!   falls to `w0 / max_weight_scaling` (measured 1e-5 to 2e-3). The
//!   objective is the sharper measure: [`Tolerances::objective`] = 1e-5
//!   relative, since both loops stop when the squared scaled step is below
//!   `tol_trust_region` (1e-4), so the returned iterates are not the exact
//!   local solution, and the subproblem errors accumulate over the
//!   iterations; measured 1e-9 to 2e-6 where both follow the same path.

use solver_core::scvx::{IterationRecord, Layout, Observer, SubproblemRecord};

use super::problem::{Integrator, Problem};
use super::solver::{self, Scaling, Solution, Trajectory};

/// What a generated solver computed in one iteration.
#[derive(Clone, Debug)]
pub struct Snapshot {
    /// Iteration, from 1.
    pub iteration: usize,
    /// Trust-region weight used.
    pub weight: f64,
    /// Objective weight used (zero in a restoration step).
    pub cost_weight: f64,
    /// RK4 substeps of the discretization.
    pub substeps: usize,
    /// Reference trajectory the subproblem was built about.
    pub reference: Trajectory,
    /// Interval results `[x | Phi | Bm | Bp | S]`.
    pub discretization: Vec<f64>,
    /// Raw subproblem solution (the crate's scaled columns).
    pub solution: Vec<f64>,
}

/// An observer that records every iteration of a generated solve.
#[derive(Clone, Debug, Default)]
pub struct Capture {
    /// One snapshot per solved subproblem.
    pub snapshots: Vec<Snapshot>,
    /// The iteration records.
    pub records: Vec<IterationRecord<f64>>,
}

impl Observer<f64> for Capture {
    fn on_iteration(&mut self, record: &IterationRecord<f64>) {
        self.records.push(*record);
    }
    fn on_subproblem(&mut self, r: &SubproblemRecord<'_, f64>) {
        self.snapshots.push(Snapshot {
            iteration: r.iteration,
            weight: r.weight,
            cost_weight: r.cost_weight,
            substeps: r.substeps,
            reference: Trajectory {
                x: r.x.to_vec(),
                u: r.u.to_vec(),
                s: r.s.to_vec(),
            },
            discretization: r.discretization.to_vec(),
            solution: r.solution.to_vec(),
        });
    }
}

/// Tolerances of the comparison (see the module documentation).
#[derive(Clone, Copy, Debug)]
pub struct Tolerances {
    /// Normwise relative difference of each discretization matrix.
    pub discretization: f64,
    /// Floor of the difference of subproblem solutions in scaled units.
    pub solution: f64,
    /// Relative duality gap at which the generated conic solver stops.
    pub conic_gap: f64,
    /// Its gap when it reports an almost-solved subproblem (which the loop
    /// accepts).
    pub conic_gap_reduced: f64,
    /// Difference of final trajectories in scaled units.
    pub trajectory: f64,
    /// Relative difference of final objectives.
    pub objective: f64,
}

impl Default for Tolerances {
    fn default() -> Self {
        Tolerances {
            discretization: 1e-9,
            solution: 1e-6,
            conic_gap: 1e-8,
            conic_gap_reduced: 5e-5,
            trajectory: 5e-3,
            objective: 1e-5,
        }
    }
}

/// The first quantity found beyond its tolerance.
#[derive(Clone, Debug, PartialEq)]
pub struct Divergence {
    /// Iteration, from 1.
    pub iteration: usize,
    /// Quantity: `x_prop`, `Phi`, `Bm`, `Bp`, `S`, `solution`,
    /// `virtual_control`, `objective`, `trajectory`, `iterations`, `status`.
    pub quantity: &'static str,
    /// Where (interval, entry).
    pub location: String,
    /// The measured difference.
    pub error: f64,
    /// Its tolerance.
    pub tolerance: f64,
}

impl std::fmt::Display for Divergence {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "iteration {}: {} {} differs by {:.3e} (tolerance {:.1e})",
            self.iteration, self.quantity, self.location, self.error, self.tolerance
        )
    }
}

/// Largest differences found in one iteration.
#[derive(Clone, Copy, Debug, Default)]
pub struct IterationErrors {
    /// Iteration.
    pub iteration: usize,
    /// Propagated state (the defect term).
    pub x_prop: f64,
    /// Transition matrix.
    pub phi: f64,
    /// Control matrix of the start node.
    pub bm: f64,
    /// Control matrix of the end node.
    pub bp: f64,
    /// Dilation column.
    pub sd: f64,
    /// Subproblem solution (states, controls, dilations), scaled.
    pub solution: f64,
    /// Virtual control, scaled.
    pub virtual_control: f64,
}

/// One discretization quantity of one interval: name, generated values,
/// reference values, columns, and the running maximum to update.
type Part<'a> = (&'static str, Vec<f64>, Vec<f64>, usize, &'a mut f64);

/// Result of [`compare_iterations`].
#[derive(Clone, Debug, Default)]
pub struct Report {
    /// Per compared iteration.
    pub iterations: Vec<IterationErrors>,
    /// The first divergence, if any.
    pub first: Option<Divergence>,
    /// Largest error over all iterations per quantity (same fields).
    pub worst: IterationErrors,
    /// Largest normwise relative difference of the generated
    /// discretization from the adaptive integrator, over every matrix of the
    /// first and last compared iterations: the RK4 truncation error.
    pub truncation: f64,
}

impl Report {
    /// One line for a user: the first divergence, or agreement with the
    /// largest differences found.
    pub fn verdict(&self) -> String {
        match &self.first {
            Some(d) => format!("differs from the reference: {d}"),
            None => format!(
                "agrees with the reference over {} iterations (discretization within {:.1e}, subproblem solutions within {:.1e} scaled)",
                self.iterations.len(),
                [
                    self.worst.x_prop,
                    self.worst.phi,
                    self.worst.bm,
                    self.worst.bp,
                    self.worst.sd
                ]
                .into_iter()
                .fold(0.0, f64::max),
                self.worst.solution.max(self.worst.virtual_control)
            ),
        }
    }

    fn note(&mut self, d: Divergence) {
        if self.first.is_none() {
            self.first = Some(d);
        }
    }
}

/// `max |g - r| / max(max |r|, max |g|, 1e-6)` and the position of the
/// worst entry: relative to the matrix's size, absolute for matrices whose
/// entries are all below 1e-6 (where rounding is far below any tolerance).
fn normwise(g: &[f64], r: &[f64]) -> (f64, usize) {
    if g.len() != r.len() {
        return (f64::INFINITY, 0);
    }
    let big = |v: &[f64]| v.iter().fold(0.0f64, |a, e| a.max(e.abs()));
    let scale = big(r).max(big(g)).max(1e-6);
    let mut worst = (0.0, 0);
    for (t, (a, b)) in g.iter().zip(r).enumerate() {
        let e = (a - b).abs();
        if e > worst.0 || !e.is_finite() {
            worst = (if e.is_finite() { e } else { f64::INFINITY }, t);
        }
    }
    (worst.0 / scale, worst.1)
}

/// Compares every captured iteration (at most `limit`) with the reference
/// recomputed at the same reference trajectory and weight.
///
/// # Panics
/// When the layout's sizes do not match the problem (a harness bug).
pub fn compare_iterations(
    pb: &Problem,
    lay: &Layout<'_, f64>,
    cap: &Capture,
    tol: &Tolerances,
    limit: Option<usize>,
) -> Report {
    compare_iterations_with(pb, lay, cap, tol, limit, true)
}

/// As [`compare_iterations`]; `truncation` selects whether the RK4
/// truncation error is measured against the adaptive integrator (slow for
/// dynamics with large loops).
///
/// # Panics
/// When the layout's sizes do not match the problem (a harness bug).
pub fn compare_iterations_with(
    pb: &Problem,
    lay: &Layout<'_, f64>,
    cap: &Capture,
    tol: &Tolerances,
    limit: Option<usize>,
    truncation: bool,
) -> Report {
    let (nx, nu, nn) = (pb.nx, pb.nu, pb.nodes);
    assert_eq!(
        (lay.nx, lay.nu, lay.nodes),
        (nx, nu, nn),
        "layout of another problem"
    );
    let w = 1 + nx + 2 * nu + 1;
    let rl = nx * w;
    let sc = Scaling::of(pb);
    let mut rep = Report::default();
    let mut rk4 = pb.clone();
    rk4.settings.integrator = Integrator::Rk4 {
        substeps: pb.settings.substeps,
    };
    let mut exact = pb.clone();
    exact.settings.integrator = Integrator::Adaptive;
    let pb = &rk4;
    let taken: Vec<&Snapshot> = cap
        .snapshots
        .iter()
        .take(limit.unwrap_or(usize::MAX))
        .collect();
    for (t, snap) in taken.iter().enumerate() {
        if truncation
            && (t == 0 || t + 1 == taken.len())
            && let Ok(lin) = solver::linearize(&exact, &snap.reference)
        {
            for (k, d) in lin.intervals.iter().enumerate() {
                let g = &snap.discretization[k * rl..(k + 1) * rl];
                for (c0, n, r) in [
                    (0, 1, d.xprop.iter().map(|v| vec![*v]).collect::<Vec<_>>()),
                    (1, nx, d.phi.clone()),
                    (1 + nx, nu, d.bm.clone()),
                    (1 + nx + nu, nu, d.bp.clone()),
                    (w - 1, 1, d.sd.iter().map(|v| vec![*v]).collect()),
                ] {
                    let gv: Vec<f64> = (0..nx)
                        .flat_map(|i| (c0..c0 + n).map(move |c| g[i * w + c]))
                        .collect();
                    let rv: Vec<f64> = r.into_iter().flatten().collect();
                    rep.truncation = rep.truncation.max(normwise(&gv, &rv).0);
                }
            }
        }
        let it = snap.iteration;
        let mut errs = IterationErrors {
            iteration: it,
            ..IterationErrors::default()
        };
        let integrator = Integrator::Rk4 {
            substeps: snap.substeps,
        };
        let lin = match solver::linearize_with(pb, integrator, &snap.reference) {
            Ok(l) => l,
            Err(e) => {
                rep.note(Divergence {
                    iteration: it,
                    quantity: "x_prop",
                    location: format!("(reference integration failed: {e:?})"),
                    error: f64::INFINITY,
                    tolerance: tol.discretization,
                });
                break;
            }
        };
        for (k, d) in lin.intervals.iter().enumerate() {
            let g = &snap.discretization[k * rl..(k + 1) * rl];
            let col = |c0: usize, n: usize| -> Vec<f64> {
                (0..nx)
                    .flat_map(|i| (c0..c0 + n).map(move |c| g[i * w + c]))
                    .collect()
            };
            let flat = |m: &[Vec<f64>]| -> Vec<f64> { m.iter().flatten().copied().collect() };
            let parts: [Part<'_>; 5] = [
                ("x_prop", col(0, 1), d.xprop.clone(), 1, &mut errs.x_prop),
                ("Phi", col(1, nx), flat(&d.phi), nx, &mut errs.phi),
                ("Bm", col(1 + nx, nu), flat(&d.bm), nu, &mut errs.bm),
                ("Bp", col(1 + nx + nu, nu), flat(&d.bp), nu, &mut errs.bp),
                ("S", col(w - 1, 1), d.sd.clone(), 1, &mut errs.sd),
            ];
            for (name, gv, rv, ncol, slot) in parts {
                let (e, at) = normwise(&gv, &rv);
                *slot = slot.max(e);
                if e > tol.discretization {
                    let (i, j) = (at / ncol.max(1), at % ncol.max(1));
                    rep.note(Divergence {
                        iteration: it,
                        quantity: name,
                        location: format!(
                            "interval {k} entry ({i}, {j}): generated {:.9e}, reference {:.9e}",
                            gv[at], rv[at]
                        ),
                        error: e,
                        tolerance: tol.discretization,
                    });
                }
            }
        }
        let step =
            solver::subproblem_with_cost(pb, &lin, &snap.reference, snap.weight, snap.cost_weight);
        if !solver::solved(step.status) {
            rep.note(Divergence {
                iteration: it,
                quantity: "solution",
                location: format!("(reference subproblem {:?})", step.status),
                error: f64::INFINITY,
                tolerance: tol.solution,
            });
        } else {
            let z = &snap.solution;
            let mut worst = (0.0f64, String::new());
            let mut upd = |e: f64, what: String| {
                if e > worst.0 || !e.is_finite() {
                    worst = (e, what);
                }
            };
            for k in 0..nn {
                for i in 0..nx {
                    let (s, c) = sc.x[i];
                    let g = s * z.get(lay.xcol(k, i)).copied().unwrap_or(f64::NAN) + c;
                    upd(
                        (g - step.next.x[k * nx + i]).abs() / s,
                        format!("x[{k}][{i}]"),
                    );
                }
                for j in 0..nu {
                    let (s, c) = sc.u[j];
                    let g = s * z.get(lay.ucol(k, j)).copied().unwrap_or(f64::NAN) + c;
                    upd(
                        (g - step.next.u[k * nu + j]).abs() / s,
                        format!("u[{k}][{j}]"),
                    );
                }
            }
            for k in 0..nn - 1 {
                let (s, c) = sc.s;
                let g = s * z.get(lay.scol(k)).copied().unwrap_or(f64::NAN) + c;
                upd((g - step.next.s[k]).abs() / s, format!("s[{k}]"));
            }
            errs.solution = worst.0;
            let conic = cap
                .records
                .iter()
                .find(|r| r.iteration == it)
                .map(|r| r.conic_status);
            let gap = if conic == Some(solver_core::conic::Status::AlmostSolved) {
                tol.conic_gap_reduced
            } else {
                tol.conic_gap
            };
            let bound = tol
                .solution
                .max((gap * step.objective.abs().max(1.0) / snap.weight).sqrt());
            let conic_name = conic.map_or("unknown", |c| c.as_str());
            if worst.0 > bound || !worst.0.is_finite() {
                rep.note(Divergence {
                    iteration: it,
                    quantity: "solution",
                    location: format!(
                        "{} (generated conic status {conic_name}, reference {:?})",
                        worst.1, step.status
                    ),
                    error: worst.0,
                    tolerance: bound,
                });
            }
            let mut vworst = (0.0f64, String::new());
            for k in 0..nn - 1 {
                for i in 0..nx {
                    let a = z.get(lay.vcol(k, i, false)).copied().unwrap_or(f64::NAN);
                    let b = z.get(lay.vcol(k, i, true)).copied().unwrap_or(f64::NAN);
                    let e = ((a - b) - step.virtual_control[k * nx + i]).abs();
                    if e > vworst.0 || !e.is_finite() {
                        vworst = (e, format!("interval {k} state {i}"));
                    }
                }
            }
            errs.virtual_control = vworst.0;
            if vworst.0 > 10.0 * bound || !vworst.0.is_finite() {
                rep.note(Divergence {
                    iteration: it,
                    quantity: "virtual_control",
                    location: vworst.1,
                    error: vworst.0,
                    tolerance: 10.0 * bound,
                });
            }
        }
        let wst = &mut rep.worst;
        wst.x_prop = wst.x_prop.max(errs.x_prop);
        wst.phi = wst.phi.max(errs.phi);
        wst.bm = wst.bm.max(errs.bm);
        wst.bp = wst.bp.max(errs.bp);
        wst.sd = wst.sd.max(errs.sd);
        wst.solution = wst.solution.max(errs.solution);
        wst.virtual_control = wst.virtual_control.max(errs.virtual_control);
        rep.iterations.push(errs);
    }
    rep
}

/// Checks that a generated crate's layout and settings describe the same
/// problem as `pb` (sizes, bounds, boundary values, dilation and time
/// bounds, objective, weights and tolerances), so that a crate left behind
/// by an edit of its `.traj` file is named as such instead of showing up as
/// a numerical difference.
///
/// # Errors
/// The first field that differs.
pub fn same_problem(
    pb: &Problem,
    lay: &Layout<'_, f64>,
    settings: &solver_core::scvx::Settings<f64>,
) -> Result<(), String> {
    let st = &pb.settings;
    let checks: [(&str, bool); 14] = [
        (
            "sizes",
            (lay.nx, lay.nu, lay.nodes) == (pb.nx, pb.nu, pb.nodes),
        ),
        (
            "state bounds",
            lay.state_lower == pb.state_lower.as_slice()
                && lay.state_upper == pb.state_upper.as_slice(),
        ),
        (
            "control bounds",
            lay.control_lower == pb.control_lower.as_slice()
                && lay.control_upper == pb.control_upper.as_slice(),
        ),
        ("initial state", lay.initial == pb.initial.as_slice()),
        ("final state", lay.final_ == pb.final_.as_slice()),
        ("dilation bounds", lay.dilation == pb.dilation),
        (
            "objective",
            lay.objective_time == pb.objective_time
                && lay.objective_final == pb.objective_final.as_slice(),
        ),
        ("CTCS states", lay.ctcs == pb.ctcs.as_slice()),
        (
            "trust-region weight",
            settings.trust_region_weight == st.trust_region_weight,
        ),
        (
            "virtual-control weight",
            settings.virtual_control_weight == st.virtual_control_weight,
        ),
        (
            "virtual-buffer weight",
            settings.virtual_buffer_weight == st.virtual_buffer_weight,
        ),
        ("cost weight", settings.cost_weight == st.cost_weight),
        (
            "tolerances",
            (
                settings.tol_trust_region,
                settings.tol_virtual_control,
                settings.tol_virtual_buffer,
                settings.ctcs_tolerance,
            ) == (
                st.tol_trust_region,
                st.tol_virtual_control,
                st.tol_virtual_buffer,
                st.ctcs_tolerance,
            ),
        ),
        (
            "iteration limit and substeps",
            (settings.max_iterations, settings.substeps) == (st.max_iterations, st.substeps),
        ),
    ];
    match checks.iter().find(|(_, ok)| !ok) {
        Some((what, _)) => Err(format!(
            "the generated crate and its problem description differ in: {what} (regenerate the crate)"
        )),
        None => Ok(()),
    }
}

/// The generated side of an independent-run comparison.
#[derive(Clone, Debug)]
pub struct GeneratedRun<'a> {
    /// Status name (`solver_core::scvx::Status::as_str`).
    pub status: &'static str,
    /// Iterations.
    pub iterations: usize,
    /// Objective.
    pub objective: f64,
    /// Returned trajectory.
    pub trajectory: Trajectory,
    /// Iteration records.
    pub records: &'a [IterationRecord<f64>],
}

/// Result of [`compare_runs`].
#[derive(Clone, Debug)]
pub struct RunComparison {
    /// Relative difference of the objectives.
    pub objective_rel: f64,
    /// Largest scaled difference of the returned trajectories.
    pub trajectory: f64,
    /// Iterations (generated, reference).
    pub iterations: (usize, usize),
    /// Per iteration, relative difference of the recorded objectives.
    pub record_objective_rel: Vec<f64>,
    /// First iteration whose records differ: trust-region weight changed
    /// differently, or the objective beyond the objective tolerance.
    pub first_record_difference: Option<(usize, &'static str)>,
    /// The first divergence beyond tolerance, if any.
    pub first: Option<Divergence>,
}

/// Compares a generated solve with an independent reference solve.
pub fn compare_runs(
    pb: &Problem,
    generated: &GeneratedRun<'_>,
    reference: &Solution,
    tol: &Tolerances,
) -> RunComparison {
    let sc = Scaling::of(pb);
    let (nx, nu) = (pb.nx, pb.nu);
    let rel = |a: f64, b: f64| (a - b).abs() / b.abs().max(1e-12);
    let record_objective_rel: Vec<f64> = generated
        .records
        .iter()
        .zip(&reference.records)
        .map(|(g, r)| rel(g.objective, r.objective))
        .collect();
    let first_record_difference =
        generated
            .records
            .iter()
            .zip(&reference.records)
            .find_map(|(g, r)| {
                if (g.weight - r.weight).abs() > 1e-12 * r.weight.abs() {
                    Some((g.iteration, "trust-region weight"))
                } else if rel(g.objective, r.objective) > tol.objective {
                    Some((g.iteration, "objective"))
                } else {
                    None
                }
            });
    let mut traj = 0.0f64;
    let g = &generated.trajectory;
    for (t, (a, b)) in g.x.iter().zip(&reference.x).enumerate() {
        traj = traj.max((a - b).abs() / sc.x[t % nx].0);
    }
    for (t, (a, b)) in g.u.iter().zip(&reference.u).enumerate() {
        traj = traj.max((a - b).abs() / sc.u[t % nu.max(1)].0);
    }
    for (a, b) in g.s.iter().zip(&reference.s) {
        traj = traj.max((a - b).abs() / sc.s.0);
    }
    let objective_rel = rel(generated.objective, reference.objective);
    let mut first = None;
    let last = generated.iterations.max(reference.iterations);
    if generated.status != reference.status.as_str() {
        first = Some(Divergence {
            iteration: last,
            quantity: "status",
            location: format!(
                "generated {}, reference {}",
                generated.status,
                reference.status.as_str()
            ),
            error: f64::INFINITY,
            tolerance: 0.0,
        });
    } else if objective_rel > tol.objective || !objective_rel.is_finite() {
        first = Some(Divergence {
            iteration: last,
            quantity: "objective",
            location: format!(
                "generated {:.12e}, reference {:.12e}",
                generated.objective, reference.objective
            ),
            error: objective_rel,
            tolerance: tol.objective,
        });
    } else if traj > tol.trajectory || !traj.is_finite() {
        first = Some(Divergence {
            iteration: last,
            quantity: "trajectory",
            location: "final".into(),
            error: traj,
            tolerance: tol.trajectory,
        });
    }
    RunComparison {
        objective_rel,
        trajectory: traj,
        iterations: (generated.iterations, reference.iterations),
        record_objective_rel,
        first_record_difference,
        first,
    }
}
