//! The joint audio-visual emitter bank of the HMM systems (AVPM, AVTM) and their one
//! [`AvStructure`](crate::structure::AvStructure) implementation.
//!
//! ## The emitter bank
//!
//! Every emitter of both systems is a diagonal GMM over the joint 129-dim vector
//! `[a (39) ; v (90)]`. With diagonal covariances a joint component factorises,
//! `w_k N(a; μ_ak, Σ_ak) N(v; μ_vk, Σ_vk)`, so during inversion (where the audio is fixed) the
//! audio factor of every component is computed once per utterance ([`AudioLl`]) and only the
//! 90-dim visual factor is re-evaluated at each iteration. [`JointBank`] stores both factors in
//! padded, contiguous `f64` arrays (8 independent accumulators per quadratic form so that the
//! compiler vectorises the loop).

use crate::data::{AUDIO_DIM, JOINT_DIM, VISUAL_DIM};
use crate::error::{ModelError, Result};
use mouthsync_hmm::{
    log_sum_exp, sum_exp_above, DiagGmm, StateGraph, LN_2PI, NEGLIGIBLE_LOG_RATIO,
};

const AUDIO_PAD: usize = 40;
const VISUAL_PAD: usize = 96;
/// SIMD lane width the padded Gaussian layouts use.
pub(crate) const LANES: usize = 8;

/// `Σ (x − μ)² / σ²` over lanes of [`LANES`] (the inputs padded to a multiple of it).
#[inline]
pub(crate) fn quad(x: &[f64], mu: &[f64], iv: &[f64]) -> f64 {
    let mut acc = [0.0f64; LANES];
    for ((xc, mc), ic) in x
        .chunks_exact(LANES)
        .zip(mu.chunks_exact(LANES))
        .zip(iv.chunks_exact(LANES))
    {
        for j in 0..LANES {
            let d = xc[j] - mc[j];
            acc[j] += d * d * ic[j];
        }
    }
    acc.iter().sum()
}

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
    comp_start: Vec<usize>,
    audio_mu: Vec<f64>,
    audio_iv: Vec<f64>,
    audio_konst: Vec<f64>,
    vis_mu: Vec<f64>,
    vis_iv: Vec<f64>,
    vis_ivmu: Vec<f64>,
    vis_konst: Vec<f64>,
    global_mean: Vec<f64>,
}

impl JointBank {
    /// Builds the bank from joint 129-dim GMMs; `occupancy` (one per GMM, may be empty) weights
    /// each emitter in the global visual mean (uniform if empty or all zero).
    pub fn new(gmms: &[&DiagGmm], occupancy: &[f64]) -> Result<Self> {
        if gmms.is_empty() {
            return Err(ModelError::Invalid("model without emitters".into()));
        }
        let mut b = JointBank {
            comp_start: vec![0],
            audio_mu: Vec::new(),
            audio_iv: Vec::new(),
            audio_konst: Vec::new(),
            vis_mu: Vec::new(),
            vis_iv: Vec::new(),
            vis_ivmu: Vec::new(),
            vis_konst: Vec::new(),
            global_mean: vec![0.0; VISUAL_DIM],
        };
        let use_occ = occupancy.len() == gmms.len()
            && occupancy.iter().all(|o| o.is_finite() && *o >= 0.0)
            && occupancy.iter().sum::<f64>() > 0.0;
        let mut total_w = 0.0;
        for (e, g) in gmms.iter().enumerate() {
            if g.dim() != JOINT_DIM {
                return Err(ModelError::Invalid(format!(
                    "emitter {e} has dimension {}, expected {JOINT_DIM}",
                    g.dim()
                )));
            }
            let occ = if use_occ { occupancy[e] } else { 1.0 };
            for c in 0..g.n_components() {
                let (mu, var) = (g.mean(c), g.var(c));
                let w = g.weights()[c];
                let lw = if w > 0.0 { w.ln() } else { f64::NEG_INFINITY };
                let mut la = 0.0;
                for d in 0..AUDIO_PAD {
                    if d < AUDIO_DIM {
                        b.audio_mu.push(mu[d]);
                        b.audio_iv.push(1.0 / var[d]);
                        la += var[d].ln();
                    } else {
                        b.audio_mu.push(0.0);
                        b.audio_iv.push(0.0);
                    }
                }
                b.audio_konst
                    .push(lw - 0.5 * (AUDIO_DIM as f64 * LN_2PI + la));
                let mut lv = 0.0;
                for d in 0..VISUAL_PAD {
                    if d < VISUAL_DIM {
                        let (m, v) = (mu[AUDIO_DIM + d], var[AUDIO_DIM + d]);
                        b.vis_mu.push(m);
                        b.vis_iv.push(1.0 / v);
                        b.vis_ivmu.push(m / v);
                        lv += v.ln();
                        b.global_mean[d] += occ * w * m;
                    } else {
                        b.vis_mu.push(0.0);
                        b.vis_iv.push(0.0);
                        b.vis_ivmu.push(0.0);
                    }
                }
                b.vis_konst.push(-0.5 * (VISUAL_DIM as f64 * LN_2PI + lv));
            }
            total_w += occ;
            b.comp_start.push(b.audio_konst.len());
        }
        b.global_mean.iter_mut().for_each(|m| *m /= total_w);
        Ok(b)
    }

