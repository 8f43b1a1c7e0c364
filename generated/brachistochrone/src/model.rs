//! Model of `brachistochrone`: 3 states, 1 controls, 20 nodes.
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
pub const NX: usize = 3;
/// Control dimension.
pub const NU: usize = 1;
/// Number of nodes.
pub const NODES: usize = 20;
/// Components of `p` in the state vector.
pub const STATE_P: core::ops::Range<usize> = 0..2;
/// Components of `v` in the state vector.
pub const STATE_V: core::ops::Range<usize> = 2..3;
/// Components of `theta` in the control vector.
pub const CONTROL_THETA: core::ops::Range<usize> = 0..1;
/// Runtime parameters: change them without regenerating.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Params {}
impl Params {
    /// The values written in the problem description.
    pub const DEFAULT: Params = Params {};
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
    cost_weight: 0.1,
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
    lower: 0.0,
    upper: 2.0,
    guess: 2.0,
};
/// Bounds of the time-dilation factor `s`.
pub const DILATION_BOUNDS: (Real, Real) = (0.002, 2.0);
/// Lower state bounds (`None`: inactive).
pub const STATE_LOWER: [Option<Real>; NX] = [Some(0.0), Some(0.0), Some(0.0)];
/// Upper state bounds (`None`: inactive).
pub const STATE_UPPER: [Option<Real>; NX] = [Some(10.0), Some(10.0), Some(10.0)];
/// Lower control bounds (`None`: inactive).
pub const CONTROL_LOWER: [Option<Real>; NU] = [Some(0.0)];
/// Upper control bounds (`None`: inactive).
pub const CONTROL_UPPER: [Option<Real>; NU] = [Some(1.7540558982543013)];
/// Fixed initial state components (`None`: free).
pub const INITIAL_STATE: [Option<Real>; NX] = [Some(0.0), Some(10.0), Some(0.0)];
/// Fixed final state components (`None`: free).
pub const FINAL_STATE: [Option<Real>; NX] = [Some(10.0), Some(5.0), None];
/// State guess at every node.
pub const STATE_GUESS: [[Real; NX]; NODES] = [
    [0.0, 10.0, 0.0],
    [0.5263157894736842, 9.736842105263158, 0.0],
    [1.0526315789473684, 9.473684210526315, 0.0],
    [1.5789473684210527, 9.210526315789474, 0.0],
    [2.1052631578947367, 8.947368421052632, 0.0],
    [2.631578947368421, 8.68421052631579, 0.0],
    [3.1578947368421053, 8.421052631578947, 0.0],
    [3.6842105263157894, 8.157894736842106, 0.0],
    [4.2105263157894735, 7.894736842105264, 0.0],
    [4.7368421052631575, 7.631578947368421, 0.0],
    [5.263157894736842, 7.368421052631579, 0.0],
    [5.7894736842105265, 7.105263157894736, 0.0],
    [6.315789473684211, 6.842105263157895, 0.0],
    [6.842105263157895, 6.578947368421053, 0.0],
    [7.368421052631579, 6.315789473684211, 0.0],
    [7.894736842105264, 6.052631578947368, 0.0],
    [8.421052631578947, 5.7894736842105265, 0.0],
    [8.947368421052632, 5.526315789473684, 0.0],
    [9.473684210526315, 5.2631578947368425, 0.0],
    [10.0, 5.0, 0.0],
];
/// Control guess at every node.
pub const CONTROL_GUESS: [[Real; NU]; NODES] = [
    [0.08726646259971647],
    [0.17499222237101042],
    [0.26271798214230435],
    [0.3504437419135983],
    [0.4381695016848922],
    [0.5258952614561861],
    [0.6136210212274801],
    [0.701346780998774],
    [0.7890725407700679],
    [0.876798300541362],
    [0.9645240603126559],
    [1.0522498200839498],
    [1.1399755798552436],
    [1.2277013396265377],
    [1.3154270993978314],
    [1.4031528591691256],
    [1.4908786189404193],
    [1.5786043787117134],
    [1.6663301384830074],
    [1.7540558982543013],
];
/// Objective: (state component, weight) at the last node.
pub const OBJECTIVE_FINAL_STATE: [(usize, Real); 0] = [];
/// Objective: weight of the final time.
pub const OBJECTIVE_TIME: Real = 1.0;
/// CTCS integral states (each with `y(0) = 0`).
pub const CTCS_STATES: [usize; 0] = [];
/// Nonzeros of `df/dx`.
pub const A_NNZ: usize = 2;
/// Nonzeros of `df/du`.
pub const B_NNZ: usize = 3;
/// Row of each entry of `df/dx`.
pub const A_ROWS: [usize; 2] = [0, 1];
/// Column of each entry of `df/dx`.
pub const A_COLS: [usize; 2] = [2, 2];
/// Row of each entry of `df/du`.
pub const B_ROWS: [usize; 3] = [0, 1, 2];
/// Column of each entry of `df/du`.
pub const B_COLS: [usize; 3] = [0, 0, 0];
/// The dilated dynamics `f = s * f(x, u, p)` (derivative with respect to normalized time).
pub fn dynamics(x: &[Real; NX], u: &[Real; NU], s: Real, p: &Params, f: &mut [Real; NX]) {
    let _ = p;
    let t0: Real = Float::sin(u[0]);
    let t1: Real = x[2] * t0;
    let t2: Real = t1 * s;
    let t3: Real = Float::cos(u[0]);
    let t4: Real = x[2] * t3;
    let t5: Real = t4 * s;
    let t6: Real = -t5;
    let t7: Real = 9.81 * t3;
    let t8: Real = t7 * s;
    f[0] = t2;
    f[1] = t6;
    f[2] = t8;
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
    let _ = p;
    let t0: Real = Float::sin(u[0]);
    let t1: Real = x[2] * t0;
    let t2: Real = t1 * s;
    let t3: Real = Float::cos(u[0]);
    let t4: Real = x[2] * t3;
    let t5: Real = t4 * s;
    let t6: Real = -t5;
    let t7: Real = 9.81 * t3;
    let t8: Real = t7 * s;
    let t9: Real = t0 * s;
    let t10: Real = t3 * s;
    let t11: Real = -t10;
    let t12: Real = 9.81 * t0;
    let t13: Real = s * t12;
    let t14: Real = -t13;
    let t15: Real = -t4;
    f[0] = t2;
    f[1] = t6;
    f[2] = t8;
    a[0] = t9;
    a[1] = t11;
    b[0] = t5;
    b[1] = t2;
    b[2] = t14;
    ds[0] = t1;
    ds[1] = t15;
    ds[2] = t7;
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
    dv[3] = 0.0 + a[0] * v[17];
    dv[4] = 0.0 + a[0] * v[18] + b[0] * lm;
    dv[6] = ds[0] + a[0] * v[20];
    dv[7] = f[1];
    dv[10] = 0.0 + a[1] * v[17];
    dv[11] = 0.0 + a[1] * v[18] + b[1] * lm;
    dv[13] = ds[1] + a[1] * v[20];
    dv[14] = f[2];
    dv[18] = 0.0 + b[2] * lm;
    dv[20] = ds[2];
    if foh {
        dv[5] = 0.0 + a[0] * v[19] + b[0] * lp;
        dv[12] = 0.0 + a[1] * v[19] + b[1] * lp;
        dv[19] = 0.0 + b[2] * lp;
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
