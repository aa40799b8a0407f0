//! Models and helpers shared by the integration tests.

use clocksmith_symbolic::check::{Checker, Options, TraceKind, Verdict};
use clocksmith_symbolic::explicit::ExplicitChecker;
use clocksmith_symbolic::model::{Network, NetworkBuilder};
use clocksmith_symbolic::trace::replay;

/// [`clocksmith_symbolic::models::fischer`], built.
pub(crate) fn fischer(n: i64, k: i64, weak: bool) -> Network {
    clocksmith_symbolic::models::fischer(n, k, weak).expect("Fischer builds")
}

/// A network with a parameter `D` in `1..=3`: `P` waits `D` time units in
/// `A`, then moves to `B` and sets `v = D`.
pub(crate) fn parametric() -> Network {
    let mut b = NetworkBuilder::new();
    b.parameter("D", 1, 3).int("v", 0, 5, 0);
    let p = b.automaton("P");
    p.clock("x");
    p.location("A").initial().invariant("x <= D");
    p.location("B");
    p.edge("A", "B").guard("x >= D").update("v = D");
    b.build().expect("the parametric network builds")
}

/// Checks `query` with a fresh explicit checker (default options).
pub(crate) fn check(net: &Network, query: &str) -> Verdict {
    check_with(net, Options::default(), query)
}

/// Checks `query` with a fresh explicit checker and `options`; the trace,
/// if any, is replayed before it is returned.
pub(crate) fn check_with(net: &Network, options: Options, query: &str) -> Verdict {
    let mut c = ExplicitChecker::with_options(net, options).expect("checker");
    let v = c
        .check(query)
        .unwrap_or_else(|e| panic!("checking `{query}`: {e}"));
    if let Some((_, t)) = &v.trace {
        replay(net, c.caps(), t).unwrap_or_else(|e| {
            panic!(
                "trace of `{query}` does not replay: {e}\n{}",
                t.display(net)
            )
        });
    }
    v
}

/// Whether `query` holds (fresh checker, default options).
pub(crate) fn holds(net: &Network, query: &str) -> bool {
    check(net, query).holds
}

/// The number of reachable states with the model's own caps.
pub(crate) fn states(net: &Network) -> u64 {
    let mut c = ExplicitChecker::new(net).expect("checker");
    let n = c.reachable_states().expect("reachable states");
    u64::try_from(n).expect("fits")
}

/// An explicit checker of the full space (the active-clock reduction
/// off), for tests whose counts are of the semantics itself.
pub(crate) fn full_space(net: &Network) -> ExplicitChecker {
    ExplicitChecker::with_options(net, Options::new().full_space()).expect("checker")
}

/// The trace kind and the trace of a verdict, which must have one.
pub(crate) fn trace_of(v: &Verdict) -> (TraceKind, &clocksmith_symbolic::semantics::Trace) {
    let (k, t) = v.trace.as_ref().expect("a trace");
    (*k, t)
}
