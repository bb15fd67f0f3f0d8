//! Reading the corpus (GRID layout), the feature store's labels and id lists, and the visual
//! parameters (postcard `AvUtterance` files or CSV dumps), with normalisation.

use crate::error::{AvsrError, Result};
use crate::lexicon::{phone_id, Lexicon, SIL, SP, STATES_PER_PHONE, VISUAL_DIM};
use mouthsync_audio::MfccConfig;
use mouthsync_hmm::{SegmentSpec, UtteranceSpec};
use rayon::prelude::*;
use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// GRID `.align` time unit: 1/25000 s.
pub const ALIGN_UNITS_PER_SECOND: f64 = 25_000.0;
/// Feature frames per second.
pub const FRAME_RATE: f64 = 100.0;

/// One span of a phone-state label file: frames `start..end` in `state` of `phone`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct StateSpan {
    /// First frame.
    pub start: usize,
    /// One past the last frame.
    pub end: usize,
    /// Phone id.
    pub phone: usize,
    /// State `0..3`.
    pub state: usize,
}

/// One entry of a GRID `.align` file.
#[derive(Clone, Debug, PartialEq)]
pub struct AlignEntry {
    /// Start in 1/25000 s.
    pub start: u64,
    /// End in 1/25000 s.
    pub end: u64,
    /// Word (`sil` and `sp` included).
    pub word: String,
}

fn read_text(path: &Path) -> Result<String> {
    std::fs::read_to_string(path).map_err(|e| AvsrError::io(path, e))
}

/// An id list: one id a line, blank lines and `#` comments ignored.
pub fn read_ids(path: &Path) -> Result<Vec<String>> {
    let ids: Vec<String> = read_text(path)?
        .lines()
        .map(|l| l.split('#').next().unwrap_or("").trim())
        .filter(|l| !l.is_empty())
        .map(str::to_string)
        .collect();
    if ids.is_empty() {
        return Err(AvsrError::parse(path, 0, "no ids"));
    }
    Ok(ids)
}

/// Parses a GRID `.align` file (`start end word` a line).
pub fn parse_align(text: &str, origin: &Path) -> Result<Vec<AlignEntry>> {
    let mut out = Vec::new();
    for (i, line) in text.lines().enumerate() {
        let line = line.trim();
        if line.is_empty() {
            continue;
        }
        let f: Vec<&str> = line.split_whitespace().collect();
        if f.len() != 3 {
            return Err(AvsrError::parse(origin, i + 1, "expected `start end word`"));
        }
        let num = |s: &str| {
            s.parse::<u64>()
                .map_err(|_| AvsrError::parse(origin, i + 1, format!("bad time `{s}`")))
        };
        let (start, end) = (num(f[0])?, num(f[1])?);
        if end < start {
            return Err(AvsrError::parse(origin, i + 1, "end before start"));
        }
        out.push(AlignEntry {
            start,
            end,
            word: f[2].to_lowercase(),
        });
    }
    if out.is_empty() {
        return Err(AvsrError::parse(origin, 0, "empty align file"));
    }
    Ok(out)
}

/// Reads a GRID `.align` file.
pub fn read_align(path: &Path) -> Result<Vec<AlignEntry>> {
    parse_align(&read_text(path)?, path)
}

/// The reference words of an alignment: all words except `sil` and `sp`.
pub fn reference_words(entries: &[AlignEntry]) -> Vec<String> {
    entries
        .iter()
        .filter(|e| e.word != "sil" && e.word != "sp")
        .map(|e| e.word.clone())
        .collect()
}

