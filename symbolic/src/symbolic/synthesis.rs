//! Symbolic synthesis: the valuations searched in groups, each forward once
//! and its answers read off the reachable set ([`SynthesisSplit`]: all at
//! once, in boxes, or one by one, in the checker's BDD manager); and checks
//! from a chosen set of initial valuations.

use super::checker::{Encoded, Evidence, SymbolicChecker};
use super::eval::sat;
use super::fixpoint::Fixpoints;
use super::options::{SynthesisSplit, SYNTHESIS_BUDGET_SHARE};
use super::reach::{Reach, Search};
use super::witness::{with_query_faults, Extractor};
use super::work::{work_error, Fail, Work};
use crate::bdd::Bdd;
use crate::check::space::SpaceKey;
use crate::check::{CheckError, Synthesis};
use crate::ctl::Formula;
use crate::encode::expr::Evaluator;
use crate::model::{Network, Valuation};
use crate::relation::{PreImage, StateSet};
use crate::semantics::Semantics;
use num_bigint::BigUint;
use std::cell::OnceCell;
use std::collections::{BTreeMap, HashMap};
use std::time::{Duration, Instant};

/// What a group of valuations gives: the indices (into the valuations) of
/// those where the query holds and of those with a reachable model error.
#[derive(Default)]
struct Answer {
    holding: Vec<usize>,
    faulty: Vec<usize>,
}

impl Answer {
    fn extend(&mut self, other: Answer) {
        self.holding.extend(other.holding);
        self.faulty.extend(other.faulty);
    }
}

/// The indices of `valuations` grouped by `split`, each group in order.
fn groups(split: SynthesisSplit, valuations: &[Valuation]) -> Vec<Vec<usize>> {
    let fixed = match split {
        SynthesisSplit::Whole => 0,
        SynthesisSplit::Boxes { fixed } => fixed,
        SynthesisSplit::PerValuation => usize::MAX,
    };
    let mut boxes: BTreeMap<&[i64], Vec<usize>> = BTreeMap::new();
    for (i, v) in valuations.iter().enumerate() {
        let prefix = &v.0[..fixed.min(v.0.len())];
        boxes.entry(prefix).or_default().push(i);
    }
    boxes.into_values().collect()
}

/// One encoding and what synthesis reads from it.
struct Groups<'a> {
    model: &'a Encoded,
    time_divergence: bool,
    how: PreImage,
    /// Each valuation's parameter values as a cube over the current copies.
    cubes: Vec<Bdd>,
    /// Whether each valuation has one initial state (one initial location
    /// per process), so that `E<> p` reads off the reachable set.
    single_initial: bool,
}

impl SymbolicChecker {
    /// [`Checker::synthesize_formula`](crate::check::Checker::synthesize_formula)
    /// on the space `key`, split as the tuning says or as
    /// [`Groups::chosen`] measures.
    pub(super) fn synthesis(
        &mut self,
        key: &SpaceKey,
        text: &str,
        f: &Formula,
    ) -> Result<Synthesis, CheckError> {
        let key = key.clone();
        let mut work = Work::new(&self.options);
        self.ensure_model(&key)?;
        let valuations = self.net.valuations();
        let split = self.symbolic.tuning.synthesis;
        let model = self.model(&key)?;
        let m = &model.enc.manager;
        let answer = (|| -> Result<Answer, Fail> {
            let g = Groups::new(
                model,
                self.options.time_divergence,
                self.symbolic.tuning.pre_image,
                &valuations,
            )?;
            match split {
                None => g.chosen(f, &mut work),
                Some(split) => {
                    let mut answer = Answer::default();
                    for group in groups(split, &valuations) {
                        answer.extend(g.answer_all(f, &mut work, &group)?);
                    }
                    Ok(answer)
                }
            }
        })()
        .map_err(|e| work_error(m, e))?;
        let pick = |ix: &[usize]| -> Vec<Valuation> {
            ix.iter().map(|&i| valuations[i].clone()).collect()
        };
        let (holding, faulty) = (pick(&answer.holding), pick(&answer.faulty));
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
}

impl<'a> Groups<'a> {
    fn new(
        model: &'a Encoded,
        time_divergence: bool,
        how: PreImage,
        valuations: &[Valuation],
    ) -> Result<Groups<'a>, Fail> {
        let (m, enc) = (&model.enc.manager, &model.enc);
        let mut cubes = Vec::with_capacity(valuations.len());
        for v in valuations {
            let mut cube = m.tt();
            for (p, &x) in model.net.parameters().iter().zip(&v.0) {
                let eq = enc.slot_eq(enc.layout.var_slot[p.var.index()], x, false)?;
                cube = m.and(&cube, &eq)?;
            }
            cubes.push(cube);
        }
        let single_initial = valuations
            .first()
            .is_some_and(|v| Semantics::new(&model.net).initial_states_at(v).len() == 1);
        Ok(Groups {
            model,
            time_divergence,
            how,
            cubes,
            single_initial,
        })
    }

