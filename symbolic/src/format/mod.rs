//! Model files of other tools: read UPPAAL and TChecker models, write UPPAAL,
//! TChecker and NuSMV ones.
//!
//! Each format is one submodule and a thin layer over the builder API
//! ([`NetworkBuilder`](crate::model::NetworkBuilder)) and the IR: importers
//! produce builder calls, so an imported model is checked by the same
//! validation as one written in Rust; exporters read a built [`Network`].
//! Nothing a format cannot say is approximated: an importer rejects a
//! construct clocksmith does not support, naming it and its line, and an
//! exporter rejects a network or query the target cannot express.

pub mod uppaal;

use crate::model::{ModelError, Network};
use thiserror::Error;

/// A model read from a file: the network and the queries that came with it.
#[derive(Clone, Debug)]
pub struct Model {
    /// The network.
    pub network: Network,
    /// The file's queries, in order (UPPAAL's `<queries>`; empty where the
    /// format has none).
    pub queries: Vec<FileQuery>,
}

/// A query stored in a model file.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct FileQuery {
    /// The query text, in clocksmith's query language.
    pub text: String,
    /// The comment stored with it, if any.
    pub comment: Option<String>,
    /// The line of the file it starts on.
    pub line: usize,
}

/// Why a model file could not be read. Every variant carries the 1-based
/// line of the file it is about.
#[derive(Clone, Debug, PartialEq, Eq, Error)]
#[non_exhaustive]
pub enum ImportError {
    /// The file is not well formed (XML, or the format's own syntax).
    #[error("line {line}, column {column}: {message}")]
    Syntax {
        /// 1-based line.
        line: usize,
        /// 1-based column.
        column: usize,
        /// What is wrong.
        message: String,
    },
    /// A construct of the format that clocksmith does not support.
    #[error("line {line}: {construct} is not supported: {why}")]
    Unsupported {
        /// 1-based line.
        line: usize,
        /// The construct, as the format calls it.
        construct: String,
        /// Why, and what to do instead where there is something.
        why: String,
    },
    /// The model is well formed but wrong: an unknown name, a type error, an
    /// empty range, …
    #[error("line {line}: {error}")]
    Model {
        /// 1-based line of the declaration the error is about.
        line: usize,
        /// The builder's error.
        error: ModelError,
    },
}

/// Why a network or a query could not be written in a format.
#[derive(Clone, Debug, PartialEq, Eq, Error)]
#[non_exhaustive]
pub enum ExportError {
    /// The network uses something the target format cannot express.
    #[error("{format} cannot express {what}")]
    Unsupported {
        /// The target format.
        format: &'static str,
        /// What cannot be expressed, naming the declaration.
        what: String,
    },
}

pub mod tchecker;
