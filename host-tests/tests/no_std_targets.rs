//! Every crate under `generated/` builds as `#![no_std]` for a bare-metal
//! Cortex-M target (`thumbv7em-none-eabihf`, release) and passes clippy with
//! `-D warnings` for that target. Conic crates (`trajgen socp generate`) and
//! model crates (SCvx, from `.traj` files) are checked by separate tests.
//!
//! The builds use their own target directory (`target/no_std`) so that they
//! do not wait on the lock of the host build. Without the target or clippy
//! the test prints `SKIPPED: <tool> not installed` and passes, except when
//! the `CI` variable is set: then it fails.

use std::fs;
use std::path::{Path, PathBuf};
use std::process::Command;

const TARGET: &str = "thumbv7em-none-eabihf";

fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("host-tests has a parent")
        .to_path_buf()
}

/// Prints the skip line, or fails under CI.
fn skip(tool: &str) {
    assert!(
        std::env::var_os("CI").is_none(),
        "{tool} not installed: CI must install it (see the install section of .ci/run)"
    );
    println!("SKIPPED: {tool} not installed");
}

fn target_installed() -> bool {
    Command::new("rustc")
        .args(["--print", "target-libdir", "--target", TARGET])
        .output()
        .ok()
        .and_then(|o| String::from_utf8(o.stdout).ok())
        .is_some_and(|dir| {
            fs::read_dir(dir.trim()).is_ok_and(|mut it| {
                it.any(|e| e.is_ok_and(|e| e.file_name().to_string_lossy().starts_with("libcore-")))
            })
        })
}

/// Package names of the crates under `generated/`, sorted, with whether
/// each is a conic crate (from `trajgen socp generate`) or a model crate.
fn generated_crates() -> Vec<(String, bool)> {
    let mut crates: Vec<(String, bool)> = fs::read_dir(repo().join("generated"))
        .expect("generated/ exists")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter_map(|dir| {
            let manifest = fs::read_to_string(dir.join("Cargo.toml")).ok()?;
            let lib = fs::read_to_string(dir.join("src/lib.rs")).unwrap_or_default();
            let name = manifest.lines().find_map(|l| {
                let rest = l.trim().strip_prefix("name")?.trim().strip_prefix('=')?;
                Some(rest.trim().trim_matches('"').to_string())
            })?;
            Some((name, lib.contains("trajgen socp generate")))
        })
        .collect();
    crates.sort();
    crates
}

/// Runs `cargo <args> -p <crate>... -- <tool_args>` from the repository root.
fn cargo(args: &[&str], crates: &[String], tool_args: &[&str]) -> std::process::Output {
    let mut cmd = Command::new(env!("CARGO"));
    cmd.current_dir(repo())
        .env("CARGO_TARGET_DIR", repo().join("target/no_std"))
        .args(args);
    for c in crates {
        cmd.args(["-p", c]);
    }
    if !tool_args.is_empty() {
        cmd.arg("--").args(tool_args);
    }
    cmd.output().expect("cargo runs")
}

/// Builds and lints the crates; `false` when a tool is missing (skipped).
fn check(crates: &[String]) -> bool {
    if !target_installed() {
        skip(&format!("rust target {TARGET}"));
        return false;
    }
    let clippy = Command::new(env!("CARGO"))
        .args(["clippy", "--version"])
        .output()
        .is_ok_and(|o| o.status.success());
    if !clippy {
        skip("clippy");
        return false;
    }
    println!("crates: {}", crates.join(", "));
    let build = cargo(&["build", "--release", "--target", TARGET], crates, &[]);
    assert!(
        build.status.success(),
        "release build for {TARGET} failed:\n{}",
        String::from_utf8_lossy(&build.stderr)
    );
    // The rlib of each crate exists for the target: the build did not
    // silently skip a crate.
    let deps = repo().join("target/no_std").join(TARGET).join("release");
    for c in crates {
        let rlib = deps.join(format!("lib{}.rlib", c.replace('-', "_")));
        assert!(rlib.is_file(), "no {} after the build", rlib.display());
    }
    let lint = cargo(
        &["clippy", "--release", "--target", TARGET],
        crates,
        &["-D", "warnings"],
    );
    assert!(
        lint.status.success(),
        "clippy -D warnings for {TARGET} failed:\n{}",
        String::from_utf8_lossy(&lint.stderr)
    );
    true
}

fn names(conic: bool) -> Vec<String> {
    generated_crates()
        .into_iter()
        .filter(|(_, c)| *c == conic)
        .map(|(n, _)| n)
        .collect()
}

#[test]
fn conic_crates_build_for_cortex_m_and_are_clippy_clean() {
    let crates = names(true);
    assert!(!crates.is_empty(), "no conic crate under generated/");
    check(&crates);
}

#[test]
fn model_crates_build_for_cortex_m_and_are_clippy_clean() {
    let crates = names(false);
    assert!(!crates.is_empty(), "no model crate under generated/");
    check(&crates);
}
