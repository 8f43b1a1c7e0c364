//! The interior-point loop.

use super::boxqp;
use super::dynamics::{Dense, Dynamics};
use super::riccati::{Riccati, WeightShape};
use super::slacks::{Slacks, shift};
use super::{Info, Lanes, Model, Settings, Status, mul_rows, norm_inf, norm_inf_vec};
use crate::float::Float;

/// The solver of one model with `H` stages (`H = N - 1` inputs), holding
/// the runtime data, the iterate and all workspace in fixed-size arrays
/// (usable in a `static`; about `(2 NX^2 + 2 NU NX + 2 NU^2 + 29 NX + 25 NU) H`
/// scalars). `D` forms the products with `A` and `B` ([`Dense`] from the
/// model's arrays, or a generated implementation for a fixed model).
#[derive(Clone, Debug)]
pub struct Solver<T, const NX: usize, const NU: usize, const H: usize, D = Dense<T, NX, NU>> {
    model: Model<T, NX, NU>,
    dynamics: D,
    weights: WeightShape,
    /// The factor of the initial point's system (it depends on the model
    /// only), valid while `start_factored`.
    start: Riccati<T, NX, NU, H>,
    start_factored: bool,
    /// The iterate is the solution of the last solve (it ended `Solved`).
    has_solution: bool,
    settings: Settings<T>,
    x0: [T; NX],
    /// `A x_0`, fixed during a solve.
    ax0: [T; NX],
    q_lin: [[T; NX]; H],
    r_lin: [[T; NU]; H],
    c: [[T; NX]; H],
    x: [[T; NX]; H],
    u: [[T; NU]; H],
    lam: [[T; NX]; H],
    xs: Slacks<T, NX, H>,
    us: Slacks<T, NU, H>,
    kkt: Riccati<T, NX, NU, H>,
    e: [[T; NX]; H],
    rdx: [[T; NX]; H],
    rdu: [[T; NU]; H],
    dx: [[T; NX]; H],
    du: [[T; NU]; H],
    gx: [[T; NX]; H],
    gu: [[T; NU]; H],
    sx: [[T; NX]; H],
    su: [[T; NU]; H],
    sl: [[T; NX]; H],
    /// Predicted change of the cost-to-go gradient at `x_{k+1}` (entry
    /// `k`) while a polish predicts input bounds.
    shift: [[T; NX]; H],
    /// The iterate while a polish runs.
    kept_x: [[T; NX]; H],
    kept_u: [[T; NU]; H],
    kept_lam: [[T; NX]; H],
}

/// Norms of the residual terms at one iterate.
struct Residuals<T> {
    primal: T,
    primal_scale: T,
    dual: T,
    dual_scale: T,
    /// `max(1, |q|, |Px|)`, the dual scale without the multiplier terms.
    dual_scale_px: T,
    /// `|A_eq'nu + G'z|` (the dual residual without `Px + q`).
    multiplier_terms: T,
    /// `b'nu` with `nu = -lambda` (dynamics rows written `x_{k+1} - A x_k
    /// - B u_k = c_k`).
    b_nu: T,
    objective: T,
}

impl<T: Float, const NX: usize, const NU: usize, const H: usize> Solver<T, NX, NU, H> {
    /// A solver for `model` with zero runtime data (`x_0 = 0`, `q_k = 0`,
    /// `r_k = 0`, `c_k = 0`) and the dense products ([`Dense`]).
    pub const fn new(model: Model<T, NX, NU>, settings: Settings<T>) -> Self {
        Self::with_dynamics(model, settings, Dense::ZERO)
    }
}

