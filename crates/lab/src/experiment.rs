//! The model stages of the pipeline: train a system from a feature store, and evaluate models
//! on any corpus in the GRID layout (running the front-ends with each model's own settings).

use crate::corpus::Corpus;
use crate::dataset::load_utterances;
use crate::error::{Error, Result};
use crate::eval::{mean_filter3, score, Scores};
use crate::prepare::{audio_features, mouth_track};
use crate::store::{AudioEntry, FeatureStore, MouthEntry};
use mouthsync_data::VISUAL_DIM;
use mouthsync_face::eigenlip::upsample_25_to_100;
use mouthsync_face::model::{
    truncate_basis, AnalysisModel, FaceModel, ModelFile, System, SystemKind,
};
use mouthsync_lipsync::speaker::WarpChoice;
use mouthsync_models::avam::VisualStream;
use mouthsync_models::baseline::{global_mean, Ridge};
use mouthsync_models::data::AUDIO_DIM;
use mouthsync_models::invert::InvertOptions;
use mouthsync_models::net_hmm::NetHmm;
use rayon::prelude::*;
use std::path::Path;

/// AVAM structure options of `mouthsync train` (the defaults are [`AvamConfig::default`], the
/// dev-tuned structure).
///
/// [`AvamConfig::default`]: mouthsync_models::avam::AvamConfig
#[derive(Clone, Debug, Default, PartialEq)]
pub struct AvamOverrides {
    /// AVAM only: the articulators the visual stream hangs on (Table I indices 0–5; the
    /// paper's visible ones are 3,4,5).
    pub visual_parents: Option<Vec<usize>>,
    /// AVAM only: the paper's visual stream (a GMM per visual key with its own mixture
    /// variable, Fig. 2b) instead of the conditional linear Gaussian on the audio window.
    pub visual_mixture: bool,
    /// AVAM only: the conditional linear Gaussian with a ridge map as its shared mean instead
    /// of the network ensemble (trains in ~30 s instead of ~3 min; ~0.4 PNME points worse).
    pub visual_linear: bool,
    /// AVAM only: audio frames either side in the visual regression's window.
    pub visual_context: Option<usize>,
    /// AVAM (and the network-mean HMMs): principal directions of the window the per-key
    /// corrections use.
    pub visual_components: Option<usize>,
    /// AVAM (and the network-mean HMMs): ridge strength (frames) of the per-key corrections.
    pub visual_key_ridge: Option<f64>,
    /// AVAM only: the articulators the visual regression is keyed on, if not the visual
    /// parents (which then key only the GMM sets EM uses).
    pub visual_regression_parents: Option<Vec<usize>>,
    /// AVAM only, the asynchrony ablation: articulators at the canonical values of their own
    /// label in EM (no lag or lead) and one configuration per sub-phone state in the decoding
    /// graph, besides the bridges an ordinal articulator needs to step between values.
    pub synchronous: bool,
    /// avpm-net / avtm-net (and the AVAM): the AVAM model file whose visual network the
    /// model's visual stream shares instead of training its own.
    pub network_from: Option<std::path::PathBuf>,
}

impl AvamOverrides {
    /// The AVAM configuration these options describe.
    pub fn config(&self) -> mouthsync_models::avam::AvamConfig {
        use mouthsync_models::avam::{AvamConfig, VisualStream};
        let mut cfg = AvamConfig::default();
        if let Some(p) = &self.visual_parents {
            cfg.visual_parents = p.clone();
        }
        if self.visual_mixture {
            cfg.visual_stream = VisualStream::Mixture;
        } else if let VisualStream::Regression(r) = &mut cfg.visual_stream {
            if self.visual_linear {
                r.network = None;
            }
            if let Some(c) = self.visual_context {
                r.context = c;
            }
            if let Some(c) = self.visual_components {
                r.components = c;
            }
            if let Some(l) = self.visual_key_ridge {
                r.key_ridge = l;
            }
            if let Some(p) = &self.visual_regression_parents {
                r.parents = Some(p.clone());
            }
        }
        if self.synchronous {
            cfg.em_context_runs = 0;
            cfg.compile.max_configs_per_q = 1;
        }
        cfg
    }
}

