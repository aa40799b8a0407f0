//! The benchmark suite: each case checked the way a user of the command
//! line gets it with no flags (`clocksmith check FILE`, the model exported
//! to UPPAAL XML with its queries), side by side with NuSMV `-df` on the
//! SMV export (and, for Fischer's protocol, on an encoding written by
//! hand), in the same run; and parameter synthesis, symbolic against the
//! explicit sweep (one check per valuation). Every figure is the median of
//! several runs of a child process: CPU seconds (user + system) and
//! wall-clock seconds. The tools alternate within each run.
//!
//! ```text
//! cargo build --release -p clocksmith-cli
//! scripts/install-nusmv
//! cargo run --release --example suite_bench -- [--runs 3] [--budget 120] [--only CASE] [--json FILE]
//! ```
//!
//! The cases: `fischer-N` (K = 10, N = 6 … 16), `train-gate-N` (4, 6, 8),
//! `csma-cd-N` and `fddi-N` (3 … 8, TChecker's generators),
//! `line-tracer-table` and `line-tracer-interleave` (the table's queries,
//! base parameters and the interleaving variant), `synthesis-line-tracer`
//! and `synthesis-fischer` (2 processes, delays 1..=8). `--only` keeps the
//! cases whose name starts with its value (repeat it for several). A run
//! without an answer within the budget (CPU seconds, or ten times as many
//! wall-clock seconds) is killed and reported as such; the larger sizes of the same family are then left out for that
//! tool. NuSMV is `--nusmv`, else `CLOCKSMITH_NUSMV`, else
//! `target/nusmv/bin/NuSMV`; the command line is `--clocksmith`, else the
//! `clocksmith` binary next to this example's directory in the target
//! directory (built by `cargo build --release -p clocksmith-cli`).

use clap::Parser;
use clocksmith::check::Checker;
use clocksmith::explicit::ExplicitChecker;
use clocksmith::format::{self, Format};
use clocksmith::model::Network;
use clocksmith::models::line_tracer::{self, ParameterGrid, Params};
use clocksmith::models::{self as m};
use clocksmith::symbolic::SymbolicChecker;
use serde_json::{json, Value};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

#[derive(Parser)]
#[command(about = "The benchmark suite, against NuSMV, medians of several runs")]
struct Args {
    /// Runs per case and tool (the median is printed).
    #[arg(long, default_value_t = 3)]
    runs: usize,
    /// CPU seconds after which a run is killed (or ten times as many
    /// wall-clock seconds).
    #[arg(long, default_value_t = 120.0)]
    budget: f64,
    /// Only the cases whose name starts with this (repeat for several).
    #[arg(long, value_name = "CASE")]
    only: Vec<String>,
    /// Also write the figures to this file, as JSON.
    #[arg(long, value_name = "FILE")]
    json: Option<PathBuf>,
    /// The NuSMV binary.
    #[arg(long, value_name = "PATH")]
    nusmv: Option<PathBuf>,
    /// The clocksmith binary.
    #[arg(long, value_name = "PATH")]
    clocksmith: Option<PathBuf>,
    /// Leave NuSMV out.
    #[arg(long)]
    no_nusmv: bool,
    /// Internal: run one synthesis (`CASE ENGINE`) in this process and
    /// print how many valuations satisfy each query.
    #[arg(long, num_args = 2, value_names = ["CASE", "ENGINE"], hide = true)]
    synthesis_child: Option<Vec<String>>,
}

/// A tool's command for one case: what to run, and what it must answer.
struct Tool {
    /// `clocksmith`, `nusmv-export`, `nusmv-hand`, `symbolic` or `sweep`.
    name: &'static str,
    program: PathBuf,
    args: Vec<String>,
    /// How to read the answer from the output (the same in every run).
    reader: Reader,
}

#[derive(Clone, Copy)]
enum Reader {
    /// `clocksmith check`'s table: explored states and a verdict per query.
    Clocksmith,
    /// NuSMV's `-- specification … is true|false` lines.
    NuSmv,
    /// The synthesis child's one line.
    Line,
}

/// A goal of the issue for one case.
#[derive(Clone, Copy)]
enum Goal {
    /// clocksmith's median wall-clock seconds under this.
    Wall(f64),
    /// clocksmith's median CPU seconds under this.
    Cpu(f64),
    /// clocksmith's CPU seconds under NuSMV's on the export, and `Wall`.
    AheadOfNuSmv(f64),
    /// Symbolic synthesis at most this many times the sweep's CPU seconds.
    SymbolicWithin(f64),
    /// Symbolic synthesis in fewer CPU seconds than the sweep.
    SymbolicFaster,
}