/// Parses a phone-state label file (`start_frame end_frame phone state` a line). Spans must be
/// contiguous from frame 0, non-empty, with states `< 3`.
pub fn parse_labels(text: &str, origin: &Path) -> Result<Vec<StateSpan>> {
    let mut out: Vec<StateSpan> = Vec::new();
    for (i, line) in text.lines().enumerate() {
        let line = line.trim();
        if line.is_empty() {
            continue;
        }
        let f: Vec<&str> = line.split_whitespace().collect();
        if f.len() != 4 {
            return Err(AvsrError::parse(
                origin,
                i + 1,
                "expected `start end phone state`",
            ));
        }
        let num = |s: &str| {
            s.parse::<usize>()
                .map_err(|_| AvsrError::parse(origin, i + 1, format!("bad number `{s}`")))
        };
        let (start, end, state) = (num(f[0])?, num(f[1])?, num(f[3])?);
        let phone = phone_id(f[2]).map_err(|e| AvsrError::parse(origin, i + 1, e.to_string()))?;
        if end <= start {
            return Err(AvsrError::parse(origin, i + 1, "empty span"));
        }
        if state >= STATES_PER_PHONE {
            return Err(AvsrError::parse(
                origin,
                i + 1,
                format!("state {state} >= {STATES_PER_PHONE}"),
            ));
        }
        let expected = out.last().map_or(0, |s| s.end);
        if start != expected {
            return Err(AvsrError::parse(
                origin,
                i + 1,
                format!("span starts at {start}, expected {expected}"),
            ));
        }
        out.push(StateSpan {
            start,
            end,
            phone,
            state,
        });
    }
    if out.is_empty() {
        return Err(AvsrError::parse(origin, 0, "empty label file"));
    }
    Ok(out)
}

/// Reads a phone-state label file.
pub fn read_labels(path: &Path) -> Result<Vec<StateSpan>> {
    parse_labels(&read_text(path)?, path)
}

/// `(phone, state)` of every frame.
pub fn frame_states(spans: &[StateSpan]) -> Vec<(u16, u8)> {
    let mut out = Vec::with_capacity(spans.last().map_or(0, |s| s.end));
    for s in spans {
        for _ in s.start..s.end {
            out.push((s.phone as u16, s.state as u8));
        }
    }
    out
}

/// The phone sequence of a label file: a new phone instance starts where the phone changes or
/// the state does not increase.
pub fn phone_sequence(spans: &[StateSpan]) -> Vec<usize> {
    let mut out = Vec::new();
    let mut prev: Option<&StateSpan> = None;
    for s in spans {
        let new = match prev {
            None => true,
            Some(p) => p.phone != s.phone || s.state <= p.state,
        };
        if new {
            out.push(s.phone);
        }
        prev = Some(s);
    }
    out
}

/// Uniform segmentation of a word alignment into phone-state spans (a flat start when no
/// forced-alignment labels exist): each entry's frames are split evenly over the states of its
/// first pronunciation (`sil` and `sp` are the phones of that name). An entry too short for
/// its states borrows frames from the next one. Returns spans covering `0..n_frames` exactly.
pub fn uniform_labels(
    entries: &[AlignEntry],
    lexicon: &Lexicon,
    n_frames: usize,
) -> Result<Vec<StateSpan>> {
    let mut groups: Vec<(Vec<usize>, usize)> = Vec::with_capacity(entries.len());
    for e in entries {
        let phones: Vec<usize> = match e.word.as_str() {
            "sil" => vec![SIL],
            "sp" => vec![SP],
            w => lexicon.pronunciations(w)?[0].clone(),
        };
        let end = ((e.end as f64 / ALIGN_UNITS_PER_SECOND) * FRAME_RATE).round() as usize;
        groups.push((phones, end));
    }
    let total: usize = groups.iter().map(|g| g.0.len() * STATES_PER_PHONE).sum();
    if total > n_frames {
        return Err(AvsrError::Mismatch {
            what: "frames for a uniform segmentation (at least one per state)".into(),
            expected: total,
            got: n_frames,
        });
    }
    let mut spans = Vec::with_capacity(total);
    let mut t = 0usize;
    let mut remaining = total;
    for (gi, (phones, target)) in groups.iter().enumerate() {
        let n = phones.len() * STATES_PER_PHONE;
        remaining -= n;
        let end = if gi + 1 == groups.len() {
            n_frames
        } else {
            (*target).clamp(t + n, n_frames - remaining)
        };
        let len = end - t;
        for k in 0..n {
            spans.push(StateSpan {
                start: t + len * k / n,
                end: t + len * (k + 1) / n,
                phone: phones[k / STATES_PER_PHONE],
                state: k % STATES_PER_PHONE,
            });
        }
        t = end;
    }
    Ok(spans)
}

/// The training structure of an utterance from its word alignment: one segment per entry,
/// its pronunciations as alternatives (`sil` / `sp` as themselves).
pub fn word_spec(entries: &[AlignEntry], lexicon: &Lexicon) -> Result<UtteranceSpec> {
    let mut segments = Vec::with_capacity(entries.len());
    for e in entries {
        let alternatives = match e.word.as_str() {
            "sil" => vec![vec![SIL]],
            "sp" => vec![vec![SP]],
            w => lexicon.pronunciations(w)?.to_vec(),
        };
        segments.push(SegmentSpec {
            alternatives,
            window: None,
        });
    }
    Ok(UtteranceSpec { segments })
}

