//! The OxiDD backend: BDDs with complemented edges (`oxidd::bcdd`).
//!
//! One node table of fixed capacity is shared by all functions of a manager;
//! a background thread collects dead nodes when the table is 95% full. An
//! allocation that fails anyway surfaces as OxiDD's `OutOfMemory`, which
//! [`OxiddManager::run`] turns into a garbage collection, one retry, and then
//! [`BddError::OutOfNodes`].
//!
//! OxiDD recurses once per level on the calling thread (with one worker
//! thread; with more, only the top of the recursion is split off). A thread
//! with Rust's default 2 MiB stack overflows, and the process aborts,
//! somewhere between 5,000 and 10,000 levels. So an operation whose recursion
//! may span more than [`DIRECT_DEPTH`] levels runs on OxiDD's worker pool
//! instead, whose threads have 1 GiB stacks; the hand-over costs a few
//! microseconds, which such deep operations dwarf.

use rustc_hash::FxHashSet;
use std::hash::BuildHasherDefault;

use num_bigint::BigUint;
use oxidd::bcdd::{BCDDFunction, BCDDManagerRef};
use oxidd::util::{AllocResult, FxHasher, OptBool, OutOfMemory, SatCountCache};
use oxidd::{
    BooleanFunction, BooleanFunctionQuant, BooleanOperator, Function, FunctionSubst, HasLevel,
    HasWorkers, InnerNode, LevelNo, Manager as _, ManagerRef, Node, Subst, WorkerPool,
};

use super::{
    Backend, Bdd, BddError, BddRepr, BinOp, Engine, SubstitutionInner, SubstitutionRepr, VarSet,
    VarSetRepr,
};

/// The largest node table OxiDD's index-based manager can address (31 bits
/// of node index, less the terminal).
pub(super) const MAX_NODE_CAPACITY: usize = (1 << 31) - 2;

/// Memory per node of the table, in bytes: a 16-byte slot and its share
/// of the unique table, which grows by doubling.
pub(super) const BYTES_PER_NODE: u64 = 32;

/// How many of `wanted` worker threads OxiDD can start: `wanted`, or 1
/// where the system refuses that many threads with OxiDD's stacks (OxiDD
/// itself panics when its pool cannot be built), or an error where it
/// refuses even one.
pub(super) fn startable_threads(wanted: u32) -> Result<u32, BddError> {
    startable_threads_with(wanted, oxidd_stack_size())
}

/// [`startable_threads`] for threads of `stack` bytes of stack.
pub(super) fn startable_threads_with(wanted: u32, stack: usize) -> Result<u32, BddError> {
    if wanted > 1 && can_start(wanted, stack).is_ok() {
        return Ok(wanted);
    }
    can_start(1, stack).map_err(|e| BddError::NoWorkerThread(e.to_string()))?;
    Ok(1)
}

/// The stack size of OxiDD's worker threads: `OXIDD_STACK_SIZE` bytes, 1
/// GiB by default (as `oxidd-manager-index` reads it).
pub(super) fn oxidd_stack_size() -> usize {
    std::env::var("OXIDD_STACK_SIZE")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(1 << 30)
}

/// Whether `n` threads with `stack` bytes of stack each can be started
/// (they end at once).
fn can_start(n: u32, stack: usize) -> std::io::Result<()> {
    let mut started = Vec::new();
    let mut result = Ok(());
    for _ in 0..n {
        match std::thread::Builder::new().stack_size(stack).spawn(|| ()) {
            Ok(h) => started.push(h),
            Err(e) => {
                result = Err(e);
                break;
            }
        }
    }
    for h in started {
        let _ = h.join();
    }
    result
}

/// The most variables we let one OxiDD manager have; far beyond any
/// encoding, small enough that the per-level tables stay affordable.
pub(super) const MAX_VARS: u32 = 1 << 20;

/// Operations whose recursion may span more levels than this run on the
/// worker pool (see the module documentation). At the few hundred bytes of
/// stack a level costs, this stays well inside a 2 MiB thread.
const DIRECT_DEPTH: u32 = 2048;

/// An OxiDD manager with the literals of its variables made once.
pub(super) struct OxiddManager {
    mref: BCDDManagerRef,
    /// `vars[i]` is the positive literal of variable `i`.
    vars: Vec<BCDDFunction>,
    tt: BCDDFunction,
    ff: BCDDFunction,
    node_capacity: usize,
    /// Where OxiDD keeps the manager; fixed while `mref` lives.
    address: usize,
}

