//! From a checked DSL tree to calls of the public builder API.
//!
//! The generated expression has type `Result<Network, ModelError>`:
//!
//! ```text
//! '__clocksmith_network: {
//!     let mut builder = NetworkBuilder::new();
//!     builder.constant("W", ast::Expr::Int(120));
//!     builder.constant("DS", match __private::value({ p.ds }, ..) {
//!         Ok(v) => v,
//!         Err(e) => break '__clocksmith_network Err(e),
//!     });
//!     let template = builder.automaton("C");
//!     template.location("Sense").initial().invariant(/* ast::Expr */);
//!     ...
//!     builder.build()
//! }
//! ```
//!
//! Expressions and statements become `syntax::ast` trees. Rust blocks
//! `{ .. }` are spliced in unchanged, so they run in the user's scope,
//! when the expression is evaluated, in declaration order; their values go
//! through the conversion traits of `__private`. The builder's locals and
//! the label are `Span::mixed_site()`, invisible to user code; what is
//! generated for a declaration carries the span of the user's tokens, so
//! that rustc's own errors (a block of the wrong type) land on the DSL line.

use crate::ast::*;
use crate::validate::Checked;
use proc_macro2::{Span, TokenStream};
use quote::{quote, quote_spanned, ToTokens};
use syn::{Ident, Lifetime};

