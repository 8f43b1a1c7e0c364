//! The generated straight-line variational product of every SCvx crate
//! against the runtime's generic loop over the sparsity tables: one RK4
//! interval integrated with each gives the same bits in every entry of
//! `[x | Phi | Bm | Bp | S]`, under first- and zero-order hold, at random
//! points and at points full of exact zeros (signed zeros included).

use solver_core::discretize::{Dynamics, Hold, Structure, integrate};

/// The generated model with only its evaluation: the product is the
/// trait's default, the generic loop.
struct Generic<'a, D>(&'a D);

impl<D: Dynamics<f64>> Dynamics<f64> for Generic<'_, D> {
    fn eval(
        &self,
        x: &[f64],
        u: &[f64],
        s: f64,
        f: &mut [f64],
        a: &mut [f64],
        b: &mut [f64],
        ds: &mut [f64],
    ) -> bool {
        self.0.eval(x, u, s, f, a, b, ds)
    }
}

/// A deterministic sequence in `[-1, 1)`.
struct Lcg(u64);

impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 52) as f64 - 1.0
    }
}

/// Integrates one interval with `d` and with its generic form; panics on
/// the first entry whose bits differ. Returns false when the model cannot
/// be integrated at this point (both must then fail alike).
#[allow(clippy::too_many_arguments)]
fn same_bits<D: Dynamics<f64>>(
    name: &str,
    st: &Structure<'_>,
    d: &D,
    hold: Hold,
    x0: &[f64],
    u0: &[f64],
    u1: &[f64],
    s: f64,
) -> bool {
    let run = |dd: &dyn Fn(&mut [f64], &mut [f64]) -> bool| {
        let mut scratch = vec![0.0; st.scratch_len()];
        let mut out = vec![f64::NAN; st.result_len()];
        let ok = dd(&mut scratch, &mut out);
        (ok, out)
    };
    let (ok_e, emitted) =
        run(&|sc, out| integrate(st, d, hold, 3, 0.05, x0, u0, u1, s, sc, out).is_ok());
    let (ok_g, generic) =
        run(&|sc, out| integrate(st, &Generic(d), hold, 3, 0.05, x0, u0, u1, s, sc, out).is_ok());
    assert_eq!(ok_e, ok_g, "{name} {hold:?}: one product failed");
    if !ok_e {
        return false;
    }
    for (i, (e, g)) in emitted.iter().zip(&generic).enumerate() {
        assert_eq!(
            e.to_bits(),
            g.to_bits(),
            "{name} {hold:?} entry {i} (row {}, column {}): {e:e} vs {g:e}",
            i / st.width(),
            i % st.width()
        );
    }
    true
}

macro_rules! check_crate {
    ($name:literal, $krate:ident, $count:ident) => {{
        use $krate::model::{self, NU, NX};
        let st = Structure {
            nx: NX,
            nu: NU,
            a_rows: &model::A_ROWS,
            a_cols: &model::A_COLS,
            b_rows: &model::B_ROWS,
            b_cols: &model::B_COLS,
        };
        let p = model::Params::DEFAULT;
        let eval = $krate::solver::Eval(&p);
        let mut rng = Lcg(0x5eed ^ NX as u64);
        let mut integrated = 0;
        for trial in 0..8 {
            let scale = |r: &mut Lcg, k: usize, lo: Option<f64>, hi: Option<f64>, guess: f64| {
                let v = r.next();
                match trial {
                    // exact zeros of either sign
                    0 => {
                        if k % 2 == 0 {
                            0.0
                        } else {
                            -0.0
                        }
                    }
                    // the guess, with some components zeroed
                    1 => {
                        if v < 0.0 {
                            0.0
                        } else {
                            guess
                        }
                    }
                    _ => match (lo, hi) {
                        (Some(l), Some(h)) => l + (h - l) * (0.5 + 0.5 * v),
                        _ => guess + v * (1.0 + guess.abs()),
                    },
                }
            };
            let node = (trial * 5) % model::NODES;
            let x0: Vec<f64> = (0..NX)
                .map(|i| {
                    scale(
                        &mut rng,
                        i,
                        model::STATE_LOWER[i],
                        model::STATE_UPPER[i],
                        model::STATE_GUESS[node][i],
                    )
                })
                .collect();
            let control = |r: &mut Lcg, n: usize| -> Vec<f64> {
                (0..NU)
                    .map(|j| {
                        scale(
                            r,
                            j,
                            model::CONTROL_LOWER[j],
                            model::CONTROL_UPPER[j],
                            model::CONTROL_GUESS[n][j],
                        )
                    })
                    .collect()
            };
            let u0 = control(&mut rng, node);
            let u1 = control(&mut rng, (node + 1) % model::NODES);
            let s = if trial == 0 {
                1.0
            } else {
                0.5 + 2.0 * (1.0 + rng.next())
            };
            for hold in [Hold::Foh, Hold::Zoh] {
                if same_bits($name, &st, &eval, hold, &x0, &u0, &u1, s) {
                    integrated += 1;
                }
            }
        }
        assert!(
            integrated >= 8,
            "{}: only {integrated} points integrated",
            $name
        );
        $count += 1;
    }};
}

#[test]
fn the_emitted_product_matches_the_generic_loop_bit_for_bit() {
    let mut count = 0;
    host_tests::for_each_problem!(check_crate, count);
    assert_eq!(count, host_tests::registry::PROBLEM_NAMES.len());
}
