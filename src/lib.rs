//! mouthsync: speech in, a talking face whose mouth moves with the words out.
//!
//! An implementation of Xie & Liu, "Realistic Mouth-Synching for Speech-Driven Talking Face
//! Using Articulatory Modelling" (IEEE Trans. Multimedia, 2007), built as HTK is: one module
//! per pipeline stage, typed data between stages. See `docs/architecture.md`.

pub mod aligner;
pub mod animate;
pub mod baseline;
pub mod blob;
pub mod bundled;
pub mod corpus;
pub mod cross_fit;
pub mod dataset;
pub mod eigenlip;
pub mod error;
pub mod eval;
pub mod experiment;
pub mod labels;
pub mod lexicon;
pub mod lipsync;
pub mod model;
pub mod phones;
pub mod plot;
pub mod prepare;
pub mod speaker;
pub mod store;
pub mod study;
pub mod synth;
pub mod trajectory;

pub use error::{Error, Result};
