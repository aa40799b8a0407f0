//! Value queries resolved against a network: `sup{cond}: e1, e2` and
//! `inf{cond}: e`, UPPAAL's questions for the largest or smallest value of
//! each expression over the reachable states where `cond` holds.

use crate::model::resolve::{Context, Resolver};
use crate::model::{ClockId, Expr, ModelError, Network, Type};
use crate::syntax::ast::{self, BinOp, Extremum};
use std::collections::BTreeSet;
use std::fmt;

use super::{Formula, QueryError};

/// One expression of a [`ValueQuery`].
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub enum ValueExpr {
    /// An integer or boolean state expression without clocks (booleans
    /// are 0 and 1).
    Int(Expr),
    /// A clock on its own.
    Clock(ClockId),
}

/// A value query: the extremum of each expression over the reachable states
/// where the condition holds.
///
/// # Clocks
///
/// A clock is tracked up to its cap, the largest constant it is compared
/// with (in the model and in the condition) + 1; every value above the
/// largest constant looks the same to every guard and invariant, so the
/// capped value stands for "at least the cap". A value query therefore
/// reports a clock's extremum exactly when it lies below the cap, and as
/// [`ValueBound::AtLeast`](crate::check::ValueBound::AtLeast) the cap
/// otherwise: `sup: x` is `>= 6` where `x` can pass its largest constant 5
/// (it may grow without bound), as UPPAAL prints `sup: x >= c` where its
/// zones are extrapolated. A larger constant in the condition raises the
/// cap (`sup{x <= 1000 || true}: x` is exact up to 1000). A clock standing
/// alone as an expression raises no cap: asking for its value does not
/// change the space it is asked on.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct ValueQuery {
    /// `sup` or `inf`.
    pub extremum: Extremum,
    /// The condition (`true` when the query has none).
    pub condition: Expr,
    /// The expressions, at least one.
    pub exprs: Vec<ValueExpr>,
}

/// A resolved question: a formula or a value query.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub enum Question {
    /// A CTL formula.
    Formula(Formula),
    /// A value query.
    Value(ValueQuery),
}

impl Question {
    /// Parses and resolves a question against `net`.
    pub fn parse(net: &Network, text: &str) -> Result<Question, QueryError> {
        Ok(Question::resolve(
            net,
            &crate::syntax::parse_question(text)?,
        )?)
    }

    /// Resolves a parsed question against `net`.
    pub fn resolve(net: &Network, q: &ast::Question) -> Result<Question, ModelError> {
        Ok(match q {
            ast::Question::Formula(f) => Question::Formula(Formula::resolve(net, f)?),
            ast::Question::Value(v) => Question::Value(ValueQuery::resolve(net, v)?),
        })
    }
}

impl ValueQuery {
    /// Parses and resolves a value query against `net`.
    pub fn parse(net: &Network, text: &str) -> Result<ValueQuery, QueryError> {
        Ok(ValueQuery::resolve(
            net,
            &crate::syntax::parse_value_query(text)?,
        )?)
    }

    /// Resolves a parsed value query against `net`.
    pub fn resolve(net: &Network, q: &ast::ValueQuery) -> Result<ValueQuery, ModelError> {
        let mut r = Resolver::new(net, &net.global_scope, None, "query".into(), Context::Query);
        let condition = match &q.condition {
            Some(c) => r.boolean(c)?,
            None => Expr::Const(1),
        };
        let exprs = q
            .exprs
            .iter()
            .map(|e| value_expr(&mut r, e))
            .collect::<Result<_, _>>()?;
        Ok(ValueQuery {
            extremum: q.extremum,
            condition,
            exprs,
        })
    }

    /// The condition as a formula (an atom).
    pub fn condition_formula(&self) -> Formula {
        Formula::Atom(self.condition.clone())
    }

