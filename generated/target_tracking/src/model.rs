//! Model of `target_tracking`: 16 states, 6 controls, 12 nodes.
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
pub const NX: usize = 16;
/// Control dimension.
pub const NU: usize = 6;
/// Number of nodes.
pub const NODES: usize = 12;
/// Components of `r` in the state vector.
pub const STATE_R: core::ops::Range<usize> = 0..3;
/// Components of `v` in the state vector.
pub const STATE_V: core::ops::Range<usize> = 3..6;
/// Components of `q` in the state vector.
pub const STATE_Q: core::ops::Range<usize> = 6..10;
/// Components of `w` in the state vector.
pub const STATE_W: core::ops::Range<usize> = 10..13;
/// Components of `fuel` in the state vector.
pub const STATE_FUEL: core::ops::Range<usize> = 13..14;
/// Components of `t` in the state vector.
pub const STATE_T: core::ops::Range<usize> = 14..15;
/// Components of `ctcs_path` in the state vector.
pub const STATE_CTCS_PATH: core::ops::Range<usize> = 15..16;
/// Components of `f` in the control vector.
pub const CONTROL_F: core::ops::Range<usize> = 0..3;
/// Components of `tau` in the control vector.
pub const CONTROL_TAU: core::ops::Range<usize> = 3..6;
/// Runtime parameters: change them without regenerating.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Params {
    /// Runtime parameter `range_min`.
    pub range_min: Real,
    /// Runtime parameter `range_max`.
    pub range_max: Real,
}
impl Params {
    /// The values written in the problem description.
    pub const DEFAULT: Params = Params {
        range_min: 4.0,
        range_max: 16.0,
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
    trust_region_weight: 0.4,
    virtual_control_weight: 100.0,
    virtual_buffer_weight: 1.0,
    cost_weight: 0.01,
    tol_trust_region: 1e-6,
    tol_virtual_control: 1e-8,
    tol_virtual_buffer: 0.0001,
    ctcs_tolerance: 1e-8,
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
pub const FINAL_TIME: FinalTime = FinalTime::Fixed(40.0);
/// Bounds of the time-dilation factor `s`.
pub const DILATION_BOUNDS: (Real, Real) = (40.0, 40.0);
/// Lower state bounds (`None`: inactive).
pub const STATE_LOWER: [Option<Real>; NX] = [
    Some(-100.0),
    Some(-100.0),
    Some(-10.0),
    Some(-100.0),
    Some(-100.0),
    Some(-100.0),
    Some(-1.0),
    Some(-1.0),
    Some(-1.0),
    Some(-1.0),
    Some(-10.0),
    Some(-10.0),
    Some(-10.0),
    Some(0.0),
    None,
    None,
];
/// Upper state bounds (`None`: inactive).
pub const STATE_UPPER: [Option<Real>; NX] = [
    Some(200.0),
    Some(100.0),
    Some(50.0),
    Some(100.0),
    Some(100.0),
    Some(100.0),
    Some(1.0),
    Some(1.0),
    Some(1.0),
    Some(1.0),
    Some(10.0),
    Some(10.0),
    Some(10.0),
    Some(2000.0),
    None,
    None,
];
/// Lower control bounds (`None`: inactive).
pub const CONTROL_LOWER: [Option<Real>; NU] = [
    Some(0.0),
    Some(0.0),
    Some(0.0),
    Some(-18.665),
    Some(-18.665),
    Some(-0.55562),
];
/// Upper control bounds (`None`: inactive).
pub const CONTROL_UPPER: [Option<Real>; NU] = [
    Some(0.0),
    Some(0.0),
    Some(41.00036788908),
    Some(18.665),
    Some(18.665),
    Some(0.55562),
];
/// Fixed initial state components (`None`: free).
pub const INITIAL_STATE: [Option<Real>; NX] = [
    Some(8.0),
    Some(-0.2),
    Some(2.2),
    Some(0.0),
    Some(0.0),
    Some(0.0),
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    Some(0.0),
    Some(0.0),
    Some(0.0),
];
/// Fixed final state components (`None`: free).
pub const FINAL_STATE: [Option<Real>; NX] = [
    None, None, None, None, None, None, None, None, None, None, None, None, None, None, None, None,
];
/// State guess at every node.
pub const STATE_GUESS: [[Real; NX]; NODES] = [
    [
        8.0, 0.2, 2.2, 0.0, 0.0, 0.0, 0.999601, 0.000399, 0.019968, -0.019984, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0,
    ],
    [
        18.812816,
        9.29632,
        5.122925,
        0.0,
        0.0,
        0.0,
        0.999601,
        0.000399,
        0.019968,
        -0.019984,
        0.0,
        0.0,
        0.0,
        0.0,
        3.6363636363636367,
        0.0,
    ],
    [
        26.19264,
        7.757496,
        10.474304,
        0.0,
        0.0,
        0.0,
        0.999601,
        0.000399,
        0.019968,
        -0.019984,
        0.0,
        0.0,
        0.0,
        0.0,
        7.272727272727273,
        0.0,
    ],
    [
        27.796429,
        -2.6173260000000003,
        11.997465,
        0.0,
        0.0,
        0.0,
        0.999601,
        0.000399,
        0.019968,
        -0.019984,
        0.0,
        0.0,
        0.0,
        0.0,
        10.909090909090908,
        0.0,
    ],
    [
        23.114991,
        -9.698214,
        7.911574,
        0.0,
        0.0,
        0.0,
        0.999601,
        0.000399,
        0.019968,
        -0.019984,
        0.0,
        0.0,
        0.0,
        0.0,
        14.545454545454547,
        0.0,
    ],
    [
        13.634651,
        -5.206408,
        2.9937319999999996,
        0.0,
        0.0,
        0.0,
        0.999601,
        0.000399,
        0.019968,
        -0.019984,
        0.0,
        0.0,
        0.0,
        0.0,
        18.18181818181818,
        0.0,
    ],
    [
        2.365349,
        5.606408,
        2.993732,
        0.0,
        0.0,
        0.0,
        0.999601,
        0.000399,
        0.019968,
        -0.019984,
        0.0,
        0.0,
        0.0,
        0.0,
        21.818181818181817,
        0.0,
    ],
    [
        -7.114991,
        10.098214,
        7.911574,
        0.0,
        0.0,
        0.0,
        0.999601,
        0.000399,
        0.019968,
        -0.019984,
        0.0,
        0.0,
        0.0,
        0.0,
        25.454545454545453,
        0.0,
    ],
    [
        -11.796429,
        3.0173260000000006,
        11.997465,
        0.0,
        0.0,
        0.0,
        0.999601,
        0.000399,
        0.019968,
        -0.019984,
        0.0,
        0.0,
        0.0,
        0.0,
        29.090909090909093,
        0.0,
    ],
    [
        -10.19264,
        -7.357495999999999,
        10.474304,
        0.0,
        0.0,
        0.0,
        0.999601,
        0.000399,
        0.019968,
        -0.019984,
        0.0,
        0.0,
        0.0,
        0.0,
        32.72727272727273,
        0.0,
    ],
    [
        -2.8128159999999998,
        -8.89632,
        5.122925,
        0.0,
        0.0,
        0.0,
        0.999601,
        0.000399,
        0.019968,
        -0.019984,
        0.0,
        0.0,
        0.0,
        0.0,
        36.36363636363636,
        0.0,
    ],
    [
        8.0,
        0.1999999999999993,
        2.2,
        0.0,
        0.0,
        0.0,
        0.999601,
        0.000399,
        0.019968,
        -0.019984,
        0.0,
        0.0,
        0.0,
        0.0,
        40.0,
        0.0,
    ],
];
/// Control guess at every node.
pub const CONTROL_GUESS: [[Real; NU]; NODES] = [
    [0.0, 0.0, 9.18, 0.0, 0.0, 0.0],
    [0.0, 0.0, 9.18, 0.0, 0.0, 0.0],
    [0.0, 0.0, 9.18, 0.0, 0.0, 0.0],
    [0.0, 0.0, 9.18, 0.0, 0.0, 0.0],
    [0.0, 0.0, 9.18, 0.0, 0.0, 0.0],
    [0.0, 0.0, 9.18, 0.0, 0.0, 0.0],
    [0.0, 0.0, 9.18, 0.0, 0.0, 0.0],
    [0.0, 0.0, 9.18, 0.0, 0.0, 0.0],
    [0.0, 0.0, 9.18, 0.0, 0.0, 0.0],
    [0.0, 0.0, 9.18, 0.0, 0.0, 0.0],
    [0.0, 0.0, 9.18, 0.0, 0.0, 0.0],
    [0.0, 0.0, 9.18, 0.0, 0.0, 0.0],
];
/// Objective: (state component, weight) at the last node.
pub const OBJECTIVE_FINAL_STATE: [(usize, Real); 1] = [(13, 1.0)];
/// Objective: weight of the final time.
pub const OBJECTIVE_TIME: Real = 0.0;
/// CTCS integral states (each with `y(0) = 0`).
pub const CTCS_STATES: [usize; 1] = [15];
/// Nonzeros of `df/dx`.
pub const A_NNZ: usize = 58;
/// Nonzeros of `df/du`.
pub const B_NNZ: usize = 18;
/// Row of each entry of `df/dx`.
pub const A_ROWS: [usize; 58] = [
    0, 1, 2, 3, 3, 3, 3, 4, 4, 4, 4, 5, 5, 5, 5, 6, 6, 6, 6, 6, 6, 6, 7, 7, 7, 7, 7, 7, 7, 8, 8, 8,
    8, 8, 8, 8, 9, 9, 9, 9, 9, 9, 9, 15, 15, 15, 15, 15, 15, 15, 15, 15, 15, 15, 15, 15, 15, 15,
];
/// Column of each entry of `df/dx`.
pub const A_COLS: [usize; 58] = [
    3, 4, 5, 6, 7, 8, 9, 6, 7, 8, 9, 6, 7, 8, 9, 6, 7, 8, 9, 10, 11, 12, 6, 7, 8, 9, 10, 11, 12, 6,
    7, 8, 9, 10, 11, 12, 6, 7, 8, 9, 10, 11, 12, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14,
];
/// Row of each entry of `df/du`.
pub const B_ROWS: [usize; 18] = [
    3, 3, 3, 4, 4, 4, 5, 5, 5, 10, 11, 12, 13, 13, 13, 13, 13, 13,
];
/// Column of each entry of `df/du`.
pub const B_COLS: [usize; 18] = [0, 1, 2, 0, 1, 2, 0, 1, 2, 3, 4, 5, 0, 1, 2, 3, 4, 5];
/// The dilated dynamics `f = s * f(x, u, p)` (derivative with respect to normalized time).
pub fn dynamics(x: &[Real; NX], u: &[Real; NU], s: Real, p: &Params, f: &mut [Real; NX]) {
    let t0: Real = x[3] * s;
    let t1: Real = x[4] * s;
    let t2: Real = x[5] * s;
    let t3: Real = x[9] * x[9];
    let t4: Real = x[8] * x[8];
    let t5: Real = x[6] * x[6];
    let t6: Real = x[7] * x[7];
    let t7: Real = t5 + t6;
    let t8: Real = t4 + t7;
    let t9: Real = t3 + t8;
    let t10: Real = Float::sqrt(t9);
    let t11: Real = x[7] / t10;
    let t12: Real = x[9] / t10;
    let t13: Real = t11 * t12;
    let t14: Real = x[6] / t10;
    let t15: Real = x[8] / t10;
    let t16: Real = t14 * t15;
    let t17: Real = t13 + t16;
    let t18: Real = 2.0 * t17;
    let t19: Real = t18 * u[2];
    let t20: Real = t15 * t15;
    let t21: Real = t12 * t12;
    let t22: Real = t20 + t21;
    let t23: Real = 2.0 * t22;
    let t24: Real = 1.0 - t23;
    let t25: Real = t24 * u[0];
    let t26: Real = t11 * t15;
    let t27: Real = t14 * t12;
    let t28: Real = t26 - t27;
    let t29: Real = 2.0 * t28;
    let t30: Real = t29 * u[1];
    let t31: Real = t25 + t30;
    let t32: Real = t19 + t31;
    let t33: Real = t32 * s;
    let t34: Real = t15 * t12;
    let t35: Real = t14 * t11;
    let t36: Real = t34 - t35;
    let t37: Real = 2.0 * t36;
    let t38: Real = t37 * u[2];
    let t39: Real = t26 + t27;
    let t40: Real = 2.0 * t39;
    let t41: Real = t40 * u[0];
    let t42: Real = t11 * t11;
    let t43: Real = t42 + t21;
    let t44: Real = 2.0 * t43;
    let t45: Real = 1.0 - t44;
    let t46: Real = t45 * u[1];
    let t47: Real = t41 + t46;
    let t48: Real = t38 + t47;
    let t49: Real = t48 * s;
    let t50: Real = t42 + t20;
    let t51: Real = 2.0 * t50;
    let t52: Real = 1.0 - t51;
    let t53: Real = t52 * u[2];
    let t54: Real = t13 - t16;
    let t55: Real = 2.0 * t54;
    let t56: Real = t55 * u[0];
    let t57: Real = t34 + t35;
    let t58: Real = 2.0 * t57;
    let t59: Real = t58 * u[1];
    let t60: Real = t56 + t59;
    let t61: Real = t53 + t60;
    let t62: Real = (-9.18) + t61;
    let t63: Real = t62 * s;
    let t64: Real = 0.5 * x[10];
    let t65: Real = t11 * t64;
    let t66: Real = -t65;
    let t67: Real = 0.5 * x[11];
    let t68: Real = t15 * t67;
    let t69: Real = t66 - t68;
    let t70: Real = 0.5 * x[12];
    let t71: Real = t12 * t70;
    let t72: Real = t69 - t71;
    let t73: Real = t72 * s;
    let t74: Real = t14 * t64;
    let t75: Real = t15 * t70;
    let t76: Real = t74 + t75;
    let t77: Real = t12 * t67;
    let t78: Real = t76 - t77;
    let t79: Real = t78 * s;
    let t80: Real = t12 * t64;
    let t81: Real = t14 * t67;
    let t82: Real = t11 * t70;
    let t83: Real = t81 - t82;
    let t84: Real = t80 + t83;
    let t85: Real = t84 * s;
    let t86: Real = t14 * t70;
    let t87: Real = t11 * t67;
    let t88: Real = t86 + t87;
    let t89: Real = t15 * t64;
    let t90: Real = t88 - t89;
    let t91: Real = t90 * s;
    let t92: Real = u[3] * s;
    let t93: Real = u[4] * s;
    let t94: Real = u[5] * s;
    let t95: Real = u[5] * u[5];
    let t96: Real = u[4] * u[4];
    let t97: Real = u[3] * u[3];
    let t98: Real = u[2] * u[2];
    let t99: Real = u[0] * u[0];
    let t100: Real = u[1] * u[1];
    let t101: Real = t99 + t100;
    let t102: Real = t98 + t101;
    let t103: Real = t97 + t102;
    let t104: Real = t96 + t103;
    let t105: Real = t95 + t104;
    let t106: Real = Float::sqrt(t105);
    let t107: Real = t106 * s;
    let t108: Real = 6.283185307179586 * x[14];
    let t109: Real = t108 / 40.0;
    let t110: Real = Float::sin(t109);
    let t111: Real = 10.0 * t110;
    let t112: Real = t110 * t111;
    let t113: Real = 2.0 + t112;
    let t114: Real = t113 - x[2];
    let t115: Real = t114 * t114;
    let t116: Real = 20.0 * t110;
    let t117: Real = t116 + 13.0;
    let t118: Real = t117 - x[0];
    let t119: Real = t118 * t118;
    let t120: Real = Float::cos(t109);
    let t121: Real = t116 * t120;
    let t122: Real = t121 - x[1];
    let t123: Real = t122 * t122;
    let t124: Real = t119 + t123;
    let t125: Real = t115 + t124;
    let t126: Real = Float::sqrt(t125);
    let t127: Real = t126 - p.range_max;
    let t128: Real = Float::max(0.0, t127);
    let t129: Real = t128 * t128;
    let t130: Real = p.range_min - t126;
    let t131: Real = Float::max(0.0, t130);
    let t132: Real = t131 * t131;
    let t133: Real = t58 * t114;
    let t134: Real = t29 * t118;
    let t135: Real = t45 * t122;
    let t136: Real = t134 + t135;
    let t137: Real = t133 + t136;
    let t138: Real = 1.7320508075688774 * t137;
    let t139: Real = Float::abs(t138);
    let t140: Real = t52 * t114;
    let t141: Real = t18 * t118;
    let t142: Real = t37 * t122;
    let t143: Real = t141 + t142;
    let t144: Real = t140 + t143;
    let t145: Real = 2.414213562373095 * t144;
    let t146: Real = Float::abs(t145);
    let t147: Real = Float::max(t139, t146);
    let t148: Real = 4.47213595499958 * t147;
    let t149: Real = t55 * t114;
    let t150: Real = t24 * t118;
    let t151: Real = t40 * t122;
    let t152: Real = t150 + t151;
    let t153: Real = t149 + t152;
    let t154: Real = 4.47213595499958 * t153;
    let t155: Real = t148 - t154;
    let t156: Real = Float::max(0.0, t155);
    let t157: Real = t156 * t156;
    let t158: Real = -x[13];
    let t159: Real = Float::max(0.0, t158);
    let t160: Real = t159 * t159;
    let t161: Real = x[13] - 2000.0;
    let t162: Real = Float::max(0.0, t161);
    let t163: Real = t162 * t162;
    let t164: Real = (-10.0) - x[12];
    let t165: Real = Float::max(0.0, t164);
    let t166: Real = t165 * t165;
    let t167: Real = x[12] - 10.0;
    let t168: Real = Float::max(0.0, t167);
    let t169: Real = t168 * t168;
    let t170: Real = (-10.0) - x[11];
    let t171: Real = Float::max(0.0, t170);
    let t172: Real = t171 * t171;
    let t173: Real = x[11] - 10.0;
    let t174: Real = Float::max(0.0, t173);
    let t175: Real = t174 * t174;
    let t176: Real = (-10.0) - x[10];
    let t177: Real = Float::max(0.0, t176);
    let t178: Real = t177 * t177;
    let t179: Real = x[10] - 10.0;
    let t180: Real = Float::max(0.0, t179);
    let t181: Real = t180 * t180;
    let t182: Real = (-1.0) - x[9];
    let t183: Real = Float::max(0.0, t182);
    let t184: Real = t183 * t183;
    let t185: Real = x[9] - 1.0;
    let t186: Real = Float::max(0.0, t185);
    let t187: Real = t186 * t186;
    let t188: Real = (-1.0) - x[8];
    let t189: Real = Float::max(0.0, t188);
    let t190: Real = t189 * t189;
    let t191: Real = x[8] - 1.0;
    let t192: Real = Float::max(0.0, t191);
    let t193: Real = t192 * t192;
    let t194: Real = (-1.0) - x[7];
    let t195: Real = Float::max(0.0, t194);
    let t196: Real = t195 * t195;
    let t197: Real = x[7] - 1.0;
    let t198: Real = Float::max(0.0, t197);
    let t199: Real = t198 * t198;
    let t200: Real = (-1.0) - x[6];
    let t201: Real = Float::max(0.0, t200);
    let t202: Real = t201 * t201;
    let t203: Real = x[6] - 1.0;
    let t204: Real = Float::max(0.0, t203);
    let t205: Real = t204 * t204;
    let t206: Real = (-100.0) - x[5];
    let t207: Real = Float::max(0.0, t206);
    let t208: Real = t207 * t207;
    let t209: Real = x[5] - 100.0;
    let t210: Real = Float::max(0.0, t209);
    let t211: Real = t210 * t210;
    let t212: Real = (-100.0) - x[4];
    let t213: Real = Float::max(0.0, t212);
    let t214: Real = t213 * t213;
    let t215: Real = x[4] - 100.0;
    let t216: Real = Float::max(0.0, t215);
    let t217: Real = t216 * t216;
    let t218: Real = (-100.0) - x[3];
    let t219: Real = Float::max(0.0, t218);
    let t220: Real = t219 * t219;
    let t221: Real = x[3] - 100.0;
    let t222: Real = Float::max(0.0, t221);
    let t223: Real = t222 * t222;
    let t224: Real = (-10.0) - x[2];
    let t225: Real = Float::max(0.0, t224);
    let t226: Real = t225 * t225;
    let t227: Real = x[2] - 50.0;
    let t228: Real = Float::max(0.0, t227);
    let t229: Real = t228 * t228;
    let t230: Real = (-100.0) - x[1];
    let t231: Real = Float::max(0.0, t230);
    let t232: Real = t231 * t231;
    let t233: Real = x[1] - 100.0;
    let t234: Real = Float::max(0.0, t233);
    let t235: Real = t234 * t234;
    let t236: Real = x[0] - 200.0;
    let t237: Real = Float::max(0.0, t236);
    let t238: Real = t237 * t237;
    let t239: Real = (-100.0) - x[0];
    let t240: Real = Float::max(0.0, t239);
    let t241: Real = t240 * t240;
    let t242: Real = t238 + t241;
    let t243: Real = t235 + t242;
    let t244: Real = t232 + t243;
    let t245: Real = t229 + t244;
    let t246: Real = t226 + t245;
    let t247: Real = t223 + t246;
    let t248: Real = t220 + t247;
    let t249: Real = t217 + t248;
    let t250: Real = t214 + t249;
    let t251: Real = t211 + t250;
    let t252: Real = t208 + t251;
    let t253: Real = t205 + t252;
    let t254: Real = t202 + t253;
    let t255: Real = t199 + t254;
    let t256: Real = t196 + t255;
    let t257: Real = t193 + t256;
    let t258: Real = t190 + t257;
    let t259: Real = t187 + t258;
    let t260: Real = t184 + t259;
    let t261: Real = t181 + t260;
    let t262: Real = t178 + t261;
    let t263: Real = t175 + t262;
    let t264: Real = t172 + t263;
    let t265: Real = t169 + t264;
    let t266: Real = t166 + t265;
    let t267: Real = t163 + t266;
    let t268: Real = t160 + t267;
    let t269: Real = t157 + t268;
    let t270: Real = t132 + t269;
    let t271: Real = t129 + t270;
    let t272: Real = t271 * s;
    f[0] = t0;
    f[1] = t1;
    f[2] = t2;
    f[3] = t33;
    f[4] = t49;
    f[5] = t63;
    f[6] = t73;
    f[7] = t79;
    f[8] = t85;
    f[9] = t91;
    f[10] = t92;
    f[11] = t93;
    f[12] = t94;
    f[13] = t107;
    f[14] = s;
    f[15] = t272;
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
    let t3: Real = x[9] * x[9];
    let t4: Real = x[8] * x[8];
    let t5: Real = x[6] * x[6];
    let t6: Real = x[7] * x[7];
    let t7: Real = t5 + t6;
    let t8: Real = t4 + t7;
    let t9: Real = t3 + t8;
    let t10: Real = Float::sqrt(t9);
    let t11: Real = x[7] / t10;
    let t12: Real = x[9] / t10;
    let t13: Real = t11 * t12;
    let t14: Real = x[6] / t10;
    let t15: Real = x[8] / t10;
    let t16: Real = t14 * t15;
    let t17: Real = t13 + t16;
    let t18: Real = 2.0 * t17;
    let t19: Real = t18 * u[2];
    let t20: Real = t15 * t15;
    let t21: Real = t12 * t12;
    let t22: Real = t20 + t21;
    let t23: Real = 2.0 * t22;
    let t24: Real = 1.0 - t23;
    let t25: Real = t24 * u[0];
    let t26: Real = t11 * t15;
    let t27: Real = t14 * t12;
    let t28: Real = t26 - t27;
    let t29: Real = 2.0 * t28;
    let t30: Real = t29 * u[1];
    let t31: Real = t25 + t30;
    let t32: Real = t19 + t31;
    let t33: Real = t32 * s;
    let t34: Real = t15 * t12;
    let t35: Real = t14 * t11;
    let t36: Real = t34 - t35;
    let t37: Real = 2.0 * t36;
    let t38: Real = t37 * u[2];
    let t39: Real = t26 + t27;
    let t40: Real = 2.0 * t39;
    let t41: Real = t40 * u[0];
    let t42: Real = t11 * t11;
    let t43: Real = t42 + t21;
    let t44: Real = 2.0 * t43;
    let t45: Real = 1.0 - t44;
    let t46: Real = t45 * u[1];
    let t47: Real = t41 + t46;
    let t48: Real = t38 + t47;
    let t49: Real = t48 * s;
    let t50: Real = t42 + t20;
    let t51: Real = 2.0 * t50;
    let t52: Real = 1.0 - t51;
    let t53: Real = t52 * u[2];
    let t54: Real = t13 - t16;
    let t55: Real = 2.0 * t54;
    let t56: Real = t55 * u[0];
    let t57: Real = t34 + t35;
    let t58: Real = 2.0 * t57;
    let t59: Real = t58 * u[1];
    let t60: Real = t56 + t59;
    let t61: Real = t53 + t60;
    let t62: Real = (-9.18) + t61;
    let t63: Real = t62 * s;
    let t64: Real = 0.5 * x[10];
    let t65: Real = t11 * t64;
    let t66: Real = -t65;
    let t67: Real = 0.5 * x[11];
    let t68: Real = t15 * t67;
    let t69: Real = t66 - t68;
    let t70: Real = 0.5 * x[12];
    let t71: Real = t12 * t70;
    let t72: Real = t69 - t71;
    let t73: Real = t72 * s;
    let t74: Real = t14 * t64;
    let t75: Real = t15 * t70;
    let t76: Real = t74 + t75;
    let t77: Real = t12 * t67;
    let t78: Real = t76 - t77;
    let t79: Real = t78 * s;
    let t80: Real = t12 * t64;
    let t81: Real = t14 * t67;
    let t82: Real = t11 * t70;
    let t83: Real = t81 - t82;
    let t84: Real = t80 + t83;
    let t85: Real = t84 * s;
    let t86: Real = t14 * t70;
    let t87: Real = t11 * t67;
    let t88: Real = t86 + t87;
    let t89: Real = t15 * t64;
    let t90: Real = t88 - t89;
    let t91: Real = t90 * s;
    let t92: Real = u[3] * s;
    let t93: Real = u[4] * s;
    let t94: Real = u[5] * s;
    let t95: Real = u[5] * u[5];
    let t96: Real = u[4] * u[4];
    let t97: Real = u[3] * u[3];
    let t98: Real = u[2] * u[2];
    let t99: Real = u[0] * u[0];
    let t100: Real = u[1] * u[1];
    let t101: Real = t99 + t100;
    let t102: Real = t98 + t101;
    let t103: Real = t97 + t102;
    let t104: Real = t96 + t103;
    let t105: Real = t95 + t104;
    let t106: Real = Float::sqrt(t105);
    let t107: Real = t106 * s;
    let t108: Real = 6.283185307179586 * x[14];
    let t109: Real = t108 / 40.0;
    let t110: Real = Float::sin(t109);
    let t111: Real = 10.0 * t110;
    let t112: Real = t110 * t111;
    let t113: Real = 2.0 + t112;
    let t114: Real = t113 - x[2];
    let t115: Real = t114 * t114;
    let t116: Real = 20.0 * t110;
    let t117: Real = t116 + 13.0;
    let t118: Real = t117 - x[0];
    let t119: Real = t118 * t118;
    let t120: Real = Float::cos(t109);
    let t121: Real = t116 * t120;
    let t122: Real = t121 - x[1];
    let t123: Real = t122 * t122;
    let t124: Real = t119 + t123;
    let t125: Real = t115 + t124;
    let t126: Real = Float::sqrt(t125);
    let t127: Real = t126 - p.range_max;
    let t128: Real = Float::max(0.0, t127);
    let t129: Real = t128 * t128;
    let t130: Real = p.range_min - t126;
    let t131: Real = Float::max(0.0, t130);
    let t132: Real = t131 * t131;
    let t133: Real = t58 * t114;
    let t134: Real = t29 * t118;
    let t135: Real = t45 * t122;
    let t136: Real = t134 + t135;
    let t137: Real = t133 + t136;
    let t138: Real = 1.7320508075688774 * t137;
    let t139: Real = Float::abs(t138);
    let t140: Real = t52 * t114;
    let t141: Real = t18 * t118;
    let t142: Real = t37 * t122;
    let t143: Real = t141 + t142;
    let t144: Real = t140 + t143;
    let t145: Real = 2.414213562373095 * t144;
    let t146: Real = Float::abs(t145);
    let t147: Real = Float::max(t139, t146);
    let t148: Real = 4.47213595499958 * t147;
    let t149: Real = t55 * t114;
    let t150: Real = t24 * t118;
    let t151: Real = t40 * t122;
    let t152: Real = t150 + t151;
    let t153: Real = t149 + t152;
    let t154: Real = 4.47213595499958 * t153;
    let t155: Real = t148 - t154;
    let t156: Real = Float::max(0.0, t155);
    let t157: Real = t156 * t156;
    let t158: Real = -x[13];
    let t159: Real = Float::max(0.0, t158);
    let t160: Real = t159 * t159;
    let t161: Real = x[13] - 2000.0;
    let t162: Real = Float::max(0.0, t161);
    let t163: Real = t162 * t162;
    let t164: Real = (-10.0) - x[12];
    let t165: Real = Float::max(0.0, t164);
    let t166: Real = t165 * t165;
    let t167: Real = x[12] - 10.0;
    let t168: Real = Float::max(0.0, t167);
    let t169: Real = t168 * t168;
    let t170: Real = (-10.0) - x[11];
    let t171: Real = Float::max(0.0, t170);
    let t172: Real = t171 * t171;
    let t173: Real = x[11] - 10.0;
    let t174: Real = Float::max(0.0, t173);
    let t175: Real = t174 * t174;
    let t176: Real = (-10.0) - x[10];
    let t177: Real = Float::max(0.0, t176);
    let t178: Real = t177 * t177;
    let t179: Real = x[10] - 10.0;
    let t180: Real = Float::max(0.0, t179);
    let t181: Real = t180 * t180;
    let t182: Real = (-1.0) - x[9];
    let t183: Real = Float::max(0.0, t182);
    let t184: Real = t183 * t183;
    let t185: Real = x[9] - 1.0;
    let t186: Real = Float::max(0.0, t185);
    let t187: Real = t186 * t186;
    let t188: Real = (-1.0) - x[8];
    let t189: Real = Float::max(0.0, t188);
    let t190: Real = t189 * t189;
    let t191: Real = x[8] - 1.0;
    let t192: Real = Float::max(0.0, t191);
    let t193: Real = t192 * t192;
    let t194: Real = (-1.0) - x[7];
    let t195: Real = Float::max(0.0, t194);
    let t196: Real = t195 * t195;
    let t197: Real = x[7] - 1.0;
    let t198: Real = Float::max(0.0, t197);
    let t199: Real = t198 * t198;
    let t200: Real = (-1.0) - x[6];
    let t201: Real = Float::max(0.0, t200);
    let t202: Real = t201 * t201;
    let t203: Real = x[6] - 1.0;
    let t204: Real = Float::max(0.0, t203);
    let t205: Real = t204 * t204;
    let t206: Real = (-100.0) - x[5];
    let t207: Real = Float::max(0.0, t206);
    let t208: Real = t207 * t207;
    let t209: Real = x[5] - 100.0;
    let t210: Real = Float::max(0.0, t209);
    let t211: Real = t210 * t210;
    let t212: Real = (-100.0) - x[4];
    let t213: Real = Float::max(0.0, t212);
    let t214: Real = t213 * t213;
    let t215: Real = x[4] - 100.0;
    let t216: Real = Float::max(0.0, t215);
    let t217: Real = t216 * t216;
    let t218: Real = (-100.0) - x[3];
    let t219: Real = Float::max(0.0, t218);
    let t220: Real = t219 * t219;
    let t221: Real = x[3] - 100.0;
    let t222: Real = Float::max(0.0, t221);
    let t223: Real = t222 * t222;
    let t224: Real = (-10.0) - x[2];
    let t225: Real = Float::max(0.0, t224);
    let t226: Real = t225 * t225;
    let t227: Real = x[2] - 50.0;
    let t228: Real = Float::max(0.0, t227);
    let t229: Real = t228 * t228;
    let t230: Real = (-100.0) - x[1];
    let t231: Real = Float::max(0.0, t230);
    let t232: Real = t231 * t231;
    let t233: Real = x[1] - 100.0;
    let t234: Real = Float::max(0.0, t233);
    let t235: Real = t234 * t234;
    let t236: Real = x[0] - 200.0;
    let t237: Real = Float::max(0.0, t236);
    let t238: Real = t237 * t237;
    let t239: Real = (-100.0) - x[0];
    let t240: Real = Float::max(0.0, t239);
    let t241: Real = t240 * t240;
    let t242: Real = t238 + t241;
    let t243: Real = t235 + t242;
    let t244: Real = t232 + t243;
    let t245: Real = t229 + t244;
    let t246: Real = t226 + t245;
    let t247: Real = t223 + t246;
    let t248: Real = t220 + t247;
    let t249: Real = t217 + t248;
    let t250: Real = t214 + t249;
    let t251: Real = t211 + t250;
    let t252: Real = t208 + t251;
    let t253: Real = t205 + t252;
    let t254: Real = t202 + t253;
    let t255: Real = t199 + t254;
    let t256: Real = t196 + t255;
    let t257: Real = t193 + t256;
    let t258: Real = t190 + t257;
    let t259: Real = t187 + t258;
    let t260: Real = t184 + t259;
    let t261: Real = t181 + t260;
    let t262: Real = t178 + t261;
    let t263: Real = t175 + t262;
    let t264: Real = t172 + t263;
    let t265: Real = t169 + t264;
    let t266: Real = t166 + t265;
    let t267: Real = t163 + t266;
    let t268: Real = t160 + t267;
    let t269: Real = t157 + t268;
    let t270: Real = t132 + t269;
    let t271: Real = t129 + t270;
    let t272: Real = t271 * s;
    let t273: Real = 2.0 * x[6];
    let t274: Real = 0.5 / t10;
    let t275: Real = t273 * t274;
    let t276: Real = t11 * t275;
    let t277: Real = t276 / t10;
    let t278: Real = t12 * t277;
    let t279: Real = -t278;
    let t280: Real = t12 * t275;
    let t281: Real = t280 / t10;
    let t282: Real = t11 * t281;
    let t283: Real = t279 - t282;
    let t284: Real = t14 * t275;
    let t285: Real = 1.0 - t284;
    let t286: Real = t285 / t10;
    let t287: Real = t15 * t286;
    let t288: Real = t15 * t275;
    let t289: Real = t288 / t10;
    let t290: Real = t14 * t289;
    let t291: Real = t287 - t290;
    let t292: Real = t283 + t291;
    let t293: Real = 2.0 * t292;
    let t294: Real = u[2] * t293;
    let t295: Real = t15 * t277;
    let t296: Real = -t295;
    let t297: Real = t11 * t289;
    let t298: Real = t296 - t297;
    let t299: Real = t12 * t286;
    let t300: Real = t14 * t281;
    let t301: Real = t299 - t300;
    let t302: Real = t298 - t301;
    let t303: Real = 2.0 * t302;
    let t304: Real = u[1] * t303;
    let t305: Real = 2.0 * t15;
    let t306: Real = t289 * t305;
    let t307: Real = -t306;
    let t308: Real = 2.0 * t12;
    let t309: Real = t281 * t308;
    let t310: Real = t307 - t309;
    let t311: Real = 2.0 * t310;
    let t312: Real = u[0] * t311;
    let t313: Real = t304 - t312;
    let t314: Real = t294 + t313;
    let t315: Real = s * t314;
    let t316: Real = 2.0 * x[7];
    let t317: Real = t274 * t316;
    let t318: Real = t11 * t317;
    let t319: Real = 1.0 - t318;
    let t320: Real = t319 / t10;
    let t321: Real = t12 * t320;
    let t322: Real = t12 * t317;
    let t323: Real = t322 / t10;
    let t324: Real = t11 * t323;
    let t325: Real = t321 - t324;
    let t326: Real = t14 * t317;
    let t327: Real = t326 / t10;
    let t328: Real = t15 * t327;
    let t329: Real = -t328;
    let t330: Real = t15 * t317;
    let t331: Real = t330 / t10;
    let t332: Real = t14 * t331;
    let t333: Real = t329 - t332;
    let t334: Real = t325 + t333;
    let t335: Real = 2.0 * t334;
    let t336: Real = u[2] * t335;
    let t337: Real = t15 * t320;
    let t338: Real = t11 * t331;
    let t339: Real = t337 - t338;
    let t340: Real = t12 * t327;
    let t341: Real = -t340;
    let t342: Real = t14 * t323;
    let t343: Real = t341 - t342;
    let t344: Real = t339 - t343;
    let t345: Real = 2.0 * t344;
    let t346: Real = u[1] * t345;
    let t347: Real = t305 * t331;
    let t348: Real = -t347;
    let t349: Real = t308 * t323;
    let t350: Real = t348 - t349;
    let t351: Real = 2.0 * t350;
    let t352: Real = u[0] * t351;
    let t353: Real = t346 - t352;
    let t354: Real = t336 + t353;
    let t355: Real = s * t354;
    let t356: Real = 2.0 * x[8];
    let t357: Real = t274 * t356;
    let t358: Real = t11 * t357;
    let t359: Real = t358 / t10;
    let t360: Real = t12 * t359;
    let t361: Real = -t360;
    let t362: Real = t12 * t357;
    let t363: Real = t362 / t10;
    let t364: Real = t11 * t363;
    let t365: Real = t361 - t364;
    let t366: Real = t15 * t357;
    let t367: Real = 1.0 - t366;
    let t368: Real = t367 / t10;
    let t369: Real = t14 * t368;
    let t370: Real = t14 * t357;
    let t371: Real = t370 / t10;
    let t372: Real = t15 * t371;
    let t373: Real = t369 - t372;
    let t374: Real = t365 + t373;
    let t375: Real = 2.0 * t374;
    let t376: Real = u[2] * t375;
    let t377: Real = t11 * t368;
    let t378: Real = t15 * t359;
    let t379: Real = t377 - t378;
    let t380: Real = t12 * t371;
    let t381: Real = -t380;
    let t382: Real = t14 * t363;
    let t383: Real = t381 - t382;
    let t384: Real = t379 - t383;
    let t385: Real = 2.0 * t384;
    let t386: Real = u[1] * t385;
    let t387: Real = t305 * t368;
    let t388: Real = t308 * t363;
    let t389: Real = t387 - t388;
    let t390: Real = 2.0 * t389;
    let t391: Real = u[0] * t390;
    let t392: Real = t386 - t391;
    let t393: Real = t376 + t392;
    let t394: Real = s * t393;
    let t395: Real = 2.0 * x[9];
    let t396: Real = t274 * t395;
    let t397: Real = t12 * t396;
    let t398: Real = 1.0 - t397;
    let t399: Real = t398 / t10;
    let t400: Real = t11 * t399;
    let t401: Real = t11 * t396;
    let t402: Real = t401 / t10;
    let t403: Real = t12 * t402;
    let t404: Real = t400 - t403;
    let t405: Real = t14 * t396;
    let t406: Real = t405 / t10;
    let t407: Real = t15 * t406;
    let t408: Real = -t407;
    let t409: Real = t15 * t396;
    let t410: Real = t409 / t10;
    let t411: Real = t14 * t410;
    let t412: Real = t408 - t411;
    let t413: Real = t404 + t412;
    let t414: Real = 2.0 * t413;
    let t415: Real = u[2] * t414;
    let t416: Real = t15 * t402;
    let t417: Real = -t416;
    let t418: Real = t11 * t410;
    let t419: Real = t417 - t418;
    let t420: Real = t14 * t399;
    let t421: Real = t12 * t406;
    let t422: Real = t420 - t421;
    let t423: Real = t419 - t422;
    let t424: Real = 2.0 * t423;
    let t425: Real = u[1] * t424;
    let t426: Real = t308 * t399;
    let t427: Real = t305 * t410;
    let t428: Real = t426 - t427;
    let t429: Real = 2.0 * t428;
    let t430: Real = u[0] * t429;
    let t431: Real = t425 - t430;
    let t432: Real = t415 + t431;
    let t433: Real = s * t432;
    let t434: Real = t12 * t289;
    let t435: Real = -t434;
    let t436: Real = t15 * t281;
    let t437: Real = t435 - t436;
    let t438: Real = t11 * t286;
    let t439: Real = t14 * t277;
    let t440: Real = t438 - t439;
    let t441: Real = t437 - t440;
    let t442: Real = 2.0 * t441;
    let t443: Real = u[2] * t442;
    let t444: Real = t298 + t301;
    let t445: Real = 2.0 * t444;
    let t446: Real = u[0] * t445;
    let t447: Real = 2.0 * t11;
    let t448: Real = t277 * t447;
    let t449: Real = -t448;
    let t450: Real = t449 - t309;
    let t451: Real = 2.0 * t450;
    let t452: Real = u[1] * t451;
    let t453: Real = t446 - t452;
    let t454: Real = t443 + t453;
    let t455: Real = s * t454;
    let t456: Real = t12 * t331;
    let t457: Real = -t456;
    let t458: Real = t15 * t323;
    let t459: Real = t457 - t458;
    let t460: Real = t14 * t320;
    let t461: Real = t11 * t327;
    let t462: Real = t460 - t461;
    let t463: Real = t459 - t462;
    let t464: Real = 2.0 * t463;
    let t465: Real = u[2] * t464;
    let t466: Real = t339 + t343;
    let t467: Real = 2.0 * t466;
    let t468: Real = u[0] * t467;
    let t469: Real = t320 * t447;
    let t470: Real = t469 - t349;
    let t471: Real = 2.0 * t470;
    let t472: Real = u[1] * t471;
    let t473: Real = t468 - t472;
    let t474: Real = t465 + t473;
    let t475: Real = s * t474;
    let t476: Real = t12 * t368;
    let t477: Real = t15 * t363;
    let t478: Real = t476 - t477;
    let t479: Real = t11 * t371;
    let t480: Real = -t479;
    let t481: Real = t14 * t359;
    let t482: Real = t480 - t481;
    let t483: Real = t478 - t482;
    let t484: Real = 2.0 * t483;
    let t485: Real = u[2] * t484;
    let t486: Real = t379 + t383;
    let t487: Real = 2.0 * t486;
    let t488: Real = u[0] * t487;
    let t489: Real = t359 * t447;
    let t490: Real = -t489;
    let t491: Real = t490 - t388;
    let t492: Real = 2.0 * t491;
    let t493: Real = u[1] * t492;
    let t494: Real = t488 - t493;
    let t495: Real = t485 + t494;
    let t496: Real = s * t495;
    let t497: Real = t15 * t399;
    let t498: Real = t12 * t410;
    let t499: Real = t497 - t498;
    let t500: Real = t11 * t406;
    let t501: Real = -t500;
    let t502: Real = t14 * t402;
    let t503: Real = t501 - t502;
    let t504: Real = t499 - t503;
    let t505: Real = 2.0 * t504;
    let t506: Real = u[2] * t505;
    let t507: Real = t419 + t422;
    let t508: Real = 2.0 * t507;
    let t509: Real = u[0] * t508;
    let t510: Real = t402 * t447;
    let t511: Real = t426 - t510;
    let t512: Real = 2.0 * t511;
    let t513: Real = u[1] * t512;
    let t514: Real = t509 - t513;
    let t515: Real = t506 + t514;
    let t516: Real = s * t515;
    let t517: Real = t283 - t291;
    let t518: Real = 2.0 * t517;
    let t519: Real = u[0] * t518;
    let t520: Real = t437 + t440;
    let t521: Real = 2.0 * t520;
    let t522: Real = u[1] * t521;
    let t523: Real = t519 + t522;
    let t524: Real = t449 - t306;
    let t525: Real = 2.0 * t524;
    let t526: Real = u[2] * t525;
    let t527: Real = t523 - t526;
    let t528: Real = s * t527;
    let t529: Real = t325 - t333;
    let t530: Real = 2.0 * t529;
    let t531: Real = u[0] * t530;
    let t532: Real = t459 + t462;
    let t533: Real = 2.0 * t532;
    let t534: Real = u[1] * t533;
    let t535: Real = t531 + t534;
    let t536: Real = t469 - t347;
    let t537: Real = 2.0 * t536;
    let t538: Real = u[2] * t537;
    let t539: Real = t535 - t538;
    let t540: Real = s * t539;
    let t541: Real = t365 - t373;
    let t542: Real = 2.0 * t541;
    let t543: Real = u[0] * t542;
    let t544: Real = t478 + t482;
    let t545: Real = 2.0 * t544;
    let t546: Real = u[1] * t545;
    let t547: Real = t543 + t546;
    let t548: Real = t387 - t489;
    let t549: Real = 2.0 * t548;
    let t550: Real = u[2] * t549;
    let t551: Real = t547 - t550;
    let t552: Real = s * t551;
    let t553: Real = t404 - t412;
    let t554: Real = 2.0 * t553;
    let t555: Real = u[0] * t554;
    let t556: Real = t499 + t503;
    let t557: Real = 2.0 * t556;
    let t558: Real = u[1] * t557;
    let t559: Real = t555 + t558;
    let t560: Real = -t510;
    let t561: Real = t560 - t427;
    let t562: Real = 2.0 * t561;
    let t563: Real = u[2] * t562;
    let t564: Real = t559 - t563;
    let t565: Real = s * t564;
    let t566: Real = t64 * t277;
    let t567: Real = t67 * t289;
    let t568: Real = t566 + t567;
    let t569: Real = t70 * t281;
    let t570: Real = t568 + t569;
    let t571: Real = s * t570;
    let t572: Real = t67 * t331;
    let t573: Real = t64 * t320;
    let t574: Real = t572 - t573;
    let t575: Real = t70 * t323;
    let t576: Real = t574 + t575;
    let t577: Real = s * t576;
    let t578: Real = t64 * t359;
    let t579: Real = t67 * t368;
    let t580: Real = t578 - t579;
    let t581: Real = t70 * t363;
    let t582: Real = t580 + t581;
    let t583: Real = s * t582;
    let t584: Real = t64 * t402;
    let t585: Real = t67 * t410;
    let t586: Real = t584 + t585;
    let t587: Real = t70 * t399;
    let t588: Real = t586 - t587;
    let t589: Real = s * t588;
    let t590: Real = 0.5 * t11;
    let t591: Real = s * t590;
    let t592: Real = -t591;
    let t593: Real = 0.5 * t15;
    let t594: Real = s * t593;
    let t595: Real = -t594;
    let t596: Real = 0.5 * t12;
    let t597: Real = s * t596;
    let t598: Real = -t597;
    let t599: Real = t64 * t286;
    let t600: Real = t70 * t289;
    let t601: Real = t599 - t600;
    let t602: Real = t67 * t281;
    let t603: Real = t601 + t602;
    let t604: Real = s * t603;
    let t605: Real = t64 * t327;
    let t606: Real = -t605;
    let t607: Real = t70 * t331;
    let t608: Real = t606 - t607;
    let t609: Real = t67 * t323;
    let t610: Real = t608 + t609;
    let t611: Real = s * t610;
    let t612: Real = t70 * t368;
    let t613: Real = t64 * t371;
    let t614: Real = t612 - t613;
    let t615: Real = t67 * t363;
    let t616: Real = t614 + t615;
    let t617: Real = s * t616;
    let t618: Real = t64 * t406;
    let t619: Real = -t618;
    let t620: Real = t70 * t410;
    let t621: Real = t619 - t620;
    let t622: Real = t67 * t399;
    let t623: Real = t621 - t622;
    let t624: Real = s * t623;
    let t625: Real = 0.5 * t14;
    let t626: Real = s * t625;
    let t627: Real = t67 * t286;
    let t628: Real = t70 * t277;
    let t629: Real = t627 + t628;
    let t630: Real = t64 * t281;
    let t631: Real = t629 - t630;
    let t632: Real = s * t631;
    let t633: Real = t67 * t327;
    let t634: Real = -t633;
    let t635: Real = t70 * t320;
    let t636: Real = t634 - t635;
    let t637: Real = t64 * t323;
    let t638: Real = t636 - t637;
    let t639: Real = s * t638;
    let t640: Real = t70 * t359;
    let t641: Real = t67 * t371;
    let t642: Real = t640 - t641;
    let t643: Real = t64 * t363;
    let t644: Real = t642 - t643;
    let t645: Real = s * t644;
    let t646: Real = t64 * t399;
    let t647: Real = t70 * t402;
    let t648: Real = t67 * t406;
    let t649: Real = t647 - t648;
    let t650: Real = t646 + t649;
    let t651: Real = s * t650;
    let t652: Real = t70 * t286;
    let t653: Real = t67 * t277;
    let t654: Real = t652 - t653;
    let t655: Real = t64 * t289;
    let t656: Real = t654 + t655;
    let t657: Real = s * t656;
    let t658: Real = t67 * t320;
    let t659: Real = t70 * t327;
    let t660: Real = t658 - t659;
    let t661: Real = t64 * t331;
    let t662: Real = t660 + t661;
    let t663: Real = s * t662;
    let t664: Real = t70 * t371;
    let t665: Real = -t664;
    let t666: Real = t67 * t359;
    let t667: Real = t665 - t666;
    let t668: Real = t64 * t368;
    let t669: Real = t667 - t668;
    let t670: Real = s * t669;
    let t671: Real = t70 * t406;
    let t672: Real = -t671;
    let t673: Real = t67 * t402;
    let t674: Real = t672 - t673;
    let t675: Real = t64 * t410;
    let t676: Real = t674 + t675;
    let t677: Real = s * t676;
    let t678: Real = 2.0 * t118;
    let t679: Real = 0.5 / t126;
    let t680: Real = t678 * t679;
    let t681: Real = if t130 > 0.0 { 1.0 } else { 0.0 };
    let t682: Real = t680 * t681;
    let t683: Real = 2.0 * t131;
    let t684: Real = t682 * t683;
    let t685: Real = 1.7320508075688774 * t29;
    let t686: Real = Float::signum0(t138);
    let t687: Real = t685 * t686;
    let t688: Real = t146 - t139;
    let t689: Real = if t688 > 0.0 { 1.0 } else { 0.0 };
    let t690: Real = 1.0 - t689;
    let t691: Real = t687 * t690;
    let t692: Real = -t691;
    let t693: Real = 2.414213562373095 * t18;
    let t694: Real = Float::signum0(t145);
    let t695: Real = t693 * t694;
    let t696: Real = t695 * t689;
    let t697: Real = t692 - t696;
    let t698: Real = 4.47213595499958 * t697;
    let t699: Real = t23 - 1.0;
    let t700: Real = 4.47213595499958 * t699;
    let t701: Real = t698 - t700;
    let t702: Real = if t155 > 0.0 { 1.0 } else { 0.0 };
    let t703: Real = t701 * t702;
    let t704: Real = 2.0 * t156;
    let t705: Real = t703 * t704;
    let t706: Real = if t236 > 0.0 { 1.0 } else { 0.0 };
    let t707: Real = 2.0 * t237;
    let t708: Real = t706 * t707;
    let t709: Real = if t239 > 0.0 { 1.0 } else { 0.0 };
    let t710: Real = 2.0 * t240;
    let t711: Real = t709 * t710;
    let t712: Real = t708 - t711;
    let t713: Real = t705 + t712;
    let t714: Real = t684 + t713;
    let t715: Real = if t127 > 0.0 { 1.0 } else { 0.0 };
    let t716: Real = t680 * t715;
    let t717: Real = 2.0 * t128;
    let t718: Real = t716 * t717;
    let t719: Real = t714 - t718;
    let t720: Real = s * t719;
    let t721: Real = 2.0 * t122;
    let t722: Real = t679 * t721;
    let t723: Real = t681 * t722;
    let t724: Real = t683 * t723;
    let t725: Real = t44 - 1.0;
    let t726: Real = 1.7320508075688774 * t725;
    let t727: Real = t686 * t726;
    let t728: Real = t690 * t727;
    let t729: Real = 2.414213562373095 * t37;
    let t730: Real = t694 * t729;
    let t731: Real = t689 * t730;
    let t732: Real = t728 - t731;
    let t733: Real = 4.47213595499958 * t732;
    let t734: Real = 4.47213595499958 * t40;
    let t735: Real = t733 + t734;
    let t736: Real = t702 * t735;
    let t737: Real = t704 * t736;
    let t738: Real = if t233 > 0.0 { 1.0 } else { 0.0 };
    let t739: Real = 2.0 * t234;
    let t740: Real = t738 * t739;
    let t741: Real = if t230 > 0.0 { 1.0 } else { 0.0 };
    let t742: Real = 2.0 * t231;
    let t743: Real = t741 * t742;
    let t744: Real = t740 - t743;
    let t745: Real = t737 + t744;
    let t746: Real = t724 + t745;
    let t747: Real = t715 * t722;
    let t748: Real = t717 * t747;
    let t749: Real = t746 - t748;
    let t750: Real = s * t749;
    let t751: Real = 2.0 * t114;
    let t752: Real = t679 * t751;
    let t753: Real = t681 * t752;
    let t754: Real = t683 * t753;
    let t755: Real = t51 - 1.0;
    let t756: Real = 2.414213562373095 * t755;
    let t757: Real = t694 * t756;
    let t758: Real = t689 * t757;
    let t759: Real = 1.7320508075688774 * t58;
    let t760: Real = t686 * t759;
    let t761: Real = t690 * t760;
    let t762: Real = t758 - t761;
    let t763: Real = 4.47213595499958 * t762;
    let t764: Real = 4.47213595499958 * t55;
    let t765: Real = t763 + t764;
    let t766: Real = t702 * t765;
    let t767: Real = t704 * t766;
    let t768: Real = if t227 > 0.0 { 1.0 } else { 0.0 };
    let t769: Real = 2.0 * t228;
    let t770: Real = t768 * t769;
    let t771: Real = if t224 > 0.0 { 1.0 } else { 0.0 };
    let t772: Real = 2.0 * t225;
    let t773: Real = t771 * t772;
    let t774: Real = t770 - t773;
    let t775: Real = t767 + t774;
    let t776: Real = t754 + t775;
    let t777: Real = t715 * t752;
    let t778: Real = t717 * t777;
    let t779: Real = t776 - t778;
    let t780: Real = s * t779;
    let t781: Real = if t221 > 0.0 { 1.0 } else { 0.0 };
    let t782: Real = 2.0 * t222;
    let t783: Real = t781 * t782;
    let t784: Real = if t218 > 0.0 { 1.0 } else { 0.0 };
    let t785: Real = 2.0 * t219;
    let t786: Real = t784 * t785;
    let t787: Real = t783 - t786;
    let t788: Real = s * t787;
    let t789: Real = if t215 > 0.0 { 1.0 } else { 0.0 };
    let t790: Real = 2.0 * t216;
    let t791: Real = t789 * t790;
    let t792: Real = if t212 > 0.0 { 1.0 } else { 0.0 };
    let t793: Real = 2.0 * t213;
    let t794: Real = t792 * t793;
    let t795: Real = t791 - t794;
    let t796: Real = s * t795;
    let t797: Real = if t209 > 0.0 { 1.0 } else { 0.0 };
    let t798: Real = 2.0 * t210;
    let t799: Real = t797 * t798;
    let t800: Real = if t206 > 0.0 { 1.0 } else { 0.0 };
    let t801: Real = 2.0 * t207;
    let t802: Real = t800 * t801;
    let t803: Real = t799 - t802;
    let t804: Real = s * t803;
    let t805: Real = t114 * t521;
    let t806: Real = t118 * t303;
    let t807: Real = t122 * t451;
    let t808: Real = t806 - t807;
    let t809: Real = t805 + t808;
    let t810: Real = 1.7320508075688774 * t809;
    let t811: Real = t686 * t810;
    let t812: Real = t690 * t811;
    let t813: Real = t118 * t293;
    let t814: Real = t122 * t442;
    let t815: Real = t813 + t814;
    let t816: Real = t114 * t525;
    let t817: Real = t815 - t816;
    let t818: Real = 2.414213562373095 * t817;
    let t819: Real = t694 * t818;
    let t820: Real = t689 * t819;
    let t821: Real = t812 + t820;
    let t822: Real = 4.47213595499958 * t821;
    let t823: Real = t114 * t518;
    let t824: Real = t122 * t445;
    let t825: Real = t118 * t311;
    let t826: Real = t824 - t825;
    let t827: Real = t823 + t826;
    let t828: Real = 4.47213595499958 * t827;
    let t829: Real = t822 - t828;
    let t830: Real = t702 * t829;
    let t831: Real = t704 * t830;
    let t832: Real = if t203 > 0.0 { 1.0 } else { 0.0 };
    let t833: Real = 2.0 * t204;
    let t834: Real = t832 * t833;
    let t835: Real = if t200 > 0.0 { 1.0 } else { 0.0 };
    let t836: Real = 2.0 * t201;
    let t837: Real = t835 * t836;
    let t838: Real = t834 - t837;
    let t839: Real = t831 + t838;
    let t840: Real = s * t839;
    let t841: Real = t114 * t533;
    let t842: Real = t118 * t345;
    let t843: Real = t122 * t471;
    let t844: Real = t842 - t843;
    let t845: Real = t841 + t844;
    let t846: Real = 1.7320508075688774 * t845;
    let t847: Real = t686 * t846;
    let t848: Real = t690 * t847;
    let t849: Real = t118 * t335;
    let t850: Real = t122 * t464;
    let t851: Real = t849 + t850;
    let t852: Real = t114 * t537;
    let t853: Real = t851 - t852;
    let t854: Real = 2.414213562373095 * t853;
    let t855: Real = t694 * t854;
    let t856: Real = t689 * t855;
    let t857: Real = t848 + t856;
    let t858: Real = 4.47213595499958 * t857;
    let t859: Real = t114 * t530;
    let t860: Real = t122 * t467;
    let t861: Real = t118 * t351;
    let t862: Real = t860 - t861;
    let t863: Real = t859 + t862;
    let t864: Real = 4.47213595499958 * t863;
    let t865: Real = t858 - t864;
    let t866: Real = t702 * t865;
    let t867: Real = t704 * t866;
    let t868: Real = if t197 > 0.0 { 1.0 } else { 0.0 };
    let t869: Real = 2.0 * t198;
    let t870: Real = t868 * t869;
    let t871: Real = if t194 > 0.0 { 1.0 } else { 0.0 };
    let t872: Real = 2.0 * t195;
    let t873: Real = t871 * t872;
    let t874: Real = t870 - t873;
    let t875: Real = t867 + t874;
    let t876: Real = s * t875;
    let t877: Real = t114 * t545;
    let t878: Real = t118 * t385;
    let t879: Real = t122 * t492;
    let t880: Real = t878 - t879;
    let t881: Real = t877 + t880;
    let t882: Real = 1.7320508075688774 * t881;
    let t883: Real = t686 * t882;
    let t884: Real = t690 * t883;
    let t885: Real = t118 * t375;
    let t886: Real = t122 * t484;
    let t887: Real = t885 + t886;
    let t888: Real = t114 * t549;
    let t889: Real = t887 - t888;
    let t890: Real = 2.414213562373095 * t889;
    let t891: Real = t694 * t890;
    let t892: Real = t689 * t891;
    let t893: Real = t884 + t892;
    let t894: Real = 4.47213595499958 * t893;
    let t895: Real = t114 * t542;
    let t896: Real = t122 * t487;
    let t897: Real = t118 * t390;
    let t898: Real = t896 - t897;
    let t899: Real = t895 + t898;
    let t900: Real = 4.47213595499958 * t899;
    let t901: Real = t894 - t900;
    let t902: Real = t702 * t901;
    let t903: Real = t704 * t902;
    let t904: Real = if t191 > 0.0 { 1.0 } else { 0.0 };
    let t905: Real = 2.0 * t192;
    let t906: Real = t904 * t905;
    let t907: Real = if t188 > 0.0 { 1.0 } else { 0.0 };
    let t908: Real = 2.0 * t189;
    let t909: Real = t907 * t908;
    let t910: Real = t906 - t909;
    let t911: Real = t903 + t910;
    let t912: Real = s * t911;
    let t913: Real = t114 * t557;
    let t914: Real = t118 * t424;
    let t915: Real = t122 * t512;
    let t916: Real = t914 - t915;
    let t917: Real = t913 + t916;
    let t918: Real = 1.7320508075688774 * t917;
    let t919: Real = t686 * t918;
    let t920: Real = t690 * t919;
    let t921: Real = t118 * t414;
    let t922: Real = t122 * t505;
    let t923: Real = t921 + t922;
    let t924: Real = t114 * t562;
    let t925: Real = t923 - t924;
    let t926: Real = 2.414213562373095 * t925;
    let t927: Real = t694 * t926;
    let t928: Real = t689 * t927;
    let t929: Real = t920 + t928;
    let t930: Real = 4.47213595499958 * t929;
    let t931: Real = t114 * t554;
    let t932: Real = t122 * t508;
    let t933: Real = t118 * t429;
    let t934: Real = t932 - t933;
    let t935: Real = t931 + t934;
    let t936: Real = 4.47213595499958 * t935;
    let t937: Real = t930 - t936;
    let t938: Real = t702 * t937;
    let t939: Real = t704 * t938;
    let t940: Real = if t185 > 0.0 { 1.0 } else { 0.0 };
    let t941: Real = 2.0 * t186;
    let t942: Real = t940 * t941;
    let t943: Real = if t182 > 0.0 { 1.0 } else { 0.0 };
    let t944: Real = 2.0 * t183;
    let t945: Real = t943 * t944;
    let t946: Real = t942 - t945;
    let t947: Real = t939 + t946;
    let t948: Real = s * t947;
    let t949: Real = if t179 > 0.0 { 1.0 } else { 0.0 };
    let t950: Real = 2.0 * t180;
    let t951: Real = t949 * t950;
    let t952: Real = if t176 > 0.0 { 1.0 } else { 0.0 };
    let t953: Real = 2.0 * t177;
    let t954: Real = t952 * t953;
    let t955: Real = t951 - t954;
    let t956: Real = s * t955;
    let t957: Real = if t173 > 0.0 { 1.0 } else { 0.0 };
    let t958: Real = 2.0 * t174;
    let t959: Real = t957 * t958;
    let t960: Real = if t170 > 0.0 { 1.0 } else { 0.0 };
    let t961: Real = 2.0 * t171;
    let t962: Real = t960 * t961;
    let t963: Real = t959 - t962;
    let t964: Real = s * t963;
    let t965: Real = if t167 > 0.0 { 1.0 } else { 0.0 };
    let t966: Real = 2.0 * t168;
    let t967: Real = t965 * t966;
    let t968: Real = if t164 > 0.0 { 1.0 } else { 0.0 };
    let t969: Real = 2.0 * t165;
    let t970: Real = t968 * t969;
    let t971: Real = t967 - t970;
    let t972: Real = s * t971;
    let t973: Real = if t161 > 0.0 { 1.0 } else { 0.0 };
    let t974: Real = 2.0 * t162;
    let t975: Real = t973 * t974;
    let t976: Real = if t158 > 0.0 { 1.0 } else { 0.0 };
    let t977: Real = 2.0 * t159;
    let t978: Real = t976 * t977;
    let t979: Real = t975 - t978;
    let t980: Real = s * t979;
    let t981: Real = 0.15707963267948966 * t120;
    let t982: Real = t111 * t981;
    let t983: Real = 10.0 * t981;
    let t984: Real = t110 * t983;
    let t985: Real = t982 + t984;
    let t986: Real = t751 * t985;
    let t987: Real = 20.0 * t981;
    let t988: Real = t678 * t987;
    let t989: Real = t120 * t987;
    let t990: Real = 0.15707963267948966 * t110;
    let t991: Real = t116 * t990;
    let t992: Real = t989 - t991;
    let t993: Real = t721 * t992;
    let t994: Real = t988 + t993;
    let t995: Real = t986 + t994;
    let t996: Real = t679 * t995;
    let t997: Real = t715 * t996;
    let t998: Real = t717 * t997;
    let t999: Real = t58 * t985;
    let t1000: Real = t29 * t987;
    let t1001: Real = t45 * t992;
    let t1002: Real = t1000 + t1001;
    let t1003: Real = t999 + t1002;
    let t1004: Real = 1.7320508075688774 * t1003;
    let t1005: Real = t686 * t1004;
    let t1006: Real = t690 * t1005;
    let t1007: Real = t52 * t985;
    let t1008: Real = t18 * t987;
    let t1009: Real = t37 * t992;
    let t1010: Real = t1008 + t1009;
    let t1011: Real = t1007 + t1010;
    let t1012: Real = 2.414213562373095 * t1011;
    let t1013: Real = t694 * t1012;
    let t1014: Real = t689 * t1013;
    let t1015: Real = t1006 + t1014;
    let t1016: Real = 4.47213595499958 * t1015;
    let t1017: Real = t55 * t985;
    let t1018: Real = t24 * t987;
    let t1019: Real = t40 * t992;
    let t1020: Real = t1018 + t1019;
    let t1021: Real = t1017 + t1020;
    let t1022: Real = 4.47213595499958 * t1021;
    let t1023: Real = t1016 - t1022;
    let t1024: Real = t702 * t1023;
    let t1025: Real = t704 * t1024;
    let t1026: Real = t681 * t996;
    let t1027: Real = t683 * t1026;
    let t1028: Real = t1025 - t1027;
    let t1029: Real = t998 + t1028;
    let t1030: Real = s * t1029;
    let t1031: Real = t24 * s;
    let t1032: Real = t29 * s;
    let t1033: Real = t18 * s;
    let t1034: Real = t40 * s;
    let t1035: Real = t45 * s;
    let t1036: Real = t37 * s;
    let t1037: Real = t55 * s;
    let t1038: Real = t58 * s;
    let t1039: Real = t52 * s;
    let t1040: Real = 2.0 * u[0];
    let t1041: Real = 0.5 / t106;
    let t1042: Real = t1040 * t1041;
    let t1043: Real = s * t1042;
    let t1044: Real = 2.0 * u[1];
    let t1045: Real = t1041 * t1044;
    let t1046: Real = s * t1045;
    let t1047: Real = 2.0 * u[2];
    let t1048: Real = t1041 * t1047;
    let t1049: Real = s * t1048;
    let t1050: Real = 2.0 * u[3];
    let t1051: Real = t1041 * t1050;
    let t1052: Real = s * t1051;
    let t1053: Real = 2.0 * u[4];
    let t1054: Real = t1041 * t1053;
    let t1055: Real = s * t1054;
    let t1056: Real = 2.0 * u[5];
    let t1057: Real = t1041 * t1056;
    let t1058: Real = s * t1057;
    f[0] = t0;
    f[1] = t1;
    f[2] = t2;
    f[3] = t33;
    f[4] = t49;
    f[5] = t63;
    f[6] = t73;
    f[7] = t79;
    f[8] = t85;
    f[9] = t91;
    f[10] = t92;
    f[11] = t93;
    f[12] = t94;
    f[13] = t107;
    f[14] = s;
    f[15] = t272;
    a[0] = s;
    a[1] = s;
    a[2] = s;
    a[3] = t315;
    a[4] = t355;
    a[5] = t394;
    a[6] = t433;
    a[7] = t455;
    a[8] = t475;
    a[9] = t496;
    a[10] = t516;
    a[11] = t528;
    a[12] = t540;
    a[13] = t552;
    a[14] = t565;
    a[15] = t571;
    a[16] = t577;
    a[17] = t583;
    a[18] = t589;
    a[19] = t592;
    a[20] = t595;
    a[21] = t598;
    a[22] = t604;
    a[23] = t611;
    a[24] = t617;
    a[25] = t624;
    a[26] = t626;
    a[27] = t598;
    a[28] = t594;
    a[29] = t632;
    a[30] = t639;
    a[31] = t645;
    a[32] = t651;
    a[33] = t597;
    a[34] = t626;
    a[35] = t592;
    a[36] = t657;
    a[37] = t663;
    a[38] = t670;
    a[39] = t677;
    a[40] = t595;
    a[41] = t591;
    a[42] = t626;
    a[43] = t720;
    a[44] = t750;
    a[45] = t780;
    a[46] = t788;
    a[47] = t796;
    a[48] = t804;
    a[49] = t840;
    a[50] = t876;
    a[51] = t912;
    a[52] = t948;
    a[53] = t956;
    a[54] = t964;
    a[55] = t972;
    a[56] = t980;
    a[57] = t1030;
    b[0] = t1031;
    b[1] = t1032;
    b[2] = t1033;
    b[3] = t1034;
    b[4] = t1035;
    b[5] = t1036;
    b[6] = t1037;
    b[7] = t1038;
    b[8] = t1039;
    b[9] = s;
    b[10] = s;
    b[11] = s;
    b[12] = t1043;
    b[13] = t1046;
    b[14] = t1049;
    b[15] = t1052;
    b[16] = t1055;
    b[17] = t1058;
    ds[0] = x[3];
    ds[1] = x[4];
    ds[2] = x[5];
    ds[3] = t32;
    ds[4] = t48;
    ds[5] = t62;
    ds[6] = t72;
    ds[7] = t78;
    ds[8] = t84;
    ds[9] = t90;
    ds[10] = u[3];
    ds[11] = u[4];
    ds[12] = u[5];
    ds[13] = t106;
    ds[14] = 1.0;
    ds[15] = t271;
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
    dv[4] = 0.0 + a[0] * v[94];
    dv[7] = 0.0 + a[0] * v[97];
    dv[8] = 0.0 + a[0] * v[98];
    dv[9] = 0.0 + a[0] * v[99];
    dv[10] = 0.0 + a[0] * v[100];
    dv[11] = 0.0 + a[0] * v[101];
    dv[12] = 0.0 + a[0] * v[102];
    dv[13] = 0.0 + a[0] * v[103];
    dv[17] = 0.0 + a[0] * v[107];
    dv[18] = 0.0 + a[0] * v[108];
    dv[19] = 0.0 + a[0] * v[109];
    dv[20] = 0.0 + a[0] * v[110];
    dv[21] = 0.0 + a[0] * v[111];
    dv[22] = 0.0 + a[0] * v[112];
    dv[29] = ds[0] + a[0] * v[119];
    dv[30] = f[1];
    dv[35] = 0.0 + a[1] * v[125];
    dv[37] = 0.0 + a[1] * v[127];
    dv[38] = 0.0 + a[1] * v[128];
    dv[39] = 0.0 + a[1] * v[129];
    dv[40] = 0.0 + a[1] * v[130];
    dv[41] = 0.0 + a[1] * v[131];
    dv[42] = 0.0 + a[1] * v[132];
    dv[43] = 0.0 + a[1] * v[133];
    dv[47] = 0.0 + a[1] * v[137];
    dv[48] = 0.0 + a[1] * v[138];
    dv[49] = 0.0 + a[1] * v[139];
    dv[50] = 0.0 + a[1] * v[140];
    dv[51] = 0.0 + a[1] * v[141];
    dv[52] = 0.0 + a[1] * v[142];
    dv[59] = ds[1] + a[1] * v[149];
    dv[60] = f[2];
    dv[66] = 0.0 + a[2] * v[156];
    dv[67] = 0.0 + a[2] * v[157];
    dv[68] = 0.0 + a[2] * v[158];
    dv[69] = 0.0 + a[2] * v[159];
    dv[70] = 0.0 + a[2] * v[160];
    dv[71] = 0.0 + a[2] * v[161];
    dv[72] = 0.0 + a[2] * v[162];
    dv[73] = 0.0 + a[2] * v[163];
    dv[77] = 0.0 + a[2] * v[167];
    dv[78] = 0.0 + a[2] * v[168];
    dv[79] = 0.0 + a[2] * v[169];
    dv[80] = 0.0 + a[2] * v[170];
    dv[81] = 0.0 + a[2] * v[171];
    dv[82] = 0.0 + a[2] * v[172];
    dv[89] = ds[2] + a[2] * v[179];
    dv[90] = f[3];
    dv[97] = 0.0 + a[3] * v[187] + a[4] * v[217] + a[5] * v[247] + a[6] * v[277];
    dv[98] = 0.0 + a[3] * v[188] + a[4] * v[218] + a[5] * v[248] + a[6] * v[278];
    dv[99] = 0.0 + a[3] * v[189] + a[4] * v[219] + a[5] * v[249] + a[6] * v[279];
    dv[100] = 0.0 + a[3] * v[190] + a[4] * v[220] + a[5] * v[250] + a[6] * v[280];
    dv[101] = 0.0 + a[3] * v[191] + a[4] * v[221] + a[5] * v[251] + a[6] * v[281];
    dv[102] = 0.0 + a[3] * v[192] + a[4] * v[222] + a[5] * v[252] + a[6] * v[282];
    dv[103] = 0.0 + a[3] * v[193] + a[4] * v[223] + a[5] * v[253] + a[6] * v[283];
    dv[107] = 0.0 + b[0] * lm;
    dv[108] = 0.0 + b[1] * lm;
    dv[109] = 0.0 + b[2] * lm;
    dv[110] = 0.0 + a[3] * v[200] + a[4] * v[230] + a[5] * v[260] + a[6] * v[290];
    dv[111] = 0.0 + a[3] * v[201] + a[4] * v[231] + a[5] * v[261] + a[6] * v[291];
    dv[112] = 0.0 + a[3] * v[202] + a[4] * v[232] + a[5] * v[262] + a[6] * v[292];
    dv[119] = ds[3] + a[3] * v[209] + a[4] * v[239] + a[5] * v[269] + a[6] * v[299];
    dv[120] = f[4];
    dv[127] = 0.0 + a[7] * v[187] + a[8] * v[217] + a[9] * v[247] + a[10] * v[277];
    dv[128] = 0.0 + a[7] * v[188] + a[8] * v[218] + a[9] * v[248] + a[10] * v[278];
    dv[129] = 0.0 + a[7] * v[189] + a[8] * v[219] + a[9] * v[249] + a[10] * v[279];
    dv[130] = 0.0 + a[7] * v[190] + a[8] * v[220] + a[9] * v[250] + a[10] * v[280];
    dv[131] = 0.0 + a[7] * v[191] + a[8] * v[221] + a[9] * v[251] + a[10] * v[281];
    dv[132] = 0.0 + a[7] * v[192] + a[8] * v[222] + a[9] * v[252] + a[10] * v[282];
    dv[133] = 0.0 + a[7] * v[193] + a[8] * v[223] + a[9] * v[253] + a[10] * v[283];
    dv[137] = 0.0 + b[3] * lm;
    dv[138] = 0.0 + b[4] * lm;
    dv[139] = 0.0 + b[5] * lm;
    dv[140] = 0.0 + a[7] * v[200] + a[8] * v[230] + a[9] * v[260] + a[10] * v[290];
    dv[141] = 0.0 + a[7] * v[201] + a[8] * v[231] + a[9] * v[261] + a[10] * v[291];
    dv[142] = 0.0 + a[7] * v[202] + a[8] * v[232] + a[9] * v[262] + a[10] * v[292];
    dv[149] = ds[4] + a[7] * v[209] + a[8] * v[239] + a[9] * v[269] + a[10] * v[299];
    dv[150] = f[5];
    dv[157] = 0.0 + a[11] * v[187] + a[12] * v[217] + a[13] * v[247] + a[14] * v[277];
    dv[158] = 0.0 + a[11] * v[188] + a[12] * v[218] + a[13] * v[248] + a[14] * v[278];
    dv[159] = 0.0 + a[11] * v[189] + a[12] * v[219] + a[13] * v[249] + a[14] * v[279];
    dv[160] = 0.0 + a[11] * v[190] + a[12] * v[220] + a[13] * v[250] + a[14] * v[280];
    dv[161] = 0.0 + a[11] * v[191] + a[12] * v[221] + a[13] * v[251] + a[14] * v[281];
    dv[162] = 0.0 + a[11] * v[192] + a[12] * v[222] + a[13] * v[252] + a[14] * v[282];
    dv[163] = 0.0 + a[11] * v[193] + a[12] * v[223] + a[13] * v[253] + a[14] * v[283];
    dv[167] = 0.0 + b[6] * lm;
    dv[168] = 0.0 + b[7] * lm;
    dv[169] = 0.0 + b[8] * lm;
    dv[170] = 0.0 + a[11] * v[200] + a[12] * v[230] + a[13] * v[260] + a[14] * v[290];
    dv[171] = 0.0 + a[11] * v[201] + a[12] * v[231] + a[13] * v[261] + a[14] * v[291];
    dv[172] = 0.0 + a[11] * v[202] + a[12] * v[232] + a[13] * v[262] + a[14] * v[292];
    dv[179] = ds[5] + a[11] * v[209] + a[12] * v[239] + a[13] * v[269] + a[14] * v[299];
    dv[180] = f[6];
    dv[187] = 0.0 + a[15] * v[187] + a[16] * v[217] + a[17] * v[247] + a[18] * v[277];
    dv[188] = 0.0 + a[15] * v[188] + a[16] * v[218] + a[17] * v[248] + a[18] * v[278];
    dv[189] = 0.0 + a[15] * v[189] + a[16] * v[219] + a[17] * v[249] + a[18] * v[279];
    dv[190] = 0.0 + a[15] * v[190] + a[16] * v[220] + a[17] * v[250] + a[18] * v[280];
    dv[191] =
        0.0 + a[15] * v[191] + a[16] * v[221] + a[17] * v[251] + a[18] * v[281] + a[19] * v[311];
    dv[192] =
        0.0 + a[15] * v[192] + a[16] * v[222] + a[17] * v[252] + a[18] * v[282] + a[20] * v[342];
    dv[193] =
        0.0 + a[15] * v[193] + a[16] * v[223] + a[17] * v[253] + a[18] * v[283] + a[21] * v[373];
    dv[200] =
        0.0 + a[15] * v[200] + a[16] * v[230] + a[17] * v[260] + a[18] * v[290] + a[19] * v[320];
    dv[201] =
        0.0 + a[15] * v[201] + a[16] * v[231] + a[17] * v[261] + a[18] * v[291] + a[20] * v[351];
    dv[202] =
        0.0 + a[15] * v[202] + a[16] * v[232] + a[17] * v[262] + a[18] * v[292] + a[21] * v[382];
    dv[209] = ds[6]
        + a[15] * v[209]
        + a[16] * v[239]
        + a[17] * v[269]
        + a[18] * v[299]
        + a[19] * v[329]
        + a[20] * v[359]
        + a[21] * v[389];
    dv[210] = f[7];
    dv[217] = 0.0 + a[22] * v[187] + a[23] * v[217] + a[24] * v[247] + a[25] * v[277];
    dv[218] = 0.0 + a[22] * v[188] + a[23] * v[218] + a[24] * v[248] + a[25] * v[278];
    dv[219] = 0.0 + a[22] * v[189] + a[23] * v[219] + a[24] * v[249] + a[25] * v[279];
    dv[220] = 0.0 + a[22] * v[190] + a[23] * v[220] + a[24] * v[250] + a[25] * v[280];
    dv[221] =
        0.0 + a[22] * v[191] + a[23] * v[221] + a[24] * v[251] + a[25] * v[281] + a[26] * v[311];
    dv[222] =
        0.0 + a[22] * v[192] + a[23] * v[222] + a[24] * v[252] + a[25] * v[282] + a[27] * v[342];
    dv[223] =
        0.0 + a[22] * v[193] + a[23] * v[223] + a[24] * v[253] + a[25] * v[283] + a[28] * v[373];
    dv[230] =
        0.0 + a[22] * v[200] + a[23] * v[230] + a[24] * v[260] + a[25] * v[290] + a[26] * v[320];
    dv[231] =
        0.0 + a[22] * v[201] + a[23] * v[231] + a[24] * v[261] + a[25] * v[291] + a[27] * v[351];
    dv[232] =
        0.0 + a[22] * v[202] + a[23] * v[232] + a[24] * v[262] + a[25] * v[292] + a[28] * v[382];
    dv[239] = ds[7]
        + a[22] * v[209]
        + a[23] * v[239]
        + a[24] * v[269]
        + a[25] * v[299]
        + a[26] * v[329]
        + a[27] * v[359]
        + a[28] * v[389];
    dv[240] = f[8];
    dv[247] = 0.0 + a[29] * v[187] + a[30] * v[217] + a[31] * v[247] + a[32] * v[277];
    dv[248] = 0.0 + a[29] * v[188] + a[30] * v[218] + a[31] * v[248] + a[32] * v[278];
    dv[249] = 0.0 + a[29] * v[189] + a[30] * v[219] + a[31] * v[249] + a[32] * v[279];
    dv[250] = 0.0 + a[29] * v[190] + a[30] * v[220] + a[31] * v[250] + a[32] * v[280];
    dv[251] =
        0.0 + a[29] * v[191] + a[30] * v[221] + a[31] * v[251] + a[32] * v[281] + a[33] * v[311];
    dv[252] =
        0.0 + a[29] * v[192] + a[30] * v[222] + a[31] * v[252] + a[32] * v[282] + a[34] * v[342];
    dv[253] =
        0.0 + a[29] * v[193] + a[30] * v[223] + a[31] * v[253] + a[32] * v[283] + a[35] * v[373];
    dv[260] =
        0.0 + a[29] * v[200] + a[30] * v[230] + a[31] * v[260] + a[32] * v[290] + a[33] * v[320];
    dv[261] =
        0.0 + a[29] * v[201] + a[30] * v[231] + a[31] * v[261] + a[32] * v[291] + a[34] * v[351];
    dv[262] =
        0.0 + a[29] * v[202] + a[30] * v[232] + a[31] * v[262] + a[32] * v[292] + a[35] * v[382];
    dv[269] = ds[8]
        + a[29] * v[209]
        + a[30] * v[239]
        + a[31] * v[269]
        + a[32] * v[299]
        + a[33] * v[329]
        + a[34] * v[359]
        + a[35] * v[389];
    dv[270] = f[9];
    dv[277] = 0.0 + a[36] * v[187] + a[37] * v[217] + a[38] * v[247] + a[39] * v[277];
    dv[278] = 0.0 + a[36] * v[188] + a[37] * v[218] + a[38] * v[248] + a[39] * v[278];
    dv[279] = 0.0 + a[36] * v[189] + a[37] * v[219] + a[38] * v[249] + a[39] * v[279];
    dv[280] = 0.0 + a[36] * v[190] + a[37] * v[220] + a[38] * v[250] + a[39] * v[280];
    dv[281] =
        0.0 + a[36] * v[191] + a[37] * v[221] + a[38] * v[251] + a[39] * v[281] + a[40] * v[311];
    dv[282] =
        0.0 + a[36] * v[192] + a[37] * v[222] + a[38] * v[252] + a[39] * v[282] + a[41] * v[342];
    dv[283] =
        0.0 + a[36] * v[193] + a[37] * v[223] + a[38] * v[253] + a[39] * v[283] + a[42] * v[373];
    dv[290] =
        0.0 + a[36] * v[200] + a[37] * v[230] + a[38] * v[260] + a[39] * v[290] + a[40] * v[320];
    dv[291] =
        0.0 + a[36] * v[201] + a[37] * v[231] + a[38] * v[261] + a[39] * v[291] + a[41] * v[351];
    dv[292] =
        0.0 + a[36] * v[202] + a[37] * v[232] + a[38] * v[262] + a[39] * v[292] + a[42] * v[382];
    dv[299] = ds[9]
        + a[36] * v[209]
        + a[37] * v[239]
        + a[38] * v[269]
        + a[39] * v[299]
        + a[40] * v[329]
        + a[41] * v[359]
        + a[42] * v[389];
    dv[300] = f[10];
    dv[320] = 0.0 + b[9] * lm;
    dv[329] = ds[10];
    dv[330] = f[11];
    dv[351] = 0.0 + b[10] * lm;
    dv[359] = ds[11];
    dv[360] = f[12];
    dv[382] = 0.0 + b[11] * lm;
    dv[389] = ds[12];
    dv[390] = f[13];
    dv[407] = 0.0 + b[12] * lm;
    dv[408] = 0.0 + b[13] * lm;
    dv[409] = 0.0 + b[14] * lm;
    dv[410] = 0.0 + b[15] * lm;
    dv[411] = 0.0 + b[16] * lm;
    dv[412] = 0.0 + b[17] * lm;
    dv[419] = ds[13];
    dv[420] = f[14];
    dv[449] = ds[14];
    dv[450] = f[15];
    dv[451] = 0.0 + a[43] * v[1];
    dv[452] = 0.0 + a[44] * v[32];
    dv[453] = 0.0 + a[45] * v[63];
    dv[454] = 0.0 + a[43] * v[4] + a[46] * v[94];
    dv[455] = 0.0 + a[44] * v[35] + a[47] * v[125];
    dv[456] = 0.0 + a[45] * v[66] + a[48] * v[156];
    dv[457] = 0.0
        + a[43] * v[7]
        + a[44] * v[37]
        + a[45] * v[67]
        + a[46] * v[97]
        + a[47] * v[127]
        + a[48] * v[157]
        + a[49] * v[187]
        + a[50] * v[217]
        + a[51] * v[247]
        + a[52] * v[277];
    dv[458] = 0.0
        + a[43] * v[8]
        + a[44] * v[38]
        + a[45] * v[68]
        + a[46] * v[98]
        + a[47] * v[128]
        + a[48] * v[158]
        + a[49] * v[188]
        + a[50] * v[218]
        + a[51] * v[248]
        + a[52] * v[278];
    dv[459] = 0.0
        + a[43] * v[9]
        + a[44] * v[39]
        + a[45] * v[69]
        + a[46] * v[99]
        + a[47] * v[129]
        + a[48] * v[159]
        + a[49] * v[189]
        + a[50] * v[219]
        + a[51] * v[249]
        + a[52] * v[279];
    dv[460] = 0.0
        + a[43] * v[10]
        + a[44] * v[40]
        + a[45] * v[70]
        + a[46] * v[100]
        + a[47] * v[130]
        + a[48] * v[160]
        + a[49] * v[190]
        + a[50] * v[220]
        + a[51] * v[250]
        + a[52] * v[280];
    dv[461] = 0.0
        + a[43] * v[11]
        + a[44] * v[41]
        + a[45] * v[71]
        + a[46] * v[101]
        + a[47] * v[131]
        + a[48] * v[161]
        + a[49] * v[191]
        + a[50] * v[221]
        + a[51] * v[251]
        + a[52] * v[281]
        + a[53] * v[311];
    dv[462] = 0.0
        + a[43] * v[12]
        + a[44] * v[42]
        + a[45] * v[72]
        + a[46] * v[102]
        + a[47] * v[132]
        + a[48] * v[162]
        + a[49] * v[192]
        + a[50] * v[222]
        + a[51] * v[252]
        + a[52] * v[282]
        + a[54] * v[342];
    dv[463] = 0.0
        + a[43] * v[13]
        + a[44] * v[43]
        + a[45] * v[73]
        + a[46] * v[103]
        + a[47] * v[133]
        + a[48] * v[163]
        + a[49] * v[193]
        + a[50] * v[223]
        + a[51] * v[253]
        + a[52] * v[283]
        + a[55] * v[373];
    dv[464] = 0.0 + a[56] * v[404];
    dv[465] = 0.0 + a[57] * v[435];
    dv[467] = 0.0
        + a[43] * v[17]
        + a[44] * v[47]
        + a[45] * v[77]
        + a[46] * v[107]
        + a[47] * v[137]
        + a[48] * v[167]
        + a[56] * v[407];
    dv[468] = 0.0
        + a[43] * v[18]
        + a[44] * v[48]
        + a[45] * v[78]
        + a[46] * v[108]
        + a[47] * v[138]
        + a[48] * v[168]
        + a[56] * v[408];
    dv[469] = 0.0
        + a[43] * v[19]
        + a[44] * v[49]
        + a[45] * v[79]
        + a[46] * v[109]
        + a[47] * v[139]
        + a[48] * v[169]
        + a[56] * v[409];
    dv[470] = 0.0
        + a[43] * v[20]
        + a[44] * v[50]
        + a[45] * v[80]
        + a[46] * v[110]
        + a[47] * v[140]
        + a[48] * v[170]
        + a[49] * v[200]
        + a[50] * v[230]
        + a[51] * v[260]
        + a[52] * v[290]
        + a[53] * v[320]
        + a[56] * v[410];
    dv[471] = 0.0
        + a[43] * v[21]
        + a[44] * v[51]
        + a[45] * v[81]
        + a[46] * v[111]
        + a[47] * v[141]
        + a[48] * v[171]
        + a[49] * v[201]
        + a[50] * v[231]
        + a[51] * v[261]
        + a[52] * v[291]
        + a[54] * v[351]
        + a[56] * v[411];
    dv[472] = 0.0
        + a[43] * v[22]
        + a[44] * v[52]
        + a[45] * v[82]
        + a[46] * v[112]
        + a[47] * v[142]
        + a[48] * v[172]
        + a[49] * v[202]
        + a[50] * v[232]
        + a[51] * v[262]
        + a[52] * v[292]
        + a[55] * v[382]
        + a[56] * v[412];
    dv[479] = ds[15]
        + a[43] * v[29]
        + a[44] * v[59]
        + a[45] * v[89]
        + a[46] * v[119]
        + a[47] * v[149]
        + a[48] * v[179]
        + a[49] * v[209]
        + a[50] * v[239]
        + a[51] * v[269]
        + a[52] * v[299]
        + a[53] * v[329]
        + a[54] * v[359]
        + a[55] * v[389]
        + a[56] * v[419]
        + a[57] * v[449];
    if foh {
        dv[23] = 0.0 + a[0] * v[113];
        dv[24] = 0.0 + a[0] * v[114];
        dv[25] = 0.0 + a[0] * v[115];
        dv[26] = 0.0 + a[0] * v[116];
        dv[27] = 0.0 + a[0] * v[117];
        dv[28] = 0.0 + a[0] * v[118];
        dv[53] = 0.0 + a[1] * v[143];
        dv[54] = 0.0 + a[1] * v[144];
        dv[55] = 0.0 + a[1] * v[145];
        dv[56] = 0.0 + a[1] * v[146];
        dv[57] = 0.0 + a[1] * v[147];
        dv[58] = 0.0 + a[1] * v[148];
        dv[83] = 0.0 + a[2] * v[173];
        dv[84] = 0.0 + a[2] * v[174];
        dv[85] = 0.0 + a[2] * v[175];
        dv[86] = 0.0 + a[2] * v[176];
        dv[87] = 0.0 + a[2] * v[177];
        dv[88] = 0.0 + a[2] * v[178];
        dv[113] = 0.0 + b[0] * lp;
        dv[114] = 0.0 + b[1] * lp;
        dv[115] = 0.0 + b[2] * lp;
        dv[116] = 0.0 + a[3] * v[206] + a[4] * v[236] + a[5] * v[266] + a[6] * v[296];
        dv[117] = 0.0 + a[3] * v[207] + a[4] * v[237] + a[5] * v[267] + a[6] * v[297];
        dv[118] = 0.0 + a[3] * v[208] + a[4] * v[238] + a[5] * v[268] + a[6] * v[298];
        dv[143] = 0.0 + b[3] * lp;
        dv[144] = 0.0 + b[4] * lp;
        dv[145] = 0.0 + b[5] * lp;
        dv[146] = 0.0 + a[7] * v[206] + a[8] * v[236] + a[9] * v[266] + a[10] * v[296];
        dv[147] = 0.0 + a[7] * v[207] + a[8] * v[237] + a[9] * v[267] + a[10] * v[297];
        dv[148] = 0.0 + a[7] * v[208] + a[8] * v[238] + a[9] * v[268] + a[10] * v[298];
        dv[173] = 0.0 + b[6] * lp;
        dv[174] = 0.0 + b[7] * lp;
        dv[175] = 0.0 + b[8] * lp;
        dv[176] = 0.0 + a[11] * v[206] + a[12] * v[236] + a[13] * v[266] + a[14] * v[296];
        dv[177] = 0.0 + a[11] * v[207] + a[12] * v[237] + a[13] * v[267] + a[14] * v[297];
        dv[178] = 0.0 + a[11] * v[208] + a[12] * v[238] + a[13] * v[268] + a[14] * v[298];
        dv[206] = 0.0
            + a[15] * v[206]
            + a[16] * v[236]
            + a[17] * v[266]
            + a[18] * v[296]
            + a[19] * v[326];
        dv[207] = 0.0
            + a[15] * v[207]
            + a[16] * v[237]
            + a[17] * v[267]
            + a[18] * v[297]
            + a[20] * v[357];
        dv[208] = 0.0
            + a[15] * v[208]
            + a[16] * v[238]
            + a[17] * v[268]
            + a[18] * v[298]
            + a[21] * v[388];
        dv[236] = 0.0
            + a[22] * v[206]
            + a[23] * v[236]
            + a[24] * v[266]
            + a[25] * v[296]
            + a[26] * v[326];
        dv[237] = 0.0
            + a[22] * v[207]
            + a[23] * v[237]
            + a[24] * v[267]
            + a[25] * v[297]
            + a[27] * v[357];
        dv[238] = 0.0
            + a[22] * v[208]
            + a[23] * v[238]
            + a[24] * v[268]
            + a[25] * v[298]
            + a[28] * v[388];
        dv[266] = 0.0
            + a[29] * v[206]
            + a[30] * v[236]
            + a[31] * v[266]
            + a[32] * v[296]
            + a[33] * v[326];
        dv[267] = 0.0
            + a[29] * v[207]
            + a[30] * v[237]
            + a[31] * v[267]
            + a[32] * v[297]
            + a[34] * v[357];
        dv[268] = 0.0
            + a[29] * v[208]
            + a[30] * v[238]
            + a[31] * v[268]
            + a[32] * v[298]
            + a[35] * v[388];
        dv[296] = 0.0
            + a[36] * v[206]
            + a[37] * v[236]
            + a[38] * v[266]
            + a[39] * v[296]
            + a[40] * v[326];
        dv[297] = 0.0
            + a[36] * v[207]
            + a[37] * v[237]
            + a[38] * v[267]
            + a[39] * v[297]
            + a[41] * v[357];
        dv[298] = 0.0
            + a[36] * v[208]
            + a[37] * v[238]
            + a[38] * v[268]
            + a[39] * v[298]
            + a[42] * v[388];
        dv[326] = 0.0 + b[9] * lp;
        dv[357] = 0.0 + b[10] * lp;
        dv[388] = 0.0 + b[11] * lp;
        dv[413] = 0.0 + b[12] * lp;
        dv[414] = 0.0 + b[13] * lp;
        dv[415] = 0.0 + b[14] * lp;
        dv[416] = 0.0 + b[15] * lp;
        dv[417] = 0.0 + b[16] * lp;
        dv[418] = 0.0 + b[17] * lp;
        dv[473] = 0.0
            + a[43] * v[23]
            + a[44] * v[53]
            + a[45] * v[83]
            + a[46] * v[113]
            + a[47] * v[143]
            + a[48] * v[173]
            + a[56] * v[413];
        dv[474] = 0.0
            + a[43] * v[24]
            + a[44] * v[54]
            + a[45] * v[84]
            + a[46] * v[114]
            + a[47] * v[144]
            + a[48] * v[174]
            + a[56] * v[414];
        dv[475] = 0.0
            + a[43] * v[25]
            + a[44] * v[55]
            + a[45] * v[85]
            + a[46] * v[115]
            + a[47] * v[145]
            + a[48] * v[175]
            + a[56] * v[415];
        dv[476] = 0.0
            + a[43] * v[26]
            + a[44] * v[56]
            + a[45] * v[86]
            + a[46] * v[116]
            + a[47] * v[146]
            + a[48] * v[176]
            + a[49] * v[206]
            + a[50] * v[236]
            + a[51] * v[266]
            + a[52] * v[296]
            + a[53] * v[326]
            + a[56] * v[416];
        dv[477] = 0.0
            + a[43] * v[27]
            + a[44] * v[57]
            + a[45] * v[87]
            + a[46] * v[117]
            + a[47] * v[147]
            + a[48] * v[177]
            + a[49] * v[207]
            + a[50] * v[237]
            + a[51] * v[267]
            + a[52] * v[297]
            + a[54] * v[357]
            + a[56] * v[417];
        dv[478] = 0.0
            + a[43] * v[28]
            + a[44] * v[58]
            + a[45] * v[88]
            + a[46] * v[118]
            + a[47] * v[148]
            + a[48] * v[178]
            + a[49] * v[208]
            + a[50] * v[238]
            + a[51] * v[268]
            + a[52] * v[298]
            + a[55] * v[388]
            + a[56] * v[418];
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
