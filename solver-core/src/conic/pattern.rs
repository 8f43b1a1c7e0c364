//! Sparsity patterns: compressed sparse columns and the static KKT pattern.

/// "No parent" marker in an elimination tree.
pub const NO_PARENT: usize = usize::MAX;

/// A borrowed matrix in compressed sparse column form (0-based, row indices
/// strictly increasing within a column).
#[derive(Clone, Copy, Debug)]
pub struct CscRef<'a, F> {
    /// Number of rows.
    pub nrows: usize,
    /// Number of columns.
    pub ncols: usize,
    /// Column pointers, `ncols + 1` entries.
    pub colptr: &'a [usize],
    /// Row index of each stored entry.
    pub rowval: &'a [usize],
    /// Value of each stored entry.
    pub nzval: &'a [F],
}

impl<'a, F> CscRef<'a, F> {
    /// Number of stored entries.
    pub fn nnz(&self) -> usize {
        self.rowval.len()
    }

    /// True when both matrices have the same shape and stored pattern.
    pub fn same_pattern<G>(&self, other: &CscRef<'_, G>) -> bool {
        self.nrows == other.nrows
            && self.ncols == other.ncols
            && self.colptr == other.colptr
            && self.rowval == other.rowval
    }

    /// Checks shape, monotone column pointers, in-range and strictly
    /// increasing row indices, and matching value count.
    pub fn check(&self) -> Result<(), PatternError> {
        if self.colptr.len() != self.ncols + 1 || self.nzval.len() != self.rowval.len() {
            return Err(PatternError::Length);
        }
        if self.colptr.first() != Some(&0) || self.colptr.last() != Some(&self.rowval.len()) {
            return Err(PatternError::ColumnPointers);
        }
        for w in self.colptr.windows(2) {
            let (a, b) = (w[0], w[1]);
            if a > b || b > self.rowval.len() {
                return Err(PatternError::ColumnPointers);
            }
            let col = self.rowval.get(a..b).ok_or(PatternError::ColumnPointers)?;
            let mut prev: Option<usize> = None;
            for &r in col {
                if r >= self.nrows || prev.is_some_and(|p| p >= r) {
                    return Err(PatternError::RowIndex);
                }
                prev = Some(r);
            }
        }
        Ok(())
    }
}

/// What is wrong with a pattern or with data that should match one.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PatternError {
    /// A slice has the wrong length.
    Length,
    /// Column pointers are not monotone or do not span the row indices.
    ColumnPointers,
    /// A row index is out of range or not strictly increasing.
    RowIndex,
    /// The data's sparsity differs from the one the pattern was built for.
    Mismatch,
    /// The upper-triangular matrix has an entry below the diagonal.
    NotUpperTriangular,
    /// The cone description does not add up to the number of rows of `G`.
    Cones,
    /// The workspace slice is shorter than [`ConicDims::workspace_len`].
    Workspace,
}

/// Problem dimensions and nonzero counts: everything that sizes the storage.
///
/// All sizes are known at generation time, so a generated crate evaluates
/// [`ConicDims::workspace_len`] in a `const`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ConicDims {
    /// Number of variables.
    pub n: usize,
    /// Number of equality rows (rows of `A`).
    pub p: usize,
    /// Number of conic rows (rows of `G`).
    pub m: usize,
    /// Number of nonnegative-orthant rows (the first `l` rows of `G`).
    pub l: usize,
    /// Number of second-order cones.
    pub num_soc: usize,
    /// Stored entries of the upper triangle of `P`.
    pub nnz_p: usize,
    /// Stored entries of `A`.
    pub nnz_a: usize,
    /// Stored entries of `G`.
    pub nnz_g: usize,
    /// Stored entries of the upper triangle of the KKT matrix.
    pub nnz_kkt: usize,
    /// Stored entries of the strictly lower factor `L`.
    pub nnz_l: usize,
    /// Orthant rows with at most one entry of `G` (variable bounds), which
    /// are eliminated from the KKT system (see [`KktPattern`]).
    pub nb: usize,
}

