//! Monte Carlo verification campaigns: one problem solved for many
//! randomized initial states, final states or parameters, in parallel.
//!
//! A [`Perturbation`] names what is drawn (`initial`, `initial.BLOCK`,
//! `final.BLOCK`, `param.NAME`) and the half-width of the uniform draw
//! around the nominal value. Sample `i` of a campaign with seed `S` draws
//! from its own generator seeded with [`sample_seed`]`(S, i)`, so any sample
//! replays alone from that seed. [`run`] solves the samples on a rayon pool
//! (one solver per worker), keeps a 32-byte [`Outcome`] per sample and the
//! failures, and reduces them into a [`Report`]: convergence rate,
//! iteration and time percentiles, worst cases.

use crate::families::SplitMix64;
use codegen::problem::lower::Model;
use indicatif::{ProgressBar, ProgressStyle};
use rayon::prelude::*;
use std::ops::Range;
use std::sync::Mutex;

/// What a perturbation changes.
#[derive(Clone, Debug, PartialEq)]
pub enum Target {
    /// Fixed initial state components in the range.
    Initial(Range<usize>),
    /// Fixed final state components in the range.
    Final(Range<usize>),
    /// Entries of a parameter (its index, all of its flat entries).
    Param(usize),
}

/// A uniform perturbation of half-width `half_width` of one target.
#[derive(Clone, Debug, PartialEq)]
pub struct Perturbation {
    /// What is perturbed.
    pub target: Target,
    /// Half-width of the uniform draw (absolute, in the target's units).
    pub half_width: f64,
}

impl Perturbation {
    /// Parses `TARGET=WIDTH` against the model: `initial`, `final`,
    /// `initial.BLOCK`, `final.BLOCK` (a state block) or `param.NAME`.
    ///
    /// # Errors
    /// A message naming the unknown target or the malformed width.
    pub fn parse(spec: &str, model: &Model) -> Result<Self, String> {
        let (target, width) = spec
            .split_once('=')
            .ok_or_else(|| format!("perturbation `{spec}`: expected TARGET=WIDTH"))?;
        let half_width: f64 = width
            .trim()
            .parse()
            .map_err(|_| format!("perturbation `{spec}`: `{width}` is not a number"))?;
        if !half_width.is_finite() || half_width < 0.0 {
            return Err(format!(
                "perturbation `{spec}`: the width must be finite and nonnegative"
            ));
        }
        let (kind, name) = match target.trim().split_once('.') {
            Some((k, n)) => (k, Some(n)),
            None => (target.trim(), None),
        };
        let block = |name: Option<&str>| -> Result<Range<usize>, String> {
            match name {
                None => Ok(0..model.nx),
                Some(n) => model
                    .states
                    .iter()
                    .find(|b| b.name == n)
                    .map(|b| b.offset..b.offset + b.len)
                    .ok_or_else(|| {
                        let names: Vec<&str> =
                            model.states.iter().map(|b| b.name.as_str()).collect();
                        format!(
                            "perturbation `{spec}`: no state `{n}` in `{}` (states: {})",
                            model.name,
                            names.join(", ")
                        )
                    }),
            }
        };
        let target = match kind {
            "initial" => Target::Initial(block(name)?),
            "final" => Target::Final(block(name)?),
            "param" => {
                let n = name.unwrap_or("");
                let index = model
                    .params
                    .iter()
                    .position(|p| p.name == n)
                    .ok_or_else(|| {
                        format!(
                            "perturbation `{spec}`: no parameter `{n}` in `{}`",
                            model.name
                        )
                    })?;
                Target::Param(index)
            }
            other => {
                return Err(format!(
                    "perturbation `{spec}`: unknown target `{other}` (initial, final, initial.STATE, final.STATE, param.NAME)"
                ));
            }
        };
        Ok(Perturbation { target, half_width })
    }
}

/// The data of one sample.
#[derive(Clone, Debug, PartialEq)]
pub struct Draw {
    /// Initial state values (free components as nominal).
    pub initial: Vec<f64>,
    /// Final state values.
    pub final_: Vec<f64>,
    /// Parameter values, flat per parameter.
    pub params: Vec<Vec<f64>>,
}

