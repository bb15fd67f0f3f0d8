//! The network-mean conditional linear-Gaussian (CLG) visual stream, one family for every
//! structure: the visual vector depends on a discrete *key* — an AVAM's visible articulator
//! configuration, an HMM's emitting state — *and* on the observed audio around the frame,
//!
//! `v_t | (key c, audio) ~ N(m(φ_t) + B_c z_t + b_c, diag σ²_c)`,
//!
//! with `φ_t` the standardised window of MFCC frames `t−k … t+k` (plus a constant), `m` the
//! shared mean of every key — a ridge map `W₀ φ_t` or a feed-forward network of a longer
//! window ([`crate::network`]) —, `z_t = P φ_t` the window's projection on its first principal
//! directions and `(B_c, b_c)` a per-key correction (ridge-shrunk towards zero, its intercept
//! unpenalised).
//!
//! Why: with a visual GMM per key the inversion estimate is a posterior mixture of constant
//! means — piecewise constant — and the within-key co-variation of audio and lips is lost. An
//! arc from the (observed) audio to the visual node restores it while the structure stays the
//! same: the log-density is still quadratic in `v` with the audio fixed, so eq. 8's
//! closed-form re-estimation and EM's likelihood non-decrease hold unchanged (the mean merely
//! varies with `t`). The shared mean plus a low-dimensional per-key correction keeps inversion
//! cheap (one `p × 90` product per frame, then `(r+1) × 90` per key) and needs little data per
//! key. Because the tables know nothing of what a key is, the AVAM ([`crate::avam::regress`])
//! and the HMMs ([`crate::net_hmm`]) share them, and with them the one shared network.
//!
//! Training is weighted least squares with the keys' posteriors as weights (f64 normal
//! equations, parallel over fixed utterance chunks merged in order, so the result does not
//! depend on the thread count); keys with too few expected frames back off by the caller's
//! rule.

use crate::avam::bank::{KeySpace, Stream};
use crate::data::{audio_moments, context_window, AvUtterance, AUDIO_DIM, VISUAL_DIM};
use crate::error::{ModelError, Result};
use crate::linalg::{ridge_solve, row_major};
use crate::network::{AudioVisualNet, NetworkConfig};
use faer::linalg::matmul::matmul;
use faer::{Accum, Mat, MatMut, MatRef, Par, Side};
use mouthsync_hmm::finite::all_finite;
use mouthsync_hmm::VarianceFloor;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

/// Settings of the CLG visual stream.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RegressionConfig {
    /// Parent articulators of the CLG stream (Table I indices, ascending); `None`: the
    /// visual stream's `visual_parents` (which then only key the GMM sets EM and
    /// [`crate::avam::Avam::visual_mean_of`] use).
    pub parents: Option<Vec<usize>>,
    /// Audio frames either side of the current one in the window `φ_t`.
    pub context: usize,
    /// Principal directions of the window the per-key corrections use (`r`).
    pub components: usize,
    /// Ridge strength of the shared map `W₀` (standardised inputs; the ridge baseline's 100).
    pub ridge: f64,
    /// Ridge strength (in frames) of the per-key corrections `B_c`, shrinking them towards the
    /// shared map.
    pub key_ridge: f64,
    /// One residual variance for every key (pooled over keys) instead of one per key: eq. 8
    /// then averages the keys' means by their posteriors alone, so a key with a small residual
    /// variance cannot dominate the estimate of a frame it barely explains.
    pub tied_variance: bool,
    /// The shared part of the mean as a feed-forward network of a (longer) audio window
    /// instead of the ridge map `W₀ φ_t` ([`crate::network`]); `None`: the linear map.
    pub network: Option<NetworkConfig>,
}

impl Default for RegressionConfig {
    /// The shipped stream: the network as the shared mean ([`NetworkConfig::shipped`]).
    fn default() -> Self {
        Self {
            network: Some(NetworkConfig::shipped()),
            // With the network as the mean the per-key corrections matter little, so fewer
            // directions (cheaper) and a stiffer key ridge (dev-tuned; the sweep is in
            // docs/results.md).
            components: 32,
            key_ridge: 3000.0,
            ..Self::linear()
        }
    }
}

