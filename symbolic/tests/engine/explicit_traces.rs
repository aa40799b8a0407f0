//! The traces the explicit checker attaches to verdicts: which operator
//! gets which kind, that they are shortest, and how they read.

use crate::common::{self, check, trace_of};
use clocksmith_symbolic::check::TraceKind;
use clocksmith_symbolic::ctl::Formula;
use clocksmith_symbolic::model::{ChannelKind, Network, NetworkBuilder};
use clocksmith_symbolic::semantics::{Semantics, Transition};

/// `P: A -{n = 1}-> B -{n = 2}-> C`, no clocks (so every state may tick
/// and the tick leads back to the same state).
fn line() -> Network {
    let mut b = NetworkBuilder::new();
    b.int("n", 0, 2, 0);
    let p = b.automaton("P");
    p.location("A").initial();
    p.location("B");
    p.location("C");
    p.edge("A", "B").update("n = 1");
    p.edge("B", "C").update("n = 2");
    b.build().unwrap()
}

fn kind_and_len(net: &Network, q: &str) -> (bool, TraceKind, usize, Option<usize>) {
    let v = check(net, q);
    let (k, t) = trace_of(&v);
    (v.holds, k, t.steps.len(), t.loop_start)
}

#[test]
fn each_operator_gets_its_kind_of_trace() {
    use TraceKind::{Counterexample, Witness};
    let net = line();
    assert_eq!(kind_and_len(&net, "E<> P.C"), (true, Witness, 2, None));
    assert_eq!(
        kind_and_len(&net, "A[] n < 2"),
        (false, Counterexample, 2, None)
    );
    assert_eq!(kind_and_len(&net, "EX P.B"), (true, Witness, 1, None));
    assert_eq!(
        kind_and_len(&net, "AX P.A"),
        (false, Counterexample, 1, None)
    );
    assert_eq!(
        kind_and_len(&net, "E[n < 2 U P.C]"),
        (true, Witness, 2, None)
    );
    // A[p U q] fails by reaching ¬p ∧ ¬q first ...
    assert_eq!(
        kind_and_len(&net, "A[P.A U P.C]"),
        (false, Counterexample, 1, None)
    );
    // ... or by never reaching q: A may tick forever.
    assert_eq!(
        kind_and_len(&net, "A[(P.A or P.B) U P.C]"),
        (false, Counterexample, 1, Some(0))
    );
    assert_eq!(
        kind_and_len(&net, "A<> P.C"),
        (false, Counterexample, 1, Some(0))
    );
    assert_eq!(
        kind_and_len(&net, "E[] not P.C"),
        (true, Witness, 1, Some(0))
    );
    // Leads-to: a path to a `p` state, then a lasso avoiding `q` (B ticks).
    assert_eq!(
        kind_and_len(&net, "P.B --> P.C"),
        (false, Counterexample, 2, Some(1))
    );
    // Negation flips the kind of its operand's trace.
    assert_eq!(
        kind_and_len(&net, "not E<> P.C"),
        (false, Counterexample, 2, None)
    );
    assert_eq!(
        kind_and_len(&net, "not A[] n < 2"),
        (true, Witness, 2, None)
    );
    // Nested: the witness of E<> ends where its operand holds.
    let v = check(&net, "E<> A[] P.C");
    assert!(v.holds);
    assert_eq!(trace_of(&v).1.last().vars, vec![2]);
    // Queries without a path have no trace.
    assert!(check(&net, "A[] n <= 2").trace.is_none());
    assert!(check(&net, "E<> P.A and P.C").trace.is_none());
    assert!(check(&net, "(E<> P.B) and (E<> P.C)").trace.is_none());
}

#[test]
fn a_trace_reads_as_a_table() {
    let net = line();
    let v = check(&net, "E<> P.C");
    let shown = trace_of(&v).1.display(&net).to_string();
    assert_eq!(
        shown,
        "step   transition  changes\n\
        \x20  0   (initial)   P at A; n = 0\n\
        \x20  1   P: A -> B   n: 0 -> 1\n\
        \x20  2   P: B -> C   n: 1 -> 2\n"
    );
    let v = check(&net, "P.B --> P.C");
    let shown = trace_of(&v).1.display(&net).to_string();
    assert_eq!(
        shown,
        "step   transition  changes\n\
        \x20  0   (initial)   P at A; n = 0\n\
        \x20  1*  P: A -> B   n: 0 -> 1\n\
        \x20  2   delay 1     -\n\
        (lasso: the state after step 2 is state 1, marked *; steps 2..=2 repeat forever)\n"
    );
}

#[test]
fn transitions_show_channels_selects_and_time_locks() {
    let mut b = NetworkBuilder::new();
    b.channel("c", ChannelKind::BINARY);
    b.int("v", 0, 3, 0);
    let s = b.automaton("S");
    s.clock("x");
    s.location("A").initial().invariant("x <= 0");
    s.location("B");
    s.edge("A", "B")
        .select("i", 1, 3)
        .guard("i != 2")
        .sync("c!")
        .update("v = i");
    let r = b.automaton("R");
    r.location("W").initial();
    r.location("G");
    r.edge("W", "G").sync("c?");
    let net = b.build().unwrap();
    let sem = Semantics::new(&net);
    let succ = sem.successors(&sem.initial()).unwrap();
    let shown: Vec<String> = succ
        .iter()
        .map(|(t, _)| t.display(&net).to_string())
        .collect();
    assert_eq!(
        shown,
        [
            "S: A -> B [i = 1] via c! | R: W -> G via c?",
            "S: A -> B [i = 3] via c! | R: W -> G via c?"
        ]
    );
    assert_eq!(Transition::Tick.display(&net).to_string(), "tick");
    assert!(Transition::Stutter
        .display(&net)
        .to_string()
        .contains("time-lock"));
    assert_eq!(
        sem.initial().display(&net).to_string(),
        "S at A, R at W; v = 0; S.x = 0"
    );
}

#[test]
fn formulas_display_with_the_networks_names() {
    let net = common::fischer(2, 2, false);
    let f = Formula::parse(&net, "A[] not (P(1).cs and P(2).cs)").unwrap();
    assert_eq!(f.display(&net).to_string(), "A[] (!(P(1).cs && P(2).cs))");
    let f = Formula::parse(&net, "E<> (id == 1 && P(1).x > 2 - 1) --> P(2).wait").unwrap();
    assert_eq!(
        f.display(&net).to_string(),
        "(E<> (id == 1 && P(1).x > 1)) --> (P(2).wait)"
    );
}
