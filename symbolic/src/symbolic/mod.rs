//! The symbolic checker: states in BDDs, every temporal operator a fixpoint.
//!
//! [`SymbolicChecker`] encodes a network once per state space
//! (`crate::encode`: each variable a block of BDD variables), builds its
//! partitioned transition relation (`crate::relation`), computes the
//! reachable set forward, and evaluates formulas backwards inside it. The
//! parts, each in its own file:
//!
//! - `options`: [`SymbolicOptions`], the engine's tuning (none of it changes
//!   an answer), and how what is left unset is chosen;
//! - `machine`: the memory and cores the defaults are chosen from;
//! - `checker`: the checker, its kept encodings, the [`Checker`](crate::check::Checker) impl;
//! - `reach`: the reachable set (breadth-first, chained or delay-closed);
//! - `eval`: formulas to satisfaction sets, one case per operator;
//! - `fixpoint`: one function per CTL operator, its recurrence in its doc;
//! - `goal`: `E<> p` and `A[] p` at the top of a query answered by a
//!   search for the target (forward, backward or both) instead of the whole
//!   reachable set ([`GoalSearch`], [`Options::goal_directed`](crate::check::Options::goal_directed));
//! - `witness`: witnesses and counterexamples read off the BDD layers,
//!   replayed on the explicit semantics before they are returned;
//! - `synthesis`: parameter synthesis, the valuations searched in groups
//!   (all at once, in boxes or one by one, [`SynthesisSplit`]);
//! - `value`: value queries (`sup`, `inf`) by a binary search on thresholds;
//! - `work`: the work limits of one check.

mod checker;
mod eval;
mod fixpoint;
mod goal;
pub(crate) mod machine;
mod options;
mod reach;
mod synthesis;
mod value;
mod witness;
mod work;

pub use crate::bdd::Backend;
pub use crate::encode::OrderHint;
pub use crate::relation::PreImage;
pub use checker::{Diagnostics, SymbolicChecker};
pub use goal::GoalSearch;
pub use options::{Reachability, SymbolicOptions, SynthesisSplit, Tuning, SYNTHESIS_BUDGET_SHARE};
