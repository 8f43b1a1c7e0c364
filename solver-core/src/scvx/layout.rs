//! The static layout of the convex subproblem and its assembly.
//!
//! Variables (all scaled, `x = Sx xh + cx`, `u = Su uh + cu`,
//! `s = Ss sh + cs`): node blocks `[xh_k, uh_k]` for `k < N`, the dilation
//! `sh_k` of each interval, the split virtual controls `nu+_k, nu-_k >= 0`
//! of each interval, then the virtual buffers of the nonconvex constraints.
//!
//! [`assemble`] walks every structural entry of `A`, `b`, `G`, `h` in one
//! fixed order and hands it to a [`Sink`]. The generator runs the same walk
//! with zero values to build the sparsity and the map from walk position to
//! stored entry; the runtime runs it with the linearization and adds each
//! value into its slot. Duplicated positions are summed.

use crate::Float;

/// How a constraint enters the subproblem.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Class {
    /// Affine or a cone of affine maps: imposed exactly.
    Convex,
    /// A cone of a nonlinear map: the map is linearized, the cone kept.
    ConvexOverNonlinear,
    /// Linearized, relaxed by a penalized nonnegative buffer.
    Nonconvex,
}

/// Meaning of a constraint map `c`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Form {
    /// Every row `c_i <= 0`.
    NonPositive,
    /// Every row `c_i == 0`.
    Zero,
    /// `||c[1..]||_inf <= c[0]`, imposed as `2 (rows - 1)` linear rows.
    ConeInf,
    /// `||c[1..]||_2 <= c[0]`, a second-order cone of `rows` rows.
    ConeTwo,
}

/// Structure of one nodal constraint.
#[derive(Clone, Copy, Debug)]
pub struct ConstraintLayout<'a> {
    /// Class.
    pub class: Class,
    /// Form.
    pub form: Form,
    /// Rows of the map.
    pub rows: usize,
    /// Row of each entry of the state Jacobian.
    pub jx_rows: &'a [usize],
    /// Column of each entry of the state Jacobian.
    pub jx_cols: &'a [usize],
    /// Row of each entry of the control Jacobian.
    pub ju_rows: &'a [usize],
    /// Column of each entry of the control Jacobian.
    pub ju_cols: &'a [usize],
    /// `(node, array element)` pairs where it holds.
    pub at: &'a [(usize, usize)],
}

impl ConstraintLayout<'_> {
    /// Virtual buffers per instance.
    pub const fn buffers(&self) -> usize {
        match (self.class, self.form) {
            (Class::Nonconvex, Form::NonPositive) => self.rows,
            (Class::Nonconvex, Form::Zero) => 2 * self.rows,
            (Class::Nonconvex, Form::ConeInf) => 2 * self.rows.saturating_sub(1),
            _ => 0,
        }
    }
}

/// The final-time description.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum TimeLayout<F> {
    /// Fixed final time (the dilation is fixed through its bounds).
    Fixed(F),
    /// Free final time with a lower bound (imposed when positive) and an
    /// optional upper bound.
    Free {
        /// Lower bound.
        lower: F,
        /// Upper bound.
        upper: Option<F>,
    },
}

