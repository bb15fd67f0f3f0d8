//! The forced aligner of dialog text (`--dialog`): monophone HMMs over `MFCC_0_D_A`, stored with
//! the normalisation of the features it was trained on, so that the analyser gives it the same.

use crate::blob;
use crate::corpus::Corpus;
use crate::error::{Error, Result};
use crate::lexicon::Lexicon;
use crate::phones::N_PHONES;
use crate::prepare::align_utterance;
use crate::store::FeatureStore;
use mouthsync_audio::Features;
use mouthsync_hmm::align::{AlignUtterance, Aligner, AlignerConfig};
use rayon::prelude::*;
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
    /// Trains on a store's training split (its stored raw features and the corpus's word
    /// alignments), with or without CMVN.
    pub fn train(store_dir: &Path, cmvn: bool) -> Result<Self> {
        let (store, manifest) = FeatureStore::open(store_dir)?;
        let corpus = Corpus::open(&manifest.corpus)?;
        let lexicon = Lexicon::bundled()?;
        let utts: Vec<AlignUtterance> = manifest
            .train
            .par_iter()
            .map(|id| {
                let mut u = align_utterance(&store, &corpus, &lexicon, id)?;
                if cmvn {
                    let mut f = Features::from_data(u.dim, std::mem::take(&mut u.features))?;
                    mouthsync_audio::cmvn(&mut f);
                    u.features = f.data;
                }
                Ok(u)
            })
            .collect::<Result<_>>()?;
        if utts.is_empty() {
            return Err(Error::Invalid(
                "the store has no training utterances".into(),
            ));
        }
        let aligner = mouthsync_hmm::align::train_aligner(
            &utts,
            N_PHONES,
            &AlignerConfig::default(),
            &|_| {},
        )?;
        Ok(DialogAligner { cmvn, aligner })
    }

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
