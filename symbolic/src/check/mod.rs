//! What every checker shares: the [`Checker`] trait, the [`Options`] of a
//! question, verdicts, errors and synthesis results. The explicit checker
//! (the oracle) and the symbolic checker implement it and must agree on
//! every answer.
//!
//! # Parameters and what a check means
//!
//! A network parameter (`param K: 1..=4;`, [`NetworkBuilder::parameter`](crate::model::NetworkBuilder::parameter))
//! is fixed for a run but unknown: the network has one initial state per
//! valuation, and no transition changes a parameter. So a parametric
//! network is the disjoint union of its instances, one per valuation, and:
//!
//! - `check(q)` holds when `q` holds for **every** valuation (in every
//!   initial state); a counterexample is one of a valuation where it fails;
//! - `reachable_states()` and `count_satisfying` count over **all**
//!   valuations (the sum of the instances' counts);
//! - `synthesize(q)` gives the valuations where `q` holds, and
//!   [`Synthesis::counterexample`] the run showing why it fails for one
//!   outside the set. A valuation whose instance commits a model error (an
//!   update out of range, …) is not in the set: it is listed apart
//!   ([`Synthesis::faulty`]), and its "counterexample" is the model error
//!   with its trace. (`check` on the whole network reports such an error
//!   instead of a verdict.)
//!
//! Clock caps are computed once for the parameters' largest values, so
//! every instance is checked with the same caps.
//!
//! The symbolic checker computes one fixpoint over all valuations at once
//! (parameters are state variables no transition writes) and reads the
//! valuations off its intersection with the initial states; where some
//! valuations commit a model error, one more forward search finds them and
//! the fixpoint is computed from the others. The explicit checker sweeps:
//! one check per valuation on [`Network::with_valuation`](crate::model::Network::with_valuation).
//! They must agree (the differential test `tests/engine/synthesis.rs`). One run
//! is not always cheaper than a sweep: where the instances' state spaces
//! share little structure (the line tracer's diverging trajectories), the
//! BDDs of the union are far larger than each instance's and the sweep wins.
//!
//! # Vacuity
//!
//! Which atoms of a formula do not matter to its verdict.
//!
//! A formula can hold for a reason its author did not intend:
//! `E<> (x > 280 imply C.turnRight)` holds in every model whose initial
//! state has `x <= 280`, whatever the controller does. Following Beer,
//! Ben-David, Eisner and Rodeh (1997) and Kupferman and Vardi (1999):
//!
//! * An occurrence of an atom ψ in φ is *positive* if it sits under an even
//!   number of negations (counting the left side of `imply` and of `-->` as
//!   one), *negative* if odd. CTL is monotone: raising the set of states
//!   where a positive occurrence holds can only raise the set where φ holds,
//!   and the other way round for a negative one.
//! * φ **holds vacuously in** ψ if φ holds and φ\[ψ ← ⊥\] still holds for a
//!   positive occurrence (φ\[ψ ← ⊤\] for a negative one). By monotonicity φ
//!   then holds with *any* formula in ψ's place: ψ does not matter.
//! * Dually, a formula that fails, fails whatever ψ is if φ\[ψ ← ⊤\] still
//!   fails for a positive occurrence (φ\[ψ ← ⊥\] for a negative one).
//!
//! The atoms are the leaves of the formula's boolean structure, descending
//! into the boolean structure of state expressions too (`!`, `&&`, `||`,
//! `imply`, the branches of `? :`): in `E<> ((x > 280) imply C.turnRight)`
//! the atoms are `x > 280` (negative) and `C.turnRight` (positive).
//! Comparisons, locations, clock constraints, boolean variables and
//! function calls are atoms; the constants `true` and `false` are not
//! (they cannot matter). The condition of a `? :` occurs with both
//! polarities at once; the standard definition does not apply to such an
//! occurrence, and it is reported as [`Relevance::MixedPolarity`] without a
//! check.
//!
//! Each occurrence is replaced on its own, one check per occurrence, through
//! the [`Checker`] trait, so the test works with any engine.
//!
//! ```
//! use clocksmith_symbolic::check::{check_vacuity, Checker};
//! use clocksmith_symbolic::ctl::Formula;
//! use clocksmith_symbolic::explicit::ExplicitChecker;
//! use clocksmith_symbolic::model::NetworkBuilder;
//!
//! let mut b = NetworkBuilder::new();
//! b.int("x", 0, 3, 0);
//! let p = b.automaton("P");
//! p.location("A").initial();
//! p.location("B");
//! p.edge("A", "B").update("x = 3");
//! let net = b.build().unwrap();
//!
//! let mut checker = ExplicitChecker::new(&net).unwrap();
//! let f = Formula::parse(&net, "E<> (x > 2 imply P.B)").unwrap();
//! let report = check_vacuity(&mut checker, &f).unwrap();
//! assert!(report.holds && report.is_vacuous());
//! let unused: Vec<String> = report
//!     .irrelevant()
//!     .map(|a| a.atom.display(&net).to_string())
//!     .collect();
//! assert_eq!(unused, ["x > 2", "P.B"]);
//! ```

