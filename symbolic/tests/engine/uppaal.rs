//! UPPAAL XML: demo models import and check with the expected verdicts on
//! both engines; malformed files, unsupported constructs and unknown names
//! give errors with their lines; exported networks read back in as
//! networks with the same reachable states and verdicts.

use crate::common;
use clocksmith_symbolic::check::Checker;
use clocksmith_symbolic::explicit::ExplicitChecker;
use clocksmith_symbolic::format::{uppaal, ImportError, Model};
use clocksmith_symbolic::model::Network;
use clocksmith_symbolic::symbolic::SymbolicChecker;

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
    // Both engines agree on it (see `answers`).
    assert_eq!(states, 29_912);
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

#[test]
fn quantifiers_import_and_check_as_their_expansions() {
    let m = model("quantifiers.xml");
    let texts: Vec<&str> = m.queries.iter().map(|q| q.text.as_str()).collect();
    // A query over a typedef is kept with the typedef's bounds, since the
    // network knows no typedefs; the others as the file has them.
    assert_eq!(
        texts[0],
        "A[] forall (i : int[0, N - 1]) forall (j : int[0, N - 1]) b[i] and j < i imply b[j]"
    );
    assert_eq!(texts[2], "E<> P.Done && total == 3");
    assert!(
        m.queries.iter().all(|q| q.is_checkable()),
        "{:?}",
        m.queries
    );
    let (states, verdicts) = file_answers(&m);
    assert_eq!(verdicts, [true, false, true, true, true, false, true]);
    // Each quantified query, written out by hand, has the same verdict on
    // both engines.
    let ids = || 0..3;
    let forall_pairs: Vec<String> = ids()
        .flat_map(|i| ids().map(move |j| format!("(b[{i}] && {j} < {i} imply b[{j}])")))
        .collect();
    let some = |f: &dyn Fn(i64) -> String, sep: &str| {
        ids()
            .map(|i| format!("({})", f(i)))
            .collect::<Vec<_>>()
            .join(sep)
    };
    let count = some(&|i| format!("b[{i}] ? 1 : 0"), " + ");
    let expanded = [
        format!("A[] {}", forall_pairs.join(" && ")),
        format!("E<> {}", some(&|i| format!("b[{i}] && !b[0]"), " || ")),
        "E<> P.Done && total == 3".to_string(),
        "E<> total == 6".to_string(),
        format!("A[] P.Done imply ({count}) == 3"),
        format!("A[] ({count}) <= 2"),
        "E<> true".to_string(),
    ];
    let expanded: Vec<&str> = expanded.iter().map(String::as_str).collect();
    let (expanded_states, expanded_verdicts) = answers(&m.network, &expanded);
    assert_eq!(expanded_verdicts, verdicts);
    assert_eq!(expanded_states, states);
    // The same network without quantifiers: guards and updates written out.
    let hand = std::fs::read_to_string(format!(
        "{}/tests/models/uppaal/quantifiers.xml",
        env!("CARGO_MANIFEST_DIR")
    ))
    .unwrap()
    .replace(
        "sum (i : id_t) (b[i] ? 1 : 0)",
        "(b[0] ? 1 : 0) + (b[1] ? 1 : 0) + (b[2] ? 1 : 0)",
    )
    .replace(
        "forall (j : int[0,N-1]) j &lt; k imply b[j]",
        "(0 &lt; k imply b[0]) &amp;&amp; (1 &lt; k imply b[1]) &amp;&amp; (2 &lt; k imply b[2])",
    )
    .replace(
        "sum (i : id_t) (b[i] ? i + 1 : 0)",
        "(b[0] ? 1 : 0) + (b[1] ? 2 : 0) + (b[2] ? 3 : 0)",
    )
    .replace(
        "forall (i : id_t) b[i]",
        "b[0] &amp;&amp; b[1] &amp;&amp; b[2]",
    );
    let hand = uppaal::import(&hand).unwrap();
    let (hand_states, hand_verdicts) = answers(&hand.network, &expanded);
    assert_eq!((hand_states, hand_verdicts), (states, verdicts));
}

#[test]
fn quantified_mutual_exclusion_matches_the_pairwise_query() {
    let query = "A[] forall (i : int[1, 3]) forall (j : int[1, 3]) P(i).cs && P(j).cs imply i == j";
    for weak in [false, true] {
        let net = clocksmith_symbolic::models::fischer(3, 2, weak).unwrap();
        let pairwise = clocksmith_symbolic::models::fischer_mutex_query(3);
        let (_, verdicts) = answers(&net, &[query, &pairwise]);
        assert_eq!(verdicts, [!weak, !weak], "weak: {weak}");
    }
    // The demo's query, over a typedef, in an imported model.
    let m = model("fischer.xml");
    let demo = "A[] forall (i : id_t) forall (j : id_t) P(i).cs && P(j).cs imply i == j";
    let xml = std::fs::read_to_string(format!(
        "{}/tests/models/uppaal/fischer.xml",
        env!("CARGO_MANIFEST_DIR")
    ))
    .unwrap()
    .replace("A[] not (P(1).cs and P(2).cs)", &demo.replace('&', "&amp;"));
    let imported = uppaal::import(&xml).unwrap();
    assert!(
        imported.queries[0].is_checkable(),
        "{:?}",
        imported.queries[0]
    );
    let (_, verdicts) = file_answers(&imported);
    assert_eq!(verdicts, file_answers(&m).1);
    assert!(verdicts[0]);
}

