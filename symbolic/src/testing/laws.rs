//! CTL laws: identities every correct engine satisfies, checked on one
//! engine by comparing the *number of reachable states* satisfying each
//! side (and the verdicts), not just the answer in the initial state.

use super::compare::{answer_of, Answer, Engine};
use super::print::query_text;
use super::shrink::shrink_by;
use super::{gen_case, Case, GenConfig};
use crate::check::{CheckError, Checker};
use crate::ctl::Formula;
use crate::model::Network;
use crate::syntax::ast::{Expr, Query};
use std::fmt;

/// An identity between two queries.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Law {
    /// Its name, as `A[] p == not E<> not p`.
    pub name: &'static str,
    /// The left side.
    pub lhs: Query,
    /// The right side.
    pub rhs: Query,
    /// Whether it also holds when path quantifiers range over time-divergent
    /// runs only (fair CTL). The fixpoint unfoldings (`E<> p == p or EX E<> p`)
    /// do not: a state without a divergent run satisfies no `E` formula.
    pub fair: bool,
}

fn bx(q: &Query) -> Box<Query> {
    Box::new(q.clone())
}
fn not(q: Query) -> Query {
    Query::Not(Box::new(q))
}
fn and(a: Query, b: Query) -> Query {
    Query::And(Box::new(a), Box::new(b))
}
fn or(a: Query, b: Query) -> Query {
    Query::Or(Box::new(a), Box::new(b))
}

/// The laws instantiated with `p` and `q`.
pub fn laws(p: &Query, q: &Query) -> Vec<Law> {
    let t = Query::Atom(Expr::Bool(true));
    let np = || not(p.clone());
    let nq = || not(q.clone());
    let law = |name, lhs, rhs, fair| Law {
        name,
        lhs,
        rhs,
        fair,
    };
    vec![
        law(
            "A[] p == not E<> not p",
            Query::Ag(bx(p)),
            not(Query::Ef(Box::new(np()))),
            true,
        ),
        law(
            "A<> p == not E[] not p",
            Query::Af(bx(p)),
            not(Query::Eg(Box::new(np()))),
            true,
        ),
        law(
            "A[p U q] == not (E[not q U (not p and not q)] or E[] not q)",
            Query::Au(bx(p), bx(q)),
            not(or(
                Query::Eu(Box::new(nq()), Box::new(and(np(), nq()))),
                Query::Eg(Box::new(nq())),
            )),
            true,
        ),
        law(
            "p --> q == A[] (p imply A<> q)",
            Query::LeadsTo(bx(p), bx(q)),
            Query::Ag(Box::new(Query::Imply(bx(p), Box::new(Query::Af(bx(q)))))),
            true,
        ),
        law(
            "EX p == not AX not p",
            Query::Ex(bx(p)),
            not(Query::Ax(Box::new(np()))),
            true,
        ),
        law(
            "E<> p == E[true U p]",
            Query::Ef(bx(p)),
            Query::Eu(Box::new(t.clone()), bx(p)),
            true,
        ),
        law(
            "A<> p == A[true U p]",
            Query::Af(bx(p)),
            Query::Au(Box::new(t), bx(p)),
            true,
        ),
        law(
            "not (p and q) == not p or not q",
            not(Query::And(bx(p), bx(q))),
            or(np(), nq()),
            true,
        ),
        law(
            "p imply q == not p or q",
            Query::Imply(bx(p), bx(q)),
            or(np(), q.clone()),
            true,
        ),
        law(
            "E<> p == p or EX E<> p",
            Query::Ef(bx(p)),
            or(p.clone(), Query::Ex(Box::new(Query::Ef(bx(p))))),
            false,
        ),
        law(
            "A<> p == p or AX A<> p",
            Query::Af(bx(p)),
            or(p.clone(), Query::Ax(Box::new(Query::Af(bx(p))))),
            false,
        ),
        law(
            "E[] p == p and EX E[] p",
            Query::Eg(bx(p)),
            and(p.clone(), Query::Ex(Box::new(Query::Eg(bx(p))))),
            false,
        ),
        law(
            "A[] p == p and AX A[] p",
            Query::Ag(bx(p)),
            and(p.clone(), Query::Ax(Box::new(Query::Ag(bx(p))))),
            false,
        ),
        law(
            "E[p U q] == q or (p and EX E[p U q])",
            Query::Eu(bx(p), bx(q)),
            or(
                q.clone(),
                and(p.clone(), Query::Ex(Box::new(Query::Eu(bx(p), bx(q))))),
            ),
            false,
        ),
        law(
            "A[p U q] == q or (p and AX A[p U q])",
            Query::Au(bx(p), bx(q)),
            or(
                q.clone(),
                and(p.clone(), Query::Ax(Box::new(Query::Au(bx(p), bx(q))))),
            ),
            false,
        ),
    ]
}

