//! A small feed-forward network from a window of MFCC frames to the 90 visual parameters: the
//! non-linear audio-to-visual mean of the AVAM's visual stream ([`crate::avam::regress`]).
//!
//! Why a network: with the *true* phone state of every frame a linear regression from ±5 MFCC
//! frames reaches 4.70 % PNME at best (docs/results.md), so no linear CPD can bring the AVAM 8 %
//! below the AVPM; the remaining error is in eigenlips that depend non-linearly on the audio and
//! on a longer context than ±50 ms. Two ReLU layers over ±`context` frames give that map; the
//! DBN keeps its structure (the network is the mean of the visual node given its observed
//! audio parent), so eq. 8 stays closed-form.
//!
//! Training is minibatch AdamW on a squared or Huber loss in range-normalised units (the units
//! of PNME), for an ensemble of independently initialised members, with a fixed seed, a fixed split of every batch into two shards summed in order
//! (so the result does not depend on the thread count) and early stopping on held-out
//! training utterances (never the dev split). Matrix products are faer's, single-threaded per
//! shard.

use crate::data::{audio_moments, context_window, AvUtterance, AUDIO_DIM, VISUAL_DIM};
use crate::error::{ModelError, Result};
use crate::linalg::faer_op;
use faer::linalg::matmul::matmul;
use faer::{Accum, MatMut, MatRef, Par};
use mouthsync_data::{REGRESSION_WINDOW, STATIC_DIM};
use mouthsync_hmm::finite::all_finite;
use mouthsync_hmm::rng::SplitMix64;
use serde::{Deserialize, Serialize};
use std::borrow::Borrow;

/// Settings of the network and its training.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct NetworkConfig {
    /// Window offsets `−context, −context+stride, …, +context` frames.
    pub context: usize,
    /// Step between the window's frames.
    pub stride: usize,
    /// Widths of the hidden (ReLU) layers.
    pub hidden: Vec<usize>,
    /// Passes over the training frames (the best held-out epoch is kept).
    pub epochs: usize,
    /// Frames per minibatch.
    pub batch: usize,
    /// Adam's step size at the start (cosine-decayed to 5 % of it).
    pub learning_rate: f64,
    /// Decoupled weight decay (AdamW), per step and relative to the step size.
    pub weight_decay: f64,
    /// Every `holdout`-th training utterance is held out for early stopping (0: none, the
    /// last epoch is kept).
    pub holdout: usize,
    /// Seed of the initial weights and of the batch order.
    pub seed: u64,
    /// Independently initialised networks whose outputs are averaged (an ensemble: each
    /// member's errors are partly its own, so the average is closer than any one).
    pub members: usize,
    /// The training loss per parameter.
    pub loss: Loss,
    /// The output is averaged over frames `t − smooth … t + smooth`: the visual parameters
    /// are interpolated from 25 fps video, so the real trajectory is smooth over 40 ms, while
    /// the network predicts every frame on its own and its frame-to-frame jitter is error.
    pub smooth: usize,
}

/// Training loss of the network, on range-normalised errors.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub enum Loss {
    /// Squared error: the conditional mean.
    Squared,
    /// Huber loss with this threshold: squared below, absolute above (robust to the
    /// tracker's occasional outlier frames; PNME itself is an absolute error).
    Huber(f32),
}

impl Loss {
    fn value(self, e: f32) -> f32 {
        match self {
            Loss::Squared => e * e,
            Loss::Huber(d) => {
                let a = e.abs();
                if a <= d {
                    e * e
                } else {
                    2.0 * d * a - d * d
                }
            }
        }
    }
    fn derivative(self, e: f32) -> f32 {
        match self {
            Loss::Squared => 2.0 * e,
            Loss::Huber(d) => 2.0 * e.clamp(-d, d),
        }
    }
}

impl Default for NetworkConfig {
    fn default() -> Self {
        Self {
            context: 10,
            stride: 1,
            hidden: vec![256, 256],
            epochs: 12,
            batch: 256,
            learning_rate: 1e-3,
            weight_decay: 1e-4,
            holdout: 20,
            seed: 7,
            members: 1,
            loss: Loss::Squared,
            smooth: 0,
        }
    }
}

impl NetworkConfig {
    /// The settings of the shipped AVAM (dev-tuned, docs/results.md).
    pub fn shipped() -> Self {
        Self {
            members: 3,
            loss: Loss::Huber(0.03),
            smooth: 4,
            ..Self::default()
        }
    }

    pub(crate) fn validate(&self) -> Result<()> {
        let ok = self.context <= 50
            && self.stride >= 1
            && self.stride <= self.context.max(1)
            && !self.hidden.is_empty()
            && self.hidden.len() <= 4
            && self.hidden.iter().all(|&h| (1..=4096).contains(&h))
            && self.epochs >= 1
            && self.batch >= 2
            && self.learning_rate.is_finite()
            && self.learning_rate > 0.0
            && self.weight_decay.is_finite()
            && self.weight_decay >= 0.0
            && (1..=8).contains(&self.members)
            && self.smooth <= 25
            && match self.loss {
                Loss::Squared => true,
                Loss::Huber(d) => d.is_finite() && d > 0.0,
            };
        if ok {
            Ok(())
        } else {
            Err(ModelError::Invalid(format!(
                "network settings out of range: {self:?}"
            )))
        }
    }

    /// The window's frame offsets (no allocation: the windows are built per training frame).
    fn offsets(&self) -> impl Iterator<Item = i64> {
        let k = self.context as i64;
        (-k..=k).step_by(self.stride.max(1))
    }

    /// Inputs of the network: window frames × 39.
    pub fn input_dim(&self) -> usize {
        (2 * self.context / self.stride.max(1) + 1) * AUDIO_DIM
    }
}

/// Frames predicted per matrix product.
const BLOCK: usize = 512;

/// One affine layer `y = x W + b` (`W` row-major `n_in × n_out`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
struct Dense {
    n_in: usize,
    n_out: usize,
    w: Vec<f32>,
    b: Vec<f32>,
}

/// A trained network (module docs).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct AudioVisualNet {
    cfg: NetworkConfig,
    /// Standardisation of each MFCC dimension.
    in_mean: Vec<f32>,
    in_std: Vec<f32>,
    /// The outputs are `(v − out_mean) / out_scale` (training range per parameter).
    out_mean: Vec<f32>,
    out_scale: Vec<f32>,
    /// The members' layers (their outputs are averaged).
    members: Vec<Vec<Dense>>,
}

/// `out = x · w` for row-major slices (`x`: `n × k`, `w`: `k × m`).
fn gemm(out: &mut [f32], x: &[f32], w: &[f32], n: usize, k: usize, m: usize) {
    let dst = MatMut::from_row_major_slice_mut(out, n, m);
    let lhs = MatRef::from_row_major_slice(x, n, k);
    let rhs = MatRef::from_row_major_slice(w, k, m);
    faer_op(|| matmul(dst, Accum::Replace, lhs, rhs, 1.0f32, Par::Seq));
}

/// `out (k × m) += xᵀ · d` with `x`: `n × k`, `d`: `n × m`.
fn gemm_tn(out: &mut [f32], x: &[f32], d: &[f32], n: usize, k: usize, m: usize) {
    let dst = MatMut::from_row_major_slice_mut(out, k, m);
    let lhs = MatRef::from_row_major_slice(x, n, k).transpose();
    let rhs = MatRef::from_row_major_slice(d, n, m);
    faer_op(|| matmul(dst, Accum::Add, lhs, rhs, 1.0f32, Par::Seq));
}

