//! Where the tests of every mouthsync crate find the shared data (a dev-dependency only): the
//! `shared` directory beside the checkout — the GRID corpus, timit-dev, the other faces, the
//! lexicon — or `$MOUTHSYNC_SHARED`. A test that needs it panics, saying what is missing,
//! when it is absent: no test passes without its data.
//!
//! ```
//! let grid = mouthsync_testdata::grid_dir();
//! assert!(grid.join("ids.txt").is_file());
//! assert_eq!(grid.parent(), Some(mouthsync_testdata::corpus_dir().as_path()));
//! ```
#![forbid(unsafe_code)]

use std::path::{Path, PathBuf};

/// The file whose presence marks the shared directory.
const MARK: &str = "corpus/grid-s1/ids.txt";

/// The shared directory: `$MOUTHSYNC_SHARED` (which must hold the corpus), else `../shared`
/// beside the nearest ancestor of the workspace that has it.
pub fn shared_dir() -> PathBuf {
    if let Ok(dir) = std::env::var("MOUTHSYNC_SHARED") {
        let p = PathBuf::from(&dir);
        assert!(
            p.join(MARK).is_file(),
            "MOUTHSYNC_SHARED={dir} has no {MARK}"
        );
        return p;
    }
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .ancestors()
        .map(|a| a.join("../shared"))
        .find(|p| p.join(MARK).is_file())
        .expect(
            "the shared GRID corpus is missing: no ../shared/corpus/grid-s1/ids.txt beside the \
             checkout (or set MOUTHSYNC_SHARED)",
        )
}

/// `shared/corpus`: GRID s1, timit-dev, the other GRID faces.
pub fn corpus_dir() -> PathBuf {
    shared_dir().join("corpus")
}

/// `shared/corpus/grid-s1`.
pub fn grid_dir() -> PathBuf {
    corpus_dir().join("grid-s1")
}
