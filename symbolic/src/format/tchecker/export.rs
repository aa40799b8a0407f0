//! Writing a network in TChecker's format. Selects and `for` loops are
//! unrolled, channels become sync vectors, guards are split into one edge
//! per disjunct (TChecker's guards are conjunctions), and reachability
//! queries become location labels.

use super::{SKIP_ATTRIBUTE, TCHECKER};
use crate::format::ExportError;
use crate::model::{
    ArrayId, Builtin, ChannelId, ChannelRef, ClockId, Direction, Expr, LValue, LocationId,
    LocationKind, Network, ProcessId, Stmt, VarId,
};
use crate::syntax::ast::{BinOp, UnOp};
use crate::syntax::{ast, parse_query};
use std::collections::{BTreeMap, BTreeSet, HashSet};
use std::fmt::Write as _;

/// More disjuncts than this in one guard is rejected rather than written.
const MAX_DISJUNCTS: usize = 256;

fn unsupported(what: impl Into<String>) -> ExportError {
    ExportError::Unsupported {
        format: TCHECKER,
        what: what.into(),
    }
}

/// Writes `net` in TChecker's text format, with one set of location labels
/// per query of `queries` (reachability only). See the [module docs](super).
/// A network with parameters is an error (see [`crate::format::export`]).
pub fn export(net: &Network, queries: &[&str]) -> Result<String, ExportError> {
    crate::format::single_initial_state(net, crate::format::Format::TChecker)?;
    if net.has_priorities() {
        return Err(unsupported(
            "channel or process priorities (TChecker has no priorities)",
        ));
    }
    let names = Names::new(net)?;
    let mut w = Writer {
        net,
        names: &names,
        edges: Vec::new(),
    };
    for p in net.process_ids() {
        w.unroll_process(p)?;
    }
    let labels = query_labels(net, queries)?;
    w.render(&labels, queries)
}

// ------------------------------------------------------------------ names

/// TChecker identifiers for the network's items.
struct Names {
    processes: Vec<String>,
    locations: Vec<Vec<String>>,
    vars: Vec<String>,
    /// Arrays written as TChecker arrays (uniform range and initial value).
    arrays: Vec<Option<String>>,
    clocks: Vec<String>,
    channels: Vec<String>,
}

/// A TChecker identifier for a clocksmith name: `P(1).x` is `P_1.x`,
/// `req[2]` is `req_2`.
fn ident(name: &str) -> String {
    let mut out = String::new();
    for c in name.chars() {
        match c {
            c if c.is_ascii_alphanumeric() || c == '_' || c == '.' => out.push(c),
            '(' | ',' | '[' => out.push('_'),
            '-' => out.push('m'),
            _ => {}
        }
    }
    if !out.starts_with(|c: char| c.is_ascii_alphabetic() || c == '_') {
        out.insert(0, '_');
    }
    out
}

impl Names {
    fn new(net: &Network) -> Result<Names, ExportError> {
        let mut taken = HashSet::new();
        let mut claim = |n: String, what: &str| {
            if taken.insert(n.clone()) {
                Ok(n)
            } else {
                Err(unsupported(format!(
                    "{what}: its name `{n}` clashes with another once written as a TChecker identifier"
                )))
            }
        };
        let mut processes = Vec::new();
        let mut locations = Vec::new();
        for p in net.processes() {
            processes.push(claim(ident(&p.name), &format!("process {}", p.name))?);
            let mut seen = HashSet::new();
            let mut locs = Vec::new();
            for l in &p.locations {
                let n = ident(&l.name);
                if !seen.insert(n.clone()) {
                    return Err(unsupported(format!(
                        "location {}.{}: name clash",
                        p.name, l.name
                    )));
                }
                locs.push(n);
            }
            locations.push(locs);
        }
        let arrays: Vec<Option<String>> = net
            .arrays()
            .iter()
            .map(|a| {
                let first = net.var(a.first);
                let uniform = (0..a.len).all(|i| {
                    let v = net.var(VarId(a.first.0 + i));
                    (v.lo, v.hi, v.init) == (first.lo, first.hi, first.init)
                });
                uniform.then(|| ident(&a.name))
            })
            .collect();
        for (a, n) in net.arrays().iter().zip(&arrays) {
            if let Some(n) = n {
                claim(n.clone(), &format!("array {}", a.name))?;
            }
        }
        let mut vars = Vec::new();
        for (i, v) in net.vars().iter().enumerate() {
            match v
                .array
                .and_then(|a| arrays[a.index()].as_ref().map(|n| (a, n)))
            {
                Some((a, n)) => {
                    let k = i as u32 - net.array(a).first.0;
                    vars.push(format!("{n}[{k}]"));
                }
                None => vars.push(claim(ident(&v.name), &format!("variable {}", v.name))?),
            }
        }
        let mut clocks = Vec::new();
        for c in net.clocks() {
            clocks.push(claim(ident(&c.name), &format!("clock {}", c.name))?);
        }
        let mut channels = Vec::new();
        for c in net.channels() {
            let n = ident(&c.name);
            claim(format!("{n}_snd"), &format!("channel {}", c.name))?;
            claim(format!("{n}_rcv"), &format!("channel {}", c.name))?;
            channels.push(n);
        }
        claim("tau".into(), "the internal event `tau`")?;
        Ok(Names {
            processes,
            locations,
            vars,
            arrays,
            clocks,
            channels,
        })
    }
}

// ------------------------------------------------------------------ edges

/// A value of a frame slot while unrolling: a select or loop value, or a
/// TChecker local.
#[derive(Clone, Debug)]
enum Slot {
    Value(i64),
    Local(String),
    Unset,
}

