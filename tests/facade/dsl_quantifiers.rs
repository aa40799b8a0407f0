//! UPPAAL's quantifiers `forall (i : int[lo, hi]) e`, `exists` and `sum` in
//! `network!`: guards, invariants, updates and function bodies build what
//! the builder builds from the same text, and both engines answer queries
//! over models that use them (queries may quantify too).

use clocksmith::model::{FunctionSpec, NetworkBuilder, Type};
use clocksmith::prelude::*;

/// Three flags set one by one, in any order, by `A`; `n` counts them.
fn flags() -> Network {
    let ok = 1;
    network! {
        const N: i32 = 3;
        var a: [0..=1; N] = [0; N];
        var n: 0..=3 = 0;
        var all: bool = false;

        fn count() -> i32 { sum (i : int[0, N - 1]) a[i] }
        fn done() -> bool { forall (i : 0..N) a[i] == 1 }

        automaton A {
            clock x;
            init location Set { invariant: x <= 5 + sum (i : int[0, N - 1]) a[i] }
            location Done;
            edge Set -> Set {
                select: k in 0..N,
                guard: a[k] == 0 && !forall (i : int[0, N - 1]) a[i] == 1,
                update: { a[k] = 1; n = sum (j : int[0, N - 1]) a[j]; x = 0; },
            }
            edge Set -> Done {
                guard: forall (i : int[0, 2]) a[i] == { ok } && x >= 1,
                update: {
                    if forall (i : int[0, N - 1]) a[i] == 1 { all = done(); }
                    let m = sum (i : int[0, N - 1]) (a[i] == 1);
                    n = count() + m - 3;
                },
            }
        }
    }
    .unwrap()
}

#[test]
fn quantifiers_build_what_the_text_syntax_builds() {
    let mut b = NetworkBuilder::new();
    b.constant("N", 3)
        .int_array("a", 0, 1, "N", [0])
        .int("n", 0, 3, 0)
        .boolean("all", false);
    b.function(
        FunctionSpec::new("count")
            .returns(Type::Int)
            .body("return sum (i : int[0, N - 1]) a[i];"),
    );
    b.function(
        FunctionSpec::new("done")
            .returns(Type::Bool)
            .body("return forall (i : 0..N) a[i] == 1;"),
    );
    let a = b.automaton("A");
    a.clock("x");
    a.location("Set")
        .initial()
        .invariant("x <= 5 + sum (i : int[0, N - 1]) a[i]");
    a.location("Done");
    a.edge("Set", "Set")
        .select("k", 0, "N - 1")
        .guard("a[k] == 0 && !forall (i : int[0, N - 1]) a[i] == 1")
        .update("a[k] = 1; n = sum (j : int[0, N - 1]) a[j]; x = 0;");
    a.edge("Set", "Done")
        .guard("forall (i : int[0, 2]) a[i] == 1 && x >= 1")
        .update(
            "if (forall (i : int[0, N - 1]) a[i] == 1) { all = done(); } \
             let m = sum (i : int[0, N - 1]) (a[i] == 1); n = count() + m - 3;",
        );
    assert_eq!(flags(), b.build().unwrap());
}

#[test]
fn both_engines_answer_the_quantified_model() {
    let net = flags();
    let queries = [
        ("E<> A.Done", true),
        ("A[] (A.Done imply all && n == 3)", true),
        ("A[] (sum (i : int[0, 2]) a[i]) == n || A.Done", true),
        ("E<> (A.Set && forall (i : int[0, 2]) a[i] == 1)", true),
        ("A[] (A.Set imply A.x <= 5 + n)", true),
        (
            "E<> (A.Set && n == 2 && exists (i : 0..=2) a[i] == 0 && A.x > 7)",
            false,
        ),
        (
            "E<> (A.Set && n == 2 && exists (i : 0..=2) a[i] == 0 && A.x == 7)",
            true,
        ),
        ("A<> A.Done", true),
        ("E<> (A.Done && A.x > 8)", true),
    ];
    let mut explicit = ExplicitChecker::new(&net).unwrap();
    let mut symbolic = SymbolicChecker::new(&net).unwrap();
    assert_eq!(
        explicit.reachable_states().unwrap(),
        symbolic.reachable_states().unwrap()
    );
    for (q, want) in queries {
        assert_eq!(explicit.check(q).unwrap().holds, want, "explicit: `{q}`");
        assert_eq!(symbolic.check(q).unwrap().holds, want, "symbolic: `{q}`");
    }
    assert_ctl!(net, "E<> forall (i : int[0, 2]) a[i] == 1");
    assert_not_ctl!(net, "E<> (sum (i : int[0, 2]) a[i]) > n && A.Set");
}

#[test]
fn the_bound_variable_hides_other_names_and_may_be_empty() {
    let net = network! {
        var i: 0..=5 = 4;
        var s: 0..=20 = 0;
        var e: bool = true;
        automaton A {
            init location L;
            location M;
            edge L -> M {
                update: {
                    s = sum (i : int[1, 3]) i + sum (k : int[2, 1]) 9;
                    e = (exists (k : int[1, 0]) true) || forall (k : int[1, 0]) false;
                    i = i + sum (j : 0..2) 0;
                },
            }
        }
    }
    .unwrap();
    // sum 1 + 2 + 3 plus the empty sum; `forall` over nothing holds.
    assert_ctl!(net, "A[] (A.M imply s == 6 && e && i == 4)");
    assert_ctl!(net, "E<> A.M");
}
