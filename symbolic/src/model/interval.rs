//! Interval analysis of expressions: the range of values an expression can
//! take, given the ranges of variables and locals. Used for clock caps and
//! for the bit widths of the symbolic encoding. Sound, not always tight.

use super::{BinOp, Builtin, Expr, Network, UnOp};

/// An inclusive range of integers, `lo <= hi`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Interval {
    /// Smallest value.
    pub lo: i64,
    /// Largest value.
    pub hi: i64,
}

impl Interval {
    /// The single value `v`.
    pub fn point(v: i64) -> Self {
        Interval { lo: v, hi: v }
    }
    /// `lo..=hi`.
    pub fn new(lo: i64, hi: i64) -> Self {
        Interval {
            lo: lo.min(hi),
            hi: lo.max(hi),
        }
    }
    /// The booleans, 0..=1.
    pub const BOOL: Interval = Interval { lo: 0, hi: 1 };
    /// The smallest interval holding both.
    pub fn hull(self, other: Interval) -> Interval {
        Interval {
            lo: self.lo.min(other.lo),
            hi: self.hi.max(other.hi),
        }
    }
    /// Whether `v` is inside.
    pub fn contains(self, v: i64) -> bool {
        self.lo <= v && v <= self.hi
    }
    fn from_corners(vals: [i64; 4]) -> Interval {
        let lo = *vals.iter().min().unwrap_or(&0);
        let hi = *vals.iter().max().unwrap_or(&0);
        Interval { lo, hi }
    }
}

/// Ranges of the locals of the frame an expression is evaluated in.
pub(crate) type LocalRanges<'a> = &'a [Interval];

impl Network {
    /// A sound range of `e`'s values. Locals take their ranges from `locals`
    /// (an unknown local counts as the full range of `i32`); calls are analysed
    /// through the callee's return expressions.
    pub fn interval(&self, e: &Expr, locals: LocalRanges<'_>) -> Interval {
        const WIDE: Interval = Interval {
            lo: i32::MIN as i64,
            hi: i32::MAX as i64,
        };
        match e {
            Expr::Const(v) => Interval::point(*v),
            Expr::Var(v) => {
                let var = self.var(*v);
                Interval {
                    lo: var.lo,
                    hi: var.hi,
                }
            }
            Expr::Elem { array, .. } => {
                let a = self.array(*array);
                (0..a.len)
                    .map(|i| self.var(super::VarId(a.first.0 + i)))
                    .map(|v| Interval { lo: v.lo, hi: v.hi })
                    .reduce(Interval::hull)
                    .unwrap_or(Interval::point(0))
            }
            Expr::Table { table, .. } => {
                let t = self.table(*table);
                let lo = t.values.iter().copied().min().unwrap_or(0);
                let hi = t.values.iter().copied().max().unwrap_or(0);
                Interval { lo, hi }
            }
            Expr::Local(l) => locals.get(l.index()).copied().unwrap_or(WIDE),
            Expr::ClockCmp { .. } | Expr::At { .. } => Interval::BOOL,
            Expr::Unary(UnOp::Not, _) => Interval::BOOL,
            Expr::Unary(UnOp::Neg, a) => {
                let a = self.interval(a, locals);
                Interval::new(a.hi.saturating_neg(), a.lo.saturating_neg())
            }
            // `~a` is `-a - 1`, which never overflows.
            Expr::Unary(UnOp::BitNot, a) => {
                let a = self.interval(a, locals);
                Interval::new(!a.hi, !a.lo)
            }
            Expr::Binary(op, a, b) => {
                if op.is_comparison() || op.is_logical() {
                    return Interval::BOOL;
                }
                let (a, b) = (self.interval(a, locals), self.interval(b, locals));
                binop_interval(*op, a, b)
            }
            Expr::Cond(_, a, b) => self.interval(a, locals).hull(self.interval(b, locals)),
            Expr::Builtin(f, args) => {
                let ivs: Vec<Interval> = args.iter().map(|a| self.interval(a, locals)).collect();
                match (f, ivs.as_slice()) {
                    (Builtin::Min, [a, b]) => Interval {
                        lo: a.lo.min(b.lo),
                        hi: a.hi.min(b.hi),
                    },
                    (Builtin::Max, [a, b]) => Interval {
                        lo: a.lo.max(b.lo),
                        hi: a.hi.max(b.hi),
                    },
                    (Builtin::Abs, [a]) => {
                        let m = a.lo.saturating_abs().max(a.hi.saturating_abs());
                        if a.lo >= 0 {
                            *a
                        } else if a.hi <= 0 {
                            Interval::new(a.hi.saturating_abs(), a.lo.saturating_abs())
                        } else {
                            Interval { lo: 0, hi: m }
                        }
                    }
                    _ => WIDE,
                }
            }
            Expr::Call { function, args } => {
                let f = self.function(*function);
                let mut frame: Vec<Interval> =
                    args.iter().map(|a| self.interval(a, locals)).collect();
                frame.resize(f.frame, WIDE);
                self.return_interval(&f.body, &mut frame).unwrap_or(WIDE)
            }
        }
    }

