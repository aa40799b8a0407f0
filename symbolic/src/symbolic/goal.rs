//! Goal-directed checks: `E<> p` and `A[] p` (and their negations) at the
//! top of a formula, with `p` free of temporal operators, answered by a
//! search for a reachable state of a target instead of fixpoints inside
//! the whole reachable set.
//!
//! `E<> p` holds iff a state of `p` is reachable, `A[] p` iff no state of
//! `¬p` is. Three searches answer "is a state of `G` reachable from the
//! initial state":
//!
//! - *forward*: breadth-first layers from the initial state (closed under
//!   time passing, one per action step, with delay-closed reachability),
//!   stopping at the first layer meeting `G` (or when a layer adds
//!   nothing);
//! - *backward*: `μZ. G ∪ pre(Z)` over all encoded states, stopping when it
//!   meets the initial state (or closes);
//! - *interleaved*: both, each step given to the side whose frontier has
//!   fewer BDD nodes, stopping when they meet or either closes.
//!
//! **Model errors.** A check reports a reachable model error (a fault of
//! the model, or of a query atom in a reachable state) instead of a
//! verdict, whatever the query's target. So the search's goal is the
//! target together with every state where a fault is enabled (`F`); when
//! it is not reachable the answer is exact. When it is, the target alone
//! counts only if `F` is not reachable (a second search, trivial where `F`
//! is empty, as in most models); if `F` is, the check is handed back to
//! the whole reachable set, which reports the error exactly as always.
//!
//! **Traces.** A witness of `E<> p` and a counterexample of `A[] p` are a
//! shortest run to the target, read off breadth-first layers as the full
//! check reads them off reachability's (same layers, same picks), and
//! replayed on the explicit semantics. The layers are the forward side's
//! own where they are breadth-first; otherwise they are computed up to
//! the target, which is then known to be reachable.
//!
//! The forward layers are kept in the encoding: a later question looks in
//! them first and continues them, and once they close they are the
//! reachable set (`Search::reachable_from` resumes them too).

use super::checker::{Encoded, Evidence, SymbolicChecker, Want};
use super::options::Reachability;
use super::reach::{Forward, Search as ReachSearch, StepCost};
use super::witness::{backtrack, replayed};
use super::work::{Fail, Work};
use crate::bdd::Manager;
use crate::check::space::SpaceKey;
use crate::check::{CheckError, Direction, TraceKind};
use crate::ctl::Formula;
use crate::encode::expr::{Env, Evaluator};
use crate::relation::{PreImage, Relation, StateSet};
use std::time::{Duration, Instant};

/// How `E<> p` and `A[] p` at the top of a formula are searched when the
/// reachable set is not known yet (see [`Tuning::goal`](super::Tuning::goal)).
/// Verdicts and traces are the same whichever is chosen.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum GoalSearch {
    /// Both sides as [`GoalSearch::Interleaved`], except that the backward
    /// side gets no step that would take it beyond twice the time the
    /// forward side has taken in the same question, with the forward step
    /// it is spared (each step's time expected from the last one's, scaled
    /// by the frontier's nodes). The forward layers are kept for later
    /// questions and the backward side's work is not, so a question costs
    /// at most about three times the forward layers it adds: a model with
    /// many queries is not much slower than with the whole reachable set
    /// computed first, and one whose target is far forward but near
    /// backward (Fischer's mutual exclusion) is answered by the backward
    /// fixpoint. Which side answers can vary from run to run (it depends
    /// on time); the verdict and the trace do not.
    #[default]
    Auto,
    /// Always compute the whole reachable set first.
    Full,
    /// Forward layers, stopping at the first one meeting the target.
    Forward,
    /// A backward fixpoint from the target, stopping at the initial state.
    Backward,
    /// Both, each step to the side whose frontier has fewer nodes.
    Interleaved,
}

