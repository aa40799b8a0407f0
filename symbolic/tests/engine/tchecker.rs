//! TChecker import and export: demo files with known verdicts, errors with
//! their lines, and round trips (`import(export(net))` has the reachable
//! states and verdicts of `net`, on both engines) for the example networks
//! and for random networks the format can express.

use crate::common;
use clocksmith_symbolic::check::{CheckError, Checker};
use clocksmith_symbolic::explicit::ExplicitChecker;
use clocksmith_symbolic::format::tchecker::{export, import};
use clocksmith_symbolic::format::{ExportError, ImportError};
use clocksmith_symbolic::model::{ChannelKind, Network, NetworkBuilder};
use clocksmith_symbolic::symbolic::SymbolicChecker;
use clocksmith_symbolic::testing::{gen_case, GenConfig};
use num_bigint::BigUint;

/// Reachable states and verdicts of `queries`, from both engines, which
/// must agree.
fn answers(net: &Network, queries: &[String]) -> Result<(BigUint, Vec<bool>), CheckError> {
    let mut explicit = ExplicitChecker::new(net)?;
    let mut symbolic = SymbolicChecker::new(net)?;
    let n = explicit.reachable_states()?;
    assert_eq!(
        n,
        symbolic.reachable_states()?,
        "engines disagree on states"
    );
    let mut verdicts = Vec::new();
    for q in queries {
        let e = explicit.check(q)?.holds;
        assert_eq!(e, symbolic.check(q)?.holds, "engines disagree on `{q}`");
        verdicts.push(e);
    }
    Ok((n, verdicts))
}

/// Location queries over `net`: every location of each process reachable,
/// and mutual exclusion of every pair of locations of the first two processes.
fn location_queries(net: &Network) -> Vec<String> {
    let mut out = Vec::new();
    let procs = net.processes();
    for p in procs.iter().take(3) {
        for l in &p.locations {
            out.push(format!("E<> {}.{}", p.name, l.name));
        }
    }
    if let [p, q, ..] = procs {
        for a in p.locations.iter().take(3) {
            for b in q.locations.iter().take(3) {
                out.push(format!(
                    "A[] not ({}.{} and {}.{})",
                    p.name, a.name, q.name, b.name
                ));
                out.push(format!(
                    "E<> ({}.{} or not {}.{})",
                    p.name, a.name, q.name, b.name
                ));
            }
        }
    }
    out
}

/// The same queries with the process names of `to` (the processes are in
/// the same order).
fn renamed(queries: &[String], from: &Network, to: &Network) -> Vec<String> {
    queries
        .iter()
        .map(|q| {
            let mut q = format!(" {q}");
            for (a, b) in from.processes().iter().zip(to.processes()) {
                q = q.replace(&format!(" {}.", a.name), &format!(" {}.", b.name));
                q = q.replace(&format!("({}.", a.name), &format!("({}.", b.name));
            }
            q.trim().to_string()
        })
        .collect()
}

/// Whether some edge sends or receives on a fixed binary channel that no
/// other process has an edge to receive or send on.
fn has_dead_binary_sync(net: &Network) -> bool {
    use clocksmith_symbolic::model::ChannelRef;
    let ends = |p: usize| {
        net.processes()[p]
            .edges
            .iter()
            .filter_map(|e| match &e.sync {
                Some(s) => match s.channel {
                    ChannelRef::Fixed(c) if !net.channel(c).kind.broadcast => {
                        Some((c, s.direction))
                    }
                    _ => None,
                },
                None => None,
            })
    };
    (0..net.processes().len()).any(|p| {
        ends(p).any(|(c, d)| {
            !(0..net.processes().len())
                .filter(|q| *q != p)
                .any(|q| ends(q).any(|(c2, d2)| c2 == c && d2 != d))
        })
    })
}