/// A law that an engine broke, or a count that does not add up.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct LawViolation {
    /// The law's name (or of the consistency check).
    pub law: String,
    /// The left side, as text.
    pub lhs: String,
    /// The right side, as text.
    pub rhs: String,
    /// The engine's answers for the left side.
    pub lhs_answer: String,
    /// The engine's answers for the right side.
    pub rhs_answer: String,
}

impl fmt::Display for LawViolation {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "law `{}` violated:\n  lhs `{}`: {}\n  rhs `{}`: {}",
            self.law, self.lhs, self.lhs_answer, self.rhs, self.rhs_answer
        )
    }
}

/// The verdict and satisfying count of `q`, reduced to what must agree.
fn answers(net: &Network, checker: &mut dyn Checker, q: &Query) -> (Answer, Answer) {
    let text = query_text(q);
    let f = match Formula::resolve(net, q) {
        Ok(f) => f,
        Err(e) => {
            let a = Answer::Query(e.to_string());
            return (a.clone(), a);
        }
    };
    let verdict = answer_of(&checker.check_formula(&text, &f), |v| {
        if v.holds {
            "holds".to_string()
        } else {
            "fails".to_string()
        }
    });
    let count = answer_of(&checker.count_satisfying(&f), |n| format!("{n} states"));
    (verdict, count)
}

fn same(a: &(Answer, Answer), b: &(Answer, Answer)) -> bool {
    let unknown = |x: &Answer| *x == Answer::Limit;
    let eq = |x: &Answer, y: &Answer| {
        unknown(x) || unknown(y) || (x == y && !matches!(x, Answer::Internal(_)))
    };
    eq(&a.0, &b.0) && eq(&a.1, &b.1)
}

/// Checks every law (only the [`fair`](Law::fair) ones when
/// `time_divergence`) for `p` and `q` on one checker of `net`, plus two
/// consistency checks: `count(p) + count(not p) == count(p or not p)`, and
/// `count(true) == explored_states()` (both count the space the checks
/// explore: the reduced one under the active-clock reduction). Model errors must be reported
/// alike on both sides; a work limit leaves a law unchecked. Returns how
/// many laws were checked.
pub fn check_laws(
    net: &Network,
    checker: &mut dyn Checker,
    p: &Query,
    q: &Query,
    time_divergence: bool,
) -> Result<usize, LawViolation> {
    let mut checked = 0;
    for law in laws(p, q) {
        if time_divergence && !law.fair {
            continue;
        }
        let l = answers(net, checker, &law.lhs);
        let r = answers(net, checker, &law.rhs);
        if !same(&l, &r) {
            return Err(LawViolation {
                law: law.name.to_string(),
                lhs: query_text(&law.lhs),
                rhs: query_text(&law.rhs),
                lhs_answer: format!("{}, {}", l.0, l.1),
                rhs_answer: format!("{}, {}", r.0, r.1),
            });
        }
        checked += 1;
    }

    // count(p) + count(not p) == count(p or not p), all under p's clock caps.
    let count =
        |checker: &mut dyn Checker, q: &Query| -> Option<Result<num_bigint::BigUint, CheckError>> {
            Formula::resolve(net, q)
                .ok()
                .map(|f| checker.count_satisfying(&f))
        };
    let excluded = or(p.clone(), not(p.clone()));
    if let (Some(Ok(a)), Some(Ok(b)), Some(Ok(all))) = (
        count(checker, p),
        count(checker, &not(p.clone())),
        count(checker, &excluded),
    ) {
        if &a + &b != all {
            return Err(LawViolation {
                law: "count(p) + count(not p) == count(p or not p)".into(),
                lhs: format!("{} + not ({})", query_text(p), query_text(p)),
                rhs: query_text(&excluded),
                lhs_answer: format!("{a} + {b}"),
                rhs_answer: format!("{all}"),
            });
        }
        checked += 1;
    }
    let t = Query::Atom(Expr::Bool(true));
    if let (Some(Ok(a)), Ok((b, _))) = (count(checker, &t), checker.explored_states()) {
        if a != b {
            return Err(LawViolation {
                law: "count(true) == explored_states()".into(),
                lhs: "true".into(),
                rhs: "explored_states()".into(),
                lhs_answer: a.to_string(),
                rhs_answer: b.to_string(),
            });
        }
        checked += 1;
    }
    Ok(checked)
}

