//! What the speaker says, when it is known: dialog text (force-aligned to the audio with the
//! monophone aligner, words → phones with the lexicon) or external phone timings (a TTS
//! engine's or an aligner's) that are used as they are.

use crate::error::{Error, Result};
use crate::lexicon::Lexicon;
use crate::phones::{phone_id, PhoneId, SIL, SP};
use mouthsync_hmm::align::{AlignUtterance, Aligner, WordSegment};
use std::path::Path;

use mouthsync_data::{AUDIO_DIM, STATES_PER_PHONE};

/// The `(phone, state)` of every frame.
pub type FrameStates = Vec<(u16, u8)>;

/// What constrains the decoding of the phone states.
#[derive(Debug, Clone, PartialEq)]
pub enum Constraint {
    /// Nothing: the AVAM's phone loop decides.
    None,
    /// The words said (plain text; punctuation ignored).
    Dialog(String),
    /// Phone timings.
    Phones(Vec<PhoneSpan>),
}

/// A phone over a time span (seconds).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PhoneSpan {
    pub start: f64,
    pub end: f64,
    pub phone: PhoneId,
}

/// Maps a phone name of common label conventions to ours: ARPAbet with or without stress
/// digits (any case), and the silence names of HTK, MFA, ESPnet and TTS engines.
fn phone_of(name: &str) -> Result<PhoneId> {
    let lower = name.to_ascii_lowercase();
    match lower.as_str() {
        "" | "sil" | "sils" | "sile" | "silence" | "pau" | "h#" | "<sil>" | "spn" | "#" | "_" => {
            Ok(SIL)
        }
        "sp" | "<sp>" | "short_pause" => Ok(SP),
        _ => phone_id(name),
    }
}

/// Reads phone timings: one `start end phone` per line, times in seconds, or HTK label files
/// (integer times in 100 ns units, detected when every time is an integer and the last end is
/// above 10⁵). Blank lines and `#` comments are skipped; gaps become silence.
pub fn parse_phone_labels(text: &str, origin: &Path) -> Result<Vec<PhoneSpan>> {
    let mut raw: Vec<(String, String, String, usize)> = Vec::new();
    for (i, line) in text.lines().enumerate() {
        let line = line.split('#').next().unwrap_or("").trim();
        if line.is_empty() {
            continue;
        }
        let f: Vec<&str> = line.split_whitespace().collect();
        if f.len() < 3 {
            return Err(Error::Parse {
                path: origin.to_path_buf(),
                line: i + 1,
                msg: format!("expected `start end phone`, got `{line}`"),
            });
        }
        raw.push((f[0].into(), f[1].into(), f[2].into(), i + 1));
    }
    if raw.is_empty() {
        return Err(Error::bad_file(origin, "no phone labels"));
    }
    let integral = raw
        .iter()
        .all(|(a, b, _, _)| a.parse::<u64>().is_ok() && b.parse::<u64>().is_ok());
    let last_end: f64 = raw.last().and_then(|r| r.1.parse().ok()).unwrap_or(0.0);
    let scale = if integral && last_end > 1e5 {
        1e-7
    } else {
        1.0
    };
    let mut spans: Vec<PhoneSpan> = Vec::with_capacity(raw.len());
    for (a, b, p, line) in raw {
        let bad = |msg: String| Error::Parse {
            path: origin.to_path_buf(),
            line,
            msg,
        };
        let num = |s: &str| {
            s.parse::<f64>()
                .ok()
                .filter(|x| x.is_finite() && *x >= 0.0)
                .ok_or_else(|| bad(format!("bad time `{s}`")))
        };
        let (start, end) = (num(&a)? * scale, num(&b)? * scale);
        if end < start {
            return Err(bad(format!("span ends ({end}) before it starts ({start})")));
        }
        if spans.last().is_some_and(|l| start < l.end - 1e-6) {
            return Err(bad("spans overlap or are out of order".into()));
        }
        let phone = phone_of(&p).map_err(|e| bad(e.to_string()))?;
        spans.push(PhoneSpan { start, end, phone });
    }
    Ok(spans)
}

