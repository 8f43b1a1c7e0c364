//! The reference SCvx (penalized trust region) loop: linearization by the
//! adaptive integrator, the convex subproblem assembled as sparse triplets
//! and solved by Clarabel, and the same update and stopping rules as the
//! generated solvers (see `solver_core::scvx`):
//!
//! * variables scaled from the bounds, `x = Sx xh + cx` with
//!   `Sx = max(1, (hi - lo) / 2)`, `cx = (hi + lo) / 2` (scale one and
//!   center zero without both bounds), the same for controls and dilation;
//! * cost `w_cost J + w_tr ||z - zbar||^2 + w_vc ||nu||_1 + w_vb ||b||_1`,
//!   `J` in scaled units (final time over the scale of its bounds,
//!   final-state terms over their state scales);
//! * merit `w_cost J + w_vc (scaled defect 1-norm) + w_vb (nonconvex
//!   violation)`, trust-region weight times or over `trust_region_factor`
//!   when the actual-over-predicted merit decrease is below 0.1 or above 0.8,
//!   clamped to `max_weight_scaling` around the initial weight;
//! * converged when a subproblem's step, virtual control and buffers are
//!   below their tolerances and the next linearization finds the largest
//!   scaled nonlinear defect below `tol_defect`, every nonlinear CTCS
//!   increment within twice its allowance plus `tol_defect` (scaled) and
//!   within [`CTCS_SLACK`] allowances (the runtime's rule), and the
//!   nonconvex violation below the buffer tolerance; with fixed-step RK4
//!   the same test must also hold on the integration with twice the
//!   substeps, and when it does not, the loop goes on with the doubled
//!   substeps (up to [`MAX_SUBSTEP_FACTOR`] times the initial ones);
//!   otherwise the best-merit iterate is returned;
//! * end-game: with fixed-step RK4 and `endgame_refine`, the subproblem
//!   after a step at most `endgame_step` is built on the integration with
//!   twice the substeps (the convergence test evaluates both).

use std::time::{Duration, Instant};

use clarabel::algebra::CscMatrix;
use clarabel::solver::{
    DefaultSettings, DefaultSolver, IPSolver, NonnegativeConeT, SecondOrderConeT, SolverStatus,
    SupportedConeT, ZeroConeT,
};

use super::integrate::{self, Interval};
use super::problem::{Class, Form, Integrator, Problem, Time};
use solver_core::scvx::{CTCS_SLACK, MAX_SUBSTEP_FACTOR};

/// How a reference solve ended (the meanings of `solver_core::scvx::Status`).
#[derive(Clone, Debug, PartialEq)]
pub enum Status {
    /// Step, virtual control and buffers below tolerance, defects confirmed.
    Converged,
    /// Iteration limit; the best iterate is returned.
    IterationLimit,
    /// Clarabel did not solve a subproblem (its status inside).
    SubproblemFailure(SolverStatus),
    /// The dynamics, a constraint or the integration failed.
    EvaluationFailure,
    /// NaN or infinity in the data, inconsistent bounds.
    InvalidInput,
}

impl Status {
    /// The name used in reports, the same words as the generated status.
    pub fn as_str(&self) -> &'static str {
        match self {
            Status::Converged => "Converged",
            Status::IterationLimit => "IterationLimit",
            Status::SubproblemFailure(_) => "SubproblemFailure",
            Status::EvaluationFailure => "EvaluationFailure",
            Status::InvalidInput => "InvalidInput",
        }
    }
}

/// One record per iteration (the fields of `solver_core::scvx::IterationRecord`).
#[derive(Clone, Debug)]
pub struct Record {
    /// Iteration, from 1.
    pub iteration: usize,
    /// Objective (physical) of the subproblem solution.
    pub objective: f64,
    /// Final time of the subproblem solution.
    pub final_time: f64,
    /// Sum of squares of the scaled step.
    pub step: f64,
    /// Scaled 1-norm of the virtual control.
    pub virtual_control: f64,
    /// 1-norm of the buffers.
    pub virtual_buffer: f64,
    /// Scaled 1-norm of the nonlinear defects of the reference.
    pub defect: f64,
    /// Trust-region weight used.
    pub weight: f64,
    /// Actual over predicted merit decrease of the previous step.
    pub ratio: f64,
    /// Clarabel iterations.
    pub conic_iterations: usize,
}

/// Result of a reference solve.
#[derive(Clone, Debug)]
pub struct Solution {
    /// How it ended.
    pub status: Status,
    /// Iterations taken.
    pub iterations: usize,
    /// Objective of the returned trajectory (physical).
    pub objective: f64,
    /// Final time of the returned trajectory.
    pub final_time: f64,
    /// Largest virtual-control entry of the last subproblem (physical).
    pub max_virtual_control: f64,
    /// States, node-major.
    pub x: Vec<f64>,
    /// Controls, node-major.
    pub u: Vec<f64>,
    /// Dilation per interval.
    pub s: Vec<f64>,
    /// One record per iteration.
    pub records: Vec<Record>,
    /// Wall time of the solve.
    pub wall_time: Duration,
}

/// A trajectory: states and controls node-major, dilation per interval.
#[derive(Clone, Debug, PartialEq)]
pub struct Trajectory {
    /// States.
    pub x: Vec<f64>,
    /// Controls.
    pub u: Vec<f64>,
    /// Dilations.
    pub s: Vec<f64>,
}

/// Scale and center of a pair of bounds.
pub fn scale_of(lo: Option<f64>, hi: Option<f64>) -> (f64, f64) {
    match (lo, hi) {
        (Some(a), Some(b)) => (((b - a) * 0.5).max(1.0), (a + b) * 0.5),
        _ => (1.0, 0.0),
    }
}

