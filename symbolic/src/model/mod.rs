//! The network IR: what a model *is*, after names are resolved and types
//! checked. Built only through [`NetworkBuilder`], so every `Network` is valid.
//!
//! Every id is relative to one network (and [`LocationId`] and [`EdgeId`] to one
//! process of it); ids of different networks must not be mixed.

mod active_clocks;
mod build;
mod display;
mod error;
mod interval;
pub mod limits;
mod ops;
pub(crate) mod resolve;

use crate::syntax::ast::{BinOp, UnOp};
pub use active_clocks::ActiveClocks;
pub use build::{
    EdgeSpec, FunctionSpec, IntoExpr, IntoStmts, LocationSpec, NetworkBuilder, TemplateBuilder,
};
pub(crate) use display::stmts_text;
pub use display::ExprDisplay;
pub use error::ModelError;
pub(crate) use interval::binop_interval;
pub use interval::Interval;
pub use ops::{apply_binop, ArithError};

use std::fmt;

macro_rules! id_type {
    ($(#[$doc:meta])* $name:ident) => {
        $(#[$doc])*
        #[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
        #[cfg_attr(feature = "serde", derive(serde::Serialize))]
        #[cfg_attr(feature = "serde", serde(transparent))]
        pub struct $name(pub u32);

        impl $name {
            /// The id as an index into the network's table of such items.
            pub fn index(self) -> usize {
                self.0 as usize
            }
        }

        impl fmt::Display for $name {
            fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                write!(f, "{}", self.0)
            }
        }
    };
}

id_type!(
    /// A bounded integer or boolean variable (one scalar; array elements are variables too).
    VarId
);
id_type!(
    /// An array of variables.
    ArrayId
);
id_type!(
    /// A clock.
    ClockId
);
id_type!(
    /// A channel (one scalar; elements of a channel array are channels too).
    ChannelId
);
id_type!(
    /// An array of channels.
    ChannelArrayId
);
id_type!(
    /// A lookup table (constant integer array).
    TableId
);
id_type!(
    /// A function declared in the model.
    FunctionId
);
id_type!(
    /// A process: one instance of an automaton or template.
    ProcessId
);
id_type!(
    /// A location, relative to its process.
    LocationId
);
id_type!(
    /// An edge, relative to its process.
    EdgeId
);
id_type!(
    /// A slot in an evaluation frame: a `select` variable, a function
    /// parameter, a `let` or `for` local. Relative to one edge or function.
    LocalId
);

/// The type of a value.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Type {
    /// A mathematical integer (bounded where stored in a variable).
    Int,
    /// A boolean.
    Bool,
}

impl fmt::Display for Type {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Type::Int => "integer",
            Type::Bool => "boolean",
        })
    }
}

/// A named integer constant (kept for display and export; uses are folded).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Constant {
    /// Qualified name (`K`, or `P(1).K` for a template-local constant).
    pub name: String,
    /// Its value.
    pub value: i64,
}

/// A network parameter: a bounded integer fixed for a run but unknown
/// (`param K: 1..=4;`). It is stored as the variable [`Parameter::var`],
/// which no update may assign, so it keeps its value along every run; each
/// initial state fixes one value (see [`Network::valuations`]). A parameter
/// with a single value is a plain [`Constant`] instead and is not listed.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Parameter {
    /// Its name.
    pub name: String,
    /// The variable holding its value.
    pub var: VarId,
    /// Smallest value.
    pub lo: i64,
    /// Largest value (clock caps count it).
    pub hi: i64,
}

/// One value for each parameter of a network, in [`Network::parameters`]
/// order.
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct Valuation(pub Vec<i64>);

impl Valuation {
    /// The value of the `i`th parameter.
    pub fn get(&self, i: usize) -> Option<i64> {
        self.0.get(i).copied()
    }
}

impl From<Vec<i64>> for Valuation {
    fn from(v: Vec<i64>) -> Self {
        Valuation(v)
    }
}

/// A lookup table: a constant integer array.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Table {
    /// Its name.
    pub name: String,
    /// Its entries, indexed from 0.
    pub values: Vec<i64>,
}

