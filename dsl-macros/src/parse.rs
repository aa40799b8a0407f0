//! From tokens to the DSL tree of `ast`.
//!
//! The structure of the DSL (declarations, automata, locations, edges, the
//! `system` line, sync labels) is parsed here with syn's combinators; a
//! mistake in it is a syntax error and stops parsing, as in Rust. Guards,
//! invariants, updates and function bodies are parsed as Rust by syn and
//! then converted; Rust that the DSL does not support (a method call, a
//! `while` loop, …) becomes an error placeholder and the error is kept in
//! [`Network::deferred`], so that it is reported with all the others.

use crate::ast::*;
use crate::quantifier;
use syn::parse::{Parse, ParseStream, Parser};
use syn::{braced, bracketed, parenthesized, Ident, Token};

mod kw {
    syn::custom_keyword!(var);
    syn::custom_keyword!(param);
    syn::custom_keyword!(clock);
    syn::custom_keyword!(chan);
    syn::custom_keyword!(broadcast);
    syn::custom_keyword!(urgent);
    syn::custom_keyword!(committed);
    syn::custom_keyword!(init);
    syn::custom_keyword!(location);
    syn::custom_keyword!(edge);
    syn::custom_keyword!(automaton);
    syn::custom_keyword!(template);
    syn::custom_keyword!(system);
    syn::custom_keyword!(invariant);
}

/// Collects the errors of conversion, which do not stop parsing.
#[derive(Default)]
struct Cx {
    errors: Vec<syn::Error>,
}

impl Cx {
    fn error(&mut self, sp: Sp, message: impl std::fmt::Display) {
        self.errors.push(sp.error(message));
    }

    /// An error placeholder expression.
    fn bad_expr(&mut self, sp: Sp, message: impl std::fmt::Display) -> Expr {
        self.error(sp, message);
        Expr {
            kind: ExprKind::Error,
            sp,
        }
    }
}

impl Parse for Network {
    fn parse(input: ParseStream) -> syn::Result<Self> {
        let mut cx = Cx::default();
        let mut decls = Vec::new();
        let mut templates = Vec::new();
        let mut system: Option<System> = None;
        while !input.is_empty() {
            let la = input.lookahead1();
            if la.peek(kw::automaton) || la.peek(kw::template) {
                templates.push(parse_template(input, &mut cx)?);
            } else if la.peek(kw::system) {
                let s = parse_system(input, &mut cx)?;
                if system.is_some() {
                    cx.error(s.sp, "a second `system` line: list every instance in one");
                } else {
                    system = Some(s);
                }
            } else if starts_decl(input) {
                decls.extend(parse_decl(input, &mut cx)?);
            } else {
                la.peek(Token![const]);
                la.peek(kw::var);
                la.peek(kw::param);
                la.peek(kw::clock);
                la.peek(kw::chan);
                la.peek(Token![fn]);
                return Err(la.error());
            }
        }
        Ok(Network {
            decls,
            templates,
            system,
            deferred: cx.errors,
        })
    }
}

/// Whether a declaration starts here (in a template, `urgent` may also
/// start a location).
fn starts_decl(input: ParseStream) -> bool {
    input.peek(Token![const])
        || input.peek(kw::var)
        || input.peek(kw::param)
        || input.peek(kw::clock)
        || input.peek(kw::chan)
        || input.peek(kw::broadcast)
        || (input.peek(kw::urgent) && (input.peek2(kw::chan) || input.peek2(kw::broadcast)))
        || input.peek(Token![fn])
}

fn parse_decl(input: ParseStream, cx: &mut Cx) -> syn::Result<Vec<Decl>> {
    if input.peek(Token![const]) {
        return parse_const(input, cx).map(|d| vec![d]);
    }
    if input.peek(kw::var) {
        return parse_var(input, cx).map(|d| vec![Decl::Var(Box::new(d))]);
    }
    if input.peek(kw::param) {
        return parse_param(input, cx).map(|d| vec![Decl::Param(d)]);
    }
    if input.peek(kw::clock) {
        input.parse::<kw::clock>()?;
        let mut out = Vec::new();
        loop {
            out.push(Decl::Clock(input.parse()?));
            if input.peek(Token![;]) {
                break;
            }
            input.parse::<Token![,]>()?;
        }
        input.parse::<Token![;]>()?;
        return Ok(out);
    }
    if input.peek(Token![fn]) {
        return parse_fn(input, cx).map(|f| vec![Decl::Fn(f)]);
    }
    parse_chan(input, cx)
}

/// `const NAME: i32 = VALUE;` or a table `const NAME: [i32; LEN] = VALUE;`.
fn parse_const(input: ParseStream, cx: &mut Cx) -> syn::Result<Decl> {
    input.parse::<Token![const]>()?;
    let name: Ident = input.parse()?;
    input.parse::<Token![:]>()?;
    if input.peek(syn::token::Bracket) {
        let content;
        bracketed!(content in input);
        let elem: Ident = content.parse()?;
        check_int_type(
            cx,
            &elem,
            "the entries of a table are integers: write `[i32; LEN]`",
        );
        content.parse::<Token![;]>()?;
        let len = if content.peek(Token![_]) {
            content.parse::<Token![_]>()?;
            TableLen::Infer
        } else if content.peek(syn::LitInt) {
            let lit: syn::LitInt = content.parse()?;
            TableLen::Literal(lit.base10_parse()?)
        } else if content.peek(Ident) {
            TableLen::Name(content.parse()?)
        } else {
            return Err(content.error(
                "expected the table's length: an integer literal, a constant's name, or `_`",
            ));
        };
        if !content.is_empty() {
            return Err(content.error("expected `]`"));
        }
        input.parse::<Token![=]>()?;
        let value: syn::Expr = input.parse()?;
        input.parse::<Token![;]>()?;
        let value = table_value(cx, &value);
        return Ok(Decl::Table(TableDecl { name, len, value }));
    }
    let ty: Ident = input.parse()?;
    check_int_type(
        cx,
        &ty,
        "constants are integers: write `i32` (a boolean constant is not supported)",
    );
    input.parse::<Token![=]>()?;
    let value: syn::Expr = input.parse()?;
    input.parse::<Token![;]>()?;
    let value = expr(cx, &value);
    Ok(Decl::Const(ConstDecl { name, value }))
}

