//! The three entry points: the pest grammar matches the text, a Pratt
//! parser gives expressions their structure, and a builder turns the result
//! into [`ast`](super::ast) trees.
//!
//! The builder is where the rules the grammar cannot state are enforced:
//! comparisons and `-->` do not chain, temporal formulas only combine through
//! `not`, `and`, `or`, `imply` and `-->`, queries alone may use them, and
//! literals fit in 64 bits. Nesting is bounded (see [`MAX_NESTING`] and
//! [`MAX_DEPTH`]) so that no input, however deep, can exhaust the stack in
//! the parser or in whatever walks the trees it builds.

use pest::error::{ErrorVariant, InputLocation};
use pest::iterators::Pair;
use pest::Parser;

use super::ast::{
    AssignOp, BinOp, Expr, Extremum, Path, ProcRef, QuantRange, Quantifier, Query, Question, Stmt,
    UnOp, ValueQuery,
};
use super::error::{Expected, SyntaxError, SyntaxErrorKind};
use super::prec::{self, Assoc};

#[derive(pest_derive::Parser)]
#[grammar = "syntax/grammar.pest"]
struct Grammar;

/// The deepest nesting the parser accepts: of brackets and blocks, of
/// prefix operators in a row, and of operators waiting for their right
/// operand (as in a chain of `imply`). Deeper text is a
/// [`TooDeep`](SyntaxErrorKind::TooDeep) error, never a stack overflow.
pub const MAX_NESTING: usize = 128;

/// The deepest tree the parser builds; a long chain of a left-associative
/// operator, `a + b + ...`, counts one level per operator. This bounds the
/// recursion of everything that walks the trees, the printer included.
pub const MAX_DEPTH: usize = 256;

/// Parses an expression, such as a guard, an invariant or the right-hand
/// side of an assignment.
///
/// Temporal operators, `deadlock` and `-->` are rejected here; they belong
/// to [`parse_query`].
///
/// ```
/// use clocksmith_symbolic::syntax::{ast::{BinOp, Expr}, parse_expr};
///
/// let e = parse_expr("c <= DS && !sl").unwrap();
/// assert_eq!(e.to_string(), "c <= DS && !sl");
/// let Expr::Binary(BinOp::And, _, _) = e else { panic!() };
/// ```
pub fn parse_expr(text: &str) -> Result<Expr, SyntaxError> {
    let main = parse_rule(Rule::expr_main, text)?;
    let mut b = Builder::new(text, Mode::Expr);
    let node = b.expr(child(main, Rule::expr))?;
    // Without query constructs every node is an expression.
    b.expr_of(node, || "an expression".to_owned())
}

/// Parses a sequence of statements, such as an update or a function body.
///
/// Statements are separated by `;` (optional after the last one and after
/// a `}`), and UPPAAL's comma-separated lists are accepted as well:
/// `c = 0, wl = HS` is two assignments. Both Rust and C spellings of the
/// control statements are accepted: `if c { .. } else if d { .. }` and
/// `if (c) stmt; else stmt;`, `for i in lo..=hi { .. }` (or `lo..hi`,
/// exclusive) and `for (i : int[lo, hi]) stmt`; `let x = e;` and
/// `int x = e;` / `int[lo, hi] x = e;` declare a local (the range of the C
/// form is checked for syntax and then dropped: locals are mathematical
/// integers). `x++` and `x--` are `x += 1` and `x -= 1`.
///
/// ```
/// use clocksmith_symbolic::syntax::parse_stmts;
///
/// let s = parse_stmts("x = x + 1; if (x > 1000) x = 50;").unwrap();
/// assert_eq!(s.len(), 2);
/// assert_eq!(parse_stmts("c = 0, wl = hs").unwrap().len(), 2);
/// ```
pub fn parse_stmts(text: &str) -> Result<Vec<Stmt>, SyntaxError> {
    let main = parse_rule(Rule::stmts_main, text)?;
    let mut b = Builder::new(text, Mode::Expr);
    b.stmts(main)
}

/// Parses a CTL query in either spelling, UPPAAL's or CTL's, freely nested.
///
/// A prefix temporal operator takes everything to its right that binds
/// tighter than `-->`: `A[] x > 280 imply y < 5` is
/// `A[] (x > 280 imply y < 5)`, and `AG(p) and q` is `AG ((p) and q)`;
/// write `(AG p) and q` for the other reading. Every subformula without a
/// temporal operator or `deadlock` becomes a single [`Query::Atom`].
///
/// ```
/// use clocksmith_symbolic::syntax::{ast::{Expr, Query, UnOp}, parse_query};
///
/// let q = parse_query("A[] not C.unwanted").unwrap();
/// let Query::Ag(atom) = &q else { panic!() };
/// let Query::Atom(Expr::Unary(UnOp::Not, _)) = &**atom else { panic!() };
/// assert_eq!(q.to_string(), "A[] not C.unwanted");
/// ```
pub fn parse_query(text: &str) -> Result<Query, SyntaxError> {
    let main = parse_rule(Rule::expr_main, text)?;
    let mut b = Builder::new(text, Mode::Query);
    let node = b.expr(child(main, Rule::expr))?;
    Ok(node.into_query())
}

