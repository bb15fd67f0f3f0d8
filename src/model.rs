//! Model files: a trained system together with everything needed to use it on new data — the
//! eigenlip basis (30 components per channel), the tracker settings and the normalisation of the
//! visual parameters — versioned and checksummed (see [`crate::blob`]).

use crate::baseline::Ridge;
use crate::blob;
use crate::eigenlip::{EigenlipBasis, PARAMS_PER_CHANNEL};
use crate::error::{Error, Result};
use crate::eval::Normaliser;
use crate::lipsync::openness::OpennessHead;
use crate::speaker::{Adaptation, SpeakerNorm, WarpChoice};
use crate::synth::{CandidateSet, MouthSynth};
use crate::trajectory::GlobalVariance;
use mouthsync_data::{Frames, Mfcc, Visual, VISUAL_DIM};
use mouthsync_models::avam::Avam;
use mouthsync_models::avpm::Avpm;
use mouthsync_models::avtm::Avtm;
use mouthsync_models::invert::{Init, Invert, InvertOptions};
use mouthsync_models::net_hmm::{AvpmNet, AvtmNet};
use mouthsync_models::network::AudioVisualNet;
use mouthsync_video::MouthTrackerConfig;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::path::Path;

pub const MODEL_KIND: &str = "model";
/// Longest stretch inverted at once (20 s).
pub const CHUNK_FRAMES: usize = 2000;
/// Overlap of consecutive chunks (1 s).
pub const CHUNK_OVERLAP: usize = 100;

/// Which system a model is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum SystemKind {
    Avpm,
    Avtm,
    Avam,
    /// The AVPM's structure with the AVAM's visual family (a network-mean CLG per state).
    AvpmNet,
    /// The AVTM's structure with the AVAM's visual family (a network-mean CLG per tied state).
    AvtmNet,
    /// Baseline: ridge regression from ±5 frames of MFCCs.
    Ridge,
    /// Baseline: the global mean of the training visual parameters.
    Mean,
    /// Baseline: an AVAM's visual network alone, as a regressor from the audio window.
    Net,
}

impl SystemKind {
    pub fn name(self) -> &'static str {
        match self {
            SystemKind::Avpm => "avpm",
            SystemKind::Avtm => "avtm",
            SystemKind::Avam => "avam",
            SystemKind::Ridge => "ridge",
            SystemKind::Mean => "mean",
            SystemKind::AvpmNet => "avpm-net",
            SystemKind::AvtmNet => "avtm-net",
            SystemKind::Net => "net",
        }
    }
}

/// The trained system itself.
#[allow(clippy::large_enum_variant)] // one per model file; boxing buys nothing
#[derive(Debug, Clone, Serialize, Deserialize)]
pub enum System {
    Avpm(Avpm),
    Avtm(Avtm),
    Avam(Avam),
    Ridge(Ridge),
    Mean(Vec<f32>),
    AvpmNet(AvpmNet),
    AvtmNet(AvtmNet),
    Net(AudioVisualNet),
}

/// A model file's contents.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct ModelFile {
    pub system: System,
    /// The eigenlip basis the visual parameters are expressed in (30 components per channel).
    pub eigenlips: EigenlipBasis,
    pub normaliser: Normaliser,
    /// Visual feature mean normalisation: when set, every utterance's actual visual parameters
    /// have their own mean replaced by this global training mean (see
    /// [`crate::eval::mean_normalise`]), removing per-recording appearance drift (lighting,
    /// pose) that the audio cannot predict, as cepstral mean normalisation does for audio.
    pub visual_mean: Option<Vec<f32>>,
    pub tracker: MouthTrackerConfig,
    /// Typical training mouths for the fine-detail refinement of eqs. 12–13.
    pub candidates: CandidateSet,
    /// The within-utterance variance of the real training trajectories, which the rendered
    /// face's liveliness post-filter restores ([`crate::trajectory`]; `None`: no post-filter).
    pub trajectory: Option<GlobalVariance>,
    /// The candidates' high-pass detail at the video's resolution, one patch per candidate
    /// (`None`: the rendered mouth has only what the crops carry).
    pub fine_detail: Option<mouthsync_render::detail::DetailBank>,
    /// The mouth-opening read-out fitted on the candidates when the model was made
    /// ([`crate::lipsync::openness`]; `None` in older files: fitted when an analysis loads it).
    pub opening: Option<OpennessHead>,
    /// The candidates' eigenlip coefficients ([`crate::synth::candidate_coefficients`]),
    /// computed when the model was made (`None` in older files: computed when a renderer
    /// loads it).
    pub candidate_coeffs: Option<Vec<f32>>,
    pub invert: InvertOptions,
    /// What the audio features go through before any stream reads them (CMVN, VTLN).
    pub speaker_norm: SpeakerNorm,
    /// Where inversion starts: the paper's global mean, or the audio-only posterior mean.
    pub init: Init,
    pub train_ids: Vec<String>,
    /// The command line that made it.
    pub command: String,
}

