//! The reachable state graph, built breadth-first, with the pieces the
//! labelling needs: successors and predecessors (compressed rows), the
//! deterministic tick successor, which states have an action transition,
//! which are time-locks, and the breadth-first tree for shortest traces.
//!
//! **Time-locks.** A state without any successor gets a self-loop (the
//! implicit [`Transition::Stutter`]), so every path is infinite; it is not a
//! tick, so a time-lock has no time-divergent path.

use super::bits::Bits;
use super::store::{Layout, StateStore};
use crate::check::budget::stopped;
use crate::check::{CheckError, Frontier, Limit, Options, Progress, Reporter};
use crate::model::Network;
use crate::semantics::{FaultReport, Semantics, State, Trace, Transition};

/// "No state".
pub(crate) const NONE: u32 = u32::MAX;

/// The work limits of one call, checked every few thousand steps; while it
/// lives, its budget is also the one function evaluation and `select`
/// enumeration answer to (`crate::check::budget`).
#[derive(Debug)]
pub(crate) struct Budget {
    limits: crate::check::budget::Budget,
    _entered: crate::check::budget::Entered,
    countdown: u32,
    /// Tells [`Options::progress`] how far the call has got.
    reporter: Reporter,
}

impl Budget {
    /// The budget of a call starting now.
    pub(crate) fn new(options: &Options) -> Self {
        let limits = crate::check::budget::Budget::new(options);
        Budget {
            _entered: limits.enter(),
            limits,
            countdown: 0,
            reporter: Reporter::new(options.progress.clone(), std::time::Instant::now()),
        }
    }

    /// Counts one unit of work; every 4096 units, ends the call if it ran out
    /// of time or memory or was cancelled (`progress` says how far it got).
    pub(crate) fn step(&mut self, progress: impl FnOnce() -> String) -> Result<(), CheckError> {
        self.step_with(progress, None)
    }

    /// [`Budget::step`] in a search that has explored `explored` of the
    /// `found` states it found (for the progress report).
    pub(crate) fn step_search(
        &mut self,
        explored: usize,
        found: usize,
        progress: impl FnOnce() -> String,
    ) -> Result<(), CheckError> {
        self.step_with(
            progress,
            Some(Frontier::States(found.saturating_sub(explored))),
        )
    }

    fn step_with(
        &mut self,
        progress: impl FnOnce() -> String,
        frontier: Option<Frontier>,
    ) -> Result<(), CheckError> {
        if self.countdown > 0 {
            self.countdown -= 1;
            return Ok(());
        }
        self.countdown = 4095;
        if self.reporter.due() {
            let text = progress();
            self.reporter.report(|| {
                let mut p = Progress::doing(text.clone());
                p.frontier = frontier;
                p
            });
            return self.limits_reached(|| text);
        }
        self.limits_reached(progress)
    }

    /// An error if the call ran out of time or memory or was cancelled.
    fn limits_reached(&mut self, progress: impl FnOnce() -> String) -> Result<(), CheckError> {
        match self.limits.reached() {
            Some(limit) => Err(CheckError::Limit {
                limit,
                progress: progress(),
            }),
            None => Ok(()),
        }
    }
}

/// The reachable state graph of a network with given caps.
#[derive(Debug)]
pub(crate) struct Graph {
    /// The clock caps it was built with.
    pub(crate) caps: Vec<i64>,
    layout: Layout,
    store: StateStore,
    succ_start: Vec<usize>,
    succ: Vec<u32>,
    pred_start: Vec<usize>,
    pred: Vec<u32>,
    /// The tick successor of each state, `NONE` if time cannot pass.
    pub(crate) tick: Vec<u32>,
    /// States with at least one enabled action transition.
    pub(crate) has_action: Bits,
    /// States without any successor (given a stutter self-loop).
    pub(crate) timelock: Bits,
    /// The breadth-first tree: the state each was discovered from.
    parent: Vec<u32>,
    /// The number of initial states: they are the states `0..roots`.
    pub(crate) roots: u32,
}

