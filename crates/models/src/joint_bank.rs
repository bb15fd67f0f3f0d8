//! The joint audio-visual emitter bank of the HMM systems (AVPM, AVTM) and their one
//! [`AvStructure`] implementation, over [`JointHmm`].
//!
//! ## The emitter bank
//!
//! Every emitter of both systems is a diagonal GMM over the joint 129-dim vector
//! `[a (39) ; v (90)]`. With diagonal covariances a joint component factorises,
//! `w_k N(a; μ_ak, Σ_ak) N(v; μ_vk, Σ_vk)`, so during inversion (where the audio is fixed) the
//! audio factor of every component is computed once per utterance ([`AudioLl`]) and only the
//! 90-dim visual factor is re-evaluated at each iteration. [`JointBank`] stores both factors in
//! the crate's one packed Gaussian layout ([`crate::packed`]).

use crate::data::{AvUtterance, AUDIO_DIM, JOINT_DIM, VISUAL_DIM};
use crate::error::{ModelError, Result};
use crate::packed::{padded, Packed};
use crate::structure::AvStructure;
use mouthsync_hmm::{log_sum_exp, DiagGmm, StateGraph, NEGLIGIBLE_LOG_RATIO};

const VISUAL_PAD: usize = padded(VISUAL_DIM);

/// Audio log-likelihoods `ln w_k + ln N(a_t; μ_ak, Σ_ak)` of every component of a
/// [`JointBank`] for every frame of one utterance (the audio cache of inversion).
#[derive(Clone, Debug)]
pub struct AudioLl {
    n_frames: usize,
    n_comp: usize,
    data: Vec<f64>,
}

impl AudioLl {
    /// Number of frames.
    pub fn n_frames(&self) -> usize {
        self.n_frames
    }
}

/// The joint GMM emitters of a model in the factorised form inversion needs (see module docs).
#[derive(Clone, Debug)]
pub struct JointBank {
    /// The audio factors `w_k N(a; μ_ak, Σ_ak)`, one set per emitter.
    audio: Packed,
    /// The visual factors `N(v; μ_vk, Σ_vk)` (weights in the audio factor), one set per emitter.
    visual: Packed,
    global_mean: Vec<f64>,
}

impl JointBank {
    /// Builds the bank from joint 129-dim GMMs; `occupancy` (one per GMM, may be empty) weights
    /// each emitter in the global visual mean (uniform if empty or all zero).
    pub fn new(gmms: &[&DiagGmm], occupancy: &[f64]) -> Result<Self> {
        if gmms.is_empty() {
            return Err(ModelError::Invalid("model without emitters".into()));
        }
        for (e, g) in gmms.iter().enumerate() {
            if g.dim() != JOINT_DIM {
                return Err(ModelError::Invalid(format!(
                    "emitter {e} has dimension {}, expected {JOINT_DIM}",
                    g.dim()
                )));
            }
        }
        let use_occ = occupancy.len() == gmms.len()
            && occupancy.iter().all(|o| o.is_finite() && *o >= 0.0)
            && occupancy.iter().sum::<f64>() > 0.0;
        let mut global_mean = vec![0.0; VISUAL_DIM];
        let mut total_w = 0.0;
        for (e, g) in gmms.iter().enumerate() {
            let occ = if use_occ { occupancy[e] } else { 1.0 };
            for (c, &w) in g.weights().iter().enumerate() {
                for (o, &m) in global_mean.iter_mut().zip(&g.mean(c)[AUDIO_DIM..]) {
                    *o += occ * w * m;
                }
            }
            total_w += occ;
        }
        global_mean.iter_mut().for_each(|m| *m /= total_w);
        let sets = || gmms.iter().map(|&g| Some(g));
        Ok(JointBank {
            audio: Packed::new(sets(), 0..AUDIO_DIM, true),
            visual: Packed::new(sets(), AUDIO_DIM..JOINT_DIM, false),
            global_mean,
        })
    }

    /// Number of emitters.
    pub fn n_emitters(&self) -> usize {
        self.audio.n_sets()
    }

    /// Replaces the global visual mean (90 finite values).
    pub fn set_global_mean(&mut self, mean: &[f64]) -> Result<()> {
        if mean.len() != VISUAL_DIM || mean.iter().any(|m| !m.is_finite()) {
            return Err(ModelError::Invalid("global visual mean".into()));
        }
        self.global_mean = mean.to_vec();
        Ok(())
    }

    /// Occupancy-weighted mean of the visual means of all components.
    pub fn global_mean(&self) -> &[f64] {
        &self.global_mean
    }

