//! Images of sets of states under partitions (definitions in [the module docs](super)).

use super::{Partition, Relation, StateSet};
use crate::bdd::{BddError, Manager};

/// Sets up to this many BDD nodes count as small: for them the images
/// first test which partitions can apply (see [`Relation::post_of`] and
/// [`Relation::pre_of`]). One state of the line tracer is about 60
/// nodes; Fischer's frontiers are tens of thousands from N = 5 on.
pub const SMALL_SET_NODES: usize = 1024;

/// Reachable sets up to this many BDD nodes get exact partition ranges
/// ([`Relation::ranges`]) for the backward images of small sets: on the
/// line tracer (948 states) they skip more partitions than the target
/// locations do; on large sets their one image per partition of all of
/// `Reach` costs more than they save (Fischer's `-->`).
pub const RANGE_REACH_NODES: usize = 50_000;

/// How pre-images are computed; both give the same sets.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum PreImage {
    /// `en(x) ∧ S[x_w ↦ f_w(x)]`: one substitution, no next copies.
    #[default]
    Substitution,
    /// `∃ x'_W. R(x, x'_W) ∧ S[x_W ↦ x'_W]`: rename, then a relational product.
    Relational,
}

impl Partition {
    /// `post(S) = { t | ∃ s ∈ S. s → t }` through this partition.
    pub fn post(&self, m: &Manager, s: &StateSet) -> Result<StateSet, BddError> {
        let img = m.and_exists(&s.0, &self.relation, &self.cur_w)?;
        Ok(StateSet(m.rename(&img, &self.to_cur)?))
    }

    /// `pre(S) = { s | ∃ t ∈ S. s → t }` through this partition, over all
    /// encodings (intersect with a universe to stay inside it).
    pub fn pre(&self, m: &Manager, s: &StateSet, how: PreImage) -> Result<StateSet, BddError> {
        match how {
            PreImage::Substitution => {
                let sub = m.substitute(&s.0, &self.subst)?;
                Ok(StateSet(m.and(&self.enabled, &sub)?))
            }
            PreImage::Relational => {
                let shifted = m.rename(&s.0, &self.to_next)?;
                Ok(StateSet(m.and_exists(
                    &self.relation,
                    &shifted,
                    &self.next_w,
                )?))
            }
        }
    }
}

impl Relation {
    /// `post(S)` through every partition in `parts`, united.
    ///
    /// When `S` is small ([`SMALL_SET_NODES`]), a partition not enabled
    /// anywhere in `S` is skipped: on one state of a long run most are, and
    /// the test `S ∧ en` is far cheaper than the image with its renaming.
    /// On large sets the test costs more than it saves (Fischer).
    pub fn post_of<'a>(
        &self,
        m: &Manager,
        parts: impl IntoIterator<Item = &'a Partition>,
        s: &StateSet,
    ) -> Result<StateSet, BddError> {
        let small = s.0.has_at_most_nodes(SMALL_SET_NODES);
        let mut acc = m.ff();
        for p in parts {
            let from = if small {
                let from = StateSet(m.and(&s.0, &p.enabled)?);
                if from.is_empty() {
                    continue;
                }
                from
            } else {
                s.clone()
            };
            let img = p.post(m, &from)?;
            acc = m.or(&acc, &img.0)?;
        }
        Ok(StateSet(acc))
    }

    /// `pre(S) ∩ U` through every partition, given `ranges[i] ⊇ post_i(U)`
    /// for each partition `i` (see [`Relation::ranges`]): a state of `U`
    /// can only move into `S ∩ ranges[i]` through partition `i`, so
    /// `pre_i(S) ∩ U = pre_i(S ∩ ranges[i]) ∩ U`, and the partitions whose
    /// range misses `S` are skipped. Without ranges (`ranges` empty) it is
    /// [`Relation::pre_of`] cut to `U`.
    pub fn pre_within(
        &self,
        m: &Manager,
        s: &StateSet,
        ranges: &[StateSet],
        universe: &StateSet,
        how: PreImage,
    ) -> Result<StateSet, BddError> {
        if ranges.len() != self.partitions.len() {
            let p = self.pre_of(m, &self.partitions, s, how)?;
            return p.intersect(m, universe);
        }
        let mut acc = m.ff();
        for (p, range) in self.partitions.iter().zip(ranges) {
            let to = s.intersect(m, range)?;
            if to.is_empty() {
                continue;
            }
            let img = p.pre(m, &to, how)?;
            acc = m.or(&acc, &img.0)?;
        }
        StateSet(acc).intersect(m, universe)
    }

    /// `post_i(U)` for each partition `i`: the ranges [`Relation::pre_within`]
    /// takes.
    pub fn ranges(&self, m: &Manager, universe: &StateSet) -> Result<Vec<StateSet>, BddError> {
        self.partitions
            .iter()
            .map(|p| self.post_of(m, [p], universe))
            .collect()
    }

    /// `pre(S)` through every partition in `parts`, united.
    ///
    /// When `S` is small ([`SMALL_SET_NODES`]), it is first cut to each
    /// partition's target locations (every state a partition leads to is
    /// at them, so `pre_p(S) = pre_p(S ∩ target_p)`), and a partition
    /// whose targets miss `S` is skipped.
    pub fn pre_of<'a>(
        &self,
        m: &Manager,
        parts: impl IntoIterator<Item = &'a Partition>,
        s: &StateSet,
        how: PreImage,
    ) -> Result<StateSet, BddError> {
        let small = s.0.has_at_most_nodes(SMALL_SET_NODES);
        let mut acc = m.ff();
        for p in parts {
            let to = if small {
                let to = StateSet(m.and(&s.0, &p.target)?);
                if to.is_empty() {
                    continue;
                }
                to
            } else {
                s.clone()
            };
            let img = p.pre(m, &to, how)?;
            acc = m.or(&acc, &img.0)?;
        }
        Ok(StateSet(acc))
    }
}
