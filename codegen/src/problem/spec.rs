//! Checking: syntax tree to a checked [`Spec`] with names resolved, shapes
//! checked and every expression built into the symbolic DAG. All errors of
//! a problem are gathered in one pass.

use super::ast::{self, *};
use super::dag::{Dag, Elem, Func, Leaf, NodeId, Op};
use super::diag::Diagnostic;
use proc_macro2::Span;
use std::collections::HashMap;

/// Shape of a language-level value.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Shape {
    /// A number.
    Scalar,
    /// A column vector.
    Vector(usize),
    /// A row-major matrix.
    Matrix(usize, usize),
}

impl Shape {
    /// Number of scalars.
    pub fn len(self) -> usize {
        match self {
            Shape::Scalar => 1,
            Shape::Vector(n) => n,
            Shape::Matrix(m, n) => m * n,
        }
    }

    /// True when it holds no scalar.
    pub fn is_empty(self) -> bool {
        self.len() == 0
    }

    fn from_dims(d: &[usize]) -> Option<Shape> {
        match d {
            [] => Some(Shape::Scalar),
            [n] => Some(Shape::Vector(*n)),
            [m, n] => Some(Shape::Matrix(*m, *n)),
            _ => None,
        }
    }

    /// Dimensions (`[]`, `[n]`, `[m, n]`).
    pub fn dims(self) -> Vec<usize> {
        match self {
            Shape::Scalar => vec![],
            Shape::Vector(n) => vec![n],
            Shape::Matrix(m, n) => vec![m, n],
        }
    }
}

impl std::fmt::Display for Shape {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Shape::Scalar => write!(f, "scalar"),
            Shape::Vector(n) => write!(f, "vector [{n}]"),
            Shape::Matrix(m, n) => write!(f, "matrix [{m}, {n}]"),
        }
    }
}

/// A shaped value: row-major scalars in the DAG.
#[derive(Debug, Clone)]
pub struct Value {
    /// Its shape.
    pub shape: Shape,
    /// Its scalars.
    pub data: Vec<NodeId>,
}

/// Control interpolation within an interval.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Hold {
    /// First-order hold (linear between nodes).
    Foh,
    /// Zero-order hold (constant over each interval).
    Zoh,
}

/// Solver settings; every field has a default.
#[derive(Debug, Clone)]
pub struct Settings {
    /// Number of nodes N.
    pub nodes: usize,
    /// Control hold.
    pub discretization: Hold,
    /// RK4 substeps per interval.
    pub substeps: usize,
    /// Trust-region (proximal) weight.
    pub trust_region_weight: f64,
    /// Virtual-control weight.
    pub virtual_control_weight: f64,
    /// Virtual-buffer weight.
    pub virtual_buffer_weight: f64,
    /// Objective weight.
    pub cost_weight: f64,
    /// Convergence tolerance on the trust-region step.
    pub tol_trust_region: f64,
    /// Convergence tolerance on the virtual control.
    pub tol_virtual_control: f64,
    /// Convergence tolerance on the virtual buffers.
    pub tol_virtual_buffer: f64,
    /// Iteration limit.
    pub max_iterations: usize,
    /// Allowed increment of each CTCS integral state per interval.
    pub ctcs_tolerance: f64,
    /// Also impose finite state bounds continuously (CTCS).
    pub bounds_ctcs: bool,
    /// Emit `Real = f32` (setting `scalar: f32`) instead of `f64`.
    pub single_precision: bool,
    /// Factor by which the adaptive trust-region weight grows or shrinks.
    pub trust_region_factor: f64,
    /// Largest ratio between the adapted and the initial weight.
    pub max_weight_scaling: f64,
    /// Ruiz equilibration of each conic subproblem (setting
    /// `equilibration: false` turns it off for subproblems that the
    /// scaling from the bounds already conditions well).
    pub equilibration: bool,
    /// Iterative refinement of each Newton solve of the conic subproblems
    /// (setting `refinement: false` turns it off in double precision: the
    /// directions then carry the static regularization's error, the
    /// stopping tests stay on the true residuals; single precision always
    /// refines).
    pub refinement: bool,
    /// Relative and absolute tolerance of the iterative refinement of each
    /// Newton solve of the conic subproblems (setting
    /// `refinement_tolerance`; `None`: the conic solver's default).
    pub refinement_tolerance: Option<f64>,
    /// Gap and feasibility tolerance of the conic subproblems (setting
    /// `subproblem_tolerance`; `None`: the conic solver's default, 1e-8).
    pub subproblem_tolerance: Option<f64>,
    /// End-game threshold on the trust-region step (setting
    /// `endgame_step`, same units as `tol_trust_region`; zero, the
    /// default: no end-game): the subproblem after a step at most this
    /// large is solved to `endgame_tolerance` and, with `endgame_refine`,
    /// built on the integration with twice the RK4 substeps, so only the
    /// last subproblems pay for the accuracy of the returned iterate.
    pub endgame_step: f64,
    /// Gap and feasibility tolerance of the end-game subproblems (setting
    /// `endgame_tolerance`; `None`: `subproblem_tolerance`).
    pub endgame_tolerance: Option<f64>,
    /// End-game subproblems linearized with twice the RK4 substeps
    /// (setting `endgame_refine: true`).
    pub endgame_refine: bool,
}

impl Default for Settings {
    fn default() -> Self {
        Self {
            nodes: 20,
            discretization: Hold::Foh,
            substeps: 10,
            trust_region_weight: 0.1,
            virtual_control_weight: 1.0,
            virtual_buffer_weight: 1.0,
            cost_weight: 0.01,
            tol_trust_region: 1e-4,
            tol_virtual_control: 1e-8,
            tol_virtual_buffer: 1e-4,
            max_iterations: 200,
            ctcs_tolerance: 1e-4,
            bounds_ctcs: false,
            single_precision: false,
            trust_region_factor: 2.0,
            max_weight_scaling: 100.0,
            equilibration: true,
            refinement: true,
            refinement_tolerance: None,
            subproblem_tolerance: None,
            endgame_step: 0.0,
            endgame_tolerance: None,
            endgame_refine: false,
        }
    }
}

/// A runtime parameter.
#[derive(Debug, Clone)]
pub struct ParamSpec {
    /// Name.
    pub name: String,
    /// Shape of one element.
    pub shape: Shape,
    /// Array length, for arrays of elements.
    pub array: Option<usize>,
    /// Default value, flat row-major, elements concatenated.
    pub default: Vec<f64>,
}

/// Condition on a state at the first or last node.
#[derive(Debug, Clone, PartialEq)]
pub enum Boundary {
    /// Fixed value (one per component).
    Fixed(Vec<f64>),
    /// Free.
    Free,
    /// Some components fixed (`Some`), the others free.
    Mixed(Vec<Option<f64>>),
    /// Free, and minimized (scalar states).
    Minimize,
    /// Free, and maximized (scalar states).
    Maximize,
}

/// A state or control vector.
#[derive(Debug, Clone)]
pub struct VarSpec {
    /// Name.
    pub name: String,
    /// State or control.
    pub kind: VarKind,
    /// Shape (scalar or vector).
    pub shape: Shape,
    /// First component in the state or control vector.
    pub offset: usize,
    /// Lower bounds (`None`: inactive).
    pub lower: Vec<Option<f64>>,
    /// Upper bounds (`None`: inactive).
    pub upper: Vec<Option<f64>>,
    /// Condition at the first node (states).
    pub initial: Boundary,
    /// Condition at the last node (states).
    pub final_: Boundary,
    /// Guess per node (N rows).
    pub guess: Vec<Vec<f64>>,
}

/// Final time.
#[derive(Debug, Clone, PartialEq)]
pub enum FinalTime {
    /// Fixed.
    Fixed(f64),
    /// Free within bounds, with a guess; `minimize` adds it to the objective.
    Free {
        /// Lower bound.
        lower: f64,
        /// Upper bound.
        upper: f64,
        /// Guess.
        guess: f64,
    },
}

/// Time description.
#[derive(Debug, Clone)]
pub struct TimeSpec {
    /// Final time.
    pub final_time: FinalTime,
    /// Bounds of the time-dilation factor s.
    pub dilation: (f64, f64),
}

/// Where a constraint holds.
#[derive(Debug, Clone, PartialEq)]
pub enum Place {
    /// At nodes: (node, loop index) pairs.
    Nodes(Vec<(usize, usize)>),
    /// Continuously, through the integral state of the named group.
    Ctcs(String),
}

/// Norm of a cone constraint.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Norm {
    /// 1-norm.
    One,
    /// Euclidean norm.
    Two,
    /// Infinity norm.
    Inf,
}

/// Form of a constraint's map `c`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Form {
    /// Every row `c_i <= 0`.
    NonPositive,
    /// Every row `c_i == 0`.
    Zero,
    /// `||c[1..]|| <= c[0]`.
    Cone(Norm),
}

/// Convexity class of a constraint.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Class {
    /// Affine or a norm cone of affine maps: kept exactly.
    Convex,
    /// A norm cone of a nonlinear inner map: only the map is linearized.
    ConvexOverNonlinear,
    /// Linearized, with a penalized buffer.
    Nonconvex,
}

/// A checked constraint.
#[derive(Debug, Clone)]
pub struct ConstraintSpec {
    /// Name.
    pub name: String,
    /// Parameter array it loops over.
    pub over: Option<usize>,
    /// Loop length (1 without a loop).
    pub count: usize,
    /// Where it holds.
    pub place: Place,
    /// Form of the map.
    pub form: Form,
    /// Convexity class.
    pub class: Class,
    /// The map `c(x, u, p)` (rows).
    pub map: Vec<NodeId>,
}

/// One objective term.
#[derive(Debug, Clone)]
pub enum ObjTerm {
    /// Weight times the final time.
    Time(f64),
    /// Weight times a state component at the last node.
    Final(usize, f64),
    /// Weight times the integral of a running cost.
    Integral(NodeId, f64),
}

