//! Lowering a [`NetDesc`] through the public builder, syntax trees and all.

use super::print::{expr_text, stmts_text};
use super::{DeclDesc, NetDesc};
use crate::model::{Direction, FunctionSpec, ModelError, Network, NetworkBuilder, TemplateBuilder};

/// How expressions reach the builder: as syntax trees, or as the text the
/// printer makes of them (which must mean the same).
#[derive(Clone, Copy, PartialEq, Eq)]
enum Form {
    Ast,
    Text,
}

/// Calls `$body` with `$x` bound to `$e` in the chosen form: a syntax
/// tree, or its text.
macro_rules! in_form {
    ($form:expr, $e:expr, $print:path, |$x:ident| $body:expr) => {
        match $form {
            Form::Ast => {
                let $x = $e.to_owned();
                $body
            }
            Form::Text => {
                let $x = $print($e);
                $body
            }
        }
    };
}

/// Declarations both builders accept.
trait Declare {
    fn declare(&mut self, d: &DeclDesc, form: Form);
}

macro_rules! impl_declare {
    ($t:ty) => {
        impl Declare for $t {
            fn declare(&mut self, d: &DeclDesc, form: Form) {
                match d {
                    DeclDesc::Const { name, value } => {
                        self.constant(name, *value);
                    }
                    // Network-level only: lowered by `NetDesc::load`.
                    DeclDesc::Param { .. } => {}
                    DeclDesc::Int { name, lo, hi, init } => {
                        self.int(name, *lo, *hi, *init);
                    }
                    DeclDesc::Bool { name, init } => {
                        self.boolean(name, *init);
                    }
                    DeclDesc::IntArray { name, lo, hi, init } => {
                        self.int_array(name, *lo, *hi, init.len() as i64, init.iter().copied());
                    }
                    DeclDesc::Clock { name } => {
                        self.clock(name);
                    }
                    DeclDesc::Table { name, values } => {
                        self.table(name, values.clone());
                    }
                    DeclDesc::Channel { name, kind } => {
                        self.channel(name, *kind);
                    }
                    DeclDesc::ChannelArray { name, kind, len } => {
                        self.channel_array(name, *kind, *len as i64);
                    }
                    DeclDesc::Function {
                        name,
                        params,
                        returns,
                        body,
                    } => {
                        let mut f = FunctionSpec::new(name);
                        for (p, t) in params {
                            f = f.param(p, *t);
                        }
                        if let Some(t) = returns {
                            f = f.returns(*t);
                        }
                        in_form!(form, &body[..], stmts_text, |b| self.function(f.body(b)));
                    }
                }
            }
        }
    };
}

impl_declare!(NetworkBuilder);
impl_declare!(TemplateBuilder);

impl NetDesc {
    /// The builder loaded with this description (not yet built), every
    /// expression and statement given as a syntax tree.
    pub fn builder(&self) -> NetworkBuilder {
        self.load(Form::Ast)
    }

    /// The builder loaded with this description as its `Display` (the Rust
    /// code of a regression test) loads it: every expression and statement
    /// given as text, parsed when the network is built.
    pub fn text_builder(&self) -> NetworkBuilder {
        self.load(Form::Text)
    }

    fn load(&self, form: Form) -> NetworkBuilder {
        let mut b = NetworkBuilder::new();
        for d in &self.decls {
            match d {
                DeclDesc::Param { name, lo, hi } => {
                    b.parameter(name, *lo, *hi);
                }
                _ => b.declare(d, form),
            }
        }
        for t in &self.templates {
            let tb = b.template(&t.name);
            for (p, lo, hi) in &t.params {
                tb.param(p, *lo, *hi);
            }
            for d in &t.decls {
                tb.declare(d, form);
            }
            for (i, l) in t.locations.iter().enumerate() {
                let spec = tb.location(&l.name);
                spec.kind(l.kind);
                if i == 0 {
                    spec.initial();
                } else if l.also_initial {
                    spec.also_initial();
                }
                if let Some(inv) = &l.invariant {
                    in_form!(form, inv, expr_text, |e| spec.invariant(e));
                }
                for c in &l.stopped {
                    spec.stop(c);
                }
            }
            for e in &t.edges {
                let spec = tb.edge(&e.source, &e.target);
                for (s, lo, hi) in &e.selects {
                    spec.select(s, *lo, *hi);
                }
                if let Some(g) = &e.guard {
                    in_form!(form, g, expr_text, |e| spec.guard(e));
                }
                match (&e.sync, form) {
                    (None, _) => {}
                    (Some((c, d)), Form::Ast) => {
                        spec.sync_ast(c.clone(), *d);
                    }
                    (Some((c, d)), Form::Text) => {
                        let mark = if *d == Direction::Send { '!' } else { '?' };
                        spec.sync(&format!("{}{mark}", expr_text(c)));
                    }
                }
                if !e.update.is_empty() {
                    in_form!(form, &e.update[..], stmts_text, |u| spec.update(u));
                }
            }
        }
        for i in &self.system {
            b.instance(&i.template, i.args.clone());
        }
        let (chans, procs) = (
            str_groups(&self.channel_priorities),
            str_groups(&self.process_priorities),
        );
        if !chans.is_empty() {
            let g: Vec<&[&str]> = chans.iter().map(Vec::as_slice).collect();
            b.channel_priorities(&g);
        }
        if !procs.is_empty() {
            let g: Vec<&[&str]> = procs.iter().map(Vec::as_slice).collect();
            b.process_priorities(&g);
        }
        b
    }

    /// Builds the network.
    pub fn build(&self) -> Result<Network, ModelError> {
        self.builder().build()
    }

    /// The product of the sizes of every domain: locations of each
    /// process, values of each clock up to a cap of `max_clock_constant + 1`,
    /// values of each variable. An upper bound on the reachable states.
    pub fn domain_product(&self, max_clock_constant: i64) -> u64 {
        let clock = (max_clock_constant + 2) as u64;
        let size = |d: &DeclDesc| -> u64 {
            match d {
                DeclDesc::Int { lo, hi, .. } => (hi.wrapping_sub(*lo) as u64).saturating_add(1),
                DeclDesc::Bool { .. } => 2,
                DeclDesc::IntArray { lo, hi, init, .. } => (hi.wrapping_sub(*lo) as u64)
                    .saturating_add(1)
                    .saturating_pow(init.len() as u32),
                DeclDesc::Clock { .. } => clock,
                _ => 1,
            }
        };
        let mut product: u64 = self.decls.iter().map(size).product();
        for i in &self.system {
            if let Some(t) = self.templates.iter().find(|t| t.name == i.template) {
                product = product
                    .saturating_mul(t.locations.len() as u64)
                    .saturating_mul(t.decls.iter().map(size).product());
            }
        }
        product
    }
}

/// Priority groups as the builder takes them.
fn str_groups(groups: &[Vec<String>]) -> Vec<Vec<&str>> {
    groups
        .iter()
        .map(|g| g.iter().map(String::as_str).collect())
        .collect()
}
