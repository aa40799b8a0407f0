//! UPPAAL's declaration language: the pest grammar in `declarations.pest`
//! and the tree it is read into. Expressions stay text here ([`Text`]); the
//! importer parses them with clocksmith's expression parser. Every node
//! keeps the byte offset in its label's text where it starts.

use pest::iterators::Pair;
use pest::Parser;

#[derive(pest_derive::Parser)]
#[grammar = "format/uppaal/declarations.pest"]
struct Grammar;

/// A piece of text from a label, with its byte offset in that label.
#[derive(Clone, Debug, PartialEq, Eq)]
pub(super) struct Text {
    pub text: String,
    pub at: usize,
}

/// The base of a type, as written.
#[derive(Clone, Debug, PartialEq, Eq)]
pub(super) enum Base {
    Int,
    Bool,
    Clock,
    Chan,
    Void,
    /// A typedef name.
    Named(String),
    /// `scalar[n]`, with the text of `n`.
    Scalar(Text),
    /// `struct { .. }`: its fields, in order.
    Struct(Vec<Field>),
    /// `double`, `string`: named in the error.
    Unsupported(&'static str),
}

/// A field of a `struct`: `int[0,3] a[2];` gives one field `a`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub(super) struct Field {
    pub ty: TypeSpec,
    pub name: String,
    pub dims: Vec<Text>,
    pub at: usize,
}

/// A type: prefixes (`const`, `urgent`, `broadcast`, `meta`, `hybrid`), base, range.
#[derive(Clone, Debug, PartialEq, Eq)]
pub(super) struct TypeSpec {
    pub prefixes: Vec<String>,
    pub base: Base,
    pub range: Option<(Text, Text)>,
    pub at: usize,
}

impl TypeSpec {
    pub(crate) fn has(&self, prefix: &str) -> bool {
        self.prefixes.iter().any(|p| p == prefix)
    }
}

/// An initialiser: an expression or a `{ .. }` list.
#[derive(Clone, Debug)]
pub(super) enum Init {
    Expr(Text),
    List(Vec<Init>, usize),
}

/// `name[dim]... = init`.
#[derive(Clone, Debug)]
pub(super) struct Declarator {
    pub name: String,
    pub at: usize,
    pub dims: Vec<Text>,
    pub init: Option<Init>,
}

/// A function or template parameter.
#[derive(Clone, Debug)]
pub(super) struct Param {
    pub ty: TypeSpec,
    pub reference: bool,
    pub name: String,
    pub dims: Vec<Text>,
    pub at: usize,
}

/// A declaration.
#[derive(Clone, Debug)]
pub(super) enum Decl {
    Typedef {
        ty: TypeSpec,
        name: String,
        dims: Vec<Text>,
        at: usize,
    },
    Vars {
        ty: TypeSpec,
        items: Vec<Declarator>,
    },
    Function {
        returns: TypeSpec,
        name: String,
        params: Vec<Param>,
        body: Vec<CStmt>,
        at: usize,
    },
    /// `chan priority a, b[1] < default < c;`: the list, as written.
    ChanPriority { list: Text, at: usize },
    /// A declaration read only to be rejected by name: `dynamic T(..);`
    /// or `import "lib" { .. }`.
    Unsupported {
        construct: String,
        why: &'static str,
        at: usize,
    },
}

/// A statement of a function body, as written.
#[derive(Clone, Debug)]
pub(super) enum CStmt {
    Block(Vec<CStmt>),
    If {
        cond: Text,
        then: Box<CStmt>,
        otherwise: Option<Box<CStmt>>,
    },
    ForRange {
        var: String,
        ty: TypeSpec,
        body: Box<CStmt>,
        at: usize,
    },
    ForC {
        declared: Option<TypeSpec>,
        var: String,
        init: Text,
        /// The header's further initialisations (`, j = 0`).
        more_init: Vec<Text>,
        cond: Text,
        /// The steps, in order (`i++, j = i`).
        step: Vec<Text>,
        body: Box<CStmt>,
        at: usize,
    },
    /// `while (cond) body`, or with `do_while` `do body while (cond);`.
    While {
        cond: Text,
        body: Box<CStmt>,
        do_while: bool,
    },
    Return {
        value: Option<Text>,
    },
    Local {
        ty: TypeSpec,
        items: Vec<Declarator>,
    },
    Empty,
    /// Comma-separated expression statements: assignments, `++`, calls.
    Exprs(Vec<Text>),
}