impl ConicDims {
    /// Natural dimension `n + p + m` of the Newton system: `x`, `y`, `z`.
    pub const fn natural_dim(&self) -> usize {
        self.n + self.p + self.m
    }

    /// Dimension of the factored KKT system: the natural dimension less the
    /// eliminated bound rows.
    pub const fn kkt_dim(&self) -> usize {
        self.natural_dim().saturating_sub(self.nb)
    }

    /// Number of floats the solver needs in its workspace slice.
    pub const fn workspace_len(&self) -> usize {
        let n = self.n;
        let mt = self.p + self.m;
        let nk = self.kkt_dim();
        let nn = self.natural_dim();
        // iterate, step, residuals and scratch; the right-hand sides and
        // solutions of the Newton systems
        let vectors = 5 * n + 9 * mt + 4 * nn;
        // scaled data copies
        let data = self.nnz_p + self.nnz_a + self.nnz_g + n + mt;
        // equilibration scalings and scratch
        let equil = 2 * n + 2 * mt;
        // cone scaling points, lambda, eta
        let cones = 2 * self.m + self.num_soc;
        // KKT values, true diagonal, factor, pivots, the (paired)
        // refinement vectors over every row, and the eliminated bounds with
        // the diagonal of `P`
        let bounds = if self.nb > 0 { 4 * self.nb + n } else { 0 };
        let kkt = self.nnz_kkt + self.nnz_l + 4 * nk + 8 * nn + bounds;
        vectors + data + equil + cones + kkt
    }

    /// Bytes of float workspace for a scalar of `scalar_bytes` bytes.
    pub const fn workspace_bytes(&self, scalar_bytes: usize) -> usize {
        self.workspace_len() * scalar_bytes
    }
}

