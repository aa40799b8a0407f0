//! A [`Network`] as UPPAAL XML.
//!
//! The IR is instantiated per process. Processes that UPPAAL's `system P;`
//! would make of a template with parameters (`P(1)`, `P(2)`, … for every
//! argument in a range, see [`Group`]) become that template again, with
//! `const int[lo,hi]` parameters: what all of them do alike is written once,
//! an edge in which they differ once per process, guarded by the parameter
//! values that select it. They keep their names, so queries written for the
//! network run unchanged on the file. Every other process becomes a
//! parameterless template named after it (`Q(1)` → `Q_1`), and the system
//! line lists them all. Names that are not UPPAAL identifiers, or are
//! UPPAAL keywords, are renamed (a `_` and a number appended where needed),
//! and queries are translated with the same map. Updates UPPAAL's
//! assignment label cannot hold (`if`, `for`, locals) become a function of
//! the template, called from the label with the edge's select values.

use crate::format::ExportError;
use crate::model::{
    Builtin, ChannelId, ChannelRef, Direction, Expr, LValue, LocationKind, Network, ProcessId,
    Stmt, Type,
};
use crate::syntax::ast::{BinOp, UnOp};
use crate::syntax::{self, ast};
use std::collections::{HashMap, HashSet};
use std::fmt::Write;
use std::rc::Rc;

const FORMAT: &str = "UPPAAL";

type Result<T, E = ExportError> = std::result::Result<T, E>;

/// The processes, by priority level (`system A < B, C;`) when they have
/// levels of their own.
fn system_line(entries: &[(&str, i32)]) -> String {
    let mut levels: Vec<i32> = entries.iter().map(|(_, l)| *l).collect();
    levels.sort_unstable();
    levels.dedup();
    let groups: Vec<String> = levels
        .iter()
        .map(|&l| {
            let members: Vec<&str> = entries
                .iter()
                .filter(|(_, level)| *level == l)
                .map(|(n, _)| *n)
                .collect();
            members.join(", ")
        })
        .collect();
    groups.join(" < ")
}

fn unsupported(what: impl Into<String>) -> ExportError {
    ExportError::Unsupported {
        format: FORMAT,
        what: what.into(),
    }
}

/// Words UPPAAL reserves (in declarations, labels or queries).
const RESERVED: &[&str] = &[
    "A",
    "E",
    "U",
    "W",
    "R",
    "Pr",
    "and",
    "assign",
    "bool",
    "break",
    "broadcast",
    "case",
    "chan",
    "clock",
    "commit",
    "committed",
    "const",
    "continue",
    "control",
    "deadlock",
    "default",
    "do",
    "double",
    "else",
    "exists",
    "false",
    "for",
    "forall",
    "guard",
    "hybrid",
    "if",
    "imply",
    "inf",
    "init",
    "int",
    "meta",
    "not",
    "or",
    "priority",
    "process",
    "progress",
    "return",
    "scalar",
    "select",
    "simulate",
    "state",
    "string",
    "struct",
    "sum",
    "sup",
    "switch",
    "sync",
    "system",
    "trans",
    "true",
    "typedef",
    "urgent",
    "void",
    "while",
    "min",
    "max",
    "abs",
];

/// Gives out UPPAAL identifiers, unique among those it gave before and
/// those of the scope it is within.
#[derive(Clone, Debug, Default)]
struct Namer {
    taken: HashSet<String>,
    /// The names of the enclosing (global) scope, shared by every template
    /// scope rather than copied into each, which made exporting N
    /// processes (N global names) quadratic.
    outer: Rc<HashSet<String>>,
}

impl Namer {
    /// A namer for a scope within one whose names are `outer`.
    fn within(outer: &Rc<HashSet<String>>) -> Namer {
        Namer {
            taken: HashSet::new(),
            outer: Rc::clone(outer),
        }
    }

    fn is_taken(&self, name: &str) -> bool {
        self.taken.contains(name) || self.outer.contains(name)
    }

    fn name(&mut self, wanted: &str) -> String {
        let mut base: String = wanted
            .chars()
            .map(|c| if c.is_ascii_alphanumeric() { c } else { '_' })
            .collect();
        let base_trimmed = base.trim_end_matches('_').to_string();
        if !base_trimmed.is_empty() {
            base = base_trimmed;
        }
        if base.is_empty() || base.starts_with(|c: char| c.is_ascii_digit()) {
            base = format!("n_{base}");
        }
        let mut name = base.clone();
        let mut k = 1;
        while RESERVED.contains(&name.as_str()) || self.is_taken(&name) {
            name = format!("{base}_{k}");
            k += 1;
        }
        self.taken.insert(name.clone());
        name
    }
}

/// Names of the frame slots of an edge or function, and which hold booleans.
#[derive(Clone, Debug, Default)]
struct Frame {
    names: Vec<String>,
    bools: Vec<bool>,
    /// Whether `return` gives a boolean (in a function returning `bool`).
    returns_bool: bool,
}

/// The UPPAAL names of everything in the network.
struct Names {
    vars: Vec<String>,
    arrays: Vec<String>,
    clocks: Vec<String>,
    channels: Vec<String>,
    channel_arrays: Vec<String>,
    tables: Vec<String>,
    functions: Vec<String>,
    constants: Vec<String>,
    processes: Vec<String>,
    locations: Vec<Vec<String>>,
    /// Owner of each table, function, constant, channel and channel array
    /// (by prefix `P(1).`), `None` for globals.
    table_owner: Vec<Option<ProcessId>>,
    function_owner: Vec<Option<ProcessId>>,
    constant_owner: Vec<Option<ProcessId>>,
    channel_array_owner: Vec<Option<ProcessId>>,
    channel_owner: Vec<Option<ProcessId>>,
    /// Per process: the namer of its template scope.
    local_namers: Vec<Namer>,
    /// Original name → UPPAAL name, globals and per process, for queries.
    global_map: HashMap<String, String>,
    local_maps: Vec<HashMap<String, String>>,
    /// What each scope declares (`None`: the globals), so that writing the
    /// declarations of N processes does not scan the network N times.
    owned: HashMap<Option<ProcessId>, Owned>,
}

/// The indices, in id order, of what one scope declares.
#[derive(Debug, Default)]
struct Owned {
    constants: Vec<usize>,
    tables: Vec<usize>,
    vars: Vec<usize>,
    clocks: Vec<usize>,
    channels: Vec<usize>,
    channel_arrays: Vec<usize>,
    functions: Vec<usize>,
}

impl Owned {
    fn of(net: &Network, names: &Names) -> HashMap<Option<ProcessId>, Owned> {
        let mut owned: HashMap<Option<ProcessId>, Owned> = HashMap::new();
        for (i, owner) in names.constant_owner.iter().enumerate() {
            owned.entry(*owner).or_default().constants.push(i);
        }
        for (i, owner) in names.table_owner.iter().enumerate() {
            owned.entry(*owner).or_default().tables.push(i);
        }
        for (i, v) in net.vars().iter().enumerate() {
            owned.entry(v.owner).or_default().vars.push(i);
        }
        for (i, c) in net.clocks().iter().enumerate() {
            owned.entry(c.owner).or_default().clocks.push(i);
        }
        for (i, owner) in names.channel_owner.iter().enumerate() {
            owned.entry(*owner).or_default().channels.push(i);
        }
        for (i, owner) in names.channel_array_owner.iter().enumerate() {
            owned.entry(*owner).or_default().channel_arrays.push(i);
        }
        for (i, owner) in names.function_owner.iter().enumerate() {
            owned.entry(*owner).or_default().functions.push(i);
        }
        owned
    }
}

