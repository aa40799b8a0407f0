//! The partitioned transition relation, the tick, and sets of states.
//!
//! # Partitions
//!
//! The transition relation `→` is the union of *partitions*, each one
//! concrete way for the network to move — the [`Transition`]s of the
//! semantics, with their participants, edges and `select` values fixed, but
//! for the receivers the state decides (see below):
//!
//! - one per edge without sync and valuation of its `select`s (internal);
//! - one per binary channel, sending edge instance and receiving edge
//!   instance of another process (binary synchronisation);
//! - one per broadcast channel, sending edge instance, and choice, for every
//!   other process, of one of its receiving edge instances *or none*; the
//!   choice "none" is guarded by "no receiving edge of that process is ready",
//!   which is the rule that a process that can receive must;
//! - one per rendezvous channel, sending edge instance, and choice, for
//!   every other process that may receive on the channel, of one of its
//!   receiving edge instances (no "none": all take part);
//! - except that a receiver whose receiving edge instances are never ready
//!   together (one edge, or edges from different locations) has no choice
//!   to make: the state decides which one it takes, or none, so it is not
//!   enumerated but takes part inside the sender's partition, its update
//!   run under "its edge is ready" and its location set likewise (when no
//!   process priority depends on who takes part). A broadcast to 17 such
//!   receivers is one partition, not one per subset of them;
//! - one for the tick.
//!
//! Edge instances on channel arrays are split by the channel element their
//! index evaluates to. `select`s are enumerated (each value is its own
//! partition), never encoded as extra BDD variables.
//!
//! Because every partition fixes the edges and select values (or leaves a
//! receiver's edge to the state), it is a *deterministic* update: it is
//! given by an enabling condition `en(x)` over the current copies and a
//! function `f_w(x)` for each slot `w` it writes.
//! Its relation is `R(x, x'_W) = en(x) ∧ ⋀_{w ∈ W} x'_w ↔ f_w(x)`, over the
//! current copies and the next copies *of the written slots only*; every other
//! slot keeps its value implicitly.
//!
//! `R` is kept as a conjunction of *clusters*: the bit equations are
//! conjoined slot by slot, and a new cluster is started before a slot when
//! the current one has grown past [`CLUSTER_NODES`](build::CLUSTER_NODES) nodes. Two slots whose
//! updates read variables placed below both of them (the line tracer's `x`
//! and `y`, both functions of `θ`) make a conjunction far larger than its
//! parts (25,000 nodes against 3,300 and 1,700) and costly to build; kept
//! apart, the images quantify each cluster's variables as soon as no
//! later cluster reads them (early quantification). Small partitions stay
//! one cluster, the whole relation. `en` includes the guards, the committed
//! rule, and the invariants of every process after the update (see
//! [`crate::semantics`]); for the tick it includes "time may pass" (no
//! committed or urgent location, no enabled transition on an urgent channel)
//! and the invariants after all clocks advance (but those a stopwatch stops).
//! With priorities, an action partition's `en` also says that no partition
//! of higher priority is enabled (its `en` before this restriction).
//!
//! # Images
//!
//! For a set `S` over current copies, with `W` the written slots of a partition:
//!
//! - `post(S) = (∃ x_W. S(x) ∧ R(x, x'_W))[x'_W ↦ x_W]`, or, where every
//!   written bit gets a constant `c`, `(∃ x_W. S(x) ∧ en(x)) ∧ x_W = c`
//!   without next copies
//! - `pre(S) = ∃ x'_W. R(x, x'_W) ∧ S[x_W ↦ x'_W]` (relational product), or
//!   equivalently `pre(S) = en(x) ∧ S[x_w ↦ f_w(x)]` (substitution); which
//!   one is used is [`PreImage`].
//!
//! Time passing alone, any number of ticks, takes one image per power of
//! two of the tick ([`TickPowers`]).
//!
//! A partition with a constant update that overwrites bits `B` it never
//! reads (Fischer's `id = pid`) has the same image from `S` as from `∃B. S`.
//! Breadth-first searches carry, beside each large frontier `F`, a
//! *projection* `P_B` with `∃B. F ⊆ P_B ⊆ ∃B. reached`, made from the
//! previous layer's images rather than by quantifying `F` (which unites
//! `F`'s cofactors by `B`, the bulk of such an image), and take those
//! partitions' images from it. The layers are exactly those found without
//! (see `symbolic::Tuning::blind_frontier_nodes`).

mod blind;
mod build;
mod delay;
mod image;
mod priority;

pub(crate) use blind::BLIND_FRONTIER_NODES;
pub(crate) use blind::{BlindWrites, Projections};
pub(crate) use build::build_relation;
pub(crate) use delay::TickPowers;
pub use image::PreImage;
pub(crate) use image::{RANGE_REACH_NODES, SMALL_SET_NODES};

