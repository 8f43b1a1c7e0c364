//! `trajgen`: the generator's command-line tool.
//!
//! ```text
//! trajgen new NAME                      scaffold NAME.traj from a template
//! trajgen check FILE                    sizes, constraint classes, layout; writes nothing
//! trajgen generate FILE --out DIR       a standalone no_std crate with its README
//! trajgen solve FILE                    solve on the host through the solver-core runtime
//! trajgen campaign PROBLEM --samples K  Monte Carlo campaign (registry name or FILE)
//! trajgen socp solve|generate|regenerate
//! trajgen mpc generate --input FILE --out DIR
//! ```
//!
//! Exit codes: 0 on success, 1 when a solve, a verification or a campaign
//! does not succeed, 2 on bad input (a malformed or inconsistent problem
//! file, bad arguments).

use clap::{Parser, Subcommand};
use codegen::problem::emit::Real;
use host_tests::campaign::{self, Outcome, Perturbation};
use host_tests::registry;
use host_tests::tool::host::HostProblem;
use host_tests::tool::table::LiveTable;
use host_tests::tool::{PROPAGATION_STEPS, Solved, propagate_solution, readme};
use solver_core::scvx::{Hold, Status};
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::Instant;

/// Embedded trajectory optimization with code generation.
#[derive(Parser, Debug)]
#[command(name = "trajgen", version)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Write a new problem file NAME.traj from a template.
    New {
        /// Problem name (a Rust identifier).
        name: String,
        /// File to write (default: NAME.traj); never overwritten.
        #[arg(long)]
        out: Option<PathBuf>,
        /// Print the file instead of writing it.
        #[arg(long, conflicts_with = "out")]
        stdout: bool,
    },
    /// Parse and check a problem file: sizes, convexity class of each
    /// constraint, state and control layout, subproblem and KKT sizes.
    /// Writes nothing.
    Check {
        /// Problem file (`.traj`).
        file: PathBuf,
    },
    /// Generate a standalone `#![no_std]` crate (Cargo.toml, README.md,
    /// src/) from a problem file.
    Generate {
        /// Problem file (`.traj`).
        file: PathBuf,
        /// Output crate directory (created or overwritten).
        #[arg(long)]
        out: PathBuf,
        /// Emit `Real = f32` (overrides the `scalar` setting).
        #[arg(long)]
        f32: bool,
    },
    /// Solve a problem file on the host with the solver-core SCvx runtime
    /// (layout and KKT pattern computed as the generator would, model
    /// evaluated by the interpreter); prints the live table and a summary.
    Solve {
        /// Problem file (`.traj`).
        file: PathBuf,
        /// No table, no summary text.
        #[arg(long)]
        quiet: bool,
        /// Print the machine-readable summary as the last line.
        #[arg(long)]
        json: bool,
        /// Write the pictures (SVG) into this directory.
        #[arg(long)]
        out: Option<PathBuf>,
    },
    /// Solve a problem file on the host runtime and check it in lockstep
    /// against the reference solver (its own integrator, subproblem
    /// assembly and Clarabel): every iteration's discretization and
    /// subproblem solution, then an independent reference solve.
    Verify {
        /// Problem file (`.traj`).
        file: PathBuf,
        /// Compare at most this many iterations in lockstep.
        #[arg(long)]
        iterations: Option<usize>,
        /// No table, no text.
        #[arg(long)]
        quiet: bool,
        /// Print the verdict as one JSON object (last line).
        #[arg(long)]
        json: bool,
    },
    /// Monte Carlo campaign: solve PROBLEM for randomized boundary values
    /// or parameters on all cores. PROBLEM is a registered generated crate
    /// (its compiled solver is used) or a problem file (host runtime).
    Campaign {
        /// A registered problem name or a `.traj` file.
        problem: String,
        /// Number of samples.
        #[arg(long, default_value_t = 100)]
        samples: usize,
        /// TARGET=WIDTH: uniform half-width around the nominal value of
        /// `initial`, `final`, `initial.STATE`, `final.STATE` or
        /// `param.NAME` (host runtime only); repeat for several.
        #[arg(long, default_value = "initial=0.1")]
        perturb: Vec<String>,
        /// Campaign seed.
        #[arg(long, default_value_t = 1)]
        seed: u64,
        /// Solve only the sample with this generator seed (from a failure
        /// report), with the live table.
        #[arg(long)]
        replay: Option<u64>,
        /// Worker threads (0: all cores).
        #[arg(long, default_value_t = 0)]
        threads: usize,
        /// Smallest convergence rate that succeeds (exit code 1 below it).
        #[arg(long, default_value_t = 1.0)]
        min_rate: f64,
        /// Use the host runtime even for a registered problem.
        #[arg(long)]
        host: bool,
        /// No progress bar.
        #[arg(long)]
        quiet: bool,
        /// Print the report as one JSON object.
        #[arg(long)]
        json: bool,
    },
    /// Conic programs in standard form (JSON): solve or generate a crate.
    #[command(subcommand)]
    Socp(codegen::socp::cli::SocpCommand),
    /// Linear MPC problems: generate a Riccati interior-point crate.
    #[command(subcommand)]
    Mpc(codegen::mpc::cli::MpcCommand),
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    match cli.command {
        Command::New { name, out, stdout } => new(&name, out, stdout),
        Command::Check { file } => check(&file),
        Command::Generate { file, out, f32 } => generate(&file, &out, f32),
        Command::Solve {
            file,
            quiet,
            json,
            out,
        } => solve(&file, quiet, json, out.as_deref()),
        Command::Verify {
            file,
            iterations,
            quiet,
            json,
        } => verify(&file, iterations, quiet, json),
        Command::Campaign {
            problem,
            samples,
            perturb,
            seed,
            replay,
            threads,
            min_rate,
            host,
            quiet,
            json,
        } => {
            let mut replay_hint = format!("trajgen campaign {problem}");
            for p in &perturb {
                replay_hint.push_str(&format!(" --perturb {p}"));
            }
            if host {
                replay_hint.push_str(" --host");
            }
            replay_hint.push_str(" --replay");
            let opts = CampaignOptions {
                replay_hint,
                samples,
                perturb,
                seed,
                replay,
                threads,
                min_rate,
                host,
                quiet,
                json,
            };
            run_campaign(&problem, &opts)
        }
        Command::Socp(cmd) => codegen::socp::cli::run(cmd),
        Command::Mpc(cmd) => codegen::mpc::cli::run(cmd),
    }
}

