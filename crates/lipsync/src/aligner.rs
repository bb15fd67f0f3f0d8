//! The forced aligner of dialog text (`--dialog`): monophone HMMs over `MFCC_0_D_A`, stored with
//! the normalisation of the features it was trained on, so that the analyser gives it the same.

use crate::blob;
use crate::error::Result;
use mouthsync_audio::Features;
use mouthsync_hmm::align::Aligner;
use serde::{Deserialize, Serialize};
use std::path::Path;

/// File kind of a [`DialogAligner`].
pub const DIALOG_ALIGNER_KIND: &str = "dialog-aligner";

/// A forced aligner and the normalisation of its features.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct DialogAligner {
    /// Per-utterance CMVN of the (warped) features.
    pub cmvn: bool,
    pub aligner: Aligner,
}

impl DialogAligner {
    /// The aligner's features of 16 kHz samples through the filterbank warped by `warp`.
    pub fn features(&self, samples16k: &[f32], warp: f64) -> Result<Features> {
        let mut f = crate::speaker::SpeakerNorm::none().raw_features(samples16k, warp)?;
        if self.cmvn {
            mouthsync_audio::cmvn(&mut f);
        }
        Ok(f)
    }

    pub fn save(&self, path: &Path) -> Result<()> {
        blob::save(path, DIALOG_ALIGNER_KIND, self)
    }

    pub fn load(path: &Path) -> Result<Self> {
        blob::load(path, DIALOG_ALIGNER_KIND)
    }
}
