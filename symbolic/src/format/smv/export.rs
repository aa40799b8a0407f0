//! Writing a network in SMV: expressions are rendered over an environment
//! (what each variable, clock and location stands for), updates by
//! symbolic execution, so that every condition is a formula over the
//! current state.

use super::SMV;
use crate::ctl::Formula;
use crate::encode::order::slot_order;
use crate::encode::{OrderHint, SlotKind};
use crate::format::ExportError;
use crate::model::{
    Builtin, ChannelId, ChannelRef, Direction, EdgeId, Expr, FunctionId, LValue, LocationKind,
    Network, ProcessId, Stmt, VarId,
};
use crate::syntax::ast::{BinOp, UnOp};
use std::cell::RefCell;
use std::collections::HashMap;
use std::fmt::Write as _;

/// Beyond this many broadcast combinations or characters, the export is
/// rejected rather than written.
const MAX_TRANSITIONS: usize = 20_000;
const MAX_TEXT: usize = 50_000_000;

fn unsupported(what: impl Into<String>) -> ExportError {
    ExportError::Unsupported {
        format: SMV,
        what: what.into(),
    }
}

/// Writes `net` in NuSMV's SMV language with one `SPEC` per query, then
/// `SPEC AG !err`. See the [module docs](super).
pub fn export(net: &Network, queries: &[&str]) -> Result<String, ExportError> {
    if net.has_priorities() {
        return Err(unsupported(
            "channel or process priorities (the SMV export writes no priority rule)",
        ));
    }
    let mut formulas = Vec::new();
    for q in queries {
        if crate::syntax::is_value_query(q) {
            return Err(unsupported(format!(
                "the query `{q}`: a value query (`sup`, `inf`) has no NuSMV counterpart (NuSMV checks CTL and LTL)"
            )));
        }
        formulas.push(
            Formula::parse(net, q).map_err(|e| unsupported(format!("the query `{q}`: {e}")))?,
        );
    }
    let mut caps: Vec<i64> = net.clocks().iter().map(|c| c.max_constant + 1).collect();
    for f in &formulas {
        for (cap, k) in caps.iter_mut().zip(f.clock_constants(net)) {
            *cap = (*cap).max(k.saturating_add(1));
        }
    }
    // Clocks joined by copies share one cap, as in the checkers.
    let caps = net.unify_copy_caps(caps);
    let w = Writer::new(net, caps)?;
    let text = w.render(queries, &formulas)?;
    if text.len() > MAX_TEXT {
        return Err(unsupported("a network whose SMV text exceeds 50 MB"));
    }
    Ok(text)
}

/// One edge with its select values fixed.
#[derive(Clone, Debug)]
struct Unrolled {
    process: ProcessId,
    edge: EdgeId,
    frame: Vec<Option<String>>,
    sync: Option<(ChannelId, Direction)>,
}

/// An action transition: its participants in update order, its channel,
/// and for a broadcast the processes that stay out (with no enabled
/// receiving edge).
#[derive(Clone, Debug)]
struct Transition {
    parts: Vec<usize>,
    channel: Option<ChannelId>,
    absent: Vec<ProcessId>,
}

/// What each name of the network stands for in an SMV expression.
#[derive(Clone, Debug)]
struct Env {
    vars: Vec<String>,
    clocks: Vec<String>,
    locs: Vec<String>,
    frame: Vec<Option<String>>,
    /// Where the function body being run has returned (`FALSE` outside
    /// functions), and its result there.
    done: String,
    result: String,
}

impl Env {
    /// `a` where `c` holds, else `b`, component by component.
    fn merge(c: &str, a: &Env, b: &Env) -> Env {
        let pick = |x: &[String], y: &[String]| -> Vec<String> {
            x.iter().zip(y).map(|(x, y)| case(c, x, y)).collect()
        };
        let width = a.frame.len().max(b.frame.len());
        let slot = |f: &[Option<String>], i: usize| f.get(i).cloned().flatten();
        Env {
            vars: pick(&a.vars, &b.vars),
            clocks: pick(&a.clocks, &b.clocks),
            locs: a.locs.clone(),
            frame: (0..width)
                .map(|i| match (slot(&a.frame, i), slot(&b.frame, i)) {
                    (Some(x), Some(y)) => Some(case(c, &x, &y)),
                    (x, y) => x.or(y),
                })
                .collect(),
            done: case(c, &a.done, &b.done),
            result: case(c, &a.result, &b.result),
        }
    }
}

const FALSE: &str = "FALSE";
const TRUE: &str = "TRUE";

fn or(a: &str, b: &str) -> String {
    match (a, b) {
        (FALSE, x) | (x, FALSE) => x.to_string(),
        _ => format!("({a} | {b})"),
    }
}

fn and(a: &str, b: &str) -> String {
    match (a, b) {
        (FALSE, _) | (_, FALSE) => FALSE.to_string(),
        (TRUE, x) | (x, TRUE) => x.to_string(),
        _ => format!("({a} & {b})"),
    }
}

fn not(a: &str) -> String {
    match a {
        TRUE => FALSE.to_string(),
        FALSE => TRUE.to_string(),
        _ => format!("!{a}"),
    }
}

/// The value of an integer literal as [`num`] writes it.
fn literal(s: &str) -> Option<i64> {
    s.strip_prefix("(-")
        .and_then(|r| r.strip_suffix(')'))
        .map_or_else(|| s.parse().ok(), |r| format!("-{r}").parse().ok())
}

/// `a op b`, folded when both are literals: updates with constants and
/// select values would otherwise fill the text with `(0 > 11)`.
fn compare(a: &str, op: &str, b: &str) -> String {
    if let (Some(x), Some(y)) = (literal(a), literal(b)) {
        let holds = match op {
            "=" => x == y,
            "!=" => x != y,
            "<" => x < y,
            "<=" => x <= y,
            ">" => x > y,
            _ => x >= y,
        };
        return (if holds { TRUE } else { FALSE }).to_string();
    }
    format!("({a} {op} {b})")
}

