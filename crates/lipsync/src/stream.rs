//! Live lip sync: audio in as it arrives, a frame out every 10 ms with a fixed, bounded delay.
//!
//! Fixed-lag inference over a sliding window: every `hop` frames the AVAM is run (DBN
//! inversion and posteriors, exactly as offline) over the last `context + hop + lag` frames,
//! and the frames that now have `lag` frames of future behind them are emitted. A frame's
//! posteriors therefore see `lag` (up to `lag + hop − 1`) frames of the future and at least
//! `context` frames of the past; memory holds one window whatever the length of the stream.
//! Latency (frame `i` at `i` × 10 ms is out once the audio up to `i` × 10 ms + latency has
//! come in) = MFCC look-ahead (the 25 ms window's 15 ms past the frame, 40 ms of delta context)
//! + `lag` + `hop` frames, and then the compute time of one window.
//!
//! Shapes are decided per frame as offline; the minimum hold is applied causally (a new shape
//! replaces the current one only after the current has been shown for `min_hold`).
//!
//! Phones come from where offline takes them: on a voice other than the models' own the
//! speaker-independent recogniser decodes the stream as it arrives
//! ([`mouthsync_sphinx::live::LivePhones`]) and its best path so far clamps each window's
//! AVAM as recognised phones clamp an offline analysis; which voice it is
//! ([`crate::PhoneSource::Auto`]) is decided on the first [`VOICE_DECISION_FRAMES`] frames of
//! sound, before which the AVAM's own phone loop runs.
//!
//! Silence is handled as offline: frames at the level of digital silence or dither, or far
//! below the speech so far, are normalised by the running CMVN without moving its statistics
//! and are left out of the audio the warp is estimated on, so a pause does not change how
//! the speech after it is heard; audio at the level of digital silence or dither is explicit
//! silence (`hushed`), shown as the rest shape.

use super::shapes::{Shape, ShapeRules, ShapeSet};
use super::transcript::{self, PhoneSpan};
use super::{
    frame_loudness, recognise, Frame, LipSync, PhoneSource, FRAME_RATE, HUSHED_DB,
    TRAINING_VOICE_FLOOR,
};
use crate::error::{Error, Result};
use crate::speaker::{WarpChoice, STATS_FLOOR_DB, STATS_RANGE_DB};
use mouthsync_audio::{DeltaStream, Features, FreqWarp, MfccConfig, MfccStream, RunningCmvn};
use mouthsync_data::{Frames, AUDIO_DIM};
use std::collections::VecDeque;

/// Window settings of the stream (frames of 10 ms).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StreamConfig {
    /// Future frames every emitted frame's inference sees.
    pub lag: usize,
    /// Frames emitted per window.
    pub hop: usize,
    /// Past frames each window re-reads (the phone loop's memory).
    pub context: usize,
}

impl Default for StreamConfig {
    fn default() -> Self {
        StreamConfig {
            lag: 15,
            hop: 5,
            context: 60,
        }
    }
}

/// Frames of audio beyond a frame's start that its MFCC row needs: the 25 ms window reaches
/// 15 ms past the frame's 10 ms, and the deltas and accelerations need two frames each of
/// the future (40 ms).
const MFCC_LOOKAHEAD_MS: f64 = 55.0;
/// The longest hop: frames emitted per window run.
const MAX_HOP: usize = 5;

impl StreamConfig {
    /// Settings for a target latency (ms, 80 to 2000): the latency [`StreamConfig::latency_ms`]
    /// gives is the largest multiple of 10 ms plus the MFCC look-ahead that does not exceed
    /// it; the hop is 5 frames (fewer when the target leaves no room) and the lag takes the
    /// rest.
    pub fn for_latency_ms(ms: f64) -> Result<Self> {
        if !(ms.is_finite() && (80.0..=2000.0).contains(&ms)) {
            return Err(Error::Invalid(
                "--latency-ms must be 80 to 2000 (ms)".into(),
            ));
        }
        // lag + hop in frames; at 80 ms it is 2.
        let total = ((ms - MFCC_LOOKAHEAD_MS) / 10.0).floor() as usize;
        let hop = MAX_HOP.min(total - 1);
        Ok(StreamConfig {
            lag: total - hop,
            hop,
            context: 60,
        })
    }

