//! The public corpus: UPPAAL and TChecker models written by others
//! (`tests/models/corpus`, each file's source, commit and licence in its
//! `SOURCES.md`). Every file is imported; a file that does not import yet
//! is listed with the error it gives, so that this test fails the day it
//! imports and the file moves to the list of importing ones. Where an
//! answer is known independently of clocksmith, it is checked.
//!
//! Known answers come from TChecker's own test suite, whose expected
//! outputs sit next to the models (`tchecker/expected/`): `tck-reach`'s
//! verdict for the model's `#labels=` line, the states it visited, the
//! graph it explored and the errors it reports; from uppaal-py's tests
//! (paths it finds realizable); and from arguments stated in [`ARGUED`].
//! Those tools' clocks are dense, clocksmith's discrete. Every
//! integer-time run is a dense-time run, so what TChecker finds
//! unreachable is unreachable here as well, and this is always checked;
//! what is reachable in dense time is reachable with integer time when the
//! model's constraints are all closed (digital clocks), so that direction
//! is checked only for models without strict constraints, and counted as
//! not comparable elsewhere.
//!
//! Run with `-- --nocapture` to see the totals.

use clocksmith_symbolic::check::{CheckError, Checker, Options};
use clocksmith_symbolic::explicit::ExplicitChecker;
use clocksmith_symbolic::format::{tchecker, uppaal, ImportError, Model};
use clocksmith_symbolic::model::Network;
use clocksmith_symbolic::symbolic::{SymbolicChecker, SymbolicOptions};
use std::collections::BTreeSet;
use std::path::{Path, PathBuf};
use std::time::Duration;

/// The kind of an import error.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Kind {
    Syntax,
    Unsupported,
    Model,
}

