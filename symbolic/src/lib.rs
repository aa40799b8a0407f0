//! The engine of clocksmith: the network IR and its builder, the discrete-time
//! semantics, the explicit-state checker that serves as the reference oracle,
//! and the symbolic (BDD) checker.
//!
//! The modules are layered; `scripts/module-graph` prints the graph of
//! their `use crate::` edges and fails on a cycle:
//!
//! - `syntax` (text) → `model` (the IR) → `semantics` (the meaning,
//!   executable) → `ctl` (resolved formulas) → `trace` (replay, display) →
//!   `check` (what checkers share: the trait, options, verdicts, synthesis
//!   results, vacuity) → `explicit` (the oracle): each uses only modules
//!   before it;
//! - `bdd` (the only module naming a BDD crate) → `encode` (variables and
//!   expressions as BDDs) → `relation` (transition partitions, state sets):
//!   each uses the ones before it and `model` and `semantics`;
//! - `symbolic` (the symbolic checker) uses both lines, all but `syntax`
//!   and `explicit`;
//! - `models` (ready-made networks) uses `model`; `format` (other tools'
//!   files) uses `syntax`, `model` and `ctl`; `testing` (random networks
//!   and the differential harness) uses the first line up to `check`;
//!   `draw` (pictures, feature `draw`) uses `model`, `semantics` and `check`.
//!
//! `bdd`, `encode` and `relation` are private: the public API speaks of
//! networks, formulas, verdicts and traces.
//!
//! # Features
//!
//! None is on by default.
//!
//! - `testing`: the `testing` module: random networks and queries, their
//!   shrinking, and the differential harness that runs an engine against the
//!   explicit oracle; for the crate's own tests and for anyone testing an
//!   engine. It brings in `rand` (its generators are seeded `StdRng`s), which
//!   the engine itself does not need: [`semantics::simulate`] runs on the
//!   crate's own [`semantics::SplitMix64`].
//! - `biodivine`: a second BDD backend, biodivine-lib-bdd, beside the default
//!   OxiDD, chosen at run time by setting [`symbolic::SymbolicOptions::backend`] to
//!   [`symbolic::Backend::Biodivine`]; used for differential testing of the symbolic
//!   checker.
//! - `draw`: the `draw` module: the automata of a network and traces as SVG
//!   pictures ([`model::Network::to_svg`], [`semantics::Trace::to_svg`]) and
//!   a static HTML report. It brings in layout-rs (a Graphviz-dot-style
//!   layered layout in pure Rust, without dependencies) for the automata.
//! - `serde`: `serde::Serialize` for verdicts ([`check::Verdict`], with its
//!   trace by names, [`trace::TraceView`]), states, traces and statistics
//!   ([`check::Stats`]): the command line's `--json` is these serialised.

mod bdd;
pub mod check;
pub mod ctl;
#[cfg(feature = "draw")]
pub mod draw;
mod encode;
pub mod explicit;
pub mod format;
pub mod model;
pub mod models;
mod relation;
pub mod semantics;
pub mod symbolic;
pub mod syntax;
#[cfg(feature = "testing")]
pub mod testing;
pub mod trace;

/// Whether this crate was compiled with optimisations (`opt-level` above
/// 0). Unoptimised, the engine is more than ten times slower: a debug
/// `cargo test` of a crate that depends on it can set
/// `[profile.dev.package.clocksmith-symbolic] opt-level = 3` in its own
/// `Cargo.toml` to build only the engine optimised.
pub fn optimised_build() -> bool {
    !matches!(env!("CLOCKSMITH_ENGINE_OPT_LEVEL"), "" | "0")
}
