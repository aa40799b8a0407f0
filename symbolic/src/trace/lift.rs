//! Traces found under the active-clock reduction, shown in the full space.
//!
//! A checker with [`crate::check::Options::active_clocks`] explores the
//! reduced network, where dead clocks read 0. The reduction is a
//! bisimulation that keeps transition labels, so the same transitions,
//! replayed on the full network from its initial state, form a run there
//! whose states differ only in dead clocks. A lasso's loop may need to be
//! walked a few times before the full states repeat (a dead clock rises to
//! its cap meanwhile); the lifted lasso closes at the first repetition.

use crate::model::Network;
use crate::semantics::{Semantics, State, Trace, Transition};
use std::collections::HashMap;

/// A lifted trace longer than this is an error rather than a memory hog
/// (a loop through a location where a clock with a huge cap is dead must
/// be walked up to `cap + 1` times in the full space).
pub const MAX_LIFTED_STEPS: usize = 1_000_000;

/// Why a trace could not be lifted.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum LiftError {
    /// The lifted lasso would be longer than [`MAX_LIFTED_STEPS`].
    #[error("the lasso in the full space is longer than {MAX_LIFTED_STEPS} steps")]
    TooLong,
    /// The trace is not a run of the reduced network (a bug, or a trace
    /// from elsewhere).
    #[error("{0}")]
    NotARun(String),
}

/// `trace` (a run of the network the active-clock reduction makes of `net`,
/// with caps `caps`) as a run of `net`.
pub fn lift(net: &Network, caps: &[i64], trace: &Trace) -> Result<Trace, LiftError> {
    lift_run(net, caps, trace).map_err(|e| match e {
        Some(why) => LiftError::NotARun(why),
        None => LiftError::TooLong,
    })
}

/// [`lift`], with `None` for a lasso that is too long.
fn lift_run(net: &Network, caps: &[i64], trace: &Trace) -> Result<Trace, Option<String>> {
    let sem = Semantics::with_caps(net, caps);
    // Every clock is 0 initially in both spaces.
    if !sem.is_initial(&trace.initial) {
        return Err(Some("the trace does not start in an initial state".into()));
    }
    let mut out = Trace {
        initial: trace.initial.clone(),
        steps: Vec::new(),
        loop_start: None,
    };
    let mut cur = out.initial.clone();
    let step = |from: &State, t: &Transition, index: usize| -> Result<State, Option<String>> {
        sem.step(from, t)
            .map_err(|e| Some(format!("step {}: {e}", index + 1)))?
            .ok_or_else(|| {
                Some(format!(
                    "step {}: `{}` is not enabled in the full space",
                    index + 1,
                    t.display(net)
                ))
            })
    };
    for (i, (t, _)) in trace.steps.iter().enumerate() {
        cur = step(&cur, t, i)?;
        out.steps.push((t.clone(), cur.clone()));
    }
    let Some(k) = trace.loop_start else {
        return Ok(out);
    };
    if k >= trace.steps.len() {
        return Err(Some(format!(
            "the loop starts at state {k} of a trace with {} steps",
            trace.steps.len()
        )));
    }
    // Every dead clock is reset in the loop or rises by one per walk until
    // its cap, so the full states at the loop's start repeat within
    // `max cap + 2` walks.
    let max_walks = caps.iter().copied().max().unwrap_or(0).max(0) as usize + 2;
    // Walk the loop until the state at its end repeats one at its start.
    let body: Vec<Transition> = trace.steps[k..].iter().map(|(t, _)| t.clone()).collect();
    let mut seen: HashMap<State, usize> = HashMap::new();
    let start_of_first = if k == 0 {
        out.initial.clone()
    } else {
        out.steps[k - 1].1.clone()
    };
    seen.insert(start_of_first, k);
    for _ in 0..max_walks {
        if out.steps.len() + body.len() > MAX_LIFTED_STEPS {
            return Err(None);
        }
        if let Some(&at) = seen.get(&cur) {
            out.loop_start = Some(at);
            return Ok(out);
        }
        seen.insert(cur.clone(), out.steps.len());
        for t in &body {
            let i = out.steps.len();
            cur = step(&cur, t, i)?;
            out.steps.push((t.clone(), cur.clone()));
        }
    }
    Err(Some("the loop does not close in the full space".into()))
}
