//! The text drawn on locations and edges, in clocksmith's own syntax: the
//! guard and invariant by the model's expression display, updates as
//! statements on one line (`x = 0, n = n + 1`), as UPPAAL's editor shows
//! them.

use crate::model::{ChannelRef, Direction, Edge, Expr, LValue, Location, Network, Stmt, Type};

/// One line of an edge's or location's label, with what it says (for its colour).
#[derive(Clone, Debug, PartialEq, Eq)]
pub(crate) enum Line {
    /// `select i : 0..3`.
    Select(String),
    /// The guard.
    Guard(String),
    /// `c!` or `c[i]?`.
    Sync(String),
    /// The update.
    Update(String),
    /// A location's invariant.
    Invariant(String),
    /// A location's stopped clocks (`x' == 0`).
    Stopped(String),
}

impl Line {
    /// The text of the line.
    pub(crate) fn text(&self) -> &str {
        match self {
            Line::Select(t)
            | Line::Guard(t)
            | Line::Sync(t)
            | Line::Update(t)
            | Line::Invariant(t)
            | Line::Stopped(t) => t,
        }
    }

    /// The CSS class of the line, also its colour's name.
    pub(crate) fn class(&self) -> &'static str {
        match self {
            Line::Select(_) => "select",
            Line::Guard(_) => "guard",
            Line::Sync(_) => "sync",
            Line::Update(_) => "update",
            Line::Invariant(_) => "invariant",
            Line::Stopped(_) => "stopped",
        }
    }
}

/// The label of an edge: selects, guard (unless `true`), sync, update.
pub(crate) fn edge_lines(net: &Network, edge: &Edge) -> Vec<Line> {
    let locals = local_names(edge);
    let mut lines = Vec::new();
    if !edge.selects.is_empty() {
        let s: Vec<String> = edge
            .selects
            .iter()
            .map(|s| format!("{} : {}..{}", s.name, s.lo, s.hi))
            .collect();
        lines.push(Line::Select(s.join(", ")));
    }
    if !edge.guard.is_true() {
        lines.push(Line::Guard(
            edge.guard
                .display(net)
                .with_locals(&locals)
                .boolean()
                .to_string(),
        ));
    }
    if let Some(sync) = &edge.sync {
        let channel = match &sync.channel {
            ChannelRef::Fixed(c) => net
                .channels()
                .get(c.index())
                .map_or_else(|| format!("chan{c}"), |c| c.name.clone()),
            ChannelRef::Indexed { array, index } => {
                let name = net
                    .channel_arrays()
                    .get(array.index())
                    .map_or_else(|| format!("chans{array}"), |a| a.name.clone());
                format!("{name}[{}]", index.display(net).with_locals(&locals))
            }
        };
        let mark = match sync.direction {
            Direction::Send => '!',
            Direction::Receive => '?',
        };
        lines.push(Line::Sync(format!("{channel}{mark}")));
    }
    if !edge.update.is_empty() {
        lines.push(Line::Update(stmts_text(net, &edge.update, &locals)));
    }
    lines
}

/// The lines under a location's name: its invariant and stopped clocks.
pub(crate) fn location_lines(net: &Network, location: &Location) -> Vec<Line> {
    let mut lines = Vec::new();
    if let Some(inv) = &location.invariant {
        lines.push(Line::Invariant(inv.display(net).boolean().to_string()));
    }
    if !location.stopped.is_empty() {
        let s: Vec<String> = location
            .stopped
            .iter()
            .map(|c| {
                let name = net
                    .clocks()
                    .get(c.index())
                    .map_or_else(|| format!("clock{c}"), |c| c.name.clone());
                format!("{name}' == 0")
            })
            .collect();
        lines.push(Line::Stopped(s.join(", ")));
    }
    lines
}

/// Names for an edge's frame slots: its selects by name; `let` locals by slot.
fn local_names(edge: &Edge) -> Vec<String> {
    (0..edge.frame)
        .map(|slot| {
            edge.selects
                .iter()
                .find(|s| s.local.index() == slot)
                .map_or_else(|| format!("_{slot}"), |s| s.name.clone())
        })
        .collect()
}

