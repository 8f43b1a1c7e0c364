//! The main job (`cargo run --release`, the `demo` binary) in quiet mode:
//! its JSON summary and the pictures it writes.

use assert_cmd::Command;
use std::path::Path;

/// Counts what the SVG file holds: line series (polylines of stroke width
/// 2) and circles; fails unless the file parses as an SVG document.
fn series(file: &Path) -> (usize, usize) {
    let text = std::fs::read_to_string(file).unwrap();
    let doc = roxmltree::Document::parse(&text)
        .unwrap_or_else(|e| panic!("{} is not XML: {e}", file.display()));
    let root = doc.root_element();
    assert_eq!(root.tag_name().name(), "svg", "{}", file.display());
    assert_eq!(
        root.tag_name().namespace(),
        Some("http://www.w3.org/2000/svg")
    );
    let lines = doc
        .descendants()
        .filter(|n| n.has_tag_name("polyline") && n.attribute("stroke-width") == Some("2"))
        .count();
    let circles = doc
        .descendants()
        .filter(|n| n.has_tag_name("circle"))
        .count();
    (lines, circles)
}

fn main_job(problem: &str, out: &Path, extra: &[&str]) -> serde_json::Value {
    let run = Command::cargo_bin("demo")
        .unwrap()
        .args([
            "--problem",
            problem,
            "--quiet",
            "--json",
            "--repeat",
            "1",
            "--out",
        ])
        .arg(out)
        .args(extra)
        .output()
        .unwrap();
    assert_eq!(
        run.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let stdout = String::from_utf8(run.stdout).unwrap();
    // quiet: the JSON line is all there is
    assert_eq!(stdout.lines().count(), 1, "{stdout}");
    serde_json::from_str(&stdout).unwrap()
}

#[test]
fn the_race_converges_in_the_expected_time_and_draws_its_gates() {
    let dir = tempfile::tempdir().unwrap();
    // the reference needs seconds for the race in the test profile; its
    // comparison is checked on the brachistochrone below
    let v = main_job("quadrotor_racing", dir.path(), &["--no-reference"]);
    assert!(v["reference"].is_null());
    assert_eq!(v["problem"], "quadrotor_racing");
    assert_eq!(v["converged"], true);
    assert_eq!(v["status"], "Converged");
    // the published minimum time is 23.5961 s; within 1% of it
    let tf = v["final_time"].as_f64().unwrap();
    assert!((23.36..=23.84).contains(&tf), "final time {tf}");
    assert!(v["iterations"].as_u64().unwrap() >= 2);
    assert!(v["max_continuous_violation"].as_f64().unwrap() < 1e-2);
    assert!(v["solve_time_s"].as_f64().unwrap() > 0.0);
    assert!(v["discretize_time_s"].as_f64().unwrap() > 0.0);
    assert!(v["subproblem_time_s"].as_f64().unwrap() > 0.0);
    let pictures: Vec<String> = serde_json::from_value(v["pictures"].clone()).unwrap();
    assert_eq!(pictures.len(), 4);
    // three projections, each: the propagated path; 22 nodes, 10 gates and
    // one legend sample for each
    assert_eq!(
        series(&dir.path().join("path.svg")),
        (3, 3 * (22 + 1 + 10 + 1))
    );
    // speed; thrust f: 3 components and the bounds {0, f_max}; torque tau:
    // 3 components and the bounds {-18.665, -0.55562, 0.55562, 18.665}
    assert_eq!(
        series(&dir.path().join("timeseries.svg")).0,
        1 + (3 + 2) + (3 + 4)
    );
    // the violation and the zero line
    assert_eq!(series(&dir.path().join("violation.svg")), (2, 0));
    // step, virtual control, virtual buffer, defect and the objective, each
    // with one point per iteration
    let its = v["iterations"].as_u64().unwrap() as usize;
    assert_eq!(series(&dir.path().join("convergence.svg")), (5, 5 * its));
}

#[test]
fn the_brachistochrone_agrees_with_the_reference_and_draws_a_planar_path() {
    let dir = tempfile::tempdir().unwrap();
    let v = main_job("brachistochrone", dir.path(), &[]);
    assert_eq!(v["converged"], true);
    // every iteration recomputed by the reference, then its own solve
    let r = &v["reference"];
    assert_eq!(r["passed"], true, "{r}");
    assert_eq!(r["lockstep_iterations"], v["iterations"], "{r}");
    assert_eq!(r["reference_status"], "Converged");
    assert!(r["objective_rel"].as_f64().unwrap() < 1e-6, "{r}");
    let tf = v["final_time"].as_f64().unwrap();
    // the cycloid takes 1.801295 s
    assert!((1.80..=1.82).contains(&tf), "final time {tf}");
    // one projection; 20 nodes and a legend sample; no markers
    assert_eq!(series(&dir.path().join("path.svg")), (1, 21));
    // speed v; control theta and its bounds {0, 1.7540558982543013}
    assert_eq!(series(&dir.path().join("timeseries.svg")), (1 + 1 + 2, 0));
}

#[test]
fn an_unknown_problem_is_a_usage_error() {
    let run = Command::cargo_bin("demo")
        .unwrap()
        .args(["--problem", "no_such_problem", "--quiet"])
        .output()
        .unwrap();
    assert_eq!(run.status.code(), Some(2));
    let err = String::from_utf8_lossy(&run.stderr);
    assert!(err.contains("quadrotor_racing"), "{err}");
}
