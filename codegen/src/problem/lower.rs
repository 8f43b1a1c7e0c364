//! Lowering of a checked spec into the form the SCvx runtime consumes.
//!
//! * Time dilation: time is normalized to tau in [0, 1] and every state
//!   derivative becomes `dx/dtau = s * f(x, u, p)`, with the dilation
//!   factor `s` (final time when constant) a decision variable.
//! * CTCS: each group of path constraints `g(x, u) <= 0` adds an integral
//!   state `y' = sum(max(0, g)^2)` with `y(0) = 0`; the runtime bounds its
//!   increment over each interval.
//! * Bolza to Mayer: a running cost `integral(L)` adds a state `z' = L`,
//!   `z(0) = 0`, and the objective weights `z` at the last node.
//! * Finite state bounds become CTCS terms too when `bounds_ctcs` is set.

use super::dag::{Dag, Leaf, NodeId, Op};
use super::interp::{Env, Scalar, eval};
use super::spec::{
    Boundary, ConstraintSpec, FinalTime, ObjTerm, ParamSpec, Place, Settings, Spec, TimeSpec,
};

/// What an entry of the lowered state vector is.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum StateKind {
    /// Declared by the user.
    User,
    /// CTCS integral state of the named group.
    Ctcs(String),
    /// Integral of the running cost.
    RunningCost,
}

/// A named block of the state or control vector.
#[derive(Debug, Clone)]
pub struct Block {
    /// Name.
    pub name: String,
    /// First component.
    pub offset: usize,
    /// Number of components.
    pub len: usize,
    /// Origin.
    pub kind: StateKind,
}

/// The lowered model.
#[derive(Debug, Clone)]
pub struct Model {
    /// Problem name.
    pub name: String,
    /// Settings.
    pub settings: Settings,
    /// Runtime parameters.
    pub params: Vec<ParamSpec>,
    /// Time description.
    pub time: TimeSpec,
    /// The expression graph (the spec's, extended).
    pub dag: Dag,
    /// State blocks (user states first, then augmented states).
    pub states: Vec<Block>,
    /// Control blocks.
    pub controls: Vec<Block>,
    /// Lowered state dimension.
    pub nx: usize,
    /// Control dimension.
    pub nu: usize,
    /// Dilated dynamics `s * f(x, u, p)`, one node per lowered state.
    pub f: Vec<NodeId>,
    /// Lower state bounds (`None`: inactive).
    pub state_lower: Vec<Option<f64>>,
    /// Upper state bounds.
    pub state_upper: Vec<Option<f64>>,
    /// Lower control bounds.
    pub control_lower: Vec<Option<f64>>,
    /// Upper control bounds.
    pub control_upper: Vec<Option<f64>>,
    /// Fixed initial values (`None`: free).
    pub initial: Vec<Option<f64>>,
    /// Fixed final values (`None`: free).
    pub final_: Vec<Option<f64>>,
    /// State guess per node.
    pub state_guess: Vec<Vec<f64>>,
    /// Control guess per node.
    pub control_guess: Vec<Vec<f64>>,
    /// Objective: weights of state components at the last node.
    pub objective_final: Vec<(usize, f64)>,
    /// Objective: weight of the final time.
    pub objective_time: f64,
    /// CTCS integral states: (group, state index).
    pub ctcs: Vec<(String, usize)>,
    /// Terms summed over a parameter array and added to one row of `f`.
    pub loops: Vec<LoopTerm>,
    /// Nodal constraints (path constraints are folded into `ctcs`).
    pub constraints: Vec<ConstraintSpec>,
}

/// `f[row] += sum over i < count of term(i)`, where `term` reads element `i`
/// of parameter arrays through `Elem::Loop` leaves (dilated like `f`).
#[derive(Debug, Clone)]
pub struct LoopTerm {
    /// Row of `f`.
    pub row: usize,
    /// Array length.
    pub count: usize,
    /// The summand.
    pub term: NodeId,
}

