//! Differential testing of parameter synthesis: on random networks with one
//! or two network parameters, the symbolic checker's synthesis (with the
//! split of the valuations it chooses, and with each split forced) must
//! list exactly the valuations and the model errors
//! the explicit sweep (one explicit check per valuation, the oracle) finds,
//! and for valuations outside the set both engines must give the same
//! verdict and state count, with a counterexample that is a run of that
//! valuation. The general differential harness also runs on these
//! parametric networks, which checks what `check` and the counts mean with
//! parameters (every valuation; sums over valuations).
//!
//! `CLOCKSMITH_CASES=N` and `CLOCKSMITH_SEED=S` work as in `../differential.rs`.

use clocksmith_symbolic::check::{CheckError, Checker, Options, Synthesis};
use clocksmith_symbolic::ctl::Formula;
use clocksmith_symbolic::explicit::ExplicitChecker;
use clocksmith_symbolic::model::Network;
use clocksmith_symbolic::symbolic::{SymbolicChecker, SymbolicOptions, SynthesisSplit};
use clocksmith_symbolic::testing::{
    cases_from_env, check_trace, first_seed_from_env, gen_case, query_text, run_campaign, Engine,
    GenConfig,
};

/// Default number of cases per test.
const CASES: u64 = 300;

fn symbolic(net: &Network) -> Result<SymbolicChecker, CheckError> {
    SymbolicChecker::with_options(
        net,
        Options::new(),
        SymbolicOptions::new().cache_capacity(1 << 10),
    )
}

/// A symbolic checker whose syntheses split the valuations by `split`.
fn symbolic_split(net: &Network, split: SynthesisSplit) -> Result<SymbolicChecker, CheckError> {
    SymbolicChecker::with_options(
        net,
        Options::new(),
        SymbolicOptions::new()
            .cache_capacity(1 << 10)
            .synthesis(split),
    )
}

/// The kind of an error, for comparing engines that both fail.
fn kind(e: &CheckError) -> &'static str {
    match e {
        CheckError::Fault(_) => "model error",
        CheckError::Query(_) => "query",
        CheckError::Limit { .. } => "limit",
        _ => "other",
    }
}

#[test]
fn symbolic_synthesis_equals_the_explicit_sweep() {
    let (first, cases) = (first_seed_from_env(), cases_from_env(CASES));
    let config = GenConfig::with_parameters();
    let (mut parametric, mut compared, mut split, mut faulty) = (0, 0, 0, 0);
    for seed in first..first + cases {
        let case = gen_case(seed, &config);
        let net = case
            .net
            .build()
            .unwrap_or_else(|e| panic!("seed {seed}: {e}\n{case}"));
        parametric += !net.parameters().is_empty() as u32;
        let mut sym = symbolic(&net).unwrap();
        let mut exp = ExplicitChecker::new(&net).unwrap();
        for q in &case.queries {
            let text = query_text(q);
            let f = Formula::resolve(&net, q).unwrap();
            let here = || format!("seed {seed}, query `{text}`\n{case}");
            let (s, e): (Result<Synthesis, _>, Result<Synthesis, _>) = (
                sym.synthesize_formula(&text, &f),
                exp.synthesize_formula(&text, &f),
            );
            let (s, e) = match (s, e) {
                (Ok(s), Ok(e)) => (s, e),
                (Err(a), Err(b)) if kind(&a) == kind(&b) => continue,
                (s, e) => panic!("{}: symbolic {s:?}, explicit {e:?}", here()),
            };
            compared += 1;
            assert_eq!(s.valuations(), e.valuations(), "{}", here());
            assert_eq!(s.faulty(), e.faulty(), "{}", here());
            // A faulty valuation: the same model error, as close, on both.
            if let Some(v) = s.faulty().first() {
                let depth = |c: &mut dyn Checker| match c.check_valuation_formula(&text, &f, v) {
                    Err(CheckError::Fault(r)) => r.trace.steps.len(),
                    other => panic!("{}: {other:?}", here()),
                };
                assert_eq!(depth(&mut sym), depth(&mut exp), "{}", here());
            }
            assert_eq!(s.total(), e.total(), "{}", here());
            split += (s.count() > 0 && (s.count() as u128) < s.total()) as u32;
            faulty += (!s.faulty().is_empty() && s.faulty().len() as u128 != s.total()) as u32;
            // The first valuation outside the set: same verdict and count
            // on both engines, and a counterexample run of that valuation.
            let Some(v) = s
                .failing()
                .into_iter()
                .find(|v| s.faulty().binary_search(v).is_err())
            else {
                continue;
            };
            let a = s.counterexample(&mut sym, &v).unwrap().unwrap();
            let b = e.counterexample(&mut exp, &v).unwrap().unwrap();
            assert!(!a.holds && !b.holds, "{}", here());
            assert_eq!(a.reachable_states, b.reachable_states, "{}", here());
            if let Some((_, trace)) = &a.trace {
                let caps = [sym.caps().to_vec(), exp.caps().to_vec()];
                check_trace(&net, trace, &caps, true)
                    .unwrap_or_else(|err| panic!("{}: symbolic counterexample: {err}", here()));
                for (p, x) in net.parameters().iter().zip(&v.0) {
                    assert_eq!(trace.initial.vars[p.var.index()], *x, "{}", here());
                }
            }
        }
    }
    eprintln!(
        "{cases} cases, {parametric} with parameters, {compared} syntheses compared, \
         {split} with valuations on both sides, {faulty} with some valuations faulty"
    );
    // The generator must actually exercise parameters.
    assert!(cases < 50 || parametric as u64 * 2 > cases);
    assert!(cases < 50 || split > 0);
}

