//! Tests of the generators, the printer, the harness and the shrinker, on
//! their own (with stand-in checkers: no engine needed).

use super::gen_net::QUERY_CLOCK_CONSTANT;
use super::*;
use crate::check::{CheckError, Checker, TraceKind, Verdict};
use crate::ctl::Formula;
use crate::model::{ChannelRef, EdgeId, LocationId, Network, ProcessId, Valuation};
use crate::semantics::FaultReport;
use crate::semantics::{Fault, FaultKind, FaultSite, Participant, State, Trace, Transition};
use crate::syntax::ast::{BinOp, Expr, Query};
use num_bigint::BigUint;
use std::collections::HashSet;

const SEEDS: u64 = 3_000;

#[test]
fn generated_cases_build_resolve_and_fit_the_budget() {
    let config = GenConfig::default();
    for seed in 0..SEEDS {
        let case = gen_case(seed, &config);
        let net = case
            .net
            .build()
            .unwrap_or_else(|e| panic!("seed {seed}: {e}\n{case}"));
        for q in &case.queries {
            Formula::resolve(&net, q)
                .unwrap_or_else(|e| panic!("seed {seed}: {e}\n{}", query_text(q)));
        }
        let bound = case.net.domain_product(QUERY_CLOCK_CONSTANT);
        assert!(
            bound <= config.state_budget,
            "seed {seed}: domain product {bound}\n{case}"
        );
        assert!((1..=3).contains(&net.processes().len()));
        assert!(net.clocks().len() <= 2, "seed {seed}");
        for c in net.clocks() {
            assert!(c.max_constant <= 3, "seed {seed}: clock {}", c.name);
        }
    }
}

/// At the edges: every case builds, and the campaign does reach the ends
/// of `i64`, a variable over all of it, overflowing constants, selects at
/// the limits and a broadcast to more receivers than the symbolic encoder
/// may enumerate subsets of.
#[test]
fn cases_at_the_edges_build_and_reach_the_edges() {
    let config = GenConfig::at_the_edges();
    let (mut extreme, mut full, mut selects, mut many) = (false, false, false, false);
    for seed in 0..500 {
        let case = gen_case(seed, &config);
        let net = case
            .net
            .build()
            .unwrap_or_else(|e| panic!("seed {seed}: {e}\n{case}"));
        for q in &case.queries {
            Formula::resolve(&net, q)
                .unwrap_or_else(|e| panic!("seed {seed}: {e}\n{}", query_text(q)));
        }
        for v in net.vars() {
            extreme |= v.hi == i64::MAX || v.lo == i64::MIN;
            full |= (v.lo, v.hi) == (i64::MIN, i64::MAX);
        }
        for p in net.processes() {
            selects |= p
                .edges
                .iter()
                .any(|e| e.selects.iter().any(|s| s.hi == i64::MAX));
        }
        many |= net.processes().len() >= 17;
    }
    assert!(
        extreme && full && selects && many,
        "{extreme} {full} {selects} {many}"
    );
}

#[test]
fn generation_is_deterministic() {
    for seed in [0, 1, 17, 12345] {
        let a = gen_case(seed, &GenConfig::default());
        let b = gen_case(seed, &GenConfig::default());
        assert_eq!(a, b);
        assert_eq!(a.to_string(), b.to_string());
    }
    assert_ne!(
        gen_case(1, &GenConfig::default()),
        gen_case(2, &GenConfig::default())
    );
}

