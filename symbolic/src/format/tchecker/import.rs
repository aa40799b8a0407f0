//! Reading a TChecker file: the pest grammar matches it, each declaration
//! is checked against the names declared before it (TChecker's own rule),
//! attribute values become syntax trees with TChecker's typing (integer
//! terms, predicates, clock constraints), and sync vectors become channels.

use super::SKIP_ATTRIBUTE;
use crate::format::{FileQuery, ImportError, Model};
use crate::model::{ChannelKind, Direction, ModelError, NetworkBuilder};
use crate::syntax::ast;
use crate::syntax::ast::{BinOp, UnOp};
use pest::iterators::Pair;
use pest::Parser;
use std::collections::{BTreeMap, BTreeSet, HashMap};

#[derive(pest_derive::Parser)]
#[grammar = "format/tchecker/grammar.pest"]
struct Grammar;

/// Reads a model in TChecker's text format. See the [module docs](super)
/// for the mapping and what is rejected.
pub fn import(text: &str) -> Result<Model, ImportError> {
    check_nesting(text)?;
    let mut file = Grammar::parse(Rule::file, text).map_err(syntax_error)?;
    let mut reader = Reader::default();
    let decls: Vec<Pair<Rule>> = file.next().into_iter().flat_map(Pair::into_inner).collect();
    // TChecker reads attributes once the whole system is declared, so an
    // attribute may name a variable declared further down: the
    // declarations of names come first, then locations, edges and syncs.
    let (attributed, named): (Vec<_>, Vec<_>) = decls.into_iter().partition(|d| {
        matches!(
            d.as_rule(),
            Rule::location_decl | Rule::edge_decl | Rule::sync_decl
        )
    });
    for decl in named.into_iter().chain(attributed) {
        reader.declaration(decl)?;
    }
    reader.finish()
}

/// An error unless brackets nest at most
/// [`MAX_NESTING`](crate::syntax::MAX_NESTING) deep (`#` comments aside):
/// the reader recurses once per level, and so would every walk of the
/// trees it builds.
fn check_nesting(text: &str) -> Result<(), ImportError> {
    let limit = crate::syntax::MAX_NESTING;
    let mut depth = 0usize;
    for (k, line) in text.lines().enumerate() {
        let code = line.split('#').next().unwrap_or("");
        for (column, c) in code.chars().enumerate() {
            match c {
                '(' | '[' | '{' => depth += 1,
                ')' | ']' | '}' => depth = depth.saturating_sub(1),
                _ => continue,
            }
            if depth > limit {
                return Err(ImportError::Syntax {
                    line: k + 1,
                    column: column + 1,
                    message: format!("nested too deeply (the limit is {limit} levels)"),
                });
            }
        }
    }
    Ok(())
}

fn syntax_error(e: pest::error::Error<Rule>) -> ImportError {
    let (line, column) = match e.line_col {
        pest::error::LineColLocation::Pos(p) | pest::error::LineColLocation::Span(p, _) => p,
    };
    let message = match &e.variant {
        pest::error::ErrorVariant::ParsingError { positives, .. } if !positives.is_empty() => {
            let names: Vec<String> = positives.iter().map(describe).collect();
            format!("expected {}", names.join(" or "))
        }
        _ => "unexpected text".to_string(),
    };
    ImportError::Syntax {
        line,
        column,
        message,
    }
}

fn describe(rule: &Rule) -> String {
    match rule {
        Rule::ident | Rule::name => "an identifier".into(),
        Rule::integer | Rule::nat => "an integer".into(),
        Rule::expr => "an expression".into(),
        Rule::stmts => "a statement".into(),
        Rule::infix => "an operator".into(),
        Rule::attributes => "`{`".into(),
        Rule::constraint => "a synchronisation constraint `P@e`".into(),
        Rule::EOI => "the end of the file".into(),
        other => format!("{other:?}").replace('_', " "),
    }
}

// `Pair::line_col` looks the line up in the index pest keeps for the
// whole parse; `Position::line_col` would count from the start of the file
// on every call, which made reading a file quadratic in its length.
fn line_of(pair: &Pair<Rule>) -> usize {
    pair.line_col().0
}

fn column_of(pair: &Pair<Rule>) -> usize {
    pair.line_col().1
}

fn unsupported(line: usize, construct: &str, why: &str) -> ImportError {
    ImportError::Unsupported {
        line,
        construct: construct.to_string(),
        why: why.to_string(),
    }
}

fn model_error(line: usize, error: ModelError) -> ImportError {
    ImportError::Model { line, error }
}

fn invalid(pair: &Pair<Rule>, message: String) -> ImportError {
    ImportError::Syntax {
        line: line_of(pair),
        column: column_of(pair),
        message,
    }
}

fn integer(pair: &Pair<Rule>) -> Result<i64, ImportError> {
    pair.as_str()
        .parse()
        .map_err(|_| invalid(pair, format!("`{}` does not fit in 64 bits", pair.as_str())))
}

/// What a name of the file denotes, with its array size.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Kind {
    Int { size: i64 },
    Clock { size: i64 },
}

#[derive(Clone, Debug)]
struct LocationDecl {
    name: String,
    line: usize,
    initial: bool,
    committed: bool,
    urgent: bool,
    invariant: Option<ast::Expr>,
    labels: Vec<String>,
}

#[derive(Clone, Debug)]
struct EdgeDecl {
    line: usize,
    source: String,
    target: String,
    event: String,
    guard: Option<ast::Expr>,
    update: Vec<ast::Stmt>,
    skip: bool,
}

#[derive(Clone, Debug)]
struct ProcessDecl {
    name: String,
    line: usize,
    locations: Vec<LocationDecl>,
    edges: Vec<EdgeDecl>,
}

#[derive(Clone, Debug)]
struct SyncDecl {
    line: usize,
    /// (process index, event, weak)
    constraints: Vec<(usize, String, bool)>,
}

#[derive(Default)]
struct Reader {
    builder: NetworkBuilder,
    system_seen: bool,
    names: HashMap<String, Kind>,
    events: BTreeSet<String>,
    processes: Vec<ProcessDecl>,
    syncs: Vec<SyncDecl>,
    /// The line of each variable and clock declaration.
    decl_lines: HashMap<String, usize>,
    /// The tables of zeros of local arrays (see [`LocalArray`]): name and
    /// length.
    local_tables: BTreeMap<String, i64>,
    /// How many `if` and `while` blocks enclose the statements being read.
    block_depth: usize,
    /// The index in `processes` of each process, by name.
    process_indices: HashMap<String, usize>,
}

