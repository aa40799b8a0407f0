//! The builder: how programs, importers and the `network!` macro construct a
//! [`Network`]. Declarations are collected as given (text or syntax trees)
//! and resolved, type-checked and instantiated by [`NetworkBuilder::build`].
//!
//! This file is the builder's API and what it stores; `instantiate` turns
//! the stored declarations and templates into the network's globals and
//! processes, and `clock_caps` sets each clock's cap from the constants it
//! is compared with.

mod clock_caps;
mod instantiate;
mod priorities;

use clock_caps::compute_clock_caps;
use instantiate::{declare, global_constant, instantiate, skeleton};

use super::error::ModelError;
use super::limits::MAX_PROCESSES;
use super::resolve::Scope;
use super::{ChannelKind, Direction, LocationKind, Network, ProcessId, Type};
use crate::syntax::{self, ast};
use std::collections::HashSet;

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

pub(super) fn parsed_expr(src: &ExprSource, at: &str) -> Result<ast::Expr, ModelError> {
    match src {
        ExprSource::Ast(e) => Ok(e.clone()),
        ExprSource::Text(t) => syntax::parse_expr(t).map_err(|error| ModelError::Syntax {
            at: at.to_string(),
            error,
        }),
    }
}

pub(super) fn parsed_stmts(src: &StmtSource, at: &str) -> Result<Vec<ast::Stmt>, ModelError> {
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
    also_initial: bool,
    invariant: Option<ExprSource>,
    stopped: Vec<String>,
}

impl LocationSpec {
    /// Marks it as the initial location.
    pub fn initial(&mut self) -> &mut Self {
        self.initial = true;
        self
    }
    /// Marks it as one more initial location, besides the one marked
    /// [`initial`](Self::initial): the process starts in any of them, so
    /// the network has one initial state per choice (as TChecker allows).
    pub fn also_initial(&mut self) -> &mut Self {
        self.also_initial = true;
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
    /// Stops the clock named `clock` while its process is here: a
    /// stopwatch (UPPAAL's invariant conjunct `clock' == 0`).
    pub fn stop(&mut self, clock: &str) -> &mut Self {
        if !self.stopped.iter().any(|c| c == clock) {
            self.stopped.push(clock.into());
        }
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
            also_initial: false,
            invariant: None,
            stopped: Vec::new(),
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
    channel_priorities: Vec<Vec<String>>,
    process_priorities: Vec<Vec<String>>,
    c_conversions: bool,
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

    /// Channel priorities, UPPAAL's `chan priority a, d[0] < default < b;`:
    /// groups from the lowest priority to the highest, each naming
    /// channels, channel arrays (every element), elements (`d[0]`) or
    /// `default`, the level of every channel not named and of internal
    /// transitions. Without `default`, that level is the lowest group's.
    pub fn channel_priorities(&mut self, groups: &[&[&str]]) -> &mut Self {
        self.channel_priorities = groups
            .iter()
            .map(|g| g.iter().map(|c| c.to_string()).collect())
            .collect();
        self
    }

    /// Process priorities, UPPAAL's `system A < B, C;`: groups from the
    /// lowest priority to the highest, each naming processes or templates
    /// (every process of the template). A process not named has the lowest
    /// group's level.
    pub fn process_priorities(&mut self, groups: &[&[&str]]) -> &mut Self {
        self.process_priorities = groups
            .iter()
            .map(|g| g.iter().map(|c| c.to_string()).collect())
            .collect();
        self
    }

    /// Lets an assignment convert between integers and booleans as C (and
    /// UPPAAL) does: an integer assigned to a boolean is `e != 0`, a boolean
    /// assigned to an integer is 1 or 0. Off by default, where such an
    /// assignment is a type error; importers of C-like languages turn it on.
    pub fn c_conversions(&mut self) -> &mut Self {
        self.c_conversions = true;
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
            c_conversions: self.c_conversions,
        };
        let mut global = Scope::default();
        declare(&mut net, &mut global, None, "", &self.decls)?;
        net.global_scope = global;

        let instances = self.instances_to_build(&net)?;
        let mut specs = Vec::new();
        let mut process_names = HashSet::new();
        for (alias, template, args) in instances {
            let name = match (&alias, args.is_empty()) {
                (Some(a), _) => a.clone(),
                (None, true) => template.name.clone(),
                (None, false) => {
                    let a: Vec<String> = args.iter().map(i64::to_string).collect();
                    format!("{}({})", template.name, a.join(", "))
                }
            };
            if !process_names.insert(name.clone()) {
                return Err(ModelError::ProcessNameClash { name });
            }
            net.processes.push(skeleton(template, &name, &args)?);
            net.scopes.push(Scope::default());
            specs.push((template, args));
        }
        for (i, (template, args)) in specs.into_iter().enumerate() {
            instantiate(&mut net, ProcessId(i as u32), template, &args)?;
        }
        priorities::assign(&mut net, &self.channel_priorities, &self.process_priorities)?;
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
        let mut names = HashSet::new();
        for t in &self.templates {
            if !names.insert(t.name.as_str()) {
                return Err(ModelError::DuplicateName {
                    at: "templates".into(),
                    name: t.name.clone(),
                });
            }
        }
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
                    if out.len() >= MAX_PROCESSES {
                        return Err(ModelError::TooLarge {
                            at: "system".into(),
                            what: format!("the system lists more than {MAX_PROCESSES} processes"),
                            limit: MAX_PROCESSES as u64,
                        });
                    }
                    out.push((entry.alias.clone(), t, args.clone()));
                }
                None => {
                    let count = ranges.iter().fold(1u128, |n, (_, lo, hi)| {
                        n.saturating_mul((i128::from(*hi) - i128::from(*lo) + 1) as u128)
                    });
                    if count.saturating_add(out.len() as u128) > MAX_PROCESSES as u128 {
                        return Err(ModelError::TooLarge {
                            at: format!("system, template {}", t.name),
                            what: format!(
                                "one process per valuation of its parameters makes {count} processes"
                            ),
                            limit: MAX_PROCESSES as u64,
                        });
                    }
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
