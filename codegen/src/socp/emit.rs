//! Emitter of a standalone `#![no_std]` conic solver crate for one sparsity
//! pattern: the KKT analysis and the problem structure as `const` arrays,
//! the problem's values as default data, and a `Solver` struct that holds
//! all storage in fixed-size arrays.
//!
//! The code is built with `quote` and formatted with `prettyplease`; the
//! output depends only on the problem and the options, so regeneration is
//! byte-identical.

use super::analysis::{KktAnalysis, analyze};
use super::error::SocpError;
use super::problem::{Csc, SocpProblem};
use proc_macro2::{Literal, TokenStream};
use quote::{format_ident, quote};
use solver_core::conic::{NO_PARENT, Settings};
use std::path::{Component, Path, PathBuf};

/// Version of the generator, written in every generated header.
pub const GENERATOR_VERSION: &str = env!("CARGO_PKG_VERSION");

/// Scalar type of a generated crate.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, clap::ValueEnum)]
pub enum Scalar {
    /// Double precision (default).
    #[default]
    #[value(name = "f64")]
    F64,
    /// Single precision, for FPUs without double precision, with the
    /// runtime's single-precision settings.
    #[value(name = "f32")]
    F32,
}

impl Scalar {
    /// The Rust type name.
    pub fn as_str(self) -> &'static str {
        match self {
            Scalar::F64 => "f64",
            Scalar::F32 => "f32",
        }
    }

    fn bytes(self) -> usize {
        match self {
            Scalar::F64 => 8,
            Scalar::F32 => 4,
        }
    }
}

/// What the emitter needs besides the problem.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct EmitOptions {
    /// Crate name (ASCII letters, digits, `_` and `-`, not starting with a digit).
    pub name: String,
    /// Scalar type.
    pub scalar: Scalar,
    /// File name of the problem file, recorded in the header.
    pub input_name: String,
    /// Path of `solver-core` written in `Cargo.toml`, relative to the crate.
    pub solver_core_path: String,
}

/// One file of a generated crate.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct CrateFile {
    /// Path relative to the crate root.
    pub path: PathBuf,
    /// Full contents.
    pub contents: String,
}

/// 64-bit FNV-1a, used for the structural hash.
struct Fnv(u64);

impl Fnv {
    fn new() -> Self {
        Fnv(0xcbf2_9ce4_8422_2325)
    }
    fn bytes(&mut self, b: &[u8]) {
        for &x in b {
            self.0 ^= u64::from(x);
            self.0 = self.0.wrapping_mul(0x0100_0000_01b3);
        }
    }
    fn usize(&mut self, v: usize) {
        self.bytes(&(v as u64).to_le_bytes());
    }
    fn slice(&mut self, tag: &str, v: &[usize]) {
        self.bytes(tag.as_bytes());
        self.usize(v.len());
        for &x in v {
            self.usize(x);
        }
    }
}

/// Hash of everything structural (sizes, cones, sparsity of `P`, `A`, `G`
/// and the KKT ordering), not of the values: two problems with the same
/// hash share a generated crate's pattern.
pub fn structural_hash(problem: &SocpProblem, analysis: &KktAnalysis) -> u64 {
    let mut h = Fnv::new();
    h.bytes(b"trajgen-socp-structure-v1");
    for v in [problem.n, problem.m, problem.p, problem.l] {
        h.usize(v);
    }
    h.slice("q", &problem.q);
    match &problem.p_upper {
        Some(p) => {
            h.slice("P.colptr", &p.colptr);
            h.slice("P.rowval", &p.rowval);
        }
        None => h.bytes(b"no P"),
    }
    h.slice("A.colptr", &problem.a.colptr);
    h.slice("A.rowval", &problem.a.rowval);
    h.slice("G.colptr", &problem.g.colptr);
    h.slice("G.rowval", &problem.g.rowval);
    h.slice("perm", analysis.pattern().perm);
    h.0
}

/// An array expression of index literals, with [`NO_PARENT`] written as the
/// path `NO_PARENT` (the target's `usize::MAX`, 32 bits wide on many
/// microcontrollers) so that the tables compile on every target. The
/// emitted code must have `NO_PARENT` in scope.
pub fn index_array(v: &[usize]) -> TokenStream {
    usize_array(v)
}

