//! Semantics of the language's operators and field helpers, evaluated by
//! the interpreter and compared with independent formulas written here;
//! guesses, lowering and robustness against malformed input.

use codegen::problem::interp::{Env, eval};
use codegen::problem::{lower, parse_str, spec::Spec};

fn spec(body: &str) -> Spec {
    let text = format!(
        "problem t;
settings {{ nodes: 5 }}
state q: [4] {{ initial: free }}
state v: [3] {{ initial: free }}
control w: [3];
time {{ final: 1.0 }}
dynamics {{ d/dt q = 0 * q; d/dt v = 0 * v; }}
{body}"
    );
    parse_str(&text, "t.traj").unwrap_or_else(|e| panic!("{e}"))
}

/// Values of the map of the constraint `name` at state (q, v), control w.
fn map(s: &Spec, name: &str, q: [f64; 4], v: [f64; 3], w: [f64; 3]) -> Vec<f64> {
    let c = s
        .constraints
        .iter()
        .find(|c| c.name == name)
        .expect("constraint");
    let x: Vec<f64> = q.iter().chain(&v).copied().collect();
    let (params, sizes): (Vec<Vec<f64>>, Vec<usize>) = s
        .params
        .iter()
        .map(|p| (p.default.clone(), p.shape.len()))
        .unzip();
    let env = Env {
        x: &x,
        u: &w,
        s: 1.0,
        params: &params,
        elem_sizes: &sizes,
        index: 0,
    };
    eval(&s.dag, &c.map, &env)
}

fn hamilton(p: [f64; 4], q: [f64; 4]) -> [f64; 4] {
    [
        p[0] * q[0] - p[1] * q[1] - p[2] * q[2] - p[3] * q[3],
        p[0] * q[1] + p[1] * q[0] + p[2] * q[3] - p[3] * q[2],
        p[0] * q[2] - p[1] * q[3] + p[2] * q[0] + p[3] * q[1],
        p[0] * q[3] + p[1] * q[2] - p[2] * q[1] + p[3] * q[0],
    ]
}

fn assert_close(a: &[f64], b: &[f64]) {
    assert_eq!(a.len(), b.len());
    for (x, y) in a.iter().zip(b) {
        assert!((x - y).abs() <= 1e-12 * (1.0 + y.abs()), "{a:?} vs {b:?}");
    }
}

const Q: [f64; 4] = [0.8, -0.2, 0.5, 0.1];
const V: [f64; 3] = [0.3, -1.2, 2.0];
const W: [f64; 3] = [0.7, 0.4, -0.9];

fn unit(q: [f64; 4]) -> [f64; 4] {
    let n = q.iter().map(|x| x * x).sum::<f64>().sqrt();
    q.map(|x| x / n)
}

#[test]
fn qdcm_rotates_like_the_quaternion_sandwich() {
    let s = spec("constraint c at [0]: qdcm(q / norm2(q)) * v == 0;");
    let qu = unit(Q);
    let conj = [qu[0], -qu[1], -qu[2], -qu[3]];
    let r = hamilton(hamilton(qu, [0.0, V[0], V[1], V[2]]), conj);
    assert_close(&map(&s, "c", Q, V, W), &r[1..]);
}

#[test]
fn omega_is_the_quaternion_rate_matrix() {
    let s = spec("constraint c at [0]: 0.5 * omega(w) * q == 0;");
    let r = hamilton(Q, [0.0, W[0], W[1], W[2]]).map(|x| 0.5 * x);
    assert_close(&map(&s, "c", Q, V, W), &r);
}

#[test]
fn qmul_is_the_hamilton_product() {
    let s = spec("constraint c at [0]: qmul(q, [1, 2, 3, 4]) == 0;");
    assert_close(&map(&s, "c", Q, V, W), &hamilton(Q, [1.0, 2.0, 3.0, 4.0]));
}

#[test]
fn skew_matches_cross() {
    let s = spec("constraint a at [0]: skew(v) * w == 0;\nconstraint b at [0]: cross(v, w) == 0;");
    let c = [
        V[1] * W[2] - V[2] * W[1],
        V[2] * W[0] - V[0] * W[2],
        V[0] * W[1] - V[1] * W[0],
    ];
    assert_close(&map(&s, "a", Q, V, W), &c);
    assert_close(&map(&s, "b", Q, V, W), &c);
}

