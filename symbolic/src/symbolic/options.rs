//! The symbolic engine's options. None of them changes a verdict or a
//! count: they choose how the answers are computed.

use super::goal::GoalSearch;
use crate::bdd::{Backend, BddOptions};
use crate::encode::OrderHint;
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
#[derive(Clone, Debug, PartialEq, Eq)]
#[non_exhaustive]
#[must_use]
pub struct Tuning {
    /// How the reachable set is computed.
    pub reachability: Reachability,
    /// How pre-images are computed.
    pub pre_image: PreImage,
    /// Entries of the BDD apply cache (OxiDD's; biodivine sizes its own).
    /// At most 2³⁰; a larger value is an error when the checker is made.
    pub cache_capacity: usize,
    /// BDD worker threads (OxiDD's), from 1 to 64; more is an error when
    /// the checker is made.
    pub threads: u32,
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
}

impl Default for Tuning {
    fn default() -> Self {
        Tuning {
            reachability: Reachability::default(),
            pre_image: PreImage::default(),
            cache_capacity: BddOptions::DEFAULT_CACHE_CAPACITY,
            threads: 1,
            blind_frontier_nodes: BLIND_FRONTIER_NODES,
            goal: GoalSearch::default(),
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
        self.tuning.reachability = r;
        self
    }
    /// Sets [`Tuning::blind_frontier_nodes`].
    pub fn blind_frontier_nodes(mut self, nodes: usize) -> Self {
        self.tuning.blind_frontier_nodes = nodes;
        self
    }
    /// Sets [`Tuning::cache_capacity`].
    pub fn cache_capacity(mut self, entries: usize) -> Self {
        self.tuning.cache_capacity = entries;
        self
    }
    /// Sets [`Tuning::threads`].
    pub fn threads(mut self, n: u32) -> Self {
        self.tuning.threads = n;
        self
    }
    /// Sets [`Tuning::goal`].
    pub fn goal(mut self, search: GoalSearch) -> Self {
        self.tuning.goal = search;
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
        self.reachability = r;
        self
    }
    /// Sets [`Tuning::pre_image`].
    pub fn pre_image(mut self, how: PreImage) -> Self {
        self.pre_image = how;
        self
    }
    /// Sets [`Tuning::cache_capacity`].
    pub fn cache_capacity(mut self, entries: usize) -> Self {
        self.cache_capacity = entries;
        self
    }
    /// Sets [`Tuning::threads`].
    pub fn threads(mut self, n: u32) -> Self {
        self.threads = n;
        self
    }
    /// Sets [`Tuning::blind_frontier_nodes`].
    pub fn blind_frontier_nodes(mut self, nodes: usize) -> Self {
        self.blind_frontier_nodes = nodes;
        self
    }
}
