//! The discrete-time semantics, executable: concrete states, the initial
//! state, the successors of a state, runs and faults. This module *is* the
//! meaning of a network; every engine is checked against it.
//!
//! # The rules
//!
//! A state assigns each process a location, each variable a value in its
//! range and each clock a value in `0..=cap`, where `cap` is the clock's
//! largest compared constant + 1 (clocks joined by a copy `x = y + d`
//! share the largest cap of their group, which makes copying exact). An
//! initial state puts every process in one of its initial locations (a
//! process may have several: one initial state per choice), every
//! variable at its initial value, every clock at 0 (invariants are not
//! checked in the initial states).
//!
//! **Action transitions.** For each process, each edge leaving its current
//! location and each valuation of the edge's `select` locals, the guard is
//! evaluated in the source state; if it holds and the edge synchronises on a
//! channel array element, the index is evaluated next. An edge whose guard
//! holds is *ready*. Then:
//! - a ready edge without sync is an internal transition of its process;
//! - a ready `c!` edge of process p and a ready `c?` edge of another process
//!   q on the same binary channel form a binary transition (one per pair);
//! - a ready `c!` edge of p on a broadcast channel forms broadcast
//!   transitions together with, for every other process that has ready `c?`
//!   edges on `c`, exactly one of them (one transition per combination; a
//!   process with no ready `c?` edge does not take part);
//! - a ready `c!` edge of p on a rendezvous channel forms rendezvous
//!   transitions together with exactly one ready `c?` edge of every other
//!   process that may receive on `c` (has an edge receiving on `c`, or on
//!   the channel array holding it): one transition per combination, and
//!   none while one of those processes has no ready `c?` edge. All move at
//!   once, as in a binary synchronisation (TChecker's sync vectors of three
//!   or more processes).
//!
//! While some process is in a committed location, only transitions with a
//! participant in a committed location are kept. The updates of a kept
//! transition run in order — sender's edge first, then receivers in process
//! order — then all participants move to their targets, and the transition
//! exists only if every process's invariant holds in the resulting state.
//!
//! **Priorities** (UPPAAL's `chan priority` and `system A < B`). Each
//! action transition has a priority: the priority level of its channel
//! (internal transitions and channels not named have the default level),
//! then the highest priority level among its participating processes;
//! priorities compare the channel level first and the process level on a
//! tie. Of the transitions kept above, those of less than the highest
//! priority present are blocked: they are not enabled. Priorities do not
//! block time: the tick below looks at the enabled transitions (so an
//! urgent channel's transition that a higher one blocks does not stop
//! time), and faults are those of the kept transitions, blocked or not.
//!
//! **Tick.** Time may pass unless a process is in a committed or urgent
//! location, or some action transition on an urgent channel exists (as
//! defined above, invariants included). The tick advances every clock by 1,
//! capped at its cap, except a clock that the current location of some
//! process stops (a stopwatch, UPPAAL's `x' == 0`): that clock keeps its
//! value. The tick exists only if every invariant holds afterwards.
//!
//! **Active-clock reduction** (only on a network whose
//! [`Network::reduction`](crate::model::Network::reduction) is `Some`, as
//! the checkers make for `Options::active_clocks`): after an action
//! transition, the clocks dead at the participants' new locations are set
//! to 0; after a tick, the clocks dead at every process's location. Nothing
//! else changes.
//!
//! **Faults.** Evaluating a guard or channel index of an edge leaving a
//! current location (for every select valuation), running the updates or
//! evaluating the invariants of a kept transition, or evaluating the
//! invariants after a tick when time may pass, can fault: an assignment out
//! of a variable's range, division by zero, an index out of bounds, an
//! arithmetic overflow, a shift by a negative amount or by 64 or more, a
//! negative clock reset, a clock copy `x = y + d` with `d < 0`, a function
//! ending without its `return`, a `while` loop about to start iteration
//! [`MAX_LOOP_ITERATIONS`](crate::model::MAX_LOOP_ITERATIONS)` + 1`. A reachable fault is a model error; checkers report the one
//! closest to the initial state (fewest transitions), with its trace.
//!
//! Evaluation order: left to right; `&&`, `||`, `imply` and `?:` evaluate
//! only what they need.
//!
//! **Arithmetic.** Values are mathematical integers held in 64 bits: a
//! variable's range may be any interval of `i64`, all of it included. An
//! operation whose exact result, final or intermediate, is outside `i64`
//! faults with an arithmetic overflow: `+`, `-`, `*`, unary `-`, `abs`,
//! `a << b` (`a · 2^b`) and `i64::MIN / -1`; `i64::MIN % -1` is 0. `/` and
//! `%` truncate toward zero. So an expression has the same value, or the
//! same fault, on every engine, whatever width it computes in; a
//! comparison never overflows.
//!
//! # In code
//!
//! [`Semantics`] (in `successors.rs`) holds a network and its clock caps
//! and gives the initial state, the successors of a state, single steps
//! and the `deadlock` test; expressions and statements are evaluated by
//! `eval.rs`; [`simulate`] makes seeded random runs (on [`SplitMix64`], the
//! crate's own generator, so that a seed names the same run in every
//! version). A query atom that faults when a checker evaluates it in a
//! reachable state is reported like a model fault, at [`FaultSite::Query`].

