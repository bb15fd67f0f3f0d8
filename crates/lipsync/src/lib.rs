//! Lip sync for animators and live avatars: mouth cues in Rhubarb Lip Sync's formats,
//! continuous articulator tracks and a streaming analyser, all driven by the AVAM.
//!
//! ```text
//! speech ─► MFCC ─► AVAM: DBN inversion (visual parameters) ─► opening read-out ─┐
//!                        └► posteriors over (q, articulators) ─► articulator marginals,
//!                                                               silence, shape evidence ─┴► Analysis
//! Analysis ─► shapes per 10 ms frame ─► cues (min hold) ─► TSV / JSON / XML / Moho DAT  (cues)
//!          └► per-frame posteriors, opening, ARKit-style weights ─► JSON / CSV            (tracks)
//! ```
//!
//! The phones come from the speaker-independent recogniser ([`recognise`]: the CMU Sphinx
//! en-us model, adapted to the voice) or, for a known transcript (`Constraint::Dialog`), its
//! forced alignment; a voice that fits the AVAM's training voice ([`TRAINING_VOICE_FLOOR`])
//! keeps the AVAM's own phone loop and, for a transcript, the bundled monophone aligner.
//! External phone timings (`Constraint::Phones`) are used as they are. With labels, the
//! AVAM's phone states are clamped to them and its articulators stay free to lag
//! and lead, and every frame carries its label's [`shapes::Label`], which decides the
//! shape where the label is decisive (closed lips on M, B, P and nowhere else, rest only in
//! labelled silence; see [`shapes`]).
//!
//! # Example
//!
//! ```
//! use mouthsync_lipsync::{Constraint, LipSync};
//! use mouthsync_lipsync::shapes::{ShapeRules, ShapeSet};
//! use mouthsync_lipsync::export::to_tsv;
//!
//! # fn main() -> mouthsync_lipsync::Result<()> {
//! let lipsync = LipSync::bundled()?; // the AVAM compiled into the library
//! // 16 kHz mono samples (here a second of a vowel-like buzz; `analyse_file` reads files).
//! let samples: Vec<f32> = (0..16_000)
//!     .map(|i| 0.3 * ((i as f32 * 0.05).sin() + 0.5 * (i as f32 * 0.11).sin()))
//!     .collect();
//! let analysis = lipsync.analyse(&samples, &Constraint::None)?;
//! assert_eq!(analysis.frames.len(), 98); // one per 10 ms (25 ms windows)
//! let set = ShapeSet::default();
//! let cues = analysis.cues(&ShapeRules::default(), &set);
//! let tsv = to_tsv(&cues, analysis.duration, &set);
//! assert!(tsv.starts_with("0.00\t"));
//! // Continuous controls: lip rounding and jaw opening of every 10 ms frame.
//! for f in &analysis.frames {
//!     let rounded = f.posterior(mouthsync_lipsync::LipRounding::Rounded);
//!     assert!((0.0..=1.0).contains(&rounded) && (0.0..=1.0).contains(&f.opening));
//! }
//! # Ok(()) }
//! ```
//!
//! Streaming, for live avatars ([`stream::LipStream`]):
//!
//! ```
//! use mouthsync_lipsync::{LipSync, stream::{LipStream, StreamConfig}};
//! use mouthsync_lipsync::shapes::{ShapeRules, ShapeSet};
//! # fn main() -> mouthsync_lipsync::Result<()> {
//! let lipsync = LipSync::bundled()?;
//! let cfg = StreamConfig::for_latency_ms(150.0)?;
//! let mut live = LipStream::new(&lipsync, cfg, ShapeRules::default(), ShapeSet::default())?;
//! let mut n = 0;
//! for packet in vec![0.0f32; 16_000].chunks(160) {
//!     // 10 ms packets of 16 kHz audio as they arrive
//!     for frame in live.push(packet)? {
//!         let _ = (frame.time(), frame.shape, frame.frame.opening);
//!         n += 1;
//!     }
//! }
//! n += live.finish()?.len();
//! assert_eq!(n, 98);
//! # Ok(()) }
//! ```

#![forbid(unsafe_code)]

pub mod aligner;
pub mod blob;
pub mod bundled;
pub mod error;
pub mod export;
pub mod lexicon;
pub mod long;
pub mod model;
pub mod openness;
pub mod phones;
pub mod recognise;
pub mod shapes;
pub mod speaker;
pub mod stream;
pub mod tracks;
pub mod transcript;

use crate::aligner::DialogAligner;
use crate::model::{chunk_spans, chunk_weight, AnalysisModel, System};
pub use error::{Error, Result};
pub use long::{AnalysisSink, LONG_INPUT_FRAMES};
use mouthsync_data::{Frames, Mfcc, STATES_PER_PHONE, VISUAL_DIM};
use mouthsync_hmm::Posteriors;
pub use mouthsync_models::avam::articulators::{
    Articulator, ArticulatorValue, LipRounding, Manner, TeethShow, TongueShow, Velum, Voicing,
};
use mouthsync_models::avam::articulators::{Config, CARDINALITIES};
use mouthsync_models::avam::Avam;
use mouthsync_models::invert::Invert;
use mouthsync_phonetics::{HH as PHONE_HH, N_PHONES, SIL as PHONE_SIL, SP as PHONE_SP};
use openness::OpennessHead;
use shapes::{Cue, Label, PhoneClass, Shape, ShapeEvidence, ShapeRules, ShapeSet};
use std::path::Path;
pub use transcript::{Constraint, PhoneSpan};

