//! Clock caps: each clock's `max_constant`, the largest constant it is
//! compared with (a clock's values are capped one above it), the same for
//! clocks joined by copies `x = y + d`.

use crate::model::error::ModelError;
use crate::model::{Expr, Interval, Network};

/// Sets each clock's `max_constant` from the bounds it is compared with.
pub(super) fn compute_clock_caps(net: &mut Network) -> Result<(), ModelError> {
    let mut caps = vec![0i64; net.clocks.len()];
    let mut note =
        |net: &Network, at: &str, e: &Expr, locals: &[Interval]| -> Result<(), ModelError> {
            let mut err = None;
            e.visit(&mut |sub| {
                if let Expr::ClockCmp { clock, bound, .. } = sub {
                    let iv = net.interval(bound, locals);
                    if iv.hi >= i32::MAX as i64 && err.is_none() {
                        err = Some(ModelError::UnboundedClockBound {
                            at: at.to_string(),
                            constraint: net.clock(*clock).name.clone(),
                        });
                    }
                    let c = &mut caps[clock.index()];
                    *c = (*c).max(iv.hi);
                }
            });
            err.map_or(Ok(()), Err)
        };
    for p in &net.processes {
        for l in &p.locations {
            if let Some(inv) = &l.invariant {
                note(
                    net,
                    &format!("process {}, invariant of `{}`", p.name, l.name),
                    inv,
                    &[],
                )?;
            }
        }
        for (k, e) in p.edges.iter().enumerate() {
            let mut locals: Vec<Interval> = e
                .selects
                .iter()
                .map(|s| Interval::new(s.lo, s.hi))
                .collect();
            locals.resize(
                e.frame,
                Interval {
                    lo: i32::MIN as i64,
                    hi: i32::MAX as i64,
                },
            );
            let at = format!(
                "process {}, edge {k} ({} -> {})",
                p.name,
                p.location(e.source).name,
                p.location(e.target).name
            );
            note(net, &at, &e.guard, &locals)?;
            let mut res = Ok(());
            for s in &e.update {
                s.visit_exprs(&mut |x| {
                    if res.is_ok() {
                        res = note(net, &at, x, &locals);
                    }
                });
            }
            res?;
        }
    }
    for f in &net.functions {
        let mut res = Ok(());
        for s in &f.body {
            s.visit_exprs(&mut |x| {
                if res.is_ok() {
                    res = note(net, &format!("function {}", f.name), x, &[]);
                }
            });
        }
        res?;
    }
    // Clocks joined by copies share one cap (see `Network::unify_copy_caps`).
    let caps = net.unify_copy_caps(caps);
    for (c, cap) in net.clocks.iter_mut().zip(caps) {
        c.max_constant = cap.max(0);
    }
    Ok(())
}
