//! Speaker normalisation of the audio front end: what a model's MFCCs go through so that the
//! models, which learnt one voice, hear every voice as much like it as the standard tools allow.
//!
//! * **CMVN** ([`mouthsync_audio::cmvn`]): every column of an utterance's `MFCC_0_D_A` shifted
//!   to zero mean and unit variance (offline), or normalised by forgotten running statistics
//!   started from the training data's ([`SpeakerNorm::running_cmvn`], live input). The
//!   statistics come from the voice, not from the pauses ([`stats_weights`]): frames at the
//!   level of digital silence or dither, or far below the recording's speech, do not count,
//!   and long pauses count only up to the share they have in the training utterances, so that
//!   padding, gain and leading or trailing silence leave the speech's features where they were.
//! * **VTLN** ([`mouthsync_audio::FreqWarp`], HTK's `WARPFREQ`): the mel filterbank warped by the
//!   factor that makes the input most likely under the model's audio stream, summarised here by
//!   a diagonal GMM of the training frames ([`Vtln::gmm`]): a coarse grid, then a fine one
//!   around its best point, on one FFT of at most [`SEARCH_FRAMES`] frames.
//!
//! Every stream that reads MFCCs (audio GMMs, the visual network, the ridge map) is trained on
//! the same normalised features it is given at run time: the model file carries its
//! [`SpeakerNorm`].

use crate::error::{Error, Result};
use mouthsync_audio::norm::{apply_cmvn, ColumnMoments};
use mouthsync_audio::{
    append_dynamics, cmvn, cmvn_weighted, Features, FreqWarp, MfccConfig, MfccExtractor,
    RunningCmvn, SpooledAudio,
};
use mouthsync_hmm::{log_sum_exp, DiagGmm};
use mouthsync_models::packed::Packed;
use serde::{Deserialize, Serialize};
use std::borrow::Cow;

/// Frames of the input the warp search reads at most (blocks spread over the whole input).
pub const SEARCH_FRAMES: usize = 1000;
/// Frames per block of the warp search on long input (deltas need contiguous frames).
const SEARCH_BLOCK: usize = 100;
/// Share of the searched frames, the loudest by `C0`, whose likelihood decides the warp:
/// silence says nothing of the vocal tract.
const SEARCH_SPEECH_SHARE: f64 = 0.6;

pub use mouthsync_audio::speech::{
    frame_loudness_db, quiet_frames, quiet_sources, speech_weights as stats_weights_of, PAUSE_DB,
    PAUSE_SHARE, QUIET_SHARE, STATS_FLOOR_DB, STATS_RANGE_DB,
};

/// [`stats_weights_of`] the frames of 16 kHz samples (`n_frames` of them).
pub fn stats_weights(samples16k: &[f32], n_frames: usize) -> Option<Vec<f64>> {
    stats_weights_of(&frame_loudness_db(samples16k, n_frames))
}

/// Frames that do not count in the statistics (weight 0: digital silence, dither, anything
/// far below the voice) are heard as the recording's own background: their static cepstra are
/// replaced by those of the quietest counted frames ([`quiet_sources`]), before the deltas.
/// The models learnt silence as a room's noise, never as digital zeros, whose cepstra lie far
/// outside anything they heard (and pull the decoding into a closure). Nothing changes when
/// every frame counts or none does.
pub fn fill_quiet_frames(statics: &mut Features, loudness_db: &[f32], weights: &[f64]) {
    let n = statics.n_frames().min(loudness_db.len()).min(weights.len());
    let dim = statics.dim;
    for (t, q) in quiet_sources(&loudness_db[..n], &weights[..n]) {
        statics.data.copy_within(q * dim..(q + 1) * dim, t * dim);
    }
}

/// The loudness and statistics weights of the frames of 16 kHz samples.
fn speech_frames(samples16k: &[f32], n_frames: usize) -> (Vec<f32>, Option<Vec<f64>>) {
    let loud = frame_loudness_db(samples16k, n_frames);
    let w = stats_weights_of(&loud);
    (loud, w)
}

