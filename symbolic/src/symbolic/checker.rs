//! The symbolic checker: encodes a network once per state space, computes
//! its reachable set, and checks formulas as fixpoints inside it.

use super::eval::{holds_initially, sat};
use super::options::{Reachability, SymbolicOptions, Tuning};
use super::reach::{Forward, Reach, Search};
use super::witness::{with_query_faults, Extractor};
use super::work::{work_error, Fail, Work};
use crate::bdd::BddOptions;
use crate::check::space::{SpaceCache, SpaceKey};
use crate::check::{
    valuation_of, CheckError, Checker, Limit, Options, StateSpace, Stats, Synthesis, TraceKind,
    Verdict,
};
use crate::ctl::{Formula, ValueQuery};
use crate::encode::expr::Evaluator;
use crate::encode::{Encoding, Layout};
use crate::model::{Network, Valuation};
use crate::relation::{build_relation, Relation, StateSet};
use num_bigint::BigUint;
use std::collections::HashMap;
use std::rc::Rc;
use std::sync::Arc;

/// A trace attached to a verdict.
pub(super) type Evidence = (TraceKind, crate::semantics::Trace);

/// What a check must produce besides whether the formula holds initially.
#[derive(Clone, Copy, PartialEq, Eq)]
pub(super) enum Want {
    /// The satisfaction set (for counting).
    Set,
    /// Nothing more.
    Holds,
    /// The trace of the verdict.
    Trace,
    /// A witness from the initial states that satisfy the formula (with
    /// parameters, some valuations may not); the answer is then whether
    /// any initial state does.
    Reaching,
}

/// One encoding of the network with its reachable set.
pub(super) struct Encoded {
    /// The network this space explores: the checker's, or its reduction
    /// under [`Options::active_clocks`].
    pub net: Rc<Network>,
    pub enc: Encoding,
    pub rel: Relation,
    /// `None` until computed.
    pub reach: Option<Reach>,
    /// Forward layers computed by goal-directed checks before the
    /// reachable set is known, continued by later ones and by the
    /// reachable set's search.
    pub forward: Option<Forward>,
    /// Breadth-first layers for the traces of goal-directed checks whose
    /// forward layers are closed under time passing.
    pub trace_layers: Option<Forward>,
    /// Satisfaction sets of formulas checked so far (shared subformulas are
    /// evaluated once), for the fairness setting they were computed in.
    pub memo: HashMap<Formula, StateSet>,
    /// The searches of parameter synthesis so far (see `synthesis.rs`).
    pub synthesis: super::synthesis::SynthesisCache,
}

/// Figures about one encoding of a network ([`SymbolicChecker::diagnostics`]).
#[derive(Clone, Debug, Default, PartialEq, Eq)]
#[non_exhaustive]
pub struct Diagnostics {
    /// The blocks of BDD variables from the top of the order down, by name:
    /// a variable or clock (`id`, `P(1).x`) or a process's location
    /// (`P(1)@location`).
    pub variable_order: Vec<String>,
    /// BDD variables per copy of the state (current and next interleaved
    /// make twice as many).
    pub state_bits: u32,
    /// Transition partitions, the tick included.
    pub partitions: usize,
    /// Live BDD nodes now, where the backend counts them.
    pub live_nodes: Option<usize>,
    /// Breadth-first layers of the last question's reachable set (its depth
    /// from the initial state, plus one): `None` until that set is computed
    /// (ask [`Checker::reachable_states`] first for the model's own), 0 when
    /// a strategy without layers computed it.
    pub reachability_layers: Option<usize>,
}

