use clocksmith::network;

fn main() {
    let _ = network! {
        param K: 1..=3;
        const K: i32 = 2;
        param E: 3..=1;
        automaton A {
            init location L;
        }
    };
}
