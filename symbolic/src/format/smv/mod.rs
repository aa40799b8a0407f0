//! NuSMV's SMV language: [`export`] writes a network, with the same
//! discrete-time semantics, and its queries as CTL `SPEC`s. See
//! `docs/tchecker-nusmv.md` for the full mapping; in short:
//!
//! - one `MODULE main`; a location variable `l_<i>` per process (a range
//!   over its location indices), `v_<i>` per integer variable (its range),
//!   `c_<i>` per clock (`0..cap`, the cap being the IR's, raised for the
//!   constants of all the exported queries at once, where the checkers
//!   raise it for each query alone: the verdicts are the same), and `err`;
//!   comments name each variable, declared in the order of the symbolic
//!   engine's BDD variables (NuSMV keeps the declared order); `INIT` fixes every initial value but a
//!   network parameter's, which is free in its range (NuSMV's verdicts,
//!   like clocksmith's, are then over every valuation);
//! - an input variable `step` chooses the transition: one value per set of
//!   processes moving together (its action transitions — internal edges,
//!   binary pairs, broadcast combinations; selects unrolled — are one
//!   disjunction sharing what they leave unchanged), `tick`, `fault` and
//!   `stutter`. `en_<t>` (a `DEFINE`) says
//!   when transition `t` is enabled: sources, guards, the committed rule,
//!   for a broadcast the receivers that stay out having no enabled edge, and
//!   every invariant after the updates, which run in order (sender first)
//!   by symbolic execution;
//! - `tick` is enabled when no process is committed or urgent, no
//!   transition on an urgent channel is enabled, and the invariants hold
//!   after every clock advances by one (capped);
//! - **model errors** are not wrapped: `fault_now` holds in a state where
//!   clocksmith reports a model error (a guard that faults at a current
//!   location, or an update of an enabled-before-invariants transition that
//!   leaves a range, divides by zero, indexes out of bounds, or resets a
//!   clock to a negative value); its only successor is the error state
//!   `err`, which loops. The last `SPEC` is `AG !err`: it is false exactly
//!   when clocksmith would report a model error, and then the other
//!   verdicts are not clocksmith's (which gives none). Invariants and
//!   channel indices that could fault are rejected;
//! - `stutter` loops in a state without any other successor (paths are
//!   maximal, see [`crate::semantics`]); `dl` is `deadlock`: no action
//!   transition enabled now or after any number of ticks (the chain of
//!   ticks is unrolled up to the largest cap, after which it is constant);
//! - queries: every CTL operator, `-->` as `AG (p -> AF q)`. Time
//!   divergence (fair CTL) is not exported.
//!
//! Declared functions are inlined by the same symbolic execution (a
//! `return` under a condition guards what follows it; ending without one
//! in a function with a result is a fault), and expressions that would be
//! copied (call arguments, indices, dividends) are named by `DEFINE`s.

mod export;

pub use export::export;

/// The name of the format in errors.
pub(crate) const SMV: &str = "NuSMV";