/// The generator seed of sample `index` of a campaign seeded with `seed`.
pub fn sample_seed(seed: u64, index: u64) -> u64 {
    let mut g = SplitMix64::new(seed ^ index.wrapping_mul(0xD6E8_FEB8_6659_FD93));
    g.next_u64()
}

/// The nominal data of the model (its boundary values and parameter defaults).
pub fn nominal(model: &Model) -> Draw {
    Draw {
        initial: model.initial.iter().map(|v| v.unwrap_or(0.0)).collect(),
        final_: model.final_.iter().map(|v| v.unwrap_or(0.0)).collect(),
        params: model.params.iter().map(|p| p.default.clone()).collect(),
    }
}

/// Draws the sample with generator seed `seed`: each perturbed entry moves
/// uniformly within its half-width. Only fixed boundary components move.
pub fn draw(model: &Model, perturbations: &[Perturbation], seed: u64) -> Draw {
    let mut d = nominal(model);
    let mut g = SplitMix64::new(seed);
    for p in perturbations {
        let w = p.half_width;
        match &p.target {
            Target::Initial(r) => {
                for i in r.clone() {
                    if model.initial.get(i).is_some_and(Option::is_some) {
                        d.initial[i] += g.range(-w, w);
                    }
                }
            }
            Target::Final(r) => {
                for i in r.clone() {
                    if model.final_.get(i).is_some_and(Option::is_some) {
                        d.final_[i] += g.range(-w, w);
                    }
                }
            }
            Target::Param(k) => {
                if let Some(v) = d.params.get_mut(*k) {
                    for e in v.iter_mut() {
                        *e += g.range(-w, w);
                    }
                }
            }
        }
    }
    d
}

/// The result of one sample.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Outcome {
    /// Generator seed of the sample (replay with it).
    pub seed: u64,
    /// SCvx status.
    pub status: &'static str,
    /// SCvx iterations.
    pub iterations: u32,
    /// Solve time, seconds.
    pub time_s: f64,
    /// Final time of the trajectory.
    pub final_time: f64,
}

impl Outcome {
    /// True when the solve converged.
    pub fn converged(&self) -> bool {
        self.status == "Converged"
    }
}

/// Quantiles of a sample.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Percentiles {
    /// Median.
    pub p50: f64,
    /// 90th percentile.
    pub p90: f64,
    /// 99th percentile.
    pub p99: f64,
    /// Largest.
    pub max: f64,
}

impl Percentiles {
    /// Nearest-rank percentiles of `v` (zeros when empty).
    pub fn of(mut v: Vec<f64>) -> Self {
        if v.is_empty() {
            return Percentiles::default();
        }
        v.sort_by(f64::total_cmp);
        let rank = |q: f64| {
            let k = (q * v.len() as f64).ceil() as usize;
            v[k.clamp(1, v.len()) - 1]
        };
        Percentiles {
            p50: rank(0.5),
            p90: rank(0.9),
            p99: rank(0.99),
            max: v[v.len() - 1],
        }
    }
}

/// The summary of a campaign.
#[derive(Clone, Debug)]
pub struct Report {
    /// Samples solved.
    pub samples: usize,
    /// Samples that converged.
    pub converged: usize,
    /// Iterations over all samples.
    pub iterations: Percentiles,
    /// Solve times over all samples, seconds.
    pub time_s: Percentiles,
    /// Final times of the converged samples.
    pub final_time: Percentiles,
    /// The sample with the most iterations.
    pub worst_iterations: Option<Outcome>,
    /// The slowest sample.
    pub worst_time: Option<Outcome>,
    /// Every sample that did not converge.
    pub failures: Vec<Outcome>,
    /// Wall time of the whole campaign, seconds.
    pub wall_s: f64,
    /// Worker threads.
    pub threads: usize,
}