/// What a corpus file is expected to do.
#[derive(Clone, Copy, Debug)]
enum Outcome {
    /// It imports, and both engines check it (and must agree).
    Imports,
    /// It imports, but checking it takes more than the test's budget, for
    /// the reason given; it is counted as too big.
    TooBig(&'static str),
    /// It does not import: the error's kind and a part of its message.
    Rejected(Kind, &'static str),
    /// It does not import, and should not: TChecker rejects it too (its
    /// expected output is an error).
    RightlyRejected(Kind, &'static str),
}

use Outcome::*;

/// Every corpus file, with what it does.
const CASES: &[(&str, Outcome)] = &[
    // TChecker's test/algos models (expected: tck-reach -a reach).
    ("tchecker/ad94.tck", Imports),
    ("tchecker/ad94_mid.tck", TooBig("clock constants of 10^8: integer time steps through every tick")),
    ("tchecker/ad94_Long.tck", Rejected(Kind::Model, "compared with a bound that may reach 2^31")),
    ("tchecker/corsso_2_2_10_1_2.tck", Imports),
    ("tchecker/critical-region-async_2_10.tck", Imports),
    ("tchecker/csmacd_3.tck", TooBig("4 clocks with constants up to 808: the symbolic reachability passes 12M BDD nodes in 30 s")),
    ("tchecker/dining-philosophers_3_3_10_0.tck", Imports),
    ("tchecker/fischer-async_3_10.tck", Imports),
    ("tchecker/fischer-async-concurrent_3_10.tck", Imports),
    ("tchecker/parallel-c_3.tck", Imports),
    ("tchecker/train_gate_2.tck", Imports),
    ("tchecker/train_gate_3.tck", Imports),
    // TChecker's test/simple-nr.
    ("tchecker/bubble-sort-1.tck", TooBig("nested `while` loops over an array: the symbolic encoding runs them over every value of the variables, not just the reachable ones, past the budget")),
    ("tchecker/bubble-sort-2.tck", TooBig("nested `while` loops over an array: the symbolic encoding runs them over every value of the variables, not just the reachable ones, past the budget")),
    ("tchecker/bubble-sort-3.tck", TooBig("nested `while` loops over an array: the symbolic encoding runs them over every value of the variables, not just the reachable ones, past the budget")),
    ("tchecker/bubble-sort-4.tck", TooBig("nested `while` loops over an array: the symbolic encoding runs them over every value of the variables, not just the reachable ones, past the budget")),
    ("tchecker/bubble-sort-5.tck", TooBig("nested `while` loops over an array: the symbolic encoding runs them over every value of the variables, not just the reachable ones, past the budget")),
    ("tchecker/bubble-sort-6.tck", TooBig("nested `while` loops over an array: the symbolic encoding runs them over every value of the variables, not just the reachable ones, past the budget")),
    ("tchecker/bubble-sort-7.tck", TooBig("nested `while` loops over an array: the symbolic encoding runs them over every value of the variables, not just the reachable ones, past the budget")),
    ("tchecker/bubble-sort-8.tck", TooBig("nested `while` loops over an array: the symbolic encoding runs them over every value of the variables, not just the reachable ones, past the budget")),
    ("tchecker/expr-01.tck", Imports),
    ("tchecker/expr-02.tck", Imports),
    ("tchecker/expr-03.tck", Imports),
    ("tchecker/expr-04.tck", Imports),
    ("tchecker/expr-05.tck", Imports),
    ("tchecker/expr-06.tck", RightlyRejected(Kind::Model, "the array `count` of 5 integers without an index")),
    ("tchecker/expr-07.tck", RightlyRejected(Kind::Model, "the array `count` of 5 integers without an index")),
    ("tchecker/expr-08.tck", Imports),
    ("tchecker/local-array-1.tck", Imports),
    ("tchecker/local-array-2.tck", RightlyRejected(Kind::Model, "`tmp` is declared twice")),
    ("tchecker/local-array-3.tck", RightlyRejected(Kind::Model, "`i` is declared twice")),
    ("tchecker/local-array-4.tck", Imports),
    ("tchecker/parsing-01.tck", RightlyRejected(Kind::Model, "`l0` is declared twice")),
    ("tchecker/parsing-02.tck", RightlyRejected(Kind::Model, "unknown event `a1`")),
    ("tchecker/simple-loop-1.tck", Imports),
    ("tchecker/stuck-process-1.tck", Imports),
    ("tchecker/stuck-process-2.tck", Imports),
    ("tchecker/stuck-process-3.tck", Imports),
    ("tchecker/syracuse-1.tck", Imports),
    ("tchecker/syracuse-2.tck", Imports),
    ("tchecker/syracuse-3.tck", Imports),
    ("tchecker/syracuse-4.tck", Imports),
    ("tchecker/syracuse-5.tck", Imports),
    ("tchecker/syracuse-5b.tck", Imports),
    ("tchecker/syracuse-6.tck", TooBig("nested `while` loops over an array: the symbolic encoding runs them over every value of the variables, not just the reachable ones, past the budget")),
    ("tchecker/syracuse-7.tck", TooBig("nested `while` loops over an array: the symbolic encoding runs them over every value of the variables, not just the reachable ones, past the budget")),
    // TChecker's test/bugfixes.
    ("tchecker/bug-002.tck", Imports),
    ("tchecker/bug-003a.tck", Imports),
    ("tchecker/bug-003b.tck", Imports),
    ("tchecker/bug-009.tck", Imports),
    ("tchecker/bug-045.tck", Imports),
    ("tchecker/bug-046.tck", RightlyRejected(Kind::Model, "the array `a` of 3 integers without an index")),
    ("tchecker/bug-052.tck", Imports),
    ("tchecker/memleak-01.tck", RightlyRejected(Kind::Model, "`i` is declared twice")),
    ("tchecker/fischer_2.txt", Imports),
    // TChecker's examples/ generators, run with small parameters.
    ("tchecker/gen-critical-region_2_10.tck", Imports),
    ("tchecker/gen-fddi_2.tck", TooBig("7 clocks with constants up to 120: the symbolic reachability takes 30 to 45 s")),
    ("tchecker/gen-fire-alarm_2.tck", Imports),
    ("tchecker/gen-fischer_2.tck", Imports),
    ("tchecker/gen-fischer_3_2.tck", Imports),
    ("tchecker/gen-gps-mc_2_2_3_10.tck", Imports),
    ("tchecker/gen-job-shop_2_2_3_10_1.tck", Imports),
    ("tchecker/gen-leader-election_3_5.tck", Imports),
    ("tchecker/gen-leader-election-async_3_5.tck", Imports),
    ("tchecker/gen-parallel_3.tck", Imports),
    ("tchecker/gen-parallel-b_3.tck", Imports),
    // uppaal-to-tchecker's own tests.
    ("uppaal/test-00.xml", Imports),
    ("uppaal/test-01.xml", Imports),
    ("uppaal/test-02.xml", Imports),
    ("uppaal/test-03.xml", Imports),
    ("uppaal/test-04.xml", Imports),
    ("uppaal/decl-07.xml", Imports),
    // uppaal-py's test models.
    ("uppaal/uppaalpy-bench-ntas-big_nta.xml", Rejected(Kind::Unsupported, "the diagonal clock constraint")),
    ("uppaal/uppaalpy-bench-ntas-small_nta.xml", Imports),
    ("uppaal/uppaalpy-constraint_cache_xml_files-test01.xml", Imports),
    ("uppaal/uppaalpy-epsilon_tests-test1.xml", Imports),
    ("uppaal/uppaalpy-epsilon_tests-test2.xml", Imports),
    ("uppaal/uppaalpy-epsilon_tests-test3.xml", Imports),
    ("uppaal/uppaalpy-good_nta-good_nta_1.xml", Imports),
    ("uppaal/uppaalpy-good_nta-good_nta_2.xml", Imports),
    ("uppaal/uppaalpy-good_nta-good_nta_3.xml", Imports),
    ("uppaal/uppaalpy-good_nta-good_nta_4.xml", Imports),
    ("uppaal/uppaalpy-good_nta-good_nta_5.xml", Imports),
    ("uppaal/uppaalpy-nta_xml_files-big_nta.xml", Rejected(Kind::Unsupported, "the diagonal clock constraint")),
    ("uppaal/uppaalpy-nta_xml_files-test3.xml", TooBig("6 Fischer processes (52M states): the explicit checker needs more than 3M states")),
    ("uppaal/uppaalpy-nta_xml_files-test4.xml", TooBig("the symbolic reachability passes 8M BDD nodes within 30 s")),
    ("uppaal/uppaalpy-path_concatenation-test00.xml", Imports),
    ("uppaal/uppaalpy-path_concatenation-test01.xml", Imports),
    ("uppaal/uppaalpy-path_concatenation-test02.xml", Imports),
    ("uppaal/uppaalpy-path_concatenation-test03.xml", Imports),
    ("uppaal/uppaalpy-path_concatenation-test04.xml", Imports),
    ("uppaal/uppaalpy-path_concatenation-test05.xml", Imports),
    ("uppaal/uppaalpy-path_concatenation-test06.xml", Imports),
    ("uppaal/uppaalpy-path_concatenation-test07.xml", Imports),
    ("uppaal/uppaalpy-path_exists-test13.xml", Imports),
    ("uppaal/uppaalpy-path_exists-test14.xml", Imports),
    ("uppaal/uppaalpy-path_exists-test19.xml", Imports),
    ("uppaal/uppaalpy-path_exists-test20.xml", Imports),
    ("uppaal/uppaalpy-path_exists-test21.xml", Imports),
    ("uppaal/uppaalpy-path_exists-test22.xml", Imports),
    ("uppaal/uppaalpy-path_exists-test23.xml", Imports),
    ("uppaal/uppaalpy-path_exists-test24.xml", Imports),
    ("uppaal/uppaalpy-path_exists-test25.xml", Imports),
    ("uppaal/uppaalpy-path_not_exists-test1.xml", Imports),
    ("uppaal/uppaalpy-path_not_exists-test2.xml", Imports),
    ("uppaal/uppaalpy-path_not_exists-test3.xml", Imports),
    ("uppaal/uppaalpy-path_not_exists-test4.xml", Imports),
    ("uppaal/uppaalpy-path_not_realizable-test1.xml", Imports),
    ("uppaal/uppaalpy-path_not_realizable-test19.xml", Imports),
    ("uppaal/uppaalpy-path_not_realizable-test2.xml", Imports),
    ("uppaal/uppaalpy-path_not_realizable-test3.xml", Imports),
    ("uppaal/uppaalpy-path_not_realizable-test4.xml", Rejected(Kind::Unsupported, "the diagonal clock constraint")),
    ("uppaal/uppaalpy-path_not_realizable-test5.xml", Rejected(Kind::Unsupported, "the diagonal clock constraint")),
    ("uppaal/uppaalpy-path_not_realizable-test6.xml", Imports),
    ("uppaal/uppaalpy-path_realizable-test01.xml", Imports),
    ("uppaal/uppaalpy-path_realizable-test02.xml", Imports),
    ("uppaal/uppaalpy-path_realizable-test03.xml", Imports),
    ("uppaal/uppaalpy-path_realizable-test04.xml", Imports),
    ("uppaal/uppaalpy-path_realizable-test05.xml", Imports),
    ("uppaal/uppaalpy-path_realizable-test06.xml", Imports),
    ("uppaal/uppaalpy-path_realizable-test07.xml", Imports),
    ("uppaal/uppaalpy-path_realizable-test08.xml", Imports),
    ("uppaal/uppaalpy-path_realizable-test10.xml", Imports),
    ("uppaal/uppaalpy-path_realizable-test11.xml", Imports),
    ("uppaal/uppaalpy-path_realizable-test12.xml", Imports),
    ("uppaal/uppaalpy-path_realizable-test13.xml", Imports),
    ("uppaal/uppaalpy-path_realizable-test14.xml", Imports),
    ("uppaal/uppaalpy-path_realizable-test15.xml", Imports),
    ("uppaal/uppaalpy-path_realizable-test16.xml", Imports),
    ("uppaal/uppaalpy-path_realizable-test17.xml", Imports),
    ("uppaal/uppaalpy-path_realizable-test18.xml", Imports),
    ("uppaal/uppaalpy-path_realizable-test20.xml", Imports),
    ("uppaal/uppaalpy-path_realizable-test21.xml", Imports),
    ("uppaal/uppaalpy-path_realizable-test22.xml", Imports),
    ("uppaal/uppaalpy-path_realizable-test23.xml", Rejected(Kind::Unsupported, "the diagonal clock constraint")),
    ("uppaal/uppaalpy-path_realizable-test24.xml", Rejected(Kind::Unsupported, "the diagonal clock constraint")),
    ("uppaal/uppaalpy-path_realizable-test25.xml", Rejected(Kind::Unsupported, "the diagonal clock constraint")),
    ("uppaal/uppaalpy-path_realizable-test26.xml", Rejected(Kind::Unsupported, "the diagonal clock constraint")),
    // The TickTac benchmarks, each written for UPPAAL and for TChecker.
    ("ticktac/arbiter_tree-2.xml", Imports),
    ("ticktac/arbiter_tree-3.xml", Imports),
    ("ticktac/arbiter_tree-3.tck", Imports),
    ("ticktac/csmacd-3-808-26.xml", TooBig("6.7 million states with constants up to 808: past the explicit checker's budget")),
    ("ticktac/csmacd-fixed-3-808-26.xml", TooBig("6.7 million states with constants up to 808: past the explicit checker's budget")),
    ("ticktac/csmacd-fixed-3.tck", TooBig("6.7 million states with constants up to 808: past the explicit checker's budget")),
    ("ticktac/fddi_3_150_20_0.xml", TooBig("10 clocks with constants up to 150: the symbolic reachability passes the budget")),
    ("ticktac/fddi-3.tck", TooBig("10 clocks with constants up to 150: the symbolic reachability passes the budget")),
    ("ticktac/fig1-Morbe_et_al-CAV2011_3.xml", Imports),
    ("ticktac/fischer_3_10_10.xml", Imports),
    ("ticktac/fischer-TY_3_10_10.xml", Imports),
    ("ticktac/fischer-3.tck", Imports),
    ("ticktac/fischer-TY-3.tck", Imports),
    ("ticktac/mutex_3_1_2.xml", Imports),
    ("ticktac/mutex-3.tck", Imports),
    ("ticktac/scheduler_3_1_1.xml", TooBig("7 processes whose symbolic encoding alone takes longer than the budget, while the explicit checker needs 0.3 s for its 50,534 states")),
    ("ticktac/scheduler-3.tck", TooBig("7 processes whose symbolic encoding alone takes longer than the budget, while the explicit checker needs 0.3 s for its 50,534 states")),
    ("ticktac/sts_3_10_2.xml", Imports),
    ("ticktac/sts-3.tck", Imports),
];

/// Answers known by an argument stated with them (the files have no
/// expected output): `(file, query, verdict, why)`.
const ARGUED: &[(&str, &str, bool, &str)] = &[
    (
        "tchecker/ad94.tck",
        "E<> P.l3",
        true,
        "l0 -a-> l1 -c-> l3 at time 0 meets the guard x<1 (TChecker: REACHABLE true for label green)",
    ),
    (
        "tchecker/gen-fischer_2.tck",
        "E<> (P1.cs and P2.cs)",
        false,
        "Fischer's protocol with req bounded by x<=K and cs entered at x>K is mutually exclusive in dense time, hence in integer time",
    ),
    (
        "tchecker/gen-fischer_3_2.tck",
        "E<> ((P1.cs and P2.cs) or (P1.cs and P3.cs) or (P2.cs and P3.cs))",
        false,
        "Fischer's protocol with req bounded by x<=K and cs entered at x>K is mutually exclusive in dense time, hence in integer time",
    ),
    (
        "ticktac/fischer_3_10_10.xml",
        "E<> P(1).cs and P(2).cs",
        false,
        "TickTac's models.csv tags the UPPAAL-demo Fischer `Correct` (mutual exclusion, dense time, hence integer time)",
    ),
    (
        "ticktac/fischer-3.tck",
        "E<> P1.cs and P2.cs",
        false,
        "TickTac's models.csv tags the UPPAAL-demo Fischer `Correct` (mutual exclusion, dense time, hence integer time)",
    ),
    (
        "ticktac/fig1-Morbe_et_al-CAV2011_3.xml",
        "E<> P(1).s1 and P(2).s1 and P(3).s1",
        true,
        "the file's comment: the configuration with every process in s1 is accessible; its constraints are closed, so integer time reaches it too",
    ),
];

fn corpus_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/models/corpus")
}

/// A corpus file's path relative to the corpus, for every model file there.
fn corpus_files() -> Vec<String> {
    let mut out = Vec::new();
    for sub in ["tchecker", "ticktac", "uppaal"] {
        let dir = corpus_dir().join(sub);
        for entry in std::fs::read_dir(&dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display())) {
            let path = entry.expect("directory entry").path();
            if path.is_file() {
                let name = path.file_name().and_then(|n| n.to_str()).expect("a name");
                out.push(format!("{sub}/{name}"));
            }
        }
    }
    out.sort();
    out
}

fn import(file: &str) -> Result<Model, ImportError> {
    let text = std::fs::read_to_string(corpus_dir().join(file)).expect("readable");
    if file.ends_with(".xml") {
        uppaal::import(&text)
    } else {
        tchecker::import(&text)
    }
}

fn kind(e: &ImportError) -> Option<Kind> {
    match e {
        ImportError::Syntax { .. } => Some(Kind::Syntax),
        ImportError::Unsupported { .. } => Some(Kind::Unsupported),
        ImportError::Model { .. } => Some(Kind::Model),
        _ => None,
    }
}

/// A state of TChecker's explored graph: its locations and integer values.
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord)]
struct Node {
    locations: Vec<String>,
    values: Vec<(String, i64)>,
}

