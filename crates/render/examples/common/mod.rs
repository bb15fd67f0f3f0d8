//! Shared by the render crate's examples and tests: the GRID corpus layout, which the library
//! itself does not know (the root crate's `Corpus` gives it `FaceClip`s).

use mouthsync_render::assets::FaceClip;
use std::path::Path;

/// The clips of a corpus in the GRID layout (`video/ID.mp4`, `audio/ID.flac`).
pub fn grid_clips(corpus: &Path, ids: &[String]) -> Vec<FaceClip> {
    ids.iter()
        .map(|id| FaceClip {
            id: id.clone(),
            video: corpus.join("video").join(format!("{id}.mp4")),
            audio: corpus.join("audio").join(format!("{id}.flac")),
        })
        .collect()
}
