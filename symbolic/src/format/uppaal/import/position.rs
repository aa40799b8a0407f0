//! Positions and diagnostics: the file line and column of a byte of a
//! label, the errors that point there, and builder errors mapped back to
//! the lines they are about.

use super::{Importer, Label, TemplateDef};
use crate::format::uppaal::declarations as decl;
use crate::format::ImportError;
use crate::model::ModelError;
use crate::syntax::SyntaxError;
use std::collections::HashMap;

/// The lines of the file and, for each text node whose decoded text is not
/// its raw text, where the two differ: computed once per file, so that the
/// position of a declaration costs a binary search, not a walk from the
/// start of the file (which made reading a long declaration section
/// quadratic).
pub(super) struct TextIndex {
    /// The offset of each line's first byte.
    line_starts: Vec<usize>,
    /// By the raw start of a text node: its entities, CDATA markers and
    /// line ends `\r\n`, in order.
    shifts: HashMap<usize, Vec<Shift>>,
}

/// A stretch of a label's raw text that decodes to a different length: an
/// entity, a CDATA marker, a `\r\n`.
#[derive(Clone, Copy, Debug)]
pub(super) struct Shift {
    /// Where it starts in the decoded text.
    decoded: usize,
    /// Where the decoded and the raw text go on after it.
    decoded_after: usize,
    raw_after: usize,
}

impl TextIndex {
    pub(super) fn new(doc: &roxmltree::Document<'_>) -> TextIndex {
        let text = doc.input_text();
        let line_starts = std::iter::once(0)
            .chain(text.match_indices('\n').map(|(i, _)| i + 1))
            .collect();
        let mut shifts = HashMap::new();
        for node in doc.descendants().filter(|n| n.is_text()) {
            let range = node.range();
            let raw = text.get(range.clone()).unwrap_or("");
            if node.text() != Some(raw) {
                shifts.insert(range.start, shifts_of(raw));
            }
        }
        TextIndex {
            line_starts,
            shifts,
        }
    }

    /// The 1-based line and column (in characters) of byte `pos` of the file.
    fn line_col(&self, text: &str, pos: usize) -> (usize, usize) {
        let line = self.line(pos);
        let start = self.line_starts[line - 1];
        let column = text
            .get(start..pos.min(text.len()))
            .map_or(0, |s| s.chars().count());
        (line, column + 1)
    }

    /// The 1-based line of byte `pos` of the file.
    pub(super) fn line(&self, pos: usize) -> usize {
        // The first line starts at 0, so the count is at least 1.
        self.line_starts.partition_point(|&s| s <= pos)
    }
}

/// The shifts of `raw`, a text node as written, read as the decoder does.
fn shifts_of(raw: &str) -> Vec<Shift> {
    let mut out = Vec::new();
    let (mut decoded, mut i) = (0, 0);
    while i < raw.len() {
        let rest = &raw[i..];
        let (raw_len, decoded_len) = if rest.starts_with("<![CDATA[") {
            (9, 0)
        } else if rest.starts_with("]]>") {
            (3, 0)
        } else if rest.starts_with("\r\n") {
            (2, 1)
        } else if let Some(semi) = rest.starts_with('&').then(|| rest.find(';')).flatten() {
            (semi + 1, entity_len(&rest[1..semi]))
        } else {
            let c = rest.chars().next().map_or(1, char::len_utf8);
            decoded += c;
            i += c;
            continue;
        };
        out.push(Shift {
            decoded,
            decoded_after: decoded + decoded_len,
            raw_after: i + raw_len,
        });
        decoded += decoded_len;
        i += raw_len;
    }
    out
}

