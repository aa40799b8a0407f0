//! The symbolic encoding of a network's states: which BDD variables hold
//! which part of a state, and how expressions and updates become BDDs.
//!
//! # Layout
//!
//! A state is a tuple of *slots*: the location of each process, the value
//! of each variable and the value of each clock. A slot with the inclusive
//! range `lo..=hi` is a block of `⌈log₂(hi − lo + 1)⌉` bits holding the
//! unsigned number `value − lo`, most significant bit first (topmost in the
//! diagram). Locations range over `0..n` (their [`LocationId`]s), clocks over
//! `0..=cap`. A slot with a single value has no bits at all; so is a
//! variable that no statement may assign (not a parameter), which keeps its
//! initial value (the elements of a large array that are only read).
//!
//! Every bit has a *current* and a *next* copy, interleaved: the bit at
//! position `k` of the order is BDD variable `2k` (current) and `2k + 1`
//! (next), so that a relation's `x' ↔ f(x)` stays small.
//!
//! # Order
//!
//! The slots are ordered by [`order::slot_order`]: slots named in the user's
//! [`OrderHint`] first, in the hint's order; then the *control* slots —
//! process by process in system order, the not-yet-placed control globals
//! and clocks the process reads or writes (so that a process sits next to
//! the globals it touches), followed by the process's location, its control
//! locals and its local clocks; then any remaining control global; last the
//! *data* variables, those some assignment computes from the state
//! ([`order::data_inputs`]: the line tracer's positions, heading and
//! sensor readings), in the same order except that each goes below the
//! narrower data variables it is computed from. Control variables are the
//! ones only ever assigned constants (Fischer's `id`). Bits of a slot stay
//! together, most significant first.
//!
//! # Expressions
//!
//! [`expr`] turns expressions into two's-complement vectors of BDDs
//! ([`bits::SymInt`]) and statements into symbolic updates; see there for
//! the rules and for how faults are computed.

pub(crate) mod bits;
pub(crate) mod expr;
pub(crate) mod order;
#[cfg(test)]
mod order_tests;

use crate::bdd::{Bdd, BddError, Manager, VarSet};
use crate::model::{ClockId, Expr, LValue, LocationId, Network, ProcessId, Stmt, VarId};
use crate::semantics::State;

/// Why a network could not be encoded.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[non_exhaustive]
pub(crate) enum EncodeError {
    /// A BDD operation failed (most often: the node budget is exhausted).
    #[error(transparent)]
    Bdd(#[from] BddError),
    /// An expression or a chain of calls nests deeper than the encoder's
    /// stack guard (200 levels).
    #[error("an expression or chain of calls nests too deeply to encode")]
    TooDeep,
    /// Enumerating the combinations of a synchronisation, or the values of
    /// the `select`s of an edge, would make too many transition partitions.
    #[error("{what} needs {count} transition partitions, more than the limit of {limit}")]
    TooManyPartitions {
        /// The edge or channel, by name.
        what: String,
        /// How many partitions it would need.
        count: u128,
        /// The limit.
        limit: u128,
    },
}

/// A network the encoder cannot take is beyond one of its capacities: a
/// limit naming the construct, not a bug.
impl From<EncodeError> for crate::check::CheckError {
    fn from(e: EncodeError) -> Self {
        match e {
            EncodeError::Bdd(crate::bdd::BddError::OutOfNodes { limit }) => {
                crate::check::CheckError::Limit {
                    limit: crate::check::Limit::Nodes(limit),
                    progress: "(encoding the transition relation)".into(),
                }
            }
            EncodeError::Bdd(e) => {
                crate::check::CheckError::Internal(format!("BDD operation failed: {e}"))
            }
            e => crate::check::CheckError::Limit {
                limit: crate::check::Limit::Capacity,
                progress: format!("(cannot encode the network: {e})"),
            },
        }
    }
}

/// What a slot of the layout holds.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub(crate) enum SlotKind {
    /// The location of a process.
    Location(ProcessId),
    /// The value of a variable.
    Var(VarId),
    /// The value of a clock.
    Clock(ClockId),
}

