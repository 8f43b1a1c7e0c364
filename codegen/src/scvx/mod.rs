//! Generation-time structure of the SCvx subproblem and the emitter of a
//! model crate's `solver.rs`.
//!
//! [`ScvxStructure::from_model`] builds the runtime [`Layout`] of a lowered
//! model (sparsity of the dynamics and constraint Jacobians, the structural
//! pattern of the transition and control matrices, bounds), runs the
//! runtime's own walk ([`solver_core::scvx::assemble`]) with zero values to
//! record every entry, builds the conic problem's sparsity as a
//! [`SocpProblem`] and analyzes its KKT system. [`solver_source`] emits all of
//! it as `const` tables together with the `Solver` type.

use crate::problem::emit::{dynamics_parts, has_variational_product, jacobian};
use crate::problem::lower::Model;
use crate::problem::spec::{Class as SClass, FinalTime, Form as SForm, Norm, Place};
use crate::socp::{
    AnalysisOptions, Csc, KktAnalysis, Ordering, SocpProblem, analyze_with_options, index_array,
};
use proc_macro2::{Literal, TokenStream};
use quote::{format_ident, quote};
use solver_core::scvx::{
    Class, ConstraintLayout, Form, Layout, Sink, SubproblemDims, TimeLayout, ZeroValues, assemble,
};

/// One constraint's owned structure.
#[derive(Clone, Debug)]
pub struct OwnedConstraint {
    /// Name in the model.
    pub name: String,
    /// Class.
    pub class: Class,
    /// Form.
    pub form: Form,
    /// Rows of the map.
    pub rows: usize,
    /// State-Jacobian rows.
    pub jx_rows: Vec<usize>,
    /// State-Jacobian columns.
    pub jx_cols: Vec<usize>,
    /// Control-Jacobian rows.
    pub ju_rows: Vec<usize>,
    /// Control-Jacobian columns.
    pub ju_cols: Vec<usize>,
    /// `(node, element)` pairs.
    pub at: Vec<(usize, usize)>,
}

/// Owned version of the runtime [`Layout`].
#[derive(Clone, Debug)]
pub struct OwnedLayout {
    /// State dimension.
    pub nx: usize,
    /// Control dimension.
    pub nu: usize,
    /// Nodes.
    pub nodes: usize,
    /// `df/dx` rows.
    pub a_rows: Vec<usize>,
    /// `df/dx` columns.
    pub a_cols: Vec<usize>,
    /// `df/du` rows.
    pub b_rows: Vec<usize>,
    /// `df/du` columns.
    pub b_cols: Vec<usize>,
    /// Structural pattern of `Phi`.
    pub phi_pattern: Vec<(usize, usize)>,
    /// Structural pattern of `Bm`, `Bp`.
    pub gamma_pattern: Vec<(usize, usize)>,
    /// Lower state bounds.
    pub state_lower: Vec<Option<f64>>,
    /// Upper state bounds.
    pub state_upper: Vec<Option<f64>>,
    /// Lower control bounds.
    pub control_lower: Vec<Option<f64>>,
    /// Upper control bounds.
    pub control_upper: Vec<Option<f64>>,
    /// Fixed initial values.
    pub initial: Vec<Option<f64>>,
    /// Fixed final values.
    pub final_: Vec<Option<f64>>,
    /// Dilation bounds.
    pub dilation: (f64, f64),
    /// Final time.
    pub time: TimeLayout<f64>,
    /// CTCS states.
    pub ctcs: Vec<usize>,
    /// Final-state objective terms.
    pub objective_final: Vec<(usize, f64)>,
    /// Final-time weight.
    pub objective_time: f64,
    /// Nodal constraints.
    pub constraints: Vec<OwnedConstraint>,
}

/// Structural closure of `I + A`: `(i, j)` when state `i` at the end of an
/// interval can depend on state `j` at its start.
pub fn transition_pattern(nx: usize, a_rows: &[usize], a_cols: &[usize]) -> Vec<Vec<bool>> {
    let mut r = vec![vec![false; nx]; nx];
    for (i, row) in r.iter_mut().enumerate() {
        row[i] = true;
    }
    loop {
        let mut changed = false;
        for (&i, &l) in a_rows.iter().zip(a_cols) {
            let src = r[l].clone();
            for (dst, on) in r[i].iter_mut().zip(src) {
                if on && !*dst {
                    *dst = true;
                    changed = true;
                }
            }
        }
        if !changed {
            return r;
        }
    }
}