/// The features of the model language that some generated case uses.
fn features(net: &Network, desc: &NetDesc, out: &mut HashSet<String>) {
    let mut note = |s: &str| {
        out.insert(s.to_string());
    };
    for p in net.processes() {
        if !p.args.is_empty() {
            note("template instance");
        }
        for l in &p.locations {
            note(&format!("{:?} location", l.kind));
            if p.initial.len() > 1 {
                note("several initial locations");
            }
            if l.invariant.is_some() {
                note("invariant");
            }
        }
        for e in &p.edges {
            if !e.selects.is_empty() {
                note("select");
            }
            if let Some(s) = &e.sync {
                let (kind, indexed) = match &s.channel {
                    ChannelRef::Fixed(c) => (net.channel(*c).kind, false),
                    ChannelRef::Indexed { array, .. } => {
                        let a = net.channel_array(*array);
                        (net.channel(a.first).kind, true)
                    }
                };
                note(&format!("sync {kind:?} {:?}", s.direction));
                if indexed {
                    note("indexed sync");
                }
            }
            let mut exprs = vec![&e.guard];
            let mut all = vec![];
            for s in &e.update {
                s.visit_exprs(&mut |x| all.push(x.clone()));
                match s {
                    crate::model::Stmt::If { .. } => note("if"),
                    crate::model::Stmt::Reset { .. } => note("clock reset"),
                    crate::model::Stmt::CopyClock { .. } => note("clock copy"),
                    crate::model::Stmt::Call { .. } => note("effect call"),
                    crate::model::Stmt::For { .. } => note("for"),
                    crate::model::Stmt::While { .. } => note("while"),
                    _ => {}
                }
            }
            exprs.extend(all.iter());
            for x in exprs {
                x.visit(&mut |sub| match sub {
                    crate::model::Expr::Table { .. } => note("table lookup"),
                    crate::model::Expr::ClockCmp { .. } => note("clock constraint"),
                    crate::model::Expr::Call { .. } => note("function call"),
                    crate::model::Expr::Binary(op, ..) => note(&format!("{op:?}")),
                    crate::model::Expr::Cond(..) => note("?:"),
                    _ => {}
                });
            }
        }
    }
    for c in net.clocks() {
        note(if c.name.contains('.') {
            "local clock"
        } else {
            "global clock"
        });
    }
    for v in net.vars() {
        note(if v.owner.is_some() {
            "local variable"
        } else {
            "global variable"
        });
        if v.array.is_some() {
            note("array");
        }
    }
    if desc
        .decls
        .iter()
        .any(|d| matches!(d, DeclDesc::Const { .. }))
    {
        note("constant");
    }
}

fn query_features(q: &Query, out: &mut HashSet<String>) {
    let name = format!("{q:?}");
    let head = name.split('(').next().unwrap_or_default().to_string();
    out.insert(format!("query {head}"));
    let mut children = vec![];
    match q {
        Query::Atom(_) | Query::Deadlock => {}
        Query::Not(a)
        | Query::Ex(a)
        | Query::Ax(a)
        | Query::Ef(a)
        | Query::Af(a)
        | Query::Eg(a)
        | Query::Ag(a) => children.push(a),
        Query::And(a, b)
        | Query::Or(a, b)
        | Query::Imply(a, b)
        | Query::Eu(a, b)
        | Query::Au(a, b)
        | Query::LeadsTo(a, b) => {
            children.push(a);
            children.push(b)
        }
    }
    for c in children {
        query_features(c, out);
    }
}

