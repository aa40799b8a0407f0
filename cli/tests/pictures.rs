//! The pictures on the command line: `draw`, `check --trace-svg`, and
//! `report`, whose page is loaded in a real headless Chromium: it runs
//! without errors, and stepping (its own buttons, and the address) moves
//! the highlighted state.
//!
//! Chromium is found through `CLOCKSMITH_CHROMIUM` (`.ci/run` installs it
//! with `scripts/install-chromium` and sets it); without it the browser
//! tests say so on stderr and check nothing else.

use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn model(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/models")
        .join(name)
}

fn clocksmith(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_clocksmith"))
        .args(args)
        .output()
        .expect("the clocksmith binary runs")
}

/// A fresh directory for one test's files.
fn scratch(test: &str) -> PathBuf {
    let dir =
        std::env::temp_dir().join(format!("clocksmith-pictures-{}-{test}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    dir
}

fn texts(svg: &str) -> Vec<String> {
    let doc = roxmltree::Document::parse(svg).unwrap_or_else(|e| panic!("not XML ({e})"));
    doc.descendants()
        .filter(|n| n.has_tag_name("text"))
        .filter_map(|n| n.text().map(str::to_string))
        .collect()
}

#[test]
fn draw_writes_the_automata() {
    let dir = scratch("draw");
    let out_file = dir.join("model.svg");
    let file = model("handshake.xml");
    let out = clocksmith(&[
        "draw",
        file.to_str().unwrap(),
        "-o",
        out_file.to_str().unwrap(),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let svg = std::fs::read_to_string(&out_file).expect("written");
    let texts = texts(&svg);
    for t in [
        "Idle", "Waiting", "Done", "Ready", "Got", "req!", "req?", "ack!", "ack?", "v : 1..3",
    ] {
        assert!(texts.iter().any(|x| x == t), "no `{t}` in {texts:?}");
    }
    // Without -o, on stdout.
    let out = clocksmith(&["draw", file.to_str().unwrap()]);
    assert_eq!(String::from_utf8_lossy(&out.stdout), svg);
}

#[test]
fn check_writes_a_timeline_per_trace() {
    let dir = scratch("trace-svg");
    let run = dir.join("run.svg");
    let file = model("handshake.xml");
    let out = clocksmith(&[
        "check",
        file.to_str().unwrap(),
        "-q",
        "E<> Sender.Done and got == 3",
        "-q",
        "A[] sent < 3",
        "--trace-svg",
        run.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(1), "the second query fails");
    for path in [run.clone(), dir.join("run-2.svg")] {
        let svg =
            std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        let texts = texts(&svg);
        assert!(texts.iter().any(|t| t == "Sender") && texts.iter().any(|t| t == "Receiver"));
        assert!(
            texts.iter().any(|t| t == "req"),
            "the req synchronisation is drawn"
        );
    }
}

/// The Chromium binary, or `None` (said on stderr) when `CLOCKSMITH_CHROMIUM` is unset.
fn chromium() -> Option<PathBuf> {
    match std::env::var_os("CLOCKSMITH_CHROMIUM") {
        Some(p) => Some(PathBuf::from(p)),
        None => {
            eprintln!(
                "skipped: CLOCKSMITH_CHROMIUM is unset (scripts/install-chromium installs \
                 Chromium and prints its path)"
            );
            None
        }
    }
}

/// Chromium's DOM of `url` once its scripts have run; asserts that no
/// script error was logged.
fn dump_dom(chromium: &Path, url: &str) -> String {
    let out = Command::new(chromium)
        .args([
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--allow-file-access-from-files",
            "--enable-logging=stderr",
            "--v=0",
            "--virtual-time-budget=5000",
            "--dump-dom",
            url,
        ])
        .output()
        .expect("chromium runs");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "chromium failed on {url}:\n{stderr}");
    for line in stderr.lines().filter(|l| l.contains("CONSOLE")) {
        assert!(
            !line.contains("Uncaught") && !line.contains("Error"),
            "a script error on {url}: {line}"
        );
    }
    String::from_utf8_lossy(&out.stdout).into_owned()
}

/// The report and the data it embeds: each trace's states.
fn write_report(dir: &Path) -> (PathBuf, Value) {
    let page = dir.join("report.html");
    let file = model("handshake.xml");
    let out = clocksmith(&[
        "report",
        file.to_str().unwrap(),
        "-o",
        page.to_str().unwrap(),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let html = std::fs::read_to_string(&page).expect("written");
    let start = html
        .find("<script type=\"application/json\" id=\"traces\">")
        .expect("traces")
        + 44;
    let end = start + html[start..].find("</script>").expect("end of traces");
    let traces: Value = serde_json::from_str(&html[start..end]).expect("the traces are JSON");
    (page, traces)
}

/// The ids of the locations a state's processes are at.
fn location_ids(traces: &Value, t: usize, s: usize) -> Vec<String> {
    let locations = traces[t]["states"][s]["locations"]
        .as_array()
        .expect("locations");
    let mut ids: Vec<String> = locations
        .iter()
        .enumerate()
        .map(|(p, l)| format!("l-{p}-{}", l.as_u64().expect("an index")))
        .collect();
    ids.sort();
    ids
}

/// The ids of the elements of `html` whose class list holds `class`.
fn ids_with_class(html: &str, tag: &str, class: &str) -> Vec<String> {
    let mut ids = Vec::new();
    for chunk in html.split(&format!("<{tag} ")).skip(1) {
        let head = &chunk[..chunk.find('>').unwrap_or(chunk.len())];
        let attr = |name: &str| {
            let key = format!("{name}=\"");
            head.find(&key).map(|i| {
                let rest = &head[i + key.len()..];
                rest[..rest.find('"').unwrap_or(rest.len())].to_string()
            })
        };
        if attr("class").is_some_and(|c| c.split(' ').any(|w| w == class)) {
            ids.extend(attr("id"));
        }
    }
    ids.sort();
    ids
}

#[test]
fn the_report_steps_through_traces_in_a_browser() {
    let Some(chromium) = chromium() else { return };
    let dir = scratch("report");
    let (page, traces) = write_report(&dir);
    let url = format!("file://{}", page.display());

    // Loaded plain: the script ran, the first trace is at its initial state.
    let dom = dump_dom(&chromium, &url);
    assert!(
        dom.contains("data-ready=\"yes\""),
        "the page's script did not finish:\n{dom}"
    );
    assert_eq!(
        ids_with_class(&dom, "ellipse", "current"),
        location_ids(&traces, 0, 0)
    );

    // The address chooses the trace and the state: state 2 of the witness
    // (after its first synchronisation), with the edges taken into it.
    let dom = dump_dom(&chromium, &format!("{url}#t=0&s=2"));
    let at2 = ids_with_class(&dom, "ellipse", "current");
    assert_eq!(at2, location_ids(&traces, 0, 2));
    assert_ne!(
        at2,
        location_ids(&traces, 0, 0),
        "state 2 is elsewhere than state 0"
    );
    let taken: Vec<String> = traces[0]["steps"][1]["edges"]
        .as_array()
        .expect("edges")
        .iter()
        .map(|pe| format!("e-{}-{}", pe[0], pe[1]))
        .collect();
    let mut taken_sorted = taken.clone();
    taken_sorted.sort();
    assert_eq!(ids_with_class(&dom, "path", "taken"), taken_sorted);
    assert!(dom.contains("<b class=\"step\">2</b>"));

    // The page's own buttons: a harness page clicks "next" twice in an
    // iframe and writes down what the report highlights.
    let harness = dir.join("harness.html");
    std::fs::write(
        &harness,
        r##"<!DOCTYPE html><html><body><pre id="out">pending</pre>
<iframe id="f" src="report.html"></iframe>
<script>
const f = document.getElementById("f");
f.addEventListener("load", function () {
  const d = f.contentDocument;
  const lit = () => Array.from(d.querySelectorAll("#automata ellipse.current")).map(e => e.id).sort().join(" ");
  const lines = ["before=" + lit()];
  const next = d.querySelector("#trace-0 button[data-go=next]");
  next.click();
  setTimeout(function () {
    next.click();
    setTimeout(function () {
      lines.push("after=" + lit());
      lines.push("step=" + d.querySelector("#trace-0 .step").textContent);
      lines.push("column=" + d.querySelector("#trace-0 rect.column.current").dataset.first);
      document.getElementById("out").textContent = lines.join("\n");
    }, 100);
  }, 100);
});
</script></body></html>"##,
    )
    .expect("harness written");
    let dom = dump_dom(&chromium, &format!("file://{}", harness.display()));
    let out = dom
        .split("<pre id=\"out\">")
        .nth(1)
        .and_then(|s| s.split("</pre>").next())
        .expect("the harness's output");
    // The column holding state 2: its own, or a run of ticks it ends.
    let tick = |k: usize| traces[0]["steps"][k]["text"] == "tick";
    let mut column = 2;
    while column > 1 && tick(column - 1) && tick(column - 2) {
        column -= 1;
    }
    let lines: Vec<&str> = out.lines().collect();
    assert_eq!(
        lines,
        [
            format!("before={}", location_ids(&traces, 0, 0).join(" ")),
            format!("after={}", location_ids(&traces, 0, 2).join(" ")),
            "step=2".to_string(),
            format!("column={column}"),
        ],
        "the harness saw:\n{out}"
    );
}
