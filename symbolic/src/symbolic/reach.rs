//! The reachable set: breadth-first, chained or delay-closed layers.

use super::fixpoint::Fixpoints;
use super::options::{Reachability, SymbolicOptions};
use super::witness::{backtrack, replayed};
use super::work::{Fail, Work};
use crate::bdd::Manager;
use crate::check::CheckError;
use crate::encode::Encoding;
use crate::model::Network;
use crate::relation::{BlindWrites, PreImage, Projections, Relation, StateSet, TickPowers};
use crate::semantics::{FaultReport, Semantics, StepError};
use num_bigint::BigUint;
use std::cell::OnceCell;
use std::time::{Duration, Instant};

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

/// Forward layers from the initial states, one at a time: breadth-first
/// (every layer kept: `layers[k]` holds the states first reached after `k`
/// transitions), or closed under time passing by the tick's powers (one
/// layer per action step, only the last kept). The reachable set's search
/// and goal-directed checks both advance it, and a checker keeps it between
/// questions, so the layers a goal-directed check computed are not computed
/// again.
pub(super) struct Forward {
    /// The states found so far.
    pub all: StateSet,
    /// The layers so far (breadth-first), or the last one (delay-closed).
    pub layers: Vec<StateSet>,
    /// The tick's powers, for delay-closed layers.
    delays: Option<TickPowers>,
    blind: BlindWrites,
    projections: Option<Projections>,
    /// Whether the last step added nothing: `all` is the reachable set.
    pub closed: bool,
    /// The time the last step took and the nodes of the frontier it
    /// stepped from: what the next step is expected to cost.
    pub last_step: Option<StepCost>,
}

/// What a step of a search took: its time, and the nodes of the set it
/// stepped from.
#[derive(Clone, Copy, Debug)]
pub(super) struct StepCost {
    pub time: Duration,
    pub nodes: usize,
}

impl StepCost {
    /// The expected time of a step from a set of `nodes` nodes: this
    /// one's, scaled by the nodes (zero before any step).
    pub(super) fn predict(cost: Option<StepCost>, nodes: usize) -> Duration {
        match cost {
            Some(c) if c.nodes > 0 => c.time.mul_f64(nodes as f64 / c.nodes as f64),
            _ => Duration::ZERO,
        }
    }
}

impl Forward {
    /// Breadth-first layers from `init`; frontiers of more than
    /// `blind_nodes` nodes take the blind writers' projections.
    pub(super) fn breadth_first(init: &StateSet, blind_nodes: usize) -> Forward {
        Forward {
            all: init.clone(),
            layers: vec![init.clone()],
            delays: None,
            blind: BlindWrites::new(blind_nodes),
            projections: None,
            closed: false,
            last_step: None,
        }
    }

    /// Layers closed under time passing from `init`, or `None` when the
    /// tick has no finite powers ([`TickPowers::new`]).
    pub(super) fn delay_closed(
        m: &Manager,
        rel: &Relation,
        init: &StateSet,
        blind_nodes: usize,
    ) -> Result<Option<Forward>, Fail> {
        let Some(delays) = TickPowers::new(m, rel.tick())? else {
            return Ok(None);
        };
        let start = delays.close(m, init)?;
        Ok(Some(Forward {
            all: start.clone(),
            layers: vec![start],
            delays: Some(delays),
            blind: BlindWrites::new(blind_nodes),
            projections: None,
            closed: false,
            last_step: None,
        }))
    }

    /// Whether the layers are breadth-first (exact distances).
    pub(super) fn is_breadth_first(&self) -> bool {
        self.delays.is_none()
    }

    /// The last layer.
    pub(super) fn frontier(&self) -> Result<&StateSet, Fail> {
        self.layers
            .last()
            .ok_or_else(|| Fail::Check(CheckError::Internal("no forward layer".into())))
    }

