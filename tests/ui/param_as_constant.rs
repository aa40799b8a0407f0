use clocksmith::network;

fn main() {
    let _ = network! {
        param K: 1..=3;
        param ONE: 2..=2;
        var a: [0..=1; K] = [0; K];
        var b: [0..=1; ONE] = [0; ONE];
        automaton A {
            init location L;
        }
    };
}
