//! Printing trees as text with as few parentheses as the grammar needs, so
//! that parsing what is printed gives back the same tree.
//!
//! Each subtree is printed knowing the level an operand in its position
//! must have (`req`), and the level of the operator that follows it in the
//! text (`next`, 0 if none). An infix node needs parentheses when its level
//! is below `req`. A prefix node is different: its operand extends over
//! every following operator that binds tighter than it (see
//! [`prec`](super::prec)), so it needs parentheses exactly when `next` does.
//! Literals fold their sign (`-3` is `Int(-3)`), so a negated non-negative
//! literal prints as `-(3)` and a negative literal counts as a prefix node.

use std::fmt::{self, Display, Formatter};

use super::ast::{AssignOp, BinOp, Expr, QuantRange, Query, Question, Stmt, UnOp, ValueQuery};
use super::prec::{self, Assoc};

type Out<'a, 'b> = &'a mut Formatter<'b>;

/// Prints expressions; `words` selects the query spelling of `not`, `and`
/// and `or`.
struct Printer {
    words: bool,
}

impl Printer {
    fn expr(&self, e: &Expr, req: u8, next: u8, out: Out<'_, '_>) -> fmt::Result {
        match e {
            Expr::Int(n) if *n < 0 => parens(next > prec::UNARY, out, |out| write!(out, "{n}")),
            Expr::Int(n) => write!(out, "{n}"),
            Expr::Bool(b) => write!(out, "{b}"),
            Expr::Name(path) => write!(out, "{path}"),
            Expr::Call(f, args) => self.call(f, args, out),
            Expr::Index(base, index) => {
                self.expr(base, prec::POSTFIX, prec::POSTFIX, out)?;
                out.write_str("[")?;
                self.expr(index, 0, 0, out)?;
                out.write_str("]")
            }
            Expr::Unary(UnOp::Neg, x) => prefix(prec::UNARY, next, out, |out, next| {
                out.write_str("-")?;
                match **x {
                    Expr::Int(n) if n >= 0 => write!(out, "({n})"),
                    // `- -x`, not `--x`, which reads as a decrement.
                    Expr::Int(_) | Expr::Unary(UnOp::Neg, _) => {
                        out.write_str(" ")?;
                        self.expr(x, prec::UNARY + 1, next, out)
                    }
                    _ => self.expr(x, prec::UNARY + 1, next, out),
                }
            }),
            Expr::Unary(UnOp::BitNot, x) => prefix(prec::UNARY, next, out, |out, next| {
                out.write_str("~")?;
                self.expr(x, prec::UNARY + 1, next, out)
            }),
            Expr::Unary(UnOp::Not, x) => {
                let (level, spelling) = if self.words {
                    (prec::NOT_WORD, "not ")
                } else {
                    (prec::UNARY, "!")
                };
                prefix(level, next, out, |out, next| {
                    out.write_str(spelling)?;
                    self.expr(x, level + 1, next, out)
                })
            }
            Expr::Binary(op, l, r) => {
                let (level, assoc) = prec::binary(*op);
                infix(
                    level,
                    assoc,
                    req,
                    next,
                    self.symbol(*op),
                    out,
                    |side, req, next, out| self.expr(if side { r } else { l }, req, next, out),
                )
            }
            Expr::Cond(c, a, b) => parens(prec::COND < req, out, |out| {
                let next = if prec::COND < req { 0 } else { next };
                self.expr(c, prec::COND + 1, prec::COND, out)?;
                out.write_str(" ? ")?;
                self.expr(a, 0, 0, out)?;
                out.write_str(" : ")?;
                self.expr(b, prec::COND, next, out)
            }),
            Expr::Quantified {
                quantifier,
                var,
                range,
                body,
            } => prefix(prec::TEMPORAL, next, out, |out, next| {
                write!(out, "{} ({var} : ", quantifier.keyword())?;
                match range {
                    QuantRange::Bounds(lo, hi) => {
                        out.write_str("int[")?;
                        self.expr(lo, 0, 0, out)?;
                        out.write_str(", ")?;
                        self.expr(hi, 0, 0, out)?;
                        out.write_str("]")?;
                    }
                    QuantRange::Type(name) => out.write_str(name)?,
                }
                out.write_str(") ")?;
                self.expr(body, prec::TEMPORAL + 1, next, out)
            }),
        }
    }

