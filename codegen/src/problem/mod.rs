//! The trajectory-optimization problem language and its symbolic engine.
//!
//! Pipeline: tokens ([`parse`]) -> syntax tree ([`ast`]) -> checked
//! [`spec::Spec`] (names resolved, shapes checked, expressions built into the
//! hash-consed [`dag::Dag`], all errors gathered) -> [`lower::Model`]
//! (time dilation, CTCS integral states, Bolza to Mayer, constraint classes)
//! -> [`emit`] (differentiation, sparse Jacobians, straight-line Rust through
//! `quote` and `prettyplease`). [`interp`] evaluates the same DAG over any
//! scalar, for verification with dual numbers.
//!
//! Two front doors share everything: [`parse_file`] / [`parse_str`] for
//! `.traj` files, and [`expand_macro`] for the `trajopt::problem!` macro.
//!
//! # The language
//!
//! A description reads like the mathematics (the grammar is in [`parse`];
//! `generated/problems/quadrotor_racing.traj` is the full 6-DoF race):
//!
//! ```
//! let text = r#"
//! problem slide;
//! settings { nodes: 10, discretization: foh }      // every setting has a default
//! const g = 9.81;
//! param target: [2] = [10, 5];                      // runtime parameter (also arrays: [[3]; 10])
//! state p: [2] { bounds: 0 ..= 10, initial: [0, 10], final: free([10, 5]) }
//! state v { bounds: 0 ..= 10, initial: 0, final: free }
//! control theta { bounds: 0 ..= 1.75, guess: keyframes { 0: 0.1, N - 1: 1.75 } }
//! time { final: minimize, bounds: 0 ..= 2, guess: 2 }   // or `final: 3.0`, `final: free`
//! let speed = v;                                   // named subexpression
//! dynamics {
//!     d/dt p = [speed * sin(theta), -speed * cos(theta)];
//!     d/dt v = g * cos(theta);
//! }
//! constraint arrive final: p == target;             // boundary constraint, affine: kept exactly
//! constraint floor ctcs: p[1] >= 0;                 // continuous in time via an integral state
//! constraint slow at [2, 4..=6]: norm2([v, theta]) <= 9, convex;
//! minimize 0.01 * integral(theta^2);
//! "#;
//! let spec = codegen::problem::parse_str(text, "slide.traj").map_err(|e| e.to_string())?;
//! let model = codegen::problem::lower::lower(&spec);
//! assert_eq!((model.nx, model.nu), (5, 1)); // p, v, the CTCS state, the running cost
//! # Ok::<(), String>(())
//! ```
//!
//! * Shapes: numbers, vectors `[n]`, matrices `[m, n]` (literals
//!   `[[1, 2], [3, 4]]`); `*` is the matrix-vector or matrix product, or
//!   element-wise on equal shapes; numbers broadcast.
//! * Functions: `sin cos tan asin acos atan atan2 sqrt exp ln abs min max`
//!   (element-wise), `dot cross norm1 norm2 norm_inf sum sumsq`, `diag eye
//!   zeros ones transpose`, quaternions (scalar first) `qdcm(q)` (body to
//!   inertial), `qmul(p, q)`, `omega(w)` (`q' = 1/2 omega(w) q`), `skew(v)`;
//!   indexing and slicing `x[0]`, `x[1..3]`, `M[i, j]`, `M[i]`; `pi`, `N`.
//! * Boundary values: a value (fixed), `free`, `free(guess)`, `minimize`,
//!   `maximize`. Guesses: a value or `keyframes { node: value, ... }`
//!   (piecewise linear; keyframes may name parameter elements).
//! * Constraints: `at [nodes and ranges]`, `at all`, `initial`, `final`,
//!   `ctcs` or `ctcs(group)`; `constraint name[i in array] ...` runs over a
//!   parameter array (node lists may use `i`), emitted as a loop, never as
//!   copies. Classes are inferred (affine and norm cones of affine maps are
//!   convex, norm cones of nonlinear maps convex-over-nonlinear, the rest
//!   nonconvex); a `convex` tag on anything else is an error.
//! * Objectives: weighted sums of `time`, `final(state)` and
//!   `integral(expr)`, after `minimize` or `maximize`.