// The data types of this layer; behaviour lives in sibling files.

mod eval;
mod simulate;
mod successors;

pub(crate) use eval::Evaluator;
pub use simulate::{simulate, simulate_with, SplitMix64};
pub use successors::Semantics;

use crate::model::{ChannelId, ClockId, EdgeId, LocationId, ProcessId, VarId};

/// A concrete state of a network.
#[derive(Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct State {
    /// The location of each process, indexed by [`ProcessId`].
    pub locations: Vec<LocationId>,
    /// The value of each variable, indexed by [`VarId`] (booleans are 0/1).
    pub vars: Vec<i64>,
    /// The value of each clock, indexed by [`ClockId`], capped.
    pub clocks: Vec<i64>,
}

/// One process's part in an action transition.
#[derive(Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct Participant {
    /// The process.
    pub process: ProcessId,
    /// The edge it takes.
    pub edge: EdgeId,
    /// The values of the edge's select locals, in order.
    pub selects: Vec<i64>,
}

/// A transition between two states.
#[derive(Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub enum Transition {
    /// All clocks advance by one.
    Tick,
    /// An action: one participant (internal), sender then receiver (binary),
    /// or sender then receivers in process order (broadcast).
    Action {
        /// The channel, `None` for an internal transition.
        channel: Option<ChannelId>,
        /// Who moves, sender first.
        participants: Vec<Participant>,
    },
    /// Not a transition of the network: the implicit self-loop of a state
    /// without successors (a time-lock), which makes every path infinite.
    Stutter,
}

/// What went wrong when evaluating part of the model.
#[derive(Clone, Debug, PartialEq, Eq, Hash, thiserror::Error)]
pub enum FaultKind {
    /// An assignment outside the variable's range.
    #[error("value {value} assigned to `{name}` is outside its range {lo}..={hi}")]
    OutOfRange {
        /// The variable.
        var: VarId,
        /// Its name.
        name: String,
        /// The value.
        value: i64,
        /// Its lower bound.
        lo: i64,
        /// Its upper bound.
        hi: i64,
    },
    /// Division or remainder by zero.
    #[error("division by zero")]
    DivisionByZero,
    /// An index outside an array, table or channel array.
    #[error("index {index} is out of bounds for `{name}` of length {len}")]
    IndexOutOfBounds {
        /// The array, table or channel array.
        name: String,
        /// The index.
        index: i64,
        /// Its length.
        len: u32,
    },
    /// A result that does not fit in 64 bits.
    #[error("arithmetic overflow")]
    Overflow,
    /// A clock reset to a negative value.
    #[error("clock `{name}` reset to negative value {value}")]
    NegativeClock {
        /// The clock.
        clock: ClockId,
        /// Its name.
        name: String,
        /// The value.
        value: i64,
    },
    /// A clock set to another clock plus a negative offset (`x = y + d`,
    /// `d < 0`): the source may be capped, so the result is not known.
    #[error("clock `{name}` set to another clock plus negative offset {offset}")]
    NegativeClockOffset {
        /// The clock written.
        clock: ClockId,
        /// Its name.
        name: String,
        /// The offset.
        offset: i64,
    },
    /// A function with a result ended without `return`.
    #[error("function `{name}` ended without returning a value")]
    MissingReturn {
        /// The function.
        name: String,
    },
    /// A shift `a << b` or `a >> b` by `b` outside `0..=63`.
    #[error("shift by {amount}, outside 0..=63")]
    BadShift {
        /// The shift amount.
        amount: i64,
    },
    /// Not a model error: the check evaluating the model reached a work
    /// limit (its deadline, cancel flag or memory limit) in the middle of
    /// an evaluation. The checkers report it as
    /// [`CheckError::Limit`](crate::check::CheckError::Limit), never as a
    /// model error.
    #[error("work limit reached ({0})")]
    Stopped(crate::check::Limit),
    /// A `while` or `do … while` loop about to start one iteration more than
    /// the bound ([`MAX_LOOP_ITERATIONS`](crate::model::MAX_LOOP_ITERATIONS)):
    /// a loop that does not end is a model error.
    #[error("a `while` loop {} did not end within {bound} iterations", in_function(.function))]
    LoopBound {
        /// The innermost function running the loop, `None` for a loop in an
        /// edge's update.
        function: Option<String>,
        /// The bound.
        bound: u32,
    },
}

