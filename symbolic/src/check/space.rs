//! What a checker's state space is built for, and a small cache of built
//! spaces. Both checkers answer each question on the space of its own
//! [`SpaceKey`] (the model's clock caps raised by that question's
//! constants), so no answer depends on the questions asked before; the
//! cache only saves rebuilding a space that a recent question used.

use crate::check::{CheckError, Options};
use crate::ctl::{Formula, ValueQuery};
use crate::model::{ClockId, Network};
use crate::semantics::{FaultReport, Semantics, Trace};
use std::collections::BTreeSet;

/// Everything a state space (the explicit graph, or the symbolic encoding
/// and its reachable set) depends on besides the network and the options:
/// two questions with equal keys are answered on the same space.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub(crate) struct SpaceKey {
    /// The clock caps, indexed by clock.
    pub caps: Vec<i64>,
    /// With the active-clock reduction ([`Options::active_clocks`]): the
    /// clocks kept alive everywhere, those the query reads.
    pub reduction: Option<BTreeSet<ClockId>>,
}

impl SpaceKey {
    /// The model's full space, with its own caps: what
    /// `reachable_states()` counts, whatever the options.
    pub(crate) fn full(net: &Network) -> SpaceKey {
        SpaceKey {
            caps: Semantics::model_caps(net),
            reduction: None,
        }
    }

    /// The model's own space under `options`, for questions without a
    /// query (`explored_states()`): reduced, keeping no clock, under
    /// [`Options::active_clocks`].
    pub(crate) fn model(net: &Network, options: &Options) -> SpaceKey {
        SpaceKey {
            caps: Semantics::model_caps(net),
            reduction: options.active_clocks.then(BTreeSet::new),
        }
    }

    /// The space `f` is checked on ([`Formula::clock_caps`], and the
    /// reduction keeping `f`'s clocks).
    pub(crate) fn query(net: &Network, f: &Formula, options: &Options) -> SpaceKey {
        SpaceKey {
            caps: f.clock_caps(net),
            reduction: options.active_clocks.then(|| f.clocks(net)),
        }
    }

    /// The space the value query `q` is asked on
    /// ([`ValueQuery::clock_caps`], and the reduction keeping its clocks).
    pub(crate) fn value(net: &Network, q: &ValueQuery, options: &Options) -> SpaceKey {
        SpaceKey {
            caps: q.clock_caps(net),
            reduction: options.active_clocks.then(|| q.clocks(net)),
        }
    }

    /// The network this space explores: `net`, or its reduction.
    pub(crate) fn network(&self, net: &Network) -> Network {
        match &self.reduction {
            Some(keep) => net.reduce_clocks(keep),
            None => net.clone(),
        }
    }

    /// Which space a count on this key is of.
    pub(crate) fn space(&self) -> crate::check::StateSpace {
        match self.reduction {
            Some(_) => crate::check::StateSpace::ActiveClocks,
            None => crate::check::StateSpace::Full,
        }
    }

    /// A trace of this space as a run of the full network `net` (see
    /// [`crate::trace::lift`]); unchanged without the reduction.
    pub(crate) fn lift(&self, net: &Network, trace: Trace) -> Result<Trace, CheckError> {
        if self.reduction.is_none() {
            return Ok(trace);
        }
        let lifted = crate::trace::lift(net, &self.caps, &trace).map_err(lift_error)?;
        crate::trace::replay(net, &self.caps, &lifted).map_err(|e| {
            super::budget::stopped_replay(&e).unwrap_or_else(|| {
                CheckError::Internal(format!("a lifted trace does not replay: {e}"))
            })
        })?;
        Ok(lifted)
    }

    /// `r` with the run of a model error lifted (see [`SpaceKey::lift`]).
    pub(crate) fn lift_fault<T>(
        &self,
        net: &Network,
        r: Result<T, CheckError>,
    ) -> Result<T, CheckError> {
        match r {
            Err(CheckError::Fault(report)) if self.reduction.is_some() => {
                let lifted =
                    crate::trace::lift(net, &self.caps, &report.trace).map_err(lift_error)?;
                // Shown again: the run is now the full space's.
                let report = FaultReport::new(net, report.fault, lifted);
                Err(CheckError::Fault(Box::new(report)))
            }
            r => r,
        }
    }
}

/// A trace that does not lift: a work limit when it is only too long, a bug
/// otherwise.
fn lift_error(e: crate::trace::LiftError) -> CheckError {
    match e {
        crate::trace::LiftError::TooLong => CheckError::Limit {
            limit: crate::check::Limit::States(crate::trace::MAX_LIFTED_STEPS),
            progress: "(showing a lasso of the reduced space in the full space)".into(),
        },
        e => CheckError::Internal(format!("a trace of the reduced space does not lift: {e}")),
    }
}

/// The spaces built most recently, at most `capacity` of them: a question
/// on a space not kept builds it again (the answer is the same, only the
/// work is repeated).
#[derive(Debug)]
pub(crate) struct SpaceCache<T> {
    capacity: usize,
    /// Least recently used first.
    entries: Vec<(SpaceKey, T)>,
}

impl<T> SpaceCache<T> {
    /// An empty cache that keeps up to `capacity` spaces (at least one).
    pub(crate) fn new(capacity: usize) -> Self {
        SpaceCache {
            capacity: capacity.max(1),
            entries: Vec::new(),
        }
    }

    /// The space of `key`, if kept; marks it as the most recently used.
    pub(crate) fn get_mut(&mut self, key: &SpaceKey) -> Option<&mut T> {
        let i = self.entries.iter().position(|(k, _)| k == key)?;
        let entry = self.entries.remove(i);
        self.entries.push(entry);
        self.entries.last_mut().map(|(_, t)| t)
    }

    /// The space of `key`, if kept (its place in the order unchanged).
    pub(crate) fn get(&self, key: &SpaceKey) -> Option<&T> {
        self.entries.iter().find(|(k, _)| k == key).map(|(_, t)| t)
    }

    /// Drops the least recently used spaces until at most `keep` are left
    /// (before building one more, so that a memory budget holds).
    pub(crate) fn shrink_to(&mut self, keep: usize) {
        let excess = self.entries.len().saturating_sub(keep);
        self.entries.drain(..excess);
    }

    /// Keeps `value` as the space of `key`, the most recently used, and
    /// drops the least recently used beyond the capacity.
    pub(crate) fn insert(&mut self, key: SpaceKey, value: T) -> &mut T {
        self.entries.retain(|(k, _)| *k != key);
        self.shrink_to(self.capacity - 1);
        self.entries.push((key, value));
        let last = self.entries.len() - 1;
        &mut self.entries[last].1
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn key(c: i64) -> SpaceKey {
        SpaceKey {
            caps: vec![c],
            reduction: None,
        }
    }

    #[test]
    fn keeps_the_most_recently_used() {
        let mut cache = SpaceCache::new(2);
        cache.insert(key(1), "one");
        cache.insert(key(2), "two");
        assert_eq!(cache.get_mut(&key(1)), Some(&mut "one"));
        cache.insert(key(3), "three");
        assert_eq!(cache.get(&key(2)), None, "the least recently used goes");
        assert_eq!(cache.get(&key(1)), Some(&"one"));
        assert_eq!(cache.get(&key(3)), Some(&"three"));
        cache.insert(key(3), "again");
        assert_eq!(cache.get(&key(3)), Some(&"again"));
        assert_eq!(cache.get(&key(1)), Some(&"one"));
        cache.shrink_to(0);
        assert_eq!(cache.get(&key(1)), None);
    }
}