pub mod ast;
pub mod cli;
pub mod dag;
pub mod diag;
pub mod emit;
pub mod interp;
pub mod lower;
pub mod parse;
pub mod spec;

use diag::{Diagnostic, Diagnostics};
use proc_macro2::TokenStream;
use std::path::Path;
use std::str::FromStr;

/// A problem file that failed to load, with every located error rendered.
#[derive(Debug)]
pub struct FileError {
    /// The errors.
    pub diagnostics: Diagnostics,
    /// `file:line:col: error: ...` messages with source excerpts.
    pub rendered: String,
}

impl std::fmt::Display for FileError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.rendered)
    }
}

impl std::error::Error for FileError {}

/// Parses and checks problem tokens (both front doors end here).
///
/// # Errors
/// Every syntax error (one per item) or, when the syntax is valid, every
/// semantic error found in one pass.
pub fn check_tokens(tokens: TokenStream) -> Result<spec::Spec, Diagnostics> {
    let ast = parse::parse_tokens(tokens)
        .map_err(|es| Diagnostics(es.into_iter().map(Diagnostic::from).collect()))?;
    spec::check(&ast).map_err(Diagnostics)
}

/// Parses and checks problem text; `file_name` is used in messages.
///
/// # Errors
/// A [`FileError`] with `file:line:col` messages.
pub fn parse_str(text: &str, file_name: &str) -> Result<spec::Spec, FileError> {
    let tokens = TokenStream::from_str(text).map_err(|e| {
        let d = Diagnostics(vec![Diagnostic::new(
            e.span(),
            format!("cannot tokenize: {e}"),
        )]);
        FileError {
            rendered: d.render(file_name, text),
            diagnostics: d,
        }
    })?;
    check_tokens(tokens).map_err(|d| FileError {
        rendered: d.render(file_name, text),
        diagnostics: d,
    })
}

/// Reads, parses and checks a problem file.
///
/// # Errors
/// A [`FileError`] for an unreadable or invalid file.
pub fn parse_file(path: &Path) -> Result<spec::Spec, FileError> {
    let name = path.display().to_string();
    let text = std::fs::read_to_string(path).map_err(|e| FileError {
        diagnostics: Diagnostics(Vec::new()),
        rendered: format!("{name}: error: cannot read: {e}\n"),
    })?;
    parse_str(&text, &name)
}

/// The macro front door: problem tokens to the tokens of a module named
/// after the problem, or `compile_error!` at every error span plus an empty
/// stub module so that uses of it do not add follow-on errors.
pub fn expand_macro(tokens: TokenStream) -> TokenStream {
    match check_tokens(tokens.clone()) {
        Ok(spec) => {
            let model = lower::lower(&spec);
            let body = emit::model_tokens(&model);
            let name = proc_macro2::Ident::new(&spec.name, proc_macro2::Span::call_site());
            quote::quote! {
                #[doc = "Generated trajectory-optimization model (see `trajopt::problem!`)."]
                pub mod #name { #body }
            }
        }
        Err(d) => {
            let err = d.to_syn().to_compile_error();
            let stub = stub_name(tokens)
                .map(|n| quote::quote! { #[allow(dead_code)] pub mod #n {} })
                .unwrap_or_default();
            quote::quote! { #err #stub }
        }
    }
}

fn stub_name(tokens: TokenStream) -> Option<proc_macro2::Ident> {
    let mut it = tokens.into_iter();
    match (it.next(), it.next()) {
        (Some(proc_macro2::TokenTree::Ident(kw)), Some(proc_macro2::TokenTree::Ident(n)))
            if kw == "problem" =>
        {
            Some(n)
        }
        _ => None,
    }
}
