//! The expression DAG: hash-consing, constant folding, algebraic
//! simplification, structural zeros of derivatives, operation counts.

use codegen::problem::dag::{Dag, Func, Leaf, Op};
use codegen::problem::interp::{Env, eval};

#[test]
fn identical_expressions_share_one_node() {
    let mut d = Dag::new();
    let x = d.leaf(Leaf::State(0));
    let y = d.leaf(Leaf::State(1));
    let a = d.mul(x, y);
    let b = d.mul(y, x);
    assert_eq!(a, b, "commutative operands are ordered");
    let s1 = d.call(Func::Sin, a);
    let s2 = d.call(Func::Sin, b);
    assert_eq!(s1, s2);
    let n = d.len();
    let _ = d.add(s1, x);
    let _ = d.add(x, s2);
    assert_eq!(d.len(), n + 1);
}

#[test]
fn identities_and_constants_simplify() {
    let mut d = Dag::new();
    let x = d.leaf(Leaf::Control(0));
    let zero = d.constant(0.0);
    let one = d.constant(1.0);
    let two = d.constant(2.0);
    let three = d.constant(3.0);
    assert_eq!(d.mul(x, zero), zero);
    assert_eq!(d.mul(one, x), x);
    assert_eq!(d.add(x, zero), x);
    assert_eq!(d.sub(x, zero), x);
    assert_eq!(d.sub(x, x), zero);
    assert_eq!(d.div(x, one), x);
    assert_eq!(d.div(zero, x), zero);
    let nx = d.neg(x);
    assert_eq!(d.neg(nx), x);
    assert_eq!(d.op(Op::Powi(x, 1)), x);
    assert_eq!(d.op(Op::Powi(x, 0)), one);
    let six = d.mul(two, three);
    assert_eq!(d.as_const(six), Some(6.0));
    let s = d.call(Func::Sqrt, six);
    assert_eq!(d.as_const(s), Some(6.0f64.sqrt()));
    // x + (-y) becomes x - y; x * x becomes x^2.
    let y = d.leaf(Leaf::Control(1));
    let ny = d.neg(y);
    let a = d.add(x, ny);
    assert_eq!(d.get(a), Op::Sub(x, y));
    let xx = d.mul(x, x);
    assert_eq!(d.get(xx), Op::Powi(x, 2));
    // Division by zero is not folded into an infinity.
    let inf = d.div(one, zero);
    assert!(d.as_const(inf).is_none());
}

#[test]
fn derivatives_are_exact_and_structural_zeros_cost_nothing() {
    let mut d = Dag::new();
    let x = d.leaf(Leaf::State(0));
    let y = d.leaf(Leaf::State(1));
    let u = d.leaf(Leaf::Control(0));
    // f = sin(x) * y + u^3 / y
    let sx = d.call(Func::Sin, x);
    let t = d.mul(sx, y);
    let u3 = d.op(Op::Powi(u, 3));
    let q = d.div(u3, y);
    let f = d.add(t, q);
    let zero = d.constant(0.0);
    let before = d.len();
    let dz = d.diff(f, Leaf::State(7));
    assert_eq!(dz, zero);
    assert_eq!(d.len(), before, "no node for a structural zero");
    let dx = d.diff(f, Leaf::State(0));
    let dy = d.diff(f, Leaf::State(1));
    let du = d.diff(f, Leaf::Control(0));
    let (xv, yv, uv) = (0.7, 1.3, -0.4);
    let env = Env {
        x: &[xv, yv],
        u: &[uv],
        s: 1.0,
        params: &[],
        elem_sizes: &[],
        index: 0,
    };
    let v = eval(&d, &[dx, dy, du], &env);
    let expect = [
        xv.cos() * yv,
        xv.sin() - uv.powi(3) / (yv * yv),
        3.0 * uv * uv / yv,
    ];
    for (a, b) in v.iter().zip(expect) {
        assert!((a - b).abs() < 1e-14, "{v:?} vs {expect:?}");
    }
}

#[test]
fn shared_nodes_count_once_after_cse() {
    let mut d = Dag::new();
    let x = d.leaf(Leaf::State(0));
    let s = d.call(Func::Sin, x);
    let a = d.mul(s, s);
    let b = d.add(a, s);
    let (tree, shared) = d.op_counts(&[b, a]);
    // a = sin(x)^2: 2 ops as a tree; b = a + sin(x): 4 ops as a tree.
    assert_eq!(tree, 6.0);
    assert_eq!(shared, 3);
}
