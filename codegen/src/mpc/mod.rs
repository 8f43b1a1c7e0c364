//! Linear MPC problems (box-constrained linear-quadratic optimal control)
//! and the emitter of crates that solve them with the stage-wise Riccati
//! interior-point method `solver_core::lqip`.
//!
//! The problem file (JSON, `*.mpc.json`) holds the structure only; `x_0`
//! and the linear costs (the reference) are runtime data of the solver:
//!
//! ```json
//! { "name": "linear_mpc_riccati", "horizon": 20,
//!   "a": [[...], ...], "b": [[...], ...],
//!   "q": [[...], ...], "q_terminal": [[...], ...], "r": [[...], ...],
//!   "x_lower": [-5.0, null, ...], "x_upper": [...],
//!   "u_lower": [...], "u_upper": [...] }
//! ```
//!
//! `horizon` is the number of state knots `N` (`N - 1` inputs), `a` is
//! `nx x nx`, `b` is `nx x nu`, `q`, `q_terminal` (optional, default `q`)
//! and `r` are symmetric, and a `null` bound is absent. Weights may
//! instead be given as diagonals `q_diag`, `q_terminal_diag`, `r_diag`.

mod emit;
mod products;

pub mod cli;

pub use emit::{emit_crate, emit_lib, structural_hash};

use serde::Deserialize;
use serde_json::Value;

