//! A corpus in the GRID layout: `ids.txt`, `audio/ID.*`, `video/ID.mp4`, `align/ID.align`
//! (`start end word` in 1/25000 s; `sil` silence, `sp` short pause).

use crate::error::{Error, Result};
use mouthsync_render::assets::FaceClip;

pub use mouthsync_data::align::{parse_alignment, read_alignment, spoken_words, AlignedWord};
pub use mouthsync_data::corpus::{is_dev, Corpus, UtteranceFiles, AUDIO_EXTENSIONS};
pub use mouthsync_data::{ALIGN_UNITS_PER_SECOND, FRAME_RATE};

/// The clips of `ids` a face can be built from: each one's video and its audio in any of the
/// formats [`Corpus::files`] accepts.
///
/// # Errors
/// An id with no audio file.
pub fn face_clips(corpus: &Corpus, ids: &[String]) -> Result<Vec<FaceClip>> {
    ids.iter()
        .map(|id| {
            let f = corpus.files(id);
            let audio = f.audio.ok_or_else(|| {
                Error::invalid(format!(
                    "{id}: no audio file in {}",
                    corpus.root.join("audio").display()
                ))
            })?;
            Ok(FaceClip {
                id: f.id,
                video: f.video,
                audio,
            })
        })
        .collect()
}
