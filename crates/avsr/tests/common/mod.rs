//! Helpers shared by the integration tests: locating the shared corpus and lexicon.
#![allow(dead_code)]

pub use mouthsync_testdata::shared_dir;
use std::path::PathBuf;

/// The GRID corpus directory.
pub fn corpus_dir() -> PathBuf {
    shared_dir().join("corpus/grid-s1")
}

/// The shared CMUdict file (panics, naming it, when it is absent).
pub fn lexicon_path() -> PathBuf {
    let p = shared_dir().join("lexicon/cmudict.dict");
    assert!(p.exists(), "the lexicon {} is missing", p.display());
    p
}
