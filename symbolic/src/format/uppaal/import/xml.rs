//! The walk over the XML document: its sections, templates (locations,
//! transitions and their labels), the system line and the queries, into
//! builder calls.

use super::lower::{find_word, first_variable};
use super::position::{syntax_at, unsupported_at, TextIndex};
use super::{Action, EdgeDef, Entry, Importer, Label, Lines, Result, Scalar, Scopes, TemplateDef};
use crate::ctl::Formula;
use crate::format::uppaal::declarations::{self as decl, Text};
use crate::format::{FileQuery, ImportError, Model};
use crate::model::{Direction, LocationKind, ModelError, NetworkBuilder};
use crate::syntax::{self, ast};
use std::collections::{HashMap, HashSet};

/// The most processes one template of the system line may make.
const MAX_VALUATIONS: i128 = 4096;

macro_rules! apply_actions {
    ($b:expr, $actions:expr) => {
        for a in $actions {
            match a.clone() {
                Action::Constant(n, v) => {
                    $b.constant(&n, v);
                }
                Action::Table(n, v) => {
                    $b.table(&n, v);
                }
                Action::Int(n, lo, hi, init) => {
                    $b.int(&n, lo, hi, init);
                }
                Action::Bool(n, init) => {
                    $b.boolean(&n, init);
                }
                Action::IntArray(n, lo, hi, len, init) => {
                    $b.int_array(&n, lo, hi, len, init);
                }
                Action::BoolArray(n, len, init) => {
                    $b.bool_array(&n, len, init);
                }
                Action::Clock(n) => {
                    $b.clock(&n);
                }
                Action::Channel(n, k) => {
                    $b.channel(&n, k);
                }
                Action::ChannelArray(n, k, len) => {
                    $b.channel_array(&n, k, len);
                }
                Action::Function(f) => {
                    $b.function(f);
                }
            }
        }
    };
}

