//! UPPAAL XML to builder calls. The XML is read with roxmltree (which keeps
//! text positions), each label with the grammar of [`declarations`], and
//! each expression with clocksmith's own parser; the result is a
//! [`NetworkBuilder`] whose errors are mapped back to lines of the file.
//!
//! [`declarations`]: super::declarations
//! [`NetworkBuilder`]: crate::model::NetworkBuilder
//!
//! This module holds what the parts share: the importer's state, the names
//! it knows, and the converted templates. The parts:
//!
//! - `xml`: the walk over the document (`import`): sections, templates,
//!   locations and transitions, the system line, queries.
//! - `lower`: UPPAAL's C declarations, expressions, statements and functions,
//!   lowered to clocksmith's syntax trees and builder declarations.
//! - `rates`: clock rates in invariants (stopwatches, `x' == 0`).
//! - `position`: where a label's text stands in the file, and the errors
//!   that point there, builder errors mapped back to lines included.

mod lower;
mod position;
mod rates;
mod xml;

pub use xml::import;

use crate::format::ImportError;
use crate::model::{ChannelKind, Direction, FunctionSpec, LocationKind};
use crate::syntax::ast;
use std::collections::HashMap;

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
    /// A `const bool`, replaced by its value wherever it is used.
    BoolConst(bool),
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
            Some(Entry::BoolConst(b)) => Some(*b as i64),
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
    /// Name, kind, invariant and the clocks it stops.
    locations: Vec<(String, LocationKind, Option<ast::Expr>, Vec<String>)>,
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

struct Importer<'d, 'i> {
    doc: &'d roxmltree::Document<'i>,
    scopes: Scopes,
    lines: Lines,
    /// The groups of the `chan priority` declaration, lowest first.
    channel_priorities: Option<Vec<Vec<String>>>,
}