/// The `(phone, state)` of every 100 Hz frame: each phone's frames split evenly into its three
/// sub-phone states, gaps and the ends filled with silence. A phone shorter than three frames
/// keeps its first states.
pub fn frame_states(spans: &[PhoneSpan], n_frames: usize) -> Result<FrameStates> {
    let mut out = vec![(SIL as u16, 0u8); n_frames];
    let mut covered = false;
    for s in spans {
        let a = ((s.start * 100.0).round() as usize).min(n_frames);
        let b = ((s.end * 100.0).round() as usize).min(n_frames);
        if b <= a {
            continue;
        }
        covered = true;
        let len = b - a;
        for (k, o) in out[a..b].iter_mut().enumerate() {
            let state = (k * STATES_PER_PHONE / len).min(STATES_PER_PHONE - 1);
            *o = (s.phone as u16, state as u8);
        }
    }
    if !covered {
        return Err(Error::Invalid(
            "no phone label falls inside the audio".into(),
        ));
    }
    // Silence runs get states 0, 1, 2 too (the AVAM's silence is a 3-state phone).
    let mut t = 0;
    while t < n_frames {
        if out[t].0 as usize == SIL {
            let a = t;
            while t < n_frames && out[t].0 as usize == SIL {
                t += 1;
            }
            let len = t - a;
            for (k, o) in out[a..t].iter_mut().enumerate() {
                o.1 = (k * STATES_PER_PHONE / len).min(STATES_PER_PHONE - 1) as u8;
            }
        } else {
            t += 1;
        }
    }
    Ok(out)
}

/// Words of a dialog text: letters, digits and apostrophes, lower-cased.
pub fn dialog_words(text: &str) -> Vec<String> {
    text.split(|c: char| !(c.is_alphanumeric() || c == '\''))
        .map(|w| w.trim_matches('\'').to_lowercase())
        .filter(|w| !w.is_empty())
        .collect()
}

/// A rough pronunciation for a word the lexicon lacks, letter by letter (common digraphs
/// first): enough for the lips, which is all the cues need.
pub fn spell(word: &str) -> Vec<PhoneId> {
    const DIGRAPHS: [(&str, &str); 10] = [
        ("th", "TH"),
        ("sh", "SH"),
        ("ch", "CH"),
        ("ph", "F"),
        ("ng", "NG"),
        ("ee", "IY"),
        ("oo", "UW"),
        ("ou", "AW"),
        ("ck", "K"),
        ("qu", "K"),
    ];
    let letter = |c: char| -> Option<&'static str> {
        Some(match c {
            'a' => "AE",
            'b' => "B",
            'c' => "K",
            'd' => "D",
            'e' => "EH",
            'f' => "F",
            'g' => "G",
            'h' => "HH",
            'i' => "IH",
            'j' => "JH",
            'k' => "K",
            'l' => "L",
            'm' => "M",
            'n' => "N",
            'o' => "AA",
            'p' => "P",
            'q' => "K",
            'r' => "R",
            's' => "S",
            't' => "T",
            'u' => "AH",
            'v' => "V",
            'w' => "W",
            'x' => "K",
            'y' => "Y",
            'z' => "Z",
            _ => return None,
        })
    };
    let w: Vec<char> = word.to_lowercase().chars().collect();
    let mut out = Vec::new();
    let mut i = 0;
    while i < w.len() {
        if i + 1 < w.len() {
            let pair: String = w[i..i + 2].iter().collect();
            if let Some((_, p)) = DIGRAPHS.iter().find(|(g, _)| *g == pair) {
                out.extend(phone_id(p).ok());
                i += 2;
                continue;
            }
        }
        // A doubled letter is one sound.
        if i > 0 && w[i] == w[i - 1] {
            i += 1;
            continue;
        }
        if let Some(p) = letter(w[i]) {
            out.extend(phone_id(p).ok());
        }
        i += 1;
    }
    out
}

/// Audio longer than this (frames) is aligned with a beam: the exact lattice of a long
/// text is as wide as the text, the beam keeps it to the words near the best path.
pub const LONG_DIALOG_FRAMES: usize = 6000;
/// The beams tried in turn on long audio (nats below the best path of the frame).
pub const LONG_DIALOG_BEAMS: [f64; 2] = [300.0, 1200.0];

