//! The README's pictures: the line tracer's automata, and the
//! counterexample of its query 8 with ds = 4 as a timeline.
//!
//! ```text
//! cargo run --example pictures --features draw -- docs/
//! ```
//!
//! writes `line_tracer_automata.svg` and `line_tracer_ds4_timeline.svg`
//! into the directory given (the current one by default).

use clocksmith::models::line_tracer::{line_tracer, queries, Params};
use clocksmith::prelude::*;
use std::path::PathBuf;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let dir = PathBuf::from(std::env::args().nth(1).unwrap_or_else(|| ".".into()));
    let paper = line_tracer(&Params::default())?;
    let automata = dir.join("line_tracer_automata.svg");
    std::fs::write(&automata, paper.to_svg()?)?;
    println!("{}", automata.display());

    let ds4 = line_tracer(&Params {
        ds: 4,
        ..Params::default()
    })?;
    let query = queries()
        .into_iter()
        .find(|q| q.id == "8")
        .ok_or("the line tracer has no query 8")?;
    let verdict = SymbolicChecker::new(&ds4)?.check(&query.text)?;
    let (_, trace) = verdict
        .trace
        .as_ref()
        .ok_or("query 8 with ds = 4 has no counterexample")?;
    let timeline = dir.join("line_tracer_ds4_timeline.svg");
    std::fs::write(&timeline, trace.to_svg(&ds4))?;
    println!("{}", timeline.display());
    Ok(())
}