/// A bounded integer or boolean variable.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Var {
    /// Qualified name: `x`, `P(1).k`, `req[2]`.
    pub name: String,
    /// Integer or boolean (a boolean ranges over 0..=1).
    pub ty: Type,
    /// Smallest allowed value.
    pub lo: i64,
    /// Largest allowed value.
    pub hi: i64,
    /// Initial value, within `lo..=hi`.
    pub init: i64,
    /// The process owning it, `None` for a global.
    pub owner: Option<ProcessId>,
    /// The array it is an element of, if any.
    pub array: Option<ArrayId>,
}

/// An array of variables, stored as consecutive [`VarId`]s.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Array {
    /// Qualified name.
    pub name: String,
    /// The first element; element `i` is `VarId(first.0 + i)`.
    pub first: VarId,
    /// Number of elements.
    pub len: u32,
    /// The process owning it, `None` for a global.
    pub owner: Option<ProcessId>,
}

impl Array {
    /// The element at `index`, if in bounds.
    pub fn element(&self, index: i64) -> Option<VarId> {
        (0..self.len as i64)
            .contains(&index)
            .then(|| VarId(self.first.0 + index as u32))
    }
}

/// A clock.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Clock {
    /// Qualified name.
    pub name: String,
    /// The process owning it, `None` for a global.
    pub owner: Option<ProcessId>,
    /// The largest constant the model compares it with (0 if never
    /// compared), or any clock joined to it by copies `x = y + d` is.
    /// Its value is capped at `max_constant + 1` (queries may raise the cap:
    /// [`Formula::clock_caps`](crate::ctl::Formula::clock_caps),
    /// [`ValueQuery::clock_caps`](crate::ctl::ValueQuery::clock_caps); a
    /// value query reports a clock at its cap as at least the cap).
    pub max_constant: i64,
}

/// How a channel synchronises.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct ChannelKind {
    /// A broadcast channel: one sender, every process that can receive.
    pub broadcast: bool,
    /// An urgent channel: time cannot pass while a synchronisation on it is enabled.
    pub urgent: bool,
    /// A rendezvous channel (TChecker's sync vectors of three or more
    /// processes): one sender and one receiving edge of *every* other
    /// process that may receive on it ([`Network::may_receive`]) move at
    /// once; while one of them has no ready receiving edge, the sender
    /// cannot send. `broadcast` is then ignored.
    pub rendezvous: bool,
}

impl ChannelKind {
    /// A binary, non-urgent channel.
    pub const BINARY: ChannelKind = ChannelKind {
        broadcast: false,
        urgent: false,
        rendezvous: false,
    };
    /// A broadcast, non-urgent channel.
    pub const BROADCAST: ChannelKind = ChannelKind {
        broadcast: true,
        urgent: false,
        rendezvous: false,
    };
    /// A binary urgent channel.
    pub const URGENT: ChannelKind = ChannelKind {
        broadcast: false,
        urgent: true,
        rendezvous: false,
    };
    /// A broadcast urgent channel.
    pub const URGENT_BROADCAST: ChannelKind = ChannelKind {
        broadcast: true,
        urgent: true,
        rendezvous: false,
    };
    /// A rendezvous, non-urgent channel.
    pub const RENDEZVOUS: ChannelKind = ChannelKind {
        broadcast: false,
        urgent: false,
        rendezvous: true,
    };
}

/// A channel.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Channel {
    /// Name: `step`, `go[2]`.
    pub name: String,
    /// Binary or broadcast, urgent or not.
    pub kind: ChannelKind,
    /// Its priority level (UPPAAL's `chan priority`), relative to the
    /// default level 0 of unnamed channels and internal transitions.
    pub priority: i32,
}

/// An array of channels, stored as consecutive [`ChannelId`]s.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ChannelArray {
    /// Name.
    pub name: String,
    /// The first element.
    pub first: ChannelId,
    /// Number of elements.
    pub len: u32,
}

/// Built-in functions of expressions.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Builtin {
    /// `min(a, b)`
    Min,
    /// `max(a, b)`
    Max,
    /// `abs(a)`
    Abs,
}

