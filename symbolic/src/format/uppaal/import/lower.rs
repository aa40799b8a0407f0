//! Lowering UPPAAL's C: declarations (types, variables, constants,
//! tables, channels), expressions, statements and functions, to
//! clocksmith's syntax trees and builder declarations.

use super::shape::fields_as_indices;
use super::{Action, Entry, Importer, Label, Result, Scalar, Scopes};
use crate::format::uppaal::declarations::{
    Base, CStmt, Decl, Declarator, Init, Param, Text, TypeSpec,
};
use crate::format::ImportError;
use crate::model::{ChannelKind, FunctionSpec, ModelError, Type};
use crate::syntax::{self, ast};
use std::collections::HashMap;

/// UPPAAL's range of an `int` declared without one.
const INT_MIN: i64 = -32768;
/// See [`INT_MIN`].
const INT_MAX: i64 = 32767;

impl<'d, 'i> Importer<'d, 'i> {
    // ------------------------------------------------------------ expressions

    /// Parses expression text, naming unsupported constructs first.
    pub(super) fn expr(&self, label: Label<'_>, t: &Text) -> Result<ast::Expr> {
        self.precheck(label, t)?;
        self.no_increments(label, t)?;
        let e = self.parse_expanded(label, t)?;
        let e = self.flatten(label, t, &e)?;
        self.check_expr(label, t, &e)?;
        Ok(e)
    }

    fn no_increments(&self, label: Label<'_>, t: &Text) -> Result<()> {
        let code = without_comments(&t.text);
        let step = code
            .match_indices("++")
            .chain(code.match_indices("--"))
            .find(|(i, _)| !code[*i..].starts_with("-->"));
        if let Some((i, _)) = step {
            return Err(label.unsupported(
                t.at + i,
                "`++` or `--` inside a condition, a `return` or an initialiser",
                "increment in an assignment or a statement of its own",
            ));
        }
        Ok(())
    }

    fn precheck(&self, label: Label<'_>, t: &Text) -> Result<()> {
        let code = without_comments(&t.text);
        if let Some(i) = code.find('\'') {
            return Err(label.unsupported(
                t.at + i,
                "a clock rate (`x'`) outside an invariant",
                "UPPAAL reads clock rates in invariants, where clocksmith reads `x' == 0` as a stopwatch",
            ));
        }
        Ok(())
    }

    /// Replaces every typedef a quantifier ranges over, `forall (i : id_t)`,
    /// by its bounds, `int[lo, hi]`, and every `const bool` by its value;
    /// `Err` names a type that is no typedef of a bounded integer.
    pub(super) fn expand_types(&self, e: &mut ast::Expr) -> std::result::Result<(), String> {
        self.expand_in(e, &mut Vec::new())
    }

    /// [`expand_types`](Self::expand_types) under the quantified variables
    /// `bound`, which shadow constants of the same name.
    fn expand_in(
        &self,
        e: &mut ast::Expr,
        bound: &mut Vec<String>,
    ) -> std::result::Result<(), String> {
        match e {
            ast::Expr::Int(_) | ast::Expr::Bool(_) => Ok(()),
            ast::Expr::Name(p) => {
                if p.process.is_none() && !bound.contains(&p.name) {
                    if let Some(Entry::BoolConst(b)) = self.scopes.get(&p.name) {
                        *e = ast::Expr::Bool(*b);
                    }
                }
                Ok(())
            }
            ast::Expr::Index(a, b) | ast::Expr::Binary(_, a, b) => {
                self.expand_in(a, bound)?;
                self.expand_in(b, bound)
            }
            ast::Expr::Call(_, args) => args.iter_mut().try_for_each(|a| self.expand_in(a, bound)),
            ast::Expr::Unary(_, a) => self.expand_in(a, bound),
            ast::Expr::Cond(c, a, b) => {
                self.expand_in(c, bound)?;
                self.expand_in(a, bound)?;
                self.expand_in(b, bound)
            }
            ast::Expr::Quantified {
                var, range, body, ..
            } => {
                match range {
                    ast::QuantRange::Bounds(lo, hi) => {
                        self.expand_in(lo, bound)?;
                        self.expand_in(hi, bound)?;
                    }
                    ast::QuantRange::Type(name) => match self.scopes.get(name) {
                        Some(Entry::Type(Scalar::Int(lo, hi))) => {
                            *range =
                                ast::QuantRange::Bounds(Box::new(lo.clone()), Box::new(hi.clone()));
                        }
                        _ => return Err(name.clone()),
                    },
                }
                bound.push(var.clone());
                let r = self.expand_in(body, bound);
                bound.pop();
                r
            }
        }
    }

    /// [`expand_types`](Self::expand_types) over every atom of `q`.
    pub(super) fn expand_query_types(&self, q: &mut ast::Query) -> std::result::Result<(), String> {
        use ast::Query as Q;
        match q {
            Q::Atom(e) => self.expand_types(e),
            Q::Deadlock => Ok(()),
            Q::Not(a) | Q::Ex(a) | Q::Ax(a) | Q::Ef(a) | Q::Af(a) | Q::Eg(a) | Q::Ag(a) => {
                self.expand_query_types(a)
            }
            Q::And(a, b)
            | Q::Or(a, b)
            | Q::Imply(a, b)
            | Q::Eu(a, b)
            | Q::Au(a, b)
            | Q::LeadsTo(a, b) => {
                self.expand_query_types(a)?;
                self.expand_query_types(b)
            }
        }
    }

    /// Parses `t` and expands the typedefs its quantifiers range over.
    pub(super) fn parse_expanded(&self, label: Label<'_>, t: &Text) -> Result<ast::Expr> {
        reject_foreign_tokens(label, t)?;
        let mut e = syntax::parse_expr(&fields_as_indices(&t.text))
            .map_err(|e| label.syntax_error(t.at, &e))?;
        self.expand_types(&mut e)
            .map_err(|name| self.unknown_type(label, t, &name))?;
        Ok(e)
    }

