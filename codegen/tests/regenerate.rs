//! Reproducible output: every committed crate generated from a `.traj`
//! file regenerates byte-identically, and a small model's emitted text is
//! pinned by a golden file (set `TRAJGEN_BLESS=1` to rewrite it after an
//! intended change, then review the diff).

use codegen::problem::{cli, emit, lower, parse_file};
use std::path::{Path, PathBuf};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// (problem file, committed crate directory) for every crate that states it
/// was generated from a `.traj` file.
fn generated_crates() -> Vec<(PathBuf, PathBuf)> {
    let problems = root().join("generated/problems");
    let mut out = Vec::new();
    let mut entries: Vec<_> = std::fs::read_dir(&problems)
        .expect("generated/problems")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "traj"))
        .collect();
    entries.sort();
    for file in entries {
        let stem = file
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_default();
        let dir = root().join("generated").join(&stem);
        let lib = std::fs::read_to_string(dir.join("src/lib.rs")).unwrap_or_default();
        if lib.contains(&format!("from `{stem}.traj`")) {
            out.push((file, dir));
        }
    }
    out
}

#[test]
fn every_committed_crate_regenerates_byte_identically() {
    let crates = generated_crates();
    assert!(
        crates.len() >= 5,
        "expected the committed model crates, found {crates:?}"
    );
    for (file, dir) in crates {
        let tmp = std::env::temp_dir().join(format!(
            "trajgen-regen-{}-{}",
            std::process::id(),
            dir.file_name()
                .map(|s| s.to_string_lossy().into_owned())
                .unwrap_or_default()
        ));
        let _ = std::fs::remove_dir_all(&tmp);
        cli::generate(&file, &tmp, emit::Real::F64).unwrap_or_else(|e| panic!("{e}"));
        for rel in ["Cargo.toml", "src/lib.rs", "src/model.rs"] {
            let fresh = std::fs::read_to_string(tmp.join(rel)).expect("regenerated file");
            let committed = std::fs::read_to_string(dir.join(rel)).expect("committed file");
            assert!(
                fresh == committed,
                "{} differs from a fresh generation of {}; run `trajgen generate {} --out {}`",
                dir.join(rel).display(),
                file.display(),
                file.display(),
                dir.display()
            );
        }
        let _ = std::fs::remove_dir_all(&tmp);
    }
}

#[test]
fn generation_is_deterministic_within_a_process() {
    let file = root().join("generated/problems/quadrotor_racing.traj");
    let a = emit::model_source(
        &lower::lower(&parse_file(&file).expect("parse")),
        emit::Real::F64,
    );
    let b = emit::model_source(
        &lower::lower(&parse_file(&file).expect("parse")),
        emit::Real::F64,
    );
    assert_eq!(a, b);
}

#[test]
fn golden_small_model() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/golden");
    let spec = parse_file(&dir.join("small.traj")).unwrap_or_else(|e| panic!("{e}"));
    let text = emit::model_source(&lower::lower(&spec), emit::Real::F64);
    let golden = dir.join("small_model.rs");
    if std::env::var_os("TRAJGEN_BLESS").is_some() {
        std::fs::write(&golden, &text).expect("write golden");
    }
    let expected =
        std::fs::read_to_string(&golden).expect("golden file (run with TRAJGEN_BLESS=1)");
    assert!(
        text == expected,
        "emitted text differs from {}",
        golden.display()
    );
}

#[test]
fn f32_build_changes_only_the_scalar_alias() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/golden");
    let model = lower::lower(&parse_file(&dir.join("small.traj")).expect("parse"));
    let a = emit::model_source(&model, emit::Real::F64);
    let b = emit::model_source(&model, emit::Real::F32);
    assert!(a.contains("pub type Real = f64;"));
    assert_eq!(a.replace("pub type Real = f64;", "pub type Real = f32;"), b);
}

/// Every `generated/problems/*.mpc.json` has its committed crate
/// `generated/<name>/`, identical to a fresh `trajgen mpc generate`.
#[test]
fn every_committed_mpc_crate_regenerates_byte_identically() {
    let problems = root().join("generated/problems");
    let mut files: Vec<PathBuf> = std::fs::read_dir(&problems)
        .expect("generated/problems")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.to_string_lossy().ends_with(".mpc.json"))
        .collect();
    files.sort();
    assert!(!files.is_empty(), "no .mpc.json problem");
    for file in files {
        let problem = codegen::mpc::cli::read_problem(&file).unwrap_or_else(|e| panic!("{e}"));
        let dir = root().join("generated").join(&problem.name);
        let input = file.file_name().expect("file name").to_string_lossy();
        let files = codegen::mpc::emit_crate(
            &problem,
            &input,
            codegen::socp::Scalar::F64,
            "../../solver-core",
        );
        for f in files {
            let committed = std::fs::read_to_string(dir.join(&f.path))
                .unwrap_or_else(|e| panic!("{}: {e}", dir.join(&f.path).display()));
            assert!(
                f.contents == committed,
                "{} differs from a fresh generation of {}; run `trajgen mpc generate --input {} --out {}`",
                dir.join(&f.path).display(),
                file.display(),
                file.display(),
                dir.display()
            );
        }
    }
}
