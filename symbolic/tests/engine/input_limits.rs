//! Small inputs that used to crash or stall the readers: each is generated
//! here, read, and must give a clear error (or the model) quickly. The
//! bounds are those of `clocksmith_symbolic::model::limits` and of the
//! parsers' nesting (`syntax::MAX_NESTING`, `syntax::MAX_DEPTH`).

use clocksmith_symbolic::format::{tchecker, uppaal, ImportError};
use clocksmith_symbolic::model::limits::{MAX_ARRAY_LEN, MAX_PROCESSES};
use clocksmith_symbolic::model::{ModelError, NetworkBuilder};
use clocksmith_symbolic::syntax;
use std::time::{Duration, Instant};

/// An UPPAAL file with `decls` as its global declarations and one template.
fn nta(decls: &str) -> String {
    nta_with(decls, "", "system P;")
}

fn nta_with(decls: &str, params: &str, system: &str) -> String {
    format!(
        "<nta><declaration>{decls}</declaration><template><name>P</name>\
         <parameter>{params}</parameter><location id=\"a\"/><init ref=\"a\"/></template>\
         <system>{system}</system></nta>"
    )
}

fn uppaal_error(xml: &str) -> String {
    match uppaal::import(xml) {
        Ok(_) => panic!("imported:\n{xml}"),
        Err(e) => e.to_string(),
    }
}

fn tchecker_error(text: &str) -> String {
    match tchecker::import(text) {
        Ok(_) => panic!("imported:\n{text}"),
        Err(e) => e.to_string(),
    }
}

fn assert_mentions(message: &str, parts: &[&str]) {
    for p in parts {
        let shown = &message[..message.len().min(300)];
        assert!(message.contains(p), "`{p}` not in: {shown}");
    }
}

const I64_MAX: i64 = i64::MAX;

// ------------------------------------------------------------- processes

#[test]
fn a_template_over_all_of_i64_is_refused() {
    let xml = nta_with("", &format!("const int[0,{I64_MAX}] i"), "system P;");
    assert_mentions(&uppaal_error(&xml), &["9223372036854775808 processes"]);
}

#[test]
fn a_partial_instantiation_over_all_of_i64_is_refused() {
    let big = format!("int[0,{I64_MAX}]");
    let xml = nta_with(
        "",
        &format!("const {big} i, const {big} j"),
        &format!("Q(const {big} k) = P(k, 1); system Q;"),
    );
    let e = uppaal_error(&xml);
    assert_mentions(&e, &["line 1", "processes", &MAX_PROCESSES.to_string()]);
}

#[test]
fn the_builder_counts_processes_before_making_them() {
    let mut b = NetworkBuilder::new();
    let t = b.template("P");
    t.param("i", 0, I64_MAX);
    t.param("j", i64::MIN, I64_MAX);
    t.location("A").initial();
    b.instances("P");
    let e = b.build().unwrap_err();
    assert!(matches!(e, ModelError::TooLarge { .. }), "{e}");
}

// ---------------------------------------------------------- declarations

#[test]
fn huge_uppaal_arrays_are_refused_naming_the_declaration() {
    for (decl, name) in [
        ("int a[100000000];", "a"),
        ("bool b[100000000];", "b"),
        ("chan c[100000000];", "c"),
        ("clock x[4294967296];", "x"),
        ("int m[10000][10000];", "m"),
    ] {
        let e = uppaal_error(&nta(&format!("\n\n{decl}")));
        assert_mentions(&e, &["line 3", name]);
    }
}

#[test]
fn an_array_of_no_elements_is_not_called_an_empty_range() {
    let e = uppaal_error(&nta("int a[0];"));
    assert_mentions(&e, &["`a` has length 0", "at least one element"]);
    assert!(!e.contains("range"), "{e}");
}

