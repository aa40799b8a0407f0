//! Expressions as text, in the syntax the parser reads: names from the
//! network, the fewest parentheses that keep the meaning, `true`/`false`
//! where a boolean is expected.

use super::{BinOp, Builtin, Expr, Network, UnOp};
use std::fmt;

/// Displays an [`Expr`]; made by [`Expr::display`] or [`Expr::display_ids`].
///
/// Locals (select variables, parameters, `let` locals) are shown by the
/// names given with [`ExprDisplay::with_locals`], else as `_0`, `_1`, … by
/// frame slot. Without a network, model items are shown by id (`var3`,
/// `clock0`, `table1[..]`, `proc0.loc2`).
#[derive(Clone, Copy, Debug)]
#[must_use]
pub struct ExprDisplay<'a> {
    expr: &'a Expr,
    net: Option<&'a Network>,
    locals: &'a [String],
    boolean: bool,
}

impl Expr {
    /// This expression as text, with `net`'s names.
    pub fn display<'a>(&'a self, net: &'a Network) -> ExprDisplay<'a> {
        ExprDisplay {
            expr: self,
            net: Some(net),
            locals: &[],
            boolean: false,
        }
    }

    /// This expression as text without a network: items by id.
    pub fn display_ids(&self) -> ExprDisplay<'_> {
        ExprDisplay {
            expr: self,
            net: None,
            locals: &[],
            boolean: false,
        }
    }
}

impl<'a> ExprDisplay<'a> {
    /// Names for the frame slots, by [`LocalId`](super::LocalId) index.
    pub fn with_locals(mut self, names: &'a [String]) -> Self {
        self.locals = names;
        self
    }

    /// Shows the constants 0 and 1 of the outermost expression as `false`
    /// and `true` (for guards, invariants and query atoms).
    pub fn boolean(mut self) -> Self {
        self.boolean = true;
        self
    }
}

impl fmt::Display for ExprDisplay<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        self.write(f, self.expr, 0, self.boolean)
    }
}

/// Binding strength of an expression's outermost operator (higher binds tighter).
fn precedence(e: &Expr) -> u8 {
    match e {
        Expr::Cond(..) => 1,
        Expr::Binary(op, ..) => binop_precedence(*op),
        Expr::ClockCmp { .. } => 5,
        Expr::Unary(..) => 8,
        Expr::Const(v) if *v < 0 => 8,
        _ => 9,
    }
}

fn binop_precedence(op: BinOp) -> u8 {
    match op {
        BinOp::Imply => 2,
        BinOp::Or => 3,
        BinOp::And => 4,
        BinOp::Lt | BinOp::Le | BinOp::Eq | BinOp::Ne | BinOp::Ge | BinOp::Gt => 5,
        // Parenthesised on both sides like comparisons (see `write_bare`).
        BinOp::Shl | BinOp::Shr | BinOp::BitAnd | BinOp::BitOr | BinOp::BitXor => 5,
        BinOp::Add | BinOp::Sub => 6,
        BinOp::Mul | BinOp::Div | BinOp::Rem => 7,
    }
}

