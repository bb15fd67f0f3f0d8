//! Helpers shared by the integration tests: locating the shared corpus and lexicon.
#![allow(dead_code)]

use std::path::PathBuf;

/// The shared directory (`MOUTHSYNC_SHARED`, or `shared/` beside an ancestor of the crate).
/// Panics, saying what is missing, when it is absent: no test passes without its data.
pub fn shared_dir() -> PathBuf {
    if let Ok(dir) = std::env::var("MOUTHSYNC_SHARED") {
        let p = PathBuf::from(&dir);
        assert!(
            p.join("corpus/grid-s1/ids.txt").exists(),
            "MOUTHSYNC_SHARED={dir} has no corpus/grid-s1/ids.txt"
        );
        return p;
    }
    let manifest = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    manifest
        .ancestors()
        .map(|p| p.join("../shared"))
        .find(|p| p.join("corpus/grid-s1/ids.txt").exists())
        .expect(
            "the shared GRID corpus is missing: no ../shared/corpus/grid-s1/ids.txt beside the \
             checkout (or set MOUTHSYNC_SHARED)",
        )
}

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
