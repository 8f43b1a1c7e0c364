//! Hash-consed scalar expression DAG with constant folding, algebraic
//! simplification and exact symbolic differentiation.
//!
//! Every node is created through [`Dag::op`], which folds constants,
//! applies the identities `x+0`, `x*1`, `x*0`, `x-x`, `--x`, `x/1`, `x^0`,
//! `x^1`, orders the operands of commutative operators, and returns the
//! existing node when an identical one is already present. Structural
//! sharing is therefore common-subexpression elimination over everything
//! built in one DAG.

use super::interp::apply;
use std::collections::HashMap;

/// Index of a node in its [`Dag`].
#[derive(Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Debug)]
pub struct NodeId(pub u32);

/// Which element of a parameter a leaf reads.
#[derive(Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Debug)]
pub enum Elem {
    /// The parameter is not an array.
    Whole,
    /// A fixed element of an array parameter.
    Fixed(u32),
    /// The element selected by the enclosing loop index.
    Loop,
}

/// A symbol: decision variable or runtime parameter component.
#[derive(Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Debug)]
pub enum Leaf {
    /// Component `k` of the (lowered) state vector.
    State(u32),
    /// Component `k` of the control vector.
    Control(u32),
    /// The time-dilation factor `s` (d t / d tau).
    Dilation,
    /// Scalar `offset` of element `elem` of parameter `param`.
    Param {
        /// Parameter number.
        param: u32,
        /// Element selection.
        elem: Elem,
        /// Flat row-major offset inside one element.
        offset: u32,
    },
}

impl Leaf {
    /// True for decision variables (states, controls, dilation).
    pub fn is_variable(self) -> bool {
        !matches!(self, Leaf::Param { .. })
    }
}

/// Elementary one-argument functions.
#[derive(Clone, Copy, PartialEq, Eq, Hash, Debug)]
pub enum Func {
    /// sine
    Sin,
    /// cosine
    Cos,
    /// tangent
    Tan,
    /// arc sine
    Asin,
    /// arc cosine
    Acos,
    /// arc tangent
    Atan,
    /// square root
    Sqrt,
    /// exponential
    Exp,
    /// natural logarithm
    Ln,
    /// absolute value
    Abs,
    /// sign: -1, 0, 1
    Sign,
    /// Heaviside step: 1 when the argument is positive, else 0
    Step,
}

/// One node.
#[derive(Clone, Copy, PartialEq, Eq, Hash, Debug)]
pub enum Op {
    /// A constant (bit pattern of an `f64`, never NaN).
    Const(u64),
    /// A symbol.
    Leaf(Leaf),
    /// `a + b`
    Add(NodeId, NodeId),
    /// `a - b`
    Sub(NodeId, NodeId),
    /// `a * b`
    Mul(NodeId, NodeId),
    /// `a / b`
    Div(NodeId, NodeId),
    /// `-a`
    Neg(NodeId),
    /// `a^k`, integer `k`
    Powi(NodeId, i32),
    /// `a^b`
    Powf(NodeId, NodeId),
    /// `f(a)`
    Call(Func, NodeId),
    /// `atan2(a, b)`
    Atan2(NodeId, NodeId),
    /// `min(a, b)` (`a` when `a <= b`)
    Min(NodeId, NodeId),
    /// `max(a, b)` (`a` when `a >= b`)
    Max(NodeId, NodeId),
    /// Sum over `i < count` of `a` evaluated at loop element `i`.
    LoopSum(NodeId, u32),
}

impl Op {
    /// Operands of the node.
    pub fn args(&self) -> ([NodeId; 2], usize) {
        let z = NodeId(0);
        match *self {
            Op::Const(_) | Op::Leaf(_) => ([z, z], 0),
            Op::Neg(a) | Op::Powi(a, _) | Op::Call(_, a) | Op::LoopSum(a, _) => ([a, z], 1),
            Op::Add(a, b)
            | Op::Sub(a, b)
            | Op::Mul(a, b)
            | Op::Div(a, b)
            | Op::Powf(a, b)
            | Op::Atan2(a, b)
            | Op::Min(a, b)
            | Op::Max(a, b) => ([a, b], 2),
        }
    }
}