/// Statements on one line, separated by commas as in UPPAAL's update label.
pub(crate) fn stmts_text(net: &Network, stmts: &[Stmt], locals: &[String]) -> String {
    let parts: Vec<String> = stmts.iter().map(|s| stmt_text(net, s, locals)).collect();
    parts.join(", ")
}

fn stmt_text(net: &Network, stmt: &Stmt, locals: &[String]) -> String {
    let expr = |e: &Expr| e.display(net).with_locals(locals).to_string();
    let clock = |c: crate::model::ClockId| {
        net.clocks()
            .get(c.index())
            .map_or_else(|| format!("clock{c}"), |c| c.name.clone())
    };
    let block = |body: &[Stmt]| format!("{{ {} }}", stmts_text(net, body, locals));
    match stmt {
        Stmt::Assign { target, value } => {
            // A boolean's value is shown as `true`/`false`, not 1/0.
            let boolean = match target {
                LValue::Var(v) => net
                    .vars()
                    .get(v.index())
                    .is_some_and(|v| v.ty == Type::Bool),
                LValue::Elem { array, .. } => net
                    .arrays()
                    .get(array.index())
                    .and_then(|a| net.vars().get(a.first.index()))
                    .is_some_and(|v| v.ty == Type::Bool),
                LValue::Local(_) => false,
            };
            let value = if boolean {
                value.display(net).with_locals(locals).boolean().to_string()
            } else {
                expr(value)
            };
            let target = match target {
                LValue::Var(v) => net
                    .vars()
                    .get(v.index())
                    .map_or_else(|| format!("var{v}"), |v| v.name.clone()),
                LValue::Elem { array, index } => {
                    let name = net
                        .arrays()
                        .get(array.index())
                        .map_or_else(|| format!("array{array}"), |a| a.name.clone());
                    format!("{name}[{}]", expr(index))
                }
                LValue::Local(l) => locals
                    .get(l.index())
                    .cloned()
                    .unwrap_or_else(|| format!("_{l}")),
            };
            format!("{target} = {value}")
        }
        Stmt::Reset { clock: c, value } => format!("{} = {}", clock(*c), expr(value)),
        Stmt::CopyClock {
            clock: c,
            source,
            offset,
        } => {
            if matches!(offset, Expr::Const(0)) {
                format!("{} = {}", clock(*c), clock(*source))
            } else {
                format!("{} = {} + {}", clock(*c), clock(*source), expr(offset))
            }
        }
        Stmt::If {
            cond,
            then,
            otherwise,
        } => {
            let cond = cond.display(net).with_locals(locals).boolean().to_string();
            if otherwise.is_empty() {
                format!("if ({cond}) {}", block(then))
            } else {
                format!("if ({cond}) {} else {}", block(then), block(otherwise))
            }
        }
        Stmt::For {
            local,
            lo,
            hi,
            body,
        } => {
            let name = locals
                .get(local.index())
                .cloned()
                .unwrap_or_else(|| format!("_{local}"));
            format!("for ({name} : {lo}..{hi}) {}", block(body))
        }
        Stmt::While {
            cond,
            body,
            do_while,
        } => {
            let cond = cond.display(net).with_locals(locals).boolean().to_string();
            if *do_while {
                format!("do {} while ({cond})", block(body))
            } else {
                format!("while ({cond}) {}", block(body))
            }
        }
        Stmt::Call { function, args } => {
            let name = net
                .functions()
                .get(function.index())
                .map_or_else(|| format!("fn{function}"), |f| f.name.clone());
            let args: Vec<String> = args.iter().map(expr).collect();
            format!("{name}({})", args.join(", "))
        }
        Stmt::Return(None) => "return".to_string(),
        Stmt::Return(Some(e)) => format!("return {}", expr(e)),
    }
}