    /// The split measured on this network (see [`SynthesisSplit`]): one
    /// valuation answered alone gives the pace of one-by-one answers; the
    /// whole space as one group gets [`SYNTHESIS_BUDGET_SHARE`] of the time
    /// the others would take at that pace, and past it the rest are
    /// answered one by one. So the choice costs at most that share more
    /// than answering one by one, and nothing where the whole space wins.
    fn chosen(&self, f: &Formula, work: &mut Work) -> Result<Answer, Fail> {
        let n = self.cubes.len();
        let all: Vec<usize> = (0..n).collect();
        if n <= 1 {
            return self.answer_all(f, work, &all);
        }
        let start = Instant::now();
        let mut answer = self.answer_all(f, work, &[0])?;
        let budget = start
            .elapsed()
            .mul_f64(SYNTHESIS_BUDGET_SHARE * (n - 1) as f64)
            .max(Duration::from_millis(1));
        if let Some(whole) = self.answer(f, work, &all, Some(Instant::now() + budget))? {
            return Ok(whole);
        }
        for i in 1..n {
            answer.extend(self.answer_all(f, work, &[i])?);
        }
        Ok(answer)
    }

    /// [`Groups::answer`] without a time budget.
    fn answer_all(&self, f: &Formula, work: &mut Work, group: &[usize]) -> Result<Answer, Fail> {
        self.answer(f, work, group, None)?.ok_or_else(|| {
            Fail::Check(CheckError::Internal(
                "a synthesis group without a budget gave up".into(),
            ))
        })
    }

    /// The answer of the valuations `group`, from one forward search from
    /// their initial states that does not expand the states where a
    /// transition faults: a valuation whose search meets such a state
    /// commits a model error (parameters never change, so a state's
    /// parameters are its valuation's); the others' reachable states are
    /// the search's, cut to their parameters. `None` when `give_up` passes
    /// first.
    fn answer(
        &self,
        f: &Formula,
        work: &mut Work,
        group: &[usize],
        give_up: Option<Instant>,
    ) -> Result<Option<Answer>, Fail> {
        let model = self.model;
        let (m, enc, rel) = (&model.enc.manager, &model.enc, &model.rel);
        let mut inside = m.ff();
        for &i in group {
            inside = m.or(&inside, &self.cubes[i])?;
        }
        let init = StateSet::from_bdd(m.and(&rel.initial, &inside)?);
        let fault = StateSet::from_bdd(rel.fault.clone());
        let mut all = init.clone();
        let mut frontier = init.clone();
        let mut layers = vec![init];
        let mut bad = StateSet::from_bdd(m.ff());
        loop {
            let k = layers.len() - 1;
            work.step(m, || format!("synthesis layer {k}"))?;
            if give_up.is_some_and(|t| Instant::now() >= t) {
                return Ok(None);
            }
            bad = bad.union(m, &frontier.intersect(m, &fault)?)?;
            let expand = frontier.minus(m, &fault)?;
            let img = rel.post_of(m, &rel.partitions, &expand)?;
            // Cheap: see `Search::reachable`.
            let grown = all.union(m, &img)?;
            if grown == all {
                break;
            }
            let new = grown.minus(m, &all)?;
            all = grown;
            layers.push(new.clone());
            frontier = new;
        }
        let mut answer = Answer::default();
        let mut clean = Vec::with_capacity(group.len());
        for &i in group {
            if m.and(bad.bdd(), &self.cubes[i])?.is_false() {
                clean.push(i);
            } else {
                answer.faulty.push(i);
                inside = m.diff(&inside, &self.cubes[i])?;
            }
        }
        if clean.is_empty() {
            return Ok(Some(answer));
        }
        if !answer.faulty.is_empty() {
            // The clean valuations' layers are still their breadth-first
            // distances: valuations share no state.
            let inside = StateSet::from_bdd(inside);
            all = all.intersect(m, &inside)?;
            for layer in &mut layers {
                *layer = layer.intersect(m, &inside)?;
            }
            while layers.last().is_some_and(StateSet::is_empty) {
                layers.pop();
            }
        }
        let init = layers
            .first()
            .cloned()
            .unwrap_or_else(|| StateSet::from_bdd(m.ff()));
        let reach = self.closed(all, layers, work)?;
        let net: &Network = &model.net;
        let mut fx = reach.fixpoints(m, rel, self.how, work);
        let ev = Evaluator { net, enc };
        let mut memo = HashMap::new();
        let held = self.holding(&mut fx, &ev, &mut memo, f, &clean, &init);
        answer.holding = with_query_faults(net, enc, &mut fx, held)?;
        Ok(Some(answer))
    }