/// A law campaign that found a violation.
#[derive(Clone, Debug)]
pub struct LawFailure {
    /// The seed of the case.
    pub seed: u64,
    /// The violation on the generated case.
    pub violation: LawViolation,
    /// The case shrunk while the same law stays violated (its two queries
    /// are `p` and `q`).
    pub shrunk: Case,
    /// The violation on the shrunk case.
    pub shrunk_violation: LawViolation,
}

impl fmt::Display for LawFailure {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "seed {}: {}\n\nreproduce with CLOCKSMITH_SEED={} CLOCKSMITH_CASES=1\n\n\
             shrunk to (queries are p and q):\n{}\n{}",
            self.seed, self.violation, self.seed, self.shrunk_violation, self.shrunk
        )
    }
}

/// The law check of one case (queries `p`, `q`); `None` when the case
/// cannot be run (it does not build).
fn law_check(
    case: &Case,
    engine: &Engine,
    time_divergence: bool,
) -> Option<Result<usize, LawViolation>> {
    let net = case.net.build().ok()?;
    let [p, q] = &case.queries[..] else {
        return None;
    };
    let mut checker = engine.checker(&net);
    Some(check_laws(&net, &mut *checker, p, q, time_divergence))
}

/// Checks the laws on `cases` generated cases from `first_seed` on (each
/// with two random queries `p` and `q` of depth ≤ 2, and no model errors),
/// on one engine; on a violation, shrinks the case. Returns the number of
/// laws checked.
pub fn run_law_campaign(
    first_seed: u64,
    cases: u64,
    config: &GenConfig,
    engine: &Engine,
    time_divergence: bool,
) -> Result<u64, Box<LawFailure>> {
    let config = GenConfig {
        queries: 2,
        query_depth: config.query_depth.min(2),
        ..config.clone()
    };
    let mut checked = 0;
    for seed in first_seed..first_seed.saturating_add(cases) {
        let case = gen_case(seed, &config);
        match law_check(&case, engine, time_divergence) {
            None => {
                let error = case.net.build().err().map(|e| e.to_string());
                let violation = LawViolation {
                    law: "the generated network builds".into(),
                    lhs: String::new(),
                    rhs: String::new(),
                    lhs_answer: error.unwrap_or_default(),
                    rhs_answer: String::new(),
                };
                return Err(Box::new(LawFailure {
                    seed,
                    violation: violation.clone(),
                    shrunk: case,
                    shrunk_violation: violation,
                }));
            }
            Some(Ok(n)) => checked += n as u64,
            Some(Err(violation)) => {
                let mut last = violation.clone();
                let (shrunk, _, _) = shrink_by(&case, |c| {
                    c.queries.len() == 2
                        && match law_check(c, engine, time_divergence) {
                            Some(Err(v)) if v.law == violation.law => {
                                last = v;
                                true
                            }
                            _ => false,
                        }
                });
                return Err(Box::new(LawFailure {
                    seed,
                    violation,
                    shrunk,
                    shrunk_violation: last,
                }));
            }
        }
    }
    Ok(checked)
}
