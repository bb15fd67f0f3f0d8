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
use mouthsync_sphinx::{Path as PhonePath, Recogniser};

/// Dialog text whose alignment's acoustic log-likelihood falls more than this many nats per
/// frame below the free phone loop's is taken as not said. On 162 GRID s1 training utterances
/// the own transcript fits at −1.25 or better, another utterance's text (the same grammar,
/// often the same words) at −1.28 or worse in 95 % of cases (85 % are below this floor); any
/// other TIMIT sentence fits at −2.9 or worse (`examples/dialog_fit*.rs`, docs/results.md).
pub const TEXT_FIT_FLOOR: f64 = -1.5;

fn sphinx() -> Result<&'static Recogniser> {
    Recogniser::bundled().map_err(|e| Error::Invalid(format!("phone recogniser: {e}")))
}

fn spans_of(rec: &Recogniser, path: &PhonePath) -> Result<Vec<PhoneSpan>> {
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
    let path = rec
        .recognise(&feats)
        .map_err(|e| Error::Invalid(format!("phone recognition: {e}")))?;
    spans_of(rec, &path)
}

/// Dialog text aligned to speech.
#[derive(Debug, Clone)]
pub struct TextAlignment {
    pub spans: Vec<PhoneSpan>,
    /// Acoustic log-likelihood per frame relative to the free phone loop (≤ 0 nearly always;
    /// far below [`TEXT_FIT_FLOOR`] when the text was not said).
    pub fit: f64,
    /// Words not in the lexicon, pronounced by letter rules.
    pub unknown: Vec<String>,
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
        return Err(Error::Invalid("the dialog text has no words".into()));
    }
    let feats = rec.features(samples16k);
    let n = feats.len().max(1) as f64;
    let free = rec
        .free_acoustic(&feats)
        .map_err(|e| Error::Invalid(format!("phone recognition: {e}")))?;
    match rec.align(&feats, &words) {
        Ok(path) => Ok(TextAlignment {
            spans: spans_of(rec, &path)?,
            fit: (path.acoustic - free) / n,
            unknown,
        }),
        // Too many words for the frames: the text fits not at all.
        Err(mouthsync_sphinx::SphinxError::Decode(_)) => Ok(TextAlignment {
            spans: Vec::new(),
            fit: f64::NEG_INFINITY,
            unknown,
        }),
        Err(e) => Err(Error::Invalid(format!("dialog alignment: {e}"))),
    }
}