/// A checked problem.
#[derive(Debug, Clone)]
pub struct Spec {
    /// Name.
    pub name: String,
    /// Settings.
    pub settings: Settings,
    /// States, in declaration order.
    pub states: Vec<VarSpec>,
    /// Controls, in declaration order.
    pub controls: Vec<VarSpec>,
    /// Runtime parameters.
    pub params: Vec<ParamSpec>,
    /// Time.
    pub time: TimeSpec,
    /// The expression graph.
    pub dag: Dag,
    /// Time derivative of every state component (undilated).
    pub dynamics: Vec<NodeId>,
    /// Constraints.
    pub constraints: Vec<ConstraintSpec>,
    /// Objective terms.
    pub objective: Vec<ObjTerm>,
}

impl Spec {
    /// Number of state components.
    pub fn nx(&self) -> usize {
        self.states.iter().map(|v| v.shape.len()).sum()
    }
    /// Number of control components.
    pub fn nu(&self) -> usize {
        self.controls.iter().map(|v| v.shape.len()).sum()
    }
}

#[derive(Clone)]
enum Binding {
    Const(Value),
    Let(Value),
    Param(usize),
    Var(VarKind, usize),
}

#[derive(Clone, Copy)]
enum LoopCtx {
    /// Symbolic loop index over the given parameter array.
    Symbolic(usize),
    /// Concrete value (node expressions).
    Concrete(usize),
}

#[derive(Clone, Copy)]
struct Ctx<'a> {
    /// States, controls, parameters and lets are visible.
    symbols: bool,
    /// Loop variable name and its meaning.
    loop_var: Option<(&'a str, LoopCtx)>,
}

const CONST_CTX: Ctx<'static> = Ctx {
    symbols: false,
    loop_var: None,
};

struct Checker {
    dag: Dag,
    errors: Vec<Diagnostic>,
    names: HashMap<String, Binding>,
    params: Vec<ParamSpec>,
    states: Vec<VarSpec>,
    controls: Vec<VarSpec>,
    settings: Settings,
    time_state: Option<usize>,
}

type R<T> = Result<T, ()>;

const FUNCTIONS: &[&str] = &[
    "sin",
    "cos",
    "tan",
    "asin",
    "acos",
    "atan",
    "atan2",
    "sqrt",
    "exp",
    "ln",
    "abs",
    "min",
    "max",
    "dot",
    "cross",
    "norm1",
    "norm2",
    "norm_inf",
    "sum",
    "sumsq",
    "qdcm",
    "qmul",
    "omega",
    "skew",
    "diag",
    "eye",
    "transpose",
    "zeros",
    "ones",
];

impl Checker {
    fn err(&mut self, span: Span, msg: impl Into<String>) {
        self.errors.push(Diagnostic::new(span, msg));
    }

    fn fail<T>(&mut self, span: Span, msg: impl Into<String>) -> R<T> {
        self.err(span, msg);
        Err(())
    }

    fn bind(&mut self, name: &proc_macro2::Ident, b: Binding) {
        let s = name.to_string();
        if self.names.contains_key(&s) || s == "pi" || s == "inf" || s == "N" {
            self.err(name.span(), format!("`{s}` is already defined"));
        }
        if FUNCTIONS.contains(&s.as_str()) {
            self.err(
                name.span(),
                format!("`{s}` is the name of a built-in function"),
            );
        }
        self.names.insert(s, b);
    }

    fn konst(&mut self, v: f64) -> NodeId {
        self.dag.constant(v)
    }

    fn scalar(&mut self, v: f64) -> Value {
        Value {
            shape: Shape::Scalar,
            data: vec![self.konst(v)],
        }
    }

    /// Numbers of a value that must be known at generation time.
    fn numbers(&mut self, v: &Value, span: Span, what: &str) -> R<Vec<f64>> {
        let mut out = Vec::with_capacity(v.data.len());
        for &d in &v.data {
            match self.dag.as_const(d) {
                Some(x) => out.push(x),
                None => {
                    return self.fail(
                        span,
                        format!("{what} must be a constant known at generation time"),
                    );
                }
            }
        }
        Ok(out)
    }

    fn const_number(&mut self, e: &Expr, ctx: Ctx) -> R<f64> {
        let v = self.eval(e, ctx)?;
        if v.shape != Shape::Scalar {
            return self.fail(e.span, format!("expected a number, found a {}", v.shape));
        }
        let n = self.numbers(&v, e.span, "this value")?;
        Ok(n[0])
    }

    fn const_index(&mut self, e: &Expr, ctx: Ctx) -> R<usize> {
        let x = self.const_number(e, ctx)?;
        if x < 0.0 || x.fract() != 0.0 || x > 1e9 {
            return self.fail(
                e.span,
                format!("expected a non-negative integer, found {x}"),
            );
        }
        Ok(x as usize)
    }

    fn map1(&mut self, v: &Value, f: impl Fn(&mut Dag, NodeId) -> NodeId) -> Value {
        Value {
            shape: v.shape,
            data: v.data.iter().map(|&d| f(&mut self.dag, d)).collect(),
        }
    }

    /// Element-wise binary operation with scalar broadcasting.
    fn zip(
        &mut self,
        a: &Value,
        b: &Value,
        span: Span,
        what: &str,
        f: impl Fn(&mut Dag, NodeId, NodeId) -> NodeId,
    ) -> R<Value> {
        let shape = if a.shape == b.shape {
            a.shape
        } else if a.shape == Shape::Scalar {
            b.shape
        } else if b.shape == Shape::Scalar {
            a.shape
        } else {
            return self.fail(
                span,
                format!("shape mismatch in {what}: {} and {}", a.shape, b.shape),
            );
        };
        let n = shape.len();
        let get = |v: &Value, i: usize| {
            if v.shape == Shape::Scalar {
                v.data[0]
            } else {
                v.data[i]
            }
        };
        let data = (0..n)
            .map(|i| f(&mut self.dag, get(a, i), get(b, i)))
            .collect();
        Ok(Value { shape, data })
    }

    fn lookup(&mut self, name: &proc_macro2::Ident, ctx: Ctx) -> R<Value> {
        let s = name.to_string();
        if let Some((lv, lc)) = ctx.loop_var
            && s == lv
        {
            return match lc {
                LoopCtx::Concrete(i) => Ok(self.scalar(i as f64)),
                _ => self.fail(
                    name.span(),
                    format!(
                        "the loop index `{s}` can only select an element of the array it runs over"
                    ),
                ),
            };
        }
        match s.as_str() {
            "pi" => return Ok(self.scalar(std::f64::consts::PI)),
            "N" => {
                let n = self.settings.nodes as f64;
                return Ok(self.scalar(n));
            }
            _ => {}
        }
        match self.names.get(&s).cloned() {
            Some(Binding::Const(v)) => Ok(v),
            Some(_) if !ctx.symbols => self.fail(
                name.span(),
                format!("`{s}` is not a constant; only constants can be used here"),
            ),
            Some(Binding::Let(v)) => Ok(v),
            Some(Binding::Var(kind, i)) => {
                let var = match kind {
                    VarKind::State => &self.states[i],
                    VarKind::Control => &self.controls[i],
                };
                let (shape, off, len) = (var.shape, var.offset, var.shape.len());
                let data = (off..off + len)
                    .map(|k| {
                        self.dag.leaf(match kind {
                            VarKind::State => Leaf::State(k as u32),
                            VarKind::Control => Leaf::Control(k as u32),
                        })
                    })
                    .collect();
                Ok(Value { shape, data })
            }
            Some(Binding::Param(i)) => {
                let p = &self.params[i];
                if p.array.is_some() {
                    return self.fail(
                        name.span(),
                        format!("`{s}` is an array of parameters; select an element with `{s}[i]`"),
                    );
                }
                Ok(self.param_elem(i, Elem::Whole))
            }
            None if s == "t" && ctx.symbols => {
                // Time itself: a hidden state with t(0) = 0 and dt/dt = 1.
                let offset = self.states.iter().map(|v| v.shape.len()).sum();
                let idx = self.states.len();
                self.states.push(VarSpec {
                    name: "t".into(),
                    kind: VarKind::State,
                    shape: Shape::Scalar,
                    offset,
                    lower: vec![None],
                    upper: vec![None],
                    initial: Boundary::Fixed(vec![0.0]),
                    final_: Boundary::Free,
                    guess: Vec::new(),
                });
                self.names.insert(s, Binding::Var(VarKind::State, idx));
                self.time_state = Some(idx);
                self.lookup(name, ctx)
            }
            None => {
                let hint = if FUNCTIONS.contains(&s.as_str()) {
                    format!("`{s}` is a function; call it with `{s}(...)`")
                } else {
                    format!("unknown name `{s}`")
                };
                self.fail(name.span(), hint)
            }
        }
    }

    fn param_elem(&mut self, i: usize, elem: Elem) -> Value {
        let shape = self.params[i].shape;
        let data = (0..shape.len())
            .map(|k| {
                self.dag.leaf(Leaf::Param {
                    param: i as u32,
                    elem,
                    offset: k as u32,
                })
            })
            .collect();
        Value { shape, data }
    }

    fn eval(&mut self, e: &Expr, ctx: Ctx) -> R<Value> {
        let v = self.eval_expr(e, ctx)?;
        let dag = &self.dag;
        if v.data
            .iter()
            .any(|&d| dag.as_const(d).is_some_and(|c| !c.is_finite()))
        {
            return self.fail(e.span, "this expression evaluates to NaN or infinity");
        }
        Ok(v)
    }

