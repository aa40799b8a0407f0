//! The differential harness: the same questions to several engines, the
//! answers compared, every trace checked against the network.

use super::print::query_text;
use super::Case;
use crate::check::{CheckError, Checker, Synthesis, TraceKind, Verdict};
use crate::ctl::Formula;
use crate::model::{ChannelRef, Direction, ModelError, Network, Valuation};
use crate::semantics::{FaultSite, Semantics, State, StepError, Trace, Transition};
use crate::trace::replay;
use num_bigint::BigUint;
use std::fmt;

/// How to make an engine's checker for a network.
pub type MakeChecker =
    dyn for<'n> Fn(&'n Network) -> Result<Box<dyn Checker + 'n>, CheckError> + Send + Sync;

/// An engine under test: a name for messages and a constructor (see the
/// [module example](crate::testing)).
pub struct Engine {
    name: String,
    make: Box<MakeChecker>,
}

impl Engine {
    /// An engine named `name` whose checkers `make` builds. A constructor
    /// error counts as that engine's answer to every question.
    pub fn new<F>(name: impl Into<String>, make: F) -> Self
    where
        F: for<'n> Fn(&'n Network) -> Result<Box<dyn Checker + 'n>, CheckError>
            + Send
            + Sync
            + 'static,
    {
        Engine {
            name: name.into(),
            make: Box::new(make),
        }
    }

    /// Its name.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// A checker for `net`: the engine's own, or one that answers every
    /// question with the constructor's error.
    pub fn checker<'n>(&self, net: &'n Network) -> Box<dyn Checker + 'n> {
        match (self.make)(net) {
            Ok(c) => c,
            Err(error) => Box::new(Failed { net, error }),
        }
    }
}

impl fmt::Debug for Engine {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("Engine").field("name", &self.name).finish()
    }
}

/// A checker whose construction failed.
struct Failed<'n> {
    net: &'n Network,
    error: CheckError,
}

impl Checker for Failed<'_> {
    fn network(&self) -> &Network {
        self.net
    }
    fn check_formula(&mut self, _: &str, _: &Formula) -> Result<Verdict, CheckError> {
        Err(self.error.clone())
    }
    fn check_value(&mut self, _: &str, _: &crate::ctl::ValueQuery) -> Result<Verdict, CheckError> {
        Err(self.error.clone())
    }
    fn count_satisfying(&mut self, _: &Formula) -> Result<BigUint, CheckError> {
        Err(self.error.clone())
    }
    fn reachable_states(&mut self) -> Result<BigUint, CheckError> {
        Err(self.error.clone())
    }
    fn explored_states(&mut self) -> Result<(BigUint, crate::check::StateSpace), CheckError> {
        Err(self.error.clone())
    }
    fn synthesize_formula(&mut self, _: &str, _: &Formula) -> Result<Synthesis, CheckError> {
        Err(self.error.clone())
    }
    fn check_valuation_formula(
        &mut self,
        _: &str,
        _: &Formula,
        _: &Valuation,
    ) -> Result<Verdict, CheckError> {
        Err(self.error.clone())
    }
}

/// Which answer engines disagreed on.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Question {
    /// [`Checker::reachable_states`].
    ReachableStates,
    /// [`Checker::explored_states`].
    ExploredStates,
    /// [`Checker::check_formula`]: the verdict, or the reachable count it reports.
    Verdict {
        /// Index of the query in the case.
        index: usize,
        /// The query.
        query: String,
    },
    /// [`Checker::count_satisfying`].
    Count {
        /// Index of the query in the case.
        index: usize,
        /// The query.
        query: String,
    },
    /// Both engines gave a trace for a verdict, of different kinds.
    TraceKind {
        /// Index of the query in the case.
        index: usize,
        /// The query.
        query: String,
    },
    /// A trace an engine returned is not a run of the network.
    BadTrace {
        /// The engine.
        engine: String,
        /// What the trace was for.
        of: String,
        /// What is wrong with it.
        problem: String,
    },
    /// An engine (or the harness) panicked.
    Panic {
        /// The panic message.
        message: String,
    },
    /// An engine reported an internal error (a bug, whatever the others say).
    Internal {
        /// The engine.
        engine: String,
        /// The question it was asked.
        of: String,
    },
}

