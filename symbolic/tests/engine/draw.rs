//! Pictures (`draw`): the automata and the timelines are well-formed SVG
//! that shows every location, every label and every process; the report
//! names every query and embeds every trace. (The report's script is tested
//! in a browser by the command line's tests.)

use clocksmith_symbolic::check::{Checker, TraceKind};
use clocksmith_symbolic::draw::{report, ReportQuery};
use clocksmith_symbolic::explicit::ExplicitChecker;
use clocksmith_symbolic::model::{ChannelKind, Network, NetworkBuilder};
use clocksmith_symbolic::semantics::Transition;
use clocksmith_symbolic::testing::{gen_case, GenConfig};
use std::collections::BTreeSet;

/// A sender and a receiver: a select, guards, syncs, updates, an
/// invariant, urgent and committed locations, a self-loop, two parallel edges.
fn handshake() -> Network {
    let mut b = NetworkBuilder::new();
    b.channel("req", ChannelKind::BINARY);
    b.channel("ack", ChannelKind::BINARY);
    b.int("sent", 0, 3, 0)
        .int("got", 0, 9, 0)
        .boolean("busy", false);
    let s = b.automaton("Sender");
    s.clock("x");
    s.location("Idle").initial().invariant("x <= 4");
    s.location("Waiting");
    s.location("Done").urgent();
    s.edge("Idle", "Waiting")
        .select("v", 1, 3)
        .guard("x >= 1 && sent < 3")
        .sync("req!")
        .update("sent = sent + 1; got = v");
    s.edge("Waiting", "Idle").sync("ack?").update("x = 0");
    s.edge("Waiting", "Idle").guard("sent == 3").update("x = 0");
    s.edge("Idle", "Done").guard("sent == 3");
    s.edge("Done", "Done").update("busy = false");
    let r = b.automaton("Receiver");
    r.location("Ready").initial();
    r.location("Got").committed();
    r.edge("Ready", "Got").sync("req?").update("busy = true");
    r.edge("Got", "Ready").sync("ack!").update("busy = false");
    b.build().expect("the handshake builds")
}

fn parse(svg: &str) -> roxmltree::Document<'_> {
    roxmltree::Document::parse(svg).unwrap_or_else(|e| panic!("not well-formed XML ({e}):\n{svg}"))
}

/// Every text of the picture.
fn texts(doc: &roxmltree::Document<'_>) -> Vec<String> {
    doc.descendants()
        .filter(|n| n.has_tag_name("text"))
        .filter_map(|n| n.text().map(str::to_string))
        .collect()
}

fn with_class<'a>(
    doc: &'a roxmltree::Document<'a>,
    tag: &'a str,
    class: &'a str,
) -> impl Iterator<Item = roxmltree::Node<'a, 'a>> {
    doc.descendants().filter(move |n| {
        n.has_tag_name(tag)
            && n.attribute("class")
                .is_some_and(|c| c.split(' ').any(|w| w == class))
    })
}

#[test]
fn the_automata_show_every_location_and_label() {
    let net = handshake();
    let svg = net.to_svg().expect("draws");
    let doc = parse(&svg);
    let texts = texts(&doc);
    for expected in [
        "Sender",
        "Receiver",
        "Idle",
        "Waiting",
        "Done",
        "Ready",
        "Got",
        "Sender.x <= 4",
        "v : 1..3",
        "Sender.x >= 1 && sent < 3",
        "req!",
        "req?",
        "ack!",
        "ack?",
        "sent = sent + 1, got = v",
        "Sender.x = 0",
        "sent == 3",
        "busy = false",
        "busy = true",
        "U",
        "C",
    ] {
        assert!(
            texts
                .iter()
                .any(|t| t == expected || t.starts_with(&format!("{expected} ("))),
            "no text `{expected}` in the picture; the texts are {texts:?}"
        );
    }
    for (p, process) in net.processes().iter().enumerate() {
        for l in 0..process.locations.len() {
            let id = format!("l-{p}-{l}");
            assert!(
                doc.descendants().any(|n| n.attribute("id") == Some(&id)),
                "no shape {id}"
            );
        }
        for e in 0..process.edges.len() {
            let id = format!("e-{p}-{e}");
            let path = doc
                .descendants()
                .find(|n| n.attribute("id") == Some(&id))
                .unwrap_or_else(|| panic!("no arrow {id}"));
            assert!(path.attribute("d").is_some_and(|d| d.starts_with('M')));
        }
    }
    // The initial locations, the urgent and the committed one are marked.
    assert_eq!(with_class(&doc, "ellipse", "initial").count(), 2);
    assert_eq!(with_class(&doc, "ellipse", "urgent").count(), 1);
    assert_eq!(with_class(&doc, "ellipse", "committed").count(), 1);
}

#[test]
fn fischer_is_drawn_per_process() {
    let net = clocksmith_symbolic::models::fischer(3, 2, false).expect("builds");
    let doc_text = net.to_svg().expect("draws");
    let doc = parse(&doc_text);
    assert_eq!(with_class(&doc, "g", "process").count(), 3);
    assert_eq!(with_class(&doc, "ellipse", "loc").count(), 12);
    assert_eq!(with_class(&doc, "path", "edge").count(), 15);
}

