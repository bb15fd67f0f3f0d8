//! The AVSR experiment of Section IV-C / Table II: matched-condition training and testing under
//! babble noise, audio-only versus multi-stream audio-visual recognisers whose visual stream is
//! estimated (AVPM, AVTM, AVAM, or any other system) or the actual visual parameters.
//!
//! ## Protocol
//!
//! * **Splits.** The store's `train.txt` is split into a *fit* set (training) and a small
//!   *development* set of `dev_size` utterances, evenly spaced over the sorted ids (never
//!   trained on), used only to choose the stream exponent. The store's `dev.txt` (held out of
//!   all training) is the **test** set.
//! * **Noise.** For every SNR, every utterance gets babble from [`crate::noise::BabblePool`]
//!   (a pool of the training utterances, never the utterance itself) at that SNR over the
//!   whole file; `f64::INFINITY` means clean audio. Noisy MFCC_0_D_A features are computed
//!   once per SNR and shared by all systems.
//! * **Models.** Per SNR, the audio stream is trained on the noisy fit set (labels → 1..5
//!   Gaussians → embedded Baum–Welch, see [`crate::model`]); per system the visual stream is
//!   trained once when its parameters do not depend on the SNR (read from dumps, or estimated
//!   from the clean audio as in the paper), and again at every SNR when a [`VisualEstimator`]
//!   hears the same noisy audio as the audio stream ([`EstimateFrom::NoisyAudio`]: what a
//!   deployed recogniser faces). AO uses the audio stream alone (`δv = 0`).
//! * **Estimates of the training utterances.** An estimator gets each utterance's id, so it can
//!   use a model that was not trained on it (cross-fitting): the visual streams are then trained
//!   on estimates of the same quality as the ones they are tested on.
//! * **Stream exponent.** For each SNR and system, `δv` is chosen from `delta_v_grid` by the
//!   development-set WER; among equally good values the middle one (in grid order, lower
//!   middle for an even count) is taken, so a flat optimum does not collapse to an edge.
//! * **Scoring.** HResults alignment ([`crate::score`]) of the decoded word strings against the
//!   align files' words without `sil` / `sp`, counts summed over the test set.

use crate::data::{
    load_utterances, normalise_by_train_range, read_ids, read_visual_dumps, LabelSource, Utterance,
};
use crate::decoder::WordDecoder;
use crate::error::{AvsrError, Result};
use crate::lexicon::{grid_words, Lexicon, SIL, SP, VISUAL_DIM};
use crate::model::{
    refine_embedded, train_from_labels, EmbeddedConfig, EmissionTable, LabelledFeatures, Stream,
    StreamEmissions, StreamTrainConfig,
};
use crate::noise::BabblePool;
use crate::score::{align, ScoreCounts};
use mouthsync_audio::{MfccConfig, MfccExtractor};
use mouthsync_data::AUDIO_DIM;
use mouthsync_hmm::UtteranceSpec;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::collections::HashMap;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::time::Instant;

/// A recogniser's visual stream, by name: `actual` is the real video's parameters; any other
/// name is a system whose estimates are in the dumps directory under that name or come from a
/// [`VisualEstimator`] given that name.
#[derive(Clone, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub struct VisualSystem(String);

impl VisualSystem {
    /// The real video's eigenlip parameters.
    pub fn actual() -> Self {
        VisualSystem("actual".into())
    }

    /// The paper's four: AVPM, AVTM, AVAM and the actual parameters, in table order.
    pub fn paper() -> Vec<Self> {
        ["avpm", "avtm", "avam", "actual"]
            .into_iter()
            .map(|n| VisualSystem(n.into()))
            .collect()
    }

    /// Whether this is the real video's stream.
    pub fn is_actual(&self) -> bool {
        self.0 == "actual"
    }

    /// Directory name under the dumps directory (`avpm`, `avpm-net`, `actual`, …).
    pub fn dump_name(&self) -> &str {
        &self.0
    }

    /// Row label: `AV-actual`, otherwise `AV-` and the name in capitals (`AV-AVPM-NET`).
    pub fn row_label(&self) -> String {
        if self.is_actual() {
            "AV-actual".into()
        } else {
            format!("AV-{}", self.0.to_ascii_uppercase())
        }
    }

    /// A name of ASCII letters, digits, `-`, `_` and `.` (it names a directory), lower-cased.
    pub fn parse(s: &str) -> Result<Self> {
        let s = s.trim();
        if s.is_empty()
            || s.starts_with('.')
            || !s
                .chars()
                .all(|c| c.is_ascii_alphanumeric() || matches!(c, '-' | '_' | '.'))
        {
            return Err(AvsrError::InvalidParameter(format!(
                "visual system `{s}`: expected a name of letters, digits, `-`, `_` and `.`"
            )));
        }
        Ok(VisualSystem(s.to_ascii_lowercase()))
    }
}

