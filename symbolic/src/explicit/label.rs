//! CTL by labelling: the set of reachable states satisfying each
//! subformula, computed bottom-up over the reachable graph, one function
//! per operator with its fixpoint in the doc comment. Sets are
//! [`Bits`] over the reachable states, so complement is relative to them.
//!
//! Paths are the infinite paths of the graph in which a time-lock loops on
//! itself (see [`graph`](super::graph)). With time divergence (fair CTL,
//! Emerson–Lei) path quantifiers range over *fair* paths only, those with
//! infinitely many ticks; `Fair` is the set of states where one starts.
//! Every existential operator then asks its path to be fair, which is
//! decided at the state where the path's obligation ends:
//!
//! | operator | plain | fair |
//! |---|---|---|
//! | `EX p` | `pre(p)` | `pre(p ∧ Fair)` |
//! | `E[p U q]` | `μZ. q ∨ (p ∧ pre Z)` | `E[p U (q ∧ Fair)]` |
//! | `EG p` | `νZ. p ∧ pre Z` | fair `EG p`, via components |
//!
//! and the universal operators are their duals: `AX p = ¬EX ¬p`,
//! `AF p = ¬EG ¬p`, `AG p = ¬EF ¬p`, `A[p U q] = ¬(E[¬q U (¬p ∧ ¬q)] ∨ EG ¬q)`,
//! `p --> q = AG (p → AF q)`. In a state outside `Fair` every universal
//! formula holds vacuously and every existential one fails.

use super::bits::Bits;
use super::graph::{Budget, Graph, NONE};
use super::scc::sccs;
use crate::check::CheckError;
use crate::ctl::Formula;
use crate::model::{Expr, Network};
use crate::semantics::FaultReport;
use crate::semantics::{Evaluator, Fault, FaultSite};
use std::collections::HashMap;

/// Labels the states of one graph with formulas; remembers each
/// subformula's set, so shared subformulas are computed once.
pub(crate) struct Labeller<'a> {
    pub(crate) net: &'a Network,
    pub(crate) g: &'a Graph,
    /// Whether path quantifiers range over time-divergent paths only.
    pub(crate) fair: bool,
    pub(crate) budget: &'a mut Budget,
    cache: HashMap<Formula, Bits>,
    fair_states: Option<Bits>,
    /// States labelled so far (a state counted once per operator).
    pub(crate) labelled: u64,
    /// The initial state evidence starts from.
    pub(crate) start: u32,
}

impl<'a> Labeller<'a> {
    /// A labeller for `g`.
    pub(crate) fn new(net: &'a Network, g: &'a Graph, fair: bool, budget: &'a mut Budget) -> Self {
        Labeller {
            net,
            g,
            fair,
            budget,
            cache: HashMap::new(),
            fair_states: None,
            labelled: 0,
            start: 0,
        }
    }

    fn n(&self) -> usize {
        self.g.len()
    }

    fn step(&mut self) -> Result<(), CheckError> {
        let n = self.g.len();
        self.budget
            .step(|| format!("labelling {n} reachable states"))
    }

    /// The states satisfying `f`.
    pub(crate) fn label(&mut self, f: &Formula) -> Result<Bits, CheckError> {
        if let Some(b) = self.cache.get(f) {
            return Ok(b.clone());
        }
        let n = self.n();
        let all = || Bits::full(n);
        let b = match f {
            Formula::Atom(e) => self.atom(e)?,
            Formula::Deadlock => self.deadlock(),
            Formula::Not(a) => self.label(a)?.not(),
            Formula::And(a, b) => self.label(a)?.and(&self.label(b)?),
            Formula::Or(a, b) => self.label(a)?.or(&self.label(b)?),
            Formula::Imply(a, b) => self.label(a)?.implies(&self.label(b)?),
            Formula::Ex(a) => {
                let z = self.label(a)?.and(&self.fair_set()?);
                self.ex(&z)?
            }
            Formula::Ax(a) => {
                let z = self.label(a)?.not().and(&self.fair_set()?);
                self.ex(&z)?.not()
            }
            Formula::Ef(a) => {
                let q = self.label(a)?.and(&self.fair_set()?);
                self.eu(&all(), &q)?
            }
            Formula::Af(a) => {
                let z = self.label(a)?.not();
                self.eg(&z)?.not()
            }
            Formula::Eg(a) => {
                let z = self.label(a)?;
                self.eg(&z)?
            }
            Formula::Ag(a) => {
                let q = self.label(a)?.not().and(&self.fair_set()?);
                self.eu(&all(), &q)?.not()
            }
            Formula::Eu(a, b) => {
                let p = self.label(a)?;
                let q = self.label(b)?.and(&self.fair_set()?);
                self.eu(&p, &q)?
            }
            Formula::Au(a, b) => self.au_fails(a, b)?.not(),
            Formula::LeadsTo(a, b) => {
                let q = self.leads_to_fails_at(a, b)?;
                self.eu(&all(), &q)?.not()
            }
        };
        self.labelled += self.n() as u64;
        self.cache.insert(f.clone(), b.clone());
        Ok(b)
    }

    /// `E[¬q U (¬p ∧ ¬q)] ∨ EG ¬q`: where `A[p U q]` fails.
    pub(crate) fn au_fails(&mut self, a: &Formula, b: &Formula) -> Result<Bits, CheckError> {
        let not_q = self.label(b)?.not();
        let stuck = self.label(a)?.not().and(&not_q).and(&self.fair_set()?);
        Ok(self.eu(&not_q, &stuck)?.or(&self.eg(&not_q)?))
    }