impl Report {
    /// Fraction of converged samples.
    pub fn rate(&self) -> f64 {
        if self.samples == 0 {
            0.0
        } else {
            self.converged as f64 / self.samples as f64
        }
    }

    /// The report as JSON.
    pub fn json(&self, problem: &str, seed: u64) -> serde_json::Value {
        let pct = |p: &Percentiles| serde_json::json!({"p50": p.p50, "p90": p.p90, "p99": p.p99, "max": p.max});
        let out = |o: &Outcome| serde_json::json!({"seed": o.seed, "status": o.status, "iterations": o.iterations, "time_s": o.time_s, "final_time": o.final_time});
        serde_json::json!({
            "problem": problem,
            "seed": seed,
            "samples": self.samples,
            "converged": self.converged,
            "convergence_rate": self.rate(),
            "iterations": pct(&self.iterations),
            "time_s": pct(&self.time_s),
            "final_time": pct(&self.final_time),
            "worst_iterations": self.worst_iterations.as_ref().map(out),
            "worst_time": self.worst_time.as_ref().map(out),
            "failures": self.failures.iter().map(out).collect::<Vec<_>>(),
            "wall_s": self.wall_s,
            "threads": self.threads,
        })
    }

    /// The report as text; `replay` is the command prefix that replays a
    /// seed.
    pub fn text(&self, replay: &str) -> String {
        use std::fmt::Write;
        let mut s = String::new();
        let _ = writeln!(
            s,
            "samples            {} on {} threads in {:.2} s",
            self.samples, self.threads, self.wall_s
        );
        let _ = writeln!(
            s,
            "converged          {} ({:.2}%)",
            self.converged,
            100.0 * self.rate()
        );
        let i = &self.iterations;
        let _ = writeln!(
            s,
            "iterations         p50 {:.0}  p90 {:.0}  p99 {:.0}  max {:.0}",
            i.p50, i.p90, i.p99, i.max
        );
        let t = &self.time_s;
        let _ = writeln!(
            s,
            "solve time [ms]    p50 {:.2}  p90 {:.2}  p99 {:.2}  max {:.2}",
            t.p50 * 1e3,
            t.p90 * 1e3,
            t.p99 * 1e3,
            t.max * 1e3
        );
        let f = &self.final_time;
        let _ = writeln!(
            s,
            "final time [s]     p50 {:.4}  p90 {:.4}  p99 {:.4}  max {:.4} (converged samples)",
            f.p50, f.p90, f.p99, f.max
        );
        if let Some(w) = &self.worst_iterations {
            let _ = writeln!(
                s,
                "most iterations    {} ({}, seed {})",
                w.iterations, w.status, w.seed
            );
        }
        if let Some(w) = &self.worst_time {
            let _ = writeln!(
                s,
                "slowest            {:.2} ms ({}, seed {})",
                w.time_s * 1e3,
                w.status,
                w.seed
            );
        }
        if self.failures.is_empty() {
            let _ = writeln!(s, "failures           none");
        } else {
            let _ = writeln!(s, "failures           {}", self.failures.len());
            for o in self.failures.iter().take(20) {
                let _ = writeln!(
                    s,
                    "  {} after {} iterations: {replay} {}",
                    o.status, o.iterations, o.seed
                );
            }
            if self.failures.len() > 20 {
                let _ = writeln!(s, "  ... {} more (see --json)", self.failures.len() - 20);
            }
        }
        s
    }
}