impl OwnedLayout {
    /// The layout of a lowered model.
    ///
    /// # Errors
    /// A message for constraint forms the subproblem does not support.
    pub fn from_model(model: &Model) -> Result<Self, String> {
        let mut dag = model.dag.clone();
        let parts = dynamics_parts(model, &mut dag);
        let nx = model.nx;
        let nu = model.nu;
        let reach = transition_pattern(nx, &parts.a.rows, &parts.a.cols);
        let mut phi_pattern = Vec::new();
        for (i, row) in reach.iter().enumerate() {
            for (j, &on) in row.iter().enumerate() {
                if on {
                    phi_pattern.push((i, j));
                }
            }
        }
        let mut gamma_pattern = Vec::new();
        for (i, row) in reach.iter().enumerate() {
            for j in 0..nu {
                let on = parts
                    .b
                    .rows
                    .iter()
                    .zip(&parts.b.cols)
                    .any(|(&l, &c)| c == j && row[l]);
                if on {
                    gamma_pattern.push((i, j));
                }
            }
        }
        let mut constraints = Vec::new();
        for c in &model.constraints {
            let jx = jacobian(&mut dag, &c.map, &model.state_leaves());
            let ju = jacobian(&mut dag, &c.map, &model.control_leaves());
            let class = match c.class {
                SClass::Convex => Class::Convex,
                SClass::ConvexOverNonlinear => Class::ConvexOverNonlinear,
                SClass::Nonconvex => Class::Nonconvex,
            };
            let form = match c.form {
                SForm::NonPositive => Form::NonPositive,
                SForm::Zero => Form::Zero,
                SForm::Cone(Norm::Inf) => Form::ConeInf,
                SForm::Cone(Norm::Two) if class != Class::Nonconvex => Form::ConeTwo,
                other => {
                    return Err(format!(
                        "constraint `{}`: form {other:?} with class {:?} is not supported by the SCvx subproblem",
                        c.name, c.class
                    ));
                }
            };
            let at = match &c.place {
                Place::Nodes(list) => list.clone(),
                Place::Ctcs(_) => Vec::new(),
            };
            constraints.push(OwnedConstraint {
                name: c.name.clone(),
                class,
                form,
                rows: c.map.len(),
                jx_rows: jx.rows,
                jx_cols: jx.cols,
                ju_rows: ju.rows,
                ju_cols: ju.cols,
                at,
            });
        }
        let time = match model.time.final_time {
            FinalTime::Fixed(t) => TimeLayout::Fixed(t),
            FinalTime::Free { lower, upper, .. } => TimeLayout::Free {
                lower,
                upper: Some(upper),
            },
        };
        Ok(OwnedLayout {
            nx,
            nu,
            nodes: model.settings.nodes,
            a_rows: parts.a.rows,
            a_cols: parts.a.cols,
            b_rows: parts.b.rows,
            b_cols: parts.b.cols,
            phi_pattern,
            gamma_pattern,
            state_lower: model.state_lower.clone(),
            state_upper: model.state_upper.clone(),
            control_lower: model.control_lower.clone(),
            control_upper: model.control_upper.clone(),
            initial: model.initial.clone(),
            final_: model.final_.clone(),
            dilation: model.time.dilation,
            time,
            ctcs: model.ctcs.iter().map(|c| c.1).collect(),
            objective_final: model.objective_final.clone(),
            objective_time: model.objective_time,
            constraints,
        })
    }

    /// Runs `f` on the borrowed runtime layout.
    pub fn with_layout<R>(&self, f: impl FnOnce(&Layout<'_, f64>) -> R) -> R {
        let cons: Vec<ConstraintLayout<'_>> = self
            .constraints
            .iter()
            .map(|c| ConstraintLayout {
                class: c.class,
                form: c.form,
                rows: c.rows,
                jx_rows: &c.jx_rows,
                jx_cols: &c.jx_cols,
                ju_rows: &c.ju_rows,
                ju_cols: &c.ju_cols,
                at: &c.at,
            })
            .collect();
        let lay = Layout {
            nx: self.nx,
            nu: self.nu,
            nodes: self.nodes,
            a_rows: &self.a_rows,
            a_cols: &self.a_cols,
            b_rows: &self.b_rows,
            b_cols: &self.b_cols,
            phi_pattern: &self.phi_pattern,
            gamma_pattern: &self.gamma_pattern,
            state_lower: &self.state_lower,
            state_upper: &self.state_upper,
            control_lower: &self.control_lower,
            control_upper: &self.control_upper,
            initial: &self.initial,
            final_: &self.final_,
            dilation: self.dilation,
            time: self.time,
            ctcs: &self.ctcs,
            objective_final: &self.objective_final,
            objective_time: self.objective_time,
            constraints: &cons,
        };
        f(&lay)
    }
}

/// Records the positions of the walk.
#[derive(Default)]
struct Recorder {
    a: Vec<(usize, usize)>,
    g: Vec<(usize, usize)>,
    cones: Vec<usize>,
}

impl Sink<f64> for Recorder {
    fn a(&mut self, row: usize, col: usize, _: f64) {
        self.a.push((row, col));
    }
    fn b(&mut self, _: usize, _: f64) {}
    fn g(&mut self, row: usize, col: usize, _: f64) {
        self.g.push((row, col));
    }
    fn h(&mut self, _: usize, _: f64) {}
    fn cone(&mut self, size: usize) {
        self.cones.push(size);
    }
}

/// Stored position of each walk entry in a CSC matrix.
fn slots(csc: &Csc, entries: &[(usize, usize)]) -> Result<Vec<usize>, String> {
    entries
        .iter()
        .map(|&(r, c)| {
            let (lo, hi) = (csc.colptr[c], csc.colptr[c + 1]);
            csc.rowval[lo..hi]
                .binary_search(&r)
                .map(|p| lo + p)
                .map_err(|_| format!("entry ({r}, {c}) missing from the pattern"))
        })
        .collect()
}

/// The complete static structure of one problem's subproblem.
#[derive(Clone, Debug)]
pub struct ScvxStructure {
    /// The layout.
    pub layout: OwnedLayout,
    /// Walk sizes.
    pub dims: SubproblemDims,
    /// The conic sparsity (all values zero, `P` one).
    pub socp: SocpProblem,
    /// Its KKT analysis.
    pub analysis: KktAnalysis,
    /// Slot of each `A` entry of the walk.
    pub a_slot: Vec<usize>,
    /// Slot of each `G` entry of the walk.
    pub g_slot: Vec<usize>,
}

impl ScvxStructure {
    /// Builds and analyzes the subproblem structure of a lowered model, the
    /// bound rows eliminated from the KKT system (as in the conic crates).
    ///
    /// Elimination is an exact reformulation: every cold start takes the
    /// same iterations to the same objective as with every row kept
    /// (`scvx_bound_elimination.rs`), with up to 12% fewer instructions
    /// (the race 6%, powered_descent 0.9% more). The subproblem solutions still differ within the conic
    /// tolerance, and a path that amplifies such differences can end
    /// elsewhere: three_link_arm from a guess 1e3 outside its bounds (first
    /// step 4e7) agrees to 5e-9 after four iterations, separates by
    /// iteration 15 and stops at its iteration limit in a locally infeasible
    /// point from which the kept rows happen to converge.
    ///
    /// # Errors
    /// A message for unsupported constraints or an invalid structure.
    pub fn from_model(model: &Model) -> Result<Self, String> {
        Self::from_model_with(
            model,
            &AnalysisOptions {
                ordering: Ordering::Amd,
                eliminate_bounds: true,
            },
        )
    }