/// Writes `net` as an UPPAAL XML file with `queries` (in clocksmith's query
/// language) translated to UPPAAL's. See the [module docs](super).
///
/// Errors with [`ExportError::Unsupported`] when the network uses what
/// UPPAAL cannot express: a clock constraint other than a conjunct of a
/// guard or an invariant, `!=` on a clock, a lower bound on a clock in an
/// invariant, a clock guard on an urgent channel; or when a query is not
/// one of UPPAAL's forms (`A[] p`, `E<> p`, `A<> p`, `E[] p`, `p --> q`
/// with `p`, `q` free of temporal operators); or when the network has
/// parameters (see [`crate::format::export`]).
pub fn export(net: &Network, queries: &[&str]) -> Result<String> {
    crate::format::single_initial_state(net, crate::format::Format::Uppaal)?;
    let mut groups = groups(net);
    let names = Names::new(net, &mut groups);
    let mut w = Writer {
        net,
        names: &names,
        grouped: HashMap::new(),
    };
    let mut out = String::new();
    out.push_str("<?xml version=\"1.0\" encoding=\"utf-8\"?>\n");
    out.push_str("<!DOCTYPE nta PUBLIC '-//Uppaal Team//DTD Flat System 1.1//EN' 'http://www.it.uu.se/research/group/darts/uppaal/flat-1_2.dtd'>\n");
    out.push_str("<nta>\n");
    let globals = w.declarations(None)?;
    writeln!(out, "\t<declaration>{}</declaration>", escape(&globals)).ok();
    let mut system: Vec<(&str, i32)> = Vec::new();
    let mut grouped = HashMap::new();
    let mut pids = net.process_ids().peekable();
    while let Some(pid) = pids.next() {
        let group = groups.iter().find(|g| g.members[0] == pid);
        if let Some(g) = group {
            if let Some(text) = w.group_template(g)? {
                out.push_str(&text);
                system.push((&g.template, net.process(pid).priority));
                for m in &g.members {
                    grouped.insert(*m, g.template.clone());
                }
                // The other members are written with the first.
                let members: HashSet<ProcessId> = g.members.iter().copied().collect();
                while pids.next_if(|p| members.contains(p)).is_some() {}
                continue;
            }
        }
        out.push_str(&w.template(pid)?);
        system.push((&names.processes[pid.index()], net.process(pid).priority));
    }
    w.grouped = grouped;
    writeln!(
        out,
        "\t<system>system {};</system>",
        escape(&system_line(&system))
    )
    .ok();
    out.push_str("\t<queries>\n");
    for q in queries {
        let text = w.query(q)?;
        writeln!(
            out,
            "\t\t<query>\n\t\t\t<formula>{}</formula>\n\t\t\t<comment></comment>\n\t\t</query>",
            escape(&text)
        )
        .ok();
    }
    out.push_str("\t</queries>\n</nta>\n");
    Ok(out)
}

/// Escapes text for XML content and attributes (the five special
/// characters); the drawings' SVG uses it too.
pub(crate) fn escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            c => out.push(c),
        }
    }
    out
}

impl Names {
    /// The names of `net`'s items; a group whose template's name is taken
    /// (a keyword, say) is dropped, and the others get their parameters' names.
    fn new(net: &Network, groups: &mut Vec<Group>) -> Names {
        let owner_by_prefix = |name: &str| {
            net.process_ids().find(|p| {
                name.strip_prefix(net.process(*p).name.as_str())
                    .is_some_and(|r| r.starts_with('.'))
            })
        };
        let local_part = |name: &str, owner: Option<ProcessId>| match owner {
            Some(p) => name[net.process(p).name.len() + 1..].to_string(),
            None => name.to_string(),
        };
        let mut global = Namer::default();
        let n = net.processes().len();
        let mut names = Names {
            vars: vec![String::new(); net.vars().len()],
            arrays: Vec::new(),
            clocks: Vec::new(),
            channels: vec![String::new(); net.channels().len()],
            channel_arrays: Vec::new(),
            tables: Vec::new(),
            functions: Vec::new(),
            constants: Vec::new(),
            processes: Vec::new(),
            locations: Vec::new(),
            table_owner: net
                .tables()
                .iter()
                .map(|t| owner_by_prefix(&t.name))
                .collect(),
            function_owner: net
                .functions()
                .iter()
                .map(|f| owner_by_prefix(&f.name))
                .collect(),
            constant_owner: net
                .constants()
                .iter()
                .map(|c| owner_by_prefix(&c.name))
                .collect(),
            channel_array_owner: net
                .channel_arrays()
                .iter()
                .map(|c| owner_by_prefix(&c.name))
                .collect(),
            channel_owner: net
                .channels()
                .iter()
                .map(|c| owner_by_prefix(&c.name))
                .collect(),
            local_namers: vec![Namer::default(); n],
            global_map: HashMap::new(),
            local_maps: vec![HashMap::new(); n],
            owned: HashMap::new(),
        };
        // Process (template) names first: they are global identifiers; a
        // group's template keeps its own name, or the group is dropped.
        groups.retain(|g| global.name(&g.template) == g.template);
        for p in net.processes() {
            names.processes.push(global.name(&p.name));
        }
        for (i, p) in net.processes().iter().enumerate() {
            names
                .global_map
                .insert(p.name.clone(), names.processes[i].clone());
        }
        // Global names, then each template's locals avoiding them.
        let mut pending: Vec<(Option<ProcessId>, String, Slot)> = Vec::new();
        for (i, c) in net.constants().iter().enumerate() {
            pending.push((names.constant_owner[i], c.name.clone(), Slot::Constant(i)));
        }
        for (i, t) in net.tables().iter().enumerate() {
            pending.push((names.table_owner[i], t.name.clone(), Slot::Table(i)));
        }
        for (i, v) in net.vars().iter().enumerate() {
            if v.array.is_none() {
                pending.push((v.owner, v.name.clone(), Slot::Var(i)));
            }
        }
        for (i, a) in net.arrays().iter().enumerate() {
            pending.push((a.owner, a.name.clone(), Slot::Array(i)));
        }
        for (i, c) in net.clocks().iter().enumerate() {
            pending.push((c.owner, c.name.clone(), Slot::Clock(i)));
        }
        let in_array: HashSet<usize> = net
            .channel_arrays()
            .iter()
            .flat_map(|a| (0..a.len).map(move |k| (a.first.0 + k) as usize))
            .collect();
        for (i, c) in net.channels().iter().enumerate() {
            if !in_array.contains(&i) {
                pending.push((names.channel_owner[i], c.name.clone(), Slot::Channel(i)));
            }
        }
        for (i, a) in net.channel_arrays().iter().enumerate() {
            pending.push((
                names.channel_array_owner[i],
                a.name.clone(),
                Slot::ChannelArray(i),
            ));
        }
        for (i, f) in net.functions().iter().enumerate() {
            pending.push((names.function_owner[i], f.name.clone(), Slot::Function(i)));
        }
        names.arrays = vec![String::new(); net.arrays().len()];
        names.clocks = vec![String::new(); net.clocks().len()];
        names.channel_arrays = vec![String::new(); net.channel_arrays().len()];
        names.tables = vec![String::new(); net.tables().len()];
        names.functions = vec![String::new(); net.functions().len()];
        names.constants = vec![String::new(); net.constants().len()];
        for pass_local in [false, true] {
            if pass_local {
                // The globals are all named: each template scope avoids them.
                let outer = Rc::new(std::mem::take(&mut global.taken));
                for namer in names.local_namers.iter_mut() {
                    *namer = Namer::within(&outer);
                }
            }
            for (owner, full, slot) in &pending {
                if owner.is_some() != pass_local {
                    continue;
                }
                let local = local_part(full, *owner);
                let given = match owner {
                    None => {
                        let g = global.name(&local);
                        names.global_map.insert(full.clone(), g.clone());
                        g
                    }
                    Some(p) => {
                        let g = names.local_namers[p.index()].name(&local);
                        names.local_maps[p.index()].insert(local.clone(), g.clone());
                        g
                    }
                };
                match slot {
                    Slot::Constant(i) => names.constants[*i] = given,
                    Slot::Table(i) => names.tables[*i] = given,
                    Slot::Var(i) => names.vars[*i] = given,
                    Slot::Array(i) => names.arrays[*i] = given,
                    Slot::Clock(i) => names.clocks[*i] = given,
                    Slot::Channel(i) => names.channels[*i] = given,
                    Slot::ChannelArray(i) => names.channel_arrays[*i] = given,
                    Slot::Function(i) => names.functions[*i] = given,
                }
            }
        }
        // A group's parameters share its template's scope, in every member.
        for g in groups.iter_mut() {
            for k in 0..g.ranges.len() {
                let mut namer = names.local_namers[g.members[0].index()].clone();
                let mut name = namer.name(&format!("p{}", k + 1));
                while g
                    .members
                    .iter()
                    .any(|m| names.local_namers[m.index()].is_taken(&name))
                {
                    name = namer.name(&name);
                }
                for m in &g.members {
                    names.local_namers[m.index()].taken.insert(name.clone());
                }
                g.params.push(name);
            }
        }
        for (i, p) in net.processes().iter().enumerate() {
            // Locations share the template's scope with its declarations.
            let mut loc = names.local_namers[i].clone();
            names
                .locations
                .push(p.locations.iter().map(|l| loc.name(&l.name)).collect());
        }
        names.owned = Owned::of(net, &names);
        names
    }
}