/// The expression graph.
#[derive(Clone, Debug, Default)]
pub struct Dag {
    nodes: Vec<Op>,
    index: HashMap<Op, NodeId>,
    deps: Vec<Vec<Leaf>>,
    derivs: HashMap<(NodeId, Leaf), NodeId>,
}

impl Dag {
    /// An empty graph.
    pub fn new() -> Self {
        Self::default()
    }

    /// Number of nodes.
    pub fn len(&self) -> usize {
        self.nodes.len()
    }

    /// True when no node exists.
    pub fn is_empty(&self) -> bool {
        self.nodes.is_empty()
    }

    /// The node behind an id.
    pub fn get(&self, id: NodeId) -> Op {
        self.nodes[id.0 as usize]
    }

    /// The constant value of a node, if it is a constant.
    pub fn as_const(&self, id: NodeId) -> Option<f64> {
        match self.get(id) {
            Op::Const(b) => Some(f64::from_bits(b)),
            _ => None,
        }
    }

    /// Variables (states, controls, dilation) a node depends on, sorted.
    pub fn deps(&self, id: NodeId) -> &[Leaf] {
        &self.deps[id.0 as usize]
    }

    /// True when the node depends on no parameter and no variable.
    pub fn is_const(&self, id: NodeId) -> bool {
        matches!(self.get(id), Op::Const(_))
    }

    /// A constant node.
    pub fn constant(&mut self, v: f64) -> NodeId {
        // Normalize -0.0 to 0.0 so both share one node.
        let v = if v == 0.0 { 0.0 } else { v };
        self.intern(Op::Const(v.to_bits()))
    }

    /// A symbol node.
    pub fn leaf(&mut self, l: Leaf) -> NodeId {
        self.intern(Op::Leaf(l))
    }

    fn intern(&mut self, op: Op) -> NodeId {
        if let Some(&id) = self.index.get(&op) {
            return id;
        }
        let id = NodeId(self.nodes.len() as u32);
        let deps = match op {
            Op::Const(_) => Vec::new(),
            Op::Leaf(l) => {
                if l.is_variable() {
                    vec![l]
                } else {
                    Vec::new()
                }
            }
            _ => {
                let (a, n) = op.args();
                let mut d = self.deps[a[0].0 as usize].clone();
                if n == 2 {
                    d.extend_from_slice(&self.deps[a[1].0 as usize]);
                    d.sort();
                    d.dedup();
                }
                d
            }
        };
        self.nodes.push(op);
        self.deps.push(deps);
        self.index.insert(op, id);
        id
    }

