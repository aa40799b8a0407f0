//! NuSMV on clocksmith's SMV export of Fischer's protocol against NuSMV on
//! a discrete-time encoding of the same protocol written by hand
//! ([`fischer_smv_by_hand`]), in the same run: `NuSMV -df` (no forward reachable
//! set: mutual exclusion of all pairs, `AG`, by the backward fixpoint
//! alone), CPU seconds of the NuSMV process, the median of several runs,
//! and the ratio export / hand.
//!
//! ```text
//! cargo run -p clocksmith-symbolic --release --example smv_bench -- \
//!   [--runs R] [--k K] [--json FILE] [--dump DIR] [--nusmv PATH] [N ...]
//! ```
//!
//! N defaults to 6, 8 and 10, K to 10, R to 3. NuSMV is `--nusmv`, else
//! `CLOCKSMITH_NUSMV`, else `target/nusmv/bin/NuSMV` (`scripts/install-nusmv`
//! builds it). `--dump DIR` also keeps the two SMV files of each N in
//! `DIR`. Both models must give the same verdict (mutual exclusion holds),
//! and the export's `SPEC AG !err` must hold: the run stops otherwise.

use clocksmith_symbolic::format::smv::export;
use clocksmith_symbolic::models::{fischer, fischer_mutex_query, fischer_smv_by_hand};
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

/// Seconds of CPU used by this process's waited-for children so far
/// (Linux: `/proc/self/stat`, in clock ticks of 1/100 s), or `None`.
fn children_cpu() -> Option<f64> {
    let stat = std::fs::read_to_string("/proc/self/stat").ok()?;
    // The fields after the command name, which is in parentheses.
    let rest = &stat[stat.rfind(')')? + 2..];
    let fields: Vec<&str> = rest.split_whitespace().collect();
    // Fields 16 and 17 of stat(5) (cutime, cstime) are 14 and 15 here.
    let ticks: f64 = fields.get(13)?.parse::<f64>().ok()? + fields.get(14)?.parse::<f64>().ok()?;
    Some(ticks / 100.0)
}

/// Runs `NuSMV -df` on `file`: CPU seconds (wall-clock if the CPU time
/// cannot be read) and the verdicts of its `SPEC`s in order.
fn run_nusmv(nusmv: &Path, file: &Path) -> Result<(f64, Vec<bool>), String> {
    let cpu = children_cpu();
    let wall = Instant::now();
    let out = Command::new(nusmv)
        .arg("-df")
        .arg(file)
        .output()
        .map_err(|e| format!("cannot run {}: {e}", nusmv.display()))?;
    let wall = wall.elapsed().as_secs_f64();
    let secs = match (cpu, children_cpu()) {
        (Some(a), Some(b)) => b - a,
        _ => wall,
    };
    let stdout = String::from_utf8_lossy(&out.stdout);
    if !out.status.success() {
        return Err(format!(
            "NuSMV failed on {}:\n{}\n{stdout}",
            file.display(),
            String::from_utf8_lossy(&out.stderr)
        ));
    }
    let verdicts = stdout
        .split("-- specification ")
        .skip(1)
        .map(|chunk| {
            let t = chunk.find("  is true").unwrap_or(usize::MAX);
            let f = chunk.find("  is false").unwrap_or(usize::MAX);
            t < f
        })
        .collect();
    Ok((secs, verdicts))
}

fn median(mut xs: Vec<f64>) -> f64 {
    xs.sort_by(f64::total_cmp);
    xs[xs.len() / 2]
}

