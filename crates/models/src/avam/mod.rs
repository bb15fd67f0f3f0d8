//! The audio-visual articulatory model (AVAM, paper Fig. 2b) and its use by DBN inversion.
//!
//! ## The model
//!
//! Per 10 ms frame `t`: the sub-phone state `q_t` (41 phones × 3 states), six articulator
//! variables `A_t = (a^1_t … a^6_t)` (Table I, see [`articulators`]) and two observation streams.
//!
//! * `P(q_t | q_{t−1})`: left-to-right inside a phone, a phone loop with bigram weights at
//!   phone exits ([`cpd::PhoneLoop`]);
//! * `P(a^i_t | a^i_{t−1}, q_t)` for each articulator ([`cpd::ArticulatorCpds`]): articulators
//!   can lag or lead one another and the ordinal lipRounding only moves to adjacent values;
//! * audio: a 5-component diagonal GMM per *full* configuration `A`;
//! * visual, on the visual parents (by default the *visible* articulators lipRounding,
//!   tongueShow, teethShow), one of two streams ([`VisualStream`], part of the structure and
//!   serialised with the model):
//!   - `Mixture` (the paper's Fig. 2b): a 5-component diagonal GMM per visual key with its own
//!     mixture variable;
//!   - `Regression` (the default, dev-tuned): a conditional linear Gaussian on the visual key
//!     *and* the observed audio window, `N(W₀ φ_t + B_c z_t + b_c, diag σ²_c)` ([`regress`]),
//!     so the estimate follows the audio within a configuration instead of being piecewise
//!     constant. The visual GMM sets are still trained (EM's visual stream, and the typical
//!     mouth of a configuration, [`Avam::visual_mean_of`]).
//!
//! GMM sets exist only for configurations with enough (expected) training frames; the others
//! back off to the nearest configuration with a set ([`bank`]); the regression's keys back off
//! by the same rule.
//!
//! ## One engine
//!
//! The DBN is compiled into a sparse product state space over `(q, A)` ([`compile`]), a
//! [`StateGraph`] whose emitters are the configurations; [`Avam`] implements
//! [`AvStructure`], so DBNI is the same `invert` routine as HMMI, run by the same
//! forward–backward. Training ([`train()`]) clamps `q` to the labels with the engine's time
//! windows and runs EM over the hidden articulators.

pub mod articulators;
pub mod bank;
pub mod compile;
pub mod cpd;
pub mod regress;
mod train;

pub use articulators::{ArticulatorMap, Config};
pub use compile::CompileConfig;
pub use cpd::CpdPrior;
pub use regress::{RegressionConfig, VisualRegression, VisualStream};
pub use train::{train, train_sharing};

use crate::clg::Precisions;
use crate::data::{AUDIO_DIM, VISUAL_DIM};
use crate::error::{ModelError, Result};
use crate::packed::Packed;
use crate::structure::AvStructure;
use articulators::{CARDINALITIES, N_ARTICULATORS, N_Q};
use bank::GmmBank;
use compile::ProductGraph;
use cpd::{ArticulatorCpds, PhoneLoop};
use mouthsync_hmm::{forward_backward, EmissionMatrix, EngineOptions, Posteriors, StateGraph};
use serde::{Deserialize, Serialize};
use std::sync::Mutex;

/// Training configuration of the AVAM.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct AvamConfig {
    /// Mixture components of every audio GMM set (paper: 5).
    pub n_mix_audio: usize,
    /// Mixture components of every visual GMM set (paper: 5).
    pub n_mix_visual: usize,
    /// Parent articulators of the visual stream (indices into Table I, ascending): the
    /// visible ones `[3, 4, 5]` (lipRounding, tongueShow, teethShow) in the paper's Fig. 2b.
    pub visual_parents: Vec<usize>,
    /// What the visual stream is given its parents: the paper's GMM with its own mixture
    /// variable, or a conditional linear Gaussian that also depends on the audio window
    /// ([`regress`]). The GMM sets are trained either way (EM uses them, and they give every
    /// configuration its typical mouth, [`Avam::visual_mean_of`]).
    pub visual_stream: VisualStream,
    /// A configuration owns a GMM set if it has at least this many (expected) training frames;
    /// otherwise it backs off ([`bank`]).
    pub min_frames_per_set: f64,
    /// A set gets at most one component per this many frames.
    pub min_frames_per_mix: f64,
    /// EM passes after every mixture split.
    pub split_iterations: usize,
    /// Variance floor as a fraction of the global variance (HTK's 0.01).
    pub variance_floor: f64,
    /// Prior of the articulator CPDs.
    pub cpd_prior: CpdPrior,
    /// Prior strength (frames) of the sub-phone state transitions.
    pub loop_prior_strength: f64,
    /// Sub-phone state transitions below this probability are dropped.
    pub min_loop_prob: f64,
    /// EM iterations with hidden articulators and `q` clamped to the labels (0 = supervised
    /// only).
    pub em_iterations: usize,
    /// Articulators may take the canonical values of labels up to this many runs (sub-phone
    /// state segments) away: the reach of lag and lead during EM.
    pub em_context_runs: usize,
    /// At most this many candidate configurations per run during EM.
    pub em_max_configs: usize,
    /// Beam (nats) of the EM forward–backward (`None`: exact).
    pub em_beam: Option<f64>,
    /// The decoding graph.
    pub compile: CompileConfig,
}

