//! Expressions and statements to BDDs, with their faults.
//!
//! # Expressions
//!
//! An expression evaluates to a [`SymVal`] — a Boolean function or a
//! [`SymInt`] — together with a *fault* BDD: the states in which evaluating
//! it faults (division or remainder by zero, an array or table index out of
//! bounds, a function ending without `return`). Evaluation follows the
//! semantics' order: an operand that is not evaluated cannot fault, so
//! `a && b` faults where `a` faults or where `a` holds and `b` faults (and
//! likewise for `||`, `imply` and `?:`); every other operator faults where
//! any operand does. Values are meaningless inside the fault set, which the
//! callers treat as a model error anyway. An arithmetic operation whose
//! exact result leaves `i64` (`+`, `-`, `*`, unary `-`, `abs`, `<<`,
//! `i64::MIN / −1`) faults there too, as in the semantics
//! ([`bits`] computes each such result wide enough to see it).
//!
//! Array reads at a computed index are multiplexers over the elements
//! (`ite(i = 0, a[0], ite(i = 1, a[1], …))`); table reads are multiplexers
//! over the index values, bit by bit. Calls are inlined: the callee's body
//! is executed symbolically in a fresh frame (see below), its result is the
//! guarded value of its `return`s.
//!
//! Every subexpression is encoded as a bit vector; none is tabulated by
//! enumerating its support (operations on constants fold instead, which is
//! what tabulation would buy for the common case of constant operands).
//!
//! # Statements
//!
//! Statements run by *guarded symbolic execution*: the executor carries an
//! environment (the symbolic value of every slot written so far) and a
//! guard (the states in which the statement runs). An assignment under
//! guard `g` sets the slot to `ite(g, new, old)`; `if c` runs its branches
//! under `g ∧ c` and `g ∧ ¬c` one after the other (the guards are disjoint,
//! so no merge is needed); `for` is unrolled; `while` is unrolled until no
//! state is still in the loop (or the iteration bound faults the rest, see
//! `while_loop`); `return v` records
//! `ite(g, v, result)` and adds `g` to the *returned* set, which is removed
//! from the guard of every later statement of the function. Faults met under
//! the guard are added to the executor's fault set: besides the expression
//! faults, an assignment outside the variable's range, an index out of
//! bounds on the left-hand side, and a reset of a clock to a negative value.
//! Clock resets store `min(value, cap)`.

use super::bits::{self, SymInt};
use super::EncodeError;
use super::{Encoding, SlotId};
use crate::bdd::{Bdd, Manager};
use crate::model::{
    Builtin, Expr, FunctionId, Interval, LValue, Network, Stmt, Type, MAX_LOOP_ITERATIONS,
};
use crate::syntax::ast::{BinOp, UnOp};
use std::collections::HashMap;

/// A symbolic value.
#[derive(Clone, Debug)]
pub(crate) enum SymVal {
    /// A Boolean.
    Bool(Bdd),
    /// An integer.
    Int(SymInt),
}

impl SymVal {
    /// As a Boolean (an integer is true when non-zero).
    pub(crate) fn to_bool(&self, m: &Manager) -> Result<Bdd, EncodeError> {
        match self {
            SymVal::Bool(b) => Ok(b.clone()),
            SymVal::Int(i) => {
                if i.iv.lo >= 0 && i.iv.hi <= 1 {
                    return Ok(i.bits[0].clone());
                }
                Ok(m.not(&bits::eq_const(m, i, 0)?)?)
            }
        }
    }

    /// As an integer (a Boolean is 0 or 1).
    pub(crate) fn to_int(&self, m: &Manager) -> SymInt {
        match self {
            SymVal::Int(i) => i.clone(),
            SymVal::Bool(b) => {
                if b.is_true() {
                    SymInt::constant(m, 1)
                } else if b.is_false() {
                    SymInt::constant(m, 0)
                } else {
                    SymInt {
                        bits: vec![b.clone(), m.ff()],
                        iv: Interval::BOOL,
                    }
                }
            }
        }
    }
}

/// The symbolic values of the slots written so far; other slots hold their
/// current-copy value.
#[derive(Clone, Debug, Default)]
pub(crate) struct Env {
    /// Written slots and their new values.
    pub written: HashMap<SlotId, SymInt>,
}

