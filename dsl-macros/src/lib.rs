//! The `network!` macro of clocksmith. Use it through the `clocksmith`
//! crate, which re-exports it; its documentation is the DSL's reference.
//!
//! The crate is a pipeline: `parse` reads the tokens into a
//! span-carrying tree (`ast`), `validate` checks all it can and collects
//! every error, and `lower` emits calls of the public builder API
//! (`clocksmith::__private` re-exports what they need). When parsing fails
//! at an UPPAAL spelling (`:=`, `x++`, `int[lo,hi]`), `habits` says how
//! `network!` writes it. UPPAAL's quantifiers (`forall (i : int[lo, hi]) e`),
//! which are not Rust either, are wrapped by `quantifier` before parsing. On errors the macro
//! emits the errors and a stub of the right type, so that only the root
//! errors are shown.
//!
//! The crate has no features.

mod ast;
mod habits;
mod lower;
mod parse;
mod quantifier;
mod validate;

#[cfg(test)]
mod tests;

use proc_macro::TokenStream;

#[doc = include_str!("../doc/network.md")]
#[proc_macro]
pub fn network(input: TokenStream) -> TokenStream {
    expand(input.into()).into()
}

/// The whole pipeline: parse, validate, lower (or the errors and a stub).
fn expand(input: proc_macro2::TokenStream) -> proc_macro2::TokenStream {
    let net = match syn::parse2::<ast::Network>(quantifier::wrap(input.clone())) {
        Ok(net) => net,
        // A parse error at an UPPAAL spelling is reported as that habit.
        Err(e) => return lower::stub(habits::combine(habits::scan(&input)).unwrap_or(e)),
    };
    match validate::network(&net) {
        Ok(checked) => lower::network(&net, &checked),
        Err(e) => lower::stub(e),
    }
}