pub(crate) mod budget;
mod progress;
pub(crate) mod space;
mod synthesis;
mod vacuity;
mod value;

use crate::ctl::{Formula, QueryError, Question, ValueQuery};
use crate::model::{ModelError, Network, Valuation};
use crate::semantics::{FaultReport, Trace};
use crate::trace::TraceView;
use std::sync::atomic::AtomicBool;
use std::sync::Arc;
use std::time::Duration;
use thiserror::Error;

pub use budget::Deadline;
/// The unbounded unsigned integer that state counts are given in
/// (`num-bigint`'s).
pub use num_bigint::BigUint;
pub(crate) use progress::Reporter;
pub use progress::{Frontier, Progress, ProgressObserver};
pub use synthesis::{NamedValuation, Synthesis, ValuationBox};
pub use vacuity::{check_vacuity, check_vacuity_given, AtomVacuity, Polarity, Relevance, Vacuity};
pub use value::{ExprValue, ValueBound};

/// What a question is about, and the limits on the work of answering it;
/// shared by the checkers.
///
/// `time_divergence` chooses the question (which runs count);
/// `active_clocks` chooses the space the answers are computed on (the
/// verdicts and traces are the same either way, only the work and the
/// [`Verdict::reachable_states`] count differ); [`Limits`] only bound the
/// work, and an answer given within them is the same as without them.
#[derive(Clone, Debug)]
#[non_exhaustive]
#[must_use]
pub struct Options {
    /// Restrict path quantifiers to time-divergent runs (infinitely many
    /// ticks): fair CTL in the sense of Emerson–Lei.
    pub time_divergence: bool,
    /// Active-clock reduction (UPPAAL's): a clock that, from its process's
    /// location, is reset before it is next read on every path is held at 0
    /// (see [`crate::model::ActiveClocks`]; the clocks a query reads are
    /// kept). Verdicts are the same; the counts of a verdict
    /// ([`Verdict::reachable_states`]) and of
    /// [`Checker::count_satisfying`] and [`Checker::explored_states`] are of
    /// the reduced space, which can be far smaller; traces are shown in the
    /// full space. [`Checker::reachable_states`] counts the full space
    /// whatever this is. **On by default**; [`Options::full_space`] turns
    /// it off, so that every answer is computed on the full space.
    pub active_clocks: bool,
    /// Bounds on the work of a check.
    pub limits: Limits,
    /// Lets the symbolic checker answer `E<> p` and `A[] p` (and their
    /// negations) at the top of a query without the whole reachable set,
    /// by a search for the target (forward, backward, or both:
    /// [`crate::symbolic::GoalSearch`]) where that set is not known yet.
    /// Verdicts, traces and model errors are the same; the verdict's
    /// [`Verdict::reachable_states`] is then 0, not counted, unless the
    /// forward layers closed (the reachable set is then known and counted;
    /// [`Stats::direction`] says which side answered). The forward layers
    /// are kept for later questions, and become the reachable set once
    /// they close. **On by default**; off, every verdict counts its space
    /// first.
    pub goal_directed: bool,
    /// Told how far a check has got (the layer, the frontier's size, the
    /// time), a few times a second at most, from the thread running the
    /// check; `None` by default. It only observes: answers are the same.
    pub progress: Option<ProgressObserver>,
}

