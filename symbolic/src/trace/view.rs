//! A trace as it is shown: rows instead of steps, consecutive ticks folded
//! into one delay, names instead of ids. The table ([`super::TraceDisplay`])
//! and the JSON of the command line (feature `serde`) are made from it.
//!
//! A row is the initial state, one action transition, a stutter, or a
//! maximal run of ticks (`delay k`). A run of ticks is cut where a lasso's
//! loop starts, so that the state the loop returns to is a row of its own.

use crate::model::{Direction, Network, Type};
use crate::semantics::{State, Trace, Transition};

/// A trace with names, one row per action and per delay; made by
/// [`Trace::view`].
#[derive(Clone, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct TraceView {
    /// For a lasso: the index into `states` of the row whose state the
    /// run returns to after the last row.
    pub loop_start: Option<usize>,
    /// The rows: the initial state first.
    pub states: Vec<StepView>,
}

/// One row of a [`TraceView`]: how the run got here, and the state after.
#[derive(Clone, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct StepView {
    /// The index in the [`Trace`] of the state after this row (0 for the
    /// initial state): a delay of `k` ticks skips `k - 1` indices.
    pub step: usize,
    /// What kind of row this is.
    pub kind: StepKind,
    /// The transition as the table shows it (`delay 3`, `P: A -> B`,
    /// `C: go -> Sleep via c! | P(2): Idle -> Run via c?`); `None` for the
    /// initial state.
    #[cfg_attr(feature = "serde", serde(skip_serializing_if = "Option::is_none"))]
    pub transition: Option<String>,
    /// For a delay: how many ticks.
    #[cfg_attr(feature = "serde", serde(skip_serializing_if = "Option::is_none"))]
    pub delay: Option<u64>,
    /// For a synchronisation: the channel (an array element with its index).
    #[cfg_attr(feature = "serde", serde(skip_serializing_if = "Option::is_none"))]
    pub channel: Option<String>,
    /// For an action: each process that moves, sender first.
    #[cfg_attr(feature = "serde", serde(skip_serializing_if = "Vec::is_empty"))]
    pub moves: Vec<MoveView>,
    /// The state after this row.
    pub state: StateView,
}

/// What a row of a trace is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "lowercase"))]
pub enum StepKind {
    /// The initial state.
    Initial,
    /// An internal transition of one process.
    Action,
    /// A synchronisation on a channel (binary, broadcast or rendezvous).
    Sync,
    /// Time passing: one or more ticks.
    Delay,
    /// The implicit self-loop of a time-locked state.
    Stutter,
}

/// One process's part in an action row.
#[derive(Clone, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct MoveView {
    /// The process.
    pub process: String,
    /// The edge's index among the process's edges.
    pub edge: usize,
    /// The edge's source location.
    pub source: String,
    /// The edge's target location.
    pub target: String,
    /// The values of the edge's select locals, by name, in order.
    #[cfg_attr(feature = "serde", serde(skip_serializing_if = "Vec::is_empty"))]
    pub selects: Vec<(String, i64)>,
    /// `c!` or `c?` on a synchronisation.
    #[cfg_attr(feature = "serde", serde(skip_serializing_if = "Option::is_none"))]
    pub sync: Option<String>,
}

/// A state by names: each process's location, each variable's value
/// (booleans as booleans) and each clock's value. Serialised as one map,
/// `{"P(1)": "req", "id": 1, "P(1).x": 0}`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct StateView {
    /// Each process and its location, in process order.
    pub locations: Vec<(String, String)>,
    /// Each variable and its value, in variable order.
    pub vars: Vec<(String, VarValue)>,
    /// Each clock and its value, in clock order.
    pub clocks: Vec<(String, i64)>,
}

/// A variable's value, typed.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[cfg_attr(feature = "serde", serde(untagged))]
pub enum VarValue {
    /// An integer.
    Int(i64),
    /// A boolean.
    Bool(bool),
}

#[cfg(feature = "serde")]
impl serde::Serialize for StateView {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeMap;
        let len = self.locations.len() + self.vars.len() + self.clocks.len();
        let mut map = s.serialize_map(Some(len))?;
        for (p, l) in &self.locations {
            map.serialize_entry(p, l)?;
        }
        for (v, x) in &self.vars {
            map.serialize_entry(v, x)?;
        }
        for (c, x) in &self.clocks {
            map.serialize_entry(c, x)?;
        }
        map.end()
    }
}

/// How a row of a trace was reached, before names.
#[derive(Clone, Copy, Debug)]
pub(super) enum RowMove<'a> {
    Initial,
    Delay(u64),
    One(&'a Transition),
}

/// A row of a trace before names: the move, the index of the state after
/// it and that state.
#[derive(Clone, Copy, Debug)]
pub(super) struct Row<'a> {
    pub(super) step: usize,
    pub(super) how: RowMove<'a>,
    pub(super) state: &'a State,
}

