//! The HMM systems (AVPM, AVTM) with the AVAM's visual family: the network-mean conditional
//! linear Gaussian of [`crate::clg`], keyed on each model's own emitting states.
//!
//! `p(a_t, v_t | e) = p(a_t | e) · N(v_t; m(φ_t) + B_e z_t + b_e, diag σ²_e)`, with `p(a_t | e)`
//! the audio marginal of the HMM's joint Gaussians and `m` the *same* network an AVAM's visual
//! stream uses (trained once, shared), so that a comparison of structures — phone loop,
//! triphone network, articulatory DBN — is not a comparison of visual CPD families. An emitter
//! with fewer than [`MIN_FRAMES`] labelled training frames uses the correction fitted on every
//! frame (the shared mean's own residual). The structure stays an [`AvStructure`]: the visual
//! term is quadratic in `v`, so eq. 8 stays closed-form and [`crate::invert`] runs unchanged.
//!
//! The corrections are fitted on the forced-alignment labels of the training frames (one
//! emitter per frame), where an AVAM's are fitted on its EM posteriors over configurations.

use crate::avpm::Avpm;
use crate::avtm::Avtm;
use crate::clg::{ClgTables, Precisions, RegFeatures, RegressionConfig};
use crate::data::{AvUtterance, AUDIO_DIM, VISUAL_DIM};
use crate::error::{ModelError, Result};
use crate::invert::posterior_visual_mean;
use crate::joint_bank::AudioLl;
pub use crate::joint_bank::JointHmm;
use crate::network::AudioVisualNet;
use crate::structure::AvStructure;
use crate::training::global_stats;
use mouthsync_hmm::{StateGraph, VarianceFloor};
use serde::{Deserialize, Serialize};

/// Labelled training frames an emitter needs to own a correction (the AVAM's
/// `min_frames_per_set`).
pub const MIN_FRAMES: f64 = 50.0;
/// Variance floor of the visual residuals, as a fraction of the global visual variance (the
/// HMMs' and the AVAM's).
const VARIANCE_FLOOR: f64 = 0.01;

/// The serialised form of a [`NetHmm`] (precisions are derived on load).
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct NetHmmParts<H> {
    /// The HMM system whose graph and audio marginals are used.
    pub hmm: H,
    /// Settings of the visual stream (the AVAM's it shares the network with).
    pub cfg: RegressionConfig,
    /// Keys `0..n_emitters` the emitters, key `n_emitters` every frame (the back-off).
    pub tables: ClgTables,
}

/// An HMM system with the network-mean CLG visual stream (module docs).
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(
    try_from = "NetHmmParts<H>",
    into = "NetHmmParts<H>",
    bound(
        serialize = "H: Serialize + Clone",
        deserialize = "H: Deserialize<'de> + JointHmm"
    )
)]
pub struct NetHmm<H> {
    parts: NetHmmParts<H>,
    /// Set of every emitter.
    set_of: Vec<u32>,
    precisions: Precisions,
}

/// The AVPM with the network-mean visual stream.
pub type AvpmNet = NetHmm<Avpm>;
/// The AVTM with the network-mean visual stream.
pub type AvtmNet = NetHmm<Avtm>;

impl<H> From<NetHmm<H>> for NetHmmParts<H> {
    fn from(m: NetHmm<H>) -> Self {
        m.parts
    }
}

impl<H: JointHmm> TryFrom<NetHmmParts<H>> for NetHmm<H> {
    type Error = ModelError;
    fn try_from(parts: NetHmmParts<H>) -> Result<Self> {
        let ne = parts.hmm.bank().n_emitters();
        parts.tables.validate(&parts.cfg, ne + 1)?;
        if parts.tables.network().is_none() {
            return Err(ModelError::Invalid(
                "network-mean HMM without a network".into(),
            ));
        }
        let set_of = (0..ne)
            .map(|e| {
                parts.tables.resolve(e).map(|s| s as u32).ok_or_else(|| {
                    ModelError::Invalid(format!("network-mean HMM: emitter {e} has no set"))
                })
            })
            .collect::<Result<_>>()?;
        let precisions = parts.tables.precisions();
        Ok(NetHmm {
            parts,
            set_of,
            precisions,
        })
    }
}

impl<H: JointHmm> NetHmm<H> {
    /// Fits the visual stream of `hmm` on its training utterances `utts` (the frames it was
    /// trained on, normalised as it was), around the shared network `net` trained with
    /// `cfg.network`'s settings.
    pub fn fit(
        hmm: H,
        net: AudioVisualNet,
        cfg: &RegressionConfig,
        utts: &[AvUtterance],
    ) -> Result<Self> {
        let ne = hmm.bank().n_emitters();
        let all = ne as u32;
        let posts: Vec<Vec<Vec<(u32, f32)>>> = utts
            .iter()
            .map(|u| {
                hmm.label_emitters(u)
                    .into_iter()
                    .map(|e| match e {
                        Some(e) if e < all => vec![(e, 1.0), (all, 1.0)],
                        _ => vec![(all, 1.0)],
                    })
                    .collect()
            })
            .collect();
        let (_, _, joint_floor) = global_stats(utts, VARIANCE_FLOOR)?;
        let floor = VarianceFloor::new(joint_floor.values()[AUDIO_DIM..].to_vec())?;
        let tables = ClgTables::fit(
            cfg,
            ne + 1,
            utts,
            &posts,
            &floor,
            MIN_FRAMES,
            Some(net),
            &|owner, _| back_off_to_all(owner, ne),
        )?;
        NetHmm::try_from(NetHmmParts {
            hmm,
            cfg: cfg.clone(),
            tables,
        })
    }

