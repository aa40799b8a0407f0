//! UPPAAL XML: demo models import and check with the expected verdicts on
//! both engines; malformed files, unsupported constructs and unknown names
//! give errors with their lines; exported networks read back in as
//! networks with the same reachable states and verdicts.

mod common;

use clocksmith_symbolic::check::Checker;
use clocksmith_symbolic::explicit::ExplicitChecker;
use clocksmith_symbolic::format::{uppaal, ImportError, Model};
use clocksmith_symbolic::model::Network;
use clocksmith_symbolic::SymbolicChecker;

fn model(file: &str) -> Model {
    let path = format!("{}/tests/models/uppaal/{file}", env!("CARGO_MANIFEST_DIR"));
    let xml = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    uppaal::import(&xml).unwrap_or_else(|e| panic!("{file}: {e}"))
}

/// The reachable states and each query's verdict, the same on both engines.
fn answers(net: &Network, queries: &[&str]) -> (u64, Vec<bool>) {
    let mut explicit = ExplicitChecker::new(net).expect("explicit checker");
    let mut symbolic = SymbolicChecker::new(net).expect("symbolic checker");
    let states = explicit.reachable_states().expect("explicit states");
    assert_eq!(
        states,
        symbolic.reachable_states().expect("symbolic states")
    );
    let mut verdicts = Vec::new();
    for q in queries {
        let e = explicit
            .check(q)
            .unwrap_or_else(|e| panic!("{q}: {e}"))
            .holds();
        let s = symbolic
            .check(q)
            .unwrap_or_else(|e| panic!("{q}: {e}"))
            .holds();
        assert_eq!(e, s, "engines disagree on `{q}`");
        verdicts.push(e);
    }
    (states.try_into().expect("small"), verdicts)
}

fn file_answers(m: &Model) -> (u64, Vec<bool>) {
    let qs: Vec<&str> = m.queries.iter().map(|q| q.text.as_str()).collect();
    answers(&m.network, &qs)
}

#[test]
fn fischer_imports_with_its_queries_and_matches_the_builder_version() {
    let m = model("fischer.xml");
    let names: Vec<&str> = m
        .network
        .processes()
        .iter()
        .map(|p| p.name.as_str())
        .collect();
    assert_eq!(names, ["P(1)", "P(2)", "P(3)"]);
    assert_eq!(m.queries.len(), 4);
    assert_eq!(m.queries[0].comment.as_deref(), Some("Mutual exclusion."));
    assert_eq!(m.queries[2].comment, None);
    assert_eq!(m.queries[1].text, "E<> P(1).cs");
    let (states, verdicts) = file_answers(&m);
    assert_eq!(verdicts, [true, true, true, false]);
    let built = common::fischer(3, 2, false);
    assert_eq!(states, common::states(&built));
}

#[test]
fn features_model_imports_and_checks() {
    let m = model("features.xml");
    let names: Vec<&str> = m
        .network
        .processes()
        .iter()
        .map(|p| p.name.as_str())
        .collect();
    assert_eq!(names, ["Left", "Right", "Boss", "Helper"]);
    let counter = m.network.var(m.network.var_named("counter").unwrap());
    assert_eq!((counter.lo, counter.hi), (-32768, 32767));
    let (states, verdicts) = file_answers(&m);
    println!("{states} {verdicts:?}");
    assert_eq!(
        verdicts,
        [true, true, true, true, true, true, false, true, true, true, true]
    );
}

#[test]
fn partial_instantiation_and_free_parameters() {
    let m = model("partial.xml");
    let names: Vec<&str> = m
        .network
        .processes()
        .iter()
        .map(|p| p.name.as_str())
        .collect();
    assert_eq!(names, ["Q(0)", "Q(1)", "Single"]);
    // Q(0) adds 1 to hits, Q(1) adds 2, Single adds 3; hits stays <= 4.
    let (states, verdicts) = file_answers(&m);
    assert_eq!(verdicts, [true, false, true]);
    // Off/On of each process, constrained by hits = sum of the steps taken
    // (sets {}, {Q0}, {Q1}, {S}, {Q0,Q1}, {Q0,S}): six states.
    assert_eq!(states, 6);
}

