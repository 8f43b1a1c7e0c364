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
