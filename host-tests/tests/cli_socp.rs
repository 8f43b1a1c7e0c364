//! `trajgen socp` as a process: output formats and exit codes.

use assert_cmd::Command;
use codegen::socp::{HostSolver, SocpProblem};
use std::path::{Path, PathBuf};

fn problems_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../generated/problems")
}

/// min 1/2 (x0^2 + x1^2) + 0.1 x1  s.t.  x0 + x1 = 1, x >= -5, ||x|| <= 1:
/// the solution is x = (0.55, 0.45) with objective 0.2975.
const SMALL: &str = r#"{
  "n": 2, "m": 5, "p": 1, "l": 2, "q": [3],
  "P": {"colptr": [0, 1, 2], "rowval": [0, 1], "nzval": [1.0, 1.0]},
  "c": [0.0, 0.1],
  "A": {"colptr": [0, 1, 2], "rowval": [0, 0], "nzval": [1.0, 1.0]},
  "b": [1.0],
  "G": {"colptr": [0, 2, 4], "rowval": [0, 3, 1, 4], "nzval": [-1.0, -1.0, -1.0, -1.0]},
  "h": [5.0, 5.0, 1.0, 0.0, 0.0]
}"#;

fn write(dir: &Path, name: &str, text: &str) -> PathBuf {
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path
}

fn trajgen() -> Command {
    Command::cargo_bin("trajgen").unwrap()
}

#[test]
fn solve_json_is_one_object_with_the_solution() {
    let dir = tempfile::tempdir().unwrap();
    let input = write(dir.path(), "small.json", SMALL);
    let out = trajgen()
        .args(["socp", "solve", "--json", "--repeat", "3", "--input"])
        .arg(&input)
        .output()
        .unwrap();
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["status"], "Solved");
    let x: Vec<f64> = serde_json::from_value(v["x"].clone()).unwrap();
    assert!(
        (x[0] - 0.55).abs() < 1e-7 && (x[1] - 0.45).abs() < 1e-7,
        "{x:?}"
    );
    assert!((v["objective"].as_f64().unwrap() - 0.2975).abs() < 1e-8);
    assert_eq!(v["y"].as_array().unwrap().len(), 1);
    assert_eq!(v["z"].as_array().unwrap().len(), 5);
    assert!(v["iterations"].as_u64().unwrap() > 0);
    assert!(v["solve_time_s"].as_f64().unwrap() > 0.0);
    assert_eq!(v["repeat"], 3);
}

#[test]
fn solve_text_report_names_the_status() {
    let dir = tempfile::tempdir().unwrap();
    let input = write(dir.path(), "small.json", SMALL);
    let out = trajgen()
        .args(["socp", "solve", "--verbose", "--input"])
        .arg(&input)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(0));
    let text = String::from_utf8(out.stdout).unwrap();
    for word in [
        "status      Solved",
        "objective",
        "iterations",
        "residuals",
        "solve time",
    ] {
        assert!(text.contains(word), "`{word}` missing in\n{text}");
    }
}

#[test]
fn malformed_file_exits_2_naming_file_and_field() {
    let dir = tempfile::tempdir().unwrap();
    let bad = SMALL.replace("\"rowval\": [0, 3, 1, 4]", "\"rowval\": [0, 3, 1, 40]");
    let input = write(dir.path(), "bad.json", &bad);
    let out = trajgen()
        .args(["socp", "solve", "--input"])
        .arg(&input)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8(out.stderr).unwrap();
    assert!(err.contains("bad.json"), "{err}");
    assert!(
        err.contains("field `G.rowval[3]`: row index 40 out of range 0..5"),
        "{err}"
    );

    let input = write(dir.path(), "syntax.json", "{\"n\": 2,\n \"m\": }");
    let out = trajgen()
        .args(["socp", "solve", "--json", "--input"])
        .arg(&input)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(out.stdout.is_empty());
    let err = String::from_utf8(out.stderr).unwrap();
    assert!(
        err.contains("syntax.json") && err.contains("line 2, column 7"),
        "{err}"
    );

    let out = trajgen()
        .args(["socp", "solve", "--input"])
        .arg(dir.path().join("missing.json"))
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
}

#[test]
fn infeasible_problem_exits_1() {
    // x0 + x1 = 1 with x0 <= -1 and x1 <= -1 (orthant rows x <= -1)
    let text = r#"{
      "n": 2, "m": 2, "p": 1, "l": 2,
      "c": [1.0, 1.0],
      "A": {"colptr": [0, 1, 2], "rowval": [0, 0], "nzval": [1.0, 1.0]},
      "b": [1.0],
      "G": {"colptr": [0, 1, 2], "rowval": [0, 1], "nzval": [1.0, 1.0]},
      "h": [-1.0, -1.0]
    }"#;
    let dir = tempfile::tempdir().unwrap();
    let input = write(dir.path(), "infeasible.json", text);
    let out = trajgen()
        .args(["socp", "solve", "--json", "--input"])
        .arg(&input)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["status"], "PrimalInfeasible");
}

