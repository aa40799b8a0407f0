//! A mutation fuzzer per input format: the project's own models (and the
//! corpus), their labels and their queries, damaged by byte and token
//! mutations, must import or parse to `Ok` or `Err`, without a panic and
//! in bounded time. A stack overflow or an abort ends the test binary,
//! which fails the run just as surely.
//!
//! CI runs [`DEFAULT_CASES`] cases per format with a fixed seed (a few
//! seconds in release); `CLOCKSMITH_FUZZ_CASES=100000` runs more, and
//! `CLOCKSMITH_FUZZ_SEED=n` draws other cases. With
//! `CLOCKSMITH_FUZZ_LAST=FILE` each input is written to `FILE` before it is
//! read, so that the one that killed the process can be found. An input
//! found this way becomes a test in `input_limits.rs`.

use clocksmith_symbolic::ctl::Question;
use clocksmith_symbolic::format::{tchecker, uppaal};
use clocksmith_symbolic::model::{ChannelKind, Network, NetworkBuilder};
use clocksmith_symbolic::syntax;
use proptest::prelude::*;
use proptest::test_runner::{Config, RngSeed, TestCaseError, TestRunner};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::Path;
use std::sync::LazyLock;
use std::time::{Duration, Instant};

/// Cases per format when `CLOCKSMITH_FUZZ_CASES` is not set.
const DEFAULT_CASES: u32 = 300;

/// The longest one input may take to be read, in wall-clock time on a
/// loaded machine: the slowest seed imports in milliseconds, a mutated
/// input of 160 KB in under a second, while the blow-ups this is meant to
/// catch (backtracking over nested brackets) take hours.
const TIME_BOUND: Duration = Duration::from_secs(20);

/// Seed files larger than this are left out, so that a case stays fast.
const MAX_SEED_LEN: usize = 48 * 1024;

/// One mutation of a text; positions are taken modulo the text's length.
#[derive(Clone, Debug)]
enum Mutation {
    /// Removes up to `len` bytes at `at`.
    Delete { at: usize, len: usize },
    /// Inserts token `token` of the dictionary, `times` times.
    Insert {
        at: usize,
        token: usize,
        times: usize,
    },
    /// Replaces the byte at `at`.
    Byte { at: usize, byte: u8 },
    /// Copies `len` bytes from `from` to `to`.
    Splice { from: usize, len: usize, to: usize },
    /// Cuts the text at `at`.
    Truncate { at: usize },
}

fn mutation(tokens: usize) -> impl Strategy<Value = Mutation> {
    prop_oneof![
        2 => (any::<usize>(), 1usize..64).prop_map(|(at, len)| Mutation::Delete { at, len }),
        3 => (any::<usize>(), 0..tokens, prop_oneof![4 => Just(1usize), 1 => 2usize..20_000])
            .prop_map(|(at, token, times)| Mutation::Insert { at, token, times }),
        2 => (any::<usize>(), any::<u8>()).prop_map(|(at, byte)| Mutation::Byte { at, byte }),
        1 => (any::<usize>(), 1usize..256, any::<usize>())
            .prop_map(|(from, len, to)| Mutation::Splice { from, len, to }),
        1 => any::<usize>().prop_map(|at| Mutation::Truncate { at }),
    ]
}

fn apply(text: &str, mutations: &[Mutation], tokens: &[&str]) -> String {
    let mut b = text.as_bytes().to_vec();
    for m in mutations {
        let at = |k: usize, b: &Vec<u8>| k % (b.len() + 1);
        match *m {
            Mutation::Delete { at: k, len } => {
                let i = at(k, &b);
                let end = (i + len).min(b.len());
                b.drain(i..end);
            }
            Mutation::Insert {
                at: k,
                token,
                times,
            } => {
                let i = at(k, &b);
                let t = tokens[token].repeat(times);
                b.splice(i..i, t.into_bytes());
            }
            Mutation::Byte { at: k, byte } => {
                if !b.is_empty() {
                    let i = k % b.len();
                    b[i] = byte;
                }
            }
            Mutation::Splice { from, len, to } => {
                let i = at(from, &b);
                let piece: Vec<u8> = b[i..(i + len).min(b.len())].to_vec();
                let j = at(to, &b);
                b.splice(j..j, piece);
            }
            Mutation::Truncate { at: k } => {
                let i = at(k, &b);
                b.truncate(i);
            }
        }
    }
    String::from_utf8_lossy(&b).into_owned()
}

