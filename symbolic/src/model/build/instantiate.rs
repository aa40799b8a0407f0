//! Instantiation: the stored declarations resolved into the network's
//! constants, variables, clocks, channels and functions, and each template
//! instance into a process, its locations and edges resolved.

use super::{
    parsed_expr, parsed_stmts, Decl, Decls, EdgeSpec, ExprSource, FunctionSpec, SyncSource,
    TemplateBuilder,
};
use crate::model::error::ModelError;
use crate::model::limits::{MAX_ARRAY_LEN, MAX_DECLARED};
use crate::model::resolve::{Context, Entity, Resolver, Scope};
use crate::model::{
    Array, ArrayId, Channel, ChannelArray, ChannelArrayId, ChannelId, ChannelRef, Clock, ClockId,
    Constant, Direction, Edge, Expr, Function, FunctionId, Location, LocationId, Network,
    Parameter, Process, ProcessId, Select, Sync, Table, TableId, Type, Var, VarId,
};
use crate::syntax::{self, ast};

pub(super) fn global_constant(
    net: &Network,
    at: &str,
    src: &ExprSource,
) -> Result<i64, ModelError> {
    scoped_constant(net, &net.global_scope, None, at, src)
}

/// Resolves a constant expression: `scope` is the one being declared into
/// (the globals when `pid` is `None`, else that process's locals).
fn scoped_constant(
    net: &Network,
    scope: &Scope,
    pid: Option<ProcessId>,
    at: &str,
    src: &ExprSource,
) -> Result<i64, ModelError> {
    let e = parsed_expr(src, at)?;
    resolver(net, scope, pid, at, Context::Pure).constant(&e)
}

/// A resolver for a declaration in `scope` (global when `pid` is `None`).
fn resolver<'a>(
    net: &'a Network,
    scope: &'a Scope,
    pid: Option<ProcessId>,
    at: &str,
    context: Context,
) -> Resolver<'a> {
    match pid {
        None => Resolver::new(net, scope, None, at.to_string(), context),
        Some(p) => Resolver::new(
            net,
            &net.global_scope,
            Some((p, scope)),
            at.to_string(),
            context,
        ),
    }
}

fn qualified(prefix: &str, name: &str) -> String {
    if prefix.is_empty() {
        name.to_string()
    } else {
        format!("{prefix}.{name}")
    }
}

