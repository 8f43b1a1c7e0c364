//! Constraint-count scaling of `obstacle_field`: the same problem with 10,
//! 100 and 1000 spherical obstacles (`obstacle_field_10.traj`,
//! `obstacle_field_100.traj`, `obstacle_field.traj`), the keep-out
//! constraint one CTCS constraint over the runtime parameter arrays.
//!
//! * Code size does not grow with the count: the three generated crates are
//!   the same text once the crate name, the structural hash, the array
//!   length and the default obstacle data are abstracted, so the compiled
//!   code is the same loop for every count (only the data differs).
//! * Each converges; with 1000 obstacles the final time is checked against
//!   the peer's 9.6925 s and the path between the nodes against the
//!   obstacles.

use std::path::{Path, PathBuf};

use host_tests::scvx_check::{Trajectory, big_stack, box_violation, propagate_with_ctcs};
use solver_core::scvx::{Hold, NoObserver, Status};

fn crate_dir(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../generated")
        .join(name)
}

/// The crates of the study: (crate name, obstacle count).
const CRATES: [(&str, usize); 3] = [
    ("obstacle_field_10", 10),
    ("obstacle_field_100", 100),
    ("obstacle_field", 1000),
];

/// True for a line that holds only default obstacle data: a center
/// `[x, y, z],` or a row of radii `r, r, ...,`.
fn is_data_line(line: &str) -> bool {
    let t = line.trim();
    let numeric = |s: &str| {
        !s.is_empty()
            && s.split(',')
                .map(str::trim)
                .filter(|p| !p.is_empty())
                .all(|p| p.parse::<f64>().is_ok())
    };
    if let Some(inner) = t.strip_prefix('[').and_then(|s| s.strip_suffix("],")) {
        return numeric(inner);
    }
    t.ends_with(',') && numeric(t)
}

/// The crate's source with its name, hash, obstacle count and default data
/// abstracted, and the number of values on the data lines removed.
fn normalized(name: &str, count: usize) -> (String, usize) {
    let dir = crate_dir(name);
    let mut out = String::new();
    let mut data_values = 0;
    for rel in ["Cargo.toml", "src/lib.rs", "src/model.rs", "src/solver.rs"] {
        let text = std::fs::read_to_string(dir.join(rel)).expect("generated file");
        out.push_str(&format!("== {rel}\n"));
        for line in text.lines() {
            if rel == "src/model.rs" && is_data_line(line) {
                data_values += line
                    .split([',', '[', ']'])
                    .filter(|p| p.trim().parse::<f64>().is_ok())
                    .count();
                continue;
            }
            let mut l = line.replace(name, "NAME");
            if let Some(at) = l.find("structural hash ") {
                l.truncate(at + "structural hash ".len());
            }
            l = l
                .replace(&format!("; {count}]"), "; LEN]")
                .replace(&format!("[Real; {count}]"), "[Real; LEN]");
            out.push_str(&l);
            out.push('\n');
        }
    }
    (out, data_values)
}

#[test]
fn generated_code_does_not_grow_with_the_obstacle_count() {
    let (reference, reference_values) = normalized(CRATES[0].0, CRATES[0].1);
    for (name, count) in CRATES {
        let (text, data_values) = normalized(name, count);
        // the default data is all that scales: three coordinates and one
        // radius per obstacle (the other numeric lines, such as the guess
        // table, are the same in every crate)
        assert_eq!(
            data_values - 4 * count,
            reference_values - 4 * CRATES[0].1,
            "{name}"
        );
        assert!(
            text.contains("; LEN]"),
            "{name}: the parameter arrays are not sized by the count"
        );
        if text != reference {
            let first = text
                .lines()
                .zip(reference.lines())
                .find(|(a, b)| a != b)
                .map(|(a, b)| format!("`{a}` against `{b}`"))
                .unwrap_or_else(|| "lengths differ".to_string());
            panic!(
                "{name} differs from {} beyond its data: {first}",
                CRATES[0].0
            );
        }
    }
}

#[test]
fn the_normalization_sees_a_change_in_code() {
    // a crate of another problem must not normalize to the same text
    let (a, _) = normalized("obstacle_field_10", 10);
    let (b, _) = normalized("obstacle_avoidance", 3);
    assert_ne!(a, b);
}

/// What one crate's solve gave.
#[derive(Debug)]
struct Outcome {
    status: Status,
    iterations: usize,
    final_time: f64,
    /// Worst `radius_i - ||r(t) - center_i||` on the propagated trajectory.
    keep_out: f64,
    /// Worst violation of the state and force boxes on it.
    boxes: f64,
    /// Largest nodal defect of the propagation.
    defect: f64,
}