impl Default for AvamConfig {
    fn default() -> Self {
        Self {
            n_mix_audio: 5,
            n_mix_visual: 5,
            visual_parents: articulators::VISIBLE.to_vec(),
            visual_stream: VisualStream::Regression(RegressionConfig::default()),
            min_frames_per_set: 50.0,
            min_frames_per_mix: 20.0,
            split_iterations: 3,
            variance_floor: 0.01,
            cpd_prior: CpdPrior::default(),
            loop_prior_strength: 1.0,
            min_loop_prob: 1e-4,
            em_iterations: 2,
            em_context_runs: 3,
            em_max_configs: 64,
            em_beam: Some(30.0),
            compile: CompileConfig::default(),
        }
    }
}

impl AvamConfig {
    /// The structure of the paper's Fig. 2b: the visual GMM sets hang on the visible
    /// articulators only, with their own mixture variable.
    pub fn paper() -> Self {
        Self {
            visual_stream: VisualStream::Mixture,
            ..Self::default()
        }
    }

    fn validate(&self) -> Result<()> {
        let bad = |m: &str| Err(ModelError::Invalid(format!("AVAM config: {m}")));
        if self.n_mix_audio == 0 || self.n_mix_visual == 0 {
            return bad("mixture counts must be > 0");
        }
        bank::KeySpace::new(bank::Stream::Visual, &self.visual_parents)?;
        if let VisualStream::Regression(r) = &self.visual_stream {
            r.validate()?;
        }
        if !(self.min_frames_per_set.is_finite() && self.min_frames_per_set >= 1.0) {
            return bad("min_frames_per_set must be >= 1");
        }
        if !(self.min_frames_per_mix.is_finite() && self.min_frames_per_mix >= 1.0) {
            return bad("min_frames_per_mix must be >= 1");
        }
        if !(self.variance_floor.is_finite() && self.variance_floor >= 0.0) {
            return bad("variance_floor must be >= 0");
        }
        let p = &self.cpd_prior;
        if !(p.strength.is_finite()
            && p.strength > 0.0
            && p.hold > 0.0
            && p.lead > 0.0
            && p.hold + p.lead < 1.0)
        {
            return bad("cpd_prior needs strength > 0, hold > 0, lead > 0, hold + lead < 1");
        }
        if !(self.loop_prior_strength.is_finite() && self.loop_prior_strength > 0.0) {
            return bad("loop_prior_strength must be > 0");
        }
        if !(self.min_loop_prob.is_finite() && (0.0..0.5).contains(&self.min_loop_prob)) {
            return bad("min_loop_prob must be in [0, 0.5)");
        }
        if self.em_max_configs == 0 {
            return bad("em_max_configs must be > 0");
        }
        for b in [self.em_beam, self.compile.beam].into_iter().flatten() {
            if b.is_nan() || b <= 0.0 {
                return bad("beams must be > 0");
            }
        }
        let c = &self.compile;
        if !(c.min_config_share.is_finite()
            && c.min_config_share >= 0.0
            && c.min_config_frames.is_finite()
            && c.min_arc_prob.is_finite()
            && (0.0..1.0).contains(&c.min_arc_prob)
            && c.max_configs_per_q > 0)
        {
            return bad("compile settings out of range");
        }
        Ok(())
    }
}

/// What training did.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct AvamReport {
    /// Training frames.
    pub n_frames: usize,
    /// Audio GMM sets (configurations with their own set).
    pub n_audio_sets: usize,
    /// Visual GMM sets.
    pub n_visual_sets: usize,
    /// Sets of the CLG visual stream (0 for the paper's mixture stream).
    pub n_regression_sets: usize,
    /// Audio / visual sets after the supervised stage, before EM.
    pub n_audio_sets_supervised: usize,
    pub n_visual_sets_supervised: usize,
    /// Average log-likelihood per frame of every EM iteration (clamped `q`).
    pub em_log_likelihood_per_frame: Vec<f64>,
    /// Expected fraction of frames where at least one articulator is off its canonical value,
    /// per EM iteration (the asynchrony actually used).
    pub off_canonical_fraction: Vec<f64>,
    /// Same, per articulator, in the last EM iteration.
    pub off_canonical_per_articulator: [f64; N_ARTICULATORS],
    /// Phones with no training frame (their states use the canonical configuration).
    pub unseen_phones: Vec<String>,
    /// Decoding graph size.
    pub n_states: usize,
    pub n_arcs: usize,
    pub n_emitters: usize,
    /// Wall-clock training time.
    pub seconds: f64,
}

/// A product graph tied to GMM sets: the part of the model inversion works on.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
struct View {
    graph: StateGraph,
    state_q: Vec<u8>,
    state_config: Vec<u16>,
    /// Configuration of every emitter.
    emitters: Vec<u16>,
    /// Audio slot / visual slot of every emitter.
    emitter_audio: Vec<u32>,
    emitter_visual: Vec<u32>,
    /// Bank set of every audio / visual slot.
    audio_sets: Vec<u32>,
    visual_sets: Vec<u32>,
}

