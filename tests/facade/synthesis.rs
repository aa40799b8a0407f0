//! Parameter synthesis: Fischer's two delays, on both engines, and what a
//! check and a count mean on a parametric network.

use clocksmith::models::{fischer, fischer_mutex_query, fischer_parametric};
use clocksmith::prelude::*;

/// Both engines' synthesis, which must agree; returned once.
fn synthesize(net: &Network, query: &str) -> Synthesis {
    let symbolic = SymbolicChecker::new(net)
        .unwrap()
        .synthesize(query)
        .unwrap();
    let explicit = ExplicitChecker::new(net)
        .unwrap()
        .synthesize(query)
        .unwrap();
    assert_eq!(symbolic.valuations(), explicit.valuations(), "{query}");
    symbolic
}

#[test]
fn fischer_mutex_holds_exactly_when_req_does_not_exceed_wait() {
    let net = fischer_parametric(2, (1, 4), (1, 4), false).unwrap();
    let query = fischer_mutex_query(2);
    let safe = synthesize(&net, &query);
    println!("{safe}\n{}", safe.table(1, 0).unwrap());
    assert_eq!(safe.total(), 16);
    for req in 1..=4 {
        for wait in 1..=4 {
            let v = Valuation(vec![req, wait]);
            assert_eq!(safe.contains(&v), req <= wait, "REQ = {req}, WAIT = {wait}");
        }
    }
    assert_eq!(safe.count(), 10);
}

#[test]
fn weak_fischer_guard_needs_req_strictly_below_wait() {
    let net = fischer_parametric(2, (1, 4), (1, 4), true).unwrap();
    let safe = synthesize(&net, &fischer_mutex_query(2));
    println!("{safe}");
    for req in 1..=4 {
        for wait in 1..=4 {
            let v = Valuation(vec![req, wait]);
            assert_eq!(safe.contains(&v), req < wait, "REQ = {req}, WAIT = {wait}");
        }
    }
}

#[test]
fn a_check_holds_for_every_valuation_and_counts_sum_over_them() {
    let net = fischer_parametric(2, (1, 3), (2, 2), false).unwrap();
    let query = fischer_mutex_query(2);
    let mut total = 0u64;
    for v in net.valuations() {
        let fixed = net.with_valuation(&v).unwrap();
        let n: u64 = SymbolicChecker::new(&fixed)
            .unwrap()
            .reachable_states()
            .unwrap()
            .try_into()
            .unwrap();
        total += n;
    }
    for checker in [
        &mut SymbolicChecker::new(&net).unwrap() as &mut dyn Checker,
        &mut ExplicitChecker::new(&net).unwrap(),
    ] {
        assert_eq!(checker.reachable_states().unwrap(), total.into());
        // WAIT = 2 is a constant (one value): REQ is the only parameter.
        // REQ = 3 > WAIT = 2 breaks mutual exclusion: the check fails, and
        // its counterexample is a run of that valuation.
        let v = checker.check(&query).unwrap();
        assert!(!v.holds());
        let (_, trace) = v.trace.clone().unwrap();
        let req = net.parameters()[0].var;
        assert_eq!(trace.initial.vars[req.index()], 3, "{v}");
        // A query true for every valuation holds.
        assert!(checker.check("A[] id <= 2").unwrap().holds());
        // The per-valuation verdicts.
        let ok = checker
            .check_valuation(&query, &Valuation(vec![2]))
            .unwrap();
        assert!(ok.holds());
        let bad = checker
            .check_valuation(&query, &Valuation(vec![3]))
            .unwrap();
        assert!(!bad.holds());
        let fixed = net.with_valuation(&Valuation(vec![3])).unwrap();
        // The verdict counts the space it explored: the reduced one.
        let (n, _) = SymbolicChecker::new(&fixed)
            .unwrap()
            .explored_states()
            .unwrap();
        assert_eq!(bad.reachable_states, n);
        assert!(matches!(
            checker.check_valuation(&query, &Valuation(vec![4])),
            Err(CheckError::Valuation(_))
        ));
    }
}

#[test]
fn a_counterexample_is_given_for_each_valuation_outside_the_set() {
    let net = fischer_parametric(2, (1, 3), (1, 3), false).unwrap();
    let query = fischer_mutex_query(2);
    let mut checker = SymbolicChecker::new(&net).unwrap();
    let safe = checker.synthesize(&query).unwrap();
    let caps = checker.caps().to_vec();
    for v in safe.failing() {
        let verdict = safe.counterexample(&mut checker, &v).unwrap().unwrap();
        assert!(!verdict.holds());
        let (_, trace) = verdict.trace.unwrap();
        clocksmith::trace::replay(&net, &caps, &trace).unwrap();
        for (p, &x) in net.parameters().iter().zip(&v.0) {
            assert_eq!(trace.initial.vars[p.var.index()], x);
        }
    }
    assert!(safe
        .counterexample(&mut checker, &Valuation(vec![1, 1]))
        .unwrap()
        .is_none());
}

