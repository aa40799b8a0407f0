//! UPPAAL XML to builder calls. The XML is read with roxmltree (which keeps
//! text positions), each label with the grammar of [`declarations`], and
//! each expression with clocksmith's own parser; the result is a
//! [`NetworkBuilder`] whose errors are mapped back to lines of the file.

use super::declarations::{
    self as decl, Base, CStmt, Decl, Declarator, Init, Param, Text, TypeSpec,
};
use crate::ctl::Formula;
use crate::format::{FileQuery, ImportError, Model};
use crate::model::{
    ChannelKind, Direction, FunctionSpec, LocationKind, ModelError, NetworkBuilder, Type,
};
use crate::syntax::{self, ast, SyntaxError};
use std::collections::HashMap;

/// UPPAAL's range of an `int` declared without one.
pub(super) const INT_MIN: i64 = -32768;
/// See [`INT_MIN`].
pub(super) const INT_MAX: i64 = 32767;

/// The most processes one template of the system line may make.
const MAX_VALUATIONS: i64 = 4096;

type Result<T, E = ImportError> = std::result::Result<T, E>;

/// A label's text (entities decoded) and where it stands in the file.
#[derive(Clone, Copy)]
struct Label<'a> {
    text: &'a str,
    /// The text as written in the file, and where it starts.
    raw: &'a str,
    raw_start: usize,
    doc: &'a roxmltree::Document<'a>,
    /// What the label is (`guard`, `declaration`, `system`, …), for messages.
    what: &'a str,
    line: usize,
}

impl Label<'_> {
    /// The file line and column of byte `at` of the decoded text: the
    /// decoded text is walked along the raw one, entity by entity.
    fn pos(&self, at: usize) -> (usize, usize) {
        let raw = self.raw;
        let (mut decoded, mut i) = (0, 0);
        while decoded < at && i < raw.len() {
            let rest = &raw[i..];
            if rest.starts_with("<![CDATA[") {
                i += 9;
                continue;
            }
            if rest.starts_with("]]>") {
                i += 3;
                continue;
            }
            if rest.starts_with("\r\n") {
                decoded += 1;
                i += 2;
                continue;
            }
            if rest.starts_with('&') {
                if let Some(semi) = rest.find(';') {
                    decoded += entity_len(&rest[1..semi]);
                    i += semi + 1;
                    continue;
                }
            }
            let c = rest.chars().next().map_or(1, char::len_utf8);
            decoded += c;
            i += c;
        }
        let pos = self.doc.text_pos_at(self.raw_start + i);
        (pos.row as usize, pos.col as usize)
    }
    fn line(&self, at: usize) -> usize {
        self.pos(at).0
    }
    fn syntax(&self, at: usize, message: impl Into<String>) -> ImportError {
        let (line, column) = self.pos(at);
        ImportError::Syntax {
            line,
            column,
            message: message.into(),
        }
    }
    fn unsupported(&self, at: usize, construct: &str, why: &str) -> ImportError {
        ImportError::Unsupported {
            line: self.line(at),
            construct: construct.into(),
            why: why.into(),
        }
    }
    fn model(&self, at: usize, error: ModelError) -> ImportError {
        ImportError::Model {
            line: self.line(at),
            error,
        }
    }
    fn parse_error(&self, e: decl::ParseError) -> ImportError {
        self.syntax(e.at, e.message)
    }
    fn syntax_error(&self, base: usize, e: &SyntaxError) -> ImportError {
        self.syntax(base + e.offset(), e.message())
    }
}

/// What a name stands for, as far as the importer needs to know.
#[derive(Clone, Debug)]
enum Entry {
    /// A variable, clock, channel, parameter, local, function, table: anything
    /// that is only checked for existence.
    Name,
    /// A constant whose value the importer knows.
    Const(i64),
    /// A constant of each process whose value the importer does not know:
    /// a template parameter, or a constant computed from one.
    Constant,
    /// A typedef of a scalar type.
    Type(Scalar),
    /// A function's parameter or local.
    Local,
}

/// Nested scopes of names: global, template, function, block.
#[derive(Clone, Debug, Default)]
struct Scopes {
    frames: Vec<HashMap<String, Entry>>,
}

impl Scopes {
    fn new() -> Self {
        Scopes {
            frames: vec![HashMap::new()],
        }
    }
    fn push(&mut self) {
        self.frames.push(HashMap::new());
    }
    fn pop(&mut self) {
        self.frames.pop();
    }
    fn insert(&mut self, name: &str, e: Entry) {
        if let Some(f) = self.frames.last_mut() {
            f.insert(name.to_string(), e);
        }
    }
    fn get(&self, name: &str) -> Option<&Entry> {
        self.frames.iter().rev().find_map(|f| f.get(name))
    }
    fn consts(&self, name: &str) -> Option<i64> {
        match self.get(name) {
            Some(Entry::Const(v)) => Some(*v),
            _ => None,
        }
    }
}

/// A scalar type after typedefs are expanded.
#[derive(Clone, Debug)]
enum Scalar {
    Int(ast::Expr, ast::Expr),
    Bool,
    Clock,
    Chan(ChannelKind),
    Void,
}

/// A declaration for the builder, the same for globals and template locals.
#[derive(Clone, Debug)]
enum Action {
    Constant(String, ast::Expr),
    Table(String, Vec<i64>),
    Int(String, ast::Expr, ast::Expr, ast::Expr),
    Bool(String, bool),
    IntArray(String, ast::Expr, ast::Expr, ast::Expr, Vec<ast::Expr>),
    BoolArray(String, ast::Expr, Vec<bool>),
    Clock(String),
    Channel(String, ChannelKind),
    ChannelArray(String, ChannelKind, ast::Expr),
    Function(FunctionSpec),
}

macro_rules! apply_actions {
    ($b:expr, $actions:expr) => {
        for a in $actions {
            match a.clone() {
                Action::Constant(n, v) => {
                    $b.constant(&n, v);
                }
                Action::Table(n, v) => {
                    $b.table(&n, v);
                }
                Action::Int(n, lo, hi, init) => {
                    $b.int(&n, lo, hi, init);
                }
                Action::Bool(n, init) => {
                    $b.boolean(&n, init);
                }
                Action::IntArray(n, lo, hi, len, init) => {
                    $b.int_array(&n, lo, hi, len, init);
                }
                Action::BoolArray(n, len, init) => {
                    $b.bool_array(&n, len, init);
                }
                Action::Clock(n) => {
                    $b.clock(&n);
                }
                Action::Channel(n, k) => {
                    $b.channel(&n, k);
                }
                Action::ChannelArray(n, k, len) => {
                    $b.channel_array(&n, k, len);
                }
                Action::Function(f) => {
                    $b.function(f);
                }
            }
        }
    };
}

/// Lines of one edge's labels.
#[derive(Clone, Debug, Default)]
struct EdgeLines {
    line: usize,
    select: Option<usize>,
    guard: Option<usize>,
    sync: Option<usize>,
    update: Option<usize>,
}

/// A template, converted.
#[derive(Clone, Debug, Default)]
struct TemplateDef {
    name: String,
    line: usize,
    params: Vec<(String, ast::Expr, ast::Expr)>,
    params_line: usize,
    actions: Vec<Action>,
    decl_lines: HashMap<String, usize>,
    locations: Vec<(String, LocationKind, Option<ast::Expr>)>,
    invariant_lines: HashMap<String, usize>,
    initial: Option<String>,
    edges: Vec<EdgeDef>,
}

