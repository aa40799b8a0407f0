//! Goal-directed checks (`Options::goal_directed`, `GoalSearch`): `E<> p`
//! and `A[] p` at the top of a query answered by a search for the target.
//! Each test shows which side answered (`Stats::direction`) and that the
//! verdict, the trace and any model error are those of the full check.

use clocksmith_symbolic::check::{CheckError, Checker, Direction, Limit, Options, Verdict};
use clocksmith_symbolic::explicit::ExplicitChecker;
use clocksmith_symbolic::model::{Network, NetworkBuilder};
use clocksmith_symbolic::symbolic::{GoalSearch, Reachability, SymbolicChecker, SymbolicOptions};
use std::sync::atomic::AtomicBool;
use std::sync::Arc;

const SEARCHES: [GoalSearch; 4] = [
    GoalSearch::Forward,
    GoalSearch::Backward,
    GoalSearch::Interleaved,
    GoalSearch::Auto,
];

/// `P` counts `n` up from 0, one step at a time, while `n < last`; `n`
/// ranges over `0..=8`, so `last = 9` makes the step from 8 a model error
/// (an update out of range) eight steps from the start. `Q` has an update
/// out of range too, in a location it never reaches (a fault enabled only
/// in unreachable states), unless `only_p`.
fn counter_with(last: i64, only_p: bool) -> Network {
    let mut b = NetworkBuilder::new();
    b.int("n", 0, 8, 0);
    let p = b.automaton("P");
    p.location("L").initial();
    p.edge("L", "L")
        .guard(format!("n < {last}").as_str())
        .update("n = n + 1");
    if only_p {
        return b.build().expect("the counter builds");
    }
    let q = b.automaton("Q");
    q.location("Idle").initial();
    q.location("Broken");
    q.edge("Idle", "Broken").guard("n > 8");
    q.edge("Broken", "Broken").update("n = n + 20");
    b.build().expect("the counter builds")
}

fn counter(last: i64) -> Network {
    counter_with(last, false)
}

/// The full check: every verdict inside the whole reachable set.
fn full(net: &Network, options: Options) -> SymbolicChecker {
    SymbolicChecker::with_options(net, options.goal_directed(false), SymbolicOptions::new())
        .expect("checker")
}

fn goal(net: &Network, options: Options, search: GoalSearch) -> SymbolicChecker {
    let symbolic = SymbolicOptions::new().goal(search);
    SymbolicChecker::with_options(net, options.goal_directed(true), symbolic).expect("checker")
}

/// `query` by the full check and by each goal-directed search (fresh
/// checkers): the same verdict and trace, or the same error; the verdicts
/// the explicit checker's too. Returns the goal-directed answers.
fn same_answers(net: &Network, query: &str) -> Vec<Result<Verdict, CheckError>> {
    let want = full(net, Options::new()).check(query);
    let explicit = ExplicitChecker::new(net).expect("checker").check(query);
    match (&want, &explicit) {
        (Ok(a), Ok(b)) => assert_eq!(a.holds, b.holds, "{query}: symbolic and explicit"),
        (Err(a), Err(b)) => assert_eq!(a.to_string(), b.to_string(), "{query}"),
        (a, b) => panic!("{query}: symbolic {a:?}, explicit {b:?}"),
    }
    SEARCHES
        .iter()
        .map(|&search| {
            let got = goal(net, Options::new(), search).check(query);
            match (&got, &want) {
                (Ok(g), Ok(w)) => {
                    assert_eq!(g.holds, w.holds, "{query} by {search:?}");
                    assert_eq!(g.trace, w.trace, "trace of {query} by {search:?}");
                }
                (Err(CheckError::Fault(g)), Err(CheckError::Fault(w))) => {
                    assert_eq!(g, w, "model error of {query} by {search:?}")
                }
                (g, w) => panic!("{query} by {search:?}: {g:?}, the full check {w:?}"),
            }
            got
        })
        .collect()
}

