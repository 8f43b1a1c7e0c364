//! The JSON file format of conic problems (see `FORMAT.md`).
//!
//! A small strict parser (RFC 8259) keeps the position of every value, so
//! that an error names the line and column of a syntax error, or the path of
//! the offending field (`G.rowval[17]`), and so that a number that
//! overflows `f64` (`1e999`) is rejected with its field name instead of
//! becoming infinity.

use super::error::SocpError;
use super::problem::{Csc, SocpProblem};
use std::fmt::Write as _;

/// Deepest nesting of arrays and objects accepted (the format needs 3).
const MAX_DEPTH: usize = 64;

#[derive(Debug)]
enum Value {
    Null,
    Bool,
    /// The literal text of a number (already checked against the grammar).
    Number(String),
    Str,
    Array(Vec<Value>),
    Object(Vec<(String, Value)>),
}

impl Value {
    fn kind(&self) -> &'static str {
        match self {
            Value::Null => "null",
            Value::Bool => "a boolean",
            Value::Number(_) => "a number",
            Value::Str => "a string",
            Value::Array(_) => "an array",
            Value::Object(_) => "an object",
        }
    }
}

struct Parser<'a> {
    text: &'a str,
    bytes: &'a [u8],
    pos: usize,
}

impl<'a> Parser<'a> {
    fn error(&self, at: usize, message: impl Into<String>) -> SocpError {
        let at = at.min(self.text.len());
        let before = self.text.get(..at).unwrap_or(self.text);
        let line = before.matches('\n').count() + 1;
        let line_start = before.rfind('\n').map_or(0, |i| i + 1);
        let column = before.get(line_start..).map_or(0, |s| s.chars().count()) + 1;
        SocpError::Syntax {
            line,
            column,
            message: message.into(),
        }
    }

    fn peek(&self) -> Option<u8> {
        self.bytes.get(self.pos).copied()
    }

    fn skip_ws(&mut self) {
        while let Some(b' ' | b'\t' | b'\n' | b'\r') = self.peek() {
            self.pos += 1;
        }
    }

    fn expect_literal(&mut self, word: &str, value: Value) -> Result<Value, SocpError> {
        if self
            .text
            .get(self.pos..)
            .is_some_and(|s| s.starts_with(word))
        {
            self.pos += word.len();
            Ok(value)
        } else {
            Err(self.error(self.pos, "expected a value"))
        }
    }

    fn value(&mut self, depth: usize) -> Result<Value, SocpError> {
        self.skip_ws();
        match self.peek() {
            None => Err(self.error(self.pos, "unexpected end of input, expected a value")),
            Some(b'{') => self.object(depth),
            Some(b'[') => self.array(depth),
            Some(b'"') => self.string().map(|_| Value::Str),
            Some(b't') => self.expect_literal("true", Value::Bool),
            Some(b'f') => self.expect_literal("false", Value::Bool),
            Some(b'n') => self.expect_literal("null", Value::Null),
            Some(b'-' | b'0'..=b'9') => self.number(),
            Some(_) => Err(self.error(self.pos, "expected a value")),
        }
    }

    fn enter(&self, depth: usize) -> Result<usize, SocpError> {
        if depth >= MAX_DEPTH {
            Err(self.error(self.pos, format!("nesting deeper than {MAX_DEPTH} levels")))
        } else {
            Ok(depth + 1)
        }
    }

    fn array(&mut self, depth: usize) -> Result<Value, SocpError> {
        let depth = self.enter(depth)?;
        self.pos += 1; // '['
        let mut items = Vec::new();
        self.skip_ws();
        if self.peek() == Some(b']') {
            self.pos += 1;
            return Ok(Value::Array(items));
        }
        loop {
            items.push(self.value(depth)?);
            self.skip_ws();
            match self.peek() {
                Some(b',') => self.pos += 1,
                Some(b']') => {
                    self.pos += 1;
                    return Ok(Value::Array(items));
                }
                _ => return Err(self.error(self.pos, "expected `,` or `]` in an array")),
            }
        }
    }