#[derive(Clone, Debug, Default)]
struct EdgeDef {
    source: String,
    target: String,
    selects: Vec<(String, ast::Expr, ast::Expr)>,
    guard: Option<ast::Expr>,
    sync: Option<(ast::Expr, Direction)>,
    update: Vec<ast::Stmt>,
    lines: EdgeLines,
}

/// Where builder errors are mapped back to.
#[derive(Default)]
struct Lines {
    globals: HashMap<String, usize>,
    system: usize,
    /// Process alias → builder template.
    aliases: HashMap<String, String>,
    /// Builder template → the file's template it was made from.
    derived: HashMap<String, String>,
}

/// Reads an UPPAAL XML model. See the [module docs](super).
pub fn import(xml: &str) -> Result<Model> {
    let options = roxmltree::ParsingOptions {
        allow_dtd: true,
        ..Default::default()
    };
    let doc = roxmltree::Document::parse_with_options(xml, options).map_err(|e| {
        let pos = e.pos();
        ImportError::Syntax {
            line: pos.row as usize,
            column: pos.col as usize,
            message: e.to_string(),
        }
    })?;
    let root = doc.root_element();
    if root.tag_name().name() != "nta" {
        return Err(syntax_at(&doc, root, "the root element must be `nta`"));
    }
    let mut imp = Importer {
        doc: &doc,
        scopes: Scopes::new(),
        lines: Lines::default(),
    };
    let mut globals = Vec::new();
    let mut global_lines = HashMap::new();
    let mut templates = Vec::new();
    let mut system = None;
    let mut queries = None;
    for child in root.children().filter(|n| n.is_element()) {
        match child.tag_name().name() {
            "declaration" => {
                let label = imp.label(child);
                let decls = decl::declarations(label.text).map_err(|e| label.parse_error(e))?;
                globals.extend(imp.declarations(&decls, label, &mut global_lines)?);
            }
            "template" => templates.push(child),
            "instantiation" if !imp.label(child).text.trim().is_empty() => {
                return Err(unsupported_at(
                    &doc,
                    child,
                    "the separate `instantiation` section",
                    "write its instantiations at the start of `system`",
                ));
            }
            "system" => system = Some(child),
            "queries" => queries = Some(child),
            _ => {}
        }
    }
    // The system section may declare globals too; read it before templates
    // so that they can use them.
    let Some(system) = system else {
        return Err(syntax_at(&doc, root, "the model has no `system` section"));
    };
    let sys_label = imp.label(system);
    imp.lines.system = sys_label.line;
    let section = decl::system(sys_label.text).map_err(|e| sys_label.parse_error(e))?;
    let mut sys_lines = HashMap::new();
    globals.extend(imp.declarations(&section.decls, sys_label, &mut sys_lines)?);
    global_lines.extend(sys_lines);
    imp.lines.globals = global_lines;

    let mut defs = Vec::new();
    for t in templates {
        defs.push(imp.template(t)?);
    }

    let mut b = NetworkBuilder::new();
    apply_actions!(b, &globals);
    for d in &defs {
        emit(&mut b, d, &d.name, &[]);
    }
    imp.system(&mut b, &section, sys_label, &defs)?;
    let net = b.build().map_err(|e| imp.locate(e, &defs))?;

    let mut out = Vec::new();
    if let Some(q) = queries {
        for query in q.children().filter(|n| n.has_tag_name("query")) {
            if let Some(fq) = imp.query(&net, query)? {
                out.push(fq);
            }
        }
    }
    Ok(Model {
        network: net,
        queries: out,
    })
}

fn syntax_at(
    doc: &roxmltree::Document<'_>,
    node: roxmltree::Node<'_, '_>,
    message: &str,
) -> ImportError {
    let pos = doc.text_pos_at(node.range().start);
    ImportError::Syntax {
        line: pos.row as usize,
        column: pos.col as usize,
        message: message.into(),
    }
}

fn unsupported_at(
    doc: &roxmltree::Document<'_>,
    node: roxmltree::Node<'_, '_>,
    construct: &str,
    why: &str,
) -> ImportError {
    ImportError::Unsupported {
        line: doc.text_pos_at(node.range().start).row as usize,
        construct: construct.into(),
        why: why.into(),
    }
}

/// Adds template `d` to the builder under `name`, with `consts` declared
/// first (the bound parameters of a partial instantiation).
fn emit(b: &mut NetworkBuilder, d: &TemplateDef, name: &str, consts: &[(String, ast::Expr)]) {
    let t = b.template(name);
    for (p, lo, hi) in &d.params {
        t.param(p, lo.clone(), hi.clone());
    }
    for (c, v) in consts {
        t.constant(c, v.clone());
    }
    apply_actions!(t, &d.actions);
    for (lname, kind, inv) in &d.locations {
        let l = t.location(lname);
        l.kind(*kind);
        if let Some(inv) = inv {
            l.invariant(inv.clone());
        }
        if d.initial.as_deref() == Some(lname) {
            l.initial();
        }
    }
    for e in &d.edges {
        let spec = t.edge(&e.source, &e.target);
        for (s, lo, hi) in &e.selects {
            spec.select(s, lo.clone(), hi.clone());
        }
        if let Some(g) = &e.guard {
            spec.guard(g.clone());
        }
        if let Some((c, dir)) = &e.sync {
            spec.sync_ast(c.clone(), *dir);
        }
        if !e.update.is_empty() {
            spec.update(e.update.clone());
        }
    }
}

struct Importer<'d, 'i> {
    doc: &'d roxmltree::Document<'i>,
    scopes: Scopes,
    lines: Lines,
}

/// Words of UPPAAL's expression language that clocksmith does not read.
const UNSUPPORTED_WORDS: &[(&str, &str, &str)] = &[
    (
        "forall",
        "`forall` expressions",
        "write the conjunction out, or use a `for` loop in a function",
    ),
    (
        "exists",
        "`exists` expressions",
        "write the disjunction out, or use a `for` loop in a function",
    ),
    (
        "sum",
        "`sum` expressions",
        "write the sum out, or use a `for` loop in a function",
    ),
];

