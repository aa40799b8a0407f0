//! The discrete-time semantics, rule by rule: each test is a small model
//! where the rule decides the answer, with the reachable states counted by
//! hand (the count is worked out in a comment) and checked exactly.

use crate::common::{self, check, check_with, holds, states, trace_of};
use clocksmith_symbolic::check::{CheckError, Checker, Options, TraceKind};
use clocksmith_symbolic::model::{ChannelKind, FunctionSpec, NetworkBuilder, Type};
use clocksmith_symbolic::semantics::{FaultKind, FaultSite, Semantics, StepError, Transition};
use clocksmith_symbolic::trace::replay;

#[test]
fn committed_locations_block_other_processes_and_time() {
    for committed in [true, false] {
        let mut b = NetworkBuilder::new();
        b.clock("t");
        let p = b.automaton("P");
        let a = p.location("A");
        a.initial();
        if committed {
            a.committed();
        }
        p.location("B");
        p.edge("A", "B");
        let q = b.automaton("Q");
        q.location("C").initial();
        q.location("D");
        q.edge("C", "D");
        let net = b.build().unwrap();
        if committed {
            // (A,C,t=0) -> (B,C,0) only: Q and the tick wait for P. Then
            // from B both Q's move and the tick: (B,C,0) (B,D,0) (B,C,1)
            // (B,D,1), `t` capped at 1 (it is compared with nothing).
            assert_eq!(states(&net), 5);
            assert!(!holds(&net, "E<> P.A and Q.D"));
            assert!(!holds(&net, "E<> P.A and t > 0"));
        } else {
            // Every combination of locations, with t in 0..=1.
            assert_eq!(states(&net), 8);
            assert!(holds(&net, "E<> P.A and Q.D"));
            assert!(holds(&net, "E<> P.A and t > 0"));
        }
    }
}

#[test]
fn a_synchronisation_with_a_committed_participant_may_fire() {
    let mut b = NetworkBuilder::new();
    b.channel("c", ChannelKind::BINARY);
    let p = b.automaton("P");
    p.location("A").initial().committed();
    p.location("B");
    p.edge("A", "B").sync("c!");
    let q = b.automaton("Q");
    q.location("C").initial();
    q.location("D");
    q.location("E");
    q.edge("C", "D").sync("c?");
    q.edge("C", "E");
    let net = b.build().unwrap();
    // (A,C) -> (B,D) by the synchronisation; Q's internal C -> E waits
    // while P is committed, and from (B,D) nothing moves: 2 states.
    assert_eq!(states(&net), 2);
    assert!(!holds(&net, "E<> Q.E"));
}

#[test]
fn urgent_locations_block_ticks_but_not_actions() {
    for urgent in [true, false] {
        let mut b = NetworkBuilder::new();
        b.clock("x");
        let p = b.automaton("P");
        let a = p.location("A");
        a.initial();
        if urgent {
            a.urgent();
        }
        p.location("B");
        p.edge("A", "B");
        let net = b.build().unwrap();
        // Urgent: (A,0) -> (B,0) -> (B,1); normal: A and B with x in 0..=1.
        assert_eq!(states(&net), if urgent { 3 } else { 4 });
        assert_eq!(holds(&net, "E<> P.A and x > 0"), !urgent);
        assert!(holds(&net, "E<> P.B"));
    }
}

#[test]
fn urgent_channels_block_ticks_while_a_synchronisation_is_enabled() {
    for urgent in [true, false] {
        let mut b = NetworkBuilder::new();
        b.clock("x");
        let kind = if urgent {
            ChannelKind::URGENT
        } else {
            ChannelKind::BINARY
        };
        b.channel("u", kind);
        let p = b.automaton("P");
        p.location("A").initial();
        p.location("B");
        p.edge("A", "B").sync("u!");
        let q = b.automaton("Q");
        q.location("C0").initial();
        q.location("C");
        q.location("D");
        q.edge("C0", "C").guard("x == 1");
        q.edge("C", "D").sync("u?");
        let net = b.build().unwrap();
        // x is capped at 2. Before Q reaches C no synchronisation is
        // enabled and time passes: (A,C0,0) (A,C0,1) (A,C0,2). From
        // (A,C0,1) Q moves to (A,C,1), where u is enabled; then (B,D,1)
        // and (B,D,2). A non-urgent u also lets (A,C,1) tick to (A,C,2),
        // which then synchronises to (B,D,2): one state more.
        assert_eq!(states(&net), if urgent { 6 } else { 7 });
        assert_eq!(holds(&net, "E<> Q.C and x > 1"), !urgent);
        // The urgent synchronisation itself is not blocked.
        assert!(holds(&net, "E<> P.B and Q.D"));
    }
}

