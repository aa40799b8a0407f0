//! Structs, multi-dimensional arrays and clock arrays, flattened into what
//! the model has: scalars and one-dimensional arrays of integers, booleans
//! and channels, and single clocks. Both engines then read them unchanged.
//!
//! A variable of such a type becomes one model variable per *leaf* (a
//! path of fields down to a scalar type), named by the path (`s.f`,
//! `a.pos` for an array `a` of structs), and an array of all the leaf's
//! elements in row-major order when arrays lie on the path (`int m[3][4]`
//! is one array `m` of 12 elements; `S a[3]` with a field `int y[2]` gives
//! an array `a.y` of 6). A clock leaf becomes one clock per element,
//! `x[0]`, `x[1]`, …, and a table `x[]` of zeros: a comparison or an
//! assignment whose index is computed is split over the elements, and reads
//! `x[][i]` first, so that an index out of range faults.
//!
//! Field access is made parseable before expressions are parsed: `.f` after
//! a name, `]` or `)` becomes the index `[__field__f]` ([`fields_as_indices`]),
//! so `a[i].f` reads as `a[i][__field__f]`; [`Importer::flatten`] then walks
//! the variable's [`Shape`] along the indices and fields and yields the
//! leaf's element. Each dimension's index is checked against its own
//! length: an inner index out of range gives the flat index `-1`, which
//! faults like any index out of range, never an element of the next row.

use super::lower::{find_word, first_variable, without_comments};
use super::{Action, Entry, Importer, Label, Result, Scalar};
use crate::format::uppaal::declarations::{Base, Declarator, Init, Text, TypeSpec};
use crate::format::ImportError;
use crate::syntax::ast;
use std::collections::HashMap;

/// The prefix of the index a field access is rewritten to: `s.f` is parsed
/// as `s[__field__f]`.
const FIELD: &str = "__field__";

/// The most elements one flattened declaration may have.
const MAX_ELEMENTS: i64 = crate::model::limits::MAX_ARRAY_LEN;

/// The layout of a flattened variable's type.
#[derive(Clone, Debug)]
pub(crate) enum Shape {
    /// A scalar type.
    Leaf(Scalar),
    /// An array of a length known to the importer, indexed from its
    /// lower bound (0, or the first value of the type that sizes it:
    /// `int a[T]` with `typedef int[1,5] T` is indexed by 1..5).
    Array(i64, i64, Box<Shape>),
    /// A struct: its fields in order.
    Struct(Vec<(String, Shape)>),
}

/// A leaf of a shape: the fields on the path to it, the lengths of the
/// arrays on that path (outermost first), and its scalar type.
struct Leaf {
    fields: Vec<String>,
    dims: Vec<i64>,
    scalar: Scalar,
}

impl Leaf {
    /// The model name of this leaf of variable `head`.
    fn name(&self, head: &str) -> String {
        leaf_name(head, &self.fields)
    }
    fn elements(&self) -> i64 {
        self.dims.iter().fold(1i64, |n, d| n.saturating_mul(*d))
    }
}

fn leaf_name(head: &str, fields: &[String]) -> String {
    let mut name = head.to_string();
    for f in fields {
        name.push('.');
        name.push_str(f);
    }
    name
}

impl Shape {
    fn leaves(&self) -> Vec<Leaf> {
        match self {
            Shape::Leaf(s) => vec![Leaf {
                fields: Vec::new(),
                dims: Vec::new(),
                scalar: s.clone(),
            }],
            Shape::Array(n, _, inner) => inner
                .leaves()
                .into_iter()
                .map(|mut l| {
                    l.dims.insert(0, *n);
                    l
                })
                .collect(),
            Shape::Struct(fields) => fields
                .iter()
                .flat_map(|(f, s)| {
                    s.leaves().into_iter().map(move |mut l| {
                        l.fields.insert(0, f.clone());
                        l
                    })
                })
                .collect(),
        }
    }

    fn leaf_count(&self) -> usize {
        match self {
            Shape::Leaf(_) => 1,
            Shape::Array(_, _, inner) => inner.leaf_count(),
            Shape::Struct(fields) => fields.iter().map(|(_, s)| s.leaf_count()).sum(),
        }
    }

    fn elements(&self) -> i64 {
        match self {
            Shape::Leaf(_) => 1,
            Shape::Array(n, _, inner) => n.saturating_mul(inner.elements()),
            Shape::Struct(fields) => fields
                .iter()
                .fold(0i64, |acc, (_, s)| acc.saturating_add(s.elements())),
        }
    }

    /// Whether a value of `other` may be assigned to one of `self`: the
    /// same fields and lengths, and scalars of the same kind (integer
    /// ranges may differ: each element is range-checked when assigned).
    fn same_layout(&self, other: &Shape) -> bool {
        match (self, other) {
            (Shape::Leaf(a), Shape::Leaf(b)) => matches!(
                (a, b),
                (Scalar::Int(..), Scalar::Int(..))
                    | (Scalar::Bool, Scalar::Bool)
                    | (Scalar::Clock, Scalar::Clock)
            ),
            (Shape::Array(n, lo, a), Shape::Array(m, lo2, b)) => {
                n == m && lo == lo2 && a.same_layout(b)
            }
            (Shape::Struct(a), Shape::Struct(b)) => {
                a.len() == b.len()
                    && a.iter()
                        .zip(b)
                        .all(|((f, s), (g, t))| f == g && s.same_layout(t))
            }
            _ => false,
        }
    }
}