#[test]
fn generate_writes_a_crate_identical_on_rerun() {
    let dir = tempfile::tempdir().unwrap();
    let input = write(dir.path(), "small.json", SMALL);
    let out_dir = dir.path().join("crate");
    let mut runs = Vec::new();
    for _ in 0..2 {
        trajgen()
            .args(["socp", "generate", "--name", "small_socp", "--input"])
            .arg(&input)
            .arg("--out")
            .arg(&out_dir)
            .assert()
            .success();
        let files: Vec<Vec<u8>> = ["Cargo.toml", "README.md", "src/lib.rs"]
            .iter()
            .map(|f| std::fs::read(out_dir.join(f)).unwrap())
            .collect();
        runs.push(files);
        std::fs::remove_dir_all(&out_dir).unwrap();
    }
    assert_eq!(runs[0], runs[1]);
    trajgen()
        .args(["socp", "generate", "--name", "small_socp", "--input"])
        .arg(&input)
        .arg("--out")
        .arg(&out_dir)
        .assert()
        .success();
    let lib = std::fs::read_to_string(out_dir.join("src/lib.rs")).unwrap();
    assert!(lib.starts_with(
        "//! @generated by `trajgen socp generate --input small.json --name small_socp --scalar f64`"
    ));
    let toml = std::fs::read_to_string(out_dir.join("Cargo.toml")).unwrap();
    // the dependency path points from the crate back to this workspace's solver-core
    let line = toml.lines().find(|l| l.starts_with("solver-core")).unwrap();
    let rel = line.split('"').nth(1).unwrap();
    assert!(out_dir.join(rel).join("src/lib.rs").exists(), "{rel}");
    assert!(
        std::fs::read_to_string(out_dir.join("README.md"))
            .unwrap()
            .contains("STORAGE_BYTES")
    );
}

#[test]
fn generate_rejects_a_bad_name_and_a_bad_file() {
    let dir = tempfile::tempdir().unwrap();
    let input = write(dir.path(), "small.json", SMALL);
    let out = trajgen()
        .args(["socp", "generate", "--name", "9lives", "--input"])
        .arg(&input)
        .arg("--out")
        .arg(dir.path().join("x"))
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("not a valid crate name"));
    let input = write(
        dir.path(),
        "neg.json",
        &SMALL.replace("\"n\": 2", "\"n\": -2"),
    );
    let out = trajgen()
        .args(["socp", "generate", "--input"])
        .arg(&input)
        .arg("--out")
        .arg(dir.path().join("y"))
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("field `n`"));
}

#[test]
fn committed_problem_file_solves() {
    let input = problems_dir().join("powered_descent_socp.json");
    let out = trajgen()
        .args(["socp", "solve", "--json", "--input"])
        .arg(&input)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(0));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["status"], "Solved");

    // the printed numbers are exactly those of the library's host solver
    // (host-tests checks the generated crate against the same solver)
    let text = std::fs::read_to_string(&input).unwrap();
    let mut host = HostSolver::new(SocpProblem::from_json_str(&text).unwrap()).unwrap();
    let info = host.solve();
    assert_eq!(v["iterations"].as_u64(), Some(info.iterations as u64));
    // read the numbers with the correctly rounded std parser (serde_json's
    // default float parser may differ in the last bit)
    let stdout = String::from_utf8(out.stdout).unwrap();
    let array = |key: &str| -> Vec<f64> {
        let start = stdout.find(&format!("\"{key}\":[")).unwrap() + key.len() + 4;
        let end = start + stdout[start..].find(']').unwrap();
        let body = &stdout[start..end];
        if body.is_empty() {
            return Vec::new();
        }
        body.split(',').map(|t| t.parse().unwrap()).collect()
    };
    let objective: f64 = {
        let start = stdout.find("\"objective\":").unwrap() + "\"objective\":".len();
        let len = stdout[start..].find([',', '}']).unwrap();
        stdout[start..start + len].parse().unwrap()
    };
    assert_eq!(objective.to_bits(), info.objective.to_bits());
    for (key, want) in [("x", host.x()), ("y", host.y()), ("z", host.z())] {
        let got = array(key);
        let same = got.len() == want.len()
            && got
                .iter()
                .zip(want)
                .all(|(a, b)| a.to_bits() == b.to_bits());
        assert!(same, "`{key}` printed by trajgen differs from HostSolver");
    }
}

#[test]
fn regenerate_finds_stale_crates_and_rewrites_them() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::create_dir_all(dir.path().join("problems")).unwrap();
    write(&dir.path().join("problems"), "small.json", SMALL);
    let crate_dir = dir.path().join("small_socp");
    trajgen()
        .args(["socp", "generate", "--name", "small_socp", "--input"])
        .arg(dir.path().join("problems/small.json"))
        .arg("--out")
        .arg(&crate_dir)
        .assert()
        .success();
    let check = || {
        trajgen()
            .args(["socp", "regenerate", "--check", "--dir"])
            .arg(dir.path())
            .output()
            .unwrap()
    };
    let out = check();
    assert_eq!(out.status.code(), Some(0));
    assert!(String::from_utf8_lossy(&out.stdout).contains("small_socp: up to date"));

    let lib = crate_dir.join("src/lib.rs");
    let original = std::fs::read_to_string(&lib).unwrap();
    std::fs::write(
        &lib,
        original.replace("pub const N: usize = 2;", "pub const N: usize = 3;"),
    )
    .unwrap();
    let out = check();
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stdout).contains("small_socp: differs"));

    trajgen()
        .args(["socp", "regenerate", "--dir"])
        .arg(dir.path())
        .assert()
        .success();
    assert_eq!(std::fs::read_to_string(&lib).unwrap(), original);
    assert_eq!(check().status.code(), Some(0));
}
