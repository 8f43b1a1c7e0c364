//! Macro front door: expansions that compile and run, and errors reported
//! at their spans (`.stderr` snapshots; `TRYBUILD=overwrite` rewrites them).

#[test]
fn ui() {
    let t = trybuild::TestCases::new();
    t.pass("tests/ui/pass_*.rs");
    t.compile_fail("tests/ui/fail_*.rs");
}