fn slots(sets: impl Iterator<Item = usize>) -> (Vec<u32>, Vec<u32>) {
    let mut of_set: Vec<u32> = Vec::new();
    let mut slot_sets = Vec::new();
    let mut out = Vec::new();
    for s in sets {
        if s >= of_set.len() {
            of_set.resize(s + 1, u32::MAX);
        }
        if of_set[s] == u32::MAX {
            of_set[s] = slot_sets.len() as u32;
            slot_sets.push(s as u32);
        }
        out.push(of_set[s]);
    }
    (out, slot_sets)
}

impl View {
    fn new(pg: ProductGraph, audio: &GmmBank, visual: &VisualSets<'_>) -> Result<Self> {
        let mut a_sets = Vec::with_capacity(pg.emitters.len());
        let mut v_sets = Vec::with_capacity(pg.emitters.len());
        for &c in &pg.emitters {
            let cfg = Config::from_index(c as usize)
                .ok_or_else(|| ModelError::Invalid("bad configuration index".into()))?;
            let a = audio
                .resolve(c as usize)
                .ok_or_else(|| ModelError::Invalid("audio GMM bank is empty".into()))?;
            let v = visual
                .resolve(&cfg)
                .ok_or_else(|| ModelError::Invalid("visual stream has no sets".into()))?;
            a_sets.push(a);
            v_sets.push(v);
        }
        let (emitter_audio, audio_sets) = slots(a_sets.into_iter());
        let (emitter_visual, visual_sets) = slots(v_sets.into_iter());
        Ok(Self {
            graph: pg.builder.build()?,
            state_q: pg.state_q,
            state_config: pg.state_config,
            emitters: pg.emitters,
            emitter_audio,
            emitter_visual,
            audio_sets,
            visual_sets,
        })
    }

    fn validate(&self, audio: &GmmBank, visual: &VisualSets<'_>) -> Result<()> {
        let n = self.graph.n_states();
        let ne = self.emitters.len();
        let ok = self.state_q.len() == n
            && self.state_config.len() == n
            && self.graph.n_emissions() <= ne
            && self.emitter_audio.len() == ne
            && self.emitter_visual.len() == ne
            && self.state_q.iter().all(|&q| (q as usize) < N_Q)
            && self
                .state_config
                .iter()
                .chain(&self.emitters)
                .all(|&c| (c as usize) < articulators::N_CONFIGS)
            && self
                .emitter_audio
                .iter()
                .all(|&s| (s as usize) < self.audio_sets.len())
            && self
                .emitter_visual
                .iter()
                .all(|&s| (s as usize) < self.visual_sets.len())
            && self
                .audio_sets
                .iter()
                .all(|&s| (s as usize) < audio.n_sets())
            && self
                .visual_sets
                .iter()
                .all(|&s| (s as usize) < visual.n_sets());
        if ok {
            Ok(())
        } else {
            Err(ModelError::Invalid("inconsistent AVAM graph tables".into()))
        }
    }
}

/// The sets the visual stream's emitters point at: the GMM bank's, or the regression's.
enum VisualSets<'a> {
    Mixture(&'a GmmBank),
    Regression(&'a VisualRegression),
}

impl VisualSets<'_> {
    fn of<'a>(visual: &'a GmmBank, regression: Option<&'a VisualRegression>) -> VisualSets<'a> {
        match regression {
            Some(r) => VisualSets::Regression(r),
            None => VisualSets::Mixture(visual),
        }
    }
    fn resolve(&self, c: &Config) -> Option<usize> {
        match self {
            VisualSets::Mixture(b) => b.resolve(b.key(c)),
            VisualSets::Regression(r) => r.resolve(r.space().key(c)),
        }
    }
    fn n_sets(&self) -> usize {
        match self {
            VisualSets::Mixture(b) => b.n_sets(),
            VisualSets::Regression(r) => r.n_sets(),
        }
    }
}

/// Serialised form of [`Avam`].
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
struct AvamData {
    config: AvamConfig,
    map: ArticulatorMap,
    cpds: ArticulatorCpds,
    phone_loop: PhoneLoop,
    audio: GmmBank,
    visual: GmmBank,
    /// The CLG visual stream, if the structure has one (then the emitters' visual sets are
    /// its sets, not the GMM bank's).
    regression: Option<VisualRegression>,
    /// Training posterior occupancy of (q, configuration), sparse per q.
    occupancy: Vec<Vec<(u16, f64)>>,
    view: View,
    visual_mean: Vec<f64>,
    visual_min: Vec<f64>,
    visual_max: Vec<f64>,
    report: AvamReport,
}

/// A trained audio-visual articulatory model with its compiled decoding graph.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "AvamData", into = "AvamData")]
pub struct Avam {
    d: AvamData,
    /// Packed copies of the GMM sets for fast evaluation (derived, not serialised).
    ap: Packed,
    vp: Packed,
    /// The regression's sets' Gaussians given their means (derived).
    rp: Option<Precisions>,
}