    fn call(&self, f: &str, args: &[Expr], out: Out<'_, '_>) -> fmt::Result {
        write!(out, "{f}(")?;
        for (i, a) in args.iter().enumerate() {
            if i > 0 {
                out.write_str(", ")?;
            }
            self.expr(a, 0, 0, out)?;
        }
        out.write_str(")")
    }

    fn symbol(&self, op: BinOp) -> &'static str {
        match (self.words, op) {
            (true, BinOp::And) => "and",
            (true, BinOp::Or) => "or",
            _ => op.symbol(),
        }
    }

    fn query(&self, q: &Query, req: u8, next: u8, out: Out<'_, '_>) -> fmt::Result {
        let unary = |spelling: &str, x: &Query, level: u8, out: Out<'_, '_>| {
            prefix(level, next, out, |out, next| {
                write!(out, "{spelling} ")?;
                self.query(x, level + 1, next, out)
            })
        };
        let binary = |level, assoc, spelling, a: &Query, b: &Query, out: Out<'_, '_>| {
            infix(
                level,
                assoc,
                req,
                next,
                spelling,
                out,
                |side, req, next, out| self.query(if side { b } else { a }, req, next, out),
            )
        };
        let until = |quantifier: &str, a: &Query, b: &Query, out: Out<'_, '_>| {
            write!(out, "{quantifier}[")?;
            self.query(a, 0, 0, out)?;
            out.write_str(" U ")?;
            self.query(b, 0, 0, out)?;
            out.write_str("]")
        };
        match q {
            Query::Atom(e) => self.expr(e, req, next, out),
            Query::Deadlock => out.write_str("deadlock"),
            Query::Not(x) => unary("not", x, prec::NOT_WORD, out),
            Query::And(a, b) => binary(prec::AND, Assoc::Left, "and", a, b, out),
            Query::Or(a, b) => binary(prec::OR, Assoc::Left, "or", a, b, out),
            Query::Imply(a, b) => binary(prec::IMPLY, Assoc::Right, "imply", a, b, out),
            Query::LeadsTo(a, b) => binary(prec::LEADS_TO, Assoc::None, "-->", a, b, out),
            Query::Ex(x) => unary("EX", x, prec::TEMPORAL, out),
            Query::Ax(x) => unary("AX", x, prec::TEMPORAL, out),
            Query::Ef(x) => unary("E<>", x, prec::TEMPORAL, out),
            Query::Af(x) => unary("A<>", x, prec::TEMPORAL, out),
            Query::Eg(x) => unary("E[]", x, prec::TEMPORAL, out),
            Query::Ag(x) => unary("A[]", x, prec::TEMPORAL, out),
            Query::Eu(a, b) => until("E", a, b, out),
            Query::Au(a, b) => until("A", a, b, out),
        }
    }
}

/// Runs `body` inside parentheses if `needed`.
fn parens(
    needed: bool,
    out: Out<'_, '_>,
    body: impl FnOnce(Out<'_, '_>) -> fmt::Result,
) -> fmt::Result {
    if needed {
        out.write_str("(")?;
    }
    body(out)?;
    if needed {
        out.write_str(")")?;
    }
    Ok(())
}

/// A prefix operator of `level` whose operand is printed by `body`, given
/// the level of the operator that will follow the operand.
fn prefix(
    level: u8,
    next: u8,
    out: Out<'_, '_>,
    body: impl FnOnce(Out<'_, '_>, u8) -> fmt::Result,
) -> fmt::Result {
    let needed = next > level;
    parens(needed, out, |out| body(out, if needed { 0 } else { next }))
}

/// An infix operator; `side(false, ..)` prints the left operand and
/// `side(true, ..)` the right one, each given its `req` and `next`.
fn infix(
    level: u8,
    assoc: Assoc,
    req: u8,
    next: u8,
    spelling: &str,
    out: Out<'_, '_>,
    side: impl Fn(bool, u8, u8, Out<'_, '_>) -> fmt::Result,
) -> fmt::Result {
    let needed = level < req;
    let next = if needed { 0 } else { next };
    let (left, right) = match assoc {
        Assoc::Left => (level, level + 1),
        Assoc::Right => (level + 1, level),
        Assoc::None => (level + 1, level + 1),
    };
    parens(needed, out, |out| {
        side(false, left, level, out)?;
        write!(out, " {spelling} ")?;
        side(true, right, next, out)
    })
}

impl Display for Expr {
    /// The C-like spelling: `!`, `&&`, `||`, `imply`.
    fn fmt(&self, f: &mut Formatter<'_>) -> fmt::Result {
        Printer { words: false }.expr(self, 0, 0, f)
    }
}