/// Scales of the problem's variables.
#[derive(Clone, Debug)]
pub struct Scaling {
    /// State scales and centers.
    pub x: Vec<(f64, f64)>,
    /// Control scales and centers.
    pub u: Vec<(f64, f64)>,
    /// Dilation scale and center.
    pub s: (f64, f64),
    /// Scale of the final-time objective term.
    pub time: f64,
}

impl Scaling {
    /// The scaling of `pb`.
    pub fn of(pb: &Problem) -> Self {
        Scaling {
            x: (0..pb.nx)
                .map(|i| scale_of(pb.state_lower[i], pb.state_upper[i]))
                .collect(),
            u: (0..pb.nu)
                .map(|j| scale_of(pb.control_lower[j], pb.control_upper[j]))
                .collect(),
            s: scale_of(Some(pb.dilation.0), Some(pb.dilation.1)),
            time: match pb.time {
                Time::Free { lower, upper } => scale_of(Some(lower), Some(upper)).0,
                Time::Fixed(_) => 1.0,
            },
        }
    }
}

/// Values and dense Jacobians of one constraint instance.
#[derive(Clone, Debug)]
pub struct Instance {
    /// Constraint index.
    pub constraint: usize,
    /// Node.
    pub node: usize,
    /// Map value.
    pub c: Vec<f64>,
    /// State Jacobian.
    pub jx: Vec<Vec<f64>>,
    /// Control Jacobian.
    pub ju: Vec<Vec<f64>>,
}

/// The linearization about a reference trajectory.
#[derive(Clone, Debug)]
pub struct Linearization {
    /// One discretization per interval.
    pub intervals: Vec<Interval>,
    /// Every constraint instance, in the order of the description.
    pub instances: Vec<Instance>,
}

/// Integrates every interval and evaluates every constraint instance.
///
/// # Errors
/// The integration or an evaluation left the finite numbers.
pub fn linearize(pb: &Problem, r: &Trajectory) -> Result<Linearization, integrate::IntegrateError> {
    linearize_with(pb, pb.settings.integrator, r)
}

/// [`linearize`] with `integrator` instead of the settings' one.
///
/// # Errors
/// The integration or an evaluation left the finite numbers.
pub fn linearize_with(
    pb: &Problem,
    integrator: Integrator,
    r: &Trajectory,
) -> Result<Linearization, integrate::IntegrateError> {
    let (nx, nu) = (pb.nx, pb.nu);
    let dtau = 1.0 / pb.intervals() as f64;
    let mut intervals = Vec::with_capacity(pb.intervals());
    for k in 0..pb.intervals() {
        intervals.push(integrate::interval_with(
            pb,
            integrator,
            pb.settings.hold,
            dtau,
            &r.x[k * nx..(k + 1) * nx],
            &r.u[k * nu..(k + 1) * nu],
            &r.u[(k + 1) * nu..(k + 2) * nu],
            r.s[k],
        )?);
    }
    let mut instances = Vec::new();
    for (ci, c) in pb.constraints.iter().enumerate() {
        for &(node, elem) in &c.at {
            let (cv, jx, ju) = pb.constraint(
                ci,
                elem,
                &r.x[node * nx..(node + 1) * nx],
                &r.u[node * nu..(node + 1) * nu],
            );
            let finite = cv
                .iter()
                .chain(jx.iter().flatten())
                .chain(ju.iter().flatten());
            if !finite.into_iter().all(|v| v.is_finite()) {
                return Err(integrate::IntegrateError::NonFinite);
            }
            instances.push(Instance {
                constraint: ci,
                node,
                c: cv,
                jx,
                ju,
            });
        }
    }
    Ok(Linearization {
        intervals,
        instances,
    })
}

/// Columns of the reference subproblem: stage by stage, node `k` holds
/// `[x_k, u_k]` and, for `k < N - 1`, `[s_k, nu+_k, nu-_k]`; the buffers
/// come last.
#[derive(Clone, Copy, Debug)]
pub struct Columns {
    nx: usize,
    nu: usize,
    nodes: usize,
}

impl Columns {
    /// The columns of the subproblem of `pb`.
    pub fn of(pb: &Problem) -> Self {
        Columns {
            nx: pb.nx,
            nu: pb.nu,
            nodes: pb.nodes,
        }
    }
    fn stage(&self) -> usize {
        self.nx + self.nu + 1 + 2 * self.nx
    }
    /// State `i` of node `k`.
    pub fn x(&self, k: usize, i: usize) -> usize {
        k * self.stage() + i
    }
    /// Control `j` of node `k`.
    pub fn u(&self, k: usize, j: usize) -> usize {
        k * self.stage() + self.nx + j
    }
    /// Dilation of interval `k`.
    pub fn s(&self, k: usize) -> usize {
        k * self.stage() + self.nx + self.nu
    }
    /// `nu+` (`neg = false`) or `nu-` of state `i` in interval `k`.
    pub fn v(&self, k: usize, i: usize, neg: bool) -> usize {
        k * self.stage() + self.nx + self.nu + 1 + if neg { self.nx } else { 0 } + i
    }
    /// First buffer.
    pub fn buffers(&self) -> usize {
        (self.nodes - 1) * self.stage() + self.nx + self.nu
    }
}

/// The solution of one subproblem, in physical units.
#[derive(Clone, Debug)]
pub struct Step {
    /// The new trajectory.
    pub next: Trajectory,
    /// Virtual control `nu+ - nu-` per interval and state (scaled).
    pub virtual_control: Vec<f64>,
    /// Buffers, instance after instance.
    pub buffers: Vec<f64>,
    /// Clarabel's status.
    pub status: SolverStatus,
    /// Clarabel's iterations.
    pub iterations: usize,
    /// Wall time of the Clarabel solve.
    pub solve_time: Duration,
    /// Subproblem objective `1/2 z'Pz + q'z` at the solution.
    pub objective: f64,
}

