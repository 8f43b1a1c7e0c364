//! Model of `dubins_car`: 4 states, 2 controls, 8 nodes.
#![allow(
    clippy::approx_constant,
    clippy::excessive_precision,
    clippy::unreadable_literal
)]
#![allow(clippy::neg_multiply, clippy::identity_op, clippy::too_many_lines)]
use ::solver_core::Float;
/// Scalar type of this model.
pub type Real = f64;
/// Lowered state dimension (user states, then CTCS and running-cost states).
pub const NX: usize = 4;
/// Control dimension.
pub const NU: usize = 2;
/// Number of nodes.
pub const NODES: usize = 8;
/// Components of `p` in the state vector.
pub const STATE_P: core::ops::Range<usize> = 0..2;
/// Components of `heading` in the state vector.
pub const STATE_HEADING: core::ops::Range<usize> = 2..3;
/// Components of `ctcs_path` in the state vector.
pub const STATE_CTCS_PATH: core::ops::Range<usize> = 3..4;
/// Components of `speed` in the control vector.
pub const CONTROL_SPEED: core::ops::Range<usize> = 0..1;
/// Components of `turn_rate` in the control vector.
pub const CONTROL_TURN_RATE: core::ops::Range<usize> = 1..2;
/// Runtime parameters: change them without regenerating.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Params {
    /// Runtime parameter `obstacle`.
    pub obstacle: [Real; 2],
    /// Runtime parameter `radius`.
    pub radius: Real,
}
impl Params {
    /// The values written in the problem description.
    pub const DEFAULT: Params = Params {
        obstacle: [-2.01, 0.0],
        radius: 1.0,
    };
}
impl Default for Params {
    fn default() -> Self {
        Self::DEFAULT
    }
}
/// Control interpolation within an interval.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Hold {
    /// First-order hold.
    Foh,
    /// Zero-order hold.
    Zoh,
}
/// Solver settings written in the problem description.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Settings {
    /// Control hold.
    pub discretization: Hold,
    /// RK4 substeps per interval.
    pub substeps: usize,
    /// Iteration limit.
    pub max_iterations: usize,
    /// Trust-region weight.
    pub trust_region_weight: Real,
    /// Virtual-control weight.
    pub virtual_control_weight: Real,
    /// Virtual-buffer weight.
    pub virtual_buffer_weight: Real,
    /// Objective weight.
    pub cost_weight: Real,
    /// Convergence tolerance on the trust-region step.
    pub tol_trust_region: Real,
    /// Convergence tolerance on the virtual control.
    pub tol_virtual_control: Real,
    /// Convergence tolerance on the virtual buffers.
    pub tol_virtual_buffer: Real,
    /// Allowed increment of each CTCS state per interval.
    pub ctcs_tolerance: Real,
    /// Growth and shrink factor of the adaptive trust-region weight.
    pub trust_region_factor: Real,
    /// Largest ratio of the adapted to the initial weight.
    pub max_weight_scaling: Real,
    /// Ruiz equilibration of the conic subproblems.
    pub equilibration: bool,
    /// Iterative refinement of the Newton solves in the conic
    /// subproblems (double precision; single precision always
    /// refines).
    pub refinement: bool,
    /// Relative and absolute tolerance of the iterative refinement
    /// of each Newton solve in the conic subproblems (`None`: the
    /// conic solver's default).
    pub refinement_tolerance: Option<Real>,
    /// Gap and feasibility tolerance of the conic subproblems
    /// (`None`: the conic solver's default).
    pub subproblem_tolerance: Option<Real>,
    /// End-game threshold on the trust-region step (zero: no
    /// end-game).
    pub endgame_step: Real,
    /// Gap and feasibility tolerance of the end-game subproblems
    /// (`None`: `subproblem_tolerance`).
    pub endgame_tolerance: Option<Real>,
    /// End-game subproblems linearized with twice the RK4 substeps.
    pub endgame_refine: bool,
}
/// Settings of this model.
pub const SETTINGS: Settings = Settings {
    discretization: Hold::Foh,
    substeps: 10,
    max_iterations: 200,
    trust_region_weight: 0.1,
    virtual_control_weight: 1.0,
    virtual_buffer_weight: 1.0,
    cost_weight: 10.0,
    tol_trust_region: 0.0001,
    tol_virtual_control: 1e-8,
    tol_virtual_buffer: 0.0001,
    ctcs_tolerance: 1e-6,
    trust_region_factor: 2.0,
    max_weight_scaling: 100.0,
    equilibration: true,
    refinement: true,
    refinement_tolerance: None,
    subproblem_tolerance: None,
    endgame_step: 0.0,
    endgame_tolerance: None,
    endgame_refine: false,
};
/// Final time.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum FinalTime {
    /// Fixed final time.
    Fixed(Real),
    /// Free final time within bounds.
    Free {
        /// Lower bound.
        lower: Real,
        /// Upper bound.
        upper: Real,
        /// Initial guess.
        guess: Real,
    },
}
/// Final time of this model.
pub const FINAL_TIME: FinalTime = FinalTime::Free {
    lower: 0.0,
    upper: 20.0,
    guess: 1.2,
};
/// Bounds of the time-dilation factor `s`.
pub const DILATION_BOUNDS: (Real, Real) = (0.02, 20.0);
/// Lower state bounds (`None`: inactive).
pub const STATE_LOWER: [Option<Real>; NX] =
    [Some(-5.0), Some(-5.0), Some(-6.283185307179586), None];