/// What the features of a model go through. [`SpeakerNorm::none`] is the raw HTK front end.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SpeakerNorm {
    /// Per-utterance CMVN (a running version for live input).
    pub cmvn: bool,
    /// Vocal tract length normalisation by a per-input warp factor.
    pub vtln: Option<Vtln>,
    /// Mean and variance of the raw training features, per column: where the running CMVN of
    /// live input starts.
    pub prior_mean: Vec<f64>,
    pub prior_var: Vec<f64>,
}

/// The warp factor search of VTLN.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Vtln {
    /// The audio stream's summary: a GMM of the (normalised, unwarped) training frames.
    pub gmm: DiagGmm,
    /// Smallest and largest factor searched.
    pub min: f64,
    pub max: f64,
    /// Steps of the coarse grid and of the fine grid around its best point.
    pub coarse_step: f64,
    pub fine_step: f64,
}

impl Vtln {
    /// The default search over `gmm`: 0.70–1.40 (HTK's factor, `1/alpha` the scale of the
    /// input's formants against the model's), coarse steps of 0.05, then 0.01.
    pub fn new(gmm: DiagGmm) -> Self {
        Vtln {
            gmm,
            min: 0.70,
            max: 1.40,
            coarse_step: 0.05,
            fine_step: 0.01,
        }
    }
}

/// How the warp of one input is chosen.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum WarpChoice {
    /// By maximum likelihood, when the model has VTLN (1.0 otherwise).
    Auto,
    /// No warp (factor 1).
    Off,
    /// This factor.
    Fixed(f64),
}

impl std::str::FromStr for WarpChoice {
    type Err = String;
    fn from_str(s: &str) -> std::result::Result<Self, String> {
        match s {
            "auto" => Ok(WarpChoice::Auto),
            "off" | "none" => Ok(WarpChoice::Off),
            _ => match s.parse::<f64>() {
                Ok(a) if a.is_finite() && (0.5..=2.0).contains(&a) => Ok(WarpChoice::Fixed(a)),
                _ => Err(format!(
                    "'{s}' is not a warp choice: auto, off, or a factor in 0.5..=2.0"
                )),
            },
        }
    }
}

/// What was done to one input's features.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Adaptation {
    /// The filterbank warp factor used (1 = none).
    pub warp: f64,
    /// Whether the warp was estimated (by maximum likelihood) rather than given or off.
    pub estimated: bool,
    /// Per-frame log-likelihood gain of the chosen warp over no warp under the VTLN GMM (0
    /// when not estimated).
    pub log_likelihood_gain: f64,
    /// Whether CMVN was applied.
    pub cmvn: bool,
    /// Time the warp search took, seconds.
    pub search_secs: f64,
}

impl SpeakerNorm {
    /// The raw front end: no normalisation.
    pub fn none() -> Self {
        SpeakerNorm {
            cmvn: false,
            vtln: None,
            prior_mean: Vec::new(),
            prior_var: Vec::new(),
        }
    }

