//! The HTML report: one self-contained page, no server and no network.
//! The verdict table; the automata ([`Network::to_svg`]); and for each
//! trace (a verdict's witness or counterexample, a value's witness) its
//! timeline ([`Trace::to_svg`]) and a step-through. Stepping (the buttons,
//! the arrow keys, or `#t=TRACE&s=STATE` in the address) shows the state in
//! a table, highlights its column in the timeline and, in the automata,
//! each process's current location and the edges of the transition into it.
//!
//! The traces are embedded as JSON; the page's script draws nothing itself,
//! it only moves the highlights, and marks `<body data-ready="yes">` once
//! it has run (for tests in a browser).

use super::svg::escape;
use super::DrawError;
use crate::check::{TraceKind, Verdict};
use crate::model::{Network, Type};
use crate::semantics::{State, Trace, Transition};
use std::fmt::Write;

/// One row of the report's verdict table.
#[derive(Clone, Debug)]
pub enum ReportQuery {
    /// A checked query: its verdict, with its trace and its values' witnesses.
    Checked(Box<Verdict>),
    /// A query that could not be checked, and why.
    Failed {
        /// The query's text.
        query: String,
        /// The error.
        message: String,
    },
}

/// A trace shown in the report.
struct Shown<'a> {
    /// The row of the verdict table it belongs to.
    row: usize,
    title: String,
    trace: &'a Trace,
}

/// The report on `net` (titled `title`) for `queries`, as one HTML page.
pub fn report(net: &Network, title: &str, queries: &[ReportQuery]) -> Result<String, DrawError> {
    let automata = net.to_svg()?;
    let mut shown: Vec<Shown<'_>> = Vec::new();
    let mut rows = String::new();
    for (row, q) in queries.iter().enumerate() {
        let (query, class, verdict, details) = match q {
            ReportQuery::Failed { query, message } => (
                query.as_str(),
                "error",
                "error".to_string(),
                message.clone(),
            ),
            ReportQuery::Checked(v) => {
                let (class, word) = if v.is_value() {
                    ("value", "value")
                } else if v.holds {
                    ("holds", "holds")
                } else {
                    ("fails", "FAILS")
                };
                let values: Vec<String> = v.values.iter().map(|x| x.to_string()).collect();
                (v.query.as_str(), class, word.to_string(), values.join(", "))
            }
        };
        let mut links = Vec::new();
        if let ReportQuery::Checked(v) = q {
            if let Some((kind, trace)) = &v.trace {
                let kind = match kind {
                    TraceKind::Witness => "witness",
                    TraceKind::Counterexample => "counterexample",
                };
                links.push(format!("<a href=\"#t={}&amp;s=0\">{kind}</a>", shown.len()));
                shown.push(Shown {
                    row,
                    title: format!("The {kind} of {}", v.query),
                    trace,
                });
            }
            for value in &v.values {
                if let Some(trace) = &value.witness {
                    links.push(format!(
                        "<a href=\"#t={}&amp;s=0\">witness of {}</a>",
                        shown.len(),
                        escape(&value.expr)
                    ));
                    shown.push(Shown {
                        row,
                        title: format!("A witness of {value} in {}", v.query),
                        trace,
                    });
                }
            }
        }
        let _ = writeln!(
            rows,
            "<tr class=\"{class}\"><td>{}</td><td><code>{}</code></td><td class=\"verdict\">{verdict}</td>\
             <td>{}</td><td>{}</td></tr>",
            row + 1,
            escape(query),
            escape(&details),
            links.join(" ")
        );
    }

    let mut out = String::new();
    let title = escape(title);
    let _ = write!(
        out,
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n\
         <title>clocksmith: {title}</title>\n<style>\n{PAGE_STYLE}</style>\n</head>\n\
         <body data-ready=\"no\">\n<h1>{title}</h1>\n\
         <h2>Verdicts</h2>\n<table class=\"verdicts\">\n\
         <tr><th>#</th><th>query</th><th>verdict</th><th>values / error</th><th>traces</th></tr>\n\
         {rows}</table>\n<h2>Automata</h2>\n<div id=\"automata\" class=\"picture\">\n{automata}</div>\n"
    );
    if !shown.is_empty() {
        out.push_str("<h2>Traces</h2>\n");
    }
    for (t, s) in shown.iter().enumerate() {
        let states = s.trace.steps.len() + 1;
        let _ = write!(
            out,
            "<section class=\"trace\" id=\"trace-{t}\" data-trace=\"{t}\" data-step=\"0\">\n\
             <h3>{} <small>(query {})</small></h3>\n\
             <div class=\"controls\">\
             <button data-go=\"first\" title=\"first state\">&#x21E4;</button>\
             <button data-go=\"prev\" title=\"previous state (left arrow)\">&#x25C0;</button>\
             <span class=\"position\">state <b class=\"step\">0</b> of {last}</span>\
             <button data-go=\"next\" title=\"next state (right arrow)\">&#x25B6;</button>\
             <button data-go=\"last\" title=\"last state\">&#x21E5;</button>\
             </div>\n<p class=\"transition\"></p>\n\
             <table class=\"state\"></table>\n\
             <div class=\"picture timeline\">\n{}</div>\n</section>\n",
            escape(&s.title),
            s.row + 1,
            s.trace.to_svg(net),
            last = states - 1,
        );
    }
    let _ = write!(
        out,
        "<script type=\"application/json\" id=\"model\">{}</script>\n\
         <script type=\"application/json\" id=\"traces\">[{}]</script>\n\
         <script>\n{SCRIPT}</script>\n</body>\n</html>\n",
        model_json(net),
        shown
            .iter()
            .map(|s| trace_json(net, s.trace))
            .collect::<Vec<_>>()
            .join(",")
    );
    Ok(out)
}