impl ModelFile {
    pub fn kind(&self) -> SystemKind {
        match self.system {
            System::Avpm(_) => SystemKind::Avpm,
            System::Avtm(_) => SystemKind::Avtm,
            System::Avam(_) => SystemKind::Avam,
            System::Ridge(_) => SystemKind::Ridge,
            System::Mean(_) => SystemKind::Mean,
            System::AvpmNet(_) => SystemKind::AvpmNet,
            System::AvtmNet(_) => SystemKind::AvtmNet,
            System::Net(_) => SystemKind::Net,
        }
    }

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

    /// Computes what the file keeps so that no run has to at start-up: the mouth-opening
    /// read-out and the candidates' coefficients (from the candidates and eigenlips).
    pub fn fill_derived(&mut self) -> Result<()> {
        self.opening = Some(OpennessHead::fit(self)?);
        self.candidate_coeffs = Some(crate::synth::candidate_coefficients(
            &self.eigenlips,
            &self.candidates,
        )?);
        Ok(())
    }

    pub fn save(&self, path: &Path) -> Result<()> {
        blob::save(path, MODEL_KIND, self)
    }

    pub fn load(path: &Path) -> Result<Self> {
        let bytes = std::fs::read(path).map_err(|e| Error::io(path, e))?;
        Self::from_bytes(&bytes, path)
    }

    /// Parses a model file's bytes (`origin` names it in errors). Files of the previous
    /// formats are read too: 6 without the stored candidate coefficients, 5 also without the
    /// opening read-out, 4 also without the trajectory statistics and the fine detail.
    pub fn from_bytes(bytes: &[u8], origin: &Path) -> Result<Self> {
        let m: ModelFile = match blob::version_in(bytes) {
            Some(4) => ModelFileV6::from(ModelFileV5::from(blob::decode_version::<ModelFileV4>(
                MODEL_KIND, 4, bytes, origin,
            )?))
            .into(),
            Some(5) => ModelFileV6::from(blob::decode_version::<ModelFileV5>(
                MODEL_KIND, 5, bytes, origin,
            )?)
            .into(),
            Some(6) => blob::decode_version::<ModelFileV6>(MODEL_KIND, 6, bytes, origin)?.into(),
            _ => blob::decode(MODEL_KIND, bytes, origin)?,
        };
        if let Some(head) = &m.opening {
            head.check()
                .map_err(|e| Error::Invalid(format!("{}: {e}", origin.display())))?;
        }
        Ok(m)
    }

    /// The model's audio features of 16 kHz samples: `MFCC_0_D_A` through its speaker
    /// normalisation, the warp chosen as `warp` says.
    pub fn features(
        &self,
        samples16k: &[f32],
        warp: WarpChoice,
    ) -> Result<(Frames<Mfcc>, Adaptation)> {
        let (feats, adaptation) = self.speaker_norm.features(samples16k, warp)?;
        Ok((Frames::new(feats.data)?, adaptation))
    }

