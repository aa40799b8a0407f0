//! Every automaton of a network as one picture, one framed drawing per
//! process stacked top to bottom: locations as ellipses (name, invariant,
//! kind; the initial one with a thick border), edges as arrows labelled
//! with select, guard, sync and update.
//!
//! The layout is layout-rs's (a Graphviz-dot-style layered layout: ranks,
//! crossing reduction, edge labels as nodes of their own so that they never
//! overlap, self-loops and parallel edges). This file only says what to lay
//! out and how each shape looks: it implements layout-rs's `RenderBackend`,
//! which receives the placed shapes, and writes them as SVG.
//!
//! Locations and edges carry ids (`l-P-L`, `e-P-E`: process, location and
//! edge indices) for the report's highlighting.

use super::labels::{edge_lines, location_lines, Line};
use super::svg::{self, escape, text_width, LINE};
use super::DrawError;
use crate::model::{LocationKind, Network, Process};
use layout::core::base::Orientation;
use layout::core::color::Color;
use layout::core::format::{ClipHandle, RenderBackend};
use layout::core::geometry::Point;
use layout::core::style::StyleAttr;
use layout::std_shapes::shapes::{Arrow, Element, ShapeKind};
use layout::topo::layout::VisualGraph;
use std::fmt::Write;
use std::panic::{catch_unwind, AssertUnwindSafe};

/// The font size layout-rs sizes edge labels by: it reserves this many px
/// per character and per line, so it is set a little above the drawn
/// font's character width, and each label gets extra empty lines to make
/// up the height (see [`label_for_layout`]).
const LAYOUT_FONT: usize = 8;
/// Room around the drawing of one process, and above it for its title.
const MARGIN: f64 = 16.0;
const TITLE: f64 = 26.0;

/// Marks the first line of an edge label given to layout-rs, followed by
/// the edge's index and [`LABEL_END`]: the backend finds the edge's lines
/// by it.
const LABEL_START: char = '\u{1}';
const LABEL_END: char = '\u{2}';

/// Draws every process of `net`, one below the other, as one SVG document.
pub(crate) fn network_svg(net: &Network) -> Result<String, DrawError> {
    let mut drawings = Vec::new();
    for (p, process) in net.processes().iter().enumerate() {
        drawings.push(process_drawing(net, p, process)?);
    }
    let width = drawings.iter().map(|d| d.width).fold(200.0, f64::max) + 2.0 * MARGIN;
    let height: f64 = drawings
        .iter()
        .map(|d| d.height + TITLE + MARGIN)
        .sum::<f64>()
        + MARGIN;
    let mut out = String::new();
    svg::open(&mut out, width, height, "network");
    let mut y = MARGIN;
    for (p, d) in drawings.iter().enumerate() {
        let process = &net.processes()[p];
        let title = if process.template == process.name || process.template.is_empty() {
            process.name.clone()
        } else {
            format!("{} (template {})", process.name, process.template)
        };
        let _ = writeln!(out, "<g class=\"process\" id=\"p-{p}\">");
        svg::text(&mut out, MARGIN, y + 16.0, "title", "start", &title);
        let _ = writeln!(
            out,
            "<rect class=\"frame\" x=\"{:.1}\" y=\"{:.1}\" width=\"{:.1}\" height=\"{:.1}\"/>",
            MARGIN / 2.0,
            y + TITLE - 4.0,
            width - MARGIN,
            d.height + 8.0
        );
        let _ = writeln!(
            out,
            "<g transform=\"translate({:.1},{:.1})\">\n{}</g>\n</g>",
            MARGIN - d.min.x,
            y + TITLE - d.min.y,
            d.body
        );
        y += d.height + TITLE + MARGIN;
    }
    out.push_str("</svg>\n");
    Ok(out)
}

/// One process drawn in layout coordinates, and their extent.
struct Drawing {
    body: String,
    min: Point,
    width: f64,
    height: f64,
}

/// What the backend needs to draw a location.
struct LocationShape {
    name: String,
    lines: Vec<Line>,
    kind: LocationKind,
    initial: bool,
}

