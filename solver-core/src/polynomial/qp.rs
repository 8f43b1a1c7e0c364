//! The minimum-derivative problem as a QP with corridor boxes, solved by
//! [`crate::conic::solve`].
//!
//! Variables: the normalized coefficients of every segment and axis,
//! `x[(axis * SEGMENTS + i) * COEFFS + k]`. Cost `sum_i T_i^(1 - 2D) c_i' Q
//! c_i` (`P = 2 T^(1 - 2D) Q` per block). Equalities per axis: the waypoint
//! at both ends of each segment, continuity of the derivatives of orders
//! `1..D` at the interior waypoints (each row scaled by `h^j`, `h` the
//! shorter of the two durations, so its entries are of order one), and the
//! derivatives of orders `1..D` at the two ends. Corridor: at `samples`
//! interior points of each segment, `lower_i <= p_i(tau_s) <= upper_i` per
//! axis (two orthant rows each). This is the coefficient form of
//! Mellinger and Kumar, independent of the derivative form of
//! [`solve_closed_form`](super::solve_closed_form).
//!
//! The KKT pattern is built at run time in a caller index buffer by
//! [`build_kkt_pattern`]: the upper triangle in the solver's documented
//! natural layout, a caller ordering, Liu's elimination tree and the row
//! subtrees for the factor pattern, with no eliminated bound rows.

// Index loops follow the sparse-matrix algorithms they implement.
#![allow(clippy::needless_range_loop)]

use crate::conic::{
    self, ConicDims, CscRef, KktPattern, NO_PARENT, Problem, SolutionMut, blocks_pay,
    fundamental_supernodes,
};
use crate::float::Float;

use super::PolyError;
use super::basis::{Basis, falling, powi};
use super::piecewise::{PiecewisePolynomial, check_durations};

/// Sparsity of the data of a conic problem with orthant rows only.
#[derive(Clone, Copy, Debug)]
pub struct QpStructure<'a> {
    /// Variables.
    pub n: usize,
    /// Equality rows.
    pub p: usize,
    /// Orthant rows.
    pub m: usize,
    /// Column pointers and row indices of the upper triangle of `P`.
    pub p_colptr: &'a [usize],
    /// Row indices of `P` (upper triangle, increasing in each column).
    pub p_rowval: &'a [usize],
    /// Column pointers of `A`.
    pub a_colptr: &'a [usize],
    /// Row indices of `A`.
    pub a_rowval: &'a [usize],
    /// Column pointers of `G`.
    pub g_colptr: &'a [usize],
    /// Row indices of `G`.
    pub g_rowval: &'a [usize],
}

/// Index storage [`build_kkt_pattern`] needs before the factor's size is
/// known: the fixed arrays plus the scratch of the symbolic analysis.
pub fn pattern_index_len_before_factor(s: &QpStructure<'_>) -> usize {
    let nk = s.n + s.p + s.m;
    let (np, na, ng) = (s.p_rowval.len(), s.a_rowval.len(), s.g_rowval.len());
    let nnz_kkt_max = np + nk + na + ng;
    let fixed = 4 * nk + 3 * (nk + 1) + nnz_kkt_max + np + na + ng;
    let entries = np + nk + na + ng;
    fixed + 3 * entries + 2 * (nk + 1)
}

fn take<'a>(buf: &mut &'a mut [usize], len: usize) -> Result<&'a mut [usize], PolyError> {
    if buf.len() < len {
        return Err(PolyError::Storage(0));
    }
    let b = core::mem::take(buf);
    let (head, tail) = b.split_at_mut(len);
    *buf = tail;
    Ok(head)
}

fn check_csc(colptr: &[usize], rowval: &[usize], nrows: usize, ncols: usize) -> bool {
    let ok = CscRef {
        nrows,
        ncols,
        colptr,
        rowval,
        nzval: rowval,
    }
    .check();
    ok.is_ok()
}

