//! The symbolic checker against the explicit semantics on small hand-built
//! models: exact reachable-state counts, faults, verdicts, and traces.
//!
//! The oracle here is a breadth-first search over
//! [`Semantics::successors`], the meaning of a network; verdicts are
//! compared with answers known by hand.

use clocksmith_symbolic::check::{CheckError, Checker, Options, TraceKind};
use clocksmith_symbolic::ctl::Formula;
use clocksmith_symbolic::model::{
    ChannelKind, Expr, FunctionSpec, LocationId, Network, NetworkBuilder, ProcessId, Type,
};
use clocksmith_symbolic::semantics::{Semantics, State, StepError};
use clocksmith_symbolic::symbolic::Backend;
use clocksmith_symbolic::symbolic::PreImage;
use clocksmith_symbolic::symbolic::Reachability;
use clocksmith_symbolic::symbolic::{SymbolicChecker, SymbolicOptions};
use clocksmith_symbolic::syntax::ast::BinOp;
use std::collections::{HashSet, VecDeque};

/// Breadth-first search over the semantics: the number of reachable states,
/// or the depth of the shallowest faulting state.
fn oracle(net: &Network, caps: &[i64]) -> Result<usize, usize> {
    let sem = Semantics::with_caps(net, caps);
    let s0 = sem.initial();
    let mut seen: HashSet<State> = HashSet::new();
    seen.insert(s0.clone());
    let mut queue = VecDeque::from([(s0, 0usize)]);
    while let Some((s, d)) = queue.pop_front() {
        match sem.successors(&s) {
            Ok(succ) => {
                for (_, t) in succ {
                    if seen.insert(t.clone()) {
                        queue.push_back((t, d + 1));
                    }
                }
            }
            Err(StepError::Fault(_)) => return Err(d),
            Err(e) => panic!("{e}"),
        }
    }
    Ok(seen.len())
}

fn all_options() -> Vec<SymbolicOptions> {
    let mut v = vec![
        SymbolicOptions::new(),
        SymbolicOptions::new()
            .pre_image(PreImage::Substitution)
            .reachability(Reachability::Chaining),
        // Projections for the blind writers on every frontier, and on
        // frontiers of more than 64 nodes (now on, now off).
        SymbolicOptions::new()
            .pre_image(PreImage::Relational)
            .blind_frontier_nodes(0),
        SymbolicOptions::new()
            .reachability(Reachability::DelayClosed)
            .blind_frontier_nodes(64),
    ];
    if Backend::Biodivine.is_compiled_in() {
        v.push(SymbolicOptions::new().backend(Backend::Biodivine));
    }
    v
}

/// Checks the count against the oracle for every option set.
fn same_count(net: &Network) -> usize {
    let mut expected = None;
    for so in all_options() {
        let mut c = SymbolicChecker::with_options(net, Options::new(), so).unwrap();
        let n = c.reachable_states().unwrap();
        let want = oracle(net, c.caps()).expect("the model faults");
        assert_eq!(n, want.into(), "reachable states");
        eprintln!("reachable states: {want}");
        expected = Some(want);
    }
    expected.unwrap_or(0)
}

fn at(net: &Network, proc: &str, loc: &str) -> Formula {
    let p = net.processes().iter().position(|p| p.name == proc).unwrap();
    let l = net.processes()[p].location_named(loc).unwrap();
    Formula::Atom(Expr::At {
        process: ProcessId(p as u32),
        location: LocationId(l.0),
    })
}

fn fischer(n: i64, k: i64) -> Network {
    clocksmith_symbolic::models::fischer(n, k, false).expect("Fischer builds")
}