impl From<Avam> for AvamData {
    fn from(a: Avam) -> Self {
        a.d
    }
}

impl TryFrom<AvamData> for Avam {
    type Error = ModelError;
    fn try_from(d: AvamData) -> Result<Self> {
        d.config.validate()?;
        d.map.validate()?;
        d.cpds.validate()?;
        d.phone_loop.validate()?;
        d.audio.validate(AUDIO_DIM)?;
        d.visual.validate(VISUAL_DIM)?;
        match (&d.config.visual_stream, &d.regression) {
            (VisualStream::Mixture, None) => {}
            (VisualStream::Regression(c), Some(r)) if c == r.config() => {
                r.validate()?;
                if r.space().parents() != *c.parents.as_ref().unwrap_or(&d.config.visual_parents) {
                    return Err(ModelError::Invalid(
                        "AVAM visual regression parents differ from the config".into(),
                    ));
                }
            }
            _ => {
                return Err(ModelError::Invalid(
                    "AVAM visual stream and its parameters disagree".into(),
                ))
            }
        }
        d.view
            .validate(&d.audio, &VisualSets::of(&d.visual, d.regression.as_ref()))?;
        if d.visual_mean.len() != VISUAL_DIM
            || d.visual_min.len() != VISUAL_DIM
            || d.visual_max.len() != VISUAL_DIM
            || d.occupancy.len() != N_Q
        {
            return Err(ModelError::Invalid("AVAM visual statistics".into()));
        }
        let ap = d.audio.packed(AUDIO_DIM);
        let vp = d.visual.packed(VISUAL_DIM);
        let rp = d.regression.as_ref().map(|r| r.tables().precisions());
        Ok(Avam { d, ap, vp, rp })
    }
}

/// Per-utterance cache of an AVAM structure: audio log-likelihoods of every audio slot and,
/// per frame, the visual component responsibilities at the current visual estimate.
pub struct AvamAudioCache {
    n_frames: usize,
    n_audio: usize,
    audio: Vec<f64>,
    vis_offsets: Vec<usize>,
    vis: Vec<Mutex<VisFrame>>,
    /// Shared predictions and window projections of the CLG visual stream.
    reg: Option<crate::clg::RegFeatures>,
}

#[derive(Default)]
struct VisFrame {
    est: Vec<f64>,
    ll: Vec<f64>,
    resp: Vec<f64>,
    /// CLG stream: the means of the graph's visual slots at this frame (`slots × 90`), computed
    /// on first use — the audio-only start needs only the slots in the beam, the joint E-step
    /// all of them, and both share this memo.
    means: Vec<f64>,
    have_mean: Vec<bool>,
}

impl VisFrame {
    /// `μ_j(t)` of graph slot `j` (regression set `s`), memoised.
    fn slot_mean(
        &mut self,
        r: &VisualRegression,
        feats: &crate::clg::RegFeatures,
        n_slots: usize,
        j: usize,
        s: usize,
        t: usize,
    ) -> &[f64] {
        if self.have_mean.len() != n_slots {
            self.have_mean = vec![false; n_slots];
            self.means = vec![0.0; n_slots * VISUAL_DIM];
        }
        let out = &mut self.means[j * VISUAL_DIM..(j + 1) * VISUAL_DIM];
        if !self.have_mean[j] {
            r.mean_into(feats, s, t, out);
            self.have_mean[j] = true;
        }
        out
    }
}

impl AvamAudioCache {
    /// Number of frames.
    pub fn n_frames(&self) -> usize {
        self.n_frames
    }
}

fn audio_cache(view: &View, m: &Avam, audio: &[f32], n_frames: usize) -> AvamAudioCache {
    let n_audio = view.audio_sets.len();
    let mut a = vec![f64::NEG_INFINITY; n_frames * n_audio];
    let (mut x, mut scratch) = (Vec::new(), Vec::new());
    for t in 0..n_frames {
        let Some(row) = audio.get(t * AUDIO_DIM..(t + 1) * AUDIO_DIM) else {
            break; // missing frames stay impossible: the engine reports NoPath
        };
        m.ap.pad_into(row, &mut x);
        for (j, &s) in view.audio_sets.iter().enumerate() {
            let v = m.ap.log_likelihood(s as usize, &x, &mut scratch);
            a[t * n_audio + j] = if v.is_nan() { f64::NEG_INFINITY } else { v };
        }
    }
    let mut vis_offsets = Vec::with_capacity(view.visual_sets.len() + 1);
    let mut off = 0;
    for &s in &view.visual_sets {
        vis_offsets.push(off);
        // A regression set is one Gaussian per frame.
        off += if m.d.regression.is_some() {
            1
        } else {
            m.vp.components(s as usize).len()
        };
    }
    vis_offsets.push(off);
    let reg = m.d.regression.as_ref().map(|r| r.features(audio, n_frames));
    AvamAudioCache {
        n_frames,
        n_audio,
        audio: a,
        vis_offsets,
        vis: (0..n_frames)
            .map(|_| Mutex::new(VisFrame::default()))
            .collect(),
        reg,
    }
}

