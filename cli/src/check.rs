//! The `check` command: every query, a verdict each, as a table or as JSON.

use crate::args::{CheckArgs, Engine};
use crate::load;
use clocksmith::check::{
    BigUint, CheckError, Checker, ExprValue, Options, ProgressObserver, StateSpace, TraceKind,
    Verdict,
};
use clocksmith::ctl::Question;
use clocksmith::explicit::ExplicitChecker;
use clocksmith::model::Network;
use clocksmith::symbolic::{SymbolicChecker, SymbolicOptions};
use indicatif::{ProgressBar, ProgressStyle};
use serde::Serialize;
use serde_json::Value;
use std::process::ExitCode;
use std::time::{Duration, Instant};

/// The JSON object printed with `--json`.
#[derive(Serialize)]
struct Report<'a> {
    model: String,
    engine: Engine,
    /// The states of the space the checks explore (a number, or a decimal
    /// string when it does not fit in 64 bits).
    explored_states: Value,
    /// Which space `explored_states` counts: `active-clocks` (the reduced
    /// space, the default), or `full` with `--full-space`.
    space: StateSpace,
    /// With `--count`: the reachable states of the full space.
    #[serde(skip_serializing_if = "Option::is_none")]
    reachable_states: Option<Value>,
    queries: Vec<QueryReport<'a>>,
}

/// One query's entry: the verdict as the library serialises it
/// ([`Verdict`], feature `serde`: `query`, `holds`, `reachable_states`,
/// `space`, `stats`, with `--trace` its `trace`, for a value query its
/// `values`), with the time the command measured; or, for a query that
/// could not be checked, `holds: null` and the `error`.
#[derive(Serialize)]
struct QueryReport<'a> {
    #[serde(skip_serializing_if = "Option::is_none")]
    query: Option<&'a str>,
    #[serde(skip_serializing_if = "Option::is_none")]
    holds: Option<Option<bool>>,
    seconds: f64,
    #[serde(skip_serializing_if = "Option::is_none")]
    error: Option<&'a str>,
    #[serde(flatten, skip_serializing_if = "Option::is_none")]
    verdict: Option<&'a Verdict>,
}

/// The state counts of a run.
struct Counts {
    /// The states of the space the checks explore.
    explored: BigUint,
    /// Which space that is.
    space: StateSpace,
    /// With `--count`: the full space's.
    reachable: Option<BigUint>,
}

/// What checking one query gave: a verdict (of a formula, or a value
/// query's values), or why there is none.
enum Outcome {
    Verdict(Box<Verdict>),
    Error(String),
}

pub(crate) fn run(args: &CheckArgs) -> Result<ExitCode, String> {
    let (model, _) = load::read(&args.input)?;
    let net = &model.network;
    let queries = load::queries(&args.queries, &model);
    // Every query is parsed and resolved before any state space is built:
    // a misspelled `-q` costs nothing. The file's queries that do not parse
    // are reported with the others.
    let questions = parse_all(net, &queries)?;
    let progress = Progress::new();

    let mut checker = make_checker(args, net, progress.observer()).map_err(|e| e.to_string())?;
    progress.say("explored states");
    let explored = checker.explored_states().map_err(|e| e.to_string())?;
    let reachable = if args.count {
        progress.say("reachable states of the full space");
        Some(checker.reachable_states().map_err(|e| e.to_string())?)
    } else {
        None
    };
    let counts = Counts {
        explored: explored.0,
        space: explored.1,
        reachable,
    };

    let mut results = Vec::new();
    for (i, (query, question)) in queries.iter().zip(&questions).enumerate() {
        let text = &query.text;
        progress.say(&format!("query {}/{}: {text}", i + 1, queries.len()));
        let start = Instant::now();
        let answer = match question {
            Err(why) => {
                results.push((text.clone(), Outcome::Error(why.clone()), 0.0));
                continue;
            }
            Ok(Question::Formula(f)) => checker.check_formula(text, f),
            Ok(Question::Value(q)) => checker.check_value(text, q),
        };
        let outcome = match answer {
            Ok(v) => Outcome::Verdict(Box::new(without_traces(v, args.trace))),
            Err(e) => Outcome::Error(e.to_string()),
        };
        results.push((text.clone(), outcome, start.elapsed().as_secs_f64()));
    }
    progress.done();

    if args.json {
        print_json(args, &counts, &results)?;
    } else {
        print_table(args, &counts, &results);
    }
    let failed = results.iter().any(|(_, o, _)| match o {
        Outcome::Verdict(v) => !v.is_value() && !v.holds,
        Outcome::Error(_) => false,
    });
    let erred = results
        .iter()
        .any(|(_, o, _)| matches!(o, Outcome::Error(_)));
    Ok(if erred {
        ExitCode::from(2)
    } else if failed {
        ExitCode::from(1)
    } else {
        ExitCode::SUCCESS
    })
}

