//! Emission of the lowered model as `#![no_std]` Rust: differentiation,
//! sparse Jacobians with `const` index tables, straight-line `let`
//! statements over fixed-size arrays, through `quote` and `prettyplease`.
//!
//! The emitted model API (module `model` of a generated crate, or the module
//! a `trajopt::problem!` invocation expands to):
//!
//! * `Real`, `NX`, `NU`, `NODES`, the state and control blocks as ranges;
//! * `Params` (runtime parameters, `Params::DEFAULT`);
//! * `dynamics(x, u, s, p, f)`: `f = s * f(x, u, p)` (normalized time);
//! * `dynamics_jacobians(x, u, s, p, f, a, b, ds)`: also `a = df/dx`,
//!   `b = df/du` in the sparsity `A_ROWS`/`A_COLS`, `B_ROWS`/`B_COLS`, and
//!   the dilation column `ds = df/ds`;
//! * `variational(v, f, a, b, ds, lm, lp, foh, dv)`: the derivative of the
//!   discretization's augmented state as straight-line code over its
//!   structural nonzeros (absent past [`MAX_VARIATIONAL_TERMS`]);
//! * per nodal constraint `NAME`: `constraint_NAME(x, u, p, i, c)` and
//!   `constraint_NAME_jacobian(x, u, p, i, c, jx, ju)` (element `i` of the
//!   parameter array it runs over), with its index tables;
//! * the description tables: `CONSTRAINTS`, bounds, boundary conditions,
//!   guesses, objective, `SETTINGS`, `FINAL_TIME`, `CTCS_STATES`.

use super::dag::{Dag, Elem, Func, Leaf, NodeId, Op};
use super::lower::Model;
use super::spec::{Class, FinalTime, Form, Hold, Norm, Shape};
use proc_macro2::{Ident, Span, TokenStream};
use quote::{format_ident, quote};
use std::collections::{BTreeSet, HashMap};

/// The scalar type of an emitted crate.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Real {
    /// Double precision (default).
    #[default]
    F64,
    /// Single precision.
    F32,
}

/// A sparse Jacobian: nonzero entries in row-major order.
#[derive(Debug, Clone, Default)]
pub struct Sparse {
    /// Row of each entry.
    pub rows: Vec<usize>,
    /// Column of each entry.
    pub cols: Vec<usize>,
    /// Value node of each entry.
    pub values: Vec<NodeId>,
}

/// Exact sparse Jacobian of `outputs` with respect to `vars`: an entry
/// exists when the output depends on the variable in the graph and its
/// derivative does not simplify to zero.
pub fn jacobian(dag: &mut Dag, outputs: &[NodeId], vars: &[Leaf]) -> Sparse {
    let mut j = Sparse::default();
    for (r, &o) in outputs.iter().enumerate() {
        for (c, &v) in vars.iter().enumerate() {
            if dag.deps(o).binary_search(&v).is_err() {
                continue;
            }
            let d = dag.diff(o, v);
            if dag.as_const(d) == Some(0.0) {
                continue;
            }
            j.rows.push(r);
            j.cols.push(c);
            j.values.push(d);
        }
    }
    j
}

/// Operation counts of the emitted dynamics with Jacobians.
#[derive(Debug, Clone, Copy)]
pub struct OpCounts {
    /// Evaluating every output as its own expression tree.
    pub before_cse: f64,
    /// Evaluating each distinct node once, as emitted.
    pub after_cse: usize,
}

/// The dynamics and its Jacobians as emitted: f, A, B, dilation column,
/// plus the terms summed in loops over parameter arrays.
pub struct DynamicsParts {
    /// `s * f` without the loop terms.
    pub f: Vec<NodeId>,
    /// `df/dx` (the pattern includes the loop terms' entries).
    pub a: Sparse,
    /// `df/du`.
    pub b: Sparse,
    /// `df/ds`.
    pub ds: Vec<NodeId>,
    /// Loop terms with their derivatives.
    pub loops: Vec<LoopParts>,
}

/// One loop term and its derivatives, as entries of the shared patterns.
pub struct LoopParts {
    /// Row of `f`.
    pub row: usize,
    /// Array length.
    pub count: usize,
    /// The summand.
    pub term: NodeId,
    /// (entry of `a`, derivative) pairs.
    pub a: Vec<(usize, NodeId)>,
    /// (entry of `b`, derivative) pairs.
    pub b: Vec<(usize, NodeId)>,
    /// Derivative with respect to the dilation.
    pub ds: NodeId,
}

fn merge_pattern(base: &Sparse, extra: &[(usize, usize)], zero: NodeId) -> Sparse {
    let mut map: std::collections::BTreeMap<(usize, usize), NodeId> = base
        .rows
        .iter()
        .zip(&base.cols)
        .zip(&base.values)
        .map(|((&r, &c), &v)| ((r, c), v))
        .collect();
    for &rc in extra {
        map.entry(rc).or_insert(zero);
    }
    let mut out = Sparse::default();
    for ((r, c), v) in map {
        out.rows.push(r);
        out.cols.push(c);
        out.values.push(v);
    }
    out
}

fn entry_index(s: &Sparse, r: usize, c: usize) -> usize {
    s.rows
        .iter()
        .zip(&s.cols)
        .position(|(&a, &b)| a == r && b == c)
        .unwrap_or(0)
}

/// Differentiates the lowered dynamics.
pub fn dynamics_parts(model: &Model, dag: &mut Dag) -> DynamicsParts {
    let xs = model.state_leaves();
    let us = model.control_leaves();
    let a0 = jacobian(dag, &model.f, &xs);
    let b0 = jacobian(dag, &model.f, &us);
    let ds = model
        .f
        .iter()
        .map(|&e| dag.diff(e, Leaf::Dilation))
        .collect();
    let mut raw = Vec::new();
    for l in &model.loops {
        let ja = jacobian(dag, &[l.term], &xs);
        let jb = jacobian(dag, &[l.term], &us);
        let d = dag.diff(l.term, Leaf::Dilation);
        raw.push((l, ja, jb, d));
    }
    let zero = dag.constant(0.0);
    let extra_a: Vec<(usize, usize)> = raw
        .iter()
        .flat_map(|(l, ja, _, _)| ja.cols.iter().map(move |&c| (l.row, c)))
        .collect();
    let extra_b: Vec<(usize, usize)> = raw
        .iter()
        .flat_map(|(l, _, jb, _)| jb.cols.iter().map(move |&c| (l.row, c)))
        .collect();
    let a = merge_pattern(&a0, &extra_a, zero);
    let b = merge_pattern(&b0, &extra_b, zero);
    let loops = raw
        .into_iter()
        .map(|(l, ja, jb, d)| LoopParts {
            row: l.row,
            count: l.count,
            term: l.term,
            a: ja
                .cols
                .iter()
                .zip(&ja.values)
                .map(|(&c, &v)| (entry_index(&a, l.row, c), v))
                .collect(),
            b: jb
                .cols
                .iter()
                .zip(&jb.values)
                .map(|(&c, &v)| (entry_index(&b, l.row, c), v))
                .collect(),
            ds: d,
        })
        .collect();
    DynamicsParts {
        f: model.f.clone(),
        a,
        b,
        ds,
        loops,
    }
}

