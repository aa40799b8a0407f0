//! Reproduces the paper: the LEGO line tracer of Okano et al., modelled as
//! in `docs/line-tracer-model.md` by
//! [`clocksmith::models::line_tracer`], checked against the paper's ten
//! queries and a few that UPPAAL could not express. The table shows the
//! paper's verdict beside clocksmith's, the vacuity warnings of queries 9
//! and 10, and a line wherever the two verdicts differ.
//!
//! ```text
//! cargo run --release --example line_tracer                 # Table 5, the paper's table
//! cargo run --release --example line_tracer -- --los 170 --ros 170
//! cargo run --release --example line_tracer -- --ds 4 --plot ds4.svg --plot-query 8
//! cargo run --release --example line_tracer -- --interleave --json
//! cargo run --release --example line_tracer -- --synthesize --synthesize-plot safe.svg
//! cargo run --release --example line_tracer -- --synthesize-bench 5
//! ```

use clap::{Parser, ValueEnum};
use clocksmith::check::{
    check_vacuity_given, CheckError, Checker, ExprValue, Options, Relevance, TraceKind, Vacuity,
    ValueBound,
};
use clocksmith::ctl::Formula;
use clocksmith::explicit::ExplicitChecker;
use clocksmith::model::{Network, VarId};
use clocksmith::models::line_tracer::{
    line_tracer, queries, PaperQuery, ParamSet, Params, SIN, VALUE_QUERIES,
};
use clocksmith::semantics::{simulate, State, Trace};
use clocksmith::symbolic::{Reachability, SymbolicChecker, SymbolicOptions};
use serde::Serialize;
use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Instant;

/// Check the line tracer of the paper against its queries.
#[derive(Debug, Parser)]
#[command(
    name = "line_tracer",
    about = "Checks the paper's line tracer (Table 5 unless told otherwise) against its queries \
             and a few UPPAAL could not express; prints the paper's verdicts beside clocksmith's."
)]
struct Args {
    /// Distance of the left sensor from the robot's centre (Table 5: 180).
    #[arg(long, value_name = "L", value_parser = clap::value_parser!(i64).range(0..=1000))]
    los: Option<i64>,
    /// Distance of the right sensor from the robot's centre (Table 5: 180).
    #[arg(long, value_name = "L", value_parser = clap::value_parser!(i64).range(0..=1000))]
    ros: Option<i64>,
    /// Sensor delay: time units from sampling to deciding (Table 5: 1).
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(i64).range(0..=100))]
    ds: Option<i64>,
    /// Actuator delay: time units from deciding to the motors (Table 5: 1).
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(i64).range(0..=100))]
    da: Option<i64>,
    /// Sleep time of the control loop (Table 5: 2).
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(i64).range(0..=100))]
    dt: Option<i64>,
    /// The plain-interleaving variant: no `u == 0` tie-break in the controller.
    #[arg(long)]
    interleave: bool,
    /// Print one JSON object instead of the table.
    #[arg(long)]
    json: bool,
    /// The checker to use.
    #[arg(long, value_enum, default_value_t = Engine::Symbolic)]
    engine: Engine,
    /// The symbolic engine's reachability strategy, instead of the one it
    /// chooses from the model (for measuring).
    #[arg(long, value_enum)]
    reachability: Option<Strategy>,
    /// Draw the robot's path to this SVG file.
    #[arg(long, value_name = "FILE.svg")]
    plot: Option<PathBuf>,
    /// Plot the witness or counterexample of this query (its id: 1–10, 9',
    /// 10', all, deadlock) instead of a simulated run.
    #[arg(long, value_name = "ID", requires = "plot")]
    plot_query: Option<String>,
    /// Print the witness or counterexample of this query (its id) after the table.
    #[arg(long, value_name = "ID")]
    trace: Option<String>,
    /// Transitions of the simulated run to plot.
    #[arg(long, value_name = "N", default_value_t = 1200)]
    steps: usize,
    /// Instead of the table: the valuations of ds ∈ 1..=6, da ∈ 1..=4 and
    /// the sensor distance ∈ 100..=200 (step 10, both sensors) for which
    /// query 8 and `A[] not C.unwanted` hold (parameter synthesis).
    #[arg(long)]
    synthesize: bool,
    /// With --synthesize: draw the safe region to this SVG file.
    #[arg(long, value_name = "FILE.svg", requires = "synthesize")]
    synthesize_plot: Option<PathBuf>,
    /// Instead of the table: time the synthesis on both engines, N runs
    /// each, and print the medians and their ratio.
    #[arg(long, value_name = "N", conflicts_with = "synthesize")]
    synthesize_bench: Option<usize>,
    /// Seed of the simulated run (it matters only with --interleave: the
    /// model with the tie-break has one run).
    #[arg(long, value_name = "N", default_value_t = 1)]
    seed: u64,
}