/// Visual parameters estimated from the audio itself, for visual streams that see what a
/// deployed recogniser would: the estimator is called with the very samples the audio stream
/// hears (noisy at every SNR under [`EstimateFrom::NoisyAudio`]).
pub trait VisualEstimator: Send + Sync {
    /// Normalised visual parameters of utterance `id` (`n_frames × 90`, row-major, the units
    /// of the dumps) from its 16 kHz samples. The id lets the estimator pick a model that was
    /// not trained on the utterance.
    fn estimate(
        &self,
        id: &str,
        samples16k: &[f32],
        n_frames: usize,
    ) -> std::result::Result<Vec<f32>, String>;
}

impl std::fmt::Debug for dyn VisualEstimator {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("VisualEstimator")
    }
}

/// Which audio the [`VisualEstimator`]s hear.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum EstimateFrom {
    /// The clean recording, whatever the SNR (the paper's protocol): one visual stream per
    /// system for every SNR.
    CleanAudio,
    /// The same noisy audio as the audio stream: estimates and visual stream again at every
    /// SNR.
    NoisyAudio,
}

/// Where the pronouncing dictionary comes from.
#[derive(Clone, Debug)]
pub enum LexiconSource {
    /// A CMUdict-format file.
    File(PathBuf),
    /// CMUdict-format text (e.g. a dictionary bundled in a binary).
    Text(&'static str),
}

/// The default `δv` grid: 0 … 0.9 in steps of 0.1, refined below 0.2 (steps of 0.025 up to
/// 0.1, then 0.15). The 90-dimensional visual log-likelihoods spread much more between states
/// than the 39-dimensional audio ones, so the useful exponents are small.
pub const DEFAULT_DELTA_V_GRID: [f64; 14] = [
    0.0, 0.025, 0.05, 0.075, 0.1, 0.15, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9,
];

/// Configuration of [`run_table`].
#[derive(Clone, Debug)]
pub struct AvsrConfig {
    /// Corpus in the GRID layout (`audio/ID.flac`, `align/ID.align`).
    pub corpus_dir: PathBuf,
    /// Feature store with `labels/ID.lab`, `train.txt`, `dev.txt`.
    pub store_dir: PathBuf,
    /// Directory with `{avpm,avtm,avam,actual}/ID.csv` visual dumps (normalised units).
    pub dumps_dir: Option<PathBuf>,
    /// The actual visual parameters already in the units of the estimates (e.g. through the
    /// models' visual mean and normaliser), by id: `actual` as they are, before the dumps.
    pub actual_visual: Option<Arc<HashMap<String, Vec<f32>>>>,
    /// The actual visual parameters as stored (not normalised), by id (e.g. loaded from the
    /// feature store), for `actual` when the dumps have no `actual/`; normalised here by the
    /// per-parameter min and range over the store's training ids.
    pub actual_visual_raw: Option<Arc<HashMap<String, Vec<f32>>>>,
    /// Pronouncing dictionary.
    pub lexicon: LexiconSource,
    /// Test SNRs in dB (`f64::INFINITY`: clean).
    pub snrs_db: Vec<f64>,
    /// AV systems whose visual parameters are read (dumps, actual); AO is always built.
    pub systems: Vec<VisualSystem>,
    /// AV systems whose visual parameters are estimated here from the audio, rows before
    /// [`Self::systems`]'.
    pub estimators: Vec<(VisualSystem, Arc<dyn VisualEstimator>)>,
    /// The audio the estimators hear.
    pub estimate_from: EstimateFrom,
    /// Fail if a requested system's visual parameters are missing (otherwise it is skipped and
    /// noted).
    pub require_all_systems: bool,
    /// Development utterances held out of the training ids for choosing `δv`.
    pub dev_size: usize,
    /// Candidate visual stream exponents `δv` (each in `[0, 1]`; 1 = visual only).
    pub delta_v_grid: Vec<f64>,
    /// Utterances summed into each babble.
    pub babble_sources: usize,
    /// Seed of the babble choice.
    pub seed: u64,
    /// Label-based stream training.
    pub stream: StreamTrainConfig,
    /// Embedded re-estimation of the audio stream.
    pub embedded: EmbeddedConfig,
    /// Viterbi beam of the decoder in nats (`None`: exact).
    pub decode_beam: Option<f64>,
    /// Use at most this many fit (training) utterances, evenly spaced (quick runs).
    pub max_train: Option<usize>,
    /// Use at most this many test utterances, evenly spaced (quick runs).
    pub max_test: Option<usize>,
}

impl AvsrConfig {
    /// The paper's protocol on a corpus and store: SNRs 30, 28, 25, 23, 20, 15, 10 dB, all four
    /// visual systems (missing ones skipped), 60 development utterances, `δv` from
    /// [`DEFAULT_DELTA_V_GRID`], 32-talker babble, 5 Gaussians per stream and state, 3 Baum–Welch iterations.
    pub fn new(
        corpus_dir: impl Into<PathBuf>,
        store_dir: impl Into<PathBuf>,
        lexicon: LexiconSource,
    ) -> Self {
        Self {
            corpus_dir: corpus_dir.into(),
            store_dir: store_dir.into(),
            dumps_dir: None,
            actual_visual: None,
            actual_visual_raw: None,
            lexicon,
            snrs_db: vec![30.0, 28.0, 25.0, 23.0, 20.0, 15.0, 10.0],
            systems: VisualSystem::paper(),
            estimators: Vec::new(),
            estimate_from: EstimateFrom::CleanAudio,
            require_all_systems: false,
            dev_size: 60,
            delta_v_grid: DEFAULT_DELTA_V_GRID.to_vec(),
            babble_sources: 32,
            seed: 0x6772_6964_6261_6262,
            stream: StreamTrainConfig::default(),
            embedded: EmbeddedConfig::default(),
            decode_beam: None,
            max_train: None,
            max_test: None,
        }
    }

