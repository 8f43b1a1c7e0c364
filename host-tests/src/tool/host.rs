//! The SCvx runtime of `solver-core` on the host, with every size known only
//! at run time.
//!
//! [`HostProblem::from_file`] parses and lowers a problem description, builds
//! the subproblem layout and analyzes its KKT pattern exactly as the
//! generator does ([`codegen::scvx::ScvxStructure`]), and evaluates the
//! dynamics, their Jacobians and the constraint maps with the expression
//! interpreter on the symbolic derivative graph. [`HostProblem::solve`] then
//! runs [`solver_core::scvx::solve`] over heap storage: the same loop, the
//! same settings and the same subproblem as the generated crate, without
//! compiling anything.

use codegen::problem::dag::{Dag, NodeId};
use codegen::problem::emit::{LoopParts, dynamics_parts, jacobian};
use codegen::problem::interp::{Env, eval};
use codegen::problem::lower::Model as Lowered;
use codegen::problem::spec::FinalTime;
use codegen::scvx::ScvxStructure;
use solver_core::discretize::Dynamics;
use solver_core::scvx::{
    self, Buffers, Hold, Model, Observer, Settings, SubproblemPattern, Summary, Workspace,
};
use std::path::Path;

/// The tolerance the generated crates use for the nonlinear defects of a
/// converged trajectory.
pub const TOL_DEFECT: f64 = 1e-4;

/// Derivative graph nodes of one constraint.
#[derive(Clone, Debug)]
struct ConstraintNodes {
    map: Vec<NodeId>,
    jx: Vec<NodeId>,
    ju: Vec<NodeId>,
}

/// A problem description ready to solve on the host.
pub struct HostProblem {
    /// The lowered model.
    pub model: Lowered,
    /// The subproblem structure (layout, conic sparsity, KKT analysis).
    pub structure: ScvxStructure,
    /// SCvx settings (from the description's `settings`).
    pub settings: Settings<f64>,
    /// Parameter values, one flat vector per parameter (defaults on entry).
    pub params: Vec<Vec<f64>>,
    elem_sizes: Vec<usize>,
    dag: Dag,
    /// Roots evaluated per dynamics call: `f`, `df/dx`, `df/du`, `df/ds`.
    dyn_roots: Vec<NodeId>,
    loops: Vec<LoopParts>,
    constraints: Vec<ConstraintNodes>,
}

/// The trajectory and storage of one host solve.
#[derive(Clone, Debug)]
pub struct HostState {
    /// States, node-major.
    pub x: Vec<f64>,
    /// Controls, node-major.
    pub u: Vec<f64>,
    /// Dilation per interval.
    pub s: Vec<f64>,
    /// Fixed initial state values (free components unread).
    pub initial: Vec<f64>,
    /// Fixed final state values.
    pub final_: Vec<f64>,
    work: Vec<f64>,
}

impl HostState {
    /// Final time of the stored trajectory.
    pub fn final_time(&self) -> f64 {
        if self.s.is_empty() {
            0.0
        } else {
            self.s.iter().sum::<f64>() / self.s.len() as f64
        }
    }

    /// Floats of heap storage the solve uses (trajectory and workspace).
    pub fn floats(&self) -> usize {
        self.x.len()
            + self.u.len()
            + self.s.len()
            + self.initial.len()
            + self.final_.len()
            + self.work.len()
    }
}

/// The SCvx settings a generated crate derives from the description.
pub fn settings_of(model: &Lowered) -> Settings<f64> {
    let s = &model.settings;
    let c = solver_core::conic::Settings {
        equilibrate_enable: s.equilibration,
        iterative_refinement_enable: s.refinement,
        ..solver_core::conic::Settings::default()
    };
    let c = match s.refinement_tolerance {
        Some(t) => c.with_refinement_tolerance(t),
        None => c,
    };
    let tolerance = |t: Option<f64>, otherwise| t.map_or(otherwise, |t| c.with_tolerance(t));
    let conic = tolerance(s.subproblem_tolerance, c);
    Settings {
        hold: match s.discretization {
            codegen::problem::spec::Hold::Foh => Hold::Foh,
            codegen::problem::spec::Hold::Zoh => Hold::Zoh,
        },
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
        adaptive: true,
        conic,
        endgame_step: s.endgame_step,
        endgame_conic: tolerance(s.endgame_tolerance, conic),
        endgame_refine: s.endgame_refine,
    }
}