/// The alignment of `utt`: exact for short audio (with the aligner's own beam, if any), with
/// [`LONG_DIALOG_BEAMS`] for long audio; the Viterbi holds a bounded span of the lattice.
fn align_words(
    aligner: &Aligner,
    utt: &AlignUtterance,
) -> std::result::Result<mouthsync_hmm::Alignment, mouthsync_hmm::HmmError> {
    if utt.n_frames() <= LONG_DIALOG_FRAMES {
        return aligner.align_detailed(utt);
    }
    let mut last = None;
    for beam in LONG_DIALOG_BEAMS {
        match aligner.align_with(utt, &mouthsync_hmm::EngineOptions::with_beam(beam)) {
            Ok(a) => return Ok(a),
            Err(e) if e.is_no_path() => last = Some(e),
            Err(e) => return Err(e),
        }
    }
    Err(last.unwrap_or(mouthsync_hmm::HmmError::EmptyData("no beam")))
}

/// Alignment fit (nats per frame) below which dialog text is taken not to be what was said
/// and is set aside for recognition. Calibrated on GRID s1 training utterances with their own
/// transcripts against another utterance's (`cargo run --release --example dialog_fit`, see
/// docs/results.md): on 270 of them every own transcript scored above it (median −1.3, lowest
/// −3.3) and all but 2 of another utterance's below (median −7.8).
pub const DIALOG_FIT_FLOOR: f64 = -3.5;

/// How well an alignment explains its audio: its Viterbi score minus, at every frame, the
/// best any phone state of the aligner could do there, averaged over the frames (nats per
/// frame, ≤ 0). Text that was really said costs little against this bound; words that were
/// not force speech frames into the wrong phones and cost much more.
pub fn alignment_fit(aligner: &Aligner, mfcc: &[f32], n_frames: usize, log_likelihood: f64) -> f64 {
    fit_against(&best_frame_scores(aligner, mfcc, n_frames), log_likelihood)
}

/// [`alignment_fit`] given [`best_frame_scores`].
fn fit_against(bound: &[f64], log_likelihood: f64) -> f64 {
    (log_likelihood - bound.iter().sum::<f64>()) / bound.len().max(1) as f64
}

/// At every frame, the best log-likelihood any emitter of the aligner gives it.
fn best_frame_scores(aligner: &Aligner, mfcc: &[f32], n_frames: usize) -> Vec<f64> {
    use rayon::prelude::*;
    let emitters = aligner.hmms.emitters();
    let dim = aligner.hmms.dim();
    let n = n_frames.min(mfcc.len() / dim.max(1));
    (0..n)
        .into_par_iter()
        .map(|t| {
            let x = &mfcc[t * dim..(t + 1) * dim];
            emitters
                .iter()
                .map(|g| g.log_likelihood(x))
                .fold(f64::NEG_INFINITY, f64::max)
        })
        .collect()
}

/// Frames of the pieces whose fit is also judged one by one on long audio: a stretch of
/// wrong text a few sentences long drags its piece's fit far below [`DIALOG_FIT_FLOOR`]
/// while the average over a long file hardly moves. Ten seconds hold a few sentences, so
/// that text really said stays above the floor (its single sentences do).
pub const DIALOG_FIT_PIECE_FRAMES: usize = 1000;

/// The fit of a stretch of an alignment.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PieceFit {
    /// First frame.
    pub start: usize,
    /// One past the last frame.
    pub end: usize,
    /// [`alignment_fit`] of the stretch: the scores of its frames in the aligned states
    /// (emission and transition) against the best emitter's.
    pub fit: f64,
}