fn case(c: &str, a: &str, b: &str) -> String {
    if a == b || c == TRUE {
        return a.to_string();
    }
    if c == FALSE {
        return b.to_string();
    }
    match (a, b) {
        (TRUE, FALSE) => return c.to_string(),
        (FALSE, TRUE) => return not(c),
        (TRUE, _) => return or(c, b),
        (FALSE, _) => return and(&not(c), b),
        _ => {}
    }
    format!("(case {c} : {a}; TRUE : {b}; esac)")
}

fn num(v: i64) -> String {
    if v < 0 {
        format!("(-{})", -(v as i128))
    } else {
        v.to_string()
    }
}

fn is_predicate(e: &Expr) -> bool {
    match e {
        Expr::Binary(op, _, _) => op.is_comparison() || op.is_logical(),
        Expr::Unary(UnOp::Not, _) | Expr::ClockCmp { .. } | Expr::At { .. } => true,
        Expr::Cond(_, a, b) => is_predicate(a) && is_predicate(b),
        _ => false,
    }
}

fn cmp_symbol(op: BinOp) -> &'static str {
    match op {
        BinOp::Eq => "=",
        other => other.symbol(),
    }
}

/// A value and the condition under which computing it faults.
type Valued = (String, String);

struct Writer<'n> {
    net: &'n Network,
    caps: Vec<i64>,
    unrolled: Vec<Unrolled>,
    transitions: Vec<Transition>,
    /// Named expressions over the current state (`DEFINE d_<k>`), each
    /// written once, and the index of each text.
    shared: RefCell<(Vec<String>, HashMap<String, usize>)>,
}

/// An expression longer than this that would be copied (an index compared
/// with every element, a call's argument, a dividend) is named instead.
const SHARE_ABOVE: usize = 48;

impl<'n> Writer<'n> {
    fn new(net: &'n Network, caps: Vec<i64>) -> Result<Self, ExportError> {
        let mut w = Writer {
            net,
            caps,
            unrolled: Vec::new(),
            transitions: Vec::new(),
            shared: RefCell::default(),
        };
        w.unroll()?;
        w.combine()?;
        Ok(w)
    }

    fn base_env(&self) -> Env {
        Env {
            vars: (0..self.net.vars().len())
                .map(|i| format!("v_{i}"))
                .collect(),
            clocks: (0..self.net.clocks().len())
                .map(|i| format!("c_{i}"))
                .collect(),
            locs: (0..self.net.processes().len())
                .map(|i| format!("l_{i}"))
                .collect(),
            frame: Vec::new(),
            done: FALSE.to_string(),
            result: "0".to_string(),
        }
    }

    /// The environment after `k` ticks (clocks capped, stopwatches
    /// stopped where the locations stop them: ticks do not move them).
    fn shifted_env(&self, k: i64) -> Env {
        let mut env = self.base_env();
        if k > 0 {
            let mut stopped = vec![FALSE.to_string(); env.clocks.len()];
            for p in self.net.process_ids() {
                for (li, l) in self.net.process(p).locations.iter().enumerate() {
                    for c in &l.stopped {
                        let at = format!("({} = {li})", env.locs[p.index()]);
                        stopped[c.index()] = or(&stopped[c.index()], &at);
                    }
                }
            }
            for (i, c) in env.clocks.iter_mut().enumerate() {
                let cap = self.caps[i];
                let moved = case(
                    &format!("{c} + {k} > {cap}"),
                    &cap.to_string(),
                    &format!("({c} + {k})"),
                );
                *c = if stopped[i] == FALSE {
                    moved
                } else {
                    case(&stopped[i], &c.clone(), &moved)
                };
            }
        }
        env
    }

    fn unroll(&mut self) -> Result<(), ExportError> {
        let net = self.net;
        for p in net.process_ids() {
            let proc = net.process(p);
            for (ei, e) in proc.edges.iter().enumerate() {
                if e.selects.iter().any(|s| s.lo > s.hi) {
                    continue;
                }
                let mut values: Vec<i64> = e.selects.iter().map(|s| s.lo).collect();
                loop {
                    let mut frame = vec![None; e.frame.max(e.selects.len())];
                    for (s, v) in e.selects.iter().zip(&values) {
                        frame[s.local.index()] = Some(num(*v));
                    }
                    let sync = match &e.sync {
                        None => None,
                        Some(s) => {
                            let c = match &s.channel {
                                ChannelRef::Fixed(c) => *c,
                                ChannelRef::Indexed { array, index } => {
                                    let ca = net.channel_array(*array);
                                    let i = fold(index, &values, e).ok_or_else(|| {
                                        unsupported(format!(
                                            "{}: a channel index that depends on the state",
                                            proc.name
                                        ))
                                    })?;
                                    if !(0..ca.len as i64).contains(&i) {
                                        return Err(unsupported(format!(
                                            "{}: channel index {i} out of bounds of `{}`",
                                            proc.name, ca.name
                                        )));
                                    }
                                    ChannelId(ca.first.0 + i as u32)
                                }
                            };
                            Some((c, s.direction))
                        }
                    };
                    self.unrolled.push(Unrolled {
                        process: p,
                        edge: EdgeId(ei as u32),
                        frame,
                        sync,
                    });
                    if !next_values(&mut values, e) {
                        break;
                    }
                }
            }
        }
        Ok(())
    }