#[test]
fn norms_products_indexing_and_elementwise_functions() {
    let s = spec(
        "const M = [[1, 2, 3], [4, 5, 6]];
param p: [2, 2] = [[1, 2], [3, 4]];
constraint norms at [0]: [norm1(v), norm2(v), norm_inf(v), dot(v, w), sum(v), sumsq(v)] == 0;
constraint slices at [0]: q[1..3] - v[..2] == 0;
constraint tail at [0]: q[3..] == 0;
constraint mat at [0]: M * v - [M[1, 2], transpose(M)[2][1]] == 0;
constraint pm at [0]: p[1, 0] * v[0] + p[0][1] == 0;
constraint funcs at [0]: [sin(v[0]), atan2(v[0], v[1]), min(v), max(v[0], v[1]), abs(v[1]), v[2]^3, exp(ln(v[2]))] == 0;
constraint elementwise at [0]: v * w / 2 - 1 == 0;",
    );
    let n1: f64 = V.iter().map(|x| x.abs()).sum();
    let n2 = V.iter().map(|x| x * x).sum::<f64>().sqrt();
    let dot: f64 = V.iter().zip(&W).map(|(a, b)| a * b).sum();
    assert_close(
        &map(&s, "norms", Q, V, W),
        &[n1, n2, 2.0, dot, V.iter().sum(), n2 * n2],
    );
    assert_close(&map(&s, "slices", Q, V, W), &[Q[1] - V[0], Q[2] - V[1]]);
    assert_close(&map(&s, "tail", Q, V, W), &[Q[3]]);
    let mv = [
        V[0] + 2.0 * V[1] + 3.0 * V[2] - 6.0,
        4.0 * V[0] + 5.0 * V[1] + 6.0 * V[2] - 6.0,
    ];
    assert_close(&map(&s, "mat", Q, V, W), &mv);
    assert_close(&map(&s, "pm", Q, V, W), &[3.0 * V[0] + 2.0]);
    assert_close(
        &map(&s, "funcs", Q, V, W),
        &[V[0].sin(), V[0].atan2(V[1]), -1.2, 0.3, 1.2, 8.0, 2.0],
    );
    let ew: Vec<f64> = V.iter().zip(&W).map(|(a, b)| a * b / 2.0 - 1.0).collect();
    assert_close(&map(&s, "elementwise", Q, V, W), &ew);
}

#[test]
fn keyframe_guesses_interpolate_linearly_between_nodes() {
    let text = "problem k;
settings { nodes: 5 }
param gates: [[2]; 2] = [[4, 0], [4, 4]];
state p: [2] { initial: [0, 0], final: [0, 4], guess: keyframes { 0: [0, 0], 2: gates[0], 3: gates[1] } }
control u: [2] { bounds: -1 ..= 1 }
state y { initial: 1, final: 3 }
time { final: free, bounds: 1 ..= 10, guess: 4 }
dynamics { d/dt p = u; d/dt y = 0; }";
    let s = parse_str(text, "k.traj").unwrap_or_else(|e| panic!("{e}"));
    let g: Vec<Vec<f64>> = s.states[0].guess.clone();
    assert_eq!(
        g,
        vec![
            vec![0.0, 0.0],
            vec![2.0, 0.0],
            vec![4.0, 0.0],
            vec![4.0, 4.0],
            vec![4.0, 4.0]
        ]
    );
    // Without a guess, fixed ends are joined linearly.
    assert_eq!(
        s.states[1].guess.iter().map(|r| r[0]).collect::<Vec<_>>(),
        vec![1.0, 1.5, 2.0, 2.5, 3.0]
    );
    let m = lower::lower(&s);
    assert_eq!(m.time.dilation, (1.0, 10.0));
}

#[test]
fn lowering_adds_ctcs_and_running_cost_states() {
    let text = "problem l;
settings { nodes: 4 }
state x { bounds: -1 ..= 1, initial: 0, final: free }
control u;
time { final: 2.0 }
dynamics { d/dt x = u; }
constraint slow ctcs: u <= 0.5;
constraint far ctcs(edge): x >= -0.5;
minimize 3 * integral(u^2) + final(x);";
    let m = lower::lower(&parse_str(text, "l.traj").unwrap_or_else(|e| panic!("{e}")));
    let names: Vec<&str> = m.states.iter().map(|b| b.name.as_str()).collect();
    assert_eq!(names, vec!["x", "ctcs_path", "ctcs_edge", "running_cost"]);
    assert_eq!(m.initial, vec![Some(0.0), Some(0.0), Some(0.0), Some(0.0)]);
    assert_eq!(m.objective_final, vec![(0, 1.0), (3, 1.0)]);
    assert_eq!(m.objective_time, 0.0);
    // f = s * [u, max(0, u - 0.5)^2, max(0, -0.5 - x)^2, 3 u^2] at x = -1, u = 1, s = 2.
    let env = Env {
        x: &[-1.0, 0.0, 0.0, 0.0],
        u: &[1.0],
        s: 2.0,
        params: &[],
        elem_sizes: &[],
        index: 0,
    };
    assert_close(&m.eval_f(&env), &[2.0, 0.5, 0.5, 6.0]);
}