/// A JSON string literal that is also safe inside a `<script>` element.
fn json_string(text: &str) -> String {
    let mut out = String::from("\"");
    for c in text.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            '<' => out.push_str("\\u003c"),
            '>' => out.push_str("\\u003e"),
            '&' => out.push_str("\\u0026"),
            c if (c as u32) < 0x20 => {
                let _ = write!(out, "\\u{:04x}", c as u32);
            }
            c => out.push(c),
        }
    }
    out.push('"');
    out
}

fn json_strings<'a>(items: impl Iterator<Item = &'a str>) -> String {
    let items: Vec<String> = items.map(json_string).collect();
    format!("[{}]", items.join(","))
}

/// The names the script shows states with.
fn model_json(net: &Network) -> String {
    let processes: Vec<String> = net
        .processes()
        .iter()
        .map(|p| {
            format!(
                "{{\"name\":{},\"locations\":{}}}",
                json_string(&p.name),
                json_strings(p.locations.iter().map(|l| l.name.as_str()))
            )
        })
        .collect();
    let bools: Vec<&str> = net
        .vars()
        .iter()
        .map(|v| if v.ty == Type::Bool { "true" } else { "false" })
        .collect();
    format!(
        "{{\"processes\":[{}],\"vars\":{},\"bools\":[{}],\"clocks\":{}}}",
        processes.join(","),
        json_strings(net.vars().iter().map(|v| v.name.as_str())),
        bools.join(","),
        json_strings(net.clocks().iter().map(|c| c.name.as_str()))
    )
}

fn numbers(values: impl Iterator<Item = i64>) -> String {
    let v: Vec<String> = values.map(|x| x.to_string()).collect();
    format!("[{}]", v.join(","))
}

fn state_json(s: &State) -> String {
    format!(
        "{{\"locations\":{},\"vars\":{},\"clocks\":{}}}",
        numbers(s.locations.iter().map(|l| i64::from(l.0))),
        numbers(s.vars.iter().copied()),
        numbers(s.clocks.iter().copied())
    )
}

/// A trace: its states, and for each state after the first the
/// transition into it (its text and the edges taken, as `[process, edge]`).
fn trace_json(net: &Network, trace: &Trace) -> String {
    let states: Vec<String> = trace.states().map(state_json).collect();
    let steps: Vec<String> = trace
        .steps
        .iter()
        .map(|(t, _)| {
            let edges: Vec<String> = match t {
                Transition::Action { participants, .. } => participants
                    .iter()
                    .map(|q| format!("[{},{}]", q.process.0, q.edge.0))
                    .collect(),
                _ => Vec::new(),
            };
            format!(
                "{{\"text\":{},\"edges\":[{}]}}",
                json_string(&t.display(net).to_string()),
                edges.join(",")
            )
        })
        .collect();
    let lasso = trace
        .loop_start
        .map_or_else(|| "null".to_string(), |k| k.to_string());
    format!(
        "{{\"states\":[{}],\"steps\":[{}],\"loop\":{lasso}}}",
        states.join(","),
        steps.join(",")
    )
}