/// A resolved, type-checked expression.
///
/// Evaluation order is left to right; `&&`, `||`, `imply` and `?:` evaluate
/// only the operands they need (short-circuit), every other operator
/// evaluates all its operands. An evaluated operand that faults (division by
/// zero, index out of bounds) makes the whole expression fault.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub enum Expr {
    /// An integer constant (booleans are 0 and 1).
    Const(i64),
    /// A scalar variable.
    Var(VarId),
    /// An array element at a computed index.
    Elem {
        /// The array.
        array: ArrayId,
        /// The index.
        index: Box<Expr>,
    },
    /// A table entry at a computed index.
    Table {
        /// The table.
        table: TableId,
        /// The index.
        index: Box<Expr>,
    },
    /// A frame slot: select variable, parameter, local.
    Local(LocalId),
    /// A clock constraint `clock op bound`, `op` a comparison, `bound` clock-free.
    ClockCmp {
        /// The clock.
        clock: ClockId,
        /// The comparison.
        op: BinOp,
        /// The bound.
        bound: Box<Expr>,
    },
    /// In queries only: process `process` is at `location`.
    At {
        /// The process.
        process: ProcessId,
        /// The location.
        location: LocationId,
    },
    /// A unary operation.
    Unary(UnOp, Box<Expr>),
    /// A binary operation.
    Binary(BinOp, Box<Expr>, Box<Expr>),
    /// `cond ? then : otherwise`.
    Cond(Box<Expr>, Box<Expr>, Box<Expr>),
    /// `min`, `max`, `abs`.
    Builtin(Builtin, Vec<Expr>),
    /// A call of a side-effect-free declared function.
    Call {
        /// The function.
        function: FunctionId,
        /// Arguments, in order.
        args: Vec<Expr>,
    },
}

/// What an assignment writes.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub enum LValue {
    /// A scalar variable.
    Var(VarId),
    /// An array element at a computed index.
    Elem {
        /// The array.
        array: ArrayId,
        /// The index.
        index: Expr,
    },
    /// A frame slot (`let` local or parameter).
    Local(LocalId),
}

/// A resolved statement. Compound assignments are desugared (`x += e` is `x = x + e`).
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub enum Stmt {
    /// Assign a value; for a variable, the value is checked against its range.
    Assign {
        /// Where.
        target: LValue,
        /// What.
        value: Expr,
    },
    /// Reset a clock to a non-negative value (capped).
    Reset {
        /// The clock.
        clock: ClockId,
        /// The value.
        value: Expr,
    },
    /// Set a clock to another clock's value plus an offset,
    /// `clock = source + offset` (capped): TChecker's `x = y` and `x = c + y`.
    /// The offset is clock-free; a negative offset is a fault (a copy of a
    /// capped clock minus something is not known exactly). The builder gives
    /// clocks joined by copies one cap (see [`Network::unify_copy_caps`]).
    CopyClock {
        /// The clock written.
        clock: ClockId,
        /// The clock read.
        source: ClockId,
        /// What is added to `source` (`Const(0)` for a plain copy).
        offset: Expr,
    },
    /// Conditional.
    If {
        /// Condition.
        cond: Expr,
        /// Then branch.
        then: Vec<Stmt>,
        /// Else branch.
        otherwise: Vec<Stmt>,
    },
    /// `for local in lo..=hi { body }`.
    For {
        /// The loop variable's slot.
        local: LocalId,
        /// First value.
        lo: i64,
        /// Last value, inclusive.
        hi: i64,
        /// Body.
        body: Vec<Stmt>,
    },
    /// `while (cond) body`, or with `do_while` `do body while (cond)`: the
    /// condition is evaluated before each iteration (for `do … while`, from
    /// the second on) and the loop ends when it is false. Starting iteration
    /// [`MAX_LOOP_ITERATIONS`]` + 1` is a fault
    /// ([`LoopBound`](crate::semantics::FaultKind::LoopBound)), so that a
    /// loop that does not end is a model error, never a hang.
    While {
        /// The condition.
        cond: Expr,
        /// The body.
        body: Vec<Stmt>,
        /// Whether the body runs once before the first test.
        do_while: bool,
    },
    /// Call a function for its effect.
    Call {
        /// The function.
        function: FunctionId,
        /// Arguments.
        args: Vec<Expr>,
    },
    /// Return from the enclosing function.
    Return(Option<Expr>),
}

