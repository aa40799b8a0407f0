use clocksmith::network;

fn main() {
    let _ = network! {
        automaton A {
            param K: 1..=3;
            init location L;
        }
    };
}
