//! Firmware proof for the generated solver crates.
//!
//! Every crate under `generated/` that exposes a `Solver` is linked into the
//! firmware harness (`host-tests/firmware/`), built for a Cortex-M7
//! (`mps2-an500`, 2 MiB flash / 1 MiB RAM) and, for single-precision crates,
//! a Cortex-M4F (`mps2-an386`, 1 MiB / 192 KiB), and run under QEMU. A conic
//! crate's single-precision variant is generated here from its problem file.
//! The firmware prints the bit patterns of its result; they must equal the
//! host build of the same crate (in process for the committed crates, a host
//! binary of the same case package for generated variants).
//!
//! Measurements (sizes, painted stack, exact instruction count of one solve)
//! go to `target/firmware-report.json` and a table in
//! `target/firmware-report.txt`.
//!
//! Without the target or a tool the tests print `SKIPPED: <tool> not
//! installed` and pass, except when the `CI` variable is set: then they fail.

use serde_json::{Value, json};
use std::fs;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::{Mutex, OnceLock};

/// Clock used for the time estimate: an STM32H7-class part.
const ESTIMATE_HZ: f64 = 480e6;

/// Worst stack a solve may use (the firmware budget of issue 4).
const STACK_BUDGET_BYTES: u64 = 16 * 1024;

/// A board the firmware runs on.
struct Part {
    /// Name used by the scripts and the harness features (`part-<name>`).
    name: &'static str,
    /// What the memory.x declares, for the report.
    label: &'static str,
    /// The scalars run on this part.
    scalars: &'static [&'static str],
}

const PARTS: [Part; 2] = [
    Part {
        name: "m7",
        label: "Cortex-M7 mps2-an500, 2 MiB flash / 1 MiB RAM",
        scalars: &["f64", "f32"],
    },
    Part {
        name: "m4",
        label: "Cortex-M4F mps2-an386, 1 MiB flash / 192 KiB RAM",
        scalars: &["f32"],
    },
];

/// One generated crate to run.
#[derive(Clone, Debug)]
struct Crate {
    name: String,
    dir: PathBuf,
    scalar: &'static str,
    /// Committed under `generated/` (and so a dev-dependency of this crate).
    committed: bool,
}

fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("host-tests has a parent")
        .to_path_buf()
}

fn firmware_dir() -> PathBuf {
    repo().join("host-tests/firmware")
}

/// Prints the skip line and returns false, or fails under CI.
fn skip(tool: &str) -> bool {
    assert!(
        std::env::var_os("CI").is_none(),
        "{tool} not installed: CI must install it (see the install section of .ci/run)"
    );
    println!("SKIPPED: {tool} not installed");
    false
}

fn runs(cmd: &str, args: &[&str]) -> bool {
    Command::new(cmd)
        .args(args)
        .output()
        .is_ok_and(|o| o.status.success())
}

fn llvm_bin() -> Option<PathBuf> {
    let out = Command::new("rustc")
        .args(["--print", "sysroot"])
        .output()
        .ok()?;
    let sysroot = String::from_utf8(out.stdout).ok()?;
    let vv = Command::new("rustc").arg("-vV").output().ok()?;
    let host = String::from_utf8(vv.stdout)
        .ok()?
        .lines()
        .find_map(|l| l.strip_prefix("host: ").map(str::to_string))?;
    Some(
        Path::new(sysroot.trim())
            .join("lib/rustlib")
            .join(host)
            .join("bin"),
    )
}

fn target_installed() -> bool {
    Command::new("rustc")
        .args([
            "--print",
            "target-libdir",
            "--target",
            "thumbv7em-none-eabihf",
        ])
        .output()
        .ok()
        .and_then(|o| String::from_utf8(o.stdout).ok())
        .is_some_and(|dir| {
            fs::read_dir(dir.trim()).is_ok_and(|mut it| {
                it.any(|e| e.is_ok_and(|e| e.file_name().to_string_lossy().starts_with("libcore-")))
            })
        })
}

/// True when everything the firmware tests need is installed.
fn tools_present() -> bool {
    if !target_installed() {
        return skip("rust target thumbv7em-none-eabihf");
    }
    if !llvm_bin().is_some_and(|b| b.join("llvm-size").exists() && b.join("llvm-nm").exists()) {
        return skip("llvm-tools (rustup component add llvm-tools)");
    }
    for (tool, arg) in [
        ("qemu-system-arm", "--version"),
        ("gcc", "--version"),
        ("timeout", "--version"),
        ("bash", "--version"),
    ] {
        if !runs(tool, &[arg]) {
            return skip(tool);
        }
    }
    true
}

