//! Everything that can be checked when the macro expands, with every error
//! collected (`syn::Error::combine`) and pointed at the offending tokens.
//!
//! The rules mirror the builder's (`clocksmith_symbolic::model`): the same
//! scopes (globals; a template's parameters and locals; `let`, parameters,
//! `select` and `for` variables), the same types, the same places where a
//! value must be constant. A value that comes from a Rust block `{ .. }` is
//! unknown here; what depends on it is checked by the builder when the
//! model is built. Types that cannot be known (a `{ .. }` block, an
//! expression that already has an error) are `Any`, which never produces a
//! second error.

use crate::ast::*;
use std::collections::HashMap;
use syn::Ident;

/// What validation learnt that lowering needs: the values of constants
/// known at expansion time.
pub(crate) struct Checked {
    globals: HashMap<String, Option<i64>>,
    locals: Vec<HashMap<String, Option<i64>>>,
}

impl Checked {
    /// The value of the constant `name` as seen from template `template`
    /// (`None`: a global declaration), if it is known now.
    pub(crate) fn constant(&self, template: Option<usize>, name: &Ident) -> Option<i64> {
        let key = name.to_string();
        if let Some(t) = template.and_then(|t| self.locals.get(t)) {
            if let Some(v) = t.get(&key) {
                return *v;
            }
        }
        self.globals.get(&key).copied().flatten()
    }
}

/// Checks the network; all errors combined into one.
pub(crate) fn network(net: &Network) -> Result<Checked, syn::Error> {
    let mut v = Validator {
        errors: net.deferred.clone(),
        fns: Vec::new(),
    };
    let mut globals = Scope::default();
    v.decls(&mut globals, None, &net.decls);
    let mut locals = Vec::new();
    let mut seen: HashMap<String, ()> = HashMap::new();
    for t in &net.templates {
        if seen.insert(t.name.to_string(), ()).is_some() {
            v.error(
                Sp::of(&t.name),
                format!(
                    "`{}` is declared twice: automaton and template names must be distinct",
                    t.name
                ),
            );
        }
        locals.push(v.template(&globals, t));
    }
    if let Some(s) = &net.system {
        v.system(&globals, &net.templates, s);
    }
    // In source order, as rustc reports its own.
    let mut errors = v.errors;
    errors.sort_by_key(|e| {
        let at = e.span().start();
        (at.line, at.column)
    });
    let mut errors = errors.into_iter();
    match errors.next() {
        None => Ok(Checked {
            globals: globals.constants(),
            locals: locals.iter().map(Scope::constants).collect(),
        }),
        Some(mut first) => {
            for e in errors {
                first.combine(e);
            }
            Err(first)
        }
    }
}

/// A type; `Any` is unknown (a Rust block, or an expression with an error).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum T {
    Int,
    Bool,
    Any,
}

impl From<Ty> for T {
    fn from(t: Ty) -> T {
        match t {
            Ty::Int => T::Int,
            Ty::Bool => T::Bool,
        }
    }
}

/// What a local binding is, for messages.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum LocalKind {
    Let,
    FnParam,
    Select,
    Loop,
}

/// What a name stands for.
#[derive(Clone, Debug)]
enum Entity {
    Const(Option<i64>),
    Param,
    /// A network parameter; `known` if its range is known now (and has
    /// more than one value: a single value makes it a constant).
    NetParam {
        known: bool,
    },
    Table(Option<i64>),
    Var {
        ty: Ty,
        array: Option<Option<i64>>,
    },
    Clock,
    Chan {
        array: bool,
    },
    Fn(usize),
    /// A function of this scope whose declaration comes later.
    LaterFn,
    Local {
        ty: T,
        mutable: bool,
        kind: LocalKind,
    },
}

impl Entity {
    fn describe(&self) -> &'static str {
        match self {
            Entity::Const(_) => "a constant",
            Entity::Param => "a template parameter",
            Entity::NetParam { .. } => "a network parameter, fixed for a run",
            Entity::Table(_) => "a table",
            Entity::Var { array: Some(_), .. } => "an array",
            Entity::Var { .. } => "a variable",
            Entity::Clock => "a clock",
            Entity::Chan { .. } => "a channel",
            Entity::Fn(_) | Entity::LaterFn => "a function",
            Entity::Local { kind, .. } => match kind {
                LocalKind::Let => "a `let` binding",
                LocalKind::FnParam => "a function parameter",
                LocalKind::Select => "a `select` variable",
                LocalKind::Loop => "a loop variable",
            },
        }
    }
}

/// The names of one level: the globals, or one template's parameters and locals.
#[derive(Default)]
struct Scope {
    names: HashMap<String, Entity>,
    /// Where each name was declared.
    spans: HashMap<String, proc_macro2::Span>,
}

impl Scope {
    fn get(&self, name: &Ident) -> Option<&Entity> {
        self.names.get(&name.to_string())
    }

    fn constants(&self) -> HashMap<String, Option<i64>> {
        self.names
            .iter()
            .filter_map(|(k, e)| match e {
                Entity::Const(v) => Some((k.clone(), *v)),
                _ => None,
            })
            .collect()
    }
}

/// A function's signature.
struct Sig {
    params: Vec<Ty>,
    ret: Option<Ty>,
    writes: bool,
}

/// Where an expression or statement is, which decides what is allowed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Mode {
    /// A value needed when the model is built: constants, ranges, lengths.
    Constant,
    /// A guard or invariant: no effects.
    Pure,
    /// An update.
    Update,
    /// A function body with this result type.
    Function(Option<Ty>),
}

/// The context of one expression or body.
struct Cx<'a> {
    global: &'a Scope,
    template: Option<&'a Scope>,
    locals: Vec<(String, Entity)>,
    mode: Mode,
    /// Whether the body being checked assigns model state.
    writes: bool,
}

impl<'a> Cx<'a> {
    fn new(global: &'a Scope, template: Option<&'a Scope>, mode: Mode) -> Self {
        Cx {
            global,
            template,
            locals: Vec::new(),
            mode,
            writes: false,
        }
    }