/// Solves `samples` samples on `threads` workers (all cores when zero):
/// `init` makes one solver per worker, `solve(solver, seed)` solves the
/// sample with generator seed `seed`. Shows a progress bar unless `quiet`
/// (and only on a terminal).
///
/// # Errors
/// A message when the thread pool cannot be started.
pub fn run<S, I, F>(
    samples: usize,
    seed: u64,
    threads: usize,
    quiet: bool,
    init: I,
    solve: F,
) -> Result<Report, String>
where
    I: Fn() -> S + Sync + Send,
    F: Fn(&mut S, u64) -> Outcome + Sync + Send,
{
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .stack_size(64 << 20)
        .build()
        .map_err(|e| format!("cannot start the worker threads: {e}"))?;
    let bar = if quiet {
        ProgressBar::hidden()
    } else {
        let b = ProgressBar::new(samples as u64);
        if let Ok(style) = ProgressStyle::with_template(
            "{elapsed_precise} [{bar:40}] {pos}/{len} samples, {per_sec}, eta {eta}",
        ) {
            b.set_style(style.progress_chars("=> "));
        }
        b
    };
    let start = std::time::Instant::now();
    let outcomes: Mutex<Vec<Outcome>> = Mutex::new(Vec::with_capacity(samples));
    pool.install(|| {
        (0..samples as u64)
            .into_par_iter()
            .for_each_init(&init, |solver, i| {
                let o = solve(solver, sample_seed(seed, i));
                if let Ok(mut v) = outcomes.lock() {
                    v.push(o);
                }
                bar.inc(1);
            });
    });
    bar.finish_and_clear();
    let wall_s = start.elapsed().as_secs_f64();
    let outcomes = outcomes.into_inner().map_err(|e| e.to_string())?;
    Ok(reduce(&outcomes, wall_s, pool.current_num_threads()))
}

/// Reduces the outcomes of a campaign.
pub fn reduce(outcomes: &[Outcome], wall_s: f64, threads: usize) -> Report {
    let mut failures: Vec<Outcome> = outcomes
        .iter()
        .filter(|o| !o.converged())
        .copied()
        .collect();
    failures.sort_by_key(|o| o.seed);
    let worst_iterations = outcomes
        .iter()
        .max_by(|a, b| a.iterations.cmp(&b.iterations).then(b.seed.cmp(&a.seed)))
        .copied();
    let worst_time = outcomes
        .iter()
        .max_by(|a, b| a.time_s.total_cmp(&b.time_s))
        .copied();
    Report {
        samples: outcomes.len(),
        converged: outcomes.len() - failures.len(),
        iterations: Percentiles::of(outcomes.iter().map(|o| f64::from(o.iterations)).collect()),
        time_s: Percentiles::of(outcomes.iter().map(|o| o.time_s).collect()),
        final_time: Percentiles::of(
            outcomes
                .iter()
                .filter(|o| o.converged())
                .map(|o| o.final_time)
                .collect(),
        ),
        worst_iterations,
        worst_time,
        failures,
        wall_s,
        threads,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nearest_rank_percentiles() {
        let p = Percentiles::of((1..=100).map(f64::from).rev().collect());
        assert_eq!((p.p50, p.p90, p.p99, p.max), (50.0, 90.0, 99.0, 100.0));
        let one = Percentiles::of(vec![7.0]);
        assert_eq!((one.p50, one.p99, one.max), (7.0, 7.0, 7.0));
    }

    #[test]
    fn sample_seeds_differ_and_repeat() {
        let a: Vec<u64> = (0..1000).map(|i| sample_seed(42, i)).collect();
        let mut b = a.clone();
        b.sort_unstable();
        b.dedup();
        assert_eq!(b.len(), a.len());
        assert_eq!(sample_seed(42, 17), a[17]);
        assert_ne!(sample_seed(43, 17), a[17]);
    }

    #[test]
    fn reduce_counts_failures_and_worst_cases() {
        let o = |seed, status, iterations, time_s| Outcome {
            seed,
            status,
            iterations,
            time_s,
            final_time: 1.0,
        };
        let r = reduce(
            &[
                o(1, "Converged", 5, 0.010),
                o(2, "IterationLimit", 50, 0.020),
                o(3, "Converged", 7, 0.030),
            ],
            0.1,
            2,
        );
        assert_eq!((r.samples, r.converged), (3, 2));
        assert_eq!(r.failures.len(), 1);
        assert_eq!(r.failures[0].seed, 2);
        assert_eq!(r.worst_iterations.map(|w| w.seed), Some(2));
        assert_eq!(r.worst_time.map(|w| w.seed), Some(3));
        assert!((r.rate() - 2.0 / 3.0).abs() < 1e-15);
    }
}