/// The expression a network expands to.
pub(crate) fn network(net: &Network, checked: &Checked) -> TokenStream {
    let mut l = Lower {
        p: quote!(::clocksmith::__private),
        b: Ident::new("__clocksmith_builder", Span::mixed_site()),
        label: Lifetime::new("'__clocksmith_network", Span::mixed_site()),
        globals: Ident::new("__clocksmith_globals", Span::mixed_site()),
        uses_label: false,
        checked,
        template: None,
        at: String::new(),
    };
    let p = l.p.clone();
    let b = l.b.clone();
    let mut body = TokenStream::new();
    let owner = b.to_token_stream();
    for d in &net.decls {
        body.extend(l.decl(&owner, d, "global"));
    }
    let mut system = TokenStream::new();
    let mut needs_globals = false;
    if let Some(s) = &net.system {
        for e in &s.entries {
            system.extend(l.system_entry(e, &mut needs_globals));
        }
    }
    if needs_globals {
        // Values of global constants that depend on Rust blocks: build the
        // globals alone (no template has been added yet) and read them off.
        let built = l.try_(quote!(#b.clone().build()));
        let globals = &l.globals;
        body.extend(quote!(let #globals = #built;));
    }
    for (i, t) in net.templates.iter().enumerate() {
        l.template = Some(i);
        body.extend(l.template(t));
    }
    l.template = None;
    body.extend(system);
    let block = quote! {
        let mut #b = #p::NetworkBuilder::new();
        #body
        #b.build()
    };
    if l.uses_label {
        let label = &l.label;
        quote!({ #label: { #block } })
    } else {
        quote!({ #block })
    }
}

/// What the macro expands to when the input has errors: the errors, and an
/// expression of the right type that does not produce errors of its own.
pub(crate) fn stub(errors: syn::Error) -> TokenStream {
    let errors = errors.to_compile_error();
    quote!({
        #errors
        ::clocksmith::__private::stub()
    })
}

struct Lower<'a> {
    /// The path of the facade's `__private` module.
    p: TokenStream,
    /// The builder.
    b: Ident,
    /// The label of the generated block, for `break` on an error.
    label: Lifetime,
    /// The network of the globals alone, when the system line needs it.
    globals: Ident,
    uses_label: bool,
    checked: &'a Checked,
    /// The template being lowered.
    template: Option<usize>,
    /// Where the current declaration is, for the errors of `{ }` values.
    at: String,
}

fn lit(s: impl std::fmt::Display, span: Span) -> syn::LitStr {
    syn::LitStr::new(&s.to_string(), span)
}

impl Lower<'_> {
    /// `e`, a `Result<T, ModelError>`, unwrapped; an error leaves the block.
    fn try_(&mut self, e: TokenStream) -> TokenStream {
        self.uses_label = true;
        let label = &self.label;
        let v = Ident::new("value", Span::mixed_site());
        let err = Ident::new("error", Span::mixed_site());
        quote! {
            match #e {
                ::core::result::Result::Ok(#v) => #v,
                ::core::result::Result::Err(#err) => {
                    // Bound first: `break 'label ::path` reads to syn as `break 'label: ..`.
                    let #err = ::core::result::Result::Err(#err);
                    break #label #err;
                }
            }
        }
    }

    /// A Rust block's value converted by `__private::{value, int}`.
    fn splice(&mut self, func: &str, block: &syn::Block) -> TokenStream {
        let p = &self.p;
        let span = block.brace_token.span.join();
        let func = Ident::new(func, span);
        let at = lit(&self.at, span);
        let text = lit(block_text(block), span);
        let block = user_block(block);
        let call = quote_spanned!(span=> #p::#func(#block, #at, #text));
        self.try_(call)
    }

    // ---- declarations ----

    fn decl(&mut self, owner: &TokenStream, d: &Decl, scope: &str) -> TokenStream {
        let p = self.p.clone();
        let name = d.name();
        let n = lit(name, name.span());
        let kind = match d {
            Decl::Const(_) | Decl::Table(_) => "constant",
            Decl::Param(_) => "parameter",
            Decl::Var(_) => "variable",
            Decl::Clock(_) => "clock",
            Decl::Chan(_) => "channel",
            Decl::Fn(_) => "function",
        };
        self.at = format!("{scope} declaration of {kind} `{name}`");
        let call = match d {
            Decl::Const(c) => {
                let v = self.expr(&c.value);
                quote!(constant(#n, #v))
            }
            Decl::Table(t) => {
                let values = match &t.value {
                    TableValue::List(entries, _) => {
                        let es: Vec<TokenStream> =
                            entries.iter().map(|e| self.table_entry(e)).collect();
                        quote!(::std::vec![#(#es),*])
                    }
                    TableValue::Repeat(e, count, _) => {
                        let e = self.table_entry(e);
                        let count = usize::try_from(*count).unwrap_or(0);
                        quote!(::std::vec![#e; #count])
                    }
                    TableValue::Splice(block) => {
                        let expected = match &t.len {
                            TableLen::Infer => None,
                            TableLen::Literal(v) => Some(*v),
                            TableLen::Name(c) => self.checked.constant(self.template, c),
                        };
                        let expected = match expected {
                            Some(v) => quote!(::core::option::Option::Some(#v)),
                            None => quote!(::core::option::Option::None),
                        };
                        let span = block.brace_token.span.join();
                        let at = lit(&self.at, span);
                        let block = user_block(block);
                        let call = quote_spanned!(span=> #p::table(#block, #expected, #at, #n));
                        self.try_(call)
                    }
                };
                quote!(table(#n, #values))
            }
            Decl::Param(param) => {
                let (lo, hi) = self.bounds(&param.range);
                quote!(parameter(#n, #lo, #hi))
            }
            Decl::Var(v) => self.var(&n, v),
            Decl::Clock(_) => quote!(clock(#n)),
            Decl::Chan(c) => {
                let (broadcast, urgent) = (c.kind.broadcast, c.kind.urgent);
                let kind = quote!(#p::ChannelKind { broadcast: #broadcast, urgent: #urgent, rendezvous: false });
                match &c.len {
                    None => quote!(channel(#n, #kind)),
                    Some(len) => {
                        let len = self.expr(len);
                        quote!(channel_array(#n, #kind, #len))
                    }
                }
            }
            Decl::Fn(f) => {
                let mut spec = quote!(#p::FunctionSpec::new(#n));
                for param in &f.params {
                    let pn = lit(&param.name, param.name.span());
                    let ty = self.ty(param.ty);
                    spec = quote!(#spec.param(#pn, #ty));
                }
                if let Some((t, _)) = f.ret {
                    let ty = self.ty(t);
                    spec = quote!(#spec.returns(#ty));
                }
                let body = self.stmts(&f.body);
                quote!(function(#spec.body(#body)))
            }
        };
        quote_spanned!(name.span()=> #owner.#call;)
    }

    fn ty(&self, t: Ty) -> TokenStream {
        let p = &self.p;
        match t {
            Ty::Int => quote!(#p::Type::Int),
            Ty::Bool => quote!(#p::Type::Bool),
        }
    }

    fn table_entry(&mut self, e: &TableEntry) -> TokenStream {
        match e {
            TableEntry::Int(v) => quote!(#v),
            TableEntry::Splice(block) => self.splice("int", block),
        }
    }

    fn var(&mut self, n: &syn::LitStr, v: &VarDecl) -> TokenStream {
        let len = v.len.as_ref().map(|l| self.expr(l));
        match (&v.elem, len) {
            (ElemType::Range(r), None) => {
                let (lo, hi) = self.bounds(r);
                let init = match &v.init {
                    Init::Scalar(e) => self.expr(e),
                    _ => TokenStream::new(),
                };
                quote!(int(#n, #lo, #hi, #init))
            }
            (ElemType::Range(r), Some(len)) => {
                let (lo, hi) = self.bounds(r);
                let inits = self.inits(&v.init, Self::expr);
                quote!(int_array(#n, #lo, #hi, #len, #inits))
            }
            (ElemType::Bool, None) => {
                let init = match &v.init {
                    Init::Scalar(e) => self.bool_value(e),
                    _ => TokenStream::new(),
                };
                quote!(boolean(#n, #init))
            }
            (ElemType::Bool, Some(len)) => {
                let inits = self.inits(&v.init, Self::bool_value);
                quote!(bool_array(#n, #len, #inits))
            }
        }
    }

    /// The initial values of an array, as a `Vec`; `[v; n]` is one value,
    /// which the builder gives to every element.
    fn inits(&mut self, init: &Init, each: fn(&mut Self, &Expr) -> TokenStream) -> TokenStream {
        let items: Vec<TokenStream> = match init {
            Init::Scalar(e) => vec![each(self, e)],
            Init::List(items, _) => items.iter().map(|e| each(self, e)).collect(),
            Init::Repeat(e, _, _) => vec![each(self, e)],
        };
        quote!(::std::vec![#(#items),*])
    }

    /// A boolean the builder takes as a Rust `bool`.
    fn bool_value(&mut self, e: &Expr) -> TokenStream {
        match &e.kind {
            ExprKind::Bool(b) => quote!(#b),
            ExprKind::Splice(block) => user_block(block),
            _ => quote!(false),
        }
    }

    /// The inclusive bounds of a range, as builder expressions.
    fn bounds(&mut self, r: &Range) -> (TokenStream, TokenStream) {
        let lo = self.expr(&r.lo);
        let hi = self.inclusive_hi(r);
        (lo, hi)
    }

    fn inclusive_hi(&mut self, r: &Range) -> TokenStream {
        if r.inclusive {
            return self.expr(&r.hi);
        }
        if let ExprKind::Int(v) = r.hi.kind {
            let v = v.saturating_sub(1);
            let p = &self.p;
            return quote!(#p::ast::Expr::Int(#v));
        }
        let hi = self.expr(&r.hi);
        let p = &self.p;
        quote!(#p::ast::Expr::binary(#hi, #p::ast::BinOp::Sub, #p::ast::Expr::Int(1i64)))
    }

    // ---- templates ----

    fn template(&mut self, t: &Template) -> TokenStream {
        let p = self.p.clone();
        let b = self.b.clone();
        let h = Ident::new("__clocksmith_template", Span::mixed_site());
        let owner = h.to_token_stream();
        let name = lit(&t.name, t.name.span());
        let what = if t.is_template {
            "template"
        } else {
            "automaton"
        };
        let scope = format!("{what} `{}`,", t.name);
        let mut body = TokenStream::new();
        for param in &t.params {
            let Some(r) = &param.range else { continue };
            self.at = format!("{what} `{}`, parameter `{}`", t.name, param.name);
            let pn = lit(&param.name, param.name.span());
            let (lo, hi) = self.bounds(r);
            body.extend(quote_spanned!(param.name.span()=> #h.param(#pn, #lo, #hi);));
        }
        for d in &t.decls {
            body.extend(self.decl(&owner, d, &scope));
        }
        for loc in &t.locations {
            self.at = format!("{what} `{}`, invariant of location `{}`", t.name, loc.name);
            let ln = lit(&loc.name, loc.name.span());
            let mut call = quote!(#h.location(#ln));
            if loc.init.is_some() {
                call = quote!(#call.initial());
            }
            match loc.kind {
                LocKind::Normal => {}
                LocKind::Urgent => call = quote!(#call.urgent()),
                LocKind::Committed => call = quote!(#call.committed()),
            }
            if let Some(inv) = &loc.invariant {
                let inv = self.expr(inv);
                call = quote!(#call.invariant(#inv));
            }
            body.extend(quote_spanned!(loc.name.span()=> #call;));
        }
        for e in &t.edges {
            self.at = format!("{what} `{}`, edge {} -> {}", t.name, e.source, e.target);
            let (src, dst) = (
                lit(&e.source, e.source.span()),
                lit(&e.target, e.target.span()),
            );
            let mut call = quote!(#h.edge(#src, #dst));
            for s in &e.selects {
                let Some(r) = &s.range else { continue };
                let sn = lit(&s.name, s.name.span());
                let (lo, hi) = self.bounds(r);
                call = quote!(#call.select(#sn, #lo, #hi));
            }
            if let Some(g) = &e.guard {
                let g = self.expr(g);
                call = quote!(#call.guard(#g));
            }
            if let Some(s) = &e.sync {
                let cn = lit(&s.channel, s.channel.span());
                let mut chan = quote!(#p::ast::Expr::name(#cn));
                if let Some(i) = &s.index {
                    let i = self.expr(i);
                    chan = quote!(#p::ast::Expr::index(#chan, #i));
                }
                let dir = if s.send {
                    quote!(#p::Direction::Send)
                } else {
                    quote!(#p::Direction::Receive)
                };
                call = quote!(#call.sync_ast(#chan, #dir));
            }
            if !e.update.is_empty() {
                let u = self.stmts(&e.update);
                call = quote!(#call.update(#u));
            }
            body.extend(quote_spanned!(e.source.span()=> #call;));
        }
        let ctor = if t.is_template {
            quote!(template)
        } else {
            quote!(automaton)
        };
        quote_spanned! {t.name.span()=>
            let #h = #b.#ctor(#name);
            #body
        }
    }

    // ---- the system line ----

    fn system_entry(&mut self, e: &SystemEntry, needs_globals: &mut bool) -> TokenStream {
        let p = self.p.clone();
        let b = self.b.clone();
        let name = lit(&e.template, e.template.span());
        self.at = format!("system, instance of `{}`", e.template);
        let Some(args) = &e.args else {
            return quote_spanned!(e.template.span()=> #b.instances(#name););
        };
        let mut values = Vec::new();
        let mut ranges = Vec::new();
        let mut any_range = false;
        for a in args {
            match a {
                SystemArg::Value(v) => {
                    let v = self.arg_value(v, needs_globals);
                    values.push(v.clone());
                    ranges.push(quote!((#v, #v)));
                }
                SystemArg::Range {
                    lo, hi, inclusive, ..
                } => {
                    any_range = true;
                    let lo = self.arg_value(lo, needs_globals);
                    let hi = self.arg_value(hi, needs_globals);
                    let hi = if *inclusive {
                        hi
                    } else {
                        quote!(::core::primitive::i64::saturating_sub(#hi, 1))
                    };
                    ranges.push(quote!((#lo, #hi)));
                }
            }
        }
        match (&e.alias, any_range) {
            (Some(alias), _) => {
                let an = lit(alias, alias.span());
                quote_spanned!(alias.span()=> #b.named_instance(#an, #name, ::std::vec![#(#values),*]);)
            }
            (None, false) => {
                quote_spanned!(e.template.span()=> #b.instance(#name, ::std::vec![#(#values),*]);)
            }
            (None, true) => quote_spanned!(e.template.span()=>
                #p::instance_ranges(&mut #b, #name, &[#(#ranges),*]);
            ),
        }
    }

    fn arg_value(&mut self, v: &ArgValue, needs_globals: &mut bool) -> TokenStream {
        match v {
            ArgValue::Int(x, _) => quote!(#x),
            ArgValue::Name(n) => match self.checked.constant(None, n) {
                Some(x) => quote!(#x),
                None => {
                    *needs_globals = true;
                    let p = &self.p;
                    let g = &self.globals;
                    let s = lit(n, n.span());
                    self.try_(quote!(#p::constant(&#g, #s)))
                }
            },
            ArgValue::Splice(block) => self.splice("int", block),
            ArgValue::Error => quote!(0i64),
        }
    }

    // ---- statements and expressions, as `syntax::ast` trees ----

    fn stmts(&mut self, stmts: &[Stmt]) -> TokenStream {
        let items: Vec<TokenStream> = stmts.iter().map(|s| self.stmt(s)).collect();
        quote!(::std::vec![#(#items),*])
    }

    fn stmt(&mut self, s: &Stmt) -> TokenStream {
        let p = self.p.clone();
        let ast = quote!(#p::ast);
        match s {
            Stmt::Assign {
                target, op, value, ..
            } => {
                let t = self.expr(target);
                let v = self.expr(value);
                let op = match op {
                    AssignOp::Set => quote!(Set),
                    AssignOp::Add => quote!(Add),
                    AssignOp::Sub => quote!(Sub),
                    AssignOp::Mul => quote!(Mul),
                    AssignOp::Div => quote!(Div),
                    AssignOp::Rem => quote!(Rem),
                };
                quote!(#ast::Stmt::Assign { target: #t, op: #ast::AssignOp::#op, value: #v })
            }
            Stmt::If {
                cond,
                then,
                otherwise,
            } => {
                let c = self.expr(cond);
                let t = self.stmts(then);
                let o = self.stmts(otherwise);
                quote!(#ast::Stmt::If { cond: #c, then: #t, otherwise: #o })
            }
            Stmt::Let { name, value, .. } => {
                let n = lit(name, name.span());
                let v = self.expr(value);
                quote!(#ast::Stmt::Let { name: ::std::string::String::from(#n), value: #v })
            }
            Stmt::For { name, range, body } => {
                let n = lit(name, name.span());
                let (lo, hi) = self.bounds(range);
                let body = self.stmts(body);
                quote!(#ast::Stmt::For {
                    name: ::std::string::String::from(#n),
                    lo: #lo,
                    hi: #hi,
                    body: #body,
                })
            }
            Stmt::Call { name, args, .. } => {
                let n = lit(name, name.span());
                let args: Vec<TokenStream> = args.iter().map(|a| self.expr(a)).collect();
                quote!(#ast::Stmt::Call(::std::string::String::from(#n), ::std::vec![#(#args),*]))
            }
            Stmt::Return { value, .. } => match value {
                None => quote!(#ast::Stmt::Return(::core::option::Option::None)),
                Some(v) => {
                    let v = self.expr(v);
                    quote!(#ast::Stmt::Return(::core::option::Option::Some(#v)))
                }
            },
        }
    }

    fn expr(&mut self, e: &Expr) -> TokenStream {
        let p = self.p.clone();
        let ast = quote!(#p::ast);
        match &e.kind {
            ExprKind::Int(v) => quote!(#ast::Expr::Int(#v)),
            ExprKind::Bool(b) => quote!(#ast::Expr::Bool(#b)),
            ExprKind::Name(n) => {
                let s = lit(n, n.span());
                quote!(#ast::Expr::name(#s))
            }
            ExprKind::Index(a, i) => {
                let a = self.expr(a);
                let i = self.expr(i);
                quote!(#ast::Expr::index(#a, #i))
            }
            ExprKind::Call(n, args) => {
                let s = lit(n, n.span());
                let args: Vec<TokenStream> = args.iter().map(|a| self.expr(a)).collect();
                quote!(#ast::Expr::Call(::std::string::String::from(#s), ::std::vec![#(#args),*]))
            }
            ExprKind::Unary(op, a) => {
                let a = self.expr(a);
                let op = match op {
                    UnOp::Neg => quote!(Neg),
                    UnOp::Not => quote!(Not),
                };
                quote!(#ast::Expr::Unary(#ast::UnOp::#op, ::std::boxed::Box::new(#a)))
            }
            ExprKind::Binary(op, a, b) => {
                let a = self.expr(a);
                let b = self.expr(b);
                let op = Ident::new(binop_name(*op), Span::call_site());
                quote!(#ast::Expr::binary(#a, #ast::BinOp::#op, #b))
            }
            ExprKind::Cond(c, a, b) => {
                let c = self.expr(c);
                let a = self.expr(a);
                let b = self.expr(b);
                quote!(#ast::Expr::Cond(
                    ::std::boxed::Box::new(#c),
                    ::std::boxed::Box::new(#a),
                    ::std::boxed::Box::new(#b),
                ))
            }
            ExprKind::Quantified(q) => {
                let Quantified {
                    quantifier,
                    var,
                    range,
                    body,
                } = &**q;
                let v = lit(var, var.span());
                let (lo, hi) = self.bounds(range);
                let body = self.expr(body);
                let q = match quantifier {
                    Quantifier::Forall => quote!(Forall),
                    Quantifier::Exists => quote!(Exists),
                    Quantifier::Sum => quote!(Sum),
                };
                quote!(#ast::Expr::Quantified {
                    quantifier: #ast::Quantifier::#q,
                    var: ::std::string::String::from(#v),
                    range: #ast::QuantRange::Bounds(
                        ::std::boxed::Box::new(#lo),
                        ::std::boxed::Box::new(#hi),
                    ),
                    body: ::std::boxed::Box::new(#body),
                })
            }
            ExprKind::Splice(block) => self.splice("value", block),
            // Unreachable: validation reports every placeholder.
            ExprKind::Error => quote!(#ast::Expr::Bool(false)),
        }
    }
}

fn binop_name(op: BinOp) -> &'static str {
    match op {
        BinOp::Add => "Add",
        BinOp::Sub => "Sub",
        BinOp::Mul => "Mul",
        BinOp::Div => "Div",
        BinOp::Rem => "Rem",
        BinOp::Lt => "Lt",
        BinOp::Le => "Le",
        BinOp::Eq => "Eq",
        BinOp::Ne => "Ne",
        BinOp::Ge => "Ge",
        BinOp::Gt => "Gt",
        BinOp::And => "And",
        BinOp::Or => "Or",
    }
}

/// A user's block as an expression, unchanged, in a one-element tuple:
/// passed directly as an argument, rustc's `unused_braces` lint would ask
/// the user to remove the braces that the DSL requires. Every token keeps
/// the block's span, so that a type error underlines the block.
fn user_block(block: &syn::Block) -> TokenStream {
    let span = block.brace_token.span.join();
    quote_spanned!(span=> (#block,).0)
}

/// The text of a Rust block, for error messages: `{ p.ds }`.
fn block_text(block: &syn::Block) -> String {
    block.to_token_stream().to_string()
}
