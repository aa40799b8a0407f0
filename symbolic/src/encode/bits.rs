//! Bit-vector arithmetic over BDDs: integers as two's-complement vectors of
//! Boolean functions, each operation exact for the values in its operands'
//! intervals, and each one that can leave `i64` returning where it does.
//!
//! A [`SymInt`] carries a sound [`Interval`] of its values; its width is the
//! smallest two's-complement width holding that interval, at most 64.
//! Addition, subtraction and multiplication are computed modulo `2^w` with
//! `w` the width of the *exact* result's interval (up to 128 bits, from the
//! operands' intervals in `i128`), which is exact because the true result
//! fits; where that interval leaves `i64`, the result is narrowed to 64 bits
//! and the operation also gives its *overflow*: the states whose true result
//! is outside `i64` (its bits above 63 differ from bit 63), where the
//! narrowed value is meaningless and the caller reports a fault, as the
//! semantics does. Division and remainder truncate toward zero (restoring
//! division on magnitudes, then signs fixed: the quotient is negative when
//! the signs differ, the remainder has the dividend's sign); where the
//! divisor is 0 the result bits are meaningless, and the caller's fault BDD
//! covers them; `i64::MIN / −1` overflows. The bitwise operators work bit by
//! bit on sign-extended operands, shifts are multiplexers over the shift
//! amounts in `0..=63`, and `a << k` overflows where `a · 2^k` leaves `i64`.
//! Operations on two constants fold through [`apply_binop`], so constant
//! subexpressions cost nothing.

use super::Slot;
use crate::bdd::{Bdd, BddError, Manager};
use crate::model::{apply_binop, binop_interval, Interval};
use crate::syntax::ast::BinOp;

/// A symbolic integer: two's-complement bits, least significant first.
#[derive(Clone, Debug)]
pub(crate) struct SymInt {
    /// The bits, least significant first; the last one is the sign.
    pub bits: Vec<Bdd>,
    /// A sound range of the values.
    pub iv: Interval,
}

/// The smallest two's-complement width holding every value of `iv` (at least 1, at most 64).
pub(crate) fn width_for(iv: Interval) -> usize {
    wide_width(iv.lo as i128, iv.hi as i128)
}

/// The smallest two's-complement width holding every value of `lo..=hi`
/// (at least 1, at most 128).
fn wide_width(lo: i128, hi: i128) -> usize {
    let mut w = 1usize;
    while w < 128 {
        let min = -(1i128 << (w - 1));
        let max = (1i128 << (w - 1)) - 1;
        if min <= lo && hi <= max {
            break;
        }
        w += 1;
    }
    w
}

/// An exact result that may leave `i64`: its bits at a width holding
/// `lo..=hi`.
struct Wide {
    bits: Vec<Bdd>,
    lo: i128,
    hi: i128,
}

/// A result of 64 bits at most, and the states where the exact one left
/// `i64` (where the value is meaningless).
pub(crate) type Checked = (SymInt, Bdd);

impl Wide {
    /// Narrowed to `i64`: the value where it fits, and where it does not.
    fn narrow(self, m: &Manager) -> Result<Checked, BddError> {
        let (min, max) = (i64::MIN as i128, i64::MAX as i128);
        if min <= self.lo && self.hi <= max {
            let iv = Interval::new(self.lo as i64, self.hi as i64);
            return Ok((from_const_or(m, iv, self.bits), m.ff()));
        }
        if self.hi < min || max < self.lo {
            return Ok((SymInt::constant(m, 0), m.tt()));
        }
        // Wider than 64 bits here: the value fits where bits 63.. agree.
        let mut bits = self.bits;
        let sign = bits[63].clone();
        let mut overflow = m.ff();
        for b in &bits[64..] {
            overflow = m.or(&overflow, &m.xor(b, &sign)?)?;
        }
        bits.truncate(64);
        let iv = Interval::new(self.lo.max(min) as i64, self.hi.min(max) as i64);
        Ok((from_const_or(m, iv, bits), overflow))
    }
}

/// A folded constant result, or an overflow everywhere.
fn folded(m: &Manager, v: Option<i64>) -> Checked {
    match v {
        Some(v) => (SymInt::constant(m, v), m.ff()),
        None => (SymInt::constant(m, 0), m.tt()),
    }
}

