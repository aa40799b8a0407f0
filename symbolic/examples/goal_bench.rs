//! Goal-directed checks against the full check, in the same run: a model
//! file's queries (or the ones given) checked by a fresh symbolic checker
//! per run, once with every verdict computed inside the whole reachable set
//! (as without [`Options::goal_directed`]) and once per goal-directed
//! search ([`GoalSearch`]). Prints one JSON object per search with the
//! median CPU seconds over the runs (wall seconds where the CPU time is not known), its ratio to the full check's, and which
//! side answered each query; the verdicts must agree.
//!
//! ```text
//! cargo run -p clocksmith-symbolic --release --example goal_bench -- \
//!   FILE [--runs R] [--active-clocks] [--reachability bfs|chaining|delay-closed] [QUERY...]
//! ```

use clocksmith_symbolic::check::{Checker, Options};
use clocksmith_symbolic::ctl::Formula;
use clocksmith_symbolic::format;
use clocksmith_symbolic::symbolic::{GoalSearch, Reachability, SymbolicChecker, SymbolicOptions};
use std::time::Instant;

struct Args {
    file: String,
    runs: usize,
    active_clocks: bool,
    reachability: Reachability,
    queries: Vec<String>,
}

fn args() -> Result<Args, String> {
    let mut it = std::env::args().skip(1);
    let mut a = Args {
        file: String::new(),
        runs: 3,
        active_clocks: false,
        reachability: Reachability::Bfs,
        queries: Vec::new(),
    };
    while let Some(s) = it.next() {
        match s.as_str() {
            "--runs" => {
                a.runs = it
                    .next()
                    .and_then(|v| v.parse().ok())
                    .ok_or("--runs takes a number")?
            }
            "--active-clocks" => a.active_clocks = true,
            "--reachability" => {
                a.reachability = match it.next().as_deref() {
                    Some("bfs") => Reachability::Bfs,
                    Some("chaining") => Reachability::Chaining,
                    Some("delay-closed") => Reachability::DelayClosed,
                    _ => return Err("--reachability bfs|chaining|delay-closed".into()),
                }
            }
            _ if a.file.is_empty() => a.file = s,
            _ => a.queries.push(s),
        }
    }
    if a.file.is_empty() {
        return Err(
            "usage: goal_bench FILE [--runs R] [--active-clocks] [--reachability S] [QUERY...]"
                .into(),
        );
    }
    Ok(a)
}

/// CPU seconds of this process so far (Linux: `/proc/self/stat`, in
/// clock ticks of 1/100 s), or `None` elsewhere.
fn cpu_seconds() -> Option<f64> {
    let stat = std::fs::read_to_string("/proc/self/stat").ok()?;
    // The fields after the command name, which is in parentheses.
    let rest = stat.rsplit_once(')')?.1;
    let fields: Vec<&str> = rest.split_whitespace().collect();
    let user: f64 = fields.get(11)?.parse().ok()?;
    let system: f64 = fields.get(12)?.parse().ok()?;
    Some((user + system) / 100.0)
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn main() -> Result<(), String> {
    let a = args()?;
    let path = std::path::Path::new(&a.file);
    let text = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", a.file))?;
    let fmt = format::Format::detect(path, &text).ok_or("unknown model format")?;
    let model = format::import(fmt, &text).map_err(|e| e.to_string())?;
    let net = model.network;
    let texts: Vec<String> = if a.queries.is_empty() {
        model
            .queries
            .iter()
            .filter(|q| q.is_checkable())
            .map(|q| q.text.clone())
            .collect()
    } else {
        a.queries.clone()
    };
    let queries: Vec<(String, Formula)> = texts
        .iter()
        .filter_map(|t| Formula::parse(&net, t).ok().map(|f| (t.clone(), f)))
        .collect();
    let searches = [
        None,
        Some(GoalSearch::Interleaved),
        Some(GoalSearch::Forward),
        Some(GoalSearch::Backward),
    ];
    let mut full_seconds = None;
    let mut full_verdicts = None;
    for search in searches {
        let options = Options::new()
            .active_clocks(a.active_clocks)
            .goal_directed(search.is_some());
        let symbolic = SymbolicOptions::new()
            .reachability(a.reachability)
            .goal(search.unwrap_or(GoalSearch::Full));
        let mut times = Vec::new();
        let mut verdicts = Vec::new();
        let mut sides = Vec::new();
        for _ in 0..a.runs {
            let start = Instant::now();
            let cpu = cpu_seconds();
            let mut c = SymbolicChecker::with_options(&net, options.clone(), symbolic.clone())
                .map_err(|e| e.to_string())?;
            verdicts.clear();
            sides.clear();
            for (t, f) in &queries {
                let v = c.check_formula(t, f).map_err(|e| format!("{t}: {e}"))?;
                verdicts.push(v.holds);
                sides.push(format!("{:?}", v.stats.direction));
            }
            times.push(match (cpu, cpu_seconds()) {
                (Some(a), Some(b)) => b - a,
                _ => start.elapsed().as_secs_f64(),
            });
        }
        let seconds = median(times);
        if let Some(full) = &full_verdicts {
            if *full != verdicts {
                return Err(format!("{search:?}: verdicts differ from the full check's"));
            }
        } else {
            full_verdicts = Some(verdicts.clone());
        }
        let base = *full_seconds.get_or_insert(seconds);
        println!(
            "{{\"file\": {:?}, \"search\": \"{}\", \"runs\": {}, \"median_cpu_seconds\": {seconds:.3}, \"ratio_to_full\": {:.3}, \"holds\": {verdicts:?}, \"answered_by\": {sides:?}}}",
            a.file,
            search.map_or("full".to_string(), |s| format!("{s:?}")),
            a.runs,
            seconds / base,
        );
    }
    Ok(())
}