    /// The reachable set `all` (free of faults, `layers` its breadth-first
    /// layers) with its time-locks and, under time divergence, its fair
    /// states, as the fixpoints need it.
    fn closed(&self, all: StateSet, layers: Vec<StateSet>, work: &mut Work) -> Result<Reach, Fail> {
        let (m, rel) = (&self.model.enc.manager, &self.model.rel);
        let mut enabled = m.ff();
        for p in &rel.partitions {
            enabled = m.or(&enabled, &p.enabled)?;
        }
        let dead = all.minus(m, &StateSet::from_bdd(enabled))?;
        let mut reach = Reach {
            all,
            layers,
            dead,
            fair: None,
            ranges: OnceCell::new(),
            fault: None,
            count: OnceCell::new(),
        };
        if self.time_divergence {
            let mut fx = Fixpoints {
                m,
                rel,
                reach: &reach.all,
                dead: &reach.dead,
                fair: None,
                layers: &[],
                ranges: &reach.ranges,
                how: self.how,
                work,
            };
            let everything = reach.all.clone();
            reach.fair = Some(fx.eg_fair_greatest_fixpoint(&everything)?);
        }
        Ok(reach)
    }

    /// Those of the valuations `group` (all free of model errors, `init`
    /// their initial states) where `f` holds in every initial state. As in
    /// `eval::holds_initially`, `A[] p`, `p --> q` and (with one initial
    /// state per valuation) `E<> p` at the top are read off the reachable
    /// set, each of whose states is reachable from its valuation's initial
    /// state: no backward fixpoint, which would take one iteration per
    /// layer of the longest run.
    fn holding(
        &self,
        fx: &mut Fixpoints<'_>,
        ev: &Evaluator<'_>,
        memo: &mut HashMap<Formula, StateSet>,
        f: &Formula,
        group: &[usize],
        init: &StateSet,
    ) -> Result<Vec<usize>, Fail> {
        let m = fx.m;
        // `set` meets a valuation's states exactly where it holds
        // (`wanted`) or exactly where it fails.
        let (set, wanted) = match f {
            Formula::Ag(p) => {
                let sp = sat(fx, ev, memo, p)?;
                (fx.fair_part(&fx.not(&sp)?)?, false)
            }
            // `φ --> ψ = AG (¬φ ∪ AF ψ)`.
            Formula::LeadsTo(p, q) => {
                let sp = sat(fx, ev, memo, p)?;
                let afq = sat(fx, ev, memo, &Formula::Af(q.clone()))?;
                (fx.fair_part(&sp.minus(m, &afq)?)?, false)
            }
            Formula::Ef(p) if self.single_initial => {
                let sp = sat(fx, ev, memo, p)?;
                (fx.fair_part(&sp)?, true)
            }
            Formula::And(a, b) => {
                let first = self.holding(fx, ev, memo, a, group, init)?;
                return self.holding(fx, ev, memo, b, &first, init);
            }
            _ => {
                let s = sat(fx, ev, memo, f)?;
                (init.minus(m, &s)?, false)
            }
        };
        let mut out = Vec::with_capacity(group.len());
        for &i in group {
            if !m.and(set.bdd(), &self.cubes[i])?.is_false() == wanted {
                out.push(i);
            }
        }
        Ok(out)
    }
}
