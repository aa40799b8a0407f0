//! Formulas to satisfaction sets: one case per operator of [`Formula`].

use super::fixpoint::Fixpoints;
use super::work::Fail;
use crate::ctl::Formula;
use crate::encode::expr::{Env, Evaluator};
use crate::relation::StateSet;
use std::collections::HashMap;

/// The satisfaction set of `f`, memoised per formula.
pub(super) fn sat(
    fx: &mut Fixpoints<'_>,
    ev: &Evaluator<'_>,
    memo: &mut HashMap<Formula, StateSet>,
    f: &Formula,
) -> Result<StateSet, Fail> {
    if let Some(s) = memo.get(f) {
        return Ok(s.clone());
    }
    let m = fx.m;
    let mut sub = |g: &Formula, fx: &mut Fixpoints<'_>| sat(fx, ev, memo, g);
    let s = match f {
        Formula::Atom(e) => {
            let (v, fault) = ev.eval_bool(e, &Env::default(), &vec![])?;
            // A query atom that faults in a reachable state is a model
            // error, as for the explicit checker (`FaultSite::Query`).
            let bad = StateSet::from_bdd(fault).intersect(m, fx.reach)?;
            if !bad.is_empty() {
                return Err(Fail::QueryFault {
                    atom: Box::new(e.clone()),
                    bad,
                });
            }
            StateSet::from_bdd(v).intersect(m, fx.reach)?
        }
        Formula::Deadlock => fx.deadlock()?,
        Formula::Not(a) => {
            let a = sub(a, fx)?;
            fx.not(&a)?
        }
        Formula::And(a, b) => {
            let a = sub(a, fx)?;
            let b = sub(b, fx)?;
            a.intersect(m, &b)?
        }
        Formula::Or(a, b) => {
            let a = sub(a, fx)?;
            let b = sub(b, fx)?;
            a.union(m, &b)?
        }
        Formula::Imply(a, b) => {
            let a = sub(a, fx)?;
            let b = sub(b, fx)?;
            fx.not(&a)?.union(m, &b)?
        }
        Formula::Ex(a) => {
            let a = sub(a, fx)?;
            fx.ex(&a)?
        }
        Formula::Ax(a) => {
            let a = sub(a, fx)?;
            fx.ax(&a)?
        }
        Formula::Ef(a) => {
            let a = sub(a, fx)?;
            fx.ef(&a)?
        }
        Formula::Af(a) => {
            let a = sub(a, fx)?;
            fx.af(&a)?
        }
        Formula::Eg(a) => {
            let a = sub(a, fx)?;
            fx.eg(&a)?
        }
        Formula::Ag(a) => {
            let a = sub(a, fx)?;
            fx.ag(&a)?
        }
        Formula::Eu(a, b) => {
            let a = sub(a, fx)?;
            let b = sub(b, fx)?;
            fx.eu(&a, &b)?
        }
        Formula::Au(a, b) => {
            let a = sub(a, fx)?;
            let b = sub(b, fx)?;
            fx.au(&a, &b)?
        }
        Formula::LeadsTo(a, b) => {
            let a = sub(a, fx)?;
            let b = sub(b, fx)?;
            fx.leads_to(&a, &b)?
        }
    };
    memo.insert(f.clone(), s.clone());
    Ok(s)
}

/// Whether the initial state satisfies `f`. At the top of the formula,
/// `E<> φ`, `A[] φ` and `φ --> ψ` are answered from the reachable set
/// instead of by a backward fixpoint: every state of `Reach` is reachable
/// from the initial state, so `init ∈ EF φ` iff `φ ∩ Fair ≠ ∅`, and
/// `init ∈ AG φ` iff `¬φ ∩ Fair = ∅`. On a long run (the line tracer's 948
/// states are 948 layers) the fixpoint would take one iteration per layer.
pub(super) fn holds_initially(
    fx: &mut Fixpoints<'_>,
    ev: &Evaluator<'_>,
    memo: &mut HashMap<Formula, StateSet>,
    f: &Formula,
    init: &StateSet,
) -> Result<bool, Fail> {
    let m = fx.m;
    match f {
        Formula::Ef(p) => {
            let sp = sat(fx, ev, memo, p)?;
            Ok(!fx.fair_part(&sp)?.is_empty())
        }
        Formula::Ag(p) => {
            let sp = sat(fx, ev, memo, p)?;
            let bad = fx.not(&sp)?;
            Ok(fx.fair_part(&bad)?.is_empty())
        }
        // `φ --> ψ = AG (¬φ ∪ AF ψ)`: no reachable fair state in `φ ∖ AF ψ`.
        Formula::LeadsTo(p, q) => {
            let sp = sat(fx, ev, memo, p)?;
            let afq = sat(fx, ev, memo, &Formula::Af(q.clone()))?;
            let bad = sp.minus(m, &afq)?;
            Ok(fx.fair_part(&bad)?.is_empty())
        }
        // Both sides, even where the first fails: a query atom that faults
        // in a reachable state is a model error wherever it stands.
        Formula::And(a, b) => {
            let a = holds_initially(fx, ev, memo, a, init)?;
            let b = holds_initially(fx, ev, memo, b, init)?;
            Ok(a && b)
        }
        _ => {
            let s = sat(fx, ev, memo, f)?;
            Ok(init.is_subset(m, &s)?)
        }
    }
}