/// Declares `decls` into `scope`; `pid` is the owning process for locals.
pub(super) fn declare(
    net: &mut Network,
    scope: &mut Scope,
    pid: Option<ProcessId>,
    prefix: &str,
    decls: &Decls,
) -> Result<(), ModelError> {
    let owner_desc = if prefix.is_empty() {
        "global declaration".to_string()
    } else {
        format!("process {prefix}, declaration")
    };
    for d in &decls.0 {
        if let Decl::Function(f) = d {
            let at = format!("{owner_desc} of function `{}`", f.name);
            scope.declare(&at, &f.name, Entity::LaterFunction)?;
        }
    }
    for d in &decls.0 {
        match d {
            Decl::Const(name, value) => {
                let at = format!("{owner_desc} of constant `{name}`");
                let v = scoped_constant(net, scope, pid, &at, value)?;
                scope.declare(&at, name, Entity::Const(v))?;
                net.constants.push(Constant {
                    name: qualified(prefix, name),
                    value: v,
                });
            }
            Decl::Param(name, lo, hi) => {
                let at = format!("{owner_desc} of parameter `{name}`");
                let lo = scoped_constant(net, scope, pid, &at, lo)?;
                let hi = scoped_constant(net, scope, pid, &at, hi)?;
                if lo > hi {
                    return Err(ModelError::EmptyRange {
                        at,
                        name: name.clone(),
                        lo,
                        hi,
                    });
                }
                if lo == hi {
                    scope.declare(&at, name, Entity::Const(lo))?;
                    net.constants.push(Constant {
                        name: qualified(prefix, name),
                        value: lo,
                    });
                    continue;
                }
                let var = VarId(net.vars.len() as u32);
                scope.declare(&at, name, Entity::NetParam(var))?;
                net.vars.push(Var {
                    name: qualified(prefix, name),
                    ty: Type::Int,
                    lo,
                    hi,
                    init: lo,
                    owner: pid,
                    array: None,
                });
                net.parameters.push(Parameter {
                    name: qualified(prefix, name),
                    var,
                    lo,
                    hi,
                });
            }
            Decl::Table(name, values) => {
                let at = format!("{owner_desc} of table `{name}`");
                scope.declare(&at, name, Entity::Table(TableId(net.tables.len() as u32)))?;
                net.tables.push(Table {
                    name: qualified(prefix, name),
                    values: values.clone(),
                });
            }
            Decl::Var(v) => {
                let at = format!("{owner_desc} of variable `{}`", v.name);
                let lo = scoped_constant(net, scope, pid, &at, &v.lo)?;
                let hi = scoped_constant(net, scope, pid, &at, &v.hi)?;
                if lo > hi {
                    return Err(ModelError::EmptyRange {
                        at,
                        name: v.name.clone(),
                        lo,
                        hi,
                    });
                }
                let len = match &v.len {
                    None => None,
                    Some(l) => {
                        let n = scoped_constant(net, scope, pid, &at, l)?;
                        Some(array_length(&at, &v.name, n)?)
                    }
                };
                let count = len.unwrap_or(1) as usize;
                room(net.vars.len(), count, &at, "variables")?;
                let mut inits = Vec::new();
                for i in &v.init {
                    let value = scoped_constant(net, scope, pid, &at, i)?;
                    inits.push(value);
                }
                let inits: Vec<i64> = match inits.len() {
                    0 => vec![lo.max(0).min(hi); count],
                    1 => vec![inits[0]; count],
                    n if n == count => inits,
                    n => {
                        return Err(ModelError::WrongArity {
                            at,
                            name: v.name.clone(),
                            expected: count,
                            found: n,
                        });
                    }
                };
                let qname = qualified(prefix, &v.name);
                let first = VarId(net.vars.len() as u32);
                let array = len.map(|len| {
                    let id = ArrayId(net.arrays.len() as u32);
                    net.arrays.push(Array {
                        name: qname.clone(),
                        first,
                        len,
                        owner: pid,
                    });
                    id
                });
                for (k, init) in inits.into_iter().enumerate() {
                    let name = if array.is_some() {
                        format!("{qname}[{k}]")
                    } else {
                        qname.clone()
                    };
                    if !(lo..=hi).contains(&init) {
                        return Err(ModelError::InitOutOfRange {
                            at,
                            name,
                            value: init,
                            lo,
                            hi,
                        });
                    }
                    net.vars.push(Var {
                        name,
                        ty: v.ty,
                        lo,
                        hi,
                        init,
                        owner: pid,
                        array,
                    });
                }
                let ent = match array {
                    Some(a) => Entity::Array(a),
                    None => Entity::Var(first),
                };
                scope.declare(&at, &v.name, ent)?;
            }
            Decl::Clock(name) => {
                let at = format!("{owner_desc} of clock `{name}`");
                room(net.clocks.len(), 1, &at, "clocks")?;
                scope.declare(&at, name, Entity::Clock(ClockId(net.clocks.len() as u32)))?;
                net.clocks.push(Clock {
                    name: qualified(prefix, name),
                    owner: pid,
                    max_constant: 0,
                });
            }
            Decl::Channel(name, kind, len) => {
                let at = format!("{owner_desc} of channel `{name}`");
                let qname = qualified(prefix, name);
                match len {
                    None => {
                        room(net.channels.len(), 1, &at, "channels")?;
                        scope.declare(
                            &at,
                            name,
                            Entity::Channel(ChannelId(net.channels.len() as u32)),
                        )?;
                        net.channels.push(Channel {
                            name: qname,
                            kind: *kind,
                            priority: 0,
                        });
                    }
                    Some(l) => {
                        let n = scoped_constant(net, scope, pid, &at, l)?;
                        let n = array_length(&at, name, n)?;
                        room(net.channels.len(), n as usize, &at, "channels")?;
                        let id = ChannelArrayId(net.channel_arrays.len() as u32);
                        scope.declare(&at, name, Entity::ChannelArray(id))?;
                        let first = ChannelId(net.channels.len() as u32);
                        for k in 0..n {
                            net.channels.push(Channel {
                                name: format!("{qname}[{k}]"),
                                kind: *kind,
                                priority: 0,
                            });
                        }
                        net.channel_arrays.push(ChannelArray {
                            name: qname,
                            first,
                            len: n,
                        });
                    }
                }
            }
            Decl::Function(f) => {
                let at = format!("{owner_desc} of function `{}`", f.name);
                let id = FunctionId(net.functions.len() as u32);
                let function = resolve_function(net, scope, pid, &at, prefix, f)?;
                net.functions.push(function);
                scope.declare(&at, &f.name, Entity::Function(id))?;
            }
        }
    }
    Ok(())
}

/// The length `n` of the array `name`, checked against
/// [`MAX_ARRAY_LEN`].
fn array_length(at: &str, name: &str, n: i64) -> Result<u32, ModelError> {
    if n < 1 {
        return Err(ModelError::BadLength {
            at: at.to_string(),
            name: name.to_string(),
            len: n,
        });
    }
    if n > MAX_ARRAY_LEN {
        return Err(ModelError::TooLarge {
            at: at.to_string(),
            what: format!("the array `{name}` has {n} elements"),
            limit: MAX_ARRAY_LEN as u64,
        });
    }
    // MAX_ARRAY_LEN fits in u32.
    Ok(n as u32)
}

