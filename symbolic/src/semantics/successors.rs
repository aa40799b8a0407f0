//! The transition relation of a network, one state at a time: the initial
//! state, the successors of a state, the tick, deadlock. Each function
//! carries the rule it implements; together they are the rules of the
//! [module docs](super), in code.

use super::{
    Evaluator, Fault, FaultKind, FaultSite, InvalidState, Participant, State, StepError, Transition,
};
use crate::model::{
    ChannelId, ChannelRef, Direction, Edge, EdgeId, Expr, LocationId, LocationKind, Network,
    ProcessId,
};

/// The discrete-time semantics of one network with given clock caps.
///
/// A clock's *cap* is the value its reading stops growing at: with the cap
/// at least the largest constant the clock is compared with (in the model
/// and in the queries being checked) plus one, capping is exact for every
/// comparison. [`Semantics::new`] uses the model's own caps
/// ([`Semantics::model_caps`]); a checker raises them for a query's constants
/// with [`Semantics::with_caps`].
///
/// ```
/// use clocksmith_symbolic::model::NetworkBuilder;
/// use clocksmith_symbolic::semantics::{Semantics, Transition};
/// use clocksmith_symbolic::syntax::ast::{BinOp, Expr};
///
/// let mut b = NetworkBuilder::new();
/// let p = b.automaton("P");
/// p.clock("x");
/// let x_le_1 = Expr::name("x").binary(BinOp::Le, Expr::Int(1));
/// p.location("A").initial().invariant(x_le_1);
/// let net = b.build().unwrap();
///
/// let sem = Semantics::new(&net);
/// let s0 = sem.initial();
/// let succ = sem.successors(&s0).unwrap();
/// assert_eq!(succ.len(), 1); // only a tick: x = 1 still satisfies x <= 1
/// assert_eq!(succ[0].0, Transition::Tick);
/// assert!(sem.successors(&succ[0].1).unwrap().is_empty()); // a time-lock
/// ```
#[derive(Clone, Debug)]
pub struct Semantics<'n> {
    net: &'n Network,
    caps: Vec<i64>,
    /// `outgoing[p][l]`: the edges of process `p` leaving its location `l`, in order.
    outgoing: Vec<Vec<Vec<EdgeId>>>,
}

/// An edge whose guard holds in the source state, for one select valuation.
#[derive(Clone, Debug)]
struct Ready {
    participant: Participant,
    /// The channel (index evaluated) and direction, `None` for an internal edge.
    sync: Option<(ChannelId, Direction)>,
}

impl<'n> Semantics<'n> {
    /// The semantics of `net` with its own clock caps.
    pub fn new(net: &'n Network) -> Self {
        Self::with_caps(net, &Self::model_caps(net))
    }

    /// The semantics of `net` with clock caps `caps` (indexed by clock).
    /// Each cap is raised to at least the model's own (`max_constant + 1`,
    /// below which capping would not be exact); a missing entry takes the
    /// model's cap and extra entries are ignored. Clocks joined by copies
    /// then share their largest cap ([`Network::unify_copy_caps`]).
    pub fn with_caps(net: &'n Network, caps: &[i64]) -> Self {
        let caps = Self::model_caps(net)
            .into_iter()
            .enumerate()
            .map(|(i, own)| caps.get(i).map_or(own, |&c| c.max(own)))
            .collect();
        let caps = net.unify_copy_caps(caps);
        let outgoing = net
            .processes()
            .iter()
            .map(|p| {
                let mut out = vec![Vec::new(); p.locations.len()];
                for (i, e) in p.edges.iter().enumerate() {
                    out[e.source.index()].push(EdgeId(i as u32));
                }
                out
            })
            .collect();
        Semantics {
            net,
            caps,
            outgoing,
        }
    }

    /// The model's own clock caps: each clock's largest compared constant + 1.
    pub fn model_caps(net: &Network) -> Vec<i64> {
        net.clocks()
            .iter()
            .map(|c| c.max_constant.saturating_add(1))
            .collect()
    }