fn fill_visual(
    view: &View,
    m: &Avam,
    cache: &AvamAudioCache,
    t: usize,
    visual: &[f64],
    f: &mut VisFrame,
) {
    let offs = &cache.vis_offsets;
    let nv = view.visual_sets.len();
    f.est.clear();
    f.est.extend_from_slice(visual);
    f.ll.clear();
    f.ll.resize(nv, f64::NEG_INFINITY);
    f.resp.clear();
    f.resp.resize(offs.last().copied().unwrap_or(0), 0.0);
    if visual.len() != VISUAL_DIM || visual.iter().any(|v| !v.is_finite()) {
        return;
    }
    if let (Some(r), Some(rp), Some(feats)) = (&m.d.regression, &m.rp, &cache.reg) {
        let n_slots = view.visual_sets.len();
        for (j, &s) in view.visual_sets.iter().enumerate() {
            let mu = f.slot_mean(r, feats, n_slots, j, s as usize, t);
            let ll = rp.log_density(s as usize, mu, visual);
            if ll.is_finite() {
                f.ll[j] = ll;
                f.resp[offs[j]] = 1.0;
            }
        }
        return;
    }
    let mut x = Vec::new();
    m.vp.pad_into(visual, &mut x);
    let mut buf = Vec::new();
    for (j, &s) in view.visual_sets.iter().enumerate() {
        let total = m.vp.component_lls(s as usize, &x, &mut buf);
        let r = &mut f.resp[offs[j]..offs[j + 1]];
        if total.is_finite() {
            f.ll[j] = total;
            for (o, &l) in r.iter_mut().zip(&buf) {
                *o = (l - total).exp();
            }
        }
    }
}

fn lock(m: &Mutex<VisFrame>) -> std::sync::MutexGuard<'_, VisFrame> {
    match m.lock() {
        Ok(g) => g,
        Err(p) => p.into_inner(),
    }
}

fn log_emissions(
    view: &View,
    m: &Avam,
    cache: &AvamAudioCache,
    t: usize,
    visual: &[f64],
    out: &mut [f64],
) {
    out.iter_mut().for_each(|o| *o = f64::NEG_INFINITY);
    let Some(mx) = cache.vis.get(t) else { return };
    let mut f = lock(mx);
    fill_visual(view, m, cache, t, visual, &mut f);
    let arow = &cache.audio[t * cache.n_audio..(t + 1) * cache.n_audio];
    for (e, o) in out.iter_mut().enumerate().take(view.emitters.len()) {
        *o = arow[view.emitter_audio[e] as usize] + f.ll[view.emitter_visual[e] as usize];
    }
}

/// Adds `w · Σ_k⁻¹ μ_k` and `w · Σ_k⁻¹` of packed visual component `k` to `num`/`den`.
#[inline]
fn add_component(m: &Avam, k: usize, w: f64, num: &mut [f64], den: &mut [f64]) {
    m.vp.add_precision_weighted(k, w, num, den);
}

/// Adds `w · Σ_j⁻¹ μ_j(t)` and `w · Σ_j⁻¹` of graph slot `j` (regression set `s`) at frame
/// `t` (mean from the frame's memo).
#[allow(clippy::too_many_arguments)]
#[inline]
fn add_regression(
    view: &View,
    m: &Avam,
    cache: &AvamAudioCache,
    j: usize,
    t: usize,
    w: f64,
    num: &mut [f64],
    den: &mut [f64],
) {
    let (Some(r), Some(rp), Some(feats), Some(mx)) =
        (&m.d.regression, &m.rp, &cache.reg, cache.vis.get(t))
    else {
        return;
    };
    let s = view.visual_sets[j] as usize;
    let mut f = lock(mx);
    let mu = f.slot_mean(r, feats, view.visual_sets.len(), j, s, t);
    rp.add_precision_weighted(s, mu, w, num, den);
}

#[allow(clippy::too_many_arguments)]
fn accumulate_visual(
    view: &View,
    m: &Avam,
    cache: &AvamAudioCache,
    t: usize,
    e: usize,
    visual: &[f64],
    gamma: f64,
    num: &mut [f64],
    den: &mut [f64],
) {
    if !(gamma > 0.0 && gamma.is_finite())
        || e >= view.emitters.len()
        || num.len() < VISUAL_DIM
        || den.len() < VISUAL_DIM
    {
        return;
    }
    let j = view.emitter_visual[e] as usize;
    if m.d.regression.is_some() {
        // One Gaussian per set and frame: no responsibilities, the estimate does not matter.
        add_regression(view, m, cache, j, t, gamma, num, den);
        return;
    }
    let Some(mx) = cache.vis.get(t) else { return };
    let mut f = lock(mx);
    if f.est.as_slice() != visual || f.ll.is_empty() {
        fill_visual(view, m, cache, t, visual, &mut f);
    }
    let comps = m.vp.components(view.visual_sets[j] as usize);
    let r = &f.resp[cache.vis_offsets[j]..cache.vis_offsets[j + 1]];
    for (k, &rk) in comps.zip(r) {
        let w = gamma * rk;
        if w > 1e-300 {
            add_component(m, k, w, num, den);
        }
    }
}

