//! Making things: backends and options, managers, constants and literals,
//! variable sets, substitutions; and the manager's own statistics.

use std::collections::HashMap;
use std::sync::{Arc, Mutex};

use super::oxidd_backend::{self, OxiddManager};
use super::{
    Backend, Bdd, BddError, BddOptions, BddRepr, Engine, Manager, ManagerRepr, Substitution,
    SubstitutionInner, VarSet,
};

#[cfg(feature = "biodivine")]
use super::biodivine_backend::{self, BiodivineManager};

impl Backend {
    /// Every backend, compiled in or not.
    pub const ALL: [Backend; 2] = [Backend::Oxidd, Backend::Biodivine];

    /// The backend's name, as in `Display`: `"oxidd"` or `"biodivine"`.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Backend::Oxidd => "oxidd",
            Backend::Biodivine => "biodivine",
        }
    }

    /// Whether this build can make managers with this backend.
    #[must_use]
    pub fn is_compiled_in(self) -> bool {
        match self {
            Backend::Oxidd => true,
            Backend::Biodivine => cfg!(feature = "biodivine"),
        }
    }

    /// Memory per BDD node, in bytes, for a node budget made from a memory
    /// budget: OxiDD's table slot and unique-table share; biodivine's
    /// 10-byte nodes, whose diagrams are copied rather than shared.
    #[must_use]
    pub(crate) fn bytes_per_node(self) -> u64 {
        match self {
            Backend::Oxidd => oxidd_backend::BYTES_PER_NODE,
            Backend::Biodivine => 16,
        }
    }

    /// The backends this build can use, [`Backend::Oxidd`] first.
    pub fn compiled_in() -> impl Iterator<Item = Backend> {
        Backend::ALL.into_iter().filter(|b| b.is_compiled_in())
    }
}

impl Default for BddOptions {
    fn default() -> Self {
        BddOptions {
            backend: Backend::default(),
            node_capacity: Self::DEFAULT_NODE_CAPACITY,
            cache_capacity: Self::DEFAULT_CACHE_CAPACITY,
            threads: 1,
        }
    }
}

impl BddOptions {
    /// The default node budget: 2²⁴ ≈ 16.8 million nodes (about 400 MiB when
    /// full, for OxiDD).
    pub(crate) const DEFAULT_NODE_CAPACITY: usize = 1 << 24;
    /// The default apply cache: 2²⁰ ≈ 1 million entries (the symbolic
    /// checker's default too).
    pub(crate) const DEFAULT_CACHE_CAPACITY: usize = 1 << 20;
    /// The largest node budget OxiDD accepts; larger budgets are lowered to
    /// it (see [`Manager::node_capacity`]).
    pub(crate) const MAX_NODE_CAPACITY: usize = oxidd_backend::MAX_NODE_CAPACITY;
    /// The largest apply cache accepted (2³⁰ entries).
    pub(crate) const MAX_CACHE_CAPACITY: usize = 1 << 30;
    /// The most worker threads accepted: each of OxiDD's has a 1 GiB stack
    /// (reserved, not touched), and thousands would not start.
    pub(crate) const MAX_THREADS: u32 = 64;

    #[cfg(test)]
    /// Options for tests and small models: 2²⁰ nodes and 2¹⁶ cache entries,
    /// cheap to create many times over.
    #[must_use]
    pub(crate) fn small() -> Self {
        BddOptions {
            node_capacity: 1 << 20,
            cache_capacity: 1 << 16,
            ..Self::default()
        }
    }

    /// These options with another backend.
    #[must_use]
    pub(crate) fn with_backend(mut self, backend: Backend) -> Self {
        self.backend = backend;
        self
    }

    /// These options with another node budget.
    #[must_use]
    pub(crate) fn with_node_capacity(mut self, nodes: usize) -> Self {
        self.node_capacity = nodes;
        self
    }

    /// These options with another apply-cache size.
    #[must_use]
    pub(crate) fn with_cache_capacity(mut self, entries: usize) -> Self {
        self.cache_capacity = entries;
        self
    }

    /// These options with another number of worker threads.
    #[must_use]
    pub(crate) fn with_threads(mut self, threads: u32) -> Self {
        self.threads = threads;
        self
    }
}

/// [`Manager::tidy`] leaves tables of up to this many nodes (about 200 MiB
/// with OxiDD) to OxiDD's own collector.
pub(crate) const TIDY_FLOOR: usize = 1 << 23;

/// At most this many renamings are remembered by [`Manager::rename`] before
/// the memory is cleared; encoders use a handful.
pub(super) const RENAMING_MEMORY: usize = 64;