    /// The HMM system underneath.
    pub fn hmm(&self) -> &H {
        &self.parts.hmm
    }
    /// The visual stream's settings.
    pub fn config(&self) -> &RegressionConfig {
        &self.parts.cfg
    }
    /// The visual stream's tables.
    pub fn tables(&self) -> &ClgTables {
        &self.parts.tables
    }
    /// Emitters that own a correction (the others use the all-frames one).
    pub fn n_own_corrections(&self) -> usize {
        let all = self.set_of.len();
        (0..all)
            .filter(|&e| self.parts.tables.resolve(e) != self.parts.tables.resolve(all))
            .count()
    }

    /// `ln N(v; μ_e(t), σ²_e)` and the mean, for emitter `e` at frame `t`.
    fn visual_ll(&self, f: &RegFeatures, e: usize, t: usize, v: &[f64], mu: &mut [f64]) -> f64 {
        let s = self.set_of[e] as usize;
        self.parts.tables.mean_into(f, s, t, mu);
        self.precisions.log_density(s, mu, v)
    }

    /// Adds `γ Σ_e⁻¹ μ_e(t)` and `γ Σ_e⁻¹` to `num`/`den`.
    fn add_mean(
        &self,
        f: &RegFeatures,
        e: usize,
        t: usize,
        g: f64,
        num: &mut [f64],
        den: &mut [f64],
    ) {
        let s = self.set_of[e] as usize;
        let mut mu = [0.0f64; VISUAL_DIM];
        self.parts.tables.mean_into(f, s, t, &mut mu);
        self.precisions.add_precision_weighted(s, &mu, g, num, den);
    }
}

/// Every emitter's set: its own, else the set of key `all` (every frame).
fn back_off_to_all(owner: &[u16], all: usize) -> Vec<u32> {
    let mut resolved = vec![u32::MAX; all + 1];
    for (s, &k) in owner.iter().enumerate() {
        resolved[k as usize] = s as u32;
    }
    let fallback = resolved[all];
    for r in &mut resolved {
        if *r == u32::MAX {
            *r = fallback;
        }
    }
    resolved
}

/// Per-utterance cache: the audio marginals' component log-likelihoods and the visual
/// stream's shared means and projections.
pub struct NetHmmCache {
    audio: AudioLl,
    feats: RegFeatures,
}

impl<H: JointHmm> AvStructure for NetHmm<H> {
    type AudioCache = NetHmmCache;

    fn graph(&self) -> &StateGraph {
        self.parts.hmm.graph()
    }

    fn n_emitters(&self) -> usize {
        self.set_of.len()
    }

    fn audio_cache(&self, audio: &[f32], n_frames: usize) -> NetHmmCache {
        NetHmmCache {
            audio: self.parts.hmm.bank().audio_cache(audio, n_frames),
            feats: self.parts.tables.features(&self.parts.cfg, audio, n_frames),
        }
    }

    fn log_emissions(&self, cache: &NetHmmCache, t: usize, visual: &[f64], out: &mut [f64]) {
        self.parts
            .hmm
            .bank()
            .audio_log_emissions(&cache.audio, t, out);
        if visual.len() != VISUAL_DIM {
            out.iter_mut().for_each(|o| *o = f64::NEG_INFINITY);
            return;
        }
        let mut mu = [0.0f64; VISUAL_DIM];
        for (e, o) in out.iter_mut().enumerate().take(self.set_of.len()) {
            if *o > f64::NEG_INFINITY {
                *o += self.visual_ll(&cache.feats, e, t, visual, &mut mu);
            }
        }
    }

    fn accumulate_visual(
        &self,
        cache: &NetHmmCache,
        t: usize,
        e: usize,
        _visual: &[f64],
        gamma: f64,
        num: &mut [f64],
        den: &mut [f64],
    ) {
        // One Gaussian per emitter and frame: no responsibilities, the estimate does not matter.
        if e < self.set_of.len() && gamma > 0.0 && gamma.is_finite() && t < cache.audio.n_frames() {
            self.add_mean(&cache.feats, e, t, gamma, num, den);
        }
    }

    fn visual_global_mean(&self) -> Vec<f64> {
        self.parts.hmm.bank().global_mean().to_vec()
    }

    fn audio_only_visual_cached(
        &self,
        cache: &NetHmmCache,
        n_frames: usize,
        beam: Option<f64>,
    ) -> Result<Vec<f64>> {
        if cache.audio.n_frames() != n_frames {
            return Err(ModelError::Invalid(format!(
                "audio cache of {} frames for {n_frames}",
                cache.audio.n_frames()
            )));
        }
        let bank = self.parts.hmm.bank();
        posterior_visual_mean(
            self.graph(),
            n_frames,
            self.n_emitters(),
            beam,
            &|t, out| bank.audio_log_emissions(&cache.audio, t, out),
            &|t, e, g, num, den| self.add_mean(&cache.feats, e, t, g, num, den),
            bank.global_mean(),
        )
    }
}