/// Checks the round trip of `net`; `Ok(false)` if TChecker cannot express it.
fn round_trip(net: &Network) -> Result<bool, String> {
    let queries = location_queries(net);
    let refs: Vec<&str> = queries.iter().map(String::as_str).collect();
    let text = match export(net, &refs) {
        Ok(t) => t,
        Err(ExportError::Unsupported { .. }) => return Ok(false),
        Err(e) => return Err(e.to_string()),
    };
    let model = import(&text).map_err(|e| format!("{e}\n{text}"))?;
    let back = &model.network;
    let original = match answers(net, &queries) {
        Ok(a) => a,
        // A model error: TChecker would skip the transition (documented).
        Err(CheckError::Fault(_)) => return Ok(false),
        Err(e) => return Err(e.to_string()),
    };
    let again = answers(back, &renamed(&queries, net, back)).map_err(|e| format!("{e}\n{text}"))?;
    // The export leaves out binary synchronisations that can never happen,
    // and with them the clock constants of their guards: the network read
    // back may then cap a clock lower and count fewer (integer-time) states,
    // with the same verdicts.
    let same = if has_dead_binary_sync(net) {
        original.1 == again.1
    } else {
        original == again
    };
    if !same {
        return Err(format!(
            "round trip changed states/verdicts: {:?} vs {:?}\n{text}",
            original, again
        ));
    }
    // The labels answer each query: E<> p holds iff, for some disjunct, a
    // state carrying all its labels is reachable.
    let label_query = |label: &str| {
        model
            .queries
            .iter()
            .find(|q| q.comment.as_deref() == Some(&format!("label {label}")))
            .map(|q| q.text.trim_start_matches("E<> ").to_string())
    };
    for (i, q) in queries.iter().enumerate() {
        let mut disjuncts = Vec::new();
        for j in 0.. {
            let conj: Vec<String> = (0..back.processes().len())
                .filter_map(|p| label_query(&format!("q{i}_{j}_{p}")))
                .collect();
            if conj.is_empty() {
                // Disjuncts are numbered densely except for dropped empty ones.
                if j > 64 {
                    break;
                }
                continue;
            }
            disjuncts.push(format!("({})", conj.join(" and ")));
        }
        let reach = if disjuncts.is_empty() {
            false
        } else {
            let text = format!("E<> ({})", disjuncts.join(" or "));
            answers(back, &[text]).map_err(|e| e.to_string())?.1[0]
        };
        let holds = if q.starts_with("A[]") { !reach } else { reach };
        if holds != original.1[i] {
            return Err(format!("labels of `{q}` answer {holds}\n{text}"));
        }
    }
    Ok(true)
}

#[test]
fn fischer_round_trips() {
    for n in 2..=3 {
        for weak in [false, true] {
            let net = common::fischer(n, 2, weak);
            assert_eq!(round_trip(&net), Ok(true), "Fischer n={n} weak={weak}");
        }
    }
}

/// A network with every kind of synchronisation the export writes: binary,
/// broadcast with guarded receivers (complement edges), committed and
/// urgent locations, arrays, selects.
fn channels_net() -> Network {
    let mut b = NetworkBuilder::new();
    b.int_array("a", 0, 3, 2, [0]);
    b.int("n", 0, 5, 0);
    b.channel("go", ChannelKind::BINARY);
    b.channel("all", ChannelKind::BROADCAST);
    let s = b.automaton("S");
    s.clock("x");
    s.location("I").initial().invariant("x <= 3");
    s.location("C").committed();
    s.location("U").urgent();
    s.edge("I", "C").guard("x >= 1").sync("go!").update("x = 0");
    s.edge("C", "U").sync("all!").update("n = n + 1");
    s.edge("U", "I")
        .select("i", 0, 1)
        .guard("a[i] < 3")
        .update("a[i] = a[i] + 1");
    // An update testing a clock: one TChecker edge per branch.
    s.edge("I", "I")
        .guard("n < 4")
        .update("if (x >= 2) { n = n + 1; } else { x = 0; }");
    let r = b.automaton("R");
    r.location("A").initial();
    r.location("B");
    r.edge("A", "B").sync("go?");
    r.edge("B", "A").guard("n < 2").sync("all?");
    r.edge("A", "A").guard("n >= 1 || a[0] == 2").sync("all?");
    let q = b.automaton("Q");
    q.location("A").initial();
    q.location("D");
    q.edge("A", "D").guard("n == 2").sync("all?");
    b.build().expect("builds")
}

