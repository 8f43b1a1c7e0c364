//! The interior-point loop.

use super::cones::Cones;
use super::equilibrate::{Scaled, Structure, equilibrate};
use super::kkt::{Kkt, Refine};
use super::linalg::{
    all_finite, axpy, copy, csc_gatxpy, csc_gaxpy, dot, fill, norm_inf, norm_inf_scaled,
    norm_inf_unscaled, scale_into, sum_scaled, sym_gaxpy,
};
use super::pattern::{CscRef, KktPattern, NO_PARENT, PatternError};
use super::settings::Settings;
use crate::float::Float;

/// Problem data in the conic standard form, borrowed for one solve.
///
/// `p_upper` is the upper triangle of `P` (`None` for an LP); `a` has `p`
/// rows and `g` has `m` rows, both with `n` columns (zero rows are allowed).
/// The sparsity of every matrix must equal the one the [`KktPattern`] was
/// built for.
#[derive(Clone, Copy, Debug)]
pub struct Problem<'a, F> {
    /// Upper triangle of the quadratic cost, `n x n`.
    pub p_upper: Option<CscRef<'a, F>>,
    /// Linear cost, `n` entries.
    pub c: &'a [F],
    /// Equality constraint matrix, `p x n`.
    pub a: CscRef<'a, F>,
    /// Equality right-hand side, `p` entries.
    pub b: &'a [F],
    /// Conic constraint matrix, `m x n`.
    pub g: CscRef<'a, F>,
    /// Conic right-hand side, `m` entries.
    pub h: &'a [F],
}

/// Where the solver writes its answer.
#[derive(Debug)]
pub struct SolutionMut<'a, F> {
    /// Primal variables, `n` entries.
    pub x: &'a mut [F],
    /// Equality multipliers, `p` entries.
    pub y: &'a mut [F],
    /// Conic multipliers, `m` entries.
    pub z: &'a mut [F],
    /// Conic slacks `h - Gx`, `m` entries.
    pub s: &'a mut [F],
}

/// How a solve ended. Each variant says what the returned vectors hold.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Status {
    /// Optimal to the full tolerances; `x, y, z, s` are the solution.
    Solved,
    /// Optimal to the reduced tolerances only; `x, y, z, s` are the best iterate.
    AlmostSolved,
    /// A certificate of primal infeasibility: `y, z` with `A'y + G'z = 0`,
    /// `z in K*`, `b'y + h'z < 0` (normalized so that `b'y + h'z = -1`);
    /// `x, s` are zero.
    PrimalInfeasible,
    /// A certificate of dual infeasibility (unboundedness): `x` with
    /// `Px = 0`, `Ax = 0`, `-Gx in K`, `c'x < 0` (normalized so that
    /// `c'x = -1`); `y, z, s` are zero.
    DualInfeasible,
    /// The iteration limit was reached; the vectors hold the last iterate.
    MaxIterations,
    /// The KKT factorization or the step computation broke down; the vectors
    /// hold the last iterate.
    NumericalError,
    /// The data contain NaN or infinity, or do not match the pattern, or the
    /// workspace or outputs are too short; nothing was computed and the
    /// outputs are zero where they exist.
    InvalidInput,
}

impl Status {
    /// The variant name, as printed in JSON reports.
    pub const fn as_str(self) -> &'static str {
        match self {
            Status::Solved => "Solved",
            Status::AlmostSolved => "AlmostSolved",
            Status::PrimalInfeasible => "PrimalInfeasible",
            Status::DualInfeasible => "DualInfeasible",
            Status::MaxIterations => "MaxIterations",
            Status::NumericalError => "NumericalError",
            Status::InvalidInput => "InvalidInput",
        }
    }

    /// True for [`Status::Solved`] and [`Status::AlmostSolved`].
    pub const fn is_solved(self) -> bool {
        matches!(self, Status::Solved | Status::AlmostSolved)
    }
}

/// Summary of a solve.
#[derive(Clone, Copy, Debug)]
pub struct Info<F> {
    /// How the solve ended.
    pub status: Status,
    /// Interior-point iterations taken (of both runs after a recovery, see
    /// [`Settings::equilibrate_rhs`]).
    pub iterations: usize,
    /// Primal objective `1/2 x'Px + c'x` at the returned point.
    pub objective: F,
    /// Dual objective at the returned point.
    pub dual_objective: F,
    /// Absolute duality gap.
    pub gap_abs: F,
    /// Relative duality gap.
    pub gap_rel: F,
    /// Relative primal residual.
    pub res_primal: F,
    /// Relative dual residual.
    pub res_dual: F,
}

/// One line of the iteration log.
#[derive(Clone, Copy, Debug)]
pub struct IterationRecord<F> {
    /// Iteration number (0 is the initial point; a recovery's records
    /// continue from the first run's last number, which its initial point
    /// repeats).
    pub iteration: usize,
    /// Primal objective.
    pub primal_objective: F,
    /// Dual objective.
    pub dual_objective: F,
    /// Absolute duality gap.
    pub gap_abs: F,
    /// Relative primal residual.
    pub res_primal: F,
    /// Relative dual residual.
    pub res_dual: F,
    /// `kappa / tau`.
    pub kappa_tau: F,
    /// Complementarity `mu`.
    pub mu: F,
    /// Centering parameter of the step taken after this record (0 at the end).
    pub sigma: F,
    /// Step length of the step taken after this record (0 at the end).
    pub step: F,
}

/// Receives one [`IterationRecord`] per iteration (no allocation, no I/O in
/// the solver itself; a host prints the table).
pub trait ConicObserver<F> {
    /// Called once per iteration, after the residuals are evaluated.
    fn on_iteration(&mut self, record: &IterationRecord<F>);
}