/// Tokens every format's mutations draw from: brackets and operators that
/// nest, numbers at the edges of 64 bits, comment markers.
const COMMON: &[&str] = &[
    "(",
    ")",
    "[",
    "]",
    "{",
    "}",
    "!",
    "-",
    "+",
    "*",
    "/",
    "%",
    "&&",
    "||",
    "==",
    "<=",
    "0",
    "1",
    "-1",
    "9223372036854775807",
    "-9223372036854775808",
    "99999999999999999999",
    "\n",
    " ",
    ":",
    ";",
    ",",
    "?",
    "/*",
    "*/",
    "//",
    "\u{e9}",
    "\0",
    "x",
    "a[0]",
    "a + ",
    "!(",
    "-(",
];

const UPPAAL: &[&str] = &[
    "<",
    ">",
    "&",
    "&lt;",
    "&amp;",
    "&#x41;",
    "<![CDATA[",
    "]]>",
    "</",
    "/>",
    "<label kind=\"guard\">",
    "<label kind=\"assignment\">",
    "<label kind=\"invariant\">",
    "int ",
    "bool ",
    "clock ",
    "chan ",
    "const ",
    "typedef ",
    "struct { int a; } ",
    "int[0,",
    "[100000000]",
    "[65537]",
    "system ",
    "<template><name>T</name><location id=\"z\"/><init ref=\"z\"/></template>",
    "<location id=\"id0\"/>",
    "id=\"id0\"",
    "ref=\"id0\"",
    "=",
    "++",
    "for (i : int[0,3]) ",
    "while (true) ",
    "if (x) ",
    "else ",
    "return ",
    "forall (i : int[0,3]) ",
    "sum (i : int[0,3]) ",
    "imply",
    "E<>",
    "A[]",
    "-->",
    "P(",
    "const int[0,9223372036854775807] ",
    "urgent ",
    "broadcast ",
    "<!DOCTYPE nta [<!ENTITY e \"ee\">]>",
    "&e;",
    "void f() { ",
    "int f(int &r) { return r; } ",
];

const TCHECKER: &[&str] = &[
    "process:",
    "event:",
    "int:",
    "clock:",
    "location:",
    "edge:",
    "sync:",
    "@",
    "{initial:}",
    "provided:",
    "do:",
    "invariant:",
    "if ",
    " then ",
    " else ",
    " end",
    "while ",
    " do ",
    "local ",
    "nop",
    "#",
    "system:s\n",
    "int:100000000:0:1:0:",
    "clock:4294967296:",
    "P",
    "P@e",
    "?",
    "{",
    "}",
    "labels:",
    "committed:",
    "urgent:",
    "x=0",
    "x<=1",
];

const QUERY: &[&str] = &[
    "A[] ",
    "E<> ",
    "A<> ",
    "E[] ",
    " --> ",
    "AG ",
    "EF ",
    "AX ",
    "EX ",
    "not ",
    " and ",
    " or ",
    "deadlock",
    "sup: ",
    "inf{x > 0}: ",
    "forall (i : int[0, 3]) ",
    "exists (i : id_t) ",
    "P(1).",
    "P.",
    ".",
    "E[",
    " U ",
    "]",
    "imply ",
    "true",
    "false",
    "x",
    "id",
    "cs",
];

fn cases() -> u32 {
    std::env::var("CLOCKSMITH_FUZZ_CASES")
        .ok()
        .and_then(|c| c.parse().ok())
        .unwrap_or(DEFAULT_CASES)
}

