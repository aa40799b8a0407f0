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
use std::cell::{OnceCell, RefCell};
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

/// The searches of parameter synthesis on one encoding, kept for later
/// syntheses (another query over the same valuations searches nothing).
#[derive(Default)]
pub(super) struct SynthesisCache {
    /// Each group's search, by its valuations' indices.
    groups: HashMap<Vec<usize>, Searched>,
    /// Whether the chosen split gave the whole space up: later syntheses
    /// answer one valuation at a time straight away.
    whole_given_up: bool,
}

/// One group's forward search.
struct Searched {
    /// The valuations with a reachable model error.
    faulty: Vec<usize>,
    /// The others.
    clean: Vec<usize>,
    /// The clean valuations' initial states.
    init: StateSet,
    /// The clean valuations' reachable states (`None` without any).
    reach: Option<Reach>,
    /// Satisfaction sets computed in `reach`.
    memo: HashMap<Formula, StateSet>,
    /// How long the search took, and its breadth-first layers.
    seconds: f64,
    layers: usize,
}

/// When a search of the whole space gives up ([`Groups::chosen`]).
struct Budget {
    /// The deadline.
    until: Instant,
    /// The longest a layer may take.
    layer: Duration,
}

/// Layers of a budgeted search not held to [`Budget::layer`]: the first
/// images fill the apply cache.
const WARM_LAYERS: usize = 2;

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
    cache: RefCell<SynthesisCache>,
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
        let cache = std::mem::take(&mut self.ensure_model(&key)?.synthesis);
        let valuations = self.net.valuations();
        let split = self.symbolic.tuning.synthesis;
        let model = self.model(&key)?;
        let m = &model.enc.manager;
        let answered = (|| -> Result<(Answer, SynthesisCache), Fail> {
            let g = Groups::new(
                model,
                self.options.time_divergence,
                self.symbolic.tuning.pre_image,
                &valuations,
                cache,
            )?;
            let answer = match split {
                None => g.chosen(f, &mut work)?,
                Some(split) => {
                    let mut answer = Answer::default();
                    for group in groups(split, &valuations) {
                        answer.extend(g.answer_all(f, &mut work, &group)?);
                    }
                    answer
                }
            };
            Ok((answer, g.cache.into_inner()))
        })();
        let (answer, cache) = answered.map_err(|e| work_error(m, e))?;
        self.ensure_model(&key)?.synthesis = cache;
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
        cache: SynthesisCache,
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
            cache: RefCell::new(cache),
        })
    }

    /// The split measured on this network (see [`SynthesisSplit`]). The
    /// middle valuation is answered alone first: its time and layers give
    /// the pace of one-by-one answers. The whole space is then searched as
    /// one group, and given up once it has taken [`SYNTHESIS_BUDGET_SHARE`]
    /// of the time the other valuations would take at that pace, or once
    /// one of its layers (after [`WARM_LAYERS`]) takes longer than that
    /// share of one layer of every valuation alone; the valuations are then answered one
    /// by one (the first search reused). A whole space given up is not
    /// tried again by later syntheses on the same space.
    fn chosen(&self, f: &Formula, work: &mut Work) -> Result<Answer, Fail> {
        let n = self.cubes.len();
        let all: Vec<usize> = (0..n).collect();
        let (known, given_up) = {
            let cache = self.cache.borrow();
            (
                cache.groups.contains_key(all.as_slice()),
                cache.whole_given_up,
            )
        };
        if n <= 1 || known {
            return self.answer_all(f, work, &all);
        }
        if !given_up {
            let probe = n / 2;
            let mut answer = self.answer_all(f, work, &[probe])?;
            let (seconds, layers) = self
                .cache
                .borrow()
                .groups
                .get([probe].as_slice())
                .map_or((0.0, 1), |s| (s.seconds, s.layers.max(1)));
            let budget = Budget {
                until: Instant::now()
                    + Duration::from_secs_f64(seconds * SYNTHESIS_BUDGET_SHARE * (n - 1) as f64),
                layer: Duration::from_secs_f64(
                    seconds / layers as f64 * n as f64 * SYNTHESIS_BUDGET_SHARE,
                ),
            };
            if let Some(whole) = self.answer(f, work, &all, Some(&budget))? {
                return Ok(whole);
            }
            self.cache.borrow_mut().whole_given_up = true;
            for i in (0..n).filter(|&i| i != probe) {
                answer.extend(self.answer_all(f, work, &[i])?);
            }
            return Ok(answer);
        }
        let mut answer = Answer::default();
        for i in 0..n {
            answer.extend(self.answer_all(f, work, &[i])?);
        }
        Ok(answer)
    }

    /// [`Groups::answer`] without a budget.
    fn answer_all(&self, f: &Formula, work: &mut Work, group: &[usize]) -> Result<Answer, Fail> {
        self.answer(f, work, group, None)?.ok_or_else(|| {
            Fail::Check(CheckError::Internal(
                "a synthesis group without a budget gave up".into(),
            ))
        })
    }

    /// The answer of the valuations `group`, from their search (made if
    /// not kept); `None` when the search runs past `budget`.
    fn answer(
        &self,
        f: &Formula,
        work: &mut Work,
        group: &[usize],
        budget: Option<&Budget>,
    ) -> Result<Option<Answer>, Fail> {
        let model = self.model;
        let (m, enc, rel) = (&model.enc.manager, &model.enc, &model.rel);
        let mut cache = self.cache.borrow_mut();
        if !cache.groups.contains_key(group) {
            let Some(searched) = self.search(work, group, budget)? else {
                return Ok(None);
            };
            cache.groups.insert(group.to_vec(), searched);
        }
        let Some(Searched {
            faulty,
            clean,
            init,
            reach,
            memo,
            ..
        }) = cache.groups.get_mut(group)
        else {
            return Err(Fail::Check(CheckError::Internal(
                "a synthesis group's search was not kept".into(),
            )));
        };
        let mut answer = Answer {
            holding: Vec::new(),
            faulty: faulty.clone(),
        };
        let Some(reach) = reach else {
            return Ok(Some(answer));
        };
        let net: &Network = &model.net;
        let mut fx = reach.fixpoints(m, rel, self.how, work);
        let ev = Evaluator { net, enc };
        let held = self.holding(&mut fx, &ev, memo, f, clean, init);
        answer.holding = with_query_faults(net, enc, &mut fx, held)?;
        Ok(Some(answer))
    }

    /// The search of the valuations `group`: one forward search from their
    /// initial states that does not expand the states where a transition
    /// faults. A valuation whose search meets such a state commits a model
    /// error (parameters never change, so a state's parameters are its
    /// valuation's); the others' reachable states are the search's, cut to
    /// their parameters. `None` when it runs past `budget`.
    fn search(
        &self,
        work: &mut Work,
        group: &[usize],
        budget: Option<&Budget>,
    ) -> Result<Option<Searched>, Fail> {
        let start = Instant::now();
        let rel = &self.model.rel;
        let m = &self.model.enc.manager;
        let mut inside = m.ff();
        for &i in group {
            inside = m.or(&inside, &self.cubes[i])?;
        }
        let mut init = StateSet::from_bdd(m.and(&rel.initial, &inside)?);
        let fault = StateSet::from_bdd(rel.fault.clone());
        let mut all = init.clone();
        let mut frontier = init.clone();
        let mut layers = 1;
        let mut bad = StateSet::from_bdd(m.ff());
        loop {
            let k = layers - 1;
            work.step(m, || format!("synthesis layer {k}"))?;
            let layer_start = Instant::now();
            bad = bad.union(m, &frontier.intersect(m, &fault)?)?;
            let expand = frontier.minus(m, &fault)?;
            let img = rel.post_of(m, &rel.partitions, &expand)?;
            // Cheap: see `Search::reachable`.
            let grown = all.union(m, &img)?;
            if grown == all {
                break;
            }
            frontier = grown.minus(m, &all)?;
            all = grown;
            layers += 1;
            if let Some(b) = budget {
                let now = Instant::now();
                if now >= b.until || (k >= WARM_LAYERS && now - layer_start > b.layer) {
                    return Ok(None);
                }
            }
        }
        let (mut faulty, mut clean) = (Vec::new(), Vec::with_capacity(group.len()));
        for &i in group {
            if m.and(bad.bdd(), &self.cubes[i])?.is_false() {
                clean.push(i);
            } else {
                faulty.push(i);
                inside = m.diff(&inside, &self.cubes[i])?;
            }
        }
        if !faulty.is_empty() {
            let inside = StateSet::from_bdd(inside);
            all = all.intersect(m, &inside)?;
            init = init.intersect(m, &inside)?;
        }
        // The layers are not kept: synthesis gives no trace, and a kept
        // search per valuation would hold every one of them.
        let reach = if clean.is_empty() {
            None
        } else {
            Some(self.closed(all, work)?)
        };
        Ok(Some(Searched {
            faulty,
            clean,
            init,
            reach,
            memo: HashMap::new(),
            seconds: start.elapsed().as_secs_f64(),
            layers,
        }))
    }

    /// The reachable set `all` (free of faults) with its time-locks and,
    /// under time divergence, its fair states, as the fixpoints need it.
    fn closed(&self, all: StateSet, work: &mut Work) -> Result<Reach, Fail> {
        let (m, rel) = (&self.model.enc.manager, &self.model.rel);
        let mut enabled = m.ff();
        for p in &rel.partitions {
            enabled = m.or(&enabled, &p.enabled)?;
        }
        let dead = all.minus(m, &StateSet::from_bdd(enabled))?;
        let mut reach = Reach {
            all,
            layers: Vec::new(),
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
            let meets = !m.and(set.bdd(), &self.cubes[i])?.is_false();
            if meets == wanted {
                out.push(i);
            }
        }
        Ok(out)
    }
}