/// `--reachability`: [`Reachability`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
enum Strategy {
    /// Breadth-first.
    Bfs,
    /// Layers closed under time passing.
    DelayClosed,
}

/// The checker behind the table.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum, Serialize)]
#[serde(rename_all = "lowercase")]
enum Engine {
    /// BDDs.
    Symbolic,
    /// Explicit states, the reference oracle.
    Explicit,
}

/// The parameters as the JSON output shows them.
#[derive(Serialize)]
struct ParamsJson {
    set: Option<&'static str>,
    wc: i64,
    w: i64,
    los: (i64, i64),
    ros: (i64, i64),
    hs: i64,
    ls: i64,
    x0: i64,
    y0: i64,
    theta0: i64,
    ds: i64,
    da: i64,
    dt: i64,
    interleave: bool,
}

impl ParamsJson {
    fn new(p: &Params) -> Self {
        ParamsJson {
            set: p.set().map(ParamSet::name),
            wc: p.track_width,
            w: p.wheel_base,
            los: (p.left_sensor.distance, p.left_sensor.angle),
            ros: (p.right_sensor.distance, p.right_sensor.angle),
            hs: p.high_speed,
            ls: p.low_speed,
            x0: p.x0,
            y0: p.y0,
            theta0: p.theta0,
            ds: p.ds,
            da: p.da,
            dt: p.dt,
            interleave: p.interleave,
        }
    }
}

#[derive(Serialize)]
struct QueryJson {
    id: &'static str,
    query: String,
    paper: Option<bool>,
    /// The verdict of `docs/line-tracer-model.md` §3 for this model, where it
    /// gives one.
    expected: Option<bool>,
    holds: bool,
    seconds: f64,
    /// Atoms that do not matter to a verdict that holds (vacuity).
    vacuous_in: Vec<String>,
}

#[derive(Serialize)]
struct ValueJson {
    id: &'static str,
    query: &'static str,
    /// One per expression: its extremum (`null` without a stable state),
    /// and whether it is exact (a clock at its cap is only a lower bound).
    values: Vec<(String, Option<i64>, bool)>,
    seconds: f64,
}

#[derive(Serialize)]
struct Report {
    params: ParamsJson,
    engine: Engine,
    reachable_states: u64,
    reachability_seconds: f64,
    total_seconds: f64,
    queries: Vec<QueryJson>,
    value_queries: Vec<ValueJson>,
}

/// One row of the table's value queries.
struct ValueRow {
    id: &'static str,
    text: &'static str,
    values: Vec<ExprValue>,
    seconds: f64,
}

impl ValueRow {
    fn json(&self) -> ValueJson {
        let values = self
            .values
            .iter()
            .map(|v| match v.bound {
                Some(ValueBound::Exact(n)) => (v.expr.clone(), Some(n), true),
                Some(ValueBound::AtLeast(n)) => (v.expr.clone(), Some(n), false),
                None => (v.expr.clone(), None, true),
            })
            .collect();
        ValueJson {
            id: self.id,
            query: self.text,
            values,
            seconds: self.seconds,
        }
    }
}

/// One row of the table.
struct Row {
    query: PaperQuery,
    holds: bool,
    seconds: f64,
    vacuity: Vacuity,
    paper: Option<bool>,
    expected: Option<bool>,
    trace: Option<(TraceKind, Trace)>,
}

