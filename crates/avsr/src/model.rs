//! Multi-stream phone HMMs (eq. 11 of Xie & Liu 2007) on top of `mouthsync-hmm`.
//!
//! ## Structure
//!
//! One [`HmmSet`] per stream with the *same* models and emitter ids: 40 phones (39 ARPAbet +
//! `sil`) × 3 left-to-right states with an emitter each, and `sp` whose three states are tied
//! to the middle state of `sil` (as HTK's `sp` is). Emitter `e` of the audio set (39-dim GMM)
//! and emitter `e` of the visual set (90-dim GMM) form the two streams of state `e`; the state
//! graph (and its transition probabilities) comes from the audio set. The state-synchronous
//! multi-stream emission is
//! `ln b_e(o_t) = δa ln b^a_e(o^a_t) + δv ln b^v_e(o^v_t)`, `δa + δv = 1`
//! ([`StreamEmissions`]).
//!
//! ## Training (stream-wise)
//!
//! Each stream is initialised from the phone-state labels (hard frame assignment): a single
//! Gaussian per emitter, then HHEd-style splitting 1 → 2 → … → `mixtures`, each followed by EM
//! iterations on the emitter's labelled frames ([`train_from_labels`]); transition
//! probabilities come from the label durations. The **audio** stream (and with it the
//! transitions) is then refined by embedded Baum–Welch on the (noisy) audio with the label
//! phone sequences as transcriptions (HERest; [`refine_embedded`]). The **visual** stream keeps
//! the label segmentation: the labels were made by forced alignment of the clean audio, so the
//! visual Gaussians of a state model the mouth exactly where the audio is in that state.
//! Training the streams separately is what lets the audio stream be trained once per SNR and
//! the visual stream once per system, and it makes the audio-only system (`δv = 0`) exactly the
//! audio stream of every AV system.

use crate::error::{AvsrError, Result};
use crate::lexicon::{N_PHONES, PHONES, SIL, SP, STATES_PER_PHONE};
use mouthsync_hmm::engine::Emissions;
use mouthsync_hmm::gmm::GmmUpdateOptions;
use mouthsync_hmm::{
    DiagGmm, EngineOptions, GmmAccumulator, HmmSet, PhoneHmm, TrainOptions, TrainUtterance,
    UtteranceSpec, VarianceFloor,
};
use rayon::prelude::*;

/// Number of distinct emitters (states of the 40 phones other than `sp`).
pub const N_EMITTERS: usize = (N_PHONES - 1) * STATES_PER_PHONE;

/// Emitter id of state `state` of `phone` (`sp` is tied to the middle of `sil`).
pub fn emitter_of(phone: usize, state: usize) -> usize {
    if phone == SP {
        SIL * STATES_PER_PHONE + 1
    } else {
        phone * STATES_PER_PHONE + state
    }
}

/// Features of one utterance for one stream with its frame labels.
#[derive(Clone, Copy, Debug)]
pub struct LabelledFeatures<'a> {
    /// Row-major `T × dim`.
    pub features: &'a [f32],
    /// `(phone, state)` of each of the `T` frames.
    pub states: &'a [(u16, u8)],
}

/// Options of stream training.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct StreamTrainConfig {
    /// Gaussians per state at the end (HHEd MU target).
    pub mixtures: usize,
    /// EM iterations on the labelled frames after each split (and for the single Gaussian).
    pub em_iterations: usize,
    /// Variance floor as a fraction of the global variance (HTK's 0.01).
    pub variance_floor_fraction: f64,
    /// Self-loop probability for states without labelled frames.
    pub default_self_prob: f64,
}

impl Default for StreamTrainConfig {
    fn default() -> Self {
        Self {
            mixtures: 5,
            em_iterations: 3,
            variance_floor_fraction: VarianceFloor::DEFAULT_FRACTION,
            default_self_prob: 0.6,
        }
    }
}

