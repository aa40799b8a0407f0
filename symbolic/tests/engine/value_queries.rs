//! Value queries (`sup{cond}: e`, `inf{cond}: e`) on both engines: values
//! reasoned by hand, clocks at their caps, witnesses that replay and reach
//! the value, and the engines' agreement on random networks.

use clocksmith_symbolic::check::{CheckError, Checker, Options, ValueBound, Verdict};
use clocksmith_symbolic::ctl::{Formula, ValueExpr, ValueQuery};
use clocksmith_symbolic::explicit::ExplicitChecker;
use clocksmith_symbolic::model::{ClockId, Expr, LocationId, Network, NetworkBuilder, VarId};
use clocksmith_symbolic::semantics::Semantics;
use clocksmith_symbolic::symbolic::SymbolicChecker;
use clocksmith_symbolic::syntax::ast::Extremum;
use clocksmith_symbolic::testing::{gen_case, GenConfig};
use clocksmith_symbolic::trace::replay;

/// `n` starts at 2; P waits 2..=3 ticks in A (invariant `x <= 3`), adds 3
/// to `n` on its way to B, and may go back to A (resetting `x`) while
/// `n < 7`: so `n` is 2 or 5 in A, 5 or 8 in B, and `x` grows without
/// bound in B (which has no invariant).
fn counter() -> Network {
    let mut b = NetworkBuilder::new();
    b.int("n", 0, 9, 2);
    b.clock("x");
    let p = b.automaton("P");
    p.location("A").initial().invariant("x <= 3");
    p.location("B");
    p.edge("A", "B").guard("x >= 2").update("n = n + 3");
    p.edge("B", "A").guard("n < 7").update("x = 0");
    b.build().unwrap()
}

/// Both engines' verdicts of `query`, which must agree on every value.
fn both(net: &Network, query: &str) -> Vec<Option<ValueBound>> {
    let mut explicit = ExplicitChecker::new(net).unwrap();
    let mut symbolic = SymbolicChecker::new(net).unwrap();
    let e = explicit.check(query).unwrap();
    let s = symbolic.check(query).unwrap();
    let q = ValueQuery::parse(net, query).unwrap();
    witnesses_reach(net, &q, &e);
    witnesses_reach(net, &q, &s);
    assert_eq!(e.reachable_states, s.reachable_states, "{query}: counts");
    let bounds = |v: &Verdict| v.values.iter().map(|x| x.bound).collect::<Vec<_>>();
    assert_eq!(bounds(&e), bounds(&s), "{query}: the engines disagree");
    assert_eq!(e.holds, s.holds);
    bounds(&e)
}

/// Every value's witness replays with the query's caps and ends in a state
/// where the condition holds and the expression has the value.
fn witnesses_reach(net: &Network, q: &ValueQuery, v: &Verdict) {
    let caps = q.clock_caps(net);
    assert_eq!(v.values.len(), q.exprs.len());
    for (i, value) in v.values.iter().enumerate() {
        let Some(bound) = value.bound else {
            assert!(value.witness.is_none());
            continue;
        };
        let n = match bound {
            ValueBound::Exact(n) | ValueBound::AtLeast(n) => n,
        };
        let trace = value.witness.as_ref().expect("a value has a witness");
        replay(net, &caps, trace).unwrap();
        let reaching = q.reaching(i, n).unwrap();
        let Formula::Ef(end) = reaching else {
            panic!("`reaching` is an E<> formula")
        };
        let Formula::Atom(e) = *end else {
            panic!("`reaching` is of an atom")
        };
        let sem = Semantics::with_caps(net, &caps);
        let holds = sem.eval(&e, trace.last()).unwrap() != 0;
        assert!(holds, "the witness of {value} does not end where it holds");
    }
}