/// Parses UPPAAL's value query: `sup: e1, e2`, `sup{cond}: e`, `inf: e`
/// or `inf{cond}: e`. The condition and the expressions are state
/// expressions (no temporal operator); a condition may test locations and
/// clocks, and an expression may be a clock on its own.
///
/// ```
/// use clocksmith_symbolic::syntax::{ast::Extremum, parse_value_query};
///
/// let q = parse_value_query("sup{x > 280}: y, theta").unwrap();
/// assert_eq!(q.extremum, Extremum::Sup);
/// assert_eq!(q.exprs.len(), 2);
/// assert_eq!(q.to_string(), "sup{x > 280}: y, theta");
/// ```
pub fn parse_value_query(text: &str) -> Result<ValueQuery, SyntaxError> {
    let main = parse_rule(Rule::value_main, text)?;
    let mut b = Builder::new(text, Mode::Expr);
    let mut extremum = Extremum::Sup;
    let mut condition = None;
    let mut exprs = Vec::new();
    let mut in_braces = false;
    for pair in main.into_inner() {
        match pair.as_rule() {
            Rule::kw_value if pair.as_str() == "inf" => extremum = Extremum::Inf,
            Rule::lbrace => in_braces = true,
            Rule::rbrace => in_braces = false,
            Rule::expr if in_braces => condition = Some(b.plain(pair)?),
            Rule::expr => exprs.push(b.plain(pair)?),
            _ => {}
        }
    }
    Ok(ValueQuery {
        extremum,
        condition,
        exprs,
    })
}

/// Parses a question: a value query ([`parse_value_query`]) when the text
/// starts with `sup` or `inf` followed by `{` or `:`, else a CTL formula
/// ([`parse_query`]).
///
/// ```
/// use clocksmith_symbolic::syntax::{ast::Question, parse_question};
///
/// assert!(matches!(parse_question("inf: x").unwrap(), Question::Value(_)));
/// assert!(matches!(parse_question("E<> sup > 1").unwrap(), Question::Formula(_)));
/// ```
pub fn parse_question(text: &str) -> Result<Question, SyntaxError> {
    if is_value_query(text) {
        parse_value_query(text).map(Question::Value)
    } else {
        parse_query(text).map(Question::Formula)
    }
}

/// Whether `text` starts as a value query does: `sup` or `inf`, then `{`
/// or `:` (blanks and comments allowed between).
pub fn is_value_query(text: &str) -> bool {
    Grammar::parse(Rule::value_head, text).is_ok()
}

type P<'i> = Pair<'i, Rule>;
type Result<T, E = SyntaxError> = std::result::Result<T, E>;

/// Runs the grammar from `rule` over the whole text.
fn parse_rule(rule: Rule, text: &str) -> Result<P<'_>> {
    prescan(text)?;
    let mut pairs = Grammar::parse(rule, text).map_err(|e| from_pest(text, e))?;
    Ok(pairs
        .next()
        .expect("a successful parse yields its entry rule"))
}