/// A trained stream: the HMM set and the variance floor used.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Stream {
    /// Models (shared structure, see the module docs).
    pub hmms: HmmSet,
    /// Variance floor of the stream.
    pub floor: VarianceFloor,
}

fn check_labelled(data: &[LabelledFeatures<'_>], dim: usize) -> Result<usize> {
    if dim == 0 {
        return Err(AvsrError::InvalidParameter("stream dimension 0".into()));
    }
    if data.is_empty() {
        return Err(AvsrError::EmptyData("no training utterances".into()));
    }
    let mut frames = 0;
    for (i, u) in data.iter().enumerate() {
        if u.features.len() != u.states.len() * dim {
            return Err(AvsrError::Mismatch {
                what: format!("feature values of training utterance {i}"),
                expected: u.states.len() * dim,
                got: u.features.len(),
            });
        }
        if let Some(k) = u.features.iter().position(|v| !v.is_finite()) {
            return Err(AvsrError::InvalidParameter(format!(
                "non-finite feature in training utterance {i}, frame {}",
                k / dim
            )));
        }
        if let Some(&(p, s)) = u
            .states
            .iter()
            .find(|&&(p, s)| p as usize >= N_PHONES || s as usize >= STATES_PER_PHONE)
        {
            return Err(AvsrError::InvalidParameter(format!(
                "label ({p}, {s}) out of range in training utterance {i}"
            )));
        }
        frames += u.states.len();
    }
    if frames == 0 {
        return Err(AvsrError::EmptyData("no training frames".into()));
    }
    Ok(frames)
}

/// Trains one stream from labelled frames (see the module docs).
pub fn train_from_labels(
    data: &[LabelledFeatures<'_>],
    dim: usize,
    cfg: &StreamTrainConfig,
) -> Result<Stream> {
    if cfg.mixtures == 0 {
        return Err(AvsrError::InvalidParameter("0 mixtures".into()));
    }
    if !(cfg.default_self_prob > 0.0 && cfg.default_self_prob < 1.0) {
        return Err(AvsrError::InvalidParameter(format!(
            "self-loop probability {}",
            cfg.default_self_prob
        )));
    }
    let n_frames = check_labelled(data, dim)?;
    // Global statistics → floor and the prototype of emitters without data.
    let mut all = Vec::with_capacity(n_frames * dim);
    for u in data {
        all.extend_from_slice(u.features);
    }
    let floor = VarianceFloor::from_data(&all, dim, cfg.variance_floor_fraction)?;
    let global = DiagGmm::from_samples(&all, dim, Some(&floor))?;
    drop(all);
    // Frames of every emitter.
    let mut members: Vec<Vec<(u32, u32)>> = vec![Vec::new(); N_EMITTERS];
    for (ui, u) in data.iter().enumerate() {
        for (t, &(p, s)) in u.states.iter().enumerate() {
            members[emitter_of(p as usize, s as usize)].push((ui as u32, t as u32));
        }
    }
    let opts = GmmUpdateOptions::default();
    let gmms: Vec<Result<DiagGmm>> = members
        .par_iter()
        .map(|m| {
            if m.is_empty() {
                return Ok(global.clone());
            }
            let mut x = Vec::with_capacity(m.len() * dim);
            for &(ui, t) in m {
                let (ui, t) = (ui as usize, t as usize);
                x.extend_from_slice(&data[ui].features[t * dim..(t + 1) * dim]);
            }
            fit_gmm(&x, dim, cfg, &floor, &opts)
        })
        .collect();
    let mut hmms = HmmSet::new(dim)?;
    for g in gmms {
        hmms.add_emitter(g?)?;
    }
    // Transitions from label durations: every span of a state is one visit.
    let mut counts = vec![[0.0f64; 2]; N_PHONES * STATES_PER_PHONE];
    for u in data {
        let mut t = 0;
        while t < u.states.len() {
            let cur = u.states[t];
            let mut e = t + 1;
            while e < u.states.len() && u.states[e] == cur {
                e += 1;
            }
            let k = cur.0 as usize * STATES_PER_PHONE + cur.1 as usize;
            counts[k][0] += (e - t - 1) as f64;
            counts[k][1] += 1.0;
            t = e;
        }
    }
    for (p, name) in PHONES.iter().enumerate() {
        let mut log_self = Vec::with_capacity(STATES_PER_PHONE);
        let mut log_next = Vec::with_capacity(STATES_PER_PHONE);
        for s in 0..STATES_PER_PHONE {
            let [cs, cn] = counts[p * STATES_PER_PHONE + s];
            let a = if cn > 0.0 {
                (cs / (cs + cn)).clamp(1e-3, 1.0 - 1e-3)
            } else {
                cfg.default_self_prob
            };
            log_self.push(a.ln());
            log_next.push((1.0 - a).ln());
        }
        hmms.add_model(PhoneHmm {
            name: name.to_string(),
            emitters: (0..STATES_PER_PHONE).map(|s| emitter_of(p, s)).collect(),
            log_self,
            log_next,
        })?;
    }
    Ok(Stream { hmms, floor })
}

fn em_steps(
    gmm: &mut DiagGmm,
    x: &[f32],
    dim: usize,
    iters: usize,
    floor: &VarianceFloor,
    opts: &GmmUpdateOptions,
) -> Result<()> {
    let mut scratch = Vec::new();
    for _ in 0..iters {
        let mut acc = GmmAccumulator::new(gmm);
        for row in x.chunks_exact(dim) {
            acc.add_posterior(gmm, row, 1.0, &mut scratch)?;
        }
        acc.update(gmm, floor, opts)?;
    }
    Ok(())
}

fn fit_gmm(
    x: &[f32],
    dim: usize,
    cfg: &StreamTrainConfig,
    floor: &VarianceFloor,
    opts: &GmmUpdateOptions,
) -> Result<DiagGmm> {
    let mut g = DiagGmm::from_samples(x, dim, Some(floor))?;
    for m in 2..=cfg.mixtures {
        g.mix_up(m);
        em_steps(&mut g, x, dim, cfg.em_iterations, floor, opts)?;
    }
    Ok(g)
}

/// Options of embedded re-estimation.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct EmbeddedConfig {
    /// Baum–Welch iterations.
    pub iterations: usize,
    /// Forward beam in nats (`None`: exact).
    pub beam: Option<f64>,
    /// State posteriors at or below this are not accumulated.
    pub min_gamma: f64,
}

impl Default for EmbeddedConfig {
    fn default() -> Self {
        Self {
            iterations: 3,
            beam: Some(300.0),
            min_gamma: 1e-5,
        }
    }
}

/// One embedded Baum–Welch iteration's summary.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct EmbeddedReport {
    /// Average log-likelihood per frame before each iteration's update.
    pub log_likelihood_per_frame: Vec<f64>,
    /// Utterances without a path in the last iteration.
    pub failed: usize,
}