#[derive(Clone, Copy, Debug)]
enum Slot {
    Constant(usize),
    Table(usize),
    Var(usize),
    Array(usize),
    Clock(usize),
    Channel(usize),
    ChannelArray(usize),
    Function(usize),
}

struct Writer<'a> {
    net: &'a Network,
    names: &'a Names,
    /// The processes written as members of a group, with its template's name.
    grouped: HashMap<ProcessId, String>,
}

impl Writer<'_> {
    // ------------------------------------------------------------ expressions

    fn is_bool(&self, e: &Expr, frame: &Frame) -> bool {
        match e {
            Expr::Var(v) => self.net.var(*v).ty == Type::Bool,
            Expr::Elem { array, .. } => self.net.var(self.net.array(*array).first).ty == Type::Bool,
            Expr::Local(l) => frame.bools.get(l.index()).copied().unwrap_or(false),
            Expr::ClockCmp { .. } | Expr::At { .. } => true,
            Expr::Unary(UnOp::Not, _) => true,
            Expr::Binary(op, ..) => op.is_comparison() || op.is_logical(),
            Expr::Cond(_, a, _) => self.is_bool(a, frame),
            Expr::Call { function, .. } => self.net.function(*function).returns == Some(Type::Bool),
            _ => false,
        }
    }

    /// `e` in UPPAAL's syntax; `boolean` when a boolean is expected (so that
    /// constants print as `true`/`false`).
    fn expr(&self, e: &Expr, frame: &Frame, boolean: bool) -> Result<String> {
        Ok(self.leveled(e, frame, boolean)?.0)
    }

    /// `e` as text and the binding level of its outermost operator (see
    /// [`level`]), so that callers add only the parentheses C needs.
    fn leveled(&self, e: &Expr, frame: &Frame, boolean: bool) -> Result<(String, u8)> {
        // `e` as an operand that must bind at least as tightly as `min`.
        let sub = |x: &Expr, b: bool, min: u8| -> Result<String> {
            let (text, l) = self.leveled(x, frame, b)?;
            Ok(if l < min { format!("({text})") } else { text })
        };
        Ok(match e {
            Expr::Const(0) if boolean => ("false".into(), level::ATOM),
            Expr::Const(1) if boolean => ("true".into(), level::ATOM),
            Expr::Const(v) if *v < 0 => (v.to_string(), level::UNARY),
            Expr::Const(v) => (v.to_string(), level::ATOM),
            Expr::Var(v) => (self.var_name(*v), level::ATOM),
            Expr::Elem { array, index } => (
                format!(
                    "{}[{}]",
                    self.names.arrays[array.index()],
                    self.expr(index, frame, false)?
                ),
                level::ATOM,
            ),
            Expr::Table { table, index } => (
                format!(
                    "{}[{}]",
                    self.names.tables[table.index()],
                    self.expr(index, frame, false)?
                ),
                level::ATOM,
            ),
            Expr::Local(l) => (
                frame
                    .names
                    .get(l.index())
                    .cloned()
                    .ok_or_else(|| unsupported(format!("frame slot {l} without a name")))?,
                level::ATOM,
            ),
            Expr::ClockCmp { clock, op, bound } => (
                format!(
                    "{} {} {}",
                    self.names.clocks[clock.index()],
                    op.symbol(),
                    sub(bound, false, level::ADD)?
                ),
                level::CMP,
            ),
            Expr::At { process, location } => (
                format!(
                    "{}.{}",
                    self.names.processes[process.index()],
                    self.names.locations[process.index()][location.index()]
                ),
                level::ATOM,
            ),
            // Always parenthesised: `--3` would be a decrement.
            Expr::Unary(UnOp::Neg, a) => {
                (format!("-({})", self.expr(a, frame, false)?), level::UNARY)
            }
            Expr::Unary(UnOp::Not, a) => {
                (format!("!{}", sub(a, true, level::UNARY)?), level::UNARY)
            }
            Expr::Unary(UnOp::BitNot, a) => {
                (format!("~{}", sub(a, false, level::UNARY)?), level::UNARY)
            }
            Expr::Binary(BinOp::Imply, a, b) => (
                format!(
                    "!{} || {}",
                    sub(a, true, level::UNARY)?,
                    sub(b, true, level::AND)?
                ),
                level::OR,
            ),
            Expr::Binary(op, a, b) => {
                let (ba, bb) = if op.is_logical() {
                    (true, true)
                } else if matches!(op, BinOp::Eq | BinOp::Ne) {
                    let either = self.is_bool(a, frame) || self.is_bool(b, frame);
                    (either, either)
                } else {
                    (false, false)
                };
                let l = level::of(*op);
                // Left-associative, except comparisons, which do not chain,
                // and the bitwise operators, parenthesised on both sides
                // since C's levels for them are not the exporter's.
                let left = if op.is_comparison() || op.is_bitwise() {
                    l + 1
                } else {
                    l
                };
                (
                    format!(
                        "{} {} {}",
                        sub(a, ba, left)?,
                        op.symbol(),
                        sub(b, bb, l + 1)?
                    ),
                    l,
                )
            }
            Expr::Cond(c, a, b) => {
                let branch = boolean || self.is_bool(a, frame) || self.is_bool(b, frame);
                (
                    format!(
                        "{} ? {} : {}",
                        sub(c, true, level::OR)?,
                        sub(a, branch, level::OR)?,
                        sub(b, branch, level::COND)?
                    ),
                    level::COND,
                )
            }
            Expr::Builtin(f, args) => {
                let a: Vec<String> = args
                    .iter()
                    .map(|x| sub(x, false, level::ADD))
                    .collect::<Result<_>>()?;
                let text = match (f, a.as_slice()) {
                    (Builtin::Min, [x, y]) => format!("{x} < {y} ? {x} : {y}"),
                    (Builtin::Max, [x, y]) => format!("{x} > {y} ? {x} : {y}"),
                    (Builtin::Abs, [x]) => format!("{x} < 0 ? -({x}) : {x}"),
                    _ => return Err(unsupported(format!("`{f:?}` with {} arguments", a.len()))),
                };
                (text, level::COND)
            }
            Expr::Call { function, args } => {
                let f = self.net.function(*function);
                let mut a = Vec::new();
                for (x, (_, ty)) in args.iter().zip(&f.params) {
                    a.push(self.expr(x, frame, *ty == Type::Bool)?);
                }
                (
                    format!(
                        "{}({})",
                        self.names.functions[function.index()],
                        a.join(", ")
                    ),
                    level::ATOM,
                )
            }
        })
    }

    /// A scalar's name, or an array element's `a[k]`.
    fn var_name(&self, v: crate::model::VarId) -> String {
        match self.net.var(v).array {
            Some(a) => format!(
                "{}[{}]",
                self.names.arrays[a.index()],
                v.0 - self.net.array(a).first.0
            ),
            None => self.names.vars[v.index()].clone(),
        }
    }

    /// Whether `e` compares a clock anywhere.
    fn has_clock(e: &Expr) -> bool {
        let mut found = false;
        e.visit(&mut |x| found |= matches!(x, Expr::ClockCmp { .. }));
        found
    }

    /// `chan priority …;` for the channels with a level of their own, the
    /// others at `default`.
    fn channel_priorities(&self) -> Result<String> {
        let (net, n) = (self.net, self.names);
        let mut levels: Vec<i32> = net.channels().iter().map(|c| c.priority).collect();
        levels.push(0);
        levels.sort_unstable();
        levels.dedup();
        let name = |i: usize| -> Result<String> {
            if !n.channels[i].is_empty() {
                if n.channel_owner[i].is_some() {
                    return Err(unsupported(format!(
                        "a priority on the template-local channel `{}` (UPPAAL's `chan priority` is global)",
                        net.channels()[i].name
                    )));
                }
                return Ok(n.channels[i].clone());
            }
            for (k, a) in net.channel_arrays().iter().enumerate() {
                let first = a.first.index();
                if (first..first + a.len as usize).contains(&i) {
                    if n.channel_array_owner[k].is_some() {
                        return Err(unsupported(format!(
                            "a priority on the template-local channel `{}` (UPPAAL's `chan priority` is global)",
                            net.channels()[i].name
                        )));
                    }
                    return Ok(format!("{}[{}]", n.channel_arrays[k], i - first));
                }
            }
            Err(unsupported(format!(
                "the channel `{}`",
                net.channels()[i].name
            )))
        };
        let mut groups = Vec::new();
        for l in levels {
            let mut members = Vec::new();
            if l == 0 {
                members.push("default".to_string());
            } else {
                for (i, c) in net.channels().iter().enumerate() {
                    if c.priority == l {
                        members.push(name(i)?);
                    }
                }
            }
            groups.push(members.join(", "));
        }
        Ok(format!("chan priority {};\n", groups.join(" < ")))
    }

    /// A guard or invariant: a conjunction whose clock constraints are
    /// conjuncts of their own, as UPPAAL requires.
    fn constraint(&self, e: &Expr, frame: &Frame, what: &str, invariant: bool) -> Result<String> {
        let mut conjuncts = Vec::new();
        flatten_and(e, &mut conjuncts);
        let mut parts = Vec::new();
        for c in conjuncts {
            if let Expr::ClockCmp { op, .. } = c {
                let ok = if invariant {
                    matches!(op, BinOp::Lt | BinOp::Le)
                } else {
                    *op != BinOp::Ne
                };
                if !ok {
                    return Err(unsupported(format!(
                        "the clock constraint `{}` in {what} (UPPAAL allows {} there)",
                        c.display(self.net),
                        if invariant {
                            "only upper bounds `x <= e`, `x < e`"
                        } else {
                            "no `!=` on clocks"
                        }
                    )));
                }
            } else if Self::has_clock(c) {
                return Err(unsupported(format!(
                    "`{}` in {what}: UPPAAL allows clock constraints only as conjuncts",
                    c.display(self.net)
                )));
            }
            let (text, l) = self.leveled(c, frame, true)?;
            parts.push(if l <= level::OR {
                format!("({text})")
            } else {
                text
            });
        }
        Ok(parts.join(" && "))
    }

    fn no_clock_tests(&self, stmts: &[Stmt], what: &str) -> Result<()> {
        let mut bad = false;
        for s in stmts {
            s.visit_exprs(&mut |e| bad |= Self::has_clock(e));
            if let Stmt::If {
                then, otherwise, ..
            } = s
            {
                self.no_clock_tests(then, what)?;
                self.no_clock_tests(otherwise, what)?;
            }
            if let Stmt::For { body, .. } | Stmt::While { body, .. } = s {
                self.no_clock_tests(body, what)?;
            }
        }
        if bad {
            return Err(unsupported(format!(
                "a clock constraint in {what} (UPPAAL tests clocks only in guards and invariants)"
            )));
        }
        Ok(())
    }

    fn lvalue(&self, t: &LValue, frame: &Frame) -> Result<(String, bool)> {
        Ok(match t {
            LValue::Var(v) => (self.var_name(*v), self.net.var(*v).ty == Type::Bool),
            LValue::Elem { array, index } => (
                format!(
                    "{}[{}]",
                    self.names.arrays[array.index()],
                    self.expr(index, frame, false)?
                ),
                self.net.var(self.net.array(*array).first).ty == Type::Bool,
            ),
            LValue::Local(l) => (
                frame.names.get(l.index()).cloned().unwrap_or_default(),
                frame.bools.get(l.index()).copied().unwrap_or(false),
            ),
        })
    }

    /// Statements as C, one per line, indented by `indent` tabs.
    fn stmts(&self, stmts: &[Stmt], frame: &Frame, indent: usize, out: &mut String) -> Result<()> {
        let pad = "\t".repeat(indent);
        for s in stmts {
            match s {
                Stmt::Assign { target, value } => {
                    let (t, b) = self.lvalue(target, frame)?;
                    writeln!(out, "{pad}{t} = {};", self.expr(value, frame, b)?).ok();
                }
                Stmt::Reset { clock, value } => {
                    writeln!(
                        out,
                        "{pad}{} = {};",
                        self.names.clocks[clock.index()],
                        self.expr(value, frame, false)?
                    )
                    .ok();
                }
                Stmt::CopyClock { clock, source, .. } => {
                    return Err(unsupported(format!(
                        "the clock copy `{} = {} + ...`: the UPPAAL export writes clock \
                         resets to integer values only",
                        self.names.clocks[clock.index()],
                        self.names.clocks[source.index()]
                    )));
                }
                Stmt::If {
                    cond,
                    then,
                    otherwise,
                } => {
                    writeln!(out, "{pad}if ({}) {{", self.expr(cond, frame, true)?).ok();
                    self.stmts(then, frame, indent + 1, out)?;
                    if otherwise.is_empty() {
                        writeln!(out, "{pad}}}").ok();
                    } else {
                        writeln!(out, "{pad}}} else {{").ok();
                        self.stmts(otherwise, frame, indent + 1, out)?;
                        writeln!(out, "{pad}}}").ok();
                    }
                }
                Stmt::For {
                    local,
                    lo,
                    hi,
                    body,
                } => {
                    // An empty range runs the body never; UPPAAL rejects the empty type.
                    if lo <= hi {
                        let name = frame.names.get(local.index()).cloned().unwrap_or_default();
                        writeln!(out, "{pad}for ({name} : int[{lo},{hi}]) {{").ok();
                        self.stmts(body, frame, indent + 1, out)?;
                        writeln!(out, "{pad}}}").ok();
                    }
                }
                Stmt::While {
                    cond,
                    body,
                    do_while: false,
                } => {
                    writeln!(out, "{pad}while ({}) {{", self.expr(cond, frame, true)?).ok();
                    self.stmts(body, frame, indent + 1, out)?;
                    writeln!(out, "{pad}}}").ok();
                }
                Stmt::While {
                    cond,
                    body,
                    do_while: true,
                } => {
                    writeln!(out, "{pad}do {{").ok();
                    self.stmts(body, frame, indent + 1, out)?;
                    writeln!(out, "{pad}}} while ({});", self.expr(cond, frame, true)?).ok();
                }
                Stmt::Call { function, args } => {
                    let e = Expr::Call {
                        function: *function,
                        args: args.clone(),
                    };
                    writeln!(out, "{pad}{};", self.expr(&e, frame, false)?).ok();
                }
                Stmt::Return(v) => match v {
                    Some(e) => {
                        let b = frame.returns_bool || self.is_bool(e, frame);
                        writeln!(out, "{pad}return {};", self.expr(e, frame, b)?).ok();
                    }
                    None => {
                        writeln!(out, "{pad}return;").ok();
                    }
                },
            }
        }
        Ok(())
    }

    /// Names and types for a frame of `size` slots whose first ones are
    /// named `fixed`; the others get fresh names from `namer`. Returns the
    /// frame and the slots declared by `for` loops (not to be declared again).
    fn frame(
        &self,
        fixed: &[(String, bool)],
        size: usize,
        body: &[Stmt],
        namer: &mut Namer,
    ) -> (Frame, HashSet<usize>) {
        let mut frame = Frame::default();
        for (n, b) in fixed {
            frame.names.push(n.clone());
            frame.bools.push(*b);
        }
        for k in fixed.len()..size {
            frame.names.push(namer.name(&format!("l{k}")));
            frame.bools.push(false);
        }
        let mut loops = HashSet::new();
        self.type_slots(body, &mut frame, &mut loops);
        (frame, loops)
    }

    fn type_slots(&self, body: &[Stmt], frame: &mut Frame, loops: &mut HashSet<usize>) {
        for s in body {
            match s {
                Stmt::Assign {
                    target: LValue::Local(l),
                    value,
                } => {
                    let b = self.is_bool(value, frame);
                    if let Some(slot) = frame.bools.get_mut(l.index()) {
                        *slot |= b;
                    }
                }
                Stmt::If {
                    then, otherwise, ..
                } => {
                    self.type_slots(then, frame, loops);
                    self.type_slots(otherwise, frame, loops);
                }
                Stmt::For { local, body, .. } => {
                    loops.insert(local.index());
                    self.type_slots(body, frame, loops);
                }
                Stmt::While { body, .. } => self.type_slots(body, frame, loops),
                _ => {}
            }
        }
    }

    fn function_text(
        &self,
        name: &str,
        returns: Option<Type>,
        params: &[(String, Type)],
        frame_size: usize,
        body: &[Stmt],
        namer: &Namer,
    ) -> Result<String> {
        let mut namer = namer.clone();
        let fixed: Vec<(String, bool)> = params
            .iter()
            .map(|(n, t)| (namer.name(n), *t == Type::Bool))
            .collect();
        let (mut frame, loops) = self.frame(&fixed, frame_size, body, &mut namer);
        frame.returns_bool = returns == Some(Type::Bool);
        let ty = |t: Option<Type>| match t {
            None => "void",
            Some(Type::Int) => "int",
            Some(Type::Bool) => "bool",
        };
        let mut out = String::new();
        let ps: Vec<String> = fixed
            .iter()
            .zip(params)
            .map(|((n, _), (_, t))| format!("{} {n}", ty(Some(*t))))
            .collect();
        writeln!(out, "{} {name}({}) {{", ty(returns), ps.join(", ")).ok();
        for k in params.len()..frame_size {
            if !loops.contains(&k) {
                let (t, v) = if frame.bools[k] {
                    ("bool", "false")
                } else {
                    ("int", "0")
                };
                writeln!(out, "\t{t} {} = {v};", frame.names[k]).ok();
            }
        }
        self.stmts(body, &frame, 1, &mut out)?;
        out.push_str("}\n");
        Ok(out)
    }

    // ----------------------------------------------------------- declarations

    /// The declarations of the globals (`None`) or of one process.
    fn declarations(&self, owner: Option<ProcessId>) -> Result<String> {
        let net = self.net;
        let n = self.names;
        let mut out = String::new();
        let namer = match owner {
            Some(p) => n.local_namers[p.index()].clone(),
            None => Namer::default(),
        };
        let empty = Owned::default();
        let owned = n.owned.get(&owner).unwrap_or(&empty);
        for &i in &owned.constants {
            let c = &net.constants()[i];
            writeln!(out, "const int {} = {};", n.constants[i], c.value).ok();
        }
        for &i in &owned.tables {
            let t = &net.tables()[i];
            let v: Vec<String> = t.values.iter().map(i64::to_string).collect();
            writeln!(
                out,
                "const int {}[{}] = {{{}}};",
                n.tables[i],
                t.values.len(),
                v.join(", ")
            )
            .ok();
        }
        // In id order, arrays at their first element: a file read back in
        // declares the variables with the same ids.
        for &i in &owned.vars {
            let v = &net.vars()[i];
            match v.array {
                None => {
                    let decl = match v.ty {
                        Type::Bool => format!("bool {} = {};\n", n.vars[i], v.init != 0),
                        Type::Int => {
                            format!("int[{},{}] {} = {};\n", v.lo, v.hi, n.vars[i], v.init)
                        }
                    };
                    out.push_str(&decl);
                }
                Some(a) if net.array(a).first.index() == i => {
                    out.push_str(&self.array_decl(a.index()));
                }
                Some(_) => {}
            }
        }
        for &i in &owned.clocks {
            writeln!(out, "clock {};", n.clocks[i]).ok();
        }
        let kind = |k: crate::model::ChannelKind| match (k.urgent, k.broadcast) {
            (false, false) => "chan",
            (false, true) => "broadcast chan",
            (true, false) => "urgent chan",
            (true, true) => "urgent broadcast chan",
        };
        // Checked once, with the globals, which are written first.
        for (i, c) in net.channels().iter().enumerate() {
            // An unused one is a plain `chan` (nothing synchronises on it).
            if owner.is_none() && c.kind.rendezvous && synchronises_on(net, ChannelId(i as u32)) {
                return Err(unsupported(format!(
                    "the rendezvous channel `{}`: UPPAAL's channels are binary or broadcast",
                    c.name
                )));
            }
        }
        for &i in &owned.channels {
            let c = &net.channels()[i];
            if !n.channels[i].is_empty() {
                writeln!(out, "{} {};", kind(c.kind), n.channels[i]).ok();
            }
        }
        for &i in &owned.channel_arrays {
            let a = &net.channel_arrays()[i];
            let k = net.channel(a.first).kind;
            writeln!(out, "{} {}[{}];", kind(k), n.channel_arrays[i], a.len).ok();
        }
        if owner.is_none() && net.channels().iter().any(|c| c.priority != 0) {
            out.push_str(&self.channel_priorities()?);
        }
        for &i in &owned.functions {
            let f = &net.functions()[i];
            self.no_clock_tests(&f.body, &format!("function `{}`", f.name))?;
            out.push_str(&self.function_text(
                &n.functions[i],
                f.returns,
                &f.params,
                f.frame,
                &f.body,
                &namer,
            )?);
        }
        Ok(out)
    }

    fn array_decl(&self, i: usize) -> String {
        let net = self.net;
        let a = &net.arrays()[i];
        let first = net.var(a.first);
        let inits: Vec<String> = (0..a.len)
            .map(|k| {
                let v = net.var(crate::model::VarId(a.first.0 + k));
                match first.ty {
                    Type::Bool => (v.init != 0).to_string(),
                    Type::Int => v.init.to_string(),
                }
            })
            .collect();
        let ty = match first.ty {
            Type::Bool => "bool".to_string(),
            Type::Int => format!("int[{},{}]", first.lo, first.hi),
        };
        format!(
            "{ty} {}[{}] = {{{}}};\n",
            self.names.arrays[i],
            a.len,
            inits.join(", ")
        )
    }

    // -------------------------------------------------------------- templates

    /// The template of one process, as UPPAAL text: its declarations,
    /// locations and edges. Update functions are left unnamed
    /// ([`Assign::Function`]), so that two processes' templates compare
    /// equal when they do the same.
    fn template_text(&self, pid: ProcessId) -> Result<TemplateText> {
        let net = self.net;
        let p = net.process(pid);
        let n = self.names;
        if let [_, second, ..] = p.initial[..] {
            return Err(unsupported(format!(
                "the process {} has several initial locations (`{}` and `{}`); UPPAAL's \
                 templates have one (a committed location choosing among them would add \
                 a state and a step to every run)",
                p.name,
                p.location(p.first_initial()).name,
                p.location(second).name
            )));
        }
        let decls = self.declarations(Some(pid))?;
        let empty = Frame::default();
        let mut locations = Vec::new();
        for (k, l) in p.locations.iter().enumerate() {
            let mut conjuncts = Vec::new();
            if let Some(inv) = &l.invariant {
                let what = format!("the invariant of {}.{}", p.name, l.name);
                conjuncts.push(self.constraint(inv, &empty, &what, true)?);
            }
            // A stopwatch is UPPAAL's rate conjunct `x' == 0`.
            for c in &l.stopped {
                conjuncts.push(format!("{}' == 0", self.names.clocks[c.index()]));
            }
            locations.push(LocationText {
                name: n.locations[pid.index()][k].clone(),
                invariant: (!conjuncts.is_empty()).then(|| conjuncts.join(" && ")),
                kind: l.kind,
            });
        }
        let mut edges = Vec::new();
        for (k, e) in p.edges.iter().enumerate() {
            let what = format!(
                "edge {k} of {} ({} -> {})",
                p.name,
                p.location(e.source).name,
                p.location(e.target).name
            );
            let mut edge_namer = n.local_namers[pid.index()].clone();
            let sel_names: Vec<(String, bool)> = e
                .selects
                .iter()
                .map(|s| (edge_namer.name(&s.name), false))
                .collect();
            let (frame, _) = self.frame(&sel_names, e.frame, &e.update, &mut edge_namer);
            let select = (!e.selects.is_empty()).then(|| {
                let s: Vec<String> = e
                    .selects
                    .iter()
                    .zip(&sel_names)
                    .map(|(s, (n, _))| format!("{n} : int[{},{}]", s.lo, s.hi))
                    .collect();
                s.join(", ")
            });
            let has_clock_guard = Self::has_clock(&e.guard);
            let guard = if e.guard.is_true() {
                None
            } else {
                Some(self.constraint(&e.guard, &frame, &format!("the guard of {what}"), false)?)
            };
            let sync = match &e.sync {
                None => None,
                Some(sync) => {
                    let (text, kind) = match &sync.channel {
                        ChannelRef::Fixed(c) => (self.channel_name(*c), net.channel(*c).kind),
                        ChannelRef::Indexed { array, index } => (
                            format!(
                                "{}[{}]",
                                n.channel_arrays[array.index()],
                                self.expr(index, &frame, false)?
                            ),
                            net.channel(net.channel_array(*array).first).kind,
                        ),
                    };
                    if kind.urgent && has_clock_guard {
                        return Err(unsupported(format!(
                            "the clock guard of {what}, which synchronises on an urgent channel"
                        )));
                    }
                    let d = match sync.direction {
                        Direction::Send => "!",
                        Direction::Receive => "?",
                    };
                    Some(format!("{text}{d}"))
                }
            };
            let assign = if e.update.is_empty() {
                None
            } else {
                self.no_clock_tests(&e.update, &format!("the update of {what}"))?;
                Some(if is_simple(&e.update) {
                    let mut parts = String::new();
                    self.stmts(&e.update, &frame, 0, &mut parts)?;
                    Assign::Label(
                        parts
                            .lines()
                            .map(|l| l.trim_end_matches(';'))
                            .collect::<Vec<_>>()
                            .join(", "),
                    )
                } else {
                    let params: Vec<(String, Type)> = e
                        .selects
                        .iter()
                        .map(|s| (s.name.clone(), Type::Int))
                        .collect();
                    let body = self.function_text(
                        FUNCTION_NAME,
                        None,
                        &params,
                        e.frame,
                        &e.update,
                        &n.local_namers[pid.index()],
                    )?;
                    let args: Vec<&str> = sel_names.iter().map(|(s, _)| s.as_str()).collect();
                    Assign::Function {
                        body,
                        args: args.join(", "),
                    }
                })
            };
            edges.push(EdgeText {
                source: e.source.0,
                target: e.target.0,
                select,
                guard,
                sync,
                assign,
            });
        }
        Ok(TemplateText {
            decls,
            locations,
            initial: p.first_initial().0,
            edges,
        })
    }

    /// The `<template>` element of one process.
    fn template(&self, pid: ProcessId) -> Result<String> {
        let t = self.template_text(pid)?;
        let edges: Vec<(&EdgeText, Option<&str>)> = t.edges.iter().map(|e| (e, None)).collect();
        let namer = self.names.local_namers[pid.index()].clone();
        Ok(write_template(
            &self.names.processes[pid.index()],
            "",
            &t,
            &edges,
            pid.0,
            namer,
        ))
    }

    /// The one `<template>` element of a group (see [`Group`]), or `None`
    /// when its processes differ where a template parameter cannot say how
    /// (declarations, locations, invariants, the number of edges).
    fn group_template(&self, group: &Group) -> Result<Option<String>> {
        let texts = group
            .members
            .iter()
            .map(|&pid| self.template_text(pid))
            .collect::<Result<Vec<_>>>()?;
        let first = &texts[0];
        let same_shape = texts.iter().all(|t| {
            t.decls == first.decls
                && t.locations == first.locations
                && t.initial == first.initial
                && t.edges.len() == first.edges.len()
        });
        if !same_shape {
            return Ok(None);
        }
        // An edge all processes write alike is written once; the others once
        // per process, under the condition that selects it by its arguments.
        let conditions: Vec<String> = group
            .members
            .iter()
            .map(|&pid| {
                let args = &self.net.process(pid).args;
                let c: Vec<String> = group
                    .params
                    .iter()
                    .zip(args)
                    .map(|(name, v)| format!("{name} == {v}"))
                    .collect();
                c.join(" && ")
            })
            .collect();
        let mut edges: Vec<(&EdgeText, Option<&str>)> = Vec::new();
        for k in 0..first.edges.len() {
            if texts.iter().all(|t| t.edges[k] == first.edges[k]) {
                edges.push((&first.edges[k], None));
            } else {
                for (t, c) in texts.iter().zip(&conditions) {
                    edges.push((&t.edges[k], Some(c)));
                }
            }
        }
        let params: Vec<String> = group
            .params
            .iter()
            .zip(&group.ranges)
            .map(|(name, (lo, hi))| format!("const int[{lo},{hi}] {name}"))
            .collect();
        let pid = group.members[0];
        let namer = self.names.local_namers[pid.index()].clone();
        Ok(Some(write_template(
            &group.template,
            &params.join(", "),
            first,
            &edges,
            pid.0,
            namer,
        )))
    }

    fn channel_name(&self, c: crate::model::ChannelId) -> String {
        for (i, a) in self.net.channel_arrays().iter().enumerate() {
            if (a.first.0..a.first.0 + a.len).contains(&c.0) {
                return format!("{}[{}]", self.names.channel_arrays[i], c.0 - a.first.0);
            }
        }
        self.names.channels[c.index()].clone()
    }

    // ---------------------------------------------------------------- queries

    fn query(&self, text: &str) -> Result<String> {
        if syntax::is_value_query(text) {
            return self.value_query(text);
        }
        let q = syntax::parse_query(text)
            .map_err(|e| unsupported(format!("the query `{text}`, which does not parse: {e}")))?;
        // Resolving checks the names; translation is by name.
        crate::ctl::Formula::resolve(self.net, &q)
            .map_err(|e| unsupported(format!("the query `{text}`: {e}")))?;
        let state = |q: &ast::Query| -> Result<ast::Query> {
            if temporal(q) {
                return Err(unsupported(format!(
                    "the query `{text}`: UPPAAL has no nested temporal operators"
                )));
            }
            self.rename_query(q)
        };
        use ast::Query as Q;
        let out = match &q {
            Q::Ag(p) => Q::Ag(Box::new(state(p)?)),
            Q::Ef(p) => Q::Ef(Box::new(state(p)?)),
            Q::Af(p) => Q::Af(Box::new(state(p)?)),
            Q::Eg(p) => Q::Eg(Box::new(state(p)?)),
            Q::LeadsTo(p, r) => Q::LeadsTo(Box::new(state(p)?), Box::new(state(r)?)),
            _ => {
                return Err(unsupported(format!(
                    "the query `{text}`: UPPAAL's queries are `A[] p`, `E<> p`, `A<> p`, `E[] p` and `p --> q`"
                )))
            }
        };
        Ok(out.to_string())
    }

    /// A value query, `sup{cond}: e1, e2`, which UPPAAL spells the same.
    fn value_query(&self, text: &str) -> Result<String> {
        let q = syntax::parse_value_query(text)
            .map_err(|e| unsupported(format!("the query `{text}`, which does not parse: {e}")))?;
        crate::ctl::ValueQuery::resolve(self.net, &q)
            .map_err(|e| unsupported(format!("the query `{text}`: {e}")))?;
        let out = ast::ValueQuery {
            extremum: q.extremum,
            condition: q
                .condition
                .as_ref()
                .map(|c| self.rename_expr(c))
                .transpose()?,
            exprs: q
                .exprs
                .iter()
                .map(|e| self.rename_expr(e))
                .collect::<Result<_>>()?,
        };
        Ok(out.to_string())
    }

    fn rename_query(&self, q: &ast::Query) -> Result<ast::Query> {
        use ast::Query as Q;
        let sub = |x: &ast::Query| self.rename_query(x).map(Box::new);
        Ok(match q {
            Q::Atom(e) => Q::Atom(self.rename_expr(e)?),
            Q::Deadlock => Q::Deadlock,
            Q::Not(a) => Q::Not(sub(a)?),
            Q::And(a, b) => Q::And(sub(a)?, sub(b)?),
            Q::Or(a, b) => Q::Or(sub(a)?, sub(b)?),
            Q::Imply(a, b) => Q::Imply(sub(a)?, sub(b)?),
            _ => return Err(unsupported("a nested temporal operator")),
        })
    }

    fn rename_expr(&self, e: &ast::Expr) -> Result<ast::Expr> {
        use ast::Expr as E;
        let sub = |x: &E| self.rename_expr(x).map(Box::new);
        Ok(match e {
            E::Int(_) | E::Bool(_) => e.clone(),
            E::Name(path) => E::Name(self.rename_path(path)?),
            E::Index(a, b) => E::Index(sub(a)?, sub(b)?),
            E::Call(f, args) => {
                if matches!(f.as_str(), "min" | "max" | "abs") {
                    return Err(unsupported(format!("`{f}` in a query")));
                }
                let name = self
                    .names
                    .global_map
                    .get(f)
                    .cloned()
                    .unwrap_or_else(|| f.clone());
                E::Call(
                    name,
                    args.iter()
                        .map(|a| self.rename_expr(a))
                        .collect::<Result<_>>()?,
                )
            }
            E::Unary(op, a) => E::Unary(*op, sub(a)?),
            E::Binary(BinOp::Imply, a, b) => {
                E::Binary(BinOp::Or, Box::new(E::Unary(UnOp::Not, sub(a)?)), sub(b)?)
            }
            E::Binary(op, a, b) => E::Binary(*op, sub(a)?, sub(b)?),
            E::Cond(c, a, b) => E::Cond(sub(c)?, sub(a)?, sub(b)?),
            E::Quantified {
                quantifier,
                var,
                range,
                body,
            } => {
                let ast::QuantRange::Bounds(lo, hi) = range else {
                    return Err(unsupported("a quantifier over a named type"));
                };
                // The binder is renamed as its uses in the body are.
                let var = self
                    .names
                    .global_map
                    .get(var)
                    .cloned()
                    .unwrap_or_else(|| var.clone());
                E::Quantified {
                    quantifier: *quantifier,
                    var,
                    range: ast::QuantRange::Bounds(sub(lo)?, sub(hi)?),
                    body: sub(body)?,
                }
            }
        })
    }

    fn rename_path(&self, path: &ast::Path) -> Result<ast::Path> {
        match &path.process {
            None => Ok(ast::Path::plain(
                self.names
                    .global_map
                    .get(&path.name)
                    .cloned()
                    .unwrap_or_else(|| path.name.clone()),
            )),
            Some(p) => {
                if p.args.iter().any(|a| !matches!(a, ast::Expr::Int(_))) {
                    return Err(unsupported(format!(
                        "the process `{p}`, whose arguments are not all literals"
                    )));
                }
                let Some(pid) = self.net.process_named(p) else {
                    // `s.f` with no process `s`: a global with a dot in its
                    // name (a flattened struct field), as the resolver reads it.
                    let dotted = format!("{}.{}", p.name, path.name);
                    return match (p.args.is_empty(), self.names.global_map.get(&dotted)) {
                        (true, Some(name)) => Ok(ast::Path::plain(name.clone())),
                        _ => Err(unsupported(format!("the unknown process `{p}`"))),
                    };
                };
                let proc_ = self.net.process(pid);
                let member = match proc_.location_named(&path.name) {
                    Some(l) => self.names.locations[pid.index()][l.index()].clone(),
                    None => self.names.local_maps[pid.index()]
                        .get(&path.name)
                        .cloned()
                        .unwrap_or_else(|| path.name.clone()),
                };
                let process = match self.grouped.get(&pid) {
                    Some(template) => ast::ProcRef {
                        name: template.clone(),
                        args: proc_.args.iter().map(|v| ast::Expr::Int(*v)).collect(),
                    },
                    None => ast::ProcRef {
                        name: self.names.processes[pid.index()].clone(),
                        args: Vec::new(),
                    },
                };
                Ok(ast::Path {
                    process: Some(process),
                    name: member,
                })
            }
        }
    }
}

