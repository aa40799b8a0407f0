//! Images of sets holding a few states, taken state by state.
//!
//! On a long deterministic run (the line tracer: 948 breadth-first layers
//! of one state each) most sets an image is taken of hold one state or a
//! handful. For them the partitions' update functions give the image
//! directly, without a relational product or the relation at all:
//!
//! - a state `s ∈ en` moves to the state with `x_w = f_w(s)` for every
//!   written bit and every other bit unchanged; evaluating `f_w` at `s` is
//!   one walk down its diagram;
//! - the predecessors of a state `t` inside a universe `U` are
//!   `U ∧ (x_{¬W} = t_{¬W}) ∧ en ∧ ⋀_w (f_w ↔ t_w)`, which is
//!   `pre(S) = en ∧ S[x_w ↦ f_w]` of [the module docs](super) for
//!   `S = {t}`, intersected with `U` first so that every conjunction stays
//!   as small as `U`'s few states that agree with `t` outside `W`.
//!
//! Both are exactly the sets of the definitions (the same functions, read
//! at single points), so every verdict, count and trace is unchanged; the
//! tests in this module compare them with the relational images.

use super::{Partition, Relation, StateSet};
use crate::bdd::{Bdd, BddError, Manager};

/// Sets of at most this many states have their images taken state by state.
pub const FEW_STATES: usize = 16;

/// One state, as the value of every BDD variable (next copies `false`).
type Point = Vec<bool>;

impl Relation {
    /// The states of `s` (as points), if it holds at most [`FEW_STATES`].
    /// A set of `k` states has at most `k` nodes per variable, so larger
    /// diagrams are turned down without enumerating.
    fn few_states(&self, m: &Manager, s: &StateSet) -> Result<Option<Vec<Point>>, BddError> {
        let vars = self.current.vars();
        if !s.0.has_at_most_nodes(FEW_STATES * vars.len() + 1) {
            return Ok(None);
        }
        // Counting is one walk of the diagram; enumerating a set that turns
        // out too large would be `FEW_STATES` picks and subtractions.
        if m.sat_count(&s.0, &self.current)? > num_bigint::BigUint::from(FEW_STATES) {
            return Ok(None);
        }
        let mut rest = s.0.clone();
        let mut out = Vec::new();
        while let Some(assign) = m.pick_one(&rest, &self.current)? {
            if out.len() == FEW_STATES {
                return Ok(None);
            }
            let mut point = vec![false; m.num_vars() as usize];
            for &(v, b) in &assign {
                point[v as usize] = b;
            }
            rest = m.diff(&rest, &m.cube(&assign)?)?;
            out.push(point);
        }
        Ok(Some(out))
    }

    /// The set holding only `point` (over current copies).
    fn point_bdd(&self, m: &Manager, point: &Point) -> Result<Bdd, BddError> {
        let lits: Vec<(u32, bool)> = self
            .current
            .vars()
            .iter()
            .map(|&v| (v, point[v as usize]))
            .collect();
        m.cube(&lits)
    }

    /// `post_p({s})`: the successor of `s` through `p`, if `p` is enabled there.
    fn post_point(&self, m: &Manager, p: &Partition, s: &Point) -> Result<Option<Bdd>, BddError> {
        let at = |v: u32| s[v as usize];
        if !m.eval(&p.enabled, at)? {
            return Ok(None);
        }
        let mut t = s.clone();
        for v in p.subst.vars() {
            if let Some(f) = p.subst.replacement(v) {
                t[v as usize] = m.eval(f, at)?;
            }
        }
        Ok(Some(self.point_bdd(m, &t)?))
    }

    /// `pre_p({t}) ∩ U` (see the module docs).
    fn pre_point_within(
        &self,
        m: &Manager,
        p: &Partition,
        t: &Point,
        universe: &StateSet,
    ) -> Result<Bdd, BddError> {
        let at = |v: u32| t[v as usize];
        // Every state `p` leads to is at its targets.
        if !m.eval(&p.target, at)? {
            return Ok(m.ff());
        }
        let frame: Vec<(u32, bool)> = self
            .current
            .vars()
            .iter()
            .filter(|&&v| !p.cur_w.contains(v))
            .map(|&v| (v, at(v)))
            .collect();
        let mut acc = m.and(&universe.0, &m.cube(&frame)?)?;
        if !acc.is_false() {
            acc = m.and(&acc, &p.enabled)?;
        }
        for v in p.subst.vars() {
            let Some(f) = p.subst.replacement(v) else {
                continue;
            };
            if acc.is_false() {
                break;
            }
            acc = if at(v) {
                m.and(&acc, f)?
            } else {
                m.diff(&acc, f)?
            };
        }
        Ok(acc)
    }

    /// `post(S)` through `parts`, state by state, if `S` holds at most
    /// [`FEW_STATES`] states (`None` otherwise).
    pub(crate) fn post_few<'a>(
        &self,
        m: &Manager,
        parts: impl IntoIterator<Item = &'a Partition>,
        s: &StateSet,
    ) -> Result<Option<StateSet>, BddError> {
        let Some(points) = self.few_states(m, s)? else {
            return Ok(None);
        };
        let mut acc = m.ff();
        for p in parts {
            for point in &points {
                if let Some(t) = self.post_point(m, p, point)? {
                    acc = m.or(&acc, &t)?;
                }
            }
        }
        Ok(Some(StateSet(acc)))
    }

    /// `pre(S) ∩ U` through every partition, state by state, if `S` holds
    /// at most [`FEW_STATES`] states (`None` otherwise).
    pub(crate) fn pre_few_within(
        &self,
        m: &Manager,
        s: &StateSet,
        universe: &StateSet,
    ) -> Result<Option<StateSet>, BddError> {
        let Some(points) = self.few_states(m, s)? else {
            return Ok(None);
        };
        let mut acc = m.ff();
        for p in &self.partitions {
            for point in &points {
                let pre = self.pre_point_within(m, p, point, universe)?;
                acc = m.or(&acc, &pre)?;
            }
        }
        Ok(Some(StateSet(acc)))
    }
}