    fn eval_expr(&mut self, e: &Expr, ctx: Ctx) -> R<Value> {
        match &e.kind {
            ExprKind::Num(v) => Ok(self.scalar(*v)),
            ExprKind::Name(n) => self.lookup(n, ctx),
            ExprKind::Neg(a) => {
                let v = self.eval(a, ctx)?;
                Ok(self.map1(&v, |d, x| d.neg(x)))
            }
            ExprKind::Binary(op, a, b) => {
                let (va, vb) = (self.eval(a, ctx), self.eval(b, ctx));
                let (va, vb) = (va?, vb?);
                self.binary(*op, &va, &vb, e.span, b.span)
            }
            ExprKind::Array(elems) => self.array(elems, e.span, ctx),
            ExprKind::Index(base, args) => self.index(base, args, e.span, ctx),
            ExprKind::Call(f, args) => self.call(f, args, e.span, ctx),
            ExprKind::SumOver(index, array, body) => {
                if !ctx.symbols {
                    return self.fail(e.span, "a sum over a parameter array is not a constant");
                }
                if ctx.loop_var.is_some() {
                    return self.fail(
                        e.span,
                        "a sum over a parameter array cannot be nested in another loop",
                    );
                }
                let pi = match self.names.get(&array.to_string()).cloned() {
                    Some(Binding::Param(pi)) if self.params[pi].array.is_some() => pi,
                    _ => {
                        return self
                            .fail(array.span(), format!("`{array}` is not an array parameter"));
                    }
                };
                let count = self.params[pi].array.unwrap_or(0) as u32;
                let name = index.to_string();
                let inner = Ctx {
                    symbols: true,
                    loop_var: Some((name.as_str(), LoopCtx::Symbolic(pi))),
                };
                let v = self.eval(body, inner)?;
                Ok(self.map1(&v, |d, x| d.op(Op::LoopSum(x, count))))
            }
        }
    }

    fn array(&mut self, elems: &[Expr], span: Span, ctx: Ctx) -> R<Value> {
        let mut vals = Vec::new();
        let mut bad = false;
        for el in elems {
            match self.eval(el, ctx) {
                Ok(v) => vals.push((v, el.span)),
                Err(()) => bad = true,
            }
        }
        if bad {
            return Err(());
        }
        let Some(first) = vals.first() else {
            return Ok(Value {
                shape: Shape::Vector(0),
                data: vec![],
            });
        };
        match first.0.shape {
            Shape::Scalar => {
                let mut data = Vec::new();
                for (v, s) in &vals {
                    if v.shape != Shape::Scalar {
                        return self.fail(
                            *s,
                            format!(
                                "every element of a vector literal must be a number; found a {}",
                                v.shape
                            ),
                        );
                    }
                    data.push(v.data[0]);
                }
                Ok(Value {
                    shape: Shape::Vector(data.len()),
                    data,
                })
            }
            Shape::Vector(n) => {
                let mut data = Vec::new();
                for (v, s) in &vals {
                    if v.shape != Shape::Vector(n) {
                        return self.fail(
                            *s,
                            format!(
                                "every row of a matrix literal must be a vector [{n}]; found a {}",
                                v.shape
                            ),
                        );
                    }
                    data.extend_from_slice(&v.data);
                }
                Ok(Value {
                    shape: Shape::Matrix(vals.len(), n),
                    data,
                })
            }
            Shape::Matrix(..) => self.fail(
                span,
                "arrays of matrices are only allowed as parameter values",
            ),
        }
    }

    fn binary(&mut self, op: BinOp, a: &Value, b: &Value, span: Span, bspan: Span) -> R<Value> {
        match op {
            BinOp::Add => self.zip(a, b, span, "`+`", |d, x, y| d.add(x, y)),
            BinOp::Sub => self.zip(a, b, span, "`-`", |d, x, y| d.sub(x, y)),
            BinOp::Div => self.zip(a, b, span, "`/`", |d, x, y| d.div(x, y)),
            BinOp::Mul => match (a.shape, b.shape) {
                (Shape::Matrix(m, k), Shape::Vector(n)) => {
                    if k != n {
                        return self.fail(
                            span,
                            format!("shape mismatch in matrix-vector product: matrix [{m}, {k}] times vector [{n}]"),
                        );
                    }
                    let data = (0..m)
                        .map(|i| {
                            let terms: Vec<_> = (0..k)
                                .map(|j| self.dag.mul(a.data[i * k + j], b.data[j]))
                                .collect();
                            self.dag.sum(&terms)
                        })
                        .collect();
                    Ok(Value {
                        shape: Shape::Vector(m),
                        data,
                    })
                }
                (Shape::Matrix(m, k), Shape::Matrix(k2, n)) => {
                    if k != k2 {
                        return self.fail(
                            span,
                            format!(
                                "shape mismatch in matrix product: [{m}, {k}] times [{k2}, {n}]"
                            ),
                        );
                    }
                    let mut data = Vec::with_capacity(m * n);
                    for i in 0..m {
                        for j in 0..n {
                            let terms: Vec<_> = (0..k)
                                .map(|l| self.dag.mul(a.data[i * k + l], b.data[l * n + j]))
                                .collect();
                            data.push(self.dag.sum(&terms));
                        }
                    }
                    Ok(Value {
                        shape: Shape::Matrix(m, n),
                        data,
                    })
                }
                (Shape::Vector(_), Shape::Matrix(..)) => self.fail(
                    span,
                    "a vector times a matrix is not defined; write `transpose(M) * v`",
                ),
                _ => self.zip(a, b, span, "`*`", |d, x, y| d.mul(x, y)),
            },
            BinOp::Pow => {
                if b.shape != Shape::Scalar {
                    return self.fail(
                        bspan,
                        format!("the exponent must be a number, found a {}", b.shape),
                    );
                }
                let e = b.data[0];
                Ok(self.map1(a, |d, x| d.op(Op::Powf(x, e))))
            }
        }
    }

    fn index(&mut self, base: &Expr, args: &[IndexArg], span: Span, ctx: Ctx) -> R<Value> {
        // Element selection in a parameter array.
        if let ExprKind::Name(n) = &base.kind
            && let Some(Binding::Param(pi)) = self.names.get(&n.to_string()).cloned()
            && let Some(count) = self.params[pi].array
        {
            if !ctx.symbols {
                return self.fail(
                    n.span(),
                    format!("`{n}` is not a constant; only constants can be used here"),
                );
            }
            let Some(IndexArg::One(first)) = args.first() else {
                return self.fail(span, format!("select one element of `{n}` with `{n}[i]`"));
            };
            let elem = match (&first.kind, ctx.loop_var) {
                (ExprKind::Name(i), Some((lv, LoopCtx::Symbolic(arr)))) if i == lv => {
                    if arr != pi {
                        let arr_name = self.params[arr].name.clone();
                        let (c1, c2) = (self.params[arr].array, Some(count));
                        if c1 != c2 {
                            return self.fail(
                                first.span,
                                format!("`{lv}` runs over `{arr_name}` ({} elements) but `{n}` has {count}", c1.unwrap_or(0)),
                            );
                        }
                    }
                    Elem::Loop
                }
                _ => {
                    let k = self.const_index(first, ctx)?;
                    if k >= count {
                        return self.fail(
                            first.span,
                            format!("index {k} is out of range for `{n}` with {count} elements"),
                        );
                    }
                    Elem::Fixed(k as u32)
                }
            };
            let v = self.param_elem(pi, elem);
            return if args.len() > 1 {
                self.apply_index(v, &args[1..], span, ctx)
            } else {
                Ok(v)
            };
        }
        let v = self.eval(base, ctx)?;
        self.apply_index(v, args, span, ctx)
    }

    fn range_of(&mut self, a: &IndexArg, len: usize, ctx: Ctx) -> R<(usize, usize, bool)> {
        match a {
            IndexArg::One(e) => {
                let k = self.const_index(e, ctx)?;
                if k >= len {
                    return self.fail(
                        e.span,
                        format!("index {k} is out of range for length {len}"),
                    );
                }
                Ok((k, k + 1, true))
            }
            IndexArg::Range(lo, hi, incl) => {
                let l = match lo {
                    Some(e) => self.const_index(e, ctx)?,
                    None => 0,
                };
                let h = match hi {
                    Some(e) => self.const_index(e, ctx)? + usize::from(*incl),
                    None => len,
                };
                if l > h || h > len {
                    let s = lo
                        .as_ref()
                        .or(hi.as_ref())
                        .map(|e| e.span)
                        .unwrap_or_else(Span::call_site);
                    return self.fail(
                        s,
                        format!("range {l}..{h} is out of bounds for length {len}"),
                    );
                }
                Ok((l, h, false))
            }
        }
    }

    fn apply_index(&mut self, v: Value, args: &[IndexArg], span: Span, ctx: Ctx) -> R<Value> {
        match (v.shape, args) {
            (Shape::Vector(n), [a]) => {
                let (l, h, single) = self.range_of(a, n, ctx)?;
                let data = v.data[l..h].to_vec();
                Ok(Value {
                    shape: if single {
                        Shape::Scalar
                    } else {
                        Shape::Vector(h - l)
                    },
                    data,
                })
            }
            (Shape::Matrix(m, n), [a]) => {
                let (l, h, single) = self.range_of(a, m, ctx)?;
                let data = v.data[l * n..h * n].to_vec();
                Ok(Value {
                    shape: if single {
                        Shape::Vector(n)
                    } else {
                        Shape::Matrix(h - l, n)
                    },
                    data,
                })
            }
            (Shape::Matrix(m, n), [a, b]) => {
                let (l, h, s1) = self.range_of(a, m, ctx)?;
                let (l2, h2, s2) = self.range_of(b, n, ctx)?;
                let mut data = Vec::new();
                for i in l..h {
                    for j in l2..h2 {
                        data.push(v.data[i * n + j]);
                    }
                }
                let shape = match (s1, s2) {
                    (true, true) => Shape::Scalar,
                    (true, false) => Shape::Vector(h2 - l2),
                    (false, true) => Shape::Vector(h - l),
                    (false, false) => Shape::Matrix(h - l, h2 - l2),
                };
                Ok(Value { shape, data })
            }
            (Shape::Matrix(m, _), [_, _, ..]) | (Shape::Vector(m), [_, _, ..]) => {
                let _ = m;
                self.fail(span, format!("too many indices for a {}", v.shape))
            }
            (s, _) => self.fail(span, format!("cannot index a {s}")),
        }
    }

    fn args(&mut self, args: &[Expr], ctx: Ctx) -> R<Vec<Value>> {
        let mut out = Vec::new();
        let mut bad = false;
        for a in args {
            match self.eval(a, ctx) {
                Ok(v) => out.push(v),
                Err(()) => bad = true,
            }
        }
        if bad { Err(()) } else { Ok(out) }
    }

