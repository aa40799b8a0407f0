//! CTL on the explicit checker against a naive oracle: random formulas,
//! and for each the number of reachable states satisfying it, computed by
//! the checker and by textbook fixpoint iteration over a graph built here
//! from `Semantics::successors` (sharing no code with the checker's graph,
//! labelling, components or traces).

use crate::common;
use clocksmith_symbolic::check::{Checker, Options};
use clocksmith_symbolic::ctl::Formula;
use clocksmith_symbolic::explicit::ExplicitChecker;
use clocksmith_symbolic::model::{Network, NetworkBuilder};
use clocksmith_symbolic::semantics::{Semantics, State, Transition};
use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};
use std::collections::HashMap;

type Set = Vec<bool>;

/// The reachable graph, naively: successor lists, with a tick flag per
/// edge, and a self-loop (not a tick) on every time-lock.
struct Naive {
    sem_states: Vec<State>,
    succ: Vec<Vec<(usize, bool)>>,
    deadlock: Set,
}

impl Naive {
    fn new(net: &Network, caps: &[i64]) -> Naive {
        let sem = Semantics::with_caps(net, caps);
        let mut index = HashMap::new();
        let mut states = vec![sem.initial()];
        index.insert(sem.initial(), 0usize);
        let mut succ = Vec::new();
        let mut k = 0;
        while k < states.len() {
            let s = states[k].clone();
            let mut out = Vec::new();
            for (t, u) in sem.successors(&s).unwrap() {
                let id = *index.entry(u.clone()).or_insert_with(|| {
                    states.push(u);
                    states.len() - 1
                });
                out.push((id, t == Transition::Tick));
            }
            if out.is_empty() {
                out.push((k, false));
            }
            succ.push(out);
            k += 1;
        }
        let deadlock = states.iter().map(|s| sem.is_deadlock(s).unwrap()).collect();
        Naive {
            sem_states: states,
            succ,
            deadlock,
        }
    }

    fn n(&self) -> usize {
        self.succ.len()
    }

    fn ex(&self, z: &Set) -> Set {
        self.succ
            .iter()
            .map(|o| o.iter().any(|&(t, _)| z[t]))
            .collect()
    }

    fn ax(&self, z: &Set) -> Set {
        self.succ
            .iter()
            .map(|o| o.iter().all(|&(t, _)| z[t]))
            .collect()
    }

    /// States with a tick edge into `z`.
    fn ex_tick(&self, z: &Set) -> Set {
        self.succ
            .iter()
            .map(|o| o.iter().any(|&(t, tick)| tick && z[t]))
            .collect()
    }

    fn lfp(&self, f: impl Fn(&Set) -> Set) -> Set {
        let mut z = vec![false; self.n()];
        loop {
            let next = f(&z);
            if next == z {
                return z;
            }
            z = next;
        }
    }

    fn gfp(&self, f: impl Fn(&Set) -> Set) -> Set {
        let mut z = vec![true; self.n()];
        loop {
            let next = f(&z);
            if next == z {
                return z;
            }
            z = next;
        }
    }

    fn eu(&self, p: &Set, q: &Set) -> Set {
        self.lfp(|z| or(q, &and(p, &self.ex(z))))
    }

    /// Fair EG (infinitely many ticks), Emerson–Lei:
    /// `νZ. E[p U (p ∧ EX_tick Z)]`.
    fn eg_fair(&self, p: &Set) -> Set {
        self.gfp(|z| {
            let t = and(p, &self.ex_tick(z));
            self.eu(p, &t)
        })
    }