#[test]
fn fischer_counts_and_mutual_exclusion() {
    for n in 2..=3 {
        let net = fischer(n, 2);
        same_count(&net);
        let mut c = SymbolicChecker::new(&net).unwrap();
        let both = Formula::And(
            Box::new(at(&net, "P(1)", "cs")),
            Box::new(at(&net, "P(2)", "cs")),
        );
        let v = c
            .check_formula(
                "A[] !(P(1).cs && P(2).cs)",
                &Formula::Ag(Box::new(Formula::Not(Box::new(both.clone())))),
            )
            .unwrap();
        assert!(v.holds());
        let v = c
            .check_formula(
                "E<> P(1).cs",
                &Formula::Ef(Box::new(at(&net, "P(1)", "cs"))),
            )
            .unwrap();
        assert!(v.holds());
        let (kind, trace) = v.trace.expect("a witness");
        assert_eq!(kind, TraceKind::Witness);
        assert!(trace.steps.len() >= 3);
    }
}

#[test]
fn committed_and_urgent_locations() {
    let mut b = NetworkBuilder::new();
    b.int("v", 0, 5, 0).clock("t");
    let p = b.automaton("P");
    p.location("A").initial().invariant("t <= 3");
    p.location("B").committed();
    p.location("C").urgent();
    p.edge("A", "B").guard("t >= 1").update("v = v + 1");
    p.edge("B", "C").update("v = v + 1");
    p.edge("C", "A").guard("v < 4").update("t = 0");
    let q = b.automaton("Q");
    q.location("Q0").initial();
    q.location("Q1");
    q.edge("Q0", "Q1").update("v = 0");
    q.edge("Q1", "Q0");
    let net = b.build().unwrap();
    same_count(&net);
}

#[test]
fn broadcast_with_optional_receivers() {
    let mut b = NetworkBuilder::new();
    b.int("n", 0, 3, 0).channel("go", ChannelKind::BROADCAST);
    let s = b.automaton("S");
    s.location("S0").initial();
    s.edge("S0", "S0").sync("go!").update("n = 0");
    let r = b.template("R");
    r.param("i", 1, 3);
    r.int("k", 0, 2, 0);
    r.location("R0").initial();
    r.location("R1");
    r.edge("R0", "R1")
        .guard("n < i")
        .sync("go?")
        .update("n = n + 1; k = k + 1 > 2 ? 0 : k + 1");
    r.edge("R0", "R0").guard("k == 1").sync("go?");
    r.edge("R1", "R0");
    b.instance("S", Vec::<i64>::new()).instances("R");
    let net = b.build().unwrap();
    same_count(&net);
}

#[test]
fn binary_sync_on_channel_arrays_with_select() {
    let mut b = NetworkBuilder::new();
    b.int_array("a", 0, 3, 3, [0])
        .channel_array("c", ChannelKind::BINARY, 3)
        .channel("u", ChannelKind::URGENT);
    let s = b.automaton("S");
    s.location("S0").initial();
    s.location("S1");
    s.edge("S0", "S1")
        .select("i", 0, 2)
        .guard("a[i] < 3")
        .sync("c[i]!")
        .update("a[i] = a[i] + 1");
    s.edge("S1", "S0").sync("u!");
    let r = b.automaton("R");
    r.clock("x");
    r.location("R0").initial();
    r.location("R1");
    r.edge("R0", "R1")
        .select("j", 0, 2)
        .sync("c[j]?")
        .update("a[(j + 1) % 3] = 0; x = 0");
    r.edge("R1", "R0").guard("x >= 1").sync("u?");
    let net = b.build().unwrap();
    same_count(&net);
}

#[test]
fn tables_functions_and_loops() {
    let mut b = NetworkBuilder::new();
    b.table("T", vec![3, -1, 4, 1, -5, 9])
        .int("x", -10, 10, 0)
        .int("y", 0, 5, 0)
        .function(
            FunctionSpec::new("f")
                .param("a", Type::Int)
                .returns(Type::Int)
                .body("let s = 0; for i in 0..=2 { if a > i { s = s + T[i + a % 3]; } } if s < -10 { return -10; } return min(s, 10);"),
        )
        .function(
            FunctionSpec::new("g")
                .param("d", Type::Int)
                .body("x = f(d) / 2; if x < 0 { y = abs(x) % 6; } else { y = max(y - 1, 0); }"),
        );
    let p = b.automaton("P");
    p.location("A").initial();
    p.edge("A", "A")
        .select("d", 0, 3)
        .guard("d != y")
        .update("g(d)");
    p.edge("A", "A")
        .guard("x * y > -20 && x - y != 3")
        .update("x = -x / 3 + y");
    let net = b.build().unwrap();
    same_count(&net);
}