#[test]
fn channels_round_trip() {
    let net = channels_net();
    assert_eq!(round_trip(&net), Ok(true));
    let text = export(&net, &[]).expect("exports");
    assert!(
        text.contains("edge:S:I:I:tau{provided:n<4 && S.x>=2 : do:n=(n+1)}"),
        "{text}"
    );
    assert!(
        text.contains("edge:S:I:I:tau{provided:n<4 && S.x<2 : do:S.x=0}"),
        "{text}"
    );
}

#[test]
fn random_networks_round_trip() {
    let config = GenConfig::without_faults();
    let mut exported = 0;
    for seed in 0..150 {
        let case = gen_case(seed, &config);
        let Ok(net) = case.net.build() else { continue };
        match round_trip(&net) {
            Ok(true) => exported += 1,
            Ok(false) => {}
            Err(e) => panic!("seed {seed}: {e}\n{case}"),
        }
    }
    assert!(
        exported >= 20,
        "only {exported} of 150 random networks exported"
    );
}

fn demo(name: &str) -> clocksmith_symbolic::format::Model {
    let path = format!(
        "{}/tests/models/tchecker/{name}",
        env!("CARGO_MANIFEST_DIR")
    );
    let text = std::fs::read_to_string(&path).expect("demo file");
    import(&text).unwrap_or_else(|e| panic!("{name}: {e}"))
}

/// Checks `expected` (query, verdict) on `net` with both engines.
fn expect(net: &Network, expected: &[(&str, bool)]) -> BigUint {
    let queries: Vec<String> = expected.iter().map(|(q, _)| q.to_string()).collect();
    let (n, verdicts) = answers(net, &queries).expect("checks");
    for ((q, want), got) in expected.iter().zip(verdicts) {
        assert_eq!(got, *want, "`{q}`");
    }
    n
}

#[test]
fn demo_fischer() {
    let model = demo("fischer2.tck");
    let names: Vec<&str> = model
        .network
        .processes()
        .iter()
        .map(|p| p.name.as_str())
        .collect();
    assert_eq!(names, ["P1", "P2"]);
    let n = expect(
        &model.network,
        &[
            ("A[] not (P1.cs and P2.cs)", true),
            ("E<> P1.cs", true),
            ("E<> (P1.wait and P2.wait and id == 2)", true),
        ],
    );
    // The same protocol built in Rust has the same states.
    assert_eq!(
        n,
        BigUint::from(common::states(&common::fischer(2, 2, false)))
    );
    assert_eq!(model.queries.len(), 1);
    assert_eq!(model.queries[0].text, "E<> (P1.cs or P2.cs)");
    assert_eq!(model.queries[0].comment.as_deref(), Some("label crit"));
    assert_eq!(model.queries[0].line, 14);
    assert_eq!(round_trip(&model.network), Ok(true));
}

#[test]
fn demo_handshake() {
    let model = demo("handshake.tck");
    expect(
        &model.network,
        &[
            ("E<> (L1.off and L2.off)", true),
            ("A[] (L1.off imply L2.off)", true),
            ("A[] (L2.off imply count[1] == 1)", true),
            ("E<> Ctl.end", true),
            ("E<> count[2] == 1", true),
            ("A[] (Work.job imply busy == 1)", true),
            ("A[] count[0] <= 2", true),
            ("E<> (Ctl.handed and Work.free)", false),
            ("E<> deadlock", true),
        ],
    );
    assert_eq!(model.queries[0].text, "E<> (L1.off or L2.off)");
    assert_eq!(round_trip(&model.network), Ok(true));
}

#[test]
fn demo_lamp() {
    let model = demo("lamp.tck");
    assert!(!model.network.strict_constraints().is_empty());
    expect(
        &model.network,
        &[
            ("E<> Lamp.bright", true),
            ("A[] (Lamp.bright imply level == 2)", true),
        ],
    );
}

fn import_error(text: &str) -> ImportError {
    match import(text) {
        Ok(_) => panic!("imported:\n{text}"),
        Err(e) => e,
    }
}