impl SymInt {
    /// The constant `v`.
    pub(crate) fn constant(m: &Manager, v: i64) -> SymInt {
        let w = width_for(Interval::point(v));
        let bits = (0..w).map(|i| m.constant((v >> i) & 1 == 1)).collect();
        SymInt {
            bits,
            iv: Interval::point(v),
        }
    }

    /// The value held by a slot (current or next copy): its unsigned
    /// number `value − lo` plus `lo`, modulo `2^w` for the width `w` of the
    /// slot's range, which is exact because the value is in that range
    /// (the domain constraint keeps it there).
    pub(crate) fn slot_value(m: &Manager, s: &Slot, next: bool) -> Result<SymInt, BddError> {
        let iv = Interval::new(s.lo, s.hi);
        let w = width_for(iv);
        let mut u = Vec::with_capacity(w.max(s.width as usize));
        for j in (0..s.width).rev() {
            u.push(m.var(if next { s.next(j) } else { s.cur(j) })?);
        }
        u.resize(w.max(u.len()), m.ff());
        u.truncate(w);
        let bits = if s.lo == 0 {
            u
        } else {
            add_bits(m, &u, &SymInt::constant(m, s.lo).resize(w), m.ff(), false)?
        };
        Ok(from_const_or(m, iv, bits))
    }

    /// The value when every bit is constant.
    pub(crate) fn as_const(&self) -> Option<i64> {
        if self.iv.lo == self.iv.hi {
            return Some(self.iv.lo);
        }
        let mut v: i64 = 0;
        for (i, b) in self.bits.iter().enumerate() {
            let bit = if b.is_true() {
                1
            } else if b.is_false() {
                0
            } else {
                return None;
            };
            if i + 1 == self.bits.len() {
                // Wrapping: the sign bit of a 64-bit vector weighs `i64::MIN`.
                v = v.wrapping_sub(bit << i.min(63));
            } else {
                v |= bit << i;
            }
        }
        Some(v)
    }

    /// The width (number of bits).
    pub(crate) fn width(&self) -> usize {
        self.bits.len()
    }

    /// The same value with `w` bits (sign-extended or truncated).
    pub(crate) fn resize(&self, w: usize) -> Vec<Bdd> {
        let mut bits = self.bits.clone();
        if w <= bits.len() {
            bits.truncate(w);
        } else if let Some(sign) = bits.last().cloned() {
            bits.resize(w, sign);
        }
        bits
    }

    /// Truncated to the width of its interval.
    fn fit(mut self) -> SymInt {
        let w = width_for(self.iv);
        if self.bits.len() > w {
            self.bits.truncate(w);
        } else if self.bits.len() < w {
            self.bits = self.resize(w);
        }
        self
    }

    /// The low `width` bits of `self − lo`, most significant first: the
    /// encoding of this value in a slot with lower bound `lo` (computed
    /// modulo `2^width`, so a slot spanning all of `i64` needs no more).
    pub(crate) fn slot_bits(&self, m: &Manager, lo: i64, width: u32) -> Result<Vec<Bdd>, BddError> {
        let k = width as usize;
        let own = self.resize(k);
        let u = if lo == 0 {
            own
        } else {
            add_bits(m, &own, &SymInt::constant(m, lo).resize(k), m.tt(), true)?
        };
        Ok(u.into_iter().rev().collect())
    }
}

fn from_const_or(m: &Manager, iv: Interval, bits: Vec<Bdd>) -> SymInt {
    if iv.lo == iv.hi {
        SymInt::constant(m, iv.lo)
    } else {
        SymInt { bits, iv }.fit()
    }
}

fn add_bits(
    m: &Manager,
    a: &[Bdd],
    b: &[Bdd],
    mut carry: Bdd,
    negate_b: bool,
) -> Result<Vec<Bdd>, BddError> {
    let mut out = Vec::with_capacity(a.len());
    for (x, y) in a.iter().zip(b) {
        let y = if negate_b { m.not(y)? } else { y.clone() };
        let xy = m.xor(x, &y)?;
        out.push(m.xor(&xy, &carry)?);
        let both = m.and(x, &y)?;
        let prop = m.and(&xy, &carry)?;
        carry = m.or(&both, &prop)?;
    }
    Ok(out)
}