/// One edge as written (after unrolling selects and splitting the guard).
struct TckEdge {
    process: ProcessId,
    source: LocationId,
    target: LocationId,
    /// The guard as disjuncts, each a list of TChecker atoms.
    guard: Disjuncts,
    /// The guard's negation, as disjuncts.
    negated: Disjuncts,
    sync: Option<(ChannelId, Direction)>,
    update: Vec<String>,
    locals: Vec<String>,
    /// What the update reads and writes, for the update-order check.
    reads: BTreeSet<Item>,
    writes: BTreeSet<Item>,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
enum Item {
    Var(VarId),
    Array(ArrayId),
    Clock(ClockId),
}

struct Writer<'n> {
    net: &'n Network,
    names: &'n Names,
    edges: Vec<TckEdge>,
}

impl Writer<'_> {
    fn unroll_process(&mut self, p: ProcessId) -> Result<(), ExportError> {
        let proc = self.net.process(p);
        for (ei, e) in proc.edges.iter().enumerate() {
            let at = || {
                format!(
                    "{}: edge {} -> {} (#{ei})",
                    proc.name,
                    proc.location(e.source).name,
                    proc.location(e.target).name
                )
            };
            let mut values: Vec<i64> = e.selects.iter().map(|s| s.lo).collect();
            if e.selects.iter().any(|s| s.lo > s.hi) {
                continue;
            }
            loop {
                let mut frame = vec![Slot::Unset; e.frame.max(e.selects.len())];
                for (s, v) in e.selects.iter().zip(&values) {
                    frame[s.local.index()] = Slot::Value(*v);
                }
                let mut locals = Vec::new();
                for (i, slot) in frame.iter_mut().enumerate().skip(e.selects.len()) {
                    let n = format!("_l{i}");
                    locals.push(n.clone());
                    *slot = Slot::Local(n);
                }
                let r = Render {
                    w: self,
                    frame: &frame,
                };
                let sync = match &e.sync {
                    None => None,
                    Some(s) => {
                        let c = match &s.channel {
                            ChannelRef::Fixed(c) => *c,
                            ChannelRef::Indexed { array, index } => {
                                let ca = self.net.channel_array(*array);
                                let i = r.fold(index).ok_or_else(|| {
                                    unsupported(format!(
                                        "{}: a channel index that depends on the state",
                                        at()
                                    ))
                                })?;
                                if !(0..ca.len as i64).contains(&i) {
                                    return Err(unsupported(format!(
                                        "{}: channel index {i} out of bounds of `{}` (a model error in clocksmith)",
                                        at(),
                                        ca.name
                                    )));
                                }
                                ChannelId(ca.first.0 + i as u32)
                            }
                        };
                        if self.net.channel(c).kind.urgent {
                            return Err(unsupported(format!(
                                "the urgent channel `{}`: TChecker has no urgent synchronisation",
                                self.net.channel(c).name
                            )));
                        }
                        Some((c, s.direction))
                    }
                };
                let mut written = Vec::new();
                for (conds, stmts) in split_clock_ifs(self.net, &e.update, e.selects.len()) {
                    let guard = conds.into_iter().fold(e.guard.clone(), |g, c| {
                        Expr::Binary(BinOp::And, Box::new(g), Box::new(c))
                    });
                    let guard_error = |m| unsupported(format!("{}: guard: {m}", at()));
                    let negated = r.dnf(&guard, false).map_err(guard_error)?;
                    let guard = r.dnf(&guard, true).map_err(guard_error)?;
                    let update = r
                        .stmts(&stmts)
                        .map_err(|m| unsupported(format!("{}: update: {m}", at())))?;
                    let mut reads = BTreeSet::new();
                    let mut writes = BTreeSet::new();
                    effects(self.net, &stmts, &mut reads, &mut writes);
                    written.push(TckEdge {
                        process: p,
                        source: e.source,
                        target: e.target,
                        guard,
                        negated,
                        sync,
                        update,
                        locals: locals.clone(),
                        reads,
                        writes,
                    });
                }
                self.edges.extend(written);
                if !next_values(&mut values, &e.selects) {
                    break;
                }
            }
        }
        Ok(())
    }

    fn render(&self, labels: &[QueryLabels], queries: &[&str]) -> Result<String, ExportError> {
        let net = self.net;
        let names = self.names;
        let mut out = String::new();
        let _ = writeln!(
            out,
            "# Written by clocksmith (discrete-time semantics; see docs/tchecker-nusmv.md)."
        );
        let strict = net.strict_constraints();
        if !strict.is_empty() {
            let _ = writeln!(
                out,
                "# Strict clock constraints: clocksmith's integer-time verdicts may differ from TChecker's dense-time ones:"
            );
            for s in strict {
                let _ = writeln!(out, "#   {s}");
            }
        }
        for (q, l) in queries.iter().zip(labels) {
            let _ = writeln!(out, "# query {}: {q}", l.index);
            let verdict = if l.negate {
                "holds iff no"
            } else {
                "holds iff some"
            };
            let _ = writeln!(out, "#   {verdict} line below reports REACHABLE true:");
            for d in &l.disjuncts {
                let labels: Vec<&str> = d.iter().map(|(n, _, _)| n.as_str()).collect();
                let _ = writeln!(out, "#   tck-reach -a reach -l {} FILE", labels.join(","));
            }
            if l.disjuncts.is_empty() {
                let _ = writeln!(out, "#   (no state satisfies it: nothing to reach)");
            }
        }
        let _ = writeln!(out, "system:clocksmith\n");
        let _ = writeln!(out, "event:tau");
        for c in &names.channels {
            let _ = writeln!(out, "event:{c}_snd\nevent:{c}_rcv");
        }
        out.push('\n');
        let mut declared_arrays = BTreeSet::new();
        for (i, v) in net.vars().iter().enumerate() {
            match v.array.filter(|a| names.arrays[a.index()].is_some()) {
                Some(a) => {
                    if declared_arrays.insert(a) {
                        let arr = net.array(a);
                        let n = names.arrays[a.index()].as_ref().expect("uniform array");
                        let _ = writeln!(out, "int:{}:{}:{}:{}:{n}", arr.len, v.lo, v.hi, v.init);
                    }
                }
                None => {
                    let _ = writeln!(out, "int:1:{}:{}:{}:{}", v.lo, v.hi, v.init, names.vars[i]);
                }
            }
        }
        for c in &names.clocks {
            let _ = writeln!(out, "clock:1:{c}");
        }

        // Which (process, channel, direction) pairs take part in some vector.
        let mut senders: BTreeMap<ChannelId, BTreeSet<ProcessId>> = BTreeMap::new();
        let mut receivers: BTreeMap<ChannelId, BTreeSet<ProcessId>> = BTreeMap::new();
        for e in &self.edges {
            if let Some((c, d)) = e.sync {
                let m = if d == Direction::Send {
                    &mut senders
                } else {
                    &mut receivers
                };
                m.entry(c).or_default().insert(e.process);
            }
        }
        let mut syncs = Vec::new();
        let mut live: HashSet<(ProcessId, ChannelId, Direction)> = HashSet::new();
        let mut alone: BTreeSet<(ProcessId, ChannelId)> = BTreeSet::new();
        for (&c, ss) in &senders {
            let empty = BTreeSet::new();
            let rs = receivers.get(&c).unwrap_or(&empty);
            let kind = net.channel(c).kind;
            let broadcast = kind.broadcast && !kind.rendezvous;
            let cn = &names.channels[c.index()];
            if kind.rendezvous
                && net
                    .channel_arrays()
                    .iter()
                    .any(|a| (a.first.0..a.first.0 + a.len).contains(&c.0))
            {
                return Err(unsupported(format!(
                    "the rendezvous channel `{}` in an array: every process that may receive \
                     on the array takes part, which a sync vector per element cannot say",
                    net.channel(c).name
                )));
            }
            for &s in ss {
                let others: Vec<ProcessId> = rs.iter().copied().filter(|&r| r != s).collect();
                for &r in others.iter().filter(|&&r| r < s) {
                    self.check_order(c, s, r)?;
                }
                if broadcast {
                    if others.is_empty() {
                        alone.insert((s, c));
                        continue;
                    }
                    let mut line = format!("sync:{}@{cn}_snd", names.processes[s.index()]);
                    for &r in &others {
                        let _ = write!(line, ":{}@{cn}_rcv?", names.processes[r.index()]);
                        live.insert((r, c, Direction::Receive));
                    }
                    live.insert((s, c, Direction::Send));
                    syncs.push(line);
                } else if kind.rendezvous {
                    // Every other process that may receive takes part.
                    if others.is_empty() {
                        alone.insert((s, c));
                        continue;
                    }
                    let mut line = format!("sync:{}@{cn}_snd", names.processes[s.index()]);
                    for &r in &others {
                        let _ = write!(line, ":{}@{cn}_rcv", names.processes[r.index()]);
                        live.insert((r, c, Direction::Receive));
                    }
                    live.insert((s, c, Direction::Send));
                    syncs.push(line);
                } else {
                    for &r in &others {
                        syncs.push(format!(
                            "sync:{}@{cn}_snd:{}@{cn}_rcv",
                            names.processes[s.index()],
                            names.processes[r.index()]
                        ));
                        live.insert((s, c, Direction::Send));
                        live.insert((r, c, Direction::Receive));
                    }
                }
            }
        }

        for p in net.process_ids() {
            let proc = net.process(p);
            let pn = &names.processes[p.index()];
            let _ = writeln!(out, "\nprocess:{pn}");
            for (li, l) in proc.locations.iter().enumerate() {
                let mut attrs = Vec::new();
                if proc.is_initial(LocationId(li as u32)) {
                    attrs.push("initial:".to_string());
                }
                match l.kind {
                    LocationKind::Committed => attrs.push("committed:".into()),
                    LocationKind::Urgent => attrs.push("urgent:".into()),
                    LocationKind::Normal => {}
                }
                if !l.stopped.is_empty() {
                    return Err(unsupported(format!(
                        "location {}.{}: it stops a clock (a stopwatch), which TChecker's clocks cannot do",
                        proc.name, l.name
                    )));
                }
                if let Some(inv) = &l.invariant {
                    let r = Render {
                        w: self,
                        frame: &[],
                    };
                    let d = r.dnf(inv, true).map_err(|m| {
                        unsupported(format!("invariant of {}.{}: {m}", proc.name, l.name))
                    })?;
                    match d.as_slice() {
                        [] => attrs.push("invariant:0".into()),
                        [c] if c.is_empty() => {}
                        [c] => attrs.push(format!("invariant:{}", c.join(" && "))),
                        _ => {
                            return Err(unsupported(format!(
                                "invariant of {}.{}: a disjunction of clock constraints",
                                proc.name, l.name
                            )))
                        }
                    }
                }
                let ls: Vec<&str> = labels
                    .iter()
                    .flat_map(|q| &q.disjuncts)
                    .flatten()
                    .filter(|(_, q, locs)| *q == p && locs.contains(&LocationId(li as u32)))
                    .map(|(n, _, _)| n.as_str())
                    .collect();
                if !ls.is_empty() {
                    attrs.push(format!("labels:{}", ls.join(",")));
                }
                let _ = writeln!(
                    out,
                    "location:{pn}:{}{{{}}}",
                    names.locations[p.index()][li],
                    attrs.join(" : ")
                );
            }
            for e in self.edges.iter().filter(|e| e.process == p) {
                // A synchronisation that can never happen is written as an
                // internal edge that can never fire (TChecker would take it
                // alone): its clock constraints still count for the caps, so
                // the imported model has the same states.
                let never = e.sync.is_some_and(|(c, d)| {
                    let sends_alone = d == Direction::Send && alone.contains(&(p, c));
                    !(live.contains(&(p, c, d)) || sends_alone)
                });
                let event = match e.sync {
                    None => "tau".to_string(),
                    Some((c, Direction::Send)) if alone.contains(&(p, c)) => "tau".to_string(),
                    Some(_) if never => "tau".to_string(),
                    Some((c, Direction::Send)) => format!("{}_snd", names.channels[c.index()]),
                    Some((c, Direction::Receive)) => format!("{}_rcv", names.channels[c.index()]),
                };
                let mut update: Vec<String> =
                    e.locals.iter().map(|l| format!("local {l}")).collect();
                update.extend(e.update.iter().cloned());
                for conj in &e.guard {
                    let mut attrs = Vec::new();
                    let mut conj = conj.clone();
                    if never {
                        // Last, so that the guard's clock constraints stay
                        // (a known false left operand would fold them away).
                        conj.push("1==0".to_string());
                    }
                    if !conj.is_empty() {
                        attrs.push(format!("provided:{}", conj.join(" && ")));
                    }
                    if !e.update.is_empty() {
                        attrs.push(format!("do:{}", update.join("; ")));
                    }
                    let _ = writeln!(
                        out,
                        "edge:{pn}:{}:{}:{event}{{{}}}",
                        names.locations[p.index()][e.source.index()],
                        names.locations[p.index()][e.target.index()],
                        attrs.join(" : ")
                    );
                }
            }
            self.skip_edges(p, &live, &mut out)?;
        }
        out.push('\n');
        for s in syncs {
            let _ = writeln!(out, "{s}");
        }
        Ok(out)
    }

    /// A broadcast receiver with a false guard stays out of the broadcast;
    /// in a weak synchronisation it would block it (TChecker's reading of a
    /// weak constraint is by location) — unless, as here, an edge whose guard
    /// is the complement of the others lets it take part without effect.
    fn skip_edges(
        &self,
        p: ProcessId,
        live: &HashSet<(ProcessId, ChannelId, Direction)>,
        out: &mut String,
    ) -> Result<(), ExportError> {
        let proc = self.net.process(p);
        let mut by_place: BTreeMap<(ChannelId, LocationId), Vec<&TckEdge>> = BTreeMap::new();
        for e in self.edges.iter().filter(|e| e.process == p) {
            if let Some((c, Direction::Receive)) = e.sync {
                if self.net.channel(c).kind.broadcast
                    && !self.net.channel(c).kind.rendezvous
                    && live.contains(&(p, c, Direction::Receive))
                {
                    by_place.entry((c, e.source)).or_default().push(e);
                }
            }
        }
        for ((c, l), es) in by_place {
            // Not (g1 or g2 ...) = (not g1) and (not g2) ..., as disjuncts.
            let mut complement: Disjuncts = vec![Vec::new()];
            for e in &es {
                complement = and(complement, e.negated.clone()).map_err(|m| {
                    unsupported(format!(
                        "{}: the receivers of `{}` at {}: {m}",
                        proc.name,
                        self.net.channel(c).name,
                        proc.location(l).name
                    ))
                })?;
            }
            if complement.is_empty() {
                continue;
            }
            if proc.location(l).kind == LocationKind::Committed {
                return Err(unsupported(format!(
                    "{}.{}: a committed location with guarded receivers of the broadcast `{}` \
                     (TChecker would count the process as taking part when its guards are false)",
                    proc.name,
                    proc.location(l).name,
                    self.net.channel(c).name
                )));
            }
            let ln = &self.names.locations[p.index()][l.index()];
            for d in complement {
                let _ = writeln!(
                    out,
                    "edge:{}:{ln}:{ln}:{}_rcv{{provided:{} : {SKIP_ATTRIBUTE}:}}",
                    self.names.processes[p.index()],
                    self.names.channels[c.index()],
                    d.join(" && ")
                );
            }
        }
        Ok(())
    }

    /// clocksmith runs the sender's update first, TChecker in process order:
    /// with the receiver `r` before the sender `s`, they must not interfere.
    fn check_order(&self, c: ChannelId, s: ProcessId, r: ProcessId) -> Result<(), ExportError> {
        let of = |p: ProcessId, d: Direction| {
            self.edges
                .iter()
                .filter(move |e| e.process == p && e.sync == Some((c, d)))
        };
        for se in of(s, Direction::Send) {
            for re in of(r, Direction::Receive) {
                let clash = se
                    .writes
                    .iter()
                    .any(|i| re.reads.contains(i) || re.writes.contains(i))
                    || re.writes.iter().any(|i| se.reads.contains(i));
                if clash {
                    return Err(unsupported(format!(
                        "the synchronisation on `{}` of {} (sender) with {} (receiver): their \
                         updates interfere, and TChecker runs them in process order, receiver first",
                        self.net.channel(c).name,
                        self.net.process(s).name,
                        self.net.process(r).name
                    )));
                }
            }
        }
        Ok(())
    }
}