fn usage_error(msg: impl std::fmt::Display) -> ExitCode {
    let msg = msg.to_string();
    if msg.ends_with('\n') {
        eprint!("{msg}");
    } else {
        eprintln!("error: {msg}");
    }
    ExitCode::from(2)
}

fn new(name: &str, out: Option<PathBuf>, stdout: bool) -> ExitCode {
    if syn_ident(name).is_err() {
        return usage_error(format!("`{name}` is not a valid identifier"));
    }
    let text = codegen::problem::cli::skeleton(name);
    if stdout {
        print!("{text}");
        return ExitCode::SUCCESS;
    }
    let path = out.unwrap_or_else(|| PathBuf::from(format!("{name}.traj")));
    let file = std::fs::OpenOptions::new()
        .write(true)
        .create_new(true)
        .open(&path);
    match file.and_then(|mut f| std::io::Write::write_all(&mut f, text.as_bytes())) {
        Ok(()) => {
            println!("wrote {}", path.display());
            println!(
                "next: trajgen check {0}; trajgen solve {0}; trajgen generate {0} --out {name}",
                path.display()
            );
            ExitCode::SUCCESS
        }
        Err(e) => usage_error(format!("{}: {e}", path.display())),
    }
}

/// A Rust identifier that is not a keyword.
fn syn_ident(name: &str) -> Result<(), ()> {
    let mut chars = name.chars();
    let first_ok = chars
        .next()
        .is_some_and(|c| c.is_ascii_alphabetic() || c == '_');
    let rest_ok = chars.all(|c| c.is_ascii_alphanumeric() || c == '_');
    const KEYWORDS: &[&str] = &[
        "as", "break", "const", "continue", "crate", "else", "enum", "extern", "false", "fn",
        "for", "if", "impl", "in", "let", "loop", "match", "mod", "move", "mut", "pub", "ref",
        "return", "self", "Self", "static", "struct", "super", "trait", "true", "type", "unsafe",
        "use", "where", "while", "async", "await", "dyn", "_",
    ];
    if first_ok && rest_ok && !KEYWORDS.contains(&name) {
        Ok(())
    } else {
        Err(())
    }
}