/// The most iterations a `while` or `do … while` loop may run in one
/// execution of it: starting one more is a fault
/// ([`LoopBound`](crate::semantics::FaultKind::LoopBound)).
pub const MAX_LOOP_ITERATIONS: u32 = 65_536;

/// A declared function. Its parameters occupy the first frame slots.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Function {
    /// Qualified name.
    pub name: String,
    /// Parameter names and types, in order.
    pub params: Vec<(String, Type)>,
    /// Result type; `None` for a function called only for its effect.
    pub returns: Option<Type>,
    /// Number of frame slots (parameters first, then locals).
    pub frame: usize,
    /// The body.
    pub body: Vec<Stmt>,
    /// Whether it assigns model variables or clocks (directly or by a call).
    pub writes_state: bool,
}

/// Normal, urgent or committed.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub enum LocationKind {
    /// Time may pass.
    #[default]
    Normal,
    /// Time may not pass while a process is here.
    Urgent,
    /// Time may not pass, and only transitions moving a committed process may fire.
    Committed,
}

/// A location of a process.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Location {
    /// Its name within the process.
    pub name: String,
    /// Normal, urgent or committed.
    pub kind: LocationKind,
    /// Its invariant, `None` for `true`.
    pub invariant: Option<Expr>,
    /// The clocks that do not advance while its process is here
    /// (stopwatches: UPPAAL's `x' == 0`), without repetition.
    pub stopped: Vec<ClockId>,
}

/// Direction of a synchronisation.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Direction {
    /// `c!`
    Send,
    /// `c?`
    Receive,
}

/// Which channel an edge synchronises on.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub enum ChannelRef {
    /// A fixed channel.
    Fixed(ChannelId),
    /// An element of a channel array at a computed index (evaluated in the source state).
    Indexed {
        /// The array.
        array: ChannelArrayId,
        /// The index.
        index: Expr,
    },
}

/// The synchronisation label of an edge.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct Sync {
    /// The channel.
    pub channel: ChannelRef,
    /// Send or receive.
    pub direction: Direction,
}

/// A `select` binding: the edge exists once per value of the local in `lo..=hi`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Select {
    /// Name, for display.
    pub name: String,
    /// The frame slot it occupies.
    pub local: LocalId,
    /// Smallest value.
    pub lo: i64,
    /// Largest value.
    pub hi: i64,
}

/// An edge of a process.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Edge {
    /// Source location.
    pub source: LocationId,
    /// Target location.
    pub target: LocationId,
    /// Select bindings, in order; they occupy the first frame slots.
    pub selects: Vec<Select>,
    /// The guard (`Const(1)` when absent).
    pub guard: Expr,
    /// The synchronisation, if any.
    pub sync: Option<Sync>,
    /// The update, run in order.
    pub update: Vec<Stmt>,
    /// Number of frame slots (selects first, then `let` locals).
    pub frame: usize,
}

/// A process: one instance of an automaton or template.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Process {
    /// The name queries use: `C`, `P(1)`, or an instance name.
    pub name: String,
    /// The template it instantiates.
    pub template: String,
    /// The template arguments.
    pub args: Vec<i64>,
    /// Its locations.
    pub locations: Vec<Location>,
    /// The initial locations, in location order, at least one: the process
    /// starts in any of them (one initial state each). UPPAAL's processes
    /// have one; TChecker's may have several.
    pub initial: Vec<LocationId>,
    /// Its edges.
    pub edges: Vec<Edge>,
    /// Its priority level (UPPAAL's `system A < B;`), 0 by default.
    pub priority: i32,
}

impl Process {
    /// The location named `name`.
    pub fn location_named(&self, name: &str) -> Option<LocationId> {
        self.locations
            .iter()
            .position(|l| l.name == name)
            .map(|i| LocationId(i as u32))
    }

    /// The location `id`.
    pub fn location(&self, id: LocationId) -> &Location {
        &self.locations[id.index()]
    }

    /// The first initial location (the only one, unless the process has
    /// several).
    pub fn first_initial(&self) -> LocationId {
        self.initial.first().copied().unwrap_or(LocationId(0))
    }

    /// Whether `l` is an initial location.
    pub fn is_initial(&self, l: LocationId) -> bool {
        self.initial.contains(&l)
    }
}

