//! Name resolution and type checking: from the surface tree (`syntax::ast`)
//! to the IR. Constant subexpressions are folded here, which is also how
//! template parameters disappear into the instances.

use super::error::ModelError;
use super::ops::apply_binop;
use super::{
    ArrayId, BinOp, Builtin, ChannelArrayId, ChannelId, ClockId, Expr, FunctionId, LValue, LocalId,
    Network, ProcessId, Stmt, TableId, Type, UnOp, VarId,
};
use crate::syntax::ast;
use std::collections::HashMap;

/// What a name in scope stands for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Entity {
    Const(i64),
    Param(i64),
    /// A network parameter: read like a variable, never assigned.
    NetParam(VarId),
    Table(TableId),
    Var(VarId),
    Array(ArrayId),
    Clock(ClockId),
    Channel(ChannelId),
    ChannelArray(ChannelArrayId),
    Function(FunctionId),
    /// Declared, but its body comes later: calling it now would allow recursion.
    LaterFunction,
}

impl Entity {
    fn kind(self) -> &'static str {
        match self {
            Entity::Const(_) => "constant",
            Entity::Param(_) => "template parameter",
            Entity::NetParam(_) => "parameter",
            Entity::Table(_) => "table",
            Entity::Var(_) => "variable",
            Entity::Array(_) => "array",
            Entity::Clock(_) => "clock",
            Entity::Channel(_) | Entity::ChannelArray(_) => "channel",
            Entity::Function(_) | Entity::LaterFunction => "function",
        }
    }
}

/// The names declared at one level: the globals, or one process's locals.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub(crate) struct Scope {
    names: HashMap<String, Entity>,
}

impl Scope {
    pub(crate) fn get(&self, name: &str) -> Option<Entity> {
        self.names.get(name).copied()
    }

    /// Declares `name`; an error if it is already declared here.
    pub(crate) fn declare(&mut self, at: &str, name: &str, e: Entity) -> Result<(), ModelError> {
        match self.names.get(name) {
            Some(Entity::LaterFunction) if matches!(e, Entity::Function(_)) => {}
            Some(_) => {
                return Err(ModelError::DuplicateName {
                    at: at.to_string(),
                    name: name.to_string(),
                });
            }
            None => {}
        }
        self.names.insert(name.to_string(), e);
        Ok(())
    }
}

/// Where resolution happens, which decides what is allowed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Context {
    /// A guard, invariant or other expression: calls must be side-effect free.
    Pure,
    /// An update: may assign variables and call effectful functions.
    Update,
    /// A function body, returning the given type (`None`: no value).
    Function(Option<Type>),
    /// A query atom: qualified names and locations are allowed.
    Query,
}

/// Resolves names of one declaration.
pub(crate) struct Resolver<'a> {
    pub(crate) net: &'a Network,
    /// The global names (the network's, or those declared so far while building).
    global: &'a Scope,
    pub(crate) local: Option<(ProcessId, &'a Scope)>,
    pub(crate) at: String,
    pub(crate) context: Context,
    /// Frame slots allocated so far (names for display, types).
    pub(crate) slots: Vec<Type>,
    /// Visible locals, innermost last.
    visible: Vec<(String, LocalId)>,
    /// Whether an effect (assignment to model state, effectful call) was resolved.
    pub(crate) writes_state: bool,
    /// How many quantifier bodies have been expanded, bounded by
    /// [`MAX_QUANTIFIED`].
    quantified: usize,
}

/// The most quantifier bodies one declaration may expand to, each body
/// counted once per value (so a nested quantifier counts once per value of
/// the ones around it): a bound on the size of the IR quantifiers produce.
pub(crate) const MAX_QUANTIFIED: usize = 65_536;

type Typed = (Expr, Type);

