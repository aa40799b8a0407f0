//! Random simulation: one run of the network, each step chosen uniformly
//! among the enabled transitions by a seeded generator, so that a seed
//! names a run.
//!
//! The generator is [`SplitMix64`], written out here rather than taken from
//! a crate whose streams may change between versions: a seed names the same
//! run in every version of clocksmith, on every platform.

use super::{FaultReport, Semantics, StepError, Trace};
use crate::model::Network;

/// A random run of `net` (with the model's own clock caps) of at most
/// `steps` transitions from the initial state, chosen uniformly among the
/// successors of each state by a [`SplitMix64`] seeded with `seed`: at each
/// state, the successor at index [`SplitMix64::below`]`(n)` of the `n` that
/// [`Semantics::successors`] returns, in its order. A seed gives the same
/// run on every version of clocksmith (as long as the semantics gives the
/// same successors in the same order). The run stops early at a time-lock
/// (a state without successors), which is then its last state.
///
/// # Errors
/// A fault met on the way, with the run up to the state where it happens.
///
/// ```
/// use clocksmith_symbolic::model::NetworkBuilder;
/// use clocksmith_symbolic::semantics::simulate;
/// let mut b = NetworkBuilder::new();
/// let p = b.automaton("P");
/// p.location("A").initial();
/// p.location("B");
/// p.edge("A", "B");
/// p.edge("B", "A");
/// let net = b.build().unwrap();
/// let run = simulate(&net, 7, 10).unwrap();
/// assert_eq!(run.steps.len(), 10);
/// ```
pub fn simulate(net: &Network, seed: u64, steps: usize) -> Result<Trace, Box<FaultReport>> {
    simulate_with(&Semantics::new(net), seed, steps)
}

/// [`simulate`] with the given semantics (and so its clock caps).
pub fn simulate_with(
    sem: &Semantics<'_>,
    seed: u64,
    steps: usize,
) -> Result<Trace, Box<FaultReport>> {
    let mut rng = SplitMix64::new(seed);
    let mut trace = Trace {
        initial: sem.initial(),
        steps: Vec::new(),
        loop_start: None,
    };
    for _ in 0..steps {
        let mut succ = match sem.successors(trace.last()) {
            Ok(succ) => succ,
            Err(StepError::Fault(fault)) => {
                return Err(Box::new(FaultReport::new(sem.network(), fault, trace)))
            }
            // States made by the semantics are valid; nothing to report.
            Err(StepError::InvalidState(_) | StepError::ForeignExpression) => break,
        };
        if succ.is_empty() {
            break;
        }
        let k = rng.below(succ.len());
        trace.steps.push(succ.swap_remove(k));
    }
    Ok(trace)
}

/// SplitMix64, the generator of Steele, Lea and Flood ("Fast splittable
/// pseudorandom number generators", OOPSLA 2014), as in Vigna's reference
/// `splitmix64.c`: a 64-bit state advanced by the golden-ratio increment
/// `0x9E37_79B9_7F4A_7C15`, each output the state mixed by two
/// xor-shift-multiply rounds. Not cryptographic; small, fast, and defined
/// here, so that its stream is the same on every version and platform
/// (it is what [`simulate`] runs on).
///
/// ```
/// use clocksmith_symbolic::semantics::SplitMix64;
/// let mut g = SplitMix64::new(1234567);
/// assert_eq!(g.next_u64(), 6457827717110365317);
/// assert_eq!(g.next_u64(), 3203168211198807973);
/// assert!(g.below(6) < 6);
/// ```
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SplitMix64 {
    state: u64,
}

impl SplitMix64 {
    /// The generator whose state is `seed` (every seed is a good one,
    /// 0 included).
    #[must_use]
    pub fn new(seed: u64) -> SplitMix64 {
        SplitMix64 { state: seed }
    }

    /// The next 64 bits of the stream.
    pub fn next_u64(&mut self) -> u64 {
        self.state = self.state.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.state;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// A uniform number in `0..n`, by Lemire's multiply-and-reject ("Fast
    /// random integer generation in an interval", 2019): the high half of
    /// `next_u64() × n` in 128 bits, drawn again while the low half is
    /// below `2^64 mod n`, so that there is no bias. Computed in 64 bits
    /// whatever the width of `usize`.
    ///
    /// # Panics
    /// If `n` is 0.
    pub fn below(&mut self, n: usize) -> usize {
        assert!(n > 0, "SplitMix64::below(0): an empty range");
        let n = n as u64;
        let threshold = n.wrapping_neg() % n;
        loop {
            let m = u128::from(self.next_u64()) * u128::from(n);
            if (m as u64) >= threshold {
                // Below n, so it fits in the usize that n came from.
                return (m >> 64) as usize;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::SplitMix64;

    /// The first outputs of the reference `splitmix64.c` from state 1234567:
    /// the stream must never change, since seeds name runs.
    #[test]
    fn splitmix64_is_the_reference_stream() {
        let mut g = SplitMix64::new(1234567);
        let expected: [u64; 5] = [
            6457827717110365317,
            3203168211198807973,
            9817491932198370423,
            4593380528125082431,
            16408922859458223821,
        ];
        for e in expected {
            assert_eq!(g.next_u64(), e);
        }
    }

    /// `below` is pinned too: the indices it draws from seed 7 for a few
    /// ranges, and it stays in range.
    #[test]
    fn below_is_in_range_and_pinned() {
        let mut g = SplitMix64::new(7);
        let drawn: Vec<usize> = [1, 2, 3, 5, 8, 13, 1000].map(|n| g.below(n)).to_vec();
        assert_eq!(drawn, PINNED_BELOW);
        let mut g = SplitMix64::new(0);
        for n in 1..200 {
            assert!(g.below(n) < n);
        }
    }

    const PINNED_BELOW: [usize; 7] = [0, 0, 2, 2, 3, 3, 467];
}