    fn validate(&self) -> Result<()> {
        if self.snrs_db.is_empty() {
            return Err(AvsrError::InvalidParameter("no SNR given".into()));
        }
        if let Some(s) = self
            .snrs_db
            .iter()
            .find(|s| s.is_nan() || **s == f64::NEG_INFINITY)
        {
            return Err(AvsrError::InvalidParameter(format!("SNR {s} dB")));
        }
        let mut names: Vec<&VisualSystem> = self
            .estimators
            .iter()
            .map(|(n, _)| n)
            .chain(&self.systems)
            .collect();
        names.sort_by(|a, b| a.dump_name().cmp(b.dump_name()));
        if let Some(w) = names.windows(2).find(|w| w[0] == w[1]) {
            return Err(AvsrError::InvalidParameter(format!(
                "visual system {} given twice",
                w[0].dump_name()
            )));
        }
        if let Some((n, _)) = self.estimators.iter().find(|(n, _)| n.is_actual()) {
            return Err(AvsrError::InvalidParameter(format!(
                "{} is the real video's stream, not an estimate",
                n.row_label()
            )));
        }
        if self.delta_v_grid.is_empty() {
            return Err(AvsrError::InvalidParameter("empty δv grid".into()));
        }
        if let Some(d) = self.delta_v_grid.iter().find(|d| !(0.0..=1.0).contains(*d)) {
            return Err(AvsrError::InvalidParameter(format!("δv {d} not in [0, 1]")));
        }
        if self.dev_size == 0 {
            return Err(AvsrError::InvalidParameter(
                "the development set needs at least one utterance".into(),
            ));
        }
        if self.max_train == Some(0) || self.max_test == Some(0) {
            return Err(AvsrError::InvalidParameter(
                "max_train / max_test must be at least 1".into(),
            ));
        }
        Ok(())
    }
}

/// `n` items evenly spaced over `items` (all if `n >= len`), order kept.
pub fn evenly_spaced<T: Clone>(items: &[T], n: usize) -> Vec<T> {
    if n >= items.len() {
        return items.to_vec();
    }
    (0..n)
        .map(|k| items[((2 * k + 1) * items.len()) / (2 * n)].clone())
        .collect()
}

/// Splits training ids into (fit, development): `dev_size` evenly spaced ids go to development.
pub fn split_development(ids: &[String], dev_size: usize) -> Result<(Vec<String>, Vec<String>)> {
    if dev_size == 0 || dev_size >= ids.len() {
        return Err(AvsrError::InvalidParameter(format!(
            "development set of {dev_size} out of {} training utterances",
            ids.len()
        )));
    }
    let dev = evenly_spaced(ids, dev_size);
    let fit = ids.iter().filter(|i| !dev.contains(i)).cloned().collect();
    Ok((fit, dev))
}

/// One table cell: test-set result of a system at an SNR.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Cell {
    /// Test WER in percent.
    pub wer: f64,
    /// Test counts (HResults).
    pub counts: ScoreCounts,
    /// Visual stream exponent used (0 for AO).
    pub delta_v: f64,
    /// Development-set WER at that exponent.
    pub dev_wer: f64,
    /// Development WER for every grid value (empty for AO).
    pub dev_curve: Vec<(f64, f64)>,
    /// Per test utterance (in test order): errors `S + D + I` and reference words `N`, for
    /// paired comparisons between rows.
    #[serde(default)]
    pub test_utterances: Vec<(usize, usize)>,
}

/// One system's results over all SNRs.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Row {
    /// `AO`, `AV-AVPM`, `AV-AVTM`, `AV-AVAM`, `AV-actual`.
    pub system: String,
    /// One cell per SNR (same order as [`Table::snrs_db`]).
    pub cells: Vec<Cell>,
}