impl<'d, 'i> Importer<'d, 'i> {
    /// The text of `node` and its position.
    fn label(&self, node: roxmltree::Node<'d, 'i>) -> Label<'d> {
        let text_node = node.children().find(|c| c.is_text());
        let (text, range) = match text_node {
            Some(t) => (t.text().unwrap_or(""), t.range()),
            None => ("", node.range().start..node.range().start),
        };
        let raw = self.doc.input_text().get(range.clone()).unwrap_or("");
        Label {
            text,
            raw,
            raw_start: range.start,
            doc: self.doc,
            what: node.attribute("kind").unwrap_or(node.tag_name().name()),
            line: self.doc.text_pos_at(range.start).row as usize,
        }
    }

    fn node_line(&self, node: roxmltree::Node<'_, '_>) -> usize {
        self.doc.text_pos_at(node.range().start).row as usize
    }

    // ------------------------------------------------------------ expressions

    /// Parses expression text, naming unsupported constructs first.
    fn expr(&self, label: Label<'_>, t: &Text) -> Result<ast::Expr> {
        self.precheck(label, t)?;
        let e = syntax::parse_expr(&t.text).map_err(|e| label.syntax_error(t.at, &e))?;
        self.check_expr(label, t, &e)?;
        Ok(e)
    }

    fn precheck(&self, label: Label<'_>, t: &Text) -> Result<()> {
        let code = without_comments(&t.text);
        if let Some(i) = code.find('\'') {
            return Err(label.unsupported(
                t.at + i,
                "stopwatches and clock rates (`x'`)",
                "clocksmith's clocks all advance together, one tick at a time",
            ));
        }
        for (word, construct, why) in UNSUPPORTED_WORDS {
            if let Some(i) = find_word(&code, word) {
                if code[i + word.len()..].trim_start().starts_with('(') {
                    return Err(label.unsupported(t.at + i, construct, why));
                }
            }
        }
        Ok(())
    }

    /// Checks that every plain name in `e` is declared.
    fn check_expr(&self, label: Label<'_>, t: &Text, e: &ast::Expr) -> Result<()> {
        let unknown = |kind: &'static str, name: &str| {
            let at = t.at + find_word(&t.text, name).unwrap_or(0);
            label.model(
                at,
                ModelError::UnknownName {
                    at: label.what.into(),
                    kind,
                    name: name.into(),
                },
            )
        };
        match e {
            ast::Expr::Int(_) | ast::Expr::Bool(_) => Ok(()),
            ast::Expr::Name(p) => match (&p.process, self.scopes.get(&p.name)) {
                (None, None) => Err(unknown("name", &p.name)),
                _ => Ok(()),
            },
            ast::Expr::Index(a, b) => {
                self.check_expr(label, t, a)?;
                self.check_expr(label, t, b)
            }
            ast::Expr::Call(f, args) => {
                if !matches!(f.as_str(), "min" | "max" | "abs") && self.scopes.get(f).is_none() {
                    return Err(unknown("function", f));
                }
                args.iter().try_for_each(|a| self.check_expr(label, t, a))
            }
            ast::Expr::Unary(_, a) => self.check_expr(label, t, a),
            ast::Expr::Binary(_, a, b) => {
                self.check_expr(label, t, a)?;
                self.check_expr(label, t, b)
            }
            ast::Expr::Cond(c, a, b) => {
                self.check_expr(label, t, c)?;
                self.check_expr(label, t, a)?;
                self.check_expr(label, t, b)
            }
        }
    }

    /// One expression statement: an assignment, `x++`, `++x`, or a call.
    fn expr_stmt(&self, label: Label<'_>, t: &Text) -> Result<ast::Stmt> {
        self.precheck(label, t)?;
        let trimmed = t.text.trim_start();
        let lead = t.text.len() - trimmed.len();
        for (prefix, op) in [("++", ast::AssignOp::Add), ("--", ast::AssignOp::Sub)] {
            if let Some(rest) = trimmed.strip_prefix(prefix) {
                let inner = Text {
                    text: rest.to_string(),
                    at: t.at + lead + 2,
                };
                let target = self.expr(label, &inner)?;
                return Ok(ast::Stmt::Assign {
                    target,
                    op,
                    value: ast::Expr::Int(1),
                });
            }
        }
        let stmts = syntax::parse_stmts(&t.text).map_err(|e| label.syntax_error(t.at, &e))?;
        let [s] = stmts.as_slice() else {
            return Err(label.syntax(t.at + lead, "expected one assignment or call"));
        };
        match s {
            ast::Stmt::Assign { target, value, .. } => {
                self.check_expr(label, t, target)?;
                self.check_expr(label, t, value)?;
            }
            ast::Stmt::Call(f, args) => {
                self.check_expr(label, t, &ast::Expr::Call(f.clone(), args.clone()))?;
            }
            _ => return Err(label.syntax(t.at + lead, "expected an assignment or a call")),
        }
        Ok(s.clone())
    }

    // ------------------------------------------------------------------ types

    fn scalar(&self, label: Label<'_>, ty: &TypeSpec) -> Result<Scalar> {
        if ty.has("meta") {
            return Err(label.unsupported(
                ty.at,
                "`meta` variables",
                "clocksmith keeps every variable in the state; declare it as an ordinary variable",
            ));
        }
        if ty.has("hybrid") {
            return Err(label.unsupported(
                ty.at,
                "hybrid clocks",
                "clocksmith's clocks are discrete",
            ));
        }
        let scalar =
            match &ty.base {
                Base::Unsupported(what) => return Err(label.unsupported(
                    ty.at,
                    what,
                    "clocksmith models have bounded integers, booleans, clocks and channels only",
                )),
                Base::Int => match &ty.range {
                    Some((lo, hi)) => Scalar::Int(self.expr(label, lo)?, self.expr(label, hi)?),
                    None => Scalar::Int(ast::Expr::Int(INT_MIN), ast::Expr::Int(INT_MAX)),
                },
                Base::Bool => Scalar::Bool,
                Base::Clock => Scalar::Clock,
                Base::Void => Scalar::Void,
                Base::Chan => Scalar::Chan(ChannelKind {
                    broadcast: ty.has("broadcast"),
                    urgent: ty.has("urgent"),
                }),
                Base::Named(n) => match self.scopes.get(n) {
                    Some(Entry::Type(s)) => s.clone(),
                    _ => {
                        return Err(label.model(
                            ty.at,
                            ModelError::UnknownName {
                                at: "declaration".into(),
                                kind: "type",
                                name: n.clone(),
                            },
                        ))
                    }
                },
            };
        if ty.range.is_some() && !matches!(ty.base, Base::Int) {
            return Err(label.syntax(ty.at, "only `int` takes a range `[lo, hi]`"));
        }
        if (ty.has("urgent") || ty.has("broadcast")) && !matches!(ty.base, Base::Chan) {
            return Err(label.syntax(ty.at, "`urgent` and `broadcast` apply to channels only"));
        }
        Ok(scalar)
    }

    // ----------------------------------------------------------- declarations

    /// Converts declarations into builder actions, declaring their names in
    /// the innermost scope and noting each name's line in `lines`.
    fn declarations(
        &mut self,
        decls: &[Decl],
        label: Label<'_>,
        lines: &mut HashMap<String, usize>,
    ) -> Result<Vec<Action>> {
        let mut out = Vec::new();
        for d in decls {
            match d {
                Decl::ChanPriority { at } => {
                    return Err(label.unsupported(
                        *at,
                        "channel priorities",
                        "clocksmith has no priorities; every enabled transition may fire",
                    ))
                }
                Decl::Typedef { ty, name, dims, at } => {
                    if !dims.is_empty() {
                        return Err(label.unsupported(
                            *at,
                            "array typedefs",
                            "declare the array directly",
                        ));
                    }
                    let s = self.scalar(label, ty)?;
                    if !matches!(s, Scalar::Int(..)) {
                        return Err(label.unsupported(
                            *at,
                            "typedefs of types other than bounded integers",
                            "clocksmith reads `typedef int[lo, hi] name;`",
                        ));
                    }
                    self.scopes.insert(name, Entry::Type(s));
                    lines.insert(name.clone(), label.line(*at));
                }
                Decl::Vars { ty, items } => {
                    for item in items {
                        lines.insert(item.name.clone(), label.line(item.at));
                        out.push(self.variable(label, ty, item)?);
                    }
                }
                Decl::Function {
                    returns,
                    name,
                    params,
                    body,
                    at,
                } => {
                    lines.insert(name.clone(), label.line(*at));
                    out.push(Action::Function(
                        self.function(label, returns, name, params, body)?,
                    ));
                }
            }
        }
        Ok(out)
    }

    fn variable(&mut self, label: Label<'_>, ty: &TypeSpec, d: &Declarator) -> Result<Action> {
        let s = self.scalar(label, ty)?;
        let name = d.name.clone();
        if d.dims.len() > 1 {
            return Err(label.unsupported(
                d.at,
                "multi-dimensional arrays",
                "use a one-dimensional array",
            ));
        }
        let dim = match d.dims.first() {
            Some(t) => Some(self.expr(label, t)?),
            None => None,
        };
        let list = |init: &Option<Init>| -> Result<Option<Vec<Text>>> {
            match init {
                None => Ok(None),
                Some(Init::Expr(t)) => {
                    Err(label.syntax(t.at, "an array is initialised with a list `{ .. }`"))
                }
                Some(Init::List(items, _)) => items
                    .iter()
                    .map(|i| match i {
                        Init::Expr(t) => Ok(t.clone()),
                        Init::List(_, at) => Err(label.unsupported(
                            *at,
                            "multi-dimensional arrays",
                            "use a one-dimensional array",
                        )),
                    })
                    .collect::<Result<Vec<_>>>()
                    .map(Some),
            }
        };
        let scalar_init = |init: &Option<Init>| -> Result<Option<Text>> {
            match init {
                None => Ok(None),
                Some(Init::Expr(t)) => Ok(Some(t.clone())),
                Some(Init::List(_, at)) => {
                    Err(label.syntax(*at, "a list initialises an array, not a scalar"))
                }
            }
        };
        let action = if ty.has("const") {
            match (&s, &dim) {
                (Scalar::Int(..), None) => {
                    let Some(t) = scalar_init(&d.init)? else {
                        return Err(label.syntax(d.at, "a constant needs a value"));
                    };
                    let v = self.expr(label, &t)?;
                    let entry = match self.eval(&v) {
                        Some(k) => Entry::Const(k),
                        None => Entry::Constant,
                    };
                    self.scopes.insert(&name, entry);
                    return Ok(Action::Constant(name, v));
                }
                (Scalar::Int(..), Some(len)) => {
                    let items = list(&d.init)?.unwrap_or_default();
                    let mut values = Vec::new();
                    for t in &items {
                        let e = self.expr(label, t)?;
                        let Some(v) = self.eval(&e) else {
                            return Err(self.not_constant(label, t));
                        };
                        values.push(v);
                    }
                    if self.eval(len) != Some(values.len() as i64) {
                        return Err(label.model(
                            d.at,
                            ModelError::WrongArity {
                                at: format!("constant array `{name}`"),
                                name: name.clone(),
                                expected: self.eval(len).unwrap_or(0).max(0) as usize,
                                found: values.len(),
                            },
                        ));
                    }
                    Action::Table(name.clone(), values)
                }
                _ => {
                    return Err(label.unsupported(
                        d.at,
                        "`const` of a type other than `int`",
                        "clocksmith constants are integers; a constant boolean is a `bool` variable never assigned",
                    ))
                }
            }
        } else {
            match (s, dim) {
                (Scalar::Int(lo, hi), None) => {
                    let init = match scalar_init(&d.init)? {
                        Some(t) => self.expr(label, &t)?,
                        None => ast::Expr::Int(0),
                    };
                    Action::Int(name.clone(), lo, hi, init)
                }
                (Scalar::Int(lo, hi), Some(len)) => {
                    let init = match list(&d.init)? {
                        None => vec![ast::Expr::Int(0)],
                        Some(ts) => ts
                            .iter()
                            .map(|t| self.expr(label, t))
                            .collect::<Result<_>>()?,
                    };
                    Action::IntArray(name.clone(), lo, hi, len, init)
                }
                (Scalar::Bool, None) => {
                    let init = match scalar_init(&d.init)? {
                        Some(t) => self.bool_value(label, &t)?,
                        None => false,
                    };
                    Action::Bool(name.clone(), init)
                }
                (Scalar::Bool, Some(len)) => {
                    let init = match list(&d.init)? {
                        None => vec![false],
                        Some(ts) => ts
                            .iter()
                            .map(|t| self.bool_value(label, t))
                            .collect::<Result<_>>()?,
                    };
                    Action::BoolArray(name.clone(), len, init)
                }
                (Scalar::Clock, None) => Action::Clock(name.clone()),
                (Scalar::Clock, Some(_)) => {
                    return Err(label.unsupported(
                        d.at,
                        "clock arrays",
                        "declare the clocks one by one",
                    ))
                }
                (Scalar::Chan(k), None) => Action::Channel(name.clone(), k),
                (Scalar::Chan(k), Some(len)) => Action::ChannelArray(name.clone(), k, len),
                (Scalar::Void, _) => return Err(label.syntax(d.at, "a variable cannot be `void`")),
            }
        };
        let no_value = matches!(
            action,
            Action::Clock(_) | Action::Channel(..) | Action::ChannelArray(..)
        );
        if no_value && d.init.is_some() {
            return Err(label.syntax(d.at, "clocks and channels have no initialiser"));
        }
        self.scopes.insert(&name, Entry::Name);
        Ok(action)
    }

    fn not_constant(&self, label: Label<'_>, t: &Text) -> ImportError {
        label.model(
            t.at,
            ModelError::NotConstant {
                at: label.what.into(),
                expr: t.text.trim().to_string(),
            },
        )
    }

    fn bool_value(&self, label: Label<'_>, t: &Text) -> Result<bool> {
        let e = self.expr(label, t)?;
        match self.eval(&e) {
            Some(v) => Ok(v != 0),
            None => Err(self.not_constant(label, t)),
        }
    }

    /// The value of a constant expression over the constants known so far.
    fn eval(&self, e: &ast::Expr) -> Option<i64> {
        use ast::{BinOp as B, Expr as E};
        Some(match e {
            E::Int(v) => *v,
            E::Bool(b) => *b as i64,
            E::Name(p) if p.process.is_none() => self.scopes.consts(&p.name)?,
            E::Unary(ast::UnOp::Neg, a) => self.eval(a)?.checked_neg()?,
            E::Unary(ast::UnOp::Not, a) => (self.eval(a)? == 0) as i64,
            E::Binary(op, a, b) => {
                let (x, y) = (self.eval(a)?, self.eval(b)?);
                match op {
                    B::And => (x != 0 && y != 0) as i64,
                    B::Or => (x != 0 || y != 0) as i64,
                    B::Imply => (x == 0 || y != 0) as i64,
                    _ => crate::model::apply_binop(*op, x, y).ok()?,
                }
            }
            E::Cond(c, a, b) => {
                if self.eval(c)? != 0 {
                    self.eval(a)?
                } else {
                    self.eval(b)?
                }
            }
            E::Call(f, args) => {
                let v: Option<Vec<i64>> = args.iter().map(|a| self.eval(a)).collect();
                match (f.as_str(), v?.as_slice()) {
                    ("min", [a, b]) => *a.min(b),
                    ("max", [a, b]) => *a.max(b),
                    ("abs", [a]) => a.checked_abs()?,
                    _ => return None,
                }
            }
            _ => return None,
        })
    }

    // -------------------------------------------------------------- functions

    fn param_type(&self, label: Label<'_>, p: &Param) -> Result<Scalar> {
        if p.reference {
            return Err(label.unsupported(
                p.at,
                "reference parameters (`&`)",
                "clocksmith passes parameters by value; use the global directly",
            ));
        }
        if !p.dims.is_empty() {
            return Err(label.unsupported(
                p.at,
                "array parameters",
                "use the global array directly",
            ));
        }
        self.scalar(label, &p.ty)
    }

    fn function(
        &mut self,
        label: Label<'_>,
        returns: &TypeSpec,
        name: &str,
        params: &[Param],
        body: &[CStmt],
    ) -> Result<FunctionSpec> {
        let ret = match self.scalar(label, returns)? {
            Scalar::Int(..) => Some(Type::Int),
            Scalar::Bool => Some(Type::Bool),
            Scalar::Void => None,
            _ => {
                return Err(label.unsupported(
                    returns.at,
                    "functions returning clocks or channels",
                    "a function returns an int, a bool or nothing",
                ))
            }
        };
        // Declared before the body, so that the body may not call it
        // (recursion) — the builder reports that — but the name is known.
        self.scopes.insert(name, Entry::Name);
        let mut spec = FunctionSpec::new(name);
        if let Some(t) = ret {
            spec = spec.returns(t);
        }
        self.scopes.push();
        let mut result = Ok(());
        for p in params {
            match self.param_type(label, p) {
                Ok(Scalar::Int(..)) => spec = spec.param(&p.name, Type::Int),
                Ok(Scalar::Bool) => spec = spec.param(&p.name, Type::Bool),
                Ok(_) => {
                    result = Err(label.unsupported(
                        p.at,
                        "clock and channel parameters",
                        "functions take int and bool parameters",
                    ));
                    break;
                }
                Err(e) => {
                    result = Err(e);
                    break;
                }
            }
            self.scopes.insert(&p.name, Entry::Local);
        }
        let body = result.and_then(|()| self.stmts(label, body));
        self.scopes.pop();
        Ok(spec.body(body?))
    }

    fn stmts(&mut self, label: Label<'_>, body: &[CStmt]) -> Result<Vec<ast::Stmt>> {
        let mut out = Vec::new();
        for s in body {
            self.stmt(label, s, &mut out)?;
        }
        Ok(out)
    }

    /// A statement in a scope of its own (the branch of an `if`, a loop body).
    fn scoped(&mut self, label: Label<'_>, s: &CStmt) -> Result<Vec<ast::Stmt>> {
        self.scopes.push();
        let mut out = Vec::new();
        let r = self.stmt(label, s, &mut out);
        self.scopes.pop();
        r.map(|()| out)
    }

    fn stmt(&mut self, label: Label<'_>, s: &CStmt, out: &mut Vec<ast::Stmt>) -> Result<()> {
        match s {
            CStmt::Empty => {}
            CStmt::Block(b) => {
                self.scopes.push();
                let r = self.stmts(label, b);
                self.scopes.pop();
                if b.iter().any(|s| matches!(s, CStmt::Local { .. })) {
                    // A block keeps its locals to itself: `if (true) { .. }`.
                    out.push(ast::Stmt::If {
                        cond: ast::Expr::Bool(true),
                        then: r?,
                        otherwise: Vec::new(),
                    });
                } else {
                    out.extend(r?);
                }
            }
            CStmt::If {
                cond,
                then,
                otherwise,
            } => {
                let cond = self.expr(label, cond)?;
                let then = self.scoped(label, then)?;
                let otherwise = match otherwise {
                    Some(o) => self.scoped(label, o)?,
                    None => Vec::new(),
                };
                out.push(ast::Stmt::If {
                    cond,
                    then,
                    otherwise,
                });
            }
            CStmt::Loop { at } => {
                return Err(label.unsupported(
                    *at,
                    "`while` and `do` loops",
                    "loops need constant bounds: write `for (i : int[lo, hi])` or `for (i = lo; i < hi; i++)`",
                ))
            }
            CStmt::Return { value } => {
                let v = match value {
                    Some(t) => Some(self.expr(label, t)?),
                    None => None,
                };
                out.push(ast::Stmt::Return(v));
            }
            CStmt::Local { ty, items } => {
                let s = self.scalar(label, ty)?;
                for d in items {
                    if !d.dims.is_empty() {
                        return Err(label.unsupported(d.at, "local arrays", "declare the array globally"));
                    }
                    let value = match (&s, &d.init) {
                        (_, Some(Init::List(_, at))) => {
                            return Err(label.syntax(*at, "a list initialises an array, not a scalar"))
                        }
                        (Scalar::Int(..) | Scalar::Bool, Some(Init::Expr(t))) => self.expr(label, t)?,
                        (Scalar::Int(..), None) => ast::Expr::Int(0),
                        (Scalar::Bool, None) => ast::Expr::Bool(false),
                        _ => {
                            return Err(label.unsupported(
                                d.at,
                                "local clocks and channels",
                                "function locals are integers or booleans",
                            ))
                        }
                    };
                    self.scopes.insert(&d.name, Entry::Local);
                    out.push(ast::Stmt::Let {
                        name: d.name.clone(),
                        value,
                    });
                }
            }
            CStmt::Exprs(ts) => {
                for t in ts {
                    out.push(self.expr_stmt(label, t)?);
                }
            }
            CStmt::ForRange { var, ty, body, at } => {
                let Scalar::Int(lo, hi) = self.scalar(label, ty)? else {
                    return Err(label.unsupported(*at, "`for` over a type other than a bounded integer", "iterate over `int[lo, hi]` or a typedef of one"));
                };
                self.scopes.push();
                self.scopes.insert(var, Entry::Name);
                let body = self.scoped(label, body);
                self.scopes.pop();
                out.push(ast::Stmt::For {
                    name: var.clone(),
                    lo,
                    hi,
                    body: body?,
                });
            }
            CStmt::ForC {
                declared,
                var,
                init,
                cond,
                step,
                body,
                at,
            } => self.c_for(label, declared.as_ref(), var, (init, cond, step), body, *at, out)?,
        }
        Ok(())
    }

    /// `for (i = a; i < b; i++) body` with `a` and `b` constant: a loop over
    /// `a..=b-1`. When `i` is a local declared before the loop, it is left
    /// at the value C leaves it at, `max(a, b)`.
    #[allow(clippy::too_many_arguments)]
    fn c_for(
        &mut self,
        label: Label<'_>,
        declared: Option<&TypeSpec>,
        var: &str,
        (init, cond, step): (&Text, &Text, &Text),
        body: &CStmt,
        at: usize,
        out: &mut Vec<ast::Stmt>,
    ) -> Result<()> {
        let shape = "`for` loops of the form `for (i = a; i < b; i++)`";
        let why = "clocksmith's loops run a local over a constant range";
        if let Some(ty) = declared {
            if !matches!(self.scalar(label, ty)?, Scalar::Int(..)) {
                return Err(label.unsupported(at, shape, why));
            }
        } else if !matches!(self.scopes.get(var), Some(Entry::Local)) {
            return Err(label.unsupported(
                at,
                "`for` loops over a variable that is not a local of the function",
                why,
            ));
        }
        let lo = self.expr(label, init)?;
        self.scopes.push();
        self.scopes.insert(var, Entry::Name);
        let c = self.expr(label, cond);
        let s = self.expr_stmt(label, step);
        self.scopes.pop();
        let (c, s) = (c?, s?);
        let is_var =
            |e: &ast::Expr| matches!(e, ast::Expr::Name(p) if p.process.is_none() && p.name == var);
        let (hi, bound) = match &c {
            ast::Expr::Binary(ast::BinOp::Lt, a, b) if is_var(a) => (
                ast::Expr::Binary(ast::BinOp::Sub, b.clone(), Box::new(ast::Expr::Int(1))),
                (**b).clone(),
            ),
            ast::Expr::Binary(ast::BinOp::Le, a, b) if is_var(a) => (
                (**b).clone(),
                ast::Expr::Binary(ast::BinOp::Add, b.clone(), Box::new(ast::Expr::Int(1))),
            ),
            _ => return Err(label.unsupported(cond.at, shape, why)),
        };
        let one = ast::Expr::Int(1);
        let steps_by_one = match &s {
            ast::Stmt::Assign {
                target,
                op: ast::AssignOp::Add,
                value,
            } => is_var(target) && *value == one,
            ast::Stmt::Assign {
                target,
                op: ast::AssignOp::Set,
                value: ast::Expr::Binary(ast::BinOp::Add, a, b),
            } => is_var(target) && is_var(a) && **b == one,
            _ => false,
        };
        if !steps_by_one {
            return Err(label.unsupported(step.at, shape, why));
        }
        self.scopes.push();
        self.scopes.insert(var, Entry::Name);
        let body = self.scoped(label, body);
        self.scopes.pop();
        let body = body?;
        if assigns(&body, var) {
            return Err(label.unsupported(at, "`for` loops that assign their own variable", why));
        }
        out.push(ast::Stmt::For {
            name: var.to_string(),
            lo: lo.clone(),
            hi,
            body,
        });
        if declared.is_none() {
            out.push(ast::Stmt::Assign {
                target: ast::Expr::name(var),
                op: ast::AssignOp::Set,
                value: ast::Expr::Call("max".into(), vec![lo, bound]),
            });
        }
        Ok(())
    }

    // -------------------------------------------------------------- templates

    fn template(&mut self, node: roxmltree::Node<'d, 'i>) -> Result<TemplateDef> {
        let mut def = TemplateDef {
            line: self.node_line(node),
            ..Default::default()
        };
        self.scopes.push();
        let r = self.template_body(node, &mut def);
        self.scopes.pop();
        r.map(|()| def)
    }

    fn template_body(
        &mut self,
        node: roxmltree::Node<'d, 'i>,
        def: &mut TemplateDef,
    ) -> Result<()> {
        let child = |name: &str| node.children().find(|c| c.has_tag_name(name));
        let Some(name) = child("name") else {
            return Err(syntax_at(self.doc, node, "a template needs a `name`"));
        };
        def.name = self.label(name).text.trim().to_string();
        if let Some(p) = child("parameter") {
            let label = self.label(p);
            def.params_line = label.line;
            for param in decl::parameters(label.text).map_err(|e| label.parse_error(e))? {
                match self.param_type(label, &param)? {
                    Scalar::Int(lo, hi) => def.params.push((param.name.clone(), lo, hi)),
                    _ => {
                        return Err(label.unsupported(
                            param.at,
                            "template parameters other than integers",
                            "clocksmith's template parameters are integers: `int[lo, hi] id`, `const int id` or a typedef",
                        ))
                    }
                }
                self.scopes.insert(&param.name, Entry::Constant);
            }
        }
        if let Some(d) = child("declaration") {
            let label = self.label(d);
            let decls = decl::declarations(label.text).map_err(|e| label.parse_error(e))?;
            let mut lines = HashMap::new();
            def.actions = self.declarations(&decls, label, &mut lines)?;
            def.decl_lines = lines;
        }
        let mut names: HashMap<String, String> = HashMap::new();
        for n in node.children().filter(|c| c.is_element()) {
            match n.tag_name().name() {
                "location" => {
                    let id = n.attribute("id").unwrap_or_default().to_string();
                    let lname = match n.children().find(|c| c.has_tag_name("name")) {
                        Some(x) => self.label(x).text.trim().to_string(),
                        None => id.clone(),
                    };
                    let kind = if n.children().any(|c| c.has_tag_name("committed")) {
                        LocationKind::Committed
                    } else if n.children().any(|c| c.has_tag_name("urgent")) {
                        LocationKind::Urgent
                    } else {
                        LocationKind::Normal
                    };
                    let mut invariant = None;
                    for l in n.children().filter(|c| c.has_tag_name("label")) {
                        let label = self.label(l);
                        match l.attribute("kind") {
                            Some("invariant") if !label.text.trim().is_empty() => {
                                let t = Text {
                                    text: label.text.to_string(),
                                    at: 0,
                                };
                                invariant = Some(self.expr(label, &t)?);
                                def.invariant_lines.insert(lname.clone(), label.line);
                            }
                            Some("invariant") => {}
                            Some(other) => self.other_label(l, other)?,
                            None => {}
                        }
                    }
                    names.insert(id, lname.clone());
                    def.locations.push((lname, kind, invariant));
                }
                "branchpoint" => {
                    return Err(unsupported_at(
                        self.doc,
                        n,
                        "probabilistic branches (`branchpoint`)",
                        "clocksmith checks non-probabilistic timed automata",
                    ))
                }
                _ => {}
            }
        }
        if let Some(init) = child("init") {
            let r = init.attribute("ref").unwrap_or_default();
            let Some(l) = names.get(r) else {
                return Err(self.unknown_location(init, r));
            };
            def.initial = Some(l.clone());
        }
        for t in node.children().filter(|c| c.has_tag_name("transition")) {
            let e = self.transition(t, &names)?;
            def.edges.push(e);
        }
        Ok(())
    }

    fn unknown_location(&self, node: roxmltree::Node<'_, '_>, r: &str) -> ImportError {
        ImportError::Model {
            line: self.node_line(node),
            error: ModelError::UnknownName {
                at: "template".into(),
                kind: "location id",
                name: r.into(),
            },
        }
    }

    /// A label kind other than the ones clocksmith reads.
    fn other_label(&self, l: roxmltree::Node<'_, '_>, kind: &str) -> Result<()> {
        match kind {
            "probability" => Err(unsupported_at(
                self.doc,
                l,
                "probabilistic branches (`probability` labels)",
                "clocksmith checks non-probabilistic timed automata",
            )),
            // Comments and test code do not change the semantics, nor do
            // exponential rates (used only by UPPAAL's statistical checker).
            _ => Ok(()),
        }
    }

    fn transition(
        &mut self,
        t: roxmltree::Node<'d, 'i>,
        names: &HashMap<String, String>,
    ) -> Result<EdgeDef> {
        let mut e = EdgeDef::default();
        e.lines.line = self.node_line(t);
        let end = |tag: &str| -> Result<String> {
            let Some(n) = t.children().find(|c| c.has_tag_name(tag)) else {
                return Err(syntax_at(
                    self.doc,
                    t,
                    &format!("a transition needs a `{tag}`"),
                ));
            };
            let r = n.attribute("ref").unwrap_or_default();
            names
                .get(r)
                .cloned()
                .ok_or_else(|| self.unknown_location(n, r))
        };
        e.source = end("source")?;
        e.target = end("target")?;
        let labels: Vec<_> = t.children().filter(|c| c.has_tag_name("label")).collect();
        let find = |kind: &str| {
            labels
                .iter()
                .find(|l| l.attribute("kind") == Some(kind))
                .copied()
        };
        for l in &labels {
            if let Some(k) = l.attribute("kind") {
                if !matches!(k, "select" | "guard" | "synchronisation" | "assignment") {
                    self.other_label(*l, k)?;
                }
            }
        }
        self.scopes.push();
        let r = self.transition_labels(
            &mut e,
            find("select"),
            find("guard"),
            find("synchronisation"),
            find("assignment"),
        );
        self.scopes.pop();
        r.map(|()| e)
    }

    fn transition_labels(
        &mut self,
        e: &mut EdgeDef,
        select: Option<roxmltree::Node<'d, 'i>>,
        guard: Option<roxmltree::Node<'d, 'i>>,
        sync: Option<roxmltree::Node<'d, 'i>>,
        assign: Option<roxmltree::Node<'d, 'i>>,
    ) -> Result<()> {
        let whole = |label: Label<'_>| Text {
            text: label.text.to_string(),
            at: 0,
        };
        if let Some(n) = select {
            let label = self.label(n);
            e.lines.select = Some(label.line);
            for (name, at, ty) in decl::selects(label.text).map_err(|x| label.parse_error(x))? {
                let Scalar::Int(lo, hi) = self.scalar(label, &ty)? else {
                    return Err(label.unsupported(
                        at,
                        "`select` over a type other than a bounded integer",
                        "select over `int[lo, hi]` or a typedef of one",
                    ));
                };
                for bound in [&lo, &hi] {
                    if let Some(v) = first_variable(bound, &self.scopes) {
                        return Err(label.unsupported(
                            at,
                            "`select` over a non-constant range",
                            &format!("the range uses `{v}`; a select ranges over constants"),
                        ));
                    }
                }
                self.scopes.insert(&name, Entry::Name);
                e.selects.push((name, lo, hi));
            }
        }
        if let Some(n) = guard {
            let label = self.label(n);
            if !label.text.trim().is_empty() {
                e.lines.guard = Some(label.line);
                e.guard = Some(self.expr(label, &whole(label))?);
            }
        }
        if let Some(n) = sync {
            let label = self.label(n);
            let text = label.text.trim_end();
            if !text.trim().is_empty() {
                e.lines.sync = Some(label.line);
                let direction = match text.chars().last() {
                    Some('!') => Direction::Send,
                    Some('?') => Direction::Receive,
                    _ => {
                        return Err(label.syntax(text.len(), "a synchronisation ends in `!` or `?`"))
                    }
                };
                let channel = Text {
                    text: text[..text.len() - 1].to_string(),
                    at: 0,
                };
                e.sync = Some((self.expr(label, &channel)?, direction));
            }
        }
        if let Some(n) = assign {
            let label = self.label(n);
            if !label.text.trim().is_empty() {
                e.lines.update = Some(label.line);
                for t in decl::assignments(label.text).map_err(|x| label.parse_error(x))? {
                    e.update.push(self.expr_stmt(label, &t)?);
                }
            }
        }
        Ok(())
    }

    // ----------------------------------------------------------------- system

    fn system(
        &mut self,
        b: &mut NetworkBuilder,
        section: &decl::SystemSection,
        label: Label<'_>,
        defs: &[TemplateDef],
    ) -> Result<()> {
        if let Some(at) = section.priority_at {
            return Err(label.unsupported(
                at,
                "process priorities (`<` in `system`)",
                "clocksmith has no priorities; every enabled transition may fire",
            ));
        }
        let template = |name: &str| defs.iter().find(|d| d.name == name);
        for (name, at) in &section.system {
            if let Some(inst) = section.instantiations.iter().find(|i| &i.name == name) {
                let Some(def) = template(&inst.template) else {
                    return Err(label.model(
                        inst.at,
                        ModelError::UnknownName {
                            at: "system".into(),
                            kind: "template",
                            name: inst.template.clone(),
                        },
                    ));
                };
                if inst.params.is_empty() {
                    let mut args = Vec::new();
                    for t in &inst.args {
                        let e = self.expr(label, t)?;
                        let Some(v) = self.eval(&e) else {
                            return Err(self.not_constant(label, t));
                        };
                        args.push(v);
                    }
                    self.lines.aliases.insert(name.clone(), def.name.clone());
                    b.named_instance(name, &def.name, args);
                } else {
                    // A partial instantiation: a template of its own whose
                    // parameters are the free ones, and the bound parameters
                    // of the original become constants.
                    self.scopes.push();
                    let mut params = Vec::new();
                    let mut consts = Vec::new();
                    let r = (|| {
                        for p in &inst.params {
                            let Scalar::Int(lo, hi) = self.param_type(label, p)? else {
                                return Err(label.unsupported(
                                    p.at,
                                    "template parameters other than integers",
                                    "clocksmith's template parameters are integers",
                                ));
                            };
                            self.scopes.insert(&p.name, Entry::Constant);
                            params.push((p.name.clone(), lo, hi));
                        }
                        if inst.args.len() != def.params.len() {
                            return Err(label.model(
                                inst.at,
                                ModelError::WrongArity {
                                    at: "system".into(),
                                    name: def.name.clone(),
                                    expected: def.params.len(),
                                    found: inst.args.len(),
                                },
                            ));
                        }
                        for (t, (pname, _, _)) in inst.args.iter().zip(&def.params) {
                            consts.push((pname.clone(), self.expr(label, t)?));
                        }
                        Ok(())
                    })();
                    self.scopes.pop();
                    r?;
                    let mut derived = def.clone();
                    derived.params = params;
                    emit(b, &derived, name, &consts);
                    self.lines.derived.insert(name.clone(), def.name.clone());
                    b.instances(name);
                }
            } else if let Some(def) = template(name) {
                if def.params.is_empty() {
                    b.instance(name, Vec::<i64>::new());
                } else {
                    self.check_valuations(label, *at, def)?;
                    b.instances(name);
                }
            } else {
                return Err(label.model(
                    *at,
                    ModelError::UnknownName {
                        at: "system".into(),
                        kind: "template or instance",
                        name: name.clone(),
                    },
                ));
            }
        }
        Ok(())
    }

    /// A template listed in `system` with free parameters gets one process
    /// per valuation; UPPAAL wants bounded parameters there, and so do we.
    fn check_valuations(&self, label: Label<'_>, at: usize, def: &TemplateDef) -> Result<()> {
        let mut count: i64 = 1;
        for (_, lo, hi) in &def.params {
            if let (Some(lo), Some(hi)) = (self.eval(lo), self.eval(hi)) {
                count = count.saturating_mul((hi - lo + 1).max(0));
            }
        }
        if count > MAX_VALUATIONS {
            return Err(label.unsupported(
                at,
                "listing a template whose parameters are unbounded in `system`",
                &format!(
                    "it would make {count} processes; give the parameters a small range \
                     (`const int[1,N] pid` or a typedef) or instantiate them by name"
                ),
            ));
        }
        Ok(())
    }

    // ---------------------------------------------------------------- queries

    fn query(
        &self,
        net: &crate::model::Network,
        node: roxmltree::Node<'d, 'i>,
    ) -> Result<Option<FileQuery>> {
        let Some(f) = node.children().find(|c| c.has_tag_name("formula")) else {
            return Ok(None);
        };
        let label = self.label(f);
        let text = label.text.trim();
        if text.is_empty() {
            return Ok(None);
        }
        let lead = label.text.len() - label.text.trim_start().len();
        let line = label.line(lead);
        for word in [
            "Pr",
            "sup",
            "inf",
            "simulate",
            "control",
            "E2",
            "bounds",
            "saveStrategy",
            "strategy",
            "acontrol",
        ] {
            if find_word(text, word) == Some(0) {
                return Err(ImportError::Unsupported {
                    line,
                    construct: format!("`{word}` queries"),
                    why: "clocksmith checks CTL queries (`A[]`, `E<>`, `A<>`, `E[]`, `-->` and their nestings)".into(),
                });
            }
        }
        let q = syntax::parse_query(label.text).map_err(|e| label.syntax_error(0, &e))?;
        Formula::resolve(net, &q).map_err(|error| ImportError::Model { line, error })?;
        let comment = node
            .children()
            .find(|c| c.has_tag_name("comment"))
            .map(|c| self.label(c).text.trim().to_string())
            .filter(|c| !c.is_empty());
        Ok(Some(FileQuery {
            text: text.to_string(),
            comment,
            line,
        }))
    }

    // ----------------------------------------------------------------- errors

    /// The line a builder error is about, from its `at`.
    fn locate(&self, e: ModelError, defs: &[TemplateDef]) -> ImportError {
        let template_line = |t: &str| {
            defs.iter()
                .find(|d| d.name == *self.lines.derived.get(t).unwrap_or(&t.to_string()))
                .map_or(self.lines.system, |d| d.line)
        };
        let line = match &e {
            ModelError::NoInitialLocation { template }
            | ModelError::TwoInitialLocations { template, .. } => template_line(template),
            ModelError::ProcessNameClash { .. } | ModelError::ArgumentOutOfRange { .. } => {
                self.lines.system
            }
            _ => match error_at(&e) {
                Some(at) => self.line_of_at(at, defs),
                None => self.lines.system,
            },
        };
        match &e {
            ModelError::DiagonalConstraint { constraint, .. } => ImportError::Unsupported {
                line,
                construct: format!("the diagonal clock constraint `{constraint}`"),
                why: "digital clocks are capped one by one, which is exact for `x ~ c` but not for `x - y ~ c`".into(),
            },
            _ => ImportError::Model { line, error: e },
        }
    }

    fn line_of_at(&self, at: &str, defs: &[TemplateDef]) -> usize {
        let quoted = |s: &str| s.split('`').nth(1).map(str::to_string);
        if let Some(rest) = at.strip_prefix("global declaration of ") {
            return quoted(rest)
                .and_then(|n| self.lines.globals.get(&n).copied())
                .unwrap_or(self.lines.system);
        }
        if at.starts_with("system") {
            return self.lines.system;
        }
        let (head, rest) = if let Some(r) = at.strip_prefix("process ") {
            // The process name may contain `, ` (`P(1, 2)`): split after its `)`.
            let split = match r.find('(') {
                Some(open) if r[..open].find(',').is_none() => {
                    r[open..].find(')').map(|c| open + c + 1)
                }
                _ => r.find(','),
            }
            .unwrap_or(r.len());
            (&r[..split], r[split..].trim_start_matches(',').trim_start())
        } else if let Some(r) = at.strip_prefix("template ") {
            let split = r.find(',').unwrap_or(r.len());
            (&r[..split], r[split..].trim_start_matches(',').trim_start())
        } else {
            return self.lines.system;
        };
        let base = head.split('(').next().unwrap_or(head);
        let tname = self
            .lines
            .aliases
            .get(base)
            .or_else(|| self.lines.derived.get(base))
            .map_or(base, String::as_str);
        let Some(def) = defs.iter().find(|d| d.name == tname) else {
            return self.lines.system;
        };
        if rest.starts_with("parameter") {
            return def.params_line.max(def.line);
        }
        if let Some(r) = rest.strip_prefix("declaration of ") {
            return quoted(r)
                .and_then(|n| def.decl_lines.get(&n).copied())
                .unwrap_or(def.line);
        }
        if rest.starts_with("invariant of") {
            return quoted(rest)
                .and_then(|n| def.invariant_lines.get(&n).copied())
                .unwrap_or(def.line);
        }
        if let Some(r) = rest.strip_prefix("edge ") {
            let k: Option<usize> = r.split(' ').next().and_then(|k| k.parse().ok());
            let edge = match k {
                Some(k) => def.edges.get(k),
                // "edge A -> B": the first such edge.
                None => {
                    let (s, t) = r.split_once(" -> ").unwrap_or((r, ""));
                    def.edges.iter().find(|e| e.source == s && e.target == t)
                }
            };
            let Some(edge) = edge else { return def.line };
            let l = &edge.lines;
            let part = if r.ends_with("select") {
                l.select
            } else if r.ends_with("guard") {
                l.guard
            } else if r.ends_with("sync") {
                l.sync
            } else if r.ends_with("update") {
                l.update
            } else {
                None
            };
            return part.unwrap_or(l.line);
        }
        def.line
    }
}

