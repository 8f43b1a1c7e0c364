trajopt::problem! {
    problem demo;
    state p: [2] { initial: 0 }
    control a: [2];
    param center: [2] = [1, 1];
    time { final: 1.0 }
    dynamics {
        d/dt p = a;
    }
    constraint keep_out at all: norm2(p - center) >= 0.5, convex;
    constraint speed at all: sin(a[0]) <= 0.5, convex;
}

fn main() {}