/// `param NAME: LO..=HI;` (or `LO..HI`).
fn parse_param(input: ParseStream, cx: &mut Cx) -> syn::Result<ParamDecl> {
    input.parse::<kw::param>()?;
    let name: Ident = input.parse()?;
    input.parse::<Token![:]>()?;
    let range: syn::Expr = input.parse()?;
    input.parse::<Token![;]>()?;
    let message =
        format!("the values of parameter `{name}` are a range: write `param {name}: lo..=hi;`");
    match strip(&range) {
        syn::Expr::Range(r) if r.start.is_some() && r.end.is_some() => {
            let range = self::range(cx, r).ok_or_else(|| syn::Error::new_spanned(r, &message))?;
            Ok(ParamDecl { name, range })
        }
        other => Err(syn::Error::new_spanned(other, message)),
    }
}

fn check_int_type(cx: &mut Cx, ty: &Ident, message: &str) {
    if !is_int_type(ty) {
        cx.error(Sp::of(ty), message);
    }
}

fn is_int_type(ty: &Ident) -> bool {
    [
        "i32", "i64", "isize", "u8", "u16", "u32", "u64", "usize", "i8", "i16",
    ]
    .iter()
    .any(|t| ty == t)
}

fn table_value(cx: &mut Cx, e: &syn::Expr) -> TableValue {
    match e {
        syn::Expr::Array(a) => TableValue::List(
            a.elems.iter().map(|x| table_entry(cx, x)).collect(),
            Sp::of(a),
        ),
        syn::Expr::Repeat(r) => {
            let entry = table_entry(cx, &r.expr);
            let n = match int_literal(&r.len) {
                Some(Ok(n)) => n,
                _ => {
                    cx.error(
                        Sp::of(&r.len),
                        "the repeat count of a table must be an integer literal",
                    );
                    0
                }
            };
            TableValue::Repeat(entry, n, Sp::of(r))
        }
        syn::Expr::Block(b) if b.label.is_none() => TableValue::Splice(b.block.clone()),
        syn::Expr::Group(g) => table_value(cx, &g.expr),
        syn::Expr::Paren(p) => table_value(cx, &p.expr),
        other => {
            cx.error(
                Sp::of(other),
                "a table's value is a list `[a, b, ..]`, a repetition `[v; n]`, \
                 or a Rust block `{ .. }` giving a Vec or array of integers",
            );
            TableValue::List(Vec::new(), Sp::of(other))
        }
    }
}

fn table_entry(cx: &mut Cx, e: &syn::Expr) -> TableEntry {
    match e {
        syn::Expr::Block(b) if b.label.is_none() => TableEntry::Splice(b.block.clone()),
        _ => match int_literal(e) {
            Some(Ok(v)) => TableEntry::Int(v),
            Some(Err(err)) => {
                cx.errors.push(err);
                TableEntry::Int(0)
            }
            None => {
                cx.error(
                    Sp::of(e),
                    "a table entry is an integer literal or a Rust block `{ .. }`",
                );
                TableEntry::Int(0)
            }
        },
    }
}

/// An integer literal, possibly negated; `None` if `e` is something else.
fn int_literal(e: &syn::Expr) -> Option<syn::Result<i64>> {
    match e {
        syn::Expr::Lit(syn::ExprLit {
            lit: syn::Lit::Int(l),
            ..
        }) => Some(int_lit(l)),
        syn::Expr::Unary(syn::ExprUnary {
            op: syn::UnOp::Neg(_),
            expr,
            ..
        }) => int_literal(expr).map(|r| {
            r.and_then(|v| {
                v.checked_neg()
                    .ok_or_else(|| syn::Error::new_spanned(e, "integer literal out of range"))
            })
        }),
        syn::Expr::Group(g) => int_literal(&g.expr),
        syn::Expr::Paren(p) => int_literal(&p.expr),
        _ => None,
    }
}

fn int_lit(l: &syn::LitInt) -> syn::Result<i64> {
    if !matches!(l.suffix(), "" | "i32" | "i64") {
        return Err(syn::Error::new_spanned(
            l,
            "integer literals of the DSL are unsuffixed (or `i32`, `i64`)",
        ));
    }
    l.base10_parse::<i64>()
}

/// `var NAME: TYPE = INIT;`. The type is read up to the `=` that
/// introduces the initial value (syn would not read `0..=3 = 0` as Rust).
fn parse_var(input: ParseStream, cx: &mut Cx) -> syn::Result<VarDecl> {
    input.parse::<kw::var>()?;
    let name: Ident = input.parse()?;
    input.parse::<Token![:]>()?;
    let ty_tokens = tokens_before_assign(input)?;
    if ty_tokens.is_empty() {
        return Err(input.error(
            "expected the variable's type: a range `lo..=hi` (or `lo..hi`), `bool`, \
             or an array `[lo..=hi; N]`",
        ));
    }
    let ty: syn::Expr = syn::parse2(ty_tokens)?;
    let ty = &ty;
    let init: Option<syn::Expr> = if input.peek(Token![=]) {
        input.parse::<Token![=]>()?;
        Some(input.parse()?)
    } else {
        None
    };
    input.parse::<Token![;]>()?;
    let init = init.as_ref();
    let (elem, len) = match strip(ty) {
        syn::Expr::Repeat(r) => (elem_type(cx, &r.expr), Some(expr(cx, &r.len))),
        other => (elem_type(cx, other), None),
    };
    let init = match init {
        None => {
            cx.error(
                Sp::of(&name),
                format!("variable `{name}` needs an initial value: write `= value` after its type"),
            );
            Init::Scalar(Expr {
                kind: ExprKind::Error,
                sp: Sp::of(&name),
            })
        }
        Some(i) => match (strip(i), &len) {
            (syn::Expr::Array(a), _) => {
                Init::List(a.elems.iter().map(|x| expr(cx, x)).collect(), Sp::of(a))
            }
            (syn::Expr::Repeat(r), _) => Init::Repeat(
                Box::new(expr(cx, &r.expr)),
                Box::new(expr(cx, &r.len)),
                Sp::of(r),
            ),
            (other, Some(_)) => Init::Scalar(cx.bad_expr(
                Sp::of(other),
                "the initial value of an array is `[v; N]` or a list `[a, b, ..]`",
            )),
            (other, None) => Init::Scalar(expr(cx, other)),
        },
    };
    Ok(VarDecl {
        name,
        elem,
        len,
        init,
    })
}

