//! Model of `brachistochrone_n40`: 3 states, 1 controls, 40 nodes.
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
pub const NODES: usize = 40;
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
    [0.2564102564102564, 9.871794871794872, 0.0],
    [0.5128205128205128, 9.743589743589745, 0.0],
    [0.7692307692307693, 9.615384615384615, 0.0],
    [1.0256410256410255, 9.487179487179487, 0.0],
    [1.282051282051282, 9.35897435897436, 0.0],
    [1.5384615384615385, 9.23076923076923, 0.0],
    [1.794871794871795, 9.102564102564102, 0.0],
    [2.051282051282051, 8.974358974358974, 0.0],
    [2.307692307692308, 8.846153846153847, 0.0],
    [2.564102564102564, 8.717948717948719, 0.0],
    [2.8205128205128203, 8.58974358974359, 0.0],
    [3.076923076923077, 8.461538461538462, 0.0],
    [3.333333333333333, 8.333333333333334, 0.0],
    [3.58974358974359, 8.205128205128204, 0.0],
    [3.8461538461538463, 8.076923076923077, 0.0],
    [4.102564102564102, 7.948717948717949, 0.0],
    [4.3589743589743595, 7.82051282051282, 0.0],
    [4.615384615384616, 7.692307692307692, 0.0],
    [4.871794871794871, 7.564102564102564, 0.0],
    [5.128205128205128, 7.435897435897436, 0.0],
    [5.384615384615384, 7.307692307692308, 0.0],
    [5.6410256410256405, 7.17948717948718, 0.0],
    [5.897435897435898, 7.051282051282051, 0.0],
    [6.153846153846154, 6.923076923076923, 0.0],
    [6.410256410256411, 6.794871794871795, 0.0],
    [6.666666666666666, 6.666666666666667, 0.0],
    [6.923076923076923, 6.538461538461538, 0.0],
    [7.17948717948718, 6.410256410256411, 0.0],
    [7.435897435897436, 6.282051282051282, 0.0],
    [7.6923076923076925, 6.153846153846153, 0.0],
    [7.948717948717948, 6.0256410256410255, 0.0],
    [8.205128205128204, 5.897435897435898, 0.0],
    [8.461538461538462, 5.769230769230769, 0.0],
    [8.717948717948719, 5.6410256410256405, 0.0],
    [8.974358974358974, 5.512820512820513, 0.0],
    [9.230769230769232, 5.384615384615384, 0.0],
    [9.487179487179487, 5.256410256410256, 0.0],
    [9.743589743589743, 5.128205128205129, 0.0],
    [10.0, 5.0, 0.0],
];
/// Control guess at every node.
pub const CONTROL_GUESS: [[Real; NU]; NODES] = [
    [0.08726646259971647],
    [0.13000465325752636],
    [0.17274284391533623],
    [0.2154810345731461],
    [0.258219225230956],
    [0.3009574158887658],
    [0.3436956065465757],
    [0.3864337972043856],
    [0.42917198786219546],
    [0.47191017852000533],
    [0.5146483691778151],
    [0.557386559835625],
    [0.6001247504934349],
    [0.6428629411512448],
    [0.6856011318090547],
    [0.7283393224668646],
    [0.7710775131246744],
    [0.8138157037824842],
    [0.8565538944402942],
    [0.899292085098104],
    [0.9420302757559138],
    [0.9847684664137237],
    [1.0275066570715337],
    [1.0702448477293434],
    [1.1129830383871533],
    [1.1557212290449632],
    [1.198459419702773],
    [1.2411976103605828],
    [1.2839358010183928],
    [1.3266739916762027],
    [1.3694121823340126],
    [1.4121503729918223],
    [1.4548885636496323],
    [1.497626754307442],
    [1.540364944965252],
    [1.5831031356230618],
    [1.6258413262808717],
    [1.6685795169386815],
    [1.7113177075964914],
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
