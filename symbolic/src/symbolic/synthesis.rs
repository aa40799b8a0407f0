//! Symbolic synthesis: one fixpoint over every parameter valuation, and
//! checks from a chosen set of initial valuations.

use super::checker::{Encoded, Evidence, SymbolicChecker, Want};
use super::eval::sat;
use super::reach::Search;
use super::witness::{with_query_faults, Extractor};
use super::work::{work_error, Fail, Work};
use crate::check::space::SpaceKey;
use crate::check::{CheckError, Synthesis};
use crate::ctl::Formula;
use crate::encode::expr::Evaluator;
use crate::model::{Network, Valuation};
use crate::relation::StateSet;
use crate::semantics::Semantics;
use num_bigint::BigUint;
use std::collections::HashMap;

impl SymbolicChecker {
    /// [`Checker::synthesize_formula`] on the space `key`.
    pub(super) fn synthesis(
        &mut self,
        key: &SpaceKey,
        text: &str,
        f: &Formula,
    ) -> Result<Synthesis, CheckError> {
        let key = key.clone();
        let mut work = Work::new(&self.options);
        self.ensure_reach(&key, &mut work)?;
        let faults = self
            .model(&key)?
            .reach
            .as_ref()
            .is_some_and(|r| r.fault.is_some());
        let (holding, faulty) = if faults {
            let faulty = self.faulting_valuations(&key, &mut work)?;
            let clean: Vec<Valuation> = self
                .net
                .valuations()
                .into_iter()
                .filter(|v| faulty.binary_search(v).is_err())
                .collect();
            let (sat, ..) = self.check_from(&key, f, &mut work, &clean, false)?;
            (self.initially_in(&key, &sat)?, faulty)
        } else {
            let (sat, _, _) = self.run_check(&key, f, &mut work, Want::Set)?;
            let sat = sat.ok_or_else(|| {
                CheckError::Internal("a check without a trace gave no satisfaction set".into())
            })?;
            (self.initially_in(&key, &sat)?, Vec::new())
        };
        let stats = self.finish_stats(&work);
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

    /// `f` checked from the initial states of `valuations` alone: their
    /// reachable set, the satisfaction set within it, whether every one of
    /// them satisfies `f`, the number of their reachable states, and a
    /// trace (if `want_trace`) from one where `f` fails (or any, if it
    /// holds). The cached reachable set is not used, so a model error
    /// reachable only from other valuations does not matter. `key` is
    /// `f`'s space.
    pub(super) fn check_from(
        &mut self,
        key: &SpaceKey,
        f: &Formula,
        work: &mut Work,
        valuations: &[Valuation],
        want_trace: bool,
    ) -> Result<(StateSet, bool, BigUint, Option<Evidence>), CheckError> {
        let caps = &key.caps;
        let (time_div, how) = (self.options.time_divergence, self.symbolic.tuning.pre_image);
        let symbolic = self.symbolic.clone();
        let model: &Encoded = self.ensure_model(key)?;
        let net: &Network = &model.net;
        let (m, enc) = (&model.enc.manager, &model.enc);
        let result = (|| -> Result<_, Fail> {
            let sem = Semantics::new(net);
            let mut init = m.ff();
            for v in valuations {
                for s in sem.initial_states_at(v) {
                    init = m.or(&init, &enc.state_bdd(&s)?)?;
                }
            }
            let init = StateSet::from_bdd(init);
            let search = Search {
                net,
                caps,
                enc,
                rel: &model.rel,
                time_divergence: time_div,
                options: &symbolic,
            };
            let reach = search.reachable(init.clone(), work)?;
            if let Some(fault) = reach.fault {
                return Err(Fail::Check(CheckError::Fault(fault)));
            }
            let count = m.sat_count(reach.all.bdd(), &enc.current)?;
            let mut fx = reach.fixpoints(m, &model.rel, how, work);
            let ev = Evaluator { net, enc };
            let mut memo = HashMap::new();
            let evaluated = (|| -> Result<_, Fail> {
                let sat = sat(&mut fx, &ev, &mut memo, f)?;
                let holds = init.is_subset(m, &sat)?;
                let trace = if want_trace {
                    let initial = if holds { init } else { init.minus(m, &sat)? };
                    let mut ex = Extractor {
                        net,
                        caps,
                        enc,
                        fx: &mut fx,
                        initial,
                    };
                    ex.trace_for(f, holds, &ev, &mut memo)?
                } else {
                    None
                };
                Ok((sat, holds, trace))
            })();
            let (sat, holds, trace) = with_query_faults(net, enc, &mut fx, evaluated)?;
            Ok((sat, holds, count, trace))
        })();
        result.map_err(|e| work_error(m, e))
    }

    /// The valuations from whose initial state a model error is reachable
    /// (sorted): one forward search over all valuations that does not expand
    /// the states where a transition faults, on the space `key`.
    fn faulting_valuations(
        &self,
        key: &SpaceKey,
        work: &mut Work,
    ) -> Result<Vec<Valuation>, CheckError> {
        let model = self.model(key)?;
        let (m, enc, rel) = (&model.enc.manager, &model.enc, &model.rel);
        let result = (|| -> Result<_, Fail> {
            let fault = StateSet::from_bdd(rel.fault.clone());
            let mut all = StateSet::from_bdd(rel.initial.clone());
            let mut frontier = all.clone();
            let mut bad = StateSet::from_bdd(m.ff());
            let mut k = 0usize;
            while !frontier.is_empty() {
                k += 1;
                work.step(m, || format!("fault search layer {k}"))?;
                bad = bad.union(m, &frontier.intersect(m, &fault)?)?;
                let expand = frontier.minus(m, &fault)?;
                let grown = all.union(m, &rel.post_of(m, &rel.partitions, &expand)?)?;
                // Cheap: see `Search::reachable`.
                frontier = grown.minus(m, &all)?;
                all = grown;
            }
            // Parameters never change: a bad state's parameters are its
            // valuation's.
            let mut out = Vec::new();
            for v in self.net.valuations() {
                let mut at = bad.bdd().clone();
                for (p, &x) in self.net.parameters().iter().zip(&v.0) {
                    let eq = enc.slot_eq(enc.layout.var_slot[p.var.index()], x, false)?;
                    at = m.and(&at, &eq)?;
                }
                if !at.is_false() {
                    out.push(v);
                }
            }
            Ok(out)
        })();
        result.map_err(|e| work_error(m, e))
    }

    /// The valuations whose initial states (one per choice of initial
    /// locations) all lie in `sat` (a set of the space `key`).
    fn initially_in(&self, key: &SpaceKey, sat: &StateSet) -> Result<Vec<Valuation>, CheckError> {
        let model = self.model(key)?;
        let (m, sem) = (&model.enc.manager, Semantics::new(&self.net));
        let bdd = |e: crate::bdd::BddError| CheckError::Internal(e.to_string());
        let inside = m.and(&model.rel.initial, sat.bdd()).map_err(bdd)?;
        let mut out = Vec::new();
        for v in self.net.valuations() {
            let mut all = true;
            for s in &sem.initial_states_at(&v) {
                let init = model.enc.state_bdd(s).map_err(bdd)?;
                all &= !m.and(&init, &inside).map_err(bdd)?.is_false();
            }
            if all {
                out.push(v);
            }
        }
        Ok(out)
    }
}