fn main() -> ExitCode {
    let args = Args::parse();
    match run(&args) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("line_tracer: {e}");
            ExitCode::from(2)
        }
    }
}

/// A check error as a message; a model error shows the state it happens in.
fn explain(net: &Network, e: CheckError) -> String {
    match e {
        CheckError::Fault(report) => format!(
            "model error: {}\n  reached after {} transitions, in the state {}",
            report.fault,
            report.trace.steps.len(),
            report.trace.last().display(net)
        ),
        e => e.to_string(),
    }
}

fn params(args: &Args) -> Params {
    let mut p = Params::default();
    if let Some(l) = args.los {
        p.left_sensor.distance = l;
    }
    if let Some(l) = args.ros {
        p.right_sensor.distance = l;
    }
    p.ds = args.ds.unwrap_or(p.ds);
    p.da = args.da.unwrap_or(p.da);
    p.dt = args.dt.unwrap_or(p.dt);
    p.interleave = args.interleave;
    p
}

fn checker(engine: Engine, net: &Network) -> Result<Box<dyn Checker + '_>, CheckError> {
    checker_with(engine, net, SymbolicOptions::default())
}

/// The table's checker, with the strategy of `--reachability` if given.
fn table_checker<'n>(args: &Args, net: &'n Network) -> Result<Box<dyn Checker + 'n>, CheckError> {
    let symbolic = match args.reachability {
        Some(Strategy::Bfs) => SymbolicOptions::default().reachability(Reachability::Bfs),
        Some(Strategy::DelayClosed) => {
            SymbolicOptions::default().reachability(Reachability::DelayClosed)
        }
        None => SymbolicOptions::default(),
    };
    checker_with(args.engine, net, symbolic)
}

fn checker_with(
    engine: Engine,
    net: &Network,
    symbolic: SymbolicOptions,
) -> Result<Box<dyn Checker + '_>, CheckError> {
    Ok(match engine {
        Engine::Explicit => Box::new(ExplicitChecker::new(net)?),
        // The defaults take pre-images of the x, y and θ updates
        // relationally: by substitution the interleaving variant's
        // `x > 280 --> C.turnLeft` does not finish (docs/performance.md).
        Engine::Symbolic => Box::new(SymbolicChecker::with_options(
            net,
            Options::default(),
            symbolic,
        )?),
    })
}

