//! The network generator.
//!
//! Every network it produces builds (a generated network the builder
//! rejects is a bug here, and a test says so). Expressions are well typed by
//! construction; "safe" statements cannot leave a variable's range (they
//! clamp, guard or wrap), and only in a *risky* network (probability
//! [`GenConfig::fault_probability`]) do some statements risk a model error.
//! Template parameters and constants are folded by the builder, so risky
//! divisors and indices always involve a state variable: a fault must
//! happen at run time, not at build time. At the edges
//! ([`GenConfig::edges`]) any arithmetic may overflow, safe statements
//! included: extreme values come from variables (ranges at the ends of
//! `i64`, a variable over all of it starting at an extreme constant), never
//! from literals the builder would fold.

use super::{DeclDesc, EdgeDesc, GenConfig, InstanceDesc, LocationDesc, NetDesc, TemplateDesc};
use crate::model::{ChannelKind, Direction, LocationKind, Type};
use crate::syntax::ast::{AssignOp, BinOp, Expr, Stmt, UnOp};
use rand::rngs::StdRng;
use rand::seq::IndexedRandom;
use rand::Rng;

/// The largest constant the model compares a clock with.
pub(crate) const MODEL_CLOCK_CONSTANT: i64 = 3;
/// The largest constant a generated query compares a clock with (one more
/// than the model's, so that queries raise clock caps now and then).
pub(crate) const QUERY_CLOCK_CONSTANT: i64 = 4;

/// The random source with the generator's conveniences.
pub(crate) struct Gen<'r> {
    pub(crate) rng: &'r mut StdRng,
    /// Whether risky (possibly faulting) statements may be generated.
    pub(crate) risky: bool,
    /// Whether clock copies, several initial locations and rendezvous
    /// channels may be generated ([`GenConfig::beyond_uppaal`]).
    pub(crate) beyond_uppaal: bool,
    /// Whether `while` loops may be generated.
    pub(crate) loops: bool,
    /// Whether bitwise operators may be generated.
    pub(crate) bitwise: bool,
    /// Whether values, ranges, selects and broadcasts reach the engines'
    /// edges ([`GenConfig::edges`]).
    pub(crate) edges: bool,
}

impl Gen<'_> {
    pub(crate) fn chance(&mut self, p: f64) -> bool {
        self.rng.random_bool(p.clamp(0.0, 1.0))
    }
    /// A value in `lo..=hi`.
    pub(crate) fn int(&mut self, lo: i64, hi: i64) -> i64 {
        self.rng.random_range(lo..=hi)
    }
    pub(crate) fn pick<T: Clone>(&mut self, xs: &[T]) -> T {
        xs.choose(self.rng)
            .expect("pick from an empty slice")
            .clone()
    }
    /// An index chosen with the given weights.
    pub(crate) fn weighted(&mut self, weights: &[u32]) -> usize {
        let total: u32 = weights.iter().sum();
        let mut r = self.rng.random_range(0..total.max(1));
        for (i, w) in weights.iter().enumerate() {
            if r < *w {
                return i;
            }
            r -= w;
        }
        weights.len() - 1
    }
    /// Risky with probability `p`, in a risky network only.
    fn risk(&mut self, p: f64) -> bool {
        self.risky && self.chance(p)
    }
}

/// An assignable integer variable in scope.
#[derive(Clone, Debug)]
struct IntVar {
    name: String,
    lo: i64,
    hi: i64,
}

/// An integer array in scope.
#[derive(Clone, Debug)]
struct ArrayVar {
    name: String,
    lo: i64,
    hi: i64,
    len: i64,
}

/// What an expression may mention at one point of the model.
#[derive(Clone, Debug, Default)]
struct Scope {
    ints: Vec<IntVar>,
    bools: Vec<String>,
    arrays: Vec<ArrayVar>,
    clocks: Vec<String>,
    /// Read-only integers folded by the builder (parameters, constants).
    folded: Vec<(String, i64, i64)>,
    /// Read-only integers known only at run time (selects, function parameters).
    locals: Vec<(String, i64, i64)>,
    /// Network parameters (read-only, fixed per run), also clock bounds.
    params: Vec<(String, i64, i64)>,
    /// Variables over all of `i64`: written from expressions of the other
    /// variables (so that they take few values), read by queries, never by
    /// arithmetic in the model (a product or quotient of two 64-bit
    /// operands has no small BDD).
    wide: Vec<String>,
    tables: Vec<(String, i64)>,
    int_fn: Option<String>,
    bool_fn: Option<String>,
    effect_fn: Option<String>,
}

fn name(n: &str) -> Expr {
    Expr::name(n)
}
fn int(v: i64) -> Expr {
    Expr::Int(v)
}
fn bin(op: BinOp, a: Expr, b: Expr) -> Expr {
    a.binary(op, b)
}
fn call(f: &str, args: Vec<Expr>) -> Expr {
    Expr::Call(f.into(), args)
}
fn clamp(e: Expr, lo: i64, hi: i64) -> Expr {
    call("min", vec![call("max", vec![e, int(lo)]), int(hi)])
}
fn assign(target: Expr, op: AssignOp, value: Expr) -> Stmt {
    Stmt::Assign { target, op, value }
}
fn if_stmt(cond: Expr, then: Vec<Stmt>, otherwise: Vec<Stmt>) -> Stmt {
    Stmt::If {
        cond,
        then,
        otherwise,
    }
}

const CMP: [BinOp; 6] = [
    BinOp::Lt,
    BinOp::Le,
    BinOp::Eq,
    BinOp::Ne,
    BinOp::Ge,
    BinOp::Gt,
];