impl Reader {
    fn declaration(&mut self, decl: Pair<Rule>) -> Result<(), ImportError> {
        let line = line_of(&decl);
        if decl.as_rule() == Rule::EOI {
            return Ok(());
        }
        if !self.system_seen && decl.as_rule() != Rule::system_decl {
            return Err(invalid(
                &decl,
                "the `system` declaration must come first".into(),
            ));
        }
        let rule = decl.as_rule();
        let mut parts = decl.into_inner();
        match rule {
            Rule::system_decl => {
                if self.system_seen {
                    return Err(unsupported(
                        line,
                        "a second `system`",
                        "a file declares one system",
                    ));
                }
                self.system_seen = true;
            }
            Rule::process_decl => {
                let name = parts
                    .next()
                    .expect("grammar: process name")
                    .as_str()
                    .to_string();
                if self.process_index(&name).is_some() {
                    return Err(model_error(line, duplicate(&name)));
                }
                self.process_indices
                    .insert(name.clone(), self.processes.len());
                self.processes.push(ProcessDecl {
                    name,
                    line,
                    locations: Vec::new(),
                    edges: Vec::new(),
                });
            }
            Rule::event_decl => {
                let name = parts
                    .next()
                    .expect("grammar: event name")
                    .as_str()
                    .to_string();
                if !self.events.insert(name.clone()) {
                    return Err(model_error(line, duplicate(&name)));
                }
            }
            Rule::clock_decl | Rule::int_decl => self.variable(rule, line, parts)?,
            Rule::location_decl => self.location(line, parts)?,
            Rule::edge_decl => self.edge(line, parts)?,
            Rule::sync_decl => self.sync(line, parts)?,
            _ => unreachable!("grammar: only declarations at top level"),
        }
        Ok(())
    }

    fn process_index(&self, name: &str) -> Option<usize> {
        self.process_indices.get(name).copied()
    }

    fn process(&self, pair: &Pair<Rule>) -> Result<usize, ImportError> {
        self.process_index(pair.as_str())
            .ok_or_else(|| model_error(line_of(pair), unknown("process", pair.as_str())))
    }

    fn variable(
        &mut self,
        rule: Rule,
        line: usize,
        mut parts: pest::iterators::Pairs<Rule>,
    ) -> Result<(), ImportError> {
        let size_pair = parts.next().expect("grammar: size");
        let size = integer(&size_pair)?;
        if size < 1 {
            return Err(invalid(
                &size_pair,
                "an array has at least one element".into(),
            ));
        }
        let limit = crate::model::limits::MAX_ARRAY_LEN;
        if size > limit {
            return Err(invalid(
                &size_pair,
                format!("an array of {size} elements is more than the {limit} clocksmith allows"),
            ));
        }
        let (kind, name) = if rule == Rule::clock_decl {
            let name = parts
                .next()
                .expect("grammar: clock name")
                .as_str()
                .to_string();
            if size == 1 {
                self.builder.clock(&name);
            } else {
                for i in 0..size {
                    self.builder.clock(&format!("{name}[{i}]"));
                }
            }
            (Kind::Clock { size }, name)
        } else {
            let lo = integer(&parts.next().expect("grammar: min"))?;
            let hi = integer(&parts.next().expect("grammar: max"))?;
            let init = integer(&parts.next().expect("grammar: init"))?;
            let name = parts
                .next()
                .expect("grammar: int name")
                .as_str()
                .to_string();
            let at = "declaration".to_string();
            if lo > hi {
                let error = ModelError::EmptyRange { at, name, lo, hi };
                return Err(model_error(line, error));
            }
            if !(lo..=hi).contains(&init) {
                let error = ModelError::InitOutOfRange {
                    at,
                    name,
                    value: init,
                    lo,
                    hi,
                };
                return Err(model_error(line, error));
            }
            if size == 1 {
                self.builder.int(&name, lo, hi, init);
            } else {
                self.builder.int_array(&name, lo, hi, size, [init]);
            }
            (Kind::Int { size }, name)
        };
        if self.names.insert(name.clone(), kind).is_some() {
            return Err(model_error(line, duplicate(&name)));
        }
        self.decl_lines.insert(name, line);
        Ok(())
    }

    fn location(
        &mut self,
        line: usize,
        mut parts: pest::iterators::Pairs<Rule>,
    ) -> Result<(), ImportError> {
        let p = self.process(&parts.next().expect("grammar: process"))?;
        let name = parts
            .next()
            .expect("grammar: location")
            .as_str()
            .to_string();
        if self.processes[p].locations.iter().any(|l| l.name == name) {
            return Err(model_error(line, duplicate(&name)));
        }
        let mut loc = LocationDecl {
            name,
            line,
            initial: false,
            committed: false,
            urgent: false,
            invariant: None,
            labels: Vec::new(),
        };
        for attr in parts.flat_map(Pair::into_inner) {
            match attr.as_rule() {
                Rule::invariant_attr => {
                    if let Some(e) = attr.into_inner().next() {
                        loc.invariant = Some(within("invariant", self.condition(e, &[]))?);
                    }
                }
                Rule::flag_attr => {
                    let mut inner = attr.into_inner();
                    match inner.next().expect("grammar: flag").as_str() {
                        "initial" => loc.initial = true,
                        "committed" => loc.committed = true,
                        _ => loc.urgent = true,
                    }
                }
                Rule::labels_attr => {
                    loc.labels
                        .extend(attr.into_inner().map(|l| l.as_str().to_string()));
                }
                Rule::provided_attr | Rule::do_attr => {
                    return Err(unsupported(
                        line_of(&attr),
                        "this attribute on a location",
                        "`provided` and `do` belong to edges",
                    ))
                }
                // Unknown attributes are information for other tools; TChecker ignores them too.
                _ => {}
            }
        }
        self.processes[p].locations.push(loc);
        Ok(())
    }

    fn edge(
        &mut self,
        line: usize,
        mut parts: pest::iterators::Pairs<Rule>,
    ) -> Result<(), ImportError> {
        let p = self.process(&parts.next().expect("grammar: process"))?;
        let location = |pair: Pair<Rule>| {
            let name = pair.as_str();
            if self.processes[p].locations.iter().any(|l| l.name == name) {
                Ok(name.to_string())
            } else {
                Err(model_error(line_of(&pair), unknown("location", name)))
            }
        };
        let source = location(parts.next().expect("grammar: source"))?;
        let target = location(parts.next().expect("grammar: target"))?;
        let event_pair = parts.next().expect("grammar: event");
        let event = event_pair.as_str().to_string();
        if !self.events.contains(&event) {
            return Err(model_error(line, unknown("event", &event)));
        }
        let mut edge = EdgeDecl {
            line,
            source,
            target,
            event,
            guard: None,
            update: Vec::new(),
            skip: false,
        };
        for attr in parts.flat_map(Pair::into_inner) {
            match attr.as_rule() {
                Rule::provided_attr => {
                    if let Some(e) = attr.into_inner().next() {
                        edge.guard = Some(within("provided", self.condition(e, &[]))?);
                    }
                }
                Rule::do_attr => {
                    if let Some(s) = attr.into_inner().next() {
                        edge.update = within("do", self.statements(s, &mut Vec::new()))?;
                    }
                }
                Rule::other_attr
                    if attr.clone().into_inner().next().map(|k| k.as_str())
                        == Some(SKIP_ATTRIBUTE) =>
                {
                    edge.skip = true;
                }
                Rule::flag_attr | Rule::invariant_attr | Rule::labels_attr => {
                    return Err(unsupported(
                        line_of(&attr),
                        "this attribute on an edge",
                        "it belongs to locations",
                    ))
                }
                _ => {}
            }
        }
        self.processes[p].edges.push(edge);
        Ok(())
    }