/// The tokens up to (not including) a top-level `=` that is not part of
/// `==`, `<=`, `>=`, `!=`, `..=` or `=>`, or up to a `;`.
fn tokens_before_assign(input: ParseStream) -> syn::Result<proc_macro2::TokenStream> {
    use proc_macro2::{Spacing, TokenTree};
    input.step(|cursor| {
        let mut out = proc_macro2::TokenStream::new();
        let mut rest = *cursor;
        let mut prev_joint = false;
        while let Some((tt, next)) = rest.token_tree() {
            if let TokenTree::Punct(p) = &tt {
                let multi = p.spacing() == Spacing::Joint
                    && matches!(next.token_tree(), Some((TokenTree::Punct(q), _)) if q.as_char() == '=' || q.as_char() == '>');
                if p.as_char() == ';' || (p.as_char() == '=' && !prev_joint && !multi) {
                    break;
                }
                prev_joint = p.spacing() == Spacing::Joint;
            } else {
                prev_joint = false;
            }
            out.extend([tt]);
            rest = next;
        }
        Ok((out, rest))
    })
}

fn strip(e: &syn::Expr) -> &syn::Expr {
    match e {
        syn::Expr::Group(g) => strip(&g.expr),
        syn::Expr::Paren(p) => strip(&p.expr),
        other => other,
    }
}

fn elem_type(cx: &mut Cx, e: &syn::Expr) -> ElemType {
    match strip(e) {
        syn::Expr::Path(p) if p.path.is_ident("bool") => ElemType::Bool,
        syn::Expr::Range(r) => match range(cx, r) {
            Some(r) => ElemType::Range(r),
            None => ElemType::Bool,
        },
        other => {
            cx.error(
                Sp::of(other),
                "expected the variable's type: a range `lo..=hi` (or `lo..hi`), `bool`, \
                 or an array `[lo..=hi; N]`",
            );
            ElemType::Bool
        }
    }
}

fn range(cx: &mut Cx, r: &syn::ExprRange) -> Option<Range> {
    match (&r.start, &r.end) {
        (Some(lo), Some(hi)) => Some(Range {
            lo: expr(cx, lo),
            hi: expr(cx, hi),
            inclusive: matches!(r.limits, syn::RangeLimits::Closed(_)),
            sp: Sp::of(r),
        }),
        _ => {
            cx.error(
                Sp::of(r),
                "a range needs both bounds: `lo..=hi` or `lo..hi`",
            );
            None
        }
    }
}

/// A range where one is required; `message` says what is wrong otherwise.
fn range_of(cx: &mut Cx, e: &syn::Expr, message: &str) -> Option<Range> {
    match strip(e) {
        syn::Expr::Range(r) => range(cx, r),
        other => {
            cx.error(Sp::of(other), message);
            None
        }
    }
}

/// `[urgent] [broadcast] chan a, b[N], c: [N];`
fn parse_chan(input: ParseStream, cx: &mut Cx) -> syn::Result<Vec<Decl>> {
    let mut kind = ChanKind::default();
    loop {
        if input.peek(kw::urgent) {
            let k: kw::urgent = input.parse()?;
            if kind.urgent {
                cx.error(Sp::of(&k), "`urgent` is written twice");
            }
            kind.urgent = true;
        } else if input.peek(kw::broadcast) {
            let k: kw::broadcast = input.parse()?;
            if kind.broadcast {
                cx.error(Sp::of(&k), "`broadcast` is written twice");
            }
            kind.broadcast = true;
        } else {
            break;
        }
    }
    input.parse::<kw::chan>()?;
    let mut out = Vec::new();
    loop {
        let name: Ident = input.parse()?;
        let len = if input.peek(syn::token::Bracket) {
            let content;
            bracketed!(content in input);
            Some(expr(cx, &content.parse()?))
        } else if input.peek(Token![:]) {
            input.parse::<Token![:]>()?;
            let content;
            bracketed!(content in input);
            Some(expr(cx, &content.parse()?))
        } else {
            None
        };
        out.push(Decl::Chan(ChanDecl { kind, name, len }));
        if input.peek(Token![;]) {
            break;
        }
        input.parse::<Token![,]>()?;
    }
    input.parse::<Token![;]>()?;
    Ok(out)
}

fn value_type(cx: &mut Cx, ty: &syn::Type) -> (Ty, Sp) {
    let sp = Sp::of(ty);
    if let syn::Type::Path(p) = ty {
        if p.qself.is_none() {
            if let Some(id) = p.path.get_ident() {
                if id == "bool" {
                    return (Ty::Bool, sp);
                }
                if is_int_type(id) {
                    return (Ty::Int, sp);
                }
            }
        }
    }
    cx.error(sp, "expected `i32` or `bool`");
    (Ty::Int, sp)
}

