//! Printing cases: expressions, statements and queries in the text syntax
//! (fully parenthesised, so precedence never matters), and networks as Rust
//! code calling the builder.

use super::{Case, DeclDesc, NetDesc};
use crate::model::{ChannelKind, Direction, LocationKind, Type};
use crate::syntax::ast::{AssignOp, Expr, Query, Stmt, UnOp};
use std::fmt::{self, Write};

/// An expression in the text syntax, fully parenthesised.
pub fn expr_text(e: &Expr) -> String {
    let mut s = String::new();
    write_expr(&mut s, e);
    s
}

fn write_expr(out: &mut String, e: &Expr) {
    match e {
        Expr::Int(v) if *v < 0 => {
            let _ = write!(out, "({v})");
        }
        Expr::Int(v) => {
            let _ = write!(out, "{v}");
        }
        Expr::Bool(b) => {
            let _ = write!(out, "{b}");
        }
        Expr::Name(p) => {
            let _ = write!(out, "{p}");
        }
        Expr::Index(base, index) => {
            write_expr(out, base);
            out.push('[');
            write_expr(out, index);
            out.push(']');
        }
        Expr::Call(name, args) => {
            out.push_str(name);
            out.push('(');
            for (i, a) in args.iter().enumerate() {
                if i > 0 {
                    out.push_str(", ");
                }
                write_expr(out, a);
            }
            out.push(')');
        }
        Expr::Unary(op, a) => {
            out.push_str(match op {
                UnOp::Neg => "(-",
                UnOp::Not => "(!",
                UnOp::BitNot => "(~",
            });
            write_expr(out, a);
            out.push(')');
        }
        Expr::Binary(op, a, b) => {
            out.push('(');
            write_expr(out, a);
            let _ = write!(out, " {} ", op.symbol());
            write_expr(out, b);
            out.push(')');
        }
        Expr::Cond(c, a, b) => {
            out.push('(');
            write_expr(out, c);
            out.push_str(" ? ");
            write_expr(out, a);
            out.push_str(" : ");
            write_expr(out, b);
            out.push(')');
        }
        // Not generated; printed in the text syntax.
        Expr::Quantified { .. } => {
            let _ = write!(out, "({e})");
        }
    }
}

/// Statements in the text syntax (Rust-like), on one line.
pub fn stmts_text(stmts: &[Stmt]) -> String {
    let mut s = String::new();
    write_stmts(&mut s, stmts);
    s
}

fn write_stmts(out: &mut String, stmts: &[Stmt]) {
    for (i, s) in stmts.iter().enumerate() {
        if i > 0 {
            out.push(' ');
        }
        write_stmt(out, s);
    }
}

fn write_block(out: &mut String, stmts: &[Stmt]) {
    out.push_str("{ ");
    write_stmts(out, stmts);
    if !stmts.is_empty() {
        out.push(' ');
    }
    out.push('}');
}

fn write_stmt(out: &mut String, s: &Stmt) {
    match s {
        Stmt::Assign { target, op, value } => {
            write_expr(out, target);
            let sym = match op {
                AssignOp::Set => "=",
                AssignOp::Add => "+=",
                AssignOp::Sub => "-=",
                AssignOp::Mul => "*=",
                AssignOp::Div => "/=",
                AssignOp::Rem => "%=",
            };
            let _ = write!(out, " {sym} ");
            write_expr(out, value);
            out.push(';');
        }
        Stmt::If {
            cond,
            then,
            otherwise,
        } => {
            out.push_str("if ");
            write_expr(out, cond);
            out.push(' ');
            write_block(out, then);
            if !otherwise.is_empty() {
                out.push_str(" else ");
                write_block(out, otherwise);
            }
        }
        Stmt::Let { name, value } => {
            let _ = write!(out, "let {name} = ");
            write_expr(out, value);
            out.push(';');
        }
        Stmt::For { name, lo, hi, body } => {
            let _ = write!(out, "for {name} in ");
            write_expr(out, lo);
            out.push_str("..=");
            write_expr(out, hi);
            out.push(' ');
            write_block(out, body);
        }
        Stmt::While {
            cond,
            body,
            do_while: false,
        } => {
            out.push_str("while ");
            write_expr(out, cond);
            out.push(' ');
            write_block(out, body);
        }
        Stmt::While {
            cond,
            body,
            do_while: true,
        } => {
            out.push_str("do ");
            write_block(out, body);
            out.push_str(" while ");
            write_expr(out, cond);
            out.push(';');
        }
        Stmt::Call(name, args) => {
            write_expr(out, &Expr::Call(name.clone(), args.clone()));
            out.push(';');
        }
        Stmt::Return(None) => out.push_str("return;"),
        Stmt::Return(Some(e)) => {
            out.push_str("return ");
            write_expr(out, e);
            out.push(';');
        }
    }
}