/// `out (n × k) = d · wᵀ` with `d`: `n × m`, `w`: `k × m`.
fn gemm_nt(out: &mut [f32], d: &[f32], w: &[f32], n: usize, k: usize, m: usize) {
    let dst = MatMut::from_row_major_slice_mut(out, n, k);
    let lhs = MatRef::from_row_major_slice(d, n, m);
    let rhs = MatRef::from_row_major_slice(w, k, m).transpose();
    faer_op(|| matmul(dst, Accum::Replace, lhs, rhs, 1.0f32, Par::Seq));
}

impl AudioVisualNet {
    /// The settings it was trained with.
    pub fn config(&self) -> &NetworkConfig {
        &self.cfg
    }

    pub(crate) fn validate(&self) -> Result<()> {
        self.cfg.validate()?;
        let n_in = self.cfg.input_dim();
        let mut ok = self.in_mean.len() == AUDIO_DIM
            && self.in_std.len() == AUDIO_DIM
            && self.in_std.iter().all(|s| s.is_finite() && *s > 0.0)
            && self.out_mean.len() == VISUAL_DIM
            && self.out_scale.len() == VISUAL_DIM
            && self.out_scale.iter().all(|s| s.is_finite() && *s > 0.0)
            && self.members.len() == self.cfg.members;
        for layers in &self.members {
            ok &= layers.len() == self.cfg.hidden.len() + 1;
            let mut n_in = n_in;
            for (i, l) in layers.iter().enumerate() {
                let want = self.cfg.hidden.get(i).copied().unwrap_or(VISUAL_DIM);
                ok &= l.n_in == n_in
                    && l.n_out == want
                    && l.w.len() == l.n_in * l.n_out
                    && l.b.len() == l.n_out
                    && all_finite(&l.w)
                    && all_finite(&l.b);
                n_in = l.n_out;
            }
        }
        if ok {
            Ok(())
        } else {
            Err(ModelError::Invalid("inconsistent network tables".into()))
        }
    }

    /// The standardised windows of frames `t0 .. t0 + n` (edges repeated) into `out`
    /// (`n × input_dim`).
    fn windows(&self, audio: &[f32], n_frames: usize, t0: usize, n: usize, out: &mut [f32]) {
        let p = self.cfg.input_dim();
        for (i, row) in out.chunks_exact_mut(p).take(n).enumerate() {
            context_window(audio, n_frames, t0 + i, self.cfg.offsets(), row);
            for frame in row.chunks_exact_mut(AUDIO_DIM) {
                for ((x, m), s) in frame.iter_mut().zip(&self.in_mean).zip(&self.in_std) {
                    *x = (*x - m) / s;
                }
            }
        }
    }

    /// The visual mean of every frame of an utterance (`audio` row-major `T × 39`), row-major
    /// `T × 90` in the training data's units: the average of the members' outputs.
    ///
    /// Where the input's deltas and accelerations are the regressions of its statics (see
    /// [`StaticsFirstLayers`]) the inner frames read a window of statics through each member's
    /// first layer re-expressed on them (377 inputs instead of 819, the same outputs to float
    /// rounding); the frames near the ends, and input made any other way, read the 39-dimensional
    /// windows.
    pub fn predict(&self, audio: &[f32], n_frames: usize) -> Vec<f64> {
        if n_frames == 0 || audio.len() < n_frames * AUDIO_DIM || self.members.is_empty() {
            return vec![0.0f64; n_frames * VISUAL_DIM];
        }
        let audio = &audio[..n_frames * AUDIO_DIM];
        let fast = StaticsFirstLayers::of(self, audio, n_frames);
        self.predict_with(audio, n_frames, fast.as_ref())
    }

    /// [`Self::predict`] of checked input (`audio` exactly `n_frames × 39`, members present),
    /// the inner frames through `fast` when given.
    fn predict_with(
        &self,
        audio: &[f32],
        n_frames: usize,
        fast: Option<&StaticsFirstLayers>,
    ) -> Vec<f64> {
        let mut out = vec![0.0f64; n_frames * VISUAL_DIM];
        let inner = fast.map_or(0..0, |f| f.frames.clone());
        let p = self.cfg.input_dim();
        let share = 1.0 / self.members.len() as f32;
        let (mut acts, mut scratch) = (Vec::new(), Vec::new());
        let mut firsts = vec![Vec::new(); self.members.len()];
        let mut pair_scratch = PairScratch::default();
        for (range, statics) in [
            (0..inner.start, None),
            (inner.clone(), fast),
            (inner.end.max(inner.start)..n_frames, None),
        ] {
            let mut x = match statics {
                Some(_) => Vec::new(),
                None => vec![0.0f32; BLOCK.min(range.len()) * p],
            };
            for t0 in range.clone().step_by(BLOCK) {
                let n = BLOCK.min(range.end - t0);
                let mut y = vec![0.0f32; n * VISUAL_DIM];
                match statics {
                    // `frames` holds whole pairs and `BLOCK` is even.
                    Some(f) => f.first_outputs(t0, n / 2, &mut firsts, &mut pair_scratch),
                    None => self.windows(audio, n_frames, t0, n, &mut x),
                }
                for (m, layers) in self.members.iter().enumerate() {
                    // `validate`: every member has a hidden layer and an output layer.
                    let Some((output, hidden)) = layers[1..].split_last() else {
                        continue;
                    };
                    match statics {
                        Some(_) => {
                            acts.resize_with(1 + hidden.len(), Vec::new);
                            std::mem::swap(&mut acts[0], &mut firsts[m]);
                            rest_into(hidden, n, &mut acts, false);
                            std::mem::swap(&mut acts[0], &mut firsts[m]);
                        }
                        None => layers_into(&layers[0], hidden, &x[..n * p], n, &mut acts, false),
                    }
                    if let Some(h) = acts.last() {
                        add_output(output, h, n, share, &mut y, &mut scratch);
                    }
                }
                for (i, row) in y.chunks_exact(VISUAL_DIM).enumerate() {
                    let o = &mut out[(t0 + i) * VISUAL_DIM..(t0 + i + 1) * VISUAL_DIM];
                    for d in 0..VISUAL_DIM {
                        o[d] = (row[d] * self.out_scale[d] + self.out_mean[d]) as f64;
                    }
                }
            }
        }
        moving_average(&mut out, n_frames, VISUAL_DIM, self.cfg.smooth);
        out
    }

