//! What every picture shares: escaping text for XML, the width of a label
//! in the monospace font the pictures use, and the style sheet.

use std::fmt::Write;

/// The font size of labels, in px.
pub(crate) const FONT: f64 = 12.0;
/// The width of one character of the labels' monospace font, in px.
pub(crate) const CHAR_WIDTH: f64 = FONT * 0.6;
/// The height of one line of labels, in px.
pub(crate) const LINE: f64 = FONT * 1.25;

/// `text` with the five XML special characters escaped.
pub(crate) use crate::format::uppaal::xml_escape as escape;

/// The width of `text` in the labels' font.
pub(crate) fn text_width(text: &str) -> f64 {
    text.chars().count() as f64 * CHAR_WIDTH
}

/// The colours and fonts of both kinds of picture, as UPPAAL's editor
/// colours labels: guards green, syncs teal, updates blue, invariants purple.
pub(crate) const STYLE: &str = "\
text { font-family: 'DejaVu Sans Mono', Menlo, Consolas, monospace; font-size: 12px; fill: #222; }
.title { font-size: 14px; font-weight: bold; }
.loc { fill: #fff; stroke: #333; stroke-width: 1.5; }
.loc.initial { stroke-width: 3; }
.loc.committed { fill: #fde8c8; }
.loc.urgent { fill: #dde8fb; }
.loc.current { fill: #ffe45c; stroke: #b00; }
.name { fill: #8b1a1a; font-weight: bold; }
.kind { fill: #444; font-size: 11px; font-weight: bold; }
.label text { paint-order: stroke; stroke: #fff; stroke-width: 4px; stroke-linejoin: round; }
.edge { fill: none; stroke: #333; stroke-width: 1.3; }
.edge.taken { stroke: #d00; stroke-width: 3; }
.select { fill: #8a6d00; }
.guard { fill: #1b7a1b; }
.sync { fill: #00788a; }
.update { fill: #1f3fbf; }
.invariant { fill: #7a2a9a; }
.stopped { fill: #7a2a9a; }
.frame { fill: none; stroke: #bbb; stroke-dasharray: 4 3; }
.lane { fill: #f4f4f4; stroke: none; }
.segment { fill: #cfe3f7; stroke: #5a86b5; }
.segment.committed { fill: #fde8c8; stroke: #c08a30; }
.segment.urgent { fill: #dde8fb; stroke: #5a86b5; }
.message { stroke: #00788a; stroke-width: 1.5; fill: none; }
.internal { fill: #333; }
.grid { stroke: #ddd; stroke-width: 1; }
.plot { fill: none; stroke: #1f3fbf; stroke-width: 1.5; }
.axis { fill: #666; font-size: 10px; }
.column.current { fill: #ffe45c; opacity: 0.45; }
.column { fill: transparent; }
.loop { fill: #fff3d6; }
";

/// Opens an SVG document of `width` × `height` px with the style sheet.
pub(crate) fn open(out: &mut String, width: f64, height: f64, class: &str) {
    let _ = write!(
        out,
        "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"{class}\" width=\"{w:.0}\" height=\"{h:.0}\" \
         viewBox=\"0 0 {w:.0} {h:.0}\">\n<style>\n{STYLE}</style>\n\
         <defs><marker id=\"arrow\" markerWidth=\"10\" markerHeight=\"7\" refX=\"10\" refY=\"3.5\" \
         orient=\"auto\" markerUnits=\"userSpaceOnUse\"><polygon points=\"0 0, 10 3.5, 0 7\" \
         fill=\"#333\"/></marker></defs>\n\
         <rect width=\"100%\" height=\"100%\" fill=\"#fff\"/>\n",
        w = width.max(1.0),
        h = height.max(1.0),
    );
}

/// Writes `text` at (`x`, `y`) (its baseline) with `class`, `anchor`
/// (`start`, `middle`, `end`).
pub(crate) fn text(out: &mut String, x: f64, y: f64, class: &str, anchor: &str, text: &str) {
    let _ = writeln!(
        out,
        "<text x=\"{x:.1}\" y=\"{y:.1}\" class=\"{class}\" text-anchor=\"{anchor}\">{}</text>",
        escape(text)
    );
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn escapes_the_xml_specials() {
        assert_eq!(
            escape("a < b && c > 'd' \"e\""),
            "a &lt; b &amp;&amp; c &gt; &apos;d&apos; &quot;e&quot;"
        );
    }
}