/// A sender `S: A -b!-> B` and receivers `R(1..=n)`, each `W -b?-> G`;
/// `R(1)` can also receive into `H`. Updates record who ran, in order.
fn broadcast(n: i64) -> clocksmith_symbolic::model::Network {
    let mut b = NetworkBuilder::new();
    b.channel("b", ChannelKind::BROADCAST);
    b.int("v", 0, 1000, 0);
    let s = b.automaton("S");
    s.location("A").initial();
    s.location("B");
    s.edge("A", "B").sync("b!").update("v = 1");
    if n > 0 {
        b.constant("N", n);
        let r = b.template("R");
        r.param("i", 1, "N");
        r.location("W").initial();
        r.location("G");
        r.location("H");
        r.edge("W", "G").sync("b?").update("v = v * 10 + i");
        r.edge("W", "H").guard("i == 1").sync("b?");
        b.instance("S", Vec::<i64>::new());
        b.instances("R");
    }
    b.build().unwrap()
}

#[test]
fn broadcast_with_zero_one_and_two_receivers() {
    // No receiver: the sender moves alone. 2 states.
    let net = broadcast(0);
    assert_eq!(states(&net), 2);
    assert!(holds(&net, "E<> S.B and v == 1"));

    // One receiver with two ready `b?` edges: one transition per choice,
    // (A,W) -> (B,G) with v = 11, or (B,H) with v = 1. 3 states.
    let net = broadcast(1);
    assert_eq!(states(&net), 3);
    assert!(holds(&net, "E<> R(1).G and v == 11"));
    assert!(holds(&net, "E<> R(1).H and v == 1"));
    // A receiver that can receive must: S never moves without it.
    assert!(!holds(&net, "E<> S.B and R(1).W"));

    // Two receivers: R(1) chooses G or H, R(2) must take G; updates run
    // sender first, then receivers in process order (v = 1, 11, 112).
    // (A,W,W) (B,G,G) (B,H,G): 3 states.
    let net = broadcast(2);
    assert_eq!(states(&net), 3);
    assert!(holds(&net, "E<> R(1).G and R(2).G and v == 112"));
    assert!(holds(&net, "E<> R(1).H and R(2).G and v == 12"));
    assert!(!holds(&net, "E<> v == 121"));
    assert!(holds(&net, "A[] (S.B imply R(2).G)"));
}

#[test]
fn binary_synchronisation_pairs_the_sender_with_one_receiver() {
    let mut b = NetworkBuilder::new();
    b.channel("c", ChannelKind::BINARY);
    let s = b.automaton("S");
    s.location("A").initial();
    s.location("B");
    s.edge("A", "B").sync("c!");
    let r = b.template("R");
    r.param("i", 1, 2);
    r.location("W").initial();
    r.location("G");
    r.edge("W", "G").sync("c?");
    b.instance("S", Vec::<i64>::new()).instances("R");
    let net = b.build().unwrap();
    // (A,W,W) -> (B,G,W) or (B,W,G): 3 states; never both receivers.
    assert_eq!(states(&net), 3);
    assert!(!holds(&net, "E<> R(1).G and R(2).G"));
    let sem = Semantics::new(&net);
    let succ = sem.successors(&sem.initial()).unwrap();
    assert_eq!(succ.len(), 3, "two synchronisations and the tick");
    assert!(
        matches!(&succ[0].0, Transition::Action { participants, .. } if participants.len() == 2)
    );
}