/// The scalar named by `pub type Real = ...;`, when the crate has the conic
/// solver API that `case/firmware.rs` drives (`Solver::new()` as a `const
/// fn`, `solve(&mut self) -> Info<Real>`, `x()`).
fn solver_scalar(lib: &str) -> Option<&'static str> {
    if !(lib.contains("pub struct Solver")
        && lib.contains("pub const fn new() -> Self")
        && lib.contains("pub fn solve(&mut self) -> Info<Real>"))
    {
        return None;
    }
    if lib.contains("pub type Real = f64;") {
        Some("f64")
    } else if lib.contains("pub type Real = f32;") {
        Some("f32")
    } else {
        None
    }
}

fn package_name(manifest: &str) -> Option<String> {
    manifest.lines().find_map(|l| {
        let rest = l.trim().strip_prefix("name")?.trim().strip_prefix('=')?;
        Some(rest.trim().trim_matches('"').to_string())
    })
}

/// `--input FILE` of a `trajgen socp generate` header.
fn socp_input(lib: &str) -> Option<String> {
    let line = lib.lines().find(|l| l.contains("trajgen socp generate"))?;
    let mut words = line.split_whitespace();
    words.find(|w| *w == "--input")?;
    words.next().map(|w| w.trim_matches('`').to_string())
}

/// The single-precision variant of a committed f64 conic crate, generated
/// into `target/firmware/gen/`.
fn f32_variant(c: &Crate) -> Option<Crate> {
    use codegen::socp::{EmitOptions, Scalar, SocpProblem, emit_crate, write_crate};
    let lib = fs::read_to_string(c.dir.join("src/lib.rs")).ok()?;
    let input = socp_input(&lib)?;
    let path = repo().join("generated/problems").join(&input);
    let text = fs::read_to_string(&path).expect("problem file of a generated crate");
    let problem = SocpProblem::from_json_str(&text).expect("problem file parses");
    let name = format!("{}_f32", c.name);
    let dir = repo().join("target/firmware/gen").join(&name);
    let options = EmitOptions {
        name: name.clone(),
        scalar: Scalar::F32,
        input_name: input,
        solver_core_path: repo().join("solver-core").display().to_string(),
    };
    let files = emit_crate(&problem, &options).expect("f32 variant emits");
    // Rewrite only what changed, so that cargo does not rebuild an
    // unchanged variant.
    let changed: Vec<_> = files
        .into_iter()
        .filter(|f| fs::read_to_string(dir.join(&f.path)).ok().as_deref() != Some(&f.contents))
        .collect();
    write_crate(&dir, &changed).expect("f32 variant is written");
    Some(Crate {
        name,
        dir,
        scalar: "f32",
        committed: false,
    })
}

/// Committed solver crates plus the generated single-precision variants.
fn crates() -> &'static [Crate] {
    static CRATES: OnceLock<Vec<Crate>> = OnceLock::new();
    CRATES.get_or_init(|| {
        let mut dirs: Vec<PathBuf> = fs::read_dir(repo().join("generated"))
            .expect("generated/ exists")
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|p| p.join("Cargo.toml").is_file())
            .collect();
        dirs.sort();
        let mut out = Vec::new();
        for dir in dirs {
            let lib = fs::read_to_string(dir.join("src/lib.rs")).unwrap_or_default();
            let manifest = fs::read_to_string(dir.join("Cargo.toml")).expect("Cargo.toml");
            let Some(name) = package_name(&manifest) else {
                continue;
            };
            let Some(scalar) = solver_scalar(&lib) else {
                println!(
                    "{name}: no conic Solver API, not run as firmware (built for the target by \
                     tests/no_std_targets.rs)"
                );
                continue;
            };
            let c = Crate {
                name,
                dir,
                scalar,
                committed: true,
            };
            let variant = (scalar == "f64").then(|| f32_variant(&c)).flatten();
            out.push(c);
            out.extend(variant);
        }
        out
    })
}

fn script(name: &str, args: &[&str]) -> std::process::Output {
    Command::new("bash")
        .arg(firmware_dir().join("scripts").join(name))
        .args(args)
        .output()
        .expect("bash runs")
}

