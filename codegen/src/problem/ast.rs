//! Syntax tree of a problem description, with the span of every node.

use proc_macro2::{Ident, Span};

/// A whole problem description: `problem NAME;` followed by items.
#[derive(Debug, Clone)]
pub struct Problem {
    /// Problem name (the generated module / crate name).
    pub name: Ident,
    /// Items in source order.
    pub items: Vec<Item>,
}

/// State or control.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum VarKind {
    /// A state (has dynamics).
    State,
    /// A control input.
    Control,
}

/// One top-level item.
#[derive(Debug, Clone)]
pub enum Item {
    /// `settings { key: value, ... }`.
    Settings(Vec<Field>),
    /// `const NAME = expr;` (evaluated at generation time).
    Const {
        /// Bound name.
        name: Ident,
        /// Value.
        value: Expr,
    },
    /// `let NAME = expr;` (a named subexpression of states, controls, parameters).
    Let {
        /// Bound name.
        name: Ident,
        /// Value.
        value: Expr,
    },
    /// `param NAME: SHAPE = default;` (a runtime parameter).
    Param {
        /// Parameter name.
        name: Ident,
        /// Declared shape.
        shape: ShapeAst,
        /// Default value.
        value: Expr,
    },
    /// `state NAME: SHAPE { ... }` or `control NAME: SHAPE { ... }`.
    Var {
        /// State or control.
        kind: VarKind,
        /// Variable name.
        name: Ident,
        /// Declared shape (`None`: scalar).
        shape: Option<ShapeAst>,
        /// Clauses (`bounds`, `initial`, `final`, `guess`).
        fields: Vec<Field>,
    },
    /// `time { ... }`.
    Time {
        /// Span of the keyword.
        span: Span,
        /// Clauses (`final`, `bounds`, `guess`, `dilation`).
        fields: Vec<Field>,
    },
    /// `dynamics { d/dt NAME = expr; ... }`.
    Dynamics(Vec<Equation>),
    /// `constraint NAME ...;`.
    Constraint(ConstraintAst),
    /// `minimize expr;` or `maximize expr;`.
    Objective {
        /// True for `maximize`.
        maximize: bool,
        /// Objective expression.
        expr: Expr,
    },
}

/// One dynamics equation `d/dt name = rhs;`.
#[derive(Debug, Clone)]
pub struct Equation {
    /// The state being defined.
    pub state: Ident,
    /// Its time derivative.
    pub rhs: Expr,
}

/// A declared shape: `[n]`, `[m, n]`, `[[n]; k]`, `[[m, n]; k]`.
#[derive(Debug, Clone)]
pub struct ShapeAst {
    /// Dimensions of one element (empty: scalar).
    pub dims: Vec<usize>,
    /// Array length, for arrays of elements.
    pub array: Option<usize>,
    /// Span of the whole shape.
    pub span: Span,
}

/// `key: value` clause inside a block.
#[derive(Debug, Clone)]
pub struct Field {
    /// Key.
    pub key: Ident,
    /// Value.
    pub value: FieldValue,
}

/// The value of a clause.
#[derive(Debug, Clone)]
pub enum FieldValue {
    /// A plain expression (includes words such as `free`, `minimize`, `foh`).
    Expr(Expr),
    /// `lo ..= hi`.
    Range(Expr, Expr),
    /// `keyframes { node: value, ... }`.
    Keyframes(Span, Vec<(Expr, Expr)>),
}

impl FieldValue {
    /// Span of the value.
    pub fn span(&self) -> Span {
        match self {
            FieldValue::Expr(e) => e.span,
            FieldValue::Range(a, b) => a.span.join(b.span).unwrap_or(a.span),
            FieldValue::Keyframes(s, _) => *s,
        }
    }
}

/// Where a constraint holds.
#[derive(Debug, Clone)]
pub enum Where {
    /// At the listed nodes (entries are node expressions or ranges).
    At(Vec<NodeSel>),
    /// At every node.
    All,
    /// At the first node.
    Initial,
    /// At the last node.
    Final,
    /// Continuously in time, through an integral state of the named group.
    Ctcs(Option<Ident>),
}

/// One entry of an `at [...]` list.
#[derive(Debug, Clone)]
pub enum NodeSel {
    /// A single node.
    One(Expr),
    /// `a..b` or `a..=b`.
    Range(Expr, Expr, bool),
}

/// Comparison of a constraint.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Rel {
    /// `<=`
    Le,
    /// `>=`
    Ge,
    /// `==`
    Eq,
}

/// Convexity tag written by the user.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Tag {
    /// `convex`
    Convex,
    /// `nonconvex`
    Nonconvex,
}

/// `constraint NAME [i in ARRAY] WHERE: lhs REL rhs [, TAG];`
#[derive(Debug, Clone)]
pub struct ConstraintAst {
    /// Constraint name.
    pub name: Ident,
    /// Loop over a parameter array: (index name, array name).
    pub over: Option<(Ident, Ident)>,
    /// Where it holds.
    pub place: Where,
    /// Left-hand side.
    pub lhs: Expr,
    /// Comparison.
    pub rel: Rel,
    /// Right-hand side.
    pub rhs: Expr,
    /// Optional tag and its span.
    pub tag: Option<(Tag, Span)>,
    /// Span of the keyword.
    pub span: Span,
}

/// An expression with its span.
#[derive(Debug, Clone)]
pub struct Expr {
    /// What it is.
    pub kind: ExprKind,
    /// Where it is.
    pub span: Span,
}

/// Binary operators.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BinOp {
    /// `+`
    Add,
    /// `-`
    Sub,
    /// `*`
    Mul,
    /// `/`
    Div,
    /// `^`
    Pow,
}

/// One index of `a[...]`.
#[derive(Debug, Clone)]
pub enum IndexArg {
    /// A single index.
    One(Expr),
    /// `a..b`, `a..=b`, `..b`, `a..`.
    Range(Option<Expr>, Option<Expr>, bool),
}

/// Expression variants.
#[derive(Debug, Clone)]
pub enum ExprKind {
    /// Number literal.
    Num(f64),
    /// A name.
    Name(Ident),
    /// `f(args)`.
    Call(Ident, Vec<Expr>),
    /// `[a, b, c]` (a matrix when the elements are vectors).
    Array(Vec<Expr>),
    /// `a[i]`, `a[i, j]`, `a[1..3]`.
    Index(Box<Expr>, Vec<IndexArg>),
    /// `-a`.
    Neg(Box<Expr>),
    /// `a op b`.
    Binary(BinOp, Box<Expr>, Box<Expr>),
    /// `sum(i in ARRAY: body)`: a sum over the elements of a parameter array.
    SumOver(Ident, Ident, Box<Expr>),
}