/// The result of [`run_table`].
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Table {
    /// Column SNRs in dB (`inf` = clean).
    pub snrs_db: Vec<f64>,
    /// Rows: AO first, then the AV systems that could be built.
    pub rows: Vec<Row>,
    /// Training (fit) utterances.
    pub n_train: usize,
    /// Development utterances (for `δv`).
    pub n_dev: usize,
    /// Test utterances.
    pub n_test: usize,
    /// Remarks: sources of the visual streams, skipped systems, training figures, timings.
    pub notes: Vec<String>,
    /// Wall-clock seconds of the whole run.
    pub seconds: f64,
}

fn snr_label(s: f64) -> String {
    if s.is_infinite() {
        "clean".to_string()
    } else if s.fract() == 0.0 {
        format!("{s:.0} dB")
    } else {
        format!("{s} dB")
    }
}

impl Table {
    /// Test WER of `system` (row label) at `snr_db`.
    pub fn wer(&self, system: &str, snr_db: f64) -> Option<f64> {
        let c = self.snrs_db.iter().position(|&s| s == snr_db)?;
        let r = self.rows.iter().find(|r| r.system == system)?;
        r.cells.get(c).map(|c| c.wer)
    }

    /// Markdown: the WER table (as Table II), the chosen `δv`, and the HResults counts.
    pub fn to_markdown(&self) -> String {
        let mut s = String::new();
        let header = |s: &mut String, first: &str| {
            let _ = write!(s, "| {first} |");
            for &snr in &self.snrs_db {
                let _ = write!(s, " {} |", snr_label(snr));
            }
            s.push('\n');
            s.push_str("|---|");
            for _ in &self.snrs_db {
                s.push_str("---:|");
            }
            s.push('\n');
        };
        let _ = writeln!(
            s,
            "Word error rate (%) on {} test utterances, matched training ({} utterances) and \
             testing under babble noise; δv chosen on {} development utterances.\n",
            self.n_test, self.n_train, self.n_dev
        );
        header(&mut s, "System");
        for r in &self.rows {
            let _ = write!(s, "| {} |", r.system);
            for c in &r.cells {
                let _ = write!(s, " {:.1} |", c.wer);
            }
            s.push('\n');
        }
        s.push_str("\nVisual stream exponent δv (development WER %):\n\n");
        header(&mut s, "System");
        for r in self.rows.iter().filter(|r| r.system != "AO") {
            let _ = write!(s, "| {} |", r.system);
            for c in &r.cells {
                let _ = write!(s, " {} ({:.1}) |", c.delta_v, c.dev_wer);
            }
            s.push('\n');
        }
        s.push_str("\nHResults counts on the test set (H/D/S/I, N):\n\n");
        header(&mut s, "System");
        for r in &self.rows {
            let _ = write!(s, "| {} |", r.system);
            for c in &r.cells {
                let k = &c.counts;
                let _ = write!(s, " {}/{}/{}/{}, {} |", k.hits, k.dels, k.subs, k.ins, k.n);
            }
            s.push('\n');
        }
        if !self.notes.is_empty() {
            s.push_str("\nNotes:\n\n");
            for n in &self.notes {
                let _ = writeln!(s, "- {n}");
            }
        }
        let _ = writeln!(s, "\nRun time: {:.0} s", self.seconds);
        s
    }
}

/// The estimators of a run with the system each is named by.
pub type Estimators = [(VisualSystem, Arc<dyn VisualEstimator>)];

/// What a set of utterances sounds like to the recogniser at one SNR.
pub struct Heard {
    /// MFCC_0_D_A of each utterance.
    pub features: Vec<Vec<f32>>,
    /// Per estimator (outer index), the visual parameters of each utterance.
    pub visual: Vec<Vec<Vec<f32>>>,
}

/// What each utterance sounds like at `snr_db` (clean when infinite), heard by the audio
/// front end and by every estimator. The babble is made once per utterance, so the audio
/// stream and the estimators hear the same samples.
pub fn hear(
    utts: &[&Utterance],
    pool: &BabblePool,
    snr_db: f64,
    extractor: &MfccExtractor,
    estimators: &Estimators,
) -> Result<Heard> {
    let per_utt: Vec<(Vec<f32>, Vec<Vec<f32>>)> = utts
        .par_iter()
        .map(|u| {
            let one = || -> Result<(Vec<f32>, Vec<Vec<f32>>)> {
                let noisy;
                let x: &[f32] = if snr_db.is_infinite() {
                    &u.samples
                } else {
                    noisy = pool.corrupt(&u.id, &u.samples, snr_db)?;
                    &noisy
                };
                let f = extractor.mfcc_0_d_a(x)?;
                if f.n_frames() != u.n_frames {
                    return Err(AvsrError::Mismatch {
                        what: "MFCC frames of the noisy audio".into(),
                        expected: u.n_frames,
                        got: f.n_frames(),
                    });
                }
                let visual = estimators
                    .iter()
                    .map(|(sys, e)| {
                        let v = e.estimate(&u.id, x, u.n_frames).map_err(|reason| {
                            AvsrError::Estimation {
                                system: sys.row_label(),
                                reason,
                            }
                        })?;
                        check_visual(sys, u, &v)?;
                        Ok(v)
                    })
                    .collect::<Result<_>>()?;
                Ok((f.data, visual))
            };
            one().map_err(|e| e.in_utterance(&u.id))
        })
        .collect::<Result<_>>()?;
    let mut visual: Vec<Vec<Vec<f32>>> = vec![Vec::with_capacity(utts.len()); estimators.len()];
    let mut features = Vec::with_capacity(utts.len());
    for (f, vs) in per_utt {
        features.push(f);
        for (k, v) in vs.into_iter().enumerate() {
            visual[k].push(v);
        }
    }
    Ok(Heard { features, visual })
}