/// A network of timed automata, validated. See the module docs.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Network {
    pub(crate) constants: Vec<Constant>,
    pub(crate) tables: Vec<Table>,
    pub(crate) vars: Vec<Var>,
    pub(crate) arrays: Vec<Array>,
    pub(crate) clocks: Vec<Clock>,
    pub(crate) channels: Vec<Channel>,
    pub(crate) channel_arrays: Vec<ChannelArray>,
    pub(crate) functions: Vec<Function>,
    pub(crate) processes: Vec<Process>,
    pub(crate) parameters: Vec<Parameter>,
    /// The active-clock reduction, when on (see [`Network::reduce_clocks`]).
    pub(crate) reduction: Option<ActiveClocks>,
    /// Per process: names visible in its scope, used to resolve query names.
    pub(crate) scopes: Vec<resolve::Scope>,
    pub(crate) global_scope: resolve::Scope,
    /// Whether assignments convert between integers and booleans (see
    /// [`NetworkBuilder::c_conversions`]).
    pub(crate) c_conversions: bool,
}

/// A checker keeps its network in an [`Arc`](std::sync::Arc): given a
/// reference, it keeps a copy.
impl From<&Network> for std::sync::Arc<Network> {
    fn from(net: &Network) -> Self {
        std::sync::Arc::new(net.clone())
    }
}