/// TChecker's statements cannot test clocks, so an update whose top-level
/// `if` tests a clock becomes one variant per branch, the condition moving
/// into the guard — exact when nothing before the `if` writes what the
/// condition reads (it then has its value in the source state). Other
/// updates are one variant, left for the renderer to accept or reject.
fn split_clock_ifs(net: &Network, stmts: &[Stmt], selects: usize) -> Vec<(Vec<Expr>, Vec<Stmt>)> {
    let Some(k) = stmts
        .iter()
        .position(|s| matches!(s, Stmt::If { cond, .. } if has_clock(cond)))
    else {
        return vec![(Vec::new(), stmts.to_vec())];
    };
    let Stmt::If {
        cond,
        then,
        otherwise,
    } = &stmts[k]
    else {
        unreachable!("position found an `if`")
    };
    let mut reads = BTreeSet::new();
    let mut writes = BTreeSet::new();
    effects(net, &stmts[..k], &mut BTreeSet::new(), &mut writes);
    effects(
        net,
        &[Stmt::If {
            cond: cond.clone(),
            then: Vec::new(),
            otherwise: Vec::new(),
        }],
        &mut reads,
        &mut BTreeSet::new(),
    );
    let mut reads_let = false;
    cond.visit(&mut |e| reads_let |= matches!(e, Expr::Local(l) if l.index() >= selects));
    if reads_let || reads.iter().any(|i| writes.contains(i)) {
        return vec![(Vec::new(), stmts.to_vec())];
    }
    let mut out = Vec::new();
    for (c, branch) in [
        (cond.clone(), then),
        (Expr::Unary(UnOp::Not, Box::new(cond.clone())), otherwise),
    ] {
        let mut rest = stmts[..k].to_vec();
        rest.extend(branch.iter().cloned());
        rest.extend(stmts[k + 1..].iter().cloned());
        for (mut conds, s) in split_clock_ifs(net, &rest, selects) {
            conds.insert(0, c.clone());
            out.push((conds, s));
        }
    }
    out
}