/// Per-frame posteriors of every articulator value from engine posteriors.
fn articulator_marginals(view: &View, post: &Posteriors) -> Vec<[Vec<f64>; N_ARTICULATORS]> {
    (0..post.n_frames())
        .map(|t| {
            let mut m: [Vec<f64>; N_ARTICULATORS] =
                std::array::from_fn(|a| vec![0.0; CARDINALITIES[a]]);
            let (states, gammas) = post.frame(t);
            for (&s, &g) in states.iter().zip(gammas) {
                if let Some(c) = view
                    .state_config
                    .get(s as usize)
                    .and_then(|&c| Config::from_index(c as usize))
                {
                    for (a, row) in m.iter_mut().enumerate() {
                        row[c.get(a)] += g;
                    }
                }
            }
            m
        })
        .collect()
}

fn check_inputs(audio: &[f32], visual: &[f64]) -> Result<usize> {
    let n = audio.len() / AUDIO_DIM;
    if n == 0 || audio.len() != n * AUDIO_DIM || visual.len() != n * VISUAL_DIM {
        return Err(ModelError::Invalid(format!(
            "expected T × {AUDIO_DIM} audio and T × {VISUAL_DIM} visual values, got {} and {}",
            audio.len(),
            visual.len()
        )));
    }
    if audio.iter().any(|v| !v.is_finite()) || visual.iter().any(|v| !v.is_finite()) {
        return Err(ModelError::Invalid(
            "non-finite audio or visual value".into(),
        ));
    }
    Ok(n)
}

fn posteriors_of(
    view: &View,
    m: &Avam,
    audio: &[f32],
    visual: &[f64],
    opts: &EngineOptions,
) -> Result<Posteriors> {
    let n = check_inputs(audio, visual)?;
    let cache = audio_cache(view, m, audio, n);
    let ne = view.emitters.len();
    let mut data = vec![0.0; n * ne];
    for t in 0..n {
        log_emissions(
            view,
            m,
            &cache,
            t,
            &visual[t * VISUAL_DIM..(t + 1) * VISUAL_DIM],
            &mut data[t * ne..(t + 1) * ne],
        );
    }
    let em = EmissionMatrix::new(n, ne, data)?;
    Ok(mouthsync_hmm::with_beam_retry(opts, |o| {
        forward_backward(&view.graph, &em, o)
    })?)
}

/// The visual estimate from the audio alone: forward–backward with the visual stream
/// marginalised (audio emissions only), then one eq. 8 step in which each visual component is
/// weighted by its mixture weight (the visual mixture variable is independent of the audio given
/// the articulators). Row-major `T × 90`, with the posteriors.
fn audio_only_analysis(
    view: &View,
    m: &Avam,
    audio: &[f32],
    n_frames: usize,
    beam: Option<f64>,
) -> Result<(Posteriors, Vec<f64>)> {
    if n_frames == 0 || audio.len() != n_frames * AUDIO_DIM {
        return Err(ModelError::Invalid(format!(
            "audio has {} values, expected {n_frames} × {AUDIO_DIM}",
            audio.len()
        )));
    }
    if audio.iter().any(|v| !v.is_finite()) {
        return Err(ModelError::Invalid("non-finite audio value".into()));
    }
    let cache = audio_cache(view, m, audio, n_frames);
    audio_only_from_cache(view, m, &cache, beam)
}

/// [`audio_only_analysis`] from the utterance's cache.
fn audio_only_from_cache(
    view: &View,
    m: &Avam,
    cache: &AvamAudioCache,
    beam: Option<f64>,
) -> Result<(Posteriors, Vec<f64>)> {
    let n_frames = cache.n_frames;
    let ne = view.emitters.len();
    let mut data = vec![0.0; n_frames * ne];
    for t in 0..n_frames {
        let arow = &cache.audio[t * cache.n_audio..(t + 1) * cache.n_audio];
        for e in 0..ne {
            data[t * ne + e] = arow[view.emitter_audio[e] as usize];
        }
    }
    let em = EmissionMatrix::new(n_frames, ne, data)?;
    let post = mouthsync_hmm::with_beam_retry(&EngineOptions { beam }, |o| {
        forward_backward(&view.graph, &em, o)
    })?;
    let nv = view.visual_sets.len();
    let mut gv = vec![0.0; nv];
    let mut out = Vec::with_capacity(n_frames * VISUAL_DIM);
    let (mut num, mut den) = (vec![0.0; VISUAL_DIM], vec![0.0; VISUAL_DIM]);
    for t in 0..n_frames {
        let (states, gammas) = post.frame(t);
        for (&s, &g) in states.iter().zip(gammas) {
            let e = view.graph.emission(s as usize);
            gv[view.emitter_visual[e] as usize] += g;
        }
        num.iter_mut().for_each(|x| *x = 0.0);
        den.iter_mut().for_each(|x| *x = 0.0);
        for (j, g) in gv.iter_mut().enumerate() {
            if *g > 1e-12 {
                let set = view.visual_sets[j] as usize;
                if m.d.regression.is_some() {
                    add_regression(view, m, cache, j, t, *g, &mut num, &mut den);
                } else if let Some(gm) = m.d.visual.set(set) {
                    for (k, &w) in m.vp.components(set).zip(gm.weights()) {
                        add_component(m, k, *g * w, &mut num, &mut den);
                    }
                }
            }
            *g = 0.0;
        }
        for dd in 0..VISUAL_DIM {
            out.push(if den[dd] > 0.0 {
                num[dd] / den[dd]
            } else {
                m.d.visual_mean[dd]
            });
        }
    }
    Ok((post, out))
}