impl HostProblem {
    /// Parses, lowers and analyzes a problem file.
    ///
    /// # Errors
    /// The located diagnostics of the parser, or a message for a model the
    /// SCvx subproblem does not support.
    pub fn from_file(path: &Path) -> Result<Self, String> {
        let spec = codegen::problem::parse_file(path).map_err(|e| e.to_string())?;
        Self::from_model(codegen::problem::lower::lower(&spec))
    }

    /// Builds the host problem of a lowered model.
    ///
    /// # Errors
    /// A message for a model the SCvx subproblem does not support.
    pub fn from_model(model: Lowered) -> Result<Self, String> {
        let structure = ScvxStructure::from_model(&model)?;
        // the same sequence of graph operations as the layout, so the
        // Jacobian patterns are the layout's
        let mut dag = model.dag.clone();
        let parts = dynamics_parts(&model, &mut dag);
        let lay = &structure.layout;
        if parts.a.rows != lay.a_rows
            || parts.a.cols != lay.a_cols
            || parts.b.rows != lay.b_rows
            || parts.b.cols != lay.b_cols
        {
            return Err(format!(
                "model `{}`: dynamics Jacobian pattern differs from the layout",
                model.name
            ));
        }
        let mut constraints = Vec::new();
        for (c, lc) in model.constraints.iter().zip(&lay.constraints) {
            let jx = jacobian(&mut dag, &c.map, &model.state_leaves());
            let ju = jacobian(&mut dag, &c.map, &model.control_leaves());
            if jx.rows != lc.jx_rows
                || jx.cols != lc.jx_cols
                || ju.rows != lc.ju_rows
                || ju.cols != lc.ju_cols
            {
                return Err(format!(
                    "constraint `{}`: Jacobian pattern differs from the layout",
                    c.name
                ));
            }
            constraints.push(ConstraintNodes {
                map: c.map.clone(),
                jx: jx.values,
                ju: ju.values,
            });
        }
        let mut dyn_roots = parts.f.clone();
        dyn_roots.extend(&parts.a.values);
        dyn_roots.extend(&parts.b.values);
        dyn_roots.extend(&parts.ds);
        let (params, elem_sizes) = model.param_defaults();
        Ok(HostProblem {
            settings: settings_of(&model),
            params,
            elem_sizes,
            dag,
            dyn_roots,
            loops: parts.loops,
            constraints,
            structure,
            model,
        })
    }

    /// State dimension.
    pub fn nx(&self) -> usize {
        self.model.nx
    }

    /// Control dimension.
    pub fn nu(&self) -> usize {
        self.model.nu
    }

    /// Nodes.
    pub fn nodes(&self) -> usize {
        self.model.settings.nodes
    }

    /// Sizes of the workspace.
    pub fn workspace(&self) -> Workspace {
        let lay = &self.structure.layout;
        Workspace {
            nx: lay.nx,
            nu: lay.nu,
            nodes: lay.nodes,
            a_nnz: lay.a_rows.len(),
            b_nnz: lay.b_rows.len(),
            sub: self.structure.dims,
            conic: self.structure.analysis.dims(),
        }
    }