impl Network {
    /// Named constants, in declaration order.
    pub fn constants(&self) -> &[Constant] {
        &self.constants
    }
    /// Network parameters (with more than one value), in declaration order.
    pub fn parameters(&self) -> &[Parameter] {
        &self.parameters
    }
    /// Whether `v` holds a parameter.
    pub fn is_parameter(&self, v: VarId) -> bool {
        self.parameters.iter().any(|p| p.var == v)
    }
    /// Every valuation of the parameters, in lexicographic order (one, the
    /// empty valuation, for a network without parameters).
    pub fn valuations(&self) -> Vec<Valuation> {
        let mut all = vec![Vec::new()];
        for p in &self.parameters {
            all = all
                .into_iter()
                .flat_map(|prefix| {
                    (p.lo..=p.hi).map(move |v| {
                        let mut next = prefix.clone();
                        next.push(v);
                        next
                    })
                })
                .collect();
        }
        all.into_iter().map(Valuation).collect()
    }
    /// The number of valuations: the product of the parameters' range sizes.
    pub fn valuation_count(&self) -> u128 {
        self.parameters
            .iter()
            .map(|p| (p.hi - p.lo + 1) as u128)
            .product()
    }
    /// The number of initial states: one per valuation and choice of an
    /// initial location for each process.
    pub fn initial_state_count(&self) -> u128 {
        self.processes
            .iter()
            .map(|p| p.initial.len() as u128)
            .fold(self.valuation_count(), u128::saturating_mul)
    }
    /// Whether `v` gives each parameter a value within its range.
    pub fn is_valuation(&self, v: &Valuation) -> bool {
        v.0.len() == self.parameters.len()
            && self
                .parameters
                .iter()
                .zip(&v.0)
                .all(|(p, x)| (p.lo..=p.hi).contains(x))
    }
    /// This network with every parameter fixed at its value in `v`: each
    /// parameter's variable gets the single value, the parameter list is
    /// empty, and everything else (the clock caps included, computed for
    /// the parameters' largest values) stays as it is. The fixed networks
    /// of all valuations together have exactly the runs of this one.
    ///
    /// # Errors
    /// [`ModelError::BadValuation`] if `v` is not a valuation of this network.
    pub fn with_valuation(&self, v: &Valuation) -> Result<Network, ModelError> {
        if !self.is_valuation(v) {
            return Err(ModelError::BadValuation {
                valuation: v.0.clone(),
                parameters: self
                    .parameters
                    .iter()
                    .map(|p| format!("{}: {}..={}", p.name, p.lo, p.hi))
                    .collect::<Vec<_>>()
                    .join(", "),
            });
        }
        let mut net = self.clone();
        for (p, &x) in self.parameters.iter().zip(&v.0) {
            let var = &mut net.vars[p.var.index()];
            var.lo = x;
            var.hi = x;
            var.init = x;
        }
        net.parameters.clear();
        Ok(net)
    }
    /// This network with the active-clock reduction (see [`ActiveClocks`]):
    /// every clock that is dead where its process is is held at 0. The
    /// clocks in `keep` — those a query reads — are never held. Queries
    /// must not read other clocks, so this is not public: users ask for it
    /// with [`crate::check::Options::active_clocks`], which keeps each
    /// query's clocks.
    pub(crate) fn reduce_clocks(&self, keep: &std::collections::BTreeSet<ClockId>) -> Network {
        let mut net = self.clone();
        net.reduction = None;
        let a = ActiveClocks::analyse(&net, keep);
        net.reduction = (!a.is_empty()).then_some(a);
        net
    }
    /// Whether some channel or process has a priority level of its own
    /// (see [`Network::priority`]).
    pub fn has_priorities(&self) -> bool {
        self.channels.iter().any(|c| c.priority != 0)
            || self.processes.iter().any(|p| p.priority != 0)
    }
    /// The priority of an action transition on `channel` (`None`:
    /// internal) with the given participants, UPPAAL's: the channel's level
    /// first, then the highest level of a participating process. A
    /// transition is blocked while one of higher priority is enabled.
    pub fn priority(
        &self,
        channel: Option<ChannelId>,
        participants: impl IntoIterator<Item = ProcessId>,
    ) -> (i32, i32) {
        let chan = channel.map_or(0, |c| self.channel(c).priority);
        let proc = participants
            .into_iter()
            .map(|p| self.process(p).priority)
            .max()
            .unwrap_or(0);
        (chan, proc)
    }
    /// Whether some location stops a clock (the network has stopwatches).
    pub fn has_stopwatches(&self) -> bool {
        self.processes
            .iter()
            .any(|p| p.locations.iter().any(|l| !l.stopped.is_empty()))
    }
    /// The active-clock reduction in force, if any.
    pub fn reduction(&self) -> Option<&ActiveClocks> {
        self.reduction.as_ref()
    }
    /// The clocks held at 0 while process `p` is at location `l` (none
    /// without the reduction).
    pub fn held_clocks(&self, p: ProcessId, l: LocationId) -> &[ClockId] {
        self.reduction.as_ref().map_or(&[], |a| a.dead_at(p, l))
    }
    /// Lookup tables.
    pub fn tables(&self) -> &[Table] {
        &self.tables
    }
    /// The table `id`.
    pub fn table(&self, id: TableId) -> &Table {
        &self.tables[id.index()]
    }
    /// All scalar variables (array elements included), globals first.
    pub fn vars(&self) -> &[Var] {
        &self.vars
    }
    /// The variable `id`.
    pub fn var(&self, id: VarId) -> &Var {
        &self.vars[id.index()]
    }
    /// Arrays of variables.
    pub fn arrays(&self) -> &[Array] {
        &self.arrays
    }
    /// The array `id`.
    pub fn array(&self, id: ArrayId) -> &Array {
        &self.arrays[id.index()]
    }
    /// Clocks.
    pub fn clocks(&self) -> &[Clock] {
        &self.clocks
    }
    /// The clock `id`.
    pub fn clock(&self, id: ClockId) -> &Clock {
        &self.clocks[id.index()]
    }
    /// Channels (elements of channel arrays included).
    pub fn channels(&self) -> &[Channel] {
        &self.channels
    }
    /// The channel `id`.
    pub fn channel(&self, id: ChannelId) -> &Channel {
        &self.channels[id.index()]
    }
    /// Channel arrays.
    pub fn channel_arrays(&self) -> &[ChannelArray] {
        &self.channel_arrays
    }
    /// The channel array `id`.
    pub fn channel_array(&self, id: ChannelArrayId) -> &ChannelArray {
        &self.channel_arrays[id.index()]
    }
    /// Declared functions.
    pub fn functions(&self) -> &[Function] {
        &self.functions
    }
    /// The function `id`.
    pub fn function(&self, id: FunctionId) -> &Function {
        &self.functions[id.index()]
    }
    /// Processes, in system order.
    pub fn processes(&self) -> &[Process] {
        &self.processes
    }
    /// The process `id`.
    pub fn process(&self, id: ProcessId) -> &Process {
        &self.processes[id.index()]
    }
    /// The process a query calls `name`: its instance name, or `Template(args)`
    /// with literal arguments.
    pub fn process_named(&self, name: &crate::syntax::ast::ProcRef) -> Option<ProcessId> {
        let by_instance = || {
            self.processes.iter().position(|p| {
                let args = || {
                    p.args.len() == name.args.len()
                        && p.args
                            .iter()
                            .zip(&name.args)
                            .all(|(a, b)| *b == crate::syntax::ast::Expr::Int(*a))
                };
                (name.args.is_empty() && p.name == name.name) || (p.template == name.name && args())
            })
        };
        by_instance().map(|i| ProcessId(i as u32))
    }
    /// Ids of all processes.
    pub fn process_ids(&self) -> impl Iterator<Item = ProcessId> {
        (0..self.processes.len() as u32).map(ProcessId)
    }
    /// The variable named `name` (qualified, as in [`Var::name`]).
    pub fn var_named(&self, name: &str) -> Option<VarId> {
        self.vars
            .iter()
            .position(|v| v.name == name)
            .map(|i| VarId(i as u32))
    }
    /// Whether process `p` has an edge that may receive on channel `c`:
    /// one receiving on `c` itself or on an element of the channel array
    /// holding `c` (whatever its index). These processes take part in every
    /// synchronisation on a rendezvous channel `c` (but the sender).
    pub fn may_receive(&self, p: ProcessId, c: ChannelId) -> bool {
        let in_array = |a: ChannelArrayId| {
            let arr = self.channel_array(a);
            (arr.first.0..arr.first.0 + arr.len).contains(&c.0)
        };
        self.process(p).edges.iter().any(|e| match &e.sync {
            Some(Sync {
                channel,
                direction: Direction::Receive,
            }) => match channel {
                ChannelRef::Fixed(d) => *d == c,
                ChannelRef::Indexed { array, .. } => in_array(*array),
            },
            _ => false,
        })
    }
    /// The clock named `name` (qualified, as in [`Clock::name`]).
    pub fn clock_named(&self, name: &str) -> Option<ClockId> {
        self.clocks
            .iter()
            .position(|c| c.name == name)
            .map(|i| ClockId(i as u32))
    }