    fn lookup(&self, name: &Ident) -> Option<&Entity> {
        let key = name.to_string();
        if let Some((_, e)) = self.locals.iter().rev().find(|(n, _)| *n == key) {
            return Some(e);
        }
        self.template
            .and_then(|t| t.get(name))
            .or_else(|| self.global.get(name))
    }

    fn with_mode(&self, mode: Mode) -> Cx<'a> {
        Cx {
            global: self.global,
            template: self.template,
            locals: self.locals.clone(),
            mode,
            writes: false,
        }
    }

    /// The value of a constant expression, if it is known now.
    fn fold(&self, e: &Expr) -> Option<i64> {
        match &e.kind {
            ExprKind::Int(v) => Some(*v),
            ExprKind::Name(n) => match self.lookup(n) {
                Some(Entity::Const(v)) => *v,
                _ => None,
            },
            ExprKind::Unary(UnOp::Neg, a) => self.fold(a)?.checked_neg(),
            ExprKind::Binary(op, a, b) => {
                let (x, y) = (self.fold(a)?, self.fold(b)?);
                match op {
                    BinOp::Add => x.checked_add(y),
                    BinOp::Sub => x.checked_sub(y),
                    BinOp::Mul => x.checked_mul(y),
                    BinOp::Div => x.checked_div(y),
                    BinOp::Rem => x.checked_rem(y),
                    _ => None,
                }
            }
            ExprKind::Call(f, args) if self.lookup(f).is_none() => {
                let vals: Option<Vec<i64>> = args.iter().map(|a| self.fold(a)).collect();
                match (f.to_string().as_str(), vals?.as_slice()) {
                    ("min", [x, y]) => Some(*x.min(y)),
                    ("max", [x, y]) => Some(*x.max(y)),
                    ("abs", [x]) => x.checked_abs(),
                    _ => None,
                }
            }
            _ => None,
        }
    }
}

struct Validator {
    errors: Vec<syn::Error>,
    fns: Vec<Sig>,
}

/// "1 argument", "2 arguments".
fn arguments(n: usize) -> String {
    format!("{n} argument{}", if n == 1 { "" } else { "s" })
}

fn ty_name(t: T) -> &'static str {
    match t {
        T::Int => "an integer",
        T::Bool => "a boolean",
        T::Any => "a value",
    }
}

impl Validator {
    fn error(&mut self, sp: Sp, message: impl std::fmt::Display) {
        self.errors.push(sp.error(message));
    }

    fn clock_as_integer(&mut self, name: &Ident) {
        self.error(
            Sp::of(name),
            format!(
                "clock `{name}` is used as an integer; a clock may only be compared with a \
                 clock-free integer (`{name} <= e`) or reset (`{name} = e`)"
            ),
        );
    }

    // ---- declarations ----

    /// Declares `decls` into `scope`; `template` is the scope's template
    /// (for locals) or `None` (for the globals).
    fn decls(&mut self, scope: &mut Scope, global: Option<&Scope>, decls: &[Decl]) {
        // Functions are known from the start of their scope, so that calling
        // one before its declaration is reported as such.
        for d in decls {
            if let Decl::Fn(f) = d {
                scope
                    .names
                    .entry(f.name.to_string())
                    .or_insert(Entity::LaterFn);
            }
        }
        let mut declared: Vec<String> = Vec::new();
        for d in decls {
            let name = d.name();
            let key = name.to_string();
            let clash = declared.contains(&key)
                || matches!(scope.names.get(&key), Some(e) if !matches!(e, Entity::LaterFn));
            if clash {
                self.duplicate(scope, name);
            }
            declared.push(key.clone());
            let entity = self.decl(scope, global, d);
            if !clash {
                scope.names.insert(key.clone(), entity);
                scope.spans.insert(key, name.span());
            }
        }
    }

    fn duplicate(&mut self, scope: &Scope, name: &Ident) {
        let key = name.to_string();
        let what = scope.names.get(&key).map(Entity::describe);
        let line = scope.spans.get(&key).map(|s| s.start().line);
        let message = match (what, line) {
            (Some(what), Some(line)) if line > 0 => {
                format!("`{name}` is declared twice: it is already {what}, declared on line {line}")
            }
            _ => format!("`{name}` is declared twice"),
        };
        self.error(Sp::of(name), message);
    }

    fn decl(&mut self, scope: &Scope, global: Option<&Scope>, d: &Decl) -> Entity {
        let (g, t) = match global {
            Some(g) => (g, Some(scope)),
            None => (scope, None),
        };
        let cx = Cx::new(g, t, Mode::Constant);
        match d {
            Decl::Const(c) => {
                self.integer(&cx, &c.value);
                Entity::Const(cx.fold(&c.value))
            }
            Decl::Param(p) => {
                if global.is_some() {
                    self.error(
                        Sp::of(&p.name),
                        format!(
                            "parameter `{}` is declared in a template: network parameters are \
                             global, declare it before the automata",
                            p.name
                        ),
                    );
                }
                match self.range(&cx, &p.range, &p.name) {
                    Some((lo, hi)) if lo == hi => Entity::Const(Some(lo)),
                    Some(_) => Entity::NetParam { known: true },
                    None => Entity::NetParam { known: false },
                }
            }
            Decl::Table(t) => self.table(&cx, t),
            Decl::Var(v) => self.var(&cx, v),
            Decl::Clock(_) => Entity::Clock,
            Decl::Chan(c) => {
                if let Some(len) = &c.len {
                    self.length(&cx, len, "an array of channels");
                }
                Entity::Chan {
                    array: c.len.is_some(),
                }
            }
            Decl::Fn(f) => {
                let sig = self.function(&cx, f);
                self.fns.push(sig);
                Entity::Fn(self.fns.len() - 1)
            }
        }
    }

