//! Shared pieces of the robustness suites (`tests/robust_*.rs`): case
//! counts, adversarial float values, text mutations and the committed
//! inputs they start from.
//!
//! Case counts are the CI counts times `ROBUST_SCALE` (default 1), so the
//! longer campaign is the same suite with the variable set:
//!
//! ```text
//! ROBUST_SCALE=20 cargo test -p host-tests --test robust_fuzz -- --test-threads=2
//! ```

use std::path::PathBuf;

use crate::registry::workspace_root;

/// `ci_cases` times `ROBUST_SCALE` (a positive integer; 1 when unset or
/// unreadable).
pub fn cases(ci_cases: u32) -> u32 {
    let scale = std::env::var("ROBUST_SCALE")
        .ok()
        .and_then(|v| v.trim().parse::<u32>().ok())
        .filter(|&s| s > 0)
        .unwrap_or(1);
    ci_cases.saturating_mul(scale)
}

/// Adversarial scalars: NaN, both infinities, +-1e300, subnormals
/// (`f64::MIN_POSITIVE / 2^k`), signed zeros and the extremes of `f64`.
pub const SPECIAL_F64: &[f64] = &[
    f64::NAN,
    f64::INFINITY,
    f64::NEG_INFINITY,
    1e300,
    -1e300,
    f64::MIN_POSITIVE / 2.0,
    f64::MIN_POSITIVE / 1024.0,
    f64::MIN_POSITIVE / 4503599627370496.0,
    0.0,
    -0.0,
    f64::MAX,
    f64::MIN,
];

/// How one vector of data is replaced.
#[derive(Clone, Debug)]
pub enum VectorEdit {
    /// Left as it is.
    Keep,
    /// Every entry zero.
    Zeros,
    /// Every entry the same value.
    Constant(f64),
    /// Entry `index % len` set to the value, for each pair.
    Entries(Vec<(usize, f64)>),
    /// Every entry multiplied by the factor.
    Scale(f64),
}

impl VectorEdit {
    /// Applies the edit in place.
    pub fn apply(&self, v: &mut [f64]) {
        match self {
            VectorEdit::Keep => {}
            VectorEdit::Zeros => v.fill(0.0),
            VectorEdit::Constant(c) => v.fill(*c),
            VectorEdit::Entries(list) => {
                if !v.is_empty() {
                    let len = v.len();
                    for &(i, x) in list {
                        v[i % len] = x;
                    }
                }
            }
            VectorEdit::Scale(f) => v.iter_mut().for_each(|x| *x *= f),
        }
    }
}

/// True when every value is finite.
pub fn all_finite(v: &[f64]) -> bool {
    v.iter().all(|x| x.is_finite())
}

/// One edit of a text.
#[derive(Clone, Debug)]
pub enum Mutation {
    /// Byte `at % len` replaced by `byte`.
    Flip { at: usize, byte: u8 },
    /// Byte `byte` inserted at `at % (len + 1)`.
    Insert { at: usize, byte: u8 },
    /// Bytes from `at % len` on removed.
    Truncate { at: usize },
    /// Byte `at % len` and the `count` after it removed.
    Delete { at: usize, count: usize },
    /// Whitespace-separated tokens `a` and `b` (modulo their number)
    /// exchanged.
    SwapTokens { a: usize, b: usize },
    /// Token `a` replaced by a copy of token `b`.
    CopyToken { a: usize, b: usize },
    /// Token `a` replaced by `text`.
    ReplaceToken { a: usize, text: String },
    /// Number `a` (modulo their number; a maximal run of digits, signs,
    /// points and exponents starting with a digit) replaced by `text`.
    ReplaceNumber { a: usize, text: String },
}

/// Tokens that stress the number and size handling of the readers.
pub const HOSTILE_TOKENS: &[&str] = &[
    "0",
    "-0",
    "1",
    "-1",
    "1e308",
    "1e309",
    "-1e309",
    "1e-320",
    "NaN",
    "inf",
    "18446744073709551616",
    "4294967296",
    "99999999",
    "2",
    "0.5",
    "-",
    "(",
    ")",
    "[",
    "]",
    "{",
    "}",
    ",",
    ";",
    ":",
    "\"",
    "..=",
    "null",
    "true",
    "\u{0}",
    "\u{feff}",
    "é",
    "N",
    "i",
    "x[99999]",
];

/// Numbers that stress size fields, indices and values.
pub const HOSTILE_NUMBERS: &[&str] = &[
    "0",
    "-0",
    "1",
    "-1",
    "2",
    "3",
    "7",
    "100",
    "99999999",
    "4294967296",
    "18446744073709551615",
    "18446744073709551616",
    "1e308",
    "1e309",
    "-1e309",
    "1e-320",
    "1e300",
    "-1e300",
    "0.5",
    "2.5",
    "1e2",
    "00",
    "1.",
    "-",
];

/// Byte ranges of the whitespace-separated tokens of `bytes`.
fn token_ranges(bytes: &[u8]) -> Vec<(usize, usize)> {
    let mut out = Vec::new();
    let mut start = None;
    for (i, b) in bytes.iter().enumerate() {
        match (b.is_ascii_whitespace(), start) {
            (false, None) => start = Some(i),
            (true, Some(s)) => {
                out.push((s, i));
                start = None;
            }
            _ => {}
        }
    }
    if let Some(s) = start {
        out.push((s, bytes.len()));
    }
    out
}