/// The negation of one written atom (a clock-free TChecker expression).
fn negate_atom(atom: &str) -> String {
    format!("(if {atom} then 0 else 1)==1")
}

fn next_values(values: &mut [i64], selects: &[crate::model::Select]) -> bool {
    for (v, s) in values.iter_mut().zip(selects).rev() {
        if *v < s.hi {
            *v += 1;
            return true;
        }
        *v = s.lo;
    }
    false
}

fn effects(net: &Network, stmts: &[Stmt], reads: &mut BTreeSet<Item>, writes: &mut BTreeSet<Item>) {
    let item = |v: VarId| match net.var(v).array {
        Some(a) => Item::Array(a),
        None => Item::Var(v),
    };
    let read_expr = |e: &Expr, reads: &mut BTreeSet<Item>| {
        e.visit(&mut |sub| match sub {
            Expr::Var(v) => {
                reads.insert(item(*v));
            }
            Expr::Elem { array, .. } => {
                reads.insert(Item::Array(*array));
            }
            Expr::ClockCmp { clock, .. } => {
                reads.insert(Item::Clock(*clock));
            }
            _ => {}
        })
    };
    for s in stmts {
        s.visit_exprs(&mut |e| read_expr(e, reads));
        match s {
            Stmt::Assign { target, .. } => match target {
                LValue::Var(v) => {
                    writes.insert(item(*v));
                }
                LValue::Elem { array, .. } => {
                    writes.insert(Item::Array(*array));
                }
                LValue::Local(_) => {}
            },
            Stmt::Reset { clock, .. } => {
                writes.insert(Item::Clock(*clock));
            }
            Stmt::CopyClock { clock, source, .. } => {
                reads.insert(Item::Clock(*source));
                writes.insert(Item::Clock(*clock));
            }
            Stmt::If {
                then, otherwise, ..
            } => {
                effects(net, then, reads, writes);
                effects(net, otherwise, reads, writes);
            }
            Stmt::For { body, .. } | Stmt::While { body, .. } => effects(net, body, reads, writes),
            Stmt::Call { .. } | Stmt::Return(_) => {}
        }
    }
}