/// Each search answers from its own side; the fault enabled only in
/// unreachable states does not stop it. Forward, `E<> n == 2` takes fewer
/// iterations than the full check's nine layers.
#[test]
fn answers_without_the_reachable_set() {
    let net = counter(8);
    for query in [
        "E<> n == 2",
        "A[] n != 2",
        "not E<> n == 2",
        "not A[] n != 2",
        "A[] n <= 8",
        "E<> P.L && n == 9",
    ] {
        let answers = same_answers(&net, query);
        let directions: Vec<_> = answers
            .iter()
            .map(|a| a.as_ref().ok().and_then(|v| v.stats.direction))
            .collect();
        assert_eq!(directions[0], Some(Direction::Forward), "{query}");
        assert_eq!(directions[1], Some(Direction::Backward), "{query}");
        assert!(directions[2].is_some(), "{query}");
        assert!(directions[3].is_some(), "{query}");
    }
    // Without `Q`, no fault to rule out by a second search.
    let net = counter_with(8, true);
    let full_iterations = full(&net, Options::new())
        .check("E<> n == 2")
        .expect("verdict")
        .stats
        .iterations;
    let forward = goal(&net, Options::new(), GoalSearch::Forward)
        .check("E<> n == 2")
        .expect("verdict");
    assert!(
        forward.stats.iterations < full_iterations,
        "{} forward iterations, {full_iterations} for the full check",
        forward.stats.iterations
    );
    assert_eq!(forward.reachable_states, 0u32.into(), "not counted");
}

/// A model error beyond the target's layer is still the check's answer,
/// with the same run, whichever search meets the target first.
#[test]
fn a_reachable_fault_beyond_the_target_is_reported() {
    let net = counter(9);
    for query in ["E<> n == 2", "A[] n != 2", "not E<> n == 2", "A[] n <= 8"] {
        for answer in same_answers(&net, query) {
            assert!(
                matches!(answer, Err(CheckError::Fault(_))),
                "{query}: {answer:?}"
            );
        }
    }
}

/// A query atom that faults in a reachable state (a division by zero when
/// `n == 5`) is a model error too, even where the target holds initially.
#[test]
fn a_reachable_query_fault_is_reported() {
    let net = counter(8);
    for query in ["E<> 10 / (5 - n) == 2", "A[] 10 / (5 - n) != 2"] {
        for answer in same_answers(&net, query) {
            assert!(
                matches!(answer, Err(CheckError::Fault(_))),
                "{query}: {answer:?}"
            );
        }
    }
}

/// Nested formulas, and questions asked after the reachable set is known,
/// keep the full fixpoints.
#[test]
fn nested_formulas_and_known_reachable_sets_take_the_full_check() {
    let net = counter(8);
    for query in ["E<> A[] n == 8", "A[] (n == 2 imply E<> n == 3)"] {
        for answer in same_answers(&net, query) {
            let v = answer.expect("verdict");
            assert_eq!(v.stats.direction, None, "{query}");
        }
    }
    let mut c = goal(&net, Options::new(), GoalSearch::Interleaved);
    // The space the checks run on (`reachable_states` counts the full one).
    c.explored_states().expect("count");
    let v = c.check("E<> n == 2").expect("verdict");
    assert_eq!(v.stats.direction, None);
    assert_eq!(v.reachable_states, 9u32.into());
}

/// Delay-closed forward layers (one per action step) give the same
/// answers, and the witness is still a shortest run.
#[test]
fn delay_closed_forward_layers_give_the_same_witness() {
    let mut b = NetworkBuilder::new();
    b.int("n", 0, 3, 0);
    let p = b.automaton("P");
    p.clock("x");
    p.location("A").initial().invariant("x <= 4");
    p.location("B");
    p.edge("A", "B").guard("x >= 3").update("n = 1");
    p.edge("B", "A").update("x = 0");
    let net = b.build().expect("builds");
    let want = full(&net, Options::new())
        .check("E<> n == 1")
        .expect("verdict");
    for search in SEARCHES {
        let symbolic = SymbolicOptions::new()
            .goal(search)
            .reachability(Reachability::DelayClosed);
        let mut c =
            SymbolicChecker::with_options(&net, Options::new().goal_directed(true), symbolic)
                .expect("checker");
        let v = c.check("E<> n == 1").expect("verdict");
        assert!(v.stats.direction.is_some());
        assert_eq!((v.holds, &v.trace), (want.holds, &want.trace), "{search:?}");
    }
}