/// The `at` of a builder error, where it has one.
fn error_at(e: &ModelError) -> Option<&str> {
    use ModelError as M;
    Some(match e {
        M::Syntax { at, .. }
        | M::UnknownName { at, .. }
        | M::DuplicateName { at, .. }
        | M::TypeMismatch { at, .. }
        | M::ClockAsInteger { at, .. }
        | M::DiagonalConstraint { at, .. }
        | M::BadClockConstraint { at, .. }
        | M::InitOutOfRange { at, .. }
        | M::EmptyRange { at, .. }
        | M::NotAChannel { at, .. }
        | M::WrongArity { at, .. }
        | M::SideEffect { at, .. }
        | M::NotAssignable { at, .. }
        | M::NotConstant { at, .. }
        | M::ConstantEvaluation { at, .. }
        | M::CallBeforeDeclaration { at, .. }
        | M::BadReturn { at, .. }
        | M::UnboundedClockBound { at, .. } => at,
        _ => return None,
    })
}

/// Whether `stmts` assign the plain name `var` anywhere.
fn assigns(stmts: &[ast::Stmt], var: &str) -> bool {
    stmts.iter().any(|s| match s {
        ast::Stmt::Assign { target, .. } => {
            matches!(target, ast::Expr::Name(p) if p.process.is_none() && p.name == var)
        }
        ast::Stmt::If {
            then, otherwise, ..
        } => assigns(then, var) || assigns(otherwise, var),
        ast::Stmt::For { name, body, .. } => name != var && assigns(body, var),
        ast::Stmt::Let { name, .. } => name == var,
        _ => false,
    })
}