    fn vector_arg(&mut self, v: &Value, span: Span, fname: &str, len: Option<usize>) -> R<()> {
        match (v.shape, len) {
            (Shape::Vector(n), Some(l)) if n == l => Ok(()),
            (Shape::Vector(_), None) => Ok(()),
            (s, Some(l)) => self.fail(
                span,
                format!("`{fname}` expects a vector [{l}], found a {s}"),
            ),
            (s, None) => self.fail(span, format!("`{fname}` expects a vector, found a {s}")),
        }
    }

    fn call(&mut self, f: &proc_macro2::Ident, args: &[Expr], span: Span, ctx: Ctx) -> R<Value> {
        let name = f.to_string();
        let arity = |n: usize, s: &mut Self| -> R<()> {
            if args.len() != n {
                s.fail(
                    span,
                    format!(
                        "`{name}` takes {n} argument{}, found {}",
                        if n == 1 { "" } else { "s" },
                        args.len()
                    ),
                )
            } else {
                Ok(())
            }
        };
        let unary = match name.as_str() {
            "sin" => Some(Func::Sin),
            "cos" => Some(Func::Cos),
            "tan" => Some(Func::Tan),
            "asin" => Some(Func::Asin),
            "acos" => Some(Func::Acos),
            "atan" => Some(Func::Atan),
            "sqrt" => Some(Func::Sqrt),
            "exp" => Some(Func::Exp),
            "ln" => Some(Func::Ln),
            "abs" => Some(Func::Abs),
            _ => None,
        };
        if let Some(func) = unary {
            arity(1, self)?;
            let v = self.args(args, ctx)?;
            return Ok(self.map1(&v[0], |d, x| d.call(func, x)));
        }
        match name.as_str() {
            "atan2" | "min" | "max" if args.len() == 2 => {
                let v = self.args(args, ctx)?;
                let mk = match name.as_str() {
                    "atan2" => Op::Atan2 as fn(NodeId, NodeId) -> Op,
                    "min" => Op::Min,
                    _ => Op::Max,
                };
                self.zip(&v[0], &v[1], span, &format!("`{name}`"), |d, x, y| {
                    d.op(mk(x, y))
                })
            }
            "min" | "max" => {
                arity(1, self)?;
                let v = self.args(args, ctx)?;
                self.vector_arg(&v[0], args[0].span, &name, None)?;
                let mut it = v[0].data.iter().copied();
                let Some(mut acc) = it.next() else {
                    return self.fail(args[0].span, format!("`{name}` of an empty vector"));
                };
                for x in it {
                    acc = self.dag.op(if name == "min" {
                        Op::Min(acc, x)
                    } else {
                        Op::Max(acc, x)
                    });
                }
                Ok(Value {
                    shape: Shape::Scalar,
                    data: vec![acc],
                })
            }
            "dot" => {
                arity(2, self)?;
                let v = self.args(args, ctx)?;
                self.vector_arg(&v[0], args[0].span, "dot", None)?;
                let n = v[0].shape.len();
                self.vector_arg(&v[1], args[1].span, "dot", Some(n))?;
                let terms: Vec<_> = (0..n)
                    .map(|i| self.dag.mul(v[0].data[i], v[1].data[i]))
                    .collect();
                let s = self.dag.sum(&terms);
                Ok(Value {
                    shape: Shape::Scalar,
                    data: vec![s],
                })
            }
            "cross" => {
                arity(2, self)?;
                let v = self.args(args, ctx)?;
                self.vector_arg(&v[0], args[0].span, "cross", Some(3))?;
                self.vector_arg(&v[1], args[1].span, "cross", Some(3))?;
                let (a, b) = (&v[0].data, &v[1].data);
                let mut c = Vec::new();
                for (i, j) in [(1, 2), (2, 0), (0, 1)] {
                    let x = self.dag.mul(a[i], b[j]);
                    let y = self.dag.mul(a[j], b[i]);
                    c.push(self.dag.sub(x, y));
                }
                Ok(Value {
                    shape: Shape::Vector(3),
                    data: c,
                })
            }
            "norm1" | "norm2" | "norm_inf" | "sum" | "sumsq" => {
                arity(1, self)?;
                let v = self.args(args, ctx)?;
                if v[0].shape == Shape::Scalar && name != "sum" {
                    // allow norms of scalars as absolute values
                }
                let d = v[0].data.clone();
                let r = match name.as_str() {
                    "sum" => self.dag.sum(&d),
                    "sumsq" | "norm2" => {
                        let sq: Vec<_> = d.iter().map(|&x| self.dag.op(Op::Powi(x, 2))).collect();
                        let s = self.dag.sum(&sq);
                        if name == "norm2" {
                            self.dag.call(Func::Sqrt, s)
                        } else {
                            s
                        }
                    }
                    "norm1" => {
                        let ab: Vec<_> = d.iter().map(|&x| self.dag.call(Func::Abs, x)).collect();
                        self.dag.sum(&ab)
                    }
                    _ => {
                        let mut it = d.iter().copied();
                        let Some(first) = it.next() else {
                            return self.fail(args[0].span, "norm of an empty vector");
                        };
                        let mut acc = self.dag.call(Func::Abs, first);
                        for x in it {
                            let a = self.dag.call(Func::Abs, x);
                            acc = self.dag.op(Op::Max(acc, a));
                        }
                        acc
                    }
                };
                Ok(Value {
                    shape: Shape::Scalar,
                    data: vec![r],
                })
            }
            "qdcm" => {
                arity(1, self)?;
                let v = self.args(args, ctx)?;
                self.vector_arg(&v[0], args[0].span, "qdcm", Some(4))?;
                Ok(self.qdcm(&v[0].data))
            }
            "qmul" => {
                arity(2, self)?;
                let v = self.args(args, ctx)?;
                self.vector_arg(&v[0], args[0].span, "qmul", Some(4))?;
                self.vector_arg(&v[1], args[1].span, "qmul", Some(4))?;
                Ok(self.qmul(&v[0].data, &v[1].data))
            }
            "omega" => {
                arity(1, self)?;
                let v = self.args(args, ctx)?;
                self.vector_arg(&v[0], args[0].span, "omega", Some(3))?;
                let w = &v[0].data;
                let z = self.konst(0.0);
                let n: Vec<_> = w.iter().map(|&x| self.dag.neg(x)).collect();
                let data = vec![
                    z, n[0], n[1], n[2], //
                    w[0], z, w[2], n[1], //
                    w[1], n[2], z, w[0], //
                    w[2], w[1], n[0], z,
                ];
                Ok(Value {
                    shape: Shape::Matrix(4, 4),
                    data,
                })
            }
            "skew" => {
                arity(1, self)?;
                let v = self.args(args, ctx)?;
                self.vector_arg(&v[0], args[0].span, "skew", Some(3))?;
                let w = &v[0].data;
                let z = self.konst(0.0);
                let n: Vec<_> = w.iter().map(|&x| self.dag.neg(x)).collect();
                let data = vec![z, n[2], w[1], w[2], z, n[0], n[1], w[0], z];
                Ok(Value {
                    shape: Shape::Matrix(3, 3),
                    data,
                })
            }
            "diag" => {
                arity(1, self)?;
                let v = self.args(args, ctx)?;
                self.vector_arg(&v[0], args[0].span, "diag", None)?;
                let n = v[0].shape.len();
                let z = self.konst(0.0);
                let mut data = vec![z; n * n];
                for i in 0..n {
                    data[i * n + i] = v[0].data[i];
                }
                Ok(Value {
                    shape: Shape::Matrix(n, n),
                    data,
                })
            }
            "eye" | "zeros" | "ones" => {
                arity(1, self)?;
                let n = self.const_index(&args[0], ctx)?;
                let elements = if name == "eye" {
                    n.checked_mul(n)
                } else {
                    Some(n)
                };
                if elements.is_none_or(|k| k > crate::problem::parse::MAX_SHAPE_ELEMENTS) {
                    return self.fail(
                        args[0].span,
                        format!(
                            "`{name}` of more than {} elements is not supported",
                            crate::problem::parse::MAX_SHAPE_ELEMENTS
                        ),
                    );
                }
                let (z, o) = (self.konst(0.0), self.konst(1.0));
                Ok(match name.as_str() {
                    "eye" => Value {
                        shape: Shape::Matrix(n, n),
                        data: (0..n * n)
                            .map(|k| if k % (n + 1) == 0 { o } else { z })
                            .collect(),
                    },
                    "zeros" => Value {
                        shape: Shape::Vector(n),
                        data: vec![z; n],
                    },
                    _ => Value {
                        shape: Shape::Vector(n),
                        data: vec![o; n],
                    },
                })
            }
            "transpose" => {
                arity(1, self)?;
                let v = self.args(args, ctx)?;
                match v[0].shape {
                    Shape::Matrix(m, n) => {
                        let mut data = Vec::with_capacity(m * n);
                        for j in 0..n {
                            for i in 0..m {
                                data.push(v[0].data[i * n + j]);
                            }
                        }
                        Ok(Value {
                            shape: Shape::Matrix(n, m),
                            data,
                        })
                    }
                    s => self.fail(
                        args[0].span,
                        format!("`transpose` expects a matrix, found a {s}"),
                    ),
                }
            }
            "integral" | "final" | "initial" | "free" => self.fail(
                f.span(),
                format!(
                    "`{name}(...)` is only allowed in {}",
                    if name == "free" {
                        "`initial:`/`final:` clauses"
                    } else {
                        "objectives"
                    }
                ),
            ),
            _ => self.fail(f.span(), format!("unknown function `{name}`")),
        }
    }