impl ExprDisplay<'_> {
    /// Writes `e`, parenthesised if it binds looser than `context`;
    /// `boolean` says a boolean is expected here.
    fn write(
        &self,
        f: &mut fmt::Formatter<'_>,
        e: &Expr,
        context: u8,
        boolean: bool,
    ) -> fmt::Result {
        let paren = precedence(e) < context;
        if paren {
            f.write_str("(")?;
        }
        self.write_bare(f, e, boolean)?;
        if paren {
            f.write_str(")")?;
        }
        Ok(())
    }

    fn write_bare(&self, f: &mut fmt::Formatter<'_>, e: &Expr, boolean: bool) -> fmt::Result {
        let net = self.net;
        match e {
            Expr::Const(0) if boolean => f.write_str("false"),
            Expr::Const(1) if boolean => f.write_str("true"),
            Expr::Const(v) => write!(f, "{v}"),
            Expr::Var(v) => match net {
                Some(n) if v.index() < n.vars().len() => f.write_str(&n.var(*v).name),
                _ => write!(f, "var{v}"),
            },
            Expr::Elem { array, index } => {
                match net {
                    Some(n) if array.index() < n.arrays().len() => {
                        f.write_str(&n.array(*array).name)?
                    }
                    _ => write!(f, "array{array}")?,
                }
                f.write_str("[")?;
                self.write(f, index, 0, false)?;
                f.write_str("]")
            }
            Expr::Table { table, index } => {
                match net {
                    Some(n) if table.index() < n.tables().len() => {
                        f.write_str(&n.table(*table).name)?
                    }
                    _ => write!(f, "table{table}")?,
                }
                f.write_str("[")?;
                self.write(f, index, 0, false)?;
                f.write_str("]")
            }
            Expr::Local(l) => match self.locals.get(l.index()) {
                Some(name) => f.write_str(name),
                None => write!(f, "_{l}"),
            },
            Expr::ClockCmp { clock, op, bound } => {
                match net {
                    Some(n) if clock.index() < n.clocks().len() => {
                        f.write_str(&n.clock(*clock).name)?
                    }
                    _ => write!(f, "clock{clock}")?,
                }
                write!(f, " {} ", op.symbol())?;
                self.write(f, bound, 6, false)
            }
            Expr::At { process, location } => match net {
                Some(n) if process.index() < n.processes().len() => {
                    let p = n.process(*process);
                    match p.locations.get(location.index()) {
                        Some(l) => write!(f, "{}.{}", p.name, l.name),
                        None => write!(f, "{}.loc{location}", p.name),
                    }
                }
                _ => write!(f, "proc{process}.loc{location}"),
            },
            Expr::Unary(UnOp::Neg, a) => {
                f.write_str("-")?;
                self.write(f, a, 8, false)
            }
            Expr::Unary(UnOp::Not, a) => {
                f.write_str("!")?;
                self.write(f, a, 8, true)
            }
            Expr::Unary(UnOp::BitNot, a) => {
                f.write_str("~")?;
                self.write(f, a, 8, false)
            }
            Expr::Binary(op, a, b) => {
                let p = binop_precedence(*op);
                let logical = op.is_logical();
                // Arithmetic and `&&`/`||` associate to the left; comparisons
                // and `imply` get parentheses on both sides when nested.
                let left = if op.is_comparison() || op.is_bitwise() || *op == BinOp::Imply {
                    p + 1
                } else {
                    p
                };
                self.write(f, a, left, logical)?;
                write!(f, " {} ", op.symbol())?;
                self.write(f, b, p + 1, logical)
            }
            Expr::Cond(c, a, b) => {
                self.write(f, c, 2, true)?;
                f.write_str(" ? ")?;
                self.write(f, a, 2, boolean)?;
                f.write_str(" : ")?;
                self.write(f, b, 1, boolean)
            }
            Expr::Builtin(b, args) => {
                f.write_str(match b {
                    Builtin::Min => "min",
                    Builtin::Max => "max",
                    Builtin::Abs => "abs",
                })?;
                self.write_args(f, args)
            }
            Expr::Call { function, args } => {
                match net {
                    Some(n) if function.index() < n.functions().len() => {
                        f.write_str(&n.function(*function).name)?
                    }
                    _ => write!(f, "fn{function}")?,
                }
                self.write_args(f, args)
            }
        }
    }

    fn write_args(&self, f: &mut fmt::Formatter<'_>, args: &[Expr]) -> fmt::Result {
        f.write_str("(")?;
        for (i, a) in args.iter().enumerate() {
            if i > 0 {
                f.write_str(", ")?;
            }
            self.write(f, a, 0, false)?;
        }
        f.write_str(")")
    }
}