struct Rows {
    // equalities
    ai: Vec<usize>,
    aj: Vec<usize>,
    av: Vec<f64>,
    b: Vec<f64>,
    // inequalities
    gi: Vec<usize>,
    gj: Vec<usize>,
    gv: Vec<f64>,
    h: Vec<f64>,
    // second-order cones: entries relative to the cone's first row
    cones: Vec<Cone>,
}

/// Entries `(row within the cone, column, value)` of `G` and the values of
/// `h` of one second-order cone.
type Cone = (Vec<(usize, usize, f64)>, Vec<f64>);

impl Rows {
    fn eq(&mut self, entries: &[(usize, f64)], rhs: f64) {
        let r = self.b.len();
        for &(c, v) in entries {
            self.ai.push(r);
            self.aj.push(c);
            self.av.push(v);
        }
        self.b.push(rhs);
    }
    fn le(&mut self, entries: &[(usize, f64)], rhs: f64) {
        let r = self.h.len();
        for &(c, v) in entries {
            self.gi.push(r);
            self.gj.push(c);
            self.gv.push(v);
        }
        self.h.push(rhs);
    }
}

/// The affine map of one linearized constraint row in the scaled columns:
/// `c(zbar) + J (z - zbar)` as `(entries, constant)`.
fn lin_row(
    pb: &Problem,
    sc: &Scaling,
    cols: &Columns,
    r: &Trajectory,
    inst: &Instance,
    row: usize,
) -> (Vec<(usize, f64)>, f64) {
    let (nx, nu, k) = (pb.nx, pb.nu, inst.node);
    let mut e = Vec::new();
    let mut konst = inst.c[row];
    for j in 0..nx {
        let d = inst.jx[row][j];
        if d != 0.0 {
            let (s, _) = sc.x[j];
            e.push((cols.x(k, j), d * s));
            konst -= d * r.x[k * nx + j];
            konst += d * sc.x[j].1;
            // d * (x - xbar) = d*s*xh + d*(c - xbar)
        }
    }
    for j in 0..nu {
        let d = inst.ju[row][j];
        if d != 0.0 {
            let (s, c) = sc.u[j];
            e.push((cols.u(k, j), d * s));
            konst += d * (c - r.u[k * nu + j]);
        }
    }
    (e, konst)
}

/// Clarabel settings of the reference subproblem: tighter than the
/// generated solver's 1e-8 so the comparison measures the generated
/// solver's error.
pub fn clarabel_settings() -> DefaultSettings<f64> {
    DefaultSettings {
        verbose: false,
        max_iter: 200,
        tol_gap_abs: 1e-10,
        tol_gap_rel: 1e-10,
        tol_feas: 1e-10,
        tol_ktratio: 1e-8,
        ..DefaultSettings::default()
    }
}

/// Clarabel's default tolerances (1e-8), used when the tight ones of
/// [`clarabel_settings`] do not reach a solution.
pub fn clarabel_fallback() -> DefaultSettings<f64> {
    DefaultSettings {
        verbose: false,
        ..DefaultSettings::default()
    }
}

/// [`clarabel_fallback`] without equilibration, for a subproblem whose
/// infeasibility report does not hold on the data as given.
pub fn clarabel_unequilibrated() -> DefaultSettings<f64> {
    DefaultSettings {
        equilibrate_enable: false,
        ..clarabel_fallback()
    }
}

/// True when `y`, the dual of a primal-infeasible Clarabel answer,
/// certifies infeasibility on the data as given: `b'y < -tol_abs` and
/// `max|A'y| / max(1, max|y|) < -tol_rel b'y` with Clarabel's default
/// infeasibility tolerances (Clarabel's own test, which it applies to the
/// equilibrated data).
pub fn certifies_infeasibility(sub: &Subproblem, y: &[f64]) -> bool {
    let st = clarabel_fallback();
    let a = &sub.a;
    if y.len() != sub.b.len() || a.colptr.len() != a.n + 1 {
        return false;
    }
    let mut aty = 0.0f64;
    for c in 0..a.n {
        let v: f64 = (a.colptr[c]..a.colptr[c + 1])
            .map(|t| a.nzval[t] * y[a.rowval[t]])
            .sum();
        aty = aty.max(v.abs());
    }
    let by: f64 = sub.b.iter().zip(y).map(|(b, y)| b * y).sum();
    let ymax = y.iter().fold(1.0f64, |m, v| m.max(v.abs()));
    by < -st.tol_infeas_abs && aty / ymax < -st.tol_infeas_rel * by
}

/// Builds the convex subproblem about `r` with trust-region weight
/// `weight`, solves it with Clarabel and returns the new trajectory.
///
/// Clarabel runs at [`clarabel_settings`], then at [`clarabel_fallback`];
/// a primal-infeasible answer whose certificate does not hold on the data
/// as given ([`certifies_infeasibility`]) is retried at
/// [`clarabel_unequilibrated`], and a solved retry replaces it.
pub fn subproblem(pb: &Problem, lin: &Linearization, r: &Trajectory, weight: f64) -> Step {
    subproblem_with_cost(pb, lin, r, weight, pb.settings.cost_weight)
}

/// The conic data of one subproblem in Clarabel's form: minimize
/// `1/2 z'Pz + q'z` subject to `A z + s = b`, `s` in `cones` (the zero
/// cone of the equalities first, then the nonnegative orthant, then the
/// second-order cones), in the scaled columns of [`Columns`].
#[derive(Clone, Debug)]
pub struct Subproblem {
    /// Quadratic cost (diagonal, upper triangle).
    pub p: CscMatrix<f64>,
    /// Linear cost.
    pub q: Vec<f64>,
    /// Constraint matrix.
    pub a: CscMatrix<f64>,
    /// Right-hand side.
    pub b: Vec<f64>,
    /// Cones of the rows, in order.
    pub cones: Vec<SupportedConeT<f64>>,
}