/// Engines that answered a question differently (or one that gave an
/// answer no engine should give).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Disagreement {
    /// The question.
    pub question: Question,
    /// Each engine's answer, rendered.
    pub answers: Vec<(String, String)>,
}

impl Disagreement {
    /// Whether `other` is the same kind of disagreement (the same question
    /// kind), which is what the shrinker preserves.
    pub fn same_kind(&self, other: &Disagreement) -> bool {
        std::mem::discriminant(&self.question) == std::mem::discriminant(&other.question)
    }
}

impl std::error::Error for Disagreement {}

impl fmt::Display for Disagreement {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match &self.question {
            Question::ReachableStates => write!(f, "engines disagree on reachable_states()")?,
            Question::ExploredStates => write!(f, "engines disagree on explored_states()")?,
            Question::Verdict { index, query } => write!(
                f,
                "engines disagree on the verdict of query #{index} `{query}`"
            )?,
            Question::Count { index, query } => write!(
                f,
                "engines disagree on count_satisfying of query #{index} `{query}`"
            )?,
            Question::TraceKind { index, query } => write!(
                f,
                "engines return traces of different kinds for query #{index} `{query}`"
            )?,
            Question::BadTrace {
                engine,
                of,
                problem,
            } => write!(
                f,
                "engine {engine} returned a trace (for {of}) that is not a run: {problem}"
            )?,
            Question::Panic { message } => write!(f, "panic: {message}")?,
            Question::Internal { engine, of } => {
                write!(f, "engine {engine} reported an internal error (for {of})")?
            }
        }
        for (engine, answer) in &self.answers {
            write!(f, "\n  {engine}: {answer}")?;
        }
        Ok(())
    }
}

/// What the engines agreed on for one network.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Agreement {
    /// The number of reachable states, unless the model errs or a limit hit.
    pub reachable_states: Option<BigUint>,
    /// The depth of the closest model error, if the model has one.
    pub fault_depth: Option<usize>,
    /// Per query: whether it holds (`None` on a model error or a limit).
    pub holds: Vec<Option<bool>>,
    /// Whether some engine hit a work limit, so some answers went unchecked.
    pub inconclusive: bool,
}

/// An answer reduced to what must agree.
#[derive(Clone, Debug, PartialEq, Eq)]
pub(crate) enum Answer {
    Value(String),
    /// A model error whose trace has this many steps.
    Fault(usize),
    Query(String),
    Limit,
    Internal(String),
}

impl fmt::Display for Answer {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Answer::Value(v) => f.write_str(v),
            Answer::Fault(d) => write!(f, "model error at depth {d}"),
            Answer::Query(e) => write!(f, "query error: {e}"),
            Answer::Limit => f.write_str("work limit reached"),
            Answer::Internal(e) => write!(f, "internal error: {e}"),
        }
    }
}

pub(crate) fn answer_of<T>(r: &Result<T, CheckError>, value: impl Fn(&T) -> String) -> Answer {
    match r {
        Ok(v) => Answer::Value(value(v)),
        Err(CheckError::Fault(report)) => Answer::Fault(report.trace.steps.len()),
        Err(CheckError::Query(e)) => Answer::Query(e.to_string()),
        Err(CheckError::Limit { .. }) => Answer::Limit,
        Err(e) => Answer::Internal(e.to_string()),
    }
}

/// Checks that the answers agree; `Ok(false)` when a limit made the
/// question inconclusive.
fn agree(
    question: Question,
    names: &[String],
    answers: &[Answer],
    of: &str,
) -> Result<bool, Disagreement> {
    let rendered = || {
        names
            .iter()
            .zip(answers)
            .map(|(n, a)| (n.clone(), a.to_string()))
            .collect()
    };
    if let Some(i) = answers
        .iter()
        .position(|a| matches!(a, Answer::Internal(_)))
    {
        return Err(Disagreement {
            question: Question::Internal {
                engine: names[i].clone(),
                of: of.to_string(),
            },
            answers: rendered(),
        });
    }
    let mut known = answers.iter().filter(|a| **a != Answer::Limit);
    if let Some(first) = known.next() {
        if known.any(|a| a != first) {
            return Err(Disagreement {
                question,
                answers: rendered(),
            });
        }
    }
    Ok(answers.iter().all(|a| *a != Answer::Limit))
}