/// `a + b`, and where it overflows.
pub(crate) fn add(m: &Manager, a: &SymInt, b: &SymInt) -> Result<Checked, BddError> {
    if let (Some(x), Some(y)) = (a.as_const(), b.as_const()) {
        return Ok(folded(m, x.checked_add(y)));
    }
    let lo = a.iv.lo as i128 + b.iv.lo as i128;
    let hi = a.iv.hi as i128 + b.iv.hi as i128;
    let w = wide_width(lo, hi);
    let bits = add_bits(m, &a.resize(w), &b.resize(w), m.ff(), false)?;
    Wide { bits, lo, hi }.narrow(m)
}

/// `a − b`, and where it overflows.
pub(crate) fn sub(m: &Manager, a: &SymInt, b: &SymInt) -> Result<Checked, BddError> {
    if let (Some(x), Some(y)) = (a.as_const(), b.as_const()) {
        return Ok(folded(m, x.checked_sub(y)));
    }
    let lo = a.iv.lo as i128 - b.iv.hi as i128;
    let hi = a.iv.hi as i128 - b.iv.lo as i128;
    let w = wide_width(lo, hi);
    let bits = add_bits(m, &a.resize(w), &b.resize(w), m.tt(), true)?;
    Wide { bits, lo, hi }.narrow(m)
}

/// `−a`, and where it overflows (at `i64::MIN`).
pub(crate) fn neg(m: &Manager, a: &SymInt) -> Result<Checked, BddError> {
    sub(m, &SymInt::constant(m, 0), a)
}

/// `a · b` (shift and add, modulo the exact result's width), and where it
/// overflows.
pub(crate) fn mul(m: &Manager, a: &SymInt, b: &SymInt) -> Result<Checked, BddError> {
    if let (Some(x), Some(y)) = (a.as_const(), b.as_const()) {
        return Ok(folded(m, x.checked_mul(y)));
    }
    let corners = [
        a.iv.lo as i128 * b.iv.lo as i128,
        a.iv.lo as i128 * b.iv.hi as i128,
        a.iv.hi as i128 * b.iv.lo as i128,
        a.iv.hi as i128 * b.iv.hi as i128,
    ];
    let lo = corners.iter().copied().min().unwrap_or(0);
    let hi = corners.iter().copied().max().unwrap_or(0);
    let w = wide_width(lo, hi);
    // Iterate over the bits of the constant operand, if there is one.
    let (x, y) = if b.as_const().is_some() {
        (b, a)
    } else {
        (a, b)
    };
    let xb = x.resize(w);
    let yb = y.resize(w);
    let mut acc: Vec<Bdd> = vec![m.ff(); w];
    for (i, xi) in xb.iter().enumerate() {
        if xi.is_false() {
            continue;
        }
        let mut partial = vec![m.ff(); w];
        for j in 0..w - i {
            partial[i + j] = m.and(xi, &yb[j])?;
        }
        acc = add_bits(m, &acc, &partial, m.ff(), false)?;
    }
    Wide { bits: acc, lo, hi }.narrow(m)
}

/// The interval of `a / b` or `a % b` (the model's rule: `|a / b| <= |a|`,
/// `|a % b| < |b|`, the remainder has the dividend's sign).
fn divrem_iv(op: BinOp, a: Interval, b: Interval) -> Interval {
    // In `i128`: `|i64::MIN|` is no `i64`.
    let mag = |iv: Interval| (iv.lo as i128).abs().max((iv.hi as i128).abs());
    let ma = mag(a);
    let (lo, hi) = if op == BinOp::Div {
        let lo = if a.lo < 0 || b.lo < 0 { -ma } else { 0 };
        let hi = if a.hi > 0 || b.lo < 0 { ma } else { 0 };
        (lo, hi)
    } else {
        let mm = ma.min((mag(b) - 1).max(0));
        let lo = if a.lo < 0 { -mm } else { 0 };
        let hi = if a.hi > 0 { mm } else { 0 };
        (lo, hi)
    };
    // The one quotient above `i64::MAX`, `i64::MIN / −1`, is an overflow.
    let clamp = |v: i128| v.clamp(i64::MIN as i128, i64::MAX as i128) as i64;
    Interval::new(clamp(lo), clamp(hi))
}