    /// Trains the network on every frame of `utts` (module docs); `progress` gets one line
    /// per epoch.
    pub fn train<U: Borrow<AvUtterance> + Sync>(
        utts: &[U],
        cfg: &NetworkConfig,
        progress: &dyn Fn(&str),
    ) -> Result<Self> {
        cfg.validate()?;
        let utts: Vec<&AvUtterance> = utts.iter().map(Borrow::borrow).collect();
        let n_total: usize = utts.iter().map(|u| u.n_frames).sum();
        if n_total == 0 {
            return Err(ModelError::NoData("network without training frames".into()));
        }
        if utts.iter().any(|u| {
            u.audio.len() != u.n_frames * AUDIO_DIM || u.visual.len() != u.n_frames * VISUAL_DIM
        }) {
            return Err(ModelError::Invalid(
                "network: an utterance's audio or visual rows do not match its frame count".into(),
            ));
        }
        // Input standardisation per MFCC dimension; output normalisation by the range.
        let (in_mean, in_std) = audio_moments(utts.iter().copied());
        let mut vsum = vec![0.0f64; VISUAL_DIM];
        for u in &utts {
            for row in u.visual.chunks_exact(VISUAL_DIM) {
                for d in 0..VISUAL_DIM {
                    vsum[d] += row[d] as f64;
                }
            }
        }
        let nf = n_total as f64;
        let out_mean: Vec<f32> = vsum.iter().map(|s| (s / nf) as f32).collect();
        let out_scale =
            mouthsync_data::Normaliser::fit_rows(utts.iter().map(|u| u.visual.as_slice()))
                .ok_or_else(|| ModelError::NoData("network without training frames".into()))?
                .range;
        let mut net = AudioVisualNet {
            cfg: cfg.clone(),
            in_mean: in_mean.iter().map(|&m| m as f32).collect(),
            in_std: in_std.iter().map(|&s| s as f32).collect(),
            out_mean,
            out_scale,
            members: Vec::new(),
        };
        // Frames of the training and held-out utterances.
        let held = |i: usize| cfg.holdout > 1 && i % cfg.holdout == cfg.holdout - 1;
        let mut train_frames: Vec<(u32, u32)> = Vec::new();
        let mut held_frames: Vec<(u32, u32)> = Vec::new();
        for (i, u) in utts.iter().enumerate() {
            let dst = if held(i) {
                &mut held_frames
            } else {
                &mut train_frames
            };
            dst.extend((0..u.n_frames).map(|t| (i as u32, t as u32)));
        }
        if train_frames.len() < cfg.batch {
            return Err(ModelError::NoData(format!(
                "network: {} training frames, fewer than one batch",
                train_frames.len()
            )));
        }
        let data = TrainingFrames {
            net: &net,
            utts: &utts,
            held: &held_frames,
        };
        let mut members = Vec::with_capacity(cfg.members);
        for m in 0..cfg.members {
            let seed = cfg.seed.wrapping_add(m as u64 * 0x9E37_79B9);
            members.push(data.train_member(&mut train_frames, seed, m, progress)?);
        }
        net.members = members;
        net.validate()?;
        Ok(net)
    }
}

/// The frames one network is trained on, with the normalisation they are read through.
struct TrainingFrames<'a> {
    net: &'a AudioVisualNet,
    utts: &'a [&'a AvUtterance],
    held: &'a [(u32, u32)],
}

impl TrainingFrames<'_> {
    /// Windows and normalised targets of `frames` into `x`, `y`.
    fn gather(&self, frames: &[(u32, u32)], x: &mut Vec<f32>, y: &mut Vec<f32>) {
        let p = self.net.cfg.input_dim();
        x.resize(frames.len() * p, 0.0);
        y.resize(frames.len() * VISUAL_DIM, 0.0);
        for (i, &(ui, t)) in frames.iter().enumerate() {
            let u = self.utts[ui as usize];
            self.net.windows(
                &u.audio,
                u.n_frames,
                t as usize,
                1,
                &mut x[i * p..(i + 1) * p],
            );
            let v = u.visual_row(t as usize);
            for d in 0..VISUAL_DIM {
                y[i * VISUAL_DIM + d] = (v[d] - self.net.out_mean[d]) / self.net.out_scale[d];
            }
        }
    }

    /// Mean loss per parameter of `layers` on the held-out frames (NaN without any).
    fn held_loss(&self, layers: &[Dense]) -> f64 {
        if self.held.is_empty() {
            return f64::NAN;
        }
        let (mut x, mut y) = (Vec::new(), Vec::new());
        let mut tot = 0.0;
        for c in self.held.chunks(1024) {
            self.gather(c, &mut x, &mut y);
            let acts = forward(&layers[0], &layers[1..], &x, c.len());
            let out = acts.last().map(Vec::as_slice).unwrap_or(&[]);
            tot += out
                .iter()
                .zip(&y)
                .map(|(&a, &b)| self.net.cfg.loss.value(a - b) as f64)
                .sum::<f64>();
        }
        tot / (self.held.len() * VISUAL_DIM) as f64
    }

    /// One member: He-initialised layers (the output layer small, so training starts near
    /// the mean), Adam over shuffled minibatches, the best held-out epoch kept.
    fn train_member(
        &self,
        frames: &mut [(u32, u32)],
        seed: u64,
        member: usize,
        progress: &dyn Fn(&str),
    ) -> Result<Vec<Dense>> {
        let cfg = &self.net.cfg;
        let mut rng = SplitMix64::new(seed);
        let mut layers = Vec::new();
        let mut n_in = cfg.input_dim();
        for (i, &n_out) in cfg
            .hidden
            .iter()
            .chain(std::iter::once(&VISUAL_DIM))
            .enumerate()
        {
            let sd = if i < cfg.hidden.len() {
                (2.0 / n_in as f64).sqrt()
            } else {
                (0.1 / n_in as f64).sqrt()
            };
            let w = (0..n_in * n_out)
                .map(|_| (rng.normal() * sd) as f32)
                .collect();
            layers.push(Dense {
                n_in,
                n_out,
                w,
                b: vec![0.0; n_out],
            });
            n_in = n_out;
        }
        let zeros = |layers: &[Dense]| -> Vec<(Vec<f32>, Vec<f32>)> {
            layers
                .iter()
                .map(|l| (vec![0.0; l.w.len()], vec![0.0; l.b.len()]))
                .collect()
        };
        let mut m1 = zeros(&layers);
        let mut m2 = zeros(&layers);
        let steps_per_epoch = frames.len() / cfg.batch;
        let total_steps = (steps_per_epoch * cfg.epochs).max(1);
        let (b1, b2, eps) = (0.9f64, 0.999f64, 1e-8f64);
        let mut step = 0usize;
        let mut best: Option<(f64, Vec<Dense>)> = None;
        let half = cfg.batch / 2;
        let (mut xa, mut ya, mut xb, mut yb) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
        let (mut ga, mut gb) = (zeros(&layers), zeros(&layers));
        for epoch in 0..cfg.epochs {
            // Fisher–Yates with the seeded generator.
            for i in (1..frames.len()).rev() {
                let j = rng.range(0, i + 1);
                frames.swap(i, j);
            }
            let mut epoch_loss = 0.0;
            for batch in frames.chunks_exact(cfg.batch) {
                let (fa, fb) = batch.split_at(half);
                self.gather(fa, &mut xa, &mut ya);
                self.gather(fb, &mut xb, &mut yb);
                for (w, b) in ga.iter_mut().chain(gb.iter_mut()) {
                    w.fill(0.0);
                    b.fill(0.0);
                }
                let (la, lb) = rayon::join(
                    || shard_gradient(&layers, cfg.loss, &xa, &ya, fa.len(), &mut ga),
                    || shard_gradient(&layers, cfg.loss, &xb, &yb, fb.len(), &mut gb),
                );
                epoch_loss += la + lb;
                step += 1;
                let done = step as f64 / total_steps as f64;
                let lr = cfg.learning_rate
                    * (0.05 + 0.95 * 0.5 * (1.0 + (std::f64::consts::PI * done).cos()));
                let bc1 = 1.0 - b1.powi(step as i32);
                let bc2 = 1.0 - b2.powi(step as i32);
                let scale = 1.0 / cfg.batch as f32;
                for (li, layer) in layers.iter_mut().enumerate() {
                    let (m1w, m1b) = &mut m1[li];
                    let (m2w, m2b) = &mut m2[li];
                    let groups = [
                        (
                            &mut layer.w,
                            &ga[li].0,
                            &gb[li].0,
                            m1w,
                            m2w,
                            cfg.weight_decay,
                        ),
                        (&mut layer.b, &ga[li].1, &gb[li].1, m1b, m2b, 0.0),
                    ];
                    for (param, g1, g2, m, v, decay) in groups {
                        for i in 0..param.len() {
                            let g = ((g1[i] + g2[i]) * scale) as f64;
                            let mi = b1 * m[i] as f64 + (1.0 - b1) * g;
                            let vi = b2 * v[i] as f64 + (1.0 - b2) * g * g;
                            m[i] = mi as f32;
                            v[i] = vi as f32;
                            let upd =
                                (mi / bc1) / ((vi / bc2).sqrt() + eps) + decay * param[i] as f64;
                            param[i] -= (lr * upd) as f32;
                        }
                    }
                }
            }
            let tl = epoch_loss / (steps_per_epoch * cfg.batch) as f64;
            let hl = self.held_loss(&layers);
            progress(&format!(
                "network {}/{} epoch {}/{}: train {:.5}, held-out {:.5}",
                member + 1,
                cfg.members,
                epoch + 1,
                cfg.epochs,
                tl,
                hl
            ));
            if !tl.is_finite() {
                return Err(ModelError::Invalid(
                    "network training diverged (non-finite loss)".into(),
                ));
            }
            let better = match &best {
                None => true,
                Some((b, _)) => hl.is_nan() || hl < *b,
            };
            if better {
                best = Some((if hl.is_nan() { f64::INFINITY } else { hl }, layers.clone()));
            }
        }
        Ok(best.map_or(layers, |(_, l)| l))
    }
}

