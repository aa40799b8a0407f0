use proptest::prelude::*;

use super::ast::{AssignOp, BinOp, Expr, Path, ProcRef, QuantRange, Quantifier, Query, Stmt, UnOp};
use super::*;

// ------------------------------------------------------------------ helpers

fn n(name: &str) -> Expr {
    Expr::name(name)
}

fn int(v: i64) -> Expr {
    Expr::Int(v)
}

fn qualified(process: &str, args: &[i64], name: &str) -> Expr {
    Expr::Name(Path {
        process: Some(ProcRef {
            name: process.into(),
            args: args.iter().copied().map(Expr::Int).collect(),
        }),
        name: name.into(),
    })
}

fn bin(op: BinOp, a: Expr, b: Expr) -> Expr {
    a.binary(op, b)
}

fn not(e: Expr) -> Expr {
    Expr::Unary(UnOp::Not, Box::new(e))
}

fn neg(e: Expr) -> Expr {
    Expr::Unary(UnOp::Neg, Box::new(e))
}

fn cond(c: Expr, a: Expr, b: Expr) -> Expr {
    Expr::Cond(Box::new(c), Box::new(a), Box::new(b))
}

fn quant(quantifier: Quantifier, var: &str, range: QuantRange, body: Expr) -> Expr {
    Expr::Quantified {
        quantifier,
        var: var.into(),
        range,
        body: Box::new(body),
    }
}

fn bounds(lo: Expr, hi: Expr) -> QuantRange {
    QuantRange::Bounds(Box::new(lo), Box::new(hi))
}

fn call(f: &str, args: Vec<Expr>) -> Expr {
    Expr::Call(f.into(), args)
}

fn atom(e: Expr) -> Query {
    Query::Atom(e)
}

fn b(q: Query) -> Box<Query> {
    Box::new(q)
}

fn assign(target: Expr, value: Expr) -> Stmt {
    Stmt::Assign {
        target,
        op: AssignOp::Set,
        value,
    }
}

#[track_caller]
fn expr(text: &str) -> Expr {
    parse_expr(text).unwrap_or_else(|e| panic!("{text:?} should parse:\n{e}"))
}

#[track_caller]
fn query(text: &str) -> Query {
    parse_query(text).unwrap_or_else(|e| panic!("{text:?} should parse:\n{e}"))
}

#[track_caller]
fn stmts(text: &str) -> Vec<Stmt> {
    parse_stmts(text).unwrap_or_else(|e| panic!("{text:?} should parse:\n{e}"))
}

#[track_caller]
fn expr_err(text: &str) -> SyntaxError {
    match parse_expr(text) {
        Ok(e) => panic!("{text:?} should not parse, got {e:?}"),
        Err(e) => e,
    }
}

#[track_caller]
fn query_err(text: &str) -> SyntaxError {
    match parse_query(text) {
        Ok(q) => panic!("{text:?} should not parse, got {q:?}"),
        Err(e) => e,
    }
}

#[track_caller]
fn stmts_err(text: &str) -> SyntaxError {
    match parse_stmts(text) {
        Ok(s) => panic!("{text:?} should not parse, got {s:?}"),
        Err(e) => e,
    }
}

// -------------------------------------------------------------- expressions

#[test]
fn literals_and_names() {
    assert_eq!(expr("42"), int(42));
    assert_eq!(expr("true"), Expr::Bool(true));
    assert_eq!(expr("false"), Expr::Bool(false));
    assert_eq!(expr("x"), n("x"));
    assert_eq!(expr("_tmp2"), n("_tmp2"));
    assert_eq!(expr("truex"), n("truex"));
    assert_eq!(expr("int"), n("int"));
    assert_eq!(expr("C.unwanted"), qualified("C", &[], "unwanted"));
    assert_eq!(expr("P(1).x"), qualified("P", &[1], "x"));
    assert_eq!(expr("P(1, 2).Cs"), qualified("P", &[1, 2], "Cs"));
    assert_eq!(expr("P(-1, 2).Cs"), qualified("P", &[-1, 2], "Cs"));
    // After the dot a keyword is a name: a location may be called `A`.
    assert_eq!(expr("C.A"), qualified("C", &[], "A"));
    assert_eq!(expr("C.not"), qualified("C", &[], "not"));
}

#[test]
fn negative_literals_fold() {
    assert_eq!(expr("-3"), int(-3));
    assert_eq!(expr("- 3"), int(-3));
    assert_eq!(expr("-(3)"), neg(int(3)));
    assert_eq!(expr("--3"), neg(int(-3)));
    assert_eq!(expr("-x"), neg(n("x")));
    assert_eq!(expr("-9223372036854775808"), int(i64::MIN));
    assert_eq!(expr("9223372036854775807"), int(i64::MAX));
    // The literal is indexed before it is negated.
    assert_eq!(expr("-3[1]"), neg(int(3).index(int(1))));
    assert_eq!(expr("(-3)[1]"), int(-3).index(int(1)));
    assert_eq!(expr("2 - -3"), bin(BinOp::Sub, int(2), int(-3)));
    assert_eq!(expr("-3 * x"), bin(BinOp::Mul, int(-3), n("x")));
    assert_eq!(int(-3).to_string(), "-3");
    assert_eq!(neg(int(3)).to_string(), "-(3)");
    assert_eq!(neg(int(-3)).to_string(), "- -3");
    assert_eq!(neg(neg(n("x"))).to_string(), "- -x");
    assert_eq!(int(-3).index(int(1)).to_string(), "(-3)[1]");
}

#[test]
fn indexing_and_calls() {
    assert_eq!(expr("a[i]"), n("a").index(n("i")));
    assert_eq!(
        expr("a[i][j + 1]"),
        n("a").index(n("i")).index(bin(BinOp::Add, n("j"), int(1)))
    );
    assert_eq!(expr("P(1).a[e]"), qualified("P", &[1], "a").index(n("e")));
    assert_eq!(expr("f()"), call("f", vec![]));
    assert_eq!(expr("min(a, b)"), call("min", vec![n("a"), n("b")]));
    assert_eq!(expr("abs(-x)"), call("abs", vec![neg(n("x"))]));
    assert_eq!(
        expr("max(a, f(b))[2]"),
        call("max", vec![n("a"), call("f", vec![n("b")])]).index(int(2))
    );
    assert_eq!(
        expr("SIN100[(d + 90) % 360 / 10]").to_string(),
        "SIN100[(d + 90) % 360 / 10]"
    );
    assert_eq!(expr("-a[i]"), neg(n("a").index(n("i"))));
}