/// [`subproblem`] with the objective weighed by `cost_weight` instead of
/// the settings' one (zero in a restoration step).
pub fn subproblem_with_cost(
    pb: &Problem,
    lin: &Linearization,
    r: &Trajectory,
    weight: f64,
    cost_weight: f64,
) -> Step {
    let (nx, nu, nn) = (pb.nx, pb.nu, pb.nodes);
    let n1 = pb.intervals();
    let sc = Scaling::of(pb);
    let cols = Columns { nx, nu, nodes: nn };
    let (ss, cs) = sc.s;
    let data = assemble(pb, lin, r, weight, cost_weight);
    let t0 = Instant::now();
    let mut solver = match DefaultSolver::new(
        &data.p,
        &data.q,
        &data.a,
        &data.b,
        &data.cones,
        clarabel_settings(),
    ) {
        Ok(s) => s,
        Err(_) => {
            return Step {
                next: r.clone(),
                virtual_control: Vec::new(),
                buffers: Vec::new(),
                status: SolverStatus::NumericalError,
                iterations: 0,
                solve_time: Duration::ZERO,
                objective: f64::NAN,
            };
        }
    };
    solver.solve();
    // a retry with other settings replaces the answer when it solves
    let retry = |settings: DefaultSettings<f64>| {
        let mut r =
            DefaultSolver::new(&data.p, &data.q, &data.a, &data.b, &data.cones, settings).ok()?;
        r.solve();
        solved(r.solution.status).then_some(r)
    };
    if !solved(solver.solution.status) {
        // the tight tolerances can stall where the default ones do not
        if let Some(r) = retry(clarabel_fallback()) {
            solver = r;
        }
    }
    if matches!(
        solver.solution.status,
        SolverStatus::PrimalInfeasible | SolverStatus::AlmostPrimalInfeasible
    ) && !certifies_infeasibility(&data, &solver.solution.z)
    {
        // Clarabel tests its certificate on the equilibrated data; on data
        // spanning many orders of magnitude (a reference far outside the
        // bounds) that test can pass for a feasible subproblem
        if let Some(r) = retry(clarabel_unequilibrated()) {
            solver = r;
        }
    }
    let solve_time = t0.elapsed();
    let z = &solver.solution.x;
    let mut next = Trajectory {
        x: vec![0.0; nn * nx],
        u: vec![0.0; nn * nu],
        s: vec![0.0; n1],
    };
    for k in 0..nn {
        for i in 0..nx {
            next.x[k * nx + i] = sc.x[i].0 * z[cols.x(k, i)] + sc.x[i].1;
        }
        for j in 0..nu {
            next.u[k * nu + j] = sc.u[j].0 * z[cols.u(k, j)] + sc.u[j].1;
        }
    }
    let mut vc = Vec::with_capacity(n1 * nx);
    for k in 0..n1 {
        next.s[k] = ss * z[cols.s(k)] + cs;
        for i in 0..nx {
            vc.push(z[cols.v(k, i, false)] - z[cols.v(k, i, true)]);
        }
    }
    Step {
        next,
        virtual_control: vc,
        buffers: z[cols.buffers()..].to_vec(),
        status: solver.solution.status,
        iterations: solver.solution.iterations as usize,
        solve_time,
        objective: solver.solution.obj_val,
    }
}

