//! The builder: how programs, importers and the `network!` macro construct a
//! [`Network`]. Declarations are collected as given (text or syntax trees)
//! and resolved, type-checked and instantiated by [`NetworkBuilder::build`].

use super::error::ModelError;
use super::resolve::{Context, Entity, Resolver, Scope};
use super::{
    Array, ArrayId, Channel, ChannelArray, ChannelArrayId, ChannelId, ChannelKind, ChannelRef,
    Clock, ClockId, Constant, Direction, Edge, Expr, Function, FunctionId, Interval, Location,
    LocationId, LocationKind, Network, Parameter, Process, ProcessId, Select, Sync, Table, TableId,
    Type, Var, VarId,
};
use crate::syntax::{self, ast};

/// Something the builder accepts as an expression: a syntax tree, text in
/// the expression syntax (parsed when the network is built), or an integer.
pub trait IntoExpr {
    /// Converts into the builder's stored form.
    fn into_source(self) -> ExprSource;
}

/// An expression as given to the builder.
#[derive(Clone, Debug)]
pub enum ExprSource {
    /// A syntax tree.
    Ast(ast::Expr),
    /// Text, parsed at build time.
    Text(String),
}

impl IntoExpr for ast::Expr {
    fn into_source(self) -> ExprSource {
        ExprSource::Ast(self)
    }
}
impl IntoExpr for &str {
    fn into_source(self) -> ExprSource {
        ExprSource::Text(self.to_string())
    }
}
impl IntoExpr for String {
    fn into_source(self) -> ExprSource {
        ExprSource::Text(self)
    }
}
impl IntoExpr for i64 {
    fn into_source(self) -> ExprSource {
        ExprSource::Ast(ast::Expr::Int(self))
    }
}
impl IntoExpr for i32 {
    fn into_source(self) -> ExprSource {
        ExprSource::Ast(ast::Expr::Int(self as i64))
    }
}
impl IntoExpr for bool {
    fn into_source(self) -> ExprSource {
        ExprSource::Ast(ast::Expr::Bool(self))
    }
}

/// Something the builder accepts as a statement list: syntax trees or text.
pub trait IntoStmts {
    /// Converts into the builder's stored form.
    fn into_source(self) -> StmtSource;
}

/// Statements as given to the builder.
#[derive(Clone, Debug)]
pub enum StmtSource {
    /// Syntax trees.
    Ast(Vec<ast::Stmt>),
    /// Text, parsed at build time.
    Text(String),
}

impl IntoStmts for Vec<ast::Stmt> {
    fn into_source(self) -> StmtSource {
        StmtSource::Ast(self)
    }
}
impl IntoStmts for &str {
    fn into_source(self) -> StmtSource {
        StmtSource::Text(self.to_string())
    }
}
impl IntoStmts for String {
    fn into_source(self) -> StmtSource {
        StmtSource::Text(self)
    }
}

fn parsed_expr(src: &ExprSource, at: &str) -> Result<ast::Expr, ModelError> {
    match src {
        ExprSource::Ast(e) => Ok(e.clone()),
        ExprSource::Text(t) => syntax::parse_expr(t).map_err(|error| ModelError::Syntax {
            at: at.to_string(),
            error,
        }),
    }
}

fn parsed_stmts(src: &StmtSource, at: &str) -> Result<Vec<ast::Stmt>, ModelError> {
    match src {
        StmtSource::Ast(s) => Ok(s.clone()),
        StmtSource::Text(t) => syntax::parse_stmts(t).map_err(|error| ModelError::Syntax {
            at: at.to_string(),
            error,
        }),
    }
}

/// A variable declaration: scalar (`len == None`) or array.
#[derive(Clone, Debug)]
struct VarDecl {
    name: String,
    ty: Type,
    lo: ExprSource,
    hi: ExprSource,
    len: Option<ExprSource>,
    init: Vec<ExprSource>,
}

#[derive(Clone, Debug)]
enum Decl {
    Const(String, ExprSource),
    Param(String, ExprSource, ExprSource),
    Table(String, Vec<i64>),
    Var(VarDecl),
    Clock(String),
    Channel(String, ChannelKind, Option<ExprSource>),
    Function(FunctionSpec),
}

/// Declarations shared by the network (globals) and templates (locals).
#[derive(Clone, Debug, Default)]
struct Decls(Vec<Decl>);