#[test]
fn precedence_and_grouping() {
    let (a, b_, c) = (n("a"), n("b"), n("c"));
    assert_eq!(
        expr("a + b * c"),
        bin(
            BinOp::Add,
            a.clone(),
            bin(BinOp::Mul, b_.clone(), c.clone())
        )
    );
    assert_eq!(
        expr("a - b - c"),
        bin(
            BinOp::Sub,
            bin(BinOp::Sub, a.clone(), b_.clone()),
            c.clone()
        )
    );
    assert_eq!(
        expr("a / b % c"),
        bin(
            BinOp::Rem,
            bin(BinOp::Div, a.clone(), b_.clone()),
            c.clone()
        )
    );
    assert_eq!(
        expr("a + b < c"),
        bin(BinOp::Lt, bin(BinOp::Add, a.clone(), b_.clone()), c.clone())
    );
    assert_eq!(expr("a < b && b < c"), expr("(a < b) && (b < c)"));
    assert_eq!(
        expr("a || b && c"),
        bin(BinOp::Or, a.clone(), bin(BinOp::And, b_.clone(), c.clone()))
    );
    assert_eq!(
        expr("a and b or c"),
        bin(BinOp::Or, bin(BinOp::And, a.clone(), b_.clone()), c.clone())
    );
    assert_eq!(expr("a && b"), expr("a and b"));
    assert_eq!(expr("a || b"), expr("a or b"));
    assert_eq!(expr("a -> b"), expr("a imply b"));
    assert_eq!(
        expr("a imply b imply c"),
        bin(
            BinOp::Imply,
            a.clone(),
            bin(BinOp::Imply, b_.clone(), c.clone())
        )
    );
    assert_eq!(
        expr("a || b imply c"),
        bin(
            BinOp::Imply,
            bin(BinOp::Or, a.clone(), b_.clone()),
            c.clone()
        )
    );
    assert_eq!(expr("c ? a : b"), cond(c.clone(), a.clone(), b_.clone()));
    assert_eq!(
        expr("a ? b : c ? 1 : 2"),
        cond(a.clone(), b_.clone(), cond(c.clone(), int(1), int(2)))
    );
    assert_eq!(
        expr("a ? b ? 1 : 2 : c"),
        cond(a.clone(), cond(b_.clone(), int(1), int(2)), c.clone())
    );
    assert_eq!(
        expr("a || b ? 1 : 2"),
        cond(bin(BinOp::Or, a.clone(), b_.clone()), int(1), int(2))
    );
    assert_eq!(
        expr("a imply b ? 1 : 2"),
        bin(BinOp::Imply, a.clone(), cond(b_.clone(), int(1), int(2)))
    );
    assert_eq!(
        expr("c ? a : b imply c"),
        bin(
            BinOp::Imply,
            cond(c.clone(), a.clone(), b_.clone()),
            c.clone()
        )
    );
    assert_eq!(expr("!a && b"), bin(BinOp::And, not(a.clone()), b_.clone()));
    assert_eq!(expr("-a * b"), bin(BinOp::Mul, neg(a.clone()), b_.clone()));
    assert_eq!(
        expr("a == (b < c)"),
        bin(BinOp::Eq, a.clone(), bin(BinOp::Lt, b_.clone(), c.clone()))
    );
    assert_eq!(expr("(((a)))"), a.clone());
}

#[test]
fn not_binds_like_uppaal() {
    let (x, y) = (n("x"), n("y"));
    // `!` is C's: tighter than arithmetic.
    assert_eq!(expr("!x > 5"), bin(BinOp::Gt, not(x.clone()), int(5)));
    // `not` is UPPAAL's: looser than comparisons, tighter than `and`.
    assert_eq!(expr("not x > 5"), not(bin(BinOp::Gt, x.clone(), int(5))));
    assert_eq!(
        expr("not x and y"),
        bin(BinOp::And, not(x.clone()), y.clone())
    );
    assert_eq!(
        expr("not x == y"),
        not(bin(BinOp::Eq, x.clone(), y.clone()))
    );
    assert_eq!(
        expr("x == not y"),
        bin(BinOp::Eq, x.clone(), not(y.clone()))
    );
    // The same tree prints in each spelling as it re-parses.
    let e = bin(BinOp::Gt, not(x.clone()), int(5));
    assert_eq!(e.to_string(), "!x > 5");
    assert_eq!(atom(e).to_string(), "(not x) > 5");
}

#[test]
fn comments_are_blanks() {
    assert_eq!(
        expr("x /* the x */ + // line\n 1"),
        bin(BinOp::Add, n("x"), int(1))
    );
    assert_eq!(expr("/**/x/***/"), n("x"));
}

#[test]
fn keywords_are_not_names() {
    for kw in [
        "and", "or", "not", "imply", "deadlock", "U", "AG", "AF", "AX", "EG", "EF", "EX", "if",
        "else", "let", "for", "in", "return", "while", "do",
    ] {
        assert!(parse_expr(kw).is_err(), "{kw} parsed as an expression");
        assert!(parse_stmts(&format!("{kw} = 1;")).is_err(), "{kw} assigned");
    }
    // `A` and `E` are path quantifiers only before `[` or `<>`, as in
    // UPPAAL, whose models name variables so.
    for q in ["A", "E"] {
        assert_eq!(expr(q), n(q));
        assert_eq!(expr(&format!("{q} < 2")), bin(BinOp::Lt, n(q), int(2)));
        assert!(
            parse_stmts(&format!("{q} = 1;")).is_ok(),
            "{q} not assigned"
        );
        assert!(parse_query(&format!("{q}<> x")).is_ok());
        assert!(parse_query(&format!("{q} <> x")).is_ok());
        assert!(parse_query(&format!("{q}[] x")).is_ok());
    }
    // Words that merely start with a keyword are names.
    for word in [
        "android", "order", "nothing", "implying", "Ab", "Uz", "AGx", "iff", "inner", "format",
    ] {
        assert_eq!(expr(word), n(word));
    }
}

#[test]
fn expression_display_is_minimal() {
    for text in [
        "a + b * c",
        "(a + b) * c",
        "a - (b - c)",
        "a - b - c",
        "a < b && b < c",
        "(a < b) == c",
        "a ? b : c ? d : e",
        "(a ? b : c) ? d : e",
        "a imply b imply c",
        "(a imply b) imply c",
        "!(a && b)",
        "-(a + b)",
        "f(a, b)[i + 1]",
        "(a + b)[0]",
        "c <= DS && !sl",
    ] {
        assert_eq!(expr(text).to_string(), text);
    }
}

// ------------------------------------------------------------------ queries

