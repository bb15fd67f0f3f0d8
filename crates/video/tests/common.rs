//! Shared helpers for the integration tests (included with `mod common;`).
#![allow(dead_code)]

use std::path::PathBuf;

/// The shared corpus directory (`.../shared/corpus/grid-s1`), if present: from
/// `MOUTHSYNC_SHARED` (the `shared` dir itself or the corpus dir), or `../shared` beside
/// an ancestor of this crate.
pub fn corpus_dir() -> Option<PathBuf> {
    if let Ok(s) = std::env::var("MOUTHSYNC_SHARED") {
        let p = PathBuf::from(s);
        for cand in [p.join("corpus/grid-s1"), p.clone()] {
            if cand.join("ids.txt").is_file() {
                return Some(cand);
            }
        }
    }
    let here = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    here.ancestors()
        .map(|p| p.join("../shared/corpus/grid-s1"))
        .find(|p| p.join("ids.txt").is_file())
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

/// A fresh, unique scratch directory under the system temp dir.
pub fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("mouthsync-video-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&d).expect("create scratch dir");
    d
}
