//! The work limits and figures of one check, and why a computation stopped.

use crate::bdd::{BddError, Manager};
use crate::check::budget::{Budget, Entered};
use crate::check::{CheckError, Direction, Frontier, Limit, Options, Progress, Reporter};
use crate::encode::EncodeError;
use crate::model::Expr;
use crate::relation::StateSet;
use std::time::Instant;

/// Why a fixpoint computation stopped early.
#[derive(Debug)]
pub(super) enum Fail {
    /// A BDD operation failed.
    Bdd(BddError),
    /// The encoder failed.
    Encode(EncodeError),
    /// A limit, a fault or an internal error.
    Check(CheckError),
    /// The query atom `atom` faults in the reachable states `bad`: a model
    /// error, whose run the caller holding the fixpoints finds
    /// (`witness::with_query_faults`).
    QueryFault { atom: Box<Expr>, bad: StateSet },
}

impl From<BddError> for Fail {
    fn from(e: BddError) -> Self {
        Fail::Bdd(e)
    }
}
impl From<EncodeError> for Fail {
    fn from(e: EncodeError) -> Self {
        match e {
            EncodeError::Bdd(b) => Fail::Bdd(b),
            e => Fail::Encode(e),
        }
    }
}
impl From<CheckError> for Fail {
    fn from(e: CheckError) -> Self {
        Fail::Check(e)
    }
}

/// The work limits and figures of one check. While it lives, its budget is
/// the one the BDD operations and the evaluator answer to.
pub(super) struct Work {
    pub start: Instant,
    budget: Budget,
    _entered: Entered,
    /// Fixpoint iterations so far.
    pub iterations: u64,
    /// Peak live nodes seen at iteration boundaries.
    pub peak_nodes: u64,
    /// What the check is doing, for the progress text.
    pub doing: String,
    /// The side of a goal-directed search that answered, if one did.
    pub direction: Option<Direction>,
    /// Tells [`Options::progress`] how far the check has got.
    reporter: Reporter,
}

impl Work {
    pub(crate) fn new(options: &Options) -> Work {
        let budget = Budget::new(options);
        let start = Instant::now();
        Work {
            start,
            _entered: budget.enter(),
            budget,
            iterations: 0,
            peak_nodes: 0,
            doing: "encoding".into(),
            direction: None,
            reporter: Reporter::new(options.progress.clone(), start),
        }
    }

    /// Called between fixpoint iterations: counts the iteration, samples
    /// the node count, and stops on a limit of the budget.
    pub(crate) fn step(&mut self, m: &Manager, doing: impl FnOnce() -> String) -> Result<(), Fail> {
        self.step_at(m, doing, None)
    }

    /// [`Work::step`] in layer `layer` of a forward search whose newest
    /// layer is `frontier` (for the progress report).
    pub(crate) fn step_layer(
        &mut self,
        m: &Manager,
        layer: usize,
        frontier: &StateSet,
        doing: impl FnOnce() -> String,
    ) -> Result<(), Fail> {
        self.step_at(m, doing, Some((layer, frontier)))
    }

    fn step_at(
        &mut self,
        m: &Manager,
        doing: impl FnOnce() -> String,
        layer: Option<(usize, &StateSet)>,
    ) -> Result<(), Fail> {
        self.iterations += 1;
        if let Some(n) = m.live_nodes() {
            self.peak_nodes = self.peak_nodes.max(n as u64);
        }
        m.tidy();
        if let Some(limit) = self.budget.reached() {
            self.doing = doing();
            return Err(Fail::Check(CheckError::Limit {
                limit,
                progress: self.progress(m),
            }));
        }
        if self.reporter.due() {
            self.doing = doing();
            let mut p = Progress::doing(self.doing.clone());
            if let Some((k, frontier)) = layer {
                p.layer = Some(k);
                p.frontier = Some(Frontier::Nodes(frontier.bdd().node_count()));
            }
            p.live_nodes = m.live_nodes();
            self.reporter.report(|| p);
        } else if self.iterations.is_multiple_of(64) {
            self.doing = doing();
        }
        Ok(())
    }

    /// "reachability layer 37, 1.2M nodes"
    pub(crate) fn progress(&self, m: &Manager) -> String {
        let nodes = m.live_nodes().unwrap_or(0);
        let nodes = if nodes >= 1_000_000 {
            format!("{:.1}M", nodes as f64 / 1e6)
        } else if nodes >= 1_000 {
            format!("{:.1}k", nodes as f64 / 1e3)
        } else {
            nodes.to_string()
        };
        format!("({}, {} nodes)", self.doing, nodes)
    }

    /// Turns a failure into the checker's error.
    pub(crate) fn error(&self, m: &Manager, f: Fail) -> CheckError {
        match f {
            Fail::Check(e) => e,
            Fail::Bdd(BddError::OutOfNodes { limit }) => CheckError::Limit {
                limit: Limit::Nodes(limit),
                progress: self.progress(m),
            },
            Fail::Bdd(BddError::Stopped(limit)) => CheckError::Limit {
                limit,
                progress: self.progress(m),
            },
            Fail::Bdd(e) => CheckError::Internal(format!("BDD operation failed: {e}")),
            Fail::Encode(e) => e.into(),
            Fail::QueryFault { .. } => {
                CheckError::Internal("a query's model error reached no run".into())
            }
        }
    }
}

/// `f` as the error of a check that has ended (its progress text, if a
/// limit, already in it).
pub(super) fn work_error(m: &crate::bdd::Manager, f: Fail) -> CheckError {
    // The progress text of a limit is already in the error.
    let w = Work::new(&Options::default());
    w.error(m, f)
}