/// `fn name(a: i32, mut b: bool) -> i32 { .. }`
fn parse_fn(input: ParseStream, cx: &mut Cx) -> syn::Result<FnDecl> {
    input.parse::<Token![fn]>()?;
    let name: Ident = input.parse()?;
    let content;
    parenthesized!(content in input);
    let mut params = Vec::new();
    while !content.is_empty() {
        let mutable = content.parse::<Option<Token![mut]>>()?.is_some();
        let pname: Ident = content.parse()?;
        content.parse::<Token![:]>()?;
        let ty: syn::Type = content.parse()?;
        let (ty, _) = value_type(cx, &ty);
        params.push(Param {
            name: pname,
            mutable,
            ty,
        });
        if content.is_empty() {
            break;
        }
        content.parse::<Token![,]>()?;
    }
    let ret = if input.peek(Token![->]) {
        input.parse::<Token![->]>()?;
        let ty: syn::Type = input.parse()?;
        Some(value_type(cx, &ty))
    } else {
        None
    };
    let block: syn::Block = input.parse()?;
    let body_end = Sp::one(block.brace_token.span.close());
    let body = stmts(cx, &block, ret.is_some());
    Ok(FnDecl {
        name,
        params,
        ret,
        body,
        body_end,
    })
}

fn parse_template(input: ParseStream, cx: &mut Cx) -> syn::Result<Template> {
    let is_template = if input.peek(kw::template) {
        input.parse::<kw::template>()?;
        true
    } else {
        input.parse::<kw::automaton>()?;
        false
    };
    let name: Ident = input.parse()?;
    let mut params = Vec::new();
    if input.peek(syn::token::Paren) {
        let content;
        let paren = parenthesized!(content in input);
        if !is_template {
            cx.error(
                Sp::one(paren.span.join()),
                format!("an automaton has no parameters: write `template {name}(..)`"),
            );
        }
        while !content.is_empty() {
            let pname: Ident = content.parse()?;
            content.parse::<Token![:]>()?;
            let r: syn::Expr = content.parse()?;
            let range = range_of(
                cx,
                &r,
                "a template parameter's type is a range of constants, `lo..=hi` or `lo..hi`",
            );
            params.push(TemplateParam { name: pname, range });
            if content.is_empty() {
                break;
            }
            content.parse::<Token![,]>()?;
        }
    }
    let content;
    braced!(content in input);
    let mut decls = Vec::new();
    let mut locations = Vec::new();
    let mut edges = Vec::new();
    while !content.is_empty() {
        if starts_decl(&content) {
            decls.extend(parse_decl(&content, cx)?);
        } else if content.peek(kw::edge) {
            edges.push(parse_edge(&content, cx)?);
        } else if content.peek(kw::location)
            || content.peek(kw::init)
            || content.peek(kw::urgent)
            || content.peek(kw::committed)
        {
            locations.push(parse_location(&content, cx)?);
        } else {
            let la = content.lookahead1();
            la.peek(kw::location);
            la.peek(kw::init);
            la.peek(kw::urgent);
            la.peek(kw::committed);
            la.peek(kw::edge);
            la.peek(kw::var);
            la.peek(kw::clock);
            la.peek(Token![const]);
            la.peek(kw::chan);
            la.peek(Token![fn]);
            return Err(la.error());
        }
    }
    Ok(Template {
        name,
        is_template,
        params,
        decls,
        locations,
        edges,
    })
}

/// `[init] [urgent | committed] location NAME [{ invariant: e }] [;]`
fn parse_location(input: ParseStream, cx: &mut Cx) -> syn::Result<Location> {
    let mut init = None;
    let mut kind = LocKind::Normal;
    let mut kind_sp: Option<Sp> = None;
    loop {
        if input.peek(kw::init) {
            let k: kw::init = input.parse()?;
            if init.is_some() {
                cx.error(Sp::of(&k), "`init` is written twice");
            }
            init = Some(Sp::of(&k));
        } else if input.peek(kw::urgent) || input.peek(kw::committed) {
            let (k, sp) = if input.peek(kw::urgent) {
                (LocKind::Urgent, Sp::of(&input.parse::<kw::urgent>()?))
            } else {
                (LocKind::Committed, Sp::of(&input.parse::<kw::committed>()?))
            };
            if kind_sp.is_some() {
                cx.error(sp, "a location is either `urgent` or `committed`, not both");
            }
            kind = k;
            kind_sp = Some(sp);
        } else {
            break;
        }
    }
    input.parse::<kw::location>()?;
    let name: Ident = input.parse()?;
    let mut invariant = None;
    if input.peek(syn::token::Brace) {
        let content;
        braced!(content in input);
        while !content.is_empty() {
            let field: Ident = content.parse()?;
            if field != "invariant" {
                return Err(syn::Error::new_spanned(
                    &field,
                    format!("unknown location field `{field}`: expected `invariant`"),
                ));
            }
            content.parse::<Token![:]>()?;
            let e: syn::Expr = content.parse()?;
            let e = expr(cx, &e);
            if invariant.is_some() {
                cx.error(
                    Sp::of(&field),
                    "`invariant` is written twice: combine them with `&&`",
                );
            } else {
                invariant = Some(e);
            }
            if content.is_empty() {
                break;
            }
            content.parse::<Token![,]>()?;
        }
        input.parse::<Option<Token![;]>>()?;
    } else {
        input.parse::<Token![;]>()?;
    }
    Ok(Location {
        name,
        init,
        kind,
        invariant,
    })
}