/// The depth of the model error `net` meets, the same for every option set.
fn fault_depth(net: &Network) -> usize {
    let mut depth = None;
    for so in all_options() {
        let mut c = SymbolicChecker::with_options(net, Options::new(), so.clone()).unwrap();
        let want = oracle(net, c.caps()).expect_err("the model should fault");
        match c.reachable_states() {
            Err(CheckError::Fault(report)) => {
                assert_eq!(report.trace.steps.len(), want, "fault depth, {so:?}");
            }
            other => panic!("expected a fault, got {other:?}"),
        }
        depth = Some(want);
    }
    depth.unwrap_or(0)
}

#[test]
fn faults_are_found_at_the_shallowest_layer() {
    // Out of range.
    let mut b = NetworkBuilder::new();
    b.int("v", 0, 3, 0);
    let p = b.automaton("P");
    p.location("A").initial();
    p.edge("A", "A").update("v = v + 1");
    fault_depth(&b.build().unwrap());
    // Division by zero in a guard, only after some steps.
    let mut b = NetworkBuilder::new();
    b.int("v", -3, 3, 3);
    let p = b.automaton("P");
    p.location("A").initial();
    p.edge("A", "A").guard("v > -3").update("v = v - 1");
    p.location("B");
    p.edge("A", "B").guard("10 / v > 2");
    fault_depth(&b.build().unwrap());
    // Index out of bounds in a table read, short circuit respected.
    let mut b = NetworkBuilder::new();
    b.table("T", vec![1, 2]).int("i", 0, 4, 0);
    let p = b.automaton("P");
    p.location("A").initial();
    p.edge("A", "A").guard("i < 4").update("i = i + 1");
    p.edge("A", "A").guard("i != 3 && T[i % 3] > 0");
    fault_depth(&b.build().unwrap());
    // Division by zero in an invariant after ticks, behind a committed step.
    let mut b = NetworkBuilder::new();
    b.clock("x").int("v", 0, 2, 2);
    let p = b.automaton("P");
    p.location("A").initial().invariant("x <= 6 / v");
    p.location("C").committed();
    p.edge("A", "C").guard("x == 2");
    p.edge("C", "A").update("v = v - 1");
    fault_depth(&b.build().unwrap());
}

#[test]
fn deadlock_and_time_locks() {
    let mut b = NetworkBuilder::new();
    b.clock("t");
    let p = b.automaton("P");
    p.location("A").initial().invariant("t <= 2");
    p.location("B");
    p.location("C").invariant("t <= 1");
    p.edge("A", "B").guard("t == 2");
    p.edge("B", "C").update("t = 0");
    let net = b.build().unwrap();
    same_count(&net);
    let mut c = SymbolicChecker::new(&net).unwrap();
    // C is a time-lock once t = 1: deadlock is reachable.
    let v = c
        .check_formula("E<> deadlock", &Formula::Ef(Box::new(Formula::Deadlock)))
        .unwrap();
    assert!(v.holds());
    // A<> C fails only by staying in B forever.
    let v = c
        .check_formula("A<> P.C", &Formula::Af(Box::new(at(&net, "P", "C"))))
        .unwrap();
    assert!(!v.holds());
    let (_, trace) = v.trace.expect("a lasso");
    assert!(trace.loop_start.is_some());
    // With time divergence, B is left eventually? No: staying in B ticks forever.
    let mut c = SymbolicChecker::with_options(
        &net,
        Options::new().time_divergence(true),
        SymbolicOptions::new(),
    )
    .unwrap();
    let v = c
        .check_formula("A<> P.C", &Formula::Af(Box::new(at(&net, "P", "C"))))
        .unwrap();
    assert!(!v.holds());
    // E[] P.A fails: A must be left by t = 2; with fairness too.
    let v = c
        .check_formula("E[] P.A", &Formula::Eg(Box::new(at(&net, "P", "A"))))
        .unwrap();
    assert!(!v.holds());
    let _ = BinOp::Add;
}