fn run(args: &Args) -> Result<(), Box<dyn std::error::Error>> {
    let start = Instant::now();
    let p = params(args);
    if args.synthesize {
        return Ok(synthesis::run(
            args.engine,
            &p,
            args.synthesize_plot.as_deref(),
        )?);
    }
    if let Some(n) = args.synthesize_bench {
        return Ok(synthesis::bench(&p, n)?);
    }
    let net = line_tracer(&p).map_err(|e| format!("the parameters make no model: {e}"))?;
    // The paper's verdicts are about parameters; `docs/line-tracer-model.md`'s
    // about this model with the tie-break.
    let paper_set = Params {
        interleave: false,
        ..p
    }
    .set();
    let model_set = p.set();

    let mut checker = table_checker(args, &net).map_err(|e| explain(&net, e))?;
    let t = Instant::now();
    let reachable = checker.reachable_states().map_err(|e| explain(&net, e))?;
    let reachability_seconds = t.elapsed().as_secs_f64();

    let mut rows = Vec::new();
    for q in queries() {
        let formula = Formula::parse(&net, &q.text)
            .map_err(|e| format!("query {} does not parse: {e}", q.id))?;
        let t = Instant::now();
        let verdict = checker
            .check_formula(&q.text, &formula)
            .map_err(|e| explain(&net, e))?;
        let seconds = t.elapsed().as_secs_f64();
        let vacuity = check_vacuity_given(checker.as_mut(), &formula, verdict.holds)
            .map_err(|e| explain(&net, e))?;
        rows.push(Row {
            paper: paper_set.and_then(|s| q.paper.get(s)),
            expected: model_set.and_then(|s| q.model.get(s)),
            query: q,
            holds: verdict.holds,
            seconds,
            vacuity,
            trace: verdict.trace,
        });
    }
    let mut value_rows = Vec::new();
    for (id, text) in VALUE_QUERIES {
        let t = Instant::now();
        let verdict = checker.check(text).map_err(|e| explain(&net, e))?;
        value_rows.push(ValueRow {
            id,
            text,
            values: verdict.values,
            seconds: t.elapsed().as_secs_f64(),
        });
    }
    let total_seconds = start.elapsed().as_secs_f64();

    if args.json {
        let report = Report {
            params: ParamsJson::new(&p),
            engine: args.engine,
            reachable_states: u64::try_from(&reachable).unwrap_or(u64::MAX),
            reachability_seconds,
            total_seconds,
            queries: rows
                .iter()
                .map(|r| QueryJson {
                    id: r.query.id,
                    query: r.query.text.clone(),
                    paper: r.paper,
                    expected: r.expected,
                    holds: r.holds,
                    seconds: r.seconds,
                    vacuous_in: vacuous_atoms(&net, &r.vacuity),
                })
                .collect(),
            value_queries: value_rows.iter().map(ValueRow::json).collect(),
        };
        println!("{}", serde_json::to_string(&report)?);
    } else {
        print_table(args, &p, &net, &rows, &reachable, reachability_seconds);
        print_values(&value_rows);
        println!("total: {total_seconds:.3} s");
    }

    if let Some(id) = &args.trace {
        let row = find_row(&rows, id)?;
        match &row.trace {
            None => println!("query {id} has no trace"),
            Some((kind, trace)) => {
                println!("\n{kind:?} of query {id} ({}):", row.query.text);
                println!("{}", trace.display(&net));
            }
        }
    }

    if let Some(path) = &args.plot {
        let (trace, what, end) = match &args.plot_query {
            None => (
                simulate(&net, args.seed, args.steps)
                    .map_err(|f| format!("the simulated run meets a model error: {f}"))?,
                format!("simulated run, {} transitions", args.steps),
                "end of the run",
            ),
            Some(id) => {
                let row = find_row(&rows, id)?;
                let Some((kind, trace)) = &row.trace else {
                    return Err(format!(
                        "--plot-query {id}: query {id} {} and has no trace to plot",
                        if row.holds { "holds" } else { "fails" }
                    )
                    .into());
                };
                let (kind, end) = match kind {
                    TraceKind::Witness => ("witness", "witness ends"),
                    TraceKind::Counterexample => ("counterexample", "query fails here"),
                };
                (
                    trace.clone(),
                    format!("{kind} of query {id}: {}", row.query.text),
                    end,
                )
            }
        };
        plot::draw(path, &p, &net, &trace, &what, end)?;
        if !args.json {
            println!("plot: {}", path.display());
        }
    }
    Ok(())
}

fn find_row<'r>(rows: &'r [Row], id: &str) -> Result<&'r Row, String> {
    rows.iter().find(|r| r.query.id == id).ok_or_else(|| {
        let ids: Vec<&str> = rows.iter().map(|r| r.query.id).collect();
        format!("no query with id `{id}` (the ids are {})", ids.join(", "))
    })
}

fn vacuous_atoms(net: &Network, v: &Vacuity) -> Vec<String> {
    if !v.holds {
        return Vec::new();
    }
    let mut out: Vec<String> = Vec::new();
    for a in v.irrelevant() {
        let text = a.atom.display(net).to_string();
        if !out.contains(&text) {
            out.push(text);
        }
    }
    out
}

fn verdict_word(v: Option<bool>) -> &'static str {
    match v {
        None => "-",
        Some(true) => "holds",
        Some(false) => "fails",
    }
}

/// The query text for the table: the conjunction is long, so it is named
/// by its parts.
fn short_text(q: &PaperQuery) -> String {
    if q.id == "all" {
        let parts: Vec<String> = clocksmith::models::line_tracer::REQUIRED
            .iter()
            .map(|id| format!("({id})"))
            .collect();
        parts.join(" and ")
    } else {
        q.text.clone()
    }
}