/// `trace`'s rows, consecutive ticks folded (but not across the start of a
/// lasso's loop), and the row where the loop starts.
pub(super) fn rows(trace: &Trace) -> (Vec<Row<'_>>, Option<usize>) {
    let mut rows = vec![Row {
        step: 0,
        how: RowMove::Initial,
        state: &trace.initial,
    }];
    let mut loop_row = (trace.loop_start == Some(0)).then_some(0);
    for (i, (t, s)) in trace.steps.iter().enumerate() {
        let step = i + 1;
        let last = rows.len() - 1;
        // The state before this step is a row the loop returns to: keep it.
        let keep_previous = trace.loop_start == Some(i);
        match (t, &mut rows[last]) {
            (
                Transition::Tick,
                row @ Row {
                    how: RowMove::Delay(_),
                    ..
                },
            ) if !keep_previous => {
                if let RowMove::Delay(k) = &mut row.how {
                    *k += 1;
                }
                row.step = step;
                row.state = s;
            }
            _ => {
                let how = match t {
                    Transition::Tick => RowMove::Delay(1),
                    t => RowMove::One(t),
                };
                rows.push(Row {
                    step,
                    how,
                    state: s,
                });
            }
        }
        if trace.loop_start == Some(step) {
            loop_row = Some(rows.len() - 1);
        }
    }
    (rows, loop_row)
}

impl Trace {
    /// This trace with `net`'s names, ticks folded into delays.
    pub fn view(&self, net: &Network) -> TraceView {
        let (rows, loop_start) = rows(self);
        TraceView {
            loop_start,
            states: rows.iter().map(|r| step_view(net, r)).collect(),
        }
    }
}

impl State {
    /// This state with `net`'s names.
    pub fn view(&self, net: &Network) -> StateView {
        let locations = self
            .locations
            .iter()
            .enumerate()
            .map(|(p, l)| {
                (
                    super::display::process_name(net, p),
                    super::display::location_name(net, p, l.index()),
                )
            })
            .collect();
        let vars = self
            .vars
            .iter()
            .enumerate()
            .map(|(v, x)| {
                let value = match net.vars().get(v).map(|x| x.ty) {
                    Some(Type::Bool) => VarValue::Bool(*x != 0),
                    _ => VarValue::Int(*x),
                };
                (super::display::var_name(net, v), value)
            })
            .collect();
        let clocks = self
            .clocks
            .iter()
            .enumerate()
            .map(|(c, x)| (super::display::clock_name(net, c), *x))
            .collect();
        StateView {
            locations,
            vars,
            clocks,
        }
    }
}

impl std::fmt::Display for VarValue {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            VarValue::Int(n) => write!(f, "{n}"),
            VarValue::Bool(b) => write!(f, "{b}"),
        }
    }
}

fn step_view(net: &Network, row: &Row<'_>) -> StepView {
    let mut view = StepView {
        step: row.step,
        kind: StepKind::Initial,
        transition: row_text(net, row.how),
        delay: None,
        channel: None,
        moves: Vec::new(),
        state: row.state.view(net),
    };
    match row.how {
        RowMove::Initial => {}
        RowMove::Delay(k) => {
            view.kind = StepKind::Delay;
            view.delay = Some(k);
        }
        RowMove::One(Transition::Tick) => {
            view.kind = StepKind::Delay;
            view.delay = Some(1);
        }
        RowMove::One(Transition::Stutter) => view.kind = StepKind::Stutter,
        RowMove::One(Transition::Action {
            channel,
            participants,
        }) => {
            let channel_name = channel.map(|c| {
                net.channels()
                    .get(c.index())
                    .map_or_else(|| format!("chan{c}"), |c| c.name.clone())
            });
            view.kind = if channel.is_some() {
                StepKind::Sync
            } else {
                StepKind::Action
            };
            view.moves = participants
                .iter()
                .enumerate()
                .map(|(i, part)| {
                    let p = part.process.index();
                    let edge = net
                        .processes()
                        .get(p)
                        .and_then(|proc| proc.edges.get(part.edge.index()));
                    let end = |l: Option<usize>| {
                        l.map_or_else(
                            || "?".to_string(),
                            |l| super::display::location_name(net, p, l),
                        )
                    };
                    let selects = part
                        .selects
                        .iter()
                        .enumerate()
                        .map(|(k, v)| {
                            let name = edge
                                .and_then(|e| e.selects.get(k))
                                .map_or_else(|| format!("_{k}"), |s| s.name.clone());
                            (name, *v)
                        })
                        .collect();
                    let sync = channel_name.as_ref().map(|name| {
                        let direction = edge.and_then(|e| e.sync.as_ref()).map(|s| s.direction);
                        let mark = match direction {
                            Some(Direction::Send) => "!",
                            Some(Direction::Receive) => "?",
                            // The sender comes first.
                            None if i == 0 => "!",
                            None => "?",
                        };
                        format!("{name}{mark}")
                    });
                    MoveView {
                        process: super::display::process_name(net, p),
                        edge: part.edge.index(),
                        source: end(edge.map(|e| e.source.index())),
                        target: end(edge.map(|e| e.target.index())),
                        selects,
                        sync,
                    }
                })
                .collect();
            view.channel = channel_name;
        }
    }
    view
}

/// A row's transition as text; `None` for the initial state.
pub(super) fn row_text(net: &Network, how: RowMove<'_>) -> Option<String> {
    match how {
        RowMove::Initial => None,
        RowMove::Delay(k) => Some(format!("delay {k}")),
        RowMove::One(t) => Some(t.display(net).to_string()),
    }
}
