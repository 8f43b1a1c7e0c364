//! The SCvx loop over caller-owned storage.

use super::layout::{Class, Form, Layout, Sink, SubproblemDims, TimeLayout, Values, assemble};
use super::{IterationRecord, Model, Observer, Phase, Settings, Status, Summary};
use crate::Float;
use crate::conic::{self, ConicDims, CscRef, KktPattern, NoObserver, Problem, SolutionMut};
use crate::discretize::{self, Structure};

/// The generated static structure of the subproblem: its sizes, the KKT
/// pattern and the compressed columns of `P`, `A`, `G` with the slot of
/// every entry of the [`assemble`] walk.
#[derive(Clone, Copy, Debug)]
pub struct SubproblemPattern<'a> {
    /// Sizes of the walk.
    pub dims: SubproblemDims,
    /// KKT pattern of the conic solver.
    pub kkt: KktPattern<'a>,
    /// Column pointers of `P` (diagonal, trust-region columns).
    pub p_colptr: &'a [usize],
    /// Row indices of `P`.
    pub p_rowval: &'a [usize],
    /// Column pointers of `A`.
    pub a_colptr: &'a [usize],
    /// Row indices of `A`.
    pub a_rowval: &'a [usize],
    /// Stored position of each `A` entry of the walk.
    pub a_slot: &'a [usize],
    /// Column pointers of `G`.
    pub g_colptr: &'a [usize],
    /// Row indices of `G`.
    pub g_rowval: &'a [usize],
    /// Stored position of each `G` entry of the walk.
    pub g_slot: &'a [usize],
}

/// Sizes of the SCvx workspace.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Workspace {
    /// State dimension.
    pub nx: usize,
    /// Control dimension.
    pub nu: usize,
    /// Nodes.
    pub nodes: usize,
    /// Nonzeros of `df/dx`.
    pub a_nnz: usize,
    /// Nonzeros of `df/du`.
    pub b_nnz: usize,
    /// Subproblem sizes.
    pub sub: SubproblemDims,
    /// Conic sizes.
    pub conic: ConicDims,
}

impl Workspace {
    const fn disc(&self) -> Structure<'static> {
        // only the sizes are used here
        Structure {
            nx: self.nx,
            nu: self.nu,
            a_rows: &[],
            a_cols: &[],
            b_rows: &[],
            b_cols: &[],
        }
    }

    const fn scratch_len(&self) -> usize {
        self.disc().scratch_len() + self.a_nnz + self.b_nnz
    }

    /// Floats of the workspace slice that [`solve`] needs.
    pub const fn len(&self) -> usize {
        let n1 = self.nodes.saturating_sub(1);
        let (nx, nu, nn) = (self.nx, self.nu, self.nodes);
        let c = &self.conic;
        n1 * self.disc().result_len()
            + self.scratch_len()
            + self.sub.c_len
            + self.sub.jx_len
            + self.sub.ju_len
            + 2 * nx
            + 2 * nu
            + nn * nx
            + nn * nu
            + n1
            + c.nnz_p
            + c.n
            + c.nnz_a
            + c.p
            + c.nnz_g
            + c.m
            + c.n
            + c.p
            + 2 * c.m
            + c.workspace_len()
    }

    /// True when the workspace has no floats.
    pub const fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

/// The trajectory and runtime values that [`solve`] reads and writes.
#[derive(Debug)]
pub struct Buffers<'a, F> {
    /// States, node-major (`nodes * nx`): the reference on entry, the
    /// solution on exit.
    pub x: &'a mut [F],
    /// Controls, node-major (`nodes * nu`).
    pub u: &'a mut [F],
    /// Dilation of each interval (`nodes - 1`).
    pub s: &'a mut [F],
    /// Values of the fixed initial state components (`nx`; free ones unread).
    pub initial: &'a [F],
    /// Values of the fixed final state components (`nx`).
    pub final_: &'a [F],
    /// Workspace, at least [`Workspace::len`] floats.
    pub work: &'a mut [F],
}

struct Parts<'a, F> {
    disc: &'a mut [F],
    scratch: &'a mut [F],
    cval: &'a mut [F],
    cjx: &'a mut [F],
    cju: &'a mut [F],
    sx: &'a mut [F],
    cx: &'a mut [F],
    su: &'a mut [F],
    cu: &'a mut [F],
    xbest: &'a mut [F],
    ubest: &'a mut [F],
    sbest: &'a mut [F],
    pv: &'a mut [F],
    q: &'a mut [F],
    av: &'a mut [F],
    b: &'a mut [F],
    gv: &'a mut [F],
    h: &'a mut [F],
    ox: &'a mut [F],
    oy: &'a mut [F],
    oz: &'a mut [F],
    os: &'a mut [F],
    conic: &'a mut [F],
}

fn take<'a, F>(rest: &mut &'a mut [F], n: usize) -> Option<&'a mut [F]> {
    if rest.len() < n {
        return None;
    }
    let r = core::mem::take(rest);
    let (a, b) = r.split_at_mut(n);
    *rest = b;
    Some(a)
}

