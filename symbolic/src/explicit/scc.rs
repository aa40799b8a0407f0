//! Strongly connected components of the graph restricted to a set of
//! states (Tarjan's algorithm, iterative so that deep graphs do not
//! overflow the stack).

use super::bits::Bits;
use super::graph::{Budget, Graph, NONE};
use crate::check::CheckError;

/// The components of the graph restricted to a set `z`.
#[derive(Debug)]
pub(crate) struct Sccs {
    /// The component of each state of `z`; `NONE` outside `z`.
    pub(crate) comp: Vec<u32>,
    /// The states of *good* components: nontrivial (more than one state, or
    /// a self-loop) and, when fairness is asked for, containing a tick edge
    /// between two of its states. A path can stay in a good component
    /// forever (with infinitely many ticks, if fair).
    pub(crate) good: Bits,
}

/// The components of `g` restricted to `z`; see [`Sccs::good`] for `fair`.
pub(crate) fn sccs(
    g: &Graph,
    z: &Bits,
    fair: bool,
    budget: &mut Budget,
) -> Result<Sccs, CheckError> {
    let n = g.len();
    let mut index = vec![NONE; n];
    let mut low = vec![0u32; n];
    let mut comp = vec![NONE; n];
    let mut on_stack = Bits::empty(n);
    let mut stack: Vec<u32> = Vec::new();
    // The depth-first call stack: a state and the position of its next edge.
    let mut calls: Vec<(u32, usize)> = Vec::new();
    let mut good = Bits::empty(n);
    let mut next_index = 0u32;
    let mut next_comp = 0u32;
    let mut members = Vec::new();
    for root in z.iter() {
        if index[root] != NONE {
            continue;
        }
        let root = root as u32;
        index[root as usize] = next_index;
        low[root as usize] = next_index;
        next_index += 1;
        stack.push(root);
        on_stack.insert(root as usize);
        calls.push((root, 0));
        while let Some(&(v, pos)) = calls.last() {
            budget.step(|| format!("computing components: {next_index} of {n} states visited"))?;
            let out = g.succ(v);
            if let Some(&w) = out.get(pos) {
                if let Some(top) = calls.last_mut() {
                    top.1 += 1;
                }
                let wi = w as usize;
                if !z.contains(wi) {
                    continue;
                }
                if index[wi] == NONE {
                    index[wi] = next_index;
                    low[wi] = next_index;
                    next_index += 1;
                    stack.push(w);
                    on_stack.insert(wi);
                    calls.push((w, 0));
                } else if on_stack.contains(wi) {
                    low[v as usize] = low[v as usize].min(index[wi]);
                }
                continue;
            }
            calls.pop();
            if let Some(&(u, _)) = calls.last() {
                low[u as usize] = low[u as usize].min(low[v as usize]);
            }
            if low[v as usize] != index[v as usize] {
                continue;
            }
            // `v` is the root of a component: pop it.
            members.clear();
            while let Some(w) = stack.pop() {
                on_stack.remove(w as usize);
                comp[w as usize] = next_comp;
                members.push(w);
                if w == v {
                    break;
                }
            }
            let nontrivial = members.len() > 1 || g.succ(v).contains(&v);
            let is_good = nontrivial
                && (!fair
                    || members.iter().any(|&m| {
                        let t = g.tick[m as usize];
                        t != NONE && comp[t as usize] == next_comp
                    }));
            if is_good {
                for &m in &members {
                    good.insert(m as usize);
                }
            }
            next_comp += 1;
        }
    }
    Ok(Sccs { comp, good })
}