/// Statements on one line, in the syntax the parser reads (`x = x + 1;
/// if (c) { y = 0; }`), locals named by `locals` (by frame slot, else `_k`):
/// how a model error names the update it happened in.
pub(crate) fn stmts_text(net: &Network, stmts: &[super::Stmt], locals: &[String]) -> String {
    let mut out = String::new();
    for (i, s) in stmts.iter().enumerate() {
        if i > 0 {
            out.push(' ');
        }
        stmt_text(net, s, locals, &mut out);
    }
    out
}

fn stmt_text(net: &Network, s: &super::Stmt, locals: &[String], out: &mut String) {
    use super::{LValue, Stmt};
    let e = |x: &Expr| x.display(net).with_locals(locals).to_string();
    let local = |l: super::LocalId| {
        locals
            .get(l.index())
            .cloned()
            .unwrap_or_else(|| format!("_{}", l.index()))
    };
    let clock = |c: super::ClockId| {
        net.clocks()
            .get(c.index())
            .map_or_else(|| format!("clock{c}"), |c| c.name.clone())
    };
    let block = |body: &[Stmt]| format!("{{ {} }}", stmts_text(net, body, locals));
    let text = match s {
        Stmt::Assign { target, value } => {
            let target = match target {
                LValue::Var(v) => e(&Expr::Var(*v)),
                LValue::Elem { array, index } => e(&Expr::Elem {
                    array: *array,
                    index: Box::new(index.clone()),
                }),
                LValue::Local(l) => local(*l),
            };
            format!("{target} = {};", e(value))
        }
        Stmt::Reset { clock: c, value } => format!("{} = {};", clock(*c), e(value)),
        Stmt::CopyClock {
            clock: c,
            source,
            offset,
        } => match offset {
            Expr::Const(0) => format!("{} = {};", clock(*c), clock(*source)),
            d => format!("{} = {} + {};", clock(*c), clock(*source), e(d)),
        },
        Stmt::If {
            cond,
            then,
            otherwise,
        } => {
            let mut t = format!("if ({}) {}", e(cond), block(then));
            if !otherwise.is_empty() {
                t += &format!(" else {}", block(otherwise));
            }
            t
        }
        Stmt::For {
            local: l,
            lo,
            hi,
            body,
        } => format!("for {} in {lo}..={hi} {}", local(*l), block(body)),
        Stmt::While {
            cond,
            body,
            do_while: false,
        } => format!("while ({}) {}", e(cond), block(body)),
        Stmt::While {
            cond,
            body,
            do_while: true,
        } => format!("do {} while ({});", block(body), e(cond)),
        Stmt::Call { function, args } => {
            let name = net
                .functions()
                .get(function.index())
                .map_or_else(|| format!("fn{function}"), |f| f.name.clone());
            let args: Vec<String> = args.iter().map(e).collect();
            format!("{name}({});", args.join(", "))
        }
        Stmt::Return(None) => "return;".to_string(),
        Stmt::Return(Some(x)) => format!("return {};", e(x)),
    };
    out.push_str(&text);
}

#[cfg(test)]
mod tests {
    use super::*;

    fn bin(op: BinOp, a: Expr, b: Expr) -> Expr {
        Expr::Binary(op, Box::new(a), Box::new(b))
    }

    #[test]
    fn parentheses_only_where_needed() {
        let x = || Expr::Var(crate::model::VarId(0));
        let e = bin(
            BinOp::Mul,
            bin(BinOp::Add, x(), Expr::Const(1)),
            bin(BinOp::Sub, x(), bin(BinOp::Sub, x(), Expr::Const(-2))),
        );
        assert_eq!(
            e.display_ids().to_string(),
            "(var0 + 1) * (var0 - (var0 - -2))"
        );
        let g = bin(
            BinOp::Or,
            bin(
                BinOp::And,
                Expr::Const(1),
                bin(BinOp::Lt, x(), Expr::Const(3)),
            ),
            Expr::Unary(UnOp::Not, Box::new(bin(BinOp::Or, Expr::Const(0), x()))),
        );
        assert_eq!(
            g.display_ids().to_string(),
            "true && var0 < 3 || !(false || var0)"
        );
    }
}