fn split<'a, F>(w: &Workspace, work: &'a mut [F]) -> Option<Parts<'a, F>> {
    let n1 = w.nodes.saturating_sub(1);
    let c = &w.conic;
    let mut r = work;
    Some(Parts {
        disc: take(&mut r, n1 * w.disc().result_len())?,
        scratch: take(&mut r, w.scratch_len())?,
        cval: take(&mut r, w.sub.c_len)?,
        cjx: take(&mut r, w.sub.jx_len)?,
        cju: take(&mut r, w.sub.ju_len)?,
        sx: take(&mut r, w.nx)?,
        cx: take(&mut r, w.nx)?,
        su: take(&mut r, w.nu)?,
        cu: take(&mut r, w.nu)?,
        xbest: take(&mut r, w.nodes * w.nx)?,
        ubest: take(&mut r, w.nodes * w.nu)?,
        sbest: take(&mut r, n1)?,
        pv: take(&mut r, c.nnz_p)?,
        q: take(&mut r, c.n)?,
        av: take(&mut r, c.nnz_a)?,
        b: take(&mut r, c.p)?,
        gv: take(&mut r, c.nnz_g)?,
        h: take(&mut r, c.m)?,
        ox: take(&mut r, c.n)?,
        oy: take(&mut r, c.p)?,
        oz: take(&mut r, c.m)?,
        os: take(&mut r, c.m)?,
        conic: take(&mut r, c.workspace_len())?,
    })
}

/// Runtime adapter of the walk: adds each value into its stored slot.
struct Fill<'a, F> {
    av: &'a mut [F],
    a_slot: &'a [usize],
    a_seq: usize,
    b: &'a mut [F],
    gv: &'a mut [F],
    g_slot: &'a [usize],
    g_seq: usize,
    h: &'a mut [F],
    ok: bool,
}

impl<F: Float> Sink<F> for Fill<'_, F> {
    fn a(&mut self, _row: usize, _col: usize, value: F) {
        match self
            .a_slot
            .get(self.a_seq)
            .and_then(|&s| self.av.get_mut(s))
        {
            Some(e) => *e += value,
            None => self.ok = false,
        }
        self.a_seq += 1;
    }
    fn b(&mut self, row: usize, value: F) {
        match self.b.get_mut(row) {
            Some(e) => *e = value,
            None => self.ok = false,
        }
    }
    fn g(&mut self, _row: usize, _col: usize, value: F) {
        match self
            .g_slot
            .get(self.g_seq)
            .and_then(|&s| self.gv.get_mut(s))
        {
            Some(e) => *e += value,
            None => self.ok = false,
        }
        self.g_seq += 1;
    }
    fn h(&mut self, row: usize, value: F) {
        match self.h.get_mut(row) {
            Some(e) => *e = value,
            None => self.ok = false,
        }
    }
}

/// The linearization as read by the walk.
struct Lin<'a, F> {
    nx: usize,
    nu: usize,
    w: usize,
    rl: usize,
    disc: &'a [F],
    x: &'a [F],
    u: &'a [F],
    s: &'a [F],
    sx: &'a [F],
    cx: &'a [F],
    su: &'a [F],
    cu: &'a [F],
    sc: (F, F),
    initial: &'a [F],
    final_: &'a [F],
    eps: F,
    cval: &'a [F],
    cjx: &'a [F],
    cju: &'a [F],
}

fn at<F: Float>(v: &[F], i: usize) -> F {
    v.get(i).copied().unwrap_or(F::ZERO)
}

/// Writes `v[i]` when it exists (indices come from the validated layout).
fn set<F>(v: &mut [F], i: usize, value: F) {
    if let Some(e) = v.get_mut(i) {
        *e = value;
    }
}

/// Copies the common prefix of two equally long slices.
fn copy<F: Copy>(dst: &mut [F], src: &[F]) {
    dst.iter_mut().zip(src).for_each(|(d, &e)| *d = e);
}

impl<F: Float> Lin<'_, F> {
    fn d(&self, k: usize, i: usize, col: usize) -> F {
        at(self.disc, k * self.rl + i * self.w + col)
    }
}