    fn sync(
        &mut self,
        line: usize,
        parts: pest::iterators::Pairs<Rule>,
    ) -> Result<(), ImportError> {
        let mut constraints = Vec::new();
        for c in parts.filter(|c| c.as_rule() == Rule::constraint) {
            let mut inner = c.clone().into_inner();
            let p_pair = inner.next().expect("grammar: process");
            let p = self.process(&p_pair)?;
            let event = inner.next().expect("grammar: event").as_str().to_string();
            if !self.events.contains(&event) {
                return Err(model_error(line, unknown("event", &event)));
            }
            let weak = inner.next().is_some();
            if constraints.iter().any(|&(q, _, _)| q == p) {
                return Err(invalid(
                    &c,
                    format!(
                        "process `{}` appears twice in one sync vector",
                        self.processes[p].name
                    ),
                ));
            }
            constraints.push((p, event, weak));
        }
        self.syncs.push(SyncDecl { line, constraints });
        Ok(())
    }

    // --------------------------------------------------- building the network

    fn finish(mut self) -> Result<Model, ImportError> {
        if !self.system_seen {
            return Err(ImportError::Syntax {
                line: 1,
                column: 1,
                message: "expected the `system` declaration".into(),
            });
        }
        let channels = self.channels()?;
        let mut taken: BTreeSet<String> = self.names.keys().cloned().collect();
        let mut channel_names = Vec::new();
        for (k, channel) in channels.iter().enumerate() {
            let mut name = format!("sync{}", k + 1);
            while taken.contains(&name) {
                name.insert(0, '_');
            }
            taken.insert(name.clone());
            self.builder.channel(&name, channel.kind);
            channel_names.push(name);
        }
        for (zeros, &len) in &self.local_tables {
            self.builder.table(zeros, vec![0; len as usize]);
        }
        let mut queries = Vec::new();
        let mut labels: BTreeMap<String, (usize, Vec<String>)> = BTreeMap::new();
        let mut edge_lines = vec![Vec::new(); self.processes.len()];
        for (pi, p) in self.processes.iter().enumerate() {
            let a = self.builder.automaton(&p.name);
            // Several initial locations give several initial states.
            let Some(first) = p.locations.iter().position(|l| l.initial) else {
                return Err(model_error(
                    p.line,
                    ModelError::NoInitialLocation {
                        template: p.name.clone(),
                    },
                ));
            };
            for (li, l) in p.locations.iter().enumerate() {
                let spec = a.location(&l.name);
                if li == first {
                    spec.initial();
                } else if l.initial {
                    spec.also_initial();
                }
                if l.committed {
                    spec.committed();
                } else if l.urgent {
                    spec.urgent();
                }
                if let Some(inv) = &l.invariant {
                    spec.invariant(inv.clone());
                }
                for label in &l.labels {
                    let entry = labels.entry(label.clone()).or_insert((l.line, Vec::new()));
                    entry.1.push(format!("{}.{}", p.name, l.name));
                }
            }
            for e in p.edges.iter().filter(|e| !e.skip) {
                let vectors: Vec<(usize, Direction)> = channels
                    .iter()
                    .enumerate()
                    .filter_map(|(k, c)| c.direction(pi, &e.event).map(|d| (k, d)))
                    .collect();
                let mut add = |sync: Option<(usize, Direction)>| {
                    edge_lines[pi].push(e.line);
                    let spec = a.edge(&e.source, &e.target);
                    if let Some(g) = &e.guard {
                        spec.guard(g.clone());
                    }
                    if let Some((k, d)) = sync {
                        spec.sync_ast(ast::Expr::name(channel_names[k].clone()), d);
                    }
                    spec.update(e.update.clone());
                };
                if vectors.is_empty() {
                    add(None);
                }
                for v in vectors {
                    add(Some(v));
                }
            }
        }
        for (label, (line, locs)) in labels {
            queries.push(FileQuery::new(
                format!("E<> ({})", locs.join(" or ")),
                Some(format!("label {label}")),
                line,
            ));
        }
        let network = self.builder.build().map_err(|error| {
            let line = self.line_of_error(&error, &edge_lines);
            model_error(line, error)
        })?;
        Ok(Model { network, queries })
    }

    /// The line of the declaration a builder error is about, from its
    /// `at`: "process P, edge 3 (l0 -> l1)", "process P, invariant of
    /// location `l`", "global declaration of `x`", "template P, …".
    /// `edge_lines[p][k]` is the line of process `p`'s `k`-th built edge.
    fn line_of_error(&self, error: &ModelError, edge_lines: &[Vec<usize>]) -> usize {
        let first = self.processes.first().map_or(1, |p| p.line);
        let quoted = |s: &str| s.split('`').nth(1).map(str::to_string);
        if let ModelError::NoInitialLocation { template }
        | ModelError::TwoInitialLocations { template, .. } = error
        {
            return self
                .process_index(template)
                .map_or(first, |p| self.processes[p].line);
        }
        let Some(at) = error.at() else {
            return first;
        };
        if let Some(rest) = at.strip_prefix("global declaration") {
            return quoted(rest)
                .and_then(|n| self.decl_lines.get(&n).copied())
                .unwrap_or(first);
        }
        let Some(rest) = at
            .strip_prefix("process ")
            .or_else(|| at.strip_prefix("template "))
        else {
            return first;
        };
        let (name, rest) = rest.split_once(", ").unwrap_or((rest, ""));
        let Some(pi) = self.process_index(name) else {
            return first;
        };
        let process = &self.processes[pi];
        if let Some(r) = rest.strip_prefix("edge ") {
            let k: Option<usize> = r.split(' ').next().and_then(|k| k.parse().ok());
            return k
                .and_then(|k| edge_lines[pi].get(k).copied())
                .unwrap_or(process.line);
        }
        if rest.starts_with("invariant of") {
            return quoted(rest)
                .and_then(|n| process.locations.iter().find(|l| l.name == n))
                .map_or(process.line, |l| l.line);
        }
        process.line
    }