/// Asks every engine the same questions about `net` — the number of
/// reachable states, then for each query its verdict and its number of
/// satisfying states — and returns the first disagreement. Model errors
/// agree when every engine reports one at the same depth (the closest to
/// the initial state); a work limit makes an answer unchecked rather than
/// wrong; an internal error is always a disagreement. Every trace returned
/// (witness, counterexample, or the run to a model error) must be a run of
/// `net` (see [`check_trace`]).
pub fn compare(
    net: &Network,
    queries: &[(String, Formula)],
    engines: &mut [(&str, &mut dyn Checker)],
) -> Result<Agreement, Disagreement> {
    let names: Vec<String> = engines.iter().map(|(n, _)| n.to_string()).collect();
    let mut out = Agreement::default();
    // Every engine answers a question with its own clock caps: the
    // model's for `reachable_states()`, the query's (`Formula::clock_caps`)
    // for a query; its traces must replay under those.
    let model_caps = Semantics::model_caps(net);

    let results: Vec<_> = engines
        .iter_mut()
        .map(|(_, c)| c.reachable_states())
        .collect();
    for (name, r) in names.iter().zip(&results) {
        fault_trace_ok(
            net,
            name,
            r,
            std::slice::from_ref(&model_caps),
            "reachable_states()",
        )?;
    }
    let answers: Vec<Answer> = results
        .iter()
        .map(|r| answer_of(r, |n| n.to_string()))
        .collect();
    out.inconclusive |= !agree(
        Question::ReachableStates,
        &names,
        &answers,
        "reachable_states()",
    )?;
    out.reachable_states = results.iter().find_map(|r| r.as_ref().ok().cloned());

    // The space the checks explore (the reduced one under the
    // active-clock reduction): the same count and the same space.
    let explored: Vec<_> = engines
        .iter_mut()
        .map(|(_, c)| c.explored_states())
        .collect();
    for (name, r) in names.iter().zip(&explored) {
        fault_trace_ok(
            net,
            name,
            r,
            std::slice::from_ref(&model_caps),
            "explored_states()",
        )?;
    }
    let answers_explored: Vec<Answer> = explored
        .iter()
        .map(|r| answer_of(r, |(n, space)| format!("{n} ({space:?})")))
        .collect();
    out.inconclusive |= !agree(
        Question::ExploredStates,
        &names,
        &answers_explored,
        "explored_states()",
    )?;
    out.fault_depth = answers.iter().find_map(|a| match a {
        Answer::Fault(d) => Some(*d),
        _ => None,
    });

    for (index, (text, f)) in queries.iter().enumerate() {
        let of = format!("query #{index} `{text}`");
        let caps = [f.clock_caps(net)];
        let verdicts: Vec<_> = engines
            .iter_mut()
            .map(|(_, c)| c.check_formula(text, f))
            .collect();
        for (name, r) in names.iter().zip(&verdicts) {
            fault_trace_ok(net, name, r, &caps, &of)?;
            if let Ok(Verdict {
                trace: Some((kind, trace)),
                ..
            }) = r
            {
                let of = format!("{kind:?} of {of}");
                check_trace(net, trace, &caps, true).map_err(|problem| Disagreement {
                    question: Question::BadTrace {
                        engine: name.clone(),
                        of: of.clone(),
                        problem,
                    },
                    answers: vec![(name.clone(), format!("{trace:?}"))],
                })?;
            }
        }
        let question = Question::Verdict {
            index,
            query: text.clone(),
        };
        let answers: Vec<Answer> = verdicts
            .iter()
            .map(|r| answer_of(r, |v| if v.holds { "holds" } else { "fails" }.to_string()))
            .collect();
        out.inconclusive |= !agree(question.clone(), &names, &answers, &of)?;
        // The counts of the verdicts that have one: a goal-directed check
        // may answer before the reachable set is known, and says so by 0.
        let (counted, counts): (Vec<String>, Vec<Answer>) = names
            .iter()
            .zip(&verdicts)
            .filter_map(|(name, r)| match r {
                Ok(v) if v.reachable_states != BigUint::default() => Some((
                    name.clone(),
                    Answer::Value(format!("{} reachable states", v.reachable_states)),
                )),
                _ => None,
            })
            .unzip();
        agree(question, &counted, &counts, &of)?;
        out.holds.push(
            verdicts
                .iter()
                .find_map(|r| r.as_ref().ok().map(|v| v.holds)),
        );

        let kinds: Vec<Option<TraceKind>> = verdicts
            .iter()
            .map(|r| r.as_ref().ok().and_then(|v| v.trace.as_ref().map(|t| t.0)))
            .collect();
        let mut given = kinds.iter().flatten();
        if let Some(first) = given.next() {
            if given.any(|k| k != first) {
                return Err(Disagreement {
                    question: Question::TraceKind {
                        index,
                        query: text.clone(),
                    },
                    answers: names
                        .iter()
                        .zip(&kinds)
                        .map(|(n, k)| (n.clone(), format!("{k:?}")))
                        .collect(),
                });
            }
        }

        let counts: Vec<_> = engines
            .iter_mut()
            .map(|(_, c)| c.count_satisfying(f))
            .collect();
        for (name, r) in names.iter().zip(&counts) {
            fault_trace_ok(net, name, r, &caps, &of)?;
        }
        let answers: Vec<Answer> = counts
            .iter()
            .map(|r| answer_of(r, |n| n.to_string()))
            .collect();
        let question = Question::Count {
            index,
            query: text.clone(),
        };
        out.inconclusive |= !agree(question, &names, &answers, &of)?;
    }
    Ok(out)
}