impl OxiddManager {
    /// A manager with `num_vars` variables; the caller has validated the
    /// options against [`MAX_NODE_CAPACITY`] and [`MAX_VARS`].
    pub(super) fn new(
        num_vars: u32,
        node_capacity: usize,
        cache_capacity: usize,
        threads: u32,
    ) -> Result<Self, BddError> {
        let out_of_nodes = BddError::OutOfNodes {
            limit: node_capacity,
        };
        // Every variable needs its literal node; refuse before reserving the
        // per-level tables.
        if num_vars as usize > node_capacity {
            return Err(out_of_nodes);
        }
        // OxiDD panics when its worker pool cannot be built after all
        // (`startable_threads` found that it could); that is an error here.
        let mref = std::panic::catch_unwind(|| {
            oxidd::bcdd::new_manager(node_capacity, cache_capacity, threads.max(1))
        })
        .map_err(|_| BddError::NoWorkerThread("OxiDD could not build its thread pool".into()))?;
        let made = mref.with_manager_exclusive(|manager| {
            manager.add_vars(num_vars);
            let vars = (0..num_vars)
                .map(|v| BCDDFunction::var(manager, v))
                .collect::<AllocResult<Vec<_>>>()?;
            Ok::<_, OutOfMemory>((vars, BCDDFunction::t(manager), BCDDFunction::f(manager)))
        });
        let (vars, tt, ff) = made.map_err(|OutOfMemory| out_of_nodes)?;
        let address = mref.with_manager_shared(|manager| manager_address(manager));
        Ok(Self {
            address,
            mref,
            vars,
            tt,
            ff,
            node_capacity,
        })
    }

    /// Run `op`, a recursion over the functions `over`; see
    /// [`OxiddManager::run_from`].
    fn run<T: Send>(
        &self,
        over: &[&BCDDFunction],
        op: impl Fn() -> AllocResult<T> + Sync,
    ) -> Result<T, BddError> {
        // Only a manager with more levels than that can recurse too deep.
        let top = if self.vars.len() as u32 <= DIRECT_DEPTH {
            LevelNo::MAX
        } else {
            over.iter()
                .map(|f| top_level(f))
                .min()
                .unwrap_or(LevelNo::MAX)
        };
        self.run_from(top, op)
    }

    /// Run `op`, a recursion that reaches no level above `top`; if it runs
    /// out of nodes, collect garbage and run it once more (operations are
    /// pure, so the retry sees the same inputs).
    fn run_from<T: Send>(
        &self,
        top: LevelNo,
        op: impl Fn() -> AllocResult<T> + Sync,
    ) -> Result<T, BddError> {
        let deep = (self.vars.len() as u32).saturating_sub(top) > DIRECT_DEPTH;
        let attempt = || {
            if deep {
                self.mref.workers().install(&op)
            } else {
                op()
            }
        };
        match attempt() {
            Ok(v) => Ok(v),
            Err(OutOfMemory) => {
                self.collect_garbage();
                attempt().map_err(|OutOfMemory| BddError::OutOfNodes {
                    limit: self.node_capacity,
                })
            }
        }
    }

    /// Whether `f` lives in this manager. Compares the managers' addresses,
    /// which is cheaper than comparing `manager_ref()`s (an `Arc` clone).
    fn owns(&self, f: &BCDDFunction) -> bool {
        f.with_manager_shared(|manager, _| manager_address(manager)) == self.address
    }

    /// The OxiDD function behind `f`, if `f` was made by this manager.
    fn func<'a>(&self, f: &'a Bdd) -> Result<&'a BCDDFunction, BddError> {
        match &f.0 {
            BddRepr::Oxidd(func) if self.owns(func) => Ok(func),
            _ => Err(BddError::ForeignHandle),
        }
    }

    fn cube<'a>(&self, vars: &'a VarSet) -> Result<&'a BCDDFunction, BddError> {
        match &vars.repr {
            VarSetRepr::Oxidd(cube) if self.owns(cube) => Ok(cube),
            _ => Err(BddError::ForeignHandle),
        }
    }

    fn wrap(f: BCDDFunction) -> Bdd {
        Bdd(BddRepr::Oxidd(f))
    }

    /// The conjunction of `lits`, built bottom-up so that each step adds one
    /// node above the rest (a recursion one level deep). `lits` must be
    /// sorted by variable.
    fn conjunction(
        &self,
        lits: impl DoubleEndedIterator<Item = (u32, bool)> + Clone + Sync,
    ) -> Result<BCDDFunction, BddError> {
        self.run(&[], || {
            let mut acc = self.tt.clone();
            for (v, value) in lits.clone().rev() {
                let lit = &self.vars[v as usize];
                acc = if value {
                    lit.and(&acc)?
                } else {
                    lit.imp_strict(&acc)?
                };
            }
            Ok(acc)
        })
    }
}