impl Decls {
    fn int(&mut self, name: &str, lo: impl IntoExpr, hi: impl IntoExpr, init: impl IntoExpr) {
        self.0.push(Decl::Var(VarDecl {
            name: name.into(),
            ty: Type::Int,
            lo: lo.into_source(),
            hi: hi.into_source(),
            len: None,
            init: vec![init.into_source()],
        }));
    }
    fn boolean(&mut self, name: &str, init: bool) {
        self.0.push(Decl::Var(VarDecl {
            name: name.into(),
            ty: Type::Bool,
            lo: 0.into_source(),
            hi: 1.into_source(),
            len: None,
            // Initial values are resolved as integer constants; a boolean is 0 or 1.
            init: vec![(init as i64).into_source()],
        }));
    }
    fn int_array(
        &mut self,
        name: &str,
        lo: impl IntoExpr,
        hi: impl IntoExpr,
        len: impl IntoExpr,
        init: Vec<ExprSource>,
    ) {
        self.0.push(Decl::Var(VarDecl {
            name: name.into(),
            ty: Type::Int,
            lo: lo.into_source(),
            hi: hi.into_source(),
            len: Some(len.into_source()),
            init,
        }));
    }
    fn bool_array(&mut self, name: &str, len: impl IntoExpr, init: Vec<bool>) {
        self.0.push(Decl::Var(VarDecl {
            name: name.into(),
            ty: Type::Bool,
            lo: 0.into_source(),
            hi: 1.into_source(),
            len: Some(len.into_source()),
            init: init.into_iter().map(|b| (b as i64).into_source()).collect(),
        }));
    }
}

/// Declarations in both the network and templates.
macro_rules! declaration_methods {
    () => {
        /// Declares an integer constant (its value may use earlier constants).
        pub fn constant(&mut self, name: &str, value: impl IntoExpr) -> &mut Self {
            self.decls
                .0
                .push(Decl::Const(name.into(), value.into_source()));
            self
        }
        /// Declares a lookup table, a constant integer array.
        pub fn table(&mut self, name: &str, values: impl Into<Vec<i64>>) -> &mut Self {
            self.decls.0.push(Decl::Table(name.into(), values.into()));
            self
        }
        /// Declares an integer variable with the inclusive range `lo..=hi`.
        pub fn int(
            &mut self,
            name: &str,
            lo: impl IntoExpr,
            hi: impl IntoExpr,
            init: impl IntoExpr,
        ) -> &mut Self {
            self.decls.int(name, lo, hi, init);
            self
        }
        /// Declares a boolean variable.
        pub fn boolean(&mut self, name: &str, init: bool) -> &mut Self {
            self.decls.boolean(name, init);
            self
        }
        /// Declares an array of `len` integers in `lo..=hi`. `init` has one
        /// value per element, or a single value for all of them.
        pub fn int_array<I: IntoExpr>(
            &mut self,
            name: &str,
            lo: impl IntoExpr,
            hi: impl IntoExpr,
            len: impl IntoExpr,
            init: impl IntoIterator<Item = I>,
        ) -> &mut Self {
            let init = init.into_iter().map(IntoExpr::into_source).collect();
            self.decls.int_array(name, lo, hi, len, init);
            self
        }
        /// Declares an array of `len` booleans. `init` has one value per
        /// element, or a single value for all of them.
        pub fn bool_array(
            &mut self,
            name: &str,
            len: impl IntoExpr,
            init: impl Into<Vec<bool>>,
        ) -> &mut Self {
            self.decls.bool_array(name, len, init.into());
            self
        }
        /// Declares a clock.
        pub fn clock(&mut self, name: &str) -> &mut Self {
            self.decls.0.push(Decl::Clock(name.into()));
            self
        }
        /// Declares a channel.
        pub fn channel(&mut self, name: &str, kind: ChannelKind) -> &mut Self {
            self.decls.0.push(Decl::Channel(name.into(), kind, None));
            self
        }
        /// Declares an array of `len` channels of one kind.
        pub fn channel_array(
            &mut self,
            name: &str,
            kind: ChannelKind,
            len: impl IntoExpr,
        ) -> &mut Self {
            self.decls
                .0
                .push(Decl::Channel(name.into(), kind, Some(len.into_source())));
            self
        }
        /// Declares a function.
        pub fn function(&mut self, f: FunctionSpec) -> &mut Self {
            self.decls.0.push(Decl::Function(f));
            self
        }
    };
}

/// A function declaration for the builder.
#[derive(Clone, Debug)]
#[must_use]
pub struct FunctionSpec {
    name: String,
    params: Vec<(String, Type)>,
    returns: Option<Type>,
    body: StmtSource,
}

impl FunctionSpec {
    /// A function named `name` with no parameters, no result and an empty body.
    pub fn new(name: &str) -> Self {
        FunctionSpec {
            name: name.into(),
            params: Vec::new(),
            returns: None,
            body: StmtSource::Ast(Vec::new()),
        }
    }
    /// Adds a parameter.
    pub fn param(mut self, name: &str, ty: Type) -> Self {
        self.params.push((name.into(), ty));
        self
    }
    /// Sets the result type.
    pub fn returns(mut self, ty: Type) -> Self {
        self.returns = Some(ty);
        self
    }
    /// Sets the body.
    pub fn body(mut self, body: impl IntoStmts) -> Self {
        self.body = body.into_source();
        self
    }
}

/// A location of a template under construction.
#[derive(Clone, Debug)]
pub struct LocationSpec {
    name: String,
    kind: LocationKind,
    initial: bool,
    invariant: Option<ExprSource>,
}