/// The static sparsity structure of the KKT system and of its `L D L'`
/// factorization, computed ahead of time.
///
/// Index spaces: the *natural* KKT ordering stacks `x` (n), the equality
/// multipliers `y` (p) and the conic multipliers `z` (m). The factorization
/// works in the *permuted* ordering: position `k` holds natural index
/// `perm[k]`, and `iperm[perm[k]] == k`.
///
/// Bound rows (orthant rows of `G` with at most one entry, `dims.nb` of
/// them, listed in `bound_row`) are not part of the factored system: their
/// multiplier is eliminated, which adds `g^2 / h` to the diagonal of the
/// bounded variable (`h` the row's scaling). Their natural indices have
/// `iperm` and `diag_map` equal to [`NO_PARENT`], their `G` entries a
/// `g_map` of [`NO_PARENT`]; `bound_col` and `bound_nz` give the bounded
/// variable and the position of the entry in `G` ([`NO_PARENT`] for an
/// empty row). `perm` has `kkt_dim()` entries, `iperm` and `diag_map`
/// `natural_dim()`.
///
/// The KKT upper triangle, in permuted ordering and CSC form, is given by
/// `kkt_colptr`/`kkt_rowval`. The maps send every data nonzero to its slot
/// in the KKT values array:
/// * `p_map[t]`: the `t`-th stored entry of the upper triangle of `P`;
/// * `a_map[t]`: the `t`-th stored entry of `A` (block `A'` in the KKT);
/// * `g_map[t]`: the `t`-th stored entry of `G`;
/// * `diag_map[i]`: the diagonal entry of natural index `i` (always stored);
/// * `soc_map`: for each cone in order, its strictly upper entries `(i, j)`,
///   `0 <= i < j < q`, listed column by column (`j` outer, `i` inner).
///
/// The factor `L` (strictly lower, CSC in permuted ordering, sorted rows) is
/// `l_colptr`/`l_rowval`; `etree` is its elimination tree ([`NO_PARENT`] at
/// roots). For the up-looking numeric factorization, row `k` of `L` lists its
/// column indices (ascending) in `lrow_col[lrow_ptr[k]..lrow_ptr[k+1]]` and,
/// at the same positions, where that entry sits in `l_rowval` (`lrow_pos`).
/// `l_snode[j]` is the end (exclusive) of the supernode holding column `j`:
/// columns `j..l_snode[j]` form a dense lower triangle on top of one shared
/// set of rows, which the factorization processes as blocks. An empty
/// `l_snode` factors column by column (cheaper for small factors, where the
/// lookups cost more than the blocks save).
#[derive(Clone, Copy, Debug)]
pub struct KktPattern<'a> {
    /// Dimensions and counts.
    pub dims: ConicDims,
    /// Second-order cone sizes, in row order.
    pub soc: &'a [usize],
    /// Permuted position to natural index.
    pub perm: &'a [usize],
    /// Natural index to permuted position.
    pub iperm: &'a [usize],
    /// Elimination tree of the permuted KKT matrix.
    pub etree: &'a [usize],
    /// Column pointers of the permuted KKT upper triangle.
    pub kkt_colptr: &'a [usize],
    /// Row indices of the permuted KKT upper triangle.
    pub kkt_rowval: &'a [usize],
    /// KKT slot of each stored entry of `P`'s upper triangle.
    pub p_map: &'a [usize],
    /// KKT slot of each stored entry of `A`.
    pub a_map: &'a [usize],
    /// KKT slot of each stored entry of `G`.
    pub g_map: &'a [usize],
    /// KKT slot of each diagonal entry, by natural index.
    pub diag_map: &'a [usize],
    /// KKT slots of the off-diagonal entries of each cone's `W'W` block.
    pub soc_map: &'a [usize],
    /// Column pointers of `L`.
    pub l_colptr: &'a [usize],
    /// Row indices of `L`.
    pub l_rowval: &'a [usize],
    /// Row pointers of the row-wise index of `L`.
    pub lrow_ptr: &'a [usize],
    /// Column index of each entry in the row-wise index of `L`.
    pub lrow_col: &'a [usize],
    /// Position in `l_rowval` of each entry in the row-wise index of `L`.
    pub lrow_pos: &'a [usize],
    /// End (exclusive) of the supernode of each column of `L`, or empty.
    pub l_snode: &'a [usize],
    /// Eliminated bound rows (rows of `G`, increasing, all below `dims.l`).
    pub bound_row: &'a [usize],
    /// Variable of each bound row ([`NO_PARENT`] for an empty row).
    pub bound_col: &'a [usize],
    /// Position in `G`'s values of each bound row's entry ([`NO_PARENT`]
    /// for an empty row).
    pub bound_nz: &'a [usize],
}

