//! The `check` command: every query, a verdict each, as a table or as JSON.

use crate::args::{CheckArgs, Engine};
use crate::load;
use clocksmith::check::{
    BigUint, CheckError, Checker, ExprValue, Options, StateSpace, TraceKind, ValueBound,
};
use clocksmith::ctl::Question;
use clocksmith::explicit::ExplicitChecker;
use clocksmith::model::Network;
use clocksmith::semantics::{State, Trace};
use clocksmith::symbolic::{SymbolicChecker, SymbolicOptions};
use indicatif::{ProgressBar, ProgressStyle};
use serde::Serialize;
use serde_json::{Map, Value};
use std::process::ExitCode;
use std::time::{Duration, Instant};

/// The JSON object printed with `--json`.
#[derive(Serialize)]
struct Report {
    model: String,
    engine: Engine,
    /// The states of the space the checks explore (a number, or a decimal
    /// string when it does not fit in 64 bits).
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
    /// The states of the space the checks explore.
    explored: BigUint,
    /// Which space that is.
    space: StateSpace,
    /// With `--count`: the full space's.
    reachable: Option<BigUint>,
}

/// What checking one query gave.
pub(crate) enum Outcome {
    Verdict {
        holds: bool,
        trace: Option<(TraceKind, Trace)>,
    },
    /// A value query's answer.
    Values(Vec<ExprValue>),
    Error(String),
}

pub(crate) fn run(args: &CheckArgs) -> Result<ExitCode, String> {
    let (model, _) = load::read(&args.input)?;
    let net = &model.network;
    let queries = load::queries(&args.queries, &model);
    let progress = Progress::new();

    let mut checker = make_checker(args, net).map_err(|e| explain(net, &e))?;
    progress.say("explored states");
    let explored = checker.explored_states().map_err(|e| explain(net, &e))?;
    let reachable = if args.count {
        progress.say("reachable states of the full space");
        Some(checker.reachable_states().map_err(|e| explain(net, &e))?)
    } else {
        None
    };
    let counts = Counts {
        explored: explored.0,
        space: explored.1,
        reachable,
    };

    let mut results = Vec::new();
    for (i, query) in queries.iter().enumerate() {
        let text = &query.text;
        progress.say(&format!("query {}/{}: {text}", i + 1, queries.len()));
        let start = Instant::now();
        if let Some(why) = &query.problem {
            results.push((text.clone(), Outcome::Error(why.clone()), 0.0));
            continue;
        }
        let outcome = match Question::parse(net, text) {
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
        };
        results.push((text.clone(), outcome, start.elapsed().as_secs_f64()));
    }
    progress.done();
    if let Some(path) = &args.trace_svg {
        crate::draw::trace_svgs(path, net, &results)?;
    }

    if args.json {
        print_json(args, net, &counts, &results)?;
    } else {
        print_table(args, net, &counts, &results);
    }
    let failed = results
        .iter()
        .any(|(_, o, _)| matches!(o, Outcome::Verdict { holds: false, .. }));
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
) -> Result<Box<dyn Checker + 'n>, CheckError> {
    let mut options = Options::new()
        .time_divergence(args.time_divergence)
        .active_clocks(!args.full_space);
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

/// A check error as a message; a model error shows the run that reaches it.
pub(crate) fn explain(net: &Network, e: &CheckError) -> String {
    match e {
        CheckError::Fault(report) => format!(
            "model error: {report}\n{}",
            indent(&report.trace.display(net).to_string())
        ),
        e => e.to_string(),
    }
}

fn print_table(
    args: &CheckArgs,
    net: &Network,
    counts: &Counts,
    results: &[(String, Outcome, f64)],
) {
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
        match outcome {
            Outcome::Verdict { holds, trace } => {
                let word = if *holds { "holds" } else { "FAILS" };
                println!("  {word:<6} {seconds:>8.3} s  {text}");
                if let (true, Some((kind, trace))) = (args.trace, trace) {
                    println!("    {}:", kind_name(*kind));
                    print!("{}", indent(&trace.display(net).to_string()));
                }
            }
            Outcome::Values(values) => {
                let shown: Vec<String> = values.iter().map(ExprValue::to_string).collect();
                println!("  value  {seconds:>8.3} s  {text}  [{}]", shown.join(", "));
                for v in values.iter().filter(|_| args.trace) {
                    if let Some(trace) = &v.witness {
                        println!("    witness of {v}:");
                        print!("{}", indent(&trace.display(net).to_string()));
                    }
                }
            }
            Outcome::Error(message) => {
                println!("  error  {seconds:>8.3} s  {text}");
                print!("{}", indent(message));
            }
        }
    }
}

fn print_json(
    args: &CheckArgs,
    net: &Network,
    counts: &Counts,
    results: &[(String, Outcome, f64)],
) -> Result<(), String> {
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
        explored_states: count_value(&counts.explored),
        space: space_name(counts.space),
        reachable_states: counts.reachable.as_ref().map(count_value),
        queries,
    };
    let text = serde_json::to_string(&report).map_err(|e| e.to_string())?;
    println!("{text}");
    Ok(())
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