impl Goal {
    fn describe(self) -> String {
        match self {
            Goal::Wall(s) => format!("< {s} s"),
            Goal::Cpu(s) => format!("< {s} s CPU"),
            Goal::AheadOfNuSmv(s) if s.is_finite() => format!("< {s} s, ahead of NuSMV"),
            Goal::AheadOfNuSmv(_) => "ahead of NuSMV".into(),
            Goal::SymbolicWithin(r) => format!("symbolic <= {r}x sweep"),
            Goal::SymbolicFaster => "symbolic < sweep".into(),
        }
    }
}

/// One benchmark: a family (for leaving out larger sizes after a run
/// without an answer), its size, its tools and its goal.
struct Case {
    name: String,
    family: &'static str,
    tools: Vec<Tool>,
    goal: Option<Goal>,
}

/// What the runs of one tool on one case gave.
#[derive(Default)]
struct Measured {
    cpu: Vec<f64>,
    wall: Vec<f64>,
    answer: Option<String>,
    /// Why there is no figure: no answer within the budget, an error, or a
    /// smaller size without an answer.
    problem: Option<String>,
}

impl Measured {
    fn cpu(&self) -> Option<f64> {
        median(&self.cpu)
    }
    fn wall(&self) -> Option<f64> {
        median(&self.wall)
    }
}

/// The median, rounded to milliseconds (the CPU figures are in ticks of
/// 10 ms anyway).
fn median(xs: &[f64]) -> Option<f64> {
    let mut v = xs.to_vec();
    v.sort_by(f64::total_cmp);
    v.get(v.len() / 2).map(|x| ms(*x))
}

fn ms(x: f64) -> f64 {
    (x * 1e3).round() / 1e3
}

/// Seconds of CPU used by this process's waited-for children so far
/// (Linux: `/proc/self/stat`, in clock ticks of 1/100 s).
fn children_cpu() -> Option<f64> {
    let stat = std::fs::read_to_string("/proc/self/stat").ok()?;
    // The fields after the command name, which is in parentheses; fields
    // 16 and 17 of stat(5) (cutime, cstime) are 14 and 15 of these.
    let fields: Vec<&str> = stat[stat.rfind(')')? + 2..].split_whitespace().collect();
    let ticks: f64 = fields.get(13)?.parse::<f64>().ok()? + fields.get(14)?.parse::<f64>().ok()?;
    Some(ticks / 100.0)
}

/// CPU seconds (user + system, all threads) a live process has used so far
/// (Linux: `/proc/PID/stat`).
fn process_cpu(pid: u32) -> Option<f64> {
    let stat = std::fs::read_to_string(format!("/proc/{pid}/stat")).ok()?;
    let fields: Vec<&str> = stat[stat.rfind(')')? + 2..].split_whitespace().collect();
    // Fields 14 and 15 of stat(5) (utime, stime).
    let ticks: f64 = fields.get(11)?.parse::<f64>().ok()? + fields.get(12)?.parse::<f64>().ok()?;
    Some(ticks / 100.0)
}

/// Whether a run has used up its budget: CPU seconds, since on a shared
/// machine the wall clock measures the other users too; ten times the
/// budget of wall-clock time as a backstop.
fn over_budget(pid: u32, start: Instant, budget: Duration) -> bool {
    let cpu = process_cpu(pid).unwrap_or(0.0);
    cpu > budget.as_secs_f64() || start.elapsed() > budget * 10
}

/// The outcome of one run of a tool.
enum Run {
    Done { cpu: f64, wall: f64, answer: String },
    OverBudget,
    Failed(String),
}

