//! Field and element paths in queries: `A[] P.s.f < 3`, `E<> q[1].len == 2`,
//! `m[1][2] > 0`. A query is read like a label (field accesses as indices,
//! see `shape`), its accesses to flattened variables (global, or local to
//! the process named before them) replaced by the model variables they
//! read, and it is stored so: `P.s.f`, `q.len[1]`, `m[6]`. The query
//! resolver reads a dotted name with no process of its first part as a
//! global of that name (`q.len`).

use super::shape::{chain, fields_as_indices_keeping};
use super::{Entry, Importer, Label, Result};
use crate::format::uppaal::declarations::Text;
use crate::syntax::ast;

impl<'d, 'i> Importer<'d, 'i> {
    /// `text` with field accesses written as indices, except the dot after
    /// a process qualifier (`P.s`, `P(1).s`).
    pub(super) fn query_fields_as_indices(&self, text: &str) -> String {
        let keep = |before: &str| {
            let before = before.trim_end();
            if before.ends_with(')') {
                return true;
            }
            let word_len = before
                .bytes()
                .rev()
                .take_while(|c| c.is_ascii_alphanumeric() || *c == b'_')
                .count();
            if word_len == 0 {
                return false;
            }
            let (rest, word) = before.split_at(before.len() - word_len);
            // A member after a qualifier (`P.s` before `.f`) is a field.
            if rest.ends_with('.') {
                return false;
            }
            !matches!(self.scopes.get(word), Some(Entry::Compound(_)))
        };
        fields_as_indices_keeping(text, &keep)
    }

    /// Replaces in every atom of `q` the accesses to flattened variables by
    /// the model variables they read.
    pub(super) fn flatten_query(&mut self, label: &Label<'_>, q: &mut ast::Query) -> Result<()> {
        use ast::Query as Q;
        match q {
            Q::Atom(e) => {
                let t = Text {
                    text: label.text.to_string(),
                    at: 0,
                };
                let local = self.flatten_process_accesses(label, &t, e)?;
                *e = self.flatten(*label, &t, &local)?;
                Ok(())
            }
            Q::Deadlock => Ok(()),
            Q::Not(a) | Q::Ex(a) | Q::Ax(a) | Q::Ef(a) | Q::Af(a) | Q::Eg(a) | Q::Ag(a) => {
                self.flatten_query(label, a)
            }
            Q::And(a, b)
            | Q::Or(a, b)
            | Q::Imply(a, b)
            | Q::Eu(a, b)
            | Q::Au(a, b)
            | Q::LeadsTo(a, b) => {
                self.flatten_query(label, a)?;
                self.flatten_query(label, b)
            }
        }
    }

    /// `e` with each access to a flattened local of a process (`P.s.f`,
    /// `P.q[1].len`) replaced by the process's model variable.
    fn flatten_process_accesses(
        &mut self,
        label: &Label<'_>,
        t: &Text,
        e: &ast::Expr,
    ) -> Result<ast::Expr> {
        use ast::Expr as E;
        if let Some(found) = self.process_access(e) {
            return self.flatten_in_process(label, t, e, found);
        }
        let mut f = |e: &ast::Expr| self.flatten_process_accesses(label, t, e).map(Box::new);
        Ok(match e {
            E::Index(a, i) => E::Index(f(a)?, f(i)?),
            E::Unary(op, a) => E::Unary(*op, f(a)?),
            E::Binary(op, a, b) => E::Binary(*op, f(a)?, f(b)?),
            E::Cond(c, a, b) => E::Cond(f(c)?, f(a)?, f(b)?),
            E::Call(name, args) => E::Call(
                name.clone(),
                args.iter()
                    .map(|a| self.flatten_process_accesses(label, t, a))
                    .collect::<Result<_>>()?,
            ),
            E::Quantified {
                quantifier,
                var,
                range,
                body,
            } => E::Quantified {
                quantifier: *quantifier,
                var: var.clone(),
                range: range.clone(),
                body: f(body)?,
            },
            other => other.clone(),
        })
    }

    /// If `e` is an access whose head names a flattened local of the
    /// process before it: the process and the template's flattened locals.
    fn process_access(&self, e: &ast::Expr) -> Option<(ast::ProcRef, String)> {
        let mut head = e;
        while let ast::Expr::Index(a, _) = head {
            head = a;
        }
        let ast::Expr::Name(p) = head else {
            return None;
        };
        let process = p.process.as_ref()?;
        let template = self
            .lines
            .aliases
            .get(&process.name)
            .or_else(|| self.lines.derived.get(&process.name))
            .unwrap_or(&process.name);
        let shapes = self.template_shapes.get(template)?;
        shapes
            .iter()
            .any(|(n, _)| *n == p.name)
            .then(|| (process.clone(), template.clone()))
    }

    /// Flattens the access `e` to a local of `process` (of `template`) as
    /// the template's own labels are: in a scope holding its flattened
    /// locals; the variables it yields are then qualified by the process.
    fn flatten_in_process(
        &mut self,
        label: &Label<'_>,
        t: &Text,
        e: &ast::Expr,
        (process, template): (ast::ProcRef, String),
    ) -> Result<ast::Expr> {
        let Some((head, _)) = chain(&unqualified(e)).map(|(h, s)| (h.to_string(), s.len())) else {
            return Ok(e.clone());
        };
        let shapes = self
            .template_shapes
            .get(&template)
            .cloned()
            .unwrap_or_default();
        self.scopes.push();
        for (name, shape) in shapes {
            self.scopes.insert(&name, Entry::Compound(shape));
        }
        let flat = self.flatten(*label, t, &unqualified(e));
        self.scopes.pop();
        Ok(qualify(&flat?, &head, &process))
    }
}

/// `e` with the process qualifier of its head removed.
fn unqualified(e: &ast::Expr) -> ast::Expr {
    match e {
        ast::Expr::Index(a, i) => ast::Expr::Index(Box::new(unqualified(a)), i.clone()),
        ast::Expr::Name(p) => ast::Expr::name(p.name.clone()),
        other => other.clone(),
    }
}

/// `e` with the names of the flattened variable `head` (`head`, `head.f`,
/// `head[..]`) qualified by `process`.
fn qualify(e: &ast::Expr, head: &str, process: &ast::ProcRef) -> ast::Expr {
    use ast::Expr as E;
    let q = |x: &ast::Expr| Box::new(qualify(x, head, process));
    match e {
        E::Name(p) if p.process.is_none() && is_part_of(&p.name, head) => E::Name(ast::Path {
            process: Some(process.clone()),
            name: p.name.clone(),
        }),
        E::Index(a, b) => E::Index(q(a), q(b)),
        E::Binary(op, a, b) => E::Binary(*op, q(a), q(b)),
        E::Unary(op, a) => E::Unary(*op, q(a)),
        E::Cond(c, a, b) => E::Cond(q(c), q(a), q(b)),
        other => other.clone(),
    }
}

/// Whether the model name `name` is `head` or one of its parts.
fn is_part_of(name: &str, head: &str) -> bool {
    name.strip_prefix(head)
        .is_some_and(|rest| rest.is_empty() || rest.starts_with('.') || rest.starts_with('['))
}