/// Everything structural about one problem: sizes, sparsity tables and the
/// bounds (their activity is structural; equal bounds become equalities).
#[derive(Clone, Copy, Debug)]
pub struct Layout<'a, F> {
    /// State dimension.
    pub nx: usize,
    /// Control dimension.
    pub nu: usize,
    /// Nodes.
    pub nodes: usize,
    /// Row of each entry of `df/dx`.
    pub a_rows: &'a [usize],
    /// Column of each entry of `df/dx`.
    pub a_cols: &'a [usize],
    /// Row of each entry of `df/du`.
    pub b_rows: &'a [usize],
    /// Column of each entry of `df/du`.
    pub b_cols: &'a [usize],
    /// Structural pattern of the transition matrix `Phi` (row, column).
    pub phi_pattern: &'a [(usize, usize)],
    /// Structural pattern of `Bm` and `Bp` (row, column).
    pub gamma_pattern: &'a [(usize, usize)],
    /// Lower state bounds.
    pub state_lower: &'a [Option<F>],
    /// Upper state bounds.
    pub state_upper: &'a [Option<F>],
    /// Lower control bounds.
    pub control_lower: &'a [Option<F>],
    /// Upper control bounds.
    pub control_upper: &'a [Option<F>],
    /// Fixed initial state components (the value is the default).
    pub initial: &'a [Option<F>],
    /// Fixed final state components (the value is the default).
    pub final_: &'a [Option<F>],
    /// Dilation bounds.
    pub dilation: (F, F),
    /// Final time.
    pub time: TimeLayout<F>,
    /// CTCS integral states.
    pub ctcs: &'a [usize],
    /// Objective: (state component, weight) at the last node.
    pub objective_final: &'a [(usize, F)],
    /// Objective: weight of the final time.
    pub objective_time: F,
    /// Nodal constraints.
    pub constraints: &'a [ConstraintLayout<'a>],
}

/// Row and column counts of the subproblem.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct SubproblemDims {
    /// Variables.
    pub n: usize,
    /// Equality rows.
    pub p: usize,
    /// Conic rows.
    pub m: usize,
    /// Orthant rows.
    pub l: usize,
    /// Second-order cones.
    pub num_soc: usize,
    /// Virtual buffers.
    pub buffers: usize,
    /// Stored constraint values over all instances.
    pub c_len: usize,
    /// Stored state-Jacobian values over all instances.
    pub jx_len: usize,
    /// Stored control-Jacobian values over all instances.
    pub ju_len: usize,
}

fn bounded_equal<F: Float>(lo: Option<F>, hi: Option<F>) -> Option<bool> {
    match (lo, hi) {
        (Some(a), Some(b)) => Some(a == b),
        _ => None,
    }
}