fn process_drawing(net: &Network, p: usize, process: &Process) -> Result<Drawing, DrawError> {
    let mut graph = VisualGraph::new(Orientation::TopToBottom);
    let mut shapes = Vec::new();
    let mut nodes = Vec::new();
    for (l, location) in process.locations.iter().enumerate() {
        let lines = location_lines(net, location);
        let widest = lines
            .iter()
            .map(|line| text_width(line.text()))
            .fold(text_width(&location.name), f64::max);
        // An ellipse around the text block: wider and taller than the text.
        let size = Point::new(
            widest * 1.2 + 28.0,
            (1 + lines.len()) as f64 * LINE * 1.3 + 14.0,
        );
        let element = Element::create_with_properties(
            ShapeKind::new_circle(""),
            look(),
            Orientation::LeftToRight,
            size,
            format!("l-{p}-{l}"),
        );
        nodes.push(graph.add_node(element));
        shapes.push(LocationShape {
            name: location.name.clone(),
            lines,
            kind: location.kind,
            initial: process.is_initial(crate::model::LocationId(l as u32)),
        });
    }
    let mut labels = Vec::new();
    for (e, edge) in process.edges.iter().enumerate() {
        let (Some(&from), Some(&to)) = (
            nodes.get(edge.source.index()),
            nodes.get(edge.target.index()),
        ) else {
            continue;
        };
        let lines = edge_lines(net, edge);
        let mut arrow = Arrow::simple(&label_for_layout(e, &lines));
        arrow.look = look();
        arrow.properties = Some(format!("e-{p}-{e}"));
        graph.add_edge(arrow, from, to);
        labels.push(lines);
    }
    let mut backend = Backend {
        p,
        out: String::new(),
        min: Point::new(f64::INFINITY, f64::INFINITY),
        max: Point::new(f64::NEG_INFINITY, f64::NEG_INFINITY),
        shapes,
        labels,
        pending: Vec::new(),
    };
    if !process.locations.is_empty() {
        // layout-rs asserts its invariants; should one fail on some graph,
        // the picture is not drawn rather than the caller brought down.
        catch_unwind(AssertUnwindSafe(|| {
            graph.do_it(false, false, false, &mut backend);
        }))
        .map_err(|_| DrawError::Layout {
            process: process.name.clone(),
        })?;
    }
    backend.finish();
    if !backend.min.x.is_finite() {
        backend.min = Point::zero();
        backend.max = Point::zero();
    }
    Ok(Drawing {
        width: backend.max.x - backend.min.x,
        height: backend.max.y - backend.min.y,
        min: backend.min,
        body: backend.out,
    })
}

/// The label text layout-rs sizes an edge's label box by: the marker and
/// edge index, then the lines, then empty lines so that the box is as tall
/// as the drawn lines.
fn label_for_layout(e: usize, lines: &[Line]) -> String {
    if lines.is_empty() {
        return String::new();
    }
    let mut text = format!("{LABEL_START}{e}{LABEL_END}");
    for (i, line) in lines.iter().enumerate() {
        if i > 0 {
            text.push('\n');
        }
        text.push_str(line.text());
    }
    let needed = (lines.len() as f64 * LINE / LAYOUT_FONT as f64).ceil() as usize;
    for _ in lines.len()..needed {
        text.push_str("\n.");
    }
    text
}

fn look() -> StyleAttr {
    StyleAttr::new(Color::fast("black"), 1, None, 0, LAYOUT_FONT)
}

/// Receives layout-rs's placed shapes and writes them as SVG.
struct Backend {
    p: usize,
    out: String,
    min: Point,
    max: Point,
    shapes: Vec<LocationShape>,
    labels: Vec<Vec<Line>>,
    /// Edge labels placed by layout-rs (by edge index), drawn by [`Backend::finish`].
    pending: Vec<(usize, Point)>,
}

impl Backend {
    /// Draws the edge labels where layout-rs placed them: layout-rs routes
    /// each edge along the right side of its label's box, so the text,
    /// centred on the box, ends just left of its edge.
    fn finish(&mut self) {
        for (e, at) in std::mem::take(&mut self.pending) {
            let Some(lines) = self.labels.get(e) else {
                continue;
            };
            let lines: Vec<(&'static str, String)> = lines
                .iter()
                .map(|line| (line.class(), line.text().to_string()))
                .collect();
            let borrowed: Vec<(&str, &str)> = lines.iter().map(|(c, t)| (*c, t.as_str())).collect();
            let _ = writeln!(self.out, "<g class=\"label\" id=\"t-{}-{e}\">", self.p);
            self.lines(at, &borrowed);
            self.out.push_str("</g>\n");
        }
    }

    fn grow(&mut self, lo: Point, hi: Point) {
        self.min = Point::new(self.min.x.min(lo.x), self.min.y.min(lo.y));
        self.max = Point::new(self.max.x.max(hi.x), self.max.y.max(hi.y));
    }

    /// Lines of text centred on `center`, each in its class's colour.
    fn lines(&mut self, center: Point, lines: &[(&str, &str)]) {
        let top = center.y - lines.len() as f64 * LINE / 2.0;
        for (i, (class, line)) in lines.iter().enumerate() {
            let y = top + (i as f64 + 0.8) * LINE;
            svg::text(&mut self.out, center.x, y, class, "middle", line);
            let half = text_width(line) / 2.0;
            self.grow(
                Point::new(center.x - half, y - LINE),
                Point::new(center.x + half, y + 4.0),
            );
        }
    }
}

/// The (process, index) in an id `x-P-I`.
fn parse_id(properties: &Option<String>) -> Option<usize> {
    properties.as_deref()?.rsplit('-').next()?.parse().ok()
}

impl RenderBackend for Backend {
    fn draw_rect(
        &mut self,
        _xy: Point,
        _size: Point,
        _look: &StyleAttr,
        _properties: Option<String>,
        _clip: Option<ClipHandle>,
    ) {
        // Only records and debug boxes are rectangles; neither is drawn.
    }