/// Reads an UPPAAL XML model. See the [module docs](crate::format::uppaal).
pub fn import(xml: &str) -> Result<Model> {
    super::entities::check_expansion(xml)?;
    let options = roxmltree::ParsingOptions {
        allow_dtd: true,
        ..Default::default()
    };
    let doc = roxmltree::Document::parse_with_options(xml, options).map_err(|e| {
        let pos = e.pos();
        ImportError::Syntax {
            line: pos.row as usize,
            column: pos.col as usize,
            message: e.to_string(),
        }
    })?;
    let root = doc.root_element();
    if root.tag_name().name() != "nta" {
        return Err(syntax_at(&doc, root, "the root element must be `nta`"));
    }
    let index = TextIndex::new(&doc);
    let mut imp = Importer {
        doc: &doc,
        index: &index,
        scopes: Scopes::new(),
        lines: Lines::default(),
        inline: Vec::new(),
        inlining: Vec::new(),
        local_tables: Vec::new(),
        template_shapes: HashMap::new(),
        channel_priorities: None,
        specialized: Vec::new(),
        decl_depth: 1,
        fresh: 0,
        bodies: Vec::new(),
    };
    let mut globals = Vec::new();
    let mut global_lines = HashMap::new();
    let mut templates = Vec::new();
    let mut system = None;
    let mut instantiation = None;
    let mut queries = None;
    for child in root.children().filter(|n| n.is_element()) {
        match child.tag_name().name() {
            "declaration" => {
                let label = imp.label(child);
                let decls = decl::declarations(label.text).map_err(|e| label.parse_error(e))?;
                globals.extend(imp.declarations(&decls, label, &mut global_lines)?);
            }
            "template" => templates.push(child),
            "instantiation" => instantiation = Some(child),
            "system" => system = Some(child),
            "queries" => queries = Some(child),
            _ => {}
        }
    }
    // The system section may declare globals too; read it before templates
    // so that they can use them.
    let Some(system) = system else {
        return Err(syntax_at(&doc, root, "the model has no `system` section"));
    };
    // UPPAAL 3.x keeps the instantiations in a section of their own
    // before `system`; they are read as if they opened `system`.
    let mut inst_section = None;
    if let Some(node) = instantiation {
        let label = imp.label(node);
        let section = decl::instantiations(label.text).map_err(|e| label.parse_error(e))?;
        globals.extend(imp.declarations(&section.decls, label, &mut global_lines)?);
        inst_section = Some((section, label));
    }
    let sys_label = imp.label(system);
    imp.lines.system = sys_label.line;
    let section = decl::system(sys_label.text).map_err(|e| sys_label.parse_error(e))?;
    let mut sys_lines = HashMap::new();
    globals.extend(imp.declarations(&section.decls, sys_label, &mut sys_lines)?);
    global_lines.extend(sys_lines);
    imp.lines.globals = global_lines;

    let mut defs: Vec<TemplateDef> = Vec::new();
    let mut template_names = HashSet::new();
    for t in &templates {
        let def = imp.template(*t, None)?;
        if !template_names.insert(def.name.clone()) {
            return Err(ImportError::Model {
                line: def.line,
                error: ModelError::DuplicateName {
                    at: "templates".into(),
                    name: def.name,
                },
            });
        }
        defs.push(def);
    }

    let tables = imp
        .local_tables
        .iter()
        .map(|(name, len)| Action::Table(name.clone(), vec![0; *len as usize]));
    globals.splice(0..0, tables);
    let mut b = NetworkBuilder::new();
    b.c_conversions();
    apply_actions!(b, &globals);
    for d in defs.iter().filter(|d| !d.has_references()) {
        emit(&mut b, d, &d.name, &[]);
    }
    let mut insts: Vec<(&decl::Instantiation, Label<'_>)> = section
        .instantiations
        .iter()
        .map(|i| (i, sys_label))
        .collect();
    if let Some((s, label)) = &inst_section {
        insts.extend(s.instantiations.iter().map(|i| (i, *label)));
    }
    imp.system(&mut b, &section, sys_label, &insts, &defs, &templates)?;
    if let Some(groups) = &imp.channel_priorities {
        let groups: Vec<Vec<&str>> = groups
            .iter()
            .map(|g| g.iter().map(String::as_str).collect())
            .collect();
        let groups: Vec<&[&str]> = groups.iter().map(Vec::as_slice).collect();
        b.channel_priorities(&groups);
    }
    let net = b.build().map_err(|e| imp.locate(e, &defs))?;

    let mut out = Vec::new();
    if let Some(q) = queries {
        for query in q.children().filter(|n| n.has_tag_name("query")) {
            if let Some(fq) = imp.query(&net, query)? {
                out.push(fq);
            }
        }
    }
    Ok(Model {
        network: net,
        queries: out,
    })
}

/// Adds template `d` to the builder under `name`, with `consts` declared
/// first (the bound parameters of a partial instantiation).
fn emit(b: &mut NetworkBuilder, d: &TemplateDef, name: &str, consts: &[(String, ast::Expr)]) {
    let t = b.template(name);
    for (p, lo, hi) in &d.params {
        t.param(p, lo.clone(), hi.clone());
    }
    for (c, v) in consts {
        // `P(const id_t id) = T(id)`: the template's `id` is the
        // parameter of the same name.
        let same_parameter = matches!(v, ast::Expr::Name(p) if p.process.is_none() && p.name == *c)
            && d.params.iter().any(|(p, _, _)| p == c);
        if !same_parameter {
            t.constant(c, v.clone());
        }
    }
    apply_actions!(t, &d.actions);
    for (lname, kind, inv, stopped) in &d.locations {
        let l = t.location(lname);
        l.kind(*kind);
        for c in stopped {
            l.stop(c);
        }
        if let Some(inv) = inv {
            l.invariant(inv.clone());
        }
        if d.initial.as_deref() == Some(lname) {
            l.initial();
        }
    }
    for e in &d.edges {
        let spec = t.edge(&e.source, &e.target);
        for (s, lo, hi) in &e.selects {
            spec.select(s, lo.clone(), hi.clone());
        }
        if let Some(g) = &e.guard {
            spec.guard(g.clone());
        }
        if let Some((c, dir)) = &e.sync {
            spec.sync_ast(c.clone(), *dir);
        }
        if !e.update.is_empty() {
            spec.update(e.update.clone());
        }
    }
}

impl<'d, 'i> Importer<'d, 'i> {
    // -------------------------------------------------------------- templates

    /// Converts a template; `bound` gives what its reference parameters
    /// refer to (without it, a template with references is read up to its
    /// parameters).
    fn template(
        &mut self,
        node: roxmltree::Node<'d, 'i>,
        bound: Option<&HashMap<String, ast::Expr>>,
    ) -> Result<TemplateDef> {
        let mut def = TemplateDef {
            line: self.node_line(node),
            ..Default::default()
        };
        self.scopes.push();
        let outer = std::mem::replace(&mut self.decl_depth, self.scopes.depth());
        let r = self.template_body(node, &mut def, bound);
        // The functions made for calls in its labels belong to it.
        def.actions
            .extend(self.specialized.drain(..).map(Action::Function));
        self.decl_depth = outer;
        let shapes = self.scopes.top_compounds();
        if r.is_ok() && !shapes.is_empty() {
            self.template_shapes.insert(def.name.clone(), shapes);
        }
        self.scopes.pop();
        r.map(|()| def)
    }

    fn template_body(
        &mut self,
        node: roxmltree::Node<'d, 'i>,
        def: &mut TemplateDef,
        bound: Option<&HashMap<String, ast::Expr>>,
    ) -> Result<()> {
        let child = |name: &str| node.children().find(|c| c.has_tag_name(name));
        let Some(name) = child("name") else {
            return Err(syntax_at(self.doc, node, "a template needs a `name`"));
        };
        def.name = self.label(name).text.trim().to_string();
        if let Some(p) = child("parameter") {
            let label = self.label(p);
            def.params_line = label.line;
            for param in decl::parameters(label.text).map_err(|e| label.parse_error(e))? {
                def.signature.push((param.name.clone(), param.reference));
                if param.reference {
                    let entry = match bound.and_then(|b| b.get(&param.name)) {
                        // Bound outside the template's own frame.
                        Some(target) => Entry::Alias {
                            target: target.clone(),
                            depth: self.scopes.depth().saturating_sub(1),
                        },
                        None => Entry::Name,
                    };
                    self.scopes.insert(&param.name, entry);
                    continue;
                }
                match self.param_type(label, &param)? {
                    Scalar::Int(lo, hi) => def.params.push((param.name.clone(), lo, hi)),
                    // A boolean parameter is the integer 0 or 1, which
                    // converts back as in C where it is read.
                    Scalar::Bool => {
                        let (lo, hi) = (ast::Expr::Int(0), ast::Expr::Int(1));
                        def.params.push((param.name.clone(), lo, hi))
                    }
                    _ => {
                        return Err(label.unsupported(
                            param.at,
                            "template parameters other than integers",
                            "clocksmith's template parameters are integers: `int[lo, hi] id`, `const int id` or a typedef",
                        ))
                    }
                }
                self.scopes.insert(&param.name, Entry::Constant);
            }
        }
        if bound.is_none() && def.signature.iter().any(|(_, r)| *r) {
            // Read again for each instantiation, with the references bound.
            return Ok(());
        }
        if let Some(d) = child("declaration") {
            let label = self.label(d);
            let decls = decl::declarations(label.text).map_err(|e| label.parse_error(e))?;
            let mut lines = HashMap::new();
            def.actions = self.declarations(&decls, label, &mut lines)?;
            def.decl_lines = lines;
        }
        let mut names: HashMap<String, String> = HashMap::new();
        let mut branchpoints: HashSet<String> = HashSet::new();
        for n in node.children().filter(|c| c.is_element()) {
            match n.tag_name().name() {
                "location" => {
                    let id = n.attribute("id").unwrap_or_default().to_string();
                    let lname = match n.children().find(|c| c.has_tag_name("name")) {
                        Some(x) => self.label(x).text.trim().to_string(),
                        None => id.clone(),
                    };
                    let kind = if n.children().any(|c| c.has_tag_name("committed")) {
                        LocationKind::Committed
                    } else if n.children().any(|c| c.has_tag_name("urgent")) {
                        LocationKind::Urgent
                    } else {
                        LocationKind::Normal
                    };
                    let mut invariant = None;
                    let mut stopped = Vec::new();
                    for l in n.children().filter(|c| c.has_tag_name("label")) {
                        let label = self.label(l);
                        match l.attribute("kind") {
                            Some("invariant") if !label.text.trim().is_empty() => {
                                let (t, stops) = self.invariant_rates(label, label.text)?;
                                invariant = Some(self.expr_calls(label, &t)?);
                                stopped = stops;
                                def.invariant_lines.insert(lname.clone(), label.line);
                            }
                            Some("invariant") => {}
                            Some(other) => self.other_label(l, other)?,
                            None => {}
                        }
                    }
                    if branchpoints.contains(&id)
                        || names.insert(id.clone(), lname.clone()).is_some()
                    {
                        return Err(syntax_at(
                            self.doc,
                            n,
                            &format!(
                                "two locations of template `{}` have the id `{id}`",
                                def.name
                            ),
                        ));
                    }
                    def.locations.push((lname, kind, invariant, stopped));
                }
                "branchpoint" => {
                    let id = n.attribute("id").unwrap_or_default().to_string();
                    if names.contains_key(&id) || !branchpoints.insert(id.clone()) {
                        return Err(syntax_at(
                            self.doc,
                            n,
                            &format!("two nodes of template `{}` have the id `{id}`", def.name),
                        ));
                    }
                }
                _ => {}
            }
        }
        if let Some(init) = child("init") {
            let r = init.attribute("ref").unwrap_or_default();
            let Some(l) = names.get(r) else {
                return Err(self.unknown_location(init, r));
            };
            def.initial = Some(l.clone());
        }
        if branchpoints.is_empty() {
            for t in node.children().filter(|c| c.has_tag_name("transition")) {
                let e = self.transition(t, &names, false)?;
                def.edges.push(e);
            }
        } else {
            self.branching_transitions(node, &names, &branchpoints, def)?;
        }
        Ok(())
    }

    /// The transitions of a template with `<branchpoint>`s (statistical
    /// models): an edge into a branchpoint and each edge out of it become
    /// one edge, a nondeterministic choice among the branches (what
    /// UPPAAL's symbolic verifier makes of them). The combined edge has the
    /// select, guard and synchronisation of the edge into the branchpoint,
    /// and its update followed by the branch's; `probability` weights are
    /// ignored.
    fn branching_transitions(
        &mut self,
        node: roxmltree::Node<'d, 'i>,
        names: &HashMap<String, String>,
        branchpoints: &HashSet<String>,
        def: &mut TemplateDef,
    ) -> Result<()> {
        let end = |t: roxmltree::Node<'_, '_>, tag: &str| {
            t.children()
                .find(|c| c.has_tag_name(tag))
                .and_then(|n| n.attribute("ref"))
                .filter(|r| branchpoints.contains(*r))
                .map(str::to_string)
        };
        // Branchpoint ids stand for themselves while the edges are read.
        let mut with_points = names.clone();
        for b in branchpoints {
            with_points.insert(b.clone(), b.clone());
        }
        let mut into = Vec::new();
        let mut out_of = Vec::new();
        for t in node.children().filter(|c| c.has_tag_name("transition")) {
            match (end(t, "source"), end(t, "target")) {
                (None, None) => {
                    let e = self.transition(t, names, false)?;
                    def.edges.push(e);
                }
                (None, Some(b)) => into.push((b, self.transition(t, &with_points, false)?)),
                (Some(b), None) => {
                    let e = self.transition(t, &with_points, true)?;
                    if e.guard.is_some() || e.sync.is_some() || !e.selects.is_empty() {
                        return Err(unsupported_at(
                            self.doc,
                            t,
                            "a select, guard or synchronisation on an edge leaving a branchpoint",
                            "a branch carries only its `probability` and its update; the edge into the branchpoint carries the rest",
                        ));
                    }
                    out_of.push((b, e));
                }
                (Some(_), Some(_)) => {
                    return Err(unsupported_at(
                        self.doc,
                        t,
                        "an edge from a branchpoint to a branchpoint",
                        "each branch of a branchpoint leads to a location",
                    ))
                }
            }
        }
        for (b, incoming) in &into {
            for (_, branch) in out_of.iter().filter(|(c, _)| c == b) {
                let mut e = incoming.clone();
                e.target = branch.target.clone();
                e.update.extend(branch.update.iter().cloned());
                if e.lines.update.is_none() {
                    e.lines.update = branch.lines.update;
                }
                def.edges.push(e);
            }
        }
        Ok(())
    }

    fn unknown_location(&self, node: roxmltree::Node<'_, '_>, r: &str) -> ImportError {
        ImportError::Model {
            line: self.node_line(node),
            error: ModelError::UnknownName {
                at: "template".into(),
                kind: "location id",
                name: r.into(),
            },
        }
    }

    /// A label kind other than the ones clocksmith reads.
    fn other_label(&self, l: roxmltree::Node<'_, '_>, kind: &str) -> Result<()> {
        match kind {
            "probability" => Err(unsupported_at(
                self.doc,
                l,
                "a `probability` label on an edge that does not leave a branchpoint",
                "UPPAAL weighs only the branches of a `<branchpoint>`",
            )),
            // Comments and test code do not change the semantics, nor do
            // exponential rates (used only by UPPAAL's statistical checker).
            _ => Ok(()),
        }
    }

    /// One `<transition>`; `branch` for an edge leaving a branchpoint,
    /// whose `probability` label is read (and ignored).
    fn transition(
        &mut self,
        t: roxmltree::Node<'d, 'i>,
        names: &HashMap<String, String>,
        branch: bool,
    ) -> Result<EdgeDef> {
        let mut e = EdgeDef::default();
        e.lines.line = self.node_line(t);
        let end = |tag: &str| -> Result<String> {
            let Some(n) = t.children().find(|c| c.has_tag_name(tag)) else {
                return Err(syntax_at(
                    self.doc,
                    t,
                    &format!("a transition needs a `{tag}`"),
                ));
            };
            let r = n.attribute("ref").unwrap_or_default();
            names
                .get(r)
                .cloned()
                .ok_or_else(|| self.unknown_location(n, r))
        };
        e.source = end("source")?;
        e.target = end("target")?;
        let labels: Vec<_> = t.children().filter(|c| c.has_tag_name("label")).collect();
        let find = |kind: &str| {
            labels
                .iter()
                .find(|l| l.attribute("kind") == Some(kind))
                .copied()
        };
        for l in &labels {
            if let Some(k) = l.attribute("kind") {
                let weight = branch && k == "probability";
                if !weight && !matches!(k, "select" | "guard" | "synchronisation" | "assignment") {
                    self.other_label(*l, k)?;
                }
            }
        }
        self.scopes.push();
        let r = self.transition_labels(
            &mut e,
            find("select"),
            find("guard"),
            find("synchronisation"),
            find("assignment"),
        );
        self.scopes.pop();
        r.map(|()| e)
    }

    fn transition_labels(
        &mut self,
        e: &mut EdgeDef,
        select: Option<roxmltree::Node<'d, 'i>>,
        guard: Option<roxmltree::Node<'d, 'i>>,
        sync: Option<roxmltree::Node<'d, 'i>>,
        assign: Option<roxmltree::Node<'d, 'i>>,
    ) -> Result<()> {
        let whole = |label: Label<'_>| Text {
            text: label.text.to_string(),
            at: 0,
        };
        if let Some(n) = select {
            let label = self.label(n);
            e.lines.select = Some(label.line);
            for (name, at, ty) in decl::selects(label.text).map_err(|x| label.parse_error(x))? {
                let Scalar::Int(lo, hi) = self.scalar(label, &ty)? else {
                    return Err(label.unsupported(
                        at,
                        "`select` over a type other than a bounded integer",
                        "select over `int[lo, hi]` or a typedef of one",
                    ));
                };
                for bound in [&lo, &hi] {
                    if let Some(v) = first_variable(bound, &self.scopes) {
                        return Err(label.unsupported(
                            at,
                            "`select` over a non-constant range",
                            &format!("the range uses `{v}`; a select ranges over constants"),
                        ));
                    }
                }
                self.scopes.insert(&name, Entry::Name);
                e.selects.push((name, lo, hi));
            }
        }
        if let Some(n) = guard {
            let label = self.label(n);
            if !label.text.trim().is_empty() {
                e.lines.guard = Some(label.line);
                e.guard = Some(self.expr_calls(label, &whole(label))?);
            }
        }
        if let Some(n) = sync {
            let label = self.label(n);
            let text = label.text.trim_end();
            if !text.trim().is_empty() {
                e.lines.sync = Some(label.line);
                let direction = match text.chars().last() {
                    Some('!') => Direction::Send,
                    Some('?') => Direction::Receive,
                    _ => {
                        return Err(label.syntax(text.len(), "a synchronisation ends in `!` or `?`"))
                    }
                };
                let channel = Text {
                    text: text[..text.len() - 1].to_string(),
                    at: 0,
                };
                e.sync = Some((self.expr(label, &channel)?, direction));
            }
        }
        if let Some(n) = assign {
            let label = self.label(n);
            if !label.text.trim().is_empty() {
                e.lines.update = Some(label.line);
                for t in decl::assignments(label.text).map_err(|x| label.parse_error(x))? {
                    e.update.extend(self.expr_stmts(label, &t)?);
                }
            }
        }
        Ok(())
    }

    // ----------------------------------------------------------------- system

    fn system(
        &mut self,
        b: &mut NetworkBuilder,
        section: &decl::SystemSection,
        label: Label<'_>,
        insts: &[(&decl::Instantiation, Label<'_>)],
        defs: &[TemplateDef],
        nodes: &[roxmltree::Node<'d, 'i>],
    ) -> Result<()> {
        if section.priority_at.is_some() {
            let top = section.levels.iter().copied().max().unwrap_or(0);
            let mut groups: Vec<Vec<&str>> = vec![Vec::new(); top + 1];
            for ((name, _), level) in section.system.iter().zip(&section.levels) {
                groups[*level].push(name);
            }
            let groups: Vec<&[&str]> = groups.iter().map(Vec::as_slice).collect();
            b.process_priorities(&groups);
        }
        let template = |name: &str| defs.iter().position(|d| d.name == name);
        for (name, at) in &section.system {
            if let Some(&(inst, label)) = insts.iter().find(|(i, _)| &i.name == name) {
                let Some(index) = template(&inst.template) else {
                    return Err(label.model(
                        inst.at,
                        ModelError::UnknownName {
                            at: "system".into(),
                            kind: "template",
                            name: inst.template.clone(),
                        },
                    ));
                };
                let def = &defs[index];
                if inst.params.is_empty() && !def.has_references() {
                    let mut args = Vec::new();
                    for t in &inst.args {
                        let e = self.expr(label, t)?;
                        let Some(v) = self.eval(&e) else {
                            return Err(self.not_constant(label, t));
                        };
                        args.push(v);
                    }
                    self.lines.aliases.insert(name.clone(), def.name.clone());
                    b.named_instance(name, &def.name, args);
                } else {
                    // A partial instantiation: a template of its own whose
                    // parameters are the free ones, and the bound parameters
                    // of the original become constants.
                    self.scopes.push();
                    let mut params = Vec::new();
                    let mut consts = Vec::new();
                    let mut refs = HashMap::new();
                    let r = (|| {
                        for p in &inst.params {
                            let Scalar::Int(lo, hi) = self.param_type(label, p)? else {
                                return Err(label.unsupported(
                                    p.at,
                                    "template parameters other than integers",
                                    "clocksmith's template parameters are integers",
                                ));
                            };
                            self.scopes.insert(&p.name, Entry::Constant);
                            params.push((p.name.clone(), lo, hi));
                        }
                        if inst.args.len() != def.signature.len() {
                            return Err(label.model(
                                inst.at,
                                ModelError::WrongArity {
                                    at: "system".into(),
                                    name: def.name.clone(),
                                    expected: def.signature.len(),
                                    found: inst.args.len(),
                                },
                            ));
                        }
                        for (t, (pname, reference)) in inst.args.iter().zip(&def.signature) {
                            match reference {
                                true => {
                                    refs.insert(pname.clone(), self.reference(label, t)?);
                                }
                                false => consts.push((pname.clone(), self.expr(label, t)?)),
                            }
                        }
                        Ok(())
                    })();
                    r.inspect_err(|_| self.scopes.pop())?;
                    let mut derived = match def.has_references() {
                        true => {
                            let d = self.template(nodes[index], Some(&refs));
                            d.inspect_err(|_| self.scopes.pop())?
                        }
                        false => def.clone(),
                    };
                    self.scopes.pop();
                    derived.params = params;
                    emit(b, &derived, name, &consts);
                    self.lines.derived.insert(name.clone(), def.name.clone());
                    b.instances(name);
                }
            } else if let Some(index) = template(name) {
                let def = &defs[index];
                if def.has_references() {
                    return Err(label.syntax(
                        *at,
                        format!("`{name}` has reference parameters: instantiate it (`{name}1 = {name}(..);`) and list the instance"),
                    ));
                }
                if def.params.is_empty() {
                    b.instance(name, Vec::<i64>::new());
                } else {
                    self.check_valuations(label, *at, def)?;
                    b.instances(name);
                }
            } else {
                return Err(label.model(
                    *at,
                    ModelError::UnknownName {
                        at: "system".into(),
                        kind: "template or instance",
                        name: name.clone(),
                    },
                ));
            }
        }
        Ok(())
    }

    /// A template listed in `system` with free parameters gets one process
    /// per valuation; UPPAAL wants bounded parameters there, and so do we.
    fn check_valuations(&self, label: Label<'_>, at: usize, def: &TemplateDef) -> Result<()> {
        let mut count: i128 = 1;
        for (_, lo, hi) in &def.params {
            if let (Some(lo), Some(hi)) = (self.eval(lo), self.eval(hi)) {
                let values = (i128::from(hi) - i128::from(lo) + 1).max(0);
                count = count.saturating_mul(values);
            }
        }
        if count > MAX_VALUATIONS {
            return Err(label.unsupported(
                at,
                "listing a template whose parameters are unbounded in `system`",
                &format!(
                    "it would make {count} processes; give the parameters a small range \
                     (`const int[1,N] pid` or a typedef) or instantiate them by name"
                ),
            ));
        }
        Ok(())
    }

    // ---------------------------------------------------------------- queries

    fn query(
        &mut self,
        net: &crate::model::Network,
        node: roxmltree::Node<'d, 'i>,
    ) -> Result<Option<FileQuery>> {
        let Some(f) = node.children().find(|c| c.has_tag_name("formula")) else {
            return Ok(None);
        };
        let label = self.label(f);
        let text = label.text.trim();
        // An empty formula, or one holding only comments (UPPAAL's editor
        // writes section headings so), is no query.
        if without_comments(text).trim().is_empty() {
            return Ok(None);
        }
        let lead = label.text.len() - label.text.trim_start().len();
        let line = label.line(lead);
        let comment = node
            .children()
            .find(|c| c.has_tag_name("comment"))
            .map(|c| self.label(c).text.trim().to_string())
            .filter(|c| !c.is_empty());
        let mut expanded = None;
        let problem = self.query_problem(net, &label, text, line, &mut expanded);
        let mut query = FileQuery::new(expanded.as_deref().unwrap_or(text), comment, line);
        query.problem = problem;
        Ok(Some(query))
    }

    /// Why the query `text` (of `label`, starting on `line`) cannot be
    /// checked, if it cannot. A query whose quantifiers range over typedefs
    /// is set in `expanded` with the typedefs replaced by their bounds, in
    /// clocksmith's spelling, since the network knows no typedefs.
    fn query_problem(
        &mut self,
        net: &crate::model::Network,
        label: &Label<'_>,
        text: &str,
        line: usize,
        expanded: &mut Option<String>,
    ) -> Option<String> {
        let body = without_comments(text);
        let body = body.trim_start();
        let kinds = QUERY_KINDS.iter().copied();
        let expectation = is_expectation(body).then_some(("E", "statistical expectation"));
        for (word, kind) in kinds.chain(expectation) {
            if word == "E" || find_word(body, word) == Some(0) {
                return Some(
                    ImportError::Unsupported {
                        line,
                        construct: format!("a {kind} query (`{word}`)"),
                        why: "clocksmith checks CTL queries (`A[]`, `E<>`, `A<>`, `E[]`, `-->` and their nestings)".into(),
                    }
                    .to_string(),
                );
            }
        }
        if let Some((_, construct, why)) = super::lower::foreign_token(label.text) {
            let error = ImportError::Unsupported {
                line,
                construct,
                why: why.into(),
            };
            return Some(error.to_string());
        }
        if syntax::is_value_query(label.text) {
            return self.value_query_problem(net, label, line, expanded);
        }
        let written = self.query_fields_as_indices(label.text);
        let mut q = match syntax::parse_query(&written) {
            Ok(q) => q,
            Err(e) => return Some(label.syntax_error(0, &e).to_string()),
        };
        let parsed = q.clone();
        if let Err(e) = self.flatten_query(label, &mut q) {
            return Some(e.to_string());
        }
        // Field accesses written as indices: the query is stored flattened.
        let rewritten = written != label.text;
        if let Err(name) = self.expand_query_types(&mut q) {
            let error = ModelError::UnknownName {
                at: "query".into(),
                kind: "type",
                name,
            };
            return Some(ImportError::Model { line, error }.to_string());
        }
        if rewritten || q != parsed {
            *expanded = Some(q.to_string());
        }
        match Formula::resolve(net, &q) {
            Ok(_) => None,
            Err(error) => Some(ImportError::Model { line, error }.to_string()),
        }
    }

    /// [`query_problem`](Self::query_problem) of a value query,
    /// `sup{cond}: e1, e2` or `inf{cond}: e`.
    fn value_query_problem(
        &self,
        net: &crate::model::Network,
        label: &Label<'_>,
        line: usize,
        expanded: &mut Option<String>,
    ) -> Option<String> {
        let mut q = match syntax::parse_value_query(label.text) {
            Ok(q) => q,
            Err(e) => return Some(label.syntax_error(0, &e).to_string()),
        };
        let parsed = q.clone();
        let exprs = q.condition.iter_mut().chain(q.exprs.iter_mut());
        for e in exprs {
            if let Err(name) = self.expand_types(e) {
                let error = ModelError::UnknownName {
                    at: "query".into(),
                    kind: "type",
                    name,
                };
                return Some(ImportError::Model { line, error }.to_string());
            }
        }
        if q != parsed {
            *expanded = Some(q.to_string());
        }
        match crate::ctl::ValueQuery::resolve(net, &q) {
            Ok(_) => None,
            Err(error) => Some(ImportError::Model { line, error }.to_string()),
        }
    }
}

/// The kinds of UPPAAL query that clocksmith does not check, by the word
/// they start with.
const QUERY_KINDS: [(&str, &str); 11] = [
    ("Pr", "statistical"),
    ("sat", "live sequence chart scenario"),
    ("minE", "strategy expectation"),
    ("maxE", "strategy expectation"),
    ("simulate", "statistical simulation"),
    ("control", "strategy synthesis"),
    ("acontrol", "strategy synthesis"),
    ("E2", "strategy synthesis"),
    ("bounds", "value"),
    ("saveStrategy", "strategy"),
    ("strategy", "strategy"),
];

/// Whether `query` is a statistical expectation, `E[<=10; 100](max: x)`
/// (not CTL's `E[p U q]`).
fn is_expectation(query: &str) -> bool {
    query
        .strip_prefix('E')
        .map(str::trim_start)
        .and_then(|r| r.strip_prefix('['))
        .map(str::trim_start)
        .is_some_and(|r| r.starts_with("<=") || r.starts_with('#'))
}

/// `text` with its `//` and `/* */` comments blanked out.
fn without_comments(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    let mut rest = text;
    while !rest.is_empty() {
        if let Some(r) = rest.strip_prefix("//") {
            let end = r.find('\n').unwrap_or(r.len());
            rest = &r[end..];
        } else if let Some(r) = rest.strip_prefix("/*") {
            let end = r.find("*/").map_or(r.len(), |i| i + 2);
            rest = &r[end..];
            out.push(' ');
        } else {
            let c = rest.chars().next().unwrap_or(' ');
            out.push(c);
            rest = &rest[c.len_utf8()..];
        }
    }
    out
}