impl LocationSpec {
    /// Marks it as the initial location.
    pub fn initial(&mut self) -> &mut Self {
        self.initial = true;
        self
    }
    /// Marks it urgent.
    pub fn urgent(&mut self) -> &mut Self {
        self.kind = LocationKind::Urgent;
        self
    }
    /// Marks it committed.
    pub fn committed(&mut self) -> &mut Self {
        self.kind = LocationKind::Committed;
        self
    }
    /// Sets its kind.
    pub fn kind(&mut self, kind: LocationKind) -> &mut Self {
        self.kind = kind;
        self
    }
    /// Sets its invariant.
    pub fn invariant(&mut self, inv: impl IntoExpr) -> &mut Self {
        self.invariant = Some(inv.into_source());
        self
    }
}

#[derive(Clone, Debug)]
enum SyncSource {
    Text(String),
    Ast(ast::Expr, Direction),
}

/// An edge of a template under construction.
#[derive(Clone, Debug)]
pub struct EdgeSpec {
    source: String,
    target: String,
    selects: Vec<(String, ExprSource, ExprSource)>,
    guard: Option<ExprSource>,
    sync: Option<SyncSource>,
    update: Vec<StmtSource>,
}

impl EdgeSpec {
    /// Adds `select name : lo..=hi`: the edge exists once per value.
    pub fn select(&mut self, name: &str, lo: impl IntoExpr, hi: impl IntoExpr) -> &mut Self {
        self.selects
            .push((name.into(), lo.into_source(), hi.into_source()));
        self
    }
    /// Sets the guard.
    pub fn guard(&mut self, guard: impl IntoExpr) -> &mut Self {
        self.guard = Some(guard.into_source());
        self
    }
    /// Sets the synchronisation from text: `c!`, `c?`, `go[i]!`.
    pub fn sync(&mut self, text: &str) -> &mut Self {
        self.sync = Some(SyncSource::Text(text.into()));
        self
    }
    /// Sets the synchronisation from a channel expression (a name or an
    /// indexed name) and a direction.
    pub fn sync_ast(&mut self, channel: ast::Expr, direction: Direction) -> &mut Self {
        self.sync = Some(SyncSource::Ast(channel, direction));
        self
    }
    /// Appends statements to the update.
    pub fn update(&mut self, update: impl IntoStmts) -> &mut Self {
        self.update.push(update.into_source());
        self
    }
}

/// A template (or a plain automaton: a template without parameters).
#[derive(Clone, Debug)]
pub struct TemplateBuilder {
    name: String,
    params: Vec<(String, ExprSource, ExprSource)>,
    decls: Decls,
    locations: Vec<LocationSpec>,
    edges: Vec<EdgeSpec>,
}

impl TemplateBuilder {
    /// Adds an integer parameter ranging over `lo..=hi`.
    pub fn param(&mut self, name: &str, lo: impl IntoExpr, hi: impl IntoExpr) -> &mut Self {
        self.params
            .push((name.into(), lo.into_source(), hi.into_source()));
        self
    }

    declaration_methods!();

    /// Adds a location; configure it through the returned reference.
    pub fn location(&mut self, name: &str) -> &mut LocationSpec {
        self.locations.push(LocationSpec {
            name: name.into(),
            kind: LocationKind::Normal,
            initial: false,
            invariant: None,
        });
        let last = self.locations.len() - 1;
        &mut self.locations[last]
    }

    /// Adds an edge from `source` to `target`; configure it through the returned reference.
    pub fn edge(&mut self, source: &str, target: &str) -> &mut EdgeSpec {
        self.edges.push(EdgeSpec {
            source: source.into(),
            target: target.into(),
            selects: Vec::new(),
            guard: None,
            sync: None,
            update: Vec::new(),
        });
        let last = self.edges.len() - 1;
        &mut self.edges[last]
    }
}

/// An instance to create: its alias, its template and its arguments.
type PlannedInstance<'a> = (Option<String>, &'a TemplateBuilder, Vec<i64>);

#[derive(Clone, Debug)]
struct Instance {
    alias: Option<String>,
    template: String,
    args: Option<Vec<i64>>,
}

/// Builds a [`Network`]. Declarations may be given in any form the
/// [`IntoExpr`]/[`IntoStmts`] traits accept; nothing is checked until
/// [`build`](Self::build), which reports the first mistake it finds.
///
/// ```
/// use clocksmith_symbolic::model::{NetworkBuilder, ChannelKind};
/// let mut b = NetworkBuilder::new();
/// b.int("n", 0, 3, 0);
/// let p = b.automaton("P");
/// p.clock("x");
/// p.location("A").initial().invariant("x <= 2");
/// p.edge("A", "A").guard("x == 2 && n < 3").update("x = 0; n += 1");
/// let net = b.build().unwrap();
/// assert_eq!(net.processes()[0].name, "P");
/// ```
#[derive(Clone, Debug, Default)]
#[must_use]
pub struct NetworkBuilder {
    decls: Decls,
    templates: Vec<TemplateBuilder>,
    system: Vec<Instance>,
}

