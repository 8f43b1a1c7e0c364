//! The deterministic part of the budgets check (instruction count and
//! solver bytes) for one small problem, through the `budgets` binary as CI
//! would run it. Needs `valgrind` (installed by `.ci/run`).
//!
//! The limits in `budgets.toml` are set for the release profile with 25 %
//! headroom; this test runs the test-profile build of the same binary
//! (opt-level 2), whose count for the brachistochrone is within that
//! headroom (measured: 190.3 M instructions in release, 218.1 M in the test
//! profile, limit 238 M).

use std::process::Command;

#[test]
fn deterministic_budgets_of_the_brachistochrone() {
    let out = Command::new(env!("CARGO_BIN_EXE_budgets"))
        .args(["--deterministic", "--problem", "brachistochrone"])
        .output()
        .expect("run the budgets binary");
    let text = String::from_utf8_lossy(&out.stdout);
    println!("{text}{}", String::from_utf8_lossy(&out.stderr));
    assert!(out.status.success(), "a budget is exceeded:\n{text}");
    let rows: Vec<&str> = text
        .lines()
        .filter(|l| l.starts_with("brachistochrone "))
        .collect();
    for measure in ["instructions", "solver_bytes"] {
        let row = rows
            .iter()
            .find(|l| l.split_whitespace().nth(1) == Some(measure))
            .unwrap_or_else(|| panic!("no {measure} row in\n{text}"));
        assert!(row.ends_with("pass"), "{row}");
        let value: u64 = row
            .split_whitespace()
            .nth(2)
            .and_then(|v| v.parse().ok())
            .unwrap_or_else(|| panic!("no value in {row}"));
        assert!(value > 0, "{row}");
    }
    assert!(
        text.contains("2 limits checked, 0 exceeded"),
        "unexpected summary:\n{text}"
    );
}

#[test]
fn unknown_problem_is_a_usage_error() {
    let out = Command::new(env!("CARGO_BIN_EXE_budgets"))
        .args(["--deterministic", "--problem", "no_such_problem"])
        .output()
        .expect("run the budgets binary");
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("unknown problem"));
}
