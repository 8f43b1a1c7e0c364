//! Located error messages.

use proc_macro2::Span;
use std::fmt::Write;

/// One error at a source location.
#[derive(Debug, Clone)]
pub struct Diagnostic {
    /// Where.
    pub span: Span,
    /// What.
    pub message: String,
}

impl Diagnostic {
    /// A new error.
    pub fn new(span: Span, message: impl Into<String>) -> Self {
        Self {
            span,
            message: message.into(),
        }
    }

    /// 1-based line and column of the start of the span.
    pub fn line_col(&self) -> (usize, usize) {
        let lc = self.span.start();
        (lc.line, lc.column + 1)
    }

    /// `file:line:col: error: message`, then the source line and a caret
    /// under the offending text.
    pub fn render(&self, file: &str, source: &str) -> String {
        let (line, col) = self.line_col();
        let mut out = format!("{file}:{line}:{col}: error: {}\n", self.message);
        if let Some(text) = source.lines().nth(line.saturating_sub(1)) {
            let end = self.span.end();
            let width = if end.line == line && end.column + 1 > col {
                end.column + 1 - col
            } else {
                1
            };
            let num = line.to_string();
            let pad = " ".repeat(num.len());
            let _ = writeln!(out, "{pad} |");
            let _ = writeln!(out, "{num} | {text}");
            let lead: String = text
                .chars()
                .take(col - 1)
                .map(|c| if c == '\t' { '\t' } else { ' ' })
                .collect();
            let _ = writeln!(out, "{pad} | {lead}{}", "^".repeat(width.max(1)));
        }
        out
    }
}

impl From<syn::Error> for Diagnostic {
    fn from(e: syn::Error) -> Self {
        Diagnostic::new(e.span(), e.to_string())
    }
}

/// Errors of a whole problem, in source order.
#[derive(Debug, Clone)]
pub struct Diagnostics(pub Vec<Diagnostic>);

impl Diagnostics {
    /// All messages rendered against the source text.
    pub fn render(&self, file: &str, source: &str) -> String {
        self.0.iter().map(|d| d.render(file, source)).collect()
    }

    /// All errors as one `syn::Error` (for `compile_error!`).
    pub fn to_syn(&self) -> syn::Error {
        let mut it = self.0.iter();
        let mut err = match it.next() {
            Some(d) => syn::Error::new(d.span, &d.message),
            None => syn::Error::new(Span::call_site(), "invalid problem"),
        };
        for d in it {
            err.combine(syn::Error::new(d.span, &d.message));
        }
        err
    }
}
