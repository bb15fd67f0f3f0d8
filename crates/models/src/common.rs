//! Helpers shared by the AVPM and the AVTM: input validation, the joint audio-visual emitter bank
//! used by inversion, phone n-gram statistics, label-based and embedded training, PNME.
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

use crate::data::{AvUtterance, AUDIO_DIM, N_PHONES, STATES_PER_PHONE, VISUAL_DIM};
use crate::error::{ModelError, Result};
use mouthsync_hmm::{
    forward_backward, DiagGmm, EmissionMatrix, EngineOptions, GmmAccumulator, GmmUpdateOptions,
    HmmAccumulator, HmmSet, SegmentSpec, StateGraph, TrainOptions, TrainUtterance, UtteranceSpec,
    VarianceFloor, LN_2PI,
};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

/// Dimension of the joint audio-visual vector (audio first).
pub const JOINT_DIM: usize = AUDIO_DIM + VISUAL_DIM;

/// The utterance-boundary symbol of the phone n-grams and of phone contexts (start before the
/// first phone, end after the last). It is one past the last phone id.
pub const BOUNDARY: usize = N_PHONES;

/// Number of n-gram symbols: the 41 phones and [`BOUNDARY`].
pub const N_SYMBOLS: usize = N_PHONES + 1;

const AUDIO_PAD: usize = 40;
const VISUAL_PAD: usize = 96;
/// SIMD lane width the padded Gaussian layouts use.
pub(crate) const LANES: usize = 8;

// ------------------------------------------------------------------------------------------
// Validation
// ------------------------------------------------------------------------------------------

/// Checks the shapes, finiteness and labels of a training utterance.
pub fn validate_utterance(u: &AvUtterance) -> Result<()> {
    let bad = |msg: String| ModelError::BadUtterance {
        id: u.id.clone(),
        msg,
    };
    if u.n_frames == 0 {
        return Err(bad("zero frames".into()));
    }
    if u.audio.len() != u.n_frames * AUDIO_DIM {
        return Err(bad(format!(
            "audio has {} values, expected {} × {AUDIO_DIM}",
            u.audio.len(),
            u.n_frames
        )));
    }
    if u.visual.len() != u.n_frames * VISUAL_DIM {
        return Err(bad(format!(
            "visual has {} values, expected {} × {VISUAL_DIM}",
            u.visual.len(),
            u.n_frames
        )));
    }
    if u.states.len() != u.n_frames {
        return Err(bad(format!(
            "{} state labels for {} frames",
            u.states.len(),
            u.n_frames
        )));
    }
    if let Some(i) = u.audio.iter().position(|v| !v.is_finite()) {
        return Err(bad(format!(
            "non-finite audio at frame {} dim {}",
            i / AUDIO_DIM,
            i % AUDIO_DIM
        )));
    }
    if let Some(i) = u.visual.iter().position(|v| !v.is_finite()) {
        return Err(bad(format!(
            "non-finite visual parameter at frame {} dim {}",
            i / VISUAL_DIM,
            i % VISUAL_DIM
        )));
    }
    if let Some(t) = u
        .states
        .iter()
        .position(|&(p, s)| p as usize >= N_PHONES || s as usize >= STATES_PER_PHONE)
    {
        return Err(bad(format!(
            "label {:?} at frame {t} is not a (phone < {N_PHONES}, state < {STATES_PER_PHONE})",
            u.states[t]
        )));
    }
    Ok(())
}

/// Validates a training corpus (non-empty, every utterance well formed).
pub fn validate_corpus(utts: &[AvUtterance]) -> Result<()> {
    if utts.is_empty() {
        return Err(ModelError::NoData("no training utterances".into()));
    }
    utts.iter().try_for_each(validate_utterance)
}

/// Checks an audio matrix given to inversion.
pub fn validate_audio(audio: &[f32], n_frames: usize) -> Result<()> {
    if n_frames == 0 {
        return Err(ModelError::Invalid("inversion of zero frames".into()));
    }
    if audio.len() != n_frames * AUDIO_DIM {
        return Err(ModelError::Invalid(format!(
            "audio has {} values, expected {n_frames} × {AUDIO_DIM}",
            audio.len()
        )));
    }
    if let Some(i) = audio.iter().position(|v| !v.is_finite()) {
        return Err(ModelError::Invalid(format!(
            "non-finite audio value at frame {} dim {}",
            i / AUDIO_DIM,
            i % AUDIO_DIM
        )));
    }
    Ok(())
}