/// The conic data of the subproblem about `r` with trust-region weight
/// `weight` and objective weight `cost_weight`.
pub fn assemble(
    pb: &Problem,
    lin: &Linearization,
    r: &Trajectory,
    weight: f64,
    cost_weight: f64,
) -> Subproblem {
    let (nx, nu, nn) = (pb.nx, pb.nu, pb.nodes);
    let n1 = pb.intervals();
    let st = &pb.settings;
    let sc = Scaling::of(pb);
    let cols = Columns { nx, nu, nodes: nn };
    let nbuf: usize = pb
        .constraints
        .iter()
        .map(|c| c.buffers() * c.at.len())
        .sum();
    let n = cols.buffers() + nbuf;
    let dtau = 1.0 / n1 as f64;
    let (ss, cs) = sc.s;

    // cost
    let two_w = 2.0 * weight;
    let mut pdiag = vec![0.0; n];
    let mut q = vec![0.0; n];
    for k in 0..nn {
        for i in 0..nx {
            let (s, c) = sc.x[i];
            pdiag[cols.x(k, i)] = two_w;
            q[cols.x(k, i)] = -two_w * (r.x[k * nx + i] - c) / s;
        }
        for j in 0..nu {
            let (s, c) = sc.u[j];
            pdiag[cols.u(k, j)] = two_w;
            q[cols.u(k, j)] = -two_w * (r.u[k * nu + j] - c) / s;
        }
    }
    for k in 0..n1 {
        pdiag[cols.s(k)] = two_w;
        q[cols.s(k)] =
            -two_w * (r.s[k] - cs) / ss + cost_weight * pb.objective_time * dtau * ss / sc.time;
        for i in 0..nx {
            q[cols.v(k, i, false)] = st.virtual_control_weight;
            q[cols.v(k, i, true)] = st.virtual_control_weight;
        }
    }
    for &(i, wgt) in &pb.objective_final {
        q[cols.x(nn - 1, i)] += cost_weight * wgt;
    }
    for b in 0..nbuf {
        q[cols.buffers() + b] = st.virtual_buffer_weight;
    }

    let mut rows = Rows {
        ai: Vec::new(),
        aj: Vec::new(),
        av: Vec::new(),
        b: Vec::new(),
        gi: Vec::new(),
        gj: Vec::new(),
        gv: Vec::new(),
        h: Vec::new(),
        cones: Vec::new(),
    };
    // dynamics, in physical units divided by the scale of row i:
    // Sx_i xh_{k+1,i} + cx_i = xprop_i + Phi (x_k - xbar_k) + Bm (u_k - ubar_k)
    //                          + Bp (u_{k+1} - ubar_{k+1}) + S (s_k - sbar_k) + Sx_i nu_i
    for (k, d) in lin.intervals.iter().enumerate() {
        for i in 0..nx {
            let inv = 1.0 / sc.x[i].0;
            let mut e = vec![(cols.x(k + 1, i), 1.0)];
            let mut rhs = d.xprop[i] - sc.x[i].1;
            for j in 0..nx {
                let a = d.phi[i][j];
                if a != 0.0 {
                    let (s, c) = sc.x[j];
                    e.push((cols.x(k, j), -a * s * inv));
                    rhs += a * (c - r.x[k * nx + j]);
                }
            }
            for j in 0..nu {
                let (s, c) = sc.u[j];
                let (bm, bp) = (d.bm[i][j], d.bp[i][j]);
                if bm != 0.0 {
                    e.push((cols.u(k, j), -bm * s * inv));
                    rhs += bm * (c - r.u[k * nu + j]);
                }
                if bp != 0.0 {
                    e.push((cols.u(k + 1, j), -bp * s * inv));
                    rhs += bp * (c - r.u[(k + 1) * nu + j]);
                }
            }
            if d.sd[i] != 0.0 {
                e.push((cols.s(k), -d.sd[i] * ss * inv));
                rhs += d.sd[i] * (cs - r.s[k]);
            }
            e.push((cols.v(k, i, false), -1.0));
            e.push((cols.v(k, i, true), 1.0));
            rows.eq(&e, rhs * inv);
        }
    }
    // boundary values and fixed components
    for i in 0..nx {
        let (s, c) = sc.x[i];
        if let Some(v) = pb.initial[i] {
            let _ = v;
            rows.eq(&[(cols.x(0, i), 1.0)], (r_initial(pb, i) - c) / s);
        }
        if pb.final_[i].is_some() {
            rows.eq(&[(cols.x(nn - 1, i), 1.0)], (r_final(pb, i) - c) / s);
        }
    }
    for k in 0..nn {
        for i in 0..nx {
            if let (Some(lo), Some(hi)) = (pb.state_lower[i], pb.state_upper[i])
                && lo == hi
            {
                let (s, c) = sc.x[i];
                rows.eq(&[(cols.x(k, i), 1.0)], (lo - c) / s);
            }
        }
        for j in 0..nu {
            if let (Some(lo), Some(hi)) = (pb.control_lower[j], pb.control_upper[j])
                && lo == hi
            {
                let (s, c) = sc.u[j];
                rows.eq(&[(cols.u(k, j), 1.0)], (lo - c) / s);
            }
        }
    }
    let (slo, shi) = pb.dilation;
    for k in 0..n1 {
        if slo == shi {
            rows.eq(&[(cols.s(k), 1.0)], (slo - cs) / ss);
        } else {
            rows.le(&[(cols.s(k), -1.0)], -(slo - cs) / ss);
            rows.le(&[(cols.s(k), 1.0)], (shi - cs) / ss);
        }
    }
    // node bounds (not at a fixed boundary value)
    for k in 0..nn {
        for i in 0..nx {
            let fixed =
                (k == 0 && pb.initial[i].is_some()) || (k == nn - 1 && pb.final_[i].is_some());
            let (lo, hi) = (pb.state_lower[i], pb.state_upper[i]);
            if fixed || (lo.is_some() && lo == hi) {
                continue;
            }
            let (s, c) = sc.x[i];
            if let Some(lo) = lo {
                rows.le(&[(cols.x(k, i), -1.0)], -(lo - c) / s);
            }
            if let Some(hi) = hi {
                rows.le(&[(cols.x(k, i), 1.0)], (hi - c) / s);
            }
        }
        for j in 0..nu {
            let (lo, hi) = (pb.control_lower[j], pb.control_upper[j]);
            if lo.is_some() && lo == hi {
                continue;
            }
            let (s, c) = sc.u[j];
            if let Some(lo) = lo {
                rows.le(&[(cols.u(k, j), -1.0)], -(lo - c) / s);
            }
            if let Some(hi) = hi {
                rows.le(&[(cols.u(k, j), 1.0)], (hi - c) / s);
            }
        }
    }
    // final time tf = dtau * sum_k (Ss sh_k + cs)
    if let Time::Free { lower, upper } = pb.time {
        let e: Vec<(usize, f64)> = (0..n1).map(|k| (cols.s(k), dtau * ss)).collect();
        rows.le(&e, upper - cs);
        if lower > 0.0 {
            let e: Vec<(usize, f64)> = (0..n1).map(|k| (cols.s(k), -dtau * ss)).collect();
            rows.le(&e, -(lower - cs));
        }
    }
    // CTCS increments y_{k+1} - y_k <= eps
    for &i in &pb.ctcs {
        let s = sc.x[i].0;
        for k in 0..n1 {
            rows.le(
                &[(cols.x(k + 1, i), s), (cols.x(k, i), -s)],
                st.ctcs_tolerance,
            );
        }
    }
    // nonnegative virtual controls and buffers
    for k in 0..n1 {
        for i in 0..nx {
            rows.le(&[(cols.v(k, i, false), -1.0)], 0.0);
            rows.le(&[(cols.v(k, i, true), -1.0)], 0.0);
        }
    }
    for b in 0..nbuf {
        rows.le(&[(cols.buffers() + b, -1.0)], 0.0);
    }
    // nodal constraints
    let mut buf = cols.buffers();
    for inst in &lin.instances {
        let c = &pb.constraints[inst.constraint];
        let nonconvex = c.class == Class::Nonconvex;
        let m = c.map.len();
        match c.form {
            Form::Zero => {
                for row in 0..m {
                    let (mut e, k) = lin_row(pb, &sc, &cols, r, inst, row);
                    if nonconvex {
                        e.push((buf + 2 * row, -1.0));
                        e.push((buf + 2 * row + 1, 1.0));
                    }
                    rows.eq(&e, -k);
                }
            }
            Form::NonPositive => {
                for row in 0..m {
                    let (mut e, k) = lin_row(pb, &sc, &cols, r, inst, row);
                    if nonconvex {
                        e.push((buf + row, -1.0));
                    }
                    rows.le(&e, -k);
                }
            }
            Form::ConeInf => {
                let (e0, k0) = lin_row(pb, &sc, &cols, r, inst, 0);
                for row in 1..m {
                    let (er, kr) = lin_row(pb, &sc, &cols, r, inst, row);
                    for (t, sign) in [1.0, -1.0].into_iter().enumerate() {
                        let mut e: Vec<(usize, f64)> =
                            er.iter().map(|&(col, v)| (col, sign * v)).collect();
                        e.extend(e0.iter().map(|&(col, v)| (col, -v)));
                        if nonconvex {
                            e.push((buf + 2 * (row - 1) + t, -1.0));
                        }
                        rows.le(&e, -(sign * kr - k0));
                    }
                }
            }
            Form::ConeTwo => {
                // s = h - G z = (c_lin rows) in the cone: G = -J, h = konst
                let mut ent = Vec::new();
                let mut hv = Vec::new();
                for row in 0..m {
                    let (e, k) = lin_row(pb, &sc, &cols, r, inst, row);
                    for (col, v) in e {
                        ent.push((row, col, -v));
                    }
                    hv.push(k);
                }
                rows.cones.push((ent, hv));
            }
        }
        buf += c.buffers();
    }

    // stack [A; G_orthant; G_cones] for Clarabel
    let p = rows.b.len();
    let l = rows.h.len();
    let mut ri = rows.ai.clone();
    let mut rj = rows.aj.clone();
    let mut rv = rows.av.clone();
    let mut rhs = rows.b.clone();
    ri.extend(rows.gi.iter().map(|&i| i + p));
    rj.extend(rows.gj.iter().copied());
    rv.extend(rows.gv.iter().copied());
    rhs.extend(rows.h.iter().copied());
    let mut cones: Vec<SupportedConeT<f64>> = Vec::new();
    if p > 0 {
        cones.push(ZeroConeT(p));
    }
    if l > 0 {
        cones.push(NonnegativeConeT(l));
    }
    for (ent, hv) in &rows.cones {
        let base = rhs.len();
        for &(row, col, v) in ent {
            ri.push(base + row);
            rj.push(col);
            rv.push(v);
        }
        rhs.extend(hv.iter().copied());
        cones.push(SecondOrderConeT(hv.len()));
    }
    let m = rhs.len();
    Subproblem {
        p: CscMatrix::new_from_triplets(n, n, (0..n).collect(), (0..n).collect(), pdiag),
        q,
        a: CscMatrix::new_from_triplets(m, n, ri, rj, rv),
        b: rhs,
        cones,
    }
}

