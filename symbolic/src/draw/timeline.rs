//! A trace as a timeline: time flows left to right in columns, one per
//! action transition and one per run of ticks. Each process has a lane
//! showing its location; an action is drawn at its column's centre, where
//! the locations of its participants change, with an arrow from the
//! sender's lane to each receiver's (a message-sequence chart). Each
//! variable the trace changes is a step plot below the lanes.
//!
//! Every column is a `<rect class="column">` carrying the trace's step
//! indices it covers (`data-first`, `data-last`: the index of the state
//! after each step, 0 for the initial state), for the report's stepping.

use super::svg::{self, escape, text_width, CHAR_WIDTH};
use crate::model::{LocationKind, Network, Type};
use crate::semantics::{State, Trace, Transition};
use std::fmt::Write;

const LANE: f64 = 26.0;
/// Room between lanes for the channels' names.
const LANE_GAP: f64 = 18.0;
const PLOT: f64 = 46.0;
const PLOT_GAP: f64 = 14.0;
const HEADER: f64 = 40.0;
const DELAY_WIDTH: f64 = 30.0;
/// An internal action's column; a synchronisation's is as wide as its channel's name.
const ACTION_WIDTH: f64 = 22.0;
const MARGIN: f64 = 10.0;

/// One column of the timeline.
struct Column {
    /// The trace's states it covers: the state after each of its steps.
    first: usize,
    last: usize,
    /// The transition drawn at its centre; `None` for the initial state
    /// and for a run of ticks.
    action: Option<usize>,
    /// Ticks in the column.
    ticks: usize,
    /// Elapsed time after the column.
    time: usize,
    x: f64,
    width: f64,
}

impl Column {
    fn center(&self) -> f64 {
        self.x + self.width / 2.0
    }
}

/// The columns of `trace`: the initial state, then each action, and each
/// maximal run of ticks as one.
fn columns(trace: &Trace, net: &Network, left: f64) -> Vec<Column> {
    let mut cols = vec![Column {
        first: 0,
        last: 0,
        action: None,
        ticks: 0,
        time: 0,
        x: left,
        width: DELAY_WIDTH,
    }];
    let mut time = 0;
    for (i, (transition, _)) in trace.steps.iter().enumerate() {
        let state = i + 1;
        if matches!(transition, Transition::Tick) {
            time += 1;
            if let Some(c) = cols.last_mut().filter(|c| c.ticks > 0) {
                c.last = state;
                c.ticks += 1;
                c.time = time;
                continue;
            }
            cols.push(Column {
                first: state,
                last: state,
                action: None,
                ticks: 1,
                time,
                x: 0.0,
                width: DELAY_WIDTH,
            });
        } else {
            let width = channel_label(net, transition).map_or(ACTION_WIDTH, |l| {
                (text_width(&l) + 2.0 * CHAR_WIDTH).max(ACTION_WIDTH)
            });
            cols.push(Column {
                first: state,
                last: state,
                action: Some(i),
                ticks: 0,
                time,
                x: 0.0,
                width,
            });
        }
    }
    let mut x = left;
    for c in &mut cols {
        c.x = x;
        x += c.width;
    }
    cols
}

/// The channel's name with `!`, for a synchronisation.
fn channel_label(net: &Network, t: &Transition) -> Option<String> {
    match t {
        Transition::Action {
            channel: Some(c), ..
        } => Some(
            net.channels()
                .get(c.index())
                .map_or_else(|| format!("chan{c}"), |c| c.name.clone()),
        ),
        _ => None,
    }
}

fn location_name(net: &Network, p: usize, s: &State) -> (String, LocationKind) {
    let l = s.locations.get(p).map_or(0, |l| l.index());
    net.processes()
        .get(p)
        .and_then(|proc| proc.locations.get(l))
        .map_or_else(
            || (format!("loc{l}"), LocationKind::Normal),
            |l| (l.name.clone(), l.kind),
        )
}

fn value_text(net: &Network, v: usize, x: i64) -> String {
    match net.vars().get(v).map(|v| v.ty) {
        Some(Type::Bool) => (x != 0).to_string(),
        _ => x.to_string(),
    }
}