/// What `tck-reach` printed for a model.
#[derive(Debug, Default)]
struct Expected {
    /// `REACHABLE` for the model's labels.
    reachable: Option<bool>,
    /// `VISITED_STATES`.
    visited: Option<u64>,
    /// The distinct discrete states of the graph, when it is printed whole.
    nodes: Option<BTreeSet<Node>>,
    /// The error it reported, if any.
    error: Option<String>,
}

/// The value of `key="…"` in a line of TChecker's dot output.
fn attribute<'a>(line: &'a str, key: &str) -> Option<&'a str> {
    let start = line.find(&format!(" {key}=\""))? + key.len() + 3;
    let len = line[start..].find('"')?;
    Some(&line[start..start + len])
}

fn expected_output(file: &str) -> Option<Expected> {
    let stem = Path::new(file).file_stem()?.to_str()?;
    let dir = corpus_dir().join("tchecker/expected");
    if let Ok(err) = std::fs::read_to_string(dir.join(format!("{stem}.err"))) {
        return Some(Expected {
            error: Some(err.trim().to_string()),
            ..Expected::default()
        });
    }
    let out = std::fs::read_to_string(dir.join(format!("{stem}.out"))).ok()?;
    let mut exp = Expected::default();
    let mut nodes = BTreeSet::new();
    let mut whole = true;
    for line in out.lines() {
        if let Some(v) = line.strip_prefix("// REACHABLE ") {
            // The first run of the file (some files hold several).
            exp.reachable.get_or_insert(v.trim() == "true");
        } else if let Some(v) = line.strip_prefix("// VISITED_STATES ") {
            exp.visited
                .get_or_insert(v.trim().parse().expect("a count"));
        } else if line.contains("has been truncated") {
            whole = false;
        } else if let Some(vloc) = attribute(line, "vloc") {
            let locations = vloc
                .trim_matches(|c| c == '<' || c == '>')
                .split(',')
                .map(str::to_string)
                .collect();
            let values = attribute(line, "intval")
                .unwrap_or("")
                .split(',')
                .filter(|s| !s.is_empty())
                .map(|kv| {
                    let (k, v) = kv.split_once('=').expect("name=value");
                    (k.to_string(), v.parse().expect("an integer"))
                })
                .collect();
            nodes.insert(Node { locations, values });
        }
    }
    // The graph is whole when the search did not stop at a label.
    if whole && exp.reachable == Some(false) && !nodes.is_empty() {
        exp.nodes = Some(nodes);
    }
    Some(exp)
}

