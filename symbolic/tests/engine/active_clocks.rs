//! The active-clock reduction ([`Options::active_clocks`]): where it holds
//! clocks, and that it changes no verdict — random networks and queries are
//! checked on the full and the reduced space by the explicit checker, and
//! on the reduced space by the symbolic one, which must count the same
//! reduced states as the explicit one.

use crate::common;
use clocksmith_symbolic::check::{CheckError, Checker, Options, StateSpace};
use clocksmith_symbolic::ctl::Formula;
use clocksmith_symbolic::explicit::ExplicitChecker;
use clocksmith_symbolic::model::{
    ActiveClocks, ClockId, LocationId, Network, NetworkBuilder, ProcessId,
};
use clocksmith_symbolic::semantics::Semantics;
use clocksmith_symbolic::symbolic::{SymbolicChecker, SymbolicOptions};
use clocksmith_symbolic::testing::{cases_from_env, first_seed_from_env, gen_case, GenConfig};
use clocksmith_symbolic::trace::replay;
use std::collections::BTreeSet;

fn loc(net: &Network, p: u32, name: &str) -> LocationId {
    net.process(ProcessId(p))
        .location_named(name)
        .expect("location exists")
}

fn dead(net: &Network, keep: &BTreeSet<ClockId>, p: u32, l: &str) -> Vec<ClockId> {
    ActiveClocks::analyse(net, keep)
        .dead_at(ProcessId(p), loc(net, p, l))
        .to_vec()
}

#[test]
fn fischer_clock_is_dead_at_a_and_cs_only() {
    let net = common::fischer(3, 2, false);
    let none = BTreeSet::new();
    for p in 0..3 {
        let x = net.clock_named(&format!("P({}).x", p + 1)).unwrap();
        assert_eq!(dead(&net, &none, p, "A"), vec![x]);
        assert_eq!(dead(&net, &none, p, "cs"), vec![x]);
        assert!(dead(&net, &none, p, "req").is_empty());
        assert!(dead(&net, &none, p, "wait").is_empty());
    }
}

#[test]
fn clocks_read_by_the_query_or_by_two_processes_are_never_held() {
    let net = common::fischer(2, 2, false);
    let x1 = net.clock_named("P(1).x").unwrap();
    let keep = BTreeSet::from([x1]);
    for l in ["A", "req", "wait", "cs"] {
        assert!(dead(&net, &keep, 0, l).is_empty());
    }
    assert!(!dead(&net, &keep, 1, "A").is_empty());

    // A global clock read by one process and reset by another.
    let mut b = NetworkBuilder::new();
    b.clock("g");
    let p = b.automaton("P");
    p.location("A").initial();
    p.location("B");
    p.edge("A", "B").guard("g >= 2");
    let q = b.automaton("Q");
    q.location("C").initial();
    q.edge("C", "C").update("g = 0");
    let net = b.build().unwrap();
    assert!(ActiveClocks::analyse(&net, &BTreeSet::new()).is_empty());
}

#[test]
fn a_reset_inside_a_conditional_does_not_kill_the_clock() {
    let mut b = NetworkBuilder::new();
    b.int("v", 0, 1, 0);
    let p = b.automaton("P");
    p.clock("x");
    p.location("A").initial();
    p.location("B");
    p.edge("A", "B").update("if (v == 0) { x = 0; }");
    p.edge("B", "A").guard("x >= 3");
    let net = b.build().unwrap();
    assert!(ActiveClocks::analyse(&net, &BTreeSet::new()).is_empty());
}

fn reduced_options() -> Options {
    Options::new().active_clocks(true)
}

#[test]
fn the_reduced_fischer_has_fewer_states_and_the_same_verdicts() {
    let net = common::fischer(3, 2, false);
    let mutex = "A[] not (P(1).cs and P(2).cs)";
    let live = "P(1).req --> P(1).cs";
    for q in [mutex, live] {
        let full = ExplicitChecker::with_options(&net, Options::new().full_space())
            .unwrap()
            .check(q)
            .unwrap();
        let red = ExplicitChecker::with_options(&net, reduced_options())
            .unwrap()
            .check(q)
            .unwrap();
        let so = SymbolicOptions::default();
        // Counted: no goal-directed answer before the reachable set.
        let counted = reduced_options().goal_directed(false);
        let sym = SymbolicChecker::with_options(&net, counted, so)
            .unwrap()
            .check(q)
            .unwrap();
        assert_eq!(full.holds, red.holds, "{q}");
        assert_eq!(sym.holds, red.holds, "{q}");
        assert_eq!(sym.reachable_states, red.reachable_states, "{q}");
        assert!(red.reachable_states < full.reachable_states, "{q}");
        assert_eq!(red.space, StateSpace::ActiveClocks);
        assert_eq!(full.space, StateSpace::Full);
    }
}