    fn table(&mut self, cx: &Cx, t: &TableDecl) -> Entity {
        let declared = match &t.len {
            TableLen::Infer => None,
            TableLen::Literal(n) => Some(*n),
            TableLen::Name(n) => match cx.lookup(n) {
                Some(Entity::Const(Some(v))) => Some(*v),
                Some(Entity::Const(None)) => {
                    self.error(
                        Sp::of(n),
                        format!(
                            "the length of table `{}` must be known when the macro expands, \
                             but `{n}` comes from a Rust block; write `_` to take the length of the value",
                            t.name
                        ),
                    );
                    None
                }
                Some(e) => {
                    let what = e.describe();
                    self.error(
                        Sp::of(n),
                        format!("`{n}` is {what}; the length of a table is a constant"),
                    );
                    None
                }
                None => {
                    self.error(Sp::of(n), format!("cannot find `{n}` in this network"));
                    None
                }
            },
        };
        let (found, sp) = match &t.value {
            TableValue::List(entries, sp) => (Some(entries.len() as i64), *sp),
            TableValue::Repeat(_, n, sp) => (Some(*n), *sp),
            TableValue::Splice(_) => (None, Sp::of(&t.name)),
        };
        if let (Some(d), Some(f)) = (declared, found) {
            if d != f {
                self.error(
                    sp,
                    format!("table `{}` has {f} entries, but its type says {d}", t.name),
                );
            }
        }
        if found == Some(0) || declared == Some(0) {
            self.error(sp, format!("table `{}` is empty", t.name));
        }
        Entity::Table(found.or(declared))
    }

    fn var(&mut self, cx: &Cx, v: &VarDecl) -> Entity {
        let (ty, bounds) = match &v.elem {
            ElemType::Bool => (Ty::Bool, None),
            ElemType::Range(r) => (Ty::Int, self.range(cx, r, &v.name)),
        };
        let len = v
            .len
            .as_ref()
            .map(|l| self.length(cx, l, &format!("array `{}`", v.name)));
        let check_init = |this: &mut Self, e: &Expr| {
            let found = this.expr(cx, e);
            match ty {
                Ty::Bool => {
                    if !matches!(
                        e.kind,
                        ExprKind::Bool(_) | ExprKind::Splice(_) | ExprKind::Error
                    ) {
                        this.error(
                            e.sp,
                            "the initial value of a boolean is `true`, `false` or a Rust block `{ .. }`",
                        );
                    }
                }
                Ty::Int => {
                    if found == T::Bool {
                        this.error(
                            e.sp,
                            format!(
                                "expected an integer, found a boolean: `{}` is an integer variable",
                                v.name
                            ),
                        );
                    }
                    if let (Some((lo, hi)), Some(x)) = (bounds, cx.fold(e)) {
                        if !(lo..=hi).contains(&x) {
                            this.error(
                                e.sp,
                                format!(
                                    "initial value {x} is outside the range {lo}..={hi} of `{}`",
                                    v.name
                                ),
                            );
                        }
                    }
                }
            }
        };
        match (&v.init, len) {
            (Init::Scalar(e), None) => check_init(self, e),
            (Init::Scalar(e), Some(_)) => check_init(self, e),
            (Init::List(items, sp), len) => {
                if len.is_none() {
                    self.error(
                        *sp,
                        format!(
                            "a list initialises an array; `{}` is a single variable",
                            v.name
                        ),
                    );
                }
                for e in items {
                    check_init(self, e);
                }
                if let Some(Some(n)) = len {
                    if items.len() as i64 != n {
                        self.error(
                            *sp,
                            format!(
                                "array `{}` has {n} elements, but {} initial values are given",
                                v.name,
                                items.len()
                            ),
                        );
                    }
                }
            }
            (Init::Repeat(e, count, sp), len) => {
                if len.is_none() {
                    self.error(
                        *sp,
                        format!(
                            "`[v; N]` initialises an array; `{}` is a single variable",
                            v.name
                        ),
                    );
                }
                check_init(self, e);
                self.integer(cx, count);
                if let (Some(Some(n)), Some(c)) = (len, cx.fold(count)) {
                    if c != n {
                        self.error(
                            count.sp,
                            format!(
                                "array `{}` has {n} elements, but this repeats {c} times",
                                v.name
                            ),
                        );
                    }
                }
            }
        }
        Entity::Var { ty, array: len }
    }

    /// Checks a range of constants; its bounds if known now.
    fn range(&mut self, cx: &Cx, r: &Range, name: &Ident) -> Option<(i64, i64)> {
        let cx = cx.with_mode(Mode::Constant);
        self.integer(&cx, &r.lo);
        self.integer(&cx, &r.hi);
        let lo = cx.fold(&r.lo)?;
        let hi = cx.fold(&r.hi)?;
        let hi = if r.inclusive { hi } else { hi.checked_sub(1)? };
        if lo > hi {
            self.error(
                r.sp,
                format!("the range of `{name}` is empty: it has no value from {lo} to {hi}"),
            );
            return None;
        }
        Some((lo, hi))
    }

    /// Checks an array length; its value if known now.
    fn length(&mut self, cx: &Cx, len: &Expr, what: &str) -> Option<i64> {
        let cx = cx.with_mode(Mode::Constant);
        self.integer(&cx, len);
        let n = cx.fold(len)?;
        if n < 1 {
            self.error(
                len.sp,
                format!("{what} needs at least one element, not {n}"),
            );
        }
        Some(n)
    }

    fn function(&mut self, outer: &Cx, f: &FnDecl) -> Sig {
        let ret = f.ret.map(|(t, _)| t);
        let mut cx = outer.with_mode(Mode::Function(ret));
        for (i, p) in f.params.iter().enumerate() {
            if f.params[..i].iter().any(|q| q.name == p.name) {
                self.error(
                    Sp::of(&p.name),
                    format!("parameter `{}` is declared twice", p.name),
                );
            }
            cx.locals.push((
                p.name.to_string(),
                Entity::Local {
                    ty: p.ty.into(),
                    mutable: p.mutable,
                    kind: LocalKind::FnParam,
                },
            ));
        }
        self.stmts(&mut cx, &f.body);
        if let Some((t, _)) = f.ret {
            if !returns(&f.body) {
                self.error(
                    f.body_end,
                    format!(
                        "function `{}` must return {}: end its body with the value",
                        f.name,
                        t.describe()
                    ),
                );
            }
        }
        Sig {
            params: f.params.iter().map(|p| p.ty).collect(),
            ret,
            writes: cx.writes,
        }
    }