fn check(file: &Path) -> ExitCode {
    let spec = match codegen::problem::parse_file(file) {
        Ok(s) => s,
        Err(e) => return usage_error(e.to_string()),
    };
    let model = codegen::problem::lower::lower(&spec);
    print!("{}", codegen::problem::cli::summary(&model));
    match HostProblem::from_model(model) {
        Ok(p) => {
            let d = p.structure.dims;
            let c = p.structure.analysis.dims();
            println!(
                "  subproblem: {} variables, {} equalities, {} cone rows ({} nonnegative, {} second-order cones), {} virtual buffers",
                d.n, d.p, d.m, d.l, d.num_soc, d.buffers
            );
            println!(
                "  KKT: dimension {}, {} nonzeros, {} factor nonzeros, {} multiply-adds per factorization",
                c.n + c.p + c.m,
                c.nnz_kkt,
                c.nnz_l,
                p.structure.analysis.factor_multiply_adds()
            );
            println!(
                "  generated solver storage: {} bytes in f64 ({} in f32), no heap",
                readme::solver_storage_bytes(&p, 8),
                readme::solver_storage_bytes(&p, 4)
            );
            ExitCode::SUCCESS
        }
        Err(e) => usage_error(format!("{}: {e}", file.display())),
    }
}

fn generate(file: &Path, out: &Path, f32: bool) -> ExitCode {
    let real = if f32 { Real::F32 } else { Real::F64 };
    if let Err(msg) = codegen::problem::cli::generate(file, out, real) {
        return usage_error(msg);
    }
    // the model parsed above; a crate outside generated/ gets its own
    // dependency path and workspace
    let problem = match HostProblem::from_file(file) {
        Ok(p) => p,
        Err(e) => return usage_error(e),
    };
    if let Err(e) = standalone_manifest(out) {
        return usage_error(format!("{}: {e}", out.display()));
    }
    let single = f32 || problem.model.settings.single_precision;
    let source = file
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    let text = readme::crate_readme(&problem, &source, single);
    let readme_path = out.join("README.md");
    if let Err(e) = std::fs::write(&readme_path, text) {
        return usage_error(format!("{}: {e}", readme_path.display()));
    }
    println!(
        "wrote crate `{}` to {} (Cargo.toml, README.md, src/lib.rs, src/model.rs, src/solver.rs)",
        problem.model.name,
        out.display()
    );
    ExitCode::SUCCESS
}

/// Points the `solver-core` dependency of a crate written outside
/// `generated/` at this workspace's copy and makes the crate its own
/// workspace, so it builds where it was written.
fn standalone_manifest(out: &Path) -> Result<(), String> {
    let root = registry::workspace_root();
    let generated = root
        .join("generated")
        .canonicalize()
        .map_err(|e| e.to_string())?;
    let dir = out.canonicalize().map_err(|e| e.to_string())?;
    if dir.parent() == Some(generated.as_path()) {
        return Ok(());
    }
    let core = root.join("solver-core");
    let rel = codegen::socp::relative_path(&dir, &core)?;
    let manifest = dir.join("Cargo.toml");
    let text = std::fs::read_to_string(&manifest).map_err(|e| e.to_string())?;
    let text = text.replace(
        "path = \"../../solver-core\"",
        &format!("path = \"{}\"", rel.replace('\\', "/")),
    );
    let text = format!(
        "{text}\n# built on its own, not as a member of an enclosing workspace\n[workspace]\n"
    );
    std::fs::write(&manifest, text).map_err(|e| e.to_string())
}

