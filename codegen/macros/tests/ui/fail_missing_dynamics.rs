trajopt::problem! {
    problem demo;
    state p { initial: 0 }
    state v { initial: 0 }
    control a;
    time { final: 1.0 }
    dynamics {
        d/dt p = v;
        d/dt z = a;
    }
}

fn main() {}
