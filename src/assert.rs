//! `assert_ctl!` and `assert_not_ctl!`: CTL assertions for `cargo test`.

use crate::check::{Checker, Options};
use crate::model::Network;
use clocksmith_symbolic::symbolic::{SymbolicChecker, SymbolicOptions};
use std::time::{Duration, Instant};

/// Asserts that a CTL query holds in a network's initial state. On failure
/// it panics with the query, the verdict and the counterexample (or, for a
/// query that should fail, the witness) as a table: what you need to fix
/// the model without rerunning anything.
///
/// The forms, each with an optional message (`format!` arguments) last:
///
/// - `assert_ctl!(net, query)`: a fresh symbolic checker with default
///   options for this one assertion;
/// - `assert_ctl!(net, options = opts, query)`: the same with
///   [`Options`](crate::check::Options) of your own;
/// - `assert_ctl!(&mut checker, query)`: any
///   [`Checker`](crate::check::Checker) you made, shared by several
///   assertions, so that the network is encoded and its reachable set
///   computed once for all of them.
///
/// The query is anything that is `AsRef<str>`: a `&str`, a `String`, a
/// `format!`.
///
/// ```
/// use clocksmith::assert_ctl;
/// use clocksmith::prelude::*;
/// let net = clocksmith::models::fischer(2, 2, false).unwrap();
/// assert_ctl!(net, "A[] not (P(1).cs and P(2).cs)");
/// assert_ctl!(net, "E<> P(1).cs", "process 1 can enter");
/// assert_ctl!(net, options = Options::new().full_space(), "E<> P(2).cs");
///
/// let mut checker = SymbolicChecker::new(&net).unwrap();
/// for i in 1..=2 {
///     assert_ctl!(&mut checker, format!("E<> P({i}).cs"), "process {i} can enter");
/// }
/// ```
///
/// A failing assertion shows the run:
///
/// ```should_panic
/// use clocksmith::assert_ctl;
/// let net = clocksmith::models::fischer(2, 2, true).unwrap();
/// assert_ctl!(net, "A[] not (P(1).cs and P(2).cs)");
/// ```
///
/// In a debug build the engine runs unoptimised, more than ten times
/// slower; when a failing check took long in such a build, the panic
/// message says how to build the engine optimised (see the README).
#[macro_export]
macro_rules! assert_ctl {
    (&mut $checker:expr, $query:expr $(,)?) => {
        $crate::__assert_ctl_with(&mut $checker, $query, true, None)
    };
    (&mut $checker:expr, $query:expr, $($msg:tt)+) => {
        $crate::__assert_ctl_with(&mut $checker, $query, true, Some(format!($($msg)+)))
    };
    ($net:expr, options = $options:expr, $query:expr $(,)?) => {
        $crate::__assert_ctl_options(&$net, $options, $query, true, None)
    };
    ($net:expr, options = $options:expr, $query:expr, $($msg:tt)+) => {
        $crate::__assert_ctl_options(&$net, $options, $query, true, Some(format!($($msg)+)))
    };
    ($net:expr, $query:expr $(,)?) => {
        $crate::__assert_ctl(&$net, $query, true, None)
    };
    ($net:expr, $query:expr, $($msg:tt)+) => {
        $crate::__assert_ctl(&$net, $query, true, Some(format!($($msg)+)))
    };
}

/// Asserts that a CTL query does *not* hold; on failure the panic message
/// shows the witness that it does. The same forms as [`assert_ctl!`].
///
/// ```
/// use clocksmith::assert_not_ctl;
/// let net = clocksmith::models::fischer(2, 2, true).unwrap();
/// assert_not_ctl!(net, "A[] not (P(1).cs and P(2).cs)");
/// let mut checker = clocksmith::prelude::ExplicitChecker::new(&net).unwrap();
/// assert_not_ctl!(&mut checker, "A[] not (P(1).cs and P(2).cs)");
/// ```
#[macro_export]
macro_rules! assert_not_ctl {
    (&mut $checker:expr, $query:expr $(,)?) => {
        $crate::__assert_ctl_with(&mut $checker, $query, false, None)
    };
    (&mut $checker:expr, $query:expr, $($msg:tt)+) => {
        $crate::__assert_ctl_with(&mut $checker, $query, false, Some(format!($($msg)+)))
    };
    ($net:expr, options = $options:expr, $query:expr $(,)?) => {
        $crate::__assert_ctl_options(&$net, $options, $query, false, None)
    };
    ($net:expr, options = $options:expr, $query:expr, $($msg:tt)+) => {
        $crate::__assert_ctl_options(&$net, $options, $query, false, Some(format!($($msg)+)))
    };
    ($net:expr, $query:expr $(,)?) => {
        $crate::__assert_ctl(&$net, $query, false, None)
    };
    ($net:expr, $query:expr, $($msg:tt)+) => {
        $crate::__assert_ctl(&$net, $query, false, Some(format!($($msg)+)))
    };
}

