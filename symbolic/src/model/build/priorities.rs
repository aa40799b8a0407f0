//! Channel and process priorities: groups of names, lowest first, become
//! priority levels (see [`Network::priority`]).

use crate::model::error::ModelError;
use crate::model::resolve::Entity;
use crate::model::{ChannelId, Network};

/// Gives channels and processes the levels of their groups. A channel's
/// level is its group's index minus the index of `default` (0 without
/// one), so that unnamed channels and internal transitions are at 0; a
/// process's level is its group's index.
pub(super) fn assign(
    net: &mut Network,
    channels: &[Vec<String>],
    processes: &[Vec<String>],
) -> Result<(), ModelError> {
    let default = channels
        .iter()
        .position(|g| g.iter().any(|c| c == "default"))
        .unwrap_or(0) as i32;
    for (level, group) in channels.iter().enumerate() {
        for name in group.iter().filter(|c| *c != "default") {
            for c in channels_named(net, name)? {
                net.channels[c.index()].priority = level as i32 - default;
            }
        }
    }
    for (level, group) in processes.iter().enumerate() {
        for name in group {
            let mut found = false;
            for p in &mut net.processes {
                if p.name == *name || p.template == *name {
                    p.priority = level as i32;
                    found = true;
                }
            }
            if !found {
                return Err(ModelError::UnknownName {
                    at: "process priorities".into(),
                    kind: "process or template",
                    name: name.clone(),
                });
            }
        }
    }
    Ok(())
}

/// The global channels `name` denotes: a channel, every element of a
/// channel array, or one element `a[i]` with a literal index.
fn channels_named(net: &Network, name: &str) -> Result<Vec<ChannelId>, ModelError> {
    let unknown = || ModelError::UnknownName {
        at: "channel priorities".into(),
        kind: "channel",
        name: name.to_string(),
    };
    let (base, index) = match name.split_once('[') {
        Some((b, rest)) => {
            let i: i64 = rest
                .strip_suffix(']')
                .and_then(|i| i.trim().parse().ok())
                .ok_or_else(unknown)?;
            (b.trim(), Some(i))
        }
        None => (name.trim(), None),
    };
    match (net.global_scope.get(base), index) {
        (Some(Entity::Channel(c)), None) => Ok(vec![c]),
        (Some(Entity::ChannelArray(a)), None) => {
            let a = net.channel_array(a);
            Ok((0..a.len).map(|k| ChannelId(a.first.0 + k)).collect())
        }
        (Some(Entity::ChannelArray(a)), Some(i)) => {
            let a = net.channel_array(a);
            if (0..a.len as i64).contains(&i) {
                Ok(vec![ChannelId(a.first.0 + i as u32)])
            } else {
                Err(unknown())
            }
        }
        _ => Err(unknown()),
    }
}