impl<F: Float> Values<F> for Lin<'_, F> {
    fn phi(&self, k: usize, i: usize, j: usize) -> F {
        self.d(k, i, 1 + j)
    }
    fn bm(&self, k: usize, i: usize, j: usize) -> F {
        self.d(k, i, 1 + self.nx + j)
    }
    fn bp(&self, k: usize, i: usize, j: usize) -> F {
        self.d(k, i, 1 + self.nx + self.nu + j)
    }
    fn sd(&self, k: usize, i: usize) -> F {
        self.d(k, i, self.w - 1)
    }
    fn xprop(&self, k: usize, i: usize) -> F {
        self.d(k, i, 0)
    }
    fn xbar(&self, k: usize, i: usize) -> F {
        at(self.x, k * self.nx + i)
    }
    fn ubar(&self, k: usize, j: usize) -> F {
        at(self.u, k * self.nu + j)
    }
    fn sbar(&self, k: usize) -> F {
        at(self.s, k)
    }
    fn xscale(&self, i: usize) -> (F, F) {
        (self.sx.get(i).copied().unwrap_or(F::ONE), at(self.cx, i))
    }
    fn uscale(&self, j: usize) -> (F, F) {
        (self.su.get(j).copied().unwrap_or(F::ONE), at(self.cu, j))
    }
    fn sscale(&self) -> (F, F) {
        self.sc
    }
    fn initial(&self, i: usize) -> F {
        at(self.initial, i)
    }
    fn final_(&self, i: usize) -> F {
        at(self.final_, i)
    }
    fn ctcs_eps(&self) -> F {
        self.eps
    }
    fn c(&self, off: usize) -> F {
        at(self.cval, off)
    }
    fn jx(&self, off: usize) -> F {
        at(self.cjx, off)
    }
    fn ju(&self, off: usize) -> F {
        at(self.cju, off)
    }
}

/// Scale and center from a pair of bounds.
fn scale_of<F: Float>(lo: Option<F>, hi: Option<F>) -> (F, F) {
    match (lo, hi) {
        (Some(a), Some(b)) => {
            let half = F::from_f64(0.5);
            (((b - a) * half).max(F::ONE), (a + b) * half)
        }
        _ => (F::ONE, F::ZERO),
    }
}

fn all_finite<F: Float>(v: &[F]) -> bool {
    v.iter().all(|e| e.is_finite())
}

fn bounds_ok<F: Float>(lo: &[Option<F>], hi: &[Option<F>]) -> bool {
    lo.iter().zip(hi).all(|(l, h)| {
        let fin = l.is_none_or(|v| v.is_finite()) && h.is_none_or(|v| v.is_finite());
        let ordered = match (l, h) {
            (Some(a), Some(b)) => !(a > b),
            _ => true,
        };
        fin && ordered
    })
}

fn settings_ok<F: Float>(s: &Settings<F>) -> bool {
    let pos = [
        s.trust_region_weight,
        s.virtual_control_weight,
        s.virtual_buffer_weight,
        s.trust_region_factor,
        s.max_weight_scaling,
    ];
    let nonneg = [
        s.cost_weight,
        s.tol_trust_region,
        s.tol_virtual_control,
        s.tol_virtual_buffer,
        s.tol_defect,
        s.ctcs_tolerance,
        s.endgame_step,
    ];
    pos.iter().all(|v| v.is_finite() && *v > F::ZERO)
        && nonneg.iter().all(|v| v.is_finite() && !(*v < F::ZERO))
        && s.substeps > 0
}

/// Objective (unweighted, physical) and final time of a trajectory.
fn objective<F: Float>(lay: &Layout<'_, F>, x: &[F], s: &[F]) -> (F, F) {
    let n1 = lay.intervals();
    let dtau = F::ONE / F::from_usize(n1);
    let mut tf = F::ZERO;
    for &sk in s.iter().take(n1) {
        tf += sk * dtau;
    }
    let last = (lay.nodes - 1) * lay.nx;
    let mut obj = lay.objective_time * tf;
    for &(i, wgt) in lay.objective_final {
        obj += wgt * at(x, last + i);
    }
    (obj, tf)
}

/// The objective as the subproblem weighs it (scaled units).
fn scaled_objective<F: Float>(lay: &Layout<'_, F>, x: &[F], s: &[F], tscale: F, sx: &[F]) -> F {
    let (_, tf) = objective(lay, x, s);
    let last = (lay.nodes - 1) * lay.nx;
    let mut obj = lay.objective_time * tf / tscale;
    for &(i, wgt) in lay.objective_final {
        obj += wgt * at(x, last + i) / sx.get(i).copied().unwrap_or(F::ONE);
    }
    obj
}

