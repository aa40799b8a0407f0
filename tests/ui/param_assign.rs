use clocksmith::network;

fn main() {
    let _ = network! {
        param K: 1..=3;
        var n: 0..=3 = 0;
        automaton A {
            init location L;
            edge L -> L { update: { K = 2; n = K; } }
        }
    };
}