#[cfg(all(test, feature = "testing"))]
mod tests {
    use super::*;
    use crate::encode::{Encoding, Layout, OrderHint};
    use crate::model::Network;
    use crate::relation::build::build_clustered;
    use crate::relation::PreImage;
    use crate::semantics::Semantics;
    use crate::testing::{gen_case, GenConfig};

    /// The random network of `seed` and its encoding, if it builds.
    fn encoded(seed: u64) -> Option<(Network, Encoding)> {
        let case = gen_case(seed, &GenConfig::default());
        let net = case.net.build().ok()?;
        let caps = Semantics::model_caps(&net);
        let layout = Layout::new(&net, &caps, &OrderHint::default());
        let opts = crate::bdd::BddOptions::default().with_cache_capacity(1 << 10);
        let m = Manager::new(2 * layout.bits, &opts).ok()?;
        let enc = Encoding::new(m, layout).ok()?;
        Some((net, enc))
    }

    /// Sets to take images of: the first breadth-first layers (faulting
    /// states included: the images are the same functions there too), a
    /// few single states, and the whole set found.
    fn sets(rel: &Relation, m: &Manager) -> (StateSet, Vec<StateSet>) {
        let mut all = StateSet(rel.initial.clone());
        let mut frontier = all.clone();
        let mut out = Vec::new();
        while !frontier.is_empty() && out.len() < 40 {
            out.push(frontier.clone());
            let mut img = m.ff();
            for p in &rel.partitions {
                img = m.or(&img, &p.post(m, &frontier).unwrap().0).unwrap();
            }
            frontier = StateSet(img).minus(m, &all).unwrap();
            all = all.union(m, &frontier).unwrap();
        }
        let mut rest = all.clone();
        for _ in 0..20 {
            let Some(a) = m.pick_one(&rest.0, &rel.current).unwrap() else {
                break;
            };
            let one = StateSet(m.cube(&a).unwrap());
            rest = rest.minus(m, &one).unwrap();
            out.push(one);
        }
        out.push(all.clone());
        (all, out)
    }

    /// On random networks, for every set of a few states, the
    /// state-by-state images equal the relational ones.
    #[test]
    fn few_state_images_equal_the_relational_images() {
        let mut compared = 0usize;
        for seed in 0..120 {
            let Some((net, enc)) = encoded(seed) else {
                continue;
            };
            let Ok(rel) = build_clustered(&net, &enc, usize::MAX) else {
                continue;
            };
            let m = &enc.manager;
            let (all, sets) = sets(&rel, m);
            for s in &sets {
                let Some(few) = rel.post_few(m, &rel.partitions, s).unwrap() else {
                    continue;
                };
                let mut sym = m.ff();
                for p in &rel.partitions {
                    sym = m.or(&sym, &p.post(m, s).unwrap().0).unwrap();
                }
                assert_eq!(few.0, sym, "post, seed {seed}");
                let few = rel.pre_few_within(m, s, &all).unwrap().unwrap();
                for how in [PreImage::Relational, PreImage::Substitution] {
                    let sym = rel
                        .pre_of(m, &rel.partitions, s, how)
                        .unwrap()
                        .intersect(m, &all)
                        .unwrap();
                    assert_eq!(few, sym, "pre ({how:?}), seed {seed}");
                }
                compared += 1;
            }
        }
        assert!(compared > 1000, "only {compared} sets compared");
    }

    /// On random networks, the images through relations split into one
    /// cluster per written slot equal those through the whole relation.
    #[test]
    fn clustered_images_equal_the_whole_relation_images() {
        let mut compared = 0usize;
        let mut split = 0usize;
        for seed in 0..120 {
            let Some((net, enc)) = encoded(seed) else {
                continue;
            };
            let (Ok(whole), Ok(apart)) = (
                build_clustered(&net, &enc, usize::MAX),
                build_clustered(&net, &enc, 0),
            ) else {
                continue;
            };
            let m = &enc.manager;
            let (_, sets) = sets(&whole, m);
            for (w, a) in whole.partitions.iter().zip(&apart.partitions) {
                assert_eq!(w.clusters.len(), 1, "seed {seed}");
                split += usize::from(a.clusters.len() > 1);
                assert_eq!(w.relation(m).unwrap(), a.relation(m).unwrap());
                for s in &sets {
                    assert_eq!(w.post(m, s).unwrap(), a.post(m, s).unwrap(), "seed {seed}");
                    let how = PreImage::Relational;
                    assert_eq!(
                        w.pre(m, s, how).unwrap(),
                        a.pre(m, s, how).unwrap(),
                        "seed {seed}"
                    );
                    compared += 1;
                }
            }
        }
        assert!(split > 100, "only {split} partitions with several clusters");
        assert!(compared > 10_000, "only {compared} images compared");
    }
}