/// [`compare`] on fresh checkers of `engines` for `net`.
pub fn compare_engines(
    net: &Network,
    queries: &[(String, Formula)],
    engines: &[Engine],
) -> Result<Agreement, Disagreement> {
    let mut checkers: Vec<Box<dyn Checker + '_>> = engines.iter().map(|e| e.checker(net)).collect();
    let mut refs: Vec<(&str, &mut dyn Checker)> = engines
        .iter()
        .zip(checkers.iter_mut())
        .map(|(e, c)| (e.name(), &mut **c as &mut dyn Checker))
        .collect();
    compare(net, queries, &mut refs)
}

/// If `r` is a model error, checks its trace.
fn fault_trace_ok<T>(
    net: &Network,
    engine: &str,
    r: &Result<T, CheckError>,
    caps: &[Vec<i64>],
    of: &str,
) -> Result<(), Disagreement> {
    let Err(CheckError::Fault(report)) = r else {
        return Ok(());
    };
    let faults_at_the_end = || {
        if report.fault.site == FaultSite::Query {
            // A query atom faults there: the model itself need not.
            return Ok(());
        }
        let faults = caps.iter().any(|c| {
            matches!(
                Semantics::with_caps(net, c).successors(report.trace.last()),
                Err(StepError::Fault(_))
            )
        });
        if faults {
            Ok(())
        } else {
            Err("the model does not fault in its last state".to_string())
        }
    };
    check_trace(net, &report.trace, caps, false)
        .and_then(|()| faults_at_the_end())
        .map_err(|problem| Disagreement {
            question: Question::BadTrace {
                engine: engine.to_string(),
                of: format!("the model error `{}` met by {of}", report.fault.kind),
                problem,
            },
            answers: vec![(engine.to_string(), format!("{:?}", report.trace))],
        })
}

/// The initial state of `net` as the semantics defines it (each process
/// at its first initial location, each parameter at its least value).
pub fn initial_state(net: &Network) -> State {
    State {
        locations: net.processes().iter().map(|p| p.first_initial()).collect(),
        vars: net.vars().iter().map(|v| v.init).collect(),
        clocks: vec![0; net.clocks().len()],
    }
}

fn check_state(net: &Network, s: &State, caps: &[i64]) -> Result<(), String> {
    if s.locations.len() != net.processes().len()
        || s.vars.len() != net.vars().len()
        || s.clocks.len() != net.clocks().len()
    {
        return Err(format!("state {s:?} has the wrong shape"));
    }
    for (p, l) in net.processes().iter().zip(&s.locations) {
        if l.index() >= p.locations.len() {
            return Err(format!("process {} at unknown location {l}", p.name));
        }
    }
    for (v, x) in net.vars().iter().zip(&s.vars) {
        if !(v.lo..=v.hi).contains(x) {
            return Err(format!("variable {} = {x} outside its range", v.name));
        }
    }
    for ((c, x), cap) in net.clocks().iter().zip(&s.clocks).zip(caps) {
        if !(0..=*cap).contains(x) {
            return Err(format!("clock {} = {x} outside 0..={cap}", c.name));
        }
    }
    Ok(())
}

