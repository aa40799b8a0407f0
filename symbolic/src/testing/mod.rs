//! Random networks and formulas, a differential harness, a shrinker and CTL
//! laws: the tools that check the checkers. Enabled by the cargo feature
//! `testing` (the crate's own tests turn it on).
//!
//! Nothing here looks inside an engine. Cases are generated as plain
//! descriptions ([`NetDesc`], [`ast::Query`]),
//! lowered through the public builder, and every engine is driven only
//! through the [`Checker`](crate::check::Checker) trait, so the answers are
//! compared as a user would see them.
//!
//! - [`gen_case`] turns a seed into a [`Case`]: a network of 1–3 processes
//!   (some instances of one template) with clocks, bounded integers, a
//!   table, channels of every kind, functions, and — in about one case in
//!   seven — a reachable model error (an update out of range, a division by
//!   zero, a bad index, a negative clock reset, a missing `return`); plus a
//!   few random nested CTL formulas over its names.
//! - [`compare`] asks several engines the same questions about one network
//!   and reports the first [`Disagreement`]; it also checks that every trace
//!   they return replays on the semantics ([`check_trace`]).
//! - [`shrink`] reduces a disagreeing case while the disagreement persists,
//!   and [`run_campaign`] ties it together: generate, compare, shrink, and
//!   report the seed and the minimal case as a ready-to-paste test.
//! - [`laws`] and [`check_laws`] test one engine against CTL identities
//!   (`A[] p` ≡ `not E<> not p`, …), comparing the number of satisfying
//!   states, not just the verdict; [`run_law_campaign`] runs them on many
//!   cases.
//!
//! ```
//! use clocksmith_symbolic::check::Options;
//! use clocksmith_symbolic::explicit::ExplicitChecker;
//! use clocksmith_symbolic::testing::{gen_case, run_campaign, Engine, GenConfig};
//!
//! // A case: a network description and queries, printable as a test.
//! let case = gen_case(7, &GenConfig::default());
//! let net = case.net.build().expect("generated networks are valid");
//! assert!(!net.processes().is_empty());
//! println!("{case}");
//!
//! // Two engines that must agree: here the explicit checker twice, with
//! // options that must not change any answer.
//! let explicit = |options: Options| {
//!     Engine::new("explicit", move |net| {
//!         Ok(Box::new(ExplicitChecker::with_options(net, options.clone())?))
//!     })
//! };
//! let engines = [explicit(Options::new()), explicit(Options::new().max_states(1 << 20))];
//! let stats = run_campaign(0, 50, &GenConfig::default(), &engines)
//!     .unwrap_or_else(|failure| panic!("{failure}"));
//! assert_eq!(stats.cases, 50);
//! ```
//!
//! Why a feature rather than `#[doc(hidden)]`: the module is a supported
//! tool for anyone writing or changing an engine (and documented as such),
//! but a model's user never needs it, so it stays out of the default build
//! and API surface.

mod campaign;
mod compare;
mod gen_net;
mod gen_query;
mod laws;
mod lower;
mod print;
mod shrink;

pub use campaign::{run_campaign, CampaignFailure, CampaignStats};
pub use compare::{
    check_trace, compare, compare_engines, initial_state, run_case, Agreement, CaseError,
    Disagreement, Engine, MakeChecker, Question,
};
pub use gen_net::gen_network;
pub use gen_query::gen_query;
pub use laws::{check_laws, laws, run_law_campaign, Law, LawFailure, LawViolation};
pub use print::{expr_text, query_text, stmts_text};
pub use shrink::{shrink, Shrunk};

use crate::model::{ChannelKind, Direction, LocationKind, Type};
use crate::syntax::ast;
use rand::rngs::StdRng;
use rand::SeedableRng;

/// A network described as plain data: what the generator produces, the
/// shrinker edits and [`NetDesc::build`] lowers through
/// [`NetworkBuilder`](crate::model::NetworkBuilder). Its `Display` is Rust
/// code making the same builder calls (expressions as text).
#[derive(Clone, Debug, PartialEq, Eq, Default)]
pub struct NetDesc {
    /// Global declarations, in order.
    pub decls: Vec<DeclDesc>,
    /// Templates (a plain automaton is a template without parameters).
    pub templates: Vec<TemplateDesc>,
    /// The system: one process per entry, in order.
    pub system: Vec<InstanceDesc>,
    /// Channel priority groups, lowest first (see
    /// [`NetworkBuilder::channel_priorities`](crate::model::NetworkBuilder::channel_priorities));
    /// empty for none.
    pub channel_priorities: Vec<Vec<String>>,
    /// Process priority groups of template names, lowest first; empty for none.
    pub process_priorities: Vec<Vec<String>>,
}

