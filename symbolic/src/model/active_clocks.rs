//! Active-clock reduction: where a clock's value cannot matter, hold it at 0.
//!
//! A clock is *dead* at a location of a process when, on every path of that
//! process from the location, the clock is reset before it is next read. Its
//! value there cannot change anything the model or the query observes, so
//! states differing only in it are bisimilar; the reduced semantics sets
//! every dead clock to 0 after each step, which keeps one state of each such
//! class (UPPAAL's active-clock reduction, in discrete time). Verdicts and
//! traces' transitions are unchanged; the number of states is that of the
//! reduced space, and a trace shows dead clocks at 0.
//!
//! The analysis is static and conservative:
//! - only a clock mentioned by one process at most (its invariants, guards,
//!   channel indices and updates, and the functions they call) and not by the
//!   query can be dead — any other process could read it at any time;
//! - an edge *reads* the clock when its guard or channel index mentions it,
//!   or an update statement mentions it (a copy `x = c + d` reads `c`)
//!   before a top-level reset of it;
//! - an edge *resets* it when a top-level statement of its update resets it
//!   (or copies another clock into it) before any mention;
//! - a location reads it when its invariant mentions it (stopping it, as a
//!   stopwatch, is a mention but not a read).
//!
//! Liveness is the least solution of `live(l) = reads(l) ∨ ⋁_{e: l → l'}
//! (reads(e) ∨ (¬resets(e) ∧ live(l')))`; dead is its complement.
//!
//! Why the quotient is exact: from two states that differ only in clocks
//! dead at their owners' locations, every guard, index, committed or urgent
//! rule and fault is evaluated the same way, an update either resets the
//! clock (equal again) or leaves it at a target where it is still dead, and
//! invariants after a step or a tick read only live clocks.

use super::{ChannelRef, ClockId, Edge, Expr, LocationId, Network, ProcessId, Stmt};
use std::collections::BTreeSet;

/// Where each clock is dead: at a location of the one process that mentions
/// it (the query does not), when every path of that process from there
/// resets it before it is next read. The reduced semantics holds a dead
/// clock at 0, which merges bisimilar states (UPPAAL's active-clock
/// reduction, in discrete time); verdicts and traces' transitions are
/// unchanged.
#[derive(Clone, Debug, Default, PartialEq, Eq, Hash)]
pub struct ActiveClocks {
    /// `dead[p][l]`: the clocks dead while process `p` is at location `l`.
    dead: Vec<Vec<Vec<ClockId>>>,
}

impl ActiveClocks {
    /// The dead clocks of `net`, keeping every clock in `keep` (the clocks
    /// the query reads) alive everywhere.
    pub fn analyse(net: &Network, keep: &BTreeSet<ClockId>) -> ActiveClocks {
        let fn_clocks = function_clocks(net);
        let mentions = |e: &Expr| expr_clocks(e, &fn_clocks);
        let stmt_mentions = |s: &Stmt| stmt_clocks(s, &fn_clocks);

        // Which processes mention each clock.
        let mut users: Vec<BTreeSet<ProcessId>> = vec![BTreeSet::new(); net.clocks().len()];
        for p in net.process_ids() {
            let proc = net.process(p);
            let mut mine = BTreeSet::new();
            for l in &proc.locations {
                if let Some(inv) = &l.invariant {
                    mine.extend(mentions(inv));
                }
                // Stopping a clock does not read it, but a clock another
                // process stops is left alone: the analysis follows one
                // process only.
                mine.extend(l.stopped.iter().copied());
            }
            for e in &proc.edges {
                mine.extend(edge_head_clocks(e, &fn_clocks));
                for s in &e.update {
                    mine.extend(stmt_mentions(s));
                }
            }
            for c in mine {
                users[c.index()].insert(p);
            }
        }

        let mut dead = Vec::new();
        for p in net.process_ids() {
            let proc = net.process(p);
            let mut per_loc: Vec<Vec<ClockId>> = vec![Vec::new(); proc.locations.len()];
            for (ci, u) in users.iter().enumerate() {
                let c = ClockId(ci as u32);
                let owned = match u.len() {
                    0 => net.clock(c).owner.map_or(p.index() == 0, |o| o == p),
                    1 => u.contains(&p),
                    _ => false,
                };
                if !owned || keep.contains(&c) {
                    continue;
                }
                for (l, is_live) in liveness(net, p, c, &fn_clocks).into_iter().enumerate() {
                    if !is_live {
                        per_loc[l].push(c);
                    }
                }
            }
            dead.push(per_loc);
        }
        ActiveClocks { dead }
    }

    /// The clocks `e` mentions, through the functions it calls.
    pub fn mentioned(net: &Network, e: &Expr) -> BTreeSet<ClockId> {
        expr_clocks(e, &function_clocks(net))
    }

    /// The clocks dead while process `p` is at location `l`.
    pub fn dead_at(&self, p: ProcessId, l: LocationId) -> &[ClockId] {
        self.dead
            .get(p.index())
            .and_then(|locs| locs.get(l.index()))
            .map_or(&[], Vec::as_slice)
    }

    /// Whether no clock is dead anywhere (the reduction changes nothing).
    pub fn is_empty(&self) -> bool {
        self.dead.iter().flatten().all(Vec::is_empty)
    }

    /// Sets the clocks dead at the locations of `processes` to 0
    /// (`locations` and `clocks` as in a state).
    pub fn normalise(
        &self,
        locations: &[LocationId],
        clocks: &mut [i64],
        processes: impl IntoIterator<Item = ProcessId>,
    ) {
        for p in processes {
            let Some(&l) = locations.get(p.index()) else {
                continue;
            };
            for c in self.dead_at(p, l) {
                if let Some(v) = clocks.get_mut(c.index()) {
                    *v = 0;
                }
            }
        }
    }
}

