//! Tokens to syntax tree, over `syn`'s parse streams.
//!
//! The grammar (both front doors):
//!
//! ```text
//! problem   := "problem" IDENT ";" item*
//! item      := "settings" "{" fields "}"
//!            | "const" IDENT "=" expr ";"
//!            | "let" IDENT "=" expr ";"
//!            | "param" IDENT ":" shape "=" expr ";"
//!            | ("state" | "control") IDENT [":" shape] ("{" fields "}" | ";")
//!            | "time" "{" fields "}"
//!            | "dynamics" "{" ("d" "/" "dt" IDENT "=" expr ";")* "}"
//!            | "constraint" IDENT ["[" IDENT "in" IDENT "]"] where ":" expr rel expr ["," tag] ";"
//!            | ("minimize" | "maximize") expr ";"
//! fields    := (IDENT ":" value),* [","]
//! value     := expr ["..=" expr] | "keyframes" "{" (expr ":" expr),* "}"
//! shape     := "[" dims "]" | "[" "[" dims "]" ";" INT "]"
//! where     := "at" "[" (expr | expr ".." expr | expr "..=" expr),* "]"
//!            | "at" "all" | "initial" | "final" | "ctcs" ["(" IDENT ")"]
//! rel       := "<=" | ">=" | "=="
//! tag       := "convex" | "nonconvex"
//! expr      := sum; sum := product (("+" | "-") product)*;
//! product   := unary (("*" | "/") unary)*; unary := "-" unary | power;
//! power     := postfix ["^" unary]; postfix := primary ("[" index,* "]")*
//! primary   := NUMBER | IDENT | IDENT "(" expr,* ")" | "[" expr,* "]" | "(" expr ")"
//!            | "sum" "(" IDENT "in" IDENT ":" expr ")"
//! ```

use super::ast::*;
use proc_macro2::{Delimiter, Ident, Span, TokenStream};
use syn::ext::IdentExt;
use syn::parse::{ParseStream, Parser};
use syn::spanned::Spanned;
use syn::{Token, braced, bracketed, parenthesized};

/// Parses a token stream into a problem. Syntax errors are gathered per
/// item: after an error the parser skips to the next item and continues.
pub fn parse_tokens(tokens: TokenStream) -> Result<Problem, Vec<syn::Error>> {
    let mut errors = Vec::new();
    let parser = |input: ParseStream| -> syn::Result<Option<Problem>> {
        let kw: Ident = input.call(Ident::parse_any)?;
        if kw != "problem" {
            return Err(syn::Error::new(
                kw.span(),
                "a problem description starts with `problem NAME;`",
            ));
        }
        let name: Ident = input.call(Ident::parse_any)?;
        input.parse::<Token![;]>()?;
        let mut items = Vec::new();
        while !input.is_empty() {
            match parse_item(input) {
                Ok(item) => items.push(item),
                Err(e) => {
                    errors.push(e);
                    skip_item(input);
                }
            }
        }
        Ok(Some(Problem { name, items }))
    };
    match parser.parse2(tokens) {
        Ok(Some(p)) if errors.is_empty() => Ok(p),
        Ok(_) => Err(errors),
        Err(e) => {
            // With item errors recorded, the outer error is their follow-on.
            if errors.is_empty() {
                errors.push(e);
            }
            Err(errors)
        }
    }
}

/// Skips tokens up to and including the next `;` or brace group at this level.
fn skip_item(input: ParseStream) {
    let _ = input.step(|cursor| {
        let mut rest = *cursor;
        while let Some((tt, next)) = rest.token_tree() {
            rest = next;
            match tt {
                proc_macro2::TokenTree::Punct(p) if p.as_char() == ';' => break,
                proc_macro2::TokenTree::Group(g) if g.delimiter() == Delimiter::Brace => break,
                _ => {}
            }
        }
        Ok(((), rest))
    });
}

fn peek_word(input: ParseStream, word: &str) -> bool {
    input
        .fork()
        .call(Ident::parse_any)
        .map(|i| i == word)
        .unwrap_or(false)
}