    /// `p ∧ EG ¬q`: the states where `p --> q` is violated (then and there).
    pub(crate) fn leads_to_fails_at(
        &mut self,
        a: &Formula,
        b: &Formula,
    ) -> Result<Bits, CheckError> {
        let not_q = self.label(b)?.not();
        Ok(self.label(a)?.and(&self.eg(&not_q)?))
    }

    /// An atom: its value in each state. A fault in any reachable state is
    /// an error, reported for the one closest to the initial state (the
    /// smallest id, ids being in breadth-first order).
    fn atom(&mut self, e: &Expr) -> Result<Bits, CheckError> {
        let ev = Evaluator::new(self.net, &self.g.caps);
        let n = self.n();
        let mut out = Bits::empty(n);
        let mut s = self.g.state(0);
        for id in 0..n {
            self.step()?;
            self.g.state_into(id as u32, &mut s);
            match ev.holds(e, &s, &[]) {
                Ok(true) => {
                    out.insert(id);
                }
                Ok(false) => {}
                Err(kind) => {
                    if let Some(e) = crate::check::budget::stopped(&kind, "labelling a query atom")
                    {
                        return Err(e);
                    }
                    let ids = self.g.path_from_initial(id as u32);
                    let trace = self.g.trace(self.net, &ids, None)?;
                    let fault = Fault {
                        kind,
                        site: FaultSite::Query,
                    };
                    return Err(CheckError::Fault(Box::new(FaultReport::new(
                        self.net, fault, trace,
                    ))));
                }
            }
        }
        Ok(out)
    }

    /// `deadlock`: no action transition now or after any number of ticks.
    /// The complement is the least fixpoint
    /// `μZ. HasAction ∨ tick⁻¹(Z)` along the deterministic tick function;
    /// each state's tick chain is walked once, remembering the answers.
    fn deadlock(&mut self) -> Bits {
        #[derive(Clone, Copy, PartialEq)]
        enum Mark {
            Unknown,
            Walking,
            Deadlock,
            Live,
        }
        let n = self.n();
        let mut mark = vec![Mark::Unknown; n];
        let mut chain = Vec::new();
        for s in 0..n {
            chain.clear();
            let mut cur = s;
            let answer = loop {
                match mark[cur] {
                    Mark::Deadlock => break Mark::Deadlock,
                    Mark::Live => break Mark::Live,
                    // A cycle of ticks without actions (never more than a
                    // self-loop, as ticks only raise clocks): no action ever.
                    Mark::Walking => break Mark::Deadlock,
                    Mark::Unknown => {}
                }
                if self.g.has_action.contains(cur) {
                    break Mark::Live;
                }
                mark[cur] = Mark::Walking;
                chain.push(cur);
                match self.g.tick[cur] {
                    NONE => break Mark::Deadlock,
                    t => cur = t as usize,
                }
            };
            for &c in &chain {
                mark[c] = answer;
            }
            if mark[cur] == Mark::Unknown {
                mark[cur] = answer;
            }
        }
        Bits::from_fn(n, |s| mark[s] == Mark::Deadlock)
    }

    /// `Fair`: the states with a path with infinitely many ticks (fair
    /// `EG true`); all states when time divergence is off.
    pub(crate) fn fair_set(&mut self) -> Result<Bits, CheckError> {
        if !self.fair {
            return Ok(Bits::full(self.n()));
        }
        if let Some(f) = &self.fair_states {
            return Ok(f.clone());
        }
        let f = self.eg(&Bits::full(self.n()))?;
        self.fair_states = Some(f.clone());
        Ok(f)
    }

    /// `EX z = pre(z) = { s | some successor of s is in z }`.
    pub(crate) fn ex(&mut self, z: &Bits) -> Result<Bits, CheckError> {
        let n = self.n();
        let mut out = Bits::empty(n);
        for t in z.iter() {
            self.step()?;
            for &s in self.g.pred(t as u32) {
                out.insert(s as usize);
            }
        }
        Ok(out)
    }

    /// `E[p U q] = μZ. q ∨ (p ∧ pre Z)`: backward breadth-first search from
    /// `q` through predecessors in `p`.
    pub(crate) fn eu(&mut self, p: &Bits, q: &Bits) -> Result<Bits, CheckError> {
        let mut out = q.clone();
        let mut work: Vec<u32> = q.iter().map(|s| s as u32).collect();
        while let Some(t) = work.pop() {
            self.step()?;
            for &s in self.g.pred(t) {
                if p.contains(s as usize) && out.insert(s as usize) {
                    work.push(s);
                }
            }
        }
        Ok(out)
    }

    /// `EG z = νZ. z ∧ pre Z`, computed as: the states of `z` from which a
    /// path inside `z` reaches a nontrivial strongly connected component of
    /// the graph restricted to `z`, i.e. `E[z U Good]`. With time
    /// divergence a good component must also contain a tick edge, which
    /// makes this the fair `EG` (a path may then stay in the component
    /// forever, ticking infinitely often).
    pub(crate) fn eg(&mut self, z: &Bits) -> Result<Bits, CheckError> {
        let good = sccs(self.g, z, self.fair, self.budget)?.good;
        self.eu(z, &good)
    }
}
