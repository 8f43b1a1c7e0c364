//! Forward-mode dual numbers carrying up to [`WIDTH`] directional
//! derivatives at once, so one interpreter pass gives a whole Jacobian
//! block (wider Jacobians take several passes).

use std::ops::{Add, Div, Mul, Neg, Sub};

use codegen::problem::dag::Func;
use codegen::problem::interp::Scalar;

/// Directions carried by one [`MultiDual`].
pub const WIDTH: usize = 24;

/// `re + sum_k d[k] eps_k` with `eps_j eps_k = 0`.
#[derive(Clone, Copy, Debug)]
pub struct MultiDual {
    /// Value.
    pub re: f64,
    /// Derivatives along the seeded directions.
    pub d: [f64; WIDTH],
}

impl MultiDual {
    /// A constant.
    pub fn constant(re: f64) -> Self {
        MultiDual {
            re,
            d: [0.0; WIDTH],
        }
    }
    /// A variable seeded along direction `k` (none when `k >= WIDTH`).
    pub fn variable(re: f64, k: usize) -> Self {
        let mut v = Self::constant(re);
        if let Some(e) = v.d.get_mut(k) {
            *e = 1.0;
        }
        v
    }
    /// `f(re)` with derivative `df = f'(re)` (chain rule).
    fn chain(self, f: f64, df: f64) -> Self {
        let mut d = self.d;
        d.iter_mut().for_each(|e| *e *= df);
        MultiDual { re: f, d }
    }
}

impl Add for MultiDual {
    type Output = Self;
    fn add(self, o: Self) -> Self {
        let mut d = self.d;
        d.iter_mut().zip(o.d).for_each(|(a, b)| *a += b);
        MultiDual {
            re: self.re + o.re,
            d,
        }
    }
}

impl Sub for MultiDual {
    type Output = Self;
    fn sub(self, o: Self) -> Self {
        let mut d = self.d;
        d.iter_mut().zip(o.d).for_each(|(a, b)| *a -= b);
        MultiDual {
            re: self.re - o.re,
            d,
        }
    }
}

impl Mul for MultiDual {
    type Output = Self;
    fn mul(self, o: Self) -> Self {
        let mut d = [0.0; WIDTH];
        for (k, e) in d.iter_mut().enumerate() {
            *e = self.d[k] * o.re + self.re * o.d[k];
        }
        MultiDual {
            re: self.re * o.re,
            d,
        }
    }
}

impl Div for MultiDual {
    type Output = Self;
    fn div(self, o: Self) -> Self {
        let inv = 1.0 / o.re;
        let q = self.re * inv;
        let mut d = [0.0; WIDTH];
        for (k, e) in d.iter_mut().enumerate() {
            *e = (self.d[k] - q * o.d[k]) * inv;
        }
        MultiDual { re: q, d }
    }
}

impl Neg for MultiDual {
    type Output = Self;
    fn neg(self) -> Self {
        self.chain(-self.re, -1.0)
    }
}

impl Scalar for MultiDual {
    fn from_f64(v: f64) -> Self {
        Self::constant(v)
    }
    fn re(&self) -> f64 {
        self.re
    }
    fn powi(&self, k: i32) -> Self {
        let x = self.re;
        let df = if k == 0 {
            0.0
        } else {
            f64::from(k) * x.powi(k - 1)
        };
        self.chain(x.powi(k), df)
    }
    fn powf(&self, e: &Self) -> Self {
        // x^e = exp(e ln x); with a constant exponent the derivative is
        // e x^(e - 1), also where x = 0
        if e.d.iter().all(|v| *v == 0.0) {
            let x = self.re;
            self.chain(x.powf(e.re), e.re * x.powf(e.re - 1.0))
        } else {
            let l = self.func(Func::Ln);
            (l * *e).func(Func::Exp)
        }
    }
    fn func(&self, f: Func) -> Self {
        let x = self.re;
        match f {
            Func::Sin => self.chain(x.sin(), x.cos()),
            Func::Cos => self.chain(x.cos(), -x.sin()),
            Func::Tan => {
                let t = x.tan();
                self.chain(t, 1.0 + t * t)
            }
            Func::Asin => self.chain(x.asin(), 1.0 / (1.0 - x * x).sqrt()),
            Func::Acos => self.chain(x.acos(), -1.0 / (1.0 - x * x).sqrt()),
            Func::Atan => self.chain(x.atan(), 1.0 / (1.0 + x * x)),
            Func::Sqrt => {
                let r = x.sqrt();
                self.chain(r, 0.5 / r)
            }
            Func::Exp => {
                let e = x.exp();
                self.chain(e, e)
            }
            Func::Ln => self.chain(x.ln(), 1.0 / x),
            Func::Abs => {
                if x < 0.0 {
                    -*self
                } else {
                    *self
                }
            }
            Func::Sign => Self::constant(if x > 0.0 {
                1.0
            } else if x < 0.0 {
                -1.0
            } else {
                0.0
            }),
            Func::Step => Self::constant(if x > 0.0 { 1.0 } else { 0.0 }),
        }
    }
    fn atan2(&self, x: &Self) -> Self {
        // d atan2(y, x) = (x dy - y dx) / (x^2 + y^2)
        let (y0, x0) = (self.re, x.re);
        let r2 = x0 * x0 + y0 * y0;
        let mut d = [0.0; WIDTH];
        for (k, e) in d.iter_mut().enumerate() {
            *e = (x0 * self.d[k] - y0 * x.d[k]) / r2;
        }
        MultiDual {
            re: y0.atan2(x0),
            d,
        }
    }
}