/// An error unless `adding` more `what` (variables, clocks, channels) fit
/// beside the `declared` ones within [`MAX_DECLARED`].
fn room(declared: usize, adding: usize, at: &str, what: &str) -> Result<(), ModelError> {
    if declared.saturating_add(adding) > MAX_DECLARED {
        return Err(ModelError::TooLarge {
            at: at.to_string(),
            what: format!(
                "the network would have {} {what}",
                declared.saturating_add(adding)
            ),
            limit: MAX_DECLARED as u64,
        });
    }
    Ok(())
}

fn resolve_function(
    net: &Network,
    scope: &Scope,
    pid: Option<ProcessId>,
    at: &str,
    prefix: &str,
    f: &FunctionSpec,
) -> Result<Function, ModelError> {
    let body = parsed_stmts(&f.body, at)?;
    let mut r = resolver(net, scope, pid, at, Context::Function(f.returns));
    for (i, (name, ty)) in f.params.iter().enumerate() {
        if f.params[..i].iter().any(|(n, _)| n == name) {
            return Err(ModelError::DuplicateName {
                at: at.to_string(),
                name: name.clone(),
            });
        }
        r.bind_local(name, *ty);
    }
    let body = r.stmts(&body)?;
    Ok(Function {
        name: qualified(prefix, &f.name),
        params: f.params.clone(),
        returns: f.returns,
        frame: r.slots.len(),
        body,
        writes_state: r.writes_state,
    })
}

/// The process with its locations only, so that names resolve before edges do.
pub(super) fn skeleton(
    t: &TemplateBuilder,
    name: &str,
    args: &[i64],
) -> Result<Process, ModelError> {
    let mut locations = Vec::new();
    let mut initial: Option<(usize, &str)> = None;
    let mut names = std::collections::HashSet::new();
    for (i, l) in t.locations.iter().enumerate() {
        if !names.insert(l.name.as_str()) {
            return Err(ModelError::DuplicateName {
                at: format!("template {}, locations", t.name),
                name: l.name.clone(),
            });
        }
        if l.initial {
            if let Some((_, first)) = initial {
                return Err(ModelError::TwoInitialLocations {
                    template: t.name.clone(),
                    first: first.to_string(),
                    second: l.name.clone(),
                });
            }
            initial = Some((i, &l.name));
        }
        locations.push(Location {
            name: l.name.clone(),
            kind: l.kind,
            invariant: None,
            stopped: Vec::new(),
        });
    }
    let Some((init, _)) = initial else {
        return Err(ModelError::NoInitialLocation {
            template: t.name.clone(),
        });
    };
    let initial = (0..t.locations.len())
        .filter(|&i| i == init || t.locations[i].also_initial)
        .map(|i| LocationId(i as u32))
        .collect();
    Ok(Process {
        name: name.to_string(),
        template: t.name.clone(),
        args: args.to_vec(),
        locations,
        initial,
        edges: Vec::new(),
        priority: 0,
    })
}

pub(super) fn instantiate(
    net: &mut Network,
    pid: ProcessId,
    t: &TemplateBuilder,
    args: &[i64],
) -> Result<(), ModelError> {
    let pname = net.process(pid).name.clone();
    let mut scope = Scope::default();
    for ((name, _, _), v) in t.params.iter().zip(args) {
        scope.declare(
            &format!("template {}, parameters", t.name),
            name,
            Entity::Param(*v),
        )?;
    }
    declare(net, &mut scope, Some(pid), &pname, &t.decls)?;
    net.scopes[pid.index()] = scope.clone();

    let mut invariants = Vec::new();
    for l in &t.locations {
        let at = format!("process {pname}, invariant of location `{}`", l.name);
        invariants.push(match &l.invariant {
            None => None,
            Some(src) => {
                let e = parsed_expr(src, &at)?;
                let inv = resolver(net, &scope, Some(pid), &at, Context::Pure).boolean(&e)?;
                (!inv.is_true()).then_some(inv)
            }
        });
    }
    let mut stopped = Vec::new();
    for l in &t.locations {
        let at = format!("process {pname}, invariant of location `{}`", l.name);
        let r = resolver(net, &scope, Some(pid), &at, Context::Pure);
        let mut clocks = Vec::new();
        for name in &l.stopped {
            let Some(c) = r.clock_of(&ast::Expr::name(name)) else {
                return Err(ModelError::UnknownName {
                    at,
                    kind: "clock",
                    name: name.clone(),
                });
            };
            if !clocks.contains(&c) {
                clocks.push(c);
            }
        }
        stopped.push(clocks);
    }
    let mut edges = Vec::new();
    for (k, e) in t.edges.iter().enumerate() {
        let at = format!("process {pname}, edge {k} ({} -> {})", e.source, e.target);
        edges.push(resolve_edge(net, pid, &scope, &at, e)?);
    }
    let p = &mut net.processes[pid.index()];
    for ((l, inv), stops) in p.locations.iter_mut().zip(invariants).zip(stopped) {
        l.invariant = inv;
        l.stopped = stops;
    }
    p.edges = edges;
    Ok(())
}