fn check_visual(sys: &VisualSystem, u: &Utterance, v: &[f32]) -> Result<()> {
    if v.len() != u.n_frames * VISUAL_DIM {
        return Err(AvsrError::Mismatch {
            what: format!("{} visual values of {}", sys.row_label(), u.id),
            expected: u.n_frames * VISUAL_DIM,
            got: v.len(),
        });
    }
    if let Some(x) = v.iter().find(|x| !x.is_finite()) {
        return Err(AvsrError::Estimation {
            system: sys.row_label(),
            reason: format!("non-finite visual parameter {x} in {}", u.id),
        });
    }
    Ok(())
}

/// Each utterance's features beside its frames' labels.
fn labelled<'a, F: AsRef<[f32]>>(
    utts: &[&'a Utterance],
    features: &'a [F],
) -> Vec<LabelledFeatures<'a>> {
    utts.iter()
        .zip(features)
        .map(|(&u, f)| LabelledFeatures {
            features: f.as_ref(),
            states: &u.states,
        })
        .collect()
}

/// Trains a visual stream on the fit utterances' parameters (from their labels) and caches its
/// emissions on the evaluation (development and test) utterances.
fn visual_stream_tables(
    sys: &VisualSystem,
    fit: &[&Utterance],
    fit_visual: &[&[f32]],
    eval: &[&Utterance],
    eval_visual: &[&[f32]],
    cfg: &StreamTrainConfig,
) -> Result<Vec<EmissionTable>> {
    for (u, v) in fit
        .iter()
        .zip(fit_visual)
        .chain(eval.iter().zip(eval_visual))
    {
        check_visual(sys, u, v)?;
    }
    let stream = train_from_labels(&labelled(fit, fit_visual), VISUAL_DIM, cfg)?;
    eval_visual
        .par_iter()
        .map(|v| EmissionTable::compute(&stream.hmms, v))
        .collect()
}

/// The GRID lexicon from CMUdict: the grammar's words, `a` read as the letter name (`EY`), and
/// for every other word the pronunciations the training labels use (all of them for words the
/// labels never show).
pub fn grid_lexicon(cmudict: &Lexicon, training: &[&Utterance]) -> Result<Lexicon> {
    let base = cmudict.restrict(grid_words())?;
    let ey = crate::lexicon::phone_id("EY")?;
    let mut entries: Vec<(String, Vec<Vec<usize>>)> = Vec::new();
    for w in grid_words() {
        let prons = base.pronunciations(w)?.to_vec();
        let prons = if w == "a" && prons.contains(&vec![ey]) {
            vec![vec![ey]]
        } else {
            prons
        };
        entries.push((w.to_string(), prons));
    }
    let lex = Lexicon::from_entries(entries)?;
    let obs: Vec<(Vec<String>, Vec<usize>)> = training
        .iter()
        .map(|u| {
            (
                u.words.clone(),
                u.phones
                    .iter()
                    .copied()
                    .filter(|&p| p != SIL && p != SP)
                    .collect(),
            )
        })
        .collect();
    Ok(lex.select_observed(&obs).0)
}

/// Trains the audio stream on `features` (noisy MFCCs of `utts`): labels, then embedded
/// Baum–Welch on the label phone sequences.
pub fn train_audio_stream(
    utts: &[&Utterance],
    features: &[Vec<f32>],
    stream_cfg: &StreamTrainConfig,
    embedded: &EmbeddedConfig,
) -> Result<(Stream, crate::model::EmbeddedReport)> {
    let mut stream = train_from_labels(&labelled(utts, features), AUDIO_DIM, stream_cfg)?;
    let specs: Vec<UtteranceSpec> = utts
        .iter()
        .map(|u| UtteranceSpec::from_phones(&u.phones))
        .collect();
    let feats: Vec<&[f32]> = features.iter().map(|f| f.as_slice()).collect();
    let rep = refine_embedded(&mut stream, &feats, &specs, embedded)?;
    Ok((stream, rep))
}