/// Everything about one corpus utterance the experiment needs (besides visual parameters).
#[derive(Clone, Debug)]
pub struct Utterance {
    /// Utterance id.
    pub id: String,
    /// Clean 16 kHz samples (full scale 1.0).
    pub samples: Arc<Vec<f32>>,
    /// Number of 100 Hz feature frames.
    pub n_frames: usize,
    /// Word alignment.
    pub align: Vec<AlignEntry>,
    /// Reference words (align words without `sil` / `sp`).
    pub words: Vec<String>,
    /// Phone-state label spans (from the store, or a uniform segmentation).
    pub spans: Vec<StateSpan>,
    /// `(phone, state)` per frame.
    pub states: Vec<(u16, u8)>,
    /// Phone sequence of the labels (the Baum–Welch transcription).
    pub phones: Vec<usize>,
}

/// Where phone-state labels come from.
#[derive(Clone, Debug)]
pub enum LabelSource {
    /// `DIR/ID.lab` files (the feature store's `labels/`).
    Dir(PathBuf),
    /// Uniform segmentation of the word alignment with this lexicon (flat start).
    Uniform(Lexicon),
}

/// Loads utterances `ids` from a corpus in the GRID layout (`audio/ID.flac`, `align/ID.align`)
/// in parallel. The label frame count must equal the MFCC frame count of the audio.
pub fn load_utterances(
    corpus: &Path,
    ids: &[String],
    labels: &LabelSource,
) -> Result<Vec<Utterance>> {
    let mfcc = MfccConfig::default();
    ids.par_iter()
        .map(|id| load_utterance(corpus, id, labels, &mfcc).map_err(|e| e.in_utterance(id)))
        .collect()
}

fn load_utterance(
    corpus: &Path,
    id: &str,
    labels: &LabelSource,
    mfcc: &MfccConfig,
) -> Result<Utterance> {
    let audio = mouthsync_audio::load_16k(&corpus.join("audio").join(format!("{id}.flac")))?;
    let n_frames = mfcc.num_frames(audio.samples.len());
    if n_frames == 0 {
        return Err(AvsrError::EmptyData("audio shorter than one frame".into()));
    }
    let align = read_align(&corpus.join("align").join(format!("{id}.align")))?;
    let spans = match labels {
        LabelSource::Dir(d) => read_labels(&d.join(format!("{id}.lab")))?,
        LabelSource::Uniform(lex) => uniform_labels(&align, lex, n_frames)?,
    };
    let label_frames = spans.last().map_or(0, |s| s.end);
    if label_frames != n_frames {
        return Err(AvsrError::Mismatch {
            what: "label frames vs MFCC frames".into(),
            expected: n_frames,
            got: label_frames,
        });
    }
    Ok(Utterance {
        id: id.to_string(),
        samples: Arc::new(audio.samples),
        n_frames,
        words: reference_words(&align),
        states: frame_states(&spans),
        phones: phone_sequence(&spans),
        spans,
        align,
    })
}

/// Per-parameter `min` and `range` (`max − min`, or 1 where constant) of visual vectors.
#[derive(Clone, Debug, PartialEq)]
pub struct VisualNorm {
    /// Minimum per parameter.
    pub min: Vec<f32>,
    /// Range per parameter.
    pub range: Vec<f32>,
}

impl VisualNorm {
    /// From row-major `VISUAL_DIM`-wide matrices.
    pub fn fit<'a>(mats: impl IntoIterator<Item = &'a [f32]>) -> Result<Self> {
        let mut lo = vec![f32::INFINITY; VISUAL_DIM];
        let mut hi = vec![f32::NEG_INFINITY; VISUAL_DIM];
        let mut rows = 0usize;
        for m in mats {
            for row in m.chunks_exact(VISUAL_DIM) {
                rows += 1;
                for ((l, h), &v) in lo.iter_mut().zip(hi.iter_mut()).zip(row) {
                    *l = l.min(v);
                    *h = h.max(v);
                }
            }
        }
        if rows == 0 {
            return Err(AvsrError::EmptyData("no visual frames to normalise".into()));
        }
        let range = lo
            .iter()
            .zip(&hi)
            .map(|(l, h)| if h > l { h - l } else { 1.0 })
            .collect();
        Ok(Self { min: lo, range })
    }

    /// `(v − min) / range` in place.
    pub fn apply(&self, m: &mut [f32]) {
        for row in m.chunks_exact_mut(VISUAL_DIM) {
            for ((v, &l), &r) in row.iter_mut().zip(&self.min).zip(&self.range) {
                *v = (*v - l) / r;
            }
        }
    }
}

