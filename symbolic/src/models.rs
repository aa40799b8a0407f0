//! Ready-made networks: the classic benchmarks, for examples, tests and
//! benchmarks (the engine's own and the facade's, which re-exports them as
//! `clocksmith::models`).

use crate::model::{ModelError, Network, NetworkBuilder};

mod csma_cd;
mod fddi;
mod fischer_smv;
mod train_gate;

pub use csma_cd::{csma_cd, csma_cd_collision_query};
pub use fddi::{fddi, fddi_token_query};
pub use fischer_smv::fischer_smv_by_hand;
pub use train_gate::{train_gate, train_gate_mutex_query};

/// Fischer's mutual exclusion protocol with `n` processes and delay `k`, in
/// the common benchmark form: a shared `id: 0..=n`; each process `P(pid)` has
/// a clock `x` and locations `A` (initial), `req` (invariant `x <= k`),
/// `wait` and `cs`; it may request when `id == 0`, must write `id = pid`
/// within `k`, and may enter `cs` after waiting more than `k` if `id` is still
/// its own:
///
/// ```text
/// A    --[id == 0]{x = 0}-->             req   (invariant x <= K)
/// req  --[x <= K]{x = 0; id = pid}-->    wait
/// wait --[id == 0]{x = 0}-->             req
/// wait --[x > K && id == pid]-->         cs
/// cs   --{id = 0}-->                     A
/// ```
///
/// With `weak` the waiting guard is `x >= k` instead of `x > k`: a process
/// may then enter while another is still about to write `id`, and mutual
/// exclusion fails.
///
/// # Errors
///
/// The builder's ([`NetworkBuilder::build`]), for an `n` or `k` that
/// makes no valid network.
///
/// ```
/// let net = clocksmith_symbolic::models::fischer(2, 2, false).unwrap();
/// assert_eq!(net.processes().len(), 2);
/// assert_eq!(net.processes()[1].name, "P(2)");
/// ```
pub fn fischer(n: i64, k: i64, weak: bool) -> Result<Network, ModelError> {
    let mut b = NetworkBuilder::new();
    b.constant("N", n).constant("K", k);
    fischer_processes(b, "K", "K", weak)
}

/// Fischer's protocol with its two delays as network parameters: `REQ` in
/// `lo_req..=hi_req`, the bound of the invariant `x <= REQ` of `req` (the
/// most a process may take to write `id`), and `WAIT` in `lo_wait..=hi_wait`,
/// the bound of the guard `x > WAIT` of `wait -> cs` (`x >= WAIT` with
/// `weak`). Otherwise as [`fischer`], which is this network with
/// `REQ = WAIT = k`.
///
/// ```
/// use clocksmith_symbolic::check::Checker;
/// use clocksmith_symbolic::symbolic::SymbolicChecker;
/// let net = clocksmith_symbolic::models::fischer_parametric(2, (1, 2), (1, 2), false).unwrap();
/// let mut checker = SymbolicChecker::new(&net).unwrap();
/// let safe = checker.synthesize(&clocksmith_symbolic::models::fischer_mutex_query(2)).unwrap();
/// assert_eq!(safe.count(), 3); // REQ <= WAIT
/// ```
pub fn fischer_parametric(
    n: i64,
    (lo_req, hi_req): (i64, i64),
    (lo_wait, hi_wait): (i64, i64),
    weak: bool,
) -> Result<Network, ModelError> {
    let mut b = NetworkBuilder::new();
    b.constant("N", n);
    b.parameter("REQ", lo_req, hi_req)
        .parameter("WAIT", lo_wait, hi_wait);
    fischer_processes(b, "REQ", "WAIT", weak)
}

/// The shared `id` and the processes `P(1..=N)` of [`fischer`], with `req`
/// bounded by `req` and `wait -> cs` guarded by `x > wait` (`x >= wait`
/// with `weak`); `b` already declares `N` and the two bounds.
fn fischer_processes(
    mut b: NetworkBuilder,
    req: &str,
    wait: &str,
    weak: bool,
) -> Result<Network, ModelError> {
    b.int("id", 0, "N", 0);
    let p = b.template("P");
    p.param("pid", 1, "N");
    p.clock("x");
    p.location("A").initial();
    p.location("req").invariant(format!("x <= {req}"));
    p.location("wait");
    p.location("cs");
    p.edge("A", "req").guard("id == 0").update("x = 0");
    p.edge("req", "wait")
        .guard(format!("x <= {req}"))
        .update("x = 0; id = pid");
    p.edge("wait", "req").guard("id == 0").update("x = 0");
    let cmp = if weak { ">=" } else { ">" };
    p.edge("wait", "cs")
        .guard(format!("x {cmp} {wait} && id == pid"));
    p.edge("cs", "A").update("id = 0");
    b.instances("P");
    b.build()
}

/// The query for mutual exclusion in [`fischer`] with `n` processes:
/// no two processes are in `cs` at once.
pub fn fischer_mutex_query(n: i64) -> String {
    no_two("P", 1..=n, "cs")
}

/// `A[]` no two of the instances `template(i)`, `i` in `ids`, in `location`
/// at once.
fn no_two(template: &str, ids: impl Iterator<Item = i64> + Clone, location: &str) -> String {
    let mut pairs = Vec::new();
    for i in ids.clone() {
        for j in ids.clone().filter(|&j| j > i) {
            pairs.push(format!(
                "({template}({i}).{location} and {template}({j}).{location})"
            ));
        }
    }
    never(&pairs)
}

/// `A[]` none of `cases` (each a parenthesised formula) holds.
fn never(cases: &[String]) -> String {
    match cases {
        [] => "A[] true".to_string(),
        [one] => format!("A[] not {one}"),
        many => format!("A[] not ({})", many.join(" or ")),
    }
}