/// The symbolic (BDD) model checker; see [the module docs](crate::symbolic)
/// for how it works and `fixpoint.rs` for one function per operator, its
/// recurrence in its doc.
///
/// **Clock caps.** Each query is checked with its own caps,
/// [`Formula::clock_caps`]: the model's (largest compared constant + 1),
/// raised for that query's constants only; a question without a query
/// ([`Checker::reachable_states`]) uses the model's own. So every verdict
/// and count is the same whatever was asked before. Other caps mean
/// another encoding of the network; the last few encodings (with their
/// reachable sets and the satisfaction sets computed in them) are kept,
/// so asking again on the same caps costs nothing more. With a node
/// limit ([`Limits::max_nodes`](crate::check::Limits::max_nodes)) only one is kept, so that the limit
/// bounds the checker's BDDs as a whole.
pub struct SymbolicChecker {
    pub(super) net: Arc<Network>,
    pub(super) options: Options,
    pub(super) symbolic: SymbolicOptions,
    /// The space of the last question (the model's own before any).
    current: SpaceKey,
    /// The encodings, by space, most recently used kept.
    models: SpaceCache<Encoded>,
    /// Figures of the work done outside checks (encoding, reachability)
    /// since the last verdict, added to the next verdict's stats.
    pending: Stats,
    /// Without [`Limits::max_nodes`](crate::check::Limits::max_nodes): the
    /// memory each encoding's BDD nodes may take, in bytes (a share of the
    /// machine's, see `machine.rs`), `None` where it is unknown.
    memory_limit: Option<u64>,
}

/// How many encodings a checker without a node limit keeps: the model's
/// own, and those of a few queries with larger clock constants (a
/// vacuity check asks variants of one query, whose caps can differ).
const KEPT_MODELS: usize = 3;

impl SymbolicChecker {
    /// A checker with default options. The network is shared (an
    /// [`Arc<Network>`]), taken (a [`Network`]) or cloned (a `&Network`).
    pub fn new(net: impl Into<Arc<Network>>) -> Result<Self, CheckError> {
        Self::with_options(net, Options::default(), SymbolicOptions::default())
    }

    /// A checker with the given options; encodes the network.
    pub fn with_options(
        net: impl Into<Arc<Network>>,
        options: Options,
        symbolic: SymbolicOptions,
    ) -> Result<Self, CheckError> {
        let kept = if options.limits.max_nodes.is_some() {
            1
        } else {
            KEPT_MODELS
        };
        let net = net.into();
        let current = SpaceKey::model(&net, &options);
        // The kept encodings share the memory budget.
        let memory_limit = match options.limits.max_nodes {
            Some(_) => None,
            None => super::machine::memory_budget().map(|b| b / kept as u64),
        };
        let mut c = SymbolicChecker {
            net,
            options,
            symbolic,
            current: current.clone(),
            models: SpaceCache::new(kept),
            pending: Stats::default(),
            memory_limit,
        };
        let work = Work::new(&c.options);
        let made = c.ensure_model(&current).map(|_| ());
        c.in_memory_terms(made)?;
        c.pending = Stats {
            seconds: work.start.elapsed().as_secs_f64(),
            iterations: work.iterations,
            peak_nodes: work.peak_nodes,
            direction: None,
            cached: false,
        };
        Ok(c)
    }

    /// The clock caps of the last question (largest value of each clock):
    /// the model's own before any, and after a check those of its query
    /// ([`Formula::clock_caps`]), with which its trace replays.
    pub fn caps(&self) -> &[i64] {
        &self.current.caps
    }

    /// The encoding of the last question, if it is still kept.
    fn current_model(&self) -> Option<&Encoded> {
        self.models.get(&self.current)
    }

    /// Figures about the encoding of the last question (the model's own
    /// before any), for tuning and benchmarks.
    pub fn diagnostics(&self) -> Diagnostics {
        let Some(m) = self.current_model() else {
            return Diagnostics::default();
        };
        Diagnostics {
            variable_order: m.enc.layout.slots.iter().map(|s| s.name.clone()).collect(),
            state_bits: m.enc.layout.bits,
            partitions: m.rel.partitions.len(),
            live_nodes: m.enc.manager.live_nodes(),
            reachability_layers: m.reach.as_ref().map(|r| r.layers.len()),
        }
    }