/// The question a goal-directed check answers: is a state of `target`
/// reachable, and what that says about the formula.
struct Goal {
    /// The states the search looks for (`p` for `E<> p`, `¬p` for `A[] p`).
    target: StateSet,
    /// The states where a fault of the model or of a query atom is enabled.
    faults: StateSet,
    /// Whether the formula holds when `target` is reachable.
    holds_if_reached: bool,
    /// The trace kind shown when `target` is reached (`None` under a
    /// negation, which shows none).
    kind: Option<TraceKind>,
}

/// The answer of a search.
struct Found {
    reached: bool,
    /// The side whose step decided.
    by: Direction,
}

/// `p`'s states over all encodings, with the states where one of its
/// atoms faults, or `None` when `p` is not a boolean combination of atoms.
fn propositional(
    m: &Manager,
    ev: &Evaluator<'_>,
    p: &Formula,
) -> Result<Option<(StateSet, StateSet)>, Fail> {
    let both = |a: &Formula, b: &Formula| -> Result<Option<_>, Fail> {
        let (Some(a), Some(b)) = (propositional(m, ev, a)?, propositional(m, ev, b)?) else {
            return Ok(None);
        };
        Ok(Some((a, b)))
    };
    let full = StateSet::from_bdd(m.tt());
    Ok(Some(match p {
        Formula::Atom(e) => {
            let (v, fault) = ev.eval_bool(e, &Env::default(), &vec![])?;
            (StateSet::from_bdd(v), StateSet::from_bdd(fault))
        }
        Formula::Not(a) => {
            let Some((a, fa)) = propositional(m, ev, a)? else {
                return Ok(None);
            };
            (full.minus(m, &a)?, fa)
        }
        Formula::And(a, b) | Formula::Or(a, b) | Formula::Imply(a, b) => {
            let Some(((a, fa), (b, fb))) = both(a, b)? else {
                return Ok(None);
            };
            let v = match p {
                Formula::And(..) => a.intersect(m, &b)?,
                Formula::Or(..) => a.union(m, &b)?,
                _ => full.minus(m, &a)?.union(m, &b)?,
            };
            (v, fa.union(m, &fb)?)
        }
        _ => return Ok(None),
    }))
}

/// The goal of `f`, if `f` is `E<> p`, `A[] p` or the negation of one with
/// `p` a boolean combination of atoms.
fn goal_of(
    m: &Manager,
    ev: &Evaluator<'_>,
    rel: &Relation,
    f: &Formula,
) -> Result<Option<Goal>, Fail> {
    let (negated, inner) = match f {
        Formula::Not(g) => (true, &**g),
        g => (false, g),
    };
    let (existential, p) = match inner {
        Formula::Ef(p) => (true, p),
        Formula::Ag(p) => (false, p),
        _ => return Ok(None),
    };
    let Some((sp, query_faults)) = propositional(m, ev, p)? else {
        return Ok(None);
    };
    let target = if existential {
        sp
    } else {
        StateSet::from_bdd(m.tt()).minus(m, &sp)?
    };
    let faults = query_faults.union(m, &StateSet::from_bdd(rel.fault.clone()))?;
    let kind = match (negated, existential) {
        (true, _) => None,
        (false, true) => Some(TraceKind::Witness),
        (false, false) => Some(TraceKind::Counterexample),
    };
    Ok(Some(Goal {
        target,
        faults,
        holds_if_reached: existential != negated,
        kind,
    }))
}

/// A search for a reachable state of a goal, on the relation `rel`, its
/// forward side continuing `forward` (the layers kept from earlier
/// questions).
struct Search<'a> {
    m: &'a Manager,
    rel: &'a Relation,
    how: PreImage,
    forward: &'a mut Forward,
}