    /// Checks each sync vector and says how it becomes a channel.
    fn channels(&self) -> Result<Vec<VectorChannel>, ImportError> {
        let mut out = Vec::new();
        for s in &self.syncs {
            let strong: Vec<_> = s.constraints.iter().filter(|c| !c.2).collect();
            let weak: Vec<_> = s.constraints.iter().filter(|c| c.2).collect();
            let channel =
                match (strong.as_slice(), weak.len()) {
                    ([a, b], 0) => {
                        // The lower process sends, so that clocksmith's update
                        // order (sender first) is TChecker's (process order).
                        let (a, b) = if a.0 < b.0 { (a, b) } else { (b, a) };
                        VectorChannel {
                            kind: ChannelKind::BINARY,
                            sender: (a.0, a.1.clone()),
                            receivers: vec![(b.0, b.1.clone())],
                        }
                    }
                    (strong, 0) if strong.len() > 2 => {
                        // An n-way rendezvous; the lowest process sends, the
                        // others receive in process order: TChecker's order.
                        let mut parts: Vec<(usize, String)> =
                            strong.iter().map(|c| (c.0, c.1.clone())).collect();
                        parts.sort();
                        let sender = parts.remove(0);
                        VectorChannel {
                            kind: ChannelKind::RENDEZVOUS,
                            sender,
                            receivers: parts,
                        }
                    }
                    ([a], _) => {
                        let receivers: Vec<(usize, String)> =
                            weak.iter().map(|c| (c.0, c.1.clone())).collect();
                        for (q, f) in &receivers {
                            self.check_weak(s.line, *q, f)?;
                            if *q < a.0 {
                                self.check_order(s.line, (a.0, &a.1), (*q, f))?;
                            }
                        }
                        VectorChannel {
                            kind: ChannelKind::BROADCAST,
                            sender: (a.0, a.1.clone()),
                            receivers,
                        }
                    }
                    ([], _) => return Err(unsupported(
                        s.line,
                        "a sync vector of weak constraints only",
                        "it fires as soon as any one process can take part; clocksmith's channels \
                         need a sender",
                    )),
                    _ => {
                        return Err(unsupported(
                            s.line,
                            "a sync vector with two or more strong constraints and weak ones",
                            "clocksmith's channels are binary, broadcast (one sender, receivers \
                         that take part when they can) or rendezvous (all take part), not a \
                         rendezvous that others join when they can",
                        ))
                    }
                };
            out.push(channel);
        }
        Ok(out)
    }

    /// A weak participant's `e` edges must take part whenever it is at their
    /// source (TChecker's rule when their guards are true, and both readings
    /// of "enabled" otherwise only when a complement edge marked
    /// [`SKIP_ATTRIBUTE`] exists there), since a broadcast receiver whose
    /// guard is false stays out instead of blocking the sender.
    fn check_weak(&self, line: usize, q: usize, event: &str) -> Result<(), ImportError> {
        let p = &self.processes[q];
        for e in p.edges.iter().filter(|e| e.event == event && !e.skip) {
            let guarded = e
                .guard
                .as_ref()
                .is_some_and(|g| *g != ast::Expr::Bool(true));
            let completed = p
                .edges
                .iter()
                .any(|s| s.skip && s.event == event && s.source == e.source);
            if guarded && !completed {
                return Err(unsupported(
                    e.line,
                    "a guard on an edge of a weak synchronisation",
                    &format!(
                        "in the sync vector of line {line}, TChecker makes process `{}` take part \
                         whenever it has an `{event}` edge, and the guard false blocks the \
                         vector, while a clocksmith broadcast receiver with a false guard stays \
                         out; add `{SKIP_ATTRIBUTE}:` edges from `{}` whose guards complete the \
                         others, or move the guard to the strong side",
                        p.name, e.source
                    ),
                ));
            }
        }
        Ok(())
    }

    /// clocksmith runs the sender's update before the receivers'; TChecker
    /// runs them in process order. They agree unless the updates interfere.
    fn check_order(
        &self,
        line: usize,
        (s, se): (usize, &String),
        (r, re): (usize, &String),
    ) -> Result<(), ImportError> {
        let effects = |p: usize, ev: &String| {
            let mut reads = BTreeSet::new();
            let mut writes = BTreeSet::new();
            for e in self.processes[p].edges.iter().filter(|e| &e.event == ev) {
                stmt_effects(&e.update, &mut reads, &mut writes);
            }
            (reads, writes)
        };
        let (sr, sw) = effects(s, se);
        let (rr, rw) = effects(r, re);
        let clash = sw.iter().any(|n| rr.contains(n) || rw.contains(n))
            || rw.iter().any(|n| sr.contains(n));
        if clash {
            return Err(unsupported(
                line,
                "this sync vector's update order",
                &format!(
                    "TChecker runs the updates in process order (`{}` before `{}`), clocksmith \
                     runs the strong process's first, and these updates read or write the same \
                     variables",
                    self.processes[r].name, self.processes[s].name
                ),
            ));
        }
        Ok(())
    }

    // ---------------------------------------------- expressions and statements

    /// An expression used as a condition (guard, invariant, `if`).
    fn condition(&self, pair: Pair<Rule>, locals: &[Local]) -> Result<ast::Expr, ImportError> {
        let line = line_of(&pair);
        let text = pair.as_str().to_string();
        self.expr(pair, locals)?.into_bool(line, &text)
    }

    /// An expression used as an integer term.
    fn term(&self, pair: Pair<Rule>, locals: &[Local]) -> Result<ast::Expr, ImportError> {
        let line = line_of(&pair);
        let text = pair.as_str().to_string();
        self.expr(pair, locals)?.into_int(line, &text)
    }

    fn expr(&self, pair: Pair<Rule>, locals: &[Local]) -> Result<Typed, ImportError> {
        let items: Vec<Pair<Rule>> = pair.into_inner().collect();
        let mut parser = ExprParser {
            reader: self,
            locals,
            items,
            pos: 0,
        };
        Ok(parser.binary(0)?.0)
    }