fn line_of(e: &ImportError) -> usize {
    match e {
        ImportError::Syntax { line, .. }
        | ImportError::Unsupported { line, .. }
        | ImportError::Model { line, .. } => *line,
        other => panic!("unexpected {other:?}"),
    }
}

const HEADER: &str = "system:s\nevent:a\nevent:b\nint:1:0:3:0:i\nclock:1:x\nclock:1:y\nprocess:P\nlocation:P:l0{initial:}\nlocation:P:l1\nprocess:Q\nlocation:Q:l0{initial:}\nprocess:R\nlocation:R:l0{initial:}\n";

#[test]
fn malformed_input_is_a_syntax_error_with_its_line() {
    for (tail, line) in [
        ("edge:P:l0:l1:a{provided: i <= }\n", 14),
        ("edge:P:l0:l1:a{do: i = 1 +}\n", 14),
        ("\nedge:P:l0:l1\n", 15),
        ("int:1:0:3:i\n", 14),
        ("sync:P@a\n", 14),
        (
            "edge:P:l0:l1:a{provided: i == 1 : do: if i then i = 1}\n",
            14,
        ),
    ] {
        let e = import_error(&format!("{HEADER}{tail}"));
        assert!(matches!(e, ImportError::Syntax { .. }), "{tail}: {e}");
        assert_eq!(line_of(&e), line, "{tail}: {e}");
    }
    let e = import_error("process:P\n");
    assert_eq!(line_of(&e), 1, "{e}");
}

#[test]
fn unsupported_constructs_name_their_line() {
    for (tail, line, construct) in [
        ("sync:P@a:Q@a:R@a\n", 14, "more than two strong"),
        ("sync:P@a?:Q@a?\n", 14, "weak constraints only"),
        ("sync:P@a:Q@a:R@b?\n", 14, "more than two strong"),
        ("edge:P:l0:l1:a{provided: x - y <= 1}\n", 14, "diagonal"),
        (
            "edge:P:l0:l1:a{do: x = y}\n",
            14,
            "clock from another clock",
        ),
        (
            "edge:P:l0:l1:a{do: x = y + 1}\n",
            14,
            "clock from another clock",
        ),
        ("location:P:l2{initial:}\n", 14, "second initial"),
        (
            "\nedge:Q:l0:l0:b{provided: i == 1}\nsync:P@a:Q@b?\n",
            15,
            "guard on an edge of a weak",
        ),
        ("edge:P:l0:l1:a{do: local v[2]}\n", 14, "local arrays"),
    ] {
        let e = import_error(&format!("{HEADER}{tail}"));
        match &e {
            ImportError::Unsupported { construct: c, .. } => {
                assert!(c.contains(construct), "{tail}: {e}")
            }
            _ => panic!("{tail}: {e}"),
        }
        assert_eq!(line_of(&e), line, "{tail}: {e}");
    }
}

#[test]
fn unknown_names_name_their_line() {
    for (tail, line, name) in [
        ("edge:P:l0:l1:a{provided: j == 1}\n", 14, "j"),
        ("edge:P:l0:l1:a{do: j = 1}\n", 14, "j"),
        ("edge:P:l0:l9:a\n", 14, "l9"),
        ("edge:P:l0:l1:c\n", 14, "c"),
        ("\n\nedge:S:l0:l1:a\n", 16, "S"),
        ("location:S:l0\n", 14, "S"),
        ("sync:P@a:S@a\n", 14, "S"),
        ("sync:P@a:Q@zz\n", 14, "zz"),
    ] {
        let e = import_error(&format!("{HEADER}{tail}"));
        match &e {
            ImportError::Model {
                error: clocksmith_symbolic::model::ModelError::UnknownName { name: n, .. },
                ..
            } => assert_eq!(n, name, "{tail}: {e}"),
            _ => panic!("{tail}: {e}"),
        }
        assert_eq!(line_of(&e), line, "{tail}: {e}");
    }
}