/// An index into [`Layout::slots`], relative to one layout.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub(crate) struct SlotId(pub u32);

impl SlotId {
    /// The id as an index.
    pub(crate) fn index(self) -> usize {
        self.0 as usize
    }
}

/// One block of bits of the layout.
#[derive(Clone, Debug, PartialEq, Eq)]
pub(crate) struct Slot {
    /// What it holds.
    pub kind: SlotKind,
    /// A readable name (`P(1).x`, `P(1)@location`).
    pub name: String,
    /// Smallest value.
    pub lo: i64,
    /// Largest value.
    pub hi: i64,
    /// Position of its most significant bit in the order.
    pub first: u32,
    /// Number of bits.
    pub width: u32,
}

impl Slot {
    /// The current-copy BDD variable of bit `j` (0 = most significant).
    pub(crate) fn cur(&self, j: u32) -> u32 {
        2 * (self.first + j)
    }
    /// The next-copy BDD variable of bit `j` (0 = most significant).
    pub(crate) fn next(&self, j: u32) -> u32 {
        2 * (self.first + j) + 1
    }
}

/// A user's wish about the variable order: names of slots to place first,
/// in this order. A name is a variable or clock name as in the network
/// (`id`, `P(1).x`) or a process name (`P(1)`) for its location. Unknown
/// names are ignored; the rest of the order follows the heuristic.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct OrderHint {
    /// Slot names, first placed first.
    pub first: Vec<String>,
}

/// Where each part of a state lives among the BDD variables.
#[derive(Clone, Debug)]
pub(crate) struct Layout {
    /// The slots, in order.
    pub slots: Vec<Slot>,
    /// The slot of each process's location, by [`ProcessId`].
    pub location_slot: Vec<SlotId>,
    /// The slot of each variable, by [`VarId`].
    pub var_slot: Vec<SlotId>,
    /// The slot of each clock, by [`ClockId`].
    pub clock_slot: Vec<SlotId>,
    /// The cap of each clock (largest value), by [`ClockId`].
    pub caps: Vec<i64>,
    /// Total number of state bits (the manager has twice as many variables).
    pub bits: u32,
}

impl Layout {
    /// The layout of `net` with the given clock caps (one per clock) and
    /// order hint.
    pub(crate) fn new(net: &Network, caps: &[i64], hint: &OrderHint) -> Layout {
        // As the explicit semantics does: clocks joined by copies share a cap.
        let caps = &net.unify_copy_caps(caps.to_vec())[..];
        let order = order::slot_order(net, hint);
        debug_assert_eq!(
            order
                .iter()
                .collect::<std::collections::BTreeSet<_>>()
                .len(),
            net.processes().len() + net.vars().len() + net.clocks().len(),
            "the order places every slot exactly once"
        );
        debug_assert_eq!(
            order.len(),
            net.processes().len() + net.vars().len() + net.clocks().len()
        );
        let written = written_vars(net);
        let mut slots = Vec::with_capacity(order.len());
        let mut location_slot = vec![SlotId(0); net.processes().len()];
        let mut var_slot = vec![SlotId(0); net.vars().len()];
        let mut clock_slot = vec![SlotId(0); net.clocks().len()];
        let mut first = 0u32;
        for kind in order {
            let (name, lo, hi) = match kind {
                SlotKind::Location(p) => {
                    let proc = net.process(p);
                    (
                        format!("{}@location", proc.name),
                        0,
                        proc.locations.len() as i64 - 1,
                    )
                }
                // A variable no update writes keeps its initial value: a
                // constant, with no bits (a large array mostly read).
                SlotKind::Var(v) if !written[v.index()] && !net.is_parameter(v) => {
                    let var = net.var(v);
                    (var.name.clone(), var.init, var.init)
                }
                SlotKind::Var(v) => {
                    let var = net.var(v);
                    (var.name.clone(), var.lo, var.hi)
                }
                SlotKind::Clock(c) => (net.clock(c).name.clone(), 0, caps[c.index()]),
            };
            let width = bits_for(span(lo, hi));
            let id = SlotId(slots.len() as u32);
            match kind {
                SlotKind::Location(p) => location_slot[p.index()] = id,
                SlotKind::Var(v) => var_slot[v.index()] = id,
                SlotKind::Clock(c) => clock_slot[c.index()] = id,
            }
            slots.push(Slot {
                kind,
                name,
                lo,
                hi,
                first,
                width,
            });
            first += width;
        }
        Layout {
            slots,
            location_slot,
            var_slot,
            clock_slot,
            caps: caps.to_vec(),
            bits: first,
        }
    }