impl Gen<'_> {
    /// An integer leaf: a variable, an array element, a parameter, a select, a constant.
    fn int_leaf(&mut self, s: &Scope) -> Expr {
        let w = [
            if s.ints.is_empty() { 0 } else { 6 },
            if s.arrays.is_empty() { 0 } else { 1 },
            if s.folded.is_empty() { 0 } else { 1 },
            if s.locals.is_empty() { 0 } else { 2 },
            3,
            if s.params.is_empty() { 0 } else { 3 },
        ];
        match self.weighted(&w) {
            0 => name(&self.pick(&s.ints).name),
            1 => {
                let a = self.pick(&s.arrays);
                let i = self.int(0, a.len - 1);
                name(&a.name).index(int(i))
            }
            2 => name(&self.pick(&s.folded).0),
            3 => name(&self.pick(&s.locals).0),
            4 => int(self.int(-2, 3)),
            _ => name(&self.pick(&s.params).0),
        }
    }

    /// A leaf that is a state variable (never folded by the builder).
    fn state_leaf(&mut self, s: &Scope) -> Option<Expr> {
        if s.ints.is_empty() {
            return None;
        }
        Some(name(&self.pick(&s.ints).name))
    }

    /// An integer expression of nesting depth at most `depth`.
    fn int_expr(&mut self, s: &Scope, depth: u32) -> Expr {
        if depth == 0 || self.chance(0.4) {
            return self.int_leaf(s);
        }
        let d = depth - 1;
        let w = [
            4,                                       // + - *
            2,                                       // / %
            if s.tables.is_empty() { 0 } else { 2 }, // table
            2,                                       // min max abs
            1,                                       // ?:
            if s.int_fn.is_some() { 1 } else { 0 },  // call
            1,                                       // negation
            if self.bitwise { 2 } else { 0 },        // & | ^ ~ << >>
        ];
        match self.weighted(&w) {
            0 => {
                let op = self.pick(&[BinOp::Add, BinOp::Sub, BinOp::Mul]);
                let a = self.int_expr(s, d);
                // Keep products small: one factor is a leaf.
                let b = if op == BinOp::Mul {
                    self.int_leaf(s)
                } else {
                    self.int_expr(s, d)
                };
                bin(op, a, b)
            }
            1 => {
                let op = self.pick(&[BinOp::Div, BinOp::Rem]);
                let a = self.int_expr(s, d);
                let divisor = match self.risk(0.4).then(|| self.state_leaf(s)).flatten() {
                    Some(v) if self.chance(0.5) => v,
                    Some(v) => bin(BinOp::Sub, v, int(self.int(0, 1))),
                    None => int(self.pick(&[1, 2, 3, -2])),
                };
                bin(op, a, divisor)
            }
            2 => {
                let (t, len) = self.pick(&s.tables);
                let e = self.int_expr(s, d);
                let index = match self.risk(0.4).then(|| self.state_leaf(s)).flatten() {
                    // May fall outside the table at run time.
                    Some(v) => bin(BinOp::Add, v, int(self.int(0, 2))),
                    None => bin(BinOp::Rem, call("abs", vec![e]), int(len)),
                };
                name(&t).index(index)
            }
            3 => match self.int(0, 2) {
                0 => call("min", vec![self.int_expr(s, d), self.int_expr(s, d)]),
                1 => call("max", vec![self.int_expr(s, d), self.int_expr(s, d)]),
                _ => call("abs", vec![self.int_expr(s, d)]),
            },
            4 => Expr::Cond(
                Box::new(self.bool_expr(s, d, false)),
                Box::new(self.int_expr(s, d)),
                Box::new(self.int_expr(s, d)),
            ),
            5 => {
                let f = s.int_fn.clone().expect("weighted out");
                call(&f, vec![self.int_expr(s, d)])
            }
            6 => Expr::Unary(UnOp::Neg, Box::new(self.int_leaf(s))),
            _ => self.bitwise_expr(s, d),
        }
    }

    /// A clock constraint `x ~ bound`, sometimes written `bound ~ x`.
    fn clock_constraint(&mut self, s: &Scope) -> Expr {
        let clock = name(&self.pick(&s.clocks));
        let op = self.pick(&CMP[..]);
        let small_var = s
            .ints
            .iter()
            .filter(|v| v.hi <= MODEL_CLOCK_CONSTANT)
            .cloned()
            .collect::<Vec<_>>();
        let bound = if !s.params.is_empty() && self.chance(0.4) {
            name(&self.pick(&s.params).0)
        } else if !small_var.is_empty() && self.chance(0.2) {
            name(&self.pick(&small_var).name)
        } else {
            int(self.int(0, MODEL_CLOCK_CONSTANT))
        };
        if self.chance(0.15) {
            bin(flip(op), bound, clock)
        } else {
            bin(op, clock, bound)
        }
    }

    /// A boolean expression; clock constraints only if `clocks` and any in scope.
    fn bool_expr(&mut self, s: &Scope, depth: u32, clocks: bool) -> Expr {
        let clocks = clocks && !s.clocks.is_empty();
        if depth == 0 || self.chance(0.45) {
            let w = [
                5,                                      // comparison
                if s.bools.is_empty() { 0 } else { 2 }, // bool var
                if clocks { 4 } else { 0 },             // clock constraint
                if s.bool_fn.is_some() { 1 } else { 0 },
                1, // constant
            ];
            return match self.weighted(&w) {
                0 => {
                    let op = self.pick(&CMP[..]);
                    let a = self.int_expr(s, depth.min(1));
                    let b = if self.chance(0.7) {
                        int(self.int(-1, 3))
                    } else {
                        self.int_leaf(s)
                    };
                    bin(op, a, b)
                }
                1 => {
                    let b = name(&self.pick(&s.bools));
                    if self.chance(0.3) {
                        Expr::Unary(UnOp::Not, Box::new(b))
                    } else {
                        b
                    }
                }
                2 => self.clock_constraint(s),
                3 => {
                    let f = s.bool_fn.clone().expect("weighted out");
                    call(&f, vec![self.int_leaf(s)])
                }
                _ => Expr::Bool(self.chance(0.7)),
            };
        }
        let d = depth - 1;
        match self.int(0, 5) {
            0 | 1 => bin(
                BinOp::And,
                self.bool_expr(s, d, clocks),
                self.bool_expr(s, d, clocks),
            ),
            2 => bin(
                BinOp::Or,
                self.bool_expr(s, d, clocks),
                self.bool_expr(s, d, clocks),
            ),
            3 => bin(
                BinOp::Imply,
                self.bool_expr(s, d, clocks),
                self.bool_expr(s, d, clocks),
            ),
            4 => Expr::Unary(UnOp::Not, Box::new(self.bool_expr(s, d, clocks))),
            _ => {
                if !s.bools.is_empty() && self.chance(0.4) {
                    let b = name(&self.pick(&s.bools));
                    bin(
                        self.pick(&[BinOp::Eq, BinOp::Ne]),
                        b,
                        self.bool_expr(s, d, false),
                    )
                } else {
                    let op = self.pick(&CMP[..]);
                    bin(op, self.int_expr(s, d), self.int_expr(s, d))
                }
            }
        }
    }

    /// A guard: mostly one or two simple tests that hold often (a variable
    /// against a value in its range, a clock against a small constant, a
    /// boolean), sometimes an arbitrary boolean expression.
    fn guard(&mut self, s: &Scope) -> Expr {
        if self.chance(0.15) {
            return self.bool_expr(s, 2, true);
        }
        let first = self.simple_test(s, true);
        if self.chance(0.3) {
            let second = self.simple_test(s, true);
            bin(self.pick(&[BinOp::And, BinOp::Or]), first, second)
        } else {
            first
        }
    }

    /// One test that holds often: a variable against a value in its range,
    /// a clock against a small constant (if `clocks`), a boolean, a select
    /// against a variable.
    fn simple_test(&mut self, s: &Scope, clocks: bool) -> Expr {
        let w = [
            if s.ints.is_empty() { 0 } else { 4 },
            if s.clocks.is_empty() || !clocks { 0 } else { 3 },
            if s.bools.is_empty() { 0 } else { 1 },
            if s.locals.is_empty() || s.ints.is_empty() {
                0
            } else {
                1
            },
        ];
        if w.iter().all(|w| *w == 0) {
            return Expr::Bool(true);
        }
        match self.weighted(&w) {
            0 => {
                let v = self.pick(&s.ints);
                let c = self.int(v.lo, v.hi);
                bin(self.pick(&CMP[..]), name(&v.name), int(c))
            }
            1 => self.clock_constraint(s),
            2 => {
                let b = name(&self.pick(&s.bools));
                if self.chance(0.4) {
                    Expr::Unary(UnOp::Not, Box::new(b))
                } else {
                    b
                }
            }
            _ => {
                let (l, _, _) = self.pick(&s.locals);
                let v = self.pick(&s.ints);
                let op = self.pick(&[BinOp::Eq, BinOp::Ne, BinOp::Le]);
                bin(op, name(&l), name(&v.name))
            }
        }
    }

    /// An update to integer variable `v`, safe unless risky.
    fn int_update(&mut self, s: &Scope, target: Expr, lo: i64, hi: i64) -> Vec<Stmt> {
        if self.risk(0.3) {
            return vec![match self.int(0, 4) {
                0 => assign(target, AssignOp::Add, int(1)),
                1 => assign(target, AssignOp::Sub, int(1)),
                2 => assign(target, AssignOp::Mul, int(2)),
                3 => assign(target, AssignOp::Set, self.int_expr(s, 2)),
                _ => {
                    let divisor = self.state_leaf(s).unwrap_or(int(1));
                    assign(target, AssignOp::Set, bin(BinOp::Div, int(hi), divisor))
                }
            }];
        }
        let contains_zero = lo <= 0 && 0 <= hi;
        let w = [
            2,
            6,
            2,
            1,
            if lo == 0 { 1 } else { 0 },
            if contains_zero { 1 } else { 0 },
            1,
        ];
        vec![match self.weighted(&w) {
            0 => assign(target, AssignOp::Set, clamp(self.int_expr(s, 2), lo, hi)),
            1 => {
                let (cmp, op, bound, wrap) = if self.chance(0.5) {
                    (BinOp::Lt, AssignOp::Add, hi, lo)
                } else {
                    (BinOp::Gt, AssignOp::Sub, lo, hi)
                };
                let otherwise = if self.chance(0.4) {
                    vec![assign(target.clone(), AssignOp::Set, int(wrap))]
                } else {
                    vec![]
                };
                if_stmt(
                    bin(cmp, target.clone(), int(bound)),
                    vec![assign(target, op, int(1))],
                    otherwise,
                )
            }
            2 => {
                let c = Expr::Cond(
                    Box::new(self.bool_expr(s, 1, false)),
                    Box::new(int(self.int(lo, hi))),
                    Box::new(int(self.int(lo, hi))),
                );
                assign(target, AssignOp::Set, c)
            }
            3 => assign(target, AssignOp::Set, int(self.int(lo, hi))),
            4 => {
                let e = call("abs", vec![self.int_expr(s, 2)]);
                assign(target, AssignOp::Set, bin(BinOp::Rem, e, int(hi + 1)))
            }
            5 => {
                // Toward zero, or negated when the range is symmetric.
                if lo == -hi && self.chance(0.3) {
                    assign(target, AssignOp::Mul, int(-1))
                } else {
                    let op = self.pick(&[AssignOp::Div, AssignOp::Rem]);
                    assign(target, op, int(self.int(1, 3)))
                }
            }
            _ => {
                let e = self.int_expr(s, 2);
                let in_range = bin(
                    BinOp::And,
                    bin(BinOp::Ge, e.clone(), int(lo)),
                    bin(BinOp::Le, e.clone(), int(hi)),
                );
                if_stmt(in_range, vec![assign(target, AssignOp::Set, e)], vec![])
            }
        }]
    }

    /// An index into an array of `len` elements, safe unless risky.
    fn index(&mut self, s: &Scope, len: i64) -> Expr {
        if self.risk(0.3) {
            if let Some(v) = self.state_leaf(s) {
                return v;
            }
        }
        let in_range: Vec<_> = s
            .locals
            .iter()
            .chain(&s.folded)
            .filter(|(_, lo, hi)| *lo >= 0 && *hi < len)
            .cloned()
            .collect();
        match self.int(0, 2) {
            0 if !in_range.is_empty() => name(&self.pick(&in_range).0),
            1 => bin(BinOp::Rem, call("abs", vec![self.int_expr(s, 1)]), int(len)),
            _ => int(self.int(0, len - 1)),
        }
    }

    /// A few statements of an update (or of a function body).
    fn stmts(&mut self, s: &Scope, count: usize, depth: u32) -> Vec<Stmt> {
        let mut out = Vec::new();
        for _ in 0..count {
            out.extend(self.stmt(s, depth));
        }
        out
    }

    fn stmt(&mut self, s: &Scope, depth: u32) -> Vec<Stmt> {
        let w = [
            if s.ints.is_empty() { 0 } else { 8 },
            if s.arrays.is_empty() { 0 } else { 2 },
            if s.bools.is_empty() { 0 } else { 3 },
            if s.clocks.is_empty() { 0 } else { 4 },
            if depth > 0 { 2 } else { 0 },
            if s.ints.is_empty() { 0 } else { 1 },
            if s.effect_fn.is_some() { 2 } else { 0 },
            if s.arrays.is_empty() { 0 } else { 1 },
            if self.loops && depth > 0 && !s.ints.is_empty() {
                2
            } else {
                0
            },
        ];
        if w.iter().all(|w| *w == 0) {
            return vec![];
        }
        match self.weighted(&w) {
            0 => {
                let v = self.pick(&s.ints);
                self.int_update(s, name(&v.name), v.lo, v.hi)
            }
            1 => {
                let a = self.pick(&s.arrays);
                let index = self.index(s, a.len);
                self.int_update(s, name(&a.name).index(index), a.lo, a.hi)
            }
            2 => {
                let b = name(&self.pick(&s.bools));
                let value = if self.chance(0.3) {
                    Expr::Unary(UnOp::Not, Box::new(b.clone()))
                } else {
                    self.bool_expr(s, 1, true)
                };
                vec![assign(b, AssignOp::Set, value)]
            }
            3 if self.beyond_uppaal && self.chance(0.2) => {
                // A clock copy `x = y + d` (a negative `d` is a fault).
                let (c, from) = (name(&self.pick(&s.clocks)), name(&self.pick(&s.clocks)));
                let value = match self.int(0, 3) {
                    0 => from,
                    1 => bin(BinOp::Add, from, int(self.int(1, 2))),
                    2 => bin(BinOp::Add, int(1), from),
                    _ => match self.risk(0.5).then(|| self.state_leaf(s)).flatten() {
                        Some(v) => bin(BinOp::Add, from, bin(BinOp::Sub, v, int(1))),
                        None => from,
                    },
                };
                vec![assign(c, AssignOp::Set, value)]
            }
            3 => {
                let c = name(&self.pick(&s.clocks));
                let value = match self.risk(0.3).then(|| self.state_leaf(s)).flatten() {
                    // Negative when the variable is at 0 or below.
                    Some(v) => bin(BinOp::Sub, v, int(1)),
                    None if self.chance(0.75) => int(0),
                    None => int(self.int(1, 2)),
                };
                vec![assign(c, AssignOp::Set, value)]
            }
            4 => {
                let cond = self.bool_expr(s, 1, true);
                let n = self.int(1, 2) as usize;
                let then = self.stmts(s, n, depth - 1);
                let m = self.int(0, 1) as usize;
                let otherwise = self.stmts(s, m, depth - 1);
                vec![if_stmt(cond, then, otherwise)]
            }
            5 => {
                let v = self.pick(&s.ints);
                let value = self.int_expr(s, 2);
                vec![
                    Stmt::Let {
                        name: "tmp".into(),
                        value,
                    },
                    assign(
                        name(&v.name),
                        AssignOp::Set,
                        clamp(bin(BinOp::Add, name("tmp"), int(1)), v.lo, v.hi),
                    ),
                ]
            }
            6 => {
                let f = s.effect_fn.clone().expect("weighted out");
                vec![Stmt::Call(f, vec![])]
            }
            8 => self.while_loop(s, depth),
            _ => {
                let a = self.pick(&s.arrays);
                let elem = name(&a.name).index(name("j"));
                let value = clamp(bin(BinOp::Add, elem.clone(), int(1)), a.lo, a.hi);
                vec![Stmt::For {
                    name: "j".into(),
                    lo: int(0),
                    hi: int(a.len - 1),
                    body: vec![assign(elem, AssignOp::Set, value)],
                }]
            }
        }
    }
}

