//! `assert_ctl!` and `assert_not_ctl!`: CTL assertions for `cargo test`.

use crate::check::Checker;
use crate::model::Network;
use clocksmith_symbolic::symbolic::SymbolicChecker;

/// Asserts that a CTL query holds in a network's initial state, checked by
/// the symbolic engine. On failure it panics with the query, the verdict and
/// the counterexample (or, for a query that should fail, the witness) as a
/// table: what you need to fix the model without rerunning anything.
///
/// ```
/// use clocksmith::assert_ctl;
/// let net = clocksmith::models::fischer(2, 2, false).unwrap();
/// assert_ctl!(net, "A[] not (P(1).cs and P(2).cs)");
/// assert_ctl!(net, "E<> P(1).cs", "process 1 can enter");
/// ```
///
/// A failing assertion shows the run:
///
/// ```should_panic
/// use clocksmith::assert_ctl;
/// let net = clocksmith::models::fischer(2, 2, true).unwrap();
/// assert_ctl!(net, "A[] not (P(1).cs and P(2).cs)");
/// ```
#[macro_export]
macro_rules! assert_ctl {
    ($net:expr, $query:expr $(,)?) => {
        $crate::__assert_ctl(&$net, $query, true, None)
    };
    ($net:expr, $query:expr, $($msg:tt)+) => {
        $crate::__assert_ctl(&$net, $query, true, Some(format!($($msg)+)))
    };
}

/// Asserts that a CTL query does *not* hold; on failure the panic message
/// shows the witness that it does. See [`assert_ctl!`].
///
/// ```
/// use clocksmith::assert_not_ctl;
/// let net = clocksmith::models::fischer(2, 2, true).unwrap();
/// assert_not_ctl!(net, "A[] not (P(1).cs and P(2).cs)");
/// ```
#[macro_export]
macro_rules! assert_not_ctl {
    ($net:expr, $query:expr $(,)?) => {
        $crate::__assert_ctl(&$net, $query, false, None)
    };
    ($net:expr, $query:expr, $($msg:tt)+) => {
        $crate::__assert_ctl(&$net, $query, false, Some(format!($($msg)+)))
    };
}

#[doc(hidden)]
#[track_caller]
pub fn __assert_ctl(net: &Network, query: &str, expected: bool, message: Option<String>) {
    let context = message.map(|m| format!("{m}\n")).unwrap_or_default();
    // A value query has values, not a verdict: asserting it would only
    // test whether its condition is reachable.
    let verdict = match crate::ctl::Formula::parse(net, query) {
        Ok(f) => SymbolicChecker::new(net).and_then(|mut c| c.check_formula(query, &f)),
        Err(e) => Err(e.into()),
    };
    match verdict {
        Ok(v) if v.holds() == expected => {}
        Ok(v) => {
            let want = if expected { "hold" } else { "fail" };
            panic!("{context}assertion failed: expected `{query}` to {want}\n{v}");
        }
        Err(e) => panic!("{context}assertion on `{query}` could not be checked: {e}"),
    }
}
