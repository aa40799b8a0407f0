//! The surface syntax tree: expressions, statements and queries, by name.
//!
//! This tree is what every front end produces — the text parser of this
//! module, the `network!` macro, importers — and what the model builder and
//! the query resolver consume. Names are unresolved strings here; resolving
//! them against a network (and checking types) happens in `model` and `ctl`.

use std::fmt;

/// A reference to a process in a query: `C`, `P(1)` or `Left`.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct ProcRef {
    /// The automaton, template or instance name.
    pub name: String,
    /// Template arguments, empty for a plain name: integer literals, or
    /// names of constants and quantified variables (`P(i).cs` under
    /// `forall (i : id_t)`), which must be constant when resolved.
    pub args: Vec<Expr>,
}

/// A possibly qualified name: `x`, `C.unwanted`, `P(2).x`.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct Path {
    /// The process qualifier; `None` for a plain name.
    pub process: Option<ProcRef>,
    /// The name itself.
    pub name: String,
}

impl Path {
    /// A plain, unqualified name.
    pub fn plain(name: impl Into<String>) -> Self {
        Path {
            process: None,
            name: name.into(),
        }
    }
}

/// Unary operators.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum UnOp {
    /// Arithmetic negation `-e`.
    Neg,
    /// Boolean negation `!e` / `not e`.
    Not,
    /// Bitwise complement `~e` of a 64-bit two's-complement integer.
    BitNot,
}

/// Binary operators of expressions.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum BinOp {
    /// `+`
    Add,
    /// `-`
    Sub,
    /// `*`
    Mul,
    /// `/`, truncating toward zero.
    Div,
    /// `%`, with the sign of the dividend.
    Rem,
    /// `<`
    Lt,
    /// `<=`
    Le,
    /// `==`
    Eq,
    /// `!=`
    Ne,
    /// `>=`
    Ge,
    /// `>`
    Gt,
    /// `&&` / `and`, short-circuit.
    And,
    /// `||` / `or`, short-circuit.
    Or,
    /// `imply` / `->`, short-circuit: `a imply b` is `!a || b`.
    Imply,
    /// `<<`: `a * 2^b`; `b` must be in `0..=63`.
    Shl,
    /// `>>`: arithmetic shift, `a / 2^b` rounded down; `b` must be in `0..=63`.
    Shr,
    /// `&`, bitwise and of two's-complement integers.
    BitAnd,
    /// `|`, bitwise or.
    BitOr,
    /// `^`, bitwise exclusive or.
    BitXor,
}

impl BinOp {
    /// Whether the operator compares two integers.
    pub fn is_comparison(self) -> bool {
        matches!(
            self,
            BinOp::Lt | BinOp::Le | BinOp::Eq | BinOp::Ne | BinOp::Ge | BinOp::Gt
        )
    }

    /// Whether the operator combines two booleans.
    pub fn is_logical(self) -> bool {
        matches!(self, BinOp::And | BinOp::Or | BinOp::Imply)
    }

    /// Whether the operator is integer arithmetic.
    pub fn is_arithmetic(self) -> bool {
        matches!(
            self,
            BinOp::Add | BinOp::Sub | BinOp::Mul | BinOp::Div | BinOp::Rem
        )
    }

    /// Whether the operator is a shift or a bitwise operation on integers.
    pub fn is_bitwise(self) -> bool {
        matches!(
            self,
            BinOp::Shl | BinOp::Shr | BinOp::BitAnd | BinOp::BitOr | BinOp::BitXor
        )
    }

