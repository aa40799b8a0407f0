//! `assert_ctl!` and `assert_not_ctl!` in every form, what a failing one
//! says, and the verdict's JSON (feature `serde`).

use clocksmith::prelude::*;
use std::panic::{catch_unwind, AssertUnwindSafe};

fn fischer(weak: bool) -> Network {
    clocksmith::models::fischer(2, 2, weak).unwrap()
}

#[test]
fn every_form_checks_its_query() {
    let net = fischer(false);
    assert_ctl!(net, "A[] not (P(1).cs and P(2).cs)");
    assert_ctl!(net, "E<> P(1).cs",);
    assert_ctl!(net, "E<> P(1).cs", "process {} can enter", 1);
    assert_ctl!(net, options = Options::new().full_space(), "E<> P(2).cs");
    assert_ctl!(net, options = Options::new(), "E<> P(2).cs", "with options");
    let query = String::from("E<> P(2).cs");
    assert_ctl!(net, &query);
    assert_ctl!(net, query.clone());
    assert_not_ctl!(net, "A[] P(1).A");
    assert_not_ctl!(net, options = Options::new().full_space(), "A[] P(1).A");

    // One checker shared by several assertions, of either engine.
    let mut symbolic = SymbolicChecker::new(&net).unwrap();
    let mut explicit = ExplicitChecker::new(&net).unwrap();
    for i in 1..=2 {
        assert_ctl!(&mut symbolic, format!("E<> P({i}).cs"), "process {i}");
        assert_ctl!(&mut explicit, format!("E<> P({i}).cs"));
        assert_not_ctl!(&mut symbolic, format!("A[] not P({i}).cs"));
        assert_not_ctl!(&mut explicit, format!("A[] not P({i}).cs"), "process {i}");
    }
    // A question asked again (with no trace to find) is answered from the
    // sets the shared checker kept: those of the full fixpoints (a
    // goal-directed search keeps its forward layers, not its answer).
    let mut full = SymbolicChecker::with_options(
        &net,
        Options::new().goal_directed(false),
        Default::default(),
    )
    .unwrap();
    assert_ctl!(&mut full, "A[] not (P(1).cs and P(2).cs)");
    let again = full.check("A[] not (P(1).cs and P(2).cs)").unwrap();
    assert!(again.stats.cached, "{:?}", again.stats);
}

fn panic_message(f: impl FnOnce()) -> String {
    let err = catch_unwind(AssertUnwindSafe(f)).expect_err("the assertion fails");
    err.downcast_ref::<String>()
        .cloned()
        .or_else(|| err.downcast_ref::<&str>().map(|s| s.to_string()))
        .unwrap_or_default()
}

#[test]
fn a_failing_assertion_shows_the_run_in_every_form() {
    let net = fischer(true);
    let mutex = "A[] not (P(1).cs and P(2).cs)";
    let mut checker = SymbolicChecker::new(&net).unwrap();
    let messages = [
        panic_message(|| assert_ctl!(net, mutex, "mutual exclusion")),
        panic_message(|| assert_ctl!(net, options = Options::new().full_space(), mutex)),
        panic_message(|| assert_ctl!(&mut checker, mutex)),
    ];
    for m in &messages {
        assert!(
            m.contains("expected `A[] not (P(1).cs and P(2).cs)` to hold"),
            "{m}"
        );
        assert!(m.contains("counterexample:"), "{m}");
        assert!(m.contains("step"), "{m}");
    }
    assert!(
        messages[0].starts_with("mutual exclusion\n"),
        "{}",
        messages[0]
    );
    let m = panic_message(|| assert_not_ctl!(net, "E<> P(1).cs"));
    assert!(m.contains("to fail") && m.contains("witness:"), "{m}");
    let m = panic_message(|| assert_ctl!(net, "E<> P(1).nowhere"));
    assert!(
        m.contains("could not be checked") && m.contains("nowhere"),
        "{m}"
    );
}

#[test]
fn a_verdict_serialises_with_its_named_trace_and_figures() {
    let net = fischer(true);
    let mut checker = SymbolicChecker::new(&net).unwrap();
    let v = checker.check("A[] not (P(1).cs and P(2).cs)").unwrap();
    let json = serde_json::to_value(&v).unwrap();
    assert_eq!(json["holds"], false);
    assert_eq!(json["space"], "active-clocks");
    assert_eq!(json["stats"]["cached"], false);
    assert!(json["reachable_states"].is_u64());
    let trace = &json["trace"];
    assert_eq!(trace["kind"], "counterexample");
    let states = trace["states"].as_array().unwrap();
    assert_eq!(states[0]["kind"], "initial");
    assert_eq!(states[0]["state"]["P(1)"], "A");
    assert!(states
        .iter()
        .any(|r| r["kind"] == "delay" && r["delay"].is_u64()));
    assert_eq!(states.last().unwrap()["state"]["P(2)"], "cs");
    // The same rows as the table.
    let rows = v.trace_table().unwrap().lines().count() - 1;
    assert_eq!(states.len(), rows);
}
