//! A transportation LP: ship from `S` sources with supplies `s_i` to `T`
//! sinks with demands `d_j` at unit costs `c_ij` (distances between random
//! points in the unit square, plus one):
//!
//! ```text
//! minimize   sum c_ij x_ij
//! subject to sum_i x_ij = d_j,  sum_j x_ij <= s_i,  x >= 0
//! ```
//!
//! Total demand is 80 % of total supply, so the problem is feasible and
//! bounded. Variables `x_ij` at index `i T + j`.

use super::{Rows, Size, SplitMix64, assemble};
use codegen::socp::SocpProblem;

/// Sources and sinks of each size: 64, 500 and 3000 variables.
pub fn dims(size: Size) -> (usize, usize) {
    match size {
        Size::Small => (8, 8),
        Size::Medium => (20, 25),
        Size::Large => (50, 60),
    }
}

/// The family instance of `size`.
pub fn instance(size: Size) -> SocpProblem {
    let (sources, sinks) = dims(size);
    transport(sources, sinks, 11 + (sources * sinks) as u64)
}

/// A random transportation problem.
pub fn transport(sources: usize, sinks: usize, seed: u64) -> SocpProblem {
    let mut rng = SplitMix64::new(seed);
    let n = sources * sinks;
    let src: Vec<(f64, f64)> = (0..sources)
        .map(|_| (rng.uniform(), rng.uniform()))
        .collect();
    let dst: Vec<(f64, f64)> = (0..sinks).map(|_| (rng.uniform(), rng.uniform())).collect();
    let supply: Vec<f64> = (0..sources).map(|_| rng.range(10.0, 20.0)).collect();
    let weights: Vec<f64> = (0..sinks).map(|_| rng.range(1.0, 2.0)).collect();
    let total_supply: f64 = supply.iter().sum();
    let total_weight: f64 = weights.iter().sum();
    let demand: Vec<f64> = weights
        .iter()
        .map(|w| 0.8 * total_supply * w / total_weight)
        .collect();

    let mut c = vec![0.0; n];
    for (i, a) in src.iter().enumerate() {
        for (j, b) in dst.iter().enumerate() {
            c[i * sinks + j] = 1.0 + ((a.0 - b.0).powi(2) + (a.1 - b.1).powi(2)).sqrt();
        }
    }

    let mut eq = Rows::new();
    for (j, &d) in demand.iter().enumerate() {
        let row: Vec<(usize, f64)> = (0..sources).map(|i| (i * sinks + j, 1.0)).collect();
        eq.push(&row, d);
    }
    let mut orthant = Rows::new();
    for (i, &s) in supply.iter().enumerate() {
        let row: Vec<(usize, f64)> = (0..sinks).map(|j| (i * sinks + j, 1.0)).collect();
        orthant.push(&row, s);
    }
    for k in 0..n {
        orthant.push(&[(k, -1.0)], 0.0);
    }

    assemble(n, &[], c, eq, orthant, Vec::new())
}