/// One element or part of a flattened variable: `head`, then the fields
/// and indices written after it, and the shape of what is left.
struct Access {
    head: String,
    fields: Vec<String>,
    indices: Vec<(ast::Expr, i64)>,
    rest: Shape,
    /// For a function-local array: the name its tables are named after.
    local: Option<String>,
}

impl Access {
    /// The table of zeros read to check a computed index of this leaf.
    fn zeros(&self) -> String {
        let base = self.local.as_deref().unwrap_or(&self.head);
        format!("{}[]", leaf_name(base, &self.fields))
    }
}

/// `text` with each field access `.f` (after a name, `]` or `)`) written as
/// the index `[__field__f]`, which clocksmith's expression parser reads.
/// Comments are left as they are.
pub(super) fn fields_as_indices(text: &str) -> String {
    fields_as_indices_keeping(text, &|_| false)
}

/// [`fields_as_indices`], but a dot for which `keep` holds, given the
/// code before it, stays a dot (a process qualifier in a query: `P.s.f`).
pub(super) fn fields_as_indices_keeping(text: &str, keep: &dyn Fn(&str) -> bool) -> String {
    if !text.contains('.') {
        return text.to_string();
    }
    let code = without_comments(text);
    let is_word = |c: u8| c.is_ascii_alphanumeric() || c == b'_';
    let mut out = String::with_capacity(text.len() + 16);
    let mut last = 0;
    let mut i = 0;
    while i < code.len() {
        if code.as_bytes()[i] == b'.' {
            let before = code[..i].trim_end().bytes().next_back();
            let after = &code[i + 1..];
            let blank = after.len() - after.trim_start().len();
            let rest = &after[blank..];
            let len = rest.bytes().take_while(|&c| is_word(c)).count();
            let starts_name = rest
                .bytes()
                .next()
                .is_some_and(|c| c.is_ascii_alphabetic() || c == b'_');
            let field = before.is_some_and(|c| is_word(c) || c == b']' || c == b')');
            if starts_name && field && !keep(&code[..i]) {
                out.push_str(&text[last..i]);
                out.push('[');
                out.push_str(FIELD);
                out.push_str(&rest[..len]);
                out.push(']');
                i += 1 + blank + len;
                last = i;
                continue;
            }
        }
        i += 1;
    }
    out.push_str(&text[last..]);
    out
}

/// The field a rewritten index names, if it is one.
pub(super) fn field_of(e: &ast::Expr) -> Option<&str> {
    match e {
        ast::Expr::Name(p) if p.process.is_none() => p.name.strip_prefix(FIELD),
        _ => None,
    }
}

/// `e` as a name followed by indices: the name and the indices in order.
pub(super) fn chain(e: &ast::Expr) -> Option<(&str, Vec<&ast::Expr>)> {
    match e {
        ast::Expr::Name(p) if p.process.is_none() => Some((p.name.as_str(), Vec::new())),
        ast::Expr::Index(a, i) => {
            let (head, mut steps) = chain(a)?;
            steps.push(i);
            Some((head, steps))
        }
        _ => None,
    }
}

impl<'d, 'i> Importer<'d, 'i> {
    // ----------------------------------------------------------- declarations

    /// Whether a variable of type `ty` with `dims` is flattened here.
    pub(super) fn needs_flattening(&self, ty: &TypeSpec, dims: &[Text]) -> bool {
        let layout = match &ty.base {
            Base::Struct(_) => true,
            Base::Named(n) => matches!(self.scopes.get(n), Some(Entry::Layout(_))),
            Base::Clock => !dims.is_empty(),
            // Read through `leaf`, which converts its elements to booleans.
            Base::Bool => ty.has("const") && !dims.is_empty(),
            _ => false,
        };
        layout || dims.len() > 1 || dims.iter().any(|d| self.sized_by_offset_type(d))
    }

    /// The shape of `ty` with the array dimensions `dims` (outermost first).
    pub(super) fn shape(&self, label: Label<'_>, ty: &TypeSpec, dims: &[Text]) -> Result<Shape> {
        let mut shape = match &ty.base {
            Base::Struct(fields) => {
                let mut out: Vec<(String, Shape)> = Vec::new();
                for f in fields {
                    if out.iter().any(|(g, _)| *g == f.name) {
                        return Err(
                            label.syntax(f.at, format!("field `{}` declared twice", f.name))
                        );
                    }
                    out.push((f.name.clone(), self.shape(label, &f.ty, &f.dims)?));
                }
                Shape::Struct(out)
            }
            Base::Named(n) => match self.scopes.get(n) {
                Some(Entry::Layout(s)) => s.clone(),
                _ => Shape::Leaf(self.scalar(label, ty)?),
            },
            _ => Shape::Leaf(self.scalar(label, ty)?),
        };
        for d in dims.iter().rev() {
            let (lo, len) = self.dim_bounds(label, d)?;
            let Some(n) = self.eval(&len).filter(|n| *n >= 0) else {
                return Err(self.not_constant(label, d));
            };
            let Some(lo) = self.eval(&lo) else {
                return Err(self.not_constant(label, d));
            };
            shape = Shape::Array(n, lo, Box::new(shape));
        }
        Ok(shape)
    }