impl<'a> Resolver<'a> {
    pub(crate) fn new(
        net: &'a Network,
        global: &'a Scope,
        local: Option<(ProcessId, &'a Scope)>,
        at: String,
        context: Context,
    ) -> Self {
        Resolver {
            net,
            global,
            local,
            at,
            context,
            slots: Vec::new(),
            visible: Vec::new(),
            writes_state: false,
            quantified: 0,
        }
    }

    /// What a plain declared name (not a local) stands for.
    pub(crate) fn entity(&self, name: &str) -> Option<Entity> {
        self.local
            .and_then(|(_, s)| s.get(name))
            .or_else(|| self.global.get(name))
    }

    /// Allocates a frame slot visible under `name` from now on.
    pub(crate) fn bind_local(&mut self, name: &str, ty: Type) -> LocalId {
        let id = LocalId(self.slots.len() as u32);
        self.slots.push(ty);
        self.visible.push((name.to_string(), id));
        id
    }

    fn lookup(&self, path: &ast::Path) -> Result<Lookup, ModelError> {
        if let Some(proc) = &path.process {
            if self.context != Context::Query {
                return Err(self.unknown("name", &path.to_string()));
            }
            let args = proc
                .args
                .iter()
                .map(|a| self.process_arg(a).map(ast::Expr::Int))
                .collect::<Result<Vec<_>, _>>()?;
            let literal = ast::ProcRef {
                name: proc.name.clone(),
                args,
            };
            let Some(pid) = self.net.process_named(&literal) else {
                // `s.f` with no process `s`: a global whose name has a dot,
                // a struct field an importer flattened.
                let dotted = format!("{}.{}", proc.name, path.name);
                return match (proc.args.is_empty(), self.global.get(&dotted)) {
                    (true, Some(e)) => Ok(Lookup::Entity(e)),
                    _ => Err(self.unknown("process", &literal.to_string())),
                };
            };
            let p = self.net.process(pid);
            if let Some(l) = p.location_named(&path.name) {
                return Ok(Lookup::Location(pid, l));
            }
            return match self.net.scopes[pid.index()].get(&path.name) {
                Some(e) => Ok(Lookup::Entity(e)),
                None => Err(self.unknown(&format!("location or local of {}", p.name), &path.name)),
            };
        }
        if let Some((_, id)) = self.visible.iter().rev().find(|(n, _)| *n == path.name) {
            return Ok(Lookup::Local(*id));
        }
        if let Some((_, scope)) = self.local {
            if let Some(e) = scope.get(&path.name) {
                return Ok(Lookup::Entity(e));
            }
        }
        match self.global.get(&path.name) {
            Some(e) => Ok(Lookup::Entity(e)),
            None => Err(self.unknown("name", &path.name)),
        }
    }

    /// The value of a template argument in a process qualifier: a literal
    /// or a constant's name (a quantified variable has been replaced by its
    /// value by now).
    fn process_arg(&self, a: &ast::Expr) -> Result<i64, ModelError> {
        let value = match a {
            ast::Expr::Int(v) => Some(*v),
            ast::Expr::Name(p) if p.process.is_none() => {
                let local = self.visible.iter().any(|(n, _)| *n == p.name);
                match self.entity(&p.name) {
                    Some(Entity::Const(v) | Entity::Param(v)) if !local => Some(v),
                    None if !local => return Err(self.unknown("name", &p.name)),
                    _ => None,
                }
            }
            _ => None,
        };
        value.ok_or_else(|| ModelError::NotConstant {
            at: self.at.clone(),
            expr: a.to_string(),
        })
    }

    fn unknown(&self, kind: &str, name: &str) -> ModelError {
        // `kind` is one of a few fixed words; keep the enum's field static.
        let kind: &'static str = match kind {
            "process" => "process",
            "function" => "function",
            "name" => "name",
            "channel" => "channel",
            _ => "location or local variable",
        };
        ModelError::UnknownName {
            at: self.at.clone(),
            kind,
            name: name.to_string(),
        }
    }

    fn mismatch(&self, expected: impl ToString, found: impl ToString, e: &ast::Expr) -> ModelError {
        ModelError::TypeMismatch {
            at: self.at.clone(),
            expected: expected.to_string(),
            found: found.to_string(),
            expr: e.to_string(),
        }
    }

    /// Resolves `e`, which must be a boolean.
    pub(crate) fn boolean(&mut self, e: &ast::Expr) -> Result<Expr, ModelError> {
        let (r, t) = self.expr(e)?;
        self.convert(r, t, Type::Bool, e)
    }

    /// Resolves `e`, which must be an integer.
    pub(crate) fn integer(&mut self, e: &ast::Expr) -> Result<Expr, ModelError> {
        let (r, t) = self.expr(e)?;
        self.convert(r, t, Type::Int, e)
    }

    /// `r`, of type `found`, as a `want`: itself, or with
    /// [`NetworkBuilder::c_conversions`](super::NetworkBuilder::c_conversions)
    /// an integer as `r != 0` and a boolean as 1 or 0; else a type error.
    fn convert(&self, r: Expr, found: Type, want: Type, e: &ast::Expr) -> Result<Expr, ModelError> {
        Ok(match (found, want) {
            _ if found == want => r,
            (Type::Int, Type::Bool) if self.net.c_conversions => {
                Expr::Binary(BinOp::Ne, Box::new(r), Box::new(Expr::Const(0)))
            }
            (Type::Bool, Type::Int) if self.net.c_conversions => Expr::Cond(
                Box::new(r),
                Box::new(Expr::Const(1)),
                Box::new(Expr::Const(0)),
            ),
            _ => return Err(self.mismatch(want, found, e)),
        })
    }