/// `a / b` and `a % b`, truncating toward zero (meaningless where `b = 0`),
/// and where the quotient overflows (`i64::MIN / −1`; the remainder is 0
/// there and never overflows).
pub(crate) fn divrem(
    m: &Manager,
    a: &SymInt,
    b: &SymInt,
) -> Result<(SymInt, SymInt, Bdd), BddError> {
    if let (Some(x), Some(y)) = (a.as_const(), b.as_const()) {
        let q = apply_binop(BinOp::Div, x, y);
        let r = apply_binop(BinOp::Rem, x, y).unwrap_or(0);
        let overflow = m.constant(q == Err(crate::model::ArithError::Overflow));
        return Ok((
            SymInt::constant(m, q.unwrap_or(0)),
            SymInt::constant(m, r),
            overflow,
        ));
    }
    let overflow = m.and(&eq_const(m, a, i64::MIN)?, &eq_const(m, b, -1)?)?;
    let qiv = divrem_iv(BinOp::Div, a.iv, b.iv);
    let riv = divrem_iv(BinOp::Rem, a.iv, b.iv);
    // Magnitudes as signed (n+1)-bit numbers with a zero sign bit.
    let n = a.width().max(b.width()) + 1;
    let abs_bits = |x: &SymInt| -> Result<(Bdd, Vec<Bdd>), BddError> {
        let xb = x.resize(n);
        let sign = xb[n - 1].clone();
        let negx = add_bits(m, &vec![m.ff(); n], &xb, m.tt(), true)?;
        let mag = xb
            .iter()
            .zip(&negx)
            .map(|(p, q)| m.ite(&sign, q, p))
            .collect::<Result<Vec<_>, _>>()?;
        Ok((sign, mag))
    };
    let (sa, ma) = abs_bits(a)?;
    let (sb, mb) = abs_bits(b)?;
    // Restoring division: remainder with n + 1 bits.
    let mut mb_ext = mb.clone();
    mb_ext.push(m.ff());
    let mut r: Vec<Bdd> = vec![m.ff(); n + 1];
    let mut q: Vec<Bdd> = vec![m.ff(); n];
    for i in (0..n).rev() {
        // r = (r << 1) | a_i
        let mut shifted = Vec::with_capacity(n + 1);
        shifted.push(ma[i].clone());
        shifted.extend(r.iter().take(n).cloned());
        let ge = m.not(&ult(m, &shifted, &mb_ext)?)?;
        let diff = add_bits(m, &shifted, &mb_ext, m.tt(), true)?;
        r = shifted
            .iter()
            .zip(&diff)
            .map(|(s, d)| m.ite(&ge, d, s))
            .collect::<Result<Vec<_>, _>>()?;
        q[i] = ge;
    }
    let mut qs = q;
    qs.push(m.ff());
    let qmag = SymInt {
        bits: qs,
        iv: Interval::new(0, i64::MAX),
    };
    let rmag = SymInt {
        bits: r,
        iv: Interval::new(0, i64::MAX),
    };
    let w = n + 2;
    let negate_if = |c: &Bdd, x: &SymInt| -> Result<Vec<Bdd>, BddError> {
        let xb = x.resize(w);
        let nx = add_bits(m, &vec![m.ff(); w], &xb, m.tt(), true)?;
        xb.iter().zip(&nx).map(|(p, q)| m.ite(c, q, p)).collect()
    };
    let qsign = m.xor(&sa, &sb)?;
    let qbits = negate_if(&qsign, &qmag)?;
    let rbits = negate_if(&sa, &rmag)?;
    Ok((
        from_const_or(m, qiv, qbits),
        from_const_or(m, riv, rbits),
        overflow,
    ))
}

/// Unsigned `a < b` on equal-width vectors (least significant first).
fn ult(m: &Manager, a: &[Bdd], b: &[Bdd]) -> Result<Bdd, BddError> {
    let mut lt = m.ff();
    for (x, y) in a.iter().zip(b) {
        let d = m.xor(x, y)?;
        lt = m.ite(&d, y, &lt)?;
    }
    Ok(lt)
}