/// A query in UPPAAL's spelling (`A[]`, `E<>`, `-->`, …) with CTL's for
/// the rest (`EX`, `AX`, `E[p U q]`), every operand parenthesised.
pub fn query_text(q: &Query) -> String {
    let mut s = String::new();
    write_query(&mut s, q);
    s
}

fn write_query(out: &mut String, q: &Query) {
    let un = |out: &mut String, op: &str, a: &Query| {
        out.push_str(op);
        out.push_str(" (");
        write_query(out, a);
        out.push(')');
    };
    match q {
        Query::Atom(e) => write_expr(out, e),
        Query::Deadlock => out.push_str("deadlock"),
        Query::Not(a) => un(out, "not", a),
        Query::Ex(a) => un(out, "EX", a),
        Query::Ax(a) => un(out, "AX", a),
        Query::Ef(a) => un(out, "E<>", a),
        Query::Af(a) => un(out, "A<>", a),
        Query::Eg(a) => un(out, "E[]", a),
        Query::Ag(a) => un(out, "A[]", a),
        Query::And(a, b) | Query::Or(a, b) | Query::Imply(a, b) | Query::LeadsTo(a, b) => {
            let op = match q {
                Query::And(..) => "and",
                Query::Or(..) => "or",
                Query::Imply(..) => "imply",
                _ => "-->",
            };
            out.push('(');
            write_query(out, a);
            let _ = write!(out, ") {op} (");
            write_query(out, b);
            out.push(')');
        }
        Query::Eu(a, b) | Query::Au(a, b) => {
            out.push_str(if matches!(q, Query::Eu(..)) {
                "E[("
            } else {
                "A[("
            });
            write_query(out, a);
            out.push_str(") U (");
            write_query(out, b);
            out.push_str(")]");
        }
    }
}

fn kind_text(k: ChannelKind) -> &'static str {
    if k.rendezvous {
        return "ChannelKind::RENDEZVOUS";
    }
    match (k.broadcast, k.urgent) {
        (false, false) => "ChannelKind::BINARY",
        (true, false) => "ChannelKind::BROADCAST",
        (false, true) => "ChannelKind::URGENT",
        (true, true) => "ChannelKind::URGENT_BROADCAST",
    }
}

fn type_text(t: Type) -> &'static str {
    match t {
        Type::Int => "Type::Int",
        Type::Bool => "Type::Bool",
    }
}

/// One declaration as a builder call on `on` (`b` or `t`).
fn write_decl(out: &mut String, on: &str, d: &DeclDesc) {
    let _ = match d {
        DeclDesc::Const { name, value } => writeln!(out, "{on}.constant({name:?}, {value});"),
        DeclDesc::Param { name, lo, hi } => {
            writeln!(out, "{on}.parameter({name:?}, {lo}, {hi});")
        }
        DeclDesc::Int { name, lo, hi, init } => {
            writeln!(out, "{on}.int({name:?}, {lo}, {hi}, {init});")
        }
        DeclDesc::Bool { name, init } => writeln!(out, "{on}.boolean({name:?}, {init});"),
        DeclDesc::IntArray { name, lo, hi, init } => writeln!(
            out,
            "{on}.int_array({name:?}, {lo}, {hi}, {}, {init:?});",
            init.len()
        ),
        DeclDesc::Clock { name } => writeln!(out, "{on}.clock({name:?});"),
        DeclDesc::Table { name, values } => writeln!(out, "{on}.table({name:?}, {values:?});"),
        DeclDesc::Channel { name, kind } => {
            writeln!(out, "{on}.channel({name:?}, {});", kind_text(*kind))
        }
        DeclDesc::ChannelArray { name, kind, len } => writeln!(
            out,
            "{on}.channel_array({name:?}, {}, {len});",
            kind_text(*kind)
        ),
        DeclDesc::Function {
            name,
            params,
            returns,
            body,
        } => {
            let mut s = format!("FunctionSpec::new({name:?})");
            for (p, t) in params {
                let _ = write!(s, ".param({p:?}, {})", type_text(*t));
            }
            if let Some(t) = returns {
                let _ = write!(s, ".returns({})", type_text(*t));
            }
            let _ = write!(s, ".body({:?})", stmts_text(body));
            writeln!(out, "{on}.function({s});")
        }
    };
}