/// Frames per second of every analysis (the MFCC frame rate).
pub const FRAME_RATE: f64 = 100.0;
/// Number of articulator values over all six articulators (2 + 2 + 4 + 4 + 4 + 2).
pub const N_VALUES: usize = 18;

/// Offset of articulator `a`'s values in [`Frame::articulators`].
pub fn value_offset(a: Articulator) -> usize {
    CARDINALITIES[..a.index()].iter().sum()
}

/// How far an analysis is when its stages end (for progress reports).
const PROGRESS_DECODED: f64 = 0.1;
const PROGRESS_FEATURES: f64 = 0.3;
const PROGRESS_ALIGNED: f64 = 0.4;
const PROGRESS_ANALYSED: f64 = 0.95;

/// A frame within this many dB of the recording's noise floor is at the floor.
pub const NOISE_FLOOR_MARGIN_DB: f32 = 6.0;
/// A frame below this loudness (dB full scale) is at the noise floor whatever the recording.
pub const HUSHED_DB: f32 = -60.0;
/// The noise floor is this quantile of a recording's frame loudness.
const NOISE_FLOOR_QUANTILE: f64 = 0.1;

/// The noise floor of a recording (dB full scale): a low quantile of its frames' loudness.
pub fn noise_floor_db(loudness_db: &[f32]) -> f32 {
    if loudness_db.is_empty() {
        return HUSHED_DB;
    }
    let mut v = loudness_db.to_vec();
    v.sort_by(f32::total_cmp);
    v[((v.len() - 1) as f64 * NOISE_FLOOR_QUANTILE) as usize]
}

/// One 10 ms frame of an analysis.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Frame {
    /// Posterior of every value of every articulator (Table I order: voicing on/off, velum
    /// open/closed, manner closure/sonorant/fricative/burst, lipRounding
    /// rounded/slight/mid/wide, tongueShow teeth/ridge/alveolar/other, teethShow on/off);
    /// each articulator's values sum to 1.
    pub articulators: [f32; N_VALUES],
    /// Estimated mouth opening, 0 (closed) – 1 (wide open).
    pub opening: f32,
    /// What the shape decision uses (silence, lips closed, …).
    pub evidence: ShapeEvidence,
    /// Loudness of the 25 ms window, dB full scale.
    pub loudness_db: f32,
    /// The most probable phone of the frame (its id in the phone table), for phone-level
    /// consumers and for the phone-lookup reference of the evaluation.
    pub phone: u8,
}

impl Frame {
    /// Posterior of one articulator value.
    ///
    /// ```
    /// use mouthsync_lipsync::{Frame, LipRounding};
    /// let mut f = Frame::default();
    /// let lips = mouthsync_lipsync::value_offset(mouthsync_lipsync::Articulator::LipRounding);
    /// f.articulators[lips + 3] = 0.7;
    /// assert_eq!(f.posterior(LipRounding::Wide), 0.7);
    /// assert_eq!(f.articulator("lipRounding", "wide"), Some(0.7));
    /// ```
    pub fn posterior<V: ArticulatorValue>(&self, value: V) -> f32 {
        self.articulators[value_offset(V::ARTICULATOR) + value.index()]
    }

    /// Posterior of one articulator value by name, e.g. `("lipRounding", "rounded")` (names
    /// as tracks write them); `None` for a name that is not one.
    pub fn articulator(&self, articulator: &str, value: &str) -> Option<f32> {
        let a = Articulator::from_name(articulator)?;
        let v = a.value_names().iter().position(|n| *n == value)?;
        Some(self.values(a)[v])
    }

    /// The posteriors of one articulator's values, in value order.
    pub fn values(&self, a: Articulator) -> &[f32] {
        let o = value_offset(a);
        &self.articulators[o..o + CARDINALITIES[a.index()]]
    }

    fn blend(&mut self, other: &Frame, w: f32) {
        let mix = |a: &mut f32, b: f32| *a = (1.0 - w) * *a + w * b;
        for (a, &b) in self.articulators.iter_mut().zip(&other.articulators) {
            mix(a, b);
        }
        mix(&mut self.opening, other.opening);
        let (e, o) = (&mut self.evidence, &other.evidence);
        mix(&mut e.silence, o.silence);
        mix(&mut e.lips_closed, o.lips_closed);
        mix(&mut e.labiodental, o.labiodental);
        mix(&mut e.lateral, o.lateral);
        mix(&mut e.rounded, o.rounded);
        mix(&mut e.slightly_rounded, o.slightly_rounded);
        mix(&mut e.opening, o.opening);
        if w >= 0.5 {
            self.phone = other.phone;
            e.label = o.label;
        }
    }
}

/// The analysis of one recording: a [`Frame`] per 10 ms.
#[derive(Debug, Clone, PartialEq)]
pub struct Analysis {
    /// Duration of the audio, seconds.
    pub duration: f64,
    pub frames: Vec<Frame>,
    /// Words of a dialog that were not in the lexicon (spelt by letter rules instead).
    pub unknown_words: Vec<String>,
    /// The speaker normalisation applied (`None` when features were given).
    pub adaptation: Option<crate::speaker::Adaptation>,
    /// What was worked around and the user should hear about (audio that ends early or was
    /// beyond full scale, phone timings past the end of the audio).
    pub warnings: Vec<String>,
}

impl Analysis {
    /// An analysis of audio too short for a single frame: the rest shape throughout.
    pub fn empty(duration: f64, warnings: Vec<String>) -> Self {
        Analysis {
            duration,
            frames: Vec::new(),
            unknown_words: Vec::new(),
            adaptation: None,
            warnings,
        }
    }