    /// The latency, excluding compute: frame `i` (at `i` × 10 ms) is out once the audio up to
    /// `i` × 10 ms + this has arrived. It is exact for the first frame of each hop; the others
    /// of the hop come out with it, up to (hop − 1) × 10 ms sooner after their own audio.
    pub fn latency_ms(&self) -> f64 {
        MFCC_LOOKAHEAD_MS + 10.0 * (self.lag + self.hop) as f64
    }
}

/// One emitted frame.
#[derive(Debug, Clone, PartialEq)]
pub struct StreamFrame {
    /// Frame index (frame `i` starts at `i × 10 ms`).
    pub index: usize,
    pub shape: Shape,
    pub frame: Frame,
}

impl StreamFrame {
    /// Start time of the frame, seconds.
    pub fn time(&self) -> f64 {
        self.index as f64 / FRAME_RATE
    }
}

/// A streaming windowed-sinc resampler to 16 kHz (any input rate), so live input at 44.1 or
/// 48 kHz needs no whole-file resampling.
#[derive(Debug, Clone)]
pub struct StreamResampler {
    ratio: f64,
    cutoff: f64,
    half: usize,
    buf: VecDeque<f32>,
    /// Input index of `buf[0]`.
    base: usize,
    /// Next output sample.
    out_n: usize,
}

impl StreamResampler {
    /// From `rate` Hz to 16 kHz.
    pub fn new(rate: u32) -> Result<Self> {
        if !(4_000..=384_000).contains(&rate) {
            return Err(Error::Invalid(format!(
                "sample rate {rate} Hz is not supported (4 kHz – 384 kHz)"
            )));
        }
        let ratio = f64::from(rate) / 16_000.0;
        Ok(StreamResampler {
            ratio,
            cutoff: (1.0 / ratio).min(1.0) * 0.95,
            half: 16 * ratio.max(1.0).ceil() as usize,
            buf: VecDeque::new(),
            base: 0,
            out_n: 0,
        })
    }

    fn at(&self, pos: f64) -> f32 {
        let c = pos.floor() as i64;
        let mut acc = 0.0f64;
        let mut wsum = 0.0f64;
        let h = self.half as i64;
        for k in (c - h + 1)..=(c + h) {
            let i = k - self.base as i64;
            let x = if i < 0 {
                0.0
            } else {
                f64::from(*self.buf.get(i as usize).unwrap_or(&0.0))
            };
            let d = pos - k as f64;
            let arg = std::f64::consts::PI * d * self.cutoff;
            let sinc = if arg.abs() < 1e-9 {
                1.0
            } else {
                arg.sin() / arg
            };
            let win = 0.5 + 0.5 * (std::f64::consts::PI * d / (h as f64 + 1.0)).cos();
            let w = sinc * win;
            acc += x * w;
            wsum += w;
        }
        if wsum.abs() > 1e-12 {
            (acc / wsum) as f32
        } else {
            0.0
        }
    }

    /// Adds input; returns the 16 kHz samples now computable.
    pub fn push(&mut self, input: &[f32]) -> Vec<f32> {
        if (self.ratio - 1.0).abs() < 1e-12 {
            return input.to_vec();
        }
        self.buf.extend(input.iter().copied());
        self.drain(false)
    }

    /// The remaining output at the end of the stream.
    pub fn finish(&mut self) -> Vec<f32> {
        if (self.ratio - 1.0).abs() < 1e-12 {
            return Vec::new();
        }
        self.drain(true)
    }

    fn drain(&mut self, end: bool) -> Vec<f32> {
        let have = self.base + self.buf.len();
        let mut out = Vec::new();
        loop {
            let pos = self.out_n as f64 * self.ratio;
            let need = pos.floor() as usize + self.half + 1;
            if pos >= have as f64 || (!end && need > have) {
                break;
            }
            out.push(self.at(pos));
            self.out_n += 1;
        }
        // Drop what no later output needs.
        let keep_from =
            ((self.out_n as f64 * self.ratio).floor() as usize).saturating_sub(self.half + 1);
        while self.base < keep_from && !self.buf.is_empty() {
            self.buf.pop_front();
            self.base += 1;
        }
        out
    }
}