#[test]
fn an_invariant_disables_a_tick() {
    for with_invariant in [true, false] {
        let mut b = NetworkBuilder::new();
        let p = b.automaton("P");
        p.clock("x");
        let a = p.location("A");
        a.initial();
        if with_invariant {
            a.invariant("x <= 2");
        }
        p.location("B");
        p.edge("A", "B").guard("x == 2");
        let net = b.build().unwrap();
        if with_invariant {
            // x is capped at 3: (A,0) (A,1) (A,2) (B,2) (B,3). At (A,2)
            // the tick would break the invariant, so P must move.
            assert_eq!(states(&net), 5);
            assert!(holds(&net, "A<> P.B"));
        } else {
            // A also reaches x = 3 (the cap), where it may stay forever.
            assert_eq!(states(&net), 6);
            let v = check(&net, "A<> P.B");
            assert!(!v.holds);
            let (kind, t) = trace_of(&v);
            assert_eq!(kind, TraceKind::Counterexample);
            assert!(t.loop_start.is_some());
        }
    }
}

#[test]
fn an_invariant_disables_an_edge() {
    let mut b = NetworkBuilder::new();
    b.int("n", 0, 5, 0);
    let p = b.automaton("P");
    p.location("A").initial();
    p.location("B").invariant("n <= 2");
    p.location("C");
    p.edge("A", "B").update("n = 3");
    p.edge("A", "C").update("n = 1");
    let q = b.automaton("Q");
    q.location("Idle").initial().invariant("n <= 1");
    q.location("Done");
    q.edge("Idle", "Done").update("n = 2");
    let net = b.build().unwrap();
    // P's A -> B would make n = 3, breaking B's own invariant, so it is
    // never enabled. Q's `n <= 1` applies only while Q is idle.
    // (A,Idle,0) -P-> (C,Idle,1) -Q-> (C,Done,2);
    // (A,Idle,0) -Q-> (A,Done,2) -P-> (C,Done,1): 5 states.
    assert_eq!(states(&net), 5);
    assert!(!holds(&net, "E<> P.B"));
    assert!(holds(&net, "E<> P.C and Q.Done and n == 1"));
}

#[test]
fn an_invariant_of_another_process_disables_an_edge() {
    let mut b = NetworkBuilder::new();
    b.int("n", 0, 5, 0);
    let p = b.automaton("P");
    p.location("A").initial();
    p.location("B");
    p.edge("A", "B").update("n = 2");
    let q = b.automaton("Q");
    q.location("Idle").initial().invariant("n <= 1");
    let net = b.build().unwrap();
    // P's move would leave Q's invariant broken: only the initial state.
    assert_eq!(states(&net), 1);
    assert!(holds(&net, "A[] P.A"));
}