/// Stands for the name of an update function until the template is written.
const FUNCTION_NAME: &str = "\u{1}update";

/// A template as UPPAAL text, before it is written out.
struct TemplateText {
    decls: String,
    locations: Vec<LocationText>,
    initial: u32,
    edges: Vec<EdgeText>,
}

#[derive(PartialEq)]
struct LocationText {
    name: String,
    invariant: Option<String>,
    kind: LocationKind,
}

#[derive(PartialEq)]
struct EdgeText {
    source: u32,
    target: u32,
    select: Option<String>,
    guard: Option<String>,
    sync: Option<String>,
    assign: Option<Assign>,
}

/// An edge's update: the assignment label itself, or a call of a function
/// of the template (its text names it [`FUNCTION_NAME`]).
#[derive(PartialEq)]
enum Assign {
    Label(String),
    Function { body: String, args: String },
}

/// Writes a `<template>` element: `edges` are the template's edges, each
/// with the condition on the parameters under which it exists, if any.
/// Update functions are named with `namer`.
fn write_template(
    name: &str,
    params: &str,
    t: &TemplateText,
    edges: &[(&EdgeText, Option<&str>)],
    id: u32,
    mut namer: Namer,
) -> String {
    let mut decls = t.decls.clone();
    let mut body = String::new();
    for (k, l) in t.locations.iter().enumerate() {
        let (x, y) = (150 * (k as i64 % 6), 150 * (k as i64 / 6));
        writeln!(body, "\t\t<location id=\"id{id}_{k}\" x=\"{x}\" y=\"{y}\">").ok();
        writeln!(
            body,
            "\t\t\t<name x=\"{}\" y=\"{}\">{}</name>",
            x - 10,
            y - 34,
            escape(&l.name)
        )
        .ok();
        if let Some(inv) = &l.invariant {
            writeln!(
                body,
                "\t\t\t<label kind=\"invariant\" x=\"{}\" y=\"{}\">{}</label>",
                x - 10,
                y + 17,
                escape(inv)
            )
            .ok();
        }
        match l.kind {
            LocationKind::Normal => {}
            LocationKind::Urgent => body.push_str("\t\t\t<urgent/>\n"),
            LocationKind::Committed => body.push_str("\t\t\t<committed/>\n"),
        }
        body.push_str("\t\t</location>\n");
    }
    writeln!(body, "\t\t<init ref=\"id{id}_{}\"/>", t.initial).ok();
    for (k, (e, condition)) in edges.iter().enumerate() {
        writeln!(
            body,
            "\t\t<transition>\n\t\t\t<source ref=\"id{id}_{}\"/>\n\t\t\t<target ref=\"id{id}_{}\"/>",
            e.source, e.target
        )
        .ok();
        let label = |body: &mut String, kind: &str, text: &str| {
            writeln!(
                body,
                "\t\t\t<label kind=\"{kind}\">{}</label>",
                escape(text)
            )
            .ok();
        };
        if let Some(s) = &e.select {
            label(&mut body, "select", s);
        }
        let guard = match (condition, &e.guard) {
            (Some(c), Some(g)) => Some(format!("{c} && ({g})")),
            (Some(c), None) => Some(c.to_string()),
            (None, g) => g.clone(),
        };
        if let Some(g) = &guard {
            label(&mut body, "guard", g);
        }
        if let Some(s) = &e.sync {
            label(&mut body, "synchronisation", s);
        }
        match &e.assign {
            None => {}
            Some(Assign::Label(text)) => label(&mut body, "assignment", text),
            Some(Assign::Function { body: f, args }) => {
                let fname = namer.name(&format!("update_{k}"));
                decls.push_str(&f.replacen(FUNCTION_NAME, &fname, 1));
                label(&mut body, "assignment", &format!("{fname}({args})"));
            }
        }
        body.push_str("\t\t</transition>\n");
    }
    let mut out = String::new();
    writeln!(out, "\t<template>\n\t\t<name>{}</name>", escape(name)).ok();
    if !params.is_empty() {
        writeln!(out, "\t\t<parameter>{}</parameter>", escape(params)).ok();
    }
    if !decls.is_empty() {
        writeln!(out, "\t\t<declaration>{}</declaration>", escape(&decls)).ok();
    }
    out.push_str(&body);
    out.push_str("\t</template>\n");
    out
}