impl RegressionConfig {
    /// The linear stream: the ridge map `W₀ φ_t` as the shared mean (cheaper to train than the
    /// network mean).
    pub fn linear() -> Self {
        Self {
            parents: None,
            // ±5 frames as the ridge baseline; the directions trade PNME against inversion
            // time and the key ridge hardly matters (dev-tuned; the sweep is in
            // docs/results.md).
            context: 5,
            components: 96,
            ridge: 100.0,
            key_ridge: 300.0,
            tied_variance: false,
            network: None,
        }
    }

    pub(crate) fn validate(&self) -> Result<()> {
        if let Some(p) = &self.parents {
            KeySpace::new(Stream::Visual, p)?;
        }
        if let Some(n) = &self.network {
            n.validate()?;
        }
        let ok = self.context <= 50
            && (1..=(2 * self.context + 1) * AUDIO_DIM).contains(&self.components)
            && self.ridge.is_finite()
            && self.ridge > 0.0
            && self.key_ridge.is_finite()
            && self.key_ridge >= 0.0;
        if ok {
            Ok(())
        } else {
            Err(ModelError::Invalid(format!(
                "visual regression settings out of range: {self:?} (components 1..=(2·context+1)·39, ridges > 0)"
            )))
        }
    }

    pub(crate) fn window_dim(&self) -> usize {
        (2 * self.context + 1) * AUDIO_DIM
    }
}

/// The per-key correction `(B_c, b_c)` and variances of one owning key.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
struct KeyFit {
    /// `(r + 1) × 90` row-major; the last row is the intercept `b_c`.
    coef: Vec<f64>,
    /// Residual variances (floored).
    var: Vec<f64>,
}

/// Per-utterance features of the regression: the shared prediction `W₀ φ_t` (`T × 90`) and
/// the projections `z_t` (`T × r`).
pub(crate) struct RegFeatures {
    pub base: Vec<f64>,
    pub z: Vec<f64>,
    pub r: usize,
}

/// The window of frames `t−k … t+k` (edges repeated), standardised, into `out` (length `p`).
fn window(
    audio: &[f32],
    n_frames: usize,
    t: usize,
    k: usize,
    mean: &[f64],
    std: &[f64],
    out: &mut [f64],
) {
    let k = k as i64;
    context_window(audio, n_frames, t, -k..=k, out);
    for ((x, m), s) in out.iter_mut().zip(mean).zip(std) {
        *x = (*x - m) / s;
    }
}

/// `num += w · iv ⊙ mu`, `den += w · iv`.
#[inline(always)]
fn precision_weighted(iv: &[f64], mu: &[f64], w: f64, num: &mut [f64], den: &mut [f64]) {
    for (((n, d), &m), &i) in num.iter_mut().zip(den.iter_mut()).zip(mu).zip(iv) {
        *n += w * i * m;
        *d += w * i;
    }
}

/// [`precision_weighted`] compiled for AVX2 (bit for bit the same).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn precision_weighted_avx2(iv: &[f64], mu: &[f64], w: f64, num: &mut [f64], den: &mut [f64]) {
    precision_weighted(iv, mu, w, num, den)
}

/// `out = base + intercept + Σ_k z_k rows_k` (rows of 90), each entry summed in the order of
/// `k`: the same arithmetic whichever body runs.
#[inline(always)]
fn affine(out: &mut [f64], base: &[f64], intercept: &[f64], z: &[f64], rows: &[f64]) {
    for ((m, &b), &c) in out.iter_mut().zip(base).zip(intercept) {
        *m = b + c;
    }
    for (&zk, w) in z.iter().zip(rows.chunks_exact(VISUAL_DIM)) {
        for (m, &wv) in out.iter_mut().zip(w) {
            *m += zk * wv;
        }
    }
}

/// [`affine`] compiled for AVX2 (four lanes instead of baseline x86-64's two; no fused
/// multiply–add, so bit for bit the same).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn affine_avx2(out: &mut [f64], base: &[f64], intercept: &[f64], z: &[f64], rows: &[f64]) {
    affine(out, base, intercept, z, rows)
}