fn make_checker<'n>(
    args: &CheckArgs,
    net: &'n Network,
    observer: ProgressObserver,
) -> Result<Box<dyn Checker + 'n>, CheckError> {
    let mut options = Options::new()
        .time_divergence(args.time_divergence)
        .active_clocks(!args.full_space);
    options.progress = Some(observer);
    if let Some(s) = args.timeout {
        // A timeout too large (or infinite) to represent means none.
        if let Ok(d) = Duration::try_from_secs_f64(s.max(0.0)) {
            options = options.timeout(d);
        }
    }
    if let Some(n) = args.max_states {
        options = options.max_states(n);
    }
    if let Some(n) = args.max_nodes {
        options = options.max_nodes(n);
    }
    Ok(match args.engine {
        Engine::Explicit => Box::new(ExplicitChecker::with_options(net, options)?),
        Engine::Symbolic => {
            let mut symbolic = SymbolicOptions::default();
            if let Some(r) = args.reachability {
                symbolic = symbolic.reachability(r.into());
            }
            if let Some(n) = args.threads {
                symbolic = symbolic.threads(n);
            }
            if let Some(n) = args.cache {
                // At most 2^30 (the parser's range), which fits a usize.
                symbolic = symbolic.cache_capacity(usize::try_from(n).unwrap_or(usize::MAX));
            }
            Box::new(SymbolicChecker::with_options(net, options, symbolic)?)
        }
    })
}

/// Each query parsed and resolved, or why it cannot be checked; an error
/// for a query of the command line that does not parse.
fn parse_all(
    net: &Network,
    queries: &[load::Query],
) -> Result<Vec<Result<Question, String>>, String> {
    queries
        .iter()
        .map(|q| match &q.problem {
            Some(why) => Ok(Err(why.clone())),
            None => match Question::parse(net, &q.text) {
                Ok(question) => Ok(Ok(question)),
                Err(e) if q.given => Err(format!("bad query `{}`: {e}", q.text)),
                Err(e) => Ok(Err(format!("bad query: {e}"))),
            },
        })
        .collect()
}

/// `v` without its traces unless they are to be shown: the JSON of a
/// verdict carries the traces it holds.
fn without_traces(mut v: Verdict, keep: bool) -> Verdict {
    if !keep {
        v.trace = None;
        for value in &mut v.values {
            value.witness = None;
        }
    }
    v
}

