//! What the machine offers the symbolic checker: the memory available now
//! and the cores, from which the node budget and the worker threads are
//! chosen when no option sets them.

/// The share of the available memory that one checker's BDDs may use by
/// default: half, so that the rest of the system (and a second checker)
/// keeps room.
const MEMORY_SHARE: u64 = 2;

/// Bytes of memory available to new allocations without swapping:
/// `MemAvailable` of `/proc/meminfo`; `None` where that cannot be read
/// (other systems than Linux).
pub(crate) fn available_memory() -> Option<u64> {
    let info = std::fs::read_to_string("/proc/meminfo").ok()?;
    mem_available(&info)
}

/// `MemAvailable` of a `/proc/meminfo` text, in bytes.
fn mem_available(info: &str) -> Option<u64> {
    let line = info.lines().find(|l| l.starts_with("MemAvailable:"))?;
    let mut words = line.split_whitespace().skip(1);
    let kib: u64 = words.next()?.parse().ok()?;
    match words.next() {
        Some("kB") | None => kib.checked_mul(1024),
        Some(_) => None,
    }
}

/// The memory one checker's BDDs may use by default, in bytes: a share of
/// [`available_memory`].
pub(super) fn memory_budget() -> Option<u64> {
    available_memory().map(|m| m / MEMORY_SHARE)
}

/// The cores this process may run on (1 where that is unknown).
pub(super) fn cores() -> u32 {
    std::thread::available_parallelism()
        .map(|n| u32::try_from(n.get()).unwrap_or(u32::MAX))
        .unwrap_or(1)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_mem_available_in_bytes() {
        let info =
            "MemTotal:       24683768 kB\nMemFree:  620812 kB\nMemAvailable:   23013136 kB\n";
        assert_eq!(mem_available(info), Some(23013136 * 1024));
        assert_eq!(mem_available("MemTotal: 5 kB\n"), None);
        assert_eq!(mem_available("MemAvailable: lots kB\n"), None);
    }

    #[test]
    fn the_machine_has_a_core() {
        assert!(cores() >= 1);
        if cfg!(target_os = "linux") {
            assert!(memory_budget().is_some_and(|b| b > 0));
        }
    }
}
