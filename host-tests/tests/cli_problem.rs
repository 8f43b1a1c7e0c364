//! `trajgen new | check | generate | solve` as a process: output, files and
//! exit codes (0 success, 1 solve failure, 2 bad input).

use assert_cmd::Command;
use std::path::{Path, PathBuf};

fn trajgen() -> Command {
    Command::cargo_bin("trajgen").unwrap()
}

fn problems() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../generated/problems")
}

/// A file whose dynamics use an undeclared name on line 5, column 25.
const BAD: &str = "problem bad;\nstate x { initial: 0 }\ncontrol u;\ntime { final: 1 }\ndynamics { d/dt x = u * y; }\n";

#[test]
fn new_writes_a_problem_that_checks_and_never_overwrites() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("hop.traj");
    let out = trajgen()
        .args(["new", "hop", "--out"])
        .arg(&file)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(0));
    assert!(String::from_utf8_lossy(&out.stdout).contains("trajgen check"));
    let text = std::fs::read_to_string(&file).unwrap();
    assert!(text.starts_with("problem hop;"), "{text}");
    // the same text on standard output
    let printed = trajgen().args(["new", "hop", "--stdout"]).output().unwrap();
    assert_eq!(String::from_utf8(printed.stdout).unwrap(), text);
    // an existing file is left alone
    std::fs::write(&file, "keep").unwrap();
    let again = trajgen()
        .args(["new", "hop", "--out"])
        .arg(&file)
        .output()
        .unwrap();
    assert_eq!(again.status.code(), Some(2));
    assert_eq!(std::fs::read_to_string(&file).unwrap(), "keep");
    // the template solves: minimum time from rest to (1, 1) with |a| <= 1
    // per axis and a free final velocity takes sqrt(2) s
    let solved = trajgen()
        .args(["solve", "--quiet", "--json"])
        .arg(file_copy(&text, dir.path()))
        .output()
        .unwrap();
    assert_eq!(
        solved.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&solved.stdout)
    );
    let v: serde_json::Value = serde_json::from_slice(&solved.stdout).unwrap();
    let tf = v["final_time"].as_f64().unwrap();
    assert!((tf - 2f64.sqrt()).abs() < 0.01 * 2f64.sqrt(), "{tf}");
    // the default file name is NAME.traj in the working directory
    trajgen()
        .current_dir(dir.path())
        .args(["new", "skip"])
        .assert()
        .success();
    assert!(dir.path().join("skip.traj").is_file());
}

/// Writes `text` as `template.traj` in `dir`.
fn file_copy(text: &str, dir: &Path) -> PathBuf {
    let path = dir.join("template.traj");
    std::fs::write(&path, text).unwrap();
    path
}

#[test]
fn new_rejects_a_name_that_is_not_an_identifier() {
    for bad in ["9lives", "two words", "fn", ""] {
        let out = trajgen().args(["new", bad, "--stdout"]).output().unwrap();
        assert_eq!(out.status.code(), Some(2), "{bad:?}");
        assert!(!String::from_utf8_lossy(&out.stderr).is_empty());
    }
}

#[test]
fn check_reports_sizes_classes_layout_and_writes_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("race.traj");
    std::fs::copy(problems().join("quadrotor_racing.traj"), &file).unwrap();
    let out = trajgen().arg("check").arg(&file).output().unwrap();
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(
        text.starts_with("problem quadrotor_racing: 14 states, 6 controls, 22 nodes"),
        "{text}"
    );
    for want in [
        "state   r                0..3",
        "control f                0..3",
        "constraint gate",
        "Convex",
        "subproblem:",
        "KKT: dimension",
        "generated solver storage:",
    ] {
        assert!(text.contains(want), "missing `{want}` in\n{text}");
    }
    let entries: Vec<_> = std::fs::read_dir(dir.path()).unwrap().collect();
    assert_eq!(entries.len(), 1, "check wrote a file");
}

#[test]
fn malformed_files_exit_2_with_located_errors() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("bad.traj");
    std::fs::write(&file, BAD).unwrap();
    for sub in ["check", "solve"] {
        let out = trajgen().arg(sub).arg(&file).output().unwrap();
        assert_eq!(out.status.code(), Some(2), "{sub}");
        let err = String::from_utf8_lossy(&out.stderr);
        let expected = format!("{}:5:25: error: unknown name `y`\n", file.display());
        assert!(err.starts_with(&expected), "{sub}: {err}");
        assert!(err.contains("5 | dynamics { d/dt x = u * y; }"), "{err}");
    }
    let out = trajgen()
        .arg("generate")
        .arg(&file)
        .arg("--out")
        .arg(dir.path().join("crate"))
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(!dir.path().join("crate/src/model.rs").exists());
    let missing = trajgen()
        .arg("check")
        .arg(dir.path().join("absent.traj"))
        .output()
        .unwrap();
    assert_eq!(missing.status.code(), Some(2));
    let usage = trajgen().arg("solve").output().unwrap();
    assert_eq!(usage.status.code(), Some(2));
}