/// Operation counts of `dynamics_jacobians`, before and after CSE.
pub fn dynamics_op_counts(model: &Model) -> OpCounts {
    let mut dag = model.dag.clone();
    let p = dynamics_parts(model, &mut dag);
    let mut roots = p.f.clone();
    roots.extend(&p.a.values);
    roots.extend(&p.b.values);
    roots.extend(&p.ds);
    for l in &p.loops {
        roots.push(l.term);
        roots.extend(l.a.iter().map(|e| e.1));
        roots.extend(l.b.iter().map(|e| e.1));
        roots.push(l.ds);
    }
    let (before, after) = dag.op_counts(&roots);
    OpCounts {
        before_cse: before,
        after_cse: after,
    }
}

/// Most multiply-adds of an emitted variational product
/// ([`variational_product`]); a model with more keeps the runtime's
/// generic loop over the sparsity tables.
pub const MAX_VARIATIONAL_TERMS: usize = 4096;

/// One entry of the variational product: `dv[index] = start + sum of
/// a[k] * v[src]` over `terms` in order, plus `b[k] * weight` when `b` is
/// set.
struct ProductEntry {
    index: usize,
    start: Start,
    terms: Vec<(usize, usize)>,
    b: Option<usize>,
}

/// The first operand of a [`ProductEntry`].
#[derive(Clone, Copy)]
enum Start {
    Zero,
    /// `f[r]`.
    F(usize),
    /// `ds[r]`.
    Ds(usize),
}

/// The straight-line product of `solver_core::discretize::Dynamics::variational`
/// for the dynamics parts: `(always, foh_only, terms)`, the entries of
/// `[x | Phi | Bm | S]` and of `Bp`, and the number of multiply-adds.
///
/// Only the entries of the augmented state that the sparsity of `A` and `B`
/// can make nonzero are written, from the terms whose source entry can be
/// nonzero; the structural zeros the runtime loop adds are exact zeros
/// (`+0`, since every sum starts at zero), so they change no bit. The `S`
/// column starts from `ds` and keeps every term of its row, as the runtime
/// does, so a `-0` in `ds` ends as it would there.
fn product_entries(
    parts: &DynamicsParts,
    dag: &Dag,
    nx: usize,
    nu: usize,
) -> (Vec<ProductEntry>, Vec<ProductEntry>, usize) {
    let w = 2 + nx + 2 * nu;
    let reach = crate::scvx::transition_pattern(nx, &parts.a.rows, &parts.a.cols);
    let ds_on: Vec<bool> = (0..nx)
        .map(|r| {
            dag.as_const(parts.ds[r]) != Some(0.0)
                || parts
                    .loops
                    .iter()
                    .any(|l| l.row == r && dag.as_const(l.ds) != Some(0.0))
        })
        .collect();
    // gamma[i][j]: column j of Bm (and Bp) can be nonzero in row i
    let gamma: Vec<Vec<bool>> = reach
        .iter()
        .map(|row| {
            (0..nu)
                .map(|j| {
                    parts
                        .b
                        .rows
                        .iter()
                        .zip(&parts.b.cols)
                        .any(|(&l, &c)| c == j && row[l])
                })
                .collect()
        })
        .collect();
    let s_on: Vec<bool> = reach
        .iter()
        .map(|row| row.iter().zip(&ds_on).any(|(&r, &d)| r && d))
        .collect();
    let row_entries = |i: usize| {
        parts
            .a
            .rows
            .iter()
            .zip(&parts.a.cols)
            .enumerate()
            .filter(move |(_, (r, _))| **r == i)
            .map(|(k, (_, &c))| (k, c))
    };
    let b_entry = |i: usize, j: usize| {
        parts
            .b
            .rows
            .iter()
            .zip(&parts.b.cols)
            .position(|(&r, &c)| r == i && c == j)
    };
    let (mut always, mut foh) = (Vec::new(), Vec::new());
    let mut count = 0;
    for i in 0..nx {
        always.push(ProductEntry {
            index: i * w,
            start: Start::F(i),
            terms: Vec::new(),
            b: None,
        });
        for j in (0..nx).filter(|&j| reach[i][j]) {
            let terms: Vec<(usize, usize)> = row_entries(i)
                .filter(|&(_, c)| reach[c][j])
                .map(|(k, c)| (k, c * w + 1 + j))
                .collect();
            if !terms.is_empty() {
                count += terms.len();
                always.push(ProductEntry {
                    index: i * w + 1 + j,
                    start: Start::Zero,
                    terms,
                    b: None,
                });
            }
        }
        for (offset, list) in [(1 + nx, &mut always), (1 + nx + nu, &mut foh)] {
            for j in (0..nu).filter(|&j| gamma[i][j]) {
                let terms: Vec<(usize, usize)> = row_entries(i)
                    .filter(|&(_, c)| gamma[c][j])
                    .map(|(k, c)| (k, c * w + offset + j))
                    .collect();
                let b = b_entry(i, j);
                if !terms.is_empty() || b.is_some() {
                    count += terms.len() + usize::from(b.is_some());
                    list.push(ProductEntry {
                        index: i * w + offset + j,
                        start: Start::Zero,
                        terms,
                        b,
                    });
                }
            }
        }
        if s_on[i] {
            let terms: Vec<(usize, usize)> =
                row_entries(i).map(|(k, c)| (k, c * w + w - 1)).collect();
            count += terms.len();
            always.push(ProductEntry {
                index: i * w + w - 1,
                start: Start::Ds(i),
                terms,
                b: None,
            });
        }
    }
    (always, foh, count)
}

/// True when the model module has the straight-line `variational` product
/// (at most [`MAX_VARIATIONAL_TERMS`] multiply-adds).
pub fn has_variational_product(model: &Model) -> bool {
    let mut dag = model.dag.clone();
    let parts = dynamics_parts(model, &mut dag);
    product_entries(&parts, &dag, model.nx, model.nu).2 <= MAX_VARIATIONAL_TERMS
}