    /// The BDD manager's options for an encoding of `state_bits` bits per
    /// state: the tuning's, each one left unset chosen from the encoding
    /// and the machine; the node budget [`Limits::max_nodes`](crate::check::Limits::max_nodes), or as many
    /// nodes as fit in the memory limit.
    fn bdd_options(&self, state_bits: u32) -> BddOptions {
        let tuning = &self.symbolic.tuning;
        let cache = tuning
            .cache_capacity
            .unwrap_or_else(|| Tuning::chosen_cache_capacity(state_bits));
        let threads = tuning
            .threads
            .unwrap_or_else(|| Tuning::chosen_threads(state_bits, super::machine::cores()));
        let mut o = BddOptions::default()
            .with_backend(self.symbolic.backend)
            .with_cache_capacity(cache)
            .with_threads(threads);
        if let Some(n) = self.options.limits.max_nodes {
            o = o.with_node_capacity(n);
        } else if let Some(n) = self.memory_nodes() {
            o = o.with_node_capacity(n);
        }
        o
    }

    /// The node budget the memory limit gives, if there is one.
    fn memory_nodes(&self) -> Option<usize> {
        let bytes = self.memory_limit?;
        let nodes = bytes / self.symbolic.backend.bytes_per_node();
        Some(usize::try_from(nodes).unwrap_or(usize::MAX))
    }

    /// `r` with a node limit that the memory limit set reported as that
    /// ("memory limit: 3.7 GiB of BDD nodes").
    fn in_memory_terms<T>(&self, r: Result<T, CheckError>) -> Result<T, CheckError> {
        match (r, self.memory_limit, self.memory_nodes()) {
            (
                Err(CheckError::Limit {
                    limit: Limit::Nodes(n),
                    progress,
                }),
                Some(bytes),
                Some(budget),
            ) if n == budget.min(BddOptions::MAX_NODE_CAPACITY) => Err(CheckError::Limit {
                limit: Limit::Memory(bytes),
                progress,
            }),
            (r, _, _) => r,
        }
    }

    /// The encoding for `key`, made if it is not kept; `key` becomes the
    /// current space.
    pub(super) fn ensure_model(&mut self, key: &SpaceKey) -> Result<&mut Encoded, CheckError> {
        self.current = key.clone();
        if self.models.get(key).is_none() {
            if self.options.limits.max_nodes.is_some() {
                // Free the kept encodings first: the limit is on all of them.
                self.models.shrink_to(0);
            }
            let model = self.encode(key)?;
            self.models.insert(key.clone(), model);
        }
        self.models
            .get_mut(key)
            .ok_or_else(|| CheckError::Internal("no model after encoding".into()))
    }

    /// A new encoding of the network with `key`'s clock caps.
    fn encode(&self, key: &SpaceKey) -> Result<Encoded, CheckError> {
        let net = Rc::new(key.network(&self.net));
        let layout = Layout::new(&net, &key.caps, &self.symbolic.order);
        let opts = self.bdd_options(layout.bits);
        let manager = crate::bdd::Manager::new(2 * layout.bits, &opts).map_err(|e| match e {
            crate::bdd::BddError::OutOfNodes { limit } => CheckError::Limit {
                limit: crate::check::Limit::Nodes(limit),
                progress: "(creating the BDD manager)".into(),
            },
            crate::bdd::BddError::NoWorkerThread(why) => CheckError::Limit {
                limit: Limit::Memory(self.memory_limit.unwrap_or(0)),
                progress: format!("(creating the BDD manager: {why})"),
            },
            e => CheckError::Internal(format!("cannot create the BDD manager: {e}")),
        })?;
        let built = (|| -> Result<Encoded, Fail> {
            let enc = Encoding::new(manager, layout)?;
            let rel = build_relation(&net, &enc)?;
            Ok(Encoded {
                enc,
                rel,
                net: net.clone(),
                reach: None,
                forward: None,
                trace_layers: None,
                memo: HashMap::new(),
                synthesis: Default::default(),
            })
        })();
        built.map_err(|f| match f {
            Fail::Bdd(crate::bdd::BddError::OutOfNodes { limit }) => CheckError::Limit {
                limit: crate::check::Limit::Nodes(limit),
                progress: "(encoding the transition relation)".into(),
            },
            Fail::Bdd(crate::bdd::BddError::Stopped(limit)) => CheckError::Limit {
                limit,
                progress: "(encoding the transition relation)".into(),
            },
            Fail::Bdd(e) => CheckError::Internal(format!("BDD operation failed: {e}")),
            Fail::Encode(e) => e.into(),
            Fail::Check(e) => e,
            Fail::QueryFault { .. } => {
                CheckError::Internal("a query was evaluated while encoding".into())
            }
        })
    }

