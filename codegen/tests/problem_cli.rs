//! `trajgen new | check | generate` from the command line.

use std::process::Command;

fn trajgen() -> Command {
    Command::new(env!("CARGO_BIN_EXE_trajgen"))
}

fn temp(name: &str) -> std::path::PathBuf {
    std::env::temp_dir().join(format!("trajgen-cli-{}-{name}", std::process::id()))
}

#[test]
fn new_prints_a_problem_that_checks_and_generates() {
    let out = trajgen()
        .args(["new", "hop"])
        .output()
        .expect("run trajgen");
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).expect("utf-8");
    let file = temp("hop.traj");
    std::fs::write(&file, &text).expect("write");
    let check = trajgen()
        .arg("check")
        .arg(&file)
        .output()
        .expect("run trajgen");
    assert!(
        check.status.success(),
        "{}",
        String::from_utf8_lossy(&check.stderr)
    );
    let summary = String::from_utf8_lossy(&check.stdout);
    assert!(
        summary.starts_with("problem hop: 4 states, 2 controls, 20 nodes"),
        "{summary}"
    );
    let dir = temp("hop");
    let gen_out = trajgen()
        .arg("generate")
        .arg(&file)
        .arg("--out")
        .arg(&dir)
        .output()
        .expect("run");
    assert!(
        gen_out.status.success(),
        "{}",
        String::from_utf8_lossy(&gen_out.stderr)
    );
    let model = std::fs::read_to_string(dir.join("src/model.rs")).expect("model.rs");
    assert!(model.contains("pub fn dynamics_jacobians("));
    let _ = std::fs::remove_dir_all(&dir);
    let _ = std::fs::remove_file(&file);
}

#[test]
fn check_reports_located_errors_with_exit_code_2() {
    let file = temp("bad.traj");
    std::fs::write(
        &file,
        "problem bad;\nstate x { initial: 0 }\ncontrol u;\ntime { final: 1 }\ndynamics { d/dt x = u * y; }\n",
    )
    .expect("write");
    let out = trajgen()
        .arg("check")
        .arg(&file)
        .output()
        .expect("run trajgen");
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    let expected = format!("{}:5:25: error: unknown name `y`\n", file.display());
    assert!(err.starts_with(&expected), "{err}");
    assert!(err.contains("5 | dynamics { d/dt x = u * y; }"), "{err}");
    let _ = std::fs::remove_file(&file);
}

#[test]
fn new_rejects_a_name_that_is_not_an_identifier() {
    let out = trajgen()
        .args(["new", "9lives"])
        .output()
        .expect("run trajgen");
    assert_eq!(out.status.code(), Some(2));
}