    fn qdcm(&mut self, q: &[NodeId]) -> Value {
        let d = &mut self.dag;
        let (w, x, y, z) = (q[0], q[1], q[2], q[3]);
        let two = d.constant(2.0);
        let one = d.constant(1.0);
        let sq = |d: &mut Dag, a| d.op(Op::Powi(a, 2));
        let pr = |d: &mut Dag, a, b| d.mul(a, b);
        let (xx, yy, zz) = (sq(d, x), sq(d, y), sq(d, z));
        let (xy, xz, yz) = (pr(d, x, y), pr(d, x, z), pr(d, y, z));
        let (wx, wy, wz) = (pr(d, w, x), pr(d, w, y), pr(d, w, z));
        let diag = |d: &mut Dag, a, b| {
            let s = d.add(a, b);
            let t = d.mul(two, s);
            d.sub(one, t)
        };
        let off = |d: &mut Dag, a, b, plus: bool| {
            let s = if plus { d.add(a, b) } else { d.sub(a, b) };
            d.mul(two, s)
        };
        let data = vec![
            diag(d, yy, zz),
            off(d, xy, wz, false),
            off(d, xz, wy, true),
            off(d, xy, wz, true),
            diag(d, xx, zz),
            off(d, yz, wx, false),
            off(d, xz, wy, false),
            off(d, yz, wx, true),
            diag(d, xx, yy),
        ];
        Value {
            shape: Shape::Matrix(3, 3),
            data,
        }
    }

    fn qmul(&mut self, p: &[NodeId], q: &[NodeId]) -> Value {
        // Hamilton product, scalar first.
        let signs: [[(usize, usize, f64); 4]; 4] = [
            [(0, 0, 1.0), (1, 1, -1.0), (2, 2, -1.0), (3, 3, -1.0)],
            [(0, 1, 1.0), (1, 0, 1.0), (2, 3, 1.0), (3, 2, -1.0)],
            [(0, 2, 1.0), (1, 3, -1.0), (2, 0, 1.0), (3, 1, 1.0)],
            [(0, 3, 1.0), (1, 2, 1.0), (2, 1, -1.0), (3, 0, 1.0)],
        ];
        let data = signs
            .iter()
            .map(|row| {
                let mut acc = self.dag.constant(0.0);
                for &(i, j, s) in row {
                    let t = self.dag.mul(p[i], q[j]);
                    acc = if s > 0.0 {
                        self.dag.add(acc, t)
                    } else {
                        self.dag.sub(acc, t)
                    };
                }
                acc
            })
            .collect();
        Value {
            shape: Shape::Vector(4),
            data,
        }
    }
}

/// Most state and control values over all nodes (nodes times the elements
/// per node) a description may declare.
pub const MAX_NODE_VALUES: usize = 1_000_000;

/// Checks a parsed problem; returns every error found.
pub fn check(problem: &ast::Problem) -> Result<Spec, Vec<Diagnostic>> {
    let mut c = Checker {
        dag: Dag::new(),
        errors: Vec::new(),
        names: HashMap::new(),
        params: Vec::new(),
        states: Vec::new(),
        controls: Vec::new(),
        settings: Settings::default(),
        time_state: None,
    };
    // Settings first: N is visible to everything else.
    let mut seen_settings = false;
    for item in &problem.items {
        if let Item::Settings(fields) = item {
            if seen_settings && let Some(f) = fields.first() {
                c.err(f.key.span(), "only one `settings` block is allowed");
            }
            seen_settings = true;
            settings(&mut c, fields);
        }
    }
    // Declarations in order: constants, parameters, states, controls.
    let mut var_items = Vec::new();
    for item in &problem.items {
        match item {
            Item::Const { name, value } => {
                if let Ok(v) = c.eval(value, CONST_CTX)
                    && c.numbers(&v, value.span, "a `const`").is_ok()
                {
                    c.bind(name, Binding::Const(v));
                    continue;
                }
                // Keep the name known so later uses do not cascade.
                let z = c.scalar(0.0);
                c.names.entry(name.to_string()).or_insert(Binding::Const(z));
            }
            Item::Param { name, shape, value } => param(&mut c, name, shape, value),
            Item::Var {
                kind,
                name,
                shape,
                fields,
            } => {
                let sh = match shape {
                    None => Shape::Scalar,
                    Some(s) if s.array.is_none() && s.dims.len() == 1 => Shape::Vector(s.dims[0]),
                    Some(s) => {
                        c.err(s.span, "a state or control is a number or a vector `[n]`");
                        Shape::Scalar
                    }
                };
                let list = if *kind == VarKind::State {
                    &mut c.states
                } else {
                    &mut c.controls
                };
                let offset = list.iter().map(|v| v.shape.len()).sum();
                let idx = list.len();
                let n = sh.len();
                list.push(VarSpec {
                    name: name.to_string(),
                    kind: *kind,
                    shape: sh,
                    offset,
                    lower: vec![None; n],
                    upper: vec![None; n],
                    initial: Boundary::Free,
                    final_: Boundary::Free,
                    guess: Vec::new(),
                });
                c.bind(name, Binding::Var(*kind, idx));
                var_items.push((*kind, idx, name, fields));
            }
            _ => {}
        }
    }
    // guesses and bounds are stored per node: bound their total size
    let per_node: usize = c
        .states
        .iter()
        .chain(&c.controls)
        .map(|v| v.shape.len())
        .sum();
    if let Some((_, _, name, _)) = var_items.first()
        && per_node.saturating_mul(c.settings.nodes) > MAX_NODE_VALUES
    {
        c.err(
            name.span(),
            format!(
                "{} nodes of {per_node} state and control elements exceed {MAX_NODE_VALUES} values",
                c.settings.nodes
            ),
        );
        return Err(c.errors);
    }
    let mut objective = Vec::new();
    for (kind, idx, name, fields) in var_items {
        var_fields(&mut c, kind, idx, name, fields, &mut objective);
    }
    let sym = Ctx {
        symbols: true,
        loop_var: None,
    };
    for item in &problem.items {
        if let Item::Let { name, value } = item {
            let v = c.eval(value, sym).unwrap_or_else(|()| Value {
                shape: Shape::Scalar,
                data: vec![NodeId(0)],
            });
            c.bind(name, Binding::Let(v));
        }
    }
    // Time.
    let mut time = None;
    for item in &problem.items {
        if let Item::Time { span, fields } = item {
            if time.is_some() {
                c.err(*span, "only one `time` block is allowed");
            }
            time = Some(time_block(&mut c, *span, fields, &mut objective));
        }
    }
    let time = time.unwrap_or_else(|| {
        let span = problem.name.span();
        c.err(span, "missing `time { final: ... }` block");
        TimeSpec {
            final_time: FinalTime::Fixed(1.0),
            dilation: (1.0, 1.0),
        }
    });
    // Dynamics.
    let nx: usize = c.states.iter().map(|v| v.shape.len()).sum();
    let mut dynamics: Vec<Option<NodeId>> = vec![None; nx];
    let mut any_dyn = false;
    for item in &problem.items {
        if let Item::Dynamics(eqs) = item {
            any_dyn = true;
            for eq in eqs {
                let s = eq.state.to_string();
                let Some(si) = c.states.iter().position(|v| v.name == s) else {
                    let msg = if c.controls.iter().any(|v| v.name == s) {
                        format!("`{s}` is a control; dynamics are written for states")
                    } else {
                        format!("dynamics for unknown state `{s}`")
                    };
                    c.err(eq.state.span(), msg);
                    let _ = c.eval(&eq.rhs, sym);
                    continue;
                };
                let (shape, off) = (c.states[si].shape, c.states[si].offset);
                let placeholder = c.konst(0.0);
                let Ok(v) = c.eval(&eq.rhs, sym) else {
                    // Reported already; count the state as defined.
                    for d in &mut dynamics[off..off + shape.len()] {
                        d.get_or_insert(placeholder);
                    }
                    continue;
                };
                let v = if v.shape == Shape::Scalar && shape != Shape::Scalar {
                    Value {
                        shape,
                        data: vec![v.data[0]; shape.len()],
                    }
                } else {
                    v
                };
                if v.shape != shape {
                    c.err(
                        eq.rhs.span,
                        format!("the derivative of `{s}` ({shape}) is a {}", v.shape),
                    );
                    for d in &mut dynamics[off..off + shape.len()] {
                        d.get_or_insert(placeholder);
                    }
                    continue;
                }
                if dynamics[off].is_some() {
                    c.err(
                        eq.state.span(),
                        format!("dynamics of `{s}` are defined twice"),
                    );
                }
                for (k, &d) in v.data.iter().enumerate() {
                    dynamics[off + k] = Some(d);
                }
            }
        }
    }
    let _ = any_dyn;
    for item in &problem.items {
        if let Item::Var {
            kind: VarKind::State,
            name,
            ..
        } = item
            && let Some(v) = c.states.iter().find(|v| *name == v.name)
            && dynamics[v.offset..v.offset + v.shape.len()]
                .iter()
                .any(|d| d.is_none())
        {
            c.err(
                name.span(),
                format!("state `{name}` has no dynamics; add `d/dt {name} = ...;` to `dynamics`"),
            );
        }
    }
    // Constraints and objective.
    let mut constraints = Vec::new();
    for item in &problem.items {
        match item {
            Item::Constraint(k) => {
                if let Ok(cs) = constraint(&mut c, k) {
                    if constraints
                        .iter()
                        .any(|o: &ConstraintSpec| o.name == cs.name)
                    {
                        c.err(
                            k.name.span(),
                            format!("constraint `{}` is defined twice", cs.name),
                        );
                    }
                    constraints.push(cs);
                }
            }
            Item::Objective { maximize, expr } => {
                let w = if *maximize { -1.0 } else { 1.0 };
                let _ = objective_terms(&mut c, expr, w, &mut objective);
            }
            _ => {}
        }
    }
    if let Some(ti) = c.time_state {
        let off = c.states[ti].offset;
        let one = c.konst(1.0);
        dynamics.resize(off + 1, None);
        dynamics[off] = Some(one);
        let tf = match time.final_time {
            FinalTime::Fixed(t) => t,
            FinalTime::Free { guess, .. } => guess,
        };
        let n = c.settings.nodes;
        c.states[ti].guess = interpolate(&[(0, vec![0.0]), (n - 1, vec![tf])], n);
    }
    if c.states.is_empty() && c.errors.is_empty() {
        c.err(problem.name.span(), "a problem needs at least one `state`");
    }
    if !c.errors.is_empty() {
        c.errors.sort_by_key(|d| {
            let lc = d.span.start();
            (lc.line, lc.column)
        });
        return Err(c.errors);
    }
    let zero = c.konst(0.0);
    Ok(Spec {
        name: problem.name.to_string(),
        settings: c.settings,
        states: c.states,
        controls: c.controls,
        params: c.params,
        time,
        dynamics: dynamics.into_iter().map(|d| d.unwrap_or(zero)).collect(),
        dag: c.dag,
        constraints,
        objective,
    })
}

