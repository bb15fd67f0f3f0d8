//! A lip-sync benchmark over a TIMIT-layout directory (`SPEAKER/UTT.wav|.phn|.wrd|.txt`, the
//! hand-labelled phones of TIMIT's 61-phone set in 16 kHz samples): how well a cue track
//! (mouthsync's, or another tool's cue files, e.g. Rhubarb Lip Sync's TSV) shows what the hand
//! labels say the mouth does. Every measure reads the cue track on the 10 ms grid: frame `k`
//! spans `[k/100, (k+1)/100)` s and shows the cue at its centre (`(k + 0.5)/100` s; past the
//! last cue, the rest shape).
//!
//! - **(a) Bilabial closures shown closed.** The events are every `m` and `em`, and every `b`
//!   or `p` release together with the `bcl`/`pcl` closure right before it (one event from the
//!   closure's start to the release's end); a release with no bilabial closure before it, and a
//!   `bcl`/`pcl` not followed by its own release (`pcl t`), are events of their own. An event
//!   is shown closed when at least one of its frames shows A or X (the two shapes with the lips
//!   together). An event's frames are those whose centre lies inside it; an event shorter than
//!   that has one frame, the one holding its midpoint.
//! - **(b) Open vowels shown open.** The segments labelled `aa ae ah ao aw ay`. A segment is
//!   shown open when at least half of its frames (as above) show C, D, E or H: C "open", D
//!   "wide open", E "slightly rounded, not wider open than C", and H, which Rhubarb describes
//!   as "at least as open as C, not quite D" (the tongue raised for an L beside the vowel).
//! - **(c) Openness r.** Per sentence, Pearson's r between the cue track's openness per frame
//!   ([`Shape::openness`]) and the hand labels' openness per frame over the whole recording (to
//!   the last label's end): the phone at the frame's centre looked up in [`phone_openness`]
//!   (silence, bilabials 0; labiodentals and `w` 0.15; other consonants 0.25; `hh hv q` 0.5;
//!   close vowels 0.4; mid vowels 0.65; open vowels 1), then a centred 5-frame (50 ms) moving
//!   mean for coarticulation (the mouth moves towards a phone before it starts). The figure is
//!   the mean of the sentences' r.
//! - **(d) With dialog text** (mouthsync's own analysis only): the share of sentences whose text
//!   was used (no "does not fit" warning), and the share of the hand labels' phone boundaries
//!   with a boundary of the analysis's phone track ([`mouthsync_lipsync::Frame::phone`], `sil` and `sp` one
//!   phone) within [`BOUNDARY_TOLERANCE`]. The hand labels are first folded into the CMU phone
//!   set ([`fold_phones`]): a closure merged into its release (`bcl b`, `dcl d`, `dcl jh`, `tcl
//!   ch`, …, a lone closure its stop), `h#`/`pau` silence, `epi` and `q` (no phone of their own)
//!   merged into the next segment (`q` before a silence or at the end, into the one before),
//!   TIMIT's variants onto their CMU phone (`ax` → AH, `ix` → IH, `axr` → ER, `el` → L, `nx` →
//!   N, `dx` → D, `hv` → HH, …), and neighbours with the same phone joined. The boundaries are
//!   the instants where the folded phone changes (not the recording's start and end: the
//!   speech's onset after the leading silence and its offset are boundaries).
//!
//! Per speaker the counts of (a), (b), (d) are pooled over the speaker's sentences and (c) is
//! the mean of its sentences; [`Summary`] gives the mean over speakers and the figures pooled
//! over every sentence.

use crate::error::{Error, Result};
use mouthsync_lipsync::shapes::{shape_at, Cue, Shape};
use mouthsync_lipsync::FRAME_RATE;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// TIMIT's sample rate: `.phn`, `.wrd` and `.txt` times are in samples at this rate.
pub const LABEL_RATE: f64 = 16_000.0;
/// How near a boundary of the phone track must be to a hand-labelled one, seconds.
pub const BOUNDARY_TOLERANCE: f64 = 0.020;
/// Frames of the moving mean that smooths the hand labels' openness (centred; 50 ms).
pub const SMOOTHING_FRAMES: usize = 5;

/// TIMIT's 61 phones.
pub const TIMIT_PHONES: [&str; 61] = [
    "aa", "ae", "ah", "ao", "aw", "ax", "ax-h", "axr", "ay", "b", "bcl", "ch", "d", "dcl", "dh",
    "dx", "eh", "el", "em", "en", "eng", "epi", "er", "ey", "f", "g", "gcl", "h#", "hh", "hv",
    "ih", "ix", "iy", "jh", "k", "kcl", "l", "m", "n", "ng", "nx", "ow", "oy", "p", "pau", "pcl",
    "q", "r", "s", "sh", "t", "tcl", "th", "uh", "uw", "ux", "v", "w", "y", "z", "zh",
];

/// The open vowels of measure (b).
pub const OPEN_VOWELS: [&str; 6] = ["aa", "ae", "ah", "ao", "aw", "ay"];

/// The shapes that show an open mouth in measure (b).
pub const OPEN_SHAPES: [Shape; 4] = [Shape::C, Shape::D, Shape::E, Shape::H];

/// One hand-labelled segment, times in seconds.
#[derive(Debug, Clone, PartialEq)]
pub struct Segment {
    pub start: f64,
    pub end: f64,
    pub label: String,
}

