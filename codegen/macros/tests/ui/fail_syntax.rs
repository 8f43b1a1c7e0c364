trajopt::problem! {
    problem demo;
    state p { initial: 0 }
    control a;
    time { final: 1.0 }
    dynamics {
        d/dt p = a * ;
    }
}

fn main() {
    // The stub module keeps this line free of follow-on errors.
    mod check {
        #[allow(unused_imports)]
        use super::demo;
    }
}