    /// Encodes `key`'s space (if needed) and computes its reachable set
    /// (if needed).
    pub(super) fn ensure_reach(
        &mut self,
        key: &SpaceKey,
        work: &mut Work,
    ) -> Result<(), CheckError> {
        let time_div = self.options.time_divergence;
        let mut symbolic = self.symbolic.clone();
        let model = self.ensure_model(key)?;
        if model.reach.is_some() {
            return Ok(());
        }
        let strategy = symbolic
            .tuning
            .reachability
            .unwrap_or_else(|| Reachability::chosen_for(&model.net, &key.caps));
        symbolic.tuning.reachability = Some(strategy);
        let net = model.net.clone();
        let net: &Network = &net;
        let m = &model.enc.manager;
        let init = StateSet::from_bdd(model.rel.initial.clone());
        let search = Search {
            net,
            caps: &key.caps,
            enc: &model.enc,
            rel: &model.rel,
            time_divergence: time_div,
            options: &symbolic,
        };
        let r = search.reachable_from(init, model.forward.take(), work);
        match r {
            Ok(reach) => {
                model.reach = Some(reach);
                model.trace_layers = None;
                Ok(())
            }
            Err(f) => Err(work.error(m, f)),
        }
    }

    pub(super) fn finish_stats(&mut self, work: &Work) -> Stats {
        let pending = std::mem::take(&mut self.pending);
        Stats {
            seconds: pending.seconds + work.start.elapsed().as_secs_f64(),
            iterations: pending.iterations + work.iterations,
            peak_nodes: pending.peak_nodes.max(work.peak_nodes),
            direction: work.direction,
            // Nothing iterated since the last verdict: every set this
            // answer needed was kept from earlier questions.
            cached: pending.iterations == 0 && work.iterations == 0,
        }
    }

    /// Whether `f` holds initially on `f`'s space `key`, with a trace
    /// (`Want::Trace`) or with its satisfaction set (`Want::Set`).
    pub(super) fn run_check(
        &mut self,
        key: &SpaceKey,
        f: &Formula,
        work: &mut Work,
        want: Want,
    ) -> Result<(Option<StateSet>, bool, Option<Evidence>), CheckError> {
        let want_trace = matches!(want, Want::Trace | Want::Reaching);
        if let Some((holds, trace)) = self.goal_directed(key, f, work, want)? {
            return Ok((None, holds, trace));
        }
        self.ensure_reach(key, work)?;
        let caps = &key.caps;
        let how = self.symbolic.tuning.pre_image;
        let model = self.ensure_model(key)?;
        let net = model.net.clone();
        let net: &Network = &net;
        let Some(reach) = model.reach.as_ref() else {
            return Err(CheckError::Internal("no reachable set".into()));
        };
        if let Some(fault) = &reach.fault {
            return Err(CheckError::Fault(fault.clone()));
        }
        let m = &model.enc.manager;
        let mut fx = reach.fixpoints(m, &model.rel, how, work);
        let ev = Evaluator {
            net,
            enc: &model.enc,
        };
        let result = (|| -> Result<_, Fail> {
            let init = StateSet::from_bdd(model.rel.initial.clone());
            // The shortcuts of `holds_initially` assume one initial state;
            // a parametric network has one per valuation, and a process may
            // have several initial locations.
            let one_start = net.initial_state_count() == 1;
            let (sat, holds) = if matches!(want, Want::Holds | Want::Trace) && one_start {
                let holds = holds_initially(&mut fx, &ev, &mut model.memo, f, &init)?;
                (None, holds)
            } else {
                let sat = sat(&mut fx, &ev, &mut model.memo, f)?;
                let holds = init.is_subset(m, &sat)?;
                (Some(sat), holds)
            };
            let (holds, trace) = if want_trace {
                let (holds, initial) = match &sat {
                    Some(sat) if want == Want::Reaching => {
                        let from = init.intersect(m, sat)?;
                        (!from.is_empty(), from)
                    }
                    // A counterexample starts where the query fails.
                    Some(sat) if !holds => (holds, init.minus(m, sat)?),
                    _ => (holds, init),
                };
                let mut ex = Extractor {
                    net,
                    caps,
                    enc: &model.enc,
                    fx: &mut fx,
                    initial,
                };
                let trace = if holds || want != Want::Reaching {
                    ex.trace_for(f, holds, &ev, &mut model.memo)?
                } else {
                    None
                };
                (holds, trace)
            } else {
                (holds, None)
            };
            Ok((sat, holds, trace))
        })();
        with_query_faults(net, &model.enc, &mut fx, result).map_err(|e| work_error(m, e))
    }
}