/// A frame of locals (select values, parameters, `let` and `for` locals).
pub(crate) type Frame = Vec<Option<SymVal>>;

/// Evaluates expressions of one network in one encoding.
pub(crate) struct Evaluator<'a> {
    /// The network.
    pub net: &'a Network,
    /// The encoding.
    pub enc: &'a Encoding,
}

/// The state of a function body being executed: where it has returned and
/// with what.
struct Ret {
    returned: Bdd,
    value: Option<SymVal>,
}

/// Guarded symbolic execution of statements (see the module docs).
pub(crate) struct Exec {
    /// The values written so far.
    pub env: Env,
    /// Where execution so far has faulted.
    pub fault: Bdd,
}

fn depth_error() -> EncodeError {
    // Recursion is rejected by the builder; this only guards the stack
    // against absurdly deep expressions.
    EncodeError::TooDeep
}

impl<'a> Evaluator<'a> {
    fn m(&self) -> &'a Manager {
        &self.enc.manager
    }

    /// The value of a slot in `env` (its current value if not written).
    pub(crate) fn slot_value(&self, env: &Env, slot: SlotId) -> Result<SymInt, EncodeError> {
        if let Some(v) = env.written.get(&slot) {
            return Ok(v.clone());
        }
        Ok(SymInt::slot_value(
            self.m(),
            self.enc.layout.slot(slot),
            false,
        )?)
    }

    fn var_value(&self, env: &Env, v: crate::model::VarId) -> Result<SymVal, EncodeError> {
        let i = self.slot_value(env, self.enc.layout.var_slot[v.index()])?;
        Ok(match self.net.var(v).ty {
            Type::Bool => SymVal::Bool(SymVal::Int(i).to_bool(self.m())?),
            Type::Int => SymVal::Int(i),
        })
    }

    /// Evaluates `e` in `env` and `frame`: its value and where it faults.
    pub(crate) fn eval(
        &self,
        e: &Expr,
        env: &Env,
        frame: &Frame,
    ) -> Result<(SymVal, Bdd), EncodeError> {
        self.eval_depth(e, env, frame, 0)
    }

    /// Evaluates a Boolean expression: its value and where it faults.
    pub(crate) fn eval_bool(
        &self,
        e: &Expr,
        env: &Env,
        frame: &Frame,
    ) -> Result<(Bdd, Bdd), EncodeError> {
        let (v, f) = self.eval(e, env, frame)?;
        Ok((v.to_bool(self.m())?, f))
    }

    fn eval_int(
        &self,
        e: &Expr,
        env: &Env,
        frame: &Frame,
        depth: usize,
    ) -> Result<(SymInt, Bdd), EncodeError> {
        let (v, f) = self.eval_depth(e, env, frame, depth)?;
        Ok((v.to_int(self.m()), f))
    }

    fn eval_b(
        &self,
        e: &Expr,
        env: &Env,
        frame: &Frame,
        depth: usize,
    ) -> Result<(Bdd, Bdd), EncodeError> {
        let (v, f) = self.eval_depth(e, env, frame, depth)?;
        Ok((v.to_bool(self.m())?, f))
    }

    fn eval_depth(
        &self,
        e: &Expr,
        env: &Env,
        frame: &Frame,
        depth: usize,
    ) -> Result<(SymVal, Bdd), EncodeError> {
        let m = self.m();
        if depth > 200 {
            return Err(depth_error());
        }
        let d = depth + 1;
        let ok = |v: SymVal| Ok((v, m.ff()));
        match e {
            Expr::Const(v) => ok(SymVal::Int(SymInt::constant(m, *v))),
            Expr::Var(v) => ok(self.var_value(env, *v)?),
            Expr::Elem { array, index } => {
                let (idx, fi) = self.eval_int(index, env, frame, d)?;
                let a = self.net.array(*array);
                let mut any = m.ff();
                let mut acc: Option<SymInt> = None;
                let mut is_bool = false;
                for i in (0..a.len as i64).rev() {
                    let c = bits::eq_const(m, &idx, i)?;
                    if c.is_false() {
                        continue;
                    }
                    let Some(var) = a.element(i) else { continue };
                    is_bool = self.net.var(var).ty == Type::Bool;
                    let v = self.slot_value(env, self.enc.layout.var_slot[var.index()])?;
                    any = m.or(&any, &c)?;
                    acc = Some(match acc {
                        None => v,
                        Some(rest) => bits::ite(m, &c, &v, &rest)?,
                    });
                }
                let fault = m.or(&fi, &m.not(&any)?)?;
                let v = acc.unwrap_or_else(|| SymInt::constant(m, 0));
                let v = if is_bool {
                    SymVal::Bool(SymVal::Int(v).to_bool(m)?)
                } else {
                    SymVal::Int(v)
                };
                Ok((v, fault))
            }
            Expr::Table { table, index } => {
                let (idx, fi) = self.eval_int(index, env, frame, d)?;
                let t = self.net.table(*table);
                let mut any = m.ff();
                let mut cases = Vec::new();
                for (i, &val) in t.values.iter().enumerate() {
                    let c = bits::eq_const(m, &idx, i as i64)?;
                    if c.is_false() {
                        continue;
                    }
                    any = m.or(&any, &c)?;
                    cases.push((c, val));
                }
                let fault = m.or(&fi, &m.not(&any)?)?;
                Ok((SymVal::Int(mux_const(m, &cases)?), fault))
            }
            Expr::Local(l) => match frame.get(l.index()).cloned().flatten() {
                Some(v) => ok(v),
                // An unassigned local: the builder rejects reads before
                // assignment; treat it as 0.
                None => ok(SymVal::Int(SymInt::constant(m, 0))),
            },
            Expr::ClockCmp { clock, op, bound } => {
                let c = self.slot_value(env, self.enc.layout.clock_slot[clock.index()])?;
                let (b, fb) = self.eval_int(bound, env, frame, d)?;
                Ok((SymVal::Bool(compare(m, *op, &c, &b)?), fb))
            }
            Expr::At { process, location } => ok(SymVal::Bool(self.enc.at(*process, *location)?)),
            Expr::Unary(UnOp::Not, a) => {
                let (v, f) = self.eval_b(a, env, frame, d)?;
                Ok((SymVal::Bool(m.not(&v)?), f))
            }
            Expr::Unary(UnOp::Neg, a) => {
                let (v, f) = self.eval_int(a, env, frame, d)?;
                let (v, overflow) = bits::neg(m, &v)?;
                Ok((SymVal::Int(v), m.or(&f, &overflow)?))
            }
            Expr::Unary(UnOp::BitNot, a) => {
                let (v, f) = self.eval_int(a, env, frame, d)?;
                Ok((SymVal::Int(bits::bitnot(m, &v)?), f))
            }
            Expr::Binary(op, a, b) if op.is_logical() => {
                let (x, fx) = self.eval_b(a, env, frame, d)?;
                let (y, fy) = self.eval_b(b, env, frame, d)?;
                // Short circuit: `b` is evaluated only where it is needed.
                let (value, needed) = match op {
                    BinOp::And => (m.and(&x, &y)?, x.clone()),
                    BinOp::Or => (m.or(&x, &y)?, m.not(&x)?),
                    _ => (m.imp(&x, &y)?, x.clone()),
                };
                let fault = m.or(&fx, &m.and(&needed, &fy)?)?;
                Ok((SymVal::Bool(value), fault))
            }
            Expr::Binary(op, a, b) => {
                let (x, fx) = self.eval_int(a, env, frame, d)?;
                let (y, fy) = self.eval_int(b, env, frame, d)?;
                let fault = m.or(&fx, &fy)?;
                if op.is_comparison() {
                    return Ok((SymVal::Bool(compare(m, *op, &x, &y)?), fault));
                }
                let (v, overflow) = match op {
                    BinOp::Add => bits::add(m, &x, &y)?,
                    BinOp::Sub => bits::sub(m, &x, &y)?,
                    BinOp::Mul => bits::mul(m, &x, &y)?,
                    BinOp::BitAnd | BinOp::BitOr | BinOp::BitXor => {
                        (bits::bitwise(m, *op, &x, &y)?, m.ff())
                    }
                    BinOp::Shl | BinOp::Shr => {
                        let below = bits::lt(m, &y, &SymInt::constant(m, 0))?;
                        let above = bits::lt(m, &SymInt::constant(m, 63), &y)?;
                        let bad = m.or(&below, &above)?;
                        let (v, overflow) = bits::shift(m, *op, &x, &y)?;
                        // A bad amount is its own fault; no overflow is counted there.
                        (v, m.or(&bad, &overflow)?)
                    }
                    BinOp::Div | BinOp::Rem => {
                        let zero = bits::eq_const(m, &y, 0)?;
                        let (q, r, overflow) = bits::divrem(m, &x, &y)?;
                        if *op == BinOp::Div {
                            (q, m.or(&zero, &overflow)?)
                        } else {
                            (r, zero)
                        }
                    }
                    _ => return Err(depth_error()),
                };
                Ok((SymVal::Int(v), m.or(&fault, &overflow)?))
            }
            Expr::Cond(c, a, b) => {
                let (cv, fc) = self.eval_b(c, env, frame, d)?;
                let (x, fx) = self.eval_depth(a, env, frame, d)?;
                let (y, fy) = self.eval_depth(b, env, frame, d)?;
                let fault = m.or(&fc, &m.or(&m.and(&cv, &fx)?, &m.and(&m.not(&cv)?, &fy)?)?)?;
                let v = match (&x, &y) {
                    (SymVal::Bool(p), SymVal::Bool(q)) => SymVal::Bool(m.ite(&cv, p, q)?),
                    _ => SymVal::Int(bits::ite(m, &cv, &x.to_int(m), &y.to_int(m))?),
                };
                Ok((v, fault))
            }
            Expr::Builtin(f, args) => {
                let mut vals = Vec::new();
                let mut fault = m.ff();
                for a in args {
                    let (v, fa) = self.eval_int(a, env, frame, d)?;
                    fault = m.or(&fault, &fa)?;
                    vals.push(v);
                }
                let zero = SymInt::constant(m, 0);
                let a0 = vals.first().unwrap_or(&zero);
                let a1 = vals.get(1).unwrap_or(&zero);
                let (v, overflow) = match f {
                    Builtin::Min => (bits::min(m, a0, a1)?, m.ff()),
                    Builtin::Max => (bits::max(m, a0, a1)?, m.ff()),
                    Builtin::Abs => bits::abs(m, a0)?,
                };
                Ok((SymVal::Int(v), m.or(&fault, &overflow)?))
            }
            Expr::Call { function, args } => {
                let mut ex = Exec {
                    env: env.clone(),
                    fault: m.ff(),
                };
                let v = ex.call(self, *function, args, &m.tt(), frame, d)?;
                Ok((
                    v.unwrap_or_else(|| SymVal::Int(SymInt::constant(m, 0))),
                    ex.fault,
                ))
            }
        }
    }
}