/// A histogram of frame loudness (dB full scale, 0.5 dB bins from −100 dB): quantiles of
/// everything heard so far in constant memory.
#[derive(Debug, Clone)]
struct LoudnessHistogram {
    bins: Vec<u64>,
    total: u64,
}

impl LoudnessHistogram {
    const LOW: f32 = -100.0;
    const STEP: f32 = 0.5;
    const N: usize = 240;

    fn new() -> Self {
        LoudnessHistogram {
            bins: vec![0; Self::N],
            total: 0,
        }
    }

    fn add(&mut self, db: f32) {
        let i = ((db - Self::LOW) / Self::STEP).floor().max(0.0) as usize;
        self.bins[i.min(Self::N - 1)] += 1;
        self.total += 1;
    }

    /// The `q` quantile (the bin's lower edge), `None` before the first frame.
    fn quantile(&self, q: f64) -> Option<f32> {
        if self.total == 0 {
            return None;
        }
        let rank = ((self.total - 1) as f64 * q) as u64;
        let mut seen = 0;
        for (i, &c) in self.bins.iter().enumerate() {
            seen += c;
            if seen > rank {
                return Some(Self::LOW + Self::STEP * i as f32);
            }
        }
        None
    }
}

/// The quantile of the counted frames' loudness that is the loud level.
const LOUD_QUANTILE: f64 = 0.9;
/// Counted frames at or below this quantile of their loudness are the quiet background whose
/// cepstra stand in for digital silence (as offline).
const QUIET_QUANTILE: f64 = 0.1;
/// The quiet background's frames kept (the latest).
const QUIET_FRAMES: usize = 50;

/// Frames of sound (those counted in the statistics) on which the stream decides whether the
/// voice is the models' own ([`crate::PhoneSource::Auto`]).
pub const VOICE_DECISION_FRAMES: usize = 50;

/// Whose phones the stream's windows are clamped to.
enum Voice {
    /// Not known yet: the sums of the training-voice fit over the frames counted so far.
    Undecided { sums: (f64, f64), frames: usize },
    /// The models' own: their phone loop.
    Own,
    /// Another: the recogniser's live phones.
    Other,
}

/// The streaming analyser.
pub struct LipStream<'a> {
    lipsync: &'a LipSync,
    cfg: StreamConfig,
    rules: ShapeRules,
    set: ShapeSet,
    mfcc: MfccStream,
    deltas: DeltaStream,
    /// Feature rows of frames `feat_base..`.
    feats: VecDeque<[f32; AUDIO_DIM]>,
    feat_base: usize,
    /// 16 kHz samples from sample `sample_base`.
    samples: VecDeque<f32>,
    sample_base: usize,
    next_emit: usize,
    current: Option<(Shape, usize)>,
    /// Causal CMVN of the feature rows (when the model has CMVN).
    cmvn: Option<RunningCmvn>,
    /// The last [`WARP_WINDOW`] samples above the level of digital silence, which the VTLN
    /// warp is re-estimated on.
    recent: VecDeque<f32>,
    /// Samples added to `recent` so far.
    samples_in: usize,
    /// Sample count at which the warp is next re-estimated (`usize::MAX`: never).
    next_warp_at: usize,
    /// The warp the features are made with now.
    warp: f64,
    /// Samples not yet a whole 10 ms block of the warp's audio.
    warp_carry: Vec<f32>,
    /// Loudness of the frames counted in the CMVN statistics so far (the loud level).
    counted: LoudnessHistogram,
    /// Frames of static cepstra made so far.
    n_statics: usize,
    /// Whether each frame made but not yet normalised counts in the statistics.
    counts: VecDeque<bool>,
    /// Static cepstra of the latest quietest counted frames, the stand-ins for digital
    /// silence (taken in turn).
    quiet: VecDeque<Vec<f32>>,
    quiet_next: usize,
    /// Whether the last frame was silence with nothing to stand in for it.
    after_unfilled: bool,
    /// Whether each frame of `feats` counted in the statistics.
    feat_counts: VecDeque<bool>,
    voice: Voice,
    /// The recogniser's phones of the stream, while the voice may be another's.
    phones: Option<mouthsync_sphinx::live::LivePhones<'static>>,
}

