//! Model of `obstacle_field_100`: 7 states, 3 controls, 6 nodes.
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
pub const NX: usize = 7;
/// Control dimension.
pub const NU: usize = 3;
/// Number of nodes.
pub const NODES: usize = 6;
/// Components of `r` in the state vector.
pub const STATE_R: core::ops::Range<usize> = 0..3;
/// Components of `v` in the state vector.
pub const STATE_V: core::ops::Range<usize> = 3..6;
/// Components of `ctcs_path` in the state vector.
pub const STATE_CTCS_PATH: core::ops::Range<usize> = 6..7;
/// Components of `f` in the control vector.
pub const CONTROL_F: core::ops::Range<usize> = 0..3;
/// Runtime parameters: change them without regenerating.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Params {
    /// Runtime parameter `centers`.
    pub centers: [[Real; 3]; 100],
    /// Runtime parameter `radii`.
    pub radii: [Real; 100],
}
impl Params {
    /// The values written in the problem description.
    pub const DEFAULT: Params = Params {
        centers: [
            [-7.7056, 3.3579, 5.8736],
            [-3.482, 6.9724, 10.9092],
            [3.6668, -4.8407, 11.6201],
            [3.2609, 6.0656, 6.4243],
            [-1.2389, -3.8685, 3.6958],
            [0.6196, -1.6581, 8.1266],
            [-1.2552, -3.2357, 2.7471],
            [-1.5525, -4.8002, 2.9083],
            [7.1391, 2.561, 4.4687],
            [1.5211, -1.6137, 10.8552],
            [4.7039, -4.4683, 3.5079],
            [-6.5306, -0.1654, 7.1703],
            [5.5498, 1.1636, 7.6473],
            [-1.9154, -0.1241, 5.9047],
            [1.8523, -2.0095, 0.5207],
            [0.4652, -4.1629, 6.2495],
            [5.5215, -4.4583, 7.0211],
            [6.5811, 11.0031, 10.7165],
            [-8.1534, 10.7295, 0.7718],
            [-5.2413, 4.1238, 6.1047],
            [-11.6914, 2.5036, 6.1521],
            [1.5366, 9.371, 11.0616],
            [10.6109, 6.9054, 7.8488],
            [1.1054, 10.0143, 3.1825],
            [7.5418, -8.7657, 7.5783],
            [6.3849, -10.3749, 7.4784],
            [3.0803, -4.2879, 8.0417],
            [4.0462, -8.9197, 3.7199],
            [-9.9862, 1.3145, 3.1645],
            [3.8297, 9.1485, 4.5832],
            [-4.472, -9.1716, 8.1266],
            [-0.6479, 1.3991, 11.5225],
            [5.8808, 9.348, 2.9816],
            [5.2175, 8.2135, 4.4535],
            [2.5056, -2.1753, 1.6694],
            [11.1236, -6.8034, 1.8068],
            [-9.5765, -5.5872, 11.0162],
            [2.0613, -6.2701, 8.1818],
            [6.9554, -1.8493, 2.6121],
            [1.3028, -1.4845, 3.2672],
            [-3.2332, -10.9658, 11.6017],
            [-9.1087, -0.8205, 2.8903],
            [1.6216, 10.9882, 11.2676],
            [8.4795, -7.9722, 9.8315],
            [5.228, 5.251, 10.2813],
            [-5.3885, 3.0794, 9.0015],
            [3.9111, -4.2836, 2.3569],
            [-0.9148, 1.8499, 7.8821],
            [9.7236, -7.7301, 3.8211],
            [6.5852, 3.6504, 2.8739],
            [6.5169, 6.4858, 1.4013],
            [-5.6956, -2.0092, 0.7409],
            [-5.5037, 10.0591, 7.2617],
            [-1.7385, -0.1695, 7.8296],
            [-1.8962, -4.541, 7.1125],
            [1.2717, 9.2883, 0.6756],
            [8.7544, 1.6673, 6.1069],
            [-4.9136, 4.2919, 4.706],
            [6.6444, 10.7084, 11.9271],
            [-8.6839, -11.4018, 6.1886],
            [-9.1749, -6.3639, 11.9079],
            [-9.3568, 9.9822, 7.6538],
            [-3.4864, 10.412, 11.7252],
            [11.6842, 0.1391, 5.557],
            [3.4619, -7.1873, 6.4218],
            [9.0158, 1.0187, 1.0312],
            [11.9865, 5.6953, 5.4602],
            [-11.7544, -9.3972, 4.3065],
            [6.1428, -7.9025, 1.8352],
            [9.3128, 9.112, 9.032],
            [0.5302, 6.5873, 5.2975],
            [9.8597, -1.663, 9.0844],
            [-9.3069, -8.955, 6.3664],
            [5.8196, -3.9433, 0.6059],
            [-7.4504, -4.3171, 7.0142],
            [-0.984, -10.789, 2.6047],
            [0.2852, 9.2428, 10.359],
            [-2.4097, 0.6187, 1.6214],
            [8.1957, 7.8411, 4.9078],
            [0.4304, 5.9437, 4.1246],
            [9.431, 7.5995, 4.0646],
            [-2.4307, 4.3771, 8.6824],
            [7.8503, -0.8316, 11.5479],
            [5.7867, 0.6902, 6.586],
            [-8.1411, 6.7952, 2.2205],
            [-10.1504, -2.1059, 0.7761],
            [-4.97, -0.7752, 3.7942],
            [3.7835, -7.9941, 9.4361],
            [10.612, -2.8633, 10.541],
            [11.8538, -6.907, 4.7993],
            [8.0434, -0.3376, 11.5676],
            [9.4037, -3.3709, 3.2173],
            [-11.2755, 0.6113, 5.9465],
            [-1.5796, -4.6819, 3.3595],
            [2.3591, -8.3002, 9.207],
            [2.3724, -2.8816, 7.8433],
            [-5.1952, 7.9454, 7.6085],
            [-6.7679, -5.9049, 5.0468],
            [-10.6865, 3.9044, 4.1395],
            [-10.2042, 5.7631, 2.9631],
        ],
        radii: [
            0.4853, 0.3887, 0.7599, 0.7129, 0.4132, 0.3064, 0.5974, 0.7373, 0.7734, 0.4597, 0.6504,
            0.3945, 0.4861, 0.6378, 0.697, 0.3467, 0.5083, 0.6105, 0.4489, 0.3464, 0.6007, 0.3941,
            0.6298, 0.5997, 0.5014, 0.7285, 0.4691, 0.3164, 0.558, 0.4593, 0.7098, 0.6495, 0.6251,
            0.6444, 0.4765, 0.4838, 0.4594, 0.3638, 0.6791, 0.6907, 0.3152, 0.4676, 0.3369, 0.4482,
            0.7898, 0.3398, 0.5747, 0.5493, 0.4781, 0.6722, 0.4061, 0.4409, 0.3888, 0.5662, 0.7879,
            0.4015, 0.4844, 0.5176, 0.5425, 0.3382, 0.3811, 0.67, 0.5792, 0.6927, 0.3082, 0.7689,
            0.5957, 0.5056, 0.6487, 0.7918, 0.4766, 0.5485, 0.6538, 0.5667, 0.4959, 0.7209, 0.3966,
            0.3427, 0.6533, 0.537, 0.7409, 0.5008, 0.7683, 0.4007, 0.6641, 0.6302, 0.5579, 0.6913,
            0.3468, 0.3468, 0.3723, 0.6286, 0.3243, 0.7651, 0.4848, 0.641, 0.6026, 0.3169, 0.6601,
            0.7348,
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
    trust_region_weight: 0.1,
    virtual_control_weight: 1.0,
    virtual_buffer_weight: 1.0,
    cost_weight: 0.01,
    tol_trust_region: 0.001,
    tol_virtual_control: 1e-8,
    tol_virtual_buffer: 0.0001,
    ctcs_tolerance: 1e-10,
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
    upper: 10.0,
    guess: 10.0,
};
/// Bounds of the time-dilation factor `s`.
pub const DILATION_BOUNDS: (Real, Real) = (0.01, 10.0);
/// Lower state bounds (`None`: inactive).
pub const STATE_LOWER: [Option<Real>; NX] = [
    Some(-15.0),
    Some(-15.0),
    Some(0.0),
    Some(-10.0),
    Some(-10.0),
    Some(-10.0),
    None,
];
/// Upper state bounds (`None`: inactive).
pub const STATE_UPPER: [Option<Real>; NX] = [
    Some(15.0),
    Some(15.0),
    Some(15.0),
    Some(10.0),
    Some(10.0),
    Some(10.0),
    None,
];
/// Lower control bounds (`None`: inactive).
pub const CONTROL_LOWER: [Option<Real>; NU] = [Some(-20.0), Some(-20.0), Some(-20.0)];
/// Upper control bounds (`None`: inactive).
pub const CONTROL_UPPER: [Option<Real>; NU] = [Some(20.0), Some(20.0), Some(20.0)];
/// Fixed initial state components (`None`: free).
pub const INITIAL_STATE: [Option<Real>; NX] = [
    Some(-10.0),
    Some(-10.0),
    Some(2.0),
    Some(0.0),
    Some(0.0),
    Some(0.0),
    Some(0.0),
];
/// Fixed final state components (`None`: free).
pub const FINAL_STATE: [Option<Real>; NX] =
    [Some(10.0), Some(10.0), Some(2.0), None, None, None, None];
/// State guess at every node.
pub const STATE_GUESS: [[Real; NX]; NODES] = [
    [-10.0, -10.0, 2.0, 0.0, 0.0, 0.0, 0.0],
    [-6.0, -6.0, 2.0, 0.0, 0.0, 0.0, 0.0],
    [-2.0, -2.0, 2.0, 0.0, 0.0, 0.0, 0.0],
    [2.0, 2.0, 2.0, 0.0, 0.0, 0.0, 0.0],
    [6.0, 6.0, 2.0, 0.0, 0.0, 0.0, 0.0],
    [10.0, 10.0, 2.0, 0.0, 0.0, 0.0, 0.0],
];
/// Control guess at every node.
pub const CONTROL_GUESS: [[Real; NU]; NODES] = [
    [0.0, 0.0, 9.81],
    [0.0, 0.0, 9.81],
    [0.0, 0.0, 9.81],
    [0.0, 0.0, 9.81],
    [0.0, 0.0, 9.81],
    [0.0, 0.0, 9.81],
];
/// Objective: (state component, weight) at the last node.
pub const OBJECTIVE_FINAL_STATE: [(usize, Real); 0] = [];
/// Objective: weight of the final time.
pub const OBJECTIVE_TIME: Real = 1.0;
/// CTCS integral states (each with `y(0) = 0`).
pub const CTCS_STATES: [usize; 1] = [6];
/// Nonzeros of `df/dx`.
pub const A_NNZ: usize = 9;
/// Nonzeros of `df/du`.
pub const B_NNZ: usize = 6;
/// Row of each entry of `df/dx`.
pub const A_ROWS: [usize; 9] = [0, 1, 2, 6, 6, 6, 6, 6, 6];
/// Column of each entry of `df/dx`.
pub const A_COLS: [usize; 9] = [3, 4, 5, 0, 1, 2, 3, 4, 5];
/// Row of each entry of `df/du`.
pub const B_ROWS: [usize; 6] = [3, 4, 5, 6, 6, 6];
/// Column of each entry of `df/du`.
pub const B_COLS: [usize; 6] = [0, 1, 2, 0, 1, 2];
/// The dilated dynamics `f = s * f(x, u, p)` (derivative with respect to normalized time).
pub fn dynamics(x: &[Real; NX], u: &[Real; NU], s: Real, p: &Params, f: &mut [Real; NX]) {
    let t0: Real = x[3] * s;
    let t1: Real = x[4] * s;
    let t2: Real = x[5] * s;
    let t3: Real = u[0] * s;
    let t4: Real = u[1] * s;
    let t5: Real = (-9.81) + u[2];
    let t6: Real = t5 * s;
    let t7: Real = (-20.0) - u[2];
    let t8: Real = Float::max(0.0, t7);
    let t9: Real = t8 * t8;
    let t10: Real = (-20.0) - u[1];
    let t11: Real = Float::max(0.0, t10);
    let t12: Real = t11 * t11;
    let t13: Real = (-20.0) - u[0];
    let t14: Real = Float::max(0.0, t13);
    let t15: Real = t14 * t14;
    let t16: Real = u[2] - 20.0;
    let t17: Real = Float::max(0.0, t16);
    let t18: Real = t17 * t17;
    let t19: Real = u[1] - 20.0;
    let t20: Real = Float::max(0.0, t19);
    let t21: Real = t20 * t20;
    let t22: Real = u[0] - 20.0;
    let t23: Real = Float::max(0.0, t22);
    let t24: Real = t23 * t23;
    let t25: Real = (-10.0) - x[5];
    let t26: Real = Float::max(0.0, t25);
    let t27: Real = t26 * t26;
    let t28: Real = x[5] - 10.0;
    let t29: Real = Float::max(0.0, t28);
    let t30: Real = t29 * t29;
    let t31: Real = (-10.0) - x[4];
    let t32: Real = Float::max(0.0, t31);
    let t33: Real = t32 * t32;
    let t34: Real = x[4] - 10.0;
    let t35: Real = Float::max(0.0, t34);
    let t36: Real = t35 * t35;
    let t37: Real = (-10.0) - x[3];
    let t38: Real = Float::max(0.0, t37);
    let t39: Real = t38 * t38;
    let t40: Real = x[3] - 10.0;
    let t41: Real = Float::max(0.0, t40);
    let t42: Real = t41 * t41;
    let t43: Real = -x[2];
    let t44: Real = Float::max(0.0, t43);
    let t45: Real = t44 * t44;
    let t46: Real = x[2] - 15.0;
    let t47: Real = Float::max(0.0, t46);
    let t48: Real = t47 * t47;
    let t49: Real = (-15.0) - x[1];
    let t50: Real = Float::max(0.0, t49);
    let t51: Real = t50 * t50;
    let t52: Real = x[1] - 15.0;
    let t53: Real = Float::max(0.0, t52);
    let t54: Real = t53 * t53;
    let t55: Real = x[0] - 15.0;
    let t56: Real = Float::max(0.0, t55);
    let t57: Real = t56 * t56;
    let t58: Real = (-15.0) - x[0];
    let t59: Real = Float::max(0.0, t58);
    let t60: Real = t59 * t59;
    let t61: Real = t57 + t60;
    let t62: Real = t54 + t61;
    let t63: Real = t51 + t62;
    let t64: Real = t48 + t63;
    let t65: Real = t45 + t64;
    let t66: Real = t42 + t65;
    let t67: Real = t39 + t66;
    let t68: Real = t36 + t67;
    let t69: Real = t33 + t68;
    let t70: Real = t30 + t69;
    let t71: Real = t27 + t70;
    let t72: Real = t24 + t71;
    let t73: Real = t21 + t72;
    let t74: Real = t18 + t73;
    let t75: Real = t15 + t74;
    let t76: Real = t12 + t75;
    let t77: Real = t9 + t76;
    let t78: Real = t77 * s;
    f[0] = t0;
    f[1] = t1;
    f[2] = t2;
    f[3] = t3;
    f[4] = t4;
    f[5] = t6;
    f[6] = t78;
    for (elem_centers, elem_radii) in p.centers.iter().zip(p.radii.iter()) {
        let t79: Real = x[2] - elem_centers[2];
        let t80: Real = t79 * t79;
        let t81: Real = x[0] - elem_centers[0];
        let t82: Real = t81 * t81;
        let t83: Real = x[1] - elem_centers[1];
        let t84: Real = t83 * t83;
        let t85: Real = t82 + t84;
        let t86: Real = t80 + t85;
        let t87: Real = Float::sqrt(t86);
        let t88: Real = (*elem_radii) - t87;
        let t89: Real = Float::max(0.0, t88);
        let t90: Real = t89 * t89;
        let t91: Real = t90 * s;
        f[6] += t91;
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
    let t0: Real = x[3] * s;
    let t1: Real = x[4] * s;
    let t2: Real = x[5] * s;
    let t3: Real = u[0] * s;
    let t4: Real = u[1] * s;
    let t5: Real = (-9.81) + u[2];
    let t6: Real = t5 * s;
    let t7: Real = (-20.0) - u[2];
    let t8: Real = Float::max(0.0, t7);
    let t9: Real = t8 * t8;
    let t10: Real = (-20.0) - u[1];
    let t11: Real = Float::max(0.0, t10);
    let t12: Real = t11 * t11;
    let t13: Real = (-20.0) - u[0];
    let t14: Real = Float::max(0.0, t13);
    let t15: Real = t14 * t14;
    let t16: Real = u[2] - 20.0;
    let t17: Real = Float::max(0.0, t16);
    let t18: Real = t17 * t17;
    let t19: Real = u[1] - 20.0;
    let t20: Real = Float::max(0.0, t19);
    let t21: Real = t20 * t20;
    let t22: Real = u[0] - 20.0;
    let t23: Real = Float::max(0.0, t22);
    let t24: Real = t23 * t23;
    let t25: Real = (-10.0) - x[5];
    let t26: Real = Float::max(0.0, t25);
    let t27: Real = t26 * t26;
    let t28: Real = x[5] - 10.0;
    let t29: Real = Float::max(0.0, t28);
    let t30: Real = t29 * t29;
    let t31: Real = (-10.0) - x[4];
    let t32: Real = Float::max(0.0, t31);
    let t33: Real = t32 * t32;
    let t34: Real = x[4] - 10.0;
    let t35: Real = Float::max(0.0, t34);
    let t36: Real = t35 * t35;
    let t37: Real = (-10.0) - x[3];
    let t38: Real = Float::max(0.0, t37);
    let t39: Real = t38 * t38;
    let t40: Real = x[3] - 10.0;
    let t41: Real = Float::max(0.0, t40);
    let t42: Real = t41 * t41;
    let t43: Real = -x[2];
    let t44: Real = Float::max(0.0, t43);
    let t45: Real = t44 * t44;
    let t46: Real = x[2] - 15.0;
    let t47: Real = Float::max(0.0, t46);
    let t48: Real = t47 * t47;
    let t49: Real = (-15.0) - x[1];
    let t50: Real = Float::max(0.0, t49);
    let t51: Real = t50 * t50;
    let t52: Real = x[1] - 15.0;
    let t53: Real = Float::max(0.0, t52);
    let t54: Real = t53 * t53;
    let t55: Real = x[0] - 15.0;
    let t56: Real = Float::max(0.0, t55);
    let t57: Real = t56 * t56;
    let t58: Real = (-15.0) - x[0];
    let t59: Real = Float::max(0.0, t58);
    let t60: Real = t59 * t59;
    let t61: Real = t57 + t60;
    let t62: Real = t54 + t61;
    let t63: Real = t51 + t62;
    let t64: Real = t48 + t63;
    let t65: Real = t45 + t64;
    let t66: Real = t42 + t65;
    let t67: Real = t39 + t66;
    let t68: Real = t36 + t67;
    let t69: Real = t33 + t68;
    let t70: Real = t30 + t69;
    let t71: Real = t27 + t70;
    let t72: Real = t24 + t71;
    let t73: Real = t21 + t72;
    let t74: Real = t18 + t73;
    let t75: Real = t15 + t74;
    let t76: Real = t12 + t75;
    let t77: Real = t9 + t76;
    let t78: Real = t77 * s;
    let t79: Real = if t55 > 0.0 { 1.0 } else { 0.0 };
    let t80: Real = 2.0 * t56;
    let t81: Real = t79 * t80;
    let t82: Real = if t58 > 0.0 { 1.0 } else { 0.0 };
    let t83: Real = 2.0 * t59;
    let t84: Real = t82 * t83;
    let t85: Real = t81 - t84;
    let t86: Real = s * t85;
    let t87: Real = if t52 > 0.0 { 1.0 } else { 0.0 };
    let t88: Real = 2.0 * t53;
    let t89: Real = t87 * t88;
    let t90: Real = if t49 > 0.0 { 1.0 } else { 0.0 };
    let t91: Real = 2.0 * t50;
    let t92: Real = t90 * t91;
    let t93: Real = t89 - t92;
    let t94: Real = s * t93;
    let t95: Real = if t46 > 0.0 { 1.0 } else { 0.0 };
    let t96: Real = 2.0 * t47;
    let t97: Real = t95 * t96;
    let t98: Real = if t43 > 0.0 { 1.0 } else { 0.0 };
    let t99: Real = 2.0 * t44;
    let t100: Real = t98 * t99;
    let t101: Real = t97 - t100;
    let t102: Real = s * t101;
    let t103: Real = if t40 > 0.0 { 1.0 } else { 0.0 };
    let t104: Real = 2.0 * t41;
    let t105: Real = t103 * t104;
    let t106: Real = if t37 > 0.0 { 1.0 } else { 0.0 };
    let t107: Real = 2.0 * t38;
    let t108: Real = t106 * t107;
    let t109: Real = t105 - t108;
    let t110: Real = s * t109;
    let t111: Real = if t34 > 0.0 { 1.0 } else { 0.0 };
    let t112: Real = 2.0 * t35;
    let t113: Real = t111 * t112;
    let t114: Real = if t31 > 0.0 { 1.0 } else { 0.0 };
    let t115: Real = 2.0 * t32;
    let t116: Real = t114 * t115;
    let t117: Real = t113 - t116;
    let t118: Real = s * t117;
    let t119: Real = if t28 > 0.0 { 1.0 } else { 0.0 };
    let t120: Real = 2.0 * t29;
    let t121: Real = t119 * t120;
    let t122: Real = if t25 > 0.0 { 1.0 } else { 0.0 };
    let t123: Real = 2.0 * t26;
    let t124: Real = t122 * t123;
    let t125: Real = t121 - t124;
    let t126: Real = s * t125;
    let t127: Real = if t22 > 0.0 { 1.0 } else { 0.0 };
    let t128: Real = 2.0 * t23;
    let t129: Real = t127 * t128;
    let t130: Real = if t13 > 0.0 { 1.0 } else { 0.0 };
    let t131: Real = 2.0 * t14;
    let t132: Real = t130 * t131;
    let t133: Real = t129 - t132;
    let t134: Real = s * t133;
    let t135: Real = if t19 > 0.0 { 1.0 } else { 0.0 };
    let t136: Real = 2.0 * t20;
    let t137: Real = t135 * t136;
    let t138: Real = if t10 > 0.0 { 1.0 } else { 0.0 };
    let t139: Real = 2.0 * t11;
    let t140: Real = t138 * t139;
    let t141: Real = t137 - t140;
    let t142: Real = s * t141;
    let t143: Real = if t16 > 0.0 { 1.0 } else { 0.0 };
    let t144: Real = 2.0 * t17;
    let t145: Real = t143 * t144;
    let t146: Real = if t7 > 0.0 { 1.0 } else { 0.0 };
    let t147: Real = 2.0 * t8;
    let t148: Real = t146 * t147;
    let t149: Real = t145 - t148;
    let t150: Real = s * t149;
    f[0] = t0;
    f[1] = t1;
    f[2] = t2;
    f[3] = t3;
    f[4] = t4;
    f[5] = t6;
    f[6] = t78;
    a[0] = s;
    a[1] = s;
    a[2] = s;
    a[3] = t86;
    a[4] = t94;
    a[5] = t102;
    a[6] = t110;
    a[7] = t118;
    a[8] = t126;
    b[0] = s;
    b[1] = s;
    b[2] = s;
    b[3] = t134;
    b[4] = t142;
    b[5] = t150;
    ds[0] = x[3];
    ds[1] = x[4];
    ds[2] = x[5];
    ds[3] = u[0];
    ds[4] = u[1];
    ds[5] = t5;
    ds[6] = t77;
    for (elem_centers, elem_radii) in p.centers.iter().zip(p.radii.iter()) {
        let t151: Real = x[2] - elem_centers[2];
        let t152: Real = t151 * t151;
        let t153: Real = x[0] - elem_centers[0];
        let t154: Real = t153 * t153;
        let t155: Real = x[1] - elem_centers[1];
        let t156: Real = t155 * t155;
        let t157: Real = t154 + t156;
        let t158: Real = t152 + t157;
        let t159: Real = Float::sqrt(t158);
        let t160: Real = (*elem_radii) - t159;
        let t161: Real = Float::max(0.0, t160);
        let t162: Real = t161 * t161;
        let t163: Real = t162 * s;
        let t164: Real = 2.0 * t153;
        let t165: Real = 0.5 / t159;
        let t166: Real = t164 * t165;
        let t167: Real = if t160 > 0.0 { 1.0 } else { 0.0 };
        let t168: Real = t166 * t167;
        let t169: Real = 2.0 * t161;
        let t170: Real = t168 * t169;
        let t171: Real = s * t170;
        let t172: Real = -t171;
        let t173: Real = 2.0 * t155;
        let t174: Real = t165 * t173;
        let t175: Real = t167 * t174;
        let t176: Real = t169 * t175;
        let t177: Real = s * t176;
        let t178: Real = -t177;
        let t179: Real = 2.0 * t151;
        let t180: Real = t165 * t179;
        let t181: Real = t167 * t180;
        let t182: Real = t169 * t181;
        let t183: Real = s * t182;
        let t184: Real = -t183;
        f[6] += t163;
        a[3] += t172;
        a[4] += t178;
        a[5] += t184;
        ds[6] += t162;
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
    dv[4] = 0.0 + a[0] * v[49];
    dv[8] = 0.0 + a[0] * v[53];
    dv[14] = ds[0] + a[0] * v[59];
    dv[15] = f[1];
    dv[20] = 0.0 + a[1] * v[65];
    dv[24] = 0.0 + a[1] * v[69];
    dv[29] = ds[1] + a[1] * v[74];
    dv[30] = f[2];
    dv[36] = 0.0 + a[2] * v[81];
    dv[40] = 0.0 + a[2] * v[85];
    dv[44] = ds[2] + a[2] * v[89];
    dv[45] = f[3];
    dv[53] = 0.0 + b[0] * lm;
    dv[59] = ds[3];
    dv[60] = f[4];
    dv[69] = 0.0 + b[1] * lm;
    dv[74] = ds[4];
    dv[75] = f[5];
    dv[85] = 0.0 + b[2] * lm;
    dv[89] = ds[5];
    dv[90] = f[6];
    dv[91] = 0.0 + a[3] * v[1];
    dv[92] = 0.0 + a[4] * v[17];
    dv[93] = 0.0 + a[5] * v[33];
    dv[94] = 0.0 + a[3] * v[4] + a[6] * v[49];
    dv[95] = 0.0 + a[4] * v[20] + a[7] * v[65];
    dv[96] = 0.0 + a[5] * v[36] + a[8] * v[81];
    dv[98] = 0.0 + a[3] * v[8] + a[6] * v[53] + b[3] * lm;
    dv[99] = 0.0 + a[4] * v[24] + a[7] * v[69] + b[4] * lm;
    dv[100] = 0.0 + a[5] * v[40] + a[8] * v[85] + b[5] * lm;
    dv[104] = ds[6]
        + a[3] * v[14]
        + a[4] * v[29]
        + a[5] * v[44]
        + a[6] * v[59]
        + a[7] * v[74]
        + a[8] * v[89];
    if foh {
        dv[11] = 0.0 + a[0] * v[56];
        dv[27] = 0.0 + a[1] * v[72];
        dv[43] = 0.0 + a[2] * v[88];
        dv[56] = 0.0 + b[0] * lp;
        dv[72] = 0.0 + b[1] * lp;
        dv[88] = 0.0 + b[2] * lp;
        dv[101] = 0.0 + a[3] * v[11] + a[6] * v[56] + b[3] * lp;
        dv[102] = 0.0 + a[4] * v[27] + a[7] * v[72] + b[4] * lp;
        dv[103] = 0.0 + a[5] * v[43] + a[8] * v[88] + b[5] * lp;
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