#[doc(hidden)]
#[track_caller]
pub fn __assert_ctl(
    net: &Network,
    query: impl AsRef<str>,
    expected: bool,
    message: Option<String>,
) {
    __assert_ctl_options(net, Options::default(), query, expected, message);
}

#[doc(hidden)]
#[track_caller]
pub fn __assert_ctl_options(
    net: &Network,
    options: Options,
    query: impl AsRef<str>,
    expected: bool,
    message: Option<String>,
) {
    let start = Instant::now();
    match SymbolicChecker::with_options(net, options, SymbolicOptions::default()) {
        Ok(mut checker) => assert_on(&mut checker, query.as_ref(), expected, message, start),
        Err(e) => {
            let context = message.map(|m| format!("{m}\n")).unwrap_or_default();
            let query = query.as_ref();
            panic!(
                "{context}assertion on `{query}` could not be checked: {e}{}",
                slow_build_hint(start.elapsed(), clocksmith_symbolic::optimised_build())
            );
        }
    }
}

#[doc(hidden)]
#[track_caller]
pub fn __assert_ctl_with<C: Checker + ?Sized>(
    checker: &mut C,
    query: impl AsRef<str>,
    expected: bool,
    message: Option<String>,
) {
    assert_on(checker, query.as_ref(), expected, message, Instant::now());
}

#[track_caller]
fn assert_on<C: Checker + ?Sized>(
    checker: &mut C,
    query: &str,
    expected: bool,
    message: Option<String>,
    start: Instant,
) {
    let context = message.map(|m| format!("{m}\n")).unwrap_or_default();
    // A value query has values, not a verdict: asserting it would only
    // test whether its condition is reachable.
    let verdict = match crate::ctl::Formula::parse(checker.network(), query) {
        Ok(f) => checker.check_formula(query, &f),
        Err(e) => Err(e.into()),
    };
    let hint = || slow_build_hint(start.elapsed(), clocksmith_symbolic::optimised_build());
    match verdict {
        Ok(v) if v.holds() == expected => {}
        Ok(v) => {
            let want = if expected { "hold" } else { "fail" };
            panic!(
                "{context}assertion failed: expected `{query}` to {want}\n{v}{}",
                hint()
            );
        }
        Err(e) => panic!(
            "{context}assertion on `{query}` could not be checked: {e}{}",
            hint()
        ),
    }
}

/// A check taking longer than this in an unoptimised engine gets the hint.
const SLOW: Duration = Duration::from_secs(2);

/// For a panic message: how to build the engine optimised, when a check
/// took `elapsed` with an unoptimised engine and that was slow; else "".
fn slow_build_hint(elapsed: Duration, optimised: bool) -> String {
    if optimised || elapsed < SLOW {
        return String::new();
    }
    format!(
        "\nnote: this took {:.1} s with the model checker compiled without optimisations \
         (a debug build), where it runs more than ten times slower. To build it optimised in \
         `cargo test`, add to your Cargo.toml:\n    \
         [profile.dev.package.\"*\"]\n    opt-level = 3\n\
         (or `[profile.dev.package.clocksmith-symbolic]` for the engine alone)",
        elapsed.as_secs_f64()
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_hint_is_for_slow_checks_in_unoptimised_builds_only() {
        let slow = Duration::from_secs(30);
        let hint = slow_build_hint(slow, false);
        assert!(hint.contains("[profile.dev.package.\"*\"]"), "{hint}");
        assert!(hint.contains("opt-level = 3"), "{hint}");
        assert!(hint.contains("30.0 s"), "{hint}");
        assert_eq!(slow_build_hint(slow, true), "");
        assert_eq!(slow_build_hint(Duration::from_millis(10), false), "");
    }
}