impl KktPattern<'_> {
    /// Structural self-check of every array: lengths, ranges, and
    /// consistency of the row-wise index with the column-wise one. Runs in
    /// time linear in the pattern size; [`solve`](super::solve) calls it
    /// before using the pattern, so a corrupted pattern is a status, never
    /// an out-of-bounds access.
    pub fn check(&self) -> Result<(), PatternError> {
        let d = &self.dims;
        let nk = d.kkt_dim();
        let nn = d.natural_dim();
        if d.nb > d.l {
            return Err(PatternError::Length);
        }
        let soc_rows: usize = self.soc.iter().sum();
        if self.soc.len() != d.num_soc || d.l + soc_rows != d.m || self.soc.contains(&0) {
            return Err(PatternError::Cones);
        }
        let soc_off: usize = self.soc.iter().map(|q| q * (q - 1) / 2).sum();
        let lens = [
            (self.perm.len(), nk),
            (self.iperm.len(), nn),
            (self.etree.len(), nk),
            (self.kkt_colptr.len(), nk + 1),
            (self.kkt_rowval.len(), d.nnz_kkt),
            (self.p_map.len(), d.nnz_p),
            (self.a_map.len(), d.nnz_a),
            (self.g_map.len(), d.nnz_g),
            (self.diag_map.len(), nn),
            (self.soc_map.len(), soc_off),
            (self.l_colptr.len(), nk + 1),
            (self.l_rowval.len(), d.nnz_l),
            (self.lrow_ptr.len(), nk + 1),
            (self.lrow_col.len(), d.nnz_l),
            (self.lrow_pos.len(), d.nnz_l),
            (self.bound_row.len(), d.nb),
            (self.bound_col.len(), d.nb),
            (self.bound_nz.len(), d.nb),
        ];
        if lens.iter().any(|&(a, b)| a != b) {
            return Err(PatternError::Length);
        }
        for (k, &i) in self.perm.iter().enumerate() {
            if self.iperm.get(i) != Some(&k) {
                return Err(PatternError::Mismatch);
            }
        }
        // every natural index is either factored or an eliminated bound row
        let eliminated = self.iperm.iter().filter(|&&k| k == NO_PARENT).count();
        if eliminated != d.nb || self.iperm.iter().any(|&k| k != NO_PARENT && k >= nk) {
            return Err(PatternError::Mismatch);
        }
        let base = d.n + d.p;
        let mut prev: Option<usize> = None;
        for ((&row, &col), &nz) in self.bound_row.iter().zip(self.bound_col).zip(self.bound_nz) {
            let increasing = prev.is_none_or(|p| p < row);
            prev = Some(row);
            let eliminated = self.iperm.get(base + row) == Some(&NO_PARENT)
                && self.diag_map.get(base + row) == Some(&NO_PARENT);
            let entry = if col == NO_PARENT {
                nz == NO_PARENT
            } else {
                col < d.n && self.g_map.get(nz) == Some(&NO_PARENT)
            };
            if row >= d.l || !increasing || !eliminated || !entry {
                return Err(PatternError::Mismatch);
            }
        }
        let kkt = CscRef {
            nrows: nk,
            ncols: nk,
            colptr: self.kkt_colptr,
            rowval: self.kkt_rowval,
            nzval: self.kkt_rowval,
        };
        kkt.check()?;
        for (j, w) in self.kkt_colptr.windows(2).enumerate() {
            // every column ends with its diagonal (upper triangle, sorted rows)
            let last = w[1]
                .checked_sub(1)
                .filter(|&p| p >= w[0])
                .and_then(|p| self.kkt_rowval.get(p));
            if last != Some(&j) {
                return Err(PatternError::NotUpperTriangular);
            }
        }
        for map in [self.p_map, self.a_map, self.soc_map] {
            if map.iter().any(|&t| t >= d.nnz_kkt) {
                return Err(PatternError::RowIndex);
            }
        }
        // eliminated entries are marked, the rest point into the KKT values
        let g_marked = self.g_map.iter().filter(|&&t| t == NO_PARENT).count();
        let nb_entries = self.bound_nz.iter().filter(|&&t| t != NO_PARENT).count();
        if g_marked != nb_entries {
            return Err(PatternError::Mismatch);
        }
        for map in [self.g_map, self.diag_map] {
            if map.iter().any(|&t| t != NO_PARENT && t >= d.nnz_kkt) {
                return Err(PatternError::RowIndex);
            }
        }
        for (i, (&k, &slot)) in self.iperm.iter().zip(self.diag_map).enumerate() {
            // a factored index has its diagonal; an eliminated one has none
            if (k == NO_PARENT) != (slot == NO_PARENT) || (k == NO_PARENT && i < base) {
                return Err(PatternError::Mismatch);
            }
        }
        let l = CscRef {
            nrows: nk,
            ncols: nk,
            colptr: self.l_colptr,
            rowval: self.l_rowval,
            nzval: self.l_rowval,
        };
        l.check()?;
        for (j, (&p, w)) in self.etree.iter().zip(self.l_colptr.windows(2)).enumerate() {
            if p != NO_PARENT && (p <= j || p >= nk) {
                return Err(PatternError::Mismatch);
            }
            let col = self
                .l_rowval
                .get(w[0]..w[1])
                .ok_or(PatternError::ColumnPointers)?;
            if col.first().is_some_and(|&r| r <= j) {
                return Err(PatternError::NotUpperTriangular);
            }
        }
        if !self.l_snode.is_empty() && self.l_snode.len() != nk {
            return Err(PatternError::Length);
        }
        for (j, &e) in self.l_snode.iter().enumerate() {
            if e <= j || e > nk {
                return Err(PatternError::Mismatch);
            }
            if e > j + 1
                && (self.l_snode.get(j + 1) != Some(&e)
                    || !supernode_link(self.l_colptr, self.l_rowval, j))
            {
                return Err(PatternError::Mismatch);
            }
        }
        let lr = CscRef {
            nrows: nk,
            ncols: nk,
            colptr: self.lrow_ptr,
            rowval: self.lrow_col,
            nzval: self.lrow_col,
        };
        lr.check()?;
        for (k, w) in self.lrow_ptr.windows(2).enumerate() {
            let (Some(cols), Some(poss)) =
                (self.lrow_col.get(w[0]..w[1]), self.lrow_pos.get(w[0]..w[1]))
            else {
                return Err(PatternError::ColumnPointers);
            };
            for (&j, &pos) in cols.iter().zip(poss) {
                let (Some(&c0), Some(&c1)) = (self.l_colptr.get(j), self.l_colptr.get(j + 1))
                else {
                    return Err(PatternError::Mismatch);
                };
                if j >= k || pos < c0 || pos >= c1 || self.l_rowval.get(pos) != Some(&k) {
                    return Err(PatternError::Mismatch);
                }
            }
        }
        Ok(())
    }
}

