//! File front door: every error case gives `file:line:col: error: message`
//! at the exact location, with the offending line and a caret; all errors
//! of a file are reported in one pass.

use codegen::problem::parse_str;

const BASE: &str = "problem demo;
settings { nodes: 5 }
state p: [2] { bounds: -1 ..= 1, initial: [0, 0], final: [1, 1] }
state v: [2] { initial: 0 }
control a: [2] { bounds: -1 ..= 1 }
param c: [[2]; 3] = [[0, 0], [1, 0], [0, 1]];
time { final: minimize, bounds: 0 ..= 10, guess: 5 }
";

/// Errors of `BASE` followed by `tail`, as (line, col, message) triples.
fn errors(tail: &str) -> Vec<(usize, usize, String)> {
    let text = format!("{BASE}{tail}");
    match parse_str(&text, "demo.traj") {
        Ok(_) => Vec::new(),
        Err(e) => e
            .diagnostics
            .0
            .iter()
            .map(|d| {
                let (l, c) = d.line_col();
                (l, c, d.message.clone())
            })
            .collect(),
    }
}

fn one(tail: &str) -> (usize, usize, String) {
    let e = errors(tail);
    assert_eq!(e.len(), 1, "expected exactly one error, got {e:?}");
    e.into_iter().next().unwrap_or_default()
}

#[test]
fn a_valid_file_has_no_error() {
    assert!(errors("dynamics { d/dt p = v; d/dt v = a; }\n").is_empty());
}

#[test]
fn unknown_name_is_located() {
    let (l, c, m) = one("dynamics { d/dt p = v; d/dt v = a + wind; }\n");
    assert_eq!((l, c), (8, 37));
    assert_eq!(m, "unknown name `wind`");
}

#[test]
fn shape_mismatch_is_located() {
    let (l, c, m) = one("dynamics {\n    d/dt p = v;\n    d/dt v = a + [1, 2, 3];\n}\n");
    assert_eq!((l, c), (10, 14));
    assert_eq!(m, "shape mismatch in `+`: vector [2] and vector [3]");
}

#[test]
fn state_without_dynamics_is_located_at_its_declaration() {
    let (l, c, m) = one("dynamics { d/dt p = v; }\n");
    assert_eq!((l, c), (4, 7));
    assert_eq!(
        m,
        "state `v` has no dynamics; add `d/dt v = ...;` to `dynamics`"
    );
}

#[test]
fn dynamics_for_an_unknown_state_is_located() {
    let (l, c, m) = one("dynamics { d/dt p = v; d/dt v = a; d/dt z = 1; }\n");
    assert_eq!((l, c), (8, 41));
    assert_eq!(m, "dynamics for unknown state `z`");
}

#[test]
fn nonconvex_constraint_tagged_convex_is_an_error_at_the_tag() {
    let (l, c, m) = one(
        "dynamics { d/dt p = v; d/dt v = a; }\nconstraint away[i in c] at all: norm2(p - c[i]) >= 0.5, convex;\n",
    );
    assert_eq!((l, c), (9, 57));
    assert_eq!(
        m,
        "constraint `away` is tagged `convex` but a norm bounded from below is not convex"
    );
}

#[test]
fn convex_cone_of_affine_map_passes_the_tag() {
    assert!(
        errors("dynamics { d/dt p = v; d/dt v = a; }\nconstraint near[i in c] at [1, 3]: norm2(p - c[i]) <= 2, convex;\n")
            .is_empty()
    );
}

#[test]
fn syntax_error_is_located() {
    let (l, c, m) = one("dynamics { d/dt p = v; d/dt v = a * ; }\n");
    assert_eq!((l, c), (8, 37));
    assert_eq!(m, "expected an expression");
}

#[test]
fn all_semantic_errors_are_gathered_in_one_pass() {
    let e = errors(
        "dynamics {\n    d/dt p = v * q;\n    d/dt v = a + [1, 2, 3];\n}\nconstraint late at [7]: p[0] <= 1;\n",
    );
    let locs: Vec<(usize, usize)> = e.iter().map(|(l, c, _)| (*l, *c)).collect();
    assert_eq!(locs, vec![(9, 18), (10, 14), (12, 21)], "{e:?}");
    assert_eq!(e[0].2, "unknown name `q`");
    assert_eq!(e[2].2, "node 7 is out of range (nodes 0..=4)");
}

#[test]
fn rendered_message_shows_the_line_and_a_caret() {
    let text = format!("{BASE}dynamics {{ d/dt p = v; d/dt v = a + wind; }}\n");
    let err = parse_str(&text, "demo.traj")
        .err()
        .map(|e| e.rendered)
        .unwrap_or_default();
    let expected = "demo.traj:8:37: error: unknown name `wind`\n  |\n8 | dynamics { d/dt p = v; d/dt v = a + wind; }\n  |                                     ^^^^\n";
    assert_eq!(err, expected);
}

#[test]
fn the_quadrotor_problem_checks() {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../generated/problems/quadrotor_racing.traj"
    );
    let spec =
        codegen::problem::parse_file(std::path::Path::new(path)).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(spec.nx(), 13);
    assert_eq!(spec.nu(), 6);
    assert_eq!(spec.settings.nodes, 22);
    assert_eq!(spec.params[0].array, Some(10));
}