impl fmt::Display for NetDesc {
    /// Rust code building the network with the builder (expressions as
    /// text), ending in `let net = b.build()?;`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let mut out = String::new();
        out.push_str("let mut b = NetworkBuilder::new();\n");
        for d in &self.decls {
            write_decl(&mut out, "b", d);
        }
        for t in &self.templates {
            let _ = writeln!(out, "let t = b.template({:?});", t.name);
            for (p, lo, hi) in &t.params {
                let _ = writeln!(out, "t.param({p:?}, {lo}, {hi});");
            }
            for d in &t.decls {
                write_decl(&mut out, "t", d);
            }
            for (i, l) in t.locations.iter().enumerate() {
                let _ = write!(out, "t.location({:?})", l.name);
                if i == 0 {
                    out.push_str(".initial()");
                } else if l.also_initial {
                    out.push_str(".also_initial()");
                }
                match l.kind {
                    LocationKind::Normal => {}
                    LocationKind::Urgent => out.push_str(".urgent()"),
                    LocationKind::Committed => out.push_str(".committed()"),
                }
                if let Some(inv) = &l.invariant {
                    let _ = write!(out, ".invariant({:?})", expr_text(inv));
                }
                for c in &l.stopped {
                    let _ = write!(out, ".stop({c:?})");
                }
                out.push_str(";\n");
            }
            for e in &t.edges {
                let _ = write!(out, "t.edge({:?}, {:?})", e.source, e.target);
                for (s, lo, hi) in &e.selects {
                    let _ = write!(out, ".select({s:?}, {lo}, {hi})");
                }
                if let Some(g) = &e.guard {
                    let _ = write!(out, ".guard({:?})", expr_text(g));
                }
                if let Some((c, d)) = &e.sync {
                    let mark = match d {
                        Direction::Send => '!',
                        Direction::Receive => '?',
                    };
                    let _ = write!(out, ".sync({:?})", format!("{}{mark}", expr_text(c)));
                }
                if !e.update.is_empty() {
                    let _ = write!(out, ".update({:?})", stmts_text(&e.update));
                }
                out.push_str(";\n");
            }
        }
        for i in &self.system {
            let _ = writeln!(out, "b.instance({:?}, {:?});", i.template, i.args);
        }
        for (method, groups) in [
            ("channel_priorities", &self.channel_priorities),
            ("process_priorities", &self.process_priorities),
        ] {
            if !groups.is_empty() {
                let gs: Vec<String> = groups.iter().map(|g| format!("&{g:?}")).collect();
                let _ = writeln!(out, "b.{method}(&[{}]);", gs.join(", "));
            }
        }
        out.push_str("let net = b.build()?;\n");
        f.write_str(&out)
    }
}

impl fmt::Display for Case {
    /// A regression test ready to paste into `symbolic/tests/differential.rs`
    /// (whose `check_regression` asks every engine about it): the seed, the
    /// network as builder code, the queries as text.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(f, "// clocksmith test case, seed {}", self.seed)?;
        writeln!(f, "#[test]")?;
        writeln!(
            f,
            "fn regression_seed_{}() -> Result<(), Box<dyn std::error::Error>> {{",
            self.seed
        )?;
        let net = self.net.to_string();
        let used: Vec<&str> = ["ChannelKind", "FunctionSpec", "NetworkBuilder", "Type::"]
            .into_iter()
            .filter(|name| net.contains(name))
            .map(|name| name.trim_end_matches("::"))
            .collect();
        writeln!(
            f,
            "    use clocksmith_symbolic::model::{{{}}};",
            used.join(", ")
        )?;
        for line in net.lines() {
            writeln!(f, "    {line}")?;
        }
        writeln!(f, "    let queries = [")?;
        for q in &self.queries {
            writeln!(f, "        {:?},", query_text(q))?;
        }
        writeln!(f, "    ];")?;
        writeln!(f, "    check_regression(&net, &queries)")?;
        writeln!(f, "}}")
    }
}