/// `live[l]` for clock `c` in process `p` (see the module docs).
fn liveness(net: &Network, p: ProcessId, c: ClockId, fn_clocks: &[BTreeSet<ClockId>]) -> Vec<bool> {
    let proc = net.process(p);
    let mut live: Vec<bool> = proc
        .locations
        .iter()
        .map(|l| {
            l.invariant
                .as_ref()
                .is_some_and(|inv| expr_clocks(inv, fn_clocks).contains(&c))
        })
        .collect();
    // Per edge: (source, target, reads, resets).
    let edges: Vec<(usize, usize, bool, bool)> = proc
        .edges
        .iter()
        .map(|e| {
            let head = edge_head_clocks(e, fn_clocks).contains(&c);
            let (reads, resets) = update_effect(&e.update, c, fn_clocks);
            (e.source.index(), e.target.index(), head || reads, resets)
        })
        .collect();
    loop {
        let mut changed = false;
        for &(src, dst, reads, resets) in &edges {
            if !live[src] && (reads || (!resets && live[dst])) {
                live[src] = true;
                changed = true;
            }
        }
        if !changed {
            return live;
        }
    }
}

/// Whether an update reads `c` before resetting it, and whether it resets
/// it (at top level, before any mention).
fn update_effect(update: &[Stmt], c: ClockId, fn_clocks: &[BTreeSet<ClockId>]) -> (bool, bool) {
    for s in update {
        match s {
            Stmt::Reset { clock, value } if *clock == c => {
                let reads = expr_clocks(value, fn_clocks).contains(&c);
                return (reads, !reads);
            }
            // `c = y + d` overwrites `c` (a read when `y` is `c` itself).
            Stmt::CopyClock {
                clock,
                source,
                offset,
            } if *clock == c => {
                let reads = *source == c || expr_clocks(offset, fn_clocks).contains(&c);
                return (reads, !reads);
            }
            _ => {}
        }
        if stmt_clocks(s, fn_clocks).contains(&c) {
            return (true, false);
        }
    }
    (false, false)
}

/// The clocks an edge's guard and channel index mention.
fn edge_head_clocks(e: &Edge, fn_clocks: &[BTreeSet<ClockId>]) -> BTreeSet<ClockId> {
    let mut out = expr_clocks(&e.guard, fn_clocks);
    if let Some(sync) = &e.sync {
        if let ChannelRef::Indexed { index, .. } = &sync.channel {
            out.extend(expr_clocks(index, fn_clocks));
        }
    }
    out
}

/// The clocks an expression mentions, through the functions it calls.
fn expr_clocks(e: &Expr, fn_clocks: &[BTreeSet<ClockId>]) -> BTreeSet<ClockId> {
    let mut out = BTreeSet::new();
    e.visit(&mut |sub| match sub {
        Expr::ClockCmp { clock, .. } => {
            out.insert(*clock);
        }
        Expr::Call { function, .. } => {
            if let Some(cs) = fn_clocks.get(function.index()) {
                out.extend(cs.iter().copied());
            }
        }
        _ => {}
    });
    out
}

/// The clocks a statement mentions (reads or resets), through calls.
fn stmt_clocks(s: &Stmt, fn_clocks: &[BTreeSet<ClockId>]) -> BTreeSet<ClockId> {
    let mut out = BTreeSet::new();
    collect_stmt(s, fn_clocks, &mut out);
    out
}

fn collect_stmt(s: &Stmt, fn_clocks: &[BTreeSet<ClockId>], out: &mut BTreeSet<ClockId>) {
    // `visit_exprs` already reaches the expressions of nested statements;
    // the resets and effect calls are collected separately.
    s.visit_exprs(&mut |e| out.extend(expr_clocks(e, fn_clocks)));
    collect_effects(s, fn_clocks, out);
}

/// The clocks reset or copied (both sides) by `s` and its nested statements, and those the
/// functions it calls for their effect mention.
fn collect_effects(s: &Stmt, fn_clocks: &[BTreeSet<ClockId>], out: &mut BTreeSet<ClockId>) {
    match s {
        Stmt::Reset { clock, .. } => {
            out.insert(*clock);
        }
        Stmt::CopyClock { clock, source, .. } => {
            out.insert(*clock);
            out.insert(*source);
        }
        Stmt::Call { function, .. } => {
            if let Some(cs) = fn_clocks.get(function.index()) {
                out.extend(cs.iter().copied());
            }
        }
        Stmt::If {
            then, otherwise, ..
        } => then
            .iter()
            .chain(otherwise)
            .for_each(|s| collect_effects(s, fn_clocks, out)),
        Stmt::For { body, .. } | Stmt::While { body, .. } => {
            body.iter().for_each(|s| collect_effects(s, fn_clocks, out))
        }
        Stmt::Assign { .. } | Stmt::Return(_) => {}
    }
}

/// For each function, the clocks its body mentions, calls included
/// (a fixpoint, so mutual calls are covered).
fn function_clocks(net: &Network) -> Vec<BTreeSet<ClockId>> {
    let mut sets: Vec<BTreeSet<ClockId>> = vec![BTreeSet::new(); net.functions().len()];
    loop {
        let mut changed = false;
        for (i, f) in net.functions().iter().enumerate() {
            let mut now = BTreeSet::new();
            for s in &f.body {
                collect_stmt(s, &sets, &mut now);
            }
            if now.len() > sets[i].len() {
                sets[i] = now;
                changed = true;
            }
        }
        if !changed {
            return sets;
        }
    }
}
