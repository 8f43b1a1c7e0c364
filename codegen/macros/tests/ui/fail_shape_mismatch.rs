trajopt::problem! {
    problem demo;
    state p: [2] { initial: 0 }
    control a: [3];
    time { final: 1.0 }
    dynamics {
        d/dt p = a;
    }
}

fn main() {}
