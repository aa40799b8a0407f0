//! The time, cancel and memory limits of one check, as one object that the
//! places where work grows ask cheaply: the BDD operations (so encoding,
//! relation building and every fixpoint), the evaluation of functions and
//! loops, and the enumeration of `select` values.
//!
//! A check *enters* its budget ([`Budget::enter`]) for as long as it runs;
//! [`exceeded`] then answers for the budget entered last on this thread.
//! The deep loops reach it without a parameter threaded through every
//! evaluator and encoder signature, and code run outside a check (a
//! simulation, a unit test) has no budget and is never stopped.

use super::{CheckError, Limit, Options};
use crate::semantics::FaultKind;
use crate::trace::ReplayError;
use std::cell::RefCell;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::time::{Duration, Instant};

/// A point in time after which work stops, with the timeout it came from
/// (what [`Limit::Timeout`] reports): the end of a whole run of checks,
/// shared by all of them ([`Limits::deadline`](super::Limits::deadline)).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Deadline {
    /// When work stops.
    pub at: Instant,
    /// The timeout it ends, as reported.
    pub timeout: Duration,
}

impl Deadline {
    /// The deadline `timeout` from now; `None` when that instant is beyond
    /// what the clock represents (no deadline).
    pub fn after(timeout: Duration) -> Option<Deadline> {
        Instant::now()
            .checked_add(timeout)
            .map(|at| Deadline { at, timeout })
    }
}

/// How often [`exceeded`] looks at the clock: once per this many calls
/// (a call costs a decrement otherwise).
const CALLS_PER_LOOK: u32 = 64;

/// How often the resident memory is read (a read of `/proc`), at most.
const MEMORY_LOOK_INTERVAL: Duration = Duration::from_millis(20);

/// The limits of one check in force: its deadline, its cancel flag and its
/// memory limit.
#[derive(Clone, Debug)]
pub(crate) struct Budget {
    deadline: Option<Deadline>,
    cancel: Option<Arc<AtomicBool>>,
    /// Bytes of resident memory the process may reach.
    memory: Option<u64>,
    countdown: u32,
    next_memory_look: Instant,
    /// The limit once reached: every later question answers it again.
    reached: Option<Limit>,
}

impl Budget {
    /// The budget of a check of `options` starting now: the earlier of the
    /// run's deadline and the check's own timeout, the cancel flag, and the
    /// memory limit.
    pub(crate) fn new(options: &Options) -> Budget {
        let now = Instant::now();
        let limits = &options.limits;
        let own = limits
            .timeout
            .and_then(|timeout| now.checked_add(timeout).map(|at| Deadline { at, timeout }));
        let deadline = match (own, limits.deadline) {
            (Some(a), Some(b)) => Some(if a.at <= b.at { a } else { b }),
            (a, b) => a.or(b),
        };
        Budget {
            deadline,
            cancel: limits.cancel.clone(),
            memory: limits.max_memory.or_else(default_memory_limit),
            countdown: 0,
            next_memory_look: now,
            reached: None,
        }
    }

    /// The limit reached now, if any: the cancel flag, the deadline, then
    /// the resident memory (read at most every few milliseconds).
    pub(crate) fn reached(&mut self) -> Option<Limit> {
        if self.reached.is_none() {
            self.reached = self.look();
        }
        self.reached
    }

    fn look(&mut self) -> Option<Limit> {
        if self
            .cancel
            .as_ref()
            .is_some_and(|c| c.load(Ordering::Relaxed))
        {
            return Some(Limit::Cancelled);
        }
        let now = Instant::now();
        if let Some(d) = self.deadline.filter(|d| now >= d.at) {
            return Some(Limit::Timeout(d.timeout));
        }
        if let Some(limit) = self.memory {
            if now >= self.next_memory_look {
                self.next_memory_look = now + MEMORY_LOOK_INTERVAL;
                if resident_memory().is_some_and(|r| r > limit) {
                    return Some(Limit::ResidentMemory(limit));
                }
            }
        }
        None
    }

    /// Makes this the budget [`exceeded`] answers for on this thread until
    /// the guard is dropped (then the one entered before is again).
    pub(crate) fn enter(&self) -> Entered {
        ACTIVE.with(|a| a.borrow_mut().push(self.clone()));
        Entered { _private: () }
    }
}