fn expect_word(input: ParseStream, word: &str) -> syn::Result<Ident> {
    let span = input.span();
    match input.call(Ident::parse_any) {
        Ok(i) if i == word => Ok(i),
        Ok(i) => Err(syn::Error::new(
            i.span(),
            format!("expected `{word}`, found `{i}`"),
        )),
        Err(_) => Err(syn::Error::new(span, format!("expected `{word}`"))),
    }
}

fn parse_item(input: ParseStream) -> syn::Result<Item> {
    let kw: Ident = input.call(Ident::parse_any).map_err(|e| {
        syn::Error::new(
            e.span(),
            "expected an item (`settings`, `const`, `let`, `param`, `state`, `control`, `time`, `dynamics`, `constraint`, `minimize`, `maximize`)",
        )
    })?;
    let word = kw.to_string();
    match word.as_str() {
        "settings" => {
            let content;
            braced!(content in input);
            Ok(Item::Settings(parse_fields(&content)?))
        }
        "const" | "let" => {
            let name: Ident = input.call(Ident::parse_any)?;
            input.parse::<Token![=]>()?;
            let value = parse_expr(input)?;
            input.parse::<Token![;]>()?;
            Ok(if word == "const" {
                Item::Const { name, value }
            } else {
                Item::Let { name, value }
            })
        }
        "param" => {
            let name: Ident = input.call(Ident::parse_any)?;
            input.parse::<Token![:]>()?;
            let shape = parse_shape(input)?;
            input.parse::<Token![=]>()?;
            let value = parse_expr(input)?;
            input.parse::<Token![;]>()?;
            Ok(Item::Param { name, shape, value })
        }
        "state" | "control" => {
            let kind = if word == "state" {
                VarKind::State
            } else {
                VarKind::Control
            };
            let name: Ident = input.call(Ident::parse_any)?;
            let shape = if input.peek(Token![:]) {
                input.parse::<Token![:]>()?;
                Some(parse_shape(input)?)
            } else {
                None
            };
            let fields = if input.peek(Token![;]) {
                input.parse::<Token![;]>()?;
                Vec::new()
            } else {
                let content;
                braced!(content in input);
                parse_fields(&content)?
            };
            Ok(Item::Var {
                kind,
                name,
                shape,
                fields,
            })
        }
        "time" => {
            let content;
            braced!(content in input);
            Ok(Item::Time {
                span: kw.span(),
                fields: parse_fields(&content)?,
            })
        }
        "dynamics" => {
            let content;
            braced!(content in input);
            let mut eqs = Vec::new();
            while !content.is_empty() {
                expect_word(&content, "d")?;
                content.parse::<Token![/]>()?;
                expect_word(&content, "dt")?;
                let state: Ident = content.call(Ident::parse_any)?;
                content.parse::<Token![=]>()?;
                let rhs = parse_expr(&content)?;
                content.parse::<Token![;]>()?;
                eqs.push(Equation { state, rhs });
            }
            Ok(Item::Dynamics(eqs))
        }
        "constraint" => parse_constraint(input, kw.span()).map(Item::Constraint),
        "minimize" | "maximize" => {
            let expr = parse_expr(input)?;
            input.parse::<Token![;]>()?;
            Ok(Item::Objective {
                maximize: word == "maximize",
                expr,
            })
        }
        _ => Err(syn::Error::new(
            kw.span(),
            format!(
                "unknown item `{word}`; expected `settings`, `const`, `let`, `param`, `state`, `control`, `time`, `dynamics`, `constraint`, `minimize` or `maximize`"
            ),
        )),
    }
}

