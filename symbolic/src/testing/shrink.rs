//! The shrinker: greedy reduction of a failing case.
//!
//! Each round tries the edits of [`candidates`], biggest cuts first
//! (dropping queries, processes, edges, locations, declarations), then
//! simplifications (clearing guards, syncs and updates, replacing a
//! subexpression or subformula by one of its parts or a constant). The first
//! edit after which the engines still disagree in the same way is kept, and
//! the next round starts. Edits the builder rejects (a name no longer
//! declared, a type that no longer fits) are simply skipped, so the edits
//! need not know the type rules.

use super::compare::{run_case, CaseError, Disagreement, Engine};
use super::{Case, DeclDesc, NetDesc};
use crate::model::LocationKind;
use crate::syntax::ast::{AssignOp, Expr, Query, Stmt};

/// The most candidate cases a shrink tries before giving up on smaller.
const MAX_ATTEMPTS: usize = 5_000;

/// A shrunk case.
#[derive(Clone, Debug)]
pub struct Shrunk {
    /// The smallest case found that still disagrees.
    pub case: Case,
    /// Its disagreement (of the same kind as the original's).
    pub disagreement: Disagreement,
    /// Edits kept.
    pub steps: usize,
    /// Candidate cases tried.
    pub attempts: usize,
}

/// Shrinks `case`, on which `engines` disagree as `original` says, while
/// they keep disagreeing in the same way ([`Disagreement::same_kind`]).
pub fn shrink(case: &Case, engines: &[Engine], original: &Disagreement) -> Shrunk {
    let mut last = original.clone();
    let (case, steps, attempts) = shrink_by(case, |c| match run_case(c, engines) {
        Err(CaseError::Disagreement(d)) if d.same_kind(original) => {
            last = d;
            true
        }
        _ => false,
    });
    // `last` belongs to the last candidate that failed, which is the one kept.
    Shrunk {
        case,
        disagreement: last,
        steps,
        attempts,
    }
}

/// The size a shrink must decrease: the printed length, then the text
/// itself (so that same-length edits cannot cycle).
fn measure(case: &Case) -> (usize, String) {
    let text = case.to_string();
    (text.len(), text)
}

/// Greedy shrinking of `case` while `fails` holds; returns the smallest
/// case found, the edits kept and the candidates tried. Only candidates
/// strictly smaller (by printed size) are tried, so it terminates.
pub(crate) fn shrink_by(case: &Case, mut fails: impl FnMut(&Case) -> bool) -> (Case, usize, usize) {
    let mut best = case.clone();
    let mut size = measure(&best);
    let (mut steps, mut attempts) = (0, 0);
    'round: while attempts < MAX_ATTEMPTS {
        for candidate in candidates(&best) {
            let m = measure(&candidate);
            if m >= size {
                continue;
            }
            if attempts >= MAX_ATTEMPTS {
                break 'round;
            }
            attempts += 1;
            if fails(&candidate) {
                best = candidate;
                size = m;
                steps += 1;
                continue 'round;
            }
        }
        break;
    }
    (best, steps, attempts)
}

