//! Traces, states and transitions as text.
//!
//! A trace is shown as a table: one row per action and one per delay
//! (consecutive ticks folded into `delay k`), the transition, and what it
//! changed (variables and clocks, `old -> new`); the first row shows the
//! initial state in full. The step column numbers the states of the
//! trace, so a delay of `k` ticks skips `k - 1` numbers. For a lasso the row
//! where the loop starts is marked `*` and a last line says what repeats.
//!
//! ```text
//! step  transition                          changes
//!    0  (initial)                           P(1) at A, P(2) at A; id = 0; P(1).x = 0, P(2).x = 0
//!    3  delay 3                             P(1).x: 0 -> 3, P(2).x: 0 -> 3
//!    4  P(1): A -> req                      P(1).x: 3 -> 0
//! ```

use super::view::{row_text, rows};
use crate::model::{Network, Type};
use crate::semantics::{State, Trace, Transition};
use std::fmt;

/// Displays a [`Trace`] as a table; made by [`Trace::display`].
#[derive(Clone, Copy, Debug)]
#[must_use]
pub struct TraceDisplay<'a> {
    trace: &'a Trace,
    net: &'a Network,
}

/// Displays a [`State`] in full; made by [`State::display`].
#[derive(Clone, Copy, Debug)]
#[must_use]
pub struct StateDisplay<'a> {
    state: &'a State,
    net: &'a Network,
}

/// Displays a [`Transition`]: `tick`, `P(1): A -> req`, or for a
/// synchronisation `C: go -> Sleep via c! | P(2): Idle -> Run via c?`,
/// with select values in brackets; made by [`Transition::display`].
#[derive(Clone, Copy, Debug)]
#[must_use]
pub struct TransitionDisplay<'a> {
    transition: &'a Transition,
    net: &'a Network,
}

impl Trace {
    /// This trace as a table with `net`'s names.
    pub fn display<'a>(&'a self, net: &'a Network) -> TraceDisplay<'a> {
        TraceDisplay { trace: self, net }
    }
}

impl State {
    /// This state in full: `P(1) at A, P(2) at req; id = 1; P(1).x = 0`.
    pub fn display<'a>(&'a self, net: &'a Network) -> StateDisplay<'a> {
        StateDisplay { state: self, net }
    }
}

impl Transition {
    /// This transition with `net`'s names.
    pub fn display<'a>(&'a self, net: &'a Network) -> TransitionDisplay<'a> {
        TransitionDisplay {
            transition: self,
            net,
        }
    }
}

fn value(net: &Network, var: usize, v: i64) -> String {
    match net.vars().get(var).map(|x| x.ty) {
        Some(Type::Bool) => (v != 0).to_string(),
        _ => v.to_string(),
    }
}

pub(super) fn location_name(net: &Network, p: usize, l: usize) -> String {
    net.processes()
        .get(p)
        .and_then(|proc| proc.locations.get(l))
        .map_or_else(|| format!("loc{l}"), |l| l.name.clone())
}

pub(super) fn process_name(net: &Network, p: usize) -> String {
    net.processes()
        .get(p)
        .map_or_else(|| format!("proc{p}"), |p| p.name.clone())
}

pub(super) fn var_name(net: &Network, v: usize) -> String {
    net.vars()
        .get(v)
        .map_or_else(|| format!("var{v}"), |v| v.name.clone())
}

pub(super) fn clock_name(net: &Network, c: usize) -> String {
    net.clocks()
        .get(c)
        .map_or_else(|| format!("clock{c}"), |c| c.name.clone())
}

impl fmt::Display for StateDisplay<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let (s, net) = (self.state, self.net);
        let locs: Vec<String> = s
            .locations
            .iter()
            .enumerate()
            .map(|(p, l)| {
                format!(
                    "{} at {}",
                    process_name(net, p),
                    location_name(net, p, l.index())
                )
            })
            .collect();
        let vars: Vec<String> = s
            .vars
            .iter()
            .enumerate()
            .map(|(v, x)| format!("{} = {}", var_name(net, v), value(net, v, *x)))
            .collect();
        let clocks: Vec<String> = s
            .clocks
            .iter()
            .enumerate()
            .map(|(c, x)| format!("{} = {x}", clock_name(net, c)))
            .collect();
        let parts: Vec<String> = [locs, vars, clocks]
            .into_iter()
            .filter(|p| !p.is_empty())
            .map(|p| p.join(", "))
            .collect();
        f.write_str(&parts.join("; "))
    }
}

