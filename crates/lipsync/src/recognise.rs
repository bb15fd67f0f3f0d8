//! Speaker-independent phones for the AVAM's labels: the CMU Sphinx en-us acoustic model
//! ([`mouthsync_sphinx`], trained on many speakers and the whole English phone inventory in
//! context) recognises the phones of speech without text, or force-aligns dialog text; its
//! phone timings then clamp the AVAM's phone states exactly as `--phones` does, while the
//! visual side (opening, articulators' lag and lead) stays the AVAM's, learnt from s1's video.
//! The articulatory layer is where the two are joined: the audio side no longer needs to know
//! the speaker.

use super::transcript::{dialog_words, spell, PhoneSpan};
use crate::error::{Error, Result};
use crate::lexicon::Lexicon;
use crate::phones::{phone_id, SIL};
use mouthsync_phonetics::PHONES;
use mouthsync_sphinx::{refine, Path as PhonePath, Recogniser};

/// Dialog text whose alignment's acoustic log-likelihood falls more than this many nats per
/// frame of speech below the free phone loop's is taken as not said. On 162 GRID s1 training
/// utterances the own transcript fits at −3.2 or better (161 above this floor), another
/// utterance's text (the same grammar, often the same words) at −2.07 or worse (159 below);
/// on timit-dev every own sentence fits above it, every other sentence's text at −4.0 or worse
/// (`examples/dialog_fit.rs`, `examples/dialog_fit_timit.rs`, docs/results.md).
pub const TEXT_FIT_FLOOR: f64 = -2.5;

pub(crate) fn sphinx() -> Result<&'static Recogniser> {
    Recogniser::bundled().map_err(Error::recogniser("phone recogniser"))
}

pub(crate) fn spans_of(rec: &Recogniser, path: &PhonePath) -> Result<Vec<PhoneSpan>> {
    path.segments
        .iter()
        .map(|s| {
            let name = rec.phone_name(s.label);
            let phone = if name == "SIL" { SIL } else { phone_id(name)? };
            Ok(PhoneSpan {
                start: s.start as f64 / super::FRAME_RATE,
                end: s.end as f64 / super::FRAME_RATE,
                phone,
            })
        })
        .collect()
}

/// The phones of 16 kHz speech, recognised with no text.
pub fn recognise(samples16k: &[f32]) -> Result<Vec<PhoneSpan>> {
    let rec = sphinx()?;
    let feats = rec.features(samples16k);
    let edges = refine::Edges::of(&feats);
    let mut path = rec
        .recognise(feats)
        .map_err(Error::recogniser("phone recognition"))?;
    edges.apply(&mut path, &rec.model);
    spans_of(rec, &path)
}

/// Dialog text aligned to speech.
#[derive(Debug, Clone)]
pub struct TextAlignment {
    pub spans: Vec<PhoneSpan>,
    /// Acoustic log-likelihood relative to the free phone loop per frame of the alignment's
    /// speech (≤ 0 nearly always;
    /// far below [`TEXT_FIT_FLOOR`] when the text was not said).
    pub fit: f64,
    /// On long audio, the piece ([`PIECE_FRAMES`], half-overlapping) that fits worst: its
    /// first and last frame and its fit.
    pub worst_piece: Option<(usize, usize, f64)>,
    /// Words not in the lexicon, pronounced by letter rules.
    pub unknown: Vec<String>,
}

/// Audio longer than this (frames) has its text judged piece by piece as well as whole.
pub const LONG_TEXT_FRAMES: usize = 6000;
/// The pieces: 10 s.
pub const PIECE_FRAMES: usize = 1000;
/// A piece is judged against the floor less this: a long file has a hundred pieces and the
/// worst of a hundred right ones fits worse than a whole line does (one GRID line in 162 fits
/// below −2.5, none below −3.0), while a piece of words not said fits near −5.
pub const PIECE_FIT_MARGIN: f64 = 1.0;

/// The fit of frames `a..b`: the alignment's acoustic log-likelihood there minus the free
/// loop's, per frame of the alignment's speech there (pauses fit any text alike and would
/// dilute the measure: a GRID line is a third silence).
fn window_fit(rec: &Recogniser, path: &PhonePath, free: &PhonePath, a: usize, b: usize) -> f64 {
    let speech: usize = path
        .segments
        .iter()
        .filter(|s| rec.phone_name(s.label) != "SIL")
        .map(|s| s.end.min(b).saturating_sub(s.start.max(a)))
        .sum();
    let d = (path.acoustic_until(b) - path.acoustic_until(a))
        - (free.acoustic_until(b) - free.acoustic_until(a));
    d / speech.max(1) as f64
}

impl TextAlignment {
    /// A text no path through the frames can say.
    fn unfit(unknown: Vec<String>) -> Self {
        TextAlignment {
            spans: Vec::new(),
            fit: f64::NEG_INFINITY,
            worst_piece: None,
            unknown,
        }
    }
}

/// Force-aligns dialog text (every CMUdict pronunciation of each word a path; words outside
/// it by letter rules) with optional pauses between words.
pub fn align_text(samples16k: &[f32], text: &str, lexicon: &Lexicon) -> Result<TextAlignment> {
    let rec = sphinx()?;
    let mut unknown = Vec::new();
    let mut words: Vec<Vec<Vec<&str>>> = Vec::new();
    for w in dialog_words(text) {
        let prons: Vec<Vec<usize>> = match lexicon.pronunciations(&w) {
            Ok(p) => p.to_vec(),
            Err(_) => {
                let s = spell(&w);
                unknown.push(w);
                if s.is_empty() {
                    continue;
                }
                vec![s]
            }
        };
        let prons: Vec<Vec<&str>> = prons
            .iter()
            .map(|p| p.iter().map(|&id| PHONES[id]).collect::<Vec<_>>())
            .filter(|p: &Vec<&str>| !p.is_empty())
            .collect();
        if !prons.is_empty() {
            words.push(prons);
        }
    }
    if words.is_empty() {
        return Err(Error::EmptyDialog);
    }
    let feats = rec.features(samples16k);
    let (free, aligned) = match rec.free_path_and_align(&feats, &words) {
        Ok(both) => both,
        Err(mouthsync_sphinx::SphinxError::Decode(_)) => return Ok(TextAlignment::unfit(unknown)),
        Err(e) => return Err(Error::recogniser("phone recognition")(e)),
    };
    match aligned {
        Ok(mut path) => {
            let fit = window_fit(rec, &path, &free, 0, feats.len());
            // A few wrong sentences hardly move a long file's mean: its pieces are judged too.
            let worst_piece = (feats.len() > LONG_TEXT_FRAMES)
                .then(|| {
                    (0..feats.len().saturating_sub(PIECE_FRAMES / 2))
                        .step_by(PIECE_FRAMES / 2)
                        .map(|a| {
                            let b = (a + PIECE_FRAMES).min(feats.len());
                            (a, b, window_fit(rec, &path, &free, a, b))
                        })
                        .min_by(|x, y| x.2.total_cmp(&y.2))
                })
                .flatten();
            // The fit is the Viterbi path's; its pauses' edges are then placed by the energy,
            // its consonants' by the spectrum.
            refine::Edges::of(&feats).apply(&mut path, &rec.model);
            Ok(TextAlignment {
                spans: spans_of(rec, &path)?,
                fit,
                worst_piece,
                unknown,
            })
        }
        // Too many words for the frames: the text fits not at all.
        Err(mouthsync_sphinx::SphinxError::Decode(_)) => Ok(TextAlignment::unfit(unknown)),
        Err(e) => Err(Error::recogniser("dialog alignment")(e)),
    }
}
