//! Evaluation of expressions and execution of statements on a concrete
//! state, exactly as the module docs of [`semantics`](super) define them.
//!
//! - Evaluation is left to right. `&&`, `||`, `imply` and `?:` evaluate only
//!   the operands they need; every other operator evaluates all of its
//!   operands, and a fault in any evaluated operand faults the whole.
//! - Intermediate values (operands, `let` locals, parameters, results) are
//!   mathematical integers, represented in 64 bits: leaving `i64` is an
//!   [`Overflow`](FaultKind::Overflow). `/` and `%` truncate toward zero.
//!   The bitwise operators act on the 64-bit two's-complement value; `a << b`
//!   is `a * 2^b` (an overflow if it leaves `i64`), `a >> b` rounds down,
//!   and a shift by `b` outside `0..=63` faults
//!   ([`BadShift`](FaultKind::BadShift)).
//! - The range of a variable is checked at each assignment to it
//!   ([`OutOfRange`](FaultKind::OutOfRange)), never in between.
//! - A clock reset to `v` faults if `v < 0` and otherwise stores
//!   `min(v, cap)`; a clock constraint compares the stored (capped) value.
//! - A function with a result that ends without `return` faults
//!   ([`MissingReturn`](FaultKind::MissingReturn)).
//! - A `while` (or `do … while`) loop about to start iteration
//!   [`MAX_LOOP_ITERATIONS`]` + 1` faults
//!   ([`LoopBound`](FaultKind::LoopBound)), naming the innermost function
//!   running it.
//!
//! - Each loop iteration and each call first asks the running check's
//!   budget (`crate::check::budget`): past its deadline or memory limit,
//!   evaluation ends with [`Stopped`](FaultKind::Stopped), not a model error.
//!
//! A *frame* holds an edge's select values and `let` locals, or a
//! function's parameters and locals, by [`LocalId`](crate::model::LocalId);
//! a slot beyond the end of the frame reads as 0 (the builder sizes frames,
//! so this never happens for frames made by the semantics).

use super::{FaultKind, State};
use crate::model::{
    apply_binop, ArithError, Builtin, ClockId, Expr, Function, LValue, Network, Stmt, VarId,
    MAX_LOOP_ITERATIONS,
};
use crate::syntax::ast::{BinOp, UnOp};

/// [`FaultKind::Stopped`] when the check running on this thread has reached
/// a limit: asked before each loop iteration and each call, so that a long
/// or exponential computation in one update stops with its check.
pub(crate) fn within_budget() -> Result<(), FaultKind> {
    match crate::check::budget::exceeded() {
        Some(limit) => Err(FaultKind::Stopped(limit)),
        None => Ok(()),
    }
}

impl From<ArithError> for FaultKind {
    fn from(e: ArithError) -> Self {
        match e {
            ArithError::DivisionByZero => FaultKind::DivisionByZero,
            ArithError::Overflow => FaultKind::Overflow,
            ArithError::BadShift(amount) => FaultKind::BadShift { amount },
        }
    }
}

/// Where statements write. The semantics runs updates on a mutable state;
/// pure functions called from expressions run on a frozen one (the builder
/// rejects any write to model state in them, so their writes never happen).
pub(crate) trait Store {
    /// The state read by expressions.
    fn state(&self) -> &State;
    /// Writes a variable (its range already checked).
    fn set_var(&mut self, v: VarId, value: i64);
    /// Writes a clock (already capped).
    fn set_clock(&mut self, c: ClockId, value: i64);
}

impl Store for &mut State {
    fn state(&self) -> &State {
        self
    }
    fn set_var(&mut self, v: VarId, value: i64) {
        self.vars[v.index()] = value;
    }
    fn set_clock(&mut self, c: ClockId, value: i64) {
        self.clocks[c.index()] = value;
    }
}

/// A state that statements may read but not write.
struct Frozen<'s>(&'s State);

impl Store for Frozen<'_> {
    fn state(&self) -> &State {
        self.0
    }
    fn set_var(&mut self, _: VarId, _: i64) {
        debug_assert!(false, "a pure function wrote a variable");
    }
    fn set_clock(&mut self, _: ClockId, _: i64) {
        debug_assert!(false, "a pure function reset a clock");
    }
}

/// How a statement list ended.
enum Flow {
    /// It ran to its end.
    Next,
    /// It executed `return`, with the value if any.
    Return(Option<i64>),
}

/// Evaluates expressions and runs statements of one network with given
/// clock caps. States and frames must belong to the network (the
/// [`Semantics`](super::Semantics) checks states it is given).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Evaluator<'a> {
    net: &'a Network,
    caps: &'a [i64],
}

impl<'a> Evaluator<'a> {
    /// An evaluator for `net` whose clock resets are capped at `caps`.
    pub(crate) fn new(net: &'a Network, caps: &'a [i64]) -> Self {
        Evaluator { net, caps }
    }

