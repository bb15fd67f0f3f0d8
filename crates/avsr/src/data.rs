//! The recogniser's utterances (audio, alignment, labels from the corpus and the feature store,
//! through `mouthsync-data`'s readers), uniform segmentation, and the visual parameters (CSV
//! dumps, or the actual ones normalised by the training range).

use crate::error::{AvsrError, Result};
use crate::lexicon::{Lexicon, SIL, SP, STATES_PER_PHONE};
use mouthsync_audio::MfccConfig;
use mouthsync_data::corpus::UtteranceFiles;
use mouthsync_hmm::{SegmentSpec, UtteranceSpec};
use rayon::prelude::*;
use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::sync::Arc;

pub use mouthsync_data::align::{parse_alignment, read_alignment, spoken_words, AlignedWord};
pub use mouthsync_data::ids::read_ids;
pub use mouthsync_data::labels::{parse_labels, phone_sequence, read_labels, StateSpan};
pub use mouthsync_data::visual_csv::parse_visual_csv;

/// `(phone, state)` of every frame, compact.
pub fn frame_states(spans: &[StateSpan]) -> Vec<(u16, u8)> {
    mouthsync_data::labels::frame_states(spans)
        .into_iter()
        .map(|(p, s)| (p as u16, s as u8))
        .collect()
}

/// Uniform segmentation of a word alignment into phone-state spans (a flat start when no
/// forced-alignment labels exist): each entry's frames are split evenly over the states of its
/// first pronunciation (`sil` and `sp` are the phones of that name). An entry too short for
/// its states borrows frames from the next one. Returns spans covering `0..n_frames` exactly.
pub fn uniform_labels(
    entries: &[AlignedWord],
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
        groups.push((phones, e.frames().1));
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
pub fn word_spec(entries: &[AlignedWord], lexicon: &Lexicon) -> Result<UtteranceSpec> {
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
    pub align: Vec<AlignedWord>,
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
    let files = UtteranceFiles::of(corpus, id);
    let audio = mouthsync_audio::load_16k(files.audio_file()?)?;
    let n_frames = mfcc.num_frames(audio.samples.len());
    if n_frames == 0 {
        return Err(AvsrError::EmptyData("audio shorter than one frame".into()));
    }
    let align = read_alignment(&files.align)?;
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
        words: spoken_words(&align),
        states: frame_states(&spans),
        phones: phone_sequence(&spans),
        spans,
        align,
    })
}

pub use mouthsync_data::Normaliser;

/// The actual visual parameters `raw` (as stored, by id) of `ids`, normalised by the
/// per-parameter min and range over `train_ids` ([`Normaliser`]).
pub fn normalise_by_train_range(
    raw: &HashMap<String, Vec<f32>>,
    train_ids: &[String],
    ids: &[String],
) -> Result<HashMap<String, Vec<f32>>> {
    let norm = Normaliser::fit_rows(
        train_ids
            .iter()
            .filter_map(|id| raw.get(id).map(|v| v.as_slice())),
    )
    .ok_or_else(|| AvsrError::EmptyData("no visual frames to normalise".into()))?;
    let mut out = HashMap::with_capacity(ids.len());
    for id in ids {
        let mut v = raw
            .get(id)
            .ok_or_else(|| AvsrError::MissingVisual {
                system: "AV-actual".into(),
                reason: format!("no actual visual parameters for {id}"),
            })?
            .clone();
        if let Some(x) = v.iter().find(|x| !x.is_finite()) {
            return Err(AvsrError::InvalidParameter(format!(
                "non-finite visual parameter {x} in {id}"
            )));
        }
        norm.apply_in_place(&mut v);
        out.insert(id.clone(), v);
    }
    Ok(out)
}

/// Reads `dir/ID.csv` for every id (in parallel).
pub fn read_visual_dumps(dir: &Path, ids: &[String]) -> Result<HashMap<String, Vec<f32>>> {
    ids.par_iter()
        .map(|id| {
            let p = dir.join(format!("{id}.csv"));
            Ok((
                id.clone(),
                mouthsync_data::visual_csv::read_visual_csv(&p)?.into_vec(),
            ))
        })
        .collect()
}