/// The back-off rule of a key space: `(owners, expected frames per key)` → the set of every
/// key (an index into `owners`).
pub type BackOff<'a> = dyn Fn(&[u16], &[f64]) -> Vec<u32> + 'a;

/// Inverse variances (`sets × 90`) and log-normalisers of a CLG's sets: its Gaussians
/// `N(v; μ_s(t), diag σ²_s)` once the frame's mean `μ_s(t)` is known (derived from the tables,
/// never serialised).
#[derive(Clone, Debug, Default, PartialEq)]
pub(crate) struct Precisions {
    iv: Vec<f64>,
    konst: Vec<f64>,
}

impl Precisions {
    /// `ln N(v; μ, diag σ²_s)` of set `s`.
    #[inline]
    pub fn log_density(&self, s: usize, mu: &[f64], v: &[f64]) -> f64 {
        let iv = &self.iv[s * VISUAL_DIM..(s + 1) * VISUAL_DIM];
        let mut q = 0.0;
        for ((&x, &m), &i) in v.iter().zip(mu).zip(iv) {
            let d = x - m;
            q += d * d * i;
        }
        self.konst[s] - 0.5 * q
    }

    /// Adds `w Σ_s⁻¹ μ` to `num` and `w Σ_s⁻¹` to `den`: set `s`'s share of eq. 8 at mean `μ`.
    #[inline]
    pub fn add_precision_weighted(
        &self,
        s: usize,
        mu: &[f64],
        w: f64,
        num: &mut [f64],
        den: &mut [f64],
    ) {
        let iv = &self.iv[s * VISUAL_DIM..(s + 1) * VISUAL_DIM];
        #[cfg(target_arch = "x86_64")]
        if mouthsync_hmm::simd::avx2() {
            // SAFETY: AVX2 was detected on this machine.
            return unsafe { precision_weighted_avx2(iv, mu, w, num, den) };
        }
        precision_weighted(iv, mu, w, num, den)
    }
}

/// The fitted tables of a CLG stream over keys `0..n_keys` (module docs); what a key means is
/// the owner's business.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ClgTables {
    /// Standardisation of the window (`p` each).
    in_mean: Vec<f64>,
    in_std: Vec<f64>,
    /// `W₀`: `(p + 1) × 90` row-major, last row the intercept (empty with a network).
    shared: Vec<f64>,
    /// The non-linear shared mean, when configured (then `W₀` is unused).
    net: Option<AudioVisualNet>,
    /// `P`: `r × p` row-major (orthonormal rows).
    proj: Vec<f64>,
    sets: Vec<KeyFit>,
    owner: Vec<u16>,
    resolved: Vec<u32>,
    frames: Vec<f64>,
}

impl ClgTables {
    /// The network shared mean, if the stream has one.
    pub fn network(&self) -> Option<&AudioVisualNet> {
        self.net.as_ref()
    }
    /// Number of keys owning a correction.
    pub fn n_sets(&self) -> usize {
        self.sets.len()
    }
    /// Number of keys.
    pub fn n_keys(&self) -> usize {
        self.resolved.len()
    }
    /// Expected training frames of every key.
    pub fn frames(&self) -> &[f64] {
        &self.frames
    }
    /// Set used by a key (own or backed off).
    pub fn resolve(&self, key: usize) -> Option<usize> {
        match self.resolved.get(key) {
            Some(&s) if s != u32::MAX => Some(s as usize),
            _ => None,
        }
    }
    /// Residual variances of set `s`.
    pub(crate) fn var(&self, s: usize) -> &[f64] {
        &self.sets[s].var
    }
    /// The sets' Gaussians given their means: what the log-density and eq. 8 read.
    pub(crate) fn precisions(&self) -> Precisions {
        let mut iv = Vec::with_capacity(self.n_sets() * VISUAL_DIM);
        let mut konst = Vec::with_capacity(self.n_sets());
        for s in 0..self.n_sets() {
            let var = self.var(s);
            iv.extend(var.iter().map(|v| 1.0 / v));
            let logdet: f64 = var.iter().map(|v| v.ln()).sum();
            konst.push(-0.5 * (VISUAL_DIM as f64 * mouthsync_hmm::LN_2PI + logdet));
        }
        Precisions { iv, konst }
    }