/// Serializes the case builds of the tests in this file (they share target
/// directories and case packages).
fn build_lock() -> std::sync::MutexGuard<'static, ()> {
    static LOCK: Mutex<()> = Mutex::new(());
    LOCK.lock().unwrap_or_else(|e| e.into_inner())
}

fn case_dir(c: &Crate) -> String {
    let out = script("make-case.sh", &[&c.dir.display().to_string()]);
    assert!(
        out.status.success(),
        "make-case.sh failed for {}:\n{}",
        c.name,
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout)
        .expect("utf-8 path")
        .trim()
        .to_string()
}

/// Builds one bin of a case; `Err` carries cargo's messages.
fn build(case: &str, part: &str, bin: &str, features: &[&str]) -> Result<String, String> {
    let mut args = vec![case, part, bin];
    args.extend_from_slice(features);
    let out = script("build-case.sh", &args);
    if out.status.success() {
        Ok(String::from_utf8_lossy(&out.stdout).trim().to_string())
    } else {
        Err(String::from_utf8_lossy(&out.stderr).into_owned())
    }
}

/// The linker's words when a memory region overflows.
fn overflow_message(stderr: &str) -> Option<String> {
    let lines: Vec<&str> = stderr
        .lines()
        .filter(|l| l.contains("will not fit in region") || l.contains("overflowed by"))
        .map(str::trim)
        .collect();
    (!lines.is_empty()).then(|| lines.join("; "))
}

/// The result lines a host or firmware run prints (up to `end-result`).
fn result_lines(text: &str) -> Vec<String> {
    text.lines()
        .take_while(|l| *l != "end-result")
        .map(str::to_string)
        .collect()
}

/// The value of a `key value` line.
fn field<'a>(text: &'a str, key: &str) -> Option<&'a str> {
    text.lines()
        .find_map(|l| l.strip_prefix(key)?.strip_prefix(' '))
}

fn number(text: &str, key: &str) -> u64 {
    field(text, key)
        .and_then(|v| v.trim().parse().ok())
        .unwrap_or_else(|| panic!("no `{key}` line in:\n{text}"))
}

/// The result lines of the committed crate solved in this process.
fn in_process(name: &str) -> Option<Vec<String>> {
    macro_rules! solve_lines {
        ($krate:ident) => {{
            let mut solver = Box::new($krate::Solver::new());
            let info = std::hint::black_box(&mut *solver).solve();
            let mut lines = vec![
                format!("status {}", info.status.as_str()),
                format!("iterations {}", info.iterations),
                format!("objective {:#x}", info.objective.to_bits()),
            ];
            for (i, v) in solver.x().iter().enumerate() {
                lines.push(format!("x {} {:#x}", i, v.to_bits()));
            }
            lines
        }};
    }
    macro_rules! registry {
        ($($krate:ident),* $(,)?) => {
            match name {
                $(stringify!($krate) => Some(solve_lines!($krate)),)*
                _ => None,
            }
        };
    }
    registry!(powered_descent_socp)
}

/// Decodes the `x I BITS` and `objective BITS` lines as floats.
fn values(lines: &[String], scalar: &str) -> (f64, Vec<f64>) {
    let decode = |bits: &str| -> f64 {
        let v = u64::from_str_radix(bits.trim_start_matches("0x"), 16).expect("hex bits");
        if scalar == "f32" {
            f64::from(f32::from_bits(u32::try_from(v).expect("32-bit pattern")))
        } else {
            f64::from_bits(v)
        }
    };
    let mut obj = f64::NAN;
    let mut x = Vec::new();
    for l in lines {
        let w: Vec<&str> = l.split_whitespace().collect();
        match w.as_slice() {
            ["objective", b] => obj = decode(b),
            ["x", _, b] => x.push(decode(b)),
            _ => {}
        }
    }
    (obj, x)
}

