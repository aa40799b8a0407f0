//! Clock rates in invariants. UPPAAL writes a stopwatch as the invariant
//! conjunct `x' == 0`: clock `x` does not advance while the process is in
//! the location. `x' == 1` is a clock's normal rate. Any other rate, or a
//! rate outside a top-level conjunct, makes a hybrid automaton and is
//! rejected with its line.

use super::{Importer, Label, Result};
use crate::format::uppaal::declarations::Text;
use crate::format::ImportError;
use crate::syntax::ast::{self, BinOp};

impl Importer<'_, '_> {
    /// The invariant `text` without its rate conjuncts, each replaced by
    /// `true` so that offsets stay, and the clocks it stops.
    pub(super) fn invariant_rates(
        &self,
        label: Label<'_>,
        text: &str,
    ) -> Result<(Text, Vec<String>)> {
        let code = super::lower::without_comments(text);
        let mut masked = code.clone();
        let mut stopped = Vec::new();
        for (start, end) in conjuncts(&code) {
            let part = &code[start..end];
            let Some(prime) = part.find('\'') else {
                continue;
            };
            let Some((clock, rate_at)) = rate_conjunct(part) else {
                return Err(not_a_conjunct(label, start + prime));
            };
            let rate = Text {
                text: part[rate_at..].to_string(),
                at: start + rate_at,
            };
            let e = self.expr(label, &rate)?;
            // `x' == 0 || b` parses as `(x' == 0) || b`: no conjunct of ours.
            let looser = match &e {
                ast::Expr::Binary(op, _, _) => {
                    op.is_comparison() || matches!(op, BinOp::And | BinOp::Or | BinOp::Imply)
                }
                ast::Expr::Cond(..) => true,
                _ => false,
            };
            if looser {
                return Err(not_a_conjunct(label, start + prime));
            }
            match self.eval(&e) {
                Some(0) => {
                    if !stopped.contains(&clock) {
                        stopped.push(clock);
                    }
                }
                Some(1) => {}
                _ => {
                    return Err(label.unsupported(
                        start + prime,
                        &format!("the clock rate `{clock}' == {}`", rate.text.trim()),
                        "clocks advance at rate 1 or are stopped (`x' == 0`); other rates make a hybrid automaton",
                    ))
                }
            }
            let blank = " ".repeat(end - start - "true".len());
            masked.replace_range(start..end, &format!("true{blank}"));
        }
        Ok((
            Text {
                text: masked,
                at: 0,
            },
            stopped,
        ))
    }
}

fn not_a_conjunct(label: Label<'_>, at: usize) -> ImportError {
    label.unsupported(
        at,
        "a clock rate (`x'`) other than an invariant conjunct `x' == 0` or `x' == 1`",
        "clocksmith reads stopwatches: the conjunct `x' == 0` stops clock `x` in the location",
    )
}

/// The byte ranges of the top-level conjuncts of `code` (split at `&&` and
/// `and` outside brackets).
fn conjuncts(code: &str) -> Vec<(usize, usize)> {
    let bytes = code.as_bytes();
    let word = |i: usize| i < bytes.len() && (bytes[i].is_ascii_alphanumeric() || bytes[i] == b'_');
    let mut out = Vec::new();
    let mut depth = 0i32;
    let mut start = 0;
    let mut i = 0;
    while i < bytes.len() {
        match bytes[i] {
            b'(' | b'[' | b'{' => depth += 1,
            b')' | b']' | b'}' => depth -= 1,
            _ => {}
        }
        let sep = if depth != 0 {
            0
        } else if bytes[i..].starts_with(b"&&") {
            2
        } else if bytes[i..].starts_with(b"and") && (i == 0 || !word(i - 1)) && !word(i + 3) {
            3
        } else {
            0
        };
        if sep > 0 {
            out.push((start, i));
            start = i + sep;
            i += sep;
        } else {
            i += 1;
        }
    }
    out.push((start, bytes.len()));
    out
}

/// A conjunct `clock' == rate`: the clock's name and where the rate starts.
fn rate_conjunct(part: &str) -> Option<(String, usize)> {
    let prime = part.find('\'')?;
    let clock = part[..prime].trim();
    let mut chars = clock.chars();
    let ident = chars
        .next()
        .is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
        && chars.all(|c| c.is_ascii_alphanumeric() || c == '_');
    if !ident {
        return None;
    }
    let after = &part[prime + 1..];
    let eq = after.trim_start();
    let rate = eq.strip_prefix("==")?;
    if rate.contains('\'') || rate.trim().is_empty() {
        return None;
    }
    Some((clock.to_string(), part.len() - rate.len()))
}