impl Manager {
    /// A manager for the variables `0..num_vars`, variable `0` at the top.
    ///
    /// # Errors
    ///
    /// [`BddError::BackendNotCompiled`] for a backend outside this build,
    /// [`BddError::TooManyVars`] beyond the backend's limit (2²⁰ for OxiDD,
    /// 2¹⁶ − 1 for biodivine), [`BddError::InvalidOption`] for a cache beyond
    /// [`BddOptions::MAX_CACHE_CAPACITY`] or more threads than
    /// [`BddOptions::MAX_THREADS`], and [`BddError::OutOfNodes`] when
    /// the node budget cannot hold one node per variable.
    pub(crate) fn new(num_vars: u32, options: &BddOptions) -> Result<Manager, BddError> {
        if options.cache_capacity > BddOptions::MAX_CACHE_CAPACITY {
            return Err(BddError::InvalidOption {
                option: "cache_capacity",
                value: options.cache_capacity,
                max: BddOptions::MAX_CACHE_CAPACITY,
            });
        }
        if options.threads > BddOptions::MAX_THREADS {
            return Err(BddError::InvalidOption {
                option: "threads",
                value: options.threads as usize,
                max: BddOptions::MAX_THREADS as usize,
            });
        }
        let node_capacity = options.node_capacity.min(BddOptions::MAX_NODE_CAPACITY);
        let inner = match options.backend {
            Backend::Oxidd => {
                check_vars(Backend::Oxidd, num_vars, oxidd_backend::MAX_VARS)?;
                let threads = oxidd_backend::startable_threads(options.threads.max(1))?;
                ManagerRepr::Oxidd(OxiddManager::new(
                    num_vars,
                    node_capacity,
                    options.cache_capacity,
                    threads,
                )?)
            }
            #[cfg(feature = "biodivine")]
            Backend::Biodivine => {
                check_vars(Backend::Biodivine, num_vars, biodivine_backend::MAX_VARS)?;
                ManagerRepr::Biodivine(BiodivineManager::new(num_vars, node_capacity))
            }
            #[cfg(not(feature = "biodivine"))]
            Backend::Biodivine => {
                return Err(BddError::BackendNotCompiled {
                    backend: Backend::Biodivine,
                    feature: "biodivine",
                });
            }
        };
        Ok(Manager {
            num_vars,
            node_capacity,
            tidy_above: std::sync::atomic::AtomicUsize::new(TIDY_FLOOR),
            inner,
            renamings: Mutex::new(HashMap::new()),
        })
    }

    pub(super) fn engine(&self) -> &dyn Engine {
        match &self.inner {
            ManagerRepr::Oxidd(m) => m,
            #[cfg(feature = "biodivine")]
            ManagerRepr::Biodivine(m) => m,
        }
    }

    /// The backend behind this manager.
    #[must_use]
    pub(crate) fn backend(&self) -> Backend {
        self.engine().backend()
    }

    #[cfg(test)]
    /// The node budget in force: [`BddOptions::node_capacity`], lowered to
    /// [`BddOptions::MAX_NODE_CAPACITY`] if it was larger.
    #[must_use]
    pub(crate) fn node_capacity(&self) -> usize {
        self.node_capacity
    }

    /// The inner nodes currently stored in the node table, including dead
    /// ones not yet collected; `None` for biodivine, which has no shared
    /// table.
    #[must_use]
    pub(crate) fn live_nodes(&self) -> Option<usize> {
        self.engine().live_nodes()
    }

    /// Collects garbage when the node table holds twice as many nodes as
    /// after the last collection (and at least [`TIDY_FLOOR`]). OxiDD
    /// collects by itself only when its table is 95% full; with a node
    /// budget sized by the machine's memory that would let dead nodes take
    /// most of it. Called between fixpoint iterations, where the amortised
    /// cost is one pass per doubling.
    pub(crate) fn tidy(&self) {
        use std::sync::atomic::Ordering::Relaxed;
        let Some(stored) = self.live_nodes() else {
            return;
        };
        if stored <= self.tidy_above.load(Relaxed) {
            return;
        }
        self.engine().collect_garbage();
        let kept = self.live_nodes().unwrap_or(stored);
        self.tidy_above
            .store(kept.saturating_mul(2).max(TIDY_FLOOR), Relaxed);
    }

    #[cfg(test)]
    /// How many garbage collections have run; `None` for biodivine.
    #[must_use]
    pub(crate) fn gc_count(&self) -> Option<u64> {
        self.engine().gc_count()
    }

    #[cfg(test)]
    /// Collect dead nodes now and return how many were freed (always `0` for
    /// biodivine, which frees a diagram when its last handle drops).
    ///
    /// Rarely needed: OxiDD collects in the background when its table fills,
    /// and every operation collects and retries once before reporting
    /// [`BddError::OutOfNodes`]. Useful before reading [`Manager::live_nodes`].
    pub(crate) fn collect_garbage(&self) -> usize {
        self.engine().collect_garbage()
    }