const PAGE_STYLE: &str = "\
body { font-family: system-ui, sans-serif; margin: 1.5em; color: #222; }
code { font-family: 'DejaVu Sans Mono', Menlo, Consolas, monospace; }
table.verdicts { border-collapse: collapse; }
table.verdicts td, table.verdicts th { border: 1px solid #ccc; padding: 0.25em 0.6em; text-align: left; vertical-align: top; }
tr.holds .verdict { color: #1b7a1b; font-weight: bold; }
tr.fails .verdict { color: #b00; font-weight: bold; }
tr.error .verdict { color: #b06000; font-weight: bold; }
.picture { overflow-x: auto; border: 1px solid #ddd; margin: 0.5em 0; }
.controls button { font-size: 1.1em; min-width: 2.2em; }
.controls .position { margin: 0 0.8em; }
section.trace { margin-bottom: 2em; }
section.trace.active h3 { color: #00788a; }
table.state { border-collapse: collapse; font-family: 'DejaVu Sans Mono', Menlo, Consolas, monospace; font-size: 0.9em; }
table.state td { padding: 0.1em 0.8em 0.1em 0; }
table.state tr.changed td { background: #ffe45c; }
p.transition { font-family: 'DejaVu Sans Mono', Menlo, Consolas, monospace; min-height: 1.2em; }
";

/// The step-through. It reads the model's names and the traces from the
/// JSON elements above it, and keeps the step of every trace in its
/// section's `data-step`; the address names the trace being stepped.
const SCRIPT: &str = r#""use strict";
(function () {
  const model = JSON.parse(document.getElementById("model").textContent);
  const traces = JSON.parse(document.getElementById("traces").textContent);
  const sections = Array.from(document.querySelectorAll("section.trace"));
  let active = 0;

  function valueText(v, x) { return model.bools[v] ? String(x !== 0) : String(x); }

  function row(table, name, value, changed) {
    const tr = table.insertRow();
    if (changed) tr.className = "changed";
    tr.insertCell().textContent = name;
    tr.insertCell().textContent = value;
  }

  function show(t) {
    const section = sections[t], trace = traces[t];
    const s = Number(section.dataset.step);
    const state = trace.states[s], before = s > 0 ? trace.states[s - 1] : null;
    section.querySelector(".step").textContent = String(s);
    section.querySelector("p.transition").textContent =
      s > 0 ? "into state " + s + ": " + trace.steps[s - 1].text : "the initial state";
    const table = section.querySelector("table.state");
    table.replaceChildren();
    model.processes.forEach(function (p, i) {
      row(table, p.name, p.locations[state.locations[i]],
          before !== null && before.locations[i] !== state.locations[i]);
    });
    model.vars.forEach(function (name, v) {
      row(table, name, valueText(v, state.vars[v]), before !== null && before.vars[v] !== state.vars[v]);
    });
    model.clocks.forEach(function (name, c) {
      row(table, name, String(state.clocks[c]), before !== null && before.clocks[c] !== state.clocks[c]);
    });
    section.querySelectorAll("rect.column").forEach(function (r) {
      const on = Number(r.dataset.first) <= s && s <= Number(r.dataset.last);
      r.classList.toggle("current", on);
    });
    if (t === active) {
      const automata = document.getElementById("automata");
      automata.querySelectorAll(".loc.current").forEach(function (e) { e.classList.remove("current"); });
      automata.querySelectorAll(".edge.taken").forEach(function (e) { e.classList.remove("taken"); });
      state.locations.forEach(function (l, p) {
        const e = document.getElementById("l-" + p + "-" + l);
        if (e) e.classList.add("current");
      });
      if (s > 0) {
        trace.steps[s - 1].edges.forEach(function (pe) {
          const e = document.getElementById("e-" + pe[0] + "-" + pe[1]);
          if (e) e.classList.add("taken");
        });
      }
    }
  }

  function fromAddress() {
    const m = /^#t=(\d+)&s=(\d+)$/.exec(window.location.hash);
    if (m && Number(m[1]) < traces.length) {
      active = Number(m[1]);
      const last = traces[active].states.length - 1;
      sections[active].dataset.step = String(Math.min(Number(m[2]), last));
    }
    sections.forEach(function (section, t) { section.classList.toggle("active", t === active); });
    sections.forEach(function (_, t) { show(t); });
  }

  function go(t, where) {
    const last = traces[t].states.length - 1;
    const s = Number(sections[t].dataset.step);
    const next = { first: 0, prev: Math.max(0, s - 1), next: Math.min(last, s + 1), last: last }[where];
    window.location.hash = "t=" + t + "&s=" + next;
  }

  sections.forEach(function (section, t) {
    section.querySelectorAll("button[data-go]").forEach(function (b) {
      b.addEventListener("click", function () { go(t, b.dataset.go); });
    });
  });
  document.addEventListener("keydown", function (e) {
    if (traces.length === 0) return;
    if (e.key === "ArrowRight") go(active, "next");
    if (e.key === "ArrowLeft") go(active, "prev");
  });
  window.addEventListener("hashchange", fromAddress);
  fromAddress();
  document.body.dataset.ready = "yes";
})();
"#;