#[test]
fn engines_agree_on_parametric_networks() {
    let engines = [
        Engine::new("explicit", |net| Ok(Box::new(ExplicitChecker::new(net)?))),
        Engine::new("symbolic", |net| Ok(Box::new(symbolic(net)?))),
    ];
    let (first, cases) = (first_seed_from_env(), cases_from_env(CASES));
    match run_campaign(first, cases, &GenConfig::with_parameters(), &engines) {
        Ok(stats) => eprintln!("parametric: {stats}"),
        Err(failure) => panic!("{failure}"),
    }
}

#[test]
fn every_split_gives_the_answers_of_the_sweep() {
    let (first, cases) = (first_seed_from_env(), cases_from_env(CASES / 3));
    let config = GenConfig::with_parameters();
    let splits = [
        SynthesisSplit::Whole,
        SynthesisSplit::Boxes { fixed: 1 },
        SynthesisSplit::PerValuation,
    ];
    let mut compared = [0u32; 3];
    for seed in first..first + cases {
        let case = gen_case(seed, &config);
        let net = case
            .net
            .build()
            .unwrap_or_else(|e| panic!("seed {seed}: {e}\n{case}"));
        let mut exp = ExplicitChecker::new(&net).unwrap();
        let mut sym: Vec<SymbolicChecker> = splits
            .iter()
            .map(|&s| symbolic_split(&net, s).unwrap())
            .collect();
        for q in &case.queries {
            let text = query_text(q);
            let f = Formula::resolve(&net, q).unwrap();
            let e = exp.synthesize_formula(&text, &f);
            for (i, (c, split)) in sym.iter_mut().zip(&splits).enumerate() {
                let here = || format!("seed {seed}, query `{text}`, {split:?}\n{case}");
                match (c.synthesize_formula(&text, &f), &e) {
                    (Ok(s), Ok(e)) => {
                        compared[i] += 1;
                        assert_eq!(s.valuations(), e.valuations(), "{}", here());
                        assert_eq!(s.faulty(), e.faulty(), "{}", here());
                    }
                    (Err(a), Err(b)) if kind(&a) == kind(b) => {}
                    (s, e) => panic!("{}: symbolic {s:?}, explicit {e:?}", here()),
                }
            }
        }
    }
    eprintln!("{cases} cases, syntheses compared per split {splits:?}: {compared:?}");
    assert!(cases < 30 || compared.iter().all(|&n| n > 0));
}