/// Samples the live warp search reads (the last 5 s).
const WARP_WINDOW: usize = 5 * 16_000;
/// The first warp estimate after 2 s of input, then every 5 s.
const FIRST_WARP_AT: usize = 2 * 16_000;

impl<'a> LipStream<'a> {
    /// A stream over an analyser.
    pub fn new(
        lipsync: &'a LipSync,
        cfg: StreamConfig,
        rules: ShapeRules,
        set: ShapeSet,
    ) -> Result<Self> {
        if cfg.lag == 0 || cfg.hop == 0 {
            return Err(Error::Invalid(
                "stream lag and hop must be >= 1 frame".into(),
            ));
        }
        rules.validate()?;
        let norm = &lipsync.model().speaker_norm;
        let (warp, next_warp_at) = match (lipsync.warp, &norm.vtln) {
            (WarpChoice::Fixed(a), _) => (a, usize::MAX),
            (WarpChoice::Auto, Some(_)) => (1.0, FIRST_WARP_AT),
            _ => (1.0, usize::MAX),
        };
        let mc = MfccConfig {
            warp: (warp != 1.0).then(|| FreqWarp::new(warp)),
            ..Default::default()
        };
        let voice = match lipsync.phone_source {
            PhoneSource::Avam => Voice::Own,
            PhoneSource::Recognised => Voice::Other,
            PhoneSource::Auto if norm.vtln.is_none() => Voice::Other,
            PhoneSource::Auto => Voice::Undecided {
                sums: (0.0, 0.0),
                frames: 0,
            },
        };
        let phones = match voice {
            Voice::Own => None,
            _ => Some(
                recognise::sphinx()?
                    .live()
                    .map_err(Error::recogniser("live phone recognition"))?,
            ),
        };
        Ok(LipStream {
            voice,
            phones,
            cmvn: norm.running_cmvn()?,
            recent: VecDeque::new(),
            samples_in: 0,
            next_warp_at,
            warp,
            warp_carry: Vec::new(),
            counted: LoudnessHistogram::new(),
            n_statics: 0,
            counts: VecDeque::new(),
            quiet: VecDeque::new(),
            quiet_next: 0,
            after_unfilled: false,
            feat_counts: VecDeque::new(),
            lipsync,
            cfg,
            rules,
            set,
            deltas: DeltaStream::for_config(&mc)?,
            mfcc: MfccStream::new(mc)?,
            feats: VecDeque::new(),
            feat_base: 0,
            samples: VecDeque::new(),
            sample_base: 0,
            next_emit: 0,
            current: None,
        })
    }

    /// Frames analysed so far.
    fn n_feats(&self) -> usize {
        self.feat_base + self.feats.len()
    }

    /// Loudness (dB full scale) of frame `t`'s 25 ms window, from the samples kept.
    fn loudness_of(&self, t: usize) -> f32 {
        let a = (t * 160).saturating_sub(self.sample_base);
        let b = (a + 400).min(self.samples.len());
        let a = a.min(b);
        let e: f64 = self
            .samples
            .range(a..b)
            .map(|&s| f64::from(s) * f64::from(s))
            .sum();
        mouthsync_audio::power_db(e, b - a)
    }