    /// The constant true function ⊤.
    #[must_use]
    pub(crate) fn tt(&self) -> Bdd {
        self.engine().tt()
    }

    /// The constant false function ⊥.
    #[must_use]
    pub(crate) fn ff(&self) -> Bdd {
        self.engine().ff()
    }

    /// The constant function `value`.
    #[must_use]
    pub(crate) fn constant(&self, value: bool) -> Bdd {
        if value {
            self.tt()
        } else {
            self.ff()
        }
    }

    /// The positive literal `x_var`.
    ///
    /// # Errors
    ///
    /// [`BddError::VarOutOfRange`] unless `var < num_vars()`.
    pub(crate) fn var(&self, var: u32) -> Result<Bdd, BddError> {
        self.literal(var, true)
    }

    #[cfg(test)]
    /// The negative literal `¬x_var`.
    ///
    /// # Errors
    ///
    /// [`BddError::VarOutOfRange`] unless `var < num_vars()`;
    /// [`BddError::OutOfNodes`] (biodivine only) on a budget below one node.
    pub(crate) fn nvar(&self, var: u32) -> Result<Bdd, BddError> {
        self.literal(var, false)
    }

    /// The literal `x_var` if `value`, else `¬x_var`.
    ///
    /// # Errors
    ///
    /// As for [`Manager::var`] and [`Manager::nvar`].
    pub(crate) fn literal(&self, var: u32, value: bool) -> Result<Bdd, BddError> {
        self.check_var(var)?;
        self.engine().literal(var, value)
    }

    /// The conjunction of the literals of a partial assignment: true exactly
    /// on the total assignments that extend it. Later pairs for the same
    /// variable override earlier ones.
    ///
    /// # Errors
    ///
    /// [`BddError::VarOutOfRange`], [`BddError::OutOfNodes`].
    pub(crate) fn cube(&self, assignment: &[(u32, bool)]) -> Result<Bdd, BddError> {
        let lits = self.sorted_literals(assignment)?;
        self.engine().cube(&lits)
    }

    /// The set of the given variables (duplicates ignored, order irrelevant).
    ///
    /// # Errors
    ///
    /// [`BddError::VarOutOfRange`], [`BddError::OutOfNodes`].
    pub(crate) fn var_set(&self, vars: &[u32]) -> Result<VarSet, BddError> {
        for &v in vars {
            self.check_var(v)?;
        }
        let mut sorted = vars.to_vec();
        sorted.sort_unstable();
        sorted.dedup();
        let repr = self.engine().var_set(&sorted)?;
        Ok(VarSet {
            vars: sorted.into(),
            repr,
        })
    }

    #[cfg(test)]
    /// The set of all the manager's variables.
    ///
    /// # Errors
    ///
    /// [`BddError::OutOfNodes`].
    pub(crate) fn all_vars(&self) -> Result<VarSet, BddError> {
        self.var_set(&(0..self.num_vars).collect::<Vec<_>>())
    }

    /// The simultaneous substitution replacing each variable `v` of `pairs`
    /// by its function `r`: applied to `f` it gives `f[v₁ ↦ r₁, …, vₖ ↦ rₖ]`,
    /// where every `rᵢ` is read in terms of the *original* variables.
    ///
    /// # Errors
    ///
    /// [`BddError::VarOutOfRange`], [`BddError::DuplicateSubstitution`] when
    /// a variable is replaced twice, [`BddError::ForeignHandle`] for a
    /// replacement made by another manager.
    pub(crate) fn substitution(&self, pairs: &[(u32, Bdd)]) -> Result<Substitution, BddError> {
        self.make_substitution(pairs.to_vec(), None)
    }

    /// The renaming `from ↦ to` for each pair, simultaneously: applied to `f`
    /// it gives `f[from₁ ↦ x_to₁, …]`. Renamings need not be permutations
    /// (`to` may already occur in `f`), but every `from` may occur once.
    ///
    /// Make the renamings of the hot path (current ↔ next copies) once and
    /// reuse them with [`Manager::substitute`]; [`Manager::rename`] does this
    /// for you, keyed by the pairs.
    ///
    /// # Errors
    ///
    /// [`BddError::VarOutOfRange`], [`BddError::DuplicateSubstitution`].
    pub(crate) fn renaming(&self, pairs: &[(u32, u32)]) -> Result<Substitution, BddError> {
        let mut renaming = pairs.to_vec();
        renaming.sort_by_key(|&(from, _)| from);
        let pairs = renaming
            .iter()
            .map(|&(from, to)| Ok((from, self.var(to)?)))
            .collect::<Result<Vec<_>, BddError>>()?;
        self.make_substitution(pairs, Some(renaming))
    }