    // ---- templates ----

    fn template(&mut self, global: &Scope, t: &Template) -> Scope {
        let mut scope = Scope::default();
        let what = if t.is_template {
            "template"
        } else {
            "automaton"
        };
        for p in &t.params {
            if scope.names.contains_key(&p.name.to_string()) {
                self.duplicate(&scope, &p.name);
            }
            if let Some(r) = &p.range {
                self.range(&Cx::new(global, None, Mode::Constant), r, &p.name);
            }
            scope.names.insert(p.name.to_string(), Entity::Param);
            scope.spans.insert(p.name.to_string(), p.name.span());
        }
        self.decls(&mut scope, Some(global), &t.decls);

        let mut first_init: Option<&Ident> = None;
        for (i, l) in t.locations.iter().enumerate() {
            if let Some(first) = t.locations[..i].iter().find(|m| m.name == l.name) {
                let line = first.name.span().start().line;
                self.error(
                    Sp::of(&l.name),
                    format!(
                        "location `{}` is declared twice, first on line {line}",
                        l.name
                    ),
                );
            }
            if let Some(sp) = l.init {
                match first_init {
                    None => first_init = Some(&l.name),
                    Some(first) => self.error(
                        sp,
                        format!(
                            "{what} `{}` has two initial locations, `{first}` and `{}`",
                            t.name, l.name
                        ),
                    ),
                }
            }
            if let Some(inv) = &l.invariant {
                let cx = Cx::new(global, Some(&scope), Mode::Pure);
                self.boolean(&cx, inv, "an invariant");
            }
        }
        if first_init.is_none() {
            self.error(
                Sp::of(&t.name),
                format!(
                    "{what} `{}` has no initial location: mark one `init location ..`",
                    t.name
                ),
            );
        }
        for e in &t.edges {
            for end in [&e.source, &e.target] {
                if !t.locations.iter().any(|l| l.name == *end) {
                    self.error(
                        Sp::of(end),
                        format!("{what} `{}` has no location `{end}`", t.name),
                    );
                }
            }
            let mut cx = Cx::new(global, Some(&scope), Mode::Pure);
            for s in &e.selects {
                if let Some(r) = &s.range {
                    self.range(&cx, r, &s.name);
                }
                cx.locals.push((
                    s.name.to_string(),
                    Entity::Local {
                        ty: T::Int,
                        mutable: false,
                        kind: LocalKind::Select,
                    },
                ));
            }
            if let Some(g) = &e.guard {
                self.boolean(&cx, g, "a guard");
            }
            if let Some(s) = &e.sync {
                self.sync(&cx, s);
            }
            cx.mode = Mode::Update;
            self.stmts(&mut cx, &e.update);
        }
        scope
    }

    fn sync(&mut self, cx: &Cx, s: &SyncLabel) {
        let name = &s.channel;
        match (cx.lookup(name), &s.index) {
            (None, _) => self.error(Sp::of(name), format!("cannot find channel `{name}`")),
            (Some(Entity::Chan { array: true }), None) => self.error(
                Sp::of(name),
                format!("`{name}` is an array of channels: synchronise on an element, `{name}[i]`"),
            ),
            (Some(Entity::Chan { array: false }), Some(i)) => {
                self.error(i.sp, format!("`{name}` is a single channel, not an array"))
            }
            (Some(Entity::Chan { .. }), index) => {
                if let Some(i) = index {
                    self.integer(cx, i);
                }
            }
            (Some(other), _) => {
                let what = other.describe();
                self.error(
                    Sp::of(name),
                    format!("`{name}` is not a channel (it is {what}); `sync` needs a channel"),
                )
            }
        }
    }

    // ---- the system line ----

