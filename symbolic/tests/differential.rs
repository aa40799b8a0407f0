// Its own binary: `.ci/run` runs it by name (`--test differential`) on the second BDD backend.
//! Differential testing: every engine answers the same questions about
//! thousands of random networks — the number of reachable states, and for
//! each random CTL query its verdict and its number of satisfying states —
//! and they must agree, model errors included (same depth of the closest
//! error). Every trace an engine returns must replay on the semantics. On a
//! disagreement the case is shrunk and printed, with its seed, as a test
//! function to paste at the end of this file.
//!
//! Four tests run the same seeds under four option sets (time divergence
//! off and on, × the symbolic checker's default and its relational
//! pre-images with chained reachability); the explicit oracle is built
//! afresh for every query in the first, so that no answer may depend on
//! the questions asked before it (see [`engines`]). Case counts — CI runs the
//! defaults, 500 cases per test, 3,000 in all, about fifteen seconds of CPU in
//! release mode:
//!
//! - `CLOCKSMITH_CASES=N` runs N cases in each test instead; a long
//!   campaign: `CLOCKSMITH_CASES=25000 cargo test --release -p
//!   clocksmith-symbolic --test differential` (100,000 comparisons, about
//!   half an hour on two busy cores);
//! - `CLOCKSMITH_SEED=S` starts at seed S (default 0), for fresh networks
//!   in another long run; a failure names its seed, and
//!   `CLOCKSMITH_SEED=S CLOCKSMITH_CASES=1` runs just that case.
//!
//! The engines are listed in [`engines`]; CI also runs this file with
//! `--features biodivine`, which adds the symbolic checker on the second
//! BDD backend.

use clocksmith_symbolic::check::{CheckError, Checker, Options, StateSpace, Synthesis, Verdict};
use clocksmith_symbolic::ctl::{Formula, QueryError};
use clocksmith_symbolic::explicit::ExplicitChecker;
use clocksmith_symbolic::model::{Network, Valuation};
use clocksmith_symbolic::symbolic::Backend;
use clocksmith_symbolic::symbolic::PreImage;
use clocksmith_symbolic::symbolic::Reachability;
use clocksmith_symbolic::symbolic::{GoalSearch, SymbolicChecker, SymbolicOptions};
use clocksmith_symbolic::syntax::ast::{BinOp, Expr, Path, ProcRef, Query};
use clocksmith_symbolic::testing::{
    cases_from_env, compare_engines, first_seed_from_env, run_campaign, run_case, Case, DeclDesc,
    Engine, GenConfig, InstanceDesc, LocationDesc, NetDesc, TemplateDesc,
};
use num_bigint::BigUint;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Arc;

/// Default number of cases per test (four tests: 2,000 cases in all).
const CASES: u64 = 500;

/// Default number of cases of the campaign at the edges of `i64`, whose
/// wide arithmetic makes each case several times slower than the others'.
const EDGE_CASES: u64 = 150;

/// The engines compared, all built with `options`: an explicit checker
/// (the oracle) and the symbolic one with [`symbolic_options`]`(alternative)`
/// — with the alternative options, also with delay-closed reachability
/// ([`Reachability::DelayClosed`]) and the default options' breadth-first
/// search, both with the blind writers' projections on small frontiers
/// too ([`SymbolicOptions::blind_frontier_nodes`]) — and, when it is compiled in
/// (`--features biodivine`), the symbolic one on the second BDD backend too. The oracle is [`FreshPerQuery`] with the
/// default symbolic options (`alternative` false), so that no answer of
/// any engine may depend on the questions asked before it, and one
/// explicit checker for all the questions with the alternative ones, so
/// that its own answers are checked too. (The explicit answers do not
/// depend on the symbolic options; both oracles in every campaign would
/// add a third to its time for nothing more.) Another engine is one more
/// line here.
fn engines(options: &Options, alternative: bool) -> Vec<Engine> {
    let symbolic = symbolic_options(alternative);
    let explicit = options.clone();
    let mut list = vec![if alternative {
        Engine::new("explicit", move |net| {
            Ok(Box::new(ExplicitChecker::with_options(
                net,
                explicit.clone(),
            )?))
        })
    } else {
        Engine::new("explicit, fresh per query", move |net| {
            Ok(Box::new(FreshPerQuery {
                net,
                options: explicit.clone(),
                last: None,
            }))
        })
    }];
    let mut configs = vec![("symbolic", symbolic.clone())];
    if alternative {
        // Projections for the blind writers on every frontier, and on
        // frontiers of more than 64 nodes (now on, now off).
        configs.push((
            "symbolic, delay-closed",
            symbolic
                .clone()
                .reachability(Reachability::DelayClosed)
                .blind_frontier_nodes(0),
        ));
        configs.push((
            "symbolic, breadth-first, blind writers' projections",
            symbolic_options(false).blind_frontier_nodes(64),
        ));
    }
    if Backend::Biodivine.is_compiled_in() {
        configs.push((
            "symbolic (biodivine)",
            symbolic.clone().backend(Backend::Biodivine),
        ));
    }
    for (name, so) in configs {
        let o = options.clone();
        list.push(Engine::new(name, move |net| {
            Ok(Box::new(SymbolicChecker::with_options(
                net,
                o.clone(),
                so.clone(),
            )?))
        }));
    }
    list
}

