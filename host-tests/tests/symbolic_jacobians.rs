//! Jacobians of the emitted model code against independent answers: the
//! interpreter of the same expression graph evaluated with num-dual dual
//! numbers (agreement to 1e-12 relative) and central finite differences of
//! the emitted dynamics, at hundreds of random points per model.

use codegen::problem::lower::Model;
use host_tests::interp_dual::{Point, dynamics_jacobian, dynamics_values, jacobian, values};

const POINTS: usize = 300;
/// Dual numbers and the emitted symbolic derivatives differ only by rounding.
const DUAL_TOL: f64 = 1e-12;
/// Central differences with h = 1e-6 (1 + |v|): truncation O(h^2 f''') plus
/// rounding O(eps |f| / h).
const FD_TOL: f64 = 1e-7;

fn load(name: &str) -> Model {
    let path = format!(
        "{}/../generated/problems/{name}.traj",
        env!("CARGO_MANIFEST_DIR")
    );
    let spec =
        codegen::problem::parse_file(std::path::Path::new(&path)).unwrap_or_else(|e| panic!("{e}"));
    codegen::problem::lower::lower(&spec)
}

struct Rng(u64);
impl Rng {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
    fn within(&mut self, lo: Option<f64>, hi: Option<f64>, center: f64) -> f64 {
        match (lo, hi) {
            (Some(l), Some(h)) if h > l => l + (h - l) * self.next(),
            _ => center + 2.0 * self.next() - 1.0,
        }
    }
}

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol * (1.0 + b.abs())
}

fn check_sparsity(rows: &[usize], cols: &[usize], nrows: usize, ncols: usize) {
    assert_eq!(rows.len(), cols.len());
    for k in 0..rows.len() {
        assert!(rows[k] < nrows && cols[k] < ncols, "entry {k} out of range");
        if k > 0 {
            assert!(
                (rows[k - 1], cols[k - 1]) < (rows[k], cols[k]),
                "entries must be unique and row-major sorted"
            );
        }
    }
}

/// Dense matrix from sparse entries.
fn dense(rows: &[usize], cols: &[usize], vals: &[f64], m: usize, n: usize) -> Vec<Vec<f64>> {
    let mut d = vec![vec![0.0; n]; m];
    for k in 0..vals.len() {
        d[rows[k]][cols[k]] = vals[k];
    }
    d
}