/// Decodes utterances `utts` with the cached emission tables (audio, and visual with exponent
/// `delta_v` if given and `delta_v > 0`) and returns the summed HResults counts.
pub fn score_set(
    decoder: &WordDecoder,
    utts: &[&Utterance],
    audio: &[EmissionTable],
    visual: Option<&[EmissionTable]>,
    delta_v: f64,
) -> Result<ScoreCounts> {
    Ok(ScoreCounts::sum(&score_each(
        decoder, utts, audio, visual, delta_v,
    )?))
}

/// [`score_set`] utterance by utterance.
pub fn score_each(
    decoder: &WordDecoder,
    utts: &[&Utterance],
    audio: &[EmissionTable],
    visual: Option<&[EmissionTable]>,
    delta_v: f64,
) -> Result<Vec<ScoreCounts>> {
    if audio.len() != utts.len() || visual.is_some_and(|v| v.len() != utts.len()) {
        return Err(AvsrError::Mismatch {
            what: "emission tables for the utterances".into(),
            expected: utts.len(),
            got: audio.len(),
        });
    }
    (0..utts.len())
        .into_par_iter()
        .map(|i| {
            let d = match visual {
                Some(v) if delta_v > 0.0 => {
                    decoder.decode(&StreamEmissions::new(&audio[i], &v[i], delta_v)?)
                }
                _ => decoder.decode(&StreamEmissions::audio_only(&audio[i])),
            }
            .map_err(|e| e.in_utterance(&utts[i].id))?;
            Ok(align(&utts[i].words, &d.words))
        })
        .collect()
}

fn per_utterance(counts: &[ScoreCounts]) -> Vec<(usize, usize)> {
    counts.iter().map(|c| (c.errors(), c.n)).collect()
}

/// Picks `δv` from a development curve: minimum WER, middle of ties.
pub fn choose_delta(curve: &[(f64, ScoreCounts)]) -> Option<(f64, f64)> {
    let best = curve.iter().map(|(_, c)| c.errors()).min()?;
    let tied: Vec<&(f64, ScoreCounts)> = curve.iter().filter(|(_, c)| c.errors() == best).collect();
    let (d, c) = tied[(tied.len() - 1) / 2];
    Some((*d, c.wer().unwrap_or(0.0)))
}

fn load_visual(
    cfg: &AvsrConfig,
    system: &VisualSystem,
    ids: &[String],
    train_ids: &[String],
) -> std::result::Result<(HashMap<String, Vec<f32>>, String), String> {
    if let Some(v) = cfg.actual_visual.as_ref().filter(|_| system.is_actual()) {
        let mut out = HashMap::with_capacity(ids.len());
        for id in ids {
            let x = v
                .get(id)
                .ok_or_else(|| format!("no actual visual parameters for {id}"))?;
            out.insert(id.clone(), x.clone());
        }
        return Ok((
            out,
            "the caller's actual parameters, in the estimates' units".into(),
        ));
    }
    if let Some(d) = &cfg.dumps_dir {
        let dir = d.join(system.dump_name());
        if dir.is_dir() {
            return read_visual_dumps(&dir, ids)
                .map(|m| (m, format!("{}", dir.display())))
                .map_err(|e| e.to_string());
        }
    }
    if system.is_actual() {
        if let Some(raw) = &cfg.actual_visual_raw {
            return normalise_by_train_range(raw, train_ids, ids)
                .map(|m| {
                    (
                        m,
                        "the caller's actual parameters, normalised by the train range".into(),
                    )
                })
                .map_err(|e| e.to_string());
        }
    }
    let dumps = cfg.dumps_dir.as_ref().map_or_else(
        || "no dumps directory given".to_string(),
        |d| format!("{} does not exist", d.join(system.dump_name()).display()),
    );
    Err(if system.is_actual() {
        format!("{dumps} and no actual parameters given")
    } else {
        dumps
    })
}

