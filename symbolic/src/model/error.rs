//! Errors found while building a network. Each names the declaration it is
//! about (`at`: "template P, edge A -> req, guard", "global declarations", …).

use crate::syntax::SyntaxError;
use thiserror::Error;

/// A mistake in a model, found by [`NetworkBuilder::build`](super::NetworkBuilder::build).
#[derive(Clone, Debug, PartialEq, Eq, Error)]
#[non_exhaustive]
pub enum ModelError {
    /// Text given to the builder does not parse.
    #[error("{at}: {error}")]
    Syntax {
        /// Where.
        at: String,
        /// The parse error.
        error: SyntaxError,
    },
    /// A name that is not declared.
    #[error("{at}: unknown {kind} `{name}`")]
    UnknownName {
        /// Where.
        at: String,
        /// What kind of thing was expected (variable, function, location, …).
        kind: &'static str,
        /// The name.
        name: String,
    },
    /// A name declared twice in one scope.
    #[error("{at}: `{name}` is declared twice")]
    DuplicateName {
        /// Where.
        at: String,
        /// The name.
        name: String,
    },
    /// A value of the wrong type.
    #[error("{at}: expected {expected}, found {found} in `{expr}`")]
    TypeMismatch {
        /// Where.
        at: String,
        /// The expected type.
        expected: String,
        /// What was found.
        found: String,
        /// The offending expression, as text.
        expr: String,
    },
    /// A clock where an integer is expected.
    #[error(
        "{at}: clock `{clock}` is used as an integer; clocks may only be compared (`{clock} <= e`) or reset"
    )]
    ClockAsInteger {
        /// Where.
        at: String,
        /// The clock.
        clock: String,
    },
    /// A clock inside a larger expression of a value query.
    #[error(
        "{at}: `{expr}` computes with clock `{clock}`; in a value query a clock must stand \
         alone (`sup: {clock}`), since its value is capped above the largest constant it is \
         compared with"
    )]
    ClockInValue {
        /// Where.
        at: String,
        /// The clock.
        clock: String,
        /// The expression, as text.
        expr: String,
    },
    /// A difference of clocks compared with a bound.
    #[error(
        "{at}: diagonal clock constraint `{constraint}` is not supported: digital clocks are capped \
         one by one, which is exact for `x ~ c` but not for differences `x - y ~ c`"
    )]
    DiagonalConstraint {
        /// Where.
        at: String,
        /// The constraint, as text.
        constraint: String,
    },
    /// A clock constraint of a form other than `x ~ e`.
    #[error("{at}: `{constraint}` is not a clock constraint of the form `x ~ e` with `e` free of clocks")]
    BadClockConstraint {
        /// Where.
        at: String,
        /// The constraint, as text.
        constraint: String,
    },
    /// An initial value outside the variable's range.
    #[error("{at}: initial value {value} of `{name}` is outside its range {lo}..={hi}")]
    InitOutOfRange {
        /// Where.
        at: String,
        /// The variable.
        name: String,
        /// The value.
        value: i64,
        /// Lower bound.
        lo: i64,
        /// Upper bound.
        hi: i64,
    },
    /// A range with no values.
    #[error("{at}: the range {lo}..={hi} of `{name}` is empty")]
    EmptyRange {
        /// Where.
        at: String,
        /// The declaration.
        name: String,
        /// Lower bound.
        lo: i64,
        /// Upper bound.
        hi: i64,
    },
    /// An array length below one.
    #[error("{at}: `{name}` has length {len}; an array has at least one element")]
    BadLength {
        /// Where.
        at: String,
        /// The array.
        name: String,
        /// The length it was given.
        len: i64,
    },
    /// A declaration or a system larger than clocksmith's bounds (see
    /// [`model::limits`](crate::model::limits)): a file of a few bytes must
    /// not make the builder allocate gigabytes.
    #[error("{at}: {what}, more than the {limit} clocksmith allows")]
    TooLarge {
        /// Where.
        at: String,
        /// What is too large, with its size (`the array `a` of 100000000 elements`).
        what: String,
        /// The bound.
        limit: u64,
    },
    /// A template without an initial location.
    #[error("template {template}: no initial location")]
    NoInitialLocation {
        /// The template.
        template: String,
    },
    /// A template with two initial locations.
    #[error("template {template}: two initial locations, `{first}` and `{second}`")]
    TwoInitialLocations {
        /// The template.
        template: String,
        /// The first.
        first: String,
        /// The second.
        second: String,
    },
    /// A synchronisation on something that is not a channel.
    #[error("{at}: `{name}` is not a channel")]
    NotAChannel {
        /// Where.
        at: String,
        /// The name.
        name: String,
    },
    /// Two processes with one name.
    #[error("system: two processes are named `{name}`")]
    ProcessNameClash {
        /// The name.
        name: String,
    },
    /// A call or instantiation with the wrong number of arguments.
    #[error("{at}: `{name}` takes {expected} argument(s), {found} given")]
    WrongArity {
        /// Where.
        at: String,
        /// The function or template.
        name: String,
        /// Parameters declared.
        expected: usize,
        /// Arguments given.
        found: usize,
    },
    /// A template argument outside the parameter's range.
    #[error("system: argument {value} of `{template}` is outside the range {lo}..={hi} of parameter `{param}`")]
    ArgumentOutOfRange {
        /// The template.
        template: String,
        /// The parameter.
        param: String,
        /// The value.
        value: i64,
        /// Lower bound.
        lo: i64,
        /// Upper bound.
        hi: i64,
    },
    /// A guard or invariant calls a function that assigns model variables.
    #[error(
        "{at}: function `{function}` assigns model variables; it may be called as a statement of an \
         update, not inside an expression"
    )]
    SideEffect {
        /// Where.
        at: String,
        /// The function.
        function: String,
    },
    /// An assignment to something that is not a variable, clock or local.
    #[error("{at}: cannot assign to {kind} `{name}`")]
    NotAssignable {
        /// Where.
        at: String,
        /// What it is (constant, parameter, table, …).
        kind: &'static str,
        /// The name.
        name: String,
    },
    /// Something that must be known when the model is built is not.
    #[error("{at}: `{expr}` must be a constant")]
    NotConstant {
        /// Where.
        at: String,
        /// The expression, as text.
        expr: String,
    },
    /// A constant expression whose evaluation fails (division by zero, index out of bounds).
    #[error("{at}: `{expr}`: {reason}")]
    ConstantEvaluation {
        /// Where.
        at: String,
        /// The expression, as text.
        expr: String,
        /// Why.
        reason: String,
    },
    /// A function used before it is declared (which also rules out recursion).
    #[error(
        "{at}: function `{function}` is called before it is declared (recursion is not supported)"
    )]
    CallBeforeDeclaration {
        /// Where.
        at: String,
        /// The function.
        function: String,
    },
    /// `return` where it does not belong, or a missing return value.
    #[error("{at}: {message}")]
    BadReturn {
        /// Where.
        at: String,
        /// What is wrong.
        message: String,
    },
    /// A clock compared with a bound whose largest value is not known to be
    /// below 2^31 (clocks count integer ticks up to their largest constant).
    #[error(
        "{at}: clock `{constraint}` is compared with a bound that may reach 2^31 or more; \
         clocks count integer ticks up to their largest constant, which must be below 2^31"
    )]
    UnboundedClockBound {
        /// Where.
        at: String,
        /// The constraint.
        constraint: String,
    },
    /// A parameter valuation that does not fit the network's parameters.
    #[error("{valuation:?} is not a valuation of the parameters ({parameters})")]
    BadValuation {
        /// The values given.
        valuation: Vec<i64>,
        /// The parameters and their ranges, in order.
        parameters: String,
    },
}

impl ModelError {
    /// The declaration the error is about (its `at`), where it names one.
    pub(crate) fn at(&self) -> Option<&str> {
        use ModelError as M;
        Some(match self {
            M::Syntax { at, .. }
            | M::UnknownName { at, .. }
            | M::DuplicateName { at, .. }
            | M::TypeMismatch { at, .. }
            | M::ClockAsInteger { at, .. }
            | M::ClockInValue { at, .. }
            | M::DiagonalConstraint { at, .. }
            | M::BadClockConstraint { at, .. }
            | M::InitOutOfRange { at, .. }
            | M::EmptyRange { at, .. }
            | M::BadLength { at, .. }
            | M::TooLarge { at, .. }
            | M::NotAChannel { at, .. }
            | M::WrongArity { at, .. }
            | M::SideEffect { at, .. }
            | M::NotAssignable { at, .. }
            | M::NotConstant { at, .. }
            | M::ConstantEvaluation { at, .. }
            | M::CallBeforeDeclaration { at, .. }
            | M::BadReturn { at, .. }
            | M::UnboundedClockBound { at, .. } => at,
            _ => return None,
        })
    }
}