/// `edge A -> B { select: i in 0..N, guard: .., sync: c!, update: { .. } }`
/// (fields in any order, each optional) or `edge A -> B;`.
fn parse_edge(input: ParseStream, cx: &mut Cx) -> syn::Result<Edge> {
    input.parse::<kw::edge>()?;
    let source: Ident = input.parse()?;
    input.parse::<Token![->]>()?;
    let target: Ident = input.parse()?;
    let mut edge = Edge {
        source,
        target,
        selects: Vec::new(),
        guard: None,
        sync: None,
        update: Vec::new(),
    };
    if !input.peek(syn::token::Brace) {
        input.parse::<Token![;]>()?;
        return Ok(edge);
    }
    let content;
    braced!(content in input);
    let mut seen: Vec<String> = Vec::new();
    while !content.is_empty() {
        let field: Ident = content.parse()?;
        let fname = field.to_string();
        content.parse::<Token![:]>()?;
        if seen.contains(&fname) && fname != "select" {
            cx.error(Sp::of(&field), format!("`{fname}` is written twice"));
        }
        seen.push(fname.clone());
        match fname.as_str() {
            "select" => loop {
                let name: Ident = content.parse()?;
                content.parse::<Token![in]>()?;
                let r: syn::Expr = content.parse()?;
                let message = format!(
                    "`select` ranges over a range: `{name} in lo..hi` or `{name} in lo..=hi`"
                );
                let range = range_of(cx, &r, &message);
                edge.selects.push(Select { name, range });
                if content.peek(Token![,]) && content.peek2(Ident) && content.peek3(Token![in]) {
                    content.parse::<Token![,]>()?;
                } else {
                    break;
                }
            },
            "guard" => {
                let e: syn::Expr = content.parse()?;
                let e = expr(cx, &e);
                if edge.guard.is_none() {
                    edge.guard = Some(e);
                }
            }
            "sync" => {
                let s = parse_sync(&content, cx)?;
                if edge.sync.is_none() {
                    edge.sync = Some(s);
                }
            }
            "update" => {
                let block: syn::Block = content.parse()?;
                let body = stmts(cx, &block, false);
                edge.update.extend(body);
            }
            _ => {
                let expected = "expected `select`, `guard`, `sync` or `update`";
                let message = format!("unknown edge field `{fname}`: {expected}");
                return Err(syn::Error::new_spanned(&field, message));
            }
        }
        if content.is_empty() {
            break;
        }
        content.parse::<Token![,]>()?;
    }
    Ok(edge)
}

/// `c!`, `c?`, `c[i]!`: not Rust, so parsed by hand.
fn parse_sync(input: ParseStream, cx: &mut Cx) -> syn::Result<SyncLabel> {
    let channel: Ident = input.parse()?;
    let index = if input.peek(syn::token::Bracket) {
        let content;
        bracketed!(content in input);
        let e: syn::Expr = content.parse()?;
        Some(expr(cx, &e))
    } else {
        None
    };
    let send = if input.peek(Token![!]) {
        input.parse::<Token![!]>()?;
        true
    } else if input.peek(Token![?]) {
        input.parse::<Token![?]>()?;
        false
    } else {
        return Err(input.error("expected `!` (send) or `?` (receive) after the channel"));
    };
    Ok(SyncLabel {
        channel,
        index,
        send,
    })
}

/// `system C, P(1..=N), Left = P(1);`
fn parse_system(input: ParseStream, cx: &mut Cx) -> syn::Result<System> {
    let kw: kw::system = input.parse()?;
    let mut entries = Vec::new();
    loop {
        let alias = if input.peek(Ident) && input.peek2(Token![=]) {
            let a: Ident = input.parse()?;
            input.parse::<Token![=]>()?;
            Some(a)
        } else {
            None
        };
        let template: Ident = input.parse()?;
        let start = Sp::of(alias.as_ref().unwrap_or(&template));
        let mut sp = start.to(Sp::of(&template));
        let args = if input.peek(syn::token::Paren) {
            let content;
            let paren = parenthesized!(content in input);
            sp = start.to(Sp::one(paren.span.close()));
            let list = content.parse_terminated(syn::Expr::parse, Token![,])?;
            Some(list.iter().map(|a| system_arg(cx, a)).collect())
        } else {
            None
        };
        entries.push(SystemEntry {
            alias,
            template,
            args,
            sp,
        });
        if input.peek(Token![;]) {
            break;
        }
        input.parse::<Token![,]>()?;
    }
    let semi: Token![;] = input.parse()?;
    Ok(System {
        entries,
        sp: Sp::of(&kw).to(Sp::of(&semi)),
    })
}

fn system_arg(cx: &mut Cx, e: &syn::Expr) -> SystemArg {
    match strip(e) {
        syn::Expr::Range(r) => match (&r.start, &r.end) {
            (Some(lo), Some(hi)) => SystemArg::Range {
                lo: arg_value(cx, lo),
                hi: arg_value(cx, hi),
                inclusive: matches!(r.limits, syn::RangeLimits::Closed(_)),
                sp: Sp::of(r),
            },
            _ => {
                cx.error(
                    Sp::of(r),
                    "a range needs both bounds: `lo..=hi` or `lo..hi`",
                );
                SystemArg::Value(ArgValue::Error)
            }
        },
        other => SystemArg::Value(arg_value(cx, other)),
    }
}

fn arg_value(cx: &mut Cx, e: &syn::Expr) -> ArgValue {
    if let Some(v) = int_literal(e) {
        return match v {
            Ok(v) => ArgValue::Int(v, Sp::of(e)),
            Err(err) => {
                cx.errors.push(err);
                ArgValue::Error
            }
        };
    }
    match strip(e) {
        syn::Expr::Path(p) if p.path.get_ident().is_some() && p.qself.is_none() => {
            ArgValue::Name(p.path.segments[0].ident.clone())
        }
        syn::Expr::Block(b) if b.label.is_none() => ArgValue::Splice(b.block.clone()),
        other => {
            cx.error(
                Sp::of(other),
                "an instance argument is an integer literal, a global constant, \
                 a Rust block `{ .. }`, or a range of those",
            );
            ArgValue::Error
        }
    }
}

// ---- Rust statements and expressions -> the DSL tree ----

/// The statements of a block. With `value`, the block's tail expression is
/// the function's result and becomes a `return`.
fn stmts(cx: &mut Cx, block: &syn::Block, value: bool) -> Vec<Stmt> {
    let mut out = Vec::new();
    let n = block.stmts.len();
    for (i, s) in block.stmts.iter().enumerate() {
        match s {
            syn::Stmt::Expr(e, None) if i + 1 == n && value => tail(cx, e, &mut out),
            s => stmt(cx, s, &mut out),
        }
    }
    out
}

