//! Ready-made networks: the classic benchmarks, for examples, tests and
//! benchmarks. Fischer's protocol, UPPAAL's train-gate, and TChecker's
//! CSMA/CD and FDDI are the engine's (`clocksmith_symbolic::models`),
//! re-exported; the line tracer, written with `network!`, is this crate's.

#[doc(inline)]
pub use clocksmith_symbolic::models::{
    csma_cd, csma_cd_collision_query, fddi, fddi_token_query, fischer, fischer_mutex_query,
    fischer_parametric, fischer_smv_by_hand, train_gate, train_gate_mutex_query,
};

pub mod line_tracer;
