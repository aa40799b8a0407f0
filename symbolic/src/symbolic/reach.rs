//! The reachable set: breadth-first, chained or delay-closed layers.

use super::fixpoint::Fixpoints;
use super::options::{Reachability, SymbolicOptions};
use super::witness::{backtrack, replayed};
use super::work::{Fail, Work};
use crate::bdd::Manager;
use crate::check::CheckError;
use crate::encode::Encoding;
use crate::model::Network;
use crate::relation::{BlindWrites, PreImage, Relation, StateSet, TickPowers};
use crate::semantics::{FaultReport, Semantics, StepError};
use num_bigint::BigUint;
use std::cell::OnceCell;

/// A reachable set with what the fixpoints inside it need.
pub(super) struct Reach {
    pub all: StateSet,
    /// The breadth-first layers: `layers[k]` holds the states first reached
    /// after `k` transitions; empty when another strategy computed the set.
    pub layers: Vec<StateSet>,
    pub dead: StateSet,
    pub fair: Option<StateSet>,
    /// The partitions' ranges in `all`, computed on first use (see
    /// `Fixpoints::ranges`).
    pub ranges: OnceCell<Vec<StateSet>>,
    /// The fault closest to the initial state, if one is reachable.
    pub fault: Option<Box<FaultReport>>,
    /// The number of states of `all`, counted on first use (every verdict
    /// reports it).
    pub count: OnceCell<BigUint>,
}

impl Reach {
    /// The fixpoints inside this reachable set, through `rel`'s partitions.
    pub(super) fn fixpoints<'a>(
        &'a self,
        m: &'a Manager,
        rel: &'a Relation,
        how: PreImage,
        work: &'a mut Work,
    ) -> Fixpoints<'a> {
        Fixpoints {
            m,
            rel,
            reach: &self.all,
            dead: &self.dead,
            fair: self.fair.as_ref(),
            layers: &self.layers,
            ranges: &self.ranges,
            how,
            work,
        }
    }
}

/// What a reachability search runs on: one encoding of a network, with the
/// question's fairness setting and the engine's options.
pub(super) struct Search<'a> {
    /// The network the encoding is of.
    pub net: &'a Network,
    /// The clock caps of the encoding.
    pub caps: &'a [i64],
    pub enc: &'a Encoding,
    pub rel: &'a Relation,
    /// Whether `Fair` is computed too ([`crate::check::Options::time_divergence`]).
    pub time_divergence: bool,
    pub options: &'a SymbolicOptions,
}

/// Chained forward reachability: `R₀ = {init}`; an iteration applies the
/// partitions in turn, `N := N ∪ (post_p(N) ∖ R)`, `R := R ∪ N`, starting
/// from the previous iteration's new states; it stops when an iteration
/// adds nothing.
fn chained(
    enc: &Encoding,
    rel: &Relation,
    init: &StateSet,
    work: &mut Work,
) -> Result<StateSet, Fail> {
    let m = &enc.manager;
    let mut all = init.clone();
    let mut frontier = all.clone();
    let mut k = 0usize;
    while !frontier.is_empty() {
        k += 1;
        work.step_layer(m, k, &frontier, || {
            format!("chained reachability iteration {k}")
        })?;
        let mut new = frontier.clone();
        for p in &rel.partitions {
            let grown = all.union(m, &p.post(m, &new)?)?;
            if grown != all {
                // Cheap: see `Search::reachable`.
                let img = grown.minus(m, &all)?;
                all = grown;
                new = new.union(m, &img)?;
            }
        }
        frontier = new.minus(m, &frontier)?;
    }
    Ok(all)
}

/// The reachable set by [`Reachability::DelayClosed`], or `None` when the
/// tick has no finite powers ([`TickPowers::new`]) or a layer holds a
/// fault (the breadth-first search then finds the closest one, without
/// exploring past faults first).
fn delay_closed(
    enc: &Encoding,
    rel: &Relation,
    init: &StateSet,
    work: &mut Work,
    blind_frontier_nodes: usize,
) -> Result<Option<StateSet>, Fail> {
    let m = &enc.manager;
    let Some(delays) = TickPowers::new(m, rel.tick())? else {
        return Ok(None);
    };
    let fault = StateSet::from_bdd(rel.fault.clone());
    let mut blind = BlindWrites::new(blind_frontier_nodes);
    let mut all = delays.close(m, init)?;
    let mut frontier = all.clone();
    let mut projections = None;
    let mut k = 0usize;
    loop {
        k += 1;
        work.step_layer(m, k, &frontier, || {
            format!("delay-closed reachability layer {k}")
        })?;
        if !frontier.intersect(m, &fault)?.is_empty() {
            return Ok(None);
        }
        let moved = match blind.post_actions(m, rel, &frontier, projections.take())? {
            Some((moved, carried)) => {
                projections = Some(carried.next.map(|p| delays.close(m, p))?);
                moved
            }
            None => rel.post_of(m, rel.actions(), &frontier)?,
        };
        // The whole image is closed, not only its states not found before
        // (`all` is closed already): the subtraction would cost more than
        // the smaller closure saves.
        let grown = all.union(m, &delays.close(m, &moved)?)?;
        if grown == all {
            return Ok(Some(all));
        }
        frontier = grown.minus(m, &all)?;
        all = grown;
    }
}