/// A tail expression of a function with a result.
fn tail(cx: &mut Cx, e: &syn::Expr, out: &mut Vec<Stmt>) {
    match e {
        syn::Expr::If(i) if i.else_branch.is_some() && !is_pure_if(i) => {
            let cond = expr(cx, &i.cond);
            let then = stmts(cx, &i.then_branch, true);
            let otherwise = match i.else_branch.as_ref().map(|(_, e)| &**e) {
                Some(syn::Expr::Block(b)) => stmts(cx, &b.block, true),
                Some(other) => {
                    let mut v = Vec::new();
                    tail(cx, other, &mut v);
                    v
                }
                None => Vec::new(),
            };
            out.push(Stmt::If {
                cond,
                then,
                otherwise,
            });
        }
        syn::Expr::If(i) if i.else_branch.is_none() => expr_stmt(cx, e, out),
        syn::Expr::Return(_) | syn::Expr::ForLoop(_) => expr_stmt(cx, e, out),
        syn::Expr::Group(g) => tail(cx, &g.expr, out),
        e => {
            let value = expr(cx, e);
            out.push(Stmt::Return {
                sp: value.sp,
                value: Some(value),
            });
        }
    }
}

/// Whether every branch of an `if` chain is a single expression, so that it
/// is a conditional expression.
fn is_pure_if(i: &syn::ExprIf) -> bool {
    let single = |b: &syn::Block| matches!(b.stmts.as_slice(), [syn::Stmt::Expr(_, None)]);
    single(&i.then_branch)
        && match i.else_branch.as_ref().map(|(_, e)| &**e) {
            Some(syn::Expr::Block(b)) => single(&b.block),
            Some(syn::Expr::If(inner)) => is_pure_if(inner),
            _ => false,
        }
}

fn stmt(cx: &mut Cx, s: &syn::Stmt, out: &mut Vec<Stmt>) {
    match s {
        syn::Stmt::Local(l) => {
            let sp = Sp::of(l);
            let (pat, ty) = match &l.pat {
                syn::Pat::Type(t) => (&*t.pat, Some(value_type(cx, &t.ty))),
                p => (p, None),
            };
            let syn::Pat::Ident(pi) = pat else {
                cx.error(Sp::of(pat), "expected a name: `let name = value;`");
                return;
            };
            if pi.by_ref.is_some() || pi.subpat.is_some() {
                cx.error(Sp::of(pat), "expected a name: `let name = value;`");
                return;
            }
            let Some(init) = &l.init else {
                cx.error(sp, "a `let` needs a value: `let name = value;`");
                return;
            };
            if let Some((_, d)) = &init.diverge {
                cx.error(Sp::of(d), "`let .. else` is not supported");
            }
            out.push(Stmt::Let {
                name: pi.ident.clone(),
                mutable: pi.mutability.is_some(),
                ty,
                value: expr(cx, &init.expr),
            });
        }
        syn::Stmt::Item(i) => cx.error(
            Sp::of(i),
            "items cannot be declared here; declare functions and constants in the network",
        ),
        syn::Stmt::Macro(m) => cx.error(Sp::of(m), "macros are not supported here"),
        syn::Stmt::Expr(e, _) => expr_stmt(cx, e, out),
    }
}

fn expr_stmt(cx: &mut Cx, e: &syn::Expr, out: &mut Vec<Stmt>) {
    let sp = Sp::of(e);
    match e {
        syn::Expr::Assign(a) => out.push(Stmt::Assign {
            target: expr(cx, &a.left),
            op: AssignOp::Set,
            value: expr(cx, &a.right),
        }),
        syn::Expr::Binary(b) if compound(&b.op).is_some() => match compound(&b.op) {
            Some(Some(op)) => out.push(Stmt::Assign {
                target: expr(cx, &b.left),
                op,
                value: expr(cx, &b.right),
            }),
            _ => cx.error(
                Sp::of(&b.op),
                "bitwise operators are not supported; the DSL has integers and booleans",
            ),
        },
        syn::Expr::If(i) => {
            let cond = expr(cx, &i.cond);
            let then = stmts(cx, &i.then_branch, false);
            let otherwise = match i.else_branch.as_ref().map(|(_, e)| &**e) {
                Some(syn::Expr::Block(b)) => stmts(cx, &b.block, false),
                Some(other) => {
                    let mut v = Vec::new();
                    expr_stmt(cx, other, &mut v);
                    v
                }
                None => Vec::new(),
            };
            out.push(Stmt::If {
                cond,
                then,
                otherwise,
            });
        }
        syn::Expr::Call(c) => match call_name(&c.func) {
            Some(name) => out.push(Stmt::Call {
                name,
                args: c.args.iter().map(|a| expr(cx, a)).collect(),
                sp,
            }),
            None => cx.error(
                Sp::of(&c.func),
                "only functions declared in the network can be called, by name",
            ),
        },
        syn::Expr::Return(r) => out.push(Stmt::Return {
            value: r.expr.as_ref().map(|v| expr(cx, v)),
            sp,
        }),
        syn::Expr::ForLoop(f) => {
            let name = match &*f.pat {
                syn::Pat::Ident(pi) if pi.by_ref.is_none() && pi.subpat.is_none() => {
                    pi.ident.clone()
                }
                p => {
                    cx.error(Sp::of(p), "expected a name: `for i in lo..hi { .. }`");
                    return;
                }
            };
            if let Some(l) = &f.label {
                cx.error(Sp::of(l), "loop labels are not supported");
            }
            let message = "a `for` loop runs over a range of constants, `lo..hi` or `lo..=hi`";
            let Some(range) = range_of(cx, &f.expr, message) else {
                return;
            };
            let body = stmts(cx, &f.body, false);
            out.push(Stmt::For { name, range, body });
        }
        syn::Expr::While(_) | syn::Expr::Loop(_) => cx.error(
            sp,
            "only `for i in lo..hi { .. }` loops with constant bounds are supported",
        ),
        syn::Expr::Group(g) => expr_stmt(cx, &g.expr, out),
        syn::Expr::Block(b) => cx.error(
            Sp::one(b.block.brace_token.span.join()),
            "a block is not a statement here; use `if`, or put Rust code \
             inside an expression as `{ .. }`",
        ),
        other => cx.error(
            Sp::of(other),
            "expected a statement: an assignment, `let`, `if`, `for`, a call or `return`",
        ),
    }
}