fn resolve_edge(
    net: &Network,
    pid: ProcessId,
    scope: &Scope,
    at: &str,
    e: &EdgeSpec,
) -> Result<Edge, ModelError> {
    let p = net.process(pid);
    let find = |name: &str| {
        p.location_named(name)
            .ok_or_else(|| ModelError::UnknownName {
                at: at.to_string(),
                kind: "location",
                name: name.into(),
            })
    };
    let (source, target) = (find(&e.source)?, find(&e.target)?);
    let mut r = resolver(
        net,
        scope,
        Some(pid),
        &format!("{at}, select"),
        Context::Pure,
    );
    let mut selects = Vec::new();
    for (name, lo, hi) in &e.selects {
        let lo = r.constant(&parsed_expr(lo, at)?)?;
        let hi = r.constant(&parsed_expr(hi, at)?)?;
        if lo > hi {
            return Err(ModelError::EmptyRange {
                at: r.at.clone(),
                name: name.clone(),
                lo,
                hi,
            });
        }
        let local = r.bind_local(name, Type::Int);
        selects.push(Select {
            name: name.clone(),
            local,
            lo,
            hi,
        });
    }
    r.at = format!("{at}, guard");
    let guard = match &e.guard {
        None => Expr::TRUE,
        Some(g) => r.boolean(&parsed_expr(g, &r.at)?)?,
    };
    r.at = format!("{at}, sync");
    let sync = match &e.sync {
        None => None,
        Some(s) => Some(resolve_sync(&mut r, s)?),
    };
    r.at = format!("{at}, update");
    r.context = Context::Update;
    let mut update = Vec::new();
    for u in &e.update {
        let stmts = parsed_stmts(u, &r.at)?;
        update.extend(r.stmts(&stmts)?);
    }
    Ok(Edge {
        source,
        target,
        selects,
        guard,
        sync,
        update,
        frame: r.slots.len(),
    })
}

fn resolve_sync(r: &mut Resolver<'_>, s: &SyncSource) -> Result<Sync, ModelError> {
    let (channel, direction) = match s {
        SyncSource::Ast(e, d) => (e.clone(), *d),
        SyncSource::Text(t) => {
            let t = t.trim();
            let direction = match t.chars().last() {
                Some('!') => Direction::Send,
                Some('?') => Direction::Receive,
                _ => {
                    return Err(ModelError::NotAChannel {
                        at: r.at.clone(),
                        name: format!("{t} (expected `c!` or `c?`)"),
                    });
                }
            };
            let body = &t[..t.len() - 1];
            let e = syntax::parse_expr(body).map_err(|error| ModelError::Syntax {
                at: r.at.clone(),
                error,
            })?;
            (e, direction)
        }
    };
    let not_channel = |r: &Resolver<'_>, e: &ast::Expr| ModelError::NotAChannel {
        at: r.at.clone(),
        name: e.to_string(),
    };
    let lookup = |r: &Resolver<'_>, name: &ast::Path| r.entity(&name.name);
    let channel = match &channel {
        ast::Expr::Name(path) => match lookup(r, path) {
            Some(Entity::Channel(c)) => ChannelRef::Fixed(c),
            None => {
                return Err(ModelError::UnknownName {
                    at: r.at.clone(),
                    kind: "channel",
                    name: path.to_string(),
                })
            }
            _ => return Err(not_channel(r, &channel)),
        },
        ast::Expr::Index(base, index) => {
            let ast::Expr::Name(path) = &**base else {
                return Err(not_channel(r, &channel));
            };
            let Some(Entity::ChannelArray(a)) = lookup(r, path) else {
                return Err(not_channel(r, &channel));
            };
            let arr = r.net.channel_array(a).clone();
            match r.integer(index)? {
                Expr::Const(i) if (0..arr.len as i64).contains(&i) => {
                    ChannelRef::Fixed(ChannelId(arr.first.0 + i as u32))
                }
                Expr::Const(i) => {
                    return Err(ModelError::ConstantEvaluation {
                        at: r.at.clone(),
                        expr: channel.to_string(),
                        reason: format!("index {i} is out of bounds 0..{}", arr.len),
                    })
                }
                index => ChannelRef::Indexed { array: a, index },
            }
        }
        _ => return Err(not_channel(r, &channel)),
    };
    Ok(Sync { channel, direction })
}