/// One utterance of the project's postcard training/inversion data: field for field the
/// layout of `mouthsync_models::data::AvUtterance` (postcard is positional), decoded here so
/// that this crate does not depend on the models crate.
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct AvUtterance {
    /// Utterance id.
    pub id: String,
    /// Frames at 100 Hz.
    pub n_frames: usize,
    /// Row-major `n_frames × 39` clean MFCC_0_D_A.
    pub audio: Vec<f32>,
    /// Row-major `n_frames × 90` actual eigenlip parameters.
    pub visual: Vec<f32>,
    /// `(phone id, state)` per frame.
    pub states: Vec<(u16, u8)>,
}

/// Reads a postcard `Vec<AvUtterance>` file.
pub fn read_avdata(path: &Path) -> Result<Vec<AvUtterance>> {
    let bytes = std::fs::read(path).map_err(|e| AvsrError::io(path, e))?;
    postcard::from_bytes(&bytes).map_err(|e| AvsrError::Decode {
        path: path.to_path_buf(),
        msg: e.to_string(),
    })
}

/// The actual visual parameters of `train.bin` and `dev.bin` in `dir`, normalised with the
/// per-parameter min and range over `train.bin`, by id.
pub fn actual_visual_from_avdata(dir: &Path) -> Result<HashMap<String, Vec<f32>>> {
    let train = read_avdata(&dir.join("train.bin"))?;
    let dev = read_avdata(&dir.join("dev.bin"))?;
    for u in train.iter().chain(&dev) {
        if u.visual.len() != u.n_frames * VISUAL_DIM {
            return Err(AvsrError::Mismatch {
                what: format!("visual values of {} in avdata", u.id),
                expected: u.n_frames * VISUAL_DIM,
                got: u.visual.len(),
            });
        }
        if u.visual.iter().any(|v| !v.is_finite()) {
            return Err(AvsrError::InvalidParameter(format!(
                "non-finite visual parameter in {}",
                u.id
            )));
        }
    }
    let norm = VisualNorm::fit(train.iter().map(|u| u.visual.as_slice()))?;
    let mut out = HashMap::with_capacity(train.len() + dev.len());
    for u in train.into_iter().chain(dev) {
        let mut v = u.visual;
        norm.apply(&mut v);
        out.insert(u.id, v);
    }
    Ok(out)
}

/// Parses a visual CSV dump: one row per frame, `VISUAL_DIM` comma-separated finite numbers;
/// an optional first header line (not numeric) is skipped.
pub fn parse_visual_csv(text: &str, origin: &Path) -> Result<Vec<f32>> {
    let mut out = Vec::new();
    for (i, line) in text.lines().enumerate() {
        let line = line.trim();
        if line.is_empty() {
            continue;
        }
        let fields: Vec<&str> = line.split(',').map(str::trim).collect();
        if i == 0 && fields[0].parse::<f32>().is_err() {
            continue; // header
        }
        if fields.len() != VISUAL_DIM {
            return Err(AvsrError::parse(
                origin,
                i + 1,
                format!("{} columns, expected {VISUAL_DIM}", fields.len()),
            ));
        }
        for f in fields {
            let v: f32 = f
                .parse()
                .map_err(|_| AvsrError::parse(origin, i + 1, format!("bad number `{f}`")))?;
            if !v.is_finite() {
                return Err(AvsrError::parse(origin, i + 1, "non-finite value"));
            }
            out.push(v);
        }
    }
    if out.is_empty() {
        return Err(AvsrError::parse(origin, 0, "no rows"));
    }
    Ok(out)
}

/// Reads `dir/ID.csv` for every id (in parallel).
pub fn read_visual_dumps(dir: &Path, ids: &[String]) -> Result<HashMap<String, Vec<f32>>> {
    ids.par_iter()
        .map(|id| {
            let p = dir.join(format!("{id}.csv"));
            let text = read_text(&p)?;
            Ok((id.clone(), parse_visual_csv(&text, &p)?))
        })
        .collect()
}