    /// Computes the next layer; `false` (and [`Forward::closed`]) when it
    /// adds nothing.
    pub(super) fn step(&mut self, m: &Manager, rel: &Relation) -> Result<bool, Fail> {
        if self.closed {
            return Ok(false);
        }
        let start = Instant::now();
        let projections = self.projections.take();
        let Some(frontier) = self.layers.last() else {
            return Err(Fail::Check(CheckError::Internal("no forward layer".into())));
        };
        let nodes = frontier.bdd().node_count();
        let img = match (
            &self.delays,
            self.blind.post_actions(m, rel, frontier, projections)?,
        ) {
            (Some(delays), Some((moved, carried))) => {
                self.projections = Some(carried.next.map(|p| delays.close(m, p))?);
                delays.close(m, &moved)?
            }
            // The whole image is closed, not only its states not found
            // before (`all` is closed already): the subtraction would cost
            // more than the smaller closure saves.
            (Some(delays), None) => delays.close(m, &rel.post_of(m, rel.actions(), frontier)?)?,
            (None, Some((moved, carried))) => {
                // The tick commutes with the projections (see `BlindWrites`).
                let tick = std::slice::from_ref(rel.tick());
                let ticked = carried.proj.map(|p| rel.post_of(m, tick, p))?;
                self.projections = Some(carried.next.union(m, &ticked)?);
                moved.union(m, &rel.post_of(m, tick, frontier)?)?
            }
            (None, None) => rel.post_of(m, &rel.partitions, frontier)?,
        };
        // United first, subtracted after: `grown` and `all` share every
        // node off the new states' paths, and `grown ∖ all` stops at each
        // shared node, where `img ∖ all` walks two unrelated diagrams (this
        // matters on many thin layers, such as the line tracer's
        // interleaving variant's 8,559).
        let grown = self.all.union(m, &img)?;
        if grown == self.all {
            self.closed = true;
            return Ok(false);
        }
        let new = grown.minus(m, &self.all)?;
        self.all = grown;
        if self.delays.is_some() {
            self.layers.clear();
        }
        self.layers.push(new);
        self.last_step = Some(StepCost {
            time: start.elapsed(),
            nodes,
        });
        Ok(true)
    }
}

