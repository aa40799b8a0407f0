//! The CSMA/CD protocol as TChecker's example generator `csmacd.sh` writes
//! it (after Tripakis and Yovine, *Analysis of Timed Systems Using
//! Time-Abstracting Bisimulations*, FMSD 2001, with the `Retry -busy->
//! Retry` loop the publication lacks): `N` stations share a bus; a station
//! that begins to send within `sigma` of another causes a collision, which
//! the bus signals to every station in turn.

use crate::model::{ChannelKind, ModelError, Network, NetworkBuilder};

/// CSMA/CD with `n` stations `Station(1)` … `Station(n)`, `lambda` the time
/// a full transmission takes and `sigma` the propagation delay within which
/// a collision is detected (TChecker's defaults: 808 and 26). TChecker's
/// synchronisation vectors, each the bus with one station, are binary
/// channels here: `begin`, `busy` and `end` shared, `cd[pid]` the bus's
/// collision signal to station `pid`; `tau` is an internal move.
///
/// ```text
/// Bus, clock y, j: 1..=N+1:
///   Idle   --begin?{y = 0}-->                      Active
///   Active --[y < sigma] begin?{y = 0}-->          Collision (y < sigma)
///   Active --[y >= sigma] busy?-->                 Active
///   Active --end?{y = 0}-->                        Idle
///   Collision --[y < sigma]{j = 1}-->              Loop (committed)
///   Loop   --[j == N + 1 && y < sigma]{y = 0; j = 1}--> Idle
///   Loop   --[j == pid] cd[pid]!{j = j + 1}-->     Loop     (each pid)
/// Station(pid), clock x:
///   Wait  --begin!{x = 0}-->                       Start (x <= lambda)
///   Wait  --busy!{x = 0}-->                        Retry (x < 2 sigma)
///   Wait  --cd[pid]?{x = 0}-->                     Wait, and Retry
///   Start --[x == lambda] end!{x = 0}-->           Wait
///   Start --[x < sigma] cd[pid]?{x = 0}-->         Retry
///   Retry --[x < 2 sigma] begin!{x = 0}-->         Start
///   Retry --[x < 2 sigma] busy!, cd[pid]?{x = 0}--> Retry
/// ```
///
/// # Errors
///
/// The builder's ([`NetworkBuilder::build`]), for parameters that make no
/// valid network.
///
/// ```
/// let net = clocksmith_symbolic::models::csma_cd(2, 808, 26).unwrap();
/// assert_eq!(net.processes()[0].name, "Bus");
/// ```
pub fn csma_cd(n: i64, lambda: i64, sigma: i64) -> Result<Network, ModelError> {
    let mut b = NetworkBuilder::new();
    b.constant("N", n)
        .constant("LAMBDA", lambda)
        .constant("SIGMA", sigma);
    b.channel("begin", ChannelKind::BINARY)
        .channel("busy", ChannelKind::BINARY)
        .channel("end", ChannelKind::BINARY)
        .channel_array("cd", ChannelKind::BINARY, "N + 1");

    let bus = b.automaton("Bus");
    bus.int("j", 1, "N + 1", 1);
    bus.clock("y");
    bus.location("Idle").initial();
    bus.location("Active");
    bus.location("Collision").invariant("y < SIGMA");
    bus.location("Loop").committed();
    bus.edge("Idle", "Active").sync("begin?").update("y = 0");
    bus.edge("Active", "Collision")
        .guard("y < SIGMA")
        .sync("begin?")
        .update("y = 0");
    bus.edge("Active", "Active")
        .guard("y >= SIGMA")
        .sync("busy?");
    bus.edge("Active", "Idle").sync("end?").update("y = 0");
    bus.edge("Collision", "Loop")
        .guard("y < SIGMA")
        .update("j = 1");
    bus.edge("Loop", "Idle")
        .guard("j == N + 1 && y < SIGMA")
        .update("y = 0; j = 1");
    // One edge per station, as TChecker's `cd1` … `cdN` events: the bus
    // signals the stations in order.
    bus.edge("Loop", "Loop")
        .select("pid", 1, "N")
        .guard("j == pid")
        .sync("cd[pid]!")
        .update("j = j + 1");
    b.instances("Bus");

    let s = b.template("Station");
    s.param("pid", 1, "N");
    s.clock("x");
    s.location("Wait").initial();
    s.location("Start").invariant("x <= LAMBDA");
    s.location("Retry").invariant("x < 2 * SIGMA");
    s.edge("Wait", "Start").sync("begin!").update("x = 0");
    s.edge("Wait", "Retry").sync("busy!").update("x = 0");
    s.edge("Wait", "Wait").sync("cd[pid]?").update("x = 0");
    s.edge("Wait", "Retry").sync("cd[pid]?").update("x = 0");
    s.edge("Start", "Wait")
        .guard("x == LAMBDA")
        .sync("end!")
        .update("x = 0");
    s.edge("Start", "Retry")
        .guard("x < SIGMA")
        .sync("cd[pid]?")
        .update("x = 0");
    s.edge("Retry", "Start")
        .guard("x < 2 * SIGMA")
        .sync("begin!")
        .update("x = 0");
    s.edge("Retry", "Retry")
        .guard("x < 2 * SIGMA")
        .sync("busy!")
        .update("x = 0");
    s.edge("Retry", "Retry")
        .guard("x < 2 * SIGMA")
        .sync("cd[pid]?")
        .update("x = 0");
    b.instances("Station");
    b.build()
}

/// A collision is always detected: no two stations of [`csma_cd`] with `n`
/// stations both sending for `sigma` or more.
pub fn csma_cd_collision_query(n: i64, sigma: i64) -> String {
    let mut pairs = Vec::new();
    for i in 1..=n {
        for j in i + 1..=n {
            pairs.push(format!(
                "(Station({i}).Start and Station({j}).Start and Station({i}).x >= {sigma} and Station({j}).x >= {sigma})"
            ));
        }
    }
    super::never(&pairs)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::check::Checker;
    use crate::explicit::ExplicitChecker;
    use crate::format::tchecker;

    /// The same reachable states as the output of TChecker's generator for
    /// 3 stations (the TickTac benchmarks' copy, its delays 808 and 26
    /// made 20 and 3 so that the explicit checker counts the full space
    /// quickly), and the same verdict on collisions.
    #[test]
    fn three_stations_as_tchecker() {
        let text = include_str!("../../tests/models/corpus/ticktac/csmacd-fixed-3.tck")
            .replace("808", "20")
            .replace("26", "3");
        let theirs = tchecker::import(&text).unwrap().network;
        let ours = csma_cd(3, 20, 3).unwrap();
        let mut c = ExplicitChecker::new(&ours).unwrap();
        let mut t = ExplicitChecker::new(&theirs).unwrap();
        assert_eq!(c.reachable_states().unwrap(), t.reachable_states().unwrap());
        let q = csma_cd_collision_query(3, 3);
        let q_theirs = (1..=3).fold(q.clone(), |q, i| {
            q.replace(&format!("Station({i}).x"), &format!("x{i}"))
                .replace(&format!("Station({i})."), &format!("Station{i}."))
        });
        assert_eq!(
            c.check(&q).unwrap().holds,
            t.check(&q_theirs).unwrap().holds
        );
    }
}