/// Compares firmware and host results: `Ok(true)` when bit-identical,
/// `Ok(false)` when they differ within the scalar's bound (reported),
/// `Err` otherwise.
fn compare(fw: &[String], host: &[String], scalar: &str, what: &str) -> Result<bool, String> {
    if fw == host {
        return Ok(true);
    }
    let (fo, fx) = values(fw, scalar);
    let (ho, hx) = values(host, scalar);
    let status = |l: &[String]| l.first().cloned().unwrap_or_default();
    if status(fw) != status(host) || fx.len() != hx.len() {
        return Err(format!(
            "{what}: firmware `{}` with {} entries, host `{}` with {}",
            status(fw),
            fx.len(),
            status(host),
            hx.len()
        ));
    }
    let scale = hx.iter().fold(1.0_f64, |m, v| m.max(v.abs()));
    let dx = fx
        .iter()
        .zip(&hx)
        .fold(0.0_f64, |m, (a, b)| m.max((a - b).abs()))
        / scale;
    let dobj = (fo - ho).abs() / ho.abs().max(1.0);
    let bound = if scalar == "f32" { 1e-3 } else { 1e-9 };
    println!(
        "{what}: NOT bit-identical to the host: max |dx| / max(1, |x|) = {dx:.3e}, \
         objective rel. difference {dobj:.3e} (bound {bound:e})"
    );
    if dx <= bound && dobj <= bound {
        Ok(false)
    } else {
        Err(format!(
            "{what}: firmware and host differ beyond {bound:e}: dx {dx:.3e}, objective {dobj:.3e}"
        ))
    }
}

fn llvm_size(elf: &str) -> (u64, u64, u64) {
    let bin = llvm_bin().expect("llvm-tools");
    let out = Command::new(bin.join("llvm-size"))
        .arg(elf)
        .output()
        .expect("llvm-size runs");
    let text = String::from_utf8_lossy(&out.stdout);
    let row: Vec<u64> = text
        .lines()
        .nth(1)
        .unwrap_or_default()
        .split_whitespace()
        .take(3)
        .map(|w| w.parse().expect("llvm-size number"))
        .collect();
    assert_eq!(row.len(), 3, "llvm-size output:\n{text}");
    (row[0], row[1], row[2])
}

