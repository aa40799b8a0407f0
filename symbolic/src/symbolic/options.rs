//! The symbolic engine's options, and how those left unset are chosen
//! from the model and the machine. None of them changes a verdict or a
//! count: they choose how the answers are computed.

use super::goal::GoalSearch;
use crate::bdd::Backend;
use crate::encode::OrderHint;
use crate::model::Network;
use crate::relation::{PreImage, BLIND_FRONTIER_NODES};

/// Options of the symbolic engine: the BDD library, the variable order, and
/// the [`Tuning`] of its algorithms. Whatever they are set to, every
/// verdict and count is the same, and every trace is a run of the
/// semantics, replayed before it is shown; where several runs would do,
/// which one is shown can depend on the variable order. What the question
/// is, and the limits on the work, are [`Options`](crate::check::Options).
#[derive(Clone, Debug, Default, PartialEq, Eq)]
#[non_exhaustive]
#[must_use]
pub struct SymbolicOptions {
    /// The BDD library.
    pub backend: Backend,
    /// Slots to place first in the variable order; the rest follows the
    /// heuristic (processes next to the globals they touch).
    pub order: OrderHint,
    /// How the algorithms run.
    pub tuning: Tuning,
}

/// How the symbolic algorithms run: the reachability strategy, the
/// pre-image method, the apply cache, the worker threads and the
/// projection threshold. Each setting affects time and memory only: the
/// verdicts, counts and traces are the same.
///
/// The strategy, the cache and the threads are `None` by default: chosen
/// from the model and the machine when the checker needs them (see each
/// field); setting one forces it.
#[derive(Clone, Debug, PartialEq, Eq)]
#[non_exhaustive]
#[must_use]
pub struct Tuning {
    /// How the reachable set is computed. By default chosen for each state
    /// space: [`Reachability::DelayClosed`] where clocks run long between
    /// actions, [`Reachability::Bfs`] elsewhere (see
    /// [`Reachability::chosen_for`]).
    pub reachability: Option<Reachability>,
    /// How pre-images are computed.
    pub pre_image: PreImage,
    /// Entries of the BDD apply cache (OxiDD's; biodivine sizes its own).
    /// At most 2³⁰; a larger value is an error when the checker is made.
    /// By default from the size of the encoding
    /// ([`Tuning::chosen_cache_capacity`]).
    pub cache_capacity: Option<usize>,
    /// BDD worker threads (OxiDD's), from 1 to 64; more is an error when
    /// the checker is made. By default from the cores
    /// ([`Tuning::chosen_threads`]). Where the system will not start that
    /// many threads, one is used.
    pub threads: Option<u32>,
    /// Breadth-first frontiers (of [`Reachability::Bfs`] and
    /// [`Reachability::DelayClosed`]) of more than this many BDD nodes give
    /// the transitions that overwrite bits they never read (Fischer's `id`
    /// writes) their images from projections of the frontier without those
    /// bits: the same layers, computed from smaller sets. 0 uses the
    /// projections always, `usize::MAX` never.
    pub blind_frontier_nodes: usize,
    /// How `E<> p` and `A[] p` at the top of a query are searched when
    /// goal-directed checks are allowed and the reachable set is not known.
    pub goal: GoalSearch,
    /// How [`Checker::synthesize`](crate::check::Checker::synthesize) splits
    /// the parameter space. By default chosen for each network by
    /// measuring (see [`SynthesisSplit`]).
    pub synthesis: Option<SynthesisSplit>,
}

impl Default for Tuning {
    fn default() -> Self {
        Tuning {
            reachability: None,
            pre_image: PreImage::default(),
            cache_capacity: None,
            threads: None,
            blind_frontier_nodes: BLIND_FRONTIER_NODES,
            goal: GoalSearch::default(),
            synthesis: None,
        }
    }
}

/// How the reachable set is computed; all give the same set and the same
/// counts.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum Reachability {
    /// Breadth-first, one image of the whole frontier per layer. The layers
    /// are exact distances, kept for the witnesses of later queries, and
    /// the first layer holding a model error gives the error closest to the
    /// initial state directly.
    #[default]
    Bfs,
    /// Chaining: within an iteration the transitions are applied one after
    /// the other, each to the states found so far in the iteration: fewer,
    /// cheaper iterations where transitions enable each other in sequence.
    /// Where the set holds a model error, the breadth-first search is run
    /// to find the closest one.
    Chaining,
    /// Breadth-first over action steps, each layer closed under time
    /// passing by the tick's powers of two: one layer per action on the
    /// longest shortest path instead of one per tick. At the first layer
    /// holding a model error the breadth-first search is run instead; a
    /// witness is found by a breadth-first search of its own.
    DelayClosed,
}

impl Reachability {
    /// The strategy for a space of `net` with the clock caps `caps` (the
    /// largest value each clock takes): [`Reachability::DelayClosed`] where
    /// some clock runs to 8 or more, so that a
    /// breadth-first search would spend most of its layers on ticks
    /// between actions; [`Reachability::Bfs`] elsewhere, whose layers also
    /// give the witnesses of later queries directly.
    pub fn chosen_for(net: &Network, caps: &[i64]) -> Reachability {
        let _ = net;
        if caps.iter().any(|&c| c >= DELAY_CLOSED_CAP) {
            Reachability::DelayClosed
        } else {
            Reachability::Bfs
        }
    }
}