    fn combine(&mut self) -> Result<(), ExportError> {
        let net = self.net;
        let n = self.unrolled.len();
        for i in 0..n {
            let u = &self.unrolled[i];
            match u.sync {
                None => self.transitions.push(Transition {
                    parts: vec![i],
                    channel: None,
                    absent: Vec::new(),
                }),
                Some((_, Direction::Receive)) => {}
                Some((c, Direction::Send)) => {
                    let receivers = |q: ProcessId| -> Vec<usize> {
                        (0..n)
                            .filter(|&j| {
                                self.unrolled[j].process == q
                                    && self.unrolled[j].sync == Some((c, Direction::Receive))
                            })
                            .collect()
                    };
                    let others: Vec<ProcessId> =
                        net.process_ids().filter(|&q| q != u.process).collect();
                    if net.channel(c).kind.rendezvous {
                        // Every other process that may receive takes part.
                        let mut combos: Vec<Vec<usize>> = vec![vec![i]];
                        for &q in others.iter().filter(|&&q| net.may_receive(q, c)) {
                            let rs = receivers(q);
                            let mut next = Vec::new();
                            for parts in &combos {
                                for &r in &rs {
                                    let mut p = parts.clone();
                                    p.push(r);
                                    next.push(p);
                                }
                            }
                            combos = next;
                            if combos.len() > MAX_TRANSITIONS {
                                return Err(unsupported(format!(
                                    "the rendezvous `{}`: too many sender/receiver combinations",
                                    net.channel(c).name
                                )));
                            }
                        }
                        for parts in combos {
                            self.transitions.push(Transition {
                                parts,
                                channel: Some(c),
                                absent: Vec::new(),
                            });
                        }
                    } else if net.channel(c).kind.broadcast {
                        // Per other process: one of its receiving edges, or none.
                        let mut combos: Vec<(Vec<usize>, Vec<ProcessId>)> =
                            vec![(vec![i], Vec::new())];
                        for &q in &others {
                            let rs = receivers(q);
                            if rs.is_empty() {
                                continue;
                            }
                            let mut next = Vec::new();
                            for (parts, absent) in &combos {
                                for &r in &rs {
                                    let mut p = parts.clone();
                                    p.push(r);
                                    next.push((p, absent.clone()));
                                }
                                let mut a = absent.clone();
                                a.push(q);
                                next.push((parts.clone(), a));
                            }
                            combos = next;
                            if combos.len() > MAX_TRANSITIONS {
                                return Err(unsupported(format!(
                                    "the broadcast `{}`: too many sender/receiver combinations",
                                    net.channel(c).name
                                )));
                            }
                        }
                        for (parts, absent) in combos {
                            self.transitions.push(Transition {
                                parts,
                                channel: Some(c),
                                absent,
                            });
                        }
                    } else {
                        for q in others {
                            for r in receivers(q) {
                                self.transitions.push(Transition {
                                    parts: vec![i, r],
                                    channel: Some(c),
                                    absent: Vec::new(),
                                });
                            }
                        }
                    }
                }
            }
            if self.transitions.len() > MAX_TRANSITIONS {
                return Err(unsupported(
                    "a network with more than 20,000 action transitions",
                ));
            }
        }
        Ok(())
    }

    // ------------------------------------------------------------- rendering

    /// `e` itself when short, else the name of a `DEFINE` for it: every
    /// text of an environment is over the current state, so a name can
    /// stand for it anywhere. Keeps inlined functions and table look-ups
    /// from copying their arguments into every branch.
    fn share(&self, e: String) -> String {
        if e.len() <= SHARE_ABOVE {
            return e;
        }
        let mut shared = self.shared.borrow_mut();
        let (texts, index) = &mut *shared;
        let k = *index.entry(e).or_insert_with_key(|e| {
            texts.push(e.clone());
            texts.len() - 1
        });
        format!("d_{k}")
    }

    fn env_for(&self, base: &Env, u: &Unrolled) -> Env {
        let mut env = base.clone();
        env.frame = u.frame.clone();
        env
    }