impl<F: Float> Layout<'_, F> {
    /// Variables per node block.
    pub const fn block(&self) -> usize {
        self.nx + self.nu
    }
    /// Column of state `i` at node `k`.
    pub const fn xcol(&self, k: usize, i: usize) -> usize {
        k * self.block() + i
    }
    /// Column of control `j` at node `k`.
    pub const fn ucol(&self, k: usize, j: usize) -> usize {
        k * self.block() + self.nx + j
    }
    /// Column of the dilation of interval `k`.
    pub const fn scol(&self, k: usize) -> usize {
        self.nodes * self.block() + k
    }
    /// Column of `nu+` (`neg = false`) or `nu-` of state `i` in interval `k`.
    pub const fn vcol(&self, k: usize, i: usize, neg: bool) -> usize {
        let n1 = self.nodes.saturating_sub(1);
        let base = self.nodes * self.block() + n1;
        base + if neg { n1 * self.nx } else { 0 } + k * self.nx + i
    }
    /// First buffer column.
    pub const fn buffer_base(&self) -> usize {
        let n1 = self.nodes.saturating_sub(1);
        self.nodes * self.block() + n1 + 2 * n1 * self.nx
    }
    /// Intervals.
    pub const fn intervals(&self) -> usize {
        self.nodes.saturating_sub(1)
    }

    /// Structural consistency: lengths, ranges, supported forms.
    pub fn valid(&self) -> bool {
        let (nx, nu) = (self.nx, self.nu);
        let tabs = self.a_rows.len() == self.a_cols.len()
            && self.b_rows.len() == self.b_cols.len()
            && self.a_rows.iter().chain(self.a_cols).all(|&r| r < nx)
            && self.b_rows.iter().all(|&r| r < nx)
            && self.b_cols.iter().all(|&c| c < nu)
            && self.phi_pattern.iter().all(|&(r, c)| r < nx && c < nx)
            && self.gamma_pattern.iter().all(|&(r, c)| r < nx && c < nu);
        let lens = self.state_lower.len() == nx
            && self.state_upper.len() == nx
            && self.control_lower.len() == nu
            && self.control_upper.len() == nu
            && self.initial.len() == nx
            && self.final_.len() == nx
            && self.ctcs.iter().all(|&i| i < nx)
            && self.objective_final.iter().all(|&(i, _)| i < nx);
        let cons = self.constraints.iter().all(|c| {
            c.jx_rows.len() == c.jx_cols.len()
                && c.ju_rows.len() == c.ju_cols.len()
                && c.jx_rows.iter().chain(c.ju_rows).all(|&r| r < c.rows)
                && c.jx_cols.iter().all(|&j| j < nx)
                && c.ju_cols.iter().all(|&j| j < nu)
                && c.at.iter().all(|&(k, _)| k < self.nodes)
                && c.rows > 0
                && !(c.form == Form::ConeTwo && c.class == Class::Nonconvex)
        });
        tabs && lens && cons && self.nodes >= 2 && nx > 0
    }

    /// Counts rows, columns and stored constraint data.
    pub fn dims(&self) -> SubproblemDims {
        if !self.valid() {
            return SubproblemDims {
                n: 0,
                p: 0,
                m: 0,
                l: 0,
                num_soc: 0,
                buffers: 0,
                c_len: 0,
                jx_len: 0,
                ju_len: 0,
            };
        }
        let mut count = Counter::default();
        let zero = ZeroValues;
        assemble(self, &zero, &mut count);
        let mut buffers = 0;
        let (mut c_len, mut jx_len, mut ju_len, mut num_soc) = (0, 0, 0, 0);
        for c in self.constraints {
            let k = c.at.len();
            buffers += c.buffers() * k;
            c_len += c.rows * k;
            jx_len += c.jx_rows.len() * k;
            ju_len += c.ju_rows.len() * k;
            if c.form == Form::ConeTwo {
                num_soc += k;
            }
        }
        SubproblemDims {
            n: self.buffer_base() + buffers,
            p: count.p,
            m: count.m,
            l: count.l,
            num_soc,
            buffers,
            c_len,
            jx_len,
            ju_len,
        }
    }
}

/// Receives the walk of [`assemble`].
pub trait Sink<F> {
    /// Entry of `A` at `(row, col)`.
    fn a(&mut self, row: usize, col: usize, value: F);
    /// Entry of `b`.
    fn b(&mut self, row: usize, value: F);
    /// Entry of `G` at `(row, col)`.
    fn g(&mut self, row: usize, col: usize, value: F);
    /// Entry of `h`.
    fn h(&mut self, row: usize, value: F);
    /// Start of a second-order cone of `size` rows (all orthant rows come
    /// first).
    fn cone(&mut self, size: usize) {
        let _ = size;
    }
}

/// The numbers the walk reads: linearization, reference, scaling and
/// runtime values.
pub trait Values<F> {
    /// `Phi[i][j]` of interval `k`.
    fn phi(&self, k: usize, i: usize, j: usize) -> F;
    /// `Bm[i][j]` of interval `k`.
    fn bm(&self, k: usize, i: usize, j: usize) -> F;
    /// `Bp[i][j]` of interval `k`.
    fn bp(&self, k: usize, i: usize, j: usize) -> F;
    /// Dilation column `S[i]` of interval `k`.
    fn sd(&self, k: usize, i: usize) -> F;
    /// Propagated state `x(t_{k+1})` from node `k`.
    fn xprop(&self, k: usize, i: usize) -> F;
    /// Reference state.
    fn xbar(&self, k: usize, i: usize) -> F;
    /// Reference control.
    fn ubar(&self, k: usize, j: usize) -> F;
    /// Reference dilation.
    fn sbar(&self, k: usize) -> F;
    /// State scale and center.
    fn xscale(&self, i: usize) -> (F, F);
    /// Control scale and center.
    fn uscale(&self, j: usize) -> (F, F);
    /// Dilation scale and center.
    fn sscale(&self) -> (F, F);
    /// Value of the fixed initial state component `i`.
    fn initial(&self, i: usize) -> F;
    /// Value of the fixed final state component `i`.
    fn final_(&self, i: usize) -> F;
    /// Allowed increment of each CTCS state per interval.
    fn ctcs_eps(&self) -> F;
    /// Constraint values of instance data at offset `off` (row `r`).
    fn c(&self, off: usize) -> F;
    /// State-Jacobian value at offset `off`.
    fn jx(&self, off: usize) -> F;
    /// Control-Jacobian value at offset `off`.
    fn ju(&self, off: usize) -> F;
}