fn square_excess(dag: &mut Dag, g: NodeId) -> NodeId {
    let z = dag.constant(0.0);
    let m = dag.op(Op::Max(z, g));
    dag.op(Op::Powi(m, 2))
}

/// Lowers a checked spec.
pub fn lower(spec: &Spec) -> Model {
    let mut dag = spec.dag.clone();
    let nodes = spec.settings.nodes;
    let nx_user = spec.nx();
    let mut f_phys = spec.dynamics.clone();
    let mut states: Vec<Block> = spec
        .states
        .iter()
        .map(|v| Block {
            name: v.name.clone(),
            offset: v.offset,
            len: v.shape.len(),
            kind: StateKind::User,
        })
        .collect();
    let controls: Vec<Block> = spec
        .controls
        .iter()
        .map(|v| Block {
            name: v.name.clone(),
            offset: v.offset,
            len: v.shape.len(),
            kind: StateKind::User,
        })
        .collect();
    let flat = |vs: &[super::spec::VarSpec],
                f: &dyn Fn(&super::spec::VarSpec) -> Vec<Option<f64>>| {
        vs.iter().flat_map(f).collect::<Vec<_>>()
    };
    let mut state_lower = flat(&spec.states, &|v| v.lower.clone());
    let mut state_upper = flat(&spec.states, &|v| v.upper.clone());
    let control_lower = flat(&spec.controls, &|v| v.lower.clone());
    let control_upper = flat(&spec.controls, &|v| v.upper.clone());
    let bc = |b: &Boundary, n: usize| match b {
        Boundary::Fixed(x) => x.iter().map(|&v| Some(v)).collect(),
        Boundary::Mixed(x) => x.clone(),
        _ => vec![None; n],
    };
    let mut initial = flat(&spec.states, &|v| bc(&v.initial, v.shape.len()));
    let mut final_ = flat(&spec.states, &|v| bc(&v.final_, v.shape.len()));
    let mut state_guess: Vec<Vec<f64>> = (0..nodes)
        .map(|k| {
            spec.states
                .iter()
                .flat_map(|v| v.guess[k].clone())
                .collect()
        })
        .collect();
    let control_guess: Vec<Vec<f64>> = (0..nodes)
        .map(|k| {
            spec.controls
                .iter()
                .flat_map(|v| v.guess[k].clone())
                .collect()
        })
        .collect();

    // CTCS groups in order of first appearance.
    let mut groups: Vec<(String, Vec<NodeId>)> = Vec::new();
    let add_term = |groups: &mut Vec<(String, Vec<NodeId>)>, g: &str, t: NodeId| match groups
        .iter_mut()
        .find(|(n, _)| n == g)
    {
        Some((_, v)) => v.push(t),
        None => groups.push((g.to_string(), vec![t])),
    };
    if spec.settings.bounds_ctcs {
        for k in 0..nx_user {
            let x = dag.leaf(Leaf::State(k as u32));
            if let Some(hi) = state_upper[k] {
                let h = dag.constant(hi);
                let g = dag.sub(x, h);
                let t = square_excess(&mut dag, g);
                add_term(&mut groups, "path", t);
            }
            if let Some(lo) = state_lower[k] {
                let l = dag.constant(lo);
                let g = dag.sub(l, x);
                let t = square_excess(&mut dag, g);
                add_term(&mut groups, "path", t);
            }
        }
    }
    let mut constraints = Vec::new();
    let mut loop_terms: Vec<(String, usize, NodeId)> = Vec::new();
    for c in &spec.constraints {
        match &c.place {
            Place::Ctcs(group) => {
                let terms: Vec<NodeId> =
                    c.map.iter().map(|&g| square_excess(&mut dag, g)).collect();
                if c.over.is_some() {
                    // Summed over the array at run time: one loop, not copies.
                    let t = dag.sum(&terms);
                    loop_terms.push((group.clone(), c.count, t));
                    if !groups.iter().any(|(n, _)| n == group) {
                        groups.push((group.clone(), Vec::new()));
                    }
                } else {
                    for t in terms {
                        add_term(&mut groups, group, t);
                    }
                }
            }
            Place::Nodes(_) => constraints.push(c.clone()),
        }
    }
    let mut ctcs = Vec::new();
    for (g, terms) in &groups {
        let k = f_phys.len();
        f_phys.push(dag.sum(terms));
        states.push(Block {
            name: format!("ctcs_{g}"),
            offset: k,
            len: 1,
            kind: StateKind::Ctcs(g.clone()),
        });
        ctcs.push((g.clone(), k));
    }
    let mut objective_final = Vec::new();
    let mut objective_time = 0.0;
    let mut running = Vec::new();
    for t in &spec.objective {
        match *t {
            ObjTerm::Time(w) => objective_time += w,
            ObjTerm::Final(k, w) => objective_final.push((k, w)),
            ObjTerm::Integral(l, w) => {
                let wl = dag.constant(w);
                running.push(dag.mul(wl, l));
            }
        }
    }
    if !running.is_empty() {
        let k = f_phys.len();
        f_phys.push(dag.sum(&running));
        states.push(Block {
            name: "running_cost".into(),
            offset: k,
            len: 1,
            kind: StateKind::RunningCost,
        });
        objective_final.push((k, 1.0));
    }
    let nx = f_phys.len();
    for _ in nx_user..nx {
        state_lower.push(None);
        state_upper.push(None);
        initial.push(Some(0.0));
        final_.push(None);
    }
    for row in &mut state_guess {
        row.resize(nx, 0.0);
    }
    if let FinalTime::Fixed(_) = spec.time.final_time {
        objective_time = 0.0;
    }
    let s = dag.leaf(Leaf::Dilation);
    let f = f_phys.iter().map(|&e| dag.mul(s, e)).collect();
    let loops = loop_terms
        .into_iter()
        .map(|(g, count, t)| LoopTerm {
            row: ctcs
                .iter()
                .find(|(n, _)| *n == g)
                .map(|(_, k)| *k)
                .unwrap_or(0),
            count,
            term: dag.mul(s, t),
        })
        .collect();
    Model {
        name: spec.name.clone(),
        settings: spec.settings.clone(),
        params: spec.params.clone(),
        time: spec.time.clone(),
        dag,
        states,
        controls,
        nx,
        nu: spec.nu(),
        f,
        state_lower,
        state_upper,
        control_lower,
        control_upper,
        initial,
        final_,
        state_guess,
        control_guess,
        objective_final,
        objective_time,
        ctcs,
        loops,
        constraints,
    }
}