/// The searches stop on the cancel flag and the deadline.
#[test]
fn searches_respect_the_limits() {
    let net = counter(8);
    for search in SEARCHES {
        // The limits hold from the encoding on, which is part of the check.
        let cancel = Arc::new(AtomicBool::new(true));
        let cancelled = Options::new().cancel(cancel).goal_directed(true);
        let r = SymbolicChecker::with_options(&net, cancelled, SymbolicOptions::new().goal(search))
            .and_then(|mut c| c.check("E<> n == 8"));
        assert!(
            matches!(
                r,
                Err(CheckError::Limit {
                    limit: Limit::Cancelled,
                    ..
                })
            ),
            "{search:?}: {r:?}"
        );
        let quick = Options::new()
            .timeout(std::time::Duration::ZERO)
            .goal_directed(true);
        let r = SymbolicChecker::with_options(&net, quick, SymbolicOptions::new().goal(search))
            .and_then(|mut c| c.check("E<> n == 8"));
        assert!(
            matches!(
                r,
                Err(CheckError::Limit {
                    limit: Limit::Timeout(_),
                    ..
                })
            ),
            "{search:?}: {r:?}"
        );
    }
}

/// The forward layers are kept: a later question continues them, and once
/// they close they are the reachable set, counted, and later questions are
/// answered inside it.
#[test]
fn forward_layers_are_kept_between_questions() {
    // The counter with a location `R.Never` that no run reaches, and no
    // fault.
    let mut b = NetworkBuilder::new();
    b.int("n", 0, 8, 0);
    let p = b.automaton("P");
    p.location("L").initial();
    p.edge("L", "L").guard("n < 8").update("n = n + 1");
    let r = b.automaton("R");
    r.location("Idle").initial();
    r.location("Never");
    r.edge("Idle", "Never").guard("n > 8");
    let net = b.build().expect("the counter builds");
    let mut c = goal(&net, Options::new(), GoalSearch::Forward);
    assert!(c.check("E<> n == 4").expect("verdict").holds);
    let fresh = goal(&net, Options::new(), GoalSearch::Forward)
        .check("E<> n == 5")
        .expect("verdict");
    let next = c.check("E<> n == 5").expect("verdict");
    assert_eq!((next.holds, &next.trace), (fresh.holds, &fresh.trace));
    assert!(
        next.stats.iterations < fresh.stats.iterations,
        "{} iterations after `E<> n == 4`, {} fresh",
        next.stats.iterations,
        fresh.stats.iterations
    );
    assert_eq!(next.reachable_states, 0u32.into(), "not counted");
    assert_eq!(c.known_explored_states().expect("count"), None);
    // Forward, `A[] not R.Never` holds once the layers close.
    let closing = c.check("A[] not R.Never").expect("verdict");
    assert_eq!(closing.stats.direction, Some(Direction::Forward));
    assert_eq!(closing.reachable_states, 9u32.into());
    let known = c.known_explored_states().expect("count");
    assert_eq!(known.map(|(n, _)| n), Some(9u32.into()));
    let later = c.check("E<> n == 7").expect("verdict");
    assert_eq!(later.stats.direction, None);
    assert_eq!(later.reachable_states, 9u32.into());
}

/// With the default options a goal-directed check answers, and a model
/// error found by one is reported as the full check reports it.
#[test]
fn goal_directed_checks_are_the_default() {
    let net = counter(8);
    let v = SymbolicChecker::new(&net)
        .expect("checker")
        .check("E<> n == 2")
        .expect("verdict");
    assert!(v.stats.direction.is_some());
    let net = counter(9);
    let want = full(&net, Options::new()).check("E<> n == 2");
    let got = SymbolicChecker::new(&net)
        .expect("checker")
        .check("E<> n == 2");
    match (got, want) {
        (Err(CheckError::Fault(g)), Err(CheckError::Fault(w))) => assert_eq!(g, w),
        (g, w) => panic!("{g:?}, the full check {w:?}"),
    }
}