/// Bounds on the work of a check: reaching one ends the check with
/// [`CheckError::Limit`], never with a wrong answer. None by default,
/// except memory: the symbolic checker without [`Limits::max_nodes`] bounds
/// its BDDs by a share of the machine's available memory
/// ([`Limit::Memory`]), and without [`Limits::max_memory`] every check
/// stops when the process holds more than three quarters of the memory
/// available when the check started (plus what it held then,
/// [`Limit::ResidentMemory`]).
///
/// Time, cancelling and memory are checked wherever work grows: in every
/// BDD operation (encoding, the transition relation, each fixpoint), in
/// each step of a function or loop being evaluated, for each value of a
/// `select`, and between the states of the explicit search; a check stops
/// within milliseconds of its limit, unless one BDD operation runs long.
#[derive(Clone, Debug, Default)]
#[non_exhaustive]
#[must_use]
pub struct Limits {
    /// The explicit checker's limit on stored states.
    pub max_states: Option<usize>,
    /// The symbolic checker's limit on BDD nodes; without one, a memory
    /// limit (half the available memory, see [`Limit::Memory`]).
    pub max_nodes: Option<usize>,
    /// Give up on a check after this long (each check has its own).
    pub timeout: Option<Duration>,
    /// Give up at this instant, whatever check is running: one deadline
    /// for a whole run of checks. With [`Limits::timeout`] too, a check
    /// stops at the earlier of the two.
    pub deadline: Option<Deadline>,
    /// Give up when the process's resident memory exceeds this many bytes;
    /// by default three quarters of the memory available when the check
    /// starts, plus the process's own then.
    pub max_memory: Option<u64>,
    /// Give up when this becomes true.
    pub cancel: Option<Arc<AtomicBool>>,
}

/// The active-clock reduction and goal-directed checks on, no time
/// divergence, no limits.
impl Default for Options {
    fn default() -> Self {
        Options {
            time_divergence: false,
            active_clocks: true,
            limits: Limits::default(),
            goal_directed: true,
            progress: None,
        }
    }
}

impl Options {
    /// Default options: the active-clock reduction on, no time
    /// divergence, no limits.
    pub fn new() -> Self {
        Self::default()
    }
    /// Every answer computed on the full space: the active-clock reduction
    /// off ([`Options::active_clocks`]).
    pub fn full_space(self) -> Self {
        self.active_clocks(false)
    }
    /// Sets [`Options::time_divergence`].
    pub fn time_divergence(mut self, on: bool) -> Self {
        self.time_divergence = on;
        self
    }
    /// Sets [`Options::goal_directed`].
    pub fn goal_directed(mut self, on: bool) -> Self {
        self.goal_directed = on;
        self
    }
    /// Sets [`Options::active_clocks`].
    pub fn active_clocks(mut self, on: bool) -> Self {
        self.active_clocks = on;
        self
    }
    /// Sets [`Options::progress`]: `observe` is told how far each check
    /// has got.
    pub fn progress(mut self, observe: impl Fn(&Progress) + Send + Sync + 'static) -> Self {
        self.progress = Some(ProgressObserver::new(observe));
        self
    }
    /// Sets [`Options::limits`].
    pub fn limits(mut self, limits: Limits) -> Self {
        self.limits = limits;
        self
    }
    /// Sets [`Limits::max_states`].
    pub fn max_states(mut self, n: usize) -> Self {
        self.limits.max_states = Some(n);
        self
    }
    /// Sets [`Limits::max_nodes`].
    pub fn max_nodes(mut self, n: usize) -> Self {
        self.limits.max_nodes = Some(n);
        self
    }
    /// Sets [`Limits::timeout`].
    pub fn timeout(mut self, d: Duration) -> Self {
        self.limits.timeout = Some(d);
        self
    }
    /// Sets [`Limits::cancel`].
    pub fn cancel(mut self, flag: Arc<AtomicBool>) -> Self {
        self.limits.cancel = Some(flag);
        self
    }
    /// Sets [`Limits::deadline`].
    pub fn deadline(mut self, d: Deadline) -> Self {
        self.limits.deadline = Some(d);
        self
    }
    /// Sets [`Limits::max_memory`].
    pub fn max_memory(mut self, bytes: u64) -> Self {
        self.limits.max_memory = Some(bytes);
        self
    }
}

