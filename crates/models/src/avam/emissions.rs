//! Per-frame emissions of an AVAM decoding view, the [`AvStructure`] inversion runs on: the
//! utterance's audio cache, the joint log-likelihood of every emitter (audio slot + visual
//! slot) and the eq. 8 statistics of its visual CPD.
//!
//! The two visual families differ in one place, [`VisualCpd`]: the paper's mixture keeps
//! per-frame component responsibilities at the current visual estimate; the CLG is one
//! Gaussian per set and frame whose mean follows the audio, so its statistics do not depend on
//! the estimate.

use super::bank::GmmBank;
use super::decoder::AvamDecoder;
use super::model::Avam;
use super::regress::VisualRegression;
use crate::clg::{Precisions, RegFeatures};
use crate::data::{AUDIO_DIM, VISUAL_DIM};
use crate::error::{ModelError, Result};
use crate::packed::{Packed, SetScratch};
use crate::structure::AvStructure;
use mouthsync_hmm::StateGraph;
use std::sync::{Mutex, MutexGuard};

/// The visual CPD of an AVAM as inversion evaluates it.
#[derive(Clone, Copy)]
pub(super) enum VisualCpd<'a> {
    /// A GMM per visual key with its own mixture variable (the paper's Fig. 2b): the packed
    /// sets, and the bank for their weights.
    Mixture {
        packed: &'a Packed,
        bank: &'a GmmBank,
    },
    /// The conditional linear Gaussian of [`super::regress`].
    Regression {
        clg: &'a VisualRegression,
        prec: &'a Precisions,
    },
}

impl Avam {
    pub(super) fn visual_cpd(&self) -> VisualCpd<'_> {
        match (&self.d.regression, &self.rp) {
            (Some(clg), Some(prec)) => VisualCpd::Regression { clg, prec },
            _ => VisualCpd::Mixture {
                packed: &self.vp,
                bank: &self.d.visual,
            },
        }
    }
}

/// Per-utterance cache of an AVAM structure: audio log-likelihoods of every audio slot and,
/// per frame, the visual component responsibilities at the current visual estimate.
pub struct AvamAudioCache {
    pub(super) n_frames: usize,
    pub(super) n_audio: usize,
    pub(super) audio: Vec<f64>,
    vis_offsets: Vec<usize>,
    vis: Vec<Mutex<VisFrame>>,
    /// Shared predictions and window projections of the CLG visual stream.
    reg: Option<RegFeatures>,
}

impl AvamAudioCache {
    /// Number of frames.
    pub fn n_frames(&self) -> usize {
        self.n_frames
    }

    /// The visual memo of frame `t`.
    pub(super) fn frame(&self, t: usize) -> Option<MutexGuard<'_, VisFrame>> {
        let m = self.vis.get(t)?;
        Some(match m.lock() {
            Ok(g) => g,
            Err(p) => p.into_inner(),
        })
    }
}

#[derive(Default)]
pub(super) struct VisFrame {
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
        feats: &RegFeatures,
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

impl VisualCpd<'_> {
    /// Responsibilities a slot of set `s` keeps per frame.
    fn slot_width(self, s: usize) -> usize {
        match self {
            VisualCpd::Mixture { packed, .. } => packed.components(s).len(),
            VisualCpd::Regression { .. } => 1,
        }
    }

    /// What the visual CPD needs of the utterance's audio.
    fn features(self, audio: &[f32], n_frames: usize) -> Option<RegFeatures> {
        match self {
            VisualCpd::Mixture { .. } => None,
            VisualCpd::Regression { clg, .. } => Some(clg.features(audio, n_frames)),
        }
    }