/// `a op b` for a comparison operator.
pub(crate) fn compare(m: &Manager, op: BinOp, a: &SymInt, b: &SymInt) -> Result<Bdd, EncodeError> {
    Ok(match op {
        BinOp::Lt => bits::lt(m, a, b)?,
        BinOp::Gt => bits::lt(m, b, a)?,
        BinOp::Le => m.not(&bits::lt(m, b, a)?)?,
        BinOp::Ge => m.not(&bits::lt(m, a, b)?)?,
        BinOp::Eq => bits::eq(m, a, b)?,
        _ => m.not(&bits::eq(m, a, b)?)?,
    })
}

/// The multiplexer `c₁ ? v₁ : c₂ ? v₂ : …` over constants, bit by bit; the
/// conditions must be disjoint.
fn mux_const(m: &Manager, cases: &[(Bdd, i64)]) -> Result<SymInt, EncodeError> {
    if cases.is_empty() {
        return Ok(SymInt::constant(m, 0));
    }
    let lo = cases.iter().map(|c| c.1).min().unwrap_or(0);
    let hi = cases.iter().map(|c| c.1).max().unwrap_or(0);
    if lo == hi {
        return Ok(SymInt::constant(m, lo));
    }
    let iv = Interval::new(lo, hi);
    let w = bits::width_for(iv);
    let mut out = Vec::with_capacity(w);
    for i in 0..w {
        let mut b = m.ff();
        for (c, v) in cases {
            if (v >> i.min(63)) & 1 == 1 {
                b = m.or(&b, c)?;
            }
        }
        out.push(b);
    }
    Ok(SymInt { bits: out, iv })
}

