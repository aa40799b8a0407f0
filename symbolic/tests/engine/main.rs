//! The engine's integration tests, linked into one binary (one link of the
//! engine instead of one per file); each module is one former test file, and
//! `cargo test -p clocksmith-symbolic --test engine uppaal::` runs one of
//! them. `differential.rs` stays a binary of its own (see its first line).

mod common;

mod active_clocks;
mod arith_edges;
mod corpus;
mod ctl_laws;
mod draw;
mod explicit_checker;
mod explicit_ctl;
mod explicit_fischer;
mod explicit_semantics;
mod explicit_traces;
mod format_robustness;
mod fuzz;
mod goal_directed;
mod input_limits;
mod limits;
mod model_builder;
mod progress;
mod smv_nusmv;
mod symbolic_vs_explicit;
mod synthesis;
mod tchecker;
mod trace_views;
mod uppaal;
mod value_queries;