/// Signed `a < b`.
pub(crate) fn lt(m: &Manager, a: &SymInt, b: &SymInt) -> Result<Bdd, BddError> {
    if a.iv.hi < b.iv.lo {
        return Ok(m.tt());
    }
    if a.iv.lo >= b.iv.hi {
        return Ok(m.ff());
    }
    let w = a.width().max(b.width());
    let mut ab = a.resize(w);
    let mut bb = b.resize(w);
    // Flip the sign bits: signed order becomes unsigned order.
    ab[w - 1] = m.not(&ab[w - 1])?;
    bb[w - 1] = m.not(&bb[w - 1])?;
    ult(m, &ab, &bb)
}

/// `a == b`.
pub(crate) fn eq(m: &Manager, a: &SymInt, b: &SymInt) -> Result<Bdd, BddError> {
    if a.iv.hi < b.iv.lo || b.iv.hi < a.iv.lo {
        return Ok(m.ff());
    }
    let w = a.width().max(b.width());
    let ab = a.resize(w);
    let bb = b.resize(w);
    let mut acc = m.tt();
    for (x, y) in ab.iter().zip(&bb) {
        acc = m.and(&acc, &m.iff(x, y)?)?;
    }
    Ok(acc)
}

/// `a == v` for a constant `v`.
pub(crate) fn eq_const(m: &Manager, a: &SymInt, v: i64) -> Result<Bdd, BddError> {
    if !a.iv.contains(v) {
        return Ok(m.ff());
    }
    eq(m, a, &SymInt::constant(m, v))
}

/// `lo <= a <= hi`.
pub(crate) fn in_range(m: &Manager, a: &SymInt, lo: i64, hi: i64) -> Result<Bdd, BddError> {
    if lo <= a.iv.lo && a.iv.hi <= hi {
        return Ok(m.tt());
    }
    let below = lt(m, a, &SymInt::constant(m, lo))?;
    let above = lt(m, &SymInt::constant(m, hi), a)?;
    m.not(&m.or(&below, &above)?)
}

/// `c ? a : b`.
pub(crate) fn ite(m: &Manager, c: &Bdd, a: &SymInt, b: &SymInt) -> Result<SymInt, BddError> {
    if c.is_true() {
        return Ok(a.clone());
    }
    if c.is_false() {
        return Ok(b.clone());
    }
    let iv = a.iv.hull(b.iv);
    let w = a.width().max(b.width());
    let bits = a
        .resize(w)
        .iter()
        .zip(&b.resize(w))
        .map(|(x, y)| m.ite(c, x, y))
        .collect::<Result<Vec<_>, _>>()?;
    Ok(SymInt { bits, iv })
}

/// `min(a, b)`.
pub(crate) fn min(m: &Manager, a: &SymInt, b: &SymInt) -> Result<SymInt, BddError> {
    let c = lt(m, a, b)?;
    let mut r = ite(m, &c, a, b)?;
    r.iv = Interval::new(a.iv.lo.min(b.iv.lo), a.iv.hi.min(b.iv.hi));
    Ok(r.fit())
}

/// `max(a, b)`.
pub(crate) fn max(m: &Manager, a: &SymInt, b: &SymInt) -> Result<SymInt, BddError> {
    let c = lt(m, a, b)?;
    let mut r = ite(m, &c, b, a)?;
    r.iv = Interval::new(a.iv.lo.max(b.iv.lo), a.iv.hi.max(b.iv.hi));
    Ok(r.fit())
}

/// `|a|`, and where it overflows (at `i64::MIN`).
pub(crate) fn abs(m: &Manager, a: &SymInt) -> Result<Checked, BddError> {
    if a.iv.lo >= 0 {
        return Ok((a.clone(), m.ff()));
    }
    let (n, overflow) = neg(m, a)?;
    let c = lt(m, a, &SymInt::constant(m, 0))?;
    let mut r = ite(m, &c, &n, a)?;
    // Saturated: `|i64::MIN|` is the overflow.
    let hi = a.iv.lo.saturating_abs().max(a.iv.hi.saturating_abs());
    r.iv = if a.iv.hi <= 0 {
        Interval::new(a.iv.hi.saturating_abs(), a.iv.lo.saturating_abs())
    } else {
        Interval::new(0, hi)
    };
    Ok((r.fit(), overflow))
}

