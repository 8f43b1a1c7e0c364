//! The interior-point loop.

use super::riccati::{Riccati, Transposed};
use super::slacks::{Slacks, shift};
use super::{Info, Model, Settings, Status, dot, mat_vec, norm_inf, norm_inf_vec};
use crate::float::Float;

/// The solver of one model with `H` stages (`H = N - 1` inputs), holding
/// the runtime data, the iterate and all workspace in fixed-size arrays
/// (usable in a `static`; about `(40 NX + 12 NU + NU NX + NU^2) H + 3 NX^2`
/// scalars).
#[derive(Clone, Debug)]
pub struct Solver<T, const NX: usize, const NU: usize, const H: usize> {
    model: Model<T, NX, NU>,
    settings: Settings<T>,
    x0: [T; NX],
    q_lin: [[T; NX]; H],
    r_lin: [[T; NU]; H],
    c: [[T; NX]; H],
    x: [[T; NX]; H],
    u: [[T; NU]; H],
    lam: [[T; NX]; H],
    xs: Slacks<T, NX, H>,
    us: Slacks<T, NU, H>,
    tr: Transposed<T, NX, NU>,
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
}

/// Norms of the residual terms at one iterate.
struct Residuals<T> {
    primal: T,
    primal_scale: T,
    dual: T,
    dual_scale: T,
    /// `|A_eq'nu + G'z|` (the dual residual without `Px + q`).
    multiplier_terms: T,
    /// `b'nu` with `nu = -lambda` (dynamics rows written `x_{k+1} - A x_k
    /// - B u_k = c_k`).
    b_nu: T,
    objective: T,
}

impl<T: Float, const NX: usize, const NU: usize, const H: usize> Solver<T, NX, NU, H> {
    /// A solver for `model` with zero runtime data (`x_0 = 0`, `q_k = 0`,
    /// `r_k = 0`, `c_k = 0`).
    pub const fn new(model: Model<T, NX, NU>, settings: Settings<T>) -> Self {
        Solver {
            model,
            settings,
            x0: [T::ZERO; NX],
            q_lin: [[T::ZERO; NX]; H],
            r_lin: [[T::ZERO; NU]; H],
            c: [[T::ZERO; NX]; H],
            x: [[T::ZERO; NX]; H],
            u: [[T::ZERO; NU]; H],
            lam: [[T::ZERO; NX]; H],
            xs: Slacks::ZERO,
            us: Slacks::ZERO,
            tr: Transposed::ZERO,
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
        }
    }