impl Search<'_> {
    /// Whether a state of `goal` is reachable, by `strategy` (not `Full`).
    /// The layers kept answer first; a search that goes on adds its
    /// forward layers to them.
    fn run(
        &mut self,
        goal: &StateSet,
        strategy: GoalSearch,
        work: &mut Work,
    ) -> Result<Found, Fail> {
        let m = self.m;
        let rel = self.rel;
        let found = |reached, by| Ok(Found { reached, by });
        if !self.forward.all.intersect(m, goal)?.is_empty() {
            return found(true, Direction::Forward);
        }
        if self.forward.closed {
            return found(false, Direction::Forward);
        }
        if goal.is_empty() {
            return found(false, Direction::Backward);
        }
        let mut back = goal.clone();
        let mut back_frontier = goal.clone();
        // The time each side has taken in this search, and what the
        // backward side's last step took.
        let (mut forward_spent, mut backward_spent) = (Duration::ZERO, Duration::ZERO);
        let mut backward_step: Option<StepCost> = None;
        let mut k = 0usize;
        loop {
            k += 1;
            let forward_nodes = self.forward.frontier()?.bdd().node_count();
            let backward_nodes = back_frontier.bdd().node_count();
            let forward = match strategy {
                GoalSearch::Forward => true,
                GoalSearch::Backward => false,
                GoalSearch::Auto => {
                    // The smaller frontier, the backward side's only while
                    // it has taken at most twice what the forward side has
                    // with the step it is spared (the forward layers are
                    // kept for later questions, the backward side's are not).
                    let ahead = StepCost::predict(self.forward.last_step, forward_nodes);
                    let back = StepCost::predict(backward_step, backward_nodes);
                    forward_nodes <= backward_nodes
                        || backward_spent + back > (forward_spent + ahead) * 2
                }
                _ => forward_nodes <= backward_nodes,
            };
            if forward {
                work.step(m, || format!("goal search forward layer {k}"))?;
                let start = Instant::now();
                let stepped = self.forward.step(m, rel)?;
                forward_spent += start.elapsed();
                if !stepped {
                    return found(false, Direction::Forward);
                }
                let new = self.forward.frontier()?;
                if !new.intersect(m, &back)?.is_empty() {
                    return found(true, Direction::Forward);
                }
            } else {
                work.step(m, || format!("goal search backward iteration {k}"))?;
                let start = Instant::now();
                let pre = rel.pre_of(m, &rel.partitions, &back_frontier, self.how)?;
                let grown = back.union(m, &pre)?;
                if grown == back {
                    return found(false, Direction::Backward);
                }
                let new = grown.minus(m, &back)?;
                back = grown;
                let met = !new.intersect(m, &self.forward.all)?.is_empty();
                let time = start.elapsed();
                backward_spent += time;
                backward_step = Some(StepCost {
                    time,
                    nodes: backward_nodes,
                });
                back_frontier = new;
                if met {
                    return found(true, Direction::Backward);
                }
            }
        }
    }
}

/// The breadth-first layers of `bfs` up to the first meeting `target`
/// (which is reachable), computing more if needed: the layers of a
/// shortest run to it.
fn layers_to<'a>(
    m: &Manager,
    rel: &Relation,
    bfs: &'a mut Forward,
    target: &StateSet,
    work: &mut Work,
) -> Result<&'a [StateSet], Fail> {
    let mut k = 0;
    loop {
        while k < bfs.layers.len() {
            if !bfs.layers[k].intersect(m, target)?.is_empty() {
                return Ok(&bfs.layers[..=k]);
            }
            k += 1;
        }
        work.step(m, || format!("goal trace layer {k}"))?;
        if !bfs.step(m, rel)? {
            return Err(Fail::Check(CheckError::Internal(
                "a goal found reachable is not met by the forward layers".into(),
            )));
        }
    }
}