/// `Name(params) = Template(args);` (or `:=`) in the system section.
#[derive(Clone, Debug)]
pub(super) struct Instantiation {
    pub name: String,
    pub params: Vec<Param>,
    pub template: String,
    pub args: Vec<Text>,
    pub at: usize,
}

/// The system section.
#[derive(Clone, Debug)]
pub(super) struct SystemSection {
    pub decls: Vec<Decl>,
    pub instantiations: Vec<Instantiation>,
    /// The processes listed, with their offsets.
    pub system: Vec<(String, usize)>,
    pub system_at: usize,
    /// Offset of a `<` (process priorities), if any.
    pub priority_at: Option<usize>,
    /// The priority group of each process listed (0 for the lowest: each
    /// `<` starts the next).
    pub levels: Vec<usize>,
}

/// A syntax error: byte offset in the label and what was expected.
#[derive(Clone, Debug)]
pub(super) struct ParseError {
    pub at: usize,
    pub message: String,
}

type P<'i> = Pair<'i, Rule>;

/// The deepest bracket nesting a label may have; deeper text is an error,
/// never a stack overflow in the recursive grammar.
const MAX_NESTING: usize = crate::syntax::MAX_NESTING;

fn run(rule: Rule, text: &str) -> Result<P<'_>, ParseError> {
    let mut depth = 0usize;
    for (i, c) in text.char_indices() {
        match c {
            '(' | '[' | '{' => {
                depth += 1;
                if depth > MAX_NESTING {
                    return Err(too_deep(i, MAX_NESTING));
                }
            }
            ')' | ']' | '}' => depth = depth.saturating_sub(1),
            _ => {}
        }
    }
    match Grammar::parse(rule, text) {
        Ok(mut pairs) => {
            let main = pairs.next().expect("the entry rule matched");
            check_depth(&main)?;
            Ok(main)
        }
        Err(e) if matches!(e.variant, pest::error::ErrorVariant::CustomError { .. }) => {
            // pest's only custom errors are its call and stack limits.
            let at = match e.location {
                pest::error::InputLocation::Pos(p) => p,
                pest::error::InputLocation::Span((s, _)) => s,
            };
            Err(too_deep(at, MAX_NESTING))
        }
        Err(e) => {
            let at = match e.location {
                pest::error::InputLocation::Pos(p) => p,
                pest::error::InputLocation::Span((s, _)) => s,
            };
            // At the end, point just after the last token, not at trailing blanks.
            let at = at.min(text.trim_end().len());
            let message = match at < text.trim_end().len() {
                true => {
                    let token: String = text[at..]
                        .chars()
                        .take_while(|c| !c.is_whitespace())
                        .take(20)
                        .collect();
                    format!("unexpected `{token}`")
                }
                false => "unexpected end of text".to_string(),
            };
            Err(ParseError { at, message })
        }
    }
}

/// The deepest tree of rules a label may parse to: statements nest without
/// brackets (`if (a) if (b) …`, `else if` chains), and each level is a
/// recursion in every walk of the tree, here and in the importer.
const MAX_RULE_DEPTH: usize = 4 * MAX_NESTING;

fn too_deep(at: usize, limit: usize) -> ParseError {
    ParseError {
        at,
        message: format!("nested too deeply (the limit is {limit} levels)"),
    }
}

/// An error unless the tree of `main` is at most [`MAX_RULE_DEPTH`] deep;
/// a loop over its tokens, so that the check itself cannot recurse.
fn check_depth(main: &P<'_>) -> Result<(), ParseError> {
    let mut depth = 0usize;
    for token in main.clone().tokens() {
        match token {
            pest::Token::Start { pos, .. } => {
                depth += 1;
                if depth > MAX_RULE_DEPTH {
                    return Err(too_deep(pos.pos(), MAX_RULE_DEPTH));
                }
            }
            pest::Token::End { .. } => depth = depth.saturating_sub(1),
        }
    }
    Ok(())
}