/// Writes the joint vector of frame `t` into `out` (129 values).
#[inline]
pub fn joint_row(u: &AvUtterance, t: usize, out: &mut [f32; JOINT_DIM]) {
    out[..AUDIO_DIM].copy_from_slice(u.audio_row(t));
    out[AUDIO_DIM..].copy_from_slice(u.visual_row(t));
}

/// Row-major `T × 129` joint feature matrix of an utterance.
pub fn joint_features(u: &AvUtterance) -> Vec<f32> {
    let mut out = Vec::with_capacity(u.n_frames * JOINT_DIM);
    for t in 0..u.n_frames {
        out.extend_from_slice(u.audio_row(t));
        out.extend_from_slice(u.visual_row(t));
    }
    out
}

// ------------------------------------------------------------------------------------------
// Emitter bank
// ------------------------------------------------------------------------------------------

/// Log-ratios below this are dropped from sums of probabilities: `e^-40 ≈ 4e-18`, below the
/// rounding of a sum whose largest term is 1 (and it spares `exp` its slow underflow path).
const NEGLIGIBLE: f64 = -40.0;

/// `Σ exp(x − m)` over the terms within [`NEGLIGIBLE`] of `m` (`m` the maximum).
#[inline]
fn sum_exp_above(xs: &[f64], m: f64) -> f64 {
    xs.iter()
        .filter(|&&x| x - m >= NEGLIGIBLE)
        .map(|&x| (x - m).exp())
        .sum()
}

