//! Writes problem-family instances as conic JSON files (the format of
//! `codegen/src/socp/FORMAT.md`).
//!
//! ```text
//! families --list
//! families NAME [--out FILE]       (default FILE: NAME.json)
//! ```

use std::process::ExitCode;

use host_tests::families;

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
    if let Err(e) = std::fs::write(&out, problem.to_json_string()) {
        eprintln!("error: cannot write {out}: {e}");
        return ExitCode::from(1);
    }
    println!(
        "wrote {out}: n = {}, m = {}, p = {}",
        problem.n, problem.m, problem.p
    );
    ExitCode::SUCCESS
}