/// Runs `tool` once, killing it after `budget`.
fn run_once(tool: &Tool, budget: Duration) -> Run {
    let before = children_cpu();
    let start = Instant::now();
    let mut child = match Command::new(&tool.program)
        .args(&tool.args)
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
    {
        Ok(c) => c,
        Err(e) => return Run::Failed(format!("cannot run {}: {e}", tool.program.display())),
    };
    // Read the pipes on their own threads so that a talkative child never
    // blocks on a full pipe while we wait for it.
    let drain = |pipe: Option<Box<dyn std::io::Read + Send>>| {
        std::thread::spawn(move || {
            let mut s = String::new();
            if let Some(mut p) = pipe {
                let _ = p.read_to_string(&mut s);
            }
            s
        })
    };
    let out = drain(child.stdout.take().map(|p| Box::new(p) as _));
    let err = drain(child.stderr.take().map(|p| Box::new(p) as _));
    let status = loop {
        match child.try_wait() {
            Ok(Some(status)) => break Some(status),
            Ok(None) if over_budget(child.id(), start, budget) => {
                let _ = child.kill();
                let _ = child.wait();
                break None;
            }
            Ok(None) => std::thread::sleep(Duration::from_millis(2)),
            Err(e) => return Run::Failed(format!("waiting for {}: {e}", tool.name)),
        }
    };
    let wall = start.elapsed().as_secs_f64();
    let cpu = match (before, children_cpu()) {
        (Some(a), Some(b)) => b - a,
        _ => wall,
    };
    let stdout = out.join().unwrap_or_default();
    let stderr = err.join().unwrap_or_default();
    let Some(status) = status else {
        return Run::OverBudget;
    };
    // clocksmith check exits with 1 when a query fails: an answer.
    let answered =
        status.success() || (matches!(tool.reader, Reader::Clocksmith) && status.code() == Some(1));
    if !answered {
        return Run::Failed(format!(
            "{} exited with {status}: {}{}",
            tool.name,
            stderr.trim(),
            stdout.lines().last().unwrap_or("")
        ));
    }
    match read_answer(tool.reader, &stdout) {
        Ok(answer) => Run::Done { cpu, wall, answer },
        Err(e) => Run::Failed(format!("{}: {e}", tool.name)),
    }
}

/// The answer in a tool's output, to compare across runs and tools.
fn read_answer(reader: Reader, stdout: &str) -> Result<String, String> {
    match reader {
        Reader::Clocksmith => {
            let mut lines = stdout.lines();
            let states = lines
                .next()
                .and_then(|l| l.split(": ").nth(1))
                .and_then(|l| l.split(' ').next())
                .ok_or("no state count")?;
            let verdicts: Vec<&str> = lines
                .filter_map(|l| l.split_whitespace().next())
                .filter_map(|w| match w {
                    "holds" => Some("holds"),
                    // The table shouts a failure.
                    "FAILS" | "fails" => Some("fails"),
                    _ => None,
                })
                .collect();
            if verdicts.is_empty() {
                return Err(format!("no verdict in `{stdout}`"));
            }
            Ok(format!("{states} states, {}", verdicts.join(" ")))
        }
        Reader::NuSmv => {
            let verdicts: Vec<&str> = stdout
                .split("-- specification ")
                .skip(1)
                .map(|chunk| {
                    let t = chunk.find("  is true").unwrap_or(usize::MAX);
                    let f = chunk.find("  is false").unwrap_or(usize::MAX);
                    if t < f {
                        "holds"
                    } else {
                        "fails"
                    }
                })
                .collect();
            if verdicts.is_empty() {
                return Err("no specification answered".into());
            }
            Ok(verdicts.join(" "))
        }
        Reader::Line => Ok(stdout.trim().to_string()),
    }
}

/// Writes `text` to `dir/name`, the path as an argument.
fn write(dir: &Path, name: &str, text: &str) -> Result<String, String> {
    let path = dir.join(name);
    std::fs::write(&path, text).map_err(|e| format!("{}: {e}", path.display()))?;
    Ok(path.display().to_string())
}

/// Where the two tools are.
struct Programs {
    clocksmith: PathBuf,
    nusmv: Option<PathBuf>,
    this: PathBuf,
}