    /// Audio factor of every component at every frame. Frames past the end of `audio` (a
    /// contract violation) get `-inf`.
    pub fn audio_cache(&self, audio: &[f32], n_frames: usize) -> AudioLl {
        let nc = self.audio.n_components();
        let avail = n_frames.min(audio.len() / AUDIO_DIM);
        let mut data = vec![f64::NEG_INFINITY; n_frames * nc];
        let mut x = Vec::new();
        for t in 0..avail {
            self.audio
                .pad_into(&audio[t * AUDIO_DIM..(t + 1) * AUDIO_DIM], &mut x);
            let row = &mut data[t * nc..(t + 1) * nc];
            for (k, o) in row.iter_mut().enumerate() {
                *o = self.audio.component_ll(k, &x);
            }
        }
        AudioLl {
            n_frames,
            n_comp: nc,
            data,
        }
    }

    #[inline]
    fn pad_visual(visual: &[f64]) -> [f64; VISUAL_PAD] {
        let mut v = [0.0f64; VISUAL_PAD];
        for (o, &x) in v.iter_mut().zip(visual) {
            *o = x;
        }
        v
    }

    #[inline]
    fn comp_ll(&self, cache: &AudioLl, t: usize, k: usize, v: &[f64; VISUAL_PAD]) -> f64 {
        let a = cache.data[t * cache.n_comp + k];
        if a == f64::NEG_INFINITY {
            return a;
        }
        a + self.visual.konst(k) - 0.5 * self.visual.quad(k, v)
    }

    fn cache_ok(&self, cache: &AudioLl, t: usize) -> bool {
        cache.n_comp == self.audio.n_components() && t < cache.n_frames
    }

    /// `ln Σ_k w_k N(a_t) N(v)` of every emitter into `out` (see [`crate::AvStructure`]).
    pub fn log_emissions(&self, cache: &AudioLl, t: usize, visual: &[f64], out: &mut [f64]) {
        if !self.cache_ok(cache, t) {
            out.iter_mut().for_each(|o| *o = f64::NEG_INFINITY);
            return;
        }
        let v = Self::pad_visual(visual);
        let mut buf = [0.0f64; 16];
        for (e, o) in out.iter_mut().enumerate().take(self.n_emitters()) {
            let comps = self.audio.components(e);
            if comps.len() <= buf.len() {
                let lls = &mut buf[..comps.len()];
                for (l, k) in lls.iter_mut().zip(comps) {
                    *l = self.comp_ll(cache, t, k, &v);
                }
                *o = log_sum_exp(lls);
            } else {
                let ls: Vec<f64> = comps.map(|k| self.comp_ll(cache, t, k, &v)).collect();
                *o = log_sum_exp(&ls);
            }
        }
    }

    /// Eq. 8 statistics of emitter `e` at frame `t` (see [`crate::AvStructure`]).
    #[allow(clippy::too_many_arguments)]
    pub fn accumulate_visual(
        &self,
        cache: &AudioLl,
        t: usize,
        e: usize,
        visual: &[f64],
        gamma: f64,
        num: &mut [f64],
        den: &mut [f64],
    ) {
        if !self.stats_ok(cache, t, e, gamma) {
            return;
        }
        let v = Self::pad_visual(visual);
        let comps = self.audio.components(e);
        let ls: Vec<f64> = comps
            .clone()
            .map(|k| self.comp_ll(cache, t, k, &v))
            .collect();
        self.add_responsibilities(comps, &ls, gamma, num, den);
    }

    fn stats_ok(&self, cache: &AudioLl, t: usize, e: usize, gamma: f64) -> bool {
        e < self.n_emitters() && self.cache_ok(cache, t) && gamma > 0.0 && gamma.is_finite()
    }

    /// Adds `γ r_k Σ_k⁻¹ μ_k` and `γ r_k Σ_k⁻¹` of the visual factors of components `comps`,
    /// with responsibilities `r_k` from their log-likelihoods `ls`.
    fn add_responsibilities(
        &self,
        comps: std::ops::Range<usize>,
        ls: &[f64],
        gamma: f64,
        num: &mut [f64],
        den: &mut [f64],
    ) {
        let total = log_sum_exp(ls);
        if total == f64::NEG_INFINITY {
            return;
        }
        let nd = VISUAL_DIM.min(num.len()).min(den.len());
        for (k, &l) in comps.zip(ls) {
            if l - total < NEGLIGIBLE_LOG_RATIO {
                continue;
            }
            let w = gamma * (l - total).exp();
            if w > 0.0 {
                self.visual
                    .add_precision_weighted(k, w, &mut num[..nd], &mut den[..nd]);
            }
        }
    }