fn r_initial(pb: &Problem, i: usize) -> f64 {
    pb.initial[i].unwrap_or(0.0)
}

fn r_final(pb: &Problem, i: usize) -> f64 {
    pb.final_[i].unwrap_or(0.0)
}

/// True for the statuses the loop accepts as a solved subproblem.
pub fn solved(s: SolverStatus) -> bool {
    matches!(s, SolverStatus::Solved | SolverStatus::AlmostSolved)
}

/// Physical objective and final time of a trajectory.
pub fn objective(pb: &Problem, r: &Trajectory) -> (f64, f64) {
    let dtau = 1.0 / pb.intervals() as f64;
    let tf: f64 = r.s.iter().map(|s| s * dtau).sum();
    let last = (pb.nodes - 1) * pb.nx;
    let mut obj = pb.objective_time * tf;
    for &(i, w) in &pb.objective_final {
        obj += w * r.x[last + i];
    }
    (obj, tf)
}

fn scaled_objective(pb: &Problem, sc: &Scaling, r: &Trajectory) -> f64 {
    let (_, tf) = objective(pb, r);
    let last = (pb.nodes - 1) * pb.nx;
    let mut obj = pb.objective_time * tf / sc.time;
    for &(i, w) in &pb.objective_final {
        obj += w * r.x[last + i] / sc.x[i].0;
    }
    obj
}

/// Violation of one nonconvex constraint instance: sum of positive parts.
fn violation(form: Form, c: &[f64]) -> f64 {
    match form {
        Form::NonPositive => c.iter().map(|v| v.max(0.0)).sum(),
        Form::Zero => c.iter().map(|v| v.abs()).sum(),
        Form::ConeInf => c[1..].iter().map(|v| (v.abs() - c[0]).max(0.0)).sum(),
        Form::ConeTwo => (c[1..].iter().map(|v| v * v).sum::<f64>().sqrt() - c[0]).max(0.0),
    }
}