/// Every query, on both engines, with and without time divergence: same
/// verdict, same number of satisfying states, same trace kind and length.
fn same_verdicts(net: &Network, queries: &[&str]) {
    use clocksmith_symbolic::explicit::ExplicitChecker;
    for fair in [false, true] {
        let opts = Options::new().time_divergence(fair);
        for so in all_options() {
            // One pair of checkers for all the queries: each query has its
            // own caps, so earlier ones do not matter.
            let mut e = ExplicitChecker::with_options(net, opts.clone()).unwrap();
            let mut s = SymbolicChecker::with_options(net, opts.clone(), so).unwrap();
            for q in queries {
                let f = Formula::parse(net, q).unwrap();
                let ve = e.check_formula(q, &f).unwrap();
                let vs = s.check_formula(q, &f).unwrap();
                assert_eq!(vs.holds, ve.holds, "{q} (fair: {fair})");
                // A goal-directed verdict before the reachable set is
                // known has no count (0).
                if vs.reachable_states != 0u32.into() {
                    assert_eq!(vs.reachable_states, ve.reachable_states, "{q}");
                }
                let ce = e.count_satisfying(&f).unwrap();
                let cs = s.count_satisfying(&f).unwrap();
                assert_eq!(cs, ce, "satisfying states of {q} (fair: {fair})");
                assert_eq!(
                    vs.trace.as_ref().map(|t| t.0),
                    ve.trace.as_ref().map(|t| t.0),
                    "trace kind of {q} (fair: {fair})"
                );
                if let (Some((_, ts)), Some((_, te))) = (&vs.trace, &ve.trace) {
                    if te.loop_start.is_none() {
                        assert_eq!(ts.steps.len(), te.steps.len(), "witness length of {q}");
                    }
                }
            }
        }
    }
}

#[test]
fn ctl_agrees_with_the_explicit_checker_on_fischer() {
    let net = fischer(3, 2);
    same_verdicts(
        &net,
        &[
            "A[] not (P(1).cs and P(2).cs)",
            "E<> P(1).cs and P(2).wait",
            "E<> deadlock",
            "A<> P(1).cs",
            "E[] P(1).A",
            "P(1).req --> P(1).wait",
            "P(1).wait --> P(1).cs",
            "A[] (P(1).req imply E<> P(1).cs)",
            "EX P(1).req",
            "AX P(1).req",
            "E[ P(1).A U P(2).cs ]",
            "A[ not P(1).cs U P(1).req ]",
            "AG EF P(1).A",
            "EG (P(1).x <= 2)",
            "E<> P(1).x > 5 and P(1).wait",
            "A[] (P(2).req imply P(2).x <= 2)",
        ],
    );
}

#[test]
fn ctl_agrees_on_urgent_committed_and_time_locks() {
    let mut b = NetworkBuilder::new();
    b.int("v", 0, 5, 0)
        .clock("t")
        .channel("u", ChannelKind::URGENT);
    let p = b.automaton("P");
    p.location("A").initial().invariant("t <= 3");
    p.location("B").committed();
    p.location("C").urgent();
    p.location("D").invariant("t <= 1");
    p.edge("A", "B").guard("t >= 1").update("v = v + 1");
    p.edge("B", "C").update("v = v + 1");
    p.edge("C", "A").guard("v < 4").update("t = 0");
    p.edge("C", "D").guard("v >= 4").update("t = 0");
    let q = b.automaton("Q");
    q.location("Q0").initial();
    q.location("Q1");
    q.edge("Q0", "Q1").guard("v == 2").sync("u!");
    q.edge("Q1", "Q0").update("v = 0");
    let r = b.automaton("R");
    r.location("R0").initial();
    r.edge("R0", "R0").sync("u?");
    let net = b.build().unwrap();
    same_count(&net);
    same_verdicts(
        &net,
        &[
            "E<> deadlock",
            "A[] not deadlock",
            "A<> P.D",
            "E[] not P.D",
            "A<> Q.Q1",
            "P.A --> P.C",
            "EX P.B",
            "AX P.B",
            "A[ P.A U P.B ]",
            "E<> P.D and t >= 1",
            "AG (P.B imply AX P.C)",
        ],
    );
}