/// Runs the whole experiment (see the module docs); `progress` receives one line per step.
pub fn run_table(cfg: &AvsrConfig, progress: &dyn Fn(&str)) -> Result<Table> {
    cfg.validate()?;
    let t0 = Instant::now();
    let store = &cfg.store_dir;
    let train_ids = read_ids(&store.join("train.txt"))?;
    let test_ids = read_ids(&store.join("dev.txt"))?;
    if let Some(x) = test_ids.iter().find(|t| train_ids.contains(t)) {
        return Err(AvsrError::InvalidParameter(format!(
            "test utterance {x} is also a training utterance"
        )));
    }
    let (fit_ids, dev_ids) = split_development(&train_ids, cfg.dev_size)?;
    let fit_ids = match cfg.max_train {
        Some(n) => evenly_spaced(&fit_ids, n),
        None => fit_ids,
    };
    let test_ids = match cfg.max_test {
        Some(n) => evenly_spaced(&test_ids, n),
        None => test_ids,
    };
    let labels = LabelSource::Dir(store.join("labels"));
    progress(&format!(
        "loading {} training, {} development, {} test utterances",
        fit_ids.len(),
        dev_ids.len(),
        test_ids.len()
    ));
    let fit = load_utterances(&cfg.corpus_dir, &fit_ids, &labels)?;
    let dev = load_utterances(&cfg.corpus_dir, &dev_ids, &labels)?;
    let test = load_utterances(&cfg.corpus_dir, &test_ids, &labels)?;
    let fit_r: Vec<&Utterance> = fit.iter().collect();
    let dev_r: Vec<&Utterance> = dev.iter().collect();
    let test_r: Vec<&Utterance> = test.iter().collect();
    let eval_r: Vec<&Utterance> = dev.iter().chain(&test).collect();
    let n_dev = dev.len();

    let cmudict = match &cfg.lexicon {
        LexiconSource::File(p) => Lexicon::load(p)?,
        LexiconSource::Text(t) => Lexicon::parse(t, Path::new("<lexicon text>"))?,
    };
    let lex = grid_lexicon(&cmudict, &fit_r)?;
    let mut notes = Vec::new();

    // Babble pool: the training utterances (fit + development).
    let pool_utts: Vec<&Utterance> = fit.iter().chain(&dev).collect();
    let pool = BabblePool::new(
        pool_utts.iter().map(|u| u.id.clone()).collect(),
        pool_utts.iter().map(|u| Arc::clone(&u.samples)).collect(),
        cfg.babble_sources,
        cfg.seed,
    )?;
    let extractor = MfccExtractor::new(MfccConfig::default())?;
    let noisy_estimates = cfg.estimate_from == EstimateFrom::NoisyAudio;

    // Visual streams that do not depend on the SNR, trained once per system: estimates from
    // the clean audio, then the parameters read from dumps (or the store).
    let mut fixed: Vec<(VisualSystem, Vec<EmissionTable>)> = Vec::new();
    if !noisy_estimates && !cfg.estimators.is_empty() {
        let t = Instant::now();
        let fit_v = hear(&fit_r, &pool, f64::INFINITY, &extractor, &cfg.estimators)?.visual;
        let eval_v = hear(&eval_r, &pool, f64::INFINITY, &extractor, &cfg.estimators)?.visual;
        for ((sys, _), (fv, ev)) in cfg.estimators.iter().zip(fit_v.iter().zip(&eval_v)) {
            let fv: Vec<&[f32]> = fv.iter().map(Vec::as_slice).collect();
            let ev: Vec<&[f32]> = ev.iter().map(Vec::as_slice).collect();
            let tables = visual_stream_tables(sys, &fit_r, &fv, &eval_r, &ev, &cfg.stream)?;
            fixed.push((sys.clone(), tables));
        }
        let msg = format!(
            "{}: estimated from the clean audio, visual streams trained in {:.1} s",
            cfg.estimators
                .iter()
                .map(|(s, _)| s.row_label())
                .collect::<Vec<_>>()
                .join(", "),
            t.elapsed().as_secs_f64()
        );
        progress(&msg);
        notes.push(msg);
    }
    let all_ids: Vec<String> = fit_ids
        .iter()
        .chain(&dev_ids)
        .chain(&test_ids)
        .cloned()
        .collect();
    let mut read: Vec<VisualSystem> = Vec::new();
    for sys in &cfg.systems {
        let (vis, source) = match load_visual(cfg, sys, &all_ids, &train_ids) {
            Ok(v) => v,
            Err(reason) => {
                if cfg.require_all_systems {
                    return Err(AvsrError::MissingVisual {
                        system: sys.row_label(),
                        reason,
                    });
                }
                progress(&format!("{}: skipped ({reason})", sys.row_label()));
                notes.push(format!("{} skipped: {reason}", sys.row_label()));
                continue;
            }
        };
        let get = |u: &&Utterance| -> Result<&[f32]> {
            vis.get(&u.id)
                .map(Vec::as_slice)
                .ok_or_else(|| AvsrError::MissingVisual {
                    system: sys.row_label(),
                    reason: format!("no parameters for {}", u.id),
                })
        };
        let t = Instant::now();
        let fv = fit_r.iter().map(get).collect::<Result<Vec<_>>>()?;
        let ev = eval_r.iter().map(get).collect::<Result<Vec<_>>>()?;
        let tables = visual_stream_tables(sys, &fit_r, &fv, &eval_r, &ev, &cfg.stream)?;
        let msg = format!(
            "{}: visual stream from {source} trained in {:.1} s",
            sys.row_label(),
            t.elapsed().as_secs_f64()
        );
        progress(&msg);
        notes.push(msg);
        read.push(sys.clone());
        fixed.push((sys.clone(), tables));
    }

    let mut rows: Vec<Row> = std::iter::once("AO".to_string())
        .chain(cfg.estimators.iter().map(|(s, _)| s.row_label()))
        .chain(read.iter().map(VisualSystem::row_label))
        .map(|system| Row {
            system,
            cells: Vec::new(),
        })
        .collect();
    let per_snr_estimators: &Estimators = if noisy_estimates {
        &cfg.estimators
    } else {
        &[]
    };
    for &snr in &cfg.snrs_db {
        let ts = Instant::now();
        let label = snr_label(snr);
        let Heard {
            features: train_feats,
            visual: fit_v,
        } = hear(&fit_r, &pool, snr, &extractor, per_snr_estimators)?;
        let Heard {
            features: eval_feats,
            visual: eval_v,
        } = hear(&eval_r, &pool, snr, &extractor, per_snr_estimators)?;
        let t_feat = ts.elapsed().as_secs_f64();
        let (audio, rep) = train_audio_stream(&fit_r, &train_feats, &cfg.stream, &cfg.embedded)?;
        drop(train_feats);
        let t_train = ts.elapsed().as_secs_f64() - t_feat;
        let mut heard: Vec<(VisualSystem, Vec<EmissionTable>)> = Vec::new();
        for ((sys, _), (fv, ev)) in per_snr_estimators.iter().zip(fit_v.iter().zip(&eval_v)) {
            let fv: Vec<&[f32]> = fv.iter().map(Vec::as_slice).collect();
            let ev: Vec<&[f32]> = ev.iter().map(Vec::as_slice).collect();
            let tables = visual_stream_tables(sys, &fit_r, &fv, &eval_r, &ev, &cfg.stream)?;
            heard.push((sys.clone(), tables));
        }
        drop((fit_v, eval_v));
        let t_visual = ts.elapsed().as_secs_f64() - t_feat - t_train;
        let decoder = WordDecoder::grid(&audio.hmms, &lex)?.with_beam(cfg.decode_beam);
        let audio_tables = eval_feats
            .par_iter()
            .map(|f| EmissionTable::compute(&audio.hmms, f))
            .collect::<Result<Vec<_>>>()?;
        drop(eval_feats);
        let (dev_a, test_a) = audio_tables.split_at(n_dev);
        let ao_dev = score_set(&decoder, &dev_r, dev_a, None, 0.0)?;
        let ao_each = score_each(&decoder, &test_r, test_a, None, 0.0)?;
        let ao_test = ScoreCounts::sum(&ao_each);
        rows[0].cells.push(Cell {
            wer: ao_test.wer().unwrap_or(0.0),
            counts: ao_test,
            delta_v: 0.0,
            dev_wer: ao_dev.wer().unwrap_or(0.0),
            dev_curve: Vec::new(),
            test_utterances: per_utterance(&ao_each),
        });
        let mut line = format!(
            "{label}: features{} {t_feat:.0} s, audio training {t_train:.0} s (BW log-lik/frame {}), ",
            if heard.is_empty() { "" } else { " and estimates" },
            rep.log_likelihood_per_frame
                .iter()
                .map(|v| format!("{v:.2}"))
                .collect::<Vec<_>>()
                .join(" → "),
        );
        if !heard.is_empty() {
            let _ = write!(line, "visual streams {t_visual:.0} s, ");
        }
        let _ = write!(line, "AO {:.1}", ao_test.wer().unwrap_or(0.0));
        for (k, (sys, vtables)) in heard.iter().chain(&fixed).enumerate() {
            let (dev_v, test_v) = vtables.split_at(n_dev);
            let mut curve = Vec::with_capacity(cfg.delta_v_grid.len());
            for &d in &cfg.delta_v_grid {
                let c = if d == 0.0 {
                    ao_dev
                } else {
                    score_set(&decoder, &dev_r, dev_a, Some(dev_v), d)?
                };
                curve.push((d, c));
            }
            let (delta, dev_wer) = choose_delta(&curve).unwrap_or((0.0, 0.0));
            let test_each = if delta == 0.0 {
                ao_each.clone()
            } else {
                score_each(&decoder, &test_r, test_a, Some(test_v), delta)?
            };
            let test_c = ScoreCounts::sum(&test_each);
            let _ = write!(
                line,
                ", {} {:.1} (δv {delta})",
                sys.row_label(),
                test_c.wer().unwrap_or(0.0)
            );
            rows[k + 1].cells.push(Cell {
                wer: test_c.wer().unwrap_or(0.0),
                counts: test_c,
                delta_v: delta,
                dev_wer,
                dev_curve: curve
                    .iter()
                    .map(|(d, c)| (*d, c.wer().unwrap_or(0.0)))
                    .collect(),
                test_utterances: per_utterance(&test_each),
            });
        }
        let _ = write!(line, "; {:.0} s", ts.elapsed().as_secs_f64());
        progress(&line);
        notes.push(line);
    }
    Ok(Table {
        snrs_db: cfg.snrs_db.clone(),
        rows,
        n_train: fit.len(),
        n_dev,
        n_test: test.len(),
        notes,
        seconds: t0.elapsed().as_secs_f64(),
    })
}