#[test]
fn values_of_a_counter() {
    let net = counter();
    use ValueBound::{AtLeast, Exact};
    assert_eq!(both(&net, "sup: n"), [Some(Exact(8))]);
    assert_eq!(both(&net, "inf: n"), [Some(Exact(2))]);
    assert_eq!(both(&net, "sup{P.A}: n"), [Some(Exact(5))]);
    assert_eq!(both(&net, "inf{P.B}: n"), [Some(Exact(5))]);
    // In A the invariant bounds `x` by 3 (its cap is 4, exact below it).
    assert_eq!(both(&net, "sup{P.A}: x"), [Some(Exact(3))]);
    // B is entered after 2 or 3 ticks.
    assert_eq!(
        both(&net, "inf{P.B}: x, n"),
        [Some(Exact(2)), Some(Exact(5))]
    );
    // In B with `n == 8`, `x` passes every constant it is compared with.
    assert_eq!(both(&net, "sup: x"), [Some(AtLeast(4))]);
    assert_eq!(both(&net, "sup{P.B && n == 8}: x"), [Some(AtLeast(4))]);
    // A larger constant in the condition raises the cap.
    assert_eq!(both(&net, "sup{x > 10 || true}: x"), [Some(AtLeast(11))]);
    // B has no invariant: P may stay there with `n == 5` too.
    assert_eq!(both(&net, "sup{P.B && n == 5}: x"), [Some(AtLeast(4))]);
    assert_eq!(both(&net, "inf{P.A && n == 5}: x"), [Some(Exact(0))]);
    // Booleans are 0 and 1; an expression may compare a clock.
    assert_eq!(
        both(&net, "sup: P.B, x > 2"),
        [Some(Exact(1)), Some(Exact(1))]
    );
    assert_eq!(both(&net, "inf{P.A}: n * 2 - 1"), [Some(Exact(3))]);
}

#[test]
fn no_state_satisfies_the_condition() {
    let net = counter();
    assert_eq!(both(&net, "sup{n > 8}: n, x"), [None, None]);
    let v = SymbolicChecker::new(&net)
        .unwrap()
        .check("inf{n == 3}: n")
        .unwrap();
    assert!(!v.holds);
    assert!(v
        .to_string()
        .contains("no reachable state satisfies the condition"));
}

#[test]
fn verdict_shows_the_values() {
    let net = counter();
    let v = ExplicitChecker::new(&net)
        .unwrap()
        .check("sup{P.B}: n, x")
        .unwrap();
    assert!(v.holds && v.is_value() && v.trace.is_none());
    let text = v.to_string();
    assert!(
        text.starts_with("`sup{P.B}: n, x`: n = 8, x >= 4"),
        "{text}"
    );
    assert!(text.contains("witness of n = 8:"), "{text}");
}

#[test]
fn a_value_query_is_not_a_formula() {
    let net = counter();
    let err = Formula::parse(&net, "sup: n").unwrap_err();
    assert!(err.to_string().contains("value query"), "{err}");
    let mut c = ExplicitChecker::new(&net).unwrap();
    assert!(matches!(c.synthesize("inf: n"), Err(CheckError::Query(_))));
    let err = ValueQuery::parse(&net, "sup: x + 1").unwrap_err();
    assert!(err.to_string().contains("must stand alone"), "{err}");
    assert!(ValueQuery::parse(&net, "sup: E<> P.B").is_err());
}

#[test]
fn a_fault_in_the_expression_is_a_model_error() {
    let mut b = NetworkBuilder::new();
    b.int("n", 0, 2, 0);
    b.table("T", [5, 6]);
    let p = b.automaton("P");
    p.location("A").initial();
    p.edge("A", "A").guard("n < 2").update("n = n + 1");
    let net = b.build().unwrap();
    for c in [
        &mut ExplicitChecker::new(&net).unwrap() as &mut dyn Checker,
        &mut SymbolicChecker::new(&net).unwrap(),
    ] {
        match c.check("sup: T[n]") {
            Err(CheckError::Fault(r)) => assert_eq!(r.trace.steps.len(), 2),
            other => panic!("{other:?}"),
        }
        // Where the condition excludes the bad index, there is no fault.
        let v = c.check("sup{n < 2}: T[n]").unwrap();
        assert_eq!(v.values[0].bound, Some(ValueBound::Exact(6)));
    }
}

#[test]
fn parameters_take_every_valuation() {
    let mut b = NetworkBuilder::new();
    b.parameter("K", 1, 3);
    b.int("n", 0, 10, 0);
    let p = b.automaton("P");
    p.location("A").initial();
    p.edge("A", "A").guard("n < K").update("n = n + 2");
    let net = b.build().unwrap();
    // n climbs by 2 while below K: up to 2 (K = 1, 2) or 4 (K = 3).
    assert_eq!(both(&net, "sup: n"), [Some(ValueBound::Exact(4))]);
    assert_eq!(both(&net, "sup{K == 2}: n"), [Some(ValueBound::Exact(2))]);
    assert_eq!(
        both(&net, "inf{n > 0}: n + K"),
        [Some(ValueBound::Exact(3))]
    );
}