#[test]
fn export_rejects_what_tchecker_cannot_say() {
    let mut b = NetworkBuilder::new();
    b.channel("u", ChannelKind::URGENT);
    let p = b.automaton("P");
    p.location("A").initial();
    p.edge("A", "A").sync("u!");
    let q = b.automaton("Q");
    q.location("A").initial();
    q.edge("A", "A").sync("u?");
    let net = b.build().expect("builds");
    assert!(matches!(
        export(&net, &[]),
        Err(ExportError::Unsupported { .. })
    ));
    let e = export(&common::parametric(), &[]).unwrap_err();
    assert!(e.to_string().contains("parameters `D` (1..=3)"), "{e}");
    let net = common::fischer(2, 2, false);
    for q in [
        "A<> P(1).cs",
        "E<> id == 1",
        "A[] (P(1).cs imply E<> P(2).cs)",
        "P(1).cs --> P(2).cs",
    ] {
        assert!(
            matches!(export(&net, &[q]), Err(ExportError::Unsupported { .. })),
            "{q}"
        );
    }
}

#[test]
fn bad_declarations_name_their_line() {
    for tail in [
        "\nint:1:3:0:0:k\n",
        "\nint:1:0:3:7:k\n",
        "\nint:1:0:3:0:i\n",
    ] {
        let e = import_error(&format!("{HEADER}{tail}"));
        assert!(matches!(e, ImportError::Model { .. }), "{tail}: {e}");
        assert_eq!(line_of(&e), 15, "{tail}: {e}");
    }
}

#[test]
fn while_loops_in_updates_run_until_their_condition_fails() {
    // `i` starts at 0; the first loop adds 1 three times, the second
    // counts it back down to 0.
    let tail = "edge:P:l0:l1:a{do: local k = 0; while k < 3 do k = k + 1; i = i + 1 end}\n\
                edge:P:l1:l0:b{do: while i > 0 do i = i - 1 end}\n";
    let model = import(&format!("{HEADER}{tail}")).unwrap_or_else(|e| panic!("{e}"));
    expect(
        &model.network,
        &[
            ("E<> (P.l1 and i == 3)", true),
            ("A[] (P.l1 imply i == 3)", true),
            ("A[] (P.l0 imply i == 0)", true),
            ("E<> (P.l0 and i == 1)", false),
        ],
    );
}

#[test]
fn negation_may_be_followed_by_blanks() {
    // `i` starts at 0.
    for (guard, reachable) in [
        ("! i", true),
        ("!i", true),
        ("!  (i == 0)", false),
        ("! ! i", false),
    ] {
        let text = format!("{HEADER}edge:P:l0:l1:a{{provided: {guard}}}\n");
        let model = import(&text).unwrap_or_else(|e| panic!("`{guard}`: {e}"));
        expect(&model.network, &[("E<> P.l1", reachable)]);
    }
    // A clock under `!` is named, and the line is said once.
    let e = import_error(&format!("{HEADER}edge:P:l0:l1:a{{provided: ! x}}\n"));
    let message = e.to_string();
    assert!(message.contains("clock `x`"), "{message}");
    assert_eq!(message.matches("line").count(), 1, "{message}");
    assert_eq!(line_of(&e), 14, "{message}");
}

#[test]
fn attributes_may_run_over_several_lines() {
    let tail = "edge:P:l0:l1:a{provided: i == 0 &&\n  x <= 2 :\n  do: i = 1;\n  x = 0}\n\
                location:P:l2{\n  invariant: x <= 1\n}\nedge:P:l1:l2:b{provided: x >= 1}\n";
    let model = import(&format!("{HEADER}{tail}")).unwrap_or_else(|e| panic!("{e}"));
    expect(
        &model.network,
        &[
            ("E<> (P.l1 and i == 1)", true),
            ("E<> (P.l1 and i == 0)", false),
            // l2 is entered with x >= 1 and its invariant is x <= 1.
            ("E<> P.l2", true),
            ("A[] (P.l2 imply x <= 1)", true),
        ],
    );
    // Declarations after a block over several lines keep their lines.
    let e = import_error(&format!("{HEADER}{tail}edge:P:l1:l0:zz\n"));
    assert_eq!(line_of(&e), 22, "{e}");
    // A name on a continuation line is reported on that line.
    let e = import_error(&format!(
        "{HEADER}edge:P:l0:l1:a{{provided: i == 0 &&\n j == 1}}\n"
    ));
    assert_eq!(line_of(&e), 15, "{e}");
}
