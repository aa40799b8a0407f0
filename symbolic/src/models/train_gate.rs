//! UPPAAL's train-gate controller (Yi, Pettersson and Daniels, *Automatic
//! Verification of Real-Time Communicating Systems by Constraint Solving*,
//! FORTE 1994; the demo shipped with UPPAAL): `N` trains approach a
//! one-track bridge; the gate controller queues them and stops every train
//! that approaches while the bridge is taken, then lets them go in order.

use crate::model::{ChannelKind, FunctionSpec, ModelError, Network, NetworkBuilder, Type};

/// The train-gate network with `n` trains `Train(0)` … `Train(n - 1)` and
/// the controller `Gate`, as in UPPAAL's demo:
///
/// ```text
/// Train(id), clock x:
///   Safe                --appr[id]!{x = 0}-->   Appr   (x <= 20)
///   Appr  --[x >= 10]{x = 0}-->                 Cross  (x <= 5)
///   Appr  --[x <= 10] stop[id]?-->              Stop
///   Stop  --go[id]?{x = 0}-->                   Start  (x <= 15)
///   Start --[x >= 7]{x = 0}-->                  Cross
///   Cross --[x >= 3] leave[id]!-->              Safe
/// Gate, a queue list[0..=N] of train ids and its length len:
///   Free  --[len == 0] e: appr[e]?{enqueue(e)}-->   Occ
///   Free  --[len > 0] go[front()]!-->               Occ
///   Occ   --e: appr[e]?{enqueue(e)}-->              Transient (committed)
///   Occ   --[e == front()] e: leave[e]?{dequeue()}--> Free
///   Transient --stop[tail()]!-->                    Occ
/// ```
///
/// `go` is an urgent channel: a stopped train is sent on as soon as the
/// gate is free. [`train_gate_mutex_query`] is the property of the demo:
/// at most one train on the bridge.
///
/// # Errors
///
/// The builder's ([`NetworkBuilder::build`]), for an `n` that makes no
/// valid network (less than 1).
///
/// ```
/// let net = clocksmith_symbolic::models::train_gate(2).unwrap();
/// let names: Vec<&str> = net.processes().iter().map(|p| p.name.as_str()).collect();
/// assert_eq!(names, ["Train(0)", "Train(1)", "Gate"]);
/// ```
pub fn train_gate(n: i64) -> Result<Network, ModelError> {
    let mut b = NetworkBuilder::new();
    b.constant("N", n);
    b.channel_array("appr", ChannelKind::BINARY, "N")
        .channel_array("stop", ChannelKind::BINARY, "N")
        .channel_array("leave", ChannelKind::BINARY, "N")
        .channel_array("go", ChannelKind::URGENT, "N");

    let t = b.template("Train");
    t.param("id", 0, "N - 1");
    t.clock("x");
    t.location("Safe").initial();
    t.location("Appr").invariant("x <= 20");
    t.location("Stop");
    t.location("Start").invariant("x <= 15");
    t.location("Cross").invariant("x <= 5");
    t.edge("Safe", "Appr").sync("appr[id]!").update("x = 0");
    t.edge("Appr", "Cross").guard("x >= 10").update("x = 0");
    t.edge("Appr", "Stop").guard("x <= 10").sync("stop[id]?");
    t.edge("Stop", "Start").sync("go[id]?").update("x = 0");
    t.edge("Start", "Cross").guard("x >= 7").update("x = 0");
    t.edge("Cross", "Safe").guard("x >= 3").sync("leave[id]!");
    b.instances("Train");

    let g = b.automaton("Gate");
    // The queue: `list[0..len]` in arrival order, the rest 0 (one spare
    // cell, as in the demo, so that `dequeue` may read `list[i + 1]`).
    g.int_array("list", 0, "N - 1", "N + 1", [0]);
    g.int("len", 0, "N", 0);
    g.function(
        FunctionSpec::new("enqueue")
            .param("element", Type::Int)
            .body("list[len] = element; len = len + 1;"),
    );
    g.function(FunctionSpec::new("dequeue").body(
        "let i = 0; len = len - 1; \
         while (i < len) { list[i] = list[i + 1]; i = i + 1; } \
         list[i] = 0;",
    ));
    g.function(
        FunctionSpec::new("front")
            .returns(Type::Int)
            .body("return list[0];"),
    );
    g.function(
        FunctionSpec::new("tail")
            .returns(Type::Int)
            .body("return list[len - 1];"),
    );
    g.location("Free").initial();
    g.location("Occ");
    g.location("Transient").committed();
    g.edge("Free", "Occ")
        .select("e", 0, "N - 1")
        .guard("len == 0")
        .sync("appr[e]?")
        .update("enqueue(e)");
    g.edge("Free", "Occ").guard("len > 0").sync("go[front()]!");
    g.edge("Occ", "Transient")
        .select("e", 0, "N - 1")
        .sync("appr[e]?")
        .update("enqueue(e)");
    g.edge("Occ", "Free")
        .select("e", 0, "N - 1")
        .guard("e == front()")
        .sync("leave[e]?")
        .update("dequeue()");
    g.edge("Transient", "Occ").sync("stop[tail()]!");
    b.instances("Gate");
    b.build()
}

/// Mutual exclusion on the bridge of [`train_gate`] with `n` trains: no two
/// trains in `Cross` at once.
pub fn train_gate_mutex_query(n: i64) -> String {
    super::no_two("Train", 0..n, "Cross")
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::check::Checker;
    use crate::explicit::ExplicitChecker;

    /// As UPPAAL's demo file with `N = 2` imported and checked by the
    /// explicit checker: 2058 reachable states (261 on the active-clock
    /// reduced space), mutual exclusion, no deadlock, and a train may
    /// cross while the other waits.
    #[test]
    fn two_trains_as_the_demo() {
        let net = train_gate(2).unwrap();
        let mut c = ExplicitChecker::new(&net).unwrap();
        assert_eq!(c.reachable_states().unwrap(), 2058u32.into());
        assert_eq!(c.explored_states().unwrap().0, 261u32.into());
        assert!(c.check(&train_gate_mutex_query(2)).unwrap().holds);
        assert!(c.check("A[] not deadlock").unwrap().holds);
        assert!(
            c.check("E<> Train(0).Cross and Train(1).Stop")
                .unwrap()
                .holds
        );
    }
}
