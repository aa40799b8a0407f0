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
//! Each question searches afresh: a goal-directed answer leaves no
//! reachable set for the next question (a forward side that closes has
//! found one, but it is not kept).

use super::checker::{Evidence, SymbolicChecker, Want};
use super::options::Reachability;
use super::witness::{backtrack, replayed};
use super::work::{Fail, Work};
use crate::bdd::Manager;
use crate::check::space::SpaceKey;
use crate::check::{CheckError, Direction, TraceKind};
use crate::ctl::Formula;
use crate::encode::expr::{Env, Evaluator};
use crate::relation::{PreImage, Relation, StateSet, TickPowers};

/// How `E<> p` and `A[] p` at the top of a formula are searched when the
/// reachable set is not known yet (see [`Tuning::goal`](super::Tuning::goal)).
/// Verdicts and traces are the same whichever is chosen.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum GoalSearch {
    /// Always compute the whole reachable set first.
    Full,
    /// Forward layers, stopping at the first one meeting the target.
    Forward,
    /// A backward fixpoint from the target, stopping at the initial state.
    Backward,
    /// Both, each step to the side whose frontier is smaller.
    #[default]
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
    /// The breadth-first layers so far (the first the initial states), or
    /// only the initial states when the forward side's layers were closed
    /// under time passing.
    layers: Vec<StateSet>,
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

/// A search for a reachable state of `goal`, on the relation `rel`.
struct Search<'a> {
    m: &'a Manager,
    rel: &'a Relation,
    how: PreImage,
    init: &'a StateSet,
    /// With delay-closed reachability ([`Reachability::DelayClosed`]), the
    /// tick's powers: the forward side's layers are then closed under time
    /// passing (one per action step; a trace's breadth-first layers are
    /// computed apart).
    delays: Option<TickPowers>,
}

impl Search<'_> {
    /// Whether a state of `goal` is reachable, by `strategy` (not `Full`).
    fn run(&self, goal: &StateSet, strategy: GoalSearch, work: &mut Work) -> Result<Found, Fail> {
        let m = self.m;
        let rel = self.rel;
        let start = match &self.delays {
            Some(d) => d.close(m, self.init)?,
            None => self.init.clone(),
        };
        let mut layers = vec![start.clone()];
        let mut seen = start;
        let mut back = goal.clone();
        let mut back_frontier = goal.clone();
        let bfs = self.delays.is_none();
        let found = |reached, by, layers| {
            Ok(Found {
                reached,
                by,
                layers: if bfs { layers } else { vec![self.init.clone()] },
            })
        };
        if !seen.intersect(m, goal)?.is_empty() {
            return found(true, Direction::Forward, layers);
        }
        if goal.is_empty() {
            return found(false, Direction::Backward, layers);
        }
        let mut k = 0usize;
        loop {
            k += 1;
            let forward = match strategy {
                GoalSearch::Forward => true,
                GoalSearch::Backward => false,
                _ => {
                    let last = layers.last().map_or(0, |l| l.bdd().node_count());
                    last <= back_frontier.bdd().node_count()
                }
            };
            if forward {
                work.step(m, || format!("goal search forward layer {k}"))?;
                let Some(frontier) = layers.last() else {
                    return Err(Fail::Check(CheckError::Internal("no forward layer".into())));
                };
                let img = match &self.delays {
                    Some(d) => d.close(m, &rel.post_of(m, rel.actions(), frontier)?)?,
                    None => rel.post_of(m, &rel.partitions, frontier)?,
                };
                // United first, subtracted after (see `Search::reachable`).
                let grown = seen.union(m, &img)?;
                if grown == seen {
                    return found(false, Direction::Forward, layers);
                }
                let new = grown.minus(m, &seen)?;
                seen = grown;
                let met = !new.intersect(m, &back)?.is_empty();
                layers.push(new);
                if met {
                    return found(true, Direction::Forward, layers);
                }
            } else {
                work.step(m, || format!("goal search backward iteration {k}"))?;
                let pre = rel.pre_of(m, &rel.partitions, &back_frontier, self.how)?;
                let grown = back.union(m, &pre)?;
                if grown == back {
                    return found(false, Direction::Backward, layers);
                }
                let new = grown.minus(m, &back)?;
                back = grown;
                let met = !new.intersect(m, &seen)?.is_empty();
                back_frontier = new;
                if met {
                    return found(true, Direction::Backward, layers);
                }
            }
        }
    }

    /// The forward layers from `layers` on, up to the first meeting
    /// `target` (which is reachable).
    fn layers_to(
        &self,
        mut layers: Vec<StateSet>,
        target: &StateSet,
        work: &mut Work,
    ) -> Result<Vec<StateSet>, Fail> {
        let m = self.m;
        let rel = self.rel;
        let mut seen = StateSet::from_bdd(m.ff());
        for l in &layers {
            seen = seen.union(m, l)?;
        }
        loop {
            let Some(last) = layers.last() else {
                return Err(Fail::Check(CheckError::Internal("no forward layer".into())));
            };
            if !last.intersect(m, target)?.is_empty() {
                return Ok(layers);
            }
            let k = layers.len();
            work.step(m, || format!("goal trace layer {k}"))?;
            let img = rel.post_of(m, &rel.partitions, last)?;
            let grown = seen.union(m, &img)?;
            if grown == seen {
                return Err(Fail::Check(CheckError::Internal(
                    "a goal found reachable is not met by the forward layers".into(),
                )));
            }
            let new = grown.minus(m, &seen)?;
            seen = grown;
            layers.push(new);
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
    /// be reachable (whose report the full check gives).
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
        let how = self.symbolic.tuning.pre_image;
        let reachability = self.symbolic.tuning.reachability;
        let model = self.ensure_model(key)?;
        if model.reach.is_some() {
            return Ok(None);
        }
        let reachability =
            reachability.unwrap_or_else(|| Reachability::chosen_for(&model.net, &key.caps));
        let net = model.net.clone();
        let m = &model.enc.manager;
        let rel = &model.rel;
        let ev = Evaluator {
            net: &net,
            enc: &model.enc,
        };
        let init = StateSet::from_bdd(rel.initial.clone());
        let answer = (|| -> Result<Option<(bool, Option<Evidence>, Direction)>, Fail> {
            let delays = match reachability {
                Reachability::DelayClosed => TickPowers::new(m, rel.tick())?,
                _ => None,
            };
            let search = Search {
                m,
                rel,
                how,
                init: &init,
                delays,
            };
            let Some(goal) = goal_of(m, &ev, rel, f)? else {
                return Ok(None);
            };
            let everything = goal.target.union(m, &goal.faults)?;
            let found = search.run(&everything, strategy, work)?;
            if !found.reached {
                return Ok(Some((!goal.holds_if_reached, None, found.by)));
            }
            if !goal.faults.is_empty() {
                let faulty = search.run(&goal.faults, strategy, work)?;
                if faulty.reached {
                    return Ok(None);
                }
            }
            let trace = match goal.kind {
                Some(kind) if want == Want::Trace => {
                    let layers = search.layers_to(found.layers, &goal.target, work)?;
                    let Some(last) = layers.last() else {
                        return Err(Fail::Check(CheckError::Internal("no forward layer".into())));
                    };
                    let hit = last.intersect(m, &goal.target)?;
                    let trace = backtrack(&net, &key.caps, &model.enc, rel, &layers, &hit)?;
                    replayed(&net, &key.caps, &trace)?;
                    Some((kind, trace))
                }
                _ => None,
            };
            Ok(Some((goal.holds_if_reached, trace, found.by)))
        })();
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
