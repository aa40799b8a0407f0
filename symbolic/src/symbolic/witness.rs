//! Symbolic witness and counterexample extraction.
//!
//! Traces are built from sets, one concrete state at a time: a shortest
//! path is found by a breadth-first search whose layers (the "onion rings")
//! are kept, then walked backwards from a target state, picking in each
//! layer one predecessor of the state after it ([`Manager::pick_one`], so
//! the choice is deterministic). Lassos walk forward inside the fixpoint
//! set of `EG`, which guarantees a successor inside the set at every step
//! (for fair `EG`, each round goes to a state with a tick back into the set
//! and takes it). The transition linking two consecutive states is then
//! taken from the explicit semantics: one of the concrete state's
//! successors that leads to the next state ([`Transition::Stutter`] for the
//! self-loop of a time-lock). Every trace is replayed with [`replay`] before
//! it is returned; one that does not replay is [`CheckError::Internal`].
//!
//! [`Manager::pick_one`]: crate::bdd::Manager::pick_one

use super::eval::sat;
use super::fixpoint::Fixpoints;
use super::work::Fail;
use crate::check::{CheckError, TraceKind};
use crate::ctl::Formula;
use crate::encode::expr::Evaluator;
use crate::encode::Encoding;
use crate::model::Network;
use crate::relation::{Relation, StateSet};
use crate::semantics::{Semantics, State, Trace, Transition};
use crate::trace::replay;
use std::collections::HashMap;

/// Whether `state` is in `set`.
fn contains(enc: &Encoding, set: &StateSet, state: &State) -> Result<bool, Fail> {
    let assign: HashMap<u32, bool> = enc.layout.assignment(state).into_iter().collect();
    Ok(enc
        .manager
        .eval(set.bdd(), |v| assign.get(&v).copied().unwrap_or(false))?)
}

fn pick(net: &Network, enc: &Encoding, set: &StateSet) -> Result<State, Fail> {
    enc.pick_state(net, set.bdd())?
        .ok_or_else(|| Fail::Check(CheckError::Internal("picked from an empty set".into())))
}

/// `{ s | ∃ t ∈ S. s → t }` over all partitions (no time-lock loops).
fn pre_all(enc: &Encoding, rel: &Relation, s: &StateSet) -> Result<StateSet, Fail> {
    // The relational product: for the single states of a trace it is a
    // cofactor of each relation, where substitution would compose the
    // update functions.
    Ok(rel.pre_of(
        &enc.manager,
        &rel.partitions,
        s,
        crate::relation::PreImage::Relational,
    )?)
}

/// Up to this many candidate predecessors are tried one by one on the
/// explicit semantics instead of taking a symbolic pre-image.
const EXPLICIT_CANDIDATES: usize = 16;

/// The predecessors of `next` in `cands`: `pre({next}) ∩ cands`.
///
/// When `cands` is small (one state per breadth-first layer on a long
/// deterministic run), its states' successors are computed on the explicit
/// semantics; this gives the same set as the symbolic pre-image, so the
/// state picked from it is the same too.
fn predecessors_in(
    net: &Network,
    caps: &[i64],
    enc: &Encoding,
    rel: &Relation,
    cands: &StateSet,
    next: &State,
) -> Result<StateSet, Fail> {
    let m = &enc.manager;
    // Counted first: on the line tracer's interleaving variant most layers
    // hold about a hundred states, and picking 17 of them one by one only to
    // find more left costs more than the symbolic pre-image.
    // A set of k states has at most k nodes per variable and two terminals.
    let few_enough = cands
        .bdd()
        .has_at_most_nodes(EXPLICIT_CANDIDATES * enc.layout.bits as usize + 2)
        && m.sat_count(cands.bdd(), &enc.current)? <= EXPLICIT_CANDIDATES.into();
    let mut few = Vec::new();
    let mut rest = cands.clone();
    while few_enough && !rest.is_empty() {
        let s = pick(net, enc, &rest)?;
        let single = StateSet::from_bdd(enc.state_bdd(&s)?);
        rest = rest.minus(m, &single)?;
        few.push((s, single));
    }
    if rest.is_empty() {
        let sem = Semantics::with_caps(net, caps);
        let mut found = StateSet::from_bdd(m.ff());
        let mut explicit = true;
        for (s, single) in &few {
            match sem.successors(s) {
                Ok(succ) => {
                    if succ.iter().any(|(_, t)| t == next) {
                        found = found.union(m, single)?;
                    }
                }
                Err(_) => explicit = false,
            }
        }
        if explicit {
            return Ok(found);
        }
    }
    let single = StateSet::from_bdd(enc.state_bdd(next)?);
    Ok(pre_all(enc, rel, &single)?.intersect(m, cands)?)
}