    fn int(&self, e: &Expr, env: &Env) -> Result<Valued, ExportError> {
        if is_predicate(e) {
            let (b, f) = self.boolean(e, env)?;
            return Ok((case(&b, "1", "0"), f));
        }
        let net = self.net;
        Ok(match e {
            Expr::Const(v) => (num(*v), FALSE.into()),
            Expr::Var(v) => (env.vars[v.index()].clone(), FALSE.into()),
            Expr::Local(l) => match env.frame.get(l.index()).cloned().flatten() {
                Some(v) => (v, FALSE.into()),
                // Frames start at 0 (`semantics`).
                None => ("0".into(), FALSE.into()),
            },
            Expr::Elem { array, index } => {
                let a = net.array(*array);
                let (i, fi) = self.int(index, env)?;
                let i = self.share(i);
                let mut value = "0".to_string();
                for k in (0..a.len).rev() {
                    let v = &env.vars[(a.first.0 + k) as usize];
                    value = if k + 1 == a.len {
                        v.clone()
                    } else {
                        case(&compare(&i, "=", &k.to_string()), v, &value)
                    };
                }
                let out = match index.as_ref() {
                    Expr::Const(k) if (0..a.len as i64).contains(k) => FALSE.to_string(),
                    _ => or(
                        &compare(&i, "<", "0"),
                        &compare(&i, ">=", &a.len.to_string()),
                    ),
                };
                (value, or(&fi, &out))
            }
            Expr::Table { table, index } => {
                let t = net.table(*table);
                let (i, fi) = self.int(index, env)?;
                let i = self.share(i);
                let mut value = num(*t.values.last().unwrap_or(&0));
                for (k, v) in t.values.iter().enumerate().rev().skip(1) {
                    value = case(&compare(&i, "=", &k.to_string()), &num(*v), &value);
                }
                let out = match index.as_ref() {
                    Expr::Const(k) if (0..t.values.len() as i64).contains(k) => FALSE.to_string(),
                    _ => or(
                        &compare(&i, "<", "0"),
                        &compare(&i, ">=", &t.values.len().to_string()),
                    ),
                };
                (value, or(&fi, &out))
            }
            Expr::Unary(UnOp::Neg, a) => {
                let (a, f) = self.int(a, env)?;
                (format!("(-{a})"), f)
            }
            Expr::Binary(op, a, b) if op.is_arithmetic() => {
                let (a, fa) = self.int(a, env)?;
                let (b, fb) = self.int(b, env)?;
                let f = or(&fa, &fb);
                match op {
                    BinOp::Div | BinOp::Rem => {
                        // NuSMV 2.5 folds `x / 0` on branches that are never
                        // taken and aborts, so only constant divisors are
                        // written; truncation toward zero comes from the
                        // quotient of absolute values (whatever NuSMV's
                        // convention for negative operands).
                        let Ok(d) = b.trim_matches(|c| c == '(' || c == ')').parse::<i64>() else {
                            return Err(unsupported(
                                "a division or remainder by a non-constant (NuSMV 2.5 aborts on \
                                 `x / 0` even on branches never taken)",
                            ));
                        };
                        if d == 0 {
                            return Ok(("0".into(), TRUE.into()));
                        }
                        let a = self.share(a);
                        let abs = |x: &str| case(&format!("{x} >= 0"), x, &format!("(-{x})"));
                        let q = format!("({} / {})", abs(&a), d.unsigned_abs());
                        let quotient =
                            case(&format!("({a} >= 0) = ({d} > 0)"), &q, &format!("(-{q})"));
                        let value = if *op == BinOp::Div {
                            quotient
                        } else {
                            format!("({a} - ({} * {quotient}))", num(d))
                        };
                        (value, f)
                    }
                    _ => match (literal(&a), literal(&b)) {
                        (Some(x), Some(y)) => match crate::model::apply_binop(*op, x, y) {
                            Ok(v) => (num(v), f),
                            Err(_) => (format!("({a} {} {b})", op.symbol()), f),
                        },
                        _ => (format!("({a} {} {b})", op.symbol()), f),
                    },
                }
            }
            Expr::Cond(c, a, b) => {
                let (c, fc) = self.boolean(c, env)?;
                let (a, fa) = self.int(a, env)?;
                let (b, fb) = self.int(b, env)?;
                let f = or(&fc, &or(&and(&c, &fa), &and(&not(&c), &fb)));
                (case(&c, &a, &b), f)
            }
            Expr::Builtin(func, args) => {
                let (a, fa) = self.int(&args[0], env)?;
                match func {
                    Builtin::Abs => (case(&format!("{a} >= 0"), &a, &format!("(-{a})")), fa),
                    Builtin::Min | Builtin::Max => {
                        let (b, fb) = self.int(&args[1], env)?;
                        let op = if *func == Builtin::Min { "<=" } else { ">=" };
                        (case(&format!("{a} {op} {b}"), &a, &b), or(&fa, &fb))
                    }
                }
            }
            Expr::Call { function, args } => {
                let mut fault = FALSE.to_string();
                let callee = self.call(*function, args, env, TRUE, &mut fault)?;
                (callee.result, fault)
            }
            Expr::Binary(op, ..) if op.is_bitwise() => {
                return Err(unsupported(format!(
                    "the bitwise operator `{}` (NuSMV's integers have no bitwise operations)",
                    op.symbol()
                )))
            }
            Expr::Unary(UnOp::BitNot, _) => {
                return Err(unsupported(
                    "the bitwise operator `~` (NuSMV's integers have no bitwise operations)",
                ))
            }
            _ => return Err(unsupported("an expression SMV cannot write")),
        })
    }

    fn boolean(&self, e: &Expr, env: &Env) -> Result<Valued, ExportError> {
        Ok(match e {
            Expr::Const(v) => (
                (if *v != 0 { TRUE } else { FALSE }).to_string(),
                FALSE.into(),
            ),
            Expr::At { process, location } => (
                compare(
                    &env.locs[process.index()],
                    "=",
                    &location.index().to_string(),
                ),
                FALSE.into(),
            ),
            Expr::ClockCmp { clock, op, bound } => {
                let (b, f) = self.int(bound, env)?;
                (compare(&env.clocks[clock.index()], cmp_symbol(*op), &b), f)
            }
            Expr::Unary(UnOp::Not, a) => {
                let (a, f) = self.boolean(a, env)?;
                (not(&a), f)
            }
            Expr::Binary(op, a, b) if op.is_comparison() => {
                let (a, fa) = self.int(a, env)?;
                let (b, fb) = self.int(b, env)?;
                (compare(&a, cmp_symbol(*op), &b), or(&fa, &fb))
            }
            Expr::Binary(op, a, b) if op.is_logical() => {
                let (a, fa) = self.boolean(a, env)?;
                let (b, fb) = self.boolean(b, env)?;
                // Short-circuit: the right operand is evaluated only when needed.
                let (value, needed) = match op {
                    BinOp::And => (and(&a, &b), a.clone()),
                    BinOp::Or => (or(&a, &b), not(&a)),
                    _ => (format!("({a} -> {b})"), a.clone()),
                };
                (value, or(&fa, &and(&needed, &fb)))
            }
            Expr::Cond(c, a, b) => {
                let (c, fc) = self.boolean(c, env)?;
                let (a, fa) = self.boolean(a, env)?;
                let (b, fb) = self.boolean(b, env)?;
                let f = or(&fc, &or(&and(&c, &fa), &and(&not(&c), &fb)));
                (case(&c, &a, &b), f)
            }
            e => {
                let (v, f) = self.int(e, env)?;
                (format!("({v} != 0)"), f)
            }
        })
    }