/// An observer that ignores everything.
#[derive(Clone, Copy, Debug, Default)]
pub struct NoObserver;

impl<F> ConicObserver<F> for NoObserver {
    #[inline(always)]
    fn on_iteration(&mut self, _record: &IterationRecord<F>) {}
}

impl<F, T: FnMut(&IterationRecord<F>)> ConicObserver<F> for T {
    fn on_iteration(&mut self, record: &IterationRecord<F>) {
        self(record)
    }
}

impl<F: Float> Info<F> {
    fn with_status(status: Status) -> Self {
        Info {
            status,
            iterations: 0,
            objective: F::ZERO,
            dual_objective: F::ZERO,
            gap_abs: F::ZERO,
            gap_rel: F::ZERO,
            res_primal: F::ZERO,
            res_dual: F::ZERO,
        }
    }
}

/// Checks that the data match the pattern slot by slot: every stored entry
/// of `P`, `A`, `G` must map to the KKT slot of its (permuted) position.
fn check_against_pattern<F: Float>(
    pat: &KktPattern<'_>,
    pr: &Problem<'_, F>,
) -> Result<(), PatternError> {
    pat.check()?;
    let d = pat.dims;
    let slot_is = |slot: usize, r: usize, c: usize| -> bool {
        let (Some(&pr_), Some(&pc)) = (pat.iperm.get(r), pat.iperm.get(c)) else {
            return false;
        };
        let (row, col) = if pr_ <= pc { (pr_, pc) } else { (pc, pr_) };
        match (
            pat.kkt_colptr.get(col),
            col.checked_add(1).and_then(|c| pat.kkt_colptr.get(c)),
            pat.kkt_rowval.get(slot),
        ) {
            (Some(&a), Some(&b), Some(&rv)) => slot >= a && slot < b && rv == row,
            _ => false,
        }
    };
    let each = |m: &CscRef<'_, F>,
                map: &[usize],
                rows_off: usize,
                transpose: bool|
     -> Result<(), PatternError> {
        m.check()?;
        if map.len() != m.nnz() {
            return Err(PatternError::Mismatch);
        }
        for (j, w) in m.colptr.windows(2).enumerate() {
            for t in w[0]..w[1] {
                let r = *m.rowval.get(t).ok_or(PatternError::RowIndex)?;
                let (a, b) = if transpose { (j, rows_off + r) } else { (r, j) };
                let slot = *map.get(t).ok_or(PatternError::Mismatch)?;
                let ok = if slot == NO_PARENT {
                    // an eliminated bound row: the entry is the one listed for it
                    rows_off == d.n + d.p
                        && pat.bound_row.binary_search(&r).is_ok_and(|b| {
                            pat.bound_col.get(b) == Some(&j) && pat.bound_nz.get(b) == Some(&t)
                        })
                } else {
                    slot_is(slot, a, b)
                };
                if !ok {
                    return Err(PatternError::Mismatch);
                }
            }
        }
        Ok(())
    };
    match &pr.p_upper {
        Some(p) => {
            if p.nrows != d.n || p.ncols != d.n || p.nnz() != d.nnz_p {
                return Err(PatternError::Mismatch);
            }
            for (j, w) in p.colptr.windows(2).enumerate() {
                if p.rowval
                    .get(w[0]..w[1])
                    .is_some_and(|rows| rows.iter().any(|&r| r > j))
                {
                    return Err(PatternError::NotUpperTriangular);
                }
            }
            each(p, pat.p_map, 0, false)?;
        }
        None => {
            if d.nnz_p != 0 {
                return Err(PatternError::Mismatch);
            }
        }
    }
    if pr.a.nrows != d.p || pr.a.ncols != d.n || pr.g.nrows != d.m || pr.g.ncols != d.n {
        return Err(PatternError::Mismatch);
    }
    each(&pr.a, pat.a_map, d.n, true)?;
    each(&pr.g, pat.g_map, d.n + d.p, true)?;
    if pr.c.len() != d.n || pr.b.len() != d.p || pr.h.len() != d.m {
        return Err(PatternError::Length);
    }
    Ok(())
}

fn data_finite<F: Float>(pr: &Problem<'_, F>) -> bool {
    all_finite(pr.c)
        && all_finite(pr.b)
        && all_finite(pr.h)
        && all_finite(pr.a.nzval)
        && all_finite(pr.g.nzval)
        && pr.p_upper.as_ref().is_none_or(|p| all_finite(p.nzval))
}

/// Takes the next `len` floats of the workspace.
fn take<'w, F>(rest: &mut &'w mut [F], len: usize) -> Option<&'w mut [F]> {
    let r = core::mem::take(rest);
    let (a, b) = r.split_at_mut_checked(len)?;
    *rest = b;
    Some(a)
}

/// Iterate-dependent quantities at one iteration.
#[derive(Clone, Copy)]
struct Measures<F> {
    pcost: F,
    dcost: F,
    gap_abs: F,
    gap_rel: F,
    res_primal: F,
    res_dual: F,
    /// Normalized `b'z` and `||A'z||` for the primal-infeasibility test.
    bz_n: F,
    pinf: F,
    /// Normalized `q'x` and `max(||Px||, ||Ax + s||)` for dual infeasibility.
    qx_n: F,
    dinf: F,
    /// `b'z` and `q'x` of the rays as they are (not normalized).
    bz: F,
    qx: F,
    ktratio: F,
}

/// Refactorizations with a larger static regularization after a
/// factorization that needed dynamic regularization or broke down.
const REGULARIZATION_RETRIES: usize = 3;
/// Growth of the static regularization per retry (from the default 1e-8,
/// three retries reach 1e-2).
const REGULARIZATION_GROWTH: f64 = 100.0;
/// The infeasibility tests without normalization of the ray (Clarabel's)
/// apply once `kappa / tau` exceeds this multiple of `1 / tol_ktratio`.
const UNNORMALIZED_KTRATIO: f64 = 1000.0;