    /// The guess of the description with its boundary values (cold start).
    pub fn initial_state(&self) -> HostState {
        let (nx, nu, nn) = (self.nx(), self.nu(), self.nodes());
        let m = &self.model;
        let mut x = vec![0.0; nn * nx];
        let mut u = vec![0.0; nn * nu];
        for k in 0..nn {
            if let Some(g) = m.state_guess.get(k) {
                for (d, v) in x[k * nx..(k + 1) * nx].iter_mut().zip(g) {
                    *d = *v;
                }
            }
            if let Some(g) = m.control_guess.get(k) {
                for (d, v) in u[k * nu..(k + 1) * nu].iter_mut().zip(g) {
                    *d = *v;
                }
            }
        }
        let initial: Vec<f64> = m.initial.iter().map(|v| v.unwrap_or(0.0)).collect();
        let final_: Vec<f64> = m.final_.iter().map(|v| v.unwrap_or(0.0)).collect();
        if nn > 0 {
            for i in 0..nx {
                if m.initial[i].is_some() {
                    x[i] = initial[i];
                }
                if m.final_[i].is_some() {
                    x[(nn - 1) * nx + i] = final_[i];
                }
            }
        }
        let tf = match m.time.final_time {
            FinalTime::Fixed(t) => t,
            FinalTime::Free { guess, .. } => guess,
        };
        HostState {
            x,
            u,
            s: vec![tf; nn.saturating_sub(1)],
            initial,
            final_,
            work: vec![0.0; self.workspace().len()],
        }
    }

    /// Runs the SCvx loop of `solver-core` from the trajectory in `state`
    /// with the parameters [`HostProblem::params`] and leaves the result
    /// there.
    pub fn solve<O: Observer<f64>>(&self, state: &mut HostState, observer: &mut O) -> Summary<f64> {
        self.solve_with_params(&self.params, state, observer)
    }

    /// As [`HostProblem::solve`] with other parameter values (flat, one
    /// vector per parameter, as [`HostProblem::params`]).
    pub fn solve_with_params<O: Observer<f64>>(
        &self,
        params: &[Vec<f64>],
        state: &mut HostState,
        observer: &mut O,
    ) -> Summary<f64> {
        let invalid = Summary {
            status: scvx::Status::InvalidInput,
            iterations: 0,
            objective: 0.0,
            final_time: 0.0,
            max_virtual_control: 0.0,
            max_violation: 0.0,
        };
        let sizes_match = params.len() == self.params.len()
            && params
                .iter()
                .zip(&self.params)
                .all(|(a, b)| a.len() == b.len());
        if !sizes_match || params.iter().flatten().any(|v| !v.is_finite()) {
            return invalid;
        }
        let st = &self.structure;
        let p_up = st.socp.p_upper.clone().unwrap_or_default();
        let pat = SubproblemPattern {
            dims: st.dims,
            kkt: st.analysis.pattern(),
            p_colptr: &p_up.colptr,
            p_rowval: &p_up.rowval,
            a_colptr: &st.socp.a.colptr,
            a_rowval: &st.socp.a.rowval,
            a_slot: &st.a_slot,
            g_colptr: &st.socp.g.colptr,
            g_rowval: &st.socp.g.rowval,
            g_slot: &st.g_slot,
        };
        let eval = Interpreted { p: self, params };
        st.layout.with_layout(|lay| {
            scvx::solve(
                lay,
                &pat,
                &eval,
                &self.settings,
                Buffers {
                    x: &mut state.x,
                    u: &mut state.u,
                    s: &mut state.s,
                    initial: &state.initial,
                    final_: &state.final_,
                    work: &mut state.work,
                },
                observer,
            )
        })
    }

    /// The dilated dynamics and their sparse Jacobians at the parameters
    /// `params`, in the layout's entry order, exactly as the runtime
    /// evaluates them; false when the sizes do not match.
    #[allow(clippy::too_many_arguments)]
    pub fn dynamics_jacobians(
        &self,
        params: &[Vec<f64>],
        x: &[f64],
        u: &[f64],
        s: f64,
        f: &mut [f64],
        a: &mut [f64],
        b: &mut [f64],
        ds: &mut [f64],
    ) -> bool {
        Interpreted { p: self, params }.eval(x, u, s, f, a, b, ds)
    }

