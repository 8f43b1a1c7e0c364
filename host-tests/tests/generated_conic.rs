//! The committed conic crates under `generated/`: regeneration is
//! byte-identical, the compiled crate reproduces the host solver bit for bit,
//! and it builds for a bare-metal target.

use codegen::socp::{EmitOptions, HostSolver, Scalar, SocpProblem, emit_crate, storage_bytes};
use solver_core::conic::Status;
use std::path::{Path, PathBuf};
use std::process::Command;

fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .unwrap()
        .to_path_buf()
}

/// A committed crate and the command line recorded in its header.
struct ConicCrate {
    dir: PathBuf,
    input: String,
    name: String,
    scalar: Scalar,
}

/// Every `generated/*/` crate whose `src/lib.rs` says it was written by
/// `trajgen socp generate`.
fn conic_crates() -> Vec<ConicCrate> {
    let mut out = Vec::new();
    let generated = workspace_root().join("generated");
    let mut dirs: Vec<PathBuf> = std::fs::read_dir(&generated)
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    dirs.sort();
    for dir in dirs {
        let Ok(lib) = std::fs::read_to_string(dir.join("src/lib.rs")) else {
            continue;
        };
        let header = lib.lines().next().unwrap_or("");
        let Some(rest) = header.split("`trajgen socp generate ").nth(1) else {
            continue;
        };
        let args: Vec<&str> = rest.split('`').next().unwrap().split_whitespace().collect();
        let value = |flag: &str| {
            let i = args.iter().position(|a| *a == flag).unwrap();
            args[i + 1].to_string()
        };
        let scalar = match value("--scalar").as_str() {
            "f64" => Scalar::F64,
            "f32" => Scalar::F32,
            other => panic!("unknown scalar {other}"),
        };
        out.push(ConicCrate {
            dir,
            input: value("--input"),
            name: value("--name"),
            scalar,
        });
    }
    out
}

fn read_problem(input: &str) -> SocpProblem {
    let path = workspace_root().join("generated/problems").join(input);
    SocpProblem::from_json_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

#[test]
fn regeneration_is_byte_identical() {
    let crates = conic_crates();
    assert!(
        crates.iter().any(|c| c.name == "powered_descent_socp"),
        "the committed powered-descent crate was not discovered"
    );
    for c in crates {
        let problem = read_problem(&c.input);
        let options = EmitOptions {
            name: c.name.clone(),
            scalar: c.scalar,
            input_name: c.input.clone(),
            solver_core_path: "../../solver-core".to_string(),
        };
        let tmp = tempfile::tempdir().unwrap();
        let files = emit_crate(&problem, &options).unwrap();
        codegen::socp::write_crate(tmp.path(), &files).unwrap();
        for f in &files {
            let fresh = std::fs::read(tmp.path().join(&f.path)).unwrap();
            let committed = std::fs::read(c.dir.join(&f.path)).unwrap_or_default();
            assert!(
                fresh == committed,
                "{}: {} differs from a fresh generation; regenerate with \
                 `cargo run -p host-tests --bin trajgen -- socp regenerate`",
                c.name,
                f.path.display()
            );
        }
    }
}

#[test]
fn generated_crate_matches_host_solver_bit_for_bit() {
    let problem = read_problem("powered_descent_socp.json");
    let mut host = HostSolver::new(problem.clone()).unwrap();
    let info_host = host.solve();
    assert_eq!(info_host.status, Status::Solved);

    let mut generated = Box::new(powered_descent_socp::Solver::new());
    let info_gen = generated.solve();
    assert_eq!(info_gen.status, info_host.status);
    assert_eq!(info_gen.iterations, info_host.iterations);
    assert_eq!(info_gen.objective.to_bits(), info_host.objective.to_bits());
    let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
    assert_eq!(bits(generated.x()), bits(host.x()));
    assert_eq!(bits(generated.y()), bits(host.y()));
    assert_eq!(bits(generated.z()), bits(host.z()));
    assert_eq!(bits(generated.s()), bits(host.s()));

    // the same after replacing data through the setters
    let h: Vec<f64> = problem.h.iter().map(|v| v * 1.1).collect();
    let c: Vec<f64> = problem.c.iter().map(|v| v * 0.9 + 0.01).collect();
    generated.set_h(&h).unwrap();
    generated.set_c(&c).unwrap();
    host.problem_mut().h = h;
    host.problem_mut().c = c;
    let info_host = host.solve();
    let info_gen = generated.solve();
    assert!(info_host.status.is_solved());
    assert_eq!(info_gen.status, info_host.status);
    assert_eq!(info_gen.iterations, info_host.iterations);
    assert_eq!(info_gen.objective.to_bits(), info_host.objective.to_bits());
    assert_eq!(bits(generated.x()), bits(host.x()));
    assert_eq!(bits(generated.z()), bits(host.z()));
}

#[test]
fn generated_crate_constants_and_setters() {
    use powered_descent_socp as pd;
    let problem = read_problem("powered_descent_socp.json");
    let analysis = codegen::socp::analyze(&problem).unwrap();
    assert_eq!(pd::DIMS, analysis.dims());
    assert_eq!(pd::STORAGE_BYTES, storage_bytes(&analysis, Scalar::F64));
    assert!(pd::PATTERN.check().is_ok());
    assert_eq!(pd::PERM.as_slice(), analysis.pattern().perm);
    assert_eq!(pd::L_ROWVAL.as_slice(), analysis.pattern().l_rowval);
    assert_eq!(pd::DEFAULT_H.as_slice(), problem.h.as_slice());
    assert_eq!(pd::G_ROWVAL.as_slice(), problem.g.rowval.as_slice());

    // `Solver::new` is a `const fn`: the solver can live in a `static`
    static TEMPLATE: pd::Solver = pd::Solver::new();
    assert_eq!(TEMPLATE.h(), problem.h.as_slice());
    assert_eq!(TEMPLATE.settings().max_iter, 200);

    let mut s = Box::new(pd::Solver::new());
    let err = s.set_h(&[1.0; 3]).unwrap_err();
    assert_eq!((err.expected, err.found), (pd::M, 3));
    assert_eq!(
        s.h(),
        problem.h.as_slice(),
        "a refused setter changes nothing"
    );
    assert!(s.set_g_values(&vec![0.0; pd::NNZ_G + 1]).is_err());

    // NaN data is a status, not a panic
    let mut b = problem.b.clone();
    b[0] = f64::NAN;
    s.set_b(&b).unwrap();
    assert_eq!(s.solve().status, Status::InvalidInput);
}

/// Whether the standard library for `target` is installed.
fn target_installed(target: &str) -> bool {
    let Ok(out) = Command::new("rustc").args(["--print", "sysroot"]).output() else {
        return false;
    };
    let sysroot = String::from_utf8_lossy(&out.stdout).trim().to_string();
    Path::new(&sysroot)
        .join("lib/rustlib")
        .join(target)
        .exists()
}

#[test]
fn generated_crates_build_for_bare_metal() {
    const TARGET: &str = "thumbv7em-none-eabihf";
    if !target_installed(TARGET) {
        println!("skipped: target {TARGET} is not installed (rustup target add {TARGET})");
        return;
    }
    let root = workspace_root();
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".to_string());
    let target_dir = root.join("target/generated-conic-check");
    let status = Command::new(&cargo)
        .current_dir(&root)
        .args(["build", "-p", "powered_descent_socp", "--target", TARGET])
        .arg("--target-dir")
        .arg(&target_dir)
        .status()
        .unwrap();
    assert!(
        status.success(),
        "the committed crate does not build for {TARGET}"
    );

    // Variants outside the workspace: single precision, and a degenerate
    // structure (an LP without P, without equality rows and without cones).
    let lp = SocpProblem::from_json_str(
        r#"{"n": 2, "m": 2, "p": 0, "l": 2, "c": [1.0, 1.0],
            "G": {"colptr": [0, 1, 2], "rowval": [0, 1], "nzval": [-1.0, -1.0]},
            "h": [0.5, 0.25]}"#,
    )
    .unwrap();
    let pdg = read_problem("powered_descent_socp.json");
    for (name, problem, scalar) in [
        ("powered_descent_socp_f32", &pdg, Scalar::F32),
        ("tiny_lp", &lp, Scalar::F64),
    ] {
        let tmp = tempfile::tempdir().unwrap();
        let options = EmitOptions {
            name: name.to_string(),
            scalar,
            input_name: format!("{name}.json"),
            solver_core_path: root.join("solver-core").display().to_string(),
        };
        let files = emit_crate(problem, &options).unwrap();
        codegen::socp::write_crate(tmp.path(), &files).unwrap();
        // resolve dependencies from the workspace's lock file, without the network
        std::fs::copy(root.join("Cargo.lock"), tmp.path().join("Cargo.lock")).unwrap();
        let status = Command::new(&cargo)
            .current_dir(tmp.path())
            .args(["build", "--offline", "--target", TARGET])
            .arg("--target-dir")
            .arg(&target_dir)
            .status()
            .unwrap();
        assert!(status.success(), "{name} does not build for {TARGET}");
    }
}