    fn primary(&self, pair: Pair<Rule>, locals: &[Local]) -> Result<Typed, ImportError> {
        let line = line_of(&pair);
        match pair.as_rule() {
            Rule::nat => Ok(Typed::Int(ast::Expr::Int(integer(&pair)?))),
            Rule::paren => self.expr(pair.into_inner().next().expect("grammar: inner"), locals),
            Rule::if_expr => {
                let mut inner = pair.into_inner();
                let c = self.condition(inner.next().expect("grammar: cond"), locals)?;
                let a = self.term(inner.next().expect("grammar: then"), locals)?;
                let b = self.term(inner.next().expect("grammar: else"), locals)?;
                Ok(Typed::Int(ast::Expr::Cond(
                    Box::new(c),
                    Box::new(a),
                    Box::new(b),
                )))
            }
            Rule::lvalue => {
                let text = pair.as_str().to_string();
                let mut inner = pair.into_inner();
                let name = inner.next().expect("grammar: name").as_str().to_string();
                let index = inner.next();
                if let Some(local) = find_local(locals, &name) {
                    return match (&local.array, index) {
                        (None, None) => Ok(Typed::Int(ast::Expr::name(name))),
                        (Some(array), Some(i)) => {
                            let i = self.term(i, locals)?;
                            Ok(Typed::Int(array.read(&name, i, line)?))
                        }
                        (array, _) => Err(local_mismatch(line, &name, array.as_ref(), text)),
                    };
                }
                match self.names.get(&name) {
                    None => Err(model_error(line, unknown("variable or clock", &name))),
                    Some(Kind::Int { size }) => match index {
                        None if *size == 1 => Ok(Typed::Int(ast::Expr::name(name))),
                        Some(i) if *size > 1 => {
                            let i = self.term(i, locals)?;
                            Ok(Typed::Int(ast::Expr::name(name).index(i)))
                        }
                        // TChecker: "expression is not bool valued" (or
                        // not an integer) for a whole array.
                        None => Err(model_error(
                            line,
                            ModelError::TypeMismatch {
                                at: "attribute".into(),
                                expected:
                                    "a predicate or an integer term (an element `name[i]` of \
                                           an array)"
                                        .into(),
                                found: format!(
                                    "the array `{name}` of {size} integers without an index"
                                ),
                                expr: text.trim().to_string(),
                            },
                        )),
                        Some(_) => Err(model_error(
                            line,
                            ModelError::TypeMismatch {
                                at: "attribute".into(),
                                expected: "a scalar".into(),
                                found: format!("the integer `{name}` indexed"),
                                expr: text.trim().to_string(),
                            },
                        )),
                    },
                    Some(Kind::Clock { size }) => match index {
                        None if *size == 1 => Ok(Typed::Clock(name)),
                        Some(i) if *size > 1 => {
                            let i = self.term(i, locals)?;
                            match i {
                                ast::Expr::Int(k) if (0..*size).contains(&k) => {
                                    Ok(Typed::Clock(format!("{name}[{k}]")))
                                }
                                ast::Expr::Int(k) => Err(unsupported(
                                    line,
                                    "a clock index out of bounds",
                                    &format!("`{name}` has {size} clocks, index {k}"),
                                )),
                                _ => Err(unsupported(
                                    line,
                                    "a clock array indexed by a variable",
                                    "clocksmith's clocks are scalars; index clock arrays with \
                                     constants",
                                )),
                            }
                        }
                        _ => Err(model_error(
                            line,
                            ModelError::TypeMismatch {
                                at: "attribute".into(),
                                expected: "a scalar clock or a clock array element".into(),
                                found: text.clone(),
                                expr: text,
                            },
                        )),
                    },
                }
            }
            other => unreachable!("grammar: {other:?} is not a primary"),
        }
    }

    /// The local array `name[size]`: its size must be a constant.
    fn local_array(
        &mut self,
        name: &str,
        size: Pair<Rule>,
        locals: &[Local],
    ) -> Result<LocalArray, ImportError> {
        let line = line_of(&size);
        let text = size.as_str().trim().to_string();
        let size = match self.term(size, locals)? {
            ast::Expr::Int(n) if (1..=MAX_LOCAL_ELEMENTS).contains(&n) => n,
            ast::Expr::Int(n) => {
                return Err(unsupported(
                    line,
                    &format!("the local array `{name}` of {n} elements"),
                    &format!("a local array has 1 to {MAX_LOCAL_ELEMENTS} elements"),
                ))
            }
            _ => {
                return Err(unsupported(
                    line,
                    &format!("the local array `{name}` of size `{text}`"),
                    "the size of a local array must be an integer literal",
                ))
            }
        };
        // One table of zeros per name and length.
        let mut zeros = format!("{name}[]");
        let mut suffix = 1;
        while self.local_tables.get(&zeros).is_some_and(|&n| n != size) {
            suffix += 1;
            zeros = format!("{name}{suffix}[]");
        }
        self.local_tables.insert(zeros.clone(), size);
        Ok(LocalArray { size, zeros })
    }

    /// The local array element an assignment writes, with its index, when
    /// the target is one.
    fn local_target(
        &self,
        target: &Pair<Rule>,
        locals: &[Local],
    ) -> Result<Option<(LocalArray, LocalElement)>, ImportError> {
        let mut inner = target.clone().into_inner();
        let name = inner.next().expect("grammar: name").as_str();
        let Some(Local {
            array: Some(array), ..
        }) = find_local(locals, name)
        else {
            return Ok(None);
        };
        match inner.next() {
            Some(i) => {
                let index = self.term(i, locals)?;
                Ok(Some((array.clone(), (name.to_string(), index))))
            }
            None => Err(local_mismatch(
                line_of(target),
                name,
                Some(array),
                target.as_str().to_string(),
            )),
        }
    }

    fn statements(
        &mut self,
        pair: Pair<Rule>,
        locals: &mut Vec<Local>,
    ) -> Result<Vec<ast::Stmt>, ImportError> {
        // Blocks (`if`, `while`) nest at most MAX_NESTING deep: each level
        // is a recursion here and in every walk of the statements.
        self.block_depth += 1;
        let out = self.block(pair, locals);
        self.block_depth -= 1;
        out
    }