/// The symbolic configurations compared: the defaults (per-partition
/// pre-images), and relational pre-images everywhere with chained
/// reachability (`engine/symbolic_vs_explicit.rs` runs substitution everywhere).
/// Both with a small apply cache: the default (2^20 entries) costs more to
/// allocate than these models take to check, and no answer may depend on it.
fn symbolic_options(alternative: bool) -> SymbolicOptions {
    let small = SymbolicOptions::new().cache_capacity(1 << 10);
    if alternative {
        small
            .pre_image(PreImage::Relational)
            .reachability(Reachability::Chaining)
    } else {
        small
    }
}

/// A checker that builds a new explicit checker for every query and for
/// every question without one: an answer can depend on nothing asked
/// before, except that the count of a formula asked right after its
/// verdict (as the harness asks them) comes from the checker of that
/// verdict, which has seen that formula alone. (A new checker for the
/// count as well would explore the same graph again, for half again the
/// time of a campaign.)
struct FreshPerQuery<'n> {
    net: &'n Network,
    options: Options,
    /// The checker of the last verdict, and its formula.
    last: Option<(Formula, ExplicitChecker)>,
}

impl FreshPerQuery<'_> {
    fn checker(&mut self) -> Result<ExplicitChecker, CheckError> {
        self.last = None;
        ExplicitChecker::with_options(self.net, self.options.clone())
    }
}

impl Checker for FreshPerQuery<'_> {
    fn network(&self) -> &Network {
        self.net
    }
    fn check_formula(&mut self, text: &str, f: &Formula) -> Result<Verdict, CheckError> {
        let mut c = self.checker()?;
        let verdict = c.check_formula(text, f);
        self.last = Some((f.clone(), c));
        verdict
    }
    fn check_value(
        &mut self,
        text: &str,
        q: &clocksmith_symbolic::ctl::ValueQuery,
    ) -> Result<Verdict, CheckError> {
        self.checker()?.check_value(text, q)
    }
    fn count_satisfying(&mut self, f: &Formula) -> Result<BigUint, CheckError> {
        match self.last.take() {
            Some((g, mut c)) if g == *f => c.count_satisfying(f),
            _ => self.checker()?.count_satisfying(f),
        }
    }
    fn reachable_states(&mut self) -> Result<BigUint, CheckError> {
        self.checker()?.reachable_states()
    }
    fn explored_states(
        &mut self,
    ) -> Result<(BigUint, clocksmith_symbolic::check::StateSpace), CheckError> {
        self.checker()?.explored_states()
    }
    fn synthesize_formula(&mut self, text: &str, f: &Formula) -> Result<Synthesis, CheckError> {
        self.checker()?.synthesize_formula(text, f)
    }
    fn check_valuation_formula(
        &mut self,
        text: &str,
        f: &Formula,
        v: &Valuation,
    ) -> Result<Verdict, CheckError> {
        self.checker()?.check_valuation_formula(text, f, v)
    }
}

/// A campaign with `options` and [`engines`]`(options, alternative)`.
fn campaign(options: Options, alternative: bool) {
    campaign_with(&GenConfig::default(), options, alternative);
}