/// A declaration, global or local to a template.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum DeclDesc {
    /// `const name = value`.
    Const {
        /// Name.
        name: String,
        /// Value.
        value: i64,
    },
    /// A network parameter `param name: lo..=hi` (global only).
    Param {
        /// Name.
        name: String,
        /// Smallest value.
        lo: i64,
        /// Largest value.
        hi: i64,
    },
    /// A bounded integer `name: lo..=hi = init`.
    Int {
        /// Name.
        name: String,
        /// Smallest value.
        lo: i64,
        /// Largest value.
        hi: i64,
        /// Initial value.
        init: i64,
    },
    /// A boolean.
    Bool {
        /// Name.
        name: String,
        /// Initial value.
        init: bool,
    },
    /// An array of bounded integers.
    IntArray {
        /// Name.
        name: String,
        /// Smallest value of each element.
        lo: i64,
        /// Largest value of each element.
        hi: i64,
        /// Initial values, one per element.
        init: Vec<i64>,
    },
    /// A clock.
    Clock {
        /// Name.
        name: String,
    },
    /// A lookup table.
    Table {
        /// Name.
        name: String,
        /// Entries.
        values: Vec<i64>,
    },
    /// A channel.
    Channel {
        /// Name.
        name: String,
        /// Its kind.
        kind: ChannelKind,
    },
    /// An array of channels.
    ChannelArray {
        /// Name.
        name: String,
        /// The kind of every element.
        kind: ChannelKind,
        /// Number of elements.
        len: u32,
    },
    /// A function.
    Function {
        /// Name.
        name: String,
        /// Parameters.
        params: Vec<(String, Type)>,
        /// Result type, `None` for a function called for its effect.
        returns: Option<Type>,
        /// Body.
        body: Vec<ast::Stmt>,
    },
}

impl DeclDesc {
    /// The declared name.
    pub fn name(&self) -> &str {
        match self {
            DeclDesc::Const { name, .. }
            | DeclDesc::Param { name, .. }
            | DeclDesc::Int { name, .. }
            | DeclDesc::Bool { name, .. }
            | DeclDesc::IntArray { name, .. }
            | DeclDesc::Clock { name }
            | DeclDesc::Table { name, .. }
            | DeclDesc::Channel { name, .. }
            | DeclDesc::ChannelArray { name, .. }
            | DeclDesc::Function { name, .. } => name,
        }
    }
}

/// A template (or plain automaton).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct TemplateDesc {
    /// Name.
    pub name: String,
    /// Integer parameters `name: lo..=hi`.
    pub params: Vec<(String, i64, i64)>,
    /// Local declarations.
    pub decls: Vec<DeclDesc>,
    /// Locations; the first one is the initial location (others may be
    /// initial too, [`LocationDesc::also_initial`]).
    pub locations: Vec<LocationDesc>,
    /// Edges.
    pub edges: Vec<EdgeDesc>,
}

/// A location.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct LocationDesc {
    /// Name.
    pub name: String,
    /// Normal, urgent or committed.
    pub kind: LocationKind,
    /// Invariant, if any.
    pub invariant: Option<ast::Expr>,
    /// Clocks stopped here (stopwatches).
    pub stopped: Vec<String>,
    /// One more initial location (not the first), so that the network has
    /// several initial states.
    pub also_initial: bool,
}

/// An edge.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct EdgeDesc {
    /// Source location name.
    pub source: String,
    /// Target location name.
    pub target: String,
    /// `select name: lo..=hi` bindings.
    pub selects: Vec<(String, i64, i64)>,
    /// Guard, if any.
    pub guard: Option<ast::Expr>,
    /// Synchronisation: a channel expression (`c` or `c[i]`) and a direction.
    pub sync: Option<(ast::Expr, Direction)>,
    /// Update statements.
    pub update: Vec<ast::Stmt>,
}

/// One process of the system: `template(args)`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct InstanceDesc {
    /// The template.
    pub template: String,
    /// Its arguments (empty for a plain automaton).
    pub args: Vec<i64>,
}

/// A generated test case: a network and queries about it. Its `Display`
/// prints the seed, builder code and the queries, ready to be pasted into a
/// regression test.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Case {
    /// The seed it was generated from.
    pub seed: u64,
    /// The network.
    pub net: NetDesc,
    /// The queries.
    pub queries: Vec<ast::Query>,
}

