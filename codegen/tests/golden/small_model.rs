//! Model of `small`: 5 states, 2 controls, 4 nodes.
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
pub const NX: usize = 5;
/// Control dimension.
pub const NU: usize = 2;
/// Number of nodes.
pub const NODES: usize = 4;
/// Components of `p` in the state vector.
pub const STATE_P: core::ops::Range<usize> = 0..2;
/// Components of `heading` in the state vector.
pub const STATE_HEADING: core::ops::Range<usize> = 2..3;
/// Components of `ctcs_path` in the state vector.
pub const STATE_CTCS_PATH: core::ops::Range<usize> = 3..4;
/// Components of `running_cost` in the state vector.
pub const STATE_RUNNING_COST: core::ops::Range<usize> = 4..5;
/// Components of `speed` in the control vector.
pub const CONTROL_SPEED: core::ops::Range<usize> = 0..1;
/// Components of `turn` in the control vector.
pub const CONTROL_TURN: core::ops::Range<usize> = 1..2;
/// Runtime parameters: change them without regenerating.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Params {
    /// Runtime parameter `centers`.
    pub centers: [[Real; 2]; 3],
    /// Runtime parameter `gain`.
    pub gain: Real,
}
impl Params {
    /// The values written in the problem description.
    pub const DEFAULT: Params = Params {
        centers: [[1.0, 0.0], [0.0, 1.0], [1.0, 1.0]],
        gain: 2.0,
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
    discretization: Hold::Zoh,
    substeps: 10,
    max_iterations: 200,
    trust_region_weight: 0.1,
    virtual_control_weight: 1.0,
    virtual_buffer_weight: 1.0,
    cost_weight: 0.01,
    tol_trust_region: 0.0001,
    tol_virtual_control: 1e-8,
    tol_virtual_buffer: 0.0001,
    ctcs_tolerance: 0.0001,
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
    lower: 0.5,
    upper: 10.0,
    guess: 4.0,
};
/// Bounds of the time-dilation factor `s`.
pub const DILATION_BOUNDS: (Real, Real) = (0.5, 10.0);
/// Lower state bounds (`None`: inactive).
pub const STATE_LOWER: [Option<Real>; NX] = [Some(-3.0), Some(-3.0), None, None, None];
/// Upper state bounds (`None`: inactive).
pub const STATE_UPPER: [Option<Real>; NX] = [Some(3.0), Some(3.0), None, None, None];
/// Lower control bounds (`None`: inactive).
pub const CONTROL_LOWER: [Option<Real>; NU] = [Some(0.0), Some(-1.0)];
/// Upper control bounds (`None`: inactive).
pub const CONTROL_UPPER: [Option<Real>; NU] = [Some(2.0), Some(1.0)];
/// Fixed initial state components (`None`: free).
pub const INITIAL_STATE: [Option<Real>; NX] =
    [Some(0.0), Some(0.0), Some(0.0), Some(0.0), Some(0.0)];
/// Fixed final state components (`None`: free).
pub const FINAL_STATE: [Option<Real>; NX] = [Some(2.0), Some(2.0), None, None, None];
/// State guess at every node.
pub const STATE_GUESS: [[Real; NX]; NODES] = [
    [0.0, 0.0, 0.0, 0.0, 0.0],
    [0.6666666666666666, 0.6666666666666666, 0.0, 0.0, 0.0],
    [1.3333333333333333, 1.3333333333333333, 0.0, 0.0, 0.0],
    [2.0, 2.0, 0.0, 0.0, 0.0],
];
/// Control guess at every node.
pub const CONTROL_GUESS: [[Real; NU]; NODES] = [[1.0, 0.0], [1.0, 0.0], [1.0, 0.0], [1.0, 0.0]];
/// Objective: (state component, weight) at the last node.
pub const OBJECTIVE_FINAL_STATE: [(usize, Real); 1] = [(4, 1.0)];
/// Objective: weight of the final time.
pub const OBJECTIVE_TIME: Real = 1.0;
/// CTCS integral states (each with `y(0) = 0`).
pub const CTCS_STATES: [usize; 1] = [3];
/// Nonzeros of `df/dx`.
pub const A_NNZ: usize = 4;
/// Nonzeros of `df/du`.
pub const B_NNZ: usize = 4;
/// Row of each entry of `df/dx`.
pub const A_ROWS: [usize; 4] = [0, 1, 3, 3];
/// Column of each entry of `df/dx`.
pub const A_COLS: [usize; 4] = [2, 2, 0, 1];
/// Row of each entry of `df/du`.
pub const B_ROWS: [usize; 4] = [0, 1, 2, 4];
/// Column of each entry of `df/du`.
pub const B_COLS: [usize; 4] = [0, 0, 1, 1];
/// The dilated dynamics `f = s * f(x, u, p)` (derivative with respect to normalized time).
pub fn dynamics(x: &[Real; NX], u: &[Real; NU], s: Real, p: &Params, f: &mut [Real; NX]) {
    let t0: Real = Float::cos(x[2]);
    let t1: Real = u[0] * t0;
    let t2: Real = t1 * s;
    let t3: Real = Float::sin(x[2]);
    let t4: Real = u[0] * t3;
    let t5: Real = t4 * s;
    let t6: Real = p.gain * u[1];
    let t7: Real = t6 * s;
    let t8: Real = x[0] + x[1];
    let t9: Real = t8 - 5.0;
    let t10: Real = Float::max(0.0, t9);
    let t11: Real = t10 * t10;
    let t12: Real = t11 * s;
    let t13: Real = u[1] * u[1];
    let t14: Real = 0.1 * t13;
    let t15: Real = t14 * s;
    f[0] = t2;
    f[1] = t5;
    f[2] = t7;
    f[3] = t12;
    f[4] = t15;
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
    let t0: Real = Float::cos(x[2]);
    let t1: Real = u[0] * t0;
    let t2: Real = t1 * s;
    let t3: Real = Float::sin(x[2]);
    let t4: Real = u[0] * t3;
    let t5: Real = t4 * s;
    let t6: Real = p.gain * u[1];
    let t7: Real = t6 * s;
    let t8: Real = x[0] + x[1];
    let t9: Real = t8 - 5.0;
    let t10: Real = Float::max(0.0, t9);
    let t11: Real = t10 * t10;
    let t12: Real = t11 * s;
    let t13: Real = u[1] * u[1];
    let t14: Real = 0.1 * t13;
    let t15: Real = t14 * s;
    let t16: Real = -t5;
    let t17: Real = if t9 > 0.0 { 1.0 } else { 0.0 };
    let t18: Real = 2.0 * t10;
    let t19: Real = t17 * t18;
    let t20: Real = s * t19;
    let t21: Real = t0 * s;
    let t22: Real = t3 * s;
    let t23: Real = p.gain * s;
    let t24: Real = 2.0 * u[1];
    let t25: Real = 0.1 * t24;
    let t26: Real = s * t25;
    f[0] = t2;
    f[1] = t5;
    f[2] = t7;
    f[3] = t12;
    f[4] = t15;
    a[0] = t16;
    a[1] = t2;
    a[2] = t20;
    a[3] = t20;
    b[0] = t21;
    b[1] = t22;
    b[2] = t23;
    b[3] = t26;
    ds[0] = t1;
    ds[1] = t4;
    ds[2] = t6;
    ds[3] = t11;
    ds[4] = t14;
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
    dv[3] = 0.0 + a[0] * v[25];
    dv[6] = 0.0 + b[0] * lm;
    dv[7] = 0.0 + a[0] * v[29];
    dv[10] = ds[0] + a[0] * v[32];
    dv[11] = f[1];
    dv[14] = 0.0 + a[1] * v[25];
    dv[17] = 0.0 + b[1] * lm;
    dv[18] = 0.0 + a[1] * v[29];
    dv[21] = ds[1] + a[1] * v[32];
    dv[22] = f[2];
    dv[29] = 0.0 + b[2] * lm;
    dv[32] = ds[2];
    dv[33] = f[3];
    dv[34] = 0.0 + a[2] * v[1];
    dv[35] = 0.0 + a[3] * v[13];
    dv[36] = 0.0 + a[2] * v[3] + a[3] * v[14];
    dv[39] = 0.0 + a[2] * v[6] + a[3] * v[17];
    dv[40] = 0.0 + a[2] * v[7] + a[3] * v[18];
    dv[43] = ds[3] + a[2] * v[10] + a[3] * v[21];
    dv[44] = f[4];
    dv[51] = 0.0 + b[3] * lm;
    dv[54] = ds[4];
    if foh {
        dv[8] = 0.0 + b[0] * lp;
        dv[9] = 0.0 + a[0] * v[31];
        dv[19] = 0.0 + b[1] * lp;
        dv[20] = 0.0 + a[1] * v[31];
        dv[31] = 0.0 + b[2] * lp;
        dv[41] = 0.0 + a[2] * v[8] + a[3] * v[19];
        dv[42] = 0.0 + a[2] * v[9] + a[3] * v[20];
        dv[53] = 0.0 + b[3] * lp;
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
pub const CONSTRAINTS: [ConstraintInfo; 2] = [
    ConstraintInfo {
        name: "clearance",
        class: ConstraintClass::Nonconvex,
        form: ConstraintForm::NonPositive,
        rows: 1,
        count: 3,
        at: &[(1, 0), (1, 1), (1, 2), (2, 0), (2, 1), (2, 2)],
    },
    ConstraintInfo {
        name: "heading_cone",
        class: ConstraintClass::ConvexOverNonlinear,
        form: ConstraintForm::Cone(Norm::Two),
        rows: 3,
        count: 1,
        at: &[(0, 0), (1, 0), (2, 0), (3, 0)],
    },
];
/// Rows of the constraint map.
pub const CLEARANCE_ROWS: usize = 1;
/// Nonzeros of the state Jacobian.
pub const CLEARANCE_JX_NNZ: usize = 2;
/// Nonzeros of the control Jacobian.
pub const CLEARANCE_JU_NNZ: usize = 0;
/// Row of each entry of the state Jacobian.
pub const CLEARANCE_JX_ROWS: [usize; 2] = [0, 0];
/// Column of each entry of the state Jacobian.
pub const CLEARANCE_JX_COLS: [usize; 2] = [0, 1];
/// Row of each entry of the control Jacobian.
pub const CLEARANCE_JU_ROWS: [usize; 0] = [];
/// Column of each entry of the control Jacobian.
pub const CLEARANCE_JU_COLS: [usize; 0] = [];
/// Map `c` of constraint `clearance` at loop element `i`; false when `i` is out of range.
pub fn constraint_clearance(
    x: &[Real; NX],
    u: &[Real; NU],
    p: &Params,
    i: usize,
    c: &mut [Real; CLEARANCE_ROWS],
) -> bool {
    let _ = u;
    let elem_centers = match p.centers.get(i) {
        Some(v) => v,
        None => return false,
    };
    let t0: Real = x[0] - elem_centers[0];
    let t1: Real = t0 * t0;
    let t2: Real = x[1] - elem_centers[1];
    let t3: Real = t2 * t2;
    let t4: Real = t1 + t3;
    let t5: Real = Float::sqrt(t4);
    let t6: Real = 0.2 - t5;
    c[0] = t6;
    true
}
/// Map of constraint `clearance` and its sparse Jacobians; false when `i` is out of range.
#[allow(clippy::too_many_arguments)]
pub fn constraint_clearance_jacobian(
    x: &[Real; NX],
    u: &[Real; NU],
    p: &Params,
    i: usize,
    c: &mut [Real; CLEARANCE_ROWS],
    jx: &mut [Real; CLEARANCE_JX_NNZ],
    ju: &mut [Real; CLEARANCE_JU_NNZ],
) -> bool {
    let _ = u;
    let _ = ju;
    let elem_centers = match p.centers.get(i) {
        Some(v) => v,
        None => return false,
    };
    let t0: Real = x[0] - elem_centers[0];
    let t1: Real = t0 * t0;
    let t2: Real = x[1] - elem_centers[1];
    let t3: Real = t2 * t2;
    let t4: Real = t1 + t3;
    let t5: Real = Float::sqrt(t4);
    let t6: Real = 0.2 - t5;
    let t7: Real = 2.0 * t0;
    let t8: Real = 0.5 / t5;
    let t9: Real = t7 * t8;
    let t10: Real = -t9;
    let t11: Real = 2.0 * t2;
    let t12: Real = t8 * t11;
    let t13: Real = -t12;
    c[0] = t6;
    jx[0] = t10;
    jx[1] = t13;
    true
}
/// Rows of the constraint map.
pub const HEADING_CONE_ROWS: usize = 3;
/// Nonzeros of the state Jacobian.
pub const HEADING_CONE_JX_NNZ: usize = 2;
/// Nonzeros of the control Jacobian.
pub const HEADING_CONE_JU_NNZ: usize = 0;
/// Row of each entry of the state Jacobian.
pub const HEADING_CONE_JX_ROWS: [usize; 2] = [1, 2];
/// Column of each entry of the state Jacobian.
pub const HEADING_CONE_JX_COLS: [usize; 2] = [2, 0];
/// Row of each entry of the control Jacobian.
pub const HEADING_CONE_JU_ROWS: [usize; 0] = [];
/// Column of each entry of the control Jacobian.
pub const HEADING_CONE_JU_COLS: [usize; 0] = [];
/// Map `c` of constraint `heading_cone` at loop element `i`; false when `i` is out of range.
pub fn constraint_heading_cone(
    x: &[Real; NX],
    u: &[Real; NU],
    p: &Params,
    i: usize,
    c: &mut [Real; HEADING_CONE_ROWS],
) -> bool {
    let _ = u;
    let _ = p;
    let _ = i;
    let t0: Real = Float::sin(x[2]);
    c[0] = 1.5;
    c[1] = t0;
    c[2] = x[0];
    true
}
/// Map of constraint `heading_cone` and its sparse Jacobians; false when `i` is out of range.
#[allow(clippy::too_many_arguments)]
pub fn constraint_heading_cone_jacobian(
    x: &[Real; NX],
    u: &[Real; NU],
    p: &Params,
    i: usize,
    c: &mut [Real; HEADING_CONE_ROWS],
    jx: &mut [Real; HEADING_CONE_JX_NNZ],
    ju: &mut [Real; HEADING_CONE_JU_NNZ],
) -> bool {
    let _ = u;
    let _ = p;
    let _ = i;
    let _ = ju;
    let t0: Real = Float::sin(x[2]);
    let t1: Real = Float::cos(x[2]);
    c[0] = 1.5;
    c[1] = t0;
    c[2] = x[0];
    jx[0] = t1;
    jx[1] = 1.0;
    true
}