/// `Some(Some(op))` for a compound assignment the DSL has, `Some(None)` for
/// a bitwise one, `None` for other operators.
fn compound(op: &syn::BinOp) -> Option<Option<AssignOp>> {
    use syn::BinOp as B;
    Some(match op {
        B::AddAssign(_) => Some(AssignOp::Add),
        B::SubAssign(_) => Some(AssignOp::Sub),
        B::MulAssign(_) => Some(AssignOp::Mul),
        B::DivAssign(_) => Some(AssignOp::Div),
        B::RemAssign(_) => Some(AssignOp::Rem),
        B::BitXorAssign(_)
        | B::BitAndAssign(_)
        | B::BitOrAssign(_)
        | B::ShlAssign(_)
        | B::ShrAssign(_) => None,
        _ => return None,
    })
}

fn call_name(func: &syn::Expr) -> Option<Ident> {
    match strip(func) {
        syn::Expr::Path(p) if p.qself.is_none() => p.path.get_ident().cloned(),
        _ => None,
    }
}

/// Converts a Rust expression.
fn expr(cx: &mut Cx, e: &syn::Expr) -> Expr {
    let sp = Sp::of(e);
    let kind = match e {
        syn::Expr::Lit(l) => match &l.lit {
            syn::Lit::Int(i) => match int_lit(i) {
                Ok(v) => ExprKind::Int(v),
                Err(err) => {
                    cx.errors.push(err);
                    ExprKind::Error
                }
            },
            syn::Lit::Bool(b) => ExprKind::Bool(b.value),
            _ => return cx.bad_expr(sp, "the DSL has integers and booleans only"),
        },
        syn::Expr::Path(p) => {
            if p.qself.is_none() {
                if let Some(id) = p.path.get_ident() {
                    return Expr {
                        kind: ExprKind::Name(id.clone()),
                        sp,
                    };
                }
            }
            return cx.bad_expr(
                sp,
                "paths are not supported: name a declaration of the network, \
                 or write a Rust value as `{ .. }`",
            );
        }
        // A quantifier's parentheses carry only its keyword's span.
        syn::Expr::Paren(p) if is_quantifier(&p.expr) => return expr(cx, &p.expr),
        syn::Expr::Paren(p) => return expr(cx, &p.expr).with_sp(sp),
        syn::Expr::Group(g) => return expr(cx, &g.expr),
        syn::Expr::Unary(u) => {
            let op = match u.op {
                syn::UnOp::Neg(_) => UnOp::Neg,
                syn::UnOp::Not(_) => UnOp::Not,
                _ => return cx.bad_expr(Sp::of(&u.op), "dereference is not supported"),
            };
            ExprKind::Unary(op, Box::new(expr(cx, &u.expr)))
        }
        syn::Expr::Binary(b) => {
            use syn::BinOp as B;
            let op = match b.op {
                B::Add(_) => BinOp::Add,
                B::Sub(_) => BinOp::Sub,
                B::Mul(_) => BinOp::Mul,
                B::Div(_) => BinOp::Div,
                B::Rem(_) => BinOp::Rem,
                B::And(_) => BinOp::And,
                B::Or(_) => BinOp::Or,
                B::Eq(_) => BinOp::Eq,
                B::Lt(_) => BinOp::Lt,
                B::Le(_) => BinOp::Le,
                B::Ne(_) => BinOp::Ne,
                B::Ge(_) => BinOp::Ge,
                B::Gt(_) => BinOp::Gt,
                B::BitXor(_) | B::BitAnd(_) | B::BitOr(_) | B::Shl(_) | B::Shr(_) => {
                    return cx.bad_expr(
                        Sp::of(&b.op),
                        "bitwise operators are not supported; for booleans use `&&` and `||`",
                    )
                }
                _ => {
                    return cx.bad_expr(
                        sp,
                        "an assignment is a statement, not a value: put it in an `update` block",
                    )
                }
            };
            ExprKind::Binary(op, Box::new(expr(cx, &b.left)), Box::new(expr(cx, &b.right)))
        }
        syn::Expr::Index(i) => {
            ExprKind::Index(Box::new(expr(cx, &i.expr)), Box::new(expr(cx, &i.index)))
        }
        syn::Expr::Call(c) => match call_name(&c.func) {
            Some(name) => ExprKind::Call(name, c.args.iter().map(|a| expr(cx, a)).collect()),
            None => {
                return cx.bad_expr(
                    Sp::of(&c.func),
                    "only functions declared in the network (and `min`, `max`, `abs`) \
                     can be called, by name",
                )
            }
        },
        syn::Expr::If(i) => return cond(cx, i),
        syn::Expr::Block(b) if b.label.is_none() => ExprKind::Splice(b.block.clone()),
        syn::Expr::MethodCall(m) => {
            return cx.bad_expr(
                Sp::of(&m.method),
                "method calls are not supported: call a function of the network as `f(x)`, \
                 or compute a Rust value in a block `{ .. }`",
            )
        }
        syn::Expr::Field(f) => {
            return cx.bad_expr(
                sp,
                format!(
                    "field access is not supported; to use a Rust value, write it in a block: `{{ {} }}`",
                    quote::ToTokens::to_token_stream(f)
                ),
            )
        }
        syn::Expr::Cast(c) => {
            return cx.bad_expr(
                Sp::of(&c.as_token).to(Sp::of(&c.ty)),
                "casts are not needed: the DSL's integers are mathematical integers",
            )
        }
        syn::Expr::Assign(_) => {
            return cx.bad_expr(
                sp,
                "an assignment is a statement, not a value: put it in an `update` block",
            )
        }
        syn::Expr::Range(_) => return cx.bad_expr(sp, "a range is not a value"),
        syn::Expr::Macro(m) if m.mac.path.is_ident(quantifier::MACRO) => {
            return quantified(cx, m.mac.tokens.clone())
        }
        syn::Expr::Macro(_) => return cx.bad_expr(sp, "macros are not supported here"),
        _ => return cx.bad_expr(sp, "this Rust expression is not supported by the DSL"),
    };
    Expr { kind, sp }
}