use crate::bdd::{Bdd, BddError, Manager, Substitution, VarSet};

/// A set of states, over the current copies of an encoding's variables.
///
/// Sets are values; the operations needing the BDD manager are methods of
/// [`StateSet`] taking it. There is no complement: subtract from an explicit
/// universe instead ([`StateSet::minus`]).
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub(crate) struct StateSet(pub(crate) Bdd);

impl StateSet {
    /// The set with the given characteristic function.
    pub(crate) fn from_bdd(b: Bdd) -> StateSet {
        StateSet(b)
    }
    /// The characteristic function.
    pub(crate) fn bdd(&self) -> &Bdd {
        &self.0
    }
    /// Whether the set is empty.
    pub(crate) fn is_empty(&self) -> bool {
        self.0.is_false()
    }
    /// `A ∪ B`.
    pub(crate) fn union(&self, m: &Manager, other: &StateSet) -> Result<StateSet, BddError> {
        Ok(StateSet(m.or(&self.0, &other.0)?))
    }
    /// `A ∩ B`.
    pub(crate) fn intersect(&self, m: &Manager, other: &StateSet) -> Result<StateSet, BddError> {
        Ok(StateSet(m.and(&self.0, &other.0)?))
    }
    /// `A ∖ B`.
    pub(crate) fn minus(&self, m: &Manager, other: &StateSet) -> Result<StateSet, BddError> {
        Ok(StateSet(m.diff(&self.0, &other.0)?))
    }
    /// `A ⊆ B`.
    pub(crate) fn is_subset(&self, m: &Manager, other: &StateSet) -> Result<bool, BddError> {
        Ok(m.diff(&self.0, &other.0)?.is_false())
    }
}

/// One deterministic way for the network to move (see the module docs).
pub(crate) struct Partition {
    /// `en(x)`: where the transition exists.
    pub enabled: Bdd,
    /// `R(x, x'_W)` as a conjunction of clusters (see the module docs).
    pub(crate) clusters: Vec<Cluster>,
    /// Whether it synchronises on an urgent channel.
    pub urgent: bool,
    /// The participants' target locations (⊤ for the tick): every state
    /// the partition leads to satisfies it.
    pub(crate) target: Bdd,
    /// `x'_W ↦ x_W`.
    pub(crate) to_cur: Vec<(u32, u32)>,
    /// `x_W ↦ x'_W`.
    pub(crate) to_next: Vec<(u32, u32)>,
    /// `x_w ↦ f_w(x)`, bit by bit.
    pub(crate) subst: Substitution,
    /// Whether every `f_w` bit is a constant (see [`PreImage::Auto`]).
    pub(crate) constant_update: bool,
    /// With a constant update (`constant_update`): the written bits'
    /// values as a cube over the current copies, and those copies.
    pub(crate) constant_post: Option<(Bdd, VarSet)>,
}

/// One conjunct of a partition's relation.
pub(crate) struct Cluster {
    /// The conjunct: `en` (in the first cluster only) and the bit equations
    /// of some of the written slots.
    pub rel: Bdd,
    /// The current copies of `W` a forward image quantifies right after
    /// this cluster: those no later cluster reads.
    pub post_quantify: VarSet,
    /// The next copies of this cluster's slots, quantified by a backward
    /// image right after it (no other cluster holds them).
    pub pre_quantify: VarSet,
}

impl Partition {
    #[cfg(test)]
    /// `R(x, x'_W)` as one diagram: the conjunction of its clusters. The
    /// images never build it (see the module docs); it can be far larger
    /// than the clusters.
    pub(crate) fn relation(&self, m: &Manager) -> Result<Bdd, BddError> {
        let mut r = m.tt();
        for c in &self.clusters {
            r = m.and(&r, &c.rel)?;
        }
        Ok(r)
    }
}

/// The partitioned transition relation of a network in an encoding.
pub(crate) struct Relation {
    /// The partitions; the tick is the last one.
    pub partitions: Vec<Partition>,
    /// The states in which some evaluation faults (see
    /// [`crate::semantics`]: guards and channel indices of edges leaving a
    /// current location, updates and invariants of kept transitions,
    /// invariants after a tick when time may pass).
    pub fault: Bdd,
    /// The initial states (one per parameter valuation).
    pub initial: Bdd,
    /// States where some action transition exists: `⋁ en` over the action partitions.
    pub action_enabled: Bdd,
}

impl Relation {
    /// The tick partition.
    pub(crate) fn tick(&self) -> &Partition {
        // `build_relation` always pushes the tick last.
        &self.partitions[self.partitions.len() - 1]
    }
    /// The action partitions (every partition but the tick).
    pub(crate) fn actions(&self) -> &[Partition] {
        &self.partitions[..self.partitions.len() - 1]
    }
}