#[test]
fn a_single_valued_parameter_is_a_constant() {
    let constant = fischer(2, 2, false).unwrap();
    let param = fischer_parametric(2, (2, 2), (2, 2), false).unwrap();
    assert!(param.parameters().is_empty());
    assert_eq!(param.vars(), constant.vars());
    assert_eq!(param.clocks(), constant.clocks());
    let query = fischer_mutex_query(2);
    let a = SymbolicChecker::new(&constant)
        .unwrap()
        .check(&query)
        .unwrap();
    let b = SymbolicChecker::new(&param).unwrap().check(&query).unwrap();
    assert_eq!((a.holds, a.reachable_states), (b.holds, b.reachable_states));
    let s = SymbolicChecker::new(&param)
        .unwrap()
        .synthesize(&query)
        .unwrap();
    assert_eq!((s.count(), s.total()), (1, 1));
}

#[test]
fn clock_caps_count_a_parameters_largest_value() {
    let net = fischer_parametric(2, (1, 5), (1, 3), false).unwrap();
    assert!(net.clocks().iter().all(|c| c.max_constant == 5));
}

#[test]
fn parameters_cannot_be_assigned_or_size_an_array() {
    let mut b = NetworkBuilder::new();
    b.parameter("K", 1, 3);
    let p = b.automaton("P");
    p.location("A").initial();
    p.edge("A", "A").update("K = 2");
    let err = b.build().unwrap_err();
    assert!(
        matches!(
            err,
            ModelError::NotAssignable {
                kind: "parameter",
                ..
            }
        ),
        "{err}"
    );

    let mut b = NetworkBuilder::new();
    b.parameter("K", 1, 3).int_array("a", 0, 1, "K", [0]);
    b.automaton("P").location("A").initial();
    assert!(matches!(b.build(), Err(ModelError::NotConstant { .. })));

    let mut b = NetworkBuilder::new();
    b.parameter("K", 3, 1);
    assert!(matches!(b.build(), Err(ModelError::EmptyRange { .. })));

    // A parameter works as a table index and in an update's value.
    let mut b = NetworkBuilder::new();
    b.parameter("K", 0, 2)
        .table("T", [5, 6, 7])
        .int("y", 0, 9, 0);
    let p = b.automaton("P");
    p.location("A").initial();
    p.edge("A", "A").update("y = T[K] + K");
    let net = b.build().unwrap();
    let s = SymbolicChecker::new(&net)
        .unwrap()
        .synthesize("A[] y != 7")
        .unwrap();
    let e = ExplicitChecker::new(&net)
        .unwrap()
        .synthesize("A[] y != 7")
        .unwrap();
    assert_eq!(s.valuations(), e.valuations());
    assert_eq!(s.valuations(), &[Valuation(vec![0]), Valuation(vec![2])]);
}

#[test]
fn the_dsl_declares_parameters_like_the_builder() {
    let top = 3;
    let dsl = clocksmith::network! {
        const LO: i32 = 1;
        param REQ: LO..={ top };
        param WAIT: 1..=3;
        param ONE: 2..=2;
        var id: 0..=2 = 0;
        template P(pid: 1..=2) {
            clock x;
            init location A;
            location req { invariant: x <= REQ }
            location wait;
            location cs;
            edge A -> req { guard: id == 0, update: { x = 0; } }
            edge req -> wait { guard: x <= REQ, update: { x = 0; id = pid; } }
            edge wait -> req { guard: id == 0, update: { x = 0; } }
            edge wait -> cs { guard: x > WAIT && id == pid && ONE == 2 }
            edge cs -> A { update: { id = 0; } }
        }
    }
    .unwrap();
    let mut b = NetworkBuilder::new();
    b.constant("LO", 1)
        .parameter("REQ", "LO", 3)
        .parameter("WAIT", 1, 3)
        .parameter("ONE", 2, 2)
        .int("id", 0, 2, 0);
    let p = b.template("P");
    p.param("pid", 1, 2);
    p.clock("x");
    p.location("A").initial();
    p.location("req").invariant("x <= REQ");
    p.location("wait");
    p.location("cs");
    p.edge("A", "req").guard("id == 0").update("x = 0");
    p.edge("req", "wait")
        .guard("x <= REQ")
        .update("x = 0; id = pid");
    p.edge("wait", "req").guard("id == 0").update("x = 0");
    p.edge("wait", "cs")
        .guard("x > WAIT && id == pid && ONE == 2");
    p.edge("cs", "A").update("id = 0");
    b.instances("P");
    assert_eq!(dsl, b.build().unwrap());
    assert_eq!(dsl.parameters().len(), 2);
    let safe = synthesize(&dsl, &fischer_mutex_query(2));
    assert_eq!(safe.count(), 6); // REQ <= WAIT over 1..=3
}
