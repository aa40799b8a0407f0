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
            return self.element_step(label, t, at);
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

    /// The statement `t` whose `++` or `--` at offset `at` steps an array
    /// element or a struct field inside an expression (`list[len[i]++] =
    /// v`): the element is stepped before the statement, as a fresh local
    /// keeps the value the expression reads (the old one after the
    /// element, `e++`, the new one before it, `++e`).
    fn element_step(&mut self, label: Label<'_>, t: &Text, at: usize) -> Result<Vec<ast::Stmt>> {
        let code = without_comments(&t.text);
        let delta = if code.as_bytes()[at] == b'+' {
            "+"
        } else {
            "-"
        };
        let before = code[..at].trim_end();
        let postfix = before
            .bytes()
            .next_back()
            .is_some_and(|b| b == b']' || b.is_ascii_alphanumeric() || b == b'_');
        let (start, end) = match postfix {
            true => (lvalue_before(&code, before.len()), at + 2),
            false => (at, lvalue_after(&code, at + 2)),
        };
        let operand = match postfix {
            true => code[start..at].trim(),
            false => code[at + 2..end].trim(),
        };
        let squeeze = |s: &str| s.split_whitespace().collect::<String>();
        let elsewhere = format!("{}{}", &code[..start], &code[end..]);
        let unsupported = |what: &str, why: &str| label.unsupported(t.at + at, what, why);
        if operand.is_empty() || operand.contains("++") || operand.contains("--") {
            return Err(unsupported(
                "`++` or `--` on something other than a variable, an element or a field",
                "step a variable, an array element or a struct field",
            ));
        }
        if squeeze(&elsewhere).contains(&squeeze(operand)) {
            return Err(unsupported(
                "a statement that reads an element or field it also steps with `++` or `--`",
                "C leaves the result undefined",
            ));
        }
        let name = format!("_step{}", self.fresh_id());
        let step = Text {
            text: format!("{operand} {delta}= 1"),
            at: t.at + start,
        };
        let read = Text {
            text: operand.to_string(),
            at: t.at + start,
        };
        let value = self.expr(label, &read)?;
        let bind = ast::Stmt::Let {
            name: name.clone(),
            value,
        };
        let stepped = self.expr_stmt(label, &step)?;
        let mut block = match postfix {
            true => vec![bind, stepped],
            false => vec![stepped, bind],
        };
        let rest = Text {
            text: format!("{}{name}{}", &code[..start], &code[end..]),
            at: t.at,
        };
        self.scopes.push();
        self.scopes.insert(&name, Entry::Local);
        let r = self.expr_stmts(label, &rest);
        self.scopes.pop();
        block.extend(r?);
        Ok(vec![ast::Stmt::If {
            cond: ast::Expr::Bool(true),
            then: block,
            otherwise: Vec::new(),
        }])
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
                let (k, mut args) = (*k, args.clone());
                for a in &mut args {
                    self.specialize_calls(label, t, a)?;
                }
                return self.inline_call(label, t, k, &args);
            }
        }
        if let ast::Stmt::Assign {
            target,
            op,
            value: ast::Expr::Call(f, args),
        } = &*s
        {
            if let Some(Entry::Inline(k)) = self.scopes.get(f) {
                let (k, mut args, mut target, op) = (*k, args.clone(), target.clone(), *op);
                self.specialize_calls(label, t, &mut target)?;
                for a in &mut args {
                    self.specialize_calls(label, t, a)?;
                }
                let then = self.inline_value_call(label, t, k, &args, &target, op)?;
                return Ok(ast::Stmt::If {
                    cond: ast::Expr::Bool(true),
                    then,
                    otherwise: Vec::new(),
                });
            }
        }
        match s {
            ast::Stmt::Assign { target, value, .. } => {
                self.specialize_calls(label, t, target)?;
                self.specialize_calls(label, t, value)?;
            }
            ast::Stmt::Call(_, args) => {
                for a in args {
                    self.specialize_calls(label, t, a)?;
                }
            }
            _ => {}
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
        let outer = std::mem::replace(&mut self.decl_depth, self.scopes.depth());
        let r = self.declarations_here(decls, label, lines);
        self.decl_depth = outer;
        r
    }

    fn declarations_here(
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
                    let f = self.function(label, returns, name, params, body)?;
                    // The functions made for calls in its body come first.
                    out.extend(self.specialized.drain(..).map(Action::Function));
                    out.push(Action::Function(f));
                }
            }
            out.extend(self.specialized.drain(..).map(Action::Function));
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
        let length = dim.as_ref().and_then(|len| self.eval(len));
        let copied = |t: &Text| -> Result<Vec<Text>> {
            // `int a[3] = b;`: a copy of `b`, element by element; reading
            // `b[k]` checks that it has the elements.
            let code = without_comments(&t.text);
            let source = code.trim();
            let plain = matches!(self.scopes.get(source), Some(Entry::Name));
            match length {
                Some(len) if plain => Ok((0..len)
                    .map(|k| Text {
                        text: format!("{source}[{k}]"),
                        at: t.at,
                    })
                    .collect()),
                _ => Err(label.syntax(
                    t.at,
                    "an array is initialised with a list `{ .. }` or an array of its type",
                )),
            }
        };
        let list = |init: &Option<Init>| -> Result<Option<Vec<Text>>> {
            match init {
                None => Ok(None),
                Some(Init::Expr(t)) => copied(t).map(Some),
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
                    let (entry, v) = match self.eval(&v) {
                        // A call of a declared function is evaluated here:
                        // the builder folds only operators.
                        Some(k) => (Entry::Const(k), ast::Expr::Int(k)),
                        None if self.calls_function(&v) => return Err(self.not_constant(label, &t)),
                        None => (Entry::Constant, v),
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
                        None => default_int(&lo, &hi),
                    };
                    Action::Int(name.clone(), lo, hi, init)
                }
                (Scalar::Int(lo, hi), Some(len)) => {
                    let init = match list(&d.init)? {
                        None => vec![default_int(&lo, &hi)],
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
        self.eval_in(e, &mut Frame::default())
    }

    /// The value of `e` over the constants and the locals of `frame`; a
    /// call of a declared function with constant arguments runs its body.
    fn eval_in(&self, e: &ast::Expr, frame: &mut Frame) -> Option<i64> {
        use ast::{BinOp as B, Expr as E};
        Some(match e {
            E::Int(v) => *v,
            E::Bool(b) => *b as i64,
            E::Name(p) if p.process.is_none() => match frame.get(&p.name) {
                Some(v) => v,
                None => self.scopes.consts(&p.name)?,
            },
            E::Index(t, i) => match &**t {
                E::Name(p) if p.process.is_none() => {
                    let values = self.scopes.table(&p.name)?;
                    *values.get(usize::try_from(self.eval_in(i, frame)?).ok()?)?
                }
                _ => return None,
            },
            E::Unary(ast::UnOp::Neg, a) => self.eval_in(a, frame)?.checked_neg()?,
            E::Unary(ast::UnOp::Not, a) => (self.eval_in(a, frame)? == 0) as i64,
            E::Unary(ast::UnOp::BitNot, a) => !self.eval_in(a, frame)?,
            // Short-circuit, as the engines evaluate them.
            E::Binary(B::And, a, b) => {
                (self.eval_in(a, frame)? != 0 && self.eval_in(b, frame)? != 0) as i64
            }
            E::Binary(B::Or, a, b) => {
                (self.eval_in(a, frame)? != 0 || self.eval_in(b, frame)? != 0) as i64
            }
            E::Binary(B::Imply, a, b) => {
                (self.eval_in(a, frame)? == 0 || self.eval_in(b, frame)? != 0) as i64
            }
            E::Binary(op, a, b) => {
                let (x, y) = (self.eval_in(a, frame)?, self.eval_in(b, frame)?);
                crate::model::apply_binop(*op, x, y).ok()?
            }
            E::Cond(c, a, b) => {
                if self.eval_in(c, frame)? != 0 {
                    self.eval_in(a, frame)?
                } else {
                    self.eval_in(b, frame)?
                }
            }
            E::Call(f, args) => {
                let mut v = Vec::new();
                for a in args {
                    v.push(self.eval_in(a, frame)?);
                }
                if let Some(Entry::Function(k)) = self.scopes.get(f) {
                    return self.call_value(*k, &v, frame.depth);
                }
                match (f.as_str(), v.as_slice()) {
                    ("min", [a, b]) => *a.min(b),
                    ("max", [a, b]) => *a.max(b),
                    ("abs", [a]) => a.checked_abs()?,
                    _ => return None,
                }
            }
            _ => return None,
        })
    }

    /// Whether `e` calls a declared function.
    fn calls_function(&self, e: &ast::Expr) -> bool {
        match e {
            ast::Expr::Call(f, args) => {
                matches!(self.scopes.get(f), Some(Entry::Function(_)))
                    || args.iter().any(|a| self.calls_function(a))
            }
            ast::Expr::Index(a, b) | ast::Expr::Binary(_, a, b) => {
                self.calls_function(a) || self.calls_function(b)
            }
            ast::Expr::Unary(_, a) => self.calls_function(a),
            ast::Expr::Cond(c, a, b) => {
                self.calls_function(c) || self.calls_function(a) || self.calls_function(b)
            }
            ast::Expr::Quantified { body, .. } => self.calls_function(body),
            ast::Expr::Int(_) | ast::Expr::Bool(_) | ast::Expr::Name(_) => false,
        }
    }

    /// The result of function `k` (see `Entry::Function`) called with
    /// `args`, `None` when its body reads or writes anything but
    /// constants, its parameters and locals, or does not end within
    /// the loop bound; `depth` counts the calls around it.
    fn call_value(&self, k: usize, args: &[i64], depth: usize) -> Option<i64> {
        let (params, body) = self.bodies.get(k)?;
        if params.len() != args.len() || depth > MAX_CONSTANT_CALLS {
            return None;
        }
        let mut frame = Frame {
            locals: params.iter().cloned().zip(args.iter().copied()).collect(),
            depth: depth + 1,
        };
        match self.run(body, &mut frame)? {
            Flow::Return(v) => v,
            Flow::Next => None,
        }
    }

    /// Runs lowered statements over `frame`; `None` when they are not
    /// constant.
    fn run(&self, stmts: &[ast::Stmt], frame: &mut Frame) -> Option<Flow> {
        let mark = frame.locals.len();
        let flow = self.run_each(stmts, frame);
        frame.locals.truncate(mark);
        flow
    }

    fn run_each(&self, stmts: &[ast::Stmt], frame: &mut Frame) -> Option<Flow> {
        for s in stmts {
            match s {
                ast::Stmt::Let { name, value } => {
                    let v = self.eval_in(value, frame)?;
                    frame.locals.push((name.clone(), v));
                }
                ast::Stmt::Assign { target, op, value } => {
                    let ast::Expr::Name(p) = target else {
                        return None;
                    };
                    let old = frame.get(&p.name)?;
                    let v = self.eval_in(value, frame)?;
                    let v = match op.arithmetic() {
                        None => v,
                        Some(bin) => crate::model::apply_binop(bin, old, v).ok()?,
                    };
                    frame.set(&p.name, v);
                }
                ast::Stmt::If {
                    cond,
                    then,
                    otherwise,
                } => {
                    let branch = if self.eval_in(cond, frame)? != 0 {
                        then
                    } else {
                        otherwise
                    };
                    if let Flow::Return(v) = self.run(branch, frame)? {
                        return Some(Flow::Return(v));
                    }
                }
                ast::Stmt::For { name, lo, hi, body } => {
                    let (lo, hi) = (self.eval_in(lo, frame)?, self.eval_in(hi, frame)?);
                    if hi.checked_sub(lo)? >= i64::from(crate::model::MAX_LOOP_ITERATIONS) {
                        return None;
                    }
                    for i in lo..=hi {
                        frame.locals.push((name.clone(), i));
                        let flow = self.run(body, frame);
                        frame.locals.pop();
                        if let Flow::Return(v) = flow? {
                            return Some(Flow::Return(v));
                        }
                    }
                }
                ast::Stmt::While {
                    cond,
                    body,
                    do_while,
                } => {
                    let mut first = *do_while;
                    let mut rounds = 0;
                    while first || self.eval_in(cond, frame)? != 0 {
                        first = false;
                        rounds += 1;
                        if rounds > crate::model::MAX_LOOP_ITERATIONS {
                            return None;
                        }
                        if let Flow::Return(v) = self.run(body, frame)? {
                            return Some(Flow::Return(v));
                        }
                    }
                }
                ast::Stmt::Return(value) => {
                    let v = match value {
                        Some(e) => Some(self.eval_in(e, frame)?),
                        None => None,
                    };
                    return Some(Flow::Return(v));
                }
                _ => return None,
            }
        }
        Some(Flow::Next)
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
        let body = body?;
        let names = params.iter().map(|p| p.name.clone()).collect();
        self.scopes.insert(name, Entry::Function(self.bodies.len()));
        self.bodies.push((names, body.clone()));
        Ok(spec.body(body))
    }

    /// Keeps the function `name` with reference parameters for inlining
    /// at its calls.
    fn inline_function(
        &mut self,
        label: Label<'d>,
        returns: &TypeSpec,
        name: &str,
        params: &[Param],
        body: &[CStmt],
        _at: usize,
    ) -> Result<()> {
        self.result_type(label, returns)?;
        for p in params.iter().filter(|p| !p.reference) {
            self.param_type(label, p)?;
        }
        self.scopes.insert(name, Entry::Inline(self.inline.len()));
        self.inline.push(super::InlineFunction {
            name: name.to_string(),
            label,
            returns: returns.clone(),
            params: params.to_vec(),
            body: body.to_vec(),
        });
        Ok(())
    }

    /// The result type of a function: `None` for `void`.
    fn result_type(&self, label: Label<'_>, returns: &TypeSpec) -> Result<Option<Type>> {
        match self.scalar(label, returns)? {
            Scalar::Int(..) => Ok(Some(Type::Int)),
            Scalar::Bool => Ok(Some(Type::Bool)),
            Scalar::Void => Ok(None),
            _ => Err(label.unsupported(
                returns.at,
                "functions returning clocks or channels",
                "a function returns an int, a bool or nothing",
            )),
        }
    }

    /// The call statement `f(args)` of an inlined function: its body in a
    /// block of its own, value parameters as locals, references bound to
    /// the arguments (whose indices are evaluated where they are used),
    /// and `return` turned into structured control flow.
    fn inline_call(
        &mut self,
        label: Label<'_>,
        t: &Text,
        k: usize,
        args: &[ast::Expr],
    ) -> Result<ast::Stmt> {
        let (mut block, body) = self.inline_body(label, t, k, args)?;
        let (name, returns) = (
            self.inline[k].name.clone(),
            returns_anywhere(&self.inline[k].body),
        );
        if returns {
            let n = self.fresh_id();
            let done = format!("_{name}_done{n}");
            let result = format!("_{name}_result{n}");
            block.push(ast::Stmt::Let {
                name: result.clone(),
                value: self.zero(k)?,
            });
            block.push(ast::Stmt::Let {
                name: done.clone(),
                value: ast::Expr::Bool(false),
            });
            block.extend(structured(body, &result, &done));
        } else {
            block.extend(body);
        }
        Ok(ast::Stmt::If {
            cond: ast::Expr::Bool(true),
            then: block,
            otherwise: Vec::new(),
        })
    }

    /// A number not used before in fresh names.
    fn fresh_id(&mut self) -> usize {
        self.fresh += 1;
        self.fresh
    }

    /// The default value of the result of inlined function `k`.
    fn zero(&self, k: usize) -> Result<ast::Expr> {
        let f = &self.inline[k];
        Ok(match self.result_type(f.label, &f.returns)? {
            Some(Type::Bool) => ast::Expr::Bool(false),
            _ => ast::Expr::Int(0),
        })
    }

    /// The body of inlined function `k` called with `args`: the statements
    /// binding its value parameters (to be run first, in the block of the
    /// body) and the body with its references bound.
    fn inline_body(
        &mut self,
        label: Label<'_>,
        t: &Text,
        k: usize,
        args: &[ast::Expr],
    ) -> Result<(Vec<ast::Stmt>, Vec<ast::Stmt>)> {
        let f = self.inline[k].clone();
        self.inline_checks(label, t, k, args.len())?;
        let mut block = Vec::new();
        let mut bindings = Vec::new();
        let mut values = Vec::new();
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
                // Bound to fresh names first, so that no argument reads a
                // parameter bound before it.
                let n = self.fresh_id();
                let temp = format!("_{}_{}{n}", f.name, p.name);
                block.push(ast::Stmt::Let {
                    name: temp.clone(),
                    value,
                });
                values.push((p.name.clone(), temp));
                bindings.push((p.name.clone(), Entry::Local));
            }
        }
        for (name, temp) in values {
            block.push(ast::Stmt::Let {
                name,
                value: ast::Expr::name(temp),
            });
        }
        self.scopes.push();
        for (name, entry) in bindings {
            self.scopes.insert(&name, entry);
        }
        self.inlining.push(k);
        let body = self.stmts(f.label, &f.body);
        self.inlining.pop();
        self.scopes.pop();
        Ok((block, body?))
    }

    /// Recursion and arity of a call of inlined function `k`.
    fn inline_checks(&self, label: Label<'_>, t: &Text, k: usize, found: usize) -> Result<()> {
        let f = &self.inline[k];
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
        if found != f.params.len() {
            return Err(label.model(
                t.at,
                ModelError::WrongArity {
                    at: label.what.into(),
                    name: f.name.clone(),
                    expected: f.params.len(),
                    found,
                },
            ));
        }
        Ok(())
    }

    /// `target = f(args)` for inlined function `f` (number `k`): the body
    /// run in a block of its own with `return e` storing `e` in a fresh
    /// local, then the assignment of that local.
    fn inline_value_call(
        &mut self,
        label: Label<'_>,
        t: &Text,
        k: usize,
        args: &[ast::Expr],
        target: &ast::Expr,
        op: ast::AssignOp,
    ) -> Result<Vec<ast::Stmt>> {
        let f = &self.inline[k];
        if self.result_type(f.label, &f.returns)?.is_none() {
            return Err(label.model(
                t.at,
                ModelError::TypeMismatch {
                    at: label.what.into(),
                    expected: "a function returning a value".into(),
                    found: "a function without result".into(),
                    expr: ast::Expr::Call(f.name.clone(), args.to_vec()).to_string(),
                },
            ));
        }
        let name = f.name.clone();
        let n = self.fresh_id();
        let result = format!("_{name}_result{n}");
        let done = format!("_{name}_done{n}");
        let zero = self.zero(k)?;
        let (mut block, body) = self.inline_body(label, t, k, args)?;
        block.push(ast::Stmt::Let {
            name: done.clone(),
            value: ast::Expr::Bool(false),
        });
        block.extend(structured(body, &result, &done));
        let assign = ast::Stmt::Assign {
            target: target.clone(),
            op,
            value: ast::Expr::name(&result),
        };
        self.scopes.push();
        self.scopes.insert(&result, Entry::Local);
        let assign = self
            .flatten_stmt(label, t, &assign)
            .and_then(|a| self.check_stmt(label, t, &a).map(|()| a));
        self.scopes.pop();
        let assign = assign?;
        Ok(vec![
            ast::Stmt::Let {
                name: result,
                value: zero,
            },
            ast::Stmt::If {
                cond: ast::Expr::Bool(true),
                then: block,
                otherwise: Vec::new(),
            },
            assign,
        ])
    }

    /// Parses and lowers an expression like [`expr`](Self::expr), with each
    /// call of a function with reference parameters replaced by a call of
    /// a function made for it (see [`specialized_call`](Self::specialized_call)).
    pub(super) fn expr_calls(&mut self, label: Label<'_>, t: &Text) -> Result<ast::Expr> {
        self.precheck(label, t)?;
        self.no_increments(label, t)?;
        let mut e = self.parse_expanded(label, t)?;
        self.specialize_calls(label, t, &mut e)?;
        let e = self.flatten(label, t, &e)?;
        self.check_expr(label, t, &e)?;
        Ok(e)
    }

    /// Replaces, innermost first, each call in `e` of a function with
    /// reference parameters by a call of a function made for it.
    fn specialize_calls(&mut self, label: Label<'_>, t: &Text, e: &mut ast::Expr) -> Result<()> {
        match e {
            ast::Expr::Int(_) | ast::Expr::Bool(_) | ast::Expr::Name(_) => Ok(()),
            ast::Expr::Index(a, b) | ast::Expr::Binary(_, a, b) => {
                self.specialize_calls(label, t, a)?;
                self.specialize_calls(label, t, b)
            }
            ast::Expr::Unary(_, a) => self.specialize_calls(label, t, a),
            ast::Expr::Cond(c, a, b) => {
                self.specialize_calls(label, t, c)?;
                self.specialize_calls(label, t, a)?;
                self.specialize_calls(label, t, b)
            }
            ast::Expr::Quantified { range, body, .. } => {
                if let ast::QuantRange::Bounds(lo, hi) = range {
                    self.specialize_calls(label, t, lo)?;
                    self.specialize_calls(label, t, hi)?;
                }
                self.specialize_calls(label, t, body)
            }
            ast::Expr::Call(name, args) => {
                for a in args.iter_mut() {
                    self.specialize_calls(label, t, a)?;
                }
                if let Some(Entry::Inline(k)) = self.scopes.get(name) {
                    let k = *k;
                    *e = self.specialized_call(label, t, k, args)?;
                }
                Ok(())
            }
        }
    }

    /// A call of inlined function `k` inside an expression, as a call of
    /// a function made for it: the references bound to the arguments, each
    /// computed index of an argument (`q[i]` for `T &q`) passed as an extra
    /// parameter, so that it is evaluated once, at the call, as UPPAAL
    /// binds a reference. The function must not assign anything but its
    /// locals: UPPAAL's expressions have no side effects.
    fn specialized_call(
        &mut self,
        label: Label<'_>,
        t: &Text,
        k: usize,
        args: &[ast::Expr],
    ) -> Result<ast::Expr> {
        let f = self.inline[k].clone();
        self.inline_checks(label, t, k, args.len())?;
        let Some(ret) = self.result_type(f.label, &f.returns)? else {
            return Err(label.model(
                t.at,
                ModelError::TypeMismatch {
                    at: label.what.into(),
                    expected: "a function returning a value".into(),
                    found: "a function without result".into(),
                    expr: ast::Expr::Call(f.name.clone(), args.to_vec()).to_string(),
                },
            ));
        };
        let n = self.fresh_id();
        let name = format!("{}#{n}", f.name);
        let mut spec = FunctionSpec::new(&name).returns(ret);
        let mut call_args = Vec::new();
        for (p, a) in f.params.iter().zip(args) {
            if !p.reference {
                let ty = match self.param_type(f.label, p)? {
                    Scalar::Bool => Type::Bool,
                    _ => Type::Int,
                };
                spec = spec.param(&p.name, ty);
                call_args.push(a.clone());
            }
        }
        // The indices of the reference arguments, passed as `_ref0`, ….
        let mut indices = Vec::new();
        let bound: Vec<ast::Expr> = f
            .params
            .iter()
            .zip(args)
            .filter(|(p, _)| p.reference)
            .map(|(_, a)| self.parametrize(a, &mut indices))
            .collect();
        self.scopes.push();
        for j in 0..indices.len() {
            self.scopes.insert(&format!("_ref{j}"), Entry::Local);
        }
        let depth = self.scopes.depth();
        let body = self.specialized_body(label, t, k, &bound, depth);
        self.scopes.pop();
        let body = body?;
        if let Some(var) = writes_outside(&body, &f.params) {
            return Err(label.unsupported(
                t.at,
                &format!(
                    "a call of `{}`, which assigns `{var}`, inside an expression",
                    f.name
                ),
                "UPPAAL's expressions have no side effects; a function that assigns                  state is called as a statement or as `x = f(..)`",
            ));
        }
        for j in 0..indices.len() {
            spec = spec.param(&format!("_ref{j}"), Type::Int);
        }
        call_args.extend(indices);
        self.scopes.insert_at(self.decl_depth, &name, Entry::Name);
        self.specialized.push(spec.body(body));
        Ok(ast::Expr::Call(name, call_args))
    }

    /// The body of inlined function `k` with its references bound to
    /// `bound` (read in the first `depth` frames) and its value
    /// parameters as locals.
    fn specialized_body(
        &mut self,
        label: Label<'_>,
        t: &Text,
        k: usize,
        bound: &[ast::Expr],
        depth: usize,
    ) -> Result<Vec<ast::Stmt>> {
        let f = self.inline[k].clone();
        let mut targets = Vec::new();
        for a in bound {
            targets.push(self.reference_in_call(label, t, a)?);
        }
        self.scopes.push();
        let mut targets = targets.into_iter();
        for p in &f.params {
            let entry = match p.reference {
                true => Entry::Alias {
                    target: targets.next().unwrap_or(ast::Expr::Int(0)),
                    depth,
                },
                false => Entry::Local,
            };
            self.scopes.insert(&p.name, entry);
        }
        self.inlining.push(k);
        let body = self.stmts(f.label, &f.body);
        self.inlining.pop();
        self.scopes.pop();
        body
    }

    /// `a` with each index that is not constant replaced by `_ref{j}`,
    /// the index pushed on `indices` (fields are kept).
    fn parametrize(&self, a: &ast::Expr, indices: &mut Vec<ast::Expr>) -> ast::Expr {
        match a {
            ast::Expr::Index(base, i) => {
                let base = self.parametrize(base, indices);
                let constant = super::shape::field_of(i).is_some()
                    || first_variable(i, &self.scopes).is_none();
                let i = match constant {
                    true => (**i).clone(),
                    false => {
                        let name = format!("_ref{}", indices.len());
                        indices.push((**i).clone());
                        ast::Expr::name(name)
                    }
                };
                ast::Expr::Index(Box::new(base), Box::new(i))
            }
            other => other.clone(),
        }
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
                let cond = self.expr_calls(label, cond)?;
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
                let cond = self.expr_calls(label, cond)?;
                let body = self.scoped(label, body)?;
                out.push(ast::Stmt::While {
                    cond,
                    body,
                    do_while: *do_while,
                });
            }
            CStmt::Return { value } => {
                let v = match value {
                    Some(t) => Some(self.expr_calls(label, t)?),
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
                            self.expr_calls(label, t)?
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
        let c = self.expr_calls(label, cond);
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

/// The most nested calls a constant's value is computed through.
const MAX_CONSTANT_CALLS: usize = 64;

/// The locals of a function run when the file is read (see
/// [`Importer::call_value`]), innermost last, and the calls around it.
#[derive(Default)]
struct Frame {
    locals: Vec<(String, i64)>,
    depth: usize,
}

impl Frame {
    fn get(&self, name: &str) -> Option<i64> {
        self.locals
            .iter()
            .rev()
            .find(|(n, _)| n == name)
            .map(|(_, v)| *v)
    }
    fn set(&mut self, name: &str, v: i64) {
        if let Some(slot) = self.locals.iter_mut().rev().find(|(n, _)| n == name) {
            slot.1 = v;
        }
    }
}

/// How statements run when the file is read end.
enum Flow {
    /// They end; the next statement runs.
    Next,
    /// A `return`, with its value.
    Return(Option<i64>),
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

/// The value of an integer declared without an initialiser: 0, or the
/// bound of its range nearest 0 when 0 is outside it (`int[1,N] i;` starts
/// at 1), as UPPAAL starts such variables.
pub(super) fn default_int(lo: &ast::Expr, hi: &ast::Expr) -> ast::Expr {
    use ast::{BinOp, Expr};
    match (lo, hi) {
        (Expr::Int(lo), Expr::Int(hi)) => Expr::Int(0i64.clamp(*lo, (*hi).max(*lo))),
        _ => Expr::Cond(
            Box::new(lo.clone().binary(BinOp::Gt, Expr::Int(0))),
            Box::new(lo.clone()),
            Box::new(Expr::Cond(
                Box::new(hi.clone().binary(BinOp::Lt, Expr::Int(0))),
                Box::new(hi.clone()),
                Box::new(Expr::Int(0)),
            )),
        ),
    }
}

/// `body`, a function's body, with each `return e` storing `e` in the local
/// `result` and setting the local `done`, and every statement after one
/// that may return run only while `done` is false, so that the body ends
/// where C's `return` leaves it. Loops that may return test `done` too.
fn structured(body: Vec<ast::Stmt>, result: &str, done: &str) -> Vec<ast::Stmt> {
    let not_done = || ast::Expr::Unary(ast::UnOp::Not, Box::new(ast::Expr::name(done)));
    let mut out = Vec::new();
    let mut rest = body.into_iter();
    while let Some(s) = rest.next() {
        let may_return = has_return(std::slice::from_ref(&s));
        match s {
            ast::Stmt::Return(value) => {
                if let Some(v) = value {
                    out.push(ast::Stmt::Assign {
                        target: ast::Expr::name(result),
                        op: ast::AssignOp::Set,
                        value: v,
                    });
                }
                out.push(ast::Stmt::Assign {
                    target: ast::Expr::name(done),
                    op: ast::AssignOp::Set,
                    value: ast::Expr::Bool(true),
                });
                // What follows a `return` never runs.
                return out;
            }
            ast::Stmt::If {
                cond,
                then,
                otherwise,
            } => out.push(ast::Stmt::If {
                cond,
                then: structured(then, result, done),
                otherwise: structured(otherwise, result, done),
            }),
            ast::Stmt::While {
                cond,
                body,
                do_while,
            } if may_return => out.push(ast::Stmt::While {
                cond: not_done().binary(ast::BinOp::And, cond),
                body: structured(body, result, done),
                do_while,
            }),
            ast::Stmt::For { name, lo, hi, body } if may_return => out.push(ast::Stmt::For {
                name,
                lo,
                hi,
                body: vec![ast::Stmt::If {
                    cond: not_done(),
                    then: structured(body, result, done),
                    otherwise: Vec::new(),
                }],
            }),
            other => out.push(other),
        }
        if may_return {
            let rest: Vec<ast::Stmt> = rest.collect();
            if !rest.is_empty() {
                out.push(ast::Stmt::If {
                    cond: not_done(),
                    then: structured(rest, result, done),
                    otherwise: Vec::new(),
                });
            }
            break;
        }
    }
    out
}

/// Whether lowered statements have a `return` anywhere.
fn has_return(stmts: &[ast::Stmt]) -> bool {
    stmts.iter().any(|s| match s {
        ast::Stmt::Return(_) => true,
        ast::Stmt::If {
            then, otherwise, ..
        } => has_return(then) || has_return(otherwise),
        ast::Stmt::For { body, .. } | ast::Stmt::While { body, .. } => has_return(body),
        _ => false,
    })
}

/// The first name a lowered function body assigns that is neither one of
/// its value parameters nor a local it declares.
fn writes_outside(body: &[ast::Stmt], params: &[Param]) -> Option<String> {
    let mut locals: Vec<String> = params
        .iter()
        .filter(|p| !p.reference)
        .map(|p| p.name.clone())
        .collect();
    writes_outside_in(body, &mut locals)
}

fn writes_outside_in(body: &[ast::Stmt], locals: &mut Vec<String>) -> Option<String> {
    let mark = locals.len();
    let mut found = None;
    for s in body {
        found = match s {
            ast::Stmt::Let { name, .. } => {
                locals.push(name.clone());
                None
            }
            ast::Stmt::Assign { target, .. } => {
                let mut root = target;
                while let ast::Expr::Index(a, _) = root {
                    root = a;
                }
                match root {
                    ast::Expr::Name(p) if p.process.is_none() && locals.contains(&p.name) => None,
                    other => Some(other.to_string()),
                }
            }
            ast::Stmt::If {
                then, otherwise, ..
            } => writes_outside_in(then, locals).or_else(|| writes_outside_in(otherwise, locals)),
            ast::Stmt::For { name, body, .. } => {
                locals.push(name.clone());
                let r = writes_outside_in(body, locals);
                locals.pop();
                r
            }
            ast::Stmt::While { body, .. } => writes_outside_in(body, locals),
            _ => None,
        };
        if found.is_some() {
            break;
        }
    }
    locals.truncate(mark);
    found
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

/// The start of the lvalue (`a[i].f`, `x`, `m[1][j]`) that ends at offset
/// `end` of `code`.
fn lvalue_before(code: &str, end: usize) -> usize {
    let b = code.as_bytes();
    let is_word = |c: u8| c.is_ascii_alphanumeric() || c == b'_';
    let mut i = end;
    loop {
        match i.checked_sub(1).map(|k| b[k]) {
            Some(b']') => {
                let mut depth = 0i32;
                while i > 0 {
                    i -= 1;
                    match b[i] {
                        b']' => depth += 1,
                        b'[' => depth -= 1,
                        _ => {}
                    }
                    if depth == 0 {
                        break;
                    }
                }
            }
            Some(c) if is_word(c) => {
                while i > 0 && is_word(b[i - 1]) {
                    i -= 1;
                }
                let before = code[..i].trim_end();
                match before.ends_with('.') {
                    true => i = before.len() - 1,
                    false => return i,
                }
                while i > 0 && b[i - 1] == b' ' {
                    i -= 1;
                }
            }
            _ => return i,
        }
    }
}

/// The end of the lvalue that starts at offset `start` of `code` (after
/// blanks).
fn lvalue_after(code: &str, start: usize) -> usize {
    let b = code.as_bytes();
    let is_word = |c: u8| c.is_ascii_alphanumeric() || c == b'_';
    let skip_blanks = |mut i: usize| {
        while i < b.len() && b[i].is_ascii_whitespace() {
            i += 1;
        }
        i
    };
    let mut i = skip_blanks(start);
    while i < b.len() && is_word(b[i]) {
        i += 1;
    }
    loop {
        let next = skip_blanks(i);
        match b.get(next) {
            Some(b'[') => {
                let mut depth = 0i32;
                i = next;
                while i < b.len() {
                    match b[i] {
                        b'[' => depth += 1,
                        b']' => depth -= 1,
                        _ => {}
                    }
                    i += 1;
                    if depth == 0 {
                        break;
                    }
                }
            }
            Some(b'.') => {
                i = skip_blanks(next + 1);
                while i < b.len() && is_word(b[i]) {
                    i += 1;
                }
            }
            _ => return i,
        }
    }
}
