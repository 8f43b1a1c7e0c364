//! The problem as the reference sees it: read from the `.traj` description,
//! evaluated by the interpreter with dual numbers.

use std::path::Path;

use super::dual::{MultiDual, WIDTH};
use super::tape::{Inputs, Tape};
use codegen::problem::dag::NodeId;
use codegen::problem::interp::Scalar;
use codegen::problem::lower::{self, Model};
use codegen::problem::spec::{self, FinalTime, Place};

/// Control interpolation within an interval.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Hold {
    /// First-order hold.
    Foh,
    /// Zero-order hold.
    Zoh,
}

/// The integrator of the discretization.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Integrator {
    /// Adaptive Dormand-Prince 5(4) at the settings' tolerances: close to
    /// the exact flow map.
    Adaptive,
    /// Classical RK4 with a fixed number of steps per interval: the
    /// generated solvers' method.
    Rk4 {
        /// Steps per interval.
        substeps: usize,
    },
}

/// How a nodal constraint enters the subproblem.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Class {
    /// Affine or a cone of affine maps: imposed exactly.
    Convex,
    /// A cone of a nonlinear map: the map is linearized, the cone kept.
    ConvexOverNonlinear,
    /// Linearized and relaxed by penalized nonnegative buffers.
    Nonconvex,
}

/// Meaning of a constraint map `c`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Form {
    /// `c_i <= 0` for every row.
    NonPositive,
    /// `c_i == 0` for every row.
    Zero,
    /// `||c[1..]||_inf <= c[0]`.
    ConeInf,
    /// `||c[1..]||_2 <= c[0]`.
    ConeTwo,
}

/// One nodal constraint.
#[derive(Clone, Debug)]
pub struct Constraint {
    /// Name in the description.
    pub name: String,
    /// Class.
    pub class: Class,
    /// Form.
    pub form: Form,
    /// Rows of the map.
    pub map: Vec<NodeId>,
    /// `(node, array element)` where it holds.
    pub at: Vec<(usize, usize)>,
}

impl Constraint {
    /// Virtual buffers per instance.
    pub fn buffers(&self) -> usize {
        let rows = self.map.len();
        match (self.class, self.form) {
            (Class::Nonconvex, Form::NonPositive) => rows,
            (Class::Nonconvex, Form::Zero) => 2 * rows,
            (Class::Nonconvex, Form::ConeInf) => 2 * rows.saturating_sub(1),
            _ => 0,
        }
    }
}

/// Final-time description.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Time {
    /// Fixed final time.
    Fixed(f64),
    /// Free final time within bounds (the lower one imposed when positive).
    Free {
        /// Lower bound.
        lower: f64,
        /// Upper bound.
        upper: f64,
    },
}

/// Settings of the reference SCvx loop (the same meaning as the generated
/// solver's settings).
#[derive(Clone, Copy, Debug)]
pub struct Settings {
    /// Control hold.
    pub hold: Hold,
    /// Integrator.
    pub integrator: Integrator,
    /// RK4 substeps per interval of the generated solver.
    pub substeps: usize,
    /// Iteration limit.
    pub max_iterations: usize,
    /// Initial trust-region weight.
    pub trust_region_weight: f64,
    /// Virtual-control weight.
    pub virtual_control_weight: f64,
    /// Virtual-buffer weight.
    pub virtual_buffer_weight: f64,
    /// Objective weight.
    pub cost_weight: f64,
    /// Tolerance on the trust-region step (sum of squares, scaled).
    pub tol_trust_region: f64,
    /// Tolerance on the virtual control (scaled 1-norm).
    pub tol_virtual_control: f64,
    /// Tolerance on the virtual buffers (1-norm).
    pub tol_virtual_buffer: f64,
    /// Tolerance on the largest scaled nonlinear defect at convergence.
    pub tol_defect: f64,
    /// Allowed increment of each CTCS state per interval.
    pub ctcs_tolerance: f64,
    /// Growth and shrink factor of the adaptive trust-region weight.
    pub trust_region_factor: f64,
    /// Largest ratio of the adapted to the initial weight.
    pub max_weight_scaling: f64,
    /// Relative tolerance of the adaptive integrator.
    pub integrator_rtol: f64,
    /// Absolute tolerance of the adaptive integrator.
    pub integrator_atol: f64,
    /// End-game threshold on the trust-region step (zero: none); with
    /// fixed-step RK4 and `endgame_refine` the subproblem after a step at
    /// most this large is built on twice the substeps (the subproblems are
    /// always solved to the tight tolerances of `clarabel_settings`).
    pub endgame_step: f64,
    /// End-game subproblems linearized with twice the RK4 substeps.
    pub endgame_refine: bool,
}