/// Every single-edit simplification of `case`, biggest cuts first.
pub(crate) fn candidates(case: &Case) -> Vec<Case> {
    let mut out = Vec::new();
    let with_queries = |qs: Vec<Query>| Case {
        queries: qs,
        ..case.clone()
    };
    let with_net = |net: NetDesc| Case {
        net,
        ..case.clone()
    };
    let n = &case.net;

    // Queries: keep one, drop one.
    if case.queries.len() > 1 {
        for q in &case.queries {
            out.push(with_queries(vec![q.clone()]));
        }
    }
    for i in 0..case.queries.len() {
        let mut qs = case.queries.clone();
        qs.remove(i);
        out.push(with_queries(qs));
    }
    // Processes, and templates with their processes.
    if n.system.len() > 1 {
        for i in 0..n.system.len() {
            let mut m = n.clone();
            m.system.remove(i);
            m.templates
                .retain(|t| m.system.iter().any(|s| s.template == t.name));
            out.push(with_net(m));
        }
    }
    // Template parameters (with the arguments of their instances).
    for (t, tpl) in n.templates.iter().enumerate() {
        for k in 0..tpl.params.len() {
            let mut m = n.clone();
            m.templates[t].params.remove(k);
            for i in m.system.iter_mut().filter(|i| i.template == tpl.name) {
                i.args.remove(k);
            }
            out.push(with_net(m));
        }
    }
    // Edges.
    for (t, tpl) in n.templates.iter().enumerate() {
        for e in 0..tpl.edges.len() {
            let mut m = n.clone();
            m.templates[t].edges.remove(e);
            out.push(with_net(m));
        }
    }
    // Locations (not the initial one), with the edges touching them.
    for (t, tpl) in n.templates.iter().enumerate() {
        for l in 1..tpl.locations.len() {
            let mut m = n.clone();
            let name = m.templates[t].locations.remove(l).name;
            m.templates[t]
                .edges
                .retain(|e| e.source != name && e.target != name);
            out.push(with_net(m));
            // Or merged into the initial location, its edges kept.
            let mut m = n.clone();
            let tpl = &mut m.templates[t];
            let name = tpl.locations.remove(l).name;
            let initial = tpl.locations[0].name.clone();
            for e in &mut tpl.edges {
                for end in [&mut e.source, &mut e.target] {
                    if *end == name {
                        *end = initial.clone();
                    }
                }
            }
            out.push(with_net(m));
        }
    }
    // Declarations.
    for i in 0..n.decls.len() {
        let mut m = n.clone();
        m.decls.remove(i);
        out.push(with_net(m));
    }
    for (t, tpl) in n.templates.iter().enumerate() {
        for i in 0..tpl.decls.len() {
            let mut m = n.clone();
            m.templates[t].decls.remove(i);
            out.push(with_net(m));
        }
    }
    // No priorities.
    if !n.channel_priorities.is_empty() {
        let mut m = n.clone();
        m.channel_priorities.clear();
        out.push(with_net(m));
    }
    if !n.process_priorities.is_empty() {
        let mut m = n.clone();
        m.process_priorities.clear();
        out.push(with_net(m));
    }
    // Locations: no invariant, no stopwatch, normal kind.
    for (t, tpl) in n.templates.iter().enumerate() {
        for (l, loc) in tpl.locations.iter().enumerate() {
            if loc.invariant.is_some() {
                let mut m = n.clone();
                m.templates[t].locations[l].invariant = None;
                out.push(with_net(m));
            }
            if !loc.stopped.is_empty() {
                let mut m = n.clone();
                m.templates[t].locations[l].stopped.clear();
                out.push(with_net(m));
            }
            if loc.kind != LocationKind::Normal {
                let mut m = n.clone();
                m.templates[t].locations[l].kind = LocationKind::Normal;
                out.push(with_net(m));
            }
        }
    }
    // Edges: drop guard, sync, selects, update; then each statement.
    for (t, tpl) in n.templates.iter().enumerate() {
        for (k, e) in tpl.edges.iter().enumerate() {
            let mut edit = |f: &dyn Fn(&mut super::EdgeDesc)| {
                let mut m = n.clone();
                f(&mut m.templates[t].edges[k]);
                out.push(with_net(m));
            };
            if e.guard.is_some() {
                edit(&|e| e.guard = None);
            }
            if e.sync.is_some() {
                edit(&|e| e.sync = None);
            }
            if !e.selects.is_empty() {
                edit(&|e| e.selects.clear());
            }
            if e.update.len() > 1 {
                edit(&|e| e.update.clear());
            }
            if e.source != e.target {
                let source = e.source.clone();
                edit(&move |e| e.target = source.clone());
            }
            for update in stmts_variants(&e.update) {
                edit(&move |e| e.update = update.clone());
            }
        }
    }
    // Declarations: smaller ranges, initial values, tables, function bodies.
    for (t, decls) in std::iter::once(&n.decls)
        .chain(n.templates.iter().map(|t| &t.decls))
        .enumerate()
    {
        for (i, d) in decls.iter().enumerate() {
            for v in decl_variants(d) {
                let mut m = n.clone();
                let slot = if t == 0 {
                    &mut m.decls[i]
                } else {
                    &mut m.templates[t - 1].decls[i]
                };
                *slot = v;
                out.push(with_net(m));
            }
        }
    }
    // Expressions: invariants, guards, channel indices.
    for (t, tpl) in n.templates.iter().enumerate() {
        for (l, loc) in tpl.locations.iter().enumerate() {
            if let Some(inv) = &loc.invariant {
                for v in expr_variants(inv) {
                    let mut m = n.clone();
                    m.templates[t].locations[l].invariant = Some(v);
                    out.push(with_net(m));
                }
            }
        }
        for (k, e) in tpl.edges.iter().enumerate() {
            if let Some(g) = &e.guard {
                for v in expr_variants(g) {
                    let mut m = n.clone();
                    m.templates[t].edges[k].guard = Some(v);
                    out.push(with_net(m));
                }
            }
            if let Some((Expr::Index(base, index), dir)) = &e.sync {
                for v in expr_variants(index) {
                    let mut m = n.clone();
                    m.templates[t].edges[k].sync = Some((base.as_ref().clone().index(v), *dir));
                    out.push(with_net(m));
                }
            }
        }
    }
    // Queries: a part, a constant, or a simpler atom.
    for (i, q) in case.queries.iter().enumerate() {
        for v in query_variants(q) {
            let mut qs = case.queries.clone();
            qs[i] = v;
            out.push(with_queries(qs));
        }
    }
    out
}