impl Engine for OxiddManager {
    fn backend(&self) -> Backend {
        Backend::Oxidd
    }

    fn tt(&self) -> Bdd {
        Self::wrap(self.tt.clone())
    }

    fn ff(&self) -> Bdd {
        Self::wrap(self.ff.clone())
    }

    fn literal(&self, var: u32, value: bool) -> Result<Bdd, BddError> {
        let lit = &self.vars[var as usize];
        if value {
            Ok(Self::wrap(lit.clone()))
        } else {
            self.run(&[], || lit.not()).map(Self::wrap)
        }
    }

    fn cube(&self, lits: &[(u32, bool)]) -> Result<Bdd, BddError> {
        self.conjunction(lits.iter().copied()).map(Self::wrap)
    }

    fn var_set(&self, vars: &[u32]) -> Result<VarSetRepr, BddError> {
        self.conjunction(vars.iter().map(|&v| (v, true)))
            .map(VarSetRepr::Oxidd)
    }

    fn substitution(&self, pairs: &[(u32, Bdd)]) -> Result<SubstitutionRepr, BddError> {
        let replacements = pairs
            .iter()
            .map(|(_, r)| self.func(r).cloned())
            .collect::<Result<Vec<_>, _>>()?;
        let vars = pairs.iter().map(|&(v, _)| v).collect::<Vec<_>>();
        let top = replacements
            .iter()
            .map(top_level)
            .chain(vars.iter().copied())
            .min()
            .unwrap_or(LevelNo::MAX);
        Ok(SubstitutionRepr::Oxidd {
            subst: Subst::new(vars, replacements),
            owner: self.mref.clone(),
            top,
        })
    }

    fn not(&self, f: &Bdd) -> Result<Bdd, BddError> {
        let f = self.func(f)?;
        // Constant time: complemented edges.
        self.run(&[], || f.not()).map(Self::wrap)
    }

    fn apply(&self, op: BinOp, f: &Bdd, g: &Bdd) -> Result<Bdd, BddError> {
        let (f, g) = (self.func(f)?, self.func(g)?);
        self.run(&[f, g], || match op {
            BinOp::And => f.and(g),
            BinOp::Or => f.or(g),
            BinOp::Xor => f.xor(g),
            BinOp::Iff => f.equiv(g),
            BinOp::Imp => f.imp(g),
            // OxiDD's strict implication `g < f` is `¬g ∧ f`.
            BinOp::Diff => g.imp_strict(f),
        })
        .map(Self::wrap)
    }

    fn ite(&self, f: &Bdd, g: &Bdd, h: &Bdd) -> Result<Bdd, BddError> {
        let (f, g, h) = (self.func(f)?, self.func(g)?, self.func(h)?);
        self.run(&[f, g, h], || f.ite(g, h)).map(Self::wrap)
    }

    fn exists(&self, f: &Bdd, vars: &VarSet) -> Result<Bdd, BddError> {
        let (f, cube) = (self.func(f)?, self.cube(vars)?);
        self.run(&[f, cube], || f.exists(cube)).map(Self::wrap)
    }

    #[cfg(test)]
    fn forall(&self, f: &Bdd, vars: &VarSet) -> Result<Bdd, BddError> {
        let (f, cube) = (self.func(f)?, self.cube(vars)?);
        self.run(&[f, cube], || f.forall(cube)).map(Self::wrap)
    }

    fn and_exists(&self, f: &Bdd, g: &Bdd, vars: &VarSet) -> Result<Bdd, BddError> {
        let (f, g, cube) = (self.func(f)?, self.func(g)?, self.cube(vars)?);
        self.run(&[f, g, cube], || {
            f.apply_exists(BooleanOperator::And, g, cube)
        })
        .map(Self::wrap)
    }