macro_rules! model_test {
    ($test:ident, $krate:ident, $file:literal, seed = $seed:literal) => {
        #[test]
        fn $test() {
            use $krate::model as g;
            let model = load($file);
            assert_eq!(model.nx, g::NX);
            assert_eq!(model.nu, g::NU);
            check_sparsity(&g::A_ROWS, &g::A_COLS, g::NX, g::NX);
            check_sparsity(&g::B_ROWS, &g::B_COLS, g::NX, g::NU);
            let (params, sizes) = model.param_defaults();
            let p = g::Params::DEFAULT;
            let mut rng = Rng($seed);
            let mut worst_dual: f64 = 0.0;
            let mut worst_fd: f64 = 0.0;
            for _ in 0..POINTS {
                let node = (rng.next() * g::NODES as f64) as usize % g::NODES;
                let mut x = [0.0; g::NX];
                for k in 0..g::NX {
                    x[k] = rng.within(g::STATE_LOWER[k], g::STATE_UPPER[k], g::STATE_GUESS[node][k]);
                }
                let mut u = [0.0; g::NU];
                for k in 0..g::NU {
                    u[k] = rng.within(g::CONTROL_LOWER[k], g::CONTROL_UPPER[k], g::CONTROL_GUESS[node][k]);
                }
                let (slo, shi) = g::DILATION_BOUNDS;
                let s = rng.within(Some(slo), Some(shi), slo);
                let mut f = [0.0; g::NX];
                let mut a = [0.0; g::A_NNZ];
                let mut b = [0.0; g::B_NNZ];
                let mut ds = [0.0; g::NX];
                g::dynamics_jacobians(&x, &u, s, &p, &mut f, &mut a, &mut b, &mut ds);
                let mut f_only = [0.0; g::NX];
                g::dynamics(&x, &u, s, &p, &mut f_only);
                assert_eq!(f, f_only, "dynamics and dynamics_jacobians disagree on f");
                let pt = Point { x: &x, u: &u, s, params: &params, elem_sizes: &sizes, index: 0 };
                let fi = dynamics_values(&model, &pt);
                let jd = dynamics_jacobian(&model, &pt);
                let ad = dense(&g::A_ROWS, &g::A_COLS, &a, g::NX, g::NX);
                let bd = dense(&g::B_ROWS, &g::B_COLS, &b, g::NX, g::NU);
                for r in 0..g::NX {
                    assert!(close(f[r], fi[r], DUAL_TOL), "f[{r}]: emitted {} interpreter {}", f[r], fi[r]);
                    for c in 0..g::NX + g::NU + 1 {
                        let e = if c < g::NX {
                            ad[r][c]
                        } else if c < g::NX + g::NU {
                            bd[r][c - g::NX]
                        } else {
                            ds[r]
                        };
                        let d = jd[r][c];
                        worst_dual = worst_dual.max((e - d).abs() / (1.0 + d.abs()));
                        assert!(
                            close(e, d, DUAL_TOL),
                            "d f[{r}] / d v[{c}]: emitted {e}, dual {d} at x={x:?} u={u:?} s={s}"
                        );
                    }
                }
                // Central differences of the emitted dynamics.
                for c in 0..g::NX + g::NU + 1 {
                    let (mut xp, mut xm, mut up, mut um, mut sp, mut sm) = (x, x, u, u, s, s);
                    let h;
                    if c < g::NX {
                        h = 1e-6 * (1.0 + x[c].abs());
                        xp[c] += h;
                        xm[c] -= h;
                    } else if c < g::NX + g::NU {
                        h = 1e-6 * (1.0 + u[c - g::NX].abs());
                        up[c - g::NX] += h;
                        um[c - g::NX] -= h;
                    } else {
                        h = 1e-6 * (1.0 + s.abs());
                        sp += h;
                        sm -= h;
                    }
                    let (mut fp, mut fm) = ([0.0; g::NX], [0.0; g::NX]);
                    g::dynamics(&xp, &up, sp, &p, &mut fp);
                    g::dynamics(&xm, &um, sm, &p, &mut fm);
                    for r in 0..g::NX {
                        let fd = (fp[r] - fm[r]) / (2.0 * h);
                        let d = jd[r][c];
                        let scale = 1.0 + d.abs() + f[r].abs();
                        worst_fd = worst_fd.max((fd - d).abs() / scale);
                        assert!(
                            (fd - d).abs() <= FD_TOL * scale,
                            "finite difference d f[{r}] / d v[{c}]: {fd} vs {d}"
                        );
                    }
                }
            }
            eprintln!("{}: worst relative error vs dual {worst_dual:.2e}, vs finite differences {worst_fd:.2e}", $file);
        }
    };
}

model_test!(
    quadrotor_dynamics_jacobians,
    quadrotor_racing,
    "quadrotor_racing",
    seed = 0x9e3779b97f4a7c15
);
model_test!(
    rocket_dynamics_jacobians,
    powered_descent,
    "powered_descent",
    seed = 0x2545f4914f6cdd1d
);
model_test!(
    dubins_dynamics_jacobians,
    dubins_car,
    "dubins_car",
    seed = 0x853c49e6748fea9b
);
model_test!(
    brachistochrone_dynamics_jacobians,
    brachistochrone,
    "brachistochrone",
    seed = 0xda3e39cb94b95bdb
);
model_test!(
    three_link_arm_dynamics_jacobians,
    three_link_arm,
    "three_link_arm",
    seed = 0x5851f42d4c957f2d
);