/// Values that are all zero (scales one): the generator's structural walk.
#[derive(Clone, Copy, Debug, Default)]
pub struct ZeroValues;

impl<F: Float> Values<F> for ZeroValues {
    fn phi(&self, _: usize, _: usize, _: usize) -> F {
        F::ZERO
    }
    fn bm(&self, _: usize, _: usize, _: usize) -> F {
        F::ZERO
    }
    fn bp(&self, _: usize, _: usize, _: usize) -> F {
        F::ZERO
    }
    fn sd(&self, _: usize, _: usize) -> F {
        F::ZERO
    }
    fn xprop(&self, _: usize, _: usize) -> F {
        F::ZERO
    }
    fn xbar(&self, _: usize, _: usize) -> F {
        F::ZERO
    }
    fn ubar(&self, _: usize, _: usize) -> F {
        F::ZERO
    }
    fn sbar(&self, _: usize) -> F {
        F::ZERO
    }
    fn xscale(&self, _: usize) -> (F, F) {
        (F::ONE, F::ZERO)
    }
    fn uscale(&self, _: usize) -> (F, F) {
        (F::ONE, F::ZERO)
    }
    fn sscale(&self) -> (F, F) {
        (F::ONE, F::ZERO)
    }
    fn initial(&self, _: usize) -> F {
        F::ZERO
    }
    fn final_(&self, _: usize) -> F {
        F::ZERO
    }
    fn ctcs_eps(&self) -> F {
        F::ZERO
    }
    fn c(&self, _: usize) -> F {
        F::ZERO
    }
    fn jx(&self, _: usize) -> F {
        F::ZERO
    }
    fn ju(&self, _: usize) -> F {
        F::ZERO
    }
}

#[derive(Default)]
struct Counter {
    p: usize,
    m: usize,
    l: usize,
    in_cones: bool,
}

impl<F> Sink<F> for Counter {
    fn a(&mut self, _: usize, _: usize, _: F) {}
    fn b(&mut self, row: usize, _: F) {
        self.p = self.p.max(row + 1);
    }
    fn g(&mut self, _: usize, _: usize, _: F) {}
    fn h(&mut self, row: usize, _: F) {
        self.m = self.m.max(row + 1);
        if !self.in_cones {
            self.l = self.m;
        }
    }
    fn cone(&mut self, _: usize) {
        self.in_cones = true;
    }
}

/// Row counters of the walk.
struct Rows {
    p: usize,
    m: usize,
}

/// Offsets of one constraint instance in the stored constraint data.
#[derive(Clone, Copy)]
struct Inst {
    c: usize,
    jx: usize,
    ju: usize,
    buf: usize,
}