    fn substitute(&self, f: &Bdd, subst: &SubstitutionInner) -> Result<Bdd, BddError> {
        let f = self.func(f)?;
        match &subst.repr {
            SubstitutionRepr::Oxidd { subst, owner, top } if *owner == self.mref => {
                // The recursion runs over `f` and, in its `ite`s, over the
                // replacements.
                let top = top_level(f).min(*top);
                self.run_from(top, || f.substitute(subst)).map(Self::wrap)
            }
            _ => Err(BddError::ForeignHandle),
        }
    }

    #[cfg(test)]
    fn restrict(&self, f: &Bdd, lits: &[(u32, bool)]) -> Result<Bdd, BddError> {
        let f = self.func(f)?;
        let cube = self.conjunction(lits.iter().copied())?;
        self.run(&[f, &cube], || f.restrict(&cube)).map(Self::wrap)
    }

    fn sat_count_all(&self, f: &Bdd) -> Result<BigUint, BddError> {
        let f = self.func(f)?;
        let n = self.vars.len() as u32;
        self.run(&[f], || {
            let mut cache: SatCountCache<BigUint, BuildHasherDefault<FxHasher>> =
                SatCountCache::default();
            Ok(f.sat_count(n, &mut cache))
        })
    }

    fn pick_least(&self, f: &Bdd) -> Result<Option<Vec<Option<bool>>>, BddError> {
        let f = self.func(f)?;
        // Taking the else-branch whenever it is satisfiable yields the least
        // assignment in the order where variable 0 is most significant.
        let cube = f.pick_cube(|_, _, _| false);
        Ok(cube.map(|cube| {
            cube.into_iter()
                .map(|b| match b {
                    OptBool::None => None,
                    OptBool::False => Some(false),
                    OptBool::True => Some(true),
                })
                .collect()
        }))
    }

    fn eval(&self, f: &Bdd, assignment: &dyn Fn(u32) -> bool) -> Result<bool, BddError> {
        let f = self.func(f)?;
        let n = self.vars.len() as u32;
        Ok(f.eval((0..n).map(|v| (v, assignment(v)))))
    }

    fn support(&self, f: &Bdd) -> Result<Vec<u32>, BddError> {
        let mut vars = Vec::new();
        visit_inner_nodes(self.func(f)?, |var| vars.push(var));
        vars.sort_unstable();
        vars.dedup();
        Ok(vars)
    }

    fn live_nodes(&self) -> Option<usize> {
        Some(
            self.mref
                .with_manager_shared(|manager| manager.num_inner_nodes()),
        )
    }

    #[cfg(test)]
    fn gc_count(&self) -> Option<u64> {
        Some(self.mref.with_manager_shared(|manager| manager.gc_count()))
    }

    fn collect_garbage(&self) -> usize {
        // The exclusive lock waits for a collection running in the background
        // to finish, so that ours really runs.
        self.mref.with_manager_exclusive(|manager| manager.gc())
    }
}

/// The address of an OxiDD manager, as its identity.
fn manager_address<M>(manager: &M) -> usize {
    std::ptr::from_ref(manager) as usize
}

/// The level of `f`'s root; `LevelNo::MAX` for a constant.
fn top_level(f: &BCDDFunction) -> LevelNo {
    f.with_manager_shared(|manager, root| manager.get_node(root).level())
}

/// Call `visit` with the variable of every inner node of `f`, once per node;
/// iterative, so that no diagram is too deep for the caller's stack. Returns
/// the number of nodes, the terminal included.
/// Whether `f` has at most `limit` nodes; stops counting past it.
pub(super) fn at_most_nodes(f: &BCDDFunction, limit: usize) -> bool {
    f.with_manager_shared(|manager, root| {
        let mut seen = FxHashSet::default();
        let mut stack = vec![root];
        while let Some(e) = stack.pop() {
            if !seen.insert(e.node_id()) {
                continue;
            }
            if seen.len() > limit {
                return false;
            }
            if let Node::Inner(node) = manager.get_node(e) {
                stack.extend(node.children());
            }
        }
        true
    })
}

pub(super) fn visit_inner_nodes(f: &BCDDFunction, mut visit: impl FnMut(u32)) -> usize {
    f.with_manager_shared(|manager, root| {
        let mut seen = FxHashSet::default();
        let mut stack = vec![root];
        while let Some(e) = stack.pop() {
            if !seen.insert(e.node_id()) {
                continue;
            }
            if let Node::Inner(node) = manager.get_node(e) {
                visit(manager.level_to_var(node.level()));
                stack.extend(node.children());
            }
        }
        seen.len()
    })
}