impl Graph {
    /// Explores the states reachable from the initial state breadth-first.
    ///
    /// # Errors
    /// A model fault in a reachable state (the first met in breadth-first
    /// order, so one at the fewest transitions from the initial state) with
    /// its shortest trace; a work limit.
    pub(crate) fn build(
        net: &Network,
        caps: &[i64],
        options: &Options,
        budget: &mut Budget,
    ) -> Result<Graph, CheckError> {
        let sem = Semantics::with_caps(net, caps);
        let layout = Layout::new(net, sem.caps());
        let mut store = StateStore::new(layout.stride);
        let mut buf = vec![0u64; layout.stride];
        let full = |stored: usize| CheckError::Limit {
            limit: Limit::States(options.limits.max_states.unwrap_or(stored)),
            progress: format!("stored {stored} states"),
        };
        // The initial states first (several when a process has several
        // initial locations), so that they are `0..roots`.
        let mut parent = Vec::new();
        for s in sem.initial_states() {
            layout.pack(&s, &mut buf);
            if store.intern(&buf).ok_or_else(|| full(0))?.1 {
                parent.push(NONE);
            }
        }
        let roots = parent.len() as u32;
        let mut succ_start = vec![0usize];
        let mut succ = Vec::new();
        let mut tick = Vec::new();
        let mut has_action = Vec::new();
        let mut timelock = Vec::new();
        let mut state = sem.initial();
        let mut targets = Vec::new();
        let mut i = 0usize;
        while i < store.len() {
            let found = store.len();
            budget.step_search(i, found, || {
                format!("explored {i} of {found} states found so far")
            })?;
            layout.unpack_into(store.get(i as u32), &mut state);
            let successors = match sem.successors_unchecked(&state) {
                Ok(s) => s,
                Err(fault) => {
                    if let Some(e) = stopped(&fault.kind, &format!("stored {} states", store.len()))
                    {
                        return Err(e);
                    }
                    let ids = tree_path(&parent, i as u32);
                    let trace = materialize(&sem, &layout, &store, &ids, None)?;
                    return Err(CheckError::Fault(Box::new(FaultReport::new(
                        sem.network(),
                        fault,
                        trace,
                    ))));
                }
            };
            targets.clear();
            let (mut t_succ, mut action) = (NONE, false);
            for (t, s) in &successors {
                layout.pack(s, &mut buf);
                let (id, new) = store.intern(&buf).ok_or_else(|| full(store.len()))?;
                if new {
                    if options.limits.max_states.is_some_and(|m| store.len() > m) {
                        return Err(full(store.len() - 1));
                    }
                    parent.push(i as u32);
                }
                if *t == Transition::Tick {
                    t_succ = id;
                } else {
                    action = true;
                }
                targets.push(id);
            }
            timelock.push(successors.is_empty());
            if successors.is_empty() {
                targets.push(i as u32);
            }
            targets.sort_unstable();
            targets.dedup();
            succ.extend_from_slice(&targets);
            succ_start.push(succ.len());
            tick.push(t_succ);
            has_action.push(action);
            i += 1;
        }
        let n = store.len();
        let (pred_start, pred) = reverse(n, &succ_start, &succ);
        Ok(Graph {
            caps: sem.caps().to_vec(),
            layout,
            store,
            succ_start,
            succ,
            pred_start,
            pred,
            tick,
            has_action: Bits::from_fn(n, |k| has_action[k]),
            timelock: Bits::from_fn(n, |k| timelock[k]),
            parent,
            roots,
        })
    }

    /// The number of reachable states.
    pub(crate) fn len(&self) -> usize {
        self.store.len()
    }

    /// The number of edges (distinct source–target pairs, stutter loops included).
    pub(crate) fn edges(&self) -> usize {
        self.succ.len()
    }