    /// A short description for logs and metadata.
    pub fn describe(&self) -> &'static str {
        match (self.cmvn, self.vtln.is_some()) {
            (false, false) => "none",
            (true, false) => "cmvn",
            (_, true) => "cmvn+vtln",
        }
    }

    /// Normalises raw (unwarped) features in place as the model expects: CMVN if it has it,
    /// with the statistics of all frames (the training utterances' way).
    pub fn normalise(&self, features: &mut Features) {
        if self.cmvn {
            cmvn(features);
        }
    }

    /// [`Self::normalise`] with the statistics weighted per frame ([`stats_weights`]; `None`:
    /// all frames alike).
    pub fn normalise_weighted(&self, features: &mut Features, weights: Option<&[f64]>) {
        match weights {
            Some(w) if self.cmvn => cmvn_weighted(features, w),
            _ => self.normalise(features),
        }
    }

    /// The model's features of 16 kHz samples, with the warp chosen as `choice` says.
    pub fn features(&self, samples: &[f32], choice: WarpChoice) -> Result<(Features, Adaptation)> {
        let base = MfccExtractor::new(MfccConfig::default())?;
        let t0 = std::time::Instant::now();
        let (loud, weights) = speech_frames(samples, base.config().num_frames(samples.len()));
        let speech = weights.as_deref().map(|w| (&loud[..], w));
        let weights = weights.as_deref();
        let (warp, estimated, gain, searched) = match (choice, &self.vtln) {
            (WarpChoice::Off, _) | (WarpChoice::Auto, None) => (1.0, false, 0.0, None),
            (WarpChoice::Fixed(a), _) => (a, false, 0.0, None),
            // Shorter than one window: no search; the extractor below says what is wrong.
            (WarpChoice::Auto, Some(_)) if base.config().num_frames(samples.len()) == 0 => {
                (1.0, false, 0.0, None)
            }
            (WarpChoice::Auto, Some(v)) => {
                let (a, gain, f) = self.search_warp(v, &base, &samples, speech)?;
                (a, true, gain, f)
            }
        };
        let search_secs = t0.elapsed().as_secs_f64();
        let f = match searched {
            Some(f) => f,
            None => {
                let ex = base.with_warp(warp_of(warp))?;
                let mut f = match speech {
                    None => ex.mfcc_0_d_a(samples)?,
                    Some((loud, w)) => {
                        let mut st = ex.static_cepstra(samples)?;
                        fill_quiet_frames(&mut st, loud, w);
                        append_dynamics(&st, ex.config().delta_window, ex.config().acc_window)?
                    }
                };
                self.normalise_weighted(&mut f, weights);
                f
            }
        };
        Ok((
            f,
            Adaptation {
                warp,
                estimated,
                log_likelihood_gain: gain,
                cmvn: self.cmvn,
                search_secs,
            },
        ))
    }

    /// The maximum-likelihood warp of `samples` and its per-frame log-likelihood gain over no
    /// warp (`None` when the model has no VTLN or the input is shorter than one window).
    pub fn estimate_warp(&self, samples: &[f32]) -> Result<Option<(f64, f64)>> {
        let base = MfccExtractor::new(MfccConfig::default())?;
        match &self.vtln {
            Some(v) if base.config().num_frames(samples.len()) > 0 => {
                let (loud, w) = speech_frames(samples, base.config().num_frames(samples.len()));
                let speech = w.as_deref().map(|w| (&loud[..], w));
                let (warp, gain, _) = self.search_warp(v, &base, &samples, speech)?;
                Ok(Some((warp, gain)))
            }
            _ => Ok(None),
        }
    }

    /// The raw front end (no CMVN) of 16 kHz samples through the filterbank warped by `warp`:
    /// what the forced aligner, trained on raw features, reads.
    pub fn raw_features(&self, samples: &[f32], warp: f64) -> Result<Features> {
        let ex = MfccExtractor::new(MfccConfig {
            warp: warp_of(warp),
            ..Default::default()
        })?;
        Ok(ex.mfcc_0_d_a(samples)?)
    }

    /// The maximum-likelihood warp of `samples` under the VTLN GMM, its per-frame gain over no
    /// warp, and — when the search ran on the whole input — that warp's normalised features
    /// (bit for bit what [`MfccExtractor::mfcc_0_d_a`] and [`Self::normalise`] give them).
    fn search_warp(
        &self,
        v: &Vtln,
        base: &MfccExtractor,
        samples: &dyn Samples,
        speech: Option<(&[f32], &[f64])>,
    ) -> Result<(f64, f64, Option<Features>)> {
        let n_frames = base.config().num_frames(samples.n_samples());
        // The search reads the span from the first to the last frame that counts (padding
        // of digital silence is not searched through).
        let (lo, hi) = speech
            .and_then(|(_, w)| {
                let first = w.iter().position(|&x| x > 0.0)?;
                let last = w.iter().rposition(|&x| x > 0.0)?;
                Some((first, last + 1))
            })
            .unwrap_or((0, n_frames));
        let blocks: Vec<(usize, usize)> = search_blocks(hi - lo)
            .into_iter()
            .map(|(a, b)| (a + lo, b + lo))
            .collect();
        let whole = blocks == [(0, n_frames)];
        // The loudness and statistics weights of each block's frames.
        let per_block: Option<Vec<(&[f32], &[f64])>> =
            speech.map(|(l, w)| blocks.iter().map(|&(a, b)| (&l[a..b], &w[a..b])).collect());
        let weights: Option<Vec<f64>> = per_block
            .as_ref()
            .map(|p| p.iter().flat_map(|(_, w)| w.iter().copied()).collect());
        let shift = base.config().frame_shift;
        let window = base.config().window_size;
        let spectra = blocks
            .iter()
            .map(|&(a, b)| Ok(base.spectra(&samples.read(a * shift, (b - 1) * shift + window)?)?))
            .collect::<Result<Vec<_>>>()?;
        let features = |alpha: f64| -> Result<Features> {
            let ex = base.with_warp(warp_of(alpha))?;
            let mut all = Features::new(base.config().dim());
            for (k, s) in spectra.iter().enumerate() {
                let mut st = ex.static_cepstra_of(s)?;
                if let Some(p) = &per_block {
                    fill_quiet_frames(&mut st, p[k].0, p[k].1);
                }
                let full = append_dynamics(&st, ex.config().delta_window, ex.config().acc_window)?;
                all.extend(&full)?;
            }
            Ok(all)
        };
        // The frames that decide: the loudest share by the unwarped C0 of those that count in
        // the statistics (digital silence and dither never do).
        let plain = features(1.0)?;
        let c0: Vec<f32> = plain.column(mouthsync_audio::C0_COLUMN);
        let counted = weights.as_ref().filter(|w| w.iter().any(|&x| x > 0.0));
        let counts = |t: usize| counted.is_none_or(|w| w[t] > 0.0);
        let mut sorted: Vec<f32> = (0..c0.len())
            .filter(|&t| counts(t))
            .map(|t| c0[t])
            .collect();
        sorted.sort_by(f32::total_cmp);
        let at = ((sorted.len() as f64) * (1.0 - SEARCH_SPEECH_SHARE)) as usize;
        let cut = sorted[at.min(sorted.len() - 1)];
        let speech: Vec<usize> = (0..c0.len())
            .filter(|&t| c0[t] >= cut && counts(t))
            .collect();
        // The GMM's components at all the deciding frames of a warp as one matrix product.
        let packed = Packed::new([Some(&v.gmm)], 0..v.gmm.dim(), true);
        let score = |alpha: f64| -> Result<(f64, Features)> {
            let mut all = if alpha == 1.0 {
                plain.clone()
            } else {
                features(alpha)?
            };
            self.normalise_weighted(&mut all, weights.as_deref());
            let mut rows = Vec::with_capacity(speech.len() * all.dim);
            for &t in &speech {
                rows.extend_from_slice(all.row(t));
            }
            let mut lls = Vec::new();
            packed.block_lls(&rows, speech.len(), &mut lls);
            let total: f64 = lls
                .chunks_exact(packed.n_components().max(1))
                .map(log_sum_exp)
                .sum();
            Ok((total / speech.len().max(1) as f64, all))
        };
        let grid = |lo: f64, hi: f64, step: f64| -> Vec<f64> {
            let n = ((hi - lo) / step + 1e-9).floor() as usize;
            (0..=n).map(|k| round2(lo + step * k as f64)).collect()
        };
        let (at_one, one) = score(1.0)?;
        let mut best = (1.0, at_one);
        let mut best_features = whole.then_some(one);
        let consider = |a: f64, best: &mut (f64, f64), kept: &mut Option<Features>| {
            let (s, f) = score(a)?;
            if s > best.1 {
                *best = (a, s);
                if whole {
                    *kept = Some(f);
                }
            }
            Ok::<_, Error>(())
        };
        for a in grid(v.min, v.max, v.coarse_step) {
            consider(a, &mut best, &mut best_features)?;
        }
        let centre = best.0;
        let lo = (centre - v.coarse_step + v.fine_step).max(v.min);
        let hi = (centre + v.coarse_step - v.fine_step).min(v.max);
        for a in grid(lo, hi, v.fine_step) {
            if a != centre {
                consider(a, &mut best, &mut best_features)?;
            }
        }
        Ok((best.0, best.1 - at_one, best_features))
    }

    /// Causal CMVN for live input, started from the training statistics (`None` when the
    /// model has no CMVN).
    pub fn running_cmvn(&self) -> Result<Option<RunningCmvn>> {
        if !self.cmvn {
            return Ok(None);
        }
        RunningCmvn::new(
            self.prior_mean.clone(),
            self.prior_var.clone(),
            RUNNING_PRIOR_FRAMES,
            RUNNING_SPAN_FRAMES,
        )
        .map(Some)
        .map_err(|e| Error::Invalid(format!("the model's CMVN statistics: {e}")))
    }
}