fn parse_constraint(input: ParseStream, span: Span) -> syn::Result<ConstraintAst> {
    let name: Ident = input.call(Ident::parse_any)?;
    let over = if input.peek(syn::token::Bracket) {
        let content;
        bracketed!(content in input);
        let index: Ident = content.call(Ident::parse_any)?;
        content.parse::<Token![in]>()?;
        let array: Ident = content.call(Ident::parse_any)?;
        Some((index, array))
    } else {
        None
    };
    let w: Ident = input.call(Ident::parse_any).map_err(|e| {
        syn::Error::new(
            e.span(),
            "expected where the constraint holds: `at [...]`, `at all`, `initial`, `final` or `ctcs`",
        )
    })?;
    let place = match w.to_string().as_str() {
        "at" => {
            if peek_word(input, "all") {
                input.call(Ident::parse_any)?;
                Where::All
            } else {
                let content;
                bracketed!(content in input);
                let mut sels = Vec::new();
                while !content.is_empty() {
                    let a = parse_expr(&content)?;
                    if content.peek(Token![..=]) {
                        content.parse::<Token![..=]>()?;
                        sels.push(NodeSel::Range(a, parse_expr(&content)?, true));
                    } else if content.peek(Token![..]) {
                        content.parse::<Token![..]>()?;
                        sels.push(NodeSel::Range(a, parse_expr(&content)?, false));
                    } else {
                        sels.push(NodeSel::One(a));
                    }
                    if content.is_empty() {
                        break;
                    }
                    content.parse::<Token![,]>()?;
                }
                Where::At(sels)
            }
        }
        "initial" => Where::Initial,
        "final" => Where::Final,
        "ctcs" => {
            if input.peek(syn::token::Paren) {
                let content;
                parenthesized!(content in input);
                Where::Ctcs(Some(content.call(Ident::parse_any)?))
            } else {
                Where::Ctcs(None)
            }
        }
        other => {
            return Err(syn::Error::new(
                w.span(),
                format!("expected `at`, `initial`, `final` or `ctcs`, found `{other}`"),
            ));
        }
    };
    input.parse::<Token![:]>()?;
    let lhs = parse_expr(input)?;
    let rel = if input.peek(Token![<=]) {
        input.parse::<Token![<=]>()?;
        Rel::Le
    } else if input.peek(Token![>=]) {
        input.parse::<Token![>=]>()?;
        Rel::Ge
    } else if input.peek(Token![==]) {
        input.parse::<Token![==]>()?;
        Rel::Eq
    } else {
        return Err(syn::Error::new(input.span(), "expected `<=`, `>=` or `==`"));
    };
    let rhs = parse_expr(input)?;
    let tag = if input.peek(Token![,]) {
        input.parse::<Token![,]>()?;
        let t: Ident = input.call(Ident::parse_any)?;
        let tag = match t.to_string().as_str() {
            "convex" => Tag::Convex,
            "nonconvex" => Tag::Nonconvex,
            other => {
                return Err(syn::Error::new(
                    t.span(),
                    format!("unknown tag `{other}`; expected `convex` or `nonconvex`"),
                ));
            }
        };
        Some((tag, t.span()))
    } else {
        None
    };
    input.parse::<Token![;]>()?;
    Ok(ConstraintAst {
        name,
        over,
        place,
        lhs,
        rel,
        rhs,
        tag,
        span,
    })
}

fn parse_usize(input: ParseStream) -> syn::Result<usize> {
    let lit: syn::LitInt = input.parse()?;
    lit.base10_parse()
}

fn parse_dims(input: ParseStream) -> syn::Result<Vec<usize>> {
    let mut dims = Vec::new();
    while !input.is_empty() {
        dims.push(parse_usize(input)?);
        if input.is_empty() {
            break;
        }
        input.parse::<Token![,]>()?;
    }
    Ok(dims)
}

/// Most elements one declared shape may hold (an array counts all of its
/// entries); a larger size is a located error, not an allocation failure.
pub const MAX_SHAPE_ELEMENTS: usize = 100_000;

fn parse_shape(input: ParseStream) -> syn::Result<ShapeAst> {
    let shape = parse_shape_unchecked(input)?;
    let elements = shape
        .dims
        .iter()
        .chain(shape.array.iter())
        .try_fold(1usize, |acc, &d| acc.checked_mul(d));
    match elements {
        Some(n) if n <= MAX_SHAPE_ELEMENTS => Ok(shape),
        _ => Err(syn::Error::new(
            shape.span,
            format!("a shape of more than {MAX_SHAPE_ELEMENTS} elements is not supported"),
        )),
    }
}

