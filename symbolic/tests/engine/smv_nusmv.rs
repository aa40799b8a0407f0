//! The SMV export checked by the real NuSMV: for Fischer's protocol, a
//! network with every kind of synchronisation, and random networks (model
//! errors included), every `SPEC` NuSMV answers must be clocksmith's
//! verdict, and the final `SPEC AG !err` must fail exactly when clocksmith
//! reports a model error.
//!
//! NuSMV is found through `CLOCKSMITH_NUSMV` or at `target/nusmv/bin/NuSMV`,
//! where the test builds it with `scripts/install-nusmv` when it is missing
//! (`.ci/run` calls the script before the tests). If it cannot be built the
//! test fails, saying why: nothing is skipped silently.

use crate::common;
use clocksmith_symbolic::check::{CheckError, Checker};
use clocksmith_symbolic::explicit::ExplicitChecker;
use clocksmith_symbolic::format::smv::export;
use clocksmith_symbolic::format::ExportError;
use clocksmith_symbolic::model::{ChannelKind, FunctionSpec, Network, NetworkBuilder, Type};
use clocksmith_symbolic::symbolic::SymbolicChecker;
use clocksmith_symbolic::testing::{gen_case, query_text, GenConfig};
use std::path::PathBuf;
use std::process::Command;
use std::sync::OnceLock;

/// The NuSMV binary: `CLOCKSMITH_NUSMV`, else `target/nusmv/bin/NuSMV`, built
/// there by `scripts/install-nusmv` on first use (once per test run; a few
/// minutes), so that the README's test command needs nothing installed first.
fn nusmv() -> PathBuf {
    static NUSMV: OnceLock<PathBuf> = OnceLock::new();
    NUSMV
        .get_or_init(|| {
            if let Ok(p) = std::env::var("CLOCKSMITH_NUSMV") {
                return PathBuf::from(p);
            }
            let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..");
            let p = root.join("target/nusmv/bin/NuSMV");
            if p.exists() {
                return p;
            }
            eprintln!("NuSMV not found: building it with scripts/install-nusmv (once)");
            let out = Command::new(root.join("scripts/install-nusmv"))
                .output()
                .expect("runs scripts/install-nusmv");
            assert!(
                out.status.success() && p.exists(),
                "scripts/install-nusmv could not build NuSMV (or set CLOCKSMITH_NUSMV to a \
                 NuSMV 2.5 binary):\n{}",
                String::from_utf8_lossy(&out.stderr)
            );
            p
        })
        .clone()
}