    /// Decides for each new frame of static cepstra whether it counts in the statistics (as
    /// offline: not digital silence, dither or anything far below the voice so far), and
    /// gives the frames that do not the cepstra of the quietest counted frames so far, in
    /// turn (the room's own background, as offline, when there has been one).
    ///
    /// Returns the rows where speech begins after frames that had no stand-in (digital
    /// silence before any background was heard).
    fn prepare_statics(&mut self, statics: &mut Features) -> Vec<usize> {
        let dim = statics.dim;
        let mut onsets = Vec::new();
        for k in 0..statics.n_frames() {
            let l = self.loudness_of(self.n_statics);
            self.n_statics += 1;
            let level = self.counted.quantile(LOUD_QUANTILE);
            let counts = l >= STATS_FLOOR_DB && level.is_none_or(|v| l >= v - STATS_RANGE_DB);
            let row = &mut statics.data[k * dim..(k + 1) * dim];
            if counts {
                self.counted.add(l);
                let quiet = self.counted.quantile(QUIET_QUANTILE).unwrap_or(l);
                if l <= quiet + LoudnessHistogram::STEP {
                    self.quiet.push_back(row.to_vec());
                    if self.quiet.len() > QUIET_FRAMES {
                        self.quiet.pop_front();
                    }
                }
            } else if !self.quiet.is_empty() {
                let q = &self.quiet[self.quiet_next % self.quiet.len()];
                self.quiet_next += 1;
                row.copy_from_slice(q);
            }
            let unfilled = !counts && self.quiet.is_empty();
            if counts && self.after_unfilled && self.n_statics > 1 {
                onsets.push(k);
            }
            self.after_unfilled = unfilled;
            self.counts.push_back(counts);
        }
        onsets
    }

    fn add_features(&mut self, f: &Features) {
        for k in 0..f.n_frames() {
            // The statistics follow the voice: silence far below it is normalised by them
            // without moving them.
            let counts = self.counts.pop_front().unwrap_or(true);
            self.feat_counts.push_back(counts);
            let mut row = [0f32; AUDIO_DIM];
            row.copy_from_slice(f.row(k));
            if let Some(c) = &mut self.cmvn {
                if counts {
                    c.normalise(&mut row);
                } else {
                    c.normalise_only(&mut row);
                }
            }
            if counts {
                self.weigh_voice(&row);
            }
            self.feats.push_back(row);
        }
    }

    /// Adds a frame of sound to the decision whose voice it is, and decides once there are
    /// enough (offline decides on the whole recording's speech, with the same floor).
    fn weigh_voice(&mut self, row: &[f32; AUDIO_DIM]) {
        let Voice::Undecided { sums, frames } = &mut self.voice else {
            return;
        };
        self.lipsync.add_voice_fit(row, AUDIO_DIM, None, sums);
        *frames += 1;
        if *frames >= VOICE_DECISION_FRAMES {
            let own = self
                .lipsync
                .voice_fit_of(*sums)
                .is_some_and(|f| f >= TRAINING_VOICE_FLOOR);
            self.voice = if own { Voice::Own } else { Voice::Other };
            if own {
                self.phones = None;
            }
        }
    }

    /// The recogniser's phone states of frames `w0..w1` (its best path so far; frames it has
    /// not decoded yet continue its last phone), or `None` while the voice may be the models'
    /// own.
    fn window_labels(&self, w0: usize, w1: usize) -> Result<Option<Vec<(u16, u8)>>> {
        let (Voice::Other, Some(live)) = (&self.voice, &self.phones) else {
            return Ok(None);
        };
        let path = live.path_since(w0);
        if path.segments.is_empty() {
            return Ok(None);
        }
        let rec = recognise::sphinx()?;
        let mut spans: Vec<PhoneSpan> = recognise::spans_of(rec, &path)?
            .into_iter()
            .filter(|s| s.end > w0 as f64 / FRAME_RATE)
            .map(|s| PhoneSpan {
                start: (s.start - w0 as f64 / FRAME_RATE).max(0.0),
                end: s.end - w0 as f64 / FRAME_RATE,
                ..s
            })
            .collect();
        if let Some(last) = spans.last_mut() {
            last.end = last.end.max((w1 - w0) as f64 / FRAME_RATE);
        }
        Ok(Some(transcript::frame_states(&spans, w1 - w0)?))
    }