/// Builds the static KKT pattern of `s` in `index` for the ordering `perm`
/// (position `k` holds natural index `perm[k]`; `None`: natural order).
///
/// # Errors
/// [`PolyError::Dimension`] for an invalid structure (bad CSC arrays, an
/// entry of `P` below the diagonal) or an ordering that is not a
/// permutation; [`PolyError::Storage`] with the length needed when `index`
/// is too short (call again with at least that many entries).
pub fn build_kkt_pattern<'a>(
    s: &QpStructure<'_>,
    perm_in: Option<&[usize]>,
    index: &'a mut [usize],
) -> Result<KktPattern<'a>, PolyError> {
    let (n, p, m) = (s.n, s.p, s.m);
    let nk = n + p + m;
    if !check_csc(s.p_colptr, s.p_rowval, n, n)
        || !check_csc(s.a_colptr, s.a_rowval, p, n)
        || !check_csc(s.g_colptr, s.g_rowval, m, n)
    {
        return Err(PolyError::Dimension);
    }
    // P upper triangular
    for j in 0..n {
        let (a, b) = (s.p_colptr[j], s.p_colptr[j + 1]);
        if s.p_rowval[a..b].iter().any(|&r| r > j) {
            return Err(PolyError::Dimension);
        }
    }
    let (np, na, ng) = (s.p_rowval.len(), s.a_rowval.len(), s.g_rowval.len());
    let p_diag = (0..n)
        .filter(|&j| {
            let (a, b) = (s.p_colptr[j], s.p_colptr[j + 1]);
            s.p_rowval[a..b].last() == Some(&j)
        })
        .count();
    let nnz_kkt = np - p_diag + nk + na + ng;
    let before = pattern_index_len_before_factor(s);
    if index.len() < before {
        return Err(PolyError::Storage(before));
    }
    let total_len = index.len();
    let mut buf: &'a mut [usize] = index;
    let perm = take(&mut buf, nk)?;
    let iperm = take(&mut buf, nk)?;
    let etree = take(&mut buf, nk)?;
    let kkt_colptr = take(&mut buf, nk + 1)?;
    let kkt_rowval = take(&mut buf, nnz_kkt)?;
    let p_map = take(&mut buf, np)?;
    let a_map = take(&mut buf, na)?;
    let g_map = take(&mut buf, ng)?;
    let diag_map = take(&mut buf, nk)?;
    let l_colptr = take(&mut buf, nk + 1)?;
    let lrow_ptr = take(&mut buf, nk + 1)?;
    // ordering
    match perm_in {
        Some(pi) if pi.len() == nk => perm.copy_from_slice(pi),
        Some(_) => return Err(PolyError::Dimension),
        None => {
            for (k, v) in perm.iter_mut().enumerate() {
                *v = k;
            }
        }
    }
    iperm.fill(NO_PARENT);
    for (k, &i) in perm.iter().enumerate() {
        match iperm.get_mut(i) {
            Some(slot) if *slot == NO_PARENT => *slot = k,
            _ => return Err(PolyError::Dimension),
        }
    }
    // entries: P (t), diagonal (i), A (t), G (t), each with its permuted
    // (lo, hi); a diagonal entry of P shares the diagonal slot (skipped)
    let ne = np + nk + na + ng;
    let mut scratch: &'a mut [usize] = buf;
    {
        let entry_lo = take(&mut scratch, ne)?;
        let entry_hi = take(&mut scratch, ne)?;
        let by_lo = take(&mut scratch, ne)?;
        let lo_ptr = take(&mut scratch, nk + 1)?;
        let next = take(&mut scratch, nk + 1)?;
        let mut set = |e: usize, r: usize, c: usize| {
            let (a, b) = (iperm[r], iperm[c]);
            entry_lo[e] = a.min(b);
            entry_hi[e] = a.max(b);
        };
        for j in 0..n {
            for t in s.p_colptr[j]..s.p_colptr[j + 1] {
                set(t, s.p_rowval[t], j);
            }
            for t in s.a_colptr[j]..s.a_colptr[j + 1] {
                set(np + nk + t, n + s.a_rowval[t], j);
            }
            for t in s.g_colptr[j]..s.g_colptr[j + 1] {
                set(np + nk + na + t, n + p + s.g_rowval[t], j);
            }
        }
        for i in 0..nk {
            set(np + i, i, i);
        }
        // P's own diagonal entries are not separate slots
        for j in 0..n {
            let (a, b) = (s.p_colptr[j], s.p_colptr[j + 1]);
            if b > a && s.p_rowval[b - 1] == j {
                entry_lo[b - 1] = NO_PARENT;
            }
        }
        // column counts, then fill by increasing lo so rows are sorted
        kkt_colptr.fill(0);
        lo_ptr.fill(0);
        for e in 0..ne {
            if entry_lo[e] != NO_PARENT {
                kkt_colptr[entry_hi[e] + 1] += 1;
                lo_ptr[entry_lo[e] + 1] += 1;
            }
        }
        for k in 0..nk {
            kkt_colptr[k + 1] += kkt_colptr[k];
            lo_ptr[k + 1] += lo_ptr[k];
        }
        next.copy_from_slice(lo_ptr);
        for e in 0..ne {
            let lo = entry_lo[e];
            if lo != NO_PARENT {
                by_lo[next[lo]] = e;
                next[lo] += 1;
            }
        }
        next.copy_from_slice(kkt_colptr);
        let used = lo_ptr[nk];
        for &e in by_lo[..used].iter() {
            let hi = entry_hi[e];
            let slot = next[hi];
            kkt_rowval[slot] = entry_lo[e];
            next[hi] += 1;
            // the slot, by source
            if e < np {
                p_map[e] = slot;
            } else if e < np + nk {
                diag_map[e - np] = slot;
            } else if e < np + nk + na {
                a_map[e - np - nk] = slot;
            } else {
                g_map[e - np - nk - na] = slot;
            }
        }
        for j in 0..n {
            let (a, b) = (s.p_colptr[j], s.p_colptr[j + 1]);
            if b > a && s.p_rowval[b - 1] == j {
                p_map[b - 1] = diag_map[j];
            }
        }
        // elimination tree (Liu, path compression; `next` is the ancestor)
        next.fill(NO_PARENT);
        etree.fill(NO_PARENT);
        for k in 0..nk {
            for &r in &kkt_rowval[kkt_colptr[k]..kkt_colptr[k + 1]] {
                let mut i = r;
                while i != NO_PARENT && i < k {
                    let anc = next[i];
                    next[i] = k;
                    if anc == NO_PARENT {
                        etree[i] = k;
                    }
                    i = anc;
                }
            }
        }
        // column counts of L by row subtrees (`lo_ptr` marks, `l_colptr` counts)
        lo_ptr.fill(NO_PARENT);
        l_colptr.fill(0);
        lrow_ptr.fill(0);
        for k in 0..nk {
            lo_ptr[k] = k;
            for &r in &kkt_rowval[kkt_colptr[k]..kkt_colptr[k + 1]] {
                let mut i = r;
                while i < k && lo_ptr[i] != k {
                    lo_ptr[i] = k;
                    l_colptr[i + 1] += 1;
                    lrow_ptr[k + 1] += 1;
                    i = etree[i];
                }
            }
        }
        for k in 0..nk {
            l_colptr[k + 1] += l_colptr[k];
            lrow_ptr[k + 1] += lrow_ptr[k];
        }
    }
    let nnz_l = l_colptr[nk];
    // the scratch is free again: the factor's arrays and one pointer array
    let after = 3 * nnz_l + nk + 2 * (nk + 1);
    let needed = total_len - scratch.len() + after;
    let needed = needed.max(before);
    let mut rest: &'a mut [usize] = scratch;
    if rest.len() < after {
        return Err(PolyError::Storage(needed));
    }
    let l_rowval = take(&mut rest, nnz_l)?;
    let lrow_col = take(&mut rest, nnz_l)?;
    let lrow_pos = take(&mut rest, nnz_l)?;
    let l_snode = take(&mut rest, nk)?;
    let next = take(&mut rest, nk + 1)?;
    let mark = take(&mut rest, nk + 1)?;
    next[..nk].copy_from_slice(&l_colptr[..nk]);
    mark.fill(NO_PARENT);
    for k in 0..nk {
        mark[k] = k;
        for &r in &kkt_rowval[kkt_colptr[k]..kkt_colptr[k + 1]] {
            let mut i = r;
            while i < k && mark[i] != k {
                mark[i] = k;
                l_rowval[next[i]] = k;
                next[i] += 1;
                i = etree[i];
            }
        }
    }
    // row-wise index: rows k ascending visit the columns j in increasing
    // order when walking the columns in order
    next[..nk].copy_from_slice(&lrow_ptr[..nk]);
    for j in 0..nk {
        for pos in l_colptr[j]..l_colptr[j + 1] {
            let r = l_rowval[pos];
            lrow_col[next[r]] = j;
            lrow_pos[next[r]] = pos;
            next[r] += 1;
        }
    }
    fundamental_supernodes(l_colptr, l_rowval, l_snode);
    let l_snode: &[usize] = if blocks_pay(l_colptr) { l_snode } else { &[] };
    let dims = ConicDims {
        n,
        p,
        m,
        l: m,
        num_soc: 0,
        nnz_p: np,
        nnz_a: na,
        nnz_g: ng,
        nnz_kkt,
        nnz_l,
        nb: 0,
    };
    let pattern = KktPattern {
        dims,
        soc: &[],
        perm,
        iperm,
        etree,
        kkt_colptr,
        kkt_rowval,
        p_map,
        a_map,
        g_map,
        diag_map,
        soc_map: &[],
        l_colptr,
        l_rowval,
        lrow_ptr,
        lrow_col,
        lrow_pos,
        l_snode,
        bound_row: &[],
        bound_col: &[],
        bound_nz: &[],
    };
    pattern.check().map_err(|_| PolyError::Dimension)?;
    Ok(pattern)
}

