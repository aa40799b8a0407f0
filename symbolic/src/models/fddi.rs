//! The FDDI token-ring protocol as TChecker's example generator `fddi.sh`
//! writes it (after Daws, Olivero, Tripakis and Yovine, *The tool Kronos*,
//! Hybrid Systems III, 1996): `N` stations on a ring pass a token; each
//! holds it for its synchronous allocation `SA`, and also sends
//! asynchronously when the token came back within the target token
//! rotation time `TTRT`.

use crate::model::{ChannelKind, ModelError, Network, NetworkBuilder};

/// FDDI with `n` stations `P(1)` … `P(n)` and the ring `R`, the target
/// token rotation time `ttrt`, the synchronous allocation `sa` and the
/// token delay `td` (TChecker's defaults: `50 * n`, 20 and 0). TChecker's
/// synchronisation vectors, each a station with the ring, are the binary
/// channels `tt[pid]` (the station takes the token) and `rt[pid]` (it
/// releases it); `tau` is an internal move.
///
/// ```text
/// P(pid), clocks trt, xA, xB (q0, q4 unbounded; q1, q2, q5, q6: trt <= SA;
/// q3: xA <= TTRT + SA; q7: xB <= TTRT + SA):
///   q0 --[trt >= TTRT] tt[pid]?{trt = 0; xB = 0}--> q1 --[trt == SA] rt[pid]?--> q4
///   q0 --[trt <  TTRT] tt[pid]?{trt = 0; xB = 0}--> q2 --[trt == SA]-->   q3 --rt[pid]?--> q4
///   q4 --[trt >= TTRT] tt[pid]?{trt = 0; xA = 0}--> q5 --[trt == SA] rt[pid]?--> q0
///   q4 --[trt <  TTRT] tt[pid]?{trt = 0; xA = 0}--> q6 --[trt == SA]-->   q7 --rt[pid]?--> q0
/// R, clock t: q(i) (t <= TD) --[t == TD] tt[i]!--> r(i) --rt[i]!{t = 0}--> q(i % N + 1)
/// ```
///
/// # Errors
///
/// The builder's ([`NetworkBuilder::build`]), for parameters that make no
/// valid network.
///
/// ```
/// let net = clocksmith_symbolic::models::fddi(2, 100, 20, 0).unwrap();
/// assert_eq!(net.processes().last().unwrap().name, "R");
/// ```
pub fn fddi(n: i64, ttrt: i64, sa: i64, td: i64) -> Result<Network, ModelError> {
    let mut b = NetworkBuilder::new();
    b.constant("N", n)
        .constant("TTRT", ttrt)
        .constant("SA", sa)
        .constant("TD", td);
    b.channel_array("tt", ChannelKind::BINARY, "N + 1")
        .channel_array("rt", ChannelKind::BINARY, "N + 1");

    let p = b.template("P");
    p.param("pid", 1, "N");
    p.clock("trt").clock("xA").clock("xB");
    p.location("q0").initial();
    p.location("q1").invariant("trt <= SA");
    p.location("q2").invariant("trt <= SA");
    p.location("q3").invariant("xA <= TTRT + SA");
    p.location("q4");
    p.location("q5").invariant("trt <= SA");
    p.location("q6").invariant("trt <= SA");
    p.location("q7").invariant("xB <= TTRT + SA");
    // Two halves alike but for the clock reset: `xB` on the way out of
    // q0, `xA` on the way out of q4.
    for (from, late, early, wait, to, reset) in [
        ("q0", "q1", "q2", "q3", "q4", "xB"),
        ("q4", "q5", "q6", "q7", "q0", "xA"),
    ] {
        p.edge(from, late)
            .guard("trt >= TTRT")
            .sync("tt[pid]?")
            .update(format!("trt = 0; {reset} = 0"));
        p.edge(from, early)
            .guard("trt < TTRT")
            .sync("tt[pid]?")
            .update(format!("trt = 0; {reset} = 0"));
        p.edge(late, to).guard("trt == SA").sync("rt[pid]?");
        p.edge(early, wait).guard("trt == SA");
        p.edge(wait, to).sync("rt[pid]?");
    }
    b.instances("P");

    let r = b.automaton("R");
    r.clock("t");
    for i in 1..=n {
        let q = r.location(&format!("q{i}"));
        q.invariant("t <= TD");
        if i == 1 {
            q.initial();
        }
        r.location(&format!("r{i}"));
    }
    for i in 1..=n {
        let next = i % n + 1;
        r.edge(&format!("q{i}"), &format!("r{i}"))
            .guard("t == TD")
            .sync(&format!("tt[{i}]!"));
        r.edge(&format!("r{i}"), &format!("q{next}"))
            .sync(&format!("rt[{i}]!"))
            .update("t = 0");
    }
    b.instances("R");
    b.build()
}

/// The token is held by at most one station of [`fddi`] with `n` stations:
/// no two stations between taking it and releasing it (`q1`, `q2`, `q3`,
/// `q5`, `q6`, `q7`) at once.
pub fn fddi_token_query(n: i64) -> String {
    let holding = |i: i64| {
        let locs: Vec<String> = ["q1", "q2", "q3", "q5", "q6", "q7"]
            .iter()
            .map(|l| format!("P({i}).{l}"))
            .collect();
        format!("({})", locs.join(" or "))
    };
    let mut pairs = Vec::new();
    for i in 1..=n {
        for j in i + 1..=n {
            pairs.push(format!("({} and {})", holding(i), holding(j)));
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
    /// 3 stations (the TickTac benchmarks' copy, its TTRT 150 and SA 20
    /// made 15 and 2 so that the explicit checker counts the full space
    /// quickly), and the token is never held twice.
    #[test]
    fn three_stations_as_tchecker() {
        let text = include_str!("../../tests/models/corpus/ticktac/fddi-3.tck")
            .replace("170", "17")
            .replace("150", "15")
            .replace("20", "2");
        let theirs = tchecker::import(&text).unwrap().network;
        let ours = fddi(3, 15, 2, 0).unwrap();
        let mut c = ExplicitChecker::new(&ours).unwrap();
        let mut t = ExplicitChecker::new(&theirs).unwrap();
        assert_eq!(c.reachable_states().unwrap(), t.reachable_states().unwrap());
        assert!(c.check(&fddi_token_query(3)).unwrap().holds);
    }
}