impl Gen<'_> {
    /// `a & b`, `a | b`, `a ^ b`, `~a` or a shift of a leaf by 0 to 2 (when
    /// risky, by a variable, which may be negative: a fault).
    fn bitwise_expr(&mut self, s: &Scope, d: u32) -> Expr {
        match self.int(0, 3) {
            0 => {
                let op = self.pick(&[BinOp::BitAnd, BinOp::BitOr, BinOp::BitXor]);
                bin(op, self.int_expr(s, d), self.int_expr(s, d))
            }
            1 => Expr::Unary(UnOp::BitNot, Box::new(self.int_expr(s, d))),
            _ => {
                let op = self.pick(&[BinOp::Shl, BinOp::Shr]);
                let amount = match self.risk(0.3).then(|| self.state_leaf(s)).flatten() {
                    Some(v) => v,
                    None => int(self.int(0, 2)),
                };
                bin(op, self.int_leaf(s), amount)
            }
        }
    }

    /// A `while` or `do … while` loop that ends: a local counter `k<depth>`
    /// (one name per nesting depth, so that an inner loop's counter does not
    /// shadow the outer one's) counts up to a variable's value or a
    /// constant, both at most 3, around a random body. When risky, a loop
    /// that changes nothing and so never ends where its condition holds,
    /// which is a fault (the iteration bound) in both engines.
    fn while_loop(&mut self, s: &Scope, depth: u32) -> Vec<Stmt> {
        // Counting up to a variable of a range at the edges of `i64` would
        // take as many iterations: only small ones bound loops.
        let small: Vec<IntVar> = s
            .ints
            .iter()
            .filter(|v| v.lo >= -3 && v.hi <= 3)
            .cloned()
            .collect();
        if small.is_empty() {
            return self.stmts(s, 1, depth - 1);
        }
        let v = self.pick(&small);
        if self.risk(0.15) {
            let cond = bin(BinOp::Gt, name(&v.name), int(v.hi - 1));
            return vec![Stmt::While {
                cond,
                body: vec![],
                do_while: false,
            }];
        }
        let k = format!("k{depth}");
        let bound = if self.chance(0.6) {
            name(&v.name)
        } else {
            int(self.int(0, 3))
        };
        let n = self.int(1, 2) as usize;
        let mut body = self.stmts(s, n, depth - 1);
        body.push(assign(
            name(&k),
            AssignOp::Set,
            bin(BinOp::Add, name(&k), int(1)),
        ));
        vec![
            Stmt::Let {
                name: k.clone(),
                value: int(0),
            },
            Stmt::While {
                cond: bin(BinOp::Lt, name(&k), bound),
                body,
                do_while: self.chance(0.3),
            },
        ]
    }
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