impl Checker for SymbolicChecker {
    fn network(&self) -> &Network {
        &self.net
    }

    fn check_formula(&mut self, text: &str, f: &Formula) -> Result<Verdict, CheckError> {
        let key = SpaceKey::query(&self.net, f, &self.options);
        let r = self.verdict(&key, text, f);
        self.in_memory_terms(key.lift_fault(&self.net, r))
    }

    fn check_value(&mut self, text: &str, q: &ValueQuery) -> Result<Verdict, CheckError> {
        let key = SpaceKey::value(&self.net, q, &self.options);
        let r = self.values(&key, text, q);
        self.in_memory_terms(key.lift_fault(&self.net, r))
    }

    fn holds_formula(&mut self, _text: &str, f: &Formula) -> Result<bool, CheckError> {
        let mut work = Work::new(&self.options);
        let key = SpaceKey::query(&self.net, f, &self.options);
        let r = self.run_check(&key, f, &mut work, Want::Holds);
        let (_, holds, _) = self.in_memory_terms(key.lift_fault(&self.net, r))?;
        // As a verdict would, it takes the figures of the work before it.
        let _ = self.finish_stats(&work);
        Ok(holds)
    }

    fn count_satisfying(&mut self, f: &Formula) -> Result<BigUint, CheckError> {
        let mut work = Work::new(&self.options);
        let key = SpaceKey::query(&self.net, f, &self.options);
        let r = self.run_check(&key, f, &mut work, Want::Set);
        let (s, _, _) = self.in_memory_terms(key.lift_fault(&self.net, r))?;
        let s = s.ok_or_else(|| CheckError::Internal("no satisfaction set".into()))?;
        let model = self.model(&key)?;
        model
            .enc
            .manager
            .sat_count(s.bdd(), &model.enc.current)
            .map_err(|e| CheckError::Internal(e.to_string()))
    }

    fn reachable_states(&mut self) -> Result<BigUint, CheckError> {
        let key = SpaceKey::full(&self.net);
        self.count_space(&key)
    }

    fn explored_states(&mut self) -> Result<(BigUint, StateSpace), CheckError> {
        let key = SpaceKey::model(&self.net, &self.options);
        Ok((self.count_space(&key)?, key.space()))
    }

    fn known_explored_states(&mut self) -> Result<Option<(BigUint, StateSpace)>, CheckError> {
        let key = SpaceKey::model(&self.net, &self.options);
        if self.models.get(&key).is_none_or(|m| m.reach.is_none()) {
            return Ok(None);
        }
        self.explored_states().map(Some)
    }

    /// The parameters are state variables no transition writes, so a group
    /// of valuations is searched at once from their initial states: one
    /// forward search that does not expand the states where a transition
    /// faults gives the valuations with a model error, and `f` is read off
    /// the other valuations' reachable states. The valuations are split
    /// into groups as [`Tuning::synthesis`] says, or as measured on the
    /// network (see [`SynthesisSplit`](super::SynthesisSplit)); the
    /// searches are kept for later syntheses on the same space.
    fn synthesize_formula(&mut self, text: &str, f: &Formula) -> Result<Synthesis, CheckError> {
        let key = SpaceKey::query(&self.net, f, &self.options);
        let r = self.synthesis(&key, text, f);
        self.in_memory_terms(key.lift_fault(&self.net, r))
    }