/// Factors the KKT matrix. A factorization that replaced pivots by the
/// dynamic regularization (or met a non-finite one) is an elimination
/// whose cancellation exceeded the static regularization: near the optimum
/// the scalings `W'W` spread over 20 orders of magnitude and, in an
/// ordering that eliminates the multipliers first, the primal pivots are
/// differences of terms up to `1 / eps`. Such a factor is not a small
/// perturbation of the matrix and its directions are garbage (|x| of 1e30
/// and more), so the factorization is retried with a static
/// regularization grown by [`REGULARIZATION_GROWTH`], up to
/// [`REGULARIZATION_RETRIES`] times; iterative refinement works against
/// the unregularized matrix. The caller restores the base regularization.
fn factor_regularized<F: Float>(kkt: &mut Kkt<'_, '_, F>, st: &Settings<F>) -> Option<usize> {
    let mut result = kkt.factor(
        st.dynamic_regularization_eps,
        st.dynamic_regularization_delta,
    );
    for _ in 0..REGULARIZATION_RETRIES {
        if result.is_some_and(|c| c == 0) {
            break;
        }
        let eps = kkt.eps * F::from_f64(REGULARIZATION_GROWTH);
        kkt.set_static_regularization(eps);
        result = kkt.factor(
            st.dynamic_regularization_eps,
            st.dynamic_regularization_delta,
        );
    }
    result
}

/// A pattern checked once against the sparsity of the problems it solves.
///
/// [`solve`] checks the pattern and the data's sparsity on every call,
/// which is linear in the pattern size. A caller that solves a sequence of
/// problems with the same structure slices (a successive-convexification
/// loop, a receding-horizon controller) checks them once with
/// [`CheckedStructure::new`] and solves with [`solve_checked`], which only
/// confirms that the problem still borrows those very slices.
pub struct CheckedStructure<'p, 'a> {
    pattern: &'p KktPattern<'a>,
    shape: [*const [usize]; 6],
    sizes: [usize; 9],
}

impl<'p, 'a> CheckedStructure<'p, 'a> {
    /// Checks `pattern` and the sparsity of `problem` against it (the
    /// values of `problem` are not read).
    pub fn new<F: Float>(
        pattern: &'p KktPattern<'a>,
        problem: &Problem<'_, F>,
    ) -> Result<Self, PatternError> {
        check_against_pattern(pattern, problem)?;
        let (shape, sizes) = structure_of(problem);
        Ok(Self {
            pattern,
            shape,
            sizes,
        })
    }

    /// Whether `problem` borrows the structure slices that were checked and
    /// has the same dimensions.
    fn covers<F: Float>(&self, problem: &Problem<'_, F>) -> bool {
        let (shape, sizes) = structure_of(problem);
        sizes == self.sizes
            && shape
                .iter()
                .zip(&self.shape)
                .all(|(a, b)| core::ptr::eq(*a, *b))
            && problem.c.len() == self.pattern.dims.n
            && problem.b.len() == self.pattern.dims.p
            && problem.h.len() == self.pattern.dims.m
    }
}

/// The structure slices (column pointers and row indices) and the sizes
/// (rows, columns, stored values) of `P` (empty when absent), `A` and `G`.
fn structure_of<F: Float>(pr: &Problem<'_, F>) -> ([*const [usize]; 6], [usize; 9]) {
    let none = CscRef {
        nrows: 0,
        ncols: 0,
        colptr: &[],
        rowval: &[],
        nzval: &[],
    };
    let (p, a, g) = (pr.p_upper.as_ref().unwrap_or(&none), &pr.a, &pr.g);
    let shape: [*const [usize]; 6] = [p.colptr, p.rowval, a.colptr, a.rowval, g.colptr, g.rowval];
    let sizes = [
        p.nrows,
        p.ncols,
        p.nzval.len(),
        a.nrows,
        a.ncols,
        a.nzval.len(),
        g.nrows,
        g.ncols,
        g.nzval.len(),
    ];
    (shape, sizes)
}

impl<F: Float> SolutionMut<'_, F> {
    /// Zeroes every output, so a failed solve leaves no stale answer.
    fn clear(&mut self) {
        for v in [&mut *self.x, &mut *self.y, &mut *self.z, &mut *self.s] {
            fill(v, F::ZERO);
        }
    }
}

/// Solves like [`solve`] over a pattern whose structure was checked once.
///
/// A problem that does not borrow the checked structure slices is checked
/// in full, as [`solve`] does, so the result never depends on the caller
/// keeping that promise.
pub fn solve_checked<F: Float, O: ConicObserver<F>>(
    checked: &CheckedStructure<'_, '_>,
    problem: &Problem<'_, F>,
    settings: &Settings<F>,
    work: &mut [F],
    out: &mut SolutionMut<'_, F>,
    observer: &mut O,
) -> Info<F> {
    let pattern = checked.pattern;
    if !checked.covers(problem) {
        return solve(pattern, problem, settings, work, out, observer);
    }
    out.clear();
    solve_unchecked_structure(pattern, problem, settings, work, out, observer)
}