/// A name in `e` that is not a constant known to the importer.
fn first_variable(e: &ast::Expr, scopes: &Scopes) -> Option<String> {
    match e {
        ast::Expr::Name(p) => match scopes.get(&p.name) {
            Some(Entry::Const(_) | Entry::Constant) => None,
            _ => Some(p.name.clone()),
        },
        ast::Expr::Int(_) | ast::Expr::Bool(_) => None,
        ast::Expr::Index(a, b) | ast::Expr::Binary(_, a, b) => {
            first_variable(a, scopes).or_else(|| first_variable(b, scopes))
        }
        ast::Expr::Unary(_, a) => first_variable(a, scopes),
        ast::Expr::Cond(c, a, b) => first_variable(c, scopes)
            .or_else(|| first_variable(a, scopes))
            .or_else(|| first_variable(b, scopes)),
        ast::Expr::Call(_, args) => args.iter().find_map(|a| first_variable(a, scopes)),
    }
}

/// The byte offset of the first occurrence of `word` in `text` as a whole
/// identifier.
pub(super) fn find_word(text: &str, word: &str) -> Option<usize> {
    let is_word = |c: char| c.is_ascii_alphanumeric() || c == '_';
    let mut from = 0;
    while let Some(i) = text[from..].find(word) {
        let start = from + i;
        let end = start + word.len();
        let before_ok = !text[..start].chars().next_back().is_some_and(is_word);
        let after_ok = !text[end..].chars().next().is_some_and(is_word);
        if before_ok && after_ok {
            return Some(start);
        }
        from = start + word.len().max(1);
    }
    None
}

