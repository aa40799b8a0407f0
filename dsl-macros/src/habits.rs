//! UPPAAL spellings that are not Rust, with the `network!` spelling.
//!
//! An engineer coming from UPPAAL writes `x := 0`, `len++` or `int[0,N]`
//! out of habit. None of them is Rust, so syn's error at such a spot says
//! only what token it expected. When the input fails to parse, the token
//! stream is scanned for these spellings, and each one found is reported at
//! its tokens with the spelling `network!` uses. The scan runs only after a
//! parse error, so valid Rust such as `a - -b` is never questioned.

use crate::quantifier::KEYWORDS;
use proc_macro2::{Delimiter, Spacing, TokenStream, TokenTree};

/// An error for every UPPAAL habit in `input`, in source order.
pub(crate) fn scan(input: &TokenStream) -> Vec<syn::Error> {
    let mut errors = Vec::new();
    scan_into(input, &mut errors, false);
    errors
}

/// In `quantifier_head` (the parentheses of `forall (i : int[lo, hi])`),
/// `int[lo, hi]` is the DSL's spelling too.
fn scan_into(input: &TokenStream, errors: &mut Vec<syn::Error>, quantifier_head: bool) {
    let tokens: Vec<TokenTree> = input.clone().into_iter().collect();
    for (i, tt) in tokens.iter().enumerate() {
        let next = tokens.get(i + 1);
        match tt {
            TokenTree::Group(g) => {
                let head = g.delimiter() == Delimiter::Parenthesis
                    && matches!(i.checked_sub(1).map(|k| &tokens[k]),
                        Some(TokenTree::Ident(q)) if KEYWORDS.contains(&q.to_string().as_str()));
                scan_into(&g.stream(), errors, head)
            }
            TokenTree::Punct(p) if p.spacing() == Spacing::Joint => {
                let Some(TokenTree::Punct(q)) = next else {
                    continue;
                };
                let message = match (p.as_char(), q.as_char()) {
                    (':', '=') => {
                        "`:=` is UPPAAL's assignment; `network!` writes `=`, as Rust does: `x = e`"
                    }
                    ('+', '+') => {
                        "`++` is not Rust: write `x += 1` as a statement; an increment inside \
                         an expression, as in `a[len++] = e`, becomes two statements: \
                         `a[len] = e; len += 1;`"
                    }
                    // `a - -b` is Rust; only a postfix `x--` ending an
                    // expression is UPPAAL's.
                    ('-', '-') if ends_expression(tokens.get(i + 2)) => {
                        "`--` is not Rust: write `x -= 1` as a statement"
                    }
                    _ => continue,
                };
                errors.push(syn::Error::new(p.span(), message));
            }
            TokenTree::Ident(id) if id == "int" && !quantifier_head => {
                if let Some(TokenTree::Group(g)) = next {
                    if g.delimiter() == Delimiter::Bracket {
                        errors.push(syn::Error::new(
                            id.span(),
                            "`int[lo,hi]` is UPPAAL's bounded integer; `network!` writes the \
                             range itself: `var x: lo..=hi = init;`",
                        ));
                    }
                }
            }
            _ => {}
        }
    }
}

/// Whether the token after a `--` ends the expression before it.
fn ends_expression(after: Option<&TokenTree>) -> bool {
    match after {
        None => true,
        Some(TokenTree::Punct(p)) => matches!(p.as_char(), ';' | ','),
        Some(_) => false,
    }
}

/// All of `errors` as one (syn shows each at its own tokens).
pub(crate) fn combine(errors: Vec<syn::Error>) -> Option<syn::Error> {
    errors.into_iter().reduce(|mut all, e| {
        all.combine(e);
        all
    })
}