// ------------------------------------------------------------- rendering

/// Renders expressions and statements of one (unrolled) edge.
struct Render<'a, 'n> {
    w: &'a Writer<'n>,
    frame: &'a [Slot],
}

type Disjuncts = Vec<Vec<String>>;

fn has_clock(e: &Expr) -> bool {
    let mut found = false;
    e.visit(&mut |s| found |= matches!(s, Expr::ClockCmp { .. }));
    found
}

fn is_predicate(e: &Expr) -> bool {
    match e {
        Expr::Binary(op, _, _) => op.is_comparison() || op.is_logical(),
        Expr::Unary(UnOp::Not, _) | Expr::ClockCmp { .. } | Expr::At { .. } => true,
        Expr::Cond(_, a, b) => is_predicate(a) && is_predicate(b),
        _ => false,
    }
}

fn flip(op: BinOp) -> BinOp {
    match op {
        BinOp::Lt => BinOp::Ge,
        BinOp::Le => BinOp::Gt,
        BinOp::Gt => BinOp::Le,
        BinOp::Ge => BinOp::Lt,
        BinOp::Eq => BinOp::Ne,
        BinOp::Ne => BinOp::Eq,
        other => other,
    }
}

fn or(mut a: Disjuncts, b: Disjuncts) -> Result<Disjuncts, String> {
    a.extend(b);
    if a.len() > MAX_DISJUNCTS {
        return Err("more than 256 disjuncts".into());
    }
    Ok(a)
}

