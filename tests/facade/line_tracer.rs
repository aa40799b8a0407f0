//! The paper's line tracer: every verdict of `docs/line-tracer-model.md` §3
//! (and of the extras) for `base`, `l170` and `ds4` on every engine, the
//! vacuity of queries 9 and 10, and the engines' agreement on the
//! reachable-state counts, interleaving variant included.

use clocksmith::check::check_vacuity;
use clocksmith::check::Checker;
use clocksmith::ctl::Formula;
use clocksmith::explicit::ExplicitChecker;
use clocksmith::model::Network;
use clocksmith::models::line_tracer::{line_tracer, queries, ParamSet, Params, REQUIRED};
use clocksmith::symbolic::SymbolicChecker;

/// The engines every verdict is asserted on, by name.
fn engines(net: &Network) -> Vec<(&'static str, Box<dyn Checker + '_>)> {
    vec![
        (
            "explicit",
            Box::new(ExplicitChecker::new(net).expect("explicit checker")),
        ),
        (
            "symbolic",
            Box::new(SymbolicChecker::new(net).expect("symbolic checker")),
        ),
    ]
}

/// The exact reachable-state counts (the model of `docs/line-tracer-model.md`,
/// digital clocks).
const STATES: [(ParamSet, u64); 3] = [
    (ParamSet::Base, 948),
    (ParamSet::L170, 939),
    (ParamSet::Ds4, 3882),
];
/// The plain-interleaving variant of Table 5.
const STATES_INTERLEAVED: u64 = 1_098_819;

fn net(p: &Params) -> Network {
    line_tracer(p).expect("the line tracer builds")
}

fn check_verdicts(set: ParamSet) {
    let net = net(&Params::of(set));
    for (engine, mut checker) in engines(&net) {
        for q in queries() {
            let Some(expected) = q.model.get(set) else {
                continue;
            };
            let v = checker
                .check(&q.text)
                .unwrap_or_else(|e| panic!("{engine}, {set}, query {}: {e}", q.id));
            assert_eq!(
                v.holds, expected,
                "{engine}, {set}, query {} `{}`: docs/line-tracer-model.md §3 says {expected}",
                q.id, q.text
            );
        }
    }
}

#[test]
fn verdicts_base() {
    check_verdicts(ParamSet::Base);
}

#[test]
fn verdicts_l170() {
    check_verdicts(ParamSet::L170);
}

#[test]
fn verdicts_ds4() {
    check_verdicts(ParamSet::Ds4);
}

/// The data itself: every paper query has this model's verdict for every set,
/// the paper's where `docs/line-tracer-model.md` §3 reports one, and the
/// conjunction is of the required queries.
#[test]
fn query_table_is_complete() {
    let qs = queries();
    let paper: Vec<&str> = qs.iter().filter(|q| q.is_paper()).map(|q| q.id).collect();
    assert_eq!(paper, ["1", "2", "3", "4", "5", "6", "7", "8", "9", "10"]);
    for q in &qs {
        for set in ParamSet::ALL {
            assert!(
                q.model.get(set).is_some(),
                "query {} has no {set} verdict",
                q.id
            );
        }
        if q.is_paper() {
            assert!(
                q.paper.base.is_some(),
                "query {}: the paper reports base",
                q.id
            );
        }
    }
    let all = qs.iter().find(|q| q.id == "all").expect("the conjunction");
    for id in REQUIRED {
        let q = qs.iter().find(|q| q.id == id).expect("a required query");
        assert!(
            all.text.contains(&format!("({})", q.text)),
            "conjunction lacks {id}"
        );
    }
    assert!(
        !all.text.contains("(E<> C.unwanted)"),
        "query 4 is not a requirement"
    );
}

/// Queries 9 and 10 hold vacuously in both their atoms; no other query of
/// the paper is vacuous.
#[test]
fn vacuity_of_9_and_10() {
    for set in ParamSet::ALL {
        let net = net(&Params::of(set));
        for (engine, mut checker) in engines(&net) {
            for q in queries().into_iter().filter(|q| q.is_paper()) {
                let f = Formula::parse(&net, &q.text).expect("query parses");
                let report = check_vacuity(checker.as_mut(), &f)
                    .unwrap_or_else(|e| panic!("{engine}, {set}, query {}: {e}", q.id));
                let unused: Vec<String> = report
                    .irrelevant()
                    .map(|a| a.atom.display(&net).to_string())
                    .collect();
                let turn = match q.id {
                    "9" => "C.turnRight",
                    "10" => "C.turnLeft",
                    _ => {
                        assert!(
                            !report.is_vacuous(),
                            "{engine}, {set}: query {} is vacuous in {unused:?}",
                            q.id
                        );
                        continue;
                    }
                };
                assert!(report.is_vacuous(), "{engine}, {set}, query {}", q.id);
                assert_eq!(unused, ["x > 280", turn], "{engine}, {set}, query {}", q.id);
            }
        }
    }
}

fn count(checker: &mut dyn Checker) -> u64 {
    let n = checker.reachable_states().expect("reachable states");
    u64::try_from(&n).expect("fits")
}

#[test]
fn reachable_states_agree() {
    for (set, states) in STATES {
        let net = net(&Params::of(set));
        for (engine, mut checker) in engines(&net) {
            assert_eq!(count(checker.as_mut()), states, "{engine}, {set}");
        }
    }
}