    /// Evaluates `e` in `state` and `frame`. Booleans are 0 and 1.
    pub(crate) fn eval(&self, e: &Expr, state: &State, frame: &[i64]) -> Result<i64, FaultKind> {
        Ok(match e {
            Expr::Const(v) => *v,
            Expr::Var(v) => state.vars[v.index()],
            Expr::Elem { array, index } => {
                let a = self.net.array(*array);
                let i = self.eval(index, state, frame)?;
                match a.element(i) {
                    Some(v) => state.vars[v.index()],
                    None => {
                        return Err(FaultKind::IndexOutOfBounds {
                            name: a.name.clone(),
                            index: i,
                            len: a.len,
                        })
                    }
                }
            }
            Expr::Table { table, index } => {
                let t = self.net.table(*table);
                let i = self.eval(index, state, frame)?;
                match usize::try_from(i).ok().and_then(|k| t.values.get(k)) {
                    Some(v) => *v,
                    None => {
                        return Err(FaultKind::IndexOutOfBounds {
                            name: t.name.clone(),
                            index: i,
                            len: u32::try_from(t.values.len()).unwrap_or(u32::MAX),
                        })
                    }
                }
            }
            Expr::Local(l) => frame.get(l.index()).copied().unwrap_or(0),
            Expr::ClockCmp { clock, op, bound } => {
                let b = self.eval(bound, state, frame)?;
                apply_binop(*op, state.clocks[clock.index()], b)?
            }
            Expr::At { process, location } => {
                (state.locations[process.index()] == *location) as i64
            }
            Expr::Unary(UnOp::Neg, a) => self
                .eval(a, state, frame)?
                .checked_neg()
                .ok_or(FaultKind::Overflow)?,
            Expr::Unary(UnOp::Not, a) => (self.eval(a, state, frame)? == 0) as i64,
            Expr::Unary(UnOp::BitNot, a) => !self.eval(a, state, frame)?,
            Expr::Binary(op @ (BinOp::And | BinOp::Or | BinOp::Imply), a, b) => {
                let a = self.eval(a, state, frame)? != 0;
                // The left operand decides when it is false for `&&` and
                // `imply`, true for `||`.
                let decided = match op {
                    BinOp::And => (!a).then_some(false),
                    BinOp::Or => a.then_some(true),
                    _ => (!a).then_some(true),
                };
                match decided {
                    Some(v) => v as i64,
                    None => (self.eval(b, state, frame)? != 0) as i64,
                }
            }
            Expr::Binary(op, a, b) => {
                let a = self.eval(a, state, frame)?;
                let b = self.eval(b, state, frame)?;
                apply_binop(*op, a, b)?
            }
            Expr::Cond(c, a, b) => {
                if self.eval(c, state, frame)? != 0 {
                    self.eval(a, state, frame)?
                } else {
                    self.eval(b, state, frame)?
                }
            }
            Expr::Builtin(f, args) => {
                let vals = args
                    .iter()
                    .map(|a| self.eval(a, state, frame))
                    .collect::<Result<Vec<_>, _>>()?;
                match (f, vals.as_slice()) {
                    (Builtin::Min, [a, b]) => *a.min(b),
                    (Builtin::Max, [a, b]) => *a.max(b),
                    (Builtin::Abs, [a]) => a.checked_abs().ok_or(FaultKind::Overflow)?,
                    // The resolver checks arities; a malformed call has no value.
                    _ => 0,
                }
            }
            Expr::Call { function, args } => {
                let f = self.net.function(*function);
                let frame = self.call_frame(f, args, state, frame)?;
                self.run_function(f, &mut Frozen(state), frame)?
                    .unwrap_or(0)
            }
        })
    }

    /// Evaluates a boolean expression.
    pub(crate) fn holds(&self, e: &Expr, state: &State, frame: &[i64]) -> Result<bool, FaultKind> {
        Ok(self.eval(e, state, frame)? != 0)
    }

    /// Runs `stmts` on `state` in `frame` (an edge's update).
    pub(crate) fn exec(
        &self,
        stmts: &[Stmt],
        mut state: &mut State,
        frame: &mut Vec<i64>,
    ) -> Result<(), FaultKind> {
        self.exec_in(stmts, &mut state, frame).map(|_| ())
    }

    /// The frame of a call: the arguments, evaluated left to right in the
    /// caller's frame, then zeroed locals.
    fn call_frame(
        &self,
        f: &Function,
        args: &[Expr],
        state: &State,
        caller: &[i64],
    ) -> Result<Vec<i64>, FaultKind> {
        let mut frame = Vec::with_capacity(f.frame.max(args.len()));
        for a in args {
            frame.push(self.eval(a, state, caller)?);
        }
        frame.resize(f.frame.max(args.len()), 0);
        Ok(frame)
    }

    /// Runs a function body; its result, `None` for a function without one.
    fn run_function(
        &self,
        f: &Function,
        store: &mut impl Store,
        mut frame: Vec<i64>,
    ) -> Result<Option<i64>, FaultKind> {
        within_budget()?;
        let flow = self
            .exec_in(&f.body, store, &mut frame)
            .map_err(|e| match e {
                // The innermost function running the loop names it.
                FaultKind::LoopBound {
                    function: None,
                    bound,
                } => FaultKind::LoopBound {
                    function: Some(f.name.clone()),
                    bound,
                },
                e => e,
            })?;
        match flow {
            Flow::Return(v) => Ok(v),
            Flow::Next if f.returns.is_some() => Err(FaultKind::MissingReturn {
                name: f.name.clone(),
            }),
            Flow::Next => Ok(None),
        }
    }