/// The value queries below the table, their values in the last column.
fn print_values(rows: &[ValueRow]) {
    if rows.is_empty() {
        return;
    }
    println!();
    println!("{:>8}  {:<24}  {:>9}  values", "#", "value query", "time");
    for r in rows {
        let values: Vec<String> = r.values.iter().map(ExprValue::to_string).collect();
        println!(
            "{:>8}  {:<24}  {:>7.4} s  {}",
            r.id,
            r.text,
            r.seconds,
            values.join(", ")
        );
    }
}

fn print_table(
    args: &Args,
    p: &Params,
    net: &Network,
    rows: &[Row],
    reachable: &dyn std::fmt::Display,
    reachability_seconds: f64,
) {
    let set = match (p.set(), p.interleave) {
        (Some(ParamSet::Base), _) => "base (Table 5)".to_string(),
        (Some(s), _) => s.name().to_string(),
        (None, true) => match (Params {
            interleave: false,
            ..*p
        })
        .set()
        {
            Some(s) => format!("{s}, plain interleaving"),
            None => "custom, plain interleaving".into(),
        },
        (None, false) => "custom".into(),
    };
    println!("line tracer: parameters {set}, engine {:?}", args.engine);
    println!(
        "  los ({}, {}°)  ros ({}, {}°)  hs {}  ls {}  ds {}  da {}  dt {}  start ({}, {}, {}°)  wc {}  w {}",
        p.left_sensor.distance,
        p.left_sensor.angle,
        p.right_sensor.distance,
        p.right_sensor.angle,
        p.high_speed,
        p.low_speed,
        p.ds,
        p.da,
        p.dt,
        p.x0,
        p.y0,
        p.theta0,
        p.track_width,
        p.wheel_base,
    );
    println!();
    let width = rows
        .iter()
        .map(|r| short_text(&r.query).len())
        .max()
        .unwrap_or(0);
    println!(
        "{:>8}  {:<width$}  {:>6}  {:>10}  {:>9}",
        "#", "query", "paper", "clocksmith", "time"
    );
    for r in rows {
        println!(
            "{:>8}  {:<width$}  {:>6}  {:>10}  {:>7.4} s",
            r.query.id,
            short_text(&r.query),
            verdict_word(r.paper),
            verdict_word(Some(r.holds)),
            r.seconds,
        );
        if r.vacuity.is_vacuous() {
            let mut seen: Vec<(String, bool)> = Vec::new();
            for a in r.vacuity.irrelevant() {
                let Relevance::DoesNotMatter { replaced_by } = a.relevance else {
                    continue;
                };
                let atom = (a.atom.display(net).to_string(), replaced_by);
                if !seen.contains(&atom) {
                    seen.push(atom);
                }
            }
            let parts: Vec<String> = seen
                .iter()
                .enumerate()
                .map(|(k, (atom, by))| {
                    let how = if k == 0 { "replaced by" } else { "by" };
                    format!("`{atom}` {how} {by}")
                })
                .collect();
            println!(
                "{:>8}  warning: vacuous: still holds with {}; these atoms do not matter",
                "",
                parts.join(", ")
            );
        }
        if let (Some(paper), true) = (r.paper, r.paper != Some(r.holds)) {
            let why = if p.interleave {
                "plain interleaving: docs/line-tracer-model.md §5, K11"
            } else if p.set() == Some(ParamSet::L170) {
                "l170 is not reproducible: docs/line-tracer-model.md §3"
            } else {
                "see docs/line-tracer-model.md §3 and §5"
            };
            println!(
                "{:>8}  != the paper says it {}; this model: {} ({why})",
                "",
                verdict_word(Some(paper)),
                verdict_word(Some(r.holds)),
            );
        }
        if let (Some(expected), true) = (r.expected, r.expected != Some(r.holds)) {
            println!(
                "{:>8}  BUG: docs/line-tracer-model.md §3 gives {} for this model; please report it",
                "",
                verdict_word(Some(expected)),
            );
        }
    }
    println!();
    println!("reachable states: {reachable} (explored in {reachability_seconds:.3} s)");
}