fn main() -> Result<(), String> {
    let mut runs = 3usize;
    let mut k = 10i64;
    let mut json: Option<PathBuf> = None;
    let mut dump: Option<PathBuf> = None;
    let mut nusmv: Option<PathBuf> = None;
    let mut ns = Vec::new();
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        let mut value = |name: &str| args.next().ok_or(format!("{name} needs a value"));
        match a.as_str() {
            "--runs" => {
                runs = value("--runs")?
                    .parse()
                    .map_err(|e| format!("--runs: {e}"))?
            }
            "--k" => k = value("--k")?.parse().map_err(|e| format!("--k: {e}"))?,
            "--json" => json = Some(value("--json")?.into()),
            "--dump" => dump = Some(value("--dump")?.into()),
            "--nusmv" => nusmv = Some(value("--nusmv")?.into()),
            n => ns.push(n.parse::<i64>().map_err(|e| format!("N `{n}`: {e}"))?),
        }
    }
    if ns.is_empty() {
        ns = vec![6, 8, 10];
    }
    let nusmv = nusmv
        .or_else(|| std::env::var_os("CLOCKSMITH_NUSMV").map(PathBuf::from))
        .unwrap_or_else(|| {
            PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../target/nusmv/bin/NuSMV")
        });
    let dir = match &dump {
        Some(d) => d.clone(),
        None => std::env::temp_dir().join(format!("clocksmith-smv-bench-{}", std::process::id())),
    };
    std::fs::create_dir_all(&dir).map_err(|e| format!("{}: {e}", dir.display()))?;

    println!("NuSMV -df, Fischer K = {k}, mutual exclusion of all pairs (AG, backward fixpoint)");
    println!("CPU seconds of NuSMV, median of {runs} runs, export and hand encoding alternating");
    println!(
        "{:>3}  {:>10}  {:>10}  {:>7}  {:>10}  {:>10}",
        "N", "export s", "hand s", "ratio", "export KB", "hand KB"
    );
    let mut rows = Vec::new();
    for &n in &ns {
        let net = fischer(n, k, false).map_err(|e| e.to_string())?;
        let query = fischer_mutex_query(n);
        let exported = export(&net, &[query.as_str()]).map_err(|e| e.to_string())?;
        let hand = fischer_smv_by_hand(n, k);
        let export_file = dir.join(format!("fischer{n}_export.smv"));
        let hand_file = dir.join(format!("fischer{n}_hand.smv"));
        for (file, text) in [(&export_file, &exported), (&hand_file, &hand)] {
            std::fs::write(file, text).map_err(|e| format!("{}: {e}", file.display()))?;
        }
        let (mut te, mut th) = (Vec::new(), Vec::new());
        for _ in 0..runs.max(1) {
            let (s, v) = run_nusmv(&nusmv, &export_file)?;
            if v != [true, true] {
                return Err(format!(
                    "N = {n}: the export's verdicts are {v:?}, not [true, true]"
                ));
            }
            te.push(s);
            let (s, v) = run_nusmv(&nusmv, &hand_file)?;
            if v != [true] {
                return Err(format!(
                    "N = {n}: the hand encoding's verdicts are {v:?}, not [true]"
                ));
            }
            th.push(s);
        }
        let (e, h) = (median(te), median(th));
        let ratio = if h > 0.0 { e / h } else { f64::NAN };
        println!(
            "{n:>3}  {e:>10.2}  {h:>10.2}  {ratio:>7.2}  {:>10}  {:>10}",
            exported.len() / 1024,
            hand.len() / 1024
        );
        rows.push(format!(
            "{{\"n\": {n}, \"k\": {k}, \"runs\": {runs}, \"export_cpu_seconds\": {e:.3}, \
             \"hand_cpu_seconds\": {h:.3}, \"ratio\": {ratio:.3}, \"export_bytes\": {}, \
             \"hand_bytes\": {}}}",
            exported.len(),
            hand.len()
        ));
    }
    if dump.is_none() {
        let _ = std::fs::remove_dir_all(&dir);
    }
    if let Some(path) = json {
        let text = format!("{{\"nusmv_fischer\": [\n  {}\n]}}\n", rows.join(",\n  "));
        std::fs::write(&path, text).map_err(|e| format!("{}: {e}", path.display()))?;
    }
    Ok(())
}