/// A template being generated, with how many processes instantiate it.
struct Draft {
    desc: TemplateDesc,
    instances: Vec<Vec<i64>>,
}

/// Tracks the product of domain sizes against the budget.
struct Budget {
    product: u64,
    limit: u64,
}

impl Budget {
    /// Multiplies in `factor` if that stays within the limit.
    fn take(&mut self, factor: u64) -> bool {
        match self.product.checked_mul(factor) {
            Some(p) if p <= self.limit => {
                self.product = p;
                true
            }
            _ => false,
        }
    }
}

const INT_RANGES: [(i64, i64); 5] = [(0, 3), (-2, 2), (0, 2), (0, 1), (1, 3)];

/// Ranges at the edges of `i64` ([`GenConfig::edges`]): at its ends, and
/// around `√i64::MAX ≈ 3037000499.98` (where squares overflow) and `2^62`
/// (where doubling does).
const EDGE_RANGES: [(i64, i64); 6] = [
    (i64::MAX - 2, i64::MAX),
    (i64::MIN, i64::MIN + 2),
    (3_037_000_499, 3_037_000_501),
    (-3_037_000_501, -3_037_000_499),
    ((1 << 62) - 1, (1 << 62) + 1),
    (-(1 << 62) - 1, -(1 << 62) + 1),
];

