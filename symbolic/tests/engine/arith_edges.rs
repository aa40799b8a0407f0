//! Arithmetic at the edges of `i64` and capacities at the engines' limits:
//! variables ranging over all of `i64`, overflow in updates, guards and
//! queries (a model error with its run on both engines), broadcasts with
//! many receivers, wide selects and large arrays. Each model is checked
//! by both engines through the same library calls as the command line,
//! and they must give the same verdict, or the same model error at the
//! same depth with a run that replays.

use clocksmith_symbolic::check::{CheckError, Checker, Options, Verdict};
use clocksmith_symbolic::ctl::Formula;
use clocksmith_symbolic::explicit::ExplicitChecker;
use clocksmith_symbolic::format::{import, Format};
use clocksmith_symbolic::model::Network;
use clocksmith_symbolic::semantics::FaultKind;
use clocksmith_symbolic::symbolic::SymbolicChecker;
use clocksmith_symbolic::testing::{compare_engines, Engine};

/// What both engines must answer.
#[derive(Debug, PartialEq)]
enum Expect {
    Holds(bool),
    /// A model error of this kind, after this many steps.
    Fault(FaultKind, usize),
}

fn model(format: Format, text: &str) -> Network {
    import(format, text)
        .unwrap_or_else(|e| panic!("{e}\n{text}"))
        .network
}

fn tck(text: &str) -> Network {
    model(Format::TChecker, text)
}

/// The answer, and for a model error the fault itself (site and kind).
fn answer(
    r: Result<Verdict, CheckError>,
    engine: &str,
    q: &str,
) -> (Expect, Option<clocksmith_symbolic::semantics::Fault>) {
    match r {
        Ok(v) => (Expect::Holds(v.holds), None),
        Err(CheckError::Fault(report)) => (
            Expect::Fault(report.fault.kind.clone(), report.trace.steps.len()),
            Some(report.fault.clone()),
        ),
        Err(e) => panic!("{engine} on `{q}`: {e}"),
    }
}

/// Both engines answer `q` on `net` as `expect` says, a model error with
/// the same fault at the same place.
fn both(net: &Network, q: &str, expect: Expect) {
    let f = Formula::parse(net, q).unwrap_or_else(|e| panic!("{q}: {e}"));
    let mut s = SymbolicChecker::new(net).expect("symbolic checker");
    let mut e = ExplicitChecker::new(net).expect("explicit checker");
    let (se, sf) = answer(s.check_formula(q, &f), "symbolic", q);
    let (ee, ef) = answer(e.check_formula(q, &f), "explicit", q);
    assert_eq!(ee, expect, "explicit on `{q}`");
    assert_eq!(se, expect, "symbolic on `{q}`");
    assert_eq!(sf, ef, "the faults of `{q}`");
}

/// The differential harness's full comparison (state counts, verdicts,
/// satisfying states, traces replayed) on `queries`.
fn compared(net: &Network, queries: &[&str]) {
    let engines = [
        Engine::new("explicit", |net| Ok(Box::new(ExplicitChecker::new(net)?))),
        Engine::new("symbolic", |net| Ok(Box::new(SymbolicChecker::new(net)?))),
    ];
    let qs: Vec<(String, Formula)> = queries
        .iter()
        .map(|q| (q.to_string(), Formula::parse(net, q).expect("query")))
        .collect();
    compare_engines(net, &qs, &engines).unwrap_or_else(|d| panic!("{d}"));
}

/// A variable over all of `i64`, walked to both ends; with `past`, one
/// step past the bottom too.
fn full_range(past: bool) -> Network {
    let tail = if past {
        "edge:P:l2:l3:a{do: v = v - 1}\n"
    } else {
        ""
    };
    tck(&format!(
        "system:s
event:a
int:1:-9223372036854775808:9223372036854775807:0:v
process:P
location:P:l0{{initial:}}
location:P:l1
location:P:l2
location:P:l3
location:P:top
edge:P:l0:l1:a{{do: v = -1}}
edge:P:l0:top:a{{do: v = 9223372036854775807}}
edge:P:l1:l2:a{{do: v = v - 9223372036854775807}}
{tail}"
    ))
}