    /// The shape of every frame (before the shape set and the minimum hold).
    pub fn shapes(&self, rules: &ShapeRules) -> Vec<Shape> {
        self.frames
            .iter()
            .map(|f| rules.decide(&f.evidence))
            .collect()
    }

    /// The phone track as timed runs `(start, end, phone name)`, seconds, silence (`sil`,
    /// `sp`) left out: what Rhubarb logs as its `##phone` events.
    pub fn phone_runs(&self) -> Vec<(f64, f64, &'static str)> {
        let phones: Vec<u8> = self.frames.iter().map(|f| f.phone).collect();
        phone_runs(&phones, self.duration)
    }

    /// Timed mouth cues covering the recording; the closure of a labelled bilabial is held
    /// for the minimum hold however short it is ([`shapes::cues_holding`]).
    pub fn cues(&self, rules: &ShapeRules, set: &ShapeSet) -> Vec<Cue> {
        self.cue_track(rules).cues(set)
    }

    /// What the cues need of the frames.
    fn cue_track(&self, rules: &ShapeRules) -> CueTrack {
        let mut c = CueTrack::new(*rules);
        c.duration = self.duration;
        for f in &self.frames {
            c.push(f);
        }
        c
    }
}

/// What the cues of an analysis need of its frames, three bytes a frame: the shape before the
/// shape set, whether it is a labelled bilabial's (held through the minimum hold) and the
/// phone. An [`AnalysisSink`] that keeps the analysis' head ([`CueTrack::head`]) and these.
#[derive(Debug, Clone)]
pub struct CueTrack {
    rules: ShapeRules,
    shapes: Vec<Shape>,
    held: Vec<bool>,
    phones: Vec<u8>,
    duration: f64,
    /// The analysis without its frames (duration, speaker normalisation, warnings).
    pub head: Analysis,
}

impl CueTrack {
    /// An empty track whose shapes `rules` decide.
    pub fn new(rules: ShapeRules) -> Self {
        CueTrack {
            rules,
            shapes: Vec::new(),
            held: Vec::new(),
            phones: Vec::new(),
            duration: 0.0,
            head: Analysis::empty(0.0, Vec::new()),
        }
    }

    fn push(&mut self, f: &Frame) {
        self.shapes.push(self.rules.decide(&f.evidence));
        self.held
            .push(f.evidence.label.map(|l| l.class) == Some(PhoneClass::Bilabial));
        self.phones.push(f.phone);
    }

    /// Number of frames.
    pub fn len(&self) -> usize {
        self.shapes.len()
    }

    /// True before any frame.
    pub fn is_empty(&self) -> bool {
        self.shapes.is_empty()
    }

    /// [`Analysis::cues`].
    pub fn cues(&self, set: &ShapeSet) -> Vec<Cue> {
        shapes::cues_holding(
            &self.shapes,
            &self.held,
            FRAME_RATE,
            self.duration,
            set,
            self.rules.min_hold,
        )
    }

    /// [`Analysis::phone_runs`].
    pub fn phone_runs(&self) -> Vec<(f64, f64, &'static str)> {
        phone_runs(&self.phones, self.duration)
    }
}

/// The phone track (a phone id per frame) as timed runs `(start, end, phone name)`, seconds,
/// silence (`sil`, `sp`) left out.
fn phone_runs(phones: &[u8], duration: f64) -> Vec<(f64, f64, &'static str)> {
    let is_silence = |p: u8| {
        let p = usize::from(p);
        p == mouthsync_phonetics::SIL || p == mouthsync_phonetics::SP
    };
    let mut runs = Vec::new();
    let mut start = 0;
    for t in 1..=phones.len() {
        let p = phones[start];
        if t < phones.len() && phones[t] == p {
            continue;
        }
        if !is_silence(p) {
            let end = (t as f64 / FRAME_RATE).min(duration);
            let name = mouthsync_phonetics::PHONES
                .get(usize::from(p))
                .copied()
                .unwrap_or("?");
            runs.push((start as f64 / FRAME_RATE, end, name));
        }
        start = t;
    }
    runs
}

impl AnalysisSink for CueTrack {
    fn begin(&mut self, head: &Analysis) -> Result<()> {
        self.head = head.clone();
        self.duration = head.duration;
        Ok(())
    }
    fn frames(&mut self, frames: &[Frame]) -> Result<()> {
        frames.iter().for_each(|f| self.push(f));
        Ok(())
    }
}