impl Avam {
    /// The training configuration.
    pub fn config(&self) -> &AvamConfig {
        &self.d.config
    }
    /// The phone-state → articulator mapping.
    pub fn mapping(&self) -> &ArticulatorMap {
        &self.d.map
    }
    /// The articulator CPDs.
    pub fn cpds(&self) -> &ArticulatorCpds {
        &self.d.cpds
    }
    /// The sub-phone state dynamics.
    pub fn phone_loop(&self) -> &PhoneLoop {
        &self.d.phone_loop
    }
    /// The audio GMM sets (keyed by full configuration).
    pub fn audio_bank(&self) -> &GmmBank {
        &self.d.audio
    }
    /// The visual GMM sets (keyed by visible configuration).
    pub fn visual_bank(&self) -> &GmmBank {
        &self.d.visual
    }
    /// The CLG visual stream, if the model's structure has one.
    pub fn visual_regression(&self) -> Option<&VisualRegression> {
        self.d.regression.as_ref()
    }
    /// What training did.
    pub fn report(&self) -> &AvamReport {
        &self.d.report
    }
    /// Per-dimension minimum and maximum of the training visual parameters (the PNME
    /// normalisation of eq. 9).
    pub fn visual_range(&self) -> (&[f64], &[f64]) {
        (&self.d.visual_min, &self.d.visual_max)
    }
    /// Engine options recommended for inversion with [`Avam::graph`] (its beam).
    pub fn engine_options(&self) -> EngineOptions {
        EngineOptions {
            beam: self.d.config.compile.beam,
        }
    }
    /// `(q, configuration)` of decoding-graph state `s`.
    pub fn state(&self, s: usize) -> Option<(usize, Config)> {
        let q = *self.d.view.state_q.get(s)? as usize;
        let c = Config::from_index(*self.d.view.state_config.get(s)? as usize)?;
        Some((q, c))
    }
    /// Configuration of emitter `e`.
    pub fn emitter_config(&self, e: usize) -> Option<Config> {
        Config::from_index(*self.d.view.emitters.get(e)? as usize)
    }
    /// The configurations the decoding graph keeps for `q`.
    pub fn configs_of(&self, q: usize) -> Vec<Config> {
        let v = &self.d.view;
        (0..v.state_q.len())
            .filter(|&s| v.state_q[s] as usize == q)
            .filter_map(|s| Config::from_index(v.state_config[s] as usize))
            .collect()
    }
    /// Mean of the visual GMM used by a configuration (the mixture's weighted mean).
    pub fn visual_mean_of(&self, config: &Config) -> Option<Vec<f64>> {
        let g = self.d.visual.gmm(self.d.visual.key(config))?;
        let mut m = vec![0.0; VISUAL_DIM];
        for (k, &w) in g.weights().iter().enumerate() {
            for (o, &x) in m.iter_mut().zip(g.mean(k)) {
                *o += w * x;
            }
        }
        Some(m)
    }

    /// Engine posteriors over the decoding graph for audio (`T × 39`) and a visual estimate
    /// (`T × 90`); with the model's beam, retried exactly if the beam loses every path.
    pub fn posteriors(&self, audio: &[f32], visual: &[f64]) -> Result<Posteriors> {
        posteriors_of(&self.d.view, self, audio, visual, &self.engine_options())
    }

    /// Per-frame posterior of every value of every articulator (`[voicing, velum, manner,
    /// lipRounding, tongueShow, teethShow]`, values in Table I order, each summing to 1) given
    /// the audio and a visual estimate (e.g. the DBNI result).
    pub fn articulator_posteriors(
        &self,
        audio: &[f32],
        visual_estimate: &[f64],
    ) -> Result<Vec<[Vec<f64>; N_ARTICULATORS]>> {
        let post = self.posteriors(audio, visual_estimate)?;
        Ok(articulator_marginals(&self.d.view, &post))
    }

    /// One pass for lip sync: the posteriors over the decoding graph given the audio alone
    /// (beam retried exactly if it loses every path) and the visual estimate made from them —
    /// the DBNI result of the audio-only start with no re-estimation.
    pub fn audio_only_analysis(
        &self,
        audio: &[f32],
        beam: Option<f64>,
    ) -> Result<(Posteriors, Vec<f64>)> {
        audio_only_analysis(&self.d.view, self, audio, audio.len() / AUDIO_DIM, beam)
    }