/// Solves one crate of the study and checks its propagated trajectory.
macro_rules! solve_crate {
    ($krate:ident) => {
        big_stack(|| {
            use $krate::model::{self, NU, NX};
            let mut s = Box::new($krate::solver::Solver::new());
            let sum = s.solve(&mut NoObserver);
            let p = s.params;
            let prop = propagate_with_ctcs(
                &Trajectory {
                    nx: NX,
                    nu: NU,
                    x: s.states(),
                    u: s.controls(),
                    s: s.dilations(),
                    foh: s.settings.hold == Hold::Foh,
                },
                2000,
                &model::CTCS_STATES,
                |x, u, sd, f| {
                    let x: &[f64; NX] = x.try_into().expect("state size");
                    let u: &[f64; NU] = u.try_into().expect("control size");
                    let f: &mut [f64; NX] = f.try_into().expect("state size");
                    model::dynamics(x, u, sd, &p, f);
                },
                |x, _| {
                    p.centers
                        .iter()
                        .zip(&p.radii)
                        .map(|(c, r)| {
                            let d = (0..3).map(|i| (x[i] - c[i]).powi(2)).sum::<f64>();
                            r - d.sqrt()
                        })
                        .fold(f64::NEG_INFINITY, f64::max)
                },
            );
            let boxes =
                prop_boxes(s.states(), s.controls(), NX, NU, |x, u| {
                    box_violation(x, &model::STATE_LOWER, &model::STATE_UPPER, 0..6).max(
                        box_violation(u, &model::CONTROL_LOWER, &model::CONTROL_UPPER, 0..NU),
                    )
                });
            Outcome {
                status: sum.status,
                iterations: sum.iterations,
                final_time: sum.final_time,
                keep_out: prop.max_path_violation,
                boxes,
                defect: prop.max_defect,
            }
        })
    };
}

/// Worst box violation over the nodes.
fn prop_boxes(
    x: &[f64],
    u: &[f64],
    nx: usize,
    nu: usize,
    f: impl Fn(&[f64], &[f64]) -> f64,
) -> f64 {
    x.chunks(nx)
        .zip(u.chunks(nu))
        .map(|(x, u)| f(x, u))
        .fold(f64::NEG_INFINITY, f64::max)
}

/// The peer's final time with 1000 obstacles.
const PEER_FINAL_TIME: f64 = 9.6925;

fn solve_all() -> [(&'static str, Outcome); 3] {
    [
        ("obstacle_field_10", solve_crate!(obstacle_field_10)),
        ("obstacle_field_100", solve_crate!(obstacle_field_100)),
        ("obstacle_field", solve_crate!(obstacle_field)),
    ]
}

#[test]
fn every_count_converges() {
    let runs = solve_all();
    for (name, o) in &runs {
        eprintln!("{name}: {o:?}");
        assert_eq!(o.status, Status::Converged, "{name}");
        assert!(
            o.final_time > 0.0 && o.final_time <= 10.0 + 1e-9,
            "{name}: {o:?}"
        );
        // the description's trust-region tolerance is 1e-3, and the dilated
        // dynamics are bilinear in (time, control)
        assert!(o.defect < 2e-3, "{name}: {o:?}");
        assert!(o.boxes < 1e-6, "{name}: {o:?}");
        assert!(o.iterations <= 100, "{name}: {o:?}");
    }
    // the first 100 obstacles stay clear of the path (measured 0.19 m), so
    // 10 and 100 obstacles give the same trajectory
    assert!(runs[0].1.keep_out < -0.1 && runs[1].1.keep_out < -0.1);
    assert!((runs[0].1.final_time - runs[1].1.final_time).abs() < 1e-9);
    // no slower than the peer's trajectory through the same 1000 obstacles
    // (measured 8.7957 s against 9.6925 s)
    let o = &runs[2].1;
    assert!(o.final_time < PEER_FINAL_TIME, "{o:?}");
}

/// Between the nodes the 1000-obstacle path enters no obstacle by more
/// than 1e-3 m (measured 6.4e-4 m; the peer's: 4.0e-4 m), with the file's
/// CTCS allowance of 1e-10 (with the default 1e-4 it grazed by 5.9e-2 m).
#[test]
fn the_1000_obstacle_trajectory_stays_clear_between_nodes() {
    let runs = solve_all();
    let o = &runs[2].1;
    assert!(o.keep_out < 1e-3, "{o:?}");
}