/// Accumulates the per-frame marginals from engine posteriors over `(q, configuration)`
/// states; `state` names the `(q, configuration)` of a graph state.
pub(crate) fn frame_marginals(
    post: &Posteriors,
    state: impl Fn(usize) -> Option<(usize, Config)>,
) -> Vec<Frame> {
    (0..post.n_frames())
        .map(|t| {
            let mut f = Frame::default();
            let (states, gammas) = post.frame(t);
            let mut total = 0.0f64;
            let mut acc = [0.0f64; N_VALUES];
            let (mut sil, mut closed, mut labio, mut lat, mut slight) = (0.0, 0.0, 0.0, 0.0, 0.0);
            let mut phones = [0.0f64; N_PHONES];
            for (&s, &g) in states.iter().zip(gammas) {
                let Some((q, c)) = state(s as usize) else {
                    continue;
                };
                total += g;
                if let Some(p) = phones.get_mut(q / STATES_PER_PHONE) {
                    *p += g;
                }
                for a in Articulator::ALL {
                    acc[value_offset(a) + c.get(a.index())] += g;
                }
                let phone = q / STATES_PER_PHONE;
                if phone == PHONE_SIL || phone == PHONE_SP {
                    sil += g;
                }
                if c.is(Manner::Closure) && c.is(TeethShow::Off) {
                    closed += g;
                }
                if c.is(Manner::Fricative)
                    && c.is(TongueShow::Other)
                    && c.is(TeethShow::On)
                    && phone != PHONE_HH
                {
                    labio += g;
                }
                if c.is(Manner::Sonorant) && c.is(TongueShow::Alveolar) {
                    lat += g;
                }
                if c.is(LipRounding::Slight) && c.is(TeethShow::Off) {
                    slight += g;
                }
            }
            f.phone = phones
                .iter()
                .enumerate()
                .max_by(|a, b| a.1.total_cmp(b.1))
                .map_or(PHONE_SIL, |(i, _)| i) as u8;
            if total > 0.0 {
                for (o, a) in f.articulators.iter_mut().zip(acc) {
                    *o = (a / total) as f32;
                }
                let n = |x: f64| (x / total) as f32;
                f.evidence = ShapeEvidence {
                    silence: n(sil),
                    lips_closed: n(closed),
                    labiodental: n(labio),
                    lateral: n(lat),
                    rounded: f.posterior(LipRounding::Rounded),
                    slightly_rounded: n(slight),
                    opening: 0.0,
                    hushed: false,
                    label: None,
                };
            }
            f
        })
        .collect()
}

/// Whether an alignment of dialog text fits well enough to be taken as what was said: its fit
/// (nats per frame against the free phone loop) at or above `floor` and its worst piece, on
/// long audio, at or above `piece_floor`; otherwise why not.
fn judge_fit(
    fit: f64,
    floor: f64,
    worst_piece: Option<(usize, usize, f64)>,
    piece_floor: f64,
) -> std::result::Result<(), String> {
    if !fit.is_finite() {
        return Err("no alignment of its words exists".into());
    }
    if fit < floor {
        return Err(format!(
            "alignment fit {fit:.2} nats per frame, below {floor:.2}"
        ));
    }
    match worst_piece.filter(|p| p.2 < piece_floor) {
        Some((s, e, f)) => Err(format!(
            "from {:.1} s to {:.1} s the alignment fit is {f:.2} nats per frame, below \
             {piece_floor:.2}",
            s as f64 / FRAME_RATE,
            e as f64 / FRAME_RATE,
        )),
        None => Ok(()),
    }
}

/// Marks every frame with its known phone's [`Label`]. `trusted`: the voice is the one the
/// models learnt, whose estimate grades the opening alone (the label carries no jaw).
fn attach_labels(frames: &mut [Frame], labels: &[(u16, u8)], trusted: bool) {
    for (f, &(phone, _)) in frames.iter_mut().zip(labels) {
        let label = Label::of(usize::from(phone));
        f.evidence.label = Some(if trusted {
            Label { jaw: None, ..label }
        } else {
            label
        });
    }
}

/// Loudness (dB full scale) of the 25 ms window of every 10 ms frame.
pub fn frame_loudness(samples16k: &[f32], n_frames: usize) -> Vec<f32> {
    (0..n_frames)
        .map(|t| {
            let a = (t * 160).min(samples16k.len());
            let b = (t * 160 + 400).min(samples16k.len());
            let e = samples16k[a..b.max(a)]
                .iter()
                .map(|&s| f64::from(s) * f64::from(s))
                .sum::<f64>();
            mouthsync_audio::power_db(e, b.saturating_sub(a))
        })
        .collect()
}

/// The analyser: an AVAM model with its opening read-out, the forced aligner for dialog text
/// and the lexicon.
pub struct LipSync {
    model: AnalysisModel,
    aligner: Option<DialogAligner>,
    lexicon: Option<crate::lexicon::Lexicon>,
    /// Load the bundled aligner and lexicon when dialog text first needs them.
    bundled_text_tools: bool,
    /// The bundled aligner and lexicon once loaded.
    bundled_tools: std::sync::OnceLock<(DialogAligner, crate::lexicon::Lexicon)>,
    /// Label runs around each phone whose canonical articulator values a clamped AVAM may
    /// take (lag and lead) with `Constraint::Dialog` / `Constraint::Phones`.
    pub context_runs: usize,
    /// How the input voice's filterbank warp is chosen (VTLN).
    pub warp: crate::speaker::WarpChoice,
    /// Dialog text whose alignment fits the audio worse than this (nats per frame, see
    /// [`recognise::TextAlignment::fit`]) is set aside with a warning and the phones are
    /// recognised.
    pub dialog_fit_floor: f64,
    /// Where the phones come from when no text or timings are given.
    pub phone_source: PhoneSource,
    /// A recording from a file longer than this many frames is analysed in passes over it
    /// ([`long`]).
    pub long_input_frames: usize,
}

/// A recording whose speech fits the model's training voice (its VTLN GMM, nats per frame,
/// after the speaker normalisation) at least this well is like what the AVAM's own audio
/// models learnt: its phone loop is then used ([`PhoneSource::Auto`]). GRID s1's training
/// utterances fit at −48.5 or better, timit-dev's sentences at −54.3 or worse; the three other
/// GRID speakers of grid-faces-dev (the same studio, words and grammar) fit at −49.7 to −45.9,
/// and the AVAM's loop follows their mouths better than the recogniser too (docs/results.md;
/// `examples/voice_fit.rs`).
pub const TRAINING_VOICE_FLOOR: f64 = -51.5;

