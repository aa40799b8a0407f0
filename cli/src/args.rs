//! The command line, declared with clap.

use clap::{Args as ClapArgs, Parser, Subcommand, ValueEnum};
use clocksmith::format::Format;
use std::path::PathBuf;

/// Check networks of timed automata (UPPAAL XML or TChecker files) against
/// CTL queries, and convert them to UPPAAL, TChecker and NuSMV.
#[derive(Parser, Debug)]
#[command(name = "clocksmith", version, about)]
pub(crate) struct Args {
    #[command(subcommand)]
    pub command: Command,
}

#[derive(Subcommand, Debug)]
pub(crate) enum Command {
    /// Check queries: the file's own, or those given with -q.
    ///
    /// Exit status: 0 when every query holds, 1 when one fails, 2 on an error.
    Check(CheckArgs),
    /// Write the model (and its queries) in another tool's format, on stdout.
    Export(ExportArgs),
    /// Describe the model: processes, variables, clocks, queries.
    Info(InfoArgs),
    /// Draw every automaton of the model as an SVG picture.
    Draw(DrawArgs),
    /// Check the queries and write a static HTML report: the verdicts, the
    /// automata, and each trace with a step-through.
    Report(ReportArgs),
}

/// The model file and how to read it.
#[derive(ClapArgs, Debug)]
pub(crate) struct Input {
    /// The model file: UPPAAL XML (`.xml`) or TChecker (`.tck`, `.txt`).
    pub model: PathBuf,
    /// Read the file in this format instead of guessing from its name and contents.
    #[arg(long, value_enum)]
    pub from: Option<InputFormat>,
}

#[derive(ClapArgs, Debug)]
pub(crate) struct CheckArgs {
    #[command(flatten)]
    pub input: Input,
    /// A query to check instead of the file's; repeat for several.
    #[arg(short = 'q', long = "query", value_name = "QUERY")]
    pub queries: Vec<String>,
    /// The engine.
    #[arg(long, value_enum, default_value_t = Engine::Symbolic)]
    pub engine: Engine,
    /// Print exactly one JSON object on stdout.
    #[arg(long)]
    pub json: bool,
    /// Show the witness or counterexample of each query that has one.
    #[arg(long)]
    pub trace: bool,
    /// Draw the trace of each query that has one as an SVG timeline: into
    /// FILE for the first, FILE's name numbered (`run-2.svg`, ...) for the others.
    #[arg(long, value_name = "FILE")]
    pub trace_svg: Option<PathBuf>,
    /// Quantify over time-divergent runs only (infinitely many ticks).
    #[arg(long)]
    pub time_divergence: bool,
    /// Also count the reachable states of the full space (the semantics'
    /// own, without the active-clock reduction): `reachable_states`; and
    /// the explored states even where goal-directed checks answered every
    /// query without them.
    #[arg(long)]
    pub count: bool,
    /// Check on the active-clock reduced space: each clock held at 0 where
    /// it is reset before it is next read (the default; same verdicts and
    /// traces as on the full space, `explored_states` counts the reduced
    /// space).
    #[arg(long, conflicts_with = "full_space")]
    pub active_clocks: bool,
    /// Check on the full space, without the active-clock reduction (same
    /// verdicts and traces; more work).
    #[arg(long)]
    pub full_space: bool,
    /// How the symbolic engine computes the reachable set (same sets); by
    /// default chosen from the model's clocks.
    #[arg(long, value_enum)]
    pub reachability: Option<ReachabilityArg>,
    /// How the symbolic engine answers `E<> p`, `A[] p` and their
    /// negations before the reachable set is known (same verdicts and
    /// traces); by default `auto`. With `full`, every query is checked
    /// inside the whole reachable set and the explored states are always
    /// counted.
    #[arg(long, value_enum)]
    pub goal: Option<GoalArg>,
    /// Worker threads of the symbolic engine's BDD package; by default
    /// chosen from the cores and the model's size.
    #[arg(long, value_name = "N",
          value_parser = clap::value_parser!(u32).range(1..=64))]
    pub threads: Option<u32>,
    /// Entries of the symbolic engine's BDD apply cache (at most 2^30); by
    /// default chosen from the model's size.
    #[arg(long, value_name = "N",
          value_parser = clap::value_parser!(u64).range(1..=(1 << 30)))]
    pub cache: Option<u64>,
    /// Give up after this many seconds for the whole run (reading the
    /// model, encoding it, every query): the queries not answered by then
    /// are reported with the timeout as their error.
    #[arg(long, value_name = "SECONDS")]
    pub timeout: Option<f64>,
    /// Give up on each query after this many seconds (the counting of the
    /// explored states counts as one).
    #[arg(long, value_name = "SECONDS")]
    pub query_timeout: Option<f64>,
    /// Give up when the process holds more than this many MiB of memory; by
    /// default three quarters of the memory available when a check starts.
    #[arg(long, value_name = "MIB")]
    pub max_memory: Option<u64>,
    /// The explicit engine's limit on stored states.
    #[arg(long, value_name = "N")]
    pub max_states: Option<usize>,
    /// The symbolic engine's limit on BDD nodes; by default as many as fit
    /// in half the available memory.
    #[arg(long, value_name = "N")]
    pub max_nodes: Option<usize>,
}

