//! Factor-model portfolio optimization (the OSQP benchmark form):
//!
//! ```text
//! minimize   x'Dx + y'y - mu'x / gamma
//! subject to y = F'x,  1'x = 1,  x >= 0
//! ```
//!
//! with `n` assets `x`, `k` factors `y`, diagonal idiosyncratic risk `D`, a
//! sparse factor loading `F` and risk aversion `gamma = 1`. Variables
//! `[x (n), y (k)]`.

use super::{Rows, Size, SplitMix64, assemble};
use codegen::socp::SocpProblem;

/// Assets, factors and loading density of each size: 55, 525 and 2600
/// variables.
pub fn dims(size: Size) -> (usize, usize, f64) {
    match size {
        Size::Small => (50, 5, 0.5),
        Size::Medium => (500, 25, 0.2),
        Size::Large => (2500, 100, 0.05),
    }
}

/// The family instance of `size`.
pub fn instance(size: Size) -> SocpProblem {
    let (assets, factors, density) = dims(size);
    portfolio(assets, factors, density, 7 + assets as u64)
}

/// A random instance with `assets` assets, `factors` factors and loading
/// density `density`.
pub fn portfolio(assets: usize, factors: usize, density: f64, seed: u64) -> SocpProblem {
    let mut rng = SplitMix64::new(seed);
    let n = assets + factors;
    let gamma = 1.0;
    let mut p_upper = Vec::with_capacity(n);
    let mut c = vec![0.0; n];
    let scale = (factors as f64).sqrt();
    for (i, ci) in c.iter_mut().enumerate().take(assets) {
        let d = rng.range(0.0, scale);
        p_upper.push((i, i, 2.0 * d));
        *ci = -rng.normal() / gamma;
    }
    for j in 0..factors {
        p_upper.push((assets + j, assets + j, 2.0));
    }

    // y_j - sum_i F_ij x_i = 0, then the budget.
    let mut eq = Rows::new();
    for j in 0..factors {
        let mut row = vec![(assets + j, 1.0)];
        for i in 0..assets {
            if rng.uniform() < density {
                row.push((i, -rng.normal()));
            }
        }
        eq.push(&row, 0.0);
    }
    let budget: Vec<(usize, f64)> = (0..assets).map(|i| (i, 1.0)).collect();
    eq.push(&budget, 1.0);

    let mut orthant = Rows::new();
    for i in 0..assets {
        orthant.push(&[(i, -1.0)], 0.0);
    }

    assemble(n, &p_upper, c, eq, orthant, Vec::new())
}
