//! `trajopt::problem! { ... }`: the macro front door of the problem
//! language. The body is exactly the text of a `.traj` file; the expansion
//! is a module named after the problem holding the same model code that
//! `trajgen generate` writes into a crate's `model.rs` (the calling crate
//! depends on `solver-core`).
//!
//! ```ignore
//! trajopt::problem! {
//!     problem slide;
//!     state p: [2] { initial: [0, 10], final: [10, 5] }
//!     state v { initial: 0 }
//!     control theta { bounds: 0 ..= 1.75 }
//!     time { final: minimize, bounds: 0 ..= 2 }
//!     dynamics {
//!         d/dt p = [v * sin(theta), -v * cos(theta)];
//!         d/dt v = 9.81 * cos(theta);
//!     }
//! }
//! // slide::dynamics(&x, &u, s, &slide::Params::DEFAULT, &mut f);
//! ```
//!
//! Errors are reported as `compile_error!` at the offending tokens, next to
//! an empty module of the problem's name.
#![forbid(unsafe_code)]

use proc_macro::TokenStream;

/// Expands a problem description into its model module.
#[proc_macro]
pub fn problem(input: TokenStream) -> TokenStream {
    codegen::problem::expand_macro(input.into()).into()
}