    fn system(&mut self, global: &Scope, templates: &[Template], s: &System) {
        let cx = Cx::new(global, None, Mode::Constant);
        let mut names: Vec<String> = Vec::new();
        for entry in &s.entries {
            let Some(t) = templates.iter().find(|t| t.name == entry.template) else {
                self.error(
                    Sp::of(&entry.template),
                    format!("no automaton or template named `{}`", entry.template),
                );
                continue;
            };
            let mut values: Vec<Option<i64>> = Vec::new();
            let mut any_range = false;
            if let Some(args) = &entry.args {
                if args.len() != t.params.len() && t.params.is_empty() {
                    let what = if t.is_template {
                        "template"
                    } else {
                        "automaton"
                    };
                    self.error(
                        entry.sp,
                        format!("{what} `{0}` has no parameters: write `{0}`", t.name),
                    );
                } else if args.len() != t.params.len() {
                    let what = if t.is_template {
                        "template"
                    } else {
                        "automaton"
                    };
                    self.error(
                        entry.sp,
                        format!(
                            "{what} `{}` takes {}, {} given",
                            t.name,
                            arguments(t.params.len()),
                            args.len()
                        ),
                    );
                }
                for (a, p) in args
                    .iter()
                    .zip(t.params.iter().map(Some).chain(std::iter::repeat(None)))
                {
                    let prange = p.and_then(|p| p.range.as_ref()).and_then(|r| {
                        let hi = cx.fold(&r.hi)?;
                        Some((
                            cx.fold(&r.lo)?,
                            if r.inclusive { hi } else { hi.checked_sub(1)? },
                        ))
                    });
                    match a {
                        SystemArg::Value(v) => {
                            let x = self.arg_value(&cx, v);
                            if let (Some(x), Some((lo, hi)), Some(p)) = (x, prange, p) {
                                if !(lo..=hi).contains(&x) {
                                    self.error(
                                        arg_sp(v).unwrap_or(entry.sp),
                                        format!(
                                            "argument {x} is outside the range {lo}..={hi} of parameter `{}`",
                                            p.name
                                        ),
                                    );
                                }
                            }
                            values.push(x);
                        }
                        SystemArg::Range {
                            lo,
                            hi,
                            inclusive,
                            sp,
                        } => {
                            any_range = true;
                            let l = self.arg_value(&cx, lo);
                            let h = self.arg_value(&cx, hi);
                            if let (Some(l), Some(h)) = (l, h) {
                                let h = if *inclusive { h } else { h.saturating_sub(1) };
                                if l > h {
                                    self.error(
                                        *sp,
                                        format!("the range of instances is empty: no value from {l} to {h}"),
                                    );
                                } else if let (Some((plo, phi)), Some(p)) = (prange, p) {
                                    if l < plo || h > phi {
                                        self.error(
                                            *sp,
                                            format!(
                                                "the range {l}..={h} exceeds the range {plo}..={phi} of parameter `{}`",
                                                p.name
                                            ),
                                        );
                                    }
                                }
                            }
                            values.push(None);
                        }
                    }
                }
            }
            if let (Some(alias), true) = (&entry.alias, any_range) {
                self.error(
                    entry.sp,
                    format!("`{alias}` names one process: give single values, not ranges"),
                );
            }
            // Names of processes, where known now, must be distinct.
            let name = match (&entry.alias, &entry.args) {
                (Some(a), _) => Some(a.to_string()),
                (None, None) if t.params.is_empty() => Some(t.name.to_string()),
                (None, Some(_)) if t.params.is_empty() => Some(t.name.to_string()),
                (None, Some(_)) if !any_range && values.iter().all(Option::is_some) => {
                    let vs: Vec<String> = values.iter().flatten().map(i64::to_string).collect();
                    Some(format!("{}({})", t.name, vs.join(", ")))
                }
                _ => None,
            };
            if let Some(n) = name {
                if names.contains(&n) {
                    self.error(entry.sp, format!("two processes are named `{n}`"));
                }
                names.push(n);
            }
        }
    }

    fn arg_value(&mut self, cx: &Cx, v: &ArgValue) -> Option<i64> {
        match v {
            ArgValue::Int(x, _) => Some(*x),
            ArgValue::Name(n) => match cx.lookup(n) {
                Some(Entity::Const(v)) => *v,
                Some(e) => {
                    let what = e.describe();
                    self.error(
                        Sp::of(n),
                        format!("`{n}` is {what}; an instance argument is a global constant"),
                    );
                    None
                }
                None => {
                    self.error(
                        Sp::of(n),
                        format!("cannot find constant `{n}` in this network"),
                    );
                    None
                }
            },
            ArgValue::Splice(_) | ArgValue::Error => None,
        }
    }

    // ---- statements ----

    fn stmts(&mut self, cx: &mut Cx, stmts: &[Stmt]) {
        let mark = cx.locals.len();
        for s in stmts {
            self.stmt(cx, s);
        }
        cx.locals.truncate(mark);
    }

    fn stmt(&mut self, cx: &mut Cx, s: &Stmt) {
        match s {
            Stmt::Assign {
                target, op, value, ..
            } => self.assign(cx, target, *op, value),
            Stmt::If {
                cond,
                then,
                otherwise,
            } => {
                self.boolean(cx, cond, "the condition of `if`");
                self.stmts(cx, then);
                self.stmts(cx, otherwise);
            }
            Stmt::Let {
                name,
                mutable,
                ty,
                value,
            } => {
                let found = self.expr(cx, value);
                let ty = match ty {
                    Some((t, _)) => {
                        let t = T::from(*t);
                        self.expect(value, t, found);
                        t
                    }
                    None => found,
                };
                cx.locals.push((
                    name.to_string(),
                    Entity::Local {
                        ty,
                        mutable: *mutable,
                        kind: LocalKind::Let,
                    },
                ));
            }
            Stmt::For { name, range, body } => {
                self.range(cx, range, name);
                let mark = cx.locals.len();
                cx.locals.push((
                    name.to_string(),
                    Entity::Local {
                        ty: T::Int,
                        mutable: false,
                        kind: LocalKind::Loop,
                    },
                ));
                self.stmts(cx, body);
                cx.locals.truncate(mark);
            }
            Stmt::Call { name, args, sp } => {
                if is_builtin(cx, name) {
                    self.error(
                        *sp,
                        format!("`{name}(..)` computes a value; use it in an expression"),
                    );
                    return;
                }
                if let Some(sig) = self.call(cx, name, args, *sp) {
                    if self.fns[sig].writes {
                        cx.writes = true;
                    }
                }
            }
            Stmt::Return { value, sp } => match cx.mode {
                Mode::Function(ret) => match (ret, value) {
                    (None, Some(v)) => {
                        self.expr(cx, v);
                        self.error(v.sp, "this function returns no value (it has no `-> i32`)");
                    }
                    (Some(t), None) => {
                        self.error(*sp, format!("this function must return {}", t.describe()))
                    }
                    (Some(t), Some(v)) => {
                        let found = self.expr(cx, v);
                        self.expect(v, t.into(), found);
                    }
                    (None, None) => {}
                },
                _ => self.error(*sp, "`return` is only allowed in a function"),
            },
        }
    }