    /// The successors of `s` (a time-lock's is itself).
    pub(crate) fn succ(&self, s: u32) -> &[u32] {
        &self.succ[self.succ_start[s as usize]..self.succ_start[s as usize + 1]]
    }

    /// The predecessors of `s`.
    pub(crate) fn pred(&self, s: u32) -> &[u32] {
        &self.pred[self.pred_start[s as usize]..self.pred_start[s as usize + 1]]
    }

    /// The state `id`.
    pub(crate) fn state(&self, id: u32) -> State {
        self.layout.unpack(self.store.get(id))
    }

    /// Unpacks the state `id` into `s`.
    pub(crate) fn state_into(&self, id: u32, s: &mut State) {
        self.layout.unpack_into(self.store.get(id), s)
    }

    /// A shortest path from an initial state to `id` (both included).
    pub(crate) fn path_from_initial(&self, id: u32) -> Vec<u32> {
        tree_path(&self.parent, id)
    }

    /// The trace following the state ids `ids` (the first must be the
    /// initial state, each next a successor), looping back to index
    /// `loop_start` if given.
    pub(crate) fn trace(
        &self,
        net: &Network,
        ids: &[u32],
        loop_start: Option<usize>,
    ) -> Result<Trace, CheckError> {
        let sem = Semantics::with_caps(net, &self.caps);
        materialize(&sem, &self.layout, &self.store, ids, loop_start)
    }
}

/// The path of the breadth-first tree from the root to `id`.
fn tree_path(parent: &[u32], id: u32) -> Vec<u32> {
    let mut path = vec![id];
    let mut cur = id;
    while let Some(&p) = parent.get(cur as usize) {
        if p == NONE {
            break;
        }
        path.push(p);
        cur = p;
    }
    path.reverse();
    path
}

/// Predecessor rows from successor rows.
fn reverse(n: usize, succ_start: &[usize], succ: &[u32]) -> (Vec<usize>, Vec<u32>) {
    let mut start = vec![0usize; n + 1];
    for &t in succ {
        start[t as usize + 1] += 1;
    }
    for k in 0..n {
        start[k + 1] += start[k];
    }
    let mut fill = start.clone();
    let mut pred = vec![0u32; succ.len()];
    for s in 0..n {
        for &t in &succ[succ_start[s]..succ_start[s + 1]] {
            pred[fill[t as usize]] = s as u32;
            fill[t as usize] += 1;
        }
    }
    (start, pred)
}

/// A [`Trace`] along state ids, with the transitions found again by
/// computing successors (the first transition leading to the next state;
/// [`Transition::Stutter`] for a time-lock's self-loop).
fn materialize(
    sem: &Semantics<'_>,
    layout: &Layout,
    store: &StateStore,
    ids: &[u32],
    loop_start: Option<usize>,
) -> Result<Trace, CheckError> {
    let internal = |what: String| CheckError::Internal(format!("explicit checker: {what}"));
    let states: Vec<State> = ids.iter().map(|&id| layout.unpack(store.get(id))).collect();
    let Some(initial) = states.first().cloned() else {
        return Err(internal("empty trace".into()));
    };
    let mut steps = Vec::with_capacity(states.len().saturating_sub(1));
    for pair in states.windows(2) {
        let (a, b) = (&pair[0], &pair[1]);
        let mut succ = sem
            .successors_unchecked(a)
            .map_err(|f| internal(format!("fault on a trace: {f}")))?;
        let t = if succ.is_empty() && a == b {
            Transition::Stutter
        } else {
            // A tick first where an action leads to the same state, so that
            // the cycle of a fair lasso shows its tick.
            let tick = succ
                .iter()
                .position(|(t, s)| *t == Transition::Tick && s == b);
            let k = tick
                .or_else(|| succ.iter().position(|(_, s)| s == b))
                .ok_or_else(|| internal("a trace step is not a transition".into()))?;
            succ.swap_remove(k).0
        };
        steps.push((t, b.clone()));
    }
    Ok(Trace {
        initial,
        steps,
        loop_start,
    })
}