/// NuSMV's verdicts for the `SPEC`s of `smv`, in order.
fn nusmv_verdicts(smv: &str, name: &str) -> Vec<bool> {
    let dir = std::env::temp_dir().join(format!("clocksmith-smv-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let file = dir.join(format!("{name}.smv"));
    std::fs::write(&file, smv).expect("write");
    let out = Command::new(nusmv())
        .arg(&file)
        .output()
        .expect("runs NuSMV");
    let stdout = String::from_utf8_lossy(&out.stdout);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        out.status.success(),
        "NuSMV failed on {}:\n{stderr}\n{stdout}",
        file.display()
    );
    // A long specification is printed over several lines before its verdict.
    let verdicts: Vec<bool> = stdout
        .split("-- specification ")
        .skip(1)
        .map(|chunk| {
            let t = chunk.find("  is true").unwrap_or(usize::MAX);
            let f = chunk.find("  is false").unwrap_or(usize::MAX);
            assert!(t != f, "no verdict in NuSMV's output: {chunk}");
            t < f
        })
        .collect();
    let _ = std::fs::remove_file(&file);
    verdicts
}

/// Compares NuSMV with both engines on `queries`: `None` if the network or
/// a query is not exported, else whether clocksmith reported a model error.
fn cross_check(net: &Network, queries: &[String], name: &str) -> Option<bool> {
    let refs: Vec<&str> = queries.iter().map(String::as_str).collect();
    let smv = match export(net, &refs) {
        Ok(s) => s,
        Err(ExportError::Unsupported { .. }) => return None,
        Err(e) => panic!("{name}: {e}"),
    };
    let verdicts = nusmv_verdicts(&smv, name);
    assert_eq!(
        verdicts.len(),
        queries.len() + 1,
        "{name}: NuSMV's output\n{smv}"
    );
    let no_error = *verdicts.last().expect("the error spec");
    let mut explicit = ExplicitChecker::new(net).expect("explicit");
    let mut symbolic = SymbolicChecker::new(net).expect("symbolic");
    let mut faulted = false;
    for (q, nv) in queries.iter().zip(&verdicts) {
        match (explicit.check(q), symbolic.check(q)) {
            (Ok(e), Ok(s)) => {
                assert_eq!(e.holds, s.holds, "{name}: engines on `{q}`");
                assert_eq!(e.holds, *nv, "{name}: NuSMV on `{q}`\n{smv}");
            }
            (Err(CheckError::Fault(_)), Err(CheckError::Fault(_))) => faulted = true,
            (e, s) => panic!(
                "{name}: `{q}`: {:?} / {:?}",
                e.map(|v| v.holds),
                s.map(|v| v.holds)
            ),
        }
    }
    if queries.is_empty() {
        faulted = matches!(explicit.reachable_states(), Err(CheckError::Fault(_)));
    }
    assert_eq!(
        !no_error, faulted,
        "{name}: NuSMV's `AG !err` vs clocksmith's model error\n{smv}"
    );
    Some(faulted)
}

fn fischer_queries() -> Vec<String> {
    [
        "A[] not (P(1).cs and P(2).cs)",
        "E<> P(1).cs",
        "P(1).req --> P(1).cs",
        "A[] (P(1).wait imply E<> P(1).cs)",
        "E[] not P(1).cs",
        "A<> P(1).req",
        "E[ not P(2).cs U P(1).cs ]",
        "AX AX P(1).A",
        "EX P(1).req",
        "A[] not deadlock",
        "A[] (P(1).x <= 3 or not P(1).req)",
        "E<> (P(2).wait and P(2).x > 2 and id == 2)",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect()
}

#[test]
fn fischer_agrees_with_nusmv() {
    for (n, k, weak) in [(2, 1, false), (2, 2, true), (3, 1, false)] {
        let net = common::fischer(n, k, weak);
        let name = format!("fischer{n}{k}{weak}");
        assert_eq!(cross_check(&net, &fischer_queries(), &name), Some(false));
    }
}

#[test]
fn synchronisations_agree_with_nusmv() {
    let mut b = NetworkBuilder::new();
    b.int_array("a", 0, 3, 2, [0]);
    b.int("n", 0, 5, 0);
    b.channel("go", ChannelKind::BINARY);
    b.channel("all", ChannelKind::BROADCAST);
    b.channel("now", ChannelKind::URGENT);
    let s = b.automaton("S");
    s.clock("x");
    s.location("I").initial().invariant("x <= 3");
    s.location("C").committed();
    s.location("U").urgent();
    s.location("W");
    s.edge("I", "C").guard("x >= 1").sync("go!").update("x = 0");
    s.edge("C", "U").sync("all!").update("n = n + 1");
    s.edge("U", "W")
        .select("i", 0, 1)
        .guard("a[i] < 3")
        .update("a[i] = a[i] + 1");
    s.edge("W", "I").sync("now!");
    let r = b.automaton("R");
    r.clock("y");
    r.location("A").initial();
    r.location("B");
    r.edge("A", "B").sync("go?").update("y = 0");
    r.edge("B", "A").guard("n < 2 && y >= 1").sync("all?");
    r.edge("A", "A").guard("n >= 1 || a[0] == 2").sync("all?");
    r.edge("A", "A").guard("y > 2").sync("now?");
    r.edge("B", "B").sync("now?");
    let q = b.automaton("Q");
    q.location("A").initial();
    q.location("D");
    q.edge("A", "D").guard("n == 2").sync("all?");
    let net = b.build().expect("builds");
    let queries: Vec<String> = [
        "E<> Q.D",
        "A[] (Q.D imply n >= 2)",
        "E<> (S.W and R.y > 2)",
        "A[] (S.C imply S.x == 0)",
        "E<> deadlock",
        "A<> S.C",
        "S.I --> S.C",
        "E<> a[1] == 3",
        "A[] (a[0] <= 3)",
        "AG EF S.I",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect();
    assert_eq!(cross_check(&net, &queries, "sync"), Some(false));
}

/// A parameter is free in its range initially, as in clocksmith's
/// verdicts (every valuation): `A[] v != 3` fails because of `D = 3`
/// alone, and `E<> P.B` holds for each (see `common::parametric`).
#[test]
fn parameters_are_free_initially_in_nusmv() {
    let net = common::parametric();
    let queries: Vec<String> = ["A[] v != 3", "E<> P.B", "A<> v >= 1", "E<> v == 2"]
        .iter()
        .map(|s| s.to_string())
        .collect();
    assert_eq!(cross_check(&net, &queries, "parameter"), Some(false));
    let mut c = SymbolicChecker::new(&net).expect("symbolic");
    assert!(!c.check("A[] v != 3").expect("checks").holds);
}

#[test]
fn random_networks_agree_with_nusmv() {
    // NuSMV's next-state expressions cannot iterate, and its integers have
    // no bitwise operations.
    let config = GenConfig::for_nusmv();
    let (mut exported, mut faulted) = (0, 0);
    for seed in 0..60 {
        let case = gen_case(seed, &config);
        let Ok(net) = case.net.build() else { continue };
        let queries: Vec<String> = case.queries.iter().map(query_text).collect();
        if let Some(fault) = cross_check(&net, &queries, &format!("seed{seed}")) {
            exported += 1;
            faulted += fault as usize;
        }
    }
    eprintln!("{exported} of 60 random networks exported, {faulted} with a model error");
    assert!(
        exported >= 15,
        "only {exported} of 60 random networks exported"
    );
}

/// Stopwatches: the SMV tick leaves a clock stopped at a current location
/// where it is; NuSMV agrees with both engines on random networks whose
/// locations stop clocks.
#[test]
fn random_networks_with_stopwatches_agree_with_nusmv() {
    let config = GenConfig {
        stopwatches: true,
        ..GenConfig::for_nusmv()
    };
    let mut exported = 0;
    for seed in 0..40 {
        let case = gen_case(seed, &config);
        let Ok(net) = case.net.build() else { continue };
        let queries: Vec<String> = case.queries.iter().map(query_text).collect();
        if cross_check(&net, &queries, &format!("stopwatch{seed}")).is_some() {
            exported += usize::from(net.has_stopwatches());
        }
    }
    assert!(
        exported >= 5,
        "only {exported} of 40 stopwatch networks exported"
    );
}

/// A counter that counts too far: `update` runs on each `tick`-separated
/// step, guarded by `guard`.
fn faulty(guard: &str, update: &str) -> Network {
    let mut b = NetworkBuilder::new();
    b.int("n", 0, 3, 0);
    b.int_array("a", 0, 1, 2, [0]);
    let p = b.automaton("P");
    p.clock("x");
    p.location("A").initial().invariant("x <= 1");
    p.location("B");
    p.edge("A", "A")
        .guard(format!("x == 1 && ({guard})"))
        .update(format!("x = 0; {update}"));
    p.edge("A", "B").guard("n == 3");
    b.build().expect("builds")
}

#[test]
fn model_errors_are_reachable_error_states() {
    let queries: Vec<String> = ["E<> P.B", "A[] n <= 3"]
        .iter()
        .map(|s| s.to_string())
        .collect();
    for (guard, update, fault) in [
        ("true", "n = n + 1", true),
        ("n < 3", "n = n + 1", false),
        ("true", "n = n + 1; a[n] = 1", true),
        ("n < 1", "n = n + 1; a[n] = 1", false),
        ("n == 2", "n = n / (n - n)", true),
        ("true", "n = n / 0", true),
        ("n > 0", "n = n / 0", false),
        ("n < 2", "n = n + 1; if n == 2 { x = n - 3; }", true),
        ("n < 3", "n = n + 1 + 7 % 3 - 1", false),
        ("n / 0 == 1 || n < 3", "n = n + 1", true),
    ] {
        let net = faulty(guard, update);
        let name = format!("fault_{}", update.len());
        let got = cross_check(&net, &queries, &name);
        // A division by a non-constant is not exported (NuSMV 2.5 aborts on it).
        if update.contains("(n - n)") {
            assert_eq!(got, None, "{guard} / {update}");
        } else {
            assert_eq!(got, Some(fault), "{guard} / {update}");
        }
    }
}

/// Functions are inlined: parameters, locals, an early `return` under a
/// condition, a function with effects called as a statement, a boolean
/// result, nested calls; and a function that can end without `return` is
/// a model error in NuSMV too.
#[test]
fn functions_agree_with_nusmv() {
    let build = |clamp_body: &str| {
        let mut b = NetworkBuilder::new();
        b.int("n", 0, 6, 0);
        b.int("m", -3, 3, 0);
        b.function(
            FunctionSpec::new("clamp")
                .param("v", Type::Int)
                .param("hi", Type::Int)
                .returns(Type::Int)
                .body(clamp_body),
        );
        b.function(
            FunctionSpec::new("small")
                .param("v", Type::Int)
                .returns(Type::Bool)
                .body("return v < 3;"),
        );
        b.function(FunctionSpec::new("step").body(
            "let t = clamp(n + 2, 6); if small(t) { n = t; return; } n = t; if m < 3 { m = m + 1; }",
        ));
        let p = b.automaton("P");
        p.clock("x");
        p.location("A").initial().invariant("x <= 2");
        p.location("B");
        p.edge("A", "A").guard("x >= 1").update("x = 0; step();");
        p.edge("A", "B").guard("clamp(m - 1, 2) == 2 && !small(n)");
        b.build().expect("builds")
    };
    let queries: Vec<String> = [
        "E<> P.B",
        "A[] n != 5",
        "E<> m == -1",
        "A[] (m <= 3 and m >= -1)",
        "E<> (n == 6 and m == 2)",
        "A<> P.B",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect();
    let ok = "if v > hi { return hi; } let r = v; return r;";
    assert_eq!(cross_check(&build(ok), &queries, "functions"), Some(false));
    // `clamp(m - 1, 2)` ends without `return` in the initial state.
    let missing = "if v > hi { return hi; } if v >= 0 { return v; }";
    let net = build(missing);
    assert_eq!(cross_check(&net, &queries, "missing_return"), Some(true));
}