    /// Resolves `e` and requires a value known now.
    pub(crate) fn constant(&mut self, e: &ast::Expr) -> Result<i64, ModelError> {
        match self.integer(e)? {
            Expr::Const(v) => Ok(v),
            _ => Err(ModelError::NotConstant {
                at: self.at.clone(),
                expr: e.to_string(),
            }),
        }
    }

    /// The clock `e` names, when `e` is a clock's name alone.
    pub(crate) fn clock_of(&self, e: &ast::Expr) -> Option<ClockId> {
        match e {
            ast::Expr::Name(p) => match self.lookup(p) {
                Ok(Lookup::Entity(Entity::Clock(c))) => Some(c),
                _ => None,
            },
            _ => None,
        }
    }

    fn mentions_clock(&self, e: &ast::Expr) -> bool {
        match e {
            ast::Expr::Name(_) => self.clock_of(e).is_some(),
            ast::Expr::Int(_) | ast::Expr::Bool(_) => false,
            ast::Expr::Index(a, b) | ast::Expr::Binary(_, a, b) => {
                self.mentions_clock(a) || self.mentions_clock(b)
            }
            ast::Expr::Call(_, args) => args.iter().any(|a| self.mentions_clock(a)),
            ast::Expr::Unary(_, a) => self.mentions_clock(a),
            ast::Expr::Cond(c, a, b) => {
                self.mentions_clock(c) || self.mentions_clock(a) || self.mentions_clock(b)
            }
            ast::Expr::Quantified { body, .. } => self.mentions_clock(body),
        }
    }

    /// Resolves an expression and infers its type.
    pub(crate) fn expr(&mut self, e: &ast::Expr) -> Result<Typed, ModelError> {
        match e {
            ast::Expr::Int(v) => Ok((Expr::Const(*v), Type::Int)),
            ast::Expr::Bool(b) => Ok((Expr::Const(*b as i64), Type::Bool)),
            ast::Expr::Name(path) => match self.lookup(path)? {
                Lookup::Local(id) => Ok((Expr::Local(id), self.slots[id.index()])),
                Lookup::Location(process, location) => {
                    Ok((Expr::At { process, location }, Type::Bool))
                }
                Lookup::Entity(ent) => match ent {
                    Entity::Const(v) | Entity::Param(v) => Ok((Expr::Const(v), Type::Int)),
                    Entity::Var(v) => Ok((Expr::Var(v), self.net.var(v).ty)),
                    Entity::NetParam(v) => Ok((Expr::Var(v), Type::Int)),
                    Entity::Clock(c) => Err(ModelError::ClockAsInteger {
                        at: self.at.clone(),
                        clock: self.net.clock(c).name.clone(),
                    }),
                    other => Err(self.mismatch("a value", other.kind(), e)),
                },
            },
            ast::Expr::Index(base, index) => self.index(e, base, index),
            ast::Expr::Call(name, args) => self.call_expr(e, name, args),
            ast::Expr::Unary(op, a) => {
                let (ra, ta) = self.expr(a)?;
                let want = if *op == UnOp::Not {
                    Type::Bool
                } else {
                    Type::Int
                };
                // With C's conversions, `!n` is `n == 0` and `-b` negates 0 or 1.
                let ra = self.convert(ra, ta, want, e)?;
                Ok((fold_unary(*op, ra), want))
            }
            ast::Expr::Binary(op, a, b)
                if op.is_comparison() && (self.mentions_clock(a) || self.mentions_clock(b)) =>
            {
                self.clock_constraint(e, *op, a, b)
            }
            ast::Expr::Binary(op, a, b) => {
                let (ra, ta) = self.expr(a)?;
                let (rb, tb) = self.expr(b)?;
                let (mut ra, mut rb) = (ra, rb);
                let result = if op.is_arithmetic() || op.is_bitwise() {
                    ra = self.convert(ra, ta, Type::Int, a)?;
                    rb = self.convert(rb, tb, Type::Int, b)?;
                    Type::Int
                } else if op.is_logical() {
                    ra = self.convert(ra, ta, Type::Bool, a)?;
                    rb = self.convert(rb, tb, Type::Bool, b)?;
                    Type::Bool
                } else {
                    let ordered = !matches!(op, BinOp::Eq | BinOp::Ne);
                    let mixed = ta != tb || (ordered && ta != Type::Int);
                    if mixed && self.net.c_conversions {
                        // As C: compared as integers.
                        ra = self.convert(ra, ta, Type::Int, a)?;
                        rb = self.convert(rb, tb, Type::Int, b)?;
                    } else if mixed {
                        return Err(self.mismatch(
                            format!(
                                "two integers{}",
                                if ordered { "" } else { " or two booleans" }
                            ),
                            format!("{ta} and {tb}"),
                            e,
                        ));
                    }
                    Type::Bool
                };
                Ok((self.fold_binary(e, *op, ra, rb)?, result))
            }
            ast::Expr::Cond(c, a, b) => {
                let rc = self.boolean(c)?;
                let (ra, ta) = self.expr(a)?;
                let (rb, tb) = self.expr(b)?;
                if ta != tb {
                    return Err(self.mismatch(format!("both branches {ta}"), tb, e));
                }
                Ok((
                    match rc {
                        Expr::Const(v) => {
                            if v != 0 {
                                ra
                            } else {
                                rb
                            }
                        }
                        rc => Expr::Cond(Box::new(rc), Box::new(ra), Box::new(rb)),
                    },
                    ta,
                ))
            }
            ast::Expr::Quantified {
                quantifier,
                var,
                range,
                body,
            } => self.quantified(e, *quantifier, var, range, body),
        }
    }

