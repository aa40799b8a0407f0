//! Images of sets of states under partitions (definitions in [the module docs](super)).

use super::{Cluster, Partition, Relation, StateSet};
use crate::bdd::{Bdd, BddError, Manager};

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

/// A partition's relation gets a new cluster before a written slot when
/// the current cluster has more nodes than this (see [the module
/// docs](super)). Fischer's partitions stay one cluster each; the line
/// tracer's position update becomes three (`en ∧ x`, `y`, the location).
pub const CLUSTER_NODES: usize = 1000;

/// The clusters of a relation from its conjuncts and the current copies
/// each writes, with the variables each image quantifies after each one.
pub(super) fn schedule_clusters(
    m: &Manager,
    parts: Vec<(Bdd, Vec<u32>)>,
) -> Result<Vec<Cluster>, BddError> {
    let supports: Vec<Vec<u32>> = parts
        .iter()
        .map(|(rel, _)| m.support(rel))
        .collect::<Result<_, _>>()?;
    let written: Vec<u32> = parts
        .iter()
        .flat_map(|(_, vars)| vars.iter().copied())
        .collect();
    let mut quantified = vec![false; written.len()];
    let mut out = Vec::with_capacity(parts.len());
    for (i, (rel, vars)) in parts.into_iter().enumerate() {
        let mut post = Vec::new();
        for (k, &v) in written.iter().enumerate() {
            let read_later = supports[i + 1..]
                .iter()
                .any(|s| s.binary_search(&v).is_ok());
            if !quantified[k] && !read_later {
                quantified[k] = true;
                post.push(v);
            }
        }
        post.sort_unstable();
        let mut pre: Vec<u32> = vars.iter().map(|v| v + 1).collect();
        pre.sort_unstable();
        out.push(Cluster {
            rel,
            post_quantify: m.var_set(&post)?,
            pre_quantify: m.var_set(&pre)?,
        });
    }
    Ok(out)
}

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
    ///
    /// The clusters are conjoined in order, each written slot's current
    /// copy quantified after the last cluster that reads it.
    pub fn post(&self, m: &Manager, s: &StateSet) -> Result<StateSet, BddError> {
        let mut img = s.0.clone();
        for c in &self.clusters {
            img = m.and_exists(&img, &c.rel, &c.post_quantify)?;
        }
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
                // A next copy occurs in its own cluster only: each
                // cluster's are quantified right after it, last cluster
                // (without `en`) first.
                let mut img = m.rename(&s.0, &self.to_next)?;
                for c in self.clusters.iter().rev() {
                    img = m.and_exists(&c.rel, &img, &c.pre_quantify)?;
                }
                Ok(StateSet(img))
            }
        }
    }
}

impl Relation {
    /// `post(S)` through every partition in `parts`, united.
    ///
    /// A set of at most [`FEW_STATES`](super::FEW_STATES) states is taken state by state (see
    /// the `few` module). Otherwise, when `S` is small ([`SMALL_SET_NODES`]),
    /// a partition not enabled anywhere in `S` is skipped: the test `S ∧ en`
    /// is far cheaper than the image with its renaming. On large sets the
    /// test costs more than it saves (Fischer).
    pub fn post_of<'a>(
        &self,
        m: &Manager,
        parts: impl IntoIterator<Item = &'a Partition>,
        s: &StateSet,
    ) -> Result<StateSet, BddError> {
        let parts: Vec<&Partition> = parts.into_iter().collect();
        if let Some(img) = self.post_few(m, parts.iter().copied(), s)? {
            return Ok(img);
        }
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