fn usize_array(v: &[usize]) -> TokenStream {
    let items = v.iter().map(|&x| {
        if x == NO_PARENT {
            // the target's `usize::MAX`, which may be 32 bits wide
            quote!(NO_PARENT)
        } else {
            let lit = Literal::usize_unsuffixed(x);
            quote!(#lit)
        }
    });
    quote!([#(#items),*])
}

/// A float literal that reads back to exactly `x` in the given scalar
/// (shortest round-trip form, exponent notation for small and large
/// magnitudes).
fn real_literal(x: f64, scalar: Scalar, field: &str) -> Result<TokenStream, SocpError> {
    let text = match scalar {
        Scalar::F64 => format!("{x:?}"),
        Scalar::F32 => format!("{:?}", x as f32),
    };
    let body = text.strip_prefix('-').unwrap_or(&text);
    if !body
        .bytes()
        .all(|b| b.is_ascii_digit() || b"e.-".contains(&b))
    {
        return Err(SocpError::field(
            field,
            format!("value {x} is not finite in {}", scalar.as_str()),
        ));
    }
    let lit: Literal = body
        .parse()
        .map_err(|_| SocpError::field(field, format!("cannot print value {x}")))?;
    Ok(if body.len() < text.len() {
        quote!(-#lit)
    } else {
        quote!(#lit)
    })
}

fn real_array(v: &[f64], scalar: Scalar, field: &str) -> Result<TokenStream, SocpError> {
    let items = v
        .iter()
        .enumerate()
        .map(|(i, &x)| real_literal(x, scalar, &format!("{field}[{i}]")))
        .collect::<Result<Vec<_>, _>>()?;
    Ok(quote!([#(#items),*]))
}

/// The settings literal of the runtime defaults for the scalar (the
/// destructuring is exhaustive, so a new setting fails to compile here).
fn settings_literal(scalar: Scalar) -> Result<TokenStream, SocpError> {
    let s: Settings<f64> = match scalar {
        Scalar::F64 => Settings::default(),
        Scalar::F32 => {
            let s = Settings::<f32>::single_precision();
            let f = |x: f32| f64::from(x);
            Settings {
                max_iter: s.max_iter,
                max_step_fraction: f(s.max_step_fraction),
                tol_gap_abs: f(s.tol_gap_abs),
                tol_gap_rel: f(s.tol_gap_rel),
                tol_feas: f(s.tol_feas),
                tol_infeas_abs: f(s.tol_infeas_abs),
                tol_infeas_rel: f(s.tol_infeas_rel),
                tol_ktratio: f(s.tol_ktratio),
                reduced_tol_gap_abs: f(s.reduced_tol_gap_abs),
                reduced_tol_gap_rel: f(s.reduced_tol_gap_rel),
                reduced_tol_feas: f(s.reduced_tol_feas),
                reduced_tol_infeas_abs: f(s.reduced_tol_infeas_abs),
                reduced_tol_infeas_rel: f(s.reduced_tol_infeas_rel),
                reduced_tol_ktratio: f(s.reduced_tol_ktratio),
                equilibrate_enable: s.equilibrate_enable,
                equilibrate_max_iter: s.equilibrate_max_iter,
                equilibrate_min_scaling: f(s.equilibrate_min_scaling),
                equilibrate_max_scaling: f(s.equilibrate_max_scaling),
                equilibrate_rhs: s.equilibrate_rhs,
                static_regularization_constant: f(s.static_regularization_constant),
                static_regularization_proportional: f(s.static_regularization_proportional),
                dynamic_regularization_eps: f(s.dynamic_regularization_eps),
                dynamic_regularization_delta: f(s.dynamic_regularization_delta),
                iterative_refinement_enable: s.iterative_refinement_enable,
                iterative_refinement_reltol: f(s.iterative_refinement_reltol),
                iterative_refinement_abstol: f(s.iterative_refinement_abstol),
                iterative_refinement_max_iter: s.iterative_refinement_max_iter,
                iterative_refinement_stop_ratio: f(s.iterative_refinement_stop_ratio),
            }
        }
    };
    let Settings {
        max_iter,
        max_step_fraction,
        tol_gap_abs,
        tol_gap_rel,
        tol_feas,
        tol_infeas_abs,
        tol_infeas_rel,
        tol_ktratio,
        reduced_tol_gap_abs,
        reduced_tol_gap_rel,
        reduced_tol_feas,
        reduced_tol_infeas_abs,
        reduced_tol_infeas_rel,
        reduced_tol_ktratio,
        equilibrate_enable,
        equilibrate_max_iter,
        equilibrate_min_scaling,
        equilibrate_max_scaling,
        equilibrate_rhs,
        static_regularization_constant,
        static_regularization_proportional,
        dynamic_regularization_eps,
        dynamic_regularization_delta,
        iterative_refinement_enable,
        iterative_refinement_reltol,
        iterative_refinement_abstol,
        iterative_refinement_max_iter,
        iterative_refinement_stop_ratio,
    } = s;
    let r = |x: f64| real_literal(x, scalar, "settings");
    let u = Literal::usize_unsuffixed;
    let max_iter = u(max_iter);
    let equilibrate_max_iter = u(equilibrate_max_iter);
    let iterative_refinement_max_iter = u(iterative_refinement_max_iter);
    let max_step_fraction = r(max_step_fraction)?;
    let tol_gap_abs = r(tol_gap_abs)?;
    let tol_gap_rel = r(tol_gap_rel)?;
    let tol_feas = r(tol_feas)?;
    let tol_infeas_abs = r(tol_infeas_abs)?;
    let tol_infeas_rel = r(tol_infeas_rel)?;
    let tol_ktratio = r(tol_ktratio)?;
    let reduced_tol_gap_abs = r(reduced_tol_gap_abs)?;
    let reduced_tol_gap_rel = r(reduced_tol_gap_rel)?;
    let reduced_tol_feas = r(reduced_tol_feas)?;
    let reduced_tol_infeas_abs = r(reduced_tol_infeas_abs)?;
    let reduced_tol_infeas_rel = r(reduced_tol_infeas_rel)?;
    let reduced_tol_ktratio = r(reduced_tol_ktratio)?;
    let equilibrate_min_scaling = r(equilibrate_min_scaling)?;
    let equilibrate_max_scaling = r(equilibrate_max_scaling)?;
    let static_regularization_constant = r(static_regularization_constant)?;
    let static_regularization_proportional = r(static_regularization_proportional)?;
    let dynamic_regularization_eps = r(dynamic_regularization_eps)?;
    let dynamic_regularization_delta = r(dynamic_regularization_delta)?;
    let iterative_refinement_reltol = r(iterative_refinement_reltol)?;
    let iterative_refinement_abstol = r(iterative_refinement_abstol)?;
    let iterative_refinement_stop_ratio = r(iterative_refinement_stop_ratio)?;
    Ok(quote! {
        Settings {
            max_iter: #max_iter,
            max_step_fraction: #max_step_fraction,
            tol_gap_abs: #tol_gap_abs,
            tol_gap_rel: #tol_gap_rel,
            tol_feas: #tol_feas,
            tol_infeas_abs: #tol_infeas_abs,
            tol_infeas_rel: #tol_infeas_rel,
            tol_ktratio: #tol_ktratio,
            reduced_tol_gap_abs: #reduced_tol_gap_abs,
            reduced_tol_gap_rel: #reduced_tol_gap_rel,
            reduced_tol_feas: #reduced_tol_feas,
            reduced_tol_infeas_abs: #reduced_tol_infeas_abs,
            reduced_tol_infeas_rel: #reduced_tol_infeas_rel,
            reduced_tol_ktratio: #reduced_tol_ktratio,
            equilibrate_enable: #equilibrate_enable,
            equilibrate_max_iter: #equilibrate_max_iter,
            equilibrate_min_scaling: #equilibrate_min_scaling,
            equilibrate_max_scaling: #equilibrate_max_scaling,
            equilibrate_rhs: #equilibrate_rhs,
            static_regularization_constant: #static_regularization_constant,
            static_regularization_proportional: #static_regularization_proportional,
            dynamic_regularization_eps: #dynamic_regularization_eps,
            dynamic_regularization_delta: #dynamic_regularization_delta,
            iterative_refinement_enable: #iterative_refinement_enable,
            iterative_refinement_reltol: #iterative_refinement_reltol,
            iterative_refinement_abstol: #iterative_refinement_abstol,
            iterative_refinement_max_iter: #iterative_refinement_max_iter,
            iterative_refinement_stop_ratio: #iterative_refinement_stop_ratio,
        }
    })
}

fn check_name(name: &str) -> Result<(), SocpError> {
    let ok = !name.is_empty()
        && name
            .bytes()
            .all(|b| b.is_ascii_alphanumeric() || b == b'_' || b == b'-')
        && !name.starts_with(|c: char| c.is_ascii_digit() || c == '-');
    if ok {
        Ok(())
    } else {
        Err(SocpError::field(
            "name",
            format!(
                "`{name}` is not a valid crate name (ASCII letters, digits, `_`, `-`; not starting with a digit)"
            ),
        ))
    }
}

/// The `trajgen` command line recorded in the generated files.
fn command_line(options: &EmitOptions) -> String {
    format!(
        "trajgen socp generate --input {} --name {} --scalar {}",
        options.input_name,
        options.name,
        options.scalar.as_str()
    )
}

/// Bytes of the generated `Solver` on a 64-bit host (the crate asserts the
/// same count through `STORAGE_BYTES` in its tests).
pub fn storage_bytes(analysis: &KktAnalysis, scalar: Scalar) -> usize {
    let d = analysis.dims();
    let floats = d.nnz_p + d.n + d.nnz_a + d.p + d.nnz_g + d.m // data
        + d.workspace_len()
        + d.n + d.p + 2 * d.m; // x, y, z, s
    let settings = match scalar {
        Scalar::F64 => (
            std::mem::size_of::<Settings<f64>>(),
            std::mem::align_of::<Settings<f64>>(),
        ),
        Scalar::F32 => (
            std::mem::size_of::<Settings<f32>>(),
            std::mem::align_of::<Settings<f32>>(),
        ),
    };
    let align = settings.1.max(scalar.bytes());
    (floats * scalar.bytes() + settings.0).div_ceil(align) * align
}

/// The formatted `src/lib.rs` of the generated crate.
///
/// # Errors
/// A [`SocpError::Field`] for a bad crate name or a value that the scalar
/// cannot represent.
pub fn emit_lib(
    problem: &SocpProblem,
    analysis: &KktAnalysis,
    options: &EmitOptions,
) -> Result<String, SocpError> {
    check_name(&options.name)?;
    let scalar = options.scalar;
    let pat = analysis.pattern();
    let d = pat.dims;
    let hash = structural_hash(problem, analysis);
    let hash_text = format!("{hash:#018x}");
    let hash_lit: Literal = hash_text
        .parse()
        .map_err(|_| SocpError::Ordering("internal: hash literal".to_string()))?;
    let command = command_line(options);

    let header = [
        format!(" @generated by `{command}` (trajgen {GENERATOR_VERSION}). Do not edit."),
        String::new(),
        format!(
            " A fixed-pattern interior-point solver for one conic program ({} variables, {} equality rows, {} conic rows: {} orthant rows and {} second-order cones), structural hash `{hash_text}`.",
            d.n, d.p, d.m, d.l, d.num_soc
        ),
        String::new(),
        " ```text".to_string(),
        " minimize    1/2 x'Px + c'x".to_string(),
        " subject to  Ax  = b".to_string(),
        "             Gx <=_K h,   K = R_+^L x Q^SOC[0] x ... x Q^SOC[NUM_SOC-1]".to_string(),
        " ```".to_string(),
        String::new(),
        " All storage lives in [`Solver`] (fixed-size arrays, usable in a `static`);".to_string(),
        " the data values can be replaced (same sparsity) with the `set_*` methods.".to_string(),
    ];
    let header = header.iter().map(|line| quote!(#![doc = #line]));

    let real_ty = format_ident!("{}", scalar.as_str());
    let u = Literal::usize_unsuffixed;
    let (n, m, p, l, num_soc) = (u(d.n), u(d.m), u(d.p), u(d.l), u(d.num_soc));
    let (nnz_p, nnz_a, nnz_g, nnz_kkt, nnz_l) =
        (u(d.nnz_p), u(d.nnz_a), u(d.nnz_g), u(d.nnz_kkt), u(d.nnz_l));
    let nb = u(d.nb);
    let soc_off = u(pat.soc_map.len());

    let soc = usize_array(pat.soc);
    let perm = usize_array(pat.perm);
    let iperm = usize_array(pat.iperm);
    let etree = usize_array(pat.etree);
    let kkt_colptr = usize_array(pat.kkt_colptr);
    let kkt_rowval = usize_array(pat.kkt_rowval);
    let p_map = usize_array(pat.p_map);
    let a_map = usize_array(pat.a_map);
    let g_map = usize_array(pat.g_map);
    let diag_map = usize_array(pat.diag_map);
    let soc_map = usize_array(pat.soc_map);
    let l_colptr = usize_array(pat.l_colptr);
    let l_rowval = usize_array(pat.l_rowval);
    let lrow_ptr = usize_array(pat.lrow_ptr);
    let lrow_col = usize_array(pat.lrow_col);
    let lrow_pos = usize_array(pat.lrow_pos);
    let l_snode = usize_array(pat.l_snode);
    let snode_len = Literal::usize_unsuffixed(pat.l_snode.len());
    let bound_row = usize_array(pat.bound_row);
    let bound_col = usize_array(pat.bound_col);
    let bound_nz = usize_array(pat.bound_nz);

    let has_p = problem.p_upper.is_some();
    let empty_p = Csc::zeros(problem.n, problem.n);
    let pu = problem.p_upper.as_ref().unwrap_or(&empty_p);
    let p_colptr = usize_array(&pu.colptr);
    let p_rowval = usize_array(&pu.rowval);
    let a_colptr = usize_array(&problem.a.colptr);
    let a_rowval = usize_array(&problem.a.rowval);
    let g_colptr = usize_array(&problem.g.colptr);
    let g_rowval = usize_array(&problem.g.rowval);

    let p_values = real_array(&pu.nzval, scalar, "P.nzval")?;
    let c_values = real_array(&problem.c, scalar, "c")?;
    let a_values = real_array(&problem.a.nzval, scalar, "A.nzval")?;
    let b_values = real_array(&problem.b, scalar, "b")?;
    let g_values = real_array(&problem.g.nzval, scalar, "G.nzval")?;
    let h_values = real_array(&problem.h, scalar, "h")?;
    let settings = settings_literal(scalar)?;

    let p_upper = if has_p {
        quote! {
            Some(CscRef {
                nrows: N,
                ncols: N,
                colptr: &P_COLPTR,
                rowval: &P_ROWVAL,
                nzval: &self.p_values,
            })
        }
    } else {
        quote!(None)
    };

    let setters = [
        (
            "set_p_values",
            "p_values",
            "NNZ_P",
            "the stored entries of the upper triangle of `P` (CSC order)",
        ),
        ("set_c", "c", "N", "the linear cost `c`"),
        (
            "set_a_values",
            "a_values",
            "NNZ_A",
            "the stored entries of `A` (CSC order)",
        ),
        ("set_b", "b", "P", "the equality right-hand side `b`"),
        (
            "set_g_values",
            "g_values",
            "NNZ_G",
            "the stored entries of `G` (CSC order)",
        ),
        ("set_h", "h", "M", "the conic right-hand side `h`"),
    ]
    .map(|(fname, field, len, what)| {
        let fname = format_ident!("{fname}");
        let getter = format_ident!("{field}");
        let field = format_ident!("{field}");
        let len = format_ident!("{len}");
        let doc_set = format!(" Replaces {what}; the sparsity stays the generated one.");
        let doc_get = format!(" Current values of {what}.");
        quote! {
            #[doc = #doc_set]
            ///
            /// # Errors
            /// [`LengthError`] when `values` does not have exactly the
            /// generated number of entries; nothing is changed then.
            pub fn #fname(&mut self, values: &[Real]) -> Result<(), LengthError> {
                if values.len() != #len {
                    return Err(LengthError { expected: #len, found: values.len() });
                }
                for (dst, src) in self.#field.iter_mut().zip(values) {
                    *dst = *src;
                }
                Ok(())
            }

            #[doc = #doc_get]
            pub fn #getter(&self) -> &[Real] {
                &self.#field
            }
        }
    });

    let file = quote! {
        #(#header)*
        #![no_std]
        #![forbid(unsafe_code)]
        #![deny(missing_docs)]

        use ::solver_core::conic::{
            ConicDims, ConicObserver, CscRef, Info, KktPattern, NO_PARENT, NoObserver, Problem,
            Settings, SolutionMut,
        };

        /// The scalar of this crate.
        pub type Real = #real_ty;

        /// Structural hash of the problem (sizes, cones, sparsity, ordering).
        pub const STRUCTURAL_HASH: u64 = #hash_lit;
        /// Number of variables.
        pub const N: usize = #n;
        /// Number of equality rows (rows of `A`).
        pub const P: usize = #p;
        /// Number of conic rows (rows of `G`).
        pub const M: usize = #m;
        /// Number of nonnegative-orthant rows (the first `L` rows of `G`).
        pub const L: usize = #l;
        /// Number of second-order cones.
        pub const NUM_SOC: usize = #num_soc;
        /// Stored entries of the upper triangle of `P`.
        pub const NNZ_P: usize = #nnz_p;
        /// Stored entries of `A`.
        pub const NNZ_A: usize = #nnz_a;
        /// Stored entries of `G`.
        pub const NNZ_G: usize = #nnz_g;
        /// Stored entries of the upper triangle of the KKT matrix.
        pub const NNZ_KKT: usize = #nnz_kkt;
        /// Stored entries of the strictly lower factor `L`.
        pub const NNZ_L: usize = #nnz_l;
        /// Off-diagonal entries of the cones' `W'W` blocks.
        pub const SOC_OFFDIAG: usize = #soc_off;
        /// Bound rows (orthant rows with at most one entry) eliminated from
        /// the factored system.
        pub const NB: usize = #nb;
        /// Natural dimension `N + P + M` of the Newton system.
        pub const NATURAL_DIM: usize = N + P + M;
        /// Dimension of the factored KKT system, `NATURAL_DIM - NB`.
        pub const KKT_DIM: usize = NATURAL_DIM - NB;
        /// Whether the problem has a quadratic cost.
        pub const HAS_P: bool = #has_p;

        /// Dimensions and counts, as the runtime sees them.
        pub const DIMS: ConicDims = ConicDims {
            n: N,
            p: P,
            m: M,
            l: L,
            num_soc: NUM_SOC,
            nnz_p: NNZ_P,
            nnz_a: NNZ_A,
            nnz_g: NNZ_G,
            nnz_kkt: NNZ_KKT,
            nnz_l: NNZ_L,
            nb: NB,
        };
        /// Floats of solver workspace.
        pub const WORKSPACE_LEN: usize = DIMS.workspace_len();

        /// Second-order cone sizes, in row order.
        pub const SOC: [usize; NUM_SOC] = #soc;
        /// Permuted position to natural KKT index.
        pub const PERM: [usize; KKT_DIM] = #perm;
        /// Natural KKT index to permuted position ([`NO_PARENT`] for an
        /// eliminated bound row).
        pub const IPERM: [usize; NATURAL_DIM] = #iperm;
        /// Elimination tree ([`NO_PARENT`] at roots).
        pub const ETREE: [usize; KKT_DIM] = #etree;
        /// Column pointers of the permuted KKT upper triangle.
        pub const KKT_COLPTR: [usize; KKT_DIM + 1] = #kkt_colptr;
        /// Row indices of the permuted KKT upper triangle.
        pub const KKT_ROWVAL: [usize; NNZ_KKT] = #kkt_rowval;
        /// KKT slot of each stored entry of `P`.
        pub const P_MAP: [usize; NNZ_P] = #p_map;
        /// KKT slot of each stored entry of `A`.
        pub const A_MAP: [usize; NNZ_A] = #a_map;
        /// KKT slot of each stored entry of `G`.
        pub const G_MAP: [usize; NNZ_G] = #g_map;
        /// KKT slot of each diagonal entry, by natural index ([`NO_PARENT`]
        /// for an eliminated bound row).
        pub const DIAG_MAP: [usize; NATURAL_DIM] = #diag_map;
        /// KKT slots of the off-diagonal entries of each cone block.
        pub const SOC_MAP: [usize; SOC_OFFDIAG] = #soc_map;
        /// Column pointers of `L`.
        pub const L_COLPTR: [usize; KKT_DIM + 1] = #l_colptr;
        /// Row indices of `L`.
        pub const L_ROWVAL: [usize; NNZ_L] = #l_rowval;
        /// Row pointers of the row-wise index of `L`.
        pub const LROW_PTR: [usize; KKT_DIM + 1] = #lrow_ptr;
        /// Column of each entry of the row-wise index of `L`.
        pub const LROW_COL: [usize; NNZ_L] = #lrow_col;
        /// Position in `L_ROWVAL` of each entry of the row-wise index of `L`.
        pub const LROW_POS: [usize; NNZ_L] = #lrow_pos;
        /// End (exclusive) of the supernode of each column of `L`.
        pub const L_SNODE: [usize; #snode_len] = #l_snode;
        /// Eliminated bound rows (rows of `G`).
        pub const BOUND_ROW: [usize; NB] = #bound_row;
        /// Variable of each bound row ([`NO_PARENT`] for an empty row).
        pub const BOUND_COL: [usize; NB] = #bound_col;
        /// Position in the values of `G` of each bound row's entry.
        pub const BOUND_NZ: [usize; NB] = #bound_nz;

        /// Column pointers of the upper triangle of `P`.
        pub const P_COLPTR: [usize; N + 1] = #p_colptr;
        /// Row indices of the upper triangle of `P`.
        pub const P_ROWVAL: [usize; NNZ_P] = #p_rowval;
        /// Column pointers of `A`.
        pub const A_COLPTR: [usize; N + 1] = #a_colptr;
        /// Row indices of `A`.
        pub const A_ROWVAL: [usize; NNZ_A] = #a_rowval;
        /// Column pointers of `G`.
        pub const G_COLPTR: [usize; N + 1] = #g_colptr;
        /// Row indices of `G`.
        pub const G_ROWVAL: [usize; NNZ_G] = #g_rowval;

        /// Default values of the stored entries of `P`.
        pub const DEFAULT_P_VALUES: [Real; NNZ_P] = #p_values;
        /// Default linear cost.
        pub const DEFAULT_C: [Real; N] = #c_values;
        /// Default values of the stored entries of `A`.
        pub const DEFAULT_A_VALUES: [Real; NNZ_A] = #a_values;
        /// Default equality right-hand side.
        pub const DEFAULT_B: [Real; P] = #b_values;
        /// Default values of the stored entries of `G`.
        pub const DEFAULT_G_VALUES: [Real; NNZ_G] = #g_values;
        /// Default conic right-hand side.
        pub const DEFAULT_H: [Real; M] = #h_values;

        /// Default settings (the runtime's defaults for this scalar).
        pub const DEFAULT_SETTINGS: Settings<Real> = #settings;

        /// The static KKT pattern handed to the runtime.
        pub const PATTERN: KktPattern<'static> = KktPattern {
            dims: DIMS,
            soc: &SOC,
            perm: &PERM,
            iperm: &IPERM,
            etree: &ETREE,
            kkt_colptr: &KKT_COLPTR,
            kkt_rowval: &KKT_ROWVAL,
            p_map: &P_MAP,
            a_map: &A_MAP,
            g_map: &G_MAP,
            diag_map: &DIAG_MAP,
            soc_map: &SOC_MAP,
            l_colptr: &L_COLPTR,
            l_rowval: &L_ROWVAL,
            lrow_ptr: &LROW_PTR,
            lrow_col: &LROW_COL,
            lrow_pos: &LROW_POS,
            l_snode: &L_SNODE,
            bound_row: &BOUND_ROW,
            bound_col: &BOUND_COL,
            bound_nz: &BOUND_NZ,
        };

        const fn sum(v: &[usize]) -> usize {
            let mut total = 0;
            let mut i = 0;
            while i < v.len() {
                total += v[i];
                i += 1;
            }
            total
        }

        const _: () = assert!(L + sum(&SOC) == M, "cone sizes must add up to the conic rows");
        const _: () = assert!(KKT_COLPTR[KKT_DIM] == NNZ_KKT, "KKT column pointers");
        const _: () = assert!(L_COLPTR[KKT_DIM] == NNZ_L, "factor column pointers");
        const _: () = assert!(LROW_PTR[KKT_DIM] == NNZ_L, "factor row pointers");
        const _: () = assert!(P_COLPTR[N] == NNZ_P, "P column pointers");
        const _: () = assert!(A_COLPTR[N] == NNZ_A, "A column pointers");
        const _: () = assert!(G_COLPTR[N] == NNZ_G, "G column pointers");
        const _: () = assert!(
            WORKSPACE_LEN >= NNZ_KKT + NNZ_L + KKT_DIM,
            "workspace holds at least the KKT values and the factor"
        );

        /// A data slice of the wrong length was given to a setter.
        #[derive(Clone, Copy, Debug, PartialEq, Eq)]
        pub struct LengthError {
            /// Entries the generated pattern has.
            pub expected: usize,
            /// Entries given.
            pub found: usize,
        }

        impl core::fmt::Display for LengthError {
            fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
                write!(f, "expected {} values, found {}", self.expected, self.found)
            }
        }

        /// The solver with all of its storage: data values, settings,
        /// workspace and solution, in fixed-size arrays. Usable in a
        /// `static` (see [`Solver::new`]); [`STORAGE_BYTES`] bytes.
        #[derive(Clone, Debug)]
        pub struct Solver {
            p_values: [Real; NNZ_P],
            c: [Real; N],
            a_values: [Real; NNZ_A],
            b: [Real; P],
            g_values: [Real; NNZ_G],
            h: [Real; M],
            settings: Settings<Real>,
            work: [Real; WORKSPACE_LEN],
            x: [Real; N],
            y: [Real; P],
            z: [Real; M],
            s: [Real; M],
        }

        /// Size of [`Solver`] in bytes: all the memory a solve uses besides
        /// the stack frames of the runtime.
        pub const STORAGE_BYTES: usize = core::mem::size_of::<Solver>();

        impl Default for Solver {
            fn default() -> Self {
                Self::new()
            }
        }

        impl Solver {
            /// A solver holding the default data and settings.
            pub const fn new() -> Self {
                Solver {
                    p_values: DEFAULT_P_VALUES,
                    c: DEFAULT_C,
                    a_values: DEFAULT_A_VALUES,
                    b: DEFAULT_B,
                    g_values: DEFAULT_G_VALUES,
                    h: DEFAULT_H,
                    settings: DEFAULT_SETTINGS,
                    work: [0.0; WORKSPACE_LEN],
                    x: [0.0; N],
                    y: [0.0; P],
                    z: [0.0; M],
                    s: [0.0; M],
                }
            }

            #(#setters)*

            /// Settings used by the next solve.
            pub fn settings(&self) -> &Settings<Real> {
                &self.settings
            }

            /// Mutable settings.
            pub fn settings_mut(&mut self) -> &mut Settings<Real> {
                &mut self.settings
            }

            /// Solves with the current data and settings.
            pub fn solve(&mut self) -> Info<Real> {
                self.solve_with(&mut NoObserver)
            }

            /// Solves, reporting every iteration to `observer`.
            pub fn solve_with<O: ConicObserver<Real>>(&mut self, observer: &mut O) -> Info<Real> {
                let problem = Problem {
                    p_upper: #p_upper,
                    c: &self.c,
                    a: CscRef {
                        nrows: P,
                        ncols: N,
                        colptr: &A_COLPTR,
                        rowval: &A_ROWVAL,
                        nzval: &self.a_values,
                    },
                    b: &self.b,
                    g: CscRef {
                        nrows: M,
                        ncols: N,
                        colptr: &G_COLPTR,
                        rowval: &G_ROWVAL,
                        nzval: &self.g_values,
                    },
                    h: &self.h,
                };
                let mut out = SolutionMut {
                    x: &mut self.x,
                    y: &mut self.y,
                    z: &mut self.z,
                    s: &mut self.s,
                };
                ::solver_core::conic::solve(
                    &PATTERN,
                    &problem,
                    &self.settings,
                    &mut self.work,
                    &mut out,
                    observer,
                )
            }

            /// Primal solution of the last solve.
            pub fn x(&self) -> &[Real; N] {
                &self.x
            }

            /// Equality multipliers of the last solve.
            pub fn y(&self) -> &[Real; P] {
                &self.y
            }

            /// Conic multipliers of the last solve.
            pub fn z(&self) -> &[Real; M] {
                &self.z
            }

            /// Conic slacks of the last solve.
            pub fn s(&self) -> &[Real; M] {
                &self.s
            }
        }

        /// Solves `solver` with its current data (a non-generic entry point,
        /// so that building this crate alone compiles the runtime for
        /// [`Real`]).
        pub fn solve(solver: &mut Solver) -> Info<Real> {
            solver.solve()
        }
    };
    let syntax: syn::File = syn::parse2(file)
        .map_err(|e| SocpError::Ordering(format!("internal: emitted code does not parse: {e}")))?;
    Ok(crate::format::unparse(&syntax))
}

fn cargo_toml(options: &EmitOptions) -> String {
    format!(
        "# @generated by `{command}` (trajgen {GENERATOR_VERSION}). Do not edit.\n\
         [package]\n\
         name = \"{name}\"\n\
         version = \"0.1.0\"\n\
         edition = \"2024\"\n\
         rust-version = \"1.89\"\n\
         license = \"Apache-2.0\"\n\
         description = \"Fixed-pattern no_std conic solver generated by trajgen\"\n\
         publish = false\n\
         \n\
         [dependencies]\n\
         solver-core = {{ path = \"{path}\", version = \"0.1.0\" }}\n",
        command = command_line(options),
        name = options.name,
        path = options.solver_core_path,
    )
}

fn readme(
    problem: &SocpProblem,
    analysis: &KktAnalysis,
    options: &EmitOptions,
    lib_lines: usize,
) -> String {
    let d = analysis.dims();
    let name = &options.name;
    let lib = name.replace('-', "_");
    let hash = structural_hash(problem, analysis);
    let bytes = storage_bytes(analysis, options.scalar);
    format!(
        "<!-- @generated by `{command}` (trajgen {GENERATOR_VERSION}). Do not edit. -->\n\
         # `{name}`\n\
         \n\
         A standalone `#![no_std]` interior-point solver (no heap, no panics, no unsafe) for one\n\
         conic program with a fixed sparsity pattern, generated from `{input}`:\n\
         \n\
         ```text\n\
         minimize 1/2 x'Px + c'x  subject to  Ax = b,  Gx <=_K h\n\
         ```\n\
         \n\
         | quantity | value |\n\
         |---|---|\n\
         | variables `N` | {n} |\n\
         | equality rows `P` | {p} |\n\
         | conic rows `M` | {m} ({l} orthant rows, {nsoc} second-order cones) |\n\
         | stored entries of P, A, G | {nnz_p}, {nnz_a}, {nnz_g} |\n\
         | KKT dimension, stored entries | {nk}, {nnz_kkt} |\n\
         | stored entries of the factor `L` | {nnz_l} |\n\
         | workspace floats | {work} |\n\
         | scalar | `{scalar}` |\n\
         | `STORAGE_BYTES` (size of `Solver`, 64-bit target) | {bytes} |\n\
         | structural hash | `{hash:#018x}` |\n\
         | lines of `src/lib.rs` | {lib_lines} |\n\
         \n\
         ## API\n\
         \n\
         ```rust,ignore\n\
         use {lib}::{{Solver, Real}};\n\
         \n\
         // `Solver::new` is a `const fn`: the solver can live in a `static`\n\
         // (behind the firmware's usual mutex) as well as in a local.\n\
         let mut solver = Solver::new();             // default data from the problem file\n\
         solver.set_h(&new_h)?;                      // same for set_c, set_b, set_p_values,\n\
                                                     // set_a_values, set_g_values (same sparsity)\n\
         solver.settings_mut().max_iter = 50;\n\
         let info = solver.solve();                  // or solve_with(&mut observer)\n\
         if info.status.is_solved() {{ use_solution(solver.x()); }}\n\
         ```\n\
         \n\
         `x()`, `y()`, `z()`, `s()` return the primal solution, the equality and conic\n\
         multipliers and the conic slacks. The pattern (`PATTERN`, `PERM`, `L_ROWVAL`, ...),\n\
         the problem structure (`A_COLPTR`, ...) and the default data (`DEFAULT_H`, ...) are\n\
         public `const` items. Regenerate with `{command}` whenever the sparsity changes.\n",
        command = command_line(options),
        input = options.input_name,
        n = d.n,
        p = d.p,
        m = d.m,
        l = d.l,
        nsoc = d.num_soc,
        nnz_p = d.nnz_p,
        nnz_a = d.nnz_a,
        nnz_g = d.nnz_g,
        nk = d.kkt_dim(),
        nnz_kkt = d.nnz_kkt,
        nnz_l = d.nnz_l,
        work = d.workspace_len(),
        scalar = options.scalar.as_str(),
    )
}

/// Every file of the generated crate (`Cargo.toml`, `README.md`,
/// `src/lib.rs`).
///
/// # Errors
/// As [`analyze`] and [`emit_lib`].
pub fn emit_crate(
    problem: &SocpProblem,
    options: &EmitOptions,
) -> Result<Vec<CrateFile>, SocpError> {
    problem.check_values()?;
    let analysis = analyze(problem)?;
    let lib = emit_lib(problem, &analysis, options)?;
    Ok(vec![
        CrateFile {
            path: PathBuf::from("Cargo.toml"),
            contents: cargo_toml(options),
        },
        CrateFile {
            path: PathBuf::from("README.md"),
            contents: readme(problem, &analysis, options, lib.lines().count()),
        },
        CrateFile {
            path: PathBuf::from("src/lib.rs"),
            contents: lib,
        },
    ])
}

/// A generated conic crate found on disk, with the options recorded in its
/// header (`solver_core_path` is left empty).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct GeneratedCrate {
    /// Crate directory.
    pub path: PathBuf,
    /// Name, scalar and input file name from the header.
    pub options: EmitOptions,
}

/// Reads the options back from the first line of a generated `src/lib.rs`;
/// `None` when the line is not a `trajgen socp generate` header.
pub fn parse_header(first_line: &str) -> Option<EmitOptions> {
    let rest = first_line.split("`trajgen socp generate ").nth(1)?;
    let args: Vec<&str> = rest.split('`').next()?.split_whitespace().collect();
    let value = |flag: &str| {
        let i = args.iter().position(|a| *a == flag)?;
        args.get(i + 1).map(|s| s.to_string())
    };
    let scalar = match value("--scalar")?.as_str() {
        "f64" => Scalar::F64,
        "f32" => Scalar::F32,
        _ => return None,
    };
    Some(EmitOptions {
        name: value("--name")?,
        scalar,
        input_name: value("--input")?,
        solver_core_path: String::new(),
    })
}

/// Every conic crate directly under `dir` (sorted by path).
///
/// # Errors
/// The I/O error of listing `dir`.
pub fn conic_crates_in(dir: &Path) -> std::io::Result<Vec<GeneratedCrate>> {
    let mut out = Vec::new();
    let mut dirs: Vec<PathBuf> = std::fs::read_dir(dir)?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .collect();
    dirs.sort();
    for path in dirs {
        let Ok(lib) = std::fs::read_to_string(path.join("src/lib.rs")) else {
            continue;
        };
        if let Some(options) = lib.lines().next().and_then(parse_header) {
            out.push(GeneratedCrate { path, options });
        }
    }
    Ok(out)
}

/// Writes the files under `dir` (created if missing), replacing existing
/// files of the same names.
///
/// # Errors
/// Any I/O error.
pub fn write_crate(dir: &Path, files: &[CrateFile]) -> std::io::Result<()> {
    for f in files {
        let path = dir.join(&f.path);
        if let Some(parent) = path.parent() {
            std::fs::create_dir_all(parent)?;
        }
        std::fs::write(&path, &f.contents)?;
    }
    Ok(())
}

/// The path of `target` relative to the directory `from` (created if
/// missing), with `/` separators.
///
/// # Errors
/// A message when a path cannot be resolved.
pub fn relative_path(from: &Path, target: &Path) -> Result<String, String> {
    std::fs::create_dir_all(from).map_err(|e| format!("cannot create the directory: {e}"))?;
    let from = from
        .canonicalize()
        .map_err(|e| format!("cannot resolve the directory: {e}"))?;
    let target = target
        .canonicalize()
        .map_err(|e| format!("cannot resolve {}: {e}", target.display()))?;
    let a: Vec<Component> = from.components().collect();
    let b: Vec<Component> = target.components().collect();
    let common = a.iter().zip(&b).take_while(|(x, y)| x == y).count();
    let mut parts: Vec<String> = vec!["..".to_string(); a.len() - common];
    parts.extend(
        b[common..]
            .iter()
            .map(|c| c.as_os_str().to_string_lossy().into_owned()),
    );
    if parts.is_empty() {
        Ok(".".to_string())
    } else {
        Ok(parts.join("/"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn float_literals_round_trip() {
        for x in [
            0.0,
            -0.0,
            1.0,
            -2.5,
            1.0 / 3.0,
            1e-300,
            -1e300,
            f64::MIN_POSITIVE,
            5e-324,
            123456789.125,
            f64::MAX,
        ] {
            let t = real_literal(x, Scalar::F64, "x").unwrap().to_string();
            let back: f64 = t.replace(' ', "").parse().unwrap();
            assert_eq!(back.to_bits(), x.to_bits(), "{x} printed as {t}");
            let t = real_literal(x, Scalar::F32, "x");
            if (x as f32).is_finite() {
                let back: f32 = t.unwrap().to_string().replace(' ', "").parse().unwrap();
                assert_eq!(back.to_bits(), (x as f32).to_bits());
            } else {
                assert!(t.is_err());
            }
        }
    }

    #[test]
    fn relative_paths() {
        let dir = std::env::temp_dir().join("trajgen-relative-path-test/a/b");
        let target = std::env::temp_dir().join("trajgen-relative-path-test/c");
        std::fs::create_dir_all(&target).unwrap();
        assert_eq!(relative_path(&dir, &target).unwrap(), "../../c");
    }

    #[test]
    fn roots_are_written_as_no_parent() {
        let t = index_array(&[3, NO_PARENT, 0]).to_string();
        assert_eq!(t.replace(' ', ""), "[3,NO_PARENT,0]");
    }

    #[test]
    fn header_round_trip() {
        let options = EmitOptions {
            name: "pdg".to_string(),
            scalar: Scalar::F32,
            input_name: "pdg.json".to_string(),
            solver_core_path: String::new(),
        };
        let line = format!(
            "//! @generated by `{}` (trajgen 0.1.0).",
            command_line(&options)
        );
        assert_eq!(parse_header(&line), Some(options));
        assert_eq!(
            parse_header("//! @generated by `trajgen model generate`"),
            None
        );
    }

    #[test]
    fn bad_names_are_rejected() {
        for bad in ["", "1abc", "a b", "-x", "a/b"] {
            assert!(check_name(bad).is_err(), "{bad}");
        }
        check_name("powered_descent_socp").unwrap();
    }
}