#[test]
fn clock_caps_do_not_change_verdicts() {
    let mut b = NetworkBuilder::new();
    let p = b.automaton("P");
    p.clock("x");
    p.location("A").initial().invariant("x <= 2");
    p.location("B");
    p.edge("A", "B").guard("x == 2");
    let net = b.build().unwrap();
    let queries = [
        "A<> P.B",
        "A[] (P.A imply P.x <= 2)",
        "E[] (P.A or P.x >= 2)",
        "E<> P.B and P.x > 2",
        "A[] (P.B imply P.x >= 2)",
        "P.A --> P.B",
    ];
    let mut small = common::full_space(&net);
    let before: Vec<bool> = queries
        .iter()
        .map(|q| small.check(q).unwrap().holds)
        .collect();
    assert_eq!(before, [true, true, true, true, true, true]);
    assert_eq!(small.reachable_states().unwrap(), 5u32.into());

    // A query comparing x with 50 is checked with x capped at 51: A has
    // x in 0..=2, B has x in 2..=51, so 3 + 50 = 53 states.
    let mut big = common::full_space(&net);
    let v = big.check("E<> P.B and P.x > 50").unwrap();
    assert!(v.holds);
    assert_eq!(v.reachable_states, 53u32.into());
    assert_eq!(big.caps(), [51]);
    // The same queries beside a tautology comparing x with 50: the same
    // verdicts on the finer graph.
    let after: Vec<bool> = queries
        .iter()
        .map(|q| {
            let v = big
                .check(&format!("({q}) and (P.x > 50 or P.x <= 50)"))
                .unwrap();
            assert_eq!(v.reachable_states, 53u32.into(), "{q}");
            v.holds
        })
        .collect();
    assert_eq!(before, after);
    // Each question has its own caps, whatever was asked before.
    assert_eq!(big.reachable_states().unwrap(), 5u32.into());
    assert_eq!(big.caps(), [3]);
    let v = big.check("E[] (P.A or P.x >= 2)").unwrap();
    assert_eq!(v.reachable_states, 5u32.into());
    let (_, t) = trace_of(&v);
    replay(&net, big.caps(), t).unwrap();
    assert_eq!(t.last().clocks, vec![3]);
    // With x compared with 50, the lasso loops at x = 51.
    let v = big.check("E[] (P.A or P.x >= 2 or P.x > 50)").unwrap();
    let (_, t) = trace_of(&v);
    assert_eq!(big.caps(), [51]);
    replay(&net, big.caps(), t).unwrap();
    assert_eq!(t.last().clocks, vec![51]);
    assert!(!big.check("E<> P.A and P.x > 2").unwrap().holds);
}

#[test]
fn an_out_of_range_update_is_reported_with_its_trace() {
    let mut b = NetworkBuilder::new();
    b.int("n", 0, 2, 0);
    let p = b.automaton("P");
    p.location("A").initial();
    p.edge("A", "A").update("n = n + 1");
    let net = b.build().unwrap();
    let mut c = common::full_space(&net);
    let err = c.check("A[] n <= 2").unwrap_err();
    let CheckError::Fault(report) = &err else {
        panic!("expected a fault, got {err}");
    };
    let n = net.var_named("n").unwrap();
    assert_eq!(
        report.fault.kind,
        FaultKind::OutOfRange {
            var: n,
            name: "n".into(),
            value: 3,
            lo: 0,
            hi: 2
        }
    );
    assert!(matches!(report.fault.site, FaultSite::Action(_)));
    // Two increments lead to n = 2, where the third one faults.
    assert_eq!(report.trace.steps.len(), 2);
    assert_eq!(report.trace.last().vars, vec![2]);
    replay(&net, c.caps(), &report.trace).unwrap();
    assert!(err.to_string().contains("outside its range"), "{err}");
    // Every later question gets the same answer.
    assert!(matches!(c.reachable_states(), Err(CheckError::Fault(_))));
}

#[test]
fn the_range_is_checked_at_each_assignment() {
    let mut b = NetworkBuilder::new();
    b.int("n", 0, 2, 2);
    b.int("m", 0, 2, 0);
    let p = b.automaton("P");
    p.location("A").initial();
    p.location("B");
    p.location("C");
    // Intermediate values are mathematical: n + 5 - 5 is fine.
    p.edge("A", "B").update("m = n + 5 - 5");
    // But each assignment is checked, even if a later one repairs it.
    p.edge("B", "C").update("n = n + 1; n = n - 1");
    let net = b.build().unwrap();
    let mut c = common::full_space(&net);
    let CheckError::Fault(report) = c.check("E<> P.C").unwrap_err() else {
        panic!("expected a fault");
    };
    assert!(matches!(
        report.fault.kind,
        FaultKind::OutOfRange { value: 3, .. }
    ));
    assert_eq!(report.trace.steps.len(), 1);
    assert_eq!(report.trace.last().vars, vec![2, 2]);
}

