//! Recordings analysed from their file with memory bounded by a chunk, not by the length. The
//! file is decoded once at 16 kHz into an unlinked temporary file ([`SpooledAudio`]); a
//! recording up to [`LONG_INPUT_FRAMES`] is then read back whole and analysed as
//! [`LipSync::analyse`] does, a longer one in passes over the spool: the loudness, the warp
//! search and the CMVN statistics first ([`SpanFeatures`]), then the frames chunk by chunk
//! ([`chunk_spans`]), each handed to an [`AnalysisSink`] as soon as no later chunk blends into
//! it. On the AVAM's own phone loop the frames are bit for bit the whole analysis'; where the
//! phones are recognised, each chunk's are recognised on their own (20 s with 1 s of
//! overlap), as is dialog text or phone timings held whole (an alignment needs all of it).

use super::{
    frame_loudness, noise_floor_db, recognise, transcript, Analysis, Constraint, Frame, LipSync,
    PhoneSource, HUSHED_DB, NOISE_FLOOR_MARGIN_DB, PROGRESS_ALIGNED, PROGRESS_ANALYSED,
    PROGRESS_DECODED, PROGRESS_FEATURES, TRAINING_VOICE_FLOOR,
};
use crate::error::Result;
use crate::model::{chunk_spans, chunk_weight};
use crate::speaker::{frame_samples, SpanFeatures};
use mouthsync_audio::{AudioError, MfccConfig, SpooledAudio};
use std::path::Path;

/// Recordings longer than this many frames (a minute) are analysed in passes: below it the
/// whole analysis' own peak (86 MB for a minute of `cues`) is under that of the passes on any
/// length, and a line of dialog pays for no second pass.
pub const LONG_INPUT_FRAMES: usize = 6_000;

/// Where an analysis puts its frames, in order, as they become final.
pub trait AnalysisSink {
    /// The analysis' duration, speaker normalisation and warnings (no frames), before any
    /// frame.
    fn begin(&mut self, head: &Analysis) -> Result<()>;
    /// The next frames.
    fn frames(&mut self, frames: &[Frame]) -> Result<()>;
}

/// Collects the whole analysis.
impl AnalysisSink for Analysis {
    fn begin(&mut self, head: &Analysis) -> Result<()> {
        *self = head.clone();
        Ok(())
    }
    fn frames(&mut self, frames: &[Frame]) -> Result<()> {
        self.frames.extend_from_slice(frames);
        Ok(())
    }
}

impl LipSync {
    /// Decodes any supported audio file and analyses it into `sink`, telling `progress` how far
    /// it is (0–1); memory is bounded by a chunk for a recording without text or timings.
    pub fn analyse_file_into(
        &self,
        path: &Path,
        constraint: &Constraint,
        progress: &mut dyn FnMut(f64),
        sink: &mut dyn AnalysisSink,
    ) -> Result<()> {
        let spool = match SpooledAudio::decode(path) {
            Ok(s) => s,
            // An empty recording is a valid one: the rest shape for no time (as Rhubarb).
            Err(AudioError::ZeroLength { .. }) => {
                return sink.begin(&Analysis::empty(
                    0.0,
                    vec![format!(
                        "{}: the recording holds no samples: shown as the rest shape",
                        path.display()
                    )],
                ))
            }
            Err(e) => return Err(e.into()),
        };
        progress(PROGRESS_DECODED);
        let n = MfccConfig::default().num_frames(spool.len());
        let free = match constraint {
            Constraint::None => true,
            Constraint::Dialog(text) => transcript::dialog_words(text).is_empty(),
            Constraint::Phones(_) => false,
        };
        if n <= self.long_input_frames || !free {
            let samples = spool.read(0, spool.len())?;
            let warnings = spool.warnings;
            let mut a = self.analyse_with(&samples, constraint, progress)?;
            drop(samples);
            a.warnings.splice(0..0, warnings);
            let frames = std::mem::take(&mut a.frames);
            sink.begin(&a)?;
            return sink.frames(&frames);
        }
        self.analyse_spooled(&spool, progress, sink)
    }