    /// The slot `id`.
    pub(crate) fn slot(&self, id: SlotId) -> &Slot {
        &self.slots[id.index()]
    }

    /// All current-copy BDD variables.
    pub(crate) fn current_vars(&self) -> Vec<u32> {
        (0..self.bits).map(|k| 2 * k).collect()
    }

    #[cfg(test)]
    /// The current-copy variables of some slots.
    pub(crate) fn current_vars_of(&self, slots: &[SlotId]) -> Vec<u32> {
        let mut v: Vec<u32> = slots
            .iter()
            .flat_map(|s| {
                let s = self.slot(*s);
                (0..s.width).map(|j| s.cur(j))
            })
            .collect();
        v.sort_unstable();
        v
    }

    /// The value each slot has in `state`.
    pub(crate) fn slot_values(&self, state: &State) -> Vec<i64> {
        self.slots
            .iter()
            .map(|s| match s.kind {
                SlotKind::Location(p) => state.locations[p.index()].0 as i64,
                SlotKind::Var(v) => state.vars[v.index()],
                SlotKind::Clock(c) => state.clocks[c.index()],
            })
            .collect()
    }

    /// The assignment of current-copy variables encoding `state`.
    pub(crate) fn assignment(&self, state: &State) -> Vec<(u32, bool)> {
        let values = self.slot_values(state);
        let mut out = Vec::with_capacity(self.bits as usize);
        for (s, v) in self.slots.iter().zip(values) {
            let u = offset(s.lo, v);
            for j in 0..s.width {
                out.push((s.cur(j), (u >> (s.width - 1 - j)) & 1 == 1));
            }
        }
        out
    }

    /// Decodes a (total) assignment of the current-copy variables.
    pub(crate) fn decode(&self, net: &Network, value: impl Fn(u32) -> bool) -> State {
        let mut state = State {
            locations: vec![LocationId(0); net.processes().len()],
            vars: vec![0; net.vars().len()],
            clocks: vec![0; net.clocks().len()],
        };
        for s in &self.slots {
            let mut u = 0u64;
            for j in 0..s.width {
                u = (u << 1) | value(s.cur(j)) as u64;
            }
            // `lo + u` is in the slot's range, so the wrapping sum is exact.
            let v = s.lo.wrapping_add(u as i64);
            match s.kind {
                SlotKind::Location(p) => state.locations[p.index()] = LocationId(v as u32),
                SlotKind::Var(x) => state.vars[x.index()] = v,
                SlotKind::Clock(c) => state.clocks[c.index()] = v,
            }
        }
        state
    }
}

