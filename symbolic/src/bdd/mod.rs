//! A thin adapter over the BDD libraries: the only module of clocksmith that
//! names one.
//!
//! Everything above this layer speaks of [`Manager`] and [`Bdd`]; the backend
//! is chosen at run time through [`BddOptions::backend`]:
//!
//! - [`Backend::Oxidd`] (always compiled in, the default): OxiDD's BDDs with
//!   complemented edges. One shared node table of fixed capacity, an apply
//!   cache whose size matters a great deal for speed (see
//!   [`BddOptions::cache_capacity`]), garbage collection in the background.
//! - [`Backend::Biodivine`] (cargo feature `biodivine`): biodivine-lib-bdd,
//!   where every BDD is a self-contained array and nothing is shared between
//!   diagrams. It exists so that differential tests can run both backends
//!   against each other (on a mid-size BFS it was about as fast as OxiDD).
//!
//! # Variables
//!
//! A manager owns the variables `0..num_vars`, in this fixed order, variable
//! `0` at the top of every diagram. The encoder decides the order by choosing
//! which index means what. Variable indices are bare `u32`s at this layer
//! only: the encoder wraps them in its own newtypes.
//!
//! # Errors and limits
//!
//! Every operation that may allocate nodes returns `Result<Bdd, BddError>`.
//! Running out of the node budget is [`BddError::OutOfNodes`], never a panic
//! or an abort. Before reporting it, the OxiDD adapter collects garbage and
//! retries the operation once, so the error means that the *live* diagrams
//! really fill the table.
//!
//! Handles belong to the manager that made them. Passing a handle, a
//! [`VarSet`] or a [`Substitution`] to another manager's operation is
//! [`BddError::ForeignHandle`] (for biodivine, whose diagrams have no owner,
//! only a differing variable count is detected).
//!
//! # Example
//!
//! The unit test `tests::module_example` runs this:
//!
//! ```text
//! // Two state bits, current (0, 2) and next (1, 3) interleaved.
//! let m = Manager::new(4, &BddOptions::small())?;
//! let (x0, x0n, x1, x1n) = (m.var(0)?, m.var(1)?, m.var(2)?, m.var(3)?);
//! // The transition relation of "x1' = x0, x0' = ¬x1" (a 2-bit twisted ring).
//! let t = m.and(&m.iff(&x1n, &x0)?, &m.iff(&x0n, &m.not(&x1)?)?)?;
//! let current = m.var_set(&[0, 2])?;
//! let init = m.and(&m.not(&x0)?, &m.not(&x1)?)?; // 00
//! // Post-image: ∃ current. init ∧ t, then rename next → current.
//! let image = m.and_exists(&init, &t, &current)?;
//! let post = m.rename(&image, &[(1, 0), (3, 2)])?;
//! assert_eq!(post, m.and(&x0, &m.not(&x1)?)?); // 00 → 10
//! assert_eq!(m.sat_count(&post, &current)?, 1u32.into());
//! assert_eq!(m.pick_one(&post, &current)?, Some(vec![(0, true), (2, false)]));
//! ```

use std::collections::HashMap;
use std::fmt;
use std::sync::{Arc, Mutex};

use num_bigint::BigUint;

mod build;
mod ops;
mod oxidd_backend;
mod query;

#[cfg(feature = "biodivine")]
mod biodivine_backend;

#[cfg(test)]
mod oracle_tests;
#[cfg(test)]
mod tests;

/// The bytes of stack each of OxiDD's worker threads reserves.
pub(crate) fn worker_stack_bytes() -> u64 {
    oxidd_backend::oxidd_stack_size() as u64
}

/// A BDD library that the symbolic checker can run on.
///
/// Both variants always exist so that configurations can name them; asking
/// for one that is not compiled in is an error when the checker is made.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Backend {
    /// OxiDD's BDDs with complemented edges (`oxidd::bcdd`); always compiled
    /// in, and the default.
    #[default]
    Oxidd,
    /// biodivine-lib-bdd; compiled in with the cargo feature `biodivine`.
    /// Meant for differential testing.
    Biodivine,
}