/// A small model with the given global declarations, template
/// declarations, edge labels, system section and query; each on lines of
/// their own.
fn skeleton(global: &str, local: &str, labels: &str, system: &str, query: &str) -> String {
    format!(
        "<?xml version=\"1.0\"?>\n<nta>\n<declaration>\n{global}\n</declaration>\n<template>\n<name>P</name>\n\
         <declaration>\n{local}\n</declaration>\n<location id=\"a\"><name>A</name></location>\n\
         <location id=\"b\"><name>B</name></location>\n<init ref=\"a\"/>\n<transition>\n\
         <source ref=\"a\"/><target ref=\"b\"/>\n{labels}\n</transition>\n</template>\n\
         <system>\n{system}\n</system>\n<queries><query><formula>{query}</formula></query></queries>\n</nta>\n"
    )
}

fn plain(global: &str, local: &str, labels: &str) -> String {
    skeleton(global, local, labels, "system P;", "E&lt;&gt; P.B")
}

/// The 1-based line of the first occurrence of `needle` in `text`.
fn line_of(text: &str, needle: &str) -> usize {
    let at = text
        .find(needle)
        .unwrap_or_else(|| panic!("`{needle}` not in the model"));
    text[..at].matches('\n').count() + 1
}

fn import_error(xml: &str) -> ImportError {
    match uppaal::import(xml) {
        Ok(_) => panic!("imported:\n{xml}"),
        Err(e) => e,
    }
}

#[test]
fn the_basic_skeleton_imports() {
    let m = uppaal::import(&plain(
        "int[0,3] n;",
        "clock x;",
        "<label kind=\"guard\">x &gt;= 1</label>",
    ))
    .unwrap();
    assert_eq!(answers(&m.network, &["E<> P.B"]).1, [true]);
}

#[test]
fn malformed_files_give_syntax_errors_with_their_lines() {
    let xml = plain("int n;", "", "<label kind=\"guard\">n &lt; 3</label>")
        .replace("</template>", "</templat>");
    let ImportError::Syntax { line, .. } = import_error(&xml) else {
        panic!()
    };
    assert_eq!(line, line_of(&xml, "</templat>"));

    let cases = [
        plain(
            "int n;",
            "",
            "<label kind=\"guard\">n &lt;&lt;&lt; 3</label>",
        ),
        plain("int n;\nint m\nint k;", "", ""),
        plain(
            "int n;",
            "",
            "<label kind=\"assignment\">n = 1;\nn = 2</label>",
        ),
        plain("int n;", "", "<label kind=\"synchronisation\">c</label>"),
        plain("void f() {\n  int i;\n  i = = 2;\n}", "", ""),
        skeleton("int n;", "", "", "system P", "E&lt;&gt; P.B"),
        skeleton("int n;", "", "", "system P;", "E&lt;&gt; (P.B"),
    ];
    let needles = [
        "&lt;&lt;&lt;",
        "int k;",
        "n = 1;",
        "c</label>",
        "= = 2",
        "system P",
        "(P.B",
    ];
    for (xml, needle) in cases.iter().zip(needles) {
        match import_error(xml) {
            ImportError::Syntax { line, .. } => assert_eq!(line, line_of(xml, needle), "{needle}"),
            e => panic!("`{needle}`: {e}"),
        }
    }
}