/// Weight of the training statistics in the running CMVN, in frames (1 s).
pub const RUNNING_PRIOR_FRAMES: f64 = 100.0;
/// Time constant of the running CMVN's forgetting, in frames (3 s: a GRID sentence).
pub const RUNNING_SPAN_FRAMES: f64 = 300.0;

fn warp_of(alpha: f64) -> Option<FreqWarp> {
    (alpha != 1.0).then(|| FreqWarp::new(alpha))
}

fn round2(x: f64) -> f64 {
    (x * 100.0).round() / 100.0
}

/// 16 kHz samples read a piece at a time: a slice in memory, or a recording spooled to a
/// temporary file ([`SpooledAudio`]) when it is too long to hold.
pub trait Samples: Sync {
    /// Number of samples.
    fn n_samples(&self) -> usize;
    /// Samples `start..end`, clamped to the recording.
    fn read(&self, start: usize, end: usize) -> Result<Cow<'_, [f32]>>;
}

impl Samples for &[f32] {
    fn n_samples(&self) -> usize {
        self.len()
    }
    fn read(&self, start: usize, end: usize) -> Result<Cow<'_, [f32]>> {
        let end = end.min(self.len());
        Ok(Cow::Borrowed(&self[start.min(end)..end]))
    }
}

impl Samples for SpooledAudio {
    fn n_samples(&self) -> usize {
        self.len()
    }
    fn read(&self, start: usize, end: usize) -> Result<Cow<'_, [f32]>> {
        Ok(Cow::Owned(SpooledAudio::read(self, start, end)?))
    }
}

