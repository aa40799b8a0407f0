//! The explicit-state checker: the reference oracle. It enumerates the
//! reachable states one by one on the [`semantics`](crate::semantics) and
//! decides CTL by labelling them, so its answers follow the rules as
//! directly as possible; the symbolic checker must agree with it on every
//! query. Comfortable up to a few million states.
//!
//! **How a check runs.** The reachable graph is built breadth-first
//! (states packed and interned; [`Limits::max_states`](crate::check::Limits::max_states), `timeout` and
//! `cancel` end the search with [`CheckError::Limit`]). A model fault in a
//! reachable state ends it with [`CheckError::Fault`] for the fault at the
//! fewest transitions from the initial state, with a shortest trace to the
//! state where it happens. Then each subformula is labelled once, bottom
//! up (see `label.rs` for one function per operator and its fixpoint), and
//! the outermost operator gets a shortest witness or counterexample
//! (`witness.rs`). Every trace is replayed on the semantics before it is
//! returned; one that does not replay is a [`CheckError::Internal`].
//!
//! **Clock caps.** Each query is checked on the graph built with its own
//! caps, [`Formula::clock_caps`]: each clock capped at its largest
//! constant compared in the model or in that query + 1. A question without
//! a query ([`Checker::reachable_states`], [`ExplicitChecker::reachable_edges`],
//! …) uses the model's own caps. So a verdict's `reachable_states`, like
//! every other answer, is the same whatever was asked before (a query with
//! a larger clock constant than the model's counts the states of a finer
//! graph, the same on every asking). The last few graphs are kept, so
//! asking again on the same caps explores nothing; with a state limit
//! ([`Limits::max_states`](crate::check::Limits::max_states)) only one is kept, so that the limit bounds
//! the checker's memory as a whole.
//!
//! **Parameters.** On a network with parameters the checker is a sweep: one
//! checker per valuation, each on the network with the parameters fixed
//! ([`Network::with_valuation`]). A query holds when it holds for every
//! valuation (the counterexample is the first failing valuation's), counts
//! are sums, and [`Checker::synthesize`] lists the valuations where it holds.
//!
//! ```
//! use clocksmith_symbolic::check::Checker;
//! use clocksmith_symbolic::ctl::Formula;
//! use clocksmith_symbolic::explicit::ExplicitChecker;
//! use clocksmith_symbolic::model::{Expr, NetworkBuilder};
//!
//! let mut b = NetworkBuilder::new();
//! let p = b.automaton("P");
//! p.location("A").initial();
//! p.location("B");
//! p.edge("A", "B");
//! let net = b.build().unwrap();
//! let at_b = Formula::Atom(Expr::At {
//!     process: net.process_ids().next().unwrap(),
//!     location: net.processes()[0].location_named("B").unwrap(),
//! });
//!
//! let mut checker = ExplicitChecker::new(&net).unwrap();
//! let v = checker.check_formula("E<> P.B", &Formula::Ef(Box::new(at_b))).unwrap();
//! assert!(v.holds());
//! assert_eq!(v.reachable_states, 2u32.into());
//! let (_, witness) = v.trace.unwrap();
//! assert_eq!(witness.steps.len(), 1);
//! ```

mod bits;
mod graph;
mod label;
mod scc;
mod store;
mod value;
mod witness;

use crate::check::space::{SpaceCache, SpaceKey};
use crate::check::{
    valuation_of, CheckError, Checker, Options, StateSpace, Stats, Synthesis, Verdict,
};
use crate::ctl::{Formula, QueryError, ValueQuery};
use crate::model::{ModelError, Network, Valuation};
use crate::semantics::Semantics;
use graph::{Budget, Graph};
use label::Labeller;
use num_bigint::BigUint;
use std::sync::Arc;
use std::time::Instant;

/// How many graphs a checker without a state limit keeps: the model's own
/// and those of a few queries with larger clock constants.
const KEPT_GRAPHS: usize = 3;

/// The explicit-state checker; see the [module docs](self).
#[derive(Debug)]
pub struct ExplicitChecker {
    net: Arc<Network>,
    options: Options,
    /// The space of the last question (the model's own before any).
    current: SpaceKey,
    /// The graphs built, by space, with the network each explores (the
    /// reduced one under [`Options::active_clocks`]), most recently used
    /// kept; or the model fault met building one.
    graphs: SpaceCache<Result<(Network, Graph), CheckError>>,
    /// With parameters: one checker per valuation, in lexicographic order
    /// (this checker then only delegates).
    sweep: Vec<(Valuation, ExplicitChecker)>,
}