impl fmt::Display for TransitionDisplay<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let net = self.net;
        let (channel, participants) = match self.transition {
            Transition::Tick => return f.write_str("tick"),
            Transition::Stutter => {
                return f.write_str("(time-lock: no transition, the state repeats)")
            }
            Transition::Action {
                channel,
                participants,
            } => (channel, participants),
        };
        for (i, part) in participants.iter().enumerate() {
            if i > 0 {
                f.write_str(" | ")?;
            }
            let p = part.process.index();
            let edge = net
                .processes()
                .get(p)
                .and_then(|proc| proc.edges.get(part.edge.index()));
            write!(f, "{}: ", process_name(net, p))?;
            match edge {
                Some(e) => write!(
                    f,
                    "{} -> {}",
                    location_name(net, p, e.source.index()),
                    location_name(net, p, e.target.index())
                )?,
                None => write!(f, "edge {}", part.edge)?,
            }
            if !part.selects.is_empty() {
                let named: Vec<String> = part
                    .selects
                    .iter()
                    .enumerate()
                    .map(|(k, v)| {
                        let name = edge
                            .and_then(|e| e.selects.get(k))
                            .map_or_else(|| format!("_{k}"), |s| s.name.clone());
                        format!("{name} = {v}")
                    })
                    .collect();
                write!(f, " [{}]", named.join(", "))?;
            }
            if let Some(c) = channel {
                let name = net
                    .channels()
                    .get(c.index())
                    .map_or_else(|| format!("chan{c}"), |c| c.name.clone());
                write!(f, " via {name}{}", if i == 0 { "!" } else { "?" })?;
            }
        }
        Ok(())
    }
}

/// What changed from `a` to `b`: variables and clocks, `old -> new`.
fn changes(net: &Network, a: &State, b: &State) -> String {
    let mut out = Vec::new();
    for (v, (x, y)) in a.vars.iter().zip(&b.vars).enumerate() {
        if x != y {
            out.push(format!(
                "{}: {} -> {}",
                var_name(net, v),
                value(net, v, *x),
                value(net, v, *y)
            ));
        }
    }
    for (c, (x, y)) in a.clocks.iter().zip(&b.clocks).enumerate() {
        if x != y {
            out.push(format!("{}: {x} -> {y}", clock_name(net, c)));
        }
    }
    if out.is_empty() {
        "-".to_string()
    } else {
        out.join(", ")
    }
}

impl fmt::Display for TraceDisplay<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let (t, net) = (self.trace, self.net);
        let (shown, loop_row) = rows(t);
        let mut rows = Vec::with_capacity(shown.len());
        let mut prev = &t.initial;
        for row in &shown {
            let text = row_text(net, row.how).unwrap_or_else(|| "(initial)".to_string());
            let change = if row.step == 0 {
                row.state.display(net).to_string()
            } else {
                changes(net, prev, row.state)
            };
            rows.push((row.step, text, change));
            prev = row.state;
        }
        let width = rows
            .iter()
            .map(|(_, tr, _)| tr.chars().count())
            .max()
            .unwrap_or(0)
            .max("transition".len());
        let num_width = t.steps.len().to_string().len().max(4);
        writeln!(
            f,
            "{:>num_width$}   {:<width$}  changes",
            "step", "transition"
        )?;
        for (i, (step, tr, ch)) in rows.iter().enumerate() {
            let mark = if loop_row == Some(i) { '*' } else { ' ' };
            writeln!(f, "{step:>num_width$}{mark}  {tr:<width$}  {ch}")?;
        }
        if let Some(k) = t.loop_start {
            writeln!(
                f,
                "(lasso: the state after step {} is state {k}, marked *; steps {}..={} repeat forever)",
                t.steps.len(),
                k + 1,
                t.steps.len()
            )?;
        }
        Ok(())
    }
}
