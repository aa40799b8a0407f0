//! `clocksmith`: check and convert model files from the command line.
//!
//! ```text
//! clocksmith check model.xml                       # the file's own queries
//! clocksmith check model.tck -q 'E<> P1.cs' --json # queries of your own, JSON for scripts
//! clocksmith export model.xml --to smv > model.smv # for NuSMV
//! clocksmith info model.xml                        # what the model declares
//! clocksmith draw model.xml -o model.svg           # the automata, as a picture
//! clocksmith report model.xml -o report.html       # verdicts, automata, traces
//! ```
//!
//! Exit status: 0 when every query holds, 1 when one fails, 2 on an error in
//! the input (a file that does not read, a query that does not parse, a
//! model error found while checking) or a work limit.

mod args;
mod check;
mod draw;
mod load;

use args::{Args, Command};
use clap::Parser;
use std::process::ExitCode;

fn main() -> ExitCode {
    let args = Args::parse();
    let outcome = match &args.command {
        Command::Check(c) => check::run(c),
        Command::Export(e) => load::export(e),
        Command::Info(i) => load::info(i),
        Command::Draw(d) => draw::draw(d),
        Command::Report(r) => draw::report(r),
    };
    match outcome {
        Ok(code) => code,
        Err(message) => {
            eprintln!("clocksmith: {message}");
            ExitCode::from(2)
        }
    }
}
