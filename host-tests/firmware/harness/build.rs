//! Puts the memory.x of the selected part on the linker search path.

use std::{env, fs, path::PathBuf};

fn main() {
    let m7 = env::var_os("CARGO_FEATURE_PART_M7").is_some();
    let m4 = env::var_os("CARGO_FEATURE_PART_M4").is_some();
    let part = match (m7, m4) {
        (true, false) => "m7",
        (false, true) => "m4",
        _ => {
            println!("cargo::error=enable exactly one of the features `part-m7`, `part-m4`");
            return;
        }
    };
    let dir =
        PathBuf::from(env::var_os("CARGO_MANIFEST_DIR").expect("cargo sets CARGO_MANIFEST_DIR"));
    let src = dir.join("../memory").join(format!("{part}.x"));
    let out = PathBuf::from(env::var_os("OUT_DIR").expect("cargo sets OUT_DIR"));
    fs::copy(&src, out.join("memory.x")).expect("memory.x of the part is readable");
    println!("cargo::rustc-link-search={}", out.display());
    println!("cargo::rerun-if-changed={}", src.display());
}