    /// Creates (or finds) a node, folding constants and simplifying.
    pub fn op(&mut self, op: Op) -> NodeId {
        let (args, n) = op.args();
        if n > 0 && args[..n].iter().all(|&a| self.is_const(a)) {
            let vals: Vec<f64> = args[..n]
                .iter()
                .map(|&a| self.as_const(a).unwrap_or(0.0))
                .collect();
            let v: f64 = apply(&op, |id| if id == args[0] { vals[0] } else { vals[n - 1] });
            if v.is_finite() {
                return self.constant(v);
            }
        }
        let c = |s: &Self, id: NodeId| s.as_const(id);
        match op {
            Op::Add(a, b) => {
                if c(self, a) == Some(0.0) {
                    return b;
                }
                if c(self, b) == Some(0.0) {
                    return a;
                }
                if let Op::Neg(nb) = self.get(b) {
                    return self.op(Op::Sub(a, nb));
                }
                if let Op::Neg(na) = self.get(a) {
                    return self.op(Op::Sub(b, na));
                }
                let (a, b) = if a <= b { (a, b) } else { (b, a) };
                self.intern(Op::Add(a, b))
            }
            Op::Sub(a, b) => {
                if a == b {
                    return self.constant(0.0);
                }
                if c(self, b) == Some(0.0) {
                    return a;
                }
                if c(self, a) == Some(0.0) {
                    return self.op(Op::Neg(b));
                }
                if let Op::Neg(nb) = self.get(b) {
                    return self.op(Op::Add(a, nb));
                }
                self.intern(Op::Sub(a, b))
            }
            Op::Mul(a, b) => {
                let (a, b) = if self.is_const(b) && !self.is_const(a) {
                    (b, a)
                } else {
                    (a, b)
                };
                match c(self, a) {
                    Some(0.0) => return self.constant(0.0),
                    Some(1.0) => return b,
                    Some(-1.0) => return self.op(Op::Neg(b)),
                    _ => {}
                }
                if let (Op::Neg(na), Op::Neg(nb)) = (self.get(a), self.get(b)) {
                    return self.op(Op::Mul(na, nb));
                }
                if let Op::Neg(nb) = self.get(b) {
                    let m = self.op(Op::Mul(a, nb));
                    return self.op(Op::Neg(m));
                }
                if let Op::Neg(na) = self.get(a) {
                    let m = self.op(Op::Mul(na, b));
                    return self.op(Op::Neg(m));
                }
                if a == b {
                    return self.op(Op::Powi(a, 2));
                }
                let (a, b) = if self.is_const(a) || a <= b {
                    (a, b)
                } else {
                    (b, a)
                };
                self.intern(Op::Mul(a, b))
            }
            Op::Div(a, b) => {
                if c(self, a) == Some(0.0) {
                    return self.constant(0.0);
                }
                match c(self, b) {
                    Some(1.0) => return a,
                    Some(-1.0) => return self.op(Op::Neg(a)),
                    _ => {}
                }
                if a == b {
                    return self.constant(1.0);
                }
                if let Op::Neg(na) = self.get(a) {
                    let m = self.op(Op::Div(na, b));
                    return self.op(Op::Neg(m));
                }
                self.intern(Op::Div(a, b))
            }
            Op::Neg(a) => {
                if let Op::Neg(x) = self.get(a) {
                    return x;
                }
                if let Op::Sub(x, y) = self.get(a) {
                    return self.op(Op::Sub(y, x));
                }
                self.intern(Op::Neg(a))
            }
            Op::Powi(a, k) => match k {
                0 => self.constant(1.0),
                1 => a,
                _ => {
                    if let Op::Neg(x) = self.get(a)
                        && k % 2 == 0
                    {
                        return self.op(Op::Powi(x, k));
                    }
                    self.intern(Op::Powi(a, k))
                }
            },
            Op::Powf(a, b) => {
                if let Some(e) = c(self, b)
                    && e.fract() == 0.0
                    && e.abs() <= 64.0
                {
                    return self.op(Op::Powi(a, e as i32));
                }
                self.intern(Op::Powf(a, b))
            }
            Op::Min(a, b) | Op::Max(a, b) if a == b => a,
            _ => self.intern(op),
        }
    }

    /// `a + b`
    pub fn add(&mut self, a: NodeId, b: NodeId) -> NodeId {
        self.op(Op::Add(a, b))
    }
    /// `a - b`
    pub fn sub(&mut self, a: NodeId, b: NodeId) -> NodeId {
        self.op(Op::Sub(a, b))
    }
    /// `a * b`
    pub fn mul(&mut self, a: NodeId, b: NodeId) -> NodeId {
        self.op(Op::Mul(a, b))
    }
    /// `a / b`
    pub fn div(&mut self, a: NodeId, b: NodeId) -> NodeId {
        self.op(Op::Div(a, b))
    }
    /// `-a`
    pub fn neg(&mut self, a: NodeId) -> NodeId {
        self.op(Op::Neg(a))
    }
    /// `f(a)`
    pub fn call(&mut self, f: Func, a: NodeId) -> NodeId {
        self.op(Op::Call(f, a))
    }
    /// Sum of several nodes (0 when empty).
    pub fn sum(&mut self, items: &[NodeId]) -> NodeId {
        let mut acc = self.constant(0.0);
        for &x in items {
            acc = self.add(acc, x);
        }
        acc
    }