#[test]
fn quantifiers_over_unknown_types_and_variable_bounds_are_errors() {
    let guard = |g: &str| format!("<label kind=\"guard\">{g}</label>");
    let xml = plain("bool b[2];", "", &guard("forall (i : nope_t) b[i]"));
    match import_error(&xml) {
        ImportError::Model { line, error } => {
            assert_eq!(line, line_of(&xml, "nope_t"));
            assert!(
                error.to_string().contains("unknown type `nope_t`"),
                "{error}"
            );
        }
        e => panic!("{e}"),
    }
    let xml = plain(
        "bool b[2];
int[0,1] n;",
        "",
        &guard("exists (i : int[0,n]) b[i]"),
    );
    let e = import_error(&xml).to_string();
    assert!(e.contains("the bound `n` is not a constant"), "{e}");
    assert!(e.contains("exists (i : int[0, n]) b[i]"), "{e}");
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
    ];
    let needles = [
        "&lt;&lt;&lt;",
        "int k;",
        "n = 1;",
        "c</label>",
        "= = 2",
        "system P",
    ];
    // Columns count the file's characters, entities as written.
    let ImportError::Syntax { column, .. } = import_error(&cases[0]) else {
        panic!()
    };
    let guard_line = cases[0]
        .lines()
        .nth(line_of(&cases[0], "&lt;&lt;&lt;") - 1)
        .unwrap();
    // `<<` is a shift: the third `<` is the one out of place.
    assert_eq!(
        column,
        guard_line.find("&lt;&lt;&lt;").unwrap() + 1 + 2 * "&lt;".len()
    );
    for (xml, needle) in cases.iter().zip(needles) {
        match import_error(xml) {
            ImportError::Syntax { line, .. } => assert_eq!(line, line_of(xml, needle), "{needle}"),
            e => panic!("`{needle}`: {e}"),
        }
    }
}

#[test]
fn meta_variables_are_ordinary_variables() {
    let xml = plain(
        "meta int[0,3] m;\nmeta bool seen;\nmeta int free;",
        "",
        "<label kind=\"guard\">m == 0 &amp;&amp; !seen</label>\n\
         <label kind=\"assignment\">m = 2, seen = true, free = m + 1</label>",
    );
    let m = uppaal::import(&xml).unwrap();
    let (states, verdicts) = answers(
        &m.network,
        &[
            "E<> P.B && m == 2 && seen && free == 3",
            "A[] (P.A imply m == 0 && !seen)",
            "E<> P.B && m != 2",
        ],
    );
    assert_eq!(states, 2);
    assert_eq!(verdicts, [true, true, false]);
}

#[test]
fn constant_booleans_are_replaced_by_their_values() {
    let model = |flag: &str| {
        plain(
            &format!(
                "const bool FLAG = {flag};\nconst bool OFF = !FLAG;\n\
                 const int N = FLAG ? 2 : 3;\nint[0,5] n;\n\
                 bool on() {{ return FLAG &amp;&amp; !OFF; }}"
            ),
            "",
            "<label kind=\"guard\">on() &amp;&amp; (FLAG || OFF)</label>\n\
             <label kind=\"assignment\">n = N</label>",
        )
    };
    let on = uppaal::import(&model("true")).unwrap();
    assert_eq!(
        answers(&on.network, &["E<> P.B", "E<> P.B && n == 2"]).1,
        [true, true]
    );
    let off = uppaal::import(&model("1 > 2")).unwrap();
    assert_eq!(answers(&off.network, &["E<> P.B"]).1, [false]);
    let queried = uppaal::import(&skeleton(
        "const bool FLAG = true;",
        "",
        "",
        "system P;",
        "E&lt;&gt; P.B &amp;&amp; FLAG",
    ))
    .unwrap();
    assert_eq!(file_answers(&queried), (2, vec![true]));
    let e = import_error(&plain("int n;\nconst bool B = n > 0;", "", "")).to_string();
    assert!(e.contains("n > 0"), "{e}");
}