#[test]
fn a_variable_over_all_of_i64_is_exact() {
    let net = full_range(false);
    both(&net, "E<> v == -1", Expect::Holds(true));
    both(
        &net,
        "E<> P.top and v == 9223372036854775807",
        Expect::Holds(true),
    );
    both(
        &net,
        "E<> v == -9223372036854775807 - 1",
        Expect::Holds(true),
    );
    both(&net, "E<> v == 5", Expect::Holds(false));
    both(&net, "A[] v >= -1", Expect::Holds(false));
    both(
        &net,
        "A[] (P.l2 imply v < -9223372036854775807)",
        Expect::Holds(true),
    );
    compared(&net, &["E<> v == -1", "A[] v != 9223372036854775806"]);
    // One step below `i64::MIN`: a model error in the state at `l2`, two
    // steps in, whatever the query.
    let net = full_range(true);
    both(&net, "E<> v == -1", Expect::Fault(FaultKind::Overflow, 2));
    both(&net, "A[] v >= -1", Expect::Fault(FaultKind::Overflow, 2));
    compared(&net, &["E<> P.l3"]);
}

/// `w * w` overflows from `w = 3037000500` on (`3037000499²` fits).
const SQUARE: &str = "system:s
event:a
int:1:3037000499:3037000501:3037000499:w
int:1:-9223372036854775808:9223372036854775807:0:u
process:P
location:P:l0{initial:}
location:P:l1
location:P:l2
edge:P:l0:l1:a{do: u = w * w}
edge:P:l1:l2:a{do: w = w + 1; u = w * w}
";

#[test]
fn an_overflowing_update_is_a_model_error_on_both_engines() {
    let net = tck(SQUARE);
    both(&net, "E<> P.l2", Expect::Fault(FaultKind::Overflow, 1));
    both(&net, "A[] u >= 0", Expect::Fault(FaultKind::Overflow, 1));
    compared(&net, &["E<> P.l1"]);
    // Without the second square: no model error.
    let net = tck(&SQUARE.replace("w = w + 1; u = w * w", "w = w + 1; u = w * 3037000499"));
    both(&net, "E<> u == 9223372030926249001", Expect::Holds(true));
    both(
        &net,
        "E<> P.l2 and u == 9223372033963249500",
        Expect::Holds(true),
    );
    compared(&net, &["E<> P.l2", "A[] u >= 0"]);
}