/// A shortest run from the initial state to a state of `bad`, a subset of
/// the last of the breadth-first `layers` of reachability.
pub(super) fn backtrack(
    net: &Network,
    caps: &[i64],
    enc: &Encoding,
    rel: &Relation,
    layers: &[StateSet],
    bad: &StateSet,
) -> Result<Trace, Fail> {
    let mut states = vec![pick(net, enc, bad)?];
    for layer in layers.iter().rev().skip(1) {
        let Some(next) = states.last() else { break };
        let pre = predecessors_in(net, caps, enc, rel, layer, next)?;
        states.push(pick(net, enc, &pre)?);
    }
    states.reverse();
    connect(net, caps, &states, None)
}

/// The trace through `states` (consecutive states linked by a transition of
/// the semantics), a lasso if `loop_start` is given.
fn connect(
    net: &Network,
    caps: &[i64],
    states: &[State],
    loop_start: Option<usize>,
) -> Result<Trace, Fail> {
    let sem = Semantics::with_caps(net, caps);
    let internal = |msg: String| Fail::Check(CheckError::Internal(msg));
    let Some(first) = states.first() else {
        return Err(internal("empty trace".into()));
    };
    let mut steps = Vec::new();
    for w in states.windows(2) {
        let succ = sem
            .successors(&w[0])
            .map_err(|e| internal(format!("trace state has no successors: {e}")))?;
        let t = if succ.is_empty() && w[0] == w[1] {
            Transition::Stutter
        } else {
            succ.into_iter()
                .find(|(_, s)| *s == w[1])
                .map(|(t, _)| t)
                .ok_or_else(|| {
                    internal("consecutive states of a symbolic trace are not linked".into())
                })?
        };
        steps.push((t, w[1].clone()));
    }
    Ok(Trace {
        initial: first.clone(),
        steps,
        loop_start,
    })
}

/// Replays `trace`; a failure is an internal error.
pub(super) fn replayed(net: &Network, caps: &[i64], trace: &Trace) -> Result<(), Fail> {
    replay(net, caps, trace).map_err(|e| {
        if let Some(stop) = crate::check::budget::stopped_replay(&e) {
            return Fail::Check(stop);
        }
        Fail::Check(CheckError::Internal(format!(
            "a symbolic trace does not replay on the explicit semantics: {e}"
        )))
    })
}

/// The report of a fault met evaluating a query atom `e`, in some state of
/// `bad` (reachable states where the atom faults): a shortest run to such a
/// state, and the fault the semantics' evaluator meets there.
fn query_fault(
    ex: &mut Extractor<'_, '_>,
    e: &crate::model::Expr,
    bad: &StateSet,
) -> Result<CheckError, Fail> {
    let internal = |m: &str| Fail::Check(CheckError::Internal(m.into()));
    let init = ex.initial.clone();
    let reach = ex.fx.reach.clone();
    let path = ex
        .shortest(&init, &reach, bad)?
        .ok_or_else(|| internal("a faulting query state is not reachable"))?;
    let trace = connect(ex.net, ex.caps, &path, None)?;
    replayed(ex.net, ex.caps, &trace)?;
    let ev = crate::semantics::Evaluator::new(ex.net, ex.caps);
    let kind = match ev.holds(e, trace.last(), &[]) {
        Err(kind) => {
            if let Some(stop) = crate::check::budget::stopped(&kind, "finding a query's fault") {
                return Err(Fail::Check(stop));
            }
            kind
        }
        Ok(_) => {
            return Err(internal(
                "the symbolic query fault set disagrees with the semantics",
            ))
        }
    };
    let fault = crate::semantics::Fault {
        kind,
        site: crate::semantics::FaultSite::Query,
    };
    Ok(CheckError::Fault(Box::new(
        crate::semantics::FaultReport::new(ex.net, fault, trace),
    )))
}

/// `r`, with a query atom's fault ([`Fail::QueryFault`]) turned into the
/// model error it is, with a shortest run to it.
pub(super) fn with_query_faults<T>(
    net: &Network,
    enc: &Encoding,
    fx: &mut Fixpoints<'_>,
    r: Result<T, Fail>,
) -> Result<T, Fail> {
    match r {
        Err(Fail::QueryFault { atom, bad }) => {
            let caps = enc.layout.caps.clone();
            let initial = StateSet::from_bdd(fx.rel.initial.clone());
            let mut ex = Extractor {
                net,
                caps: &caps,
                enc,
                fx,
                initial,
            };
            Err(Fail::Check(query_fault(&mut ex, &atom, &bad)?))
        }
        r => r,
    }
}

/// Builds the witness or counterexample of a verdict.
pub(super) struct Extractor<'a, 's> {
    pub net: &'a Network,
    pub caps: &'a [i64],
    pub enc: &'a Encoding,
    pub fx: &'a mut Fixpoints<'s>,
    /// The initial states traces may start from: all of them, or (for a
    /// counterexample) those where the query fails.
    pub initial: StateSet,
}

