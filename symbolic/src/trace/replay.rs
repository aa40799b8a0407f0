//! Replay: checking a trace against the semantics, step by step.

use crate::model::Network;
use crate::semantics::{Fault, InvalidState, Semantics, StepError, Trace};
use thiserror::Error;

/// Why a trace is not a run of the network.
#[derive(Clone, Debug, PartialEq, Eq, Error)]
pub enum ReplayError {
    /// The first state is not an initial state (one per parameter valuation).
    #[error("the trace does not start in the initial state")]
    NotInitial,
    /// A state of the trace is not a state of the network.
    #[error("state {index} of the trace is not a state of the network: {error}")]
    InvalidState {
        /// Its index (0 = the initial state, k = after step k).
        index: usize,
        /// What is wrong with it.
        error: InvalidState,
    },
    /// The model faults in a state the trace leaves.
    #[error("the model faults in state {index} of the trace: {fault}")]
    Fault {
        /// The state's index.
        index: usize,
        /// The fault.
        fault: Fault,
    },
    /// A step's transition is not enabled in the state before it.
    #[error("step {step}: transition {transition} is not enabled")]
    NotEnabled {
        /// The step, from 1.
        step: usize,
        /// The transition, as text.
        transition: String,
    },
    /// A step's transition is enabled but leads to another state.
    #[error("step {step}: transition {transition} leads to a different state than the trace says")]
    WrongTarget {
        /// The step, from 1.
        step: usize,
        /// The transition, as text.
        transition: String,
    },
    /// The loop of a lasso is not one.
    #[error("bad loop: {reason}")]
    BadLoop {
        /// Why.
        reason: String,
    },
}

/// Checks that `trace` is a run of `net` under the semantics with clock
/// caps `caps` (see [`Semantics::with_caps`]): it starts in an initial
/// state (the initial state of some parameter valuation), every step is a transition enabled in the state before it and
/// leads to the state after it ([`Transition::Stutter`](crate::semantics::Transition::Stutter) only in a
/// time-lock, back to the same state), and, for a lasso, the last state
/// equals the state at `loop_start` with at least one step in between.
///
/// The last state of a finite trace is not expanded, so the trace of a
/// [`FaultReport`](crate::semantics::FaultReport), which ends in the
/// faulting state, replays.
pub fn replay(net: &Network, caps: &[i64], trace: &Trace) -> Result<(), ReplayError> {
    let sem = Semantics::with_caps(net, caps);
    for (index, s) in trace.states().enumerate() {
        sem.validate(s)
            .map_err(|error| ReplayError::InvalidState { index, error })?;
    }
    if !sem.is_initial(&trace.initial) {
        return Err(ReplayError::NotInitial);
    }
    let mut prev = &trace.initial;
    for (i, (t, next)) in trace.steps.iter().enumerate() {
        let step = i + 1;
        let label = || t.display(net).to_string();
        let found = match sem.step(prev, t) {
            Ok(found) => found,
            Err(StepError::Fault(fault)) => return Err(ReplayError::Fault { index: i, fault }),
            Err(StepError::InvalidState(error)) => {
                return Err(ReplayError::InvalidState { index: i, error })
            }
            // `step` evaluates only the network's own expressions.
            Err(StepError::ForeignExpression) => {
                return Err(ReplayError::NotEnabled {
                    step,
                    transition: label(),
                })
            }
        };
        match found {
            None => {
                return Err(ReplayError::NotEnabled {
                    step,
                    transition: label(),
                })
            }
            Some(s) if s != *next => {
                return Err(ReplayError::WrongTarget {
                    step,
                    transition: label(),
                })
            }
            Some(_) => {}
        }
        prev = next;
    }
    if let Some(k) = trace.loop_start {
        let n = trace.steps.len();
        if k >= n {
            return Err(ReplayError::BadLoop {
                reason: format!("the loop starts at state {k}, but the trace has only {n} step(s) (a loop needs one)"),
            });
        }
        let start = trace.states().nth(k);
        if start != Some(trace.last()) {
            return Err(ReplayError::BadLoop {
                reason: format!("the last state is not state {k}, where the loop starts"),
            });
        }
    }
    Ok(())
}
