//! Syntax errors: what is wrong, where, and how to show it.

use std::fmt;

/// Something the parser would have accepted where it stopped.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Expected {
    /// An expression or formula: a literal, a name, `(`, a prefix operator.
    Expression,
    /// A statement: an assignment, a call, `if`, `for`, `let`, `return`.
    Statement,
    /// A name.
    Name,
    /// An assignment operator: `=`, `+=`, `-=`, `*=`, `/=` or `%=`.
    Assignment,
    /// One particular token, such as `;` or `)`.
    Token(&'static str),
    /// A token that closes an opening one, such as `]` closing `A[`.
    Close {
        /// The closing token.
        close: &'static str,
        /// The construct it closes.
        open: &'static str,
    },
}

impl Expected {
    /// The order in which alternatives are listed in a message.
    pub(super) fn rank(self) -> u8 {
        match self {
            Expected::Expression => 0,
            Expected::Statement => 1,
            Expected::Name => 2,
            Expected::Assignment => 3,
            Expected::Token(_) => 4,
            Expected::Close { .. } => 5,
        }
    }
}

impl fmt::Display for Expected {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Expected::Expression => f.write_str("an expression"),
            Expected::Statement => f.write_str("a statement"),
            Expected::Name => f.write_str("a name"),
            Expected::Assignment => f.write_str("`=` or a compound assignment"),
            Expected::Token(t) => write!(f, "`{t}`"),
            Expected::Close { close, open } => write!(f, "`{close}` to close `{open}`"),
        }
    }
}

/// What is wrong with the text; its `Display` is the message in plain words.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[non_exhaustive]
pub enum SyntaxErrorKind {
    /// The text stops making sense here; any of these would have fit.
    #[error("expected {}", Alternatives(.0))]
    Expected(Vec<Expected>),
    /// A token that fits nowhere here.
    #[error("unexpected `{token}`{}", equality_hint(.token))]
    Unexpected {
        /// The offending token as written.
        token: String,
    },
    /// The text ends where more is needed.
    #[error("unexpected end of input")]
    UnexpectedEnd,
    /// `a < b < c`: comparisons do not associate.
    #[error("comparisons cannot be chained; write `a < b && b < c` instead of `a < b < c`")]
    ChainedComparison,
    /// `p --> q --> r`: leads-to does not associate.
    #[error("`-->` cannot be chained; add parentheses")]
    ChainedLeadsTo,
    /// A temporal formula (or `deadlock`) used where an integer or boolean
    /// expression is required, e.g. `(A[] p) == q`.
    #[error(
        "{what} cannot be {context}; only `not`, `and`, `or`, `imply` and `-->` combine formulas"
    )]
    TemporalOperand {
        /// `a temporal formula` or `` `deadlock` ``.
        what: &'static str,
        /// Where it was used, e.g. ``an operand of `<` ``.
        context: String,
    },
    /// A temporal operator, `deadlock` or `-->` outside a query.
    #[error("`{construct}` is only allowed in a query")]
    QueryOnly {
        /// The construct as written, e.g. `A[]`.
        construct: String,
    },
    /// An integer literal outside the 64-bit range.
    #[error("integer literal `{literal}` does not fit in 64 bits")]
    IntOutOfRange {
        /// The literal as written.
        literal: String,
    },
    /// Brackets, blocks or operators nested beyond what the parser accepts.
    #[error("nested too deeply (the limit is {limit} levels)")]
    TooDeep {
        /// The nesting limit.
        limit: usize,
    },
    /// A `/*` comment without its `*/`.
    #[error("`/*` comment is never closed")]
    UnclosedComment,
    /// A value query (`sup: e`, `inf{c}: e`) where a CTL formula is expected.
    #[error(
        "`{word}` starts a value query, which has values rather than a verdict and is not a \
         formula: it cannot be nested, synthesized or tested for vacuity (check it on its own)"
    )]
    ValueQuery {
        /// `sup` or `inf`.
        word: &'static str,
    },
}

/// `=` where an operator is expected is usually a mistyped `==`.
fn equality_hint(token: &str) -> &'static str {
    if token == "=" {
        " (equality is written `==`)"
    } else {
        ""
    }
}

/// Lists alternatives as `a`, `a or b`, `a, b or c`.
struct Alternatives<'a>(&'a [Expected]);

impl fmt::Display for Alternatives<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let n = self.0.len();
        for (i, e) in self.0.iter().enumerate() {
            if i > 0 {
                f.write_str(if i + 1 == n { " or " } else { ", " })?;
            }
            write!(f, "{e}")?;
        }
        Ok(())
    }
}

/// A syntax error in an expression, statement list or query.
///
/// It keeps the text it is about, so that its `Display` can show the
/// offending line with a caret under the offending byte:
///
/// ```text
/// expected an expression at byte 7
///   A[] x >
///          ^
/// ```
///
/// For text of several lines the line and column are named as well.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("{kind} at byte {offset}{}", excerpt(.input, *.offset))]
pub struct SyntaxError {
    input: String,
    offset: usize,
    kind: SyntaxErrorKind,
}

impl SyntaxError {
    /// An error at byte `offset` of `input`; the offset is clamped to the
    /// text and moved back to a character boundary.
    pub fn new(input: &str, offset: usize, kind: SyntaxErrorKind) -> Self {
        let mut offset = offset.min(input.len());
        while !input.is_char_boundary(offset) {
            offset -= 1;
        }
        SyntaxError {
            input: input.to_owned(),
            offset,
            kind,
        }
    }

    /// The text that failed to parse.
    pub fn input(&self) -> &str {
        &self.input
    }

    /// The byte offset of the offending token in [`input`](Self::input).
    pub fn offset(&self) -> usize {
        self.offset
    }

    /// What is wrong.
    pub fn kind(&self) -> &SyntaxErrorKind {
        &self.kind
    }

    /// The message in plain words, without position: `expected an expression`.
    pub fn message(&self) -> String {
        self.kind.to_string()
    }

    /// The 1-based line and column (in characters) of the offset.
    pub fn line_col(&self) -> (usize, usize) {
        let before = &self.input[..self.offset];
        let line = before.matches('\n').count() + 1;
        let line_start = before.rfind('\n').map_or(0, |i| i + 1);
        (line, before[line_start..].chars().count() + 1)
    }
}

fn excerpt(input: &str, offset: usize) -> Excerpt<'_> {
    Excerpt { input, offset }
}

/// The line holding the offset and a caret line under it.
struct Excerpt<'a> {
    input: &'a str,
    offset: usize,
}

impl fmt::Display for Excerpt<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let (input, offset) = (self.input, self.offset);
        let start = input[..offset].rfind('\n').map_or(0, |i| i + 1);
        let end = input[offset..]
            .find('\n')
            .map_or(input.len(), |i| offset + i);
        if start > 0 || end < input.len() {
            let line = input[..offset].matches('\n').count() + 1;
            let column = input[start..offset].chars().count() + 1;
            write!(f, " (line {line}, column {column})")?;
        }
        let text = input[start..end].trim_end_matches('\r');
        // Tabs are kept in the caret line so that it lines up in a terminal.
        let pad: String = input[start..offset]
            .chars()
            .map(|c| if c == '\t' { '\t' } else { ' ' })
            .collect();
        write!(f, "\n  {text}\n  {pad}^")
    }
}