/// Byte ranges of the numbers of `bytes` (see [`Mutation::ReplaceNumber`]).
fn number_ranges(bytes: &[u8]) -> Vec<(usize, usize)> {
    let mut out = Vec::new();
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i].is_ascii_digit() {
            let mut s = i;
            if s > 0 && bytes[s - 1] == b'-' {
                s -= 1;
            }
            let mut e = i;
            while e < bytes.len()
                && matches!(bytes[e], b'0'..=b'9' | b'.' | b'e' | b'E' | b'+' | b'-')
            {
                e += 1;
            }
            out.push((s, e));
            i = e;
        } else {
            i += 1;
        }
    }
    out
}

/// Applies one mutation to raw bytes.
pub fn mutate_bytes(bytes: &mut Vec<u8>, m: &Mutation) {
    let len = bytes.len();
    match m {
        Mutation::Flip { at, byte } => {
            if len > 0 {
                bytes[at % len] = *byte;
            }
        }
        Mutation::Insert { at, byte } => bytes.insert(at % (len + 1), *byte),
        Mutation::Truncate { at } => bytes.truncate(if len > 0 { at % len } else { 0 }),
        Mutation::Delete { at, count } => {
            if len > 0 {
                let s = at % len;
                let e = (s + count).min(len);
                bytes.drain(s..e);
            }
        }
        Mutation::SwapTokens { a, b } | Mutation::CopyToken { a, b } => {
            let tokens = token_ranges(bytes);
            if tokens.is_empty() {
                return;
            }
            let (ta, tb) = (tokens[a % tokens.len()], tokens[b % tokens.len()]);
            let text_a = bytes[ta.0..ta.1].to_vec();
            let text_b = bytes[tb.0..tb.1].to_vec();
            let swap = matches!(m, Mutation::SwapTokens { .. });
            // replace the later range first so the earlier stays valid
            let mut edits = vec![(ta, text_b.clone())];
            if swap && ta != tb {
                edits.push((tb, text_a));
            }
            edits.sort_by_key(|e| std::cmp::Reverse(e.0.0));
            for ((s, e), text) in edits {
                bytes.splice(s..e, text);
            }
        }
        Mutation::ReplaceNumber { a, text } => {
            let numbers = number_ranges(bytes);
            if numbers.is_empty() {
                return;
            }
            let (s, e) = numbers[a % numbers.len()];
            bytes.splice(s..e, text.bytes());
        }
        Mutation::ReplaceToken { a, text } => {
            let tokens = token_ranges(bytes);
            if tokens.is_empty() {
                return;
            }
            let (s, e) = tokens[a % tokens.len()];
            bytes.splice(s..e, text.bytes());
        }
    }
}

/// `text` after the mutations, as a string (invalid UTF-8 replaced by
/// U+FFFD, since the readers take `&str`).
pub fn mutate(text: &str, mutations: &[Mutation]) -> String {
    let mut bytes = text.as_bytes().to_vec();
    for m in mutations {
        mutate_bytes(&mut bytes, m);
    }
    String::from_utf8_lossy(&bytes).into_owned()
}

/// Committed inputs under `generated/problems/` with the given extension,
/// as (file name, text), sorted by name.
pub fn committed_inputs(extension: &str) -> Vec<(String, String)> {
    let dir: PathBuf = workspace_root().join("generated").join("problems");
    let mut out: Vec<(String, String)> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("read {}: {e}", dir.display()))
        .filter_map(|entry| entry.ok().map(|e| e.path()))
        .filter(|p| p.extension().and_then(|e| e.to_str()) == Some(extension))
        .map(|p| {
            let name = p
                .file_name()
                .map(|n| n.to_string_lossy().into_owned())
                .unwrap_or_default();
            let text =
                std::fs::read_to_string(&p).unwrap_or_else(|e| panic!("read {}: {e}", p.display()));
            (name, text)
        })
        .collect();
    out.sort();
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn token_swap_exchanges_two_words() {
        let out = mutate("a bb ccc", &[Mutation::SwapTokens { a: 0, b: 2 }]);
        assert_eq!(out, "ccc bb a");
        let out = mutate("a bb ccc", &[Mutation::CopyToken { a: 2, b: 1 }]);
        assert_eq!(out, "a bb bb");
    }

    #[test]
    fn number_replacement() {
        let m = |a| Mutation::ReplaceNumber {
            a,
            text: "X".into(),
        };
        assert_eq!(mutate("[1,-2.5e-3, x2]", &[m(1)]), "[1,X, x2]");
        assert_eq!(mutate("[1,-2.5e-3, x2]", &[m(2)]), "[1,-2.5e-3, xX]");
        assert_eq!(mutate("none", &[m(0)]), "none");
    }

    #[test]
    fn byte_edits_stay_in_range() {
        assert_eq!(mutate("abc", &[Mutation::Truncate { at: 4 }]), "a");
        assert_eq!(mutate("", &[Mutation::Flip { at: 3, byte: b'x' }]), "");
        assert_eq!(
            mutate("abc", &[Mutation::Insert { at: 5, byte: b'x' }]),
            "axbc"
        );
        assert_eq!(
            mutate("abcdef", &[Mutation::Delete { at: 4, count: 9 }]),
            "abcd"
        );
    }

    #[test]
    fn vector_edits() {
        let mut v = [1.0, 2.0, 3.0];
        VectorEdit::Entries(vec![(4, f64::NAN)]).apply(&mut v);
        assert!(v[1].is_nan() && v[0] == 1.0);
        VectorEdit::Zeros.apply(&mut v);
        assert_eq!(v, [0.0; 3]);
    }
}