fn word(e: &FieldValue) -> Option<String> {
    match e {
        FieldValue::Expr(Expr {
            kind: ExprKind::Name(n),
            ..
        }) => Some(n.to_string()),
        _ => None,
    }
}

fn settings(c: &mut Checker, fields: &[Field]) {
    for f in fields {
        let key = f.key.to_string();
        let span = f.value.span();
        if key == "discretization" {
            match word(&f.value).as_deref() {
                Some("foh") => c.settings.discretization = Hold::Foh,
                Some("zoh") => c.settings.discretization = Hold::Zoh,
                _ => c.err(span, "expected `foh` or `zoh`"),
            }
            continue;
        }
        if key == "scalar" {
            match word(&f.value).as_deref() {
                Some("f64") => c.settings.single_precision = false,
                Some("f32") => c.settings.single_precision = true,
                _ => c.err(span, "expected `f64` or `f32`"),
            }
            continue;
        }
        if matches!(
            key.as_str(),
            "bounds_ctcs" | "equilibration" | "refinement" | "endgame_refine"
        ) {
            let flag = match word(&f.value).as_deref() {
                Some("true") => true,
                Some("false") => false,
                _ => {
                    c.err(span, "expected `true` or `false`");
                    continue;
                }
            };
            match key.as_str() {
                "bounds_ctcs" => c.settings.bounds_ctcs = flag,
                "equilibration" => c.settings.equilibration = flag,
                "endgame_refine" => c.settings.endgame_refine = flag,
                _ => c.settings.refinement = flag,
            }
            continue;
        }
        let FieldValue::Expr(e) = &f.value else {
            c.err(span, "expected a number");
            continue;
        };
        let Ok(v) = c.const_number(e, CONST_CTX) else {
            continue;
        };
        let s = &mut c.settings;
        let int = |x: f64| {
            if x >= 1.0 && x.fract() == 0.0 && x < 1e7 {
                Some(x as usize)
            } else {
                None
            }
        };
        let positive = v > 0.0 && v.is_finite();
        let ok = match key.as_str() {
            "nodes" => int(v).filter(|&n| n >= 2).map(|n| s.nodes = n).is_some(),
            "substeps" => int(v).map(|n| s.substeps = n).is_some(),
            "max_iterations" => int(v).map(|n| s.max_iterations = n).is_some(),
            "trust_region_weight" => positive.then(|| s.trust_region_weight = v).is_some(),
            "virtual_control_weight" => positive.then(|| s.virtual_control_weight = v).is_some(),
            "virtual_buffer_weight" => positive.then(|| s.virtual_buffer_weight = v).is_some(),
            "cost_weight" => positive.then(|| s.cost_weight = v).is_some(),
            "tol_trust_region" => positive.then(|| s.tol_trust_region = v).is_some(),
            "tol_virtual_control" => positive.then(|| s.tol_virtual_control = v).is_some(),
            "tol_virtual_buffer" => positive.then(|| s.tol_virtual_buffer = v).is_some(),
            "ctcs_tolerance" => positive.then(|| s.ctcs_tolerance = v).is_some(),
            "refinement_tolerance" => positive.then(|| s.refinement_tolerance = Some(v)).is_some(),
            "subproblem_tolerance" => positive.then(|| s.subproblem_tolerance = Some(v)).is_some(),
            "endgame_step" => positive.then(|| s.endgame_step = v).is_some(),
            "endgame_tolerance" => positive.then(|| s.endgame_tolerance = Some(v)).is_some(),
            "trust_region_factor" => (v > 1.0 && v.is_finite())
                .then(|| s.trust_region_factor = v)
                .is_some(),
            "max_weight_scaling" => (v >= 1.0 && v.is_finite())
                .then(|| s.max_weight_scaling = v)
                .is_some(),
            _ => {
                c.err(f.key.span(), format!("unknown setting `{key}`"));
                continue;
            }
        };
        if !ok {
            let what = match key.as_str() {
                "nodes" => "an integer of at least 2",
                "substeps" | "max_iterations" => "a positive integer",
                "trust_region_factor" => "a number greater than 1",
                "max_weight_scaling" => "a number of at least 1",
                _ => "a positive number",
            };
            c.err(span, format!("`{key}` must be {what}"));
        }
    }
}

fn param(c: &mut Checker, name: &proc_macro2::Ident, shape: &ShapeAst, value: &Expr) {
    let Some(elem) = Shape::from_dims(&shape.dims) else {
        c.err(
            shape.span,
            "a parameter element is a number, a vector `[n]` or a matrix `[m, n]`",
        );
        return;
    };
    let default = match c.eval_param_value(value, elem, shape.array) {
        Ok(d) => d,
        Err(()) => vec![0.0; elem.len() * shape.array.unwrap_or(1)],
    };
    let idx = c.params.len();
    c.params.push(ParamSpec {
        name: name.to_string(),
        shape: elem,
        array: shape.array,
        default,
    });
    c.bind(name, Binding::Param(idx));
}

impl Checker {
    fn eval_param_value(&mut self, value: &Expr, elem: Shape, array: Option<usize>) -> R<Vec<f64>> {
        match array {
            None => {
                let v = self.eval(value, CONST_CTX)?;
                let v = self.broadcast(v, elem, value.span, "the parameter value")?;
                self.numbers(&v, value.span, "a parameter value")
            }
            Some(n) => {
                let ExprKind::Array(items) = &value.kind else {
                    return self.fail(
                        value.span,
                        format!("expected a list of {n} elements `[..., ...]`"),
                    );
                };
                if items.len() != n {
                    return self.fail(
                        value.span,
                        format!("expected {n} elements, found {}", items.len()),
                    );
                }
                let mut out = Vec::new();
                for it in items {
                    let v = self.eval(it, CONST_CTX)?;
                    let v = self.broadcast(v, elem, it.span, "this element")?;
                    out.extend(self.numbers(&v, it.span, "a parameter value")?);
                }
                Ok(out)
            }
        }
    }

    /// A value of the wanted shape; a number is repeated.
    fn broadcast(&mut self, v: Value, want: Shape, span: Span, what: &str) -> R<Value> {
        if v.shape == want {
            Ok(v)
        } else if v.shape == Shape::Scalar {
            Ok(Value {
                shape: want,
                data: vec![v.data[0]; want.len()],
            })
        } else {
            self.fail(span, format!("{what} is a {}, expected a {want}", v.shape))
        }
    }
}

fn boundary(
    c: &mut Checker,
    v: &FieldValue,
    shape: Shape,
    guess: &mut Option<Vec<f64>>,
) -> Boundary {
    // `[10, free, 0]`: fixed and free components mixed.
    if let FieldValue::Expr(Expr {
        kind: ExprKind::Array(items),
        span,
    }) = v
        && items
            .iter()
            .any(|e| matches!(&e.kind, ExprKind::Name(n) if n == "free"))
    {
        if items.len() != shape.len() || shape == Shape::Scalar {
            c.err(*span, format!("expected {} components", shape.len()));
            return Boundary::Free;
        }
        let mut comps = Vec::new();
        for e in items {
            if matches!(&e.kind, ExprKind::Name(n) if n == "free") {
                comps.push(None);
            } else {
                comps.push(c.const_number(e, CONST_CTX).ok());
            }
        }
        let g: Vec<f64> = comps.iter().map(|x| x.unwrap_or(0.0)).collect();
        guess.get_or_insert(g);
        return Boundary::Mixed(comps);
    }
    match v {
        FieldValue::Expr(Expr {
            kind: ExprKind::Name(n),
            ..
        }) if n == "free" => Boundary::Free,
        FieldValue::Expr(Expr {
            kind: ExprKind::Name(n),
            span,
        }) if n == "minimize" || n == "maximize" => {
            if shape != Shape::Scalar {
                c.err(*span, format!("only a scalar state can be {n}d; minimize one component with `{n} final(x[i]);`"));
            }
            if n == "minimize" {
                Boundary::Minimize
            } else {
                Boundary::Maximize
            }
        }
        FieldValue::Expr(Expr {
            kind: ExprKind::Call(n, args),
            span,
        }) if n == "free" => {
            if args.len() != 1 {
                c.err(*span, "write `free` or `free(guess)`");
                return Boundary::Free;
            }
            if let Ok(g) = c
                .eval(&args[0], CONST_CTX)
                .and_then(|x| c.broadcast(x, shape, args[0].span, "the guess"))
                .and_then(|x| c.numbers(&x, args[0].span, "a guess"))
            {
                *guess = Some(g);
            }
            Boundary::Free
        }
        FieldValue::Expr(e) => match c
            .eval(e, CONST_CTX)
            .and_then(|x| c.broadcast(x, shape, e.span, "the value"))
            .and_then(|x| c.numbers(&x, e.span, "a boundary value"))
        {
            Ok(x) => Boundary::Fixed(x),
            Err(()) => Boundary::Free,
        },
        other => {
            c.err(
                other.span(),
                "expected a value, `free`, `free(guess)`, `minimize` or `maximize`",
            );
            Boundary::Free
        }
    }
}