fn solve(file: &Path, quiet: bool, json: bool, out: Option<&Path>) -> ExitCode {
    let problem = match HostProblem::from_file(file) {
        Ok(p) => p,
        Err(e) => return usage_error(e),
    };
    let m = &problem.model;
    if !quiet {
        println!(
            "{} (host runtime): {} states, {} controls, {} nodes; heap storage {} floats",
            m.name,
            m.nx,
            m.nu,
            m.settings.nodes,
            problem.initial_state().floats()
        );
    }
    let mut state = problem.initial_state();
    let mut table = LiveTable::new(quiet);
    table.header();
    let start = Instant::now();
    let summary = problem.solve(&mut state, &mut table);
    let solve_time = start.elapsed().as_secs_f64();
    let foh = problem.settings.hold == Hold::Foh;
    let (prop, solution) = propagate_solution(
        m,
        Solved {
            x: &state.x,
            u: &state.u,
            s: &state.s,
            foh,
        },
        &table.rows,
        |x, u, s, f| problem.dynamics(&problem.params, x, u, s, f),
    );
    let converged = summary.status == Status::Converged;
    let violation = prop.max_path_violation.max(0.0);
    let (disc, sub) = table.phase_totals();
    if !quiet {
        println!();
        println!("status                  {}", summary.status.as_str());
        println!("iterations              {}", summary.iterations);
        println!("objective               {:.6}", summary.objective);
        println!("final time              {:.6} s", summary.final_time);
        println!(
            "solve time              {:.3} ms (host runtime, interpreted model; discretize {:.1} ms, subproblems {:.1} ms)",
            solve_time * 1e3,
            disc * 1e3,
            sub * 1e3
        );
        println!(
            "max virtual control     {:.3e}",
            summary.max_virtual_control
        );
        println!(
            "nodal defect, propagated {:.3e} ({} RK4 steps per interval)",
            prop.max_defect, PROPAGATION_STEPS
        );
        println!(
            "worst continuous-time violation of the path constraints {:.3e}",
            violation
        );
    }
    let mut pictures = Vec::new();
    if let Some(dir) = out {
        match host_tests::plots::write_all(&solution, dir) {
            Ok(figs) => {
                if !quiet {
                    println!("pictures                {}", dir.display());
                }
                pictures = figs.iter().map(|f| f.path.display().to_string()).collect();
            }
            Err(e) => eprintln!("error: pictures: {e}"),
        }
    }
    if json {
        println!(
            "{}",
            serde_json::json!({
                "problem": m.name,
                "runtime": "host",
                "status": summary.status.as_str(),
                "converged": converged,
                "iterations": summary.iterations,
                "objective": summary.objective,
                "final_time": summary.final_time,
                "solve_time_s": solve_time,
                "discretize_time_s": disc,
                "subproblem_time_s": sub,
                "max_virtual_control": summary.max_virtual_control,
                "max_continuous_violation": violation,
                "max_nodal_defect": prop.max_defect,
                "pictures": pictures,
            })
        );
    }
    if converged {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    }
}

fn verify(file: &Path, limit: Option<usize>, quiet: bool, json: bool) -> ExitCode {
    use host_tests::reference::lockstep::Capture;
    use host_tests::tool::verify::{self, Tee};
    let problem = match HostProblem::from_file(file) {
        Ok(p) => p,
        Err(e) => return usage_error(e),
    };
    let mut state = problem.initial_state();
    let mut table = LiveTable::new(quiet);
    table.header();
    let mut capture = Capture::default();
    let summary = problem.solve(&mut state, &mut Tee(&mut table, &mut capture));
    let solved = verify::Solved {
        status: summary.status.as_str(),
        iterations: summary.iterations,
        objective: summary.objective,
        trajectory: host_tests::reference::Trajectory {
            x: state.x.clone(),
            u: state.u.clone(),
            s: state.s.clone(),
        },
    };
    let verdict = problem
        .structure
        .layout
        .with_layout(|lay| verify::verify(file, lay, &capture, solved, limit));
    let verdict = match verdict {
        Ok(v) => v,
        Err(e) => return usage_error(e),
    };
    if !quiet {
        println!();
        println!(
            "ours (host runtime)     {} after {} iterations, objective {:.10e}",
            summary.status.as_str(),
            summary.iterations,
            summary.objective
        );
        print!("{}", verdict.text());
    }
    if json {
        println!("{}", verdict.json());
    }
    if verdict.passed {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    }
}

struct CampaignOptions {
    /// The command that replays a sample, up to its seed.
    replay_hint: String,
    samples: usize,
    perturb: Vec<String>,
    seed: u64,
    replay: Option<u64>,
    threads: usize,
    min_rate: f64,
    host: bool,
    quiet: bool,
    json: bool,
}