impl Label<'_> {
    /// The file offset of byte `at` of the decoded text. A shift that
    /// starts before `at` is taken whole, so that a position inside an
    /// entity is the one after it.
    fn file_offset(&self, at: usize) -> usize {
        let before = self.shifts.partition_point(|s| s.decoded < at);
        let raw = match before.checked_sub(1).map(|k| self.shifts[k]) {
            None => at,
            Some(s) if at >= s.decoded_after => s.raw_after + (at - s.decoded_after),
            Some(s) => s.raw_after,
        };
        self.raw_start + raw.min(self.raw.len())
    }

    /// The file line and column of byte `at` of the decoded text.
    fn pos(&self, at: usize) -> (usize, usize) {
        self.index.line_col(self.file, self.file_offset(at))
    }

    /// The file line of byte `at` of the decoded text (without the column,
    /// which costs a count along the line).
    pub(super) fn line(&self, at: usize) -> usize {
        self.index.line(self.file_offset(at))
    }
    pub(super) fn syntax(&self, at: usize, message: impl Into<String>) -> ImportError {
        let (line, column) = self.pos(at);
        ImportError::Syntax {
            line,
            column,
            message: message.into(),
        }
    }
    pub(super) fn unsupported(&self, at: usize, construct: &str, why: &str) -> ImportError {
        ImportError::Unsupported {
            line: self.line(at),
            construct: construct.into(),
            why: why.into(),
        }
    }
    pub(super) fn model(&self, at: usize, error: ModelError) -> ImportError {
        ImportError::Model {
            line: self.line(at),
            error,
        }
    }
    pub(super) fn parse_error(&self, e: decl::ParseError) -> ImportError {
        self.syntax(e.at, e.message)
    }
    pub(super) fn syntax_error(&self, base: usize, e: &SyntaxError) -> ImportError {
        self.syntax(base + e.offset(), e.message())
    }
}

pub(super) fn syntax_at(
    doc: &roxmltree::Document<'_>,
    node: roxmltree::Node<'_, '_>,
    message: &str,
) -> ImportError {
    let pos = doc.text_pos_at(node.range().start);
    ImportError::Syntax {
        line: pos.row as usize,
        column: pos.col as usize,
        message: message.into(),
    }
}

pub(super) fn unsupported_at(
    doc: &roxmltree::Document<'_>,
    node: roxmltree::Node<'_, '_>,
    construct: &str,
    why: &str,
) -> ImportError {
    ImportError::Unsupported {
        line: doc.text_pos_at(node.range().start).row as usize,
        construct: construct.into(),
        why: why.into(),
    }
}