    fn eval(&self, f: &Formula, fair: bool, atoms: &HashMap<Formula, Set>) -> Set {
        let ev = |g: &Formula| self.eval(g, fair, atoms);
        let all = vec![true; self.n()];
        if fair {
            let fair_set = self.eg_fair(&all);
            let ef = |q: &Set| self.eu(&all, &and(q, &fair_set));
            let eg = |p: &Set| self.eg_fair(p);
            return match f {
                Formula::Atom(_) => atoms[f].clone(),
                Formula::Deadlock => self.deadlock.clone(),
                Formula::Not(a) => not(&ev(a)),
                Formula::And(a, b) => and(&ev(a), &ev(b)),
                Formula::Or(a, b) => or(&ev(a), &ev(b)),
                Formula::Imply(a, b) => or(&not(&ev(a)), &ev(b)),
                Formula::Ex(a) => self.ex(&and(&ev(a), &fair_set)),
                Formula::Ax(a) => not(&self.ex(&and(&not(&ev(a)), &fair_set))),
                Formula::Ef(a) => ef(&ev(a)),
                Formula::Af(a) => not(&eg(&not(&ev(a)))),
                Formula::Eg(a) => eg(&ev(a)),
                Formula::Ag(a) => not(&ef(&not(&ev(a)))),
                Formula::Eu(a, b) => self.eu(&ev(a), &and(&ev(b), &fair_set)),
                Formula::Au(a, b) => {
                    let (p, q) = (ev(a), ev(b));
                    let stuck = and(&and(&not(&p), &not(&q)), &fair_set);
                    not(&or(&self.eu(&not(&q), &stuck), &eg(&not(&q))))
                }
                Formula::LeadsTo(a, b) => {
                    let af_q = not(&eg(&not(&ev(b))));
                    not(&ef(&not(&or(&not(&ev(a)), &af_q))))
                }
            };
        }
        match f {
            Formula::Atom(_) => atoms[f].clone(),
            Formula::Deadlock => self.deadlock.clone(),
            Formula::Not(a) => not(&ev(a)),
            Formula::And(a, b) => and(&ev(a), &ev(b)),
            Formula::Or(a, b) => or(&ev(a), &ev(b)),
            Formula::Imply(a, b) => or(&not(&ev(a)), &ev(b)),
            Formula::Ex(a) => self.ex(&ev(a)),
            Formula::Ax(a) => self.ax(&ev(a)),
            Formula::Ef(a) => self.eu(&all, &ev(a)),
            Formula::Af(a) => {
                let q = ev(a);
                self.lfp(|z| or(&q, &self.ax(z)))
            }
            Formula::Eg(a) => {
                let p = ev(a);
                self.gfp(|z| and(&p, &self.ex(z)))
            }
            Formula::Ag(a) => {
                let p = ev(a);
                self.gfp(|z| and(&p, &self.ax(z)))
            }
            Formula::Eu(a, b) => self.eu(&ev(a), &ev(b)),
            Formula::Au(a, b) => {
                let (p, q) = (ev(a), ev(b));
                self.lfp(|z| or(&q, &and(&p, &self.ax(z))))
            }
            Formula::LeadsTo(a, b) => {
                let (p, q) = (ev(a), ev(b));
                let af_q = self.lfp(|z| or(&q, &self.ax(z)));
                let inv = or(&not(&p), &af_q);
                self.gfp(|z| and(&inv, &self.ax(z)))
            }
        }
    }
}

fn not(a: &Set) -> Set {
    a.iter().map(|x| !x).collect()
}
fn and(a: &Set, b: &Set) -> Set {
    a.iter().zip(b).map(|(x, y)| *x && *y).collect()
}
fn or(a: &Set, b: &Set) -> Set {
    a.iter().zip(b).map(|(x, y)| *x || *y).collect()
}

fn random_formula(rng: &mut StdRng, depth: u32, atoms: &[Formula]) -> Formula {
    if depth == 0 || rng.random_bool(0.25) {
        return if rng.random_bool(0.1) {
            Formula::Deadlock
        } else {
            atoms[rng.random_range(0..atoms.len())].clone()
        };
    }
    let op = rng.random_range(0..13);
    let mut sub = || Box::new(random_formula(rng, depth - 1, atoms));
    match op {
        0 => Formula::Not(sub()),
        1 => Formula::And(sub(), sub()),
        2 => Formula::Or(sub(), sub()),
        3 => Formula::Imply(sub(), sub()),
        4 => Formula::Ex(sub()),
        5 => Formula::Ax(sub()),
        6 => Formula::Ef(sub()),
        7 => Formula::Af(sub()),
        8 => Formula::Eg(sub()),
        9 => Formula::Ag(sub()),
        10 => Formula::Eu(sub(), sub()),
        11 => Formula::Au(sub(), sub()),
        _ => Formula::LeadsTo(sub(), sub()),
    }
}