/// The plain-interleaving variant is about a thousand times larger
/// (`docs/line-tracer-model.md` §3); the explicit engine takes a few seconds in
/// release.
#[test]
fn reachable_states_agree_interleaved() {
    let net = net(&Params {
        interleave: true,
        ..Params::default()
    });
    for (engine, mut checker) in engines(&net) {
        assert_eq!(count(checker.as_mut()), STATES_INTERLEAVED, "{engine}");
    }
}

/// The sets are what `docs/line-tracer-model.md` names, and `Params::set` finds
/// them back.
#[test]
fn parameter_sets() {
    assert_eq!(Params::default().set(), Some(ParamSet::Base));
    assert_eq!(Params::of(ParamSet::L170).left_sensor.distance, 170);
    assert_eq!(Params::of(ParamSet::L170).right_sensor.distance, 170);
    assert_eq!(Params::of(ParamSet::Ds4).ds, 4);
    for set in ParamSet::ALL {
        assert_eq!(Params::of(set).set(), Some(set));
    }
    let interleaved = Params {
        interleave: true,
        ..Params::default()
    };
    assert_eq!(interleaved.set(), None);
}

/// A start pose outside the variables' ranges is a model error, not a panic.
#[test]
fn bad_parameters_are_model_errors() {
    let p = Params {
        x0: 5000,
        ..Params::default()
    };
    let e = line_tracer(&p).expect_err("x0 = 5000 is outside -1000..=1100");
    assert!(e.to_string().contains('x'), "{e}");
}

/// Why `9'` and `10'` fail: on every run the robot eventually drives
/// straight for ever, at a fixed lateral offset and heading, with both
/// sensors on white.
#[test]
fn the_robot_settles_and_stops_turning() {
    for (set, settled) in [
        (ParamSet::Base, "A<> A[] (y == -27 && theta == 4)"),
        (ParamSet::Base, "A<> A[] (sl == 0 && sr == 0 && wl == wr)"),
        (ParamSet::L170, "A<> A[] (sl == 0 && sr == 0 && wl == wr)"),
        (ParamSet::Ds4, "A<> A[] (sl == 0 && sr == 0 && wl == wr)"),
    ] {
        let net = net(&Params::of(set));
        for (engine, mut checker) in engines(&net) {
            let v = checker.check(settled).expect("checks");
            assert!(v.holds, "{engine}, {set}: `{settled}`");
        }
    }
}

/// Query 8 over the sensor delay by synthesis, at the paper's other values
/// (da = 1, both sensors at 180): it holds exactly for ds ≤ 2
/// (`docs/line-tracer-model.md` §5, K10), on both engines (the symbolic one
/// in one run over ds ∈ 1..=4, the explicit one a sweep; ds up to 6 takes
/// the symbolic checker too long for CI, the example's `--synthesize`
/// covers it).
#[test]
fn synthesis_finds_the_ds_threshold_of_query_8() {
    use clocksmith::model::Valuation;
    use clocksmith::models::line_tracer::{line_tracer_parametric, ParameterGrid};
    let grid = ParameterGrid {
        ds: (1, 4),
        da: (1, 1),
        k: (18, 18),
        step: 10,
    };
    let net = line_tracer_parametric(&Params::default(), &grid).unwrap();
    assert_eq!(net.parameters().len(), 1);
    let q8 = queries().into_iter().find(|q| q.id == "8").unwrap().text;
    let mut results = Vec::new();
    for (engine, mut checker) in engines(&net) {
        let s = checker.synthesize(&q8).unwrap();
        assert_eq!(
            s.valuations(),
            &[Valuation(vec![1]), Valuation(vec![2])],
            "{engine}: {s}"
        );
        results.push((s.valuations().to_vec(), s.faulty().to_vec()));
    }
    assert_eq!(results[0], results[1]);
    assert!(results[0].1.is_empty(), "no model error for ds <= 4");
    // Each valuation is the fixed model of that ds.
    for ds in 1..=4 {
        let fixed = line_tracer(&Params {
            ds,
            ..Params::default()
        })
        .unwrap();
        let v = ExplicitChecker::new(&fixed).unwrap().check(&q8).unwrap();
        assert_eq!(v.holds, ds <= 2, "ds = {ds}");
    }
}

/// The value queries give what queries 7 and 8 only bound, the same on
/// both engines: once stable the robot is at y = -27, θ on both sides of 0°.
#[test]
fn value_queries_base() {
    use clocksmith::check::ValueBound::Exact;
    use clocksmith::models::line_tracer::VALUE_QUERIES;
    let net = net(&Params::default());
    let expected = [
        [Some(Exact(-27)), Some(Exact(358))],
        [Some(Exact(-27)), Some(Exact(0))],
    ];
    for (name, mut checker) in engines(&net) {
        for ((id, text), want) in VALUE_QUERIES.iter().zip(&expected) {
            let v = checker.check(text).unwrap();
            let got: Vec<_> = v.values.iter().map(|x| x.bound).collect();
            assert_eq!(got, want, "{name}: {id}");
            for x in &v.values {
                let Some(Exact(n)) = x.bound else {
                    panic!("{name}: {id}: {x}")
                };
                let var = net.var_named(&x.expr).expect("a variable");
                let w = x.witness.as_ref().expect("a witness");
                assert_eq!(
                    w.last().vars[var.index()],
                    n,
                    "{name}: {id}: the witness ends at {x}"
                );
            }
        }
    }
}
