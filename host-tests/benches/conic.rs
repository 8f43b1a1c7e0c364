//! Conic solver benchmark: our solver against Clarabel on the same instances.
fn main() {}