/// Solves one conic program over a precomputed KKT pattern.
///
/// `work` must hold at least [`ConicDims::workspace_len`](super::ConicDims::workspace_len)
/// floats; nothing else is allocated. The data are checked first: a NaN or
/// infinity, a sparsity that differs from the pattern, or short slices give
/// [`Status::InvalidInput`] without touching the numerics.
///
/// A run that ends without a solution or a certificate may be followed by a
/// second one with the right-hand sides scaled (see
/// [`Settings::equilibrate_rhs`]), so a solve takes at most twice
/// [`Settings::max_iter`] iterations.
pub fn solve<F: Float, O: ConicObserver<F>>(
    pattern: &KktPattern<'_>,
    problem: &Problem<'_, F>,
    settings: &Settings<F>,
    work: &mut [F],
    out: &mut SolutionMut<'_, F>,
    observer: &mut O,
) -> Info<F> {
    out.clear();
    if check_against_pattern(pattern, problem).is_err() {
        return Info::with_status(Status::InvalidInput);
    }
    solve_unchecked_structure(pattern, problem, settings, work, out, observer)
}

/// [`solve`] after the structure check and the zeroing of the outputs:
/// checks the values and the output and workspace lengths, then runs the
/// method.
fn solve_unchecked_structure<F: Float, O: ConicObserver<F>>(
    pattern: &KktPattern<'_>,
    problem: &Problem<'_, F>,
    settings: &Settings<F>,
    work: &mut [F],
    out: &mut SolutionMut<'_, F>,
    observer: &mut O,
) -> Info<F> {
    let dims = pattern.dims;
    let invalid = Info::with_status(Status::InvalidInput);
    if !data_finite(problem) {
        return invalid;
    }
    if out.x.len() < dims.n || out.y.len() < dims.p || out.z.len() < dims.m || out.s.len() < dims.m
    {
        return invalid;
    }
    if work.len() < dims.workspace_len() {
        return invalid;
    }
    match run(pattern, problem, settings, work, out, observer) {
        Some(info) => info,
        None => Info::with_status(Status::NumericalError),
    }
}

/// How good an ending is: a solution, then a reduced-accuracy solution or
/// an infeasibility certificate, then no answer.
fn rank(status: Status) -> u8 {
    match status {
        Status::Solved => 0,
        Status::AlmostSolved | Status::PrimalInfeasible | Status::DualInfeasible => 1,
        Status::MaxIterations | Status::NumericalError | Status::InvalidInput => 2,
    }
}

/// One run of the method and whether the recovery applies to it.
struct Attempt<F> {
    info: Info<F>,
    /// It ended without a solution to the full tolerances or a certificate,
    /// without the right-hand-side scaling while `|b, h|` exceeds 1 after
    /// the equilibration (so the scaling would change the problem).
    recoverable: bool,
}

/// Runs the method; when that ends `AlmostSolved`, `MaxIterations` or
/// `NumericalError` without [`Settings::equilibrate_rhs`] and with
/// `|b, h| > 1` after the equilibration, runs it once more from a fresh
/// start with the right-hand sides scaled to unit norm and keeps the better
/// answer ([`rank`]; the first on a tie).
///
/// With right-hand sides far above the other data (an SCvx subproblem
/// about a guess far outside the bounds: `|b| = 4.6e7` against a unit
/// cost) the iterates `x, s` grow with `|b, h|` while the multipliers
/// shrink, and near the optimum the scalings `W'W` of the inactive rows
/// reach `1e16` and more. The static regularization, absolute, then
/// exceeds the curvature left in some directions of the reduced system;
/// refinement against the unregularized matrix contracts by less than its
/// stop ratio and stops, and the Newton directions miss their own
/// equations by as much as the residuals they are meant to remove: the
/// steps shrink and the dual residual stalls. Scaling the right-hand
/// sides to unit norm (the variables with them) keeps those scalings in
/// range.
fn run<F: Float, O: ConicObserver<F>>(
    pat: &KktPattern<'_>,
    pr: &Problem<'_, F>,
    st: &Settings<F>,
    work: &mut [F],
    out: &mut SolutionMut<'_, F>,
    observer: &mut O,
) -> Option<Info<F>> {
    let first = attempt(
        pat,
        pr,
        st,
        st.equilibrate_rhs,
        work,
        out,
        observer,
        0,
        None,
    )?;
    if !first.recoverable {
        return Some(first.info);
    }
    let done = first.info.iterations;
    let second = attempt(
        pat,
        pr,
        st,
        true,
        work,
        out,
        observer,
        done,
        Some(first.info.status),
    )?;
    let mut info = if rank(second.info.status) < rank(first.info.status) {
        second.info
    } else {
        first.info
    };
    info.iterations = done + second.info.iterations;
    Some(info)
}

