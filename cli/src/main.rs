//! `clocksmith`: check and convert model files from the command line.
//!
//! ```text
//! clocksmith check model.xml                       # the file's own queries
//! clocksmith check model.tck -q 'E<> P1.cs' --json # queries of your own, JSON for scripts
//! clocksmith export model.xml --to smv > model.smv # for NuSMV
//! clocksmith info model.xml                        # what the model declares
//! ```
//!
//! Exit status: 0 when every query holds, 1 when one fails, 2 on an error in
//! the input (a file that does not read, a query that does not parse, a
//! model error found while checking) or a work limit.

mod args;
mod check;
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
    };
    match outcome {
        Ok(code) => code,
        Err(message) => {
            eprintln!("clocksmith: {message}");
            ExitCode::from(2)
        }
    }
}