fn var_fields(
    c: &mut Checker,
    kind: VarKind,
    idx: usize,
    name: &proc_macro2::Ident,
    fields: &[Field],
    objective: &mut Vec<ObjTerm>,
) {
    let get = |c: &Checker| {
        if kind == VarKind::State {
            c.states[idx].clone()
        } else {
            c.controls[idx].clone()
        }
    };
    let mut var = get(c);
    let shape = var.shape;
    let n = shape.len();
    let nodes = c.settings.nodes;
    let mut guess_init = None;
    let mut guess_final = None;
    let mut guess: Option<Vec<Vec<f64>>> = None;
    let bound = |c: &mut Checker, e: &Expr| -> Vec<Option<f64>> {
        if let ExprKind::Name(i) = &e.kind
            && i == "inf"
        {
            return vec![None; n];
        }
        if let ExprKind::Neg(inner) = &e.kind
            && let ExprKind::Name(i) = &inner.kind
            && i == "inf"
        {
            return vec![None; n];
        }
        match c
            .eval(e, CONST_CTX)
            .and_then(|x| c.broadcast(x, shape, e.span, "the bound"))
            .and_then(|x| c.numbers(&x, e.span, "a bound"))
        {
            Ok(x) => x.into_iter().map(Some).collect(),
            Err(()) => vec![None; n],
        }
    };
    for f in fields {
        let key = f.key.to_string();
        match (key.as_str(), &f.value) {
            ("bounds", FieldValue::Range(lo, hi)) => {
                var.lower = bound(c, lo);
                var.upper = bound(c, hi);
                for k in 0..n {
                    if let (Some(l), Some(h)) = (var.lower[k], var.upper[k])
                        && l > h
                    {
                        c.err(
                            f.value.span(),
                            format!("lower bound {l} exceeds upper bound {h} (component {k})"),
                        );
                        break;
                    }
                }
            }
            ("bounds", other) => c.err(other.span(), "write bounds as `lower ..= upper`"),
            ("initial" | "final", v) if kind == VarKind::State => {
                let g = if key == "initial" {
                    &mut guess_init
                } else {
                    &mut guess_final
                };
                let b = boundary(c, v, shape, g);
                if let Boundary::Fixed(x) = &b {
                    *g = Some(x.clone());
                }
                if matches!(b, Boundary::Minimize | Boundary::Maximize) {
                    let w = if b == Boundary::Minimize { 1.0 } else { -1.0 };
                    if key == "final" {
                        objective.push(ObjTerm::Final(var.offset, w));
                    } else {
                        c.err(v.span(), "only final values can be minimized or maximized");
                    }
                }
                if key == "initial" {
                    var.initial = b
                } else {
                    var.final_ = b
                }
            }
            ("guess", FieldValue::Keyframes(span, frames)) => {
                let mut pts: Vec<(usize, Vec<f64>)> = Vec::new();
                for (node, value) in frames {
                    let Ok(k) = c.const_index(node, CONST_CTX) else {
                        continue;
                    };
                    if k >= nodes {
                        c.err(
                            node.span,
                            format!("node {k} is out of range (nodes 0..{})", nodes - 1),
                        );
                        continue;
                    }
                    if pts.last().is_some_and(|(p, _)| *p >= k) {
                        c.err(node.span, "keyframe nodes must increase");
                        continue;
                    }
                    let gctx = Ctx {
                        symbols: false,
                        loop_var: None,
                    };
                    let val = match &value.kind {
                        // A keyframe may name an element of a parameter array: its default.
                        ExprKind::Index(b, a) if matches!(&b.kind, ExprKind::Name(nm) if matches!(c.names.get(&nm.to_string()), Some(Binding::Param(_)))) => {
                            param_default_elem(c, b, a)
                        }
                        ExprKind::Name(nm)
                            if matches!(c.names.get(&nm.to_string()), Some(Binding::Param(_))) =>
                        {
                            param_default_elem(c, value, &[])
                        }
                        _ => c
                            .eval(value, gctx)
                            .and_then(|x| c.broadcast(x, shape, value.span, "the keyframe"))
                            .and_then(|x| c.numbers(&x, value.span, "a keyframe")),
                    };
                    match val {
                        Ok(x) if x.len() == n => pts.push((k, x)),
                        Ok(x) => c.err(
                            value.span,
                            format!("the keyframe has {} components, expected {n}", x.len()),
                        ),
                        Err(()) => {}
                    }
                }
                if pts.is_empty() {
                    c.err(*span, "at least one keyframe is needed");
                } else {
                    guess = Some(interpolate(&pts, nodes));
                }
            }
            ("guess", FieldValue::Expr(e)) => {
                if let Ok(x) = c
                    .eval(e, CONST_CTX)
                    .and_then(|x| c.broadcast(x, shape, e.span, "the guess"))
                    .and_then(|x| c.numbers(&x, e.span, "a guess"))
                {
                    guess = Some(vec![x; nodes]);
                }
            }
            (k, v) => {
                let allowed = if kind == VarKind::State {
                    "`bounds`, `initial`, `final` or `guess`"
                } else {
                    "`bounds` or `guess`"
                };
                let _ = v;
                c.err(
                    f.key.span(),
                    format!("unknown clause `{k}` for `{name}`; expected {allowed}"),
                );
            }
        }
    }
    var.guess = guess.unwrap_or_else(|| match (guess_init, guess_final) {
        (Some(a), Some(b)) => interpolate(&[(0, a), (nodes - 1, b)], nodes),
        (Some(a), None) | (None, Some(a)) => vec![a; nodes],
        (None, None) => {
            let mid: Vec<f64> = (0..n)
                .map(|k| match (var.lower[k], var.upper[k]) {
                    (Some(l), Some(h)) if l > 0.0 || h < 0.0 => 0.5 * (l + h),
                    _ => 0.0,
                })
                .collect();
            vec![mid; nodes]
        }
    });
    if kind == VarKind::State {
        c.states[idx] = var;
    } else {
        c.controls[idx] = var;
    }
}

fn param_default_elem(c: &mut Checker, base: &Expr, args: &[IndexArg]) -> R<Vec<f64>> {
    let ExprKind::Name(n) = &base.kind else {
        return Err(());
    };
    let Some(Binding::Param(pi)) = c.names.get(&n.to_string()).cloned() else {
        return Err(());
    };
    let p = c.params[pi].clone();
    let size = p.shape.len();
    let (start, rest) = match (p.array, args.first()) {
        (Some(count), Some(IndexArg::One(e))) => {
            let k = c.const_index(e, CONST_CTX)?;
            if k >= count {
                return c.fail(
                    e.span,
                    format!("index {k} is out of range for `{n}` with {count} elements"),
                );
            }
            (k * size, &args[1..])
        }
        (None, _) => (0, args),
        (Some(_), _) => return c.fail(base.span, format!("select one element of `{n}`")),
    };
    if !rest.is_empty() {
        return c.fail(base.span, "keyframes take whole parameter elements");
    }
    Ok(p.default[start..start + size].to_vec())
}

/// Piecewise-linear interpolation between keyframes; constant beyond the ends.
pub fn interpolate(pts: &[(usize, Vec<f64>)], nodes: usize) -> Vec<Vec<f64>> {
    (0..nodes)
        .map(|k| {
            let after = pts.iter().position(|(n, _)| *n >= k);
            match after {
                Some(0) => pts[0].1.clone(),
                None => pts[pts.len() - 1].1.clone(),
                Some(j) => {
                    let (n0, a) = &pts[j - 1];
                    let (n1, b) = &pts[j];
                    let t = (k - n0) as f64 / (n1 - n0) as f64;
                    a.iter().zip(b).map(|(x, y)| x + t * (y - x)).collect()
                }
            }
        })
        .collect()
}

fn time_block(
    c: &mut Checker,
    span: Span,
    fields: &[Field],
    objective: &mut Vec<ObjTerm>,
) -> TimeSpec {
    let mut fin: Option<FieldValue> = None;
    let mut bounds = (0.0, f64::INFINITY);
    let mut guess = None;
    let mut dilation = None;
    for f in fields {
        let key = f.key.to_string();
        match (key.as_str(), &f.value) {
            ("final", v) => fin = Some(v.clone()),
            ("bounds", FieldValue::Range(lo, hi)) => {
                if let (Ok(l), Ok(h)) = (c.const_number(lo, CONST_CTX), c.const_number(hi, CONST_CTX)) {
                    if l > h || l < 0.0 {
                        c.err(f.value.span(), "final-time bounds need 0 <= lower <= upper");
                    }
                    bounds = (l, h);
                }
            }
            ("dilation", FieldValue::Range(lo, hi)) => {
                if let (Ok(l), Ok(h)) = (c.const_number(lo, CONST_CTX), c.const_number(hi, CONST_CTX)) {
                    if l > h || l <= 0.0 {
                        c.err(f.value.span(), "dilation bounds need 0 < lower <= upper");
                    }
                    dilation = Some((l, h));
                }
            }
            ("guess", FieldValue::Expr(e)) => guess = c.const_number(e, CONST_CTX).ok(),
            ("bounds" | "dilation", v) => c.err(v.span(), "write a range as `lower ..= upper`"),
            (k, _) => c.err(f.key.span(), format!("unknown clause `{k}` for `time`; expected `final`, `bounds`, `guess` or `dilation`")),
        }
    }
    let final_time = match fin {
        None => {
            c.err(
                span,
                "`time` needs `final: value`, `final: free` or `final: minimize`",
            );
            FinalTime::Fixed(1.0)
        }
        Some(FieldValue::Expr(Expr {
            kind: ExprKind::Name(n),
            span: s,
        })) if n == "free" || n == "minimize" => {
            if n == "minimize" {
                objective.push(ObjTerm::Time(1.0));
            }
            if !bounds.1.is_finite() {
                c.err(s, "a free final time needs `bounds: lower ..= upper`");
                bounds.1 = 1.0;
            }
            let g = guess.unwrap_or(bounds.1);
            if g < bounds.0 || g > bounds.1 {
                c.err(s, format!("the final-time guess {g} is outside its bounds"));
            }
            FinalTime::Free {
                lower: bounds.0,
                upper: bounds.1,
                guess: g,
            }
        }
        Some(FieldValue::Expr(e)) => match c.const_number(&e, CONST_CTX) {
            Ok(v) if v > 0.0 => FinalTime::Fixed(v),
            Ok(_) => {
                c.err(e.span, "the final time must be positive");
                FinalTime::Fixed(1.0)
            }
            Err(()) => FinalTime::Fixed(1.0),
        },
        Some(v) => {
            c.err(v.span(), "expected a number, `free` or `minimize`");
            FinalTime::Fixed(1.0)
        }
    };
    let dilation = dilation.unwrap_or(match final_time {
        FinalTime::Fixed(t) => (t, t),
        FinalTime::Free { lower, upper, .. } => (lower.max(1e-3 * upper), upper),
    });
    TimeSpec {
        final_time,
        dilation,
    }
}