    fn block(
        &mut self,
        pair: Pair<Rule>,
        locals: &mut Vec<Local>,
    ) -> Result<Vec<ast::Stmt>, ImportError> {
        if self.block_depth > crate::syntax::MAX_NESTING {
            return Err(invalid(
                &pair,
                format!(
                    "nested too deeply (the limit is {} levels)",
                    crate::syntax::MAX_NESTING
                ),
            ));
        }
        let mut out = Vec::new();
        for s in pair.into_inner() {
            let line = line_of(&s);
            match s.as_rule() {
                Rule::nop_stmt => {}
                Rule::while_stmt => {
                    let mut inner = s.into_inner();
                    let cond = self.condition(inner.next().expect("grammar: cond"), locals)?;
                    let mut scope = locals.clone();
                    let body = self.statements(inner.next().expect("grammar: body"), &mut scope)?;
                    out.push(ast::Stmt::While {
                        cond,
                        body,
                        do_while: false,
                    });
                }
                Rule::if_stmt => {
                    let mut inner = s.into_inner();
                    let cond = self.condition(inner.next().expect("grammar: cond"), locals)?;
                    let mut scope = locals.clone();
                    let then = self.statements(inner.next().expect("grammar: then"), &mut scope)?;
                    let otherwise = match inner.next() {
                        Some(e) => {
                            let mut scope = locals.clone();
                            self.statements(
                                e.into_inner().next().expect("grammar: else"),
                                &mut scope,
                            )?
                        }
                        None => Vec::new(),
                    };
                    out.push(ast::Stmt::If {
                        cond,
                        then,
                        otherwise,
                    });
                }
                Rule::local_stmt => {
                    let mut inner = s.into_inner();
                    let name = inner.next().expect("grammar: local").as_str().to_string();
                    // TChecker rejects a local named as a global or as an
                    // earlier local of the same attribute.
                    if self.names.contains_key(&name) || find_local(locals, &name).is_some() {
                        return Err(model_error(line, duplicate(&name)));
                    }
                    match inner.next() {
                        Some(p) if p.as_rule() == Rule::local_size => {
                            let size = p.into_inner().next().expect("grammar: size");
                            let array = self.local_array(&name, size, locals)?;
                            out.extend(array.declaration(&name));
                            locals.push(Local {
                                name,
                                array: Some(array),
                            });
                        }
                        init => {
                            let value = match init {
                                None => ast::Expr::Int(0),
                                Some(p) => self
                                    .term(p.into_inner().next().expect("grammar: init"), locals)?,
                            };
                            locals.push(Local {
                                name: name.clone(),
                                array: None,
                            });
                            out.push(ast::Stmt::Let { name, value });
                        }
                    }
                }
                Rule::assign => {
                    let mut inner = s.into_inner();
                    let target_pair = inner.next().expect("grammar: target");
                    let value_pair = inner.next().expect("grammar: value");
                    let value_text = value_pair.as_str().to_string();
                    if let Some((array, index)) = self.local_target(&target_pair, locals)? {
                        let value = self.expr(value_pair, locals)?.into_int(line, &value_text)?;
                        out.push(array.write(index, value, line)?);
                        continue;
                    }
                    let target = self.primary(target_pair, locals)?;
                    let value = self.expr(value_pair, locals)?;
                    let (target, value) = match (target, value) {
                        (Typed::Int(t), value) => (t, value.into_int(line, &value_text)?),
                        // Clock copies `x = y` and `x = d + y` (clocksmith's `CopyClock`).
                        (Typed::Clock(c), Typed::Clock(y)) => {
                            (ast::Expr::name(c), ast::Expr::name(y))
                        }
                        (Typed::Clock(c), Typed::ClockSum(y, d)) => {
                            let negative = match &d {
                                ast::Expr::Int(k) => *k < 0,
                                ast::Expr::Unary(UnOp::Neg, k) => {
                                    matches!(**k, ast::Expr::Int(k) if k > 0)
                                }
                                _ => false,
                            };
                            if negative {
                                return Err(unsupported(
                                    line,
                                    "a clock copy with a negative offset",
                                    "clocksmith copies `x = d + y` with `d >= 0` only (a capped \
                                     `y` minus a constant is not known)",
                                ));
                            }
                            (ast::Expr::name(c), ast::Expr::name(y).binary(BinOp::Add, d))
                        }
                        (Typed::Clock(c), value) => {
                            (ast::Expr::name(c), value.into_int(line, &value_text)?)
                        }
                        _ => unreachable!("an lvalue is a variable or a clock"),
                    };
                    out.push(ast::Stmt::Assign {
                        target,
                        op: ast::AssignOp::Set,
                        value,
                    });
                }
                other => unreachable!("grammar: {other:?} is not a statement"),
            }
        }
        Ok(out)
    }
}

/// A local of a `do` attribute (`local i`, `local tmp[5]`), visible to the
/// statements after it in its block.
#[derive(Clone, Debug)]
struct Local {
    name: String,
    /// `Some` for an array.
    array: Option<LocalArray>,
}

/// An element of a local array: its array's name and the index.
type LocalElement = (String, ast::Expr);

fn find_local<'l>(locals: &'l [Local], name: &str) -> Option<&'l Local> {
    locals.iter().rev().find(|l| l.name == name)
}

/// The largest local array read: each element is a local of the update.
const MAX_LOCAL_ELEMENTS: i64 = 1 << 12;

/// A local array of an update, represented as UPPAAL's function-local
/// arrays are: one local per element, `tmp[0]`, …, `tmp[n-1]`, all 0 at
/// first (TChecker's initial value), and a global table of `n` zeros read
/// with a computed index, so that an index out of range is a model fault
/// as it is for the global arrays.
#[derive(Clone, Debug)]
struct LocalArray {
    size: i64,
    /// The table of zeros.
    zeros: String,
}

impl LocalArray {
    fn element(name: &str, k: i64) -> ast::Expr {
        ast::Expr::name(format!("{name}[{k}]"))
    }

    /// The statements declaring the elements of `name`.
    fn declaration(&self, name: &str) -> Vec<ast::Stmt> {
        (0..self.size)
            .map(|k| ast::Stmt::Let {
                name: format!("{name}[{k}]"),
                value: ast::Expr::Int(0),
            })
            .collect()
    }

    /// `zeros[i] == 0`: true when `i` is in range, a fault otherwise.
    fn in_range(&self, index: ast::Expr) -> ast::Expr {
        ast::Expr::name(self.zeros.clone())
            .index(index)
            .binary(BinOp::Eq, ast::Expr::Int(0))
    }

    /// A constant index out of range, found when the file is read (as the
    /// builder finds one into a global array).
    fn check_constant(
        &self,
        name: &str,
        index: &ast::Expr,
        line: usize,
    ) -> Result<(), ImportError> {
        match index {
            ast::Expr::Int(k) if !(0..self.size).contains(k) => Err(model_error(
                line,
                ModelError::ConstantEvaluation {
                    at: "attribute".into(),
                    expr: format!("{name}[{k}]"),
                    reason: format!(
                        "index {k} is out of bounds 0..{} of the local array `{name}`",
                        self.size
                    ),
                },
            )),
            _ => Ok(()),
        }
    }

    /// `name[index]`: the element itself for a constant index, else
    /// `zeros[i] == 0 ? (i == 0 ? name[0] : i == 1 ? … : name[n-1]) :
    /// name[0]`.
    fn read(&self, name: &str, index: ast::Expr, line: usize) -> Result<ast::Expr, ImportError> {
        self.check_constant(name, &index, line)?;
        if let ast::Expr::Int(k) = index {
            return Ok(Self::element(name, k));
        }
        let mut chain = Self::element(name, self.size - 1);
        for k in (0..self.size - 1).rev() {
            chain = ast::Expr::Cond(
                Box::new(index.clone().binary(BinOp::Eq, ast::Expr::Int(k))),
                Box::new(Self::element(name, k)),
                Box::new(chain),
            );
        }
        Ok(ast::Expr::Cond(
            Box::new(self.in_range(index)),
            Box::new(chain),
            Box::new(Self::element(name, 0)),
        ))
    }

    /// `name[index] = value`, as a case split on a computed index under
    /// the check that it is in range.
    fn write(
        &self,
        (name, index): LocalElement,
        value: ast::Expr,
        line: usize,
    ) -> Result<ast::Stmt, ImportError> {
        self.check_constant(&name, &index, line)?;
        let assign = |k: i64| ast::Stmt::Assign {
            target: Self::element(&name, k),
            op: ast::AssignOp::Set,
            value: value.clone(),
        };
        if let ast::Expr::Int(k) = index {
            return Ok(assign(k));
        }
        let mut chain = Vec::new();
        for k in (0..self.size).rev() {
            chain = vec![ast::Stmt::If {
                cond: index.clone().binary(BinOp::Eq, ast::Expr::Int(k)),
                then: vec![assign(k)],
                otherwise: chain,
            }];
        }
        Ok(ast::Stmt::If {
            cond: self.in_range(index),
            then: chain,
            otherwise: Vec::new(),
        })
    }
}

