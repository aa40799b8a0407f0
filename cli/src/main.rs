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
use std::io::Write;
use std::process::ExitCode;

fn main() -> ExitCode {
    fit_worker_stacks();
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
            fail(&message);
            ExitCode::from(2)
        }
    }
}

/// Writes `text` to stdout, all of it: a closed pipe or a full disk is an
/// error message, not a panic.
pub(crate) fn emit(text: &str) -> Result<(), String> {
    let mut out = std::io::stdout().lock();
    out.write_all(text.as_bytes())
        .and_then(|()| out.flush())
        .map_err(|e| format!("cannot write the output: {e}"))
}

/// Says on stderr why the command failed (if stderr is still there).
pub(crate) fn fail(message: &str) {
    let _ = writeln!(std::io::stderr(), "clocksmith: {message}");
}

/// Under a limit on the address space (`ulimit -v`), OxiDD's worker
/// threads get stacks of an eighth of it (16 MiB at least) instead of their
/// 1 GiB default, which alone would exceed a small limit: set once, before
/// any thread starts, unless `OXIDD_STACK_SIZE` is set already.
fn fit_worker_stacks() {
    const DEFAULT: u64 = 1 << 30;
    if std::env::var_os("OXIDD_STACK_SIZE").is_some() {
        return;
    }
    let Some(limit) = address_space_limit() else {
        return;
    };
    let stack = (limit / 8).clamp(16 << 20, DEFAULT);
    if stack < DEFAULT {
        std::env::set_var("OXIDD_STACK_SIZE", stack.to_string());
    }
}

/// The soft limit on the address space in bytes ("Max address space" of
/// `/proc/self/limits`), `None` when unlimited or unknown.
fn address_space_limit() -> Option<u64> {
    let limits = std::fs::read_to_string("/proc/self/limits").ok()?;
    let line = limits
        .lines()
        .find(|l| l.starts_with("Max address space"))?;
    line.trim_start_matches("Max address space")
        .split_whitespace()
        .next()?
        .parse()
        .ok()
}