    /// The clock caps this query is asked with, indexed by clock: the
    /// model's own, raised by the constants the condition and the
    /// expressions compare clocks with (as a formula's are,
    /// [`Formula::clock_caps`]); a clock standing alone raises none.
    pub fn clock_caps(&self, net: &Network) -> Vec<i64> {
        let mut caps = self.condition_formula().clock_caps(net);
        for e in &self.exprs {
            if let ValueExpr::Int(e) = e {
                let raised = Formula::Atom(e.clone()).clock_caps(net);
                for (cap, r) in caps.iter_mut().zip(raised) {
                    *cap = (*cap).max(r);
                }
            }
        }
        caps
    }

    /// The clocks this query reads: the condition's and the expressions'
    /// (the active-clock reduction keeps them).
    pub fn clocks(&self, net: &Network) -> BTreeSet<ClockId> {
        let mut out = self.condition_formula().clocks(net);
        for e in &self.exprs {
            match e {
                ValueExpr::Clock(c) => {
                    out.insert(*c);
                }
                ValueExpr::Int(e) => out.extend(crate::model::ActiveClocks::mentioned(net, e)),
            }
        }
        out
    }

    /// `E<> (cond && e == value)`: the formula whose witness reaches a
    /// state where expression `i` takes `value` (on a capped clock, the
    /// capped value).
    pub fn reaching(&self, i: usize, value: i64) -> Option<Formula> {
        let is_value = match self.exprs.get(i)? {
            ValueExpr::Int(e) => {
                Expr::Binary(BinOp::Eq, Box::new(e.clone()), Box::new(Expr::Const(value)))
            }
            ValueExpr::Clock(c) => Expr::ClockCmp {
                clock: *c,
                op: BinOp::Eq,
                bound: Box::new(Expr::Const(value)),
            },
        };
        let both = Expr::Binary(
            BinOp::And,
            Box::new(self.condition.clone()),
            Box::new(is_value),
        );
        Some(Formula::Ef(Box::new(Formula::Atom(both))))
    }

    /// The range expression `i` can take in a space with clock caps `caps`
    /// (for a clock, 0 to its cap), by interval analysis.
    pub fn range(&self, net: &Network, i: usize, caps: &[i64]) -> Option<(i64, i64)> {
        Some(match self.exprs.get(i)? {
            ValueExpr::Int(e) => {
                let r = net.interval(e, &[]);
                (r.lo, r.hi)
            }
            ValueExpr::Clock(c) => (0, *caps.get(c.index())?),
        })
    }

    /// Expression `i` as text, with `net`'s names.
    pub fn expr_text(&self, net: &Network, i: usize) -> String {
        match self.exprs.get(i) {
            Some(ValueExpr::Int(e)) => e.display(net).to_string(),
            Some(ValueExpr::Clock(c)) => net.clock(*c).name.clone(),
            None => String::new(),
        }
    }

    /// This query as text, with `net`'s names.
    pub fn display<'a>(&'a self, net: &'a Network) -> impl fmt::Display + 'a {
        struct Shown<'a>(&'a ValueQuery, &'a Network);
        impl fmt::Display for Shown<'_> {
            fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                let (q, net) = (self.0, self.1);
                f.write_str(q.extremum.word())?;
                if q.condition != Expr::Const(1) {
                    write!(f, "{{{}}}", q.condition.display(net).boolean())?;
                }
                f.write_str(":")?;
                for i in 0..q.exprs.len() {
                    let sep = if i == 0 { " " } else { ", " };
                    write!(f, "{sep}{}", q.expr_text(net, i))?;
                }
                Ok(())
            }
        }
        Shown(self, net)
    }
}

/// Resolves one expression of a value query: a clock alone, or an integer
/// or boolean expression without clocks.
fn value_expr(r: &mut Resolver<'_>, e: &ast::Expr) -> Result<ValueExpr, ModelError> {
    if let Some(c) = r.clock_of(e) {
        return Ok(ValueExpr::Clock(c));
    }
    match r.expr(e) {
        Ok((x, Type::Int | Type::Bool)) => Ok(ValueExpr::Int(x)),
        Err(ModelError::ClockAsInteger { at, clock }) => Err(ModelError::ClockInValue {
            at,
            clock,
            expr: e.to_string(),
        }),
        Err(err) => Err(err),
    }
}