/// Parses a declaration section (global or template-local).
pub(super) fn declarations(text: &str) -> Result<Vec<Decl>, ParseError> {
    let main = run(Rule::declarations, text)?;
    Ok(main
        .into_inner()
        .filter(|p| p.as_rule() != Rule::EOI)
        .map(decl)
        .collect())
}

/// Parses a template's `parameter` label.
pub(super) fn parameters(text: &str) -> Result<Vec<Param>, ParseError> {
    let main = run(Rule::parameter_label, text)?;
    Ok(main
        .into_inner()
        .filter(|p| p.as_rule() == Rule::param)
        .map(param)
        .collect())
}

/// Parses a `select` label: `(name, type)` pairs.
pub(super) fn selects(text: &str) -> Result<Vec<(String, usize, TypeSpec)>, ParseError> {
    let main = run(Rule::select_label, text)?;
    Ok(main
        .into_inner()
        .filter(|p| p.as_rule() == Rule::select_item)
        .map(|p| {
            let at = p.as_span().start();
            let mut it = p.into_inner();
            let name = it.next().expect("ident").as_str().to_string();
            (name, at, type_spec(it.next().expect("type")))
        })
        .collect())
}

/// Parses an `assignment` label: its comma-separated expressions.
pub(super) fn assignments(text: &str) -> Result<Vec<Text>, ParseError> {
    let main = run(Rule::assignment_label, text)?;
    Ok(main
        .into_inner()
        .filter(|p| p.as_rule() == Rule::expr)
        .map(text_of)
        .collect())
}

/// Parses the system section.
pub(super) fn system(text: &str) -> Result<SystemSection, ParseError> {
    Ok(section(run(Rule::system_section, text)?))
}

/// Parses the separate `instantiation` section of UPPAAL 3.x files: its
/// instantiations and declarations (its `system` list stays empty).
pub(super) fn instantiations(text: &str) -> Result<SystemSection, ParseError> {
    Ok(section(run(Rule::instantiation_section, text)?))
}

fn section(main: P<'_>) -> SystemSection {
    let mut out = SystemSection {
        decls: Vec::new(),
        instantiations: Vec::new(),
        system: Vec::new(),
        system_at: 0,
        priority_at: None,
        levels: Vec::new(),
    };
    for p in main.into_inner() {
        match p.as_rule() {
            Rule::instantiation => {
                let at = p.as_span().start();
                let mut it = p.into_inner().peekable();
                let name = it.next().expect("ident").as_str().to_string();
                let mut params = Vec::new();
                if it.peek().map(|q| q.as_rule()) == Some(Rule::inst_params) {
                    params = it.next().expect("params").into_inner().map(param).collect();
                }
                let template = it.next().expect("template").as_str().to_string();
                let args = it.map(text_of).collect();
                out.instantiations.push(Instantiation {
                    name,
                    params,
                    template,
                    args,
                    at,
                });
            }
            Rule::system_line => {
                out.system_at = p.as_span().start();
                let mut level = 0;
                for q in p.into_inner() {
                    match q.as_rule() {
                        Rule::ident => {
                            out.system
                                .push((q.as_str().to_string(), q.as_span().start()));
                            out.levels.push(level);
                        }
                        Rule::system_sep if q.as_str() == "<" => {
                            out.priority_at.get_or_insert(q.as_span().start());
                            level += 1;
                        }
                        _ => {}
                    }
                }
            }
            Rule::EOI | Rule::progress_block | Rule::gantt_block => {}
            _ => out.decls.push(decl(p)),
        }
    }
    out
}

fn text_of(p: P<'_>) -> Text {
    Text {
        text: p.as_str().to_string(),
        at: p.as_span().start(),
    }
}

