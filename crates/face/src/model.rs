//! Model files: the analysis part a lip-sync run needs ([`AnalysisModel`]: the trained system,
//! its inversion settings, the speaker normalisation and the opening read-out) followed by
//! what the face needs ([`FaceModel`]: eigenlips, tracker settings, candidate mouths, the
//! liveliness statistics and the fine detail) and the lab's provenance and evaluation units,
//! versioned and checksummed (see [`mouthsync_lipsync::blob`]). Formats 4–7 (one flat struct) are read
//! and converted.

use crate::eigenlip::{EigenlipBasis, PARAMS_PER_CHANNEL};
use crate::error::{Error, Result};
use crate::synth::{CandidateSet, MouthSynth};
use crate::trajectory::GlobalVariance;
use faer::{Mat, MatRef};
use mouthsync_data::VISUAL_DIM;
use mouthsync_lipsync::blob;
pub use mouthsync_lipsync::model::{
    chunk_spans, chunk_weight, for_each_chunk, AnalysisModel, CHUNK_FRAMES, CHUNK_OVERLAP,
    MODEL_KIND,
};
use mouthsync_lipsync::openness::OpennessHead;
use mouthsync_lipsync::speaker::SpeakerNorm;
use mouthsync_models::invert::{Init, InvertOptions};
use mouthsync_models::pnme::Normaliser;
pub use mouthsync_models::{System, SystemKind};
use mouthsync_video::MouthTrackerConfig;
use serde::{Deserialize, Serialize};
use std::path::Path;

/// What the rendered face needs of a model: the eigenlip basis the visual parameters are
/// expressed in and the synthesiser's material.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct FaceModel {
    /// The eigenlip basis the visual parameters are expressed in (30 components per channel).
    pub eigenlips: EigenlipBasis,
    pub tracker: MouthTrackerConfig,
    /// Typical training mouths for the fine-detail refinement of eqs. 12–13.
    pub candidates: CandidateSet,
    /// The within-utterance variance of the real training trajectories, which the rendered
    /// face's liveliness post-filter restores ([`crate::trajectory`]; `None`: no post-filter).
    pub trajectory: Option<GlobalVariance>,
    /// The candidates' high-pass detail at the video's resolution, one patch per candidate
    /// (`None`: the rendered mouth has only what the crops carry).
    pub fine_detail: Option<mouthsync_render::detail::DetailBank>,
    /// The candidates' eigenlip coefficients ([`crate::synth::candidate_coefficients`]),
    /// computed when the model was made (`None` in files of format 6 and older: computed when
    /// a renderer loads it).
    pub candidate_coeffs: Option<Vec<f32>>,
}

impl FaceModel {
    /// The mouth synthesiser of this model (PCA expansion + refinement, and the liveliness
    /// post-filter when the model has its statistics).
    pub fn synth(&self) -> Result<MouthSynth> {
        MouthSynth::new(
            self.eigenlips.clone(),
            &self.candidates,
            self.candidate_coeffs.as_deref(),
        )?
        .with_trajectory(self.trajectory.clone())
        .with_fine_detail(self.fine_detail.clone())
    }

    /// Fits the mouth-opening read-out of the analysis on the candidate mouths, whose opening
    /// is measured on the images with [`mouthsync_render::opening::mouth_opening`] (the
    /// measure the evaluation applies to the real video; see [`mouthsync_lipsync::openness`]).
    pub fn fit_opening(&self) -> Result<OpennessHead> {
        let images = self.candidates.images();
        if images.len() < 20 {
            return Err(Error::invalid(format!(
                "the model has {} candidate mouths; at least 20 are needed to calibrate the mouth opening",
                images.len()
            )));
        }
        let ys: Vec<f64> = images
            .iter()
            .map(|im| f64::from(mouthsync_render::opening::mouth_opening(im)))
            .collect();
        Ok(OpennessHead::fit_samples(
            &project_all(&self.eigenlips, &images)?,
            &ys,
        )?)
    }
}