fn and(a: Disjuncts, b: Disjuncts) -> Result<Disjuncts, String> {
    let mut out = Vec::new();
    for x in &a {
        for y in &b {
            let mut c = x.clone();
            c.extend(y.iter().cloned());
            out.push(c);
        }
    }
    if out.len() > MAX_DISJUNCTS {
        return Err("more than 256 disjuncts".into());
    }
    Ok(out)
}

impl Render<'_, '_> {
    /// A boolean expression as disjuncts of conjunctions of TChecker atoms;
    /// `positive` false renders its negation.
    fn dnf(&self, e: &Expr, positive: bool) -> Result<Disjuncts, String> {
        if !has_clock(e) {
            return Ok(match self.fold(e) {
                Some(v) if (v != 0) == positive => vec![Vec::new()],
                Some(_) => Vec::new(),
                None => {
                    let c = self.cond(e)?;
                    vec![vec![if positive { c } else { negate_atom(&c) }]]
                }
            });
        }
        match e {
            Expr::ClockCmp { clock, op, bound } => {
                let x = &self.w.names.clocks[clock.index()];
                let b = self.term(bound)?;
                let op = if positive { *op } else { flip(*op) };
                Ok(match op {
                    BinOp::Ne => vec![vec![format!("{x}<{b}")], vec![format!("{x}>{b}")]],
                    op => vec![vec![format!("{x}{}{b}", op.symbol())]],
                })
            }
            Expr::Unary(UnOp::Not, a) => self.dnf(a, !positive),
            Expr::Binary(BinOp::And, a, b) if positive => {
                and(self.dnf(a, true)?, self.dnf(b, true)?)
            }
            Expr::Binary(BinOp::And, a, b) => or(self.dnf(a, false)?, self.dnf(b, false)?),
            Expr::Binary(BinOp::Or, a, b) if positive => or(self.dnf(a, true)?, self.dnf(b, true)?),
            Expr::Binary(BinOp::Or, a, b) => and(self.dnf(a, false)?, self.dnf(b, false)?),
            Expr::Binary(BinOp::Imply, a, b) if positive => {
                or(self.dnf(a, false)?, self.dnf(b, true)?)
            }
            Expr::Binary(BinOp::Imply, a, b) => and(self.dnf(a, true)?, self.dnf(b, false)?),
            Expr::Cond(c, a, b) => or(
                and(self.dnf(c, true)?, self.dnf(a, positive)?)?,
                and(self.dnf(c, false)?, self.dnf(b, positive)?)?,
            ),
            _ => Err("a clock constraint in an unsupported position".into()),
        }
    }

    /// A clock-free boolean expression as one TChecker expression.
    fn cond(&self, e: &Expr) -> Result<String, String> {
        if has_clock(e) {
            return Err("a clock constraint inside a condition of an update or a term".into());
        }
        Ok(match e {
            Expr::Binary(op, a, b) if op.is_comparison() => {
                format!("{}{}{}", self.term(a)?, op.symbol(), self.term(b)?)
            }
            Expr::Binary(BinOp::And, a, b) => format!("{} && {}", self.cond(a)?, self.cond(b)?),
            Expr::Unary(UnOp::Not, a) => match &**a {
                Expr::Binary(op, x, y) if op.is_comparison() => {
                    format!("{}{}{}", self.term(x)?, flip(*op).symbol(), self.term(y)?)
                }
                _ => format!("{}==0", self.bit(a)?),
            },
            e if is_predicate(e) => format!("{}==1", self.bit(e)?),
            e => format!("{}!=0", self.term(e)?),
        })
    }

    /// A clock-free boolean expression as a 0/1 integer term.
    fn bit(&self, e: &Expr) -> Result<String, String> {
        Ok(match e {
            Expr::Binary(BinOp::Or, a, b) => {
                format!("(if {} then 1 else {})", self.cond(a)?, self.bit(b)?)
            }
            Expr::Binary(BinOp::Imply, a, b) => {
                format!("(if {} then {} else 1)", self.cond(a)?, self.bit(b)?)
            }
            Expr::Cond(c, a, b) => format!(
                "(if {} then {} else {})",
                self.cond(c)?,
                self.bit(a)?,
                self.bit(b)?
            ),
            e if is_predicate(e) => format!("(if {} then 1 else 0)", self.cond(e)?),
            e => format!("(if {}!=0 then 1 else 0)", self.term(e)?),
        })
    }