#[test]
fn generate_writes_a_standalone_crate_with_its_readme() {
    let dir = tempfile::tempdir().unwrap();
    let out_dir = dir.path().join("brach");
    let out = trajgen()
        .arg("generate")
        .arg(problems().join("brachistochrone.traj"))
        .arg("--out")
        .arg(&out_dir)
        .output()
        .unwrap();
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    // the model and solver are those of the committed crate
    let committed = Path::new(env!("CARGO_MANIFEST_DIR")).join("../generated/brachistochrone");
    for rel in ["src/lib.rs", "src/model.rs", "src/solver.rs"] {
        assert_eq!(
            std::fs::read_to_string(out_dir.join(rel)).unwrap(),
            std::fs::read_to_string(committed.join(rel)).unwrap(),
            "{rel}"
        );
    }
    // outside generated/ the manifest points back at this solver-core and
    // is a workspace of its own
    let toml = std::fs::read_to_string(out_dir.join("Cargo.toml")).unwrap();
    let line = toml.lines().find(|l| l.starts_with("solver-core")).unwrap();
    let rel = line.split('"').nth(1).unwrap();
    assert!(out_dir.join(rel).join("src/lib.rs").is_file(), "{rel}");
    assert!(toml.contains("\n[workspace]\n"), "{toml}");
    let readme = std::fs::read_to_string(out_dir.join("README.md")).unwrap();
    for want in [
        "# brachistochrone",
        "use brachistochrone::solver::Solver;",
        "| states / controls / nodes | 3 / 1 / 20 |",
        "| subproblem variables / equalities / cone rows | 213 / 62 / 303 |",
        "## Memory",
    ] {
        assert!(readme.contains(want), "missing `{want}` in\n{readme}");
    }
    // the README's storage is the generated crate's own size_of
    let bytes = format!("| {} |", brachistochrone::solver::SOLVER_BYTES);
    assert!(readme.contains(&bytes), "expected {bytes} in\n{readme}");
}

#[test]
fn solve_runs_the_host_runtime_and_agrees_with_the_generated_crate() {
    let dir = tempfile::tempdir().unwrap();
    let out = trajgen()
        .arg("solve")
        .arg(problems().join("brachistochrone.traj"))
        .arg("--json")
        .arg("--out")
        .arg(dir.path())
        .output()
        .unwrap();
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let stdout = String::from_utf8(out.stdout).unwrap();
    assert!(
        stdout.starts_with("brachistochrone (host runtime)"),
        "{stdout}"
    );
    assert!(stdout.contains("\n   1 "), "no iteration table:\n{stdout}");
    let json: serde_json::Value = serde_json::from_str(stdout.lines().last().unwrap()).unwrap();
    assert_eq!(json["status"], "Converged");
    // the compiled crate: the same loop over the same subproblem, the
    // model emitted as code instead of interpreted
    let (iterations, final_time) = host_tests::scvx_check::big_stack(|| {
        let mut s = Box::new(brachistochrone::solver::Solver::new());
        let r = s.solve(&mut solver_core::scvx::NoObserver);
        (r.iterations, r.final_time)
    });
    assert_eq!(json["iterations"].as_u64(), Some(iterations as u64));
    let tf = json["final_time"].as_f64().unwrap();
    assert!((tf - final_time).abs() < 1e-9, "{tf} vs {final_time}");
    // the cycloid's 1.801295 s within the problem file's accuracy
    assert!((tf - 1.801295).abs() < 1e-2, "{tf}");
    // between the nodes the path leaves the box by a few millimetres at most
    assert!(json["max_continuous_violation"].as_f64().unwrap() < 1e-2);
    for f in [
        "path.svg",
        "timeseries.svg",
        "violation.svg",
        "convergence.svg",
    ] {
        assert!(dir.path().join(f).is_file(), "{f}");
    }
}

#[test]
fn solve_exits_1_when_the_loop_does_not_converge() {
    let dir = tempfile::tempdir().unwrap();
    let text = std::fs::read_to_string(problems().join("brachistochrone.traj")).unwrap();
    let text = text.replacen("settings {", "settings {\n    max_iterations: 2,", 1);
    let file = dir.path().join("short.traj");
    std::fs::write(&file, text).unwrap();
    let out = trajgen()
        .arg("solve")
        .arg(&file)
        .args(["--quiet", "--json"])
        .output()
        .unwrap();
    assert_eq!(
        out.status.code(),
        Some(1),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let json: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(json["status"], "IterationLimit");
    assert_eq!(json["iterations"], 2);
}

#[test]
fn committed_crate_readmes_match_a_fresh_generation() {
    // a README written by `trajgen generate` into generated/NAME must not go
    // stale when the problem changes
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    for name in host_tests::registry::PROBLEM_NAMES {
        let readme = root.join("generated").join(name).join("README.md");
        let Ok(committed) = std::fs::read_to_string(&readme) else {
            continue;
        };
        let file = host_tests::registry::source_path(name);
        let problem = host_tests::tool::host::HostProblem::from_file(&file).unwrap();
        let single = problem.model.settings.single_precision;
        let fresh =
            host_tests::tool::readme::crate_readme(&problem, &format!("{name}.traj"), single);
        assert!(
            committed == fresh,
            "{} is stale: run `cargo run -p host-tests --bin trajgen -- generate {} --out generated/{name}`",
            readme.display(),
            file.display()
        );
    }
}

#[test]
fn help_lists_every_subcommand_and_bad_arguments_exit_2() {
    let out = trajgen().arg("--help").output().unwrap();
    assert_eq!(out.status.code(), Some(0));
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(
        text.starts_with("Embedded trajectory optimization"),
        "{text}"
    );
    for sub in [
        "new", "check", "generate", "solve", "verify", "campaign", "socp",
    ] {
        assert!(
            text.lines().any(|l| l.trim_start().starts_with(sub)),
            "`{sub}` missing from\n{text}"
        );
    }
    let bad = trajgen()
        .args(["solve", "--no-such-flag"])
        .output()
        .unwrap();
    assert_eq!(bad.status.code(), Some(2));
    let none = trajgen().output().unwrap();
    assert_eq!(none.status.code(), Some(2));
}