#[path = "line_tracer/synthesis.rs"]
mod synthesis;

/// The robot's path in the plane, drawn with plotters.
mod plot {
    use super::*;
    use plotters::prelude::*;

    /// The robot's pose in one state of a run, x unwrapped across the
    /// resets at XMAX.
    struct Pose {
        x: i64,
        y: i64,
        theta: i64,
    }

    fn var(net: &Network, name: &str) -> Result<VarId, String> {
        net.var_named(name)
            .ok_or_else(|| format!("the model has no variable `{name}`"))
    }

    /// 100·sin and 100·cos of the model's table, at integer degrees.
    fn sin_t(d: i64) -> i64 {
        SIN[(d.rem_euclid(360) / 10) as usize]
    }
    fn cos_t(d: i64) -> i64 {
        sin_t(d + 90)
    }

    /// The poses along `trace`, one per change of position, with x unwrapped:
    /// where the model resets x from past XMAX to XRESET, the real x is the
    /// old one plus the step the robot made (from the new state's speeds and
    /// heading, exactly as `updateX` computes it).
    fn poses(net: &Network, trace: &Trace) -> Result<Vec<Pose>, String> {
        let (x, y, th, wl, wr) = (
            var(net, "x")?,
            var(net, "y")?,
            var(net, "theta")?,
            var(net, "wl")?,
            var(net, "wr")?,
        );
        let get = |s: &State, v: VarId| s.vars[v.index()];
        let mut out: Vec<Pose> = Vec::new();
        let mut offset = 0;
        let mut prev: Option<i64> = None;
        for s in trace.states() {
            let sx = get(s, x);
            if let Some(px) = prev {
                if sx < px - 500 {
                    let step = (get(s, wl) + get(s, wr)) / 2 * cos_t(get(s, th)) / 100;
                    offset += px + step - sx;
                }
            }
            prev = Some(sx);
            let pose = Pose {
                x: sx + offset,
                y: get(s, y),
                theta: get(s, th),
            };
            match out.last() {
                Some(l) if l.x == pose.x && l.y == pose.y && l.theta == pose.theta => {}
                _ => out.push(pose),
            }
        }
        Ok(out)
    }

    fn sensor(pose: &Pose, s: clocksmith::models::line_tracer::Sensor) -> (f64, f64) {
        let d = pose.theta + s.angle;
        (
            (pose.x + s.distance * cos_t(d) / 100) as f64,
            (pose.y + s.distance * sin_t(d) / 100) as f64,
        )
    }