/// Per-segment boxes `(lower, upper)`, one corner of each per segment.
pub type Corridor<'a, F, const DIM: usize> = (&'a [[F; DIM]], &'a [[F; DIM]]);

/// Sizes of the corridor QP of [`solve_corridor_qp`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct CorridorDims {
    /// Variables (`SEGMENTS * COEFFS * DIM`).
    pub n: usize,
    /// Equality rows.
    pub p: usize,
    /// Corridor rows (two per sample, axis and segment; zero without a
    /// corridor).
    pub m: usize,
    /// Entries of the upper triangle of `P`.
    pub nnz_p: usize,
    /// Entries of `A`.
    pub nnz_a: usize,
    /// Entries of `G`.
    pub nnz_g: usize,
}

impl CorridorDims {
    /// Sizes for `segments` segments of `coeffs` coefficients in `dim`
    /// axes, `samples` corridor samples per segment (0: no corridor);
    /// `coeffs` is meant to be even and at least 2.
    pub fn new(segments: usize, coeffs: usize, dim: usize, samples: usize) -> Self {
        let d = coeffs / 2;
        let rows = rows_per_axis(segments, d);
        let mut nnz_a = 0;
        for i in 0..segments {
            for k in 0..coeffs {
                a_column(i, k, segments, d, &[], &mut |_, _: f64| nnz_a += 1);
            }
        }
        let blocks = segments * dim;
        CorridorDims {
            n: blocks * coeffs,
            p: rows * dim,
            m: 2 * samples * blocks,
            nnz_p: blocks * d * (d + 1) / 2,
            nnz_a: nnz_a * dim,
            nnz_g: 2 * samples * blocks * coeffs,
        }
    }

