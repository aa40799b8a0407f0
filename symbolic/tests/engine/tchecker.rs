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
    let mut queries = location_queries(net);
    if net.initial_state_count() > 1 {
        // `tck-reach` cannot say `E<>` from every initial state.
        queries.retain(|q| q.starts_with("A[]"));
    }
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
        // What `tck-reach` answers: a path from some initial state.
        let reach = if disjuncts.is_empty() {
            false
        } else {
            let text = format!("A[] not ({})", disjuncts.join(" or "));
            !answers(back, &[text]).map_err(|e| e.to_string())?.1[0]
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
        ("sync:P@a?:Q@a?\n", 14, "weak constraints only"),
        ("sync:P@a:Q@a:R@b?\n", 14, "strong constraints and weak"),
        ("edge:P:l0:l1:a{provided: x - y <= 1}\n", 14, "diagonal"),
        ("edge:P:l0:l1:a{do: x = -1 + y}\n", 14, "negative offset"),
        (
            "\nedge:Q:l0:l0:b{provided: i == 1}\nsync:P@a:Q@b?\n",
            15,
            "guard on an edge of a weak",
        ),
        (
            "edge:P:l0:l1:a{do: local v[i]}\n",
            14,
            "local array `v` of size `i`",
        ),
        (
            "edge:P:l0:l1:a{do: local v[0]}\n",
            14,
            "local array `v` of 0 elements",
        ),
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

/// Imports `text` (a whole file), failing the test on an error.
fn imported(text: &str) -> Network {
    import(text)
        .unwrap_or_else(|e| panic!("{e}\n{text}"))
        .network
}

#[test]
fn clock_copies_read_the_source_clock() {
    // Both clocks run together until `x` is reset at 2..=5; `l1` is
    // committed, so `x = 2 + y` runs at once: `x` is `y + 2` in `l2`.
    let net = imported(
        "system:copy_sum\nevent:a\nevent:b\nclock:1:x\nclock:1:y\nprocess:P\n\
         location:P:l0{initial: : invariant: x <= 5}\nlocation:P:l1{committed:}\n\
         location:P:l2\nedge:P:l0:l1:a{provided: x >= 2 : do: x = 0}\n\
         edge:P:l1:l2:b{do: x = 2 + y}\n",
    );
    expect(
        &net,
        &[
            ("E<> (P.l2 and x == 4)", true),
            ("E<> (P.l2 and x <= 3)", false),
            ("A[] (P.l2 imply x >= 4)", true),
            ("E<> (P.l2 and y == 2 and x == 4)", true),
            ("E<> (P.l2 and y == 3 and x == 4)", false),
            ("E<> (P.l2 and y == 5 and x == 7)", true),
            ("E<> (P.l2 and y == 6 and x == 7)", false),
        ],
    );
    // `x = y` with the sum written the other way round, and a plain copy.
    let net = imported(
        "system:copy\nevent:a\nclock:1:x\nclock:1:y\nprocess:P\n\
         location:P:l0{initial:}\nlocation:P:l1\n\
         edge:P:l0:l1:a{provided: x >= 1 : do: x = 0; y = x}\n\
         edge:P:l1:l0:a{provided: x >= 3 : do: x = y + 1}\n",
    );
    expect(
        &net,
        &[
            ("E<> (P.l1 and x == 3 and y == 3)", true),
            ("E<> (P.l1 and x == 3 and y == 2)", false),
            ("E<> (P.l0 and x == 4 and y == 3)", true),
            ("E<> (P.l0 and x == 5 and y == 4)", true),
            // Back in `l0`, `x` is `y + 1`: never 3 with `y` at 2.
            ("E<> (P.l0 and x == 3 and y == 2)", false),
        ],
    );
}

#[test]
fn a_copied_clock_keeps_its_value_above_its_own_cap() {
    // `y` is compared with nothing, so alone it would be capped at 1; it
    // shares `x`'s cap because `x = y` copies it, so `x` is 7 after the copy.
    let net = imported(
        "system:copy_caps\nevent:a\nclock:1:x\nclock:1:y\nprocess:P\n\
         location:P:l0{initial: : invariant: x <= 7}\nlocation:P:l1\n\
         edge:P:l0:l1:a{provided: x >= 7 : do: x = y}\n",
    );
    assert_eq!(net.clocks()[1].max_constant, 7);
    expect(
        &net,
        &[
            ("E<> (P.l1 and x == 7)", true),
            ("A[] (P.l1 imply x >= 7)", true),
            // A query constant raises both caps together.
            ("E<> (P.l1 and y == 12 and x == 12)", true),
        ],
    );
}

#[test]
fn a_negative_clock_offset_is_a_model_error() {
    let net = imported(
        "system:copy_neg\nevent:a\nint:1:-1:1:0:d\nclock:1:x\nclock:1:y\nprocess:P\n\
         location:P:l0{initial:}\nlocation:P:l1\n\
         edge:P:l0:l1:a{do: d = -1; x = d + y}\n",
    );
    let q = "E<> P.l1";
    assert!(matches!(
        ExplicitChecker::new(&net).unwrap().check(q),
        Err(CheckError::Fault(_))
    ));
    assert!(matches!(
        SymbolicChecker::new(&net).unwrap().check(q),
        Err(CheckError::Fault(_))
    ));
}

#[test]
fn several_initial_locations_give_several_initial_states() {
    // `P` starts in `l0` or `l1`, `Q` in `m0` or `m1`: four initial states;
    // `P` then moves to `l2`, setting `i` to 1 or 2 after its start.
    let text = "system:starts\nevent:a\nint:1:0:5:0:i\nprocess:P\n\
         location:P:l0{initial:}\nlocation:P:l1{initial:}\nlocation:P:l2\n\
         edge:P:l0:l2:a{do: i = 1}\nedge:P:l1:l2:a{do: i = 2}\n\
         process:Q\nlocation:Q:m0{initial:}\nlocation:Q:m1{initial:}\n";
    let net = imported(text);
    assert_eq!(net.initial_state_count(), 4);
    let n = expect(
        &net,
        &[
            ("E<> P.l2", true),
            // A query holds when it holds in every initial state.
            ("E<> (P.l2 and i == 1)", false),
            ("E<> (P.l2 and i == 1) or E<> (P.l2 and i == 2)", true),
            ("A[] (P.l2 imply i >= 1)", true),
            ("P.l0 or P.l1", true),
            ("P.l0", false),
            ("Q.m0", false),
            ("A[] (Q.m0 or Q.m1)", true),
            ("E<> (Q.m0 and P.l2 and i == 2)", false),
        ],
    );
    // (l0 | l1 | l2 with i = 1 | l2 with i = 2) times (m0 | m1).
    assert_eq!(n, BigUint::from(8u32));
    // A counterexample starts in an initial state where the query fails.
    let v = ExplicitChecker::new(&net)
        .unwrap()
        .check("E<> i == 1")
        .unwrap();
    assert!(!v.holds);
    let v = SymbolicChecker::new(&net).unwrap().check("P.l0").unwrap();
    assert!(!v.holds);
    // TChecker writes both initial locations; UPPAAL has one per template.
    assert_eq!(round_trip(&net), Ok(true));
    let e = clocksmith_symbolic::format::uppaal::export(&net, &[]).unwrap_err();
    assert!(e.to_string().contains("several initial locations"), "{e}");
    let e = export(&net, &["E<> P.l2"]).unwrap_err();
    assert!(e.to_string().contains("several initial states"), "{e}");
}

/// Three processes meeting on `a`: `R` must first take its internal `b`.
/// Updates run in process order (`n` = 1, then 12, then 123).
fn rendezvous_text(q_guard: &str) -> String {
    format!(
        "system:meet\nevent:a\nevent:b\nint:1:0:999:0:n\n\
         process:P\nlocation:P:p0{{initial:}}\nlocation:P:p1\n\
         edge:P:p0:p1:a{{do: n = 1}}\n\
         process:Q\nlocation:Q:q0{{initial:}}\nlocation:Q:q1\n\
         edge:Q:q0:q1:a{{provided: {q_guard} : do: n = 10*n + 2}}\n\
         process:R\nlocation:R:r0{{initial:}}\nlocation:R:r1\nlocation:R:r2\n\
         edge:R:r0:r1:b\nedge:R:r1:r2:a{{do: n = 10*n + 3}}\n\
         sync:P@a:Q@a:R@a\n"
    )
}

#[test]
fn sync_vectors_of_three_move_all_at_once() {
    let net = imported(&rendezvous_text("n == 0"));
    let n = expect(
        &net,
        &[
            ("E<> (P.p1 and Q.q1 and R.r2 and n == 123)", true),
            ("A[] (P.p1 imply (Q.q1 and R.r2))", true),
            ("A[] (P.p0 imply (Q.q0 and n == 0))", true),
            // Nobody moves before `R` is ready, and no step is half done.
            ("E<> (P.p1 and R.r0)", false),
            ("E<> (n == 1 or n == 12)", false),
            ("E<> deadlock", true),
        ],
    );
    // (p0, q0, r0), (p0, q0, r1), (p1, q1, r2): no intermediate state.
    assert_eq!(n, BigUint::from(3u32));
    assert_eq!(round_trip(&net), Ok(true));
    let text = export(&net, &[]).expect("exports");
    assert!(
        text.contains("sync:P@sync1_snd:Q@sync1_rcv:R@sync1_rcv"),
        "{text}"
    );
    let e = clocksmith_symbolic::format::uppaal::export(&net, &[]).unwrap_err();
    assert!(e.to_string().contains("rendezvous"), "{e}");
    // One participant whose guard is false blocks the others.
    let net = imported(&rendezvous_text("n == 5"));
    let n = expect(&net, &[("E<> P.p1", false), ("E<> R.r1", true)]);
    assert_eq!(n, BigUint::from(2u32));
}

/// A network with the global array `a` of 3 elements (0..=5, all 0) and the
/// edge `l0 -> l1` doing `update`.
fn local_array_net(update: &str) -> String {
    format!(
        "system:locals\nevent:e\nint:3:0:5:0:a\nint:1:0:5:0:k\nprocess:P\n\
         location:P:l0{{initial:}}\nlocation:P:l1\nedge:P:l0:l1:e{{do: {update}}}\n"
    )
}

#[test]
fn local_arrays_hold_values_within_an_update() {
    // Fill a local array with 1, 2, 3 and copy it reversed into `a`.
    let update = "local i = 0; local tmp[3]; \
                  while (i < 3) do tmp[i] = i + 1; i = i + 1 end; \
                  i = 0; while (i < 3) do a[i] = tmp[2 - i]; i = i + 1 end; \
                  k = tmp[0] + tmp[2]";
    let net = imported(&local_array_net(update));
    let n = expect(
        &net,
        &[
            (
                "E<> (P.l1 and a[0] == 3 and a[1] == 2 and a[2] == 1 and k == 4)",
                true,
            ),
            ("A[] (P.l1 imply a[0] == 3 and a[2] == 1)", true),
        ],
    );
    assert_eq!(n, BigUint::from(2u32));
    // The exporter writes the elements as plain locals.
    assert_eq!(round_trip(&net), Ok(true));
    // Each edge starts with its local array at 0, and locals of a loop's
    // body are local to it.
    let update = "local tmp[2]; tmp[1] = tmp[1] + 1; a[0] = tmp[1]; \
                  while (k < 2) do local u[2]; u[k] = u[k] + k + 1; a[k + 1] = u[k]; k = k + 1 end";
    let net = imported(&local_array_net(update));
    expect(
        &net,
        &[("E<> (P.l1 and a[0] == 1 and a[1] == 1 and a[2] == 2)", true)],
    );
}

#[test]
fn a_local_array_index_out_of_range_is_a_model_error() {
    for update in [
        "local tmp[2]; k = tmp[k + 2]",
        "local tmp[2]; tmp[k - 1] = 1",
    ] {
        let net = imported(&local_array_net(update));
        let q = "E<> P.l1";
        assert!(
            matches!(
                ExplicitChecker::new(&net).unwrap().check(q),
                Err(CheckError::Fault(_))
            ),
            "{update}"
        );
        assert!(
            matches!(
                SymbolicChecker::new(&net).unwrap().check(q),
                Err(CheckError::Fault(_))
            ),
            "{update}"
        );
    }
}

#[test]
fn misused_locals_are_errors_with_their_line() {
    for (update, part) in [
        (
            "local tmp[2]; k = tmp",
            "the local array `tmp` of 2 integers without an index",
        ),
        (
            "local tmp[2]; tmp = 1",
            "the local array `tmp` of 2 integers without an index",
        ),
        ("local i; k = i[0]", "the scalar local `i` indexed"),
        ("local i; local i", "`i` is declared twice"),
        ("local tmp[2]; local tmp[3]", "`tmp` is declared twice"),
        // TChecker: "local variable already exists as a global one".
        ("local a[3]", "`a` is declared twice"),
        (
            "local tmp[2]; tmp[2] = 1",
            "index 2 is out of bounds 0..2 of the local array `tmp`",
        ),
        (
            "local tmp[2]; k = tmp[5]",
            "index 5 is out of bounds 0..2 of the local array `tmp`",
        ),
    ] {
        let e = import_error(&format!("\n{}", local_array_net(update)));
        assert!(e.to_string().contains(part), "{update}: {e}");
        assert!(e.to_string().contains("`do:` attribute"), "{update}: {e}");
        assert_eq!(line_of(&e), 9, "{update}: {e}");
    }
}

#[test]
fn a_whole_array_as_a_condition_is_named_as_such() {
    // TChecker: "expression is not bool valued".
    for attr in ["provided: a", "provided: ! a"] {
        let text = format!(
            "system:s\nevent:e\nint:3:0:5:0:a\nprocess:P\nlocation:P:l0{{initial:}}\n\
             edge:P:l0:l0:e{{{attr}}}\n"
        );
        let e = import_error(&text);
        let message = e.to_string();
        assert!(
            message.contains("`provided:` attribute")
                && message.contains("the array `a` of 3 integers without an index"),
            "{attr}: {message}"
        );
        assert_eq!(line_of(&e), 6, "{attr}: {message}");
    }
}

#[test]
fn errors_found_when_the_network_is_built_name_their_line() {
    // A clock compared with a bound beyond 2^31, on the second edge.
    let text = "system:s\nevent:e\nclock:1:x\nprocess:P\nlocation:P:l0{initial:}\n\
                edge:P:l0:l0:e{provided: x <= 1}\n\n\
                edge:P:l0:l0:e{provided: x <= 4000000000}\n";
    let e = import_error(text);
    assert!(e.to_string().contains("2^31"), "{e}");
    assert_eq!(line_of(&e), 8, "{e}");
    // The same on an invariant.
    let text = "system:s\nevent:e\nclock:1:x\nprocess:P\n\
                location:P:l0{initial: : invariant: x <= 4000000000}\n";
    let e = import_error(text);
    assert_eq!(line_of(&e), 5, "{e}");
}