impl NetworkBuilder {
    /// An empty builder.
    pub fn new() -> Self {
        Self::default()
    }

    declaration_methods!();

    /// Declares a network parameter ranging over `lo..=hi` (constant
    /// expressions): an integer fixed for a run but unknown, usable wherever
    /// a constant is except where a single value is needed (array lengths,
    /// ranges, initial values, `select` and `for` bounds), and never
    /// assigned. The network then has one initial state per valuation; see
    /// [`Network::parameters`] and [`Network::with_valuation`]. A parameter
    /// whose range holds one value is exactly a constant. Not to be confused
    /// with [`TemplateBuilder::param`], a template's instance parameter.
    pub fn parameter(&mut self, name: &str, lo: impl IntoExpr, hi: impl IntoExpr) -> &mut Self {
        self.decls
            .0
            .push(Decl::Param(name.into(), lo.into_source(), hi.into_source()));
        self
    }

    /// Adds an automaton (a template without parameters, instantiated once
    /// under its own name unless the system says otherwise).
    pub fn automaton(&mut self, name: &str) -> &mut TemplateBuilder {
        self.template(name)
    }

    /// Adds a template; give it parameters with [`TemplateBuilder::param`].
    pub fn template(&mut self, name: &str) -> &mut TemplateBuilder {
        self.templates.push(TemplateBuilder {
            name: name.into(),
            params: Vec::new(),
            decls: Decls::default(),
            locations: Vec::new(),
            edges: Vec::new(),
        });
        let last = self.templates.len() - 1;
        &mut self.templates[last]
    }

    /// Adds one process to the system: `template(args)`, named `template`
    /// when `args` is empty and `template(args)` otherwise.
    pub fn instance(&mut self, template: &str, args: impl Into<Vec<i64>>) -> &mut Self {
        self.system.push(Instance {
            alias: None,
            template: template.into(),
            args: Some(args.into()),
        });
        self
    }

    /// Adds one process under its own name: `system Left = P(1);`.
    pub fn named_instance(
        &mut self,
        name: &str,
        template: &str,
        args: impl Into<Vec<i64>>,
    ) -> &mut Self {
        self.system.push(Instance {
            alias: Some(name.into()),
            template: template.into(),
            args: Some(args.into()),
        });
        self
    }

    /// Adds one process per valuation of the template's parameters, in
    /// lexicographic order: `system P;` with `P(pid: 1..=N)` gives `P(1)` … `P(N)`.
    pub fn instances(&mut self, template: &str) -> &mut Self {
        self.system.push(Instance {
            alias: None,
            template: template.into(),
            args: None,
        });
        self
    }

    /// Validates everything and builds the network.
    pub fn build(&self) -> Result<Network, ModelError> {
        let mut net = Network {
            constants: Vec::new(),
            tables: Vec::new(),
            vars: Vec::new(),
            arrays: Vec::new(),
            clocks: Vec::new(),
            channels: Vec::new(),
            channel_arrays: Vec::new(),
            functions: Vec::new(),
            processes: Vec::new(),
            parameters: Vec::new(),
            reduction: None,
            scopes: Vec::new(),
            global_scope: Scope::default(),
        };
        let mut global = Scope::default();
        declare(&mut net, &mut global, None, "", &self.decls)?;
        net.global_scope = global;

        let instances = self.instances_to_build(&net)?;
        let mut specs = Vec::new();
        for (alias, template, args) in instances {
            let name = match (&alias, args.is_empty()) {
                (Some(a), _) => a.clone(),
                (None, true) => template.name.clone(),
                (None, false) => {
                    let a: Vec<String> = args.iter().map(i64::to_string).collect();
                    format!("{}({})", template.name, a.join(", "))
                }
            };
            if net.processes.iter().any(|p| p.name == name) {
                return Err(ModelError::ProcessNameClash { name });
            }
            net.processes.push(skeleton(template, &name, &args)?);
            net.scopes.push(Scope::default());
            specs.push((template, args));
        }
        for (i, (template, args)) in specs.into_iter().enumerate() {
            instantiate(&mut net, ProcessId(i as u32), template, &args)?;
        }
        compute_clock_caps(&mut net)?;
        Ok(net)
    }