/// Constants at the edges of `i64` ([`GenConfig::edges`]): initial values
/// of the variable over all of `i64`, so that they reach the arithmetic at
/// run time (the builder rejects a constant subexpression that overflows).
const EDGE_CONSTANTS: [i64; 8] = [
    i64::MAX,
    i64::MIN,
    i64::MIN + 1,
    3_037_000_500,
    -3_037_000_500,
    1 << 62,
    -(1 << 62),
    (1 << 32) + 1,
];

/// How many receivers a broadcast at the capacity edge has
/// ([`GenConfig::edges`]): more than 16 make more receiver subsets than the
/// symbolic encoder may enumerate.
const MANY_RECEIVERS: [i64; 3] = [3, 9, 17];

/// Generates a random network (see the module docs of [`crate::testing`]).
pub fn gen_network(rng: &mut StdRng, config: &GenConfig) -> NetDesc {
    let risky = rng.random_bool(config.fault_probability.clamp(0.0, 1.0));
    let mut g = Gen {
        rng,
        risky,
        beyond_uppaal: config.beyond_uppaal,
        loops: config.loops,
        bitwise: config.bitwise,
        edges: config.edges,
    };
    let mut net = NetDesc::default();

    // Processes: 1–3, possibly two or three instances of a template `P(pid)`.
    let n_proc = g.int(1, 3);
    let mut drafts: Vec<Draft> = Vec::new();
    let mut plain = n_proc;
    let location_count = |g: &mut Gen<'_>| [1, 2, 3, 4][g.weighted(&[1, 4, 4, 2])];
    if n_proc >= 2 && g.chance(0.6) {
        let n_inst = if n_proc == 3 && g.chance(0.5) { 3 } else { 2 };
        let base = g.int(0, 1);
        let hi = base + n_inst - 1;
        let locations = location_count(&mut g);
        drafts.push(Draft {
            desc: template("P", vec![("pid".into(), base, hi)], locations),
            instances: (base..=hi).map(|v| vec![v]).collect(),
        });
        plain -= n_inst;
    }
    for name in ["Q", "R", "S"].iter().take(plain as usize) {
        let locations = location_count(&mut g);
        drafts.push(Draft {
            desc: template(name, vec![], locations),
            instances: vec![vec![]],
        });
    }
    let clock_values = (QUERY_CLOCK_CONSTANT + 2) as u64;
    let mut budget = Budget {
        product: 1,
        limit: config.state_budget,
    };
    for d in &drafts {
        let per = (d.desc.locations.len() as u64).pow(d.instances.len() as u32);
        budget.product = budget.product.saturating_mul(per);
    }

    // Clocks: up to two clock instances, global or local.
    let mut clock_slots = [0, 1, 2][g.weighted(&[2, 5, 4])];
    let mut global_clocks = vec![];
    for name in ["x", "y"] {
        if clock_slots == 0 {
            break;
        }
        let local = g
            .chance(0.4)
            .then(|| g.int(0, drafts.len() as i64 - 1) as usize);
        match local {
            Some(t) if drafts[t].instances.len() <= clock_slots => {
                let m = drafts[t].instances.len();
                if budget.take(clock_values.pow(m as u32)) {
                    let local_name = if name == "x" { "z" } else { "w" };
                    drafts[t].desc.decls.push(DeclDesc::Clock {
                        name: local_name.into(),
                    });
                    clock_slots -= m;
                }
            }
            _ => {
                if budget.take(clock_values) {
                    net.decls.push(DeclDesc::Clock { name: name.into() });
                    global_clocks.push(name.to_string());
                    clock_slots -= 1;
                }
            }
        }
    }

    // Integers: up to three scalar integer instances, a boolean, an array.
    let mut int_slots = [0, 1, 2, 3][g.weighted(&[1, 3, 4, 3])];
    for (global_name, local_name) in [("a", "k"), ("b", "m"), ("n", "r")] {
        if int_slots == 0 {
            break;
        }
        let (mut lo, mut hi) = if g.edges && g.chance(0.4) {
            g.pick(&EDGE_RANGES)
        } else {
            g.pick(&INT_RANGES)
        };
        let local = g
            .chance(0.3)
            .then(|| g.int(0, drafts.len() as i64 - 1) as usize);
        let m = local.map_or(1, |t| drafts[t].instances.len());
        if m > int_slots {
            continue;
        }
        let size = |lo: i64, hi: i64| ((hi - lo + 1) as u64).pow(m as u32); // narrow ranges only
        if !budget.take(size(lo, hi)) {
            (lo, hi) = (0, 1);
            if !budget.take(size(lo, hi)) {
                continue;
            }
        }
        let init = if g.chance(0.6) && lo <= 0 && 0 <= hi {
            0
        } else {
            g.int(lo, hi)
        };
        match local {
            Some(t) => drafts[t].desc.decls.push(DeclDesc::Int {
                name: local_name.into(),
                lo,
                hi,
                init,
            }),
            None => net.decls.push(DeclDesc::Int {
                name: global_name.into(),
                lo,
                hi,
                init,
            }),
        }
        int_slots -= m;
    }
    if g.chance(0.5) {
        let local = g
            .chance(0.3)
            .then(|| g.int(0, drafts.len() as i64 - 1) as usize);
        let m = local.map_or(1, |t| drafts[t].instances.len());
        if budget.take(2u64.pow(m as u32)) {
            let init = g.chance(0.3);
            match local {
                Some(t) => drafts[t].desc.decls.push(DeclDesc::Bool {
                    name: "done".into(),
                    init,
                }),
                None => net.decls.push(DeclDesc::Bool {
                    name: "f".into(),
                    init,
                }),
            }
        }
    }
    if g.chance(0.2) && budget.take(4) {
        let init = vec![g.int(0, 1), 0];
        net.decls.push(DeclDesc::IntArray {
            name: "arr".into(),
            lo: 0,
            hi: 1,
            init,
        });
    }

    // At the edges: a variable over all of `i64` (it takes the few values
    // its writers compute, see `Scope::wide`) and a broadcast to many
    // receivers, instances of a one-location template `Rx(pid)`, each with
    // one receiving edge (added with the other syncs below).
    if g.edges && g.chance(0.8) && budget.take(4) {
        let init = g.pick(&EDGE_CONSTANTS);
        net.decls.push(DeclDesc::Int {
            name: "wide".into(),
            lo: i64::MIN,
            hi: i64::MAX,
            init,
        });
    }
    let many = (g.edges && g.chance(0.4)).then(|| {
        let n = g.pick(&MANY_RECEIVERS);
        drafts.push(Draft {
            desc: template("Rx", vec![("pid".into(), 0, n - 1)], 1),
            instances: (0..n).map(|v| vec![v]).collect(),
        });
        net.decls.push(DeclDesc::Channel {
            name: "many".into(),
            kind: ChannelKind::BROADCAST,
        });
        drafts.len() - 1
    });

    // Parameters: one or two, small ranges within the clock constants.
    if config.parameters {
        for name in ["PA", "PB"] {
            let (lo, hi) = g.pick(&[(0, 1), (1, 2), (0, 2), (1, 3)]);
            if (name == "PA" || g.chance(0.5)) && budget.take((hi - lo + 1) as u64) {
                net.decls.push(DeclDesc::Param {
                    name: name.into(),
                    lo,
                    hi,
                });
            }
        }
    }

    // Constants, a table, channels.
    if g.chance(0.3) {
        net.decls.push(DeclDesc::Const {
            name: "K".into(),
            value: g.int(1, 2),
        });
    }
    if g.chance(0.5) {
        let len = g.int(3, 4);
        let values = (0..len).map(|_| g.int(0, 3)).collect();
        net.decls.push(DeclDesc::Table {
            name: "T".into(),
            values,
        });
    }
    let kinds = [
        ChannelKind::BINARY,
        ChannelKind::BROADCAST,
        ChannelKind::URGENT,
        ChannelKind::URGENT_BROADCAST,
    ];
    for (name, kind, p) in [
        ("c", ChannelKind::BINARY, 0.6),
        ("bc", ChannelKind::BROADCAST, 0.4),
        ("uc", ChannelKind::URGENT, 0.3),
        ("ubc", ChannelKind::URGENT_BROADCAST, 0.15),
        ("rc", ChannelKind::RENDEZVOUS, 0.2),
    ] {
        if kind.rendezvous && !g.beyond_uppaal {
            continue;
        }
        if g.chance(p) {
            net.decls.push(DeclDesc::Channel {
                name: name.into(),
                kind,
            });
        }
    }
    if g.chance(0.35) {
        let kind = g.pick(&kinds);
        net.decls.push(DeclDesc::ChannelArray {
            name: "ca".into(),
            kind,
            len: 2,
        });
    }

    // Functions over the globals.
    let globals = global_scope(&net);
    let mut fn_scope = globals.clone();
    fn_scope.locals.push(("v".into(), -3, 3));
    if g.chance(0.3) {
        let body = int_function_body(&mut g, &fn_scope);
        net.decls.push(DeclDesc::Function {
            name: "fi".into(),
            params: vec![("v".into(), Type::Int)],
            returns: Some(Type::Int),
            body,
        });
    }
    if g.chance(0.2) {
        let cond = g.bool_expr(&fn_scope, 2, false);
        net.decls.push(DeclDesc::Function {
            name: "fb".into(),
            params: vec![("v".into(), Type::Int)],
            returns: Some(Type::Bool),
            body: vec![Stmt::Return(Some(cond))],
        });
    }
    if !globals.ints.is_empty() && g.chance(0.25) {
        let mut s = global_scope(&net);
        s.clocks.clear(); // keep clock resets on edges, where they are visible
        let n = g.int(1, 2) as usize;
        let body = g.stmts(&s, n, 1);
        net.decls.push(DeclDesc::Function {
            name: "bump".into(),
            params: vec![],
            returns: None,
            body,
        });
    }
    let globals = global_scope(&net);

    // Locations and edges of each template.
    let channels: Vec<(String, ChannelKind, Option<u32>)> = net
        .decls
        .iter()
        .filter_map(|d| match d {
            DeclDesc::Channel { name, kind } => Some((name.clone(), *kind, None)),
            DeclDesc::ChannelArray { name, kind, len } => Some((name.clone(), *kind, Some(*len))),
            _ => None,
        })
        .collect();
    let scopes: Vec<Scope> = drafts
        .iter()
        .map(|d| template_scope(&globals, &d.desc))
        .collect();
    for (d, s) in drafts.iter_mut().zip(&scopes) {
        locations(&mut g, s, &mut d.desc);
        // A backbone L0 -> L1 -> ... -> L0, so every location can matter,
        // then a few edges anywhere.
        let n = d.desc.locations.len();
        for k in 0..n {
            let target = d.desc.locations[(k + 1) % n].name.clone();
            let source = d.desc.locations[k].name.clone();
            let e = edge(&mut g, s, &d.desc, source, Some(target), None);
            d.desc.edges.push(e);
        }
        for _ in 0..g.int(0, 2) {
            let source = g.pick(&d.desc.locations).name;
            let e = edge(&mut g, s, &d.desc, source, None, None);
            d.desc.edges.push(e);
        }
    }
    if !channels.is_empty() {
        for _ in 0..g.int(1, 3) {
            let (ch, kind, len) = g.pick(&channels);
            // A rendezvous of two or three (every process with a `rc?` edge).
            let receivers = if kind.rendezvous {
                g.int(1, 2)
            } else if kind.broadcast {
                g.int(0, 2)
            } else {
                1
            };
            // The many receivers of `many` (the last draft) keep to it.
            let drafted = drafts.len() - usize::from(many.is_some());
            let sender = g.int(0, drafted as i64 - 1) as usize;
            let mut parties = vec![(sender, Direction::Send)];
            for _ in 0..receivers {
                // Prefer another process: a binary sync needs two.
                let mut r = g.int(0, drafted as i64 - 1) as usize;
                if r == sender && drafts[r].instances.len() == 1 && drafted > 1 {
                    r = (r + 1) % drafted;
                }
                parties.push((r, Direction::Receive));
            }
            for (t, dir) in parties {
                let s = &scopes[t];
                let mut selects = vec![];
                let chan = match len {
                    None => name(&ch),
                    Some(len) => {
                        let idx = if g.chance(0.35) {
                            selects.push(("i".to_string(), 0, len as i64 - 1));
                            name("i")
                        } else {
                            g.index(s, len as i64)
                        };
                        name(&ch).index(idx)
                    }
                };
                let source = g.pick(&drafts[t].desc.locations).name;
                let mut e = edge(&mut g, s, &drafts[t].desc, source, None, Some(selects));
                e.sync = Some((chan, dir));
                drafts[t].desc.edges.push(e);
            }
        }
    }

    if let Some(rx) = many {
        let senders: Vec<usize> = (0..drafts.len()).filter(|t| *t != rx).collect();
        if !senders.is_empty() {
            let t = g.pick(&senders);
            let source = g.pick(&drafts[t].desc.locations).name;
            let mut e = edge(
                &mut g,
                &scopes[t],
                &drafts[t].desc,
                source,
                None,
                Some(vec![]),
            );
            e.sync = Some((name("many"), Direction::Send));
            drafts[t].desc.edges.push(e);
        }
        let source = drafts[rx].desc.locations[0].name.clone();
        let mut e = edge(
            &mut g,
            &scopes[rx],
            &drafts[rx].desc,
            source,
            None,
            Some(vec![]),
        );
        e.sync = Some((name("many"), Direction::Receive));
        drafts[rx].desc.edges.push(e);
    }

    // Stopwatches last, so that the rest of the network does not depend on
    // whether they are drawn.
    if config.stopwatches {
        for (d, s) in drafts.iter_mut().zip(&scopes) {
            for l in &mut d.desc.locations {
                if !s.clocks.is_empty() && g.chance(0.3) {
                    l.stopped.push(g.pick(&s.clocks));
                }
            }
        }
    }

    // Priorities last too: channels one level below, at or above the
    // default, templates at level 0 or 1.
    if config.priorities {
        let mut groups = vec![Vec::new(), vec!["default".to_string()], Vec::new()];
        for d in &net.decls {
            if let DeclDesc::Channel { name, .. } | DeclDesc::ChannelArray { name, .. } = d {
                match g.int(0, 2) {
                    0 => groups[0].push(name.clone()),
                    2 => groups[2].push(name.clone()),
                    _ => {}
                }
            }
        }
        net.channel_priorities = groups;
        let mut levels = vec![Vec::new(), Vec::new()];
        for d in &drafts {
            levels[g.int(0, 1) as usize].push(d.desc.name.clone());
        }
        net.process_priorities = levels;
    }

    for d in drafts {
        for args in &d.instances {
            net.system.push(InstanceDesc {
                template: d.desc.name.clone(),
                args: args.clone(),
            });
        }
        net.templates.push(d.desc);
    }
    net
}