/// The single-precision crate solves its default data on the host, to the
/// single-precision tolerances, near the double-precision optimum.
#[test]
fn single_precision_crate_solves() {
    let root = workspace_root();
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".to_string());
    let problem = read_problem("powered_descent_socp.json");
    let mut host = HostSolver::new(problem.clone()).unwrap();
    let reference = host.solve();
    assert!(reference.status.is_solved());

    let tmp = tempfile::tempdir().unwrap();
    let options = EmitOptions {
        name: "pdg_single".to_string(),
        scalar: Scalar::F32,
        input_name: "powered_descent_socp.json".to_string(),
        solver_core_path: root.join("solver-core").display().to_string(),
    };
    let files = emit_crate(&problem, &options).unwrap();
    codegen::socp::write_crate(tmp.path(), &files).unwrap();
    let lib = std::fs::read_to_string(tmp.path().join("src/lib.rs")).unwrap();
    assert!(lib.contains("pub type Real = f32;"));
    let test = format!(
        "#[test]\n\
         fn solves_default_data() {{\n\
             let mut s = Box::new(pdg_single::Solver::new());\n\
             let info = s.solve();\n\
             assert!(info.status.is_solved(), \"{{:?}}\", info);\n\
             let rel = (f64::from(info.objective) - {obj:e}).abs() / {obj:e}f64.abs();\n\
             assert!(rel < 1e-3, \"objective {{}} vs {obj:e}\", info.objective);\n\
         }}\n",
        obj = reference.objective
    );
    std::fs::create_dir_all(tmp.path().join("tests")).unwrap();
    std::fs::write(tmp.path().join("tests/solve.rs"), test).unwrap();
    std::fs::copy(root.join("Cargo.lock"), tmp.path().join("Cargo.lock")).unwrap();
    let out = Command::new(&cargo)
        .current_dir(tmp.path())
        .args(["test", "--offline", "--target-dir"])
        .arg(root.join("target/generated-conic-check"))
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "the f32 crate failed:\n{}\n{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
}