/// Runs a campaign over the compiled solver of a registered crate.
macro_rules! registered_campaign {
    ($name:literal, $krate:ident, $ctx:ident) => {
        if $ctx.name == $name {
            return Some(registered::<$krate::solver::Solver>(
                &$ctx,
                |s| s.reset_guess(),
                |s, d| {
                    type R = $krate::model::Real;
                    let mut x0 = [0.0 as R; $krate::model::NX];
                    let mut xf = [0.0 as R; $krate::model::NX];
                    for (t, v) in x0.iter_mut().zip(&d.initial) {
                        *t = *v as R;
                    }
                    for (t, v) in xf.iter_mut().zip(&d.final_) {
                        *t = *v as R;
                    }
                    s.set_initial_state(&x0);
                    s.set_final_state(&xf);
                },
                |s, table| {
                    let r = s.solve(table);
                    (r.status.as_str(), r.iterations, f64::from(r.final_time))
                },
                || Box::new($krate::solver::Solver::new()),
            ));
        }
    };
}

/// What a campaign over a registered crate needs.
struct Ctx<'a> {
    name: &'a str,
    model: &'a codegen::problem::lower::Model,
    perturbations: &'a [Perturbation],
    opts: &'a CampaignOptions,
}

/// Dispatches to the registered crate named `ctx.name`.
fn registered_dispatch(ctx: Ctx<'_>) -> Option<ExitCode> {
    host_tests::for_each_problem!(registered_campaign, ctx);
    None
}

/// The observer the solve closures take: the live table on replay, else
/// none.
enum Watch {
    Table(LiveTable),
    Quiet,
}

impl solver_core::scvx::Observer<f64> for Watch {
    fn on_iteration(&mut self, r: &solver_core::scvx::IterationRecord<f64>) {
        if let Watch::Table(t) = self {
            t.on_iteration(r);
        }
    }
    fn on_phase(&mut self, p: solver_core::scvx::Phase) {
        if let Watch::Table(t) = self {
            t.on_phase(p);
        }
    }
}

impl solver_core::scvx::Observer<f32> for Watch {
    fn on_iteration(&mut self, r: &solver_core::scvx::IterationRecord<f32>) {
        if let Watch::Table(t) = self {
            let r64 = solver_core::scvx::IterationRecord {
                iteration: r.iteration,
                objective: f64::from(r.objective),
                final_time: f64::from(r.final_time),
                step: f64::from(r.step),
                virtual_control: f64::from(r.virtual_control),
                virtual_buffer: f64::from(r.virtual_buffer),
                defect: f64::from(r.defect),
                weight: f64::from(r.weight),
                ratio: f64::from(r.ratio),
                conic_status: r.conic_status,
                conic_iterations: r.conic_iterations,
            };
            t.on_iteration(&r64);
        }
    }
    fn on_phase(&mut self, p: solver_core::scvx::Phase) {
        if let Watch::Table(t) = self {
            t.on_phase(p);
        }
    }
}

