//! mouthsync: speech in, a talking face whose mouth moves with the words out.
//!
//! An implementation of Xie & Liu, "Realistic Mouth-Synching for Speech-Driven Talking Face
//! Using Articulatory Modelling" (IEEE Trans. Multimedia, 2007), built as HTK is: one module
//! per pipeline stage, typed data between stages. See `docs/architecture.md`.
//!
//! This package is the `mouthsync` binary; its library is the three products under one name:
//! the lip-sync library (`mouthsync-lipsync`), the face (`mouthsync-face`) and the lab
//! (`mouthsync-lab`).

pub use mouthsync_face::{
    animate, animator, bundled, eigenlip, error, input, model, surround, synth, trajectory,
};
pub use mouthsync_face::{Error, Result};
pub use mouthsync_lab::{
    corpus, cross_fit, cue_eval, dataset, eval, experiment, labels, plot, prepare, store, study,
    timit_bench,
};
pub use mouthsync_lipsync as lipsync;
pub use mouthsync_lipsync::{aligner, blob, lexicon, phones, speaker};
pub use mouthsync_models::baseline;
