//! Building the partitions of a network (see [the module docs](super)).

use super::{Cluster, Partition, Relation};
use crate::bdd::{Bdd, BddError, Manager};
use crate::encode::bits::{self, SymInt};
use crate::encode::expr::{Env, Evaluator, Exec, Frame, SymVal};
use crate::encode::{EncodeError, Encoding, SlotId};
use crate::model::{
    ChannelId, ChannelRef, Direction, LocationId, LocationKind, Network, ProcessId,
};
use crate::semantics::{Participant, Semantics};
use std::collections::BTreeSet;

/// At most this many select valuations per edge (each is a partition).
const MAX_SELECTS: u128 = 1 << 18;
/// At most this many partitions per broadcast sender.
const MAX_COMBINATIONS: u128 = 1 << 16;

/// One edge with its select values fixed, in its source location.
struct EdgeInstance {
    participant: Participant,
    /// Source location and guard hold.
    ready: Bdd,
    /// For a synchronising edge: its direction and, per channel its index may
    /// denote, where it is ready on that channel.
    sync: Option<(Direction, Vec<(ChannelId, Bdd)>)>,
    frame: Frame,
}

impl EdgeInstance {
    fn on(&self, c: ChannelId, dir: Direction) -> Option<&Bdd> {
        match &self.sync {
            Some((d, chans)) if *d == dir => chans.iter().find(|(x, _)| *x == c).map(|(_, b)| b),
            _ => None,
        }
    }
}

/// One process's part in a partition: an edge instance it takes, always
/// (`when` is `None`) or only in the states where `when` holds. A receiver
/// whose ready edges on the channel are pairwise disjoint takes the one
/// that is ready, or none on a broadcast: that choice is a function of the
/// state, so it needs no partition of its own.
#[derive(Clone)]
struct Part<'i> {
    inst: &'i EdgeInstance,
    when: Option<Bdd>,
}

impl<'i> Part<'i> {
    fn always(inst: &'i EdgeInstance) -> Self {
        Part { inst, when: None }
    }
}

