//! The DSL's syntax tree, as parsed: every node keeps the span of the tokens
//! it came from, so that validation can point at them.
//!
//! Names are unresolved identifiers here. `validate` resolves and type-checks
//! them; `lower` turns the tree into builder calls.

use proc_macro2::{Punct, Spacing, Span, TokenStream, TokenTree};
use quote::ToTokens;
use syn::Ident;

/// The span of a run of tokens: where it starts and where it ends. An error
/// built from it underlines the whole run, as `syn::Error::new_spanned` does.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Sp {
    pub start: Span,
    pub end: Span,
}

impl Sp {
    /// The span of one token.
    pub(crate) fn one(span: Span) -> Sp {
        Sp {
            start: span,
            end: span,
        }
    }

    /// The span of everything `tokens` prints as.
    pub(crate) fn of(tokens: &impl ToTokens) -> Sp {
        let mut iter = tokens.to_token_stream().into_iter();
        let start = iter.next().map_or_else(Span::call_site, |t| t.span());
        let end = iter.last().map_or(start, |t| t.span());
        Sp { start, end }
    }

    /// From the start of `self` to the end of `other`.
    pub(crate) fn to(self, other: Sp) -> Sp {
        Sp {
            start: self.start,
            end: other.end,
        }
    }

    /// An error underlining this run of tokens.
    pub(crate) fn error(self, message: impl std::fmt::Display) -> syn::Error {
        syn::Error::new_spanned(self, message)
    }
}

impl ToTokens for Sp {
    /// Two zero-width tokens carrying the start and end spans: what
    /// `syn::Error::new_spanned` needs to underline the run.
    fn to_tokens(&self, tokens: &mut TokenStream) {
        for span in [self.start, self.end] {
            let mut p = Punct::new('#', Spacing::Alone);
            p.set_span(span);
            tokens.extend([TokenTree::Punct(p)]);
        }
    }
}

/// The whole input of `network! { ... }`.
pub(crate) struct Network {
    /// Global declarations, in order.
    pub decls: Vec<Decl>,
    /// Automata and templates, in order.
    pub templates: Vec<Template>,
    /// The `system` line, if given.
    pub system: Option<System>,
    /// Errors found while converting Rust syntax that the DSL does not
    /// support; reported together with validation's.
    pub deferred: Vec<syn::Error>,
}

/// A declaration, global or local to a template.
pub(crate) enum Decl {
    Const(ConstDecl),
    Param(ParamDecl),
    Table(TableDecl),
    Var(Box<VarDecl>),
    Clock(Ident),
    Chan(ChanDecl),
    Fn(FnDecl),
}

impl Decl {
    /// The declared name.
    pub(crate) fn name(&self) -> &Ident {
        match self {
            Decl::Const(c) => &c.name,
            Decl::Param(p) => &p.name,
            Decl::Table(t) => &t.name,
            Decl::Var(v) => &v.name,
            Decl::Clock(c) => c,
            Decl::Chan(c) => &c.name,
            Decl::Fn(f) => &f.name,
        }
    }
}

/// `const NAME: i32 = VALUE;`
pub(crate) struct ConstDecl {
    pub name: Ident,
    pub value: Expr,
}

/// `param NAME: LO..=HI;`: a network parameter.
pub(crate) struct ParamDecl {
    pub name: Ident,
    pub range: Range,
}

/// `const NAME: [i32; LEN] = [..] | [v; n] | { rust };`
pub(crate) struct TableDecl {
    pub name: Ident,
    pub len: TableLen,
    pub value: TableValue,
}

/// The length written in a table's type.
pub(crate) enum TableLen {
    /// `_`: whatever the value has.
    Infer,
    /// A literal length.
    Literal(i64),
    /// The name of a constant.
    Name(Ident),
}

/// The value of a table.
pub(crate) enum TableValue {
    /// `[a, b, c]`.
    List(Vec<TableEntry>, Sp),
    /// `[v; n]`.
    Repeat(TableEntry, i64, Sp),
    /// `{ rust }`: a `Vec`, slice or array of integers.
    Splice(syn::Block),
}

/// One entry of a literal table.
pub(crate) enum TableEntry {
    /// An integer literal (possibly negated).
    Int(i64),
    /// `{ rust }`: an integer.
    Splice(syn::Block),
}

