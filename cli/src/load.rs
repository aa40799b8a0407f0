//! Reading model files, and the `export` and `info` commands.

use crate::args::{ExportArgs, InfoArgs, Input};
use clocksmith::format::{self, Format, Model};
use clocksmith::model::Network;
use std::path::Path;
use std::process::ExitCode;

/// Reads and imports the model file; an error names the file and the line.
pub(crate) fn read(input: &Input) -> Result<(Model, Format), String> {
    let path = &input.model;
    let text = std::fs::read_to_string(path)
        .map_err(|e| format!("cannot read {}: {e}", path.display()))?;
    let format = match input.from {
        Some(f) => f.into(),
        None => Format::detect(path, &text).ok_or_else(|| {
            format!(
                "{}: cannot tell the format from the name or the contents; say --from uppaal|tchecker",
                path.display()
            )
        })?,
    };
    let model = format::import(format, &text).map_err(|e| format!("{}: {e}", path.display()))?;
    Ok((model, format))
}

/// A query to work on, and why it cannot be checked if it cannot.
pub(crate) struct Query {
    pub(crate) text: String,
    pub(crate) problem: Option<String>,
    /// Given on the command line (not read from the file).
    pub(crate) given: bool,
}

/// The queries to work on: those of the command line, else the file's
/// (with the problems of those that cannot be checked).
pub(crate) fn queries(given: &[String], model: &Model) -> Vec<Query> {
    if given.is_empty() {
        model
            .queries
            .iter()
            .map(|q| Query {
                text: q.text.clone(),
                problem: q.problem.clone(),
                given: false,
            })
            .collect()
    } else {
        given
            .iter()
            .map(|q| Query {
                text: q.clone(),
                problem: None,
                given: true,
            })
            .collect()
    }
}

pub(crate) fn export(args: &ExportArgs) -> Result<ExitCode, String> {
    let (model, _) = read(&args.input)?;
    let queries = queries(&args.queries, &model);
    // A query the file has but clocksmith cannot check is left out of the
    // export, as a query it cannot express would be an error.
    let refs: Vec<&str> = queries
        .iter()
        .filter(|q| q.problem.is_none())
        .map(|q| q.text.as_str())
        .collect();
    let target: Format = args.to.into();
    let text = format::export(target, &model.network, &refs)
        .map_err(|e| format!("{}: {e}", args.input.model.display()))?;
    match &args.output {
        None => crate::emit(&text)?,
        Some(out) => {
            std::fs::write(out, text).map_err(|e| format!("cannot write {}: {e}", out.display()))?
        }
    }
    Ok(ExitCode::SUCCESS)
}

pub(crate) fn info(args: &InfoArgs) -> Result<ExitCode, String> {
    let (model, format) = read(&args.input)?;
    crate::emit(&describe(&args.input.model, format, &model))?;
    Ok(ExitCode::SUCCESS)
}

/// What a model declares, in a few lines.
fn describe(path: &Path, format: Format, model: &Model) -> String {
    let net: &Network = &model.network;
    let mut out = format!("{} ({})\n", path.display(), format.name());
    let locations: usize = net.processes().iter().map(|p| p.locations.len()).sum();
    out += &format!(
        "  {} processes, {locations} locations, {} edges\n",
        net.processes().len(),
        net.processes().iter().map(|p| p.edges.len()).sum::<usize>()
    );
    for p in net.processes() {
        let names: Vec<&str> = p.locations.iter().map(|l| l.name.as_str()).collect();
        out += &format!("    {}: {}\n", p.name, names.join(", "));
    }
    let vars: Vec<String> = net
        .vars()
        .iter()
        .map(|v| format!("{} in {}..={}", v.name, v.lo, v.hi))
        .collect();
    out += &format!("  {} variables: {}\n", vars.len(), vars.join(", "));
    let clocks: Vec<String> = net
        .clocks()
        .iter()
        .map(|c| format!("{} (capped at {})", c.name, c.max_constant + 1))
        .collect();
    out += &format!("  {} clocks: {}\n", clocks.len(), clocks.join(", "));
    let strict = net.strict_constraints();
    if !strict.is_empty() {
        out += &format!(
            "  strict clock constraints (answers are about integer time): {}\n",
            strict.join(", ")
        );
    }
    out += &format!("  {} queries in the file\n", model.queries.len());
    for q in &model.queries {
        out += &format!("    line {}: {}\n", q.line, q.text);
        if let Some(why) = &q.problem {
            out += &format!("      not checked: {why}\n");
        }
    }
    out
}
