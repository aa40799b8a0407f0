//! The pipeline on token streams: valid models expand to one Rust
//! expression, mistakes to `compile_error!`s, and no input makes the macro
//! panic (a mutation fuzz over the models below).

use super::expand;
use proc_macro2::TokenStream;
use std::str::FromStr;

/// Models touching every construct (their `{ .. }` blocks are never run here).
const MODELS: &[&str] = &[
    r#"
    const N: i32 = 2;
    const DS: i32 = { p.ds };
    const SIN: [i32; 4] = [0, 1, 0, -1];
    const T: [i32; _] = { table() };
    var x: -10..=10 = -2;
    var b: bool = false;
    var req: [0..=1; N] = [0; N];
    var pos: [0..4; 3] = [0, 1, 2];
    clock t, u;
    chan step; broadcast chan done; urgent chan now; chan go[N]; chan ga: [N];
    fn cos(d: i32) -> i32 { SIN[(d + 1) % 4] }
    fn pick(c: bool, mut a: i32) -> i32 { if c { a += 1; return a; } if a > 0 { a } else { -a } }
    fn upd() { x = x + cos(x); if x > 5 { x = 0; } else if x < -5 { x = 1; } for i in 0..N { req[i] = 0; } }
    automaton C {
        clock c;
        var k: 0..=3 = 0;
        const L: i32 = 3;
        init location Sense { invariant: c <= DS && t < 10 }
        committed location Decide;
        urgent location Wait;
        location Turn {}
        edge Sense -> Decide { guard: c == DS, update: { c = 0; let y = x * 2; k = (y % 3 + 3) % 3; } }
        edge Decide -> Turn { guard: !b && x != 0, sync: step!, update: { upd(); b = !b; } }
        edge Turn -> Wait;
        edge Wait -> Sense { select: i in 0..N, j in 0..=1, guard: req[i] == j && min(x, 2) < { 3 }, sync: go[i]? }
    }
    template P(pid: 0..N) {
        init location A;
        edge A -> A { sync: go[pid]!, update: { req[pid] = 1; x = pick(true, pid); } }
    }
    system C, P(0..N), Q = P(1);
    "#,
    r#"
    automaton A {
        init location L;
        edge L -> L { guard: if 1 < 2 { true } else { false } }
    }
    "#,
];

fn expand_str(src: &str) -> Option<String> {
    let tokens = TokenStream::from_str(src).ok()?;
    Some(expand(tokens).to_string())
}

#[test]
fn valid_models_expand_to_one_expression() {
    for m in MODELS {
        let out = expand(TokenStream::from_str(m).unwrap());
        let text = out.to_string();
        assert!(!text.contains("compile_error"), "{text}");
        syn::parse2::<syn::Expr>(out).expect("the expansion is an expression");
    }
}

#[test]
fn mistakes_become_compile_errors() {
    let cases = [
        ("automaton A { location L; }", "no initial location"),
        (
            "automaton A { init location L; edge L -> M; }",
            "no location `M`",
        ),
        (
            "var n: 0..=3 = 0; automaton A { clock x; init location L; edge L -> L { update: { n = x; } } }",
            "clock `x` is used as an integer",
        ),
        (
            "var n: 0..=3 = 9; automaton A { init location L; }",
            "outside the range",
        ),
        ("system X;", "no automaton or template named `X`"),
        ("var", "unexpected end of input"),
    ];
    for (src, message) in cases {
        let out = expand_str(src).unwrap();
        assert!(out.contains("compile_error"), "{src}: {out}");
        assert!(out.contains(message), "{src}: {out}");
        assert!(out.contains("__private :: stub ()"), "{src}: {out}");
    }
}

#[test]
fn uppaal_habits_get_the_network_spelling() {
    let edge = |update: &str| {
        format!("var n: 0..=3 = 0; automaton A {{ init location L; edge L -> L {{ update: {{ {update} }} }} }}")
    };
    let cases = [
        (edge("n := 1;"), "`:=` is UPPAAL's assignment"),
        (edge("n++;"), "write `x += 1` as a statement"),
        (edge("n--;"), "write `x -= 1` as a statement"),
        (
            "var n: int[0,3] = 0;".to_string(),
            "writes the range itself",
        ),
    ];
    for (src, message) in cases {
        let out = expand_str(&src).unwrap();
        assert!(out.contains(message), "{src}: {out}");
        assert!(out.contains("__private :: stub ()"), "{src}: {out}");
    }
    // A quantifier's range is the DSL's spelling, not a habit.
    let out = expand_str(&edge("n := sum (i : int[0, 2]) 1;")).unwrap();
    assert!(out.contains("`:=` is UPPAAL's assignment"), "{out}");
    assert!(!out.contains("writes the range itself"), "{out}");
    // Valid Rust with the same characters is left alone.
    let fine = edge("n = 2 - -1;");
    let out = expand_str(&fine).unwrap();
    assert!(!out.contains("compile_error"), "{out}");
}

