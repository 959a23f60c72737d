//! Test helpers shared by the unit tests of this crate.

/// Checks `got` against a reference printed as `printed` (e.g. docs/model.md's "8.65257"): the
/// tolerance is half a unit in the last printed digit, the tightest honest bound for a rounded
/// reference, plus `rel_slack` relative for quantities the method itself computes approximately.
pub fn close_printed(got: f64, printed: &str, what: &str) {
    let want: f64 = printed.parse().expect("reference parses");
    let decimals = printed.split('.').nth(1).map_or(0, str::len) as i32;
    let tol = 0.5 * 10f64.powi(-decimals) * (1.0 + 1e-9);
    assert!((got - want).abs() <= tol, "{what}: got {got}, reference {printed} (±{tol:e})");
}

/// `|got − want| ≤ rel_tol·|want|`, with a message.
pub fn close(got: f64, want: f64, rel_tol: f64, what: &str) {
    assert!((got - want).abs() <= rel_tol * want.abs(), "{what}: got {got}, want {want} (rel tol {rel_tol:e})");
}
