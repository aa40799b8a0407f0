//! Witnesses and counterexamples: shortest paths (breadth-first) and
//! lassos, for the outermost operator of a formula, using the labels of its
//! subformulas.
//!
//! | query | trace |
//! |---|---|
//! | `E<> q`, `E[p U q]`, `EX q` holding | shortest path to a `q` state (through `p`) |
//! | `A[] p`, `AX p` failing | shortest path to a `¬p` state |
//! | `E[] p` holding, `A<> q` failing | lasso: a shortest path to a cycle inside `p` (`¬q`) |
//! | `A[p U q]` failing | path through `¬q` to `¬p ∧ ¬q`, else a lasso inside `¬q` |
//! | `p --> q` failing | shortest path to a `p` state from which a lasso avoids `q` |
//! | `not f` | `f`'s trace, its kind flipped |
//!
//! With time divergence, a path ends in a state that has a fair path, and
//! a lasso's cycle contains a tick.

use super::bits::Bits;
use super::graph::NONE;
use super::label::Labeller;
use super::scc::sccs;
use crate::check::{CheckError, TraceKind};
use crate::ctl::Formula;

/// A trace as state ids, before its transitions are found.
#[derive(Debug)]
pub(crate) struct Evidence {
    pub(crate) kind: TraceKind,
    pub(crate) ids: Vec<u32>,
    pub(crate) loop_start: Option<usize>,
}

fn flip(k: TraceKind) -> TraceKind {
    match k {
        TraceKind::Witness => TraceKind::Counterexample,
        TraceKind::Counterexample => TraceKind::Witness,
    }
}

fn missing(what: &str) -> CheckError {
    CheckError::Internal(format!(
        "explicit checker: no {what} found although the labels say there is one"
    ))
}

