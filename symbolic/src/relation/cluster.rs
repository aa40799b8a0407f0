//! Clusters: action partitions united into fewer relations, for forward
//! images of large sets.
//!
//! An image through a partition costs about one traversal of the set; with
//! one partition per edge, a breadth-first layer of Fischer's protocol
//! traverses the frontier `5N + 1` times. A *cluster* is the disjunction of
//! several partitions' relations, each extended by frame equations
//! `x'_w ↔ x_w` for the slots the cluster writes but it does not:
//!
//! `R_C(x, x'_W) = ⋁_{p ∈ C} R_p(x, x'_{W_p}) ∧ ⋀_{w ∈ W ∖ W_p} x'_w ↔ x_w`,
//! with `W = ⋃_{p ∈ C} W_p`,
//!
//! so `post_C(S) = ⋃_{p ∈ C} post_p(S)`, one relational product instead of
//! `|C|`. Partitions are taken in order (they come grouped by their first
//! participant) and a partition joins the current cluster while the united
//! relation stays within a node budget; the tick always stays alone (it
//! writes every clock, so frame equations would cost more than they save).

use super::{Partition, StateSet};
use crate::bdd::{Bdd, BddError, Manager, VarSet};
use crate::encode::{Encoding, SlotId};
use std::collections::BTreeSet;

/// Several partitions' relations united (see the [module docs](self)).
pub struct Cluster {
    /// The indices of its partitions.
    pub members: Vec<usize>,
    /// `R_C(x, x'_W)`.
    relation: Bdd,
    /// The current copies of `W`.
    cur_w: VarSet,
    /// `x'_W ↦ x_W`.
    to_cur: Vec<(u32, u32)>,
}

impl Cluster {
    /// `post(S)` through every member partition, united.
    pub fn post(&self, m: &Manager, s: &StateSet) -> Result<StateSet, BddError> {
        let img = m.and_exists(&s.0, &self.relation, &self.cur_w)?;
        Ok(StateSet(m.rename(&img, &self.to_cur)?))
    }
}

/// The clusters of `parts` (action partitions, in order) under a budget of
/// `max_nodes` BDD nodes per cluster relation; `offset` is the index of
/// `parts[0]` among all partitions. A partition whose own relation exceeds
/// the budget is a cluster by itself.
pub fn clusters(
    enc: &Encoding,
    parts: &[Partition],
    offset: usize,
    max_nodes: usize,
) -> Result<Vec<Cluster>, BddError> {
    let mut out: Vec<Cluster> = Vec::new();
    let mut current: Option<(Vec<usize>, BTreeSet<SlotId>, Bdd)> = None;
    for (i, p) in parts.iter().enumerate() {
        let written: BTreeSet<SlotId> = p.written.iter().copied().collect();
        if let Some((members, w, rel)) = current.take() {
            let united: BTreeSet<SlotId> = w.union(&written).copied().collect();
            let old = framed(enc, rel, &w, &united)?;
            let new = framed(enc, p.relation.clone(), &written, &united)?;
            let joined = enc.manager.or(&old, &new)?;
            if joined.has_at_most_nodes(max_nodes) {
                let mut members = members;
                members.push(offset + i);
                current = Some((members, united, joined));
                continue;
            }
            out.push(finish(enc, members, &w, old)?);
        }
        current = Some((vec![offset + i], written, p.relation.clone()));
    }
    if let Some((members, w, rel)) = current {
        out.push(finish(enc, members, &w, rel)?);
    }
    Ok(out)
}

/// `rel ∧ ⋀_{w ∈ to ∖ from} x'_w ↔ x_w`.
fn framed(
    enc: &Encoding,
    rel: Bdd,
    from: &BTreeSet<SlotId>,
    to: &BTreeSet<SlotId>,
) -> Result<Bdd, BddError> {
    let m = &enc.manager;
    let mut out = rel;
    for slot in to.difference(from) {
        let s = enc.layout.slot(*slot);
        for j in 0..s.width {
            let eq = m.iff(&m.var(s.next(j))?, &m.var(s.cur(j))?)?;
            out = m.and(&out, &eq)?;
        }
    }
    Ok(out)
}

fn finish(
    enc: &Encoding,
    members: Vec<usize>,
    written: &BTreeSet<SlotId>,
    relation: Bdd,
) -> Result<Cluster, BddError> {
    let mut cur = Vec::new();
    let mut to_cur = Vec::new();
    for slot in written {
        let s = enc.layout.slot(*slot);
        for j in 0..s.width {
            cur.push(s.cur(j));
            to_cur.push((s.next(j), s.cur(j)));
        }
    }
    cur.sort_unstable();
    Ok(Cluster {
        members,
        relation,
        cur_w: enc.manager.var_set(&cur)?,
        to_cur,
    })
}
