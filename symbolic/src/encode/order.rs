//! The static variable-order heuristic (see [the layout docs](super)).

use super::{OrderHint, SlotKind};
use crate::model::{ClockId, Expr, LValue, Network, ProcessId, Stmt, VarId};
use std::collections::{BTreeMap, BTreeSet};

/// The variables and clocks a process reads or writes: in guards,
/// invariants, channel indices and updates, through called functions.
#[derive(Clone, Debug, Default)]
pub(crate) struct Touched {
    /// Variables, ascending.
    pub vars: BTreeSet<VarId>,
    /// Clocks, ascending.
    pub clocks: BTreeSet<ClockId>,
}

impl Touched {
    fn expr(&mut self, net: &Network, e: &Expr, depth: usize) {
        e.visit(&mut |sub| match sub {
            Expr::Var(v) => {
                self.vars.insert(*v);
            }
            Expr::Elem { array, .. } => {
                let a = net.array(*array);
                self.vars.extend((0..a.len).map(|i| VarId(a.first.0 + i)));
            }
            Expr::ClockCmp { clock, .. } => {
                self.clocks.insert(*clock);
            }
            Expr::Call { function, .. } if depth < 16 => {
                let body = net.function(*function).body.clone();
                self.stmts(net, &body, depth + 1);
            }
            _ => {}
        });
    }

    fn stmts(&mut self, net: &Network, stmts: &[Stmt], depth: usize) {
        for s in stmts {
            let mut exprs = Vec::new();
            s.visit_exprs(&mut |e| exprs.push(e.clone()));
            for e in &exprs {
                self.expr(net, e, depth);
            }
            match s {
                Stmt::Assign { target, .. } => match target {
                    LValue::Var(v) => {
                        self.vars.insert(*v);
                    }
                    LValue::Elem { array, .. } => {
                        let a = net.array(*array);
                        self.vars.extend((0..a.len).map(|i| VarId(a.first.0 + i)));
                    }
                    LValue::Local(_) => {}
                },
                Stmt::Reset { clock, .. } => {
                    self.clocks.insert(*clock);
                }
                Stmt::CopyClock { clock, source, .. } => {
                    self.clocks.insert(*clock);
                    self.clocks.insert(*source);
                }
                Stmt::If {
                    then, otherwise, ..
                } => {
                    self.stmts(net, then, depth);
                    self.stmts(net, otherwise, depth);
                }
                Stmt::For { body, .. } | Stmt::While { body, .. } => self.stmts(net, body, depth),
                Stmt::Call { function, .. } if depth < 16 => {
                    let body = net.function(*function).body.clone();
                    self.stmts(net, &body, depth + 1);
                }
                _ => {}
            }
        }
    }

    /// What process `p` touches.
    pub(crate) fn of_process(net: &Network, p: ProcessId) -> Touched {
        let mut t = Touched::default();
        let proc = net.process(p);
        for l in &proc.locations {
            if let Some(inv) = &l.invariant {
                t.expr(net, inv, 0);
            }
        }
        for e in &proc.edges {
            t.expr(net, &e.guard, 0);
            if let Some(sync) = &e.sync {
                if let crate::model::ChannelRef::Indexed { index, .. } = &sync.channel {
                    t.expr(net, index, 0);
                }
            }
            t.stmts(net, &e.update, 0);
        }
        t
    }
}

/// The *data* variables, each with the variables its values are computed
/// from: a variable is data if some assignment gives it a value read from
/// the state (a variable, a clock, a location, a local or a function's
/// result), or assigns it under a condition that reads the state (so
/// `if (y > 5) s = 1; else s = 0;` and `s = y > 5 ? 1 : 0` agree). The
/// others (assigned constants only, or never) are *control* variables, like
/// locations and clocks.
///
/// A heuristic's classification, not a semantic one: inputs that reach an
/// assignment through a function's parameters or a local are not followed,
/// and a value read from a local (a `for` or `select` variable included)
/// counts as read from the state.
pub(crate) fn data_inputs(net: &Network) -> BTreeMap<VarId, BTreeSet<VarId>> {
    fn constant(e: &Expr) -> bool {
        let mut constant = true;
        e.visit(&mut |sub| {
            // A table entry is constant when its index is: the index is
            // visited too.
            if !matches!(
                sub,
                Expr::Const(_)
                    | Expr::Table { .. }
                    | Expr::Unary(..)
                    | Expr::Binary(..)
                    | Expr::Cond(..)
                    | Expr::Builtin(..)
            ) {
                constant = false;
            }
        });
        constant
    }
    /// `conds`: the variables read by the conditions around `body`;
    /// `guarded`: whether one of them reads the state.
    fn stmts(
        net: &Network,
        body: &[Stmt],
        conds: &BTreeSet<VarId>,
        guarded: bool,
        data: &mut BTreeMap<VarId, BTreeSet<VarId>>,
    ) {
        for s in body {
            match s {
                Stmt::Assign { target, value } if guarded || !constant(value) => {
                    let targets: Vec<VarId> = match target {
                        LValue::Var(v) => vec![*v],
                        LValue::Elem { array, .. } => {
                            let a = net.array(*array);
                            (0..a.len).map(|i| VarId(a.first.0 + i)).collect()
                        }
                        LValue::Local(_) => Vec::new(),
                    };
                    let mut reads = Touched::default();
                    reads.expr(net, value, 0);
                    for v in targets {
                        let inputs = data.entry(v).or_default();
                        inputs.extend(&reads.vars);
                        inputs.extend(conds);
                    }
                }
                Stmt::If {
                    cond,
                    then,
                    otherwise,
                } => {
                    let mut reads = Touched::default();
                    reads.expr(net, cond, 0);
                    let mut inner = conds.clone();
                    inner.extend(&reads.vars);
                    let guarded = guarded || !constant(cond);
                    stmts(net, then, &inner, guarded, data);
                    stmts(net, otherwise, &inner, guarded, data);
                }
                Stmt::For { body, .. } => stmts(net, body, conds, guarded, data),
                // Like an `if` around the body: what the body assigns
                // depends on the condition.
                Stmt::While { cond, body, .. } => {
                    let mut reads = Touched::default();
                    reads.expr(net, cond, 0);
                    let mut inner = conds.clone();
                    inner.extend(&reads.vars);
                    let guarded = guarded || !constant(cond);
                    stmts(net, body, &inner, guarded, data);
                }
                _ => {}
            }
        }
    }
    let mut data = BTreeMap::new();
    let none = BTreeSet::new();
    // Every function body once (so calls need not be followed), then
    // every edge.
    for f in net.functions() {
        stmts(net, &f.body, &none, false, &mut data);
    }
    for p in net.processes() {
        for e in &p.edges {
            stmts(net, &e.update, &none, false, &mut data);
        }
    }
    data
}