impl Extractor<'_, '_> {
    /// One of the initial states traces may start from.
    pub(crate) fn init(&self) -> Result<State, Fail> {
        pick(self.net, self.enc, &self.initial)
    }

    fn fair(&self, s: &StateSet) -> Result<StateSet, Fail> {
        Ok(match self.fx.fair {
            Some(f) => s.intersect(self.fx.m, f)?,
            None => s.clone(),
        })
    }

    /// A shortest sequence of states from a state of `from` through
    /// `through` to `to` (the last state in `to`, every earlier one in
    /// `through`).
    pub(crate) fn shortest(
        &mut self,
        from: &StateSet,
        through: &StateSet,
        to: &StateSet,
    ) -> Result<Option<Vec<State>>, Fail> {
        let m = self.fx.m;
        let rel = self.fx.rel;
        let start = from.clone();
        // From the initial state through all of `Reach`, the search would
        // find reachability's own layers again: take them, up to the first
        // one that meets `to`.
        let reused = self.fx.layers.first() == Some(&start) && through == self.fx.reach;
        let mut layers = Vec::new();
        if reused {
            for layer in self.fx.layers {
                let hit = !layer.intersect(m, to)?.is_empty();
                layers.push(layer.clone());
                if hit {
                    break;
                }
            }
        } else {
            layers.push(start.clone());
        }
        let mut seen = start;
        loop {
            let Some(last) = layers.last() else {
                return Ok(None);
            };
            let hit = last.intersect(m, to)?;
            if !hit.is_empty() {
                let mut states = vec![pick(self.net, self.enc, &hit)?];
                for layer in layers.iter().rev().skip(1) {
                    let Some(next) = states.last() else { break };
                    let cands = layer.intersect(m, through)?;
                    let pre = predecessors_in(self.net, self.caps, self.enc, rel, &cands, next)?;
                    states.push(pick(self.net, self.enc, &pre)?);
                }
                states.reverse();
                return Ok(Some(states));
            }
            if reused {
                // The kept layers hold no target state.
                return Ok(None);
            }
            let expand = last.intersect(m, through)?;
            let k = layers.len();
            self.fx.work.step(m, || format!("trace search layer {k}"))?;
            let next = rel
                .post_of(m, &rel.partitions, &expand)?
                .intersect(m, self.fx.reach)?
                .minus(m, &seen)?;
            if next.is_empty() {
                return Ok(None);
            }
            seen = seen.union(m, &next)?;
            layers.push(next);
        }
    }

    /// A lasso from `from` staying in `z`, where `z` is a fixpoint of `EG`
    /// (every state of it has a successor in it; for fair `EG`, a path in it
    /// to a tick back into it).
    fn lasso(&mut self, prefix: Vec<State>, z: &StateSet) -> Result<(Vec<State>, usize), Fail> {
        let sem = Semantics::with_caps(self.net, self.caps);
        let internal = |msg: &str| Fail::Check(CheckError::Internal(msg.into()));
        let mut states = prefix;
        let mut cur = states
            .last()
            .cloned()
            .ok_or_else(|| internal("empty lasso prefix"))?;
        let mut seen: HashMap<State, usize> = HashMap::new();
        if self.fx.fair.is_none() {
            loop {
                if let Some(&k) = seen.get(&cur) {
                    return Ok((states, k));
                }
                seen.insert(cur.clone(), states.len() - 1);
                let succ = sem
                    .successors(&cur)
                    .map_err(|_| internal("fault inside a lasso"))?;
                let next = if succ.is_empty() {
                    cur.clone()
                } else {
                    let mut found = None;
                    for (_, s) in succ {
                        if contains(self.enc, z, &s)? {
                            found = Some(s);
                            break;
                        }
                    }
                    found.ok_or_else(|| internal("an EG state without successor in EG"))?
                };
                states.push(next.clone());
                cur = next;
            }
        }
        // Fair: rounds of "go to a state whose tick stays in z, tick".
        let m = self.fx.m;
        let pt = self.fx.pre_tick(z)?;
        let q = pt.intersect(m, z)?;
        loop {
            if let Some(&k) = seen.get(&cur) {
                return Ok((states, k));
            }
            seen.insert(cur.clone(), states.len() - 1);
            let from = StateSet::from_bdd(self.enc.state_bdd(&cur)?);
            let path = self
                .shortest(&from, z, &q)?
                .ok_or_else(|| internal("a fair EG state without a path to a tick"))?;
            states.extend(path.into_iter().skip(1));
            let before = states
                .last()
                .cloned()
                .ok_or_else(|| internal("empty path"))?;
            let tick = sem
                .step(&before, &Transition::Tick)
                .map_err(|_| internal("fault inside a lasso"))?
                .ok_or_else(|| internal("no tick where the fixpoint says one exists"))?;
            states.push(tick.clone());
            cur = tick;
        }
    }