/// Where an analysis without text takes its phones from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PhoneSource {
    /// The AVAM's own phone loop for the voice it was trained on (frames that fit its
    /// training voice above [`TRAINING_VOICE_FLOOR`]), the recogniser for any other.
    Auto,
    /// The speaker-independent recogniser ([`recognise`]); its phones clamp the AVAM as
    /// `--phones` would.
    Recognised,
    /// The AVAM's own phone loop (s1's audio models: only for s1's voice).
    Avam,
}

impl LipSync {
    /// An analyser over a model, which must hold an AVAM (the articulators come from it).
    pub fn new(model: AnalysisModel) -> Result<Self> {
        if !matches!(model.system, System::Avam(_)) {
            return Err(Error::NotAnAvam {
                kind: model.kind().name(),
            });
        }
        Ok(LipSync {
            model,
            aligner: None,
            lexicon: None,
            bundled_text_tools: false,
            bundled_tools: std::sync::OnceLock::new(),
            context_runs: 3,
            warp: crate::speaker::WarpChoice::Auto,
            dialog_fit_floor: recognise::TEXT_FIT_FLOOR,
            phone_source: PhoneSource::Auto,
            long_input_frames: LONG_INPUT_FRAMES,
        })
    }

    /// The bundled default AVAM, with the bundled aligner and lexicon for dialog text.
    pub fn bundled() -> Result<Self> {
        Ok(Self::new(bundled::default_model()?)?.with_bundled_text_tools())
    }

    /// Uses the bundled aligner and lexicon for dialog text (loaded when first needed).
    pub fn with_bundled_text_tools(mut self) -> Self {
        self.bundled_text_tools = true;
        self
    }

    /// Sets the forced aligner used for `Constraint::Dialog`.
    pub fn with_aligner(mut self, aligner: DialogAligner) -> Self {
        self.aligner = Some(aligner);
        self
    }

    /// Sets the lexicon used for `Constraint::Dialog`.
    pub fn with_lexicon(mut self, lexicon: crate::lexicon::Lexicon) -> Self {
        self.lexicon = Some(lexicon);
        self
    }

    /// The model.
    pub fn model(&self) -> &AnalysisModel {
        &self.model
    }

    /// The opening read-out.
    pub fn openness(&self) -> &OpennessHead {
        &self.model.opening
    }

    fn avam(&self) -> &Avam {
        match &self.model.system {
            System::Avam(a) => a,
            _ => unreachable!("checked in LipSync::new"),
        }
    }

    /// Decodes any supported audio file (WAV, FLAC, MP3, Ogg Vorbis) and analyses it.
    pub fn analyse_file(&self, path: &Path, constraint: &Constraint) -> Result<Analysis> {
        self.analyse_file_with(path, constraint, &mut |_| {})
    }

    /// [`LipSync::analyse_file`], telling `progress` how far it is (0–1) as it goes.
    pub fn analyse_file_with(
        &self,
        path: &Path,
        constraint: &Constraint,
        progress: &mut dyn FnMut(f64),
    ) -> Result<Analysis> {
        let mut a = Analysis::empty(0.0, Vec::new());
        self.analyse_file_into(path, constraint, progress, &mut a)?;
        Ok(a)
    }

    /// Analyses 16 kHz mono samples.
    pub fn analyse(&self, samples16k: &[f32], constraint: &Constraint) -> Result<Analysis> {
        self.analyse_with(samples16k, constraint, &mut |_| {})
    }

    /// How well dialog text fits 16 kHz mono samples ([`transcript::alignment_fit`]), with the
    /// speaker normalisation [`LipSync::analyse`] would apply.
    pub fn dialog_fit(&self, samples16k: &[f32], text: &str) -> Result<f64> {
        Ok(recognise::align_text(samples16k, text, self.lexicon()?)?.fit)
    }

    /// How well normalised features fit the model's training voice: the mean per-frame
    /// log-likelihood under its VTLN GMM, over the frames of speech where `weights` (the
    /// speech weights of [`mouthsync_audio::speech`]) are given (`None` for a model without
    /// one).
    pub fn training_voice_fit(&self, feats: &Frames<Mfcc>, weights: Option<&[f64]>) -> Option<f64> {
        self.model.speaker_norm.vtln.as_ref()?;
        let mut sums = (0.0, 0.0);
        self.add_voice_fit(
            feats.as_slice(),
            mouthsync_data::AUDIO_DIM,
            weights,
            &mut sums,
        );
        self.voice_fit_of(sums)
    }

    /// Adds frames (row-major, `dim` columns) to the weighted sums `(Σ w·ll, Σ w)` of
    /// [`LipSync::training_voice_fit`], in order (a long recording a span at a time).
    fn add_voice_fit(
        &self,
        rows: &[f32],
        dim: usize,
        weights: Option<&[f64]>,
        sums: &mut (f64, f64),
    ) {
        let Some(v) = self.model.speaker_norm.vtln.as_ref() else {
            return;
        };
        let d = v.gmm.dim();
        for (t, row) in rows.chunks_exact(dim.max(1)).enumerate() {
            let w = weights.map_or(1.0, |w| w.get(t).copied().unwrap_or(0.0));
            if w > 0.0 {
                sums.0 += w * v.gmm.log_likelihood(&row[..d]);
                sums.1 += w;
            }
        }
    }