impl ExplicitChecker {
    /// A checker for `net` with default options. Nothing is explored until
    /// the first question (so a model fault or a work limit shows up as the
    /// error of that call).
    /// The network is shared (an [`Arc<Network>`]), taken (a [`Network`])
    /// or cloned (a `&Network`).
    pub fn new(net: impl Into<Arc<Network>>) -> Result<Self, CheckError> {
        Self::with_options(net, Options::default())
    }

    /// A checker for `net` with `options`. Time divergence applies to every
    /// query; `max_states` to the graph; `timeout` and `cancel` to each call
    /// separately (exploration included).
    pub fn with_options(
        net: impl Into<Arc<Network>>,
        options: Options,
    ) -> Result<Self, CheckError> {
        let net: Arc<Network> = net.into();
        let mut sweep = Vec::new();
        if !net.parameters().is_empty() {
            for v in net.valuations() {
                let fixed = net.with_valuation(&v).map_err(CheckError::Valuation)?;
                sweep.push((v, ExplicitChecker::with_options(fixed, options.clone())?));
            }
        }
        let kept = if options.limits.max_states.is_some() {
            1
        } else {
            KEPT_GRAPHS
        };
        Ok(ExplicitChecker {
            current: SpaceKey::model(&net, &options),
            net,
            options,
            graphs: SpaceCache::new(kept),
            sweep,
        })
    }

    /// The checker of valuation `v` (this one without parameters).
    fn instance(&mut self, v: &Valuation) -> Result<&mut ExplicitChecker, CheckError> {
        valuation_of(&self.net, v)?;
        if self.sweep.is_empty() {
            return Ok(self);
        }
        let i = self
            .sweep
            .binary_search_by(|(w, _)| w.cmp(v))
            .map_err(|_| CheckError::Internal("explicit sweep: valuation missing".into()))?;
        Ok(&mut self.sweep[i].1)
    }

    /// `ask` of every valuation's checker, with its valuation. A model
    /// error in any valuation is the answer, reported for the one closest to
    /// its initial state (the first such valuation on a tie), as the
    /// symbolic checker, which searches all valuations at once, reports it.
    fn each<T>(
        &mut self,
        mut ask: impl FnMut(&mut ExplicitChecker) -> Result<T, CheckError>,
    ) -> Result<Vec<(Valuation, T)>, CheckError> {
        let mut out = Vec::new();
        let mut fault: Option<CheckError> = None;
        for (v, c) in &mut self.sweep {
            match ask(c) {
                Ok(t) => out.push((v.clone(), t)),
                Err(CheckError::Fault(r)) => {
                    let closer = match &fault {
                        Some(CheckError::Fault(f)) => r.trace.steps.len() < f.trace.steps.len(),
                        _ => true,
                    };
                    if closer {
                        fault = Some(CheckError::Fault(r));
                    }
                }
                Err(e) => return Err(e),
            }
        }
        if let Some((_, c)) = self.sweep.first() {
            self.current = c.current.clone();
        }
        fault.map_or(Ok(out), Err)
    }

    /// Sums `count` over the sweep.
    fn sum(
        &mut self,
        count: impl FnMut(&mut ExplicitChecker) -> Result<usize, CheckError>,
    ) -> Result<usize, CheckError> {
        Ok(self.each(count)?.into_iter().map(|(_, n)| n).sum())
    }

    /// The options.
    pub fn options(&self) -> &Options {
        &self.options
    }

    /// The clock caps of the last question, by clock: the model's own
    /// before any, and after a check those of its query
    /// ([`Formula::clock_caps`]); pass them to
    /// [`trace::replay`](crate::trace::replay) to replay that check's trace.
    pub fn caps(&self) -> &[i64] {
        &self.current.caps
    }

    /// The number of edges of the reachable graph of the full space
    /// (whatever [`Options::active_clocks`] says: distinct pairs of states
    /// joined by a transition, a time-lock's self-loop included).
    pub fn reachable_edges(&mut self) -> Result<usize, CheckError> {
        if !self.sweep.is_empty() {
            return self.sum(|c| c.reachable_edges());
        }
        let options = self.options.clone();
        let mut budget = Budget::new(&options);
        let key = SpaceKey::full(&self.net);
        Ok(self.graph(&key, &mut budget)?.1.edges())
    }

    /// The number of reachable time-locks of the full space: states without any successor
    /// (no action and no tick), which paths treat as looping on themselves.
    pub fn time_locked_states(&mut self) -> Result<usize, CheckError> {
        if !self.sweep.is_empty() {
            return self.sum(|c| c.time_locked_states());
        }
        let options = self.options.clone();
        let mut budget = Budget::new(&options);
        let key = SpaceKey::full(&self.net);
        Ok(self.graph(&key, &mut budget)?.1.timelock.count())
    }