/// One run of the method from a fresh start, with the right-hand sides
/// scaled to unit norm when `rhs_scaling` is set. Iteration records are
/// numbered from `offset`. With `keep` set, the outputs already hold an
/// answer of that status and are overwritten only by a better one.
#[allow(clippy::too_many_lines, clippy::too_many_arguments)]
fn attempt<F: Float, O: ConicObserver<F>>(
    pat: &KktPattern<'_>,
    pr: &Problem<'_, F>,
    st: &Settings<F>,
    rhs_scaling: bool,
    work: &mut [F],
    out: &mut SolutionMut<'_, F>,
    observer: &mut O,
    offset: usize,
    keep: Option<Status>,
) -> Option<Attempt<F>> {
    let dims = pat.dims;
    let (n, p, m) = (dims.n, dims.p, dims.m);
    let mt = p + m;
    let nk = dims.kkt_dim();
    let nn = dims.natural_dim();
    let cones = Cones {
        l: dims.l,
        soc: pat.soc,
    };
    let one = F::ONE;
    let zero = F::ZERO;
    let half = F::from_f64(0.5);

    let mut rest = work;
    let x = take(&mut rest, n)?;
    let dx = take(&mut rest, n)?;
    let rx = take(&mut rest, n)?;
    let px = take(&mut rest, n)?;
    let xt = take(&mut rest, n)?;
    let z = take(&mut rest, mt)?;
    let s = take(&mut rest, mt)?;
    let dz = take(&mut rest, mt)?;
    let ds = take(&mut rest, mt)?;
    let rz = take(&mut rest, mt)?;
    let zt1 = take(&mut rest, mt)?;
    let zt2 = take(&mut rest, mt)?;
    let zt3 = take(&mut rest, mt)?;
    let dcomp = take(&mut rest, mt)?;
    let rhs = take(&mut rest, nn)?;
    let sol = take(&mut rest, nn)?;
    let rhs2 = take(&mut rest, nn)?;
    let sol2 = take(&mut rest, nn)?;
    let ps = take(&mut rest, dims.nnz_p)?;
    let as_ = take(&mut rest, dims.nnz_a)?;
    let gs = take(&mut rest, dims.nnz_g)?;
    let qs = take(&mut rest, n)?;
    let bh = take(&mut rest, mt)?;
    let dsc = take(&mut rest, n)?;
    let esc = take(&mut rest, mt)?;
    let dwork = take(&mut rest, n)?;
    let ework = take(&mut rest, mt)?;
    let w = take(&mut rest, m)?;
    let lambda = take(&mut rest, m)?;
    let eta = take(&mut rest, dims.num_soc)?;
    let mut kkt = Kkt {
        pat,
        kval: take(&mut rest, dims.nnz_kkt)?,
        diag_true: take(&mut rest, nk)?,
        lx: take(&mut rest, dims.nnz_l)?,
        d: take(&mut rest, nk)?,
        dinv: take(&mut rest, nk)?,
        work: take(&mut rest, nk)?,
        bperm: take(&mut rest, 2 * nn)?,
        xperm: take(&mut rest, 2 * nn)?,
        res: take(&mut rest, 2 * nn)?,
        corr: take(&mut rest, 2 * nn)?,
        bound_g: take(&mut rest, dims.nb)?,
        bound_h: take(&mut rest, dims.nb)?,
        bound_q: take(&mut rest, dims.nb)?,
        bound_r: take(&mut rest, dims.nb)?,
        pdiag: take(&mut rest, if dims.nb > 0 { n } else { 0 })?,
        eps: zero,
    };
    let refine = Refine {
        enable: st.iterative_refinement_enable,
        reltol: st.iterative_refinement_reltol,
        abstol: st.iterative_refinement_abstol,
        max_iter: st.iterative_refinement_max_iter,
        stop_ratio: st.iterative_refinement_stop_ratio,
    };

    // ---- scaled copy of the data -------------------------------------------------
    if let Some(pu) = &pr.p_upper {
        copy(pu.nzval, ps);
    }
    copy(pr.a.nzval, as_);
    copy(pr.g.nzval, gs);
    copy(pr.c, qs);
    copy(pr.b, bh.get_mut(..p)?);
    copy(pr.h, bh.get_mut(p..)?);
    fill(dsc, one);
    fill(esc, one);
    let mut sc = Scaled {
        p: ps,
        a: as_,
        g: gs,
        q: qs,
        bh,
        d: dsc,
        e: esc,
        c: one,
    };
    let structure = Structure {
        p: pr.p_upper,
        a: pr.a,
        g: pr.g,
    };
    if st.equilibrate_enable {
        equilibrate(
            &structure,
            &cones,
            p,
            &mut sc,
            dwork,
            ework,
            st.equilibrate_max_iter,
            st.equilibrate_min_scaling,
            st.equilibrate_max_scaling,
        );
    }
    let Scaled {
        p: ps,
        a: as_,
        g: gs,
        q: qs,
        bh,
        d: dsc,
        e: esc,
        c: cscale,
    } = sc;
    let mut cscale = cscale;
    let sigma = norm_inf(bh).max(one);
    let rhs_large = sigma.is_finite() && sigma > one;
    if rhs_scaling {
        // x = sigma x', s = sigma s' with |b', h'| = 1: exactly the scaling
        // D <- sigma D, E <- E / sigma, c <- c / sigma of the equilibration
        if rhs_large {
            let isigma = one / sigma;
            for v in bh.iter_mut() {
                *v *= isigma;
            }
            for v in ps.iter_mut() {
                *v *= sigma;
            }
            for v in dsc.iter_mut() {
                *v *= sigma;
            }
            for v in esc.iter_mut() {
                *v *= isigma;
            }
            cscale *= isigma;
        }
    }
    let ps: &[F] = ps;
    let as_: &[F] = as_;
    let gs: &[F] = gs;
    let qs: &[F] = qs;
    let bh: &[F] = bh;
    let dsc: &[F] = dsc;
    let esc: &[F] = esc;

    // A_full x (stacked) and A_full' z helpers over scaled values
    let amul = |v: &[F], y: &mut [F]| {
        let (ya, yg) = y.split_at_mut(p.min(y.len()));
        csc_gaxpy(&pr.a, as_, v, ya);
        csc_gaxpy(&pr.g, gs, v, yg);
    };
    let atmul = |v: &[F], y: &mut [F]| {
        let (va, vg) = v.split_at(p.min(v.len()));
        csc_gatxpy(&pr.a, as_, va, y);
        csc_gatxpy(&pr.g, gs, vg, y);
    };
    let pmul = |v: &[F], y: &mut [F]| {
        if let Some(pu) = &pr.p_upper {
            sym_gaxpy(pu, ps, v, y);
        }
    };

    // Norms in unscaled units. Without equilibration every scaling is 1 and
    // the plain norm is the same number, without a division per entry.
    let unit = dsc.iter().chain(esc.iter()).all(|&d| d == one);
    let unscaled = |v: &[F], d: &[F]| {
        if unit {
            norm_inf(v)
        } else {
            norm_inf_unscaled(v, d)
        }
    };
    let scaled = |v: &[F], d: &[F]| {
        if unit {
            norm_inf(v)
        } else {
            norm_inf_scaled(v, d)
        }
    };

    // unscaled norms of the data for the relative residuals
    let norm_q = unscaled(qs, dsc) / cscale;
    let norm_b = unscaled(bh, esc);

    // ---- KKT assembly and initial point ------------------------------------------
    kkt.assemble(
        ps,
        as_,
        gs,
        st.static_regularization_constant,
        st.static_regularization_proportional,
    );
    kkt.identity_cones();
    let base_eps = kkt.eps;
    factor_regularized(&mut kkt, st)?;
    if dims.nnz_p > 0 {
        for (r, q) in rhs.iter_mut().zip(qs) {
            *r = -*q;
        }
        copy(bh, rhs.get_mut(n..)?);
        kkt.solve(rhs, sol, &refine);
        copy(sol.get(..n)?, x);
        copy(sol.get(n..)?, z);
        scale_into(-one, z, s);
    } else {
        fill(rhs, zero);
        copy(bh, rhs.get_mut(n..)?);
        kkt.solve(rhs, sol, &refine);
        copy(sol.get(..n)?, x);
        scale_into(-one, sol.get(n..)?, s);
        fill(rhs, zero);
        for (r, q) in rhs.iter_mut().zip(qs) {
            *r = -*q;
        }
        kkt.solve(rhs, sol, &refine);
        copy(sol.get(n..)?, z);
    }
    fill(s.get_mut(..p)?, zero);
    cones.shift_to_cone(s.get_mut(p..)?);
    cones.shift_to_cone(z.get_mut(p..)?);
    let mut tau = one;
    let mut kappa = one;

    // constant right-hand side [-q; b], solved together with each affine step
    for (r, q) in rhs2.iter_mut().zip(qs) {
        *r = -*q;
    }
    copy(bh, rhs2.get_mut(n..)?);
    let rhs2: &[F] = rhs2;

    let degree = F::from_usize(cones.degree() + 1);
    let mut status = Status::MaxIterations;
    let iterations;
    let mut meas;
    let mut last_step = zero;
    let mut last_sigma = zero;
    let mut iter = 0usize;
    loop {
        // ---- residuals ----------------------------------------------------------
        fill(px, zero);
        pmul(x, px);
        let xpx = dot(x, px);
        fill(xt, zero);
        atmul(z, xt);
        for (((r, a), b), q) in rx.iter_mut().zip(px.iter()).zip(xt.iter()).zip(qs) {
            *r = *a + *b + tau * *q;
        }
        fill(rz, zero);
        amul(x, rz);
        axpy(one, s, rz);
        axpy(-tau, bh, rz);
        let qx = dot(qs, x);
        let bz = dot(bh, z);
        let rtau = kappa + qx + bz + xpx / tau;
        let mu = (dot(s.get(p..)?, z.get(p..)?) + tau * kappa) / degree;

        // ---- measures in unscaled units ------------------------------------------
        let itau = one / tau;
        let pcost = (half * xpx * itau * itau + qx * itau) / cscale;
        let dcost = (-half * xpx * itau * itau - bz * itau) / cscale;
        let gap_abs = (pcost - dcost).abs();
        let gap_rel = gap_abs / one.max(pcost.abs().min(dcost.abs()));
        let xn = scaled(x, dsc);
        let norm_x = xn * itau;
        let norm_s = unscaled(s, esc) * itau;
        let res_primal = unscaled(rz, esc) * itau / one.max(norm_b + norm_x + norm_s);
        // relative to the terms of the dual equation P x + A'y + G'z + q
        // (not to |x|, which would let a far bound hide a dual residual)
        let pxr = unscaled(px, dsc);
        let atzr = unscaled(xt, dsc);
        let norm_px = pxr * itau / cscale;
        let norm_atz = atzr * itau / cscale;
        let res_dual = unscaled(rx, dsc) * itau / cscale / one.max(norm_q + norm_px + norm_atz);
        // infeasibility measures (homogeneous in the rays)
        let zn = scaled(z, esc) / cscale;
        let (bz_n, pinf) = if zn > zero {
            (bz / cscale / zn, atzr / cscale / zn)
        } else {
            (zero, zero)
        };
        let (qx_n, dinf) = if xn > zero {
            sum_scaled(rz, tau, bh, zt3);
            let axs = unscaled(zt3, esc);
            (qx / cscale / xn, (pxr / cscale).max(axs) / xn)
        } else {
            (zero, zero)
        };
        meas = Measures {
            pcost,
            dcost,
            gap_abs,
            gap_rel,
            res_primal,
            res_dual,
            bz_n,
            pinf,
            qx_n,
            dinf,
            bz: bz / cscale,
            qx: qx / cscale,
            ktratio: kappa / tau,
        };
        let finite = [pcost, dcost, res_primal, res_dual, tau, kappa, rtau]
            .iter()
            .all(|v| v.is_finite());

        // ---- termination ---------------------------------------------------------
        let done = if !finite {
            status = Status::NumericalError;
            true
        } else if let Some(s_) = check_termination(&meas, st, false) {
            status = s_;
            true
        } else if iter >= st.max_iter {
            status = check_termination(&meas, st, true)
                .filter(|s_| *s_ == Status::AlmostSolved)
                .unwrap_or(Status::MaxIterations);
            true
        } else {
            false
        };
        observer.on_iteration(&IterationRecord {
            iteration: offset + iter,
            primal_objective: pcost,
            dual_objective: dcost,
            gap_abs,
            res_primal,
            res_dual,
            kappa_tau: kappa / tau,
            mu,
            sigma: last_sigma,
            step: last_step,
        });
        if done {
            iterations = iter;
            break;
        }
        iter += 1;

        // ---- scaling and factorization -------------------------------------------
        if kkt.eps != base_eps {
            kkt.set_static_regularization(base_eps);
        }
        let mut ok = cones.update_scaling(s.get(p..)?, z.get(p..)?, w, eta, lambda);
        if ok {
            kkt.update_cones(&cones, w, eta);
            ok = factor_regularized(&mut kkt, st).is_some();
        }
        if !ok {
            status = check_termination(&meas, st, true)
                .filter(|s_| *s_ == Status::AlmostSolved)
                .unwrap_or(Status::NumericalError);
            iterations = iter;
            break;
        }

        // affine complementarity target: lambda o lambda, tau kappa
        {
            let dc = dcomp.get_mut(p..)?;
            cones.circ(lambda, lambda, dc);
        }
        let mut dkappa_rhs = tau * kappa;
        let mut sigma = zero;
        let mut alpha = zero;
        let mut tau_den = zero;
        // the solution for the constant right-hand side
        let (mut x1, mut z1): (&[F], &[F]) = (&[], &[]);
        for phase in 0..2 {
            let eta_step = if phase == 0 { one } else { one - sigma };
            // zt1 = lambda \ d_s ; zt2 = W zt1 (= d~_s)
            {
                let dc = dcomp.get(p..)?;
                cones.inv_circ(lambda, dc, zt1.get_mut(p..)?);
                cones.mul_w(w, eta, zt1.get(p..)?, zt2.get_mut(p..)?, false);
            }
            for (r, v) in rhs.iter_mut().zip(rx.iter()) {
                *r = -eta_step * *v;
            }
            for ((r, v), i) in rhs.get_mut(n..)?.iter_mut().zip(rz.iter()).zip(0..) {
                *r = -eta_step * *v
                    + if i >= p {
                        zt2.get(i).copied().unwrap_or(zero)
                    } else {
                        zero
                    };
            }
            if phase == 0 {
                kkt.solve_pair(rhs, rhs2, sol, sol2, &refine);
                (x1, z1) = sol2.split_at_checked(n)?;
                let terms = [
                    kappa / tau,
                    -dot(qs, x1),
                    -dot(bh, z1),
                    xpx / (tau * tau),
                    -(dot(px, x1) + dot(px, x1)) / tau,
                ];
                tau_den = terms.iter().fold(zero, |a, t| a + *t);
                if !(tau_den > zero) {
                    // near the optimum the terms above cancel, to rounding
                    // or to the accuracy of the solve for (x1, z1); the
                    // same value in the form the KKT system makes
                    // positive: kappa / tau + |W z1|^2 + (x1 - x/tau)' P (x1 - x/tau)
                    let wz = zt3.get_mut(p..)?;
                    cones.mul_w(w, eta, z1.get(p..)?, wz, false);
                    let wz2 = dot(wz, wz);
                    copy(x1, dx);
                    axpy(-one / tau, x, dx);
                    fill(xt, zero);
                    pmul(dx, xt);
                    tau_den = kappa / tau + wz2 + dot(dx, xt);
                }
                if !(tau_den > zero) || !tau_den.is_finite() {
                    break;
                }
            } else {
                kkt.solve(rhs, sol, &refine);
            }
            let x2 = sol.get(..n)?;
            let z2 = sol.get(n..)?;
            let dtau = (eta_step * rtau - dkappa_rhs / tau
                + dot(qs, x2)
                + dot(bh, z2)
                + (dot(px, x2) + dot(px, x2)) / tau)
                / tau_den;
            sum_scaled(x2, dtau, x1, dx);
            sum_scaled(z2, dtau, z1, dz);
            // ds = -W (lambda \ d_s + W dz) on the conic rows, 0 on equality rows
            fill(ds.get_mut(..p)?, zero);
            {
                cones.mul_w(w, eta, dz.get(p..)?, zt3.get_mut(p..)?, false);
                axpy(one, zt1.get(p..)?, zt3.get_mut(p..)?);
                cones.mul_w(w, eta, zt3.get(p..)?, ds.get_mut(p..)?, false);
                for v in ds.get_mut(p..)?.iter_mut() {
                    *v = -*v;
                }
            }
            let dkappa = -(dkappa_rhs + kappa * dtau) / tau;
            // step length
            let mut a = one;
            a = cones.step_length(s.get(p..)?, ds.get(p..)?, a);
            a = cones.step_length(z.get(p..)?, dz.get(p..)?, a);
            if dtau < zero {
                a = a.min(-tau / dtau);
            }
            if dkappa < zero {
                a = a.min(-kappa / dkappa);
            }
            if phase == 0 {
                let s1 = one - a;
                sigma = s1 * s1 * s1;
                // Mehrotra: d_s = lambda o lambda + (W^{-1} ds_a) o (W dz_a) - sigma mu e
                cones.mul_w(w, eta, ds.get(p..)?, zt1.get_mut(p..)?, true);
                cones.mul_w(w, eta, dz.get(p..)?, zt2.get_mut(p..)?, false);
                cones.circ(zt1.get(p..)?, zt2.get(p..)?, zt3.get_mut(p..)?);
                let dc = dcomp.get_mut(p..)?;
                cones.circ(lambda, lambda, dc);
                axpy(one, zt3.get(p..)?, dc);
                cones.add_identity(dc, -sigma * mu);
                dkappa_rhs = tau * kappa + dtau * dkappa - sigma * mu;
            } else {
                alpha = (a * st.max_step_fraction).min(one);
                // rounding can put a point the exact step keeps inside on the
                // boundary (single precision, badly scaled cones): back off
                let back = F::from_f64(0.8);
                let mut inside = false;
                for _ in 0..20 {
                    inside = cones.interior_after(s.get(p..)?, ds.get(p..)?, alpha)
                        && cones.interior_after(z.get(p..)?, dz.get(p..)?, alpha);
                    if inside {
                        break;
                    }
                    alpha *= back;
                }
                // (`inside` is false for a non-finite conic part of ds or dz)
                let finite = all_finite(dx)
                    && all_finite(dz.get(..p)?)
                    && dtau.is_finite()
                    && dkappa.is_finite();
                if inside && finite {
                    axpy(alpha, dx, x);
                    axpy(alpha, dz, z);
                    axpy(alpha, ds, s);
                    tau += alpha * dtau;
                    kappa += alpha * dkappa;
                } else {
                    // a direction that leaves the cones or the finite
                    // numbers: keep the iterate, stop below
                    alpha = zero;
                }
            }
        }
        if !(tau_den > zero) || !tau_den.is_finite() {
            status = check_termination(&meas, st, true)
                .filter(|s_| *s_ == Status::AlmostSolved)
                .unwrap_or(Status::NumericalError);
            iterations = iter;
            break;
        }
        last_step = alpha;
        last_sigma = sigma;
        if !(alpha > F::EPSILON) {
            status = check_termination(&meas, st, true)
                .filter(|s_| *s_ == Status::AlmostSolved)
                .unwrap_or(Status::NumericalError);
            iterations = iter;
            break;
        }
    }

    // ---- unscale into the outputs -------------------------------------------------
    let recoverable = !rhs_scaling
        && rhs_large
        && matches!(
            status,
            Status::AlmostSolved | Status::MaxIterations | Status::NumericalError
        );
    let write = keep.is_none_or(|k| rank(status) < rank(k));
    if write && keep.is_some() {
        out.clear();
    }
    let itau = one / tau;
    match status {
        _ if !write => {}
        Status::PrimalInfeasible => {
            // y, z scaled so that b'y + h'z = -1
            let bz = dot(bh, z) / cscale;
            let f = if bz != zero { -one / bz } else { one };
            for (i, (zi, ei)) in z.iter().zip(esc).enumerate() {
                let v = *zi * *ei / cscale * f;
                if i < p {
                    if let Some(o) = out.y.get_mut(i) {
                        *o = v;
                    }
                } else if let Some(o) = out.z.get_mut(i - p) {
                    *o = v;
                }
            }
        }
        Status::DualInfeasible => {
            let qx = dot(qs, x) / cscale;
            let f = if qx != zero { -one / qx } else { one };
            for ((o, xi), di) in out.x.iter_mut().zip(x.iter()).zip(dsc) {
                *o = *xi * *di * f;
            }
        }
        _ => {
            for ((o, xi), di) in out.x.iter_mut().zip(x.iter()).zip(dsc) {
                *o = *xi * *di * itau;
            }
            for (i, ((zi, si), ei)) in z.iter().zip(s.iter()).zip(esc).enumerate() {
                let zv = *zi * *ei / cscale * itau;
                let sv = *si / *ei * itau;
                if i < p {
                    if let Some(o) = out.y.get_mut(i) {
                        *o = zv;
                    }
                } else {
                    if let Some(o) = out.z.get_mut(i - p) {
                        *o = zv;
                    }
                    if let Some(o) = out.s.get_mut(i - p) {
                        *o = sv;
                    }
                }
            }
        }
    }
    Some(Attempt {
        info: Info {
            status,
            iterations,
            objective: meas.pcost,
            dual_objective: meas.dcost,
            gap_abs: meas.gap_abs,
            gap_rel: meas.gap_rel,
            res_primal: meas.res_primal,
            res_dual: meas.res_dual,
        },
        recoverable,
    })
}