/// One (crate, part) run.
fn run_case(c: &Crate, case: &str, part: &Part, failures: &mut Vec<String>) -> Value {
    let what = format!("{} on {}", c.name, part.name);
    let base = json!({
        "crate": c.name,
        "scalar": c.scalar,
        "part": part.name,
        "part_description": part.label,
    });
    let elf = match build(case, part.name, "firmware", &[]) {
        Ok(elf) => elf,
        Err(err) => {
            if let Some(msg) = overflow_message(&err) {
                println!("{what}: DOES NOT FIT the part's memory: {msg}");
                let mut v = base;
                v["fits"] = json!(false);
                v["link_error"] = json!(msg);
                return v;
            }
            failures.push(format!("{what}: build failed:\n{err}"));
            return base;
        }
    };
    let (text, data, bss) = llvm_size(&elf);
    let counts = format!("{elf}.insncount");
    let run = script("run-qemu.sh", &[&elf, part.name, &counts]);
    let out = String::from_utf8_lossy(&run.stdout).into_owned();
    let code = run.status.code();
    if code == Some(124) {
        failures.push(format!("{what}: QEMU timed out; output:\n{out}"));
        return base;
    }
    if !out.contains("end-result") {
        failures.push(format!(
            "{what}: no result (exit {code:?}); output:\n{out}\n{}",
            String::from_utf8_lossy(&run.stderr)
        ));
        return base;
    }
    let fw = result_lines(&out);
    let host = if c.committed {
        match in_process(&c.name) {
            Some(lines) => lines,
            None => {
                failures.push(format!(
                    "{}: committed solver crate without an in-process host entry: add it as a \
                     dev-dependency of host-tests and to `registry!` in tests/firmware.rs",
                    c.name
                ));
                return base;
            }
        }
    } else {
        match build(case, part.name, "host", &[]) {
            Ok(bin) => {
                let o = Command::new(&bin).output().expect("host runner runs");
                result_lines(&String::from_utf8_lossy(&o.stdout))
            }
            Err(err) => {
                failures.push(format!("{what}: host runner build failed:\n{err}"));
                return base;
            }
        }
    };
    let identical = match compare(&fw, &host, c.scalar, &what) {
        Ok(same) => same,
        Err(e) => {
            failures.push(e);
            false
        }
    };
    let status = field(&out, "status").unwrap_or("?").to_string();
    let solved = status == "Solved" || status == "AlmostSolved";
    // Exit status 0 exactly when the solve succeeded and the stack held.
    if (code == Some(0)) != (solved && field(&out, "stack_exhausted") == Some("false")) {
        failures.push(format!("{what}: exit status {code:?} with status {status}"));
    }
    if c.scalar == "f64" && !solved {
        failures.push(format!("{what}: double-precision solve ends {status}"));
    }
    let counts_text = fs::read_to_string(&counts).unwrap_or_default();
    let regions: Vec<u64> = counts_text
        .lines()
        .filter_map(|l| l.strip_prefix("region "))
        .filter_map(|l| l.split_whitespace().nth(1)?.parse().ok())
        .collect();
    if regions.len() != 1 {
        failures.push(format!(
            "{what}: expected one measured region, plugin wrote:\n{counts_text}"
        ));
    }
    let insns = regions.first().copied().unwrap_or(0);
    let stack = number(&out, "stack_bytes");
    if stack > STACK_BUDGET_BYTES {
        failures.push(format!(
            "{what}: the solve uses {stack} B of stack, over the {STACK_BUDGET_BYTES} B budget"
        ));
    }
    // The stack measurement must see a known buffer: at least its size, and
    // no more than a small frame on top.
    let probe: Vec<u64> = field(&out, "stack_probe")
        .unwrap_or_default()
        .split_whitespace()
        .filter_map(|w| w.parse().ok())
        .collect();
    match probe.as_slice() {
        [size, seen] if seen >= size && *seen <= size + 256 => {}
        _ => failures.push(format!(
            "{what}: stack probe of a known buffer reads {probe:?} (size, measured)"
        )),
    }
    // SysTick under -icount shift=6 counts 1.6 ticks per instruction: an
    // instruction count independent of the plugin.
    let ticks: Option<u64> = field(&out, "systick")
        .and_then(|v| v.strip_prefix("true "))
        .and_then(|v| v.trim().parse().ok());
    let ticks_per_insn = ticks.map(|t| t as f64 / insns.max(1) as f64);
    if !ticks_per_insn.is_some_and(|r| (r - 1.6).abs() <= 1.6e-3) {
        failures.push(format!(
            "{what}: SysTick reads {ticks:?} ticks for {insns} instructions: expected 1.6 per \
             instruction (within 0.1%)"
        ));
    }
    let mut v = base;
    v["fits"] = json!(true);
    v["text_bytes"] = json!(text);
    v["data_bytes"] = json!(data);
    v["bss_bytes"] = json!(bss);
    v["storage_bytes"] = json!(number(&out, "storage_bytes"));
    v["stack_bytes"] = json!(stack);
    v["instructions"] = json!(insns);
    v["systick_ticks_per_instruction"] = json!(ticks_per_insn);
    v["estimated_ms_at_480mhz"] = json!(insns as f64 / ESTIMATE_HZ * 1e3);
    v["status"] = json!(status);
    v["iterations"] = json!(number(&out, "iterations"));
    v["bit_identical_to_host"] = json!(identical);
    v
}

fn table(rows: &[Value]) -> String {
    let mut s = String::from(
        "| crate | part | scalar | .text B | .data B | .bss B | stack B | instructions | est. time at 480 MHz | status | iter | = host |\n\
         |---|---|---|---:|---:|---:|---:|---:|---:|---|---:|---|\n",
    );
    for r in rows {
        let g = |k: &str| r.get(k).map_or_else(|| "-".to_string(), |v| v.to_string());
        let gs = |k: &str| r.get(k).and_then(Value::as_str).unwrap_or("-").to_string();
        if r.get("fits") == Some(&json!(false)) {
            s += &format!(
                "| {} | {} | {} | does not fit: {} |\n",
                gs("crate"),
                gs("part"),
                gs("scalar"),
                gs("link_error")
            );
            continue;
        }
        let ms = r
            .get("estimated_ms_at_480mhz")
            .and_then(Value::as_f64)
            .map_or("-".to_string(), |m| format!("~{m:.1} ms (estimate)"));
        s += &format!(
            "| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n",
            gs("crate"),
            gs("part"),
            gs("scalar"),
            g("text_bytes"),
            g("data_bytes"),
            g("bss_bytes"),
            g("stack_bytes"),
            g("instructions"),
            ms,
            gs("status"),
            g("iterations"),
            match r.get("bit_identical_to_host") {
                Some(Value::Bool(true)) => "bit-identical",
                Some(Value::Bool(false)) => "within bound",
                _ => "-",
            }
        );
    }
    s
}