/// Walks every entry of the subproblem's `A`, `b`, `G`, `h` in the fixed
/// order; every entry is emitted whatever its value, so the walk is
/// structural. `h`/`b` are emitted once per row, after the row's matrix
/// entries. An invalid layout ([`Layout::valid`]) emits nothing.
pub fn assemble<F: Float, V: Values<F>, S: Sink<F>>(lay: &Layout<'_, F>, v: &V, out: &mut S) {
    if !lay.valid() {
        return;
    }
    let (nx, nu, nn) = (lay.nx, lay.nu, lay.nodes);
    let mut r = Rows { p: 0, m: 0 };
    let (ss, cs) = v.sscale();

    // ---- equalities ----
    // dynamics: xh_{k+1} - Phi^ xh_k - Bm^ uh_k - Bp^ uh_{k+1} - S^ sh_k - nu+ + nu- = rhs
    for k in 0..lay.intervals() {
        for i in 0..nx {
            let (sxi, cxi) = v.xscale(i);
            let inv = F::ONE / sxi;
            out.a(r.p, lay.xcol(k + 1, i), F::ONE);
            // rhs = (xprop - Phi(xbar - cx) - Bm(ubar - cu) - Bp(...) - S(sbar - cs) - cx) / sx
            let mut rhs = v.xprop(k, i) - cxi;
            for &(pi, pj) in lay.phi_pattern.iter().filter(|e| e.0 == i) {
                let (sxj, cxj) = v.xscale(pj);
                let phi = v.phi(k, pi, pj);
                out.a(r.p, lay.xcol(k, pj), -phi * sxj * inv);
                rhs -= phi * (v.xbar(k, pj) - cxj);
            }
            for &(gi, gj) in lay.gamma_pattern.iter().filter(|e| e.0 == i) {
                let (suj, cuj) = v.uscale(gj);
                let bm = v.bm(k, gi, gj);
                let bp = v.bp(k, gi, gj);
                out.a(r.p, lay.ucol(k, gj), -bm * suj * inv);
                out.a(r.p, lay.ucol(k + 1, gj), -bp * suj * inv);
                rhs -= bm * (v.ubar(k, gj) - cuj) + bp * (v.ubar(k + 1, gj) - cuj);
            }
            let sd = v.sd(k, i);
            out.a(r.p, lay.scol(k), -sd * ss * inv);
            rhs -= sd * (v.sbar(k) - cs);
            out.a(r.p, lay.vcol(k, i, false), -F::ONE);
            out.a(r.p, lay.vcol(k, i, true), F::ONE);
            out.b(r.p, rhs * inv);
            r.p += 1;
        }
    }
    // boundary conditions
    for (node, fixed) in [(0, lay.initial), (nn - 1, lay.final_)] {
        for (i, f) in fixed.iter().enumerate() {
            if f.is_some() {
                let (sx, cx) = v.xscale(i);
                let val = if node == 0 { v.initial(i) } else { v.final_(i) };
                out.a(r.p, lay.xcol(node, i), F::ONE);
                out.b(r.p, (val - cx) / sx);
                r.p += 1;
            }
        }
    }
    // equal bounds
    for k in 0..nn {
        for i in 0..nx {
            if bounded_equal(lay.state_lower[i], lay.state_upper[i]) == Some(true) {
                let (sx, cx) = v.xscale(i);
                let val = lay.state_lower[i].unwrap_or(F::ZERO);
                out.a(r.p, lay.xcol(k, i), F::ONE);
                out.b(r.p, (val - cx) / sx);
                r.p += 1;
            }
        }
        for j in 0..nu {
            if bounded_equal(lay.control_lower[j], lay.control_upper[j]) == Some(true) {
                let (su, cu) = v.uscale(j);
                let val = lay.control_lower[j].unwrap_or(F::ZERO);
                out.a(r.p, lay.ucol(k, j), F::ONE);
                out.b(r.p, (val - cu) / su);
                r.p += 1;
            }
        }
    }
    let (slo, shi) = lay.dilation;
    let s_equal = slo == shi;
    if s_equal {
        for k in 0..lay.intervals() {
            out.a(r.p, lay.scol(k), F::ONE);
            out.b(r.p, (slo - cs) / ss);
            r.p += 1;
        }
    }
    // equality constraints
    walk_constraints(lay, v, out, &mut r, Pass::Equality);

    // ---- orthant rows ----
    for k in 0..nn {
        for i in 0..nx {
            let (lo, hi) = (lay.state_lower[i], lay.state_upper[i]);
            let fixed =
                (k == 0 && lay.initial[i].is_some()) || (k == nn - 1 && lay.final_[i].is_some());
            if fixed || bounded_equal(lo, hi) == Some(true) {
                continue;
            }
            let (sx, cx) = v.xscale(i);
            if let Some(lo) = lo {
                out.g(r.m, lay.xcol(k, i), -F::ONE);
                out.h(r.m, -(lo - cx) / sx);
                r.m += 1;
            }
            if let Some(hi) = hi {
                out.g(r.m, lay.xcol(k, i), F::ONE);
                out.h(r.m, (hi - cx) / sx);
                r.m += 1;
            }
        }
        for j in 0..nu {
            let (lo, hi) = (lay.control_lower[j], lay.control_upper[j]);
            if bounded_equal(lo, hi) == Some(true) {
                continue;
            }
            let (su, cu) = v.uscale(j);
            if let Some(lo) = lo {
                out.g(r.m, lay.ucol(k, j), -F::ONE);
                out.h(r.m, -(lo - cu) / su);
                r.m += 1;
            }
            if let Some(hi) = hi {
                out.g(r.m, lay.ucol(k, j), F::ONE);
                out.h(r.m, (hi - cu) / su);
                r.m += 1;
            }
        }
    }
    if !s_equal {
        for k in 0..lay.intervals() {
            out.g(r.m, lay.scol(k), -F::ONE);
            out.h(r.m, -(slo - cs) / ss);
            r.m += 1;
            out.g(r.m, lay.scol(k), F::ONE);
            out.h(r.m, (shi - cs) / ss);
            r.m += 1;
        }
    }
    // final time: tf = dtau * sum_k s_k
    if let TimeLayout::Free { lower, upper } = lay.time {
        let dtau = F::ONE / F::from_usize(lay.intervals());
        let n1 = F::from_usize(lay.intervals());
        if let Some(up) = upper {
            for k in 0..lay.intervals() {
                out.g(r.m, lay.scol(k), dtau * ss);
            }
            out.h(r.m, up - dtau * n1 * cs);
            r.m += 1;
        }
        if lower > F::ZERO {
            for k in 0..lay.intervals() {
                out.g(r.m, lay.scol(k), -dtau * ss);
            }
            out.h(r.m, -(lower - dtau * n1 * cs));
            r.m += 1;
        }
    }
    // CTCS increments: y_{k+1} - y_k <= eps
    for &i in lay.ctcs {
        let (sx, _) = v.xscale(i);
        for k in 0..lay.intervals() {
            out.g(r.m, lay.xcol(k + 1, i), sx);
            out.g(r.m, lay.xcol(k, i), -sx);
            out.h(r.m, v.ctcs_eps());
            r.m += 1;
        }
    }
    // virtual controls and buffers are nonnegative
    for k in 0..lay.intervals() {
        for neg in [false, true] {
            for i in 0..nx {
                out.g(r.m, lay.vcol(k, i, neg), -F::ONE);
                out.h(r.m, F::ZERO);
                r.m += 1;
            }
        }
    }
    let nbuf: usize = lay
        .constraints
        .iter()
        .map(|c| c.buffers() * c.at.len())
        .sum();
    for b in 0..nbuf {
        out.g(r.m, lay.buffer_base() + b, -F::ONE);
        out.h(r.m, F::ZERO);
        r.m += 1;
    }
    walk_constraints(lay, v, out, &mut r, Pass::Orthant);
    // ---- second-order cones ----
    walk_constraints(lay, v, out, &mut r, Pass::Cones);
}