/// The labels of a TChecker model's `#labels=` line, as `tck-reach.sh` reads it.
fn labels(file: &str) -> Vec<String> {
    let text = std::fs::read_to_string(corpus_dir().join(file)).expect("readable");
    for line in text.lines() {
        if let Some(rest) = line.strip_prefix('#') {
            if let Some(v) = rest.trim_start().strip_prefix("labels") {
                if let Some(v) = v.trim_start().strip_prefix('=') {
                    return v.split(':').map(|s| s.trim().to_string()).collect();
                }
            }
        }
    }
    Vec::new()
}

/// `E<>` of a state carrying all of `labels` (the file's label queries).
/// `E<> p` with its expected verdict `r`, as reachability from *some*
/// initial state, which is what `tck-reach` answers: clocksmith's `E<> p`,
/// like any CTL formula, holds when it holds in every initial state, so on
/// a network with several it asks `A[] not p` and expects the opposite.
fn from_some_initial_state(net: &Network, query: &str, r: bool) -> (String, bool) {
    match (net.initial_state_count() > 1, query.strip_prefix("E<> ")) {
        (true, Some(p)) => (format!("A[] not ({p})"), !r),
        _ => (query.to_string(), r),
    }
}

fn label_query(model: &Model, labels: &[String]) -> String {
    let parts: Vec<String> = labels
        .iter()
        .map(|l| {
            model
                .queries
                .iter()
                .find(|q| q.comment.as_deref() == Some(&format!("label {l}")))
                .map_or("false".to_string(), |q| {
                    q.text.trim_start_matches("E<> ").to_string()
                })
        })
        .collect();
    format!("E<> ({})", parts.join(" and "))
}

