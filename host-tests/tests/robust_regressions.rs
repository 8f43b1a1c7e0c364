//! Findings of the fuzz campaign (`robust_fuzz.rs`), kept as regression
//! tests: each input once aborted the process or exhausted memory.

use codegen::problem::parse_str;

/// Parses `text`, expecting one located error whose message contains
/// `needle`.
fn rejected(text: &str, needle: &str) {
    let e = match parse_str(text, "regression.traj") {
        Ok(_) => panic!("accepted:\n{text}"),
        Err(e) => e,
    };
    assert!(
        e.rendered.contains(needle) && e.rendered.starts_with("regression.traj:"),
        "unexpected message:\n{}",
        e.rendered
    );
}

const HEAD: &str = "problem big;\n";
const TAIL: &str = "
control u { bounds: -1 ..= 1 }
time { final: 1.0 }
dynamics { d/dt x = u; }
minimize integral(u^2);
";

/// `state p: [4294967296]` in the brachistochrone (a token replaced by
/// the fuzzer) asked for 64 GiB for the bounds of one state.
#[test]
fn huge_state_shape_is_an_error() {
    rejected(
        &format!("{HEAD}state p: [4294967296];\nstate x;\n{TAIL}"),
        "a shape of more than 100000 elements is not supported",
    );
}

/// Matrix and array shapes whose element count overflows `usize`.
#[test]
fn overflowing_shapes_are_errors() {
    for shape in [
        "[4294967296, 4294967296]",
        "[[18446744073709551615]; 2]",
        "[1000, 1000]",
    ] {
        rejected(
            &format!("{HEAD}param m: {shape} = 0;\nstate x;\n{TAIL}"),
            "a shape of more than 100000 elements",
        );
    }
}

/// `eye(n)` and `zeros(n)` with sizes up to 1e9 (the index limit) built
/// the whole matrix.
#[test]
fn huge_constant_functions_are_errors() {
    for call in ["eye(100000)", "zeros(999999999)", "ones(100001)"] {
        rejected(
            &format!("{HEAD}const big = {call};\nstate x;\n{TAIL}"),
            "elements is not supported",
        );
    }
}

/// Nodes times per-node elements above the limit (guesses and bounds are
/// stored per node).
#[test]
fn too_many_node_values_are_an_error() {
    rejected(
        &format!("{HEAD}settings {{ nodes: 9999999 }}\nstate x;\nstate y: [10];\n{TAIL}"),
        "exceed 1000000 values",
    );
}

/// The largest accepted sizes pass the size checks: 1000 nodes of 1000
/// elements (`x`, `u` and a vector of 998), a constant of 100000 elements.
#[test]
fn sizes_at_the_limits_are_accepted() {
    let text = format!(
        "{HEAD}settings {{ nodes: 1000 }}\nconst big = zeros(100000);\nstate x;\nstate p: [998] {{ initial: 0 }}\n{}",
        TAIL.replace("d/dt x = u;", "d/dt x = u; d/dt p = zeros(998);")
    );
    if let Err(e) = parse_str(&text, "regression.traj") {
        panic!("{e}");
    }
}

/// `tan(-1e309 * pi / 180)` in the powered-descent glide slope (a number
/// replaced by the fuzzer) folded to NaN, and the emitter panicked on the
/// NaN literal; a constant that is not finite is now a located error.
#[test]
fn non_finite_constants_are_errors() {
    for expr in ["tan(-1e309 * pi / 180)", "1e309", "-1e309"] {
        rejected(
            &format!("{HEAD}const c = {expr};\nstate x;\n{TAIL}"),
            "evaluates to NaN or infinity",
        );
    }
    // inside a constraint, at the offending subexpression
    let text = format!(
        "{HEAD}state x;\n{}constraint slope at all: x <= tan(-1e309 * pi / 180);\n",
        TAIL
    );
    rejected(&text, "evaluates to NaN or infinity");
}