fn campaign_with(config: &GenConfig, options: Options, alternative: bool) {
    let engines = engines(&options, alternative);
    let default = if config.edges { EDGE_CASES } else { CASES };
    let (first, cases) = (first_seed_from_env(), cases_from_env(default));
    match run_campaign(first, cases, config, &engines) {
        Ok(stats) => eprintln!("{options:?}, {:?}: {stats}", symbolic_options(alternative)),
        Err(failure) => panic!("{failure}"),
    }
}

/// On the full space (the reduction off).
#[test]
fn engines_agree() {
    campaign(Options::new().full_space(), false);
}

#[test]
fn engines_agree_under_time_divergence() {
    campaign(Options::new().full_space().time_divergence(true), false);
}

#[test]
fn engines_agree_relational_chaining() {
    campaign(Options::new().full_space(), true);
}

#[test]
fn engines_agree_relational_chaining_under_time_divergence() {
    campaign(Options::new().full_space().time_divergence(true), true);
}

/// The active-clock reduction (the default options, set explicitly here):
/// every engine explores the reduced space, so
/// counts agree among them, and every trace, lifted to the full space,
/// replays on the network as given (the reduction's own soundness against
/// the full space is `tests/engine/active_clocks.rs`).
#[test]
fn engines_agree_with_active_clocks() {
    campaign(Options::new().active_clocks(true), false);
}

#[test]
fn engines_agree_with_active_clocks_under_time_divergence() {
    campaign(
        Options::new().active_clocks(true).time_divergence(true),
        true,
    );
}

/// Stopwatches: locations stop clocks, on the full and on the reduced
/// space (a stopped clock is no read, but keeps the active-clock analysis
/// to the process that stops it).
#[test]
fn engines_agree_with_stopwatches() {
    campaign_with(
        &GenConfig::with_stopwatches(),
        Options::new().full_space(),
        false,
    );
    campaign_with(
        &GenConfig::with_stopwatches(),
        Options::new().active_clocks(true).time_divergence(true),
        true,
    );
}

/// Priorities: channels below, at and above the default level, templates
/// at two levels; on the full space and with the active-clock reduction
/// under time divergence.
#[test]
fn engines_agree_with_priorities() {
    campaign_with(
        &GenConfig::with_priorities(),
        Options::new().full_space(),
        false,
    );
    campaign_with(
        &GenConfig::with_priorities(),
        Options::new().active_clocks(true).time_divergence(true),
        true,
    );
}

/// At the edges ([`GenConfig::at_the_edges`]): ranges and constants at
/// the ends of `i64` and where squares and doublings overflow, a variable
/// over all of it, selects at the limits, a broadcast to up to 17
/// receivers; the overflows are model errors the engines must meet at the
/// same depth. On the full space and with the active-clock reduction
/// under time divergence.
#[test]
fn engines_agree_at_the_edges() {
    campaign_with(
        &GenConfig::at_the_edges(),
        Options::new().full_space(),
        false,
    );
    campaign_with(
        &GenConfig::at_the_edges(),
        Options::new().active_clocks(true).time_divergence(true),
        true,
    );
}

/// The symbolic checker with goal-directed checks (`Options::goal_directed`)
/// by `search`, held to the full check: a goal-directed verdict must have
/// the full check's verdict and the very same trace, a model error the
/// same report, and a count (where it has one: 0 says "not counted") the
/// same count. With `kept`, one goal-directed checker answers all of a
/// case's queries, its forward layers kept from one to the next (and
/// becoming the reachable set once they close); otherwise a fresh one
/// answers each. The counts of the whole space go to the full checker, so
/// that the goal-directed one does not know its reachable set before the
/// queries. `answered` counts the verdicts a goal-directed search gave.
struct GoalDirected<'n> {
    net: &'n Network,
    options: Options,
    symbolic: SymbolicOptions,
    full: SymbolicChecker,
    kept: Option<SymbolicChecker>,
    answered: Arc<AtomicUsize>,
}

