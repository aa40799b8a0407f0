//! How traces and model errors read: consecutive ticks folded into one
//! delay (in the table and in the named view), the kinds, moves and select
//! values of the view's rows, a model error naming its edge and update with
//! the run to it, and answers read off sets kept from earlier questions.

use crate::common::{check, trace_of};
use clocksmith_symbolic::check::{CheckError, Checker, Options};
use clocksmith_symbolic::explicit::ExplicitChecker;
use clocksmith_symbolic::model::{ChannelKind, Network, NetworkBuilder};
use clocksmith_symbolic::semantics::{Semantics, Trace, Transition};
use clocksmith_symbolic::symbolic::SymbolicChecker;
use clocksmith_symbolic::trace::{StepKind, VarValue};

/// `P` waits until `x >= 3`, then moves to `B` and sets `n = 1`; `Q`
/// receives on `go` with a select `i` once `P` is in `B`.
fn waiting() -> Network {
    let mut b = NetworkBuilder::new();
    b.int("n", 0, 3, 0);
    b.boolean("done", false);
    b.channel("go", ChannelKind::BINARY);
    let p = b.automaton("P");
    p.clock("x");
    p.location("A").initial();
    p.location("B");
    p.location("C");
    p.edge("A", "B").guard("x >= 3").update("n = 1");
    p.edge("B", "C").sync("go!");
    let q = b.automaton("Q");
    q.location("Idle").initial();
    q.location("Run");
    q.edge("Idle", "Run")
        .select("i", 1, 2)
        .guard("i == 2")
        .sync("go?")
        .update("n = i; done = true");
    b.build().unwrap()
}

#[test]
fn ticks_fold_into_one_delay_row() {
    let net = waiting();
    let v = check(&net, "E<> Q.Run");
    let (_, trace) = trace_of(&v);
    // The run is three ticks, then two actions: five steps, three rows after
    // the initial one, numbered by the state they lead to.
    assert_eq!(trace.steps.len(), 5, "{}", trace.display(&net));
    let shown = trace.display(&net).to_string();
    let rows: Vec<String> = shown
        .lines()
        .map(|l| l.split_whitespace().collect::<Vec<_>>().join(" "))
        .collect();
    assert_eq!(
        rows,
        [
            "step transition changes",
            "0 (initial) P at A, Q at Idle; n = 0, done = false; P.x = 0",
            "3 delay 3 P.x: 0 -> 3",
            "4 P: A -> B n: 0 -> 1",
            "5 P: B -> C via go! | Q: Idle -> Run [i = 2] via go? n: 1 -> 2, done: false -> true",
        ],
        "{shown}"
    );
}

#[test]
fn the_view_names_kinds_moves_selects_and_delays() {
    let net = waiting();
    let v = check(&net, "E<> Q.Run");
    let view = v.trace_view().expect("a witness");
    let kinds: Vec<StepKind> = view.states.iter().map(|s| s.kind).collect();
    assert_eq!(
        kinds,
        [
            StepKind::Initial,
            StepKind::Delay,
            StepKind::Action,
            StepKind::Sync
        ]
    );
    let steps: Vec<usize> = view.states.iter().map(|s| s.step).collect();
    assert_eq!(steps, [0, 3, 4, 5]);
    assert_eq!(view.states[1].delay, Some(3));
    assert_eq!(view.states[1].transition.as_deref(), Some("delay 3"));
    assert_eq!(view.states[1].state.clocks, [("P.x".to_string(), 3)]);
    let action = &view.states[2];
    assert_eq!(action.moves.len(), 1);
    assert_eq!(
        (
            action.moves[0].process.as_str(),
            action.moves[0].source.as_str(),
            action.moves[0].target.as_str()
        ),
        ("P", "A", "B")
    );
    assert_eq!(action.channel, None);
    let sync = &view.states[3];
    assert_eq!(sync.channel.as_deref(), Some("go"));
    let moves: Vec<(&str, usize, Option<&str>)> = sync
        .moves
        .iter()
        .map(|m| (m.process.as_str(), m.edge, m.sync.as_deref()))
        .collect();
    assert_eq!(moves, [("P", 1, Some("go!")), ("Q", 0, Some("go?"))]);
    assert_eq!(sync.moves[1].selects, [("i".to_string(), 2)]);
    let last = &sync.state;
    assert_eq!(
        last.locations,
        [
            ("P".to_string(), "C".to_string()),
            ("Q".to_string(), "Run".to_string())
        ]
    );
    assert_eq!(
        last.vars,
        [
            ("n".to_string(), VarValue::Int(2)),
            ("done".to_string(), VarValue::Bool(true))
        ]
    );
    assert_eq!(view.loop_start, None);
}