fn parse_shape_unchecked(input: ParseStream) -> syn::Result<ShapeAst> {
    let span = input.span();
    let content;
    bracketed!(content in input);
    if content.peek(syn::token::Bracket) {
        let inner;
        bracketed!(inner in content);
        let dims = parse_dims(&inner)?;
        content.parse::<Token![;]>()?;
        let n = parse_usize(&content)?;
        Ok(ShapeAst {
            dims,
            array: Some(n),
            span,
        })
    } else if content.is_empty() {
        Ok(ShapeAst {
            dims: Vec::new(),
            array: None,
            span,
        })
    } else {
        let first = parse_usize(&content)?;
        if content.peek(Token![;]) {
            // `[; n]` is not valid; `[1; n]`-style scalar arrays are written `[[]; n]`.
            return Err(syn::Error::new(
                content.span(),
                "write an array of scalars as `[[]; n]` and of vectors as `[[m]; n]`",
            ));
        }
        let mut dims = vec![first];
        while !content.is_empty() {
            content.parse::<Token![,]>()?;
            if content.is_empty() {
                break;
            }
            dims.push(parse_usize(&content)?);
        }
        Ok(ShapeAst {
            dims,
            array: None,
            span,
        })
    }
}

fn parse_fields(input: ParseStream) -> syn::Result<Vec<Field>> {
    let mut fields = Vec::new();
    while !input.is_empty() {
        let key: Ident = input.call(Ident::parse_any)?;
        input.parse::<Token![:]>()?;
        let value = if peek_word(input, "keyframes") && {
            let f = input.fork();
            let _ = f.call(Ident::parse_any);
            f.peek(syn::token::Brace)
        } {
            let kw: Ident = input.call(Ident::parse_any)?;
            let content;
            braced!(content in input);
            let mut frames = Vec::new();
            while !content.is_empty() {
                let node = parse_expr(&content)?;
                content.parse::<Token![:]>()?;
                let value = parse_expr(&content)?;
                frames.push((node, value));
                if content.is_empty() {
                    break;
                }
                content.parse::<Token![,]>()?;
            }
            FieldValue::Keyframes(kw.span(), frames)
        } else {
            let a = parse_expr(input)?;
            if input.peek(Token![..=]) {
                input.parse::<Token![..=]>()?;
                FieldValue::Range(a, parse_expr(input)?)
            } else {
                FieldValue::Expr(a)
            }
        };
        fields.push(Field { key, value });
        if input.is_empty() {
            break;
        }
        input.parse::<Token![,]>()?;
    }
    Ok(fields)
}

/// Parses one expression.
pub fn parse_expr(input: ParseStream) -> syn::Result<Expr> {
    let mut lhs = parse_product(input)?;
    loop {
        let op = if input.peek(Token![+]) {
            input.parse::<Token![+]>()?;
            BinOp::Add
        } else if input.peek(Token![-]) && !input.peek(Token![->]) {
            input.parse::<Token![-]>()?;
            BinOp::Sub
        } else {
            return Ok(lhs);
        };
        let rhs = parse_product(input)?;
        lhs = binary(op, lhs, rhs);
    }
}

fn binary(op: BinOp, lhs: Expr, rhs: Expr) -> Expr {
    let span = lhs.span.join(rhs.span).unwrap_or(lhs.span);
    Expr {
        kind: ExprKind::Binary(op, Box::new(lhs), Box::new(rhs)),
        span,
    }
}

fn parse_product(input: ParseStream) -> syn::Result<Expr> {
    let mut lhs = parse_unary(input)?;
    loop {
        let op = if input.peek(Token![*]) {
            input.parse::<Token![*]>()?;
            BinOp::Mul
        } else if input.peek(Token![/]) {
            input.parse::<Token![/]>()?;
            BinOp::Div
        } else {
            return Ok(lhs);
        };
        let rhs = parse_unary(input)?;
        lhs = binary(op, lhs, rhs);
    }
}

fn parse_unary(input: ParseStream) -> syn::Result<Expr> {
    if input.peek(Token![-]) {
        let minus: Token![-] = input.parse()?;
        let inner = parse_unary(input)?;
        let span = minus.span().join(inner.span).unwrap_or(minus.span());
        return Ok(Expr {
            kind: ExprKind::Neg(Box::new(inner)),
            span,
        });
    }
    let base = parse_postfix(input)?;
    if input.peek(Token![^]) {
        input.parse::<Token![^]>()?;
        let exp = parse_unary(input)?;
        return Ok(binary(BinOp::Pow, base, exp));
    }
    Ok(base)
}