impl Limits {
    /// No limits.
    pub fn new() -> Self {
        Self::default()
    }
    /// Sets [`Limits::max_states`].
    pub fn max_states(mut self, n: usize) -> Self {
        self.max_states = Some(n);
        self
    }
    /// Sets [`Limits::max_nodes`].
    pub fn max_nodes(mut self, n: usize) -> Self {
        self.max_nodes = Some(n);
        self
    }
    /// Sets [`Limits::timeout`].
    pub fn timeout(mut self, d: Duration) -> Self {
        self.timeout = Some(d);
        self
    }
    /// Sets [`Limits::cancel`].
    pub fn cancel(mut self, flag: Arc<AtomicBool>) -> Self {
        self.cancel = Some(flag);
        self
    }
    /// Sets [`Limits::deadline`].
    pub fn deadline(mut self, d: Deadline) -> Self {
        self.deadline = Some(d);
        self
    }
    /// Sets [`Limits::max_memory`].
    pub fn max_memory(mut self, bytes: u64) -> Self {
        self.max_memory = Some(bytes);
        self
    }
}

/// What a trace attached to a verdict shows.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "lowercase"))]
pub enum TraceKind {
    /// A run showing that the query holds (`E<>`, `EX`, `E[ U ]`, `E[]`).
    Witness,
    /// A run showing that the query fails (`A[]`, `AX`, `A<>`, `A[ U ]`, `-->`).
    Counterexample,
}

/// Figures about one check.
#[derive(Clone, Debug, Default, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[non_exhaustive]
pub struct Stats {
    /// Wall-clock seconds.
    pub seconds: f64,
    /// Fixpoint iterations (symbolic) or states labelled (explicit).
    pub iterations: u64,
    /// Peak live BDD nodes (symbolic; 0 for the explicit checker).
    pub peak_nodes: u64,
    /// Which side of a goal-directed check (symbolic, see
    /// [`Options::goal_directed`]) found the answer; `None` when the
    /// answer came from the whole reachable set.
    pub direction: Option<Direction>,
    /// The answer needed no new fixpoint iteration: it was read off sets
    /// the checker kept from earlier questions (the reachable set,
    /// satisfaction sets of shared subformulas), so `iterations` and
    /// `seconds` say nothing about what the question costs on its own.
    pub cached: bool,
}

/// The side of a goal-directed search that found its answer: forward
/// layers from the initial state, or a backward fixpoint from the target.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "lowercase"))]
#[non_exhaustive]
pub enum Direction {
    /// Forward layers from the initial state.
    Forward,
    /// A backward fixpoint from the target.
    Backward,
}

impl Stats {
    /// No work yet.
    pub fn new() -> Self {
        Self::default()
    }
    /// Sets [`Stats::seconds`].
    pub fn seconds(mut self, s: f64) -> Self {
        self.seconds = s;
        self
    }
    /// Sets [`Stats::iterations`].
    pub fn iterations(mut self, n: u64) -> Self {
        self.iterations = n;
        self
    }
    /// Sets [`Stats::peak_nodes`].
    pub fn peak_nodes(mut self, n: u64) -> Self {
        self.peak_nodes = n;
        self
    }
}

/// The state space a checker counts; serialised as `"full"` or
/// `"active-clocks"`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "kebab-case"))]
pub enum StateSpace {
    /// Every state of the discrete-time semantics.
    #[default]
    Full,
    /// The space of the active-clock reduction ([`Options::active_clocks`]):
    /// clocks held at 0 where they are dead.
    ActiveClocks,
}

/// The answer to a query, about the initial state.
///
/// For a value query ([`ValueQuery`], `sup{cond}: e1, e2`) the answer is
/// in [`Verdict::values`], one per expression, each with its witness;
/// `holds` then says whether some reachable state satisfies the condition
/// (so that the values exist), and `trace` is `None`.
#[derive(Clone, Debug)]
#[must_use]
pub struct Verdict {
    /// The query as checked.
    pub query: String,
    /// Whether it holds in the initial state (for a value query: whether
    /// some reachable state satisfies its condition).
    pub holds: bool,
    /// The number of reachable states of the model checked, with the
    /// query's clock caps ([`Formula::clock_caps`]): more than
    /// [`Checker::reachable_states`] when the query compares a clock with a
    /// larger constant than the model does, and the same on every asking.
    /// 0 (never a count: the initial state is reachable) where the
    /// symbolic checker answered by a goal-directed search before the
    /// reachable set was known ([`Options::goal_directed`]).
    pub reachable_states: BigUint,
    /// Which state space `reachable_states` counts. Under the active-clock
    /// reduction the space also depends on the clocks the query reads
    /// (they are kept), so the count may differ from
    /// [`Checker::reachable_states`]'s even with equal caps.
    pub space: StateSpace,
    /// A witness or counterexample, where the query kind has one.
    pub trace: Option<(TraceKind, Trace)>,
    /// Figures.
    pub stats: Stats,
    /// A value query's values, one per expression in order; empty for a
    /// formula.
    pub values: Vec<ExprValue>,
    /// The trace as a table, rendered with the network's names.
    trace_table: Option<String>,
    /// The trace with the network's names.
    trace_view: Option<TraceView>,
}