/// A local used against its kind: an array without an index, or a scalar
/// with one.
fn local_mismatch(
    line: usize,
    name: &str,
    array: Option<&LocalArray>,
    text: String,
) -> ImportError {
    let (expected, found) = match array {
        Some(a) => (
            "an element `name[i]` of the local array".to_string(),
            format!(
                "the local array `{name}` of {} integers without an index",
                a.size
            ),
        ),
        None => (
            "a scalar".to_string(),
            format!("the scalar local `{name}` indexed"),
        ),
    };
    model_error(
        line,
        ModelError::TypeMismatch {
            at: "attribute".into(),
            expected,
            found,
            expr: text,
        },
    )
}

/// How a sync vector becomes a channel: a binary channel from the first
/// strong process to the second, a rendezvous from the first strong process
/// to the others (three or more), or a broadcast from the strong one to the
/// weak ones.
struct VectorChannel {
    /// Binary, broadcast or rendezvous.
    kind: ChannelKind,
    sender: (usize, String),
    receivers: Vec<(usize, String)>,
}

impl VectorChannel {
    fn direction(&self, process: usize, event: &str) -> Option<Direction> {
        if self.sender.0 == process && self.sender.1 == event {
            Some(Direction::Send)
        } else if self
            .receivers
            .iter()
            .any(|(q, e)| *q == process && e == event)
        {
            Some(Direction::Receive)
        } else {
            None
        }
    }
}

/// An expression with TChecker's type.
#[derive(Clone, Debug)]
enum Typed {
    /// An integer term.
    Int(ast::Expr),
    /// A predicate (comparison, conjunction, negation).
    Bool(ast::Expr),
    /// A clock.
    Clock(String),
    /// A difference of clocks (only to be rejected, with its reason).
    ClockDiff,
    /// A clock plus an integer term (TChecker's `d + y`, also read as
    /// `y + d`): the value of a clock copy `x = d + y`, nothing else.
    ClockSum(String, ast::Expr),
}

impl Typed {
    fn into_bool(self, line: usize, text: &str) -> Result<ast::Expr, ImportError> {
        match self {
            Typed::Bool(e) => Ok(e),
            // TChecker: an integer term is true iff it is not 0.
            Typed::Int(e) => Ok(e.binary(BinOp::Ne, ast::Expr::Int(0))),
            _ => Err(model_error(line, clock_as_int(text))),
        }
    }

    fn into_int(self, line: usize, text: &str) -> Result<ast::Expr, ImportError> {
        match self {
            Typed::Int(e) => Ok(e),
            Typed::Bool(_) => Err(model_error(
                line,
                ModelError::TypeMismatch {
                    at: "attribute".into(),
                    expected: "an integer term".into(),
                    found: "a predicate".into(),
                    expr: text.into(),
                },
            )),
            _ => Err(model_error(line, clock_as_int(text))),
        }
    }
}

/// `result` with its errors placed in the attribute `key` (`provided`,
/// `invariant`, `do`) rather than in an attribute.
fn within<T>(key: &str, result: Result<T, ImportError>) -> Result<T, ImportError> {
    result.map_err(|mut e| {
        if let ImportError::Model {
            error:
                ModelError::TypeMismatch { at, .. }
                | ModelError::ConstantEvaluation { at, .. }
                | ModelError::ClockAsInteger { at, .. }
                | ModelError::UnknownName { at, .. }
                | ModelError::DuplicateName { at, .. },
            ..
        } = &mut e
        {
            if at == "attribute" || at == "declaration" {
                *at = format!("`{key}:` attribute");
            }
        }
        e
    })
}

fn clock_as_int(text: &str) -> ModelError {
    ModelError::ClockAsInteger {
        at: "attribute".into(),
        clock: text.to_string(),
    }
}

fn unknown(kind: &'static str, name: &str) -> ModelError {
    ModelError::UnknownName {
        at: "declaration".into(),
        kind,
        name: name.to_string(),
    }
}

fn duplicate(name: &str) -> ModelError {
    ModelError::DuplicateName {
        at: "declaration".into(),
        name: name.to_string(),
    }
}

/// Binding powers: `||` < `&&` < comparisons < `+ -` < `* / %`.
fn level(op: &str) -> u8 {
    match op {
        "||" => 1,
        "&&" => 2,
        "==" | "!=" | "<" | "<=" | ">=" | ">" => 3,
        "+" | "-" => 4,
        _ => 5,
    }
}

/// Precedence climbing over the flat operand/operator sequence of `expr`.
struct ExprParser<'r, 'i> {
    reader: &'r Reader,
    locals: &'r [Local],
    items: Vec<Pair<'i, Rule>>,
    pos: usize,
}

impl<'i> ExprParser<'_, 'i> {
    /// The expression from the current item on, and the depth of its tree,
    /// bounded by [`MAX_DEPTH`](crate::syntax::MAX_DEPTH) so that no walk of
    /// it can exhaust the stack.
    fn binary(&mut self, min: u8) -> Result<(Typed, usize), ImportError> {
        let (mut lhs, mut depth) = self.unary()?;
        while let Some(op) = self
            .items
            .get(self.pos)
            .filter(|p| p.as_rule() == Rule::infix)
        {
            let op = op.clone();
            let l = level(op.as_str());
            if l <= min {
                break;
            }
            self.pos += 1;
            let (rhs, rhs_depth) = self.binary(l)?;
            lhs = combine(&op, lhs, rhs)?;
            // `combine` adds at most two levels (`a != 0` for a term used
            // as a predicate).
            depth = bounded(&op, 2 + depth.max(rhs_depth))?;
        }
        Ok((lhs, depth))
    }

    /// A primary after its prefix operators, applied innermost first (a
    /// loop: thousands of `!` in a row must not recurse).
    fn unary(&mut self) -> Result<(Typed, usize), ImportError> {
        let first = self.pos;
        while self
            .items
            .get(self.pos)
            .is_some_and(|p| p.as_rule() == Rule::prefix)
        {
            self.pos += 1;
        }
        // The grammar puts a primary after the prefixes.
        let Some(item) = self.items.get(self.pos).cloned() else {
            let last = self.items.get(self.pos.saturating_sub(1));
            return Err(match last {
                Some(p) => invalid(p, "an operand is missing after this operator".into()),
                None => ImportError::Syntax {
                    line: 1,
                    column: 1,
                    message: "an expression is missing".into(),
                },
            });
        };
        self.pos += 1;
        // The operand as written, for the message (`x` in `! x`).
        let written = item.as_str().trim().to_string();
        let mut operand = self.reader.primary(item.clone(), self.locals)?;
        let mut depth = bounded(&item, typed_depth(&operand))?;
        for prefix in self.items[first..self.pos - 1].iter().rev() {
            let line = line_of(prefix);
            operand = match (prefix.as_str(), operand) {
                ("-", Typed::Int(e)) => Typed::Int(ast::Expr::Unary(UnOp::Neg, Box::new(e))),
                ("!", Typed::Int(e)) => Typed::Bool(e.binary(BinOp::Eq, ast::Expr::Int(0))),
                ("!", Typed::Bool(e)) => Typed::Bool(ast::Expr::Unary(UnOp::Not, Box::new(e))),
                (_, Typed::Clock(c)) => return Err(model_error(line, clock_as_int(&c))),
                _ => return Err(model_error(line, clock_as_int(&written))),
            };
            depth = bounded(prefix, depth + 1)?;
        }
        Ok((operand, depth))
    }
}