/// Each member's first layer re-expressed on a window of static cepstra, for input whose deltas
/// and accelerations are the regressions of its statics.
///
/// Why it holds: a delta is a fixed linear filter of its static column, and an acceleration the
/// same filter applied twice. Per-column affine normalisation (per-utterance CMVN, or none)
/// keeps that relation up to a scale and an offset per column, `x_Δ(u) = r · (w ∗ s)(u) + q`,
/// where `s` is the normalised static column. So the first layer's inputs, and hence its
/// output, are an affine function of the statics of frames `t − context − 4 … t + context + 4`
/// (29 × 13 = 377 numbers where the 39-dimensional window has 21 × 39 = 819).
///
/// Nothing is assumed: `r` and `q` are fitted to the input by least squares and the relation is
/// checked on every frame it is used for; input that does not satisfy it (causal CMVN, other
/// regression windows, features made another way) keeps the general path.
struct StaticsFirstLayers {
    /// The utterance's normalised statics, row-major `T × 13`.
    statics: Vec<f32>,
    /// Frames the window starts before the frame it is for.
    lead: usize,
    /// The frames whose windows lie where the relation was checked.
    frames: std::ops::Range<usize>,
    /// Every member's first layer on the `span × 13` statics, all members side by side, as the
    /// three products of two frames at once ([`PairLayers`]).
    pairs: PairLayers,
    /// The members' first-layer widths, in the order `pairs` holds them.
    widths: Vec<usize>,
}

/// Largest departure from the fitted relation, per unit of the column's size, accepted as
/// float rounding: the deltas are rounded to `f32` once and the accelerations twice, ~10⁻⁷ of
/// their size, while causal CMVN departs by 10⁻³ and more.
const RELATION_TOLERANCE: f64 = 1e-5;

/// HTK's regression filter of half-width [`REGRESSION_WINDOW`], taps `−W..=W`.
fn regression_filter() -> Vec<f64> {
    let w = REGRESSION_WINDOW as i64;
    let norm = 2.0 * (1..=w).map(|t| (t * t) as f64).sum::<f64>();
    (-w..=w).map(|t| t as f64 / norm).collect()
}

/// The full convolution of two filters.
fn convolve(a: &[f64], b: &[f64]) -> Vec<f64> {
    let mut out = vec![0.0; a.len() + b.len() - 1];
    for (i, x) in a.iter().enumerate() {
        for (j, y) in b.iter().enumerate() {
            out[i + j] += x * y;
        }
    }
    out
}

impl StaticsFirstLayers {
    /// The re-expressed first layers for `audio` (`n_frames × 39`), or `None` when the input
    /// does not satisfy the relation or is too short to gain from it.
    fn of(net: &AudioVisualNet, audio: &[f32], n_frames: usize) -> Option<Self> {
        let delta = regression_filter();
        let filters = [vec![1.0], delta.clone(), convolve(&delta, &delta)];
        let reach = filters[2].len() / 2; // frames an acceleration reads either side
        let context = net.cfg.context;
        let lead = context + reach;
        let span = 2 * lead + 1;
        // The relation is checked on frames `reach .. n − reach` (no end frame repeated), which
        // the windows of frames `lead .. n − lead` read.
        if n_frames < 2 * lead + BLOCK / 8 {
            return None;
        }
        let statics: Vec<f32> = audio
            .chunks_exact(AUDIO_DIM)
            .flat_map(|row| &row[..STATIC_DIM])
            .copied()
            .collect();
        // (scale, offset) of every column: the statics are themselves (1, 0).
        let mut relation = vec![(1.0f64, 0.0f64); AUDIO_DIM];
        for (j, rel) in relation.iter_mut().enumerate().skip(STATIC_DIM) {
            *rel = fit_relation(
                audio,
                &statics,
                n_frames,
                j,
                &filters[j / STATIC_DIM],
                reach,
            )?;
        }
        let offsets: Vec<i64> = net.cfg.offsets().collect();
        let re = Reexpression {
            net,
            offsets: &offsets,
            filters: &filters,
            relation: &relation,
            lead,
            span,
        };
        let layers: Vec<Dense> = net.members.iter().map(|m| re.first_layer(&m[0])).collect();
        // The frames go in pairs: an odd one out at the end takes the general path.
        let end = n_frames - lead - (n_frames - 2 * lead) % 2;
        Some(Self {
            statics,
            lead,
            frames: lead..end,
            pairs: PairLayers::new(&layers, span),
            widths: layers.iter().map(|l| l.n_out).collect(),
        })
    }

    /// The first layers' outputs (ReLU applied) of frames `t0 .. t0 + 2·pairs` (inside
    /// [`Self::frames`]), member `m`'s into `outs[m]` (`2·pairs × n_out`), through
    /// [`PairLayers`]; `scratch` holds the windows and the three products.
    fn first_outputs(
        &self,
        t0: usize,
        pairs: usize,
        outs: &mut [Vec<f32>],
        scratch: &mut PairScratch,
    ) {
        let pl = &self.pairs;
        let (ne, no) = (pl.even_taps, pl.even_taps - 1);
        let d = STATIC_DIM;
        let s = |k: usize| &self.statics[(t0 - self.lead + k) * d..(t0 - self.lead + k + 1) * d];
        let PairScratch {
            xa,
            xd,
            xp,
            a,
            dd,
            p,
        } = scratch;
        // Rows: A and P one per pair, D one more (pair p + 1's is read by pair p).
        xa.clear();
        xd.clear();
        xp.clear();
        for q in 0..=pairs {
            for j in 0..no {
                xd.extend_from_slice(s(2 * q + 2 * j + 1));
            }
            if q == pairs {
                break;
            }
            for j in 0..ne {
                let (u0, u1) = (s(2 * q + 2 * j), s(2 * q + 2 * j + 1));
                xa.extend_from_slice(u0);
                xp.extend(u0.iter().zip(u1).map(|(x, y)| x + y));
            }
        }
        let total = pl.bias.len();
        for (buf, rows) in [(&mut *a, pairs), (&mut *dd, pairs + 1), (&mut *p, pairs)] {
            buf.truncate(rows * total);
            buf.resize(rows * total, 0.0);
        }
        gemm(a, xa, &pl.even, pairs, ne * d, total);
        gemm(dd, xd, &pl.odd, pairs + 1, no * d, total);
        gemm(p, xp, &pl.sum, pairs, ne * d, total);
        let mut col = 0;
        for (out, &w) in outs.iter_mut().zip(&self.widths) {
            out.truncate(2 * pairs * w);
            out.resize(2 * pairs * w, 0.0);
            let bias = &pl.bias[col..col + w];
            for q in 0..pairs {
                let r = q * total + col;
                let (aq, pq) = (&a[r..r + w], &p[r..r + w]);
                let (dq, dn) = (&dd[r..r + w], &dd[r + total..r + total + w]);
                let (even, odd) = out[2 * q * w..(2 * q + 2) * w].split_at_mut(w);
                for k in 0..w {
                    even[k] = (bias[k] + (aq[k] + dq[k])).max(0.0);
                    odd[k] = (bias[k] + ((pq[k] - aq[k]) - dn[k])).max(0.0);
                }
            }
            col += w;
        }
    }
}