#[test]
fn paper_queries() {
    let x = n("x");
    assert_eq!(
        query("E<> (900 < x)"),
        Query::Ef(b(atom(bin(BinOp::Lt, int(900), x.clone()))))
    );
    assert_eq!(
        query("E<> C.turnRight"),
        Query::Ef(b(atom(qualified("C", &[], "turnRight"))))
    );
    assert_eq!(
        query("A[] not C.unwanted"),
        Query::Ag(b(atom(not(qualified("C", &[], "unwanted")))))
    );
    let y_bounded = bin(
        BinOp::And,
        bin(BinOp::Lt, int(-100), n("y")),
        bin(BinOp::Lt, n("y"), int(100)),
    );
    assert_eq!(
        query("A[] ((x > 280) imply (-100 < y && y < 100))"),
        Query::Ag(b(atom(bin(
            BinOp::Imply,
            bin(BinOp::Gt, x.clone(), int(280)),
            y_bounded
        ))))
    );
    let theta = bin(
        BinOp::Or,
        bin(BinOp::Lt, n("theta"), int(10)),
        bin(BinOp::Lt, int(350), n("theta")),
    );
    assert_eq!(
        query("A[] ((x > 280) imply (theta < 10 || 350 < theta))"),
        Query::Ag(b(atom(bin(
            BinOp::Imply,
            bin(BinOp::Gt, x.clone(), int(280)),
            theta
        ))))
    );
    assert_eq!(
        query("E<> ((x > 280) imply C.turnRight)"),
        Query::Ef(b(atom(bin(
            BinOp::Imply,
            bin(BinOp::Gt, x.clone(), int(280)),
            qualified("C", &[], "turnRight")
        ))))
    );
    assert_eq!(
        query("x > 280 --> C.turnLeft"),
        Query::LeadsTo(
            b(atom(bin(BinOp::Gt, x.clone(), int(280)))),
            b(atom(qualified("C", &[], "turnLeft")))
        )
    );
    assert_eq!(
        query("A[] (x > 280 imply E<> C.turnRight)"),
        Query::Ag(b(Query::Imply(
            b(atom(bin(BinOp::Gt, x, int(280)))),
            b(Query::Ef(b(atom(qualified("C", &[], "turnRight")))))
        )))
    );
}

#[test]
fn temporal_operators_in_both_spellings() {
    let p = || b(atom(n("p")));
    assert_eq!(query("A[] p"), Query::Ag(p()));
    assert_eq!(query("AG p"), Query::Ag(p()));
    assert_eq!(query("AG(p)"), Query::Ag(p()));
    assert_eq!(query("E<> p"), Query::Ef(p()));
    assert_eq!(query("EF p"), Query::Ef(p()));
    assert_eq!(query("A<> p"), Query::Af(p()));
    assert_eq!(query("AF(p)"), Query::Af(p()));
    assert_eq!(query("E[] p"), Query::Eg(p()));
    assert_eq!(query("EG p"), Query::Eg(p()));
    assert_eq!(query("AX p"), Query::Ax(p()));
    assert_eq!(query("EX(p)"), Query::Ex(p()));
    assert_eq!(query("A [ ] p"), Query::Ag(p()));
    assert_eq!(query("E <> p"), Query::Ef(p()));
    assert_eq!(query("A[p U q]"), Query::Au(p(), b(atom(n("q")))));
    assert_eq!(query("E[ p U q ]"), Query::Eu(p(), b(atom(n("q")))));
    assert_eq!(query("E<> deadlock"), Query::Ef(b(Query::Deadlock)));
    assert_eq!(query("deadlock"), Query::Deadlock);
    assert_eq!(query("x > 1"), atom(bin(BinOp::Gt, n("x"), int(1))));
}

#[test]
fn temporal_operators_reach_right() {
    let (p, q) = (|| atom(n("p")), || atom(n("q")));
    assert_eq!(
        query("A[] x > 280 imply y < 5"),
        query("A[] (x > 280 imply y < 5)"),
    );
    assert_eq!(
        query("p and AG q or r"),
        Query::And(
            b(p()),
            b(Query::Ag(b(atom(bin(BinOp::Or, n("q"), n("r"))))))
        )
    );
    assert_eq!(query("not AG p"), Query::Not(b(Query::Ag(b(p())))));
    assert_eq!(
        query("(AG p) and q"),
        Query::And(b(Query::Ag(b(p()))), b(q()))
    );
    assert_eq!(
        query("AG (p -> AF q)"),
        Query::Ag(b(Query::Imply(b(p()), b(Query::Af(b(q()))))))
    );
    assert_eq!(
        query("not E[] not p"),
        Query::Not(b(Query::Eg(b(atom(not(n("p")))))))
    );
    assert_eq!(
        query("A[] p --> q"),
        Query::LeadsTo(b(Query::Ag(b(p()))), b(q()))
    );
    assert_eq!(
        query("A[] (p --> q)"),
        Query::Ag(b(Query::LeadsTo(b(p()), b(q()))))
    );
    assert_eq!(
        query("E[EF p U q]"),
        Query::Eu(b(Query::Ef(b(p()))), b(q()))
    );
    assert_eq!(query("EX EX p"), Query::Ex(b(Query::Ex(b(p())))));
    assert_eq!(
        query("E<> p && A[] q || r"),
        Query::Ef(b(Query::And(
            b(p()),
            b(Query::Ag(b(atom(bin(BinOp::Or, n("q"), n("r"))))))
        ))),
    );
}

#[test]
fn propositional_parts_are_single_atoms() {
    assert_eq!(
        query("A[] (x > 1 && y < 2)"),
        Query::Ag(b(atom(bin(
            BinOp::And,
            bin(BinOp::Gt, n("x"), int(1)),
            bin(BinOp::Lt, n("y"), int(2))
        ))))
    );
    assert_eq!(
        query("A[] (deadlock imply C.done)"),
        Query::Ag(b(Query::Imply(
            b(Query::Deadlock),
            b(atom(qualified("C", &[], "done")))
        )))
    );
    assert_eq!(
        query("not deadlock and x == 1"),
        Query::And(
            b(Query::Not(b(Query::Deadlock))),
            b(atom(bin(BinOp::Eq, n("x"), int(1))))
        )
    );
    // And `normalized` turns any hand-built tree into that form.
    let built = Query::And(b(atom(n("a"))), b(Query::Not(b(atom(n("b"))))));
    assert_eq!(built.normalized(), query("a and not b"));
}

#[test]
fn query_display() {
    for text in [
        "A[] not C.unwanted",
        "E<> 900 < x",
        "A[] x > 280 imply -100 < y and y < 100",
        "x > 280 --> C.turnLeft",
        "A[] x > 280 imply E<> C.turnRight",
        "(A[] p) and q",
        "p and (A[] q) or r",
        "p and A[] q or r",
        "not A[] p",
        "not (A[] p) and q",
        "A[p U q]",
        "E[A<> p U q or r]",
        "E<> deadlock",
        "A[] (p --> q)",
        "A[] p --> q",
        "AX EX p",
        "A[] deadlock imply C.done",
        "(x > 1 ? a : b) and E<> c",
        "E<> x > 1 ? a : b",
    ] {
        assert_eq!(query(text).to_string(), text);
    }
    // CTL spellings print in UPPAAL's.
    assert_eq!(query("AG (p -> AF q)").to_string(), "A[] p imply A<> q");
    assert_eq!(query("EG !p || EF q").to_string(), "E[] not p or E<> q");
}

// --------------------------------------------------------------- statements

#[test]
fn paper_update() {
    let update = stmts("x = x + (wl + wr) / 2 * cos100(theta) / 100; if x > 1000 { x = 50; }");
    let speed = bin(BinOp::Div, bin(BinOp::Add, n("wl"), n("wr")), int(2));
    let step = bin(
        BinOp::Div,
        bin(BinOp::Mul, speed, call("cos100", vec![n("theta")])),
        int(100),
    );
    assert_eq!(
        update,
        vec![
            assign(n("x"), bin(BinOp::Add, n("x"), step)),
            Stmt::If {
                cond: bin(BinOp::Gt, n("x"), int(1000)),
                then: vec![assign(n("x"), int(50))],
                otherwise: vec![],
            },
        ]
    );
    assert_eq!(
        display_stmts(&update).to_string(),
        "x = x + (wl + wr) / 2 * cos100(theta) / 100; if x > 1000 { x = 50; }"
    );
}