/// The tools of a model case: clocksmith on the UPPAAL export, NuSMV on
/// the SMV export, and NuSMV on `hand` when given.
fn model_tools(
    p: &Programs,
    dir: &Path,
    name: &str,
    net: &Network,
    queries: &[String],
    hand: Option<String>,
) -> Result<Vec<Tool>, String> {
    let refs: Vec<&str> = queries.iter().map(String::as_str).collect();
    // The queries go on the command line: UPPAAL's files cannot hold the
    // line tracer's nested ones.
    let xml = format::export(Format::Uppaal, net, &[]).map_err(|e| format!("{name}: {e}"))?;
    let mut args = vec!["check".into(), write(dir, &format!("{name}.xml"), &xml)?];
    for q in queries {
        args.extend(["-q".to_string(), q.clone()]);
    }
    let mut tools = vec![Tool {
        name: "clocksmith",
        program: p.clocksmith.clone(),
        args,
        reader: Reader::Clocksmith,
    }];
    if let Some(nusmv) = &p.nusmv {
        match format::export(Format::Smv, net, &refs) {
            Ok(smv) => tools.push(Tool {
                name: "nusmv-export",
                program: nusmv.clone(),
                args: vec!["-df".into(), write(dir, &format!("{name}.smv"), &smv)?],
                reader: Reader::NuSmv,
            }),
            Err(e) => eprintln!("{name}: no SMV export: {e}"),
        }
        if let Some(hand) = hand {
            tools.push(Tool {
                name: "nusmv-hand",
                program: nusmv.clone(),
                args: vec![
                    "-df".into(),
                    write(dir, &format!("{name}_hand.smv"), &hand)?,
                ],
                reader: Reader::NuSmv,
            });
        }
    }
    Ok(tools)
}

/// The synthesis cases' tools: this program run as a child, once per engine.
fn synthesis_tools(p: &Programs, case: &str) -> Vec<Tool> {
    ["symbolic", "sweep"]
        .into_iter()
        .map(|engine| Tool {
            name: engine,
            program: p.this.clone(),
            args: vec!["--synthesis-child".into(), case.into(), engine.into()],
            reader: Reader::Line,
        })
        .collect()
}

/// Every case of the suite, in order.
fn cases(p: &Programs, dir: &Path, only: &[String]) -> Result<Vec<Case>, String> {
    let wanted = |name: &str| only.is_empty() || only.iter().any(|o| name.starts_with(o.as_str()));
    let mut out = Vec::new();
    let k = 10;
    for n in 6..=16 {
        let name = format!("fischer-{n}");
        if !wanted(&name) {
            continue;
        }
        let net = m::fischer(n, k, false).map_err(|e| e.to_string())?;
        let hand = Some(m::fischer_smv_by_hand(n, k));
        let tools = model_tools(p, dir, &name, &net, &[m::fischer_mutex_query(n)], hand)?;
        let goal = match n {
            10 => Some(Goal::AheadOfNuSmv(5.0)),
            12 | 14 => Some(Goal::AheadOfNuSmv(f64::INFINITY)),
            16 => Some(Goal::Wall(60.0)),
            _ => None,
        };
        out.push(Case {
            name,
            family: "fischer",
            tools,
            goal,
        });
    }
    for n in [4, 6, 8] {
        let name = format!("train-gate-{n}");
        if !wanted(&name) {
            continue;
        }
        let net = m::train_gate(n).map_err(|e| e.to_string())?;
        let queries = [m::train_gate_mutex_query(n), "A[] not deadlock".to_string()];
        let tools = model_tools(p, dir, &name, &net, &queries, None)?;
        let goal = match n {
            6 => Some(Goal::Wall(2.0)),
            8 => Some(Goal::Wall(30.0)),
            _ => None,
        };
        out.push(Case {
            name,
            family: "train-gate",
            tools,
            goal,
        });
    }
    for n in 3..=8 {
        let name = format!("csma-cd-{n}");
        if wanted(&name) {
            let net = m::csma_cd(n, 808, 26).map_err(|e| e.to_string())?;
            let tools = model_tools(
                p,
                dir,
                &name,
                &net,
                &[m::csma_cd_collision_query(n, 26)],
                None,
            )?;
            let goal = (n == 3).then_some(Goal::Wall(10.0));
            out.push(Case {
                name,
                family: "csma-cd",
                tools,
                goal,
            });
        }
    }
    for n in 3..=8 {
        let name = format!("fddi-{n}");
        if wanted(&name) {
            let net = m::fddi(n, 50 * n, 20, 0).map_err(|e| e.to_string())?;
            let tools = model_tools(p, dir, &name, &net, &[m::fddi_token_query(n)], None)?;
            let goal = (n == 3).then_some(Goal::Wall(10.0));
            out.push(Case {
                name,
                family: "fddi",
                tools,
                goal,
            });
        }
    }
    let table: Vec<String> = line_tracer::queries().into_iter().map(|q| q.text).collect();
    for (name, interleave, goal) in [
        ("line-tracer-table", false, Goal::Cpu(0.3)),
        ("line-tracer-interleave", true, Goal::Wall(3.0)),
    ] {
        if wanted(name) {
            let params = Params {
                interleave,
                ..Params::default()
            };
            let net = line_tracer::line_tracer(&params).map_err(|e| e.to_string())?;
            let tools = model_tools(p, dir, name, &net, &table, None)?;
            out.push(Case {
                name: name.into(),
                family: name,
                tools,
                goal: Some(goal),
            });
        }
    }
    for (name, goal) in [
        ("synthesis-line-tracer", Goal::SymbolicWithin(2.0)),
        ("synthesis-fischer", Goal::SymbolicFaster),
    ] {
        if wanted(name) {
            out.push(Case {
                name: name.into(),
                family: name,
                tools: synthesis_tools(p, name),
                goal: Some(goal),
            });
        }
    }
    Ok(out)
}