fn decl_variants(d: &DeclDesc) -> Vec<DeclDesc> {
    let mut out = Vec::new();
    match d {
        DeclDesc::Int { name, lo, hi, init } => {
            if *init != 0 && (*lo..=*hi).contains(&0) {
                out.push(DeclDesc::Int {
                    name: name.clone(),
                    lo: *lo,
                    hi: *hi,
                    init: 0,
                });
            }
            if lo < init {
                out.push(DeclDesc::Int {
                    name: name.clone(),
                    lo: lo + 1,
                    hi: *hi,
                    init: *init,
                });
            }
            if init < hi {
                out.push(DeclDesc::Int {
                    name: name.clone(),
                    lo: *lo,
                    hi: hi - 1,
                    init: *init,
                });
            }
        }
        DeclDesc::Table { name, values } if values.len() > 1 => {
            let mut v = values.clone();
            v.pop();
            out.push(DeclDesc::Table {
                name: name.clone(),
                values: v,
            });
        }
        DeclDesc::Function {
            name,
            params,
            returns,
            body,
        } => {
            for b in stmts_variants(body) {
                out.push(DeclDesc::Function {
                    name: name.clone(),
                    params: params.clone(),
                    returns: *returns,
                    body: b,
                });
            }
        }
        _ => {}
    }
    out
}

/// `e` with one node replaced by one of its operands or by a small
/// constant (of either type: ill-typed results are rejected later).
pub(crate) fn expr_variants(e: &Expr) -> Vec<Expr> {
    let mut out: Vec<Expr> = [
        Expr::Bool(true),
        Expr::Bool(false),
        Expr::Int(0),
        Expr::Int(1),
    ]
    .into_iter()
    .filter(|c| c != e)
    .collect();
    let bx = |e: Expr| Box::new(e);
    match e {
        // Quantifiers are not generated.
        Expr::Int(_) | Expr::Bool(_) | Expr::Name(_) | Expr::Quantified { .. } => {}
        Expr::Index(base, index) => {
            out.push(index.as_ref().clone());
            for v in expr_variants(index) {
                out.push(Expr::Index(base.clone(), bx(v)));
            }
        }
        Expr::Call(name, args) => {
            for (i, a) in args.iter().enumerate() {
                out.push(a.clone());
                for v in expr_variants(a) {
                    let mut args = args.clone();
                    args[i] = v;
                    out.push(Expr::Call(name.clone(), args));
                }
            }
        }
        Expr::Unary(op, a) => {
            out.push(a.as_ref().clone());
            for v in expr_variants(a) {
                out.push(Expr::Unary(*op, bx(v)));
            }
        }
        Expr::Binary(op, a, b) => {
            out.push(a.as_ref().clone());
            out.push(b.as_ref().clone());
            for v in expr_variants(a) {
                out.push(Expr::Binary(*op, bx(v), b.clone()));
            }
            for v in expr_variants(b) {
                out.push(Expr::Binary(*op, a.clone(), bx(v)));
            }
        }
        Expr::Cond(c, a, b) => {
            out.push(a.as_ref().clone());
            out.push(b.as_ref().clone());
            for v in expr_variants(c) {
                out.push(Expr::Cond(bx(v), a.clone(), b.clone()));
            }
            for v in expr_variants(a) {
                out.push(Expr::Cond(c.clone(), bx(v), b.clone()));
            }
            for v in expr_variants(b) {
                out.push(Expr::Cond(c.clone(), a.clone(), bx(v)));
            }
        }
    }
    out
}

/// `stmts` with one statement removed, replaced by its branches, or with
/// one expression in it simplified.
pub(crate) fn stmts_variants(stmts: &[Stmt]) -> Vec<Vec<Stmt>> {
    let mut out = Vec::new();
    let replace = |i: usize, with: Vec<Stmt>| {
        let mut v = stmts[..i].to_vec();
        v.extend(with);
        v.extend_from_slice(&stmts[i + 1..]);
        v
    };
    for i in 0..stmts.len() {
        out.push(replace(i, vec![]));
    }
    for (i, s) in stmts.iter().enumerate() {
        for v in stmt_variants(s) {
            out.push(replace(i, v));
        }
    }
    out
}