    fn draw_line(&mut self, _: Point, _: Point, _: &StyleAttr, _: Option<String>) {
        // Only debug drawing uses lines.
    }

    fn draw_circle(
        &mut self,
        xy: Point,
        size: Point,
        _look: &StyleAttr,
        properties: Option<String>,
    ) {
        let Some(l) = parse_id(&properties) else {
            return;
        };
        let Some(shape) = self.shapes.get(l) else {
            return;
        };
        let (name, kind, initial) = (shape.name.clone(), shape.kind, shape.initial);
        let lines: Vec<(&'static str, String)> = shape
            .lines
            .iter()
            .map(|line| (line.class(), line.text().to_string()))
            .collect();
        let class = match kind {
            LocationKind::Normal => "",
            LocationKind::Urgent => " urgent",
            LocationKind::Committed => " committed",
        };
        let initial = if initial { " initial" } else { "" };
        let (rx, ry) = (size.x / 2.0, size.y / 2.0);
        let _ = writeln!(
            self.out,
            "<ellipse id=\"l-{}-{l}\" class=\"loc{class}{initial}\" cx=\"{:.1}\" cy=\"{:.1}\" \
             rx=\"{rx:.1}\" ry=\"{ry:.1}\"><title>{}</title></ellipse>",
            self.p,
            xy.x,
            xy.y,
            escape(&name)
        );
        self.grow(
            Point::new(xy.x - rx - 2.0, xy.y - ry - 2.0),
            Point::new(xy.x + rx + 2.0, xy.y + ry + 2.0),
        );
        let mark = match kind {
            LocationKind::Normal => None,
            LocationKind::Urgent => Some("U"),
            LocationKind::Committed => Some("C"),
        };
        if let Some(mark) = mark {
            svg::text(
                &mut self.out,
                xy.x - rx * 0.72,
                xy.y - ry * 0.55,
                "kind",
                "middle",
                mark,
            );
        }
        let mut all: Vec<(&str, &str)> = vec![("name", name.as_str())];
        all.extend(lines.iter().map(|(c, t)| (*c, t.as_str())));
        self.lines(xy, &all);
    }

    fn draw_text(&mut self, xy: Point, text: &str, _look: &StyleAttr) {
        // Edge labels are drawn after the edges (layout-rs draws the nodes
        // first), so that their halo hides the lines that cross them.
        let Some(rest) = text.strip_prefix(LABEL_START) else {
            return;
        };
        if let Some(e) = rest
            .split(LABEL_END)
            .next()
            .and_then(|n| n.parse::<usize>().ok())
        {
            self.pending.push((e, xy));
        }
    }

    fn draw_arrow(
        &mut self,
        path: &[(Point, Point)],
        dashed: bool,
        head: (bool, bool),
        _look: &StyleAttr,
        properties: Option<String>,
        _text: &str,
    ) {
        let (Some(first), Some(second)) = (path.first(), path.get(1)) else {
            return;
        };
        for (a, b) in path {
            self.grow(
                Point::new(a.x.min(b.x), a.y.min(b.y)),
                Point::new(a.x.max(b.x), a.y.max(b.y)),
            );
        }
        // layout-rs's path: the exit vector from the first point, then the
        // entry vector of each following point (a smooth cubic Bézier).
        let mut d = format!(
            "M {:.1} {:.1} C {:.1} {:.1}, {:.1} {:.1}, {:.1} {:.1}",
            first.0.x,
            first.0.y,
            first.1.x,
            first.1.y,
            second.0.x,
            second.0.y,
            second.1.x,
            second.1.y
        );
        for (a, b) in path.iter().skip(2) {
            let _ = write!(d, " S {:.1} {:.1}, {:.1} {:.1}", a.x, a.y, b.x, b.y);
        }
        let id = properties.unwrap_or_default();
        let dash = if dashed {
            " stroke-dasharray=\"5,5\""
        } else {
            ""
        };
        let end = if head.1 {
            " marker-end=\"url(#arrow)\""
        } else {
            ""
        };
        let _ = writeln!(
            self.out,
            "<path id=\"{}\" class=\"edge\" d=\"{d}\"{dash}{end}/>",
            escape(&id)
        );
    }

    fn create_clip(&mut self, _xy: Point, _size: Point, _rounded_px: usize) -> ClipHandle {
        0
    }
}
