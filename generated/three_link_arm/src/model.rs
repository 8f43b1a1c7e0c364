//! Model of `three_link_arm`: 8 states, 3 controls, 15 nodes.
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
pub const NODES: usize = 15;
/// Components of `q` in the state vector.
pub const STATE_Q: core::ops::Range<usize> = 0..3;
/// Components of `dq` in the state vector.
pub const STATE_DQ: core::ops::Range<usize> = 3..6;
/// Components of `ctcs_path` in the state vector.
pub const STATE_CTCS_PATH: core::ops::Range<usize> = 6..7;
/// Components of `running_cost` in the state vector.
pub const STATE_RUNNING_COST: core::ops::Range<usize> = 7..8;
/// Components of `tau` in the control vector.
pub const CONTROL_TAU: core::ops::Range<usize> = 0..3;
/// Runtime parameters: change them without regenerating.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Params {
    /// Runtime parameter `target`.
    pub target: [Real; 2],
    /// Runtime parameter `floor`.
    pub floor: Real,
}
impl Params {
    /// The values written in the problem description.
    pub const DEFAULT: Params = Params {
        target: [-1.2, 1.2],
        floor: -1.0,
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
    virtual_control_weight: 100.0,
    virtual_buffer_weight: 1.0,
    cost_weight: 0.01,
    tol_trust_region: 0.0001,
    tol_virtual_control: 1e-8,
    tol_virtual_buffer: 0.0001,
    ctcs_tolerance: 1e-9,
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
pub const FINAL_TIME: FinalTime = FinalTime::Fixed(3.0);
/// Bounds of the time-dilation factor `s`.
pub const DILATION_BOUNDS: (Real, Real) = (3.0, 3.0);
/// Lower state bounds (`None`: inactive).
pub const STATE_LOWER: [Option<Real>; NX] = [
    Some(-3.141592653589793),
    Some(-2.4),
    Some(-2.0),
    Some(-5.0),
    Some(-5.0),
    Some(-5.0),
    None,
    None,
];
/// Upper state bounds (`None`: inactive).
pub const STATE_UPPER: [Option<Real>; NX] = [
    Some(3.141592653589793),
    Some(2.4),
    Some(2.0),
    Some(5.0),
    Some(5.0),
    Some(5.0),
    None,
    None,
];
/// Lower control bounds (`None`: inactive).
pub const CONTROL_LOWER: [Option<Real>; NU] = [Some(-80.0), Some(-40.0), Some(-15.0)];
/// Upper control bounds (`None`: inactive).
pub const CONTROL_UPPER: [Option<Real>; NU] = [Some(80.0), Some(40.0), Some(15.0)];
/// Fixed initial state components (`None`: free).
pub const INITIAL_STATE: [Option<Real>; NX] = [
    Some(-1.2),
    Some(1.0),
    Some(0.8),
    Some(0.0),
    Some(0.0),
    Some(0.0),
    Some(0.0),
    Some(0.0),
];
/// Fixed final state components (`None`: free).
pub const FINAL_STATE: [Option<Real>; NX] = [
    None,
    None,
    None,
    Some(0.0),
    Some(0.0),
    Some(0.0),
    None,
    None,
];
/// State guess at every node.
pub const STATE_GUESS: [[Real; NX]; NODES] = [
    [-1.2, 1.0, 0.8, 0.0, 0.0, 0.0, 0.0, 0.0],
    [
        -1.002857142857143,
        1.0114285714285713,
        0.7928571428571429,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
    ],
    [
        -0.8057142857142857,
        1.022857142857143,
        0.7857142857142857,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
    ],
    [
        -0.6085714285714287,
        1.0342857142857143,
        0.7785714285714286,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
    ],
    [
        -0.4114285714285715,
        1.0457142857142856,
        0.7714285714285715,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
    ],
    [
        -0.2142857142857143,
        1.0571428571428572,
        0.7642857142857143,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
    ],
    [
        -0.01714285714285735,
        1.0685714285714285,
        0.7571428571428571,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
    ],
    [0.17999999999999994, 1.08, 0.75, 0.0, 0.0, 0.0, 0.0, 0.0],
    [
        0.377142857142857,
        1.0914285714285714,
        0.7428571428571429,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
    ],
    [
        0.5742857142857143,
        1.1028571428571428,
        0.7357142857142857,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
    ],
    [
        0.7714285714285714,
        1.1142857142857143,
        0.7285714285714285,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
    ],
    [
        0.9685714285714282,
        1.1257142857142857,
        0.7214285714285714,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
    ],
    [
        1.1657142857142853,
        1.137142857142857,
        0.7142857142857143,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
    ],
    [
        1.3628571428571428,
        1.1485714285714286,
        0.7071428571428571,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
    ],
    [1.5599999999999998, 1.16, 0.7, 0.0, 0.0, 0.0, 0.0, 0.0],
];
/// Control guess at every node.
pub const CONTROL_GUESS: [[Real; NU]; NODES] = [
    [0.0, 0.0, 0.0],
    [0.0, 0.0, 0.0],
    [0.0, 0.0, 0.0],
    [0.0, 0.0, 0.0],
    [0.0, 0.0, 0.0],
    [0.0, 0.0, 0.0],
    [0.0, 0.0, 0.0],
    [0.0, 0.0, 0.0],
    [0.0, 0.0, 0.0],
    [0.0, 0.0, 0.0],
    [0.0, 0.0, 0.0],
    [0.0, 0.0, 0.0],
    [0.0, 0.0, 0.0],
    [0.0, 0.0, 0.0],
    [0.0, 0.0, 0.0],
];
/// Objective: (state component, weight) at the last node.
pub const OBJECTIVE_FINAL_STATE: [(usize, Real); 1] = [(7, 1.0)];
/// Objective: weight of the final time.
pub const OBJECTIVE_TIME: Real = 0.0;
/// CTCS integral states (each with `y(0) = 0`).
pub const CTCS_STATES: [usize; 1] = [6];
/// Nonzeros of `df/dx`.
pub const A_NNZ: usize = 21;
/// Nonzeros of `df/du`.
pub const B_NNZ: usize = 6;
/// Row of each entry of `df/dx`.
pub const A_ROWS: [usize; 21] = [
    0, 1, 2, 3, 3, 3, 3, 4, 4, 4, 4, 5, 5, 5, 5, 6, 6, 6, 6, 6, 6,
];
/// Column of each entry of `df/dx`.
pub const A_COLS: [usize; 21] = [
    3, 4, 5, 0, 1, 2, 3, 0, 1, 2, 4, 0, 1, 2, 5, 0, 1, 2, 3, 4, 5,
];
/// Row of each entry of `df/du`.
pub const B_ROWS: [usize; 6] = [3, 4, 5, 7, 7, 7];
/// Column of each entry of `df/du`.
pub const B_COLS: [usize; 6] = [0, 1, 2, 0, 1, 2];
/// The dilated dynamics `f = s * f(x, u, p)` (derivative with respect to normalized time).
pub fn dynamics(x: &[Real; NX], u: &[Real; NU], s: Real, p: &Params, f: &mut [Real; NX]) {
    let t0: Real = x[3] * s;
    let t1: Real = x[4] * s;
    let t2: Real = x[5] * s;
    let t3: Real = x[0] + x[1];
    let t4: Real = x[2] + t3;
    let t5: Real = Float::cos(t4);
    let t6: Real = 0.5 * t5;
    let t7: Real = Float::cos(x[0]);
    let t8: Real = 3.0 * t7;
    let t9: Real = Float::cos(t3);
    let t10: Real = 1.6 * t9;
    let t11: Real = t8 + t10;
    let t12: Real = t6 + t11;
    let t13: Real = 9.81 * t12;
    let t14: Real = u[0] - t13;
    let t15: Real = 0.1 * x[3];
    let t16: Real = t14 - t15;
    let t17: Real = t16 * s;
    let t18: Real = t6 + t10;
    let t19: Real = 9.81 * t18;
    let t20: Real = u[1] - t19;
    let t21: Real = 0.1 * x[4];
    let t22: Real = t20 - t21;
    let t23: Real = t22 * s;
    let t24: Real = 9.81 * t6;
    let t25: Real = u[2] - t24;
    let t26: Real = 0.1 * x[5];
    let t27: Real = t25 - t26;
    let t28: Real = t27 * s;
    let t29: Real = Float::sin(x[0]);
    let t30: Real = Float::sin(t3);
    let t31: Real = 0.8 * t30;
    let t32: Real = t29 + t31;
    let t33: Real = Float::sin(t4);
    let t34: Real = 0.5 * t33;
    let t35: Real = t32 + t34;
    let t36: Real = p.floor - t35;
    let t37: Real = Float::max(0.0, t36);
    let t38: Real = t37 * t37;
    let t39: Real = (-5.0) - x[5];
    let t40: Real = Float::max(0.0, t39);
    let t41: Real = t40 * t40;
    let t42: Real = x[5] - 5.0;
    let t43: Real = Float::max(0.0, t42);
    let t44: Real = t43 * t43;
    let t45: Real = (-5.0) - x[4];
    let t46: Real = Float::max(0.0, t45);
    let t47: Real = t46 * t46;
    let t48: Real = x[4] - 5.0;
    let t49: Real = Float::max(0.0, t48);
    let t50: Real = t49 * t49;
    let t51: Real = (-5.0) - x[3];
    let t52: Real = Float::max(0.0, t51);
    let t53: Real = t52 * t52;
    let t54: Real = x[3] - 5.0;
    let t55: Real = Float::max(0.0, t54);
    let t56: Real = t55 * t55;
    let t57: Real = (-2.0) - x[2];
    let t58: Real = Float::max(0.0, t57);
    let t59: Real = t58 * t58;
    let t60: Real = x[2] - 2.0;
    let t61: Real = Float::max(0.0, t60);
    let t62: Real = t61 * t61;
    let t63: Real = (-2.4) - x[1];
    let t64: Real = Float::max(0.0, t63);
    let t65: Real = t64 * t64;
    let t66: Real = x[1] - 2.4;
    let t67: Real = Float::max(0.0, t66);
    let t68: Real = t67 * t67;
    let t69: Real = x[0] - 3.141592653589793;
    let t70: Real = Float::max(0.0, t69);
    let t71: Real = t70 * t70;
    let t72: Real = (-3.141592653589793) - x[0];
    let t73: Real = Float::max(0.0, t72);
    let t74: Real = t73 * t73;
    let t75: Real = t71 + t74;
    let t76: Real = t68 + t75;
    let t77: Real = t65 + t76;
    let t78: Real = t62 + t77;
    let t79: Real = t59 + t78;
    let t80: Real = t56 + t79;
    let t81: Real = t53 + t80;
    let t82: Real = t50 + t81;
    let t83: Real = t47 + t82;
    let t84: Real = t44 + t83;
    let t85: Real = t41 + t84;
    let t86: Real = t38 + t85;
    let t87: Real = t86 * s;
    let t88: Real = u[2] * u[2];
    let t89: Real = u[0] * u[0];
    let t90: Real = u[1] * u[1];
    let t91: Real = t89 + t90;
    let t92: Real = t88 + t91;
    let t93: Real = 0.001 * t92;
    let t94: Real = t93 * s;
    f[0] = t0;
    f[1] = t1;
    f[2] = t2;
    f[3] = t17;
    f[4] = t23;
    f[5] = t28;
    f[6] = t87;
    f[7] = t94;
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
    let t0: Real = x[3] * s;
    let t1: Real = x[4] * s;
    let t2: Real = x[5] * s;
    let t3: Real = x[0] + x[1];
    let t4: Real = x[2] + t3;
    let t5: Real = Float::cos(t4);
    let t6: Real = 0.5 * t5;
    let t7: Real = Float::cos(x[0]);
    let t8: Real = 3.0 * t7;
    let t9: Real = Float::cos(t3);
    let t10: Real = 1.6 * t9;
    let t11: Real = t8 + t10;
    let t12: Real = t6 + t11;
    let t13: Real = 9.81 * t12;
    let t14: Real = u[0] - t13;
    let t15: Real = 0.1 * x[3];
    let t16: Real = t14 - t15;
    let t17: Real = t16 * s;
    let t18: Real = t6 + t10;
    let t19: Real = 9.81 * t18;
    let t20: Real = u[1] - t19;
    let t21: Real = 0.1 * x[4];
    let t22: Real = t20 - t21;
    let t23: Real = t22 * s;
    let t24: Real = 9.81 * t6;
    let t25: Real = u[2] - t24;
    let t26: Real = 0.1 * x[5];
    let t27: Real = t25 - t26;
    let t28: Real = t27 * s;
    let t29: Real = Float::sin(x[0]);
    let t30: Real = Float::sin(t3);
    let t31: Real = 0.8 * t30;
    let t32: Real = t29 + t31;
    let t33: Real = Float::sin(t4);
    let t34: Real = 0.5 * t33;
    let t35: Real = t32 + t34;
    let t36: Real = p.floor - t35;
    let t37: Real = Float::max(0.0, t36);
    let t38: Real = t37 * t37;
    let t39: Real = (-5.0) - x[5];
    let t40: Real = Float::max(0.0, t39);
    let t41: Real = t40 * t40;
    let t42: Real = x[5] - 5.0;
    let t43: Real = Float::max(0.0, t42);
    let t44: Real = t43 * t43;
    let t45: Real = (-5.0) - x[4];
    let t46: Real = Float::max(0.0, t45);
    let t47: Real = t46 * t46;
    let t48: Real = x[4] - 5.0;
    let t49: Real = Float::max(0.0, t48);
    let t50: Real = t49 * t49;
    let t51: Real = (-5.0) - x[3];
    let t52: Real = Float::max(0.0, t51);
    let t53: Real = t52 * t52;
    let t54: Real = x[3] - 5.0;
    let t55: Real = Float::max(0.0, t54);
    let t56: Real = t55 * t55;
    let t57: Real = (-2.0) - x[2];
    let t58: Real = Float::max(0.0, t57);
    let t59: Real = t58 * t58;
    let t60: Real = x[2] - 2.0;
    let t61: Real = Float::max(0.0, t60);
    let t62: Real = t61 * t61;
    let t63: Real = (-2.4) - x[1];
    let t64: Real = Float::max(0.0, t63);
    let t65: Real = t64 * t64;
    let t66: Real = x[1] - 2.4;
    let t67: Real = Float::max(0.0, t66);
    let t68: Real = t67 * t67;
    let t69: Real = x[0] - 3.141592653589793;
    let t70: Real = Float::max(0.0, t69);
    let t71: Real = t70 * t70;
    let t72: Real = (-3.141592653589793) - x[0];
    let t73: Real = Float::max(0.0, t72);
    let t74: Real = t73 * t73;
    let t75: Real = t71 + t74;
    let t76: Real = t68 + t75;
    let t77: Real = t65 + t76;
    let t78: Real = t62 + t77;
    let t79: Real = t59 + t78;
    let t80: Real = t56 + t79;
    let t81: Real = t53 + t80;
    let t82: Real = t50 + t81;
    let t83: Real = t47 + t82;
    let t84: Real = t44 + t83;
    let t85: Real = t41 + t84;
    let t86: Real = t38 + t85;
    let t87: Real = t86 * s;
    let t88: Real = u[2] * u[2];
    let t89: Real = u[0] * u[0];
    let t90: Real = u[1] * u[1];
    let t91: Real = t89 + t90;
    let t92: Real = t88 + t91;
    let t93: Real = 0.001 * t92;
    let t94: Real = t93 * s;
    let t95: Real = 3.0 * t29;
    let t96: Real = -t95;
    let t97: Real = 1.6 * t30;
    let t98: Real = t96 - t97;
    let t99: Real = t98 - t34;
    let t100: Real = 9.81 * t99;
    let t101: Real = s * t100;
    let t102: Real = -t101;
    let t103: Real = -t34;
    let t104: Real = t103 - t97;
    let t105: Real = 9.81 * t104;
    let t106: Real = s * t105;
    let t107: Real = -t106;
    let t108: Real = 9.81 * t34;
    let t109: Real = s * t108;
    let t110: Real = (-0.1) * s;
    let t111: Real = if t69 > 0.0 { 1.0 } else { 0.0 };
    let t112: Real = 2.0 * t70;
    let t113: Real = t111 * t112;
    let t114: Real = if t72 > 0.0 { 1.0 } else { 0.0 };
    let t115: Real = 2.0 * t73;
    let t116: Real = t114 * t115;
    let t117: Real = t113 - t116;
    let t118: Real = 0.8 * t9;
    let t119: Real = t7 + t118;
    let t120: Real = t119 + t6;
    let t121: Real = if t36 > 0.0 { 1.0 } else { 0.0 };
    let t122: Real = t120 * t121;
    let t123: Real = 2.0 * t37;
    let t124: Real = t122 * t123;
    let t125: Real = t117 - t124;
    let t126: Real = s * t125;
    let t127: Real = if t66 > 0.0 { 1.0 } else { 0.0 };
    let t128: Real = 2.0 * t67;
    let t129: Real = t127 * t128;
    let t130: Real = if t63 > 0.0 { 1.0 } else { 0.0 };
    let t131: Real = 2.0 * t64;
    let t132: Real = t130 * t131;
    let t133: Real = t129 - t132;
    let t134: Real = t118 + t6;
    let t135: Real = t121 * t134;
    let t136: Real = t123 * t135;
    let t137: Real = t133 - t136;
    let t138: Real = s * t137;
    let t139: Real = if t60 > 0.0 { 1.0 } else { 0.0 };
    let t140: Real = 2.0 * t61;
    let t141: Real = t139 * t140;
    let t142: Real = if t57 > 0.0 { 1.0 } else { 0.0 };
    let t143: Real = 2.0 * t58;
    let t144: Real = t142 * t143;
    let t145: Real = t141 - t144;
    let t146: Real = t6 * t121;
    let t147: Real = t123 * t146;
    let t148: Real = t145 - t147;
    let t149: Real = s * t148;
    let t150: Real = if t54 > 0.0 { 1.0 } else { 0.0 };
    let t151: Real = 2.0 * t55;
    let t152: Real = t150 * t151;
    let t153: Real = if t51 > 0.0 { 1.0 } else { 0.0 };
    let t154: Real = 2.0 * t52;
    let t155: Real = t153 * t154;
    let t156: Real = t152 - t155;
    let t157: Real = s * t156;
    let t158: Real = if t48 > 0.0 { 1.0 } else { 0.0 };
    let t159: Real = 2.0 * t49;
    let t160: Real = t158 * t159;
    let t161: Real = if t45 > 0.0 { 1.0 } else { 0.0 };
    let t162: Real = 2.0 * t46;
    let t163: Real = t161 * t162;
    let t164: Real = t160 - t163;
    let t165: Real = s * t164;
    let t166: Real = if t42 > 0.0 { 1.0 } else { 0.0 };
    let t167: Real = 2.0 * t43;
    let t168: Real = t166 * t167;
    let t169: Real = if t39 > 0.0 { 1.0 } else { 0.0 };
    let t170: Real = 2.0 * t40;
    let t171: Real = t169 * t170;
    let t172: Real = t168 - t171;
    let t173: Real = s * t172;
    let t174: Real = 2.0 * u[0];
    let t175: Real = 0.001 * t174;
    let t176: Real = s * t175;
    let t177: Real = 2.0 * u[1];
    let t178: Real = 0.001 * t177;
    let t179: Real = s * t178;
    let t180: Real = 2.0 * u[2];
    let t181: Real = 0.001 * t180;
    let t182: Real = s * t181;
    f[0] = t0;
    f[1] = t1;
    f[2] = t2;
    f[3] = t17;
    f[4] = t23;
    f[5] = t28;
    f[6] = t87;
    f[7] = t94;
    a[0] = s;
    a[1] = s;
    a[2] = s;
    a[3] = t102;
    a[4] = t107;
    a[5] = t109;
    a[6] = t110;
    a[7] = t107;
    a[8] = t107;
    a[9] = t109;
    a[10] = t110;
    a[11] = t109;
    a[12] = t109;
    a[13] = t109;
    a[14] = t110;
    a[15] = t126;
    a[16] = t138;
    a[17] = t149;
    a[18] = t157;
    a[19] = t165;
    a[20] = t173;
    b[0] = s;
    b[1] = s;
    b[2] = s;
    b[3] = t176;
    b[4] = t179;
    b[5] = t182;
    ds[0] = x[3];
    ds[1] = x[4];
    ds[2] = x[5];
    ds[3] = t16;
    ds[4] = t22;
    ds[5] = t27;
    ds[6] = t86;
    ds[7] = t93;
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
    dv[1] = 0.0 + a[0] * v[49];
    dv[2] = 0.0 + a[0] * v[50];
    dv[3] = 0.0 + a[0] * v[51];
    dv[4] = 0.0 + a[0] * v[52];
    dv[5] = 0.0 + a[0] * v[53];
    dv[6] = 0.0 + a[0] * v[54];
    dv[9] = 0.0 + a[0] * v[57];
    dv[10] = 0.0 + a[0] * v[58];
    dv[11] = 0.0 + a[0] * v[59];
    dv[15] = ds[0] + a[0] * v[63];
    dv[16] = f[1];
    dv[17] = 0.0 + a[1] * v[65];
    dv[18] = 0.0 + a[1] * v[66];
    dv[19] = 0.0 + a[1] * v[67];
    dv[20] = 0.0 + a[1] * v[68];
    dv[21] = 0.0 + a[1] * v[69];
    dv[22] = 0.0 + a[1] * v[70];
    dv[25] = 0.0 + a[1] * v[73];
    dv[26] = 0.0 + a[1] * v[74];
    dv[27] = 0.0 + a[1] * v[75];
    dv[31] = ds[1] + a[1] * v[79];
    dv[32] = f[2];
    dv[33] = 0.0 + a[2] * v[81];
    dv[34] = 0.0 + a[2] * v[82];
    dv[35] = 0.0 + a[2] * v[83];
    dv[36] = 0.0 + a[2] * v[84];
    dv[37] = 0.0 + a[2] * v[85];
    dv[38] = 0.0 + a[2] * v[86];
    dv[41] = 0.0 + a[2] * v[89];
    dv[42] = 0.0 + a[2] * v[90];
    dv[43] = 0.0 + a[2] * v[91];
    dv[47] = ds[2] + a[2] * v[95];
    dv[48] = f[3];
    dv[49] = 0.0 + a[3] * v[1] + a[4] * v[17] + a[5] * v[33] + a[6] * v[49];
    dv[50] = 0.0 + a[3] * v[2] + a[4] * v[18] + a[5] * v[34] + a[6] * v[50];
    dv[51] = 0.0 + a[3] * v[3] + a[4] * v[19] + a[5] * v[35] + a[6] * v[51];
    dv[52] = 0.0 + a[3] * v[4] + a[4] * v[20] + a[5] * v[36] + a[6] * v[52];
    dv[53] = 0.0 + a[3] * v[5] + a[4] * v[21] + a[5] * v[37] + a[6] * v[53];
    dv[54] = 0.0 + a[3] * v[6] + a[4] * v[22] + a[5] * v[38] + a[6] * v[54];
    dv[57] = 0.0 + a[3] * v[9] + a[4] * v[25] + a[5] * v[41] + a[6] * v[57] + b[0] * lm;
    dv[58] = 0.0 + a[3] * v[10] + a[4] * v[26] + a[5] * v[42] + a[6] * v[58];
    dv[59] = 0.0 + a[3] * v[11] + a[4] * v[27] + a[5] * v[43] + a[6] * v[59];
    dv[63] = ds[3] + a[3] * v[15] + a[4] * v[31] + a[5] * v[47] + a[6] * v[63];
    dv[64] = f[4];
    dv[65] = 0.0 + a[7] * v[1] + a[8] * v[17] + a[9] * v[33] + a[10] * v[65];
    dv[66] = 0.0 + a[7] * v[2] + a[8] * v[18] + a[9] * v[34] + a[10] * v[66];
    dv[67] = 0.0 + a[7] * v[3] + a[8] * v[19] + a[9] * v[35] + a[10] * v[67];
    dv[68] = 0.0 + a[7] * v[4] + a[8] * v[20] + a[9] * v[36] + a[10] * v[68];
    dv[69] = 0.0 + a[7] * v[5] + a[8] * v[21] + a[9] * v[37] + a[10] * v[69];
    dv[70] = 0.0 + a[7] * v[6] + a[8] * v[22] + a[9] * v[38] + a[10] * v[70];
    dv[73] = 0.0 + a[7] * v[9] + a[8] * v[25] + a[9] * v[41] + a[10] * v[73];
    dv[74] = 0.0 + a[7] * v[10] + a[8] * v[26] + a[9] * v[42] + a[10] * v[74] + b[1] * lm;
    dv[75] = 0.0 + a[7] * v[11] + a[8] * v[27] + a[9] * v[43] + a[10] * v[75];
    dv[79] = ds[4] + a[7] * v[15] + a[8] * v[31] + a[9] * v[47] + a[10] * v[79];
    dv[80] = f[5];
    dv[81] = 0.0 + a[11] * v[1] + a[12] * v[17] + a[13] * v[33] + a[14] * v[81];
    dv[82] = 0.0 + a[11] * v[2] + a[12] * v[18] + a[13] * v[34] + a[14] * v[82];
    dv[83] = 0.0 + a[11] * v[3] + a[12] * v[19] + a[13] * v[35] + a[14] * v[83];
    dv[84] = 0.0 + a[11] * v[4] + a[12] * v[20] + a[13] * v[36] + a[14] * v[84];
    dv[85] = 0.0 + a[11] * v[5] + a[12] * v[21] + a[13] * v[37] + a[14] * v[85];
    dv[86] = 0.0 + a[11] * v[6] + a[12] * v[22] + a[13] * v[38] + a[14] * v[86];
    dv[89] = 0.0 + a[11] * v[9] + a[12] * v[25] + a[13] * v[41] + a[14] * v[89];
    dv[90] = 0.0 + a[11] * v[10] + a[12] * v[26] + a[13] * v[42] + a[14] * v[90];
    dv[91] = 0.0 + a[11] * v[11] + a[12] * v[27] + a[13] * v[43] + a[14] * v[91] + b[2] * lm;
    dv[95] = ds[5] + a[11] * v[15] + a[12] * v[31] + a[13] * v[47] + a[14] * v[95];
    dv[96] = f[6];
    dv[97] = 0.0
        + a[15] * v[1]
        + a[16] * v[17]
        + a[17] * v[33]
        + a[18] * v[49]
        + a[19] * v[65]
        + a[20] * v[81];
    dv[98] = 0.0
        + a[15] * v[2]
        + a[16] * v[18]
        + a[17] * v[34]
        + a[18] * v[50]
        + a[19] * v[66]
        + a[20] * v[82];
    dv[99] = 0.0
        + a[15] * v[3]
        + a[16] * v[19]
        + a[17] * v[35]
        + a[18] * v[51]
        + a[19] * v[67]
        + a[20] * v[83];
    dv[100] = 0.0
        + a[15] * v[4]
        + a[16] * v[20]
        + a[17] * v[36]
        + a[18] * v[52]
        + a[19] * v[68]
        + a[20] * v[84];
    dv[101] = 0.0
        + a[15] * v[5]
        + a[16] * v[21]
        + a[17] * v[37]
        + a[18] * v[53]
        + a[19] * v[69]
        + a[20] * v[85];
    dv[102] = 0.0
        + a[15] * v[6]
        + a[16] * v[22]
        + a[17] * v[38]
        + a[18] * v[54]
        + a[19] * v[70]
        + a[20] * v[86];
    dv[105] = 0.0
        + a[15] * v[9]
        + a[16] * v[25]
        + a[17] * v[41]
        + a[18] * v[57]
        + a[19] * v[73]
        + a[20] * v[89];
    dv[106] = 0.0
        + a[15] * v[10]
        + a[16] * v[26]
        + a[17] * v[42]
        + a[18] * v[58]
        + a[19] * v[74]
        + a[20] * v[90];
    dv[107] = 0.0
        + a[15] * v[11]
        + a[16] * v[27]
        + a[17] * v[43]
        + a[18] * v[59]
        + a[19] * v[75]
        + a[20] * v[91];
    dv[111] = ds[6]
        + a[15] * v[15]
        + a[16] * v[31]
        + a[17] * v[47]
        + a[18] * v[63]
        + a[19] * v[79]
        + a[20] * v[95];
    dv[112] = f[7];
    dv[121] = 0.0 + b[3] * lm;
    dv[122] = 0.0 + b[4] * lm;
    dv[123] = 0.0 + b[5] * lm;
    dv[127] = ds[7];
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
        dv[60] = 0.0 + a[3] * v[12] + a[4] * v[28] + a[5] * v[44] + a[6] * v[60] + b[0] * lp;
        dv[61] = 0.0 + a[3] * v[13] + a[4] * v[29] + a[5] * v[45] + a[6] * v[61];
        dv[62] = 0.0 + a[3] * v[14] + a[4] * v[30] + a[5] * v[46] + a[6] * v[62];
        dv[76] = 0.0 + a[7] * v[12] + a[8] * v[28] + a[9] * v[44] + a[10] * v[76];
        dv[77] = 0.0 + a[7] * v[13] + a[8] * v[29] + a[9] * v[45] + a[10] * v[77] + b[1] * lp;
        dv[78] = 0.0 + a[7] * v[14] + a[8] * v[30] + a[9] * v[46] + a[10] * v[78];
        dv[92] = 0.0 + a[11] * v[12] + a[12] * v[28] + a[13] * v[44] + a[14] * v[92];
        dv[93] = 0.0 + a[11] * v[13] + a[12] * v[29] + a[13] * v[45] + a[14] * v[93];
        dv[94] = 0.0 + a[11] * v[14] + a[12] * v[30] + a[13] * v[46] + a[14] * v[94] + b[2] * lp;
        dv[108] = 0.0
            + a[15] * v[12]
            + a[16] * v[28]
            + a[17] * v[44]
            + a[18] * v[60]
            + a[19] * v[76]
            + a[20] * v[92];
        dv[109] = 0.0
            + a[15] * v[13]
            + a[16] * v[29]
            + a[17] * v[45]
            + a[18] * v[61]
            + a[19] * v[77]
            + a[20] * v[93];
        dv[110] = 0.0
            + a[15] * v[14]
            + a[16] * v[30]
            + a[17] * v[46]
            + a[18] * v[62]
            + a[19] * v[78]
            + a[20] * v[94];
        dv[124] = 0.0 + b[3] * lp;
        dv[125] = 0.0 + b[4] * lp;
        dv[126] = 0.0 + b[5] * lp;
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
pub const CONSTRAINTS: [ConstraintInfo; 1] = [ConstraintInfo {
    name: "reach",
    class: ConstraintClass::Nonconvex,
    form: ConstraintForm::Zero,
    rows: 2,
    count: 1,
    at: &[(14, 0)],
}];
/// Rows of the constraint map.
pub const REACH_ROWS: usize = 2;
/// Nonzeros of the state Jacobian.
pub const REACH_JX_NNZ: usize = 6;
/// Nonzeros of the control Jacobian.
pub const REACH_JU_NNZ: usize = 0;
/// Row of each entry of the state Jacobian.
pub const REACH_JX_ROWS: [usize; 6] = [0, 0, 0, 1, 1, 1];
/// Column of each entry of the state Jacobian.
pub const REACH_JX_COLS: [usize; 6] = [0, 1, 2, 0, 1, 2];
/// Row of each entry of the control Jacobian.
pub const REACH_JU_ROWS: [usize; 0] = [];
/// Column of each entry of the control Jacobian.
pub const REACH_JU_COLS: [usize; 0] = [];
/// Map `c` of constraint `reach` at loop element `i`; false when `i` is out of range.
pub fn constraint_reach(
    x: &[Real; NX],
    u: &[Real; NU],
    p: &Params,
    i: usize,
    c: &mut [Real; REACH_ROWS],
) -> bool {
    let _ = u;
    let _ = i;
    let t0: Real = Float::cos(x[0]);
    let t1: Real = x[0] + x[1];
    let t2: Real = Float::cos(t1);
    let t3: Real = 0.8 * t2;
    let t4: Real = t0 + t3;
    let t5: Real = x[2] + t1;
    let t6: Real = Float::cos(t5);
    let t7: Real = 0.5 * t6;
    let t8: Real = t4 + t7;
    let t9: Real = t8 - p.target[0];
    let t10: Real = Float::sin(x[0]);
    let t11: Real = Float::sin(t1);
    let t12: Real = 0.8 * t11;
    let t13: Real = t10 + t12;
    let t14: Real = Float::sin(t5);
    let t15: Real = 0.5 * t14;
    let t16: Real = t13 + t15;
    let t17: Real = t16 - p.target[1];
    c[0] = t9;
    c[1] = t17;
    true
}
/// Map of constraint `reach` and its sparse Jacobians; false when `i` is out of range.
#[allow(clippy::too_many_arguments)]
pub fn constraint_reach_jacobian(
    x: &[Real; NX],
    u: &[Real; NU],
    p: &Params,
    i: usize,
    c: &mut [Real; REACH_ROWS],
    jx: &mut [Real; REACH_JX_NNZ],
    ju: &mut [Real; REACH_JU_NNZ],
) -> bool {
    let _ = u;
    let _ = i;
    let _ = ju;
    let t0: Real = Float::cos(x[0]);
    let t1: Real = x[0] + x[1];
    let t2: Real = Float::cos(t1);
    let t3: Real = 0.8 * t2;
    let t4: Real = t0 + t3;
    let t5: Real = x[2] + t1;
    let t6: Real = Float::cos(t5);
    let t7: Real = 0.5 * t6;
    let t8: Real = t4 + t7;
    let t9: Real = t8 - p.target[0];
    let t10: Real = Float::sin(x[0]);
    let t11: Real = Float::sin(t1);
    let t12: Real = 0.8 * t11;
    let t13: Real = t10 + t12;
    let t14: Real = Float::sin(t5);
    let t15: Real = 0.5 * t14;
    let t16: Real = t13 + t15;
    let t17: Real = t16 - p.target[1];
    let t18: Real = -t10;
    let t19: Real = t18 - t12;
    let t20: Real = t19 - t15;
    let t21: Real = -t12;
    let t22: Real = t21 - t15;
    let t23: Real = -t15;
    let t24: Real = t3 + t7;
    c[0] = t9;
    c[1] = t17;
    jx[0] = t20;
    jx[1] = t22;
    jx[2] = t23;
    jx[3] = t8;
    jx[4] = t24;
    jx[5] = t7;
    true
}