    /// Runs the statement `s` on `env` under `path`, adding to `fault` the
    /// condition under which it faults.
    fn exec_one(
        &self,
        s: &Stmt,
        env: &mut Env,
        path: &str,
        fault: &mut String,
    ) -> Result<(), ExportError> {
        let net = self.net;
        {
            match s {
                Stmt::Assign { target, value } => {
                    let (v, fv) = self.int(value, env)?;
                    match target {
                        LValue::Var(x) => {
                            let var = net.var(*x);
                            let out = or(
                                &compare(&v, "<", &num(var.lo)),
                                &compare(&v, ">", &num(var.hi)),
                            );
                            *fault = or(fault, &and(path, &or(&fv, &out)));
                            env.vars[x.index()] = v;
                        }
                        LValue::Elem { array, index } => {
                            let a = net.array(*array);
                            let (i, fi) = self.int(index, env)?;
                            let i = self.share(i);
                            let mut bad = or(
                                &compare(&i, "<", "0"),
                                &compare(&i, ">=", &a.len.to_string()),
                            );
                            for k in 0..a.len {
                                let var = net.var(crate::model::VarId(a.first.0 + k));
                                bad = or(
                                    &bad,
                                    &format!(
                                        "({i} = {k} & ({v} < {} | {v} > {}))",
                                        num(var.lo),
                                        num(var.hi)
                                    ),
                                );
                            }
                            *fault = or(fault, &and(path, &or(&or(&fv, &fi), &bad)));
                            for k in 0..a.len {
                                let slot = (a.first.0 + k) as usize;
                                env.vars[slot] =
                                    case(&compare(&i, "=", &k.to_string()), &v, &env.vars[slot]);
                            }
                        }
                        LValue::Local(l) => {
                            *fault = or(fault, &and(path, &fv));
                            if env.frame.len() <= l.index() {
                                env.frame.resize(l.index() + 1, None);
                            }
                            env.frame[l.index()] = Some(v);
                        }
                    }
                }
                Stmt::Reset { clock, value } => {
                    let (v, fv) = self.int(value, env)?;
                    *fault = or(fault, &and(path, &or(&fv, &compare(&v, "<", "0"))));
                    let cap = self.caps[clock.index()];
                    env.clocks[clock.index()] =
                        case(&compare(&v, ">", &cap.to_string()), &cap.to_string(), &v);
                }
                Stmt::CopyClock {
                    clock,
                    source,
                    offset,
                } => {
                    let (d, fd) = self.int(offset, env)?;
                    *fault = or(fault, &and(path, &or(&fd, &compare(&d, "<", "0"))));
                    let v = format!("({} + {d})", env.clocks[source.index()]);
                    let cap = self.caps[clock.index()];
                    env.clocks[clock.index()] = case(&format!("{v} > {cap}"), &cap.to_string(), &v);
                }
                Stmt::If {
                    cond,
                    then,
                    otherwise,
                } => {
                    let (c, fc) = self.boolean(cond, env)?;
                    *fault = or(fault, &and(path, &fc));
                    let mut te = env.clone();
                    self.exec(then, &mut te, &and(path, &c), fault)?;
                    let mut oe = env.clone();
                    self.exec(otherwise, &mut oe, &and(path, &not(&c)), fault)?;
                    *env = Env::merge(&c, &te, &oe);
                }
                Stmt::For {
                    local,
                    lo,
                    hi,
                    body,
                } => {
                    for v in *lo..=*hi {
                        if env.frame.len() <= local.index() {
                            env.frame.resize(local.index() + 1, None);
                        }
                        env.frame[local.index()] = Some(num(v));
                        self.exec(body, env, path, fault)?;
                    }
                }
                Stmt::While { .. } => {
                    return Err(unsupported(
                        "a `while` loop (NuSMV's next-state expressions cannot iterate)",
                    ))
                }
                Stmt::Call { function, args } => {
                    let callee = self.call(*function, args, env, path, fault)?;
                    env.vars = callee.vars;
                    env.clocks = callee.clocks;
                }
                Stmt::Return(value) => {
                    if let Some(value) = value {
                        let (v, fv) = self.int(value, env)?;
                        *fault = or(fault, &and(path, &fv));
                        env.result = v;
                    }
                    env.done = TRUE.to_string();
                }
            }
        }
        Ok(())
    }

    /// Runs `stmts` on `env` under `path`: a statement after a `return`
    /// that may have run acts only where it has not (it is run on a copy
    /// and merged), and none runs after one that has.
    fn exec(
        &self,
        stmts: &[Stmt],
        env: &mut Env,
        path: &str,
        fault: &mut String,
    ) -> Result<(), ExportError> {
        for s in stmts {
            match env.done.as_str() {
                TRUE => break,
                FALSE => self.exec_one(s, env, path, fault)?,
                _ => {
                    let done = env.done.clone();
                    let mut after = env.clone();
                    self.exec_one(s, &mut after, &and(path, &not(&done)), fault)?;
                    *env = Env::merge(&done, env, &after);
                }
            }
        }
        Ok(())
    }

    /// Runs a call of `function` (inlined) from `env` under `path`: the
    /// arguments evaluated left to right, the locals 0, as in the
    /// semantics. The environment after the body, whose `result` is the
    /// call's value; ending without `return` in a function with a result
    /// is a fault.
    fn call(
        &self,
        function: FunctionId,
        args: &[Expr],
        env: &Env,
        path: &str,
        fault: &mut String,
    ) -> Result<Env, ExportError> {
        let f = self.net.function(function);
        let mut frame = Vec::with_capacity(f.frame.max(args.len()));
        for a in args {
            let (v, fv) = self.int(a, env)?;
            *fault = or(fault, &and(path, &fv));
            frame.push(Some(self.share(v)));
        }
        frame.resize(f.frame.max(args.len()), Some("0".to_string()));
        let mut callee = env.clone();
        callee.frame = frame;
        callee.done = FALSE.to_string();
        callee.result = "0".to_string();
        self.exec(&f.body, &mut callee, path, fault)?;
        if f.returns.is_some() {
            *fault = or(fault, &and(path, &not(&callee.done)));
        }
        Ok(callee)
    }