impl Verdict {
    /// A verdict about `net`; renders the trace (if any) with its names.
    pub fn new(
        net: &Network,
        query: &str,
        holds: bool,
        reachable_states: BigUint,
        trace: Option<(TraceKind, Trace)>,
        stats: Stats,
    ) -> Verdict {
        let trace_table = trace.as_ref().map(|(_, t)| t.display(net).to_string());
        let trace_view = trace.as_ref().map(|(_, t)| t.view(net));
        Verdict {
            query: query.to_string(),
            holds,
            reachable_states,
            space: StateSpace::Full,
            trace,
            stats,
            values: Vec::new(),
            trace_table,
            trace_view,
        }
    }

    /// The verdict of a value query: `holds` when some reachable state
    /// satisfies the condition, and the values.
    pub fn of_values(
        net: &Network,
        query: &str,
        values: Vec<ExprValue>,
        reachable_states: BigUint,
        stats: Stats,
    ) -> Verdict {
        let holds = values.iter().any(|v| v.bound.is_some());
        let mut verdict = Verdict::new(net, query, holds, reachable_states, None, stats);
        verdict.values = values;
        verdict
    }

    /// Whether this is the answer to a value query.
    pub fn is_value(&self) -> bool {
        !self.values.is_empty()
    }

    /// Whether the query holds.
    pub fn holds(&self) -> bool {
        self.holds
    }

    /// The trace rendered as a table with the network's names, if there is one.
    pub fn trace_table(&self) -> Option<&str> {
        self.trace_table.as_deref()
    }

    /// The trace with the network's names, ticks folded into delays, if
    /// there is one.
    pub fn trace_view(&self) -> Option<&TraceView> {
        self.trace_view.as_ref()
    }
}

/// A trace with its kind, as JSON shows it: `{"kind": "counterexample",
/// "loop_start": null, "states": [...]}` (see [`TraceView`]).
#[cfg(feature = "serde")]
#[derive(serde::Serialize)]
pub(crate) struct ShownTraceRef<'a> {
    pub(crate) kind: TraceKind,
    #[serde(flatten)]
    pub(crate) view: &'a TraceView,
}

/// A state count as a JSON number, or a decimal string beyond 64 bits.
#[cfg(feature = "serde")]
pub(crate) struct CountRef<'a>(pub(crate) &'a BigUint);

#[cfg(feature = "serde")]
impl serde::Serialize for CountRef<'_> {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        match u64::try_from(self.0) {
            Ok(n) => s.serialize_u64(n),
            Err(_) => s.serialize_str(&self.0.to_string()),
        }
    }
}

/// `{"query", "holds", "reachable_states", "space", "stats", "trace",
/// "values"}`: the count a number (a decimal string beyond 64 bits), the
/// trace with names while [`Verdict::trace`] holds one, `values` only for a
/// value query.
#[cfg(feature = "serde")]
impl serde::Serialize for Verdict {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeMap;
        let mut map = s.serialize_map(None)?;
        map.serialize_entry("query", &self.query)?;
        map.serialize_entry("holds", &self.holds)?;
        map.serialize_entry("reachable_states", &CountRef(&self.reachable_states))?;
        map.serialize_entry("space", &self.space)?;
        map.serialize_entry("stats", &self.stats)?;
        if let (Some((kind, _)), Some(view)) = (&self.trace, &self.trace_view) {
            map.serialize_entry("trace", &ShownTraceRef { kind: *kind, view })?;
        }
        if self.is_value() {
            map.serialize_entry("values", &self.values)?;
        }
        map.end()
    }
}

