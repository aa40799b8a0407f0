//! CTL formulas resolved against a network: what every checker evaluates.
//! [`Formula::parse`] is the query parser's front door for formulas,
//! [`Question::parse`] for formulas and value queries ([`ValueQuery`]).

mod formula;
mod value;

pub use formula::{Formula, FormulaDisplay, QueryError};
pub use value::{Question, ValueExpr, ValueQuery};