    /// The substitution for `pairs`; `renaming` holds the same pairs as
    /// variable indices when every replacement is a positive literal.
    fn make_substitution(
        &self,
        mut pairs: Vec<(u32, Bdd)>,
        renaming: Option<Vec<(u32, u32)>>,
    ) -> Result<Substitution, BddError> {
        pairs.sort_by_key(|&(v, _)| v);
        for (i, (v, _)) in pairs.iter().enumerate() {
            self.check_var(*v)?;
            if i > 0 && pairs[i - 1].0 == *v {
                return Err(BddError::DuplicateSubstitution { var: *v });
            }
        }
        let repr = self.engine().substitution(&pairs)?;
        Ok(Substitution(Arc::new(SubstitutionInner {
            pairs,
            renaming,
            repr,
        })))
    }

    /// The renaming for `pairs`, made on first use and remembered.
    pub(super) fn remembered_renaming(
        &self,
        pairs: &[(u32, u32)],
    ) -> Result<Substitution, BddError> {
        let mut memory = self.renamings.lock().unwrap_or_else(|e| e.into_inner());
        if let Some(s) = memory.get(pairs) {
            return Ok(s.clone());
        }
        let s = self.renaming(pairs)?;
        if memory.len() >= RENAMING_MEMORY {
            memory.clear();
        }
        memory.insert(pairs.to_vec(), s.clone());
        Ok(s)
    }

    pub(super) fn check_var(&self, var: u32) -> Result<(), BddError> {
        if var < self.num_vars {
            Ok(())
        } else {
            Err(BddError::VarOutOfRange {
                var,
                num_vars: self.num_vars,
            })
        }
    }

    /// `assignment` checked, sorted by variable, the last value of a
    /// variable winning.
    pub(super) fn sorted_literals(
        &self,
        assignment: &[(u32, bool)],
    ) -> Result<Vec<(u32, bool)>, BddError> {
        let mut lits = Vec::with_capacity(assignment.len());
        for &(v, value) in assignment {
            self.check_var(v)?;
            lits.push((v, value));
        }
        // A stable sort keeps the pairs of one variable in their given order;
        // keep the last of each run.
        lits.sort_by_key(|&(v, _)| v);
        let mut out: Vec<(u32, bool)> = Vec::with_capacity(lits.len());
        for (v, value) in lits {
            match out.last_mut() {
                Some(last) if last.0 == v => last.1 = value,
                _ => out.push((v, value)),
            }
        }
        Ok(out)
    }
}

fn check_vars(backend: Backend, requested: u32, max: u32) -> Result<(), BddError> {
    if requested > max {
        Err(BddError::TooManyVars {
            backend,
            requested,
            max,
        })
    } else {
        Ok(())
    }
}

impl Bdd {
    /// The backend that made this handle.
    #[must_use]
    pub(crate) fn backend(&self) -> Backend {
        match &self.0 {
            BddRepr::Oxidd(_) => Backend::Oxidd,
            #[cfg(feature = "biodivine")]
            BddRepr::Biodivine(_) => Backend::Biodivine,
        }
    }
}

impl VarSet {
    /// The variables, ascending and distinct.
    #[must_use]
    pub(crate) fn vars(&self) -> &[u32] {
        &self.vars
    }

    /// The number of variables.
    #[must_use]
    pub(crate) fn len(&self) -> usize {
        self.vars.len()
    }

    #[cfg(test)]
    /// Whether the set is empty.
    #[must_use]
    pub(crate) fn is_empty(&self) -> bool {
        self.vars.is_empty()
    }

    /// Whether `var` is in the set.
    #[must_use]
    pub(crate) fn contains(&self, var: u32) -> bool {
        self.vars.binary_search(&var).is_ok()
    }
}

impl Substitution {
    #[cfg(test)]
    /// The replaced variables, ascending.
    pub(crate) fn vars(&self) -> impl Iterator<Item = u32> + '_ {
        self.0.pairs.iter().map(|&(v, _)| v)
    }

    /// The replacement of `var`, if it is replaced.
    #[must_use]
    pub(crate) fn replacement(&self, var: u32) -> Option<&Bdd> {
        let pairs = &self.0.pairs;
        pairs
            .binary_search_by_key(&var, |&(v, _)| v)
            .ok()
            .map(|i| &pairs[i].1)
    }

    #[cfg(test)]
    /// The pairs `(from, to)` if every replacement is a positive literal.
    #[must_use]
    pub(crate) fn as_renaming(&self) -> Option<&[(u32, u32)]> {
        self.0.renaming.as_deref()
    }
}
