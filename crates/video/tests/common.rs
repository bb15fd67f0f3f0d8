//! Shared helpers for the integration tests (included with `mod common;`).
#![allow(dead_code)]

use std::path::PathBuf;

/// The shared corpus directory (`.../shared/corpus/grid-s1`): from `MOUTHSYNC_SHARED` (the
/// `shared` dir itself or the corpus dir), or `../shared` beside an ancestor of this crate.
/// Panics, saying what is missing, when it is absent: no test passes without its data.
pub fn corpus_dir() -> PathBuf {
    if let Ok(s) = std::env::var("MOUTHSYNC_SHARED") {
        let p = PathBuf::from(&s);
        for cand in [p.join("corpus/grid-s1"), p.clone()] {
            if cand.join("ids.txt").is_file() {
                return cand;
            }
        }
        panic!("MOUTHSYNC_SHARED={s} has no corpus/grid-s1/ids.txt");
    }
    let here = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    here.ancestors()
        .map(|p| p.join("../shared/corpus/grid-s1"))
        .find(|p| p.join("ids.txt").is_file())
        .expect(
            "the shared GRID corpus is missing: no ../shared/corpus/grid-s1/ids.txt beside the \
             checkout (or set MOUTHSYNC_SHARED)",
        )
}

/// Clip ids in corpus order.
pub fn ids(dir: &std::path::Path) -> Vec<String> {
    std::fs::read_to_string(dir.join("ids.txt"))
        .unwrap_or_default()
        .lines()
        .map(str::trim)
        .filter(|s| !s.is_empty())
        .map(String::from)
        .collect()
}

/// A fresh, unique scratch directory under the system temp dir, removed when dropped.
pub fn scratch(name: &str) -> Scratch {
    let d = std::env::temp_dir().join(format!("mouthsync-video-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&d).expect("create scratch dir");
    Scratch(d)
}

/// A scratch directory that removes itself.
pub struct Scratch(PathBuf);

impl std::ops::Deref for Scratch {
    type Target = std::path::Path;
    fn deref(&self) -> &std::path::Path {
        &self.0
    }
}

impl Drop for Scratch {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}