    /// Adds samples to the audio the warp is estimated on, a 10 ms block at a time, leaving
    /// out blocks at the level of digital silence or dither.
    fn add_warp_audio(&mut self, samples16k: &[f32]) {
        self.warp_carry.extend_from_slice(samples16k);
        let whole = self.warp_carry.len() / 160 * 160;
        for block in self.warp_carry[..whole].chunks_exact(160) {
            let e: f64 = block.iter().map(|&s| f64::from(s) * f64::from(s)).sum();
            if mouthsync_audio::power_db(e, block.len()) >= STATS_FLOOR_DB {
                self.recent.extend(block.iter().copied());
                self.samples_in += block.len();
            }
        }
        self.warp_carry.drain(..whole);
        while self.recent.len() > WARP_WINDOW {
            self.recent.pop_front();
        }
    }

    /// The warp factor the features are being made with.
    pub fn warp(&self) -> f64 {
        self.warp
    }

    /// Re-estimates the VTLN warp on the recent samples when it is due; frames after this
    /// point use the new warp.
    fn update_warp(&mut self) -> Result<()> {
        if self.samples_in < self.next_warp_at {
            return Ok(());
        }
        self.next_warp_at = self.samples_in + WARP_WINDOW;
        let recent: Vec<f32> = self.recent.iter().copied().collect();
        if let Some((a, _)) = self.lipsync.model().speaker_norm.estimate_warp(&recent)? {
            if a != self.warp {
                self.warp = a;
                self.mfcc.set_warp((a != 1.0).then(|| FreqWarp::new(a)))?;
            }
        }
        Ok(())
    }

    /// Adds 16 kHz samples; returns the frames now final.
    pub fn push(&mut self, samples16k: &[f32]) -> Result<Vec<StreamFrame>> {
        if samples16k.iter().any(|s| !s.is_finite()) {
            return Err(Error::NonFiniteAudio);
        }
        self.samples.extend(samples16k.iter().copied());
        if let Some(live) = &mut self.phones {
            live.push(samples16k)
                .map_err(Error::recogniser("live phone recognition"))?;
        }
        if self.next_warp_at != usize::MAX {
            self.add_warp_audio(samples16k);
        }
        self.update_warp()?;
        let mut statics = self.mfcc.push(samples16k)?;
        let onsets = self.prepare_statics(&mut statics);
        // At an onset after silence nothing stood in for, the deltas start afresh, as at the
        // start of a recording (digital zeros are not the past of the speech).
        let dim = statics.dim;
        let mut from = 0;
        for at in onsets.into_iter().chain([statics.n_frames()]) {
            if at > from {
                let part = Features::from_data(dim, statics.data[from * dim..at * dim].to_vec())?;
                let full = self.deltas.push(&part)?;
                self.add_features(&full);
            }
            if at < statics.n_frames() {
                let fresh = DeltaStream::for_config(&MfccConfig::default())?;
                let full = std::mem::replace(&mut self.deltas, fresh).finish();
                self.add_features(&full);
            }
            from = at;
        }
        let mut out = Vec::new();
        while self.n_feats() >= self.next_emit + self.cfg.hop + self.cfg.lag {
            let upto = self.next_emit + self.cfg.hop;
            out.extend(self.run(upto)?);
        }
        Ok(out)
    }

    /// Ends the stream: the remaining frames.
    pub fn finish(mut self) -> Result<Vec<StreamFrame>> {
        let full = std::mem::replace(&mut self.deltas, DeltaStream::new(13, 2, 2)?).finish();
        self.add_features(&full);
        if let Some(live) = &mut self.phones {
            live.finish()
                .map_err(Error::recogniser("live phone recognition"))?;
        }
        let mut out = Vec::new();
        while self.next_emit < self.n_feats() {
            let upto = (self.next_emit + self.cfg.hop).min(self.n_feats());
            out.extend(self.run(upto)?);
        }
        Ok(out)
    }

