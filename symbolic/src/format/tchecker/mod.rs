//! TChecker's text format (`system:`, `process:`, `int:`, `clock:`,
//! `event:`, `location:`, `edge:`, `sync:`; see TChecker's
//! `doc/file-format.md`): [`import`] reads it, [`export`] writes any
//! network without parameters in it. The mapping, what is exact and what
//! is rejected, is in `docs/tchecker-nusmv.md`; in short:
//!
//! - **Processes** keep their names (TChecker's `P1` is clocksmith's `P1`),
//!   each an automaton of its own; all variables and clocks are global, as
//!   in TChecker. `int:N:...` with `N > 1` is an array; `clock:N:x` with
//!   `N > 1` becomes the clocks `x[0]`, …, indexed by constants only.
//! - **Sync vectors.** A vector of two strong constraints is a binary
//!   channel (the process declared first sends, so both tools run the
//!   updates in process order); one strong constraint with weak ones is a
//!   broadcast from the strong process to the weak ones. Each vector gets
//!   its own channel, and an edge whose event takes part in several
//!   vectors is one edge per vector. Every other vector (three or more
//!   strong constraints, two strong and a weak one, only weak ones) is an
//!   n-way rendezvous that binary and broadcast channels cannot express
//!   exactly (committed intermediate steps would add states and let a
//!   later guard see an earlier update), so it is rejected with its line.
//!   An event that is in no vector with a process is internal to it.
//! - **Weak constraints.** TChecker makes a weak process take part when it
//!   has an edge with the event from its location; a clocksmith broadcast
//!   receiver takes part when its guard holds. The two agree on unguarded
//!   edges, so a guarded weak edge is rejected unless edges marked with the
//!   attribute [`SKIP_ATTRIBUTE`] leave the same location with the same
//!   event: the exporter writes those (guard: the complement of the other
//!   guards, no update, back to the same location), so that the process
//!   always takes part and a false guard has no effect — exactly a
//!   broadcast receiver — and the importer drops them again.
//! - **Semantics.** TChecker's time is dense, clocksmith's discrete: for
//!   closed constraints (`<=`, `>=`, `==`) reachability is the same
//!   (digital clocks), with strict ones clocksmith's answer is about
//!   integer time only (the export lists the strict constraints in its
//!   header). An update that leaves a variable's range is a model error in
//!   clocksmith (reported with a trace) but makes TChecker skip the
//!   transition: verdicts agree on models where clocksmith reports none.
//! - **Queries.** TChecker has no query language; `tck-reach -l a,b` asks
//!   whether a state with all the labels is reachable. The exporter turns
//!   `E<> p` and `A[] p`, for `p` a boolean combination of locations, into
//!   labels: `p` (or `not p` for `A[]`) in disjunctive form, one disjunct
//!   per `tck-reach` call, one label per process the disjunct constrains,
//!   on the locations it allows. The header says which call answers what.
//!   The importer makes each label `L` the query `E<> (P.l or …)` over the
//!   locations carrying it.

mod export;
mod import;

pub use export::export;
pub use import::import;

/// The name of the format in errors.
pub(crate) const TCHECKER: &str = "TChecker";

/// The edge attribute that marks the complement edges the exporter adds to
/// the receivers of a broadcast (see the module docs).
pub const SKIP_ATTRIBUTE: &str = "clocksmith_skip";