impl<T: Float, const NX: usize, const NU: usize, const H: usize, D: Dynamics<T, NX, NU>>
    Solver<T, NX, NU, H, D>
{
    /// A solver for `model` whose products with `A` and `B` are formed by
    /// `dynamics`, with zero runtime data.
    pub const fn with_dynamics(
        model: Model<T, NX, NU>,
        settings: Settings<T>,
        dynamics: D,
    ) -> Self {
        Solver {
            model,
            dynamics,
            weights: WeightShape::DENSE,
            start: Riccati::ZERO,
            start_factored: false,
            has_solution: false,
            settings,
            x0: [T::ZERO; NX],
            ax0: [T::ZERO; NX],
            q_lin: [[T::ZERO; NX]; H],
            r_lin: [[T::ZERO; NU]; H],
            c: [[T::ZERO; NX]; H],
            x: [[T::ZERO; NX]; H],
            u: [[T::ZERO; NU]; H],
            lam: [[T::ZERO; NX]; H],
            xs: Slacks::ZERO,
            us: Slacks::ZERO,
            kkt: Riccati::ZERO,
            e: [[T::ZERO; NX]; H],
            rdx: [[T::ZERO; NX]; H],
            rdu: [[T::ZERO; NU]; H],
            dx: [[T::ZERO; NX]; H],
            du: [[T::ZERO; NU]; H],
            gx: [[T::ZERO; NX]; H],
            gu: [[T::ZERO; NU]; H],
            sx: [[T::ZERO; NX]; H],
            su: [[T::ZERO; NU]; H],
            sl: [[T::ZERO; NX]; H],
            shift: [[T::ZERO; NX]; H],
            kept_x: [[T::ZERO; NX]; H],
            kept_u: [[T::ZERO; NU]; H],
            kept_lam: [[T::ZERO; NX]; H],
        }
    }

    /// The model (dynamics, weights, bounds), replaceable between solves.
    pub fn model_mut(&mut self) -> &mut Model<T, NX, NU> {
        self.start_factored = false;
        self.has_solution = false;
        &mut self.model
    }

    /// The model.
    pub fn model(&self) -> &Model<T, NX, NU> {
        &self.model
    }

    /// The settings.
    pub fn settings_mut(&mut self) -> &mut Settings<T> {
        &mut self.settings
    }

    /// The measured state `x_0`.
    pub fn x0_mut(&mut self) -> &mut [T; NX] {
        &mut self.x0
    }

    /// Linear state costs: entry `k` is `q_{k+1}`, the cost of `x_{k+1}`.
    pub fn q_lin_mut(&mut self) -> &mut [[T; NX]; H] {
        &mut self.q_lin
    }

    /// Linear input costs: entry `k` is `r_k`, the cost of `u_k`.
    pub fn r_lin_mut(&mut self) -> &mut [[T; NU]; H] {
        &mut self.r_lin
    }

    /// Affine dynamics terms: entry `k` is `c_k` of `x_{k+1} = A x_k + B u_k
    /// + c_k`.
    pub fn affine_mut(&mut self) -> &mut [[T; NX]; H] {
        &mut self.c
    }

    /// Sets the data of a tracking step: the measured state `x_0` and the
    /// linear state costs `q_{k+1} = -Q_{k+1} ref[k]` (`Q_terminal` for the
    /// last), so the objective is `sum 1/2 (x_k - ref)'Q_k(x_k - ref)` up to
    /// a constant. The input costs and affine terms are left as they are.
    pub fn set_tracking(&mut self, x0: &[T; NX], reference: &[[T; NX]; H]) {
        self.x0 = *x0;
        for (k, (q, r)) in self.q_lin.iter_mut().zip(reference).enumerate() {
            let w = if k + 1 == H {
                &self.model.q_terminal
            } else {
                &self.model.q
            };
            let qr = mul_rows(w, r);
            for (dst, v) in q.iter_mut().zip(&qr) {
                *dst = -*v;
            }
        }
    }

    /// States `x_1..x_H` of the last solve (entry `k` is `x_{k+1}`).
    pub fn states(&self) -> &[[T; NX]; H] {
        &self.x
    }

    /// Inputs `u_0..u_{H-1}` of the last solve.
    pub fn inputs(&self) -> &[[T; NU]; H] {
        &self.u
    }

    /// Costates: entry `k` is the multiplier of the dynamics row
    /// `A x_k + B u_k + c_k - x_{k+1} = 0` in the Lagrangian
    /// `J + sum lambda_{k+1}'(A x_k + B u_k + c_k - x_{k+1}) + ...`.
    pub fn costates(&self) -> &[[T; NX]; H] {
        &self.lam
    }

    /// Multipliers of the upper and lower state bounds (zero where absent).
    pub fn state_bound_multipliers(&self) -> (&[[T; NX]; H], &[[T; NX]; H]) {
        (&self.xs.zu, &self.xs.zl)
    }

    /// Multipliers of the upper and lower input bounds (zero where absent).
    pub fn input_bound_multipliers(&self) -> (&[[T; NU]; H], &[[T; NU]; H]) {
        (&self.us.zu, &self.us.zl)
    }

    /// The first input `u_0` of the last solve (zero without a stage).
    pub fn first_input(&self) -> [T; NU] {
        self.u.first().copied().unwrap_or([T::ZERO; NU])
    }

    fn data_is_valid(&self) -> bool {
        let s = &self.settings;
        H > 0
            && self.model.is_valid()
            && self.x0.iter().all(|v| v.is_finite())
            && [&self.q_lin[..], &self.c[..]]
                .iter()
                .all(|m| m.iter().all(|row| row.iter().all(|v| v.is_finite())))
            && self
                .r_lin
                .iter()
                .all(|row| row.iter().all(|v| v.is_finite()))
            && s.max_step_fraction > T::ZERO
            && !(s.max_step_fraction > T::ONE)
            && [
                s.tol_feas,
                s.tol_gap_abs,
                s.tol_gap_rel,
                s.tol_infeas,
                s.min_step,
                s.warm_start_floor,
                s.polish_mu,
            ]
            .iter()
            .all(|t| t.is_finite() && !(*t < T::ZERO))
    }

    /// Solves the problem for the current model, data and settings.
    ///
    /// The iterate starts from the solution of the equality-constrained
    /// problem with `1/2 |s|^2` added for every bound row, its slacks and
    /// multipliers shifted into the positive orthant. Every iteration
    /// factors one Riccati recursion and solves it twice.
    ///
    /// From the first iterate whose mean complementarity is at most
    /// [`Settings::polish_mu`] on, an iteration first tries the polished
    /// point: the active bounds (`s < z`) held as equalities, the others
    /// dropped, found by up to [`Settings::polish_rounds`] Newton steps
    /// that move bounds with a negative multiplier out of the active set
    /// and violated ones into it, the input bounds from the first changed
    /// stage on predicted by a rollout of the stages' box-constrained
    /// input problems (each step counted as an iteration). The
    /// polished point is returned only when it meets the stopping rules
    /// below; else the iterate is restored, and the next try waits for a
    /// 100 times lower complementarity.
    ///
    /// Stops [`Status::Solved`] when the primal residual relative to
    /// `max(1, |b|, |bounds|, |x|, |u|)` and the dual residual relative to
    /// `max(1, |q|, |Px|, |A'nu + G'z|)` are at most `tol_feas` and the
    /// complementarity `s'z` is at most `tol_gap_abs` or `tol_gap_rel
    /// max(1, |J|)`. Stops [`Status::PrimalInfeasible`] when the primal
    /// residual is above tolerance and the multipliers `(nu, z)` form a
    /// certificate: `b'nu + h'z < 0` and `|A'nu + G'z| <= tol_infeas
    /// |b'nu + h'z|`.
    pub fn solve(&mut self) -> Info<T> {
        self.solve_from(false)
    }

    /// As [`Solver::solve`], starting from the last solution shifted one
    /// stage (stage `k + 1` becomes stage `k`, the last stage is kept): the
    /// start of a receding-horizon step whose `x_0` is the last `x_1`. The
    /// slacks are recomputed from the shifted primal point, then slacks
    /// and multipliers of the present bounds are raised to at least
    /// [`Settings::warm_start_floor`]. Without a last solution that ended
    /// [`Status::Solved`] (or after [`Solver::model_mut`]) this is
    /// [`Solver::solve`].
    pub fn solve_shifted(&mut self) -> Info<T> {
        self.solve_from(self.has_solution)
    }

    fn solve_from(&mut self, shifted: bool) -> Info<T> {
        let info = self.run(shifted);
        self.has_solution = info.status == Status::Solved;
        info
    }

    fn run(&mut self, shifted: bool) -> Info<T> {
        if !self.data_is_valid() {
            self.x = [[T::ZERO; NX]; H];
            self.u = [[T::ZERO; NU]; H];
            self.lam = [[T::ZERO; NX]; H];
            return Info::invalid();
        }
        if !self.dynamics.prepare(&self.model) {
            self.x = [[T::ZERO; NX]; H];
            self.u = [[T::ZERO; NU]; H];
            self.lam = [[T::ZERO; NX]; H];
            return Info::invalid();
        }
        self.weights = WeightShape::of(&self.model);
        self.xs.set_bounds(&self.model.x_bounds);
        self.us.set_bounds(&self.model.u_bounds);
        let m = H * (self.model.x_bounds.count() + self.model.u_bounds.count());
        let mut info = Info {
            status: Status::MaxIterations,
            iterations: 0,
            objective: T::ZERO,
            res_primal: T::ZERO,
            res_dual: T::ZERO,
            gap: T::ZERO,
        };
        self.ax0 = self.dynamics.a_x(&self.x0);
        if shifted {
            self.shift_start();
        } else if !self.initialize() {
            info.status = Status::NumericalError;
            return info;
        }
        let st = self.settings;
        let f = st.max_step_fraction;
        let bounds_norm =
            bound_values_norm(&self.model.x_bounds).max(bound_values_norm(&self.model.u_bounds));
        let data_norm = T::ONE
            .max(bounds_norm)
            .max(norm_inf(&self.c))
            .max(norm_inf_vec(&self.ax0));
        let q_norm = norm_inf(&self.q_lin).max(norm_inf(&self.r_lin));
        let mut polish_below = st.polish_mu;
        // factorizations of failed polishes, counted as iterations
        let mut factored = 0;
        for iteration in 0..=st.max_iter {
            let (measured, r, hz) = self.measure(data_norm, q_norm, iteration + factored);
            info = measured;
            if info.status != Status::MaxIterations {
                return info;
            }
            let gap = info.gap;
            let mu = if m > 0 {
                gap / T::from_usize(m)
            } else {
                T::ZERO
            };
            let taken = iteration + factored;
            if m > 0 && mu <= polish_below && taken < st.max_iter {
                let budget = st.polish_rounds.min(st.max_iter - taken);
                let (polished, rounds) = self.polish(data_norm, q_norm, taken, budget);
                if let Some(polished) = polished {
                    return polished;
                }
                factored += rounds;
                info.iterations = iteration + factored;
                polish_below = mu * T::from_f64(1e-2);
            }
            let primal_ok = info.res_primal <= st.tol_feas;
            let certificate = r.b_nu + hz;
            if !primal_ok
                && certificate < T::ZERO
                && r.multiplier_terms <= st.tol_infeas * (-certificate)
            {
                info.status = Status::PrimalInfeasible;
                return info;
            }
            if iteration + factored >= st.max_iter {
                return info;
            }
            self.xs.diagonal(&mut self.dx);
            self.us.diagonal(&mut self.du);
            if !self
                .kkt
                .factor(&self.model, &self.dynamics, &self.dx, &self.du)
            {
                info.status = Status::NumericalError;
                return info;
            }
            self.kkt.set_residual(&self.e);
            // predictor
            self.newton_step(T::ZERO, false);
            let a_aff = self.max_step(T::ONE);
            let sigma = if m > 0 && mu > T::ZERO {
                let mu_aff =
                    (self.xs.gap_after(a_aff) + self.us.gap_after(a_aff)) / T::from_usize(m);
                let ratio = (mu_aff / mu).max(T::ZERO).min(T::ONE);
                ratio * ratio * ratio
            } else {
                T::ZERO
            };
            // corrector
            self.newton_step(sigma * mu, true);
            // the fraction to the boundary approaches 1 as mu -> 0
            let f = f.max(T::ONE - mu);
            let alpha = (f * self.max_step(T::ONE / f)).min(T::ONE);
            if !(alpha >= st.min_step) {
                info.status = Status::NumericalError;
                return info;
            }
            self.take_step(alpha);
        }
        info
    }

    /// Residuals and measures of the current iterate: `Solved` when the
    /// stopping rules of [`Solver::solve`] hold, `NumericalError` on a
    /// non-finite measure, else `MaxIterations`; with the residual norms
    /// and the bound part of `h'z`.
    fn measure(&mut self, data_norm: T, q_norm: T, iteration: usize) -> (Info<T>, Residuals<T>, T) {
        let r = self.residuals(data_norm, q_norm);
        self.judge(r, iteration)
    }

    /// [`Solver::measure`] for the residual norms `r` of the current
    /// iterate.
    fn judge(&self, r: Residuals<T>, iteration: usize) -> (Info<T>, Residuals<T>, T) {
        let st = self.settings;
        let (gap_x, hz_x, s_x) = self.xs.measures();
        let (gap_u, hz_u, s_u) = self.us.measures();
        let gap = gap_x + gap_u;
        let primal_scale = r.primal_scale.max(s_x).max(s_u);
        let res_primal = r.primal / primal_scale;
        let res_dual = r.dual / r.dual_scale;
        let mut info = Info {
            status: Status::MaxIterations,
            iterations: iteration,
            objective: r.objective,
            res_primal,
            res_dual,
            gap,
        };
        if !(res_primal.is_finite() && res_dual.is_finite() && gap.is_finite()) {
            info.status = Status::NumericalError;
        } else if res_primal <= st.tol_feas
            && res_dual <= st.tol_feas
            && (gap <= st.tol_gap_abs || gap <= st.tol_gap_rel * T::ONE.max(r.objective.abs()))
        {
            info.status = Status::Solved;
        }
        (info, r, hz_x + hz_u)
    }

    /// Tries the solution of the equality-constrained problem whose
    /// active bounds hold as equalities, starting from the active set
    /// `s < z` of the iterate: each round is one Newton step with the
    /// active rows penalized by `rho = 100 / tol_feas`, the slacks of the
    /// active rows and the multipliers of the others set to zero, and the
    /// active multipliers taken from the dual residual (clipped at zero);
    /// the dual residual is measured against `max(1, |q|, |Px|)`.
    /// A round that does not meet the stopping rules updates the active
    /// set (rows with a negative multiplier leave it, violated rows enter
    /// it; the input bounds as [`Solver::predict_input_sides`] predicts)
    /// and the next round starts from its point; a round that surely fails
    /// (a violated inactive bound, or a point inside an active one) skips
    /// the full residuals. A round that leaves the active set unchanged is
    /// followed by one more with the same factor (iterative refinement);
    /// at most `budget` rounds. Returns the solved point, or restores the
    /// iterate and its residuals; and the rounds taken.
    fn polish(
        &mut self,
        data_norm: T,
        q_norm: T,
        iteration: usize,
        budget: usize,
    ) -> (Option<Info<T>>, usize) {
        let rho = T::from_f64(100.0) / self.settings.tol_feas.max(T::EPSILON);
        self.kept_x = self.x;
        self.kept_u = self.u;
        self.kept_lam = self.lam;
        self.xs.polish_start();
        self.us.polish_start();
        let mut rounds = 0;
        // the stages whose active set changed in the last round
        let mut changed = (None, None);
        let mut refined = false;
        for round in 1..=budget {
            rounds = round;
            self.xs
                .polish_terms(&self.x, &self.rdx, rho, &mut self.dx, &mut self.gx);
            self.us
                .polish_terms(&self.u, &self.rdu, rho, &mut self.du, &mut self.gu);
            let factored = if round == 1 {
                self.kkt
                    .factor(&self.model, &self.dynamics, &self.dx, &self.du)
            } else {
                self.kkt.refactor(
                    &self.model,
                    &self.dynamics,
                    &self.dx,
                    &self.du,
                    changed.0,
                    changed.1,
                )
            };
            if !factored {
                break;
            }
            self.kkt.set_residual(&self.e);
            self.solve_kkt();
            add_to(&mut self.x, &self.sx);
            add_to(&mut self.u, &self.su);
            add_to(&mut self.lam, &self.sl);
            let (violation_x, inside_x) = self.xs.polish_point(&self.x);
            let (violation_u, inside_u) = self.us.polish_point(&self.u);
            let violation = violation_x.max(violation_u);
            // The round cannot pass when it violates an inactive bound (its
            // slack is at most twice the primal scale) or lies inside an
            // active one by more than the rounding of the bound value
            // (the penalty then gives that row a multiplier below
            // -16 eps rho max(1, |bound|), with rho = 100 / tol_feas, far
            // beyond the dual tolerance). Its residuals are then those of
            // the linear system just solved: zero dynamics residuals and
            // the dual residual (the bound multipliers are zero), which the
            // next round starts from.
            let two_tol = (T::ONE + T::ONE) * self.settings.tol_feas;
            let fails = (violation > two_tol * data_norm
                && violation > two_tol * data_norm.max(norm_inf(&self.x)).max(norm_inf(&self.u)))
                || inside_x.max(inside_u) > T::from_f64(16.0) * T::EPSILON;
            if fails {
                self.e = [[T::ZERO; NX]; H];
                self.polish_dual();
                changed = (
                    self.xs.polish_multipliers(&self.x, &mut self.rdx),
                    self.us.polish_multipliers(&self.u, &mut self.rdu),
                );
                // the prediction holds the state bounds: not when they move
                if changed.1.is_some() && changed.0.is_none() {
                    changed.1 = self.predict_input_sides();
                }
                continue;
            }
            // the dual residual without bound multipliers gives the active
            // ones, which it then takes in
            let mut r = self.residuals(data_norm, q_norm);
            changed = (
                self.xs.polish_multipliers(&self.x, &mut self.rdx),
                self.us.polish_multipliers(&self.u, &mut self.rdu),
            );
            r.dual = norm_inf(&self.rdx).max(norm_inf(&self.rdu));
            // the multiplier terms left out of the scale: a stricter test
            r.dual_scale = r.dual_scale_px;
            let (mut info, _, _) = self.judge(r, iteration);
            if info.status == Status::Solved {
                info.iterations = iteration + round;
                return (Some(info), round);
            }
            if changed.1.is_some() && changed.0.is_none() {
                changed.1 = self.predict_input_sides();
            }
            if changed == (None, None) {
                // the same active set once more: a refinement step (no
                // new factorization) against the rounding left by `rho`
                if refined {
                    break;
                }
                refined = true;
            }
        }
        self.x = self.kept_x;
        self.u = self.kept_u;
        self.lam = self.kept_lam;
        self.xs.polish_restore();
        self.us.polish_restore();
        self.residuals(data_norm, q_norm);
        (None, rounds)
    }

    /// Replaces the input active sets that [`Slacks::polish_multipliers`]
    /// gave by a prediction from the round's factor, in two sweeps over
    /// the stage problems `g'd + 1/2 d'(R + B'P_{k+1}B)d` over the input
    /// box (`g` from the dual residual, the stage's state held).
    ///
    /// Backward, from the last changed stage: a changed stage whose
    /// unconstrained minimizer leaves the box and whose box minimizer keeps
    /// the bounds in its factor holds its inputs at the box minimizer, `held` away from the
    /// unconstrained one, which changes the cost-to-go gradient at `x_k`
    /// by `A'Z L' held`; the changes are carried to the earlier stages
    /// through the closed loop (`A'(I - P_{k+1}B Quu^{-1}B')`) and enter
    /// their gradients as `B'` times the change at `x_{k+1}`.
    ///
    /// Forward, from the first changed stage (stage 0 when the backward
    /// sweep changed a gradient): each stage's active set becomes the
    /// bounds active at its box minimizer, with `B'P_{k+1}A dx_k` of the
    /// predicted state change added to the gradient, then `dx_{k+1} = A
    /// dx_k + B d`.
    ///
    /// When the end of a saturated arc moves, the plain update adds every
    /// violated input of the stage where the arc now ends, though the
    /// coupling of the inputs keeps only some of them at the bound, and
    /// adds the slightly violated inputs of the stage before, which the
    /// new arc end then pulls back inside; a bound released at one stage
    /// moves the states that the next stages' bounds then hold. Returns
    /// the last stage whose input active set changed.
    fn predict_input_sides(&mut self) -> Option<usize> {
        let mut first = (0..H).find(|&k| self.us.stage_changed(k))?;
        let last = (0..H)
            .rev()
            .find(|&k| self.us.stage_changed(k))
            .unwrap_or(first);
        // backward: the gradient change at x_k that holding the inputs of
        // changed stages without bounds in their factor at their box
        // minimizer causes
        self.shift = [[T::ZERO; NX]; H];
        let mut lam = [T::ZERO; NX];
        let mut any = false;
        for k in (0..=last).rev() {
            self.shift[k] = lam;
            let mut back = if any {
                self.kkt.closed_loop_back(&self.dynamics, k, &lam)
            } else {
                [T::ZERO; NX]
            };
            if self.us.stage_changed(k) {
                let (b, mut g) = self.us.stage_problem(k, &self.u[k], &self.rdu[k]);
                for (gi, v) in g.iter_mut().zip(&self.dynamics.bt_x(&lam)) {
                    *gi += *v;
                }
                let unconstrained = self.kkt.input_step(k, &g);
                if !self.us.within(&self.u[k], &unconstrained) {
                    let m = self.kkt.input_hessian(k, &self.du[k]);
                    // the rows in the factor (the penalized ones) must stay
                    // held: their gain is zero, `held` is zero there
                    let solved = boxqp::solve(&m, &g, &b).filter(|(sides, _)| {
                        (0..NU)
                            .all(|i| self.du[k][i] == T::ZERO || sides.upper[i] || sides.lower[i])
                    });
                    if let Some((_, d)) = solved {
                        let mut held = d;
                        for ((h, v), di) in held.iter_mut().zip(&unconstrained).zip(&self.du[k]) {
                            *h = if *di == T::ZERO { *h - *v } else { T::ZERO };
                        }
                        for (bi, v) in back.iter_mut().zip(&self.kkt.held_input_gradient(
                            &self.dynamics,
                            k,
                            &held,
                        )) {
                            *bi += *v;
                        }
                        any = true;
                    }
                }
            }
            lam = back;
        }
        if any {
            first = 0;
        }
        let mut dx = [T::ZERO; NX];
        for k in first..H {
            let (b, mut g) = self.us.stage_problem(k, &self.u[k], &self.rdu[k]);
            if any {
                for (gi, v) in g.iter_mut().zip(&self.dynamics.bt_x(&self.shift[k])) {
                    *gi += *v;
                }
            }
            if k > first {
                for (gi, v) in g
                    .iter_mut()
                    .zip(&self.kkt.cross_term(&self.dynamics, k, &dx))
                {
                    *gi += *v;
                }
            }
            // a stage without bounds in its factor: its unconstrained
            // minimizer, kept when it stays within the box
            let mut d = [T::ZERO; NU];
            let free = self.us.stage_free(k) && {
                d = self.kkt.input_step(k, &g);
                self.us.within(&self.u[k], &d)
            };
            if !free {
                let m = self.kkt.input_hessian(k, &self.du[k]);
                let Some((sides, step)) = boxqp::solve(&m, &g, &b) else {
                    break;
                };
                self.us.set_stage_sides(k, &sides);
                d = step;
            }
            let mut next = self.dynamics.a_x(&dx);
            for (n, v) in next.iter_mut().zip(&self.dynamics.b_u(&d)) {
                *n += *v;
            }
            dx = next;
        }
        self.us.last_changed()
    }

    /// The equality-constrained least-squares start.
    fn initialize(&mut self) -> bool {
        let xb = self.model.x_bounds;
        let ub = self.model.u_bounds;
        // each present bound adds 1/2 (v - bound)^2: curvature 1, gradient -bound
        let start = |lin: T, upper: Option<T>, lower: Option<T>| {
            [upper, lower]
                .into_iter()
                .flatten()
                .fold((T::ZERO, lin), |(d, g), v| (d + T::ONE, g - v))
        };
        for k in 0..H {
            for i in 0..NX {
                (self.dx[k][i], self.gx[k][i]) = start(self.q_lin[k][i], xb.upper[i], xb.lower[i]);
            }
            for i in 0..NU {
                (self.du[k][i], self.gu[k][i]) = start(self.r_lin[k][i], ub.upper[i], ub.lower[i]);
            }
        }
        self.e = self.c;
        if let Some(e0) = self.e.first_mut() {
            for (e, v) in e0.iter_mut().zip(&self.ax0) {
                *e += *v;
            }
        }
        if !self.start_factored {
            if !self
                .start
                .factor(&self.model, &self.dynamics, &self.dx, &self.du)
            {
                return false;
            }
            self.start_factored = true;
        }
        self.start.set_residual(&self.e);
        self.start.solve(
            &self.model,
            &self.dynamics,
            &self.weights,
            &self.dx,
            &self.e,
            &self.gx,
            &self.gu,
            &mut self.x,
            &mut self.u,
            &mut self.lam,
        );
        let (sx, zx) = self.xs.min_raw(&self.x);
        let (su, zu) = self.us.min_raw(&self.u);
        let s_shift = shift(sx.min(su));
        let z_shift = shift(zx.min(zu));
        self.xs.init(&self.x, s_shift, z_shift);
        self.us.init(&self.u, s_shift, z_shift);
        true
    }

    /// The shifted start of [`Solver::solve_shifted`].
    fn shift_start(&mut self) {
        shift_stages(&mut self.x);
        shift_stages(&mut self.u);
        shift_stages(&mut self.lam);
        let floor = self.settings.warm_start_floor;
        self.xs.shift_start(&self.x, floor);
        self.us.shift_start(&self.u, floor);
    }

    /// Dynamics residuals `e`, dual residuals `rdx`, `rdu`, the bound
    /// residuals (inside the slacks) and their norms; `data_norm` is
    /// `max(1, |b|, |bounds|)` and `q_norm` is `|q|`, both fixed during a
    /// solve.
    fn residuals(&mut self, data_norm: T, q_norm: T) -> Residuals<T> {
        let model = &self.model;
        let mut primal = Lanes::new();
        let mut b_nu = Lanes::<T, NX>::new();
        let mut prev = self.x0;
        for k in 0..H {
            let mut e = self.dynamics.a_x(&prev);
            let bu = self.dynamics.b_u(&self.u[k]);
            for (((ei, v), ci), xi) in e.iter_mut().zip(&bu).zip(&self.c[k]).zip(&self.x[k]) {
                *ei += *v + *ci - *xi;
            }
            primal.max_abs(&e);
            b_nu.sub_product(&self.lam[k], &self.c[k]);
            self.e[k] = e;
            prev = self.x[k];
        }
        if let Some(l0) = self.lam.first() {
            b_nu.sub_product(l0, &self.ax0);
        }
        // multiplier terms of the dual residual: A'lambda_{k+2} - lambda_{k+1}, B'lambda_{k+1}
        for k in 0..H {
            let mut r = [T::ZERO; NX];
            if let Some(next) = self.lam.get(k + 1) {
                r = self.dynamics.at_x(next);
            }
            for (ri, li) in r.iter_mut().zip(&self.lam[k]) {
                *ri -= *li;
            }
            self.rdx[k] = r;
            self.rdu[k] = self.dynamics.bt_x(&self.lam[k]);
        }
        let bound_x = self.xs.residuals(&self.x, &mut self.rdx);
        let bound_u = self.us.residuals(&self.u, &mut self.rdu);
        let primal = primal.finish().max(bound_x).max(bound_u);
        let multiplier_terms = norm_inf(&self.rdx).max(norm_inf(&self.rdu));
        let mut px_x = Lanes::<T, NX>::new();
        let mut px_u = Lanes::<T, NU>::new();
        let mut obj_x = Lanes::<T, NX>::new();
        let mut obj_u = Lanes::<T, NU>::new();
        let half = T::ONE / (T::ONE + T::ONE);
        for k in 0..H {
            let qx = self.weights.q_times(model, k + 1 == H, &self.x[k]);
            px_x.max_abs(&qx);
            for ((r, a), b) in self.rdx[k].iter_mut().zip(&qx).zip(&self.q_lin[k]) {
                *r += *a + *b;
            }
            obj_x.add_product(&self.x[k], &qx, half);
            obj_x.add_product(&self.x[k], &self.q_lin[k], T::ONE);
            let ru = mul_rows(&model.r, &self.u[k]);
            px_u.max_abs(&ru);
            for ((r, a), b) in self.rdu[k].iter_mut().zip(&ru).zip(&self.r_lin[k]) {
                *r += *a + *b;
            }
            obj_u.add_product(&self.u[k], &ru, half);
            obj_u.add_product(&self.u[k], &self.r_lin[k], T::ONE);
        }
        let primal_scale = data_norm.max(norm_inf(&self.x)).max(norm_inf(&self.u));
        let dual_scale_px = T::ONE.max(q_norm).max(px_x.finish()).max(px_u.finish());
        Residuals {
            primal,
            primal_scale,
            dual: norm_inf(&self.rdx).max(norm_inf(&self.rdu)),
            dual_scale: dual_scale_px.max(multiplier_terms),
            dual_scale_px,
            multiplier_terms,
            b_nu: b_nu.total(),
            objective: obj_x.total() + obj_u.total(),
        }
    }

    /// The dual residuals `rdx`, `rdu` of a polished point (whose bound
    /// multipliers are zero): the part of [`Solver::residuals`] that the
    /// next polishing round needs.
    fn polish_dual(&mut self) {
        for k in 0..H {
            let mut r = self.weights.q_times(&self.model, k + 1 == H, &self.x[k]);
            if let Some(next) = self.lam.get(k + 1) {
                for (ri, v) in r.iter_mut().zip(&self.dynamics.at_x(next)) {
                    *ri += *v;
                }
            }
            for ((ri, li), qi) in r.iter_mut().zip(&self.lam[k]).zip(&self.q_lin[k]) {
                *ri += *qi - *li;
            }
            self.rdx[k] = r;
            let mut r = mul_rows(&self.model.r, &self.u[k]);
            for ((ri, v), ri_lin) in r
                .iter_mut()
                .zip(&self.dynamics.bt_x(&self.lam[k]))
                .zip(&self.r_lin[k])
            {
                *ri += *v + *ri_lin;
            }
            self.rdu[k] = r;
        }
    }

    /// One Newton direction for the complementarity target `sigma_mu`
    /// (the corrector adds the stored affine step's `ds dz`).
    /// Solves the factored system for the right-hand sides in `e`, `gx`,
    /// `gu` into `sx`, `su`, `sl`.
    fn solve_kkt(&mut self) {
        self.kkt.solve(
            &self.model,
            &self.dynamics,
            &self.weights,
            &self.dx,
            &self.e,
            &self.gx,
            &self.gu,
            &mut self.sx,
            &mut self.su,
            &mut self.sl,
        );
    }

    fn newton_step(&mut self, sigma_mu: T, corrector: bool) {
        self.xs
            .linear_term(&self.rdx, sigma_mu, corrector, &mut self.gx);
        self.us
            .linear_term(&self.rdu, sigma_mu, corrector, &mut self.gu);
        self.solve_kkt();
        self.xs.recover(&self.sx, sigma_mu, corrector);
        self.us.recover(&self.su, sigma_mu, corrector);
    }

    fn max_step(&self, amax: T) -> T {
        let a = self.xs.max_step(amax);
        self.us.max_step(a)
    }

    fn take_step(&mut self, alpha: T) {
        for k in 0..H {
            for (v, d) in self.x[k].iter_mut().zip(&self.sx[k]) {
                *v += alpha * *d;
            }
            for (v, d) in self.u[k].iter_mut().zip(&self.su[k]) {
                *v += alpha * *d;
            }
            for (v, d) in self.lam[k].iter_mut().zip(&self.sl[k]) {
                *v += alpha * *d;
            }
        }
        self.xs.update(alpha);
        self.us.update(alpha);
    }
}

/// `y += x`.
fn add_to<T: Float, const N: usize, const H: usize>(y: &mut [[T; N]; H], x: &[[T; N]; H]) {
    for (yr, xr) in y.iter_mut().zip(x) {
        for (a, b) in yr.iter_mut().zip(xr) {
            *a += *b;
        }
    }
}

fn bound_values_norm<T: Float, const N: usize>(b: &super::Bounds<T, N>) -> T {
    b.lower
        .iter()
        .chain(&b.upper)
        .flatten()
        .fold(T::ZERO, |n, v| n.max(v.abs()))
}

/// Moves stage `k + 1` to stage `k`; the last stage is kept.
pub(crate) fn shift_stages<T: Copy, const N: usize, const H: usize>(v: &mut [[T; N]; H]) {
    if H > 1 {
        v.copy_within(1.., 0);
    }
}