#[test]
fn generated_cases_use_every_feature() {
    let mut seen = HashSet::new();
    for seed in 0..500 {
        let case = gen_case(seed, &GenConfig::default());
        let net = case.net.build().unwrap();
        features(&net, &case.net, &mut seen);
        for q in &case.queries {
            query_features(q, &mut seen);
        }
    }
    let mut wanted: Vec<String> = [
        "template instance",
        "Normal location",
        "Urgent location",
        "Committed location",
        "invariant",
        "select",
        "indexed sync",
        "if",
        "for",
        "clock reset",
        "clock copy",
        "several initial locations",
        "effect call",
        "function call",
        "table lookup",
        "clock constraint",
        "?:",
        "local clock",
        "global clock",
        "local variable",
        "global variable",
        "array",
        "constant",
        "Add",
        "Sub",
        "Mul",
        "Div",
        "Rem",
        "And",
        "Or",
        "Imply",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect();
    for kind in [
        "BINARY",
        "BROADCAST",
        "URGENT",
        "URGENT_BROADCAST",
        "RENDEZVOUS",
    ] {
        let k = match kind {
            "BINARY" => crate::model::ChannelKind::BINARY,
            "RENDEZVOUS" => crate::model::ChannelKind::RENDEZVOUS,
            "BROADCAST" => crate::model::ChannelKind::BROADCAST,
            "URGENT" => crate::model::ChannelKind::URGENT,
            _ => crate::model::ChannelKind::URGENT_BROADCAST,
        };
        wanted.push(format!("sync {k:?} Send"));
        wanted.push(format!("sync {k:?} Receive"));
    }
    for op in [
        "Atom", "Deadlock", "Not", "And", "Or", "Imply", "Ex", "Ax", "Ef", "Af", "Eg", "Ag", "Eu",
        "Au", "LeadsTo",
    ] {
        wanted.push(format!("query {op}"));
    }
    let missing: Vec<_> = wanted.iter().filter(|w| !seen.contains(*w)).collect();
    assert!(missing.is_empty(), "never generated: {missing:?}");
}

#[test]
fn printers_parenthesise_everything() {
    let e = Expr::name("a")
        .binary(BinOp::Add, Expr::Int(-2))
        .binary(BinOp::Le, Expr::name("T").index(Expr::Int(1)));
    assert_eq!(expr_text(&e), "((a + (-2)) <= T[1])");
    let q = Query::LeadsTo(
        Box::new(Query::Atom(Expr::Bool(true))),
        Box::new(Query::Eu(
            Box::new(Query::Deadlock),
            Box::new(Query::Ag(Box::new(Query::Atom(Expr::name("f"))))),
        )),
    );
    assert_eq!(query_text(&q), "(true) --> (E[(deadlock) U (A[] (f))])");
    let s = vec![crate::syntax::ast::Stmt::If {
        cond: Expr::name("f"),
        then: vec![crate::syntax::ast::Stmt::Assign {
            target: Expr::name("a"),
            op: crate::syntax::ast::AssignOp::Add,
            value: Expr::Int(1),
        }],
        otherwise: vec![],
    }];
    assert_eq!(stmts_text(&s), "if f { a += 1; }");
}

#[test]
fn a_case_prints_as_builder_code() {
    let text = gen_case(3, &GenConfig::default()).to_string();
    assert!(
        text.starts_with("// clocksmith test case, seed 3\n"),
        "{text}"
    );
    assert!(
        text.contains("let mut b = NetworkBuilder::new();"),
        "{text}"
    );
    assert!(text.contains(".initial()"), "{text}");
    assert!(text.contains("let net = b.build()?;"), "{text}");
    assert!(text.contains("let queries = ["), "{text}");
}

// ---- stand-in checkers ----

/// A checker that answers from the network's shape, optionally wrong on
/// networks with a broadcast synchronisation, optionally faulting.
struct Fake<'n> {
    net: &'n Network,
    wrong_on_broadcast: bool,
    bad_trace: bool,
}

impl Fake<'_> {
    fn shape(&self) -> u64 {
        let edges: usize = self.net.processes().iter().map(|p| p.edges.len()).sum();
        let broadcast = self.net.processes().iter().any(|p| {
            p.edges.iter().any(|e| {
                matches!(&e.sync, Some(s) if matches!(s.channel, ChannelRef::Fixed(c)
                    if self.net.channel(c).kind.broadcast))
            })
        });
        let bug = (self.wrong_on_broadcast && broadcast) as u64;
        10 * self.net.processes().len() as u64 + edges as u64 + 1000 * bug
    }
}