/// Integrates every interval about the reference and evaluates every
/// constraint instance with its Jacobians.
#[allow(clippy::too_many_arguments)]
fn linearize<F: Float, M: Model<F>>(
    lay: &Layout<'_, F>,
    model: &M,
    settings: &Settings<F>,
    substeps: usize,
    st: &Structure<'_>,
    x: &[F],
    u: &[F],
    s: &[F],
    p: &mut Parts<'_, F>,
) -> bool {
    let (nx, nu) = (lay.nx, lay.nu);
    let rl = st.result_len();
    let dtau = F::ONE / F::from_usize(lay.intervals());
    let Some(pattern) = discretize::Pattern::new(st, settings.hold) else {
        return false;
    };
    for k in 0..lay.intervals() {
        let (Some(x0), Some(u0), Some(u1), Some(out)) = (
            x.get(k * nx..(k + 1) * nx),
            u.get(k * nu..(k + 1) * nu),
            u.get((k + 1) * nu..(k + 2) * nu),
            p.disc.get_mut(k * rl..(k + 1) * rl),
        ) else {
            return false;
        };
        let r = discretize::integrate_in(
            st,
            &pattern,
            model,
            substeps,
            dtau,
            x0,
            u0,
            u1,
            at(s, k),
            p.scratch,
            out,
        );
        if r.is_err() {
            return false;
        }
    }
    let (mut oc, mut ojx, mut oju) = (0, 0, 0);
    for (ci, c) in lay.constraints.iter().enumerate() {
        let (njx, nju) = (c.jx_rows.len(), c.ju_rows.len());
        for &(node, elem) in c.at {
            let (Some(xk), Some(uk), Some(cv), Some(jx), Some(ju)) = (
                x.get(node * nx..(node + 1) * nx),
                u.get(node * nu..(node + 1) * nu),
                p.cval.get_mut(oc..oc + c.rows),
                p.cjx.get_mut(ojx..ojx + njx),
                p.cju.get_mut(oju..oju + nju),
            ) else {
                return false;
            };
            if !model.constraint(ci, elem, xk, uk, cv, jx, ju)
                || !all_finite(cv)
                || !all_finite(jx)
                || !all_finite(ju)
            {
                return false;
            }
            oc += c.rows;
            ojx += njx;
            oju += nju;
        }
    }
    true
}

/// How many times the `substeps` setting the loop may refine its RK4
/// integration when the accuracy check at convergence fails: before it
/// reports [`Status::Converged`], the loop repeats the convergence test on
/// the integration with twice the substeps; when that one fails, it goes on
/// with the doubled substeps (up to this factor; beyond, it goes on without
/// refining and can only end at the iteration limit).
pub const MAX_SUBSTEP_FACTOR: usize = 16;

/// How many times its allowance a nonlinear CTCS increment may reach at
/// convergence: the subproblem holds the linearized increment to the
/// allowance, the linearization error of the last step adds to it. Beyond
/// it, the loop takes restoration steps (the subproblem without the
/// objective) until the increments fall within it. The integral of the
/// squared excess grows with a graze's depth `d` about as `d^2.5`, so the
/// factor admits grazes about 6 times as deep as the allowance itself.
pub const CTCS_SLACK: f64 = 100.0;

/// Scaled 1-norm of the nonlinear defects, the buffer-type violation of
/// the nonconvex constraints, the largest scaled defect and the largest
/// excess of a nonlinear CTCS increment over what convergence accepts
/// (positive: not accepted) for the allowance `eps` and the defect
/// tolerance `tol`, from the current linearization.
fn infeasibility<F: Float>(
    lay: &Layout<'_, F>,
    st: &Structure<'_>,
    x: &[F],
    p: &Parts<'_, F>,
    eps: F,
    tol: F,
) -> (F, F, F, F) {
    let (nx, w, rl) = (lay.nx, st.width(), st.result_len());
    let mut defect = F::ZERO;
    let mut defect_max = F::ZERO;
    let mut ctcs_excess = F::ZERO;
    for k in 0..lay.intervals() {
        for i in 0..nx {
            let d = at(p.disc, k * rl + i * w) - at(x, (k + 1) * nx + i);
            let ds = d.abs() / p.sx.get(i).copied().unwrap_or(F::ONE);
            defect += ds;
            defect_max = defect_max.max(ds);
        }
    }
    // the nonlinear increments of the CTCS states may exceed twice their
    // allowance by the defect tolerance (scaled) and reach at most
    // `CTCS_SLACK` allowances
    for &i in lay.ctcs {
        for k in 0..lay.intervals() {
            let inc = at(p.disc, k * rl + i * w) - at(x, k * nx + i);
            let scale = p.sx.get(i).copied().unwrap_or(F::ONE);
            let over_defect = (inc - eps - eps) / scale - tol;
            let over_slack = inc - F::from_f64(CTCS_SLACK) * eps;
            ctcs_excess = ctcs_excess.max(over_defect.max(over_slack));
        }
    }
    let mut viol = F::ZERO;
    let mut oc = 0;
    for c in lay.constraints {
        for _ in c.at {
            if c.class == Class::Nonconvex {
                let cv = p.cval.get(oc..oc + c.rows).unwrap_or(&[]);
                viol += constraint_violation(c.form, cv);
            }
            oc += c.rows;
        }
    }
    (defect, viol, defect_max, ctcs_excess)
}

/// Violation measure of one constraint instance: sum of the positive parts.
fn constraint_violation<F: Float>(form: Form, cv: &[F]) -> F {
    let mut v = F::ZERO;
    match form {
        Form::NonPositive => cv.iter().for_each(|&c| v += c.max(F::ZERO)),
        Form::Zero => cv.iter().for_each(|&c| v += c.abs()),
        Form::ConeInf => {
            let c0 = at(cv, 0);
            cv.iter()
                .skip(1)
                .for_each(|&c| v += (c.abs() - c0).max(F::ZERO));
        }
        Form::ConeTwo => {
            let mut n = F::ZERO;
            cv.iter().skip(1).for_each(|&c| n += c * c);
            v += (n.sqrt() - at(cv, 0)).max(F::ZERO);
        }
    }
    v
}