#[test]
fn the_largest_array_allowed_still_builds() {
    let mut b = NetworkBuilder::new();
    b.int_array("a", 0, 1, MAX_ARRAY_LEN, [0]);
    b.automaton("P").location("A").initial();
    assert_eq!(b.build().unwrap().vars().len(), MAX_ARRAY_LEN as usize);
    let mut b = NetworkBuilder::new();
    b.int_array("a", 0, 1, MAX_ARRAY_LEN + 1, [0]);
    b.automaton("P").location("A").initial();
    assert!(matches!(b.build(), Err(ModelError::TooLarge { .. })));
}

#[test]
fn huge_tchecker_arrays_are_refused() {
    for decl in ["int:100000000:0:1:0:v", "clock:4294967296:x"] {
        let text = format!("system:s\n{decl}\nprocess:P\nlocation:P:l{{initial:}}\n");
        assert_mentions(&tchecker_error(&text), &["line 2", "more than"]);
    }
}

// -------------------------------------------------------------- nesting

#[test]
fn thousands_of_tchecker_prefix_operators_are_an_error() {
    for prefix in ["!", "-"] {
        let text = format!(
            "system:s\nint:1:0:1:0:v\nprocess:P\nlocation:P:l{{initial: : invariant: {}v == 0}}\n",
            prefix.repeat(12_000)
        );
        assert_mentions(&tchecker_error(&text), &["line 4", "nested too deeply"]);
    }
}

#[test]
fn deep_tchecker_brackets_and_long_chains_are_errors() {
    let deep = format!("{}v{}", "(".repeat(5000), ")".repeat(5000));
    let chain = vec!["v"; 20_000].join(" + ");
    let ifs = format!(
        "{}v = 1{}",
        "if v == 0 then ".repeat(3000),
        " end".repeat(3000)
    );
    for (attr, body) in [("provided", deep), ("provided", chain), ("do", ifs)] {
        let text = format!(
            "system:s\nint:1:0:1:0:v\nprocess:P\nevent:e\nlocation:P:l{{initial:}}\nedge:P:l:l:e{{{attr}: {body}}}\n"
        );
        let e = tchecker_error(&text);
        assert_mentions(&e, &["line 6", "nested too deeply"]);
    }
}

#[test]
fn a_tchecker_chain_within_the_bound_still_reads() {
    let chain = vec!["v"; 100].join(" + ");
    let text = format!(
        "system:s\nint:1:0:1:0:v\nprocess:P\nevent:e\nlocation:P:l{{initial:}}\nedge:P:l:l:e{{provided: {chain} >= 0}}\n"
    );
    tchecker::import(&text).unwrap();
}

#[test]
fn deep_expressions_in_uppaal_labels_are_errors() {
    let deep = [
        format!("{}x", "!".repeat(12_000)),
        // `--` would be a decrement: a rejection of its own.
        format!("{}x", "- ".repeat(12_000)),
        format!("{}x{}", "(".repeat(5000), ")".repeat(5000)),
        vec!["x"; 20_000].join(" + "),
    ];
    for guard in deep {
        let guard = guard.replace('<', "&lt;");
        let xml = format!(
            "<nta><declaration>int x;</declaration><template><name>P</name>\
             <location id=\"a\"/><init ref=\"a\"/><transition><source ref=\"a\"/><target ref=\"a\"/>\
             <label kind=\"guard\">{guard}</label></transition></template><system>system P;</system></nta>"
        );
        assert_mentions(&uppaal_error(&xml), &["nested too deeply"]);
    }
}

#[test]
fn deep_uppaal_statements_are_errors() {
    let ifs = format!("void f() {{ {} x = 1; }}", "if (x == 0) ".repeat(5000));
    let elses = format!(
        "void f() {{ if (x == 0) x = 1; {} }}",
        "else if (x == 1) x = 2; ".repeat(5000)
    );
    for body in [ifs, elses] {
        let e = uppaal_error(&nta(&format!("int x;\n{body}")));
        assert_mentions(&e, &["nested too deeply"]);
    }
}