impl<'n> GoalDirected<'n> {
    fn new(
        net: &'n Network,
        options: &Options,
        symbolic: &SymbolicOptions,
        kept: bool,
        answered: &Arc<AtomicUsize>,
    ) -> Result<Self, CheckError> {
        let full = SymbolicChecker::with_options(
            net,
            options.clone().goal_directed(false),
            symbolic.clone(),
        )?;
        let goal = options.clone().goal_directed(true);
        let kept = match kept {
            true => Some(SymbolicChecker::with_options(
                net,
                goal.clone(),
                symbolic.clone(),
            )?),
            false => None,
        };
        Ok(GoalDirected {
            net,
            options: goal,
            symbolic: symbolic.clone(),
            full,
            kept,
            answered: answered.clone(),
        })
    }
}

impl Checker for GoalDirected<'_> {
    fn network(&self) -> &Network {
        self.net
    }
    fn check_formula(&mut self, text: &str, f: &Formula) -> Result<Verdict, CheckError> {
        let goal = match &mut self.kept {
            Some(c) => c.check_formula(text, f),
            None => SymbolicChecker::with_options(
                self.net,
                self.options.clone(),
                self.symbolic.clone(),
            )?
            .check_formula(text, f),
        };
        let full = self.full.check_formula(text, f);
        let differ = |g: &dyn std::fmt::Debug, v: &dyn std::fmt::Debug| {
            Err(CheckError::Internal(format!(
                "goal-directed check of {text} gave {g:?}, the full check {v:?}"
            )))
        };
        match (goal, full) {
            (Ok(g), Ok(v)) => {
                if (g.holds, &g.trace) != (v.holds, &v.trace) {
                    return differ(&(g.holds, &g.trace), &(v.holds, &v.trace));
                }
                let counted = g.reachable_states != BigUint::default();
                if counted && g.reachable_states != v.reachable_states {
                    return differ(&g.reachable_states, &v.reachable_states);
                }
                if g.stats.direction.is_some() {
                    self.answered.fetch_add(1, Ordering::Relaxed);
                } else if !counted {
                    return differ(&"no count from the full check", &v.reachable_states);
                }
                Ok(g)
            }
            (Err(g), Err(v)) if format!("{g:?}") == format!("{v:?}") => Err(g),
            (g, v) => differ(&g, &v),
        }
    }
    fn check_value(
        &mut self,
        text: &str,
        q: &clocksmith_symbolic::ctl::ValueQuery,
    ) -> Result<Verdict, CheckError> {
        self.full.check_value(text, q)
    }
    fn count_satisfying(&mut self, f: &Formula) -> Result<BigUint, CheckError> {
        self.full.count_satisfying(f)
    }
    fn reachable_states(&mut self) -> Result<BigUint, CheckError> {
        self.full.reachable_states()
    }
    fn explored_states(&mut self) -> Result<(BigUint, StateSpace), CheckError> {
        self.full.explored_states()
    }
    fn synthesize_formula(&mut self, text: &str, f: &Formula) -> Result<Synthesis, CheckError> {
        self.full.synthesize_formula(text, f)
    }
    fn check_valuation_formula(
        &mut self,
        text: &str,
        f: &Formula,
        v: &Valuation,
    ) -> Result<Verdict, CheckError> {
        self.full.check_valuation_formula(text, f, v)
    }
}

