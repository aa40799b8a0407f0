//! `--synthesize`: the line tracer with the sensor delay `DS`, the actuator
//! delay `DA` and the sensor distance `10 * K` as network parameters over
//! [`ParameterGrid::PAPER`], and the valuations for which query 8 and
//! `A[] not C.unwanted` hold, by the symbolic checker (or by the explicit
//! sweep with `--engine explicit`); `--synthesize-plot` draws them and
//! `--synthesize-bench` times both engines side by side.

use super::{checker, explain, Engine};
use clocksmith::check::Synthesis;
use clocksmith::model::{Network, Valuation};
use clocksmith::models::line_tracer::{line_tracer_parametric, queries, ParameterGrid, Params};
use std::path::Path;
use std::time::Instant;

/// The queries synthesized for: (id, text).
pub(crate) fn targets() -> Vec<(&'static str, String)> {
    ["8", "5"]
        .iter()
        .filter_map(|id| queries().into_iter().find(|q| q.id == *id))
        .map(|q| (q.id, q.text))
        .collect()
}

/// The parametric network of `p` over [`ParameterGrid::PAPER`].
pub(crate) fn network(p: &Params) -> Result<Network, String> {
    line_tracer_parametric(p, &ParameterGrid::PAPER)
        .map_err(|e| format!("the parameters make no model: {e}"))
}