/// How open the mouth is for a TIMIT phone, 0 (closed) – 1 (wide open); `None` for a label
/// that is not one of TIMIT's 61. A plain articulatory table: the lips shut for silence and
/// the bilabials (closures included); nearly shut for `f v` (lower lip on the teeth) and `w`
/// (narrow rounding); the jaw nearly closed for the other consonants; `hh hv q` take the
/// mouth of the vowel around them, taken as half open; then the vowels by height: close (`iy
/// ih ix uw ux uh er axr`), mid (`eh ey ow oy ax ax-h`) and open.
pub fn phone_openness(label: &str) -> Option<f64> {
    Some(match label {
        "h#" | "pau" | "epi" | "m" | "em" | "b" | "p" | "bcl" | "pcl" => 0.0,
        "f" | "v" | "w" => 0.15,
        "hh" | "hv" | "q" => 0.5,
        "iy" | "ih" | "ix" | "uw" | "ux" | "uh" | "er" | "axr" => 0.4,
        "eh" | "ey" | "ow" | "oy" | "ax" | "ax-h" => 0.65,
        "aa" | "ae" | "ah" | "ao" | "aw" | "ay" => 1.0,
        l if TIMIT_PHONES.contains(&l) => 0.25,
        _ => return None,
    })
}

/// The non-blank lines of a text of `n_fields` whitespace-separated fields a line, in order:
/// each line's number (from 1) and fields, or the error of a line with another number of them
/// (`form` says what a line should hold).
fn records<'a>(
    text: &'a str,
    origin: &'a Path,
    n_fields: usize,
    form: &'a str,
) -> impl Iterator<Item = Result<(usize, Vec<&'a str>)>> + 'a {
    text.lines()
        .enumerate()
        .map(|(i, line)| (i + 1, line.trim()))
        .filter(|(_, line)| !line.is_empty())
        .map(move |(number, line)| {
            let f: Vec<&str> = line.split_whitespace().collect();
            if f.len() == n_fields {
                Ok((number, f))
            } else {
                Err(Error::parse(
                    origin,
                    number,
                    format!("expected `{form}`, got `{line}`"),
                ))
            }
        })
}

/// Reads a TIMIT `.phn` (or `.wrd`) file: `start end label` per line, times in samples at
/// 16 kHz. With `phones`, every label must be one of TIMIT's 61 phones. Segments must be in
/// order and not overlap.
pub fn parse_segments(text: &str, origin: &Path, phones: bool) -> Result<Vec<Segment>> {
    let mut out: Vec<Segment> = Vec::new();
    for record in records(text, origin, 3, "start end label") {
        let (number, f) = record?;
        let bad = |msg: String| Error::parse(origin, number, msg);
        let num = |s: &str| {
            s.parse::<u64>()
                .map_err(|_| bad(format!("bad sample index `{s}`")))
        };
        let (a, b) = (num(f[0])?, num(f[1])?);
        if b < a {
            return Err(bad(format!(
                "the segment ends ({b}) before it starts ({a})"
            )));
        }
        let (start, end) = (a as f64 / LABEL_RATE, b as f64 / LABEL_RATE);
        if let Some(prev) = out.last() {
            if start < prev.end - 1e-9 {
                return Err(bad(format!(
                    "the segment starts ({a}) before the previous one ends"
                )));
            }
        }
        let label = f[2].to_string();
        if phones && phone_openness(&label).is_none() {
            return Err(bad(format!("`{label}` is not one of TIMIT's 61 phones")));
        }
        out.push(Segment { start, end, label });
    }
    if out.is_empty() {
        return Err(Error::bad_file(origin, "no segments"));
    }
    Ok(out)
}

/// Reads a TIMIT `.txt` file (`start end sentence text`): the text.
pub fn parse_sentence_text(text: &str, origin: &Path) -> Result<String> {
    let line = text.lines().find(|l| !l.trim().is_empty()).unwrap_or("");
    let mut f = line.split_whitespace();
    let (a, b) = (f.next(), f.next());
    let rest: Vec<&str> = f.collect();
    if a.and_then(|s| s.parse::<u64>().ok()).is_none()
        || b.and_then(|s| s.parse::<u64>().ok()).is_none()
        || rest.is_empty()
    {
        return Err(Error::bad_file(
            origin,
            "expected `start end sentence text` on the first line",
        ));
    }
    Ok(rest.join(" "))
}

/// Reads cues in Rhubarb Lip Sync's TSV (`time<TAB>shape` per line, seconds, shapes A–H and
/// X; each cue lasts until the next starts, the last until the end of time).
pub fn parse_cue_tsv(text: &str, origin: &Path) -> Result<Vec<Cue>> {
    let mut cues: Vec<Cue> = Vec::new();
    for record in records(text, origin, 2, "time<TAB>shape") {
        let (number, f) = record?;
        let bad = |msg: String| Error::parse(origin, number, msg);
        let t = f[0]
            .parse::<f64>()
            .ok()
            .filter(|t| t.is_finite() && *t >= 0.0)
            .ok_or_else(|| bad(format!("bad time `{}`", f[0])))?;
        let mut chars = f[1].chars();
        let shape = match (chars.next(), chars.next()) {
            (Some(c), None) => Shape::from_letter(c),
            _ => None,
        }
        .ok_or_else(|| bad(format!("bad shape `{}` (A–H or X)", f[1])))?;
        if let Some(prev) = cues.last_mut() {
            if t < prev.start {
                return Err(bad(format!("time {t} is before the cue above it")));
            }
            prev.end = t;
        }
        cues.push(Cue {
            start: t,
            end: f64::INFINITY,
            shape,
        });
    }
    if cues.is_empty() {
        return Err(Error::bad_file(origin, "no cues"));
    }
    Ok(cues)
}

/// The frames of a span: those whose centre lies in `[start, end)`, or for a span too short
/// to hold a centre, the frame holding its midpoint.
pub fn span_frames(start: f64, end: f64) -> std::ops::Range<usize> {
    let first = (start * FRAME_RATE - 0.5).ceil().max(0.0) as usize;
    let mut last = first;
    while (last as f64 + 0.5) / FRAME_RATE < end {
        last += 1;
    }
    if last > first {
        first..last
    } else {
        let mid = ((start + end) / 2.0 * FRAME_RATE).floor().max(0.0) as usize;
        mid..mid + 1
    }
}

fn frame_shape(cues: &[Cue], k: usize, rest: Shape) -> Shape {
    shape_at(cues, (k as f64 + 0.5) / FRAME_RATE, rest)
}

/// The bilabial closure events of measure (a), `(start, end)` in seconds.
pub fn bilabial_events(phones: &[Segment]) -> Vec<(f64, f64)> {
    let mut out = Vec::new();
    let mut i = 0;
    while i < phones.len() {
        let p = &phones[i];
        match p.label.as_str() {
            "m" | "em" | "b" | "p" => out.push((p.start, p.end)),
            c @ ("bcl" | "pcl") => {
                let release = if c == "bcl" { "b" } else { "p" };
                match phones.get(i + 1) {
                    Some(r) if r.label == release => {
                        out.push((p.start, r.end));
                        i += 1;
                    }
                    _ => out.push((p.start, p.end)),
                }
            }
            _ => {}
        }
        i += 1;
    }
    out
}

/// The open-vowel segments of measure (b).
pub fn open_vowels(phones: &[Segment]) -> Vec<(f64, f64)> {
    phones
        .iter()
        .filter(|p| OPEN_VOWELS.contains(&p.label.as_str()))
        .map(|p| (p.start, p.end))
        .collect()
}

/// How many of the events show A or X in at least one of their frames.
pub fn closed_count(cues: &[Cue], rest: Shape, events: &[(f64, f64)]) -> usize {
    events
        .iter()
        .filter(|&&(a, b)| {
            span_frames(a, b).any(|k| matches!(frame_shape(cues, k, rest), Shape::A | Shape::X))
        })
        .count()
}

/// How many of the segments show an open shape ([`OPEN_SHAPES`]) in at least half of their
/// frames.
pub fn open_count(cues: &[Cue], rest: Shape, segments: &[(f64, f64)]) -> usize {
    segments
        .iter()
        .filter(|&&(a, b)| {
            let frames = span_frames(a, b);
            let n = frames.len();
            let open = frames
                .filter(|&k| OPEN_SHAPES.contains(&frame_shape(cues, k, rest)))
                .count();
            2 * open >= n
        })
        .count()
}

/// Frames of a sentence: those whose centre is before the last label's end.
pub fn n_frames(phones: &[Segment]) -> usize {
    let end = phones.last().map_or(0.0, |p| p.end);
    let mut n = 0;
    while (n as f64 + 0.5) / FRAME_RATE < end {
        n += 1;
    }
    n
}

/// The hand labels' openness for `n` frames: [`phone_openness`] of the phone at each frame's
/// centre (0 in a gap), smoothed by a centred [`SMOOTHING_FRAMES`] moving mean (fewer frames
/// at the edges).
pub fn reference_openness(phones: &[Segment], n: usize) -> Vec<f64> {
    let raw: Vec<f64> = (0..n)
        .map(|k| {
            let t = (k as f64 + 0.5) / FRAME_RATE;
            let i = phones.partition_point(|p| p.start <= t);
            match i.checked_sub(1).map(|i| &phones[i]) {
                Some(p) if t < p.end => phone_openness(&p.label).unwrap_or(0.0),
                _ => 0.0,
            }
        })
        .collect();
    let h = SMOOTHING_FRAMES / 2;
    (0..n)
        .map(|k| {
            let (a, b) = (k.saturating_sub(h), (k + h + 1).min(n));
            raw[a..b].iter().sum::<f64>() / (b - a) as f64
        })
        .collect()
}

/// The cue track's openness ([`Shape::openness`]) for `n` frames.
pub fn cue_openness(cues: &[Cue], rest: Shape, n: usize) -> Vec<f64> {
    (0..n)
        .map(|k| f64::from(frame_shape(cues, k, rest).openness()))
        .collect()
}

/// The CMU phone (a name of [`mouthsync_phonetics::PHONES`]) a TIMIT phone folds onto;
/// `None` for closures, `epi` and `q`, which [`fold_phones`] merges into a neighbour.
pub fn timit_to_cmu(label: &str) -> Option<&'static str> {
    Some(match label {
        "aa" => "AA",
        "ae" => "AE",
        "ah" | "ax" | "ax-h" => "AH",
        "ao" => "AO",
        "aw" => "AW",
        "axr" | "er" => "ER",
        "ay" => "AY",
        "b" => "B",
        "ch" => "CH",
        "d" | "dx" => "D",
        "dh" => "DH",
        "eh" => "EH",
        "el" | "l" => "L",
        "em" | "m" => "M",
        "en" | "n" | "nx" => "N",
        "eng" | "ng" => "NG",
        "ey" => "EY",
        "f" => "F",
        "g" => "G",
        "hh" | "hv" => "HH",
        "ih" | "ix" => "IH",
        "iy" => "IY",
        "jh" => "JH",
        "k" => "K",
        "ow" => "OW",
        "oy" => "OY",
        "p" => "P",
        "r" => "R",
        "s" => "S",
        "sh" => "SH",
        "t" => "T",
        "th" => "TH",
        "uh" => "UH",
        "uw" | "ux" => "UW",
        "v" => "V",
        "w" => "W",
        "y" => "Y",
        "z" => "Z",
        "zh" => "ZH",
        "h#" | "pau" => "sil",
        _ => return None,
    })
}