    /// Expands `forall`, `exists` or `sum` over its constant range: `body`
    /// with `var` replaced by each value, combined by `&&`, `||` or `+` in a
    /// balanced tree (so that a long range makes a shallow expression). The
    /// terms of a `sum` may be booleans, which count as 1 and 0.
    fn quantified(
        &mut self,
        e: &ast::Expr,
        quantifier: ast::Quantifier,
        var: &str,
        range: &ast::QuantRange,
        body: &ast::Expr,
    ) -> Result<Typed, ModelError> {
        let (lo, hi) = match range {
            ast::QuantRange::Bounds(lo, hi) => (lo, hi),
            ast::QuantRange::Type(name) => {
                return Err(ModelError::UnknownName {
                    at: self.at.clone(),
                    kind: "type",
                    name: name.clone(),
                })
            }
        };
        let mut bound = |b: &ast::Expr| match self.integer(b)? {
            Expr::Const(v) => Ok(v),
            _ => Err(ModelError::ConstantEvaluation {
                at: self.at.clone(),
                expr: e.to_string(),
                reason: format!("the bound `{b}` is not a constant"),
            }),
        };
        let (lo, hi) = (bound(lo)?, bound(hi)?);
        let count = if hi < lo {
            0
        } else {
            (i128::from(hi) - i128::from(lo) + 1) as u128
        };
        let total = (self.quantified as u128).saturating_add(count);
        if total > MAX_QUANTIFIED as u128 {
            return Err(ModelError::ConstantEvaluation {
                at: self.at.clone(),
                expr: e.to_string(),
                reason: format!(
                    "it expands to {total} terms, more than the {MAX_QUANTIFIED} allowed"
                ),
            });
        }
        self.quantified = total as usize;
        let (op, ty, empty) = match quantifier {
            ast::Quantifier::Forall => (BinOp::And, Type::Bool, 1),
            ast::Quantifier::Exists => (BinOp::Or, Type::Bool, 0),
            ast::Quantifier::Sum => (BinOp::Add, Type::Int, 0),
        };
        let mut terms = Vec::new();
        if count > 0 {
            for v in lo..=hi {
                let instance = substitute(body, var, v);
                let (r, t) = self.expr(&instance)?;
                let r = match (quantifier, t) {
                    // UPPAAL counts with `sum`: a boolean term adds 1 where it holds.
                    (ast::Quantifier::Sum, Type::Bool) => Expr::Cond(
                        Box::new(r),
                        Box::new(Expr::Const(1)),
                        Box::new(Expr::Const(0)),
                    ),
                    _ if t != ty => return Err(self.mismatch(ty, t, body)),
                    _ => r,
                };
                terms.push(r);
            }
        }
        Ok((
            self.balanced(e, op, terms)?.unwrap_or(Expr::Const(empty)),
            ty,
        ))
    }

    /// `terms` combined by `op` as a balanced tree, `None` if empty.
    fn balanced(
        &self,
        e: &ast::Expr,
        op: BinOp,
        terms: Vec<Expr>,
    ) -> Result<Option<Expr>, ModelError> {
        let mut level = terms;
        while level.len() > 1 {
            let mut next = Vec::with_capacity(level.len().div_ceil(2));
            let mut it = level.into_iter();
            while let Some(a) = it.next() {
                next.push(match it.next() {
                    Some(b) => self.fold_binary(e, op, a, b)?,
                    None => a,
                });
            }
            level = next;
        }
        Ok(level.pop())
    }