/// The verdict in a line (a value query's values), the figures in
/// another, then the trace table (each value's witness).
impl std::fmt::Display for Verdict {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        if self.is_value() {
            let shown: Vec<String> = self.values.iter().map(|v| v.to_string()).collect();
            if self.holds {
                writeln!(f, "`{}`: {}", self.query, shown.join(", "))?;
            } else {
                writeln!(
                    f,
                    "`{}`: no reachable state satisfies the condition",
                    self.query
                )?;
            }
        } else {
            let word = if self.holds { "holds" } else { "does not hold" };
            writeln!(f, "`{}` {word}", self.query)?;
        }
        write!(
            f,
            "  {} reachable states{}, ",
            self.reachable_states,
            match self.space {
                StateSpace::Full => "",
                StateSpace::ActiveClocks => " (active-clock reduced space)",
            },
        )?;
        if self.stats.cached {
            f.write_str("answered from sets kept from earlier questions")?;
        } else {
            write!(
                f,
                "{:.3} s, {} iterations",
                self.stats.seconds, self.stats.iterations
            )?;
        }
        if self.stats.peak_nodes > 0 {
            write!(f, ", peak {} BDD nodes", self.stats.peak_nodes)?;
        }
        if let (Some((kind, _)), Some(table)) = (&self.trace, &self.trace_table) {
            let what = match kind {
                TraceKind::Witness => "witness",
                TraceKind::Counterexample => "counterexample",
            };
            write!(f, "\n{what}:\n{}", table.trim_end())?;
        }
        for v in &self.values {
            if let Some(table) = v.witness_table() {
                write!(f, "\nwitness of {v}:\n{}", table.trim_end())?;
            }
        }
        Ok(())
    }
}

/// Which work limit ended a check.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Limit {
    /// [`Limits::max_states`].
    States(usize),
    /// [`Limits::max_nodes`] (or the BDD manager's capacity).
    Nodes(usize),
    /// The default limit on BDD nodes, without [`Limits::max_nodes`]: a
    /// share of the memory available when the checker was made, in bytes
    /// (the nodes of one state space, as many as fit in it).
    Memory(u64),
    /// [`Limits::timeout`] or [`Limits::deadline`], with its timeout.
    Timeout(Duration),
    /// [`Limits::max_memory`] (or its default), in bytes of resident memory.
    ResidentMemory(u64),
    /// [`Limits::cancel`].
    Cancelled,
    /// A capacity of the symbolic encoder, such as the number of
    /// transition partitions of one edge's `select`s (the error's progress
    /// text names the construct).
    Capacity,
}

/// "memory limit: 5.5 GiB", "node limit: 1000 nodes", "timeout: 2 s".
impl std::fmt::Display for Limit {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Limit::States(n) => write!(f, "state limit: {n} states"),
            Limit::Nodes(n) => write!(f, "node limit: {n} BDD nodes"),
            Limit::Memory(bytes) => write!(
                f,
                "memory limit: {:.1} GiB of BDD nodes",
                *bytes as f64 / (1u64 << 30) as f64
            ),
            Limit::Timeout(d) => write!(f, "timeout: {} s", d.as_secs_f64()),
            Limit::ResidentMemory(bytes) => write!(
                f,
                "memory limit: {:.1} GiB resident",
                *bytes as f64 / (1u64 << 30) as f64
            ),
            Limit::Cancelled => f.write_str("cancelled"),
            Limit::Capacity => f.write_str("encoder capacity"),
        }
    }
}

/// Why a check gave no verdict.
#[derive(Clone, Debug, Error)]
#[non_exhaustive]
pub enum CheckError {
    /// The query is wrong.
    #[error("bad query: {0}")]
    Query(#[from] QueryError),
    /// The model commits an error on some reachable transition.
    #[error("model error: {0}")]
    Fault(Box<FaultReport>),
    /// A work limit was reached.
    #[error("work limit reached ({limit}) {progress}")]
    Limit {
        /// Which one.
        limit: Limit,
        /// How far the check got, in words.
        progress: String,
    },
    /// A valuation that does not fit the network's parameters.
    #[error("{0}")]
    Valuation(ModelError),
    /// A bug in clocksmith: an engine produced a trace the semantics rejects,
    /// or the engines' internal invariants failed. Please report it.
    #[error("internal error (a bug in clocksmith, please report it): {0}")]
    Internal(String),
}

/// A model checker for CTL over a network's discrete-time semantics.
///
/// On a network with parameters, `check` holds when the query holds for
/// every valuation, and the counts are over all valuations; see
/// [the module docs](crate::check#parameters-and-what-a-check-means) for the meaning and for [`Checker::synthesize`].
pub trait Checker {
    /// The network being checked.
    fn network(&self) -> &Network;

