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
