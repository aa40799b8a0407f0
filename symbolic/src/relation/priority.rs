//! Priorities in the relation: a partition is blocked where one of higher
//! priority is enabled (see [`crate::semantics`]).

use super::Partition;
use crate::bdd::{BddError, Manager};

/// Restricts each action partition's `en` (and with it its relation,
/// whose first cluster holds `en`) to the states where no partition of
/// strictly higher priority is enabled. `priorities[i]` is the priority of
/// `partitions[i]`; the enabling conditions compared are those before any
/// restriction, as the rule says.
pub(super) fn block_lower(
    m: &Manager,
    partitions: &mut [Partition],
    priorities: &[(i32, i32)],
) -> Result<(), BddError> {
    let mut levels: Vec<(i32, i32)> = priorities.to_vec();
    levels.sort_unstable();
    levels.dedup();
    // `above[k]`: where some partition of priority above `levels[k]` is enabled.
    let mut above = vec![m.ff(); levels.len()];
    for k in (0..levels.len().saturating_sub(1)).rev() {
        let mut at_next = m.ff();
        for (p, prio) in partitions.iter().zip(priorities) {
            if *prio == levels[k + 1] {
                at_next = m.or(&at_next, &p.enabled)?;
            }
        }
        above[k] = m.or(&above[k + 1], &at_next)?;
    }
    for (p, prio) in partitions.iter_mut().zip(priorities) {
        let Ok(k) = levels.binary_search(prio) else {
            continue;
        };
        if above[k].is_false() {
            continue;
        }
        let free = m.not(&above[k])?;
        p.enabled = m.and(&p.enabled, &free)?;
        if let Some(first) = p.clusters.first_mut() {
            first.rel = m.and(&first.rel, &free)?;
        }
    }
    Ok(())
}