fn print_table(args: &CheckArgs, counts: &Counts, results: &[(String, Outcome, f64)]) {
    let of = match counts.space {
        StateSpace::ActiveClocks => " (active-clock reduced space)",
        StateSpace::Full => " (full space)",
    };
    println!(
        "{}: {} explored states{of}",
        args.input.model.display(),
        counts.explored
    );
    if let Some(n) = &counts.reachable {
        println!("{n} reachable states in the full space");
    }
    if results.is_empty() {
        println!("no queries: the file has none and none were given with -q");
    }
    for (text, outcome, seconds) in results {
        let v = match outcome {
            Outcome::Verdict(v) => v,
            Outcome::Error(message) => {
                println!("  error  {seconds:>8.3} s  {text}");
                print!("{}", indent(message));
                continue;
            }
        };
        // An answer read off sets kept from earlier queries took no time
        // of its own worth showing.
        let time = if v.stats.cached {
            format!("{:>10}", "cached")
        } else {
            format!("{seconds:>8.3} s")
        };
        if v.is_value() {
            let shown: Vec<String> = v.values.iter().map(ExprValue::to_string).collect();
            println!("  value  {time}  {text}  [{}]", shown.join(", "));
            for value in &v.values {
                if let Some(table) = value.witness_table().filter(|_| value.witness.is_some()) {
                    println!("    witness of {value}:");
                    print!("{}", indent(table));
                }
            }
        } else {
            let word = if v.holds { "holds" } else { "FAILS" };
            println!("  {word:<6} {time}  {text}");
            if let (Some((kind, _)), Some(table)) = (&v.trace, v.trace_table()) {
                println!("    {}:", kind_name(*kind));
                print!("{}", indent(table));
            }
        }
    }
}

fn print_json(
    args: &CheckArgs,
    counts: &Counts,
    results: &[(String, Outcome, f64)],
) -> Result<(), String> {
    let queries = results
        .iter()
        .map(|(text, outcome, seconds)| match outcome {
            Outcome::Verdict(v) => QueryReport {
                query: None,
                holds: None,
                seconds: *seconds,
                error: None,
                verdict: Some(v),
            },
            Outcome::Error(message) => QueryReport {
                query: Some(text),
                holds: Some(None),
                seconds: *seconds,
                error: Some(message),
                verdict: None,
            },
        })
        .collect();
    let report = Report {
        model: args.input.model.display().to_string(),
        engine: args.engine,
        explored_states: count_value(&counts.explored),
        space: counts.space,
        reachable_states: counts.reachable.as_ref().map(count_value),
        queries,
    };
    let text = serde_json::to_string(&report).map_err(|e| e.to_string())?;
    println!("{text}");
    Ok(())
}

/// A count as a JSON number, or a decimal string beyond 64 bits.
fn count_value(n: &BigUint) -> Value {
    match u64::try_from(n) {
        Ok(n) => Value::from(n),
        Err(_) => Value::from(n.to_string()),
    }
}

fn kind_name(kind: TraceKind) -> &'static str {
    match kind {
        TraceKind::Witness => "witness",
        TraceKind::Counterexample => "counterexample",
    }
}

fn indent(text: &str) -> String {
    text.lines().map(|l| format!("      {l}\n")).collect()
}

/// A spinner on stderr saying what is being checked and, during a long
/// check, how far the engine has got (its layer, frontier and live nodes),
/// with the time elapsed; shown only on a terminal.
struct Progress(ProgressBar);

impl Progress {
    /// The spinner goes to stderr, so stdout stays a table or a single JSON
    /// object; indicatif draws nothing when stderr is not a terminal.
    fn new() -> Progress {
        let bar = ProgressBar::new_spinner();
        bar.set_style(
            ProgressStyle::with_template("{spinner} {elapsed:>4} {prefix} {msg}")
                .unwrap_or_else(|_| ProgressStyle::default_spinner()),
        );
        bar.enable_steady_tick(Duration::from_millis(120));
        Progress(bar)
    }

    /// What the command is at: a count, or a query.
    fn say(&self, what: &str) {
        self.0.set_prefix(what.to_string());
        self.0.set_message("");
    }

    /// An observer showing the engine's progress after what `say` said.
    fn observer(&self) -> ProgressObserver {
        let bar = self.0.clone();
        ProgressObserver::new(move |p| {
            bar.set_message(format!(
                "({p}, {:.1} s in this step)",
                p.elapsed.as_secs_f64()
            ))
        })
    }

    fn done(&self) {
        self.0.finish_and_clear();
    }
}