    fn object(&mut self, depth: usize) -> Result<Value, SocpError> {
        let depth = self.enter(depth)?;
        self.pos += 1; // '{'
        let mut members: Vec<(String, Value)> = Vec::new();
        self.skip_ws();
        if self.peek() == Some(b'}') {
            self.pos += 1;
            return Ok(Value::Object(members));
        }
        loop {
            self.skip_ws();
            if self.peek() != Some(b'"') {
                return Err(self.error(self.pos, "expected a string key in an object"));
            }
            let key_at = self.pos;
            let key = self.string()?;
            if members.iter().any(|(k, _)| *k == key) {
                return Err(self.error(key_at, format!("duplicate key `{key}`")));
            }
            self.skip_ws();
            if self.peek() != Some(b':') {
                return Err(self.error(self.pos, "expected `:` after an object key"));
            }
            self.pos += 1;
            let v = self.value(depth)?;
            members.push((key, v));
            self.skip_ws();
            match self.peek() {
                Some(b',') => self.pos += 1,
                Some(b'}') => {
                    self.pos += 1;
                    return Ok(Value::Object(members));
                }
                _ => return Err(self.error(self.pos, "expected `,` or `}` in an object")),
            }
        }
    }

    fn hex4(&mut self) -> Result<u32, SocpError> {
        let digits = self
            .text
            .get(self.pos..self.pos + 4)
            .filter(|s| s.bytes().all(|b| b.is_ascii_hexdigit()))
            .ok_or_else(|| self.error(self.pos, "expected four hex digits after `\\u`"))?;
        let v = u32::from_str_radix(digits, 16)
            .map_err(|_| self.error(self.pos, "expected four hex digits after `\\u`"))?;
        self.pos += 4;
        Ok(v)
    }

    fn string(&mut self) -> Result<String, SocpError> {
        let start = self.pos;
        self.pos += 1; // '"'
        let mut out = String::new();
        loop {
            let Some(b) = self.peek() else {
                return Err(self.error(start, "unterminated string"));
            };
            match b {
                b'"' => {
                    self.pos += 1;
                    return Ok(out);
                }
                b'\\' => {
                    let esc_at = self.pos;
                    self.pos += 1;
                    let Some(e) = self.peek() else {
                        return Err(self.error(start, "unterminated string"));
                    };
                    self.pos += 1;
                    match e {
                        b'"' => out.push('"'),
                        b'\\' => out.push('\\'),
                        b'/' => out.push('/'),
                        b'b' => out.push('\u{8}'),
                        b'f' => out.push('\u{c}'),
                        b'n' => out.push('\n'),
                        b'r' => out.push('\r'),
                        b't' => out.push('\t'),
                        b'u' => {
                            let hi = self.hex4()?;
                            let code = if (0xD800..0xDC00).contains(&hi) {
                                if self.text.get(self.pos..self.pos + 2) != Some("\\u") {
                                    return Err(self.error(esc_at, "unpaired surrogate escape"));
                                }
                                self.pos += 2;
                                let lo = self.hex4()?;
                                if !(0xDC00..0xE000).contains(&lo) {
                                    return Err(self.error(esc_at, "unpaired surrogate escape"));
                                }
                                0x10000 + ((hi - 0xD800) << 10) + (lo - 0xDC00)
                            } else {
                                hi
                            };
                            let c = char::from_u32(code)
                                .ok_or_else(|| self.error(esc_at, "invalid unicode escape"))?;
                            out.push(c);
                        }
                        _ => return Err(self.error(esc_at, "invalid escape in a string")),
                    }
                }
                0x00..=0x1f => {
                    return Err(self.error(self.pos, "control character in a string"));
                }
                _ => {
                    // copy one UTF-8 character (the input is a str, so it is valid)
                    let rest = self.text.get(self.pos..).unwrap_or("");
                    match rest.chars().next() {
                        Some(c) => {
                            out.push(c);
                            self.pos += c.len_utf8();
                        }
                        None => return Err(self.error(start, "unterminated string")),
                    }
                }
            }
        }
    }

    fn digits(&mut self) -> usize {
        let start = self.pos;
        while self.peek().is_some_and(|b| b.is_ascii_digit()) {
            self.pos += 1;
        }
        self.pos - start
    }

