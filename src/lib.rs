//! clocksmith: verify networks of timed automata with CTL, symbolically.
//!
//! A *network* is a set of processes (instances of automata) over bounded
//! integers, booleans, arrays, lookup tables, clocks and channels. Clocks
//! take integer values and advance together by one per tick, capped at the
//! largest constant they are compared with plus one, so every network has a
//! finite state space. Queries are CTL in UPPAAL's or CTL's spelling, nested
//! freely (`A[] (p imply E<> q)` is fine), and are answered about the
//! initial state.
//!
//! Two checkers implement [`Checker`](check::Checker): [`SymbolicChecker`](symbolic::SymbolicChecker)
//! (the product: states in BDDs, every temporal operator a fixpoint) and
//! [`ExplicitChecker`](explicit::ExplicitChecker) (the reference oracle: a plain state graph). They
//! must agree on every answer, and every trace either reports is replayed on
//! the explicit semantics first.
//!
//! # A complete example
//!
//! ```
//! use clocksmith::prelude::*;
//!
//! // A lamp: press once for dim, twice quickly for bright.
//! let mut b = NetworkBuilder::new();
//! b.channel("press", ChannelKind::BINARY);
//! let lamp = b.automaton("Lamp");
//! lamp.clock("y");
//! lamp.location("Off").initial();
//! lamp.location("Dim");
//! lamp.location("Bright");
//! lamp.edge("Off", "Dim").sync("press?").update("y = 0");
//! lamp.edge("Dim", "Bright").guard("y < 5").sync("press?");
//! lamp.edge("Dim", "Off").guard("y >= 5").sync("press?");
//! lamp.edge("Bright", "Off").sync("press?");
//! let user = b.automaton("User");
//! user.clock("z");
//! user.location("Idle").initial();
//! user.edge("Idle", "Idle").guard("z >= 1").sync("press!").update("z = 0");
//! let net = b.build()?;
//!
//! let mut checker = SymbolicChecker::new(&net)?;
//! assert!(checker.check("E<> Lamp.Bright")?.holds());
//! // Nested quantifiers, which UPPAAL does not allow:
//! assert!(checker.check("A[] (Lamp.Dim imply E<> Lamp.Off)")?.holds());
//!
//! // A failing query comes with a counterexample, shown as a table.
//! let v = checker.check("A[] not Lamp.Bright")?;
//! assert!(!v.holds());
//! println!("{v}");
//!
//! // The explicit checker agrees, state for state.
//! let mut oracle = ExplicitChecker::new(&net)?;
//! assert_eq!(oracle.reachable_states()?, checker.reachable_states()?);
//!
//! // In `#[test]`s:
//! assert_ctl!(net, "E<> Lamp.Bright");
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! # Value queries
//!
//! UPPAAL's `sup{cond}: e1, e2` and `inf{cond}: e` ask for the largest or
//! smallest value of each expression over the reachable states where
//! `cond` holds; in integer time the answer is exact. A clock's value is
//! tracked up to its cap only, so a clock that can pass the largest
//! constant it is compared with is reported as at least its cap
//! ([`ValueBound::AtLeast`](check::ValueBound::AtLeast), UPPAAL's `>= c`).
//! Each value comes with a witness, a run reaching a state that has it.
//!
//! ```
//! use clocksmith::check::ValueBound;
//! use clocksmith::prelude::*;
//!
//! let mut b = NetworkBuilder::new();
//! b.int("n", 0, 9, 0);
//! b.clock("t");
//! let p = b.automaton("P");
//! p.location("Count").initial().invariant("t <= 2");
//! p.edge("Count", "Count").guard("t == 2 && n < 6").update("n = n + 2; t = 0");
//! let net = b.build()?;
//!
//! let v = SymbolicChecker::new(&net)?.check("sup{n > 0}: n, t")?;
//! let values: Vec<_> = v.values.iter().map(|x| x.bound).collect();
//! assert_eq!(values, [Some(ValueBound::Exact(6)), Some(ValueBound::Exact(2))]);
//! assert_eq!(v.values[0].witness.as_ref().map(|w| w.steps.len() > 0), Some(true));
//! println!("{v}"); // `sup{n > 0}: n, t`: n = 6, t = 2, then each witness
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! # Where things are
//!
//! - [`model`]: the network IR and the [`NetworkBuilder`](model::NetworkBuilder).
//! - [`semantics`]: the discrete-time semantics, executable (successors,
//!   simulation); its module doc states every rule.
//! - [`syntax`]: the text syntax of expressions, statements and queries.
//! - [`ctl`]: formulas resolved against a network.
//! - [`check`]: what checkers share: the [`Checker`](check::Checker) trait,
//!   options, verdicts, parameter synthesis results, vacuity.
//! - [`symbolic`]: the symbolic checker and its options.
//! - [`explicit`]: the explicit-state checker, the oracle.
//! - [`trace`]: replaying and showing traces.
//! - [`format`](mod@format): UPPAAL, TChecker and NuSMV files.
//! - [`models`]: ready-made networks (Fischer's protocol, the line tracer).
//!
//! # Features
//!
//! The library has no command-line dependencies: the `clocksmith` command
//! is the separate `clocksmith-cli` crate. Its features, off by default:
//!
//! - `draw`: the `draw` module: the automata of a network and traces as
//!   SVG pictures (`Network::to_svg`, `Trace::to_svg`) and a static HTML
//!   report; it brings in layout-rs for the automata's layout.
//! - `serde`: the engine's `serde` feature: `serde::Serialize` for verdicts
//!   (with their traces by names), states, traces and statistics, the JSON
//!   the command line prints.
//!
//! The engine's own features are set on the `clocksmith-symbolic`
//! dependency: `testing` (random networks and queries and the differential
//! harness, `clocksmith_symbolic::testing`) and `biodivine` (a second BDD
//! backend for differential testing); see its documentation.

/// Pictures of networks and traces (SVG) and the HTML report (feature `draw`).
#[cfg(feature = "draw")]
pub use clocksmith_symbolic::draw;
pub use clocksmith_symbolic::{
    check, ctl, explicit, format, model, semantics, symbolic, syntax, trace,
};

mod assert;
pub mod models;

#[doc(hidden)]
pub use assert::{__assert_ctl, __assert_ctl_options, __assert_ctl_with};

/// The names a model and a check need.
pub mod prelude {
    pub use crate::check::{CheckError, Checker, Options, Synthesis, Verdict};
    pub use crate::ctl::Formula;
    pub use crate::explicit::ExplicitChecker;
    pub use crate::model::{
        ChannelKind, FunctionSpec, LocationKind, ModelError, Network, NetworkBuilder, Type,
        Valuation,
    };
    pub use crate::network;
    pub use crate::symbolic::{SymbolicChecker, SymbolicOptions};
    pub use crate::{assert_ctl, assert_not_ctl};
}

// Lets the paths that `network!` generates (`::clocksmith::__private`)
// resolve inside this crate too.
extern crate self as clocksmith;

#[doc(inline)]
pub use clocksmith_macros::network;

#[doc(hidden)]
#[path = "private.rs"]
pub mod __private;

/// The README's examples are tested too.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
struct ReadmeDoctests;