/// `ln Σ exp(x)` (`-inf` if empty or all `-inf`), negligible terms skipped.
#[inline]
fn lse(xs: &[f64]) -> f64 {
    let m = xs.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    if m == f64::NEG_INFINITY {
        return m;
    }
    m + sum_exp_above(xs, m).ln()
}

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
                *o = lse(&ls);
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
        let total = lse(&ls);
        if total == f64::NEG_INFINITY {
            return;
        }
        let nd = VISUAL_DIM.min(num.len()).min(den.len());
        for (k, l) in (c0..c1).zip(ls) {
            if l - total < NEGLIGIBLE {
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
            *o = lse(&row[self.comp_start[e]..self.comp_start[e + 1]]);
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
        let total = lse(&row[c0..c1]);
        if total == f64::NEG_INFINITY {
            return;
        }
        let nd = VISUAL_DIM.min(num.len()).min(den.len());
        for (k, &l) in row.iter().enumerate().take(c1).skip(c0) {
            if l - total < NEGLIGIBLE {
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
        let ne = self.n_emitters();
        if graph.n_emissions() > ne {
            return Err(ModelError::Invalid(
                "graph refers to a missing emitter".into(),
            ));
        }
        let mut em = vec![0.0; n_frames * ne];
        for t in 0..n_frames {
            self.audio_log_emissions(cache, t, &mut em[t * ne..(t + 1) * ne]);
        }
        let m = EmissionMatrix::new(n_frames, ne, em)?;
        let post = match forward_backward(graph, &m, &EngineOptions { beam }) {
            Err(e) if e.is_no_path() && beam.is_some() => {
                forward_backward(graph, &m, &EngineOptions::exact())?
            }
            r => r?,
        };
        let mut out = Vec::with_capacity(n_frames * VISUAL_DIM);
        let mut gsum = vec![0.0; ne];
        let (mut num, mut den) = (vec![0.0; VISUAL_DIM], vec![0.0; VISUAL_DIM]);
        for t in 0..n_frames {
            let (states, gammas) = post.frame(t);
            for (&s, &g) in states.iter().zip(gammas) {
                gsum[graph.emission(s as usize)] += g;
            }
            num.iter_mut().for_each(|x| *x = 0.0);
            den.iter_mut().for_each(|x| *x = 0.0);
            for (e, g) in gsum.iter_mut().enumerate() {
                if *g > 1e-12 {
                    self.accumulate_visual_audio(cache, t, e, *g, &mut num, &mut den);
                }
                *g = 0.0;
            }
            for d in 0..VISUAL_DIM {
                out.push(if den[d] > 1e-300 {
                    num[d] / den[d]
                } else {
                    self.global_mean[d]
                });
            }
        }
        Ok(out)
    }
}

// ------------------------------------------------------------------------------------------
// Phone n-grams
// ------------------------------------------------------------------------------------------

/// Options of the decoding network (phone loop of the AVPM, triphone network of the AVTM).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct NetworkOptions {
    /// Add-k smoothing of the phone bigram `P(next | prev)` (over the phones seen in training
    /// and the utterance end).
    pub add_k: f64,
    /// Strength of the bigram prior of the trigram `P(x | p, r)` (Dirichlet smoothing:
    /// `(c(p,r,x) + k₃ P(x|r)) / (c(p,r) + k₃)`), AVTM only.
    pub trigram_prior: f64,
    /// Grammar scale factor applied to the log n-gram probabilities.
    pub lm_scale: f64,
    /// Log-score added on every phone entry (negative: fewer phones).
    pub insertion_penalty: f64,
}

impl Default for NetworkOptions {
    fn default() -> Self {
        Self {
            add_k: 0.5,
            trigram_prior: 2.0,
            lm_scale: 1.0,
            insertion_penalty: 0.0,
        }
    }
}

impl NetworkOptions {
    /// Rejects non-finite or negative values.
    pub fn validate(&self) -> Result<()> {
        let ok = |v: f64| v.is_finite() && v >= 0.0;
        if !ok(self.add_k) || !ok(self.trigram_prior) || !ok(self.lm_scale) {
            return Err(ModelError::Invalid(format!(
                "network options must be finite and non-negative: {self:?}"
            )));
        }
        if !self.insertion_penalty.is_finite() {
            return Err(ModelError::Invalid(format!(
                "insertion penalty {} is not finite",
                self.insertion_penalty
            )));
        }
        Ok(())
    }
}

/// Phone unigram/bigram/trigram counts of the training labels. Sequences are padded with
/// [`BOUNDARY`] on both sides: `B p₁ … pₙ B`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct PhoneCounts {
    /// Phone instances per phone (`N_PHONES`).
    pub phone: Vec<f64>,
    /// Labelled frames per phone (`N_PHONES`).
    pub frames: Vec<f64>,
    /// `bigram[h * N_SYMBOLS + x]`, `h` may be `BOUNDARY` (start), `x` may be `BOUNDARY` (end).
    pub bigram: Vec<f64>,
    /// `(h1, h2, x)` counts.
    pub trigram: BTreeMap<(u16, u16, u16), f64>,
}

impl PhoneCounts {
    /// Counts the phone sequences (`AvUtterance::phone_sequence`) of a corpus.
    pub fn from_corpus(utts: &[AvUtterance]) -> Self {
        let mut c = PhoneCounts {
            phone: vec![0.0; N_PHONES],
            frames: vec![0.0; N_PHONES],
            bigram: vec![0.0; N_SYMBOLS * N_SYMBOLS],
            trigram: BTreeMap::new(),
        };
        for u in utts {
            let seq = u.phone_sequence();
            let mut sym = Vec::with_capacity(seq.len() + 2);
            sym.push(BOUNDARY);
            for &(p, s, e) in &seq {
                if p < N_PHONES {
                    c.phone[p] += 1.0;
                    c.frames[p] += (e - s) as f64;
                    sym.push(p);
                }
            }
            sym.push(BOUNDARY);
            for w in sym.windows(2) {
                c.bigram[w[0] * N_SYMBOLS + w[1]] += 1.0;
            }
            for w in sym.windows(3) {
                *c.trigram
                    .entry((w[0] as u16, w[1] as u16, w[2] as u16))
                    .or_insert(0.0) += 1.0;
            }
        }
        c
    }

