//! Formatting of emitted source text.
//!
//! Emitted syntax trees are printed with `prettyplease` and then passed
//! through the toolchain's `rustfmt` (edition 2024, default style), so the
//! committed generated crates read and check (`cargo fmt --check`) like
//! hand-written code. The result is deterministic for a given toolchain.
//! Where `rustfmt` cannot be run, the `prettyplease` text is returned as it
//! is (still valid, formatted Rust; only the line breaking differs).

use std::io::Write;
use std::process::{Command, Stdio};

/// Formats a syntax tree as source text.
pub fn unparse(file: &syn::File) -> String {
    let text = prettyplease::unparse(file);
    rustfmt(&text).unwrap_or(text)
}

/// Runs `rustfmt` (or `$RUSTFMT`) over `text`; `None` if it cannot run or
/// rejects the input.
fn rustfmt(text: &str) -> Option<String> {
    let program = std::env::var_os("RUSTFMT").unwrap_or_else(|| "rustfmt".into());
    let mut child = Command::new(program)
        .args(["--edition", "2024", "--emit", "stdout", "--quiet"])
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::null())
        .spawn()
        .ok()?;
    let mut stdin = child.stdin.take()?;
    let input = text.to_owned();
    // write from a thread so a large output cannot block the pipe
    let writer = std::thread::spawn(move || stdin.write_all(input.as_bytes()));
    let out = child.wait_with_output().ok()?;
    writer.join().ok()?.ok()?;
    if !out.status.success() {
        return None;
    }
    String::from_utf8(out.stdout).ok()
}
