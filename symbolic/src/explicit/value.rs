//! Value queries on the explicit graph: each expression evaluated in every
//! stored state where the condition holds, its extremum kept, and the
//! witness found as the shortest run to a state with that value.

use super::graph::Budget;
use super::label::Labeller;
use super::ExplicitChecker;
use crate::check::space::SpaceKey;
use crate::check::{CheckError, Checker, ExprValue, Stats, ValueBound, Verdict};
use crate::ctl::{ValueExpr, ValueQuery};
use crate::semantics::{Evaluator, Fault, FaultReport, FaultSite};
use crate::syntax::ast::Extremum;
use num_bigint::BigUint;
use std::time::Instant;

impl ExplicitChecker {
    /// [`Checker::check_value`] without parameters, on the space `key`.
    pub(super) fn values(
        &mut self,
        key: &SpaceKey,
        text: &str,
        q: &ValueQuery,
    ) -> Result<Verdict, CheckError> {
        let start = Instant::now();
        let options = self.options.clone();
        let mut budget = Budget::new(&options);
        let (net, graph) = self.graph(key, &mut budget)?;
        let mut labeller = Labeller::new(net, graph, options.time_divergence, &mut budget);
        let inside = labeller.label(&q.condition_formula())?;
        let iterations = labeller.labelled;
        let ev = Evaluator::new(net, &graph.caps);
        let mut best: Vec<Option<i64>> = vec![None; q.exprs.len()];
        // The first state (in breadth-first order: a closest one to an
        // initial state) with the best value so far, for the witness.
        let mut at: Vec<u32> = vec![0; q.exprs.len()];
        let mut s = graph.state(0);
        // Ids are in breadth-first order: the first fault met is one
        // closest to the initial state.
        for id in inside.iter() {
            budget.step(|| "(evaluating a value query)".into())?;
            graph.state_into(id as u32, &mut s);
            for ((e, best), at) in q.exprs.iter().zip(&mut best).zip(&mut at) {
                let v = match e {
                    ValueExpr::Clock(c) => s.clocks[c.index()],
                    ValueExpr::Int(e) => match ev.eval(e, &s, &[]) {
                        Ok(v) => v,
                        Err(kind) => {
                            if let Some(e) =
                                crate::check::budget::stopped(&kind, "evaluating a value query")
                            {
                                return Err(e);
                            }
                            let ids = graph.path_from_initial(id as u32);
                            let trace = graph.trace(net, &ids, None)?;
                            let fault = Fault {
                                kind,
                                site: FaultSite::Query,
                            };
                            return Err(CheckError::Fault(Box::new(FaultReport::new(
                                net, fault, trace,
                            ))));
                        }
                    },
                };
                let better = match (*best, q.extremum) {
                    (None, _) => true,
                    (Some(b), Extremum::Sup) => v > b,
                    (Some(b), Extremum::Inf) => v < b,
                };
                if better {
                    *best = Some(v);
                    *at = id as u32;
                }
            }
        }
        let count = BigUint::from(graph.len());
        let caps = graph.caps.clone();
        // A run to the state found, from whichever initial state it is
        // reached: the value is the extremum over all of them.
        let mut witnesses = Vec::with_capacity(q.exprs.len());
        for (best, at) in best.iter().zip(&at) {
            let Some(_) = best else {
                witnesses.push(None);
                continue;
            };
            let trace = graph.trace(net, &graph.path_from_initial(*at), None)?;
            crate::trace::replay(net, &graph.caps, &trace).map_err(|err| {
                CheckError::Internal(format!(
                    "explicit checker: a witness for `{text}` does not replay: {err}"
                ))
            })?;
            witnesses.push(Some(trace));
        }
        let mut values = Vec::with_capacity(q.exprs.len());
        for (i, (best, witness)) in best.into_iter().zip(witnesses).enumerate() {
            let expr = q.expr_text(&self.net, i);
            let Some(v) = best else {
                values.push(ExprValue::new(&self.net, expr, None, None));
                continue;
            };
            let witness = match witness {
                Some(t) => Some(key.lift(&self.net, t)?),
                None => None,
            };
            let bound = ValueBound::of(&q.exprs[i], v, &caps);
            values.push(ExprValue::new(&self.net, expr, Some(bound), witness));
        }
        let stats = Stats {
            seconds: start.elapsed().as_secs_f64(),
            iterations,
            peak_nodes: 0,
            direction: None,
            cached: false,
        };
        let mut verdict = Verdict::of_values(&self.net, text, values, count, stats);
        verdict.space = key.space();
        Ok(verdict)
    }

    /// [`Checker::check_value`] with parameters: every valuation's values,
    /// the extremum of each taken over all, with the witness of the
    /// valuation that has it (the first on a tie).
    pub(super) fn values_sweep(
        &mut self,
        text: &str,
        q: &ValueQuery,
    ) -> Result<Verdict, CheckError> {
        let start = Instant::now();
        let mut count = BigUint::default();
        let mut iterations = 0;
        let mut space = None;
        let mut best: Vec<Option<ExprValue>> = vec![None; q.exprs.len()];
        for (_, v) in self.each(|c| c.check_value(text, q))? {
            count += &v.reachable_states;
            iterations += v.stats.iterations;
            space.get_or_insert(v.space);
            for (value, best) in v.values.into_iter().zip(&mut best) {
                let better = match (&best, value.bound) {
                    (_, None) => false,
                    (None, Some(_)) => true,
                    (Some(b), Some(new)) => match (b.bound, q.extremum) {
                        (None, _) => true,
                        (Some(old), Extremum::Sup) => number(new) > number(old),
                        (Some(old), Extremum::Inf) => number(new) < number(old),
                    },
                };
                if better || best.is_none() {
                    *best = Some(value);
                }
            }
        }
        let values = best.into_iter().flatten().collect();
        let stats = Stats {
            seconds: start.elapsed().as_secs_f64(),
            iterations,
            peak_nodes: 0,
            direction: None,
            cached: false,
        };
        let mut verdict = Verdict::of_values(&self.net, text, values, count, stats);
        verdict.space = space.unwrap_or_default();
        Ok(verdict)
    }
}

/// The number a bound is about (the cap, for [`ValueBound::AtLeast`]; caps
/// are the same in every valuation, and an exact clock value is below it).
fn number(b: ValueBound) -> i64 {
    match b {
        ValueBound::Exact(v) | ValueBound::AtLeast(v) => v,
    }
}
