//! From the feature store to the models' training data ([`AvUtterance`]).

use crate::error::{Error, Result};
use crate::labels::frame_states;
use crate::store::FeatureStore;
use mouthsync_models::data::{AvUtterance, AUDIO_DIM, VISUAL_DIM};
use rayon::prelude::*;

/// Loads one utterance: audio, visual parameters and labels, checked to agree in length.
pub fn load_utterance(store: &FeatureStore, id: &str) -> Result<AvUtterance> {
    let audio = store.audio(id)?;
    let visual = store.visual(id)?;
    let labels = store.labels(id)?;
    let states = frame_states(&labels);
    let t = audio.n_frames;
    if audio.dim != AUDIO_DIM || visual.dim != VISUAL_DIM {
        return Err(Error::invalid(format!(
            "{id}: feature dimensions {}/{} (expected {AUDIO_DIM}/{VISUAL_DIM})",
            audio.dim, visual.dim
        )));
    }
    if visual.n_frames() != t || states.len() != t {
        return Err(Error::invalid(format!(
            "{id}: {t} audio frames but {} visual frames and {} labelled frames",
            visual.n_frames(),
            states.len()
        )));
    }
    Ok(AvUtterance {
        id: id.to_string(),
        n_frames: t,
        audio: audio.data,
        visual: visual.frame_rate,
        states: states
            .into_iter()
            .map(|(p, s)| (p as u16, s as u8))
            .collect(),
    })
}

/// Loads many utterances in parallel.
pub fn load_utterances(store: &FeatureStore, ids: &[String]) -> Result<Vec<AvUtterance>> {
    ids.par_iter().map(|id| load_utterance(store, id)).collect()
}

/// The blob kind of `export-av`'s files.
pub const AVDATA_KIND: &str = "avdata";

/// `mouthsync export-av`: writes the store's train and dev utterances as checksummed
/// `Vec<AvUtterance>` files (kind [`AVDATA_KIND`]) `train.bin` and `dev.bin` in `out` (created
/// if needed), for the models crate's research examples, which cannot read a feature store.
/// Returns the counts written.
pub fn export_av(store_dir: &std::path::Path, out: &std::path::Path) -> Result<(usize, usize)> {
    let (store, m) = FeatureStore::open(store_dir)?;
    std::fs::create_dir_all(out).map_err(|e| Error::io(out, e))?;
    let mut counts = [0usize; 2];
    for (k, (name, ids)) in [("train", &m.train), ("dev", &m.dev)]
        .into_iter()
        .enumerate()
    {
        let utts = load_utterances(&store, ids)?;
        let bytes = mouthsync_lipsync::blob::encode(AVDATA_KIND, &utts)?;
        mouthsync_lipsync::blob::write_atomic(&out.join(format!("{name}.bin")), &bytes)?;
        counts[k] = utts.len();
    }
    Ok((counts[0], counts[1]))
}