/// Checks `count` random formulas over `atoms` (query text) on `net`, with
/// and without time divergence, against the oracle.
fn agree_on_random_formulas(net: &Network, atoms: &[&str], count: usize, seed: u64) {
    let atoms: Vec<Formula> = atoms
        .iter()
        .map(|a| Formula::parse(net, a).unwrap_or_else(|e| panic!("{a}: {e}")))
        .collect();
    for fair in [false, true] {
        let mut c =
            ExplicitChecker::with_options(net, Options::new().full_space().time_divergence(fair))
                .unwrap();
        c.reachable_states().unwrap();
        let naive = Naive::new(net, c.caps());
        assert_eq!(c.reachable_states().unwrap(), naive.n().into());
        let sem = Semantics::with_caps(net, c.caps());
        let atom_sets: HashMap<Formula, Set> = atoms
            .iter()
            .map(|f| {
                let Formula::Atom(e) = f else {
                    panic!("atoms must be propositional")
                };
                let set = naive
                    .sem_states
                    .iter()
                    .map(|s| sem.eval(e, s).unwrap() != 0)
                    .collect();
                (f.clone(), set)
            })
            .collect();
        let mut rng = StdRng::seed_from_u64(seed);
        for _ in 0..count {
            let f = random_formula(&mut rng, 4, &atoms);
            let expected = naive.eval(&f, fair, &atom_sets);
            let got = c.count_satisfying(&f).unwrap();
            let want = expected.iter().filter(|x| **x).count();
            assert_eq!(got, want.into(), "fair = {fair}: {}", f.display(net));
            let v = c.check_formula("random", &f).unwrap();
            assert_eq!(v.holds, expected[0], "fair = {fair}: {}", f.display(net));
        }
    }
}

#[test]
fn random_formulas_on_fischer() {
    let net = common::fischer(2, 2, true);
    agree_on_random_formulas(
        &net,
        &["P(1).cs", "P(2).req", "id == 1", "P(1).x > 1", "P(2).wait"],
        150,
        1,
    );
}

#[test]
fn random_formulas_on_a_model_with_zeno_loops_and_time_locks() {
    let mut b = NetworkBuilder::new();
    b.int("n", 0, 3, 0);
    let p = b.automaton("P");
    p.clock("x");
    p.location("A").initial().invariant("x <= 2");
    p.location("B");
    p.location("Stuck").invariant("x <= 1");
    p.location("U").urgent();
    p.edge("A", "A").guard("n < 3").update("n = n + 1");
    p.edge("A", "B").guard("x >= 1");
    p.edge("B", "A").guard("x >= 3").update("x = 0; n = 0");
    p.edge("B", "Stuck").guard("n == 2").update("x = 0");
    p.edge("A", "U").guard("n == 3");
    p.edge("U", "B");
    let net = b.build().unwrap();
    agree_on_random_formulas(
        &net,
        &["P.A", "P.B", "n == 2", "P.x >= 2", "P.Stuck", "P.U"],
        200,
        2,
    );
}

#[test]
fn shared_subformulas_and_the_ctl_laws() {
    let net = common::fischer(2, 2, false);
    let mut c = ExplicitChecker::new(&net).unwrap();
    let count = |c: &mut ExplicitChecker, q: &str| {
        let f = Formula::parse(&net, q).unwrap();
        c.count_satisfying(&f).unwrap()
    };
    let laws = [
        ("A[] P(1).wait", "not E<> not P(1).wait"),
        ("A<> P(1).cs", "not E[] not P(1).cs"),
        ("AX P(1).req", "not EX not P(1).req"),
        (
            "A[P(1).A U P(1).req]",
            "not (E[not P(1).req U (not P(1).A and not P(1).req)] or E[] not P(1).req)",
        ),
        ("P(1).req --> P(1).cs", "A[] (P(1).req imply A<> P(1).cs)"),
        ("E<> P(1).cs", "E[true U P(1).cs]"),
    ];
    for (a, b) in laws {
        assert_eq!(count(&mut c, a), count(&mut c, b), "{a}  vs  {b}");
    }
}