/// The releases a closure merges into, and the stop a lone closure is.
fn closure(label: &str) -> Option<(&'static [&'static str], &'static str)> {
    Some(match label {
        "bcl" => (&["b"], "B"),
        "dcl" => (&["d", "jh"], "D"),
        "gcl" => (&["g"], "G"),
        "pcl" => (&["p"], "P"),
        "tcl" => (&["t", "ch"], "T"),
        "kcl" => (&["k"], "K"),
        _ => return None,
    })
}

/// The hand labels folded into CMU phones (see the module's notes): `(start, end, phone)`,
/// neighbours always different phones.
pub fn fold_phones(phones: &[Segment]) -> Vec<(f64, f64, &'static str)> {
    // First each segment's CMU phone, `None` for those merged into the next one.
    let mut named: Vec<(f64, f64, Option<&'static str>)> = Vec::with_capacity(phones.len());
    for (i, p) in phones.iter().enumerate() {
        let next = phones.get(i + 1).map(|n| n.label.as_str());
        let phone = match (closure(&p.label), p.label.as_str()) {
            (Some((releases, _)), _) if next.is_some_and(|n| releases.contains(&n)) => None,
            (Some((_, stop)), _) => Some(stop),
            (None, "epi") => None,
            (None, "q") => None,
            (None, l) => timit_to_cmu(l),
        };
        named.push((p.start, p.end, phone));
    }
    // `q` before a silence or at the end joins the segment before it.
    for i in 0..named.len() {
        if phones[i].label == "q" && i > 0 {
            let next = named.get(i + 1).and_then(|n| n.2);
            if next.is_none_or(|n| n == "sil") {
                named[i].2 = named[i - 1].2;
            }
        }
    }
    let mut out: Vec<(f64, f64, &'static str)> = Vec::new();
    let mut pending: Option<f64> = None;
    for (start, end, phone) in named {
        let Some(phone) = phone else {
            pending.get_or_insert(start);
            continue;
        };
        let start = pending.take().unwrap_or(start);
        match out.last_mut() {
            Some(last) if last.2 == phone => last.1 = end,
            _ => out.push((start, end, phone)),
        }
    }
    // Something merged forward at the very end (a trailing `epi`) joins the last segment.
    if let (Some(_), Some(last)) = (pending, out.last_mut()) {
        last.1 = phones.last().map_or(last.1, |p| p.end);
    }
    out
}

/// The boundaries of the folded hand labels, seconds (where the phone changes).
pub fn reference_boundaries(phones: &[Segment]) -> Vec<f64> {
    fold_phones(phones).windows(2).map(|w| w[1].0).collect()
}

/// The boundaries of a per-frame phone track (ids into [`mouthsync_phonetics::PHONES`];
/// `sil` and `sp` are one phone): the start of every frame whose phone differs from the one
/// before, seconds.
pub fn track_boundaries(track: &[u8]) -> Vec<f64> {
    let id = |p: u8| {
        let p = usize::from(p);
        if p == mouthsync_phonetics::SP {
            mouthsync_phonetics::SIL
        } else {
            p
        }
    };
    (1..track.len())
        .filter(|&k| id(track[k]) != id(track[k - 1]))
        .map(|k| k as f64 / FRAME_RATE)
        .collect()
}

/// How many of the `reference` boundaries have one of `track` (sorted) within `tolerance`.
pub fn boundaries_within(reference: &[f64], track: &[f64], tolerance: f64) -> usize {
    reference
        .iter()
        .filter(|&&t| {
            let i = track.partition_point(|&x| x < t);
            [i.checked_sub(1), Some(i)]
                .into_iter()
                .flatten()
                .filter_map(|j| track.get(j))
                .any(|&x| (x - t).abs() <= tolerance + 1e-9)
        })
        .count()
}

/// One sentence of a TIMIT-layout directory.
#[derive(Debug, Clone, PartialEq)]
pub struct Sentence {
    pub speaker: String,
    pub utterance: String,
    /// The audio (`UTT.wav`; it may be missing).
    pub audio: PathBuf,
    pub phones: Vec<Segment>,
    /// The sentence's text (`UTT.txt`), when the file is there.
    pub text: Option<String>,
}

impl Sentence {
    /// The name of the sentence's cue file in another tool's directory: `SPEAKER_UTT.tsv`.
    pub fn cue_file_name(&self) -> String {
        format!("{}_{}.tsv", self.speaker, self.utterance)
    }
}

/// Every sentence of a TIMIT-layout directory (`DIR/SPEAKER/UTT.phn`, sorted by speaker and
/// utterance). A directory without `.phn` files is not a speaker; a directory without any is
/// an error, and so is a label file that cannot be read.
pub fn find_sentences(dir: &Path) -> Result<Vec<Sentence>> {
    let list = |d: &Path| -> Result<Vec<PathBuf>> {
        let mut v: Vec<PathBuf> = std::fs::read_dir(d)
            .map_err(|e| Error::io(d, e))?
            .map(|e| e.map(|e| e.path()).map_err(|e| Error::io(d, e)))
            .collect::<Result<_>>()?;
        v.sort();
        Ok(v)
    };
    if !dir.is_dir() {
        return Err(Error::invalid(format!(
            "{}: not a directory (a TIMIT-layout directory SPEAKER/UTT.phn is expected)",
            dir.display()
        )));
    }
    let mut out = Vec::new();
    for sub in list(dir)? {
        if !sub.is_dir() {
            continue;
        }
        let speaker = sub
            .file_name()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_default();
        for phn in list(&sub)? {
            if phn.extension().is_none_or(|e| e != "phn") {
                continue;
            }
            let utterance = phn
                .file_stem()
                .map(|s| s.to_string_lossy().into_owned())
                .unwrap_or_default();
            let text = std::fs::read_to_string(&phn).map_err(|e| Error::io(&phn, e))?;
            let phones = parse_segments(&text, &phn, true)?;
            let txt = phn.with_extension("txt");
            let text = if txt.exists() {
                let t = std::fs::read_to_string(&txt).map_err(|e| Error::io(&txt, e))?;
                Some(parse_sentence_text(&t, &txt)?)
            } else {
                None
            };
            out.push(Sentence {
                speaker: speaker.clone(),
                utterance,
                audio: phn.with_extension("wav"),
                phones,
                text,
            });
        }
    }
    if out.is_empty() {
        return Err(Error::invalid(format!(
            "{}: no sentences (no SPEAKER/UTT.phn files)",
            dir.display()
        )));
    }
    Ok(out)
}

/// The scores of one sentence under one system.
#[derive(Debug, Clone, PartialEq)]
pub struct SentenceScore {
    pub speaker: String,
    pub utterance: String,
    /// Bilabial closure events, and those shown closed.
    pub closures: usize,
    pub closed: usize,
    /// Open-vowel segments, and those shown open.
    pub vowels: usize,
    pub open: usize,
    /// Pearson's r of the cue openness with the hand labels' openness.
    pub r: f64,
    /// With dialog text: whether it was used.
    pub text_used: Option<bool>,
    /// With a phone track: the hand labels' boundaries, and those matched within
    /// [`BOUNDARY_TOLERANCE`].
    pub boundaries: Option<(usize, usize)>,
    /// With a phone track: its own boundaries (how many; a track that changes phone very often
    /// matches many boundaries by chance).
    pub track_boundaries: Option<usize>,
}

/// Scores a cue track (`rest` shown past its end) on a sentence, measures (a)–(c).
pub fn score_cues(s: &Sentence, cues: &[Cue], rest: Shape) -> SentenceScore {
    let events = bilabial_events(&s.phones);
    let vowels = open_vowels(&s.phones);
    let n = n_frames(&s.phones);
    SentenceScore {
        speaker: s.speaker.clone(),
        utterance: s.utterance.clone(),
        closures: events.len(),
        closed: closed_count(cues, rest, &events),
        vowels: vowels.len(),
        open: open_count(cues, rest, &vowels),
        r: crate::eval::pearson(
            &cue_openness(cues, rest, n),
            &reference_openness(&s.phones, n),
        ),
        text_used: None,
        boundaries: None,
        track_boundaries: None,
    }
}

/// Whether an analysis used its dialog text (no "does not fit" warning).
pub fn text_used(a: &mouthsync_lipsync::Analysis) -> bool {
    !a.warnings.iter().any(|w| w.contains("does not fit"))
}

/// Scores an analysis's cues and phone track on a sentence; `dialog` says the analysis was
/// given the sentence's text (measure (d)).
pub fn score_analysis(
    s: &Sentence,
    a: &mouthsync_lipsync::Analysis,
    cues: &[Cue],
    rest: Shape,
    dialog: bool,
) -> SentenceScore {
    let mut score = score_cues(s, cues, rest);
    let reference = reference_boundaries(&s.phones);
    let track: Vec<u8> = a.frames.iter().map(|f| f.phone).collect();
    let ours = track_boundaries(&track);
    let hits = boundaries_within(&reference, &ours, BOUNDARY_TOLERANCE);
    score.boundaries = Some((reference.len(), hits));
    score.track_boundaries = Some(ours.len());
    score.text_used = dialog.then(|| text_used(a));
    score
}

/// The figures of a group of sentences (a speaker's, or all).
#[derive(Debug, Clone, PartialEq)]
pub struct Figures {
    pub sentences: usize,
    pub closures: usize,
    pub closed: usize,
    pub vowels: usize,
    pub open: usize,
    /// Closed / closures, open / vowels (pooled); NaN when there are none.
    pub closed_share: f64,
    pub open_share: f64,
    /// Mean of the sentences' r.
    pub r: f64,
    /// Share of the sentences with dialog text whose text was used.
    pub text_used: Option<f64>,
    /// Share of the boundaries matched (pooled), and the counts.
    pub boundaries: Option<(f64, usize, usize)>,
}

fn ratio(a: usize, b: usize) -> f64 {
    if b == 0 {
        f64::NAN
    } else {
        a as f64 / b as f64
    }
}

fn mean(v: impl Iterator<Item = f64>) -> f64 {
    let (s, n) = v.fold((0.0, 0usize), |(s, n), x| (s + x, n + 1));
    if n == 0 {
        f64::NAN
    } else {
        s / n as f64
    }
}

impl Figures {
    /// The figures pooled over `scores`.
    pub fn pooled(scores: &[&SentenceScore]) -> Figures {
        let sum = |f: &dyn Fn(&SentenceScore) -> usize| scores.iter().map(|s| f(s)).sum::<usize>();
        let (closures, closed) = (sum(&|s| s.closures), sum(&|s| s.closed));
        let (vowels, open) = (sum(&|s| s.vowels), sum(&|s| s.open));
        let with_text: Vec<bool> = scores.iter().filter_map(|s| s.text_used).collect();
        let bounds: Vec<(usize, usize)> = scores.iter().filter_map(|s| s.boundaries).collect();
        let (bn, bh) = bounds.iter().fold((0, 0), |(n, h), &(a, b)| (n + a, h + b));
        Figures {
            sentences: scores.len(),
            closures,
            closed,
            vowels,
            open,
            closed_share: ratio(closed, closures),
            open_share: ratio(open, vowels),
            r: mean(scores.iter().map(|s| s.r)),
            text_used: (!with_text.is_empty())
                .then(|| ratio(with_text.iter().filter(|&&u| u).count(), with_text.len())),
            boundaries: (!bounds.is_empty()).then(|| (ratio(bh, bn), bn, bh)),
        }
    }

    /// The mean of groups' figures (counts summed, shares and r averaged over the groups).
    pub fn mean_of(groups: &[Figures]) -> Figures {
        let sum = |f: &dyn Fn(&Figures) -> usize| groups.iter().map(f).sum::<usize>();
        let avg = |f: &dyn Fn(&Figures) -> f64| mean(groups.iter().map(f).filter(|x| !x.is_nan()));
        let any_text = groups.iter().any(|g| g.text_used.is_some());
        let any_bounds = groups.iter().any(|g| g.boundaries.is_some());
        Figures {
            sentences: sum(&|g| g.sentences),
            closures: sum(&|g| g.closures),
            closed: sum(&|g| g.closed),
            vowels: sum(&|g| g.vowels),
            open: sum(&|g| g.open),
            closed_share: avg(&|g| g.closed_share),
            open_share: avg(&|g| g.open_share),
            r: avg(&|g| g.r),
            text_used: any_text.then(|| avg(&|g| g.text_used.unwrap_or(f64::NAN))),
            boundaries: any_bounds.then(|| {
                (
                    avg(&|g| g.boundaries.map_or(f64::NAN, |b| b.0)),
                    sum(&|g| g.boundaries.map_or(0, |b| b.1)),
                    sum(&|g| g.boundaries.map_or(0, |b| b.2)),
                )
            }),
        }
    }
}

/// A system's figures: per speaker (sorted), the mean over speakers, and pooled.
#[derive(Debug, Clone, PartialEq)]
pub struct Summary {
    pub speakers: Vec<(String, Figures)>,
    pub mean: Figures,
    pub pooled: Figures,
}

impl Summary {
    pub fn of(scores: &[SentenceScore]) -> Summary {
        let mut by: BTreeMap<&str, Vec<&SentenceScore>> = BTreeMap::new();
        for s in scores {
            by.entry(s.speaker.as_str()).or_default().push(s);
        }
        let speakers: Vec<(String, Figures)> = by
            .into_iter()
            .map(|(k, v)| (k.to_string(), Figures::pooled(&v)))
            .collect();
        let groups: Vec<Figures> = speakers.iter().map(|(_, f)| f.clone()).collect();
        Summary {
            mean: Figures::mean_of(&groups),
            pooled: Figures::pooled(&scores.iter().collect::<Vec<_>>()),
            speakers,
        }
    }
}

/// One system's scores of the sentences, under the name its table rows carry.
pub struct ScoredSystem {
    pub name: String,
    pub scores: Vec<SentenceScore>,
}

fn share(x: f64) -> String {
    if x.is_nan() {
        "–".into()
    } else {
        format!("{x:.2}")
    }
}

fn with_counts(x: f64, hit: usize, of: usize, counts: bool) -> String {
    if counts && !x.is_nan() {
        format!("{} ({hit}/{of})", share(x))
    } else {
        share(x)
    }
}

fn row(group: &str, system: &str, f: &Figures, counts: bool) -> String {
    let text = f.text_used.map_or("–".into(), share);
    let bounds = f
        .boundaries
        .map_or("–".into(), |(x, n, h)| with_counts(x, h, n, counts));
    format!(
        "| {group} | {system} | {} | {} | {} | {} | {text} | {bounds} |\n",
        f.sentences,
        with_counts(f.closed_share, f.closed, f.closures, counts),
        with_counts(f.open_share, f.open, f.vowels, counts),
        share(f.r),
    )
}

/// The Markdown table of `bench-timit`: every system's mean over speakers, then pooled, then
/// each speaker.
pub fn markdown_table(systems: &[ScoredSystem]) -> String {
    let summaries: Vec<(&str, Summary)> = systems
        .iter()
        .map(|s| (s.name.as_str(), Summary::of(&s.scores)))
        .collect();
    let mut t = String::from(
        "| speakers | system | sentences | bilabial closures shown closed | open vowels shown open | openness r | text used | boundaries within 20 ms |\n|---|---|---|---|---|---|---|---|\n",
    );
    for (name, s) in &summaries {
        let n = s.speakers.len();
        let group = format!("mean of {n} speaker{}", if n == 1 { "" } else { "s" });
        t.push_str(&row(&group, name, &s.mean, false));
    }
    for (name, s) in &summaries {
        t.push_str(&row("all sentences pooled", name, &s.pooled, true));
    }
    let mut speakers: Vec<&str> = summaries
        .iter()
        .flat_map(|(_, s)| s.speakers.iter().map(|(k, _)| k.as_str()))
        .collect();
    speakers.sort_unstable();
    speakers.dedup();
    for sp in speakers {
        for (name, s) in &summaries {
            if let Some((_, f)) = s.speakers.iter().find(|(k, _)| k == sp) {
                t.push_str(&row(sp, name, f, true));
            }
        }
    }
    t
}

/// Every system's score of every sentence, a TSV row each.
pub fn per_sentence_tsv(systems: &[ScoredSystem]) -> String {
    let mut s = String::from(
        "system\tspeaker\tutterance\tclosures\tclosed\tvowels\topen\tr\ttext_used\tboundaries\tboundaries_within_20ms\ttrack_boundaries\n",
    );
    for sys in systems {
        for x in &sys.scores {
            let (bn, bh) = x.boundaries.map_or(("".into(), "".into()), |(n, h)| {
                (n.to_string(), h.to_string())
            });
            s.push_str(&format!(
                "{}\t{}\t{}\t{}\t{}\t{}\t{}\t{:.4}\t{}\t{bn}\t{bh}\t{}\n",
                sys.name,
                x.speaker,
                x.utterance,
                x.closures,
                x.closed,
                x.vowels,
                x.open,
                x.r,
                x.text_used.map_or("", |u| if u { "1" } else { "0" }),
                x.track_boundaries.map_or(String::new(), |n| n.to_string()),
            ));
        }
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    fn seg(a: u64, b: u64, l: &str) -> Segment {
        Segment {
            start: a as f64 / LABEL_RATE,
            end: b as f64 / LABEL_RATE,
            label: l.into(),
        }
    }

    fn cues(spec: &[(f64, Shape)]) -> Vec<Cue> {
        let text: String = spec.iter().map(|(t, s)| format!("{t:.2}\t{s}\n")).collect();
        parse_cue_tsv(&text, Path::new("t.tsv")).unwrap()
    }

    #[test]
    fn phn_files_parse_and_bad_ones_are_refused() {
        let p = Path::new("x.phn");
        let s = parse_segments("0 1600 h#\n1600 3200 m\n", p, true).unwrap();
        assert_eq!(s[1], seg(1600, 3200, "m"));
        assert!((s[1].start - 0.1).abs() < 1e-12);
        for bad in [
            "0 1600 h#\n1600 3200 zz\n",
            "0 1600\n",
            "0 x h#\n",
            "100 50 h#\n",
            "0 1600 h#\n800 3200 m\n",
            "\n",
        ] {
            assert!(parse_segments(bad, p, true).is_err(), "{bad:?}");
        }
        let e = parse_segments("0 1600 h#\n1600 3200 zz\n", p, true).unwrap_err();
        assert!(e.to_string().contains("line 2"), "{e}");
    }

    #[test]
    fn sentence_text_is_the_line_after_the_times() {
        let t = parse_sentence_text("0 54682 She had your dark suit.\n", Path::new("a.txt"));
        assert_eq!(t.unwrap(), "She had your dark suit.");
        assert!(parse_sentence_text("She had\n", Path::new("a.txt")).is_err());
    }

    #[test]
    fn rhubarb_tsv_parses_into_cues_that_last_until_the_next() {
        let c = parse_cue_tsv("0.00\tX\n0.18\tB\n0.75\tC\n1.03\tX\n", Path::new("r.tsv")).unwrap();
        assert_eq!(c.len(), 4);
        assert_eq!((c[1].start, c[1].end, c[1].shape), (0.18, 0.75, Shape::B));
        assert_eq!(c[3].end, f64::INFINITY);
        assert_eq!(shape_at(&c, 0.5, Shape::X), Shape::B);
        assert_eq!(shape_at(&c, 5.0, Shape::X), Shape::X);
        for bad in ["0.0 Q\n", "0.5\tA\n0.2\tB\n", "x\tA\n", "0.1\tA\tB\n", ""] {
            assert!(parse_cue_tsv(bad, Path::new("r.tsv")).is_err(), "{bad:?}");
        }
    }

    #[test]
    fn span_frames_hold_centres_or_the_midpoint() {
        assert_eq!(span_frames(0.0, 0.03), 0..3);
        assert_eq!(span_frames(0.012, 0.031), 1..3);
        // 0.016–0.024 holds no centre (0.015, 0.025): the midpoint's frame, 2.
        assert_eq!(span_frames(0.016, 0.024), 2..3);
    }

    #[test]
    fn closures_merge_with_their_release_and_two_of_three_are_closed() {
        // 0.1–0.2 m; 0.3–0.35 pcl + 0.35–0.37 p; 0.5–0.55 bcl not followed by b (a lone
        // closure, then t); 0.6–0.62 a b with no closure: four events.
        let phones = vec![
            seg(0, 1600, "h#"),
            seg(1600, 3200, "m"),
            seg(3200, 4800, "aa"),
            seg(4800, 5600, "pcl"),
            seg(5600, 5920, "p"),
            seg(5920, 8000, "iy"),
            seg(8000, 8800, "bcl"),
            seg(8800, 9600, "t"),
            seg(9600, 9920, "b"),
            seg(9920, 12000, "h#"),
        ];
        let ev = bilabial_events(&phones);
        assert_eq!(ev.len(), 4);
        assert!((ev[1].0 - 0.30).abs() < 1e-9 && (ev[1].1 - 0.37).abs() < 1e-9);
        assert!((ev[2].0 - 0.50).abs() < 1e-9 && (ev[2].1 - 0.55).abs() < 1e-9);
        // Cues: A over the m, B over the p (but X over its last frame, the release at
        // 0.355–0.365), C everywhere else but the b, which shows A too; the bcl shows C.
        use Shape::*;
        let starts = [
            (0.0, X),
            (0.12, A),
            (0.19, C),
            (0.30, B),
            (0.36, X),
            (0.37, C),
            (0.60, A),
            (0.61, C),
        ];
        let c = cues(&starts);
        assert_eq!(closed_count(&c, X, &ev), 3);
        // Without the A on the b, 2 of the first 3 events only.
        let c2 = cues(&starts[..6]);
        assert_eq!(closed_count(&c2, X, &ev[..3]), 2);
        assert_eq!(closed_count(&c2, X, &ev), 2);
    }

    #[test]
    fn vowels_are_open_when_half_their_frames_are() {
        use Shape::*;
        let phones = vec![
            seg(0, 1600, "aa"),    // 0.0–0.1: 10 frames
            seg(1600, 3200, "ae"), // 0.1–0.2
            seg(3200, 4800, "iy"), // not an open vowel
            seg(4800, 6400, "ay"), // 0.3–0.4
        ];
        let v = open_vowels(&phones);
        assert_eq!(v.len(), 3);
        // aa: 5 of 10 frames D → open; ae: 4 of 10 H → not; ay: all E → open.
        let c = cues(&[
            (0.0, B),
            (0.05, D),
            (0.10, B),
            (0.16, H),
            (0.2, B),
            (0.3, E),
        ]);
        assert_eq!(open_count(&c, X, &v), 2);
        assert_eq!(open_count(&c, X, &v[1..2]), 0);
    }

    #[test]
    fn reference_openness_follows_the_table_and_correlates_with_a_matching_track() {
        let phones = vec![
            seg(0, 1600, "h#"),
            seg(1600, 3200, "aa"),
            seg(3200, 4800, "m"),
            seg(4800, 6400, "iy"),
        ];
        let n = n_frames(&phones);
        assert_eq!(n, 40);
        let o = reference_openness(&phones, n);
        assert_eq!(o[0], 0.0);
        assert_eq!(o[15], 1.0);
        assert_eq!(o[25], 0.0);
        assert!((o[35] - 0.4).abs() < 1e-12);
        // At the h#→aa boundary the mean of 5 frames: 2 of 1.0 (frames 10, 11), 3 of 0.
        assert!((o[9] - 0.4).abs() < 1e-12);
        use Shape::*;
        let c = cues(&[(0.0, X), (0.1, D), (0.2, A), (0.3, B), (0.4, X)]);
        let r = crate::eval::pearson(&cue_openness(&c, X, n), &o);
        assert!(r > 0.9, "{r}");
        let s = Sentence {
            speaker: "s".into(),
            utterance: "u".into(),
            audio: PathBuf::new(),
            phones,
            text: None,
        };
        let sc = score_cues(&s, &c, X);
        assert_eq!((sc.closures, sc.closed, sc.vowels, sc.open), (1, 1, 1, 1));
        assert!((sc.r - r).abs() < 1e-12);
        for p in TIMIT_PHONES {
            assert!(phone_openness(p).is_some(), "{p}");
        }
        assert_eq!(phone_openness("AA"), None);
    }

    #[test]
    fn folding_merges_closures_epi_and_q() {
        let phones = vec![
            seg(0, 1000, "h#"),
            seg(1000, 2000, "q"),
            seg(2000, 3000, "ix"),
            seg(3000, 3500, "dcl"),
            seg(3500, 4000, "jh"),
            seg(4000, 5000, "s"),
            seg(5000, 5200, "epi"),
            seg(5200, 6000, "m"),
            seg(6000, 7000, "ax"),
            seg(7000, 7400, "pcl"),
            seg(7400, 8000, "t"),
            seg(8000, 9000, "ae"),
            seg(9000, 9500, "q"),
            seg(9500, 12000, "h#"),
        ];
        let f = fold_phones(&phones);
        let names: Vec<&str> = f.iter().map(|x| x.2).collect();
        assert_eq!(
            names,
            ["sil", "IH", "JH", "S", "M", "AH", "P", "T", "AE", "sil"]
        );
        // q joined the IH after it, dcl the JH, epi the M; the last q joined the AE.
        assert_eq!(f[1].0, 1000.0 / LABEL_RATE);
        assert_eq!(f[2].0, 3000.0 / LABEL_RATE);
        assert_eq!(f[4].0, 5000.0 / LABEL_RATE);
        assert_eq!(f[8].1, 9500.0 / LABEL_RATE);
        let b = reference_boundaries(&phones);
        assert_eq!(b.len(), 9);
        // Same phones either side join: "n nx" is one N.
        let nn = fold_phones(&[seg(0, 100, "n"), seg(100, 200, "nx")]);
        assert_eq!(nn, vec![(0.0, 200.0 / LABEL_RATE, "N")]);
    }

    #[test]
    fn boundaries_match_within_20_ms() {
        let sil = mouthsync_phonetics::SIL as u8;
        let sp = mouthsync_phonetics::SP as u8;
        let aa = mouthsync_phonetics::phone_id("AA").unwrap() as u8;
        let m = mouthsync_phonetics::phone_id("M").unwrap() as u8;
        // sil sil sp | AA AA AA AA | M M | sil: boundaries at 0.03, 0.07, 0.09 (sil→sp none).
        let track = [sil, sil, sp, aa, aa, aa, aa, m, m, sil];
        let t = track_boundaries(&track);
        assert_eq!(t.len(), 3);
        assert!((t[0] - 0.03).abs() < 1e-12 && (t[2] - 0.09).abs() < 1e-12);
        // 0.05 is 20 ms from both 0.03 and 0.07 (matched), 0.115 is 25 ms from 0.09 (not),
        // 0.0 is 30 ms away.
        assert_eq!(boundaries_within(&[0.0, 0.05, 0.115], &t, 0.020), 1);
        assert_eq!(boundaries_within(&[0.031, 0.071, 0.089], &t, 0.020), 3);
        assert_eq!(boundaries_within(&[0.5], &[], 0.020), 0);
    }

    #[test]
    fn summaries_pool_per_speaker_then_average() {
        let sc = |sp: &str, closures, closed, r| SentenceScore {
            speaker: sp.into(),
            utterance: "u".into(),
            closures,
            closed,
            vowels: 1,
            open: 1,
            r,
            text_used: Some(closed > 0),
            boundaries: Some((10, closed)),
            track_boundaries: Some(12),
        };
        let all = [sc("a", 2, 2, 0.5), sc("a", 2, 0, 0.7), sc("b", 1, 1, 0.0)];
        let s = Summary::of(&all);
        assert_eq!(s.speakers.len(), 2);
        assert_eq!(s.speakers[0].1.closed_share, 0.5);
        assert!((s.speakers[0].1.r - 0.6).abs() < 1e-12);
        assert_eq!(s.mean.closed_share, 0.75);
        assert!((s.pooled.closed_share - 0.6).abs() < 1e-12);
        assert_eq!(s.mean.text_used, Some(0.75));
        assert_eq!(s.pooled.boundaries, Some((3.0 / 30.0, 30, 3)));
    }

    #[test]
    fn finding_sentences_reports_bad_directories() {
        let d = std::env::temp_dir().join(format!("mouthsync-bench-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        assert!(find_sentences(&d)
            .unwrap_err()
            .to_string()
            .contains("not a directory"));
        std::fs::create_dir_all(d.join("spk")).unwrap();
        assert!(find_sentences(&d)
            .unwrap_err()
            .to_string()
            .contains("no sentences"));
        std::fs::write(d.join("spk/u1.phn"), "0 1600 h#\n1600 3200 m\n").unwrap();
        std::fs::write(d.join("spk/u1.txt"), "0 3200 Me.\n").unwrap();
        let s = find_sentences(&d).unwrap();
        assert_eq!(s.len(), 1);
        assert_eq!(s[0].text.as_deref(), Some("Me."));
        assert_eq!(s[0].cue_file_name(), "spk_u1.tsv");
        std::fs::write(d.join("spk/u2.phn"), "0 1600 h#\n1600 3200 qq\n").unwrap();
        assert!(find_sentences(&d)
            .unwrap_err()
            .to_string()
            .contains("u2.phn"));
        std::fs::remove_dir_all(&d).unwrap();
    }
}