    /// Draws the path of `trace` to the SVG file `path`.
    pub(crate) fn draw(
        path: &std::path::Path,
        p: &Params,
        net: &Network,
        trace: &Trace,
        what: &str,
        end: &str,
    ) -> Result<(), Box<dyn std::error::Error>> {
        let poses = poses(net, trace)?;
        let Some(last) = poses.last() else {
            return Err("the run has no states to plot".into());
        };
        let reach = p.left_sensor.distance.max(p.right_sensor.distance) as f64;
        let xs = poses.iter().map(|q| q.x as f64);
        let ys = poses.iter().map(|q| q.y as f64);
        let (x_lo, x_hi) = xs.fold((f64::MAX, f64::MIN), |(a, b), v| (a.min(v), b.max(v)));
        let (y_lo, y_hi) = ys.fold((f64::MAX, f64::MIN), |(a, b), v| (a.min(v), b.max(v)));
        let half = (p.track_width / 2) as f64;
        let x_range = (x_lo - reach - 20.0)..(x_hi + reach + 20.0);
        let (y_range_lo, y_range_hi) = (
            y_lo.min(-half) - reach - 20.0,
            y_hi.max(half) + reach + 20.0,
        );
        let y_range = y_range_lo..y_range_hi;

        let root = SVGBackend::new(path, (1400, 560)).into_drawing_area();
        root.fill(&WHITE)?;
        let mut chart = ChartBuilder::on(&root)
            .caption(format!("line tracer: {what}"), ("sans-serif", 22))
            .margin(16)
            .x_label_area_size(44)
            .y_label_area_size(56)
            .build_cartesian_2d(x_range.clone(), y_range)?;
        chart
            .configure_mesh()
            .x_desc("x, along the line (the model's resets at x > 1000 are unwrapped)")
            .y_desc("y, across the line")
            .x_label_formatter(&|v| format!("{v:.0}"))
            .y_label_formatter(&|v| format!("{v:.0}"))
            .label_style(("sans-serif", 15))
            .light_line_style(WHITE.mix(0.0))
            .draw()?;

        let band = RGBColor(60, 60, 60).mix(0.35);
        chart
            .draw_series(std::iter::once(Rectangle::new(
                [(x_range.start, -half), (x_range.end, half)],
                band.filled(),
            )))?
            .label(format!("black line, |y| <= {}", p.track_width / 2))
            .legend(move |(x, y)| Rectangle::new([(x, y - 6), (x + 24, y + 6)], band.filled()));

        // Queries 7-10 take the robot to be stable from x = 280 on.
        let stable = RGBColor(150, 60, 170);
        chart
            .draw_series(DashedLineSeries::new(
                [(280.0, y_range_lo), (280.0, y_range_hi)],
                8,
                5,
                stable.stroke_width(2),
            ))?
            .label("x = 280: stable from here on (queries 7-10)")
            .legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 24, y)], stable.stroke_width(2))
            });

        let centre = RGBColor(20, 90, 200);
        chart
            .draw_series(LineSeries::new(
                poses.iter().map(|q| (q.x as f64, q.y as f64)),
                centre.stroke_width(2),
            ))?
            .label("robot centre")
            .legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 24, y)], centre.stroke_width(2))
            });

        // The sensors at a dozen moments, evenly spread over the path.
        let every = (poses.len() / 12).max(1);
        let moments: Vec<&Pose> = poses.iter().step_by(every).chain([last]).collect();
        let left = RGBColor(0, 150, 70);
        let right = RGBColor(220, 110, 0);
        let frame = RGBColor(120, 120, 120);
        chart.draw_series(moments.iter().map(|q| {
            let (l, r) = (sensor(q, p.left_sensor), sensor(q, p.right_sensor));
            PathElement::new(vec![l, (q.x as f64, q.y as f64), r], frame.stroke_width(1))
        }))?;
        chart
            .draw_series(
                moments
                    .iter()
                    .map(|q| Circle::new(sensor(q, p.left_sensor), 5, left.filled())),
            )?
            .label(format!(
                "left sensor ({}, {}°)",
                p.left_sensor.distance, p.left_sensor.angle
            ))
            .legend(move |(x, y)| Circle::new((x + 12, y), 5, left.filled()));
        chart
            .draw_series(
                moments
                    .iter()
                    .map(|q| TriangleMarker::new(sensor(q, p.right_sensor), 7, right.filled())),
            )?
            .label(format!(
                "right sensor ({}, {}°)",
                p.right_sensor.distance, p.right_sensor.angle
            ))
            .legend(move |(x, y)| TriangleMarker::new((x + 12, y), 7, right.filled()));

        let first = &poses[0];
        chart
            .draw_series(std::iter::once(Circle::new(
                (first.x as f64, first.y as f64),
                7,
                centre.filled(),
            )))?
            .label(format!(
                "start ({}, {}, {}°)",
                first.x, first.y, first.theta
            ))
            .legend(move |(x, y)| Circle::new((x + 12, y), 7, centre.filled()));
        let red = RGBColor(210, 0, 0);
        chart
            .draw_series(std::iter::once(Cross::new(
                (last.x as f64, last.y as f64),
                9,
                red.stroke_width(3),
            )))?
            .label(format!(
                "{end}: x = {}, y = {}, θ = {}°",
                last.x, last.y, last.theta
            ))
            .legend(move |(x, y)| Cross::new((x + 12, y), 6, red.stroke_width(3)));

        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::UpperRight)
            .background_style(WHITE.mix(0.9))
            .border_style(BLACK)
            .label_font(("sans-serif", 15))
            .draw()?;
        root.present()?;
        Ok(())
    }
}
