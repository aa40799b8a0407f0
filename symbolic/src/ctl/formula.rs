//! Resolved CTL formulas: the query tree with names bound to a network.

use crate::model::resolve::{Context, Resolver};
use crate::model::{Expr, ModelError, Network};
use crate::semantics::Semantics;
use crate::syntax::{self, ast, SyntaxError};
use std::fmt;
use thiserror::Error;

/// A CTL formula over a network's states. Atoms are boolean state
/// expressions (which may test locations and clocks).
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub enum Formula {
    /// A boolean state expression.
    Atom(Expr),
    /// No action transition is enabled now or after any number of ticks.
    Deadlock,
    /// Negation.
    Not(Box<Formula>),
    /// Conjunction.
    And(Box<Formula>, Box<Formula>),
    /// Disjunction.
    Or(Box<Formula>, Box<Formula>),
    /// Implication.
    Imply(Box<Formula>, Box<Formula>),
    /// Some successor satisfies it.
    Ex(Box<Formula>),
    /// Every successor satisfies it.
    Ax(Box<Formula>),
    /// On some path, eventually.
    Ef(Box<Formula>),
    /// On every path, eventually.
    Af(Box<Formula>),
    /// On some path, always.
    Eg(Box<Formula>),
    /// On every path, always.
    Ag(Box<Formula>),
    /// On some path, the first holds until the second does.
    Eu(Box<Formula>, Box<Formula>),
    /// On every path, the first holds until the second does.
    Au(Box<Formula>, Box<Formula>),
    /// `p --> q`: `A[] (p imply A<> q)`.
    LeadsTo(Box<Formula>, Box<Formula>),
}

/// A query that cannot be checked: it does not parse, or names something
/// the network does not have.
#[derive(Clone, Debug, PartialEq, Eq, Error)]
pub enum QueryError {
    /// The text does not parse.
    #[error("{0}")]
    Syntax(#[from] SyntaxError),
    /// A name does not resolve, or a type is wrong.
    #[error("{0}")]
    Resolve(#[from] ModelError),
}

impl Formula {
    /// Parses and resolves a query against `net`.
    ///
    /// A value query (`sup: e`) is an error here: it is not a formula
    /// (see [`Question::parse`](super::Question::parse)).
    pub fn parse(net: &Network, text: &str) -> Result<Formula, QueryError> {
        if syntax::is_value_query(text) {
            let start = text.len() - text.trim_start().len();
            let word = if text.trim_start().starts_with("inf") {
                "inf"
            } else {
                "sup"
            };
            let kind = crate::syntax::SyntaxErrorKind::ValueQuery { word };
            return Err(SyntaxError::new(text, start, kind).into());
        }
        let q = syntax::parse_query(text)?;
        Ok(Formula::resolve(net, &q)?)
    }

    /// Resolves a parsed query against `net`.
    pub fn resolve(net: &Network, q: &ast::Query) -> Result<Formula, ModelError> {
        let sub = |q: &ast::Query| Formula::resolve(net, q).map(Box::new);
        Ok(match q {
            ast::Query::Atom(e) => {
                let mut r =
                    Resolver::new(net, &net.global_scope, None, "query".into(), Context::Query);
                Formula::Atom(r.boolean(e)?)
            }
            ast::Query::Deadlock => Formula::Deadlock,
            ast::Query::Not(a) => Formula::Not(sub(a)?),
            ast::Query::And(a, b) => Formula::And(sub(a)?, sub(b)?),
            ast::Query::Or(a, b) => Formula::Or(sub(a)?, sub(b)?),
            ast::Query::Imply(a, b) => Formula::Imply(sub(a)?, sub(b)?),
            ast::Query::Ex(a) => Formula::Ex(sub(a)?),
            ast::Query::Ax(a) => Formula::Ax(sub(a)?),
            ast::Query::Ef(a) => Formula::Ef(sub(a)?),
            ast::Query::Af(a) => Formula::Af(sub(a)?),
            ast::Query::Eg(a) => Formula::Eg(sub(a)?),
            ast::Query::Ag(a) => Formula::Ag(sub(a)?),
            ast::Query::Eu(a, b) => Formula::Eu(sub(a)?, sub(b)?),
            ast::Query::Au(a, b) => Formula::Au(sub(a)?, sub(b)?),
            ast::Query::LeadsTo(a, b) => Formula::LeadsTo(sub(a)?, sub(b)?),
        })
    }

    /// The direct subformulas.
    pub fn children(&self) -> Vec<&Formula> {
        match self {
            Formula::Atom(_) | Formula::Deadlock => vec![],
            Formula::Not(a)
            | Formula::Ex(a)
            | Formula::Ax(a)
            | Formula::Ef(a)
            | Formula::Af(a)
            | Formula::Eg(a)
            | Formula::Ag(a) => {
                vec![a]
            }
            Formula::And(a, b)
            | Formula::Or(a, b)
            | Formula::Imply(a, b)
            | Formula::Eu(a, b)
            | Formula::Au(a, b)
            | Formula::LeadsTo(a, b) => vec![a, b],
        }
    }

    /// The largest constant each clock is compared with in this formula
    /// (indexed by clock; 0 where it is not compared); see
    /// [`Formula::clock_caps`].
    pub fn clock_constants(&self, net: &Network) -> Vec<i64> {
        let mut out = vec![0i64; net.clocks().len()];
        self.collect_clock_constants(net, &mut out);
        out
    }

    /// The clocks this formula reads, through the functions it calls too
    /// (the active-clock reduction keeps them).
    pub fn clocks(&self, net: &Network) -> std::collections::BTreeSet<crate::model::ClockId> {
        let mut out = std::collections::BTreeSet::new();
        let mut stack = vec![self];
        while let Some(f) = stack.pop() {
            if let Formula::Atom(e) = f {
                out.extend(crate::model::ActiveClocks::mentioned(net, e));
            }
            stack.extend(f.children());
        }
        out
    }

    fn collect_clock_constants(&self, net: &Network, out: &mut [i64]) {
        if let Formula::Atom(e) = self {
            e.visit(&mut |sub| {
                if let Expr::ClockCmp { clock, bound, .. } = sub {
                    let hi = net.interval(bound, &[]).hi;
                    out[clock.index()] = out[clock.index()].max(hi);
                }
            });
        }
        for c in self.children() {
            c.collect_clock_constants(net, out);
        }
    }

    /// The clock caps this formula is checked with, indexed by clock: the
    /// model's own ([`Semantics::model_caps`]), each raised to the largest
    /// constant the clock is compared with in this formula + 1 (README.md,
    /// "Semantics in one paragraph"). They depend on this formula alone, never on other queries
    /// asked before, so neither a verdict nor a count does. Pass them to
    /// [`replay`](crate::trace::replay) to replay a trace of this formula.
    pub fn clock_caps(&self, net: &Network) -> Vec<i64> {
        let raised = Semantics::model_caps(net)
            .into_iter()
            .zip(self.clock_constants(net))
            .map(|(cap, c)| cap.max(c.saturating_add(1)))
            .collect();
        // A copy `x = y + d` is exact only with equal caps for `x` and `y`.
        net.unify_copy_caps(raised)
    }
}

/// Displays a [`Formula`] with a network's names; made by [`Formula::display`].
#[derive(Clone, Copy, Debug)]
#[must_use]
pub struct FormulaDisplay<'a> {
    formula: &'a Formula,
    net: &'a Network,
}

impl Formula {
    /// This formula as query text, with `net`'s names for variables,
    /// clocks and locations. (Its plain `Display` shows items by id.)
    pub fn display<'a>(&'a self, net: &'a Network) -> FormulaDisplay<'a> {
        FormulaDisplay { formula: self, net }
    }