    /// Exact derivative of `id` with respect to the variable `v`. Nodes
    /// that do not depend on `v` give the constant 0 without any work.
    pub fn diff(&mut self, id: NodeId, v: Leaf) -> NodeId {
        if self.deps(id).binary_search(&v).is_err() {
            return self.constant(0.0);
        }
        if let Some(&d) = self.derivs.get(&(id, v)) {
            return d;
        }
        let d = match self.get(id) {
            Op::Const(_) => self.constant(0.0),
            Op::Leaf(l) => self.constant(if l == v { 1.0 } else { 0.0 }),
            Op::Add(a, b) => {
                let (da, db) = (self.diff(a, v), self.diff(b, v));
                self.add(da, db)
            }
            Op::Sub(a, b) => {
                let (da, db) = (self.diff(a, v), self.diff(b, v));
                self.sub(da, db)
            }
            Op::Mul(a, b) => {
                let (da, db) = (self.diff(a, v), self.diff(b, v));
                let x = self.mul(da, b);
                let y = self.mul(a, db);
                self.add(x, y)
            }
            Op::Div(a, b) => {
                // d(a/b) = (da - (a/b) db) / b
                let (da, db) = (self.diff(a, v), self.diff(b, v));
                let t = self.mul(id, db);
                let num = self.sub(da, t);
                self.div(num, b)
            }
            Op::Neg(a) => {
                let da = self.diff(a, v);
                self.neg(da)
            }
            Op::Powi(a, k) => {
                let da = self.diff(a, v);
                let p = self.op(Op::Powi(a, k - 1));
                let kc = self.constant(k as f64);
                let t = self.mul(kc, p);
                self.mul(t, da)
            }
            Op::Powf(a, b) => {
                // d(a^b) = a^b (db ln a + b da / a)
                let (da, db) = (self.diff(a, v), self.diff(b, v));
                let ln = self.call(Func::Ln, a);
                let x = self.mul(db, ln);
                let q = self.div(da, a);
                let y = self.mul(b, q);
                let s = self.add(x, y);
                self.mul(id, s)
            }
            Op::Atan2(y, x) => {
                let (dy, dx) = (self.diff(y, v), self.diff(x, v));
                let a = self.mul(x, dy);
                let b = self.mul(y, dx);
                let num = self.sub(a, b);
                let x2 = self.op(Op::Powi(x, 2));
                let y2 = self.op(Op::Powi(y, 2));
                let den = self.add(x2, y2);
                self.div(num, den)
            }
            Op::LoopSum(a, count) => {
                let da = self.diff(a, v);
                self.op(Op::LoopSum(da, count))
            }
            Op::Min(a, b) | Op::Max(a, b) => {
                // min: a when a <= b, so the b-branch is taken when a - b > 0;
                // max: a when a >= b, so the b-branch is taken when b - a > 0.
                let is_min = matches!(self.get(id), Op::Min(..));
                let (da, db) = (self.diff(a, v), self.diff(b, v));
                let gap = if is_min {
                    self.sub(a, b)
                } else {
                    self.sub(b, a)
                };
                let sb = self.call(Func::Step, gap);
                let one = self.constant(1.0);
                let sa = self.sub(one, sb);
                let x = self.mul(sa, da);
                let y = self.mul(sb, db);
                self.add(x, y)
            }
            Op::Call(f, a) => {
                let da = self.diff(a, v);
                let g = match f {
                    Func::Sin => self.call(Func::Cos, a),
                    Func::Cos => {
                        let s = self.call(Func::Sin, a);
                        self.neg(s)
                    }
                    Func::Tan => {
                        let t2 = self.op(Op::Powi(id, 2));
                        let one = self.constant(1.0);
                        self.add(one, t2)
                    }
                    Func::Asin | Func::Acos => {
                        let one = self.constant(1.0);
                        let a2 = self.op(Op::Powi(a, 2));
                        let r = self.sub(one, a2);
                        let sq = self.call(Func::Sqrt, r);
                        let inv = self.div(one, sq);
                        if f == Func::Acos { self.neg(inv) } else { inv }
                    }
                    Func::Atan => {
                        let one = self.constant(1.0);
                        let a2 = self.op(Op::Powi(a, 2));
                        let r = self.add(one, a2);
                        self.div(one, r)
                    }
                    Func::Sqrt => {
                        let half = self.constant(0.5);
                        self.div(half, id)
                    }
                    Func::Exp => id,
                    Func::Ln => {
                        let one = self.constant(1.0);
                        self.div(one, a)
                    }
                    Func::Abs => self.call(Func::Sign, a),
                    Func::Sign | Func::Step => self.constant(0.0),
                };
                self.mul(g, da)
            }
        };
        self.derivs.insert((id, v), d);
        d
    }

