//! Forward-mode dual numbers (num-dual) for the problem interpreter, and
//! dense Jacobians of interpreted expressions: derivatives that share the
//! parsed expression graph with the generator but neither its symbolic
//! differentiation nor its emitted code.

use codegen::problem::dag::{Dag, Func, NodeId};
use codegen::problem::interp::{Env, Scalar, eval};
use codegen::problem::lower::Model;
use num_dual::{Dual64, DualNum};
use std::ops::{Add, Div, Mul, Neg, Sub};

/// A dual number `re + eps * e` usable by the interpreter.
#[derive(Clone, Copy, Debug)]
pub struct Dual(pub Dual64);

macro_rules! binop {
    ($tr:ident, $f:ident, $op:tt) => {
        impl $tr for Dual {
            type Output = Dual;
            fn $f(self, o: Dual) -> Dual {
                Dual(self.0 $op o.0)
            }
        }
    };
}
binop!(Add, add, +);
binop!(Sub, sub, -);
binop!(Mul, mul, *);
binop!(Div, div, /);

impl Neg for Dual {
    type Output = Dual;
    fn neg(self) -> Dual {
        Dual(-self.0)
    }
}

impl Scalar for Dual {
    fn from_f64(v: f64) -> Self {
        Dual(Dual64::from_re(v))
    }
    fn re(&self) -> f64 {
        self.0.re
    }
    fn powi(&self, k: i32) -> Self {
        Dual(self.0.powi(k))
    }
    fn powf(&self, e: &Self) -> Self {
        if e.0.eps == 0.0 {
            Dual(self.0.powf(e.0.re))
        } else {
            Dual((self.0.ln() * e.0).exp())
        }
    }
    fn func(&self, f: Func) -> Self {
        let x = self.0;
        Dual(match f {
            Func::Sin => x.sin(),
            Func::Cos => x.cos(),
            Func::Tan => x.tan(),
            Func::Asin => x.asin(),
            Func::Acos => x.acos(),
            Func::Atan => x.atan(),
            Func::Sqrt => x.sqrt(),
            Func::Exp => x.exp(),
            Func::Ln => x.ln(),
            Func::Abs => {
                if x.re < 0.0 {
                    -x
                } else {
                    x
                }
            }
            // Piecewise constant: zero derivative.
            Func::Sign => Dual64::from_re(if x.re > 0.0 {
                1.0
            } else if x.re < 0.0 {
                -1.0
            } else {
                0.0
            }),
            Func::Step => Dual64::from_re(if x.re > 0.0 { 1.0 } else { 0.0 }),
        })
    }
    fn atan2(&self, x: &Self) -> Self {
        Dual(self.0.atan2(x.0))
    }
}

/// Point of evaluation: states, controls, dilation, parameters, loop index.
pub struct Point<'a> {
    /// States.
    pub x: &'a [f64],
    /// Controls.
    pub u: &'a [f64],
    /// Time dilation.
    pub s: f64,
    /// Flat parameter values.
    pub params: &'a [Vec<f64>],
    /// Element sizes of the parameters.
    pub elem_sizes: &'a [usize],
    /// Loop index.
    pub index: usize,
}

/// Values of `roots` in f64.
pub fn values(dag: &Dag, roots: &[NodeId], p: &Point<'_>) -> Vec<f64> {
    let env = Env {
        x: p.x,
        u: p.u,
        s: p.s,
        params: p.params,
        elem_sizes: p.elem_sizes,
        index: p.index,
    };
    eval(dag, roots, &env)
}

/// Dense Jacobian of `roots` by forward-mode dual numbers, one pass per
/// variable: columns ordered states, controls, dilation; `jac[r][c]`.
pub fn jacobian(dag: &Dag, roots: &[NodeId], p: &Point<'_>) -> Vec<Vec<f64>> {
    jacobian_of(p, |env| eval(dag, roots, env))
}

/// Values of the lowered dynamics `s * f` (loop terms over parameter
/// arrays included).
pub fn dynamics_values(model: &Model, p: &Point<'_>) -> Vec<f64> {
    let env = Env {
        x: p.x,
        u: p.u,
        s: p.s,
        params: p.params,
        elem_sizes: p.elem_sizes,
        index: p.index,
    };
    model.eval_f(&env)
}

/// Dense Jacobian of the lowered dynamics by dual numbers (loop terms
/// included); columns ordered states, controls, dilation.
pub fn dynamics_jacobian(model: &Model, p: &Point<'_>) -> Vec<Vec<f64>> {
    jacobian_of(p, |env| model.eval_f(env))
}

fn jacobian_of(p: &Point<'_>, f: impl Fn(&Env<'_, Dual>) -> Vec<Dual>) -> Vec<Vec<f64>> {
    let (nx, nu) = (p.x.len(), p.u.len());
    let nv = nx + nu + 1;
    let mut jac: Vec<Vec<f64>> = Vec::new();
    for j in 0..nv {
        let seed = |k: usize, v: f64| Dual(Dual64::new(v, if k == j { 1.0 } else { 0.0 }));
        let x: Vec<Dual> = p.x.iter().enumerate().map(|(k, &v)| seed(k, v)).collect();
        let u: Vec<Dual> =
            p.u.iter()
                .enumerate()
                .map(|(k, &v)| seed(nx + k, v))
                .collect();
        let env = Env {
            x: &x,
            u: &u,
            s: seed(nx + nu, p.s),
            params: p.params,
            elem_sizes: p.elem_sizes,
            index: p.index,
        };
        let out = f(&env);
        if jac.is_empty() {
            jac = vec![vec![0.0; nv]; out.len()];
        }
        for (r, d) in out.into_iter().enumerate() {
            jac[r][j] = d.0.eps;
        }
    }
    jac
}