#[derive(Clone, Copy, PartialEq, Eq)]
enum Pass {
    Equality,
    Orthant,
    Cones,
}

/// Emits `sign * (linearized row `row` of the instance)` as matrix entries
/// and returns the constant part `sign * (c - J zbar)` in physical units
/// with the scaled columns.
#[allow(clippy::too_many_arguments)]
fn lin_row<F: Float, V: Values<F>>(
    lay: &Layout<'_, F>,
    c: &ConstraintLayout<'_>,
    v: &V,
    node: usize,
    inst: Inst,
    row: usize,
    sign: F,
    emit: &mut dyn FnMut(usize, F),
) -> F {
    let mut konst = v.c(inst.c + row);
    for (t, (&r, &j)) in c.jx_rows.iter().zip(c.jx_cols).enumerate() {
        if r == row {
            let (sx, _) = v.xscale(j);
            let d = v.jx(inst.jx + t);
            emit(lay.xcol(node, j), sign * d * sx);
            let (sxj, cxj) = v.xscale(j);
            let xh_bar = (v.xbar(node, j) - cxj) / sxj;
            konst -= d * sx * xh_bar;
        }
    }
    for (t, (&r, &j)) in c.ju_rows.iter().zip(c.ju_cols).enumerate() {
        if r == row {
            let (su, cu) = v.uscale(j);
            let d = v.ju(inst.ju + t);
            emit(lay.ucol(node, j), sign * d * su);
            let uh_bar = (v.ubar(node, j) - cu) / su;
            konst -= d * su * uh_bar;
        }
    }
    sign * konst
}