#[test]
fn other_model_errors_are_faults_with_their_kind() {
    fn fault_of(
        setup: impl FnOnce(&mut NetworkBuilder),
    ) -> clocksmith_symbolic::semantics::FaultReport {
        let mut b = NetworkBuilder::new();
        b.int("n", 0, 3, 0);
        b.int_array("a", 0, 1, 3, [0]);
        setup(&mut b);
        let net = b.build().unwrap();
        let mut c = common::full_space(&net);
        match c.reachable_states() {
            Err(CheckError::Fault(r)) => {
                replay(&net, c.caps(), &r.trace).unwrap();
                *r
            }
            other => panic!("expected a fault, got {other:?}"),
        }
    }
    let r = fault_of(|b| {
        let p = b.automaton("P");
        p.location("A").initial();
        p.edge("A", "A").guard("10 / n > 1");
    });
    assert_eq!(r.fault.kind, FaultKind::DivisionByZero);
    assert!(matches!(r.fault.site, FaultSite::Guard(_)));
    assert!(r.trace.steps.is_empty());

    let r = fault_of(|b| {
        let p = b.automaton("P");
        p.location("A").initial();
        p.edge("A", "A")
            .guard("n < 3")
            .update("n = n + 1; a[n] = 1");
    });
    assert_eq!(
        r.fault.kind,
        FaultKind::IndexOutOfBounds {
            name: "a".into(),
            index: 3,
            len: 3
        }
    );
    assert_eq!(r.trace.steps.len(), 2);

    let r = fault_of(|b| {
        let p = b.automaton("P");
        p.clock("x");
        p.location("A").initial();
        p.edge("A", "A").guard("x >= 1").update("x = n - 1");
    });
    assert!(matches!(
        r.fault.kind,
        FaultKind::NegativeClock { value: -1, .. }
    ));
    assert_eq!(
        r.trace.steps,
        vec![(Transition::Tick, r.trace.last().clone())]
    );

    let r = fault_of(|b| {
        b.function(
            FunctionSpec::new("f")
                .param("v", Type::Int)
                .returns(Type::Int)
                .body("if v > 0 { return 1; }"),
        );
        let p = b.automaton("P");
        p.location("A").initial();
        p.edge("A", "A").guard("f(n) == 1");
    });
    assert_eq!(r.fault.kind, FaultKind::MissingReturn { name: "f".into() });
}

#[test]
fn short_circuit_operators_evaluate_only_what_they_need() {
    let mut b = NetworkBuilder::new();
    b.int("n", 0, 3, 0);
    b.int_array("a", 0, 1, 2, [0]);
    let p = b.automaton("P");
    p.location("A").initial();
    p.location("B");
    p.edge("A", "B")
        .guard("(n != 0 && 10 / n > 1) || n == 0")
        .update("n = n < 2 ? 3 : a[n + 5]");
    p.edge("B", "B").guard("n < 2 imply a[n + 5] == 0");
    let net = b.build().unwrap();
    // (A,0) -> (B,3); the self-loop at B adds nothing: 2 states, no fault.
    assert_eq!(states(&net), 2);
    // Truncating division and remainder, as in C and Rust.
    let mut b = NetworkBuilder::new();
    b.int("k", -10, 10, -7)
        .int("q", -5, 5, 0)
        .int("r", -5, 5, 0);
    let p = b.automaton("P");
    p.location("A").initial();
    p.location("B");
    p.edge("A", "B").update("q = k / 2; r = k % 2");
    let net = b.build().unwrap();
    assert!(holds(&net, "E<> q == -3 and r == -1"));
}

#[test]
fn a_clock_reset_above_its_cap_is_stored_capped() {
    let mut b = NetworkBuilder::new();
    let p = b.automaton("P");
    p.clock("x");
    p.location("A").initial();
    p.location("B");
    p.edge("A", "B").update("x = 100");
    p.edge("B", "A").guard("x >= 5").update("x = 0");
    let net = b.build().unwrap();
    let sem = Semantics::new(&net);
    assert_eq!(sem.caps(), [6]);
    let succ = sem.successors(&sem.initial()).unwrap();
    let (_, after_reset) = &succ[0];
    assert_eq!(after_reset.clocks, vec![6]);
    // With the cap raised for `x > 99` the reset is exact.
    let v = check(&net, "E<> P.B and P.x > 99");
    assert!(v.holds);
    assert_eq!(trace_of(&v).1.steps.len(), 1);
}