/// How to build a [`Manager`]: which backend, and its limits.
///
/// The defaults suit a model-checking run on a machine with a few GiB to
/// spare; [`BddOptions::small`] suits unit tests that build many managers.
///
/// Memory, for OxiDD: the node table is reserved up front but touched only as
/// nodes are made, at roughly 16 bytes per node plus its unique-table entry;
/// the apply cache is allocated and initialised at creation, at about 20
/// bytes per entry (20 MiB for the default 2²⁰ entries).
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub(crate) struct BddOptions {
    /// The library to use.
    pub backend: Backend,
    /// The node budget: at most this many inner nodes may exist at once.
    ///
    /// For OxiDD this is the fixed capacity of the shared node table (capped
    /// at [`BddOptions::MAX_NODE_CAPACITY`]), dead nodes included until they
    /// are collected. biodivine has no shared table; there it bounds the size
    /// of every single result instead.
    pub node_capacity: usize,
    /// Entries in OxiDD's apply cache (rounded up to a power of two; at most
    /// [`BddOptions::MAX_CACHE_CAPACITY`]). Ignored by biodivine.
    ///
    /// A larger cache saves recomputing repeated subproblems (encoding large
    /// arithmetic has many) at the price of processor-cache misses on large
    /// frontiers. The default is [`BddOptions::DEFAULT_CACHE_CAPACITY`].
    pub cache_capacity: usize,
    /// Worker threads for OxiDD's parallel apply (`0` is taken as `1`).
    /// Ignored by biodivine.
    ///
    /// One thread keeps every operation sequential on the caller's thread; two
    /// let OxiDD split the top of large recursions across both, which pays
    /// only on large frontiers and with a free core for the second; the
    /// default is one.
    pub threads: u32,
}

/// Why a BDD operation failed.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub(crate) enum BddError {
    /// The node budget is exhausted, even after collecting garbage.
    #[error("out of BDD nodes: the node budget of {limit} nodes is exhausted")]
    OutOfNodes {
        /// The node budget in force ([`Manager::node_capacity`]).
        limit: usize,
    },
    /// The requested backend is not part of this build.
    #[cfg_attr(feature = "biodivine", allow(dead_code))]
    #[error(
        "the BDD backend `{backend}` is not compiled in (enable the cargo feature `{feature}`)"
    )]
    BackendNotCompiled {
        /// The backend asked for.
        backend: Backend,
        /// The cargo feature of `clocksmith-symbolic` that compiles it in.
        feature: &'static str,
    },
    /// A variable index is not below the manager's variable count.
    #[error("BDD variable {var} does not exist: the manager has {num_vars} variables")]
    VarOutOfRange {
        /// The offending index.
        var: u32,
        /// The manager's variable count.
        num_vars: u32,
    },
    /// The backend cannot hold that many variables.
    #[error("the BDD backend `{backend}` supports at most {max} variables, {requested} requested")]
    TooManyVars {
        /// The backend.
        backend: Backend,
        /// The variable count asked for.
        requested: u32,
        /// The backend's maximum.
        max: u32,
    },
    /// A substitution or renaming names the same variable twice as a source.
    #[error("BDD variable {var} is replaced twice in one substitution")]
    DuplicateSubstitution {
        /// The variable mapped twice.
        var: u32,
    },
    /// An option is out of the range the backend accepts.
    #[error("invalid BDD option `{option}`: {value} exceeds the maximum {max}")]
    InvalidOption {
        /// The field of [`BddOptions`].
        option: &'static str,
        /// The value given.
        value: usize,
        /// The largest value accepted.
        max: usize,
    },
    /// A handle, variable set or substitution made by another manager (or
    /// another backend) was passed to this manager.
    #[error("a BDD handle from another manager was passed to this one")]
    ForeignHandle,
    /// Not even one worker thread of OxiDD's pool could be started (the
    /// system refused the thread or its stack).
    #[error("cannot start a BDD worker thread: {0}")]
    NoWorkerThread(String),
    /// The check running on this thread reached its deadline, cancel flag
    /// or memory limit (`crate::check::budget`) before the operation.
    #[error("stopped: {0}")]
    Stopped(crate::check::Limit),
}