    /// Checks table sizes, symbol ranges and finiteness (e.g. of deserialised counts).
    pub fn validate(&self) -> Result<()> {
        let ok = |v: &f64| v.is_finite() && *v >= 0.0;
        if self.phone.len() != N_PHONES
            || self.frames.len() != N_PHONES
            || self.bigram.len() != N_SYMBOLS * N_SYMBOLS
        {
            return Err(ModelError::Invalid(
                "phone count tables of the wrong size".into(),
            ));
        }
        if !self.phone.iter().all(ok) || !self.frames.iter().all(ok) || !self.bigram.iter().all(ok)
        {
            return Err(ModelError::Invalid(
                "phone counts not finite and non-negative".into(),
            ));
        }
        for (&(a, b, c), v) in &self.trigram {
            if a as usize > BOUNDARY || b as usize >= N_PHONES || c as usize > BOUNDARY || !ok(v) {
                return Err(ModelError::Invalid(format!(
                    "trigram count ({a}, {b}, {c}) = {v}"
                )));
            }
        }
        Ok(())
    }

    /// True if the phone occurs in the training labels.
    pub fn seen(&self, p: usize) -> bool {
        self.phone.get(p).is_some_and(|&c| c > 0.0)
    }

    /// Phones that occur in training, ascending.
    pub fn seen_phones(&self) -> Vec<usize> {
        (0..N_PHONES).filter(|&p| self.seen(p)).collect()
    }

    fn n_targets(&self) -> f64 {
        self.seen_phones().len() as f64 + 1.0
    }

    fn bigram_row(&self, h: usize) -> f64 {
        if h >= N_SYMBOLS {
            return 0.0;
        }
        self.bigram[h * N_SYMBOLS..(h + 1) * N_SYMBOLS].iter().sum()
    }

    /// `P(x | h)` with add-k smoothing over the seen phones and the end symbol; 0 for an unseen
    /// phone `x`.
    pub fn bigram_prob(&self, h: usize, x: usize, add_k: f64) -> f64 {
        if x > BOUNDARY || h > BOUNDARY || (x < N_PHONES && !self.seen(x)) {
            return 0.0;
        }
        let c = self.bigram[h * N_SYMBOLS + x];
        let row = self.bigram_row(h);
        let den = row + add_k * self.n_targets();
        if den <= 0.0 {
            return 1.0 / self.n_targets();
        }
        (c + add_k) / den
    }

    /// `P(x | h1, h2)`, Dirichlet-smoothed towards the bigram `P(x | h2)`.
    pub fn trigram_prob(&self, h1: usize, h2: usize, x: usize, opts: &NetworkOptions) -> f64 {
        let pb = self.bigram_prob(h2, x, opts.add_k);
        if x > BOUNDARY || h1 > BOUNDARY || h2 > BOUNDARY {
            return 0.0;
        }
        let key = |a: usize, b: usize, c: usize| (a as u16, b as u16, c as u16);
        let c = self.trigram.get(&key(h1, h2, x)).copied().unwrap_or(0.0);
        let row: f64 = self
            .trigram
            .range(key(h1, h2, 0)..=key(h1, h2, BOUNDARY))
            .map(|(_, v)| *v)
            .sum();
        let den = row + opts.trigram_prior;
        if den <= 0.0 {
            return pb;
        }
        (c + opts.trigram_prior * pb) / den
    }
}

/// `ln p`, with `-inf` for 0.
#[inline]
pub fn ln_or_neg_inf(p: f64) -> f64 {
    if p > 0.0 {
        p.ln()
    } else {
        f64::NEG_INFINITY
    }
}

// ------------------------------------------------------------------------------------------
// Training helpers
// ------------------------------------------------------------------------------------------

/// Frames `(utterance, frame)` assigned to each emitter.
pub type FrameLists = Vec<Vec<(u32, u32)>>;