impl Exec {
    /// A fresh executor: nothing written, no fault.
    pub(crate) fn new(m: &Manager) -> Exec {
        Exec {
            env: Env::default(),
            fault: m.ff(),
        }
    }

    fn add_fault(&mut self, m: &Manager, guard: &Bdd, f: &Bdd) -> Result<(), EncodeError> {
        if f.is_false() || guard.is_false() {
            return Ok(());
        }
        self.fault = m.or(&self.fault, &m.and(guard, f)?)?;
        Ok(())
    }

    /// Runs `stmts` under `guard` with the locals of `frame`.
    pub(crate) fn run(
        &mut self,
        ev: &Evaluator<'_>,
        stmts: &[Stmt],
        guard: &Bdd,
        frame: &mut Frame,
    ) -> Result<(), EncodeError> {
        let m = ev.m();
        let mut ret = Ret {
            returned: m.ff(),
            value: None,
        };
        self.block(ev, stmts, guard, frame, &mut ret, 0)
    }

    fn call(
        &mut self,
        ev: &Evaluator<'_>,
        function: FunctionId,
        args: &[Expr],
        guard: &Bdd,
        frame: &Frame,
        depth: usize,
    ) -> Result<Option<SymVal>, EncodeError> {
        let m = ev.m();
        let f = ev.net.function(function);
        let mut callee: Frame = vec![None; f.frame.max(args.len())];
        for (i, a) in args.iter().enumerate() {
            let (v, fa) = ev.eval_depth(a, &self.env, frame, depth)?;
            self.add_fault(m, guard, &fa)?;
            let v = match f.params.get(i).map(|p| p.1) {
                Some(Type::Bool) => SymVal::Bool(v.to_bool(m)?),
                _ => v,
            };
            callee[i] = Some(v);
        }
        let mut ret = Ret {
            returned: m.ff(),
            value: None,
        };
        self.block(ev, &f.body, guard, &mut callee, &mut ret, depth + 1)?;
        if f.returns.is_some() {
            // Ending without `return` is a fault.
            let missing = m.not(&ret.returned)?;
            self.add_fault(m, guard, &missing)?;
        }
        Ok(ret.value)
    }