    fn number(&mut self) -> Result<Value, SocpError> {
        let start = self.pos;
        if self.peek() == Some(b'-') {
            self.pos += 1;
        }
        match self.peek() {
            Some(b'0') => self.pos += 1,
            Some(b'1'..=b'9') => {
                self.digits();
            }
            _ => return Err(self.error(self.pos, "expected a digit in a number")),
        }
        if self.peek() == Some(b'.') {
            self.pos += 1;
            if self.digits() == 0 {
                return Err(self.error(self.pos, "expected a digit after the decimal point"));
            }
        }
        if let Some(b'e' | b'E') = self.peek() {
            self.pos += 1;
            if let Some(b'+' | b'-') = self.peek() {
                self.pos += 1;
            }
            if self.digits() == 0 {
                return Err(self.error(self.pos, "expected a digit in the exponent"));
            }
        }
        let text = self.text.get(start..self.pos).unwrap_or("").to_string();
        Ok(Value::Number(text))
    }
}

fn parse(text: &str) -> Result<Value, SocpError> {
    let mut p = Parser {
        text,
        bytes: text.as_bytes(),
        pos: 0,
    };
    let v = p.value(0)?;
    p.skip_ws();
    if p.pos < text.len() {
        return Err(p.error(p.pos, "trailing characters after the JSON value"));
    }
    Ok(v)
}

fn wrong_type(path: &str, expected: &str, found: &Value) -> SocpError {
    SocpError::field(path, format!("expected {expected}, found {}", found.kind()))
}

fn as_usize(v: &Value, path: &str) -> Result<usize, SocpError> {
    match v {
        Value::Number(t) => {
            if t.bytes().all(|b| b.is_ascii_digit()) {
                t.parse::<usize>()
                    .map_err(|_| SocpError::field(path, format!("integer {t} is too large")))
            } else {
                Err(SocpError::field(
                    path,
                    format!("expected a nonnegative integer, found {t}"),
                ))
            }
        }
        other => Err(wrong_type(path, "a nonnegative integer", other)),
    }
}

fn as_f64(v: &Value, path: &str) -> Result<f64, SocpError> {
    match v {
        Value::Number(t) => {
            let x = t
                .parse::<f64>()
                .map_err(|_| SocpError::field(path, format!("cannot read number {t}")))?;
            if x.is_finite() {
                Ok(x)
            } else {
                Err(SocpError::field(
                    path,
                    format!("value {t} is not finite in double precision"),
                ))
            }
        }
        other => Err(wrong_type(path, "a number", other)),
    }
}

fn as_array<'v>(v: &'v Value, path: &str) -> Result<&'v [Value], SocpError> {
    match v {
        Value::Array(items) => Ok(items),
        other => Err(wrong_type(path, "an array", other)),
    }
}

fn usize_array(v: &Value, path: &str) -> Result<Vec<usize>, SocpError> {
    as_array(v, path)?
        .iter()
        .enumerate()
        .map(|(i, x)| as_usize(x, &format!("{path}[{i}]")))
        .collect()
}

fn f64_array(v: &Value, path: &str) -> Result<Vec<f64>, SocpError> {
    as_array(v, path)?
        .iter()
        .enumerate()
        .map(|(i, x)| as_f64(x, &format!("{path}[{i}]")))
        .collect()
}

fn members<'v>(
    v: &'v Value,
    path: &str,
    allowed: &[&str],
) -> Result<&'v [(String, Value)], SocpError> {
    let Value::Object(members) = v else {
        return Err(wrong_type(path, "an object", v));
    };
    for (k, _) in members {
        if !allowed.contains(&k.as_str()) {
            let field = if path.is_empty() {
                k.clone()
            } else {
                format!("{path}.{k}")
            };
            return Err(SocpError::field(
                field,
                format!("unknown field (expected one of {})", allowed.join(", ")),
            ));
        }
    }
    Ok(members)
}

fn get<'v>(members: &'v [(String, Value)], key: &str) -> Option<&'v Value> {
    members.iter().find(|(k, _)| k == key).map(|(_, v)| v)
}

fn csc(v: &Value, name: &str, nrows: usize, ncols: usize) -> Result<Csc, SocpError> {
    let ms = members(v, name, &["colptr", "rowval", "nzval", "nrows", "ncols"])?;
    let required = |key: &str| {
        get(ms, key).ok_or_else(|| SocpError::field(format!("{name}.{key}"), "missing"))
    };
    for (key, expect) in [("nrows", nrows), ("ncols", ncols)] {
        if let Some(v) = get(ms, key) {
            let path = format!("{name}.{key}");
            let found = as_usize(v, &path)?;
            if found != expect {
                return Err(SocpError::field(
                    path,
                    format!("expected {expect}, found {found}"),
                ));
            }
        }
    }
    let csc = Csc {
        nrows,
        ncols,
        colptr: usize_array(required("colptr")?, &format!("{name}.colptr"))?,
        rowval: usize_array(required("rowval")?, &format!("{name}.rowval"))?,
        nzval: f64_array(required("nzval")?, &format!("{name}.nzval"))?,
    };
    Ok(csc)
}

