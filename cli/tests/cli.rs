//! The `clocksmith` command line: verdicts, JSON, traces, exports and exit
//! codes, on small model files written for these tests (`tests/models/`).

use clocksmith::check::Checker;
use clocksmith::explicit::ExplicitChecker;
use clocksmith::models::fischer;
use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn model(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/models")
        .join(name)
}

fn clocksmith(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_clocksmith"))
        .args(args)
        .output()
        .expect("the clocksmith binary runs")
}

fn json(out: &Output) -> Value {
    let text = String::from_utf8_lossy(&out.stdout);
    serde_json::from_str(text.trim())
        .unwrap_or_else(|e| panic!("not one JSON object ({e}): {text}"))
}

/// The reachable states of the full space, by the explicit checker.
fn explicit_count(net: &clocksmith::model::Network) -> u64 {
    let n = ExplicitChecker::new(net)
        .unwrap()
        .reachable_states()
        .unwrap();
    u64::try_from(&n).unwrap()
}

/// The states of the active-clock reduced space, by the explicit checker.
fn explicit_reduced_count(net: &clocksmith::model::Network) -> u64 {
    let (n, space) = ExplicitChecker::new(net)
        .unwrap()
        .explored_states()
        .unwrap();
    assert_eq!(space, clocksmith::check::StateSpace::ActiveClocks);
    u64::try_from(&n).unwrap()
}

#[test]
fn the_files_queries_hold_exit_0_and_the_count_is_the_builders() {
    let path = model("fischer.xml");
    let out = clocksmith(&["check", path.to_str().unwrap(), "--json", "--count"]);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let report = json(&out);
    assert_eq!(report["engine"], "symbolic");
    assert_eq!(report["model"], path.to_str().unwrap());
    let expected = explicit_count(&fischer(3, 2, false).unwrap());
    assert_eq!(report["reachable_states"], expected);
    // The checks explore the reduced space, and say so.
    assert_eq!(report["space"], "active-clocks");
    let reduced = explicit_reduced_count(&fischer(3, 2, false).unwrap());
    assert_eq!(report["explored_states"], reduced);
    assert!(reduced < expected);
    let queries = report["queries"].as_array().unwrap();
    assert_eq!(queries.len(), 2);
    assert_eq!(
        queries[0]["query"],
        "A[] not ((P(1).cs and P(2).cs) or (P(1).cs and P(3).cs) or (P(2).cs and P(3).cs))"
    );
    assert!(queries.iter().all(|q| q["holds"] == true));
    assert!(queries.iter().all(|q| q["seconds"].is_f64()));
}