    fn instances_to_build(&self, net: &Network) -> Result<Vec<PlannedInstance<'_>>, ModelError> {
        let default: Vec<Instance> = self
            .templates
            .iter()
            .map(|t| Instance {
                alias: None,
                template: t.name.clone(),
                args: None,
            })
            .collect();
        let entries = if self.system.is_empty() {
            &default
        } else {
            &self.system
        };
        let mut out = Vec::new();
        for entry in entries {
            let Some(t) = self.templates.iter().find(|t| t.name == entry.template) else {
                return Err(ModelError::UnknownName {
                    at: "system".into(),
                    kind: "name",
                    name: entry.template.clone(),
                });
            };
            let mut ranges = Vec::new();
            for (pname, lo, hi) in &t.params {
                let at = format!("template {}, parameter `{pname}`", t.name);
                let lo = global_constant(net, &at, lo)?;
                let hi = global_constant(net, &at, hi)?;
                if lo > hi {
                    return Err(ModelError::EmptyRange {
                        at,
                        name: pname.clone(),
                        lo,
                        hi,
                    });
                }
                ranges.push((pname, lo, hi));
            }
            match &entry.args {
                Some(args) => {
                    if args.len() != ranges.len() {
                        return Err(ModelError::WrongArity {
                            at: "system".into(),
                            name: t.name.clone(),
                            expected: ranges.len(),
                            found: args.len(),
                        });
                    }
                    for (v, (p, lo, hi)) in args.iter().zip(&ranges) {
                        if !(*lo..=*hi).contains(v) {
                            return Err(ModelError::ArgumentOutOfRange {
                                template: t.name.clone(),
                                param: (*p).clone(),
                                value: *v,
                                lo: *lo,
                                hi: *hi,
                            });
                        }
                    }
                    out.push((entry.alias.clone(), t, args.clone()));
                }
                None => {
                    let mut all: Vec<Vec<i64>> = vec![Vec::new()];
                    for (_, lo, hi) in &ranges {
                        all = all
                            .into_iter()
                            .flat_map(|prefix| {
                                (*lo..=*hi).map(move |v| {
                                    let mut p = prefix.clone();
                                    p.push(v);
                                    p
                                })
                            })
                            .collect();
                    }
                    out.extend(all.into_iter().map(|args| (None, t, args)));
                }
            }
        }
        Ok(out)
    }
}

fn global_constant(net: &Network, at: &str, src: &ExprSource) -> Result<i64, ModelError> {
    scoped_constant(net, &net.global_scope, None, at, src)
}

/// Resolves a constant expression: `scope` is the one being declared into
/// (the globals when `pid` is `None`, else that process's locals).
fn scoped_constant(
    net: &Network,
    scope: &Scope,
    pid: Option<ProcessId>,
    at: &str,
    src: &ExprSource,
) -> Result<i64, ModelError> {
    let e = parsed_expr(src, at)?;
    resolver(net, scope, pid, at, Context::Pure).constant(&e)
}

/// A resolver for a declaration in `scope` (global when `pid` is `None`).
fn resolver<'a>(
    net: &'a Network,
    scope: &'a Scope,
    pid: Option<ProcessId>,
    at: &str,
    context: Context,
) -> Resolver<'a> {
    match pid {
        None => Resolver::new(net, scope, None, at.to_string(), context),
        Some(p) => Resolver::new(
            net,
            &net.global_scope,
            Some((p, scope)),
            at.to_string(),
            context,
        ),
    }
}

fn qualified(prefix: &str, name: &str) -> String {
    if prefix.is_empty() {
        name.to_string()
    } else {
        format!("{prefix}.{name}")
    }
}