    /// The operator's spelling in the text syntax.
    pub fn symbol(self) -> &'static str {
        match self {
            BinOp::Add => "+",
            BinOp::Sub => "-",
            BinOp::Mul => "*",
            BinOp::Div => "/",
            BinOp::Rem => "%",
            BinOp::Lt => "<",
            BinOp::Le => "<=",
            BinOp::Eq => "==",
            BinOp::Ne => "!=",
            BinOp::Ge => ">=",
            BinOp::Gt => ">",
            BinOp::And => "&&",
            BinOp::Or => "||",
            BinOp::Imply => "imply",
            BinOp::Shl => "<<",
            BinOp::Shr => ">>",
            BinOp::BitAnd => "&",
            BinOp::BitOr => "|",
            BinOp::BitXor => "^",
        }
    }
}

/// An expression, by name. Integers and booleans share one tree; the
/// resolver assigns types.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub enum Expr {
    /// An integer literal.
    Int(i64),
    /// `true` or `false`.
    Bool(bool),
    /// A variable, constant, clock, parameter, local or (in queries) location.
    Name(Path),
    /// Indexing `base[index]` of an array, table or channel array.
    Index(Box<Expr>, Box<Expr>),
    /// A call `f(args)`; also `min`, `max` and `abs`.
    Call(String, Vec<Expr>),
    /// A unary operation.
    Unary(UnOp, Box<Expr>),
    /// A binary operation.
    Binary(BinOp, Box<Expr>, Box<Expr>),
    /// The conditional `c ? a : b`, short-circuit.
    Cond(Box<Expr>, Box<Expr>, Box<Expr>),
    /// `forall (var : range) body`, `exists (..) body` or `sum (..) body`:
    /// the conjunction, disjunction or sum of `body` over every value of
    /// `var` in a range with constant bounds.
    Quantified {
        /// Which of the three.
        quantifier: Quantifier,
        /// The bound variable, an integer visible in `body` only.
        var: String,
        /// The values `var` takes.
        range: QuantRange,
        /// The expression quantified over.
        body: Box<Expr>,
    },
}

/// The quantifier of an [`Expr::Quantified`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Quantifier {
    /// `forall`: the conjunction of the body, `true` over an empty range.
    Forall,
    /// `exists`: the disjunction of the body, `false` over an empty range.
    Exists,
    /// `sum`: the integer sum of the body, `0` over an empty range.
    Sum,
}

impl Quantifier {
    /// The quantifier's keyword, as UPPAAL spells it.
    pub fn keyword(self) -> &'static str {
        match self {
            Quantifier::Forall => "forall",
            Quantifier::Exists => "exists",
            Quantifier::Sum => "sum",
        }
    }
}

/// The range of an [`Expr::Quantified`].
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub enum QuantRange {
    /// `int[lo, hi]` (or `lo..=hi`), both bounds included.
    Bounds(Box<Expr>, Box<Expr>),
    /// A type by name, as in UPPAAL's `forall (i : id_t)`. The UPPAAL
    /// importer replaces a typedef by its bounds; a name left here is an
    /// error when the expression is resolved.
    Type(String),
}

impl Expr {
    /// A plain name.
    pub fn name(name: impl Into<String>) -> Self {
        Expr::Name(Path::plain(name))
    }

    /// `self op rhs`.
    pub fn binary(self, op: BinOp, rhs: Expr) -> Self {
        Expr::Binary(op, Box::new(self), Box::new(rhs))
    }

    /// `self[index]`.
    pub fn index(self, index: Expr) -> Self {
        Expr::Index(Box::new(self), Box::new(index))
    }
}

impl From<i64> for Expr {
    fn from(v: i64) -> Self {
        Expr::Int(v)
    }
}

impl From<bool> for Expr {
    fn from(v: bool) -> Self {
        Expr::Bool(v)
    }
}

/// Assignment operators: `=` and the compound forms.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum AssignOp {
    /// `=`
    Set,
    /// `+=`
    Add,
    /// `-=`
    Sub,
    /// `*=`
    Mul,
    /// `/=`
    Div,
    /// `%=`
    Rem,
}