    /// The dilated dynamics `f(x, u, s)` at the parameters `params`.
    pub fn dynamics(&self, params: &[Vec<f64>], x: &[f64], u: &[f64], s: f64, f: &mut [f64]) {
        let env = Env {
            x,
            u,
            s,
            params,
            elem_sizes: &self.elem_sizes,
            index: 0,
        };
        for (d, v) in f.iter_mut().zip(self.model.eval_f(&env)) {
            *d = v;
        }
    }
}

/// The model of a [`HostProblem`] at a parameter set, as the runtime
/// evaluates it.
struct Interpreted<'a> {
    p: &'a HostProblem,
    params: &'a [Vec<f64>],
}

impl Interpreted<'_> {
    fn env<'b>(&'b self, x: &'b [f64], u: &'b [f64], s: f64, index: usize) -> Env<'b, f64> {
        Env {
            x,
            u,
            s,
            params: self.params,
            elem_sizes: &self.p.elem_sizes,
            index,
        }
    }
}

impl Dynamics<f64> for Interpreted<'_> {
    fn eval(
        &self,
        x: &[f64],
        u: &[f64],
        s: f64,
        f: &mut [f64],
        a: &mut [f64],
        b: &mut [f64],
        ds: &mut [f64],
    ) -> bool {
        let p = self.p;
        let (nx, na, nb) = (f.len(), a.len(), b.len());
        if x.len() != p.nx() || u.len() != p.nu() || nx != p.nx() || ds.len() != nx {
            return false;
        }
        if p.dyn_roots.len() != 2 * nx + na + nb {
            return false;
        }
        let v = eval(&p.dag, &p.dyn_roots, &self.env(x, u, s, 0));
        let (vf, rest) = v.split_at(nx);
        let (va, rest) = rest.split_at(na);
        let (vb, vds) = rest.split_at(nb);
        f.copy_from_slice(vf);
        a.copy_from_slice(va);
        b.copy_from_slice(vb);
        ds.copy_from_slice(vds);
        for l in &p.loops {
            let mut roots = vec![l.term, l.ds];
            roots.extend(l.a.iter().map(|e| e.1));
            roots.extend(l.b.iter().map(|e| e.1));
            for i in 0..l.count {
                let t = eval(&p.dag, &roots, &self.env(x, u, s, i));
                let (Some(fr), Some(dr)) = (f.get_mut(l.row), ds.get_mut(l.row)) else {
                    return false;
                };
                *fr += t[0];
                *dr += t[1];
                for (&(entry, _), val) in l.a.iter().zip(&t[2..]) {
                    match a.get_mut(entry) {
                        Some(d) => *d += val,
                        None => return false,
                    }
                }
                for (&(entry, _), val) in l.b.iter().zip(&t[2 + l.a.len()..]) {
                    match b.get_mut(entry) {
                        Some(d) => *d += val,
                        None => return false,
                    }
                }
            }
        }
        true
    }
}

impl Model<f64> for Interpreted<'_> {
    fn constraint(
        &self,
        index: usize,
        element: usize,
        x: &[f64],
        u: &[f64],
        c: &mut [f64],
        jx: &mut [f64],
        ju: &mut [f64],
    ) -> bool {
        let p = self.p;
        let Some(nodes) = p.constraints.get(index) else {
            return false;
        };
        if c.len() != nodes.map.len() || jx.len() != nodes.jx.len() || ju.len() != nodes.ju.len() {
            return false;
        }
        let env = self.env(x, u, 0.0, element);
        let mut roots = nodes.map.clone();
        roots.extend(&nodes.jx);
        roots.extend(&nodes.ju);
        let v = eval(&p.dag, &roots, &env);
        let (vc, rest) = v.split_at(c.len());
        let (vx, vu) = rest.split_at(jx.len());
        c.copy_from_slice(vc);
        jx.copy_from_slice(vx);
        ju.copy_from_slice(vu);
        true
    }
}