/// The piece of [`DIALOG_FIT_PIECE_FRAMES`] (the last one up to half again as long) whose
/// alignment fits worst; `bound` is [`best_frame_scores`].
fn worst_piece(
    aligner: &Aligner,
    mfcc: &[f32],
    states: &[mouthsync_hmm::align::StateLabel],
    bound: &[f64],
) -> Option<PieceFit> {
    let dim = aligner.hmms.dim();
    let mut score = vec![0f64; bound.len()];
    for l in states {
        let model = aligner.hmms.model(l.phone)?;
        let g = aligner.hmms.emitter(*model.emitters.get(l.state)?)?;
        let end = l.end.min(score.len());
        for (t, s) in score.iter_mut().enumerate().take(end).skip(l.start) {
            let stay = if t + 1 == l.end {
                model.log_next[l.state]
            } else {
                model.log_self[l.state]
            };
            *s = g.log_likelihood(&mfcc[t * dim..(t + 1) * dim]) + stay;
        }
    }
    let n = bound.len();
    let mut pieces = Vec::new();
    let mut start = 0;
    while start < n {
        let end = if n - start < DIALOG_FIT_PIECE_FRAMES * 3 / 2 {
            n
        } else {
            start + DIALOG_FIT_PIECE_FRAMES
        };
        let gap: f64 = (start..end).map(|t| score[t] - bound[t]).sum();
        pieces.push(PieceFit {
            start,
            end,
            fit: gap / (end - start) as f64,
        });
        start = end;
    }
    pieces.into_iter().min_by(|a, b| a.fit.total_cmp(&b.fit))
}

/// Share of frames whose phone agrees between an alignment of a whole recording and
/// alignments of its pieces (each with the frame it starts at in the whole), and the number of
/// frames compared.
pub fn phone_agreement(whole: &[(u16, u8)], pieces: &[(usize, FrameStates)]) -> (f64, usize) {
    let (mut agree, mut total) = (0usize, 0usize);
    for (offset, states) in pieces {
        for (w, s) in whole.iter().skip(*offset).zip(states) {
            total += 1;
            agree += usize::from(w.0 == s.0);
        }
    }
    (agree as f64 / total.max(1) as f64, total)
}

/// A forced alignment of dialog text.
#[derive(Debug, Clone, PartialEq)]
pub struct DialogAlignment {
    /// The `(phone, state)` of every frame.
    pub states: FrameStates,
    /// Words that were not in the lexicon (spelt by letter rules).
    pub unknown: Vec<String>,
    /// [`alignment_fit`] of the alignment; −∞ when no alignment exists (then `states` are
    /// all silence).
    pub fit: f64,
    /// On audio longer than [`LONG_DIALOG_FRAMES`], the piece that fits worst.
    pub worst_piece: Option<PieceFit>,
}

/// Force-aligns dialog text: optional silence, the words (all their pronunciations, an
/// optional short pause or silence between words), optional silence; the words may fall
/// anywhere in the recording. Returns the per-frame `(phone, state)` and the words that were
/// not in the lexicon.
pub fn align_dialog(
    aligner: &Aligner,
    lexicon: &Lexicon,
    text: &str,
    mfcc: &[f32],
    n_frames: usize,
) -> Result<(FrameStates, Vec<String>)> {
    let a = align_dialog_scored(aligner, lexicon, text, mfcc, n_frames)?;
    if a.fit == f64::NEG_INFINITY {
        return Err(not_aligned(&"no path through the words"));
    }
    Ok((a.states, a.unknown))
}

fn not_aligned(why: &dyn std::fmt::Display) -> Error {
    Error::Invalid(format!(
        "the dialog text could not be aligned to the audio ({why}); is the audio long enough for the words, and are they the words spoken?"
    ))
}

