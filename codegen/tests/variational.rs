//! The straight-line variational product is emitted for a model within
//! `emit::MAX_VARIATIONAL_TERMS` multiply-adds (and the generated `Eval`
//! overrides the runtime's loop with it) and left out past it.

use codegen::problem::{emit, lower, parse_str};
use codegen::scvx::solver_source;

/// `d/dt x = m * x + a` with `n` states and a dense runtime matrix `m`:
/// `Phi`, `Bm`, `Bp` and `S` are dense, `3 n^3 + n^2 + 2 n` multiply-adds.
fn dense(n: usize) -> lower::Model {
    let rows: Vec<String> = (0..n)
        .map(|i| {
            let r: Vec<String> = (0..n).map(|j| format!("{}", (i + 2 * j) % 5)).collect();
            format!("[{}]", r.join(", "))
        })
        .collect();
    let text = format!(
        "problem dense;
settings {{ nodes: 5 }}
param m: [{n}, {n}] = [{}];
state x: [{n}] {{ bounds: -1 ..= 1, initial: free, final: free }}
control a: [{n}] {{ bounds: -1 ..= 1 }}
time {{ final: minimize, bounds: 0 ..= 10, guess: 5 }}
dynamics {{
    d/dt x = m * x + a;
}}
",
        rows.join(", ")
    );
    let spec = parse_str(&text, "dense.traj").unwrap_or_else(|e| panic!("{e}"));
    lower::lower(&spec)
}

#[test]
fn the_product_is_emitted_within_the_bound_and_left_out_past_it() {
    // 3120 multiply-adds at n = 10, 4136 at n = 11
    assert_eq!(emit::MAX_VARIATIONAL_TERMS, 4096);
    for (n, within) in [(3, true), (10, true), (11, false)] {
        let model = dense(n);
        assert_eq!(emit::has_variational_product(&model), within, "n = {n}");
        let text = emit::model_tokens(&model).to_string();
        let solver = solver_source(&model).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(text.contains("pub fn variational"), within, "n = {n}");
        assert_eq!(solver.contains("model::variational("), within, "n = {n}");
    }
}