impl AssignOp {
    /// The arithmetic a compound assignment performs, `None` for `=`.
    pub fn arithmetic(self) -> Option<BinOp> {
        match self {
            AssignOp::Set => None,
            AssignOp::Add => Some(BinOp::Add),
            AssignOp::Sub => Some(BinOp::Sub),
            AssignOp::Mul => Some(BinOp::Mul),
            AssignOp::Div => Some(BinOp::Div),
            AssignOp::Rem => Some(BinOp::Rem),
        }
    }
}

/// A statement of an update or a function body.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub enum Stmt {
    /// `target op value;` — target is a name or an indexed name.
    Assign {
        /// The variable, clock or array element assigned.
        target: Expr,
        /// `=` or a compound operator.
        op: AssignOp,
        /// The value.
        value: Expr,
    },
    /// `if cond { then } else { otherwise }`.
    If {
        /// The condition.
        cond: Expr,
        /// Statements run when it holds.
        then: Vec<Stmt>,
        /// Statements run otherwise (may be empty).
        otherwise: Vec<Stmt>,
    },
    /// `let name = value;` — a local over the mathematical integers.
    Let {
        /// The local's name.
        name: String,
        /// Its value.
        value: Expr,
    },
    /// `for name in lo..=hi { body }` with bounds that are constant.
    For {
        /// The loop variable.
        name: String,
        /// First value.
        lo: Expr,
        /// Last value (inclusive).
        hi: Expr,
        /// The body.
        body: Vec<Stmt>,
    },
    /// `while cond { body }`, or with `do_while` the C `do body while (cond);`,
    /// whose body runs once before the first test.
    While {
        /// The condition, tested before each iteration (after the first
        /// for `do … while`).
        cond: Expr,
        /// The body.
        body: Vec<Stmt>,
        /// Whether the body runs once before the condition is first tested.
        do_while: bool,
    },
    /// A call of a declared function for its effect.
    Call(String, Vec<Expr>),
    /// `return value;` in a function.
    Return(Option<Expr>),
}

/// A CTL query, by name, before resolution.
///
/// Boolean connectives appear here only where an operand is temporal;
/// a purely propositional subformula is a single [`Query::Atom`].
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub enum Query {
    /// A state formula without temporal operators (`true`, `x > 3`, `C.Init`).
    Atom(Expr),
    /// `deadlock`.
    Deadlock,
    /// `not q`.
    Not(Box<Query>),
    /// `a and b`.
    And(Box<Query>, Box<Query>),
    /// `a or b`.
    Or(Box<Query>, Box<Query>),
    /// `a imply b`.
    Imply(Box<Query>, Box<Query>),
    /// `EX q`.
    Ex(Box<Query>),
    /// `AX q`.
    Ax(Box<Query>),
    /// `E<> q` / `EF q`.
    Ef(Box<Query>),
    /// `A<> q` / `AF q`.
    Af(Box<Query>),
    /// `E[] q` / `EG q`.
    Eg(Box<Query>),
    /// `A[] q` / `AG q`.
    Ag(Box<Query>),
    /// `E[a U b]`.
    Eu(Box<Query>, Box<Query>),
    /// `A[a U b]`.
    Au(Box<Query>, Box<Query>),
    /// `a --> b`, i.e. `A[] (a imply A<> b)`.
    LeadsTo(Box<Query>, Box<Query>),
}

/// Which extremum a [`ValueQuery`] asks for.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Extremum {
    /// `sup`: the largest value.
    Sup,
    /// `inf`: the smallest value.
    Inf,
}

impl Extremum {
    /// The query word: `sup` or `inf`.
    pub fn word(self) -> &'static str {
        match self {
            Extremum::Sup => "sup",
            Extremum::Inf => "inf",
        }
    }
}

/// UPPAAL's value query, `sup: e1, e2` or `inf{cond}: e`: the largest (or
/// smallest) value of each expression over the reachable states where the
/// condition holds.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct ValueQuery {
    /// `sup` or `inf`.
    pub extremum: Extremum,
    /// The condition in braces; `None` for every reachable state.
    pub condition: Option<Expr>,
    /// The expressions, at least one.
    pub exprs: Vec<Expr>,
}