/// How parameter synthesis splits the valuations into groups, each
/// searched on its own (forward, once, not expanding the states where a
/// transition faults) in the checker's BDD manager, the answers recombined.
/// Every split gives the same valuations and the same model errors.
///
/// One group over every valuation pays once per layer of the longest run,
/// but the union of the valuations' runs can make far larger BDDs than any
/// one of them (the line tracer's 264 diverging trajectories); one group per
/// valuation keeps each set as small as that valuation's; boxes lie between.
/// Left unset ([`Tuning::synthesis`]), the split is chosen by measuring:
/// one valuation is answered alone, then the whole space is searched as
/// one group, and given up for one-by-one answers once it has taken
/// [`SYNTHESIS_BUDGET_SHARE`] of the time the other valuations would take
/// at that pace, or once one of its layers takes longer than that share
/// of a layer of every valuation alone. Each group's search is kept for later syntheses
/// on the same checker (another query searches nothing again).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum SynthesisSplit {
    /// One group: every valuation at once (Fischer's parametric example).
    Whole,
    /// One group per box: the valuations sharing the values of the first
    /// `fixed` parameters (0 is [`SynthesisSplit::Whole`], the number of
    /// parameters is [`SynthesisSplit::PerValuation`]).
    Boxes {
        /// How many leading parameters each box fixes.
        fixed: usize,
    },
    /// One group per valuation.
    PerValuation,
}

/// The share of the estimated one-by-one time that a chosen synthesis
/// gives the whole space as one group ([`SynthesisSplit`]).
pub const SYNTHESIS_BUDGET_SHARE: f64 = 2.0;

/// The clock cap from which [`Reachability::chosen_for`] closes layers
/// under time passing.
pub(super) const DELAY_CLOSED_CAP: i64 = 8;

impl SymbolicOptions {
    /// Default options.
    pub fn new() -> Self {
        Self::default()
    }
    /// Sets [`SymbolicOptions::backend`].
    pub fn backend(mut self, b: Backend) -> Self {
        self.backend = b;
        self
    }
    /// Sets [`SymbolicOptions::order`].
    pub fn order(mut self, hint: OrderHint) -> Self {
        self.order = hint;
        self
    }
    /// Sets [`SymbolicOptions::tuning`].
    pub fn tuning(mut self, tuning: Tuning) -> Self {
        self.tuning = tuning;
        self
    }
    /// Sets [`Tuning::pre_image`].
    pub fn pre_image(mut self, how: PreImage) -> Self {
        self.tuning.pre_image = how;
        self
    }
    /// Sets [`Tuning::reachability`].
    pub fn reachability(mut self, r: Reachability) -> Self {
        self.tuning.reachability = Some(r);
        self
    }
    /// Sets [`Tuning::blind_frontier_nodes`].
    pub fn blind_frontier_nodes(mut self, nodes: usize) -> Self {
        self.tuning.blind_frontier_nodes = nodes;
        self
    }
    /// Sets [`Tuning::cache_capacity`].
    pub fn cache_capacity(mut self, entries: usize) -> Self {
        self.tuning.cache_capacity = Some(entries);
        self
    }
    /// Sets [`Tuning::threads`].
    pub fn threads(mut self, n: u32) -> Self {
        self.tuning.threads = Some(n);
        self
    }
    /// Sets [`Tuning::goal`].
    pub fn goal(mut self, search: GoalSearch) -> Self {
        self.tuning.goal = search;
        self
    }
    /// Sets [`Tuning::synthesis`].
    pub fn synthesis(mut self, split: SynthesisSplit) -> Self {
        self.tuning.synthesis = Some(split);
        self
    }
}

impl Tuning {
    /// The default tuning.
    pub fn new() -> Self {
        Self::default()
    }
    /// Sets [`Tuning::reachability`].
    pub fn reachability(mut self, r: Reachability) -> Self {
        self.reachability = Some(r);
        self
    }
    /// Sets [`Tuning::pre_image`].
    pub fn pre_image(mut self, how: PreImage) -> Self {
        self.pre_image = how;
        self
    }
    /// Sets [`Tuning::cache_capacity`].
    pub fn cache_capacity(mut self, entries: usize) -> Self {
        self.cache_capacity = Some(entries);
        self
    }
    /// Sets [`Tuning::threads`].
    pub fn threads(mut self, n: u32) -> Self {
        self.threads = Some(n);
        self
    }
    /// Sets [`Tuning::blind_frontier_nodes`].
    pub fn blind_frontier_nodes(mut self, nodes: usize) -> Self {
        self.blind_frontier_nodes = nodes;
        self
    }
    /// Sets [`Tuning::synthesis`].
    pub fn synthesis(mut self, split: SynthesisSplit) -> Self {
        self.synthesis = Some(split);
        self
    }
}

impl Tuning {
    /// The apply cache for an encoding of `state_bits` bits per state, in
    /// entries: 2¹⁶ for small encodings (a manager allocates and clears its
    /// whole cache when it is made, and tests make thousands), 2²⁰ up to
    /// 64 bits, 2²² beyond (Fischer from N = 8 on, whose frontiers have
    /// millions of nodes).
    pub fn chosen_cache_capacity(state_bits: u32) -> usize {
        match state_bits {
            0..=24 => 1 << 16,
            25..=64 => 1 << 20,
            _ => 1 << 22,
        }
    }

    /// Worker threads for an encoding of `state_bits` bits per state on a
    /// machine with `cores` cores: one for encodings of up to 64 bits,
    /// whose operations are too small to split; beyond, half the cores (a
    /// second thread pays only with a free core for it), at least one and
    /// at most 4 (OxiDD splits only the top of a recursion).
    pub fn chosen_threads(state_bits: u32, cores: u32) -> u32 {
        if state_bits <= 64 {
            1
        } else {
            (cores / 2).clamp(1, 4)
        }
    }
}