/// Without options the checks run on the reduced space and say so, while
/// `reachable_states()` still counts the full space (the semantics' 242,431
/// states of Fischer's protocol with N = 4, K = 10).
#[test]
fn the_defaults_check_the_reduced_space_and_count_the_full_one() {
    assert!(Options::default().active_clocks);
    assert!(!Options::new().full_space().active_clocks);
    let net = common::fischer(4, 10, false);
    let mut sym = SymbolicChecker::new(&net).unwrap();
    let v = sym.check("A[] not (P(1).cs and P(2).cs)").unwrap();
    assert!(v.holds);
    assert_eq!(v.space, StateSpace::ActiveClocks);
    let (explored, space) = sym.explored_states().unwrap();
    assert_eq!(space, StateSpace::ActiveClocks);
    // Answered goal-directed before the reachable set was known, the first
    // verdict may have no count (0); asked again, inside the set, it has.
    assert!([0u32.into(), explored.clone()].contains(&v.reachable_states));
    let again = sym.check("A[] not (P(1).cs and P(2).cs)").unwrap();
    assert_eq!(again.reachable_states, explored);
    assert_eq!(sym.reachable_states().unwrap(), 242_431u32.into());
    assert!(explored < 242_431u32.into());

    let net = common::fischer(3, 2, false);
    let mut sym = SymbolicChecker::new(&net).unwrap();
    let mut ex = ExplicitChecker::new(&net).unwrap();
    let mut full = ExplicitChecker::with_options(&net, Options::new().full_space()).unwrap();
    assert_eq!(
        sym.explored_states().unwrap(),
        ex.explored_states().unwrap()
    );
    assert_eq!(
        sym.reachable_states().unwrap(),
        ex.reachable_states().unwrap()
    );
    assert_eq!(
        ex.reachable_states().unwrap(),
        full.reachable_states().unwrap()
    );
    assert_eq!(
        full.explored_states().unwrap(),
        (full.reachable_states().unwrap(), StateSpace::Full)
    );
}

/// A lasso through a location where a clock with a large cap is dead: in
/// the full space the clock climbs to its cap before the run repeats, so
/// the lifted lasso walks the loop that often.
#[test]
fn a_lasso_lifts_past_a_large_cap() {
    let mut b = NetworkBuilder::new();
    let p = b.automaton("P");
    p.clock("x");
    p.location("C").initial();
    p.location("A");
    p.edge("C", "A").update("x = 0");
    p.edge("A", "C").guard("x >= 300");
    let net = b.build().unwrap();
    let full = ExplicitChecker::with_options(&net, Options::new().full_space())
        .unwrap()
        .check("E[] P.C")
        .unwrap();
    for reduced in [
        ExplicitChecker::with_options(&net, reduced_options())
            .unwrap()
            .check("E[] P.C")
            .unwrap(),
        SymbolicChecker::with_options(&net, reduced_options(), SymbolicOptions::default())
            .unwrap()
            .check("E[] P.C")
            .unwrap(),
    ] {
        assert_eq!(reduced.holds, full.holds);
        let (_, trace) = reduced.trace.as_ref().expect("E[] has a witness");
        replay(&net, &Semantics::model_caps(&net), trace).unwrap();
    }
}

/// What a checker says about one query, in a form two spaces share.
#[derive(Debug, PartialEq, Eq)]
enum Answer {
    Holds(bool),
    /// A model error: its kind and the length of the run to it.
    Fault(String, usize),
    Other(String),
}

fn answer(r: Result<clocksmith_symbolic::check::Verdict, CheckError>) -> Answer {
    match r {
        Ok(v) => Answer::Holds(v.holds),
        Err(CheckError::Fault(f)) => Answer::Fault(f.fault.kind.to_string(), f.trace.steps.len()),
        Err(e) => Answer::Other(e.to_string()),
    }
}