/// Upper state bounds (`None`: inactive).
pub const STATE_UPPER: [Option<Real>; NX] = [Some(5.0), Some(5.0), Some(6.283185307179586), None];
/// Lower control bounds (`None`: inactive).
pub const CONTROL_LOWER: [Option<Real>; NU] = [Some(0.0), Some(-5.0)];
/// Upper control bounds (`None`: inactive).
pub const CONTROL_UPPER: [Option<Real>; NU] = [Some(10.0), Some(5.0)];
/// Fixed initial state components (`None`: free).
pub const INITIAL_STATE: [Option<Real>; NX] = [Some(0.0), Some(-2.0), Some(0.0), Some(0.0)];
/// Fixed final state components (`None`: free).
pub const FINAL_STATE: [Option<Real>; NX] = [Some(0.0), Some(2.0), None, None];
/// State guess at every node.
pub const STATE_GUESS: [[Real; NX]; NODES] = [
    [0.0, -2.0, 0.0, 0.0],
    [0.0, -1.4285714285714286, 0.0, 0.0],
    [0.0, -0.8571428571428572, 0.0, 0.0],
    [0.0, -0.2857142857142858, 0.0, 0.0],
    [0.0, 0.2857142857142856, 0.0, 0.0],
    [0.0, 0.8571428571428572, 0.0, 0.0],
    [0.0, 1.4285714285714284, 0.0, 0.0],
    [0.0, 2.0, 0.0, 0.0],
];
/// Control guess at every node.
pub const CONTROL_GUESS: [[Real; NU]; NODES] = [
    [0.0, 0.0],
    [0.0, 0.0],
    [0.0, 0.0],
    [0.0, 0.0],
    [0.0, 0.0],
    [0.0, 0.0],
    [0.0, 0.0],
    [0.0, 0.0],
];
/// Objective: (state component, weight) at the last node.
pub const OBJECTIVE_FINAL_STATE: [(usize, Real); 0] = [];
/// Objective: weight of the final time.
pub const OBJECTIVE_TIME: Real = 1.0;
/// CTCS integral states (each with `y(0) = 0`).
pub const CTCS_STATES: [usize; 1] = [3];
/// Nonzeros of `df/dx`.
pub const A_NNZ: usize = 4;
/// Nonzeros of `df/du`.
pub const B_NNZ: usize = 3;
/// Row of each entry of `df/dx`.
pub const A_ROWS: [usize; 4] = [0, 1, 3, 3];
/// Column of each entry of `df/dx`.
pub const A_COLS: [usize; 4] = [2, 2, 0, 1];
/// Row of each entry of `df/du`.
pub const B_ROWS: [usize; 3] = [0, 1, 2];
/// Column of each entry of `df/du`.
pub const B_COLS: [usize; 3] = [0, 0, 1];
/// The dilated dynamics `f = s * f(x, u, p)` (derivative with respect to normalized time).
pub fn dynamics(x: &[Real; NX], u: &[Real; NU], s: Real, p: &Params, f: &mut [Real; NX]) {
    let t0: Real = Float::sin(x[2]);
    let t1: Real = u[0] * t0;
    let t2: Real = t1 * s;
    let t3: Real = Float::cos(x[2]);
    let t4: Real = u[0] * t3;
    let t5: Real = t4 * s;
    let t6: Real = u[1] * s;
    let t7: Real = x[0] - p.obstacle[0];
    let t8: Real = t7 * t7;
    let t9: Real = x[1] - p.obstacle[1];
    let t10: Real = t9 * t9;
    let t11: Real = t8 + t10;
    let t12: Real = Float::sqrt(t11);
    let t13: Real = p.radius - t12;
    let t14: Real = Float::max(0.0, t13);
    let t15: Real = t14 * t14;
    let t16: Real = t15 * s;
    f[0] = t2;
    f[1] = t5;
    f[2] = t6;
    f[3] = t16;
}
/// The dilated dynamics with its exact Jacobians: `a = df/dx` (entries at
/// `A_ROWS[k], A_COLS[k]`), `b = df/du` (at `B_ROWS`, `B_COLS`) and the
/// dilation column `ds = df/ds`.
#[allow(clippy::too_many_arguments)]
pub fn dynamics_jacobians(
    x: &[Real; NX],
    u: &[Real; NU],
    s: Real,
    p: &Params,
    f: &mut [Real; NX],
    a: &mut [Real; A_NNZ],
    b: &mut [Real; B_NNZ],
    ds: &mut [Real; NX],
) {
    let t0: Real = Float::sin(x[2]);
    let t1: Real = u[0] * t0;
    let t2: Real = t1 * s;
    let t3: Real = Float::cos(x[2]);
    let t4: Real = u[0] * t3;
    let t5: Real = t4 * s;
    let t6: Real = u[1] * s;
    let t7: Real = x[0] - p.obstacle[0];
    let t8: Real = t7 * t7;
    let t9: Real = x[1] - p.obstacle[1];
    let t10: Real = t9 * t9;
    let t11: Real = t8 + t10;
    let t12: Real = Float::sqrt(t11);
    let t13: Real = p.radius - t12;
    let t14: Real = Float::max(0.0, t13);
    let t15: Real = t14 * t14;
    let t16: Real = t15 * s;
    let t17: Real = -t2;
    let t18: Real = 2.0 * t7;
    let t19: Real = 0.5 / t12;
    let t20: Real = t18 * t19;
    let t21: Real = if t13 > 0.0 { 1.0 } else { 0.0 };
    let t22: Real = t20 * t21;
    let t23: Real = 2.0 * t14;
    let t24: Real = t22 * t23;
    let t25: Real = s * t24;
    let t26: Real = -t25;
    let t27: Real = 2.0 * t9;
    let t28: Real = t19 * t27;
    let t29: Real = t21 * t28;
    let t30: Real = t23 * t29;
    let t31: Real = s * t30;
    let t32: Real = -t31;
    let t33: Real = t0 * s;
    let t34: Real = t3 * s;
    f[0] = t2;
    f[1] = t5;
    f[2] = t6;
    f[3] = t16;
    a[0] = t5;
    a[1] = t17;
    a[2] = t26;
    a[3] = t32;
    b[0] = t33;
    b[1] = t34;
    b[2] = s;
    ds[0] = t1;
    ds[1] = t4;
    ds[2] = u[1];
    ds[3] = t15;
}
/// Columns of one row of the augmented state `[x | Phi | Bm | Bp | S]`
/// of the discretization.
pub const AUG_WIDTH: usize = 2 + NX + 2 * NU;
/// Floats of the augmented state (`NX` rows of [`AUG_WIDTH`]).
pub const AUG_LEN: usize = NX * AUG_WIDTH;
/// The derivative of the augmented state `v` (row by row):
/// `dv = A v[:, 1..] + [f | 0 | B lm | B lp | ds]` with `f`, `a = df/dx`,
/// `b = df/du` and `ds` from [`dynamics_jacobians`]; `Bp` only when
/// `foh`. Writes only the entries the sparsity can make nonzero (the
/// others of `dv` stay as they are, zero for the integrator), each a
/// sum from zero in the order of `A_ROWS`.
#[allow(clippy::too_many_arguments)]
pub fn variational(
    v: &[Real; AUG_LEN],
    f: &[Real; NX],
    a: &[Real; A_NNZ],
    b: &[Real; B_NNZ],
    ds: &[Real; NX],
    lm: Real,
    lp: Real,
    foh: bool,
    dv: &mut [Real; AUG_LEN],
) {
    dv[0] = f[0];
    dv[3] = 0.0 + a[0] * v[23];
    dv[5] = 0.0 + b[0] * lm;
    dv[6] = 0.0 + a[0] * v[26];
    dv[9] = ds[0] + a[0] * v[29];
    dv[10] = f[1];
    dv[13] = 0.0 + a[1] * v[23];
    dv[15] = 0.0 + b[1] * lm;
    dv[16] = 0.0 + a[1] * v[26];
    dv[19] = ds[1] + a[1] * v[29];
    dv[20] = f[2];
    dv[26] = 0.0 + b[2] * lm;
    dv[29] = ds[2];
    dv[30] = f[3];
    dv[31] = 0.0 + a[2] * v[1];
    dv[32] = 0.0 + a[3] * v[12];
    dv[33] = 0.0 + a[2] * v[3] + a[3] * v[13];
    dv[35] = 0.0 + a[2] * v[5] + a[3] * v[15];
    dv[36] = 0.0 + a[2] * v[6] + a[3] * v[16];
    dv[39] = ds[3] + a[2] * v[9] + a[3] * v[19];
    if foh {
        dv[7] = 0.0 + b[0] * lp;
        dv[8] = 0.0 + a[0] * v[28];
        dv[17] = 0.0 + b[1] * lp;
        dv[18] = 0.0 + a[1] * v[28];
        dv[28] = 0.0 + b[2] * lp;
        dv[37] = 0.0 + a[2] * v[7] + a[3] * v[17];
        dv[38] = 0.0 + a[2] * v[8] + a[3] * v[18];
    }
}
/// How a constraint enters the convex subproblem.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ConstraintClass {
    /// Affine or a norm cone of affine maps: kept exactly.
    Convex,
    /// A norm cone of a nonlinear map: only the map is linearized.
    ConvexOverNonlinear,
    /// Linearized with a penalized virtual buffer.
    Nonconvex,
}
/// Norm of a cone constraint.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Norm {
    /// 1-norm.
    One,
    /// Euclidean norm.
    Two,
    /// Infinity norm.
    Inf,
}
/// Meaning of a constraint map `c`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ConstraintForm {
    /// Every row `c_i <= 0`.
    NonPositive,
    /// Every row `c_i == 0`.
    Zero,
    /// `norm(c[1..]) <= c[0]`.
    Cone(Norm),
}
/// Description of one nodal constraint.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ConstraintInfo {
    /// Name (its functions are `constraint_<name>` and `constraint_<name>_jacobian`).
    pub name: &'static str,
    /// Class.
    pub class: ConstraintClass,
    /// Form.
    pub form: ConstraintForm,
    /// Rows of the map.
    pub rows: usize,
    /// Length of the parameter array it runs over (1 without a loop).
    pub count: usize,
    /// (node, array element) pairs where it holds.
    pub at: &'static [(usize, usize)],
}
/// Every nodal constraint.
pub const CONSTRAINTS: [ConstraintInfo; 0] = [];
