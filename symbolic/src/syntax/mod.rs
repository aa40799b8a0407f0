//! The text syntax shared by queries, builder strings and importers.
//!
//! One C/UPPAAL-like expression language with three entry points:
//! [`parse_expr`] (guards, invariants, values), [`parse_stmts`] (updates and
//! function bodies) and [`parse_query`] (CTL queries in UPPAAL's or CTL's
//! spelling). Each returns a tree of [`ast`], whose `Display` prints it back
//! as text that parses to the same tree, or a [`SyntaxError`] that shows the
//! offending line with a caret under the offending byte.
//!
//! # Expressions
//!
//! Integer literals, `true`, `false`, names (`x`), qualified names
//! (`C.unwanted`, `P(1).x`, `P(1, -2).Cs`; after the dot any word is a
//! name, so a location may be called `A`), indexing (`a[i]`), calls
//! (`min(a, b)`, `cos100(theta)`), and these operators, tightest first:
//!
//! | operators                              | grouping          |
//! |----------------------------------------|-------------------|
//! | `a[i]`                                 | postfix           |
//! | `-` `!`                                | prefix            |
//! | `*` `/` `%`                            | left              |
//! | `+` `-`                                | left              |
//! | `<` `<=` `==` `!=` `>=` `>`            | non-associative   |
//! | `not`                                  | prefix            |
//! | `&&` `and`                             | left              |
//! | <code>&#124;&#124;</code> `or`         | left              |
//! | `c ? a : b`                            | right             |
//! | `imply` `->`                           | right             |
//! | `forall` `exists` `sum`                | prefix, see below |
//!
//! The word `not` binds looser than comparisons, as in UPPAAL: `not x > 5`
//! is `not (x > 5)`, while `!x > 5` is `(!x) > 5` as in C. A `-` written
//! directly before a literal is part of it: `-3` is `Int(-3)`, and
//! `Unary(Neg, Int(3))` prints as `-(3)`. `//` and `/* */` comments count
//! as blanks. These words are reserved: `and or not imply true false
//! deadlock A E U AG AF AX EG EF EX if else let for in return`.
//!
//! # Quantifiers
//!
//! `forall (i : int[lo, hi]) e`, `exists (i : int[lo, hi]) e` and
//! `sum (i : int[lo, hi]) e` are the conjunction, disjunction and sum of `e`
//! over every value of `i` from `lo` to `hi` (`true`, `false` and `0` when
//! `hi < lo`); the bounds must be constant when the expression is resolved,
//! where the quantifier is expanded. The range may also be written
//! `lo..=hi` (or `lo..hi`, excluding `hi`), or, as in UPPAAL, by a type's
//! name (`forall (i : id_t)`), which the UPPAAL importer replaces by the
//! typedef's bounds. The words are not reserved: `sum` may still name a
//! variable or a function, since a quantifier always has `(name :` after
//! its keyword. As in UPPAAL, the body has the lowest precedence and
//! extends as far right as it can, up to a `-->`, a closing bracket or the
//! end, like a temporal operator's operand:
//! `forall (i : id_t) forall (j : id_t) P(i).cs && P(j).cs imply i == j`
//! quantifies the whole implication, and `sum (i : int[0, 2]) a[i] == 3` is
//! `sum (i : int[0, 2]) (a[i] == 3)` (a type error, a sum of booleans);
//! write `(sum (i : int[0, 2]) a[i]) == 3`. The body cannot be a temporal
//! formula. A process qualifier's arguments may be names as well as
//! literals, so that `P(i).cs` can be quantified; they must be constant when
//! resolved. Quantifiers print in UPPAAL's spelling, `int[lo, hi]`:
//!
//! ```
//! use clocksmith_symbolic::syntax::parse_query;
//!
//! let q = parse_query("A[] forall (i : 1..=3) forall (j : 1..=3) P(i).cs && P(j).cs imply i == j")
//!     .unwrap();
//! assert_eq!(
//!     q.to_string(),
//!     "A[] forall (i : int[1, 3]) forall (j : int[1, 3]) P(i).cs and P(j).cs imply i == j"
//! );
//! ```
//!
//! # Queries
//!
//! Queries add, below all of the above, the prefix temporal operators
//! `A[]`, `E<>`, `A<>`, `E[]`, `AG`, `AF`, `AX`, `EG`, `EF`, `EX`, the forms
//! `A[p U q]` and `E[p U q]`, the atom `deadlock`, and lowest of all the
//! non-associative `p --> q`. A prefix temporal operator takes everything to
//! its right up to a `-->`, a closing bracket or the end:
//! `p and AG q or r` is `p and AG (q or r)`, but `not AG p` is
//! `not (AG p)`. Formulas combine with `not`, `and`, `or`, `imply` (in
//! either spelling) and `-->`, nested freely:
//!
//! ```
//! use clocksmith_symbolic::syntax::{ast::Query, parse_query};
//!
//! let q = parse_query("A[] (x > 280 imply E<> C.turnRight)").unwrap();
//! let Query::Ag(body) = &q else { panic!() };
//! let Query::Imply(lhs, rhs) = &**body else { panic!() };
//! assert!(matches!(**lhs, Query::Atom(_)));
//! assert!(matches!(**rhs, Query::Ef(_)));
//! // Printed with only the parentheses the grammar needs.
//! assert_eq!(q.to_string(), "A[] x > 280 imply E<> C.turnRight");
//!
//! let err = parse_query("A[] x >").unwrap_err();
//! assert_eq!(err.to_string(), "expected an expression at byte 7\n  A[] x >\n         ^");
//! ```
//!
//! # Value queries
//!
//! UPPAAL's `sup: e1, e2` and `sup{cond}: e` (and `inf`) ask for the
//! largest (smallest) value of each expression over the reachable states
//! where `cond` holds ([`parse_value_query`]; [`parse_question`] reads
//! either kind). They stand alone: a value query is not a formula and does
//! not nest in one. The condition and the expressions are state
//! expressions; the condition may test locations and clocks, and an
//! expression may be a clock on its own (`sup: x`). The words `sup` and
//! `inf` are not reserved.

pub mod ast;
mod display;
mod error;
mod parse;
mod prec;

pub use display::display_stmts;
pub use error::{Expected, SyntaxError, SyntaxErrorKind};
pub use parse::{
    is_value_query, parse_expr, parse_query, parse_question, parse_stmts, parse_value_query,
    MAX_DEPTH, MAX_NESTING,
};

#[cfg(test)]
mod tests;
