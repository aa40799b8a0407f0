//! Parameter synthesis timed on both engines: the line tracer over
//! [`ParameterGrid::PAPER`] (264 valuations, queries 8 and 5, as
//! `line_tracer --synthesize` runs them) and Fischer's protocol with two
//! processes and both delays in `1..=8` (64 valuations, mutual exclusion),
//! each by the symbolic checker with every [`SynthesisSplit`] forced and
//! with the split it chooses, and by the explicit sweep (one explicit check
//! per valuation), the baseline. Each figure is the median of several runs
//! in this one process, wall-clock seconds with the checker's construction;
//! every run's answers (valuations and model errors) must equal the
//! sweep's. Prints JSON: per model the medians and each one's ratio to the
//! sweep.
//!
//! ```text
//! cargo run --release --example synth_bench -- [--runs 5] [--timeout 120] [--line-tracer-groups] [--only TEXT]
//! ```
//!
//! A split that runs past `--timeout` seconds is reported as `null` and not
//! repeated, as is a configuration left out by `--only`. The line tracer's
//! whole space and its boxes take more than 20 minutes each, and are timed
//! only with `--line-tracer-groups`.

use clap::Parser;
use clocksmith::check::{CheckError, Checker, Options, Synthesis};
use clocksmith::explicit::ExplicitChecker;
use clocksmith::model::Network;
use clocksmith::models::line_tracer::{line_tracer_parametric, queries, ParameterGrid, Params};
use clocksmith::models::{fischer_mutex_query, fischer_parametric};
use clocksmith::symbolic::{SymbolicChecker, SymbolicOptions, SynthesisSplit};
use std::time::{Duration, Instant};

#[derive(Parser)]
#[command(
    about = "Median timings of parameter synthesis, symbolic splits against the explicit sweep"
)]
struct Args {
    /// Runs per configuration (the median is printed).
    #[arg(long, default_value_t = 5)]
    runs: usize,
    /// Seconds after which a symbolic run gives up (reported as null).
    #[arg(long, default_value_t = 120.0)]
    timeout: f64,
    /// Also time the line tracer's whole space as one group and its boxes
    /// (each takes longer than 20 minutes).
    #[arg(long)]
    line_tracer_groups: bool,
    /// Run only the configurations whose name contains this text
    /// (`sweep`, `chosen`, `whole`, `boxes`, `pervaluation`).
    #[arg(long)]
    only: Option<String>,
}

/// An engine configuration: the explicit sweep, or the symbolic checker
/// with a split (`None`: chosen).
#[derive(Clone, Copy)]
enum Config {
    Sweep,
    Symbolic(Option<SynthesisSplit>),
}

impl Config {
    fn name(self) -> String {
        match self {
            Config::Sweep => "explicit sweep".into(),
            Config::Symbolic(None) => "symbolic, chosen".into(),
            Config::Symbolic(Some(SynthesisSplit::Whole)) => "symbolic, whole".into(),
            Config::Symbolic(Some(SynthesisSplit::Boxes { fixed })) => {
                format!("symbolic, boxes fixing {fixed}")
            }
            Config::Symbolic(Some(s)) => format!("symbolic, {s:?}").to_lowercase(),
        }
    }
}

/// The syntheses of `queries` on a fresh checker of `config`, with the
/// seconds they took (construction included); `None` on a timeout.
fn run(
    config: Config,
    net: &Network,
    queries: &[String],
    timeout: Duration,
) -> Result<Option<(Vec<Synthesis>, f64)>, String> {
    let start = Instant::now();
    let mut checker: Box<dyn Checker + '_> = match config {
        Config::Sweep => Box::new(ExplicitChecker::new(net).map_err(|e| e.to_string())?),
        Config::Symbolic(split) => {
            let mut symbolic = SymbolicOptions::default();
            if let Some(s) = split {
                symbolic = symbolic.synthesis(s);
            }
            let options = Options::default().timeout(timeout);
            Box::new(
                SymbolicChecker::with_options(net, options, symbolic).map_err(|e| e.to_string())?,
            )
        }
    };
    let mut out = Vec::new();
    for q in queries {
        match checker.synthesize(q) {
            Ok(s) => out.push(s),
            Err(CheckError::Limit { .. }) => return Ok(None),
            Err(e) => return Err(format!("{}: `{q}`: {e}", config.name())),
        }
    }
    Ok(Some((out, start.elapsed().as_secs_f64())))
}

fn median(mut xs: Vec<f64>) -> f64 {
    xs.sort_by(f64::total_cmp);
    xs[xs.len() / 2]
}