    /// As [`ScvxStructure::from_model`] with the given KKT analysis options.
    ///
    /// # Errors
    /// As [`ScvxStructure::from_model`].
    pub fn from_model_with(model: &Model, options: &AnalysisOptions) -> Result<Self, String> {
        let layout = OwnedLayout::from_model(model)?;
        let (dims, rec, valid) = layout.with_layout(|lay| {
            let mut rec = Recorder::default();
            assemble(lay, &ZeroValues, &mut rec);
            (lay.dims(), rec, lay.valid())
        });
        if !valid {
            return Err(format!("model `{}`: inconsistent SCvx layout", model.name));
        }
        let trip = |e: &[(usize, usize)]| e.iter().map(|&(r, c)| (r, c, 0.0)).collect::<Vec<_>>();
        let a = Csc::from_triplets(dims.p, dims.n, &trip(&rec.a));
        let g = Csc::from_triplets(dims.m, dims.n, &trip(&rec.g));
        let ntr = layout.nodes * (layout.nx + layout.nu) + layout.nodes - 1;
        let pdiag: Vec<(usize, usize, f64)> = (0..ntr).map(|j| (j, j, 1.0)).collect();
        let p_upper = Csc::from_triplets(dims.n, dims.n, &pdiag);
        let a_slot = slots(&a, &rec.a)?;
        let g_slot = slots(&g, &rec.g)?;
        let socp = SocpProblem {
            n: dims.n,
            m: dims.m,
            p: dims.p,
            l: dims.l,
            q: rec.cones.clone(),
            p_upper: Some(p_upper),
            c: vec![0.0; dims.n],
            a,
            b: vec![0.0; dims.p],
            g,
            h: vec![0.0; dims.m],
        };
        let analysis = analyze_with_options(&socp, options).map_err(|e| e.to_string())?;
        Ok(ScvxStructure {
            layout,
            dims,
            socp,
            analysis,
            a_slot,
            g_slot,
        })
    }
}

fn table(name: &str, v: &[usize], doc: &str) -> TokenStream {
    let id = format_ident!("{}", name);
    let n = Literal::usize_unsuffixed(v.len());
    // `NO_PARENT` by name: it is the target's `usize::MAX`
    let vals = index_array(v);
    quote! {
        #[doc = #doc]
        pub static #id: [usize; #n] = #vals;
    }
}

fn pair_table(name: &str, v: &[(usize, usize)], doc: &str) -> TokenStream {
    let id = format_ident!("{}", name);
    let n = Literal::usize_unsuffixed(v.len());
    let vals = v.iter().map(|&(a, b)| {
        let (a, b) = (Literal::usize_unsuffixed(a), Literal::usize_unsuffixed(b));
        quote!((#a, #b))
    });
    quote! {
        #[doc = #doc]
        pub static #id: [(usize, usize); #n] = [#(#vals),*];
    }
}

/// Text of `src/solver.rs` for a lowered model.
///
/// # Errors
/// As [`ScvxStructure::from_model`].
pub fn solver_source(model: &Model) -> Result<String, String> {
    let st = ScvxStructure::from_model(model)?;
    let tokens = solver_tokens(model, &st);
    let file = syn::parse2::<syn::File>(tokens).map_err(|e| e.to_string())?;
    Ok(crate::format::unparse(&file))
}

fn solver_tokens(model: &Model, st: &ScvxStructure) -> TokenStream {
    let variational = if has_variational_product(model) {
        quote! {
            fn variational(
                &self,
                t: &::solver_core::discretize::Terms<'_, Real>,
                v: &[Real],
                dv: &mut [Real],
            ) -> Result<(), ::solver_core::discretize::DiscretizeError> {
                let (Ok(v), Ok(f), Ok(a), Ok(b), Ok(ds), Ok(dv)) = (
                    <&[Real; model::AUG_LEN]>::try_from(v),
                    <&[Real; NX]>::try_from(t.f),
                    <&[Real; model::A_NNZ]>::try_from(t.a),
                    <&[Real; model::B_NNZ]>::try_from(t.b),
                    <&[Real; NX]>::try_from(t.ds),
                    <&mut [Real; model::AUG_LEN]>::try_from(dv),
                ) else {
                    return Err(::solver_core::discretize::DiscretizeError::Length);
                };
                model::variational(v, f, a, b, ds, t.lm, t.lp, t.foh, dv);
                Ok(())
            }
        }
    } else {
        quote!()
    };
    let pat = st.analysis.pattern();
    let d = pat.dims;
    let lay = &st.layout;
    let u = Literal::usize_unsuffixed;
    let (cn, cp, cm, cl, cq) = (u(d.n), u(d.p), u(d.m), u(d.l), u(d.num_soc));
    let (cnp, cna, cng, cnk, cnl) = (u(d.nnz_p), u(d.nnz_a), u(d.nnz_g), u(d.nnz_kkt), u(d.nnz_l));
    let cnb = u(d.nb);
    let sd = &st.dims;
    let (sn, sp, sm, sl, ssoc, sbuf, scl, sjx, sju) = (
        u(sd.n),
        u(sd.p),
        u(sd.m),
        u(sd.l),
        u(sd.num_soc),
        u(sd.buffers),
        u(sd.c_len),
        u(sd.jx_len),
        u(sd.ju_len),
    );
    let kkt_tables = [
        table("SOC", pat.soc, "Second-order cone sizes."),
        table("PERM", pat.perm, "KKT permutation."),
        table("IPERM", pat.iperm, "Inverse KKT permutation."),
        table("ETREE", pat.etree, "Elimination tree."),
        table("KKT_COLPTR", pat.kkt_colptr, "KKT column pointers."),
        table("KKT_ROWVAL", pat.kkt_rowval, "KKT row indices."),
        table("P_MAP", pat.p_map, "KKT slots of `P`."),
        table("A_MAP", pat.a_map, "KKT slots of `A`."),
        table("G_MAP", pat.g_map, "KKT slots of `G`."),
        table("DIAG_MAP", pat.diag_map, "KKT slots of the diagonal."),
        table("SOC_MAP", pat.soc_map, "KKT slots of the cone blocks."),
        table("L_COLPTR", pat.l_colptr, "Column pointers of `L`."),
        table("L_ROWVAL", pat.l_rowval, "Row indices of `L`."),
        table(
            "LROW_PTR",
            pat.lrow_ptr,
            "Row pointers of the row index of `L`.",
        ),
        table("LROW_COL", pat.lrow_col, "Columns of the row index of `L`."),
        table(
            "LROW_POS",
            pat.lrow_pos,
            "Positions of the row index of `L`.",
        ),
        table(
            "L_SNODE",
            pat.l_snode,
            "Supernode end of each column of `L`.",
        ),
        table("BOUND_ROW", pat.bound_row, "Eliminated bound rows of `G`."),
        table("BOUND_COL", pat.bound_col, "Variable of each bound row."),
        table("BOUND_NZ", pat.bound_nz, "Entry of `G` of each bound row."),
    ];
    let p_up = st.socp.p_upper.clone().unwrap_or_default();
    let sub_tables = [
        table("SUB_P_COLPTR", &p_up.colptr, "Column pointers of `P`."),
        table("SUB_P_ROWVAL", &p_up.rowval, "Row indices of `P`."),
        table("SUB_A_COLPTR", &st.socp.a.colptr, "Column pointers of `A`."),
        table("SUB_A_ROWVAL", &st.socp.a.rowval, "Row indices of `A`."),
        table(
            "SUB_A_SLOT",
            &st.a_slot,
            "Stored position of each walk entry of `A`.",
        ),
        table("SUB_G_COLPTR", &st.socp.g.colptr, "Column pointers of `G`."),
        table("SUB_G_ROWVAL", &st.socp.g.rowval, "Row indices of `G`."),
        table(
            "SUB_G_SLOT",
            &st.g_slot,
            "Stored position of each walk entry of `G`.",
        ),
        pair_table(
            "PHI_PATTERN",
            &lay.phi_pattern,
            "Structural pattern of the transition matrix.",
        ),
        pair_table(
            "GAMMA_PATTERN",
            &lay.gamma_pattern,
            "Structural pattern of the control matrices.",
        ),
    ];
    let cons = lay.constraints.iter().enumerate().map(|(ci, c)| {
        let up = c.name.to_uppercase();
        let rows = format_ident!("{}_ROWS", up);
        let jxr = format_ident!("{}_JX_ROWS", up);
        let jxc = format_ident!("{}_JX_COLS", up);
        let jur = format_ident!("{}_JU_ROWS", up);
        let juc = format_ident!("{}_JU_COLS", up);
        let class = match c.class {
            Class::Convex => quote!(scvx::Class::Convex),
            Class::ConvexOverNonlinear => quote!(scvx::Class::ConvexOverNonlinear),
            Class::Nonconvex => quote!(scvx::Class::Nonconvex),
        };
        let form = match c.form {
            Form::NonPositive => quote!(scvx::Form::NonPositive),
            Form::Zero => quote!(scvx::Form::Zero),
            Form::ConeInf => quote!(scvx::Form::ConeInf),
            Form::ConeTwo => quote!(scvx::Form::ConeTwo),
        };
        let ci = u(ci);
        quote! {
            ConstraintLayout {
                class: #class,
                form: #form,
                rows: model::#rows,
                jx_rows: &model::#jxr,
                jx_cols: &model::#jxc,
                ju_rows: &model::#jur,
                ju_cols: &model::#juc,
                at: model::CONSTRAINTS[#ci].at,
            }
        }
    });
    let ncons = u(lay.constraints.len());
    let cons_arms = lay.constraints.iter().enumerate().map(|(ci, c)| {
        let ci = u(ci);
        let up = c.name.to_uppercase();
        let rows = format_ident!("{}_ROWS", up);
        let jxn = format_ident!("{}_JX_NNZ", up);
        let jun = format_ident!("{}_JU_NNZ", up);
        let f = format_ident!("constraint_{}_jacobian", c.name);
        quote! {
            #ci => {
                let (Ok(c), Ok(jx), Ok(ju)) = (
                    <&mut [Real; model::#rows]>::try_from(c),
                    <&mut [Real; model::#jxn]>::try_from(jx),
                    <&mut [Real; model::#jun]>::try_from(ju),
                ) else {
                    return false;
                };
                model::#f(x, u, self.0, element, c, jx, ju)
            }
        }
    });
    let cons_match = if lay.constraints.is_empty() {
        quote!(false)
    } else {
        quote! {
            match index {
                #(#cons_arms)*
                _ => false,
            }
        }
    };
    let param_checks = model.params.iter().map(|p| {
        let f = format_ident!("{}", p.name);
        quote!(p.#f.all_finite())
    });
    let params_body = if model.params.is_empty() {
        quote!(let _ = p; true)
    } else {
        quote!(#(#param_checks)&&*)
    };
    let name = &model.name;
    let doc = format!(
        "The SCvx solver of `{name}`: subproblem layout, conic KKT pattern and the [`Solver`] with all its storage."
    );
    quote! {
        #![doc = #doc]
        #![allow(clippy::unreadable_literal, clippy::large_stack_arrays)]
        use crate::model::{self, Real, NX, NU, NODES};
        use ::solver_core::conic::{ConicDims, KktPattern, NO_PARENT};
        use ::solver_core::discretize::Dynamics;
        use ::solver_core::scvx::{
            self, Buffers, ConstraintLayout, Layout, Model, Observer, SubproblemDims,
            SubproblemPattern, Summary, TimeLayout, Workspace,
        };
        use ::solver_core::Float;

        #(#kkt_tables)*
        #(#sub_tables)*

        /// Conic sizes of the subproblem.
        pub const CONIC_DIMS: ConicDims = ConicDims {
            n: #cn, p: #cp, m: #cm, l: #cl, num_soc: #cq,
            nnz_p: #cnp, nnz_a: #cna, nnz_g: #cng, nnz_kkt: #cnk, nnz_l: #cnl, nb: #cnb,
        };
        /// Sizes of the subproblem walk.
        pub const SUB_DIMS: SubproblemDims = SubproblemDims {
            n: #sn, p: #sp, m: #sm, l: #sl, num_soc: #ssoc, buffers: #sbuf,
            c_len: #scl, jx_len: #sjx, ju_len: #sju,
        };
        /// The static KKT pattern.
        pub static KKT: KktPattern<'static> = KktPattern {
            dims: CONIC_DIMS,
            soc: &SOC, perm: &PERM, iperm: &IPERM, etree: &ETREE,
            kkt_colptr: &KKT_COLPTR, kkt_rowval: &KKT_ROWVAL,
            p_map: &P_MAP, a_map: &A_MAP, g_map: &G_MAP, diag_map: &DIAG_MAP, soc_map: &SOC_MAP,
            l_colptr: &L_COLPTR, l_rowval: &L_ROWVAL,
            lrow_ptr: &LROW_PTR, lrow_col: &LROW_COL, lrow_pos: &LROW_POS, l_snode: &L_SNODE,
            bound_row: &BOUND_ROW, bound_col: &BOUND_COL, bound_nz: &BOUND_NZ,
        };
        /// The subproblem pattern.
        pub static PATTERN: SubproblemPattern<'static> = SubproblemPattern {
            dims: SUB_DIMS,
            kkt: KktPattern {
                dims: CONIC_DIMS,
                soc: &SOC, perm: &PERM, iperm: &IPERM, etree: &ETREE,
                kkt_colptr: &KKT_COLPTR, kkt_rowval: &KKT_ROWVAL,
                p_map: &P_MAP, a_map: &A_MAP, g_map: &G_MAP, diag_map: &DIAG_MAP, soc_map: &SOC_MAP,
                l_colptr: &L_COLPTR, l_rowval: &L_ROWVAL,
                lrow_ptr: &LROW_PTR, lrow_col: &LROW_COL, lrow_pos: &LROW_POS, l_snode: &L_SNODE,
                bound_row: &BOUND_ROW, bound_col: &BOUND_COL, bound_nz: &BOUND_NZ,
            },
            p_colptr: &SUB_P_COLPTR, p_rowval: &SUB_P_ROWVAL,
            a_colptr: &SUB_A_COLPTR, a_rowval: &SUB_A_ROWVAL, a_slot: &SUB_A_SLOT,
            g_colptr: &SUB_G_COLPTR, g_rowval: &SUB_G_ROWVAL, g_slot: &SUB_G_SLOT,
        };
        /// The constraint layouts, in `model::CONSTRAINTS` order.
        pub static CONSTRAINT_LAYOUTS: [ConstraintLayout<'static>; #ncons] = [#(#cons),*];
        const TIME: TimeLayout<Real> = match model::FINAL_TIME {
            model::FinalTime::Fixed(t) => TimeLayout::Fixed(t),
            model::FinalTime::Free { lower, upper, .. } => TimeLayout::Free { lower, upper: Some(upper) },
        };
        /// The subproblem layout.
        pub static LAYOUT: Layout<'static, Real> = Layout {
            nx: NX, nu: NU, nodes: NODES,
            a_rows: &model::A_ROWS, a_cols: &model::A_COLS,
            b_rows: &model::B_ROWS, b_cols: &model::B_COLS,
            phi_pattern: &PHI_PATTERN, gamma_pattern: &GAMMA_PATTERN,
            state_lower: &model::STATE_LOWER, state_upper: &model::STATE_UPPER,
            control_lower: &model::CONTROL_LOWER, control_upper: &model::CONTROL_UPPER,
            initial: &model::INITIAL_STATE, final_: &model::FINAL_STATE,
            dilation: model::DILATION_BOUNDS,
            time: TIME,
            ctcs: &model::CTCS_STATES,
            objective_final: &model::OBJECTIVE_FINAL_STATE,
            objective_time: model::OBJECTIVE_TIME,
            constraints: &CONSTRAINT_LAYOUTS,
        };
        /// Workspace sizes.
        pub const WORKSPACE: Workspace = Workspace {
            nx: NX, nu: NU, nodes: NODES,
            a_nnz: model::A_NNZ, b_nnz: model::B_NNZ,
            sub: SUB_DIMS, conic: CONIC_DIMS,
        };
        /// Floats of the SCvx workspace.
        pub const WORK_LEN: usize = WORKSPACE.len();
        /// Intervals.
        pub const INTERVALS: usize = NODES - 1;
        /// Bytes of one [`Solver`].
        pub const SOLVER_BYTES: usize = core::mem::size_of::<Solver>();

        #[allow(dead_code)]
        trait AllFinite {
            fn all_finite(&self) -> bool;
        }
        impl AllFinite for Real {
            fn all_finite(&self) -> bool {
                Float::is_finite(*self)
            }
        }
        impl<T: AllFinite, const K: usize> AllFinite for [T; K] {
            fn all_finite(&self) -> bool {
                self.iter().all(AllFinite::all_finite)
            }
        }

        fn params_finite(p: &model::Params) -> bool {
            #params_body
        }

        /// The model at a parameter set, as the SCvx runtime evaluates it.
        pub struct Eval<'a>(pub &'a model::Params);

        impl Dynamics<Real> for Eval<'_> {
            fn eval(&self, x: &[Real], u: &[Real], s: Real, f: &mut [Real], a: &mut [Real], b: &mut [Real], ds: &mut [Real]) -> bool {
                let (Ok(x), Ok(u), Ok(f), Ok(a), Ok(b), Ok(ds)) = (
                    <&[Real; NX]>::try_from(x),
                    <&[Real; NU]>::try_from(u),
                    <&mut [Real; NX]>::try_from(f),
                    <&mut [Real; model::A_NNZ]>::try_from(a),
                    <&mut [Real; model::B_NNZ]>::try_from(b),
                    <&mut [Real; NX]>::try_from(ds),
                ) else {
                    return false;
                };
                model::dynamics_jacobians(x, u, s, self.0, f, a, b, ds);
                true
            }
            #variational
        }

        impl Model<Real> for Eval<'_> {
            #[allow(unused_variables)]
            fn constraint(&self, index: usize, element: usize, x: &[Real], u: &[Real], c: &mut [Real], jx: &mut [Real], ju: &mut [Real]) -> bool {
                let (Ok(x), Ok(u)) = (<&[Real; NX]>::try_from(x), <&[Real; NU]>::try_from(u)) else {
                    return false;
                };
                #cons_match
            }
        }

        /// Default tolerance on the largest scaled nonlinear defect of a
        /// converged trajectory.
        pub const TOL_DEFECT: Real = 1e-4;

        /// Smallest virtual-control tolerance (scaled 1-norm) when `Real`
        /// is single precision, where the conic subproblems are solved to
        /// about 1e-4.
        pub const TOL_VIRTUAL_CONTROL_SINGLE: Real = 1e-4;

        /// `Real` is single precision: the defaults switch to the conic
        /// solver's single-precision settings.
        const SINGLE: bool = core::mem::size_of::<Real>() == 4;

        /// The settings of the model description as SCvx settings.
        pub fn default_settings() -> scvx::Settings<Real> {
            let s = model::SETTINGS;
            let (conic, endgame_conic) = conic_settings(&s);
            scvx::Settings {
                hold: match s.discretization {
                    model::Hold::Foh => scvx::Hold::Foh,
                    model::Hold::Zoh => scvx::Hold::Zoh,
                },
                substeps: s.substeps,
                max_iterations: s.max_iterations,
                trust_region_weight: s.trust_region_weight,
                virtual_control_weight: s.virtual_control_weight,
                virtual_buffer_weight: s.virtual_buffer_weight,
                cost_weight: s.cost_weight,
                tol_trust_region: s.tol_trust_region,
                tol_virtual_control: if SINGLE {
                    s.tol_virtual_control.max(TOL_VIRTUAL_CONTROL_SINGLE)
                } else {
                    s.tol_virtual_control
                },
                tol_virtual_buffer: s.tol_virtual_buffer,
                tol_defect: TOL_DEFECT,
                ctcs_tolerance: s.ctcs_tolerance,
                trust_region_factor: s.trust_region_factor,
                max_weight_scaling: s.max_weight_scaling,
                adaptive: true,
                conic,
                endgame_step: s.endgame_step,
                endgame_conic,
                endgame_refine: s.endgame_refine,
            }
        }

        /// The conic settings of the subproblems and of the end-game ones.
        fn conic_settings(
            s: &model::Settings,
        ) -> (::solver_core::conic::Settings<Real>, ::solver_core::conic::Settings<Real>) {
            // the subproblem is already scaled from the bounds: no
            // right-hand-side scaling on top (in f32 it stalls the race)
            let (c, floor) = if SINGLE {
                let c = ::solver_core::conic::Settings {
                    equilibrate_rhs: false,
                    equilibrate_enable: s.equilibration,
                    // refinement stays on: unrefined f32 directions
                    // (static regularization 1e-5) fail the race's
                    // first subproblem
                    ..::solver_core::conic::Settings::single_precision()
                };
                // never below the single-precision tolerances
                let c = match s.refinement_tolerance {
                    Some(t) => c.with_refinement_tolerance(t.max(c.iterative_refinement_reltol)),
                    None => c,
                };
                (c, c.tol_gap_abs.max(c.tol_feas))
            } else {
                let c = ::solver_core::conic::Settings {
                    equilibrate_enable: s.equilibration,
                    iterative_refinement_enable: s.refinement,
                    ..::solver_core::conic::Settings::default()
                };
                let c = match s.refinement_tolerance {
                    Some(t) => c.with_refinement_tolerance(t),
                    None => c,
                };
                (c, 0.0)
            };
            let tolerance = |t: Option<Real>, otherwise| match t {
                Some(t) => c.with_tolerance(t.max(floor)),
                None => otherwise,
            };
            let main = tolerance(s.subproblem_tolerance, c);
            (main, tolerance(s.endgame_tolerance, main))
        }

        /// The SCvx solver with all of its storage ([`SOLVER_BYTES`] bytes;
        /// place it in a `static` or on the heap on a small stack).
        ///
        /// Every `solve` starts from the stored trajectory: the guess of the
        /// problem description after [`Solver::new`] or [`Solver::reset_guess`],
        /// the previous solution otherwise (warm start).
        pub struct Solver {
            /// Runtime parameters.
            pub params: model::Params,
            /// SCvx settings.
            pub settings: scvx::Settings<Real>,
            x: [Real; NODES * NX],
            u: [Real; NODES * NU],
            s: [Real; INTERVALS],
            initial: [Real; NX],
            final_: [Real; NX],
            work: [Real; WORK_LEN],
        }

        impl Default for Solver {
            fn default() -> Self {
                Self::new()
            }
        }

        impl Solver {
            /// A solver with the default parameters, settings and guess.
            pub fn new() -> Self {
                let mut s = Solver {
                    params: model::Params::DEFAULT,
                    settings: default_settings(),
                    x: [0.0; NODES * NX],
                    u: [0.0; NODES * NU],
                    s: [0.0; INTERVALS],
                    initial: [0.0; NX],
                    final_: [0.0; NX],
                    work: [0.0; WORK_LEN],
                };
                for i in 0..NX {
                    s.initial[i] = model::INITIAL_STATE[i].unwrap_or(0.0);
                    s.final_[i] = model::FINAL_STATE[i].unwrap_or(0.0);
                }
                s.reset_guess();
                s
            }

            /// Restores the guess of the problem description (cold start).
            pub fn reset_guess(&mut self) {
                for k in 0..NODES {
                    self.x[k * NX..(k + 1) * NX].copy_from_slice(&model::STATE_GUESS[k]);
                    self.u[k * NU..(k + 1) * NU].copy_from_slice(&model::CONTROL_GUESS[k]);
                }
                // boundary values override the guess at the end nodes
                for i in 0..NX {
                    if model::INITIAL_STATE[i].is_some() {
                        self.x[i] = self.initial[i];
                    }
                    if model::FINAL_STATE[i].is_some() {
                        self.x[(NODES - 1) * NX + i] = self.final_[i];
                    }
                }
                let tf = match model::FINAL_TIME {
                    model::FinalTime::Fixed(t) => t,
                    model::FinalTime::Free { guess, .. } => guess,
                };
                self.s = [tf; INTERVALS];
            }

            /// Sets the values of the fixed initial state components (free
            /// components are ignored).
            pub fn set_initial_state(&mut self, x0: &[Real; NX]) {
                self.initial = *x0;
            }

            /// Sets the values of the fixed final state components.
            pub fn set_final_state(&mut self, xf: &[Real; NX]) {
                self.final_ = *xf;
            }

            /// Sets the trajectory the next solve starts from; the dilation
            /// of every interval is the final time `tf`.
            pub fn set_guess(&mut self, x: &[[Real; NX]; NODES], u: &[[Real; NU]; NODES], tf: Real) {
                for k in 0..NODES {
                    self.x[k * NX..(k + 1) * NX].copy_from_slice(&x[k]);
                    self.u[k * NU..(k + 1) * NU].copy_from_slice(&u[k]);
                }
                self.s = [tf; INTERVALS];
            }

            /// Runs SCvx from the stored trajectory.
            pub fn solve<O: Observer<Real>>(&mut self, observer: &mut O) -> Summary<Real> {
                if !params_finite(&self.params) {
                    return Summary {
                        status: scvx::Status::InvalidInput,
                        iterations: 0,
                        objective: 0.0,
                        final_time: 0.0,
                        max_virtual_control: 0.0,
                        max_violation: 0.0,
                    };
                }
                let eval = Eval(&self.params);
                scvx::solve(
                    &LAYOUT,
                    &PATTERN,
                    &eval,
                    &self.settings,
                    Buffers {
                        x: &mut self.x,
                        u: &mut self.u,
                        s: &mut self.s,
                        initial: &self.initial,
                        final_: &self.final_,
                        work: &mut self.work,
                    },
                    observer,
                )
            }

            /// States of node `k`.
            pub fn state(&self, k: usize) -> Option<&[Real]> {
                self.x.get(k * NX..(k + 1) * NX)
            }

            /// Controls of node `k`.
            pub fn control(&self, k: usize) -> Option<&[Real]> {
                self.u.get(k * NU..(k + 1) * NU)
            }

            /// All states, node-major.
            pub fn states(&self) -> &[Real; NODES * NX] {
                &self.x
            }

            /// All controls, node-major.
            pub fn controls(&self) -> &[Real; NODES * NU] {
                &self.u
            }

            /// Time dilation of each interval.
            pub fn dilations(&self) -> &[Real; INTERVALS] {
                &self.s
            }

            /// Final time of the stored trajectory.
            pub fn final_time(&self) -> Real {
                self.s.iter().sum::<Real>() / (INTERVALS as Real)
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use solver_core::scvx::Values;

    fn quadrotor() -> Model {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../generated/problems/quadrotor_racing.traj");
        crate::problem::lower::lower(&crate::problem::parse_file(&path).expect("parse"))
    }

    /// Deterministic pseudo-random values for every quantity of the walk.
    struct Noise;

    fn h(a: usize, b: usize, c: usize, tag: usize) -> f64 {
        let mut x = (a as u64) << 40 ^ (b as u64) << 20 ^ (c as u64) ^ (tag as u64) << 56;
        x ^= x >> 33;
        x = x.wrapping_mul(0xff51_afd7_ed55_8ccd);
        x ^= x >> 33;
        (x % 2001) as f64 / 1000.0 - 1.0
    }

    impl Values<f64> for Noise {
        fn phi(&self, k: usize, i: usize, j: usize) -> f64 {
            h(k, i, j, 1)
        }
        fn bm(&self, k: usize, i: usize, j: usize) -> f64 {
            h(k, i, j, 2)
        }
        fn bp(&self, k: usize, i: usize, j: usize) -> f64 {
            h(k, i, j, 3)
        }
        fn sd(&self, k: usize, i: usize) -> f64 {
            h(k, i, 0, 4)
        }
        fn xprop(&self, k: usize, i: usize) -> f64 {
            h(k, i, 0, 5)
        }
        fn xbar(&self, k: usize, i: usize) -> f64 {
            h(k, i, 0, 6)
        }
        fn ubar(&self, k: usize, j: usize) -> f64 {
            h(k, j, 0, 7)
        }
        fn sbar(&self, k: usize) -> f64 {
            h(k, 0, 0, 8)
        }
        fn xscale(&self, i: usize) -> (f64, f64) {
            (2.0 + h(i, 0, 0, 9), h(i, 0, 0, 10))
        }
        fn uscale(&self, j: usize) -> (f64, f64) {
            (2.0 + h(j, 0, 0, 11), h(j, 0, 0, 12))
        }
        fn sscale(&self) -> (f64, f64) {
            (3.0, 1.5)
        }
        fn initial(&self, i: usize) -> f64 {
            h(i, 0, 0, 13)
        }
        fn final_(&self, i: usize) -> f64 {
            h(i, 0, 0, 14)
        }
        fn ctcs_eps(&self) -> f64 {
            1e-4
        }
        fn c(&self, off: usize) -> f64 {
            h(off, 0, 0, 15)
        }
        fn jx(&self, off: usize) -> f64 {
            h(off, 0, 0, 16)
        }
        fn ju(&self, off: usize) -> f64 {
            h(off, 0, 0, 17)
        }
    }

    #[derive(Default)]
    struct Triplets {
        a: Vec<(usize, usize, f64)>,
        g: Vec<(usize, usize, f64)>,
    }

    impl Sink<f64> for Triplets {
        fn a(&mut self, row: usize, col: usize, v: f64) {
            self.a.push((row, col, v));
        }
        fn b(&mut self, _: usize, _: f64) {}
        fn g(&mut self, row: usize, col: usize, v: f64) {
            self.g.push((row, col, v));
        }
        fn h(&mut self, _: usize, _: f64) {}
    }

    #[test]
    fn slots_reproduce_the_summed_triplets() {
        let st = ScvxStructure::from_model(&quadrotor()).expect("structure");
        let mut t = Triplets::default();
        st.layout.with_layout(|lay| assemble(lay, &Noise, &mut t));
        for (trip, csc, slot) in [
            (&t.a, &st.socp.a, &st.a_slot),
            (&t.g, &st.socp.g, &st.g_slot),
        ] {
            let reference = Csc::from_triplets(csc.nrows, csc.ncols, trip);
            assert_eq!(reference.colptr, csc.colptr);
            assert_eq!(reference.rowval, csc.rowval);
            let mut vals = vec![0.0; csc.nnz()];
            assert_eq!(slot.len(), trip.len());
            for (&s, &(_, _, v)) in slot.iter().zip(trip.iter()) {
                vals[s] += v;
            }
            for (a, b) in vals.iter().zip(&reference.nzval) {
                assert!((a - b).abs() <= 1e-15 * (1.0 + b.abs()), "{a} vs {b}");
            }
        }
    }

    #[test]
    fn quadrotor_subproblem_sizes() {
        let st = ScvxStructure::from_model(&quadrotor()).expect("structure");
        let (nx, nu, n) = (14, 6, 22);
        // node blocks, dilations, split virtual controls, no buffers
        assert_eq!(st.dims.n, n * (nx + nu) + (n - 1) + 2 * (n - 1) * nx);
        assert_eq!(st.dims.buffers, 0);
        assert_eq!(st.dims.num_soc, 0);
        // dynamics, the fixed boundary values and the two zero force
        // components (equal bounds) at every node
        let fixed0 = 7; // r, v, y
        let fixed_f = 3; // r
        assert_eq!(st.dims.p, (n - 1) * nx + fixed0 + fixed_f + 2 * n);
        assert_eq!(st.analysis.dims().n, st.dims.n);
    }

    #[test]
    fn transition_pattern_is_the_reachability_closure() {
        // x0' = x1, x1' = x2, x2' = 0, x3' = x3
        let r = transition_pattern(4, &[0, 1, 3], &[1, 2, 3]);
        assert!(r[0][0] && r[0][1] && r[0][2] && !r[0][3]);
        assert!(!r[1][0] && r[1][1] && r[1][2]);
        assert!(!r[2][0] && !r[2][1] && r[2][2]);
        assert!(r[3][3] && !r[3][0]);
    }
}