    /// Audio-only (visual marginalised) log-likelihood `ln Σ_k w_k N(a_t; μ_ak, Σ_ak)` of every
    /// emitter into `out`.
    pub fn audio_log_emissions(&self, cache: &AudioLl, t: usize, out: &mut [f64]) {
        if !self.cache_ok(cache, t) {
            out.iter_mut().for_each(|o| *o = f64::NEG_INFINITY);
            return;
        }
        let row = &cache.data[t * cache.n_comp..(t + 1) * cache.n_comp];
        for (e, o) in out.iter_mut().enumerate().take(self.n_emitters()) {
            *o = log_sum_exp(&row[self.audio.components(e)]);
        }
    }

    /// Like [`JointBank::accumulate_visual`] with responsibilities from the audio only.
    pub fn accumulate_visual_audio(
        &self,
        cache: &AudioLl,
        t: usize,
        e: usize,
        gamma: f64,
        num: &mut [f64],
        den: &mut [f64],
    ) {
        if !self.stats_ok(cache, t, e, gamma) {
            return;
        }
        let row = &cache.data[t * cache.n_comp..(t + 1) * cache.n_comp];
        let comps = self.audio.components(e);
        self.add_responsibilities(comps.clone(), &row[comps], gamma, num, den);
    }

    /// The visual estimate from the audio alone: state posteriors of forward–backward on the
    /// audio marginals over `graph`, then the precision-weighted posterior mean of the visual
    /// means (one eq. 8 step with `v` marginalised). A good starting point for inversion when
    /// the visual Gaussians are sharp. Row-major `T × 90`, from the utterance's cache
    /// (`n_frames` of it).
    pub fn audio_only_visual_cached(
        &self,
        graph: &StateGraph,
        cache: &AudioLl,
        n_frames: usize,
        beam: Option<f64>,
    ) -> Result<Vec<f64>> {
        if cache.n_frames() != n_frames {
            return Err(ModelError::Invalid(format!(
                "audio cache of {} frames for {n_frames}",
                cache.n_frames()
            )));
        }
        crate::invert::posterior_visual_mean(
            graph,
            n_frames,
            self.n_emitters(),
            beam,
            &|t, out| self.audio_log_emissions(cache, t, out),
            &|t, e, g, num, den| self.accumulate_visual_audio(cache, t, e, g, num, den),
            &self.global_mean,
        )
    }
}

/// An HMM system (AVPM, AVTM): a decoding graph over the emitters of a [`JointBank`], and
/// which emitter labels every training frame. The graph and the bank make it an
/// [`AvStructure`] (the one implementation below); the labels are what the network-mean visual
/// family is fitted on ([`crate::net_hmm`]).
pub trait JointHmm: Sync {
    /// The decoding network.
    fn graph(&self) -> &StateGraph;
    /// The joint emitters the graph's states point at.
    fn bank(&self) -> &JointBank;
    /// The emitter (graph emission index) of every frame's labelled phone state; `None` where
    /// the label's model is not in the network.
    fn label_emitters(&self, u: &AvUtterance) -> Vec<Option<u32>>;
}

impl<H: JointHmm> AvStructure for H {
    type AudioCache = AudioLl;

    fn graph(&self) -> &StateGraph {
        JointHmm::graph(self)
    }

    fn n_emitters(&self) -> usize {
        self.bank().n_emitters()
    }

    fn audio_cache(&self, audio: &[f32], n_frames: usize) -> AudioLl {
        self.bank().audio_cache(audio, n_frames)
    }

    fn log_emissions(&self, cache: &AudioLl, t: usize, visual: &[f64], out: &mut [f64]) {
        self.bank().log_emissions(cache, t, visual, out)
    }

    fn accumulate_visual(
        &self,
        cache: &AudioLl,
        t: usize,
        e: usize,
        visual: &[f64],
        gamma: f64,
        num: &mut [f64],
        den: &mut [f64],
    ) {
        self.bank()
            .accumulate_visual(cache, t, e, visual, gamma, num, den)
    }

    fn visual_global_mean(&self) -> Vec<f64> {
        self.bank().global_mean().to_vec()
    }

    fn audio_only_visual_cached(
        &self,
        cache: &AudioLl,
        n_frames: usize,
        beam: Option<f64>,
    ) -> Result<Vec<f64>> {
        self.bank()
            .audio_only_visual_cached(JointHmm::graph(self), cache, n_frames, beam)
    }
}