/// Frames of loudness computed at a time when a recording is read in pieces.
const LOUDNESS_BLOCK: usize = 10_000;

/// The samples under frames `a..b` (each a window from its frame's start).
pub fn frame_samples<'s>(
    samples: &'s dyn Samples,
    cfg: &MfccConfig,
    a: usize,
    b: usize,
) -> Result<Cow<'s, [f32]>> {
    samples.read(
        a * cfg.frame_shift,
        (b - 1) * cfg.frame_shift + cfg.window_size,
    )
}

/// A model's features of a recording too long to hold, made a span of frames at a time: every
/// frame bit for bit what [`SpeakerNorm::features`] gives it from the whole samples. The
/// statistics (loudness, warp, CMVN) come from passes over the recording when it is made.
pub struct SpanFeatures<'a> {
    samples: &'a dyn Samples,
    ex: MfccExtractor,
    n_frames: usize,
    /// The frames that do not count in the statistics, in order: the `i`-th takes the statics
    /// of the quiet frame `i % n_quiet` ([`fill_quiet_frames`]; `u32`: a frame index of 497
    /// days).
    uncounted: Vec<u32>,
    /// The statics of the quiet frames taken (row-major).
    quiet_statics: Vec<f32>,
    n_quiet: usize,
    /// The CMVN statistics (`None`: the model has no CMVN).
    cmvn: Option<(Vec<f64>, Vec<f64>)>,
    /// What was done to the features.
    pub adaptation: Adaptation,
}