#[derive(ClapArgs, Debug)]
pub(crate) struct ExportArgs {
    #[command(flatten)]
    pub input: Input,
    /// The target format.
    #[arg(long, value_enum)]
    pub to: OutputFormat,
    /// Queries to export instead of the file's; repeat for several.
    #[arg(short = 'q', long = "query", value_name = "QUERY")]
    pub queries: Vec<String>,
    /// Write here instead of stdout.
    #[arg(short, long, value_name = "FILE")]
    pub output: Option<PathBuf>,
}

#[derive(ClapArgs, Debug)]
pub(crate) struct DrawArgs {
    #[command(flatten)]
    pub input: Input,
    /// Write here instead of stdout.
    #[arg(short, long, value_name = "FILE")]
    pub output: Option<PathBuf>,
}

#[derive(ClapArgs, Debug)]
pub(crate) struct ReportArgs {
    #[command(flatten)]
    pub input: Input,
    /// A query to check instead of the file's; repeat for several.
    #[arg(short = 'q', long = "query", value_name = "QUERY")]
    pub queries: Vec<String>,
    /// The engine.
    #[arg(long, value_enum, default_value_t = Engine::Symbolic)]
    pub engine: Engine,
    /// Where to write the HTML page.
    #[arg(short, long, value_name = "FILE")]
    pub output: PathBuf,
}

#[derive(ClapArgs, Debug)]
pub(crate) struct InfoArgs {
    #[command(flatten)]
    pub input: Input,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub(crate) enum Engine {
    /// BDDs: the whole state space as sets, every operator a fixpoint.
    Symbolic,
    /// State by state: the reference oracle, for small models.
    Explicit,
}

/// `--reachability`: [`clocksmith::symbolic::Reachability`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum ReachabilityArg {
    /// Breadth-first, one layer per transition.
    Bfs,
    /// Partitions applied one after the other within an iteration.
    Chaining,
    /// One layer per action, each closed under time passing: fewer layers
    /// where clocks run long between actions (Fischer's protocol).
    DelayClosed,
}

impl From<ReachabilityArg> for clocksmith::symbolic::Reachability {
    fn from(r: ReachabilityArg) -> Self {
        match r {
            ReachabilityArg::Bfs => Self::Bfs,
            ReachabilityArg::Chaining => Self::Chaining,
            ReachabilityArg::DelayClosed => Self::DelayClosed,
        }
    }
}

/// `--goal`: [`clocksmith::symbolic::GoalSearch`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum GoalArg {
    /// Forward and backward interleaved, the backward side spending no
    /// more than the forward side; forward layers kept for later queries.
    Auto,
    /// The whole reachable set first.
    Full,
    /// Forward layers up to the first meeting the target.
    Forward,
    /// A backward fixpoint from the target.
    Backward,
    /// Both, each step to the side with the smaller frontier.
    Interleaved,
}

impl From<GoalArg> for clocksmith::symbolic::GoalSearch {
    fn from(g: GoalArg) -> Self {
        match g {
            GoalArg::Auto => Self::Auto,
            GoalArg::Full => Self::Full,
            GoalArg::Forward => Self::Forward,
            GoalArg::Backward => Self::Backward,
            GoalArg::Interleaved => Self::Interleaved,
        }
    }
}

#[derive(Clone, Copy, Debug, ValueEnum)]
pub enum InputFormat {
    /// UPPAAL's XML.
    Uppaal,
    /// TChecker's text format.
    Tchecker,
}

#[derive(Clone, Copy, Debug, ValueEnum)]
pub enum OutputFormat {
    /// NuSMV's SMV language.
    Smv,
    /// TChecker's text format.
    Tchecker,
    /// UPPAAL's XML.
    Uppaal,
}

impl From<InputFormat> for Format {
    fn from(f: InputFormat) -> Format {
        match f {
            InputFormat::Uppaal => Format::Uppaal,
            InputFormat::Tchecker => Format::TChecker,
        }
    }
}

impl From<OutputFormat> for Format {
    fn from(f: OutputFormat) -> Format {
        match f {
            OutputFormat::Smv => Format::Smv,
            OutputFormat::Tchecker => Format::TChecker,
            OutputFormat::Uppaal => Format::Uppaal,
        }
    }
}