/// The 90 visual parameters of many mouths at once: one matrix product per channel (the
/// per-image projection would cost ~0.1 s at every start-up for 500 candidates).
fn project_all(b: &EigenlipBasis, images: &[image::RgbImage]) -> Result<Vec<Vec<f32>>> {
    let p = (b.width * b.height) as usize;
    let k = PARAMS_PER_CHANNEL.min(b.n_components);
    if images
        .iter()
        .any(|im| im.dimensions() != (b.width, b.height))
        || k * 3 != VISUAL_DIM
    {
        return Err(Error::invalid(
            "candidate mouths do not match the eigenlip basis".into(),
        ));
    }
    let mut out = vec![Vec::with_capacity(VISUAL_DIM); images.len()];
    let mut xs = vec![0f32; images.len() * p];
    for c in 0..3 {
        for (row, im) in xs.chunks_exact_mut(p).zip(images) {
            for ((o, px), m) in row
                .iter_mut()
                .zip(im.as_raw().chunks_exact(3))
                .zip(&b.mean[c])
            {
                *o = f32::from(px[c]) / 255.0 - m;
            }
        }
        let x = MatRef::from_row_major_slice(&xs, images.len(), p);
        // Components are stored component × pixel: the transpose of the `p × k` we need.
        let comps = MatRef::from_row_major_slice(&b.components[c][..k * p], k, p);
        let y: Mat<f32> = mouthsync_models::linalg::faer_op(|| x * comps.transpose());
        for (i, o) in out.iter_mut().enumerate() {
            o.extend((0..k).map(|r| y[(i, r)]));
        }
    }
    Ok(out)
}

/// A model file's contents.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct ModelFile {
    /// First in the file: what `mouthsync_lipsync` reads alone.
    pub analysis: AnalysisModel,
    pub face: FaceModel,
    /// The visual parameters' units for PNME (each dimension's training range).
    pub normaliser: Normaliser,
    /// Visual feature mean normalisation: when set, every utterance's actual visual parameters
    /// have their own mean replaced by this global training mean (see
    /// `mouthsync_lab::eval::mean_normalise`), removing per-recording appearance drift (lighting,
    /// pose) that the audio cannot predict, as cepstral mean normalisation does for audio.
    pub visual_mean: Option<Vec<f32>>,
    pub train_ids: Vec<String>,
    /// The command line that made it.
    pub command: String,
}

impl ModelFile {
    pub fn kind(&self) -> SystemKind {
        self.analysis.kind()
    }

    /// The mouth synthesiser of this model.
    pub fn synth(&self) -> Result<MouthSynth> {
        self.face.synth()
    }

    /// Computes what the file keeps so that no run has to at start-up: the mouth-opening
    /// read-out and the candidates' coefficients (from the candidates and eigenlips).
    pub fn fill_derived(&mut self) -> Result<()> {
        self.analysis.opening = self.face.fit_opening()?;
        self.face.candidate_coeffs = Some(crate::synth::candidate_coefficients(
            &self.face.eigenlips,
            &self.face.candidates,
        )?);
        Ok(())
    }

    pub fn save(&self, path: &Path) -> Result<()> {
        Ok(blob::save(path, MODEL_KIND, self)?)
    }

    pub fn load(path: &Path) -> Result<Self> {
        let bytes = std::fs::read(path).map_err(|e| Error::io(path, e))?;
        Self::from_bytes(&bytes, path)
    }

    /// Parses a model file's bytes (`origin` names it in errors). Files of the previous
    /// formats are read too: 7 as one flat struct, 6 also without the stored candidate
    /// coefficients, 5 also without the opening read-out (fitted now), 4 also without the
    /// trajectory statistics and the fine detail.
    pub fn from_bytes(bytes: &[u8], origin: &Path) -> Result<Self> {
        let flat = |v: u16| -> Result<Option<ModelFileV7>> {
            Ok(Some(match v {
                4 => ModelFileV6::from(ModelFileV5::from(blob::decode_version::<ModelFileV4>(
                    MODEL_KIND, 4, bytes, origin,
                )?))
                .into(),
                5 => ModelFileV6::from(blob::decode_version::<ModelFileV5>(
                    MODEL_KIND, 5, bytes, origin,
                )?)
                .into(),
                6 => blob::decode_version::<ModelFileV6>(MODEL_KIND, 6, bytes, origin)?.into(),
                7 => blob::decode_version::<ModelFileV7>(MODEL_KIND, 7, bytes, origin)?,
                _ => return Ok(None),
            }))
        };
        let m = match blob::version_in(bytes).map(flat).transpose()?.flatten() {
            Some(old) => old.into_model()?,
            None => blob::decode::<ModelFile>(MODEL_KIND, bytes, origin)?,
        };
        m.analysis
            .opening
            .check()
            .map_err(|e| Error::invalid(format!("{}: {e}", origin.display())))?;
        Ok(m)
    }
}