    fn assign(&mut self, cx: &mut Cx, target: &Expr, op: AssignOp, value: &Expr) {
        let target_ty: T = match &target.kind {
            ExprKind::Name(n) => match cx.lookup(n).cloned() {
                None => {
                    self.error(Sp::of(n), format!("cannot find `{n}` in this network"));
                    T::Any
                }
                Some(Entity::Var { ty, array: None }) => {
                    cx.writes = true;
                    ty.into()
                }
                Some(Entity::Var { array: Some(_), .. }) => {
                    self.error(
                        Sp::of(n),
                        format!("`{n}` is an array: assign to an element, `{n}[i] = ..`"),
                    );
                    T::Any
                }
                Some(Entity::Clock) => {
                    cx.writes = true;
                    if op != AssignOp::Set {
                        self.clock_as_integer(n);
                        self.expr(cx, value);
                        return;
                    }
                    self.integer(cx, value);
                    return;
                }
                Some(Entity::Local {
                    ty, mutable, kind, ..
                }) => {
                    if !mutable {
                        let msg = match kind {
                            LocalKind::Let => format!(
                                "cannot assign to `{n}`: a `let` binding is immutable; write `let mut {n}`"
                            ),
                            LocalKind::FnParam => format!(
                                "cannot assign to parameter `{n}`: declare it `mut {n}` to change it"
                            ),
                            LocalKind::Select => {
                                format!("cannot assign to `select` variable `{n}`")
                            }
                            LocalKind::Loop => format!("cannot assign to loop variable `{n}`"),
                        };
                        self.error(Sp::of(n), msg);
                    }
                    ty
                }
                Some(e) => {
                    let what = e.describe();
                    self.error(Sp::of(n), format!("cannot assign to `{n}`: it is {what}"));
                    T::Any
                }
            },
            ExprKind::Index(base, index) => {
                let Some(n) = base.as_name() else {
                    self.error(target.sp, "cannot assign to this expression");
                    return;
                };
                match cx.lookup(n).cloned() {
                    Some(Entity::Var {
                        ty,
                        array: Some(len),
                    }) => {
                        cx.writes = true;
                        self.index_value(cx, n, index, len);
                        ty.into()
                    }
                    Some(Entity::Clock) => {
                        self.clock_as_integer(n);
                        T::Any
                    }
                    Some(Entity::Table(_)) => {
                        self.error(
                            Sp::of(n),
                            format!(
                                "cannot assign to `{n}`: it is a table, whose entries are constant"
                            ),
                        );
                        T::Any
                    }
                    None => {
                        self.error(Sp::of(n), format!("cannot find `{n}` in this network"));
                        T::Any
                    }
                    Some(e) => {
                        let what = e.describe();
                        self.error(Sp::of(n), format!("`{n}` is {what}, not an array"));
                        T::Any
                    }
                }
            }
            _ => {
                self.error(target.sp, "cannot assign to this expression");
                self.expr(cx, value);
                return;
            }
        };
        let found = self.expr(cx, value);
        if op == AssignOp::Set {
            self.expect(value, target_ty, found);
        } else {
            if target_ty == T::Bool {
                self.error(
                    target.sp,
                    format!(
                        "arithmetic on a boolean: `{}=` needs an integer variable",
                        op_symbol(op)
                    ),
                );
            }
            self.arith_operand(value, found, op_symbol(op));
        }
    }

    // ---- expressions ----

    /// Reports a type mismatch (unless either side is unknown).
    fn expect(&mut self, e: &Expr, want: T, found: T) {
        if want != T::Any && found != T::Any && want != found {
            self.error(
                e.sp,
                format!("expected {}, found {}", ty_name(want), ty_name(found)),
            );
        }
    }

    fn integer(&mut self, cx: &Cx, e: &Expr) {
        let t = self.expr(cx, e);
        self.expect(e, T::Int, t);
    }

    fn boolean(&mut self, cx: &Cx, e: &Expr, what: &str) {
        let t = self.expr(cx, e);
        if t == T::Int {
            self.error(e.sp, format!("{what} must be a boolean, found an integer"));
        }
    }

    fn arith_operand(&mut self, e: &Expr, t: T, op: &str) {
        if t == T::Bool {
            self.error(
                e.sp,
                format!("arithmetic on a boolean: `{op}` needs integers, this is a boolean"),
            );
        }
    }