    /// Index entries of the data structure and the ordering (the KKT
    /// pattern needs more, see [`build_kkt_pattern`]).
    pub const fn structure_len(&self) -> usize {
        3 * (self.n + 1) + self.nnz_p + self.nnz_a + self.nnz_g + self.n + self.p + self.m
    }

    /// Float entries of the data and the solution, without the solver's
    /// workspace.
    pub const fn data_len(&self) -> usize {
        self.nnz_p + self.nnz_a + self.nnz_g + 2 * self.n + 2 * self.p + 3 * self.m
    }
}

fn rows_per_axis(segments: usize, d: usize) -> usize {
    let f = d.saturating_sub(1);
    2 * segments + segments.saturating_sub(1) * f + 2 * f
}

/// The entries of column `k` of segment `i` in one axis' block of `A`, in
/// increasing row order; `scale[i][j]` multiplies the derivative of order
/// `j` of segment `i` in the continuity rows (empty: count only).
fn a_column<F: Float>(
    i: usize,
    k: usize,
    segments: usize,
    d: usize,
    cont: &[[F; 2]],
    emit: &mut impl FnMut(usize, F),
) {
    let s = segments;
    let f = d.saturating_sub(1);
    // j >= 1 at every use
    let cont_row = |w: usize, j: usize| 2 * s + w * f + j.saturating_sub(1);
    let sd = 2 * s + s.saturating_sub(1) * f;
    let ed = sd + f;
    // (h / T)^j for the left (index 0) and right (index 1) segment of the
    // continuity at waypoint w + 1
    let ratio =
        |w: usize, side: usize, j: usize| -> F { cont.get(w).map_or(F::ONE, |r| powi(r[side], j)) };
    if k == 0 {
        emit(i, F::ONE);
    }
    emit(s + i, F::ONE);
    if i >= 1 && (1..d).contains(&k) {
        emit(cont_row(i - 1, k), -ratio(i - 1, 1, k) * falling::<F>(k, k));
    }
    if i + 1 < s {
        for j in 1..d.min(k + 1) {
            emit(cont_row(i, j), ratio(i, 0, j) * falling::<F>(k, j));
        }
    }
    if i == 0 && (1..d).contains(&k) {
        emit(sd + k - 1, falling::<F>(k, k));
    }
    if i + 1 == s {
        for j in 1..d.min(k + 1) {
            emit(ed + j - 1, falling::<F>(k, j));
        }
    }
}