    /// The fit from [`LipSync::add_voice_fit`]'s sums (`None`: no VTLN GMM, or no frame
    /// counted).
    fn voice_fit_of(&self, (sum, w_sum): (f64, f64)) -> Option<f64> {
        self.model.speaker_norm.vtln.as_ref()?;
        (w_sum > 0.0).then(|| sum / w_sum)
    }

    /// [`LipSync::training_voice_fit`] of 16 kHz samples, normalised as an analysis would.
    pub fn voice_fit(&self, samples16k: &[f32]) -> Result<Option<f64>> {
        let (feats, _) = self.model.features(samples16k, self.warp)?;
        let loud = frame_loudness(samples16k, feats.n_frames());
        let w = mouthsync_audio::speech::speech_weights(&loud);
        Ok(self.training_voice_fit(&feats, w.as_deref()))
    }

    /// Dialog text aligned by the AVAM's own monophone aligner (its training voice's), on its
    /// own normalisation of the front end warped as the model's features are.
    fn align_text_avam(
        &self,
        samples16k: &[f32],
        warp: f64,
        text: &str,
        n: usize,
    ) -> Result<transcript::DialogAlignment> {
        let (aligner, lexicon) = match (&self.aligner, &self.lexicon) {
            (Some(a), Some(l)) => (a, l),
            _ if self.bundled_text_tools => {
                let t = self.bundled_tools()?;
                (&t.0, &t.1)
            }
            _ => return Err(Error::NoDialogTools),
        };
        let af = aligner.features(samples16k, warp)?;
        transcript::align_dialog_scored(&aligner.aligner, lexicon, text, &af.data, n)
    }

    /// The lexicon for dialog text: the one given, else the bundled CMUdict.
    fn lexicon(&self) -> Result<&crate::lexicon::Lexicon> {
        if let Some(l) = &self.lexicon {
            return Ok(l);
        }
        if !self.bundled_text_tools {
            return Err(Error::NoDialogTools);
        }
        Ok(&self.bundled_tools()?.1)
    }

    /// The bundled aligner and lexicon, loaded when first needed.
    fn bundled_tools(&self) -> Result<&(DialogAligner, crate::lexicon::Lexicon)> {
        if self.bundled_tools.get().is_none() {
            let tools = (
                bundled::default_aligner()?,
                crate::lexicon::Lexicon::bundled()?,
            );
            // Another thread may have loaded them meanwhile: either copy is the same.
            let _ = self.bundled_tools.set(tools);
        }
        self.bundled_tools
            .get()
            .ok_or_else(|| Error::Invalid("the bundled aligner could not be loaded".into()))
    }

