//! Every generated SCvx crate, in one list.
//!
//! Host code that must run over all generated problems (the demo, the
//! lockstep comparison with the reference solver, the budgets) goes through
//! [`for_each_problem!`](crate::for_each_problem) or [`PROBLEM_NAMES`], so a
//! new crate is added here once. The test `registry_lists_every_crate` fails
//! when a crate generated from a `.traj` file under `generated/problems/` is
//! missing from this list or from the dependencies of `host-tests`.
//!
//! To register a crate `NAME` generated from `generated/problems/NAME.traj`:
//! add `NAME = { path = "../generated/NAME" }` to `[dependencies]` in
//! `host-tests/Cargo.toml`, one line `$m!("NAME", NAME $(, $arg)*);` in
//! [`for_each_problem!`](crate::for_each_problem) and one entry in
//! [`PROBLEM_NAMES`] (the test checks that the two agree).

use std::path::{Path, PathBuf};

/// Invokes `$m!("name", crate_ident)` once per generated SCvx crate, in the
/// order of [`PROBLEM_NAMES`]; extra tokens after the macro name are passed
/// on: `for_each_problem!(m, a, b)` invokes `m!("name", crate_ident, a, b)`.
///
/// Each invocation expands in the caller's scope, so `$m` may expand to
/// items, statements or an `if name == $name { return ...; }` dispatch.
///
/// ```
/// macro_rules! nodes {
///     ($name:literal, $krate:ident, $out:ident) => {
///         $out.push(($name, $krate::model::NODES));
///     };
/// }
/// let mut v = Vec::new();
/// host_tests::for_each_problem!(nodes, v);
/// assert_eq!(v.len(), host_tests::registry::PROBLEM_NAMES.len());
/// ```
#[macro_export]
macro_rules! for_each_problem {
    ($m:ident $(, $arg:tt)*) => {
        $m!("brachistochrone", brachistochrone $(, $arg)*);
        $m!("brachistochrone_n10", brachistochrone_n10 $(, $arg)*);
        $m!("brachistochrone_n40", brachistochrone_n40 $(, $arg)*);
        $m!("dubins_car", dubins_car $(, $arg)*);
        $m!("los_racing", los_racing $(, $arg)*);
        $m!("obstacle_avoidance", obstacle_avoidance $(, $arg)*);
        $m!("obstacle_field", obstacle_field $(, $arg)*);
        $m!("obstacle_field_10", obstacle_field_10 $(, $arg)*);
        $m!("obstacle_field_100", obstacle_field_100 $(, $arg)*);
        $m!("parking", parking $(, $arg)*);
        $m!("powered_descent", powered_descent $(, $arg)*);
        $m!("quadrotor_racing", quadrotor_racing $(, $arg)*);
        $m!("target_tracking", target_tracking $(, $arg)*);
        $m!("three_link_arm", three_link_arm $(, $arg)*);
    };
}

/// Names of the generated SCvx crates, in the order of
/// [`for_each_problem!`](crate::for_each_problem). Each is also the stem of
/// its problem description under `generated/problems/`.
pub const PROBLEM_NAMES: &[&str] = &[
    "brachistochrone",
    "brachistochrone_n10",
    "brachistochrone_n40",
    "dubins_car",
    "los_racing",
    "obstacle_avoidance",
    "obstacle_field",
    "obstacle_field_10",
    "obstacle_field_100",
    "parking",
    "powered_descent",
    "quadrotor_racing",
    "target_tracking",
    "three_link_arm",
];

/// The workspace root (the parent of `host-tests`).
pub fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// The problem description a registered crate is generated from.
pub fn source_path(name: &str) -> PathBuf {
    workspace_root()
        .join("generated/problems")
        .join(format!("{name}.traj"))
}

/// Crates under `generated/` that state they were generated from a `.traj`
/// file of `generated/problems/` (the same rule the regeneration test uses),
/// sorted by name.
pub fn discover_generated() -> Vec<String> {
    let root = workspace_root();
    let Ok(entries) = std::fs::read_dir(root.join("generated/problems")) else {
        return Vec::new();
    };
    let mut out: Vec<String> = entries
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "traj"))
        .filter_map(|p| p.file_stem().map(|s| s.to_string_lossy().into_owned()))
        .filter(|stem| {
            std::fs::read_to_string(root.join("generated").join(stem).join("src/lib.rs"))
                .is_ok_and(|lib| lib.contains(&format!("from `{stem}.traj`")))
        })
        .collect();
    out.sort();
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    macro_rules! collect_name {
        ($name:literal, $krate:ident, $out:ident) => {
            // the crate must be linked and its name must match the string
            let _ = $krate::model::NODES;
            assert_eq!(stringify!($krate), $name);
            $out.push($name);
        };
    }

    #[test]
    fn registry_lists_every_crate() {
        let mut from_macro: Vec<&str> = Vec::new();
        crate::for_each_problem!(collect_name, from_macro);
        assert_eq!(
            from_macro, PROBLEM_NAMES,
            "for_each_problem! and PROBLEM_NAMES disagree"
        );
        let manifest = std::fs::read_to_string(workspace_root().join("host-tests/Cargo.toml"))
            .expect("host-tests/Cargo.toml");
        let deps = manifest
            .split("\n[")
            .find(|section| section.starts_with("dependencies]"))
            .unwrap_or("");
        let found = discover_generated();
        assert!(
            found.len() >= 5,
            "expected the committed crates, found {found:?}"
        );
        for name in &found {
            assert!(
                PROBLEM_NAMES.contains(&name.as_str()),
                "generated/{name} (from generated/problems/{name}.traj) is missing from \
                 host-tests/src/registry.rs"
            );
            let line = format!("{name} = {{ path = \"../generated/{name}\" }}");
            assert!(
                deps.lines().any(|l| l.trim() == line),
                "generated/{name} is missing from [dependencies] of host-tests/Cargo.toml \
                 (expected the line `{line}`)"
            );
        }
        for name in PROBLEM_NAMES {
            assert!(
                source_path(name).is_file(),
                "registered problem {name} has no generated/problems/{name}.traj"
            );
        }
    }
}