/// Embedded Baum–Welch (HERest) of a stream on `features[i]` (row-major, the stream's
/// dimension) with transcriptions `specs[i]`; re-estimates GMMs and transitions. `sp`'s
/// states share `sil`'s middle emitter, so its frames train that emitter.
pub fn refine_embedded(
    stream: &mut Stream,
    features: &[&[f32]],
    specs: &[UtteranceSpec],
    cfg: &EmbeddedConfig,
) -> Result<EmbeddedReport> {
    if features.len() != specs.len() {
        return Err(AvsrError::Mismatch {
            what: "transcriptions for embedded training".into(),
            expected: features.len(),
            got: specs.len(),
        });
    }
    let data: Vec<TrainUtterance<'_, f32>> = features
        .iter()
        .zip(specs)
        .map(|(&f, s)| TrainUtterance {
            features: f,
            spec: s,
        })
        .collect();
    let opts = TrainOptions {
        engine: EngineOptions { beam: cfg.beam },
        min_gamma: cfg.min_gamma,
        ..TrainOptions::default()
    };
    let mut rep = EmbeddedReport {
        log_likelihood_per_frame: Vec::new(),
        failed: 0,
    };
    for _ in 0..cfg.iterations {
        let it = stream
            .hmms
            .baum_welch_iteration(&data, &stream.floor, &opts)?;
        rep.log_likelihood_per_frame
            .push(it.log_likelihood / it.frames.max(1) as f64);
        rep.failed = it.failed.len();
    }
    Ok(rep)
}