/// The order of the slots, first placed topmost: hinted slots; then the
/// control slots — per process the control globals it touches (not yet
/// placed), its location, its control locals and local clocks, then the
/// remaining control globals; then the data variables ([`data_inputs`]),
/// in the same process-by-process order except that a data variable goes
/// below the narrower data variables it is computed from.
///
/// Control above data: a set of states usually holds few control
/// valuations, each with many data valuations (positions, sums), so with
/// the control on top the data parts below are shared. Narrow inputs above
/// a wide result (the line tracer's heading `theta` above the positions
/// `x` and `y` computed from it), as for the operands of an adder; only
/// narrower ones, which keeps the rule free of cycles. It matters most on
/// the line tracer's interleaving variant, whose reachability and nested
/// queries it makes several times faster (docs/performance.md).
pub(crate) fn slot_order(net: &Network, hint: &OrderHint) -> Vec<SlotKind> {
    let data = data_inputs(net);
    let is_data = |k: &SlotKind| matches!(k, SlotKind::Var(v) if data.contains_key(v));
    let width = |v: VarId| {
        let var = net.var(v);
        super::bits_for(super::span(var.lo, var.hi))
    };
    let (grouped, hinted) = process_order(net, hint);
    let (hinted, rest) = grouped.split_at(hinted);
    let mut out: Vec<SlotKind> = hinted.to_vec();
    out.extend(rest.iter().filter(|k| !is_data(k)));
    // The data variables left, in order: a topological sort (Kahn's) of
    // "narrower input above", taking the earliest ready one each time.
    let left: Vec<VarId> = rest
        .iter()
        .filter_map(|k| match k {
            SlotKind::Var(v) if data.contains_key(v) => Some(*v),
            _ => None,
        })
        .collect();
    let rank: BTreeMap<VarId, usize> = left.iter().enumerate().map(|(i, v)| (*v, i)).collect();
    let mut waiting = vec![0usize; left.len()];
    let mut dependents = vec![Vec::new(); left.len()];
    for (i, v) in left.iter().enumerate() {
        for u in &data[v] {
            if let Some(&j) = rank.get(u) {
                if width(*u) < width(*v) {
                    waiting[i] += 1;
                    dependents[j].push(i);
                }
            }
        }
    }
    let mut ready: BTreeSet<usize> = (0..left.len()).filter(|&i| waiting[i] == 0).collect();
    // Inputs are strictly narrower, so the relation has no cycle and every
    // variable becomes ready.
    while let Some(i) = ready.pop_first() {
        out.push(SlotKind::Var(left[i]));
        for &d in &dependents[i] {
            waiting[d] -= 1;
            if waiting[d] == 0 {
                ready.insert(d);
            }
        }
    }
    out
}

/// Hinted slots, then per process the globals it touches (not yet placed),
/// its location, its locals and local clocks; then the remaining globals.
/// Also the number of hinted slots placed.
fn process_order(net: &Network, hint: &OrderHint) -> (Vec<SlotKind>, usize) {
    let mut placed = BTreeSet::new();
    let mut out = Vec::new();
    let mut place = |k: SlotKind, out: &mut Vec<SlotKind>| {
        if placed.insert(k) {
            out.push(k);
        }
    };
    for name in &hint.first {
        if let Some(v) = net.var_named(name) {
            place(SlotKind::Var(v), &mut out);
        } else if let Some(c) = net.clock_named(name) {
            place(SlotKind::Clock(c), &mut out);
        } else if let Some(p) = net.processes().iter().position(|p| &p.name == name) {
            place(SlotKind::Location(ProcessId(p as u32)), &mut out);
        }
    }
    let hinted = out.len();
    for p in net.process_ids() {
        let t = Touched::of_process(net, p);
        for v in &t.vars {
            if net.var(*v).owner.is_none() {
                place(SlotKind::Var(*v), &mut out);
            }
        }
        for c in &t.clocks {
            if net.clock(*c).owner.is_none() {
                place(SlotKind::Clock(*c), &mut out);
            }
        }
        place(SlotKind::Location(p), &mut out);
        for (i, v) in net.vars().iter().enumerate() {
            if v.owner == Some(p) {
                place(SlotKind::Var(VarId(i as u32)), &mut out);
            }
        }
        for (i, c) in net.clocks().iter().enumerate() {
            if c.owner == Some(p) {
                place(SlotKind::Clock(ClockId(i as u32)), &mut out);
            }
        }
    }
    for i in 0..net.vars().len() {
        place(SlotKind::Var(VarId(i as u32)), &mut out);
    }
    for i in 0..net.clocks().len() {
        place(SlotKind::Clock(ClockId(i as u32)), &mut out);
    }
    (out, hinted)
}