fn node_formula(net: &Network, node: &Node) -> String {
    let procs = net.processes();
    assert_eq!(procs.len(), node.locations.len(), "processes of {node:?}");
    let mut atoms: Vec<String> = procs
        .iter()
        .zip(&node.locations)
        .map(|(p, l)| format!("{}.{l}", p.name))
        .collect();
    atoms.extend(node.values.iter().map(|(k, v)| format!("{k} == {v}")));
    format!("({})", atoms.join(" and "))
}

/// The answers known for an importing file: queries with their verdict
/// and source, a reachable-state count, whether a model fault is expected,
/// and answers that do not carry over to integer time.
#[derive(Debug, Default)]
struct Known {
    queries: Vec<(String, bool, String)>,
    states: Option<u64>,
    fault: bool,
    not_comparable: Vec<String>,
}

fn known(file: &str, model: &Model) -> Known {
    let net = &model.network;
    let closed = net.strict_constraints().is_empty();
    let mut k = Known::default();
    for (f, q, v, why) in ARGUED {
        if *f == file {
            k.queries.push((q.to_string(), *v, why.to_string()));
        }
    }
    if file.contains("path_realizable") {
        realizable_path(file, model, &mut k);
    }
    let Some(exp) = (file.starts_with("tchecker/"))
        .then(|| expected_output(file))
        .flatten()
    else {
        return k;
    };
    if let Some(err) = &exp.error {
        assert!(
            err.contains("out-of-bounds"),
            "{file}: imports, yet TChecker says {err}"
        );
        k.fault = true;
        return k;
    }
    let labels = labels(file);
    if let (Some(r), false) = (exp.reachable, labels.is_empty()) {
        let q = label_query(model, &labels);
        if !r || closed {
            let (q, r) = from_some_initial_state(net, &q, r);
            k.queries.push((q, r, format!("tck-reach: REACHABLE {r}")));
        } else {
            k.not_comparable
                .push(format!("{q}: reachable in dense time"));
        }
    }
    if exp.reachable == Some(false) && net.clocks().is_empty() {
        k.states = exp.visited;
    }
    if let Some(nodes) = &exp.nodes {
        let all: Vec<String> = nodes.iter().map(|n| node_formula(net, n)).collect();
        k.queries.push((
            format!("A[] ({})", all.join(" or ")),
            true,
            "tck-reach's whole graph: no other discrete state".to_string(),
        ));
        for f in &all {
            if closed {
                let (q, r) = from_some_initial_state(net, &format!("E<> {f}"), true);
                k.queries.push((q, r, "tck-reach's graph".to_string()));
            } else {
                k.not_comparable
                    .push(format!("E<> {f}: a state of the dense-time graph"));
            }
        }
    }
    k
}