    /// An integer expression as a TChecker term.
    fn term(&self, e: &Expr) -> Result<String, String> {
        if is_predicate(e) {
            return self.bit(e);
        }
        if let Some(v) = self.fold(e) {
            return Ok(if v < 0 {
                format!("(-{})", -(v as i128))
            } else {
                v.to_string()
            });
        }
        let names = self.w.names;
        let net = self.w.net;
        Ok(match e {
            Expr::Const(v) => v.to_string(),
            Expr::Var(v) => names.vars[v.index()].clone(),
            Expr::Elem { array, index } => match &names.arrays[array.index()] {
                Some(n) => format!("{n}[{}]", self.term(index)?),
                None => match self.fold(index) {
                    Some(i) => match net.array(*array).element(i) {
                        Some(v) => names.vars[v.index()].clone(),
                        None => return Err(format!("index {i} out of bounds of `{}`", net.array(*array).name)),
                    },
                    None => {
                        return Err(format!(
                            "a computed index into `{}`, whose elements differ in range or initial value",
                            net.array(*array).name
                        ))
                    }
                },
            },
            Expr::Table { table, index } => {
                let t = net.table(*table);
                if t.values.is_empty() {
                    return Err(format!("the empty table `{}`", t.name));
                }
                let i = self.term(index)?;
                let mut s = t.values.last().expect("non-empty").to_string();
                for (k, v) in t.values.iter().enumerate().rev().skip(1) {
                    s = format!("(if {i}=={k} then {v} else {s})");
                }
                s
            }
            Expr::Local(l) => match self.frame.get(l.index()) {
                Some(Slot::Value(v)) => v.to_string(),
                Some(Slot::Local(n)) => n.clone(),
                _ => return Err("a function parameter (functions are not written)".into()),
            },
            Expr::Unary(UnOp::Neg, a) => format!("(-{})", self.term(a)?),
            Expr::Binary(op, a, b) if op.is_arithmetic() => {
                format!("({}{}{})", self.term(a)?, op.symbol(), self.term(b)?)
            }
            Expr::Cond(c, a, b) => format!(
                "(if {} then {} else {})",
                self.cond(c)?,
                self.term(a)?,
                self.term(b)?
            ),
            Expr::Builtin(f, args) => {
                let a = self.term(&args[0])?;
                match f {
                    Builtin::Abs => format!("(if {a}<0 then -{a} else {a})"),
                    Builtin::Min | Builtin::Max => {
                        let b = self.term(&args[1])?;
                        let op = if *f == Builtin::Min { "<=" } else { ">=" };
                        format!("(if {a}{op}{b} then {a} else {b})")
                    }
                }
            }
            Expr::Call { function, .. } => {
                return Err(format!(
                    "a call of `{}` (functions are not written)",
                    net.function(*function).name
                ))
            }
            Expr::Binary(op, ..) if op.is_bitwise() => {
                return Err(format!(
                    "the bitwise operator `{}` (TChecker has none)",
                    op.symbol()
                ))
            }
            Expr::Unary(UnOp::BitNot, _) => {
                return Err("the bitwise operator `~` (TChecker has none)".into())
            }
            _ => return Err("an expression TChecker cannot write".into()),
        })
    }

    /// The value of an expression made of constants and unrolled values.
    fn fold(&self, e: &Expr) -> Option<i64> {
        match e {
            Expr::Const(v) => Some(*v),
            Expr::Local(l) => match self.frame.get(l.index()) {
                Some(Slot::Value(v)) => Some(*v),
                _ => None,
            },
            Expr::Unary(UnOp::Neg, a) => self.fold(a)?.checked_neg(),
            Expr::Unary(UnOp::Not, a) => Some((self.fold(a)? == 0) as i64),
            Expr::Binary(op, a, b) => {
                crate::model::apply_binop(*op, self.fold(a)?, self.fold(b)?).ok()
            }
            _ => None,
        }
    }

    fn stmts(&self, stmts: &[Stmt]) -> Result<Vec<String>, String> {
        let mut out = Vec::new();
        for s in stmts {
            match s {
                Stmt::Assign { target, value } => {
                    let t = match target {
                        LValue::Var(v) => self.w.names.vars[v.index()].clone(),
                        LValue::Elem { array, index } => self.term(&Expr::Elem {
                            array: *array,
                            index: Box::new(index.clone()),
                        })?,
                        LValue::Local(l) => match self.frame.get(l.index()) {
                            Some(Slot::Local(n)) => n.clone(),
                            _ => return Err("an assignment to a select or parameter".into()),
                        },
                    };
                    out.push(format!("{t}={}", self.term(value)?));
                }
                Stmt::Reset { clock, value } => {
                    out.push(format!(
                        "{}={}",
                        self.w.names.clocks[clock.index()],
                        self.term(value)?
                    ));
                }
                Stmt::CopyClock {
                    clock,
                    source,
                    offset,
                } => {
                    let (x, y) = (
                        &self.w.names.clocks[clock.index()],
                        &self.w.names.clocks[source.index()],
                    );
                    // TChecker's sum is written integer term first: `x=d+y`.
                    out.push(match offset {
                        Expr::Const(0) => format!("{x}={y}"),
                        d => format!("{x}={}+{y}", self.term(d)?),
                    });
                }
                Stmt::If {
                    cond,
                    then,
                    otherwise,
                } => {
                    let c = self.cond(cond)?;
                    let t = self.stmts(then)?;
                    let o = self.stmts(otherwise)?;
                    let t = if t.is_empty() {
                        "nop".into()
                    } else {
                        t.join("; ")
                    };
                    if o.is_empty() {
                        out.push(format!("if {c} then {t} end"));
                    } else {
                        out.push(format!("if {c} then {t} else {} end", o.join("; ")));
                    }
                }
                Stmt::For {
                    local,
                    lo,
                    hi,
                    body,
                } => {
                    for v in *lo..=*hi {
                        let mut frame = self.frame.to_vec();
                        if frame.len() <= local.index() {
                            frame.resize(local.index() + 1, Slot::Unset);
                        }
                        frame[local.index()] = Slot::Value(v);
                        let r = Render {
                            w: self.w,
                            frame: &frame,
                        };
                        out.extend(r.stmts(body)?);
                    }
                }
                Stmt::While {
                    cond,
                    body,
                    do_while,
                } => {
                    let c = self.cond(cond)?;
                    let b = self.stmts(body)?;
                    let b = if b.is_empty() {
                        "nop".into()
                    } else {
                        b.join("; ")
                    };
                    // `do s while c` is `s; while c do s end`.
                    if *do_while {
                        out.push(b.clone());
                    }
                    out.push(format!("while {c} do {b} end"));
                }
                Stmt::Call { function, .. } => {
                    return Err(format!(
                        "a call of `{}` (functions are not written)",
                        self.w.net.function(*function).name
                    ))
                }
                Stmt::Return(_) => return Err("`return` outside a function".into()),
            }
        }
        Ok(out)
    }
}

