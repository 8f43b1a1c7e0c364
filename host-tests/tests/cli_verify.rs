//! `trajgen verify`: the host runtime in lockstep with the reference
//! solver.

use assert_cmd::Command;
use std::path::{Path, PathBuf};

fn problem(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../generated/problems")
        .join(name)
}

fn verify(args: &[&str], file: &Path) -> (Option<i32>, String, String) {
    let out = Command::cargo_bin("trajgen")
        .unwrap()
        .arg("verify")
        .arg(file)
        .args(args)
        .output()
        .unwrap();
    (
        out.status.code(),
        String::from_utf8(out.stdout).unwrap(),
        String::from_utf8(out.stderr).unwrap(),
    )
}

#[test]
fn the_brachistochrone_agrees_at_every_iteration() {
    let (code, out, err) = verify(&["--json"], &problem("brachistochrone.traj"));
    assert_eq!(code, Some(0), "{err}{out}");
    assert!(
        out.contains("verdict                 agrees with the reference"),
        "{out}"
    );
    assert!(out.contains("\n   1 "), "no iteration table:\n{out}");
    let v: serde_json::Value = serde_json::from_str(out.lines().last().unwrap()).unwrap();
    assert_eq!(v["passed"], true);
    assert!(v["first_divergence"].is_null());
    assert_eq!(v["reference_status"], "Converged");
    assert_eq!(v["lockstep_iterations"], v["reference_iterations"]);
    // interpreted and emitted derivatives, RK4 and the adaptive reference
    assert!(v["max_discretization_rel"].as_f64().unwrap() < 1e-6, "{v}");
}

#[test]
fn the_lockstep_can_stop_after_k_iterations() {
    let (code, out, err) = verify(
        &["--quiet", "--json", "--iterations", "3"],
        &problem("dubins_car.traj"),
    );
    assert!(code == Some(0) || code == Some(1), "{err}");
    let v: serde_json::Value = serde_json::from_str(out.trim()).unwrap();
    assert_eq!(v["lockstep_iterations"], 3, "{v}");
}

#[test]
fn a_malformed_file_exits_2() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("bad.traj");
    std::fs::write(&file, "problem bad;\nstate x { initial: 0 }\n").unwrap();
    let (code, _, err) = verify(&[], &file);
    assert_eq!(code, Some(2));
    assert!(err.contains("bad.traj"), "{err}");
}
