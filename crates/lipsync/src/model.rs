//! What the analysis needs of a model file: the trained system, the inversion's settings, the
//! speaker normalisation of its audio features and the mouth-opening read-out. A model file
//! (kind `model`, format 8) begins with this part; the face's part follows it, so the
//! analysis reads a file without knowing the face's types (the checksum still covers both).

use crate::blob;
use crate::error::{Error, Result};
use crate::openness::OpennessHead;
use crate::speaker::{Adaptation, SpanFeatures, SpeakerNorm, WarpChoice};
use mouthsync_data::{Frames, Mfcc, Visual, VISUAL_DIM};
use mouthsync_models::invert::{Init, InvertOptions};
pub use mouthsync_models::{System, SystemKind};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::path::Path;

/// File kind of model files.
pub const MODEL_KIND: &str = "model";
/// Longest stretch inverted at once (20 s).
pub const CHUNK_FRAMES: usize = 2000;
/// Overlap of consecutive chunks (1 s).
pub const CHUNK_OVERLAP: usize = 100;

/// A recording's visual parameters at 100 Hz (row-major, 90 a frame): held, or spooled to a
/// temporary file for a recording too long to hold.
pub enum VisualEstimate {
    Held(Vec<f32>),
    Spooled(mouthsync_files::spool::F32Spool),
}

impl VisualEstimate {
    /// Frames at 100 Hz.
    pub fn n_frames(&self) -> usize {
        match self {
            VisualEstimate::Held(v) => v.len() / VISUAL_DIM,
            VisualEstimate::Spooled(s) => s.len() / VISUAL_DIM,
        }
    }

    /// The rows of frames `start..end`.
    pub fn rows(&self, start: usize, end: usize) -> Result<Vec<f32>> {
        let (a, b) = (start * VISUAL_DIM, end * VISUAL_DIM);
        match self {
            VisualEstimate::Held(v) => v.get(a..b).map(<[f32]>::to_vec).ok_or_else(|| {
                Error::Invalid(format!("frames {start}..{end} of {}", v.len() / VISUAL_DIM))
            }),
            VisualEstimate::Spooled(s) => Ok(s.read(a, b)?),
        }
    }
}

/// Where the time of [`AnalysisModel::estimate_audio`] went.
#[derive(Debug, Default, Clone, Copy)]
pub struct EstimateTimes {
    pub features: std::time::Duration,
    pub inversion: std::time::Duration,
}

/// The analysis part of a model file.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct AnalysisModel {
    pub system: System,
    pub invert: InvertOptions,
    /// Where inversion starts: the paper's global mean, or the audio-only posterior mean.
    pub init: Init,
    /// What the audio features go through before any stream reads them (CMVN, VTLN).
    pub speaker_norm: SpeakerNorm,
    /// The mouth-opening read-out fitted on the model's candidate mouths when it was made.
    pub opening: OpennessHead,
}

impl AnalysisModel {
    pub fn kind(&self) -> SystemKind {
        self.system.kind()
    }

    /// Reads the analysis part of a model file of the current format.
    pub fn load(path: &Path) -> Result<Self> {
        let bytes = std::fs::read(path).map_err(|e| Error::io(path, e))?;
        Self::from_bytes(&bytes, path)
    }

    /// Parses the analysis part of a model file's bytes (`origin` names it in errors). Older
    /// formats are refused here; the full model reader (`mouthsync::model::ModelFile`) reads
    /// them and rewrites them as this one.
    pub fn from_bytes(bytes: &[u8], origin: &Path) -> Result<Self> {
        let m: AnalysisModel = blob::decode(MODEL_KIND, bytes, origin)?;
        m.opening
            .check()
            .map_err(|e| Error::Invalid(format!("{}: {e}", origin.display())))?;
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

    /// The visual parameters of a decoded recording: features and [`AnalysisModel::estimate`],
    /// held up to `crate::LONG_INPUT_FRAMES`, past it made a chunk at a time from the spooled
    /// samples and spooled in turn ([`AnalysisModel::estimate_spooled`]), so memory stays
    /// bounded at any length. Also the warp the features were made with, and the times.
    pub fn estimate_audio(
        &self,
        spool: &mouthsync_audio::SpooledAudio,
        warp: WarpChoice,
    ) -> Result<(VisualEstimate, Adaptation, EstimateTimes)> {
        let mut times = EstimateTimes::default();
        let t1 = std::time::Instant::now();
        let n100 = mouthsync_audio::MfccConfig::default().num_frames(spool.len());
        if n100 <= crate::LONG_INPUT_FRAMES {
            let samples = spool.read(0, spool.len())?;
            let (feats, adapt) = self.features(&samples, warp)?;
            drop(samples);
            times.features = t1.elapsed();
            let t2 = std::time::Instant::now();
            let v = self.estimate(&feats)?.into_vec();
            times.inversion = t2.elapsed();
            Ok((VisualEstimate::Held(v), adapt, times))
        } else {
            let feats = self.speaker_norm.span_features(spool, warp)?;
            times.features = t1.elapsed();
            let t2 = std::time::Instant::now();
            let v = self.estimate_spooled(&feats)?;
            times.inversion = t2.elapsed();
            Ok((VisualEstimate::Spooled(v), feats.adaptation, times))
        }
    }

    /// [`AnalysisModel::estimate`] of a recording too long to hold: the features made a chunk
    /// at a time ([`SpanFeatures`]) and the estimate written to a temporary file as each frame
    /// is final, the same values as [`AnalysisModel::estimate`] of the whole features.
    pub fn estimate_spooled(
        &self,
        feats: &SpanFeatures,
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
    /// [`AnalysisModel::estimate`] blends long input from), row-major `T × 90`.
    pub fn estimate_chunk(&self, audio: &[f32], n_frames: usize) -> Result<Vec<f32>> {
        self.system
            .estimate(audio, n_frames, self.init, &self.invert)
            .map_err(Error::Inversion)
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
