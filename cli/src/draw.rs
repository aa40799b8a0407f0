//! Pictures: the `draw` command (the automata as SVG), `check
//! --trace-svg` (traces as SVG timelines) and the `report` command (a
//! static HTML page with the verdicts, the automata and the traces).

use crate::args::{DrawArgs, Engine, ReportArgs};
use crate::check::{explain, Outcome};
use crate::load;
use clocksmith::check::{CheckError, Checker, Verdict};
use clocksmith::ctl::Question;
use clocksmith::draw::{report as html_report, ReportQuery};
use clocksmith::explicit::ExplicitChecker;
use clocksmith::model::Network;
use clocksmith::semantics::Trace;
use clocksmith::symbolic::SymbolicChecker;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

pub(crate) fn draw(args: &DrawArgs) -> Result<ExitCode, String> {
    let (model, _) = load::read(&args.input)?;
    let svg = model.network.to_svg().map_err(|e| e.to_string())?;
    write(args.output.as_deref(), &svg)?;
    Ok(ExitCode::SUCCESS)
}

/// Writes `text` to `path`, or to stdout without one.
fn write(path: Option<&Path>, text: &str) -> Result<(), String> {
    match path {
        Some(p) => {
            std::fs::write(p, text).map_err(|e| format!("cannot write {}: {e}", p.display()))
        }
        None => {
            print!("{text}");
            Ok(())
        }
    }
}

/// `path` for the first trace, `path` with `-k` before its extension for the k-th.
fn numbered(path: &Path, k: usize) -> PathBuf {
    if k == 1 {
        return path.to_path_buf();
    }
    let stem = path
        .file_stem()
        .map_or_else(String::new, |s| s.to_string_lossy().into_owned());
    let name = match path.extension() {
        Some(ext) => format!("{stem}-{k}.{}", ext.to_string_lossy()),
        None => format!("{stem}-{k}"),
    };
    path.with_file_name(name)
}

/// `check --trace-svg`: each query's trace (a value's witnesses too) as a timeline.
pub(crate) fn trace_svgs(
    path: &Path,
    net: &Network,
    results: &[(String, Outcome, f64)],
) -> Result<(), String> {
    let mut traces: Vec<(&str, &Trace)> = Vec::new();
    for (text, outcome, _) in results {
        let Outcome::Verdict(v) = outcome else {
            continue;
        };
        if let Some((_, t)) = &v.trace {
            traces.push((text, t));
        }
        traces.extend(
            v.values
                .iter()
                .filter_map(|value| value.witness.as_ref().map(|t| (text.as_str(), t))),
        );
    }
    if traces.is_empty() {
        eprintln!("clocksmith: --trace-svg: no query has a trace to draw");
    }
    for (k, (query, trace)) in traces.iter().enumerate() {
        let file = numbered(path, k + 1);
        write(Some(&file), &trace.to_svg(net))?;
        if traces.len() > 1 {
            eprintln!(
                "clocksmith: the trace of `{query}` is in {}",
                file.display()
            );
        }
    }
    Ok(())
}

/// `report`: every query checked, then the page.
pub(crate) fn report(args: &ReportArgs) -> Result<ExitCode, String> {
    let (model, _) = load::read(&args.input)?;
    let net = &model.network;
    let mut checker: Box<dyn Checker + '_> = match args.engine {
        Engine::Explicit => Box::new(ExplicitChecker::new(net).map_err(|e| explain(&e))?),
        Engine::Symbolic => Box::new(SymbolicChecker::new(net).map_err(|e| explain(&e))?),
    };
    let mut rows = Vec::new();
    for query in load::queries(&args.queries, &model) {
        let text = query.text;
        let checked: Result<Verdict, String> = match (&query.problem, Question::parse(net, &text)) {
            (Some(why), _) => Err(why.clone()),
            (None, Err(e)) => Err(format!("bad query: {e}")),
            (None, Ok(Question::Formula(f))) => checker
                .check_formula(&text, &f)
                .map_err(|e: CheckError| explain(&e)),
            (None, Ok(Question::Value(q))) => checker
                .check_value(&text, &q)
                .map_err(|e: CheckError| explain(&e)),
        };
        rows.push(match checked {
            Ok(v) => ReportQuery::Checked(Box::new(v)),
            Err(message) => ReportQuery::Failed {
                query: text,
                message,
            },
        });
    }
    let title = args.input.model.file_name().map_or_else(
        || args.input.model.display().to_string(),
        |n| n.to_string_lossy().into_owned(),
    );
    let page = html_report(net, &title, &rows).map_err(|e| e.to_string())?;
    write(Some(&args.output), &page)?;
    Ok(ExitCode::SUCCESS)
}