impl Checker for Fake<'_> {
    fn network(&self) -> &Network {
        self.net
    }
    fn check_formula(&mut self, text: &str, _: &Formula) -> Result<Verdict, CheckError> {
        let mut initial = initial_state(self.net);
        if self.bad_trace {
            initial.locations.push(LocationId(0));
        }
        let holds = self.shape().is_multiple_of(2);
        let reachable = BigUint::from(self.shape());
        let mut v = Verdict::new(self.net, text, holds, reachable, None, Default::default());
        // Set after construction: a bad trace need not render.
        v.trace = Some((
            TraceKind::Witness,
            Trace {
                initial,
                steps: vec![],
                loop_start: None,
            },
        ));
        Ok(v)
    }
    fn check_value(&mut self, _: &str, _: &crate::ctl::ValueQuery) -> Result<Verdict, CheckError> {
        Err(CheckError::Internal(
            "the fake engine answers no value query".into(),
        ))
    }
    fn count_satisfying(&mut self, _: &Formula) -> Result<BigUint, CheckError> {
        Ok(BigUint::from(self.shape() / 2))
    }
    fn reachable_states(&mut self) -> Result<BigUint, CheckError> {
        Ok(BigUint::from(self.shape()))
    }
    fn explored_states(&mut self) -> Result<(BigUint, crate::check::StateSpace), CheckError> {
        Ok((BigUint::from(self.shape()), crate::check::StateSpace::Full))
    }
    fn synthesize_formula(
        &mut self,
        text: &str,
        f: &Formula,
    ) -> Result<crate::check::Synthesis, CheckError> {
        let holds = self.check_formula(text, f)?.holds;
        let holding = if holds {
            vec![Valuation(vec![])]
        } else {
            vec![]
        };
        Ok(crate::check::Synthesis::new(
            text,
            &[],
            holding,
            vec![],
            1,
            Default::default(),
        ))
    }
    fn check_valuation_formula(
        &mut self,
        text: &str,
        f: &Formula,
        _: &Valuation,
    ) -> Result<Verdict, CheckError> {
        self.check_formula(text, f)
    }
}

fn fake(name: &str, wrong_on_broadcast: bool, bad_trace: bool) -> Engine {
    Engine::new(name, move |net| {
        Ok(Box::new(Fake {
            net,
            wrong_on_broadcast,
            bad_trace,
        }))
    })
}

#[test]
fn agreeing_engines_pass_a_campaign() {
    let engines = [fake("a", false, false), fake("b", false, false)];
    let stats =
        run_campaign(0, 200, &GenConfig::default(), &engines).unwrap_or_else(|f| panic!("{f}"));
    assert_eq!(stats.cases, 200);
}

#[test]
fn a_disagreement_is_found_and_shrunk() {
    let engines = [fake("right", false, false), fake("wrong", true, false)];
    let failure = run_campaign(0, 500, &GenConfig::default(), &engines)
        .expect_err("the wrong engine must be caught");
    let CampaignFailure::Disagreement { shrunk, .. } = &failure else {
        panic!("{failure}");
    };
    assert_eq!(
        shrunk.disagreement.question,
        Question::ReachableStates,
        "{failure}"
    );
    // Minimal: one process, one edge (the broadcast send or receive), one
    // declaration (the channel), no query, nothing else.
    let net = &shrunk.case.net;
    assert_eq!(net.system.len(), 1, "{failure}");
    assert_eq!(net.templates.len(), 1, "{failure}");
    let t = &net.templates[0];
    assert_eq!(t.edges.len(), 1, "{failure}");
    let e = &t.edges[0];
    assert!(
        e.guard.is_none() && e.update.is_empty() && e.selects.is_empty(),
        "{failure}"
    );
    assert_eq!(t.locations.len(), 1, "{failure}");
    assert_eq!(net.decls.len(), 1, "{failure}");
    assert!(shrunk.case.queries.is_empty(), "{failure}");
    assert!(t.params.is_empty(), "{failure}");
    let text = failure.to_string();
    assert!(text.contains("CLOCKSMITH_SEED="), "{text}");
    assert!(
        matches!(&net.decls[0], DeclDesc::Channel { kind, .. } | DeclDesc::ChannelArray { kind, .. } if kind.broadcast),
        "{failure}"
    );
}

/// A checker reporting one model error, with a given trace, for everything.
struct Faulty<'n> {
    net: &'n Network,
    trace: Trace,
}

impl Faulty<'_> {
    fn fault<T>(&self) -> Result<T, CheckError> {
        Err(CheckError::Fault(Box::new(FaultReport::new(
            self.net,
            Fault {
                kind: FaultKind::DivisionByZero,
                site: FaultSite::Tick,
            },
            self.trace.clone(),
        ))))
    }
}