impl SpeakerNorm {
    /// [`SpeakerNorm::features`] of `samples`, made a span at a time ([`SpanFeatures::span`]).
    pub fn span_features<'a>(
        &self,
        samples: &'a dyn Samples,
        choice: WarpChoice,
    ) -> Result<SpanFeatures<'a>> {
        let base = MfccExtractor::new(MfccConfig::default())?;
        let cfg = base.config().clone();
        let t0 = std::time::Instant::now();
        let n = cfg.num_frames(samples.n_samples());
        if n == 0 {
            return Err(Error::Invalid(
                "the audio is shorter than one analysis window".into(),
            ));
        }
        let mut loud = Vec::with_capacity(n);
        for a in (0..n).step_by(LOUDNESS_BLOCK) {
            let b = (a + LOUDNESS_BLOCK).min(n);
            loud.extend(frame_loudness_db(
                &frame_samples(samples, &cfg, a, b)?,
                b - a,
            ));
        }
        let weights = stats_weights_of(&loud);
        let speech = weights.as_deref().map(|w| (&loud[..], w));
        let (warp, estimated, gain) = match (choice, &self.vtln) {
            (WarpChoice::Off, _) | (WarpChoice::Auto, None) => (1.0, false, 0.0),
            (WarpChoice::Fixed(a), _) => (a, false, 0.0),
            (WarpChoice::Auto, Some(v)) => {
                let (a, gain, _) = self.search_warp(v, &base, samples, speech)?;
                (a, true, gain)
            }
        };
        let search_secs = t0.elapsed().as_secs_f64();
        let ex = base.with_warp(warp_of(warp))?;
        let (quiet, uncounted): (Vec<usize>, Vec<u32>) = match &weights {
            Some(w) => (
                quiet_frames(&loud, w),
                (0..n)
                    .filter(|&t| w[t] == 0.0)
                    .map(|t| u32::try_from(t).unwrap_or(u32::MAX))
                    .collect(),
            ),
            None => (Vec::new(), Vec::new()),
        };
        let uncounted = if quiet.is_empty() {
            Vec::new()
        } else {
            uncounted
        };
        // Only the first `uncounted.len()` quiet frames are ever taken.
        let n_quiet = quiet.len().min(uncounted.len());
        let mut quiet_statics = Vec::with_capacity(n_quiet * cfg.static_dim());
        for &q in &quiet[..n_quiet] {
            let one = ex.static_cepstra(&frame_samples(samples, &cfg, q, q + 1)?)?;
            quiet_statics.extend_from_slice(&one.data);
        }
        drop(quiet);
        let mut f = SpanFeatures {
            samples,
            ex,
            n_frames: n,
            uncounted,
            quiet_statics,
            n_quiet,
            cmvn: None,
            adaptation: Adaptation {
                warp,
                estimated,
                log_likelihood_gain: gain,
                cmvn: self.cmvn,
                search_secs,
            },
        };
        if self.cmvn {
            // Unweighted statistics are those of weights all 1 (the same sums).
            let ones;
            let w: &[f64] = match &weights {
                Some(w) => w,
                None => {
                    ones = vec![1.0; n];
                    &ones
                }
            };
            let mut m = ColumnMoments::new(cfg.dim());
            let spans = f.spans();
            for &(a, b) in &spans {
                m.add_to_mean(&f.raw_span(a, b)?.data, &w[a..b]);
            }
            m.end_mean();
            for &(a, b) in &spans {
                m.add_to_variance(&f.raw_span(a, b)?.data, &w[a..b]);
            }
            f.cmvn = Some(m.finish());
        }
        Ok(f)
    }
}

impl SpanFeatures<'_> {
    /// Frames of a span the statistics are gathered by.
    const SPAN: usize = 2_000;

    /// Number of frames of the recording.
    #[must_use]
    pub fn n_frames(&self) -> usize {
        self.n_frames
    }

    fn spans(&self) -> Vec<(usize, usize)> {
        (0..self.n_frames)
            .step_by(Self::SPAN)
            .map(|a| (a, (a + Self::SPAN).min(self.n_frames)))
            .collect()
    }

    /// The features of frames `a..b` before CMVN.
    fn raw_span(&self, a: usize, b: usize) -> Result<Features> {
        let cfg = self.ex.config();
        // Deltas of deltas reach this many frames either side.
        let margin = cfg.delta_window + cfg.acc_window;
        let lo = a.saturating_sub(margin);
        let hi = (b + margin).min(self.n_frames);
        let mut st = self
            .ex
            .static_cepstra(&frame_samples(self.samples, cfg, lo, hi)?)?;
        let dim = st.dim;
        let first = self.uncounted.partition_point(|&t| (t as usize) < lo);
        for (i, &t) in self.uncounted.iter().enumerate().skip(first) {
            let t = t as usize;
            if t >= hi {
                break;
            }
            let j = i % self.n_quiet;
            let row = &self.quiet_statics[j * dim..(j + 1) * dim];
            st.data[(t - lo) * dim..(t - lo + 1) * dim].copy_from_slice(row);
        }
        let full = append_dynamics(&st, cfg.delta_window, cfg.acc_window)?;
        let d = full.dim;
        Ok(Features::from_data(
            d,
            full.data[(a - lo) * d..(b - lo) * d].to_vec(),
        )?)
    }

    /// The normalised features of frames `a..b` (`a < b ≤ n_frames`).
    pub fn span(&self, a: usize, b: usize) -> Result<Features> {
        if a >= b || b > self.n_frames {
            return Err(Error::Invalid(format!(
                "frames {a}..{b} of a recording of {} frames",
                self.n_frames
            )));
        }
        let mut f = self.raw_span(a, b)?;
        if let Some((mean, var)) = &self.cmvn {
            apply_cmvn(&mut f, mean, var);
        }
        Ok(f)
    }
}

