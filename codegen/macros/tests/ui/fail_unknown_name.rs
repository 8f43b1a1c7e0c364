trajopt::problem! {
    problem demo;
    state p { initial: 0 }
    control a;
    time { final: 1.0 }
    dynamics {
        d/dt p = a + wind;
    }
}

fn main() {}
