//! Ready-made networks for tests and benchmarks.

use crate::model::{ModelError, Network, NetworkBuilder};

/// Fischer's mutual exclusion protocol for `n` processes and delay `k`, in
/// its standard form: a shared `id`, and per process
///
/// ```text
/// A   --[id == 0]{x = 0}-->              req   (invariant x <= K)
/// req --[x <= K]{x = 0; id = pid}-->    wait
/// wait --[id == 0]{x = 0}-->            req
/// wait --[x > K && id == pid]-->         cs
/// cs  --{id = 0}-->                      A
/// ```
///
/// With `weak`, the guard into `cs` is `x > K - 1`: a process may then
/// enter while another, still in `req`, is about to overwrite `id`, and
/// mutual exclusion fails.
///
/// # Errors
///
/// The builder's ([`NetworkBuilder::build`]), for an `n` or `k` that
/// makes no valid network.
pub fn fischer(n: i64, k: i64, weak: bool) -> Result<Network, ModelError> {
    let mut b = NetworkBuilder::new();
    b.constant("N", n).constant("K", k);
    b.int("id", 0, "N", 0);
    let p = b.template("P");
    p.param("pid", 1, "N");
    p.clock("x");
    p.location("A").initial();
    p.location("req").invariant("x <= K");
    p.location("wait");
    p.location("cs");
    p.edge("A", "req").guard("id == 0").update("x = 0");
    p.edge("req", "wait")
        .guard("x <= K")
        .update("x = 0; id = pid");
    p.edge("wait", "req").guard("id == 0").update("x = 0");
    p.edge("wait", "cs").guard(if weak {
        "x > K - 1 && id == pid"
    } else {
        "x > K && id == pid"
    });
    p.edge("cs", "A").update("id = 0");
    b.instances("P");
    b.build()
}