impl Labeller<'_> {
    /// The trace showing why `f` holds (`holds`) or fails in the initial
    /// state, where the outermost operator has one.
    pub(crate) fn evidence(
        &mut self,
        f: &Formula,
        holds: bool,
    ) -> Result<Option<Evidence>, CheckError> {
        use TraceKind::{Counterexample, Witness};
        let n = self.g.len();
        let finite = |kind, ids: Option<Vec<u32>>, what: &str| {
            ids.map(|ids| Evidence {
                kind,
                ids,
                loop_start: None,
            })
            .ok_or_else(|| missing(what))
        };
        Ok(Some(match (f, holds) {
            (Formula::Not(a), h) => {
                return Ok(self.evidence(a, !h)?.map(|e| Evidence {
                    kind: flip(e.kind),
                    ..e
                }))
            }
            (Formula::Ef(a), true) => {
                let q = self.label(a)?.and(&self.fair_set()?);
                finite(
                    Witness,
                    self.path(self.start, &Bits::full(n), &q),
                    "witness",
                )?
            }
            (Formula::Ag(a), false) => {
                let bad = self.label(a)?.not().and(&self.fair_set()?);
                finite(
                    Counterexample,
                    self.path(self.start, &Bits::full(n), &bad),
                    "counterexample",
                )?
            }
            (Formula::Ex(a), true) => {
                let q = self.label(a)?.and(&self.fair_set()?);
                finite(Witness, self.next(&q), "witness")?
            }
            (Formula::Ax(a), false) => {
                let bad = self.label(a)?.not().and(&self.fair_set()?);
                finite(Counterexample, self.next(&bad), "counterexample")?
            }
            (Formula::Eu(a, b), true) => {
                let p = self.label(a)?;
                let q = self.label(b)?.and(&self.fair_set()?);
                finite(Witness, self.path(self.start, &p, &q), "witness")?
            }
            (Formula::Au(a, b), false) => {
                let not_q = self.label(b)?.not();
                let stuck = self.label(a)?.not().and(&not_q).and(&self.fair_set()?);
                match self.path(self.start, &not_q, &stuck) {
                    Some(ids) => Evidence {
                        kind: Counterexample,
                        ids,
                        loop_start: None,
                    },
                    None => self.lasso(self.start, &not_q, Counterexample)?,
                }
            }
            (Formula::Eg(a), true) => {
                let z = self.label(a)?;
                self.lasso(self.start, &z, Witness)?
            }
            (Formula::Af(a), false) => {
                let z = self.label(a)?.not();
                self.lasso(self.start, &z, Counterexample)?
            }
            (Formula::LeadsTo(a, b), false) => {
                let at = self.leads_to_fails_at(a, b)?;
                let prefix = self
                    .path(self.start, &Bits::full(n), &at)
                    .ok_or_else(|| missing("counterexample"))?;
                let start = prefix.len() - 1;
                let not_q = self.label(b)?.not();
                let tail = self.lasso(prefix[start], &not_q, Counterexample)?;
                let mut ids = prefix;
                ids.extend_from_slice(&tail.ids[1..]);
                Evidence {
                    kind: Counterexample,
                    ids,
                    loop_start: tail.loop_start.map(|k| k + start),
                }
            }
            _ => return Ok(None),
        }))
    }

    /// `[initial, s]` for the first successor `s` of the initial state
    /// evidence starts from in `target`.
    fn next(&self, target: &Bits) -> Option<Vec<u32>> {
        let s = self
            .g
            .succ(self.start)
            .iter()
            .find(|&&s| target.contains(s as usize))?;
        Some(vec![self.start, *s])
    }

    /// A shortest path from `from` to a state of `target` whose states
    /// before the last are in `through` (`from` itself is not checked;
    /// the path is `[from]` if `from` is in `target`).
    fn path(&self, from: u32, through: &Bits, target: &Bits) -> Option<Vec<u32>> {
        if target.contains(from as usize) {
            return Some(vec![from]);
        }
        self.path_excluding_start(from, through, target)
    }

    /// A shortest path of at least one step from `from` to `target`.
    fn path_excluding_start(&self, from: u32, through: &Bits, target: &Bits) -> Option<Vec<u32>> {
        let n = self.g.len();
        let mut parent = vec![NONE; n];
        let mut queue = std::collections::VecDeque::from([from]);
        let mut seen = Bits::empty(n);
        seen.insert(from as usize);
        while let Some(v) = queue.pop_front() {
            for &w in self.g.succ(v) {
                if target.contains(w as usize) {
                    let mut path = vec![w, v];
                    let mut cur = v;
                    while cur != from {
                        cur = parent[cur as usize];
                        path.push(cur);
                    }
                    path.reverse();
                    return Some(path);
                }
                if through.contains(w as usize) && seen.insert(w as usize) {
                    parent[w as usize] = v;
                    queue.push_back(w);
                }
            }
        }
        None
    }

    /// A lasso from `from` staying in `z` forever (with a tick on the cycle
    /// under time divergence): a shortest path inside `z` to a good
    /// component, then a cycle in it through the state reached.
    fn lasso(&mut self, from: u32, z: &Bits, kind: TraceKind) -> Result<Evidence, CheckError> {
        let n = self.g.len();
        let scc = sccs(self.g, z, self.fair, self.budget)?;
        let prefix = self
            .path(from, z, &scc.good)
            .ok_or_else(|| missing("lasso"))?;
        let u = prefix[prefix.len() - 1];
        let c = scc.comp[u as usize];
        let in_comp = Bits::from_fn(n, |k| scc.comp[k] == c);
        let just_u = Bits::from_fn(n, |k| k == u as usize);
        let cycle = if self.fair {
            // u ... a, the tick a -> b inside the component, then b ... u.
            let tails = Bits::from_fn(n, |k| {
                let t = self.g.tick[k];
                scc.comp[k] == c && t != NONE && scc.comp[t as usize] == c
            });
            let to_tail = self
                .path(u, &in_comp, &tails)
                .ok_or_else(|| missing("fair cycle"))?;
            let b = self.g.tick[to_tail[to_tail.len() - 1] as usize];
            let back = self
                .path(b, &in_comp, &just_u)
                .ok_or_else(|| missing("fair cycle"))?;
            to_tail.into_iter().chain(back).collect::<Vec<_>>()
        } else {
            self.path_excluding_start(u, &in_comp, &just_u)
                .ok_or_else(|| missing("cycle"))?
        };
        let loop_start = prefix.len() - 1;
        let mut ids = prefix;
        ids.extend_from_slice(&cycle[1..]);
        Ok(Evidence {
            kind,
            ids,
            loop_start: Some(loop_start),
        })
    }
}