/// Knobs of the generators.
#[derive(Clone, Debug)]
pub struct GenConfig {
    /// Probability that a network gets statements that may commit a model
    /// error (an update out of range, a division by zero, a bad index, a
    /// negative clock reset, a function without `return`). Not every such
    /// statement is reachable, so fewer cases than this actually fault.
    pub fault_probability: f64,
    /// Upper bound on the product of all domain sizes (locations of each
    /// process, clock values up to their caps, variable ranges): the
    /// generator leaves out declarations that would exceed it. Reachable
    /// state spaces are usually far smaller.
    pub state_budget: u64,
    /// Number of queries per case.
    pub queries: usize,
    /// Maximum nesting depth of CTL operators in a query.
    pub query_depth: u32,
    /// Whether networks get one or two network parameters (read in guards,
    /// invariants, clock bounds, updates and queries). Off by default, so
    /// that the seeds of the other campaigns keep their cases.
    pub parameters: bool,
    /// Whether locations may stop clocks (stopwatches). Off by default,
    /// like [`GenConfig::parameters`], so that other campaigns keep their
    /// cases; drawn after the rest of the network.
    pub stopwatches: bool,
    /// Whether channels and templates get priority levels. Off by default
    /// for the same reason; drawn after the rest of the network.
    pub priorities: bool,
    /// Whether networks may use what TChecker can say and UPPAAL cannot:
    /// clock copies `x = y + d`, several initial locations, rendezvous
    /// channels. On by default; off, the generator draws exactly the
    /// networks it drew before it knew them (for UPPAAL round trips).
    pub beyond_uppaal: bool,
    /// Whether updates and functions get `while` and `do … while` loops
    /// (and, with [`fault_probability`](Self::fault_probability), loops
    /// that never end). On by default; off for formats that cannot write
    /// loops (NuSMV).
    pub loops: bool,
    /// Whether expressions get the bitwise operators `& | ^ ~ << >>` (and,
    /// with [`fault_probability`](Self::fault_probability), shifts by a
    /// variable amount that may be negative). On by default; off for NuSMV.
    /// With both this and [`loops`](Self::loops) off the generator makes
    /// the cases it made before either existed.
    pub bitwise: bool,
    /// Whether networks reach the engines' edges: variable ranges, select
    /// values and constants at the ends of `i64` and where squares and
    /// doublings overflow (so that arithmetic overflows, a model error, in
    /// updates, guards and queries), a variable over all of `i64`, and a
    /// broadcast to up to 17 receivers. Off by default, so that the other
    /// campaigns keep their cases.
    pub edges: bool,
}

impl Default for GenConfig {
    fn default() -> Self {
        GenConfig {
            fault_probability: 0.3,
            state_budget: 20_000,
            queries: 4,
            query_depth: 3,
            parameters: false,
            stopwatches: false,
            priorities: false,
            beyond_uppaal: true,
            loops: true,
            bitwise: true,
            edges: false,
        }
    }
}

impl GenConfig {
    /// The default configuration with network parameters (for synthesis).
    pub fn with_parameters() -> Self {
        GenConfig {
            parameters: true,
            ..GenConfig::default()
        }
    }

    /// The default configuration with stopwatches.
    pub fn with_stopwatches() -> Self {
        GenConfig {
            stopwatches: true,
            ..GenConfig::default()
        }
    }

    /// The default configuration at the engines' edges ([`GenConfig::edges`]).
    pub fn at_the_edges() -> Self {
        GenConfig {
            edges: true,
            ..GenConfig::default()
        }
    }

    /// The default configuration with channel and process priorities.
    pub fn with_priorities() -> Self {
        GenConfig {
            priorities: true,
            ..GenConfig::default()
        }
    }

    /// The default configuration without what NuSMV cannot write: loops
    /// and bitwise operators.
    pub fn for_nusmv() -> Self {
        GenConfig {
            loops: false,
            bitwise: false,
            ..GenConfig::default()
        }
    }

    /// The default configuration without model errors (for law tests).
    pub fn without_faults() -> Self {
        GenConfig {
            fault_probability: 0.0,
            ..GenConfig::default()
        }
    }
}

/// Generates the case of `seed`: the same seed gives the same case (for a
/// given version of this crate and of `rand`).
pub fn gen_case(seed: u64, config: &GenConfig) -> Case {
    let mut rng = StdRng::seed_from_u64(seed);
    let net = gen_network(&mut rng, config);
    let queries = (0..config.queries)
        .map(|_| gen_query(&mut rng, &net, config.query_depth))
        .collect();
    Case { seed, net, queries }
}

/// The number of cases a test should run: `CLOCKSMITH_CASES` if set (for
/// long campaigns), else `default`.
pub fn cases_from_env(default: u64) -> u64 {
    std::env::var("CLOCKSMITH_CASES")
        .ok()
        .and_then(|v| v.trim().parse().ok())
        .unwrap_or(default)
}

/// The first seed a test should use: `CLOCKSMITH_SEED` if set (to reproduce
/// a reported case, with `CLOCKSMITH_CASES=1`), else 0.
pub fn first_seed_from_env() -> u64 {
    std::env::var("CLOCKSMITH_SEED")
        .ok()
        .and_then(|v| v.trim().parse().ok())
        .unwrap_or(0)
}

#[cfg(test)]
mod tests;