/// Infeasibility of a reference trajectory, from its linearization.
#[derive(Clone, Copy, Debug, Default)]
pub struct Infeasibility {
    /// Scaled 1-norm of the nonlinear defects.
    pub defect: f64,
    /// Sum of the violations of the nonconvex constraints.
    pub violation: f64,
    /// Largest scaled defect.
    pub defect_max: f64,
    /// Largest excess of a nonlinear CTCS increment over twice its
    /// allowance (absolute, as the allowance).
    pub ctcs_excess: f64,
}

/// The [`Infeasibility`] of `r`.
pub fn infeasibility(pb: &Problem, lin: &Linearization, r: &Trajectory) -> Infeasibility {
    let sc = Scaling::of(pb);
    let nx = pb.nx;
    let mut out = Infeasibility::default();
    for (k, d) in lin.intervals.iter().enumerate() {
        for i in 0..nx {
            let e = (d.xprop[i] - r.x[(k + 1) * nx + i]).abs() / sc.x[i].0;
            out.defect += e;
            out.defect_max = out.defect_max.max(e);
        }
    }
    let eps = pb.settings.ctcs_tolerance;
    for &i in &pb.ctcs {
        for (k, d) in lin.intervals.iter().enumerate() {
            let inc = d.xprop[i] - r.x[k * nx + i];
            // accepted: within twice the allowance plus the defect
            // tolerance (scaled), and within CTCS_SLACK allowances
            let over_defect = (inc - 2.0 * eps) / sc.x[i].0 - pb.settings.tol_defect;
            let over_slack = inc - CTCS_SLACK * eps;
            out.ctcs_excess = out.ctcs_excess.max(over_defect.max(over_slack));
        }
    }
    for inst in &lin.instances {
        let c = &pb.constraints[inst.constraint];
        if c.class == Class::Nonconvex {
            out.violation += violation(c.form, &inst.c);
        }
    }
    out
}

/// The starting trajectory of a cold start: the description's guess with
/// the fixed boundary components set, every dilation at the final-time
/// guess.
pub fn initial_guess(pb: &Problem) -> Trajectory {
    let (nx, nu, nn) = (pb.nx, pb.nu, pb.nodes);
    let mut x: Vec<f64> = pb.state_guess.iter().flatten().copied().collect();
    let u: Vec<f64> = pb.control_guess.iter().flatten().copied().collect();
    for i in 0..nx {
        if let Some(v) = pb.initial[i] {
            x[i] = v;
        }
        if let Some(v) = pb.final_[i] {
            x[(nn - 1) * nx + i] = v;
        }
    }
    let _ = nu;
    Trajectory {
        x,
        u,
        s: vec![pb.time_guess; pb.intervals()],
    }
}

fn bounds_ok(lo: &[Option<f64>], hi: &[Option<f64>]) -> bool {
    lo.iter().zip(hi).all(|(l, h)| {
        l.is_none_or(|v| v.is_finite())
            && h.is_none_or(|v| v.is_finite())
            && match (l, h) {
                (Some(a), Some(b)) => a <= b,
                _ => true,
            }
    })
}

/// True when the data can be solved at all: finite values, ordered bounds.
pub fn input_valid(pb: &Problem, r: &Trajectory) -> bool {
    let st = &pb.settings;
    let fin = |v: &[f64]| v.iter().all(|e| e.is_finite());
    let boundary: Vec<f64> = pb
        .initial
        .iter()
        .chain(&pb.final_)
        .flatten()
        .copied()
        .collect();
    let positive = [
        st.trust_region_weight,
        st.virtual_control_weight,
        st.virtual_buffer_weight,
        st.trust_region_factor,
        st.max_weight_scaling,
    ];
    let time_ok = match pb.time {
        Time::Free { lower, upper } => lower.is_finite() && upper.is_finite() && lower <= upper,
        Time::Fixed(t) => t.is_finite(),
    };
    pb.params_finite()
        && fin(&r.x)
        && fin(&r.u)
        && fin(&r.s)
        && fin(&boundary)
        && positive.iter().all(|v| v.is_finite() && *v > 0.0)
        && bounds_ok(&pb.state_lower, &pb.state_upper)
        && bounds_ok(&pb.control_lower, &pb.control_upper)
        && pb.dilation.0 > 0.0
        && pb.dilation.0 <= pb.dilation.1
        && time_ok
        && r.x.len() == pb.nodes * pb.nx
        && r.u.len() == pb.nodes * pb.nu
        && r.s.len() == pb.intervals()
}