/// How another process takes part in a broadcast or rendezvous.
enum Taking<'i> {
    /// One of these, each its own partition (`None`: not at all).
    OneOf(Vec<(Option<&'i EdgeInstance>, Bdd)>),
    /// The ready one of these edges, whose ready states are disjoint.
    Ready(Vec<(&'i EdgeInstance, Bdd)>),
}

/// Where a process is after a transition.
enum NewLocation {
    /// Where it was (it does not take part).
    Stays,
    /// At this location.
    To(LocationId),
    /// At the target of the first pair whose condition holds (the
    /// conditions are disjoint), where it was if none does.
    Where(Vec<(Bdd, LocationId)>),
}

/// Whether no two of `conds` hold together.
fn pairwise_disjoint(m: &Manager, conds: &[&Bdd]) -> Result<bool, BddError> {
    for (i, a) in conds.iter().enumerate() {
        for b in &conds[i + 1..] {
            if !m.and(a, b)?.is_false() {
                return Ok(false);
            }
        }
    }
    Ok(true)
}

/// A partition's relation gets a new cluster before a written slot when
/// the current cluster has more nodes than this (see the module docs of `relation`). Fischer's partitions stay one cluster each; the line
/// tracer's position update becomes three (`en ∧ x`, `y`, the location).
const CLUSTER_NODES: usize = 1000;

/// The clusters of a relation from its conjuncts and the current copies
/// each writes, with the variables each image quantifies after each one.
fn schedule_clusters(m: &Manager, parts: Vec<(Bdd, Vec<u32>)>) -> Result<Vec<Cluster>, BddError> {
    let supports: Vec<Vec<u32>> = parts
        .iter()
        .map(|(rel, _)| m.support(rel))
        .collect::<Result<_, _>>()?;
    let written: Vec<u32> = parts
        .iter()
        .flat_map(|(_, vars)| vars.iter().copied())
        .collect();
    let mut quantified = vec![false; written.len()];
    let mut out = Vec::with_capacity(parts.len());
    for (i, (rel, vars)) in parts.into_iter().enumerate() {
        let mut post = Vec::new();
        for (k, &v) in written.iter().enumerate() {
            let read_later = supports[i + 1..]
                .iter()
                .any(|s| s.binary_search(&v).is_ok());
            if !quantified[k] && !read_later {
                quantified[k] = true;
                post.push(v);
            }
        }
        post.sort_unstable();
        let mut pre: Vec<u32> = vars.iter().map(|v| v + 1).collect();
        pre.sort_unstable();
        out.push(Cluster {
            rel,
            post_quantify: m.var_set(&post)?,
            pre_quantify: m.var_set(&pre)?,
        });
    }
    Ok(out)
}

/// Every valuation of the selects `(lo, hi)`, in order.
fn valuations(ranges: &[(i64, i64)]) -> Vec<Vec<i64>> {
    let mut out = vec![vec![]];
    for &(lo, hi) in ranges {
        let mut next = Vec::new();
        for v in &out {
            for x in lo..=hi {
                let mut w = v.clone();
                w.push(x);
                next.push(w);
            }
        }
        out = next;
    }
    out
}

/// Builds the partitioned relation, the initial state and the fault set.
pub(crate) fn build_relation(net: &Network, enc: &Encoding) -> Result<Relation, EncodeError> {
    build_clustered(net, enc, CLUSTER_NODES)
}

/// [`build_relation`] with clusters of at most about `cluster_nodes` nodes
/// (0: one cluster per written slot).
pub(super) fn build_clustered(
    net: &Network,
    enc: &Encoding,
    cluster_nodes: usize,
) -> Result<Relation, EncodeError> {
    let m = &enc.manager;
    let ev = Evaluator { net, enc };
    let env0 = Env::default();
    let mut fault = m.ff();

    // Committed and urgent locations.
    let mut committed_p = Vec::new();
    let mut committed_any = m.ff();
    let mut urgent_loc = m.ff();
    for p in net.process_ids() {
        let mut c = m.ff();
        for (l, loc) in net.process(p).locations.iter().enumerate() {
            let at = enc.at(p, LocationId(l as u32))?;
            match loc.kind {
                LocationKind::Committed => c = m.or(&c, &at)?,
                LocationKind::Urgent => urgent_loc = m.or(&urgent_loc, &at)?,
                LocationKind::Normal => {}
            }
        }
        committed_any = m.or(&committed_any, &c)?;
        committed_p.push(c);
    }

    // Edge instances: guards and channel indices in the source state.
    let mut instances: Vec<EdgeInstance> = Vec::new();
    for p in net.process_ids() {
        let proc = net.process(p);
        for (ei, edge) in proc.edges.iter().enumerate() {
            let ranges: Vec<(i64, i64)> = edge.selects.iter().map(|s| (s.lo, s.hi)).collect();
            let count: u128 = ranges
                .iter()
                .map(|&(lo, hi)| (hi as i128 - lo as i128 + 1).max(0) as u128)
                .product();
            if count > MAX_SELECTS {
                return Err(EncodeError::TooManyPartitions {
                    what: format!("the selects of an edge of {}", proc.name),
                    count,
                    limit: MAX_SELECTS,
                });
            }
            let at = enc.at(p, edge.source)?;
            for sel in valuations(&ranges) {
                let mut frame: Frame = vec![None; edge.frame.max(sel.len())];
                for (s, v) in edge.selects.iter().zip(&sel) {
                    if let Some(slot) = frame.get_mut(s.local.index()) {
                        *slot = Some(SymVal::Int(SymInt::constant(m, *v)));
                    }
                }
                let (g, fg) = ev.eval_bool(&edge.guard, &env0, &frame)?;
                fault = m.or(&fault, &m.and(&at, &fg)?)?;
                let ready = m.and(&at, &g)?;
                let sync = match &edge.sync {
                    None => None,
                    Some(s) => {
                        let chans = match &s.channel {
                            ChannelRef::Fixed(c) => vec![(*c, ready.clone())],
                            ChannelRef::Indexed { array, index } => {
                                let (idx, fi) = ev.eval(index, &env0, &frame)?;
                                let idx = idx.to_int(m);
                                fault = m.or(&fault, &m.and(&ready, &fi)?)?;
                                let arr = net.channel_array(*array);
                                let mut any = m.ff();
                                let mut chans = Vec::new();
                                for i in 0..arr.len as i64 {
                                    let c = bits::eq_const(m, &idx, i)?;
                                    if c.is_false() {
                                        continue;
                                    }
                                    any = m.or(&any, &c)?;
                                    let r = m.and(&ready, &c)?;
                                    if !r.is_false() {
                                        chans.push((ChannelId(arr.first.0 + i as u32), r));
                                    }
                                }
                                let oob = m.diff(&ready, &any)?;
                                fault = m.or(&fault, &oob)?;
                                chans
                            }
                        };
                        Some((s.direction, chans))
                    }
                };
                if ready.is_false() {
                    continue;
                }
                instances.push(EdgeInstance {
                    participant: Participant {
                        process: p,
                        edge: crate::model::EdgeId(ei as u32),
                        selects: sel,
                    },
                    ready,
                    sync,
                    frame,
                });
            }
        }
    }

    // One initial state per parameter valuation.
    let mut initial = m.ff();
    for s in Semantics::new(net).initial_states() {
        initial = m.or(&initial, &enc.state_bdd(&s)?)?;
    }
    let mut builder = PartitionBuilder {
        net,
        enc,
        ev: &ev,
        committed_any: &committed_any,
        committed_p: &committed_p,
        fault,
        partitions: Vec::new(),
        priorities: Vec::new(),
        invariants_now: Vec::new(),
        cluster_nodes,
    };
    // Each process's invariant in the current state, kept only when every
    // reachable state satisfies every invariant, that is when the initial
    // state does (every transition checks all invariants afterwards).
    let locs: Vec<NewLocation> = net.process_ids().map(|_| NewLocation::Stays).collect();
    let mut now = Vec::new();
    let mut init_ok = true;
    for p in net.process_ids() {
        let (inv, _) = builder.invariant_of(p, &env0, &locs[p.index()])?;
        init_ok &= m.and(&initial, &inv)? == initial;
        now.push(inv);
    }
    if init_ok {
        builder.invariants_now = now;
    }

    // Internal transitions.
    for inst in instances.iter().filter(|i| i.sync.is_none()) {
        builder.add(None, &[Part::always(inst)], inst.ready.clone())?;
    }
    // Synchronisations, channel by channel.
    for (ci, chan) in net.channels().iter().enumerate() {
        let c = ChannelId(ci as u32);
        let senders: Vec<(&EdgeInstance, &Bdd)> = instances
            .iter()
            .filter_map(|i| i.on(c, Direction::Send).map(|b| (i, b)))
            .collect();
        let receivers: Vec<(&EdgeInstance, &Bdd)> = instances
            .iter()
            .filter_map(|i| i.on(c, Direction::Receive).map(|b| (i, b)))
            .collect();
        if senders.is_empty() {
            continue;
        }
        if !chan.kind.broadcast && !chan.kind.rendezvous {
            for (s, sc) in &senders {
                for (r, rc) in &receivers {
                    if s.participant.process == r.participant.process {
                        continue;
                    }
                    let cond = m.and(sc, rc)?;
                    builder.add(Some(c), &[Part::always(s), Part::always(r)], cond)?;
                }
            }
            continue;
        }
        // A receiver's choice can be left to the state only when no
        // process priority depends on who takes part.
        let by_state = net.processes().iter().all(|p| p.priority == 0);
        for (s, sc) in &senders {
            // Per other process: how it takes part ("none" first, for a
            // broadcast; a rendezvous needs every process that may receive).
            let mut takings: Vec<Taking<'_>> = Vec::new();
            let mut ready = (*sc).clone();
            for q in net.process_ids() {
                if q == s.participant.process {
                    continue;
                }
                if chan.kind.rendezvous && !net.may_receive(q, c) {
                    continue;
                }
                let mine: Vec<(&EdgeInstance, &Bdd)> = receivers
                    .iter()
                    .filter(|(r, _)| r.participant.process == q)
                    .map(|(r, rc)| (*r, *rc))
                    .collect();
                if mine.is_empty() && !chan.kind.rendezvous {
                    continue;
                }
                let conds: Vec<&Bdd> = mine.iter().map(|(_, rc)| *rc).collect();
                if by_state && pairwise_disjoint(m, &conds)? {
                    if chan.kind.rendezvous {
                        let mut any = m.ff();
                        for rc in &conds {
                            any = m.or(&any, rc)?;
                        }
                        ready = m.and(&ready, &any)?;
                    }
                    takings.push(Taking::Ready(
                        mine.iter().map(|(r, rc)| (*r, (*rc).clone())).collect(),
                    ));
                    continue;
                }
                let mut opts = Vec::new();
                if !chan.kind.rendezvous {
                    let mut any = m.ff();
                    for rc in &conds {
                        any = m.or(&any, rc)?;
                    }
                    opts.push((None, m.not(&any)?));
                }
                opts.extend(mine.iter().map(|(r, rc)| (Some(*r), (*rc).clone())));
                takings.push(Taking::OneOf(opts));
            }
            let count: u128 = takings
                .iter()
                .map(|t| match t {
                    Taking::OneOf(o) => o.len() as u128,
                    Taking::Ready(_) => 1,
                })
                .product();
            if count > MAX_COMBINATIONS {
                return Err(EncodeError::TooManyPartitions {
                    what: format!(
                        "broadcast or rendezvous channel {} (receivers with several \
                         edges ready at once)",
                        chan.name
                    ),
                    count,
                    limit: MAX_COMBINATIONS,
                });
            }
            // Enumerate combinations, pruning unsatisfiable prefixes.
            let mut stack: Vec<(usize, Vec<Part<'_>>, Bdd)> =
                vec![(0, vec![Part::always(s)], ready)];
            while let Some((k, parts, cond)) = stack.pop() {
                if cond.is_false() {
                    continue;
                }
                let Some(taking) = takings.get(k) else {
                    builder.add(Some(c), &parts, cond)?;
                    continue;
                };
                match taking {
                    Taking::Ready(edges) => {
                        let mut p2 = parts;
                        p2.extend(edges.iter().map(|(r, rc)| Part {
                            inst: r,
                            when: Some(rc.clone()),
                        }));
                        stack.push((k + 1, p2, cond));
                    }
                    Taking::OneOf(options) => {
                        for (opt, oc) in options.iter().rev() {
                            let c2 = m.and(&cond, oc)?;
                            if c2.is_false() {
                                continue;
                            }
                            let mut p2 = parts.clone();
                            if let Some(r) = opt {
                                p2.push(Part::always(r));
                            }
                            stack.push((k + 1, p2, c2));
                        }
                    }
                }
            }
        }
    }

    if net.has_priorities() {
        super::priority::block_lower(m, &mut builder.partitions, &builder.priorities)?;
    }

    // The tick.
    let mut may_pass = m.not(&m.or(&committed_any, &urgent_loc)?)?;
    let mut action_enabled = m.ff();
    for part in &builder.partitions {
        action_enabled = m.or(&action_enabled, &part.enabled)?;
        if part.urgent {
            may_pass = m.diff(&may_pass, &part.enabled)?;
        }
    }
    let mut ex = Exec::new(m);
    let held = held_where(net, enc)?;
    let stopped = stopped_where(net, enc)?;
    for (ci, _) in net.clocks().iter().enumerate() {
        let slot = enc.layout.clock_slot[ci];
        let x = ev.slot_value(&ex.env, slot)?;
        // A clock is at most its cap, so `x + 1` never overflows.
        let (x1, _) = bits::add(m, &x, &SymInt::constant(m, 1))?;
        let mut capped = bits::min(m, &x1, &SymInt::constant(m, enc.layout.caps[ci]))?;
        if !stopped[ci].is_false() {
            capped = bits::ite(m, &stopped[ci], &x, &capped)?;
        }
        if !held[ci].is_false() {
            capped = bits::ite(m, &held[ci], &SymInt::constant(m, 0), &capped)?;
        }
        ex.env.written.insert(slot, capped);
    }
    let locs: Vec<NewLocation> = net.process_ids().map(|_| NewLocation::Stays).collect();
    let (inv, finv) = builder.invariants(&ex.env, &locs)?;
    builder.fault = m.or(&builder.fault, &m.and(&may_pass, &finv)?)?;
    let enabled = m.and(&may_pass, &inv)?;
    let tick = builder.partition(enabled, &ex.env, &[], false)?;
    builder.partitions.push(tick);

    Ok(Relation {
        partitions: builder.partitions,
        fault: builder.fault,
        initial,
        action_enabled,
    })
}

/// For each clock, where the active-clock reduction holds it at 0: its
/// process is at a location where it is dead (`false` without the reduction).
fn held_where(net: &Network, enc: &Encoding) -> Result<Vec<Bdd>, EncodeError> {
    let m = &enc.manager;
    let mut held = vec![m.ff(); net.clocks().len()];
    for p in net.process_ids() {
        for l in 0..net.process(p).locations.len() {
            let l = LocationId(l as u32);
            for c in net.held_clocks(p, l) {
                held[c.index()] = m.or(&held[c.index()], &enc.at(p, l)?)?;
            }
        }
    }
    Ok(held)
}

/// For each clock, where a stopwatch stops it: some process is at a
/// location stopping it (`false` for a clock no location stops).
fn stopped_where(net: &Network, enc: &Encoding) -> Result<Vec<Bdd>, EncodeError> {
    let m = &enc.manager;
    let mut stopped = vec![m.ff(); net.clocks().len()];
    for p in net.process_ids() {
        for (l, loc) in net.process(p).locations.iter().enumerate() {
            for c in &loc.stopped {
                let at = enc.at(p, LocationId(l as u32))?;
                stopped[c.index()] = m.or(&stopped[c.index()], &at)?;
            }
        }
    }
    Ok(stopped)
}

struct PartitionBuilder<'a> {
    net: &'a Network,
    enc: &'a Encoding,
    ev: &'a Evaluator<'a>,
    committed_any: &'a Bdd,
    committed_p: &'a [Bdd],
    fault: Bdd,
    partitions: Vec<Partition>,
    /// The priority of each action partition (see [`Network::priority`]).
    priorities: Vec<(i32, i32)>,
    /// Each process's invariant over the current state, if every reachable
    /// state satisfies it (empty otherwise).
    invariants_now: Vec<Bdd>,
    /// See [`CLUSTER_NODES`].
    cluster_nodes: usize,
}

impl PartitionBuilder<'_> {
    /// Process `p`'s invariant after an update (see [`Self::invariants`]),
    /// at its new location `to`: its value and where evaluating it faults.
    fn invariant_of(
        &self,
        p: ProcessId,
        env: &Env,
        to: &NewLocation,
    ) -> Result<(Bdd, Bdd), EncodeError> {
        let m = &self.enc.manager;
        let proc = self.net.process(p);
        match to {
            NewLocation::To(l) => match &proc.location(*l).invariant {
                Some(inv) => self.ev.eval_bool(inv, env, &vec![]),
                None => Ok((m.tt(), m.ff())),
            },
            NewLocation::Stays => {
                let mut holds = m.tt();
                let mut fault = m.ff();
                for (li, loc) in proc.locations.iter().enumerate() {
                    let Some(inv) = &loc.invariant else { continue };
                    let at = self.enc.at(p, LocationId(li as u32))?;
                    let (v, f) = self.ev.eval_bool(inv, env, &vec![])?;
                    holds = m.and(&holds, &m.imp(&at, &v)?)?;
                    fault = m.or(&fault, &m.and(&at, &f)?)?;
                }
                Ok((holds, fault))
            }
            NewLocation::Where(moves) => {
                let mut holds = m.tt();
                let mut fault = m.ff();
                let mut stays = m.tt();
                for (when, l) in moves {
                    let (v, f) = self.invariant_of(p, env, &NewLocation::To(*l))?;
                    holds = m.and(&holds, &m.imp(when, &v)?)?;
                    fault = m.or(&fault, &m.and(when, &f)?)?;
                    stays = m.diff(&stays, when)?;
                }
                let (v, f) = self.invariant_of(p, env, &NewLocation::Stays)?;
                holds = m.and(&holds, &m.imp(&stays, &v)?)?;
                fault = m.or(&fault, &m.and(&stays, &f)?)?;
                Ok((holds, fault))
            }
        }
    }

    /// Every process's invariant in the state after an update: `locs[p]` is
    /// where process `p` is after it. Returns the conjunction and where
    /// evaluating faults.
    ///
    /// A non-participant's invariant that the update leaves unchanged is
    /// left out when every reachable state satisfies it anyway: the
    /// relation then differs only outside the reachable states.
    fn invariants(&self, env: &Env, locs: &[NewLocation]) -> Result<(Bdd, Bdd), EncodeError> {
        let m = &self.enc.manager;
        let mut all = m.tt();
        let mut fault = m.ff();
        for p in self.net.process_ids() {
            let (v, f) = self.invariant_of(p, env, &locs[p.index()])?;
            fault = m.or(&fault, &f)?;
            let unchanged = matches!(locs[p.index()], NewLocation::Stays)
                && self
                    .invariants_now
                    .get(p.index())
                    .is_some_and(|now| *now == v);
            if !unchanged {
                all = m.and(&all, &v)?;
            }
        }
        Ok((all, fault))
    }

    /// Adds the action partition of `parts` (sender first, then the
    /// receivers in process order) on `channel`, given the condition that
    /// they are ready together.
    fn add(
        &mut self,
        channel: Option<ChannelId>,
        parts: &[Part<'_>],
        ready: Bdd,
    ) -> Result<(), EncodeError> {
        let m = &self.enc.manager;
        let mut keep = m.not(self.committed_any)?;
        for part in parts {
            let committed = &self.committed_p[part.inst.participant.process.index()];
            let committed = match &part.when {
                None => committed.clone(),
                Some(when) => m.and(committed, when)?,
            };
            keep = m.or(&keep, &committed)?;
        }
        let cond = m.and(&ready, &keep)?;
        if cond.is_false() {
            return Ok(());
        }
        let mut ex = Exec::new(m);
        let mut locs: Vec<NewLocation> =
            self.net.process_ids().map(|_| NewLocation::Stays).collect();
        let mut loc_slots = Vec::new();
        for part in parts {
            let i = part.inst;
            let p = i.participant.process;
            let edge = &self.net.process(p).edges[i.participant.edge.index()];
            let mut frame = i.frame.clone();
            let guard = part.when.clone().unwrap_or_else(|| m.tt());
            ex.run(self.ev, &edge.update, &guard, &mut frame)?;
            match (&part.when, &mut locs[p.index()]) {
                (None, to) => {
                    *to = NewLocation::To(edge.target);
                    loc_slots.push((self.enc.layout.location_slot[p.index()], edge.target));
                }
                (Some(when), NewLocation::Where(moves)) => moves.push((when.clone(), edge.target)),
                (Some(when), to) => *to = NewLocation::Where(vec![(when.clone(), edge.target)]),
            }
        }
        // The active-clock reduction: clocks held at the targets become 0.
        for (p, to) in self.net.process_ids().zip(&locs) {
            let moves = match to {
                NewLocation::Stays => continue,
                NewLocation::To(l) => vec![(m.tt(), *l)],
                NewLocation::Where(moves) => moves.clone(),
            };
            for (when, l) in moves {
                for c in self.net.held_clocks(p, l) {
                    let slot = self.enc.layout.clock_slot[c.index()];
                    let zero = SymInt::constant(m, 0);
                    let held = if when.is_true() {
                        zero
                    } else {
                        bits::ite(m, &when, &zero, &self.ev.slot_value(&ex.env, slot)?)?
                    };
                    ex.env.written.insert(slot, held);
                }
            }
        }
        // A receiver taking part by the state moves by the state.
        for (p, to) in self.net.process_ids().zip(&locs) {
            let NewLocation::Where(moves) = to else {
                continue;
            };
            let slot = self.enc.layout.location_slot[p.index()];
            let mut at = self.ev.slot_value(&ex.env, slot)?;
            for (when, l) in moves {
                at = bits::ite(m, when, &SymInt::constant(m, l.0 as i64), &at)?;
            }
            ex.env.written.insert(slot, at);
        }
        let (inv, finv) = self.invariants(&ex.env, &locs)?;
        let f = m.or(&ex.fault, &finv)?;
        self.fault = m.or(&self.fault, &m.and(&cond, &f)?)?;
        let enabled = m.and(&cond, &inv)?;
        if enabled.is_false() {
            return Ok(());
        }
        let urgent = channel.is_some_and(|c| self.net.channel(c).kind.urgent);
        let part = self.partition(enabled, &ex.env, &loc_slots, urgent)?;
        self.partitions.push(part);
        let processes = parts.iter().map(|p| p.inst.participant.process);
        self.priorities.push(self.net.priority(channel, processes));
        Ok(())
    }

    /// Assembles a partition from its enabling condition, the written values
    /// and the new locations.
    fn partition(
        &self,
        enabled: Bdd,
        env: &Env,
        locations: &[(SlotId, LocationId)],
        urgent: bool,
    ) -> Result<Partition, EncodeError> {
        let m = &self.enc.manager;
        let layout = &self.enc.layout;
        let mut updates: Vec<(SlotId, Vec<Bdd>)> = Vec::new();
        let mut target = m.tt();
        for (slot, l) in locations {
            target = m.and(&target, &self.enc.slot_eq(*slot, l.0 as i64, false)?)?;
            let s = layout.slot(*slot);
            let v = SymInt::constant(m, l.0 as i64);
            updates.push((*slot, v.slot_bits(m, s.lo, s.width)?));
        }
        let written: BTreeSet<SlotId> = env.written.keys().copied().collect();
        for slot in written {
            let s = layout.slot(slot);
            if s.width == 0 || locations.iter().any(|(x, _)| *x == slot) {
                continue;
            }
            let v = &env.written[&slot];
            updates.push((slot, v.slot_bits(m, s.lo, s.width)?));
        }
        updates.sort_by_key(|(s, _)| *s);
        // Clusters of the relation: (conjunct, current copies of its slots).
        let mut clusters: Vec<(Bdd, Vec<u32>)> = Vec::new();
        let mut relation = enabled.clone();
        let mut relation_vars = Vec::new();
        let mut subst_pairs = Vec::new();
        let mut to_cur = Vec::new();
        let mut to_next = Vec::new();
        for (slot, bits) in &updates {
            let s = layout.slot(*slot);
            if s.width == 0 {
                continue;
            }
            if !relation_vars.is_empty() && !relation.has_at_most_nodes(self.cluster_nodes) {
                clusters.push((relation, std::mem::take(&mut relation_vars)));
                relation = m.tt();
            }
            for (j, b) in bits.iter().enumerate() {
                let j = j as u32;
                let nx = m.var(s.next(j))?;
                relation = m.and(&relation, &m.iff(&nx, b)?)?;
                relation_vars.push(s.cur(j));
                subst_pairs.push((s.cur(j), b.clone()));
                to_cur.push((s.next(j), s.cur(j)));
                to_next.push((s.cur(j), s.next(j)));
            }
        }
        clusters.push((relation, relation_vars));
        let constant_update = subst_pairs.iter().all(|(_, b)| b.is_true() || b.is_false());
        let constant_post = if constant_update {
            let lits: Vec<(u32, bool)> =
                subst_pairs.iter().map(|(v, b)| (*v, b.is_true())).collect();
            let vars: Vec<u32> = subst_pairs.iter().map(|(v, _)| *v).collect();
            Some((m.cube(&lits)?, m.var_set(&vars)?))
        } else {
            None
        };
        Ok(Partition {
            enabled,
            clusters: schedule_clusters(m, clusters)?,
            urgent,
            target,
            to_cur,
            to_next,
            subst: m.substitution(&subst_pairs)?,
            constant_update,
            constant_post,
        })
    }
}