#[test]
fn malformed_input_never_panics() {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../generated/problems/quadrotor_racing.traj"
    );
    let text = std::fs::read_to_string(path).expect("problem");
    let tokens: Vec<&str> = text
        .split_inclusive(|c: char| c.is_whitespace() || "[](){},;:".contains(c))
        .collect();
    let mut seed: u64 = 0x2545_f491_4f6c_dd1d;
    let mut rejected = 0;
    for _ in 0..400 {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        let k = (seed % tokens.len() as u64) as usize;
        let mut t: Vec<&str> = tokens.clone();
        match seed % 4 {
            0 => {
                t.remove(k);
            }
            1 => t.insert(k, "]"),
            2 => t[k] = "q ",
            _ => t.truncate(k),
        }
        let mutated: String = t.concat();
        if parse_str(&mutated, "m.traj").is_err() {
            rejected += 1;
        }
    }
    assert!(
        rejected > 100,
        "only {rejected} of 400 mutations were rejected"
    );
}

#[test]
fn time_is_available_as_a_state() {
    let text = "problem track;
settings { nodes: 5 }
state r { initial: 0 }
control u;
time { final: 40 }
let target = 20 * sin(2 * pi * t / 40);
dynamics { d/dt r = u; }
constraint near ctcs: abs(r - target) <= 16;";
    let s = parse_str(text, "track.traj").unwrap_or_else(|e| panic!("{e}"));
    let names: Vec<&str> = s.states.iter().map(|v| v.name.as_str()).collect();
    assert_eq!(names, vec!["r", "t"]);
    assert_eq!(
        s.states[1].initial,
        codegen::problem::spec::Boundary::Fixed(vec![0.0])
    );
    let g: Vec<f64> = s.states[1].guess.iter().map(|r| r[0]).collect();
    assert_eq!(g, vec![0.0, 10.0, 20.0, 30.0, 40.0]);
    let m = lower::lower(&s);
    // f = s * [u, 1, max(0, |r - target(t)| - 16)^2] at r = 0, t = 10 (target 20), u = 2, s = 40.
    let env = Env {
        x: &[0.0, 10.0, 0.0],
        u: &[2.0],
        s: 40.0,
        params: &[],
        elem_sizes: &[],
        index: 0,
    };
    assert_close(&m.eval_f(&env), &[80.0, 40.0, 40.0 * 16.0]);
}

#[test]
fn boundary_values_can_mix_fixed_and_free_components() {
    let text = "problem mix;
settings { nodes: 3 }
state p: [3] { initial: [1, free, 3], final: [free, 0, free] }
control u: [3];
time { final: 1 }
dynamics { d/dt p = u; }";
    let m = lower::lower(&parse_str(text, "mix.traj").unwrap_or_else(|e| panic!("{e}")));
    assert_eq!(m.initial, vec![Some(1.0), None, Some(3.0)]);
    assert_eq!(m.final_, vec![None, Some(0.0), None]);
    // The guess joins the given components and takes 0 for the free ones.
    assert_eq!(m.state_guess[1], vec![0.5, 0.0, 1.5]);
}

#[test]
fn sums_over_parameter_arrays() {
    let s = spec(
        "param pts: [[3]; 3] = [[1, 0, 0], [0, 2, 0], [0, 0, 3]];
param wts: [[]; 3] = [1, 10, 100];
constraint c at [0]: sum(k in pts: wts[k] * sumsq(v - pts[k])) == 0;",
    );
    let d = |p: [f64; 3]| V.iter().zip(p).map(|(a, b)| (a - b) * (a - b)).sum::<f64>();
    let expect = d([1.0, 0.0, 0.0]) + 10.0 * d([0.0, 2.0, 0.0]) + 100.0 * d([0.0, 0.0, 3.0]);
    assert_close(&map(&s, "c", Q, V, W), &[expect]);
    let nested = "param pts: [[3]; 3] = [[1, 0, 0], [0, 2, 0], [0, 0, 3]];
constraint c[i in pts] at [0]: sum(k in pts: norm2(v - pts[k])) <= 1;";
    let text = format!(
        "problem n; state v: [3] {{ initial: 0 }} control w: [3]; time {{ final: 1 }} dynamics {{ d/dt v = w; }} {nested}"
    );
    let e = parse_str(&text, "n.traj")
        .err()
        .map(|e| e.rendered)
        .unwrap_or_default();
    assert!(e.contains("cannot be nested in another loop"), "{e}");
}