impl Search<'_> {
    /// The states reachable from `init`, by [`SymbolicOptions`]'
    /// strategy; breadth-first up to the first layer holding a fault,
    /// whose report is then kept instead of going on.
    pub(crate) fn reachable(&self, init: StateSet, work: &mut Work) -> Result<Reach, Fail> {
        self.reachable_from(init, None, work)
    }

    /// [`Search::reachable`], where `resume` is forward
    /// progress from `init` kept from goal-directed checks, free of
    /// faults: its layers are continued instead of computed again where
    /// they are of the strategy's kind.
    pub(crate) fn reachable_from(
        &self,
        init: StateSet,
        resume: Option<Forward>,
        work: &mut Work,
    ) -> Result<Reach, Fail> {
        let Search {
            enc, rel, options, ..
        } = *self;
        let m = &enc.manager;
        let fault = StateSet::from_bdd(rel.fault.clone());
        let blind_nodes = options.tuning.blind_frontier_nodes;
        // The checker has chosen the strategy when the tuning left it open.
        let strategy = options.tuning.reachability.unwrap_or_default();
        // Kept layers holding a fault (a goal-directed check then handed
        // the question here) are not resumed: the closest fault may lie in
        // a layer before the last.
        let resume = match resume {
            Some(f) if f.all.intersect(m, &fault)?.is_empty() => Some(f),
            _ => None,
        };
        let resume = resume.filter(|f| match strategy {
            Reachability::Bfs => f.is_breadth_first(),
            Reachability::DelayClosed => !f.is_breadth_first(),
            Reachability::Chaining => f.closed,
        });
        // `Some`: the whole reachable set, with its breadth-first layers if
        // the strategy has them.
        let found = match (strategy, resume) {
            (_, Some(f)) if f.closed => {
                let layers = if f.is_breadth_first() {
                    f.layers
                } else {
                    Vec::new()
                };
                Some((f.all, layers))
            }
            (Reachability::Bfs, resume) => {
                let forward = resume.unwrap_or_else(|| Forward::breadth_first(&init, blind_nodes));
                return self.breadth_first(forward, work);
            }
            (Reachability::Chaining, _) => Some((chained(enc, rel, &init, work)?, Vec::new())),
            (Reachability::DelayClosed, resume) => {
                let forward = match resume {
                    Some(f) => Some(f),
                    None => Forward::delay_closed(m, rel, &init, blind_nodes)?,
                };
                match forward {
                    Some(f) => delay_closed(m, rel, f, work)?.map(|all| (all, Vec::new())),
                    None => None,
                }
            }
        };
        match found {
            Some((all, layers)) if all.intersect(m, &fault)?.is_empty() => {
                self.finish(all, layers, work)
            }
            // A fault is reachable: the breadth-first search finds the
            // closest one.
            _ => self.breadth_first(Forward::breadth_first(&init, blind_nodes), work),
        }
    }

    /// Breadth-first layers continued from `forward` up to the reachable
    /// set, or to the first layer holding a fault, whose report is then
    /// kept instead of going on.
    fn breadth_first(&self, mut forward: Forward, work: &mut Work) -> Result<Reach, Fail> {
        let Search {
            net,
            caps,
            enc,
            rel,
            ..
        } = *self;
        let m = &enc.manager;
        let fault = StateSet::from_bdd(rel.fault.clone());
        loop {
            let k = forward.layers.len() - 1;
            work.step_layer(m, k, forward.frontier()?, || {
                format!("reachability layer {k}")
            })?;
            let bad = forward.frontier()?.intersect(m, &fault)?;
            if !bad.is_empty() {
                let report = fault_report(net, caps, enc, rel, &forward.layers, &bad)?;
                return Ok(Reach {
                    all: forward.all,
                    layers: forward.layers,
                    dead: StateSet::from_bdd(m.ff()),
                    fair: None,
                    ranges: OnceCell::new(),
                    fault: Some(Box::new(report)),
                    count: OnceCell::new(),
                });
            }
            if !forward.step(m, rel)? {
                return self.finish(forward.all, forward.layers, work);
            }
        }
    }

    /// The reachable set `all` (free of faults) with its breadth-first
    /// `layers` (empty when another strategy found it): its deadlocked
    /// states, and its fair ones under time divergence.
    pub(super) fn finish(
        &self,
        all: StateSet,
        layers: Vec<StateSet>,
        work: &mut Work,
    ) -> Result<Reach, Fail> {
        let m = &self.enc.manager;
        let rel = self.rel;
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
        if self.time_divergence {
            let mut fx = Fixpoints {
                m,
                rel,
                reach: &reach.all,
                dead: &reach.dead,
                fair: None,
                layers: &[],
                ranges: &reach.ranges,
                how: self.options.tuning.pre_image,
                work,
            };
            let everything = reach.all.clone();
            let fair = fx.eg_fair_greatest_fixpoint(&everything)?;
            reach.fair = Some(fair);
        }
        Ok(reach)
    }
}

/// The reachable set by delay-closed layers continued from `forward`, or
/// `None` when a layer holds a fault (the breadth-first search then finds
/// the closest one, without exploring past faults first).
fn delay_closed(
    m: &Manager,
    rel: &Relation,
    mut forward: Forward,
    work: &mut Work,
) -> Result<Option<StateSet>, Fail> {
    let fault = StateSet::from_bdd(rel.fault.clone());
    let mut k = 0usize;
    loop {
        k += 1;
        work.step_layer(m, k, forward.frontier()?, || {
            format!("delay-closed reachability layer {k}")
        })?;
        if !forward.frontier()?.intersect(m, &fault)?.is_empty() {
            return Ok(None);
        }
        if !forward.step(m, rel)? {
            return Ok(Some(forward.all));
        }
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
        Err(StepError::Fault(f)) => {
            if let Some(stop) = crate::check::budget::stopped(&f.kind, "finding a model error") {
                return Err(Fail::Check(stop));
            }
            f
        }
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