/// Each target's id and synthesis.
type Results = Vec<(&'static str, Synthesis)>;

/// Synthesizes every target on one checker of `engine`; with the seconds
/// it took in all (the checker's construction included).
pub(crate) fn synthesize_all(engine: Engine, net: &Network) -> Result<(Results, f64), String> {
    let start = Instant::now();
    let mut c = checker(engine, net).map_err(|e| explain(net, e))?;
    let mut out = Vec::new();
    for (id, text) in targets() {
        let s = c.synthesize(&text).map_err(|e| explain(net, e))?;
        out.push((id, s));
    }
    Ok((out, start.elapsed().as_secs_f64()))
}

/// The value of parameter `name` in `v`.
fn value(s: &Synthesis, v: &Valuation, name: &str) -> i64 {
    let i = s
        .parameters()
        .iter()
        .position(|p| p.name == name)
        .expect("the line tracer's parameters are DS, DA and K");
    v.0[i]
}

/// What the query does at (ds, da, k).
#[derive(Clone, Copy, PartialEq, Eq)]
enum Cell {
    Holds,
    Fails,
    /// The model commits an error (the robot leaves the modelled area).
    Fault,
}

fn cell(s: &Synthesis, ds: i64, da: i64, k: i64) -> Cell {
    let v = Valuation(
        s.parameters()
            .iter()
            .map(|p| match p.name.as_str() {
                "DS" => ds,
                "DA" => da,
                _ => k,
            })
            .collect(),
    );
    if s.contains(&v) {
        Cell::Holds
    } else if s.faulty().binary_search(&v).is_ok() {
        Cell::Fault
    } else {
        Cell::Fails
    }
}

/// One grid per `da`, side by side: a row per distance (largest first), a
/// column per `ds`; `#` where the query holds, `.` where it fails, `x`
/// where the model commits an error.
fn grids(s: &Synthesis) -> String {
    let sp = ParameterGrid::PAPER;
    let mut out = String::new();
    for da in sp.da.0..=sp.da.1 {
        out.push_str(&format!("      da = {da:<11}"));
    }
    out.push('\n');
    for k in (sp.k.0..=sp.k.1).rev() {
        for da in sp.da.0..=sp.da.1 {
            out.push_str(&format!("  {:>3} |", sp.distance(k)));
            for ds in sp.ds.0..=sp.ds.1 {
                out.push_str(match cell(s, ds, da, k) {
                    Cell::Holds => " #",
                    Cell::Fails => " .",
                    Cell::Fault => " x",
                });
            }
            out.push_str("   ");
        }
        out.push('\n');
    }
    for _ in sp.da.0..=sp.da.1 {
        out.push_str("      +");
        for ds in sp.ds.0..=sp.ds.1 {
            out.push_str(&format!(" {ds}"));
        }
        out.push_str("   ");
    }
    out.push_str(
        "\n        ds →  (rows: sensor distance = 10·K; # holds, . fails, x model error)\n",
    );
    out
}

/// `--synthesize`: prints the safe region of each target; draws it to
/// `plot` if given.
pub(crate) fn run(engine: Engine, p: &Params, plot: Option<&Path>) -> Result<(), String> {
    let net = network(p)?;
    println!(
        "line tracer synthesis: ds ∈ 1..=6, da ∈ 1..=4, sensor distance ∈ 100..=200 step 10 \
         ({} valuations), engine {engine:?}",
        net.valuation_count()
    );
    let (results, seconds) = synthesize_all(engine, &net)?;
    for (id, s) in &results {
        println!("\nquery {id}: {s}");
        println!("{}", grids(s));
        if let Some(v) = s.failing().first() {
            println!(
                "  e.g. fails at ds = {}, da = {}, distance = {}",
                value(s, v, "DS"),
                value(s, v, "DA"),
                ParameterGrid::PAPER.distance(value(s, v, "K"))
            );
        }
    }
    println!("\ntotal: {seconds:.3} s");
    if let Some(path) = plot {
        draw(path, &results).map_err(|e| format!("cannot draw {}: {e}", path.display()))?;
        println!("plot: {}", path.display());
    }
    Ok(())
}

/// `--synthesize-bench N`: both engines over the whole grid, `n` runs each
/// (alternating), the median of each and their ratio (wall-clock seconds,
/// checker construction included; the answers must agree). On this model
/// the explicit sweep is far faster: each valuation has about a thousand
/// states on one deterministic trajectory, while the BDDs of 264 diverging
/// trajectories at once are large.
pub(crate) fn bench(p: &Params, n: usize) -> Result<(), String> {
    let net = network(p)?;
    let n = n.max(1);
    let (mut sym, mut exp) = (Vec::new(), Vec::new());
    let mut answers = None;
    for _ in 0..n {
        let (a, ts) = synthesize_all(Engine::Symbolic, &net)?;
        let (b, te) = synthesize_all(Engine::Explicit, &net)?;
        for ((_, x), (_, y)) in a.iter().zip(&b) {
            if x.valuations() != y.valuations() {
                return Err(format!("the engines disagree on `{}`", x.query()));
            }
        }
        answers = Some(a);
        sym.push(ts);
        exp.push(te);
    }
    let median = |v: &mut Vec<f64>| {
        v.sort_by(f64::total_cmp);
        v[v.len() / 2]
    };
    let (ms, me) = (median(&mut sym), median(&mut exp));
    println!(
        "line tracer synthesis over {} valuations, queries 8 and 5, {n} runs each, medians:",
        net.valuation_count()
    );
    println!("  symbolic, the split it chooses:         {ms:8.3} s");
    println!("  explicit sweep, one check per valuation: {me:8.3} s");
    println!(
        "  symbolic / explicit: {:.2} (explicit / symbolic: {:.4})",
        ms / me,
        me / ms
    );
    for (id, s) in answers.iter().flatten() {
        println!("  query {id}: holds for {} of {}", s.count(), s.total());
    }
    Ok(())
}

/// One panel per (query, da): a cell per (ds, distance), safe or unsafe.
fn draw(path: &Path, results: &[(&str, Synthesis)]) -> Result<(), Box<dyn std::error::Error>> {
    use plotters::prelude::*;
    let sp = ParameterGrid::PAPER;
    let (cols, rows) = ((sp.da.1 - sp.da.0 + 1) as usize, results.len());
    let root = SVGBackend::new(path, (260 * cols as u32 + 40, 280 * rows as u32 + 110))
        .into_drawing_area();
    root.fill(&WHITE)?;
    let (title, rest) = root.split_vertically(40);
    title.titled(
        "Line tracer: parameter valuations where each query holds",
        ("sans-serif", 20),
    )?;
    let (body, legend) = rest.split_vertically(280 * rows as u32);
    let safe = RGBColor(102, 187, 106);
    let unsafe_ = RGBColor(229, 115, 115);
    let fault = RGBColor(158, 158, 158);
    let panels = body.split_evenly((rows, cols));
    for (r, (id, s)) in results.iter().enumerate() {
        for (c, da) in (sp.da.0..=sp.da.1).enumerate() {
            let area = &panels[r * cols + c];
            let caption = format!("query {id}, da = {da}");
            let mut chart = ChartBuilder::on(area)
                .caption(caption, ("sans-serif", 14))
                .margin(8)
                .x_label_area_size(30)
                .y_label_area_size(40)
                .build_cartesian_2d(
                    (sp.ds.0 as f64 - 0.5)..(sp.ds.1 as f64 + 0.5),
                    (sp.distance(sp.k.0) as f64 - 5.0)..(sp.distance(sp.k.1) as f64 + 5.0),
                )?;
            chart
                .configure_mesh()
                .disable_mesh()
                .x_desc("ds")
                .y_desc("sensor distance")
                .x_labels(6)
                .y_labels(6)
                .x_label_formatter(&|v| format!("{v:.0}"))
                .y_label_formatter(&|v| format!("{v:.0}"))
                .draw()?;
            let mut cells = Vec::new();
            for ds in sp.ds.0..=sp.ds.1 {
                for k in sp.k.0..=sp.k.1 {
                    let (x, y) = (ds as f64, sp.distance(k) as f64);
                    let colour = match cell(s, ds, da, k) {
                        Cell::Holds => safe,
                        Cell::Fails => unsafe_,
                        Cell::Fault => fault,
                    };
                    cells.push(Rectangle::new(
                        [(x - 0.45, y - 4.5), (x + 0.45, y + 4.5)],
                        colour.filled(),
                    ));
                }
            }
            chart.draw_series(cells)?;
        }
    }
    let items = [
        (safe, "holds (safe)"),
        (unsafe_, "fails (unsafe)"),
        (fault, "model error (y leaves its range)"),
    ];
    for (i, (colour, label)) in items.iter().enumerate() {
        let x = 40 + 220 * i as i32;
        legend.draw(&Rectangle::new([(x, 20), (x + 24, 40)], colour.filled()))?;
        legend.draw(&Text::new(*label, (x + 32, 24), ("sans-serif", 16)))?;
    }
    root.present()?;
    Ok(())
}