    /// Declares the variable `d` of type `ty` (which
    /// [`needs_flattening`](Self::needs_flattening)): one model variable
    /// per leaf, each noted in `lines`.
    pub(super) fn compound(
        &mut self,
        label: Label<'_>,
        ty: &TypeSpec,
        d: &Declarator,
        lines: &mut HashMap<String, usize>,
    ) -> Result<Vec<Action>> {
        let shape = self.shape(label, ty, &d.dims)?;
        if shape.elements() > MAX_ELEMENTS {
            return Err(label.unsupported(
                d.at,
                &format!(
                    "the array or struct `{}` of {} elements, more than {MAX_ELEMENTS}",
                    d.name,
                    shape.elements()
                ),
                "each element is a variable of the model",
            ));
        }
        let leaves = shape.leaves();
        let mut values = vec![Vec::new(); leaves.len()];
        self.initial_values(label, &shape, d.init.as_ref(), &mut values)?;
        let constant = ty.has("const");
        let line = label.line(d.at);
        let mut out = Vec::new();
        for (leaf, vals) in leaves.iter().zip(values) {
            let name = leaf.name(&d.name);
            let array = !leaf.dims.is_empty();
            let len = ast::Expr::Int(leaf.elements());
            let mut entry = Entry::Name;
            match (&leaf.scalar, constant) {
                (Scalar::Int(..) | Scalar::Bool, true) => {
                    let boolean = matches!(leaf.scalar, Scalar::Bool);
                    let mut table = Vec::new();
                    for v in &vals {
                        let Some(t) = v else {
                            return Err(label.syntax(d.at, "a constant needs a value"));
                        };
                        let e = self.expr(label, t)?;
                        match self.eval(&e) {
                            Some(k) if boolean => table.push((k != 0) as i64),
                            Some(k) => table.push(k),
                            None => return Err(self.not_constant(label, t)),
                        }
                    }
                    // A constant boolean is replaced by its value where it
                    // is used; a table of booleans holds 0 and 1, read as
                    // `T[i] != 0` (see `leaf`).
                    match (array, table.first()) {
                        (false, Some(&k)) if boolean => entry = Entry::BoolConst(k != 0),
                        (false, Some(&k)) => {
                            entry = Entry::Const(k);
                            out.push(Action::Constant(name.clone(), ast::Expr::Int(k)));
                        }
                        _ => {
                            self.scopes.insert_table(&name, table.clone());
                            out.push(Action::Table(name.clone(), table));
                        }
                    }
                }
                (_, true) => {
                    return Err(label.unsupported(
                        d.at,
                        "`const` structs and arrays of clocks or channels",
                        "constants are integers and booleans",
                    ))
                }
                (Scalar::Int(lo, hi), false) => {
                    let mut init = Vec::new();
                    for v in &vals {
                        init.push(match v {
                            Some(t) => self.expr(label, t)?,
                            None => super::lower::default_int(lo, hi),
                        });
                    }
                    out.push(match array {
                        true => Action::IntArray(name.clone(), lo.clone(), hi.clone(), len, init),
                        false => Action::Int(
                            name.clone(),
                            lo.clone(),
                            hi.clone(),
                            init.pop().unwrap_or(ast::Expr::Int(0)),
                        ),
                    });
                }
                (Scalar::Bool, false) => {
                    let mut init = Vec::new();
                    for v in &vals {
                        init.push(match v {
                            Some(t) => self.bool_value(label, t)?,
                            None => false,
                        });
                    }
                    out.push(match array {
                        true => Action::BoolArray(name.clone(), len, init),
                        false => Action::Bool(name.clone(), init.first().copied().unwrap_or(false)),
                    });
                }
                (Scalar::Clock, false) if vals.iter().any(Option::is_some) => {
                    for v in vals.iter().flatten() {
                        self.clock_initialiser(label, d.at, &Init::Expr(v.clone()))?;
                    }
                    if array {
                        out.extend(self.clock_array(&name, leaf.elements(), line, lines));
                    } else {
                        out.push(Action::Clock(name.clone()));
                    }
                }
                (Scalar::Chan(_), false) if vals.iter().any(Option::is_some) => {
                    return Err(label.syntax(d.at, "channels have no initialiser"))
                }
                (Scalar::Clock, false) if array => {
                    out.extend(self.clock_array(&name, leaf.elements(), line, lines));
                }
                (Scalar::Clock, false) => out.push(Action::Clock(name.clone())),
                (Scalar::Chan(k), false) => out.push(match array {
                    true => Action::ChannelArray(name.clone(), *k, len),
                    false => Action::Channel(name.clone(), *k),
                }),
                (Scalar::Void, _) => return Err(label.syntax(d.at, "a variable cannot be `void`")),
            }
            self.scopes.insert(&name, entry);
            lines.insert(name, line);
        }
        self.scopes.insert(&d.name, Entry::Compound(shape));
        lines.insert(d.name.clone(), line);
        Ok(out)
    }

    /// The clocks `name[0]`, `name[1]`, … of a clock array of `count`
    /// elements, and its table of zeros `name[]`, read where the index is
    /// computed so that an index out of range faults (see `clock_cases`).
    fn clock_array(
        &mut self,
        name: &str,
        count: i64,
        line: usize,
        lines: &mut HashMap<String, usize>,
    ) -> Vec<Action> {
        let zeros = format!("{name}[]");
        self.scopes.insert(&zeros, Entry::Name);
        lines.insert(zeros.clone(), line);
        let mut out = vec![Action::Table(zeros, vec![0; count as usize])];
        for k in 0..count {
            let element = format!("{name}[{k}]");
            self.scopes.insert(&element, Entry::Name);
            lines.insert(element.clone(), line);
            out.push(Action::Clock(element));
        }
        out
    }