/// uppaal-py's `path_realizable` tests: the first query's comment is a path
/// (locations and edge indices, alternating) that its linear program finds
/// realizable in dense time, from all clocks at 0. That program reads
/// clock constraints only, and strict ones as non-strict, so the claim
/// carries over to clocksmith for one process without variables and without
/// strict constraints: then the path's last location is reachable.
fn realizable_path(file: &str, model: &Model, k: &mut Known) {
    let text = std::fs::read_to_string(corpus_dir().join(file)).expect("readable");
    let comment = text
        .split("<comment>")
        .nth(1)
        .and_then(|rest| rest.split("</comment>").next())
        .expect("a path in the first comment");
    let last = comment.split_whitespace().last().expect("a location");
    let net = &model.network;
    let query = format!("E<> {}.{last}", net.processes()[0].name);
    if net.processes().len() == 1 && net.vars().is_empty() && net.strict_constraints().is_empty() {
        k.queries.push((
            query,
            true,
            format!("uppaal-py: the path `{comment}` is realizable"),
        ));
    } else {
        k.not_comparable.push(format!(
            "{query}: realizable by uppaal-py's relaxed program"
        ));
    }
}

/// Figures of the whole run.
#[derive(Debug, Default)]
struct Totals {
    files: usize,
    imported: usize,
    checked_fully: usize,
    known_answers: usize,
    agreed_queries: usize,
    not_comparable: usize,
    too_big: Vec<String>,
}