/// `var NAME: TYPE = INIT;`
pub(crate) struct VarDecl {
    pub name: Ident,
    pub elem: ElemType,
    /// `Some` for an array `[ELEM; LEN]`.
    pub len: Option<Expr>,
    pub init: Init,
}

/// The type of a variable (or of an array's elements).
pub(crate) enum ElemType {
    /// `bool`.
    Bool,
    /// A range `lo..=hi` or `lo..hi`.
    Range(Range),
}

/// A range of integers.
pub(crate) struct Range {
    pub lo: Expr,
    /// The written upper bound.
    pub hi: Expr,
    /// `..=` rather than `..`.
    pub inclusive: bool,
    pub sp: Sp,
}

/// An initial value.
pub(crate) enum Init {
    /// A single value (scalars).
    Scalar(Expr),
    /// `[a, b, c]`.
    List(Vec<Expr>, Sp),
    /// `[v; n]`.
    Repeat(Box<Expr>, Box<Expr>, Sp),
}

/// The kind of a channel.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub(crate) struct ChanKind {
    pub broadcast: bool,
    pub urgent: bool,
}

/// `[urgent] [broadcast] chan NAME;` or an array `chan NAME[LEN];`.
pub(crate) struct ChanDecl {
    pub kind: ChanKind,
    pub name: Ident,
    pub len: Option<Expr>,
}

/// The two value types.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Ty {
    Int,
    Bool,
}

impl Ty {
    /// How messages spell it.
    pub(crate) fn describe(self) -> &'static str {
        match self {
            Ty::Int => "an integer",
            Ty::Bool => "a boolean",
        }
    }
}

/// A function parameter `[mut] name: i32|bool`.
pub(crate) struct Param {
    pub name: Ident,
    pub mutable: bool,
    pub ty: Ty,
}

/// `fn name(params) [-> ty] { body }`.
pub(crate) struct FnDecl {
    pub name: Ident,
    pub params: Vec<Param>,
    pub ret: Option<(Ty, Sp)>,
    /// The body; a tail value has become a `return`.
    pub body: Vec<Stmt>,
    /// The span of the body's closing brace, where a missing value is reported.
    pub body_end: Sp,
}

/// `automaton NAME { .. }` or `template NAME(params) { .. }`.
pub(crate) struct Template {
    pub name: Ident,
    /// Whether it was written `template` (it may have parameters).
    pub is_template: bool,
    pub params: Vec<TemplateParam>,
    pub decls: Vec<Decl>,
    pub locations: Vec<Location>,
    pub edges: Vec<Edge>,
}

/// A template parameter `name: lo..=hi`.
pub(crate) struct TemplateParam {
    pub name: Ident,
    pub range: Option<Range>,
}

/// Normal, urgent or committed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum LocKind {
    Normal,
    Urgent,
    Committed,
}

/// `[init] [urgent|committed] location NAME [{ invariant: e }];`
pub(crate) struct Location {
    pub name: Ident,
    /// The span of `init`, when present.
    pub init: Option<Sp>,
    pub kind: LocKind,
    pub invariant: Option<Expr>,
}

/// `edge A -> B { select: .., guard: .., sync: .., update: { .. } }`.
pub(crate) struct Edge {
    pub source: Ident,
    pub target: Ident,
    pub selects: Vec<Select>,
    pub guard: Option<Expr>,
    pub sync: Option<SyncLabel>,
    pub update: Vec<Stmt>,
}

/// `name in lo..hi` of a `select`.
pub(crate) struct Select {
    pub name: Ident,
    /// `None` when what follows `in` is not a range (already reported).
    pub range: Option<Range>,
}

/// `c!`, `c?`, `c[i]!`.
pub(crate) struct SyncLabel {
    pub channel: Ident,
    pub index: Option<Expr>,
    pub send: bool,
}

/// The `system` line.
pub(crate) struct System {
    pub entries: Vec<SystemEntry>,
    pub sp: Sp,
}

/// `P`, `P(1)`, `P(1..=N)` or `Left = P(1)`.
pub(crate) struct SystemEntry {
    pub alias: Option<Ident>,
    pub template: Ident,
    /// `None`: no parentheses.
    pub args: Option<Vec<SystemArg>>,
    pub sp: Sp,
}