#[test]
fn c_and_rust_style_if() {
    let x50 = || vec![assign(n("x"), int(50))];
    let gt = || bin(BinOp::Gt, n("x"), int(1000));
    let plain = vec![Stmt::If {
        cond: gt(),
        then: x50(),
        otherwise: vec![],
    }];
    assert_eq!(stmts("if (x > 1000) x = 50;"), plain);
    assert_eq!(stmts("if (x > 1000) x = 50"), plain);
    assert_eq!(stmts("if (x > 1000) { x = 50; }"), plain);
    assert_eq!(stmts("if x > 1000 { x = 50 }"), plain);
    assert_eq!(stmts("if x > 1000 { x = 50; };"), plain);
    let with_else = |otherwise| {
        vec![Stmt::If {
            cond: gt(),
            then: x50(),
            otherwise,
        }]
    };
    assert_eq!(
        stmts("if (x > 1000) x = 50; else x = 0;"),
        with_else(vec![assign(n("x"), int(0))])
    );
    assert_eq!(
        stmts("if x > 1000 { x = 50; } else { x = 0; }"),
        with_else(vec![assign(n("x"), int(0))])
    );
    let chain = stmts("if c { x = 1; } else if d { y = 2; } else { z = 3; }");
    assert_eq!(
        chain,
        vec![Stmt::If {
            cond: n("c"),
            then: vec![assign(n("x"), int(1))],
            otherwise: vec![Stmt::If {
                cond: n("d"),
                then: vec![assign(n("y"), int(2))],
                otherwise: vec![assign(n("z"), int(3))],
            }],
        }]
    );
    assert_eq!(chain, stmts("if (c) x = 1; else if (d) y = 2; else z = 3;"));
    assert_eq!(
        display_stmts(&chain).to_string(),
        "if c { x = 1; } else if d { y = 2; } else { z = 3; }"
    );
    // A dangling `else` belongs to the nearest `if`, as in C.
    assert_eq!(
        stmts("if (a) if (b) x = 1; else y = 2;"),
        vec![Stmt::If {
            cond: n("a"),
            then: vec![Stmt::If {
                cond: n("b"),
                then: vec![assign(n("x"), int(1))],
                otherwise: vec![assign(n("y"), int(2))],
            }],
            otherwise: vec![],
        }]
    );
    // A C-style body is one statement; a comma list counts as one.
    assert_eq!(stmts("if (a) x = 1; y = 2;").len(), 2);
    assert_eq!(stmts("if (a) x = 1, y = 2;").len(), 1);
    // A parenthesised Rust-style condition is not mistaken for the C form.
    assert_eq!(
        stmts("if (a) + b > 0 { x = 1; }"),
        vec![Stmt::If {
            cond: bin(BinOp::Gt, bin(BinOp::Add, n("a"), n("b")), int(0)),
            then: vec![assign(n("x"), int(1))],
            otherwise: vec![],
        }]
    );
}

#[test]
fn assignments() {
    assert_eq!(stmts("x = 1;"), vec![assign(n("x"), int(1))]);
    assert_eq!(stmts("x = 1"), vec![assign(n("x"), int(1))]);
    assert_eq!(stmts(""), vec![]);
    assert_eq!(stmts("  // nothing\n"), vec![]);
    assert_eq!(
        stmts("c = 0, wl = hs"),
        vec![assign(n("c"), int(0)), assign(n("wl"), n("hs"))]
    );
    assert_eq!(stmts("c = 0, wl = hs;"), stmts("c = 0; wl = hs"));
    assert_eq!(
        stmts("a[i] = e;"),
        vec![assign(n("a").index(n("i")), n("e"))]
    );
    assert_eq!(
        stmts("a[i][j] = 0;"),
        vec![assign(n("a").index(n("i")).index(n("j")), int(0))]
    );
    assert_eq!(
        stmts("P(1).x = 0;"),
        vec![assign(qualified("P", &[1], "x"), int(0))]
    );
    for (text, op) in [
        ("x += 2", AssignOp::Add),
        ("x -= 2", AssignOp::Sub),
        ("x *= 2", AssignOp::Mul),
        ("x /= 2", AssignOp::Div),
        ("x %= 2", AssignOp::Rem),
    ] {
        assert_eq!(
            stmts(text),
            vec![Stmt::Assign {
                target: n("x"),
                op,
                value: int(2)
            }]
        );
        assert_eq!(stmts(text)[0].to_string(), format!("{text};"));
    }
    assert_eq!(
        stmts("x++"),
        vec![Stmt::Assign {
            target: n("x"),
            op: AssignOp::Add,
            value: int(1)
        }]
    );
    assert_eq!(
        stmts("x--;"),
        vec![Stmt::Assign {
            target: n("x"),
            op: AssignOp::Sub,
            value: int(1)
        }]
    );
    // Names that start like a type or keyword.
    assert_eq!(stmts("int = 1; int[2] = 3; iffy = 4;").len(), 3);
}

#[test]
fn calls_locals_loops_returns() {
    assert_eq!(
        stmts("f(a, 1);"),
        vec![Stmt::Call("f".into(), vec![n("a"), int(1)])]
    );
    assert_eq!(stmts("reset()"), vec![Stmt::Call("reset".into(), vec![])]);
    let t3 = Stmt::Let {
        name: "t".into(),
        value: int(3),
    };
    assert_eq!(stmts("let t = 3;"), vec![t3.clone()]);
    assert_eq!(stmts("int t = 3;"), vec![t3.clone()]);
    assert_eq!(stmts("int[0, 5] t = 3;"), vec![t3.clone()]);
    assert_eq!(stmts("bool t = 3;"), vec![t3]);
    assert_eq!(
        stmts("return x + 1;"),
        vec![Stmt::Return(Some(bin(BinOp::Add, n("x"), int(1))))]
    );
    assert_eq!(stmts("return;"), vec![Stmt::Return(None)]);
    assert_eq!(stmts("return"), vec![Stmt::Return(None)]);
    let body = || vec![assign(n("a").index(n("i")), int(0))];
    let lp = |hi| {
        vec![Stmt::For {
            name: "i".into(),
            lo: int(0),
            hi,
            body: body(),
        }]
    };
    assert_eq!(stmts("for i in 0..=9 { a[i] = 0; }"), lp(int(9)));
    assert_eq!(stmts("for i in 0..10 { a[i] = 0; }"), lp(int(9)));
    assert_eq!(stmts("for (i : int[0, 9]) { a[i] = 0; }"), lp(int(9)));
    assert_eq!(stmts("for (i : int[0, 9]) a[i] = 0;"), lp(int(9)));
    assert_eq!(
        stmts("for i in 0..N { a[i] = 0 }"),
        lp(bin(BinOp::Sub, n("N"), int(1)))
    );
    assert_eq!(
        stmts("for i in 0..=9 { a[i] = 0; }")[0].to_string(),
        "for i in 0..=9 { a[i] = 0; }"
    );
    let f = stmts("let s = 0; for (k : int[1, N]) s += k; return s;");
    assert_eq!(
        display_stmts(&f).to_string(),
        "let s = 0; for k in 1..=N { s += k; } return s;"
    );
}