    fn clock_constraint(
        &mut self,
        e: &ast::Expr,
        op: BinOp,
        a: &ast::Expr,
        b: &ast::Expr,
    ) -> Result<Typed, ModelError> {
        let diagonal = || ModelError::DiagonalConstraint {
            at: self.at.clone(),
            constraint: e.to_string(),
        };
        let (clock, op, bound) = match (self.clock_of(a), self.clock_of(b)) {
            (Some(_), Some(_)) => return Err(diagonal()),
            (Some(c), None) => (c, op, b),
            (None, Some(c)) => (c, flip(op), a),
            (None, None) => {
                let is_difference = |x: &ast::Expr| matches!(x, ast::Expr::Binary(BinOp::Sub | BinOp::Add, l, r) if self.mentions_clock(l) && self.mentions_clock(r));
                if is_difference(a)
                    || is_difference(b)
                    || (self.mentions_clock(a) && self.mentions_clock(b))
                {
                    return Err(diagonal());
                }
                return Err(ModelError::BadClockConstraint {
                    at: self.at.clone(),
                    constraint: e.to_string(),
                });
            }
        };
        if self.mentions_clock(bound) {
            return Err(diagonal());
        }
        let bound = self.integer(bound)?;
        Ok((
            Expr::ClockCmp {
                clock,
                op,
                bound: Box::new(bound),
            },
            Type::Bool,
        ))
    }

    fn index(
        &mut self,
        e: &ast::Expr,
        base: &ast::Expr,
        index: &ast::Expr,
    ) -> Result<Typed, ModelError> {
        let ast::Expr::Name(path) = base else {
            return Err(self.mismatch("an array or table name", "an expression", base));
        };
        let ent = match self.lookup(path)? {
            Lookup::Entity(ent) => ent,
            _ => return Err(self.mismatch("an array or table", "a local or location", base)),
        };
        let idx = self.integer(index)?;
        let out_of_bounds = |len: usize, i: i64| ModelError::ConstantEvaluation {
            at: self.at.clone(),
            expr: e.to_string(),
            reason: format!("index {i} is out of bounds 0..{len}"),
        };
        match ent {
            Entity::Table(t) => {
                let table = self.net.table(t);
                match idx {
                    Expr::Const(i) => {
                        match usize::try_from(i).ok().and_then(|i| table.values.get(i)) {
                            Some(v) => Ok((Expr::Const(*v), Type::Int)),
                            None => Err(out_of_bounds(table.values.len(), i)),
                        }
                    }
                    idx => Ok((
                        Expr::Table {
                            table: t,
                            index: Box::new(idx),
                        },
                        Type::Int,
                    )),
                }
            }
            Entity::Array(a) => {
                let array = self.net.array(a);
                let ty = self.net.var(array.first).ty;
                match idx {
                    Expr::Const(i) => match array.element(i) {
                        Some(v) => Ok((Expr::Var(v), ty)),
                        None => Err(out_of_bounds(array.len as usize, i)),
                    },
                    idx => Ok((
                        Expr::Elem {
                            array: a,
                            index: Box::new(idx),
                        },
                        ty,
                    )),
                }
            }
            Entity::Clock(c) => Err(ModelError::ClockAsInteger {
                at: self.at.clone(),
                clock: self.net.clock(c).name.clone(),
            }),
            other => Err(self.mismatch("an array or table", other.kind(), base)),
        }
    }

    fn function_id(&self, name: &str) -> Result<FunctionId, ModelError> {
        match self.lookup(&ast::Path::plain(name)) {
            Ok(Lookup::Entity(Entity::Function(f))) => Ok(f),
            Ok(Lookup::Entity(Entity::LaterFunction)) => Err(ModelError::CallBeforeDeclaration {
                at: self.at.clone(),
                function: name.to_string(),
            }),
            _ => Err(self.unknown("function", name)),
        }
    }

    fn arguments(
        &mut self,
        name: &str,
        f: FunctionId,
        args: &[ast::Expr],
    ) -> Result<Vec<Expr>, ModelError> {
        let func = self.net.function(f);
        if func.params.len() != args.len() {
            return Err(ModelError::WrongArity {
                at: self.at.clone(),
                name: name.to_string(),
                expected: func.params.len(),
                found: args.len(),
            });
        }
        let params = func.params.clone();
        args.iter()
            .zip(&params)
            .map(|(a, (_, ty))| {
                let (r, t) = self.expr(a)?;
                if t != *ty {
                    return Err(self.mismatch(*ty, t, a));
                }
                Ok(r)
            })
            .collect()
    }

