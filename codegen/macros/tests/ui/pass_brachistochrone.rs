// The macro expansion of the brachistochrone agrees with the crate that
// `trajgen generate` wrote from the same text.

trajopt::problem! {
    // Brachistochrone: the fastest slide between two points under gravity.
    // Analytic minimum (cycloid) for these data: tf = 1.801295 s.
    problem brachistochrone_inline;

    settings {
        nodes: 20,
        discretization: foh,
    }

    const g = 9.81;
    const theta_max = 100.5 * pi / 180;

    state p: [2] {
        bounds: 0 ..= 10,
        initial: [0, 10],
        final: [10, 5],
    }
    state v {
        bounds: 0 ..= 10,
        initial: 0,
        final: free,
    }

    control theta {
        bounds: 0 ..= theta_max,
        guess: keyframes { 0: 5 * pi / 180, N - 1: theta_max },
    }

    time {
        final: minimize,
        bounds: 0 ..= 2,
        guess: 2,
    }

    dynamics {
        d/dt p = [v * sin(theta), -v * cos(theta)];
        d/dt v = g * cos(theta);
    }
}

fn main() {
    use brachistochrone::model as file;
    use brachistochrone_inline as inline;
    let x = [1.0, 8.0, 3.0];
    let u = [0.7];
    let s = 1.8;
    let (mut f1, mut a1, mut b1, mut d1) = ([0.0; 3], [0.0; inline::A_NNZ], [0.0; inline::B_NNZ], [0.0; 3]);
    let (mut f2, mut a2, mut b2, mut d2) = ([0.0; 3], [0.0; file::A_NNZ], [0.0; file::B_NNZ], [0.0; 3]);
    inline::dynamics_jacobians(&x, &u, s, &inline::Params::DEFAULT, &mut f1, &mut a1, &mut b1, &mut d1);
    file::dynamics_jacobians(&x, &u, s, &file::Params::DEFAULT, &mut f2, &mut a2, &mut b2, &mut d2);
    assert_eq!((f1, d1), (f2, d2));
    assert_eq!(a1.as_slice(), a2.as_slice());
    assert_eq!(b1.as_slice(), b2.as_slice());
    assert_eq!(inline::A_ROWS, file::A_ROWS);
    assert_eq!(inline::STATE_GUESS, file::STATE_GUESS);
}