    fn block(
        &mut self,
        ev: &Evaluator<'_>,
        stmts: &[Stmt],
        guard: &Bdd,
        frame: &mut Frame,
        ret: &mut Ret,
        depth: usize,
    ) -> Result<(), EncodeError> {
        let m = ev.m();
        if depth > 200 {
            return Err(depth_error());
        }
        for s in stmts {
            let g = m.diff(guard, &ret.returned)?;
            if g.is_false() {
                return Ok(());
            }
            match s {
                Stmt::Assign { target, value } => {
                    self.assign(ev, target, value, &g, frame, depth)?;
                }
                Stmt::Reset { clock, value } => {
                    let (v, fv) = ev.eval_int(value, &self.env, frame, depth)?;
                    self.add_fault(m, &g, &fv)?;
                    let negative = bits::lt(m, &v, &SymInt::constant(m, 0))?;
                    self.add_fault(m, &g, &negative)?;
                    let cap = ev.enc.layout.caps[clock.index()];
                    let capped = bits::min(m, &v, &SymInt::constant(m, cap))?;
                    let slot = ev.enc.layout.clock_slot[clock.index()];
                    self.write(ev, slot, &g, capped)?;
                }
                Stmt::CopyClock {
                    clock,
                    source,
                    offset,
                } => {
                    let (d, fd) = ev.eval_int(offset, &self.env, frame, depth)?;
                    self.add_fault(m, &g, &fd)?;
                    let negative = bits::lt(m, &d, &SymInt::constant(m, 0))?;
                    self.add_fault(m, &g, &negative)?;
                    let from =
                        ev.slot_value(&self.env, ev.enc.layout.clock_slot[source.index()])?;
                    // Both operands are non-negative: an overflowing sum
                    // saturates, as in the semantics, and is capped anyway.
                    let (sum, overflow) = bits::add(m, &from, &d)?;
                    let cap = SymInt::constant(m, ev.enc.layout.caps[clock.index()]);
                    let capped = bits::min(m, &sum, &cap)?;
                    let capped = bits::ite(m, &overflow, &cap, &capped)?;
                    let slot = ev.enc.layout.clock_slot[clock.index()];
                    self.write(ev, slot, &g, capped)?;
                }
                Stmt::If {
                    cond,
                    then,
                    otherwise,
                } => {
                    let (c, fc) = ev.eval_b(cond, &self.env, frame, depth)?;
                    self.add_fault(m, &g, &fc)?;
                    let gt = m.and(&g, &c)?;
                    let ge = m.diff(&g, &c)?;
                    self.block(ev, then, &gt, frame, ret, depth + 1)?;
                    self.block(ev, otherwise, &ge, frame, ret, depth + 1)?;
                }
                Stmt::For {
                    local,
                    lo,
                    hi,
                    body,
                } => {
                    for i in *lo..=*hi {
                        if let Some(slot) = frame.get_mut(local.index()) {
                            *slot = Some(SymVal::Int(SymInt::constant(m, i)));
                        }
                        let gi = m.diff(guard, &ret.returned)?;
                        self.block(ev, body, &gi, frame, ret, depth + 1)?;
                    }
                }
                Stmt::While {
                    cond,
                    body,
                    do_while,
                } => self.while_loop(ev, cond, body, *do_while, &g, frame, ret, depth)?,
                Stmt::Call { function, args } => {
                    self.call(ev, *function, args, &g, frame, depth + 1)?;
                }
                Stmt::Return(e) => {
                    if let Some(e) = e {
                        let (v, fv) = ev.eval_depth(e, &self.env, frame, depth)?;
                        self.add_fault(m, &g, &fv)?;
                        ret.value = Some(match ret.value.take() {
                            None => v,
                            Some(old) => merge(m, &g, &v, &old)?,
                        });
                    }
                    ret.returned = m.or(&ret.returned, &g)?;
                }
            }
        }
        Ok(())
    }