    /// [`ModelFile::estimate`] of a recording too long to hold: the features made a chunk at a
    /// time ([`SpanFeatures`]) and the estimate written to a temporary file as each frame is
    /// final, the same values as [`ModelFile::estimate`] of the whole features.
    pub fn estimate_spooled(
        &self,
        feats: &crate::speaker::SpanFeatures,
    ) -> Result<mouthsync_files::spool::F32Spool> {
        const D: usize = VISUAL_DIM;
        let n = feats.n_frames();
        let spans = chunk_spans(n);
        let mut spool = mouthsync_files::spool::F32Spool::new()?;
        // Frames `done..` are made but a later chunk may blend into them.
        let mut pending: Vec<f32> = Vec::new();
        let mut done = 0;
        let per_wave = rayon::current_num_threads().max(1);
        for (k, wave) in spans.chunks(per_wave).enumerate() {
            let results: Vec<Vec<f32>> = wave
                .par_iter()
                .map(|&(start, end)| {
                    self.estimate_chunk(&feats.span(start, end)?.data, end - start)
                })
                .collect::<Result<_>>()?;
            for (i, (&(start, end), est)) in wave.iter().zip(results).enumerate() {
                for t in start..end {
                    let row = &est[(t - start) * D..(t - start + 1) * D];
                    if t < done + pending.len() / D {
                        let w = chunk_weight(start, t);
                        let o = (t - done) * D;
                        for (p, &e) in pending[o..o + D].iter_mut().zip(row) {
                            *p = (1.0 - w) * *p + w * e;
                        }
                    } else {
                        pending.extend_from_slice(row);
                    }
                }
                let next = k * per_wave + i + 1;
                let final_to = spans.get(next).map_or(n, |s| s.0);
                spool.push(&pending[..(final_to - done) * D])?;
                pending.drain(..(final_to - done) * D);
                done = final_to;
            }
        }
        Ok(spool.done()?)
    }

    /// Estimates the visual parameters (row-major `T × 90`, in eigenlip units) of every 100 Hz
    /// frame of an utterance's MFCCs. Long input is inverted in overlapping chunks of
    /// [`CHUNK_FRAMES`] (cross-faded over [`CHUNK_OVERLAP`] frames), so memory stays bounded
    /// whatever the length.
    pub fn estimate(&self, audio: &Frames<Mfcc>) -> Result<Frames<Visual>> {
        const D: usize = VISUAL_DIM;
        let n_frames = audio.n_frames();
        if n_frames == 0 {
            return Err(Error::Invalid("estimate: no audio frames".into()));
        }
        if n_frames <= CHUNK_FRAMES {
            return Ok(Frames::with_frames(
                self.estimate_chunk(audio.as_slice(), n_frames)?,
                n_frames,
            )?);
        }
        let mut out = vec![0.0f32; n_frames * D];
        for_each_chunk(
            n_frames,
            |start, end| self.estimate_chunk(audio.span(start, end), end - start),
            |start, end, est| {
                for t in start..end {
                    let w = chunk_weight(start, t);
                    for d in 0..D {
                        let o = &mut out[t * D + d];
                        *o = (1.0 - w) * *o + w * est[(t - start) * D + d];
                    }
                }
                Ok(())
            },
        )?;
        Ok(Frames::with_frames(out, n_frames)?)
    }

    /// The model's one inversion of `n_frames` frames (at most [`CHUNK_FRAMES`]; what
    /// [`ModelFile::estimate`] blends long input from), row-major `T × 90`.
    pub(crate) fn estimate_chunk(&self, audio: &[f32], n_frames: usize) -> Result<Vec<f32>> {
        fn visual_of<S: Invert>(
            m: &S,
            audio: &[f32],
            n_frames: usize,
            init: Init,
            opts: &InvertOptions,
        ) -> mouthsync_models::Result<Vec<f32>> {
            m.estimate_with(audio, n_frames, init, opts)
        }
        let (init, opts) = (self.init, &self.invert);
        let out = match &self.system {
            System::Avpm(m) => visual_of(m, audio, n_frames, init, opts),
            System::Avtm(m) => visual_of(m, audio, n_frames, init, opts),
            System::Avam(m) => visual_of(m, audio, n_frames, init, opts),
            System::AvpmNet(m) => visual_of(m, audio, n_frames, init, opts),
            System::AvtmNet(m) => visual_of(m, audio, n_frames, init, opts),
            System::Ridge(r) => return Ok(r.predict(audio, n_frames)),
            System::Net(n) => {
                let v = n.predict(audio, n_frames);
                return Ok(v.iter().map(|&x| x as f32).collect());
            }
            System::Mean(m) => return Ok(m.repeat(n_frames)),
        };
        out.map_err(|e| Error::Invalid(format!("inversion failed: {e}")))
    }
}

