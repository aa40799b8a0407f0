//! UPPAAL's quantified expressions, `forall (i : int[lo, hi]) e`,
//! `exists (..) e` and `sum (..) e`, which are not Rust.
//!
//! Before the input is parsed, each one is found in the token stream and
//! wrapped as the expression `(__clocksmith_quantifier! { forall (..) e })`,
//! which syn parses as Rust; `parse` then reads the macro's tokens. The
//! body extends as far right as it can, as in UPPAAL and clocksmith's text
//! syntax: up to the `,` or `;` that ends the expression, the end of the
//! enclosing group, or the block of an `if` it is the condition of. The
//! user's tokens keep their spans, so that errors point at them.

use proc_macro2::{Delimiter, Group, Ident, Punct, Spacing, TokenStream, TokenTree};

/// The name of the wrapping macro (never expanded: `parse` reads it).
pub(crate) const MACRO: &str = "__clocksmith_quantifier";

/// The three keywords.
pub(crate) const KEYWORDS: [&str; 3] = ["forall", "exists", "sum"];

/// `input` with every quantified expression wrapped.
pub(crate) fn wrap(input: TokenStream) -> TokenStream {
    wrapped(input).unwrap_or_else(|same| same)
}

/// `Ok` with the quantifiers of `input` wrapped, or `Err(input)` when it has
/// none: a group left as it was keeps its delimiters' own spans, which
/// errors at its end point at.
fn wrapped(input: TokenStream) -> Result<TokenStream, TokenStream> {
    let tokens: Vec<TokenTree> = input.clone().into_iter().collect();
    let mut changed = false;
    let mut out: Vec<TokenTree> = Vec::new();
    let mut i = 0;
    while i < tokens.len() {
        if starts_quantifier(&tokens, i, out.last()) {
            let end = body_end(&tokens, i + 2);
            let keyword = tokens[i].span();
            // The keyword and its parentheses, then the body, itself wrapped.
            let body: TokenStream = tokens[i + 2..end].iter().cloned().collect();
            let mut inner: TokenStream = tokens[i..i + 2].iter().cloned().collect();
            inner.extend(wrap(body));
            let mut call = vec![
                TokenTree::Ident(Ident::new(MACRO, keyword)),
                TokenTree::Punct(with_span(Punct::new('!', Spacing::Alone), keyword)),
            ];
            let mut braces = Group::new(Delimiter::Brace, inner);
            braces.set_span(keyword);
            call.push(TokenTree::Group(braces));
            let mut parens = Group::new(Delimiter::Parenthesis, call.into_iter().collect());
            parens.set_span(keyword);
            out.push(TokenTree::Group(parens));
            changed = true;
            i = end;
            continue;
        }
        out.push(match &tokens[i] {
            TokenTree::Group(g) => match wrapped(g.stream()) {
                Ok(stream) => {
                    changed = true;
                    let mut inner = Group::new(g.delimiter(), stream);
                    inner.set_span(g.span());
                    TokenTree::Group(inner)
                }
                Err(_) => TokenTree::Group(g.clone()),
            },
            other => other.clone(),
        });
        i += 1;
    }
    if changed {
        Ok(out.into_iter().collect())
    } else {
        Err(input)
    }
}

fn with_span(mut p: Punct, span: proc_macro2::Span) -> Punct {
    p.set_span(span);
    p
}

/// Whether `tokens[i]` starts a quantifier: a keyword followed by
/// parentheses holding `name :` (`forall` and `exists` also with `name in`,
/// to report that spelling), not a function or template named so.
fn starts_quantifier(tokens: &[TokenTree], i: usize, before: Option<&TokenTree>) -> bool {
    let TokenTree::Ident(keyword) = &tokens[i] else {
        return false;
    };
    let keyword = keyword.to_string();
    if !KEYWORDS.contains(&keyword.as_str()) {
        return false;
    }
    if let Some(TokenTree::Ident(b)) = before {
        if ["fn", "template", "automaton"].contains(&b.to_string().as_str()) {
            return false;
        }
    }
    let Some(TokenTree::Group(head)) = tokens.get(i + 1) else {
        return false;
    };
    if head.delimiter() != Delimiter::Parenthesis {
        return false;
    }
    let head: Vec<TokenTree> = head.stream().into_iter().take(3).collect();
    match head.as_slice() {
        [TokenTree::Ident(_), TokenTree::Punct(colon), rest @ ..] if colon.as_char() == ':' => {
            // Not a path `a::b`.
            !matches!(rest.first(), Some(TokenTree::Punct(p)) if p.as_char() == ':')
                && colon.spacing() == Spacing::Alone
        }
        [TokenTree::Ident(_), TokenTree::Ident(kw_in), ..] => kw_in == "in" && keyword != "sum",
        _ => false,
    }
}

/// The end (exclusive) of a body starting at `start`: the first `,` or `;`,
/// the end of the tokens, or a `{ .. }` block that follows an operand (the
/// block of an `if` whose condition the body is).
fn body_end(tokens: &[TokenTree], start: usize) -> usize {
    let mut j = start;
    while j < tokens.len() {
        match &tokens[j] {
            TokenTree::Punct(p) if matches!(p.as_char(), ',' | ';') => return j,
            TokenTree::Group(g)
                if g.delimiter() == Delimiter::Brace
                    && j > start
                    && !matches!(tokens[j - 1], TokenTree::Punct(_)) =>
            {
                return j
            }
            _ => {}
        }
        j += 1;
    }
    j
}