/// Goal-directed checks forward, backward and interleaved against the
/// explicit checker and the full symbolic check, on queries one operator
/// deep (so that many are `E<> p`, `A[] p` or their negations), on the
/// full and the reduced space, with model errors as often as by default.
#[test]
fn goal_directed_checks_agree() {
    let config = GenConfig {
        query_depth: 1,
        queries: 8,
        ..GenConfig::default()
    };
    for options in [Options::new().full_space(), Options::new()] {
        let answered = Arc::new(AtomicUsize::new(0));
        let mut engines = vec![Engine::new("explicit", {
            let options = options.clone();
            move |net| {
                Ok(Box::new(ExplicitChecker::with_options(
                    net,
                    options.clone(),
                )?))
            }
        })];
        // The default search with its layers kept between queries; each
        // forced search, breadth-first and delay-closed; the second
        // backend where it is compiled in. `true`: one checker per case.
        let mut configs = vec![
            (symbolic_options(false), true),
            (symbolic_options(false).goal(GoalSearch::Forward), true),
            (
                symbolic_options(false)
                    .goal(GoalSearch::Forward)
                    .reachability(Reachability::DelayClosed),
                true,
            ),
            (symbolic_options(false).goal(GoalSearch::Backward), false),
            (
                symbolic_options(false)
                    .goal(GoalSearch::Interleaved)
                    .reachability(Reachability::DelayClosed),
                true,
            ),
            (
                symbolic_options(false)
                    .goal(GoalSearch::Auto)
                    .reachability(Reachability::DelayClosed),
                false,
            ),
        ];
        if Backend::Biodivine.is_compiled_in() {
            configs.push((
                symbolic_options(false)
                    .goal(GoalSearch::Interleaved)
                    .backend(Backend::Biodivine),
                false,
            ));
        }
        for (symbolic, kept) in configs {
            let (options, answered) = (options.clone(), answered.clone());
            engines.push(Engine::new(
                format!(
                    "symbolic, goal-directed {:?} ({:?}, {:?}, {})",
                    symbolic.tuning.goal,
                    symbolic.tuning.reachability,
                    symbolic.backend,
                    if kept {
                        "one checker"
                    } else {
                        "fresh checkers"
                    }
                ),
                move |net| {
                    Ok(Box::new(GoalDirected::new(
                        net, &options, &symbolic, kept, &answered,
                    )?))
                },
            ));
        }
        let (first, cases) = (first_seed_from_env(), cases_from_env(CASES / 2));
        match run_campaign(first, cases, &config, &engines) {
            Ok(stats) => eprintln!(
                "{options:?}: {stats}; {} verdicts goal-directed",
                answered.load(Ordering::Relaxed)
            ),
            Err(failure) => panic!("{failure}"),
        }
        assert!(
            answered.load(Ordering::Relaxed) > cases as usize,
            "the goal-directed search answered few verdicts"
        );
    }
}

// ---- regressions: shrunk cases from failed campaigns, pasted as tests ----
//
// A failed campaign prints its shrunk case as a test function calling
// `check_regression`: paste it below. (The first one is not a regression:
// a generated case as printed, kept to show the format and that it compiles.)

/// Counts do not depend on the queries asked before: `y` is never compared
/// in the model (2 values) until `y >= 1` is asked (3 values), so a checker
/// that kept the clock caps raised for that query would report 3 reachable
/// states for `Q.L0` where a fresh one reports 2. Each query has its own
/// caps: 2 states for `Q.L0` whatever was asked before, on every engine
/// (the explicit checker fresh per query among them). A differential
/// campaign's case (seed 9), shrunk. On the full space: under the
/// active-clock reduction `y`, read by no guard, is held at 0 for `Q.L0`.
#[test]
fn counts_do_not_depend_on_earlier_queries() {
    let net = NetDesc {
        decls: vec![DeclDesc::Clock { name: "y".into() }],
        templates: vec![TemplateDesc {
            name: "Q".into(),
            params: vec![],
            decls: vec![],
            locations: vec![LocationDesc {
                name: "L0".into(),
                kind: Default::default(),
                invariant: None,
                stopped: vec![],
                also_initial: false,
            }],
            edges: vec![],
        }],
        system: vec![InstanceDesc {
            template: "Q".into(),
            args: vec![],
        }],
        channel_priorities: vec![],
        process_priorities: vec![],
    };
    let at_l0 = Expr::Name(Path {
        process: Some(ProcRef {
            name: "Q".into(),
            args: vec![],
        }),
        name: "L0".into(),
    });
    let case = Case {
        seed: 9,
        net,
        queries: vec![
            Query::Atom(Expr::name("y").binary(BinOp::Ge, Expr::Int(1))),
            Query::Atom(at_l0),
        ],
    };
    for time_divergence in [false, true] {
        let options = Options::new().full_space().time_divergence(time_divergence);
        let engines = engines(&options, false);
        match run_case(&case, &engines) {
            Ok(agreement) => {
                assert_eq!(agreement.reachable_states, Some(2u32.into()));
                assert_eq!(agreement.holds, [Some(false), Some(true)]);
                assert!(!agreement.inconclusive);
            }
            Err(e) => panic!("{e:?}"),
        }
    }
    // And directly: `Q.L0` after `y >= 1`, on one checker of each engine.
    let built = case.net.build().unwrap();
    let queries = ["y >= 1", "Q.L0"];
    let full = Options::new().full_space();
    let mut checkers: Vec<Box<dyn Checker>> = vec![
        Box::new(ExplicitChecker::with_options(&built, full.clone()).unwrap()),
        Box::new(SymbolicChecker::with_options(&built, full, SymbolicOptions::default()).unwrap()),
    ];
    for c in &mut checkers {
        let counts: Vec<BigUint> = queries
            .iter()
            .map(|q| c.check(q).unwrap().reachable_states)
            .collect();
        assert_eq!(counts, [3u32.into(), 2u32.into()]);
        assert_eq!(c.reachable_states().unwrap(), 2u32.into());
    }
}