/// The `[start, end)` frame spans long input is processed in: [`CHUNK_FRAMES`] long, each
/// overlapping the previous one by [`CHUNK_OVERLAP`].
pub fn chunk_spans(n_frames: usize) -> Vec<(usize, usize)> {
    let step = CHUNK_FRAMES - CHUNK_OVERLAP;
    let mut spans = Vec::new();
    let mut start = 0usize;
    loop {
        let end = (start + CHUNK_FRAMES).min(n_frames);
        spans.push((start, end));
        if end >= n_frames {
            return spans;
        }
        start += step;
    }
}

/// Processes long input chunk by chunk ([`chunk_spans`]): `work` runs on as many chunks at
/// once as there are threads, and `take` receives each result in chunk order, so the outcome is
/// the serial one and at most one wave of results is held.
pub fn for_each_chunk<T: Send>(
    n_frames: usize,
    work: impl Fn(usize, usize) -> Result<T> + Sync,
    mut take: impl FnMut(usize, usize, T) -> Result<()>,
) -> Result<()> {
    let spans = chunk_spans(n_frames);
    for wave in spans.chunks(rayon::current_num_threads().max(1)) {
        let results: Vec<T> = wave
            .par_iter()
            .map(|&(start, end)| work(start, end))
            .collect::<Result<_>>()?;
        for (&(start, end), r) in wave.iter().zip(results) {
            take(start, end, r)?;
        }
    }
    Ok(())
}