impl Search<'_> {
    /// The states reachable from `init`, by [`SymbolicOptions`]'
    /// strategy; breadth-first up to the first layer holding a fault,
    /// whose report is then kept instead of going on.
    pub(crate) fn reachable(&self, init: StateSet, work: &mut Work) -> Result<Reach, Fail> {
        let Search {
            net,
            caps,
            enc,
            rel,
            time_divergence,
            options,
        } = *self;
        let how = options.tuning.pre_image;
        let m = &enc.manager;
        let fault = StateSet::from_bdd(rel.fault.clone());
        let mut all = init.clone();
        let mut frontier = init.clone();
        let mut layers = vec![init.clone()];
        let mut done = false;
        // The checker has chosen the strategy when the tuning left it open.
        let found = match options.tuning.reachability.unwrap_or_default() {
            Reachability::Bfs => None,
            Reachability::Chaining => Some(chained(enc, rel, &init, work)?),
            Reachability::DelayClosed => {
                delay_closed(enc, rel, &init, work, options.tuning.blind_frontier_nodes)?
            }
        };
        if let Some(r) = found {
            if r.intersect(m, &fault)?.is_empty() {
                all = r;
                layers.clear();
                done = true;
            }
        }
        // `done`: another strategy found the whole reachable set, free of faults.
        if !done {
            let mut blind = BlindWrites::new(options.tuning.blind_frontier_nodes);
            let mut projections = None;
            loop {
                // `done` is set only before the loop; it ends by `break` or `return`.
                let k = layers.len() - 1;
                work.step_layer(m, k, &frontier, || format!("reachability layer {k}"))?;
                let bad = frontier.intersect(m, &fault)?;
                if !bad.is_empty() {
                    let report = fault_report(net, caps, enc, rel, &layers, &bad)?;
                    return Ok(Reach {
                        all,
                        layers,
                        dead: StateSet::from_bdd(m.ff()),
                        fair: None,
                        ranges: OnceCell::new(),
                        fault: Some(Box::new(report)),
                        count: OnceCell::new(),
                    });
                }
                let img = match blind.post_actions(m, rel, &frontier, projections.take())? {
                    Some((moved, carried)) => {
                        // The tick commutes with the projections (see `BlindWrites`).
                        let tick = std::slice::from_ref(rel.tick());
                        let ticked = carried.proj.map(|p| rel.post_of(m, tick, p))?;
                        projections = Some(carried.next.union(m, &ticked)?);
                        moved.union(m, &rel.post_of(m, tick, &frontier)?)?
                    }
                    None => rel.post_of(m, &rel.partitions, &frontier)?,
                };
                // United first, subtracted after: `grown` and `all` share every
                // node off the new states' paths, and `grown ∖ all` stops at
                // each shared node, where `img ∖ all` walks two unrelated
                // diagrams (this matters on many thin layers, such as the line
                // tracer's interleaving variant's 8,559).
                let grown = all.union(m, &img)?;
                if grown == all {
                    break;
                }
                let new = grown.minus(m, &all)?;
                all = grown;
                layers.push(new.clone());
                frontier = new;
            }
        }
        let mut enabled = m.ff();
        for p in &rel.partitions {
            enabled = m.or(&enabled, &p.enabled)?;
        }
        let dead = all.minus(m, &StateSet::from_bdd(enabled))?;
        let mut reach = Reach {
            all,
            layers,
            dead,
            fair: None,
            ranges: OnceCell::new(),
            fault: None,
            count: OnceCell::new(),
        };
        if time_divergence {
            let mut fx = Fixpoints {
                m,
                rel,
                reach: &reach.all,
                dead: &reach.dead,
                fair: None,
                layers: &[],
                ranges: &reach.ranges,
                how,
                work,
            };
            let everything = reach.all.clone();
            let fair = fx.eg_fair_greatest_fixpoint(&everything)?;
            reach.fair = Some(fair);
        }
        Ok(reach)
    }
}

/// The report of a fault in `bad` (a subset of the last layer): a shortest
/// trace to one of its states, and the fault the semantics meets there.
fn fault_report(
    net: &Network,
    caps: &[i64],
    enc: &Encoding,
    rel: &Relation,
    layers: &[StateSet],
    bad: &StateSet,
) -> Result<FaultReport, Fail> {
    let trace = backtrack(net, caps, enc, rel, layers, bad)?;
    let sem = Semantics::with_caps(net, caps);
    let fault = match sem.successors(trace.last()) {
        Err(StepError::Fault(f)) => f,
        Ok(_) => {
            return Err(Fail::Check(CheckError::Internal(
                "the symbolic fault set holds a state in which the semantics does not fault".into(),
            )))
        }
        Err(e) => return Err(Fail::Check(CheckError::Internal(e.to_string()))),
    };
    replayed(net, caps, &trace)?;
    Ok(FaultReport::new(net, fault, trace))
}