    /// The trace a verdict on `f` shows, if its kind has one.
    pub(crate) fn trace_for(
        &mut self,
        f: &Formula,
        holds: bool,
        ev: &Evaluator<'_>,
        memo: &mut HashMap<Formula, StateSet>,
    ) -> Result<Option<(TraceKind, Trace)>, Fail> {
        let m = self.fx.m;
        let reach = self.fx.reach.clone();
        let init = self.init()?;
        let starts = self.initial.clone();
        let mut sat = |g: &Formula, fx: &mut Fixpoints<'_>| sat(fx, ev, memo, g);
        let (kind, states, loop_start) = match (f, holds) {
            (Formula::Ef(p), true) | (Formula::Ag(p), false) => {
                let sp = sat(p, self.fx)?;
                let target = if holds { sp } else { self.fx.not(&sp)? };
                let target = self.fair(&target)?;
                let kind = if holds {
                    TraceKind::Witness
                } else {
                    TraceKind::Counterexample
                };
                let Some(path) = self.shortest(&starts, &reach, &target)? else {
                    return Ok(None);
                };
                (kind, path, None)
            }
            (Formula::Eu(p, q), true) => {
                let sp = sat(p, self.fx)?;
                let sq = sat(q, self.fx)?;
                let target = self.fair(&sq)?;
                let Some(path) = self.shortest(&starts, &sp, &target)? else {
                    return Ok(None);
                };
                (TraceKind::Witness, path, None)
            }
            (Formula::Ex(p), true) | (Formula::Ax(p), false) => {
                let sp = sat(p, self.fx)?;
                let target = if holds { sp } else { self.fx.not(&sp)? };
                let target = self.fair(&target)?;
                let kind = if holds {
                    TraceKind::Witness
                } else {
                    TraceKind::Counterexample
                };
                let sem = Semantics::with_caps(self.net, self.caps);
                let succ = sem
                    .successors(&init)
                    .map_err(|e| Fail::Check(CheckError::Internal(e.to_string())))?;
                let next = if succ.is_empty() {
                    Some(init.clone())
                        .filter(|_| contains(self.enc, &target, &init).unwrap_or(false))
                } else {
                    let mut found = None;
                    for (_, s) in succ {
                        if contains(self.enc, &target, &s)? {
                            found = Some(s);
                            break;
                        }
                    }
                    found
                };
                let Some(next) = next else { return Ok(None) };
                (kind, vec![init.clone(), next], None)
            }
            (Formula::Eg(_), true) | (Formula::Af(_), false) => {
                // `EG φ` is `f`'s own set, `EG ¬φ` the complement of `AF φ`.
                let sf = sat(f, self.fx)?;
                let z = if holds { sf } else { self.fx.not(&sf)? };
                let kind = if holds {
                    TraceKind::Witness
                } else {
                    TraceKind::Counterexample
                };
                let (states, k) = self.lasso(vec![init.clone()], &z)?;
                (kind, states, Some(k))
            }
            (Formula::Au(p, q), false) => {
                // A finite run through ¬q to ¬p ∧ ¬q (fair) if there is
                // one, else a lasso staying in ¬q.
                let sp = sat(p, self.fx)?;
                let sq = sat(q, self.fx)?;
                let nq = self.fx.not(&sq)?;
                let stuck = self.fx.not(&sp)?.intersect(m, &nq)?;
                let stuck = self.fair(&stuck)?;
                match self.shortest(&starts, &nq, &stuck)? {
                    Some(path) => (TraceKind::Counterexample, path, None),
                    None => {
                        let z = self.fx.eg(&nq)?;
                        let (states, k) = self.lasso(vec![init.clone()], &z)?;
                        (TraceKind::Counterexample, states, Some(k))
                    }
                }
            }
            (Formula::LeadsTo(p, q), false) => {
                let sp = sat(p, self.fx)?;
                // `EG ¬q`, the complement of `AF q`.
                let afq = sat(&Formula::Af(q.clone()), self.fx)?;
                let z = self.fx.not(&afq)?;
                let bad = sp.intersect(m, &z)?;
                let Some(prefix) = self.shortest(&starts, &reach, &bad)? else {
                    return Ok(None);
                };
                let (states, k) = self.lasso(prefix, &z)?;
                (TraceKind::Counterexample, states, Some(k))
            }
            _ => return Ok(None),
        };
        let trace = connect(self.net, self.caps, &states, loop_start)?;
        replayed(self.net, self.caps, &trace)?;
        Ok(Some((kind, trace)))
    }
}