/// A run of ticks is cut where a lasso's loop starts, so that the state the
/// loop returns to has its row (marked `*`).
#[test]
fn a_delay_is_cut_where_the_loop_starts() {
    let mut b = NetworkBuilder::new();
    let p = b.automaton("P");
    p.location("A").initial();
    let net = b.build().unwrap();
    let sem = Semantics::new(&net);
    let s = sem.initial();
    // Without clocks a tick leads back to the same state.
    assert_eq!(sem.step(&s, &Transition::Tick).unwrap(), Some(s.clone()));
    let trace = Trace {
        initial: s.clone(),
        steps: vec![(Transition::Tick, s.clone()); 4],
        loop_start: Some(2),
    };
    let view = trace.view(&net);
    let rows: Vec<(usize, Option<u64>)> = view.states.iter().map(|r| (r.step, r.delay)).collect();
    assert_eq!(rows, [(0, None), (2, Some(2)), (4, Some(2))]);
    assert_eq!(view.loop_start, Some(1));
    assert_eq!(
        trace.display(&net).to_string(),
        "step   transition  changes\n\
        \x20  0   (initial)   P at A\n\
        \x20  2*  delay 2     -\n\
        \x20  4   delay 2     -\n\
        (lasso: the state after step 4 is state 2, marked *; steps 3..=4 repeat forever)\n"
    );
}

/// `P` counts `n` up on a self-loop past its range `0..=1`.
fn overflowing() -> Network {
    let mut b = NetworkBuilder::new();
    b.int("n", 0, 1, 0);
    let p = b.automaton("P");
    p.location("A").initial();
    p.edge("A", "A").update("n = n + 1");
    b.build().unwrap()
}

#[test]
fn a_model_error_names_its_edge_and_update_and_shows_the_run() {
    let net = overflowing();
    let explicit = ExplicitChecker::new(&net).unwrap().check("A[] n >= 0");
    let symbolic = SymbolicChecker::new(&net).unwrap().check("A[] n >= 0");
    for (engine, r) in [("explicit", explicit), ("symbolic", symbolic)] {
        let Err(e @ CheckError::Fault(_)) = r else {
            panic!("{engine}: expected a model error, got {r:?}");
        };
        let text = e.to_string();
        for part in [
            "model error: value 2 assigned to `n` is outside its range 0..=1",
            "at the transition `P: A -> A`, update of P: `n = n + 1;`",
            "in the state reached after 1 step(s):",
            "step   transition  changes",
            "1   P: A -> A   n: 0 -> 1",
        ] {
            assert!(text.contains(part), "{engine}: no `{part}` in\n{text}");
        }
    }
}

#[test]
fn a_guard_fault_names_the_guard() {
    let mut b = NetworkBuilder::new();
    b.int("d", 0, 1, 0);
    let p = b.automaton("P");
    p.location("A").initial();
    p.location("B");
    p.edge("A", "B").select("k", 0, 1).guard("10 / (d + k) > 3");
    let net = b.build().unwrap();
    let r = ExplicitChecker::new(&net).unwrap().check("E<> P.B");
    let text = r.expect_err("division by zero").to_string();
    assert!(text.contains("division by zero"), "{text}");
    assert!(
        text.contains("the guard of edge `P: A -> B [k = 0]`: `10 / (d + k) > 3`"),
        "{text}"
    );
}

#[test]
fn an_answer_from_kept_sets_says_so() {
    let net = waiting();
    // Full fixpoints keep their sets; goal-directed searches keep layers.
    let full = Options::new().goal_directed(false);
    let mut c = SymbolicChecker::with_options(&net, full, Default::default()).unwrap();
    let first = c.check("A[] n <= 3").unwrap();
    assert!(
        !first.stats.cached,
        "the first question computes the reachable set"
    );
    assert!(first.stats.iterations > 0);
    let again = c.check("A[] n <= 3").unwrap();
    assert!(again.stats.cached, "{:?}", again.stats);
    let shown = again.to_string();
    assert!(
        shown.contains("answered from sets kept from earlier questions"),
        "{shown}"
    );
    assert!(!shown.contains("iterations"), "{shown}");
    assert!(!first.to_string().contains("answered from sets kept"));
}
