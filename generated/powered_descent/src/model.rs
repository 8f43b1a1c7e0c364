//! Model of `powered_descent`: 8 states, 3 controls, 10 nodes.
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
pub const NX: usize = 8;
/// Control dimension.
pub const NU: usize = 3;
/// Number of nodes.
pub const NODES: usize = 10;
/// Components of `p` in the state vector.
pub const STATE_P: core::ops::Range<usize> = 0..3;
/// Components of `v` in the state vector.
pub const STATE_V: core::ops::Range<usize> = 3..6;
/// Components of `mass` in the state vector.
pub const STATE_MASS: core::ops::Range<usize> = 6..7;
/// Components of `ctcs_path` in the state vector.
pub const STATE_CTCS_PATH: core::ops::Range<usize> = 7..8;
/// Components of `thrust` in the control vector.
pub const CONTROL_THRUST: core::ops::Range<usize> = 0..3;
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
    discretization: Hold::Zoh,
    substeps: 10,
    max_iterations: 200,
    trust_region_weight: 0.1,
    virtual_control_weight: 1.0,
    virtual_buffer_weight: 1.0,
    cost_weight: 0.01,
    tol_trust_region: 1e-6,
    tol_virtual_control: 1e-8,
    tol_virtual_buffer: 0.0001,
    ctcs_tolerance: 1e-6,
    trust_region_factor: 2.0,
    max_weight_scaling: 100.0,
    equilibration: true,
    refinement: true,
    refinement_tolerance: None,
    subproblem_tolerance: None,
    endgame_step: 0.0001,
    endgame_tolerance: Some(1e-10),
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
    upper: 100.0,
    guess: 95.0,
};
/// Bounds of the time-dilation factor `s`.
pub const DILATION_BOUNDS: (Real, Real) = (0.1, 100.0);
/// Lower state bounds (`None`: inactive).
pub const STATE_LOWER: [Option<Real>; NX] = [
    Some(-3000.0),
    Some(-3000.0),
    Some(0.0),
    Some(-138.89),
    Some(-138.89),
    Some(-138.89),
    Some(1505.0),
    None,
];
/// Upper state bounds (`None`: inactive).
pub const STATE_UPPER: [Option<Real>; NX] = [
    Some(3000.0),
    Some(3000.0),
    Some(3000.0),
    Some(138.89),
    Some(138.89),
    Some(138.89),
    Some(1905.0),
    None,
];
/// Lower control bounds (`None`: inactive).
pub const CONTROL_LOWER: [Option<Real>; NU] = [Some(-18600.0), Some(-18600.0), Some(-18600.0)];
/// Upper control bounds (`None`: inactive).
pub const CONTROL_UPPER: [Option<Real>; NU] = [Some(18600.0), Some(18600.0), Some(18600.0)];
/// Fixed initial state components (`None`: free).
pub const INITIAL_STATE: [Option<Real>; NX] = [
    Some(2000.0),
    Some(0.0),
    Some(1500.0),
    Some(80.0),
    Some(30.0),
    Some(-75.0),
    Some(1905.0),
    Some(0.0),
];
/// Fixed final state components (`None`: free).
pub const FINAL_STATE: [Option<Real>; NX] = [
    Some(0.0),
    Some(0.0),
    Some(0.0),
    Some(0.0),
    Some(0.0),
    Some(0.0),
    None,
    None,
];
/// State guess at every node.
pub const STATE_GUESS: [[Real; NX]; NODES] = [
    [2000.0, 0.0, 1500.0, 80.0, 30.0, -75.0, 1905.0, 0.0],
    [
        1777.7777777777778,
        0.0,
        1333.3333333333333,
        71.11111111111111,
        26.666666666666668,
        -66.66666666666667,
        1905.0,
        0.0,
    ],
    [
        1555.5555555555557,
        0.0,
        1166.6666666666667,
        62.22222222222222,
        23.333333333333336,
        -58.333333333333336,
        1905.0,
        0.0,
    ],
    [
        1333.3333333333335,
        0.0,
        1000.0,
        53.333333333333336,
        20.0,
        -50.0,
        1905.0,
        0.0,
    ],
    [
        1111.1111111111113,
        0.0,
        833.3333333333334,
        44.44444444444444,
        16.666666666666668,
        -41.66666666666667,
        1905.0,
        0.0,
    ],
    [
        888.8888888888889,
        0.0,
        666.6666666666666,
        35.55555555555556,
        13.333333333333332,
        -33.33333333333333,
        1905.0,
        0.0,
    ],
    [
        666.6666666666667,
        0.0,
        500.0,
        26.66666666666667,
        10.0,
        -25.0,
        1905.0,
        0.0,
    ],
    [
        444.44444444444434,
        0.0,
        333.33333333333326,
        17.77777777777778,
        6.666666666666668,
        -16.666666666666664,
        1905.0,
        0.0,
    ],
    [
        222.2222222222224,
        0.0,
        166.66666666666674,
        8.888888888888886,
        3.3333333333333357,
        -8.333333333333343,
        1905.0,
        0.0,
    ],
    [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1905.0, 0.0],
];
/// Control guess at every node.
pub const CONTROL_GUESS: [[Real; NU]; NODES] = [
    [0.0, 0.0, 7070.0],
    [0.0, 0.0, 7070.0],
    [0.0, 0.0, 7070.0],
    [0.0, 0.0, 7070.0],
    [0.0, 0.0, 7070.0],
    [0.0, 0.0, 7070.0],
    [0.0, 0.0, 7070.0],
    [0.0, 0.0, 7070.0],
    [0.0, 0.0, 7070.0],
    [0.0, 0.0, 7070.0],
];
/// Objective: (state component, weight) at the last node.
pub const OBJECTIVE_FINAL_STATE: [(usize, Real); 1] = [(6, -1.0)];
/// Objective: weight of the final time.
pub const OBJECTIVE_TIME: Real = 0.0;
/// CTCS integral states (each with `y(0) = 0`).
pub const CTCS_STATES: [usize; 1] = [7];
/// Nonzeros of `df/dx`.
pub const A_NNZ: usize = 9;
/// Nonzeros of `df/du`.
pub const B_NNZ: usize = 9;
/// Row of each entry of `df/dx`.
pub const A_ROWS: [usize; 9] = [0, 1, 2, 3, 4, 5, 7, 7, 7];
/// Column of each entry of `df/dx`.
pub const A_COLS: [usize; 9] = [3, 4, 5, 6, 6, 6, 0, 1, 2];
/// Row of each entry of `df/du`.
pub const B_ROWS: [usize; 9] = [3, 4, 5, 6, 6, 6, 7, 7, 7];
/// Column of each entry of `df/du`.
pub const B_COLS: [usize; 9] = [0, 1, 2, 0, 1, 2, 0, 1, 2];
/// The dilated dynamics `f = s * f(x, u, p)` (derivative with respect to normalized time).
pub fn dynamics(x: &[Real; NX], u: &[Real; NU], s: Real, p: &Params, f: &mut [Real; NX]) {
    let _ = p;
    let t0: Real = x[3] * s;
    let t1: Real = x[4] * s;
    let t2: Real = x[5] * s;
    let t3: Real = u[0] / x[6];
    let t4: Real = t3 * s;
    let t5: Real = u[1] / x[6];
    let t6: Real = t5 * s;
    let t7: Real = u[2] / x[6];
    let t8: Real = (-3.7114) + t7;
    let t9: Real = t8 * s;
    let t10: Real = u[2] * u[2];
    let t11: Real = u[0] * u[0];
    let t12: Real = u[1] * u[1];
    let t13: Real = t11 + t12;
    let t14: Real = t10 + t13;
    let t15: Real = Float::sqrt(t14);
    let t16: Real = (-0.0005086281851441083) * t15;
    let t17: Real = t16 * s;
    let t18: Real = x[0] * x[0];
    let t19: Real = x[1] * x[1];
    let t20: Real = t18 + t19;
    let t21: Real = Float::sqrt(t20);
    let t22: Real = t21 / 3000.0;
    let t23: Real = 14.300666256711896 * x[2];
    let t24: Real = t23 / 3000.0;
    let t25: Real = t22 - t24;
    let t26: Real = Float::max(0.0, t25);
    let t27: Real = t26 * t26;
    let t28: Real = 0.766044443118978 * t15;
    let t29: Real = t28 / 13258.1771;
    let t30: Real = u[2] / 13258.1771;
    let t31: Real = t29 - t30;
    let t32: Real = Float::max(0.0, t31);
    let t33: Real = t32 * t32;
    let t34: Real = t15 / 13258.1771;
    let t35: Real = t34 - 1.0;
    let t36: Real = Float::max(0.0, t35);
    let t37: Real = t36 * t36;
    let t38: Real = t15 / 4971.8164;
    let t39: Real = 1.0 - t38;
    let t40: Real = Float::max(0.0, t39);
    let t41: Real = t40 * t40;
    let t42: Real = t37 + t41;
    let t43: Real = t33 + t42;
    let t44: Real = t27 + t43;
    let t45: Real = t44 * s;
    f[0] = t0;
    f[1] = t1;
    f[2] = t2;
    f[3] = t4;
    f[4] = t6;
    f[5] = t9;
    f[6] = t17;
    f[7] = t45;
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
    let t0: Real = x[3] * s;
    let t1: Real = x[4] * s;
    let t2: Real = x[5] * s;
    let t3: Real = u[0] / x[6];
    let t4: Real = t3 * s;
    let t5: Real = u[1] / x[6];
    let t6: Real = t5 * s;
    let t7: Real = u[2] / x[6];
    let t8: Real = (-3.7114) + t7;
    let t9: Real = t8 * s;
    let t10: Real = u[2] * u[2];
    let t11: Real = u[0] * u[0];
    let t12: Real = u[1] * u[1];
    let t13: Real = t11 + t12;
    let t14: Real = t10 + t13;
    let t15: Real = Float::sqrt(t14);
    let t16: Real = (-0.0005086281851441083) * t15;
    let t17: Real = t16 * s;
    let t18: Real = x[0] * x[0];
    let t19: Real = x[1] * x[1];
    let t20: Real = t18 + t19;
    let t21: Real = Float::sqrt(t20);
    let t22: Real = t21 / 3000.0;
    let t23: Real = 14.300666256711896 * x[2];
    let t24: Real = t23 / 3000.0;
    let t25: Real = t22 - t24;
    let t26: Real = Float::max(0.0, t25);
    let t27: Real = t26 * t26;
    let t28: Real = 0.766044443118978 * t15;
    let t29: Real = t28 / 13258.1771;
    let t30: Real = u[2] / 13258.1771;
    let t31: Real = t29 - t30;
    let t32: Real = Float::max(0.0, t31);
    let t33: Real = t32 * t32;
    let t34: Real = t15 / 13258.1771;
    let t35: Real = t34 - 1.0;
    let t36: Real = Float::max(0.0, t35);
    let t37: Real = t36 * t36;
    let t38: Real = t15 / 4971.8164;
    let t39: Real = 1.0 - t38;
    let t40: Real = Float::max(0.0, t39);
    let t41: Real = t40 * t40;
    let t42: Real = t37 + t41;
    let t43: Real = t33 + t42;
    let t44: Real = t27 + t43;
    let t45: Real = t44 * s;
    let t46: Real = t3 / x[6];
    let t47: Real = s * t46;
    let t48: Real = -t47;
    let t49: Real = t5 / x[6];
    let t50: Real = s * t49;
    let t51: Real = -t50;
    let t52: Real = t7 / x[6];
    let t53: Real = s * t52;
    let t54: Real = -t53;
    let t55: Real = 2.0 * x[0];
    let t56: Real = 0.5 / t21;
    let t57: Real = t55 * t56;
    let t58: Real = t57 / 3000.0;
    let t59: Real = if t25 > 0.0 { 1.0 } else { 0.0 };
    let t60: Real = t58 * t59;
    let t61: Real = 2.0 * t26;
    let t62: Real = t60 * t61;
    let t63: Real = s * t62;
    let t64: Real = 2.0 * x[1];
    let t65: Real = t56 * t64;
    let t66: Real = t65 / 3000.0;
    let t67: Real = t59 * t66;
    let t68: Real = t61 * t67;
    let t69: Real = s * t68;
    let t70: Real = (-0.004766888752237299) * t59;
    let t71: Real = t61 * t70;
    let t72: Real = s * t71;
    let t73: Real = 1.0 / x[6];
    let t74: Real = s * t73;
    let t75: Real = 2.0 * u[0];
    let t76: Real = 0.5 / t15;
    let t77: Real = t75 * t76;
    let t78: Real = (-0.0005086281851441083) * t77;
    let t79: Real = s * t78;
    let t80: Real = 2.0 * u[1];
    let t81: Real = t76 * t80;
    let t82: Real = (-0.0005086281851441083) * t81;
    let t83: Real = s * t82;
    let t84: Real = 2.0 * u[2];
    let t85: Real = t76 * t84;
    let t86: Real = (-0.0005086281851441083) * t85;
    let t87: Real = s * t86;
    let t88: Real = 0.766044443118978 * t77;
    let t89: Real = t88 / 13258.1771;
    let t90: Real = if t31 > 0.0 { 1.0 } else { 0.0 };
    let t91: Real = t89 * t90;
    let t92: Real = 2.0 * t32;
    let t93: Real = t91 * t92;
    let t94: Real = t77 / 13258.1771;
    let t95: Real = if t35 > 0.0 { 1.0 } else { 0.0 };
    let t96: Real = t94 * t95;
    let t97: Real = 2.0 * t36;
    let t98: Real = t96 * t97;
    let t99: Real = t77 / 4971.8164;
    let t100: Real = if t39 > 0.0 { 1.0 } else { 0.0 };
    let t101: Real = t99 * t100;
    let t102: Real = 2.0 * t40;
    let t103: Real = t101 * t102;
    let t104: Real = t98 - t103;
    let t105: Real = t93 + t104;
    let t106: Real = s * t105;
    let t107: Real = 0.766044443118978 * t81;
    let t108: Real = t107 / 13258.1771;
    let t109: Real = t90 * t108;
    let t110: Real = t92 * t109;
    let t111: Real = t81 / 13258.1771;
    let t112: Real = t95 * t111;
    let t113: Real = t97 * t112;
    let t114: Real = t81 / 4971.8164;
    let t115: Real = t100 * t114;
    let t116: Real = t102 * t115;
    let t117: Real = t113 - t116;
    let t118: Real = t110 + t117;
    let t119: Real = s * t118;
    let t120: Real = 0.766044443118978 * t85;
    let t121: Real = t120 / 13258.1771;
    let t122: Real = t121 - 7.542515026443566e-5;
    let t123: Real = t90 * t122;
    let t124: Real = t92 * t123;
    let t125: Real = t85 / 13258.1771;
    let t126: Real = t95 * t125;
    let t127: Real = t97 * t126;
    let t128: Real = t85 / 4971.8164;
    let t129: Real = t100 * t128;
    let t130: Real = t102 * t129;
    let t131: Real = t127 - t130;
    let t132: Real = t124 + t131;
    let t133: Real = s * t132;
    f[0] = t0;
    f[1] = t1;
    f[2] = t2;
    f[3] = t4;
    f[4] = t6;
    f[5] = t9;
    f[6] = t17;
    f[7] = t45;
    a[0] = s;
    a[1] = s;
    a[2] = s;
    a[3] = t48;
    a[4] = t51;
    a[5] = t54;
    a[6] = t63;
    a[7] = t69;
    a[8] = t72;
    b[0] = t74;
    b[1] = t74;
    b[2] = t74;
    b[3] = t79;
    b[4] = t83;
    b[5] = t87;
    b[6] = t106;
    b[7] = t119;
    b[8] = t133;
    ds[0] = x[3];
    ds[1] = x[4];
    ds[2] = x[5];
    ds[3] = t3;
    ds[4] = t5;
    ds[5] = t8;
    ds[6] = t16;
    ds[7] = t44;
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
    dv[4] = 0.0 + a[0] * v[52];
    dv[7] = 0.0 + a[0] * v[55];
    dv[9] = 0.0 + a[0] * v[57];
    dv[10] = 0.0 + a[0] * v[58];
    dv[11] = 0.0 + a[0] * v[59];
    dv[15] = ds[0] + a[0] * v[63];
    dv[16] = f[1];
    dv[21] = 0.0 + a[1] * v[69];
    dv[23] = 0.0 + a[1] * v[71];
    dv[25] = 0.0 + a[1] * v[73];
    dv[26] = 0.0 + a[1] * v[74];
    dv[27] = 0.0 + a[1] * v[75];
    dv[31] = ds[1] + a[1] * v[79];
    dv[32] = f[2];
    dv[38] = 0.0 + a[2] * v[86];
    dv[39] = 0.0 + a[2] * v[87];
    dv[41] = 0.0 + a[2] * v[89];
    dv[42] = 0.0 + a[2] * v[90];
    dv[43] = 0.0 + a[2] * v[91];
    dv[47] = ds[2] + a[2] * v[95];
    dv[48] = f[3];
    dv[55] = 0.0 + a[3] * v[103];
    dv[57] = 0.0 + a[3] * v[105] + b[0] * lm;
    dv[58] = 0.0 + a[3] * v[106];
    dv[59] = 0.0 + a[3] * v[107];
    dv[63] = ds[3] + a[3] * v[111];
    dv[64] = f[4];
    dv[71] = 0.0 + a[4] * v[103];
    dv[73] = 0.0 + a[4] * v[105];
    dv[74] = 0.0 + a[4] * v[106] + b[1] * lm;
    dv[75] = 0.0 + a[4] * v[107];
    dv[79] = ds[4] + a[4] * v[111];
    dv[80] = f[5];
    dv[87] = 0.0 + a[5] * v[103];
    dv[89] = 0.0 + a[5] * v[105];
    dv[90] = 0.0 + a[5] * v[106];
    dv[91] = 0.0 + a[5] * v[107] + b[2] * lm;
    dv[95] = ds[5] + a[5] * v[111];
    dv[96] = f[6];
    dv[105] = 0.0 + b[3] * lm;
    dv[106] = 0.0 + b[4] * lm;
    dv[107] = 0.0 + b[5] * lm;
    dv[111] = ds[6];
    dv[112] = f[7];
    dv[113] = 0.0 + a[6] * v[1];
    dv[114] = 0.0 + a[7] * v[18];
    dv[115] = 0.0 + a[8] * v[35];
    dv[116] = 0.0 + a[6] * v[4];
    dv[117] = 0.0 + a[7] * v[21];
    dv[118] = 0.0 + a[8] * v[38];
    dv[119] = 0.0 + a[6] * v[7] + a[7] * v[23] + a[8] * v[39];
    dv[121] = 0.0 + a[6] * v[9] + a[7] * v[25] + a[8] * v[41] + b[6] * lm;
    dv[122] = 0.0 + a[6] * v[10] + a[7] * v[26] + a[8] * v[42] + b[7] * lm;
    dv[123] = 0.0 + a[6] * v[11] + a[7] * v[27] + a[8] * v[43] + b[8] * lm;
    dv[127] = ds[7] + a[6] * v[15] + a[7] * v[31] + a[8] * v[47];
    if foh {
        dv[12] = 0.0 + a[0] * v[60];
        dv[13] = 0.0 + a[0] * v[61];
        dv[14] = 0.0 + a[0] * v[62];
        dv[28] = 0.0 + a[1] * v[76];
        dv[29] = 0.0 + a[1] * v[77];
        dv[30] = 0.0 + a[1] * v[78];
        dv[44] = 0.0 + a[2] * v[92];
        dv[45] = 0.0 + a[2] * v[93];
        dv[46] = 0.0 + a[2] * v[94];
        dv[60] = 0.0 + a[3] * v[108] + b[0] * lp;
        dv[61] = 0.0 + a[3] * v[109];
        dv[62] = 0.0 + a[3] * v[110];
        dv[76] = 0.0 + a[4] * v[108];
        dv[77] = 0.0 + a[4] * v[109] + b[1] * lp;
        dv[78] = 0.0 + a[4] * v[110];
        dv[92] = 0.0 + a[5] * v[108];
        dv[93] = 0.0 + a[5] * v[109];
        dv[94] = 0.0 + a[5] * v[110] + b[2] * lp;
        dv[108] = 0.0 + b[3] * lp;
        dv[109] = 0.0 + b[4] * lp;
        dv[110] = 0.0 + b[5] * lp;
        dv[124] = 0.0 + a[6] * v[12] + a[7] * v[28] + a[8] * v[44] + b[6] * lp;
        dv[125] = 0.0 + a[6] * v[13] + a[7] * v[29] + a[8] * v[45] + b[7] * lp;
        dv[126] = 0.0 + a[6] * v[14] + a[7] * v[30] + a[8] * v[46] + b[8] * lp;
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