/// The emitted `AUG_WIDTH`, `AUG_LEN` and `variational`, or nothing for a
/// model past [`MAX_VARIATIONAL_TERMS`].
fn variational_product(parts: &DynamicsParts, dag: &Dag, nx: usize, nu: usize) -> TokenStream {
    let (always, foh, count) = product_entries(parts, dag, nx, nu);
    if count > MAX_VARIATIONAL_TERMS {
        return quote!();
    }
    let mut used = BTreeSet::new();
    let mut store = |e: &ProductEntry, weight: &'static str| {
        let i = usize_lit(e.index);
        let mut sum = match e.start {
            Start::Zero => quote!(0.0),
            Start::F(r) => {
                used.insert("f");
                let r = usize_lit(r);
                quote!(f[#r])
            }
            Start::Ds(r) => {
                used.insert("ds");
                let r = usize_lit(r);
                quote!(ds[#r])
            }
        };
        for &(k, src) in &e.terms {
            used.insert("a");
            used.insert("v");
            let (k, src) = (usize_lit(k), usize_lit(src));
            sum = quote!(#sum + a[#k] * v[#src]);
        }
        if let Some(k) = e.b {
            used.insert("b");
            used.insert(weight);
            let (k, wt) = (usize_lit(k), ident(weight));
            sum = quote!(#sum + b[#k] * #wt);
        }
        quote!(dv[#i] = #sum;)
    };
    let first: Vec<TokenStream> = always.iter().map(|e| store(e, "lm")).collect();
    let second: Vec<TokenStream> = foh.iter().map(|e| store(e, "lp")).collect();
    let second = if second.is_empty() {
        quote!()
    } else {
        used.insert("foh");
        quote!(if foh { #(#second)* })
    };
    let guard = unused_guard(&used, &["v", "f", "a", "b", "ds", "lm", "lp", "foh"]);
    quote! {
        /// Columns of one row of the augmented state `[x | Phi | Bm | Bp | S]`
        /// of the discretization.
        pub const AUG_WIDTH: usize = 2 + NX + 2 * NU;
        /// Floats of the augmented state (`NX` rows of [`AUG_WIDTH`]).
        pub const AUG_LEN: usize = NX * AUG_WIDTH;
        /// The derivative of the augmented state `v` (row by row):
        /// `dv = A v[:, 1..] + [f | 0 | B lm | B lp | ds]` with `f`, `a = df/dx`,
        /// `b = df/du` and `ds` from [`dynamics_jacobians`]; `Bp` only when
        /// `foh`. Writes only the entries the sparsity can make nonzero (the
        /// others of `dv` stay as they are, zero for the integrator), each a
        /// sum from zero in the order of `A_ROWS`.
        #[allow(clippy::too_many_arguments)]
        pub fn variational(
            v: &[Real; AUG_LEN], f: &[Real; NX], a: &[Real; A_NNZ], b: &[Real; B_NNZ], ds: &[Real; NX],
            lm: Real, lp: Real, foh: bool, dv: &mut [Real; AUG_LEN],
        ) {
            #guard
            #(#first)*
            #second
        }
    }
}

fn lit(v: f64) -> TokenStream {
    let repr = format!("{:?}", v.abs());
    let l = syn::LitFloat::new(&repr, Span::call_site());
    if v < 0.0 { quote!(-#l) } else { quote!(#l) }
}

/// A literal as an operand: negative values parenthesized.
fn lit_operand(v: f64) -> TokenStream {
    let l = lit(v);
    if v < 0.0 { quote!((#l)) } else { l }
}

fn usize_lit(v: usize) -> proc_macro2::Literal {
    proc_macro2::Literal::usize_unsuffixed(v)
}

fn opt_lit(v: Option<f64>) -> TokenStream {
    match v {
        Some(x) => {
            let l = lit(x);
            quote!(Some(#l))
        }
        None => quote!(None),
    }
}

struct FnEmitter<'a> {
    dag: &'a Dag,
    model: &'a Model,
    names: HashMap<NodeId, Ident>,
    used: BTreeSet<&'static str>,
    loop_params: BTreeSet<u32>,
    next: usize,
}

impl FnEmitter<'_> {
    /// A new temporary name, unique within the function.
    fn fresh(&mut self) -> Ident {
        self.next += 1;
        format_ident!("t{}", self.next - 1)
    }

    fn param_name(&self, param: u32) -> Ident {
        let p = &self.model.params[param as usize];
        format_ident!("{}", p.name)
    }

    fn leaf(&mut self, l: Leaf) -> TokenStream {
        match l {
            Leaf::State(k) => {
                self.used.insert("x");
                let k = usize_lit(k as usize);
                quote!(x[#k])
            }
            Leaf::Control(k) => {
                self.used.insert("u");
                let k = usize_lit(k as usize);
                quote!(u[#k])
            }
            Leaf::Dilation => {
                self.used.insert("s");
                quote!(s)
            }
            Leaf::Param {
                param,
                elem,
                offset,
            } => {
                self.used.insert("p");
                let p = &self.model.params[param as usize];
                let name = self.param_name(param);
                let inner = match p.shape {
                    Shape::Scalar => quote!(),
                    Shape::Vector(_) => {
                        let o = usize_lit(offset as usize);
                        quote!([#o])
                    }
                    Shape::Matrix(_, n) => {
                        let (i, j) = (
                            usize_lit(offset as usize / n),
                            usize_lit(offset as usize % n),
                        );
                        quote!([#i][#j])
                    }
                };
                match elem {
                    Elem::Whole => quote!(p.#name #inner),
                    Elem::Fixed(e) => {
                        let e = usize_lit(e as usize);
                        quote!(p.#name[#e] #inner)
                    }
                    Elem::Loop => {
                        self.loop_params.insert(param);
                        let local = format_ident!("elem_{}", p.name);
                        if p.shape == Shape::Scalar {
                            quote!((*#local))
                        } else {
                            quote!(#local #inner)
                        }
                    }
                }
            }
        }
    }

    fn operand(&mut self, id: NodeId) -> TokenStream {
        match self.dag.get(id) {
            Op::Const(b) => lit_operand(f64::from_bits(b)),
            Op::Leaf(l) => self.leaf(l),
            _ => {
                let n = &self.names[&id];
                quote!(#n)
            }
        }
    }

    fn expr(&mut self, op: Op) -> TokenStream {
        let o = |s: &mut Self, id| s.operand(id);
        match op {
            // Leaves are inlined and loop sums emitted as loops by `body`.
            Op::Const(_) | Op::Leaf(_) | Op::LoopSum(..) => quote!(),
            Op::Add(a, b) => {
                let (a, b) = (o(self, a), o(self, b));
                quote!(#a + #b)
            }
            Op::Sub(a, b) => {
                let (a, b) = (o(self, a), o(self, b));
                quote!(#a - #b)
            }
            Op::Mul(a, b) => {
                let (a, b) = (o(self, a), o(self, b));
                quote!(#a * #b)
            }
            Op::Div(a, b) => {
                let (a, b) = (o(self, a), o(self, b));
                quote!(#a / #b)
            }
            Op::Neg(a) => {
                let a = o(self, a);
                quote!(-#a)
            }
            Op::Powi(a, k) => {
                let a = o(self, a);
                match k {
                    2 => quote!(#a * #a),
                    3 => quote!(#a * #a * #a),
                    -1 => quote!(1.0 / #a),
                    -2 => quote!(1.0 / (#a * #a)),
                    _ => {
                        let e = lit(k as f64);
                        quote!(Float::powf(#a, #e))
                    }
                }
            }
            Op::Powf(a, b) => {
                let (a, b) = (o(self, a), o(self, b));
                quote!(Float::powf(#a, #b))
            }
            Op::Atan2(a, b) => {
                let (a, b) = (o(self, a), o(self, b));
                quote!(Float::atan2(#a, #b))
            }
            Op::Min(a, b) => {
                let (a, b) = (o(self, a), o(self, b));
                quote!(Float::min(#a, #b))
            }
            Op::Max(a, b) => {
                let (a, b) = (o(self, a), o(self, b));
                quote!(Float::max(#a, #b))
            }
            Op::Call(f, a) => {
                let a = o(self, a);
                match f {
                    Func::Sin => quote!(Float::sin(#a)),
                    Func::Cos => quote!(Float::cos(#a)),
                    Func::Tan => quote!(Float::tan(#a)),
                    Func::Asin => quote!(Float::asin(#a)),
                    Func::Acos => quote!(Float::acos(#a)),
                    Func::Atan => quote!(Float::atan(#a)),
                    Func::Sqrt => quote!(Float::sqrt(#a)),
                    Func::Exp => quote!(Float::exp(#a)),
                    Func::Ln => quote!(Float::ln(#a)),
                    Func::Abs => quote!(Float::abs(#a)),
                    Func::Sign => quote!(Float::signum0(#a)),
                    Func::Step => quote!(if #a > 0.0 { 1.0 } else { 0.0 }),
                }
            }
        }
    }

    /// A `for` loop over the parameter arrays that the summands read,
    /// accumulating `target += value` for every output.
    fn loop_block(&mut self, count: usize, outputs: &[(TokenStream, NodeId)]) -> TokenStream {
        let saved_loop = std::mem::take(&mut self.loop_params);
        let roots: Vec<NodeId> = outputs.iter().map(|(_, n)| *n).collect();
        // Loop-invariant subexpressions are computed once, before the loop.
        let mut hoisted = Vec::new();
        let mut memo = HashMap::new();
        for id in self.dag.topo(&roots) {
            let op = self.dag.get(id);
            if matches!(op, Op::Const(_) | Op::Leaf(_))
                || self.names.contains_key(&id)
                || reads_loop_element(self.dag, id, &mut memo)
            {
                continue;
            }
            let e = self.expr(op);
            let name = self.fresh();
            hoisted.push(quote!(let #name: Real = #e;));
            self.names.insert(id, name);
        }
        let saved_names = self.names.clone();
        let mut lets = Vec::new();
        for id in self.dag.topo(&roots) {
            let op = self.dag.get(id);
            if matches!(op, Op::Const(_) | Op::Leaf(_)) || self.names.contains_key(&id) {
                continue;
            }
            let e = self.expr(op);
            let name = self.fresh();
            lets.push(quote!(let #name: Real = #e;));
            self.names.insert(id, name);
        }
        let stores: Vec<TokenStream> = outputs
            .iter()
            .map(|(t, n)| {
                let v = self.operand(*n);
                quote!(#t += #v;)
            })
            .collect();
        let params: Vec<u32> = self.loop_params.iter().copied().collect();
        let mut iter: Option<TokenStream> = None;
        let mut pat: Option<TokenStream> = None;
        for &pi in &params {
            let p = &self.model.params[pi as usize];
            let (field, local) = (ident(&p.name), format_ident!("elem_{}", p.name));
            (iter, pat) = match (iter, pat) {
                (Some(i), Some(q)) => (
                    Some(quote!(#i.zip(p.#field.iter()))),
                    Some(quote!((#q, #local))),
                ),
                _ => (Some(quote!(p.#field.iter())), Some(quote!(#local))),
            };
        }
        let n = usize_lit(count);
        let (iter, pat) = match (iter, pat) {
            (Some(i), Some(q)) => (i, q),
            _ => (quote!(0..#n), quote!(_)),
        };
        self.names = saved_names;
        self.loop_params = saved_loop;
        quote! {
            #(#hoisted)*
            for #pat in #iter {
                #(#lets)*
                #(#stores)*
            }
        }
    }

    /// Straight-line body computing `outputs` (pairs of target tokens and nodes).
    fn body(&mut self, outputs: &[(TokenStream, NodeId)]) -> TokenStream {
        let roots: Vec<NodeId> = outputs.iter().map(|(_, n)| *n).collect();
        let order = self.dag.topo_outside_loops(&roots);
        let mut lets = Vec::new();
        for id in order {
            let op = self.dag.get(id);
            if matches!(op, Op::Const(_) | Op::Leaf(_)) {
                continue;
            }
            if let Op::LoopSum(term, count) = op {
                let name = self.fresh();
                self.names.insert(id, name.clone());
                let block = self.loop_block(count as usize, &[(quote!(#name), term)]);
                lets.push(quote! {
                    let mut #name: Real = 0.0;
                    #block
                });
                continue;
            }
            let e = self.expr(op);
            let name = self.fresh();
            lets.push(quote!(let #name: Real = #e;));
            self.names.insert(id, name);
        }
        let stores: Vec<TokenStream> = outputs
            .iter()
            .map(|(t, n)| {
                let v = self.operand(*n);
                quote!(#t = #v;)
            })
            .collect();
        quote!(#(#lets)* #(#stores)*)
    }
}

/// True when the node reads an element selected by the loop index.
fn reads_loop_element(dag: &Dag, id: NodeId, memo: &mut HashMap<NodeId, bool>) -> bool {
    if let Some(&r) = memo.get(&id) {
        return r;
    }
    let op = dag.get(id);
    let r = match op {
        Op::Leaf(Leaf::Param {
            elem: Elem::Loop, ..
        }) => true,
        Op::Const(_) | Op::Leaf(_) => false,
        _ => {
            let (args, n) = op.args();
            args[..n].iter().any(|&a| reads_loop_element(dag, a, memo))
        }
    };
    memo.insert(id, r);
    r
}

fn ident(s: &str) -> Ident {
    format_ident!("{}", s)
}

fn index_table(name: &Ident, v: &[usize], doc: &str) -> TokenStream {
    let n = usize_lit(v.len());
    let vals = v.iter().map(|&x| usize_lit(x));
    let doc = format!(" {doc}");
    quote! {
        #[doc = #doc]
        pub const #name: [usize; #n] = [#(#vals),*];
    }
}

fn param_type(shape: Shape, array: Option<usize>) -> TokenStream {
    let elem = match shape {
        Shape::Scalar => quote!(Real),
        Shape::Vector(n) => {
            let n = usize_lit(n);
            quote!([Real; #n])
        }
        Shape::Matrix(m, n) => {
            let (m, n) = (usize_lit(m), usize_lit(n));
            quote!([[Real; #n]; #m])
        }
    };
    match array {
        None => elem,
        Some(k) => {
            let k = usize_lit(k);
            quote!([#elem; #k])
        }
    }
}

fn param_value(shape: Shape, vals: &[f64]) -> TokenStream {
    match shape {
        Shape::Scalar => lit(vals.first().copied().unwrap_or(0.0)),
        Shape::Vector(_) => {
            let v = vals.iter().map(|&x| lit(x));
            quote!([#(#v),*])
        }
        Shape::Matrix(_, n) => {
            let rows = vals.chunks(n.max(1)).map(|r| {
                let v = r.iter().map(|&x| lit(x));
                quote!([#(#v),*])
            });
            quote!([#(#rows),*])
        }
    }
}

fn unused_guard(used: &BTreeSet<&'static str>, all: &[&'static str]) -> TokenStream {
    let unused: Vec<Ident> = all
        .iter()
        .filter(|a| !used.contains(*a))
        .map(|a| ident(a))
        .collect();
    quote!(#(let _ = #unused;)*)
}

/// Tokens of the model module body, with the scalar of the `scalar` setting.
pub fn model_tokens(model: &Model) -> TokenStream {
    model_tokens_with(model, scalar_of(model))
}

/// The scalar chosen by the problem's `scalar` setting.
pub fn scalar_of(model: &Model) -> Real {
    if model.settings.single_precision {
        Real::F32
    } else {
        Real::F64
    }
}

/// Tokens of the model module body with the chosen scalar.
pub fn model_tokens_with(model: &Model, real: Real) -> TokenStream {
    let mut dag = model.dag.clone();
    let real_ty = match real {
        Real::F64 => quote!(f64),
        Real::F32 => quote!(f32),
    };
    let nx = usize_lit(model.nx);
    let nu = usize_lit(model.nu);
    let nodes = usize_lit(model.settings.nodes);

    // Layout.
    let block_consts = |blocks: &[super::lower::Block], prefix: &str| -> Vec<TokenStream> {
        blocks
            .iter()
            .map(|b| {
                let name = format_ident!("{}_{}", prefix, b.name.to_uppercase());
                let (lo, hi) = (usize_lit(b.offset), usize_lit(b.offset + b.len));
                let doc = format!(
                    " Components of `{}` in the {} vector.",
                    b.name,
                    prefix.to_lowercase()
                );
                quote! {
                    #[doc = #doc]
                    pub const #name: core::ops::Range<usize> = #lo..#hi;
                }
            })
            .collect()
    };
    let state_blocks = block_consts(&model.states, "STATE");
    let control_blocks = block_consts(&model.controls, "CONTROL");

    // Parameters.
    let pfields = model.params.iter().map(|p| {
        let n = ident(&p.name);
        let t = param_type(p.shape, p.array);
        let doc = format!(" Runtime parameter `{}`.", p.name);
        quote!(#[doc = #doc] pub #n: #t)
    });
    let pdefaults = model.params.iter().map(|p| {
        let n = ident(&p.name);
        let v = match p.array {
            None => param_value(p.shape, &p.default),
            Some(_) => {
                let els = p
                    .default
                    .chunks(p.shape.len().max(1))
                    .map(|c| param_value(p.shape, c));
                quote!([#(#els),*])
            }
        };
        quote!(#n: #v)
    });

    // Dynamics and Jacobians.
    let parts = dynamics_parts(model, &mut dag);
    let dyn_fn = {
        let mut e = FnEmitter {
            dag: &dag,
            model,
            names: HashMap::new(),
            used: BTreeSet::new(),
            loop_params: BTreeSet::new(),
            next: 0,
        };
        let outs: Vec<_> = parts
            .f
            .iter()
            .enumerate()
            .map(|(k, &n)| {
                let k = usize_lit(k);
                (quote!(f[#k]), n)
            })
            .collect();
        let body = e.body(&outs);
        let loops: Vec<TokenStream> = parts
            .loops
            .iter()
            .map(|l| {
                let r = usize_lit(l.row);
                e.loop_block(l.count, &[(quote!(f[#r]), l.term)])
            })
            .collect();
        let guard = unused_guard(&e.used, &["x", "u", "s", "p"]);
        let body = quote!(#body #(#loops)*);
        quote! {
            /// The dilated dynamics `f = s * f(x, u, p)` (derivative with respect to normalized time).
            pub fn dynamics(x: &[Real; NX], u: &[Real; NU], s: Real, p: &Params, f: &mut [Real; NX]) {
                #guard
                #body
            }
        }
    };
    let jac_fn = {
        let mut e = FnEmitter {
            dag: &dag,
            model,
            names: HashMap::new(),
            used: BTreeSet::new(),
            loop_params: BTreeSet::new(),
            next: 0,
        };
        let mut outs: Vec<(TokenStream, NodeId)> = Vec::new();
        for (k, &n) in parts.f.iter().enumerate() {
            let k = usize_lit(k);
            outs.push((quote!(f[#k]), n));
        }
        for (k, &n) in parts.a.values.iter().enumerate() {
            let k = usize_lit(k);
            outs.push((quote!(a[#k]), n));
        }
        for (k, &n) in parts.b.values.iter().enumerate() {
            let k = usize_lit(k);
            outs.push((quote!(b[#k]), n));
        }
        for (k, &n) in parts.ds.iter().enumerate() {
            let k = usize_lit(k);
            outs.push((quote!(ds[#k]), n));
        }
        let body = e.body(&outs);
        let loops: Vec<TokenStream> = parts
            .loops
            .iter()
            .map(|l| {
                let r = usize_lit(l.row);
                let mut outs = vec![(quote!(f[#r]), l.term)];
                for &(k, v) in &l.a {
                    let k = usize_lit(k);
                    outs.push((quote!(a[#k]), v));
                }
                for &(k, v) in &l.b {
                    let k = usize_lit(k);
                    outs.push((quote!(b[#k]), v));
                }
                outs.push((quote!(ds[#r]), l.ds));
                e.loop_block(l.count, &outs)
            })
            .collect();
        let guard = unused_guard(&e.used, &["x", "u", "s", "p"]);
        let body = quote!(#body #(#loops)*);
        quote! {
            /// The dilated dynamics with its exact Jacobians: `a = df/dx` (entries at
            /// `A_ROWS[k], A_COLS[k]`), `b = df/du` (at `B_ROWS`, `B_COLS`) and the
            /// dilation column `ds = df/ds`.
            #[allow(clippy::too_many_arguments)]
            pub fn dynamics_jacobians(
                x: &[Real; NX], u: &[Real; NU], s: Real, p: &Params,
                f: &mut [Real; NX], a: &mut [Real; A_NNZ], b: &mut [Real; B_NNZ], ds: &mut [Real; NX],
            ) {
                #guard
                #body
            }
        }
    };
    let var_fn = variational_product(&parts, &dag, model.nx, model.nu);
    let a_nnz = usize_lit(parts.a.values.len());
    let b_nnz = usize_lit(parts.b.values.len());
    let a_rows = index_table(
        &ident("A_ROWS"),
        &parts.a.rows,
        "Row of each entry of `df/dx`.",
    );
    let a_cols = index_table(
        &ident("A_COLS"),
        &parts.a.cols,
        "Column of each entry of `df/dx`.",
    );
    let b_rows = index_table(
        &ident("B_ROWS"),
        &parts.b.rows,
        "Row of each entry of `df/du`.",
    );
    let b_cols = index_table(
        &ident("B_COLS"),
        &parts.b.cols,
        "Column of each entry of `df/du`.",
    );

    // Constraints.
    let mut cons_items = Vec::new();
    let mut infos = Vec::new();
    for c in &model.constraints {
        let jx = jacobian(&mut dag, &c.map, &model.state_leaves());
        let ju = jacobian(&mut dag, &c.map, &model.control_leaves());
        let up = c.name.to_uppercase();
        let rows_c = format_ident!("{}_ROWS", up);
        let jx_nnz = format_ident!("{}_JX_NNZ", up);
        let ju_nnz = format_ident!("{}_JU_NNZ", up);
        let tabs = [
            index_table(
                &format_ident!("{}_JX_ROWS", up),
                &jx.rows,
                "Row of each entry of the state Jacobian.",
            ),
            index_table(
                &format_ident!("{}_JX_COLS", up),
                &jx.cols,
                "Column of each entry of the state Jacobian.",
            ),
            index_table(
                &format_ident!("{}_JU_ROWS", up),
                &ju.rows,
                "Row of each entry of the control Jacobian.",
            ),
            index_table(
                &format_ident!("{}_JU_COLS", up),
                &ju.cols,
                "Column of each entry of the control Jacobian.",
            ),
        ];
        let m = usize_lit(c.map.len());
        let (njx, nju) = (usize_lit(jx.values.len()), usize_lit(ju.values.len()));
        let fname = format_ident!("constraint_{}", c.name);
        let jname = format_ident!("constraint_{}_jacobian", c.name);
        let emit_fn = |with_jac: bool| {
            let mut e = FnEmitter {
                dag: &dag,
                model,
                names: HashMap::new(),
                used: BTreeSet::new(),
                loop_params: BTreeSet::new(),
                next: 0,
            };
            let mut outs: Vec<(TokenStream, NodeId)> = c
                .map
                .iter()
                .enumerate()
                .map(|(k, &n)| {
                    let k = usize_lit(k);
                    (quote!(c[#k]), n)
                })
                .collect();
            if with_jac {
                for (k, &n) in jx.values.iter().enumerate() {
                    let k = usize_lit(k);
                    outs.push((quote!(jx[#k]), n));
                }
                for (k, &n) in ju.values.iter().enumerate() {
                    let k = usize_lit(k);
                    outs.push((quote!(ju[#k]), n));
                }
            }
            let body = e.body(&outs);
            let binds = e
                .loop_params
                .iter()
                .map(|&pi| {
                    let p = &model.params[pi as usize];
                    let (local, field) = (format_ident!("elem_{}", p.name), ident(&p.name));
                    quote! {
                        let #local = match p.#field.get(i) {
                            Some(v) => v,
                            None => return false,
                        };
                    }
                })
                .collect::<Vec<_>>();
            let mut used = e.used.clone();
            if !binds.is_empty() {
                used.insert("i");
                used.insert("p");
            }
            if !jx.values.is_empty() {
                used.insert("jx");
            }
            if !ju.values.is_empty() {
                used.insert("ju");
            }
            let all: &[&'static str] = if with_jac {
                &["x", "u", "p", "i", "jx", "ju"]
            } else {
                &["x", "u", "p", "i"]
            };
            let guard = unused_guard(&used, all);
            (guard, binds, body)
        };
        let (g1, b1, body1) = emit_fn(false);
        let (g2, b2, body2) = emit_fn(true);
        let doc1 = format!(
            " Map `c` of constraint `{}` at loop element `i`; false when `i` is out of range.",
            c.name
        );
        let doc2 = format!(
            " Map of constraint `{}` and its sparse Jacobians; false when `i` is out of range.",
            c.name
        );
        cons_items.push(quote! {
            #[doc = " Rows of the constraint map."]
            pub const #rows_c: usize = #m;
            #[doc = " Nonzeros of the state Jacobian."]
            pub const #jx_nnz: usize = #njx;
            #[doc = " Nonzeros of the control Jacobian."]
            pub const #ju_nnz: usize = #nju;
            #(#tabs)*
            #[doc = #doc1]
            pub fn #fname(x: &[Real; NX], u: &[Real; NU], p: &Params, i: usize, c: &mut [Real; #rows_c]) -> bool {
                #g1
                #(#b1)*
                #body1
                true
            }
            #[doc = #doc2]
            #[allow(clippy::too_many_arguments)]
            pub fn #jname(
                x: &[Real; NX], u: &[Real; NU], p: &Params, i: usize,
                c: &mut [Real; #rows_c], jx: &mut [Real; #jx_nnz], ju: &mut [Real; #ju_nnz],
            ) -> bool {
                #g2
                #(#b2)*
                #body2
                true
            }
        });
        let class = match c.class {
            Class::Convex => quote!(ConstraintClass::Convex),
            Class::ConvexOverNonlinear => quote!(ConstraintClass::ConvexOverNonlinear),
            Class::Nonconvex => quote!(ConstraintClass::Nonconvex),
        };
        let form = match c.form {
            Form::NonPositive => quote!(ConstraintForm::NonPositive),
            Form::Zero => quote!(ConstraintForm::Zero),
            Form::Cone(Norm::One) => quote!(ConstraintForm::Cone(Norm::One)),
            Form::Cone(Norm::Two) => quote!(ConstraintForm::Cone(Norm::Two)),
            Form::Cone(Norm::Inf) => quote!(ConstraintForm::Cone(Norm::Inf)),
        };
        let nodes: Vec<TokenStream> = match &c.place {
            super::spec::Place::Nodes(list) => list
                .iter()
                .map(|&(n, i)| {
                    let (n, i) = (usize_lit(n), usize_lit(i));
                    quote!((#n, #i))
                })
                .collect(),
            super::spec::Place::Ctcs(_) => Vec::new(),
        };
        let name = &c.name;
        let count = usize_lit(c.count);
        infos.push(quote! {
            ConstraintInfo { name: #name, class: #class, form: #form, rows: #m, count: #count, at: &[#(#nodes),*] }
        });
    }
    let ncons = usize_lit(infos.len());

    // Tables.
    let opt_table = |v: &[Option<f64>]| {
        let v = v.iter().map(|&x| opt_lit(x));
        quote!([#(#v),*])
    };
    let sl = opt_table(&model.state_lower);
    let su = opt_table(&model.state_upper);
    let cl = opt_table(&model.control_lower);
    let cu = opt_table(&model.control_upper);
    let ini = opt_table(&model.initial);
    let fin = opt_table(&model.final_);
    let grid = |rows: &[Vec<f64>]| {
        let r = rows.iter().map(|row| {
            let v = row.iter().map(|&x| lit(x));
            quote!([#(#v),*])
        });
        quote!([#(#r),*])
    };
    let sg = grid(&model.state_guess);
    let cg = grid(&model.control_guess);
    let nobj = usize_lit(model.objective_final.len());
    let obj = model.objective_final.iter().map(|&(k, w)| {
        let (k, w) = (usize_lit(k), lit(w));
        quote!((#k, #w))
    });
    let obj_time = lit(model.objective_time);
    let nctcs = usize_lit(model.ctcs.len());
    let ctcs = model.ctcs.iter().map(|(_, k)| usize_lit(*k));
    let final_time = match model.time.final_time {
        FinalTime::Fixed(t) => {
            let t = lit(t);
            quote!(FinalTime::Fixed(#t))
        }
        FinalTime::Free {
            lower,
            upper,
            guess,
        } => {
            let (l, u, g) = (lit(lower), lit(upper), lit(guess));
            quote!(FinalTime::Free { lower: #l, upper: #u, guess: #g })
        }
    };
    let (dl, du) = (lit(model.time.dilation.0), lit(model.time.dilation.1));
    let st = &model.settings;
    let hold = match st.discretization {
        Hold::Foh => quote!(Hold::Foh),
        Hold::Zoh => quote!(Hold::Zoh),
    };
    let (substeps, max_it) = (usize_lit(st.substeps), usize_lit(st.max_iterations));
    let w = [
        st.trust_region_weight,
        st.virtual_control_weight,
        st.virtual_buffer_weight,
        st.cost_weight,
        st.tol_trust_region,
        st.tol_virtual_control,
        st.tol_virtual_buffer,
        st.ctcs_tolerance,
        st.trust_region_factor,
        st.max_weight_scaling,
    ]
    .map(lit);
    let [w0, w1, w2, w3, w4, w5, w6, w7, w8, w9] = w;
    let equilibration = st.equilibration;
    let refinement_on = st.refinement;
    let optional = |v: Option<f64>| match v {
        Some(t) => {
            let t = lit(t);
            quote!(Some(#t))
        }
        None => quote!(None),
    };
    let refinement = optional(st.refinement_tolerance);
    let subproblem = optional(st.subproblem_tolerance);
    let endgame_tol = optional(st.endgame_tolerance);
    let endgame_step = lit(st.endgame_step);
    let endgame_refine = st.endgame_refine;
    let name_doc = format!(
        " Model of `{}`: {} states, {} controls, {} nodes.",
        model.name, model.nx, model.nu, model.settings.nodes
    );

    quote! {
        #![doc = #name_doc]
        #![allow(clippy::approx_constant, clippy::excessive_precision, clippy::unreadable_literal)]
        #![allow(clippy::neg_multiply, clippy::identity_op, clippy::too_many_lines)]

        use ::solver_core::Float;

        /// Scalar type of this model.
        pub type Real = #real_ty;
        /// Lowered state dimension (user states, then CTCS and running-cost states).
        pub const NX: usize = #nx;
        /// Control dimension.
        pub const NU: usize = #nu;
        /// Number of nodes.
        pub const NODES: usize = #nodes;
        #(#state_blocks)*
        #(#control_blocks)*

        /// Runtime parameters: change them without regenerating.
        #[derive(Clone, Copy, Debug, PartialEq)]
        pub struct Params { #(#pfields,)* }

        impl Params {
            /// The values written in the problem description.
            pub const DEFAULT: Params = Params { #(#pdefaults,)* };
        }

        impl Default for Params {
            fn default() -> Self {
                Self::DEFAULT
            }
        }

        /// Control interpolation within an interval.
        #[derive(Clone, Copy, Debug, PartialEq, Eq)]
        pub enum Hold {
            /// First-order hold.
            Foh,
            /// Zero-order hold.
            Zoh,
        }

        /// Solver settings written in the problem description.
        #[derive(Clone, Copy, Debug, PartialEq)]
        pub struct Settings {
            /// Control hold.
            pub discretization: Hold,
            /// RK4 substeps per interval.
            pub substeps: usize,
            /// Iteration limit.
            pub max_iterations: usize,
            /// Trust-region weight.
            pub trust_region_weight: Real,
            /// Virtual-control weight.
            pub virtual_control_weight: Real,
            /// Virtual-buffer weight.
            pub virtual_buffer_weight: Real,
            /// Objective weight.
            pub cost_weight: Real,
            /// Convergence tolerance on the trust-region step.
            pub tol_trust_region: Real,
            /// Convergence tolerance on the virtual control.
            pub tol_virtual_control: Real,
            /// Convergence tolerance on the virtual buffers.
            pub tol_virtual_buffer: Real,
            /// Allowed increment of each CTCS state per interval.
            pub ctcs_tolerance: Real,
            /// Growth and shrink factor of the adaptive trust-region weight.
            pub trust_region_factor: Real,
            /// Largest ratio of the adapted to the initial weight.
            pub max_weight_scaling: Real,
            /// Ruiz equilibration of the conic subproblems.
            pub equilibration: bool,
            /// Iterative refinement of the Newton solves in the conic
            /// subproblems (double precision; single precision always
            /// refines).
            pub refinement: bool,
            /// Relative and absolute tolerance of the iterative refinement
            /// of each Newton solve in the conic subproblems (`None`: the
            /// conic solver's default).
            pub refinement_tolerance: Option<Real>,
            /// Gap and feasibility tolerance of the conic subproblems
            /// (`None`: the conic solver's default).
            pub subproblem_tolerance: Option<Real>,
            /// End-game threshold on the trust-region step (zero: no
            /// end-game).
            pub endgame_step: Real,
            /// Gap and feasibility tolerance of the end-game subproblems
            /// (`None`: `subproblem_tolerance`).
            pub endgame_tolerance: Option<Real>,
            /// End-game subproblems linearized with twice the RK4 substeps.
            pub endgame_refine: bool,
        }

        /// Settings of this model.
        pub const SETTINGS: Settings = Settings {
            discretization: #hold, substeps: #substeps, max_iterations: #max_it,
            trust_region_weight: #w0, virtual_control_weight: #w1, virtual_buffer_weight: #w2,
            cost_weight: #w3, tol_trust_region: #w4, tol_virtual_control: #w5, tol_virtual_buffer: #w6,
            ctcs_tolerance: #w7, trust_region_factor: #w8, max_weight_scaling: #w9,
            equilibration: #equilibration, refinement: #refinement_on,
            refinement_tolerance: #refinement,
            subproblem_tolerance: #subproblem,
            endgame_step: #endgame_step, endgame_tolerance: #endgame_tol,
            endgame_refine: #endgame_refine,
        };

        /// Final time.
        #[derive(Clone, Copy, Debug, PartialEq)]
        pub enum FinalTime {
            /// Fixed final time.
            Fixed(Real),
            /// Free final time within bounds.
            Free {
                /// Lower bound.
                lower: Real,
                /// Upper bound.
                upper: Real,
                /// Initial guess.
                guess: Real,
            },
        }

        /// Final time of this model.
        pub const FINAL_TIME: FinalTime = #final_time;
        /// Bounds of the time-dilation factor `s`.
        pub const DILATION_BOUNDS: (Real, Real) = (#dl, #du);

        /// Lower state bounds (`None`: inactive).
        pub const STATE_LOWER: [Option<Real>; NX] = #sl;
        /// Upper state bounds (`None`: inactive).
        pub const STATE_UPPER: [Option<Real>; NX] = #su;
        /// Lower control bounds (`None`: inactive).
        pub const CONTROL_LOWER: [Option<Real>; NU] = #cl;
        /// Upper control bounds (`None`: inactive).
        pub const CONTROL_UPPER: [Option<Real>; NU] = #cu;
        /// Fixed initial state components (`None`: free).
        pub const INITIAL_STATE: [Option<Real>; NX] = #ini;
        /// Fixed final state components (`None`: free).
        pub const FINAL_STATE: [Option<Real>; NX] = #fin;
        /// State guess at every node.
        pub const STATE_GUESS: [[Real; NX]; NODES] = #sg;
        /// Control guess at every node.
        pub const CONTROL_GUESS: [[Real; NU]; NODES] = #cg;
        /// Objective: (state component, weight) at the last node.
        pub const OBJECTIVE_FINAL_STATE: [(usize, Real); #nobj] = [#(#obj),*];
        /// Objective: weight of the final time.
        pub const OBJECTIVE_TIME: Real = #obj_time;
        /// CTCS integral states (each with `y(0) = 0`).
        pub const CTCS_STATES: [usize; #nctcs] = [#(#ctcs),*];

        /// Nonzeros of `df/dx`.
        pub const A_NNZ: usize = #a_nnz;
        /// Nonzeros of `df/du`.
        pub const B_NNZ: usize = #b_nnz;
        #a_rows
        #a_cols
        #b_rows
        #b_cols

        #dyn_fn
        #jac_fn
        #var_fn

        /// How a constraint enters the convex subproblem.
        #[derive(Clone, Copy, Debug, PartialEq, Eq)]
        pub enum ConstraintClass {
            /// Affine or a norm cone of affine maps: kept exactly.
            Convex,
            /// A norm cone of a nonlinear map: only the map is linearized.
            ConvexOverNonlinear,
            /// Linearized with a penalized virtual buffer.
            Nonconvex,
        }

        /// Norm of a cone constraint.
        #[derive(Clone, Copy, Debug, PartialEq, Eq)]
        pub enum Norm {
            /// 1-norm.
            One,
            /// Euclidean norm.
            Two,
            /// Infinity norm.
            Inf,
        }

        /// Meaning of a constraint map `c`.
        #[derive(Clone, Copy, Debug, PartialEq, Eq)]
        pub enum ConstraintForm {
            /// Every row `c_i <= 0`.
            NonPositive,
            /// Every row `c_i == 0`.
            Zero,
            /// `norm(c[1..]) <= c[0]`.
            Cone(Norm),
        }

        /// Description of one nodal constraint.
        #[derive(Clone, Copy, Debug, PartialEq, Eq)]
        pub struct ConstraintInfo {
            /// Name (its functions are `constraint_<name>` and `constraint_<name>_jacobian`).
            pub name: &'static str,
            /// Class.
            pub class: ConstraintClass,
            /// Form.
            pub form: ConstraintForm,
            /// Rows of the map.
            pub rows: usize,
            /// Length of the parameter array it runs over (1 without a loop).
            pub count: usize,
            /// (node, array element) pairs where it holds.
            pub at: &'static [(usize, usize)],
        }

        /// Every nodal constraint.
        pub const CONSTRAINTS: [ConstraintInfo; #ncons] = [#(#infos),*];

        #(#cons_items)*
    }
}

/// The model module as formatted source text.
pub fn model_source(model: &Model, real: Real) -> String {
    let tokens = model_tokens_with(model, real);
    match syn::parse2::<syn::File>(tokens.clone()) {
        Ok(file) => crate::format::unparse(&file),
        Err(e) => format!("// emission produced invalid tokens: {e}\n{tokens}"),
    }
}

/// 64-bit FNV-1a hash (structural hash of the emitted model).
pub fn fnv1a(text: &str) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in text.bytes() {
        h ^= u64::from(b);
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}

/// Files of a standalone generated crate: (relative path, contents).
pub fn crate_files(model: &Model, real: Real, source_name: &str) -> Vec<(String, String)> {
    let model_src = model_source(model, real);
    let hash = fnv1a(&model_src);
    let version = env!("CARGO_PKG_VERSION");
    let name = &model.name;
    let solver = crate::scvx::solver_source(model).ok();
    let solver_mod = solver.as_ref().map(|_| {
        quote!(
            pub mod solver;
        )
    });
    let lib_tokens = {
        let doc1 = format!(
            " Generated by trajgen {version} from `{source_name}`; structural hash {hash:016x}. Do not edit: regenerate with `trajgen generate`."
        );
        let doc2 = format!(
            " Model of the trajectory-optimization problem `{name}`: dilated dynamics, exact sparse Jacobians, constraint maps and the problem tables. See [`model`]."
        );
        quote! {
            #![doc = #doc1]
            #![doc = ""]
            #![doc = #doc2]
            #![no_std]
            #![forbid(unsafe_code)]
            #![deny(missing_docs)]

            pub mod model;
            #solver_mod
        }
    };
    let lib = match syn::parse2::<syn::File>(lib_tokens) {
        Ok(f) => crate::format::unparse(&f),
        Err(e) => format!("// {e}\n"),
    };
    let cargo = format!(
        "# Generated by trajgen {version} from `{source_name}`. Do not edit.\n\
         [package]\n\
         name = \"{name}\"\n\
         version = \"0.1.0\"\n\
         edition = \"2024\"\n\
         license = \"Apache-2.0\"\n\
         publish = false\n\
         description = \"Generated trajectory-optimization model `{name}`\"\n\
         \n\
         [dependencies]\n\
         solver-core = {{ path = \"../../solver-core\", version = \"0.1.0\" }}\n"
    );
    let mut files = vec![
        ("Cargo.toml".into(), cargo),
        ("src/lib.rs".into(), lib),
        ("src/model.rs".into(), model_src),
    ];
    files.extend(solver.map(|s| ("src/solver.rs".into(), s)));
    files
}