fn template(name: &str, params: Vec<(String, i64, i64)>, locations: usize) -> TemplateDesc {
    TemplateDesc {
        name: name.into(),
        params,
        decls: vec![],
        locations: (0..locations)
            .map(|i| LocationDesc {
                name: format!("L{i}"),
                kind: LocationKind::Normal,
                invariant: None,
                stopped: Vec::new(),
                also_initial: false,
            })
            .collect(),
        edges: vec![],
    }
}

/// The names every template sees: the globals.
fn global_scope(net: &NetDesc) -> Scope {
    let mut s = Scope::default();
    add_decls(&mut s, &net.decls);
    s
}

fn add_decls(s: &mut Scope, decls: &[DeclDesc]) {
    for d in decls {
        match d {
            DeclDesc::Const { name, value } => s.folded.push((name.clone(), *value, *value)),
            DeclDesc::Param { name, lo, hi } => s.params.push((name.clone(), *lo, *hi)),
            DeclDesc::Int { name, lo, hi, .. } if (*lo, *hi) == (i64::MIN, i64::MAX) => {
                s.wide.push(name.clone())
            }
            DeclDesc::Int { name, lo, hi, .. } => s.ints.push(IntVar {
                name: name.clone(),
                lo: *lo,
                hi: *hi,
            }),
            DeclDesc::Bool { name, .. } => s.bools.push(name.clone()),
            DeclDesc::IntArray { name, lo, hi, init } => s.arrays.push(ArrayVar {
                name: name.clone(),
                lo: *lo,
                hi: *hi,
                len: init.len() as i64,
            }),
            DeclDesc::Clock { name } => s.clocks.push(name.clone()),
            DeclDesc::Table { name, values } => s.tables.push((name.clone(), values.len() as i64)),
            DeclDesc::Channel { .. } | DeclDesc::ChannelArray { .. } => {}
            DeclDesc::Function { name, returns, .. } => match returns {
                Some(Type::Int) => s.int_fn = Some(name.clone()),
                Some(Type::Bool) => s.bool_fn = Some(name.clone()),
                None => s.effect_fn = Some(name.clone()),
            },
        }
    }
}