/// Processes that UPPAAL's `system T;` would make of a template `T` with
/// parameters: named `T(a, b)`, one for every combination of arguments in
/// their ranges, consecutive in the network in UPPAAL's order (the last
/// argument varying fastest). Written as one template with parameters
/// (`const int[lo,hi] p1`), they keep their names, so queries written for
/// the network run unchanged on the file.
struct Group {
    template: String,
    members: Vec<ProcessId>,
    ranges: Vec<(i64, i64)>,
    /// The parameters' names, set when names are given out.
    params: Vec<String>,
}

/// The groups of `net` (see [`Group`]).
fn groups(net: &Network) -> Vec<Group> {
    let procs = net.processes();
    let auto_named = |p: &crate::model::Process| {
        let args: Vec<String> = p.args.iter().map(i64::to_string).collect();
        !p.args.is_empty() && p.name == format!("{}({})", p.template, args.join(", "))
    };
    let mut out = Vec::new();
    let mut i = 0;
    while i < procs.len() {
        let p = &procs[i];
        let mut j = i + 1;
        if auto_named(p) {
            while j < procs.len()
                && procs[j].template == p.template
                && procs[j].args.len() == p.args.len()
                && procs[j].priority == p.priority
                && auto_named(&procs[j])
            {
                j += 1;
            }
            let members = &procs[i..j];
            let ranges: Vec<(i64, i64)> = (0..p.args.len())
                .map(|k| {
                    let values = members.iter().map(|m| m.args[k]);
                    (values.clone().min().unwrap_or(0), values.max().unwrap_or(0))
                })
                .collect();
            if members
                .iter()
                .map(|m| &m.args)
                .eq(combinations(&ranges).iter())
            {
                out.push(Group {
                    template: p.template.clone(),
                    members: (i..j).map(|k| ProcessId(k as u32)).collect(),
                    ranges,
                    params: Vec::new(),
                });
            }
        }
        i = j;
    }
    out
}