    fn check_valuation_formula(
        &mut self,
        text: &str,
        f: &Formula,
        v: &Valuation,
    ) -> Result<Verdict, CheckError> {
        valuation_of(&self.net, v)?;
        let mut work = Work::new(&self.options);
        let key = SpaceKey::query(&self.net, f, &self.options);
        let r = self.check_from(&key, f, &mut work, std::slice::from_ref(v), true);
        let (_, holds, reachable_states, trace) =
            self.in_memory_terms(key.lift_fault(&self.net, r))?;
        let stats = self.finish_stats(&work);
        self.verdict_of(&key, text, holds, reachable_states, trace, stats)
    }
}

impl SymbolicChecker {
    /// [`Checker::check_formula`] on the space `key`, its trace lifted to
    /// the full space (a model error's run is lifted by the caller).
    pub(super) fn verdict(
        &mut self,
        key: &SpaceKey,
        text: &str,
        f: &Formula,
    ) -> Result<Verdict, CheckError> {
        let mut work = Work::new(&self.options);
        // Without goal-directed checks every verdict counts its space.
        if !self.options.goal_directed {
            self.ensure_reach(key, &mut work)?;
        }
        let (_, holds, trace) = self.run_check(key, f, &mut work, Want::Trace)?;
        // A goal-directed answer counts the space only if its forward
        // layers closed (or the set was known): 0 says "not counted".
        let known = self.model(key)?.reach.is_some();
        let reachable_states = if known {
            self.reachable_count(key)?
        } else {
            BigUint::default()
        };
        let stats = self.finish_stats(&work);
        self.verdict_of(key, text, holds, reachable_states, trace, stats)
    }

    /// The verdict of a check on `key`'s space, its trace lifted to the
    /// full space.
    pub(super) fn verdict_of(
        &self,
        key: &SpaceKey,
        text: &str,
        holds: bool,
        reachable_states: BigUint,
        trace: Option<Evidence>,
        stats: Stats,
    ) -> Result<Verdict, CheckError> {
        let trace = match trace {
            Some((kind, t)) => Some((kind, key.lift(&self.net, t)?)),
            None => None,
        };
        let mut v = Verdict::new(&self.net, text, holds, reachable_states, trace, stats);
        v.space = key.space();
        Ok(v)
    }

    /// The encoding of `key`, which must be kept.
    pub(super) fn model(&self, key: &SpaceKey) -> Result<&Encoded, CheckError> {
        self.models
            .get(key)
            .ok_or_else(|| CheckError::Internal("no model".into()))
    }

    /// The number of states reachable in `key`'s space, computed if needed
    /// (its work added to the next verdict's figures).
    fn count_space(&mut self, key: &SpaceKey) -> Result<BigUint, CheckError> {
        let mut work = Work::new(&self.options);
        let r = self.ensure_reach(key, &mut work);
        self.pending.seconds += work.start.elapsed().as_secs_f64();
        self.pending.iterations += work.iterations;
        self.pending.peak_nodes = self.pending.peak_nodes.max(work.peak_nodes);
        self.in_memory_terms(key.lift_fault(&self.net, r))?;
        let n = self.reachable_count(key);
        key.lift_fault(&self.net, n)
    }

    /// The number of states reachable in `key`'s space (computed).
    pub(super) fn reachable_count(&self, key: &SpaceKey) -> Result<BigUint, CheckError> {
        let model = self.model(key)?;
        let reach = model
            .reach
            .as_ref()
            .ok_or_else(|| CheckError::Internal("no reachable set".into()))?;
        if let Some(f) = &reach.fault {
            return Err(CheckError::Fault(f.clone()));
        }
        if let Some(n) = reach.count.get() {
            return Ok(n.clone());
        }
        let n = model
            .enc
            .manager
            .sat_count(reach.all.bdd(), &model.enc.current)
            .map_err(|e| CheckError::Internal(e.to_string()))?;
        Ok(reach.count.get_or_init(|| n).clone())
    }
}