#[test]
fn a_faulting_query_is_a_model_error_with_a_trace() {
    use clocksmith_symbolic::explicit::ExplicitChecker;
    use clocksmith_symbolic::semantics::FaultSite;
    let mut b = NetworkBuilder::new();
    b.int("v", 0, 3, 3);
    let p = b.automaton("P");
    p.location("A").initial();
    p.edge("A", "A").guard("v > 0").update("v = v - 1");
    let net = b.build().unwrap();
    let q = "E<> 6 / v == 3";
    let f = Formula::parse(&net, q).unwrap();
    let mut s = SymbolicChecker::new(&net).unwrap();
    let mut e = ExplicitChecker::new(&net).unwrap();
    let (Err(CheckError::Fault(rs)), Err(CheckError::Fault(re))) =
        (s.check_formula(q, &f), e.check_formula(q, &f))
    else {
        panic!("both engines should report the fault");
    };
    assert_eq!(rs.fault.site, FaultSite::Query);
    assert_eq!(rs.fault, re.fault);
    assert_eq!(rs.trace.steps.len(), 3);
}

#[test]
fn work_limits_end_a_check_with_an_error() {
    use clocksmith_symbolic::check::Limit;
    use std::sync::atomic::AtomicBool;
    use std::sync::Arc;
    use std::time::Duration;
    let net = fischer(6, 10);
    let small = Options::new().max_nodes(20_000);
    let r = SymbolicChecker::with_options(&net, small, SymbolicOptions::new())
        .and_then(|mut c| c.reachable_states());
    assert!(
        matches!(
            r,
            Err(CheckError::Limit {
                limit: Limit::Nodes(_),
                ..
            })
        ),
        "{r:?}"
    );
    // The timeout holds from the encoding on.
    let quick = Options::new().timeout(Duration::from_millis(1));
    let r = SymbolicChecker::with_options(&net, quick, SymbolicOptions::new())
        .and_then(|mut c| c.reachable_states());
    match r {
        Err(CheckError::Limit {
            limit: Limit::Timeout(_),
            progress,
        }) => assert!(
            progress.contains("reachability layer") || progress.contains("encoding"),
            "{progress}"
        ),
        other => panic!("{other:?}"),
    }
    let flag = Arc::new(AtomicBool::new(true));
    let r =
        SymbolicChecker::with_options(&net, Options::new().cancel(flag), SymbolicOptions::new())
            .and_then(|mut c| c.reachable_states());
    assert!(matches!(
        r,
        Err(CheckError::Limit {
            limit: Limit::Cancelled,
            ..
        })
    ));
}

