use clocksmith::network;

fn main() {
    let _ = network! {
        param K: 3;
        automaton A {
            init location L;
        }
    };
}