/// Frame spans `[a, b)` the warp search reads: everything when short, else blocks of
/// [`SEARCH_BLOCK`] frames spread evenly over the input.
fn search_blocks(n_frames: usize) -> Vec<(usize, usize)> {
    if n_frames <= SEARCH_FRAMES {
        return vec![(0, n_frames)];
    }
    let k = SEARCH_FRAMES / SEARCH_BLOCK;
    let stride = (n_frames - SEARCH_BLOCK) / (k - 1);
    (0..k)
        .map(|i| (i * stride, i * stride + SEARCH_BLOCK))
        .collect()
}

/// Trains what a [`SpeakerNorm`] needs from the raw training features (row-major `T × 39`
/// per utterance): the prior statistics, and with `vtln` the GMM of the normalised frames
/// (`components` components, every `stride`-th frame).
pub fn train(raw: &[&[f32]], cmvn_on: bool, vtln: bool, components: usize) -> Result<SpeakerNorm> {
    let dim = mouthsync_models::data::AUDIO_DIM;
    let mut all = Features::new(dim);
    let mut norm_rows: Vec<f32> = Vec::new();
    // At most ~60 000 frames for the GMM.
    let total: usize = raw.iter().map(|u| u.len() / dim).sum();
    let stride = (total / 60_000).max(1);
    for u in raw {
        let f = Features::from_data(dim, u.to_vec())?;
        all.extend(&f)?;
        let mut g = f;
        if cmvn_on {
            cmvn(&mut g);
        }
        for t in (0..g.n_frames()).step_by(stride) {
            norm_rows.extend_from_slice(g.row(t));
        }
    }
    let (prior_mean, prior_var) = mouthsync_audio::column_stats(&all);
    let vtln = if vtln {
        let floor = mouthsync_hmm::gmm::VarianceFloor::from_data(&norm_rows, dim, 0.01)?;
        let gmm = mouthsync_models::avam::bank::train_gmm(
            &norm_rows,
            dim,
            &mouthsync_models::avam::bank::GmmTraining {
                max_mix: components,
                min_frames_per_mix: 100.0,
                iterations: 2,
                floor: &floor,
            },
        )
        .map_err(|e| Error::Invalid(format!("VTLN GMM: {e}")))?;
        Some(Vtln::new(gmm))
    } else {
        None
    };
    Ok(SpeakerNorm {
        cmvn: cmvn_on,
        vtln,
        prior_mean,
        prior_var,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn search_blocks_cover_short_input_whole_and_spread_over_long_input() {
        assert_eq!(search_blocks(300), vec![(0, 300)]);
        let b = search_blocks(60_000);
        assert_eq!(b.len(), SEARCH_FRAMES / SEARCH_BLOCK);
        assert_eq!(b[0].0, 0);
        assert!(b.last().unwrap().1 <= 60_000 && b.last().unwrap().1 > 59_000);
        assert!(b.windows(2).all(|w| w[0].1 <= w[1].0));
    }

    #[test]
    fn warp_choices_parse() {
        assert_eq!("auto".parse::<WarpChoice>(), Ok(WarpChoice::Auto));
        assert_eq!("off".parse::<WarpChoice>(), Ok(WarpChoice::Off));
        assert_eq!("0.9".parse::<WarpChoice>(), Ok(WarpChoice::Fixed(0.9)));
        assert!("3".parse::<WarpChoice>().is_err());
        assert!("x".parse::<WarpChoice>().is_err());
    }
}