/// Checks one emitted nodal constraint against the interpreter.
macro_rules! constraint_test {
    ($test:ident, $krate:ident, $file:literal, $name:literal, $fun:ident, $jac:ident,
     $rows:ident, $jxn:ident, $jun:ident, $jxr:ident, $jxc:ident, $jur:ident, $juc:ident) => {
        #[test]
        fn $test() {
            use $krate::model as g;
            let model = load($file);
            let con = model
                .constraints
                .iter()
                .find(|c| c.name == $name)
                .expect("constraint in the model");
            let info = g::CONSTRAINTS
                .iter()
                .find(|c| c.name == $name)
                .expect("constraint table");
            assert_eq!(info.rows, g::$rows);
            assert_eq!(info.count, con.count);
            check_sparsity(&g::$jxr, &g::$jxc, g::$rows, g::NX);
            check_sparsity(&g::$jur, &g::$juc, g::$rows, g::NU);
            let (params, sizes) = model.param_defaults();
            let p = g::Params::DEFAULT;
            let mut rng = Rng(0x1234_5678_9abc_def1);
            for _ in 0..POINTS {
                let mut x = [0.0; g::NX];
                for k in 0..g::NX {
                    x[k] = rng.within(g::STATE_LOWER[k], g::STATE_UPPER[k], 0.0);
                }
                let mut u = [0.0; g::NU];
                for k in 0..g::NU {
                    u[k] = rng.within(g::CONTROL_LOWER[k], g::CONTROL_UPPER[k], 0.0);
                }
                let i = (rng.next() * con.count as f64) as usize % con.count;
                let mut c = [0.0; g::$rows];
                let mut c2 = [0.0; g::$rows];
                let mut jx = [0.0; g::$jxn];
                let mut ju = [0.0; g::$jun];
                assert!(g::$fun(&x, &u, &p, i, &mut c));
                assert!(g::$jac(&x, &u, &p, i, &mut c2, &mut jx, &mut ju));
                assert_eq!(c, c2);
                let pt = Point {
                    x: &x,
                    u: &u,
                    s: 1.0,
                    params: &params,
                    elem_sizes: &sizes,
                    index: i,
                };
                let ci = values(&model.dag, &con.map, &pt);
                let jd = jacobian(&model.dag, &con.map, &pt);
                let jxd = dense(&g::$jxr, &g::$jxc, &jx, g::$rows, g::NX);
                let jud = dense(&g::$jur, &g::$juc, &ju, g::$rows, g::NU);
                for r in 0..g::$rows {
                    assert!(
                        close(c[r], ci[r], DUAL_TOL),
                        "c[{r}]: {} vs {}",
                        c[r],
                        ci[r]
                    );
                    for k in 0..g::NX {
                        assert!(
                            close(jxd[r][k], jd[r][k], DUAL_TOL),
                            "dc[{r}]/dx[{k}]: {} vs {}",
                            jxd[r][k],
                            jd[r][k]
                        );
                    }
                    for k in 0..g::NU {
                        assert!(
                            close(jud[r][k], jd[r][g::NX + k], DUAL_TOL),
                            "dc[{r}]/du[{k}]"
                        );
                    }
                }
            }
            // An array element out of range is reported, not a panic.
            let (x, u) = ([0.0; g::NX], [0.0; g::NU]);
            let mut c = [0.0; g::$rows];
            if con.over.is_some() {
                assert!(!g::$fun(&x, &u, &p, con.count, &mut c));
            }
        }
    };
}

constraint_test!(
    quadrotor_gate_constraint,
    quadrotor_racing,
    "quadrotor_racing",
    "gate",
    constraint_gate,
    constraint_gate_jacobian,
    GATE_ROWS,
    GATE_JX_NNZ,
    GATE_JU_NNZ,
    GATE_JX_ROWS,
    GATE_JX_COLS,
    GATE_JU_ROWS,
    GATE_JU_COLS
);
constraint_test!(
    arm_reach_constraint,
    three_link_arm,
    "three_link_arm",
    "reach",
    constraint_reach,
    constraint_reach_jacobian,
    REACH_ROWS,
    REACH_JX_NNZ,
    REACH_JU_NNZ,
    REACH_JX_ROWS,
    REACH_JX_COLS,
    REACH_JU_ROWS,
    REACH_JU_COLS
);