const FIELDS: [&str; 11] = ["n", "m", "p", "l", "q", "P", "c", "A", "b", "G", "h"];

impl SocpProblem {
    /// Reads a problem from its JSON text (format in `FORMAT.md`) and checks
    /// it completely: syntax, field types, sizes, sparsity structure and
    /// finiteness of every value.
    ///
    /// # Errors
    /// [`SocpError::Syntax`] with line and column for malformed JSON;
    /// [`SocpError::Field`] naming the field otherwise.
    pub fn from_json_str(text: &str) -> Result<Self, SocpError> {
        let root = parse(text)?;
        let ms = members(&root, "", &FIELDS)?;
        let size = |key: &str, required: bool| -> Result<usize, SocpError> {
            match get(ms, key) {
                Some(v) => as_usize(v, key),
                None if required => Err(SocpError::field(key, "missing")),
                None => Ok(0),
            }
        };
        let n = size("n", true)?;
        let m = size("m", true)?;
        let p = size("p", true)?;
        let l = size("l", true)?;
        let q = match get(ms, "q") {
            Some(v) => usize_array(v, "q")?,
            None => Vec::new(),
        };
        let vector = |key: &str, len: usize| -> Result<Vec<f64>, SocpError> {
            match get(ms, key) {
                Some(v) => f64_array(v, key),
                None if len == 0 => Ok(Vec::new()),
                None => Err(SocpError::field(key, "missing")),
            }
        };
        let matrix = |key: &str, nrows: usize, upper: bool| -> Result<Option<Csc>, SocpError> {
            match get(ms, key) {
                None | Some(Value::Null) => Ok(None),
                Some(v) => {
                    let a = csc(v, key, nrows, n)?;
                    a.check_structure(key, nrows, n, upper)?;
                    Ok(Some(a))
                }
            }
        };
        if n == 0 {
            return Err(SocpError::field("n", "must be at least 1"));
        }
        // vectors first: their lengths bound the sizes before any matrix
        // storage is sized from them
        let c = vector("c", n)?;
        let b = vector("b", p)?;
        let h = vector("h", m)?;
        for (key, v, len) in [("c", &c, n), ("b", &b, p), ("h", &h, m)] {
            if v.len() != len {
                return Err(SocpError::field(
                    key,
                    format!("expected {len} entries, found {}", v.len()),
                ));
            }
        }
        let problem = SocpProblem {
            n,
            m,
            p,
            l,
            q,
            p_upper: matrix("P", n, true)?,
            c,
            a: matrix("A", p, false)?.unwrap_or_else(|| Csc::zeros(p, n)),
            b,
            g: matrix("G", m, false)?.unwrap_or_else(|| Csc::zeros(m, n)),
            h,
        };
        problem.check_structure()?;
        problem.check_values()?;
        Ok(problem)
    }