impl Checker for Faulty<'_> {
    fn network(&self) -> &Network {
        self.net
    }
    fn check_formula(&mut self, _: &str, _: &Formula) -> Result<Verdict, CheckError> {
        self.fault()
    }
    fn check_value(&mut self, _: &str, _: &crate::ctl::ValueQuery) -> Result<Verdict, CheckError> {
        self.fault()
    }
    fn count_satisfying(&mut self, _: &Formula) -> Result<BigUint, CheckError> {
        self.fault()
    }
    fn reachable_states(&mut self) -> Result<BigUint, CheckError> {
        self.fault()
    }
    fn explored_states(&mut self) -> Result<(BigUint, crate::check::StateSpace), CheckError> {
        self.fault()
    }
    fn synthesize_formula(
        &mut self,
        _: &str,
        _: &Formula,
    ) -> Result<crate::check::Synthesis, CheckError> {
        self.fault()
    }
    fn check_valuation_formula(
        &mut self,
        _: &str,
        _: &Formula,
        _: &Valuation,
    ) -> Result<Verdict, CheckError> {
        self.fault()
    }
}

/// `L0 -> L1` then a fault in `L1`; `L0 -> M1 -> M2` then a fault in `M2`.
fn two_faults() -> Network {
    let mut b = crate::model::NetworkBuilder::new();
    b.int("a", 0, 1, 0);
    let t = b.automaton("A");
    t.location("L0").initial();
    for l in ["L1", "M1", "M2"] {
        t.location(l);
    }
    let bump = || {
        vec![crate::syntax::ast::Stmt::Assign {
            target: Expr::name("a"),
            op: crate::syntax::ast::AssignOp::Add,
            value: Expr::Int(2),
        }]
    };
    t.edge("L0", "L1");
    t.edge("L1", "L1").update(bump());
    t.edge("L0", "M1");
    t.edge("M1", "M2");
    t.edge("M2", "M2").update(bump());
    b.build().unwrap()
}

/// The run taking edges `e` to locations `l`, for each `(e, l)`.
fn run_to(steps: &[(u32, u32)]) -> Trace {
    let at = |l: u32| State {
        locations: vec![LocationId(l)],
        vars: vec![0],
        clocks: vec![],
    };
    let action = |e: u32| Transition::Action {
        channel: None,
        participants: vec![Participant {
            process: ProcessId(0),
            edge: EdgeId(e),
            selects: vec![],
        }],
    };
    Trace {
        initial: at(0),
        steps: steps.iter().map(|(e, l)| (action(*e), at(*l))).collect(),
        loop_start: None,
    }
}

#[test]
fn model_errors_agree_only_at_the_same_depth() {
    let net = two_faults();
    let near = run_to(&[(0, 1)]);
    let far = run_to(&[(2, 2), (3, 3)]);
    let compare_two = |a: &Trace, b: &Trace| {
        let mut x = Faulty {
            net: &net,
            trace: a.clone(),
        };
        let mut y = Faulty {
            net: &net,
            trace: b.clone(),
        };
        let mut engines: Vec<(&str, &mut dyn Checker)> = vec![("x", &mut x), ("y", &mut y)];
        compare(&net, &[], &mut engines)
    };
    let agreed = compare_two(&near, &near).unwrap();
    assert_eq!(agreed.fault_depth, Some(1));
    let d = compare_two(&near, &far).unwrap_err();
    assert_eq!(d.question, Question::ReachableStates, "{d}");
    assert!(d.to_string().contains("model error at depth 2"), "{d}");
    // A run that ends where the model does not fault is not a fault trace.
    let d = compare_two(&run_to(&[(2, 2)]), &near).unwrap_err();
    assert!(matches!(d.question, Question::BadTrace { .. }), "{d}");
    assert!(d.to_string().contains("does not fault"), "{d}");
}

#[test]
fn a_bad_trace_is_a_disagreement() {
    let engines = [fake("a", false, true)];
    let failure = run_campaign(0, 5, &GenConfig::default(), &engines).unwrap_err();
    let CampaignFailure::Disagreement { disagreement, .. } = &failure else {
        panic!("{failure}");
    };
    assert!(
        matches!(&disagreement.question, Question::BadTrace { engine, .. } if engine == "a"),
        "{failure}"
    );
}

#[test]
fn a_panicking_engine_is_reported() {
    let engines = [Engine::new(
        "boom",
        |_net| -> Result<Box<dyn Checker>, CheckError> { panic!("engine exploded") },
    )];
    let failure = run_campaign(0, 1, &GenConfig::default(), &engines).unwrap_err();
    assert!(failure.to_string().contains("engine exploded"), "{failure}");
}