#[test]
fn min_and_max_operators_are_calls_of_min_and_max() {
    use clocksmith_symbolic::syntax::{ast::Expr, parse_expr};
    // Looser than `+`, tighter than comparisons, left-associative.
    let max = |a: Expr, b: Expr| Expr::Call("max".into(), vec![a, b]);
    let min = |a: Expr, b: Expr| Expr::Call("min".into(), vec![a, b]);
    assert_eq!(
        parse_expr("1 + 2 >? 3 <? 4 == 3").unwrap(),
        parse_expr("min(max(1 + 2, 3), 4) == 3").unwrap()
    );
    assert_eq!(
        parse_expr("a>?b*2").unwrap(),
        max(parse_expr("a").unwrap(), parse_expr("b * 2").unwrap())
    );
    assert_eq!(
        parse_expr("a <? f(b)").unwrap(),
        min(parse_expr("a").unwrap(), parse_expr("f(b)").unwrap())
    );
    let xml = plain(
        "int[0,9] n = 2;\nint[0,9] m;\nint f() { return n &gt;? 5; }",
        "",
        "<label kind=\"guard\">(n &lt;? 1) == 1 &amp;&amp; f() == 5</label>\n\
         <label kind=\"assignment\">m = n + 4 &gt;? 7 &lt;? 6</label>",
    );
    let m = uppaal::import(&xml).unwrap();
    assert_eq!(
        answers(&m.network, &["E<> P.B && m == 6", "E<> P.B && m != 6"]).1,
        [true, false]
    );
}

#[test]
fn scalars_are_integers_from_zero() {
    let xml = plain(
        "const int N = 3;\ntypedef scalar[N] pid_t;\npid_t p;\nbool seen[pid_t];\nscalar[2] q;",
        "",
        "<label kind=\"select\">i : pid_t</label>\n\
         <label kind=\"guard\">!seen[i] &amp;&amp; q == 0</label>\n\
         <label kind=\"assignment\">p = i, seen[i] = true</label>",
    );
    let m = uppaal::import(&xml).unwrap();
    let (states, verdicts) = answers(
        &m.network,
        &[
            "E<> P.B && p == 2 && seen[2]",
            "A[] p >= 0 && p < N",
            "E<> P.B && p == 3",
            "E<> P.B && p == 1 && !seen[0]",
        ],
    );
    assert_eq!(states, 4);
    assert_eq!(verdicts, [true, true, false, true]);
    let e = import_error(&plain("pid_t p;\ntypedef scalar[3] pid_t;", "", "")).to_string();
    assert!(e.contains("pid_t"), "{e}");
}

#[test]
fn while_do_and_c_for_loops_run_until_their_conditions_fail() {
    // collatz(i) counts the steps to 1: 0, 1, 7, 2, 5, 8 for i = 1..6;
    // digits(3i) is 1 for i <= 3 and 2 above; tri(i) = 0 + 1 + .. + (i-1)
    // with a bound that is a parameter, so a `while` loop; odd(i) counts
    // the odd numbers below 2i with a step of 2: i.
    let global = "int[0,6] n;\nint[0,10] steps;\nint[0,3] d;\nint[0,20] t;\nint[0,6] o;\n\
        int collatz(int v) {\n  int c = 0;\n  while (v != 1) {\n    if (v % 2 == 0) v = v / 2; else v = 3 * v + 1;\n    c++;\n  }\n  return c;\n}\n\
        int digits(int v) {\n  int k = 0;\n  do { v = v / 10; k++; } while (v &gt; 0);\n  return k;\n}\n\
        int tri(int m) {\n  int s = 0;\n  for (int j = 0; j &lt; m; j++) s += j;\n  return s;\n}\n\
        int odd(int m) {\n  int c = 0;\n  int j;\n  for (j = 1; j &lt; 2 * m; j = j + 2) c++;\n  return c;\n}";
    let xml = plain(
        global,
        "",
        "<label kind=\"select\">i : int[1,6]</label>\n\
         <label kind=\"assignment\">n = i, steps = collatz(i), d = digits(3 * i), t = tri(i), o = odd(i)</label>",
    );
    let m = uppaal::import(&xml).unwrap_or_else(|e| panic!("{e}"));
    let (states, verdicts) = answers(
        &m.network,
        &[
            "E<> P.B && n == 3 && steps == 7",
            "A[] P.B imply steps == (n == 1 ? 0 : n == 2 ? 1 : n == 3 ? 7 : n == 4 ? 2 : n == 5 ? 5 : 8)",
            "A[] P.B imply (d == 1) == (n <= 3)",
            "A[] P.B imply 2 * t == n * (n - 1)",
            "A[] P.B imply o == n",
            "E<> P.B && steps == 6",
        ],
    );
    assert_eq!(states, 7);
    assert_eq!(verdicts, [true, true, true, true, true, false]);
}