    fn expr(&mut self, cx: &Cx, e: &Expr) -> T {
        match &e.kind {
            ExprKind::Int(_) => T::Int,
            ExprKind::Bool(_) => T::Bool,
            ExprKind::Error | ExprKind::Splice(_) => T::Any,
            ExprKind::Name(n) => self.name(cx, n),
            ExprKind::Index(base, index) => {
                let Some(n) = base.as_name() else {
                    self.expr(cx, base);
                    self.error(
                        base.sp,
                        "only an array or a table can be indexed, by its name",
                    );
                    return T::Any;
                };
                match cx.lookup(n).cloned() {
                    Some(Entity::Var {
                        ty,
                        array: Some(len),
                    }) => {
                        if cx.mode == Mode::Constant {
                            self.not_constant(n, "an array");
                        }
                        self.index_value(cx, n, index, len);
                        ty.into()
                    }
                    Some(Entity::Table(len)) => {
                        self.index_value(cx, n, index, len);
                        T::Int
                    }
                    Some(Entity::Clock) => {
                        self.clock_as_integer(n);
                        T::Any
                    }
                    None => {
                        self.error(Sp::of(n), format!("cannot find `{n}` in this network"));
                        T::Any
                    }
                    Some(other) => {
                        let what = other.describe();
                        self.error(
                            Sp::of(n),
                            format!("`{n}` is {what}; only an array or a table can be indexed"),
                        );
                        self.expr(cx, index);
                        T::Any
                    }
                }
            }
            ExprKind::Call(name, args) => {
                if is_builtin(cx, name) {
                    let arity = if name == "abs" { 1 } else { 2 };
                    if args.len() != arity {
                        self.error(
                            e.sp,
                            format!("`{name}` takes {}, {} given", arguments(arity), args.len()),
                        );
                    }
                    for a in args {
                        let t = self.expr(cx, a);
                        self.arith_operand(a, t, &name.to_string());
                    }
                    return T::Int;
                }
                if cx.mode == Mode::Constant && cx.lookup(name).is_some() {
                    self.not_constant(name, "a function call");
                }
                let Some(f) = self.call(cx, name, args, e.sp) else {
                    return T::Any;
                };
                let (ret, writes) = (self.fns[f].ret, self.fns[f].writes);
                if writes && ret.is_some() {
                    self.error(
                        Sp::of(name),
                        format!(
                            "function `{name}` assigns model variables; call it as a statement of \
                             an update, not inside an expression"
                        ),
                    );
                }
                match ret {
                    Some(t) => t.into(),
                    None => {
                        self.error(
                            Sp::of(name),
                            format!("function `{name}` returns no value; call it as a statement of an update"),
                        );
                        T::Any
                    }
                }
            }
            ExprKind::Unary(op, a) => {
                let t = self.expr(cx, a);
                match op {
                    UnOp::Neg => {
                        self.arith_operand(a, t, "-");
                        T::Int
                    }
                    UnOp::Not => {
                        if t == T::Int {
                            self.error(a.sp, "`!` needs a boolean, this is an integer");
                        }
                        T::Bool
                    }
                }
            }
            ExprKind::Binary(op, a, b)
                if !op.is_arithmetic()
                    && !op.is_logical()
                    && (self.mentions_clock(cx, a) || self.mentions_clock(cx, b)) =>
            {
                self.clock_constraint(cx, e, a, b)
            }
            ExprKind::Binary(op, a, b) => {
                let ta = self.expr(cx, a);
                let tb = self.expr(cx, b);
                if op.is_arithmetic() {
                    self.arith_operand(a, ta, op.symbol());
                    self.arith_operand(b, tb, op.symbol());
                    if let (BinOp::Div | BinOp::Rem, Some(0)) = (op, cx.fold(b)) {
                        self.error(b.sp, "division by zero");
                    }
                    T::Int
                } else if op.is_logical() {
                    for (x, t) in [(a, ta), (b, tb)] {
                        if t == T::Int {
                            self.error(
                                x.sp,
                                format!("`{}` needs booleans, this is an integer", op.symbol()),
                            );
                        }
                    }
                    T::Bool
                } else if op.is_ordering() {
                    for (x, t) in [(a, ta), (b, tb)] {
                        if t == T::Bool {
                            self.error(
                                x.sp,
                                format!("`{}` compares integers, this is a boolean", op.symbol()),
                            );
                        }
                    }
                    T::Bool
                } else {
                    if ta != T::Any && tb != T::Any && ta != tb {
                        self.error(
                            e.sp,
                            format!("cannot compare {} with {}", ty_name(ta), ty_name(tb)),
                        );
                    }
                    T::Bool
                }
            }
            ExprKind::Quantified(q) => {
                let Quantified {
                    quantifier,
                    var,
                    range,
                    body,
                } = &**q;
                // Bounds known when the model is built; an empty range is
                // allowed (`forall` over it holds, `sum` is 0).
                let constant = cx.with_mode(Mode::Constant);
                self.integer(&constant, &range.lo);
                self.integer(&constant, &range.hi);
                // The bound variable hides any other name, in the body only.
                let mut inner = cx.with_mode(cx.mode);
                inner.locals.push((
                    var.to_string(),
                    Entity::Local {
                        ty: T::Int,
                        mutable: false,
                        kind: LocalKind::Loop,
                    },
                ));
                let kw = quantifier.keyword();
                match quantifier {
                    Quantifier::Forall | Quantifier::Exists => {
                        self.boolean(&inner, body, &format!("the body of `{kw}`"));
                        T::Bool
                    }
                    // As in UPPAAL, a boolean term counts as 1 or 0.
                    Quantifier::Sum => {
                        self.expr(&inner, body);
                        T::Int
                    }
                }
            }
            ExprKind::Cond(c, a, b) => {
                self.boolean(cx, c, "the condition of `if`");
                let ta = self.expr(cx, a);
                let tb = self.expr(cx, b);
                if ta != T::Any && tb != T::Any && ta != tb {
                    self.error(
                        b.sp,
                        format!(
                            "the branches of `if` differ: {} and {}",
                            ty_name(ta),
                            ty_name(tb)
                        ),
                    );
                }
                if ta == T::Any {
                    tb
                } else {
                    ta
                }
            }
        }
    }

    fn not_constant(&mut self, n: &Ident, what: &str) {
        self.error(
            Sp::of(n),
            format!("`{n}` is {what}; a value known when the model is built is needed here"),
        );
    }

    fn name(&mut self, cx: &Cx, n: &Ident) -> T {
        match cx.lookup(n) {
            None => {
                self.error(Sp::of(n), format!("cannot find `{n}` in this network"));
                T::Any
            }
            Some(Entity::Const(_)) | Some(Entity::Param) => T::Int,
            Some(Entity::NetParam { known }) => {
                if cx.mode == Mode::Constant && *known {
                    self.error(
                        Sp::of(n),
                        format!(
                            "`{n}` is a network parameter with more than one value; a value \
                             known when the model is built is needed here"
                        ),
                    );
                }
                T::Int
            }
            Some(Entity::Local { ty, .. }) => {
                let ty = *ty;
                if cx.mode == Mode::Constant {
                    self.not_constant(n, "a local variable");
                }
                ty
            }
            Some(Entity::Var { ty, array: None }) => {
                let ty = *ty;
                if cx.mode == Mode::Constant {
                    self.not_constant(n, "a variable");
                }
                ty.into()
            }
            Some(Entity::Var { array: Some(_), .. }) => {
                self.error(Sp::of(n), format!("`{n}` is an array: index it, `{n}[i]`"));
                T::Any
            }
            Some(Entity::Table(_)) => {
                self.error(Sp::of(n), format!("`{n}` is a table: index it, `{n}[i]`"));
                T::Any
            }
            Some(Entity::Clock) => {
                self.clock_as_integer(n);
                T::Any
            }
            Some(Entity::Chan { .. }) => {
                self.error(
                    Sp::of(n),
                    format!("`{n}` is a channel; channels are used only in `sync: {n}!` or `{n}?`"),
                );
                T::Any
            }
            Some(Entity::Fn(_)) | Some(Entity::LaterFn) => {
                self.error(
                    Sp::of(n),
                    format!("`{n}` is a function: call it, `{n}(..)`"),
                );
                T::Any
            }
        }
    }