/// For each variable, whether some statement (of an edge or a function)
/// may assign it: an element of an array assigned at a computed index
/// counts where the index's interval reaches it.
fn written_vars(net: &Network) -> Vec<bool> {
    fn walk(net: &Network, body: &[Stmt], out: &mut [bool]) {
        for s in body {
            match s {
                Stmt::Assign { target, .. } => match target {
                    LValue::Var(v) => out[v.index()] = true,
                    LValue::Elem { array, index } => {
                        let a = net.array(*array);
                        // The interval analysis guesses the ranges of
                        // locals: an index reading one may be anything.
                        let mut guessed = false;
                        index.visit(&mut |e| {
                            guessed |= matches!(e, Expr::Local(_) | Expr::Call { .. })
                        });
                        let iv = if guessed {
                            crate::model::Interval::new(0, a.len as i64 - 1)
                        } else {
                            net.interval(index, &[])
                        };
                        let lo = iv.lo.max(0);
                        let hi = iv.hi.min(a.len as i64 - 1);
                        for i in lo..=hi {
                            if let Some(v) = a.element(i) {
                                out[v.index()] = true;
                            }
                        }
                    }
                    LValue::Local(_) => {}
                },
                Stmt::If {
                    then, otherwise, ..
                } => {
                    walk(net, then, out);
                    walk(net, otherwise, out);
                }
                Stmt::For { body, .. } | Stmt::While { body, .. } => walk(net, body, out),
                Stmt::Reset { .. }
                | Stmt::CopyClock { .. }
                | Stmt::Call { .. }
                | Stmt::Return(_) => {}
            }
        }
    }
    let mut out = vec![false; net.vars().len()];
    for f in net.functions() {
        walk(net, &f.body, &mut out);
    }
    for p in net.processes() {
        for e in &p.edges {
            walk(net, &e.update, &mut out);
        }
    }
    out
}

/// `hi − lo` for `lo <= hi`, which may exceed `i64::MAX` (a variable
/// ranging over all of `i64` spans `2^64 − 1`).
pub(crate) fn span(lo: i64, hi: i64) -> u64 {
    if hi <= lo {
        0
    } else {
        hi.wrapping_sub(lo) as u64
    }
}

/// `v − lo` for `lo <= v`, unsigned: the number a slot holds for `v`.
fn offset(lo: i64, v: i64) -> u64 {
    v.wrapping_sub(lo) as u64
}

/// Bits needed to hold `0..=span` unsigned.
pub(crate) fn bits_for(span: u64) -> u32 {
    64 - span.leading_zeros()
}

/// A manager together with the layout whose variables it owns and the
/// variable sets every image computation needs.
pub(crate) struct Encoding {
    /// The BDD manager (`2 * layout.bits` variables).
    pub manager: Manager,
    /// The layout.
    pub layout: Layout,
    /// All current-copy variables.
    pub current: VarSet,
}

impl Encoding {
    /// Makes the variable set of `layout`'s current copies in `manager`.
    pub(crate) fn new(manager: Manager, layout: Layout) -> Result<Encoding, BddError> {
        let current = manager.var_set(&layout.current_vars())?;
        Ok(Encoding {
            manager,
            layout,
            current,
        })
    }

    /// The set holding exactly `state` (over current copies).
    pub(crate) fn state_bdd(&self, state: &State) -> Result<Bdd, BddError> {
        self.manager.cube(&self.layout.assignment(state))
    }

    /// `slot == value` over current (or next) copies; ⊥ outside the range.
    pub(crate) fn slot_eq(&self, slot: SlotId, value: i64, next: bool) -> Result<Bdd, BddError> {
        let s = self.layout.slot(slot);
        if value < s.lo || value > s.hi {
            return Ok(self.manager.ff());
        }
        let u = offset(s.lo, value);
        let lits: Vec<(u32, bool)> = (0..s.width)
            .map(|j| {
                let var = if next { s.next(j) } else { s.cur(j) };
                (var, (u >> (s.width - 1 - j)) & 1 == 1)
            })
            .collect();
        self.manager.cube(&lits)
    }

    /// Process `p` is at location `l` (current copies).
    pub(crate) fn at(&self, p: ProcessId, l: LocationId) -> Result<Bdd, BddError> {
        self.slot_eq(self.layout.location_slot[p.index()], l.0 as i64, false)
    }

    /// Decodes one state of a non-empty set over current copies (the least
    /// one in the backend-independent order of [`Manager::pick_one`]).
    pub(crate) fn pick_state(&self, net: &Network, set: &Bdd) -> Result<Option<State>, BddError> {
        let Some(assign) = self.manager.pick_one(set, &self.current)? else {
            return Ok(None);
        };
        let map: std::collections::HashMap<u32, bool> = assign.into_iter().collect();
        Ok(Some(
            self.layout
                .decode(net, |v| map.get(&v).copied().unwrap_or(false)),
        ))
    }
}
