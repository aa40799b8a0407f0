//! The `check` command: every query, a verdict each, as a table or as JSON.

use crate::args::{CheckArgs, Engine};
use crate::load;
use clocksmith::check::{
    BigUint, CheckError, Checker, Deadline, ExprValue, Options, ProgressObserver, StateSpace,
    TraceKind, Verdict,
};
use clocksmith::ctl::Question;
use clocksmith::explicit::ExplicitChecker;
use clocksmith::model::Network;
use clocksmith::symbolic::{SymbolicChecker, SymbolicOptions};
use indicatif::{ProgressBar, ProgressStyle};
use serde::Serialize;
use serde_json::Value;
use std::fmt::Write as _;
use std::process::ExitCode;
use std::sync::mpsc::{self, RecvTimeoutError};
use std::sync::{Mutex, MutexGuard};
use std::time::{Duration, Instant};

/// The JSON object printed with `--json`.
#[derive(Serialize)]
struct Report<'a> {
    model: String,
    engine: Engine,
    /// The states of the space the checks explore (a number, or a decimal
    /// string when it does not fit in 64 bits); `null` when the queries
    /// were answered without that space's reachable set (goal-directed
    /// checks, see `--goal`) and `--count` did not ask for it, or when a
    /// limit or an error came first.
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
    /// The states of the space the checks explore, if counted (not when
    /// goal-directed checks answered without them, or a limit or an error
    /// came first).
    explored: Option<BigUint>,
    /// Which space that is.
    space: StateSpace,
    /// With `--count`: the full space's.
    reachable: Option<BigUint>,
}

/// What checking one query gave: a verdict (of a formula, or a value
/// query's values), or why there is none.
pub(crate) enum Outcome {
    Verdict(Box<Verdict>),
    Error(String),
}

/// How long after the run's deadline the watchdog ends the process itself,
/// should a check not have stopped by then (one BDD operation running
/// long, the model still being read).
const WATCHDOG_GRACE: Duration = Duration::from_millis(500);

/// The verdicts so far, shared with the watchdog.
struct Results {
    done: Vec<(String, Outcome, f64)>,
    /// Set once the report is being written: the watchdog then keeps out.
    reported: bool,
}

pub(crate) fn run(args: &CheckArgs) -> Result<ExitCode, String> {
    // One deadline for the whole run, reading the model included.
    let deadline = args.timeout.and_then(seconds).and_then(Deadline::after);
    let (model, _) = load::read(&args.input)?;
    let net = &model.network;
    let queries = load::queries(&args.queries, &model);
    // Every query is parsed and resolved before any state space is built:
    // a misspelled `-q` costs nothing. The file's queries that do not parse
    // are reported with the others.
    let questions = parse_all(net, &queries)?;
    let results = Mutex::new(Results {
        done: Vec::new(),
        reported: false,
    });
    let (finished, stop_watching) = mpsc::channel::<()>();
    std::thread::scope(|scope| {
        if let Some(d) = deadline {
            let (results, queries) = (&results, &queries);
            scope.spawn(move || {
                let wake = d.at + WATCHDOG_GRACE;
                let wait = wake.saturating_duration_since(Instant::now());
                if stop_watching.recv_timeout(wait) == Err(RecvTimeoutError::Timeout) {
                    out_of_time(args, queries, results, d);
                }
            });
        }
        let code = check_all(args, net, &queries, &questions, deadline, &results);
        drop(finished);
        code
    })
}

