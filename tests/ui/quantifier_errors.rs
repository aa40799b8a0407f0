use clocksmith::network;

fn main() {
    let _ = network! {
        const N: i32 = 3;
        var a: [0..=1; N] = [0; N];
        var n: 0..=3 = 0;
        automaton A {
            init location L;
            edge L -> L { guard: forall (i in 0..N) a[i] == 1 }
            edge L -> L { guard: forall (i : id_t) a[i] == 1 }
            edge L -> L { guard: exists (i : int[0]) a[i] == 1 }
            edge L -> L { guard: exists (i :) a[i] == 1 }
            edge L -> L { guard: forall (i : int[0, N - 1]) }
            edge L -> L { guard: forall (i : int[0, N - 1]) a[i] + 1 }
            edge L -> L { guard: sum (i : int[0, N - 1]) a[i] }
            edge L -> L { guard: forall (i : int[0, n]) a[i] == 1 }
            edge L -> L { update: { n = sum (i : int[0, N - 1]) a[j]; } }
        }
    };
}