    /// Analyses the window ending at the newest frame and emits frames `next_emit..upto`.
    fn run(&mut self, upto: usize) -> Result<Vec<StreamFrame>> {
        let mut w0 = self
            .next_emit
            .saturating_sub(self.cfg.context)
            .max(self.feat_base);
        // The past the window reads starts after digital silence (frames that did not count),
        // as the recording itself would start there: silence before the speech does not
        // change how the speech is heard.
        if let Some(k) = (w0..self.next_emit)
            .rev()
            .find(|&t| !self.feat_counts[t - self.feat_base])
        {
            w0 = k + 1;
        }
        let w1 = self.n_feats().min(upto + self.cfg.lag);
        let n = w1 - w0;
        let mut mfcc = Vec::with_capacity(n * AUDIO_DIM);
        for row in self.feats.range(w0 - self.feat_base..w1 - self.feat_base) {
            mfcc.extend_from_slice(row);
        }
        let labels = self.window_labels(w0, w1)?;
        let frames = self
            .lipsync
            .analyse_features(&Frames::with_frames(mfcc, n)?, labels.as_deref())?;
        // Loudness of the emitted frames.
        let s0 = (self.next_emit * 160).saturating_sub(self.sample_base);
        let samples: Vec<f32> = self
            .samples
            .range(s0.min(self.samples.len())..)
            .copied()
            .collect();
        let loud = frame_loudness(&samples, upto - self.next_emit);
        let min_hold = (self.rules.min_hold * FRAME_RATE).round() as usize;
        let mut out = Vec::with_capacity(upto - self.next_emit);
        for (k, t) in (self.next_emit..upto).enumerate() {
            let mut f = frames[t - w0].clone();
            f.loudness_db = loud[k];
            // Explicit silence is audio at the level of digital silence or dither: the
            // recording's own noise floor, which offline takes from the whole recording, is
            // not known yet, and one guessed from the first frames hushes the quiet onsets
            // of speech.
            f.evidence.hushed = loud[k] < HUSHED_DB;
            let proposed = self.set.map(self.rules.decide(&f.evidence));
            let shape = match self.current {
                Some((cur, since)) if cur != proposed && t - since < min_hold => cur,
                Some((cur, _)) if cur == proposed => cur,
                _ => {
                    self.current = Some((proposed, t));
                    proposed
                }
            };
            out.push(StreamFrame {
                index: t,
                shape,
                frame: f,
            });
        }
        self.next_emit = upto;
        // Keep only what the next window reads.
        let keep = self.next_emit.saturating_sub(self.cfg.context);
        while self.feat_base < keep && !self.feats.is_empty() {
            self.feats.pop_front();
            self.feat_counts.pop_front();
            self.feat_base += 1;
        }
        let keep_s = self.next_emit * 160;
        while self.sample_base < keep_s && !self.samples.is_empty() {
            self.samples.pop_front();
            self.sample_base += 1;
        }
        Ok(out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn resampler_keeps_a_tone_and_the_length() {
        let f = 440.0;
        let input: Vec<f32> = (0..48_000)
            .map(|i| (2.0 * std::f64::consts::PI * f * i as f64 / 48_000.0).sin() as f32 * 0.5)
            .collect();
        let mut r = StreamResampler::new(48_000).unwrap();
        let mut out = Vec::new();
        for chunk in input.chunks(777) {
            out.extend(r.push(chunk));
        }
        out.extend(r.finish());
        assert!((out.len() as i64 - 16_000).abs() <= 1, "{}", out.len());
        // Compare with the analytic tone away from the edges.
        let mut err = 0.0f64;
        for (i, &y) in out.iter().enumerate().skip(200).take(15_000) {
            let x = (2.0 * std::f64::consts::PI * f * i as f64 / 16_000.0).sin() * 0.5;
            err = err.max((x - f64::from(y)).abs());
        }
        assert!(err < 0.02, "max error {err}");
        assert!(StreamResampler::new(100).is_err());
    }

    #[test]
    fn latency_settings() {
        let c = StreamConfig::for_latency_ms(200.0).unwrap();
        assert!(c.latency_ms() <= 200.0 + 1e-9, "{c:?}");
        assert!(c.lag >= 1);
        assert!(StreamConfig::for_latency_ms(10.0).is_err());
    }
}