/// The parametric network and the queries of a synthesis case.
fn synthesis_case(case: &str) -> Result<(Network, Vec<String>), String> {
    match case {
        "synthesis-line-tracer" => {
            let net =
                line_tracer::line_tracer_parametric(&Params::default(), &ParameterGrid::PAPER)
                    .map_err(|e| e.to_string())?;
            // Query 8 and `A[] not C.unwanted` (query 5), as the line
            // tracer example's `--synthesize`.
            let queries = line_tracer::queries()
                .into_iter()
                .filter(|q| q.id == "8" || q.id == "5")
                .map(|q| q.text)
                .collect();
            Ok((net, queries))
        }
        "synthesis-fischer" => {
            let net = m::fischer_parametric(2, (1, 8), (1, 8), false).map_err(|e| e.to_string())?;
            Ok((net, vec![m::fischer_mutex_query(2)]))
        }
        other => Err(format!("no synthesis case `{other}`")),
    }
}

/// The child of a synthesis case: synthesizes each query on one checker of
/// `engine` and prints how many valuations satisfy it.
fn synthesis_child(case: &str, engine: &str) -> Result<(), String> {
    let (net, queries) = synthesis_case(case)?;
    let mut checker: Box<dyn Checker> = match engine {
        "symbolic" => Box::new(SymbolicChecker::new(&net).map_err(|e| e.to_string())?),
        "sweep" => Box::new(ExplicitChecker::new(&net).map_err(|e| e.to_string())?),
        other => return Err(format!("no engine `{other}`")),
    };
    let mut counts = Vec::new();
    for q in &queries {
        let s = checker.synthesize(q).map_err(|e| e.to_string())?;
        counts.push(format!("{} of {}", s.count(), s.total()));
    }
    println!("{}", counts.join(", "));
    Ok(())
}

/// `a / b` rounded for the table, if both exist.
fn ratio(a: Option<f64>, b: Option<f64>) -> Option<f64> {
    match (a, b) {
        (Some(a), Some(b)) if b > 0.0 => Some(a / b),
        _ => None,
    }
}

fn cell(x: Option<f64>, m: &Measured) -> String {
    match (x, &m.problem) {
        (Some(x), _) => format!("{x:.3}"),
        (None, Some(p)) => p.clone(),
        (None, None) => "-".into(),
    }
}

/// Whether the case met its goal, judged on the medians.
fn judge(goal: Goal, by_tool: &BTreeMap<&str, Measured>) -> Option<bool> {
    let get = |t: &str| by_tool.get(t);
    match goal {
        Goal::Wall(s) => Some(get("clocksmith")?.wall()? < s),
        Goal::Cpu(s) => Some(get("clocksmith")?.cpu()? < s),
        Goal::AheadOfNuSmv(s) => {
            let c = get("clocksmith")?;
            let cpu = c.cpu()?;
            // NuSMV without an answer within the budget is behind.
            let ahead = get("nusmv-export")?.cpu().is_none_or(|n| cpu < n);
            Some(c.wall()? < s && ahead)
        }
        Goal::SymbolicWithin(r) => Some(get("symbolic")?.cpu()? <= r * get("sweep")?.cpu()?),
        Goal::SymbolicFaster => Some(get("symbolic")?.cpu()? < get("sweep")?.cpu()?),
    }
}