#[test]
fn a_loop_that_does_not_end_is_a_model_error_naming_its_function() {
    use clocksmith_symbolic::check::CheckError;
    use clocksmith_symbolic::model::MAX_LOOP_ITERATIONS;
    use clocksmith_symbolic::semantics::FaultKind;
    // `spin` changes its local at every iteration, `stuck` changes nothing:
    // both run into the bound, `stuck` only where n > 0.
    for (function, call) in [("spin", "spin()"), ("stuck", "stuck(n)")] {
        let global = "int[0,2] n = 1;\nint[0,1] r;\n\
            int spin() { int c = 0; while (true) c++; return 1; }\n\
            int stuck(int v) { while (v &gt; 0) { v = v; } return 0; }";
        let xml = plain(
            global,
            "",
            &format!("<label kind=\"assignment\">r = {call}</label>"),
        );
        let m = uppaal::import(&xml).unwrap_or_else(|e| panic!("{e}"));
        let want = FaultKind::LoopBound {
            function: Some(function.to_string()),
            bound: MAX_LOOP_ITERATIONS,
        };
        let mut explicit = ExplicitChecker::new(&m.network).expect("explicit checker");
        let mut symbolic = SymbolicChecker::new(&m.network).expect("symbolic checker");
        for (engine, result) in [
            ("explicit", explicit.check("E<> P.B")),
            ("symbolic", symbolic.check("E<> P.B")),
        ] {
            match result {
                Err(CheckError::Fault(report)) => {
                    assert_eq!(report.fault.kind, want, "{engine}");
                    assert!(report.to_string().contains(function), "{engine}: {report}");
                }
                other => panic!("{engine} on {function}: {other:?}"),
            }
        }
    }
}

#[test]
fn bitwise_operators_are_cs_on_both_engines() {
    // x = 5 = 0b0101: for i = 0..3, m = (1 << i) | x is 5, 7, 5, 13 and
    // s = ~i ^ x >> 1 = (-1 - i) ^ 2 is -3, -4, -1, -2.
    let xml = plain(
        "int[0,255] m;\nint[-8,8] s;\nint[0,15] x = 5;",
        "",
        "<label kind=\"select\">i : int[0,3]</label>\n\
         <label kind=\"guard\">(x &amp; 4) != 0</label>\n\
         <label kind=\"assignment\">m = (1 &lt;&lt; i) | x, s = ~i ^ x &gt;&gt; 1</label>",
    );
    let m = uppaal::import(&xml).unwrap_or_else(|e| panic!("{e}"));
    let (states, verdicts) = answers(
        &m.network,
        &[
            "E<> P.B && m == 13 && s == -2",
            "A[] P.B imply (m & 5) == 5",
            "A[] P.B imply s < 0",
            "E<> P.B && m == 9",
            "E<> P.B && s == -1 && m == 5",
        ],
    );
    assert_eq!(states, 5);
    assert_eq!(verdicts, [true, true, true, false, true]);
}

#[test]
fn increments_inside_expressions_take_effect_in_cs_order() {
    // push(v) appends at `len` and counts. The edge pushes 4 and 6 and
    // pops the last one into `top`; then `a[i] = i++`
    // writes the old `i` at the old index, and `j = --k + k` is 2 + 2.
    let global = "int[0,9] list[3];\nint[0,3] len;\nint[0,9] top;\n\
        int[0,9] a[3];\nint[0,3] i = 1;\nint[0,9] j;\nint[0,3] k = 3;\n\
        void push(int v) { list[len++] = v; }";
    let xml = plain(
        global,
        "",
        "<label kind=\"assignment\">push(4), push(6), top = list[--len], a[i] = i++, j = --k + k</label>",
    );
    let m = uppaal::import(&xml).unwrap_or_else(|e| panic!("{e}"));
    let (_, verdicts) = answers(
        &m.network,
        &[
            "E<> P.B && len == 1 && top == 6 && list[0] == 4 && list[1] == 6",
            "E<> P.B && a[1] == 1 && a[2] == 0 && i == 2",
            "E<> P.B && j == 4 && k == 2",
            "E<> P.B && top != 6",
        ],
    );
    assert_eq!(verdicts, [true, true, true, false]);
    let e = import_error(&plain(
        "int[0,9] n;",
        "",
        "<label kind=\"assignment\">n = n++</label>",
    ));
    assert!(e.to_string().contains("undefined"), "{e}");
    let xml = plain(
        "int[0,3] len = 1;\nint[0,9] list[3];\nint pop() {\n  return list[--len];\n}",
        "",
        "",
    );
    match import_error(&xml) {
        ImportError::Unsupported {
            line, construct, ..
        } => {
            assert!(construct.contains("`return`"), "{construct}");
            assert_eq!(line, line_of(&xml, "return list"));
        }
        e => panic!("{e}"),
    }
}