fn type_spec(p: P<'_>) -> TypeSpec {
    let at = p.as_span().start();
    let mut ty = TypeSpec {
        prefixes: Vec::new(),
        base: Base::Int,
        range: None,
        at,
    };
    for q in p.into_inner() {
        match q.as_rule() {
            Rule::type_prefix => ty.prefixes.push(q.as_str().to_string()),
            Rule::type_name => {
                ty.base = match q.as_str() {
                    "int" => Base::Int,
                    "bool" => Base::Bool,
                    "clock" => Base::Clock,
                    "chan" => Base::Chan,
                    "void" => Base::Void,
                    "double" => Base::Unsupported("the type `double`"),
                    _ => Base::Unsupported("the type `string`"),
                }
            }
            Rule::type_ref => ty.base = Base::Named(q.as_str().to_string()),
            Rule::scalar_type => {
                ty.base = match q.into_inner().find(|e| e.as_rule() == Rule::expr) {
                    Some(n) => Base::Scalar(text_of(n)),
                    None => Base::Unsupported("`scalar` without a size"),
                };
            }
            Rule::struct_type => {
                ty.base = Base::Struct(
                    q.into_inner()
                        .filter(|f| f.as_rule() == Rule::field_decl)
                        .flat_map(fields)
                        .collect(),
                )
            }
            Rule::range => {
                let mut it = q.into_inner().map(text_of);
                let lo = it.next().expect("lo");
                let hi = it.next().expect("hi");
                ty.range = Some((lo, hi));
            }
            _ => {}
        }
    }
    ty
}

/// The fields one `field_decl` declares, each with the declaration's type.
fn fields(p: P<'_>) -> Vec<Field> {
    let mut it = p.into_inner();
    let Some(first) = it.next() else {
        return Vec::new();
    };
    let ty = type_spec(first);
    it.map(|q| {
        let at = q.as_span().start();
        let mut parts = q.into_inner();
        let name = parts
            .next()
            .map(|n| n.as_str().to_string())
            .unwrap_or_default();
        let dims = parts
            .filter_map(|d| d.into_inner().next().map(text_of))
            .collect();
        Field {
            ty: ty.clone(),
            name,
            dims,
            at,
        }
    })
    .collect()
}

fn param(p: P<'_>) -> Param {
    let at = p.as_span().start();
    let mut it = p.into_inner();
    let ty = type_spec(it.next().expect("type"));
    let mut reference = false;
    let mut name = String::new();
    let mut dims = Vec::new();
    for q in it {
        match q.as_rule() {
            Rule::reference => reference = true,
            Rule::ident => name = q.as_str().to_string(),
            Rule::dim => dims.push(text_of(q.into_inner().next().expect("expr"))),
            _ => {}
        }
    }
    Param {
        ty,
        reference,
        name,
        dims,
        at,
    }
}

fn declarator(p: P<'_>) -> Declarator {
    let at = p.as_span().start();
    let mut it = p.into_inner();
    let name = it.next().expect("ident").as_str().to_string();
    let mut d = Declarator {
        name,
        at,
        dims: Vec::new(),
        init: None,
    };
    for q in it {
        match q.as_rule() {
            Rule::dim => d.dims.push(text_of(q.into_inner().next().expect("expr"))),
            Rule::initialiser => d.init = Some(initialiser(q)),
            _ => {}
        }
    }
    d
}

fn initialiser(p: P<'_>) -> Init {
    let q = p.into_inner().next().expect("initialiser body");
    match q.as_rule() {
        Rule::init_list => {
            let at = q.as_span().start();
            Init::List(q.into_inner().map(initialiser).collect(), at)
        }
        _ => Init::Expr(text_of(q)),
    }
}

