//! The owned conic problem.

use super::error::SocpError;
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
        t.sort_by_key(|a| (a.1, a.0));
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

impl Csc {
    /// Checks the shape (`nrows x ncols`), the column pointers and the row
    /// indices (in range, strictly increasing within each column); with
    /// `upper`, also that no entry lies below the diagonal. `name` prefixes
    /// the field paths in the error.
    ///
    /// # Errors
    /// A [`SocpError::Field`] naming the first offending entry.
    pub fn check_structure(
        &self,
        name: &str,
        nrows: usize,
        ncols: usize,
        upper: bool,
    ) -> Result<(), SocpError> {
        if self.nrows != nrows || self.ncols != ncols {
            return Err(SocpError::field(
                name,
                format!(
                    "expected a {nrows} x {ncols} matrix, found {} x {}",
                    self.nrows, self.ncols
                ),
            ));
        }
        if ncols.checked_add(1) != Some(self.colptr.len()) {
            return Err(SocpError::field(
                format!("{name}.colptr"),
                format!(
                    "expected {ncols} + 1 entries (columns + 1), found {}",
                    self.colptr.len()
                ),
            ));
        }
        if self.nzval.len() != self.rowval.len() {
            return Err(SocpError::field(
                format!("{name}.nzval"),
                format!(
                    "expected {} entries (one per row index), found {}",
                    self.rowval.len(),
                    self.nzval.len()
                ),
            ));
        }
        if self.colptr.first() != Some(&0) {
            return Err(SocpError::field(format!("{name}.colptr[0]"), "must be 0"));
        }
        let nnz = self.rowval.len();
        for j in 0..ncols {
            let (a, b) = (self.colptr[j], self.colptr[j + 1]);
            if b < a {
                return Err(SocpError::field(
                    format!("{name}.colptr[{}]", j + 1),
                    format!("column pointers decrease ({a} then {b})"),
                ));
            }
            if b > nnz {
                return Err(SocpError::field(
                    format!("{name}.colptr[{}]", j + 1),
                    format!("value {b} exceeds the number of row indices {nnz}"),
                ));
            }
            let mut prev: Option<usize> = None;
            for t in a..b {
                let r = self.rowval[t];
                let field = || format!("{name}.rowval[{t}]");
                if r >= nrows {
                    return Err(SocpError::field(
                        field(),
                        format!("row index {r} out of range 0..{nrows}"),
                    ));
                }
                if let Some(p) = prev {
                    if p == r {
                        return Err(SocpError::field(
                            field(),
                            format!("duplicate entry ({r}, {j})"),
                        ));
                    }
                    if p > r {
                        return Err(SocpError::field(
                            field(),
                            format!("row indices of column {j} are not sorted ({p} before {r})"),
                        ));
                    }
                }
                if upper && r > j {
                    return Err(SocpError::field(
                        field(),
                        format!(
                            "entry ({r}, {j}) is below the diagonal; give the upper triangle only"
                        ),
                    ));
                }
                prev = Some(r);
            }
        }
        if self.colptr.last() != Some(&nnz) {
            return Err(SocpError::field(
                format!("{name}.colptr[{ncols}]"),
                format!(
                    "must equal the number of row indices {nnz}, found {}",
                    self.colptr.last().copied().unwrap_or(0)
                ),
            ));
        }
        Ok(())
    }
}

fn check_finite(name: &str, v: &[f64]) -> Result<(), SocpError> {
    match v.iter().position(|x| !x.is_finite()) {
        Some(i) => Err(SocpError::field(
            format!("{name}[{i}]"),
            format!("value {} is not finite", v[i]),
        )),
        None => Ok(()),
    }
}

fn check_len(name: &str, v: &[f64], len: usize) -> Result<(), SocpError> {
    if v.len() == len {
        Ok(())
    } else {
        Err(SocpError::field(
            name,
            format!("expected {len} entries, found {}", v.len()),
        ))
    }
}

impl SocpProblem {
    /// Checks every size and sparsity structure: vector lengths, matrix
    /// shapes, CSC validity, `P` upper triangular, `l + sum(q) == m`, no
    /// cone of size 0, `n >= 1`. Values are not inspected (see
    /// [`SocpProblem::check_values`]).
    ///
    /// # Errors
    /// A [`SocpError::Field`] naming the first offending field.
    pub fn check_structure(&self) -> Result<(), SocpError> {
        if self.n == 0 {
            return Err(SocpError::field("n", "must be at least 1"));
        }
        if let Some(i) = self.q.iter().position(|&q| q == 0) {
            return Err(SocpError::field(format!("q[{i}]"), "cone size 0"));
        }
        let soc_rows = self
            .q
            .iter()
            .try_fold(0usize, |acc, &q| acc.checked_add(q))
            .ok_or_else(|| SocpError::field("q", "cone sizes overflow"))?;
        if self.l.checked_add(soc_rows) != Some(self.m) {
            return Err(SocpError::field(
                "q",
                format!(
                    "l + sum(q) = {} + {soc_rows} does not equal m = {}",
                    self.l, self.m
                ),
            ));
        }
        check_len("c", &self.c, self.n)?;
        check_len("b", &self.b, self.p)?;
        check_len("h", &self.h, self.m)?;
        if let Some(p) = &self.p_upper {
            p.check_structure("P", self.n, self.n, true)?;
        }
        self.a.check_structure("A", self.p, self.n, false)?;
        self.g.check_structure("G", self.m, self.n, false)?;
        Ok(())
    }

    /// Checks that every value (matrix entries and vectors) is finite.
    ///
    /// # Errors
    /// A [`SocpError::Field`] naming the first non-finite entry.
    pub fn check_values(&self) -> Result<(), SocpError> {
        if let Some(p) = &self.p_upper {
            check_finite("P.nzval", &p.nzval)?;
        }
        check_finite("c", &self.c)?;
        check_finite("A.nzval", &self.a.nzval)?;
        check_finite("b", &self.b)?;
        check_finite("G.nzval", &self.g.nzval)?;
        check_finite("h", &self.h)?;
        Ok(())
    }

    /// True when `other` has the same dimensions, cones and sparsity
    /// (values may differ).
    pub fn same_structure(&self, other: &SocpProblem) -> bool {
        let pat = |a: &Csc, b: &Csc| {
            a.nrows == b.nrows && a.ncols == b.ncols && a.colptr == b.colptr && a.rowval == b.rowval
        };
        self.n == other.n
            && self.m == other.m
            && self.p == other.p
            && self.l == other.l
            && self.q == other.q
            && match (&self.p_upper, &other.p_upper) {
                (None, None) => true,
                (Some(a), Some(b)) => pat(a, b),
                _ => false,
            }
            && pat(&self.a, &other.a)
            && pat(&self.g, &other.g)
            && self.c.len() == other.c.len()
            && self.b.len() == other.b.len()
            && self.h.len() == other.h.len()
    }
}
