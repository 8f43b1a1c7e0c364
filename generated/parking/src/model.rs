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
pub const A_NNZ: usize = 8;
/// Nonzeros of `df/du`.
pub const B_NNZ: usize = 2;
/// Row of each entry of `df/dx`.
pub const A_ROWS: [usize; 8] = [0, 0, 1, 1, 2, 4, 4, 4];
/// Column of each entry of `df/dx`.
pub const A_COLS: [usize; 8] = [2, 3, 2, 3, 3, 0, 1, 2];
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
    let t11: Real = p.curb - x[1];
    let t12: Real = Float::max(0.0, t11);
    let t13: Real = t12 * t12;
    let t14: Real = 2.5 * t3;
    let t15: Real = x[1] + t14;
    let t16: Real = p.curb - t15;
    let t17: Real = Float::max(0.0, t16);
    let t18: Real = t17 * t17;
    let t19: Real = t13 + t18;
    let t20: Real = t19 * s;
    f[0] = t2;
    f[1] = t5;
    f[2] = t9;
    f[3] = t10;
    f[4] = t20;
    for elem_obstacles in p.obstacles.iter() {
        let t21: Real = x[0] - elem_obstacles[0];
        let t22: Real = t21 * t21;
        let t23: Real = x[1] - elem_obstacles[1];
        let t24: Real = t23 * t23;
        let t25: Real = t22 + t24;
        let t26: Real = Float::sqrt(t25);
        let t27: Real = 2.0 - t26;
        let t28: Real = Float::max(0.0, t27);
        let t29: Real = t28 * t28;
        let t30: Real = t29 * s;
        f[4] += t30;
    }
    let t31: Real = 2.5 * t0;
    let t32: Real = x[0] + t31;
    for elem_obstacles in p.obstacles.iter() {
        let t33: Real = t32 - elem_obstacles[0];
        let t34: Real = t33 * t33;
        let t35: Real = t15 - elem_obstacles[1];
        let t36: Real = t35 * t35;
        let t37: Real = t34 + t36;
        let t38: Real = Float::sqrt(t37);
        let t39: Real = 2.0 - t38;
        let t40: Real = Float::max(0.0, t39);
        let t41: Real = t40 * t40;
        let t42: Real = t41 * s;
        f[4] += t42;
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
    let t11: Real = p.curb - x[1];
    let t12: Real = Float::max(0.0, t11);
    let t13: Real = t12 * t12;
    let t14: Real = 2.5 * t3;
    let t15: Real = x[1] + t14;
    let t16: Real = p.curb - t15;
    let t17: Real = Float::max(0.0, t16);
    let t18: Real = t17 * t17;
    let t19: Real = t13 + t18;
    let t20: Real = t19 * s;
    let t21: Real = -t5;
    let t22: Real = t0 * s;
    let t23: Real = t3 * s;
    let t24: Real = t6 / 2.5;
    let t25: Real = s * t24;
    let t26: Real = if t11 > 0.0 { 1.0 } else { 0.0 };
    let t27: Real = 2.0 * t12;
    let t28: Real = t26 * t27;
    let t29: Real = -t28;
    let t30: Real = if t16 > 0.0 { 1.0 } else { 0.0 };
    let t31: Real = 2.0 * t17;
    let t32: Real = t30 * t31;
    let t33: Real = t29 - t32;
    let t34: Real = s * t33;
    let t35: Real = 2.5 * t0;
    let t36: Real = t35 * t30;
    let t37: Real = t31 * t36;
    let t38: Real = s * t37;
    let t39: Real = -t38;
    let t40: Real = t6 * t6;
    let t41: Real = 1.0 + t40;
    let t42: Real = x[3] * t41;
    let t43: Real = t42 / 2.5;
    let t44: Real = s * t43;
    f[0] = t2;
    f[1] = t5;
    f[2] = t9;
    f[3] = t10;
    f[4] = t20;
    a[0] = t21;
    a[1] = t22;
    a[2] = t2;
    a[3] = t23;
    a[4] = t25;
    a[5] = 0.0;
    a[6] = t34;
    a[7] = t39;
    b[0] = t44;
    b[1] = s;
    ds[0] = t1;
    ds[1] = t4;
    ds[2] = t8;
    ds[3] = u[0];
    ds[4] = t19;
    for elem_obstacles in p.obstacles.iter() {
        let t45: Real = x[0] - elem_obstacles[0];
        let t46: Real = t45 * t45;
        let t47: Real = x[1] - elem_obstacles[1];
        let t48: Real = t47 * t47;
        let t49: Real = t46 + t48;
        let t50: Real = Float::sqrt(t49);
        let t51: Real = 2.0 - t50;
        let t52: Real = Float::max(0.0, t51);
        let t53: Real = t52 * t52;
        let t54: Real = t53 * s;
        let t55: Real = 2.0 * t45;
        let t56: Real = 0.5 / t50;
        let t57: Real = t55 * t56;
        let t58: Real = if t51 > 0.0 { 1.0 } else { 0.0 };
        let t59: Real = t57 * t58;
        let t60: Real = 2.0 * t52;
        let t61: Real = t59 * t60;
        let t62: Real = s * t61;
        let t63: Real = -t62;
        let t64: Real = 2.0 * t47;
        let t65: Real = t56 * t64;
        let t66: Real = t58 * t65;
        let t67: Real = t60 * t66;
        let t68: Real = s * t67;
        let t69: Real = -t68;
        f[4] += t54;
        a[5] += t63;
        a[6] += t69;
        ds[4] += t53;
    }
    let t70: Real = x[0] + t35;
    for elem_obstacles in p.obstacles.iter() {
        let t71: Real = t70 - elem_obstacles[0];
        let t72: Real = t71 * t71;
        let t73: Real = t15 - elem_obstacles[1];
        let t74: Real = t73 * t73;
        let t75: Real = t72 + t74;
        let t76: Real = Float::sqrt(t75);
        let t77: Real = 2.0 - t76;
        let t78: Real = Float::max(0.0, t77);
        let t79: Real = t78 * t78;
        let t80: Real = t79 * s;
        let t81: Real = 2.0 * t71;
        let t82: Real = 0.5 / t76;
        let t83: Real = t81 * t82;
        let t84: Real = if t77 > 0.0 { 1.0 } else { 0.0 };
        let t85: Real = t83 * t84;
        let t86: Real = 2.0 * t78;
        let t87: Real = t85 * t86;
        let t88: Real = s * t87;
        let t89: Real = -t88;
        let t90: Real = 2.0 * t73;
        let t91: Real = t82 * t90;
        let t92: Real = t84 * t91;
        let t93: Real = t86 * t92;
        let t94: Real = s * t93;
        let t95: Real = -t94;
        let t96: Real = t35 * t90;
        let t97: Real = t14 * t81;
        let t98: Real = t96 - t97;
        let t99: Real = t82 * t98;
        let t100: Real = t84 * t99;
        let t101: Real = t86 * t100;
        let t102: Real = s * t101;
        let t103: Real = -t102;
        f[4] += t80;
        a[5] += t89;
        a[6] += t95;
        a[7] += t103;
        ds[4] += t79;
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
