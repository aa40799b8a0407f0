//! Bounds on the size of a network, checked while it is built.
//!
//! A model file of a few bytes can ask for anything: `int a[100000000];`,
//! a template over `int[0, 9223372036854775807]` listed in `system`. The
//! builder refuses such declarations with
//! [`ModelError::TooLarge`](super::ModelError::TooLarge), naming the
//! declaration, before it allocates anything for them. The bounds are far
//! above what either engine can check (a state of 2^20 variables is beyond
//! any BDD budget), so no model that could be verified is refused.

/// The most elements one array (of integers, booleans, clocks or channels)
/// may have.
pub const MAX_ARRAY_LEN: i64 = 1 << 20;

/// The most processes a network may have.
pub const MAX_PROCESSES: usize = 1 << 16;

/// The most variables, clocks and channels, each counted separately, a
/// network may have (array elements counted one by one, a process's locals
/// once per process).
pub const MAX_DECLARED: usize = 1 << 20;
