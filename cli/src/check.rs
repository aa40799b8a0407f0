//! The `check` command: every query, a verdict each, as a table or as JSON.

use crate::args::{CheckArgs, Engine};
use crate::load;
use clocksmith::check::{
    BigUint, CheckError, Checker, Deadline, ExprValue, Options, StateSpace, TraceKind, ValueBound,
};
use clocksmith::ctl::Question;
use clocksmith::explicit::ExplicitChecker;
use clocksmith::model::Network;
use clocksmith::semantics::{State, Trace};
use clocksmith::symbolic::{SymbolicChecker, SymbolicOptions};
use indicatif::{ProgressBar, ProgressStyle};
use serde::Serialize;
use serde_json::{Map, Value};
use std::fmt::Write as _;
use std::process::ExitCode;
use std::sync::mpsc::{self, RecvTimeoutError};
use std::sync::{Mutex, MutexGuard};
use std::time::{Duration, Instant};

/// The JSON object printed with `--json`.
#[derive(Serialize)]
struct Report {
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
    space: &'static str,
    /// With `--count`: the reachable states of the full space.
    #[serde(skip_serializing_if = "Option::is_none")]
    reachable_states: Option<Value>,
    queries: Vec<QueryReport>,
}

#[derive(Serialize)]
struct QueryReport {
    query: String,
    /// `null` when the query could not be checked (see `error`).
    holds: Option<bool>,
    seconds: f64,
    #[serde(skip_serializing_if = "Option::is_none")]
    error: Option<String>,
    #[serde(skip_serializing_if = "Option::is_none")]
    trace: Option<TraceReport>,
    /// A value query's values, one per expression.
    #[serde(skip_serializing_if = "Option::is_none")]
    value: Option<Vec<ValueReport>>,
}

/// One expression's value: `value` is `null` when no reachable state
/// satisfies the condition; `exact` is false for a clock at its cap, whose
/// values there are only known to be at least `value`.
#[derive(Serialize)]
struct ValueReport {
    expr: String,
    value: Option<i64>,
    exact: bool,
    #[serde(skip_serializing_if = "Option::is_none")]
    trace: Option<TraceReport>,
}

#[derive(Serialize)]
struct TraceReport {
    /// `witness` or `counterexample`.
    kind: &'static str,
    /// Index into `states` of the state a lasso returns to.
    loop_start: Option<usize>,
    /// The initial state first; each later state with the transition into it.
    states: Vec<StepReport>,
}

