//! What the machine offers the symbolic checker: the memory available now
//! and the cores, from which the node budget and the worker threads are
//! chosen when no option sets them.

/// The share of the available memory that one checker's BDDs may use by
/// default: half, so that the rest of the system (and a second checker)
/// keeps room.
const MEMORY_SHARE: u64 = 2;

/// Bytes of memory available to new allocations without swapping:
/// `MemAvailable` of `/proc/meminfo`, or less under a limit on the
/// process's address space (`ulimit -v`): the room left below it. `None`
/// where neither can be read (other systems than Linux).
pub(crate) fn available_memory() -> Option<u64> {
    let info = std::fs::read_to_string("/proc/meminfo").ok();
    let available = info.as_deref().and_then(mem_available);
    match (available, address_space_room()) {
        (Some(a), Some(r)) => Some(a.min(r)),
        (a, r) => a.or(r),
    }
}

/// The bytes of address space left below the process's limit on it
/// (`RLIMIT_AS`, "Max address space" in `/proc/self/limits`), `None`
/// without such a limit.
fn address_space_room() -> Option<u64> {
    let limits = std::fs::read_to_string("/proc/self/limits").ok()?;
    let limit = address_space_limit(&limits)?;
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let used = status_kib(&status, "VmSize:")?.checked_mul(1024)?;
    Some(limit.saturating_sub(used))
}

/// The soft limit of the "Max address space" line, in bytes; `None` when
/// unlimited.
fn address_space_limit(limits: &str) -> Option<u64> {
    let line = limits
        .lines()
        .find(|l| l.starts_with("Max address space"))?;
    line.trim_start_matches("Max address space")
        .split_whitespace()
        .next()?
        .parse()
        .ok()
}

/// A `kB` figure of `/proc/self/status`.
fn status_kib(status: &str, key: &str) -> Option<u64> {
    let line = status.lines().find(|l| l.starts_with(key))?;
    line[key.len()..].split_whitespace().next()?.parse().ok()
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
/// [`available_memory`]. Under a limit on the address space, the stacks of
/// OxiDD's worker threads (reserved whole, 1 GiB each by default) come out
/// of it first, so that the pool can still be built.
pub(super) fn memory_budget() -> Option<u64> {
    let stacks = match address_space_room() {
        Some(_) => crate::bdd::worker_stack_bytes(),
        None => 0,
    };
    available_memory().map(|m| m.saturating_sub(stacks) / MEMORY_SHARE)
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
    fn reads_the_address_space_limit() {
        let limited = "Max stack size            8388608              unlimited            bytes\n\
                       Max address space         2048000000           unlimited            bytes\n";
        assert_eq!(address_space_limit(limited), Some(2_048_000_000));
        let free = "Max address space         unlimited            unlimited            bytes\n";
        assert_eq!(address_space_limit(free), None);
        assert_eq!(status_kib("VmSize:\t  123 kB\n", "VmSize:"), Some(123));
    }

    #[test]
    fn the_machine_has_a_core() {
        assert!(cores() >= 1);
        if cfg!(target_os = "linux") {
            assert!(memory_budget().is_some_and(|b| b > 0));
        }
    }
}