fn stmt_variants(s: &Stmt) -> Vec<Vec<Stmt>> {
    let mut out = Vec::new();
    match s {
        Stmt::Assign { target, op, value } => {
            if *op != AssignOp::Set {
                out.push(vec![Stmt::Assign {
                    target: target.clone(),
                    op: AssignOp::Set,
                    value: value.clone(),
                }]);
            }
            for v in expr_variants(value) {
                out.push(vec![Stmt::Assign {
                    target: target.clone(),
                    op: *op,
                    value: v,
                }]);
            }
        }
        Stmt::If {
            cond,
            then,
            otherwise,
        } => {
            out.push(then.clone());
            out.push(otherwise.clone());
            for c in expr_variants(cond) {
                out.push(vec![Stmt::If {
                    cond: c,
                    then: then.clone(),
                    otherwise: otherwise.clone(),
                }]);
            }
            for t in stmts_variants(then) {
                out.push(vec![Stmt::If {
                    cond: cond.clone(),
                    then: t,
                    otherwise: otherwise.clone(),
                }]);
            }
            for o in stmts_variants(otherwise) {
                out.push(vec![Stmt::If {
                    cond: cond.clone(),
                    then: then.clone(),
                    otherwise: o,
                }]);
            }
        }
        Stmt::Let { name, value } => {
            for v in expr_variants(value) {
                out.push(vec![Stmt::Let {
                    name: name.clone(),
                    value: v,
                }]);
            }
        }
        Stmt::For { name, lo, hi, body } => {
            for b in stmts_variants(body) {
                out.push(vec![Stmt::For {
                    name: name.clone(),
                    lo: lo.clone(),
                    hi: hi.clone(),
                    body: b,
                }]);
            }
        }
        Stmt::While {
            cond,
            body,
            do_while,
        } => {
            // The body once; a smaller body.
            out.push(body.clone());
            for b in stmts_variants(body) {
                out.push(vec![Stmt::While {
                    cond: cond.clone(),
                    body: b,
                    do_while: *do_while,
                }]);
            }
        }
        Stmt::Call(name, args) => {
            for (i, a) in args.iter().enumerate() {
                for v in expr_variants(a) {
                    let mut args = args.clone();
                    args[i] = v;
                    out.push(vec![Stmt::Call(name.clone(), args)]);
                }
            }
        }
        Stmt::Return(Some(e)) => {
            for v in expr_variants(e) {
                out.push(vec![Stmt::Return(Some(v))]);
            }
        }
        Stmt::Return(None) => {}
    }
    out
}

/// `q` with one subformula replaced by one of its operands, by `true` or
/// `false`, or (for an atom) by a simpler atom.
pub(crate) fn query_variants(q: &Query) -> Vec<Query> {
    let t = Query::Atom(Expr::Bool(true));
    let f = Query::Atom(Expr::Bool(false));
    let mut out: Vec<Query> = [t, f].into_iter().filter(|c| c != q).collect();
    let bx = |q: Query| Box::new(q);
    match q {
        Query::Deadlock => {}
        Query::Atom(e) => out.extend(expr_variants(e).into_iter().map(Query::Atom)),
        Query::Not(a)
        | Query::Ex(a)
        | Query::Ax(a)
        | Query::Ef(a)
        | Query::Af(a)
        | Query::Eg(a)
        | Query::Ag(a) => {
            out.push(a.as_ref().clone());
            let rebuild = |v: Query| match q {
                Query::Not(_) => Query::Not(bx(v)),
                Query::Ex(_) => Query::Ex(bx(v)),
                Query::Ax(_) => Query::Ax(bx(v)),
                Query::Ef(_) => Query::Ef(bx(v)),
                Query::Af(_) => Query::Af(bx(v)),
                Query::Eg(_) => Query::Eg(bx(v)),
                _ => Query::Ag(bx(v)),
            };
            out.extend(query_variants(a).into_iter().map(rebuild));
        }
        Query::And(a, b)
        | Query::Or(a, b)
        | Query::Imply(a, b)
        | Query::Eu(a, b)
        | Query::Au(a, b)
        | Query::LeadsTo(a, b) => {
            out.push(a.as_ref().clone());
            out.push(b.as_ref().clone());
            let rebuild = |x: Query, y: Query| match q {
                Query::And(..) => Query::And(bx(x), bx(y)),
                Query::Or(..) => Query::Or(bx(x), bx(y)),
                Query::Imply(..) => Query::Imply(bx(x), bx(y)),
                Query::Eu(..) => Query::Eu(bx(x), bx(y)),
                Query::Au(..) => Query::Au(bx(x), bx(y)),
                _ => Query::LeadsTo(bx(x), bx(y)),
            };
            for v in query_variants(a) {
                out.push(rebuild(v, b.as_ref().clone()));
            }
            for v in query_variants(b) {
                out.push(rebuild(a.as_ref().clone(), v));
            }
        }
    }
    out
}