    /// `l = loc -> invariant` for every location with an invariant, over `env`.
    fn invariants(&self, env: &Env, fixed: &[(ProcessId, usize)]) -> Result<String, ExportError> {
        let mut out = TRUE.to_string();
        for p in self.net.process_ids() {
            let proc = self.net.process(p);
            let at = fixed.iter().find(|(q, _)| *q == p).map(|&(_, l)| l);
            for (li, l) in proc.locations.iter().enumerate() {
                let Some(inv) = &l.invariant else { continue };
                if at.is_some_and(|a| a != li) {
                    continue;
                }
                let (v, f) = self.boolean(inv, env)?;
                if f != FALSE {
                    return Err(unsupported(format!(
                        "the invariant of {}.{}: it may fault (division, index)",
                        proc.name, l.name
                    )));
                }
                out = and(
                    &out,
                    &if at.is_some() {
                        v
                    } else {
                        format!("(({} = {li}) -> {v})", env.locs[p.index()])
                    },
                );
            }
        }
        Ok(out)
    }

    fn any_at(&self, env: &Env, kind: LocationKind) -> String {
        let mut out = FALSE.to_string();
        for p in self.net.process_ids() {
            for (li, l) in self.net.process(p).locations.iter().enumerate() {
                if l.kind == kind {
                    out = or(&out, &format!("({} = {li})", env.locs[p.index()]));
                }
            }
        }
        out
    }

    /// Guard of an unrolled edge at its source, with its fault condition.
    fn ready(&self, u: &Unrolled, env: &Env) -> Result<(String, String), ExportError> {
        let e = &self.net.process(u.process).edges[u.edge.index()];
        let uenv = self.env_for(env, u);
        let (g, f) = self.boolean(&e.guard, &uenv)?;
        let at = format!("({} = {})", env.locs[u.process.index()], e.source.index());
        Ok((and(&at, &g), and(&at, &f)))
    }

    /// For transition `t` over `env`: (before invariants, update fault,
    /// enabled, the environment after).
    fn transition(
        &self,
        t: &Transition,
        env: &Env,
    ) -> Result<(String, String, String, Env), ExportError> {
        let net = self.net;
        let mut pre = TRUE.to_string();
        for &i in &t.parts {
            pre = and(&pre, &self.ready(&self.unrolled[i], env)?.0);
        }
        let committed = self.any_at(env, LocationKind::Committed);
        if committed != FALSE {
            let mut part_committed = FALSE.to_string();
            for &i in &t.parts {
                let p = self.unrolled[i].process;
                for (li, l) in net.process(p).locations.iter().enumerate() {
                    if l.kind == LocationKind::Committed {
                        part_committed = or(
                            &part_committed,
                            &format!("({} = {li})", env.locs[p.index()]),
                        );
                    }
                }
            }
            pre = and(&pre, &format!("(!{committed} | {part_committed})"));
        }
        if let Some(c) = t.channel {
            for &q in &t.absent {
                for u in self
                    .unrolled
                    .iter()
                    .filter(|u| u.process == q && u.sync == Some((c, Direction::Receive)))
                {
                    pre = and(&pre, &not(&self.ready(u, env)?.0));
                }
            }
        }
        let mut after = env.clone();
        let mut fault = FALSE.to_string();
        let mut fixed = Vec::new();
        for &i in &t.parts {
            let u = &self.unrolled[i];
            let e = &net.process(u.process).edges[u.edge.index()];
            after.frame = u.frame.clone();
            self.exec(&e.update, &mut after, TRUE, &mut fault)?;
            fixed.push((u.process, e.target.index()));
        }
        for &(p, l) in &fixed {
            after.locs[p.index()] = l.to_string();
        }
        let inv = self.invariants(&after, &fixed)?;
        let enabled = and(&and(&pre, &not(&fault)), &inv);
        Ok((pre, fault, enabled, after))
    }

    /// Whether time may pass and the tick is enabled, over `env` (whose
    /// enabled action transitions are `enabled`).
    fn tick(&self, env: &Env, next: &Env, enabled: &[String]) -> Result<String, ExportError> {
        let mut out = and(
            &not(&self.any_at(env, LocationKind::Committed)),
            &not(&self.any_at(env, LocationKind::Urgent)),
        );
        for (t, en) in self.transitions.iter().zip(enabled) {
            if t.channel.is_some_and(|c| self.net.channel(c).kind.urgent) {
                out = and(&out, &not(en));
            }
        }
        Ok(and(&out, &self.invariants(next, &[])?))
    }

