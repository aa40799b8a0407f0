//! UPPAAL XML: demo models import and check with the expected verdicts on
//! both engines; malformed files, unsupported constructs and unknown names
//! give errors with their lines; exported networks read back in as
//! networks with the same reachable states and verdicts.

use crate::common;
use clocksmith_symbolic::check::Checker;
use clocksmith_symbolic::explicit::ExplicitChecker;
use clocksmith_symbolic::format::{uppaal, ImportError, Model};
use clocksmith_symbolic::model::{Expr, Network};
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
    // UPPAAL's symmetry demo counts the processes in `cs`: booleans sum as 0 and 1.
    let count = "A[] (sum (i : int[1, 3]) P(i).cs) <= 1";
    for weak in [false, true] {
        let net = clocksmith_symbolic::models::fischer(3, 2, weak).unwrap();
        let pairwise = clocksmith_symbolic::models::fischer_mutex_query(3);
        let (_, verdicts) = answers(&net, &[query, count, &pairwise]);
        assert_eq!(verdicts, [!weak, !weak, !weak], "weak: {weak}");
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

/// An integer declared without an initialiser starts at 0, or at the bound
/// of its range nearest 0 when 0 is outside it: scalars, arrays and struct
/// fields alike, with constant and with parameter bounds.
#[test]
fn integers_without_initialiser_start_at_the_bound_nearest_zero() {
    let xml = skeleton(
        "const int N = 3;\ntypedef int[1,N] pid_t;\npid_t i;\nint[-5,-2] j;\n\
         int[2,4] a[2];\nstruct { int[1,2] f; int g; } s;\nint[0,3] z;",
        "int[k, k + 1] l;",
        "<label kind=\"guard\">s.f == 1 &amp;&amp; s.g == 0 &amp;&amp; l == 4</label>",
        "Q = P(4);\nsystem Q;",
        "E&lt;&gt; Q.B",
    )
    .replace(
        "<name>P</name>",
        "<name>P</name><parameter>const int k</parameter>",
    );
    let m = uppaal::import(&xml).unwrap_or_else(|e| panic!("{e}"));
    let (_, verdicts) = answers(
        &m.network,
        &[
            "E<> Q.B",
            "A[] i == 1 && j == -2 && a[0] == 2 && a[1] == 2 && z == 0",
        ],
    );
    assert_eq!(verdicts, [true, true]);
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
        (plain("", "clock x;", &guard("x' == 0")), "x'", "clock rate"),
        (
            plain("clock x, y;", "", &guard("x - y &lt;= 2")),
            "x - y",
            "diagonal",
        ),
        (
            plain("chan a;", "chan priority a &lt; default;", ""),
            "chan priority",
            "channel priorities in a template",
        ),
        (
            plain(
                "struct { int a; } s;\nstruct { bool a; } u;",
                "",
                "<label kind=\"assignment\">s = u</label>",
            ),
            "s = u",
            "struct or array assignment between different types",
        ),
        (
            plain("struct { int a; } s, t;", "", &guard("s == t")),
            "s == t",
            "whole struct",
        ),
        (plain("double d;", "", ""), "double", "double"),
        (
            plain("void f(int a[2]) { }", "", ""),
            "int a[2]",
            "array parameters",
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
            plain("typedef struct { int a; } s_t;\nvoid f(s_t s) { }", "", ""),
            "s_t s)",
            "struct and array types as function parameters",
        ),
        (
            plain("", "", "<label kind=\"probability\">2</label>"),
            "probability",
            "`probability` label",
        ),
        (plain("hybrid clock h;", "", ""), "hybrid", "hybrid clocks"),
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
                "<label kind=\"guard\">b[1] &gt; 0</label>",
            ),
            "b[1]",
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
fn progress_measures_and_gantt_charts_are_skipped() {
    let plain = skeleton(
        "int[0,9] n;",
        "",
        "<label kind=\"assignment\">n = n + 1</label>",
        "system P;",
        "E&lt;&gt; n == 2",
    );
    let with = plain.replace(
        "system P;",
        "system P;\nprogress { n; }\ngantt {\n  G: P.A -&gt; 1, P.B -&gt; 2;\n}",
    );
    assert_ne!(with, plain);
    let (a, b) = (
        uppaal::import(&plain).unwrap(),
        uppaal::import(&with).unwrap(),
    );
    assert_eq!(file_answers(&a), file_answers(&b));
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
    // `P(1)`, `P(2)`, `P(3)` are the template `P` again, under their names:
    // the queries are written unchanged, and read back they name the same
    // processes.
    assert!(xml.contains("<system>system P;</system>"), "{xml}");
    assert!(
        xml.contains("<parameter>const int[1,3] p1</parameter>"),
        "{xml}"
    );
    assert!(
        xml.contains("<formula>A[] not (P(1).cs and P(2).cs)</formula>"),
        "{xml}"
    );
    let back = uppaal::import(&xml).unwrap();
    let names =
        |n: &Network| -> Vec<String> { n.processes().iter().map(|p| p.name.clone()).collect() };
    assert_eq!(names(&back.network), names(&net));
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
fn templates_with_parameters_keep_their_processes_names_through_export() {
    // Two parameters, a local variable and an edge that depends on them.
    let xml = r#"<nta>
<declaration>int[0,10] total = 0;</declaration>
<template><name>T</name><parameter>const int[0,1] a, const int[0,2] b</parameter>
<declaration>int[0,5] k = 0;</declaration>
<location id="s"><name>S</name></location><location id="d"><name>D</name></location>
<init ref="s"/>
<transition><source ref="s"/><target ref="d"/>
<label kind="guard">k &lt; 1</label><label kind="assignment">k = a + b, total = total + 1</label></transition>
</template>
<system>system T;</system>
<queries><query><formula>E&lt;&gt; T(1, 2).k == 3 &amp;&amp; T(0, 1).D</formula></query>
<query><formula>A[] total &lt;= 6</formula></query>
<query><formula>E&lt;&gt; T(0, 0).k == 1</formula></query></queries>
</nta>"#;
    let m = uppaal::import(xml).unwrap();
    let queries: Vec<&str> = m.queries.iter().map(|q| q.text.as_str()).collect();
    let out = round_trip(&m.network, &queries);
    assert!(out.contains("<system>system T;</system>"), "{out}");
    assert!(
        out.contains("<parameter>const int[0,1] p1, const int[0,2] p2</parameter>"),
        "{out}"
    );
    let back = uppaal::import(&out).unwrap();
    let names =
        |n: &Network| -> Vec<String> { n.processes().iter().map(|p| p.name.clone()).collect() };
    assert_eq!(names(&back.network), names(&m.network));
    // The queries written for the model run unchanged on the file.
    assert_eq!(
        answers(&back.network, &queries),
        answers(&m.network, &queries)
    );
    // Processes named otherwise stay parameterless templates of their own.
    let xml = xml.replace("system T;", "Lo = T(0, 1); Hi = T(1, 2); system Lo, Hi;");
    let xml = xml
        .replace("T(1, 2).k", "Hi.k")
        .replace("T(0, 1).D", "Lo.D")
        .replace("T(0, 0).k == 1", "Lo.k == 1");
    let m = uppaal::import(&xml).unwrap();
    let queries: Vec<&str> = m.queries.iter().map(|q| q.text.as_str()).collect();
    let out = round_trip(&m.network, &queries);
    assert!(out.contains("<system>system Lo, Hi;</system>"), "{out}");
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
    // Without clock copies, several initial locations and rendezvous,
    // which UPPAAL cannot say.
    let config = GenConfig {
        beyond_uppaal: false,
        ..GenConfig::without_faults()
    };
    let (mut exported, mut refused) = (0, 0);
    for seed in 0..250 {
        let case = gen_case(seed, &config);
        let net = case.net.build().expect("generated networks build");
        let xml = match uppaal::export(&net, &[]) {
            Ok(xml) => xml,
            Err(ExportError::Unsupported { what, .. }) => {
                // Clock constraints outside conjuncts, `!=` or lower bounds
                // on clocks where UPPAAL forbids them, clock guards on urgent
                // channels, clock copies, several initial locations,
                // rendezvous: the generator makes them, UPPAAL has no syntax.
                assert!(
                    what.contains("clock")
                        || what.contains("several initial locations")
                        || what.contains("rendezvous"),
                    "seed {seed}: {what}"
                );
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
                // A template's edge written once per process exists, read
                // back, in every process, with a guard that is false but in one.
                .map(|p| {
                    let live = p.edges.iter().filter(|e| e.guard != Expr::Const(0));
                    (p.locations.len(), p.initial.clone(), live.count())
                })
                .collect();
            (vars, clocks, locations)
        };
        assert_eq!(shape(&net), shape(back), "seed {seed}");
        // The counts compared are of the full space: the reduced spaces
        // of two equal networks can differ where the import writes an edge
        // differently (a reset in a false-guarded copy keeps a clock alive).
        // The symbolic checker keeps the default, the reduced space.
        let full = clocksmith_symbolic::check::Options::new().full_space();
        let mut e1 = ExplicitChecker::with_options(&net, full.clone()).unwrap();
        let mut e2 = ExplicitChecker::with_options(back, full).unwrap();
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
    // `P(1)` and `P(2)` are the one template `P`.
    assert_eq!(top, ["declaration", "template", "system", "queries"]);
    for t in nta.children().filter(|n| n.has_tag_name("template")) {
        let order: Vec<&str> = t
            .children()
            .filter(|n| n.is_element())
            .map(|n| n.tag_name().name())
            .collect();
        // UPPAAL's DTD: name, parameter?, declaration?, location*, init, transition*.
        let mut expected = vec!["name", "parameter", "declaration"];
        expected.extend(["location"; 4]);
        expected.push("init");
        // Of Fischer's 5 edges, the 2 that name the process's own id are
        // written once for each process.
        expected.extend(["transition"; 7]);
        assert_eq!(order, expected);
        for l in t.children().filter(|n| n.has_tag_name("location")) {
            assert!(l.attribute("id").is_some());
        }
    }
    assert!(
        xml.contains(
            "<label kind=\"guard\">p1 == 1 &amp;&amp; (x &gt; 2 &amp;&amp; id == 1)</label>"
        ),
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
        "sat: Scenario",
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
    assert_eq!(got.len(), 9, "the heading is no query: {got:?}");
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
    assert!(
        problem(8).contains("a live sequence chart scenario query (`sat`)"),
        "{}",
        problem(8)
    );
    let mut c = SymbolicChecker::new(&m.network).unwrap();
    for q in m.queries.iter().filter(|q| q.is_checkable()) {
        let v = c
            .check(&q.text)
            .unwrap_or_else(|e| panic!("{}: {e}", q.text));
        assert!(v.holds(), "{}", q.text);
    }
}

// ------------------------------------------- structs and flattened arrays

/// A model whose template `P` walks `L0 → L1 → …`, one edge per step
/// (`(guard, assignment)`), and has one more edge per `(from, to, guard,
/// assignment)` of `extra`; `params` is its parameter label.
fn walk(
    global: &str,
    params: &str,
    steps: &[(&str, &str)],
    extra: &[(&str, &str, &str, &str)],
    system: &str,
) -> String {
    let mut locations = String::new();
    let mut names: Vec<String> = (0..=steps.len()).map(|i| format!("L{i}")).collect();
    for (_, to, _, _) in extra {
        if !names.iter().any(|n| n == to) {
            names.push(to.to_string());
        }
    }
    for n in &names {
        locations.push_str(&format!(
            "<location id=\"{n}\"><name>{n}</name></location>\n"
        ));
    }
    let edge = |from: &str, to: &str, g: &str, a: &str| {
        format!(
            "<transition>\n<source ref=\"{from}\"/><target ref=\"{to}\"/>\n\
             <label kind=\"guard\">{g}</label>\n<label kind=\"assignment\">{a}</label>\n</transition>\n"
        )
    };
    let mut edges = String::new();
    for (i, (g, a)) in steps.iter().enumerate() {
        edges.push_str(&edge(&format!("L{i}"), &format!("L{}", i + 1), g, a));
    }
    for (from, to, g, a) in extra {
        edges.push_str(&edge(from, to, g, a));
    }
    format!(
        "<?xml version=\"1.0\"?>\n<nta>\n<declaration>\n{global}\n</declaration>\n<template>\n<name>P</name>\n\
         <parameter>{params}</parameter>\n{locations}<init ref=\"L0\"/>\n{edges}</template>\n\
         <system>\n{system}\n</system>\n</nta>\n"
    )
}

/// Whether `query` holds, the same on both engines, or the model error
/// both report.
fn verdict(net: &Network, query: &str) -> Result<bool, String> {
    use clocksmith_symbolic::check::CheckError;
    let mut explicit = ExplicitChecker::new(net).expect("explicit checker");
    let mut symbolic = SymbolicChecker::new(net).expect("symbolic checker");
    let outcome = |r: Result<clocksmith_symbolic::check::Verdict, CheckError>| match r {
        Ok(v) => Ok(v.holds()),
        Err(CheckError::Fault(f)) => Err(f.fault.kind.to_string()),
        Err(e) => panic!("{query}: {e}"),
    };
    let e = outcome(explicit.check(query));
    let s = outcome(symbolic.check(query));
    assert_eq!(e, s, "engines disagree on `{query}`");
    e
}

const STRUCTS: &str = "typedef struct { int[0,3] a; bool b; } pair_t;\n\
    pair_t p = {2, true};\n\
    pair_t q;\n\
    pair_t arr[2] = {{1, false}, {3, true}};\n\
    struct { pair_t inner; int[0,9] n[2]; } nest = {{1, true}, {4, 5}};\n\
    int[0,1] k = 1;\n\
    int[0,9] m[2][3] = {{0, 1, 2}, {3, 4, 5}};\n\
    int[-1,3] j = 0;";

#[test]
fn structs_and_multi_dimensional_arrays_are_flattened() {
    let steps = [
        // The initialisers, read through fields and computed indices.
        (
            "p.a == 2 &amp;&amp; p.b &amp;&amp; !q.b &amp;&amp; q.a == 0 &amp;&amp; arr[k].a == 3 \
             &amp;&amp; arr[k].b &amp;&amp; !arr[0].b &amp;&amp; nest.inner.a == 1 &amp;&amp; nest.inner.b \
             &amp;&amp; nest.n[k] == 5 &amp;&amp; nest.n[0] == 4",
            // Whole structs are copied field by field.
            "q = p, arr[0] = arr[k], nest.n[0] = arr[k].a + m[1][2]",
        ),
        (
            "q.a == 2 &amp;&amp; q.b &amp;&amp; arr[0].a == 3 &amp;&amp; arr[0].b &amp;&amp; nest.n[0] == 8 \
             &amp;&amp; m[k][0] == 3 &amp;&amp; m[0][k + 1] == 2",
            "m[k][j] = 9, j = 2",
        ),
        ("m[1][0] == 9 &amp;&amp; m[0][0] == 0", "m[0][j] = 7"),
        ("m[0][2] == 7 &amp;&amp; m[1][2] == 5", ""),
    ];
    // Never enabled: `arr[0].a` is 1 until the first step.
    let never = [("L0", "Bad", "arr[0].a == 3", "")];
    let m = uppaal::import(&walk(STRUCTS, "", &steps, &never, "system P;"))
        .unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(verdict(&m.network, "E<> P.L4"), Ok(true));
    assert_eq!(verdict(&m.network, "E<> P.Bad"), Ok(false));
    assert_eq!(answers(&m.network, &["A[] !P.Bad"]).1, [true]);
    // The flattened names (`p.a`, `arr.b`) are renamed on export.
    round_trip(&m.network, &["E<> P.L4", "E<> P.Bad"]);

    // An inner index out of its row is a model error, not the next row's
    // element: `m[0][3]` written, and read, with `m[1][0] == 3`.
    for (guard, assign) in [("", "m[0][j + 3] = 1"), ("m[0][k + 2] == 3", "")] {
        let xml = walk(STRUCTS, "", &[(guard, assign)], &[], "system P;");
        let m = uppaal::import(&xml).unwrap_or_else(|e| panic!("{e}"));
        let fault = verdict(&m.network, "E<> P.L1").unwrap_err();
        assert!(fault.contains("out of bounds for `m`"), "{fault}");
    }
}

#[test]
fn clock_arrays_are_single_clocks_with_computed_indices_split() {
    let global = "clock x[2];";
    let steps = [
        ("x[id] &gt;= 2", "x[1 - id] = 0"),
        (
            "x[id] &gt;= 2 &amp;&amp; x[1 - id] &lt; 1 &amp;&amp; x[1] == 0",
            "",
        ),
    ];
    // `x[0]` and `x[1]` advance together until `x[1]` is reset.
    let never = [("L0", "Bad", "x[id] &gt;= 1 &amp;&amp; x[1 - id] &lt; 1", "")];
    let xml = walk(
        global,
        "const int[0,1] id",
        &steps,
        &never,
        "P0 = P(0);\nsystem P0;",
    );
    let m = uppaal::import(&xml).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(m.network.clocks().len(), 2);
    assert_eq!(verdict(&m.network, "E<> P0.L2"), Ok(true));
    assert_eq!(verdict(&m.network, "E<> P0.Bad"), Ok(false));
    // The case split is a disjunction of clock constraints, which UPPAAL's
    // guards cannot hold: a clear export error.
    let export = uppaal::export(&m.network, &[]).map(|_| ()).unwrap_err();
    assert!(export.to_string().contains("only as conjuncts"), "{export}");
    // In an invariant: `A` must be left by time 3, and can be only at 3.
    let xml = plain(
        "clock x[2];\nint[0,1] n = 1;",
        "",
        "<label kind=\"guard\">x[n] &gt;= 3</label>",
    )
    .replace(
        "<name>A</name>",
        "<name>A</name><label kind=\"invariant\">x[n] &lt;= 3</label>",
    );
    let m = uppaal::import(&xml).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(
        answers(&m.network, &["A<> P.B", "E<> P.A && deadlock"]).1,
        [true, false]
    );

    // An index out of range faults, in a guard and in an assignment.
    let global = "clock x[2];\nint[0,2] n;";
    for (guard, assign) in [("x[n] &gt;= 0", ""), ("", "x[n] = 0")] {
        let steps = [("", "n = id + 1"), (guard, assign)];
        let xml = walk(
            global,
            "const int[0,1] id",
            &steps,
            &[],
            "P1 = P(1);\nsystem P1;",
        );
        let m = uppaal::import(&xml).unwrap_or_else(|e| panic!("{e}"));
        let fault = verdict(&m.network, "E<> P1.L2").unwrap_err();
        assert!(fault.contains("out of bounds for `x[]`"), "{fault}");
    }
}

#[test]
fn reference_parameters_of_templates_are_bound_at_instantiation() {
    let global = "typedef struct { int[0,3] n; bool done; } cell_t;\n\
        int[0,5] a;\nint[0,5] b;\nint[0,5] arr[2];\ncell_t cells[2];\nclock x, y;";
    let steps = [
        (
            "z &gt;= step",
            "v = v + step, cell.n = step, cell.done = true, z = 0",
        ),
        ("cell.n == step &amp;&amp; cell.done &amp;&amp; z == 0", ""),
    ];
    let never = [("L1", "Bad", "cell.n != step", "")];
    let xml = walk(
        global,
        "int[0,5] &amp;v, cell_t &amp;cell, clock &amp;z, const int step",
        &steps,
        &never,
        "P1 = P(a, cells[0], x, 1);\nP2 = P(arr[1], cells[1], y, 2);\nsystem P1, P2;",
    );
    let m = uppaal::import(&xml).unwrap_or_else(|e| panic!("{e}"));
    let (_, verdicts) = answers(
        &m.network,
        &[
            "E<> P1.L2 && P2.L2 && a == 1 && arr[1] == 2",
            "A[] (P2.L1 imply arr[1] == 2 && arr[0] == 0)",
            "E<> P1.L1 && a != 1",
            "E<> b > 0",
            "E<> P1.Bad || P2.Bad",
        ],
    );
    assert_eq!(verdicts, [true, true, false, false, false]);

    // A template with references is instantiated by name.
    let xml = walk(global, "int &amp;v", &[("", "v = 1")], &[], "system P;");
    match import_error(&xml) {
        ImportError::Syntax { message, .. } => assert!(message.contains("reference"), "{message}"),
        e => panic!("{e}"),
    }
}

#[test]
fn chained_and_bitwise_compound_assignments_are_read_as_in_c() {
    // Leader election models write `msg.src = msg.dst = 0;`, gossip ones
    // `secrets |= newInfo;`.
    let global = "int[0,15] a = 0; int[0,15] b = 1; int[0,15] c = 2;\n\
        void f() { a = b = c = 5; c |= 10; b &lt;&lt;= 1; a ^= 3; a &amp;= 7; }";
    let xml = skeleton(
        global,
        "",
        "<label kind=\"assignment\">f()</label>",
        "system P;",
        "E&lt;&gt; P.B",
    );
    let m = uppaal::import(&xml).unwrap_or_else(|e| panic!("{e}"));
    let (_, verdicts) = answers(
        &m.network,
        &[
            "E<> P.B && a == 6 && b == 10 && c == 15",
            "E<> P.B && a == 5",
            "A[] (P.B imply b == 10)",
        ],
    );
    assert_eq!(verdicts, [true, false, true]);
}

#[test]
fn for_headers_with_comma_expressions_are_read_as_in_c() {
    // As in the Herschel-Planck scheduling models: `for (i=0,j=0; ..; i++,j=i)`.
    let global = "int[0,20] s = 0; int[0,9] last = 0;\n\
        void f() { int i; int j; for (i = 0, j = 3; i &lt; 3; i++, j = j + 1) { s = s + j - i; } last = j; }";
    let xml = skeleton(
        global,
        "",
        "<label kind=\"assignment\">f()</label>",
        "system P;",
        "E&lt;&gt; P.B",
    );
    let m = uppaal::import(&xml).unwrap_or_else(|e| panic!("{e}"));
    // Each round adds j - i = 3; the loop ends with i = 3 and j = 6.
    let (_, verdicts) = answers(
        &m.network,
        &["A[] (P.B imply s == 9 && last == 6)", "E<> P.B"],
    );
    assert_eq!(verdicts, [true, true]);
}

#[test]
fn assignments_convert_between_integers_and_booleans_as_in_c() {
    // UPPAAL's query-semantics model writes `b = 1`, its boxes demo `n = true`.
    // Comparisons and operators too (`active == true` in boxes, with
    // `int[0,1] active`).
    let xml = skeleton(
        "bool b = false; bool z = true; int[0,3] n = 0; int[0,1] active = 1;",
        "",
        "<label kind=\"guard\">active == true &amp;&amp; n + true == 1 &amp;&amp; (active &amp;&amp; !b)</label>\n\
         <label kind=\"assignment\">b = 2, z = 0, n = true</label>",
        "system P;",
        "E&lt;&gt; P.B",
    );
    let m = uppaal::import(&xml).unwrap_or_else(|e| panic!("{e}"));
    let (_, verdicts) = answers(
        &m.network,
        &["A[] (P.B imply b && !z && n == 1)", "E<> P.B"],
    );
    assert_eq!(verdicts, [true, true]);
    // The builder's own networks keep the types apart.
    let mut builder = clocksmith_symbolic::model::NetworkBuilder::new();
    builder.boolean("b", false);
    let p = builder.automaton("P");
    p.location("A").initial();
    p.edge("A", "A").update("b = 1");
    assert!(builder.build().is_err());
}

#[test]
fn variables_named_like_query_keywords_are_variables() {
    // UPPAAL's genosc demo has an `A`; utap's tests an `A` and a `B`.
    let xml = r#"<nta><declaration>int[0,3] A = 0; int[0,3] E = 1;</declaration>
<template><name>P</name><location id="l"><name>L</name></location><init ref="l"/>
<transition><source ref="l"/><target ref="l"/>
<label kind="guard">A &lt; 2</label><label kind="assignment">A = A + E, E = A</label>
</transition></template><system>system P;</system>
<queries><query><formula>E&lt;&gt; A == 2</formula></query></queries></nta>"#;
    let m = uppaal::import(xml).unwrap_or_else(|e| panic!("{e}"));
    // (A, E) goes (0, 1), (1, 1), (2, 2).
    let (states, verdicts) = answers(
        &m.network,
        &[
            "E<> A == 2 && E == 2",
            "A[] A <= 2",
            "E<> A > 2",
            "A[] (E < 2 imply A < 2)",
        ],
    );
    assert_eq!(states, 3);
    assert_eq!(verdicts, [true, true, false, true]);
    assert_eq!(file_answers(&m).1, [true]);
}

#[test]
fn arrays_named_like_query_keywords_are_arrays() {
    // `E` and `A` are path quantifiers in queries, and array names here.
    let global = "typedef int[0,1] id_t;\nconst int E[id_t] = {2, 3};\nint[0,9] A[id_t];";
    let xml = walk(
        global,
        "const id_t id",
        &[("", "A[id] = E[id] + E[1 - id]")],
        &[],
        "system P;",
    );
    let m = uppaal::import(&xml).unwrap_or_else(|e| panic!("{e}"));
    let (_, verdicts) = answers(
        &m.network,
        &[
            "A[] (P(0).L1 imply A[0] == 5)",
            "E<> A[1] == 5",
            "E<> A[0] == 4",
            "A<> E[0] == 2",
        ],
    );
    assert_eq!(verdicts, [true, true, false, true]);
}

#[test]
fn functions_with_reference_parameters_are_inlined() {
    let global = "typedef struct { int[0,9] n; bool done; } cell_t;\n\
        cell_t cells[2];\nint[0,9] a[2];\nint[0,9] total;\n\
        void bump(int &amp;x, int by) { x = x + by; total += by; }\n\
        void mark(cell_t &amp;c, int v) { c.n = v; c.done = true; bump(total, 1); }\n\
        void swap(int &amp;p, int &amp;q) { int t = p; p = q; q = t; }";
    let steps = [
        // total: 3 from the first bump, then 4 and 5 from the one in mark.
        ("", "bump(a[1], 3), mark(cells[1], 4)"),
        (
            "a[1] == 3 &amp;&amp; cells[1].n == 4 &amp;&amp; cells[1].done \
             &amp;&amp; !cells[0].done &amp;&amp; total == 5",
            "swap(a[0], a[1])",
        ),
        ("a[0] == 3 &amp;&amp; a[1] == 0", ""),
    ];
    let never = [("L1", "Bad", "a[0] != 0", "")];
    let m = uppaal::import(&walk(global, "", &steps, &never, "system P;"))
        .unwrap_or_else(|e| panic!("{e}"));
    let (_, verdicts) = answers(
        &m.network,
        &[
            "E<> P.L3",
            "E<> total == 3",
            "A[] (P.L3 imply a[0] == 3 && total == 5)",
            "E<> P.Bad",
        ],
    );
    assert_eq!(verdicts, [true, false, true, false]);

    // A call with side effects inside an expression is named, with its line.
    let xml = walk(
        "int[0,9] n;\nint inc(int &amp;x) { x++; return x; }",
        "",
        &[("n == inc(n)", "")],
        &[],
        "system P;",
    );
    match import_error(&xml) {
        ImportError::Unsupported {
            line, construct, ..
        } => {
            assert!(construct.contains("inside an expression"), "{construct}");
            assert!(construct.contains("assigns `n`"), "{construct}");
            assert_eq!(line, line_of(&xml, "n == inc"));
        }
        e => panic!("{e}"),
    }
    let xml = walk(
        "int[0,9] n;\nvoid inc(int &amp;x) { x++; }",
        "",
        &[("", "n = inc(n)")],
        &[],
        "system P;",
    );
    assert!(
        import_error(&xml).to_string().contains("without result"),
        "a `void` function gives no value"
    );
}

#[test]
fn functions_with_reference_parameters_return_values() {
    // `worse` reads a struct by `const` reference in guards; `poll` shifts
    // a queue and returns its head; `find` returns from inside a loop;
    // `big(q[k])` binds the reference at the call, with a computed index;
    // `bump` assigns its reference and returns, called for its value and
    // as a statement.
    let global = "typedef struct { int[0,9] leader; int[0,9] hops; } msg_t;\n\
        msg_t shared = {2, 1};\nint[0,9] leader = 2;\nint[0,9] hops;\n\
        int[0,9] q[4] = {3, 1, 2, 0};\nint[0,3] len = 3;\nint[0,9] got;\n\
        int[0,3] k = 1;\nint[-1,3] at;\n\
        bool worse(const msg_t &amp;m) {\n  return m.leader &gt; leader || \
          m.leader == leader &amp;&amp; m.hops &gt; hops;\n}\n\
        int poll(int &amp;qq[4]) {\n  int t = qq[0];\n  int i = 0;\n\
          while (qq[i] != 0) { qq[i] = qq[i + 1]; i++; }\n  len--;\n  return t;\n}\n\
        int find(int &amp;a[4], int v) {\n  for (i : int[0,3]) { if (a[i] == v) return i; }\n\
          return -1;\n}\n\
        bool big(int &amp;c) { if (c &gt; 1) return true; return false; }\n\
        int bump(int &amp;x) { x++; return x; }";
    let steps = [
        ("worse(shared)", "got = poll(q)"),
        (
            "got == 3 &amp;&amp; q[0] == 1 &amp;&amp; q[1] == 2 &amp;&amp; q[2] == 0 \
             &amp;&amp; len == 2 &amp;&amp; big(q[k])",
            "at = find(q, 2), k = bump(k)",
        ),
        (
            "at == 1 &amp;&amp; k == 2 &amp;&amp; !big(q[k]) &amp;&amp; find(q, 7) == -1",
            "bump(k)",
        ),
        ("k == 3", ""),
    ];
    let never = [("L0", "Bad", "!worse(shared)", "")];
    let m = uppaal::import(&walk(global, "", &steps, &never, "system P;"))
        .unwrap_or_else(|e| panic!("{e}"));
    let (_, verdicts) = answers(
        &m.network,
        &[
            "E<> P.L4",
            "E<> P.Bad",
            "A[] (P.L4 imply got == 3 && at == 1)",
        ],
    );
    assert_eq!(verdicts, [true, false, true]);
    // The functions made for calls in guards are written as functions.
    round_trip(&m.network, &["E<> P.L4", "E<> P.Bad"]);
}

#[test]
fn whole_arrays_are_assigned_element_by_element() {
    let global = "const int P[3] = {4, 5, 6};\nint[0,9] p[3];\nint[0,9] r[3];\n\
        bool f[2];\nbool g[2] = {true, false};\n\
        void init() {\n  p = P;\n  r = p;\n}";
    let steps = [
        ("", "init(), f = g"),
        (
            "p[0] == 4 &amp;&amp; p[2] == 6 &amp;&amp; r[1] == 5 &amp;&amp; f[0] &amp;&amp; !f[1]",
            "",
        ),
    ];
    let m = uppaal::import(&walk(global, "", &steps, &[], "system P;"))
        .unwrap_or_else(|e| panic!("{e}"));
    let (_, verdicts) = answers(&m.network, &["E<> P.L2", "E<> P.L1 && r[2] != 6"]);
    assert_eq!(verdicts, [true, false]);
    // Arrays of different lengths are a type error, with the line.
    let xml = walk(
        "const int P[2] = {4, 5};\nint[0,9] p[3];",
        "",
        &[("", "p = P")],
        &[],
        "system P;",
    );
    match import_error(&xml) {
        ImportError::Model { line, error } => {
            assert!(error.to_string().contains("3 elements"), "{error}");
            assert_eq!(line, line_of(&xml, "p = P"));
        }
        e => panic!("{e}"),
    }
}

#[test]
fn array_typedefs_and_arrays_sized_by_types_flatten_too() {
    let global = "typedef int[0,1] id_t;\ntypedef int[0,9] row_t[3];\n\
        row_t rows[2] = {{1, 2, 3}, {4, 5, 6}};\nbool seen[id_t][id_t];\nint[0,2] c = 2;";
    let steps = [
        (
            "rows[1][c] == 6 &amp;&amp; rows[0][0] == 1 &amp;&amp; !seen[1][0]",
            "seen[1][0] = true, rows[0] = rows[1]",
        ),
        (
            "seen[1][0] &amp;&amp; !seen[0][1] &amp;&amp; rows[0][2] == 6 \
             &amp;&amp; forall (i : id_t) rows[i][1] == 5",
            "",
        ),
    ];
    let never = [("L0", "Bad", "seen[0][1] || rows[0][0] == 4", "")];
    let m = uppaal::import(&walk(global, "", &steps, &never, "system P;"))
        .unwrap_or_else(|e| panic!("{e}"));
    let (_, verdicts) = answers(
        &m.network,
        &["E<> P.L2", "E<> P.Bad", "A[] (P.L1 imply rows[3] == 4)"],
    );
    assert_eq!(verdicts, [true, false, true]);

    // A list of the wrong length is an error with its line.
    let xml = walk("int m[2][2] = {{1, 2}, {3}};", "", &[], &[], "system P;");
    match import_error(&xml) {
        ImportError::Syntax { line, message, .. } => {
            assert!(message.contains("takes 2 values"), "{message}");
            assert_eq!(line, line_of(&xml, "int m[2][2]"));
        }
        e => panic!("{e}"),
    }
}

#[test]
fn function_local_arrays_are_locals_per_element() {
    let global = "int[0,20] out[3];\nint[0,20] total;\n\
        void fill(int n) {\n  int buf[3] = {1, 2, 3};\n  int m[2][2];\n\
          for (i : int[0,2]) buf[i] = buf[i] * n;\n  m[1][0] = buf[2];\n\
          total = buf[0] + buf[1] + m[1][0];\n  for (i : int[0,2]) out[i] = buf[i];\n}\n\
        int get(int k) { int buf[2] = {5, 6}; return buf[k]; }\n\
        void put(int k) { int buf[2]; buf[k] = 1; }";
    let steps = [
        ("get(1) == 6 &amp;&amp; get(0) == 5", "fill(2)"),
        (
            "total == 12 &amp;&amp; out[2] == 6 &amp;&amp; out[0] == 2",
            "put(1)",
        ),
    ];
    let never = [("L1", "Bad", "total != 12", "")];
    let m = uppaal::import(&walk(global, "", &steps, &never, "system P;"))
        .unwrap_or_else(|e| panic!("{e}"));
    let (_, verdicts) = answers(&m.network, &["E<> P.L2", "E<> P.Bad", "E<> total == 6"]);
    assert_eq!(verdicts, [true, false, false]);

    // An index out of range faults, read or written.
    for (guard, assign) in [("get(2) == 0", ""), ("", "put(2)")] {
        let xml = walk(global, "", &[(guard, assign)], &[], "system P;");
        let m = uppaal::import(&xml).unwrap_or_else(|e| panic!("{e}"));
        let fault = verdict(&m.network, "E<> P.L1").unwrap_err();
        // `buf2[]`: `fill`'s `buf[]` has another length.
        assert!(fault.contains("out of bounds for `buf2[]`"), "{fault}");
    }
}

/// A template `P` with locations `A` (initial) and `B` and one edge `A -> B`,
/// each given its labels.
fn two_locations(global: &str, a: &str, b: &str, edge: &str, system: &str) -> String {
    format!(
        "<?xml version=\"1.0\"?>\n<nta>\n<declaration>\n{global}\n</declaration>\n<template>\n<name>P</name>\n\
         <location id=\"a\"><name>A</name>{a}</location>\n\
         <location id=\"b\"><name>B</name>{b}</location>\n<init ref=\"a\"/>\n<transition>\n\
         <source ref=\"a\"/><target ref=\"b\"/>\n{edge}\n</transition>\n</template>\n\
         <system>\n{system}\n</system>\n</nta>\n"
    )
}

fn invariant(text: &str) -> String {
    format!("<label kind=\"invariant\">{text}</label>")
}

/// `x' == 0` stops `x` in `A`: it stays 0 for the three ticks `y` needs to
/// reach 3, then both run in `B` (where `x' == 1` is the normal rate).
#[test]
fn stopwatches_stop_their_clock_where_the_invariant_says() {
    let xml = two_locations(
        "clock x, y;",
        &invariant("y &lt;= 3 &amp;&amp; x' == 0"),
        &invariant("x' == 1 &amp;&amp; x &lt;= 2"),
        "<label kind=\"guard\">y == 3</label>",
        "system P;",
    );
    let m = uppaal::import(&xml).unwrap_or_else(|e| panic!("{e}"));
    let a = &m.network.processes()[0].locations[0];
    assert_eq!(a.stopped.len(), 1);
    assert!(m.network.processes()[0].locations[1].stopped.is_empty());
    let (_, verdicts) = answers(
        &m.network,
        &[
            "A[] (P.A imply x == 0)",
            "E<> P.B && y == 3 && x == 0",
            "E<> P.B && x == 2 && y == 5",
            "E<> P.B && x == 1 && y == 1",
            "E<> P.A && x > 0",
        ],
    );
    assert_eq!(verdicts, [true, true, true, false, false]);
}

/// Another process's location stops a clock too: `x` runs only while `Q`
/// is away from `S`, so `x` lags `y` by the time `Q` spent in `S` (2).
#[test]
fn a_stopwatch_stops_the_clock_for_every_process() {
    let xml = "<?xml version=\"1.0\"?>\n<nta>\n<declaration>clock x, y;</declaration>\n\
        <template><name>P</name><location id=\"a\"><name>A</name></location><init ref=\"a\"/></template>\n\
        <template><name>Q</name>\n\
        <location id=\"s\"><name>S</name><label kind=\"invariant\">x' == 0 &amp;&amp; y &lt;= 2</label></location>\n\
        <location id=\"t\"><name>T</name></location><init ref=\"s\"/>\n\
        <transition><source ref=\"s\"/><target ref=\"t\"/><label kind=\"guard\">y == 2</label></transition>\n\
        </template>\n<system>system P, Q;</system>\n</nta>\n";
    let m = uppaal::import(xml).unwrap_or_else(|e| panic!("{e}"));
    let (_, verdicts) = answers(
        &m.network,
        &[
            "A[] (Q.S imply x == 0)",
            "E<> Q.T && y == 4 && x == 2",
            "E<> x == 1 && y == 1",
        ],
    );
    assert_eq!(verdicts, [true, true, false]);
}

#[test]
fn other_clock_rates_are_rejected_with_their_lines() {
    let cases = [
        ("x' == 2", "the clock rate `x' == 2`"),
        ("x' == n", "the clock rate `x' == n`"),
        ("x' == 0 || x &lt;= 1", "other than an invariant conjunct"),
        ("x' &lt;= 1", "other than an invariant conjunct"),
    ];
    for (inv, construct) in cases {
        let xml = two_locations(
            "clock x;\nint n;",
            "",
            &format!("\n{}", invariant(inv)),
            "",
            "system P;",
        );
        match import_error(&xml) {
            ImportError::Unsupported {
                line, construct: c, ..
            } => {
                assert!(c.contains(construct), "`{c}` should name {construct}");
                assert_eq!(line, line_of(&xml, "x'"), "{inv}");
            }
            e => panic!("{inv}: {e}"),
        }
    }
    // Text that is not ASCII is an error, not a split inside a character.
    let xml = two_locations(
        "clock x;",
        "",
        &format!("\n{}", invariant("x' == 0 &amp;&amp; é &lt;= 1")),
        "",
        "system P;",
    );
    assert!(uppaal::import(&xml).is_err());
    // A rate on a name that is no clock is an unknown clock, on its line.
    let xml = two_locations(
        "int n;",
        "",
        &format!("\n{}", invariant("n' == 0")),
        "",
        "system P;",
    );
    match import_error(&xml) {
        ImportError::Model { line, error } => {
            assert_eq!(line, line_of(&xml, "n'"));
            assert!(error.to_string().contains("unknown clock `n`"), "{error}");
        }
        e => panic!("{e}"),
    }
}

#[test]
fn stopwatches_round_trip() {
    let xml = two_locations(
        "clock x, y;",
        &invariant("y &lt;= 3 &amp;&amp; x' == 0"),
        "",
        "<label kind=\"guard\">y == 3</label>",
        "system P;",
    );
    let m = uppaal::import(&xml).unwrap_or_else(|e| panic!("{e}"));
    let out = round_trip(
        &m.network,
        &["E<> P.B && x == 0 && y == 3", "E<> P.A && x > 0"],
    );
    assert!(out.contains("x&apos; == 0"), "{out}");
}

/// A statistical model's branchpoint: `A -> bp` (guard `x >= 1`, sync `go!`,
/// update `n = 1`) with branches `bp -> B` (weight 3, `n += 1`) and
/// `bp -> C` (weight 1, `n = 0`) becomes the edges `A -> B` and `A -> C`,
/// each with the guard and sync and the two updates in order: B is reached
/// with n == 2, C with n == 0, never B with another value.
fn branching(extra_branch: &str) -> String {
    format!(
        "<?xml version=\"1.0\"?>\n<nta>\n<declaration>int[0,3] n; chan go;</declaration>\n\
         <template><name>P</name><declaration>clock x;</declaration>\n\
         <location id=\"a\"><name>A</name></location>\n\
         <location id=\"b\"><name>B</name></location>\n\
         <location id=\"c\"><name>C</name><label kind=\"exponentialrate\">2</label></location>\n\
         <branchpoint id=\"bp\"/>\n<init ref=\"a\"/>\n\
         <transition><source ref=\"a\"/><target ref=\"bp\"/>\
         <label kind=\"guard\">x &gt;= 1</label><label kind=\"synchronisation\">go!</label>\
         <label kind=\"assignment\">n = 1</label></transition>\n\
         <transition><source ref=\"bp\"/><target ref=\"b\"/>\
         <label kind=\"assignment\">n += 1</label><label kind=\"probability\">3</label></transition>\n\
         <transition><source ref=\"bp\"/><target ref=\"c\"/>\
         <label kind=\"assignment\">n = 0</label><label kind=\"probability\">1</label>{extra_branch}</transition>\n\
         </template>\n\
         <template><name>R</name><location id=\"r\"><name>R0</name></location><init ref=\"r\"/>\
         <transition><source ref=\"r\"/><target ref=\"r\"/><label kind=\"synchronisation\">go?</label></transition></template>\n\
         <system>system P, R;</system>\n</nta>\n"
    )
}

#[test]
fn branchpoints_are_a_nondeterministic_choice() {
    let m = uppaal::import(&branching("")).unwrap_or_else(|e| panic!("{e}"));
    let p = &m.network.processes()[0];
    assert_eq!(p.edges.len(), 2);
    let (_, verdicts) = answers(
        &m.network,
        &[
            "E<> P.B",
            "E<> P.C",
            "A[] (P.B imply n == 2)",
            "A[] (P.C imply n == 0)",
            "A[] (P.A imply n == 0)",
            "E<> P.B && P.x < 1",
            "A<> (P.B || P.C)",
        ],
    );
    // A<> fails: P may wait in A forever (A has no invariant).
    assert_eq!(verdicts, [true, true, true, true, true, false, false]);
}

#[test]
fn a_branch_with_a_guard_is_rejected_with_its_line() {
    let xml = branching("<label kind=\"guard\">n == 1</label>");
    match import_error(&xml) {
        ImportError::Unsupported {
            line, construct, ..
        } => {
            assert!(construct.contains("leaving a branchpoint"), "{construct}");
            assert_eq!(
                line,
                line_of(&xml, "<transition><source ref=\"bp\"/><target ref=\"c\"")
            );
        }
        e => panic!("{e}"),
    }
}

/// `P` may send on `a` (to `B`), send on `b` once `x >= 2` (to `C`), or
/// take an internal edge, to `D` while `x < 2` and to `E` from then on;
/// `R` receives on both channels at any time. Priorities do not force a
/// transition (time may still pass), they only block lower ones.
fn prioritised(chan_priority: &str, system: &str) -> String {
    format!(
        "<?xml version=\"1.0\"?>\n<nta>\n<declaration>chan a, b;\n{chan_priority}</declaration>\n\
         <template><name>P</name><declaration>clock x;</declaration>\n\
         <location id=\"a\"><name>A</name></location><location id=\"b\"><name>B</name></location>\n\
         <location id=\"c\"><name>C</name></location><location id=\"d\"><name>D</name></location>\
         <location id=\"e\"><name>E</name></location>\n\
         <init ref=\"a\"/>\n\
         <transition><source ref=\"a\"/><target ref=\"b\"/><label kind=\"synchronisation\">a!</label></transition>\n\
         <transition><source ref=\"a\"/><target ref=\"c\"/><label kind=\"guard\">x &gt;= 2</label>\
         <label kind=\"synchronisation\">b!</label></transition>\n\
         <transition><source ref=\"a\"/><target ref=\"d\"/><label kind=\"guard\">x &lt; 2</label></transition>\n\
         <transition><source ref=\"a\"/><target ref=\"e\"/><label kind=\"guard\">x &gt;= 2</label></transition>\n\
         </template>\n\
         <template><name>R</name><location id=\"r\"><name>R0</name></location><init ref=\"r\"/>\n\
         <transition><source ref=\"r\"/><target ref=\"r\"/><label kind=\"synchronisation\">a?</label></transition>\n\
         <transition><source ref=\"r\"/><target ref=\"r\"/><label kind=\"synchronisation\">b?</label></transition>\n\
         </template>\n<system>{system}</system>\n</nta>\n"
    )
}

const PRIORITY_QUERIES: [&str; 4] = ["E<> P.B", "E<> P.C", "E<> P.D", "E<> P.E"];

#[test]
fn channel_priorities_block_lower_transitions() {
    let verdicts = |decl: &str| {
        let m = uppaal::import(&prioritised(decl, "system P, R;"))
            .unwrap_or_else(|e| panic!("{decl}: {e}"));
        answers(&m.network, &PRIORITY_QUERIES).1
    };
    // No priorities: everything.
    assert_eq!(verdicts(""), [true, true, true, true]);
    // `a` below the internal edges' default level: never taken, since one
    // internal edge is enabled in A at any time.
    assert_eq!(
        verdicts("chan priority a &lt; default;"),
        [false, true, true, true]
    );
    // `b` above the default too: from x == 2 on it blocks the internal
    // edge to E.
    assert_eq!(
        verdicts("chan priority a &lt; default &lt; b;"),
        [false, true, true, false]
    );
    // Without `default`, unnamed channels and internal edges share the
    // lowest group's level, here `a`'s: `a` and the internal edges tie.
    assert_eq!(
        verdicts("chan priority a &lt; b;"),
        [true, true, true, false]
    );
    // `,` puts channels at one level: `a`, always enabled, blocks both
    // internal edges.
    assert_eq!(
        verdicts("chan priority default &lt; a, b;"),
        [true, true, false, false]
    );
}

#[test]
fn process_priorities_take_the_highest_participant() {
    // `P < R`: a synchronisation has R's level, the internal edges P's
    // lower one: they are blocked, since `a` is always enabled.
    let m = uppaal::import(&prioritised("", "system P &lt; R;")).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(
        answers(&m.network, &PRIORITY_QUERIES).1,
        [true, true, false, false]
    );
    // `R < P`: every transition of P has P's level; nothing is blocked.
    let m = uppaal::import(&prioritised("", "system R &lt; P;")).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(
        answers(&m.network, &PRIORITY_QUERIES).1,
        [true, true, true, true]
    );
    // Channels first, then processes: with `R < P` and `b` above the
    // default, `b` blocks everything else from x == 2 on.
    let m = uppaal::import(&prioritised(
        "chan priority default &lt; b;",
        "system R &lt; P;",
    ))
    .unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(
        answers(&m.network, &PRIORITY_QUERIES).1,
        [true, true, true, false]
    );
}

#[test]
fn priorities_round_trip_and_unknown_channels_are_errors() {
    let m = uppaal::import(&prioritised(
        "chan priority a &lt; default &lt; b;",
        "system P &lt; R;",
    ))
    .unwrap_or_else(|e| panic!("{e}"));
    let out = round_trip(&m.network, &PRIORITY_QUERIES);
    assert!(
        out.contains("chan priority a &lt; default &lt; b;"),
        "{out}"
    );
    // (`R` is renamed: the exporter avoids names UPPAAL reserves.)
    assert!(out.contains("system P &lt; R"), "{out}");
    let xml = prioritised("chan priority a &lt; nope;", "system P, R;");
    match import_error(&xml) {
        ImportError::Model { line, error } => {
            assert_eq!(line, line_of(&xml, "chan priority"));
            assert!(
                error.to_string().contains("unknown channel `nope`"),
                "{error}"
            );
        }
        e => panic!("{e}"),
    }
}

#[test]
fn constants_may_call_functions_with_constant_arguments() {
    let global =
        "int prio(int task) {\n  if (task == 0) return 0;\n  else return 10 - task + 1;\n}\n\
        int sum_to(int n) { int s = 0; for (int i = 1; i &lt;= n; i++) s += i; return s; }\n\
        const int A = prio(3);\nconst int S = sum_to(4);\nconst int T[2] = {A, prio(0)};\n\
        int[0,20] x = A;";
    let steps = [(
        "x == 8 &amp;&amp; S == 10 &amp;&amp; T[0] == 8 &amp;&amp; T[1] == 0",
        "",
    )];
    let m = uppaal::import(&walk(global, "", &steps, &[], "system P;"))
        .unwrap_or_else(|e| panic!("{e}"));
    let (_, verdicts) = answers(&m.network, &["E<> P.L1", "E<> x != 8"]);
    assert_eq!(verdicts, [true, false]);
    // A call that reads a variable is no constant.
    let xml = walk(
        "int[0,9] v;\nint get() { return v; }\nconst int B = get();",
        "",
        &[],
        &[],
        "system P;",
    );
    match import_error(&xml) {
        ImportError::Model { line, error } => {
            assert!(error.to_string().contains("get()"), "{error}");
            assert_eq!(line, line_of(&xml, "const int B"));
        }
        e => panic!("{e}"),
    }
}

#[test]
fn arrays_and_structs_may_be_initialised_with_copies() {
    let global = "typedef int values_t[3][2];\n\
        const int values[3][2] = {{0, 10}, {5, 8}, {3, 6}};\nvalues_t v2 = values;\n\
        typedef struct { int[0,9] a; int[0,9] b; } s_t;\nconst s_t S = {3, 4};\ns_t s2 = S;\n\
        const int P[3] = {1, 2, 3};\nint[0,9] p[3] = P;";
    let steps = [(
        "v2[2][1] == 6 &amp;&amp; v2[1][0] == 5 &amp;&amp; s2.a == 3 &amp;&amp; s2.b == 4 \
         &amp;&amp; p[2] == 3",
        "",
    )];
    let m = uppaal::import(&walk(global, "", &steps, &[], "system P;"))
        .unwrap_or_else(|e| panic!("{e}"));
    let (_, verdicts) = answers(&m.network, &["E<> P.L1", "E<> P.L0 && v2[0] != 0"]);
    assert_eq!(verdicts, [true, false]);
    let cases = [
        ("int[0,9] p[3] = 5;", "a list"),
        (
            "typedef int row_t[2];\nconst int Q[3][2] = {{1, 2}, {3, 4}, {5, 6}};\nrow_t m[2] = Q;",
            "different type",
        ),
    ];
    for (global, message) in cases {
        let xml = walk(global, "", &[], &[], "system P;");
        let e = import_error(&xml);
        assert!(e.to_string().contains(message), "{e}");
    }
}

#[test]
fn increments_of_elements_and_fields_inside_expressions() {
    // `enq` appends at the queue's `len` and counts it; `++c[1]` reads the
    // new value, `c[1]--` the old one.
    let global = "typedef struct { int[0,9] list[3]; int[0,3] len; } q_t;\n\
        q_t rq[2];\nint[0,1] r = 1;\nint[0,9] c[2];\nint[0,9] got;\n\
        void enq(int v) { rq[r].list[rq[r].len++] = v; }";
    let steps = [
        ("", "enq(4), enq(5), got = ++c[1] + c[0], c[0] = c[1]--"),
        (
            "rq[1].list[0] == 4 &amp;&amp; rq[1].list[1] == 5 &amp;&amp; rq[1].len == 2 \
             &amp;&amp; rq[0].len == 0 &amp;&amp; got == 1 &amp;&amp; c[0] == 1 &amp;&amp; c[1] == 0",
            "",
        ),
    ];
    let m = uppaal::import(&walk(global, "", &steps, &[], "system P;"))
        .unwrap_or_else(|e| panic!("{e}"));
    let (_, verdicts) = answers(&m.network, &["E<> P.L2", "E<> P.L1 && got != 1"]);
    assert_eq!(verdicts, [true, false]);
    let xml = walk(
        "int[0,9] c[2];",
        "",
        &[("", "c[0] = c[0]++")],
        &[],
        "system P;",
    );
    match import_error(&xml) {
        ImportError::Unsupported {
            line, construct, ..
        } => {
            assert!(construct.contains("also steps"), "{construct}");
            assert_eq!(line, line_of(&xml, "c[0] = c[0]++"));
        }
        e => panic!("{e}"),
    }
}

/// The verdict of the file's query of `xml` on both engines, and the
/// query as stored.
fn query_answer(xml: &str) -> (String, bool) {
    let m = uppaal::import(xml).unwrap_or_else(|e| panic!("{e}\n{xml}"));
    let text = m.queries[0].text.clone();
    assert_eq!(m.queries[0].problem, None, "{text}");
    (text.clone(), answers(&m.network, &[&text]).1[0])
}

#[test]
fn arrays_sized_by_a_range_type_are_indexed_by_its_values() {
    let global = "typedef int[1,3] id_t;\nint[0,9] a[id_t];\n\
                  const int W[id_t] = {10, 20, 30};\nconst int H = W[3] / 10;";
    let labels = "<label kind=\"assignment\">a[1] = H, a[3] = W[2] / 10</label>";
    let cases = [
        (
            "E&lt;&gt; P.B &amp;&amp; a[1] == 3 &amp;&amp; a[3] == 2",
            true,
        ),
        ("E&lt;&gt; a[2] != 0", false),
        ("A[] forall (i : id_t) a[i] &lt;= 3", true),
    ];
    for (query, verdict) in cases {
        let xml = skeleton(global, "", labels, "system P;", query);
        assert_eq!(query_answer(&xml).1, verdict, "{query}");
    }
    // Index 0 is outside `int[1,3]`: a model error, when the file is read
    // for a constant index, on both engines for a computed one.
    let xml = plain(global, "", "<label kind=\"assignment\">a[0] = 1</label>");
    match import_error(&xml) {
        ImportError::Model { line, error } => {
            assert!(error.to_string().contains("out of bounds"), "{error}");
            assert_eq!(line, line_of(&xml, "a[0] = 1"));
        }
        e => panic!("{e}"),
    }
    use clocksmith_symbolic::check::CheckError;
    use clocksmith_symbolic::semantics::FaultKind;
    let global = format!("{global}\nint[0,3] k;");
    let xml = plain(&global, "", "<label kind=\"assignment\">a[k] = 1</label>");
    let m = uppaal::import(&xml).unwrap_or_else(|e| panic!("{e}"));
    let mut explicit = ExplicitChecker::new(&m.network).expect("explicit checker");
    let mut symbolic = SymbolicChecker::new(&m.network).expect("symbolic checker");
    for (engine, result) in [
        ("explicit", explicit.check("E<> P.B")),
        ("symbolic", symbolic.check("E<> P.B")),
    ] {
        match result {
            Err(CheckError::Fault(report)) => assert!(
                matches!(
                    report.fault.kind,
                    FaultKind::IndexOutOfBounds { index: -1, .. }
                ),
                "{engine}: {:?}",
                report.fault.kind
            ),
            other => panic!("{engine}: {other:?}"),
        }
    }
}

#[test]
fn constant_structs_and_arrays_hold_booleans_and_nested_fields() {
    let global = "typedef int[0,3] k_t;\n\
                  typedef struct { bool on; k_t k; int v[2]; } cfg_t;\n\
                  const cfg_t C = {true, 2, {4, 5}};\nconst cfg_t D = C;\n\
                  const bool T[2][2] = {{0, 1}, {1, 0}};\nconst bool U[2] = {true, false};\n\
                  int[0,9] n;";
    let guard = |g: &str| {
        format!("<label kind=\"guard\">{g}</label><label kind=\"assignment\">n = D.v[1]</label>")
    };
    let cases = [
        (
            "C.on &amp;&amp; T[0][1] &amp;&amp; !T[1][1] &amp;&amp; U[0] &amp;&amp; D.k == 2",
            true,
        ),
        ("T[1][1] || U[1]", false),
        ("D.on == C.on &amp;&amp; C.v[0] + D.v[1] == 9", true),
    ];
    for (g, verdict) in cases {
        let xml = skeleton(
            global,
            "",
            &guard(g),
            "system P;",
            "E&lt;&gt; P.B &amp;&amp; n == 5",
        );
        assert_eq!(query_answer(&xml).1, verdict, "{g}");
    }
}

#[test]
fn a_clock_reference_may_be_indexed_by_a_process_parameter() {
    let labels = "<label kind=\"guard\">c &gt;= 2</label><label kind=\"assignment\">c = 0</label>";
    let with_param = |system: &str, global: &str| {
        skeleton(
            global,
            "",
            labels,
            system,
            "E&lt;&gt; Q(0).B &amp;&amp; Q(1).B",
        )
        .replace(
            "<name>P</name>",
            "<name>P</name>\n<parameter>clock &amp;c, const int[0,1] id</parameter>",
        )
    };
    let indexed = with_param(
        "Q(const int[0,1] id) = P(x[id], id);\nsystem Q;",
        "clock x[2];",
    );
    let m = uppaal::import(&indexed).unwrap_or_else(|e| panic!("{e}"));
    let (states, verdicts) = file_answers(&m);
    assert_eq!(verdicts, [true]);
    // The same network with the clocks bound one by one.
    let one_by_one = with_param(
        "Q0 = P(x0, 0);\nQ1 = P(x1, 1);\nsystem Q0, Q1;",
        "clock x0, x1;",
    )
    .replace("Q(0).B &amp;&amp; Q(1).B", "Q0.B &amp;&amp; Q1.B");
    let m = uppaal::import(&one_by_one).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(file_answers(&m), (states, vec![true]));
}

#[test]
fn queries_name_struct_fields_and_elements_as_labels_do() {
    let global = "struct { int[0,3] f; bool b; } s;\n\
                  typedef struct { int[0,3] len; } q_t;\nq_t rq[2];\nint[0,3] m[2][3];";
    let local = "struct { int[0,3] f; } t;";
    let labels = "<label kind=\"assignment\">s.f = 2, rq[1].len = 2, t.f = 1, m[1][2] = 3</label>";
    let cases = [
        ("E&lt;&gt; s.f == 2", "E<> s.f == 2", true),
        ("E&lt;&gt; rq[1].len == 2", "E<> rq.len[1] == 2", true),
        ("E&lt;&gt; rq[0].len == 2", "E<> rq.len[0] == 2", false),
        ("A[] P.t.f &lt;= 1", "A[] P.t.f <= 1", true),
        (
            "E&lt;&gt; P.B &amp;&amp; P.t.f == 1 &amp;&amp; m[1][2] == 3",
            "",
            true,
        ),
        ("A[] !s.b", "A[] not s.b", true),
    ];
    for (query, stored, verdict) in cases {
        let xml = skeleton(global, local, labels, "system P;", query);
        let (text, holds) = query_answer(&xml);
        if !stored.is_empty() {
            assert_eq!(text, stored);
        }
        assert_eq!(holds, verdict, "{query}");
        // The export writes the flattened names back, renamed.
        let m = uppaal::import(&xml).unwrap_or_else(|e| panic!("{e}"));
        round_trip(&m.network, &[&text]);
    }
    let xml = skeleton(global, local, labels, "system P;", "E&lt;&gt; s.g == 2");
    let m = uppaal::import(&xml).unwrap_or_else(|e| panic!("{e}"));
    let problem = m.queries[0].problem.clone().expect("an unknown field");
    assert!(problem.contains("no field `g`"), "{problem}");
}

#[test]
fn clocks_may_be_initialised_with_zero_only() {
    let m = uppaal::import(&plain(
        "clock x = 0;",
        "",
        "<label kind=\"guard\">x &gt;= 1</label>",
    ))
    .unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(answers(&m.network, &["E<> P.B"]).1, [true]);
}

#[test]
fn dynamic_templates_external_functions_doubles_and_powers_are_named() {
    let guard = |g: &str| format!("<label kind=\"guard\">{g}</label>");
    let cases: Vec<(String, &str, &str)> = vec![
        (
            plain("dynamic Child(const int id);\nint n;", "", ""),
            "dynamic Child",
            "a dynamic template (`dynamic Child`)",
        ),
        (
            plain("import \"libm\" { int f(int a); };", "", ""),
            "import",
            "external functions: `import \"libm\"`",
        ),
        (
            plain("clock x = 10.0;", "", ""),
            "clock x",
            "a clock initial value other than 0",
        ),
        (
            plain("clock x;", "", &guard("x &lt; 1.5")),
            "x &lt; 1.5",
            "a non-integer constant (`1.5`)",
        ),
        (
            plain("const int N = 2 ** 3;", "", ""),
            "2 **",
            "the power operator `**`",
        ),
    ];
    for (xml, needle, construct) in &cases {
        match import_error(xml) {
            ImportError::Unsupported {
                line, construct: c, ..
            } => {
                assert_eq!(c, *construct);
                assert_eq!(line, line_of(xml, needle), "{construct}");
            }
            e => panic!("{construct}: {e}"),
        }
    }
}