    /// Frame `t`'s visual log-likelihood of every slot (set `sets[j]`) at `visual`, and the
    /// slots' component responsibilities, into `f`.
    fn fill(
        self,
        sets: &[u32],
        cache: &AvamAudioCache,
        t: usize,
        visual: &[f64],
        f: &mut VisFrame,
    ) {
        let offs = &cache.vis_offsets;
        f.est.clear();
        f.est.extend_from_slice(visual);
        f.ll.clear();
        f.ll.resize(sets.len(), f64::NEG_INFINITY);
        f.resp.clear();
        f.resp.resize(offs.last().copied().unwrap_or(0), 0.0);
        if visual.len() != VISUAL_DIM || visual.iter().any(|v| !v.is_finite()) {
            return;
        }
        match self {
            VisualCpd::Regression { clg, prec } => {
                let Some(feats) = &cache.reg else { return };
                for (j, &s) in sets.iter().enumerate() {
                    let mu = f.slot_mean(clg, feats, sets.len(), j, s as usize, t);
                    let ll = prec.log_density(s as usize, mu, visual);
                    if ll.is_finite() {
                        f.ll[j] = ll;
                        f.resp[offs[j]] = 1.0;
                    }
                }
            }
            VisualCpd::Mixture { packed, .. } => {
                let mut x = Vec::new();
                packed.pad_into(visual, &mut x);
                let mut buf = Vec::new();
                for (j, &s) in sets.iter().enumerate() {
                    let total = packed.component_lls(s as usize, &x, &mut buf);
                    let r = &mut f.resp[offs[j]..offs[j + 1]];
                    if total.is_finite() {
                        f.ll[j] = total;
                        for (o, &l) in r.iter_mut().zip(&buf) {
                            *o = (l - total).exp();
                        }
                    }
                }
            }
        }
    }

    /// Adds the eq. 8 statistics of slot `j` at frame `t` with state posterior `gamma` at the
    /// visual estimate `visual`: a mixture weights each component by its responsibility there
    /// (refilling `f` if it holds another estimate); a regression set is one Gaussian whatever
    /// the estimate.
    #[allow(clippy::too_many_arguments)]
    fn add_stats(
        self,
        sets: &[u32],
        cache: &AvamAudioCache,
        f: &mut VisFrame,
        j: usize,
        t: usize,
        visual: &[f64],
        gamma: f64,
        num: &mut [f64],
        den: &mut [f64],
    ) {
        let s = sets[j] as usize;
        match self {
            VisualCpd::Regression { clg, prec } => {
                let Some(feats) = &cache.reg else { return };
                let mu = f.slot_mean(clg, feats, sets.len(), j, s, t);
                prec.add_precision_weighted(s, mu, gamma, num, den);
            }
            VisualCpd::Mixture { packed, .. } => {
                if f.est.as_slice() != visual || f.ll.is_empty() {
                    self.fill(sets, cache, t, visual, f);
                }
                let r = &f.resp[cache.vis_offsets[j]..cache.vis_offsets[j + 1]];
                for (k, &rk) in packed.components(s).zip(r) {
                    let w = gamma * rk;
                    if w > 1e-300 {
                        packed.add_precision_weighted(k, w, num, den);
                    }
                }
            }
        }
    }

    /// The eq. 8 statistics of slot `j` at frame `t` without a visual estimate: a mixture
    /// weights each component by its mixture weight (the visual mixture variable is
    /// independent of the audio given the articulators). The audio-only estimate reads each
    /// slot's mean once, so a regression set's mean goes into `mean` (90 values), not into the
    /// frame's memo, which would cost a fresh `slots × 90` block per frame.
    #[allow(clippy::too_many_arguments)]
    pub(super) fn add_prior_stats(
        self,
        sets: &[u32],
        cache: &AvamAudioCache,
        j: usize,
        t: usize,
        gamma: f64,
        num: &mut [f64],
        den: &mut [f64],
        mean: &mut [f64],
    ) {
        let s = sets[j] as usize;
        match self {
            VisualCpd::Regression { clg, prec } => {
                let Some(feats) = &cache.reg else { return };
                clg.mean_into(feats, s, t, mean);
                prec.add_precision_weighted(s, mean, gamma, num, den);
            }
            VisualCpd::Mixture { packed, bank } => {
                if let Some(g) = bank.set(s) {
                    for (k, &w) in packed.components(s).zip(g.weights()) {
                        packed.add_precision_weighted(k, gamma * w, num, den);
                    }
                }
            }
        }
    }
}