/// Each question is answered with its own clock caps (the model's raised
/// by that query's constants, `Formula::clock_caps`): asking the same
/// queries in another order, or between calls of `reachable_states()`,
/// gives the same verdicts, counts and traces on both engines as a checker
/// built afresh for each question — here with queries comparing the clocks
/// with larger constants than the model does.
#[test]
fn answers_do_not_depend_on_the_order_of_questions() {
    use clocksmith_symbolic::explicit::ExplicitChecker;
    use clocksmith_symbolic::trace::replay;
    use num_bigint::BigUint;
    let mut b = NetworkBuilder::new();
    b.clock("y"); // never compared in the model: capped at 1
    let p = b.automaton("P");
    p.clock("x");
    p.location("A").initial().invariant("x <= 2");
    p.location("B");
    p.edge("A", "B").guard("x == 2");
    let net = b.build().unwrap();
    let queries = [
        "E<> P.B and P.x > 5",
        "E<> y == 4",
        "A[] (P.B imply y <= 3)",
        "P.A --> P.B",
        "E[] (P.A or P.x >= 2 or P.x > 9)",
        "A<> P.B",
    ];
    let formulas: Vec<Formula> = queries
        .iter()
        .map(|q| Formula::parse(&net, q).unwrap())
        .collect();
    // (holds, reachable states, satisfying states, trace kind and length)
    type Answer = (bool, BigUint, BigUint, Option<(TraceKind, usize)>);
    let ask = |c: &mut dyn Checker, i: usize| -> Answer {
        let (q, f) = (queries[i], &formulas[i]);
        let v = c.check_formula(q, f).unwrap();
        let trace = v.trace.as_ref().map(|(kind, t)| {
            replay(&net, &f.clock_caps(&net), t).unwrap();
            (*kind, t.steps.len())
        });
        let count = c.count_satisfying(f).unwrap();
        (v.holds, v.reachable_states, count, trace)
    };
    // The model's caps give 5 states; the queries' caps more, and each of
    // them its own number (the semantics' breadth-first search agrees).
    let model_states = oracle(&net, &Semantics::model_caps(&net)).unwrap();
    assert_eq!(model_states, 5);
    let states: Vec<usize> = formulas
        .iter()
        .map(|f| oracle(&net, &f.clock_caps(&net)).unwrap())
        .collect();
    assert_eq!(states, [8, 7, 6, 5, 12, 5]);

    // On the full space, whose counts the oracle gives.
    let full = Options::new().full_space();
    let fresh: Vec<Answer> = (0..queries.len())
        .map(|i| {
            ask(
                &mut ExplicitChecker::with_options(&net, full.clone()).unwrap(),
                i,
            )
        })
        .collect();
    let holds: Vec<bool> = fresh.iter().map(|a| a.0).collect();
    assert_eq!(holds, [true, true, false, true, true, true]);
    for (a, n) in fresh.iter().zip(&states) {
        assert_eq!(a.1, BigUint::from(*n));
    }

    let forward: Vec<usize> = (0..queries.len()).collect();
    let backward: Vec<usize> = forward.iter().rev().copied().collect();
    let shuffled = vec![4, 1, 5, 0, 3, 2, 4, 0];
    // On both spaces; `reachable_states()` counts the full one either way.
    // Every verdict counts its space: no goal-directed answer before the
    // reachable set is known, whose count would be 0.
    for (fair, reduced) in [(false, false), (true, false), (false, true), (true, true)] {
        let options = Options::new()
            .active_clocks(reduced)
            .time_divergence(fair)
            .goal_directed(false);
        let fresh: Vec<Answer> = (0..queries.len())
            .map(|i| {
                let mut c = ExplicitChecker::with_options(&net, options.clone()).unwrap();
                ask(&mut c, i)
            })
            .collect();
        // `None`: the explicit checker.
        let mut engines: Vec<Option<SymbolicOptions>> = vec![None];
        engines.extend(all_options().into_iter().map(Some));
        for engine in &engines {
            let name = format!("{engine:?}");
            for order in [&forward, &backward, &shuffled] {
                let mut c: Box<dyn Checker> = match engine {
                    None => Box::new(ExplicitChecker::with_options(&net, options.clone()).unwrap()),
                    Some(so) => Box::new(
                        SymbolicChecker::with_options(&net, options.clone(), so.clone()).unwrap(),
                    ),
                };
                for &i in order {
                    assert_eq!(
                        c.reachable_states().unwrap(),
                        BigUint::from(model_states),
                        "{name}, fair: {fair}, reduced: {reduced}"
                    );
                    let a = ask(c.as_mut(), i);
                    assert_eq!(
                        a, fresh[i],
                        "{name}, `{}` in order {order:?}, fair: {fair}, reduced: {reduced}",
                        queries[i]
                    );
                }
            }
        }
    }
}