    /// The hull of the values `return` statements in `body` can yield, tracking
    /// locals assigned before their use (a local assigned in several places
    /// gets the hull of its values).
    fn return_interval(&self, body: &[super::Stmt], frame: &mut Vec<Interval>) -> Option<Interval> {
        use super::{LValue, Stmt};
        let mut acc: Option<Interval> = None;
        let join = |acc: &mut Option<Interval>, iv: Interval| {
            *acc = Some(acc.map_or(iv, |a| a.hull(iv)));
        };
        for s in body {
            match s {
                Stmt::Assign {
                    target: LValue::Local(l),
                    value,
                } => {
                    let iv = self.interval(value, frame);
                    if let Some(slot) = frame.get_mut(l.index()) {
                        *slot = iv;
                    }
                }
                Stmt::Return(Some(e)) => join(&mut acc, self.interval(e, frame)),
                Stmt::If {
                    then, otherwise, ..
                } => {
                    let mut f1 = frame.clone();
                    let mut f2 = frame.clone();
                    if let Some(iv) = self.return_interval(then, &mut f1) {
                        join(&mut acc, iv);
                    }
                    if let Some(iv) = self.return_interval(otherwise, &mut f2) {
                        join(&mut acc, iv);
                    }
                    for (slot, (a, b)) in frame.iter_mut().zip(f1.iter().zip(f2.iter())) {
                        *slot = a.hull(*b);
                    }
                }
                Stmt::For {
                    local,
                    lo,
                    hi,
                    body,
                } => {
                    // Locals assigned in a loop body may take any value: widen them.
                    if let Some(slot) = frame.get_mut(local.index()) {
                        *slot = Interval::new(*lo, *hi);
                    }
                    let mut inner = frame.clone();
                    widen_assigned(body, &mut inner);
                    if let Some(iv) = self.return_interval(body, &mut inner.clone()) {
                        join(&mut acc, iv);
                    }
                    *frame = inner;
                }
                Stmt::While { body, .. } => {
                    let mut inner = frame.clone();
                    widen_assigned(body, &mut inner);
                    if let Some(iv) = self.return_interval(body, &mut inner.clone()) {
                        join(&mut acc, iv);
                    }
                    *frame = inner;
                }
                _ => {}
            }
        }
        acc
    }
}

fn widen_assigned(body: &[super::Stmt], frame: &mut [Interval]) {
    use super::{LValue, Stmt};
    for s in body {
        match s {
            Stmt::Assign {
                target: LValue::Local(l),
                ..
            } => {
                if let Some(slot) = frame.get_mut(l.index()) {
                    *slot = Interval {
                        lo: i32::MIN as i64,
                        hi: i32::MAX as i64,
                    };
                }
            }
            Stmt::If {
                then, otherwise, ..
            } => {
                widen_assigned(then, frame);
                widen_assigned(otherwise, frame);
            }
            Stmt::For { body, .. } | Stmt::While { body, .. } => widen_assigned(body, frame),
            _ => {}
        }
    }
}

