//! Helpers shared by the integration tests: locating the shared corpus and the feature store.
#![allow(dead_code)]

use std::path::PathBuf;

/// The shared directory (`MOUTHSYNC_SHARED`, or `shared/` beside an ancestor of the crate).
pub fn shared_dir() -> Option<PathBuf> {
    if let Ok(dir) = std::env::var("MOUTHSYNC_SHARED") {
        let p = PathBuf::from(dir);
        if p.join("corpus/grid-s1/ids.txt").exists() {
            return Some(p);
        }
    }
    let manifest = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    manifest
        .ancestors()
        .map(|p| p.join("../shared"))
        .find(|p| p.join("corpus/grid-s1/ids.txt").exists())
}

/// The GRID corpus directory, if present.
pub fn corpus_dir() -> Option<PathBuf> {
    shared_dir().map(|s| s.join("corpus/grid-s1"))
}

/// The lexicon file, if present.
pub fn lexicon_path() -> Option<PathBuf> {
    shared_dir()
        .map(|s| s.join("lexicon/cmudict.dict"))
        .filter(|p| p.exists())
}

/// The prepared feature store (`MOUTHSYNC_STORE`, default `/work/store`), if present.
pub fn store_dir() -> Option<PathBuf> {
    let p =
        PathBuf::from(std::env::var("MOUTHSYNC_STORE").unwrap_or_else(|_| "/work/store".into()));
    p.join("labels").is_dir().then_some(p)
}

/// Postcard `train.bin` / `dev.bin` directory (`MOUTHSYNC_AVDATA`, default `/work/avdata`).
pub fn avdata_dir() -> Option<PathBuf> {
    let p =
        PathBuf::from(std::env::var("MOUTHSYNC_AVDATA").unwrap_or_else(|_| "/work/avdata".into()));
    p.join("dev.bin").is_file().then_some(p)
}