    /// Recompiles the decoding graph with other settings (graph size against speed), from the
    /// training posteriors stored in the model; no retraining.
    pub fn recompile(&mut self, cfg: &CompileConfig) -> Result<()> {
        let mut c = self.d.config.clone();
        c.compile = cfg.clone();
        c.validate()?;
        let kept = compile::kept_configs(
            &self.d.map,
            &self.d.cpds,
            &self.d.phone_loop,
            &self.d.occupancy,
            cfg,
        );
        let pg =
            compile::compile_decoder(&self.d.map, &self.d.cpds, &self.d.phone_loop, &kept, cfg)?;
        self.d.view = View::new(
            pg,
            &self.d.audio,
            &VisualSets::of(&self.d.visual, self.d.regression.as_ref()),
        )?;
        self.d.config = c;
        self.d.report.n_states = self.d.view.graph.n_states();
        self.d.report.n_arcs = self.d.view.graph.n_arcs();
        self.d.report.n_emitters = self.d.view.emitters.len();
        Ok(())
    }

    /// The model with `q` clamped to a label sequence (one `(phone, state)` per frame): a
    /// structure for inversion with known phone states, articulators still hidden (lag/lead
    /// over `context_runs` label runs). Works for any phone, seen in training or not.
    pub fn clamped(&self, states: &[(u16, u8)], context_runs: usize) -> Result<ClampedAvam<'_>> {
        let pg = compile::build_clamped(
            &self.d.map,
            &self.d.cpds,
            states,
            context_runs,
            self.d.config.em_max_configs,
        )?;
        Ok(ClampedAvam {
            model: self,
            view: View::new(
                pg,
                &self.d.audio,
                &VisualSets::of(&self.d.visual, self.d.regression.as_ref()),
            )?,
        })
    }
}

/// The one [`AvStructure`] implementation of an AVAM decoding view, for the free model and the
/// clamped one (`|m| (view, model)` names the parts of `self`), so neither carries a copy.
macro_rules! avam_structure {
    ($ty:ty, |$s:ident| ($view:expr, $model:expr)) => {
        impl AvStructure for $ty {
            fn audio_only_visual_cached(
                &self,
                cache: &AvamAudioCache,
                n_frames: usize,
                beam: Option<f64>,
            ) -> Result<Vec<f64>> {
                let $s = self;
                if cache.n_frames != n_frames {
                    return Err(ModelError::Invalid(format!(
                        "audio cache of {} frames for {n_frames}",
                        cache.n_frames
                    )));
                }
                audio_only_from_cache($view, $model, cache, beam).map(|(_, v)| v)
            }

            type AudioCache = AvamAudioCache;

            fn graph(&self) -> &StateGraph {
                let $s = self;
                &$view.graph
            }

            fn n_emitters(&self) -> usize {
                let $s = self;
                $view.emitters.len()
            }

            fn audio_cache(&self, audio: &[f32], n_frames: usize) -> AvamAudioCache {
                let $s = self;
                audio_cache($view, $model, audio, n_frames)
            }

            fn log_emissions(
                &self,
                cache: &AvamAudioCache,
                t: usize,
                visual: &[f64],
                out: &mut [f64],
            ) {
                let $s = self;
                log_emissions($view, $model, cache, t, visual, out)
            }

            fn accumulate_visual(
                &self,
                cache: &AvamAudioCache,
                t: usize,
                e: usize,
                visual: &[f64],
                gamma: f64,
                num: &mut [f64],
                den: &mut [f64],
            ) {
                let $s = self;
                accumulate_visual($view, $model, cache, t, e, visual, gamma, num, den)
            }

            fn visual_global_mean(&self) -> Vec<f64> {
                let $s = self;
                $model.d.visual_mean.clone()
            }
        }
    };
}

avam_structure!(Avam, |m| (&m.d.view, m));

/// An [`Avam`] with `q` clamped to a label sequence (see [`Avam::clamped`]).
pub struct ClampedAvam<'a> {
    model: &'a Avam,
    view: View,
}

impl ClampedAvam<'_> {
    /// Engine posteriors (exact) for audio and a visual estimate.
    pub fn posteriors(&self, audio: &[f32], visual: &[f64]) -> Result<Posteriors> {
        posteriors_of(
            &self.view,
            self.model,
            audio,
            visual,
            &EngineOptions::exact(),
        )
    }
    /// Per-frame articulator posteriors (as [`Avam::articulator_posteriors`]).
    pub fn articulator_posteriors(
        &self,
        audio: &[f32],
        visual_estimate: &[f64],
    ) -> Result<Vec<[Vec<f64>; N_ARTICULATORS]>> {
        let post = self.posteriors(audio, visual_estimate)?;
        Ok(articulator_marginals(&self.view, &post))
    }
    /// Audio-only posteriors and visual estimate (as [`Avam::audio_only_analysis`]).
    pub fn audio_only_analysis(
        &self,
        audio: &[f32],
        beam: Option<f64>,
    ) -> Result<(Posteriors, Vec<f64>)> {
        audio_only_analysis(&self.view, self.model, audio, audio.len() / AUDIO_DIM, beam)
    }
    /// `(q, configuration)` of state `s`.
    pub fn state(&self, s: usize) -> Option<(usize, Config)> {
        let q = *self.view.state_q.get(s)? as usize;
        let c = Config::from_index(*self.view.state_config.get(s)? as usize)?;
        Some((q, c))
    }
}

avam_structure!(ClampedAvam<'_>, |m| (&m.view, m.model));
