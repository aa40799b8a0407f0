//! How reading and writing model files scales with their size: the time to
//! import a TChecker file of N `event:` lines, an UPPAAL file of N `int`
//! declarations, and to export a network of N processes to UPPAAL, for
//! each N and its double, the median of several runs. A ratio time(2N) /
//! time(N) near 2 is linear, near 4 quadratic.
//!
//! ```text
//! cargo run -p clocksmith-symbolic --release --example import_scaling -- [--runs R] [N ...]
//! ```
//!
//! N defaults to 5000 and 10000, R to 3. Prints one JSON object per case
//! and size.

use clocksmith_symbolic::format::{tchecker, uppaal};
use clocksmith_symbolic::model::{Network, NetworkBuilder};
use std::fmt::Write as _;
use std::time::Instant;

fn tchecker_events(n: usize) -> String {
    let mut s = String::from("system:s\nprocess:P\nlocation:P:l{initial:}\n");
    for i in 0..n {
        let _ = writeln!(s, "event:e{i}");
    }
    s
}

fn uppaal_ints(n: usize) -> String {
    let mut decls = String::new();
    for i in 0..n {
        let _ = writeln!(decls, "int v{i};");
    }
    format!(
        "<nta><declaration>{decls}</declaration><template><name>P</name>\
         <location id=\"a\"/><init ref=\"a\"/></template><system>system P;</system></nta>"
    )
}

/// `n` processes of one template, each with a clock and an edge.
fn processes(n: usize) -> Network {
    let mut b = NetworkBuilder::new();
    let t = b.template("P");
    t.param("i", 0, n as i64 - 1);
    t.clock("x");
    t.location("a").initial().invariant("x <= 2");
    t.edge("a", "a").guard("x >= 1").update("x = 0");
    b.instances("P");
    b.build().expect("a valid network")
}

/// Makes the work of one case for a size: the input is made first, and
/// only the returned closure is timed.
type MakeCase = dyn Fn(usize) -> Box<dyn FnMut()>;

/// The median of `runs` timings of `f`, in seconds.
fn median(runs: usize, mut f: impl FnMut()) -> f64 {
    let mut times: Vec<f64> = (0..runs)
        .map(|_| {
            let start = Instant::now();
            f();
            start.elapsed().as_secs_f64()
        })
        .collect();
    times.sort_by(f64::total_cmp);
    times[times.len() / 2]
}

fn main() {
    let mut runs = 3;
    let mut sizes = Vec::new();
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        match a.as_str() {
            "--runs" => runs = args.next().and_then(|r| r.parse().ok()).expect("--runs R"),
            n => sizes.push(n.parse::<usize>().expect("a size N")),
        }
    }
    if sizes.is_empty() {
        sizes = vec![5000, 10000];
    }
    for &n in &sizes {
        let (small, large) = (n, 2 * n);
        let cases: [(&str, Box<MakeCase>); 3] = [
            (
                "tchecker_import_events",
                Box::new(|n| {
                    let text = tchecker_events(n);
                    Box::new(move || {
                        tchecker::import(&text).expect("imports");
                    })
                }),
            ),
            (
                "uppaal_import_ints",
                Box::new(|n| {
                    let text = uppaal_ints(n);
                    Box::new(move || {
                        uppaal::import(&text).expect("imports");
                    })
                }),
            ),
            (
                "uppaal_export_processes",
                Box::new(|n| {
                    let net = processes(n);
                    Box::new(move || {
                        uppaal::export(&net, &[]).expect("exports");
                    })
                }),
            ),
        ];
        for (name, make) in &cases {
            let t_small = median(runs, make(small));
            let t_large = median(runs, make(large));
            println!(
                "{{\"case\": \"{name}\", \"n\": {small}, \"seconds\": {t_small:.4}, \
                 \"n2\": {large}, \"seconds2\": {t_large:.4}, \"ratio\": {:.2}}}",
                t_large / t_small
            );
        }
    }
}