    /// A `while` loop under `guard`, unrolled while some state is still in
    /// it: iteration `k` runs the body under the states that have neither
    /// left the loop, nor returned, nor faulted. The states about to start
    /// iteration [`MAX_LOOP_ITERATIONS`]` + 1` fault. An iteration that
    /// changes nothing (same values, same returned and faulting states)
    /// would repeat forever, so its states fault at once: the bound is
    /// reached only by loops that keep changing their state.
    #[allow(clippy::too_many_arguments)]
    fn while_loop(
        &mut self,
        ev: &Evaluator<'_>,
        cond: &Expr,
        body: &[Stmt],
        do_while: bool,
        guard: &Bdd,
        frame: &mut Frame,
        ret: &mut Ret,
        depth: usize,
    ) -> Result<(), EncodeError> {
        let m = ev.m();
        let mut done = 0u32;
        if do_while {
            self.block(ev, body, guard, frame, ret, depth + 1)?;
            done = 1;
        }
        let mut looping = guard.clone();
        loop {
            looping = m.diff(&m.diff(&looping, &ret.returned)?, &self.fault)?;
            if looping.is_false() {
                return Ok(());
            }
            let (c, fc) = ev.eval_b(cond, &self.env, frame, depth)?;
            self.add_fault(m, &looping, &fc)?;
            looping = m.diff(&m.and(&looping, &c)?, &fc)?;
            if looping.is_false() {
                return Ok(());
            }
            if done >= MAX_LOOP_ITERATIONS {
                return self.add_fault(m, &looping, &m.tt());
            }
            let before = (self.env.clone(), frame.clone(), ret.returned.clone());
            let fault_before = self.fault.clone();
            self.block(ev, body, &looping, frame, ret, depth + 1)?;
            done += 1;
            let unchanged = self.fault == fault_before
                && ret.returned == before.2
                && same_env(&self.env, &before.0)
                && same_frame(frame, &before.1);
            if unchanged {
                return self.add_fault(m, &looping, &m.tt());
            }
        }
    }

