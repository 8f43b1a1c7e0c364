//! Model of `parking`: 5 states, 2 controls, 20 nodes.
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
pub const NODES: usize = 20;
/// Components of `p` in the state vector.
pub const STATE_P: core::ops::Range<usize> = 0..2;
/// Components of `heading` in the state vector.
pub const STATE_HEADING: core::ops::Range<usize> = 2..3;
/// Components of `speed` in the state vector.
pub const STATE_SPEED: core::ops::Range<usize> = 3..4;
/// Components of `ctcs_path` in the state vector.
pub const STATE_CTCS_PATH: core::ops::Range<usize> = 4..5;
/// Components of `accel` in the control vector.
pub const CONTROL_ACCEL: core::ops::Range<usize> = 0..1;
/// Components of `steer` in the control vector.
pub const CONTROL_STEER: core::ops::Range<usize> = 1..2;
/// Runtime parameters: change them without regenerating.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Params {
    /// Runtime parameter `obstacles`.
    pub obstacles: [[Real; 2]; 4],
    /// Runtime parameter `curb`.
    pub curb: Real,
}
impl Params {
    /// The values written in the problem description.
    pub const DEFAULT: Params = Params {
        obstacles: [[-3.5, 0.0], [-1.0, 0.0], [7.5, 0.0], [10.0, 0.0]],
        curb: -0.3,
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
    virtual_control_weight: 1000.0,
    virtual_buffer_weight: 1.0,
    cost_weight: 1.0,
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
    upper: 30.0,
    guess: 12.0,
};
/// Bounds of the time-dilation factor `s`.
pub const DILATION_BOUNDS: (Real, Real) = (0.03, 30.0);
/// Lower state bounds (`None`: inactive).
pub const STATE_LOWER: [Option<Real>; NX] = [
    Some(-10.0),
    Some(-1.0),
    Some(-1.5707963267948966),
    Some(-2.0),
    None,
];
/// Upper state bounds (`None`: inactive).
pub const STATE_UPPER: [Option<Real>; NX] = [
    Some(20.0),
    Some(6.0),
    Some(1.5707963267948966),
    Some(2.0),
    None,
];
/// Lower control bounds (`None`: inactive).
pub const CONTROL_LOWER: [Option<Real>; NU] = [Some(-2.0), Some(-0.6)];
/// Upper control bounds (`None`: inactive).
pub const CONTROL_UPPER: [Option<Real>; NU] = [Some(2.0), Some(0.6)];
/// Fixed initial state components (`None`: free).
pub const INITIAL_STATE: [Option<Real>; NX] =
    [Some(7.5), Some(3.0), Some(0.0), Some(0.0), Some(0.0)];
/// Fixed final state components (`None`: free).
pub const FINAL_STATE: [Option<Real>; NX] = [Some(1.75), Some(0.0), Some(0.0), Some(0.0), None];
/// State guess at every node.
pub const STATE_GUESS: [[Real; NX]; NODES] = [
    [7.5, 3.0, 0.0, -1.0, 0.0],
    [7.1, 2.85, 0.05, -1.0, 0.0],
    [6.7, 2.7, 0.1, -1.0, 0.0],
    [6.3, 2.55, 0.15, -1.0, 0.0],
    [5.9, 2.4, 0.2, -1.0, 0.0],
    [5.5, 2.25, 0.25, -1.0, 0.0],
    [5.1, 2.1, 0.3, -1.0, 0.0],
    [4.7, 1.9500000000000002, 0.35, -1.0, 0.0],
    [4.3, 1.7999999999999998, 0.4, -1.0, 0.0],
    [3.9, 1.65, 0.45, -1.0, 0.0],
    [3.5, 1.5, 0.5, -1.0, 0.0],
    [
        3.3055555555555554,
        1.3333333333333333,
        0.4444444444444444,
        -1.0,
        0.0,
    ],
    [
        3.111111111111111,
        1.1666666666666667,
        0.3888888888888889,
        -1.0,
        0.0,
    ],
    [2.916666666666667, 1.0, 0.33333333333333337, -1.0, 0.0],
    [
        2.7222222222222223,
        0.8333333333333334,
        0.2777777777777778,
        -1.0,
        0.0,
    ],
    [
        2.5277777777777777,
        0.6666666666666666,
        0.2222222222222222,
        -1.0,
        0.0,
    ],
    [2.3333333333333335, 0.5, 0.16666666666666669, -1.0, 0.0],
    [
        2.138888888888889,
        0.33333333333333326,
        0.1111111111111111,
        -1.0,
        0.0,
    ],
    [
        1.9444444444444446,
        0.16666666666666674,
        0.05555555555555558,
        -1.0,
        0.0,
    ],
    [1.75, 0.0, 0.0, -1.0, 0.0],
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
    [0.0, 0.0],
    [0.0, 0.0],
    [0.0, 0.0],
    [0.0, 0.0],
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
pub const CTCS_STATES: [usize; 1] = [4];
/// Nonzeros of `df/dx`.
pub const A_NNZ: usize = 9;
/// Nonzeros of `df/du`.
pub const B_NNZ: usize = 2;
/// Row of each entry of `df/dx`.
pub const A_ROWS: [usize; 9] = [0, 0, 1, 1, 2, 4, 4, 4, 4];
/// Column of each entry of `df/dx`.
pub const A_COLS: [usize; 9] = [2, 3, 2, 3, 3, 0, 1, 2, 3];
/// Row of each entry of `df/du`.
pub const B_ROWS: [usize; 2] = [2, 3];
/// Column of each entry of `df/du`.
pub const B_COLS: [usize; 2] = [1, 0];
/// The dilated dynamics `f = s * f(x, u, p)` (derivative with respect to normalized time).
pub fn dynamics(x: &[Real; NX], u: &[Real; NU], s: Real, p: &Params, f: &mut [Real; NX]) {
    let t0: Real = Float::cos(x[2]);
    let t1: Real = t0 * x[3];
    let t2: Real = t1 * s;
    let t3: Real = Float::sin(x[2]);
    let t4: Real = t3 * x[3];
    let t5: Real = t4 * s;
    let t6: Real = Float::tan(u[1]);
    let t7: Real = x[3] * t6;
    let t8: Real = t7 / 2.5;
    let t9: Real = t8 * s;
    let t10: Real = u[0] * s;
    let t11: Real = 2.5 * t3;
    let t12: Real = x[1] + t11;
    let t13: Real = p.curb - t12;
    let t14: Real = Float::max(0.0, t13);
    let t15: Real = t14 * t14;
    let t16: Real = p.curb - x[1];
    let t17: Real = Float::max(0.0, t16);
    let t18: Real = t17 * t17;
    let t19: Real = (-2.0) - x[3];
    let t20: Real = Float::max(0.0, t19);
    let t21: Real = t20 * t20;
    let t22: Real = x[3] - 2.0;
    let t23: Real = Float::max(0.0, t22);
    let t24: Real = t23 * t23;
    let t25: Real = (-1.5707963267948966) - x[2];
    let t26: Real = Float::max(0.0, t25);
    let t27: Real = t26 * t26;
    let t28: Real = x[2] - 1.5707963267948966;
    let t29: Real = Float::max(0.0, t28);
    let t30: Real = t29 * t29;
    let t31: Real = (-1.0) - x[1];
    let t32: Real = Float::max(0.0, t31);
    let t33: Real = t32 * t32;
    let t34: Real = x[1] - 6.0;
    let t35: Real = Float::max(0.0, t34);
    let t36: Real = t35 * t35;
    let t37: Real = x[0] - 20.0;
    let t38: Real = Float::max(0.0, t37);
    let t39: Real = t38 * t38;
    let t40: Real = (-10.0) - x[0];
    let t41: Real = Float::max(0.0, t40);
    let t42: Real = t41 * t41;
    let t43: Real = t39 + t42;
    let t44: Real = t36 + t43;
    let t45: Real = t33 + t44;
    let t46: Real = t30 + t45;
    let t47: Real = t27 + t46;
    let t48: Real = t24 + t47;
    let t49: Real = t21 + t48;
    let t50: Real = t18 + t49;
    let t51: Real = t15 + t50;
    let t52: Real = t51 * s;
    f[0] = t2;
    f[1] = t5;
    f[2] = t9;
    f[3] = t10;
    f[4] = t52;
    for elem_obstacles in p.obstacles.iter() {
        let t53: Real = x[0] - elem_obstacles[0];
        let t54: Real = t53 * t53;
        let t55: Real = x[1] - elem_obstacles[1];
        let t56: Real = t55 * t55;
        let t57: Real = t54 + t56;
        let t58: Real = Float::sqrt(t57);
        let t59: Real = 2.0 - t58;
        let t60: Real = Float::max(0.0, t59);
        let t61: Real = t60 * t60;
        let t62: Real = t61 * s;
        f[4] += t62;
    }
    let t63: Real = 2.5 * t0;
    let t64: Real = x[0] + t63;
    for elem_obstacles in p.obstacles.iter() {
        let t65: Real = t64 - elem_obstacles[0];
        let t66: Real = t65 * t65;
        let t67: Real = t12 - elem_obstacles[1];
        let t68: Real = t67 * t67;
        let t69: Real = t66 + t68;
        let t70: Real = Float::sqrt(t69);
        let t71: Real = 2.0 - t70;
        let t72: Real = Float::max(0.0, t71);
        let t73: Real = t72 * t72;
        let t74: Real = t73 * s;
        f[4] += t74;
    }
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
    let t1: Real = t0 * x[3];
    let t2: Real = t1 * s;
    let t3: Real = Float::sin(x[2]);
    let t4: Real = t3 * x[3];
    let t5: Real = t4 * s;
    let t6: Real = Float::tan(u[1]);
    let t7: Real = x[3] * t6;
    let t8: Real = t7 / 2.5;
    let t9: Real = t8 * s;
    let t10: Real = u[0] * s;
    let t11: Real = 2.5 * t3;
    let t12: Real = x[1] + t11;
    let t13: Real = p.curb - t12;
    let t14: Real = Float::max(0.0, t13);
    let t15: Real = t14 * t14;
    let t16: Real = p.curb - x[1];
    let t17: Real = Float::max(0.0, t16);
    let t18: Real = t17 * t17;
    let t19: Real = (-2.0) - x[3];
    let t20: Real = Float::max(0.0, t19);
    let t21: Real = t20 * t20;
    let t22: Real = x[3] - 2.0;
    let t23: Real = Float::max(0.0, t22);
    let t24: Real = t23 * t23;
    let t25: Real = (-1.5707963267948966) - x[2];
    let t26: Real = Float::max(0.0, t25);
    let t27: Real = t26 * t26;
    let t28: Real = x[2] - 1.5707963267948966;
    let t29: Real = Float::max(0.0, t28);
    let t30: Real = t29 * t29;
    let t31: Real = (-1.0) - x[1];
    let t32: Real = Float::max(0.0, t31);
    let t33: Real = t32 * t32;
    let t34: Real = x[1] - 6.0;
    let t35: Real = Float::max(0.0, t34);
    let t36: Real = t35 * t35;
    let t37: Real = x[0] - 20.0;
    let t38: Real = Float::max(0.0, t37);
    let t39: Real = t38 * t38;
    let t40: Real = (-10.0) - x[0];
    let t41: Real = Float::max(0.0, t40);
    let t42: Real = t41 * t41;
    let t43: Real = t39 + t42;
    let t44: Real = t36 + t43;
    let t45: Real = t33 + t44;
    let t46: Real = t30 + t45;
    let t47: Real = t27 + t46;
    let t48: Real = t24 + t47;
    let t49: Real = t21 + t48;
    let t50: Real = t18 + t49;
    let t51: Real = t15 + t50;
    let t52: Real = t51 * s;
    let t53: Real = -t5;
    let t54: Real = t0 * s;
    let t55: Real = t3 * s;
    let t56: Real = t6 / 2.5;
    let t57: Real = s * t56;
    let t58: Real = if t37 > 0.0 { 1.0 } else { 0.0 };
    let t59: Real = 2.0 * t38;
    let t60: Real = t58 * t59;
    let t61: Real = if t40 > 0.0 { 1.0 } else { 0.0 };
    let t62: Real = 2.0 * t41;
    let t63: Real = t61 * t62;
    let t64: Real = t60 - t63;
    let t65: Real = s * t64;
    let t66: Real = if t34 > 0.0 { 1.0 } else { 0.0 };
    let t67: Real = 2.0 * t35;
    let t68: Real = t66 * t67;
    let t69: Real = if t31 > 0.0 { 1.0 } else { 0.0 };
    let t70: Real = 2.0 * t32;
    let t71: Real = t69 * t70;
    let t72: Real = t68 - t71;
    let t73: Real = if t16 > 0.0 { 1.0 } else { 0.0 };
    let t74: Real = 2.0 * t17;
    let t75: Real = t73 * t74;
    let t76: Real = t72 - t75;
    let t77: Real = if t13 > 0.0 { 1.0 } else { 0.0 };
    let t78: Real = 2.0 * t14;
    let t79: Real = t77 * t78;
    let t80: Real = t76 - t79;
    let t81: Real = s * t80;
    let t82: Real = if t28 > 0.0 { 1.0 } else { 0.0 };
    let t83: Real = 2.0 * t29;
    let t84: Real = t82 * t83;
    let t85: Real = if t25 > 0.0 { 1.0 } else { 0.0 };
    let t86: Real = 2.0 * t26;
    let t87: Real = t85 * t86;
    let t88: Real = t84 - t87;
    let t89: Real = 2.5 * t0;
    let t90: Real = t89 * t77;
    let t91: Real = t78 * t90;
    let t92: Real = t88 - t91;
    let t93: Real = s * t92;
    let t94: Real = if t22 > 0.0 { 1.0 } else { 0.0 };
    let t95: Real = 2.0 * t23;
    let t96: Real = t94 * t95;
    let t97: Real = if t19 > 0.0 { 1.0 } else { 0.0 };
    let t98: Real = 2.0 * t20;
    let t99: Real = t97 * t98;
    let t100: Real = t96 - t99;
    let t101: Real = s * t100;
    let t102: Real = t6 * t6;
    let t103: Real = 1.0 + t102;
    let t104: Real = x[3] * t103;
    let t105: Real = t104 / 2.5;
    let t106: Real = s * t105;
    f[0] = t2;
    f[1] = t5;
    f[2] = t9;
    f[3] = t10;
    f[4] = t52;
    a[0] = t53;
    a[1] = t54;
    a[2] = t2;
    a[3] = t55;
    a[4] = t57;
    a[5] = t65;
    a[6] = t81;
    a[7] = t93;
    a[8] = t101;
    b[0] = t106;
    b[1] = s;
    ds[0] = t1;
    ds[1] = t4;
    ds[2] = t8;
    ds[3] = u[0];
    ds[4] = t51;
    for elem_obstacles in p.obstacles.iter() {
        let t107: Real = x[0] - elem_obstacles[0];
        let t108: Real = t107 * t107;
        let t109: Real = x[1] - elem_obstacles[1];
        let t110: Real = t109 * t109;
        let t111: Real = t108 + t110;
        let t112: Real = Float::sqrt(t111);
        let t113: Real = 2.0 - t112;
        let t114: Real = Float::max(0.0, t113);
        let t115: Real = t114 * t114;
        let t116: Real = t115 * s;
        let t117: Real = 2.0 * t107;
        let t118: Real = 0.5 / t112;
        let t119: Real = t117 * t118;
        let t120: Real = if t113 > 0.0 { 1.0 } else { 0.0 };
        let t121: Real = t119 * t120;
        let t122: Real = 2.0 * t114;
        let t123: Real = t121 * t122;
        let t124: Real = s * t123;
        let t125: Real = -t124;
        let t126: Real = 2.0 * t109;
        let t127: Real = t118 * t126;
        let t128: Real = t120 * t127;
        let t129: Real = t122 * t128;
        let t130: Real = s * t129;
        let t131: Real = -t130;
        f[4] += t116;
        a[5] += t125;
        a[6] += t131;
        ds[4] += t115;
    }
    let t132: Real = x[0] + t89;
    for elem_obstacles in p.obstacles.iter() {
        let t133: Real = t132 - elem_obstacles[0];
        let t134: Real = t133 * t133;
        let t135: Real = t12 - elem_obstacles[1];
        let t136: Real = t135 * t135;
        let t137: Real = t134 + t136;
        let t138: Real = Float::sqrt(t137);
        let t139: Real = 2.0 - t138;
        let t140: Real = Float::max(0.0, t139);
        let t141: Real = t140 * t140;
        let t142: Real = t141 * s;
        let t143: Real = 2.0 * t133;
        let t144: Real = 0.5 / t138;
        let t145: Real = t143 * t144;
        let t146: Real = if t139 > 0.0 { 1.0 } else { 0.0 };
        let t147: Real = t145 * t146;
        let t148: Real = 2.0 * t140;
        let t149: Real = t147 * t148;
        let t150: Real = s * t149;
        let t151: Real = -t150;
        let t152: Real = 2.0 * t135;
        let t153: Real = t144 * t152;
        let t154: Real = t146 * t153;
        let t155: Real = t148 * t154;
        let t156: Real = s * t155;
        let t157: Real = -t156;
        let t158: Real = t89 * t152;
        let t159: Real = t11 * t143;
        let t160: Real = t158 - t159;
        let t161: Real = t144 * t160;
        let t162: Real = t146 * t161;
        let t163: Real = t148 * t162;
        let t164: Real = s * t163;
        let t165: Real = -t164;
        f[4] += t142;
        a[5] += t151;
        a[6] += t157;
        a[7] += t165;
        ds[4] += t141;
    }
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
    dv[4] = 0.0 + a[0] * v[26] + a[1] * v[37];
    dv[6] = 0.0 + a[0] * v[28] + a[1] * v[39];
    dv[7] = 0.0 + a[0] * v[29];
    dv[10] = ds[0] + a[0] * v[32] + a[1] * v[43];
    dv[11] = f[1];
    dv[14] = 0.0 + a[2] * v[25];
    dv[15] = 0.0 + a[2] * v[26] + a[3] * v[37];
    dv[17] = 0.0 + a[2] * v[28] + a[3] * v[39];
    dv[18] = 0.0 + a[2] * v[29];
    dv[21] = ds[1] + a[2] * v[32] + a[3] * v[43];
    dv[22] = f[2];
    dv[26] = 0.0 + a[4] * v[37];
    dv[28] = 0.0 + a[4] * v[39];
    dv[29] = 0.0 + b[0] * lm;
    dv[32] = ds[2] + a[4] * v[43];
    dv[33] = f[3];
    dv[39] = 0.0 + b[1] * lm;
    dv[43] = ds[3];
    dv[44] = f[4];
    dv[45] = 0.0 + a[5] * v[1];
    dv[46] = 0.0 + a[6] * v[13];
    dv[47] = 0.0 + a[5] * v[3] + a[6] * v[14] + a[7] * v[25];
    dv[48] = 0.0 + a[5] * v[4] + a[6] * v[15] + a[7] * v[26] + a[8] * v[37];
    dv[50] = 0.0 + a[5] * v[6] + a[6] * v[17] + a[7] * v[28] + a[8] * v[39];
    dv[51] = 0.0 + a[5] * v[7] + a[6] * v[18] + a[7] * v[29];
    dv[54] = ds[4] + a[5] * v[10] + a[6] * v[21] + a[7] * v[32] + a[8] * v[43];
    if foh {
        dv[8] = 0.0 + a[0] * v[30] + a[1] * v[41];
        dv[9] = 0.0 + a[0] * v[31];
        dv[19] = 0.0 + a[2] * v[30] + a[3] * v[41];
        dv[20] = 0.0 + a[2] * v[31];
        dv[30] = 0.0 + a[4] * v[41];
        dv[31] = 0.0 + b[0] * lp;
        dv[41] = 0.0 + b[1] * lp;
        dv[52] = 0.0 + a[5] * v[8] + a[6] * v[19] + a[7] * v[30] + a[8] * v[41];
        dv[53] = 0.0 + a[5] * v[9] + a[6] * v[20] + a[7] * v[31];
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