#[test]
fn solver_switches_are_flags() {
    let dynamics = "dynamics { d/dt p = v; d/dt v = a; }\n";
    type Get = fn(&codegen::problem::spec::Settings) -> bool;
    let switches: [(&str, Get); 2] = [
        ("equilibration", |s| s.equilibration),
        ("refinement", |s| s.refinement),
    ];
    for (key, get) in switches {
        let ok = BASE.replace(
            "settings { nodes: 5 }",
            &format!("settings {{ nodes: 5, {key}: false }}"),
        );
        let spec = parse_str(&format!("{ok}{dynamics}"), "demo.traj").expect("valid file");
        assert!(!get(&spec.settings), "{key}: false");
        let spec = parse_str(&format!("{BASE}{dynamics}"), "demo.traj").expect("valid file");
        assert!(get(&spec.settings), "{key} is on by default");
        let bad = BASE.replace(
            "settings { nodes: 5 }",
            &format!("settings {{ nodes: 5, {key}: 0 }}"),
        );
        let err = parse_str(&format!("{bad}{dynamics}"), "demo.traj").expect_err("not a flag");
        let d = &err.diagnostics.0[0];
        assert_eq!(d.line_col(), (2, 24 + key.len()), "{key}");
        assert_eq!(d.message, "expected `true` or `false`");
    }
}

#[test]
fn refinement_tolerance_is_a_positive_number() {
    let dynamics = "dynamics { d/dt p = v; d/dt v = a; }\n";
    let ok = BASE.replace(
        "settings { nodes: 5 }",
        "settings { nodes: 5, refinement_tolerance: 1e-9 }",
    );
    let spec = parse_str(&format!("{ok}{dynamics}"), "demo.traj").expect("valid file");
    assert_eq!(spec.settings.refinement_tolerance, Some(1e-9));
    let spec = parse_str(&format!("{BASE}{dynamics}"), "demo.traj").expect("valid file");
    assert_eq!(
        spec.settings.refinement_tolerance, None,
        "the conic default"
    );
    let bad = BASE.replace(
        "settings { nodes: 5 }",
        "settings { nodes: 5, refinement_tolerance: -1e-9 }",
    );
    let err = parse_str(&format!("{bad}{dynamics}"), "demo.traj").expect_err("negative");
    let d = &err.diagnostics.0[0];
    assert_eq!(d.line_col().0, 2);
    assert_eq!(
        d.message,
        "`refinement_tolerance` must be a positive number"
    );
}

#[test]
fn subproblem_tolerance_is_a_positive_number() {
    let dynamics = "dynamics { d/dt p = v; d/dt v = a; }\n";
    let ok = BASE.replace(
        "settings { nodes: 5 }",
        "settings { nodes: 5, subproblem_tolerance: 1e-10 }",
    );
    let spec = parse_str(&format!("{ok}{dynamics}"), "demo.traj").expect("valid file");
    assert_eq!(spec.settings.subproblem_tolerance, Some(1e-10));
    let spec = parse_str(&format!("{BASE}{dynamics}"), "demo.traj").expect("valid file");
    assert_eq!(
        spec.settings.subproblem_tolerance, None,
        "the conic default"
    );
    let bad = BASE.replace(
        "settings { nodes: 5 }",
        "settings { nodes: 5, subproblem_tolerance: 0 }",
    );
    let err = parse_str(&format!("{bad}{dynamics}"), "demo.traj").expect_err("zero");
    let d = &err.diagnostics.0[0];
    assert_eq!(d.line_col().0, 2);
    assert_eq!(
        d.message,
        "`subproblem_tolerance` must be a positive number"
    );
}

#[test]
fn endgame_settings_parse_and_default_to_no_endgame() {
    let dynamics = "dynamics { d/dt p = v; d/dt v = a; }\n";
    let spec = parse_str(&format!("{BASE}{dynamics}"), "demo.traj").expect("valid file");
    assert_eq!(spec.settings.endgame_step, 0.0, "no end-game by default");
    assert_eq!(spec.settings.endgame_tolerance, None);
    assert!(!spec.settings.endgame_refine);
    let ok = BASE.replace(
        "settings { nodes: 5 }",
        "settings { nodes: 5, endgame_step: 0.01, endgame_tolerance: 1e-10, endgame_refine: true }",
    );
    let spec = parse_str(&format!("{ok}{dynamics}"), "demo.traj").expect("valid file");
    assert_eq!(spec.settings.endgame_step, 0.01);
    assert_eq!(spec.settings.endgame_tolerance, Some(1e-10));
    assert!(spec.settings.endgame_refine);
    for (setting, message) in [
        (
            "endgame_step: -1",
            "`endgame_step` must be a positive number",
        ),
        (
            "endgame_tolerance: 0",
            "`endgame_tolerance` must be a positive number",
        ),
        ("endgame_refine: 2", "expected `true` or `false`"),
    ] {
        let bad = BASE.replace(
            "settings { nodes: 5 }",
            &format!("settings {{ nodes: 5, {setting} }}"),
        );
        let err = parse_str(&format!("{bad}{dynamics}"), "demo.traj").expect_err(setting);
        let d = &err.diagnostics.0[0];
        assert_eq!(d.line_col().0, 2, "{setting}");
        assert_eq!(d.message, message, "{setting}");
    }
}