    /// The network.
    pub fn network(&self) -> &'n Network {
        self.net
    }

    /// The clock caps in use, indexed by clock.
    pub fn caps(&self) -> &[i64] {
        &self.caps
    }

    pub(crate) fn evaluator(&self) -> Evaluator<'_> {
        Evaluator::new(self.net, &self.caps)
    }

    /// The initial state: every process in its (first) initial location,
    /// every variable at its initial value, every clock at 0. Invariants
    /// are not checked in it. With parameters, this is the initial state of
    /// their least values, and with processes of several initial locations
    /// that of their first ones; see [`Semantics::initial_states`].
    pub fn initial(&self) -> State {
        State {
            locations: self
                .net
                .processes()
                .iter()
                .map(|p| p.first_initial())
                .collect(),
            vars: self.net.vars().iter().map(|v| v.init).collect(),
            clocks: vec![0; self.net.clocks().len()],
        }
    }

    /// The initial state of valuation `v` of the network's parameters: as
    /// [`Semantics::initial`], each parameter at its value in `v` (values
    /// beyond the parameters are ignored, missing ones stay at the least).
    pub fn initial_at(&self, v: &crate::model::Valuation) -> State {
        let mut s = self.initial();
        for (p, &x) in self.net.parameters().iter().zip(&v.0) {
            s.vars[p.var.index()] = x;
        }
        s
    }

    /// The initial states: one per parameter valuation (in the order of
    /// [`Network::valuations`]) and choice of an initial location for each
    /// process (in location order, the last process varying fastest); just
    /// [`Semantics::initial`] without parameters and with one initial
    /// location per process.
    pub fn initial_states(&self) -> Vec<State> {
        self.net
            .valuations()
            .iter()
            .flat_map(|v| self.initial_states_at(v))
            .collect()
    }

    /// The initial states of valuation `v` (as [`Semantics::initial_at`]):
    /// one per choice of an initial location for each process, in the
    /// order of [`Semantics::initial_states`].
    pub fn initial_states_at(&self, v: &crate::model::Valuation) -> Vec<State> {
        let mut choices: Vec<Vec<LocationId>> = vec![Vec::new()];
        for p in self.net.processes() {
            choices = choices
                .into_iter()
                .flat_map(|prefix| {
                    p.initial.iter().map(move |&l| {
                        let mut next = prefix.clone();
                        next.push(l);
                        next
                    })
                })
                .collect();
        }
        let s = self.initial_at(v);
        choices
            .into_iter()
            .map(|locations| State {
                locations,
                ..s.clone()
            })
            .collect()
    }

    /// Whether `s` is an initial state: [`Semantics::initial`] except that
    /// each parameter may have any value of its range and each process be
    /// at any of its initial locations.
    pub fn is_initial(&self, s: &State) -> bool {
        let mut expected = self.initial();
        for p in self.net.parameters() {
            match s.vars.get(p.var.index()) {
                Some(&x) if (p.lo..=p.hi).contains(&x) => expected.vars[p.var.index()] = x,
                _ => return false,
            }
        }
        for (i, p) in self.net.processes().iter().enumerate() {
            match s.locations.get(i) {
                Some(&l) if p.is_initial(l) => expected.locations[i] = l,
                _ => return false,
            }
        }
        *s == expected
    }

    /// Checks that `s` is a state of this network with these caps.
    pub fn validate(&self, s: &State) -> Result<(), InvalidState> {
        let shape = |what, expected: usize, found: usize| {
            if expected == found {
                Ok(())
            } else {
                Err(InvalidState::Shape {
                    what,
                    expected,
                    found,
                })
            }
        };
        shape("locations", self.net.processes().len(), s.locations.len())?;
        shape("variables", self.net.vars().len(), s.vars.len())?;
        shape("clocks", self.net.clocks().len(), s.clocks.len())?;
        for (p, l) in self.net.processes().iter().zip(&s.locations) {
            if l.index() >= p.locations.len() {
                return Err(InvalidState::Location {
                    process: p.name.clone(),
                    location: *l,
                });
            }
        }
        for (v, &value) in self.net.vars().iter().zip(&s.vars) {
            if !(v.lo..=v.hi).contains(&value) {
                return Err(InvalidState::Var {
                    name: v.name.clone(),
                    value,
                    lo: v.lo,
                    hi: v.hi,
                });
            }
        }
        for ((c, &value), &cap) in self.net.clocks().iter().zip(&s.clocks).zip(&self.caps) {
            if !(0..=cap).contains(&value) {
                return Err(InvalidState::Clock {
                    name: c.name.clone(),
                    value,
                    cap,
                });
            }
        }
        Ok(())
    }

    /// Whether every item `e` names (variable, array, table, clock,
    /// process, location, function) exists in this network, so that `e`
    /// can be evaluated on its states.
    pub fn knows(&self, e: &Expr) -> bool {
        let net = self.net;
        let mut ok = true;
        e.visit(&mut |sub| {
            ok &= match sub {
                Expr::Var(v) => v.index() < net.vars().len(),
                Expr::Elem { array, .. } => array.index() < net.arrays().len(),
                Expr::Table { table, .. } => table.index() < net.tables().len(),
                Expr::ClockCmp { clock, .. } => clock.index() < net.clocks().len(),
                Expr::At { process, location } => net
                    .processes()
                    .get(process.index())
                    .is_some_and(|p| location.index() < p.locations.len()),
                Expr::Call { function, .. } => function.index() < net.functions().len(),
                _ => true,
            }
        });
        ok
    }

    /// Evaluates a state expression (a query atom: no frame) in `s`.
    pub fn eval(&self, e: &Expr, s: &State) -> Result<i64, StepError> {
        if !self.knows(e) {
            return Err(StepError::ForeignExpression);
        }
        self.validate(s)?;
        self.evaluator().eval(e, s, &[]).map_err(|kind| {
            StepError::Fault(Fault {
                kind,
                site: FaultSite::Query,
            })
        })
    }

    /// All transitions enabled in `s` with the states they lead to: the
    /// action transitions (in the order of their first participant: process,
    /// edge, select values; then receivers), then the tick if enabled.
    /// Several transitions may lead to the same state.
    ///
    /// An empty result means `s` is a time-lock.
    ///
    /// # Errors
    /// [`StepError::InvalidState`] if `s` is not a state of this network;
    /// [`StepError::Fault`] if the model faults in `s` (see the module docs
    /// for which evaluations count). When several faults exist the one
    /// reported is the first met in this order: guards and channel indices
    /// (by process, edge, select values), then the updates and target
    /// invariants of the kept action transitions (in the order above), then
    /// the invariants after the tick.
    pub fn successors(&self, s: &State) -> Result<Vec<(Transition, State)>, StepError> {
        self.validate(s)?;
        Ok(self.successors_unchecked(s)?)
    }

    /// [`Semantics::successors`] of a state known to be valid.
    pub(crate) fn successors_unchecked(
        &self,
        s: &State,
    ) -> Result<Vec<(Transition, State)>, Fault> {
        let mut out = self.actions(s)?;
        if self.time_may_pass(s, &out) {
            if let Some(t) = self.tick(s)? {
                out.push((Transition::Tick, t));
            }
        }
        Ok(out)
    }

    /// The successor of `s` by `t`, `None` if `t` is not enabled in `s`.
    /// [`Transition::Stutter`] is "enabled" exactly in a time-lock, and leads
    /// back to `s`.
    pub fn step(&self, s: &State, t: &Transition) -> Result<Option<State>, StepError> {
        let succ = self.successors(s)?;
        if *t == Transition::Stutter {
            return Ok(succ.is_empty().then(|| s.clone()));
        }
        Ok(succ.into_iter().find(|(u, _)| u == t).map(|(_, next)| next))
    }

    /// Whether `deadlock` holds in `s`: no action transition is enabled in
    /// `s` or in any state reached from it by ticks alone.
    ///
    /// The tick is deterministic and only raises clocks towards their caps,
    /// so the chain of ticks from `s` ends after at most `max(cap)` steps,
    /// either in a state without tick or in a state whose tick leads to
    /// itself (every clock at its cap); this walks that chain.
    pub fn is_deadlock(&self, s: &State) -> Result<bool, StepError> {
        self.validate(s)?;
        let mut cur = s.clone();
        loop {
            let succ = self.successors_unchecked(&cur)?;
            if succ.iter().any(|(t, _)| *t != Transition::Tick) {
                return Ok(false);
            }
            match succ.into_iter().next() {
                Some((_, next)) if next != cur => cur = next,
                _ => return Ok(true),
            }
        }
    }

    /// Whether some process is in a committed location.
    fn committed(&self, s: &State) -> bool {
        self.kinds(s).any(|k| k == LocationKind::Committed)
    }

    fn kinds<'s>(&'s self, s: &'s State) -> impl Iterator<Item = LocationKind> + 's {
        self.net
            .processes()
            .iter()
            .zip(&s.locations)
            .map(|(p, l)| p.location(*l).kind)
    }

    fn edge(&self, p: ProcessId, e: EdgeId) -> &'n Edge {
        &self.net.process(p).edges[e.index()]
    }

    /// The ready edges of `s`: for each process, each edge leaving its
    /// location and each valuation of the edge's selects (lexicographic),
    /// the guard holds in `s`; a channel array index is then evaluated too.
    /// Faults in guards and indices are reported for every valuation.
    fn ready(&self, s: &State) -> Result<Vec<Ready>, Fault> {
        let ev = self.evaluator();
        let mut out = Vec::new();
        for (pi, l) in s.locations.iter().enumerate() {
            let p = ProcessId(pi as u32);
            for &eid in &self.outgoing[pi][l.index()] {
                let edge = self.edge(p, eid);
                let mut frame = vec![0; edge.frame.max(edge.selects.len())];
                let mut values: Vec<i64> = edge.selects.iter().map(|sel| sel.lo).collect();
                loop {
                    for (sel, v) in edge.selects.iter().zip(&values) {
                        if let Some(slot) = frame.get_mut(sel.local.index()) {
                            *slot = *v;
                        }
                    }
                    let participant = Participant {
                        process: p,
                        edge: eid,
                        selects: values.clone(),
                    };
                    let guard_fault = |kind| Fault {
                        kind,
                        site: FaultSite::Guard(participant.clone()),
                    };
                    // Each value of a select is work: a select over 2^31
                    // values stops with its check.
                    super::eval::within_budget().map_err(guard_fault)?;
                    if ev.holds(&edge.guard, s, &frame).map_err(guard_fault)? {
                        let sync = match &edge.sync {
                            None => None,
                            Some(sync) => {
                                let c = match &sync.channel {
                                    ChannelRef::Fixed(c) => *c,
                                    ChannelRef::Indexed { array, index } => {
                                        let a = self.net.channel_array(*array);
                                        let i = ev.eval(index, s, &frame).map_err(guard_fault)?;
                                        if !(0..a.len as i64).contains(&i) {
                                            return Err(guard_fault(FaultKind::IndexOutOfBounds {
                                                name: a.name.clone(),
                                                index: i,
                                                len: a.len,
                                            }));
                                        }
                                        ChannelId(a.first.0 + i as u32)
                                    }
                                };
                                Some((c, sync.direction))
                            }
                        };
                        out.push(Ready { participant, sync });
                    }
                    if !next_valuation(&mut values, edge) {
                        break;
                    }
                }
            }
        }
        Ok(out)
    }

    /// The enabled action transitions of `s` and their targets.
    ///
    /// From the ready edges: each internal edge alone; each binary `c!` with
    /// each `c?` of another process; each broadcast `c!` with, for every
    /// other process having ready `c?` edges, one of them (all
    /// combinations, receivers in process order); each rendezvous `c!`
    /// with one ready `c?` of every other process that may receive on `c`
    /// (all combinations; none if one of them has no ready `c?`). While a process is
    /// committed only transitions with a committed participant are kept.
    /// A kept transition runs its updates in order (sender first) on a copy
    /// of `s`, moves its participants, and exists only if every invariant
    /// holds in the result. With priorities, only the transitions of the
    /// highest priority among those are enabled.
    fn actions(&self, s: &State) -> Result<Vec<(Transition, State)>, Fault> {
        let ready = self.ready(s)?;
        let committed = self.committed(s);
        let mut out = Vec::new();
        let mut consider =
            |channel: Option<ChannelId>, parts: Vec<Participant>| -> Result<(), Fault> {
                let keep = !committed
                    || parts.iter().any(|part| {
                        let l = s.locations[part.process.index()];
                        self.net.process(part.process).location(l).kind == LocationKind::Committed
                    });
                if !keep {
                    return Ok(());
                }
                let t = Transition::Action {
                    channel,
                    participants: parts,
                };
                // Each combination of a broadcast is work.
                super::eval::within_budget().map_err(|kind| Fault {
                    kind,
                    site: FaultSite::Action(t.clone()),
                })?;
                if let Some(next) = self.fire(s, &t)? {
                    out.push((t, next));
                }
                Ok(())
            };
        for r in &ready {
            match r.sync {
                None => consider(None, vec![r.participant.clone()])?,
                Some((_, Direction::Receive)) => {}
                Some((c, Direction::Send)) => {
                    let sender = r.participant.process;
                    let receivers = |q: ProcessId| {
                        ready.iter().filter(move |o| {
                            o.participant.process == q && o.sync == Some((c, Direction::Receive))
                        })
                    };
                    let others = self.net.process_ids().filter(|&q| q != sender);
                    let kind = self.net.channel(c).kind;
                    if kind.rendezvous || kind.broadcast {
                        // Broadcast: every process with a ready receiving
                        // edge; rendezvous: every process that may receive,
                        // each with a ready receiving edge, or no transition.
                        let groups: Vec<Vec<&Ready>> = others
                            .filter(|&q| !kind.rendezvous || self.net.may_receive(q, c))
                            .map(|q| receivers(q).collect::<Vec<_>>())
                            .filter(|g| kind.rendezvous || !g.is_empty())
                            .collect();
                        if groups.iter().any(|g| g.is_empty()) {
                            continue;
                        }
                        let mut pick = vec![0usize; groups.len()];
                        loop {
                            let mut parts = vec![r.participant.clone()];
                            parts.extend(
                                groups
                                    .iter()
                                    .zip(&pick)
                                    .map(|(g, &k)| g[k].participant.clone()),
                            );
                            consider(Some(c), parts)?;
                            if !next_pick(&mut pick, &groups) {
                                break;
                            }
                        }
                    } else {
                        for q in others {
                            for o in receivers(q) {
                                consider(
                                    Some(c),
                                    vec![r.participant.clone(), o.participant.clone()],
                                )?;
                            }
                        }
                    }
                }
            }
        }
        if self.net.has_priorities() {
            self.keep_highest_priority(&mut out);
        }
        Ok(out)
    }

    /// Priorities: keeps the transitions of the highest priority among
    /// `actions` (all that exist in the state); the others are blocked.
    fn keep_highest_priority(&self, actions: &mut Vec<(Transition, State)>) {
        let priority = |t: &Transition| match t {
            Transition::Action {
                channel,
                participants,
            } => Some(
                self.net
                    .priority(*channel, participants.iter().map(|p| p.process)),
            ),
            _ => None,
        };
        let Some(top) = actions.iter().filter_map(|(t, _)| priority(t)).max() else {
            return;
        };
        actions.retain(|(t, _)| priority(t) == Some(top));
    }

    /// Runs an action transition on `s`: updates in participant order, then
    /// the moves (and, under the active-clock reduction, the clocks held at
    /// the participants' targets set to 0); `None` if an invariant fails
    /// afterwards.
    fn fire(&self, s: &State, t: &Transition) -> Result<Option<State>, Fault> {
        let Transition::Action { participants, .. } = t else {
            return Ok(None);
        };
        let ev = self.evaluator();
        let fault = |kind| Fault {
            kind,
            site: FaultSite::Action(t.clone()),
        };
        let mut next = s.clone();
        for part in participants {
            let edge = self.edge(part.process, part.edge);
            let mut frame = vec![0; edge.frame.max(edge.selects.len())];
            for (sel, v) in edge.selects.iter().zip(&part.selects) {
                if let Some(slot) = frame.get_mut(sel.local.index()) {
                    *slot = *v;
                }
            }
            ev.exec(&edge.update, &mut next, &mut frame)
                .map_err(fault)?;
        }
        for part in participants {
            next.locations[part.process.index()] = self.edge(part.process, part.edge).target;
        }
        if let Some(a) = self.net.reduction() {
            a.normalise(
                &next.locations,
                &mut next.clocks,
                participants.iter().map(|p| p.process),
            );
        }
        Ok(self.invariants_hold(&next).map_err(fault)?.then_some(next))
    }

    /// Whether every process's invariant holds in `s`. All invariants are
    /// evaluated (a fault in any one is a fault even if another is false).
    fn invariants_hold(&self, s: &State) -> Result<bool, FaultKind> {
        let ev = self.evaluator();
        let mut all = true;
        for (p, l) in self.net.processes().iter().zip(&s.locations) {
            if let Some(inv) = &p.location(*l).invariant {
                all &= ev.holds(inv, s, &[])?;
            }
        }
        Ok(all)
    }

    /// Whether time may pass in `s`, given its enabled action transitions:
    /// no process is in a committed or urgent location, and no enabled
    /// action transition synchronises on an urgent channel.
    fn time_may_pass(&self, s: &State, actions: &[(Transition, State)]) -> bool {
        let blocked_by_location = self
            .kinds(s)
            .any(|k| matches!(k, LocationKind::Committed | LocationKind::Urgent));
        let blocked_by_channel = actions.iter().any(|(t, _)| match t {
            Transition::Action {
                channel: Some(c), ..
            } => self.net.channel(*c).kind.urgent,
            _ => false,
        });
        !blocked_by_location && !blocked_by_channel
    }

    /// The tick from `s` (assuming time may pass): every clock advances by
    /// one, capped at its cap, except the clocks stopped at the current
    /// locations, which keep their values (a clock held at its process's location, see
    /// [`Network::reduce_clocks`], stays at 0); `None` if an invariant fails
    /// afterwards.
    fn tick(&self, s: &State) -> Result<Option<State>, Fault> {
        let mut next = s.clone();
        for (c, cap) in next.clocks.iter_mut().zip(&self.caps) {
            *c = c.saturating_add(1).min(*cap);
        }
        // Stopwatches: a clock stopped where some process is keeps its value.
        for (p, l) in self.net.processes().iter().zip(&s.locations) {
            for c in &p.location(*l).stopped {
                next.clocks[c.index()] = s.clocks[c.index()];
            }
        }
        if let Some(a) = self.net.reduction() {
            a.normalise(&next.locations, &mut next.clocks, self.net.process_ids());
        }
        let hold = self.invariants_hold(&next).map_err(|kind| Fault {
            kind,
            site: FaultSite::Tick,
        })?;
        Ok(hold.then_some(next))
    }

    /// The location of process `p` in `s`, by name.
    pub fn location_name(&self, s: &State, p: ProcessId) -> Option<&'n str> {
        let proc = self.net.processes().get(p.index())?;
        let l: &LocationId = s.locations.get(p.index())?;
        proc.locations.get(l.index()).map(|l| l.name.as_str())
    }
}

/// Advances `values` to the next select valuation of `edge` (odometer, last
/// select fastest); `false` after the last one.
fn next_valuation(values: &mut [i64], edge: &Edge) -> bool {
    for (v, sel) in values.iter_mut().zip(&edge.selects).rev() {
        if *v < sel.hi {
            *v += 1;
            return true;
        }
        *v = sel.lo;
    }
    false
}

/// Advances a choice of one element per group (odometer, last group
/// fastest); `false` after the last combination.
fn next_pick<T>(pick: &mut [usize], groups: &[Vec<T>]) -> bool {
    for (k, g) in pick.iter_mut().zip(groups).rev() {
        if *k + 1 < g.len() {
            *k += 1;
            return true;
        }
        *k = 0;
    }
    false
}