fn registered<S: Send>(
    ctx: &Ctx<'_>,
    reset: impl Fn(&mut S) + Sync + Send,
    set: impl Fn(&mut S, &campaign::Draw) + Sync + Send,
    solve: impl Fn(&mut S, &mut Watch) -> (&'static str, usize, f64) + Sync + Send,
    init: impl Fn() -> Box<S> + Sync + Send,
) -> ExitCode {
    if ctx
        .perturbations
        .iter()
        .any(|p| matches!(p.target, campaign::Target::Param(_)))
    {
        return usage_error(format!(
            "`{}`: parameter perturbations need the host runtime (add --host)",
            ctx.name
        ));
    }
    let one = |s: &mut S, seed: u64, watch: &mut Watch| {
        let d = campaign::draw(ctx.model, ctx.perturbations, seed);
        set(s, &d);
        reset(s);
        let t = Instant::now();
        let (status, iterations, final_time) = solve(s, watch);
        Outcome {
            seed,
            status,
            iterations: u32::try_from(iterations).unwrap_or(u32::MAX),
            time_s: t.elapsed().as_secs_f64(),
            final_time,
        }
    };
    let init = &init;
    finish_campaign(
        ctx.name,
        ctx.opts,
        |seed| {
            let mut s = init();
            let table = LiveTable::new(false);
            table.header();
            let mut w = Watch::Table(table);
            one(&mut s, seed, &mut w)
        },
        init,
        |s, seed| one(s, seed, &mut Watch::Quiet),
    )
}

/// Runs or replays a campaign and prints the report.
fn finish_campaign<S>(
    name: &str,
    opts: &CampaignOptions,
    replay: impl FnOnce(u64) -> Outcome + Send,
    init: impl Fn() -> S + Sync + Send,
    solve: impl Fn(&mut S, u64) -> Outcome + Sync + Send,
) -> ExitCode {
    if let Some(seed) = opts.replay {
        // the compiled solvers hold their storage inline: give them room
        let o = std::thread::scope(|sc| {
            std::thread::Builder::new()
                .stack_size(256 << 20)
                .spawn_scoped(sc, move || replay(seed))
                .map(|h| h.join())
        });
        let Ok(Ok(o)) = o else {
            return usage_error("the replay thread failed");
        };
        println!();
        println!(
            "sample seed {}: {} after {} iterations, {:.2} ms, final time {:.6}",
            o.seed,
            o.status,
            o.iterations,
            o.time_s * 1e3,
            o.final_time
        );
        return if o.converged() {
            ExitCode::SUCCESS
        } else {
            ExitCode::from(1)
        };
    }
    if opts.samples == 0 {
        return usage_error("--samples must be at least 1");
    }
    let report = match campaign::run(
        opts.samples,
        opts.seed,
        opts.threads,
        opts.quiet,
        init,
        solve,
    ) {
        Ok(r) => r,
        Err(e) => return usage_error(e),
    };
    if opts.json {
        println!("{}", report.json(name, opts.seed));
    } else {
        println!("campaign {name}: perturbations {}", opts.perturb.join(", "));
        print!("{}", report.text(&opts.replay_hint));
    }
    if report.rate() >= opts.min_rate {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    }
}

fn run_campaign(problem: &str, opts: &CampaignOptions) -> ExitCode {
    let as_file = Path::new(problem);
    let registered_name = if registry::PROBLEM_NAMES.contains(&problem) {
        Some(problem.to_string())
    } else {
        None
    };
    let file = match &registered_name {
        Some(n) => registry::source_path(n),
        None => as_file.to_path_buf(),
    };
    if registered_name.is_none() && !file.is_file() {
        return usage_error(format!(
            "`{problem}` is neither a problem file nor a registered problem ({})",
            registry::PROBLEM_NAMES.join(", ")
        ));
    }
    let host = match HostProblem::from_file(&file) {
        Ok(p) => p,
        Err(e) => return usage_error(e),
    };
    let mut perturbations = Vec::new();
    for spec in &opts.perturb {
        match Perturbation::parse(spec, &host.model) {
            Ok(p) => perturbations.push(p),
            Err(e) => return usage_error(e),
        }
    }
    if let (Some(name), false) = (&registered_name, opts.host) {
        let ctx = Ctx {
            name,
            model: &host.model,
            perturbations: &perturbations,
            opts,
        };
        if let Some(code) = registered_dispatch(ctx) {
            return code;
        }
    }
    let name = host.model.name.clone();
    let one = |state: &mut host_tests::tool::host::HostState, seed: u64, watch: &mut Watch| {
        let d = campaign::draw(&host.model, &perturbations, seed);
        *state = host.initial_state();
        state.initial.clone_from(&d.initial);
        state.final_.clone_from(&d.final_);
        let nx = host.nx();
        let nn = host.nodes();
        for i in 0..nx {
            if host.model.initial[i].is_some() {
                state.x[i] = d.initial[i];
            }
            if host.model.final_[i].is_some() && nn > 0 {
                state.x[(nn - 1) * nx + i] = d.final_[i];
            }
        }
        let t = Instant::now();
        let r = host.solve_with_params(&d.params, state, watch);
        Outcome {
            seed,
            status: r.status.as_str(),
            iterations: u32::try_from(r.iterations).unwrap_or(u32::MAX),
            time_s: t.elapsed().as_secs_f64(),
            final_time: r.final_time,
        }
    };
    finish_campaign(
        &name,
        opts,
        |seed| {
            let mut s = host.initial_state();
            let table = LiveTable::new(false);
            table.header();
            one(&mut s, seed, &mut Watch::Table(table))
        },
        || host.initial_state(),
        |s, seed| one(s, seed, &mut Watch::Quiet),
    )
}