/// [`align_dialog`] with the alignment's fit to the audio; text that cannot be aligned at all
/// (no path through its words) is not an error here but a fit of −∞.
pub fn align_dialog_scored(
    aligner: &Aligner,
    lexicon: &Lexicon,
    text: &str,
    mfcc: &[f32],
    n_frames: usize,
) -> Result<DialogAlignment> {
    let words = dialog_words(text);
    if words.is_empty() {
        return Err(Error::EmptyDialog);
    }
    let mut unknown = Vec::new();
    let whole = |pronunciations: Vec<Vec<usize>>| WordSegment {
        start: 0,
        end: n_frames,
        pronunciations,
    };
    let mut segments = vec![whole(vec![vec![SIL], vec![]])];
    for (i, w) in words.iter().enumerate() {
        let prons = match lexicon.pronunciations(w) {
            Ok(p) => p.to_vec(),
            Err(_) => {
                unknown.push(w.clone());
                let s = spell(w);
                if s.is_empty() {
                    continue;
                }
                vec![s]
            }
        };
        if i > 0 {
            segments.push(whole(vec![vec![SP], vec![SIL], vec![]]));
        }
        segments.push(whole(prons));
    }
    segments.push(whole(vec![vec![SIL], vec![]]));
    let utt = AlignUtterance {
        features: mfcc.to_vec(),
        dim: AUDIO_DIM,
        segments,
    };
    let alignment = match align_words(aligner, &utt) {
        Ok(a) => a,
        // No path through the words: the text fits not at all.
        Err(e) if e.is_no_path() => {
            return Ok(DialogAlignment {
                states: vec![(SIL as u16, 0u8); n_frames],
                unknown,
                fit: f64::NEG_INFINITY,
                worst_piece: None,
            })
        }
        Err(e) => return Err(not_aligned(&e)),
    };
    let mut out = vec![(SIL as u16, 0u8); n_frames];
    for l in &alignment.states {
        for o in out[l.start.min(n_frames)..l.end.min(n_frames)].iter_mut() {
            *o = (l.phone as u16, l.state as u8);
        }
    }
    let bound = best_frame_scores(aligner, mfcc, n_frames);
    let worst_piece = (n_frames > LONG_DIALOG_FRAMES)
        .then(|| worst_piece(aligner, mfcc, &alignment.states, &bound))
        .flatten();
    Ok(DialogAlignment {
        states: out,
        unknown,
        fit: fit_against(&bound, alignment.log_likelihood),
        worst_piece,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_seconds_and_htk_units() {
        let p = Path::new("x.lab");
        let s = parse_phone_labels("0.0 0.1 sil\n0.1 0.25 HH\n0.25 0.5 AY1\n", p).unwrap();
        assert_eq!(s.len(), 3);
        assert_eq!(s[2].phone, phone_id("AY").unwrap());
        let h = parse_phone_labels("0 1000000 pau\n1000000 2500000 hh\n2500000 5000000 ay\n", p)
            .unwrap();
        assert!((h[1].start - 0.1).abs() < 1e-9 && (h[2].end - 0.5).abs() < 1e-9);
        assert_eq!(h[0].phone, SIL);
        assert!(parse_phone_labels("0.2 0.1 AA\n", p).is_err());
        assert!(parse_phone_labels("0.0 0.3 AA\n0.2 0.4 B\n", p).is_err());
        assert!(parse_phone_labels("0.0 0.3 QQ\n", p).is_err());
        assert!(parse_phone_labels("", p).is_err());
    }

    #[test]
    fn frames_split_phones_into_three_states() {
        let spans = [PhoneSpan {
            start: 0.1,
            end: 0.4,
            phone: phone_id("AA").unwrap(),
        }];
        let f = frame_states(&spans, 50).unwrap();
        let aa = phone_id("AA").unwrap() as u16;
        assert_eq!(f[9], (SIL as u16, 2));
        assert_eq!(f[10], (aa, 0));
        assert_eq!(f[20], (aa, 1));
        assert_eq!(f[39], (aa, 2));
        assert_eq!(f[40].0, SIL as u16);
        assert_eq!(f[0], (SIL as u16, 0));
        assert!(frame_states(&[], 10).is_err());
    }

    #[test]
    fn dialog_words_and_spelling() {
        assert_eq!(
            dialog_words("Bin blue, at S three -- again!"),
            vec!["bin", "blue", "at", "s", "three", "again"]
        );
        assert_eq!(dialog_words("don't 'quote'"), vec!["don't", "quote"]);
        let names = |w: &str| -> Vec<&str> {
            spell(w)
                .into_iter()
                .map(crate::phones::phone_name)
                .collect()
        };
        assert_eq!(
            names("mouthsync"),
            vec!["M", "AW", "TH", "S", "Y", "N", "K"]
        );
        assert_eq!(names("pull"), vec!["P", "AH", "L"]);
    }
}