#[test]
fn a_state_that_only_ticks_forever_is_a_deadlock_but_not_a_time_lock() {
    let mut b = NetworkBuilder::new();
    let p = b.automaton("P");
    p.clock("x");
    p.location("A").initial();
    p.location("B");
    p.edge("A", "B").guard("x >= 3");
    let net = b.build().unwrap();
    // x is capped at 4: A with x in 0..=4 and B with x in 3..=4: 7 states.
    assert_eq!(states(&net), 7);
    let mut c = common::full_space(&net);
    // A waits three ticks and then acts: not a deadlock. B can only tick
    // forever: a deadlock in UPPAAL's sense (no action now or after any
    // delay), yet not a time-lock.
    let deadlock = clocksmith_symbolic::ctl::Formula::Deadlock;
    assert_eq!(c.count_satisfying(&deadlock).unwrap(), 2u32.into());
    assert_eq!(c.time_locked_states().unwrap(), 0);
    assert!(holds(&net, "A[] (deadlock imply P.B)"));
    assert!(holds(&net, "A[] (P.A imply not deadlock)"));
    let v = check(&net, "A[] not deadlock");
    assert!(!v.holds);
    // The shortest counterexample: three ticks, then A -> B.
    assert_eq!(trace_of(&v).1.steps.len(), 4);
    // Time still diverges in B.
    assert!(check_with(&net, Options::new().time_divergence(true), "E<> P.B").holds);
}

#[test]
fn a_state_whose_invariant_blocks_time_and_no_action_is_a_deadlock_and_a_time_lock() {
    let mut b = NetworkBuilder::new();
    let p = b.automaton("P");
    p.clock("x");
    p.location("A").initial().invariant("x <= 2");
    let net = b.build().unwrap();
    // (A,0) (A,1) (A,2); (A,2) has no successor at all.
    assert_eq!(states(&net), 3);
    let mut c = common::full_space(&net);
    assert_eq!(c.time_locked_states().unwrap(), 1);
    let deadlock = clocksmith_symbolic::ctl::Formula::Deadlock;
    assert_eq!(c.count_satisfying(&deadlock).unwrap(), 3u32.into());
    // Paths are maximal: the time-lock loops on itself, so `A<> P.x > 2`
    // fails with a lasso ending in the stutter.
    let v = check(&net, "A<> P.x > 2");
    assert!(!v.holds);
    let (kind, t) = trace_of(&v);
    assert_eq!(kind, TraceKind::Counterexample);
    assert_eq!(t.steps.last().map(|s| &s.0), Some(&Transition::Stutter));
    assert_eq!(t.loop_start, Some(2));
    assert!(holds(&net, "E[] P.x <= 2"));
    assert!(holds(&net, "AX AX AX P.x == 2"));
    // Under time divergence no run starts here at all: every universal
    // formula holds vacuously, every existential one fails.
    let fair = Options::new().time_divergence(true);
    assert!(check_with(&net, fair.clone(), "A[] false").holds);
    assert!(!check_with(&net, fair, "E<> true").holds);
}

#[test]
fn time_divergence_excludes_zeno_runs() {
    let mut b = NetworkBuilder::new();
    let p = b.automaton("P");
    p.clock("x");
    p.location("A").initial().invariant("x <= 1");
    p.location("B");
    p.edge("A", "A");
    p.edge("A", "B").guard("x >= 1");
    let net = b.build().unwrap();
    // (A,0) (A,1) (B,1) (B,2): x is capped at 2.
    assert_eq!(states(&net), 4);
    // Without the option, the Zeno run A -> A -> A ... never reaches B.
    let v = check(&net, "A<> P.B");
    assert!(!v.holds);
    let (_, t) = trace_of(&v);
    let k = t.loop_start.expect("a lasso");
    assert!(t.steps[k..].iter().all(|(tr, _)| *tr != Transition::Tick));
    assert!(holds(&net, "E[] P.A"));
    // With it, time must pass, the invariant bounds it in A, so P leaves.
    let fair = Options::new().time_divergence(true);
    assert!(check_with(&net, fair.clone(), "A<> P.B").holds);
    assert!(!check_with(&net, fair.clone(), "E[] P.A").holds);
    assert!(check_with(&net, fair.clone(), "P.A --> P.B").holds);
    // A fair lasso has a tick in its loop.
    let v = check_with(&net, fair, "E[] true");
    let (_, t) = trace_of(&v);
    let k = t.loop_start.unwrap();
    assert!(t.steps[k..].iter().any(|(tr, _)| *tr == Transition::Tick));
}