/// `a & b`, `a | b` or `a ^ b`: bit by bit on the operands sign-extended to
/// a common width, which is exact (two's complement commutes with sign
/// extension).
pub(crate) fn bitwise(m: &Manager, op: BinOp, a: &SymInt, b: &SymInt) -> Result<SymInt, BddError> {
    if let (Some(x), Some(y)) = (a.as_const(), b.as_const()) {
        if let Ok(v) = apply_binop(op, x, y) {
            return Ok(SymInt::constant(m, v));
        }
    }
    let w = a.width().max(b.width());
    let bits = a
        .resize(w)
        .iter()
        .zip(&b.resize(w))
        .map(|(x, y)| match op {
            BinOp::BitAnd => m.and(x, y),
            BinOp::BitOr => m.or(x, y),
            _ => m.xor(x, y),
        })
        .collect::<Result<Vec<_>, _>>()?;
    Ok(from_const_or(m, binop_interval(op, a.iv, b.iv), bits))
}

/// `~a`: every bit negated.
pub(crate) fn bitnot(m: &Manager, a: &SymInt) -> Result<SymInt, BddError> {
    let bits = a
        .bits
        .iter()
        .map(|x| m.not(x))
        .collect::<Result<Vec<_>, _>>()?;
    Ok(from_const_or(m, Interval::new(!a.iv.hi, !a.iv.lo), bits))
}

/// `a << b` or `a >> b` (arithmetic): a multiplexer over the shift amounts
/// `b` can take within `0..=63`, and where `a << b` overflows (`a · 2^b`
/// outside `i64`). Where `b` is outside `0..=63` the bits are meaningless;
/// the caller's fault covers them.
pub(crate) fn shift(m: &Manager, op: BinOp, a: &SymInt, b: &SymInt) -> Result<Checked, BddError> {
    if let (Some(x), Some(y)) = (a.as_const(), b.as_const()) {
        return Ok(match apply_binop(op, x, y) {
            Ok(v) => (SymInt::constant(m, v), m.ff()),
            Err(crate::model::ArithError::Overflow) => (SymInt::constant(m, 0), m.tt()),
            // A bad shift amount: the caller's fault.
            Err(_) => (SymInt::constant(m, 0), m.ff()),
        });
    }
    let iv = binop_interval(op, a.iv, b.iv);
    let w = width_for(iv);
    let wide = a.resize(w.max(a.width()));
    let sign = wide.last().cloned().unwrap_or_else(|| m.ff());
    let shifted = |k: usize| -> Vec<Bdd> {
        (0..w)
            .map(|i| match op {
                BinOp::Shl if i < k => m.ff(),
                BinOp::Shl => wide.get(i - k).cloned().unwrap_or_else(|| sign.clone()),
                _ => wide.get(i + k).cloned().unwrap_or_else(|| sign.clone()),
            })
            .collect()
    };
    let (lo, hi) = (b.iv.lo.clamp(0, 63), b.iv.hi.clamp(0, 63));
    let mut acc: Option<Vec<Bdd>> = None;
    let mut overflow = m.ff();
    for k in (lo..=hi).rev() {
        let c = eq_const(m, b, k)?;
        if c.is_false() {
            continue;
        }
        if op == BinOp::Shl {
            // `a << k` fits exactly when `a` is within `i64`'s bounds shifted right by `k`.
            let fits = in_range(m, a, i64::MIN >> k, i64::MAX >> k)?;
            overflow = m.or(&overflow, &m.diff(&c, &fits)?)?;
        }
        let here = shifted(k as usize);
        acc = Some(match acc {
            None => here,
            Some(rest) => here
                .iter()
                .zip(&rest)
                .map(|(x, y)| m.ite(&c, x, y))
                .collect::<Result<Vec<_>, _>>()?,
        });
    }
    let bits = acc.unwrap_or_else(|| vec![m.ff(); w]);
    Ok((from_const_or(m, iv, bits), overflow))
}