    /// Clock caps (indexed by clock) made equal within each group of clocks
    /// joined by copies (`x = y + d`): each becomes the largest cap of its
    /// group. Copying is exact only so: a capped source stands for every
    /// value from its cap up, and `min(y + d, cap)` is the same for all of
    /// them exactly when the target's cap is at most the source's (with
    /// `d >= 0`). Every engine applies this to the caps it is given, so
    /// they all use the same caps.
    pub fn unify_copy_caps(&self, mut caps: Vec<i64>) -> Vec<i64> {
        let groups = self.clock_copy_groups();
        let mut top = vec![i64::MIN; self.clocks.len()];
        for (c, &g) in groups.iter().enumerate() {
            if let Some(&cap) = caps.get(c) {
                top[g] = top[g].max(cap);
            }
        }
        for (c, cap) in caps.iter_mut().enumerate() {
            if let Some(&g) = groups.get(c) {
                *cap = (*cap).max(top[g]);
            }
        }
        caps
    }

    /// For each clock, the least clock index of its group of clocks joined
    /// by copies (`x = y + d` in an update or a function).
    pub(crate) fn clock_copy_groups(&self) -> Vec<usize> {
        let mut parent: Vec<usize> = (0..self.clocks.len()).collect();
        fn root(parent: &mut [usize], mut c: usize) -> usize {
            while parent[c] != c {
                parent[c] = parent[parent[c]];
                c = parent[c];
            }
            c
        }
        let mut join = |a: ClockId, b: ClockId| {
            let (ra, rb) = (root(&mut parent, a.index()), root(&mut parent, b.index()));
            parent[ra.max(rb)] = ra.min(rb);
        };
        let mut visit = |stmts: &[Stmt]| {
            for s in stmts {
                s.visit_stmts(&mut |s| {
                    if let Stmt::CopyClock { clock, source, .. } = s {
                        join(*clock, *source);
                    }
                });
            }
        };
        for p in &self.processes {
            for e in &p.edges {
                visit(&e.update);
            }
        }
        for f in &self.functions {
            visit(&f.body);
        }
        (0..parent.len()).map(|c| root(&mut parent, c)).collect()
    }