/// The first child of `pair` matched by `rule`, which the grammar guarantees.
fn child(pair: P<'_>, rule: Rule) -> P<'_> {
    pair.into_inner()
        .find(|p| p.as_rule() == rule)
        .expect("the grammar guarantees this child")
}

/// Checks what is cheaper to check before pest runs: unclosed comments
/// (which pest would report confusingly, as a division) and bracket nesting
/// (which bounds pest's own recursion).
fn prescan(text: &str) -> Result<()> {
    let bytes = text.as_bytes();
    let mut depth = 0usize;
    let mut i = 0;
    while i < bytes.len() {
        match (bytes[i], bytes.get(i + 1)) {
            (b'/', Some(b'/')) => {
                i = text[i..].find('\n').map_or(bytes.len(), |n| i + n);
            }
            (b'/', Some(b'*')) => match text[i + 2..].find("*/") {
                Some(n) => i += n + 3,
                None => return Err(SyntaxError::new(text, i, SyntaxErrorKind::UnclosedComment)),
            },
            (b'(' | b'[' | b'{', _) => {
                depth += 1;
                if depth > MAX_NESTING {
                    return Err(SyntaxError::new(text, i, too_deep(MAX_NESTING)));
                }
            }
            (b')' | b']' | b'}', _) => depth = depth.saturating_sub(1),
            _ => {}
        }
        i += 1;
    }
    Ok(())
}

fn too_deep(limit: usize) -> SyntaxErrorKind {
    SyntaxErrorKind::TooDeep { limit }
}

/// Translates a pest error into one that names what was expected in the
/// user's terms.
fn from_pest(text: &str, err: pest::error::Error<Rule>) -> SyntaxError {
    let offset = match err.location {
        InputLocation::Pos(p) => p,
        InputLocation::Span((s, _)) => s,
    };
    let kind = match &err.variant {
        ErrorVariant::ParsingError { positives, .. } => {
            let mut expected: Vec<Expected> = Vec::new();
            for e in positives.iter().flat_map(|r| expectation(*r)) {
                if !expected.contains(e) {
                    expected.push(*e);
                }
            }
            expected.sort_by_key(|e| e.rank());
            if !expected.is_empty() {
                SyntaxErrorKind::Expected(expected)
            } else if offset < text.len() {
                SyntaxErrorKind::Unexpected {
                    token: token_at(text, offset),
                }
            } else {
                SyntaxErrorKind::UnexpectedEnd
            }
        }
        // pest's only custom errors are its call and stack limits.
        ErrorVariant::CustomError { .. } => too_deep(MAX_NESTING),
    };
    // At the end of the input, point just after the last token rather than
    // at trailing blanks, which may be on a line of their own.
    let offset = if offset >= text.len() {
        text.trim_end().len()
    } else {
        offset
    };
    SyntaxError::new(text, offset, kind)
}

/// What a rule the parser tried stands for, in a message. Operators, `else`
/// and the end of the input are left out: they could follow almost anything,
/// and naming them would only bury what is missing.
fn expectation(rule: Rule) -> &'static [Expected] {
    use Expected as X;
    match rule {
        Rule::expr
        | Rule::prefix
        | Rule::int_lit
        | Rule::sint
        | Rule::bool_lit
        | Rule::deadlock
        | Rule::until_a
        | Rule::until_e
        | Rule::paren
        | Rule::qualified
        | Rule::call
        | Rule::func
        | Rule::proc_name
        | Rule::quant
        | Rule::kw_quant
        | Rule::quant_range
        | Rule::name => &[X::Expression],
        Rule::let_stmt
        | Rule::decl_stmt
        | Rule::return_stmt
        | Rule::call_stmt
        | Rule::stmt_func
        | Rule::assign
        | Rule::lvalue
        | Rule::if_stmt
        | Rule::for_stmt
        | Rule::while_stmt
        | Rule::do_stmt
        | Rule::single
        | Rule::kw_if
        | Rule::kw_for
        | Rule::kw_while
        | Rule::kw_do
        | Rule::kw_let
        | Rule::kw_return
        | Rule::kw_type => &[X::Statement],
        Rule::binder | Rule::member | Rule::type_name => &[X::Name],
        Rule::assign_op => &[X::Assignment],
        Rule::semi => &[X::Token(";")],
        Rule::rparen | Rule::call_close => &[X::Token(")")],
        Rule::lparen => &[X::Token("(")],
        Rule::rbracket => &[X::Token("]")],
        Rule::lbracket => &[X::Token("[")],
        Rule::block | Rule::lbrace => &[X::Token("{")],
        Rule::rbrace => &[X::Token("}")],
        Rule::arg_comma | Rule::range_comma => &[X::Token(",")],
        Rule::colon => &[X::Token(":")],
        Rule::eq => &[X::Token("=")],
        Rule::kw_u => &[X::Token("U")],
        Rule::kw_in => &[X::Token("in")],
        Rule::do_while => &[X::Token("while")],
        Rule::kw_int => &[X::Token("int")],
        Rule::range_op => &[X::Token(".."), X::Token("..=")],
        Rule::close_a => &[X::Close {
            close: "]",
            open: "A[",
        }],
        Rule::close_e => &[X::Close {
            close: "]",
            open: "E[",
        }],
        Rule::infix
        | Rule::ternary
        | Rule::index
        | Rule::incr_op
        | Rule::else_part
        | Rule::kw_else
        | Rule::EOI
        | Rule::expr_main
        | Rule::stmts_main
        | Rule::value_head
        | Rule::value_main => &[],
        Rule::kw_value => &[X::Token("sup"), X::Token("inf")],
        // Silent rules are never reported, nor are lookaheads.
        Rule::until_ahead
        | Rule::ahead_flat
        | Rule::ahead_any
        | Rule::ahead_word
        | Rule::ahead_nested
        | Rule::ahead_inner
        | Rule::WHITESPACE
        | Rule::COMMENT
        | Rule::word_char
        | Rule::word_start
        | Rule::keyword
        | Rule::ident_body
        | Rule::operand
        | Rule::proc_arg
        | Rule::primary
        | Rule::stmt_seq
        | Rule::stmt_item
        | Rule::compound
        | Rule::simple_list
        | Rule::simple
        | Rule::stmt_end => &[],
    }
}

/// The token at `offset`, for an "unexpected" message.
fn token_at(text: &str, offset: usize) -> String {
    const OPERATORS: [&str; 20] = [
        "-->", "..=", "->", "&&", "||", "==", "!=", "<=", ">=", "<>", "++", "--", "+=", "-=", "*=",
        "/=", "%=", "..", "*/", "::",
    ];
    let rest = &text[offset..];
    let word = rest
        .bytes()
        .take_while(|b| b.is_ascii_alphanumeric() || *b == b'_')
        .count();
    if word > 0 {
        return rest[..word].to_owned();
    }
    if let Some(op) = OPERATORS.iter().find(|op| rest.starts_with(**op)) {
        return (*op).to_owned();
    }
    rest.chars().next().map(String::from).unwrap_or_default()
}

/// Whether query constructs are allowed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Mode {
    Expr,
    Query,
}

/// A subtree under construction: an expression until a temporal operator or
/// `deadlock` makes it a query.
enum Tree {
    Expr(Expr),
    Query(Query),
}

struct Node {
    tree: Tree,
    /// Where the subtree starts in the text, for messages about it.
    start: usize,
    /// The depth of the tree, bounded by [`MAX_DEPTH`].
    depth: usize,
}

impl Node {
    fn into_query(self) -> Query {
        match self.tree {
            Tree::Expr(e) => Query::Atom(e),
            Tree::Query(q) => q,
        }
    }
}

/// A prefix operator.
#[derive(Clone, Copy)]
enum Prefix {
    Neg,
    /// `~`, binds like `-`.
    BitNot,
    /// `!` (binds like `-`) or `not` (binds looser than comparisons).
    Not(u8),
    Temporal(fn(Box<Query>) -> Query),
}

/// What follows an operand.
#[derive(Clone, Copy, Debug)]
enum Led {
    Binary(BinOp),
    /// `>?` or `<?`: a call of the builtin `max` or `min`.
    MinMax(&'static str),
    LeadsTo,
    Ternary,
    Index,
}

struct Builder<'i> {
    input: &'i str,
    mode: Mode,
    /// How many operands and blocks are open right now.
    nesting: usize,
}