/// Tolerance on the scaled nonlinear defect of a converged trajectory; the
/// generated crates use the same value (`TOL_DEFECT`).
pub const TOL_DEFECT: f64 = 1e-4;

/// A problem ready for the reference solver: dimensions, bounds, boundary
/// values, guess, objective, constraints and runtime parameter values.
#[derive(Clone, Debug)]
pub struct Problem {
    /// Problem name.
    pub name: String,
    /// The lowered model (dynamics expression graph with CTCS and
    /// running-cost states).
    pub model: Model,
    /// State dimension (lowered).
    pub nx: usize,
    /// Control dimension.
    pub nu: usize,
    /// Nodes.
    pub nodes: usize,
    /// Lower state bounds.
    pub state_lower: Vec<Option<f64>>,
    /// Upper state bounds.
    pub state_upper: Vec<Option<f64>>,
    /// Lower control bounds.
    pub control_lower: Vec<Option<f64>>,
    /// Upper control bounds.
    pub control_upper: Vec<Option<f64>>,
    /// Fixed initial components.
    pub initial: Vec<Option<f64>>,
    /// Fixed final components.
    pub final_: Vec<Option<f64>>,
    /// Dilation bounds.
    pub dilation: (f64, f64),
    /// Final time.
    pub time: Time,
    /// Guess of the final time.
    pub time_guess: f64,
    /// CTCS integral states.
    pub ctcs: Vec<usize>,
    /// Objective: (state component, weight) at the last node.
    pub objective_final: Vec<(usize, f64)>,
    /// Objective: weight of the final time.
    pub objective_time: f64,
    /// Nodal constraints.
    pub constraints: Vec<Constraint>,
    /// Runtime parameter values, flat per parameter.
    pub params: Vec<Vec<f64>>,
    /// Element size of each parameter (arrays are looped over).
    pub elem_sizes: Vec<usize>,
    /// State guess per node.
    pub state_guess: Vec<Vec<f64>>,
    /// Control guess per node.
    pub control_guess: Vec<Vec<f64>>,
    /// Settings.
    pub settings: Settings,
    /// Evaluation order of the dynamics.
    f_tape: Tape,
    /// `(row, count, summand)` of the loop terms added to rows of `f`.
    loop_tapes: Vec<(usize, usize, Tape)>,
    /// Evaluation order of each constraint map.
    constraint_tapes: Vec<Tape>,
}

/// Reading a problem failed.
#[derive(Debug)]
pub struct ProblemError(pub String);

impl std::fmt::Display for ProblemError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for ProblemError {}

impl Problem {
    /// Reads and lowers a `.traj` description.
    ///
    /// # Errors
    /// The parser's located messages, or a constraint form the SCvx
    /// subproblem does not support.
    pub fn from_file(path: &Path) -> Result<Self, ProblemError> {
        let spec = codegen::problem::parse_file(path).map_err(|e| ProblemError(e.to_string()))?;
        Self::from_spec(&spec)
    }