fn runner() -> TestRunner {
    let seed = std::env::var("CLOCKSMITH_FUZZ_SEED")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(0x5eed_c10c);
    TestRunner::new(Config {
        cases: cases(),
        failure_persistence: None,
        rng_seed: RngSeed::Fixed(seed),
        max_shrink_iters: 2048,
        ..Config::default()
    })
}

/// The texts of the files under `dirs` (of `tests/models`) ending in one of
/// `extensions`, small enough to be seeds.
fn seed_files(dirs: &[&str], extensions: &[&str]) -> Vec<String> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/models");
    let mut out = Vec::new();
    for dir in dirs {
        let Ok(entries) = std::fs::read_dir(root.join(dir)) else {
            continue;
        };
        let mut paths: Vec<_> = entries.filter_map(|e| e.ok()).map(|e| e.path()).collect();
        paths.sort();
        for p in paths {
            let wanted = p
                .extension()
                .and_then(|e| e.to_str())
                .is_some_and(|e| extensions.contains(&e));
            if let (true, Ok(text)) = (wanted, std::fs::read_to_string(&p)) {
                if text.len() <= MAX_SEED_LEN {
                    out.push(text);
                }
            }
        }
    }
    assert!(!out.is_empty(), "no seed files in {dirs:?}");
    out
}

static UPPAAL_SEEDS: LazyLock<Vec<String>> =
    LazyLock::new(|| seed_files(&["uppaal", "corpus/uppaal", "corpus/ticktac"], &["xml"]));

static TCHECKER_SEEDS: LazyLock<Vec<String>> = LazyLock::new(|| {
    seed_files(
        &["tchecker", "corpus/tchecker", "corpus/ticktac"],
        &["tck", "txt"],
    )
});

/// The text between each `open` and the next `close` in the UPPAAL seeds,
/// with XML's entities decoded.
fn labels(open: &str, close: &str) -> Vec<String> {
    let mut out = Vec::new();
    for file in UPPAAL_SEEDS.iter() {
        for piece in file.split(open).skip(1) {
            if let Some(end) = piece.find(close) {
                let text = piece[..end]
                    .replace("&lt;", "<")
                    .replace("&gt;", ">")
                    .replace("&amp;", "&");
                if !text.trim().is_empty() && !out.contains(&text) {
                    out.push(text);
                }
            }
        }
    }
    out
}

static QUERY_SEEDS: LazyLock<Vec<String>> = LazyLock::new(|| {
    let mut q = labels("<formula>", "</formula>");
    q.extend(
        [
            "A[] not deadlock",
            "E<> P(1).cs and x > 2",
            "A[] forall (i : int[1, 2]) forall (j : int[1, 2]) P(i).cs && P(j).cs imply i == j",
            "sup{P(1).cs}: x, id",
            "P(1).req --> P(1).cs",
            "E[ id == 0 U P(2).cs ]",
        ]
        .map(String::from),
    );
    q
});

static EXPR_SEEDS: LazyLock<Vec<String>> = LazyLock::new(|| {
    let mut e = labels("kind=\"guard\">", "</label>");
    e.extend(labels("kind=\"invariant\">", "</label>"));
    e.extend(["a[i] + f(x, 2) * -3 <= 7 && !(b || y != 0) ? 1 : 2".to_string()]);
    e
});

static STMT_SEEDS: LazyLock<Vec<String>> = LazyLock::new(|| {
    let mut s: Vec<String> = labels("kind=\"assignment\">", "</label>")
        .into_iter()
        .map(|a| a.replace(',', ";"))
        .collect();
    s.push("for (i : int[0, 2]) { a[i] = a[i] + 1; } if (y > 0) { y--; } else { y = 3; }".into());
    s
});

/// The network queries are resolved against: Fischer's protocol as UPPAAL
/// reads it.
static QUERY_NET: LazyLock<Network> = LazyLock::new(|| {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/models/uppaal/fischer.xml");
    let text = std::fs::read_to_string(path).expect("fischer.xml");
    uppaal::import(&text).expect("fischer.xml imports").network
});