    /// [`LipSync::analyse`], telling `progress` how far it is (0–1) as it goes.
    pub fn analyse_with(
        &self,
        samples16k: &[f32],
        constraint: &Constraint,
        progress: &mut dyn FnMut(f64),
    ) -> Result<Analysis> {
        if samples16k.iter().any(|s| !s.is_finite()) {
            return Err(Error::NonFiniteAudio);
        }
        let duration = samples16k.len() as f64 / 16_000.0;
        let too_short = || {
            Analysis::empty(
                duration,
                vec![format!(
                    "the audio ({:.0} ms) is shorter than one 25 ms analysis window: shown as \
                     the rest shape",
                    duration * 1000.0
                )],
            )
        };
        if samples16k.len() < mouthsync_audio::MfccConfig::default().window_size {
            return Ok(too_short());
        }
        let (feats, adaptation) = self.model.features(samples16k, self.warp)?;
        let n = feats.n_frames();
        if n == 0 {
            return Ok(too_short());
        }
        progress(PROGRESS_FEATURES);
        let mut warnings = Vec::new();
        if let Constraint::Phones(spans) = constraint {
            let end = spans.iter().map(|s| s.end).fold(0.0, f64::max);
            // Half a frame of slack: label files round their last boundary.
            if end > duration + 0.005 {
                let lost = spans.iter().filter(|s| s.start >= duration).count();
                warnings.push(format!(
                    "the phone timings run to {end:.2} s, past the end of the audio at \
                     {duration:.2} s: the part after it is dropped ({lost} phone(s) entirely)"
                ));
            }
        }
        let loud = frame_loudness(samples16k, n);
        // Asked at most once, whichever of text and recognition needs it first.
        let own_voice_once = std::cell::OnceCell::new();
        let own_voice = || {
            *own_voice_once.get_or_init(|| {
                let w = mouthsync_audio::speech::speech_weights(&loud);
                self.training_voice_fit(&feats, w.as_deref())
                    .is_some_and(|f| f >= TRAINING_VOICE_FLOOR)
            })
        };
        // The voice the AVAM's audio models learnt: its estimate is trusted, and it keeps
        // their own aligner for dialog text.
        let training_voice = || match self.phone_source {
            PhoneSource::Avam => true,
            PhoneSource::Auto => own_voice(),
            PhoneSource::Recognised => false,
        };
        let recognised = || -> Result<Option<transcript::FrameStates>> {
            match self.phone_source {
                PhoneSource::Auto if own_voice() => Ok(None),
                PhoneSource::Recognised | PhoneSource::Auto => Ok(Some(transcript::frame_states(
                    &recognise::recognise(samples16k)?,
                    n,
                )?)),
                PhoneSource::Avam => Ok(None),
            }
        };
        let (labels, unknown_words) = match constraint {
            Constraint::None => (recognised()?, Vec::new()),
            Constraint::Phones(spans) => (Some(transcript::frame_states(spans, n)?), Vec::new()),
            // Dialog text is a hint, as in Rhubarb: none given is no constraint.
            Constraint::Dialog(text) if transcript::dialog_words(text).is_empty() => {
                (recognised()?, Vec::new())
            }
            Constraint::Dialog(text) => {
                // The training voice's own aligner first where the voice is the training
                // voice; where it or the voice is another's, the speaker-independent aligner:
                // a voice can pass the gate and still say words the training voice's aligner
                // never learnt. Recognition only when neither fits.
                // The training voice's aligner's refusal, when it ran and refused.
                let mut own_refusal = None;
                let mut judged = None;
                if training_voice() {
                    let a = self.align_text_avam(samples16k, adaptation.warp, text, n)?;
                    let floor = transcript::DIALOG_FIT_FLOOR;
                    let piece = a.worst_piece.map(|p| (p.start, p.end, p.fit));
                    match judge_fit(a.fit, floor, piece, floor) {
                        Ok(()) => judged = Some(Ok((a.states, a.unknown))),
                        Err(how) => own_refusal = Some(how),
                    }
                }
                let judged = match judged {
                    Some(accepted) => accepted,
                    None => {
                        let a = recognise::align_text(samples16k, text, self.lexicon()?)?;
                        let floor = self.dialog_fit_floor;
                        let piece_floor = floor - recognise::PIECE_FIT_MARGIN;
                        match judge_fit(a.fit, floor, a.worst_piece, piece_floor) {
                            Ok(()) if !a.spans.is_empty() => {
                                Ok((transcript::frame_states(&a.spans, n)?, a.unknown))
                            }
                            // Where both refuse, the reason is the voice's own aligner's.
                            Ok(()) => Err(own_refusal
                                .unwrap_or_else(|| "no alignment of its words exists".into())),
                            Err(how) => Err(own_refusal.unwrap_or(how)),
                        }
                    }
                };
                match judged {
                    Ok((states, unknown)) => (Some(states), unknown),
                    Err(how) => {
                        warnings.push(format!(
                            "the dialog text does not fit the audio ({how}): is it what was \
                             said? The words are recognised instead"
                        ));
                        (recognised()?, Vec::new())
                    }
                }
            }
        };
        progress(PROGRESS_ALIGNED);
        let trusted = labels.is_some() && training_voice();
        let mut frames =
            self.analyse_features_with(&feats, labels.as_deref(), trusted, &mut |done| {
                progress(PROGRESS_ALIGNED + (PROGRESS_ANALYSED - PROGRESS_ALIGNED) * done)
            })?;
        // The recording's own noise floor: digital silence or dither padding does not lower it.
        let heard: Vec<f32> = loud.iter().copied().filter(|&l| l >= HUSHED_DB).collect();
        let hushed_below = noise_floor_db(&heard) + NOISE_FLOOR_MARGIN_DB;
        for (t, (f, &l)) in frames.iter_mut().zip(&loud).enumerate() {
            f.loudness_db = l;
            let labelled_silence = labels
                .as_ref()
                .filter(|_| matches!(constraint, Constraint::Phones(_)))
                .is_some_and(|s| crate::phones::is_silence(s[t].0 as usize));
            f.evidence.hushed = labelled_silence || l < hushed_below || l < HUSHED_DB;
        }
        Ok(Analysis {
            duration,
            frames,
            unknown_words,
            adaptation: Some(adaptation),
            warnings,
        })
    }

    /// Analyses MFCC_0_D_A features, optionally with the phone state of every frame clamped
    /// (then each frame's evidence carries its label's [`Label`], the voice taken for one the
    /// models did not learn); long input is processed in overlapping 20 s chunks (bounded
    /// memory).
    pub fn analyse_features(
        &self,
        mfcc: &Frames<Mfcc>,
        labels: Option<&[(u16, u8)]>,
    ) -> Result<Vec<Frame>> {
        self.analyse_features_with(mfcc, labels, false, &mut |_| {})
    }

    /// [`LipSync::analyse_features`]; `trusted`: the voice is the training voice
    /// ([`attach_labels`]).
    fn analyse_features_with(
        &self,
        mfcc: &Frames<Mfcc>,
        labels: Option<&[(u16, u8)]>,
        trusted: bool,
        progress: &mut dyn FnMut(f64),
    ) -> Result<Vec<Frame>> {
        let n = mfcc.n_frames();
        if n == 0 {
            return Err(Error::Invalid("analysis: no feature frames".into()));
        }
        if labels.is_some_and(|l| l.len() != n) {
            return Err(Error::Invalid(
                "analysis: one label per frame needed".into(),
            ));
        }
        let mut out: Vec<Frame> = Vec::with_capacity(n);
        // One chunk at a time: a clamped chunk's graph is tens of megabytes, and memory, not
        // the second core, is what long input runs short of.
        let spans = chunk_spans(n);
        for (k, &(start, end)) in spans.iter().enumerate() {
            let chunk = self.analyse_chunk(
                mfcc.span(start, end),
                end - start,
                labels.map(|l| &l[start..end]),
            )?;
            for (i, f) in chunk.into_iter().enumerate() {
                let t = start + i;
                if t < out.len() {
                    out[t].blend(&f, chunk_weight(start, t));
                } else {
                    out.push(f);
                }
            }
            progress((k + 1) as f64 / spans.len() as f64);
        }
        if let Some(l) = labels {
            attach_labels(&mut out, l, trusted);
        }
        Ok(out)
    }