    /// Writes the problem as JSON in the format read by
    /// [`SocpProblem::from_json_str`]: one field per line, numbers printed
    /// in the shortest form that reads back to the same `f64`. An absent
    /// `P` is omitted; `A` and `G` are always written. Non-finite values
    /// cannot be represented and are written as `null` (which the reader
    /// rejects).
    pub fn to_json_string(&self) -> String {
        fn ints(out: &mut String, v: &[usize]) {
            out.push('[');
            for (i, x) in v.iter().enumerate() {
                if i > 0 {
                    out.push(',');
                }
                let _ = write!(out, "{x}");
            }
            out.push(']');
        }
        fn floats(out: &mut String, v: &[f64]) {
            out.push('[');
            for (i, x) in v.iter().enumerate() {
                if i > 0 {
                    out.push(',');
                }
                if x.is_finite() {
                    // `{:?}` prints the shortest representation that round-trips
                    let _ = write!(out, "{x:?}");
                } else {
                    out.push_str("null");
                }
            }
            out.push(']');
        }
        fn matrix(out: &mut String, name: &str, a: &Csc) {
            let _ = write!(out, "  \"{name}\": {{\n    \"colptr\": ");
            ints(out, &a.colptr);
            out.push_str(",\n    \"rowval\": ");
            ints(out, &a.rowval);
            out.push_str(",\n    \"nzval\": ");
            floats(out, &a.nzval);
            out.push_str("\n  },\n");
        }
        let mut out = String::new();
        let _ = writeln!(
            out,
            "{{\n  \"n\": {},\n  \"m\": {},\n  \"p\": {},\n  \"l\": {},",
            self.n, self.m, self.p, self.l
        );
        out.push_str("  \"q\": ");
        ints(&mut out, &self.q);
        out.push_str(",\n");
        if let Some(p) = &self.p_upper {
            matrix(&mut out, "P", p);
        }
        out.push_str("  \"c\": ");
        floats(&mut out, &self.c);
        out.push_str(",\n");
        matrix(&mut out, "A", &self.a);
        out.push_str("  \"b\": ");
        floats(&mut out, &self.b);
        out.push_str(",\n");
        matrix(&mut out, "G", &self.g);
        out.push_str("  \"h\": ");
        floats(&mut out, &self.h);
        out.push_str("\n}\n");
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> SocpProblem {
        SocpProblem {
            n: 3,
            m: 4,
            p: 1,
            l: 1,
            q: vec![3],
            p_upper: Some(Csc::from_triplets(
                3,
                3,
                &[(0, 0, 2.0), (0, 1, 0.5), (1, 1, 1.0)],
            )),
            c: vec![1.0, -0.1, 1e-300],
            a: Csc::from_triplets(1, 3, &[(0, 0, 1.0), (0, 2, 1.0 / 3.0)]),
            b: vec![1.0],
            g: Csc::from_triplets(
                4,
                3,
                &[(0, 0, -1.0), (1, 2, -1.0), (2, 0, -1.0), (3, 1, -1.0)],
            ),
            h: vec![0.0, 1.0, 0.0, 0.0],
        }
    }

    #[test]
    fn round_trip_is_exact() {
        let p = sample();
        let text = p.to_json_string();
        let back = SocpProblem::from_json_str(&text).unwrap();
        assert_eq!(back, p);
        assert_eq!(back.to_json_string(), text);
    }

    fn err(text: &str) -> String {
        SocpProblem::from_json_str(text).unwrap_err().to_string()
    }

    fn replace(from: &str, to: &str) -> String {
        let text = sample().to_json_string();
        assert!(text.contains(from), "{from} not in {text}");
        text.replacen(from, to, 1)
    }

    #[test]
    fn errors_name_the_field() {
        let cases = [
            (
                replace("\"rowval\": [0,2,3,1]", "\"rowval\": [0,2,3,40]"),
                "field `G.rowval[3]`: row index 40 out of range 0..4",
            ),
            (
                replace("\"h\": [0.0,1.0,0.0,0.0]", "\"h\": [0.0,1.0,0.0]"),
                "field `h`: expected 4 entries, found 3",
            ),
            (
                replace("\"c\": [1.0,", "\"c\": [1e999,"),
                "field `c[0]`: value 1e999 is not finite in double precision",
            ),
            (
                replace("\"rowval\": [0,0,1]", "\"rowval\": [1,0,1]"),
                "field `P.rowval[0]`: entry (1, 0) is below the diagonal",
            ),
            (
                replace("\"rowval\": [0,0,1]", "\"rowval\": [0,1,0]"),
                "field `P.rowval[2]`: row indices of column 1 are not sorted (1 before 0)",
            ),
            (
                replace("\"rowval\": [0,0,1]", "\"rowval\": [0,0,0]"),
                "field `P.rowval[2]`: duplicate entry (0, 1)",
            ),
            (
                replace("\"l\": 1", "\"l\": 2"),
                "field `q`: l + sum(q) = 2 + 3 does not equal m = 4",
            ),
            (
                replace("\"q\": [3]", "\"q\": [0, 3]"),
                "field `q[0]`: cone size 0",
            ),
            (
                replace("\"n\": 3", "\"n\": 3.5"),
                "field `n`: expected a nonnegative integer, found 3.5",
            ),
            (replace("\"n\": 3,", ""), "field `n`: missing"),
            (
                replace("\"n\": 3", "\"nn\": 3"),
                "field `nn`: unknown field",
            ),
            (
                replace("\"b\": [1.0]", "\"b\": [\"1\"]"),
                "field `b[0]`: expected a number, found a string",
            ),
            (
                replace("\"colptr\": [0,2,3,4]", "\"colptr\": [0,2,1,4]"),
                "field `G.colptr[2]`: column pointers decrease (2 then 1)",
            ),
            ("{\n  \"n\": 3,\n  \"m\" 4}".to_string(), "line 3, column 7"),
            ("[1, 2".to_string(), "JSON syntax error at line 1, column 6"),
            ("{} x".to_string(), "trailing characters"),
        ];
        for (text, expect) in cases {
            let e = err(&text);
            assert!(e.contains(expect), "expected `{expect}` in `{e}`");
        }
    }

    #[test]
    fn unsorted_rows_are_named() {
        let t = replace("\"rowval\": [0,2,3,1]", "\"rowval\": [2,0,3,1]");
        let e = err(&t);
        assert!(e.contains("field `G.rowval[1]`"), "{e}");
        assert!(e.contains("not sorted"), "{e}");
    }

    #[test]
    fn absent_matrices_mean_no_entries() {
        let text = r#"{"n": 2, "m": 0, "p": 0, "l": 0, "c": [1, 2]}"#;
        let p = SocpProblem::from_json_str(text).unwrap();
        assert_eq!(p.a, Csc::zeros(0, 2));
        assert_eq!(p.g, Csc::zeros(0, 2));
        assert!(p.p_upper.is_none());
    }

    #[test]
    fn huge_sizes_are_errors_not_crashes() {
        for n in ["18446744073709551615", "1000000000000"] {
            let text = format!(r#"{{"n": {n}, "m": 0, "p": 0, "l": 0, "c": [1]}}"#);
            assert!(err(&text).contains("field `c`: expected"), "{}", err(&text));
        }
        let text = r#"{"n": 1, "m": 18446744073709551615, "p": 0, "l": 0, "c": [1], "h": []}"#;
        assert!(err(text).contains("field `h`: expected"));
        let text = r#"{"n": 1, "m": 1, "p": 0, "l": 0, "q": [18446744073709551615, 2], "c": [1], "h": [1]}"#;
        assert!(err(text).contains("field `q`"));
    }

    #[test]
    fn deep_nesting_is_an_error_not_a_crash() {
        let text = "[".repeat(100_000);
        assert!(err(&text).contains("nesting deeper"));
    }

    /// Every prefix and many byte-level mutations of a valid file give an
    /// error or a problem, never a panic.
    #[test]
    fn mutated_files_never_panic() {
        let text = sample().to_json_string();
        for cut in 0..text.len() {
            if let Some(prefix) = text.get(..cut) {
                let _ = SocpProblem::from_json_str(prefix);
            }
        }
        let replacements = [
            "",
            "0",
            "-",
            "1e999",
            "\"",
            "{",
            "}",
            "[",
            "]",
            ",",
            "null",
            "9",
            "18446744073709551615",
            "1e-320",
        ];
        let mut state = 0x2545_f491_4f6c_dd1du64;
        for _ in 0..20_000 {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            let at = (state % text.len() as u64) as usize;
            let len = ((state >> 20) % 4) as usize;
            let rep = replacements[((state >> 40) % replacements.len() as u64) as usize];
            if let (Some(a), Some(b)) = (text.get(..at), text.get((at + len).min(text.len())..)) {
                let mutated = format!("{a}{rep}{b}");
                if let Ok(p) = SocpProblem::from_json_str(&mutated) {
                    // whatever parses is a consistent problem
                    p.check_structure().unwrap();
                    let mut solver = super::super::HostSolver::new(p).unwrap();
                    let _ = solver.solve();
                }
            }
        }
    }

    #[test]
    fn format_example_reads() {
        let doc = include_str!("FORMAT.md");
        let start = doc.find("```json").unwrap() + "```json".len();
        let end = start + doc[start..].find("```").unwrap();
        let p = SocpProblem::from_json_str(&doc[start..end]).unwrap();
        assert_eq!((p.n, p.m, p.p, p.l, p.q.clone()), (2, 3, 1, 0, vec![3]));
    }
}