/// Checks, without evaluating any expression, that `trace` is shaped like a
/// run of `net`: it starts in the initial state; every state is in range
/// (clocks up to `caps`); a tick changes nothing but advances every clock by
/// one up to its cap (a clock may also stay put once past the largest
/// constant the *model* compares it with: whether an engine caps a run to
/// a model error at the model's or the query's constants does not matter);
/// a stutter step repeats its state; an action moves exactly its participants along their
/// edges (from the edge's source to its target, with select values in
/// range, on the channel and in the direction the edges name: one sender
/// then receivers, two participants on a binary channel); a lasso (`lasso_ok` only) returns
/// to the state it names. Then the trace must [`replay`] on the semantics,
/// which evaluates guards, updates and invariants, under one of `caps`: the
/// clock caps the engine may have used (the shape checks bound clocks by
/// the largest of them). That a trace to a model error ends where the
/// model faults is checked by [`compare`].
pub fn check_trace(
    net: &Network,
    trace: &Trace,
    caps: &[Vec<i64>],
    lasso_ok: bool,
) -> Result<(), String> {
    let caps_options = caps;
    let bound: Vec<i64> = (0..net.clocks().len())
        .map(|c| {
            caps.iter()
                .filter_map(|v| v.get(c))
                .copied()
                .max()
                .unwrap_or(0)
        })
        .collect();
    let caps = &bound[..];
    // With parameters, any valuation's initial state; with several initial
    // locations, any of them.
    let mut init = initial_state(net);
    for p in net.parameters() {
        match trace.initial.vars.get(p.var.index()) {
            Some(&x) if (p.lo..=p.hi).contains(&x) => init.vars[p.var.index()] = x,
            _ => {}
        }
    }
    for (i, p) in net.processes().iter().enumerate() {
        match trace.initial.locations.get(i) {
            Some(&l) if p.is_initial(l) => init.locations[i] = l,
            _ => {}
        }
    }
    if trace.initial != init {
        return Err(format!(
            "starts in {:?}, not the initial state {init:?}",
            trace.initial
        ));
    }
    check_state(net, &trace.initial, caps)?;
    let mut prev = &trace.initial;
    for (i, (t, s)) in trace.steps.iter().enumerate() {
        let step = i + 1;
        check_state(net, s, caps).map_err(|e| format!("step {step}: {e}"))?;
        match t {
            Transition::Tick => {
                if s.locations != prev.locations || s.vars != prev.vars {
                    return Err(format!(
                        "step {step}: a tick changed locations or variables"
                    ));
                }
                let stopped = |k: usize| {
                    net.processes().iter().zip(&prev.locations).any(|(p, l)| {
                        p.locations
                            .get(l.index())
                            .is_some_and(|l| l.stopped.iter().any(|c| c.index() == k))
                    })
                };
                for (k, ((a, b), cap)) in prev.clocks.iter().zip(&s.clocks).zip(caps).enumerate() {
                    let model_cap = net.clocks()[k].max_constant + 1;
                    let saturated = *a >= model_cap && a == b;
                    let advanced = if stopped(k) { a } else { &(a + 1).min(*cap) };
                    if b != advanced && !saturated {
                        return Err(format!(
                            "step {step}: a tick took clock {} from {a} to {b} (cap {cap})",
                            net.clocks()[k].name
                        ));
                    }
                }
            }
            Transition::Stutter => {
                // The self-loop of a time-lock (the replay checks that it is one).
                if s != prev {
                    return Err(format!("step {step}: a stutter step must repeat the state"));
                }
            }
            Transition::Action {
                channel,
                participants,
            } => {
                if participants.is_empty() {
                    return Err(format!("step {step}: an action without participants"));
                }
                let mut moved = vec![false; net.processes().len()];
                for (k, part) in participants.iter().enumerate() {
                    let Some(p) = net.processes().get(part.process.index()) else {
                        return Err(format!("step {step}: unknown process {}", part.process));
                    };
                    if std::mem::replace(&mut moved[part.process.index()], true) {
                        return Err(format!("step {step}: process {} takes part twice", p.name));
                    }
                    let Some(e) = p.edges.get(part.edge.index()) else {
                        return Err(format!("step {step}: {} has no edge {}", p.name, part.edge));
                    };
                    let at = format!(
                        "step {step}: {} edge {} ({} -> {})",
                        p.name,
                        part.edge,
                        p.location(e.source).name,
                        p.location(e.target).name
                    );
                    if prev.locations[part.process.index()] != e.source {
                        return Err(format!("{at} taken from another location"));
                    }
                    if s.locations[part.process.index()] != e.target {
                        return Err(format!("{at} did not reach its target"));
                    }
                    if part.selects.len() != e.selects.len()
                        || part
                            .selects
                            .iter()
                            .zip(&e.selects)
                            .any(|(v, sel)| !(sel.lo..=sel.hi).contains(v))
                    {
                        return Err(format!("{at}: bad select values {:?}", part.selects));
                    }
                    let want = if k == 0 {
                        Direction::Send
                    } else {
                        Direction::Receive
                    };
                    match (channel, &e.sync) {
                        (None, None) if participants.len() == 1 => {}
                        (None, _) => {
                            return Err(format!(
                                "{at}: an internal action must be one sync-free edge"
                            ))
                        }
                        (Some(_), None) => {
                            return Err(format!("{at}: no sync on an edge of a synchronisation"))
                        }
                        (Some(ch), Some(sync)) => {
                            let on = match &sync.channel {
                                ChannelRef::Fixed(c) => c == ch,
                                ChannelRef::Indexed { array, .. } => {
                                    let a = net.channel_array(*array);
                                    (a.first.0..a.first.0 + a.len).contains(&ch.0)
                                }
                            };
                            if !on || sync.direction != want {
                                return Err(format!(
                                    "{at}: does not {} on channel {}",
                                    if want == Direction::Send {
                                        "send"
                                    } else {
                                        "receive"
                                    },
                                    net.channel(*ch).name
                                ));
                            }
                        }
                    }
                }
                if let Some(ch) = channel {
                    let kind = net.channel(*ch).kind;
                    if !kind.broadcast && !kind.rendezvous && participants.len() != 2 {
                        return Err(format!(
                            "step {step}: a binary synchronisation with {} participants",
                            participants.len()
                        ));
                    }
                }
                for (p, m) in moved.iter().enumerate() {
                    if !m && s.locations[p] != prev.locations[p] {
                        return Err(format!(
                            "step {step}: process {} moved without taking part",
                            net.processes()[p].name
                        ));
                    }
                }
            }
        }
        prev = s;
    }
    match trace.loop_start {
        None => {}
        Some(_) if !lasso_ok => return Err("a run to a model error cannot be a lasso".into()),
        Some(k) => {
            let states: Vec<&State> = trace.states().collect();
            if k >= trace.steps.len() || states[k] != trace.last() {
                return Err(format!(
                    "loop_start {k} does not name an earlier copy of the last state"
                ));
            }
        }
    }
    let mut errors = Vec::new();
    for c in caps_options {
        match replay(net, c, trace) {
            Ok(()) => return Ok(()),
            Err(e) => errors.push(format!("with clock caps {c:?}: {e}")),
        }
    }
    Err(format!("it does not replay: {}", errors.join("; ")))
}

