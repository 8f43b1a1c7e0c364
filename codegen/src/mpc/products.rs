//! Emitter of the `solver_core::lqip::Dynamics` implementation of a fixed
//! model: every product with `A` and `B` written over their nonzeros, with
//! the values as literals. Products of vectors are unrolled; products of
//! matrices unroll over the nonzeros and loop over the other dimension
//! (bounded code size: one term per nonzero and output row).

use super::MpcProblem;
use super::emit::real;
use crate::socp::Scalar;
use proc_macro2::{Literal, TokenStream};
use quote::quote;

/// `sum_t c_t x_t` over `(c_t, x_t)` with the ones written as additions
/// and the negative coefficients as subtractions; `0.0` when empty.
fn combination(terms: &[(f64, TokenStream)], scalar: Scalar) -> TokenStream {
    let mut out = TokenStream::new();
    for (n, (c, x)) in terms.iter().enumerate() {
        let magnitude = c.abs();
        let product = if magnitude == 1.0 {
            x.clone()
        } else {
            let m = real(magnitude, scalar);
            quote!(#m * #x)
        };
        out = match (n, *c < 0.0) {
            (0, false) => product,
            (0, true) => quote!(-#product),
            (_, false) => quote!(#out + #product),
            (_, true) => quote!(#out - #product),
        };
    }
    if out.is_empty() {
        let zero = real(0.0, scalar);
        quote!(#zero)
    } else {
        out
    }
}

fn idx(i: usize) -> Literal {
    Literal::usize_unsuffixed(i)
}

/// Nonzeros of row `i` of `m` as `(column, value)`.
fn row_nonzeros(m: &[Vec<f64>], i: usize) -> Vec<(usize, f64)> {
    m[i].iter()
        .enumerate()
        .filter(|(_, v)| **v != 0.0)
        .map(|(j, v)| (j, *v))
        .collect()
}

/// Nonzeros of column `j` of `m` as `(row, value)`.
fn column_nonzeros(m: &[Vec<f64>], j: usize) -> Vec<(usize, f64)> {
    m.iter()
        .enumerate()
        .filter(|(_, row)| row[j] != 0.0)
        .map(|(i, row)| (i, row[j]))
        .collect()
}

/// `sum_k m_kj operand(k)` over the nonzeros of column `j` of `m`.
fn column_combination(
    m: &[Vec<f64>],
    j: usize,
    scalar: Scalar,
    operand: impl Fn(Literal) -> TokenStream,
) -> TokenStream {
    let terms: Vec<(f64, TokenStream)> = column_nonzeros(m, j)
        .into_iter()
        .map(|(k, w)| (w, operand(idx(k))))
        .collect();
    combination(&terms, scalar)
}

/// `[sum_j m_ij v[j] for each row i]` (`transposed`: `m'v`).
fn matrix_vector(m: &[Vec<f64>], transposed: bool, v: &TokenStream, scalar: Scalar) -> TokenStream {
    let (rows, cols) = (m.len(), m.first().map_or(0, Vec::len));
    let n_out = if transposed { cols } else { rows };
    let items = (0..n_out).map(|o| {
        let nz = if transposed {
            column_nonzeros(m, o)
        } else {
            row_nonzeros(m, o)
        };
        let terms: Vec<(f64, TokenStream)> = nz
            .into_iter()
            .map(|(j, c)| {
                let j = idx(j);
                (c, quote!(#v[#j]))
            })
            .collect();
        combination(&terms, scalar)
    });
    quote!([#(#items),*])
}

/// The struct `FixedDynamics` and its `Dynamics` implementation.
pub fn emit_dynamics(p: &MpcProblem, scalar: Scalar) -> TokenStream {
    let (a, b) = (&p.a, &p.b);
    let nx = p.nx();
    let nu = p.nu();
    let x = quote!(x);
    let v = quote!(v);
    let u = quote!(u);
    let a_x = matrix_vector(a, false, &x, scalar);
    let at_x = matrix_vector(a, true, &v, scalar);
    let b_u = matrix_vector(b, false, &u, scalar);
    let bt_x = matrix_vector(b, true, &v, scalar);
    // B'M: row c is sum_k B_kc M[k], looped over the columns
    let bt_m = (0..nu).map(|c| {
        let e = column_combination(b, c, scalar, |k| quote!(m[#k][j]));
        let c = idx(c);
        quote!(out[#c][j] = #e;)
    });
    // M B for an NU x NX M: looped over the rows of M
    let m_b_row = (0..nu).map(|d| column_combination(b, d, scalar, |k| quote!(m_row[#k])));
    // A'SA: (S A)' = A'S by rows (S symmetric), transposed to S A, then
    // A'(S A) by rows
    let ats = (0..nx).map(|j| {
        let e = column_combination(a, j, scalar, |l| quote!(s[#l][i]));
        let j = idx(j);
        quote!(ats[#j][i] = #e;)
    });
    let atsa = (0..nx).map(|i| {
        let e = column_combination(a, i, scalar, |k| quote!(sa[#k][j]));
        let i = idx(i);
        quote!(out[#i][j] = #e;)
    });
    let zero = real(0.0, scalar);
    quote! {
        /// The products with [`A`] and [`B`] over their nonzeros, the
        /// values written into the code. [`Dynamics::prepare`] accepts a
        /// model only if its `A` and `B` are exactly [`A`] and [`B`].
        #[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
        pub struct FixedDynamics;
        #[allow(clippy::needless_range_loop)]
        impl Dynamics<Real, NX, NU> for FixedDynamics {
            fn prepare(&mut self, model: &Model<Real, NX, NU>) -> bool {
                model.a == A && model.b == B
            }
            #[inline(always)]
            fn a_x(&self, x: &[Real; NX]) -> [Real; NX] {
                #a_x
            }
            #[inline(always)]
            fn at_x(&self, v: &[Real; NX]) -> [Real; NX] {
                #at_x
            }
            #[inline(always)]
            fn b_u(&self, u: &[Real; NU]) -> [Real; NX] {
                #b_u
            }
            #[inline(always)]
            fn bt_x(&self, v: &[Real; NX]) -> [Real; NU] {
                #bt_x
            }
            #[inline(always)]
            fn bt_m(&self, m: &[[Real; NX]; NX]) -> [[Real; NX]; NU] {
                let mut out = [[#zero; NX]; NU];
                for j in 0..NX {
                    #(#bt_m)*
                }
                out
            }
            #[inline(always)]
            fn m_b(&self, m: &[[Real; NX]; NU]) -> [[Real; NU]; NU] {
                let mut out = [[#zero; NU]; NU];
                for (out_row, m_row) in out.iter_mut().zip(m) {
                    *out_row = [#(#m_b_row),*];
                }
                out
            }
            #[inline(always)]
            fn at_s_a(&self, s: &[[Real; NX]; NX], out: &mut [[Real; NX]; NX]) {
                let mut ats = [[#zero; NX]; NX];
                for i in 0..NX {
                    #(#ats)*
                }
                let mut sa = [[#zero; NX]; NX];
                for (i, row) in ats.iter().enumerate() {
                    for (j, v) in row.iter().enumerate() {
                        sa[j][i] = *v;
                    }
                }
                for j in 0..NX {
                    #(#atsa)*
                }
            }
        }
    }
}