    /// Declares the function-local array or struct `d`: one local per
    /// element, `buf[0]`, `buf[1]`, … (`c.n` for a field), and for each
    /// array a global table of zeros, `buf[]`, read where an index is
    /// computed so that an index out of range faults.
    pub(super) fn local_compound(
        &mut self,
        label: Label<'_>,
        ty: &TypeSpec,
        d: &Declarator,
    ) -> Result<Vec<ast::Stmt>> {
        let shape = self.shape(label, ty, &d.dims)?;
        if shape.elements() > MAX_ELEMENTS {
            return Err(label.unsupported(
                d.at,
                &format!(
                    "the local array or struct `{}` of {} elements, more than {MAX_ELEMENTS}",
                    d.name,
                    shape.elements()
                ),
                "each element is a local of the function",
            ));
        }
        let leaves = shape.leaves();
        let mut values = vec![Vec::new(); leaves.len()];
        self.initial_values(label, &shape, d.init.as_ref(), &mut values)?;
        // Names for the tables: unique among arrays of other lengths.
        let mut prefix = d.name.clone();
        let lengths: Vec<(String, i64)> = leaves
            .iter()
            .filter(|l| !l.dims.is_empty())
            .map(|l| (format!("{}[]", l.name(&prefix)), l.elements()))
            .collect();
        let clash = |p: &str, lengths: &[(String, i64)]| {
            lengths.iter().any(|(n, len)| {
                let n = n.replacen(&d.name, p, 1);
                self.local_tables.iter().any(|(m, k)| *m == n && k != len)
            })
        };
        let mut suffix = 1;
        while clash(&prefix, &lengths) {
            suffix += 1;
            prefix = format!("{}{suffix}", d.name);
        }
        let mut out = Vec::new();
        for (leaf, vals) in leaves.iter().zip(values) {
            let name = leaf.name(&d.name);
            let elements: Vec<String> = match leaf.dims.is_empty() {
                true => vec![name.clone()],
                false => (0..leaf.elements())
                    .map(|k| format!("{name}[{k}]"))
                    .collect(),
            };
            for (element, v) in elements.iter().zip(&vals) {
                let value = match (&leaf.scalar, v) {
                    (Scalar::Int(..), Some(t)) => self.expr(label, t)?,
                    (Scalar::Bool, Some(t)) => self.expr(label, t)?,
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
                out.push(ast::Stmt::Let {
                    name: element.clone(),
                    value,
                });
            }
            for element in &elements {
                self.scopes.insert(element, Entry::Local);
            }
            if !leaf.dims.is_empty() {
                let table = format!("{}[]", leaf.name(&prefix));
                self.scopes.insert(&table, Entry::Name);
                if !self.local_tables.iter().any(|(n, _)| *n == table) {
                    self.local_tables.push((table, leaf.elements()));
                }
            }
        }
        self.scopes
            .insert(&d.name, Entry::LocalArray(shape, prefix));
        Ok(out)
    }

    /// Appends to `out` (one list per leaf of `shape`) the initial value of
    /// each element, in row-major order; `None` for the default.
    fn initial_values(
        &self,
        label: Label<'_>,
        shape: &Shape,
        init: Option<&Init>,
        out: &mut [Vec<Option<Text>>],
    ) -> Result<()> {
        let count = |items: &[Init], n: usize, at: usize, what: &str| match items.len() == n {
            true => Ok(()),
            false => Err(label.syntax(
                at,
                format!(
                    "{what} takes {n} values in its `{{ .. }}`, {} given",
                    items.len()
                ),
            )),
        };
        match (shape, init) {
            (Shape::Leaf(_), None) => out[0].push(None),
            (Shape::Leaf(_), Some(Init::Expr(t))) => out[0].push(Some(t.clone())),
            (Shape::Leaf(_), Some(Init::List(_, at))) => {
                return Err(
                    label.syntax(*at, "a list initialises an array or a struct, not a scalar")
                )
            }
            (_, Some(Init::Expr(t))) => {
                let e = self.parse_expanded(label, t)?;
                let source = self.access(label, t, &e)?;
                let Some(source) = source else {
                    return Err(label.syntax(
                        t.at,
                        "an array or a struct is initialised with a list `{ .. }` \
                         or a variable of its type",
                    ));
                };
                if !shape.same_layout(&source.rest) {
                    return Err(label.unsupported(
                        t.at,
                        "initialising an array or a struct with one of a different type",
                        "both need the same fields and array lengths",
                    ));
                }
                element_texts(shape, without_comments(&t.text).trim(), t.at, out);
            }
            (Shape::Array(n, _, inner), None) => {
                for _ in 0..*n {
                    self.initial_values(label, inner, None, out)?;
                }
            }
            (Shape::Array(n, _, inner), Some(Init::List(items, at))) => {
                count(items, *n as usize, *at, "this array")?;
                for item in items {
                    self.initial_values(label, inner, Some(item), out)?;
                }
            }
            (Shape::Struct(fields), init) => {
                let items = match init {
                    Some(Init::List(items, at)) => {
                        count(items, fields.len(), *at, "this struct")?;
                        items.iter().map(Some).collect()
                    }
                    _ => vec![None; fields.len()],
                };
                let mut first = 0;
                for ((_, s), item) in fields.iter().zip(items) {
                    let n = s.leaf_count();
                    self.initial_values(label, s, item, &mut out[first..first + n])?;
                    first += n;
                }
            }
        }
        Ok(())
    }

    // ------------------------------------------------------------ expressions

    /// `e` with every access to a flattened variable replaced by the leaf
    /// element it reads.
    pub(super) fn flatten(&self, label: Label<'_>, t: &Text, e: &ast::Expr) -> Result<ast::Expr> {
        use ast::Expr as E;
        if let Some(access) = self.access(label, t, e)? {
            return self.leaf(label, t, access);
        }
        if matches!(e, E::Binary(op, _, _) if op.is_comparison()) {
            if let Some(found) = self.computed_clock(label, t, e)? {
                return self.clock_cases(label, t, e, found);
            }
        }
        let f = |e: &ast::Expr| self.flatten(label, t, e).map(Box::new);
        Ok(match e {
            E::Int(_) | E::Bool(_) => e.clone(),
            E::Name(p) => match p.name.strip_prefix(FIELD) {
                Some(field) => return Err(self.not_a_struct(label, t, field, None)),
                None => match (&p.process, self.scopes.get(&p.name)) {
                    (None, Some(Entry::Alias { target, .. })) => target.clone(),
                    _ => e.clone(),
                },
            },
            E::Index(a, i) => E::Index(f(a)?, f(i)?),
            E::Call(name, _) if matches!(self.scopes.get(name), Some(Entry::Inline(_))) => {
                return Err(label.unsupported(
                    self.at_name(t, name),
                    &format!(
                        "a call of `{name}`, a function with reference parameters, in a \
                         synchronisation, `select` or declaration"
                    ),
                    "such functions are inlined: call them in guards, invariants, updates \
                     and function bodies",
                ))
            }
            E::Call(name, args) => E::Call(
                name.clone(),
                args.iter()
                    .map(|a| self.flatten(label, t, a))
                    .collect::<Result<_>>()?,
            ),
            E::Unary(op, a) => E::Unary(*op, f(a)?),
            E::Binary(op, a, b) => E::Binary(*op, f(a)?, f(b)?),
            E::Cond(c, a, b) => E::Cond(f(c)?, f(a)?, f(b)?),
            E::Quantified {
                quantifier,
                var,
                range,
                body,
            } => E::Quantified {
                quantifier: *quantifier,
                var: var.clone(),
                range: match range {
                    ast::QuantRange::Bounds(lo, hi) => ast::QuantRange::Bounds(f(lo)?, f(hi)?),
                    ast::QuantRange::Type(n) => ast::QuantRange::Type(n.clone()),
                },
                body: f(body)?,
            },
        })
    }

    /// The first element of a clock array in `e` whose index is not
    /// constant: the expression as written, and its access.
    fn computed_clock(
        &self,
        label: Label<'_>,
        t: &Text,
        e: &ast::Expr,
    ) -> Result<Option<(ast::Expr, Access)>> {
        use ast::Expr as E;
        if let Some(a) = self.access(label, t, e)? {
            let constant = a.indices.iter().all(|(i, _)| self.eval(i).is_some());
            return Ok(match (&a.rest, constant) {
                (Shape::Leaf(Scalar::Clock), false) => Some((e.clone(), a)),
                _ => None,
            });
        }
        let children: Vec<&ast::Expr> = match e {
            E::Index(a, b) | E::Binary(_, a, b) => vec![a, b],
            E::Unary(_, a) => vec![a],
            E::Cond(c, a, b) => vec![c, a, b],
            E::Call(_, args) => args.iter().collect(),
            _ => Vec::new(),
        };
        for c in children {
            if let Some(found) = self.computed_clock(label, t, c)? {
                return Ok(Some(found));
            }
        }
        Ok(None)
    }

    /// The comparison `e` on the clock array element `found` (with a
    /// computed index) as a case split over the elements: `x[i] <= 5` is
    /// `x[][i] == 0 && (i == 0 && x[0] <= 5 || i == 1 && x[1] <= 5 || ..)`,
    /// where `x[]` is the table of zeros declared with the clocks,
    /// so that an index out of range faults as it does in UPPAAL.
    fn clock_cases(
        &self,
        label: Label<'_>,
        t: &Text,
        e: &ast::Expr,
        (written, a): (ast::Expr, Access),
    ) -> Result<ast::Expr> {
        use ast::{BinOp, Expr};
        let name = leaf_name(&a.head, &a.fields);
        let index = flat_index(&a.indices);
        let count: i64 = a.indices.iter().map(|(_, n)| *n).product();
        let mut cases: Option<Expr> = None;
        for k in 0..count {
            let case = replace(e, &written, &Expr::name(format!("{name}[{k}]")));
            let case = index
                .clone()
                .binary(BinOp::Eq, Expr::Int(k))
                .binary(BinOp::And, self.flatten(label, t, &case)?);
            cases = Some(match cases {
                None => case,
                Some(c) => c.binary(BinOp::Or, case),
            });
        }
        let in_range = Expr::name(a.zeros())
            .index(index)
            .binary(BinOp::Eq, Expr::Int(0));
        Ok(in_range.binary(BinOp::And, cases.unwrap_or(Expr::Bool(false))))
    }

    /// The assignment of `value` to the clock array element `a` (with a
    /// computed index): one assignment per element, under the same check
    /// of the index as [`clock_cases`](Self::clock_cases).
    fn clock_assignment(
        &self,
        label: Label<'_>,
        t: &Text,
        a: Access,
        op: ast::AssignOp,
        value: &ast::Expr,
    ) -> Result<ast::Stmt> {
        use ast::{BinOp, Expr};
        let name = leaf_name(&a.head, &a.fields);
        let index = flat_index(&a.indices);
        let count: i64 = a.indices.iter().map(|(_, n)| *n).product();
        let value = self.flatten(label, t, value)?;
        let mut chain = Vec::new();
        for k in (0..count).rev() {
            chain = vec![ast::Stmt::If {
                cond: index.clone().binary(BinOp::Eq, Expr::Int(k)),
                then: vec![ast::Stmt::Assign {
                    target: Expr::name(format!("{name}[{k}]")),
                    op,
                    value: value.clone(),
                }],
                otherwise: chain,
            }];
        }
        Ok(ast::Stmt::If {
            cond: Expr::name(a.zeros())
                .index(index)
                .binary(BinOp::Eq, Expr::Int(0)),
            then: chain,
            otherwise: Vec::new(),
        })
    }

    /// `s` with its accesses flattened; an assignment of a whole struct or
    /// array (`s = t`) becomes one assignment per element.
    pub(super) fn flatten_stmt(
        &self,
        label: Label<'_>,
        t: &Text,
        s: &ast::Stmt,
    ) -> Result<ast::Stmt> {
        match s {
            ast::Stmt::Assign { target, op, value } => {
                if let Some(whole) = self.access(label, t, target)? {
                    let constant = whole.indices.iter().all(|(i, _)| self.eval(i).is_some());
                    match &whole.rest {
                        Shape::Leaf(Scalar::Clock) if !constant => {
                            return self.clock_assignment(label, t, whole, *op, value)
                        }
                        Shape::Leaf(_) if !constant && whole.local.is_some() => {
                            return self.clock_assignment(label, t, whole, *op, value)
                        }
                        Shape::Leaf(_) => {}
                        _ => return self.whole_assignment(label, t, whole, *op, value),
                    }
                }
                Ok(ast::Stmt::Assign {
                    target: self.flatten(label, t, target)?,
                    op: *op,
                    value: self.flatten(label, t, value)?,
                })
            }
            ast::Stmt::Call(f, args) => Ok(ast::Stmt::Call(
                f.clone(),
                args.iter()
                    .map(|a| self.flatten(label, t, a))
                    .collect::<Result<_>>()?,
            )),
            other => Ok(other.clone()),
        }
    }

    fn whole_assignment(
        &self,
        label: Label<'_>,
        t: &Text,
        target: Access,
        op: ast::AssignOp,
        value: &ast::Expr,
    ) -> Result<ast::Stmt> {
        let at = self.at_name(t, &target.head);
        if op != ast::AssignOp::Set {
            return Err(label.unsupported(
                at,
                "compound assignment (`+=`, …) of a whole struct or array",
                "assign the fields one by one",
            ));
        }
        let Some(source) = self.access(label, t, value)? else {
            return Err(label.unsupported(
                at,
                "assigning a value that is not a struct or array variable to a whole struct or array",
                "assign a variable of the same type, or the fields one by one",
            ));
        };
        if !target.rest.same_layout(&source.rest) {
            return Err(label.unsupported(
                at,
                "struct or array assignment between different types",
                "both sides need the same fields and array lengths",
            ));
        }
        let mut stmts = Vec::new();
        for leaf in target.rest.leaves() {
            for k in 0..leaf.elements() {
                // The constant indices of element `k` of the leaf.
                let mut rest = k;
                let mut indices = vec![0; leaf.dims.len()];
                for (slot, n) in indices.iter_mut().zip(&leaf.dims).rev() {
                    *slot = rest % n;
                    rest /= n;
                }
                let element = |a: &Access| {
                    let mut fields = a.fields.clone();
                    fields.extend(leaf.fields.iter().cloned());
                    let mut ix = a.indices.clone();
                    ix.extend(
                        indices
                            .iter()
                            .zip(&leaf.dims)
                            .map(|(i, n)| (ast::Expr::Int(*i), *n)),
                    );
                    Access {
                        head: a.head.clone(),
                        fields,
                        indices: ix,
                        rest: Shape::Leaf(leaf.scalar.clone()),
                        local: a.local.clone(),
                    }
                };
                stmts.push(ast::Stmt::Assign {
                    target: self.leaf(label, t, element(&target))?,
                    op,
                    value: self.leaf(label, t, element(&source))?,
                });
            }
        }
        Ok(ast::Stmt::If {
            cond: ast::Expr::Bool(true),
            then: stmts,
            otherwise: Vec::new(),
        })
    }

    /// `e` as an access to a flattened variable, its indices flattened;
    /// `None` when `e` is no such access.
    fn access(&self, label: Label<'_>, t: &Text, e: &ast::Expr) -> Result<Option<Access>> {
        self.access_within(label, t, e, self.scopes.depth())
    }

    /// [`Self::access`] with names looked up in the first `depth` frames.
    fn access_within(
        &self,
        label: Label<'_>,
        t: &Text,
        e: &ast::Expr,
        depth: usize,
    ) -> Result<Option<Access>> {
        let Some((head, steps)) = chain(e) else {
            return Ok(None);
        };
        let mut access = match self.scopes.get_within(head, depth) {
            Some(Entry::Compound(shape)) => Access {
                head: head.to_string(),
                fields: Vec::new(),
                indices: Vec::new(),
                rest: shape.clone(),
                local: None,
            },
            Some(Entry::LocalArray(shape, prefix)) => Access {
                head: head.to_string(),
                fields: Vec::new(),
                indices: Vec::new(),
                rest: shape.clone(),
                local: Some(prefix.clone()),
            },
            // A reference parameter bound to (a part of) a struct or array.
            Some(Entry::Alias { target, depth }) => {
                match self.access_within(label, t, target, *depth)? {
                    Some(a) => a,
                    None => return Ok(None),
                }
            }
            _ => {
                if let Some(field) = steps.iter().find_map(|s| field_of(s)) {
                    return Err(self.not_a_struct(label, t, field, Some(head)));
                }
                return Ok(None);
            }
        };
        for step in steps {
            access.rest = match (access.rest, field_of(step)) {
                (Shape::Struct(fields), Some(f)) => {
                    match fields.into_iter().find(|(g, _)| g == f) {
                        Some((_, s)) => {
                            access.fields.push(f.to_string());
                            s
                        }
                        None => {
                            return Err(label.syntax(
                                t.at + find_word(&t.text, f).unwrap_or(0),
                                format!("`{}` has no field `{f}`", leaf_name(head, &access.fields)),
                            ))
                        }
                    }
                }
                (Shape::Array(n, lo, inner), None) => {
                    let index = self.flatten(label, t, step)?;
                    access.indices.push((from_zero(index, lo), n));
                    *inner
                }
                (_, Some(f)) => return Err(self.not_a_struct(label, t, f, Some(head))),
                (_, None) => {
                    return Err(label.syntax(
                        self.at_name(t, head),
                        format!(
                            "`{}` is indexed, but it is not an array",
                            leaf_name(head, &access.fields)
                        ),
                    ))
                }
            };
        }
        Ok(Some(access))
    }

    /// What the argument `t` of a template's reference parameter refers
    /// to: a variable, clock or channel, an element of an array (with
    /// constant indices), a struct or a part of one.
    pub(super) fn reference(&self, label: Label<'_>, t: &Text) -> Result<ast::Expr> {
        let e = self.parse_expanded(label, t)?;
        let constant = |indices: &mut dyn Iterator<Item = &ast::Expr>| {
            for i in indices {
                if let Some(v) = first_variable(i, &self.scopes) {
                    return Err(label.unsupported(
                        t.at,
                        "a reference parameter bound to an element whose index is not constant",
                        &format!("the index uses `{v}`; UPPAAL binds it once, clocksmith needs a constant"),
                    ));
                }
            }
            Ok(())
        };
        // A part of a flattened variable is kept as written: its uses walk
        // the variable's shape again (a flattened element would be walked
        // as if its flat index were the first one).
        if let Some(a) = self.access(label, t, &e)? {
            constant(&mut a.indices.iter().map(|(i, _)| i))?;
            return Ok(e);
        }
        let flat = self.flatten(label, t, &e)?;
        self.check_expr(label, t, &flat)?;
        let mut indices = Vec::new();
        let mut base = &flat;
        while let ast::Expr::Index(a, i) = base {
            indices.push(&**i);
            base = a;
        }
        constant(&mut indices.into_iter())?;
        match base {
            ast::Expr::Name(_) => Ok(flat),
            _ => Err(label.syntax(
                t.at,
                "a reference parameter is bound to a variable, clock or channel, \
                 an array element or a struct",
            )),
        }
    }

    /// What the argument `a` of an inlined function's reference parameter
    /// refers to: like [`reference`](Self::reference), but any index.
    pub(super) fn reference_in_call(
        &self,
        label: Label<'_>,
        t: &Text,
        a: &ast::Expr,
    ) -> Result<ast::Expr> {
        if self.access(label, t, a)?.is_some() {
            return Ok(a.clone());
        }
        let flat = self.flatten(label, t, a)?;
        self.check_expr(label, t, &flat)?;
        let mut base = &flat;
        while let ast::Expr::Index(inner, _) = base {
            base = inner;
        }
        match base {
            ast::Expr::Name(_) => Ok(flat),
            _ => Err(label.syntax(
                t.at,
                "a reference parameter is bound to a variable, clock or channel, \
                 an array element or a struct",
            )),
        }
    }

    /// The model expression of a leaf element.
    fn leaf(&self, label: Label<'_>, t: &Text, a: Access) -> Result<ast::Expr> {
        let at = self.at_name(t, &a.head);
        let Shape::Leaf(scalar) = &a.rest else {
            return Err(label.unsupported(
                at,
                &format!(
                    "a whole struct or array (`{}`) used as a value",
                    leaf_name(&a.head, &a.fields)
                ),
                "read it field by field and element by element; whole structs and arrays \
                 are only assigned (`s = t`)",
            ));
        };
        let name = leaf_name(&a.head, &a.fields);
        if a.indices.is_empty() {
            // A constant boolean field is replaced by its value.
            if let Some(Entry::BoolConst(b)) = self.scopes.get(&name) {
                return Ok(ast::Expr::Bool(*b));
            }
            return Ok(ast::Expr::name(name));
        }
        let split = matches!(scalar, Scalar::Clock) || a.local.is_some();
        if split {
            let constant: Option<Vec<i64>> = a.indices.iter().map(|(i, _)| self.eval(i)).collect();
            if constant.is_none() && a.local.is_some() {
                return Ok(self.local_element(&a, &name));
            }
            let Some(ix) = constant else {
                return Err(label.unsupported(
                    at,
                    &format!(
                        "a clock array element (`{name}[..]`) with a computed index outside \
                         a comparison or an assignment"
                    ),
                    "a computed index is read by splitting the comparison or assignment \
                     over the array's elements",
                ));
            };
            let Some(k) = flat_constant(&ix, &a.indices) else {
                return Err(label.syntax(at, format!("index out of range of the array `{name}`")));
            };
            return Ok(ast::Expr::name(format!("{name}[{k}]")));
        }
        let element = ast::Expr::name(name.clone()).index(flat_index(&a.indices));
        // A constant boolean table holds 0 and 1: read as a boolean.
        if matches!(scalar, Scalar::Bool) && self.scopes.table(&name).is_some() {
            return Ok(element.binary(ast::BinOp::Ne, ast::Expr::Int(0)));
        }
        Ok(element)
    }

    /// The element of the function-local array `a` (with a computed
    /// index), named `name[k]`: `buf[][i] == 0 ? (i == 0 ? buf[0] : i == 1 ?
    /// buf[1] : buf[2]) : buf[0]`, where reading the table `buf[]` faults
    /// when the index is out of range.
    fn local_element(&self, a: &Access, name: &str) -> ast::Expr {
        use ast::{BinOp, Expr};
        let index = flat_index(&a.indices);
        let count: i64 = a.indices.iter().map(|(_, n)| *n).product();
        let element = |k: i64| Expr::name(format!("{name}[{k}]"));
        let mut chain = element(count - 1);
        for k in (0..count - 1).rev() {
            chain = Expr::Cond(
                Box::new(index.clone().binary(BinOp::Eq, Expr::Int(k))),
                Box::new(element(k)),
                Box::new(chain),
            );
        }
        let in_range = Expr::name(a.zeros())
            .index(index)
            .binary(BinOp::Eq, Expr::Int(0));
        Expr::Cond(Box::new(in_range), Box::new(chain), Box::new(element(0)))
    }

    fn not_a_struct(
        &self,
        label: Label<'_>,
        t: &Text,
        field: &str,
        head: Option<&str>,
    ) -> ImportError {
        let what = match head {
            Some(h) => format!("`.{field}` after `{h}`, which is not a struct"),
            None => format!("`.{field}` after something that is not a struct variable"),
        };
        label.syntax(
            t.at + find_word(&t.text, field).map_or(0, |i| i.saturating_sub(1)),
            &what,
        )
    }

    fn at_name(&self, t: &Text, name: &str) -> usize {
        t.at + find_word(&t.text, name).unwrap_or(0)
    }
}

/// Appends to `out` (one list per leaf of `shape`) the text of each
/// element of the variable `path` of that shape, in row-major order:
/// `ring[0][0]`, `ring[0][1]`, …, indexed as written in UPPAAL.
fn element_texts(shape: &Shape, path: &str, at: usize, out: &mut [Vec<Option<Text>>]) {
    match shape {
        Shape::Leaf(_) => out[0].push(Some(Text {
            text: path.to_string(),
            at,
        })),
        Shape::Array(n, lo, inner) => {
            for k in 0..*n {
                element_texts(inner, &format!("{path}[{}]", k + lo), at, out);
            }
        }
        Shape::Struct(fields) => {
            let mut first = 0;
            for (f, s) in fields {
                let n = s.leaf_count();
                element_texts(s, &format!("{path}.{f}"), at, &mut out[first..first + n]);
                first += n;
            }
        }
    }
}

/// The index `index` into an array indexed from `lo`, counted from 0.
fn from_zero(index: ast::Expr, lo: i64) -> ast::Expr {
    match (lo, &index) {
        (0, _) => index,
        (_, ast::Expr::Int(k)) => ast::Expr::Int(k.saturating_sub(lo)),
        _ => index.binary(ast::BinOp::Sub, ast::Expr::Int(lo)),
    }
}

/// The flat index of constant indices `ix` into arrays of the lengths in
/// `dims`, if every index is in range.
fn flat_constant(ix: &[i64], dims: &[(ast::Expr, i64)]) -> Option<i64> {
    ix.iter().zip(dims).try_fold(0i64, |acc, (i, (_, n))| {
        (0..*n).contains(i).then(|| acc * n + i)
    })
}

/// The index into a leaf's flat array of the element at `indices` (each
/// with its array's length): `i * 4 + j` for `m[i][j]` of `int m[3][4]`.
/// An inner index out of its range gives `-1`, out of the flat array's
/// range too, so that it faults rather than read the next row; the
/// outermost index is checked by the flat array itself.
fn flat_index(indices: &[(ast::Expr, i64)]) -> ast::Expr {
    use ast::{BinOp, Expr};
    let Some(((first, _), inner)) = indices.split_first() else {
        return Expr::Int(0);
    };
    let mut flat = first.clone();
    let mut checks: Vec<Expr> = Vec::new();
    for (i, n) in inner {
        flat = flat
            .binary(BinOp::Mul, Expr::Int(*n))
            .binary(BinOp::Add, i.clone());
        match i {
            Expr::Int(k) if (0..*n).contains(k) => {}
            Expr::Int(_) => return Expr::Int(-1),
            _ => checks.push(
                Expr::Int(0)
                    .binary(BinOp::Le, i.clone())
                    .binary(BinOp::And, i.clone().binary(BinOp::Lt, Expr::Int(*n))),
            ),
        }
    }
    match checks.into_iter().reduce(|a, b| a.binary(BinOp::And, b)) {
        None => flat,
        Some(ok) => Expr::Cond(Box::new(ok), Box::new(flat), Box::new(Expr::Int(-1))),
    }
}

/// `e` with every occurrence of `from` replaced by `to`.
fn replace(e: &ast::Expr, from: &ast::Expr, to: &ast::Expr) -> ast::Expr {
    use ast::Expr as E;
    if e == from {
        return to.clone();
    }
    let r = |x: &ast::Expr| Box::new(replace(x, from, to));
    match e {
        E::Index(a, b) => E::Index(r(a), r(b)),
        E::Binary(op, a, b) => E::Binary(*op, r(a), r(b)),
        E::Unary(op, a) => E::Unary(*op, r(a)),
        E::Cond(c, a, b) => E::Cond(r(c), r(a), r(b)),
        E::Call(f, args) => E::Call(
            f.clone(),
            args.iter().map(|a| replace(a, from, to)).collect(),
        ),
        other => other.clone(),
    }
}