    /// Checks an index into an array or table of length `len` (if known).
    fn index_value(&mut self, cx: &Cx, n: &Ident, index: &Expr, len: Option<i64>) {
        self.integer(cx, index);
        if let (Some(i), Some(len)) = (cx.fold(index), len) {
            if !(0..len).contains(&i) {
                self.error(
                    index.sp,
                    format!("index {i} is out of bounds: `{n}` has {len} elements"),
                );
            }
        }
    }

    /// Checks a call of a declared function; its index in `fns` if found.
    fn call(&mut self, cx: &Cx, name: &Ident, args: &[Expr], sp: Sp) -> Option<usize> {
        let types: Vec<(T, &Expr)> = args.iter().map(|a| (self.expr(cx, a), a)).collect();
        match cx.lookup(name) {
            None => {
                self.error(
                    Sp::of(name),
                    format!("cannot find function `{name}` in this network"),
                );
                None
            }
            Some(Entity::LaterFn) => {
                self.error(
                    Sp::of(name),
                    format!(
                        "function `{name}` is called before it is declared (recursion is not supported)"
                    ),
                );
                None
            }
            Some(Entity::Fn(f)) => {
                let f = *f;
                let params = self.fns[f].params.clone();
                if params.len() != args.len() {
                    self.error(
                        sp,
                        format!(
                            "function `{name}` takes {}, {} given",
                            arguments(params.len()),
                            args.len()
                        ),
                    );
                } else {
                    for ((t, a), p) in types.into_iter().zip(params) {
                        self.expect(a, p.into(), t);
                    }
                }
                Some(f)
            }
            Some(other) => {
                let what = other.describe();
                self.error(Sp::of(name), format!("`{name}` is {what}, not a function"));
                None
            }
        }
    }

    fn bare_clock<'e>(&self, cx: &Cx, e: &'e Expr) -> Option<&'e Ident> {
        let n = e.as_name()?;
        matches!(cx.lookup(n), Some(Entity::Clock)).then_some(n)
    }

    fn mentions_clock(&self, cx: &Cx, e: &Expr) -> bool {
        match &e.kind {
            ExprKind::Name(n) => matches!(cx.lookup(n), Some(Entity::Clock)),
            ExprKind::Int(_) | ExprKind::Bool(_) | ExprKind::Splice(_) | ExprKind::Error => false,
            ExprKind::Index(a, b) | ExprKind::Binary(_, a, b) => {
                self.mentions_clock(cx, a) || self.mentions_clock(cx, b)
            }
            ExprKind::Call(_, args) => args.iter().any(|a| self.mentions_clock(cx, a)),
            ExprKind::Unary(_, a) => self.mentions_clock(cx, a),
            ExprKind::Quantified(q) => self.mentions_clock(cx, &q.body),
            ExprKind::Cond(c, a, b) => {
                self.mentions_clock(cx, c)
                    || self.mentions_clock(cx, a)
                    || self.mentions_clock(cx, b)
            }
        }
    }

    /// A comparison that mentions a clock: it must be `x ~ e` (or `e ~ x`)
    /// with `e` an integer free of clocks.
    fn clock_constraint(&mut self, cx: &Cx, e: &Expr, a: &Expr, b: &Expr) -> T {
        let diagonal = |this: &mut Self| {
            this.error(
                e.sp,
                "diagonal clock constraints are not supported: digital clocks are capped one by \
                 one, which is exact for `x ~ c` but not for differences `x - y ~ c`",
            );
        };
        match (self.bare_clock(cx, a), self.bare_clock(cx, b)) {
            (Some(_), Some(_)) => diagonal(self),
            (Some(_), None) | (None, Some(_)) => {
                let bound = if self.bare_clock(cx, a).is_some() {
                    b
                } else {
                    a
                };
                if self.mentions_clock(cx, bound) {
                    diagonal(self);
                } else {
                    self.integer(cx, bound);
                }
            }
            (None, None) => {
                if self.mentions_clock(cx, a) && self.mentions_clock(cx, b)
                    || is_difference(self, cx, a)
                    || is_difference(self, cx, b)
                {
                    diagonal(self);
                } else {
                    // The clock sits inside arithmetic: report it there.
                    self.expr(cx, a);
                    self.expr(cx, b);
                }
            }
        }
        T::Bool
    }
}

fn is_difference(v: &Validator, cx: &Cx, e: &Expr) -> bool {
    matches!(&e.kind, ExprKind::Binary(BinOp::Sub | BinOp::Add, l, r)
        if v.mentions_clock(cx, l) && v.mentions_clock(cx, r))
}

fn is_builtin(cx: &Cx, name: &Ident) -> bool {
    (name == "min" || name == "max" || name == "abs") && cx.lookup(name).is_none()
}

fn op_symbol(op: AssignOp) -> &'static str {
    match op {
        AssignOp::Set => "=",
        AssignOp::Add => "+",
        AssignOp::Sub => "-",
        AssignOp::Mul => "*",
        AssignOp::Div => "/",
        AssignOp::Rem => "%",
    }
}

fn arg_sp(v: &ArgValue) -> Option<Sp> {
    match v {
        ArgValue::Int(_, sp) => Some(*sp),
        ArgValue::Name(n) => Some(Sp::of(n)),
        ArgValue::Splice(b) => Some(Sp::of(b)),
        ArgValue::Error => None,
    }
}

/// Whether a statement list returns on every path.
fn returns(stmts: &[Stmt]) -> bool {
    stmts.iter().any(|s| match s {
        Stmt::Return { .. } => true,
        Stmt::If {
            then, otherwise, ..
        } => returns(then) && returns(otherwise),
        _ => false,
    })
}