#[test]
fn gate_constraint_is_a_convex_infinity_norm_cone_at_the_gate_nodes() {
    use quadrotor_racing::model as g;
    let gate = &g::CONSTRAINTS[0];
    assert_eq!(gate.class, g::ConstraintClass::Convex);
    assert_eq!(gate.form, g::ConstraintForm::Cone(g::Norm::Inf));
    let expect: Vec<(usize, usize)> = (0..10).map(|i| (2 * (i + 1), i)).collect();
    assert_eq!(gate.at, expect.as_slice());
    // At the gate center the cone holds with margin 1; 1e-4 off along x it is tight.
    let p = g::Params::DEFAULT;
    let mut x = [0.0; g::NX];
    x[..3].copy_from_slice(&p.gates[3]);
    let mut c = [0.0; g::GATE_ROWS];
    assert!(g::constraint_gate(&x, &[0.0; g::NU], &p, 3, &mut c));
    assert_eq!(c, [1.0, 0.0, 0.0, 0.0]);
    x[0] += 1e-4;
    assert!(g::constraint_gate(&x, &[0.0; g::NU], &p, 3, &mut c));
    assert!((c[1] - 1.0).abs() < 1e-9);
}

/// The keep-out sum over 1000 obstacles is one loop in the emitted code;
/// its Jacobian rows match dual numbers at points inside obstacles, where
/// the penalty is active.
#[test]
fn obstacle_field_loop_jacobian() {
    use obstacle_field::model as g;
    let model = load("obstacle_field");
    assert_eq!(model.loops.len(), 1);
    assert_eq!(model.loops[0].count, 1000);
    check_sparsity(&g::A_ROWS, &g::A_COLS, g::NX, g::NX);
    let (params, sizes) = model.param_defaults();
    let p = g::Params::DEFAULT;
    let mut rng = Rng(0x0bad_5eed_1234_5678);
    let mut active = 0;
    for _ in 0..40 {
        let k = (rng.next() * 1000.0) as usize % 1000;
        let mut x = [0.0; g::NX];
        for (j, xj) in x.iter_mut().enumerate() {
            *xj = match p.centers[k].get(j) {
                Some(c) => c + 0.5 * p.radii[k] * (2.0 * rng.next() - 1.0),
                None => 2.0 * rng.next() - 1.0,
            };
        }
        let u = [25.0 * (2.0 * rng.next() - 1.0), 3.0, -21.0];
        let s = 1.0 + 9.0 * rng.next();
        let (mut f, mut a, mut b, mut ds) =
            ([0.0; g::NX], [0.0; g::A_NNZ], [0.0; g::B_NNZ], [0.0; g::NX]);
        g::dynamics_jacobians(&x, &u, s, &p, &mut f, &mut a, &mut b, &mut ds);
        let pt = Point {
            x: &x,
            u: &u,
            s,
            params: &params,
            elem_sizes: &sizes,
            index: 0,
        };
        let fi = dynamics_values(&model, &pt);
        let jd = dynamics_jacobian(&model, &pt);
        let ad = dense(&g::A_ROWS, &g::A_COLS, &a, g::NX, g::NX);
        let bd = dense(&g::B_ROWS, &g::B_COLS, &b, g::NX, g::NU);
        let row = g::STATE_CTCS_PATH.start;
        if jd[row][..3].iter().any(|&d| d != 0.0) {
            active += 1;
        }
        for r in 0..g::NX {
            assert!(
                close(f[r], fi[r], DUAL_TOL),
                "f[{r}]: {} vs {}",
                f[r],
                fi[r]
            );
            for c in 0..g::NX {
                assert!(
                    close(ad[r][c], jd[r][c], DUAL_TOL),
                    "a[{r}][{c}]: {} vs {}",
                    ad[r][c],
                    jd[r][c]
                );
            }
            for c in 0..g::NU {
                assert!(close(bd[r][c], jd[r][g::NX + c], DUAL_TOL), "b[{r}][{c}]");
            }
            assert!(close(ds[r], jd[r][g::NX + g::NU], DUAL_TOL), "ds[{r}]");
        }
    }
    assert!(
        active >= 30,
        "the keep-out term was active at only {active} points"
    );
}