/// An argument of an instance on the `system` line.
pub(crate) enum SystemArg {
    Value(ArgValue),
    /// `lo..=hi` or `lo..hi`.
    Range {
        lo: ArgValue,
        hi: ArgValue,
        inclusive: bool,
        sp: Sp,
    },
}

/// A value the `system` line needs when the model is built.
pub(crate) enum ArgValue {
    Int(i64, Sp),
    /// A global constant.
    Name(Ident),
    /// `{ rust }`.
    Splice(syn::Block),
    /// Not one of the above (already reported).
    Error,
}

/// Assignment operators.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum AssignOp {
    Set,
    Add,
    Sub,
    Mul,
    Div,
    Rem,
}

/// A statement of an update or function body.
pub(crate) enum Stmt {
    Assign {
        target: Expr,
        op: AssignOp,
        value: Expr,
    },
    If {
        cond: Expr,
        then: Vec<Stmt>,
        otherwise: Vec<Stmt>,
    },
    Let {
        name: Ident,
        mutable: bool,
        ty: Option<(Ty, Sp)>,
        value: Expr,
    },
    For {
        name: Ident,
        range: Range,
        body: Vec<Stmt>,
    },
    Call {
        name: Ident,
        args: Vec<Expr>,
        sp: Sp,
    },
    Return {
        value: Option<Expr>,
        sp: Sp,
    },
}

/// Unary operators.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum UnOp {
    Neg,
    Not,
}

/// Binary operators.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum BinOp {
    Add,
    Sub,
    Mul,
    Div,
    Rem,
    Lt,
    Le,
    Eq,
    Ne,
    Ge,
    Gt,
    And,
    Or,
}

impl BinOp {
    pub(crate) fn is_arithmetic(self) -> bool {
        matches!(
            self,
            BinOp::Add | BinOp::Sub | BinOp::Mul | BinOp::Div | BinOp::Rem
        )
    }

    pub(crate) fn is_logical(self) -> bool {
        matches!(self, BinOp::And | BinOp::Or)
    }

    pub(crate) fn is_ordering(self) -> bool {
        matches!(self, BinOp::Lt | BinOp::Le | BinOp::Ge | BinOp::Gt)
    }

    pub(crate) fn symbol(self) -> &'static str {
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
        }
    }
}

/// A quantified expression.
pub(crate) struct Quantified {
    pub quantifier: Quantifier,
    pub var: Ident,
    pub range: Range,
    pub body: Expr,
}

/// The quantifiers, as UPPAAL spells them.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Quantifier {
    /// The conjunction of a boolean body.
    Forall,
    /// The disjunction of a boolean body.
    Exists,
    /// The sum of an integer (or boolean: 1 or 0) body.
    Sum,
}

impl Quantifier {
    pub(crate) fn keyword(self) -> &'static str {
        match self {
            Quantifier::Forall => "forall",
            Quantifier::Exists => "exists",
            Quantifier::Sum => "sum",
        }
    }
}

/// An expression; `sp` covers all of its tokens.
pub(crate) struct Expr {
    pub kind: ExprKind,
    pub sp: Sp,
}

/// The shapes of expressions.
pub(crate) enum ExprKind {
    Int(i64),
    Bool(bool),
    Name(Ident),
    Index(Box<Expr>, Box<Expr>),
    Call(Ident, Vec<Expr>),
    Unary(UnOp, Box<Expr>),
    Binary(BinOp, Box<Expr>, Box<Expr>),
    /// `if c { a } else { b }`.
    Cond(Box<Expr>, Box<Expr>, Box<Expr>),
    /// `forall (var : int[lo, hi]) body`, `exists (..)`, `sum (..)`.
    Quantified(Box<Quantified>),
    /// `{ rust }`, evaluated when the model is built.
    Splice(syn::Block),
    /// Something not supported (already reported in `Network::deferred`).
    Error,
}

impl Expr {
    /// The identifier, if the expression is a plain name.
    pub(crate) fn as_name(&self) -> Option<&Ident> {
        match &self.kind {
            ExprKind::Name(n) => Some(n),
            _ => None,
        }
    }
}