/// Weight of the chunk starting at `start` at frame `t`: a linear cross-fade over its overlap
/// with the previous chunk, 1 elsewhere.
pub fn chunk_weight(start: usize, t: usize) -> f32 {
    if start > 0 && t < start + CHUNK_OVERLAP {
        (t - start) as f32 / CHUNK_OVERLAP as f32
    } else {
        1.0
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

/// A model file of format 6: [`ModelFile`] without the stored candidate coefficients.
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

impl From<ModelFileV6> for ModelFile {
    fn from(m: ModelFileV6) -> Self {
        ModelFile {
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

/// A model file of format 5: [`ModelFile`] without the stored opening read-out.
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

/// A model file of format version 4: [`ModelFile`] without the trajectory statistics and the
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

    /// A version-4 file (the bundled model's contents without the format-5 fields) reads as the
    /// same model with the post-filter and the fine detail absent; a damaged one is refused.
    #[test]
    fn version_4_files_are_read_without_the_new_fields() {
        let m = crate::bundled::default_model().unwrap();
        assert!(m.trajectory.is_some() && m.fine_detail.is_some());
        let v4 = ModelFileV4 {
            system: m.system.clone(),
            eigenlips: m.eigenlips.clone(),
            normaliser: m.normaliser.clone(),
            visual_mean: m.visual_mean.clone(),
            tracker: m.tracker.clone(),
            candidates: m.candidates.clone(),
            invert: m.invert,
            speaker_norm: m.speaker_norm.clone(),
            init: m.init,
            train_ids: m.train_ids.clone(),
            command: m.command.clone(),
        };
        let mut bytes = blob::encode(MODEL_KIND, &v4).unwrap();
        bytes[6..8].copy_from_slice(&4u16.to_le_bytes());
        let back = ModelFile::from_bytes(&bytes, Path::new("v4.model")).unwrap();
        assert!(back.trajectory.is_none() && back.fine_detail.is_none());
        assert_eq!(back.train_ids, m.train_ids);
        assert_eq!(back.candidates.pixels, m.candidates.pixels);
        let n = bytes.len();
        bytes[n - 1] ^= 1;
        let e = ModelFile::from_bytes(&bytes, Path::new("v4.model")).unwrap_err();
        assert!(e.to_string().contains("checksum"), "{e}");
    }

    /// The bundled model carries the read-out its candidates give; a version-5 file (without
    /// it) reads with none, and the analysis fits the same one.
    #[test]
    fn the_stored_opening_read_out_is_the_candidates_own() {
        let m = crate::bundled::default_model().unwrap();
        let fitted = OpennessHead::fit(&m).unwrap();
        assert_eq!(m.opening.as_ref(), Some(&fitted));
        let v5 = ModelFileV5 {
            system: m.system.clone(),
            eigenlips: m.eigenlips.clone(),
            normaliser: m.normaliser.clone(),
            visual_mean: m.visual_mean.clone(),
            tracker: m.tracker.clone(),
            candidates: m.candidates.clone(),
            trajectory: m.trajectory.clone(),
            fine_detail: m.fine_detail.clone(),
            invert: m.invert,
            speaker_norm: m.speaker_norm.clone(),
            init: m.init,
            train_ids: m.train_ids.clone(),
            command: m.command.clone(),
        };
        let mut bytes = blob::encode(MODEL_KIND, &v5).unwrap();
        bytes[6..8].copy_from_slice(&5u16.to_le_bytes());
        let back = ModelFile::from_bytes(&bytes, Path::new("v5.model")).unwrap();
        assert!(back.opening.is_none() && back.trajectory.is_some());
        let ls = crate::lipsync::LipSync::new(back).unwrap();
        assert_eq!(ls.openness(), &fitted);
    }

    /// The bundled model carries its candidates' own coefficients; a version-6 file (without
    /// them) computes the same ones, so both render the same mouths; stored coefficients of the
    /// wrong count are refused.
    #[test]
    fn the_stored_candidate_coefficients_are_the_candidates_own() {
        let m = crate::bundled::default_model().unwrap();
        let fresh = crate::synth::candidate_coefficients(&m.eigenlips, &m.candidates).unwrap();
        assert_eq!(fresh.len(), 500 * 90);
        assert_eq!(m.candidate_coeffs.as_deref(), Some(&fresh[..]));
        let v6 = ModelFileV6 {
            system: m.system.clone(),
            eigenlips: m.eigenlips.clone(),
            normaliser: m.normaliser.clone(),
            visual_mean: m.visual_mean.clone(),
            tracker: m.tracker.clone(),
            candidates: m.candidates.clone(),
            trajectory: m.trajectory.clone(),
            fine_detail: m.fine_detail.clone(),
            opening: m.opening.clone(),
            invert: m.invert,
            speaker_norm: m.speaker_norm.clone(),
            init: m.init,
            train_ids: m.train_ids.clone(),
            command: m.command.clone(),
        };
        let mut bytes = blob::encode(MODEL_KIND, &v6).unwrap();
        bytes[6..8].copy_from_slice(&6u16.to_le_bytes());
        let back = ModelFile::from_bytes(&bytes, Path::new("v6.model")).unwrap();
        assert!(back.candidate_coeffs.is_none() && back.opening.is_some());
        let params: Vec<f32> = (0..90)
            .map(|i| ((i * 37 % 11) as f32 - 5.0) * 0.3)
            .collect();
        let (a, b) = (m.synth().unwrap(), back.synth().unwrap());
        assert_eq!(
            a.mouth(&params, true).unwrap(),
            b.mouth(&params, true).unwrap()
        );
        let mut bad = m.clone();
        bad.candidate_coeffs.as_mut().unwrap().pop();
        let e = bad.synth().unwrap_err();
        assert!(e.to_string().contains("candidate coefficients"), "{e}");
    }
}