    fn analyse_chunk(
        &self,
        mfcc: &[f32],
        n: usize,
        labels: Option<&[(u16, u8)]>,
    ) -> Result<Vec<Frame>> {
        let avam = self.avam();
        let inv_err = Error::Inversion;
        use mouthsync_models::invert::Init;
        // The shipped models invert with the audio-only start and no re-estimation: then one
        // pass gives both the estimate and the posteriors (over (q, articulators) given the
        // audio) the articulator tracks are read from. Otherwise the model's own inversion
        // runs and the posteriors are taken given audio and estimate.
        let one_pass = self.model.init == Init::AudioOnly
            && self.model.invert.max_iters == 0
            && !self.model.invert.smooth;
        let beam = self.model.invert.beam;
        let (visual, mut frames) = match labels {
            None if one_pass => {
                let (post, visual) = avam.audio_only_analysis(mfcc, beam).map_err(inv_err)?;
                (visual, frame_marginals(&post, |s| avam.state(s)))
            }
            None => {
                // A chunk is within the model's own chunk length: its one inversion.
                let visual: Vec<f64> = self
                    .model
                    .estimate_chunk(mfcc, n)?
                    .into_iter()
                    .map(f64::from)
                    .collect();
                let post = avam.posteriors(mfcc, &visual).map_err(inv_err)?;
                (visual, frame_marginals(&post, |s| avam.state(s)))
            }
            Some(l) => {
                let clamped = avam.clamped(l, self.context_runs).map_err(inv_err)?;
                if one_pass {
                    let (post, visual) =
                        clamped.audio_only_analysis(mfcc, beam).map_err(inv_err)?;
                    (visual, frame_marginals(&post, |s| clamped.state(s)))
                } else {
                    let visual: Vec<f64> = clamped
                        .invert_with(mfcc, n, self.model.init, &self.model.invert)
                        .map_err(inv_err)?
                        .visual
                        .into_iter()
                        .map(f64::from)
                        .collect();
                    let post = clamped.posteriors(mfcc, &visual).map_err(inv_err)?;
                    (visual, frame_marginals(&post, |s| clamped.state(s)))
                }
            }
        };
        const D: usize = VISUAL_DIM;
        let mut v32 = vec![0f32; D];
        for (t, f) in frames.iter_mut().enumerate() {
            for (o, &x) in v32.iter_mut().zip(&visual[t * D..(t + 1) * D]) {
                *o = x as f32;
            }
            f.opening = self.model.opening.opening(&v32);
            f.evidence.opening = f.opening;
        }
        Ok(frames)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_labelled_30ms_bilabial_between_vowels_is_closed_through_the_hold() {
        // Vowel, 30 ms of M, vowel, as a clamped analysis gives them: the estimate never
        // closes the mouth (s1's audio-to-visual map on another voice), the articulators are
        // unsure of the closure.
        let frame = |phone: &str, opening: f32| {
            let id = crate::phones::phone_id(phone).unwrap();
            Frame {
                opening,
                phone: id as u8,
                evidence: ShapeEvidence {
                    lips_closed: 0.4,
                    opening,
                    label: Some(Label::of(id)),
                    ..Default::default()
                },
                ..Default::default()
            }
        };
        let mut frames = vec![frame("AA", 0.6); 10];
        frames.extend(vec![frame("M", 0.35); 3]);
        frames.extend(vec![frame("AE", 0.55); 10]);
        let a = Analysis {
            duration: 0.23,
            frames,
            unknown_words: Vec::new(),
            adaptation: None,
            warnings: Vec::new(),
        };
        let rules = ShapeRules::default();
        let cues = a.cues(&rules, &ShapeSet::default());
        let closed: Vec<&Cue> = cues.iter().filter(|c| c.shape == Shape::A).collect();
        assert_eq!(closed.len(), 1, "{cues:?}");
        let c = closed[0];
        assert!(c.end - c.start >= rules.min_hold - 1e-9, "{cues:?}");
        assert!(c.start <= 0.10 + 1e-9 && c.end >= 0.13 - 1e-9, "{cues:?}");
        // Nothing else closes, and the vowels show open.
        assert!(cues
            .iter()
            .filter(|c| c.shape != Shape::A)
            .all(|c| matches!(c.shape, Shape::C | Shape::D)));
        // Without the labels the same evidence loses the closure.
        let mut free = a.clone();
        for f in &mut free.frames {
            f.evidence.label = None;
        }
        let cues = free.cues(&rules, &ShapeSet::default());
        assert!(cues.iter().all(|c| c.shape != Shape::A), "{cues:?}");
    }

    #[test]
    fn the_noise_floor_is_the_quiet_tenth() {
        // 20 frames of room noise, 80 of speech: the floor is the noise.
        let mut loud = vec![-20.0f32; 80];
        loud.extend([-71.0, -70.0].repeat(10));
        assert!(
            (noise_floor_db(&loud) + 70.5).abs() <= 0.5,
            "{}",
            noise_floor_db(&loud)
        );
        assert_eq!(noise_floor_db(&[]), HUSHED_DB);
        // A one-window clip: silence is the rest shape, not an error.
        let ls = LipSync::bundled().unwrap();
        let a = ls.analyse(&[0.0; 100], &Constraint::None).unwrap();
        let cues = a.cues(&ShapeRules::default(), &ShapeSet::default());
        assert_eq!(cues.len(), 1);
        assert_eq!((cues[0].shape, cues[0].end), (Shape::X, 100.0 / 16_000.0));
        assert_eq!(a.warnings.len(), 1);
    }
}
