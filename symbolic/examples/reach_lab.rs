//! Scratch: reachability variants on Fischer. Not committed.
use clocksmith_symbolic::bdd::{BddOptions, Manager};
use clocksmith_symbolic::encode::{Encoding, Layout, OrderHint};
use clocksmith_symbolic::model::{Network, NetworkBuilder};
use clocksmith_symbolic::relation::{build_relation, StateSet};
use clocksmith_symbolic::semantics::Semantics;
use std::time::Instant;

fn fischer(n: i64, k: i64) -> Network {
    let mut b = NetworkBuilder::new();
    b.constant("K", k).int("id", 0, n, 0);
    let p = b.template("P");
    p.param("pid", 1, n);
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
    p.edge("wait", "cs").guard("x > K && id == pid");
    p.edge("cs", "A").update("id = 0");
    b.instances("P");
    b.build().expect("Fischer builds")
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let n: i64 = args[1].parse().unwrap();
    let mode = args[2].clone();
    let net = fischer(n, 10);
    let caps = Semantics::model_caps(&net);
    let layout = Layout::new(&net, &caps, &OrderHint::default());
    let m = Manager::new(
        2 * layout.bits,
        &BddOptions::default().with_cache_capacity(1 << 22),
    )
    .unwrap();
    let enc = Encoding::new(m, layout).unwrap();
    let t0 = Instant::now();
    let rel = build_relation(&net, &enc).unwrap();
    let m = &enc.manager;
    eprintln!("build {:?}", t0.elapsed());
    let t0 = Instant::now();
    let init = StateSet::from_bdd(rel.initial.clone());
    let mut all = init.clone();
    let mut frontier = init.clone();
    let mut layers = 0;
    let mut tick_t = 0.0;
    let mut act_t = 0.0;
    let mut maxf = 0;
    loop {
        layers += 1;
        let src = match mode.as_str() {
            "all" => all.clone(),
            _ => frontier.clone(),
        };
        maxf = maxf.max(src.bdd().node_count());
        let t = Instant::now();
        let a = rel.post_of(m, rel.actions(), &src).unwrap();
        act_t += t.elapsed().as_secs_f64();
        let t = Instant::now();
        let img = if mode == "tickclose" {
            // tick to fixpoint on the action image and on the frontier
            let mut acc = a.union(m, &src).unwrap();
            let mut f = acc.clone();
            loop {
                let ti = rel.post_of(m, [rel.tick()], &f).unwrap();
                let nw = ti.minus(m, &acc).unwrap();
                if nw.is_empty() {
                    break;
                }
                acc = acc.union(m, &nw).unwrap();
                f = nw;
            }
            acc
        } else {
            let ti = rel.post_of(m, [rel.tick()], &src).unwrap();
            a.union(m, &ti).unwrap()
        };
        tick_t += t.elapsed().as_secs_f64();
        let new = img.minus(m, &all).unwrap();
        if new.is_empty() {
            break;
        }
        all = all.union(m, &new).unwrap();
        frontier = new;
    }
    let count = m
        .sat_count(all.bdd(), &m.var_set(&enc.layout.current_vars()).unwrap())
        .unwrap();
    println!("N={n} mode={mode} layers={layers} reach={:.2}s act={act_t:.2} tick={tick_t:.2} states={count} all_nodes={} max_src={maxf} live={:?}",
        t0.elapsed().as_secs_f64(), all.bdd().node_count(), m.live_nodes());
}
