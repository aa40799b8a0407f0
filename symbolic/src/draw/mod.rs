//! Pictures (feature `draw`): the automata of a network, a trace as a
//! timeline, and a static HTML report with both.
//!
//! - [`Network::to_svg`]: every process's automaton, laid out by layout-rs
//!   (a Graphviz-dot-style layered layout): locations with their names,
//!   invariants and kinds (urgent `U`, committed `C`, the initial location
//!   with a thick border), edges labelled with select, guard (green), sync
//!   (teal) and update (blue), as UPPAAL's editor shows them.
//! - [`Trace::to_svg`]: a timeline, one column per action and one per run
//!   of ticks (the elapsed time on top): one lane per process showing its
//!   location, the synchronisations between lanes as arrows sender →
//!   receivers (a message-sequence chart, as in UPPAAL's simulator), and
//!   each variable as a step plot below. A lasso's repeating part is shaded.
//! - [`report`]: one self-contained HTML page (no server, no network): the
//!   verdict table, the automata, and per trace an interactive
//!   step-through (buttons, arrow keys, or `#t=TRACE&s=STEP` in the address)
//!   that highlights the current state in the automata and the timeline.
//!
//! ```
//! use clocksmith_symbolic::model::{ChannelKind, NetworkBuilder};
//! let mut b = NetworkBuilder::new();
//! let lamp = b.automaton("Lamp");
//! lamp.clock("y");
//! lamp.location("Off").initial();
//! lamp.location("On").invariant("y <= 3");
//! lamp.edge("Off", "On").update("y = 0");
//! lamp.edge("On", "Off").guard("y >= 2");
//! let net = b.build()?;
//! let svg = net.to_svg()?;
//! assert!(svg.contains("y &lt;= 3") && svg.contains("y &gt;= 2"));
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

mod labels;
mod network;
mod report;
mod svg;
mod timeline;

pub use report::{report, ReportQuery};

use crate::model::Network;
use crate::semantics::Trace;

/// Why a picture could not be drawn.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[non_exhaustive]
pub enum DrawError {
    /// The layout library failed on a process's automaton.
    #[error("the layout of process `{process}` failed; its automaton cannot be drawn")]
    Layout {
        /// The process.
        process: String,
    },
}

impl Network {
    /// Every automaton of this network as one SVG picture, one drawing per
    /// process (see the [module docs](crate::draw)).
    pub fn to_svg(&self) -> Result<String, DrawError> {
        network::network_svg(self)
    }
}

impl Trace {
    /// This trace as an SVG timeline with `net`'s names (see the
    /// [module docs](crate::draw)).
    pub fn to_svg(&self, net: &Network) -> String {
        timeline::timeline_svg(self, net)
    }
}