#[test]
fn bitwise_operators_have_cs_precedence() {
    let (a, b, c, d) = (n("a"), n("b"), n("c"), n("d"));
    let un = |e: Expr| Expr::Unary(UnOp::BitNot, Box::new(e));
    // `|` < `^` < `&` < comparisons < shifts < `+`.
    assert_eq!(
        expr("a | b ^ c & d"),
        bin(
            BinOp::BitOr,
            a.clone(),
            bin(
                BinOp::BitXor,
                b.clone(),
                bin(BinOp::BitAnd, c.clone(), d.clone())
            )
        )
    );
    assert_eq!(
        expr("a & b == c"),
        bin(
            BinOp::BitAnd,
            a.clone(),
            bin(BinOp::Eq, b.clone(), c.clone())
        )
    );
    assert_eq!(
        expr("a << b + c < d"),
        bin(
            BinOp::Lt,
            bin(BinOp::Shl, a.clone(), bin(BinOp::Add, b.clone(), c.clone())),
            d.clone()
        )
    );
    assert_eq!(
        expr("a >> b >> c"),
        bin(BinOp::Shr, bin(BinOp::Shr, a.clone(), b.clone()), c.clone())
    );
    assert_eq!(
        expr("a | b && c ^ d"),
        bin(
            BinOp::And,
            bin(BinOp::BitOr, a.clone(), b.clone()),
            bin(BinOp::BitXor, c.clone(), d.clone())
        )
    );
    assert_eq!(expr("~a + 1"), bin(BinOp::Add, un(a.clone()), int(1)));
    assert_eq!(expr("~~a"), un(un(a.clone())));
    assert_eq!(expr("(a & b) + c").to_string(), "(a & b) + c");
    assert_eq!(expr("a & (b | c)").to_string(), "a & (b | c)");
    // `<<` and `>>` are single tokens; `a < < b` is not a shift.
    assert!(parse_expr("a < < b").is_err());
}

#[test]
fn while_and_do_loops() {
    let body = || vec![assign(n("x"), bin(BinOp::Add, n("x"), int(1)))];
    let lp = |do_while| {
        vec![Stmt::While {
            cond: bin(BinOp::Lt, n("x"), int(3)),
            body: body(),
            do_while,
        }]
    };
    assert_eq!(stmts("while x < 3 { x = x + 1; }"), lp(false));
    assert_eq!(stmts("while (x < 3) x = x + 1;"), lp(false));
    assert_eq!(stmts("while (x < 3) { x = x + 1; }"), lp(false));
    assert_eq!(stmts("do { x = x + 1; } while (x < 3);"), lp(true));
    assert_eq!(stmts("do x = x + 1; while x < 3"), lp(true));
    assert_eq!(
        stmts("while x < 3 { x = x + 1; }")[0].to_string(),
        "while x < 3 { x = x + 1; }"
    );
    assert_eq!(
        display_stmts(&stmts("do { x = x + 1; } while (x < 3); y = 1;")).to_string(),
        "do { x = x + 1; } while x < 3; y = 1;"
    );
    // Names that start with a loop keyword stay names.
    assert_eq!(stmts("whiley = 1; done = 2; dox = 3;").len(), 3);
    let e = stmts_err("do { x = 1; }");
    assert!(e.to_string().contains("expected `while`"), "{e}");
}

// ------------------------------------------------------------------- errors

#[test]
fn pinned_error_displays() {
    assert_eq!(
        query_err("A[] x >").to_string(),
        "expected an expression at byte 7\n  A[] x >\n         ^"
    );
    assert_eq!(
        query_err("x + 1)").to_string(),
        "unexpected `)` at byte 5\n  x + 1)\n       ^"
    );
    assert_eq!(
        query_err("A[p U q").to_string(),
        "expected `]` to close `A[` at byte 7\n  A[p U q\n         ^"
    );
    assert_eq!(
        expr_err("a < b < c").to_string(),
        "comparisons cannot be chained; write `a < b && b < c` instead of `a < b < c` at byte 6\n  \
         a < b < c\n        ^"
    );
    assert_eq!(
        stmts_err("x = 1;\nif x > 1 y = 2;").to_string(),
        "expected `{` at byte 16 (line 2, column 10)\n  if x > 1 y = 2;\n           ^"
    );
    assert_eq!(
        query_err("x > A[] p").to_string(),
        "a temporal formula cannot be an operand of `>`; only `not`, `and`, `or`, `imply` and \
         `-->` combine formulas at byte 4\n  x > A[] p\n      ^"
    );
    // Tabs are kept so that the caret lines up.
    assert_eq!(
        query_err("\tx +").to_string(),
        "expected an expression at byte 4\n  \tx +\n  \t   ^"
    );
}