/// What a system is trained on: which of the store's training utterances, and how its audio
/// front end is normalised for who is speaking (see [`mouthsync_lipsync::speaker`]).
#[derive(Debug, Clone, PartialEq)]
pub struct TrainingData {
    /// Only these utterances of the store's training split (e.g. to keep a validation split
    /// out); `None`: all of it.
    pub ids: Option<Vec<String>>,
    /// Per-utterance CMVN of every stream's MFCCs.
    pub cmvn: bool,
    /// A VTLN warp search at run time (its GMM is trained on the normalised frames).
    pub vtln: bool,
    /// Perturbed copies of the training audio (read again from the store's corpus).
    pub perturb: Vec<Perturbation>,
}

/// One perturbed copy of every training utterance.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Perturbation {
    /// Vocal-tract-length perturbation: the filterbank warped by this factor.
    Warp(f64),
    /// The audio pitch-shifted by this many cents (pitch and envelope, duration kept), then
    /// through the model's front end with its warp estimated as at run time: what is left is
    /// the voice's pitch, which VTLN does not undo.
    Pitch(f64),
}

impl std::fmt::Display for Perturbation {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Perturbation::Warp(a) => write!(f, "w{a:.2}"),
            Perturbation::Pitch(c) => write!(f, "p{c:+.0}"),
        }
    }
}

impl TrainingData {
    /// The whole training split through the raw front end of the paper (no normalisation, no
    /// perturbation).
    pub fn none() -> Self {
        TrainingData {
            ids: None,
            cmvn: false,
            vtln: false,
            perturb: Vec::new(),
        }
    }
}

/// Components of the VTLN GMM.
const VTLN_COMPONENTS: usize = 32;