// ---- trace shape checks on a hand-made network ----

fn two_location_net() -> Network {
    let mut b = crate::model::NetworkBuilder::new();
    b.clock("x");
    let t = b.automaton("A");
    t.location("L0")
        .initial()
        .invariant(Expr::name("x").binary(BinOp::Le, Expr::Int(2)));
    t.location("L1");
    t.edge("L0", "L1")
        .guard(Expr::name("x").binary(BinOp::Ge, Expr::Int(1)));
    b.build().unwrap()
}

fn state(loc: u32, x: i64) -> State {
    State {
        locations: vec![LocationId(loc)],
        vars: vec![],
        clocks: vec![x],
    }
}

fn step_a() -> Transition {
    Transition::Action {
        channel: None,
        participants: vec![Participant {
            process: ProcessId(0),
            edge: EdgeId(0),
            selects: vec![],
        }],
    }
}

#[test]
fn trace_checks_accept_runs_and_reject_impossible_steps() {
    let net = two_location_net();
    let caps = [vec![3]];
    let run = Trace {
        initial: state(0, 0),
        steps: vec![
            (Transition::Tick, state(0, 1)),
            (step_a(), state(1, 1)),
            (Transition::Tick, state(1, 2)),
            (Transition::Tick, state(1, 3)),
            (Transition::Tick, state(1, 3)),
        ],
        loop_start: Some(4),
    };
    check_trace(&net, &run, &caps, true).unwrap();
    assert!(
        check_trace(&net, &run, &caps, false).is_err(),
        "no lasso to a fault"
    );

    let mut bad_tick = run.clone();
    bad_tick.steps[0].1 = state(0, 2);
    assert!(check_trace(&net, &bad_tick, &caps, true).is_err());

    let mut bad_action = run.clone();
    bad_action.steps[1].1 = state(0, 1);
    assert!(check_trace(&net, &bad_action, &caps, true).is_err());

    let mut bad_start = run.clone();
    bad_start.initial = state(1, 0);
    assert!(check_trace(&net, &bad_start, &caps, true).is_err());

    let mut bad_loop = run.clone();
    bad_loop.loop_start = Some(1);
    assert!(check_trace(&net, &bad_loop, &caps, true).is_err());

    // A time-lock: `x <= 0` forbids the tick, and there is no edge.
    let mut b = crate::model::NetworkBuilder::new();
    b.clock("x");
    b.automaton("A")
        .location("L0")
        .initial()
        .invariant(Expr::name("x").binary(BinOp::Le, Expr::Int(0)));
    let locked = b.build().unwrap();
    let stutter = Trace {
        initial: state(0, 0),
        steps: vec![(Transition::Stutter, state(0, 0))],
        loop_start: Some(0),
    };
    check_trace(&locked, &stutter, &[vec![1]], true).unwrap();
    let mut prefix = stutter.clone();
    prefix.loop_start = None;
    check_trace(&locked, &prefix, &[vec![1]], true).unwrap();
    let mut bad_stutter = stutter.clone();
    bad_stutter.steps[0].1 = state(0, 1);
    assert!(check_trace(&locked, &bad_stutter, &[vec![1]], true).is_err());
    assert!(
        check_trace(&net, &stutter, &caps, true).is_err(),
        "not a time-lock"
    );
}

#[test]
fn shrinking_terminates_on_constant_flips() {
    // A predicate that always fails: the shrinker must still stop.
    let case = gen_case(11, &GenConfig::default());
    let (small, steps, attempts) = super::shrink::shrink_by(&case, |_| true);
    assert!(
        steps > 0 && attempts < 5_000,
        "steps {steps}, attempts {attempts}"
    );
    assert!(small.to_string().len() < case.to_string().len());
}