impl<'i> Builder<'i> {
    fn new(input: &'i str, mode: Mode) -> Self {
        Builder {
            input,
            mode,
            nesting: 0,
        }
    }

    fn error(&self, offset: usize, kind: SyntaxErrorKind) -> SyntaxError {
        SyntaxError::new(self.input, offset, kind)
    }

    /// Opens one level of recursion, refusing past [`MAX_NESTING`]. (An
    /// error ends the whole parse, so a level left open by `?` is no matter.)
    fn enter(&mut self, offset: usize) -> Result<()> {
        self.nesting += 1;
        if self.nesting > MAX_NESTING {
            return Err(self.error(offset, too_deep(MAX_NESTING)));
        }
        Ok(())
    }

    fn leave(&mut self) {
        self.nesting -= 1;
    }

    fn node(&self, tree: Tree, start: usize, depth: usize) -> Result<Node> {
        if depth > MAX_DEPTH {
            return Err(self.error(start, too_deep(MAX_DEPTH)));
        }
        Ok(Node { tree, start, depth })
    }

    fn expr_node(&self, e: Expr, start: usize, depth: usize) -> Result<Node> {
        self.node(Tree::Expr(e), start, depth)
    }

    /// `construct` is written at `offset`; it must be in a query.
    fn query_only(&self, offset: usize, construct: &str) -> Result<()> {
        match self.mode {
            Mode::Query => Ok(()),
            Mode::Expr => Err(self.error(
                offset,
                SyntaxErrorKind::QueryOnly {
                    construct: construct.to_owned(),
                },
            )),
        }
    }

    /// The expression in `node`, which is used as `context` (e.g. "an
    /// operand of `<`") where a temporal formula cannot be.
    fn expr_of(&self, node: Node, context: impl FnOnce() -> String) -> Result<Expr> {
        match node.tree {
            Tree::Expr(e) => Ok(e),
            Tree::Query(q) => {
                let what = if q == Query::Deadlock {
                    "`deadlock`"
                } else {
                    "a temporal formula"
                };
                Err(self.error(
                    node.start,
                    SyntaxErrorKind::TemporalOperand {
                        what,
                        context: context(),
                    },
                ))
            }
        }
    }

    // ------------------------------------------------------------ expressions
    //
    // The functions that recurse (`expr`, `expr_bp`, `nud`, `primary`, the
    // `led_*` and `paren`) are kept small, and the work that does not recurse
    // is done in helpers called after the recursive call returns: in an
    // unoptimised build every local takes stack space for the whole call, and
    // the nesting limit must hold on a 2 MiB test thread.

    /// Builds an `expr` pair: its children are operands and operators in
    /// sequence.
    fn expr(&mut self, pair: P<'i>) -> Result<Node> {
        let toks: Vec<P<'i>> = pair.into_inner().collect();
        let mut pos = 0;
        self.expr_bp(&toks, &mut pos, 0)
    }