impl AvStructure for AvamDecoder<'_> {
    type AudioCache = AvamAudioCache;

    fn graph(&self) -> &StateGraph {
        &self.view.graph
    }

    fn n_emitters(&self) -> usize {
        self.view.emitters.len()
    }

    fn audio_cache(&self, audio: &[f32], n_frames: usize) -> AvamAudioCache {
        let (view, m) = (&self.view, self.model);
        let n_audio = view.audio_sets.len();
        let mut a = vec![f64::NEG_INFINITY; n_frames * n_audio];
        // Frames in blocks: the components' log-likelihoods of a block are one matrix product.
        // Frames missing from `audio` stay impossible: the engine reports NoPath.
        const BLOCK: usize = 256;
        let n_avail = (audio.len() / AUDIO_DIM).min(n_frames);
        let ap = &self.audio;
        let nk = ap.n_columns();
        let (mut lls, mut scratch) = (Vec::new(), SetScratch::default());
        let mut sets = Vec::with_capacity(n_audio);
        for t0 in (0..n_avail).step_by(BLOCK) {
            let nb = BLOCK.min(n_avail - t0);
            ap.block_lls(&audio[t0 * AUDIO_DIM..(t0 + nb) * AUDIO_DIM], nb, &mut lls);
            for (i, row) in lls.chunks_exact(nk).enumerate() {
                ap.set_lls(row, &mut sets, &mut scratch);
                let out = &mut a[(t0 + i) * n_audio..(t0 + i + 1) * n_audio];
                for (o, &v) in out.iter_mut().zip(&sets) {
                    *o = if v.is_nan() { f64::NEG_INFINITY } else { v };
                }
            }
        }
        let cpd = m.visual_cpd();
        let mut vis_offsets = Vec::with_capacity(view.visual_sets.len() + 1);
        let mut off = 0;
        for &s in &view.visual_sets {
            vis_offsets.push(off);
            off += cpd.slot_width(s as usize);
        }
        vis_offsets.push(off);
        AvamAudioCache {
            n_frames,
            n_audio,
            audio: a,
            vis_offsets,
            vis: (0..n_frames)
                .map(|_| Mutex::new(VisFrame::default()))
                .collect(),
            reg: cpd.features(audio, n_frames),
        }
    }

    fn log_emissions(&self, cache: &AvamAudioCache, t: usize, visual: &[f64], out: &mut [f64]) {
        let view = &self.view;
        out.iter_mut().for_each(|o| *o = f64::NEG_INFINITY);
        let Some(mut f) = cache.frame(t) else { return };
        self.model
            .visual_cpd()
            .fill(&view.visual_sets, cache, t, visual, &mut f);
        let arow = &cache.audio[t * cache.n_audio..(t + 1) * cache.n_audio];
        for (e, o) in out.iter_mut().enumerate().take(view.emitters.len()) {
            *o = arow[view.emitter_audio[e] as usize] + f.ll[view.emitter_visual[e] as usize];
        }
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
        let view = &self.view;
        if !(gamma > 0.0 && gamma.is_finite())
            || e >= view.emitters.len()
            || num.len() < VISUAL_DIM
            || den.len() < VISUAL_DIM
        {
            return;
        }
        let Some(mut f) = cache.frame(t) else { return };
        self.model.visual_cpd().add_stats(
            &view.visual_sets,
            cache,
            &mut f,
            view.emitter_visual[e] as usize,
            t,
            visual,
            gamma,
            num,
            den,
        );
    }

    fn visual_global_mean(&self) -> Vec<f64> {
        self.model.d.visual_mean.clone()
    }

    fn audio_only_visual_cached(
        &self,
        cache: &AvamAudioCache,
        n_frames: usize,
        beam: Option<f64>,
    ) -> Result<Vec<f64>> {
        if cache.n_frames != n_frames {
            return Err(ModelError::Invalid(format!(
                "audio cache of {} frames for {n_frames}",
                cache.n_frames
            )));
        }
        self.audio_only_from_cache(cache, beam).map(|(_, v)| v)
    }
}