/// A budget entered on this thread; dropping it leaves the budget.
#[derive(Debug)]
pub(crate) struct Entered {
    _private: (),
}

impl Drop for Entered {
    fn drop(&mut self) {
        ACTIVE.with(|a| {
            a.borrow_mut().pop();
        });
    }
}

thread_local! {
    /// The budgets entered on this thread, the innermost last.
    static ACTIVE: RefCell<Vec<Budget>> = const { RefCell::new(Vec::new()) };
}

/// The limit the check running on this thread has reached, if any: its
/// cancel flag, deadline or memory limit. Cheap (the clock is read once
/// every few dozen calls), so loops may ask it at every step. `None`
/// outside a check.
pub(crate) fn exceeded() -> Option<Limit> {
    ACTIVE.with(|a| {
        let mut a = a.borrow_mut();
        let b = a.last_mut()?;
        if let Some(limit) = b.reached {
            return Some(limit);
        }
        if b.countdown > 0 {
            b.countdown -= 1;
            return None;
        }
        b.countdown = CALLS_PER_LOOK - 1;
        b.reached()
    })
}

/// The error of a check whose evaluation stopped at a limit
/// ([`FaultKind::Stopped`]), `doing` saying where; `None` for a model error.
pub(crate) fn stopped(kind: &FaultKind, doing: &str) -> Option<CheckError> {
    match kind {
        FaultKind::Stopped(limit) => Some(CheckError::Limit {
            limit: *limit,
            progress: format!("({doing})"),
        }),
        _ => None,
    }
}

/// [`stopped`] for a trace that did not replay because its check stopped.
pub(crate) fn stopped_replay(e: &ReplayError) -> Option<CheckError> {
    match e {
        ReplayError::Fault { fault, .. } => stopped(&fault.kind, "replaying a trace"),
        _ => None,
    }
}

/// The share of the machine's memory a check may make the process use
/// by default, in quarters: three quarters of what was available when the
/// check started plus what the process already held.
const DEFAULT_MEMORY_QUARTERS: u64 = 3;

/// The default limit on resident memory: [`DEFAULT_MEMORY_QUARTERS`] of
/// the memory available now plus the process's own; `None` where these
/// cannot be read.
fn default_memory_limit() -> Option<u64> {
    let available = crate::symbolic::machine::available_memory()?;
    let own = resident_memory().unwrap_or(0);
    Some((available / 4).saturating_mul(DEFAULT_MEMORY_QUARTERS) + own)
}

/// The resident memory of this process in bytes (`/proc/self/statm`),
/// `None` where it cannot be read.
pub(crate) fn resident_memory() -> Option<u64> {
    let statm = std::fs::read_to_string("/proc/self/statm").ok()?;
    let pages: u64 = statm.split_whitespace().nth(1)?.parse().ok()?;
    // Linux pages are 4 KiB on the machines this reads /proc on.
    pages.checked_mul(4096)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn no_budget_outside_a_check() {
        assert_eq!(exceeded(), None);
    }

    #[test]
    fn a_past_deadline_is_reached_and_left_with_the_guard() {
        let options = Options::new().timeout(Duration::ZERO);
        let budget = Budget::new(&options);
        {
            let _in = budget.enter();
            let stop = (0..CALLS_PER_LOOK + 1).find_map(|_| exceeded());
            assert_eq!(stop, Some(Limit::Timeout(Duration::ZERO)));
        }
        assert_eq!(exceeded(), None);
    }

    #[test]
    fn the_earlier_of_the_run_deadline_and_the_timeout_counts() {
        let run = Deadline::after(Duration::ZERO).unwrap();
        let options = Options::new()
            .timeout(Duration::from_secs(3600))
            .deadline(run);
        let mut budget = Budget::new(&options);
        assert_eq!(budget.reached(), Some(Limit::Timeout(Duration::ZERO)));
    }

    #[test]
    fn a_memory_limit_below_the_process_is_reached() {
        if resident_memory().is_none() {
            return;
        }
        let mut budget = Budget::new(&Options::new().max_memory(1));
        assert_eq!(budget.reached(), Some(Limit::ResidentMemory(1)));
    }

    #[test]
    fn the_cancel_flag_stops() {
        let flag = Arc::new(AtomicBool::new(true));
        let mut budget = Budget::new(&Options::new().cancel(flag));
        assert_eq!(budget.reached(), Some(Limit::Cancelled));
    }
}
