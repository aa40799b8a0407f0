//! The progress observer of `Options::progress`: told what each engine is
//! doing, with its layer and frontier, without changing any answer.

use crate::common::fischer;
use clocksmith_symbolic::check::{Checker, Frontier, Options, Progress};
use clocksmith_symbolic::explicit::ExplicitChecker;
use clocksmith_symbolic::symbolic::{SymbolicChecker, SymbolicOptions};
use std::sync::{Arc, Mutex};

/// Options whose observer keeps every report it is given.
fn observed() -> (Options, Arc<Mutex<Vec<Progress>>>) {
    let seen = Arc::new(Mutex::new(Vec::new()));
    let keep = seen.clone();
    let options = Options::new().progress(move |p| keep.lock().unwrap().push(p.clone()));
    (options, seen)
}

#[test]
fn the_symbolic_checker_reports_its_reachability_layers() {
    let net = fischer(3, 2, false);
    let (options, seen) = observed();
    // The full check, which computes the reachable set layer by layer.
    let options = options.goal_directed(false);
    let mut c = SymbolicChecker::with_options(&net, options, SymbolicOptions::default()).unwrap();
    let v = c.check("A[] not (P(1).cs and P(2).cs)").unwrap();
    let plain = SymbolicChecker::with_options(
        &net,
        Options::new().goal_directed(false),
        SymbolicOptions::default(),
    )
    .unwrap()
    .check("A[] not (P(1).cs and P(2).cs)")
    .unwrap();
    assert_eq!(
        (v.holds, &v.reachable_states),
        (plain.holds, &plain.reachable_states)
    );
    let seen = seen.lock().unwrap();
    // The first step is always reported, later ones a few times a second.
    let first = seen.first().expect("a report");
    assert!(first.doing.contains("reachability"), "{first:?}");
    assert!(first.layer.is_some(), "{first:?}");
    assert!(
        matches!(first.frontier, Some(Frontier::Nodes(n)) if n > 0),
        "{first:?}"
    );
    assert!(first.to_string().contains("frontier"), "{first}");
}

#[test]
fn the_explicit_checker_reports_its_frontier_of_states() {
    let net = fischer(3, 2, false);
    let (options, seen) = observed();
    let mut c = ExplicitChecker::with_options(&net, options).unwrap();
    let n = c.reachable_states().unwrap();
    assert_eq!(
        n,
        ExplicitChecker::new(&net)
            .unwrap()
            .reachable_states()
            .unwrap()
    );
    let seen = seen.lock().unwrap();
    let first = seen.first().expect("a report");
    assert!(first.doing.contains("explored"), "{first:?}");
    assert!(
        matches!(first.frontier, Some(Frontier::States(_))),
        "{first:?}"
    );
}