/// Buffers of [`StaticsFirstLayers::first_outputs`].
#[derive(Default)]
struct PairScratch {
    xa: Vec<f32>,
    xd: Vec<f32>,
    xp: Vec<f32>,
    a: Vec<f32>,
    dd: Vec<f32>,
    p: Vec<f32>,
}

/// A first layer on statics is a filter over time, `h(t) = b + Σ_i W_i u(t + i)` with taps
/// `W_i` (`13 × n_out`, `i < span`) and `u(k)` the statics of frame `k − lead`. Two frames at
/// once cost three half-length filters instead of four (the two-parallel fast FIR, Karatsuba's
/// step over time): with `A(p) = Σ_j W_2j u(2p + 2j)`, `D(p) = Σ_j W_2j+1 u(2p + 2j + 1)` and
/// `P(p) = Σ_j (W_2j + W_2j−1)(u(2p + 2j) + u(2p + 2j + 1))`,
/// `h(2p) = b + A(p) + D(p)` and `h(2p + 1) = b + P(p) − A(p) − D(p + 1)`: 3/4 of the products
/// for the price of a few additions per output, the same function to `f32` rounding. The
/// members' layers side by side, so that the three products serve all of them.
#[derive(Clone, Debug)]
struct PairLayers {
    /// Taps of the even filter (`W_2j`); the odd filter has one fewer.
    even_taps: usize,
    /// `even_taps · 13 × Σ n_out` row-major: `W_2j`.
    even: Vec<f32>,
    /// `(even_taps − 1) · 13 × Σ n_out`: `W_2j+1`.
    odd: Vec<f32>,
    /// `even_taps · 13 × Σ n_out`: `W_2j + W_2j−1` (`W_−1 = 0`).
    sum: Vec<f32>,
    /// The members' biases side by side.
    bias: Vec<f32>,
}

impl PairLayers {
    /// From every member's first layer on `span` (odd) frames of statics.
    fn new(layers: &[Dense], span: usize) -> Self {
        let d = STATIC_DIM;
        let even_taps = span.div_ceil(2);
        let total: usize = layers.iter().map(|l| l.n_out).sum();
        fn tap(l: &Dense, i: usize, r: usize) -> &[f32] {
            &l.w[(i * STATIC_DIM + r) * l.n_out..(i * STATIC_DIM + r + 1) * l.n_out]
        }
        let (mut even, mut odd, mut sum) = (
            vec![0.0f32; even_taps * d * total],
            vec![0.0f32; (even_taps - 1) * d * total],
            vec![0.0f32; even_taps * d * total],
        );
        let mut col = 0;
        for l in layers {
            for j in 0..even_taps {
                for r in 0..d {
                    let row = (j * d + r) * total + col;
                    even[row..row + l.n_out].copy_from_slice(tap(l, 2 * j, r));
                    let s = &mut sum[row..row + l.n_out];
                    s.copy_from_slice(tap(l, 2 * j, r));
                    if j > 0 {
                        s.iter_mut()
                            .zip(tap(l, 2 * j - 1, r))
                            .for_each(|(a, &b)| *a += b);
                    }
                    if j + 1 < even_taps {
                        odd[row..row + l.n_out].copy_from_slice(tap(l, 2 * j + 1, r));
                    }
                }
            }
            col += l.n_out;
        }
        Self {
            even_taps,
            even,
            odd,
            sum,
            bias: layers.iter().flat_map(|l| l.b.iter().copied()).collect(),
        }
    }
}

/// What re-expressing a first layer on statics needs: the window's offsets, the filters of
/// the statics, deltas and accelerations, every column's fitted relation, and the statics
/// window's lead and span.
struct Reexpression<'a> {
    net: &'a AudioVisualNet,
    offsets: &'a [i64],
    filters: &'a [Vec<f64>; 3],
    relation: &'a [(f64, f64)],
    lead: usize,
    span: usize,
}

impl Reexpression<'_> {
    /// `first` on the statics: every input `j` of window frame `o` is
    /// `(r_j (filter_j ∗ s)(t + o) + q_j − mean_j) / std_j`, so its weight row is spread over
    /// the statics its filter reads and its constant part moves into the bias.
    fn first_layer(&self, first: &Dense) -> Dense {
        // Compiled for AVX2 where the machine has it: the same separate multiplies and adds in
        // the same order (Rust does not fuse them), eight lanes instead of four.
        #[cfg(target_arch = "x86_64")]
        let (w, b) = if mouthsync_hmm::simd::avx2() {
            // SAFETY: AVX2 was detected on this machine.
            unsafe { first_layer_avx2(self, first) }
        } else {
            first_layer_body(self, first)
        };
        #[cfg(not(target_arch = "x86_64"))]
        let (w, b) = first_layer_body(self, first);
        Dense {
            n_in: self.span * STATIC_DIM,
            n_out: first.n_out,
            w,
            b,
        }
    }
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn first_layer_avx2(re: &Reexpression<'_>, first: &Dense) -> (Vec<f32>, Vec<f32>) {
    first_layer_body(re, first)
}

/// The weights and bias of [`Reexpression::first_layer`].
#[inline(always)]
fn first_layer_body(re: &Reexpression<'_>, first: &Dense) -> (Vec<f32>, Vec<f32>) {
    let n_out = first.n_out;
    // Each weight gathers at most 1 + 4 + 9 terms (a static, its delta's and its
    // acceleration's non-zero taps): f32 sums; the bias gathers all 819 in f64.
    let mut w = vec![0.0f32; re.span * STATIC_DIM * n_out];
    let mut b: Vec<f64> = first.b.iter().map(|&v| f64::from(v)).collect();
    for (oi, &o) in re.offsets.iter().enumerate() {
        for (j, &(r, q)) in re.relation.iter().enumerate() {
            let row = &first.w[(oi * AUDIO_DIM + j) * n_out..(oi * AUDIO_DIM + j + 1) * n_out];
            let std = f64::from(re.net.in_std[j]);
            let constant = (q - f64::from(re.net.in_mean[j])) / std;
            for (bi, &wi) in b.iter_mut().zip(row) {
                *bi += f64::from(wi) * constant;
            }
            let filter = &re.filters[j / STATIC_DIM];
            let half = (filter.len() / 2) as i64;
            for (k, &tap) in filter.iter().enumerate() {
                let g = (r * tap / std) as f32;
                if g == 0.0 {
                    continue;
                }
                let m = (re.lead as i64 + o + k as i64 - half) as usize;
                let out = &mut w[(m * STATIC_DIM + j % STATIC_DIM) * n_out..][..n_out];
                for (acc, &wi) in out.iter_mut().zip(row) {
                    *acc += wi * g;
                }
            }
        }
    }
    (w, b.into_iter().map(|v| v as f32).collect())
}

