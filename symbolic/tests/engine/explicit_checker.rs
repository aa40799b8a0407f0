//! The explicit checker as a `Checker`: work limits, counts, and
//! agreement between the spellings of a query.

use crate::common::fischer;
use clocksmith_symbolic::check::{CheckError, Checker, Limit, Options};
use clocksmith_symbolic::explicit::ExplicitChecker;
use std::sync::atomic::AtomicBool;
use std::sync::Arc;
use std::time::Duration;

#[test]
fn the_state_limit_ends_a_check_with_its_progress() {
    let net = fischer(3, 2, false);
    let mut c = ExplicitChecker::with_options(&net, Options::new().max_states(100)).unwrap();
    match c.check("E<> P(1).cs") {
        Err(CheckError::Limit {
            limit: Limit::States(100),
            progress,
        }) => assert!(progress.contains("100"), "{progress}"),
        other => panic!("expected the state limit, got {other:?}"),
    }
    // Exactly enough is enough: Fischer(3, 2) has 673 states.
    let mut c = ExplicitChecker::with_options(&net, Options::new().max_states(673)).unwrap();
    assert_eq!(c.reachable_states().unwrap(), 673u32.into());
}

#[test]
fn timeout_and_cancel_end_a_check() {
    let net = fischer(3, 2, false);
    let mut c =
        ExplicitChecker::with_options(&net, Options::new().timeout(Duration::ZERO)).unwrap();
    assert!(matches!(
        c.check("E<> P(1).cs"),
        Err(CheckError::Limit {
            limit: Limit::Timeout(_),
            ..
        })
    ));
    let flag = Arc::new(AtomicBool::new(true));
    let mut c = ExplicitChecker::with_options(&net, Options::new().cancel(flag.clone())).unwrap();
    assert!(matches!(
        c.reachable_states(),
        Err(CheckError::Limit {
            limit: Limit::Cancelled,
            ..
        })
    ));
    // The checker is still usable once the flag is cleared.
    flag.store(false, std::sync::atomic::Ordering::Relaxed);
    assert!(c.check("E<> P(1).cs").unwrap().holds);
}

#[test]
fn a_bad_query_is_an_error_not_a_verdict() {
    let net = fischer(2, 2, false);
    let mut c = ExplicitChecker::new(&net).unwrap();
    assert!(matches!(c.check("E<> P(3).cs"), Err(CheckError::Query(_))));
    assert!(matches!(c.check("E<> ("), Err(CheckError::Query(_))));
    assert!(c.check("E<> P(2).cs").unwrap().holds);
}

#[test]
fn a_formula_of_another_network_is_rejected() {
    let big = fischer(4, 2, false);
    let small = fischer(2, 2, false);
    let f = clocksmith_symbolic::ctl::Formula::parse(&big, "E<> P(4).cs").unwrap();
    let mut c = ExplicitChecker::new(&small).unwrap();
    assert!(matches!(
        c.check_formula("E<> P(4).cs", &f),
        Err(CheckError::Query(_))
    ));
    assert!(matches!(c.count_satisfying(&f), Err(CheckError::Query(_))));
}

#[test]
fn verdicts_carry_counts_and_stats() {
    let net = fischer(2, 2, false);
    // The count of the full space (the reduction off).
    let mut c = crate::common::full_space(&net);
    let v = c.check("A[] (P(1).req imply P(1).x <= 2)").unwrap();
    assert!(v.holds);
    assert_eq!(v.query, "A[] (P(1).req imply P(1).x <= 2)");
    assert_eq!(v.reachable_states, 95u32.into());
    assert!(v.stats.iterations >= 95);
    assert_eq!(v.stats.peak_nodes, 0);
    let f = clocksmith_symbolic::ctl::Formula::parse(&net, "P(1).cs").unwrap();
    let in_cs = c.count_satisfying(&f).unwrap();
    let f = clocksmith_symbolic::ctl::Formula::parse(&net, "P(2).cs").unwrap();
    assert_eq!(
        c.count_satisfying(&f).unwrap(),
        in_cs,
        "the protocol is symmetric"
    );
}

#[test]
fn both_spellings_agree() {
    let net = fischer(2, 2, true);
    let mut c = ExplicitChecker::new(&net).unwrap();
    let pairs = [
        ("A[] not (P(1).cs and P(2).cs)", "AG !(P(1).cs && P(2).cs)"),
        ("E<> P(1).cs", "EF P(1).cs"),
        ("A<> P(1).cs", "AF P(1).cs"),
        ("E[] P(1).A", "EG P(1).A"),
        ("P(1).req --> P(1).wait", "AG (P(1).req -> AF P(1).wait)"),
    ];
    for (a, b) in pairs {
        let (va, vb) = (c.check(a).unwrap(), c.check(b).unwrap());
        assert_eq!(va.holds, vb.holds, "{a} vs {b}");
        assert_eq!(
            va.trace.as_ref().map(|t| t.1.steps.len()),
            vb.trace.as_ref().map(|t| t.1.steps.len()),
            "{a} vs {b}"
        );
    }
}