/// The layout library is given random networks of every kind the
/// generator makes (one location or many, self-loops, parallel edges,
/// selects, channel arrays): each is drawn, well-formed.
#[test]
fn random_networks_are_drawn() {
    let config = GenConfig::default();
    let mut drawn = 0;
    for seed in 0..150 {
        let Ok(net) = gen_case(seed, &config).net.build() else {
            continue;
        };
        let svg = net.to_svg().unwrap_or_else(|e| panic!("seed {seed}: {e}"));
        let doc = parse(&svg);
        let edges: usize = net.processes().iter().map(|p| p.edges.len()).sum();
        assert_eq!(
            with_class(&doc, "path", "edge").count(),
            edges,
            "seed {seed}"
        );
        drawn += 1;
    }
    assert!(drawn > 100, "only {drawn} random networks built");
}

#[test]
fn a_process_without_edges_is_drawn() {
    let mut b = NetworkBuilder::new();
    b.automaton("Lonely").location("Here").initial();
    let net = b.build().expect("builds");
    let svg = net.to_svg().expect("draws");
    assert!(texts(&parse(&svg)).contains(&"Here".to_string()));
}

#[test]
fn the_timeline_has_a_lane_per_process_and_a_plot_per_changed_variable() {
    let net = handshake();
    let v = ExplicitChecker::new(&net)
        .expect("checker")
        .check("E<> Sender.Done && got == 3")
        .expect("checks");
    let Some((TraceKind::Witness, trace)) = &v.trace else {
        panic!("a witness: {v}")
    };
    let svg = trace.to_svg(&net);
    let doc = parse(&svg);
    assert_eq!(with_class(&doc, "rect", "lane").count(), 2);
    // The variables that change (all three here) are plotted.
    assert_eq!(with_class(&doc, "polyline", "plot").count(), 3);
    // The columns cover every state of the trace once, in order.
    let mut covered = Vec::new();
    for c in with_class(&doc, "rect", "column") {
        let first: usize = c.attribute("data-first").unwrap().parse().unwrap();
        let last: usize = c.attribute("data-last").unwrap().parse().unwrap();
        covered.extend(first..=last);
    }
    assert_eq!(covered, (0..=trace.steps.len()).collect::<Vec<_>>());
    // One arrow per receiver of each synchronisation, labelled with its channel.
    let syncs = trace
        .steps
        .iter()
        .filter(|(t, _)| {
            matches!(
                t,
                Transition::Action {
                    channel: Some(_),
                    ..
                }
            )
        })
        .count();
    assert!(syncs >= 6, "the witness synchronises three times each way");
    assert_eq!(with_class(&doc, "line", "message").count(), syncs);
    let texts = texts(&doc);
    let channels: BTreeSet<&str> = texts
        .iter()
        .map(String::as_str)
        .filter(|t| *t == "req" || *t == "ack")
        .collect();
    assert_eq!(channels, BTreeSet::from(["ack", "req"]));
    // Each lane shows the locations it visits (the wide enough ones by
    // name, every one in a tooltip).
    let titles: BTreeSet<&str> = doc
        .descendants()
        .filter(|n| n.has_tag_name("title"))
        .filter_map(|n| n.text())
        .collect();
    for name in ["Idle", "Waiting", "Done", "Ready", "Got"] {
        assert!(titles.contains(name), "no segment of {name}: {titles:?}");
    }
}

#[test]
fn the_report_names_every_query_and_embeds_every_trace() {
    let net = handshake();
    let mut checker = ExplicitChecker::new(&net).expect("checker");
    let queries = ["E<> Sender.Done && got == 3", "A[] sent < 3", "sup: got"];
    let mut rows: Vec<ReportQuery> = queries
        .iter()
        .map(|q| ReportQuery::Checked(Box::new(checker.check(q).expect("checks"))))
        .collect();
    rows.push(ReportQuery::Failed {
        query: "E<> nonsense".into(),
        message: "bad query: no `nonsense`".into(),
    });
    let html = report(&net, "handshake <test>", &rows).expect("reports");
    assert!(html.starts_with("<!DOCTYPE html>"));
    assert!(html.contains("<title>clocksmith: handshake &lt;test&gt;</title>"));
    for q in [
        "E&lt;&gt; Sender.Done &amp;&amp; got == 3",
        "A[] sent &lt; 3",
        "sup: got",
        "E&lt;&gt; nonsense",
    ] {
        assert!(
            html.contains(&format!("<code>{q}</code>")),
            "no row for {q}"
        );
    }
    // A witness, a counterexample and the value's witness: three traces,
    // each a section with its timeline, and the automata once.
    assert_eq!(html.matches("<section class=\"trace\"").count(), 3);
    assert_eq!(html.matches("<svg ").count(), 4);
    assert!(html.contains("bad query: no `nonsense`"));
    // Nothing is loaded from elsewhere.
    assert!(
        !html.contains("http://")
            || html.matches("http://").count()
                == html.matches("xmlns=\"http://www.w3.org/2000/svg\"").count()
    );
    assert!(!html.contains("https://"));
    assert!(!html.contains("<script src"));
}