/// The scale and offset by which column `j` of `audio` is `filter` applied to its static column
/// (`statics`, `T × 13`), least squares over frames `reach .. n − reach`, or `None` when some
/// frame there departs from it by more than rounding.
fn fit_relation(
    audio: &[f32],
    statics: &[f32],
    n: usize,
    j: usize,
    filter: &[f64],
    reach: usize,
) -> Option<(f64, f64)> {
    let d = j % STATIC_DIM;
    let half = filter.len() / 2;
    let filtered = |u: usize| -> f64 {
        filter
            .iter()
            .enumerate()
            .map(|(k, &tap)| tap * f64::from(statics[(u + k - half) * STATIC_DIM + d]))
            .sum()
    };
    let frames = reach..n - reach;
    let g: Vec<f64> = frames.clone().map(filtered).collect();
    let x: Vec<f64> = frames
        .map(|u| f64::from(audio[u * AUDIO_DIM + j]))
        .collect();
    let count = g.len() as f64;
    let (mut sg, mut sx, mut sgg, mut sgx) = (0.0f64, 0.0f64, 0.0f64, 0.0f64);
    for (&g, &x) in g.iter().zip(&x) {
        sg += g;
        sx += x;
        sgg += g * g;
        sgx += g * x;
    }
    let (mg, mx) = (sg / count, sx / count);
    let vg = sgg / count - mg * mg;
    let r = if vg > 1e-12 {
        (sgx / count - mg * mx) / vg
    } else {
        0.0
    };
    let q = mx - r * mg;
    let size = 1.0 + (sgg / count).sqrt() * r.abs() + mx.abs();
    g.iter()
        .zip(&x)
        .all(|(&g, &x)| (x - (r * g + q)).abs() <= RELATION_TOLERANCE * size)
        .then_some((r, q))
}

/// Replaces every row of `x` (`n × dim`) by the mean of rows `t − k … t + k` (clipped at the
/// ends), by running sums.
fn moving_average(x: &mut [f64], n: usize, dim: usize, k: usize) {
    if k == 0 || n < 2 {
        return;
    }
    let src = x.to_vec();
    let mut acc = vec![0.0f64; dim];
    let (mut lo, mut hi) = (0usize, 0usize); // rows lo..hi are in `acc`
    for t in 0..n {
        let (a, b) = (t.saturating_sub(k), (t + k + 1).min(n));
        while hi < b {
            acc.iter_mut()
                .zip(&src[hi * dim..(hi + 1) * dim])
                .for_each(|(s, &v)| *s += v);
            hi += 1;
        }
        while lo < a {
            acc.iter_mut()
                .zip(&src[lo * dim..(lo + 1) * dim])
                .for_each(|(s, &v)| *s -= v);
            lo += 1;
        }
        let w = 1.0 / (b - a) as f64;
        x[t * dim..(t + 1) * dim]
            .iter_mut()
            .zip(&acc)
            .for_each(|(o, &s)| *o = s * w);
    }
}

/// Forward pass of `n` rows through `first` then `rest`; returns every layer's output (the last
/// one linear).
fn forward(first: &Dense, rest: &[Dense], x: &[f32], n: usize) -> Vec<Vec<f32>> {
    let mut acts = Vec::new();
    forward_into(first, rest, x, n, &mut acts);
    acts
}

/// [`forward`] into `acts`, whose buffers are reused from call to call.
fn forward_into(first: &Dense, rest: &[Dense], x: &[f32], n: usize, acts: &mut Vec<Vec<f32>>) {
    layers_into(first, rest, x, n, acts, true);
}

/// `n` rows through `first` then `rest` into `acts` (one buffer a layer, reused): ReLU after
/// every layer, except after the last one when `linear_last`.
fn layers_into(
    first: &Dense,
    rest: &[Dense],
    x: &[f32],
    n: usize,
    acts: &mut Vec<Vec<f32>>,
    linear_last: bool,
) {
    acts.resize_with(1 + rest.len(), Vec::new);
    affine_into(&mut acts[0], first, x, n, !linear_last || !rest.is_empty());
    rest_into(rest, n, acts, linear_last);
}

/// `y = x W + b` for `n` rows, ReLU after when `relu`; a reused `y` is not cleared first (the
/// product replaces every element).
fn affine_into(y: &mut Vec<f32>, l: &Dense, x: &[f32], n: usize, relu: bool) {
    y.truncate(n * l.n_out);
    y.resize(n * l.n_out, 0.0);
    gemm(y, x, &l.w, n, l.n_in, l.n_out);
    for row in y.chunks_exact_mut(l.n_out) {
        for (v, &b) in row.iter_mut().zip(&l.b) {
            *v += b;
            if relu && *v < 0.0 {
                *v = 0.0;
            }
        }
    }
}

/// The layers after the first, `acts[0]` holding its outputs (ReLU applied): as
/// [`layers_into`].
fn rest_into(rest: &[Dense], n: usize, acts: &mut Vec<Vec<f32>>, linear_last: bool) {
    let depth = 1 + rest.len();
    acts.resize_with(depth, Vec::new);
    for (k, l) in rest.iter().enumerate() {
        let li = k + 1;
        let (done, todo) = acts.split_at_mut(li);
        affine_into(
            &mut todo[0],
            l,
            &done[li - 1],
            n,
            !linear_last || li + 1 < depth,
        );
    }
}

/// `y += share · (h W + b)` row by row over the non-zero entries of `h`, found eight at a
/// time; `acc`: `out.n_out` values of scratch.
#[inline(always)]
fn add_sparse_rows(out: &Dense, h: &[f32], share: f32, y: &mut [f32], acc: &mut [f32]) {
    const GROUP: usize = 8;
    for (yr, hr) in y.chunks_exact_mut(out.n_out).zip(h.chunks_exact(out.n_in)) {
        acc.iter_mut().for_each(|a| *a = 0.0);
        for (g, group) in hr.chunks(GROUP).enumerate() {
            // Any bit but the sign set: a non-zero (or NaN) entry, whose row is added (`!=`
            // holds for NaN too, so it propagates as through the product).
            if group.iter().fold(0u32, |a, &v| a | (v.to_bits() << 1)) == 0 {
                continue;
            }
            for (j, &hi) in group.iter().enumerate() {
                if hi != 0.0 {
                    let i = g * GROUP + j;
                    let w = &out.w[i * out.n_out..(i + 1) * out.n_out];
                    acc.iter_mut().zip(w).for_each(|(a, &wv)| *a += hi * wv);
                }
            }
        }
        for ((o, &a), &b) in yr.iter_mut().zip(acc.iter()).zip(&out.b) {
            *o += share * (a + b);
        }
    }
}

/// [`add_sparse_rows`] compiled for AVX2.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn add_sparse_rows_avx2(out: &Dense, h: &[f32], share: f32, y: &mut [f32], acc: &mut [f32]) {
    add_sparse_rows(out, h, share, y, acc)
}

/// Densest last hidden layer (non-zero fraction) for which the output layer is summed over
/// the non-zero inputs rather than as a matrix product.
const SPARSE_OUTPUT_DENSITY: f64 = 0.2;