/// Declares `decls` into `scope`; `pid` is the owning process for locals.
fn declare(
    net: &mut Network,
    scope: &mut Scope,
    pid: Option<ProcessId>,
    prefix: &str,
    decls: &Decls,
) -> Result<(), ModelError> {
    let owner_desc = if prefix.is_empty() {
        "global declaration".to_string()
    } else {
        format!("process {prefix}, declaration")
    };
    for d in &decls.0 {
        if let Decl::Function(f) = d {
            let at = format!("{owner_desc} of function `{}`", f.name);
            scope.declare(&at, &f.name, Entity::LaterFunction)?;
        }
    }
    for d in &decls.0 {
        match d {
            Decl::Const(name, value) => {
                let at = format!("{owner_desc} of constant `{name}`");
                let v = scoped_constant(net, scope, pid, &at, value)?;
                scope.declare(&at, name, Entity::Const(v))?;
                net.constants.push(Constant {
                    name: qualified(prefix, name),
                    value: v,
                });
            }
            Decl::Param(name, lo, hi) => {
                let at = format!("{owner_desc} of parameter `{name}`");
                let lo = scoped_constant(net, scope, pid, &at, lo)?;
                let hi = scoped_constant(net, scope, pid, &at, hi)?;
                if lo > hi {
                    return Err(ModelError::EmptyRange {
                        at,
                        name: name.clone(),
                        lo,
                        hi,
                    });
                }
                if lo == hi {
                    scope.declare(&at, name, Entity::Const(lo))?;
                    net.constants.push(Constant {
                        name: qualified(prefix, name),
                        value: lo,
                    });
                    continue;
                }
                let var = VarId(net.vars.len() as u32);
                scope.declare(&at, name, Entity::NetParam(var))?;
                net.vars.push(Var {
                    name: qualified(prefix, name),
                    ty: Type::Int,
                    lo,
                    hi,
                    init: lo,
                    owner: pid,
                    array: None,
                });
                net.parameters.push(Parameter {
                    name: qualified(prefix, name),
                    var,
                    lo,
                    hi,
                });
            }
            Decl::Table(name, values) => {
                let at = format!("{owner_desc} of table `{name}`");
                scope.declare(&at, name, Entity::Table(TableId(net.tables.len() as u32)))?;
                net.tables.push(Table {
                    name: qualified(prefix, name),
                    values: values.clone(),
                });
            }
            Decl::Var(v) => {
                let at = format!("{owner_desc} of variable `{}`", v.name);
                let lo = scoped_constant(net, scope, pid, &at, &v.lo)?;
                let hi = scoped_constant(net, scope, pid, &at, &v.hi)?;
                if lo > hi {
                    return Err(ModelError::EmptyRange {
                        at,
                        name: v.name.clone(),
                        lo,
                        hi,
                    });
                }
                let len = match &v.len {
                    None => None,
                    Some(l) => {
                        let n = scoped_constant(net, scope, pid, &at, l)?;
                        if n < 1 || n > u32::MAX as i64 {
                            return Err(ModelError::EmptyRange {
                                at,
                                name: v.name.clone(),
                                lo: 0,
                                hi: n - 1,
                            });
                        }
                        Some(n as u32)
                    }
                };
                let count = len.unwrap_or(1) as usize;
                let mut inits = Vec::new();
                for i in &v.init {
                    let value = scoped_constant(net, scope, pid, &at, i)?;
                    inits.push(value);
                }
                let inits: Vec<i64> = match inits.len() {
                    0 => vec![lo.max(0).min(hi); count],
                    1 => vec![inits[0]; count],
                    n if n == count => inits,
                    n => {
                        return Err(ModelError::WrongArity {
                            at,
                            name: v.name.clone(),
                            expected: count,
                            found: n,
                        });
                    }
                };
                let qname = qualified(prefix, &v.name);
                let first = VarId(net.vars.len() as u32);
                let array = len.map(|len| {
                    let id = ArrayId(net.arrays.len() as u32);
                    net.arrays.push(Array {
                        name: qname.clone(),
                        first,
                        len,
                        owner: pid,
                    });
                    id
                });
                for (k, init) in inits.into_iter().enumerate() {
                    let name = if array.is_some() {
                        format!("{qname}[{k}]")
                    } else {
                        qname.clone()
                    };
                    if !(lo..=hi).contains(&init) {
                        return Err(ModelError::InitOutOfRange {
                            at,
                            name,
                            value: init,
                            lo,
                            hi,
                        });
                    }
                    net.vars.push(Var {
                        name,
                        ty: v.ty,
                        lo,
                        hi,
                        init,
                        owner: pid,
                        array,
                    });
                }
                let ent = match array {
                    Some(a) => Entity::Array(a),
                    None => Entity::Var(first),
                };
                scope.declare(&at, &v.name, ent)?;
            }
            Decl::Clock(name) => {
                let at = format!("{owner_desc} of clock `{name}`");
                scope.declare(&at, name, Entity::Clock(ClockId(net.clocks.len() as u32)))?;
                net.clocks.push(Clock {
                    name: qualified(prefix, name),
                    owner: pid,
                    max_constant: 0,
                });
            }
            Decl::Channel(name, kind, len) => {
                let at = format!("{owner_desc} of channel `{name}`");
                let qname = qualified(prefix, name);
                match len {
                    None => {
                        scope.declare(
                            &at,
                            name,
                            Entity::Channel(ChannelId(net.channels.len() as u32)),
                        )?;
                        net.channels.push(Channel {
                            name: qname,
                            kind: *kind,
                        });
                    }
                    Some(l) => {
                        let n = scoped_constant(net, scope, pid, &at, l)?;
                        if n < 1 || n > u32::MAX as i64 {
                            return Err(ModelError::EmptyRange {
                                at,
                                name: name.clone(),
                                lo: 0,
                                hi: n - 1,
                            });
                        }
                        let id = ChannelArrayId(net.channel_arrays.len() as u32);
                        scope.declare(&at, name, Entity::ChannelArray(id))?;
                        let first = ChannelId(net.channels.len() as u32);
                        for k in 0..n {
                            net.channels.push(Channel {
                                name: format!("{qname}[{k}]"),
                                kind: *kind,
                            });
                        }
                        net.channel_arrays.push(ChannelArray {
                            name: qname,
                            first,
                            len: n as u32,
                        });
                    }
                }
            }
            Decl::Function(f) => {
                let at = format!("{owner_desc} of function `{}`", f.name);
                let id = FunctionId(net.functions.len() as u32);
                let function = resolve_function(net, scope, pid, &at, prefix, f)?;
                net.functions.push(function);
                scope.declare(&at, &f.name, Entity::Function(id))?;
            }
        }
    }
    Ok(())
}