    /// Number of emitters.
    pub fn n_emitters(&self) -> usize {
        self.comp_start.len() - 1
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
        let nc = self.audio_konst.len();
        let avail = n_frames.min(audio.len() / AUDIO_DIM);
        let mut data = vec![f64::NEG_INFINITY; n_frames * nc];
        let mut x = [0.0f64; AUDIO_PAD];
        for t in 0..avail {
            for (xd, &a) in x.iter_mut().zip(&audio[t * AUDIO_DIM..(t + 1) * AUDIO_DIM]) {
                *xd = a as f64;
            }
            let row = &mut data[t * nc..(t + 1) * nc];
            for (k, o) in row.iter_mut().enumerate() {
                let r = k * AUDIO_PAD..(k + 1) * AUDIO_PAD;
                *o = self.audio_konst[k]
                    - 0.5 * quad(&x, &self.audio_mu[r.clone()], &self.audio_iv[r]);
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
        let r = k * VISUAL_PAD..(k + 1) * VISUAL_PAD;
        a + self.vis_konst[k] - 0.5 * quad(v, &self.vis_mu[r.clone()], &self.vis_iv[r])
    }

    fn cache_ok(&self, cache: &AudioLl, t: usize) -> bool {
        cache.n_comp == self.audio_konst.len() && t < cache.n_frames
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
            let (c0, c1) = (self.comp_start[e], self.comp_start[e + 1]);
            let mut m = f64::NEG_INFINITY;
            if c1 - c0 <= buf.len() {
                for k in c0..c1 {
                    let l = self.comp_ll(cache, t, k, &v);
                    buf[k - c0] = l;
                    m = m.max(l);
                }
                *o = if m == f64::NEG_INFINITY {
                    m
                } else {
                    m + sum_exp_above(&buf[..c1 - c0], m).ln()
                };
            } else {
                let ls: Vec<f64> = (c0..c1).map(|k| self.comp_ll(cache, t, k, &v)).collect();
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
        if e >= self.n_emitters() || !self.cache_ok(cache, t) || gamma <= 0.0 || !gamma.is_finite()
        {
            return;
        }
        let v = Self::pad_visual(visual);
        let (c0, c1) = (self.comp_start[e], self.comp_start[e + 1]);
        let ls: Vec<f64> = (c0..c1).map(|k| self.comp_ll(cache, t, k, &v)).collect();
        let total = log_sum_exp(&ls);
        if total == f64::NEG_INFINITY {
            return;
        }
        let nd = VISUAL_DIM.min(num.len()).min(den.len());
        for (k, l) in (c0..c1).zip(ls) {
            if l - total < NEGLIGIBLE_LOG_RATIO {
                continue;
            }
            let w = gamma * (l - total).exp();
            if w <= 0.0 {
                continue;
            }
            let base = k * VISUAL_PAD;
            let ivmu = &self.vis_ivmu[base..base + nd];
            let iv = &self.vis_iv[base..base + nd];
            for d in 0..nd {
                num[d] += w * ivmu[d];
                den[d] += w * iv[d];
            }
        }
    }
}

impl JointBank {
    /// Audio-only (visual marginalised) log-likelihood `ln Σ_k w_k N(a_t; μ_ak, Σ_ak)` of every
    /// emitter into `out`.
    pub fn audio_log_emissions(&self, cache: &AudioLl, t: usize, out: &mut [f64]) {
        if !self.cache_ok(cache, t) {
            out.iter_mut().for_each(|o| *o = f64::NEG_INFINITY);
            return;
        }
        let row = &cache.data[t * cache.n_comp..(t + 1) * cache.n_comp];
        for (e, o) in out.iter_mut().enumerate().take(self.n_emitters()) {
            *o = log_sum_exp(&row[self.comp_start[e]..self.comp_start[e + 1]]);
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
        if e >= self.n_emitters() || !self.cache_ok(cache, t) || gamma <= 0.0 || !gamma.is_finite()
        {
            return;
        }
        let row = &cache.data[t * cache.n_comp..(t + 1) * cache.n_comp];
        let (c0, c1) = (self.comp_start[e], self.comp_start[e + 1]);
        let total = log_sum_exp(&row[c0..c1]);
        if total == f64::NEG_INFINITY {
            return;
        }
        let nd = VISUAL_DIM.min(num.len()).min(den.len());
        for (k, &l) in row.iter().enumerate().take(c1).skip(c0) {
            if l - total < NEGLIGIBLE_LOG_RATIO {
                continue;
            }
            let w = gamma * (l - total).exp();
            if w <= 0.0 {
                continue;
            }
            let base = k * VISUAL_PAD;
            for d in 0..nd {
                num[d] += w * self.vis_ivmu[base + d];
                den[d] += w * self.vis_iv[base + d];
            }
        }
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

/// The one [`AvStructure`](crate::structure::AvStructure) implementation of the HMM systems
/// (AVPM, AVTM): a decoding graph over the emitters of a [`JointBank`]; `|m| (graph, bank)`
/// names the two parts of `self`.
macro_rules! joint_bank_structure {
    ($ty:ty, |$s:ident| ($graph:expr, $bank:expr)) => {
        impl AvStructure for $ty {
            fn audio_only_visual_cached(
                &self,
                cache: &AudioLl,
                n_frames: usize,
                beam: Option<f64>,
            ) -> Result<Vec<f64>> {
                let $s = self;
                $bank.audio_only_visual_cached($graph, cache, n_frames, beam)
            }

            type AudioCache = AudioLl;

            fn graph(&self) -> &StateGraph {
                let $s = self;
                $graph
            }

            fn n_emitters(&self) -> usize {
                let $s = self;
                $bank.n_emitters()
            }

            fn audio_cache(&self, audio: &[f32], n_frames: usize) -> AudioLl {
                let $s = self;
                $bank.audio_cache(audio, n_frames)
            }

            fn log_emissions(&self, cache: &AudioLl, t: usize, visual: &[f64], out: &mut [f64]) {
                let $s = self;
                $bank.log_emissions(cache, t, visual, out)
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
                let $s = self;
                $bank.accumulate_visual(cache, t, e, visual, gamma, num, den)
            }

            fn visual_global_mean(&self) -> Vec<f64> {
                let $s = self;
                $bank.global_mean().to_vec()
            }
        }
    };
}
pub(crate) use joint_bank_structure;
