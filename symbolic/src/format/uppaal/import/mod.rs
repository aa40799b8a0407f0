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
//! - `shape`: structs, multi-dimensional arrays and clock arrays, flattened
//!   into the model's scalars and one-dimensional arrays.
//! - `query`: field and element paths in queries, flattened like labels.
//! - `rates`: clock rates in invariants (stopwatches, `x' == 0`).
//! - `entities`: a bound on what the document's own entities expand to.
//! - `position`: where a label's text stands in the file, and the errors
//!   that point there, builder errors mapped back to lines included.

mod entities;
mod lower;
mod position;
mod query;
mod rates;
mod shape;
mod xml;

pub use xml::import;

use super::declarations;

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
    /// The whole file.
    file: &'a str,
    /// Where the decoded text differs from the raw one (empty when it does
    /// not), and the file's lines.
    shifts: &'a [position::Shift],
    index: &'a position::TextIndex,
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
    /// A variable the importer flattens: a struct, a multi-dimensional
    /// array, an array of structs, a clock array (see `shape`).
    Compound(shape::Shape),
    /// A typedef of a struct or array type.
    Layout(shape::Shape),
    /// A reference parameter, bound to what it refers to: every use is
    /// replaced by it. It is an lvalue of the scope it was bound in, whose
    /// frames are the first `depth`: its names are looked up there, not in
    /// the scope of the parameter (`Door(closed2, closed1)` swaps names).
    Alias { target: ast::Expr, depth: usize },
    /// A function-local array or struct, one local per element: its
    /// shape, and the name its tables of zeros are named after (see
    /// `shape`).
    LocalArray(shape::Shape, String),
    /// A function with reference parameters: its index in
    /// `Importer::inline`, its calls inlined.
    Inline(usize),
    /// A function without reference parameters: its index in
    /// `Importer::bodies`, where its lowered body is kept so that a call
    /// with constant arguments can be evaluated when the file is read.
    Function(usize),
}

/// Nested scopes of names: global, template, function, block.
#[derive(Clone, Debug, Default)]
struct Scopes {
    frames: Vec<HashMap<String, Entry>>,
    /// The values of the constant integer tables declared in each frame,
    /// by model name, read by constant expressions (`WCET[1] * f / 100`).
    tables: Vec<HashMap<String, Vec<i64>>>,
}

impl Scopes {
    fn new() -> Self {
        Scopes {
            frames: vec![HashMap::new()],
            tables: vec![HashMap::new()],
        }
    }
    fn push(&mut self) {
        self.frames.push(HashMap::new());
        self.tables.push(HashMap::new());
    }
    fn pop(&mut self) {
        self.frames.pop();
        self.tables.pop();
    }
    /// The flattened variables declared in the innermost frame.
    fn top_compounds(&self) -> Vec<(String, shape::Shape)> {
        let Some(frame) = self.frames.last() else {
            return Vec::new();
        };
        let mut out: Vec<(String, shape::Shape)> = frame
            .iter()
            .filter_map(|(n, e)| match e {
                Entry::Compound(s) => Some((n.clone(), s.clone())),
                _ => None,
            })
            .collect();
        out.sort_by(|a, b| a.0.cmp(&b.0));
        out
    }
    fn insert_table(&mut self, name: &str, values: Vec<i64>) {
        if let Some(f) = self.tables.last_mut() {
            f.insert(name.to_string(), values);
        }
    }
    /// The values of the constant table `name`, if a table of that name is
    /// the innermost declaration of it.
    fn table(&self, name: &str) -> Option<&[i64]> {
        let depth = self.frames.iter().rposition(|f| f.contains_key(name))?;
        self.tables.get(depth)?.get(name).map(Vec::as_slice)
    }
    fn insert(&mut self, name: &str, e: Entry) {
        if let Some(f) = self.frames.last_mut() {
            f.insert(name.to_string(), e);
        }
    }
    /// Inserts `name` in frame `depth` (counted from 1, the global frame),
    /// or the innermost frame when there are fewer.
    fn insert_at(&mut self, depth: usize, name: &str, e: Entry) {
        let k = depth.clamp(1, self.frames.len().max(1)) - 1;
        if let Some(f) = self.frames.get_mut(k) {
            f.insert(name.to_string(), e);
        }
    }
    fn get(&self, name: &str) -> Option<&Entry> {
        self.get_within(name, self.frames.len())
    }
    /// `name` in the first `depth` frames only.
    fn get_within(&self, name: &str, depth: usize) -> Option<&Entry> {
        self.frames[..depth.min(self.frames.len())]
            .iter()
            .rev()
            .find_map(|f| f.get(name))
    }
    /// The number of frames.
    fn depth(&self) -> usize {
        self.frames.len()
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
    /// Every parameter by name in order, and whether it is a reference.
    /// A template with references is converted once per instantiation,
    /// with the references bound; its first conversion stops after the
    /// parameters.
    signature: Vec<(String, bool)>,
    params_line: usize,
    actions: Vec<Action>,
    decl_lines: HashMap<String, usize>,
    /// Name, kind, invariant and the clocks it stops.
    locations: Vec<(String, LocationKind, Option<ast::Expr>, Vec<String>)>,
    invariant_lines: HashMap<String, usize>,
    initial: Option<String>,
    edges: Vec<EdgeDef>,
}

impl TemplateDef {
    fn has_references(&self) -> bool {
        self.signature.iter().any(|(_, reference)| *reference)
    }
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
    index: &'d position::TextIndex,
    scopes: Scopes,
    lines: Lines,
    /// The groups of the `chan priority` declaration, lowest first.
    channel_priorities: Option<Vec<Vec<String>>>,
    /// The functions with reference parameters, inlined where called.
    inline: Vec<InlineFunction<'d>>,
    /// The ones being inlined now, innermost last (recursion is an error).
    inlining: Vec<usize>,
    /// The tables of zeros of function-local arrays, declared globally:
    /// name and length.
    local_tables: Vec<(String, i64)>,
    /// Functions made for calls of functions with reference parameters
    /// inside expressions (see `lower`), not yet added to the declarations.
    specialized: Vec<FunctionSpec>,
    /// The number of frames where declarations are being read now: the
    /// frame the functions of `specialized` are declared in.
    decl_depth: usize,
    /// A counter for the names of fresh functions and locals.
    fresh: usize,
    /// The functions of `Entry::Function`: parameter names and lowered body.
    bodies: Vec<(Vec<String>, Vec<ast::Stmt>)>,
    /// The flattened locals (structs, arrays of them, …) of each template,
    /// by template name, so that queries can name their fields.
    template_shapes: HashMap<String, Vec<(String, shape::Shape)>>,
}

/// A function with reference parameters, kept as written: each call is
/// replaced by its body with the references bound to the call's arguments
/// (see `lower`).
#[derive(Clone)]
struct InlineFunction<'d> {
    name: String,
    label: Label<'d>,
    returns: declarations::TypeSpec,
    params: Vec<declarations::Param>,
    body: Vec<declarations::CStmt>,
}