/// Emission log-likelihoods of every emitter of `set` at every frame: row-major
/// `T × n_emitters` (`f32`, enough for decoding; summed in `f64`).
#[derive(Clone, Debug, PartialEq)]
pub struct EmissionTable {
    n_frames: usize,
    n_emitters: usize,
    data: Vec<f32>,
}

impl EmissionTable {
    /// Evaluates all emitters of `set` on row-major `features` (the set's dimension).
    pub fn compute(set: &HmmSet, features: &[f32]) -> Result<Self> {
        let em = set.emissions(features)?;
        let (t_n, e_n) = (em.n_frames(), set.emitters().len());
        let mut data = Vec::with_capacity(t_n * e_n);
        for t in 0..t_n {
            for e in 0..e_n {
                data.push(em.log_likelihood(t, e) as f32);
            }
        }
        Ok(Self {
            n_frames: t_n,
            n_emitters: e_n,
            data,
        })
    }

    /// Frames.
    pub fn n_frames(&self) -> usize {
        self.n_frames
    }

    /// Emitters.
    pub fn n_emitters(&self) -> usize {
        self.n_emitters
    }

    /// `ln b_e(o_t)`.
    #[inline]
    pub fn get(&self, t: usize, e: usize) -> f64 {
        self.data[t * self.n_emitters + e] as f64
    }
}

/// State-synchronous two-stream emissions `δa ln b^a + δv ln b^v` over cached tables.
pub struct StreamEmissions<'a> {
    audio: &'a EmissionTable,
    visual: Option<&'a EmissionTable>,
    w_audio: f64,
    w_visual: f64,
}

impl<'a> StreamEmissions<'a> {
    /// Audio only (`δv = 0`).
    pub fn audio_only(audio: &'a EmissionTable) -> Self {
        Self {
            audio,
            visual: None,
            w_audio: 1.0,
            w_visual: 0.0,
        }
    }

    /// Both streams with visual exponent `delta_v` (`δa = 1 − δv`, `0 <= δv <= 1`). The tables
    /// must have the same frames and emitters.
    pub fn new(audio: &'a EmissionTable, visual: &'a EmissionTable, delta_v: f64) -> Result<Self> {
        if !(0.0..=1.0).contains(&delta_v) {
            return Err(AvsrError::InvalidParameter(format!(
                "visual stream exponent {delta_v} not in [0, 1]"
            )));
        }
        if audio.n_frames != visual.n_frames {
            return Err(AvsrError::Mismatch {
                what: "frames of the visual stream".into(),
                expected: audio.n_frames,
                got: visual.n_frames,
            });
        }
        if audio.n_emitters != visual.n_emitters {
            return Err(AvsrError::Mismatch {
                what: "emitters of the visual stream".into(),
                expected: audio.n_emitters,
                got: visual.n_emitters,
            });
        }
        Ok(Self {
            audio,
            visual: (delta_v > 0.0).then_some(visual),
            w_audio: 1.0 - delta_v,
            w_visual: delta_v,
        })
    }
}

impl Emissions for StreamEmissions<'_> {
    fn n_frames(&self) -> usize {
        self.audio.n_frames
    }
    fn n_emissions(&self) -> usize {
        self.audio.n_emitters
    }
    #[inline]
    fn log_likelihood(&self, t: usize, e: usize) -> f64 {
        let a = self.w_audio * self.audio.get(t, e);
        match self.visual {
            Some(v) => a + self.w_visual * v.get(t, e),
            None => a,
        }
    }
}