/// Asks every engine, under every option set the campaigns use, about a
/// pasted case; the error is the first disagreement.
fn check_regression(net: &Network, queries: &[&str]) -> Result<(), Box<dyn std::error::Error>> {
    let formulas = queries
        .iter()
        .map(|q| Ok((q.to_string(), Formula::parse(net, q)?)))
        .collect::<Result<Vec<_>, QueryError>>()?;
    for time_divergence in [false, true] {
        for alternative in [false, true] {
            for reduced in [false, true] {
                let options = Options::new()
                    .active_clocks(reduced)
                    .time_divergence(time_divergence);
                let engines = engines(&options, alternative);
                compare_engines(net, &formulas, &engines)?;
            }
        }
    }
    Ok(())
}

#[test]
fn printed_case_seed_3() -> Result<(), Box<dyn std::error::Error>> {
    use clocksmith_symbolic::model::{ChannelKind, FunctionSpec, NetworkBuilder, Type};
    let mut b = NetworkBuilder::new();
    b.clock("x");
    b.int("a", -2, 2, 0);
    b.int("b", -2, 2, 0);
    b.int_array("arr", 0, 1, 2, [1, 0]);
    b.channel("c", ChannelKind::BINARY);
    b.channel("bc", ChannelKind::BROADCAST);
    b.channel_array("ca", ChannelKind::URGENT_BROADCAST, 2);
    b.function(
        FunctionSpec::new("fi")
            .param("v", Type::Int)
            .returns(Type::Int)
            .body("return ((abs(v) % 3) + 1);"),
    );
    let t = b.template("P");
    t.param("pid", 0, 1);
    t.location("L0").initial();
    t.location("L1").invariant("(x < (3 / b))");
    t.location("L2").invariant("(x <= (3 / a))");
    t.edge("L0", "L1");
    t.edge("L1", "L2")
        .update("for j in 0..=1 { arr[j] = min(max((arr[j] + 1), 0), 1); } arr[0] %= 2;");
    t.edge("L2", "L0").guard("(x != 3)").update("if (false && (x > 0)) { x = 0; if (a > (-2)) { a -= 1; } } else { x = 0; } if (a < 2) { a += 1; } if (a < 2) { a += 1; }");
    t.edge("L1", "L2")
        .sync("ca[pid]!")
        .update("if (a > (-2)) { a -= 1; } arr[1] = ((a != b) ? 0 : 1); if (b < 2) { b += 1; }");
    t.edge("L1", "L0").sync("ca[a]?");
    t.edge("L0", "L2").sync("ca[pid]?").update("b = (-1);");
    t.edge("L2", "L0").sync("ca[1]!");
    t.edge("L0", "L1").sync("c!").update(
        "if ((1 >= (-2)) && (1 <= 2)) { a = 1; } a = min(max(min((pid % a), (a % a)), (-2)), 2);",
    );
    t.edge("L0", "L2")
        .guard("(!((x != b) || (0 == x)))")
        .sync("c?")
        .update("x = 0;");
    b.instance("P", [0]);
    b.instance("P", [1]);
    let net = b.build()?;
    let queries = [
        "(((P(0).L1) imply (((arr[0] + a) > 2))) --> (AX (P(0).L1))) imply (EX ((P(0).L0) --> ((arr[0] != (-1)))))",
        "E[(A[] ((deadlock) or (true))) U (E[] (E[] ((x > 3))))]",
        "P(1).L2",
        "A[(E[(E[((arr[1] < 2)) U (P(1).L1)]) U (not (P(1).L2))]) U (E[] (A<> ((arr[0] >= 1))))]",
    ];
    check_regression(&net, &queries)
}