/// Mean and ML variance of the listed frames (joint vectors); `None` if the list is empty.
pub fn frames_mean_var(
    utts: &[AvUtterance],
    frames: &[(u32, u32)],
) -> Option<(Vec<f64>, Vec<f64>)> {
    if frames.is_empty() {
        return None;
    }
    let mut row = [0.0f32; JOINT_DIM];
    let mut mean = vec![0.0; JOINT_DIM];
    for &(u, t) in frames {
        joint_row(&utts[u as usize], t as usize, &mut row);
        for (m, &x) in mean.iter_mut().zip(&row) {
            *m += x as f64;
        }
    }
    let n = frames.len() as f64;
    mean.iter_mut().for_each(|m| *m /= n);
    let mut var = vec![0.0; JOINT_DIM];
    for &(u, t) in frames {
        joint_row(&utts[u as usize], t as usize, &mut row);
        for ((v, &m), &x) in var.iter_mut().zip(&mean).zip(&row) {
            let d = x as f64 - m;
            *v += d * d;
        }
    }
    var.iter_mut().for_each(|v| *v /= n);
    Some((mean, var))
}

/// Global mean/variance of all joint frames of a corpus and the variance floor
/// `fraction × global variance`.
pub fn global_stats(
    utts: &[AvUtterance],
    fraction: f64,
) -> Result<(Vec<f64>, Vec<f64>, VarianceFloor)> {
    let parts: Vec<(f64, Vec<f64>, Vec<f64>)> = utts
        .par_iter()
        .map(|u| {
            let mut s = vec![0.0; JOINT_DIM];
            let mut q = vec![0.0; JOINT_DIM];
            let mut row = [0.0f32; JOINT_DIM];
            for t in 0..u.n_frames {
                joint_row(u, t, &mut row);
                for d in 0..JOINT_DIM {
                    let x = row[d] as f64;
                    s[d] += x;
                    q[d] += x * x;
                }
            }
            (u.n_frames as f64, s, q)
        })
        .collect();
    // Two-pass for accuracy: the mean first, then squared deviations.
    let n: f64 = parts.iter().map(|p| p.0).sum();
    if n <= 0.0 {
        return Err(ModelError::NoData("no frames".into()));
    }
    let mut mean = vec![0.0; JOINT_DIM];
    for p in &parts {
        for (m, s) in mean.iter_mut().zip(&p.1) {
            *m += s;
        }
    }
    mean.iter_mut().for_each(|m| *m /= n);
    let dev: Vec<Vec<f64>> = utts
        .par_iter()
        .map(|u| {
            let mut q = vec![0.0; JOINT_DIM];
            let mut row = [0.0f32; JOINT_DIM];
            for t in 0..u.n_frames {
                joint_row(u, t, &mut row);
                for d in 0..JOINT_DIM {
                    let x = row[d] as f64 - mean[d];
                    q[d] += x * x;
                }
            }
            q
        })
        .collect();
    let mut var = vec![0.0; JOINT_DIM];
    for q in &dev {
        for (v, x) in var.iter_mut().zip(q) {
            *v += x;
        }
    }
    var.iter_mut().for_each(|v| *v /= n);
    let floor = VarianceFloor::from_global_variance(&var, fraction)?;
    Ok((mean, var, floor))
}

/// Weights normalised to a fixed point of `w / Σw`, so that rebuilding the mixture (e.g. on
/// deserialisation, which renormalises) reproduces it bit for bit.
pub fn fixed_point_weights(mut w: Vec<f64>) -> Vec<f64> {
    for _ in 0..8 {
        let s: f64 = w.iter().sum();
        if s == 1.0 || s <= 0.0 || !s.is_finite() {
            break;
        }
        let next: Vec<f64> = w.iter().map(|x| x / s).collect();
        if next == w {
            break;
        }
        w = next;
    }
    w
}

/// `g` rebuilt with [`fixed_point_weights`] (a no-op when they already are).
pub fn canonical(g: &DiagGmm) -> Result<DiagGmm> {
    let w = fixed_point_weights(g.weights().to_vec());
    if w == g.weights() {
        return Ok(g.clone());
    }
    Ok(DiagGmm::new(
        g.dim(),
        w,
        g.means().to_vec(),
        g.vars().to_vec(),
    )?)
}

/// Every emitter of a set made [`canonical`].
pub fn canonicalise(set: &mut HmmSet) -> Result<()> {
    for e in 0..set.emitters().len() {
        let g = canonical(&set.emitters()[e])?;
        set.set_emitter(e, g)?;
    }
    Ok(())
}

