//! Training steps the HMM systems share: frame statistics, label-based EM of the emitters,
//! MAP blending, canonical ordering of mixture components, embedded re-estimation.

use crate::data::{joint_features, joint_row, AvUtterance, JOINT_DIM};
use crate::error::{ModelError, Result};
use mouthsync_hmm::{
    DiagGmm, GmmAccumulator, GmmUpdateOptions, HmmAccumulator, HmmSet, SegmentSpec, TrainOptions,
    TrainUtterance, UtteranceSpec, VarianceFloor,
};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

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