    /// The clock constraints of the model written with a strict comparison
    /// (`<`, `>`) or `!=`: where they exist, digital clocks decide the model in
    /// integer time only (see the crate docs). Each item names where it is.
    pub fn strict_constraints(&self) -> Vec<String> {
        let mut out = Vec::new();
        let mut visit = |place: String, e: &Expr| {
            e.visit(&mut |sub| {
                if let Expr::ClockCmp { clock, op, .. } = sub {
                    if matches!(op, BinOp::Lt | BinOp::Gt | BinOp::Ne) {
                        out.push(format!(
                            "{place}: {} {} ...",
                            self.clock(*clock).name,
                            op.symbol()
                        ));
                    }
                }
            })
        };
        for p in &self.processes {
            for l in &p.locations {
                if let Some(inv) = &l.invariant {
                    visit(format!("invariant of {}.{}", p.name, l.name), inv);
                }
            }
            for e in &p.edges {
                let place = format!(
                    "guard of {}: {} -> {}",
                    p.name,
                    p.location(e.source).name,
                    p.location(e.target).name
                );
                visit(place, &e.guard);
            }
        }
        out
    }
}

impl Expr {
    /// The constant `true`.
    pub const TRUE: Expr = Expr::Const(1);

    /// Calls `f` on this expression and every subexpression, outermost first.
    pub fn visit(&self, f: &mut impl FnMut(&Expr)) {
        f(self);
        match self {
            Expr::Const(_) | Expr::Var(_) | Expr::Local(_) | Expr::At { .. } => {}
            Expr::Elem { index, .. } | Expr::Table { index, .. } => index.visit(f),
            Expr::ClockCmp { bound, .. } => bound.visit(f),
            Expr::Unary(_, a) => a.visit(f),
            Expr::Binary(_, a, b) => {
                a.visit(f);
                b.visit(f);
            }
            Expr::Cond(c, a, b) => {
                c.visit(f);
                a.visit(f);
                b.visit(f);
            }
            Expr::Builtin(_, args) | Expr::Call { args, .. } => {
                args.iter().for_each(|a| a.visit(f))
            }
        }
    }

    /// Whether the expression is the constant `true`.
    pub fn is_true(&self) -> bool {
        matches!(self, Expr::Const(1))
    }
}

impl Stmt {
    /// Calls `f` on this statement and every nested statement, outermost
    /// first (not descending into called functions).
    pub fn visit_stmts(&self, f: &mut impl FnMut(&Stmt)) {
        f(self);
        match self {
            Stmt::If {
                then, otherwise, ..
            } => then.iter().chain(otherwise).for_each(|s| s.visit_stmts(f)),
            Stmt::For { body, .. } | Stmt::While { body, .. } => {
                body.iter().for_each(|s| s.visit_stmts(f))
            }
            Stmt::Assign { .. }
            | Stmt::Reset { .. }
            | Stmt::CopyClock { .. }
            | Stmt::Call { .. }
            | Stmt::Return(_) => {}
        }
    }

    /// Calls `f` on every expression of this statement and its sub-statements
    /// (not descending into called functions).
    pub fn visit_exprs(&self, f: &mut impl FnMut(&Expr)) {
        match self {
            Stmt::Assign { target, value } => {
                if let LValue::Elem { index, .. } = target {
                    index.visit(f);
                }
                value.visit(f);
            }
            Stmt::Reset { value, .. } => value.visit(f),
            Stmt::CopyClock { offset, .. } => offset.visit(f),
            Stmt::If {
                cond,
                then,
                otherwise,
            } => {
                cond.visit(f);
                then.iter().chain(otherwise).for_each(|s| s.visit_exprs(f));
            }
            Stmt::For { body, .. } => body.iter().for_each(|s| s.visit_exprs(f)),
            Stmt::While { cond, body, .. } => {
                cond.visit(f);
                body.iter().for_each(|s| s.visit_exprs(f));
            }
            Stmt::Call { args, .. } => args.iter().for_each(|a| a.visit(f)),
            Stmt::Return(e) => {
                if let Some(e) = e {
                    e.visit(f);
                }
            }
        }
    }
}