    /// Parses, resolves and checks a query in the initial state: a
    /// formula, or a value query ([`Checker::check_value`]).
    fn check(&mut self, query: &str) -> Result<Verdict, CheckError> {
        match Question::parse(self.network(), query)? {
            Question::Formula(f) => self.check_formula(query, &f),
            Question::Value(q) => self.check_value(query, &q),
        }
    }

    /// Answers a value query: for each expression, its largest (`sup`) or
    /// smallest (`inf`) value over the reachable states where the
    /// condition holds, with a run reaching a state that has it; `text`
    /// names the verdict. On a network with parameters the states are
    /// those of every valuation. A model error on a reachable transition,
    /// or in evaluating the query in a reachable state, is the error.
    fn check_value(&mut self, text: &str, q: &ValueQuery) -> Result<Verdict, CheckError>;

    /// Checks a resolved formula; `text` is how the verdict names it.
    fn check_formula(&mut self, text: &str, f: &Formula) -> Result<Verdict, CheckError>;

    /// Whether a resolved formula holds: [`Checker::check_formula`]'s
    /// `holds` without its trace (the vacuity checks ask one per atom). An
    /// engine may skip building the trace; the default does not.
    fn holds_formula(&mut self, text: &str, f: &Formula) -> Result<bool, CheckError> {
        Ok(self.check_formula(text, f)?.holds)
    }

    /// The number of reachable states satisfying `f` (a stronger answer than
    /// the verdict, used to compare engines), in the space `f` is checked on:
    /// the reduced one under [`Options::active_clocks`].
    fn count_satisfying(&mut self, f: &Formula) -> Result<BigUint, CheckError>;

    /// The number of reachable states of the full space (the semantics in
    /// [`crate::semantics`], whatever [`Options::active_clocks`] says), with the
    /// model's own clock caps
    /// ([`Semantics::model_caps`](crate::semantics::Semantics::model_caps)).
    /// Under the reduction this explores a space no verdict needs: it is
    /// computed only when asked for.
    fn reachable_states(&mut self) -> Result<BigUint, CheckError>;

    /// The number of states of the space the checks explore, with the
    /// model's own clock caps, and which space that is: the full space, or
    /// the active-clock reduced one ([`Options::active_clocks`], keeping no
    /// clock for a query; a query reading clocks keeps those, so its
    /// [`Verdict::reachable_states`] may be larger).
    fn explored_states(&mut self) -> Result<(BigUint, StateSpace), CheckError>;

    /// [`Checker::explored_states`] where the space's reachable set is
    /// known, `None` where it is not and would have to be computed for
    /// the count alone (the symbolic checker's goal-directed checks answer
    /// without it, see [`Options::goal_directed`]). By default the count.
    fn known_explored_states(&mut self) -> Result<Option<(BigUint, StateSpace)>, CheckError> {
        self.explored_states().map(Some)
    }

    /// The parameter valuations for which `query` holds in the initial
    /// state (see [the module docs](crate::check#parameters-and-what-a-check-means)).
    fn synthesize(&mut self, query: &str) -> Result<Synthesis, CheckError> {
        let f = Formula::parse(self.network(), query)?;
        self.synthesize_formula(query, &f)
    }

    /// [`Checker::synthesize`] for a resolved formula; `text` names it.
    fn synthesize_formula(&mut self, text: &str, f: &Formula) -> Result<Synthesis, CheckError>;

    /// The verdict of `query` for the parameter valuation `v` alone: its
    /// trace starts in `v`'s initial state, its count is of `v`'s states.
    fn check_valuation(&mut self, query: &str, v: &Valuation) -> Result<Verdict, CheckError> {
        let f = Formula::parse(self.network(), query)?;
        self.check_valuation_formula(query, &f, v)
    }

    /// [`Checker::check_valuation`] for a resolved formula.
    fn check_valuation_formula(
        &mut self,
        text: &str,
        f: &Formula,
        v: &Valuation,
    ) -> Result<Verdict, CheckError>;
}

/// An error unless `v` is a valuation of `net`'s parameters.
pub(crate) fn valuation_of(net: &Network, v: &Valuation) -> Result<(), CheckError> {
    if net.is_valuation(v) {
        Ok(())
    } else {
        net.with_valuation(v)
            .map(|_| ())
            .map_err(CheckError::Valuation)
    }
}