/// Every combination of values in `ranges`, the last varying fastest; empty
/// when there are more than a process list could hold.
fn combinations(ranges: &[(i64, i64)]) -> Vec<Vec<i64>> {
    let count = ranges.iter().try_fold(1u64, |n, (lo, hi)| {
        let width = u64::try_from(i128::from(*hi) - i128::from(*lo) + 1).ok()?;
        n.checked_mul(width).filter(|n| *n <= 1 << 16)
    });
    if count.is_none() {
        return Vec::new();
    }
    let mut out = vec![Vec::new()];
    for (lo, hi) in ranges {
        out = out
            .into_iter()
            .flat_map(|prefix| {
                (*lo..=*hi).map(move |v| {
                    let mut c = prefix.clone();
                    c.push(v);
                    c
                })
            })
            .collect();
    }
    out
}

/// Whether a query has a temporal operator or `-->`.
fn temporal(q: &ast::Query) -> bool {
    use ast::Query as Q;
    match q {
        Q::Atom(_) | Q::Deadlock => false,
        Q::Not(a) => temporal(a),
        Q::And(a, b) | Q::Or(a, b) | Q::Imply(a, b) => temporal(a) || temporal(b),
        _ => true,
    }
}

/// Whether an update fits UPPAAL's assignment label: assignments to model
/// variables, clock resets and calls, nothing else.
fn is_simple(stmts: &[Stmt]) -> bool {
    stmts.iter().all(|s| match s {
        Stmt::Assign { target, .. } => !matches!(target, LValue::Local(_)),
        Stmt::Reset { .. } | Stmt::Call { .. } => true,
        _ => false,
    })
}