/// The length in bytes of the decoded entity `&name;`.
fn entity_len(name: &str) -> usize {
    let code = match name.strip_prefix("#x").or_else(|| name.strip_prefix("#X")) {
        Some(hex) => u32::from_str_radix(hex, 16).ok(),
        None => name.strip_prefix('#').and_then(|d| d.parse().ok()),
    };
    match code {
        Some(c) => char::from_u32(c).map_or(1, char::len_utf8),
        None => 1,
    }
}

/// `text` with the characters of its comments replaced by blanks, so that
/// offsets stay the same.
fn without_comments(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    let mut rest = text;
    while !rest.is_empty() {
        let (skip, end) = if rest.starts_with("//") {
            (true, rest.find('\n').unwrap_or(rest.len()))
        } else if rest.starts_with("/*") {
            (true, rest.find("*/").map_or(rest.len(), |i| i + 2))
        } else {
            (false, rest.chars().next().map_or(1, char::len_utf8))
        };
        let (head, tail) = rest.split_at(end);
        if skip {
            // One blank per byte, newlines kept: offsets and lines stay.
            for c in head.chars() {
                match c {
                    '\n' => out.push('\n'),
                    c => out.extend(std::iter::repeat_n(' ', c.len_utf8())),
                }
            }
        } else {
            out.push_str(head);
        }
        rest = tail;
    }
    out
}