/// `x` rounded to four decimals, for the JSON output.
fn r4(x: f64) -> f64 {
    (x * 1e4).round() / 1e4
}

/// The JSON object of one model: every configuration's median (alternating
/// runs, so that load on the machine falls on all alike) and its ratio to
/// the sweep's.
fn bench(
    name: &str,
    net: &Network,
    queries: &[String],
    configs: &[Config],
    args: &Args,
) -> Result<String, String> {
    let timeout = Duration::from_secs_f64(args.timeout);
    let mut times: Vec<Vec<f64>> = vec![Vec::new(); configs.len()];
    let mut gave_up = vec![false; configs.len()];
    let mut reference: Option<Vec<Synthesis>> = None;
    for _ in 0..args.runs.max(1) {
        for (i, &c) in configs.iter().enumerate() {
            if gave_up[i]
                || !args
                    .only
                    .as_ref()
                    .is_none_or(|o| c.name().contains(o.as_str()))
            {
                continue;
            }
            let Some((answers, seconds)) = run(c, net, queries, timeout)? else {
                gave_up[i] = true;
                continue;
            };
            if let Some(r) = &reference {
                for (a, b) in answers.iter().zip(r) {
                    if a.valuations() != b.valuations() || a.faulty() != b.faulty() {
                        return Err(format!("{}: `{}` differs", c.name(), a.query()));
                    }
                }
            } else {
                reference = Some(answers);
            }
            times[i].push(seconds);
        }
    }
    let sweep = configs
        .iter()
        .position(|c| matches!(c, Config::Sweep))
        .and_then(|i| (!times[i].is_empty()).then(|| median(times[i].clone())));
    let mut rows = Vec::new();
    for (i, c) in configs.iter().enumerate() {
        let row = if gave_up[i] || times[i].is_empty() {
            let why = if gave_up[i] {
                "over_timeout"
            } else {
                "not_run"
            };
            format!(
                "    {{\"engine\": \"{}\", \"median_s\": null, \"{why}\": true}}",
                c.name()
            )
        } else {
            let m = median(times[i].clone());
            let ratio = sweep.map_or("null".into(), |s| r4(m / s).to_string());
            format!(
                "    {{\"engine\": \"{}\", \"median_s\": {}, \"runs\": {}, \"ratio_to_sweep\": {ratio}}}",
                c.name(),
                r4(m),
                times[i].len()
            )
        };
        rows.push(row);
    }
    let answers: Vec<String> = reference
        .iter()
        .flatten()
        .map(|s| {
            format!(
                "{{\"query\": {:?}, \"holds\": {}, \"model_errors\": {}}}",
                s.query(),
                s.count(),
                s.faulty().len()
            )
        })
        .collect();
    Ok(format!(
        "  {{\"model\": \"{name}\", \"valuations\": {}, \"answers\": [{}],\n   \"figures\": [\n{}\n  ]}}",
        net.valuation_count(),
        answers.join(", "),
        rows.join(",\n")
    ))
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args = Args::parse();
    let splits = |groups: bool| {
        let mut c = vec![Config::Sweep, Config::Symbolic(None)];
        if groups {
            c.extend([
                Config::Symbolic(Some(SynthesisSplit::Whole)),
                Config::Symbolic(Some(SynthesisSplit::Boxes { fixed: 1 })),
                Config::Symbolic(Some(SynthesisSplit::Boxes { fixed: 2 })),
            ]);
        }
        c.push(Config::Symbolic(Some(SynthesisSplit::PerValuation)));
        c
    };
    let fischer = fischer_parametric(2, (1, 8), (1, 8), false)?;
    let fq = vec![fischer_mutex_query(2)];
    let f = bench(
        "fischer, 2 processes, REQ and WAIT in 1..=8",
        &fischer,
        &fq,
        &splits(true),
        &args,
    )?;
    let tracer = line_tracer_parametric(&Params::default(), &ParameterGrid::PAPER)?;
    let tq: Vec<String> = ["8", "5"]
        .iter()
        .filter_map(|id| queries().into_iter().find(|q| q.id == *id))
        .map(|q| q.text)
        .collect();
    let t = bench(
        "line tracer, ParameterGrid::PAPER, queries 8 and 5",
        &tracer,
        &tq,
        &splits(args.line_tracer_groups),
        &args,
    )?;
    println!("{{\"runs\": {}, \"models\": [\n{f},\n{t}\n]}}", args.runs);
    Ok(())
}