/// Checks every query and writes the report (holding the results' lock, so
/// the watchdog cannot write another).
fn check_all(
    args: &CheckArgs,
    net: &Network,
    queries: &[load::Query],
    questions: &[Result<Question, String>],
    deadline: Option<Deadline>,
    results: &Mutex<Results>,
) -> Result<ExitCode, String> {
    let progress = Progress::new();
    let built = make_checker(args, net, deadline, progress.observer()).and_then(|mut checker| {
        // A model error is reported before any query, as the count finds it.
        if args.count || queries.is_empty() {
            progress.say("explored states");
            checker.explored_states()?;
        }
        let reachable = if args.count {
            progress.say("reachable states of the full space");
            Some(checker.reachable_states()?)
        } else {
            None
        };
        Ok((checker, reachable))
    });
    let (mut checker, reachable) = match built {
        Ok(c) => c,
        Err(e) => {
            // Without the space no query is answered: each says why.
            let why = explain(&e);
            let mut r = lock(results);
            r.done = queries
                .iter()
                .map(|q| (q.text.clone(), Outcome::Error(why.clone()), 0.0))
                .collect();
            r.reported = true;
            progress.done();
            if !args.json {
                return Err(why);
            }
            let counts = Counts {
                explored: None,
                space: space_of(args),
                reachable: None,
            };
            report(args, &counts, &r.done)?;
            return Ok(ExitCode::from(2));
        }
    };
    for (i, (query, question)) in queries.iter().zip(questions).enumerate() {
        let text = &query.text;
        progress.say(&format!("query {}/{}: {text}", i + 1, queries.len()));
        let start = Instant::now();
        let outcome = match question {
            Err(why) => Outcome::Error(why.clone()),
            Ok(q) => check_one(
                &mut *checker,
                text,
                q,
                args.trace || args.trace_svg.is_some(),
            ),
        };
        let seconds = start.elapsed().as_secs_f64();
        lock(results).done.push((text.clone(), outcome, seconds));
    }
    // Counted where the queries computed the reachable set (or `--count`
    // did): goal-directed checks may have answered without it. A model
    // error found with the set is the queries' error already.
    let explored = checker.known_explored_states().unwrap_or(None);
    let space = explored
        .as_ref()
        .map_or_else(|| space_of(args), |(_, s)| *s);
    let counts = Counts {
        explored: explored.map(|(n, _)| n),
        space,
        reachable,
    };
    progress.done();
    let mut r = lock(results);
    r.reported = true;
    if let Some(path) = &args.trace_svg {
        crate::draw::trace_svgs(path, net, &r.done)?;
    }
    report(args, &counts, &r.done)?;
    let failed = r.done.iter().any(|(_, o, _)| match o {
        Outcome::Verdict(v) => !v.is_value() && !v.holds,
        Outcome::Error(_) => false,
    });
    let erred = r
        .done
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

/// One query's outcome; its traces only if they are to be shown.
fn check_one(checker: &mut dyn Checker, text: &str, question: &Question, traces: bool) -> Outcome {
    let answer = match question {
        Question::Formula(f) => checker.check_formula(text, f),
        Question::Value(q) => checker.check_value(text, q),
    };
    match answer {
        Ok(v) => Outcome::Verdict(Box::new(without_traces(v, traces))),
        Err(e) => Outcome::Error(explain(&e)),
    }
}

/// The watchdog's report, when the run is past its deadline and a check has
/// not stopped: the verdicts so far, the other queries with the timeout as
/// their error; then the process ends with status 2.
fn out_of_time(args: &CheckArgs, queries: &[load::Query], results: &Mutex<Results>, d: Deadline) {
    let mut r = lock(results);
    if r.reported {
        return;
    }
    r.reported = true;
    let why = format!(
        "work limit reached (timeout: {} s) before this query was answered",
        d.timeout.as_secs_f64()
    );
    let answered = r.done.len();
    r.done.extend(
        queries[answered.min(queries.len())..]
            .iter()
            .map(|q| (q.text.clone(), Outcome::Error(why.clone()), 0.0)),
    );
    let outcome = if args.json {
        let counts = Counts {
            explored: None,
            space: space_of(args),
            reachable: None,
        };
        report(args, &counts, &r.done)
    } else {
        Err(why)
    };
    if let Err(message) = outcome {
        crate::fail(&message);
    }
    std::process::exit(2);
}

/// The space the checks explore, as the options choose it.
fn space_of(args: &CheckArgs) -> StateSpace {
    if args.full_space {
        StateSpace::Full
    } else {
        StateSpace::ActiveClocks
    }
}

/// The results, whoever held them last (a panic while holding them leaves
/// them as they were).
fn lock(results: &Mutex<Results>) -> MutexGuard<'_, Results> {
    results
        .lock()
        .unwrap_or_else(|poisoned| poisoned.into_inner())
}