/// Trains one system on the store's training split.
pub fn train_system(
    store_dir: &Path,
    kind: SystemKind,
    mean_norm: bool,
    norm: &TrainingData,
    avam: &AvamOverrides,
    command: &str,
    progress: &(dyn Fn(&str) + Sync),
) -> Result<ModelFile> {
    let (store, manifest) = FeatureStore::open(store_dir)?;
    if manifest.train.is_empty() {
        return Err(Error::invalid(format!(
            "{}: the store has no training utterances",
            store_dir.display()
        )));
    }
    let train_ids = match &norm.ids {
        None => manifest.train.clone(),
        Some(ids) => {
            let split: std::collections::HashSet<&String> = manifest.train.iter().collect();
            if let Some(bad) = ids.iter().find(|id| !split.contains(id)) {
                return Err(Error::invalid(format!(
                    "{bad}: not in the training split of {}",
                    store_dir.display()
                )));
            }
            if ids.is_empty() {
                return Err(Error::invalid("no training utterance listed".into()));
            }
            ids.clone()
        }
    };
    progress(&format!("loading {} training utterances", train_ids.len()));
    let mut utts = load_utterances(&store, &train_ids)?;
    progress("speaker normalisation statistics");
    let raw: Vec<&[f32]> = utts.iter().map(|u| u.audio.as_slice()).collect();
    let speaker_norm =
        mouthsync_lipsync::speaker::train(&raw, norm.cmvn, norm.vtln, VTLN_COMPONENTS)?;
    drop(raw);
    for u in &mut utts {
        let mut f = mouthsync_audio::Features::from_data(AUDIO_DIM, std::mem::take(&mut u.audio))?;
        speaker_norm.normalise(&mut f);
        u.audio = f.data;
    }
    let visual_mean = if mean_norm {
        let g = global_mean(&utts);
        for u in &mut utts {
            crate::eval::mean_normalise(&mut u.visual, VISUAL_DIM, &g);
        }
        Some(g)
    } else {
        None
    };
    let normaliser = mouthsync_models::pnme::normaliser_of(&utts)
        .map_err(|e| Error::invalid(format!("training: {e}")))?;
    let trajectory = {
        let visual: Vec<&[f32]> = utts.iter().map(|u| u.visual.as_slice()).collect();
        Some(mouthsync_face::trajectory::GlobalVariance::fit(
            &visual, VISUAL_DIM,
        )?)
    };
    // The copies come after the visual statistics, which stay those of the recordings.
    if !norm.perturb.is_empty() {
        progress("perturbed copies of the training audio");
        utts = perturbed(&manifest.corpus, utts, &speaker_norm, &norm.perturb)?;
    }
    let model_err = |e: mouthsync_models::ModelError| Error::invalid(format!("training: {e}"));
    // Tuned on the dev split: the audio-only posterior mean (eq. 8 with γ from the audio) is the
    // best estimate in PNME; further re-estimation raises the likelihood but moves the estimate
    // towards single Gaussians' means and raises PNME (docs/results.md). `eval --max-iters` and
    // `--init global-mean` run the paper's full procedure.
    let mut invert = InvertOptions {
        max_iters: 0,
        ..Default::default()
    };
    let system = match kind {
        SystemKind::Avpm => System::Avpm(
            mouthsync_models::avpm::train(&utts, &Default::default(), progress)
                .map_err(model_err)?,
        ),
        SystemKind::Avtm => System::Avtm(
            mouthsync_models::avtm::train(&utts, &Default::default(), progress)
                .map_err(model_err)?,
        ),
        SystemKind::Avam => {
            invert.beam = Some(12.0);
            let mut cfg = avam.config();
            let shared = match (&avam.network_from, &mut cfg.visual_stream) {
                (Some(_), VisualStream::Regression(r)) if r.network.is_some() => {
                    let (net, _) = shared_network(avam, &speaker_norm, visual_mean.as_deref())?;
                    r.network = Some(net.config().clone());
                    Some(net)
                }
                (Some(_), _) => {
                    return Err(Error::invalid(
                        "--network-from needs the network-mean visual stream (not \
                         --visual-mixture or --visual-linear)"
                            .into(),
                    ))
                }
                (None, _) => None,
            };
            System::Avam(
                mouthsync_models::avam::train_sharing(&utts, &cfg, shared.as_ref(), progress)
                    .map_err(model_err)?,
            )
        }
        SystemKind::AvpmNet | SystemKind::AvtmNet => {
            let (net, cfg) = shared_network(avam, &speaker_norm, visual_mean.as_deref())?;
            progress("the network-mean visual stream of every state");
            if kind == SystemKind::AvpmNet {
                let hmm = mouthsync_models::avpm::train(&utts, &Default::default(), progress)
                    .map_err(model_err)?;
                System::AvpmNet(NetHmm::fit(hmm, net, &cfg, &utts).map_err(model_err)?)
            } else {
                let hmm = mouthsync_models::avtm::train(&utts, &Default::default(), progress)
                    .map_err(model_err)?;
                System::AvtmNet(NetHmm::fit(hmm, net, &cfg, &utts).map_err(model_err)?)
            }
        }
        SystemKind::Net => {
            System::Net(shared_network(avam, &speaker_norm, visual_mean.as_deref())?.0)
        }
        SystemKind::Ridge => System::Ridge(Ridge::fit(&utts, 100.0)?),
        SystemKind::Mean => System::Mean(global_mean(&utts)),
    };
    progress("choosing typical mouths for the refinement");
    let eigenlips = truncate_basis(&store.eigenlips()?);
    let (candidates, sources) = candidate_mouths(&store, &train_ids, &eigenlips, N_CANDIDATES)?;
    progress("their fine detail at the video's resolution");
    let fine_detail = Some(fine_detail_bank(
        &Corpus::open(&manifest.corpus)?,
        &store,
        &sources,
        (manifest.tracker.crop_width, manifest.tracker.crop_height),
    )?);
    let candidate_coeffs = Some(mouthsync_face::synth::candidate_coefficients(
        &eigenlips,
        &candidates,
    )?);
    let face = FaceModel {
        eigenlips,
        tracker: manifest.tracker.clone(),
        candidates,
        trajectory,
        fine_detail,
        candidate_coeffs,
    };
    progress("the mouth-opening read-out and the coefficients of the candidates");
    Ok(ModelFile {
        analysis: AnalysisModel {
            system,
            invert,
            init: mouthsync_models::invert::Init::AudioOnly,
            speaker_norm,
            opening: face.fit_opening()?,
        },
        face,
        normaliser,
        visual_mean,
        train_ids,
        command: command.to_string(),
    })
}