fn objective_terms(c: &mut Checker, e: &Expr, w: f64, out: &mut Vec<ObjTerm>) -> R<()> {
    let sym = Ctx {
        symbols: true,
        loop_var: None,
    };
    match &e.kind {
        ExprKind::Binary(BinOp::Add, a, b) => {
            let r1 = objective_terms(c, a, w, out);
            let r2 = objective_terms(c, b, w, out);
            r1.and(r2)
        }
        ExprKind::Binary(BinOp::Sub, a, b) => {
            let r1 = objective_terms(c, a, w, out);
            let r2 = objective_terms(c, b, -w, out);
            r1.and(r2)
        }
        ExprKind::Neg(a) => objective_terms(c, a, -w, out),
        ExprKind::Binary(BinOp::Mul, a, b) => {
            let f = c.eval(a, CONST_CTX).ok().and_then(|v| {
                c.dag
                    .as_const(*v.data.first()?)
                    .filter(|_| v.shape == Shape::Scalar)
            });
            if let Some(k) = f {
                return objective_terms(c, b, w * k, out);
            }
            let k = c.const_number(b, CONST_CTX)?;
            objective_terms(c, a, w * k, out)
        }
        ExprKind::Name(n) if n == "time" => {
            out.push(ObjTerm::Time(w));
            Ok(())
        }
        ExprKind::Call(n, args) if (n == "final" || n == "integral") && args.len() == 1 => {
            let v = c.eval(&args[0], sym)?;
            if v.shape != Shape::Scalar {
                return c.fail(
                    args[0].span,
                    format!("`{n}(...)` needs a scalar, found a {}", v.shape),
                );
            }
            if n == "integral" {
                out.push(ObjTerm::Integral(v.data[0], w));
                return Ok(());
            }
            match c.dag.get(v.data[0]) {
                Op::Leaf(Leaf::State(k)) => {
                    out.push(ObjTerm::Final(k as usize, w));
                    Ok(())
                }
                _ => c.fail(
                    args[0].span,
                    "`final(...)` takes one state component, such as `final(m)` or `final(r[2])`",
                ),
            }
        }
        _ => c.fail(
            e.span,
            "an objective is a weighted sum of `time`, `final(state)` and `integral(expr)`",
        ),
    }
}

fn norm_of(e: &Expr) -> Option<(Norm, &Expr)> {
    if let ExprKind::Call(f, args) = &e.kind
        && args.len() == 1
    {
        let n = match f.to_string().as_str() {
            "norm1" => Norm::One,
            "norm2" => Norm::Two,
            "norm_inf" => Norm::Inf,
            _ => return None,
        };
        return Some((n, &args[0]));
    }
    None
}

fn constraint(c: &mut Checker, k: &ConstraintAst) -> R<ConstraintSpec> {
    let nodes = c.settings.nodes;
    let (over, count, loop_name) = match &k.over {
        None => (None, 1, None),
        Some((i, arr)) => {
            match c.names.get(&arr.to_string()).cloned() {
                Some(Binding::Param(pi)) if c.params[pi].array.is_some() => (
                    Some(pi),
                    c.params[pi].array.unwrap_or(1),
                    Some(i.to_string()),
                ),
                _ => {
                    return c.fail(arr.span(), format!("`{arr}` is not an array parameter; a constraint loops over `[i in ARRAY]`"));
                }
            }
        }
    };
    let place = match &k.place {
        Where::Ctcs(g) => Place::Ctcs(
            g.as_ref()
                .map(|g| g.to_string())
                .unwrap_or_else(|| "path".into()),
        ),
        Where::All => Place::Nodes(
            (0..nodes)
                .flat_map(|n| (0..count).map(move |i| (n, i)))
                .collect(),
        ),
        Where::Initial => Place::Nodes((0..count).map(|i| (0, i)).collect()),
        Where::Final => Place::Nodes((0..count).map(|i| (nodes - 1, i)).collect()),
        Where::At(sels) => {
            let mut list = Vec::new();
            for i in 0..count {
                let ctx = Ctx {
                    symbols: false,
                    loop_var: loop_name.as_deref().map(|n| (n, LoopCtx::Concrete(i))),
                };
                for s in sels {
                    let (lo, hi, span) = match s {
                        NodeSel::One(e) => {
                            let Ok(a) = c.const_index(e, ctx) else {
                                continue;
                            };
                            (a, a + 1, e.span)
                        }
                        NodeSel::Range(a, b, incl) => {
                            let (Ok(x), Ok(y)) = (c.const_index(a, ctx), c.const_index(b, ctx))
                            else {
                                continue;
                            };
                            (x, y + usize::from(*incl), b.span)
                        }
                    };
                    if hi > nodes || lo >= hi {
                        c.err(
                            span,
                            format!(
                                "node {} is out of range (nodes 0..={})",
                                hi.saturating_sub(1).max(lo),
                                nodes - 1
                            ),
                        );
                        break;
                    }
                    list.extend((lo..hi).map(|n| (n, i)));
                }
            }
            list.sort();
            list.dedup();
            Place::Nodes(list)
        }
    };
    let ctx = Ctx {
        symbols: true,
        loop_var: loop_name.as_deref().zip(over.map(LoopCtx::Symbolic)),
    };
    let ctcs = matches!(place, Place::Ctcs(_));
    if ctcs && k.rel == Rel::Eq {
        return c.fail(
            k.span,
            "a `ctcs` path constraint must be an inequality (`<=` or `>=`)",
        );
    }
    // A norm cone ||v|| <= t (or t >= ||v||).
    let cone = match k.rel {
        Rel::Le => norm_of(&k.lhs).map(|(n, v)| (n, v, &k.rhs)),
        Rel::Ge => norm_of(&k.rhs).map(|(n, v)| (n, v, &k.lhs)),
        Rel::Eq => None,
    };
    let mut memo = HashMap::new();
    let (form, class, map) = if let Some((norm, inner, bound)) = cone {
        let (v, t) = (c.eval(inner, ctx), c.eval(bound, ctx));
        let (v, t) = (v?, t?);
        if t.shape != Shape::Scalar {
            return c.fail(
                bound.span,
                format!("a norm is bounded by a number, found a {}", t.shape),
            );
        }
        let t_deg = c.dag.degree(t.data[0], &mut memo);
        let v_deg = v
            .data
            .iter()
            .map(|&d| c.dag.degree(d, &mut memo))
            .max()
            .unwrap_or(0);
        let mut map = vec![t.data[0]];
        map.extend_from_slice(&v.data);
        if ctcs || t_deg > 1 {
            (Form::Cone(norm), Class::Nonconvex, map)
        } else if v_deg <= 1 {
            (Form::Cone(norm), Class::Convex, map)
        } else {
            (Form::Cone(norm), Class::ConvexOverNonlinear, map)
        }
    } else {
        let (a, b) = (c.eval(&k.lhs, ctx), c.eval(&k.rhs, ctx));
        let (a, b) = (a?, b?);
        let g = match k.rel {
            Rel::Le | Rel::Eq => c.zip(&a, &b, k.span, "the constraint", |d, x, y| d.sub(x, y))?,
            Rel::Ge => c.zip(&b, &a, k.span, "the constraint", |d, x, y| d.sub(x, y))?,
        };
        if g.shape == Shape::Matrix(0, 0) || g.data.is_empty() {
            return c.fail(k.span, "the constraint has no rows");
        }
        let deg = g
            .data
            .iter()
            .map(|&d| c.dag.degree(d, &mut memo))
            .max()
            .unwrap_or(0);
        let form = if k.rel == Rel::Eq {
            Form::Zero
        } else {
            Form::NonPositive
        };
        (
            form,
            if deg <= 1 {
                Class::Convex
            } else {
                Class::Nonconvex
            },
            g.data,
        )
    };
    let all_const = map.iter().all(|&d| c.dag.deps(d).is_empty());
    if all_const {
        return c.fail(
            k.span,
            "the constraint does not depend on any state or control",
        );
    }
    let class = match k.tag {
        Some((Tag::Convex, span)) if class != Class::Convex => {
            let why = match class {
                Class::ConvexOverNonlinear => {
                    "its norm is taken of a nonlinear map (it is convex-over-nonlinear: remove the tag)"
                }
                _ if k.rel == Rel::Ge && norm_of(&k.lhs).is_some() => {
                    "a norm bounded from below is not convex"
                }
                _ if k.rel == Rel::Le && norm_of(&k.rhs).is_some() => {
                    "a norm bounded from below is not convex"
                }
                _ => "it is neither affine nor a norm cone of affine maps",
            };
            return c.fail(
                span,
                format!("constraint `{}` is tagged `convex` but {why}", k.name),
            );
        }
        Some((Tag::Nonconvex, _)) => Class::Nonconvex,
        _ => class,
    };
    let (form, map) = if class == Class::Nonconvex || ctcs {
        if let Form::Cone(norm) = form {
            // Rewrite as one scalar row ||v|| - t <= 0.
            let v = &map[1..];
            let r = match norm {
                Norm::Two => {
                    let sq: Vec<_> = v.iter().map(|&x| c.dag.op(Op::Powi(x, 2))).collect();
                    let s = c.dag.sum(&sq);
                    c.dag.call(Func::Sqrt, s)
                }
                Norm::One => {
                    let ab: Vec<_> = v.iter().map(|&x| c.dag.call(Func::Abs, x)).collect();
                    c.dag.sum(&ab)
                }
                Norm::Inf => {
                    let mut acc = c.dag.call(Func::Abs, v[0]);
                    for &x in &v[1..] {
                        let a = c.dag.call(Func::Abs, x);
                        acc = c.dag.op(Op::Max(acc, a));
                    }
                    acc
                }
            };
            (Form::NonPositive, vec![c.dag.sub(r, map[0])])
        } else {
            (form, map)
        }
    } else {
        (form, map)
    };
    Ok(ConstraintSpec {
        name: k.name.to_string(),
        over,
        count,
        place,
        form,
        class,
        map,
    })
}