/// The basis truncated to the 30 components the visual parameters use (what a model carries).
pub fn truncate_basis(b: &EigenlipBasis) -> EigenlipBasis {
    let k = PARAMS_PER_CHANNEL.min(b.n_components);
    let p = (b.width * b.height) as usize;
    EigenlipBasis {
        width: b.width,
        height: b.height,
        mean: b.mean.clone(),
        components: std::array::from_fn(|c| b.components[c][..k * p].to_vec()),
        eigenvalues: std::array::from_fn(|c| b.eigenvalues[c][..k].to_vec()),
        total_variance: b.total_variance,
        n_components: k,
    }
}

/// A model file of format 7: every part in one flat struct.
#[derive(Deserialize, Serialize)]
struct ModelFileV7 {
    system: System,
    eigenlips: EigenlipBasis,
    normaliser: Normaliser,
    visual_mean: Option<Vec<f32>>,
    tracker: MouthTrackerConfig,
    candidates: CandidateSet,
    trajectory: Option<GlobalVariance>,
    fine_detail: Option<mouthsync_render::detail::DetailBank>,
    opening: Option<OpennessHead>,
    candidate_coeffs: Option<Vec<f32>>,
    invert: InvertOptions,
    speaker_norm: SpeakerNorm,
    init: Init,
    train_ids: Vec<String>,
    command: String,
}

impl ModelFileV7 {
    /// The parts of format 8; an opening read-out the file lacks is fitted on its candidates.
    fn into_model(self) -> Result<ModelFile> {
        let face = FaceModel {
            eigenlips: self.eigenlips,
            tracker: self.tracker,
            candidates: self.candidates,
            trajectory: self.trajectory,
            fine_detail: self.fine_detail,
            candidate_coeffs: self.candidate_coeffs,
        };
        let opening = match self.opening {
            Some(h) => h,
            None => face.fit_opening()?,
        };
        Ok(ModelFile {
            analysis: AnalysisModel {
                system: self.system,
                invert: self.invert,
                init: self.init,
                speaker_norm: self.speaker_norm,
                opening,
            },
            face,
            normaliser: self.normaliser,
            visual_mean: self.visual_mean,
            train_ids: self.train_ids,
            command: self.command,
        })
    }
}

/// A model file of format 6: [`ModelFileV7`] without the stored candidate coefficients.
#[derive(Deserialize, Serialize)]
struct ModelFileV6 {
    system: System,
    eigenlips: EigenlipBasis,
    normaliser: Normaliser,
    visual_mean: Option<Vec<f32>>,
    tracker: MouthTrackerConfig,
    candidates: CandidateSet,
    trajectory: Option<GlobalVariance>,
    fine_detail: Option<mouthsync_render::detail::DetailBank>,
    opening: Option<OpennessHead>,
    invert: InvertOptions,
    speaker_norm: SpeakerNorm,
    init: Init,
    train_ids: Vec<String>,
    command: String,
}

impl From<ModelFileV6> for ModelFileV7 {
    fn from(m: ModelFileV6) -> Self {
        ModelFileV7 {
            system: m.system,
            eigenlips: m.eigenlips,
            normaliser: m.normaliser,
            visual_mean: m.visual_mean,
            tracker: m.tracker,
            candidates: m.candidates,
            trajectory: m.trajectory,
            fine_detail: m.fine_detail,
            opening: m.opening,
            candidate_coeffs: None,
            invert: m.invert,
            speaker_norm: m.speaker_norm,
            init: m.init,
            train_ids: m.train_ids,
            command: m.command,
        }
    }
}

/// A model file of format 5: [`ModelFileV6`] without the stored opening read-out.
#[derive(Deserialize, Serialize)]
struct ModelFileV5 {
    system: System,
    eigenlips: EigenlipBasis,
    normaliser: Normaliser,
    visual_mean: Option<Vec<f32>>,
    tracker: MouthTrackerConfig,
    candidates: CandidateSet,
    trajectory: Option<GlobalVariance>,
    fine_detail: Option<mouthsync_render::detail::DetailBank>,
    invert: InvertOptions,
    speaker_norm: SpeakerNorm,
    init: Init,
    train_ids: Vec<String>,
    command: String,
}