    fn write(&self, f: &mut fmt::Formatter<'_>, net: Option<&Network>) -> fmt::Result {
        let unary = |f: &mut fmt::Formatter<'_>, op: &str, a: &Formula| {
            write!(f, "{op} (")?;
            a.write(f, net)?;
            f.write_str(")")
        };
        let infix = |f: &mut fmt::Formatter<'_>, a: &Formula, op: &str, b: &Formula| {
            f.write_str("(")?;
            a.write(f, net)?;
            write!(f, ") {op} (")?;
            b.write(f, net)?;
            f.write_str(")")
        };
        let until = |f: &mut fmt::Formatter<'_>, q: &str, a: &Formula, b: &Formula| {
            write!(f, "{q}[(")?;
            a.write(f, net)?;
            f.write_str(") U (")?;
            b.write(f, net)?;
            f.write_str(")]")
        };
        match self {
            Formula::Atom(e) => match net {
                Some(n) => write!(f, "{}", e.display(n).boolean()),
                None => write!(f, "{}", e.display_ids().boolean()),
            },
            Formula::Deadlock => f.write_str("deadlock"),
            Formula::Not(a) => unary(f, "not", a),
            Formula::And(a, b) => infix(f, a, "and", b),
            Formula::Or(a, b) => infix(f, a, "or", b),
            Formula::Imply(a, b) => infix(f, a, "imply", b),
            Formula::Ex(a) => unary(f, "EX", a),
            Formula::Ax(a) => unary(f, "AX", a),
            Formula::Ef(a) => unary(f, "E<>", a),
            Formula::Af(a) => unary(f, "A<>", a),
            Formula::Eg(a) => unary(f, "E[]", a),
            Formula::Ag(a) => unary(f, "A[]", a),
            Formula::Eu(a, b) => until(f, "E", a, b),
            Formula::Au(a, b) => until(f, "A", a, b),
            Formula::LeadsTo(a, b) => infix(f, a, "-->", b),
        }
    }
}

impl fmt::Display for FormulaDisplay<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        self.formula.write(f, Some(self.net))
    }
}

impl fmt::Display for Formula {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        self.write(f, None)
    }
}
