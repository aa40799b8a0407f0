//! Progress of a long check, told to an observer the caller gives in
//! [`Options::progress`](super::Options::progress).

use std::fmt;
use std::sync::Arc;
use std::time::{Duration, Instant};

/// How far a check has got: what it is doing, the layer or iteration it is
/// at, the size of its frontier and the time since it started.
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub struct Progress {
    /// What the check is doing, in words: `reachability layer 37`,
    /// `E[ U ] iteration 4`, `explored 120000 of 180000 states found so far`.
    pub doing: String,
    /// The breadth-first layer of a forward search (symbolic reachability,
    /// the explicit checker's exploration: the depth reached), if it is in
    /// one.
    pub layer: Option<usize>,
    /// The frontier of a forward search: BDD nodes of the newest layer
    /// (symbolic) or states found but not yet explored (explicit).
    pub frontier: Option<Frontier>,
    /// Live BDD nodes (symbolic, where the backend counts them).
    pub live_nodes: Option<usize>,
    /// Since the call started.
    pub elapsed: Duration,
}

/// The size of a search's frontier, in the unit of its engine.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Frontier {
    /// BDD nodes of the set of states found in the last layer.
    Nodes(usize),
    /// States found and not yet explored.
    States(usize),
}

/// "reachability layer 37, frontier 12.3k nodes, 1.2M live nodes"
impl fmt::Display for Progress {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.doing)?;
        match self.frontier {
            Some(Frontier::Nodes(n)) => write!(f, ", frontier {} nodes", short(n))?,
            Some(Frontier::States(n)) => write!(f, ", frontier {} states", short(n))?,
            None => {}
        }
        if let Some(n) = self.live_nodes {
            write!(f, ", {} live nodes", short(n))?;
        }
        Ok(())
    }
}

/// 950, 12.3k, 1.2M.
fn short(n: usize) -> String {
    if n >= 1_000_000 {
        format!("{:.1}M", n as f64 / 1e6)
    } else if n >= 1_000 {
        format!("{:.1}k", n as f64 / 1e3)
    } else {
        n.to_string()
    }
}

/// The function told of a check's progress, a few times a second at most
/// (see [`Options::progress`](super::Options::progress)).
#[derive(Clone)]
pub struct ProgressObserver(Arc<dyn Fn(&Progress) + Send + Sync>);

impl ProgressObserver {
    /// An observer calling `f`.
    pub fn new(f: impl Fn(&Progress) + Send + Sync + 'static) -> Self {
        ProgressObserver(Arc::new(f))
    }
}

impl fmt::Debug for ProgressObserver {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("ProgressObserver(..)")
    }
}

/// The least time between two reports.
const EVERY: Duration = Duration::from_millis(200);

/// Tells an observer, if there is one, at most every [`EVERY`].
#[derive(Clone, Debug)]
pub(crate) struct Reporter {
    observer: Option<ProgressObserver>,
    start: Instant,
    last: Option<Instant>,
}

impl Reporter {
    /// A reporter for a call starting at `start`.
    pub(crate) fn new(observer: Option<ProgressObserver>, start: Instant) -> Reporter {
        Reporter {
            observer,
            start,
            last: None,
        }
    }

    /// Whether a report is due now (only with an observer).
    pub(crate) fn due(&self) -> bool {
        self.observer.is_some() && self.last.is_none_or(|t| t.elapsed() >= EVERY)
    }

    /// Tells the observer; `make` gives the progress without the time.
    pub(crate) fn report(&mut self, make: impl FnOnce() -> Progress) {
        if let Some(observer) = &self.observer {
            let mut p = make();
            p.elapsed = self.start.elapsed();
            (observer.0)(&p);
            self.last = Some(Instant::now());
        }
    }
}

impl Progress {
    /// Progress doing `doing`, with nothing more known yet.
    pub(crate) fn doing(doing: String) -> Progress {
        Progress {
            doing,
            layer: None,
            frontier: None,
            live_nodes: None,
            elapsed: Duration::ZERO,
        }
    }
}
