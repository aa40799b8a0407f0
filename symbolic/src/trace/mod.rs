//! Traces as evidence: replay on the explicit semantics (every engine's
//! traces are replayed before they are shown; one that does not replay is a
//! bug), a readable table of a trace, and traces of the active-clock
//! reduction shown in the full space.

mod display;
mod fault;
mod lift;
mod replay;
mod view;

pub use display::{StateDisplay, TraceDisplay, TransitionDisplay};
pub use lift::{lift, LiftError, MAX_LIFTED_STEPS};
pub use replay::{replay, ReplayError};
pub use view::{MoveView, StateView, StepKind, StepView, TraceView, VarValue};