/// Writes the report, as JSON or as a table.
fn report(
    args: &CheckArgs,
    counts: &Counts,
    results: &[(String, Outcome, f64)],
) -> Result<(), String> {
    let text = if args.json {
        json_text(args, counts, results)?
    } else {
        table_text(args, counts, results)
    };
    crate::emit(&text)
}

/// A number of seconds as a duration; `None` for one too large (or
/// infinite) to represent, which means no limit.
fn seconds(s: f64) -> Option<Duration> {
    Duration::try_from_secs_f64(s.max(0.0)).ok()
}

fn make_checker<'n>(
    args: &CheckArgs,
    net: &'n Network,
    deadline: Option<Deadline>,
    observer: ProgressObserver,
) -> Result<Box<dyn Checker + 'n>, CheckError> {
    let mut options = Options::new()
        .time_divergence(args.time_divergence)
        .active_clocks(!args.full_space);
    options.progress = Some(observer);
    if let Some(d) = deadline {
        options = options.deadline(d);
    }
    if let Some(d) = args.query_timeout.and_then(seconds) {
        options = options.timeout(d);
    }
    if let Some(mib) = args.max_memory {
        options = options.max_memory(mib.saturating_mul(1 << 20));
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
            if let Some(g) = args.goal {
                symbolic = symbolic.goal(g.into());
            }
            if let Some(n) = args.cache {
                // At most 2^30 (the parser's range), which fits a usize.
                symbolic = symbolic.cache_capacity(usize::try_from(n).unwrap_or(usize::MAX));
            }
            Box::new(SymbolicChecker::with_options(net, options, symbolic)?)
        }
    })
}

/// A check error as a message (a model error's shows the run that reaches it).
pub(crate) fn explain(e: &CheckError) -> String {
    e.to_string()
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

fn table_text(args: &CheckArgs, counts: &Counts, results: &[(String, Outcome, f64)]) -> String {
    let mut out = String::new();
    let of = match counts.space {
        StateSpace::ActiveClocks => " (active-clock reduced space)",
        StateSpace::Full => " (full space)",
    };
    match &counts.explored {
        Some(n) => {
            let _ = writeln!(
                out,
                "{}: {n} explored states{of}",
                args.input.model.display()
            );
        }
        None => {
            let _ = writeln!(
                out,
                "{}: explored states not counted{of}: the queries were answered by \
                 goal-directed searches, without the whole reachable set (--count counts it)",
                args.input.model.display()
            );
        }
    }
    if let Some(n) = &counts.reachable {
        let _ = writeln!(out, "{n} reachable states in the full space");
    }
    if results.is_empty() {
        let _ = writeln!(
            out,
            "no queries: the file has none and none were given with -q"
        );
    }
    for (text, outcome, seconds) in results {
        let v = match outcome {
            Outcome::Verdict(v) => v,
            Outcome::Error(message) => {
                let _ = writeln!(out, "  error  {seconds:>8.3} s  {text}");
                out.push_str(&indent(message));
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
            let _ = writeln!(out, "  value  {time}  {text}  [{}]", shown.join(", "));
            for value in &v.values {
                if let Some(table) = value.witness_table().filter(|_| value.witness.is_some()) {
                    let _ = writeln!(out, "    witness of {value}:");
                    out.push_str(&indent(table));
                }
            }
        } else {
            let word = if v.holds { "holds" } else { "FAILS" };
            let _ = writeln!(out, "  {word:<6} {time}  {text}");
            if let (Some((kind, _)), Some(table)) = (&v.trace, v.trace_table()) {
                let _ = writeln!(out, "    {}:", kind_name(*kind));
                out.push_str(&indent(table));
            }
        }
    }
    out
}

fn json_text(
    args: &CheckArgs,
    counts: &Counts,
    results: &[(String, Outcome, f64)],
) -> Result<String, String> {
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
        explored_states: counts.explored.as_ref().map_or(Value::Null, count_value),
        space: counts.space,
        reachable_states: counts.reachable.as_ref().map(count_value),
        queries,
    };
    let text = serde_json::to_string(&report).map_err(|e| e.to_string())?;
    Ok(text + "\n")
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