    /// Degree of a node in the variables: 0 constant or parameter-only,
    /// 1 affine, 2 anything else.
    pub fn degree(&self, id: NodeId, memo: &mut HashMap<NodeId, u8>) -> u8 {
        if self.deps(id).is_empty() {
            return 0;
        }
        if let Some(&d) = memo.get(&id) {
            return d;
        }
        let d = match self.get(id) {
            Op::Leaf(_) => 1,
            Op::Add(a, b) | Op::Sub(a, b) => self.degree(a, memo).max(self.degree(b, memo)),
            Op::Neg(a) | Op::LoopSum(a, _) => self.degree(a, memo),
            Op::Mul(a, b) => {
                let (da, db) = (self.degree(a, memo), self.degree(b, memo));
                if da == 0 || db == 0 { da.max(db) } else { 2 }
            }
            Op::Div(a, b) if self.degree(b, memo) == 0 => self.degree(a, memo),
            _ => 2,
        };
        memo.insert(id, d);
        d
    }

    /// Nodes reachable from `roots`, in an order where operands come first.
    pub fn topo(&self, roots: &[NodeId]) -> Vec<NodeId> {
        self.topo_with(roots, true)
    }

    /// Like [`Dag::topo`], but without entering the summands of
    /// `LoopSum` nodes (they are evaluated inside their loops).
    pub fn topo_outside_loops(&self, roots: &[NodeId]) -> Vec<NodeId> {
        self.topo_with(roots, false)
    }

    fn topo_with(&self, roots: &[NodeId], into_loops: bool) -> Vec<NodeId> {
        let mut seen = vec![false; self.nodes.len()];
        let mut out = Vec::new();
        let mut stack: Vec<(NodeId, bool)> = roots.iter().rev().map(|&r| (r, false)).collect();
        while let Some((id, expanded)) = stack.pop() {
            let i = id.0 as usize;
            if expanded {
                out.push(id);
                continue;
            }
            if seen[i] {
                continue;
            }
            seen[i] = true;
            stack.push((id, true));
            let op = self.get(id);
            if !into_loops && matches!(op, Op::LoopSum(..)) {
                continue;
            }
            let (args, n) = op.args();
            for &a in args[..n].iter().rev() {
                if !seen[a.0 as usize] {
                    stack.push((a, false));
                }
            }
        }
        out
    }

    /// Arithmetic operations needed to evaluate `roots`: (as expression
    /// trees, each root separately and without sharing; with every
    /// distinct node evaluated once).
    pub fn op_counts(&self, roots: &[NodeId]) -> (f64, usize) {
        let order = self.topo(roots);
        let mut tree = vec![0.0f64; self.nodes.len()];
        let mut shared = 0usize;
        for &id in &order {
            let op = self.get(id);
            let (args, n) = op.args();
            if n == 0 {
                continue;
            }
            shared += 1;
            let mut t = 1.0;
            for &a in &args[..n] {
                t += tree[a.0 as usize];
            }
            tree[id.0 as usize] = t;
        }
        let total = roots.iter().map(|r| tree[r.0 as usize]).sum();
        (total, shared)
    }
}