/// The visual network (and its stream's settings, with `avam`'s overrides of the per-key
/// corrections) of the AVAM model `avam.network_from`, for a network-mean HMM trained on the
/// same front end: its speaker normalisation and visual mean must be the ones this training
/// run computed, or the network would read other features.
fn shared_network(
    avam: &AvamOverrides,
    speaker_norm: &mouthsync_lipsync::speaker::SpeakerNorm,
    visual_mean: Option<&[f32]>,
) -> Result<(
    mouthsync_models::network::AudioVisualNet,
    mouthsync_models::clg::RegressionConfig,
)> {
    let path = avam.network_from.as_deref().ok_or_else(|| {
        Error::invalid("avpm-net, avtm-net and net need --network-from AVAM.model".into())
    })?;
    let donor = ModelFile::load(path)?;
    let reg = match &donor.analysis.system {
        System::Avam(a) => a.visual_regression(),
        _ => None,
    };
    let Some((reg, net)) = reg.and_then(|r| r.network().map(|n| (r, n))) else {
        return Err(Error::invalid(format!(
            "{}: not an AVAM with a network-mean visual stream",
            path.display()
        )));
    };
    // Compared as stored: loading renormalises a GMM's weights, which moves their last bits.
    let stored = postcard::to_allocvec(speaker_norm)
        .ok()
        .and_then(|b| postcard::from_bytes::<mouthsync_lipsync::speaker::SpeakerNorm>(&b).ok());
    if stored.as_ref() != Some(&donor.analysis.speaker_norm)
        || donor.visual_mean.as_deref() != visual_mean
    {
        return Err(Error::invalid(format!(
            "{}: its speaker normalisation or visual mean differs from this store's with these \
             settings, so its network reads other features",
            path.display()
        )));
    }
    let mut cfg = reg.config().clone();
    cfg.parents = None;
    if let Some(c) = avam.visual_components {
        cfg.components = c;
    }
    if let Some(k) = avam.visual_key_ridge {
        cfg.key_ridge = k;
    }
    Ok((net.clone(), cfg))
}

/// The training utterances with one copy per factor whose audio went through the filterbank
/// warped by it (same frames, visual parameters and labels). The order keeps each copy's
/// position modulo [`HOLDOUT_BLOCK`] equal to its original's, so the network's early-stopping
/// hold-out (every 20th utterance) holds out an utterance together with its copies; the last
/// partial block gets no copies.
fn perturbed(
    corpus_root: &Path,
    utts: Vec<mouthsync_models::AvUtterance>,
    norm: &mouthsync_lipsync::speaker::SpeakerNorm,
    factors: &[Perturbation],
) -> Result<Vec<mouthsync_models::AvUtterance>> {
    let corpus = Corpus::open(corpus_root)?;
    let full = utts.len() / HOLDOUT_BLOCK * HOLDOUT_BLOCK;
    let copies: Vec<Vec<mouthsync_models::AvUtterance>> = utts[..full]
        .par_iter()
        .map(|u| -> Result<Vec<mouthsync_models::AvUtterance>> {
            let path = corpus.files(&u.id).audio.ok_or_else(|| {
                Error::invalid(format!(
                    "{}: no audio file in {}",
                    u.id,
                    corpus_root.display()
                ))
            })?;
            let audio = mouthsync_audio::load_16k(&path)?;
            factors
                .iter()
                .map(|&p| {
                    let (f, _) = match p {
                        Perturbation::Warp(a) => norm.features(
                            &audio.samples,
                            mouthsync_lipsync::speaker::WarpChoice::Fixed(a),
                        )?,
                        Perturbation::Pitch(c) => {
                            let x = mouthsync_audio::pitch_shift(&audio.samples, 16_000, c)?;
                            norm.features(&x, mouthsync_lipsync::speaker::WarpChoice::Auto)?
                        }
                    };
                    if f.n_frames() != u.n_frames {
                        return Err(Error::invalid(format!(
                            "{}: {} frames warped, {} stored",
                            u.id,
                            f.n_frames(),
                            u.n_frames
                        )));
                    }
                    Ok(mouthsync_models::AvUtterance {
                        id: format!("{}@{p}", u.id),
                        audio: f.data,
                        ..u.clone()
                    })
                })
                .collect()
        })
        .collect::<Result<_>>()?;
    let mut out = Vec::with_capacity(utts.len() * (1 + factors.len()));
    let mut rest = utts.into_iter();
    for block in copies.chunks(HOLDOUT_BLOCK) {
        out.extend(rest.by_ref().take(HOLDOUT_BLOCK));
        for k in 0..factors.len() {
            out.extend(block.iter().map(|c| c[k].clone()));
        }
    }
    out.extend(rest);
    Ok(out)
}