/// `q` with every purely propositional subformula folded into one atom, as
/// the parser produces it.
fn fold_propositional(q: &Query) -> Query {
    let atom = |q: &Query| match q {
        Query::Atom(e) => Some(e.clone()),
        _ => None,
    };
    let bx = |q: Query| Box::new(q);
    let binary = |op: BinOp, a: &Query, b: &Query, rebuild: fn(Box<Query>, Box<Query>) -> Query| {
        let (a, b) = (fold_propositional(a), fold_propositional(b));
        match (atom(&a), atom(&b)) {
            (Some(x), Some(y)) => Query::Atom(x.binary(op, y)),
            _ => rebuild(bx(a), bx(b)),
        }
    };
    match q {
        Query::Atom(_) | Query::Deadlock => q.clone(),
        Query::Not(a) => {
            let a = fold_propositional(a);
            match atom(&a) {
                Some(e) => Query::Atom(Expr::Unary(crate::syntax::ast::UnOp::Not, Box::new(e))),
                None => Query::Not(bx(a)),
            }
        }
        Query::And(a, b) => binary(BinOp::And, a, b, Query::And),
        Query::Or(a, b) => binary(BinOp::Or, a, b, Query::Or),
        Query::Imply(a, b) => binary(BinOp::Imply, a, b, Query::Imply),
        Query::Ex(a) => Query::Ex(bx(fold_propositional(a))),
        Query::Ax(a) => Query::Ax(bx(fold_propositional(a))),
        Query::Ef(a) => Query::Ef(bx(fold_propositional(a))),
        Query::Af(a) => Query::Af(bx(fold_propositional(a))),
        Query::Eg(a) => Query::Eg(bx(fold_propositional(a))),
        Query::Ag(a) => Query::Ag(bx(fold_propositional(a))),
        Query::Eu(a, b) => Query::Eu(bx(fold_propositional(a)), bx(fold_propositional(b))),
        Query::Au(a, b) => Query::Au(bx(fold_propositional(a)), bx(fold_propositional(b))),
        Query::LeadsTo(a, b) => {
            Query::LeadsTo(bx(fold_propositional(a)), bx(fold_propositional(b)))
        }
    }
}

/// A printed case means what the case means: the network built from its
/// text (as the printed builder code builds it) equals the one built from
/// syntax trees, and each printed query resolves to the formula of its
/// tree. If the parser rejects all text (as a stand-in parser does), there
/// is nothing to parse, and this test checks nothing.
#[test]
fn printed_cases_parse_back() {
    if crate::syntax::parse_expr("1").is_err() {
        return;
    }
    for seed in 0..1_000 {
        let case = gen_case(seed, &GenConfig::default());
        let from_trees = case.net.build().unwrap();
        let from_text = case
            .net
            .text_builder()
            .build()
            .unwrap_or_else(|e| panic!("seed {seed}: {e}\n{case}"));
        assert!(
            from_trees == from_text,
            "seed {seed}: the text means another network\n{case}"
        );
        for q in &case.queries {
            let text = query_text(q);
            let parsed = Formula::parse(&from_trees, &text)
                .unwrap_or_else(|e| panic!("seed {seed}: `{text}`: {e}"));
            let direct = Formula::resolve(&from_trees, &fold_propositional(q)).unwrap();
            assert_eq!(parsed, direct, "seed {seed}: `{text}`");
        }
    }
}

#[test]
fn a_law_violation_is_found_and_shrunk() {
    // The stand-in counts every formula alike, so count(p) + count(not p)
    // cannot equal count(p or not p).
    let engine = fake("fake", false, false);
    let failure = run_law_campaign(0, 50, &GenConfig::without_faults(), &engine, false)
        .expect_err("the stand-in breaks a law");
    let law = "count(p) + count(not p) == count(p or not p)";
    assert_eq!(failure.violation.law, law, "{failure}");
    assert_eq!(failure.shrunk_violation.law, law, "{failure}");
    let shrunk = &failure.shrunk;
    assert_eq!(shrunk.queries.len(), 2, "{failure}");
    assert_eq!(shrunk.net.system.len(), 1, "{failure}");
    assert!(shrunk.net.decls.is_empty(), "{failure}");
    assert!(shrunk.net.templates[0].edges.is_empty(), "{failure}");
    assert!(
        failure.to_string().contains("CLOCKSMITH_SEED=0"),
        "{failure}"
    );
}