/// MAP (relevance-factor) combination of an ML re-estimate with a prior mixture of the same
/// shape, per component: `α_k = n_k / (n_k + τ)`, means and second moments interpolated,
/// weights `α_k n_k/N + (1 − α_k) w_k` renormalised, variances floored.
pub fn map_blend(
    ml: &DiagGmm,
    prior: &DiagGmm,
    occ: &[f64],
    tau: f64,
    floor: &VarianceFloor,
) -> Result<DiagGmm> {
    let (n, dim) = (prior.n_components(), prior.dim());
    if ml.n_components() != n || ml.dim() != dim || occ.len() != n {
        return Ok(ml.clone());
    }
    let total: f64 = occ.iter().sum();
    let mut weights = Vec::with_capacity(n);
    let mut means = Vec::with_capacity(n * dim);
    let mut vars = Vec::with_capacity(n * dim);
    for (c, &oc) in occ.iter().enumerate() {
        let a = if oc + tau > 0.0 { oc / (oc + tau) } else { 0.0 };
        let wml = if total > 0.0 { oc / total } else { 0.0 };
        weights.push(a * wml + (1.0 - a) * prior.weights()[c]);
        let (m1, v1, m0, v0) = (ml.mean(c), ml.var(c), prior.mean(c), prior.var(c));
        for d in 0..dim {
            let m = a * m1[d] + (1.0 - a) * m0[d];
            let s2 = a * (v1[d] + m1[d] * m1[d]) + (1.0 - a) * (v0[d] + m0[d] * m0[d]);
            means.push(m);
            let v = s2 - m * m;
            vars.push(floor.apply(d, if v.is_finite() { v } else { v0[d] }));
        }
    }
    if weights.iter().sum::<f64>() <= 0.0 {
        weights = prior.weights().to_vec();
    }
    Ok(DiagGmm::new(
        dim,
        fixed_point_weights(weights),
        means,
        vars,
    )?)
}

/// Fixed-alignment EM of each GMM on its own labelled frames (parallel over emitters,
/// deterministic). With `map = Some((priors, τ))` every update is MAP-blended with the prior
/// (same index). Emitters without frames are left unchanged.
pub fn label_em(
    gmms: &mut [DiagGmm],
    frames: &[Vec<(u32, u32)>],
    utts: &[AvUtterance],
    floor: &VarianceFloor,
    opts: &GmmUpdateOptions,
    iters: usize,
    map: Option<(&[DiagGmm], f64)>,
) -> Result<()> {
    if frames.len() != gmms.len() {
        return Err(ModelError::Invalid(
            "label_em: frame lists / emitters".into(),
        ));
    }
    gmms.par_iter_mut()
        .enumerate()
        .try_for_each(|(e, g)| -> Result<()> {
            let fl = &frames[e];
            if fl.is_empty() {
                return Ok(());
            }
            let mut row = [0.0f32; JOINT_DIM];
            let mut scratch = Vec::new();
            for _ in 0..iters {
                let mut acc = GmmAccumulator::new(g);
                for &(u, t) in fl {
                    joint_row(&utts[u as usize], t as usize, &mut row);
                    acc.add_posterior(g, &row, 1.0, &mut scratch)?;
                }
                acc.update(g, floor, opts)?;
                if let Some((priors, tau)) = map {
                    if let Some(p) = priors.get(e) {
                        *g = map_blend(g, p, acc.component_occupancy(), tau, floor)?;
                    }
                }
            }
            Ok(())
        })
}

/// The training graph of one utterance for embedded re-estimation: one segment per phone
/// instance (model `models[i]`) whose states may occupy the labelled span ± `slack` frames.
pub fn instance_spec(
    seq: &[(usize, usize, usize)],
    models: &[usize],
    n_frames: usize,
    slack: Option<usize>,
) -> UtteranceSpec {
    UtteranceSpec {
        segments: seq
            .iter()
            .zip(models)
            .map(|(&(_, s, e), &m)| SegmentSpec {
                alternatives: vec![vec![m]],
                window: slack.map(|k| (s.saturating_sub(k), (e + k).min(n_frames))),
            })
            .collect(),
    }
}

