//! Model errors as text: where the fault happened, by name (the edge, its
//! guard or update), and the run that reaches it as a table.

use crate::model::{stmts_text, Network};
use crate::semantics::{Fault, FaultReport, FaultSite, Participant, Trace, Transition};

impl FaultReport {
    /// The report of `fault`, met in the last state of `trace`; its
    /// `Display` names the faulting edge and its guard or update with
    /// `net`'s names, and shows the run.
    pub fn new(net: &Network, fault: Fault, trace: Trace) -> FaultReport {
        let site = site_text(net, &fault.site);
        let table = trace.display(net).to_string();
        let shown = format!(
            "{}\n  at {site}\n  in the state reached after {} step(s):\n{}",
            fault.kind,
            trace.steps.len(),
            table
                .lines()
                .map(|l| format!("    {l}"))
                .collect::<Vec<_>>()
                .join("\n")
        );
        FaultReport::with_text(fault, trace, shown)
    }
}

/// Where the fault happened, by name.
fn site_text(net: &Network, site: &FaultSite) -> String {
    match site {
        FaultSite::Guard(part) => {
            let edge = Transition::Action {
                channel: None,
                participants: vec![part.clone()],
            };
            let guard = edge_of(net, part)
                .map(|e| {
                    let locals = select_names(net, part);
                    e.guard
                        .display(net)
                        .with_locals(&locals)
                        .boolean()
                        .to_string()
                })
                .unwrap_or_default();
            format!("the guard of edge `{}`: `{guard}`", edge.display(net))
        }
        FaultSite::Action(t) => {
            let mut text = format!("the transition `{}`", t.display(net));
            if let Transition::Action { participants, .. } = t {
                for part in participants {
                    let Some(e) = edge_of(net, part) else {
                        continue;
                    };
                    if e.update.is_empty() {
                        continue;
                    }
                    let locals = select_names(net, part);
                    let process = net
                        .processes()
                        .get(part.process.index())
                        .map_or("?", |p| p.name.as_str());
                    text += &format!(
                        ", update of {process}: `{}`",
                        stmts_text(net, &e.update, &locals)
                    );
                }
            }
            text += " (or the invariants of its targets)";
            text
        }
        FaultSite::Tick => "the invariants after a tick".to_string(),
        FaultSite::Query => "an atom of the query".to_string(),
    }
}

fn edge_of<'n>(net: &'n Network, part: &Participant) -> Option<&'n crate::model::Edge> {
    net.processes()
        .get(part.process.index())
        .and_then(|p| p.edges.get(part.edge.index()))
}

/// The names of an edge's frame slots that have one (its selects come first).
fn select_names(net: &Network, part: &Participant) -> Vec<String> {
    edge_of(net, part)
        .map(|e| e.selects.iter().map(|s| s.name.clone()).collect())
        .unwrap_or_default()
}