fn template_scope(globals: &Scope, t: &TemplateDesc) -> Scope {
    let mut s = globals.clone();
    add_decls(&mut s, &t.decls);
    s.folded.extend(t.params.iter().cloned());
    s
}

fn int_function_body(g: &mut Gen<'_>, s: &Scope) -> Vec<Stmt> {
    let v = || name("v");
    match g.int(0, 3) {
        0 => vec![Stmt::Return(Some(bin(
            BinOp::Add,
            bin(BinOp::Rem, call("abs", vec![v()]), int(3)),
            int(1),
        )))],
        1 => {
            let t = || name("t");
            let mut body = vec![
                Stmt::Let {
                    name: "t".into(),
                    value: bin(BinOp::Mul, v(), int(2)),
                },
                if_stmt(
                    bin(BinOp::Gt, t(), int(2)),
                    vec![Stmt::Return(Some(bin(BinOp::Sub, t(), int(2))))],
                    vec![],
                ),
            ];
            // Without the final `return`, a call with t <= 2 is a model error.
            if !g.risk(0.5) {
                body.push(Stmt::Return(Some(t())));
            }
            body
        }
        2 if !s.ints.is_empty() => {
            let w = g.pick(&s.ints);
            vec![Stmt::Return(Some(clamp(
                bin(BinOp::Add, v(), name(&w.name)),
                w.lo,
                w.hi,
            )))]
        }
        _ => vec![Stmt::Return(Some(g.int_expr(s, 2)))],
    }
}