    fn exec_in(
        &self,
        stmts: &[Stmt],
        store: &mut impl Store,
        frame: &mut Vec<i64>,
    ) -> Result<Flow, FaultKind> {
        for s in stmts {
            if let Flow::Return(v) = self.exec_one(s, store, frame)? {
                return Ok(Flow::Return(v));
            }
        }
        Ok(Flow::Next)
    }

    fn exec_one(
        &self,
        s: &Stmt,
        store: &mut impl Store,
        frame: &mut Vec<i64>,
    ) -> Result<Flow, FaultKind> {
        match s {
            Stmt::Assign { target, value } => match target {
                LValue::Var(v) => {
                    let x = self.eval(value, store.state(), frame)?;
                    self.assign(store, *v, x)?;
                }
                LValue::Elem { array, index } => {
                    // The index is evaluated (and checked) before the value.
                    let a = self.net.array(*array);
                    let i = self.eval(index, store.state(), frame)?;
                    let Some(v) = a.element(i) else {
                        return Err(FaultKind::IndexOutOfBounds {
                            name: a.name.clone(),
                            index: i,
                            len: a.len,
                        });
                    };
                    let x = self.eval(value, store.state(), frame)?;
                    self.assign(store, v, x)?;
                }
                LValue::Local(l) => {
                    let x = self.eval(value, store.state(), frame)?;
                    set_slot(frame, l.index(), x);
                }
            },
            Stmt::Reset { clock, value } => {
                let x = self.eval(value, store.state(), frame)?;
                if x < 0 {
                    return Err(FaultKind::NegativeClock {
                        clock: *clock,
                        name: self.net.clock(*clock).name.clone(),
                        value: x,
                    });
                }
                let cap = self.caps.get(clock.index()).copied().unwrap_or(i64::MAX);
                store.set_clock(*clock, x.min(cap));
            }
            Stmt::CopyClock {
                clock,
                source,
                offset,
            } => {
                let d = self.eval(offset, store.state(), frame)?;
                if d < 0 {
                    return Err(FaultKind::NegativeClockOffset {
                        clock: *clock,
                        name: self.net.clock(*clock).name.clone(),
                        offset: d,
                    });
                }
                let from = store.state().clocks[source.index()];
                // Saturating: the sum is capped anyway, and no cap is `i64::MAX`.
                let x = from.saturating_add(d);
                let cap = self.caps.get(clock.index()).copied().unwrap_or(i64::MAX);
                store.set_clock(*clock, x.min(cap));
            }
            Stmt::If {
                cond,
                then,
                otherwise,
            } => {
                let branch = if self.holds(cond, store.state(), frame)? {
                    then
                } else {
                    otherwise
                };
                return self.exec_in(branch, store, frame);
            }
            Stmt::For {
                local,
                lo,
                hi,
                body,
            } => {
                for i in *lo..=*hi {
                    within_budget()?;
                    set_slot(frame, local.index(), i);
                    if let Flow::Return(v) = self.exec_in(body, store, frame)? {
                        return Ok(Flow::Return(v));
                    }
                }
            }
            Stmt::While {
                cond,
                body,
                do_while,
            } => {
                let mut done = 0u32;
                if *do_while {
                    if let Flow::Return(v) = self.exec_in(body, store, frame)? {
                        return Ok(Flow::Return(v));
                    }
                    done = 1;
                }
                while self.holds(cond, store.state(), frame)? {
                    within_budget()?;
                    if done >= MAX_LOOP_ITERATIONS {
                        return Err(FaultKind::LoopBound {
                            function: None,
                            bound: MAX_LOOP_ITERATIONS,
                        });
                    }
                    if let Flow::Return(v) = self.exec_in(body, store, frame)? {
                        return Ok(Flow::Return(v));
                    }
                    done += 1;
                }
            }
            Stmt::Call { function, args } => {
                let f = self.net.function(*function);
                let callee = self.call_frame(f, args, store.state(), frame)?;
                self.run_function(f, store, callee)?;
            }
            Stmt::Return(value) => {
                let v = match value {
                    Some(e) => Some(self.eval(e, store.state(), frame)?),
                    None => None,
                };
                return Ok(Flow::Return(v));
            }
        }
        Ok(Flow::Next)
    }

    /// Assigns `x` to `v`, checking its range.
    fn assign(&self, store: &mut impl Store, v: VarId, x: i64) -> Result<(), FaultKind> {
        let var = self.net.var(v);
        if !(var.lo..=var.hi).contains(&x) {
            return Err(FaultKind::OutOfRange {
                var: v,
                name: var.name.clone(),
                value: x,
                lo: var.lo,
                hi: var.hi,
            });
        }
        store.set_var(v, x);
        Ok(())
    }
}

fn set_slot(frame: &mut Vec<i64>, i: usize, x: i64) {
    if frame.len() <= i {
        frame.resize(i + 1, 0);
    }
    frame[i] = x;
}