impl Display for Query {
    /// UPPAAL's spelling: `A[]`, `E<>`, `A<>`, `E[]`, `AX`, `EX`,
    /// `A[p U q]`, `-->`, `not`, `and`, `or`, `imply`.
    fn fmt(&self, f: &mut Formatter<'_>) -> fmt::Result {
        Printer { words: true }.query(self, 0, 0, f)
    }
}

impl Display for ValueQuery {
    /// `sup{cond}: e1, e2`, UPPAAL's spelling.
    fn fmt(&self, f: &mut Formatter<'_>) -> fmt::Result {
        f.write_str(self.extremum.word())?;
        if let Some(c) = &self.condition {
            write!(f, "{{{c}}}")?;
        }
        f.write_str(":")?;
        for (i, e) in self.exprs.iter().enumerate() {
            let sep = if i == 0 { " " } else { ", " };
            write!(f, "{sep}{e}")?;
        }
        Ok(())
    }
}

impl Display for Question {
    fn fmt(&self, f: &mut Formatter<'_>) -> fmt::Result {
        match self {
            Question::Formula(q) => write!(f, "{q}"),
            Question::Value(v) => write!(f, "{v}"),
        }
    }
}

impl Display for Stmt {
    /// Rust-like, on one line: `if c { x = 1; } else { y = 2; }`,
    /// `for i in 0..=9 { .. }`, `let t = e;`.
    fn fmt(&self, f: &mut Formatter<'_>) -> fmt::Result {
        match self {
            Stmt::Assign { target, op, value } => write!(f, "{target} {} {value};", op.symbol()),
            Stmt::If {
                cond,
                then,
                otherwise,
            } => {
                write!(f, "if {cond} {}", Block(then))?;
                match otherwise.as_slice() {
                    [] => Ok(()),
                    [s @ Stmt::If { .. }] => write!(f, " else {s}"),
                    _ => write!(f, " else {}", Block(otherwise)),
                }
            }
            Stmt::Let { name, value } => write!(f, "let {name} = {value};"),
            Stmt::For { name, lo, hi, body } => {
                write!(f, "for {name} in {lo}..={hi} {}", Block(body))
            }
            Stmt::While {
                cond,
                body,
                do_while: false,
            } => write!(f, "while {cond} {}", Block(body)),
            Stmt::While {
                cond,
                body,
                do_while: true,
            } => write!(f, "do {} while {cond};", Block(body)),
            Stmt::Call(name, args) => {
                Printer { words: false }.call(name, args, f)?;
                f.write_str(";")
            }
            Stmt::Return(Some(value)) => write!(f, "return {value};"),
            Stmt::Return(None) => f.write_str("return;"),
        }
    }
}

/// `{ s1 s2 }`.
struct Block<'a>(&'a [Stmt]);

impl Display for Block<'_> {
    fn fmt(&self, f: &mut Formatter<'_>) -> fmt::Result {
        f.write_str("{ ")?;
        for s in self.0 {
            write!(f, "{s} ")?;
        }
        f.write_str("}")
    }
}

/// Shows a statement sequence as [`parse_stmts`](super::parse_stmts) reads
/// it back: the statements in order, separated by spaces.
///
/// ```
/// use clocksmith_symbolic::syntax::{display_stmts, parse_stmts};
///
/// let s = parse_stmts("c = 0, wl = HS").unwrap();
/// assert_eq!(display_stmts(&s).to_string(), "c = 0; wl = HS;");
/// ```
pub fn display_stmts(stmts: &[Stmt]) -> impl Display + '_ {
    struct Seq<'a>(&'a [Stmt]);
    impl Display for Seq<'_> {
        fn fmt(&self, f: &mut Formatter<'_>) -> fmt::Result {
            for (i, s) in self.0.iter().enumerate() {
                if i > 0 {
                    f.write_str(" ")?;
                }
                write!(f, "{s}")?;
            }
            Ok(())
        }
    }
    Seq(stmts)
}

impl AssignOp {
    /// The operator's spelling: `=`, `+=`, ...
    pub fn symbol(self) -> &'static str {
        match self {
            AssignOp::Set => "=",
            AssignOp::Add => "+=",
            AssignOp::Sub => "-=",
            AssignOp::Mul => "*=",
            AssignOp::Div => "/=",
            AssignOp::Rem => "%=",
        }
    }
}