#[derive(Serialize)]
struct StepReport {
    #[serde(skip_serializing_if = "Option::is_none")]
    transition: Option<String>,
    state: Map<String, Value>,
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

/// What checking one query gave.
enum Outcome {
    Verdict {
        holds: bool,
        trace: Option<(TraceKind, Trace)>,
    },
    /// A value query's answer.
    Values(Vec<ExprValue>),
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
                    out_of_time(args, net, queries, results, d);
                }
            });
        }
        let code = check_all(args, net, &queries, deadline, &results);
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
    deadline: Option<Deadline>,
    results: &Mutex<Results>,
) -> Result<ExitCode, String> {
    let progress = Progress::new();
    let built = make_checker(args, net, deadline).and_then(|mut checker| {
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
            let why = explain(net, &e);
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
            report(args, net, &counts, &r.done)?;
            return Ok(ExitCode::from(2));
        }
    };
    for (i, query) in queries.iter().enumerate() {
        let text = &query.text;
        progress.say(&format!("query {}/{}: {text}", i + 1, queries.len()));
        let start = Instant::now();
        let outcome = match &query.problem {
            Some(why) => Outcome::Error(why.clone()),
            None => check_one(&mut *checker, net, text),
        };
        let seconds = start.elapsed().as_secs_f64();
        lock(results).done.push((text.clone(), outcome, seconds));
    }
    // Counted where the queries computed the reachable set (or `--count`
    // did): goal-directed checks may have answered without it. A model
    // error found with the set is the queries' error already.
    let explored = checker.known_explored_states().unwrap_or(None);
    let space = explored.as_ref().map_or_else(|| space_of(args), |(_, s)| *s);
    let counts = Counts {
        explored: explored.map(|(n, _)| n),
        space,
        reachable,
    };
    progress.done();
    let mut r = lock(results);
    r.reported = true;
    report(args, net, &counts, &r.done)?;
    let failed = r
        .done
        .iter()
        .any(|(_, o, _)| matches!(o, Outcome::Verdict { holds: false, .. }));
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

/// One query's outcome.
fn check_one(checker: &mut dyn Checker, net: &Network, text: &str) -> Outcome {
    match Question::parse(net, text) {
        Err(e) => Outcome::Error(format!("bad query: {e}")),
        Ok(Question::Formula(f)) => match checker.check_formula(text, &f) {
            Ok(v) => Outcome::Verdict {
                holds: v.holds,
                trace: v.trace,
            },
            Err(e) => Outcome::Error(explain(net, &e)),
        },
        Ok(Question::Value(q)) => match checker.check_value(text, &q) {
            Ok(v) => Outcome::Values(v.values),
            Err(e) => Outcome::Error(explain(net, &e)),
        },
    }
}

/// The watchdog's report, when the run is past its deadline and a check has
/// not stopped: the verdicts so far, the other queries with the timeout as
/// their error; then the process ends with status 2.
fn out_of_time(
    args: &CheckArgs,
    net: &Network,
    queries: &[load::Query],
    results: &Mutex<Results>,
    d: Deadline,
) {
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
        report(args, net, &counts, &r.done)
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
    net: &Network,
    counts: &Counts,
    results: &[(String, Outcome, f64)],
) -> Result<(), String> {
    let text = if args.json {
        json_text(args, net, counts, results)?
    } else {
        table_text(args, net, counts, results)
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
) -> Result<Box<dyn Checker + 'n>, CheckError> {
    let mut options = Options::new()
        .time_divergence(args.time_divergence)
        .active_clocks(!args.full_space);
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

/// A check error as a message; a model error shows the run that reaches it.
fn explain(net: &Network, e: &CheckError) -> String {
    match e {
        CheckError::Fault(report) => format!(
            "model error: {report}\n{}",
            indent(&report.trace.display(net).to_string())
        ),
        e => e.to_string(),
    }
}

fn table_text(
    args: &CheckArgs,
    net: &Network,
    counts: &Counts,
    results: &[(String, Outcome, f64)],
) -> String {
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
        match outcome {
            Outcome::Verdict { holds, trace } => {
                let word = if *holds { "holds" } else { "FAILS" };
                let _ = writeln!(out, "  {word:<6} {seconds:>8.3} s  {text}");
                if let (true, Some((kind, trace))) = (args.trace, trace) {
                    let _ = writeln!(out, "    {}:", kind_name(*kind));
                    out.push_str(&indent(&trace.display(net).to_string()));
                }
            }
            Outcome::Values(values) => {
                let shown: Vec<String> = values.iter().map(ExprValue::to_string).collect();
                let _ = writeln!(
                    out,
                    "  value  {seconds:>8.3} s  {text}  [{}]",
                    shown.join(", ")
                );
                for v in values.iter().filter(|_| args.trace) {
                    if let Some(trace) = &v.witness {
                        let _ = writeln!(out, "    witness of {v}:");
                        out.push_str(&indent(&trace.display(net).to_string()));
                    }
                }
            }
            Outcome::Error(message) => {
                let _ = writeln!(out, "  error  {seconds:>8.3} s  {text}");
                out.push_str(&indent(message));
            }
        }
    }
    out
}

fn json_text(
    args: &CheckArgs,
    net: &Network,
    counts: &Counts,
    results: &[(String, Outcome, f64)],
) -> Result<String, String> {
    let queries = results
        .iter()
        .map(|(text, outcome, seconds)| match outcome {
            Outcome::Verdict { holds, trace } => QueryReport {
                query: text.clone(),
                holds: Some(*holds),
                seconds: *seconds,
                error: None,
                trace: trace
                    .as_ref()
                    .filter(|_| args.trace)
                    .map(|(kind, t)| trace_report(net, *kind, t)),
                value: None,
            },
            Outcome::Values(values) => QueryReport {
                query: text.clone(),
                // Whether some reachable state satisfies the condition.
                holds: Some(values.iter().any(|v| v.bound.is_some())),
                seconds: *seconds,
                error: None,
                trace: None,
                value: Some(values.iter().map(|v| value_report(args, net, v)).collect()),
            },
            Outcome::Error(message) => QueryReport {
                query: text.clone(),
                holds: None,
                seconds: *seconds,
                error: Some(message.clone()),
                trace: None,
                value: None,
            },
        })
        .collect();
    let report = Report {
        model: args.input.model.display().to_string(),
        engine: args.engine,
        explored_states: counts.explored.as_ref().map_or(Value::Null, count_value),
        space: space_name(counts.space),
        reachable_states: counts.reachable.as_ref().map(count_value),
        queries,
    };
    let text = serde_json::to_string(&report).map_err(|e| e.to_string())?;
    Ok(text + "\n")
}

fn value_report(args: &CheckArgs, net: &Network, v: &ExprValue) -> ValueReport {
    let (value, exact) = match v.bound {
        Some(ValueBound::Exact(n)) => (Some(n), true),
        Some(ValueBound::AtLeast(n)) => (Some(n), false),
        None => (None, true),
    };
    ValueReport {
        expr: v.expr.clone(),
        value,
        exact,
        trace: v
            .witness
            .as_ref()
            .filter(|_| args.trace)
            .map(|t| trace_report(net, TraceKind::Witness, t)),
    }
}

/// A count as a JSON number, or a decimal string beyond 64 bits.
fn count_value(n: &BigUint) -> Value {
    match u64::try_from(n) {
        Ok(n) => Value::from(n),
        Err(_) => Value::from(n.to_string()),
    }
}

/// The state space a count is of, as the JSON names it.
fn space_name(space: StateSpace) -> &'static str {
    match space {
        StateSpace::ActiveClocks => "active-clocks",
        StateSpace::Full => "full",
    }
}