/// Optimality and infeasibility tests, at full or reduced tolerances.
fn check_termination<F: Float>(
    me: &Measures<F>,
    st: &Settings<F>,
    reduced: bool,
) -> Option<Status> {
    let (gabs, grel, feas, iabs, irel, kt) = if reduced {
        (
            st.reduced_tol_gap_abs,
            st.reduced_tol_gap_rel,
            st.reduced_tol_feas,
            st.reduced_tol_infeas_abs,
            st.reduced_tol_infeas_rel,
            st.reduced_tol_ktratio,
        )
    } else {
        (
            st.tol_gap_abs,
            st.tol_gap_rel,
            st.tol_feas,
            st.tol_infeas_abs,
            st.tol_infeas_rel,
            st.tol_ktratio,
        )
    };
    let gap_ok = me.gap_abs < gabs || me.gap_rel < grel;
    if gap_ok && me.res_primal < feas && me.res_dual < feas && me.ktratio < F::ONE / kt {
        return Some(if reduced {
            Status::AlmostSolved
        } else {
            Status::Solved
        });
    }
    if reduced {
        return None;
    }
    if me.ktratio > F::ONE {
        if me.bz_n < -iabs && me.pinf < -irel * me.bz_n {
            return Some(Status::PrimalInfeasible);
        }
        if me.qx_n < -iabs && me.dinf < -irel * me.qx_n {
            return Some(Status::DualInfeasible);
        }
    }
    // an infeasibility of the order of the tolerance puts the normalized
    // b'z (q'x) at the tolerance itself: once kappa / tau leaves no doubt,
    // the ray as it is (Clarabel's test) decides the sign, the normalized
    // residual the accuracy of the certificate
    if me.ktratio > F::from_f64(UNNORMALIZED_KTRATIO) / kt {
        if me.bz < -iabs && me.pinf < -irel * me.bz_n {
            return Some(Status::PrimalInfeasible);
        }
        if me.qx < -iabs && me.dinf < -irel * me.qx_n {
            return Some(Status::DualInfeasible);
        }
    }
    None
}