/// Largest nodal violation of a trajectory: bounds, boundary values and
/// nodal constraints (the latter from the stored constraint values).
fn nodal_violation<F: Float>(
    lay: &Layout<'_, F>,
    x: &[F],
    u: &[F],
    initial: &[F],
    final_: &[F],
    cval: &[F],
) -> F {
    let (nx, nu) = (lay.nx, lay.nu);
    let mut worst = F::ZERO;
    let mut upd = |v: F| {
        if v > worst {
            worst = v;
        }
    };
    for k in 0..lay.nodes {
        for i in 0..nx {
            let xv = at(x, k * nx + i);
            if let Some(lo) = lay.state_lower.get(i).copied().flatten() {
                upd(lo - xv);
            }
            if let Some(hi) = lay.state_upper.get(i).copied().flatten() {
                upd(xv - hi);
            }
        }
        for j in 0..nu {
            let uv = at(u, k * nu + j);
            if let Some(lo) = lay.control_lower.get(j).copied().flatten() {
                upd(lo - uv);
            }
            if let Some(hi) = lay.control_upper.get(j).copied().flatten() {
                upd(uv - hi);
            }
        }
    }
    let last = (lay.nodes - 1) * nx;
    for i in 0..nx {
        if lay.initial.get(i).copied().flatten().is_some() {
            upd((at(x, i) - at(initial, i)).abs());
        }
        if lay.final_.get(i).copied().flatten().is_some() {
            upd((at(x, last + i) - at(final_, i)).abs());
        }
    }
    let mut oc = 0;
    for c in lay.constraints {
        for _ in c.at {
            let cv = cval.get(oc..oc + c.rows).unwrap_or(&[]);
            let v = match c.form {
                Form::NonPositive => cv.iter().fold(F::ZERO, |a, &e| a.max(e)),
                Form::Zero => cv.iter().fold(F::ZERO, |a, &e| a.max(e.abs())),
                Form::ConeInf => {
                    let c0 = at(cv, 0);
                    cv.iter().skip(1).fold(F::ZERO, |a, &e| a.max(e.abs() - c0))
                }
                Form::ConeTwo => constraint_violation(Form::ConeTwo, cv),
            };
            upd(v);
            oc += c.rows;
        }
    }
    worst
}