fn parse_postfix(input: ParseStream) -> syn::Result<Expr> {
    let mut e = parse_primary(input)?;
    while input.peek(syn::token::Bracket) {
        let content;
        let br = bracketed!(content in input);
        let mut args = Vec::new();
        while !content.is_empty() {
            let lo = if content.peek(Token![..]) || content.peek(Token![..=]) {
                None
            } else {
                Some(parse_expr(&content)?)
            };
            if content.peek(Token![..=]) {
                content.parse::<Token![..=]>()?;
                let hi = parse_expr(&content)?;
                args.push(IndexArg::Range(lo, Some(hi), true));
            } else if content.peek(Token![..]) {
                content.parse::<Token![..]>()?;
                let hi = if content.is_empty() || content.peek(Token![,]) {
                    None
                } else {
                    Some(parse_expr(&content)?)
                };
                args.push(IndexArg::Range(lo, hi, false));
            } else if let Some(lo) = lo {
                args.push(IndexArg::One(lo));
            }
            if content.is_empty() {
                break;
            }
            content.parse::<Token![,]>()?;
        }
        let span = e.span.join(br.span.close()).unwrap_or(e.span);
        e = Expr {
            kind: ExprKind::Index(Box::new(e), args),
            span,
        };
    }
    Ok(e)
}

fn parse_primary(input: ParseStream) -> syn::Result<Expr> {
    let span = input.span();
    if input.peek(syn::LitInt) {
        let lit: syn::LitInt = input.parse()?;
        let v: f64 = lit
            .base10_digits()
            .parse()
            .map_err(|_| syn::Error::new(lit.span(), "integer literal does not fit a number"))?;
        return Ok(Expr {
            kind: ExprKind::Num(v),
            span: lit.span(),
        });
    }
    if input.peek(syn::LitFloat) {
        let lit: syn::LitFloat = input.parse()?;
        let v: f64 = lit.base10_parse()?;
        return Ok(Expr {
            kind: ExprKind::Num(v),
            span: lit.span(),
        });
    }
    if input.peek(syn::token::Paren) {
        let content;
        parenthesized!(content in input);
        let e = parse_expr(&content)?;
        if !content.is_empty() {
            return Err(content.error("expected `)`"));
        }
        return Ok(e);
    }
    if input.peek(syn::token::Bracket) {
        let content;
        let br = bracketed!(content in input);
        let mut elems = Vec::new();
        while !content.is_empty() {
            elems.push(parse_expr(&content)?);
            if content.is_empty() {
                break;
            }
            content.parse::<Token![,]>()?;
        }
        return Ok(Expr {
            kind: ExprKind::Array(elems),
            span: br.span.join(),
        });
    }
    if input.peek(syn::Ident::peek_any) {
        let name: Ident = input.call(Ident::parse_any)?;
        if name == "sum" && input.peek(syn::token::Paren) && {
            let f = input.fork();
            let content;
            let _ = parenthesized!(content in f);
            content.peek(syn::Ident) && content.peek2(Token![in])
        } {
            let content;
            let p = parenthesized!(content in input);
            let index: Ident = content.call(Ident::parse_any)?;
            content.parse::<Token![in]>()?;
            let array: Ident = content.call(Ident::parse_any)?;
            content.parse::<Token![:]>()?;
            let body = parse_expr(&content)?;
            let span = name.span().join(p.span.close()).unwrap_or(name.span());
            return Ok(Expr {
                kind: ExprKind::SumOver(index, array, Box::new(body)),
                span,
            });
        }
        if input.peek(syn::token::Paren) {
            let content;
            let p = parenthesized!(content in input);
            let mut args = Vec::new();
            while !content.is_empty() {
                args.push(parse_expr(&content)?);
                if content.is_empty() {
                    break;
                }
                content.parse::<Token![,]>()?;
            }
            let span = name.span().join(p.span.close()).unwrap_or(name.span());
            return Ok(Expr {
                kind: ExprKind::Call(name, args),
                span,
            });
        }
        return Ok(Expr {
            span: name.span(),
            kind: ExprKind::Name(name),
        });
    }
    Err(syn::Error::new(span, "expected an expression"))
}