/// The network's hold-out period (every 20th training utterance).
const HOLDOUT_BLOCK: usize = 20;

/// Size of the refinement's candidate set (the paper's 500).
pub const N_CANDIDATES: usize = 500;

/// About `n` typical training mouths (k-means medoids over their 90 parameters).
pub fn candidate_mouths(
    store: &FeatureStore,
    ids: &[String],
    basis: &mouthsync_face::eigenlip::EigenlipBasis,
    n: usize,
) -> Result<(mouthsync_face::synth::CandidateSet, Vec<(String, usize)>)> {
    // Every 6th video frame of every training utterance: ~10 000 mouths.
    let crops: Vec<((String, usize), image::RgbImage, Vec<f32>)> = ids
        .par_iter()
        .map(|id| -> Result<Vec<_>> {
            let m = store.mouth(id)?;
            (0..m.n_frames())
                .step_by(6)
                .filter_map(|k| m.crop(k).map(|c| (k, c)))
                .map(|(k, c)| {
                    let p = basis.visual_params(&c)?;
                    Ok(((id.clone(), k), c, p))
                })
                .collect()
        })
        .collect::<Result<Vec<_>>>()?
        .into_iter()
        .flatten()
        .collect();
    let params: Vec<Vec<f32>> = crops.iter().map(|(_, _, p)| p.clone()).collect();
    let picked = mouthsync_face::synth::typical_mouths(&params, n, 8);
    let images: Vec<image::RgbImage> = picked.iter().map(|&i| crops[i].1.clone()).collect();
    let sources = picked.iter().map(|&i| crops[i].0.clone()).collect();
    Ok((
        mouthsync_face::synth::CandidateSet::from_images(&images),
        sources,
    ))
}

/// Standard deviation, source pixels, of the blur whose residue the fine-detail bank keeps.
pub const FINE_DETAIL_SIGMA: f32 = 1.0;

/// The fine-detail bank of the candidates taken from `sources` (utterance, video frame): the
/// high-pass luma of each real frame around its tracked mouth box, the box's size in source
/// pixels.
pub fn fine_detail_bank(
    corpus: &Corpus,
    store: &FeatureStore,
    sources: &[(String, usize)],
    crop: (u32, u32),
) -> Result<mouthsync_render::detail::DetailBank> {
    let mut by_id: std::collections::BTreeMap<&str, Vec<(usize, usize)>> = Default::default();
    for (j, (id, k)) in sources.iter().enumerate() {
        by_id.entry(id.as_str()).or_default().push((j, *k));
    }
    let grabbed: Vec<Vec<(usize, image::RgbImage, mouthsync_video::MouthBox)>> = by_id
        .par_iter()
        .map(|(id, want)| -> Result<Vec<_>> {
            let boxes = store.mouth(id)?.boxes;
            let video = mouthsync_video::decode_mp4(&corpus.files(id).video)?;
            want.iter()
                .map(|&(j, k)| {
                    let f = video.frames.get(k).cloned();
                    match (f, boxes.get(k)) {
                        (Some(f), Some(b)) => Ok((j, f, *b)),
                        _ => Err(Error::invalid(format!("{id}: no video frame {k}"))),
                    }
                })
                .collect()
        })
        .collect::<Result<_>>()?;
    let mut all: Vec<_> = grabbed.into_iter().flatten().collect();
    all.sort_by_key(|(j, _, _)| *j);
    let mut scales: Vec<f32> = all.iter().map(|(_, _, b)| b.scale).collect();
    scales.sort_by(f32::total_cmp);
    let s = scales.get(scales.len() / 2).copied().unwrap_or(1.0);
    let mut bank = mouthsync_render::detail::DetailBank::new(
        (crop.0 as f32 * s).round() as u32,
        (crop.1 as f32 * s).round() as u32,
        FINE_DETAIL_SIGMA,
    );
    for (_, f, b) in &all {
        bank.push(f, b);
    }
    Ok(bank)
}

/// The front-end output of one evaluation utterance.
pub struct EvalInput {
    pub id: String,
    /// The raw features (the frame count every stream follows).
    pub audio: AudioEntry,
    /// The 16 kHz samples, for each model's own front end.
    pub samples: Vec<f32>,
    pub mouth: MouthEntry,
}