fn is_quantifier(e: &syn::Expr) -> bool {
    matches!(e, syn::Expr::Macro(m) if m.mac.path.is_ident(quantifier::MACRO))
}

/// The tokens of a quantifier wrapped by [`quantifier::wrap`]:
/// `forall (i : int[lo, hi]) body`, the range also `lo..=hi` or `lo..hi`.
fn quantified(cx: &mut Cx, tokens: proc_macro2::TokenStream) -> Expr {
    let parsed = (|input: ParseStream| quantified_parts(cx, input)).parse2(tokens);
    match parsed {
        Ok(e) => e,
        Err(err) => {
            let sp = Sp::one(err.span());
            cx.errors.push(err);
            Expr {
                kind: ExprKind::Error,
                sp,
            }
        }
    }
}

fn quantified_parts(cx: &mut Cx, input: ParseStream) -> syn::Result<Expr> {
    let keyword: Ident = input.parse()?;
    let quantifier = match keyword.to_string().as_str() {
        "forall" => Quantifier::Forall,
        "exists" => Quantifier::Exists,
        _ => Quantifier::Sum,
    };
    let kw = quantifier.keyword();
    let spelling = format!("`{kw} (i : int[lo, hi]) e`");
    let head;
    parenthesized!(head in input);
    let var: Ident = head.parse()?;
    if head.peek(Token![in]) {
        let t: Token![in] = head.parse()?;
        return Err(syn::Error::new_spanned(
            t,
            format!("a quantifier is written as in UPPAAL: {spelling} (or `{var} : lo..=hi`)"),
        ));
    }
    head.parse::<Token![:]>()?;
    if head.is_empty() {
        return Err(head.error(format!("expected the range of `{var}`: {spelling}")));
    }
    let range = if head.peek(Ident) && head.peek2(syn::token::Bracket) {
        let int: Ident = head.parse()?;
        if int != "int" {
            return Err(syn::Error::new_spanned(
                &int,
                format!("expected `int[lo, hi]`, the range of `{var}`"),
            ));
        }
        let bounds;
        let brackets = bracketed!(bounds in head);
        let pair = bounds.parse_terminated(syn::Expr::parse, Token![,])?;
        if pair.len() != 2 || pair.trailing_punct() {
            return Err(syn::Error::new(
                brackets.span.join(),
                format!("`int[lo, hi]` has two bounds, both included: {spelling}"),
            ));
        }
        Range {
            lo: expr(cx, &pair[0]),
            hi: expr(cx, &pair[1]),
            inclusive: true,
            sp: Sp::of(&int).to(Sp::one(brackets.span.close())),
        }
    } else {
        let r: syn::Expr = head.parse()?;
        match strip(&r) {
            syn::Expr::Range(range) if range.start.is_some() && range.end.is_some() => {
                let message = format!("expected the range of `{var}`: {spelling}");
                match self::range(cx, range) {
                    Some(r) => r,
                    None => return Err(syn::Error::new_spanned(range, message)),
                }
            }
            syn::Expr::Path(p) if p.path.get_ident().is_some() => {
                return Err(syn::Error::new_spanned(
                    &r,
                    format!(
                        "`network!` has no typedefs: write the range of `{var}` as `int[lo, hi]` or `lo..=hi`"
                    ),
                ))
            }
            _ => {
                return Err(syn::Error::new_spanned(
                    &r,
                    format!("expected the range of `{var}`: {spelling}"),
                ))
            }
        }
    };
    if !head.is_empty() {
        return Err(head.error(format!("unexpected tokens after the range of `{var}`")));
    }
    if input.is_empty() {
        return Err(syn::Error::new_spanned(
            &keyword,
            format!("`{kw} ({var} : ..)` needs a body: the expression it quantifies over"),
        ));
    }
    let body: syn::Expr = input.parse()?;
    if !input.is_empty() {
        return Err(input.error("expected the end of the quantified expression"));
    }
    let body = expr(cx, &body);
    let sp = Sp::of(&keyword).to(body.sp);
    Ok(Expr {
        kind: ExprKind::Quantified(Box::new(Quantified {
            quantifier,
            var,
            range,
            body,
        })),
        sp,
    })
}

/// `if c { a } else { b }` as a value.
fn cond(cx: &mut Cx, i: &syn::ExprIf) -> Expr {
    let sp = Sp::of(i);
    let c = expr(cx, &i.cond);
    let then = branch(cx, &i.then_branch);
    let otherwise = match i.else_branch.as_ref().map(|(_, e)| &**e) {
        Some(syn::Expr::Block(b)) => branch(cx, &b.block),
        Some(syn::Expr::If(inner)) => cond(cx, inner),
        Some(other) => expr(cx, other),
        None => {
            return cx.bad_expr(
                Sp::of(&i.if_token).to(Sp::one(i.then_branch.brace_token.span.close())),
                "an `if` used as a value needs an `else` branch",
            )
        }
    };
    Expr {
        kind: ExprKind::Cond(Box::new(c), Box::new(then), Box::new(otherwise)),
        sp,
    }
}

/// A branch of a conditional expression: a single expression in braces.
fn branch(cx: &mut Cx, b: &syn::Block) -> Expr {
    match b.stmts.as_slice() {
        [syn::Stmt::Expr(e, None)] => expr(cx, e),
        _ => cx.bad_expr(
            Sp::one(b.brace_token.span.join()),
            "a branch of an `if` used as a value holds a single expression",
        ),
    }
}

impl Expr {
    fn with_sp(mut self, sp: Sp) -> Expr {
        self.sp = sp;
        self
    }
}