#[test]
fn a_failing_query_exits_1_with_a_counterexample_on_both_engines() {
    let path = model("fischer_weak.xml");
    for engine in ["symbolic", "explicit"] {
        let out = clocksmith(&[
            "check",
            path.to_str().unwrap(),
            "--engine",
            engine,
            "--json",
            "--trace",
            "--count",
        ]);
        assert_eq!(out.status.code(), Some(1), "engine {engine}");
        let report = json(&out);
        assert_eq!(report["engine"], engine);
        let expected = explicit_count(&fischer(3, 2, true).unwrap());
        assert_eq!(report["reachable_states"], expected);
        let mutex = &report["queries"][0];
        assert_eq!(mutex["holds"], false);
        let trace = &mutex["trace"];
        assert_eq!(trace["kind"], "counterexample");
        let states = trace["states"].as_array().unwrap();
        let last = states.last().unwrap();
        let in_cs = ["P(1)", "P(2)", "P(3)"]
            .iter()
            .filter(|p| last["state"][**p] == "cs")
            .count();
        assert_eq!(
            in_cs, 2,
            "the counterexample ends with two processes in cs: {last}"
        );
        assert!(states[1]["transition"].is_string());
        // The rows: the initial state, then actions, synchronisations and
        // delays (consecutive ticks folded into one), numbered by the state
        // they lead to.
        assert_eq!(states[0]["kind"], "initial");
        assert_eq!(states[0]["step"], 0);
        let mut previous = ("initial", 0);
        for row in &states[1..] {
            let kind = row["kind"].as_str().unwrap();
            let step = row["step"].as_u64().unwrap();
            match kind {
                "delay" => {
                    let k = row["delay"].as_u64().unwrap();
                    assert!(k >= 1, "{row}");
                    assert_eq!(step, previous.1 + k, "{row}");
                    assert_ne!(previous.0, "delay", "ticks are folded: {row}");
                    assert_eq!(row["transition"], format!("delay {k}"));
                }
                "action" | "sync" => {
                    assert_eq!(step, previous.1 + 1, "{row}");
                    let moves = row["moves"].as_array().unwrap();
                    assert_eq!(moves.len(), if kind == "sync" { 2 } else { 1 }, "{row}");
                    for m in moves {
                        assert!(m["process"].is_string() && m["edge"].is_u64(), "{m}");
                        assert!(m["source"].is_string() && m["target"].is_string(), "{m}");
                    }
                }
                other => panic!("unexpected row kind {other}: {row}"),
            }
            previous = (kind, step);
        }
        assert!(states.iter().any(|r| r["kind"] == "delay"), "{trace}");
        // The figures of the check, as the library serialises them.
        assert!(mutex["stats"]["iterations"].is_u64(), "{mutex}");
        assert_eq!(mutex["stats"]["cached"], false);
    }
}

/// Every reachability strategy (and the automatic choice) gives the same
/// count and verdicts, with and without the active-clock reduction.
#[test]
fn reachability_strategies_agree() {
    let path = model("fischer_weak.xml");
    for reduced in [false, true] {
        let mut seen = Vec::new();
        for strategy in ["bfs", "chaining", "delay-closed", "chosen"] {
            // Every query inside the reachable set, so that it is counted.
            let mut args = vec!["check", path.to_str().unwrap(), "--json", "--goal", "full"];
            if strategy != "chosen" {
                args.extend(["--reachability", strategy]);
            }
            if !reduced {
                args.push("--full-space");
            }
            let out = clocksmith(&args);
            assert_eq!(out.status.code(), Some(1), "{strategy}");
            let report = json(&out);
            let verdicts: Vec<Value> = report["queries"]
                .as_array()
                .unwrap()
                .iter()
                .map(|q| q["holds"].clone())
                .collect();
            seen.push((report["explored_states"].clone(), verdicts));
        }
        assert!(seen.windows(2).all(|w| w[0] == w[1]), "{seen:?}");
        let (explicit, _) = ExplicitChecker::with_options(
            fischer(3, 2, true).unwrap(),
            clocksmith::check::Options::new().active_clocks(reduced),
        )
        .unwrap()
        .explored_states()
        .unwrap();
        assert_eq!(seen[0].0, u64::try_from(&explicit).unwrap());
    }
    for bad in [
        ["--reachability", "dfs"],
        ["--threads", "0"],
        ["--threads", "65"],
        ["--cache", "0"],
        ["--cache", "2000000000"],
    ] {
        let mut args = vec!["check", path.to_str().unwrap()];
        args.extend(bad);
        assert_eq!(clocksmith(&args).status.code(), Some(2), "{bad:?}");
    }
    let two = json(&clocksmith(&[
        "check",
        path.to_str().unwrap(),
        "--json",
        "--threads",
        "2",
        "--cache",
        "4096",
        "--count",
    ]));
    let full = explicit_count(&fischer(3, 2, true).unwrap());
    assert_eq!(two["reachable_states"], full);
    // Both flags for the space are refused together.
    let both = clocksmith(&[
        "check",
        path.to_str().unwrap(),
        "--active-clocks",
        "--full-space",
    ]);
    assert_eq!(both.status.code(), Some(2));
}