impl From<ModelFileV5> for ModelFileV6 {
    fn from(m: ModelFileV5) -> Self {
        ModelFileV6 {
            system: m.system,
            eigenlips: m.eigenlips,
            normaliser: m.normaliser,
            visual_mean: m.visual_mean,
            tracker: m.tracker,
            candidates: m.candidates,
            trajectory: m.trajectory,
            fine_detail: m.fine_detail,
            opening: None,
            invert: m.invert,
            speaker_norm: m.speaker_norm,
            init: m.init,
            train_ids: m.train_ids,
            command: m.command,
        }
    }
}

/// A model file of format version 4: [`ModelFileV5`] without the trajectory statistics and the
/// fine detail.
#[derive(Deserialize, Serialize)]
struct ModelFileV4 {
    system: System,
    eigenlips: EigenlipBasis,
    normaliser: Normaliser,
    visual_mean: Option<Vec<f32>>,
    tracker: MouthTrackerConfig,
    candidates: CandidateSet,
    invert: InvertOptions,
    speaker_norm: SpeakerNorm,
    init: Init,
    train_ids: Vec<String>,
    command: String,
}

impl From<ModelFileV4> for ModelFileV5 {
    fn from(m: ModelFileV4) -> Self {
        ModelFileV5 {
            system: m.system,
            eigenlips: m.eigenlips,
            normaliser: m.normaliser,
            visual_mean: m.visual_mean,
            tracker: m.tracker,
            candidates: m.candidates,
            trajectory: None,
            fine_detail: None,
            invert: m.invert,
            speaker_norm: m.speaker_norm,
            init: m.init,
            train_ids: m.train_ids,
            command: m.command,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The bundled model in the flat layout of format 7.
    fn flat(m: &ModelFile) -> ModelFileV7 {
        ModelFileV7 {
            system: m.analysis.system.clone(),
            eigenlips: m.face.eigenlips.clone(),
            normaliser: m.normaliser.clone(),
            visual_mean: m.visual_mean.clone(),
            tracker: m.face.tracker.clone(),
            candidates: m.face.candidates.clone(),
            trajectory: m.face.trajectory.clone(),
            fine_detail: m.face.fine_detail.clone(),
            opening: Some(m.analysis.opening.clone()),
            candidate_coeffs: m.face.candidate_coeffs.clone(),
            invert: m.analysis.invert,
            speaker_norm: m.analysis.speaker_norm.clone(),
            init: m.analysis.init,
            train_ids: m.train_ids.clone(),
            command: m.command.clone(),
        }
    }

    fn encode_as(version: u16, value: &impl Serialize) -> Vec<u8> {
        let mut bytes = blob::encode(MODEL_KIND, value).unwrap();
        bytes[6..8].copy_from_slice(&version.to_le_bytes());
        // The header's version is outside the checksum, which covers the payload alone.
        bytes
    }

    /// A file of format 7 reads as the same model, and written again (format 8) gives the
    /// same bytes as the bundled file; the lip-sync library reads the analysis part of format
    /// 8 alone (the same values) and refuses format 7 with the way to upgrade it.
    #[test]
    fn format_7_files_read_as_the_same_model_and_the_analysis_part_reads_alone() {
        let m = crate::bundled::default_model().unwrap();
        let v7 = encode_as(7, &flat(&m));
        let back = ModelFile::from_bytes(&v7, Path::new("v7.model")).unwrap();
        let again = blob::encode(MODEL_KIND, &back).unwrap();
        assert_eq!(again, crate::bundled::DEFAULT_MODEL);
        let analysis = AnalysisModel::from_bytes(&again, Path::new("v8.model")).unwrap();
        assert_eq!(
            postcard::to_allocvec(&analysis).unwrap(),
            postcard::to_allocvec(&m.analysis).unwrap()
        );
        let e = AnalysisModel::from_bytes(&v7, Path::new("v7.model")).unwrap_err();
        assert!(e.to_string().contains("version 7"), "{e}");
    }

    /// A version-4 file (the bundled model's contents without the format-5 fields) reads as the
    /// same model with the post-filter and the fine detail absent; a damaged one is refused.
    #[test]
    fn version_4_files_are_read_without_the_new_fields() {
        let m = crate::bundled::default_model().unwrap();
        assert!(m.face.trajectory.is_some() && m.face.fine_detail.is_some());
        let f = flat(&m);
        let v4 = ModelFileV4 {
            system: f.system,
            eigenlips: f.eigenlips,
            normaliser: f.normaliser,
            visual_mean: f.visual_mean,
            tracker: f.tracker,
            candidates: f.candidates,
            invert: f.invert,
            speaker_norm: f.speaker_norm,
            init: f.init,
            train_ids: f.train_ids,
            command: f.command,
        };
        let mut bytes = encode_as(4, &v4);
        let back = ModelFile::from_bytes(&bytes, Path::new("v4.model")).unwrap();
        assert!(back.face.trajectory.is_none() && back.face.fine_detail.is_none());
        assert_eq!(back.train_ids, m.train_ids);
        assert_eq!(back.face.candidates.pixels, m.face.candidates.pixels);
        let n = bytes.len();
        bytes[n - 1] ^= 1;
        let e = ModelFile::from_bytes(&bytes, Path::new("v4.model")).unwrap_err();
        assert!(e.to_string().contains("checksum"), "{e}");
    }

    /// The bundled model carries the read-out its candidates give; a version-5 file (without
    /// it) has the same one fitted as it is read.
    #[test]
    fn the_stored_opening_read_out_is_the_candidates_own() {
        let m = crate::bundled::default_model().unwrap();
        let fitted = m.face.fit_opening().unwrap();
        assert_eq!(m.analysis.opening, fitted);
        let f = flat(&m);
        let v5 = ModelFileV5 {
            system: f.system,
            eigenlips: f.eigenlips,
            normaliser: f.normaliser,
            visual_mean: f.visual_mean,
            tracker: f.tracker,
            candidates: f.candidates,
            trajectory: f.trajectory,
            fine_detail: f.fine_detail,
            invert: f.invert,
            speaker_norm: f.speaker_norm,
            init: f.init,
            train_ids: f.train_ids,
            command: f.command,
        };
        let back = ModelFile::from_bytes(&encode_as(5, &v5), Path::new("v5.model")).unwrap();
        assert!(back.face.trajectory.is_some());
        assert_eq!(back.analysis.opening, fitted);
        let ls = mouthsync_lipsync::LipSync::new(back.analysis).unwrap();
        assert_eq!(ls.openness(), &fitted);
    }

    /// The read-out's batch projection of the candidates is the basis's own, image by image.
    #[test]
    fn batch_projection_matches_the_basis() {
        let model = crate::bundled::default_model().unwrap();
        let ims: Vec<_> = model.face.candidates.images().into_iter().take(5).collect();
        let batch = project_all(&model.face.eigenlips, &ims).unwrap();
        for (im, b) in ims.iter().zip(&batch) {
            let one = model.face.eigenlips.visual_params(im).unwrap();
            for (x, y) in one.iter().zip(b) {
                assert!((x - y).abs() < 1e-3, "{x} vs {y}");
            }
        }
    }

    /// The bundled model carries its candidates' own coefficients; a version-6 file (without
    /// them) computes the same ones, so both render the same mouths; stored coefficients of the
    /// wrong count are refused.
    #[test]
    fn the_stored_candidate_coefficients_are_the_candidates_own() {
        let m = crate::bundled::default_model().unwrap();
        let fresh =
            crate::synth::candidate_coefficients(&m.face.eigenlips, &m.face.candidates).unwrap();
        assert_eq!(fresh.len(), 500 * 90);
        assert_eq!(m.face.candidate_coeffs.as_deref(), Some(&fresh[..]));
        let f = flat(&m);
        let v6 = ModelFileV6 {
            system: f.system,
            eigenlips: f.eigenlips,
            normaliser: f.normaliser,
            visual_mean: f.visual_mean,
            tracker: f.tracker,
            candidates: f.candidates,
            trajectory: f.trajectory,
            fine_detail: f.fine_detail,
            opening: f.opening,
            invert: f.invert,
            speaker_norm: f.speaker_norm,
            init: f.init,
            train_ids: f.train_ids,
            command: f.command,
        };
        let back = ModelFile::from_bytes(&encode_as(6, &v6), Path::new("v6.model")).unwrap();
        assert!(back.face.candidate_coeffs.is_none());
        let params: Vec<f32> = (0..90)
            .map(|i| ((i * 37 % 11) as f32 - 5.0) * 0.3)
            .collect();
        let (a, b) = (m.synth().unwrap(), back.synth().unwrap());
        assert_eq!(
            a.mouth(&params, true).unwrap(),
            b.mouth(&params, true).unwrap()
        );
        let mut bad = m.clone();
        bad.face.candidate_coeffs.as_mut().unwrap().pop();
        let e = bad.synth().unwrap_err();
        assert!(e.to_string().contains("candidate coefficients"), "{e}");
    }
}