const BUDGET: Duration = Duration::from_secs(30);

/// `Err(message)` unless `cond`.
fn ensure(cond: bool, message: impl FnOnce() -> String) -> Result<(), String> {
    if cond {
        Ok(())
    } else {
        Err(message())
    }
}

/// An error of checking `q` on `file`, as a failure message.
fn at<'a>(file: &'a str, q: &'a str) -> impl Fn(CheckError) -> String + 'a {
    move |e| format!("{file}: {q}: {e}")
}

/// Checks an importing file: its known answers on both engines, and the
/// engines' agreement on the file's own queries.
fn check(file: &str, model: &Model, totals: &mut Totals) -> Result<(), String> {
    let net = &model.network;
    let k = known(file, model);
    let options = Options::new().timeout(BUDGET);
    let mut symbolic =
        SymbolicChecker::with_options(net, options.clone(), SymbolicOptions::default())
            .map_err(at(file, "symbolic checker"))?;
    let mut explicit =
        ExplicitChecker::with_options(net, options).map_err(at(file, "explicit checker"))?;
    if k.fault {
        ensure(
            matches!(symbolic.reachable_states(), Err(CheckError::Fault(_))),
            || {
                format!(
                    "{file}: TChecker reports a value out of range, the symbolic checker no fault"
                )
            },
        )?;
        ensure(
            matches!(explicit.reachable_states(), Err(CheckError::Fault(_))),
            || {
                format!(
                    "{file}: TChecker reports a value out of range, the explicit checker no fault"
                )
            },
        )?;
        totals.known_answers += 1;
        totals.checked_fully += 1;
        return Ok(());
    }
    let states = symbolic
        .reachable_states()
        .map_err(at(file, "reachable states"))?;
    let n = explicit
        .reachable_states()
        .map_err(at(file, "reachable states"))?;
    ensure(n == states, || {
        format!("{file}: the engines count {n} and {states} states")
    })?;
    if let Some(n) = k.states {
        ensure(u64::try_from(&states).ok() == Some(n), || {
            format!("{file}: tck-reach visits {n} states, clocksmith counts {states}")
        })?;
        totals.known_answers += 1;
    }
    for (q, expect, why) in &k.queries {
        let s = symbolic.check(q).map_err(at(file, q))?.holds;
        ensure(s == *expect, || {
            format!("{file}: symbolic says {s} on `{q}`; {why}")
        })?;
        let x = explicit.check(q).map_err(at(file, q))?.holds;
        ensure(x == *expect, || {
            format!("{file}: explicit says {x} on `{q}`; {why}")
        })?;
        totals.known_answers += 1;
    }
    // The file's own queries: no answer known, but the engines must agree.
    for q in model.queries.iter().filter(|q| q.is_checkable()) {
        let s = symbolic.check(&q.text).map_err(at(file, &q.text))?.holds;
        let x = explicit.check(&q.text).map_err(at(file, &q.text))?.holds;
        ensure(s == x, || {
            format!("{file}: the engines disagree on `{}`", q.text)
        })?;
        totals.agreed_queries += 1;
    }
    totals.not_comparable += k.not_comparable.len();
    totals.checked_fully += 1;
    Ok(())
}