    /// The model (dynamics, weights, bounds), replaceable between solves.
    pub fn model_mut(&mut self) -> &mut Model<T, NX, NU> {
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
    /// Stops [`Status::Solved`] when the primal residual relative to
    /// `max(1, |b|, |bounds|, |x|, |u|)` and the dual residual relative to
    /// `max(1, |q|, |Px|, |A'nu + G'z|)` are at most `tol_feas` and the
    /// complementarity `s'z` is at most `tol_gap_abs` or `tol_gap_rel
    /// max(1, |J|)`. Stops [`Status::PrimalInfeasible`] when the primal
    /// residual is above tolerance and the multipliers `(nu, z)` form a
    /// certificate: `b'nu + h'z < 0` and `|A'nu + G'z| <= tol_infeas
    /// |b'nu + h'z|`.
    pub fn solve(&mut self) -> Info<T> {
        if !self.data_is_valid() {
            self.x = [[T::ZERO; NX]; H];
            self.u = [[T::ZERO; NU]; H];
            self.lam = [[T::ZERO; NX]; H];
            return Info::invalid();
        }
        self.tr.set(&self.model);
        let m = H * (self.model.x_bounds.count() + self.model.u_bounds.count());
        let mut info = Info {
            status: Status::MaxIterations,
            iterations: 0,
            objective: T::ZERO,
            res_primal: T::ZERO,
            res_dual: T::ZERO,
            gap: T::ZERO,
        };
        if !self.initialize() {
            info.status = Status::NumericalError;
            return info;
        }
        let st = self.settings;
        let f = st.max_step_fraction;
        for iteration in 0..=st.max_iter {
            let r = self.residuals();
            let (gap_x, hz_x, s_x) = self.xs.measures(&self.model.x_bounds);
            let (gap_u, hz_u, s_u) = self.us.measures(&self.model.u_bounds);
            let gap = gap_x + gap_u;
            let primal_scale = r.primal_scale.max(s_x).max(s_u);
            let res_primal = r.primal / primal_scale;
            let res_dual = r.dual / r.dual_scale;
            info = Info {
                status: Status::MaxIterations,
                iterations: iteration,
                objective: r.objective,
                res_primal,
                res_dual,
                gap,
            };
            if !(res_primal.is_finite() && res_dual.is_finite() && gap.is_finite()) {
                info.status = Status::NumericalError;
                return info;
            }
            let primal_ok = res_primal <= st.tol_feas;
            if primal_ok
                && res_dual <= st.tol_feas
                && (gap <= st.tol_gap_abs || gap <= st.tol_gap_rel * T::ONE.max(r.objective.abs()))
            {
                info.status = Status::Solved;
                return info;
            }
            let certificate = r.b_nu + hz_x + hz_u;
            if !primal_ok
                && certificate < T::ZERO
                && r.multiplier_terms <= st.tol_infeas * (-certificate)
            {
                info.status = Status::PrimalInfeasible;
                return info;
            }
            if iteration == st.max_iter {
                return info;
            }
            let mu = if m > 0 {
                gap / T::from_usize(m)
            } else {
                T::ZERO
            };
            self.xs.diagonal(&self.model.x_bounds, &mut self.dx);
            self.us.diagonal(&self.model.u_bounds, &mut self.du);
            if !self
                .kkt
                .factor(&self.model, &self.tr, &self.dx, &self.du, &self.e)
            {
                info.status = Status::NumericalError;
                return info;
            }
            // predictor
            self.newton_step(T::ZERO, false);
            let a_aff = self.max_step(T::ONE);
            let sigma = if m > 0 && mu > T::ZERO {
                let mu_aff = (self.xs.gap_after(&self.model.x_bounds, a_aff)
                    + self.us.gap_after(&self.model.u_bounds, a_aff))
                    / T::from_usize(m);
                let ratio = (mu_aff / mu).max(T::ZERO).min(T::ONE);
                ratio * ratio * ratio
            } else {
                T::ZERO
            };
            // corrector
            self.newton_step(sigma * mu, true);
            let alpha = (f * self.max_step(T::ONE / f)).min(T::ONE);
            if !(alpha >= st.min_step) {
                info.status = Status::NumericalError;
                return info;
            }
            self.take_step(alpha);
        }
        info
    }

    /// The equality-constrained least-squares start.
    fn initialize(&mut self) -> bool {
        let xb = self.model.x_bounds;
        let ub = self.model.u_bounds;
        for k in 0..H {
            for i in 0..NX {
                let mut d = T::ZERO;
                let mut g = self.q_lin[k][i];
                if let Some(v) = xb.upper[i] {
                    d += T::ONE;
                    g -= v;
                }
                if let Some(v) = xb.lower[i] {
                    d += T::ONE;
                    g -= v;
                }
                self.dx[k][i] = d;
                self.gx[k][i] = g;
            }
            for i in 0..NU {
                let mut d = T::ZERO;
                let mut g = self.r_lin[k][i];
                if let Some(v) = ub.upper[i] {
                    d += T::ONE;
                    g -= v;
                }
                if let Some(v) = ub.lower[i] {
                    d += T::ONE;
                    g -= v;
                }
                self.du[k][i] = d;
                self.gu[k][i] = g;
            }
        }
        self.e = self.c;
        if let Some(e0) = self.e.first_mut() {
            let ax0 = mat_vec(&self.model.a, &self.x0);
            for (e, v) in e0.iter_mut().zip(&ax0) {
                *e += *v;
            }
        }
        if !self
            .kkt
            .factor(&self.model, &self.tr, &self.dx, &self.du, &self.e)
        {
            return false;
        }
        self.kkt.solve(
            &self.model,
            &self.tr,
            &self.dx,
            &self.e,
            &self.gx,
            &self.gu,
            &mut self.x,
            &mut self.u,
            &mut self.lam,
        );
        let (sx, zx) = Slacks::min_raw(&xb, &self.x);
        let (su, zu) = Slacks::min_raw(&ub, &self.u);
        let s_shift = shift(sx.min(su));
        let z_shift = shift(zx.min(zu));
        self.xs.init(&xb, &self.x, s_shift, z_shift);
        self.us.init(&ub, &self.u, s_shift, z_shift);
        true
    }

    /// Dynamics residuals `e`, dual residuals `rdx`, `rdu`, the bound
    /// residuals (inside the slacks) and their norms.
    fn residuals(&mut self) -> Residuals<T> {
        let model = &self.model;
        let mut primal = T::ZERO;
        let mut b_norm = T::ZERO;
        let mut b_nu = T::ZERO;
        let mut prev = self.x0;
        for k in 0..H {
            let mut e = mat_vec(&model.a, &prev);
            for (ei, b_row) in e.iter_mut().zip(&model.b) {
                *ei += dot(b_row, &self.u[k]);
            }
            let mut b = self.c[k];
            if k == 0 {
                let ax0 = mat_vec(&model.a, &self.x0);
                for (bi, v) in b.iter_mut().zip(&ax0) {
                    *bi += *v;
                }
            }
            b_norm = b_norm.max(norm_inf_vec(&b));
            b_nu -= dot(&self.lam[k], &b);
            for ((ei, ci), xi) in e.iter_mut().zip(&self.c[k]).zip(&self.x[k]) {
                *ei += *ci - *xi;
                primal = primal.max(ei.abs());
            }
            self.e[k] = e;
            prev = self.x[k];
        }
        // multiplier terms of the dual residual: A'lambda_{k+2} - lambda_{k+1}, B'lambda_{k+1}
        for k in 0..H {
            let mut r = [T::ZERO; NX];
            if let Some(next) = self.lam.get(k + 1) {
                r = mat_vec(&self.tr.at, next);
            }
            for (ri, li) in r.iter_mut().zip(&self.lam[k]) {
                *ri -= *li;
            }
            self.rdx[k] = r;
            self.rdu[k] = mat_vec(&self.tr.bt, &self.lam[k]);
        }
        let bound_x = self.xs.residuals(&model.x_bounds, &self.x, &mut self.rdx);
        let bound_u = self.us.residuals(&model.u_bounds, &self.u, &mut self.rdu);
        primal = primal.max(bound_x).max(bound_u);
        let multiplier_terms = norm_inf(&self.rdx).max(norm_inf(&self.rdu));
        let mut px_norm = T::ZERO;
        let mut objective = T::ZERO;
        for k in 0..H {
            let q = if k + 1 == H {
                &model.q_terminal
            } else {
                &model.q
            };
            let qx = mat_vec(q, &self.x[k]);
            px_norm = px_norm.max(norm_inf_vec(&qx));
            objective += dot(&self.x[k], &qx) / (T::ONE + T::ONE) + dot(&self.q_lin[k], &self.x[k]);
            for ((r, a), b) in self.rdx[k].iter_mut().zip(&qx).zip(&self.q_lin[k]) {
                *r += *a + *b;
            }
            let ru = mat_vec(&model.r, &self.u[k]);
            px_norm = px_norm.max(norm_inf_vec(&ru));
            objective += dot(&self.u[k], &ru) / (T::ONE + T::ONE) + dot(&self.r_lin[k], &self.u[k]);
            for ((r, a), b) in self.rdu[k].iter_mut().zip(&ru).zip(&self.r_lin[k]) {
                *r += *a + *b;
            }
        }
        let q_norm = norm_inf(&self.q_lin).max(norm_inf(&self.r_lin));
        let bounds_norm =
            bound_values_norm(&model.x_bounds).max(bound_values_norm(&model.u_bounds));
        let primal_scale = T::ONE
            .max(b_norm)
            .max(bounds_norm)
            .max(norm_inf(&self.x))
            .max(norm_inf(&self.u));
        Residuals {
            primal,
            primal_scale,
            dual: norm_inf(&self.rdx).max(norm_inf(&self.rdu)),
            dual_scale: T::ONE.max(q_norm).max(px_norm).max(multiplier_terms),
            multiplier_terms,
            b_nu,
            objective,
        }
    }

    /// One Newton direction for the complementarity target `sigma_mu`
    /// (the corrector adds the stored affine step's `ds dz`).
    fn newton_step(&mut self, sigma_mu: T, corrector: bool) {
        let xb = self.model.x_bounds;
        let ub = self.model.u_bounds;
        self.xs
            .linear_term(&xb, &self.rdx, sigma_mu, corrector, &mut self.gx);
        self.us
            .linear_term(&ub, &self.rdu, sigma_mu, corrector, &mut self.gu);
        self.kkt.solve(
            &self.model,
            &self.tr,
            &self.dx,
            &self.e,
            &self.gx,
            &self.gu,
            &mut self.sx,
            &mut self.su,
            &mut self.sl,
        );
        self.xs.recover(&xb, &self.sx, sigma_mu, corrector);
        self.us.recover(&ub, &self.su, sigma_mu, corrector);
    }

    fn max_step(&self, amax: T) -> T {
        let a = self.xs.max_step(&self.model.x_bounds, amax);
        self.us.max_step(&self.model.u_bounds, a)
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
        self.xs.update(&self.model.x_bounds, alpha);
        self.us.update(&self.model.u_bounds, alpha);
    }
}

fn bound_values_norm<T: Float, const N: usize>(b: &super::Bounds<T, N>) -> T {
    b.lower
        .iter()
        .chain(&b.upper)
        .flatten()
        .fold(T::ZERO, |n, v| n.max(v.abs()))
}