fn take_f<'a, F>(buf: &mut &'a mut [F], len: usize) -> &'a mut [F] {
    let b = core::mem::take(buf);
    let (head, tail) = b.split_at_mut(len.min(b.len()));
    *buf = tail;
    head
}

/// Solves the minimum-derivative problem in coefficient form with optional
/// corridor boxes (`corridor = Some((lower, upper))`, one box per segment,
/// enforced at `samples` equally spaced interior points of each segment),
/// writes the trajectory to `out` and returns the solver's report (its
/// objective is the cost `J`).
///
/// `index` and `float` are the caller's storage: at least
/// [`CorridorDims::structure_len`] plus the pattern's needs, and
/// [`CorridorDims::data_len`] plus [`ConicDims::workspace_len`]; a short
/// buffer gives [`PolyError::Storage`] or [`PolyError::FloatStorage`] with
/// the length needed.
///
/// # Errors
/// As [`solve_closed_form`](super::solve_closed_form) for the data; a box
/// with `lower > upper` or not finite gives [`PolyError::NonFinite`];
/// [`PolyError::Conic`] when the solver ends without a solution (e.g. a
/// corridor that excludes a waypoint: `PrimalInfeasible`).
#[allow(clippy::too_many_arguments)]
pub fn solve_corridor_qp<F: Float, const SEGMENTS: usize, const COEFFS: usize, const DIM: usize>(
    basis: &Basis<F, COEFFS>,
    durations: &[F; SEGMENTS],
    waypoints: &[[F; DIM]],
    start: &[[F; DIM]],
    end: &[[F; DIM]],
    corridor: Option<Corridor<'_, F, DIM>>,
    samples: usize,
    settings: &conic::Settings<F>,
    index: &mut [usize],
    float: &mut [F],
    out: &mut PiecewisePolynomial<F, SEGMENTS, COEFFS, DIM>,
) -> Result<conic::Info<F>, PolyError> {
    if COEFFS < 2 || !COEFFS.is_multiple_of(2) {
        return Err(PolyError::Order);
    }
    let d = COEFFS / 2;
    if SEGMENTS == 0
        || waypoints.len() != SEGMENTS + 1
        || start.len() != d - 1
        || end.len() != d - 1
    {
        return Err(PolyError::Dimension);
    }
    check_durations(durations)?;
    let finite = |s: &[[F; DIM]]| s.iter().flatten().all(|v| v.is_finite());
    if !finite(waypoints) || !finite(start) || !finite(end) {
        return Err(PolyError::NonFinite);
    }
    let samples = if corridor.is_some() { samples } else { 0 };
    if let Some((lo, up)) = corridor {
        if lo.len() != SEGMENTS || up.len() != SEGMENTS {
            return Err(PolyError::Dimension);
        }
        let ok = lo
            .iter()
            .flatten()
            .zip(up.iter().flatten())
            .all(|(&a, &b)| a.is_finite() && b.is_finite() && a <= b);
        if !ok {
            return Err(PolyError::NonFinite);
        }
    }
    let dims = CorridorDims::new(SEGMENTS, COEFFS, DIM, samples);
    let (n, p, m) = (dims.n, dims.p, dims.m);
    let rows = rows_per_axis(SEGMENTS, d);
    // continuity row scalings (h / T_left, h / T_right), h the shorter
    let mut cont = [[F::ONE; 2]; SEGMENTS];
    for w in 0..SEGMENTS - 1 {
        let (tl, tr) = (durations[w], durations[w + 1]);
        let h = tl.min(tr);
        cont[w] = [h / tl, h / tr];
    }
    // structure
    if index.len() < dims.structure_len() {
        return Err(PolyError::Storage(dims.structure_len()));
    }
    let mut ib: &mut [usize] = index;
    let p_colptr = take(&mut ib, n + 1)?;
    let p_rowval = take(&mut ib, dims.nnz_p)?;
    let a_colptr = take(&mut ib, n + 1)?;
    let a_rowval = take(&mut ib, dims.nnz_a)?;
    let g_colptr = take(&mut ib, n + 1)?;
    let g_rowval = take(&mut ib, dims.nnz_g)?;
    let perm = take(&mut ib, n + p + m)?;
    if float.len() < dims.data_len() {
        return Err(PolyError::FloatStorage(dims.data_len()));
    }
    let mut fb: &mut [F] = float;
    let p_val = take_f(&mut fb, dims.nnz_p);
    let a_val = take_f(&mut fb, dims.nnz_a);
    let g_val = take_f(&mut fb, dims.nnz_g);
    let c = take_f(&mut fb, n);
    let b = take_f(&mut fb, p);
    let h = take_f(&mut fb, m);
    let x = take_f(&mut fb, n);
    let y = take_f(&mut fb, p);
    let z = take_f(&mut fb, m);
    let s = take_f(&mut fb, m);
    c.fill(F::ZERO);
    let (mut tp, mut ta, mut tg) = (0usize, 0usize, 0usize);
    p_colptr[0] = 0;
    a_colptr[0] = 0;
    g_colptr[0] = 0;
    let two = F::from_f64(2.0);
    for axis in 0..DIM {
        for i in 0..SEGMENTS {
            let w = powi(F::ONE / durations[i], 2 * d - 1) * two;
            for k in 0..COEFFS {
                let col = (axis * SEGMENTS + i) * COEFFS + k;
                if k >= d {
                    for j in d..=k {
                        p_rowval[tp] = (axis * SEGMENTS + i) * COEFFS + j;
                        p_val[tp] = w * basis.q[j][k];
                        tp += 1;
                    }
                }
                a_column(i, k, SEGMENTS, d, &cont, &mut |r, v: F| {
                    a_rowval[ta] = axis * rows + r;
                    a_val[ta] = v;
                    ta += 1;
                });
                for smp in 0..samples {
                    let tau = F::from_usize(smp + 1) / F::from_usize(samples + 1);
                    let v = powi(tau, k);
                    let row = ((axis * SEGMENTS + i) * samples + smp) * 2;
                    g_rowval[tg] = row;
                    g_val[tg] = v;
                    g_rowval[tg + 1] = row + 1;
                    g_val[tg + 1] = -v;
                    tg += 2;
                }
                p_colptr[col + 1] = tp;
                a_colptr[col + 1] = ta;
                g_colptr[col + 1] = tg;
            }
        }
    }
    // right-hand sides
    let sd = 2 * SEGMENTS + (SEGMENTS - 1) * (d - 1);
    let ed = sd + (d - 1);
    for axis in 0..DIM {
        let bb = &mut b[axis * rows..(axis + 1) * rows];
        bb.fill(F::ZERO);
        for i in 0..SEGMENTS {
            bb[i] = waypoints[i][axis];
            bb[SEGMENTS + i] = waypoints[i + 1][axis];
        }
        for j in 1..d {
            bb[sd + j - 1] = start[j - 1][axis] * powi(durations[0], j);
            bb[ed + j - 1] = end[j - 1][axis] * powi(durations[SEGMENTS - 1], j);
        }
        if let Some((lo, up)) = corridor {
            for i in 0..SEGMENTS {
                for smp in 0..samples {
                    let row = ((axis * SEGMENTS + i) * samples + smp) * 2;
                    h[row] = up[i][axis];
                    h[row + 1] = -lo[i][axis];
                }
            }
        }
    }
    // ordering, per axis and segment: its corridor rows, its coefficients,
    // then its equality rows (waypoints, continuity with the next segment,
    // boundary derivatives)
    let mut k = 0;
    for axis in 0..DIM {
        for i in 0..SEGMENTS {
            let g0 = (axis * SEGMENTS + i) * samples * 2;
            for r in 0..2 * samples {
                perm[k] = n + p + g0 + r;
                k += 1;
            }
            for j in 0..COEFFS {
                perm[k] = (axis * SEGMENTS + i) * COEFFS + j;
                k += 1;
            }
            let y0 = n + axis * rows;
            perm[k] = y0 + i;
            perm[k + 1] = y0 + SEGMENTS + i;
            k += 2;
            if i + 1 < SEGMENTS {
                for j in 0..d - 1 {
                    perm[k] = y0 + 2 * SEGMENTS + i * (d - 1) + j;
                    k += 1;
                }
            }
            if i == 0 {
                for j in 0..d - 1 {
                    perm[k] = y0 + sd + j;
                    k += 1;
                }
            }
            if i + 1 == SEGMENTS {
                for j in 0..d - 1 {
                    perm[k] = y0 + ed + j;
                    k += 1;
                }
            }
        }
    }
    let structure = QpStructure {
        n,
        p,
        m,
        p_colptr,
        p_rowval,
        a_colptr,
        a_rowval,
        g_colptr,
        g_rowval,
    };
    let before = dims.structure_len();
    let pattern = build_kkt_pattern(&structure, Some(perm), ib).map_err(|e| match e {
        PolyError::Storage(len) => PolyError::Storage(before + len),
        other => other,
    })?;
    let need = dims.data_len() + pattern.dims.workspace_len();
    if fb.len() < pattern.dims.workspace_len() {
        return Err(PolyError::FloatStorage(need));
    }
    let problem = Problem {
        p_upper: Some(CscRef {
            nrows: n,
            ncols: n,
            colptr: p_colptr,
            rowval: p_rowval,
            nzval: p_val,
        }),
        c,
        a: CscRef {
            nrows: p,
            ncols: n,
            colptr: a_colptr,
            rowval: a_rowval,
            nzval: a_val,
        },
        b,
        g: CscRef {
            nrows: m,
            ncols: n,
            colptr: g_colptr,
            rowval: g_rowval,
            nzval: g_val,
        },
        h,
    };
    let info = conic::solve(
        &pattern,
        &problem,
        settings,
        fb,
        &mut SolutionMut { x, y, z, s },
        &mut conic::NoObserver,
    );
    if !info.status.is_solved() {
        return Err(PolyError::Conic(info.status));
    }
    let mut coeffs = [[[F::ZERO; COEFFS]; DIM]; SEGMENTS];
    for (i, ci) in coeffs.iter_mut().enumerate() {
        for (axis, ca) in ci.iter_mut().enumerate() {
            let off = (axis * SEGMENTS + i) * COEFFS;
            ca.copy_from_slice(&x[off..off + COEFFS]);
        }
    }
    out.set(*durations, coeffs);
    Ok(info)
}