#[test]
fn deep_queries_are_errors() {
    for q in [
        format!("E<> {}x", "!".repeat(12_000)),
        format!("{}true", "A[] ".repeat(12_000)),
        format!("{}true", "not ".repeat(12_000)),
        format!("E<> {}", vec!["x"; 20_000].join(" && ")),
    ] {
        let e = syntax::parse_question(&q).unwrap_err().to_string();
        assert!(
            e.starts_with("nested too deeply"),
            "{}",
            &e[..e.len().min(200)]
        );
    }
}

// ------------------------------------------------------------- entities

#[test]
fn entity_expansion_is_bounded() {
    let big = "a".repeat(10_000);
    let wide = "&a;".repeat(255);
    let xml = format!(
        "<?xml version=\"1.0\"?>\n<!DOCTYPE nta [\n<!ENTITY a \"{big}\">\n<!ENTITY b \"{wide}\">\n]>\n{}",
        nta(&format!("// {}", "&b;".repeat(10_000)))
    );
    let start = Instant::now();
    let e = uppaal_error(&xml);
    assert!(start.elapsed() < Duration::from_secs(2));
    assert_mentions(&e, &["line 3", "entities that expand"]);
}

#[test]
fn a_few_small_entities_are_read() {
    let xml = format!(
        "<?xml version=\"1.0\"?>\n<!DOCTYPE nta [\n<!ENTITY n \"3\">\n]>\n{}",
        nta("const int N = &n;;")
    );
    let model = uppaal::import(&xml).unwrap();
    assert_eq!(model.network.constants()[0].value, 3);
}

// ---------------------------------------------------------- diagnostics

#[test]
fn duplicate_location_ids_are_refused() {
    let xml = "<nta><template><name>P</name>\n<location id=\"a\"/>\n<location id=\"a\"/><init ref=\"a\"/>\
               </template><system>system P;</system></nta>";
    assert_mentions(&uppaal_error(xml), &["line 3", "id `a`"]);
}

#[test]
fn duplicate_template_names_are_refused() {
    let t = "<template><name>P</name><location id=\"a\"/><init ref=\"a\"/></template>";
    let xml = format!("<nta>{t}\n{t}<system>system P;</system></nta>");
    assert_mentions(&uppaal_error(&xml), &["line 2", "`P` is declared twice"]);
    let mut b = NetworkBuilder::new();
    b.automaton("P").location("A").initial();
    b.automaton("P").location("B").initial();
    assert!(matches!(b.build(), Err(ModelError::DuplicateName { .. })));
}

#[test]
fn error_positions_are_the_same_on_every_run() {
    let xml = nta("int a;\nint a;");
    let first = uppaal_error(&xml);
    for _ in 0..20 {
        assert_eq!(uppaal_error(&xml), first);
    }
}

#[test]
fn a_message_names_its_line_once() {
    let e = uppaal_error(&nta("int x;\n\nint y = z;"));
    assert_eq!(e.matches("line").count(), 1, "{e}");
    assert_mentions(&e, &["line 3"]);
}

#[test]
fn positions_after_entities_point_at_the_right_line() {
    // The error is on the third line of the label, after `&lt;` entities.
    let xml = nta("int x = 1 &lt; 2;\nbool b = 1 &lt; 2 &amp;&amp; true;\nint y = z;");
    let e = uppaal_error(&xml);
    assert_mentions(&e, &["line 3"]);
    if let Err(ImportError::Model { line, .. }) = uppaal::import(&xml) {
        assert_eq!(line, 3);
    }
}

/// Found by the query fuzzer: `E[` is both an until and an element of an
/// array `E`, and trying both at every level took 2^depth steps.
#[test]
fn nested_until_brackets_parse_in_linear_time() {
    let cases = [
        format!("{}x", "E[".repeat(40)),
        format!("E<> {}x{}", "E[".repeat(60), "]".repeat(60)),
        format!("{}x{}", "A[E[".repeat(30), "]".repeat(60)),
        format!("{}p U q{}", "E[".repeat(60), "]".repeat(60)),
    ];
    for q in cases {
        let start = Instant::now();
        let _ = syntax::parse_question(&q);
        let _ = syntax::parse_expr(&q);
        assert!(start.elapsed() < Duration::from_secs(2), "slow: {q}");
    }
}
