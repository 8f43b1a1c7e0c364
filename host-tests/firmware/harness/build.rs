//! Puts the memory.x of the selected part on the linker search path.

use std::{env, fs, path::PathBuf};

fn main() {
    let parts: Vec<&str> = [
        ("CARGO_FEATURE_PART_M7", "m7"),
        ("CARGO_FEATURE_PART_M4", "m4"),
        ("CARGO_FEATURE_PART_M7_BOARD", "m7-board"),
    ]
    .into_iter()
    .filter(|(feature, _)| env::var_os(feature).is_some())
    .map(|(_, part)| part)
    .collect();
    let [part] = parts.as_slice() else {
        println!(
            "cargo::error=enable exactly one of the features `part-m7`, `part-m4`, `part-m7-board`"
        );
        return;
    };
    let dir =
        PathBuf::from(env::var_os("CARGO_MANIFEST_DIR").expect("cargo sets CARGO_MANIFEST_DIR"));
    let src = dir.join("../memory").join(format!("{part}.x"));
    let out = PathBuf::from(env::var_os("OUT_DIR").expect("cargo sets OUT_DIR"));
    fs::copy(&src, out.join("memory.x")).expect("memory.x of the part is readable");
    println!("cargo::rustc-link-search={}", out.display());
    println!("cargo::rerun-if-changed={}", src.display());
}
