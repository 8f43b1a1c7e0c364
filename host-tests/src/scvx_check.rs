//! Independent checks of an SCvx solution: the node controls propagated
//! through the nonlinear dynamics with a high-accuracy integrator.
//!
//! Each interval is integrated from its node state with the interpolated
//! controls (FOH or ZOH, as solved) by classical RK4 with many small steps,
//! independent of the solver's own discretization (different step count,
//! and the state equation only). Reported separately:
//! * the nodal defects `|x(t_{k+1}) - x_{k+1}|` (dynamic feasibility), and
//! * the worst path-constraint value between the nodes along the propagated
//!   continuous trajectory (not only at the nodes).

/// Result of [`propagate`].
#[derive(Clone, Debug, PartialEq)]
pub struct Propagation {
    /// Largest component of the nodal defects over all intervals.
    pub max_defect: f64,
    /// Largest path-constraint value (positive: violated) on the fine grid.
    pub max_path_violation: f64,
    /// Time within the horizon where it occurs.
    pub worst_time: f64,
    /// Propagated final state of the last interval.
    pub final_state: Vec<f64>,
    /// Largest increment of any of the given integral (CTCS) states over one
    /// interval of the fine propagation: the integral of the squared
    /// excess of its path constraints between the nodes.
    pub max_ctcs_increment: f64,
}

/// The trajectory to check, node-major.
#[derive(Clone, Copy, Debug)]
pub struct Trajectory<'a> {
    /// State dimension.
    pub nx: usize,
    /// Control dimension.
    pub nu: usize,
    /// States (`nodes * nx`).
    pub x: &'a [f64],
    /// Controls (`nodes * nu`).
    pub u: &'a [f64],
    /// Dilation per interval.
    pub s: &'a [f64],
    /// First-order hold (else zero-order hold).
    pub foh: bool,
}

/// Propagates every interval with `steps` RK4 steps; `dynamics(x, u, s, f)`
/// is the dilated dynamics, `path(x, u)` the worst path-constraint value
/// (positive when violated).
pub fn propagate(
    traj: &Trajectory<'_>,
    steps: usize,
    dynamics: impl Fn(&[f64], &[f64], f64, &mut [f64]),
    path: impl Fn(&[f64], &[f64]) -> f64,
) -> Propagation {
    propagate_with_ctcs(traj, steps, &[], dynamics, path)
}

/// As [`propagate`], also measuring the increments of the integral
/// (CTCS) states at the indices `ctcs`.
pub fn propagate_with_ctcs(
    traj: &Trajectory<'_>,
    steps: usize,
    ctcs: &[usize],
    dynamics: impl Fn(&[f64], &[f64], f64, &mut [f64]),
    path: impl Fn(&[f64], &[f64]) -> f64,
) -> Propagation {
    let (nx, nu) = (traj.nx, traj.nu);
    let intervals = traj.s.len();
    let dtau = 1.0 / intervals as f64;
    let h = dtau / steps as f64;
    let mut max_defect: f64 = 0.0;
    let mut worst = f64::NEG_INFINITY;
    let mut worst_time = 0.0;
    let mut final_state = vec![0.0; nx];
    let mut max_ctcs_increment: f64 = 0.0;
    let mut time = 0.0;
    let mut u = vec![0.0; nu];
    let control = |k: usize, sigma: f64, u: &mut [f64]| {
        let (lm, lp) = if traj.foh {
            (1.0 - sigma, sigma)
        } else {
            (1.0, 0.0)
        };
        let (a, b) = (
            &traj.u[k * nu..(k + 1) * nu],
            &traj.u[(k + 1) * nu..(k + 2) * nu],
        );
        for ((uj, &a), &b) in u.iter_mut().zip(a).zip(b) {
            *uj = lm * a + lp * b;
        }
    };
    for k in 0..intervals {
        let s = traj.s[k];
        let mut x = traj.x[k * nx..(k + 1) * nx].to_vec();
        let (mut k1, mut k2, mut k3, mut k4) =
            (vec![0.0; nx], vec![0.0; nx], vec![0.0; nx], vec![0.0; nx]);
        let mut tmp = vec![0.0; nx];
        for step in 0..steps {
            let sig0 = step as f64 / steps as f64;
            let dsig = 1.0 / steps as f64;
            control(k, sig0, &mut u);
            let g = path(&x, &u);
            if g > worst {
                worst = g;
                worst_time = time;
            }
            dynamics(&x, &u, s, &mut k1);
            control(k, sig0 + 0.5 * dsig, &mut u);
            for i in 0..nx {
                tmp[i] = x[i] + 0.5 * h * k1[i];
            }
            dynamics(&tmp, &u, s, &mut k2);
            for i in 0..nx {
                tmp[i] = x[i] + 0.5 * h * k2[i];
            }
            dynamics(&tmp, &u, s, &mut k3);
            control(k, sig0 + dsig, &mut u);
            for i in 0..nx {
                tmp[i] = x[i] + h * k3[i];
            }
            dynamics(&tmp, &u, s, &mut k4);
            for i in 0..nx {
                x[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
            }
            time += h * s;
        }
        let next = &traj.x[(k + 1) * nx..(k + 2) * nx];
        for i in 0..nx {
            max_defect = max_defect.max((x[i] - next[i]).abs());
        }
        for &i in ctcs {
            max_ctcs_increment = max_ctcs_increment.max(x[i] - traj.x[k * nx + i]);
        }
        control(k, 1.0, &mut u);
        let g = path(&x, &u);
        if g > worst {
            worst = g;
            worst_time = time;
        }
        final_state = x;
    }
    Propagation {
        max_defect,
        max_path_violation: worst,
        worst_time,
        final_state,
        max_ctcs_increment,
    }
}

/// Worst violation of the boxes `lower <= x <= upper` over the components
/// in `which` (`None` bounds are inactive).
pub fn box_violation(
    x: &[f64],
    lower: &[Option<f64>],
    upper: &[Option<f64>],
    which: std::ops::Range<usize>,
) -> f64 {
    let mut worst = f64::NEG_INFINITY;
    for i in which {
        if let Some(lo) = lower[i] {
            worst = worst.max(lo - x[i]);
        }
        if let Some(hi) = upper[i] {
            worst = worst.max(x[i] - hi);
        }
    }
    worst
}

/// Runs `f` on a thread with a stack large enough for a generated `Solver`
/// (its storage is one struct, about a megabyte for the race).
pub fn big_stack<T: Send + 'static>(f: impl FnOnce() -> T + Send + 'static) -> T {
    std::thread::Builder::new()
        .stack_size(64 << 20)
        .spawn(f)
        .expect("spawn the solver thread")
        .join()
        .expect("the solver thread panicked")
}

/// An SCvx observer that prints one line per iteration to standard error
/// (shown by `cargo test -- --nocapture`) and keeps the records.
#[derive(Default)]
pub struct IterationLog(pub Vec<solver_core::scvx::IterationRecord<f64>>);

impl solver_core::scvx::Observer<f64> for IterationLog {
    fn on_iteration(&mut self, r: &solver_core::scvx::IterationRecord<f64>) {
        eprintln!(
            "{:3} tf {:9.5} step {:9.2e} vc {:9.2e} defect {:9.2e} w {:6.3} rho {:6.3} {:?} {}",
            r.iteration,
            r.final_time,
            r.step,
            r.virtual_control,
            r.defect,
            r.weight,
            r.ratio,
            r.conic_status,
            r.conic_iterations
        );
        self.0.push(*r);
    }
}