#[test]
fn engines_agree_on_random_networks() {
    let config = GenConfig::default();
    let mut checked = 0;
    for seed in 0..60 {
        let case = gen_case(seed, &config);
        let Ok(net) = case.net.build() else { continue };
        let mut exprs: Vec<ValueExpr> = (0..net.vars().len())
            .map(|i| ValueExpr::Int(Expr::Var(VarId(i as u32))))
            .collect();
        exprs.extend((0..net.clocks().len()).map(|i| ValueExpr::Clock(ClockId(i as u32))));
        if exprs.is_empty() {
            continue;
        }
        let p = net.process_ids().next().unwrap();
        let locations = net.process(p).locations.len() as u32;
        let conditions = [
            Expr::Const(1),
            Expr::At {
                process: p,
                location: LocationId(seed as u32 % locations),
            },
        ];
        for (condition, extremum) in conditions
            .into_iter()
            .zip([Extremum::Sup, Extremum::Inf])
            .chain([(Expr::Const(1), Extremum::Inf)])
        {
            let q = ValueQuery {
                extremum,
                condition,
                exprs: exprs.clone(),
            };
            let text = q.display(&net).to_string();
            let mut explicit = ExplicitChecker::with_options(&net, Options::new()).unwrap();
            let mut symbolic = SymbolicChecker::new(&net).unwrap();
            let mut reduced =
                ExplicitChecker::with_options(&net, Options::new().active_clocks(true)).unwrap();
            let e = explicit.check_value(&text, &q);
            let s = symbolic.check_value(&text, &q);
            let r = reduced.check_value(&text, &q);
            match (&e, &s) {
                (Ok(e), Ok(s)) => {
                    let bounds = |v: &Verdict| v.values.iter().map(|x| x.bound).collect::<Vec<_>>();
                    assert_eq!(bounds(e), bounds(s), "seed {seed}: `{text}`\n{case}");
                    // The active-clock reduction keeps the clocks asked about.
                    let r = r.as_ref().unwrap();
                    assert_eq!(bounds(e), bounds(r), "seed {seed}: `{text}` reduced");
                    witnesses_reach(&net, &q, r);
                    witnesses_reach(&net, &q, e);
                    witnesses_reach(&net, &q, s);
                    checked += 1;
                }
                (Err(CheckError::Fault(a)), Err(CheckError::Fault(b))) => {
                    assert_eq!(
                        a.trace.steps.len(),
                        b.trace.steps.len(),
                        "seed {seed}: `{text}`"
                    );
                }
                _ => panic!("seed {seed}: `{text}`: {e:?} vs {s:?}"),
            }
        }
    }
    assert!(checked > 30, "only {checked} value queries answered");
}

#[test]
fn uppaal_export_writes_value_queries_and_the_others_refuse_them() {
    use clocksmith_symbolic::format::{smv, tchecker, uppaal};
    let net = counter();
    let queries = ["sup{P.A}: n, x", "inf: n", "E<> P.B"];
    let xml = uppaal::export(&net, &queries).unwrap();
    let model = uppaal::import(&xml).unwrap();
    let texts: Vec<&str> = model.queries.iter().map(|q| q.text.as_str()).collect();
    // `A` is a word UPPAAL reserves: the location is renamed, in the
    // queries too.
    assert_eq!(texts, ["sup{P.A_1}: n, x", "inf: n", "E<> P.B"]);
    assert!(model.queries.iter().all(|q| q.is_checkable()));
    let again = both(&model.network, "sup{P.A_1}: n, x");
    assert_eq!(again, both(&net, "sup{P.A}: n, x"));

    let err = smv::export(&net, &["sup: n"]).unwrap_err().to_string();
    assert!(
        err.contains("value query") && err.contains("NuSMV"),
        "{err}"
    );
    let err = tchecker::export(&net, &["inf{P.B}: n"])
        .unwrap_err()
        .to_string();
    assert!(
        err.contains("value query") && err.contains("TChecker"),
        "{err}"
    );
}
