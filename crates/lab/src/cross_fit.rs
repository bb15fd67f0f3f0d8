//! Visual estimates of an utterance by a model that never saw it, for the recogniser of
//! `mouthsync avsr`: each utterance is inverted by the first of a system's models whose training
//! ids leave it out (the full model for the test utterances, a cross-fitted fold model for the
//! training ones), so the recogniser's visual stream is trained on estimates of the same kind as
//! those it is tested on.

use crate::error::{Error, Result};
use crate::eval::Normaliser;
use mouthsync_avsr::VisualEstimator;
use mouthsync_data::VISUAL_DIM;
use mouthsync_face::model::ModelFile;
use mouthsync_lipsync::speaker::WarpChoice;
use std::collections::HashSet;
use std::path::{Path, PathBuf};

/// Model files named by their stems (several files may hold one system kind); a repeated stem
/// gets `-2`, `-3`, … in the order given.
pub fn named_models(paths: &[PathBuf]) -> Result<Vec<(String, ModelFile)>> {
    let mut out: Vec<(String, ModelFile)> = Vec::with_capacity(paths.len());
    for p in paths {
        let m = ModelFile::load(p)?;
        let base = stem(p).unwrap_or_else(|| m.kind().name().to_string());
        let mut name = base.clone();
        let mut k = 2;
        while out.iter().any(|(n, _)| *n == name) {
            name = format!("{base}-{k}");
            k += 1;
        }
        out.push((name, m));
    }
    Ok(out)
}

/// A file's stem as UTF-8.
pub fn stem(p: &Path) -> Option<String> {
    p.file_stem().and_then(|s| s.to_str()).map(str::to_string)
}

/// The actual visual parameters `raw` (a feature store's, row-major `T × 90`) in the units of a
/// model's estimates: its visual mean normalisation (when it has one), then its normaliser.
pub fn actual_in_units(
    normaliser: &Normaliser,
    visual_mean: Option<&[f32]>,
    mut raw: Vec<f32>,
) -> Vec<f32> {
    if let Some(g) = visual_mean {
        crate::eval::mean_normalise(&mut raw, VISUAL_DIM, g);
    }
    normaliser.apply(&raw)
}

/// One system's models, each utterance estimated by the first that was not trained on it, in
/// the units of the first (its visual mean and normaliser).
pub struct HeldOutEstimator {
    name: String,
    models: Vec<ModelFile>,
    train_sets: Vec<HashSet<String>>,
    /// Per model: what to add to its estimates to move them onto the first model's visual mean.
    shifts: Vec<Option<Vec<f32>>>,
    units: Normaliser,
    warp: WarpChoice,
    in_sample: bool,
}

impl HeldOutEstimator {
    /// `models[0]` sets the units; every model must be of one system kind and eigenlip basis,
    /// and agree on whether the visual mean is normalised.
    pub fn new(name: &str, models: Vec<ModelFile>, warp: WarpChoice) -> Result<Self> {
        let first = models
            .first()
            .ok_or_else(|| Error::invalid(format!("{name}: no model")))?;
        let basis = postcard::to_allocvec(&first.face.eigenlips)
            .map_err(|e| Error::invalid(format!("{name}: eigenlip basis: {e}")))?;
        let mut shifts = Vec::with_capacity(models.len());
        for (k, m) in models.iter().enumerate() {
            if m.kind() != first.kind() {
                return Err(Error::invalid(format!(
                    "{name}: model {} is an {} model, the first an {} model",
                    k + 1,
                    m.kind().name(),
                    first.kind().name()
                )));
            }
            if postcard::to_allocvec(&m.face.eigenlips).ok().as_deref() != Some(basis.as_slice()) {
                return Err(Error::invalid(format!(
                    "{name}: model {} has another eigenlip basis (another feature store)",
                    k + 1
                )));
            }
            shifts.push(match (&first.visual_mean, &m.visual_mean) {
                (None, None) => None,
                (Some(g0), Some(g)) => Some(g0.iter().zip(g).map(|(a, b)| a - b).collect()),
                _ => {
                    return Err(Error::invalid(format!(
                        "{name}: model {} and the first disagree on visual mean normalisation",
                        k + 1
                    )))
                }
            });
        }
        Ok(HeldOutEstimator {
            name: name.to_string(),
            train_sets: models
                .iter()
                .map(|m| m.train_ids.iter().cloned().collect())
                .collect(),
            units: first.normaliser.clone(),
            shifts,
            models,
            warp,
            in_sample: false,
        })
    }

    /// Estimates an utterance every model was trained on with the first model, as the paper
    /// does, instead of refusing it.
    pub fn in_sample_allowed(mut self) -> Self {
        self.in_sample = true;
        self
    }

    /// The index of the model that estimates utterance `id`: the first not trained on it (the
    /// first when all were and that is allowed).
    pub fn model_for(&self, id: &str) -> Option<usize> {
        let held_out = self.train_sets.iter().position(|s| !s.contains(id));
        held_out.or(self.in_sample.then_some(0))
    }

    /// Normalised estimates of `id` from 16 kHz samples (`n_frames × 90`).
    pub fn estimate(&self, id: &str, samples16k: &[f32], n_frames: usize) -> Result<Vec<f32>> {
        let k = self.model_for(id).ok_or_else(|| {
            Error::invalid(format!(
                "{}: every model given was trained on {id}; add one trained without it \
                 (`train --ids`)",
                self.name
            ))
        })?;
        let m = &self.models[k];
        let (f, _) = m.analysis.features(samples16k, self.warp)?;
        if f.n_frames() != n_frames {
            return Err(Error::invalid(format!(
                "{}: {} feature frames of {id}, the recogniser has {n_frames}",
                self.name,
                f.n_frames()
            )));
        }
        let mut est = m.analysis.estimate(&f)?.into_vec();
        if let Some(shift) = &self.shifts[k] {
            for row in est.chunks_mut(VISUAL_DIM) {
                for (x, s) in row.iter_mut().zip(shift) {
                    *x += s;
                }
            }
        }
        Ok(self.units.apply(&est))
    }
}

impl VisualEstimator for HeldOutEstimator {
    fn estimate(
        &self,
        id: &str,
        samples16k: &[f32],
        n_frames: usize,
    ) -> std::result::Result<Vec<f32>, String> {
        HeldOutEstimator::estimate(self, id, samples16k, n_frames).map_err(|e| e.to_string())
    }
}
