//! Goal-directed checks against the full check, in the same run: a model
//! file's queries (or the ones given) checked by a fresh symbolic checker
//! per run, once with every verdict computed inside the whole reachable set
//! (without [`Options::goal_directed`]) and once per goal-directed search
//! ([`GoalSearch`], the default `Auto` first). Prints one JSON object per
//! search with the median CPU seconds over the runs (wall seconds where
//! the CPU time is not known), its ratio to the full check's, which side
//! answered each query, and whether the explored states were counted; the
//! verdicts must agree. The options are the command line's defaults (the
//! active-clock reduction, the reachability strategy chosen for the model)
//! unless flags say otherwise.
//!
//! ```text
//! cargo run -p clocksmith-symbolic --release --example goal_bench -- \
//!   FILE [--runs R] [--full-space] [--reachability bfs|chaining|delay-closed] [QUERY...]
//! ```

use clocksmith_symbolic::check::{Checker, Options};
use clocksmith_symbolic::ctl::Formula;
use clocksmith_symbolic::format;
use clocksmith_symbolic::symbolic::{GoalSearch, Reachability, SymbolicChecker, SymbolicOptions};
use std::time::Instant;

struct Args {
    file: String,
    runs: usize,
    full_space: bool,
    reachability: Option<Reachability>,
    queries: Vec<String>,
}

fn args() -> Result<Args, String> {
    let mut it = std::env::args().skip(1);
    let mut a = Args {
        file: String::new(),
        runs: 3,
        full_space: false,
        reachability: None,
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
            "--full-space" => a.full_space = true,
            "--reachability" => {
                a.reachability = match it.next().as_deref() {
                    Some("bfs") => Some(Reachability::Bfs),
                    Some("chaining") => Some(Reachability::Chaining),
                    Some("delay-closed") => Some(Reachability::DelayClosed),
                    _ => return Err("--reachability bfs|chaining|delay-closed".into()),
                }
            }
            _ if a.file.is_empty() => a.file = s,
            _ => a.queries.push(s),
        }
    }
    if a.file.is_empty() {
        return Err(
            "usage: goal_bench FILE [--runs R] [--full-space] [--reachability S] [QUERY...]".into(),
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
        Some(GoalSearch::Auto),
        Some(GoalSearch::Interleaved),
        Some(GoalSearch::Forward),
        Some(GoalSearch::Backward),
    ];
    let mut full_seconds = None;
    let mut full_verdicts = None;
    for search in searches {
        let options = Options::new()
            .active_clocks(!a.full_space)
            .goal_directed(search.is_some());
        let mut symbolic = SymbolicOptions::new().goal(search.unwrap_or(GoalSearch::Full));
        if let Some(r) = a.reachability {
            symbolic = symbolic.reachability(r);
        }
        let mut times = Vec::new();
        let mut verdicts = Vec::new();
        let mut sides = Vec::new();
        let mut counted = false;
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
            // As the command line reports it: only if the set is known.
            counted = c
                .known_explored_states()
                .map_err(|e| e.to_string())?
                .is_some();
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
            "{{\"file\": {:?}, \"search\": \"{}\", \"runs\": {}, \"median_cpu_seconds\": {seconds:.3}, \"ratio_to_full\": {:.3}, \"holds\": {verdicts:?}, \"answered_by\": {sides:?}, \"explored_counted\": {counted}}}",
            a.file,
            search.map_or("full".to_string(), |s| format!("{s:?}")),
            a.runs,
            seconds / base,
        );
    }
    Ok(())
}