// ---------------------------------------------------------------- queries

/// The labels of one query: one disjunct per line of `tck-reach`, each
/// a list of (label, process, locations carrying it).
struct QueryLabels {
    index: usize,
    /// Whether the query holds iff the disjuncts are *not* reachable (`A[]`).
    negate: bool,
    disjuncts: Vec<Vec<(String, ProcessId, BTreeSet<LocationId>)>>,
}

fn query_labels(net: &Network, queries: &[&str]) -> Result<Vec<QueryLabels>, ExportError> {
    let mut out = Vec::new();
    for (i, q) in queries.iter().enumerate() {
        let bad = |why: &str| unsupported(format!("the query `{q}`: {why}"));
        if crate::syntax::is_value_query(q) {
            return Err(bad(
                "a value query (`sup`, `inf`) has no TChecker counterpart: TChecker answers reachability",
            ));
        }
        let parsed = parse_query(q)
            .map_err(|e| bad(&e.to_string()))?
            .normalized();
        let (negate, p) = match parsed {
            // `tck-reach` asks for a path from some initial state; `E<> p`
            // asks for one from every initial state.
            ast::Query::Ef(_) if net.initial_state_count() > 1 => {
                return Err(bad(
                    "with several initial states, `E<> p` asks that `p` be reachable from \
                     each of them, and `tck-reach` answers whether it is reachable from some \
                     (`A[] p` is exported)",
                ))
            }
            ast::Query::Ef(p) => (false, *p),
            ast::Query::Ag(p) => (true, *p),
            _ => {
                return Err(bad(
                    "only `E<> p` and `A[] p` are reachability questions TChecker answers",
                ))
            }
        };
        let ast::Query::Atom(p) = p else {
            return Err(bad("nested temporal operators or `deadlock`"));
        };
        let lits = location_dnf(net, &p, !negate).map_err(|m| bad(&m))?;
        let mut disjuncts = Vec::new();
        for (j, conj) in lits.into_iter().enumerate() {
            let mut allowed: BTreeMap<ProcessId, BTreeSet<LocationId>> = BTreeMap::new();
            for (proc, loc, positive) in conj {
                let all: BTreeSet<LocationId> = (0..net.process(proc).locations.len() as u32)
                    .map(LocationId)
                    .collect();
                let set = allowed.entry(proc).or_insert(all);
                if positive {
                    set.retain(|&l| l == loc);
                } else {
                    set.remove(&loc);
                }
            }
            if allowed.values().any(BTreeSet::is_empty) {
                continue;
            }
            if allowed.is_empty() {
                let p0 = ProcessId(0);
                let all = (0..net.process(p0).locations.len() as u32)
                    .map(LocationId)
                    .collect();
                allowed.insert(p0, all);
            }
            disjuncts.push(
                allowed
                    .into_iter()
                    .map(|(p, locs)| (format!("q{i}_{j}_{}", p.index()), p, locs))
                    .collect(),
            );
        }
        out.push(QueryLabels {
            index: i,
            negate,
            disjuncts,
        });
    }
    Ok(out)
}

type Lit = (ProcessId, LocationId, bool);

/// A boolean combination of `P.l` atoms as disjuncts of literals.
fn location_dnf(net: &Network, e: &ast::Expr, positive: bool) -> Result<Vec<Vec<Lit>>, String> {
    let both = |a: &ast::Expr,
                b: &ast::Expr,
                pa: bool,
                pb: bool,
                conj: bool|
     -> Result<Vec<Vec<Lit>>, String> {
        let x = location_dnf(net, a, pa)?;
        let y = location_dnf(net, b, pb)?;
        let out: Vec<Vec<Lit>> = if conj {
            x.iter()
                .flat_map(|c| y.iter().map(move |d| c.iter().chain(d).copied().collect()))
                .collect()
        } else {
            x.into_iter().chain(y).collect()
        };
        if out.len() > MAX_DISJUNCTS {
            return Err("more than 256 disjuncts".into());
        }
        Ok(out)
    };
    match e {
        ast::Expr::Bool(b) => Ok(if *b == positive {
            vec![Vec::new()]
        } else {
            Vec::new()
        }),
        ast::Expr::Unary(UnOp::Not, a) => location_dnf(net, a, !positive),
        ast::Expr::Binary(BinOp::And, a, b) => both(a, b, positive, positive, positive),
        ast::Expr::Binary(BinOp::Or, a, b) => both(a, b, positive, positive, !positive),
        ast::Expr::Binary(BinOp::Imply, a, b) => both(a, b, !positive, positive, !positive),
        ast::Expr::Name(path) => {
            let located = path.process.as_ref().and_then(|pr| {
                let p = net.process_named(pr)?;
                let l = net.process(p).location_named(&path.name)?;
                Some((p, l))
            });
            match located {
                Some((p, l)) => Ok(vec![vec![(p, l, positive)]]),
                None => Err(format!(
                    "`{path}` is not a location (TChecker labels name locations only)"
                )),
            }
        }
        other => Err(format!(
            "`{other}` is not a location (TChecker labels name locations only)"
        )),
    }
}