/// Owner of the variables `0..num_vars` and of the node table; every
/// operation on [`Bdd`]s goes through it.
///
/// Dropping the manager while handles are alive is allowed: the handles keep
/// the node table alive (OxiDD) or own their nodes (biodivine).
pub(crate) struct Manager {
    num_vars: u32,
    node_capacity: usize,
    /// Stored nodes above which [`Manager::tidy`] collects garbage.
    tidy_above: std::sync::atomic::AtomicUsize,
    inner: ManagerRepr,
    /// Renamings prepared by [`Manager::rename`], keyed by their pairs, so
    /// that repeated renames with the same pairs share apply-cache entries.
    renamings: Mutex<HashMap<Vec<(u32, u32)>, Substitution>>,
}

enum ManagerRepr {
    Oxidd(oxidd_backend::OxiddManager),
    #[cfg(feature = "biodivine")]
    Biodivine(biodivine_backend::BiodivineManager),
}

/// A Boolean function over a manager's variables: a cheap, clonable handle.
///
/// Within one manager, two handles are equal (and hash equally) exactly when
/// they denote the same function. Comparing handles of different managers
/// is meaningless.
#[derive(Clone, PartialEq, Eq, Hash)]
pub(crate) struct Bdd(BddRepr);

#[derive(Clone, PartialEq, Eq, Hash)]
enum BddRepr {
    Oxidd(oxidd::bcdd::BCDDFunction),
    #[cfg(feature = "biodivine")]
    Biodivine(Arc<biodivine_lib_bdd::Bdd>),
}

/// A set of variables, for quantification, counting and picking; made once by
/// [`Manager::var_set`] and reused (the backend's representation, for OxiDD a
/// cube, is cached inside).
#[derive(Clone)]
pub(crate) struct VarSet {
    /// Sorted, without duplicates.
    vars: Arc<[u32]>,
    repr: VarSetRepr,
}

#[derive(Clone)]
enum VarSetRepr {
    /// The conjunction of the positive literals.
    Oxidd(oxidd::bcdd::BCDDFunction),
    #[cfg(feature = "biodivine")]
    Biodivine {
        vars: Arc<[biodivine_lib_bdd::BddVariable]>,
        /// The variable count of the manager that made the set.
        num_vars: u16,
    },
}

/// A simultaneous replacement of variables by functions, made once by
/// [`Manager::substitution`] or [`Manager::renaming`] and applied with
/// [`Manager::substitute`].
///
/// Reusing one `Substitution` for many applications is what makes it fast:
/// OxiDD keys its apply cache on the substitution's identity, so results for
/// shared subdiagrams carry over from one call to the next.
#[derive(Clone)]
pub(crate) struct Substitution(Arc<SubstitutionInner>);

struct SubstitutionInner {
    /// The replaced variables with their replacements, sorted by variable.
    pairs: Vec<(u32, Bdd)>,
    /// `Some` when every replacement is a positive literal.
    renaming: Option<Vec<(u32, u32)>>,
    repr: SubstitutionRepr,
}

enum SubstitutionRepr {
    Oxidd {
        subst: oxidd::Subst<oxidd::bcdd::BCDDFunction>,
        /// The manager of the replacements.
        owner: oxidd::bcdd::BCDDManagerRef,
        /// The highest level among the replaced variables and the
        /// replacements: where the recursion may reach up to.
        top: u32,
    },
    #[cfg(feature = "biodivine")]
    Biodivine {
        /// The variable count of the manager that made the substitution.
        num_vars: u16,
    },
}