    /// An error unless every atom of `f` names items of this network.
    fn check_belongs(&self, f: &Formula) -> Result<(), CheckError> {
        let sem = Semantics::new(&self.net);
        let mut stack = vec![f];
        while let Some(g) = stack.pop() {
            if let Formula::Atom(e) = g {
                if !sem.knows(e) {
                    return Err(CheckError::Query(QueryError::Resolve(
                        ModelError::UnknownName {
                            at: "query".into(),
                            kind: "name",
                            name: format!(
                                "{} (the formula was resolved against another network)",
                                e.display_ids()
                            ),
                        },
                    )));
                }
            }
            stack.extend(g.children());
        }
        Ok(())
    }

    /// The network and the graph of `key`'s space, building the graph if
    /// it is not kept; `key` becomes the current space.
    fn graph(
        &mut self,
        key: &SpaceKey,
        budget: &mut Budget,
    ) -> Result<(&Network, &Graph), CheckError> {
        self.current = key.clone();
        if self.graphs.get(key).is_none() {
            if self.options.limits.max_states.is_some() {
                // Free the kept graphs first: the limit is on all of them.
                self.graphs.shrink_to(0);
            }
            let net = key.network(&self.net);
            let built = Graph::build(&net, &key.caps, &self.options, budget);
            match key.lift_fault(&self.net, built) {
                Ok(g) => {
                    self.graphs.insert(key.clone(), Ok((net, g)));
                }
                // A model fault is the answer on this space for good; a
                // work limit is not kept (another call may have more).
                Err(e) => {
                    if matches!(e, CheckError::Fault(_)) {
                        self.graphs.insert(key.clone(), Err(e.clone()));
                    }
                    return Err(e);
                }
            }
        }
        match self.graphs.get_mut(key) {
            Some(Ok((net, g))) => Ok((net, g)),
            Some(Err(e)) => Err(e.clone()),
            None => Err(CheckError::Internal(
                "explicit checker: graph missing".into(),
            )),
        }
    }
}

impl Checker for ExplicitChecker {
    fn network(&self) -> &Network {
        &self.net
    }

    fn check_formula(&mut self, text: &str, f: &Formula) -> Result<Verdict, CheckError> {
        if !self.sweep.is_empty() {
            return self.check_sweep(text, f);
        }
        self.check_belongs(f)?;
        let key = SpaceKey::query(&self.net, f, &self.options);
        let r = self.verdict(&key, text, f);
        key.lift_fault(&self.net, r)
    }

    fn check_value(&mut self, text: &str, q: &ValueQuery) -> Result<Verdict, CheckError> {
        self.check_belongs(&q.condition_formula())?;
        for i in 0..q.exprs.len() {
            if let Some(f) = q.reaching(i, 0) {
                self.check_belongs(&f)?;
            }
        }
        if !self.sweep.is_empty() {
            return self.values_sweep(text, q);
        }
        let key = SpaceKey::value(&self.net, q, &self.options);
        let r = self.values(&key, text, q);
        key.lift_fault(&self.net, r)
    }

    fn count_satisfying(&mut self, f: &Formula) -> Result<BigUint, CheckError> {
        if !self.sweep.is_empty() {
            self.check_belongs(f)?;
            let counts = self.each(|c| c.count_satisfying(f))?;
            return Ok(counts.into_iter().map(|(_, n)| n).sum());
        }
        let options = self.options.clone();
        let mut budget = Budget::new(&options);
        self.check_belongs(f)?;
        let key = SpaceKey::query(&self.net, f, &self.options);
        let (net, graph) = self.graph(&key, &mut budget)?;
        let mut labeller = Labeller::new(net, graph, options.time_divergence, &mut budget);
        let r = labeller.label(f).map(|s| BigUint::from(s.count()));
        key.lift_fault(&self.net, r)
    }

    fn reachable_states(&mut self) -> Result<BigUint, CheckError> {
        if !self.sweep.is_empty() {
            let counts = self.each(|c| c.reachable_states())?;
            return Ok(counts.into_iter().map(|(_, n)| n).sum());
        }
        let options = self.options.clone();
        let mut budget = Budget::new(&options);
        let key = SpaceKey::full(&self.net);
        Ok(BigUint::from(self.graph(&key, &mut budget)?.1.len()))
    }

    fn explored_states(&mut self) -> Result<(BigUint, StateSpace), CheckError> {
        let key = SpaceKey::model(&self.net, &self.options);
        if !self.sweep.is_empty() {
            let counts = self.each(|c| c.explored_states())?;
            let n = counts.into_iter().map(|(_, (n, _))| n).sum();
            return Ok((n, key.space()));
        }
        let options = self.options.clone();
        let mut budget = Budget::new(&options);
        let n = BigUint::from(self.graph(&key, &mut budget)?.1.len());
        Ok((n, key.space()))
    }