    fn call_expr(
        &mut self,
        e: &ast::Expr,
        name: &str,
        args: &[ast::Expr],
    ) -> Result<Typed, ModelError> {
        let builtin = match name {
            "min" => Some((Builtin::Min, 2)),
            "max" => Some((Builtin::Max, 2)),
            "abs" => Some((Builtin::Abs, 1)),
            _ => None,
        };
        // Only a declared function hides a builtin: a local or variable
        // named `max` is not called.
        let shadowed = matches!(
            self.lookup(&ast::Path::plain(name)),
            Ok(Lookup::Entity(Entity::Function(_) | Entity::LaterFunction))
        );
        if let (Some((b, arity)), false) = (builtin, shadowed) {
            if args.len() != arity {
                return Err(ModelError::WrongArity {
                    at: self.at.clone(),
                    name: name.to_string(),
                    expected: arity,
                    found: args.len(),
                });
            }
            let rargs = args
                .iter()
                .map(|a| self.integer(a))
                .collect::<Result<Vec<_>, _>>()?;
            let folded = match (b, rargs.as_slice()) {
                (Builtin::Min, [Expr::Const(x), Expr::Const(y)]) => Some(*x.min(y)),
                (Builtin::Max, [Expr::Const(x), Expr::Const(y)]) => Some(*x.max(y)),
                (Builtin::Abs, [Expr::Const(x)]) => x.checked_abs(),
                _ => None,
            };
            return Ok((
                folded.map_or(Expr::Builtin(b, rargs), Expr::Const),
                Type::Int,
            ));
        }
        let f = self.function_id(name)?;
        let func = self.net.function(f);
        let Some(ret) = func.returns else {
            return Err(self.mismatch(
                "a function returning a value",
                "a function without result",
                e,
            ));
        };
        if func.writes_state {
            return Err(ModelError::SideEffect {
                at: self.at.clone(),
                function: name.to_string(),
            });
        }
        let rargs = self.arguments(name, f, args)?;
        Ok((
            Expr::Call {
                function: f,
                args: rargs,
            },
            ret,
        ))
    }

    fn fold_binary(&self, e: &ast::Expr, op: BinOp, a: Expr, b: Expr) -> Result<Expr, ModelError> {
        if let (Expr::Const(x), Expr::Const(y)) = (&a, &b) {
            return apply_binop(op, *x, *y).map(Expr::Const).map_err(|err| {
                ModelError::ConstantEvaluation {
                    at: self.at.clone(),
                    expr: e.to_string(),
                    reason: err.to_string(),
                }
            });
        }
        // Short-circuit operators with a known left operand.
        Ok(match (op, &a) {
            (BinOp::And, Expr::Const(0)) => Expr::Const(0),
            (BinOp::And, Expr::Const(_)) => b,
            (BinOp::Or, Expr::Const(0)) => b,
            (BinOp::Or, Expr::Const(_)) => Expr::Const(1),
            (BinOp::Imply, Expr::Const(0)) => Expr::Const(1),
            (BinOp::Imply, Expr::Const(_)) => b,
            _ => Expr::Binary(op, Box::new(a), Box::new(b)),
        })
    }

    /// Resolves a statement list, in a new scope for `let` locals.
    pub(crate) fn stmts(&mut self, stmts: &[ast::Stmt]) -> Result<Vec<Stmt>, ModelError> {
        let mark = self.visible.len();
        let out = stmts
            .iter()
            .map(|s| self.stmt(s))
            .collect::<Result<Vec<_>, _>>();
        self.visible.truncate(mark);
        out
    }

    fn stmt(&mut self, s: &ast::Stmt) -> Result<Stmt, ModelError> {
        match s {
            ast::Stmt::Assign { target, op, value } => self.assign(target, *op, value),
            ast::Stmt::If {
                cond,
                then,
                otherwise,
            } => {
                let cond = self.boolean(cond)?;
                let then = self.stmts(then)?;
                let otherwise = self.stmts(otherwise)?;
                Ok(Stmt::If {
                    cond,
                    then,
                    otherwise,
                })
            }
            ast::Stmt::Let { name, value } => {
                let (v, t) = self.expr(value)?;
                let id = self.bind_local(name, t);
                Ok(Stmt::Assign {
                    target: LValue::Local(id),
                    value: v,
                })
            }
            ast::Stmt::For { name, lo, hi, body } => {
                let lo = self.constant(lo)?;
                let hi = self.constant(hi)?;
                let mark = self.visible.len();
                let local = self.bind_local(name, Type::Int);
                let body = self.stmts(body);
                self.visible.truncate(mark);
                Ok(Stmt::For {
                    local,
                    lo,
                    hi,
                    body: body?,
                })
            }
            ast::Stmt::While {
                cond,
                body,
                do_while,
            } => {
                let cond = self.boolean(cond)?;
                let body = self.stmts(body)?;
                Ok(Stmt::While {
                    cond,
                    body,
                    do_while: *do_while,
                })
            }
            ast::Stmt::Call(name, args) => {
                let f = self.function_id(name)?;
                let func = self.net.function(f);
                if func.writes_state {
                    if self.context == Context::Pure || self.context == Context::Query {
                        return Err(ModelError::SideEffect {
                            at: self.at.clone(),
                            function: name.clone(),
                        });
                    }
                    self.writes_state = true;
                }
                let args = self.arguments(name, f, args)?;
                Ok(Stmt::Call { function: f, args })
            }
            ast::Stmt::Return(value) => {
                let Context::Function(ret) = self.context else {
                    return Err(ModelError::BadReturn {
                        at: self.at.clone(),
                        message: "`return` outside a function".into(),
                    });
                };
                match (ret, value) {
                    (None, None) => Ok(Stmt::Return(None)),
                    (Some(t), Some(v)) => {
                        let (r, found) = self.expr(v)?;
                        if found != t {
                            return Err(self.mismatch(t, found, v));
                        }
                        Ok(Stmt::Return(Some(r)))
                    }
                    (None, Some(_)) => Err(ModelError::BadReturn {
                        at: self.at.clone(),
                        message: "this function returns no value".into(),
                    }),
                    (Some(t), None) => Err(ModelError::BadReturn {
                        at: self.at.clone(),
                        message: format!("this function must return {t}"),
                    }),
                }
            }
        }
    }