fn main() -> Result<(), String> {
    let args = Args::parse();
    if let Some(child) = &args.synthesis_child {
        return synthesis_child(&child[0], &child[1]);
    }
    let this = std::env::current_exe().map_err(|e| e.to_string())?;
    // target/release/examples/suite_bench -> target/release/clocksmith
    let clocksmith = args.clocksmith.clone().unwrap_or_else(|| {
        this.parent()
            .and_then(Path::parent)
            .map(|d| d.join("clocksmith"))
            .unwrap_or_else(|| "clocksmith".into())
    });
    if !clocksmith.exists() {
        return Err(format!(
            "no clocksmith binary at {}: build it with `cargo build --release -p clocksmith-cli`, or say --clocksmith PATH",
            clocksmith.display()
        ));
    }
    let stale = |bin: &Path| -> Option<bool> {
        let t = |p: &Path| std::fs::metadata(p).and_then(|m| m.modified()).ok();
        Some(t(bin)? < t(&this)?)
    };
    if stale(&clocksmith) == Some(true) {
        eprintln!(
            "note: {} is older than this example: rebuild it (`cargo build --release -p clocksmith-cli`) to measure the same sources",
            clocksmith.display()
        );
    }
    let nusmv = if args.no_nusmv {
        None
    } else {
        let path = args
            .nusmv
            .clone()
            .or_else(|| std::env::var_os("CLOCKSMITH_NUSMV").map(PathBuf::from))
            .unwrap_or_else(|| {
                PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("target/nusmv/bin/NuSMV")
            });
        if path.exists() {
            Some(path)
        } else {
            eprintln!(
                "no NuSMV at {} (scripts/install-nusmv builds it): clocksmith alone",
                path.display()
            );
            None
        }
    };
    let programs = Programs {
        clocksmith,
        nusmv,
        this,
    };
    let dir = std::env::temp_dir().join(format!("clocksmith-suite-bench-{}", std::process::id()));
    std::fs::create_dir_all(&dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let result = run_suite(&args, &programs, &dir);
    let _ = std::fs::remove_dir_all(&dir);
    result
}

fn run_suite(args: &Args, programs: &Programs, dir: &Path) -> Result<(), String> {
    let cases = cases(programs, dir, &args.only)?;
    let budget = Duration::from_secs_f64(args.budget.max(0.1));
    let runs = args.runs.max(1);
    eprintln!(
        "{} cases, {runs} runs each, budget {} s per run",
        cases.len(),
        args.budget
    );
    // (family, tool) pairs that ran out of budget: larger sizes are left out.
    let mut gave_up: Vec<(&str, &str)> = Vec::new();
    let mut rows = Vec::new();
    let mut json_cases = Vec::new();
    for case in &cases {
        let mut by_tool: BTreeMap<&str, Measured> = BTreeMap::new();
        for tool in &case.tools {
            let m = by_tool.entry(tool.name).or_default();
            if gave_up.contains(&(case.family, tool.name)) {
                m.problem = Some("left out (smaller size: no answer)".into());
            }
        }
        for _ in 0..runs {
            for tool in &case.tools {
                let m = by_tool.entry(tool.name).or_default();
                if m.problem.is_some() {
                    continue;
                }
                match run_once(tool, budget) {
                    Run::Done { cpu, wall, answer } => {
                        if let Some(prev) = &m.answer {
                            if *prev != answer {
                                return Err(format!(
                                    "{}: {} answered `{answer}`, earlier `{prev}`",
                                    case.name, tool.name
                                ));
                            }
                        }
                        m.answer = Some(answer);
                        m.cpu.push(cpu);
                        m.wall.push(wall);
                    }
                    Run::OverBudget => {
                        m.problem = Some(format!("no answer in {} s CPU", args.budget));
                        m.cpu.clear();
                        m.wall.clear();
                        gave_up.push((case.family, tool.name));
                    }
                    Run::Failed(e) => {
                        eprintln!("{}: {e}", case.name);
                        m.problem = Some("error".into());
                    }
                }
            }
        }
        check_agreement(&case.name, &by_tool)?;
        let row = report_case(case, &by_tool);
        eprintln!("{}", row.1);
        json_cases.push(row.0);
        rows.push(row.1);
    }
    println!();
    println!(
        "Medians of {runs} runs; CPU and wall-clock seconds of each child process; \
         ratios are the other tool's CPU seconds over clocksmith's (symbolic's for synthesis): \
         above 1, clocksmith is faster."
    );
    println!();
    println!(
        "| case | clocksmith CPU s | wall s | NuSMV export CPU s | NuSMV hand CPU s | export / clocksmith | hand / clocksmith | answer | goal | met |"
    );
    println!("|---|---|---|---|---|---|---|---|---|---|");
    for r in &rows {
        println!("{r}");
    }
    let doc = json!({
        "runs": runs,
        "budget_seconds": args.budget,
        "cases": json_cases,
    });
    let text = serde_json::to_string_pretty(&doc).map_err(|e| e.to_string())?;
    println!();
    println!("{text}");
    if let Some(path) = &args.json {
        std::fs::write(path, text + "\n").map_err(|e| format!("{}: {e}", path.display()))?;
    }
    Ok(())
}

/// The verdicts of clocksmith and of NuSMV on its export must be the same
/// (the export's first `SPEC` is its own `AG !err`, which must hold), as
/// must the two synthesis engines' answers.
fn check_agreement(case: &str, by_tool: &BTreeMap<&str, Measured>) -> Result<(), String> {
    let answer = |t: &str| by_tool.get(t).and_then(|m| m.answer.clone());
    if let (Some(c), Some(n)) = (answer("clocksmith"), answer("nusmv-export")) {
        let ours: Vec<&str> = c.split(", ").nth(1).unwrap_or("").split(' ').collect();
        let theirs: Vec<&str> = n.split(' ').collect();
        if theirs.first() != Some(&"holds") || theirs[1..] != ours[..] {
            return Err(format!(
                "{case}: clocksmith says `{c}`, NuSMV on the export `{n}`"
            ));
        }
    }
    if let (Some(c), Some(h)) = (answer("clocksmith"), answer("nusmv-hand")) {
        let ours = c.split(", ").nth(1).unwrap_or("");
        if ours != h {
            return Err(format!(
                "{case}: clocksmith says `{c}`, NuSMV on the hand encoding `{h}`"
            ));
        }
    }
    if let (Some(s), Some(w)) = (answer("symbolic"), answer("sweep")) {
        if s != w {
            return Err(format!("{case}: symbolic synthesis `{s}`, the sweep `{w}`"));
        }
    }
    Ok(())
}

/// The JSON object and the markdown row of one case.
fn report_case(case: &Case, by_tool: &BTreeMap<&str, Measured>) -> (Value, String) {
    let none = Measured::default();
    let get = |t: &str| by_tool.get(t).unwrap_or(&none);
    let is_synthesis = by_tool.contains_key("symbolic");
    let (main, other1, other2) = if is_synthesis {
        (get("symbolic"), get("sweep"), &none)
    } else {
        (get("clocksmith"), get("nusmv-export"), get("nusmv-hand"))
    };
    let met = case.goal.and_then(|g| judge(g, by_tool));
    let fmt_ratio = |r: Option<f64>| r.map_or("-".to_string(), |r| format!("{r:.2}"));
    let r1 = ratio(other1.cpu(), main.cpu());
    let r2 = ratio(other2.cpu(), main.cpu());
    let row = format!(
        "| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |",
        case.name,
        cell(main.cpu(), main),
        cell(main.wall(), main),
        cell(other1.cpu(), other1),
        cell(other2.cpu(), other2),
        fmt_ratio(r1),
        fmt_ratio(r2),
        main.answer.clone().unwrap_or_default(),
        case.goal.map(Goal::describe).unwrap_or_default(),
        match met {
            Some(true) => "yes",
            Some(false) => "no",
            None => "-",
        }
    );
    let tools: serde_json::Map<String, Value> = by_tool
        .iter()
        .map(|(name, m)| {
            (
                name.to_string(),
                json!({
                    "cpu_seconds": m.cpu(),
                    "wall_seconds": m.wall(),
                    "cpu_runs": m.cpu.iter().map(|x| ms(*x)).collect::<Vec<_>>(),
                    "answer": m.answer,
                    "problem": m.problem,
                }),
            )
        })
        .collect();
    let value = json!({
        "case": case.name,
        "tools": tools,
        // NuSMV on the export (the sweep, for synthesis) over clocksmith's
        // CPU seconds, and NuSMV on the hand encoding over clocksmith's.
        "ratio_export": r1,
        "ratio_hand": r2,
        "goal": case.goal.map(Goal::describe),
        "goal_met": met,
    });
    (value, row)
}