#[test]
fn error_messages_and_offsets() {
    let cases: &[(&str, &str, usize)] = &[
        ("", "expected an expression", 0),
        ("(x + 1", "expected `)`", 6),
        ("x )", "unexpected `)`", 2),
        ("A[p q]", "expected `]` or `U`", 4),
        ("E[p U q", "expected `]` to close `E[`", 7),
        ("f(a b", "expected `,` or `)`", 4),
        ("f(", "expected an expression or `)`", 2),
        ("a[1", "expected `]`", 3),
        ("a ? b", "expected `:`", 5),
        ("x = 1", "unexpected `=` (equality is written `==`)", 2),
        ("C.", "expected a name", 2),
        (
            "p --> q --> r",
            "`-->` cannot be chained; add parentheses",
            8,
        ),
        ("deadlock + 1", "`deadlock` cannot be an operand of `+`", 0),
        (
            "f(A[] p)",
            "a temporal formula cannot be an argument of `f`",
            2,
        ),
        ("a[E<> p]", "a temporal formula cannot be an array index", 2),
        ("-A[] p", "a temporal formula cannot be negated with `-`", 1),
        (
            "c ? AG p : q",
            "a temporal formula cannot be an operand of `?:`",
            4,
        ),
        (
            "99999999999999999999",
            "integer literal `99999999999999999999` does not fit in 64 bits",
            0,
        ),
        (
            "-9223372036854775809",
            "integer literal `-9223372036854775809` does not fit in 64 bits",
            0,
        ),
        (
            "P(99999999999999999999).x",
            "integer literal `99999999999999999999` does not fit",
            2,
        ),
        ("x /* forever", "`/*` comment is never closed", 2),
        ("x + é", "expected an expression", 4),
        ("x é", "unexpected `é`", 2),
        ("x +\n", "expected an expression", 3),
    ];
    for (text, message, offset) in cases {
        let e = query_err(text);
        assert!(e.message().starts_with(message), "{text:?}: {e}");
        assert_eq!(e.offset(), *offset, "{text:?}: {e}");
        assert_eq!(e.input(), *text);
    }
    let cases: &[(&str, &str, usize)] = &[
        ("x 5", "expected `=` or a compound assignment", 2),
        ("x = 1 y = 2", "expected `;`", 6),
        ("if x > 1 x = 2;", "expected `{`", 9),
        ("if (x > 1) ", "expected a statement or `{`", 10),
        ("if (c) x = 1 else y = 2;", "expected `;`", 13),
        ("let = 5;", "expected a name", 4),
        ("let x 5;", "expected `=`", 6),
        ("x = 1;;", "expected a statement", 6),
        ("x = 0,", "expected a statement", 6),
        ("{ x = 1; y }", "unexpected `{`", 0),
        (
            "if c { x = 1; y }",
            "expected `=` or a compound assignment",
            16,
        ),
        ("if c { x = 1;", "expected a statement or `}`", 13),
        ("for i in 0 { }", "expected `..` or `..=`", 11),
        ("for i 0..1 { }", "expected `in`", 6),
        ("for (i : [0, 1]) x = 1;", "expected `int`", 9),
        ("for (i : int[0 1]) x = 1;", "expected `,`", 15),
        ("x = A[] p;", "`A[]` is only allowed in a query", 4),
        ("x = deadlock;", "`deadlock` is only allowed in a query", 4),
        ("x = a --> b;", "`-->` is only allowed in a query", 6),
        ("x = E[a U b];", "`E[p U q]` is only allowed in a query", 4),
    ];
    for (text, message, offset) in cases {
        let e = stmts_err(text);
        assert!(e.message().starts_with(message), "{text:?}: {e}");
        assert_eq!(e.offset(), *offset, "{text:?}: {e}");
    }
    assert_eq!(
        expr_err("AG p").message(),
        "`AG` is only allowed in a query"
    );
    assert_eq!(
        expr_err("E<> p").message(),
        "`E<>` is only allowed in a query"
    );
    assert_eq!(query_err("x +\n").line_col(), (1, 4));
    assert_eq!(stmts_err("x = 1;\n  y = ;").line_col(), (2, 7));
}

#[test]
fn error_kinds_are_structured() {
    let e = query_err("(x");
    assert_eq!(
        e.kind(),
        &SyntaxErrorKind::Expected(vec![Expected::Token(")")])
    );
    let e = query_err("x )");
    assert_eq!(e.kind(), &SyntaxErrorKind::Unexpected { token: ")".into() });
}

// ------------------------------------------------------------------ nesting

#[test]
fn nesting_up_to_the_limit_parses() {
    let d = MAX_NESTING - 2;
    let deep = format!("{}x{}", "(".repeat(d), ")".repeat(d));
    assert_eq!(expr(&deep), n("x"));
    let deep = format!("{}x", "!".repeat(d));
    let e = expr(&deep);
    assert_eq!(parse_expr(&e.to_string()), Ok(e));
    let deep = vec!["a"; d].join(" imply ");
    let e = expr(&deep);
    assert_eq!(parse_expr(&e.to_string()), Ok(e));
    let deep = format!("{}p{}", "A[] (".repeat(d / 2), ")".repeat(d / 2));
    let q = query(&deep);
    assert_eq!(parse_query(&q.to_string()), Ok(q));
    let deep = format!("{}x = 1;{}", "if c { ".repeat(d / 2), " }".repeat(d / 2));
    let s = stmts(&deep);
    let text = display_stmts(&s).to_string();
    assert_eq!(parse_stmts(&text), Ok(s));
    // A left-associative chain is a deep tree but no recursion in the parser.
    let deep = vec!["a"; MAX_DEPTH - 2].join(" + ");
    let e = expr(&deep);
    assert_eq!(parse_expr(&e.to_string()), Ok(e));
}

#[test]
fn nesting_past_the_limit_is_an_error() {
    let too_deep = |e: SyntaxError, limit| {
        assert_eq!(e.kind(), &SyntaxErrorKind::TooDeep { limit }, "{e}");
    };
    let d = 100_000;
    too_deep(
        expr_err(&format!("{}x{}", "(".repeat(d), ")".repeat(d))),
        MAX_NESTING,
    );
    too_deep(expr_err(&"(".repeat(d)), MAX_NESTING);
    too_deep(expr_err(&format!("{}x", "!".repeat(d))), MAX_NESTING);
    too_deep(expr_err(&format!("{}x", "-".repeat(d))), MAX_NESTING);
    too_deep(query_err(&format!("{}p", "A[] ".repeat(d))), MAX_NESTING);
    too_deep(expr_err(&vec!["a"; d].join(" imply ")), MAX_NESTING);
    too_deep(
        stmts_err(&format!("{}x = 1;", "if (c) ".repeat(d))),
        MAX_NESTING,
    );
    too_deep(expr_err(&vec!["a"; d].join(" + ")), MAX_DEPTH);
    too_deep(expr_err(&format!("a{}", "[0]".repeat(d))), MAX_DEPTH);
    too_deep(stmts_err(&format!("x{} = 1;", "[0]".repeat(d))), MAX_DEPTH);
    let e = expr_err(&"(".repeat(MAX_NESTING + 1));
    assert_eq!(e.offset(), MAX_NESTING);
    assert_eq!(
        e.message(),
        format!("nested too deeply (the limit is {MAX_NESTING} levels)")
    );
}

// --------------------------------------------------------- round trips

const KEYWORDS: [&str; 24] = [
    "and", "or", "not", "imply", "true", "false", "deadlock", "AG", "AF", "AX", "EG", "EF", "EX",
    "A", "E", "U", "if", "else", "let", "for", "in", "return", "while", "do",
];

fn ident() -> impl Strategy<Value = String> {
    "[a-zA-Z_][a-zA-Z0-9_]{0,3}".prop_filter("keyword", |s| !KEYWORDS.contains(&s.as_str()))
}

fn member() -> impl Strategy<Value = String> {
    prop_oneof![4 => ident(), 1 => proptest::sample::select(&KEYWORDS[..]).prop_map(String::from)]
}

fn path() -> impl Strategy<Value = Path> {
    prop_oneof![
        3 => ident().prop_map(Path::plain),
        1 => (ident(), proptest::collection::vec(proc_arg(), 0..3), member()).prop_map(
            |(p, args, name)| Path { process: Some(ProcRef { name: p, args }), name }
        ),
    ]
}

fn proc_arg() -> impl Strategy<Value = Expr> {
    prop_oneof![(-3i64..4).prop_map(Expr::Int), ident().prop_map(Expr::name)]
}

fn quantifier() -> impl Strategy<Value = Quantifier> {
    proptest::sample::select(vec![
        Quantifier::Forall,
        Quantifier::Exists,
        Quantifier::Sum,
    ])
}