#[test]
fn active_clocks_count_a_smaller_space_with_the_same_verdicts() {
    let path = model("fischer_weak.xml");
    // `--goal full`: every query inside the reachable set, counted.
    let full = json(&clocksmith(&[
        "check",
        path.to_str().unwrap(),
        "--json",
        "--full-space",
        "--goal",
        "full",
    ]));
    assert_eq!(full["space"], "full");
    assert!(full.get("reachable_states").is_none(), "only with --count");
    assert_eq!(
        full["explored_states"],
        explicit_count(&fischer(3, 2, true).unwrap())
    );
    for engine in ["symbolic", "explicit"] {
        let out = clocksmith(&[
            "check",
            path.to_str().unwrap(),
            "--engine",
            engine,
            "--json",
            "--trace",
            "--active-clocks",
            "--goal",
            "full",
        ]);
        assert_eq!(out.status.code(), Some(1), "engine {engine}");
        let reduced = json(&out);
        assert_eq!(reduced["space"], "active-clocks");
        assert_eq!(
            reduced["explored_states"],
            explicit_reduced_count(&fischer(3, 2, true).unwrap())
        );
        assert!(
            reduced["explored_states"].as_u64() < full["explored_states"].as_u64(),
            "engine {engine}"
        );
        let verdicts = |r: &Value| -> Vec<Value> {
            r["queries"]
                .as_array()
                .unwrap()
                .iter()
                .map(|q| q["holds"].clone())
                .collect()
        };
        assert_eq!(verdicts(&reduced), verdicts(&full), "engine {engine}");
        // The counterexample (lifted to the full space and replayed by the
        // checker) still ends with two processes in `cs`.
        let states = reduced["queries"][0]["trace"]["states"].as_array().unwrap();
        let last = &states.last().unwrap()["state"];
        let in_cs = ["P(1)", "P(2)", "P(3)"]
            .iter()
            .filter(|p| last[**p] == "cs")
            .count();
        assert_eq!(in_cs, 2, "engine {engine}: {last}");
    }
}