fn in_function(function: &Option<String>) -> String {
    match function {
        Some(name) => format!("in function `{name}`"),
        None => "in an update".to_owned(),
    }
}

/// Where a fault happened.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub enum FaultSite {
    /// The guard (or channel index) of an edge, for a select valuation.
    Guard(Participant),
    /// The updates or target invariants of an action transition.
    Action(Transition),
    /// The invariants after a tick.
    Tick,
    /// An atom of the query being checked, evaluated in a reachable state
    /// (for instance an array index out of bounds in `A[] a[i] == 0`).
    Query,
}

/// A fault met in a state.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct Fault {
    /// What went wrong.
    pub kind: FaultKind,
    /// Where.
    pub site: FaultSite,
}

impl std::fmt::Display for Fault {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let site = match &self.site {
            FaultSite::Guard(_) => "evaluating a guard",
            FaultSite::Action(_) => "taking an action transition",
            FaultSite::Tick => "checking the invariants after a tick",
            FaultSite::Query => "evaluating the query",
        };
        write!(f, "{} (while {site})", self.kind)
    }
}

/// A reachable model error, with the run that reaches it. Made by
/// [`FaultReport::new`](FaultReport::new), whose text names the faulting
/// edge and its guard or update and shows the run.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct FaultReport {
    /// What went wrong, and where.
    pub fault: Fault,
    /// A shortest run from the initial state to the state where it happens.
    pub trace: Trace,
    /// The report as text, with the network's names.
    shown: String,
}

impl FaultReport {
    /// A report shown as `shown` (see `trace/fault.rs`).
    pub(crate) fn with_text(fault: Fault, trace: Trace, shown: String) -> FaultReport {
        FaultReport {
            fault,
            trace,
            shown,
        }
    }
}

/// What went wrong, where (the edge and its guard or update, by name), and
/// the run as a table.
impl std::fmt::Display for FaultReport {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.shown)
    }
}

/// A state that does not belong to the network (or to these clock caps):
/// the wrong number of components, a location that does not exist, a
/// variable outside its range or a clock outside `0..=cap`.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum InvalidState {
    /// A component vector of the wrong length.
    #[error("the state has {found} {what}, the network has {expected}")]
    Shape {
        /// `"locations"`, `"variables"` or `"clocks"`.
        what: &'static str,
        /// The network's count.
        expected: usize,
        /// The state's count.
        found: usize,
    },
    /// A location id that the process does not have.
    #[error("process `{process}` has no location {location}")]
    Location {
        /// The process's name.
        process: String,
        /// The id.
        location: LocationId,
    },
    /// A variable outside its range.
    #[error("variable `{name}` has value {value}, outside its range {lo}..={hi}")]
    Var {
        /// The variable's name.
        name: String,
        /// The value.
        value: i64,
        /// Lower bound.
        lo: i64,
        /// Upper bound.
        hi: i64,
    },
    /// A clock outside `0..=cap`.
    #[error("clock `{name}` has value {value}, outside 0..={cap}")]
    Clock {
        /// The clock's name.
        name: String,
        /// The value.
        value: i64,
        /// Its cap.
        cap: i64,
    },
}

/// Why the semantics could not compute the successors of a state.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum StepError {
    /// The model faults in this state (a model error).
    #[error("{0}")]
    Fault(Fault),
    /// The state is not a state of this network.
    #[error("not a state of this network: {0}")]
    InvalidState(#[from] InvalidState),
    /// The expression names an item this network does not have (it was
    /// resolved against another network).
    #[error("the expression names an item this network does not have")]
    ForeignExpression,
}

impl From<Fault> for StepError {
    fn from(f: Fault) -> Self {
        StepError::Fault(f)
    }
}

/// A run of the network: the initial state and the steps taken from it.
/// For a lasso (an infinite run), the last state equals the state at index
/// `loop_start` and the steps after that index repeat forever.
#[derive(Clone, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct Trace {
    /// The first state.
    pub initial: State,
    /// Each step: the transition taken and the state it leads to.
    pub steps: Vec<(Transition, State)>,
    /// For an infinite run: the index into [`Trace::states`] (0 = `initial`,
    /// k = the state after step k) of the state the run returns to.
    pub loop_start: Option<usize>,
}

impl Trace {
    /// The states of the trace, in order (the initial one first).
    pub fn states(&self) -> impl Iterator<Item = &State> {
        std::iter::once(&self.initial).chain(self.steps.iter().map(|(_, s)| s))
    }

    /// The last state.
    pub fn last(&self) -> &State {
        self.steps.last().map_or(&self.initial, |(_, s)| s)
    }
}