    fn assign(
        &mut self,
        target: &ast::Expr,
        op: ast::AssignOp,
        value: &ast::Expr,
    ) -> Result<Stmt, ModelError> {
        let rhs = match op.arithmetic() {
            None => value.clone(),
            Some(bin) => target.clone().binary(bin, value.clone()),
        };
        if let Some(clock) = self.clock_of(target) {
            if op != ast::AssignOp::Set {
                return Err(ModelError::ClockAsInteger {
                    at: self.at.clone(),
                    clock: self.net.clock(clock).name.clone(),
                });
            }
            self.note_write()?;
            // `x = y`, `x = y + d`, `x = d + y`: a copy of clock `y`.
            let copy = match &rhs {
                ast::Expr::Name(_) => self.clock_of(&rhs).map(|y| (y, None)),
                ast::Expr::Binary(ast::BinOp::Add, a, b) => {
                    match (self.clock_of(a), self.clock_of(b)) {
                        (Some(y), None) => Some((y, Some(&**b))),
                        (None, Some(y)) => Some((y, Some(&**a))),
                        _ => None,
                    }
                }
                _ => None,
            };
            if let Some((source, offset)) = copy {
                let offset = match offset {
                    Some(d) => self.integer(d)?,
                    None => Expr::Const(0),
                };
                return Ok(Stmt::CopyClock {
                    clock,
                    source,
                    offset,
                });
            }
            let value = self.integer(&rhs)?;
            return Ok(Stmt::Reset { clock, value });
        }
        let not_assignable = |kind: &'static str, name: String| ModelError::NotAssignable {
            at: self.at.clone(),
            kind,
            name,
        };
        let (lv, ty) = match target {
            ast::Expr::Name(path) => match self.lookup(path)? {
                Lookup::Local(id) => (LValue::Local(id), self.slots[id.index()]),
                Lookup::Entity(Entity::Var(v)) => {
                    self.note_write()?;
                    (LValue::Var(v), self.net.var(v).ty)
                }
                Lookup::Entity(Entity::Array(a)) if op == ast::AssignOp::Set => {
                    return self.whole_array(a, value)
                }
                Lookup::Entity(ent) => return Err(not_assignable(ent.kind(), path.to_string())),
                Lookup::Location(..) => return Err(not_assignable("location", path.to_string())),
            },
            ast::Expr::Index(base, index) => {
                let ast::Expr::Name(path) = &**base else {
                    return Err(not_assignable("expression", target.to_string()));
                };
                match self.lookup(path)? {
                    Lookup::Entity(Entity::Array(a)) => {
                        self.note_write()?;
                        let ty = self.net.var(self.net.array(a).first).ty;
                        match self.integer(index)? {
                            Expr::Const(i) => match self.net.array(a).element(i) {
                                Some(v) => (LValue::Var(v), ty),
                                None => {
                                    return Err(ModelError::ConstantEvaluation {
                                        at: self.at.clone(),
                                        expr: target.to_string(),
                                        reason: format!(
                                            "index {i} is out of bounds 0..{}",
                                            self.net.array(a).len
                                        ),
                                    })
                                }
                            },
                            index => (LValue::Elem { array: a, index }, ty),
                        }
                    }
                    Lookup::Entity(ent) => {
                        return Err(not_assignable(ent.kind(), path.to_string()))
                    }
                    _ => return Err(not_assignable("local", path.to_string())),
                }
            }
            _ => return Err(not_assignable("expression", target.to_string())),
        };
        let (value, found) = self.expr(&rhs)?;
        let value = self.convert(value, found, ty, &rhs)?;
        Ok(Stmt::Assign { target: lv, value })
    }

    /// `a = value` for the array `a` and an array or table `value` of the
    /// same length: one assignment per element, in order, each converted
    /// to the element's type and range-checked like any other.
    fn whole_array(&mut self, a: ArrayId, value: &ast::Expr) -> Result<Stmt, ModelError> {
        let target = self.net.array(a).clone();
        let source = match value {
            ast::Expr::Name(path) => match self.lookup(path)? {
                Lookup::Entity(Entity::Array(b)) => {
                    let b = self.net.array(b);
                    let elements = (0..i64::from(b.len)).filter_map(|k| b.element(k));
                    Some(
                        elements
                            .map(|v| (Expr::Var(v), self.net.var(v).ty))
                            .collect::<Vec<_>>(),
                    )
                }
                Lookup::Entity(Entity::Table(t)) => Some(
                    self.net
                        .table(t)
                        .values
                        .iter()
                        .map(|&v| (Expr::Const(v), Type::Int))
                        .collect(),
                ),
                _ => None,
            },
            _ => None,
        };
        let Some(source) = source else {
            return Err(ModelError::NotAssignable {
                at: self.at.clone(),
                kind: "array",
                name: target.name,
            });
        };
        if source.len() != target.len as usize {
            return Err(self.mismatch(
                format!("an array of {} elements", target.len),
                format!("one of {}", source.len()),
                value,
            ));
        }
        self.note_write()?;
        let mut assignments = Vec::new();
        let elements = (0..i64::from(target.len)).filter_map(|k| target.element(k));
        for (element, (v, found)) in elements.zip(source) {
            let ty = self.net.var(element).ty;
            assignments.push(Stmt::Assign {
                target: LValue::Var(element),
                value: self.convert(v, found, ty, value)?,
            });
        }
        Ok(Stmt::If {
            cond: Expr::Const(1),
            then: assignments,
            otherwise: Vec::new(),
        })
    }

    fn note_write(&mut self) -> Result<(), ModelError> {
        match self.context {
            Context::Update | Context::Function(_) => {
                self.writes_state = true;
                Ok(())
            }
            Context::Pure | Context::Query => Err(ModelError::BadReturn {
                at: self.at.clone(),
                message: "an expression cannot assign model variables".into(),
            }),
        }
    }
}