fn resolve_function(
    net: &Network,
    scope: &Scope,
    pid: Option<ProcessId>,
    at: &str,
    prefix: &str,
    f: &FunctionSpec,
) -> Result<Function, ModelError> {
    let body = parsed_stmts(&f.body, at)?;
    let mut r = resolver(net, scope, pid, at, Context::Function(f.returns));
    for (i, (name, ty)) in f.params.iter().enumerate() {
        if f.params[..i].iter().any(|(n, _)| n == name) {
            return Err(ModelError::DuplicateName {
                at: at.to_string(),
                name: name.clone(),
            });
        }
        r.bind_local(name, *ty);
    }
    let body = r.stmts(&body)?;
    Ok(Function {
        name: qualified(prefix, &f.name),
        params: f.params.clone(),
        returns: f.returns,
        frame: r.slots.len(),
        body,
        writes_state: r.writes_state,
    })
}

/// The process with its locations only, so that names resolve before edges do.
fn skeleton(t: &TemplateBuilder, name: &str, args: &[i64]) -> Result<Process, ModelError> {
    let mut locations = Vec::new();
    let mut initial: Option<(usize, &str)> = None;
    for (i, l) in t.locations.iter().enumerate() {
        if t.locations[..i].iter().any(|m| m.name == l.name) {
            return Err(ModelError::DuplicateName {
                at: format!("template {}, locations", t.name),
                name: l.name.clone(),
            });
        }
        if l.initial {
            if let Some((_, first)) = initial {
                return Err(ModelError::TwoInitialLocations {
                    template: t.name.clone(),
                    first: first.to_string(),
                    second: l.name.clone(),
                });
            }
            initial = Some((i, &l.name));
        }
        locations.push(Location {
            name: l.name.clone(),
            kind: l.kind,
            invariant: None,
        });
    }
    let Some((init, _)) = initial else {
        return Err(ModelError::NoInitialLocation {
            template: t.name.clone(),
        });
    };
    Ok(Process {
        name: name.to_string(),
        template: t.name.clone(),
        args: args.to_vec(),
        locations,
        initial: LocationId(init as u32),
        edges: Vec::new(),
    })
}

fn instantiate(
    net: &mut Network,
    pid: ProcessId,
    t: &TemplateBuilder,
    args: &[i64],
) -> Result<(), ModelError> {
    let pname = net.process(pid).name.clone();
    let mut scope = Scope::default();
    for ((name, _, _), v) in t.params.iter().zip(args) {
        scope.declare(
            &format!("template {}, parameters", t.name),
            name,
            Entity::Param(*v),
        )?;
    }
    declare(net, &mut scope, Some(pid), &pname, &t.decls)?;
    net.scopes[pid.index()] = scope.clone();

    let mut invariants = Vec::new();
    for l in &t.locations {
        let at = format!("process {pname}, invariant of location `{}`", l.name);
        invariants.push(match &l.invariant {
            None => None,
            Some(src) => {
                let e = parsed_expr(src, &at)?;
                let inv = resolver(net, &scope, Some(pid), &at, Context::Pure).boolean(&e)?;
                (!inv.is_true()).then_some(inv)
            }
        });
    }
    let mut edges = Vec::new();
    for (k, e) in t.edges.iter().enumerate() {
        let at = format!("process {pname}, edge {k} ({} -> {})", e.source, e.target);
        edges.push(resolve_edge(net, pid, &scope, &at, e)?);
    }
    let p = &mut net.processes[pid.index()];
    for (l, inv) in p.locations.iter_mut().zip(invariants) {
        l.invariant = inv;
    }
    p.edges = edges;
    Ok(())
}

fn resolve_edge(
    net: &Network,
    pid: ProcessId,
    scope: &Scope,
    at: &str,
    e: &EdgeSpec,
) -> Result<Edge, ModelError> {
    let p = net.process(pid);
    let find = |name: &str| {
        p.location_named(name)
            .ok_or_else(|| ModelError::UnknownName {
                at: at.to_string(),
                kind: "location",
                name: name.into(),
            })
    };
    let (source, target) = (find(&e.source)?, find(&e.target)?);
    let mut r = resolver(
        net,
        scope,
        Some(pid),
        &format!("{at}, select"),
        Context::Pure,
    );
    let mut selects = Vec::new();
    for (name, lo, hi) in &e.selects {
        let lo = r.constant(&parsed_expr(lo, at)?)?;
        let hi = r.constant(&parsed_expr(hi, at)?)?;
        if lo > hi {
            return Err(ModelError::EmptyRange {
                at: r.at.clone(),
                name: name.clone(),
                lo,
                hi,
            });
        }
        let local = r.bind_local(name, Type::Int);
        selects.push(Select {
            name: name.clone(),
            local,
            lo,
            hi,
        });
    }
    r.at = format!("{at}, guard");
    let guard = match &e.guard {
        None => Expr::TRUE,
        Some(g) => r.boolean(&parsed_expr(g, &r.at)?)?,
    };
    r.at = format!("{at}, sync");
    let sync = match &e.sync {
        None => None,
        Some(s) => Some(resolve_sync(&mut r, s)?),
    };
    r.at = format!("{at}, update");
    r.context = Context::Update;
    let mut update = Vec::new();
    for u in &e.update {
        let stmts = parsed_stmts(u, &r.at)?;
        update.extend(r.stmts(&stmts)?);
    }
    Ok(Edge {
        source,
        target,
        selects,
        guard,
        sync,
        update,
        frame: r.slots.len(),
    })
}