    fn write(
        &mut self,
        ev: &Evaluator<'_>,
        slot: SlotId,
        guard: &Bdd,
        value: SymInt,
    ) -> Result<(), EncodeError> {
        let m = ev.m();
        let new = if guard.is_true() {
            value
        } else {
            let old = ev.slot_value(&self.env, slot)?;
            bits::ite(m, guard, &value, &old)?
        };
        self.env.written.insert(slot, new);
        Ok(())
    }

    fn assign(
        &mut self,
        ev: &Evaluator<'_>,
        target: &LValue,
        value: &Expr,
        g: &Bdd,
        frame: &mut Frame,
        depth: usize,
    ) -> Result<(), EncodeError> {
        let m = ev.m();
        match target {
            LValue::Local(l) => {
                let (v, fv) = ev.eval_depth(value, &self.env, frame, depth)?;
                self.add_fault(m, g, &fv)?;
                if let Some(slot) = frame.get_mut(l.index()) {
                    *slot = Some(match slot.take() {
                        Some(old) if !g.is_true() => merge(m, g, &v, &old)?,
                        _ => v,
                    });
                }
            }
            LValue::Var(var) => {
                let (v, fv) = ev.eval_depth(value, &self.env, frame, depth)?;
                self.add_fault(m, g, &fv)?;
                let v = v.to_int(m);
                let x = ev.net.var(*var);
                let out = m.not(&bits::in_range(m, &v, x.lo, x.hi)?)?;
                self.add_fault(m, g, &out)?;
                self.write(ev, ev.enc.layout.var_slot[var.index()], g, v)?;
            }
            LValue::Elem { array, index } => {
                let (idx, fi) = ev.eval_int(index, &self.env, frame, depth)?;
                self.add_fault(m, g, &fi)?;
                let (v, fv) = ev.eval_depth(value, &self.env, frame, depth)?;
                self.add_fault(m, g, &fv)?;
                let v = v.to_int(m);
                let a = ev.net.array(*array);
                let mut any = m.ff();
                for i in 0..a.len as i64 {
                    let c = bits::eq_const(m, &idx, i)?;
                    if c.is_false() {
                        continue;
                    }
                    let Some(var) = a.element(i) else { continue };
                    any = m.or(&any, &c)?;
                    let gi = m.and(g, &c)?;
                    let x = ev.net.var(var);
                    let out = m.not(&bits::in_range(m, &v, x.lo, x.hi)?)?;
                    self.add_fault(m, &gi, &out)?;
                    self.write(ev, ev.enc.layout.var_slot[var.index()], &gi, v.clone())?;
                }
                let oob = m.not(&any)?;
                self.add_fault(m, g, &oob)?;
            }
        }
        Ok(())
    }
}

/// Whether two symbolic integers are the same bits (so the same function).
fn same_int(a: &SymInt, b: &SymInt) -> bool {
    a.bits == b.bits
}

fn same_env(a: &Env, b: &Env) -> bool {
    a.written.len() == b.written.len()
        && a.written
            .iter()
            .all(|(k, v)| b.written.get(k).is_some_and(|w| same_int(v, w)))
}

fn same_frame(a: &Frame, b: &Frame) -> bool {
    a.len() == b.len()
        && a.iter().zip(b).all(|(x, y)| match (x, y) {
            (None, None) => true,
            (Some(SymVal::Bool(p)), Some(SymVal::Bool(q))) => p == q,
            (Some(SymVal::Int(p)), Some(SymVal::Int(q))) => same_int(p, q),
            _ => false,
        })
}

fn merge(m: &Manager, g: &Bdd, new: &SymVal, old: &SymVal) -> Result<SymVal, EncodeError> {
    Ok(match (new, old) {
        (SymVal::Bool(a), SymVal::Bool(b)) => SymVal::Bool(m.ite(g, a, b)?),
        _ => SymVal::Int(bits::ite(m, g, &new.to_int(m), &old.to_int(m))?),
    })
}