    fn unknown_type(&self, label: Label<'_>, t: &Text, name: &str) -> crate::format::ImportError {
        let at = t.at + find_word(&t.text, name).unwrap_or(0);
        match self.scopes.get(name) {
            Some(Entry::Type(_)) => label.unsupported(
                at,
                "quantifiers over a type other than a bounded integer",
                "quantify over `int[lo, hi]` or a typedef of one",
            ),
            _ => label.model(
                at,
                ModelError::UnknownName {
                    at: label.what.into(),
                    kind: "type",
                    name: name.into(),
                },
            ),
        }
    }

    /// Checks that every plain name in `e` is declared.
    pub(super) fn check_expr(&self, label: Label<'_>, t: &Text, e: &ast::Expr) -> Result<()> {
        self.check_bound(label, t, e, &mut Vec::new())
    }

    /// [`check_expr`](Self::check_expr) with the variables of the
    /// quantifiers around `e`.
    fn check_bound(
        &self,
        label: Label<'_>,
        t: &Text,
        e: &ast::Expr,
        bound: &mut Vec<String>,
    ) -> Result<()> {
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
            ast::Expr::Name(p) if bound.contains(&p.name) => Ok(()),
            ast::Expr::Name(p) => match (&p.process, self.scopes.get(&p.name)) {
                (None, None) => Err(unknown("name", &p.name)),
                _ => Ok(()),
            },
            ast::Expr::Index(a, b) => {
                self.check_bound(label, t, a, bound)?;
                self.check_bound(label, t, b, bound)
            }
            ast::Expr::Call(f, args) => {
                if !matches!(f.as_str(), "min" | "max" | "abs") && self.scopes.get(f).is_none() {
                    return Err(unknown("function", f));
                }
                args.iter()
                    .try_for_each(|a| self.check_bound(label, t, a, bound))
            }
            ast::Expr::Unary(_, a) => self.check_bound(label, t, a, bound),
            ast::Expr::Binary(_, a, b) => {
                self.check_bound(label, t, a, bound)?;
                self.check_bound(label, t, b, bound)
            }
            ast::Expr::Cond(c, a, b) => {
                self.check_bound(label, t, c, bound)?;
                self.check_bound(label, t, a, bound)?;
                self.check_bound(label, t, b, bound)
            }
            ast::Expr::Quantified {
                var, range, body, ..
            } => {
                if let ast::QuantRange::Bounds(lo, hi) = range {
                    self.check_bound(label, t, lo, bound)?;
                    self.check_bound(label, t, hi, bound)?;
                }
                bound.push(var.clone());
                let r = self.check_bound(label, t, body, bound);
                bound.pop();
                r
            }
        }
    }

    /// One expression statement, with `++` and `--` inside it where C
    /// allows them (`list[len++] = e`, `x = --n`): see [`increments`].
    pub(super) fn expr_stmts(&mut self, label: Label<'_>, t: &Text) -> Result<Vec<ast::Stmt>> {
        // C's chained assignment `a = b = e` is `b = e; a = b`.
        if let [first, .., last] = assignments(&t.text)[..] {
            let mut out = Vec::new();
            let mut end = t.text.len();
            let mut at = last;
            let mut marks = assignments(&t.text);
            marks.pop();
            loop {
                let start = marks.last().map_or(0, |m| m + 1);
                let piece = Text {
                    text: format!("{} = {}", &t.text[start..at], &t.text[at + 1..end]),
                    at: t.at + start,
                };
                out.extend(self.expr_stmts(label, &piece)?);
                if at == first {
                    break;
                }
                end = at;
                at = marks.pop().unwrap_or(first);
            }
            return Ok(out);
        }
        // C's bitwise compound assignments, `x |= e` as `x = x | (e)`.
        if let Some((at, op)) = bitwise_compound(&t.text) {
            let target = &t.text[..at];
            let value = &t.text[at + op.len() + 1..];
            let piece = Text {
                text: format!("{target} = {target} {op} ({value})"),
                at: t.at,
            };
            return self.expr_stmts(label, &piece);
        }
        let Some(inc) = increments(&t.text) else {
            return Ok(vec![self.expr_stmt(label, t)?]);
        };
        if let Some(at) = inc.indexed {
            return Err(label.unsupported(
                t.at + at,
                "`++` or `--` on an array element inside an expression",
                "write the increment as a statement of its own",
            ));
        }
        let plain = Text {
            text: inc.stripped.clone(),
            at: t.at,
        };
        let main = self.expr_stmt(label, &plain)?;
        let mut pre = Vec::new();
        let mut renames: HashMap<String, Vec<String>> = HashMap::new();
        for (var, uses) in &inc.vars {
            // The values `var` takes, in C's order: before the first
            // increment, after each.
            let values: Vec<String> = (0..=uses.effects())
                .map(|k| format!("_{var}_{k}"))
                .collect();
            pre.push(ast::Stmt::Let {
                name: values[0].clone(),
                value: ast::Expr::name(var),
            });
            let mut k = 0;
            let mut names = Vec::new();
            for u in &uses.0 {
                match u {
                    Use::Read => names.push(values[k].clone()),
                    Use::Step { delta, prefix } => {
                        pre.push(ast::Stmt::Let {
                            name: values[k + 1].clone(),
                            value: ast::Expr::name(&values[k])
                                .binary(ast::BinOp::Add, ast::Expr::Int(*delta)),
                        });
                        names.push(values[if *prefix { k + 1 } else { k }].clone());
                        k += 1;
                    }
                }
            }
            renames.insert(var.clone(), names);
        }
        let mut seen: HashMap<String, usize> = HashMap::new();
        let main = match main {
            ast::Stmt::Assign {
                mut target,
                op,
                mut value,
            } => {
                match &target {
                    // A plain target is written, not renamed.
                    ast::Expr::Name(p) if p.process.is_none() => {
                        if renames.contains_key(&p.name) {
                            return Err(label.unsupported(
                                t.at,
                                "an assignment to a variable that its own statement increments",
                                "C leaves the result undefined (`x = x++`)",
                            ));
                        }
                    }
                    _ => rename_reads(&mut target, &renames, &mut seen),
                }
                rename_reads(&mut value, &renames, &mut seen);
                ast::Stmt::Assign { target, op, value }
            }
            ast::Stmt::Call(f, mut args) => {
                for a in &mut args {
                    rename_reads(a, &renames, &mut seen);
                }
                ast::Stmt::Call(f, args)
            }
            other => other,
        };
        let mut out = pre;
        for (var, uses) in &inc.vars {
            out.push(ast::Stmt::Assign {
                target: ast::Expr::name(var),
                op: ast::AssignOp::Set,
                value: ast::Expr::name(format!("_{var}_{}", uses.effects())),
            });
        }
        out.push(main);
        Ok(out)
    }

    /// One expression statement: an assignment, `x++`, `++x`, or a call.
    pub(super) fn expr_stmt(&mut self, label: Label<'_>, t: &Text) -> Result<ast::Stmt> {
        // UPPAAL 3.x's `x := e` is `x = e`; ` =` keeps the offsets. No other
        // construct has `:` just before `=`.
        let old;
        let t = match t.text.contains(":=") {
            true => {
                old = Text {
                    text: t.text.replace(":=", " ="),
                    at: t.at,
                };
                &old
            }
            false => t,
        };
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
        reject_foreign_tokens(label, t)?;
        let mut stmts = syntax::parse_stmts(&fields_as_indices(&t.text))
            .map_err(|e| label.syntax_error(t.at, &e))?;
        let [s] = stmts.as_mut_slice() else {
            return Err(label.syntax(t.at + lead, "expected one assignment or call"));
        };
        let expanded = match s {
            ast::Stmt::Assign { target, value, .. } => self
                .expand_types(target)
                .and_then(|()| self.expand_types(value)),
            ast::Stmt::Call(_, args) => args.iter_mut().try_for_each(|a| self.expand_types(a)),
            _ => Ok(()),
        };
        expanded.map_err(|name| self.unknown_type(label, t, &name))?;
        if !matches!(s, ast::Stmt::Assign { .. } | ast::Stmt::Call(..)) {
            return Err(label.syntax(t.at + lead, "expected an assignment or a call"));
        }
        if let ast::Stmt::Call(f, args) = &*s {
            if let Some(Entry::Inline(k)) = self.scopes.get(f) {
                let (k, args) = (*k, args.clone());
                return self.inline_call(label, t, k, &args);
            }
        }
        let s = self.flatten_stmt(label, t, s)?;
        self.check_stmt(label, t, &s)?;
        Ok(s)
    }

    /// [`check_expr`](Self::check_expr) over the expressions of `s`.
    fn check_stmt(&self, label: Label<'_>, t: &Text, s: &ast::Stmt) -> Result<()> {
        match s {
            ast::Stmt::Assign { target, value, .. } => {
                self.check_expr(label, t, target)?;
                self.check_expr(label, t, value)
            }
            ast::Stmt::Call(f, args) => {
                self.check_expr(label, t, &ast::Expr::Call(f.clone(), args.clone()))
            }
            ast::Stmt::If {
                cond,
                then,
                otherwise,
            } => {
                self.check_expr(label, t, cond)?;
                then.iter()
                    .chain(otherwise)
                    .try_for_each(|s| self.check_stmt(label, t, s))
            }
            _ => Ok(()),
        }
    }

    // ------------------------------------------------------------------ types

    pub(super) fn scalar(&self, label: Label<'_>, ty: &TypeSpec) -> Result<Scalar> {
        // `meta` variables (UPPAAL leaves them out of state comparison) are
        // read as ordinary ones: part of the state, so exact, though the
        // state space may be larger.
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
                // UPPAAL's scalars are compared and assigned only, so an
                // integer `0..n-1` reads them exactly (without symmetry
                // reduction: only the number of states differs).
                Base::Scalar(n) => Scalar::Int(
                    ast::Expr::Int(0),
                    self.expr(label, n)?
                        .binary(ast::BinOp::Sub, ast::Expr::Int(1)),
                ),
                Base::Bool => Scalar::Bool,
                Base::Clock => Scalar::Clock,
                Base::Void => Scalar::Void,
                Base::Chan => Scalar::Chan(ChannelKind {
                    rendezvous: false,
                    broadcast: ty.has("broadcast"),
                    urgent: ty.has("urgent"),
                }),
                Base::Struct(_) => return Err(self.struct_here(label, ty.at)),
                Base::Named(n) => match self.scopes.get(n) {
                    Some(Entry::Type(s)) => s.clone(),
                    Some(Entry::Layout(_)) => return Err(self.struct_here(label, ty.at)),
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

    /// A struct or array type where clocksmith needs a scalar one.
    fn struct_here(&self, label: Label<'_>, at: usize) -> ImportError {
        label.unsupported(
            at,
            "struct and array types as function parameters (by value), results, \
             locals, template parameters, `select` or loop ranges",
            "declare struct variables globally or in the template, and pass them by reference (`T &q`)",
        )
    }

    // ----------------------------------------------------------- declarations

    /// The groups of a `chan priority` list, lowest first: each `<` starts
    /// a group, `,` separates its members, written `default`, `c` or `c[i]`
    /// with `i` folded to a number.
    fn priority_groups(&self, label: Label<'_>, list: &Text) -> Result<Vec<Vec<String>>> {
        let mut groups = Vec::new();
        let mut start = 0;
        for group in list.text.split('<') {
            let mut members = Vec::new();
            let mut offset = start;
            for member in group.split(',') {
                let at = list.at + offset + (member.len() - member.trim_start().len());
                offset += member.len() + 1;
                let member = member.trim();
                if member == "default" {
                    members.push(member.to_string());
                    continue;
                }
                let (name, index) = match member.split_once('[') {
                    Some((n, rest)) => (n.trim(), rest.strip_suffix(']').map(str::trim)),
                    None => (member, None),
                };
                let ident =
                    !name.is_empty() && name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_');
                if !ident || (member.contains('[') && index.is_none()) {
                    return Err(label.syntax(at, "expected a channel, `c[i]` or `default`"));
                }
                if self.scopes.get(name).is_none() {
                    return Err(label.model(
                        at,
                        ModelError::UnknownName {
                            at: "channel priorities".into(),
                            kind: "channel",
                            name: name.to_string(),
                        },
                    ));
                }
                match index {
                    None => members.push(name.to_string()),
                    Some(i) => {
                        let t = Text {
                            text: i.to_string(),
                            at,
                        };
                        let e = self.expr(label, &t)?;
                        let Some(v) = self.eval(&e) else {
                            return Err(label.unsupported(
                                at,
                                "a channel priority on an element with a non-constant index",
                                "index channel arrays in `chan priority` with constants",
                            ));
                        };
                        members.push(format!("{name}[{v}]"));
                    }
                }
            }
            start += group.len() + 1;
            groups.push(members);
        }
        Ok(groups)
    }

    /// Converts declarations into builder actions, declaring their names in
    /// the innermost scope and noting each name's line in `lines`.
    pub(super) fn declarations(
        &mut self,
        decls: &[Decl],
        label: Label<'d>,
        lines: &mut HashMap<String, usize>,
    ) -> Result<Vec<Action>> {
        let mut out = Vec::new();
        // Named first: a network with dynamic processes or external code
        // cannot be read whatever else its declarations hold.
        for d in decls {
            if let Decl::Unsupported { construct, why, at } = d {
                return Err(label.unsupported(*at, construct, why));
            }
        }
        for d in decls {
            match d {
                Decl::Unsupported { .. } => {}
                Decl::ChanPriority { list, at } => {
                    if self.scopes.frames.len() > 1 {
                        return Err(label.unsupported(
                            *at,
                            "channel priorities in a template",
                            "UPPAAL declares them among the global declarations",
                        ));
                    }
                    if self.channel_priorities.is_some() {
                        return Err(label.syntax(*at, "a second `chan priority` declaration"));
                    }
                    self.channel_priorities = Some(self.priority_groups(label, list)?);
                }
                Decl::Typedef { ty, name, dims, at } => {
                    lines.insert(name.clone(), label.line(*at));
                    if self.needs_flattening(ty, dims) || !dims.is_empty() {
                        let shape = self.shape(label, ty, dims)?;
                        self.scopes.insert(name, Entry::Layout(shape));
                        continue;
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
                        if self.needs_flattening(ty, &item.dims) {
                            out.extend(self.compound(label, ty, item, lines)?);
                        } else {
                            out.extend(self.variable(label, ty, item)?);
                        }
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
                    if params.iter().any(|p| p.reference) {
                        self.inline_function(label, returns, name, params, body, *at)?;
                        continue;
                    }
                    out.push(Action::Function(
                        self.function(label, returns, name, params, body)?,
                    ));
                }
            }
        }
        Ok(out)
    }

    /// One variable or constant; `None` for a `const bool`, which is
    /// replaced by its value wherever it is used.
    fn variable(
        &mut self,
        label: Label<'_>,
        ty: &TypeSpec,
        d: &Declarator,
    ) -> Result<Option<Action>> {
        let s = self.scalar(label, ty)?;
        let name = d.name.clone();
        let dim = match d.dims.first() {
            Some(t) => Some(self.dim(label, t)?),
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
                        Init::List(_, at) => Err(label
                            .syntax(*at, "a list initialises an array or a struct, not a scalar")),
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
                    return Ok(Some(Action::Constant(name, v)));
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
                    self.scopes.insert_table(&name, values.clone());
                    Action::Table(name.clone(), values)
                }
                (Scalar::Bool, None) => {
                    // Not declared in the network: every use is replaced
                    // by the value, `true` or `false`.
                    let Some(t) = scalar_init(&d.init)? else {
                        return Err(label.syntax(d.at, "a constant needs a value"));
                    };
                    let v = self.bool_value(label, &t)?;
                    self.scopes.insert(&name, Entry::BoolConst(v));
                    return Ok(None);
                }
                _ => {
                    return Err(label.unsupported(
                        d.at,
                        "`const` of a type other than `int` or `bool`",
                        "clocksmith constants are integers and booleans",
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
        match (&action, &d.init) {
            (Action::Clock(_), Some(init)) => self.clock_initialiser(label, d.at, init)?,
            (Action::Channel(..) | Action::ChannelArray(..), Some(_)) => {
                return Err(label.syntax(d.at, "channels have no initialiser"));
            }
            _ => {}
        }
        self.scopes.insert(&name, Entry::Name);
        Ok(Some(action))
    }

    /// An array's size: a constant expression, or a typedef of a bounded
    /// integer whose lower bound is 0 (`bool picked[id_t]`), whose values
    /// are then the indices: `hi + 1` elements. An array sized by a type
    /// starting elsewhere is flattened (see `shape`), which reads its
    /// indices from its lower bound.
    pub(super) fn dim(&self, label: Label<'_>, t: &Text) -> Result<ast::Expr> {
        Ok(self.dim_bounds(label, t)?.1)
    }

    /// An array's first index and length: `0` and the size for a size
    /// written as a number, the type's bounds for a size written as a
    /// bounded integer type (UPPAAL indexes such an array by the type's
    /// values).
    pub(super) fn dim_bounds(&self, label: Label<'_>, t: &Text) -> Result<(ast::Expr, ast::Expr)> {
        use ast::{BinOp, Expr};
        let name = t.text.trim();
        match self.scopes.get(name) {
            Some(Entry::Type(Scalar::Int(lo, hi))) => {
                let len = hi.clone().binary(BinOp::Sub, lo.clone());
                Ok((lo.clone(), len.binary(BinOp::Add, Expr::Int(1))))
            }
            Some(Entry::Type(_)) => Err(label.unsupported(
                t.at + (t.text.len() - t.text.trim_start().len()),
                &format!("an array sized by a type other than a bounded integer (`[{name}]`)"),
                "size the array by a number or by a typedef `int[lo, hi]`",
            )),
            _ => Ok((Expr::Int(0), self.expr(label, t)?)),
        }
    }

    /// Whether the array size `t` is a bounded integer type whose lower
    /// bound is not 0: such an array is flattened, its indices shifted.
    pub(super) fn sized_by_offset_type(&self, t: &Text) -> bool {
        match self.scopes.get(t.text.trim()) {
            Some(Entry::Type(Scalar::Int(lo, _))) => self.eval(lo) != Some(0),
            _ => false,
        }
    }

    /// Checks the initialiser of a clock: UPPAAL's clocks start at 0, and
    /// `clock x = 0;` says so; any other value is not supported.
    pub(super) fn clock_initialiser(&self, label: Label<'_>, at: usize, init: &Init) -> Result<()> {
        let zero = match init {
            Init::Expr(t) if foreign_token(&t.text).is_none() => {
                let e = self.expr(label, t)?;
                self.eval(&e) == Some(0)
            }
            _ => false,
        };
        match zero {
            true => Ok(()),
            false => Err(label.unsupported(
                at,
                "a clock initial value other than 0",
                "clocksmith's clocks all start at 0",
            )),
        }
    }

    pub(super) fn not_constant(&self, label: Label<'_>, t: &Text) -> ImportError {
        label.model(
            t.at,
            ModelError::NotConstant {
                at: label.what.into(),
                expr: t.text.trim().to_string(),
            },
        )
    }

    pub(super) fn bool_value(&self, label: Label<'_>, t: &Text) -> Result<bool> {
        let e = self.expr(label, t)?;
        match self.eval(&e) {
            Some(v) => Ok(v != 0),
            None => Err(self.not_constant(label, t)),
        }
    }

    /// The value of a constant expression over the constants known so far.
    pub(super) fn eval(&self, e: &ast::Expr) -> Option<i64> {
        use ast::{BinOp as B, Expr as E};
        Some(match e {
            E::Int(v) => *v,
            E::Bool(b) => *b as i64,
            E::Name(p) if p.process.is_none() => self.scopes.consts(&p.name)?,
            E::Index(t, i) => match &**t {
                E::Name(p) if p.process.is_none() => {
                    let values = self.scopes.table(&p.name)?;
                    *values.get(usize::try_from(self.eval(i)?).ok()?)?
                }
                _ => return None,
            },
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

    pub(super) fn param_type(&self, label: Label<'_>, p: &Param) -> Result<Scalar> {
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

    /// Keeps the `void` function `name` with reference parameters for
    /// inlining at its calls.
    fn inline_function(
        &mut self,
        label: Label<'d>,
        returns: &TypeSpec,
        name: &str,
        params: &[Param],
        body: &[CStmt],
        at: usize,
    ) -> Result<()> {
        let why = "a function with reference parameters is inlined where it is called: \
                   it returns nothing and has no `return`";
        if !matches!(returns.base, Base::Void) || returns_anywhere(body) {
            return Err(label.unsupported(
                at,
                "functions with reference parameters that return a value or use `return`",
                why,
            ));
        }
        for p in params.iter().filter(|p| !p.reference) {
            self.param_type(label, p)?;
        }
        self.scopes.insert(name, Entry::Inline(self.inline.len()));
        self.inline.push(super::InlineFunction {
            name: name.to_string(),
            label,
            params: params.to_vec(),
            body: body.to_vec(),
        });
        Ok(())
    }

    /// The call statement `f(args)` of an inlined function: its body in a
    /// block of its own, value parameters as locals, references bound to
    /// the arguments (whose indices are evaluated where they are used).
    fn inline_call(
        &mut self,
        label: Label<'_>,
        t: &Text,
        k: usize,
        args: &[ast::Expr],
    ) -> Result<ast::Stmt> {
        let f = self.inline[k].clone();
        if self.inlining.contains(&k) {
            return Err(label.unsupported(
                t.at,
                &format!(
                    "recursion through `{}`, a function with reference parameters",
                    f.name
                ),
                "its calls are inlined",
            ));
        }
        if args.len() != f.params.len() {
            return Err(label.model(
                t.at,
                ModelError::WrongArity {
                    at: label.what.into(),
                    name: f.name.clone(),
                    expected: f.params.len(),
                    found: args.len(),
                },
            ));
        }
        let mut block = Vec::new();
        let mut bindings = Vec::new();
        for (p, a) in f.params.iter().zip(args) {
            if p.reference {
                bindings.push((
                    p.name.clone(),
                    Entry::Alias {
                        target: self.reference_in_call(label, t, a)?,
                        depth: self.scopes.depth(),
                    },
                ));
            } else {
                let value = self.flatten(label, t, a)?;
                self.check_expr(label, t, &value)?;
                block.push(ast::Stmt::Let {
                    name: p.name.clone(),
                    value,
                });
                bindings.push((p.name.clone(), Entry::Local));
            }
        }
        self.scopes.push();
        for (name, entry) in bindings {
            self.scopes.insert(&name, entry);
        }
        self.inlining.push(k);
        let body = self.stmts(f.label, &f.body);
        self.inlining.pop();
        self.scopes.pop();
        block.extend(body?);
        Ok(ast::Stmt::If {
            cond: ast::Expr::Bool(true),
            then: block,
            otherwise: Vec::new(),
        })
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
            CStmt::While {
                cond,
                body,
                do_while,
            } => {
                let cond = self.expr(label, cond)?;
                let body = self.scoped(label, body)?;
                out.push(ast::Stmt::While {
                    cond,
                    body,
                    do_while: *do_while,
                });
            }
            CStmt::Return { value } => {
                let v = match value {
                    Some(t) => Some(self.expr(label, t)?),
                    None => None,
                };
                out.push(ast::Stmt::Return(v));
            }
            CStmt::Local { ty, items }
                if items
                    .iter()
                    .any(|d| !d.dims.is_empty() || self.needs_flattening(ty, &d.dims)) =>
            {
                for d in items {
                    out.extend(self.local_compound(label, ty, d)?);
                }
            }
            CStmt::Local { ty, items } => {
                let s = self.scalar(label, ty)?;
                for d in items {
                    if !d.dims.is_empty() {
                        return Err(label.unsupported(
                            d.at,
                            "local arrays",
                            "declare the array globally",
                        ));
                    }
                    let value = match (&s, &d.init) {
                        (_, Some(Init::List(_, at))) => {
                            return Err(
                                label.syntax(*at, "a list initialises an array, not a scalar")
                            )
                        }
                        (Scalar::Int(..) | Scalar::Bool, Some(Init::Expr(t))) => {
                            self.expr(label, t)?
                        }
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
                    out.extend(self.expr_stmts(label, t)?);
                }
            }
            CStmt::ForRange { var, ty, body, at } => {
                let Scalar::Int(lo, hi) = self.scalar(label, ty)? else {
                    return Err(label.unsupported(
                        *at,
                        "`for` over a type other than a bounded integer",
                        "iterate over `int[lo, hi]` or a typedef of one",
                    ));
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
                more_init,
                cond,
                step,
                body,
                at,
            } => self.c_for(
                label,
                declared.as_ref(),
                var,
                (init, more_init, cond, step),
                body,
                *at,
                out,
            )?,
        }
        Ok(())
    }

    /// `for (init; cond; step) body`. The common form `for (i = a; i < b;
    /// i++)` over a local `i`, with `a` and `b` constant and a body that
    /// leaves `i` alone, is a loop over `a..=b-1` (and `i` is left at the
    /// value C leaves it at, `max(a, b)`); any other is C's meaning spelled
    /// out: `init; while (cond) { body step }`.
    #[allow(clippy::too_many_arguments)]
    fn c_for(
        &mut self,
        label: Label<'_>,
        declared: Option<&TypeSpec>,
        var: &str,
        (init, more_init, cond, step): (&Text, &[Text], &Text, &[Text]),
        body: &CStmt,
        at: usize,
        out: &mut Vec<ast::Stmt>,
    ) -> Result<()> {
        if let Some(ty) = declared {
            if !matches!(self.scalar(label, ty)?, Scalar::Int(..) | Scalar::Bool) {
                return Err(label.unsupported(
                    at,
                    "`for` loops over a clock or channel",
                    "a loop variable is an integer",
                ));
            }
        }
        let local = declared.is_some() || matches!(self.scopes.get(var), Some(Entry::Local));
        let lo = self.expr(label, init)?;
        self.scopes.push();
        self.scopes.insert(var, Entry::Local);
        let c = self.expr(label, cond);
        let mut more = Vec::new();
        for t in more_init {
            let r = self.expr_stmts(label, t);
            more.extend(r.inspect_err(|_| self.scopes.pop())?);
        }
        let mut steps = Vec::new();
        for t in step {
            let r = self.expr_stmts(label, t);
            steps.extend(r.inspect_err(|_| self.scopes.pop())?);
        }
        let b = self.scoped(label, body);
        self.scopes.pop();
        let (c, b) = (c?, b?);
        let simple = match (&more[..], &steps[..]) {
            ([], [s]) => self.constant_range(var, &lo, &c, s, &b),
            _ => None,
        };
        if let Some((hi, bound)) = simple.filter(|_| local) {
            out.push(ast::Stmt::For {
                name: var.to_string(),
                lo: lo.clone(),
                hi,
                body: b,
            });
            if declared.is_none() {
                out.push(ast::Stmt::Assign {
                    target: ast::Expr::name(var),
                    op: ast::AssignOp::Set,
                    value: ast::Expr::Call("max".into(), vec![lo, bound]),
                });
            }
            return Ok(());
        }
        let mut body = b;
        body.extend(steps);
        let run = ast::Stmt::While {
            cond: c,
            body,
            do_while: false,
        };
        if declared.is_some() {
            // The declared variable is visible in the loop only.
            out.push(ast::Stmt::If {
                cond: ast::Expr::Bool(true),
                then: vec![ast::Stmt::Let {
                    name: var.to_string(),
                    value: lo,
                }]
                .into_iter()
                .chain(more)
                .chain([run])
                .collect(),
                otherwise: Vec::new(),
            });
        } else {
            out.push(ast::Stmt::Assign {
                target: ast::Expr::name(var),
                op: ast::AssignOp::Set,
                value: lo,
            });
            out.extend(more);
            out.push(run);
        }
        Ok(())
    }

    /// For `for (var = lo; c; s) body`: when `c` is `var < b` or `var <= b`
    /// with `lo` and `b` constant, `s` steps `var` by one and `body` does
    /// not assign `var`, the last value of the loop and the bound `b` (`b +
    /// 1` for `<=`) at which it ends.
    fn constant_range(
        &self,
        var: &str,
        lo: &ast::Expr,
        c: &ast::Expr,
        s: &ast::Stmt,
        body: &[ast::Stmt],
    ) -> Option<(ast::Expr, ast::Expr)> {
        let is_var =
            |e: &ast::Expr| matches!(e, ast::Expr::Name(p) if p.process.is_none() && p.name == var);
        let (hi, bound) = match c {
            ast::Expr::Binary(ast::BinOp::Lt, a, b) if is_var(a) => (
                ast::Expr::Binary(ast::BinOp::Sub, b.clone(), Box::new(ast::Expr::Int(1))),
                (**b).clone(),
            ),
            ast::Expr::Binary(ast::BinOp::Le, a, b) if is_var(a) => (
                (**b).clone(),
                ast::Expr::Binary(ast::BinOp::Add, b.clone(), Box::new(ast::Expr::Int(1))),
            ),
            _ => return None,
        };
        let one = ast::Expr::Int(1);
        let steps_by_one = match s {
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
        let constant = first_variable(lo, &self.scopes).is_none()
            && first_variable(&bound, &self.scopes).is_none();
        (steps_by_one && constant && !assigns(body, var)).then_some((hi, bound))
    }
}

/// How a statement's text uses a variable it increments or decrements, in
/// order.
#[derive(Debug, Default)]
struct Uses(Vec<Use>);

#[derive(Debug)]
enum Use {
    /// A plain read.
    Read,
    /// `x++`/`x--` (value before) or `++x`/`--x` (value after).
    Step { delta: i64, prefix: bool },
}

impl Uses {
    fn effects(&self) -> usize {
        self.0
            .iter()
            .filter(|u| matches!(u, Use::Step { .. }))
            .count()
    }
}

/// The `++` and `--` inside an expression statement: the text with them
/// blanked out (offsets kept) and, per variable, its uses in text order.
struct Increments {
    stripped: String,
    vars: Vec<(String, Uses)>,
    /// The offset of an increment of an array element, which is not lowered.
    indexed: Option<usize>,
}

/// [`Increments`] of `text`, `None` when it has no `++` or `--` inside an
/// expression (a statement that is just `x++` or `--x` is not one).
///
/// The statement is then evaluated as UPPAAL does, left to right: each
/// increment takes effect where it stands, so a read of the variable before
/// it sees the old value and one after it the new value. The lowering
/// binds each value to a fresh local (`_x_0`, `_x_1`, …) before the
/// statement, writes the last one back to the variable, and reads the
/// locals in the statement instead of the variable.
/// The offsets of the plain assignments `=` of a statement's text outside
/// brackets (not `==`, `<=`, `+=` and the like, nor UPPAAL's `:=`).
fn assignments(text: &str) -> Vec<usize> {
    let b = text.as_bytes();
    let mut depth = 0i32;
    let mut out = Vec::new();
    for (i, &c) in b.iter().enumerate() {
        match c {
            b'(' | b'[' | b'{' => depth += 1,
            b')' | b']' | b'}' => depth -= 1,
            b'=' if depth == 0 => {
                let before = i.checked_sub(1).map(|k| b[k]);
                let after = b.get(i + 1).copied();
                let operator = matches!(
                    before,
                    Some(b'=' | b'<' | b'>' | b'!' | b'+' | b'-' | b'*' | b'/' | b'%' | b'&')
                        | Some(b'|' | b'^' | b':')
                );
                if !operator && after != Some(b'=') {
                    out.push(i);
                }
            }
            _ => {}
        }
    }
    out
}

/// The first bitwise compound assignment of a statement's text outside
/// brackets: its offset and operator (`|`, `&`, `^`, `<<`, `>>`).
fn bitwise_compound(text: &str) -> Option<(usize, &'static str)> {
    // Bytes, not chars: every operator is ASCII, and slicing bytes cannot
    // split a character.
    let b = text.as_bytes();
    let at = |k: usize| b.get(k).copied();
    let mut depth = 0i32;
    for (i, &c) in b.iter().enumerate() {
        match c {
            b'(' | b'[' | b'{' => depth += 1,
            b')' | b']' | b'}' => depth -= 1,
            _ if depth != 0 => {}
            b'<' | b'>' => {
                let shift = at(i + 1) == Some(c) && at(i + 2) == Some(b'=');
                let first = i.checked_sub(1).and_then(at) != Some(c);
                if shift && first && at(i + 3) != Some(b'=') {
                    return Some((i, if c == b'<' { "<<" } else { ">>" }));
                }
            }
            b'|' | b'&' | b'^' => {
                let doubled = i.checked_sub(1).and_then(at) == Some(c);
                if !doubled && at(i + 1) == Some(b'=') && at(i + 2) != Some(b'=') {
                    return Some((
                        i,
                        if c == b'|' {
                            "|"
                        } else if c == b'&' {
                            "&"
                        } else {
                            "^"
                        },
                    ));
                }
            }
            _ => {}
        }
    }
    None
}

fn increments(text: &str) -> Option<Increments> {
    let code = without_comments(text);
    let bytes = code.as_bytes();
    let is_word = |b: u8| b.is_ascii_alphanumeric() || b == b'_';
    // Tokens: identifiers (with start, end) and `++`/`--` (at).
    let mut idents: Vec<(usize, usize)> = Vec::new();
    let mut steps: Vec<(usize, i64)> = Vec::new();
    let mut i = 0;
    while i < bytes.len() {
        let b = bytes[i];
        if is_word(b) && !b.is_ascii_digit() {
            let start = i;
            while i < bytes.len() && is_word(bytes[i]) {
                i += 1;
            }
            idents.push((start, i));
            continue;
        }
        if b.is_ascii_digit() {
            while i < bytes.len() && is_word(bytes[i]) {
                i += 1;
            }
            continue;
        }
        if (b == b'+' || b == b'-')
            && bytes.get(i + 1) == Some(&b)
            && bytes.get(i + 2) != Some(&b'>')
        {
            steps.push((i, if b == b'+' { 1 } else { -1 }));
            i += 2;
            continue;
        }
        i += 1;
    }
    if steps.is_empty() {
        return None;
    }
    // A statement that is one increment of a name or element (`x++`,
    // `--a[i]`): left to `expr_stmt`.
    let trimmed = code.trim();
    let operand = trimmed
        .strip_prefix("++")
        .or_else(|| trimmed.strip_prefix("--"))
        .or_else(|| trimmed.strip_suffix("++"))
        .or_else(|| trimmed.strip_suffix("--"));
    if let (1, Some(operand)) = (steps.len(), operand) {
        let mut depth = 0i32;
        let lvalue = operand.bytes().all(|b| {
            match b {
                b'[' => depth += 1,
                b']' => depth -= 1,
                _ => {}
            }
            depth > 0 || b == b']' || is_word(b) || b == b' ' || b == b'.'
        });
        if lvalue {
            return None;
        }
    }
    let prev_char = |at: usize| code[..at].trim_end().chars().next_back();
    let next_char = |at: usize| code[at..].trim_start().chars().next();
    let mut stripped = code.clone().into_bytes();
    let mut vars: Vec<(String, Uses)> = Vec::new();
    let mut indexed = None;
    // The variable each step applies to: the identifier just before a
    // postfix one (no operand between), else just after a prefix one.
    let mut step_of: Vec<(usize, i64, bool)> = Vec::new(); // (ident index, delta, prefix)
    for &(at, delta) in &steps {
        stripped[at] = b' ';
        stripped[at + 1] = b' ';
        let before = code[..at].trim_end();
        if before.ends_with(']') {
            indexed.get_or_insert(at);
            continue;
        }
        let post = idents.iter().position(|&(_, e)| before.len() == e);
        let after_at = at + 2 + (code[at + 2..].len() - code[at + 2..].trim_start().len());
        let pre = idents.iter().position(|&(s, _)| s == after_at);
        match (post, pre) {
            (Some(k), _) if !matches!(prev_char(idents[k].0), Some('.')) => {
                step_of.push((k, delta, false))
            }
            (_, Some(k)) => {
                if next_char(idents[k].1) == Some('[') {
                    indexed.get_or_insert(at);
                    continue;
                }
                step_of.push((k, delta, true))
            }
            _ => {
                indexed.get_or_insert(at);
            }
        }
    }
    let stepped: Vec<String> = step_of
        .iter()
        .map(|&(k, _, _)| code[idents[k].0..idents[k].1].to_string())
        .collect();
    for (k, &(s, e)) in idents.iter().enumerate() {
        let name = &code[s..e];
        if !stepped.iter().any(|n| n == name) {
            continue;
        }
        // Member names and called functions are not reads of the variable.
        if matches!(prev_char(s), Some('.')) || next_char(e) == Some('(') {
            continue;
        }
        let u = match step_of.iter().find(|&&(i, _, _)| i == k) {
            Some(&(_, delta, prefix)) => Use::Step { delta, prefix },
            None => Use::Read,
        };
        match vars.iter_mut().find(|(n, _)| n == name) {
            Some((_, uses)) => uses.0.push(u),
            None => vars.push((name.to_string(), Uses(vec![u]))),
        }
    }
    Some(Increments {
        stripped: String::from_utf8(stripped).unwrap_or_default(),
        vars,
        indexed,
    })
}

/// Replaces the reads of each variable of `renames` in `e`, in evaluation
/// order, by the local holding its value there; `seen` counts the reads
/// of each so far (across the statement).
fn rename_reads(
    e: &mut ast::Expr,
    renames: &HashMap<String, Vec<String>>,
    seen: &mut HashMap<String, usize>,
) {
    match e {
        ast::Expr::Name(p) if p.process.is_none() => {
            if let Some(names) = renames.get(&p.name) {
                let k = seen.entry(p.name.clone()).or_default();
                if let Some(n) = names.get(*k) {
                    *e = ast::Expr::name(n.clone());
                }
                *k += 1;
            }
        }
        ast::Expr::Name(_) | ast::Expr::Int(_) | ast::Expr::Bool(_) => {}
        ast::Expr::Index(a, b) | ast::Expr::Binary(_, a, b) => {
            rename_reads(a, renames, seen);
            rename_reads(b, renames, seen);
        }
        ast::Expr::Unary(_, a) => rename_reads(a, renames, seen),
        ast::Expr::Cond(c, a, b) => {
            rename_reads(c, renames, seen);
            rename_reads(a, renames, seen);
            rename_reads(b, renames, seen);
        }
        ast::Expr::Call(_, args) => args.iter_mut().for_each(|a| rename_reads(a, renames, seen)),
        ast::Expr::Quantified { range, body, .. } => {
            if let ast::QuantRange::Bounds(lo, hi) = range {
                rename_reads(lo, renames, seen);
                rename_reads(hi, renames, seen);
            }
            rename_reads(body, renames, seen);
        }
    }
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
        ast::Stmt::While { body, .. } => assigns(body, var),
        ast::Stmt::Let { name, .. } => name == var,
        _ => false,
    })
}

/// A name in `e` that is not a constant known to the importer.
pub(super) fn first_variable(e: &ast::Expr, scopes: &Scopes) -> Option<String> {
    match e {
        ast::Expr::Quantified {
            var, range, body, ..
        } => {
            if let ast::QuantRange::Bounds(lo, hi) = range {
                if let Some(v) = first_variable(lo, scopes).or_else(|| first_variable(hi, scopes)) {
                    return Some(v);
                }
            }
            let mut inner = scopes.clone();
            inner.push();
            inner.insert(var, Entry::Const(0));
            first_variable(body, &inner)
        }
        ast::Expr::Name(p) => match scopes.get(&p.name) {
            Some(Entry::Const(_) | Entry::Constant | Entry::BoolConst(_)) => None,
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

/// `text` with the characters of its comments replaced by blanks, so that
/// offsets stay the same.
pub(super) fn without_comments(text: &str) -> String {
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

/// Whether `body` has a `return` anywhere.
fn returns_anywhere(body: &[CStmt]) -> bool {
    body.iter().any(|s| match s {
        CStmt::Return { .. } => true,
        CStmt::Block(b) => returns_anywhere(b),
        CStmt::If {
            then, otherwise, ..
        } => {
            returns_anywhere(std::slice::from_ref(then))
                || otherwise
                    .as_ref()
                    .is_some_and(|o| returns_anywhere(std::slice::from_ref(o)))
        }
        CStmt::ForRange { body, .. } | CStmt::ForC { body, .. } => {
            returns_anywhere(std::slice::from_ref(body))
        }
        _ => false,
    })
}

/// The first token of UPPAAL's language that clocksmith's expressions do
/// not have, outside comments: a non-integer literal (`0.02`) or the power
/// operator `**`; its offset in `text` and what it is.
pub(super) fn foreign_token(text: &str) -> Option<(usize, String, &'static str)> {
    let code = without_comments(text);
    let bytes = code.as_bytes();
    let is_word = |c: u8| c.is_ascii_alphanumeric() || c == b'_';
    let mut i = 0;
    while i < bytes.len() {
        let c = bytes[i];
        if c == b'*' && bytes.get(i + 1) == Some(&b'*') {
            return Some((
                i,
                "the power operator `**`".to_string(),
                "clocksmith's expressions have no exponentiation; write the product out \
                 or use the constant's value",
            ));
        }
        let starts_number = c.is_ascii_digit() && (i == 0 || !is_word(bytes[i - 1]));
        if starts_number {
            let digits = bytes[i..].iter().take_while(|b| b.is_ascii_digit()).count();
            let end = i + digits;
            let fraction = bytes.get(end) == Some(&b'.')
                && bytes.get(end + 1).is_some_and(|b| b.is_ascii_digit());
            let exponent = matches!(bytes.get(end), Some(b'e' | b'E'))
                && bytes
                    .get(end + 1)
                    .is_some_and(|b| b.is_ascii_digit() || *b == b'-');
            if fraction || exponent {
                let mut len = digits;
                let mut sign_allowed = false;
                while let Some(&b) = bytes.get(i + len) {
                    let sign = sign_allowed && matches!(b, b'-' | b'+');
                    if !(b.is_ascii_digit() || matches!(b, b'.' | b'e' | b'E') || sign) {
                        break;
                    }
                    sign_allowed = matches!(b, b'e' | b'E');
                    len += 1;
                }
                return Some((
                    i,
                    format!("a non-integer constant (`{}`)", &code[i..i + len]),
                    "clocksmith's variables and clocks take integer values only",
                ));
            }
            i = end;
            continue;
        }
        i += 1;
    }
    None
}

/// An error for the first token of `t` that [`foreign_token`] finds.
fn reject_foreign_tokens(label: Label<'_>, t: &Text) -> Result<()> {
    match foreign_token(&t.text) {
        Some((at, construct, why)) => Err(label.unsupported(t.at + at, &construct, why)),
        None => Ok(()),
    }
}
