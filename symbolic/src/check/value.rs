//! The answer to a value query ([`ValueQuery`](crate::ctl::ValueQuery)):
//! one value per expression, each with a run reaching it.

use crate::ctl::ValueExpr;
use crate::model::Network;
use crate::semantics::Trace;
use crate::trace::TraceView;
use std::fmt;

/// The extremum of one expression, as far as the state space tells it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub enum ValueBound {
    /// The exact value.
    Exact(i64),
    /// A clock at its cap: every value it took there is at least this,
    /// and the space does not tell how much more (a `sup` may be
    /// unbounded); see [`crate::ctl::ValueQuery`]'s docs on clocks.
    AtLeast(i64),
}

impl ValueBound {
    /// The value `v` of expression `e` in a space with clock caps `caps`:
    /// a clock at its cap is only known to be at least the cap.
    pub(crate) fn of(e: &ValueExpr, v: i64, caps: &[i64]) -> ValueBound {
        match e {
            ValueExpr::Clock(c) if caps.get(c.index()).is_some_and(|&cap| v >= cap) => {
                ValueBound::AtLeast(v)
            }
            _ => ValueBound::Exact(v),
        }
    }
}

impl fmt::Display for ValueBound {
    /// `5`, or `>= 6` for a clock at its cap.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ValueBound::Exact(v) => write!(f, "{v}"),
            ValueBound::AtLeast(v) => write!(f, ">= {v}"),
        }
    }
}

/// The value of one expression of a value query.
#[derive(Clone, Debug)]
#[non_exhaustive]
pub struct ExprValue {
    /// The expression, as text with the network's names.
    pub expr: String,
    /// Its extremum; `None` when no reachable state satisfies the
    /// condition.
    pub bound: Option<ValueBound>,
    /// A run from an initial state to a state where the expression takes
    /// the value (replayed on the semantics with the query's clock caps).
    pub witness: Option<Trace>,
    /// The witness as a table, rendered with the network's names.
    witness_table: Option<String>,
    /// The witness with the network's names.
    witness_view: Option<TraceView>,
}

impl ExprValue {
    /// The value of `expr`, with its witness run rendered with `net`'s names.
    pub fn new(
        net: &Network,
        expr: impl Into<String>,
        bound: Option<ValueBound>,
        witness: Option<Trace>,
    ) -> ExprValue {
        let witness_table = witness.as_ref().map(|t| t.display(net).to_string());
        let witness_view = witness.as_ref().map(|t| t.view(net));
        ExprValue {
            expr: expr.into(),
            bound,
            witness,
            witness_table,
            witness_view,
        }
    }

    /// The witness rendered as a table with the network's names.
    pub fn witness_table(&self) -> Option<&str> {
        self.witness_table.as_deref()
    }

    /// The witness with the network's names, ticks folded into delays.
    pub fn witness_view(&self) -> Option<&TraceView> {
        self.witness_view.as_ref()
    }
}

/// `{"expr": "n", "value": 5, "exact": true, "trace": {...}}`: `value` is
/// `null` without a state satisfying the condition, `exact` false for a
/// clock at its cap (only known to be at least `value`), and `trace` the
/// witness (while [`ExprValue::witness`] holds it) as
/// `{"kind": "witness", "loop_start", "states"}` (see [`TraceView`]).
#[cfg(feature = "serde")]
impl serde::Serialize for ExprValue {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeMap;
        let (value, exact) = match self.bound {
            Some(ValueBound::Exact(n)) => (Some(n), true),
            Some(ValueBound::AtLeast(n)) => (Some(n), false),
            None => (None, true),
        };
        let mut map = s.serialize_map(None)?;
        map.serialize_entry("expr", &self.expr)?;
        map.serialize_entry("value", &value)?;
        map.serialize_entry("exact", &exact)?;
        if let (Some(_), Some(view)) = (&self.witness, &self.witness_view) {
            let shown = super::ShownTraceRef {
                kind: super::TraceKind::Witness,
                view,
            };
            map.serialize_entry("trace", &shown)?;
        }
        map.end()
    }
}

/// `y = 120`, `x >= 6`, or `theta: none` without a state.
impl fmt::Display for ExprValue {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.bound {
            Some(ValueBound::Exact(v)) => write!(f, "{} = {v}", self.expr),
            Some(b @ ValueBound::AtLeast(_)) => write!(f, "{} {b}", self.expr),
            None => write!(f, "{}: none", self.expr),
        }
    }
}
