//! Problem families a control engineer meets, each deterministic from a seed
//! and available at three sizes (small, medium, large: about 50-150, 500 and
//! 2500-3000 variables):
//!
//! * [`mpc`]: linear MPC of the Crazyflie quadrotor about hover, box
//!   constraints on every input and state (a QP);
//! * [`pdg`]: 3-DoF powered-descent guidance with thrust-magnitude,
//!   thrust-pointing and glide-slope cones and a minimum-fuel objective (an
//!   SOCP with a small quadratic regularization);
//! * [`portfolio`]: factor-model portfolio optimization, budget equality,
//!   long-only (a QP);
//! * [`lp`]: a transportation problem (an LP).

pub mod lp;
pub mod mpc;
pub mod pdg;
pub mod portfolio;
pub mod random;
mod rng;

pub use rng::SplitMix64;

use codegen::socp::{Csc, SocpProblem};

/// Instance size within a family.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Size {
    /// About 50-150 variables.
    Small,
    /// About 500 variables.
    Medium,
    /// About 2500-3000 variables.
    Large,
}

impl Size {
    /// The three sizes, smallest first.
    pub const ALL: [Size; 3] = [Size::Small, Size::Medium, Size::Large];

    /// Suffix used in instance names (`s`, `m`, `l`).
    pub fn suffix(self) -> &'static str {
        match self {
            Size::Small => "s",
            Size::Medium => "m",
            Size::Large => "l",
        }
    }
}

/// Every family at every size, named `<family>_<s|m|l>` (`mpc_s`, ...,
/// `lp_l`), built from fixed seeds.
pub fn all() -> Vec<(String, SocpProblem)> {
    let mut out = Vec::new();
    for size in Size::ALL {
        out.push((format!("mpc_{}", size.suffix()), mpc::instance(size)));
    }
    for size in Size::ALL {
        out.push((format!("pdg_{}", size.suffix()), pdg::instance(size)));
    }
    for size in Size::ALL {
        out.push((
            format!("portfolio_{}", size.suffix()),
            portfolio::instance(size),
        ));
    }
    for size in Size::ALL {
        out.push((format!("lp_{}", size.suffix()), lp::instance(size)));
    }
    out
}

/// The instance called `name` in [`all`], if any.
pub fn by_name(name: &str) -> Option<SocpProblem> {
    let (family, suffix) = name.rsplit_once('_')?;
    let size = Size::ALL.into_iter().find(|s| s.suffix() == suffix)?;
    match family {
        "mpc" => Some(mpc::instance(size)),
        "pdg" => Some(pdg::instance(size)),
        "portfolio" => Some(portfolio::instance(size)),
        "lp" => Some(lp::instance(size)),
        _ => None,
    }
}

/// Rows of a constraint matrix collected one at a time, with their
/// right-hand sides.
#[derive(Clone, Debug, Default)]
pub struct Rows {
    triplets: Vec<(usize, usize, f64)>,
    rhs: Vec<f64>,
}

impl Rows {
    /// No rows yet.
    pub fn new() -> Self {
        Rows::default()
    }

    /// Appends the row `sum coef * x[col] (=, <=) rhs`.
    pub fn push(&mut self, entries: &[(usize, f64)], rhs: f64) {
        let row = self.rhs.len();
        self.triplets
            .extend(entries.iter().map(|&(col, v)| (row, col, v)));
        self.rhs.push(rhs);
    }

    /// Number of rows so far.
    pub fn len(&self) -> usize {
        self.rhs.len()
    }

    /// True when no row was pushed.
    pub fn is_empty(&self) -> bool {
        self.rhs.is_empty()
    }

    /// Appends all rows of `other` below these.
    pub fn append(&mut self, other: Rows) {
        let offset = self.rhs.len();
        self.triplets.extend(
            other
                .triplets
                .into_iter()
                .map(|(r, c, v)| (r + offset, c, v)),
        );
        self.rhs.extend(other.rhs);
    }

    /// The matrix (with `ncols` columns) and the right-hand side.
    pub fn finish(self, ncols: usize) -> (Csc, Vec<f64>) {
        (
            Csc::from_triplets(self.rhs.len(), ncols, &self.triplets),
            self.rhs,
        )
    }
}

/// Assembles a problem from its parts: `p_upper` holds upper-triangle
/// triplets of `P` (empty for an LP), `eq` the rows of `Ax = b`, `orthant`
/// the nonnegative rows of `Gx <= h` and `cones` one block of rows per
/// second-order cone (its size is its row count).
pub fn assemble(
    n: usize,
    p_upper: &[(usize, usize, f64)],
    c: Vec<f64>,
    eq: Rows,
    orthant: Rows,
    cones: Vec<Rows>,
) -> SocpProblem {
    let l = orthant.len();
    let mut g_rows = orthant;
    let mut q = Vec::with_capacity(cones.len());
    for rows in cones {
        q.push(rows.len());
        g_rows.append(rows);
    }
    let (a, b) = eq.finish(n);
    let (g, h) = g_rows.finish(n);
    let p_upper = if p_upper.is_empty() {
        None
    } else {
        Some(Csc::from_triplets(n, n, p_upper))
    };
    SocpProblem {
        n,
        m: g.nrows,
        p: a.nrows,
        l,
        q,
        p_upper,
        c,
        a,
        b,
        g,
        h,
    }
}