#[test]
fn quantifiers_expand_and_their_mistakes_are_errors() {
    let net = |guard: &str| {
        format!(
            "const N: i32 = 3; var a: [0..=1; N] = [0; N]; var n: 0..=3 = 0; \
             automaton A {{ init location L; edge L -> L {{ guard: {guard} }} }}"
        )
    };
    for guard in [
        "forall (i : int[0, N - 1]) a[i] == 1",
        "a[0] == 0 && exists (i : 0..N) a[i] == 1 && n > 0",
        "(sum (i : int[0, 2]) a[i]) == n",
    ] {
        let out = expand_str(&net(guard)).unwrap();
        assert!(!out.contains("compile_error"), "{guard}: {out}");
        assert!(out.contains("Quantified"), "{guard}: {out}");
    }
    for (guard, message) in [
        (
            "forall (i in 0..N) a[i] == 1",
            "a quantifier is written as in UPPAAL",
        ),
        ("forall (i : id_t) a[i] == 1", "has no typedefs"),
        ("exists (i : int[0]) a[i] == 1", "has two bounds"),
        ("exists (i :) a[i] == 1", "expected the range of `i`"),
        ("forall (i : int[0, 2])", "needs a body"),
        (
            "forall (i : int[0, 2]) a[i] + 1",
            "the body of `forall` must be a boolean",
        ),
        ("sum (i : int[0, 2]) a[i]", "must be a boolean"),
        // The body extends to the right: a sum of booleans, an integer.
        (
            "sum (i : int[0, 2]) a[i] == 1",
            "a guard must be a boolean, found an integer",
        ),
        (
            "forall (i : int[0, n]) a[i] == 1",
            "a value known when the model is built",
        ),
    ] {
        let out = expand_str(&net(guard)).unwrap();
        assert!(out.contains("compile_error"), "{guard}: {out}");
        assert!(out.contains(message), "{guard}: {out}");
    }
}

/// A small deterministic generator (xorshift), to avoid a dependency.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        self.0
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }
}

/// Splits source text into rough tokens (words and single characters).
fn pieces(src: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut word = String::new();
    for ch in src.chars() {
        if ch.is_alphanumeric() || ch == '_' {
            word.push(ch);
        } else {
            if !word.is_empty() {
                out.push(std::mem::take(&mut word));
            }
            if !ch.is_whitespace() {
                out.push(ch.to_string());
            }
        }
    }
    if !word.is_empty() {
        out.push(word);
    }
    out
}

#[test]
fn no_input_makes_the_macro_panic() {
    let extra = [
        "..",
        "..=",
        "!",
        "?",
        "->",
        "=",
        "==",
        ";",
        ",",
        "{",
        "}",
        "(",
        ")",
        "[",
        "]",
        "if",
        "else",
        "init",
        "location",
        "edge",
        "var",
        "const",
        "fn",
        "-",
        "0",
        "99999999999999999999",
        "bool",
        "i32",
        "select",
        "in",
        "sync",
        "guard",
        "update",
        "return",
        "let",
        "for",
        "x",
    ];
    // More with `DSL_FUZZ_ROUNDS=100000 cargo test -p clocksmith-macros`.
    let rounds: usize = std::env::var("DSL_FUZZ_ROUNDS")
        .ok()
        .and_then(|r| r.parse().ok())
        .unwrap_or(1500);
    let mut rng = Rng(0x2545_f491_4f6c_dd1d);
    let mut expanded = 0;
    for m in MODELS {
        let base = pieces(m);
        for _ in 0..rounds {
            let mut p = base.clone();
            for _ in 0..1 + rng.below(3) {
                let at = rng.below(p.len());
                match rng.below(4) {
                    0 => {
                        p.remove(at);
                    }
                    1 => {
                        let w = extra[rng.below(extra.len())].to_string();
                        p.insert(at, w);
                    }
                    2 => {
                        let other = rng.below(p.len());
                        p.swap(at, other);
                    }
                    _ => {
                        let w = p[rng.below(p.len())].clone();
                        p.insert(at, w);
                    }
                }
            }
            if expand_str(&p.join(" ")).is_some() {
                expanded += 1;
            }
        }
    }
    assert!(expanded > 1000, "only {expanded} mutants lexed");
}