/// Runs the reference SCvx loop from `start` (the cold-start guess when
/// `None`).
pub fn solve(pb: &Problem, start: Option<Trajectory>) -> Solution {
    let t0 = Instant::now();
    let mut r = start.unwrap_or_else(|| initial_guess(pb));
    let st = pb.settings;
    let sc = Scaling::of(pb);
    let mut out = Solution {
        status: Status::InvalidInput,
        iterations: 0,
        objective: 0.0,
        final_time: 0.0,
        max_virtual_control: 0.0,
        x: r.x.clone(),
        u: r.u.clone(),
        s: r.s.clone(),
        records: Vec::new(),
        wall_time: Duration::ZERO,
    };
    if !input_valid(pb, &r) {
        out.wall_time = t0.elapsed();
        return out;
    }
    for s in &mut r.s {
        *s = s.max(pb.dilation.0).min(pb.dilation.1);
    }
    let w0 = st.trust_region_weight;
    let (wmin, wmax) = (w0 / st.max_weight_scaling, w0 * st.max_weight_scaling);
    let mut weight = w0;
    let mut best: Option<(f64, Trajectory)> = None;
    let mut prev: Option<(f64, f64)> = None;
    let mut pending = false;
    let mut status = Status::IterationLimit;
    let mut last_vc_max = 0.0;
    // fixed-step RK4 is refined as the runtime does: at convergence the test
    // is repeated with twice the substeps, and a failure doubles them (up to
    // MAX_SUBSTEP_FACTOR times the setting); the adaptive integrator
    // controls its own error
    let mut integrator = st.integrator;
    let max_substeps = match st.integrator {
        Integrator::Rk4 { substeps } => substeps.saturating_mul(MAX_SUBSTEP_FACTOR),
        Integrator::Adaptive => 0,
    };
    let accepted = |inf: &Infeasibility| {
        inf.defect_max <= st.tol_defect
            && inf.ctcs_excess <= 0.0
            && inf.violation <= st.tol_virtual_buffer
    };
    // the last step was below the end-game threshold
    let mut endgame = false;
    for it in 1..=st.max_iterations + 1 {
        // the integration the subproblem is built on
        let refine = endgame && st.endgame_refine;
        let level = |integrator: Integrator| match integrator {
            Integrator::Rk4 { substeps } if refine => Integrator::Rk4 {
                substeps: substeps * 2,
            },
            other => other,
        };
        let used = level(integrator);
        let Ok(mut lin) = linearize_with(pb, used, &r) else {
            status = Status::EvaluationFailure;
            break;
        };
        let mut inf = infeasibility(pb, &lin, &r);
        if pending && accepted(&inf) {
            let Integrator::Rk4 { substeps } = integrator else {
                status = Status::Converged;
                break;
            };
            // the other integration of the pair (substeps, twice them)
            let fine = Integrator::Rk4 {
                substeps: substeps * 2,
            };
            let other = if used == integrator { fine } else { integrator };
            let Ok(other_lin) = linearize_with(pb, other, &r) else {
                status = Status::EvaluationFailure;
                break;
            };
            let other_inf = infeasibility(pb, &other_lin, &r);
            if accepted(&other_inf) {
                status = Status::Converged;
                break;
            }
            if substeps * 2 <= max_substeps {
                integrator = fine;
            }
            let want = level(integrator);
            if want == other {
                lin = other_lin;
                inf = other_inf;
            } else if want != used {
                let Ok(l) = linearize_with(pb, want, &r) else {
                    status = Status::EvaluationFailure;
                    break;
                };
                inf = infeasibility(pb, &l, &r);
                lin = l;
            }
        }
        // only the CTCS increments keep a small step from converging: the
        // next subproblem restores feasibility without the objective (the
        // runtime's rule)
        let restore = pending
            && inf.defect_max <= st.tol_defect
            && inf.violation <= st.tol_virtual_buffer
            && inf.ctcs_excess > 0.0;
        let (defect, viol) = (inf.defect, inf.violation);
        if it > st.max_iterations {
            break;
        }
        out.iterations = it;
        let merit = st.cost_weight * scaled_objective(pb, &sc, &r)
            + st.virtual_control_weight * defect
            + st.virtual_buffer_weight * viol;
        if best.as_ref().is_none_or(|(m, _)| merit < *m) {
            best = Some((merit, r.clone()));
        }
        let mut ratio = 0.0;
        if let Some((m_prev, pred)) = prev {
            let predicted = m_prev - pred;
            let actual = m_prev - merit;
            if predicted > f64::EPSILON * (1.0 + m_prev.abs()) {
                ratio = actual / predicted;
                if ratio < 0.1 {
                    weight = (weight * st.trust_region_factor).min(wmax);
                } else if ratio > 0.8 {
                    weight = (weight / st.trust_region_factor).max(wmin);
                }
            }
        }
        let cost_weight = if restore { 0.0 } else { st.cost_weight };
        let step = subproblem_with_cost(pb, &lin, &r, weight, cost_weight);
        if !solved(step.status) {
            status = Status::SubproblemFailure(step.status);
            break;
        }
        let mut dz = 0.0;
        for k in 0..pb.nodes {
            for i in 0..pb.nx {
                let d = (step.next.x[k * pb.nx + i] - r.x[k * pb.nx + i]) / sc.x[i].0;
                dz += d * d;
            }
            for j in 0..pb.nu {
                let d = (step.next.u[k * pb.nu + j] - r.u[k * pb.nu + j]) / sc.u[j].0;
                dz += d * d;
            }
        }
        for k in 0..pb.intervals() {
            let d = (step.next.s[k] - r.s[k]) / sc.s.0;
            dz += d * d;
        }
        let vc: f64 = step.virtual_control.iter().map(|v| v.abs()).sum();
        last_vc_max = step
            .virtual_control
            .iter()
            .enumerate()
            .map(|(t, v)| v.abs() * sc.x[t % pb.nx].0)
            .fold(0.0, f64::max);
        let vb: f64 = step.buffers.iter().map(|v| v.abs()).sum();
        r = step.next;
        let (obj, tf) = objective(pb, &r);
        prev = (!restore).then_some((
            merit,
            st.cost_weight * scaled_objective(pb, &sc, &r)
                + st.virtual_control_weight * vc
                + st.virtual_buffer_weight * vb,
        ));
        out.records.push(Record {
            iteration: it,
            objective: obj,
            final_time: tf,
            step: dz,
            virtual_control: vc,
            virtual_buffer: vb,
            defect,
            weight,
            ratio,
            conic_iterations: step.iterations,
        });
        pending = dz <= st.tol_trust_region
            && vc <= st.tol_virtual_control
            && vb <= st.tol_virtual_buffer;
        endgame = st.endgame_step > 0.0 && dz <= st.endgame_step;
    }
    if status != Status::Converged
        && let Some((_, b)) = best
    {
        r = b;
    }
    let (obj, tf) = objective(pb, &r);
    out.status = status;
    out.objective = obj;
    out.final_time = tf;
    out.max_virtual_control = last_vc_max;
    out.x = r.x;
    out.u = r.u;
    out.s = r.s;
    out.wall_time = t0.elapsed();
    out
}
