//! Writes problem-family instances as conic JSON files.
//!
//! ```text
//! families --list
//! families NAME [--out FILE]       (default FILE: NAME.json)
//! ```

use std::process::ExitCode;

use codegen::socp::{Csc, SocpProblem};
use host_tests::families;
use serde_json::{Value, json};

fn csc_json(m: &Csc) -> Value {
    json!({ "colptr": m.colptr, "rowval": m.rowval, "nzval": m.nzval })
}

fn problem_json(p: &SocpProblem) -> String {
    let mut v = json!({
        "n": p.n, "m": p.m, "p": p.p, "l": p.l, "q": p.q,
        "c": p.c, "A": csc_json(&p.a), "b": p.b, "G": csc_json(&p.g), "h": p.h,
    });
    if let (Some(pu), Some(obj)) = (&p.p_upper, v.as_object_mut()) {
        obj.insert("P".to_string(), csc_json(pu));
    }
    let mut s = serde_json::to_string(&v).unwrap_or_default();
    s.push('\n');
    s
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if args.is_empty() || args[0] == "--list" || args[0] == "--help" {
        println!("instances (name, n, m, p):");
        for (name, p) in families::all() {
            println!("  {name:14} {:5} {:5} {:5}", p.n, p.m, p.p);
        }
        println!("usage: families NAME [--out FILE]");
        return ExitCode::SUCCESS;
    }
    let name = &args[0];
    let out = match args.iter().position(|a| a == "--out") {
        Some(i) => match args.get(i + 1) {
            Some(path) => path.clone(),
            None => {
                eprintln!("error: --out needs a file name");
                return ExitCode::from(2);
            }
        },
        None => format!("{name}.json"),
    };
    let Some(problem) = families::by_name(name) else {
        eprintln!("error: unknown instance `{name}` (see --list)");
        return ExitCode::from(2);
    };
    if let Err(e) = std::fs::write(&out, problem_json(&problem)) {
        eprintln!("error: cannot write {out}: {e}");
        return ExitCode::from(1);
    }
    println!(
        "wrote {out}: n = {}, m = {}, p = {}",
        problem.n, problem.m, problem.p
    );
    ExitCode::SUCCESS
}