pub(crate) fn timeline_svg(trace: &Trace, net: &Network) -> String {
    let states: Vec<&State> = trace.states().collect();
    let procs = net.processes();
    // Variables the trace changes get a plot; the others one line of text.
    let (changing, constant): (Vec<usize>, Vec<usize>) = (0..net.vars().len()).partition(|&v| {
        states
            .iter()
            .any(|s| s.vars.get(v) != states[0].vars.get(v))
    });
    let left = procs
        .iter()
        .map(|p| text_width(&p.name))
        .chain(changing.iter().map(|&v| text_width(&net.vars()[v].name)))
        .fold(60.0, f64::max)
        + 2.0 * MARGIN
        + 4.0 * CHAR_WIDTH;
    let cols = columns(trace, net, left);
    let right = cols.last().map_or(left, |c| c.x + c.width);
    let lanes_top = HEADER;
    let lane_y = |p: usize| lanes_top + p as f64 * (LANE + LANE_GAP);
    let plots_top = lane_y(procs.len()) + PLOT_GAP;
    let plot_y = |k: usize| plots_top + k as f64 * (PLOT + PLOT_GAP);
    let constants_y = plot_y(changing.len()) + 4.0;
    let height = constants_y + if constant.is_empty() { 0.0 } else { 24.0 } + MARGIN;
    let width = right + MARGIN + 120.0;

    let mut out = String::new();
    svg::open(&mut out, width, height, "timeline");

    // The repeating part of a lasso, shaded behind everything.
    if let Some(k) = trace.loop_start {
        if let Some(c) = cols.iter().position(|c| c.first <= k && k <= c.last) {
            let x = cols[c].x + cols[c].width;
            let _ = writeln!(
                out,
                "<rect class=\"loop\" x=\"{x:.1}\" y=\"0\" width=\"{:.1}\" height=\"{height:.1}\"/>",
                (right - x).max(0.0)
            );
            svg::text(
                &mut out,
                right + 6.0,
                HEADER - 8.0,
                "axis",
                "start",
                &format!("back to state {k}"),
            );
        }
    }
    // Columns: the step-through's highlight, and the header, whose labels
    // are written where they do not run into the previous ones.
    let mut header_end = [f64::NEG_INFINITY; 2];
    for c in &cols {
        let _ = writeln!(
            out,
            "<rect class=\"column\" data-first=\"{}\" data-last=\"{}\" x=\"{:.1}\" y=\"0\" \
             width=\"{:.1}\" height=\"{height:.1}\"/>",
            c.first, c.last, c.x, c.width
        );
        let _ = writeln!(
            out,
            "<line class=\"grid\" x1=\"{x:.1}\" y1=\"{:.1}\" x2=\"{x:.1}\" y2=\"{:.1}\"/>",
            HEADER - 6.0,
            constants_y - PLOT_GAP,
            x = c.x
        );
        let label = if c.ticks > 0 {
            format!("+{}", c.ticks)
        } else if c.action.is_some() {
            format!("#{}", c.first)
        } else {
            "init".to_string()
        };
        let time = (c.ticks > 0 || c.action.is_none()).then(|| format!("t={}", c.time));
        for (row, text) in [(0, Some(label)), (1, time)] {
            let Some(text) = text else { continue };
            let half = text_width(&text) / 2.0;
            if c.center() - half > header_end[row] + 4.0 {
                let y = 14.0 * (row + 1) as f64;
                svg::text(&mut out, c.center(), y, "axis", "middle", &text);
                header_end[row] = c.center() + half;
            }
        }
    }
    svg::text(&mut out, MARGIN, 14.0, "axis", "start", "step");
    svg::text(&mut out, MARGIN, 28.0, "axis", "start", "time");

    // Lanes: each process's location over time.
    for (p, process) in procs.iter().enumerate() {
        let y = lane_y(p);
        let _ = writeln!(
            out,
            "<rect class=\"lane\" x=\"{left:.1}\" y=\"{y:.1}\" width=\"{:.1}\" height=\"{LANE:.1}\"/>",
            right - left
        );
        svg::text(
            &mut out,
            MARGIN,
            y + LANE * 0.65,
            "name",
            "start",
            &process.name,
        );
        let mut start = left;
        let mut current = location_name(net, p, states[0]);
        for c in &cols {
            let Some(i) = c.action else { continue };
            let moves = match &trace.steps[i].0 {
                Transition::Action { participants, .. } => {
                    participants.iter().any(|q| q.process.index() == p)
                }
                _ => false,
            };
            if moves {
                segment(&mut out, start, c.center(), y, &current);
                start = c.center();
                current = location_name(net, p, &trace.steps[i].1);
            }
        }
        segment(&mut out, start, right, y, &current);
    }
    // Actions: a dot per participant, arrows sender -> receivers.
    for c in &cols {
        let Some(i) = c.action else { continue };
        let x = c.center();
        match &trace.steps[i].0 {
            Transition::Action {
                channel,
                participants,
            } => {
                let mid = |p: usize| lane_y(p) + LANE / 2.0;
                let title = escape(&trace.steps[i].0.display(net).to_string());
                let _ = writeln!(out, "<g class=\"action\"><title>{title}</title>");
                if let (Some(_), Some(sender)) = (channel, participants.first()) {
                    let from = mid(sender.process.index());
                    for r in participants.iter().skip(1) {
                        let to = mid(r.process.index());
                        // Stop the arrow at the receiver's dot.
                        let to = if to > from { to - 4.0 } else { to + 4.0 };
                        let _ = writeln!(
                            out,
                            "<line class=\"message\" x1=\"{x:.1}\" y1=\"{from:.1}\" x2=\"{x:.1}\" \
                             y2=\"{to:.1}\" marker-end=\"url(#arrow)\"/>"
                        );
                    }
                    // The channel's name in the gap next to the sender's
                    // lane, on the side of its first receiver.
                    let label = channel_label(net, &trace.steps[i].0).unwrap_or_default();
                    let p = sender.process.index();
                    let down = participants.get(1).is_none_or(|r| r.process.index() > p);
                    let ty = if down {
                        lane_y(p) + LANE + LANE_GAP * 0.5 + 4.0
                    } else {
                        lane_y(p) - LANE_GAP * 0.5 + 4.0
                    };
                    let _ = writeln!(out, "<g class=\"label\">");
                    svg::text(&mut out, x, ty, "sync", "middle", &label);
                    out.push_str("</g>\n");
                }
                for q in participants {
                    let _ = writeln!(
                        out,
                        "<circle class=\"internal\" cx=\"{x:.1}\" cy=\"{:.1}\" r=\"3.5\"/>",
                        mid(q.process.index())
                    );
                }
                out.push_str("</g>\n");
            }
            Transition::Stutter => {
                svg::text(&mut out, x, lanes_top - 2.0, "axis", "middle", "time-lock");
            }
            Transition::Tick => {}
        }
    }
    // Variables: step plots.
    for (k, &v) in changing.iter().enumerate() {
        let values: Vec<i64> = states
            .iter()
            .map(|s| s.vars.get(v).copied().unwrap_or(0))
            .collect();
        let lo = values.iter().copied().min().unwrap_or(0);
        let hi = values.iter().copied().max().unwrap_or(0);
        let top = plot_y(k);
        let y_of = |x: i64| {
            if hi == lo {
                top + PLOT / 2.0
            } else {
                top + PLOT - (x - lo) as f64 / (hi - lo) as f64 * PLOT
            }
        };
        let name = &net.vars()[v].name;
        svg::text(
            &mut out,
            MARGIN,
            top + PLOT / 2.0 + 4.0,
            "name",
            "start",
            name,
        );
        svg::text(
            &mut out,
            left - 4.0,
            top + 9.0,
            "axis",
            "end",
            &value_text(net, v, hi),
        );
        svg::text(
            &mut out,
            left - 4.0,
            top + PLOT,
            "axis",
            "end",
            &value_text(net, v, lo),
        );
        let _ = writeln!(
            out,
            "<line class=\"grid\" x1=\"{left:.1}\" y1=\"{b:.1}\" x2=\"{right:.1}\" y2=\"{b:.1}\"/>",
            b = top + PLOT
        );
        let mut points = format!("{left:.1},{:.1}", y_of(values[0]));
        let mut last = values[0];
        let mut last_label = f64::NEG_INFINITY;
        for c in &cols {
            let Some(i) = c.action else { continue };
            let now = values[i + 1];
            if now != last {
                let x = c.center();
                let _ = write!(points, " {x:.1},{:.1} {x:.1},{:.1}", y_of(last), y_of(now));
                let text = value_text(net, v, now);
                // Values are written where they fit beside the previous one.
                if x - last_label > text_width(&text) + 4.0 {
                    let ty = (y_of(now) - 3.0).max(top + 8.0);
                    svg::text(&mut out, x + 2.0, ty, "axis", "start", &text);
                    last_label = x + text_width(&text);
                }
                last = now;
            }
        }
        let _ = write!(points, " {right:.1},{:.1}", y_of(last));
        let _ = writeln!(out, "<polyline class=\"plot\" points=\"{points}\"/>");
    }
    if !constant.is_empty() {
        let shown: Vec<String> = constant
            .iter()
            .map(|&v| {
                format!(
                    "{} = {}",
                    net.vars()[v].name,
                    value_text(net, v, states[0].vars.get(v).copied().unwrap_or(0))
                )
            })
            .collect();
        svg::text(
            &mut out,
            MARGIN,
            constants_y + 14.0,
            "axis",
            "start",
            &format!("unchanged: {}", shown.join(", ")),
        );
    }
    out.push_str("</svg>\n");
    out
}

/// A location's box on a lane from `x0` to `x1`, its name inside where it fits.
fn segment(out: &mut String, x0: f64, x1: f64, y: f64, (name, kind): &(String, LocationKind)) {
    let class = match kind {
        LocationKind::Normal => "segment",
        LocationKind::Urgent => "segment urgent",
        LocationKind::Committed => "segment committed",
    };
    let w = (x1 - x0).max(0.0);
    let _ = writeln!(
        out,
        "<rect class=\"{class}\" x=\"{x0:.1}\" y=\"{:.1}\" width=\"{w:.1}\" height=\"{:.1}\" \
         rx=\"4\"><title>{}</title></rect>",
        y + 3.0,
        LANE - 6.0,
        escape(name)
    );
    if text_width(name) + 8.0 <= w {
        svg::text(out, x0 + w / 2.0, y + LANE * 0.65, "", "middle", name);
    }
}