/// Runs the SCvx loop from the reference in `buf` (the initial guess or a
/// previous solution) and leaves the result there.
///
/// Everything lives in `buf.work` ([`Workspace::len`] floats); nothing is
/// allocated, every loop is bounded by the settings, and bad input is a
/// [`Status::InvalidInput`] summary.
pub fn solve<F: Float, M: Model<F>, O: Observer<F>>(
    lay: &Layout<'_, F>,
    pat: &SubproblemPattern<'_>,
    model: &M,
    settings: &Settings<F>,
    buf: Buffers<'_, F>,
    observer: &mut O,
) -> Summary<F> {
    let invalid = Summary::with_status(Status::InvalidInput);
    let (nx, nu, nn) = (lay.nx, lay.nu, lay.nodes);
    let n1 = lay.intervals();
    if !lay.valid() || lay.dims() != pat.dims {
        return invalid;
    }
    let cd = pat.kkt.dims;
    let ws = Workspace {
        nx,
        nu,
        nodes: nn,
        a_nnz: lay.a_rows.len(),
        b_nnz: lay.b_rows.len(),
        sub: pat.dims,
        conic: cd,
    };
    let sub = pat.dims;
    if cd.n != sub.n || cd.p != sub.p || cd.m != sub.m || cd.l != sub.l {
        return invalid;
    }
    let Buffers {
        x,
        u,
        s,
        initial,
        final_,
        work,
    } = buf;
    if x.len() != nn * nx
        || u.len() != nn * nu
        || s.len() != n1
        || initial.len() != nx
        || final_.len() != nx
        || !all_finite(x)
        || !all_finite(u)
        || !all_finite(s)
        || !all_finite(initial)
        || !all_finite(final_)
        || !settings_ok(settings)
        || !bounds_ok(lay.state_lower, lay.state_upper)
        || !bounds_ok(lay.control_lower, lay.control_upper)
        || !(lay.dilation.0 <= lay.dilation.1)
        || !(lay.dilation.0 > F::ZERO)
    {
        return invalid;
    }
    if let TimeLayout::Free {
        lower,
        upper: Some(up),
    } = lay.time
        && (lower > up || !up.is_finite() || !lower.is_finite())
    {
        return invalid;
    }
    let Some(mut p) = split(&ws, work) else {
        return invalid;
    };
    let st = Structure {
        nx,
        nu,
        a_rows: lay.a_rows,
        a_cols: lay.a_cols,
        b_rows: lay.b_rows,
        b_cols: lay.b_cols,
    };
    for (((sx, cx), &lo), &hi) in
        p.sx.iter_mut()
            .zip(p.cx.iter_mut())
            .zip(lay.state_lower)
            .zip(lay.state_upper)
    {
        (*sx, *cx) = scale_of(lo, hi);
    }
    for (((su, cu), &lo), &hi) in
        p.su.iter_mut()
            .zip(p.cu.iter_mut())
            .zip(lay.control_lower)
            .zip(lay.control_upper)
    {
        (*su, *cu) = scale_of(lo, hi);
    }
    let sc = scale_of(Some(lay.dilation.0), Some(lay.dilation.1));
    // the objective is weighed in scaled units: the final time by the scale
    // of its bounds, final-state terms by their state scales
    let tscale = match lay.time {
        TimeLayout::Free {
            lower,
            upper: Some(up),
        } => scale_of(Some(lower), Some(up)).0,
        _ => F::ONE,
    };
    // s must lie inside its bounds for a meaningful linearization
    for sk in s.iter_mut() {
        *sk = sk.max(lay.dilation.0).min(lay.dilation.1);
    }
    // the trust-region columns carry the diagonal of P
    let ntr = nn * lay.block() + n1;
    if pat.p_colptr.len() != sub.n + 1 || pat.p_rowval.len() != ntr || cd.nnz_p != ntr {
        return invalid;
    }
    copy(p.xbest, x);
    copy(p.ubest, u);
    copy(p.sbest, s);

    let w0 = settings.trust_region_weight;
    let (wmin, wmax) = (
        w0 / settings.max_weight_scaling,
        w0 * settings.max_weight_scaling,
    );
    let mut weight = w0;
    let mut best_merit = F::MAX;
    let mut have_best = false;
    let mut prev: Option<(F, F)> = None; // (merit of the previous reference, predicted merit)
    let mut last_vc_max = F::ZERO;
    let mut status = Status::IterationLimit;
    let mut iterations = 0;
    let mut checked = None;

    // the RK4 substeps of the linearization: the setting, doubled each time
    // the accuracy check at convergence finds it too coarse
    let mut substeps = settings.substeps;
    let max_substeps = settings.substeps.saturating_mul(MAX_SUBSTEP_FACTOR);
    let accepted = |inf: &(F, F, F, F)| {
        inf.2 <= settings.tol_defect && !(inf.3 > F::ZERO) && inf.1 <= settings.tol_virtual_buffer
    };
    // a subproblem met the step, virtual-control and buffer tolerances; the
    // next linearization confirms the nonlinear defects of its solution
    let mut pending = false;
    // the last step was below the end-game threshold
    let mut endgame = false;
    for it in 1..=settings.max_iterations.saturating_add(1) {
        observer.on_phase(Phase::Discretize);
        // the substeps the subproblem is built on
        let refine = endgame && settings.endgame_refine;
        let level = |substeps: usize| {
            if refine {
                substeps.saturating_mul(2)
            } else {
                substeps
            }
        };
        let mut used = level(substeps);
        if !linearize(lay, model, settings, used, &st, x, u, s, &mut p) {
            status = Status::EvaluationFailure;
            break;
        }
        let eps = settings.ctcs_tolerance;
        let mut inf = infeasibility(lay, &st, x, &p, eps, settings.tol_defect);
        if pending && accepted(&inf) {
            // step doubling: the same test on the other integration of the
            // pair (substeps, twice them), whose difference estimates the
            // RK4 error
            let fine = substeps.saturating_mul(2);
            let other = if used == substeps { fine } else { substeps };
            if !linearize(lay, model, settings, other, &st, x, u, s, &mut p) {
                status = Status::EvaluationFailure;
                break;
            }
            let other_inf = infeasibility(lay, &st, x, &p, eps, settings.tol_defect);
            if accepted(&other_inf) {
                observer.on_phase(Phase::Done);
                status = Status::Converged;
                break;
            }
            if fine <= max_substeps {
                // too coarse: go on with the finer integration
                substeps = fine;
            }
            used = level(substeps);
            if used == other {
                inf = other_inf;
            } else {
                if !linearize(lay, model, settings, used, &st, x, u, s, &mut p) {
                    status = Status::EvaluationFailure;
                    break;
                }
                inf = infeasibility(lay, &st, x, &p, eps, settings.tol_defect);
            }
        }
        let conic_settings = if endgame {
            settings.endgame_conic
        } else {
            settings.conic
        };
        // only the CTCS increments keep a small step from converging: what
        // is left of them is the linearization error of the last step, with
        // the objective pulling the next one onto the constraint again; the
        // next subproblem restores feasibility without the objective
        let restore = pending
            && inf.2 <= settings.tol_defect
            && inf.1 <= settings.tol_virtual_buffer
            && inf.3 > F::ZERO;
        let cost_weight = if restore {
            F::ZERO
        } else {
            settings.cost_weight
        };
        let (defect, viol, _, _) = inf;
        if it > settings.max_iterations {
            observer.on_phase(Phase::Done);
            break;
        }
        iterations = it;
        let obj_ref = scaled_objective(lay, x, s, tscale, p.sx);
        let merit = settings.cost_weight * obj_ref
            + settings.virtual_control_weight * defect
            + settings.virtual_buffer_weight * viol;
        let mut ratio = F::ZERO;
        if let Some((m_prev, pred)) = prev {
            let predicted = m_prev - pred;
            let actual = m_prev - merit;
            if predicted > F::EPSILON * (F::ONE + m_prev.abs()) {
                let rho = actual / predicted;
                ratio = rho;
                if !settings.adaptive {
                } else if rho < F::from_f64(0.1) {
                    weight = (weight * settings.trust_region_factor).min(wmax);
                } else if rho > F::from_f64(0.8) {
                    weight = (weight / settings.trust_region_factor).max(wmin);
                }
            }
        }
        if merit < best_merit || !have_best {
            best_merit = merit;
            have_best = true;
            copy(p.xbest, x);
            copy(p.ubest, u);
            copy(p.sbest, s);
        }

        observer.on_phase(Phase::Subproblem);
        // cost: P = 2 w on the trust-region columns, q = -2 w zbar + objective
        let two_w = weight + weight;
        p.pv.iter_mut().for_each(|e| *e = two_w);
        p.q.iter_mut().for_each(|e| *e = F::ZERO);
        for k in 0..nn {
            let (Some(xk), Some(uk)) = (x.get(k * nx..(k + 1) * nx), u.get(k * nu..(k + 1) * nu))
            else {
                continue;
            };
            for (i, ((&xv, &c), &sv)) in xk.iter().zip(p.cx.iter()).zip(p.sx.iter()).enumerate() {
                set(p.q, lay.xcol(k, i), -two_w * (xv - c) / sv);
            }
            for (j, ((&uv, &c), &sv)) in uk.iter().zip(p.cu.iter()).zip(p.su.iter()).enumerate() {
                set(p.q, lay.ucol(k, j), -two_w * (uv - c) / sv);
            }
        }
        let dtau = F::ONE / F::from_usize(n1);
        for (k, &sk) in s.iter().enumerate() {
            let zh = (sk - sc.1) / sc.0;
            set(
                p.q,
                lay.scol(k),
                -two_w * zh + cost_weight * lay.objective_time * dtau * sc.0 / tscale,
            );
        }
        for &(i, wgt) in lay.objective_final {
            if i < nx
                && let Some(e) = p.q.get_mut(lay.xcol(nn - 1, i))
            {
                *e += cost_weight * wgt;
            }
        }
        for k in 0..n1 {
            for i in 0..nx {
                set(p.q, lay.vcol(k, i, false), settings.virtual_control_weight);
                set(p.q, lay.vcol(k, i, true), settings.virtual_control_weight);
            }
        }
        for b in 0..sub.buffers {
            if let Some(e) = p.q.get_mut(lay.buffer_base() + b) {
                *e = settings.virtual_buffer_weight;
            }
        }
        p.av.iter_mut().for_each(|e| *e = F::ZERO);
        p.gv.iter_mut().for_each(|e| *e = F::ZERO);
        let ok = {
            let lin = Lin {
                nx,
                nu,
                w: st.width(),
                rl: st.result_len(),
                disc: p.disc,
                x,
                u,
                s,
                sx: p.sx,
                cx: p.cx,
                su: p.su,
                cu: p.cu,
                sc,
                initial,
                final_,
                eps: settings.ctcs_tolerance,
                cval: p.cval,
                cjx: p.cjx,
                cju: p.cju,
            };
            let mut fill = Fill {
                av: p.av,
                a_slot: pat.a_slot,
                a_seq: 0,
                b: p.b,
                gv: p.gv,
                g_slot: pat.g_slot,
                g_seq: 0,
                h: p.h,
                ok: true,
            };
            assemble(lay, &lin, &mut fill);
            fill.ok && fill.a_seq == pat.a_slot.len() && fill.g_seq == pat.g_slot.len()
        };
        if !ok {
            return invalid;
        }
        let problem = Problem {
            p_upper: Some(CscRef {
                nrows: sub.n,
                ncols: sub.n,
                colptr: pat.p_colptr,
                rowval: pat.p_rowval,
                nzval: p.pv,
            }),
            c: p.q,
            a: CscRef {
                nrows: sub.p,
                ncols: sub.n,
                colptr: pat.a_colptr,
                rowval: pat.a_rowval,
                nzval: p.av,
            },
            b: p.b,
            g: CscRef {
                nrows: sub.m,
                ncols: sub.n,
                colptr: pat.g_colptr,
                rowval: pat.g_rowval,
                nzval: p.gv,
            },
            h: p.h,
        };
        let mut out = SolutionMut {
            x: p.ox,
            y: p.oy,
            z: p.oz,
            s: p.os,
        };
        // the structure slices are the same in every subproblem: checked once
        if checked.is_none() {
            checked = conic::CheckedStructure::new(&pat.kkt, &problem).ok();
        }
        let info = match &checked {
            Some(c) => conic::solve_checked(
                c,
                &problem,
                &conic_settings,
                p.conic,
                &mut out,
                &mut NoObserver,
            ),
            None => conic::solve(
                &pat.kkt,
                &problem,
                &conic_settings,
                p.conic,
                &mut out,
                &mut NoObserver,
            ),
        };
        if !info.status.is_solved() {
            observer.on_phase(Phase::Done);
            status = Status::SubproblemFailure(info.status);
            break;
        }
        observer.on_subproblem(&super::SubproblemRecord {
            iteration: it,
            weight,
            cost_weight,
            substeps: used,
            x,
            u,
            s,
            discretization: p.disc,
            solution: p.ox,
        });
        // update the reference and measure the step
        let ox = &*p.ox;
        let mut step = F::ZERO;
        for k in 0..nn {
            let (Some(xk), Some(uk)) = (
                x.get_mut(k * nx..(k + 1) * nx),
                u.get_mut(k * nu..(k + 1) * nu),
            ) else {
                continue;
            };
            for (i, ((xv, &c), &sv)) in xk.iter_mut().zip(p.cx.iter()).zip(p.sx.iter()).enumerate()
            {
                let new = sv * at(ox, lay.xcol(k, i)) + c;
                let d = (new - *xv) / sv;
                step += d * d;
                *xv = new;
            }
            for (j, ((uv, &c), &sv)) in uk.iter_mut().zip(p.cu.iter()).zip(p.su.iter()).enumerate()
            {
                let new = sv * at(ox, lay.ucol(k, j)) + c;
                let d = (new - *uv) / sv;
                step += d * d;
                *uv = new;
            }
        }
        for (k, sk) in s.iter_mut().enumerate() {
            let new = sc.0 * at(ox, lay.scol(k)) + sc.1;
            let d = (new - *sk) / sc.0;
            step += d * d;
            *sk = new;
        }
        let mut vc = F::ZERO;
        let mut vc_max = F::ZERO;
        for k in 0..n1 {
            for i in 0..nx {
                let a = at(ox, lay.vcol(k, i, false));
                let b = at(ox, lay.vcol(k, i, true));
                // only the difference enters the dynamics; the common part
                // of the split is interior-point slack
                vc += (a - b).abs();
                vc_max = vc_max.max((a - b).abs() * at(p.sx, i));
            }
        }
        last_vc_max = vc_max;
        let mut vb = F::ZERO;
        for b in 0..sub.buffers {
            vb += at(ox, lay.buffer_base() + b).abs();
        }
        let (obj, tf) = objective(lay, x, s);
        let obj_scaled = scaled_objective(lay, x, s, tscale, p.sx);
        // a restoration step predicts no decrease of the full merit: the
        // weight is not adapted on it
        prev = (!restore).then_some((
            merit,
            settings.cost_weight * obj_scaled
                + settings.virtual_control_weight * vc
                + settings.virtual_buffer_weight * vb,
        ));
        observer.on_iteration(&IterationRecord {
            iteration: it,
            objective: obj,
            final_time: tf,
            step,
            virtual_control: vc,
            virtual_buffer: vb,
            defect,
            weight,
            ratio,
            conic_status: info.status,
            conic_iterations: info.iterations,
        });
        observer.on_phase(Phase::Done);
        pending = step <= settings.tol_trust_region
            && vc <= settings.tol_virtual_control
            && vb <= settings.tol_virtual_buffer;
        endgame = settings.endgame_step > F::ZERO && step <= settings.endgame_step;
    }
    if status != Status::Converged {
        copy(x, p.xbest);
        copy(u, p.ubest);
        copy(s, p.sbest);
    }
    // nodal constraint values of the returned trajectory
    let mut oc = 0;
    let mut eval_ok = true;
    for (ci, c) in lay.constraints.iter().enumerate() {
        for &(node, elem) in c.at {
            let njx = c.jx_rows.len();
            let nju = c.ju_rows.len();
            let (Some(xk), Some(uk), Some(cv)) = (
                x.get(node * nx..(node + 1) * nx),
                u.get(node * nu..(node + 1) * nu),
                p.cval.get_mut(oc..oc + c.rows),
            ) else {
                eval_ok = false;
                continue;
            };
            let (jx, rest) = p.scratch.split_at_mut(njx.min(p.scratch.len()));
            let ju = rest.get_mut(..nju).unwrap_or(&mut []);
            if !model.constraint(ci, elem, xk, uk, cv, jx, ju) {
                eval_ok = false;
            }
            oc += c.rows;
        }
    }
    let (obj, tf) = objective(lay, x, s);
    let mut max_violation = nodal_violation(lay, x, u, initial, final_, p.cval);
    if !eval_ok {
        max_violation = F::MAX;
    }
    Summary {
        status,
        iterations,
        objective: obj,
        final_time: tf,
        max_virtual_control: last_vc_max,
        max_violation,
    }
}