impl<'d, 'i> Importer<'d, 'i> {
    /// The text of `node` and its position.
    pub(super) fn label(&self, node: roxmltree::Node<'d, 'i>) -> Label<'d> {
        let text_node = node.children().find(|c| c.is_text());
        let (text, range) = match text_node {
            Some(t) => (t.text().unwrap_or(""), t.range()),
            None => ("", node.range().start..node.range().start),
        };
        let raw = self.doc.input_text().get(range.clone()).unwrap_or("");
        Label {
            text,
            raw,
            raw_start: range.start,
            file: self.doc.input_text(),
            shifts: self
                .index
                .shifts
                .get(&range.start)
                .map_or(&[], Vec::as_slice),
            index: self.index,
            what: node.attribute("kind").unwrap_or(node.tag_name().name()),
            line: self.index.line(range.start),
        }
    }

    pub(super) fn node_line(&self, node: roxmltree::Node<'_, '_>) -> usize {
        self.index.line(node.range().start)
    }

    // ----------------------------------------------------------------- errors

    /// The line a builder error is about, from its `at`.
    pub(super) fn locate(&self, e: ModelError, defs: &[TemplateDef]) -> ImportError {
        let template_line = |t: &str| {
            defs.iter()
                .find(|d| d.name == *self.lines.derived.get(t).unwrap_or(&t.to_string()))
                .map_or(self.lines.system, |d| d.line)
        };
        let line = match &e {
            ModelError::NoInitialLocation { template }
            | ModelError::TwoInitialLocations { template, .. } => template_line(template),
            ModelError::ProcessNameClash { .. } | ModelError::ArgumentOutOfRange { .. } => {
                self.lines.system
            }
            _ => match e.at() {
                Some(at) => self.line_of_at(at, defs),
                None => self.lines.system,
            },
        };
        match &e {
            ModelError::DiagonalConstraint { constraint, .. } => ImportError::Unsupported {
                line,
                construct: format!("the diagonal clock constraint `{constraint}`"),
                why: "digital clocks are capped one by one, which is exact for `x ~ c` but not for `x - y ~ c`".into(),
            },
            _ => ImportError::Model { line, error: e },
        }
    }

    fn line_of_at(&self, at: &str, defs: &[TemplateDef]) -> usize {
        let quoted = |s: &str| s.split('`').nth(1).map(str::to_string);
        if let Some(rest) = at.strip_prefix("global declaration of ") {
            return quoted(rest)
                .and_then(|n| self.lines.globals.get(&n).copied())
                .unwrap_or(self.lines.system);
        }
        if at.starts_with("system") {
            return self.lines.system;
        }
        let (head, rest) = if let Some(r) = at.strip_prefix("process ") {
            // The process name may contain `, ` (`P(1, 2)`): split after its `)`.
            let split = match r.find('(') {
                Some(open) if r[..open].find(',').is_none() => {
                    r[open..].find(')').map(|c| open + c + 1)
                }
                _ => r.find(','),
            }
            .unwrap_or(r.len());
            (&r[..split], r[split..].trim_start_matches(',').trim_start())
        } else if let Some(r) = at.strip_prefix("template ") {
            let split = r.find(',').unwrap_or(r.len());
            (&r[..split], r[split..].trim_start_matches(',').trim_start())
        } else {
            return self.lines.system;
        };
        let base = head.split('(').next().unwrap_or(head);
        let tname = self
            .lines
            .aliases
            .get(base)
            .or_else(|| self.lines.derived.get(base))
            .map_or(base, String::as_str);
        let Some(def) = defs.iter().find(|d| d.name == tname) else {
            return self.lines.system;
        };
        if rest.starts_with("parameter") {
            return def.params_line.max(def.line);
        }
        if let Some(r) = rest.strip_prefix("declaration of ") {
            return quoted(r)
                .and_then(|n| def.decl_lines.get(&n).copied())
                .unwrap_or(def.line);
        }
        if rest.starts_with("invariant of") {
            return quoted(rest)
                .and_then(|n| def.invariant_lines.get(&n).copied())
                .unwrap_or(def.line);
        }
        if let Some(r) = rest.strip_prefix("edge ") {
            let k: Option<usize> = r.split(' ').next().and_then(|k| k.parse().ok());
            let edge = match k {
                Some(k) => def.edges.get(k),
                // "edge A -> B": the first such edge.
                None => {
                    let (s, t) = r.split_once(" -> ").unwrap_or((r, ""));
                    def.edges.iter().find(|e| e.source == s && e.target == t)
                }
            };
            let Some(edge) = edge else { return def.line };
            let l = &edge.lines;
            let part = if r.ends_with("select") {
                l.select
            } else if r.ends_with("guard") {
                l.guard
            } else if r.ends_with("sync") {
                l.sync
            } else if r.ends_with("update") {
                l.update
            } else {
                None
            };
            return part.unwrap_or(l.line);
        }
        def.line
    }
}

/// The length in bytes of the decoded entity `&name;`.
fn entity_len(name: &str) -> usize {
    let code = match name.strip_prefix("#x").or_else(|| name.strip_prefix("#X")) {
        Some(hex) => u32::from_str_radix(hex, 16).ok(),
        None => name.strip_prefix('#').and_then(|d| d.parse().ok()),
    };
    match code {
        Some(c) => char::from_u32(c).map_or(1, char::len_utf8),
        None => 1,
    }
}