/// `e` with the variable `var` replaced by the literal `value`, also where
/// it names a process's argument (`P(i).cs`); a quantifier binding `var`
/// again hides its body from the replacement.
fn substitute(e: &ast::Expr, var: &str, value: i64) -> ast::Expr {
    let sub = |x: &ast::Expr| Box::new(substitute(x, var, value));
    let is_var = |p: &ast::Path| p.process.is_none() && p.name == var;
    match e {
        ast::Expr::Int(_) | ast::Expr::Bool(_) => e.clone(),
        ast::Expr::Name(p) if is_var(p) => ast::Expr::Int(value),
        ast::Expr::Name(p) => {
            let mut p = p.clone();
            if let Some(proc) = &mut p.process {
                for a in &mut proc.args {
                    if matches!(a, ast::Expr::Name(q) if is_var(q)) {
                        *a = ast::Expr::Int(value);
                    }
                }
            }
            ast::Expr::Name(p)
        }
        ast::Expr::Index(a, b) => ast::Expr::Index(sub(a), sub(b)),
        ast::Expr::Call(f, args) => ast::Expr::Call(
            f.clone(),
            args.iter().map(|a| substitute(a, var, value)).collect(),
        ),
        ast::Expr::Unary(op, a) => ast::Expr::Unary(*op, sub(a)),
        ast::Expr::Binary(op, a, b) => ast::Expr::Binary(*op, sub(a), sub(b)),
        ast::Expr::Cond(c, a, b) => ast::Expr::Cond(sub(c), sub(a), sub(b)),
        ast::Expr::Quantified {
            quantifier,
            var: inner,
            range,
            body,
        } => ast::Expr::Quantified {
            quantifier: *quantifier,
            var: inner.clone(),
            range: match range {
                ast::QuantRange::Bounds(lo, hi) => ast::QuantRange::Bounds(sub(lo), sub(hi)),
                ast::QuantRange::Type(t) => ast::QuantRange::Type(t.clone()),
            },
            body: if inner == var {
                body.clone()
            } else {
                sub(body)
            },
        },
    }
}

enum Lookup {
    Local(LocalId),
    Entity(Entity),
    Location(ProcessId, super::LocationId),
}

fn flip(op: BinOp) -> BinOp {
    match op {
        BinOp::Lt => BinOp::Gt,
        BinOp::Le => BinOp::Ge,
        BinOp::Gt => BinOp::Lt,
        BinOp::Ge => BinOp::Le,
        other => other,
    }
}

fn fold_unary(op: UnOp, a: Expr) -> Expr {
    match (op, a) {
        (UnOp::Neg, Expr::Const(v)) if v != i64::MIN => Expr::Const(-v),
        (UnOp::Not, Expr::Const(v)) => Expr::Const((v == 0) as i64),
        (UnOp::BitNot, Expr::Const(v)) => Expr::Const(!v),
        (op, a) => Expr::Unary(op, Box::new(a)),
    }
}