    /// The problem of a checked spec.
    ///
    /// # Errors
    /// A constraint form the SCvx subproblem does not support.
    pub fn from_spec(spec: &spec::Spec) -> Result<Self, ProblemError> {
        let model = lower::lower(spec);
        let s = &model.settings;
        let settings = Settings {
            hold: match s.discretization {
                spec::Hold::Foh => Hold::Foh,
                spec::Hold::Zoh => Hold::Zoh,
            },
            integrator: Integrator::Adaptive,
            substeps: s.substeps,
            max_iterations: s.max_iterations,
            trust_region_weight: s.trust_region_weight,
            virtual_control_weight: s.virtual_control_weight,
            virtual_buffer_weight: s.virtual_buffer_weight,
            cost_weight: s.cost_weight,
            tol_trust_region: s.tol_trust_region,
            tol_virtual_control: s.tol_virtual_control,
            tol_virtual_buffer: s.tol_virtual_buffer,
            tol_defect: TOL_DEFECT,
            ctcs_tolerance: s.ctcs_tolerance,
            trust_region_factor: s.trust_region_factor,
            max_weight_scaling: s.max_weight_scaling,
            integrator_rtol: 1e-10,
            integrator_atol: 1e-12,
            endgame_step: s.endgame_step,
            endgame_refine: s.endgame_refine,
        };
        let mut constraints = Vec::new();
        for c in &model.constraints {
            let class = match c.class {
                spec::Class::Convex => Class::Convex,
                spec::Class::ConvexOverNonlinear => Class::ConvexOverNonlinear,
                spec::Class::Nonconvex => Class::Nonconvex,
            };
            let form = match (c.form, class) {
                (spec::Form::NonPositive, _) => Form::NonPositive,
                (spec::Form::Zero, _) => Form::Zero,
                (spec::Form::Cone(spec::Norm::Inf), _) => Form::ConeInf,
                (spec::Form::Cone(spec::Norm::Two), cl) if cl != Class::Nonconvex => Form::ConeTwo,
                (f, cl) => {
                    return Err(ProblemError(format!(
                        "constraint `{}`: form {f:?} of class {cl:?} has no subproblem form",
                        c.name
                    )));
                }
            };
            let at = match &c.place {
                Place::Nodes(v) => v.clone(),
                Place::Ctcs(_) => Vec::new(),
            };
            constraints.push(Constraint {
                name: c.name.clone(),
                class,
                form,
                map: c.map.clone(),
                at,
            });
        }
        let (time, time_guess) = match model.time.final_time {
            FinalTime::Fixed(t) => (Time::Fixed(t), t),
            FinalTime::Free {
                lower,
                upper,
                guess,
            } => (Time::Free { lower, upper }, guess),
        };
        let (params, elem_sizes) = model.param_defaults();
        let f_tape = Tape::new(&model.dag, &model.f);
        let loop_tapes = model
            .loops
            .iter()
            .map(|l| (l.row, l.count, Tape::new(&model.dag, &[l.term])))
            .collect();
        let constraint_tapes = constraints
            .iter()
            .map(|c| Tape::new(&model.dag, &c.map))
            .collect();
        Ok(Problem {
            f_tape,
            loop_tapes,
            constraint_tapes,
            name: model.name.clone(),
            nx: model.nx,
            nu: model.nu,
            nodes: model.settings.nodes,
            state_lower: model.state_lower.clone(),
            state_upper: model.state_upper.clone(),
            control_lower: model.control_lower.clone(),
            control_upper: model.control_upper.clone(),
            initial: model.initial.clone(),
            final_: model.final_.clone(),
            dilation: model.time.dilation,
            time,
            time_guess,
            ctcs: model.ctcs.iter().map(|c| c.1).collect(),
            objective_final: model.objective_final.clone(),
            objective_time: model.objective_time,
            constraints,
            params,
            elem_sizes,
            state_guess: model.state_guess.clone(),
            control_guess: model.control_guess.clone(),
            settings,
            model,
        })
    }

    /// Intervals.
    pub fn intervals(&self) -> usize {
        self.nodes.saturating_sub(1)
    }

    /// Sets the value of every element of parameter `name` (flat).
    ///
    /// # Errors
    /// An unknown name or a length that does not match.
    pub fn set_param(&mut self, name: &str, values: &[f64]) -> Result<(), ProblemError> {
        let i = self
            .model
            .params
            .iter()
            .position(|p| p.name == name)
            .ok_or_else(|| ProblemError(format!("no parameter `{name}`")))?;
        if self.params[i].len() != values.len() {
            return Err(ProblemError(format!(
                "parameter `{name}` has {} values, got {}",
                self.params[i].len(),
                values.len()
            )));
        }
        self.params[i] = values.to_vec();
        Ok(())
    }

    /// Dilated dynamics `f(x, u, s)`.
    pub fn f(&self, x: &[f64], u: &[f64], s: f64) -> Vec<f64> {
        self.eval_f(x, u, &s)
    }

    /// `f` with the loop terms, over any interpreter scalar.
    fn eval_f<S: Scalar>(&self, x: &[S], u: &[S], s: &S) -> Vec<S> {
        let inp = Inputs {
            x,
            u,
            s,
            params: &self.params,
            elem_sizes: &self.elem_sizes,
            index: 0,
        };
        let dag = &self.model.dag;
        let mut f = self.f_tape.eval(dag, &inp);
        for (row, count, tape) in &self.loop_tapes {
            for i in 0..*count {
                let t = tape.eval(dag, &Inputs { index: i, ..inp });
                if let (Some(r), Some(t)) = (f.get_mut(*row), t.into_iter().next()) {
                    *r = r.clone() + t;
                }
            }
        }
        f
    }