impl Model {
    /// The variables a Jacobian is taken with respect to: states, controls.
    pub fn state_leaves(&self) -> Vec<Leaf> {
        (0..self.nx as u32).map(Leaf::State).collect()
    }

    /// Control leaves.
    pub fn control_leaves(&self) -> Vec<Leaf> {
        (0..self.nu as u32).map(Leaf::Control).collect()
    }

    /// Evaluates the dilated dynamics `f` (loop terms included) with the
    /// interpreter.
    pub fn eval_f<S: Scalar>(&self, env: &Env<'_, S>) -> Vec<S> {
        let mut f = eval(&self.dag, &self.f, env);
        for l in &self.loops {
            for i in 0..l.count {
                let e = Env {
                    x: env.x,
                    u: env.u,
                    s: env.s.clone(),
                    params: env.params,
                    elem_sizes: env.elem_sizes,
                    index: i,
                };
                let t = eval(&self.dag, &[l.term], &e);
                if let (Some(row), Some(t)) = (f.get_mut(l.row), t.into_iter().next()) {
                    *row = row.clone() + t;
                }
            }
        }
        f
    }

    /// Flat default values of every parameter and their element sizes, as
    /// the interpreter takes them.
    pub fn param_defaults(&self) -> (Vec<Vec<f64>>, Vec<usize>) {
        (
            self.params.iter().map(|p| p.default.clone()).collect(),
            self.params.iter().map(|p| p.shape.len()).collect(),
        )
    }
}