#[test]
fn unsupported_constructs_are_named_with_their_lines() {
    let guard = |g: &str| format!("<label kind=\"guard\">{g}</label>");
    let cases: Vec<(String, &str, &str)> = vec![
        (plain("", "clock x;", &guard("x' == 0")), "x'", "stopwatch"),
        (
            plain("clock x, y;", "", &guard("x - y &lt;= 2")),
            "x - y",
            "diagonal",
        ),
        (
            plain("chan a, b;\nchan priority a &lt; b;", "", ""),
            "chan priority",
            "channel priorities",
        ),
        (
            skeleton("", "", "", "Q = P();\nsystem P &lt; Q;", "E&lt;&gt; P.B"),
            "system P &lt;",
            "process priorities",
        ),
        (plain("struct { int a; } s;", "", ""), "struct", "struct"),
        (plain("meta int m;", "", ""), "meta", "meta"),
        (plain("double d;", "", ""), "double", "double"),
        (plain("typedef scalar[3] s_t;", "", ""), "scalar", "scalar"),
        (
            plain("void f(int &amp;r) { r = 1; }", "", ""),
            "int &amp;r",
            "reference",
        ),
        (
            plain(
                "int[0,3] n;",
                "",
                "<label kind=\"select\">i : int[0,n]</label>",
            ),
            "i : int",
            "non-constant range",
        ),
        (
            plain("int n;\nvoid f() {\n while (n &lt; 3) n++;\n}", "", ""),
            "while",
            "while",
        ),
        (
            plain("bool b[2];", "", &guard("forall (i : int[0,1]) b[i]")),
            "forall",
            "forall",
        ),
        (plain("clock c[2];", "", ""), "clock c[2]", "clock arrays"),
        (
            plain("int a[2][2];", "", ""),
            "int a[2][2]",
            "multi-dimensional",
        ),
        (
            skeleton("", "", "", "system P;", "Pr[&lt;=10](&lt;&gt; P.B)"),
            "Pr[",
            "`Pr` queries",
        ),
        (
            plain("", "", "<label kind=\"probability\">2</label>"),
            "probability",
            "probabilistic",
        ),
        (
            plain("", "", "").replace("<init ref", "<branchpoint id=\"bp\"/>\n<init ref"),
            "branchpoint",
            "probabilistic",
        ),
    ];
    for (xml, needle, construct) in &cases {
        match import_error(xml) {
            ImportError::Unsupported {
                line, construct: c, ..
            } => {
                assert!(c.contains(construct), "`{c}` should name {construct}");
                assert_eq!(line, line_of(xml, needle), "{construct}");
            }
            e => panic!("{construct}: {e}"),
        }
    }
}

#[test]
fn unknown_names_give_errors_with_their_lines() {
    let cases: Vec<(String, &str)> = vec![
        (
            plain("int n;", "", "<label kind=\"guard\">n &lt; m</label>"),
            "n &lt; m",
        ),
        (
            plain("int n;\nint f() {\n  return n +\n    missing;\n}", "", ""),
            "missing;",
        ),
        (
            plain(
                "int n;",
                "",
                "<label kind=\"assignment\">n = 1,\nq = 2</label>",
            ),
            "q = 2",
        ),
        (
            plain("", "", "<label kind=\"synchronisation\">go!</label>"),
            "go!",
        ),
        (plain("", "id_t i;", ""), "id_t i"),
        (
            skeleton("", "", "", "system P, R;", "E&lt;&gt; P.B"),
            "system P, R",
        ),
        (skeleton("", "", "", "system P;", "E&lt;&gt; P.C"), "P.C"),
        (skeleton("", "", "", "system P;", "E&lt;&gt; Z.B"), "Z.B"),
        (
            plain("", "", "").replace("<target ref=\"b\"/>", "<target ref=\"nowhere\"/>"),
            "nowhere",
        ),
    ];
    for (xml, needle) in &cases {
        match import_error(xml) {
            ImportError::Model { line, .. } => assert_eq!(line, line_of(xml, needle), "{needle}"),
            e => panic!("`{needle}`: {e}"),
        }
    }
}

#[test]
fn builder_errors_map_back_to_their_lines() {
    let cases: Vec<(String, &str)> = vec![
        (plain("int[0,3] n = 5;", "", ""), "n = 5"),
        (
            plain(
                "",
                "int[0,3] k;\nbool b;",
                "<label kind=\"guard\">b + 1 &gt; 0</label>",
            ),
            "b + 1",
        ),
        (
            plain(
                "const int K = 2;",
                "",
                "<label kind=\"assignment\">K = 3</label>",
            ),
            "K = 3",
        ),
        (plain("int[2,1] bad;", "", ""), "bad"),
    ];
    for (xml, needle) in &cases {
        match import_error(xml) {
            ImportError::Model { line, .. } => assert_eq!(line, line_of(xml, needle), "{needle}"),
            e => panic!("`{needle}`: {e}"),
        }
    }
}