/// A checked linear MPC problem.
#[derive(Clone, Debug, PartialEq)]
pub struct MpcProblem {
    /// Crate name (a Rust identifier).
    pub name: String,
    /// State knots `N` (at least 2).
    pub horizon: usize,
    /// `A`, `nx x nx`.
    pub a: Vec<Vec<f64>>,
    /// `B`, `nx x nu`.
    pub b: Vec<Vec<f64>>,
    /// Stage state weight.
    pub q: Vec<Vec<f64>>,
    /// Terminal state weight.
    pub q_terminal: Vec<Vec<f64>>,
    /// Input weight.
    pub r: Vec<Vec<f64>>,
    /// State lower bounds (`None`: absent).
    pub x_lower: Vec<Option<f64>>,
    /// State upper bounds.
    pub x_upper: Vec<Option<f64>>,
    /// Input lower bounds.
    pub u_lower: Vec<Option<f64>>,
    /// Input upper bounds.
    pub u_upper: Vec<Option<f64>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct Raw {
    name: String,
    horizon: usize,
    a: Vec<Vec<f64>>,
    b: Vec<Vec<f64>>,
    q: Option<Vec<Vec<f64>>>,
    q_diag: Option<Vec<f64>>,
    q_terminal: Option<Vec<Vec<f64>>>,
    q_terminal_diag: Option<Vec<f64>>,
    r: Option<Vec<Vec<f64>>>,
    r_diag: Option<Vec<f64>>,
    x_lower: Option<Vec<Option<f64>>>,
    x_upper: Option<Vec<Option<f64>>>,
    u_lower: Option<Vec<Option<f64>>>,
    u_upper: Option<Vec<Option<f64>>>,
}

fn diag(d: &[f64]) -> Vec<Vec<f64>> {
    (0..d.len())
        .map(|i| {
            (0..d.len())
                .map(|j| if i == j { d[i] } else { 0.0 })
                .collect()
        })
        .collect()
}

fn weight(
    full: Option<Vec<Vec<f64>>>,
    diagonal: Option<Vec<f64>>,
    field: &str,
) -> Result<Option<Vec<Vec<f64>>>, String> {
    match (full, diagonal) {
        (Some(_), Some(_)) => Err(format!("`{field}` and `{field}_diag` are both given")),
        (Some(m), None) => Ok(Some(m)),
        (None, Some(d)) => Ok(Some(diag(&d))),
        (None, None) => Ok(None),
    }
}

fn check_matrix(m: &[Vec<f64>], rows: usize, cols: usize, field: &str) -> Result<(), String> {
    if m.len() != rows || m.iter().any(|r| r.len() != cols) {
        return Err(format!("`{field}` must be {rows} x {cols}"));
    }
    if m.iter().flatten().any(|v| !v.is_finite()) {
        return Err(format!("`{field}` has a value that is not finite"));
    }
    Ok(())
}

fn check_symmetric(m: &[Vec<f64>], field: &str) -> Result<(), String> {
    for (i, row) in m.iter().enumerate() {
        for (j, v) in row.iter().enumerate() {
            if *v != m[j][i] {
                return Err(format!("`{field}` is not symmetric (entry {i}, {j})"));
            }
        }
    }
    Ok(())
}

fn check_bounds(
    lower: &[Option<f64>],
    upper: &[Option<f64>],
    n: usize,
    field: &str,
) -> Result<(), String> {
    if lower.len() != n || upper.len() != n {
        return Err(format!(
            "`{field}_lower` and `{field}_upper` need {n} entries"
        ));
    }
    for (i, (l, u)) in lower.iter().zip(upper).enumerate() {
        if l.is_some_and(|v| !v.is_finite()) || u.is_some_and(|v| !v.is_finite()) {
            return Err(format!("`{field}` bound {i} is not finite (use null)"));
        }
        if let (Some(l), Some(u)) = (l, u)
            && l > u
        {
            return Err(format!("`{field}` bound {i}: lower {l} above upper {u}"));
        }
    }
    Ok(())
}

impl MpcProblem {
    /// Reads and checks a problem from its JSON text.
    ///
    /// # Errors
    /// A message naming the field that is missing, malformed or
    /// inconsistent.
    pub fn from_json_str(text: &str) -> Result<Self, String> {
        let value: Value = serde_json::from_str(text).map_err(|e| format!("not JSON: {e}"))?;
        let raw: Raw = serde_json::from_value(value).map_err(|e| e.to_string())?;
        let valid_name = raw
            .name
            .chars()
            .next()
            .is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
            && raw
                .name
                .chars()
                .all(|c| c.is_ascii_alphanumeric() || c == '_');
        if !valid_name {
            return Err(format!("`name` {:?} is not a Rust identifier", raw.name));
        }
        if raw.horizon < 2 {
            return Err("`horizon` must be at least 2 (state knots)".into());
        }
        let nx = raw.a.len();
        let nu = raw.b.first().map_or(0, Vec::len);
        if nx == 0 || nu == 0 {
            return Err("`a` and `b` must have at least one row and column".into());
        }
        check_matrix(&raw.a, nx, nx, "a")?;
        check_matrix(&raw.b, nx, nu, "b")?;
        let q = weight(raw.q, raw.q_diag, "q")?.ok_or("`q` (or `q_diag`) is missing")?;
        let q_terminal =
            weight(raw.q_terminal, raw.q_terminal_diag, "q_terminal")?.unwrap_or(q.clone());
        let r = weight(raw.r, raw.r_diag, "r")?.ok_or("`r` (or `r_diag`) is missing")?;
        check_matrix(&q, nx, nx, "q")?;
        check_matrix(&q_terminal, nx, nx, "q_terminal")?;
        check_matrix(&r, nu, nu, "r")?;
        check_symmetric(&q, "q")?;
        check_symmetric(&q_terminal, "q_terminal")?;
        check_symmetric(&r, "r")?;
        let x_lower = raw.x_lower.unwrap_or(vec![None; nx]);
        let x_upper = raw.x_upper.unwrap_or(vec![None; nx]);
        let u_lower = raw.u_lower.unwrap_or(vec![None; nu]);
        let u_upper = raw.u_upper.unwrap_or(vec![None; nu]);
        check_bounds(&x_lower, &x_upper, nx, "x")?;
        check_bounds(&u_lower, &u_upper, nu, "u")?;
        Ok(MpcProblem {
            name: raw.name,
            horizon: raw.horizon,
            a: raw.a,
            b: raw.b,
            q,
            q_terminal,
            r,
            x_lower,
            x_upper,
            u_lower,
            u_upper,
        })
    }

    /// Number of states.
    pub fn nx(&self) -> usize {
        self.a.len()
    }

    /// Number of inputs.
    pub fn nu(&self) -> usize {
        self.b.first().map_or(0, Vec::len)
    }
}
