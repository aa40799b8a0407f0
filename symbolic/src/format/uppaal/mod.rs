//! UPPAAL's XML model files: [`import`] reads one into a
//! [`Model`](crate::format::Model), [`export`] writes any
//! [`Network`](crate::model::Network) without parameters as one (a network
//! with parameters has one initial state per valuation, an UPPAAL system a
//! single one: export a valuation).
//!
//! See `docs/uppaal.md` for what is read, how names and ranges map and what
//! is rejected. In short: a file is read into builder calls, so an imported
//! model is validated like one written in Rust, and every error carries the
//! line of the XML file it is about. A plain `int` has UPPAAL's default
//! range `-32768..=32767`.
//!
//! ```
//! use clocksmith_symbolic::format::uppaal;
//! use clocksmith_symbolic::explicit::ExplicitChecker;
//! use clocksmith_symbolic::check::Checker;
//!
//! let xml = r#"<nta>
//!   <declaration>int[0,3] n;</declaration>
//!   <template><name>P</name>
//!     <declaration>clock x;</declaration>
//!     <location id="a"><name>A</name><label kind="invariant">x &lt;= 2</label></location>
//!     <init ref="a"/>
//!     <transition><source ref="a"/><target ref="a"/>
//!       <label kind="guard">x == 2 &amp;&amp; n &lt; 3</label>
//!       <label kind="assignment">x = 0, n++</label></transition>
//!   </template>
//!   <system>system P;</system>
//!   <queries><query><formula>E&lt;&gt; n == 3</formula><comment>n counts up</comment></query></queries>
//! </nta>"#;
//! let model = uppaal::import(xml).unwrap();
//! let mut checker = ExplicitChecker::new(&model.network).unwrap();
//! assert!(checker.check(&model.queries[0].text).unwrap().holds());
//!
//! // And back: the exported file reads in as the same network.
//! let again = uppaal::import(&uppaal::export(&model.network, &["E<> n == 3"]).unwrap()).unwrap();
//! assert_eq!(again.queries[0].text, "E<> n == 3");
//! ```

mod declarations;
mod export;
// Shared with the drawings' SVG.
#[cfg(feature = "draw")]
pub(crate) use export::escape as xml_escape;
mod import;

pub use export::export;
pub use import::import;