#[test]
fn every_corpus_file_imports_or_is_listed_with_its_error_and_known_answers_hold() {
    let files = corpus_files();
    let listed: BTreeSet<&str> = CASES.iter().map(|(f, _)| *f).collect();
    let unlisted: Vec<&String> = files
        .iter()
        .filter(|f| !listed.contains(f.as_str()))
        .collect();
    assert!(
        unlisted.is_empty(),
        "corpus files missing from CASES: {unlisted:?}"
    );
    let missing: Vec<&&str> = listed
        .iter()
        .filter(|f| !files.iter().any(|g| g == **f))
        .collect();
    assert!(
        missing.is_empty(),
        "CASES names files not in the corpus: {missing:?}"
    );
    let mut totals = Totals::default();
    let mut failures = Vec::new();
    for (file, outcome) in CASES {
        totals.files += 1;
        let start = std::time::Instant::now();
        let result = match (outcome, import(file)) {
            (Imports, Ok(model)) => {
                totals.imported += 1;
                check(file, &model, &mut totals)
            }
            (TooBig(why), Ok(_)) => {
                totals.imported += 1;
                totals.too_big.push(format!("{file}: {why}"));
                Ok(())
            }
            (Imports | TooBig(_), Err(e)) => Err(format!("{file} no longer imports: {e}")),
            (Rejected(want, part) | RightlyRejected(want, part), Err(e)) => ensure(
                kind(&e) == Some(*want) && e.to_string().contains(part),
                || format!("{file}: expected {want:?} error with `{part}`, got: {e}"),
            ),
            (Rejected(..), Ok(_)) => Err(format!("{file} imports now: list it as importing")),
            (RightlyRejected(..), Ok(_)) => Err(format!(
                "{file} imports, but TChecker rejects it (see its expected output)"
            )),
        };
        println!("{file}: {:.1} s", start.elapsed().as_secs_f64());
        failures.extend(result.err());
    }
    println!(
        "corpus: {} files, {} import, {} checked on both engines, {} known answers hold, \
         {} file queries on which the engines agree, {} dense-time answers not comparable",
        totals.files,
        totals.imported,
        totals.checked_fully,
        totals.known_answers,
        totals.agreed_queries,
        totals.not_comparable
    );
    println!(
        "not checked, too big for the test's budget:\n  {}",
        totals.too_big.join("\n  ")
    );
    assert!(
        failures.is_empty(),
        "{} failures:\n{}",
        failures.len(),
        failures.join("\n")
    );
}

/// The TickTac benchmarks' authors wrote each model once for UPPAAL and
/// once for TChecker: both files must import to the same state space (the
/// same number of reachable states) and give the same verdict on the
/// property the models are about. The explicit checker answers: this
/// compares the imports, and the engines are compared elsewhere.
#[test]
fn ticktac_models_written_for_uppaal_and_for_tchecker_agree() {
    let pairs = [
        (
            "arbiter_tree-3.xml",
            "arbiter_tree-3.tck",
            (
                "Client_1.work and Client_2.work",
                "Client_1.work and Client_2.work",
            ),
        ),
        (
            "fischer_3_10_10.xml",
            "fischer-3.tck",
            ("P(1).cs and P(2).cs", "P1.cs and P2.cs"),
        ),
        (
            "fischer-TY_3_10_10.xml",
            "fischer-TY-3.tck",
            (
                "P(1).critical and P(2).critical",
                "P1.critical and P2.critical",
            ),
        ),
        ("mutex_3_1_2.xml", "mutex-3.tck", ("true", "true")),
        ("scheduler_3_1_1.xml", "scheduler-3.tck", ("true", "true")),
        ("sts_3_10_2.xml", "sts-3.tck", ("true", "true")),
    ];
    for (xml, tck, (in_uppaal, in_tchecker)) in pairs {
        let mut answers = Vec::new();
        for (file, target) in [(xml, in_uppaal), (tck, in_tchecker)] {
            let file = format!("ticktac/{file}");
            let model = import(&file).unwrap_or_else(|e| panic!("{file}: {e}"));
            let mut c = ExplicitChecker::new(&model.network).unwrap_or_else(|e| panic!("{e}"));
            let states = c
                .reachable_states()
                .unwrap_or_else(|e| panic!("{file}: {e}"));
            let reach = c
                .check(&format!("E<> {target}"))
                .unwrap_or_else(|e| panic!("{file}: {e}"))
                .holds;
            answers.push((states, reach));
        }
        assert_eq!(answers[0], answers[1], "{xml} and {tck}");
    }
}