/// Runs the audio and video front-ends over a corpus's utterances (in parallel); failures are
/// returned by id, not fatal.
pub fn front_ends(
    corpus: &Corpus,
    tracker: &mouthsync_video::MouthTrackerConfig,
    tick: &(dyn Fn() + Sync),
) -> (Vec<EvalInput>, Vec<(String, String)>) {
    let results: Vec<std::result::Result<EvalInput, (String, String)>> = corpus
        .ids
        .par_iter()
        .map(|id| {
            let files = corpus.files(id);
            let r = (|| -> Result<EvalInput> {
                let audio_path = files
                    .audio
                    .clone()
                    .ok_or_else(|| Error::invalid(format!("{id}: no audio file")))?;
                let samples = mouthsync_audio::load_16k(&audio_path)?.samples;
                Ok(EvalInput {
                    id: id.clone(),
                    audio: audio_features(&audio_path)?,
                    samples,
                    mouth: mouth_track(&files.video, tracker)?,
                })
            })();
            tick();
            r.map_err(|e| (id.clone(), e.to_string()))
        })
        .collect();
    let mut ok = Vec::new();
    let mut failed = Vec::new();
    for r in results {
        match r {
            Ok(x) => ok.push(x),
            Err(e) => failed.push(e),
        }
    }
    (ok, failed)
}

/// The actual visual parameters of an utterance in a model's basis, on the 100 Hz clock,
/// normalised.
pub fn actual_visual(model: &ModelFile, input: &EvalInput) -> Result<Vec<f32>> {
    let m = &input.mouth;
    let mut v = Vec::with_capacity(m.n_frames() * VISUAL_DIM);
    for k in 0..m.n_frames() {
        let crop = m
            .crop(k)
            .ok_or_else(|| Error::invalid(format!("{}: truncated mouth crops", input.id)))?;
        v.extend(model.face.eigenlips.visual_params(&crop)?);
    }
    let up = upsample_25_to_100(&v, VISUAL_DIM, input.audio.n_frames);
    Ok(crate::cross_fit::actual_in_units(
        &model.normaliser,
        model.visual_mean.as_deref(),
        up,
    ))
}

/// One model's normalised estimates for the inputs (parallel over utterances).
pub fn estimated_visual(
    model: &ModelFile,
    inputs: &[EvalInput],
    smooth: bool,
    warp: WarpChoice,
    tick: &(dyn Fn() + Sync),
) -> Result<Vec<Vec<f32>>> {
    inputs
        .par_iter()
        .map(|x| {
            let (f, _) = model.analysis.features(&x.samples, warp)?;
            let est = model.analysis.estimate(&f)?.into_vec();
            tick();
            let est = if smooth {
                mean_filter3(&est, VISUAL_DIM)
            } else {
                est
            };
            Ok(model.normaliser.apply(&est))
        })
        .collect()
}

/// Scores of each model on the inputs, plus the per-utterance matrices for dumps and plots.
pub struct Evaluation {
    pub ids: Vec<String>,
    pub actual: Vec<Vec<f32>>,
    pub systems: Vec<(String, Vec<Vec<f32>>, Scores)>,
}

/// Evaluates models against the actual parameters (in the first model's basis and
/// normalisation; models trained on the same store share them).
pub fn evaluate(
    models: &[(String, ModelFile)],
    inputs: &[EvalInput],
    smooth: bool,
    warp: WarpChoice,
    tick: &(dyn Fn() + Sync),
) -> Result<Evaluation> {
    let first = &models
        .first()
        .ok_or_else(|| Error::invalid("no model to evaluate".into()))?
        .1;
    let actual: Vec<Vec<f32>> = inputs
        .par_iter()
        .map(|x| actual_visual(first, x))
        .collect::<Result<_>>()?;
    let mut systems = Vec::new();
    for (name, m) in models {
        if m.normaliser != first.normaliser || m.visual_mean != first.visual_mean {
            return Err(Error::invalid(format!(
                "model {name} was trained on another feature store than the first model"
            )));
        }
        let est = estimated_visual(m, inputs, smooth, warp, tick)?;
        let s = score(name, &actual, &est)?;
        systems.push((name.clone(), est, s));
    }
    Ok(Evaluation {
        ids: inputs.iter().map(|x| x.id.clone()).collect(),
        actual,
        systems,
    })
}