/// The query, `-(i64::MIN + id)`, and its kin: each overflows
/// where `id == 0`, three steps in.
#[test]
fn an_overflowing_query_is_a_model_error_on_both_engines() {
    let net = tck("system:s
event:a
int:1:0:3:3:id
process:P
location:P:l0{initial:}
edge:P:l0:l0:a{provided: id > 0 : do: id = id - 1}
");
    let min = "(-9223372036854775807 - 1 + id)";
    // A query atom that faults in a reachable state is a model error, in
    // the state where it does, even where the formula is decided earlier.
    for q in [
        format!("E<> -{min} > 0"),
        format!("E<> -{min} < 0"),
        format!("E<> abs({min}) < 0"),
        format!("E<> {min} / -1 < 0"),
        format!("E<> {min} - 1 > 0"),
    ] {
        both(&net, &q, Expect::Fault(FaultKind::Overflow, 3));
    }
    // `i64::MIN % -1` is 0, which fits.
    both(&net, &format!("E<> {min} % -1 != 0"), Expect::Holds(false));
    both(
        &net,
        &format!("A[] {min} + 3 <= -9223372036854775802"),
        Expect::Holds(true),
    );
    both(&net, "E<> (id << 61) > 0", Expect::Holds(true));
    both(
        &net,
        "E<> (id << 62) < 0",
        Expect::Fault(FaultKind::Overflow, 0),
    );
    both(
        &net,
        &format!("E<> {min} * 2 > 0"),
        Expect::Fault(FaultKind::Overflow, 0),
    );
}

/// An overflow in a guard: a model error with its run, on both engines.
#[test]
fn an_overflowing_guard_is_a_model_error_on_both_engines() {
    let net = tck("system:s
event:a
int:1:0:20:0:n
int:1:-9223372036854775808:9223372036854775807:3:w
process:P
location:P:l0{initial:}
location:P:l1
edge:P:l0:l0:a{provided: n < 20 : do: n = n + 1; w = w * 8}
edge:P:l0:l1:a{provided: w * 16 > 5}
");
    // `w = 3 * 8^n`, and `w * 16` leaves `i64` at `n = 20`.
    both(
        &net,
        "E<> P.l1 and n == 30",
        Expect::Fault(FaultKind::Overflow, 20),
    );
    both(&net, "E<> n == 2", Expect::Fault(FaultKind::Overflow, 20));
    compared(&net, &["A[] n < 20"]);
}

fn uppaal(declaration: &str, templates: &str, system: &str) -> Network {
    let xml = format!(
        "<?xml version=\"1.0\" encoding=\"utf-8\"?><nta><declaration>{declaration}</declaration>\
         {templates}<system>{system}</system></nta>"
    );
    model(Format::Uppaal, &xml)
}

/// UPPAAL's widest range, written as a constant expression.
#[test]
fn a_uppaal_range_over_all_of_i64_is_exact() {
    let net = uppaal(
        "int[-9223372036854775807 - 1, 9223372036854775807] v;",
        "<template><name>P</name><location id=\"a\"><name>A</name></location>\
         <location id=\"b\"><name>B</name></location><init ref=\"a\"/>\
         <transition><source ref=\"a\"/><target ref=\"b\"/>\
         <label kind=\"assignment\">v = -9223372036854775807 - 1</label></transition>\
         <transition><source ref=\"b\"/><target ref=\"b\"/>\
         <label kind=\"assignment\">v = v * 2</label></transition></template>",
        "system P;",
    );
    both(
        &net,
        "E<> v == -9223372036854775807 - 1",
        Expect::Fault(FaultKind::Overflow, 1),
    );
    both(&net, "A[] v <= 0", Expect::Fault(FaultKind::Overflow, 1));
}

/// A receiver of a broadcast per template instance, 17 of them: the
/// symbolic relation leaves each one's part to the state (its ready edge,
/// or none) instead of a partition per subset of receivers.
#[test]
fn a_broadcast_to_seventeen_receivers_is_checked_by_both_engines() {
    let receivers: Vec<String> = (0..17).map(|i| format!("R{i}")).collect();
    let instances: String = receivers
        .iter()
        .enumerate()
        .map(|(i, r)| format!("{r} = R({i}); "))
        .collect();
    let net = uppaal(
        "broadcast chan go; int[0,20] n;",
        "<template><name>S</name><location id=\"a\"><name>A</name></location>\
         <location id=\"b\"><name>B</name></location><init ref=\"a\"/>\
         <transition><source ref=\"a\"/><target ref=\"b\"/>\
         <label kind=\"synchronisation\">go!</label></transition>\
         <transition><source ref=\"b\"/><target ref=\"a\"/>\
         <label kind=\"guard\">n &lt; 20</label></transition></template>\
         <template><name>R</name><parameter>int id</parameter>\
         <location id=\"w\"><name>W</name></location>\
         <location id=\"g\"><name>G</name><label kind=\"invariant\">n &lt;= 18</label></location>\
         <init ref=\"w\"/>\
         <transition><source ref=\"w\"/><target ref=\"g\"/>\
         <label kind=\"guard\">id % 3 != 0</label><label kind=\"synchronisation\">go?</label>\
         <label kind=\"assignment\">n = n + 1</label></transition>\
         <transition><source ref=\"g\"/><target ref=\"g\"/>\
         <label kind=\"guard\">id % 5 == 1</label><label kind=\"synchronisation\">go?</label>\
         <label kind=\"assignment\">n = n + 1</label></transition></template>",
        &format!("S0 = S(); {instances}system S0, {};", receivers.join(", ")),
    );
    // Ids 1..16 not divisible by 3 receive first (11), then those of them
    // with `id % 5 == 1` (1, 11, 16) again each time.
    both(&net, "E<> n == 11 and S0.B", Expect::Holds(true));
    both(&net, "E<> n == 14", Expect::Holds(true));
    both(&net, "A[] (n != 12)", Expect::Holds(true));
    // From n = 17 a broadcast would make 20, which breaks the invariant of
    // `G` (`n <= 18`): none is enabled.
    compared(
        &net,
        &["E<> n == 17", "A[] not deadlock", "E<> R1.G and R0.W"],
    );
}

/// A select over 70,001 values: one partition per value, within the
/// encoder's capacity.
#[test]
fn a_select_over_seventy_thousand_values_is_checked_by_both_engines() {
    let net = uppaal(
        "int[0,70000] v;",
        "<template><name>P</name><location id=\"a\"><name>A</name></location>\
         <location id=\"b\"><name>B</name></location><init ref=\"a\"/>\
         <transition><source ref=\"a\"/><target ref=\"b\"/>\
         <label kind=\"select\">s : int[0,70000]</label>\
         <label kind=\"assignment\">v = s</label></transition></template>",
        "system P;",
    );
    both(&net, "E<> v == 70000", Expect::Holds(true));
    both(&net, "A[] v <= 69999", Expect::Holds(false));
}

/// An array of a million elements, three of which are ever written.
#[test]
fn an_array_of_a_million_elements_is_checked_by_both_engines() {
    let net = uppaal(
        "int[0,1] a[1000000]; int[0,3] i;",
        "<template><name>P</name><location id=\"a\"><name>A</name></location><init ref=\"a\"/>\
         <transition><source ref=\"a\"/><target ref=\"a\"/>\
         <label kind=\"guard\">i &lt; 3</label>\
         <label kind=\"assignment\">a[i] = 1, i = i + 1</label></transition></template>",
        "system P;",
    );
    both(&net, "E<> a[2] == 1", Expect::Holds(true));
    both(&net, "A[] a[999999] == 0", Expect::Holds(true));
}

/// A conjunction's second side is evaluated even where the first already
/// fails: its atom overflows in a reachable state, which is a model error
/// on both engines. Here time never passes (a committed location), so under
/// time divergence the leads-to holds vacuously and its negation fails at
/// the initial state (the case the differential campaign at the edges found).
#[test]
fn a_faulting_atom_after_a_failing_conjunct_is_a_model_error() {
    let net = tck("system:conjunct\nevent:a\n\
         int:1:4611686018427387903:4611686018427387905:4611686018427387903:n\n\
         int:1:-9223372036854775523:9223372036854775807:0:wide\n\
         process:P\nlocation:P:L0{initial: : committed:}\n\
         edge:P:L0:L0:a{do: wide = n}\n\
         edge:P:L0:L0:a{do: n = 4611686018427387905}\n");
    let q = "(not (P.L0 --> n > 4611686018427387906)) and (n + wide) == 5";
    let f = Formula::parse(&net, q).unwrap();
    for time_divergence in [false, true] {
        let options = Options::new().time_divergence(time_divergence);
        let mut s = SymbolicChecker::with_options(&net, options.clone(), Default::default())
            .expect("symbolic checker");
        let mut e = ExplicitChecker::with_options(&net, options).expect("explicit checker");
        let (se, _) = answer(s.check_formula(q, &f), "symbolic", q);
        let (ee, _) = answer(e.check_formula(q, &f), "explicit", q);
        assert!(
            matches!(ee, Expect::Fault(FaultKind::Overflow, _)),
            "{ee:?}"
        );
        assert_eq!(se, ee, "time divergence {time_divergence}");
    }
}
