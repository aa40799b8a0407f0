//! Binding powers shared by the parser and the printer, loosest first.
//!
//! The parser is a Pratt parser: an infix operator of level `l` is absorbed
//! into an operand being parsed at level `r` when `l > r`, and a prefix
//! operator of level `p` parses its operand at level `p`, so the operand
//! extends over every infix operator that binds tighter than `p`. A prefix
//! operator of a low level therefore reaches as far right as it can, like a
//! lambda: temporal operators sit just above `-->`, the word `not` just above
//! `&&`. The printer relies on exactly these rules to decide where
//! parentheses are needed.

use super::ast::BinOp;

/// `-->` (non-associative).
pub(super) const LEADS_TO: u8 = 1;
/// Temporal prefix operators: `A[]`, `E<>`, `AG`, ...
pub(super) const TEMPORAL: u8 = 2;
/// `imply`, `->` (right-associative).
pub(super) const IMPLY: u8 = 3;
/// `c ? a : b` (right-associative).
pub(super) const COND: u8 = 4;
/// `||`, `or`.
pub(super) const OR: u8 = 5;
/// `&&`, `and`.
pub(super) const AND: u8 = 6;
/// The word `not` (prefix).
pub(super) const NOT_WORD: u8 = 7;
/// `|`: C's bitwise operators sit between `&&` and the comparisons.
pub(super) const BIT_OR: u8 = 8;
/// `^`.
pub(super) const BIT_XOR: u8 = 9;
/// `&`.
pub(super) const BIT_AND: u8 = 10;
/// Comparisons (non-associative).
pub(super) const CMP: u8 = 11;
/// UPPAAL's `a >? b` (`max(a, b)`) and `a <? b` (`min(a, b)`), between
/// comparisons and the shifts as in UPPAAL (left-associative).
pub(super) const MIN_MAX: u8 = 12;
/// `<<`, `>>`, between `>?`/`<?` and `+`/`-`.
pub(super) const SHIFT: u8 = 13;
/// `+`, `-`.
pub(super) const ADD: u8 = 14;
/// `*`, `/`, `%`.
pub(super) const MUL: u8 = 15;
/// Prefix `-`, `!` and `~`.
pub(super) const UNARY: u8 = 16;
/// Postfix indexing `a[i]`; literals, names and calls bind at least as tightly.
pub(super) const POSTFIX: u8 = 17;

/// How operators of one level group.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Assoc {
    /// `a - b - c` is `(a - b) - c`.
    Left,
    /// `a imply b imply c` is `a imply (b imply c)`.
    Right,
    /// `a < b < c` is an error.
    None,
}

/// The level and grouping of a binary operator.
pub(super) fn binary(op: BinOp) -> (u8, Assoc) {
    match op {
        BinOp::Mul | BinOp::Div | BinOp::Rem => (MUL, Assoc::Left),
        BinOp::Add | BinOp::Sub => (ADD, Assoc::Left),
        BinOp::Shl | BinOp::Shr => (SHIFT, Assoc::Left),
        BinOp::BitAnd => (BIT_AND, Assoc::Left),
        BinOp::BitXor => (BIT_XOR, Assoc::Left),
        BinOp::BitOr => (BIT_OR, Assoc::Left),
        BinOp::Lt | BinOp::Le | BinOp::Eq | BinOp::Ne | BinOp::Ge | BinOp::Gt => (CMP, Assoc::None),
        BinOp::And => (AND, Assoc::Left),
        BinOp::Or => (OR, Assoc::Left),
        BinOp::Imply => (IMPLY, Assoc::Right),
    }
}