    /// Dilated dynamics and their dense Jacobians by forward-mode dual
    /// numbers ([`MultiDual`], one interpreter pass per [`WIDTH`]
    /// variables): `(f, A = df/dx, B = df/du, df/ds)`, `A[i][j]`, `B[i][j]`.
    pub fn f_jac(&self, x: &[f64], u: &[f64], s: f64) -> Linearized {
        let (nx, nu) = (self.nx, self.nu);
        let mut out = Linearized {
            f: vec![0.0; nx],
            a: vec![vec![0.0; nx]; nx],
            b: vec![vec![0.0; nu]; nx],
            ds: vec![0.0; nx],
        };
        let nv = nx + nu + 1;
        for base in (0..nv).step_by(WIDTH) {
            let seed = |k: usize, val: f64| MultiDual::variable(val, k.wrapping_sub(base));
            let xd: Vec<MultiDual> = x.iter().enumerate().map(|(k, &e)| seed(k, e)).collect();
            let ud: Vec<MultiDual> = u
                .iter()
                .enumerate()
                .map(|(k, &e)| seed(nx + k, e))
                .collect();
            let r = self.eval_f(&xd, &ud, &seed(nx + nu, s));
            for (i, d) in r.iter().enumerate().take(nx) {
                out.f[i] = d.re;
                for v in base..(base + WIDTH).min(nv) {
                    let e = d.d[v - base];
                    if v < nx {
                        out.a[i][v] = e;
                    } else if v < nx + nu {
                        out.b[i][v - nx] = e;
                    } else {
                        out.ds[i] = e;
                    }
                }
            }
        }
        out
    }

    /// Value and dense Jacobians (`jx[r][j]`, `ju[r][j]`) of constraint `ci`
    /// at loop element `elem`.
    pub fn constraint(
        &self,
        ci: usize,
        elem: usize,
        x: &[f64],
        u: &[f64],
    ) -> (Vec<f64>, Vec<Vec<f64>>, Vec<Vec<f64>>) {
        let (nx, nu) = (self.nx, self.nu);
        let c = &self.constraints[ci];
        let rows = c.map.len();
        let mut val = vec![0.0; rows];
        let mut jx = vec![vec![0.0; nx]; rows];
        let mut ju = vec![vec![0.0; nu]; rows];
        let nv = nx + nu;
        for base in (0..nv.max(1)).step_by(WIDTH) {
            let seed = |k: usize, e: f64| MultiDual::variable(e, k.wrapping_sub(base));
            let xd: Vec<MultiDual> = x.iter().enumerate().map(|(k, &e)| seed(k, e)).collect();
            let ud: Vec<MultiDual> = u
                .iter()
                .enumerate()
                .map(|(k, &e)| seed(nx + k, e))
                .collect();
            let one = MultiDual::constant(1.0);
            let inp = Inputs {
                x: &xd,
                u: &ud,
                s: &one,
                params: &self.params,
                elem_sizes: &self.elem_sizes,
                index: elem,
            };
            let r = self.constraint_tapes[ci].eval(&self.model.dag, &inp);
            for (row, d) in r.iter().enumerate().take(rows) {
                val[row] = d.re;
                for v in base..(base + WIDTH).min(nv) {
                    if v < nx {
                        jx[row][v] = d.d[v - base];
                    } else {
                        ju[row][v - nx] = d.d[v - base];
                    }
                }
            }
        }
        (val, jx, ju)
    }

    /// True when every parameter value is finite.
    pub fn params_finite(&self) -> bool {
        self.params.iter().flatten().all(|v| v.is_finite())
    }
}

/// The dynamics and their Jacobians at one point.
#[derive(Clone, Debug)]
pub struct Linearized {
    /// `f`.
    pub f: Vec<f64>,
    /// `df/dx`.
    pub a: Vec<Vec<f64>>,
    /// `df/du`.
    pub b: Vec<Vec<f64>>,
    /// `df/ds`.
    pub ds: Vec<f64>,
}