/// Kinds and invariants of a template's locations.
fn locations(g: &mut Gen<'_>, s: &Scope, t: &mut TemplateDesc) {
    for (i, l) in t.locations.iter_mut().enumerate() {
        let weights: &[u32] = if i == 0 { &[17, 2, 1] } else { &[14, 3, 3] };
        l.kind = [
            LocationKind::Normal,
            LocationKind::Urgent,
            LocationKind::Committed,
        ][g.weighted(weights)];
        // Now and then a second initial location (several initial states).
        l.also_initial = i > 0 && g.beyond_uppaal && g.chance(0.03);
        if s.clocks.is_empty() || !g.chance(0.45) {
            continue;
        }
        let clock = name(&g.pick(&s.clocks));
        let bound = match g.risk(0.3).then(|| g.state_leaf(s)).flatten() {
            Some(v) => bin(BinOp::Div, int(MODEL_CLOCK_CONSTANT), v),
            None => int(g.int(1, MODEL_CLOCK_CONSTANT)),
        };
        let op = if g.chance(0.8) { BinOp::Le } else { BinOp::Lt };
        let mut inv = bin(op, clock, bound);
        if g.chance(0.2) {
            inv = bin(BinOp::And, inv, g.simple_test(s, false));
        }
        l.invariant = Some(inv);
    }
}

/// An edge from `source` to `target` (random if `None`); `selects` given
/// for sync edges (which choose their own), generated otherwise. An edge
/// leaving a location whose invariant bounds a clock usually waits for it
/// and resets it; one entering such a location usually resets it too, so
/// that invariants bound time rather than lock it.
fn edge(
    g: &mut Gen<'_>,
    s: &Scope,
    t: &TemplateDesc,
    source: String,
    target: Option<String>,
    selects: Option<Vec<(String, i64, i64)>>,
) -> EdgeDesc {
    let target = target.unwrap_or_else(|| g.pick(&t.locations).name);
    let sync_edge = selects.is_some();
    let selects = selects.unwrap_or_else(|| {
        if g.edges && g.chance(0.1) {
            vec![("i".into(), i64::MAX - 1, i64::MAX)]
        } else if g.edges && g.chance(0.1) {
            vec![("i".into(), i64::MIN, i64::MIN + 2)]
        } else if g.chance(0.15) {
            vec![("i".into(), 0, 1)]
        } else {
            vec![]
        }
    });
    let mut s = s.clone();
    s.locals
        .extend(selects.iter().map(|(n, lo, hi)| (n.clone(), *lo, *hi)));
    let bounded = |name: &str| {
        t.locations
            .iter()
            .find(|l| l.name == name)
            .and_then(|l| l.invariant.as_ref())
            .and_then(bounded_clock)
    };
    let mut guard = g
        .chance(if sync_edge { 0.4 } else { 0.6 })
        .then(|| g.guard(&s));
    let mut update = Vec::new();
    if let Some((clock, bound)) = bounded(&source) {
        if g.chance(0.5) {
            let wait = bin(BinOp::Ge, name(&clock), int(g.int(0, bound)));
            guard = Some(match guard {
                Some(other) => bin(BinOp::And, wait, other),
                None => wait,
            });
        }
        if g.chance(0.6) {
            update.push(assign(name(&clock), AssignOp::Set, int(0)));
        }
    }
    if let Some((clock, _)) = bounded(&target) {
        let reset = assign(name(&clock), AssignOp::Set, int(0));
        if !update.contains(&reset) && g.chance(0.6) {
            update.push(assign(name(&clock), AssignOp::Set, int(0)));
        }
    }
    let n = [0, 1, 2, 3][g.weighted(&[2, 4, 3, 1])];
    update.extend(g.stmts(&s, n, 1));
    if !s.wide.is_empty() && g.chance(0.3) {
        let target = name(&g.pick(&s.wide));
        let value = g.int_expr(&s, 2);
        update.push(assign(target, AssignOp::Set, value));
    }
    EdgeDesc {
        source,
        target,
        selects,
        guard,
        sync: None,
        update,
    }
}

/// The clock an invariant bounds from above, with the bound: `x <= c` or
/// `x < c` with a constant `c` (first conjunct).
fn bounded_clock(inv: &Expr) -> Option<(String, i64)> {
    match inv {
        Expr::Binary(BinOp::And, a, _) => bounded_clock(a),
        Expr::Binary(op @ (BinOp::Le | BinOp::Lt), x, c) => match (&**x, &**c) {
            (Expr::Name(p), Expr::Int(c)) if p.process.is_none() => {
                Some((p.name.clone(), if *op == BinOp::Lt { c - 1 } else { *c }))
            }
            _ => None,
        },
        _ => None,
    }
}
