//! Errors of the conic front end: file syntax, field contents, structure.

use solver_core::conic::PatternError;

/// Why a conic problem was rejected. Every message names the offending
/// field (for example `G.rowval[17]`) and says what is wrong with it.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum SocpError {
    /// The text is not valid JSON.
    #[error("JSON syntax error at line {line}, column {column}: {message}")]
    Syntax {
        /// Line of the error, 1-based.
        line: usize,
        /// Column of the error, 1-based (in characters).
        column: usize,
        /// What the parser expected.
        message: String,
    },
    /// A field is missing, has the wrong type, size or contents.
    #[error("field `{field}`: {message}")]
    Field {
        /// Path of the field, such as `P.colptr[3]` or `h`.
        field: String,
        /// What is wrong with it.
        message: String,
    },
    /// The computed KKT pattern failed its self-check (an internal defect).
    #[error("the KKT pattern failed its self-check: {0:?}")]
    Pattern(PatternError),
    /// The fill-reducing ordering failed or returned an invalid permutation.
    #[error("fill-reducing ordering failed: {0}")]
    Ordering(String),
}

impl SocpError {
    /// A [`SocpError::Field`] from a path and a message.
    pub fn field(field: impl Into<String>, message: impl Into<String>) -> Self {
        SocpError::Field {
            field: field.into(),
            message: message.into(),
        }
    }
}
