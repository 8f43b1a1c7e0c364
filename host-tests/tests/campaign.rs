//! Monte Carlo campaigns through `trajgen campaign`: a 50-sample campaign
//! on a compiled crate, replay of a sample by its seed, the host runtime on
//! the same samples, and bad perturbation specifications.

use assert_cmd::Command;
use std::path::Path;

fn campaign(args: &[&str]) -> (Option<i32>, String, String) {
    let out = Command::cargo_bin("trajgen")
        .unwrap()
        .arg("campaign")
        .args(args)
        .output()
        .unwrap();
    (
        out.status.code(),
        String::from_utf8(out.stdout).unwrap(),
        String::from_utf8(out.stderr).unwrap(),
    )
}

/// Upper bound of the final time in `dubins_car.traj`.
const TIME_UPPER: f64 = 20.0;

#[test]
fn fifty_samples_of_the_dubins_car_converge_and_replay() {
    let (code, stdout, stderr) = campaign(&[
        "dubins_car",
        "--samples",
        "50",
        "--perturb",
        "initial=0.1",
        "--seed",
        "7",
        "--quiet",
        "--json",
    ]);
    assert_eq!(code, Some(0), "{stderr}{stdout}");
    let v: serde_json::Value = serde_json::from_str(&stdout).unwrap();
    assert_eq!(v["samples"], 50);
    assert_eq!(v["converged"], 50);
    assert_eq!(v["convergence_rate"], 1.0);
    let it = &v["iterations"];
    let (p50, p90, max) = (
        it["p50"].as_f64().unwrap(),
        it["p90"].as_f64().unwrap(),
        it["max"].as_f64().unwrap(),
    );
    assert!(1.0 <= p50 && p50 <= p90 && p90 <= max, "{it}");
    // final times of the converged samples: ordered percentiles within
    // the file's time bounds
    let ft = &v["final_time"];
    let q = |k: &str| ft[k].as_f64().unwrap();
    assert!(
        0.0 < q("p50") && q("p50") <= q("p90") && q("p90") <= q("max"),
        "{ft}"
    );
    assert!(q("max") <= TIME_UPPER, "{ft}");
    assert!(v["failures"].as_array().unwrap().is_empty());
    // the worst sample replays alone from its seed, to the same iteration count
    let worst = &v["worst_iterations"];
    let seed = worst["seed"].as_u64().unwrap().to_string();
    let (code, out, err) = campaign(&["dubins_car", "--perturb", "initial=0.1", "--replay", &seed]);
    assert_eq!(code, Some(0), "{err}");
    let expect = format!(
        "sample seed {seed}: Converged after {} iterations",
        worst["iterations"]
    );
    assert!(out.contains(&expect), "expected `{expect}` in\n{out}");
    assert!(out.contains("\n   1 "), "no iteration table:\n{out}");
}

#[test]
fn the_host_runtime_solves_the_same_samples_alike() {
    let file = Path::new(env!("CARGO_MANIFEST_DIR")).join("../generated/problems/dubins_car.traj");
    let file = file.to_str().unwrap();
    let args = [
        "--samples",
        "6",
        "--perturb",
        "initial=0.2",
        "--seed",
        "3",
        "--quiet",
        "--json",
    ];
    let run = |first: &[&str]| {
        let mut all: Vec<&str> = first.to_vec();
        all.extend(args);
        let (code, out, err) = campaign(&all);
        assert_eq!(code, Some(0), "{err}");
        serde_json::from_str::<serde_json::Value>(&out).unwrap()
    };
    let compiled = run(&["dubins_car"]);
    let host = run(&[file, "--host"]);
    assert_eq!(compiled["converged"], 6);
    assert_eq!(host["iterations"], compiled["iterations"]);
    for q in ["p50", "p90", "max"] {
        let (a, b) = (
            host["final_time"][q].as_f64().unwrap(),
            compiled["final_time"][q].as_f64().unwrap(),
        );
        assert!((a - b).abs() < 1e-7 * b.abs(), "{q}: {a} vs {b}");
    }
}

#[test]
fn bad_perturbations_and_problems_exit_2() {
    for (spec, needle) in [
        ("initial.nope=1", "no state `nope`"),
        ("initial.p=wide", "not a number"),
        ("sideways=1", "unknown target"),
        ("initial.p", "TARGET=WIDTH"),
        ("initial.p=-1", "nonnegative"),
    ] {
        let (code, _, err) = campaign(&["brachistochrone", "--samples", "2", "--perturb", spec]);
        assert_eq!(code, Some(2), "{spec}");
        assert!(err.contains(needle), "{spec}: {err}");
    }
    let (code, _, err) = campaign(&["no_such_problem", "--samples", "2"]);
    assert_eq!(code, Some(2));
    assert!(err.contains("registered problem"), "{err}");
}

#[test]
fn a_campaign_below_its_rate_exits_1_and_lists_replayable_failures() {
    // two iterations cannot converge: every sample fails
    let dir = tempfile::tempdir().unwrap();
    let text = std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../generated/problems/brachistochrone.traj"),
    )
    .unwrap()
    .replacen("settings {", "settings {\n    max_iterations: 2,", 1);
    let file = dir.path().join("short.traj");
    std::fs::write(&file, text).unwrap();
    let (code, out, err) = campaign(&[file.to_str().unwrap(), "--samples", "3", "--quiet"]);
    assert_eq!(code, Some(1), "{err}");
    assert!(out.contains("converged          0 (0.00%)"), "{out}");
    assert!(out.contains("failures           3"), "{out}");
    let hint = format!(
        "IterationLimit after 2 iterations: trajgen campaign {} --perturb initial=0.1 --replay ",
        file.display()
    );
    assert_eq!(out.matches(&hint).count(), 3, "{out}");
}