/// True when column `j` of the factor pattern is row `j + 1` followed by
/// exactly the rows of column `j + 1`, so the two columns share one
/// supernode.
fn supernode_link(l_colptr: &[usize], l_rowval: &[usize], j: usize) -> bool {
    let (Some(&a), Some(&b), Some(&c)) =
        (l_colptr.get(j), l_colptr.get(j + 1), l_colptr.get(j + 2))
    else {
        return false;
    };
    match (l_rowval.get(a..b), l_rowval.get(b..c)) {
        (Some(this), Some(next)) => this.split_first() == Some((&(j + 1), next)),
        _ => false,
    }
}

/// Fundamental supernodes of a factor pattern (column pointers and sorted
/// row indices): `snode[j]` receives the end (exclusive) of the supernode
/// holding column `j`, a maximal run of columns in which each column is the
/// next one plus that column's own row.
pub fn fundamental_supernodes(l_colptr: &[usize], l_rowval: &[usize], snode: &mut [usize]) {
    let nk = snode.len();
    let mut end = nk;
    for (j, s) in snode.iter_mut().enumerate().rev() {
        if j + 1 < nk && !supernode_link(l_colptr, l_rowval, j) {
            end = j + 1;
        }
        *s = end;
    }
}

/// Multiply-adds of one numeric factorization with the factor column
/// pointers `l_colptr` (a column with `c` entries costs `c (c + 1) / 2`).
pub fn factor_multiply_adds(l_colptr: &[usize]) -> usize {
    l_colptr
        .windows(2)
        .map(|w| {
            let c = w[1].saturating_sub(w[0]);
            c * (c + 1) / 2
        })
        .sum()
}

/// Smallest factorization (multiply-adds) that walks its supernodes as
/// blocks. Below it the per-entry lookups and the short blocks cost as much
/// as they save or more; measured in instructions per solve with blocks of
/// four columns: `three_link_arm` (21 k multiply-adds) 3.4% and
/// `obstacle_avoidance` (26 k) 0.7% slower blocked, `target_tracking`
/// (88 k) and the race (161 k) within 0.1%, `los_racing` (499 k) 5.9%
/// faster (on top of the conic solver's regularization retries; before
/// them the race was 1.5% and `target_tracking` 1.1% faster blocked).
pub const MIN_BLOCKED_MULTIPLY_ADDS: usize = 50_000;

/// Whether a factor with these column pointers is worth walking by
/// supernodes (see [`MIN_BLOCKED_MULTIPLY_ADDS`]); when not, the pattern's
/// `l_snode` is left empty.
pub fn blocks_pay(l_colptr: &[usize]) -> bool {
    factor_multiply_adds(l_colptr) >= MIN_BLOCKED_MULTIPLY_ADDS
}