/// The range of `a op b` for an arithmetic operator.
pub(crate) fn binop_interval(op: BinOp, a: Interval, b: Interval) -> Interval {
    match op {
        BinOp::Add => Interval {
            lo: a.lo.saturating_add(b.lo),
            hi: a.hi.saturating_add(b.hi),
        },
        BinOp::Sub => Interval {
            lo: a.lo.saturating_sub(b.hi),
            hi: a.hi.saturating_sub(b.lo),
        },
        BinOp::Mul => Interval::from_corners([
            a.lo.saturating_mul(b.lo),
            a.lo.saturating_mul(b.hi),
            a.hi.saturating_mul(b.lo),
            a.hi.saturating_mul(b.hi),
        ]),
        BinOp::Div => {
            // |a / b| <= |a|, and the sign follows a's and b's signs.
            let m = a.lo.saturating_abs().max(a.hi.saturating_abs());
            let lo = if a.lo < 0 || b.lo < 0 { -m } else { 0 };
            let hi = if a.hi > 0 || b.lo < 0 { m } else { 0 };
            Interval::new(lo, hi)
        }
        BinOp::Rem => {
            // The remainder has the dividend's sign and |a % b| < |b|, |a % b| <= |a|.
            let mb =
                b.lo.saturating_abs()
                    .max(b.hi.saturating_abs())
                    .saturating_sub(1)
                    .max(0);
            let ma = a.lo.saturating_abs().max(a.hi.saturating_abs());
            let m = ma.min(mb);
            let lo = if a.lo < 0 { -m } else { 0 };
            let hi = if a.hi > 0 { m } else { 0 };
            Interval::new(lo, hi)
        }
        BinOp::Shl => {
            // Monotone in `a` for a fixed shift, and away from 0 as the
            // shift grows: the corners of the valid shifts bound it.
            let (s0, s1) = (b.lo.clamp(0, 63), b.hi.clamp(0, 63));
            let shl = |x: i64, s: i64| {
                ((x as i128) << s).clamp(i64::MIN as i128, i64::MAX as i128) as i64
            };
            Interval::from_corners([shl(a.lo, s0), shl(a.lo, s1), shl(a.hi, s0), shl(a.hi, s1)])
        }
        BinOp::Shr => {
            let (s0, s1) = (b.lo.clamp(0, 63), b.hi.clamp(0, 63));
            Interval::from_corners([a.lo >> s0, a.lo >> s1, a.hi >> s0, a.hi >> s1])
        }
        BinOp::BitAnd | BinOp::BitOr | BinOp::BitXor => bitwise_interval(op, a, b),
        _ => Interval::BOOL,
    }
}

/// The range of `a & b`, `a | b` or `a ^ b`: within the two's-complement
/// range of the wider operand; for non-negative operands, `a & b` is at
/// most the smaller, and the others stay below the next power of two.
fn bitwise_interval(op: BinOp, a: Interval, b: Interval) -> Interval {
    let bits = |v: i64| 64 - v.leading_zeros();
    if a.lo >= 0 && b.lo >= 0 {
        return match op {
            BinOp::BitAnd => Interval::new(0, a.hi.min(b.hi)),
            _ => {
                let w = bits(a.hi.max(b.hi));
                Interval::new(0, if w >= 63 { i64::MAX } else { (1i64 << w) - 1 })
            }
        };
    }
    if op == BinOp::BitAnd && (a.lo >= 0 || b.lo >= 0) {
        // `&` with a non-negative operand keeps it between 0 and it.
        let hi = if a.lo >= 0 { a.hi } else { b.hi };
        return Interval::new(0, hi);
    }
    // A value of width w (sign included) lies in -2^(w-1)..2^(w-1)-1, and so
    // do the bitwise results of two such values.
    let width = |v: Interval| {
        let m = (v.lo.min(0) ^ -1).max(v.hi.max(0)) as u64;
        65 - m.leading_zeros().max(1) as i64
    };
    let w = width(a).max(width(b));
    if w >= 64 {
        return Interval::new(i64::MIN, i64::MAX);
    }
    Interval::new(-(1i64 << (w - 1)), (1i64 << (w - 1)) - 1)
}
