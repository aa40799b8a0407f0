//! What a checker's state space is built for, and a small cache of built
//! spaces. Both checkers answer each question on the space of its own
//! [`SpaceKey`] (the model's clock caps raised by that question's
//! constants), so no answer depends on the questions asked before; the
//! cache only saves rebuilding a space that a recent question used.

use crate::ctl::Formula;
use crate::model::Network;
use crate::semantics::Semantics;

/// Everything a state space (the explicit graph, or the symbolic encoding
/// and its reachable set) depends on besides the network and the options:
/// two questions with equal keys are answered on the same space.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub(crate) struct SpaceKey {
    /// The clock caps, indexed by clock.
    pub caps: Vec<i64>,
}

impl SpaceKey {
    /// The model's own space, for questions without a query
    /// (`reachable_states()` and the like).
    pub fn model(net: &Network) -> SpaceKey {
        SpaceKey {
            caps: Semantics::model_caps(net),
        }
    }

    /// The space `f` is checked on ([`Formula::clock_caps`]).
    pub fn query(net: &Network, f: &Formula) -> SpaceKey {
        SpaceKey {
            caps: f.clock_caps(net),
        }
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
    pub fn new(capacity: usize) -> Self {
        SpaceCache {
            capacity: capacity.max(1),
            entries: Vec::new(),
        }
    }

    /// The space of `key`, if kept; marks it as the most recently used.
    pub fn get_mut(&mut self, key: &SpaceKey) -> Option<&mut T> {
        let i = self.entries.iter().position(|(k, _)| k == key)?;
        let entry = self.entries.remove(i);
        self.entries.push(entry);
        self.entries.last_mut().map(|(_, t)| t)
    }

    /// The space of `key`, if kept (its place in the order unchanged).
    pub fn get(&self, key: &SpaceKey) -> Option<&T> {
        self.entries.iter().find(|(k, _)| k == key).map(|(_, t)| t)
    }

    /// Drops the least recently used spaces until at most `keep` are left
    /// (before building one more, so that a memory budget holds).
    pub fn shrink_to(&mut self, keep: usize) {
        let excess = self.entries.len().saturating_sub(keep);
        self.entries.drain(..excess);
    }

    /// Keeps `value` as the space of `key`, the most recently used, and
    /// drops the least recently used beyond the capacity.
    pub fn insert(&mut self, key: SpaceKey, value: T) -> &mut T {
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
        SpaceKey { caps: vec![c] }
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
