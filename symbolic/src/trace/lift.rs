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

/// At most this many walks of a loop before giving up (a clock reaches its
/// cap within `cap + 1` walks, so this is never reached on a sound reduction).
const MAX_LOOP_WALKS: usize = 100_000;

/// `trace` (a run of `net.reduce_clocks(..)` with caps `caps`) as a run of
/// `net`; an error says why it is not one (a bug in the reduction).
pub fn lift(net: &Network, caps: &[i64], trace: &Trace) -> Result<Trace, String> {
    let sem = Semantics::with_caps(net, caps);
    // Every clock is 0 initially in both spaces.
    if !sem.is_initial(&trace.initial) {
        return Err("the trace does not start in an initial state".into());
    }
    let mut out = Trace {
        initial: trace.initial.clone(),
        steps: Vec::new(),
        loop_start: None,
    };
    let mut cur = out.initial.clone();
    let step = |from: &State, t: &Transition, index: usize| -> Result<State, String> {
        sem.step(from, t)
            .map_err(|e| format!("step {}: {e}", index + 1))?
            .ok_or_else(|| {
                format!(
                    "step {}: `{}` is not enabled in the full space",
                    index + 1,
                    t.display(net)
                )
            })
    };
    for (i, (t, _)) in trace.steps.iter().enumerate() {
        cur = step(&cur, t, i)?;
        out.steps.push((t.clone(), cur.clone()));
    }
    let Some(k) = trace.loop_start else {
        return Ok(out);
    };
    // Walk the loop until the state at its end repeats one at its start.
    let body: Vec<Transition> = trace.steps[k..].iter().map(|(t, _)| t.clone()).collect();
    let mut seen: HashMap<State, usize> = HashMap::new();
    let start_of_first = if k == 0 {
        out.initial.clone()
    } else {
        out.steps[k - 1].1.clone()
    };
    seen.insert(start_of_first, k);
    for _ in 0..MAX_LOOP_WALKS {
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
    Err("the loop does not close in the full space".into())
}