#[test]
fn a_query_atom_that_faults_is_reported() {
    let mut b = NetworkBuilder::new();
    b.int("i", 0, 3, 0);
    b.int_array("a", 0, 1, 3, [0]);
    let p = b.automaton("P");
    p.location("A").initial();
    p.edge("A", "A").guard("i < 3").update("i = i + 1");
    let net = b.build().unwrap();
    let mut c = common::full_space(&net);
    let CheckError::Fault(r) = c.check("A[] a[i] == 0").unwrap_err() else {
        panic!("expected a fault");
    };
    assert_eq!(r.fault.site, FaultSite::Query);
    assert_eq!(r.trace.last().vars[0], 3);
    // Guarded, it is fine.
    assert!(c.check("A[] (i < 3 imply a[i] == 0)").unwrap().holds);
}

#[test]
fn semantics_rejects_states_of_another_network() {
    let net = common::fischer(2, 2, false);
    let sem = Semantics::new(&net);
    let mut s = sem.initial();
    s.clocks.push(0);
    assert!(matches!(
        sem.successors(&s),
        Err(StepError::InvalidState(_))
    ));
    let mut s = sem.initial();
    s.vars[0] = 7;
    assert!(matches!(
        sem.step(&s, &Transition::Tick),
        Err(StepError::InvalidState(_))
    ));
    let mut s = sem.initial();
    s.clocks[0] = 4;
    assert!(sem.is_deadlock(&s).is_err());
}

/// A stopwatch: `x` does not advance while `P` is at `A`, so it leaves `A`
/// at 0 when `y` reaches 2. With the stop: at A (x, y) = (0,0) (0,1) (0,2),
/// at B (0,2) (1,3) (2,3) (3,3) — `y` capped at 3, `x` held by `x <= 3` —
/// 7 states. Without it: at A (0,0) (1,1) (2,2), at B (2,2) (3,3): 5.
#[test]
fn a_stopped_clock_keeps_its_value_through_ticks() {
    for stopped in [true, false] {
        let mut b = NetworkBuilder::new();
        b.clock("x");
        b.clock("y");
        let p = b.automaton("P");
        let a = p.location("A");
        a.initial().invariant("y <= 2");
        if stopped {
            a.stop("x");
        }
        p.location("B").invariant("x <= 3");
        p.edge("A", "B").guard("y == 2");
        let net = b.build().unwrap();
        let sem = Semantics::new(&net);
        let s0 = sem.initial();
        let ticked = sem.step(&s0, &Transition::Tick).unwrap().unwrap();
        assert_eq!(ticked.clocks, if stopped { [0, 1] } else { [1, 1] });
        assert_eq!(states(&net), if stopped { 7 } else { 5 });
        assert_eq!(holds(&net, "E<> P.B and x == 0"), stopped);
        assert!(holds(&net, "A[] (P.A imply x == 0)") == stopped);
        let mut symbolic = clocksmith_symbolic::symbolic::SymbolicChecker::new(&net).unwrap();
        assert_eq!(
            symbolic.reachable_states().unwrap(),
            (if stopped { 7u32 } else { 5 }).into()
        );
    }
}

/// A clock that is no clock cannot be stopped.
#[test]
fn only_clocks_can_be_stopped() {
    let mut b = NetworkBuilder::new();
    b.int("n", 0, 1, 0);
    let p = b.automaton("P");
    p.location("A").initial().stop("n");
    let e = b.build().unwrap_err();
    assert!(e.to_string().contains("unknown clock `n`"), "{e}");
}