/// Outcome of one embedded re-estimation pass.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct EmbeddedReport {
    /// Σ log-likelihood of the utterances before the update.
    pub log_likelihood: f64,
    /// Frames accumulated.
    pub frames: usize,
    /// Utterances without a path (skipped).
    pub failed: usize,
}

impl EmbeddedReport {
    /// Log-likelihood per frame.
    pub fn per_frame(&self) -> f64 {
        if self.frames == 0 {
            f64::NEG_INFINITY
        } else {
            self.log_likelihood / self.frames as f64
        }
    }
}

/// Embedded Baum–Welch statistics (HERest E-step) over a corpus, in batches so that only one
/// batch of joint feature matrices lives in memory. Deterministic.
pub fn embedded_accumulate(
    set: &HmmSet,
    utts: &[AvUtterance],
    specs: &[UtteranceSpec],
    opts: &TrainOptions,
) -> Result<HmmAccumulator> {
    const BATCH: usize = 96;
    let mut total = HmmAccumulator::new(set);
    for (bi, (ub, sb)) in utts.chunks(BATCH).zip(specs.chunks(BATCH)).enumerate() {
        let feats: Vec<Vec<f32>> = ub.par_iter().map(joint_features).collect();
        let data: Vec<TrainUtterance<'_, f32>> = feats
            .iter()
            .zip(sb)
            .map(|(f, s)| TrainUtterance {
                features: f,
                spec: s,
            })
            .collect();
        let mut acc = set.accumulate(&data, opts)?;
        acc.failed.iter_mut().for_each(|i| *i += bi * BATCH);
        total.merge(&acc)?;
    }
    Ok(total)
}

// ------------------------------------------------------------------------------------------
// Evaluation
// ------------------------------------------------------------------------------------------

/// Per-parameter normalisation ranges (max − min over the training data), eq. 9.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct VisualRange {
    /// Minimum of each visual parameter.
    pub min: Vec<f64>,
    /// Maximum of each visual parameter.
    pub max: Vec<f64>,
}

impl VisualRange {
    /// Ranges of the visual parameters of a (training) corpus.
    pub fn from_corpus(utts: &[AvUtterance]) -> Result<Self> {
        let mut min = vec![f64::INFINITY; VISUAL_DIM];
        let mut max = vec![f64::NEG_INFINITY; VISUAL_DIM];
        for u in utts {
            for row in u.visual.chunks_exact(VISUAL_DIM) {
                for d in 0..VISUAL_DIM {
                    let x = row[d] as f64;
                    min[d] = min[d].min(x);
                    max[d] = max[d].max(x);
                }
            }
        }
        if min[0] > max[0] {
            return Err(ModelError::NoData("no visual frames for the ranges".into()));
        }
        Ok(Self { min, max })
    }
}

/// Σ|ĉ − c| / range over frames × parameters (the numerator of eq. 9, ×100) and the number of
/// values, for one utterance. `estimate` and `truth` are `T × 90`.
pub fn pnme_sums(estimate: &[f32], truth: &[f32], range: &VisualRange) -> Result<(f64, usize)> {
    if estimate.len() != truth.len() || !truth.len().is_multiple_of(VISUAL_DIM) {
        return Err(ModelError::Invalid(format!(
            "PNME: estimate has {} values, truth {}",
            estimate.len(),
            truth.len()
        )));
    }
    let mut s = 0.0;
    for (er, tr) in estimate
        .chunks_exact(VISUAL_DIM)
        .zip(truth.chunks_exact(VISUAL_DIM))
    {
        for d in 0..VISUAL_DIM {
            let r = (range.max[d] - range.min[d]).max(1e-12);
            s += (er[d] as f64 - tr[d] as f64).abs() / r;
        }
    }
    Ok((100.0 * s, truth.len()))
}

/// Eq. 9 PNME (in %) of one utterance.
pub fn pnme(estimate: &[f32], truth: &[f32], range: &VisualRange) -> Result<f64> {
    let (s, n) = pnme_sums(estimate, truth, range)?;
    if n == 0 {
        return Err(ModelError::Invalid("PNME of zero frames".into()));
    }
    Ok(s / n as f64)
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
