//! Model of `quadrotor_racing`: 14 states, 6 controls, 22 nodes.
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
pub const NX: usize = 14;
/// Control dimension.
pub const NU: usize = 6;
/// Number of nodes.
pub const NODES: usize = 22;
/// Components of `r` in the state vector.
pub const STATE_R: core::ops::Range<usize> = 0..3;
/// Components of `v` in the state vector.
pub const STATE_V: core::ops::Range<usize> = 3..6;
/// Components of `q` in the state vector.
pub const STATE_Q: core::ops::Range<usize> = 6..10;
/// Components of `w` in the state vector.
pub const STATE_W: core::ops::Range<usize> = 10..13;
/// Components of `ctcs_path` in the state vector.
pub const STATE_CTCS_PATH: core::ops::Range<usize> = 13..14;
/// Components of `f` in the control vector.
pub const CONTROL_F: core::ops::Range<usize> = 0..3;
/// Components of `tau` in the control vector.
pub const CONTROL_TAU: core::ops::Range<usize> = 3..6;
/// Runtime parameters: change them without regenerating.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Params {
    /// Runtime parameter `gates`.
    pub gates: [[Real; 3]; 10],
}
impl Params {
    /// The values written in the problem description.
    pub const DEFAULT: Params = Params {
        gates: [
            [61.936, 0.0, 22.5],
            [95.464, -23.75, 28.024],
            [95.464, -29.274, 22.5],
            [95.464, -23.75, 22.5],
            [132.65, -23.75, 22.5],
            [154.9, -73.152, 22.5],
            [95.464, -75.08, 22.5],
            [95.464, -68.556, 22.5],
            [61.936, -81.358, 22.5],
            [24.75, -42.672, 22.5],
        ],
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
    trust_region_weight: 2.0,
    virtual_control_weight: 10.0,
    virtual_buffer_weight: 1.0,
    cost_weight: 0.1,
    tol_trust_region: 0.001,
    tol_virtual_control: 1e-8,
    tol_virtual_buffer: 0.0001,
    ctcs_tolerance: 0.0001,
    trust_region_factor: 1.4,
    max_weight_scaling: 100.0,
    equilibration: false,
    refinement: false,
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
    upper: 24.0,
    guess: 24.0,
};
/// Bounds of the time-dilation factor `s`.
pub const DILATION_BOUNDS: (Real, Real) = (7.2, 72.0);
/// Lower state bounds (`None`: inactive).
pub const STATE_LOWER: [Option<Real>; NX] = [
    Some(-200.0),
    Some(-100.0),
    Some(15.0),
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
    None,
];
/// Upper state bounds (`None`: inactive).
pub const STATE_UPPER: [Option<Real>; NX] = [
    Some(200.0),
    Some(100.0),
    Some(200.0),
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
    Some(10.0),
    Some(0.0),
    Some(20.0),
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
];
/// Fixed final state components (`None`: free).
pub const FINAL_STATE: [Option<Real>; NX] = [
    Some(10.0),
    Some(0.0),
    Some(20.0),
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
];
/// State guess at every node.
pub const STATE_GUESS: [[Real; NX]; NODES] = [
    [
        10.0, 0.0, 20.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
    ],
    [
        35.968, 0.0, 21.25, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
    ],
    [
        61.936, 0.0, 22.5, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
    ],
    [
        78.7, -11.875, 25.262, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
    ],
    [
        95.464, -23.75, 28.024, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
    ],
    [
        95.464, -26.512, 25.262, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
    ],
    [
        95.464, -29.274, 22.5, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
    ],
    [
        95.464, -26.512, 22.5, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
    ],
    [
        95.464, -23.75, 22.5, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
    ],
    [
        114.057, -23.75, 22.5, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
    ],
    [
        132.65, -23.75, 22.5, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
    ],
    [
        143.775, -48.451, 22.5, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
    ],
    [
        154.9, -73.152, 22.5, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
    ],
    [
        125.182, -74.116, 22.5, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
    ],
    [
        95.464, -75.08, 22.5, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
    ],
    [
        95.464, -71.818, 22.5, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
    ],
    [
        95.464, -68.556, 22.5, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
    ],
    [
        78.7, -74.957, 22.5, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
    ],
    [
        61.936, -81.358, 22.5, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
    ],
    [
        43.343, -62.015, 22.5, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
    ],
    [
        24.75, -42.672, 22.5, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
    ],
    [
        10.0, 0.0, 20.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
    ],
];
/// Control guess at every node.
pub const CONTROL_GUESS: [[Real; NU]; NODES] = [
    [0.0, 0.0, 10.0, 0.0, 0.0, 0.0],
    [0.0, 0.0, 10.0, 0.0, 0.0, 0.0],
    [0.0, 0.0, 10.0, 0.0, 0.0, 0.0],
    [0.0, 0.0, 10.0, 0.0, 0.0, 0.0],
    [0.0, 0.0, 10.0, 0.0, 0.0, 0.0],
    [0.0, 0.0, 10.0, 0.0, 0.0, 0.0],
    [0.0, 0.0, 10.0, 0.0, 0.0, 0.0],
    [0.0, 0.0, 10.0, 0.0, 0.0, 0.0],
    [0.0, 0.0, 10.0, 0.0, 0.0, 0.0],
    [0.0, 0.0, 10.0, 0.0, 0.0, 0.0],
    [0.0, 0.0, 10.0, 0.0, 0.0, 0.0],
    [0.0, 0.0, 10.0, 0.0, 0.0, 0.0],
    [0.0, 0.0, 10.0, 0.0, 0.0, 0.0],
    [0.0, 0.0, 10.0, 0.0, 0.0, 0.0],
    [0.0, 0.0, 10.0, 0.0, 0.0, 0.0],
    [0.0, 0.0, 10.0, 0.0, 0.0, 0.0],
    [0.0, 0.0, 10.0, 0.0, 0.0, 0.0],
    [0.0, 0.0, 10.0, 0.0, 0.0, 0.0],
    [0.0, 0.0, 10.0, 0.0, 0.0, 0.0],
    [0.0, 0.0, 10.0, 0.0, 0.0, 0.0],
    [0.0, 0.0, 10.0, 0.0, 0.0, 0.0],
    [0.0, 0.0, 10.0, 0.0, 0.0, 0.0],
];
/// Objective: (state component, weight) at the last node.
pub const OBJECTIVE_FINAL_STATE: [(usize, Real); 0] = [];
/// Objective: weight of the final time.
pub const OBJECTIVE_TIME: Real = 1.0;
/// CTCS integral states (each with `y(0) = 0`).
pub const CTCS_STATES: [usize; 1] = [13];
/// Nonzeros of `df/dx`.
pub const A_NNZ: usize = 56;
/// Nonzeros of `df/du`.
pub const B_NNZ: usize = 12;
/// Row of each entry of `df/dx`.
pub const A_ROWS: [usize; 56] = [
    0, 1, 2, 3, 3, 3, 3, 4, 4, 4, 4, 5, 5, 5, 5, 6, 6, 6, 6, 6, 6, 6, 7, 7, 7, 7, 7, 7, 7, 8, 8, 8,
    8, 8, 8, 8, 9, 9, 9, 9, 9, 9, 9, 13, 13, 13, 13, 13, 13, 13, 13, 13, 13, 13, 13, 13,
];
/// Column of each entry of `df/dx`.
pub const A_COLS: [usize; 56] = [
    3, 4, 5, 6, 7, 8, 9, 6, 7, 8, 9, 6, 7, 8, 9, 6, 7, 8, 9, 10, 11, 12, 6, 7, 8, 9, 10, 11, 12, 6,
    7, 8, 9, 10, 11, 12, 6, 7, 8, 9, 10, 11, 12, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12,
];
/// Row of each entry of `df/du`.
pub const B_ROWS: [usize; 12] = [3, 3, 3, 4, 4, 4, 5, 5, 5, 10, 11, 12];
/// Column of each entry of `df/du`.
pub const B_COLS: [usize; 12] = [0, 1, 2, 0, 1, 2, 0, 1, 2, 3, 4, 5];
/// The dilated dynamics `f = s * f(x, u, p)` (derivative with respect to normalized time).
pub fn dynamics(x: &[Real; NX], u: &[Real; NU], s: Real, p: &Params, f: &mut [Real; NX]) {
    let _ = p;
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
    let t95: Real = (-10.0) - x[12];
    let t96: Real = Float::max(0.0, t95);
    let t97: Real = t96 * t96;
    let t98: Real = x[12] - 10.0;
    let t99: Real = Float::max(0.0, t98);
    let t100: Real = t99 * t99;
    let t101: Real = (-10.0) - x[11];
    let t102: Real = Float::max(0.0, t101);
    let t103: Real = t102 * t102;
    let t104: Real = x[11] - 10.0;
    let t105: Real = Float::max(0.0, t104);
    let t106: Real = t105 * t105;
    let t107: Real = (-10.0) - x[10];
    let t108: Real = Float::max(0.0, t107);
    let t109: Real = t108 * t108;
    let t110: Real = x[10] - 10.0;
    let t111: Real = Float::max(0.0, t110);
    let t112: Real = t111 * t111;
    let t113: Real = (-1.0) - x[9];
    let t114: Real = Float::max(0.0, t113);
    let t115: Real = t114 * t114;
    let t116: Real = x[9] - 1.0;
    let t117: Real = Float::max(0.0, t116);
    let t118: Real = t117 * t117;
    let t119: Real = (-1.0) - x[8];
    let t120: Real = Float::max(0.0, t119);
    let t121: Real = t120 * t120;
    let t122: Real = x[8] - 1.0;
    let t123: Real = Float::max(0.0, t122);
    let t124: Real = t123 * t123;
    let t125: Real = (-1.0) - x[7];
    let t126: Real = Float::max(0.0, t125);
    let t127: Real = t126 * t126;
    let t128: Real = x[7] - 1.0;
    let t129: Real = Float::max(0.0, t128);
    let t130: Real = t129 * t129;
    let t131: Real = (-1.0) - x[6];
    let t132: Real = Float::max(0.0, t131);
    let t133: Real = t132 * t132;
    let t134: Real = x[6] - 1.0;
    let t135: Real = Float::max(0.0, t134);
    let t136: Real = t135 * t135;
    let t137: Real = (-100.0) - x[5];
    let t138: Real = Float::max(0.0, t137);
    let t139: Real = t138 * t138;
    let t140: Real = x[5] - 100.0;
    let t141: Real = Float::max(0.0, t140);
    let t142: Real = t141 * t141;
    let t143: Real = (-100.0) - x[4];
    let t144: Real = Float::max(0.0, t143);
    let t145: Real = t144 * t144;
    let t146: Real = x[4] - 100.0;
    let t147: Real = Float::max(0.0, t146);
    let t148: Real = t147 * t147;
    let t149: Real = (-100.0) - x[3];
    let t150: Real = Float::max(0.0, t149);
    let t151: Real = t150 * t150;
    let t152: Real = x[3] - 100.0;
    let t153: Real = Float::max(0.0, t152);
    let t154: Real = t153 * t153;
    let t155: Real = 15.0 - x[2];
    let t156: Real = Float::max(0.0, t155);
    let t157: Real = t156 * t156;
    let t158: Real = x[2] - 200.0;
    let t159: Real = Float::max(0.0, t158);
    let t160: Real = t159 * t159;
    let t161: Real = (-100.0) - x[1];
    let t162: Real = Float::max(0.0, t161);
    let t163: Real = t162 * t162;
    let t164: Real = x[1] - 100.0;
    let t165: Real = Float::max(0.0, t164);
    let t166: Real = t165 * t165;
    let t167: Real = x[0] - 200.0;
    let t168: Real = Float::max(0.0, t167);
    let t169: Real = t168 * t168;
    let t170: Real = (-200.0) - x[0];
    let t171: Real = Float::max(0.0, t170);
    let t172: Real = t171 * t171;
    let t173: Real = t169 + t172;
    let t174: Real = t166 + t173;
    let t175: Real = t163 + t174;
    let t176: Real = t160 + t175;
    let t177: Real = t157 + t176;
    let t178: Real = t154 + t177;
    let t179: Real = t151 + t178;
    let t180: Real = t148 + t179;
    let t181: Real = t145 + t180;
    let t182: Real = t142 + t181;
    let t183: Real = t139 + t182;
    let t184: Real = t136 + t183;
    let t185: Real = t133 + t184;
    let t186: Real = t130 + t185;
    let t187: Real = t127 + t186;
    let t188: Real = t124 + t187;
    let t189: Real = t121 + t188;
    let t190: Real = t118 + t189;
    let t191: Real = t115 + t190;
    let t192: Real = t112 + t191;
    let t193: Real = t109 + t192;
    let t194: Real = t106 + t193;
    let t195: Real = t103 + t194;
    let t196: Real = t100 + t195;
    let t197: Real = t97 + t196;
    let t198: Real = t197 * s;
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
    f[13] = t198;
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
    let t95: Real = (-10.0) - x[12];
    let t96: Real = Float::max(0.0, t95);
    let t97: Real = t96 * t96;
    let t98: Real = x[12] - 10.0;
    let t99: Real = Float::max(0.0, t98);
    let t100: Real = t99 * t99;
    let t101: Real = (-10.0) - x[11];
    let t102: Real = Float::max(0.0, t101);
    let t103: Real = t102 * t102;
    let t104: Real = x[11] - 10.0;
    let t105: Real = Float::max(0.0, t104);
    let t106: Real = t105 * t105;
    let t107: Real = (-10.0) - x[10];
    let t108: Real = Float::max(0.0, t107);
    let t109: Real = t108 * t108;
    let t110: Real = x[10] - 10.0;
    let t111: Real = Float::max(0.0, t110);
    let t112: Real = t111 * t111;
    let t113: Real = (-1.0) - x[9];
    let t114: Real = Float::max(0.0, t113);
    let t115: Real = t114 * t114;
    let t116: Real = x[9] - 1.0;
    let t117: Real = Float::max(0.0, t116);
    let t118: Real = t117 * t117;
    let t119: Real = (-1.0) - x[8];
    let t120: Real = Float::max(0.0, t119);
    let t121: Real = t120 * t120;
    let t122: Real = x[8] - 1.0;
    let t123: Real = Float::max(0.0, t122);
    let t124: Real = t123 * t123;
    let t125: Real = (-1.0) - x[7];
    let t126: Real = Float::max(0.0, t125);
    let t127: Real = t126 * t126;
    let t128: Real = x[7] - 1.0;
    let t129: Real = Float::max(0.0, t128);
    let t130: Real = t129 * t129;
    let t131: Real = (-1.0) - x[6];
    let t132: Real = Float::max(0.0, t131);
    let t133: Real = t132 * t132;
    let t134: Real = x[6] - 1.0;
    let t135: Real = Float::max(0.0, t134);
    let t136: Real = t135 * t135;
    let t137: Real = (-100.0) - x[5];
    let t138: Real = Float::max(0.0, t137);
    let t139: Real = t138 * t138;
    let t140: Real = x[5] - 100.0;
    let t141: Real = Float::max(0.0, t140);
    let t142: Real = t141 * t141;
    let t143: Real = (-100.0) - x[4];
    let t144: Real = Float::max(0.0, t143);
    let t145: Real = t144 * t144;
    let t146: Real = x[4] - 100.0;
    let t147: Real = Float::max(0.0, t146);
    let t148: Real = t147 * t147;
    let t149: Real = (-100.0) - x[3];
    let t150: Real = Float::max(0.0, t149);
    let t151: Real = t150 * t150;
    let t152: Real = x[3] - 100.0;
    let t153: Real = Float::max(0.0, t152);
    let t154: Real = t153 * t153;
    let t155: Real = 15.0 - x[2];
    let t156: Real = Float::max(0.0, t155);
    let t157: Real = t156 * t156;
    let t158: Real = x[2] - 200.0;
    let t159: Real = Float::max(0.0, t158);
    let t160: Real = t159 * t159;
    let t161: Real = (-100.0) - x[1];
    let t162: Real = Float::max(0.0, t161);
    let t163: Real = t162 * t162;
    let t164: Real = x[1] - 100.0;
    let t165: Real = Float::max(0.0, t164);
    let t166: Real = t165 * t165;
    let t167: Real = x[0] - 200.0;
    let t168: Real = Float::max(0.0, t167);
    let t169: Real = t168 * t168;
    let t170: Real = (-200.0) - x[0];
    let t171: Real = Float::max(0.0, t170);
    let t172: Real = t171 * t171;
    let t173: Real = t169 + t172;
    let t174: Real = t166 + t173;
    let t175: Real = t163 + t174;
    let t176: Real = t160 + t175;
    let t177: Real = t157 + t176;
    let t178: Real = t154 + t177;
    let t179: Real = t151 + t178;
    let t180: Real = t148 + t179;
    let t181: Real = t145 + t180;
    let t182: Real = t142 + t181;
    let t183: Real = t139 + t182;
    let t184: Real = t136 + t183;
    let t185: Real = t133 + t184;
    let t186: Real = t130 + t185;
    let t187: Real = t127 + t186;
    let t188: Real = t124 + t187;
    let t189: Real = t121 + t188;
    let t190: Real = t118 + t189;
    let t191: Real = t115 + t190;
    let t192: Real = t112 + t191;
    let t193: Real = t109 + t192;
    let t194: Real = t106 + t193;
    let t195: Real = t103 + t194;
    let t196: Real = t100 + t195;
    let t197: Real = t97 + t196;
    let t198: Real = t197 * s;
    let t199: Real = 2.0 * x[6];
    let t200: Real = 0.5 / t10;
    let t201: Real = t199 * t200;
    let t202: Real = t11 * t201;
    let t203: Real = t202 / t10;
    let t204: Real = t12 * t203;
    let t205: Real = -t204;
    let t206: Real = t12 * t201;
    let t207: Real = t206 / t10;
    let t208: Real = t11 * t207;
    let t209: Real = t205 - t208;
    let t210: Real = t14 * t201;
    let t211: Real = 1.0 - t210;
    let t212: Real = t211 / t10;
    let t213: Real = t15 * t212;
    let t214: Real = t15 * t201;
    let t215: Real = t214 / t10;
    let t216: Real = t14 * t215;
    let t217: Real = t213 - t216;
    let t218: Real = t209 + t217;
    let t219: Real = 2.0 * t218;
    let t220: Real = u[2] * t219;
    let t221: Real = t15 * t203;
    let t222: Real = -t221;
    let t223: Real = t11 * t215;
    let t224: Real = t222 - t223;
    let t225: Real = t12 * t212;
    let t226: Real = t14 * t207;
    let t227: Real = t225 - t226;
    let t228: Real = t224 - t227;
    let t229: Real = 2.0 * t228;
    let t230: Real = u[1] * t229;
    let t231: Real = 2.0 * t15;
    let t232: Real = t215 * t231;
    let t233: Real = -t232;
    let t234: Real = 2.0 * t12;
    let t235: Real = t207 * t234;
    let t236: Real = t233 - t235;
    let t237: Real = 2.0 * t236;
    let t238: Real = u[0] * t237;
    let t239: Real = t230 - t238;
    let t240: Real = t220 + t239;
    let t241: Real = s * t240;
    let t242: Real = 2.0 * x[7];
    let t243: Real = t200 * t242;
    let t244: Real = t11 * t243;
    let t245: Real = 1.0 - t244;
    let t246: Real = t245 / t10;
    let t247: Real = t12 * t246;
    let t248: Real = t12 * t243;
    let t249: Real = t248 / t10;
    let t250: Real = t11 * t249;
    let t251: Real = t247 - t250;
    let t252: Real = t14 * t243;
    let t253: Real = t252 / t10;
    let t254: Real = t15 * t253;
    let t255: Real = -t254;
    let t256: Real = t15 * t243;
    let t257: Real = t256 / t10;
    let t258: Real = t14 * t257;
    let t259: Real = t255 - t258;
    let t260: Real = t251 + t259;
    let t261: Real = 2.0 * t260;
    let t262: Real = u[2] * t261;
    let t263: Real = t15 * t246;
    let t264: Real = t11 * t257;
    let t265: Real = t263 - t264;
    let t266: Real = t12 * t253;
    let t267: Real = -t266;
    let t268: Real = t14 * t249;
    let t269: Real = t267 - t268;
    let t270: Real = t265 - t269;
    let t271: Real = 2.0 * t270;
    let t272: Real = u[1] * t271;
    let t273: Real = t231 * t257;
    let t274: Real = -t273;
    let t275: Real = t234 * t249;
    let t276: Real = t274 - t275;
    let t277: Real = 2.0 * t276;
    let t278: Real = u[0] * t277;
    let t279: Real = t272 - t278;
    let t280: Real = t262 + t279;
    let t281: Real = s * t280;
    let t282: Real = 2.0 * x[8];
    let t283: Real = t200 * t282;
    let t284: Real = t11 * t283;
    let t285: Real = t284 / t10;
    let t286: Real = t12 * t285;
    let t287: Real = -t286;
    let t288: Real = t12 * t283;
    let t289: Real = t288 / t10;
    let t290: Real = t11 * t289;
    let t291: Real = t287 - t290;
    let t292: Real = t15 * t283;
    let t293: Real = 1.0 - t292;
    let t294: Real = t293 / t10;
    let t295: Real = t14 * t294;
    let t296: Real = t14 * t283;
    let t297: Real = t296 / t10;
    let t298: Real = t15 * t297;
    let t299: Real = t295 - t298;
    let t300: Real = t291 + t299;
    let t301: Real = 2.0 * t300;
    let t302: Real = u[2] * t301;
    let t303: Real = t11 * t294;
    let t304: Real = t15 * t285;
    let t305: Real = t303 - t304;
    let t306: Real = t12 * t297;
    let t307: Real = -t306;
    let t308: Real = t14 * t289;
    let t309: Real = t307 - t308;
    let t310: Real = t305 - t309;
    let t311: Real = 2.0 * t310;
    let t312: Real = u[1] * t311;
    let t313: Real = t231 * t294;
    let t314: Real = t234 * t289;
    let t315: Real = t313 - t314;
    let t316: Real = 2.0 * t315;
    let t317: Real = u[0] * t316;
    let t318: Real = t312 - t317;
    let t319: Real = t302 + t318;
    let t320: Real = s * t319;
    let t321: Real = 2.0 * x[9];
    let t322: Real = t200 * t321;
    let t323: Real = t12 * t322;
    let t324: Real = 1.0 - t323;
    let t325: Real = t324 / t10;
    let t326: Real = t11 * t325;
    let t327: Real = t11 * t322;
    let t328: Real = t327 / t10;
    let t329: Real = t12 * t328;
    let t330: Real = t326 - t329;
    let t331: Real = t14 * t322;
    let t332: Real = t331 / t10;
    let t333: Real = t15 * t332;
    let t334: Real = -t333;
    let t335: Real = t15 * t322;
    let t336: Real = t335 / t10;
    let t337: Real = t14 * t336;
    let t338: Real = t334 - t337;
    let t339: Real = t330 + t338;
    let t340: Real = 2.0 * t339;
    let t341: Real = u[2] * t340;
    let t342: Real = t15 * t328;
    let t343: Real = -t342;
    let t344: Real = t11 * t336;
    let t345: Real = t343 - t344;
    let t346: Real = t14 * t325;
    let t347: Real = t12 * t332;
    let t348: Real = t346 - t347;
    let t349: Real = t345 - t348;
    let t350: Real = 2.0 * t349;
    let t351: Real = u[1] * t350;
    let t352: Real = t234 * t325;
    let t353: Real = t231 * t336;
    let t354: Real = t352 - t353;
    let t355: Real = 2.0 * t354;
    let t356: Real = u[0] * t355;
    let t357: Real = t351 - t356;
    let t358: Real = t341 + t357;
    let t359: Real = s * t358;
    let t360: Real = t12 * t215;
    let t361: Real = -t360;
    let t362: Real = t15 * t207;
    let t363: Real = t361 - t362;
    let t364: Real = t11 * t212;
    let t365: Real = t14 * t203;
    let t366: Real = t364 - t365;
    let t367: Real = t363 - t366;
    let t368: Real = 2.0 * t367;
    let t369: Real = u[2] * t368;
    let t370: Real = t224 + t227;
    let t371: Real = 2.0 * t370;
    let t372: Real = u[0] * t371;
    let t373: Real = 2.0 * t11;
    let t374: Real = t203 * t373;
    let t375: Real = -t374;
    let t376: Real = t375 - t235;
    let t377: Real = 2.0 * t376;
    let t378: Real = u[1] * t377;
    let t379: Real = t372 - t378;
    let t380: Real = t369 + t379;
    let t381: Real = s * t380;
    let t382: Real = t12 * t257;
    let t383: Real = -t382;
    let t384: Real = t15 * t249;
    let t385: Real = t383 - t384;
    let t386: Real = t14 * t246;
    let t387: Real = t11 * t253;
    let t388: Real = t386 - t387;
    let t389: Real = t385 - t388;
    let t390: Real = 2.0 * t389;
    let t391: Real = u[2] * t390;
    let t392: Real = t265 + t269;
    let t393: Real = 2.0 * t392;
    let t394: Real = u[0] * t393;
    let t395: Real = t246 * t373;
    let t396: Real = t395 - t275;
    let t397: Real = 2.0 * t396;
    let t398: Real = u[1] * t397;
    let t399: Real = t394 - t398;
    let t400: Real = t391 + t399;
    let t401: Real = s * t400;
    let t402: Real = t12 * t294;
    let t403: Real = t15 * t289;
    let t404: Real = t402 - t403;
    let t405: Real = t11 * t297;
    let t406: Real = -t405;
    let t407: Real = t14 * t285;
    let t408: Real = t406 - t407;
    let t409: Real = t404 - t408;
    let t410: Real = 2.0 * t409;
    let t411: Real = u[2] * t410;
    let t412: Real = t305 + t309;
    let t413: Real = 2.0 * t412;
    let t414: Real = u[0] * t413;
    let t415: Real = t285 * t373;
    let t416: Real = -t415;
    let t417: Real = t416 - t314;
    let t418: Real = 2.0 * t417;
    let t419: Real = u[1] * t418;
    let t420: Real = t414 - t419;
    let t421: Real = t411 + t420;
    let t422: Real = s * t421;
    let t423: Real = t15 * t325;
    let t424: Real = t12 * t336;
    let t425: Real = t423 - t424;
    let t426: Real = t11 * t332;
    let t427: Real = -t426;
    let t428: Real = t14 * t328;
    let t429: Real = t427 - t428;
    let t430: Real = t425 - t429;
    let t431: Real = 2.0 * t430;
    let t432: Real = u[2] * t431;
    let t433: Real = t345 + t348;
    let t434: Real = 2.0 * t433;
    let t435: Real = u[0] * t434;
    let t436: Real = t328 * t373;
    let t437: Real = t352 - t436;
    let t438: Real = 2.0 * t437;
    let t439: Real = u[1] * t438;
    let t440: Real = t435 - t439;
    let t441: Real = t432 + t440;
    let t442: Real = s * t441;
    let t443: Real = t209 - t217;
    let t444: Real = 2.0 * t443;
    let t445: Real = u[0] * t444;
    let t446: Real = t363 + t366;
    let t447: Real = 2.0 * t446;
    let t448: Real = u[1] * t447;
    let t449: Real = t445 + t448;
    let t450: Real = t375 - t232;
    let t451: Real = 2.0 * t450;
    let t452: Real = u[2] * t451;
    let t453: Real = t449 - t452;
    let t454: Real = s * t453;
    let t455: Real = t251 - t259;
    let t456: Real = 2.0 * t455;
    let t457: Real = u[0] * t456;
    let t458: Real = t385 + t388;
    let t459: Real = 2.0 * t458;
    let t460: Real = u[1] * t459;
    let t461: Real = t457 + t460;
    let t462: Real = t395 - t273;
    let t463: Real = 2.0 * t462;
    let t464: Real = u[2] * t463;
    let t465: Real = t461 - t464;
    let t466: Real = s * t465;
    let t467: Real = t291 - t299;
    let t468: Real = 2.0 * t467;
    let t469: Real = u[0] * t468;
    let t470: Real = t404 + t408;
    let t471: Real = 2.0 * t470;
    let t472: Real = u[1] * t471;
    let t473: Real = t469 + t472;
    let t474: Real = t313 - t415;
    let t475: Real = 2.0 * t474;
    let t476: Real = u[2] * t475;
    let t477: Real = t473 - t476;
    let t478: Real = s * t477;
    let t479: Real = t330 - t338;
    let t480: Real = 2.0 * t479;
    let t481: Real = u[0] * t480;
    let t482: Real = t425 + t429;
    let t483: Real = 2.0 * t482;
    let t484: Real = u[1] * t483;
    let t485: Real = t481 + t484;
    let t486: Real = -t436;
    let t487: Real = t486 - t353;
    let t488: Real = 2.0 * t487;
    let t489: Real = u[2] * t488;
    let t490: Real = t485 - t489;
    let t491: Real = s * t490;
    let t492: Real = t64 * t203;
    let t493: Real = t67 * t215;
    let t494: Real = t492 + t493;
    let t495: Real = t70 * t207;
    let t496: Real = t494 + t495;
    let t497: Real = s * t496;
    let t498: Real = t67 * t257;
    let t499: Real = t64 * t246;
    let t500: Real = t498 - t499;
    let t501: Real = t70 * t249;
    let t502: Real = t500 + t501;
    let t503: Real = s * t502;
    let t504: Real = t64 * t285;
    let t505: Real = t67 * t294;
    let t506: Real = t504 - t505;
    let t507: Real = t70 * t289;
    let t508: Real = t506 + t507;
    let t509: Real = s * t508;
    let t510: Real = t64 * t328;
    let t511: Real = t67 * t336;
    let t512: Real = t510 + t511;
    let t513: Real = t70 * t325;
    let t514: Real = t512 - t513;
    let t515: Real = s * t514;
    let t516: Real = 0.5 * t11;
    let t517: Real = s * t516;
    let t518: Real = -t517;
    let t519: Real = 0.5 * t15;
    let t520: Real = s * t519;
    let t521: Real = -t520;
    let t522: Real = 0.5 * t12;
    let t523: Real = s * t522;
    let t524: Real = -t523;
    let t525: Real = t64 * t212;
    let t526: Real = t70 * t215;
    let t527: Real = t525 - t526;
    let t528: Real = t67 * t207;
    let t529: Real = t527 + t528;
    let t530: Real = s * t529;
    let t531: Real = t64 * t253;
    let t532: Real = -t531;
    let t533: Real = t70 * t257;
    let t534: Real = t532 - t533;
    let t535: Real = t67 * t249;
    let t536: Real = t534 + t535;
    let t537: Real = s * t536;
    let t538: Real = t70 * t294;
    let t539: Real = t64 * t297;
    let t540: Real = t538 - t539;
    let t541: Real = t67 * t289;
    let t542: Real = t540 + t541;
    let t543: Real = s * t542;
    let t544: Real = t64 * t332;
    let t545: Real = -t544;
    let t546: Real = t70 * t336;
    let t547: Real = t545 - t546;
    let t548: Real = t67 * t325;
    let t549: Real = t547 - t548;
    let t550: Real = s * t549;
    let t551: Real = 0.5 * t14;
    let t552: Real = s * t551;
    let t553: Real = t67 * t212;
    let t554: Real = t70 * t203;
    let t555: Real = t553 + t554;
    let t556: Real = t64 * t207;
    let t557: Real = t555 - t556;
    let t558: Real = s * t557;
    let t559: Real = t67 * t253;
    let t560: Real = -t559;
    let t561: Real = t70 * t246;
    let t562: Real = t560 - t561;
    let t563: Real = t64 * t249;
    let t564: Real = t562 - t563;
    let t565: Real = s * t564;
    let t566: Real = t70 * t285;
    let t567: Real = t67 * t297;
    let t568: Real = t566 - t567;
    let t569: Real = t64 * t289;
    let t570: Real = t568 - t569;
    let t571: Real = s * t570;
    let t572: Real = t64 * t325;
    let t573: Real = t70 * t328;
    let t574: Real = t67 * t332;
    let t575: Real = t573 - t574;
    let t576: Real = t572 + t575;
    let t577: Real = s * t576;
    let t578: Real = t70 * t212;
    let t579: Real = t67 * t203;
    let t580: Real = t578 - t579;
    let t581: Real = t64 * t215;
    let t582: Real = t580 + t581;
    let t583: Real = s * t582;
    let t584: Real = t67 * t246;
    let t585: Real = t70 * t253;
    let t586: Real = t584 - t585;
    let t587: Real = t64 * t257;
    let t588: Real = t586 + t587;
    let t589: Real = s * t588;
    let t590: Real = t70 * t297;
    let t591: Real = -t590;
    let t592: Real = t67 * t285;
    let t593: Real = t591 - t592;
    let t594: Real = t64 * t294;
    let t595: Real = t593 - t594;
    let t596: Real = s * t595;
    let t597: Real = t70 * t332;
    let t598: Real = -t597;
    let t599: Real = t67 * t328;
    let t600: Real = t598 - t599;
    let t601: Real = t64 * t336;
    let t602: Real = t600 + t601;
    let t603: Real = s * t602;
    let t604: Real = if t167 > 0.0 { 1.0 } else { 0.0 };
    let t605: Real = 2.0 * t168;
    let t606: Real = t604 * t605;
    let t607: Real = if t170 > 0.0 { 1.0 } else { 0.0 };
    let t608: Real = 2.0 * t171;
    let t609: Real = t607 * t608;
    let t610: Real = t606 - t609;
    let t611: Real = s * t610;
    let t612: Real = if t164 > 0.0 { 1.0 } else { 0.0 };
    let t613: Real = 2.0 * t165;
    let t614: Real = t612 * t613;
    let t615: Real = if t161 > 0.0 { 1.0 } else { 0.0 };
    let t616: Real = 2.0 * t162;
    let t617: Real = t615 * t616;
    let t618: Real = t614 - t617;
    let t619: Real = s * t618;
    let t620: Real = if t158 > 0.0 { 1.0 } else { 0.0 };
    let t621: Real = 2.0 * t159;
    let t622: Real = t620 * t621;
    let t623: Real = if t155 > 0.0 { 1.0 } else { 0.0 };
    let t624: Real = 2.0 * t156;
    let t625: Real = t623 * t624;
    let t626: Real = t622 - t625;
    let t627: Real = s * t626;
    let t628: Real = if t152 > 0.0 { 1.0 } else { 0.0 };
    let t629: Real = 2.0 * t153;
    let t630: Real = t628 * t629;
    let t631: Real = if t149 > 0.0 { 1.0 } else { 0.0 };
    let t632: Real = 2.0 * t150;
    let t633: Real = t631 * t632;
    let t634: Real = t630 - t633;
    let t635: Real = s * t634;
    let t636: Real = if t146 > 0.0 { 1.0 } else { 0.0 };
    let t637: Real = 2.0 * t147;
    let t638: Real = t636 * t637;
    let t639: Real = if t143 > 0.0 { 1.0 } else { 0.0 };
    let t640: Real = 2.0 * t144;
    let t641: Real = t639 * t640;
    let t642: Real = t638 - t641;
    let t643: Real = s * t642;
    let t644: Real = if t140 > 0.0 { 1.0 } else { 0.0 };
    let t645: Real = 2.0 * t141;
    let t646: Real = t644 * t645;
    let t647: Real = if t137 > 0.0 { 1.0 } else { 0.0 };
    let t648: Real = 2.0 * t138;
    let t649: Real = t647 * t648;
    let t650: Real = t646 - t649;
    let t651: Real = s * t650;
    let t652: Real = if t134 > 0.0 { 1.0 } else { 0.0 };
    let t653: Real = 2.0 * t135;
    let t654: Real = t652 * t653;
    let t655: Real = if t131 > 0.0 { 1.0 } else { 0.0 };
    let t656: Real = 2.0 * t132;
    let t657: Real = t655 * t656;
    let t658: Real = t654 - t657;
    let t659: Real = s * t658;
    let t660: Real = if t128 > 0.0 { 1.0 } else { 0.0 };
    let t661: Real = 2.0 * t129;
    let t662: Real = t660 * t661;
    let t663: Real = if t125 > 0.0 { 1.0 } else { 0.0 };
    let t664: Real = 2.0 * t126;
    let t665: Real = t663 * t664;
    let t666: Real = t662 - t665;
    let t667: Real = s * t666;
    let t668: Real = if t122 > 0.0 { 1.0 } else { 0.0 };
    let t669: Real = 2.0 * t123;
    let t670: Real = t668 * t669;
    let t671: Real = if t119 > 0.0 { 1.0 } else { 0.0 };
    let t672: Real = 2.0 * t120;
    let t673: Real = t671 * t672;
    let t674: Real = t670 - t673;
    let t675: Real = s * t674;
    let t676: Real = if t116 > 0.0 { 1.0 } else { 0.0 };
    let t677: Real = 2.0 * t117;
    let t678: Real = t676 * t677;
    let t679: Real = if t113 > 0.0 { 1.0 } else { 0.0 };
    let t680: Real = 2.0 * t114;
    let t681: Real = t679 * t680;
    let t682: Real = t678 - t681;
    let t683: Real = s * t682;
    let t684: Real = if t110 > 0.0 { 1.0 } else { 0.0 };
    let t685: Real = 2.0 * t111;
    let t686: Real = t684 * t685;
    let t687: Real = if t107 > 0.0 { 1.0 } else { 0.0 };
    let t688: Real = 2.0 * t108;
    let t689: Real = t687 * t688;
    let t690: Real = t686 - t689;
    let t691: Real = s * t690;
    let t692: Real = if t104 > 0.0 { 1.0 } else { 0.0 };
    let t693: Real = 2.0 * t105;
    let t694: Real = t692 * t693;
    let t695: Real = if t101 > 0.0 { 1.0 } else { 0.0 };
    let t696: Real = 2.0 * t102;
    let t697: Real = t695 * t696;
    let t698: Real = t694 - t697;
    let t699: Real = s * t698;
    let t700: Real = if t98 > 0.0 { 1.0 } else { 0.0 };
    let t701: Real = 2.0 * t99;
    let t702: Real = t700 * t701;
    let t703: Real = if t95 > 0.0 { 1.0 } else { 0.0 };
    let t704: Real = 2.0 * t96;
    let t705: Real = t703 * t704;
    let t706: Real = t702 - t705;
    let t707: Real = s * t706;
    let t708: Real = t24 * s;
    let t709: Real = t29 * s;
    let t710: Real = t18 * s;
    let t711: Real = t40 * s;
    let t712: Real = t45 * s;
    let t713: Real = t37 * s;
    let t714: Real = t55 * s;
    let t715: Real = t58 * s;
    let t716: Real = t52 * s;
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
    f[13] = t198;
    a[0] = s;
    a[1] = s;
    a[2] = s;
    a[3] = t241;
    a[4] = t281;
    a[5] = t320;
    a[6] = t359;
    a[7] = t381;
    a[8] = t401;
    a[9] = t422;
    a[10] = t442;
    a[11] = t454;
    a[12] = t466;
    a[13] = t478;
    a[14] = t491;
    a[15] = t497;
    a[16] = t503;
    a[17] = t509;
    a[18] = t515;
    a[19] = t518;
    a[20] = t521;
    a[21] = t524;
    a[22] = t530;
    a[23] = t537;
    a[24] = t543;
    a[25] = t550;
    a[26] = t552;
    a[27] = t524;
    a[28] = t520;
    a[29] = t558;
    a[30] = t565;
    a[31] = t571;
    a[32] = t577;
    a[33] = t523;
    a[34] = t552;
    a[35] = t518;
    a[36] = t583;
    a[37] = t589;
    a[38] = t596;
    a[39] = t603;
    a[40] = t521;
    a[41] = t517;
    a[42] = t552;
    a[43] = t611;
    a[44] = t619;
    a[45] = t627;
    a[46] = t635;
    a[47] = t643;
    a[48] = t651;
    a[49] = t659;
    a[50] = t667;
    a[51] = t675;
    a[52] = t683;
    a[53] = t691;
    a[54] = t699;
    a[55] = t707;
    b[0] = t708;
    b[1] = t709;
    b[2] = t710;
    b[3] = t711;
    b[4] = t712;
    b[5] = t713;
    b[6] = t714;
    b[7] = t715;
    b[8] = t716;
    b[9] = s;
    b[10] = s;
    b[11] = s;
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
    ds[13] = t197;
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
    dv[4] = 0.0 + a[0] * v[88];
    dv[7] = 0.0 + a[0] * v[91];
    dv[8] = 0.0 + a[0] * v[92];
    dv[9] = 0.0 + a[0] * v[93];
    dv[10] = 0.0 + a[0] * v[94];
    dv[11] = 0.0 + a[0] * v[95];
    dv[12] = 0.0 + a[0] * v[96];
    dv[13] = 0.0 + a[0] * v[97];
    dv[15] = 0.0 + a[0] * v[99];
    dv[16] = 0.0 + a[0] * v[100];
    dv[17] = 0.0 + a[0] * v[101];
    dv[18] = 0.0 + a[0] * v[102];
    dv[19] = 0.0 + a[0] * v[103];
    dv[20] = 0.0 + a[0] * v[104];
    dv[27] = ds[0] + a[0] * v[111];
    dv[28] = f[1];
    dv[33] = 0.0 + a[1] * v[117];
    dv[35] = 0.0 + a[1] * v[119];
    dv[36] = 0.0 + a[1] * v[120];
    dv[37] = 0.0 + a[1] * v[121];
    dv[38] = 0.0 + a[1] * v[122];
    dv[39] = 0.0 + a[1] * v[123];
    dv[40] = 0.0 + a[1] * v[124];
    dv[41] = 0.0 + a[1] * v[125];
    dv[43] = 0.0 + a[1] * v[127];
    dv[44] = 0.0 + a[1] * v[128];
    dv[45] = 0.0 + a[1] * v[129];
    dv[46] = 0.0 + a[1] * v[130];
    dv[47] = 0.0 + a[1] * v[131];
    dv[48] = 0.0 + a[1] * v[132];
    dv[55] = ds[1] + a[1] * v[139];
    dv[56] = f[2];
    dv[62] = 0.0 + a[2] * v[146];
    dv[63] = 0.0 + a[2] * v[147];
    dv[64] = 0.0 + a[2] * v[148];
    dv[65] = 0.0 + a[2] * v[149];
    dv[66] = 0.0 + a[2] * v[150];
    dv[67] = 0.0 + a[2] * v[151];
    dv[68] = 0.0 + a[2] * v[152];
    dv[69] = 0.0 + a[2] * v[153];
    dv[71] = 0.0 + a[2] * v[155];
    dv[72] = 0.0 + a[2] * v[156];
    dv[73] = 0.0 + a[2] * v[157];
    dv[74] = 0.0 + a[2] * v[158];
    dv[75] = 0.0 + a[2] * v[159];
    dv[76] = 0.0 + a[2] * v[160];
    dv[83] = ds[2] + a[2] * v[167];
    dv[84] = f[3];
    dv[91] = 0.0 + a[3] * v[175] + a[4] * v[203] + a[5] * v[231] + a[6] * v[259];
    dv[92] = 0.0 + a[3] * v[176] + a[4] * v[204] + a[5] * v[232] + a[6] * v[260];
    dv[93] = 0.0 + a[3] * v[177] + a[4] * v[205] + a[5] * v[233] + a[6] * v[261];
    dv[94] = 0.0 + a[3] * v[178] + a[4] * v[206] + a[5] * v[234] + a[6] * v[262];
    dv[95] = 0.0 + a[3] * v[179] + a[4] * v[207] + a[5] * v[235] + a[6] * v[263];
    dv[96] = 0.0 + a[3] * v[180] + a[4] * v[208] + a[5] * v[236] + a[6] * v[264];
    dv[97] = 0.0 + a[3] * v[181] + a[4] * v[209] + a[5] * v[237] + a[6] * v[265];
    dv[99] = 0.0 + b[0] * lm;
    dv[100] = 0.0 + b[1] * lm;
    dv[101] = 0.0 + b[2] * lm;
    dv[102] = 0.0 + a[3] * v[186] + a[4] * v[214] + a[5] * v[242] + a[6] * v[270];
    dv[103] = 0.0 + a[3] * v[187] + a[4] * v[215] + a[5] * v[243] + a[6] * v[271];
    dv[104] = 0.0 + a[3] * v[188] + a[4] * v[216] + a[5] * v[244] + a[6] * v[272];
    dv[111] = ds[3] + a[3] * v[195] + a[4] * v[223] + a[5] * v[251] + a[6] * v[279];
    dv[112] = f[4];
    dv[119] = 0.0 + a[7] * v[175] + a[8] * v[203] + a[9] * v[231] + a[10] * v[259];
    dv[120] = 0.0 + a[7] * v[176] + a[8] * v[204] + a[9] * v[232] + a[10] * v[260];
    dv[121] = 0.0 + a[7] * v[177] + a[8] * v[205] + a[9] * v[233] + a[10] * v[261];
    dv[122] = 0.0 + a[7] * v[178] + a[8] * v[206] + a[9] * v[234] + a[10] * v[262];
    dv[123] = 0.0 + a[7] * v[179] + a[8] * v[207] + a[9] * v[235] + a[10] * v[263];
    dv[124] = 0.0 + a[7] * v[180] + a[8] * v[208] + a[9] * v[236] + a[10] * v[264];
    dv[125] = 0.0 + a[7] * v[181] + a[8] * v[209] + a[9] * v[237] + a[10] * v[265];
    dv[127] = 0.0 + b[3] * lm;
    dv[128] = 0.0 + b[4] * lm;
    dv[129] = 0.0 + b[5] * lm;
    dv[130] = 0.0 + a[7] * v[186] + a[8] * v[214] + a[9] * v[242] + a[10] * v[270];
    dv[131] = 0.0 + a[7] * v[187] + a[8] * v[215] + a[9] * v[243] + a[10] * v[271];
    dv[132] = 0.0 + a[7] * v[188] + a[8] * v[216] + a[9] * v[244] + a[10] * v[272];
    dv[139] = ds[4] + a[7] * v[195] + a[8] * v[223] + a[9] * v[251] + a[10] * v[279];
    dv[140] = f[5];
    dv[147] = 0.0 + a[11] * v[175] + a[12] * v[203] + a[13] * v[231] + a[14] * v[259];
    dv[148] = 0.0 + a[11] * v[176] + a[12] * v[204] + a[13] * v[232] + a[14] * v[260];
    dv[149] = 0.0 + a[11] * v[177] + a[12] * v[205] + a[13] * v[233] + a[14] * v[261];
    dv[150] = 0.0 + a[11] * v[178] + a[12] * v[206] + a[13] * v[234] + a[14] * v[262];
    dv[151] = 0.0 + a[11] * v[179] + a[12] * v[207] + a[13] * v[235] + a[14] * v[263];
    dv[152] = 0.0 + a[11] * v[180] + a[12] * v[208] + a[13] * v[236] + a[14] * v[264];
    dv[153] = 0.0 + a[11] * v[181] + a[12] * v[209] + a[13] * v[237] + a[14] * v[265];
    dv[155] = 0.0 + b[6] * lm;
    dv[156] = 0.0 + b[7] * lm;
    dv[157] = 0.0 + b[8] * lm;
    dv[158] = 0.0 + a[11] * v[186] + a[12] * v[214] + a[13] * v[242] + a[14] * v[270];
    dv[159] = 0.0 + a[11] * v[187] + a[12] * v[215] + a[13] * v[243] + a[14] * v[271];
    dv[160] = 0.0 + a[11] * v[188] + a[12] * v[216] + a[13] * v[244] + a[14] * v[272];
    dv[167] = ds[5] + a[11] * v[195] + a[12] * v[223] + a[13] * v[251] + a[14] * v[279];
    dv[168] = f[6];
    dv[175] = 0.0 + a[15] * v[175] + a[16] * v[203] + a[17] * v[231] + a[18] * v[259];
    dv[176] = 0.0 + a[15] * v[176] + a[16] * v[204] + a[17] * v[232] + a[18] * v[260];
    dv[177] = 0.0 + a[15] * v[177] + a[16] * v[205] + a[17] * v[233] + a[18] * v[261];
    dv[178] = 0.0 + a[15] * v[178] + a[16] * v[206] + a[17] * v[234] + a[18] * v[262];
    dv[179] =
        0.0 + a[15] * v[179] + a[16] * v[207] + a[17] * v[235] + a[18] * v[263] + a[19] * v[291];
    dv[180] =
        0.0 + a[15] * v[180] + a[16] * v[208] + a[17] * v[236] + a[18] * v[264] + a[20] * v[320];
    dv[181] =
        0.0 + a[15] * v[181] + a[16] * v[209] + a[17] * v[237] + a[18] * v[265] + a[21] * v[349];
    dv[186] =
        0.0 + a[15] * v[186] + a[16] * v[214] + a[17] * v[242] + a[18] * v[270] + a[19] * v[298];
    dv[187] =
        0.0 + a[15] * v[187] + a[16] * v[215] + a[17] * v[243] + a[18] * v[271] + a[20] * v[327];
    dv[188] =
        0.0 + a[15] * v[188] + a[16] * v[216] + a[17] * v[244] + a[18] * v[272] + a[21] * v[356];
    dv[195] = ds[6]
        + a[15] * v[195]
        + a[16] * v[223]
        + a[17] * v[251]
        + a[18] * v[279]
        + a[19] * v[307]
        + a[20] * v[335]
        + a[21] * v[363];
    dv[196] = f[7];
    dv[203] = 0.0 + a[22] * v[175] + a[23] * v[203] + a[24] * v[231] + a[25] * v[259];
    dv[204] = 0.0 + a[22] * v[176] + a[23] * v[204] + a[24] * v[232] + a[25] * v[260];
    dv[205] = 0.0 + a[22] * v[177] + a[23] * v[205] + a[24] * v[233] + a[25] * v[261];
    dv[206] = 0.0 + a[22] * v[178] + a[23] * v[206] + a[24] * v[234] + a[25] * v[262];
    dv[207] =
        0.0 + a[22] * v[179] + a[23] * v[207] + a[24] * v[235] + a[25] * v[263] + a[26] * v[291];
    dv[208] =
        0.0 + a[22] * v[180] + a[23] * v[208] + a[24] * v[236] + a[25] * v[264] + a[27] * v[320];
    dv[209] =
        0.0 + a[22] * v[181] + a[23] * v[209] + a[24] * v[237] + a[25] * v[265] + a[28] * v[349];
    dv[214] =
        0.0 + a[22] * v[186] + a[23] * v[214] + a[24] * v[242] + a[25] * v[270] + a[26] * v[298];
    dv[215] =
        0.0 + a[22] * v[187] + a[23] * v[215] + a[24] * v[243] + a[25] * v[271] + a[27] * v[327];
    dv[216] =
        0.0 + a[22] * v[188] + a[23] * v[216] + a[24] * v[244] + a[25] * v[272] + a[28] * v[356];
    dv[223] = ds[7]
        + a[22] * v[195]
        + a[23] * v[223]
        + a[24] * v[251]
        + a[25] * v[279]
        + a[26] * v[307]
        + a[27] * v[335]
        + a[28] * v[363];
    dv[224] = f[8];
    dv[231] = 0.0 + a[29] * v[175] + a[30] * v[203] + a[31] * v[231] + a[32] * v[259];
    dv[232] = 0.0 + a[29] * v[176] + a[30] * v[204] + a[31] * v[232] + a[32] * v[260];
    dv[233] = 0.0 + a[29] * v[177] + a[30] * v[205] + a[31] * v[233] + a[32] * v[261];
    dv[234] = 0.0 + a[29] * v[178] + a[30] * v[206] + a[31] * v[234] + a[32] * v[262];
    dv[235] =
        0.0 + a[29] * v[179] + a[30] * v[207] + a[31] * v[235] + a[32] * v[263] + a[33] * v[291];
    dv[236] =
        0.0 + a[29] * v[180] + a[30] * v[208] + a[31] * v[236] + a[32] * v[264] + a[34] * v[320];
    dv[237] =
        0.0 + a[29] * v[181] + a[30] * v[209] + a[31] * v[237] + a[32] * v[265] + a[35] * v[349];
    dv[242] =
        0.0 + a[29] * v[186] + a[30] * v[214] + a[31] * v[242] + a[32] * v[270] + a[33] * v[298];
    dv[243] =
        0.0 + a[29] * v[187] + a[30] * v[215] + a[31] * v[243] + a[32] * v[271] + a[34] * v[327];
    dv[244] =
        0.0 + a[29] * v[188] + a[30] * v[216] + a[31] * v[244] + a[32] * v[272] + a[35] * v[356];
    dv[251] = ds[8]
        + a[29] * v[195]
        + a[30] * v[223]
        + a[31] * v[251]
        + a[32] * v[279]
        + a[33] * v[307]
        + a[34] * v[335]
        + a[35] * v[363];
    dv[252] = f[9];
    dv[259] = 0.0 + a[36] * v[175] + a[37] * v[203] + a[38] * v[231] + a[39] * v[259];
    dv[260] = 0.0 + a[36] * v[176] + a[37] * v[204] + a[38] * v[232] + a[39] * v[260];
    dv[261] = 0.0 + a[36] * v[177] + a[37] * v[205] + a[38] * v[233] + a[39] * v[261];
    dv[262] = 0.0 + a[36] * v[178] + a[37] * v[206] + a[38] * v[234] + a[39] * v[262];
    dv[263] =
        0.0 + a[36] * v[179] + a[37] * v[207] + a[38] * v[235] + a[39] * v[263] + a[40] * v[291];
    dv[264] =
        0.0 + a[36] * v[180] + a[37] * v[208] + a[38] * v[236] + a[39] * v[264] + a[41] * v[320];
    dv[265] =
        0.0 + a[36] * v[181] + a[37] * v[209] + a[38] * v[237] + a[39] * v[265] + a[42] * v[349];
    dv[270] =
        0.0 + a[36] * v[186] + a[37] * v[214] + a[38] * v[242] + a[39] * v[270] + a[40] * v[298];
    dv[271] =
        0.0 + a[36] * v[187] + a[37] * v[215] + a[38] * v[243] + a[39] * v[271] + a[41] * v[327];
    dv[272] =
        0.0 + a[36] * v[188] + a[37] * v[216] + a[38] * v[244] + a[39] * v[272] + a[42] * v[356];
    dv[279] = ds[9]
        + a[36] * v[195]
        + a[37] * v[223]
        + a[38] * v[251]
        + a[39] * v[279]
        + a[40] * v[307]
        + a[41] * v[335]
        + a[42] * v[363];
    dv[280] = f[10];
    dv[298] = 0.0 + b[9] * lm;
    dv[307] = ds[10];
    dv[308] = f[11];
    dv[327] = 0.0 + b[10] * lm;
    dv[335] = ds[11];
    dv[336] = f[12];
    dv[356] = 0.0 + b[11] * lm;
    dv[363] = ds[12];
    dv[364] = f[13];
    dv[365] = 0.0 + a[43] * v[1];
    dv[366] = 0.0 + a[44] * v[30];
    dv[367] = 0.0 + a[45] * v[59];
    dv[368] = 0.0 + a[43] * v[4] + a[46] * v[88];
    dv[369] = 0.0 + a[44] * v[33] + a[47] * v[117];
    dv[370] = 0.0 + a[45] * v[62] + a[48] * v[146];
    dv[371] = 0.0
        + a[43] * v[7]
        + a[44] * v[35]
        + a[45] * v[63]
        + a[46] * v[91]
        + a[47] * v[119]
        + a[48] * v[147]
        + a[49] * v[175]
        + a[50] * v[203]
        + a[51] * v[231]
        + a[52] * v[259];
    dv[372] = 0.0
        + a[43] * v[8]
        + a[44] * v[36]
        + a[45] * v[64]
        + a[46] * v[92]
        + a[47] * v[120]
        + a[48] * v[148]
        + a[49] * v[176]
        + a[50] * v[204]
        + a[51] * v[232]
        + a[52] * v[260];
    dv[373] = 0.0
        + a[43] * v[9]
        + a[44] * v[37]
        + a[45] * v[65]
        + a[46] * v[93]
        + a[47] * v[121]
        + a[48] * v[149]
        + a[49] * v[177]
        + a[50] * v[205]
        + a[51] * v[233]
        + a[52] * v[261];
    dv[374] = 0.0
        + a[43] * v[10]
        + a[44] * v[38]
        + a[45] * v[66]
        + a[46] * v[94]
        + a[47] * v[122]
        + a[48] * v[150]
        + a[49] * v[178]
        + a[50] * v[206]
        + a[51] * v[234]
        + a[52] * v[262];
    dv[375] = 0.0
        + a[43] * v[11]
        + a[44] * v[39]
        + a[45] * v[67]
        + a[46] * v[95]
        + a[47] * v[123]
        + a[48] * v[151]
        + a[49] * v[179]
        + a[50] * v[207]
        + a[51] * v[235]
        + a[52] * v[263]
        + a[53] * v[291];
    dv[376] = 0.0
        + a[43] * v[12]
        + a[44] * v[40]
        + a[45] * v[68]
        + a[46] * v[96]
        + a[47] * v[124]
        + a[48] * v[152]
        + a[49] * v[180]
        + a[50] * v[208]
        + a[51] * v[236]
        + a[52] * v[264]
        + a[54] * v[320];
    dv[377] = 0.0
        + a[43] * v[13]
        + a[44] * v[41]
        + a[45] * v[69]
        + a[46] * v[97]
        + a[47] * v[125]
        + a[48] * v[153]
        + a[49] * v[181]
        + a[50] * v[209]
        + a[51] * v[237]
        + a[52] * v[265]
        + a[55] * v[349];
    dv[379] = 0.0
        + a[43] * v[15]
        + a[44] * v[43]
        + a[45] * v[71]
        + a[46] * v[99]
        + a[47] * v[127]
        + a[48] * v[155];
    dv[380] = 0.0
        + a[43] * v[16]
        + a[44] * v[44]
        + a[45] * v[72]
        + a[46] * v[100]
        + a[47] * v[128]
        + a[48] * v[156];
    dv[381] = 0.0
        + a[43] * v[17]
        + a[44] * v[45]
        + a[45] * v[73]
        + a[46] * v[101]
        + a[47] * v[129]
        + a[48] * v[157];
    dv[382] = 0.0
        + a[43] * v[18]
        + a[44] * v[46]
        + a[45] * v[74]
        + a[46] * v[102]
        + a[47] * v[130]
        + a[48] * v[158]
        + a[49] * v[186]
        + a[50] * v[214]
        + a[51] * v[242]
        + a[52] * v[270]
        + a[53] * v[298];
    dv[383] = 0.0
        + a[43] * v[19]
        + a[44] * v[47]
        + a[45] * v[75]
        + a[46] * v[103]
        + a[47] * v[131]
        + a[48] * v[159]
        + a[49] * v[187]
        + a[50] * v[215]
        + a[51] * v[243]
        + a[52] * v[271]
        + a[54] * v[327];
    dv[384] = 0.0
        + a[43] * v[20]
        + a[44] * v[48]
        + a[45] * v[76]
        + a[46] * v[104]
        + a[47] * v[132]
        + a[48] * v[160]
        + a[49] * v[188]
        + a[50] * v[216]
        + a[51] * v[244]
        + a[52] * v[272]
        + a[55] * v[356];
    dv[391] = ds[13]
        + a[43] * v[27]
        + a[44] * v[55]
        + a[45] * v[83]
        + a[46] * v[111]
        + a[47] * v[139]
        + a[48] * v[167]
        + a[49] * v[195]
        + a[50] * v[223]
        + a[51] * v[251]
        + a[52] * v[279]
        + a[53] * v[307]
        + a[54] * v[335]
        + a[55] * v[363];
    if foh {
        dv[21] = 0.0 + a[0] * v[105];
        dv[22] = 0.0 + a[0] * v[106];
        dv[23] = 0.0 + a[0] * v[107];
        dv[24] = 0.0 + a[0] * v[108];
        dv[25] = 0.0 + a[0] * v[109];
        dv[26] = 0.0 + a[0] * v[110];
        dv[49] = 0.0 + a[1] * v[133];
        dv[50] = 0.0 + a[1] * v[134];
        dv[51] = 0.0 + a[1] * v[135];
        dv[52] = 0.0 + a[1] * v[136];
        dv[53] = 0.0 + a[1] * v[137];
        dv[54] = 0.0 + a[1] * v[138];
        dv[77] = 0.0 + a[2] * v[161];
        dv[78] = 0.0 + a[2] * v[162];
        dv[79] = 0.0 + a[2] * v[163];
        dv[80] = 0.0 + a[2] * v[164];
        dv[81] = 0.0 + a[2] * v[165];
        dv[82] = 0.0 + a[2] * v[166];
        dv[105] = 0.0 + b[0] * lp;
        dv[106] = 0.0 + b[1] * lp;
        dv[107] = 0.0 + b[2] * lp;
        dv[108] = 0.0 + a[3] * v[192] + a[4] * v[220] + a[5] * v[248] + a[6] * v[276];
        dv[109] = 0.0 + a[3] * v[193] + a[4] * v[221] + a[5] * v[249] + a[6] * v[277];
        dv[110] = 0.0 + a[3] * v[194] + a[4] * v[222] + a[5] * v[250] + a[6] * v[278];
        dv[133] = 0.0 + b[3] * lp;
        dv[134] = 0.0 + b[4] * lp;
        dv[135] = 0.0 + b[5] * lp;
        dv[136] = 0.0 + a[7] * v[192] + a[8] * v[220] + a[9] * v[248] + a[10] * v[276];
        dv[137] = 0.0 + a[7] * v[193] + a[8] * v[221] + a[9] * v[249] + a[10] * v[277];
        dv[138] = 0.0 + a[7] * v[194] + a[8] * v[222] + a[9] * v[250] + a[10] * v[278];
        dv[161] = 0.0 + b[6] * lp;
        dv[162] = 0.0 + b[7] * lp;
        dv[163] = 0.0 + b[8] * lp;
        dv[164] = 0.0 + a[11] * v[192] + a[12] * v[220] + a[13] * v[248] + a[14] * v[276];
        dv[165] = 0.0 + a[11] * v[193] + a[12] * v[221] + a[13] * v[249] + a[14] * v[277];
        dv[166] = 0.0 + a[11] * v[194] + a[12] * v[222] + a[13] * v[250] + a[14] * v[278];
        dv[192] = 0.0
            + a[15] * v[192]
            + a[16] * v[220]
            + a[17] * v[248]
            + a[18] * v[276]
            + a[19] * v[304];
        dv[193] = 0.0
            + a[15] * v[193]
            + a[16] * v[221]
            + a[17] * v[249]
            + a[18] * v[277]
            + a[20] * v[333];
        dv[194] = 0.0
            + a[15] * v[194]
            + a[16] * v[222]
            + a[17] * v[250]
            + a[18] * v[278]
            + a[21] * v[362];
        dv[220] = 0.0
            + a[22] * v[192]
            + a[23] * v[220]
            + a[24] * v[248]
            + a[25] * v[276]
            + a[26] * v[304];
        dv[221] = 0.0
            + a[22] * v[193]
            + a[23] * v[221]
            + a[24] * v[249]
            + a[25] * v[277]
            + a[27] * v[333];
        dv[222] = 0.0
            + a[22] * v[194]
            + a[23] * v[222]
            + a[24] * v[250]
            + a[25] * v[278]
            + a[28] * v[362];
        dv[248] = 0.0
            + a[29] * v[192]
            + a[30] * v[220]
            + a[31] * v[248]
            + a[32] * v[276]
            + a[33] * v[304];
        dv[249] = 0.0
            + a[29] * v[193]
            + a[30] * v[221]
            + a[31] * v[249]
            + a[32] * v[277]
            + a[34] * v[333];
        dv[250] = 0.0
            + a[29] * v[194]
            + a[30] * v[222]
            + a[31] * v[250]
            + a[32] * v[278]
            + a[35] * v[362];
        dv[276] = 0.0
            + a[36] * v[192]
            + a[37] * v[220]
            + a[38] * v[248]
            + a[39] * v[276]
            + a[40] * v[304];
        dv[277] = 0.0
            + a[36] * v[193]
            + a[37] * v[221]
            + a[38] * v[249]
            + a[39] * v[277]
            + a[41] * v[333];
        dv[278] = 0.0
            + a[36] * v[194]
            + a[37] * v[222]
            + a[38] * v[250]
            + a[39] * v[278]
            + a[42] * v[362];
        dv[304] = 0.0 + b[9] * lp;
        dv[333] = 0.0 + b[10] * lp;
        dv[362] = 0.0 + b[11] * lp;
        dv[385] = 0.0
            + a[43] * v[21]
            + a[44] * v[49]
            + a[45] * v[77]
            + a[46] * v[105]
            + a[47] * v[133]
            + a[48] * v[161];
        dv[386] = 0.0
            + a[43] * v[22]
            + a[44] * v[50]
            + a[45] * v[78]
            + a[46] * v[106]
            + a[47] * v[134]
            + a[48] * v[162];
        dv[387] = 0.0
            + a[43] * v[23]
            + a[44] * v[51]
            + a[45] * v[79]
            + a[46] * v[107]
            + a[47] * v[135]
            + a[48] * v[163];
        dv[388] = 0.0
            + a[43] * v[24]
            + a[44] * v[52]
            + a[45] * v[80]
            + a[46] * v[108]
            + a[47] * v[136]
            + a[48] * v[164]
            + a[49] * v[192]
            + a[50] * v[220]
            + a[51] * v[248]
            + a[52] * v[276]
            + a[53] * v[304];
        dv[389] = 0.0
            + a[43] * v[25]
            + a[44] * v[53]
            + a[45] * v[81]
            + a[46] * v[109]
            + a[47] * v[137]
            + a[48] * v[165]
            + a[49] * v[193]
            + a[50] * v[221]
            + a[51] * v[249]
            + a[52] * v[277]
            + a[54] * v[333];
        dv[390] = 0.0
            + a[43] * v[26]
            + a[44] * v[54]
            + a[45] * v[82]
            + a[46] * v[110]
            + a[47] * v[138]
            + a[48] * v[166]
            + a[49] * v[194]
            + a[50] * v[222]
            + a[51] * v[250]
            + a[52] * v[278]
            + a[55] * v[362];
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
    name: "gate",
    class: ConstraintClass::Convex,
    form: ConstraintForm::Cone(Norm::Inf),
    rows: 4,
    count: 10,
    at: &[
        (2, 0),
        (4, 1),
        (6, 2),
        (8, 3),
        (10, 4),
        (12, 5),
        (14, 6),
        (16, 7),
        (18, 8),
        (20, 9),
    ],
}];
/// Rows of the constraint map.
pub const GATE_ROWS: usize = 4;
/// Nonzeros of the state Jacobian.
pub const GATE_JX_NNZ: usize = 3;
/// Nonzeros of the control Jacobian.
pub const GATE_JU_NNZ: usize = 0;
/// Row of each entry of the state Jacobian.
pub const GATE_JX_ROWS: [usize; 3] = [1, 2, 3];
/// Column of each entry of the state Jacobian.
pub const GATE_JX_COLS: [usize; 3] = [0, 1, 2];
/// Row of each entry of the control Jacobian.
pub const GATE_JU_ROWS: [usize; 0] = [];
/// Column of each entry of the control Jacobian.
pub const GATE_JU_COLS: [usize; 0] = [];
/// Map `c` of constraint `gate` at loop element `i`; false when `i` is out of range.
pub fn constraint_gate(
    x: &[Real; NX],
    u: &[Real; NU],
    p: &Params,
    i: usize,
    c: &mut [Real; GATE_ROWS],
) -> bool {
    let _ = u;
    let elem_gates = match p.gates.get(i) {
        Some(v) => v,
        None => return false,
    };
    let t0: Real = x[0] - elem_gates[0];
    let t1: Real = 10000.0 * t0;
    let t2: Real = x[1] - elem_gates[1];
    let t3: Real = 0.4 * t2;
    let t4: Real = x[2] - elem_gates[2];
    let t5: Real = 0.4 * t4;
    c[0] = 1.0;
    c[1] = t1;
    c[2] = t3;
    c[3] = t5;
    true
}
/// Map of constraint `gate` and its sparse Jacobians; false when `i` is out of range.
#[allow(clippy::too_many_arguments)]
pub fn constraint_gate_jacobian(
    x: &[Real; NX],
    u: &[Real; NU],
    p: &Params,
    i: usize,
    c: &mut [Real; GATE_ROWS],
    jx: &mut [Real; GATE_JX_NNZ],
    ju: &mut [Real; GATE_JU_NNZ],
) -> bool {
    let _ = u;
    let _ = ju;
    let elem_gates = match p.gates.get(i) {
        Some(v) => v,
        None => return false,
    };
    let t0: Real = x[0] - elem_gates[0];
    let t1: Real = 10000.0 * t0;
    let t2: Real = x[1] - elem_gates[1];
    let t3: Real = 0.4 * t2;
    let t4: Real = x[2] - elem_gates[2];
    let t5: Real = 0.4 * t4;
    c[0] = 1.0;
    c[1] = t1;
    c[2] = t3;
    c[3] = t5;
    jx[0] = 10000.0;
    jx[1] = 0.4;
    jx[2] = 0.4;
    true
}