    fn render(&self, queries: &[&str], formulas: &[Formula]) -> Result<String, ExportError> {
        let net = self.net;
        let env = self.base_env();
        let mut out = String::new();
        let _ = writeln!(out, "-- Written by clocksmith: the same discrete-time semantics (see docs/tchecker-nusmv.md).");
        let _ = writeln!(out, "MODULE main");
        let _ = writeln!(out, "VAR");
        let _ = writeln!(out, "  err : boolean; -- a model error happened");
        // NuSMV orders its BDD variables as declared: the order of
        // clocksmith's own engine keeps each process's location next to
        // its clocks and the variables it shares (Fischer N = 10 checks an
        // order of magnitude faster than with all locations first).
        for slot in slot_order(net, &OrderHint::default()) {
            match slot {
                SlotKind::Location(p) => {
                    let proc = net.process(p);
                    let names: Vec<String> = proc
                        .locations
                        .iter()
                        .enumerate()
                        .map(|(k, l)| format!("{k} = {}", l.name))
                        .collect();
                    let _ = writeln!(
                        out,
                        "  l_{} : 0..{}; -- locations of {}: {}",
                        p.index(),
                        proc.locations.len() - 1,
                        proc.name,
                        names.join(", ")
                    );
                }
                SlotKind::Var(v) => {
                    let var = net.var(v);
                    let _ = writeln!(
                        out,
                        "  v_{} : {}..{}; -- {}",
                        v.index(),
                        var.lo,
                        var.hi,
                        var.name
                    );
                }
                SlotKind::Clock(c) => {
                    let _ = writeln!(
                        out,
                        "  c_{} : 0..{}; -- clock {}, capped",
                        c.index(),
                        self.caps[c.index()],
                        net.clock(c).name
                    );
                }
            }
        }
        let mut steps = vec![
            "tick".to_string(),
            "fault".to_string(),
            "stutter".to_string(),
        ];
        let groups = self.groups();
        steps.extend((0..groups.len()).map(|g| format!("m{g}")));
        let _ = writeln!(out, "IVAR\n  step : {{{}}};", steps.join(", "));
        for (g, members) in groups.iter().enumerate() {
            let names: Vec<&str> = self
                .participants(&self.transitions[members[0]])
                .into_iter()
                .map(|p| net.process(p).name.as_str())
                .collect();
            let ts: Vec<String> = members.iter().map(|t| format!("t{t}")).collect();
            let _ = writeln!(
                out,
                "  -- m{g}: {} moves ({})",
                names.join(" with "),
                ts.join(", ")
            );
        }

        let mut init = vec!["!err".to_string()];
        for (i, p) in net.processes().iter().enumerate() {
            // Several initial locations: several initial states, and a
            // `SPEC` holds when it holds in all of them, as in clocksmith.
            let at: Vec<String> = p
                .initial
                .iter()
                .map(|l| format!("l_{i} = {}", l.index()))
                .collect();
            init.push(format!("({})", at.join(" | ")));
        }
        for (i, v) in net.vars().iter().enumerate() {
            // A parameter takes every value of its declared range initially:
            // NuSMV's verdicts, like clocksmith's, are over all of them.
            if !net.is_parameter(VarId(i as u32)) {
                init.push(format!("v_{i} = {}", num(v.init)));
            }
        }
        for i in 0..net.clocks().len() {
            init.push(format!("c_{i} = 0"));
        }
        let _ = writeln!(out, "INIT\n  {};", init.join(" & "));

        let _ = writeln!(out, "DEFINE");
        let mut guard_fault = FALSE.to_string();
        for u in &self.unrolled {
            guard_fault = or(&guard_fault, &self.ready(u, &env)?.1);
        }
        let mut flt = FALSE.to_string();
        let mut enabled = Vec::new();
        let mut afters = Vec::new();
        for (k, t) in self.transitions.iter().enumerate() {
            let (pre, fault, en, after) = self.transition(t, &env)?;
            if fault != FALSE {
                let _ = writeln!(out, "  pre_t{k} := {pre};");
                let _ = writeln!(out, "  flt_t{k} := {fault};");
                flt = or(&flt, &format!("(pre_t{k} & flt_t{k})"));
            }
            let _ = writeln!(out, "  en_t{k} := !err & !fault_now & {en};");
            enabled.push(format!("en_t{k}"));
            afters.push(after);
        }
        let fault_now = or(&guard_fault, &flt);
        let _ = writeln!(out, "  fault_now := {};", and("!err", &fault_now));
        let tick = self.tick(&env, &self.shifted_env(1), &enabled)?;
        let _ = writeln!(out, "  tick_en := !err & !fault_now & {tick};");
        let any = enabled.iter().fold(FALSE.to_string(), |a, e| or(&a, e));
        let _ = writeln!(out, "  no_succ := !fault_now & !tick_en & !{any};");
        if formulas.iter().any(uses_deadlock) {
            let _ = writeln!(out, "  dl := {};", self.deadlock()?);
        }

        let unchanged = |skip_locs: &[usize], vars: bool, clocks: bool| {
            let mut v = Vec::new();
            for i in 0..net.processes().len() {
                if !skip_locs.contains(&i) {
                    v.push(format!("next(l_{i}) = l_{i}"));
                }
            }
            if vars {
                v.extend((0..net.vars().len()).map(|i| format!("next(v_{i}) = v_{i}")));
            }
            if clocks {
                v.extend((0..net.clocks().len()).map(|i| format!("next(c_{i}) = c_{i}")));
            }
            v
        };
        let _ = writeln!(out, "TRANS");
        let mut clauses = Vec::new();
        for (g, members) in groups.iter().enumerate() {
            clauses.push(format!("(step = m{g} -> ({}))", moves(members, &afters)));
        }
        let mut body = vec!["tick_en".to_string(), "!next(err)".to_string()];
        body.extend(unchanged(&[], true, false));
        for (i, c) in self.shifted_env(1).clocks.iter().enumerate() {
            body.push(format!("next(c_{i}) = {c}"));
        }
        clauses.push(format!("(step = tick -> ({}))", body.join(" & ")));
        let mut body = vec!["fault_now".to_string(), "next(err)".to_string()];
        body.extend(unchanged(&[], true, true));
        clauses.push(format!("(step = fault -> ({}))", body.join(" & ")));
        let mut body = vec!["no_succ".to_string(), "next(err) = err".to_string()];
        body.extend(unchanged(&[], true, true));
        clauses.push(format!("(step = stutter -> ({}))", body.join(" & ")));
        let _ = writeln!(out, "  {};", clauses.join("\n  & "));

        for (q, f) in queries.iter().zip(formulas) {
            let _ = writeln!(out, "-- {q}");
            let _ = writeln!(out, "SPEC {};", self.ctl(f, &env)?);
        }
        let _ = writeln!(
            out,
            "-- no model error is reachable (false where clocksmith reports one)"
        );
        let _ = writeln!(out, "SPEC AG !err;");
        let shared = self.shared.borrow();
        if !shared.0.is_empty() {
            let _ = writeln!(out, "-- expressions used several times");
            let _ = writeln!(out, "DEFINE");
            for (k, e) in shared.0.iter().enumerate() {
                let _ = writeln!(out, "  d_{k} := {e};");
            }
        }
        Ok(out)
    }

    /// The processes taking part in `t`, ascending.
    fn participants(&self, t: &Transition) -> Vec<ProcessId> {
        let mut ps: Vec<ProcessId> = t.parts.iter().map(|&i| self.unrolled[i].process).collect();
        ps.sort();
        ps.dedup();
        ps
    }