fn flatten_and<'e>(e: &'e Expr, out: &mut Vec<&'e Expr>) {
    match e {
        Expr::Binary(BinOp::And, a, b) => {
            flatten_and(a, out);
            flatten_and(b, out);
        }
        _ => out.push(e),
    }
}

/// Binding levels of C's operators as the exporter uses them, loosest first.
mod level {
    use crate::syntax::ast::BinOp;
    pub(crate) const COND: u8 = 1;
    pub(crate) const OR: u8 = 3;
    pub(crate) const AND: u8 = 4;
    pub(crate) const CMP: u8 = 5;
    pub(crate) const ADD: u8 = 6;
    pub(crate) const MUL: u8 = 7;
    pub(crate) const UNARY: u8 = 8;
    pub(crate) const ATOM: u8 = 9;

    pub(crate) fn of(op: BinOp) -> u8 {
        match op {
            BinOp::Or | BinOp::Imply => OR,
            BinOp::And => AND,
            BinOp::Add | BinOp::Sub => ADD,
            BinOp::Mul | BinOp::Div | BinOp::Rem => MUL,
            // Looser than `+`, tighter than `&&`; see `leveled`.
            _ => CMP,
        }
    }
}

/// Whether some edge may synchronise on `c` (directly or through the
/// channel array holding it).
fn synchronises_on(net: &Network, c: ChannelId) -> bool {
    net.processes()
        .iter()
        .flat_map(|p| &p.edges)
        .any(|e| match &e.sync {
            Some(s) => match &s.channel {
                ChannelRef::Fixed(d) => *d == c,
                ChannelRef::Indexed { array, .. } => {
                    let a = net.channel_array(*array);
                    (a.first.0..a.first.0 + a.len).contains(&c.0)
                }
            },
            None => false,
        })
}
