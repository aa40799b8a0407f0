//! A bound on what the document's own entities (`<!ENTITY a "...">` in its
//! DTD) expand to, checked before the XML is parsed.
//!
//! roxmltree refuses entities nested more than ten deep and more than 255
//! references under one reference, but not a document that refers many
//! times to a large entity: a file of a few kilobytes can expand to
//! gigabytes. UPPAAL files do not declare entities; one that does is read
//! when its entities expand to at most [`MAX_EXPANSION`] bytes in all.

use crate::format::ImportError;
use std::collections::HashMap;

/// The most bytes the references to a document's entities may expand to,
/// all references together.
pub(super) const MAX_EXPANSION: u64 = 1 << 24;

/// Deeper nesting than roxmltree's ten levels is an error there anyway.
const MAX_ENTITY_DEPTH: usize = 16;

/// An error unless the entities `xml` declares expand, at every reference
/// to them in the file, to at most [`MAX_EXPANSION`] bytes. An upper bound:
/// references inside the DTD are counted as if they were in the document.
pub(super) fn check_expansion(xml: &str) -> Result<(), ImportError> {
    let Some(first) = xml.find("<!ENTITY") else {
        return Ok(());
    };
    let values = declared(xml);
    let mut sizes = HashMap::new();
    let mut total: u64 = 0;
    for name in references(xml) {
        let size = expanded(name, &values, &mut sizes, 0);
        total = total.saturating_add(size);
        if total > MAX_EXPANSION {
            return Err(ImportError::Unsupported {
                line: 1 + xml[..first].matches('\n').count(),
                construct: format!("entities that expand to more than {MAX_EXPANSION} bytes"),
                why: "a model file needs no entities of its own; write the text out".into(),
            });
        }
    }
    Ok(())
}

/// The general entities declared with a literal value: name and value.
fn declared(xml: &str) -> HashMap<&str, &str> {
    let mut out = HashMap::new();
    for (at, _) in xml.match_indices("<!ENTITY") {
        let rest = xml[at + 8..].trim_start();
        // A parameter entity (`%`) is not referred to by `&name;`.
        if rest.starts_with('%') {
            continue;
        }
        let end = rest.find(|c: char| c.is_whitespace()).unwrap_or(rest.len());
        let (name, rest) = rest.split_at(end);
        let rest = rest.trim_start();
        let Some(quote) = rest.chars().next().filter(|c| *c == '"' || *c == '\'') else {
            continue;
        };
        let value = &rest[1..];
        let value = &value[..value.find(quote).unwrap_or(value.len())];
        out.entry(name).or_insert(value);
    }
    out
}

/// The names of the entity references `&name;` in `text`, character
/// references (`&#..;`) aside.
fn references(text: &str) -> impl Iterator<Item = &str> {
    text.split('&').skip(1).filter_map(|rest| {
        let name = &rest[..rest.find(';')?];
        let plain = !name.is_empty()
            && !name.starts_with('#')
            && !name.contains(|c: char| c.is_whitespace() || c == '<' || c == '&');
        plain.then_some(name)
    })
}

/// The bytes entity `name` expands to, an upper bound (saturating, and
/// the whole bound for a cycle or a nesting too deep).
fn expanded<'a>(
    name: &'a str,
    values: &HashMap<&'a str, &'a str>,
    sizes: &mut HashMap<&'a str, u64>,
    depth: usize,
) -> u64 {
    if let Some(&size) = sizes.get(name) {
        return size;
    }
    let Some(value) = values.get(name) else {
        // A predefined entity, or one roxmltree will report as unknown.
        return 1;
    };
    if depth > MAX_ENTITY_DEPTH {
        return MAX_EXPANSION + 1;
    }
    // Until known, the entity counts as too large: a cycle is refused.
    sizes.insert(name, MAX_EXPANSION + 1);
    let mut size = value.len() as u64;
    for inner in references(value) {
        size = size.saturating_add(expanded(inner, values, sizes, depth + 1));
    }
    sizes.insert(name, size);
    size
}
