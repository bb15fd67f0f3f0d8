//! mouthsync: speech in, a talking face whose mouth moves with the words out.
//!
//! An implementation of Xie & Liu, "Realistic Mouth-Synching for Speech-Driven Talking Face
//! Using Articulatory Modelling" (IEEE Trans. Multimedia, 2007), built as HTK is: one module
//! per pipeline stage, typed data between stages. See `docs/architecture.md`.

pub mod animate;
pub mod bundled;
pub mod corpus;
pub mod cross_fit;
pub mod cue_eval;
pub mod dataset;
pub mod eigenlip;
pub mod error;
pub mod eval;
pub mod experiment;
pub mod labels;
pub mod model;
pub mod plot;
pub mod prepare;
pub mod store;
pub mod study;
pub mod synth;
pub mod timit_bench;
pub mod trajectory;

pub use error::{Error, Result};

// The lip-sync library's modules, under the names the rest of the package uses.
pub use mouthsync_lipsync as lipsync;
pub use mouthsync_lipsync::{aligner, blob, lexicon, phones, speaker};
pub use mouthsync_models::baseline;