#[test]
fn random_networks_keep_their_verdicts_under_the_reduction() {
    let cases = cases_from_env(300);
    let first = first_seed_from_env() + 500_000;
    let config = GenConfig::default();
    let (mut reduced_cases, mut compared, mut lifted_traces) = (0, 0, 0);
    for seed in first..first + cases {
        let case = gen_case(seed, &config);
        let Ok(net) = case.net.build() else { continue };
        for q in &case.queries {
            let Ok(f) = Formula::resolve(&net, q) else {
                continue;
            };
            if ActiveClocks::analyse(&net, &f.clocks(&net)).is_empty() {
                continue;
            }
            reduced_cases += 1;
            let text = f.display(&net).to_string();
            let opts = Options::new().full_space().max_states(200_000);
            let full = answer(
                ExplicitChecker::with_options(&net, opts.clone())
                    .and_then(|mut c| c.check_formula(&text, &f)),
            );
            let mut ex = ExplicitChecker::with_options(&net, opts.active_clocks(true)).unwrap();
            let red_result = ex.check_formula(&text, &f);
            let caps = f.clock_caps(&net);
            if let Err(CheckError::Fault(report)) = &red_result {
                // The run to a model error, lifted, faults in the full space.
                replay(&net, &caps, &report.trace)
                    .unwrap_or_else(|e| panic!("seed {seed}: fault trace: {e}"));
                let last = Semantics::with_caps(&net, &caps).successors(report.trace.last());
                assert!(
                    last.is_err(),
                    "seed {seed}: lifted fault trace does not fault"
                );
                lifted_traces += 1;
            }
            let red = answer(red_result);
            if matches!(full, Answer::Other(_)) || matches!(red, Answer::Other(_)) {
                continue;
            }
            compared += 1;
            assert_eq!(
                full, red,
                "seed {seed}: `{text}` full vs reduced (explicit)"
            );
            let so = SymbolicOptions::new().cache_capacity(1 << 10);
            let mut sym =
                SymbolicChecker::with_options(&net, Options::new().active_clocks(true), so)
                    .unwrap();
            let s = sym.check_formula(&text, &f);
            // Traces come lifted to the full space.
            for (trace, who) in [
                (s.as_ref().ok().and_then(|v| v.trace.clone()), "symbolic"),
                (
                    ex.check_formula(&text, &f).ok().and_then(|v| v.trace),
                    "explicit",
                ),
            ] {
                if let Some((_, t)) = trace {
                    replay(&net, &caps, &t)
                        .unwrap_or_else(|e| panic!("seed {seed}: `{text}` {who}: {e}"));
                    lifted_traces += 1;
                }
            }
            if let (Ok(sv), Ok(ev)) = (&s, &ex.check_formula(&text, &f)) {
                // A goal-directed verdict may have no count (0).
                if sv.reachable_states != 0u32.into() {
                    assert_eq!(
                        sv.reachable_states, ev.reachable_states,
                        "seed {seed}: `{text}` reduced counts"
                    );
                }
            }
            assert_eq!(
                answer(s),
                red,
                "seed {seed}: `{text}` symbolic vs explicit (reduced)"
            );
        }
    }
    eprintln!(
        "{compared} comparisons, {reduced_cases} reduced queries, {lifted_traces} traces lifted, {cases} cases"
    );
    // The generator must actually exercise the reduction.
    assert!(
        compared * 5 >= cases as usize,
        "only {compared} comparisons ({reduced_cases} reduced queries) in {cases} cases"
    );
}

#[test]
fn lifting_a_malformed_trace_is_an_error_not_a_panic() {
    let net = common::fischer(2, 2, false);
    let caps = Semantics::model_caps(&net);
    let bad = clocksmith_symbolic::semantics::Trace {
        initial: Semantics::new(&net).initial(),
        steps: Vec::new(),
        loop_start: Some(3),
    };
    assert!(clocksmith_symbolic::trace::lift(&net, &caps, &bad).is_err());
}

#[test]
fn a_timeout_too_large_for_the_clock_means_none() {
    let net = common::fischer(2, 2, false);
    let opts = Options::new().timeout(std::time::Duration::MAX);
    let q = "A[] not (P(1).cs and P(2).cs)";
    assert!(
        ExplicitChecker::with_options(&net, opts.clone())
            .unwrap()
            .check(q)
            .unwrap()
            .holds
    );
    let so = SymbolicOptions::default();
    assert!(
        SymbolicChecker::with_options(&net, opts, so)
            .unwrap()
            .check(q)
            .unwrap()
            .holds
    );
}