    /// The passes over a long recording with no text.
    fn analyse_spooled(
        &self,
        spool: &SpooledAudio,
        progress: &mut dyn FnMut(f64),
        sink: &mut dyn AnalysisSink,
    ) -> Result<()> {
        let feats = self.model.speaker_norm.span_features(spool, self.warp)?;
        let n = feats.n_frames();
        let cfg = MfccConfig::default();
        let frame_samples = |a: usize, b: usize| frame_samples(spool, &cfg, a, b);
        let spans = chunk_spans(n);
        let mut loud = Vec::with_capacity(n);
        for &(a, b) in &spans {
            let from = loud.len().max(a);
            if from < b {
                loud.extend(frame_loudness(&frame_samples(from, b)?, b - from));
            }
        }
        progress(PROGRESS_FEATURES);
        let own_voice = match self.phone_source {
            PhoneSource::Avam => true,
            PhoneSource::Recognised => false,
            PhoneSource::Auto => {
                let w = mouthsync_audio::speech::speech_weights(&loud);
                let mut sums = (0.0, 0.0);
                let mut last = 0;
                for &(a, b) in &spans {
                    let a = a.max(last);
                    if a < b {
                        let f = feats.span(a, b)?;
                        self.add_voice_fit(
                            &f.data,
                            f.dim,
                            w.as_deref().map(|w| &w[a..b]),
                            &mut sums,
                        );
                        last = b;
                    }
                }
                self.voice_fit_of(sums)
                    .is_some_and(|f| f >= TRAINING_VOICE_FLOOR)
            }
        };
        progress(PROGRESS_ALIGNED);
        let head = Analysis {
            duration: spool.len() as f64 / 16_000.0,
            frames: Vec::new(),
            unknown_words: Vec::new(),
            adaptation: Some(feats.adaptation),
            warnings: spool.warnings.clone(),
        };
        sink.begin(&head)?;
        let heard: Vec<f32> = loud.iter().copied().filter(|&l| l >= HUSHED_DB).collect();
        let hushed_below = noise_floor_db(&heard) + NOISE_FLOOR_MARGIN_DB;
        drop(heard);
        // Frames `done..done + pending.len()` are made but a later chunk may blend into them.
        let mut pending: Vec<Frame> = Vec::new();
        let mut done = 0;
        for (k, &(start, end)) in spans.iter().enumerate() {
            let chunk = self.spooled_chunk(spool, &feats, own_voice, start, end)?;
            for (i, f) in chunk.into_iter().enumerate() {
                let t = start + i;
                if t < done + pending.len() {
                    pending[t - done].blend(&f, chunk_weight(start, t));
                } else {
                    pending.push(f);
                }
            }
            let final_to = spans.get(k + 1).map_or(n, |s| s.0);
            let ready: Vec<Frame> = pending
                .drain(..final_to - done)
                .enumerate()
                .map(|(i, mut f)| {
                    let l = loud[done + i];
                    f.loudness_db = l;
                    f.evidence.hushed = l < hushed_below || l < HUSHED_DB;
                    f
                })
                .collect();
            done = final_to;
            sink.frames(&ready)?;
            progress(
                PROGRESS_ALIGNED
                    + (PROGRESS_ANALYSED - PROGRESS_ALIGNED) * (k + 1) as f64 / spans.len() as f64,
            );
        }
        Ok(())
    }

    /// The frames of chunk `start..end`: on the AVAM's loop, or clamped to the phones the
    /// recogniser finds in the chunk's own samples.
    fn spooled_chunk(
        &self,
        spool: &SpooledAudio,
        feats: &SpanFeatures,
        own_voice: bool,
        start: usize,
        end: usize,
    ) -> Result<Vec<Frame>> {
        let mfcc = feats.span(start, end)?;
        let labels = if own_voice {
            None
        } else {
            let samples = frame_samples(spool, &MfccConfig::default(), start, end)?;
            let spans = recognise::recognise(&samples)?;
            Some(transcript::frame_states(&spans, end - start)?)
        };
        let mut frames = self.analyse_chunk(&mfcc.data, end - start, labels.as_deref())?;
        if let Some(l) = &labels {
            super::attach_labels(&mut frames, l, own_voice);
        }
        Ok(frames)
    }
}
