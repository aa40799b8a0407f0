//! The formula generator: random nested CTL over the names of a network.

use super::gen_net::{Gen, QUERY_CLOCK_CONSTANT};
use super::{DeclDesc, NetDesc};
use crate::syntax::ast::{BinOp, Expr, Path, ProcRef, Query, UnOp};
use rand::rngs::StdRng;

/// What a query may mention: every name as a query spells it.
#[derive(Clone, Debug, Default)]
struct Vocab {
    /// `P(1).L0`, `A.L2`.
    locations: Vec<Path>,
    /// Integer variables (qualified for locals) and array elements, with ranges.
    ints: Vec<(Expr, i64, i64)>,
    bools: Vec<Expr>,
    clocks: Vec<Expr>,
    tables: Vec<(String, i64)>,
}

fn vocab(net: &NetDesc) -> Vocab {
    let mut v = Vocab::default();
    let add = |v: &mut Vocab, process: Option<&ProcRef>, d: &DeclDesc| {
        let path = |n: &str| {
            Expr::Name(Path {
                process: process.cloned(),
                name: n.into(),
            })
        };
        match d {
            DeclDesc::Int { name, lo, hi, .. } | DeclDesc::Param { name, lo, hi } => {
                v.ints.push((path(name), *lo, *hi))
            }
            DeclDesc::Bool { name, .. } => v.bools.push(path(name)),
            DeclDesc::IntArray { name, lo, hi, init } => {
                for i in 0..init.len() {
                    v.ints
                        .push((path(name).index(Expr::Int(i as i64)), *lo, *hi));
                }
            }
            DeclDesc::Clock { name } => v.clocks.push(path(name)),
            DeclDesc::Table { name, values } if process.is_none() => {
                v.tables.push((name.clone(), values.len() as i64))
            }
            _ => {}
        }
    };
    for d in &net.decls {
        add(&mut v, None, d);
    }
    for inst in &net.system {
        let Some(t) = net.templates.iter().find(|t| t.name == inst.template) else {
            continue;
        };
        let proc = ProcRef {
            name: inst.template.clone(),
            args: inst.args.iter().copied().map(Expr::Int).collect(),
        };
        for l in &t.locations {
            v.locations.push(Path {
                process: Some(proc.clone()),
                name: l.name.clone(),
            });
        }
        for d in &t.decls {
            add(&mut v, Some(&proc), d);
        }
    }
    v
}

const CMP: [BinOp; 6] = [
    BinOp::Lt,
    BinOp::Le,
    BinOp::Eq,
    BinOp::Ne,
    BinOp::Ge,
    BinOp::Gt,
];

impl Gen<'_> {
    /// An integer term of a query: a variable, a sum, a table entry.
    fn query_int(&mut self, v: &Vocab) -> (Expr, i64, i64) {
        let (e, lo, hi) = self.pick(&v.ints);
        match self.weighted(&[6, 2, if v.tables.is_empty() { 0 } else { 1 }]) {
            0 => (e, lo, hi),
            1 => {
                let (f, lo2, hi2) = self.pick(&v.ints);
                (
                    e.binary(BinOp::Add, f),
                    lo.saturating_add(lo2),
                    hi.saturating_add(hi2),
                )
            }
            _ => {
                // Always in bounds: a query atom must not fault.
                let (t, len) = self.pick(&v.tables);
                let index = Expr::Call("abs".into(), vec![e]).binary(BinOp::Rem, Expr::Int(len));
                (Expr::name(t).index(index), 0, 3)
            }
        }
    }

    /// A propositional atom (never `deadlock`, which is not an expression).
    fn query_atom(&mut self, v: &Vocab, depth: u32) -> Expr {
        let w = [
            if v.locations.is_empty() { 0 } else { 6 },
            if v.ints.is_empty() { 0 } else { 5 },
            if v.clocks.is_empty() { 0 } else { 3 },
            if v.bools.is_empty() { 0 } else { 2 },
            1,
            if depth > 0 { 2 } else { 0 },
        ];
        match self.weighted(&w) {
            0 => Expr::Name(self.pick(&v.locations)),
            1 => {
                let (e, lo, hi) = self.query_int(v);
                let c = self.int(lo.saturating_sub(1), hi.saturating_add(1));
                e.binary(self.pick(&CMP[..]), Expr::Int(c))
            }
            2 => {
                let clock = self.pick(&v.clocks);
                let c = self.int(0, QUERY_CLOCK_CONSTANT);
                clock.binary(self.pick(&CMP[..]), Expr::Int(c))
            }
            3 => {
                let b = self.pick(&v.bools);
                if self.chance(0.3) {
                    Expr::Unary(UnOp::Not, Box::new(b))
                } else {
                    b
                }
            }
            4 => Expr::Bool(self.chance(0.5)),
            _ => {
                let op = self.pick(&[BinOp::And, BinOp::Or, BinOp::Imply]);
                let a = self.query_atom(v, depth - 1);
                let b = self.query_atom(v, depth - 1);
                a.binary(op, b)
            }
        }
    }

    fn query(&mut self, v: &Vocab, depth: u32) -> Query {
        if depth == 0 || self.chance(0.15) {
            return if self.chance(0.06) {
                Query::Deadlock
            } else {
                Query::Atom(self.query_atom(v, 1))
            };
        }
        let d = depth - 1;
        let sub = |g: &mut Self| Box::new(g.query(v, d));
        match self.int(0, 13) {
            0 => Query::Not(sub(self)),
            1 => Query::And(sub(self), sub(self)),
            2 => Query::Or(sub(self), sub(self)),
            3 => Query::Imply(sub(self), sub(self)),
            4 => Query::Ex(sub(self)),
            5 => Query::Ax(sub(self)),
            6 => Query::Ef(sub(self)),
            7 => Query::Af(sub(self)),
            8 => Query::Eg(sub(self)),
            9 => Query::Ag(sub(self)),
            10 => Query::Eu(sub(self), sub(self)),
            11 => Query::Au(sub(self), sub(self)),
            _ => Query::LeadsTo(sub(self), sub(self)),
        }
    }
}

/// A random query over the names of `net`, with CTL operators nested at
/// most `depth` deep. Atoms test locations (`P(1).L0`), compare variables
/// and table entries with constants, constrain clocks, or are `deadlock`,
/// `true` or `false`; every operator of the query language occurs.
pub fn gen_query(rng: &mut StdRng, net: &NetDesc, depth: u32) -> Query {
    let v = vocab(net);
    let mut g = Gen {
        rng,
        risky: false,
        beyond_uppaal: false,
        loops: false,
        bitwise: false,
        edges: false,
    };
    g.query(&v, depth)
}