fn decl(p: P<'_>) -> Decl {
    let at = p.as_span().start();
    match p.as_rule() {
        Rule::typedef_decl => {
            let mut it = p.into_inner().skip(1);
            let ty = type_spec(it.next().expect("type"));
            let name = it.next().expect("ident").as_str().to_string();
            let dims = it
                .map(|q| text_of(q.into_inner().next().expect("expr")))
                .collect();
            Decl::Typedef { ty, name, dims, at }
        }
        Rule::chan_priority => {
            let list = p
                .into_inner()
                .find(|q| q.as_rule() == Rule::priority_list)
                .map_or(
                    Text {
                        text: String::new(),
                        at,
                    },
                    text_of,
                );
            Decl::ChanPriority { list, at }
        }
        Rule::dynamic_decl => {
            let name = p.into_inner().nth(1).map_or("", |q| q.as_str());
            Decl::Unsupported {
                construct: format!("a dynamic template (`dynamic {name}`)"),
                why: "clocksmith's networks have a fixed set of processes; \
                      `spawn` and `exit` have no counterpart",
                at,
            }
        }
        Rule::import_decl => {
            let lib = p.into_inner().nth(1).map_or("", |q| q.as_str());
            Decl::Unsupported {
                construct: format!("external functions: `import {lib}`"),
                why: "clocksmith evaluates only functions written in the model",
                at,
            }
        }
        Rule::function => {
            let mut it = p.into_inner();
            let returns = type_spec(it.next().expect("type"));
            let name = it.next().expect("ident").as_str().to_string();
            let mut params = Vec::new();
            let mut body = Vec::new();
            for q in it {
                match q.as_rule() {
                    Rule::param => params.push(param(q)),
                    Rule::block => body = block(q),
                    _ => {}
                }
            }
            Decl::Function {
                returns,
                name,
                params,
                body,
                at,
            }
        }
        _ => {
            let mut it = p.into_inner();
            let ty = type_spec(it.next().expect("type"));
            Decl::Vars {
                ty,
                items: it.map(declarator).collect(),
            }
        }
    }
}

fn block(p: P<'_>) -> Vec<CStmt> {
    p.into_inner().map(stmt).collect()
}

fn stmt(p: P<'_>) -> CStmt {
    let at = p.as_span().start();
    match p.as_rule() {
        Rule::block => CStmt::Block(block(p)),
        Rule::if_stmt => {
            let mut it = p.into_inner().skip(1);
            let cond = text_of(it.next().expect("cond"));
            let then = Box::new(stmt(it.next().expect("then")));
            let otherwise = it
                .next()
                .map(|e| Box::new(stmt(e.into_inner().nth(1).expect("else body"))));
            CStmt::If {
                cond,
                then,
                otherwise,
            }
        }
        Rule::for_stmt => {
            let mut it = p.into_inner().skip(1);
            let head = it.next().expect("for head");
            let body = Box::new(stmt(it.next().expect("for body")));
            match head.as_rule() {
                Rule::for_range => {
                    let mut h = head.into_inner();
                    let var = h.next().expect("var").as_str().to_string();
                    let ty = type_spec(h.next().expect("type"));
                    CStmt::ForRange { var, ty, body, at }
                }
                _ => {
                    let mut h = head.into_inner();
                    let first = h.next().expect("for variable");
                    let (declared, var) = match first.as_rule() {
                        Rule::for_typed => {
                            let mut t = first.into_inner();
                            let ty = type_spec(t.next().expect("type"));
                            (Some(ty), t.next().expect("var").as_str().to_string())
                        }
                        _ => (None, first.as_str().to_string()),
                    };
                    let init = text_of(h.next().expect("init"));
                    let more_init = h
                        .next()
                        .map_or(Vec::new(), |m| m.into_inner().map(text_of).collect());
                    let cond = text_of(h.next().expect("cond"));
                    let step = h
                        .next()
                        .map_or(Vec::new(), |m| m.into_inner().map(text_of).collect());
                    CStmt::ForC {
                        declared,
                        var,
                        init,
                        more_init,
                        cond,
                        step,
                        body,
                        at,
                    }
                }
            }
        }
        Rule::while_stmt => {
            let mut it = p.into_inner().skip(1);
            let cond = text_of(it.next().expect("while condition"));
            let body = Box::new(stmt(it.next().expect("while body")));
            CStmt::While {
                cond,
                body,
                do_while: false,
            }
        }
        Rule::do_stmt => {
            let mut it = p.into_inner().skip(1);
            let body = Box::new(stmt(it.next().expect("do body")));
            let cond = text_of(it.nth(1).expect("do condition"));
            CStmt::While {
                cond,
                body,
                do_while: true,
            }
        }
        Rule::return_stmt => CStmt::Return {
            value: p.into_inner().nth(1).map(text_of),
        },
        Rule::local_decl => {
            let mut it = p.into_inner();
            let ty = type_spec(it.next().expect("type"));
            CStmt::Local {
                ty,
                items: it.map(declarator).collect(),
            }
        }
        Rule::empty_stmt => CStmt::Empty,
        _ => CStmt::Exprs(p.into_inner().map(text_of).collect()),
    }
}