/// `depth`, or an error at `at` when it is past [`MAX_DEPTH`](crate::syntax::MAX_DEPTH).
fn bounded(at: &Pair<Rule>, depth: usize) -> Result<usize, ImportError> {
    let limit = crate::syntax::MAX_DEPTH;
    if depth > limit {
        return Err(invalid(
            at,
            format!("nested too deeply (the limit is {limit} levels)"),
        ));
    }
    Ok(depth)
}

/// The depth of the tree of `t`, capped just past
/// [`MAX_DEPTH`](crate::syntax::MAX_DEPTH).
fn typed_depth(t: &Typed) -> usize {
    let cap = crate::syntax::MAX_DEPTH;
    match t {
        Typed::Int(e) | Typed::Bool(e) => e.depth_up_to(cap),
        Typed::ClockSum(_, e) => 1 + e.depth_up_to(cap),
        Typed::Clock(_) | Typed::ClockDiff => 1,
    }
}

fn combine(op: &Pair<Rule>, lhs: Typed, rhs: Typed) -> Result<Typed, ImportError> {
    let line = line_of(op);
    let text = op.as_str();
    let bin = match text {
        "||" => BinOp::Or,
        "&&" => BinOp::And,
        "==" => BinOp::Eq,
        "!=" => BinOp::Ne,
        "<" => BinOp::Lt,
        "<=" => BinOp::Le,
        ">=" => BinOp::Ge,
        ">" => BinOp::Gt,
        "+" => BinOp::Add,
        "-" => BinOp::Sub,
        "*" => BinOp::Mul,
        "/" => BinOp::Div,
        _ => BinOp::Rem,
    };
    let diagonal = || {
        unsupported(
            line,
            "a diagonal clock constraint",
            "digital clocks are capped one by one, which is exact for `x ~ c` but not for \
             differences `x - y ~ c`",
        )
    };
    let mismatch = |what: &str| {
        model_error(
            line,
            ModelError::TypeMismatch {
                at: "attribute".into(),
                expected: what.into(),
                found: "another type".into(),
                expr: text.into(),
            },
        )
    };
    Ok(match bin {
        BinOp::And | BinOp::Or => {
            let l = lhs.into_bool(line, text)?;
            let r = rhs.into_bool(line, text)?;
            Typed::Bool(l.binary(bin, r))
        }
        op if op.is_comparison() => match (lhs, rhs) {
            (Typed::Int(a), Typed::Int(b)) => Typed::Bool(a.binary(op, b)),
            (Typed::Clock(x), Typed::Int(b)) => Typed::Bool(ast::Expr::name(x).binary(op, b)),
            (Typed::Int(a), Typed::Clock(x)) => {
                Typed::Bool(ast::Expr::name(x).binary(mirror(op), a))
            }
            (Typed::ClockDiff, _) | (_, Typed::ClockDiff) => return Err(diagonal()),
            (Typed::Clock(_), Typed::Clock(_)) => return Err(diagonal()),
            _ => {
                return Err(mismatch(
                    "two integer terms, or a clock and an integer term",
                ))
            }
        },
        op => match (lhs, rhs) {
            (Typed::Int(a), Typed::Int(b)) => Typed::Int(a.binary(op, b)),
            (Typed::Clock(_), Typed::Clock(_)) if op == BinOp::Sub => Typed::ClockDiff,
            (Typed::Clock(y), Typed::Int(d)) | (Typed::Int(d), Typed::Clock(y))
                if op == BinOp::Add =>
            {
                Typed::ClockSum(y, d)
            }
            (Typed::Clock(x), _) | (_, Typed::Clock(x)) => {
                return Err(model_error(line, clock_as_int(&x)))
            }
            _ => return Err(mismatch("integer terms")),
        },
    })
}

/// `a op x` is `x (mirror op) a`.
fn mirror(op: BinOp) -> BinOp {
    match op {
        BinOp::Lt => BinOp::Gt,
        BinOp::Le => BinOp::Ge,
        BinOp::Gt => BinOp::Lt,
        BinOp::Ge => BinOp::Le,
        other => other,
    }
}

/// The names an update reads and writes (array elements by array name).
fn stmt_effects(stmts: &[ast::Stmt], reads: &mut BTreeSet<String>, writes: &mut BTreeSet<String>) {
    fn expr_reads(e: &ast::Expr, reads: &mut BTreeSet<String>) {
        match e {
            ast::Expr::Name(p) => {
                reads.insert(p.name.clone());
            }
            ast::Expr::Index(a, i) => {
                expr_reads(a, reads);
                expr_reads(i, reads);
            }
            ast::Expr::Unary(_, a) => expr_reads(a, reads),
            ast::Expr::Binary(_, a, b) => {
                expr_reads(a, reads);
                expr_reads(b, reads);
            }
            ast::Expr::Cond(c, a, b) => {
                expr_reads(c, reads);
                expr_reads(a, reads);
                expr_reads(b, reads);
            }
            ast::Expr::Call(_, args) => args.iter().for_each(|a| expr_reads(a, reads)),
            ast::Expr::Quantified { range, body, .. } => {
                if let ast::QuantRange::Bounds(lo, hi) = range {
                    expr_reads(lo, reads);
                    expr_reads(hi, reads);
                }
                expr_reads(body, reads);
            }
            ast::Expr::Int(_) | ast::Expr::Bool(_) => {}
        }
    }
    for s in stmts {
        match s {
            ast::Stmt::Assign { target, value, .. } => {
                match target {
                    ast::Expr::Index(a, i) => {
                        if let ast::Expr::Name(p) = &**a {
                            writes.insert(p.name.clone());
                        }
                        expr_reads(i, reads);
                    }
                    ast::Expr::Name(p) => {
                        writes.insert(p.name.clone());
                    }
                    _ => {}
                }
                expr_reads(value, reads);
            }
            ast::Stmt::If {
                cond,
                then,
                otherwise,
            } => {
                expr_reads(cond, reads);
                stmt_effects(then, reads, writes);
                stmt_effects(otherwise, reads, writes);
            }
            ast::Stmt::Let { value, .. } => expr_reads(value, reads),
            ast::Stmt::For { body, .. } => stmt_effects(body, reads, writes),
            ast::Stmt::While { cond, body, .. } => {
                expr_reads(cond, reads);
                stmt_effects(body, reads, writes);
            }
            ast::Stmt::Call(_, args) => args.iter().for_each(|a| expr_reads(a, reads)),
            ast::Stmt::Return(e) => {
                if let Some(e) = e {
                    expr_reads(e, reads);
                }
            }
        }
    }
}
