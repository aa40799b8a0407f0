//! Parameter synthesis on Fischer's protocol: which pairs of its two delays
//! — `REQ`, the bound of the invariant `x <= REQ` of `req` (how long a
//! process may take to write `id`), and `WAIT`, the bound of the guard
//! `x > WAIT` of `wait -> cs` — give mutual exclusion? One symbolic run
//! over all pairs, cross-checked by the explicit sweep (one check per
//! pair). The classic answer, which the discrete model gives too: exactly
//! when `REQ <= WAIT` (with the weak guard `x >= WAIT`: when `REQ < WAIT`).
//!
//! ```text
//! cargo run --release --example fischer_synthesis            # 2 processes, delays 1..=6
//! cargo run --release --example fischer_synthesis -- 3 4     # 3 processes, delays 1..=4
//! ```

use clocksmith::models::{fischer_mutex_query, fischer_parametric};
use clocksmith::prelude::*;
use std::time::Instant;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1).map(|a| a.parse::<i64>());
    let n = args.next().transpose()?.unwrap_or(2);
    let max = args.next().transpose()?.unwrap_or(6);
    let query = fischer_mutex_query(n);
    for weak in [false, true] {
        let net = fischer_parametric(n, (1, max), (1, max), weak)?;
        let t = Instant::now();
        let symbolic = SymbolicChecker::new(&net)?.synthesize(&query)?;
        let ts = t.elapsed().as_secs_f64();
        let t = Instant::now();
        let explicit = ExplicitChecker::new(&net)?.synthesize(&query)?;
        let te = t.elapsed().as_secs_f64();
        if symbolic.valuations() != explicit.valuations() {
            return Err("the symbolic synthesis and the explicit sweep disagree".into());
        }
        let guard = if weak { "x >= WAIT" } else { "x > WAIT" };
        println!("Fischer, {n} processes, guard `{guard}`: {symbolic}");
        println!("{}", symbolic.table(1, 0).unwrap_or_default());
        let expected = |r: i64, w: i64| if weak { r < w } else { r <= w };
        let all_as_expected = net
            .valuations()
            .iter()
            .all(|v| symbolic.contains(v) == expected(v.0[0], v.0[1]));
        println!(
            "  mutual exclusion exactly when REQ {} WAIT: {all_as_expected}",
            if weak { "<" } else { "<=" }
        );
        println!("  symbolic {ts:.3} s, explicit sweep {te:.3} s\n");
        // A counterexample for the least pair outside the set.
        if let Some(v) = symbolic.failing().first() {
            let mut checker = SymbolicChecker::new(&net)?;
            if let Some(verdict) = symbolic.counterexample(&mut checker, v)? {
                println!(
                    "counterexample at REQ = {}, WAIT = {}:\n{verdict}\n",
                    v.0[0], v.0[1]
                );
            }
        }
    }
    Ok(())
}
