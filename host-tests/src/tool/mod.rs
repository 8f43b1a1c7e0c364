//! What the `trajgen` tool and the main job share: the host SCvx runtime,
//! the live iteration table, the README of a generated crate and the
//! propagated solution the pictures draw.

pub mod host;
pub mod readme;
pub mod table;
pub mod verify;

use crate::plots::{Block, IterationPoint, Sample, Solution};
use crate::scvx_check::{Propagation, Trajectory, box_violation, propagate};
use codegen::problem::lower::{Model, StateKind};
use std::cell::RefCell;

/// RK4 steps per interval of the propagation that checks a solution.
pub const PROPAGATION_STEPS: usize = 2000;

/// Samples kept per interval for the pictures.
const SAMPLES_PER_INTERVAL: usize = 50;

/// A solved trajectory: nodes, dilations and the parameter values used.
#[derive(Clone, Copy, Debug)]
pub struct Solved<'a> {
    /// States, node-major.
    pub x: &'a [f64],
    /// Controls, node-major.
    pub u: &'a [f64],
    /// Dilation per interval.
    pub s: &'a [f64],
    /// First-order hold.
    pub foh: bool,
}

/// Worst violation of the state boxes (states before the CTCS integrals)
/// and the control boxes of `model`.
pub fn path_violation(model: &Model, x: &[f64], u: &[f64]) -> f64 {
    let first_ctcs = model.ctcs.iter().map(|c| c.1).min().unwrap_or(model.nx);
    let xs = box_violation(x, &model.state_lower, &model.state_upper, 0..first_ctcs);
    let us = box_violation(u, &model.control_lower, &model.control_upper, 0..model.nu);
    xs.max(us)
}

/// Worst violation of the path constraints folded into the CTCS states of
/// `model`: each such state integrates `sum max(0, g)^2` over its group, so
/// the square root of its undilated rate is the 2-norm of the group's
/// violations (the violation itself for a group of one constraint, zero
/// where every constraint holds). `rate(x, u, f)` writes the undilated
/// dynamics into `f`.
pub fn ctcs_violation(
    model: &Model,
    x: &[f64],
    u: &[f64],
    rate: impl Fn(&[f64], &[f64], &mut [f64]),
    scratch: &mut [f64],
) -> f64 {
    if model.ctcs.is_empty() {
        return 0.0;
    }
    rate(x, u, scratch);
    model
        .ctcs
        .iter()
        .filter_map(|&(_, i)| scratch.get(i))
        .fold(0.0, |m: f64, &r| m.max(r.max(0.0).sqrt()))
}

/// Propagates the solution with [`PROPAGATION_STEPS`] RK4 steps per interval
/// of `dynamics(x, u, s, f)` and collects what the pictures show; `rows` are
/// the iterations of the solve.
pub fn propagate_solution(
    model: &Model,
    sol: Solved<'_>,
    rows: &[table::Row],
    dynamics: impl Fn(&[f64], &[f64], f64, &mut [f64]),
) -> (Propagation, Solution) {
    let (nx, nu) = (model.nx, model.nu);
    let traj = Trajectory {
        nx,
        nu,
        x: sol.x,
        u: sol.u,
        s: sol.s,
        foh: sol.foh,
    };
    // the path closure sees the substeps in order: `steps` per interval,
    // then the interval's end
    let seen: RefCell<Vec<Sample>> = RefCell::new(Vec::new());
    let counter = RefCell::new(0usize);
    let keep_every = (PROPAGATION_STEPS / SAMPLES_PER_INTERVAL).max(1);
    let dynamics = &dynamics;
    let rates = RefCell::new(vec![0.0; nx]);
    let prop = propagate(&traj, PROPAGATION_STEPS, dynamics, |x, u| {
        let g = path_violation(model, x, u).max(ctcs_violation(
            model,
            x,
            u,
            |x, u, f| dynamics(x, u, 1.0, f),
            &mut rates.borrow_mut(),
        ));
        let mut c = counter.borrow_mut();
        let within = *c % (PROPAGATION_STEPS + 1);
        if within.is_multiple_of(keep_every) || within == PROPAGATION_STEPS {
            seen.borrow_mut().push(Sample {
                t: 0.0,
                x: x.to_vec(),
                u: u.to_vec(),
                violation: g,
            });
        }
        *c += 1;
        g
    });
    let mut samples = Vec::new();
    let mut t0 = 0.0;
    let per = PROPAGATION_STEPS.div_ceil(keep_every) + 1;
    let seen = seen.into_inner();
    for (k, &s) in sol.s.iter().enumerate() {
        let dt = s / sol.s.len() as f64;
        for (j, mut sample) in seen.iter().skip(k * per).take(per).cloned().enumerate() {
            let sigma = if j + 1 == per {
                1.0
            } else {
                (j * keep_every) as f64 / PROPAGATION_STEPS as f64
            };
            sample.t = t0 + sigma * dt;
            samples.push(sample);
        }
        t0 += dt;
    }
    let mut t = vec![0.0];
    for &s in sol.s {
        let last = t.last().copied().unwrap_or(0.0);
        t.push(last + s / sol.s.len() as f64);
    }
    let block = |b: &codegen::problem::lower::Block| Block {
        name: b.name.clone(),
        range: b.offset..b.offset + b.len,
    };
    let pos = model
        .states
        .iter()
        .find(|b| matches!(b.name.as_str(), "r" | "p" | "pos" | "position"))
        .map_or(model.nx.min(3), |b| b.len);
    let markers = model
        .params
        .iter()
        .filter(|p| p.array.is_some_and(|n| n > 0) && p.shape.len() == pos)
        .map(|p| {
            let pts = p.default.chunks(pos).map(<[f64]>::to_vec).collect();
            (p.name.clone(), pts)
        })
        .collect();
    let solution = Solution {
        name: model.name.clone(),
        nx,
        nu,
        x: sol.x.to_vec(),
        u: sol.u.to_vec(),
        t,
        states: model
            .states
            .iter()
            .filter(|b| b.kind == StateKind::User)
            .map(block)
            .collect(),
        controls: model.controls.iter().map(block).collect(),
        state_lower: model.state_lower.clone(),
        state_upper: model.state_upper.clone(),
        control_lower: model.control_lower.clone(),
        control_upper: model.control_upper.clone(),
        markers,
        samples,
        iterations: rows
            .iter()
            .map(|r| IterationPoint {
                iteration: r.record.iteration,
                objective: r.record.objective,
                step: r.record.step,
                virtual_control: r.record.virtual_control,
                virtual_buffer: r.record.virtual_buffer,
                defect: r.record.defect,
            })
            .collect(),
    };
    (prop, solution)
}