    /// Parses from `toks[*pos]` while the operators bind tighter than `rbp`.
    fn expr_bp(&mut self, toks: &[P<'i>], pos: &mut usize, rbp: u8) -> Result<Node> {
        let first = toks
            .get(*pos)
            .expect("the grammar puts an operand after every operator");
        self.enter(first.as_span().start())?;
        let mut lhs = self.nud(toks, pos)?;
        // The level of the last non-associative operator applied at this level.
        let mut last_non_assoc = None;
        while let Some(tok) = toks.get(*pos) {
            let (lbp, assoc, led) = led(tok);
            if lbp <= rbp {
                break;
            }
            if assoc == Assoc::None && last_non_assoc == Some(lbp) {
                return Err(self.chained(tok, led));
            }
            *pos += 1;
            lhs = match led {
                Led::Index => self.led_index(tok, lhs)?,
                Led::Ternary => self.led_ternary(toks, pos, lhs)?,
                Led::LeadsTo => self.led_leads_to(toks, pos, tok, lhs)?,
                Led::Binary(op) => self.led_binary(toks, pos, tok, op, lhs)?,
                Led::MinMax(f) => self.led_min_max(toks, pos, tok, f, lhs)?,
            };
            last_non_assoc = (assoc == Assoc::None).then_some(lbp);
        }
        self.leave();
        Ok(lhs)
    }

    #[cold]
    fn chained(&self, tok: &P<'i>, led: Led) -> SyntaxError {
        let kind = match led {
            Led::LeadsTo => SyntaxErrorKind::ChainedLeadsTo,
            _ => SyntaxErrorKind::ChainedComparison,
        };
        self.error(tok.as_span().start(), kind)
    }

    fn led_index(&mut self, tok: &P<'i>, base: Node) -> Result<Node> {
        let index = self.expr(child(tok.clone(), Rule::expr))?;
        self.index(base, index)
    }

    fn led_ternary(&mut self, toks: &[P<'i>], pos: &mut usize, cond: Node) -> Result<Node> {
        let then = self.expr(child(toks[*pos - 1].clone(), Rule::expr))?;
        let otherwise = self.expr_bp(toks, pos, prec::COND - 1)?;
        self.cond(cond, then, otherwise)
    }

    fn led_leads_to(
        &mut self,
        toks: &[P<'i>],
        pos: &mut usize,
        tok: &P<'i>,
        lhs: Node,
    ) -> Result<Node> {
        self.query_only(tok.as_span().start(), "-->")?;
        let rhs = self.expr_bp(toks, pos, prec::LEADS_TO)?;
        self.leads_to(lhs, rhs)
    }

    fn led_binary(
        &mut self,
        toks: &[P<'i>],
        pos: &mut usize,
        tok: &P<'i>,
        op: BinOp,
        lhs: Node,
    ) -> Result<Node> {
        let (level, assoc) = prec::binary(op);
        let rhs = self.expr_bp(
            toks,
            pos,
            if assoc == Assoc::Right {
                level - 1
            } else {
                level
            },
        )?;
        self.binary(op, tok.as_str(), lhs, rhs)
    }

    /// `lhs >? rhs` as `max(lhs, rhs)`, `lhs <? rhs` as `min(lhs, rhs)`:
    /// each operand is evaluated once.
    fn led_min_max(
        &mut self,
        toks: &[P<'i>],
        pos: &mut usize,
        tok: &P<'i>,
        f: &'static str,
        lhs: Node,
    ) -> Result<Node> {
        let rhs = self.expr_bp(toks, pos, prec::MIN_MAX)?;
        let (start, depth) = (lhs.start, 1 + lhs.depth.max(rhs.depth));
        let ctx = || format!("an operand of `{}`", tok.as_str());
        let a = self.expr_of(lhs, ctx)?;
        let b = self.expr_of(rhs, ctx)?;
        self.expr_node(Expr::Call(f.to_owned(), vec![a, b]), start, depth)
    }

    /// An operand: a prefix operator with its operand, or a primary.
    fn nud(&mut self, toks: &[P<'i>], pos: &mut usize) -> Result<Node> {
        let tok = &toks[*pos];
        *pos += 1;
        if tok.as_rule() == Rule::quant {
            return self.quant(toks, pos, tok);
        }
        if tok.as_rule() != Rule::prefix {
            return self.primary(tok.clone());
        }
        let op = prefix_op(tok.as_str());
        // `-` directly before a literal is part of it, so that every `Int`,
        // negative ones included, has a spelling of its own.
        if matches!(op, Prefix::Neg) {
            if let Some(lit) = toks.get(*pos).filter(|t| t.as_rule() == Rule::int_lit) {
                if toks
                    .get(*pos + 1)
                    .is_none_or(|t| t.as_rule() != Rule::index)
                {
                    *pos += 1;
                    return self.int_literal(lit, tok.as_span().start(), true);
                }
            }
        }
        let level = match op {
            Prefix::Neg | Prefix::BitNot => prec::UNARY,
            Prefix::Not(level) => level,
            Prefix::Temporal(_) => prec::TEMPORAL,
        };
        let operand = self.expr_bp(toks, pos, level)?;
        self.prefix(tok, op, operand)
    }

    /// A quantifier `tok` and its body, which reaches as far right as a
    /// temporal operator's operand does.
    fn quant(&mut self, toks: &[P<'i>], pos: &mut usize, tok: &P<'i>) -> Result<Node> {
        let mut var = String::new();
        let mut range = None;
        for p in tok.clone().into_inner() {
            match p.as_rule() {
                Rule::binder => var = p.as_str().to_owned(),
                Rule::quant_range => range = Some(self.quant_range(p)?),
                _ => {}
            }
        }
        // The grammar gives every quantifier a range; an error, not a panic,
        // should that ever change.
        let Some(range) = range else {
            return Err(self.error(tok.as_span().end(), SyntaxErrorKind::UnexpectedEnd));
        };
        let body = self.expr_bp(toks, pos, prec::TEMPORAL)?;
        self.quantified(tok, var, range, body)
    }

    fn quant_range(&mut self, pair: P<'i>) -> Result<(QuantRange, usize)> {
        let end = pair.as_span().end();
        let mut bounds = Vec::new();
        let mut exclusive = false;
        let mut depth = 1;
        for p in pair.into_inner() {
            match p.as_rule() {
                Rule::type_name => return Ok((QuantRange::Type(p.as_str().to_owned()), 1)),
                Rule::range_op => exclusive = p.as_str() == "..",
                Rule::expr => {
                    let node = self.expr(p)?;
                    depth = depth.max(node.depth + 1);
                    bounds.push(self.expr_of(node, || "a bound of a quantifier".to_owned())?);
                }
                _ => {}
            }
        }
        let (Some(hi), Some(lo)) = (bounds.pop(), bounds.pop()) else {
            return Err(self.error(end, SyntaxErrorKind::UnexpectedEnd));
        };
        let hi = if exclusive { minus_one(hi) } else { hi };
        Ok((QuantRange::Bounds(Box::new(lo), Box::new(hi)), depth))
    }

    fn primary(&mut self, pair: P<'i>) -> Result<Node> {
        match pair.as_rule() {
            Rule::paren => self.paren(pair),
            Rule::until_a | Rule::until_e => self.until(pair),
            Rule::call => self.call_expr(pair),
            _ => self.leaf(pair),
        }
    }

    fn paren(&mut self, pair: P<'i>) -> Result<Node> {
        let start = pair.as_span().start();
        let inner = self.expr(child(pair, Rule::expr))?;
        Ok(Node { start, ..inner })
    }

    fn until(&mut self, pair: P<'i>) -> Result<Node> {
        let universal = pair.as_rule() == Rule::until_a;
        let start = pair.as_span().start();
        self.query_only(start, if universal { "A[p U q]" } else { "E[p U q]" })?;
        let mut operands = pair.into_inner().filter(|p| p.as_rule() == Rule::expr);
        let missing = "the grammar gives `U` two operands";
        let a = self.expr(operands.next().expect(missing))?;
        let b = self.expr(operands.next().expect(missing))?;
        self.make_until(universal, start, a, b)
    }

    fn call_expr(&mut self, pair: P<'i>) -> Result<Node> {
        let start = pair.as_span().start();
        let (name, args, depth) = self.call(pair)?;
        self.expr_node(Expr::Call(name, args), start, depth)
    }

    /// A primary that does not recurse.
    fn leaf(&self, pair: P<'i>) -> Result<Node> {
        let start = pair.as_span().start();
        match pair.as_rule() {
            Rule::int_lit => self.int_literal(&pair, start, false),
            Rule::bool_lit => self.expr_node(Expr::Bool(pair.as_str() == "true"), start, 1),
            Rule::deadlock => {
                self.query_only(start, "deadlock")?;
                self.node(Tree::Query(Query::Deadlock), start, 1)
            }
            Rule::qualified | Rule::name => {
                let path = self.path(pair)?;
                self.expr_node(Expr::Name(path), start, 1)
            }
            other => unreachable!("the grammar's primary rule matched {other:?}"),
        }
    }

    // The constructors below run once their operands are built.

    fn index(&self, base: Node, index: Node) -> Result<Node> {
        let (start, depth) = (base.start, 1 + base.depth.max(index.depth));
        let base = self.expr_of(base, || "indexed".to_owned())?;
        let index = self.expr_of(index, || "an array index".to_owned())?;
        self.expr_node(base.index(index), start, depth)
    }

    fn cond(&self, cond: Node, then: Node, otherwise: Node) -> Result<Node> {
        let depth = 1 + cond.depth.max(then.depth).max(otherwise.depth);
        let start = cond.start;
        let ctx = || "an operand of `?:`".to_owned();
        let cond = self.expr_of(cond, ctx)?;
        let then = self.expr_of(then, ctx)?;
        let otherwise = self.expr_of(otherwise, ctx)?;
        let e = Expr::Cond(Box::new(cond), Box::new(then), Box::new(otherwise));
        self.expr_node(e, start, depth)
    }

    fn leads_to(&self, lhs: Node, rhs: Node) -> Result<Node> {
        let (start, depth) = (lhs.start, 2 + lhs.depth.max(rhs.depth));
        let q = Query::LeadsTo(Box::new(lhs.into_query()), Box::new(rhs.into_query()));
        self.node(Tree::Query(q), start, depth)
    }

    fn make_until(&self, universal: bool, start: usize, a: Node, b: Node) -> Result<Node> {
        let depth = 2 + a.depth.max(b.depth);
        let (a, b) = (Box::new(a.into_query()), Box::new(b.into_query()));
        let q = if universal {
            Query::Au(a, b)
        } else {
            Query::Eu(a, b)
        };
        self.node(Tree::Query(q), start, depth)
    }

    /// The quantifier `tok` over `body`, which must be an expression.
    fn quantified(
        &self,
        tok: &P<'i>,
        var: String,
        (range, range_depth): (QuantRange, usize),
        body: Node,
    ) -> Result<Node> {
        let text = tok.as_str();
        let quantifier = if text.starts_with("forall") {
            Quantifier::Forall
        } else if text.starts_with("exists") {
            Quantifier::Exists
        } else {
            Quantifier::Sum
        };
        let (start, depth) = (tok.as_span().start(), 1 + body.depth.max(range_depth));
        let body = self.expr_of(body, || format!("the body of `{}`", quantifier.keyword()))?;
        let e = Expr::Quantified {
            quantifier,
            var,
            range,
            body: Box::new(body),
        };
        self.expr_node(e, start, depth)
    }

    /// `op operand`, where `tok` is the operator.
    fn prefix(&self, tok: &P<'i>, op: Prefix, operand: Node) -> Result<Node> {
        let (start, depth) = (tok.as_span().start(), operand.depth + 1);
        match op {
            Prefix::Neg => {
                let e = self.expr_of(operand, || "negated with `-`".to_owned())?;
                self.expr_node(Expr::Unary(UnOp::Neg, Box::new(e)), start, depth)
            }
            Prefix::BitNot => {
                let e = self.expr_of(operand, || "complemented with `~`".to_owned())?;
                self.expr_node(Expr::Unary(UnOp::BitNot, Box::new(e)), start, depth)
            }
            Prefix::Not(_) => match operand.tree {
                Tree::Expr(e) => self.expr_node(Expr::Unary(UnOp::Not, Box::new(e)), start, depth),
                Tree::Query(q) => self.node(Tree::Query(Query::Not(Box::new(q))), start, depth),
            },
            Prefix::Temporal(make) => {
                let spelling: String = tok
                    .as_str()
                    .chars()
                    .filter(|c| !c.is_whitespace())
                    .collect();
                self.query_only(start, &spelling)?;
                let q = make(Box::new(operand.into_query()));
                self.node(Tree::Query(q), start, depth + 1)
            }
        }
    }

    /// `lhs op rhs`: logical operators may combine formulas, the others
    /// only expressions.
    fn binary(&self, op: BinOp, spelling: &str, lhs: Node, rhs: Node) -> Result<Node> {
        let (start, depth) = (lhs.start, 1 + lhs.depth.max(rhs.depth));
        let formulas = matches!(lhs.tree, Tree::Query(_)) || matches!(rhs.tree, Tree::Query(_));
        if op.is_logical() && formulas {
            let (a, b) = (Box::new(lhs.into_query()), Box::new(rhs.into_query()));
            let q = match op {
                BinOp::And => Query::And(a, b),
                BinOp::Or => Query::Or(a, b),
                _ => Query::Imply(a, b),
            };
            return self.node(Tree::Query(q), start, depth + 1);
        }
        let ctx = || format!("an operand of `{spelling}`");
        let a = self.expr_of(lhs, ctx)?;
        let b = self.expr_of(rhs, ctx)?;
        self.expr_node(a.binary(op, b), start, depth)
    }

    /// A literal, negated if `neg`; `start` is where its sign is.
    fn int_literal(&self, lit: &P<'i>, start: usize, neg: bool) -> Result<Node> {
        let digits = lit.as_str();
        let value = digits
            .parse::<i128>()
            .ok()
            .map(|v| if neg { -v } else { v });
        match value.and_then(|v| i64::try_from(v).ok()) {
            Some(v) => self.expr_node(Expr::Int(v), start, 1),
            None => Err(self.error(
                start,
                SyntaxErrorKind::IntOutOfRange {
                    literal: format!("{}{digits}", if neg { "-" } else { "" }),
                },
            )),
        }
    }

    /// A `qualified` or `name` pair.
    fn path(&self, pair: P<'i>) -> Result<Path> {
        if pair.as_rule() == Rule::name {
            return Ok(Path::plain(pair.as_str()));
        }
        let mut process = ProcRef {
            name: String::new(),
            args: Vec::new(),
        };
        let mut name = String::new();
        for p in pair.into_inner() {
            match p.as_rule() {
                Rule::proc_name => process.name = p.as_str().to_owned(),
                Rule::name => process.args.push(Expr::name(p.as_str())),
                Rule::sint => match p.as_str().parse::<i64>() {
                    Ok(v) => process.args.push(Expr::Int(v)),
                    Err(_) => {
                        let literal = p.as_str().to_owned();
                        let at = p.as_span().start();
                        return Err(self.error(at, SyntaxErrorKind::IntOutOfRange { literal }));
                    }
                },
                _ => {
                    if !name.is_empty() {
                        name.push('.');
                    }
                    name.push_str(p.as_str());
                }
            }
        }
        Ok(Path {
            process: Some(process),
            name,
        })
    }

    /// A `call` or `call_stmt` pair: the function, its arguments and the
    /// depth of the call.
    fn call(&mut self, pair: P<'i>) -> Result<(String, Vec<Expr>, usize)> {
        let mut inner = pair.into_inner();
        let name = inner
            .next()
            .expect("a call starts with its function")
            .as_str()
            .to_owned();
        let mut args = Vec::new();
        let mut depth = 1;
        for p in inner.filter(|p| p.as_rule() == Rule::expr) {
            let arg = self.expr(p)?;
            depth = depth.max(arg.depth + 1);
            args.push(self.expr_of(arg, || format!("an argument of `{name}`"))?);
        }
        Ok((name, args, depth))
    }

    /// A plain expression, in a statement.
    fn plain(&mut self, pair: P<'i>) -> Result<Expr> {
        let node = self.expr(pair)?;
        self.expr_of(node, || "an expression".to_owned())
    }

    // ------------------------------------------------------------- statements

    /// The statements among the children of `pair`.
    fn stmts(&mut self, pair: P<'i>) -> Result<Vec<Stmt>> {
        self.enter(pair.as_span().start())?;
        let mut out = Vec::new();
        for p in pair.into_inner() {
            match p.as_rule() {
                Rule::semi | Rule::lbrace | Rule::rbrace | Rule::EOI => {}
                _ => out.push(self.stmt(p)?),
            }
        }
        self.leave();
        Ok(out)
    }

    fn stmt(&mut self, pair: P<'i>) -> Result<Stmt> {
        let rule = pair.as_rule();
        let mut exprs = Vec::new();
        let mut binder = None;
        let mut bodies = Vec::new();
        let mut range_op = None;
        let mut target = None;
        let mut op = AssignOp::Set;
        let mut incr = None;
        if rule == Rule::call_stmt {
            let (name, args, _) = self.call(pair)?;
            return Ok(Stmt::Call(name, args));
        }
        for p in pair.into_inner() {
            match p.as_rule() {
                Rule::expr => exprs.push(self.plain(p)?),
                Rule::binder => binder = Some(p.as_str().to_owned()),
                Rule::block | Rule::single => bodies.push(self.stmts(p)?),
                Rule::else_part => bodies.push(self.stmts(child_body(p))?),
                Rule::range_op => range_op = Some(p.as_str() == ".."),
                Rule::lvalue => target = Some(self.lvalue(p)?),
                Rule::assign_op => op = assign_op(p.as_str()),
                Rule::incr_op => {
                    incr = Some(if p.as_str() == "++" {
                        AssignOp::Add
                    } else {
                        AssignOp::Sub
                    })
                }
                _ => {}
            }
        }
        let missing = "the grammar gives this statement its expressions";
        let stmt = match rule {
            // `int[lo, hi] x = e`: the bounds come first and are dropped.
            Rule::let_stmt | Rule::decl_stmt => Stmt::Let {
                name: binder.expect("a declaration names its local"),
                value: exprs.pop().expect(missing),
            },
            Rule::return_stmt => Stmt::Return(exprs.pop()),
            Rule::assign => {
                let target = target.expect("an assignment has a target");
                match incr {
                    Some(op) => Stmt::Assign {
                        target,
                        op,
                        value: Expr::Int(1),
                    },
                    None => Stmt::Assign {
                        target,
                        op,
                        value: exprs.pop().expect(missing),
                    },
                }
            }
            Rule::if_stmt => {
                let mut bodies = bodies.into_iter();
                Stmt::If {
                    cond: exprs.pop().expect(missing),
                    then: bodies.next().expect("an `if` has a body"),
                    otherwise: bodies.next().unwrap_or_default(),
                }
            }
            Rule::for_stmt => {
                let hi = exprs.pop().expect(missing);
                let lo = exprs.pop().expect(missing);
                Stmt::For {
                    name: binder.expect("a loop names its variable"),
                    lo,
                    hi: if range_op == Some(true) {
                        minus_one(hi)
                    } else {
                        hi
                    },
                    body: bodies.pop().expect("a loop has a body"),
                }
            }
            Rule::while_stmt | Rule::do_stmt => Stmt::While {
                cond: exprs.pop().expect(missing),
                body: bodies.pop().expect("a loop has a body"),
                do_while: rule == Rule::do_stmt,
            },
            other => unreachable!("the grammar's statement rules matched {other:?}"),
        };
        Ok(stmt)
    }

    /// The target of an assignment: a name or an indexed name.
    fn lvalue(&mut self, pair: P<'i>) -> Result<Expr> {
        let start = pair.as_span().start();
        let mut inner = pair.into_inner();
        let base = inner
            .next()
            .expect("an assignment target starts with a name");
        let mut target = Expr::Name(self.path(base)?);
        let mut depth = 1;
        for index in inner {
            let index = self.expr(child(index, Rule::expr))?;
            depth = 1 + depth.max(index.depth);
            if depth > MAX_DEPTH {
                return Err(self.error(start, too_deep(MAX_DEPTH)));
            }
            target = target.index(self.expr_of(index, || "an array index".to_owned())?);
        }
        Ok(target)
    }
}

/// The `block` or `single` of an `else_part`.
fn child_body(pair: P<'_>) -> P<'_> {
    pair.into_inner()
        .find(|p| matches!(p.as_rule(), Rule::block | Rule::single))
        .expect("`else` has a body")
}

fn assign_op(text: &str) -> AssignOp {
    match text {
        "+=" => AssignOp::Add,
        "-=" => AssignOp::Sub,
        "*=" => AssignOp::Mul,
        "/=" => AssignOp::Div,
        "%=" => AssignOp::Rem,
        _ => AssignOp::Set,
    }
}

/// `hi - 1`, folded when `hi` is a literal: the last value of `lo..hi`.
fn minus_one(hi: Expr) -> Expr {
    match hi {
        Expr::Int(n) if n > i64::MIN => Expr::Int(n - 1),
        hi => hi.binary(BinOp::Sub, Expr::Int(1)),
    }
}

/// The prefix operator spelled `text` (blanks inside `A[ ]` allowed).
fn prefix_op(text: &str) -> Prefix {
    let text: String = text.chars().filter(|c| !c.is_whitespace()).collect();
    match text.as_str() {
        "-" => Prefix::Neg,
        "~" => Prefix::BitNot,
        "!" => Prefix::Not(prec::UNARY),
        "not" => Prefix::Not(prec::NOT_WORD),
        "A[]" | "AG" => Prefix::Temporal(Query::Ag),
        "E<>" | "EF" => Prefix::Temporal(Query::Ef),
        "A<>" | "AF" => Prefix::Temporal(Query::Af),
        "E[]" | "EG" => Prefix::Temporal(Query::Eg),
        "AX" => Prefix::Temporal(Query::Ax),
        "EX" => Prefix::Temporal(Query::Ex),
        other => unreachable!("the grammar's prefix rule matched {other:?}"),
    }
}

/// The binding power, grouping and meaning of an operator token.
fn led(tok: &P<'_>) -> (u8, Assoc, Led) {
    match tok.as_rule() {
        Rule::index => (prec::POSTFIX, Assoc::Left, Led::Index),
        Rule::ternary => (prec::COND, Assoc::Right, Led::Ternary),
        _ => {
            let op = match tok.as_str() {
                "-->" => return (prec::LEADS_TO, Assoc::None, Led::LeadsTo),
                ">?" => return (prec::MIN_MAX, Assoc::Left, Led::MinMax("max")),
                "<?" => return (prec::MIN_MAX, Assoc::Left, Led::MinMax("min")),
                "->" | "imply" => BinOp::Imply,
                "&&" | "and" => BinOp::And,
                "||" | "or" => BinOp::Or,
                "==" => BinOp::Eq,
                "!=" => BinOp::Ne,
                "<=" => BinOp::Le,
                ">=" => BinOp::Ge,
                "<" => BinOp::Lt,
                ">" => BinOp::Gt,
                "+" => BinOp::Add,
                "-" => BinOp::Sub,
                "*" => BinOp::Mul,
                "/" => BinOp::Div,
                "%" => BinOp::Rem,
                "<<" => BinOp::Shl,
                ">>" => BinOp::Shr,
                "&" => BinOp::BitAnd,
                "|" => BinOp::BitOr,
                "^" => BinOp::BitXor,
                other => unreachable!("the grammar's infix rule matched {other:?}"),
            };
            let (level, assoc) = prec::binary(op);
            (level, assoc, Led::Binary(op))
        }
    }
}