#[test]
fn a_shift_by_a_negative_amount_is_a_model_error() {
    use clocksmith_symbolic::check::CheckError;
    use clocksmith_symbolic::semantics::FaultKind;
    let xml = plain(
        "int[-2,2] k = -1;\nint[0,9] r;",
        "",
        "<label kind=\"assignment\">r = 1 &lt;&lt; k</label>",
    );
    let m = uppaal::import(&xml).unwrap_or_else(|e| panic!("{e}"));
    let mut explicit = ExplicitChecker::new(&m.network).expect("explicit checker");
    let mut symbolic = SymbolicChecker::new(&m.network).expect("symbolic checker");
    for (engine, result) in [
        ("explicit", explicit.check("E<> P.B")),
        ("symbolic", symbolic.check("E<> P.B")),
    ] {
        match result {
            Err(CheckError::Fault(report)) => {
                assert_eq!(
                    report.fault.kind,
                    FaultKind::BadShift { amount: -1 },
                    "{engine}"
                )
            }
            other => panic!("{engine}: {other:?}"),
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
        (plain("double d;", "", ""), "double", "double"),
        (
            plain("const bool T[2] = {true, false};", "", ""),
            "T[2]",
            "`const bool` array",
        ),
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
        (plain("clock c[2];", "", ""), "clock c[2]", "clock arrays"),
        (
            plain("int a[2][2];", "", ""),
            "int a[2][2]",
            "multi-dimensional",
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
        (
            plain("", "", "").replace(
                "<name>P</name>",
                "<name>P</name>\n<parameter>const int pid</parameter>",
            ),
            "system P;",
            "unbounded",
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
        (
            plain("", "", "<label kind=\"assignment\">p = 1</label>").replace(
                "<name>P</name>",
                "<name>P</name>\n<parameter>int[0,1] p</parameter>",
            ),
            "p = 1",
        ),
    ];
    for (xml, needle) in &cases {
        match import_error(xml) {
            ImportError::Model { line, .. } => assert_eq!(line, line_of(xml, needle), "{needle}"),
            e => panic!("`{needle}`: {e}"),
        }
    }
}

// ------------------------------------------------- UPPAAL 3.x and old files

#[test]
fn old_assignments_are_read_as_assignments() {
    // `:=` in an initialiser, a function's `for` and body, an assignment
    // label and an instantiation; `<=` and `==` stay comparisons.
    let xml = skeleton(
        "int[0,9] n := 1;\nvoid f() {\n  int i;\n  for (i := 0; i &lt; 2; i++) n := n + 1;\n}",
        "clock x;",
        "<label kind=\"guard\">x &lt;= 3 &amp;&amp; n == 1</label>\n\
         <label kind=\"assignment\">x := 0, f(), n := n * 2</label>",
        "Q := P();\nsystem Q;",
        "E&lt;&gt; Q.B &amp;&amp; n == 6",
    );
    let m = uppaal::import(&xml).unwrap_or_else(|e| panic!("{e}"));
    let names: Vec<&str> = m
        .network
        .processes()
        .iter()
        .map(|p| p.name.as_str())
        .collect();
    assert_eq!(names, ["Q"]);
    assert_eq!(file_answers(&m).1, [true]);
    let (_, verdicts) = answers(
        &m.network,
        &["E<> n == 3", "E<> n == 2", "A[] (!Q.B || n == 6)"],
    );
    assert_eq!(verdicts, [false, false, true]);
}

#[test]
fn the_separate_instantiation_section_is_read() {
    let with = |insts: &str| {
        skeleton(
            "int[0,9] n;",
            "",
            "<label kind=\"assignment\">n := n + id</label>",
            "system P1, P2;",
            "E&lt;&gt; P1.B &amp;&amp; P2.B &amp;&amp; n == 3",
        )
        .replace(
            "<name>P</name>",
            "<name>P</name>\n<parameter>const int[0,2] id</parameter>",
        )
        .replace(
            "<system>",
            &format!("<instantiation>\n{insts}\n</instantiation>\n<system>"),
        )
    };
    let m = uppaal::import(&with("P1 := P(1);\nP2 = P(2);")).unwrap_or_else(|e| panic!("{e}"));
    let names: Vec<&str> = m
        .network
        .processes()
        .iter()
        .map(|p| p.name.as_str())
        .collect();
    assert_eq!(names, ["P1", "P2"]);
    assert_eq!(file_answers(&m).1, [true]);
    let (states, verdicts) = answers(&m.network, &["E<> n == 2", "E<> n == 4"]);
    assert_eq!(verdicts, [true, false]);
    // A.A, A.B, B.A, B.B, each with its one value of n.
    assert_eq!(states, 4);

    // Errors in the section point at its lines.
    let xml = with("P1 := P(1);\nP2 := Missing(2);");
    match import_error(&xml) {
        ImportError::Model { line, .. } => assert_eq!(line, line_of(&xml, "Missing")),
        e => panic!("{e}"),
    }
    let xml = with("P1 := P(1);\nP2 := P(2)");
    match import_error(&xml) {
        ImportError::Syntax { line, .. } => assert_eq!(line, line_of(&xml, "P2 := P(2)")),
        e => panic!("{e}"),
    }
}

#[test]
fn arrays_sized_by_a_typedef_from_zero_have_one_element_per_value() {
    let xml = skeleton(
        "typedef int[0,2] id_t;\nbool picked[id_t];\nconst int W[id_t] = {3, 1, 2};\nint[0,9] total;",
        "",
        "<label kind=\"guard\">!picked[id]</label>\n\
         <label kind=\"assignment\">picked[id] = true, total += W[id]</label>",
        "system P;",
        "E&lt;&gt; total == 6",
    )
    .replace(
        "<name>P</name>",
        "<name>P</name>\n<parameter>const id_t id</parameter>",
    );
    let m = uppaal::import(&xml).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(m.network.processes().len(), 3);
    assert_eq!(file_answers(&m).1, [true]);
    let (_, verdicts) = answers(
        &m.network,
        &[
            "E<> total == 5",
            "E<> total == 4",
            "E<> total == 7",
            "A[] (P(2).B imply picked[2])",
        ],
    );
    assert_eq!(verdicts, [true, true, false, true]);

    // A typedef not starting at 0 is named, with its line.
    let xml = plain("typedef int[1,3] one_t;\nbool b[one_t];", "", "");
    match import_error(&xml) {
        ImportError::Unsupported {
            line, construct, ..
        } => {
            assert!(construct.contains("sized by a type"), "{construct}");
            assert_eq!(line, line_of(&xml, "b[one_t]"));
        }
        e => panic!("{e}"),
    }
}

// ------------------------------------------------------------- round trips

/// Exports `net` with `queries`, reads the file back, and checks that the
/// network has the same reachable states and the queries the same
/// verdicts, on both engines. Returns the file.
fn round_trip(net: &Network, queries: &[&str]) -> String {
    let xml = uppaal::export(net, queries).unwrap_or_else(|e| panic!("export: {e}"));
    let back = uppaal::import(&xml).unwrap_or_else(|e| panic!("re-import: {e}\n{xml}"));
    assert_eq!(back.queries.len(), queries.len());
    let translated: Vec<&str> = back.queries.iter().map(|q| q.text.as_str()).collect();
    let before = answers(net, queries);
    let after = answers(&back.network, &translated);
    assert_eq!(before, after, "{xml}");
    assert_eq!(back.network.processes().len(), net.processes().len());
    xml
}

#[test]
fn fischer_round_trips() {
    let net = common::fischer(3, 2, false);
    let xml = round_trip(
        &net,
        &[
            "A[] not (P(1).cs and P(2).cs)",
            "E<> P(3).cs",
            "P(1).req --> P(1).cs",
            "A[] not deadlock",
        ],
    );
    assert!(
        xml.contains("<system>system P_1, P_2, P_3;</system>"),
        "{xml}"
    );
    assert!(
        xml.contains("<formula>A[] not (P_1.cs and P_2.cs)</formula>"),
        "{xml}"
    );
    let weak = common::fischer(2, 2, true);
    round_trip(
        &weak,
        &[
            "A[] not (P(1).cs and P(2).cs)",
            "E<> P(2).wait && P(2).x > 2",
        ],
    );
    // A guard with arithmetic on a constant survives the round trip too.
    let mut b = clocksmith_symbolic::model::NetworkBuilder::new();
    b.constant("K", 3);
    let p = b.automaton("P");
    p.clock("x");
    p.location("a").initial().invariant("x <= K");
    p.location("b");
    p.edge("a", "b").guard("x > K - 1").update("x = 0");
    p.edge("b", "a").guard("x >= K - 2");
    let net = b.build().unwrap();
    round_trip(
        &net,
        &["E<> P.b", "A[] (P.a imply P.x <= 3)", "E<> P.b && P.x == 1"],
    );
}

#[test]
fn demo_models_round_trip() {
    let m = model("features.xml");
    let expressible: Vec<&str> = m
        .queries
        .iter()
        .map(|q| q.text.as_str())
        .filter(|q| !q.contains("imply E<>"))
        .collect();
    assert_eq!(expressible.len(), m.queries.len() - 1);
    round_trip(&m.network, &expressible);
    let m = model("partial.xml");
    let qs: Vec<&str> = m.queries.iter().map(|q| q.text.as_str()).collect();
    round_trip(&m.network, &qs);
    let m = model("fischer.xml");
    let qs: Vec<&str> = m.queries.iter().map(|q| q.text.as_str()).collect();
    round_trip(&m.network, &qs);
    // Quantifiers are expanded in the network and kept in the queries.
    let m = model("quantifiers.xml");
    let qs: Vec<&str> = m.queries.iter().map(|q| q.text.as_str()).collect();
    let xml = round_trip(&m.network, &qs);
    assert!(
        xml.contains("<formula>A[] forall (i : int[0, N - 1])"),
        "{xml}"
    );
}

#[test]
fn what_uppaal_cannot_express_is_an_export_error() {
    use clocksmith_symbolic::format::ExportError;
    use clocksmith_symbolic::model::NetworkBuilder;
    let net = common::fischer(2, 2, false);
    for q in [
        "A[] (P(1).req imply E<> P(1).cs)",
        "AX P(1).A",
        "E[P(1).A U P(1).req]",
        "P(1).A and E<> P(1).cs",
        // Exported processes are renamed one by one.
        "A[] forall (i : int[1, 2]) P(i).A",
    ] {
        let e = uppaal::export(&net, &[q]).unwrap_err();
        assert!(
            matches!(
                e,
                ExportError::Unsupported {
                    format: "UPPAAL",
                    ..
                }
            ),
            "{q}: {e}"
        );
    }
    let mut b = NetworkBuilder::new();
    let p = b.automaton("P");
    p.clock("x");
    p.location("A").initial().invariant("x >= 0 && x <= 3");
    p.location("B");
    p.edge("A", "B");
    let lower_bound_invariant = b.build().unwrap();
    let e = uppaal::export(&lower_bound_invariant, &[]).unwrap_err();
    assert!(e.to_string().contains("x >= 0"), "{e}");
    let parametric = common::parametric();
    let e = uppaal::export(&parametric, &[]).unwrap_err();
    assert!(e.to_string().contains("parameters `D` (1..=3)"), "{e}");
    let one = parametric
        .with_valuation(&clocksmith_symbolic::model::Valuation(vec![2]))
        .unwrap();
    let text = uppaal::export(&one, &[]).unwrap();
    assert!(text.contains("x &lt;= D"), "{text}");
    let mut b = NetworkBuilder::new();
    let p = b.automaton("P");
    p.clock("x");
    p.location("A").initial();
    p.location("B");
    p.edge("A", "B").guard("x < 1 || x > 2");
    let disjunction = b.build().unwrap();
    assert!(uppaal::export(&disjunction, &[]).is_err());
}

/// Random networks of the differential generator: exported, read back, the
/// same reachable states, and the same answer to every generated query
/// (resolved once against the original: the file declares every variable,
/// clock, process and location in the original's order, so the ids agree,
/// which is checked first).
#[test]
fn random_networks_round_trip() {
    use clocksmith_symbolic::ctl::Formula;
    use clocksmith_symbolic::format::ExportError;
    use clocksmith_symbolic::testing::{gen_case, GenConfig};
    let config = GenConfig::without_faults();
    let (mut exported, mut refused) = (0, 0);
    for seed in 0..250 {
        let case = gen_case(seed, &config);
        let net = case.net.build().expect("generated networks build");
        let xml = match uppaal::export(&net, &[]) {
            Ok(xml) => xml,
            Err(ExportError::Unsupported { what, .. }) => {
                // Clock constraints outside conjuncts, `!=` or lower bounds
                // on clocks where UPPAAL forbids them, clock guards on urgent
                // channels: the generator makes them, UPPAAL has no syntax.
                assert!(what.contains("clock"), "seed {seed}: {what}");
                refused += 1;
                continue;
            }
            Err(e) => panic!("seed {seed}: {e}"),
        };
        exported += 1;
        let back = uppaal::import(&xml).unwrap_or_else(|e| panic!("seed {seed}: {e}\n{xml}"));
        let back = &back.network;
        let shape = |n: &Network| {
            let vars: Vec<_> = n
                .vars()
                .iter()
                .map(|v| (v.lo, v.hi, v.init, v.owner))
                .collect();
            let clocks: Vec<_> = n
                .clocks()
                .iter()
                .map(|c| (c.owner, c.max_constant))
                .collect();
            let locations: Vec<_> = n
                .processes()
                .iter()
                .map(|p| (p.locations.len(), p.initial, p.edges.len()))
                .collect();
            (vars, clocks, locations)
        };
        assert_eq!(shape(&net), shape(back), "seed {seed}");
        let mut e1 = ExplicitChecker::new(&net).unwrap();
        let mut e2 = ExplicitChecker::new(back).unwrap();
        let mut s2 = SymbolicChecker::new(back).unwrap();
        let states = e1.reachable_states().unwrap();
        assert_eq!(states, e2.reachable_states().unwrap(), "seed {seed}\n{xml}");
        assert_eq!(states, s2.reachable_states().unwrap(), "seed {seed}");
        for q in &case.queries {
            let f = Formula::resolve(&net, q).expect("generated queries resolve");
            let text = q.to_string();
            let want = e1
                .check_formula(&text, &f)
                .map(|v| v.holds())
                .map_err(|e| e.to_string());
            let got = e2
                .check_formula(&text, &f)
                .map(|v| v.holds())
                .map_err(|e| e.to_string());
            let sym = s2
                .check_formula(&text, &f)
                .map(|v| v.holds())
                .map_err(|e| e.to_string());
            assert_eq!(want, got, "seed {seed}: {text}");
            assert_eq!(want, sym, "seed {seed}: {text}");
            assert_eq!(
                e1.count_satisfying(&f).unwrap(),
                e2.count_satisfying(&f).unwrap(),
                "seed {seed}: {text}"
            );
        }
    }
    println!("{exported} exported, {refused} refused");
    assert_eq!(exported + refused, 250);
    assert!(
        exported >= 70,
        "only {exported} of 250 random networks could be exported"
    );
}

#[test]
fn comments_in_labels_are_blanks() {
    let xml = plain(
        "int n; // n's value\n/* it's */",
        "",
        "<label kind=\"guard\">n &lt; 3 // isn't x' == 0</label>",
    );
    let m = uppaal::import(&xml).unwrap();
    assert_eq!(answers(&m.network, &["E<> P.B"]).1, [true]);
}

#[test]
fn deep_nesting_is_an_error_not_a_crash() {
    let deep = format!("void f() {}{}", "{".repeat(100_000), "}".repeat(100_000));
    assert!(matches!(
        import_error(&plain(&deep, "", "")),
        ImportError::Syntax { .. }
    ));
    let deep = format!(
        "<label kind=\"guard\">{}1{}</label>",
        "(".repeat(100_000),
        ")".repeat(100_000)
    );
    assert!(matches!(
        import_error(&plain("", "", &deep)),
        ImportError::Syntax { .. }
    ));
}

#[test]
fn exported_files_have_uppaal_structure() {
    let xml = uppaal::export(&common::fischer(2, 2, false), &["E<> P(1).cs"]).unwrap();
    let doc = roxmltree::Document::parse_with_options(
        &xml,
        roxmltree::ParsingOptions {
            allow_dtd: true,
            ..Default::default()
        },
    )
    .expect("well formed");
    let nta = doc.root_element();
    assert_eq!(nta.tag_name().name(), "nta");
    let top: Vec<&str> = nta
        .children()
        .filter(|n| n.is_element())
        .map(|n| n.tag_name().name())
        .collect();
    assert_eq!(
        top,
        ["declaration", "template", "template", "system", "queries"]
    );
    for t in nta.children().filter(|n| n.has_tag_name("template")) {
        let order: Vec<&str> = t
            .children()
            .filter(|n| n.is_element())
            .map(|n| n.tag_name().name())
            .collect();
        // UPPAAL's DTD: name, parameter?, declaration?, location*, init, transition*.
        let mut expected = vec!["name", "declaration"];
        expected.extend(["location"; 4]);
        expected.push("init");
        expected.extend(["transition"; 5]);
        assert_eq!(order, expected);
        for l in t.children().filter(|n| n.has_tag_name("location")) {
            assert!(l.attribute("id").is_some());
        }
    }
    assert!(
        xml.contains("<label kind=\"guard\">x &gt; 2 &amp;&amp; id == 1</label>"),
        "{xml}"
    );
}

/// A file's queries are read one by one: a section heading (a formula of
/// comments only) is no query, one clocksmith cannot check keeps its
/// problem with its line, and the others stay checkable.
#[test]
fn queries_are_read_one_by_one() {
    let queries = [
        "// Safety",
        "Pr[&lt;=10](&lt;&gt; P.B)",
        "E&lt;&gt; P.B",
        "simulate[&lt;=10]{x}",
        "E&lt;&gt; P.Nowhere",
        "A[] (",
        "/* reachability */ E&lt;&gt; P.A",
        "E[&lt;=10; 100](max: 1)",
        "E[ true U P.B ]",
    ];
    let formulas: String = queries
        .iter()
        .map(|q| format!("<query><formula>{q}</formula></query>\n"))
        .collect();
    let xml = skeleton("", "", "", "system P;", "E&lt;&gt; P.A")
        .replace("<query><formula>E&lt;&gt; P.A</formula></query>", &formulas);
    let m = uppaal::import(&xml).unwrap_or_else(|e| panic!("{e}"));
    let got: Vec<(&str, Option<&str>)> = m
        .queries
        .iter()
        .map(|q| (q.text.as_str(), q.problem.as_deref()))
        .collect();
    assert_eq!(got.len(), 8, "the heading is no query: {got:?}");
    let problem = |i: usize| {
        got[i]
            .1
            .unwrap_or_else(|| panic!("{:?} has no problem", got[i]))
    };
    assert!(
        problem(0).contains("a statistical query (`Pr`) is not supported"),
        "{}",
        problem(0)
    );
    assert!(problem(0).starts_with(&format!("line {}:", line_of(&xml, "Pr["))));
    assert_eq!(got[1], ("E<> P.B", None));
    assert!(problem(2).contains("(`simulate`)"), "{}", problem(2));
    assert!(problem(3).contains("Nowhere"), "{}", problem(3));
    assert!(problem(3).starts_with(&format!("line {}:", line_of(&xml, "P.Nowhere"))));
    assert!(
        problem(4).starts_with(&format!("line {}", line_of(&xml, "A[] ("))),
        "{}",
        problem(4)
    );
    assert_eq!(got[5].1, None);
    assert!(
        problem(6).contains("a statistical expectation query (`E`)"),
        "{}",
        problem(6)
    );
    assert_eq!(got[7].1, None);
    let mut c = SymbolicChecker::new(&m.network).unwrap();
    for q in m.queries.iter().filter(|q| q.is_checkable()) {
        let v = c
            .check(&q.text)
            .unwrap_or_else(|e| panic!("{}: {e}", q.text));
        assert!(v.holds(), "{}", q.text);
    }
}
