//! The paper's reproduction on GRID: corpus layout ([`corpus`]), preparation into a feature
//! store ([`prepare`], [`store`], [`dataset`]), training ([`experiment`]), PNME and its paired
//! intervals ([`eval`], [`cross_fit`]), the cue evaluations ([`cue_eval`], [`timit_bench`]),
//! plots ([`plot`]) and the viewer study ([`study`]). Errors are the lab's own ([`Error`],
//! which keeps the face's and the lower crates' as their source), the study's its own.

#![forbid(unsafe_code)]

pub mod corpus;
pub mod cross_fit;
pub mod cue_eval;
pub mod dataset;
pub mod error;
pub mod eval;
pub mod experiment;
pub mod labels;
pub mod plot;
pub mod prepare;
pub mod store;
pub mod study;
pub mod timit_bench;

pub use error::{Error, Result};
