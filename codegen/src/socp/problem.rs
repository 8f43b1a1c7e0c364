//! The owned conic problem.

use solver_core::conic::{CscRef, Problem};

/// An owned sparse matrix in compressed sparse column form (0-based).
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Csc {
    /// Number of rows.
    pub nrows: usize,
    /// Number of columns.
    pub ncols: usize,
    /// Column pointers, `ncols + 1` entries.
    pub colptr: Vec<usize>,
    /// Row indices, strictly increasing within each column.
    pub rowval: Vec<usize>,
    /// Values.
    pub nzval: Vec<f64>,
}

impl Csc {
    /// An `nrows x ncols` matrix with no stored entries.
    pub fn zeros(nrows: usize, ncols: usize) -> Self {
        Csc {
            nrows,
            ncols,
            colptr: vec![0; ncols + 1],
            rowval: Vec::new(),
            nzval: Vec::new(),
        }
    }

    /// Builds a matrix from `(row, col, value)` triplets; duplicates are
    /// summed, explicit zeros are kept (they are structural), out-of-range
    /// triplets are dropped.
    pub fn from_triplets(nrows: usize, ncols: usize, triplets: &[(usize, usize, f64)]) -> Self {
        let mut t: Vec<(usize, usize, f64)> = triplets
            .iter()
            .copied()
            .filter(|&(r, c, _)| r < nrows && c < ncols)
            .collect();
        t.sort_by(|a, b| (a.1, a.0).cmp(&(b.1, b.0)));
        let mut colptr = vec![0usize; ncols + 1];
        let mut rowval = Vec::with_capacity(t.len());
        let mut nzval: Vec<f64> = Vec::with_capacity(t.len());
        let mut last: Option<(usize, usize)> = None;
        for (r, c, v) in t {
            if last == Some((r, c)) {
                if let Some(x) = nzval.last_mut() {
                    *x += v;
                }
                continue;
            }
            last = Some((r, c));
            rowval.push(r);
            nzval.push(v);
            colptr[c + 1] += 1;
        }
        for j in 0..ncols {
            colptr[j + 1] += colptr[j];
        }
        Csc {
            nrows,
            ncols,
            colptr,
            rowval,
            nzval,
        }
    }

    /// Builds a matrix from a dense row-major array, storing the nonzeros.
    pub fn from_dense(nrows: usize, ncols: usize, rows: &[f64]) -> Self {
        let mut t = Vec::new();
        for i in 0..nrows {
            for j in 0..ncols {
                let v = rows[i * ncols + j];
                if v != 0.0 {
                    t.push((i, j, v));
                }
            }
        }
        Csc::from_triplets(nrows, ncols, &t)
    }

    /// Number of stored entries.
    pub fn nnz(&self) -> usize {
        self.rowval.len()
    }

    /// Borrowed view for the runtime.
    pub fn as_ref(&self) -> CscRef<'_, f64> {
        CscRef {
            nrows: self.nrows,
            ncols: self.ncols,
            colptr: &self.colptr,
            rowval: &self.rowval,
            nzval: &self.nzval,
        }
    }
}

/// A conic program in standard form
///
/// ```text
/// minimize 1/2 x'Px + c'x  subject to  Ax = b,  Gx <=_K h,
/// K = R_+^l x Q^{q_1} x ... x Q^{q_k}
/// ```
///
/// with `P` given by its upper triangle (absent for an LP).
#[derive(Clone, Debug, PartialEq, Default)]
pub struct SocpProblem {
    /// Number of variables.
    pub n: usize,
    /// Number of conic rows (rows of `G`).
    pub m: usize,
    /// Number of equality rows (rows of `A`).
    pub p: usize,
    /// Nonnegative-orthant rows (the first `l` rows of `G`).
    pub l: usize,
    /// Second-order cone sizes, in row order after the orthant.
    pub q: Vec<usize>,
    /// Upper triangle of `P` (`n x n`), `None` for an LP.
    pub p_upper: Option<Csc>,
    /// Linear cost.
    pub c: Vec<f64>,
    /// Equality matrix `A` (`p x n`).
    pub a: Csc,
    /// Equality right-hand side.
    pub b: Vec<f64>,
    /// Conic matrix `G` (`m x n`).
    pub g: Csc,
    /// Conic right-hand side.
    pub h: Vec<f64>,
}

impl SocpProblem {
    /// Borrowed view for the runtime.
    pub fn as_problem(&self) -> Problem<'_, f64> {
        Problem {
            p_upper: self.p_upper.as_ref().map(Csc::as_ref),
            c: &self.c,
            a: self.a.as_ref(),
            b: &self.b,
            g: self.g.as_ref(),
            h: &self.h,
        }
    }
}