/// Runs `read` on `input` twice and fails the case if it panics, takes
/// longer than [`TIME_BOUND`], or gives two different errors (an error
/// must not depend on the order of a hash map).
fn bounded(input: &str, read: impl Fn(&str) -> Option<String>) -> Result<(), TestCaseError> {
    if let Ok(path) = std::env::var("CLOCKSMITH_FUZZ_LAST") {
        let _ = std::fs::write(path, input);
    }
    let start = Instant::now();
    let first = catch_unwind(AssertUnwindSafe(|| read(input)));
    let elapsed = start.elapsed();
    prop_assert!(first.is_ok(), "panicked on this input:\n{input}");
    prop_assert!(
        elapsed <= TIME_BOUND,
        "took {elapsed:?} on this input:\n{input}"
    );
    let second = catch_unwind(AssertUnwindSafe(|| read(input)));
    prop_assert!(second.is_ok(), "panicked on this input:\n{input}");
    let (first, second) = (first.unwrap_or_default(), second.unwrap_or_default());
    prop_assert_eq!(first, second, "two errors for this input:\n{}", input);
    Ok(())
}

/// The error of `result`, as text.
fn error<T, E: std::fmt::Display>(result: Result<T, E>) -> Option<String> {
    result.err().map(|e| e.to_string())
}

/// Fuzzes `read` with mutations of `seeds` drawing on `tokens`.
fn fuzz(seeds: &[String], tokens: &[&str], read: impl Fn(&str) -> Option<String>) {
    let tokens: Vec<&str> = COMMON.iter().chain(tokens).copied().collect();
    let strategy = (
        0..seeds.len(),
        proptest::collection::vec(mutation(tokens.len()), 1..8),
    );
    let inputs = std::cell::Cell::new(0usize);
    let result = runner().run(&strategy, |(seed, mutations)| {
        inputs.set(inputs.get() + 1);
        let input = apply(&seeds[seed], &mutations, &tokens);
        bounded(&input, &read)
    });
    eprintln!("{} inputs read", inputs.get());
    if let Err(e) = result {
        panic!("{e}");
    }
}

#[test]
fn uppaal_import_survives_mutations() {
    fuzz(&UPPAAL_SEEDS, UPPAAL, |text| error(uppaal::import(text)));
}

#[test]
fn tchecker_import_survives_mutations() {
    fuzz(&TCHECKER_SEEDS, TCHECKER, |text| {
        error(tchecker::import(text))
    });
}

#[test]
fn query_parsing_survives_mutations() {
    let net = &*QUERY_NET;
    fuzz(&QUERY_SEEDS, QUERY, |text| {
        let parsed = error(syntax::parse_question(text));
        parsed.or_else(|| error(Question::parse(net, text)))
    });
}

/// A network that declares what the expression seeds name, with `guard`
/// on an edge and `update` as its update.
fn with_edge(guard: Option<&str>, update: Option<&str>) -> NetworkBuilder {
    let mut b = NetworkBuilder::new();
    b.int("y", -5, 5, 0)
        .int_array("a", 0, 3, 3, [0])
        .boolean("b", false)
        .constant("N", 3)
        .channel("c", ChannelKind::BINARY);
    let p = b.automaton("P");
    p.clock("x");
    p.int("i", 0, 2, 0);
    p.location("A").initial();
    let e = p.edge("A", "A");
    if let Some(g) = guard {
        e.guard(g);
    }
    if let Some(u) = update {
        e.update(u);
    }
    b
}

#[test]
fn expression_syntax_survives_mutations() {
    fuzz(&EXPR_SEEDS, UPPAAL, |text| {
        let parsed = error(syntax::parse_expr(text));
        parsed.or_else(|| error(with_edge(Some(text), None).build()))
    });
}

#[test]
fn statement_syntax_survives_mutations() {
    fuzz(&STMT_SEEDS, UPPAAL, |text| {
        let parsed = error(syntax::parse_stmts(text));
        parsed.or_else(|| error(with_edge(None, Some(text)).build()))
    });
}