    /// The transitions grouped by the processes taking part, groups in
    /// the order of their first transition. One input value per group
    /// rather than per transition: NuSMV's transition relation then has
    /// one conjunct per group, the alternatives of a process sharing what
    /// they leave unchanged, as one writes a process by hand (about twice
    /// as fast on Fischer's protocol).
    fn groups(&self) -> Vec<Vec<usize>> {
        let mut keys: Vec<Vec<ProcessId>> = Vec::new();
        let mut groups: Vec<Vec<usize>> = Vec::new();
        for (k, t) in self.transitions.iter().enumerate() {
            let key = self.participants(t);
            match keys.iter().position(|q| *q == key) {
                Some(g) => groups[g].push(k),
                None => {
                    keys.push(key);
                    groups.push(vec![k]);
                }
            }
        }
        groups
    }

    /// `deadlock`: along the chain of ticks (at most the largest cap long),
    /// no action transition is ever enabled.
    fn deadlock(&self) -> Result<String, ExportError> {
        let k_max = self.caps.iter().copied().max().unwrap_or(0);
        let mut out = TRUE.to_string();
        let mut reach = TRUE.to_string();
        for k in 0..=k_max {
            let env = self.shifted_env(k);
            let mut enabled = Vec::new();
            for t in &self.transitions {
                enabled.push(self.transition(t, &env)?.2);
            }
            let any = enabled.iter().fold(FALSE.to_string(), |a, e| or(&a, e));
            out = and(&out, &format!("({reach} -> !{any})"));
            let tick = self.tick(&env, &self.shifted_env(k + 1), &enabled)?;
            reach = and(&reach, &format!("({tick})"));
        }
        Ok(out)
    }

    fn ctl(&self, f: &Formula, env: &Env) -> Result<String, ExportError> {
        let un = |op: &str, a: &Formula| -> Result<String, ExportError> {
            Ok(format!("{op} ({})", self.ctl(a, env)?))
        };
        Ok(match f {
            Formula::Atom(e) => self.boolean(e, env)?.0,
            Formula::Deadlock => "dl".into(),
            Formula::Not(a) => format!("!({})", self.ctl(a, env)?),
            Formula::And(a, b) => format!("(({}) & ({}))", self.ctl(a, env)?, self.ctl(b, env)?),
            Formula::Or(a, b) => format!("(({}) | ({}))", self.ctl(a, env)?, self.ctl(b, env)?),
            Formula::Imply(a, b) => format!("(({}) -> ({}))", self.ctl(a, env)?, self.ctl(b, env)?),
            Formula::Ex(a) => un("EX", a)?,
            Formula::Ax(a) => un("AX", a)?,
            Formula::Ef(a) => un("EF", a)?,
            Formula::Af(a) => un("AF", a)?,
            Formula::Eg(a) => un("EG", a)?,
            Formula::Ag(a) => un("AG", a)?,
            Formula::Eu(a, b) => format!("E [ ({}) U ({}) ]", self.ctl(a, env)?, self.ctl(b, env)?),
            Formula::Au(a, b) => format!("A [ ({}) U ({}) ]", self.ctl(a, env)?, self.ctl(b, env)?),
            Formula::LeadsTo(a, b) => {
                format!("AG (({}) -> AF ({}))", self.ctl(a, env)?, self.ctl(b, env)?)
            }
        })
    }
}

/// The successors of a group of transitions: `!next(err)`, the next
/// values all of `members` agree on, and the disjunction over the members
/// of `en_t<k>` with the next values that differ.
fn moves(members: &[usize], afters: &[Env]) -> String {
    let nexts = |t: usize| -> Vec<String> {
        let a = &afters[t];
        let locs = a
            .locs
            .iter()
            .enumerate()
            .map(|(i, l)| format!("next(l_{i}) = {l}"));
        let vars = a
            .vars
            .iter()
            .enumerate()
            .map(|(i, v)| format!("next(v_{i}) = {v}"));
        let clocks = a
            .clocks
            .iter()
            .enumerate()
            .map(|(i, c)| format!("next(c_{i}) = {c}"));
        locs.chain(vars).chain(clocks).collect()
    };
    let all: Vec<Vec<String>> = members.iter().map(|&t| nexts(t)).collect();
    let same = |i: usize| all.iter().all(|n| n[i] == all[0][i]);
    let width = all[0].len();
    let mut body = vec!["!next(err)".to_string()];
    body.extend((0..width).filter(|&i| same(i)).map(|i| all[0][i].clone()));
    let alternatives: Vec<String> = members
        .iter()
        .zip(&all)
        .map(|(t, n)| {
            let mut alt = vec![format!("en_t{t}")];
            alt.extend((0..width).filter(|&i| !same(i)).map(|i| n[i].clone()));
            format!("({})", alt.join(" & "))
        })
        .collect();
    body.push(if alternatives.len() == 1 {
        alternatives[0].clone()
    } else {
        format!("({})", alternatives.join("\n      | "))
    });
    body.join(" & ")
}

fn uses_deadlock(f: &Formula) -> bool {
    matches!(f, Formula::Deadlock) || f.children().into_iter().any(uses_deadlock)
}

/// The value of a channel index made of constants and select values.
fn fold(e: &Expr, values: &[i64], edge: &crate::model::Edge) -> Option<i64> {
    match e {
        Expr::Const(v) => Some(*v),
        Expr::Local(l) => edge
            .selects
            .iter()
            .zip(values)
            .find(|(s, _)| s.local == *l)
            .map(|(_, v)| *v),
        Expr::Unary(UnOp::Neg, a) => fold(a, values, edge)?.checked_neg(),
        Expr::Binary(op, a, b) => {
            crate::model::apply_binop(*op, fold(a, values, edge)?, fold(b, values, edge)?).ok()
        }
        _ => None,
    }
}

fn next_values(values: &mut [i64], edge: &crate::model::Edge) -> bool {
    for (v, s) in values.iter_mut().zip(&edge.selects).rev() {
        if *v < s.hi {
            *v += 1;
            return true;
        }
        *v = s.lo;
    }
    false
}