fn bin_op() -> impl Strategy<Value = BinOp> {
    proptest::sample::select(vec![
        BinOp::Add,
        BinOp::Sub,
        BinOp::Mul,
        BinOp::Div,
        BinOp::Rem,
        BinOp::Lt,
        BinOp::Le,
        BinOp::Eq,
        BinOp::Ne,
        BinOp::Ge,
        BinOp::Gt,
        BinOp::And,
        BinOp::Or,
        BinOp::Imply,
        BinOp::Shl,
        BinOp::Shr,
        BinOp::BitAnd,
        BinOp::BitOr,
        BinOp::BitXor,
    ])
}

fn any_expr() -> impl Strategy<Value = Expr> {
    let leaf = prop_oneof![
        any::<i64>().prop_map(Expr::Int),
        (-5i64..5).prop_map(Expr::Int),
        any::<bool>().prop_map(Expr::Bool),
        path().prop_map(Expr::Name),
    ];
    leaf.prop_recursive(6, 48, 3, |e| {
        prop_oneof![
            (e.clone(), e.clone()).prop_map(|(a, i)| a.index(i)),
            (ident(), proptest::collection::vec(e.clone(), 0..3))
                .prop_map(|(f, a)| Expr::Call(f, a)),
            e.clone().prop_map(neg),
            e.clone().prop_map(not),
            e.clone()
                .prop_map(|e| Expr::Unary(UnOp::BitNot, Box::new(e))),
            (bin_op(), e.clone(), e.clone()).prop_map(|(op, a, b)| a.binary(op, b)),
            (bin_op(), e.clone(), e.clone()).prop_map(|(op, a, b)| a.binary(op, b)),
            (e.clone(), e.clone(), e.clone()).prop_map(|(c, a, b)| cond(c, a, b)),
            (quantifier(), ident(), e.clone(), e.clone(), e.clone()).prop_map(
                |(q, v, lo, hi, body)| quant(
                    q,
                    &v,
                    QuantRange::Bounds(Box::new(lo), Box::new(hi)),
                    body
                )
            ),
            (quantifier(), ident(), ident(), e).prop_map(|(q, v, t, body)| quant(
                q,
                &v,
                QuantRange::Type(t),
                body
            )),
        ]
    })
}

fn any_query() -> impl Strategy<Value = Query> {
    let leaf = prop_oneof![4 => any_expr().prop_map(Query::Atom), 1 => Just(Query::Deadlock)];
    leaf.prop_recursive(5, 32, 2, |q| {
        prop_oneof![
            q.clone().prop_map(|a| Query::Not(b(a))),
            (q.clone(), q.clone()).prop_map(|(x, y)| Query::And(b(x), b(y))),
            (q.clone(), q.clone()).prop_map(|(x, y)| Query::Or(b(x), b(y))),
            (q.clone(), q.clone()).prop_map(|(x, y)| Query::Imply(b(x), b(y))),
            q.clone().prop_map(|a| Query::Ex(b(a))),
            q.clone().prop_map(|a| Query::Ax(b(a))),
            q.clone().prop_map(|a| Query::Ef(b(a))),
            q.clone().prop_map(|a| Query::Af(b(a))),
            q.clone().prop_map(|a| Query::Eg(b(a))),
            q.clone().prop_map(|a| Query::Ag(b(a))),
            (q.clone(), q.clone()).prop_map(|(x, y)| Query::Eu(b(x), b(y))),
            (q.clone(), q.clone()).prop_map(|(x, y)| Query::Au(b(x), b(y))),
            (q.clone(), q).prop_map(|(x, y)| Query::LeadsTo(b(x), b(y))),
        ]
    })
}

fn lvalue() -> impl Strategy<Value = Expr> {
    (path(), proptest::collection::vec(any_expr(), 0..3))
        .prop_map(|(p, idx)| idx.into_iter().fold(Expr::Name(p), Expr::index))
}

fn assign_op() -> impl Strategy<Value = AssignOp> {
    proptest::sample::select(vec![
        AssignOp::Set,
        AssignOp::Add,
        AssignOp::Sub,
        AssignOp::Mul,
        AssignOp::Div,
        AssignOp::Rem,
    ])
}

fn any_stmt() -> impl Strategy<Value = Stmt> {
    let leaf = prop_oneof![
        (lvalue(), assign_op(), any_expr()).prop_map(|(target, op, value)| Stmt::Assign {
            target,
            op,
            value
        }),
        (ident(), any_expr()).prop_map(|(name, value)| Stmt::Let { name, value }),
        (ident(), proptest::collection::vec(any_expr(), 0..3)).prop_map(|(f, a)| Stmt::Call(f, a)),
        proptest::option::of(any_expr()).prop_map(Stmt::Return),
    ];
    leaf.prop_recursive(3, 16, 3, |s| {
        let body = proptest::collection::vec(s, 0..3);
        prop_oneof![
            (any_expr(), body.clone(), body.clone()).prop_map(|(cond, then, otherwise)| Stmt::If {
                cond,
                then,
                otherwise
            }),
            (ident(), any_expr(), any_expr(), body.clone())
                .prop_map(|(name, lo, hi, body)| { Stmt::For { name, lo, hi, body } }),
            (any_expr(), body, any::<bool>()).prop_map(|(cond, body, do_while)| Stmt::While {
                cond,
                body,
                do_while
            }),
        ]
    })
}

const TOKENS: [&str; 48] = [
    "x", "P(1).x", "C.A", "f", "(", ")", "[", "]", "{", "}", ",", ";", ":", "?", "0", "-3", "true",
    "+", "-", "*", "/", "%", "<", "<=", "==", "!=", ">", "&&", "||", "!", "not", "and", "or",
    "imply", "->", "-->", "A[]", "E<>", "AG", "A[", "U", "deadlock", "if", "else", "for", "in",
    "..", "=",
];

proptest! {
    #[test]
    fn expr_round_trips(e in any_expr()) {
        let text = e.to_string();
        prop_assert_eq!(parse_expr(&text).map_err(|e| e.to_string()), Ok(e), "printed as {}", text);
    }

    #[test]
    fn query_round_trips(q in any_query()) {
        let text = q.to_string();
        let parsed = parse_query(&text).map_err(|e| e.to_string());
        prop_assert_eq!(parsed, Ok(q.normalized()), "printed as {}", text);
    }

    #[test]
    fn stmt_round_trips(s in any_stmt()) {
        let text = s.to_string();
        prop_assert_eq!(parse_stmts(&text).map_err(|e| e.to_string()), Ok(vec![s]), "printed as {}", text);
    }

    #[test]
    fn any_text_is_ok_or_err(text in "\\PC{0,60}") {
        let _ = parse_expr(&text);
        let _ = parse_stmts(&text);
        if let Err(e) = parse_query(&text) {
            prop_assert!(e.offset() <= text.len());
            let _ = e.to_string();
        }
    }

    #[test]
    fn token_soup_is_ok_or_err(toks in proptest::collection::vec(proptest::sample::select(&TOKENS[..]), 0..24)) {
        let text = toks.join(" ");
        let errors = [parse_expr(&text).err(), parse_stmts(&text).err(), parse_query(&text).err()];
        for e in errors.into_iter().flatten() {
            prop_assert!(e.offset() <= text.len());
            prop_assert!(!e.message().contains("Rule"), "{}", e);
            let _ = e.to_string();
        }
    }
}