    fn synthesize_formula(&mut self, text: &str, f: &Formula) -> Result<Synthesis, CheckError> {
        let start = Instant::now();
        self.check_belongs(f)?;
        let (mut holding, mut faulty) = (Vec::new(), Vec::new());
        let mut iterations = 0;
        if self.sweep.is_empty() {
            match self.check_formula(text, f) {
                Ok(v) => {
                    iterations += v.stats.iterations;
                    if v.holds {
                        holding.push(Valuation(Vec::new()));
                    }
                }
                Err(CheckError::Fault(_)) => faulty.push(Valuation(Vec::new())),
                Err(e) => return Err(e),
            }
        } else {
            for (valuation, c) in &mut self.sweep {
                match c.check_formula(text, f) {
                    Ok(v) => {
                        iterations += v.stats.iterations;
                        if v.holds {
                            holding.push(valuation.clone());
                        }
                    }
                    Err(CheckError::Fault(_)) => faulty.push(valuation.clone()),
                    Err(e) => return Err(e),
                }
            }
            self.current = SpaceKey::query(&self.net, f, &self.options);
        }
        let stats = Stats {
            seconds: start.elapsed().as_secs_f64(),
            iterations,
            peak_nodes: 0,
            direction: None,
            cached: false,
        };
        let total = self.net.valuation_count();
        Ok(Synthesis::new(
            text,
            self.net.parameters(),
            holding,
            faulty,
            total,
            stats,
        ))
    }

    fn check_valuation_formula(
        &mut self,
        text: &str,
        f: &Formula,
        v: &Valuation,
    ) -> Result<Verdict, CheckError> {
        self.check_belongs(f)?;
        let verdict = self.instance(v)?.check_formula(text, f);
        if !self.sweep.is_empty() {
            self.current = SpaceKey::query(&self.net, f, &self.options);
        }
        verdict
    }
}

impl ExplicitChecker {
    /// [`Checker::check_formula`] on the space `key` (no parameters), its
    /// trace lifted to the full space (a model error's run is lifted by the
    /// caller).
    fn verdict(&mut self, key: &SpaceKey, text: &str, f: &Formula) -> Result<Verdict, CheckError> {
        let start = Instant::now();
        let options = self.options.clone();
        let mut budget = Budget::new(&options);
        let (net, graph) = self.graph(key, &mut budget)?;
        let mut labeller = Labeller::new(net, graph, options.time_divergence, &mut budget);
        // It holds when it holds in every initial state; a counterexample
        // starts in one where it fails.
        let sat = labeller.label(f)?;
        let failing = (0..graph.roots).find(|&r| !sat.contains(r as usize));
        let holds = failing.is_none();
        labeller.start = failing.unwrap_or(0);
        let evidence = labeller.evidence(f, holds)?;
        let iterations = labeller.labelled;
        let trace = match evidence {
            None => None,
            Some(e) => {
                let trace = graph.trace(net, &e.ids, e.loop_start)?;
                crate::trace::replay(net, &graph.caps, &trace).map_err(|err| {
                    CheckError::Internal(format!(
                        "explicit checker: a trace for `{text}` does not replay: {err}"
                    ))
                })?;
                Some((e.kind, trace))
            }
        };
        let stats = Stats {
            seconds: start.elapsed().as_secs_f64(),
            iterations,
            peak_nodes: 0,
            direction: None,
            cached: false,
        };
        let count = BigUint::from(graph.len());
        let trace = match trace {
            Some((kind, t)) => Some((kind, key.lift(&self.net, t)?)),
            None => None,
        };
        let mut verdict = Verdict::new(&self.net, text, holds, count, trace, stats);
        verdict.space = key.space();
        Ok(verdict)
    }

    /// [`Checker::check_formula`] with parameters: every valuation's verdict,
    /// combined.
    fn check_sweep(&mut self, text: &str, f: &Formula) -> Result<Verdict, CheckError> {
        let start = Instant::now();
        self.check_belongs(f)?;
        let mut count = BigUint::default();
        let mut iterations = 0;
        let mut first: Option<Verdict> = None;
        let mut failing: Option<Verdict> = None;
        for (_, v) in self.each(|c| c.check_formula(text, f))? {
            count += &v.reachable_states;
            iterations += v.stats.iterations;
            if !v.holds && failing.is_none() {
                failing = Some(v);
            } else if first.is_none() {
                first = Some(v);
            }
        }
        let holds = failing.is_none();
        let shown = failing.or(first);
        let space = shown.as_ref().map(|v| v.space).unwrap_or_default();
        let trace = shown.and_then(|v| v.trace);
        let stats = Stats {
            seconds: start.elapsed().as_secs_f64(),
            iterations,
            peak_nodes: 0,
            direction: None,
            cached: false,
        };
        let mut verdict = Verdict::new(&self.net, text, holds, count, trace, stats);
        verdict.space = space;
        Ok(verdict)
    }
}