fn resolve_sync(r: &mut Resolver<'_>, s: &SyncSource) -> Result<Sync, ModelError> {
    let (channel, direction) = match s {
        SyncSource::Ast(e, d) => (e.clone(), *d),
        SyncSource::Text(t) => {
            let t = t.trim();
            let direction = match t.chars().last() {
                Some('!') => Direction::Send,
                Some('?') => Direction::Receive,
                _ => {
                    return Err(ModelError::NotAChannel {
                        at: r.at.clone(),
                        name: format!("{t} (expected `c!` or `c?`)"),
                    });
                }
            };
            let body = &t[..t.len() - 1];
            let e = syntax::parse_expr(body).map_err(|error| ModelError::Syntax {
                at: r.at.clone(),
                error,
            })?;
            (e, direction)
        }
    };
    let not_channel = |r: &Resolver<'_>, e: &ast::Expr| ModelError::NotAChannel {
        at: r.at.clone(),
        name: e.to_string(),
    };
    let lookup = |r: &Resolver<'_>, name: &ast::Path| r.entity(&name.name);
    let channel = match &channel {
        ast::Expr::Name(path) => match lookup(r, path) {
            Some(Entity::Channel(c)) => ChannelRef::Fixed(c),
            None => {
                return Err(ModelError::UnknownName {
                    at: r.at.clone(),
                    kind: "channel",
                    name: path.to_string(),
                })
            }
            _ => return Err(not_channel(r, &channel)),
        },
        ast::Expr::Index(base, index) => {
            let ast::Expr::Name(path) = &**base else {
                return Err(not_channel(r, &channel));
            };
            let Some(Entity::ChannelArray(a)) = lookup(r, path) else {
                return Err(not_channel(r, &channel));
            };
            let arr = r.net.channel_array(a).clone();
            match r.integer(index)? {
                Expr::Const(i) if (0..arr.len as i64).contains(&i) => {
                    ChannelRef::Fixed(ChannelId(arr.first.0 + i as u32))
                }
                Expr::Const(i) => {
                    return Err(ModelError::ConstantEvaluation {
                        at: r.at.clone(),
                        expr: channel.to_string(),
                        reason: format!("index {i} is out of bounds 0..{}", arr.len),
                    })
                }
                index => ChannelRef::Indexed { array: a, index },
            }
        }
        _ => return Err(not_channel(r, &channel)),
    };
    Ok(Sync { channel, direction })
}

/// Sets each clock's `max_constant` from the bounds it is compared with.
fn compute_clock_caps(net: &mut Network) -> Result<(), ModelError> {
    let mut caps = vec![0i64; net.clocks.len()];
    let mut note =
        |net: &Network, at: &str, e: &Expr, locals: &[Interval]| -> Result<(), ModelError> {
            let mut err = None;
            e.visit(&mut |sub| {
                if let Expr::ClockCmp { clock, bound, .. } = sub {
                    let iv = net.interval(bound, locals);
                    if iv.hi >= i32::MAX as i64 && err.is_none() {
                        err = Some(ModelError::UnboundedClockBound {
                            at: at.to_string(),
                            constraint: net.clock(*clock).name.clone(),
                        });
                    }
                    let c = &mut caps[clock.index()];
                    *c = (*c).max(iv.hi);
                }
            });
            err.map_or(Ok(()), Err)
        };
    for p in &net.processes {
        for l in &p.locations {
            if let Some(inv) = &l.invariant {
                note(
                    net,
                    &format!("process {}, invariant of `{}`", p.name, l.name),
                    inv,
                    &[],
                )?;
            }
        }
        for e in &p.edges {
            let mut locals: Vec<Interval> = e
                .selects
                .iter()
                .map(|s| Interval::new(s.lo, s.hi))
                .collect();
            locals.resize(
                e.frame,
                Interval {
                    lo: i32::MIN as i64,
                    hi: i32::MAX as i64,
                },
            );
            let at = format!(
                "process {}, edge {} -> {}",
                p.name,
                p.location(e.source).name,
                p.location(e.target).name
            );
            note(net, &at, &e.guard, &locals)?;
            let mut res = Ok(());
            for s in &e.update {
                s.visit_exprs(&mut |x| {
                    if res.is_ok() {
                        res = note(net, &at, x, &locals);
                    }
                });
            }
            res?;
        }
    }
    for f in &net.functions {
        let mut res = Ok(());
        for s in &f.body {
            s.visit_exprs(&mut |x| {
                if res.is_ok() {
                    res = note(net, &format!("function {}", f.name), x, &[]);
                }
            });
        }
        res?;
    }
    for (c, cap) in net.clocks.iter_mut().zip(caps) {
        c.max_constant = cap.max(0);
    }
    Ok(())
}
