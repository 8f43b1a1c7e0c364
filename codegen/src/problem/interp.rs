//! Numeric interpreter of the expression DAG, generic over the scalar.
//!
//! The interpreter walks the graph the emitter starts from (before
//! differentiation), so evaluating it with dual numbers gives derivatives
//! that are independent of the symbolic differentiation and of the emitted
//! code.

use super::dag::{Dag, Elem, Func, Leaf, NodeId, Op};
use std::ops::{Add, Div, Mul, Neg, Sub};

/// A scalar the interpreter can compute with: `f64`, dual numbers, ...
pub trait Scalar:
    Clone
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
{
    /// A constant.
    fn from_f64(v: f64) -> Self;
    /// The real part (used for branches: `min`, `max`, `abs`, steps).
    fn re(&self) -> f64;
    /// Integer power.
    fn powi(&self, k: i32) -> Self;
    /// Real power.
    fn powf(&self, e: &Self) -> Self;
    /// One-argument function (`Sign` and `Step` are handled by the caller).
    fn func(&self, f: Func) -> Self;
    /// `atan2(self, x)`.
    fn atan2(&self, x: &Self) -> Self;
}

impl Scalar for f64 {
    fn from_f64(v: f64) -> Self {
        v
    }
    fn re(&self) -> f64 {
        *self
    }
    fn powi(&self, k: i32) -> Self {
        f64::powi(*self, k)
    }
    fn powf(&self, e: &Self) -> Self {
        f64::powf(*self, *e)
    }
    fn func(&self, f: Func) -> Self {
        let x = *self;
        match f {
            Func::Sin => x.sin(),
            Func::Cos => x.cos(),
            Func::Tan => x.tan(),
            Func::Asin => x.asin(),
            Func::Acos => x.acos(),
            Func::Atan => x.atan(),
            Func::Sqrt => x.sqrt(),
            Func::Exp => x.exp(),
            Func::Ln => x.ln(),
            Func::Abs => x.abs(),
            Func::Sign => sign(x),
            Func::Step => step(x),
        }
    }
    fn atan2(&self, x: &Self) -> Self {
        f64::atan2(*self, *x)
    }
}

fn sign(x: f64) -> f64 {
    if x > 0.0 {
        1.0
    } else if x < 0.0 {
        -1.0
    } else {
        0.0
    }
}

fn step(x: f64) -> f64 {
    if x > 0.0 { 1.0 } else { 0.0 }
}

/// Applies one operation, reading operand values through `val`.
pub fn apply<S: Scalar>(op: &Op, val: impl Fn(NodeId) -> S) -> S {
    match *op {
        Op::Const(b) => S::from_f64(f64::from_bits(b)),
        Op::Leaf(_) => S::from_f64(f64::NAN),
        Op::Add(a, b) => val(a) + val(b),
        Op::Sub(a, b) => val(a) - val(b),
        Op::Mul(a, b) => val(a) * val(b),
        Op::Div(a, b) => val(a) / val(b),
        Op::Neg(a) => -val(a),
        Op::Powi(a, k) => val(a).powi(k),
        Op::Powf(a, b) => val(a).powf(&val(b)),
        Op::Call(Func::Sign, a) => S::from_f64(sign(val(a).re())),
        Op::Call(Func::Step, a) => S::from_f64(step(val(a).re())),
        Op::Call(Func::Abs, a) => {
            let x = val(a);
            if x.re() < 0.0 { -x } else { x }
        }
        Op::Call(f, a) => val(a).func(f),
        Op::Atan2(a, b) => val(a).atan2(&val(b)),
        Op::Min(a, b) => {
            let (x, y) = (val(a), val(b));
            if x.re() <= y.re() { x } else { y }
        }
        Op::Max(a, b) => {
            let (x, y) = (val(a), val(b));
            if x.re() >= y.re() { x } else { y }
        }
        // Constant summand (folding); `eval` sums over the elements.
        Op::LoopSum(a, count) => S::from_f64(f64::from(count)) * val(a),
    }
}

/// Values of the symbols for one evaluation.
pub struct Env<'a, S> {
    /// Lowered state vector.
    pub x: &'a [S],
    /// Control vector.
    pub u: &'a [S],
    /// Time dilation.
    pub s: S,
    /// Parameter values: one flat row-major vector per parameter (arrays
    /// of elements concatenated).
    pub params: &'a [Vec<f64>],
    /// Element sizes of the parameters.
    pub elem_sizes: &'a [usize],
    /// Loop index for constraints over a parameter array.
    pub index: usize,
}

/// Evaluates `roots`; a symbol outside the environment evaluates to NaN.
pub fn eval<S: Scalar>(dag: &Dag, roots: &[NodeId], env: &Env<'_, S>) -> Vec<S> {
    let order = dag.topo(roots);
    let mut vals: Vec<Option<S>> = vec![None; dag.len()];
    let nan = S::from_f64(f64::NAN);
    for id in order {
        let op = dag.get(id);
        let v = match op {
            Op::Leaf(l) => match l {
                Leaf::State(k) => env.x.get(k as usize).cloned().unwrap_or(nan.clone()),
                Leaf::Control(k) => env.u.get(k as usize).cloned().unwrap_or(nan.clone()),
                Leaf::Dilation => env.s.clone(),
                Leaf::Param {
                    param,
                    elem,
                    offset,
                } => {
                    let size = env.elem_sizes.get(param as usize).copied().unwrap_or(0);
                    let e = match elem {
                        Elem::Whole => 0,
                        Elem::Fixed(k) => k as usize,
                        Elem::Loop => env.index,
                    };
                    let v = env
                        .params
                        .get(param as usize)
                        .and_then(|p| p.get(e * size + offset as usize))
                        .copied()
                        .unwrap_or(f64::NAN);
                    S::from_f64(v)
                }
            },
            Op::LoopSum(term, count) => {
                let mut acc = S::from_f64(0.0);
                for i in 0..count as usize {
                    let e = Env {
                        x: env.x,
                        u: env.u,
                        s: env.s.clone(),
                        params: env.params,
                        elem_sizes: env.elem_sizes,
                        index: i,
                    };
                    if let Some(t) = eval(dag, &[term], &e).into_iter().next() {
                        acc = acc + t;
                    }
                }
                acc
            }
            _ => apply(&op, |a| vals[a.0 as usize].clone().unwrap_or(nan.clone())),
        };
        vals[id.0 as usize] = Some(v);
    }
    roots
        .iter()
        .map(|r| vals[r.0 as usize].clone().unwrap_or(nan.clone()))
        .collect()
}