    pub(crate) fn validate(&self, cfg: &RegressionConfig, n_keys: usize) -> Result<()> {
        cfg.validate()?;
        let p = cfg.window_dim();
        let r = cfg.components;
        let n = n_keys;
        let ok = self.in_mean.len() == p
            && self.in_std.len() == p
            && self.in_std.iter().all(|s| s.is_finite() && *s > 0.0)
            && self.shared.len()
                == if self.net.is_some() {
                    0
                } else {
                    (p + 1) * VISUAL_DIM
                }
            && self.net.as_ref().map(AudioVisualNet::config) == cfg.network.as_ref()
            && self.proj.len() == r * p
            && !self.sets.is_empty()
            && self.sets.iter().all(|s| {
                s.coef.len() == (r + 1) * VISUAL_DIM
                    && s.var.len() == VISUAL_DIM
                    && s.var.iter().all(|v| v.is_finite() && *v > 0.0)
            })
            && self.owner.len() == self.sets.len()
            && self.owner.iter().all(|&o| (o as usize) < n)
            && self.resolved.len() == n
            && self
                .resolved
                .iter()
                .all(|&x| (x as usize) < self.sets.len())
            && self.frames.len() == n
            && all_finite(&self.shared)
            && all_finite(&self.proj)
            && self.sets.iter().all(|s| all_finite(&s.coef));
        if let Some(n) = &self.net {
            n.validate()?;
        }
        if ok {
            Ok(())
        } else {
            Err(ModelError::Invalid(
                "inconsistent visual regression tables".into(),
            ))
        }
    }

    /// Shared prediction and projections of every frame (`audio` row-major `T × 39`; frames
    /// beyond the data are left at zero, the engine then finds them impossible through the
    /// audio term).
    pub(crate) fn features(
        &self,
        cfg: &RegressionConfig,
        audio: &[f32],
        n_frames: usize,
    ) -> RegFeatures {
        let p = cfg.window_dim();
        let r = cfg.components;
        let mut base = vec![0.0; n_frames * VISUAL_DIM];
        let mut z = vec![0.0; n_frames * r];
        if audio.len() < n_frames * AUDIO_DIM || n_frames == 0 {
            return RegFeatures { base, z, r };
        }
        if let Some(net) = &self.net {
            base = net.predict(audio, n_frames);
        }
        // Every frame standardised once (each is in 2k + 1 windows), the windows copied from
        // it: the values `window` gives, without a division per window entry.
        let standard: Vec<f64> = audio[..n_frames * AUDIO_DIM]
            .chunks_exact(AUDIO_DIM)
            .flat_map(|row| {
                row.iter()
                    .zip(&self.in_mean)
                    .zip(&self.in_std)
                    .map(|((&a, m), s)| (f64::from(a) - m) / s)
            })
            .collect();
        let k = cfg.context as i64;
        // Both products per block of frames as matrix products of the block's windows.
        const BLOCK: usize = 256;
        let mut x = vec![0.0; BLOCK.min(n_frames) * p];
        for t0 in (0..n_frames).step_by(BLOCK) {
            let nb = BLOCK.min(n_frames - t0);
            for (i, row) in x.chunks_exact_mut(p).take(nb).enumerate() {
                context_window(&standard, n_frames, t0 + i, -k..=k, row);
            }
            crate::linalg::faer_op(|| {
                let xb = MatRef::from_row_major_slice(&x[..nb * p], nb, p);
                matmul(
                    MatMut::from_row_major_slice_mut(&mut z[t0 * r..(t0 + nb) * r], nb, r),
                    Accum::Replace,
                    xb,
                    MatRef::from_row_major_slice(&self.proj, r, p).transpose(),
                    1.0,
                    Par::Seq,
                );
                if self.net.is_none() {
                    let b = &mut base[t0 * VISUAL_DIM..(t0 + nb) * VISUAL_DIM];
                    for row in b.chunks_exact_mut(VISUAL_DIM) {
                        row.copy_from_slice(&self.shared[p * VISUAL_DIM..]);
                    }
                    matmul(
                        MatMut::from_row_major_slice_mut(b, nb, VISUAL_DIM),
                        Accum::Add,
                        xb,
                        MatRef::from_row_major_slice(&self.shared[..p * VISUAL_DIM], p, VISUAL_DIM),
                        1.0,
                        Par::Seq,
                    );
                }
            });
        }
        RegFeatures { base, z, r }
    }