fn trace_report(net: &Network, kind: TraceKind, trace: &Trace) -> TraceReport {
    let mut states = vec![StepReport {
        transition: None,
        state: state_map(net, &trace.initial),
    }];
    states.extend(trace.steps.iter().map(|(t, s)| StepReport {
        transition: Some(t.display(net).to_string()),
        state: state_map(net, s),
    }));
    TraceReport {
        kind: kind_name(kind),
        loop_start: trace.loop_start,
        states,
    }
}

/// A state as `{"P1": "req", "id": 1, "P1.x": 0, ...}`: each process's
/// location by its name, then variables (booleans as booleans) and clocks.
fn state_map(net: &Network, s: &State) -> Map<String, Value> {
    let mut m = Map::new();
    for (p, l) in net.processes().iter().zip(&s.locations) {
        m.insert(p.name.clone(), Value::from(p.location(*l).name.clone()));
    }
    for (v, x) in net.vars().iter().zip(&s.vars) {
        let value = match v.ty {
            clocksmith::model::Type::Bool => Value::from(*x != 0),
            clocksmith::model::Type::Int => Value::from(*x),
        };
        m.insert(v.name.clone(), value);
    }
    for (c, x) in net.clocks().iter().zip(&s.clocks) {
        m.insert(c.name.clone(), Value::from(*x));
    }
    m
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

/// A spinner on stderr saying what is being checked, shown only on a terminal.
struct Progress(ProgressBar);

impl Progress {
    /// The spinner goes to stderr, so stdout stays a table or a single JSON
    /// object; indicatif draws nothing when stderr is not a terminal.
    fn new() -> Progress {
        let bar = ProgressBar::new_spinner();
        bar.set_style(
            ProgressStyle::with_template("{spinner} {elapsed:>4} {msg}")
                .unwrap_or_else(|_| ProgressStyle::default_spinner()),
        );
        bar.enable_steady_tick(Duration::from_millis(120));
        Progress(bar)
    }

    fn say(&self, what: &str) {
        self.0.set_message(what.to_string());
    }

    fn done(&self) {
        self.0.finish_and_clear();
    }
}