fn walk_constraints<F: Float, V: Values<F>, S: Sink<F>>(
    lay: &Layout<'_, F>,
    v: &V,
    out: &mut S,
    r: &mut Rows,
    pass: Pass,
) {
    let mut inst = Inst {
        c: 0,
        jx: 0,
        ju: 0,
        buf: lay.buffer_base(),
    };
    for c in lay.constraints {
        for &(node, _) in c.at {
            let nonconvex = c.class == Class::Nonconvex;
            match (c.form, pass) {
                (Form::Zero, Pass::Equality) => {
                    // c_lin - b+ + b- = 0
                    for row in 0..c.rows {
                        let p = r.p;
                        let k = lin_row(lay, c, v, node, inst, row, F::ONE, &mut |col, val| {
                            out.a(p, col, val)
                        });
                        if nonconvex {
                            out.a(p, inst.buf + 2 * row, -F::ONE);
                            out.a(p, inst.buf + 2 * row + 1, F::ONE);
                        }
                        out.b(p, -k);
                        r.p += 1;
                    }
                }
                (Form::NonPositive, Pass::Orthant) => {
                    // c_lin - b <= 0
                    for row in 0..c.rows {
                        let m = r.m;
                        let k = lin_row(lay, c, v, node, inst, row, F::ONE, &mut |col, val| {
                            out.g(m, col, val)
                        });
                        if nonconvex {
                            out.g(m, inst.buf + row, -F::ONE);
                        }
                        out.h(m, -k);
                        r.m += 1;
                    }
                }
                (Form::ConeInf, Pass::Orthant) => {
                    // +-c_j - c_0 - b <= 0
                    for row in 1..c.rows {
                        for (t, sign) in [F::ONE, -F::ONE].into_iter().enumerate() {
                            let m = r.m;
                            let mut k =
                                lin_row(lay, c, v, node, inst, row, sign, &mut |col, val| {
                                    out.g(m, col, val)
                                });
                            k += lin_row(lay, c, v, node, inst, 0, -F::ONE, &mut |col, val| {
                                out.g(m, col, val)
                            });
                            if nonconvex {
                                out.g(m, inst.buf + 2 * (row - 1) + t, -F::ONE);
                            }
                            out.h(m, -k);
                            r.m += 1;
                        }
                    }
                }
                (Form::ConeTwo, Pass::Cones) => {
                    // s = h - G z = c_lin in the cone: G = -J, h = konst
                    out.cone(c.rows);
                    for row in 0..c.rows {
                        let m = r.m;
                        let k = lin_row(lay, c, v, node, inst, row, -F::ONE, &mut |col, val| {
                            out.g(m, col, val)
                        });
                        out.h(m, -k);
                        r.m += 1;
                    }
                }
                _ => {}
            }
            inst.c += c.rows;
            inst.jx += c.jx_rows.len();
            inst.ju += c.ju_rows.len();
            inst.buf += c.buffers();
        }
    }
}