/// The binary connectives every backend provides.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum BinOp {
    And,
    Or,
    Xor,
    Iff,
    Imp,
    /// `f ∧ ¬g`
    Diff,
}

/// The seam between the facade and a backend: the primitive operations, on
/// arguments the facade has already validated (variable indices in range,
/// variable lists sorted and distinct). A backend checks only that handles
/// are its own, answering [`BddError::ForeignHandle`] otherwise.
trait Engine: Send + Sync {
    fn backend(&self) -> Backend;
    fn tt(&self) -> Bdd;
    fn ff(&self) -> Bdd;
    fn literal(&self, var: u32, value: bool) -> Result<Bdd, BddError>;
    /// The conjunction of literals sorted by variable.
    fn cube(&self, lits: &[(u32, bool)]) -> Result<Bdd, BddError>;
    fn var_set(&self, vars: &[u32]) -> Result<VarSetRepr, BddError>;
    fn substitution(&self, pairs: &[(u32, Bdd)]) -> Result<SubstitutionRepr, BddError>;
    fn not(&self, f: &Bdd) -> Result<Bdd, BddError>;
    fn apply(&self, op: BinOp, f: &Bdd, g: &Bdd) -> Result<Bdd, BddError>;
    fn ite(&self, f: &Bdd, g: &Bdd, h: &Bdd) -> Result<Bdd, BddError>;
    fn exists(&self, f: &Bdd, vars: &VarSet) -> Result<Bdd, BddError>;
    #[cfg(test)]
    fn forall(&self, f: &Bdd, vars: &VarSet) -> Result<Bdd, BddError>;
    fn and_exists(&self, f: &Bdd, g: &Bdd, vars: &VarSet) -> Result<Bdd, BddError>;
    fn substitute(&self, f: &Bdd, subst: &SubstitutionInner) -> Result<Bdd, BddError>;
    #[cfg(test)]
    /// Restrict by literals sorted by variable.
    fn restrict(&self, f: &Bdd, lits: &[(u32, bool)]) -> Result<Bdd, BddError>;
    /// The number of satisfying assignments to all the manager's variables.
    fn sat_count_all(&self, f: &Bdd) -> Result<BigUint, BddError>;
    /// The least satisfying assignment (variable 0 most significant, false
    /// before true) as a value per variable, `None` where any value will do.
    fn pick_least(&self, f: &Bdd) -> Result<Option<Vec<Option<bool>>>, BddError>;
    fn eval(&self, f: &Bdd, assignment: &dyn Fn(u32) -> bool) -> Result<bool, BddError>;
    /// The variables `f` depends on, ascending.
    fn support(&self, f: &Bdd) -> Result<Vec<u32>, BddError>;
    fn live_nodes(&self) -> Option<usize>;
    #[cfg(test)]
    fn gc_count(&self) -> Option<u64>;
    fn collect_garbage(&self) -> usize;
}

impl fmt::Debug for Manager {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("Manager")
            .field("backend", &self.backend())
            .field("num_vars", &self.num_vars)
            .field("node_capacity", &self.node_capacity)
            .finish_non_exhaustive()
    }
}

impl fmt::Debug for Bdd {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.is_true() {
            return f.write_str("Bdd(⊤)");
        }
        if self.is_false() {
            return f.write_str("Bdd(⊥)");
        }
        f.debug_struct("Bdd")
            .field("backend", &self.backend())
            .field("nodes", &self.node_count())
            .finish()
    }
}

impl fmt::Debug for VarSet {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_tuple("VarSet").field(&&*self.vars).finish()
    }
}

impl fmt::Debug for Substitution {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match &self.0.renaming {
            Some(pairs) => f.debug_tuple("Renaming").field(pairs).finish(),
            None => f
                .debug_tuple("Substitution")
                .field(&self.0.pairs.iter().map(|(v, _)| v).collect::<Vec<_>>())
                .finish(),
        }
    }
}

impl fmt::Display for Backend {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}