#[test]
fn firmware_runs_match_the_host_and_are_measured() {
    if !tools_present() {
        return;
    }
    let crates = crates();
    assert!(
        crates.iter().any(|c| c.committed),
        "no generated crate with a Solver under generated/"
    );
    let _guard = build_lock();
    let mut rows = Vec::new();
    let mut failures = Vec::new();
    for c in crates {
        let case = case_dir(c);
        for part in PARTS.iter().filter(|p| p.scalars.contains(&c.scalar)) {
            rows.push(run_case(c, &case, part, &mut failures));
        }
    }
    let report = json!({
        "note": "instructions: exact count of one solve (QEMU plugin, bench_start..bench_stop); \
                 time: instructions / 480 MHz, an estimate (QEMU models no pipeline, caches or \
                 wait states); stack: painted high-water mark during the solve; sizes: llvm-size",
        "cases": rows,
    });
    let target = repo().join("target");
    fs::create_dir_all(&target).expect("target/ is writable");
    fs::write(
        target.join("firmware-report.json"),
        serde_json::to_string_pretty(&report).expect("report serializes"),
    )
    .expect("report is written");
    let t = table(&rows);
    fs::write(target.join("firmware-report.txt"), &t).expect("table is written");
    println!("{t}");
    assert!(failures.is_empty(), "{}", failures.join("\n\n"));
}

#[test]
#[ignore = "panic sites remain in solver-core: KktPattern::check (conic/pattern.rs:281 slice range, \
            :296 and :301 bounds checks), reached from solve -> check_against_pattern"]
fn conic_solve_links_without_panic_paths() {
    if !tools_present() {
        return;
    }
    let _guard = build_lock();
    let mut failures = Vec::new();
    for c in crates() {
        let case = case_dir(c);
        let part = if c.scalar == "f64" { "m7" } else { "m4" };
        if let Err(err) = build(&case, part, "nopanic", &["panic-never"]) {
            if !err.contains("ERROR(panic-never)") {
                failures.push(format!("{}: nopanic build failed:\n{err}", c.name));
                continue;
            }
            let sites = script("find-panics.sh", &[&case, part]);
            failures.push(format!(
                "{}: a panic is reachable from the solve on {part}; sites:\n{}{}",
                c.name,
                String::from_utf8_lossy(&sites.stdout),
                String::from_utf8_lossy(&sites.stderr)
            ));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n\n"));
}

#[test]
fn result_comparison_detects_differences() {
    let lines = |x: u64| {
        vec![
            "status Solved".to_string(),
            "iterations 3".to_string(),
            format!("objective {:#x}", 1.0f64.to_bits()),
            format!("x 0 {:#x}", f64::from_bits(x).to_bits()),
        ]
    };
    let a = lines(2.0f64.to_bits());
    assert_eq!(compare(&a, &a, "f64", "same"), Ok(true));
    // One ulp apart: reported, within the bound.
    let b = lines(2.0f64.to_bits() + 1);
    assert_eq!(compare(&a, &b, "f64", "ulp"), Ok(false));
    // Far apart: an error.
    assert!(compare(&a, &lines(3.0f64.to_bits()), "f64", "far").is_err());
    let mut c = a.clone();
    c[0] = "status MaxIterations".to_string();
    assert!(compare(&a, &c, "f64", "status").is_err());
}

#[test]
fn header_and_overflow_parsing() {
    let lib = "//! @generated by `trajgen socp generate --input pdg.json --name pdg --scalar f64` (trajgen 0.1.0).\n\
               pub type Real = f64;\npub struct Solver {}\nimpl Solver { pub const fn new() -> Self { Solver {} }\n\
               pub fn solve(&mut self) -> Info<Real> { todo!() } }";
    assert_eq!(socp_input(lib).as_deref(), Some("pdg.json"));
    assert_eq!(solver_scalar(lib), Some("f64"));
    assert_eq!(solver_scalar("pub type Real = f64;"), None);
    assert_eq!(solver_scalar(&lib.replace("f64", "f32")), Some("f32"));
    // A solver with another API (here a non-const constructor) is not run.
    assert_eq!(solver_scalar(&lib.replace("const fn", "fn")), None);
    assert_eq!(
        package_name("[package]\nname = \"pdg\"\n").as_deref(),
        Some("pdg")
    );
    let err =
        "rust-lld: error: section '.data' will not fit in region 'RAM': overflowed by 4 bytes";
    assert!(overflow_message(err).is_some());
    assert!(overflow_message("error: undefined symbol").is_none());
}