/// `y += share · (h W + b)` for the `n` rows of `h`, the last hidden layer's outputs (`y`:
/// `n × out.n_out`). ReLU leaves most of them at exactly zero (98 % in the shipped networks, on
/// speech), so a sparse block adds the weight rows of its non-zero inputs only; a dense one is
/// a matrix product into `scratch`.
fn add_output(out: &Dense, h: &[f32], n: usize, share: f32, y: &mut [f32], scratch: &mut Vec<f32>) {
    let h = &h[..n * out.n_in];
    let nonzero = h.iter().filter(|&&v| v != 0.0).count();
    if nonzero as f64 > SPARSE_OUTPUT_DENSITY * h.len() as f64 {
        affine_into(scratch, out, h, n, false);
        y.iter_mut()
            .zip(scratch.iter())
            .for_each(|(o, &v)| *o += share * v);
        return;
    }
    scratch.truncate(out.n_out);
    scratch.resize(out.n_out, 0.0);
    #[cfg(target_arch = "x86_64")]
    if mouthsync_hmm::simd::avx2() {
        // SAFETY: AVX2 was detected on this machine.
        return unsafe { add_sparse_rows_avx2(out, h, share, y, scratch) };
    }
    add_sparse_rows(out, h, share, y, scratch)
}

/// Gradient of the loss of one shard (`x`: `n × p` windows, `y`: `n × 90` normalised targets)
/// added into `grads` (one `(dW, db)` per layer); returns the summed loss per parameter.
fn shard_gradient(
    layers: &[Dense],
    loss: Loss,
    x: &[f32],
    y: &[f32],
    n: usize,
    grads: &mut [(Vec<f32>, Vec<f32>)],
) -> f64 {
    let acts = forward(&layers[0], &layers[1..], x, n);
    let last = layers.len() - 1;
    // d loss / d output, loss = Σ ℓ(ŷ − y) / 90 per frame.
    let mut total = 0.0f64;
    let mut delta: Vec<f32> = acts[last]
        .iter()
        .zip(y)
        .map(|(&p, &t)| {
            let e = p - t;
            total += loss.value(e) as f64;
            loss.derivative(e) / VISUAL_DIM as f32
        })
        .collect();
    for li in (0..=last).rev() {
        let l = &layers[li];
        let input: &[f32] = if li == 0 { x } else { &acts[li - 1] };
        let (gw, gb) = &mut grads[li];
        gemm_tn(gw, input, &delta, n, l.n_in, l.n_out);
        for row in delta.chunks_exact(l.n_out) {
            for (g, &d) in gb.iter_mut().zip(row) {
                *g += d;
            }
        }
        if li > 0 {
            let mut prev = vec![0.0f32; n * l.n_in];
            gemm_nt(&mut prev, &delta, &l.w, n, l.n_in, l.n_out);
            for (g, &a) in prev.iter_mut().zip(input) {
                if a <= 0.0 {
                    *g = 0.0;
                }
            }
            delta = prev;
        }
    }
    total / VISUAL_DIM as f64
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A network of `cfg`'s shape with random weights and input standardisation.
    fn random_net(cfg: &NetworkConfig, seed: u64) -> AudioVisualNet {
        let mut rng = SplitMix64::new(seed);
        let members = (0..cfg.members)
            .map(|_| {
                let mut n_in = cfg.input_dim();
                let mut layers = Vec::new();
                for &n_out in cfg.hidden.iter().chain(std::iter::once(&VISUAL_DIM)) {
                    let scale = (1.0 / n_in as f64).sqrt();
                    let w = (0..n_in * n_out)
                        .map(|_| (rng.normal() * scale) as f32)
                        .collect();
                    let b = (0..n_out).map(|_| (rng.normal() * 0.1) as f32).collect();
                    layers.push(Dense { n_in, n_out, w, b });
                    n_in = n_out;
                }
                layers
            })
            .collect();
        let net = AudioVisualNet {
            cfg: cfg.clone(),
            in_mean: (0..AUDIO_DIM)
                .map(|_| (rng.normal() * 0.2) as f32)
                .collect(),
            in_std: (0..AUDIO_DIM)
                .map(|_| (0.5 + rng.uniform()) as f32)
                .collect(),
            out_mean: vec![0.5; VISUAL_DIM],
            out_scale: vec![2.0; VISUAL_DIM],
            members,
        };
        net.validate().unwrap();
        net
    }

    /// `MFCC_0_D_A` rows as the extractor makes them from `n` smooth random statics (its own
    /// deltas and accelerations), normalised by per-utterance CMVN or, with `causal`, by the
    /// running CMVN of live input (a per-frame scale that drifts).
    fn htk_like_rows(n: usize, seed: u64, causal: bool) -> Vec<f32> {
        let mut rng = SplitMix64::new(seed);
        let mut s = vec![0.0f32; n * STATIC_DIM];
        for c in 0..STATIC_DIM {
            let mut v = 0.0;
            for t in 0..n {
                v = 0.8 * v + rng.normal();
                s[t * STATIC_DIM + c] = (v * (1.0 + c as f64)) as f32;
            }
        }
        let statics = mouthsync_audio::Features::from_data(STATIC_DIM, s).unwrap();
        let mut rows =
            mouthsync_audio::append_dynamics(&statics, REGRESSION_WINDOW, REGRESSION_WINDOW)
                .unwrap();
        if causal {
            let mut running = mouthsync_audio::RunningCmvn::new(
                vec![0.0; AUDIO_DIM],
                vec![1.0; AUDIO_DIM],
                10.0,
                300.0,
            )
            .unwrap();
            running.normalise_all(&mut rows);
        } else {
            mouthsync_audio::cmvn(&mut rows);
        }
        rows.data
    }

    /// The first layer re-expressed on the statics gives the general path's outputs, for a
    /// window with and without a stride, on input like the extractor's after per-utterance
    /// CMVN; input that breaks the relation anywhere is left to the general path.
    #[test]
    fn statics_path_matches_the_general_path_and_refuses_other_input() {
        for (context, stride) in [(10, 1), (6, 3)] {
            let cfg = NetworkConfig {
                context,
                stride,
                hidden: vec![48, 32],
                members: 2,
                smooth: 2,
                ..NetworkConfig::default()
            };
            let net = random_net(&cfg, 5 + context as u64);
            // An odd number of inner frames leaves one out of the pairs, to the general path.
            for (n, odd_one) in [(300, 0), (301, 1)] {
                let rows = htk_like_rows(n, 9, false);
                let fast = StaticsFirstLayers::of(&net, &rows, n).expect("the relation holds");
                assert_eq!(fast.frames, context + 4..n - context - 4 - odd_one);
                let general = net.predict_with(&rows, n, None);
                let through = net.predict(&rows, n);
                let worst = general
                    .iter()
                    .zip(&through)
                    .map(|(a, b)| (a - b).abs() / (1.0 + a.abs()))
                    .fold(0.0, f64::max);
                assert!(
                    worst < 1e-5,
                    "context {context} stride {stride} n {n}: {worst:e}"
                );
                // The outputs do move with the input (the comparison is not of constants).
                let spread = general
                    .iter()
                    .fold(0.0f64, |m, v| m.max((v - general[0]).abs()));
                assert!(spread > 0.1, "{spread}");
            }
            let n = 300;
            let rows = htk_like_rows(n, 9, false);

            let mut nudged = rows.clone();
            nudged[150 * AUDIO_DIM + 20] += 1e-3;
            assert!(StaticsFirstLayers::of(&net, &nudged, n).is_none());
            let drifting = htk_like_rows(n, 9, true);
            assert!(StaticsFirstLayers::of(&net, &drifting, n).is_none());
            // Too short to gain: the general path.
            assert!(StaticsFirstLayers::of(&net, &rows[..40 * AUDIO_DIM], 40).is_none());
        }
    }

    /// A known non-linear map: each visual parameter is |a| or min(a², 4) of one of four audio
    /// dimensions of the previous frame; the network must learn it far better than the mean
    /// does (no linear map of the window explains either, both are even in `a`).
    #[test]
    fn learns_a_nonlinear_map_of_the_window() {
        let mut rng = SplitMix64::new(3);
        let utts: Vec<AvUtterance> = (0..24)
            .map(|i| {
                let n = 200;
                let audio: Vec<f32> = (0..n * AUDIO_DIM).map(|_| rng.normal() as f32).collect();
                let mut visual = vec![0.0f32; n * VISUAL_DIM];
                for t in 0..n {
                    let s = t.saturating_sub(1);
                    for d in 0..VISUAL_DIM {
                        let a = audio[s * AUDIO_DIM + d % 4];
                        visual[t * VISUAL_DIM + d] = if d % 2 == 0 {
                            a.abs()
                        } else {
                            (a * a).min(4.0)
                        };
                    }
                }
                AvUtterance {
                    id: format!("u{i}"),
                    n_frames: n,
                    audio,
                    visual,
                    states: vec![(0, 0); n],
                }
            })
            .collect();
        let cfg = NetworkConfig {
            context: 1,
            hidden: vec![64],
            epochs: 20,
            batch: 64,
            learning_rate: 3e-3,
            holdout: 6,
            ..NetworkConfig::default()
        };
        let net = AudioVisualNet::train(&utts[..20], &cfg, &|_| {}).unwrap();
        let mut err = 0.0f64;
        let mut var = 0.0f64;
        for u in &utts[20..] {
            let pred = net.predict(&u.audio, u.n_frames);
            for d in 0..VISUAL_DIM {
                let m: f64 = (0..u.n_frames)
                    .map(|t| u.visual[t * VISUAL_DIM + d] as f64)
                    .sum::<f64>()
                    / u.n_frames as f64;
                for t in 0..u.n_frames {
                    let v = u.visual[t * VISUAL_DIM + d] as f64;
                    err += (pred[t * VISUAL_DIM + d] - v).powi(2);
                    var += (v - m).powi(2);
                }
            }
        }
        assert!(
            err < 0.2 * var,
            "explained only {:.3} of the variance",
            1.0 - err / var
        );
        net.validate().unwrap();
    }

    /// The back-propagated gradient matches central finite differences of the loss, for both
    /// losses (the Huber threshold puts errors on both of its sides).
    #[test]
    fn gradient_matches_finite_differences() {
        let mut rng = SplitMix64::new(11);
        let cfg = NetworkConfig {
            context: 1,
            hidden: vec![7, 5],
            ..NetworkConfig::default()
        };
        let p = cfg.input_dim();
        let mut layers = Vec::new();
        let mut n_in = p;
        for &n_out in cfg.hidden.iter().chain(std::iter::once(&VISUAL_DIM)) {
            let w = (0..n_in * n_out)
                .map(|_| (rng.normal() * 0.5) as f32)
                .collect();
            let b = (0..n_out).map(|_| (rng.normal() * 0.1) as f32).collect();
            layers.push(Dense { n_in, n_out, w, b });
            n_in = n_out;
        }
        let n = 4;
        let x: Vec<f32> = (0..n * p).map(|_| rng.normal() as f32).collect();
        let y: Vec<f32> = (0..n * VISUAL_DIM).map(|_| rng.normal() as f32).collect();
        for loss in [Loss::Squared, Loss::Huber(0.8)] {
            let zero: Vec<(Vec<f32>, Vec<f32>)> = layers
                .iter()
                .map(|l| (vec![0.0; l.w.len()], vec![0.0; l.b.len()]))
                .collect();
            let mut grads = zero.clone();
            shard_gradient(&layers, loss, &x, &y, n, &mut grads);
            let at = |layers: &[Dense]| shard_gradient(layers, loss, &x, &y, n, &mut zero.clone());
            let mut checked = 0;
            for li in 0..layers.len() {
                let n_w = layers[li].w.len();
                for i in (0..n_w).step_by(37).chain([usize::MAX]) {
                    // usize::MAX: the first bias of the layer.
                    let h = 1e-2f32;
                    let probe = |d: f32, layers: &mut Vec<Dense>| {
                        if i == usize::MAX {
                            layers[li].b[0] += d;
                        } else {
                            layers[li].w[i] += d;
                        }
                    };
                    let mut l2 = layers.clone();
                    probe(h, &mut l2);
                    let lp = at(&l2);
                    probe(-2.0 * h, &mut l2);
                    let lm = at(&l2);
                    let fd = (lp - lm) / (2.0 * h as f64);
                    let g = if i == usize::MAX {
                        grads[li].1[0]
                    } else {
                        grads[li].0[i]
                    } as f64;
                    assert!(
                        (fd - g).abs() < 1e-2 * (1.0 + fd.abs()),
                        "{loss:?} layer {li} param {i}: {g} vs {fd}"
                    );
                    checked += 1;
                }
            }
            assert!(checked > 20);
        }
    }

    #[test]
    fn the_output_layer_is_the_same_sum_over_sparse_and_dense_inputs() {
        let mut rng = SplitMix64::new(11);
        // 53 inputs: the groups of eight end in a partial one.
        let (n, n_in, n_out) = (37, 53, VISUAL_DIM);
        let out = Dense {
            n_in,
            n_out,
            w: (0..n_in * n_out).map(|_| rng.normal() as f32).collect(),
            b: (0..n_out).map(|_| rng.normal() as f32).collect(),
        };
        let share = 1.0 / 3.0;
        // 3 % non-zero as the shipped networks' last hidden layer on speech (the sums over the
        // non-zero inputs), and 60 % (the matrix product); negative zeros among the zeros.
        for density in [0.03, 0.6] {
            let h: Vec<f32> = (0..n * n_in)
                .map(|i| match rng.uniform() < density {
                    true => (rng.uniform() * 3.0) as f32,
                    false if i % 5 == 0 => -0.0,
                    false => 0.0,
                })
                .collect();
            let mut y = vec![0.25f32; n * n_out];
            add_output(&out, &h, n, share, &mut y, &mut Vec::new());
            for t in 0..n {
                for d in 0..n_out {
                    let sum: f64 = (0..n_in)
                        .map(|i| f64::from(h[t * n_in + i]) * f64::from(out.w[i * n_out + d]))
                        .sum::<f64>()
                        + f64::from(out.b[d]);
                    let want = 0.25 + f64::from(share) * sum;
                    let got = f64::from(y[t * n_out + d]);
                    assert!(
                        (got - want).abs() < 1e-5 * (1.0 + want.abs()),
                        "{t} {d}: {got} {want}"
                    );
                }
            }
        }
    }

    #[test]
    fn moving_average_is_the_clipped_window_mean() {
        // Two columns: a ramp (unchanged inside, pulled in at the ends) and a spike.
        let mut x: Vec<f64> = (0..6)
            .flat_map(|t| [t as f64, if t == 2 { 6.0 } else { 0.0 }])
            .collect();
        moving_average(&mut x, 6, 2, 1);
        let ramp: Vec<f64> = x.iter().step_by(2).copied().collect();
        let spike: Vec<f64> = x.iter().skip(1).step_by(2).copied().collect();
        assert_eq!(ramp, vec![0.5, 1.0, 2.0, 3.0, 4.0, 4.5]);
        assert_eq!(spike, vec![0.0, 2.0, 2.0, 2.0, 0.0, 0.0]);
    }

    #[test]
    fn rejects_bad_settings() {
        let cfg = NetworkConfig {
            hidden: vec![],
            ..NetworkConfig::default()
        };
        assert!(cfg.validate().is_err());
        let cfg = NetworkConfig {
            learning_rate: f64::NAN,
            ..NetworkConfig::default()
        };
        assert!(cfg.validate().is_err());
    }
}
