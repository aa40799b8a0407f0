use clocksmith::network;

fn main() {
    let _ = network! {
        var len: int[0,4] = 0;
        automaton A {
            init location L;
            edge L -> L { update: { len := 0; len++; } }
        }
    };
}