impl SymbolicChecker {
    /// `f` answered by a goal-directed search ([`GoalSearch`]) on `key`'s
    /// space, or `None` where the whole reachable set is needed or known:
    /// when goal-directed checks are off ([`Options::goal_directed`](crate::check::Options::goal_directed)) or
    /// the tuning says [`GoalSearch::Full`], the check wants more than
    /// the verdict and its trace, time divergence is on (the target must
    /// then start a fair run, which needs the reachable set), the network
    /// has several initial states, `f` is not of the form, or a fault may
    /// be reachable (whose report the full check gives). The forward
    /// layers are kept in the encoding; once they close, they are its
    /// reachable set.
    pub(super) fn goal_directed(
        &mut self,
        key: &SpaceKey,
        f: &Formula,
        work: &mut Work,
        want: Want,
    ) -> Result<Option<(bool, Option<Evidence>)>, CheckError> {
        let strategy = self.symbolic.tuning.goal;
        if strategy == GoalSearch::Full
            || !self.options.goal_directed
            || !matches!(want, Want::Holds | Want::Trace)
            || self.options.time_divergence
            || self.net.initial_state_count() != 1
            || !matches!(f, Formula::Ef(_) | Formula::Ag(_) | Formula::Not(_))
        {
            return Ok(None);
        }
        let mut symbolic = self.symbolic.clone();
        let model = self.ensure_model(key)?;
        if model.reach.is_some() {
            return Ok(None);
        }
        let reachability = symbolic
            .tuning
            .reachability
            .unwrap_or_else(|| Reachability::chosen_for(&model.net, &key.caps));
        symbolic.tuning.reachability = Some(reachability);
        let how = symbolic.tuning.pre_image;
        let blind_nodes = symbolic.tuning.blind_frontier_nodes;
        let net = model.net.clone();
        let Encoded {
            enc,
            rel,
            reach,
            forward,
            trace_layers,
            ..
        } = model;
        let m = &enc.manager;
        let ev = Evaluator { net: &net, enc };
        let init = StateSet::from_bdd(rel.initial.clone());
        let answer = (|| -> Result<Option<(bool, Option<Evidence>, Direction)>, Fail> {
            let Some(goal) = goal_of(m, &ev, rel, f)? else {
                return Ok(None);
            };
            let kept = match forward.take() {
                Some(kept) => kept,
                None if reachability == Reachability::DelayClosed => {
                    match Forward::delay_closed(m, rel, &init, blind_nodes)? {
                        Some(layers) => layers,
                        None => Forward::breadth_first(&init, blind_nodes),
                    }
                }
                None => Forward::breadth_first(&init, blind_nodes),
            };
            let mut search = Search {
                m,
                rel,
                how,
                forward: forward.insert(kept),
            };
            let everything = goal.target.union(m, &goal.faults)?;
            let found = search.run(&everything, strategy, work)?;
            if !found.reached {
                return Ok(Some((!goal.holds_if_reached, None, found.by)));
            }
            if !goal.faults.is_empty() && search.run(&goal.faults, strategy, work)?.reached {
                return Ok(None);
            }
            let trace = match goal.kind {
                Some(kind) if want == Want::Trace => {
                    let bfs = if search.forward.is_breadth_first() {
                        &mut *search.forward
                    } else {
                        trace_layers
                            .get_or_insert_with(|| Forward::breadth_first(&init, blind_nodes))
                    };
                    let layers = layers_to(m, rel, bfs, &goal.target, work)?;
                    let Some(last) = layers.last() else {
                        return Err(Fail::Check(CheckError::Internal("no forward layer".into())));
                    };
                    let hit = last.intersect(m, &goal.target)?;
                    let trace = backtrack(&net, &key.caps, enc, rel, layers, &hit)?;
                    replayed(&net, &key.caps, &trace)?;
                    Some((kind, trace))
                }
                _ => None,
            };
            Ok(Some((goal.holds_if_reached, trace, found.by)))
        })();
        // Forward layers that closed are the reachable set.
        let closed = answer.is_ok() && forward.as_ref().is_some_and(|f| f.closed);
        let answer = answer.and_then(|a| {
            if closed {
                let search = ReachSearch {
                    net: &net,
                    caps: &key.caps,
                    enc,
                    rel,
                    time_divergence: false,
                    options: &symbolic,
                };
                *reach = Some(search.reachable_from(init.clone(), forward.take(), work)?);
                *trace_layers = None;
            }
            Ok(a)
        });
        match answer {
            Ok(Some((holds, trace, by))) => {
                work.direction = Some(by);
                Ok(Some((holds, trace)))
            }
            Ok(None) => Ok(None),
            Err(e) => Err(work.error(m, e)),
        }
    }
}