#[test]
fn processes_named_like_quantifiers() {
    assert_eq!(
        query("A[] not (A.cs and E(2).cs)"),
        Query::Ag(b(atom(not(bin(
            BinOp::And,
            qualified("A", &[], "cs"),
            qualified("E", &[2], "cs"),
        )))))
    );
    assert_eq!(
        query("E[ A.x < 2 U U.done ]"),
        Query::Eu(
            b(atom(bin(BinOp::Lt, qualified("A", &[], "x"), int(2)))),
            b(atom(qualified("U", &[], "done"))),
        )
    );
    assert_eq!(query("A<> A.cs").to_string(), "A<> A.cs");
}

#[test]
fn quantifiers_reach_right() {
    use Quantifier::{Exists, Forall, Sum};
    // The Fischer demo's query: each body takes the rest of the formula.
    let q = query("A[] forall (i : id_t) forall (j : id_t) P(i).cs && P(j).cs imply i == j");
    let cs = |v: &str| {
        Expr::Name(Path {
            process: Some(ProcRef {
                name: "P".into(),
                args: vec![n(v)],
            }),
            name: "cs".into(),
        })
    };
    let body = bin(
        BinOp::Imply,
        bin(BinOp::And, cs("i"), cs("j")),
        bin(BinOp::Eq, n("i"), n("j")),
    );
    let inner = quant(Forall, "j", QuantRange::Type("id_t".into()), body);
    let expected = Query::Ag(b(atom(quant(
        Forall,
        "i",
        QuantRange::Type("id_t".into()),
        inner,
    ))));
    assert_eq!(q, expected);
    assert_eq!(
        q.to_string(),
        "A[] forall (i : id_t) forall (j : id_t) P(i).cs and P(j).cs imply i == j"
    );
    // The three spellings of a range.
    let sum = quant(
        Sum,
        "i",
        bounds(int(0), bin(BinOp::Sub, n("N"), int(1))),
        n("a").index(n("i")),
    );
    assert_eq!(expr("sum (i : int[0, N - 1]) a[i]"), sum);
    assert_eq!(expr("sum(i:int[0,N-1])a[i]"), sum);
    assert_eq!(expr("sum (i : 0..=N - 1) a[i]"), sum);
    assert_eq!(expr("sum (i : 0..N) a[i]"), sum);
    assert_eq!(sum.to_string(), "sum (i : int[0, N - 1]) a[i]");
    // The body extends over every operator; parentheses end it.
    assert_eq!(
        expr("sum (i : int[0, 2]) a[i] == 3"),
        quant(
            Sum,
            "i",
            bounds(int(0), int(2)),
            bin(BinOp::Eq, n("a").index(n("i")), int(3))
        )
    );
    let closed = bin(
        BinOp::Eq,
        quant(Sum, "i", bounds(int(0), int(2)), n("a").index(n("i"))),
        int(3),
    );
    assert_eq!(expr("(sum (i : int[0, 2]) a[i]) == 3"), closed);
    assert_eq!(closed.to_string(), "(sum (i : int[0, 2]) a[i]) == 3");
    let right = bin(
        BinOp::Add,
        int(1),
        quant(Exists, "k", bounds(int(1), int(3)), n("k")),
    );
    assert_eq!(right.to_string(), "1 + exists (k : int[1, 3]) k");
    assert_eq!(expr("1 + exists (k : int[1, 3]) k"), right);
    assert_eq!(
        query("forall (i : int[0, 1]) x[i] > 0 --> y").to_string(),
        "forall (i : int[0, 1]) x[i] > 0 --> y"
    );
    // The words are not reserved.
    assert_eq!(
        expr("sum + forall(exists)"),
        bin(BinOp::Add, n("sum"), call("forall", vec![n("exists")]))
    );
    // In statements.
    assert_eq!(
        stmts("x = sum (i : int[0, 1]) a[i];"),
        vec![assign(
            n("x"),
            quant(Sum, "i", bounds(int(0), int(1)), n("a").index(n("i")))
        )]
    );
}

#[test]
fn quantifier_errors() {
    let e = query_err("forall (i : int[0, 1]) A[] p");
    assert_eq!(
        e.message(),
        "a temporal formula cannot be the body of `forall`; only `not`, `and`, `or`, `imply` and `-->` combine formulas"
    );
    assert_eq!(expr_err("forall (i : int[0, 1])").offset(), 22);
    assert!(expr_err("forall (i int[0, 1]) x")
        .to_string()
        .contains("expected"));
}

// ------------------------------------------------------------ value queries

#[test]
fn value_queries_parse() {
    use super::ast::{Extremum, Question, ValueQuery};
    let q = parse_value_query("sup{x > 280}: y, theta").unwrap();
    assert_eq!(
        q,
        ValueQuery {
            extremum: Extremum::Sup,
            condition: Some(bin(BinOp::Gt, n("x"), int(280))),
            exprs: vec![n("y"), n("theta")],
        }
    );
    let q = parse_value_query("inf : C.c + 1").unwrap();
    assert_eq!(q.extremum, Extremum::Inf);
    assert_eq!(q.condition, None);
    assert_eq!(q.exprs, [bin(BinOp::Add, qualified("C", &[], "c"), int(1))]);
    // The braces may hold any state expression, a ternary among the
    // expressions too; comments are blanks.
    let q = parse_value_query("/* max */ sup { P(1).cs && !(x < 3) } : a ? b : c").unwrap();
    assert!(q.condition.is_some());
    assert_eq!(q.exprs, [cond(n("a"), n("b"), n("c"))]);
    for text in ["sup{x > 280}: y, theta", "inf: a[i] + 1", "sup{P.A}: x"] {
        assert_eq!(parse_value_query(text).unwrap().to_string(), text);
        assert!(matches!(parse_question(text).unwrap(), Question::Value(_)));
    }
}

#[test]
fn value_query_words_are_not_reserved() {
    use super::ast::Question;
    for text in ["E<> sup > 2", "inf == 1", "A[] sup[1] >= inf"] {
        assert!(!is_value_query(text), "{text}");
        assert!(matches!(
            parse_question(text).unwrap(),
            Question::Formula(_)
        ));
    }
    assert!(is_value_query("  sup :"));
    assert!(!is_value_query("supremum: x"));
}

#[test]
fn bad_value_queries_are_errors() {
    let err = |t: &str| parse_value_query(t).unwrap_err().to_string();
    assert!(
        err("sup:").contains("expected an expression"),
        "{}",
        err("sup:")
    );
    assert!(
        err("sup{x > 1: y").contains("`}`"),
        "{}",
        err("sup{x > 1: y")
    );
    assert!(err("inf{}: y").contains("expected an expression"));
    assert!(err("sup: y,").contains("expected an expression"));
    // Temporal operators belong to formulas.
    assert!(
        err("sup: E<> y").contains("only allowed in a query"),
        "{}",
        err("sup: E<> y")
    );
    assert!(err("sup{A[] p}: y").contains("only allowed in a query"));
}
