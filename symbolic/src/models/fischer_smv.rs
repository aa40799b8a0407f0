//! Fischer's protocol written directly in NuSMV's language: the baseline
//! against which NuSMV's time on the SMV export of [`super::fischer`] is
//! measured.

use std::fmt::Write as _;

/// Fischer's protocol in SMV as one would write it directly: per process
/// a location `pc<i>` and a clock `x<i>` (capped at `K + 1`, the cap the
/// export gives it), declared next to each other after the shared `id`;
/// the invariant `x <= K` of `req` as an `INVAR` (so that neither time nor
/// a move can break it); an input `move` choosing the process that moves
/// (`0`: time passes by one), and one transition constraint per process.
/// The semantics is clocksmith's (the rules of
/// [`crate::semantics`]) for this network, whose initial state
/// satisfies the invariants: no state where they hold is without a
/// successor (a process in `req` can always move on), so there is no
/// stutter, and no model error can occur.
pub fn fischer_smv_by_hand(n: i64, k: i64) -> String {
    let cap = k + 1;
    let mut s = String::new();
    let _ = writeln!(s, "-- Fischer's protocol, N = {n}, K = {k}, by hand");
    let _ = writeln!(s, "MODULE main");
    let _ = writeln!(s, "VAR");
    let _ = writeln!(s, "  id : 0..{n};");
    for i in 1..=n {
        let _ = writeln!(s, "  pc{i} : {{idle, req, wait, cs}};");
        let _ = writeln!(s, "  x{i} : 0..{cap};");
    }
    let _ = writeln!(s, "IVAR\n  move : 0..{n};");
    let _ = writeln!(s, "INIT\n  id = 0");
    for i in 1..=n {
        let _ = writeln!(s, "  & pc{i} = idle & x{i} = 0");
    }
    let _ = writeln!(s, ";");
    // The invariant of `req`, in every state: time cannot pass beyond it,
    // and no transition may break it.
    let inv: Vec<String> = (1..=n)
        .map(|i| format!("(pc{i} = req -> x{i} <= {k})"))
        .collect();
    let _ = writeln!(s, "INVAR\n  {};", inv.join(" & "));
    // Time passes: every clock advances by one, capped.
    let _ = writeln!(s, "TRANS\n  move = 0 -> (next(id) = id");
    for i in 1..=n {
        let _ = writeln!(
            s,
            "    & next(pc{i}) = pc{i} & next(x{i}) = case x{i} < {cap} : x{i} + 1; TRUE : {cap}; esac"
        );
    }
    let _ = writeln!(s, "  )");
    for i in 1..=n {
        let _ = writeln!(s, "TRANS\n  move = {i} -> (");
        let others: Vec<String> = (1..=n)
            .filter(|&j| j != i)
            .map(|j| format!("next(pc{j}) = pc{j} & next(x{j}) = x{j}"))
            .collect();
        let _ = writeln!(s, "    {} & (", others.join(" & "));
        let _ = writeln!(
            s,
            "      (pc{i} = idle & id = 0 & next(pc{i}) = req & next(x{i}) = 0 & next(id) = id)"
        );
        let _ = writeln!(
            s,
            "    | (pc{i} = req & x{i} <= {k} & next(pc{i}) = wait & next(x{i}) = 0 & next(id) = {i})"
        );
        let _ = writeln!(
            s,
            "    | (pc{i} = wait & id = 0 & next(pc{i}) = req & next(x{i}) = 0 & next(id) = id)"
        );
        let _ = writeln!(
            s,
            "    | (pc{i} = wait & x{i} > {k} & id = {i} & next(pc{i}) = cs & next(x{i}) = x{i} & next(id) = id)"
        );
        let _ = writeln!(
            s,
            "    | (pc{i} = cs & next(pc{i}) = idle & next(x{i}) = x{i} & next(id) = 0)"
        );
        let _ = writeln!(s, "  ))");
    }
    let mut pairs = Vec::new();
    for i in 1..=n {
        for j in i + 1..=n {
            pairs.push(format!("(pc{i} = cs & pc{j} = cs)"));
        }
    }
    let _ = writeln!(s, "SPEC AG !({});", pairs.join(" | "));
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    /// One location and one clock per process, one `TRANS` per process and
    /// one for time, and the mutual exclusion of all pairs.
    #[test]
    fn two_processes() {
        let s = fischer_smv_by_hand(2, 3);
        assert!(s.contains("pc2 : {idle, req, wait, cs};"));
        assert!(s.contains("x1 : 0..4;"));
        assert_eq!(s.matches("TRANS").count(), 3);
        assert!(s.ends_with("SPEC AG !((pc1 = cs & pc2 = cs));\n"));
    }
}
