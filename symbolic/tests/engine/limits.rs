//! Work limits hold wherever work grows: while a model is encoded, while
//! one update's function runs, while a `select` is enumerated, and across
//! the checks of a run sharing one deadline. Each limit is asked small
//! (a fraction of a second) and the test allows generous slack, so that a
//! loaded machine does not make it fail.

use clocksmith_symbolic::check::{CheckError, Checker, Deadline, Limit, Options};
use clocksmith_symbolic::explicit::ExplicitChecker;
use clocksmith_symbolic::format::uppaal;
use clocksmith_symbolic::model::Network;
use clocksmith_symbolic::symbolic::{SymbolicChecker, SymbolicOptions};
use std::time::{Duration, Instant};

/// The limit asked in these tests.
const LIMIT: Duration = Duration::from_millis(300);
/// The longest a check may take to stop at [`LIMIT`] (the measure is the
/// limit plus one second; a loaded machine gets more).
const SLACK: Duration = Duration::from_secs(10);

/// A one-process network whose only edge runs `update`, declared after
/// `declarations`, with the select `select` (may be empty).
fn network(declarations: &str, select: &str, update: &str) -> Network {
    let select = if select.is_empty() {
        String::new()
    } else {
        format!(r#"<label kind="select">{select}</label>"#)
    };
    let xml = format!(
        r#"<nta><declaration>{declarations}</declaration>
<template><name>P</name><location id="a"><name>A</name></location><init ref="a"/>
<transition><source ref="a"/><target ref="a"/>{select}<label kind="assignment">{update}</label></transition>
</template><system>system P;</system></nta>"#
    );
    uppaal::import(&xml).unwrap().network
}

/// A function that loops about 10^9 times: far beyond any limit here.
fn long_loop() -> Network {
    network(
        "int x; int f(int n) { int s = 0; int i; int j; \
         for (i = 0; i &lt; 1000000; i++) { for (j = 0; j &lt; 1000; j++) { s = (s + i * j) % 7; } } \
         return s; }",
        "",
        "x = f(x)",
    )
}

/// Calls nested three deep, a thousand each: 10^9 calls.
fn many_calls() -> Network {
    network(
        "int x; int g0(int n) { return (n * 3 + 1) % 7; } \
         int g1(int n) { int s = 0; int i; for (i = 0; i &lt; 1000; i++) s = (s + g0(n + i)) % 7; return s; } \
         int g2(int n) { int s = 0; int i; for (i = 0; i &lt; 1000; i++) s = (s + g1(n + i)) % 7; return s; } \
         int g3(int n) { int s = 0; int i; for (i = 0; i &lt; 1000; i++) s = (s + g2(n + i)) % 7; return s; }",
        "",
        "x = g3(x)",
    )
}

/// `r` is the timeout, reached within the slack of `start`.
fn timed_out<T: std::fmt::Debug>(r: Result<T, CheckError>, start: Instant, what: &str) {
    let took = start.elapsed();
    assert!(
        matches!(
            r,
            Err(CheckError::Limit {
                limit: Limit::Timeout(_),
                ..
            })
        ),
        "{what}: {r:?}"
    );
    assert!(took < SLACK, "{what}: stopped after {took:?}");
}

fn explicit_count(net: &Network, options: Options) -> Result<u64, CheckError> {
    let mut c = ExplicitChecker::with_options(net, options)?;
    Ok(u64::try_from(&c.reachable_states()?).unwrap_or(u64::MAX))
}

fn symbolic_count(net: &Network, options: Options) -> Result<u64, CheckError> {
    let mut c = SymbolicChecker::with_options(net, options, SymbolicOptions::new())?;
    Ok(u64::try_from(&c.reachable_states()?).unwrap_or(u64::MAX))
}

#[test]
fn a_long_loop_in_a_function_stops_at_the_timeout_on_both_engines() {
    for net in [long_loop(), many_calls()] {
        let start = Instant::now();
        timed_out(
            explicit_count(&net, Options::new().timeout(LIMIT)),
            start,
            "explicit",
        );
        // The symbolic engine meets the loop while encoding the update.
        let start = Instant::now();
        timed_out(
            symbolic_count(&net, Options::new().timeout(LIMIT)),
            start,
            "symbolic",
        );
    }
}

#[test]
fn encoding_a_large_product_stops_at_the_timeout() {
    // 32-bit products of 32-bit variables: a large encoding.
    let net = network(
        "int[0,65535] x; int[0,65535] y; int z;",
        "",
        "z = (x * y) % 30000, x = (x * x + y) % 65536, y = (y * x + 7) % 65536",
    );
    let start = Instant::now();
    let r = symbolic_count(&net, Options::new().timeout(LIMIT));
    match r {
        // Done within the limit on a fast machine: then the count is right.
        Ok(n) => assert!(n > 0),
        Err(e) => timed_out(Err::<(), _>(e), start, "symbolic"),
    }
    assert!(start.elapsed() < SLACK);
}

#[test]
fn a_select_over_two_to_the_31_values_stops_at_the_limit() {
    let net = network("int[0,2147483647] x;", "i : int[0,2147483646]", "x = i");
    let start = Instant::now();
    timed_out(
        explicit_count(&net, Options::new().timeout(LIMIT)),
        start,
        "explicit",
    );
}

#[test]
fn one_deadline_bounds_every_check_of_a_run() {
    let net = long_loop();
    let run = Deadline::after(LIMIT).unwrap();
    // Each check alone would have an hour.
    let options = Options::new()
        .timeout(Duration::from_secs(3600))
        .deadline(run);
    let start = Instant::now();
    timed_out(explicit_count(&net, options.clone()), start, "first");
    // The run's deadline is past: the next check stops at once.
    let again = Instant::now();
    timed_out(explicit_count(&net, options), again, "second");
    assert!(again.elapsed() < Duration::from_secs(2));
}

#[test]
fn a_memory_limit_below_the_process_stops_a_check() {
    // /proc is where the resident memory is read; elsewhere no limit holds.
    if !std::path::Path::new("/proc/self/statm").exists() {
        return;
    }
    let r = explicit_count(&long_loop(), Options::new().max_memory(1));
    assert!(
        matches!(
            r,
            Err(CheckError::Limit {
                limit: Limit::ResidentMemory(1),
                ..
            })
        ),
        "{r:?}"
    );
}
