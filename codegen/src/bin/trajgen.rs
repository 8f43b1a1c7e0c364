//! `trajgen`: the generator's command-line tool.
fn main() {}