    /// `μ_s(t) = W₀ φ_t + b_s + B_s z_t`, the mean of set `s` at frame `t`, into `out` (90).
    #[inline]
    pub(crate) fn mean_into(&self, f: &RegFeatures, s: usize, t: usize, out: &mut [f64]) {
        let r = f.r;
        let Some(set) = self.sets.get(s) else {
            return;
        };
        let (rows, intercept) = set.coef.split_at(r * VISUAL_DIM);
        let base = &f.base[t * VISUAL_DIM..(t + 1) * VISUAL_DIM];
        let z = &f.z[t * r..(t + 1) * r];
        #[cfg(target_arch = "x86_64")]
        if mouthsync_hmm::simd::avx2() {
            // SAFETY: AVX2 was detected on this machine.
            return unsafe { affine_avx2(out, base, intercept, z, rows) };
        }
        affine(out, base, intercept, z, rows)
    }

    /// Fits the tables (module docs) over keys `0..n_keys`. `posts[u][t]` lists `(key, γ)` of
    /// frame `t` of utterance `u`; `min_frames` expected frames make a key own a correction;
    /// `net` is the shared mean when `cfg` configures one (trained on the same frames, or
    /// shared with another model); `back_off(owners, frames)` gives every key its set
    /// (an index into `owners`).
    #[allow(clippy::too_many_arguments)]
    pub fn fit(
        cfg: &RegressionConfig,
        n_keys: usize,
        utts: &[AvUtterance],
        posts: &[Vec<Vec<(u32, f32)>>],
        floor: &VarianceFloor,
        min_frames: f64,
        net: Option<AudioVisualNet>,
        back_off: &BackOff<'_>,
    ) -> Result<Self> {
        cfg.validate()?;
        if net.as_ref().map(AudioVisualNet::config) != cfg.network.as_ref() {
            return Err(ModelError::Invalid(
                "visual regression: the shared network does not match the settings".into(),
            ));
        }
        if n_keys == 0 || n_keys > u16::MAX as usize {
            return Err(ModelError::Invalid(format!(
                "visual regression over {n_keys} keys (1..=65535)"
            )));
        }
        if posts.len() != utts.len() || utts.iter().zip(posts).any(|(u, p)| p.len() != u.n_frames) {
            return Err(ModelError::Invalid(
                "visual regression: posteriors do not match the utterances".into(),
            ));
        }
        let n_total: usize = utts.iter().map(|u| u.n_frames).sum();
        if n_total == 0 {
            return Err(ModelError::NoData(
                "visual regression without frames".into(),
            ));
        }
        let p = cfg.window_dim();
        let r = cfg.components;
        let k = cfg.context;
        const CHUNK: usize = 32;
        // 1. Standardisation of the window: every window entry is some frame's value, so the
        // per-dimension frame statistics give it (edge repetition aside, negligible).
        let (fm, fs) = audio_moments(utts);
        let n = n_total as f64;
        let in_mean: Vec<f64> = (0..p).map(|i| fm[i % AUDIO_DIM]).collect();
        let in_std: Vec<f64> = (0..p).map(|i| fs[i % AUDIO_DIM]).collect();
        let q = p + 1;
        // 2. Normal equations of the shared map (and the window's second moments for P).
        let parts: Vec<(Mat<f64>, Mat<f64>)> = utts
            .par_chunks(CHUNK)
            .map(|chunk| {
                let rows: usize = chunk.iter().map(|u| u.n_frames).sum();
                let mut xm = Mat::<f64>::zeros(rows, q);
                let mut ym = Mat::<f64>::zeros(rows, VISUAL_DIM);
                let mut x = vec![0.0; p];
                let mut i = 0;
                for u in chunk {
                    for t in 0..u.n_frames {
                        window(&u.audio, u.n_frames, t, k, &in_mean, &in_std, &mut x);
                        for (j, &v) in x.iter().enumerate() {
                            xm[(i, j)] = v;
                        }
                        xm[(i, p)] = 1.0;
                        for (j, &v) in u.visual_row(t).iter().enumerate() {
                            ym[(i, j)] = v as f64;
                        }
                        i += 1;
                    }
                }
                (xm.transpose() * &xm, xm.transpose() * &ym)
            })
            .collect();
        let mut xtx = Mat::<f64>::zeros(q, q);
        let mut xty = Mat::<f64>::zeros(q, VISUAL_DIM);
        for (a, b) in &parts {
            xtx += a;
            xty += b;
        }
        drop(parts);
        let shared: Vec<f64> = if net.is_some() {
            Vec::new()
        } else {
            let w0 = ridge_solve(xtx.clone(), &xty, p, cfg.ridge).map_err(|e| {
                ModelError::Invalid(format!("visual regression: shared map: {e:?}"))
            })?;
            row_major(&w0)
        };
        // 3. Principal directions of the standardised window (its covariance from the same
        // moments), largest first.
        let cov = Mat::<f64>::from_fn(p, p, |i, j| {
            xtx[(i, j)] / n - (xtx[(i, p)] / n) * (xtx[(j, p)] / n)
        });
        let evd = cov
            .self_adjoint_eigen(Side::Lower)
            .map_err(|e| ModelError::Invalid(format!("visual regression: PCA: {e:?}")))?;
        let u_mat = evd.U();
        let proj: Vec<f64> = (0..r)
            .flat_map(|c| (0..p).map(move |i| (c, i)))
            .map(|(c, i)| u_mat[(i, p - 1 - c)])
            .collect();
        let mut reg = ClgTables {
            in_mean,
            in_std,
            shared,
            net,
            proj,
            sets: Vec::new(),
            owner: Vec::new(),
            resolved: Vec::new(),
            frames: Vec::new(),
        };
        // 4. Per-key weighted normal equations of the residual `v − W₀ φ` on `[z; 1]`:
        // `A = Σ γ z̃ z̃ᵀ`, `B = Σ γ z̃ eᵀ`, `s = Σ γ e²`, occupancy.
        let nk = n_keys;
        let rq = r + 1;
        type KeyAcc = (Vec<f64>, Vec<f64>, Vec<f64>, f64);
        let chunk_accs: Vec<Vec<Option<KeyAcc>>> = utts
            .par_chunks(CHUNK)
            .zip(posts.par_chunks(CHUNK))
            .map(|(cu, cp)| {
                let mut accs: Vec<Option<KeyAcc>> = vec![None; nk];
                let mut zt = vec![0.0; rq];
                let mut e = vec![0.0; VISUAL_DIM];
                for (u, pu) in cu.iter().zip(cp) {
                    let f = reg.features(cfg, &u.audio, u.n_frames);
                    for (t, pt) in pu.iter().enumerate() {
                        zt[..r].copy_from_slice(&f.z[t * r..(t + 1) * r]);
                        zt[r] = 1.0;
                        for (d, o) in e.iter_mut().enumerate() {
                            *o = u.visual_row(t)[d] as f64 - f.base[t * VISUAL_DIM + d];
                        }
                        for &(key, g) in pt {
                            let g = g as f64;
                            if g.is_nan() || g <= 0.0 || key as usize >= nk {
                                continue;
                            }
                            let acc = accs[key as usize].get_or_insert_with(|| {
                                (
                                    vec![0.0; rq * rq],
                                    vec![0.0; rq * VISUAL_DIM],
                                    vec![0.0; VISUAL_DIM],
                                    0.0,
                                )
                            });
                            acc.3 += g;
                            for i in 0..rq {
                                let gz = g * zt[i];
                                for (o, &zj) in acc.0[i * rq..(i + 1) * rq].iter_mut().zip(&zt) {
                                    *o += gz * zj;
                                }
                                for (o, &ed) in acc.1[i * VISUAL_DIM..(i + 1) * VISUAL_DIM]
                                    .iter_mut()
                                    .zip(&e)
                                {
                                    *o += gz * ed;
                                }
                            }
                            for (o, &ed) in acc.2.iter_mut().zip(&e) {
                                *o += g * ed * ed;
                            }
                        }
                    }
                }
                accs
            })
            .collect();
        let mut accs: Vec<Option<KeyAcc>> = vec![None; nk];
        for ca in chunk_accs {
            for (t, s) in accs.iter_mut().zip(ca) {
                match (t.as_mut(), s) {
                    (Some(x), Some(y)) => {
                        x.0.iter_mut().zip(&y.0).for_each(|(a, b)| *a += b);
                        x.1.iter_mut().zip(&y.1).for_each(|(a, b)| *a += b);
                        x.2.iter_mut().zip(&y.2).for_each(|(a, b)| *a += b);
                        x.3 += y.3;
                    }
                    (None, Some(y)) => *t = Some(y),
                    _ => {}
                }
            }
        }
        // 5. Solve every key with enough frames; the others back off.
        let fl = floor.values();
        let mut frames = vec![0.0; nk];
        for (key, acc) in accs.iter().enumerate() {
            let Some((am, bm, s2, occ)) = acc else {
                continue;
            };
            frames[key] = *occ;
            if *occ < min_frames.max(1.0) {
                continue;
            }
            let a = Mat::<f64>::from_fn(rq, rq, |i, j| am[i * rq + j]);
            let b = Mat::<f64>::from_fn(rq, VISUAL_DIM, |i, j| bm[i * VISUAL_DIM + j]);
            let w = ridge_solve(a, &b, r, cfg.key_ridge)
                .map_err(|e| ModelError::Invalid(format!("visual regression key {key}: {e:?}")))?;
            // Weighted residual variance Σγ (e − wᵀz̃)² / occ = (s − 2 wᵀb + wᵀ A w) / occ.
            let var: Vec<f64> = (0..VISUAL_DIM)
                .map(|d| {
                    let mut wb = 0.0;
                    let mut waw = 0.0;
                    for i in 0..rq {
                        wb += w[(i, d)] * bm[i * VISUAL_DIM + d];
                        let mut aw = 0.0;
                        for j in 0..rq {
                            aw += am[i * rq + j] * w[(j, d)];
                        }
                        waw += w[(i, d)] * aw;
                    }
                    let v = (s2[d] - 2.0 * wb + waw) / occ;
                    v.max(fl.get(d).copied().unwrap_or(0.0)).max(1e-12)
                })
                .collect();
            reg.sets.push(KeyFit {
                coef: row_major(&w),
                var,
            });
            reg.owner.push(key as u16);
        }
        if cfg.tied_variance && !reg.sets.is_empty() {
            // Occupancy-weighted mean of the keys' residual variances.
            let mut pooled = vec![0.0; VISUAL_DIM];
            let mut tot = 0.0;
            for (set, &o) in reg.sets.iter().zip(&reg.owner) {
                let w = reg_frames(&frames, o);
                tot += w;
                for (p, &v) in pooled.iter_mut().zip(&set.var) {
                    *p += w * v;
                }
            }
            for set in &mut reg.sets {
                for (v, &p) in set.var.iter_mut().zip(&pooled) {
                    *v = p / tot.max(1e-300);
                }
            }
        }
        if reg.sets.is_empty() {
            return Err(ModelError::NoData(format!(
                "visual regression: no key has {min_frames} expected frames"
            )));
        }
        reg.resolved = back_off(&reg.owner, &frames);
        reg.frames = frames;
        reg.validate(cfg, n_keys)?;
        Ok(reg)
    }
}

fn reg_frames(frames: &[f64], key: u16) -> f64 {
    frames.get(key as usize).copied().unwrap_or(0.0)
}