/// Why a case could not be compared, or was compared and failed.
#[derive(Clone, Debug)]
pub enum CaseError {
    /// The network does not build, or a query does not resolve: a
    /// generator bug for a generated case, an invalid edit for the shrinker.
    Invalid(ModelError),
    /// The engines disagree.
    Disagreement(Disagreement),
}

/// Builds the case's network, resolves its queries and [`compare`]s the engines.
pub fn run_case(case: &Case, engines: &[Engine]) -> Result<Agreement, CaseError> {
    let net = case.net.build().map_err(CaseError::Invalid)?;
    let queries = case
        .queries
        .iter()
        .map(|q| Ok((query_text(q), Formula::resolve(&net, q)?)))
        .collect::<Result<Vec<_>, ModelError>>()
        .map_err(CaseError::Invalid)?;
    let run = || compare_engines(&net, &queries, engines);
    // A panicking engine is a finding like any other: shrink it too.
    match std::panic::catch_unwind(std::panic::AssertUnwindSafe(run)) {
        Ok(r) => r.map_err(CaseError::Disagreement),
        Err(payload) => {
            let message = payload
                .downcast_ref::<String>()
                .cloned()
                .or_else(|| payload.downcast_ref::<&str>().map(|s| s.to_string()))
                .unwrap_or_else(|| "(no message)".into());
            Err(CaseError::Disagreement(Disagreement {
                question: Question::Panic { message },
                answers: vec![],
            }))
        }
    }
}
