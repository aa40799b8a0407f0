//! Integer arithmetic as the semantics defines it, shared by constant folding,
//! the explicit semantics and the symbolic encoder's tabulation.

use super::BinOp;
use thiserror::Error;

/// Why an operation has no value.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Error)]
pub enum ArithError {
    /// `/` or `%` by zero.
    #[error("division by zero")]
    DivisionByZero,
    /// The result does not fit in 64 bits.
    #[error("arithmetic overflow")]
    Overflow,
    /// A shift by a negative amount or by 64 or more.
    #[error("shift by {0}, outside 0..=63")]
    BadShift(i64),
}

/// Applies a non-short-circuit binary operator to two values. Booleans are
/// 0 and 1; comparisons and logical operators yield 0 or 1. `/` and `%`
/// truncate toward zero, as in C and Rust.
pub fn apply_binop(op: BinOp, a: i64, b: i64) -> Result<i64, ArithError> {
    let checked = |r: Option<i64>| r.ok_or(ArithError::Overflow);
    Ok(match op {
        BinOp::Add => checked(a.checked_add(b))?,
        BinOp::Sub => checked(a.checked_sub(b))?,
        BinOp::Mul => checked(a.checked_mul(b))?,
        BinOp::Div | BinOp::Rem if b == 0 => return Err(ArithError::DivisionByZero),
        BinOp::Div => checked(a.checked_div(b))?,
        // Only `i64::MIN % -1` has no `checked_rem`; its value, 0, fits.
        BinOp::Rem => a.checked_rem(b).unwrap_or(0),
        BinOp::Lt => (a < b) as i64,
        BinOp::Le => (a <= b) as i64,
        BinOp::Eq => (a == b) as i64,
        BinOp::Ne => (a != b) as i64,
        BinOp::Ge => (a >= b) as i64,
        BinOp::Gt => (a > b) as i64,
        BinOp::And => (a != 0 && b != 0) as i64,
        BinOp::Or => (a != 0 || b != 0) as i64,
        BinOp::Imply => (a == 0 || b != 0) as i64,
        BinOp::Shl | BinOp::Shr if !(0..64).contains(&b) => return Err(ArithError::BadShift(b)),
        // `a * 2^b`, which must fit.
        BinOp::Shl => {
            let r = a.wrapping_shl(b as u32);
            if r >> b != a {
                return Err(ArithError::Overflow);
            }
            r
        }
        BinOp::Shr => a >> b,
        BinOp::BitAnd => a & b,
        BinOp::BitOr => a | b,
        BinOp::BitXor => a ^ b,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bitwise_operators_are_cs_on_64_bits() {
        assert_eq!(apply_binop(BinOp::BitAnd, -4, 7), Ok(4));
        assert_eq!(apply_binop(BinOp::BitOr, -8, 3), Ok(-5));
        assert_eq!(apply_binop(BinOp::BitXor, 5, -1), Ok(-6));
        assert_eq!(apply_binop(BinOp::Shl, -3, 2), Ok(-12));
        assert_eq!(apply_binop(BinOp::Shr, -7, 1), Ok(-4));
        assert_eq!(apply_binop(BinOp::Shr, 7, 63), Ok(0));
        assert_eq!(apply_binop(BinOp::Shl, 1, 63), Err(ArithError::Overflow));
        assert_eq!(apply_binop(BinOp::Shl, -1, 63), Ok(i64::MIN));
        assert_eq!(
            apply_binop(BinOp::Shl, 1, 64),
            Err(ArithError::BadShift(64))
        );
        assert_eq!(
            apply_binop(BinOp::Shr, 1, -1),
            Err(ArithError::BadShift(-1))
        );
    }

    #[test]
    fn division_truncates_toward_zero() {
        assert_eq!(apply_binop(BinOp::Div, -7, 2), Ok(-3));
        assert_eq!(apply_binop(BinOp::Rem, -7, 2), Ok(-1));
        assert_eq!(apply_binop(BinOp::Rem, 7, -2), Ok(1));
        assert_eq!(
            apply_binop(BinOp::Div, 1, 0),
            Err(ArithError::DivisionByZero)
        );
        assert_eq!(
            apply_binop(BinOp::Div, i64::MIN, -1),
            Err(ArithError::Overflow)
        );
    }
}
