//! The facade's integration tests, linked into one binary (one link of the
//! engine instead of one per file); each module is one former test file, and
//! `cargo test --test facade cli::` runs one of them. `dsl_ui.rs` stays a
//! binary of its own (see its first line).

mod dsl_support;

mod assertions;
mod dsl_constructs;
mod dsl_models;
mod dsl_quantifiers;
mod format_roundtrip;
mod line_tracer;
mod synthesis;
