//! Value queries on the reachable set: the extremum of each expression by
//! a binary search on thresholds. `sup` is the largest `k` for which
//! `reach ∧ cond ∧ e >= k` is not empty (`inf` the smallest with
//! `e <= k`), `k` ranging over the expression's interval (a clock's: 0 to
//! its cap); each probe is one atom's satisfaction set, so a query costs
//! about `log2` of the interval's width in atom evaluations. The witness
//! is that of `E<> (cond && e == value)`, read off the reachability layers.

use super::checker::{SymbolicChecker, Want};
use super::work::Work;
use crate::check::space::SpaceKey;
use crate::check::{CheckError, ExprValue, ValueBound, Verdict};
use crate::ctl::{Formula, ValueExpr, ValueQuery};
use crate::model::Expr;
use crate::syntax::ast::{BinOp, Extremum};

impl SymbolicChecker {
    /// [`Checker::check_value`](crate::check::Checker::check_value) on the
    /// space `key`, its witnesses lifted to the full space.
    pub(super) fn values(
        &mut self,
        key: &SpaceKey,
        text: &str,
        q: &ValueQuery,
    ) -> Result<Verdict, CheckError> {
        let mut work = Work::new(&self.options);
        let inside = self.nonempty(key, &q.condition, &mut work)?;
        let mut values = Vec::with_capacity(q.exprs.len());
        for i in 0..q.exprs.len() {
            let expr = q.expr_text(&self.net, i);
            if !inside {
                values.push(ExprValue::new(&self.net, expr, None, None));
                continue;
            }
            let v = self.extremum(key, q, i, &mut work)?;
            let reaching = q
                .reaching(i, v)
                .ok_or_else(|| CheckError::Internal("value query: no expression".into()))?;
            let (_, _, trace) = self.run_check(key, &reaching, &mut work, Want::Reaching)?;
            let Some((_, trace)) = trace else {
                return Err(CheckError::Internal(format!(
                    "symbolic checker: no run reaches {expr} = {v} for `{text}`"
                )));
            };
            let trace = key.lift(&self.net, trace)?;
            let bound = ValueBound::of(&q.exprs[i], v, &key.caps);
            values.push(ExprValue::new(&self.net, expr, Some(bound), Some(trace)));
        }
        let count = self.reachable_count(key)?;
        let stats = self.finish_stats(&work);
        let mut verdict = Verdict::of_values(&self.net, text, values, count, stats);
        verdict.space = key.space();
        Ok(verdict)
    }

    /// The extremum of expression `i` over the reachable states where the
    /// condition holds (there are some).
    fn extremum(
        &mut self,
        key: &SpaceKey,
        q: &ValueQuery,
        i: usize,
        work: &mut Work,
    ) -> Result<i64, CheckError> {
        let (lo, hi) = q
            .range(&self.net, i, &key.caps)
            .ok_or_else(|| CheckError::Internal("value query: no expression".into()))?;
        let e = &q.exprs[i];
        let (op, beyond) = match q.extremum {
            Extremum::Sup => (BinOp::Ge, hi.checked_add(1)),
            Extremum::Inf => (BinOp::Le, lo.checked_sub(1)),
        };
        // Every state has a value in [lo, hi]: the interval analysis is
        // sound, and a probe past it finding a state would be a bug.
        if let Some(k) = beyond {
            if self.nonempty(key, &threshold(q, e, op, k), work)? {
                return Err(CheckError::Internal(format!(
                    "value query: `{}` takes a value outside its interval [{lo}, {hi}]",
                    q.expr_text(&self.net, i)
                )));
            }
        }
        // The answer lies in [low, high]; probes keep it there.
        let (mut low, mut high) = (lo as i128, hi as i128);
        while low < high {
            let (mid, found) = match q.extremum {
                Extremum::Sup => {
                    let mid = low + (high - low + 1) / 2;
                    (
                        mid,
                        self.nonempty(key, &threshold(q, e, op, mid as i64), work)?,
                    )
                }
                Extremum::Inf => {
                    let mid = low + (high - low) / 2;
                    (
                        mid,
                        self.nonempty(key, &threshold(q, e, op, mid as i64), work)?,
                    )
                }
            };
            match (q.extremum, found) {
                (Extremum::Sup, true) => low = mid,
                (Extremum::Sup, false) => high = mid - 1,
                (Extremum::Inf, true) => high = mid,
                (Extremum::Inf, false) => low = mid + 1,
            }
        }
        Ok(low as i64)
    }

    /// Whether some reachable state of `key`'s space satisfies `e`.
    fn nonempty(&mut self, key: &SpaceKey, e: &Expr, work: &mut Work) -> Result<bool, CheckError> {
        let f = Formula::Atom(e.clone());
        let (set, _, _) = self.run_check(key, &f, work, Want::Set)?;
        let set = set.ok_or_else(|| CheckError::Internal("no satisfaction set".into()))?;
        Ok(!set.is_empty())
    }
}

/// `cond && e op k`, `cond` being `q`'s condition.
fn threshold(q: &ValueQuery, e: &ValueExpr, op: BinOp, k: i64) -> Expr {
    let cmp = match e {
        ValueExpr::Int(e) => Expr::Binary(op, Box::new(e.clone()), Box::new(Expr::Const(k))),
        ValueExpr::Clock(c) => Expr::ClockCmp {
            clock: *c,
            op,
            bound: Box::new(Expr::Const(k)),
        },
    };
    Expr::Binary(BinOp::And, Box::new(q.condition.clone()), Box::new(cmp))
}