#[test]
fn an_infinite_timeout_means_none() {
    let path = model("fischer.xml");
    let out = clocksmith(&["check", path.to_str().unwrap(), "--timeout", "inf"]);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

#[test]
fn queries_from_the_command_line_replace_the_files() {
    let path = model("fischer.xml");
    let out = clocksmith(&[
        "check",
        path.to_str().unwrap(),
        "-q",
        "E<> P(2).cs",
        "-q",
        "A[] P(1).x <= 3",
    ]);
    let text = String::from_utf8_lossy(&out.stdout);
    // x is unbounded outside req: A[] x <= 3 fails.
    assert_eq!(out.status.code(), Some(1), "{text}");
    assert!(
        text.contains("holds") && text.contains("E<> P(2).cs"),
        "{text}"
    );
    assert!(
        text.contains("FAILS") && text.contains("A[] P(1).x <= 3"),
        "{text}"
    );
}

#[test]
fn tchecker_files_keep_their_process_names() {
    let path = model("mutex.tck");
    let out = clocksmith(&[
        "check",
        path.to_str().unwrap(),
        "-q",
        "A[] not (P1.cs and P2.cs)",
        "-q",
        "E<> P2.cs",
        "--json",
        "--count",
    ]);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let report = json(&out);
    // idle/idle, cs/idle, idle/cs: the lock is determined by the locations.
    assert_eq!(report["reachable_states"], 3);
}

#[test]
fn errors_in_the_input_exit_2_and_name_the_line() {
    let broken = model("broken.xml");
    let out = clocksmith(&["check", broken.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("broken.xml") && err.contains("line 11"),
        "{err}"
    );

    let missing = model("no_such_file.xml");
    let out = clocksmith(&["check", missing.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));

    // A query of the command line that does not parse is an input error
    // too, reported before any state space is built.
    let path = model("fischer.xml");
    let out = clocksmith(&[
        "check",
        path.to_str().unwrap(),
        "-q",
        "E<> P(1).nowhere",
        "--json",
    ]);
    assert_eq!(out.status.code(), Some(2));
    assert!(out.stdout.is_empty());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("bad query `E<> P(1).nowhere`") && err.contains("nowhere"),
        "{err}"
    );
}

/// Every query is parsed and resolved before any state space is built: with
/// a work limit that stops the first exploration (the symbolic engine's
/// encoding, the explicit engine's graph) at once, a misspelled query among
/// good ones is what is reported, not the limit.
#[test]
fn queries_are_parsed_before_any_state_space_is_built() {
    let path = model("fischer_weak.xml");
    let path = path.to_str().unwrap();
    for limit in [
        ["--engine", "symbolic", "--max-nodes", "1"],
        ["--engine", "explicit", "--max-states", "1"],
    ] {
        // With good queries only, the limit ends the run: it explores first.
        let mut args = vec!["check", path, "-q", "E<> P(1).cs"];
        args.extend(limit);
        let out = clocksmith(&args);
        // The limit is the run's error, or the query's (in the table).
        let err = String::from_utf8_lossy(&out.stderr) + String::from_utf8_lossy(&out.stdout);
        assert_eq!(out.status.code(), Some(2), "{limit:?}");
        assert!(err.contains("limit"), "{limit:?}: {err}");
        // A bad query among them is reported instead, before exploring.
        let mut args = vec!["check", path, "-q", "E<> P(1).cs", "-q", "E<> P(9).cs"];
        args.extend(limit);
        let out = clocksmith(&args);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{limit:?}");
        assert!(err.contains("bad query `E<> P(9).cs`"), "{limit:?}: {err}");
        assert!(!err.contains("limit"), "{limit:?}: {err}");
    }
}

#[test]
fn exports_read_back_with_the_same_verdicts() {
    let path = model("fischer.xml");
    let dir = std::env::temp_dir().join(format!("clocksmith-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    for (to, file) in [("uppaal", "fischer.xml"), ("tchecker", "fischer.tck")] {
        let exported = dir.join(file);
        let out = clocksmith(&[
            "export",
            path.to_str().unwrap(),
            "--to",
            to,
            "-o",
            exported.to_str().unwrap(),
            "-q",
            "E<> P(1).cs",
        ]);
        assert_eq!(
            out.status.code(),
            Some(0),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let out = clocksmith(&["check", exported.to_str().unwrap(), "--json", "--count"]);
        let report = json(&out);
        assert_eq!(
            report["reachable_states"],
            explicit_count(&fischer(3, 2, false).unwrap()),
            "export to {to}"
        );
    }
    let out = clocksmith(&["export", path.to_str().unwrap(), "--to", "smv"]);
    assert_eq!(out.status.code(), Some(0));
    let smv = String::from_utf8_lossy(&out.stdout);
    assert!(smv.contains("MODULE main"), "{smv}");
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn info_describes_the_model() {
    let path = model("fischer.xml");
    let out = clocksmith(&["info", path.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(0));
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.contains("3 processes"), "{text}");
    assert!(text.contains("P(2): A, req, wait, cs"), "{text}");
    assert!(text.contains("strict clock constraints"), "{text}");
    assert!(text.contains("2 queries"), "{text}");
}

#[test]
fn queries_clocksmith_cannot_check_are_reported_and_the_others_checked() {
    let path = model("statistical.xml");
    let out = clocksmith(&["check", path.to_str().unwrap(), "--json"]);
    assert_eq!(out.status.code(), Some(2), "an unchecked query is an error");
    let report = json(&out);
    let queries = report["queries"].as_array().unwrap();
    let got: Vec<(&str, &Value)> = queries
        .iter()
        .map(|q| (q["query"].as_str().unwrap(), &q["holds"]))
        .collect();
    assert_eq!(
        got,
        [
            ("E<> Lamp.On", &Value::Bool(true)),
            ("Pr[<=10](<> Lamp.On)", &Value::Null),
            ("simulate[<=10]{x}", &Value::Null),
            ("A[] not Lamp.On", &Value::Bool(false)),
        ],
        "the heading is no query"
    );
    let why = queries[1]["error"].as_str().unwrap();
    assert!(
        why.contains("line 17") && why.contains("statistical query (`Pr`) is not supported"),
        "{why}"
    );
    assert!(queries[2]["error"].as_str().unwrap().contains("`simulate`"));
    assert!(queries[0].get("error").is_none());

    let info = clocksmith(&["info", path.to_str().unwrap()]);
    assert_eq!(info.status.code(), Some(0));
    let text = String::from_utf8_lossy(&info.stdout);
    assert!(text.contains("4 queries in the file"), "{text}");
    assert!(text.contains("not checked: line 17"), "{text}");

    // The export leaves out what it could not check.
    let export = clocksmith(&["export", path.to_str().unwrap(), "--to", "uppaal"]);
    assert_eq!(
        export.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&export.stderr)
    );
    let text = String::from_utf8_lossy(&export.stdout);
    assert!(
        text.contains("E&lt;&gt; Lamp.On") && !text.contains("Pr["),
        "{text}"
    );
}

#[test]
fn value_queries_give_values() {
    let path = model("values.xml");
    for engine in ["symbolic", "explicit"] {
        let out = clocksmith(&[
            "check",
            path.to_str().unwrap(),
            "--engine",
            engine,
            "--json",
        ]);
        assert_eq!(
            out.status.code(),
            Some(0),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let report = json(&out);
        let queries = report["queries"].as_array().unwrap();
        let values: Vec<&Value> = queries.iter().map(|q| &q["values"]).collect();
        let one = |expr: &str, value: Value, exact: bool| serde_json::json!({"expr": expr, "value": value, "exact": exact});
        let expected = [
            Value::from(vec![one("n", 8.into(), true)]),
            Value::from(vec![one("n", 5.into(), true), one("x", 3.into(), true)]),
            Value::from(vec![one("x", 2.into(), true)]),
            Value::from(vec![one("x", 4.into(), false)]),
            Value::from(vec![one("n", Value::Null, true)]),
            Value::Null,
        ];
        assert_eq!(values, expected.iter().collect::<Vec<_>>(), "{engine}");
        let holds: Vec<&Value> = queries.iter().map(|q| &q["holds"]).collect();
        let t = &Value::Bool(true);
        assert_eq!(holds, [t, t, t, t, &Value::Bool(false), t]);
        assert!(queries.iter().all(|q| q.get("error").is_none()));
    }

    // The table shows the values; `--trace` each witness.
    let out = clocksmith(&["check", path.to_str().unwrap(), "--trace"]);
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.contains("sup{P.A}: n, x  [n = 5, x = 3]"), "{text}");
    assert!(text.contains("sup: x  [x >= 4]"), "{text}");
    assert!(text.contains("sup{n > 8}: n  [n: none]"), "{text}");
    assert!(text.contains("witness of n = 8:"), "{text}");

    // A value query given on the command line, and its witness in JSON.
    let out = clocksmith(&[
        "check",
        path.to_str().unwrap(),
        "-q",
        "inf{P.B}: n",
        "--json",
        "--trace",
    ]);
    let report = json(&out);
    let value = &report["queries"][0]["values"][0];
    assert_eq!(value["value"], 5);
    let states = value["trace"]["states"].as_array().unwrap();
    assert_eq!(states.last().unwrap()["state"]["n"], 5);
    assert_eq!(value["trace"]["kind"], "witness");
}

/// A model file of one process whose edge calls a function that loops about
/// 10^9 times, with `queries` queries: no limit here is long enough for it.
fn endless_model(queries: usize) -> TempFile {
    let queries: String = (0..queries)
        .map(|i| format!("<query><formula>E&lt;&gt; x == {i}</formula></query>"))
        .collect();
    let xml = format!(
        r#"<nta><declaration>int x; int f(int n) {{ int s = 0; int i; int j;
for (i = 0; i &lt; 1000000; i++) {{ for (j = 0; j &lt; 1000; j++) {{ s = (s + i * j) % 7; }} }}
return s; }}</declaration>
<template><name>P</name><location id="a"><name>A</name></location><init ref="a"/>
<transition><source ref="a"/><target ref="a"/><label kind="assignment">x = f(x)</label></transition>
</template><system>system P;</system><queries>{queries}</queries></nta>"#
    );
    TempFile::with("endless.xml", &xml)
}

/// A file in the target directory's temporary space, removed when dropped.
struct TempFile(PathBuf);

impl TempFile {
    fn with(name: &str, text: &str) -> TempFile {
        use std::sync::atomic::{AtomicUsize, Ordering};
        static MADE: AtomicUsize = AtomicUsize::new(0);
        let n = MADE.fetch_add(1, Ordering::Relaxed);
        let path = Path::new(env!("CARGO_TARGET_TMPDIR"))
            .join(format!("{}-{n}-{name}", std::process::id()));
        std::fs::write(&path, text).unwrap();
        TempFile(path)
    }

    fn arg(&self) -> &str {
        self.0.to_str().unwrap()
    }
}

impl Drop for TempFile {
    fn drop(&mut self) {
        let _ = std::fs::remove_file(&self.0);
    }
}

/// The longest a run may take to stop at a 1 s limit in these tests (the
/// measure is the limit plus one second; a loaded machine gets more).
const SLACK: std::time::Duration = std::time::Duration::from_secs(10);

#[test]
fn a_timeout_while_encoding_prints_one_json_object_with_every_query_unanswered() {
    let file = endless_model(3);
    for engine in ["symbolic", "explicit"] {
        let start = std::time::Instant::now();
        let out = clocksmith(&[
            "check",
            file.arg(),
            "--engine",
            engine,
            "--timeout",
            "1",
            "--json",
        ]);
        assert!(start.elapsed() < SLACK, "{engine}: {:?}", start.elapsed());
        assert_eq!(out.status.code(), Some(2), "{engine}");
        let report = json(&out);
        assert_eq!(report["explored_states"], Value::Null, "{engine}");
        let queries = report["queries"].as_array().unwrap();
        assert_eq!(queries.len(), 3, "{engine}");
        for q in queries {
            assert_eq!(q["holds"], Value::Null, "{engine}: {q}");
            let error = q["error"].as_str().unwrap();
            assert!(error.contains("timeout: 1 s"), "{engine}: {error}");
        }
    }
}

#[test]
fn a_query_timeout_bounds_each_query_and_the_table_says_why() {
    let file = endless_model(1);
    let start = std::time::Instant::now();
    let out = clocksmith(&[
        "check",
        file.arg(),
        "--engine",
        "explicit",
        "--query-timeout",
        "0.5",
    ]);
    assert!(start.elapsed() < SLACK, "{:?}", start.elapsed());
    assert_eq!(out.status.code(), Some(2));
    // The query's row says why (or the run's error, when the space was
    // being counted first).
    let err = String::from_utf8_lossy(&out.stdout) + String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("timeout: 0.5 s"), "{err}");
}

#[test]
fn a_full_or_closed_output_is_an_error_with_exit_2() {
    let path = model("fischer.xml");
    let full = std::path::Path::new("/dev/full");
    if !full.exists() {
        return;
    }
    for args in [
        vec!["info", path.to_str().unwrap()],
        vec!["check", path.to_str().unwrap(), "--json"],
        vec!["export", path.to_str().unwrap(), "--to", "smv"],
    ] {
        let out = Command::new(env!("CARGO_BIN_EXE_clocksmith"))
            .args(&args)
            .stdout(std::fs::File::create(full).unwrap())
            .output()
            .unwrap();
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains("cannot write the output"), "{args:?}: {err}");
        assert!(!err.contains("panicked"), "{args:?}: {err}");
    }
}