/// Anything [`parse_question`](super::parse_question) reads: a CTL formula
/// or a value query.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub enum Question {
    /// A CTL formula, which holds or not.
    Formula(Query),
    /// A value query, which has values.
    Value(ValueQuery),
}

impl fmt::Display for ProcRef {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.name)?;
        if !self.args.is_empty() {
            let args: Vec<String> = self.args.iter().map(Expr::to_string).collect();
            write!(f, "({})", args.join(", "))?;
        }
        Ok(())
    }
}

impl fmt::Display for Path {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if let Some(p) = &self.process {
            write!(f, "{p}.")?;
        }
        f.write_str(&self.name)
    }
}

impl Query {
    /// The same formula in the form [`parse_query`](super::parse_query)
    /// builds: every subformula without a temporal operator or `deadlock`
    /// folded into one [`Query::Atom`], so that `And(Atom(a), Atom(b))`
    /// becomes `Atom(a && b)` and `Not(Atom(a))` becomes `Atom(!a)`.
    pub fn normalized(self) -> Query {
        fn fold(a: Query, b: Query, op: BinOp, make: fn(Box<Query>, Box<Query>) -> Query) -> Query {
            match (a.normalized(), b.normalized()) {
                (Query::Atom(a), Query::Atom(b)) => Query::Atom(a.binary(op, b)),
                (a, b) => make(Box::new(a), Box::new(b)),
            }
        }
        let inner = |q: Box<Query>| Box::new(q.normalized());
        match self {
            Query::Atom(_) | Query::Deadlock => self,
            Query::Not(q) => match q.normalized() {
                Query::Atom(e) => Query::Atom(Expr::Unary(UnOp::Not, Box::new(e))),
                q => Query::Not(Box::new(q)),
            },
            Query::And(a, b) => fold(*a, *b, BinOp::And, Query::And),
            Query::Or(a, b) => fold(*a, *b, BinOp::Or, Query::Or),
            Query::Imply(a, b) => fold(*a, *b, BinOp::Imply, Query::Imply),
            Query::Ex(q) => Query::Ex(inner(q)),
            Query::Ax(q) => Query::Ax(inner(q)),
            Query::Ef(q) => Query::Ef(inner(q)),
            Query::Af(q) => Query::Af(inner(q)),
            Query::Eg(q) => Query::Eg(inner(q)),
            Query::Ag(q) => Query::Ag(inner(q)),
            Query::Eu(a, b) => Query::Eu(inner(a), inner(b)),
            Query::Au(a, b) => Query::Au(inner(a), inner(b)),
            Query::LeadsTo(a, b) => Query::LeadsTo(inner(a), inner(b)),
        }
    }
}

impl Expr {
    /// The depth of the tree (a leaf is 1), or `cap + 1` where it is deeper
    /// than `cap`: the walk goes no deeper than that, so it is safe on any
    /// tree, however it was built.
    pub(crate) fn depth_up_to(&self, cap: usize) -> usize {
        if cap == 0 {
            return 1;
        }
        let below = |e: &Expr| e.depth_up_to(cap - 1);
        let children = match self {
            Expr::Int(_) | Expr::Bool(_) | Expr::Name(_) => 0,
            Expr::Index(a, b) | Expr::Binary(_, a, b) => below(a).max(below(b)),
            Expr::Call(_, args) => args.iter().map(below).max().unwrap_or(0),
            Expr::Unary(_, a) => below(a),
            Expr::Cond(a, b, c) => below(a).max(below(b)).max(below(c)),
            Expr::Quantified { range, body, .. } => {
                let range = match range {
                    QuantRange::Bounds(lo, hi) => below(lo).max(below(hi)),
                    _ => 0,
                };
                range.max(below(body))
            }
        };
        (children + 1).min(cap + 1)
    }
}
