//! Baum–Welch inversion (HMMI / DBNI, eqs. 7–8): the visual parameters of maximum likelihood
//! `argmax_v P(a, v | λ)` given the audio, for any [`AvStructure`].
//!
//! ## Algorithm
//!
//! The visual half of the observation is treated as a parameter and re-estimated by EM with
//! the model fixed (the dual of Baum–Welch re-estimation):
//!
//! 1. `v⁽⁰⁾_t` = the model's global visual mean for every frame (§IV-A4);
//! 2. E-step: emission log-likelihoods `ln p(a_t, v⁽ⁱ⁾_t | e)` of every emitter and frame,
//!    forward–backward over the model's graph → state posteriors `γ_t(s)` and the total
//!    `L⁽ⁱ⁾ = ln P(a, v⁽ⁱ⁾ | λ)`;
//! 3. M-step (eq. 8): per frame, sum `γ` per emitter, then
//!    `v⁽ⁱ⁺¹⁾_t = Σ γ r_k Σ_vk⁻¹ μ_vk / Σ γ r_k Σ_vk⁻¹` elementwise, with `r_k` the joint
//!    responsibility of component `k` given `(a_t, v⁽ⁱ⁾_t)`; a dimension whose denominator
//!    vanishes keeps its value;
//! 4. repeat until the gain `(L⁽ⁱ⁾ − L⁽ⁱ⁻¹⁾) / T` is below `tol` or after `max_iters` updates.
//!
//! Being EM on the observation, `L` never decreases with exact inference. With a beam the path
//! set changes between iterations and the guarantee is lost; an update that lowers `L` is then
//! undone and the iteration stops. The optional 3-frame mean filter is applied to the result.
//!
//! Nothing is parallelised here: callers parallelise over utterances.

use crate::data::VISUAL_DIM;
use crate::error::{ModelError, Result};
use crate::structure::AvStructure;
use crate::validation::validate_audio;
use mouthsync_hmm::{engine, with_beam_retry, EngineOptions, FnEmissions, Posteriors, StateGraph};
use serde::{Deserialize, Serialize};

/// Options of [`invert`].
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct InvertOptions {
    /// Maximum number of visual re-estimations (M-steps).
    pub max_iters: usize,
    /// Stop when the log-likelihood gain per frame falls below this.
    pub tol: f64,
    /// Beam (nats) of forward–backward; `None` is exact. A beam that loses every path is
    /// retried without beam.
    pub beam: Option<f64>,
    /// 3-frame moving average of the result.
    pub smooth: bool,
}

impl Default for InvertOptions {
    fn default() -> Self {
        Self {
            max_iters: 8,
            tol: 1e-3,
            beam: None,
            smooth: false,
        }
    }
}

/// Where inversion starts.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum Init {
    /// The global mean of all visual Gaussians at every frame (the paper, §IV-A4).
    #[default]
    GlobalMean,
    /// The audio-only posterior mean (forward–backward on the audio marginals, then eq. 8 with
    /// the visual marginalised): robust when the visual Gaussians are so sharp that, at the
    /// global mean, the visual term of the joint likelihood would override the audio.
    AudioOnly,
}

/// Result of [`invert`].
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Inversion {
    /// Row-major `T × 90` visual parameters.
    pub visual: Vec<f32>,
    /// `ln P(a, v⁽ⁱ⁾ | λ)` of the estimate before update `i` (`v⁽⁰⁾` the global mean); the last
    /// entry is the likelihood of the returned estimate (before smoothing).
    pub log_likelihoods: Vec<f64>,
    /// Number of updates kept.
    pub iterations: usize,
    /// An update lowered the likelihood by more than rounding and was undone (possible only
    /// with a beam; with exact inference this would be a bug).
    pub reverted: bool,
}

fn validate_options(opts: &InvertOptions) -> Result<()> {
    if !opts.tol.is_finite() {
        return Err(ModelError::Invalid(format!(
            "inversion tolerance {} is not finite",
            opts.tol
        )));
    }
    if let Some(b) = opts.beam {
        if !(b.is_finite() && b > 0.0) {
            return Err(ModelError::Invalid(format!(
                "inversion beam {b} must be finite and > 0"
            )));
        }
    }
    Ok(())
}

fn e_step(
    graph: &StateGraph,
    em: &[f64],
    n_frames: usize,
    n_emitters: usize,
    beam: Option<f64>,
) -> Result<Posteriors> {
    let dense = FnEmissions::new(n_frames, n_emitters, |t, e| em[t * n_emitters + e]);
    Ok(with_beam_retry(&EngineOptions { beam }, |o| {
        engine::forward_backward(graph, &dense, o)
    })?)
}

/// `(t, e, γ, num, den)`: adds emitter `e`'s eq. 8 terms at frame `t` with weight `γ`.
pub(crate) type AccumulateVisual<'a> = dyn Fn(usize, usize, f64, &mut [f64], &mut [f64]) + 'a;

/// The visual estimate from the audio alone, for structures whose visual stream can be
/// marginalised: state posteriors of forward–backward over `graph` on the audio emissions
/// (`audio_ll(t, out)` fills the `n_emitters` of frame `t`), then per frame the
/// precision-weighted posterior mean of the emitters' visual means (one eq. 8 step with `v`
/// marginalised; `accumulate(t, e, γ, num, den)` adds emitter `e`'s terms). A dimension
/// nothing informs takes `fallback`. Row-major `T × 90`.
pub(crate) fn posterior_visual_mean(
    graph: &StateGraph,
    n_frames: usize,
    n_emitters: usize,
    beam: Option<f64>,
    audio_ll: &dyn Fn(usize, &mut [f64]),
    accumulate: &AccumulateVisual<'_>,
    fallback: &[f64],
) -> Result<Vec<f64>> {
    if graph.n_emissions() > n_emitters {
        return Err(ModelError::Invalid(
            "graph refers to a missing emitter".into(),
        ));
    }
    let mut em = vec![0.0; n_frames * n_emitters];
    for t in 0..n_frames {
        audio_ll(t, &mut em[t * n_emitters..(t + 1) * n_emitters]);
    }
    let post = e_step(graph, &em, n_frames, n_emitters, beam)?;
    drop(em);
    let mut out = Vec::with_capacity(n_frames * VISUAL_DIM);
    let mut gsum = vec![0.0; n_emitters];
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
                accumulate(t, e, *g, &mut num, &mut den);
            }
            *g = 0.0;
        }
        for d in 0..VISUAL_DIM {
            out.push(if den[d] > 1e-300 {
                num[d] / den[d]
            } else {
                fallback[d]
            });
        }
    }
    Ok(out)
}

/// The paper's 3-frame centred mean filter over time of a row-major `T × dim` matrix, the
/// end frames held (each end's missing neighbour is the end itself): the one smoother of the
/// project, used by `eval --smooth` and [`InvertOptions::smooth`].
pub fn mean_filter3(v: &[f32], dim: usize) -> Vec<f32> {
    let t = v.len().checked_div(dim).unwrap_or(0);
    let mut out = v.to_vec();
    for i in 0..t {
        let a = i.saturating_sub(1);
        let b = (i + 1).min(t - 1);
        for d in 0..dim {
            out[i * dim + d] = (v[a * dim + d] + v[i * dim + d] + v[b * dim + d]) / 3.0;
        }
    }
    out
}

/// [`mean_filter3`] in place on a `T × 90` visual estimate.
pub fn smooth3(visual: &mut [f32], n_frames: usize) {
    if n_frames < 2 || visual.len() != n_frames * VISUAL_DIM {
        return;
    }
    let out = mean_filter3(visual, VISUAL_DIM);
    visual.copy_from_slice(&out);
}

/// Baum–Welch inversion of one utterance (see the module docs), starting from the model's
/// global visual mean. `audio` is row-major `n_frames × 39`. Errors: zero frames, wrong length,
/// non-finite audio, invalid options, a model whose graph and emitters disagree, no path
/// through the graph.
pub fn invert<S: AvStructure>(
    model: &S,
    audio: &[f32],
    n_frames: usize,
    opts: &InvertOptions,
) -> Result<Inversion> {
    let mean = model.visual_global_mean();
    if mean.len() != VISUAL_DIM || mean.iter().any(|m| !m.is_finite()) {
        return Err(ModelError::Invalid(format!(
            "global visual mean has {} values (expected {VISUAL_DIM}) or is not finite",
            mean.len()
        )));
    }
    let mut init: Vec<f64> = Vec::with_capacity(n_frames.min(1 << 24) * VISUAL_DIM);
    if audio.len() == n_frames * crate::data::AUDIO_DIM {
        for _ in 0..n_frames {
            init.extend_from_slice(&mean);
        }
    }
    invert_from(model, audio, n_frames, &init, opts)
}

/// [`invert`] from a given starting estimate `init` (row-major `n_frames × 90`), e.g. the
/// audio-only posterior mean of [`crate::AvStructure::audio_only_visual`].
pub fn invert_from<S: AvStructure>(
    model: &S,
    audio: &[f32],
    n_frames: usize,
    init: &[f64],
    opts: &InvertOptions,
) -> Result<Inversion> {
    validate_audio(audio, n_frames)?;
    validate_options(opts)?;
    let cache = model.audio_cache(audio, n_frames);
    invert_from_cache(model, &cache, n_frames, init, opts)
}

/// [`invert_from`] with the utterance's audio cache already built (audio validated).
fn invert_from_cache<S: AvStructure>(
    model: &S,
    cache: &S::AudioCache,
    n_frames: usize,
    init: &[f64],
    opts: &InvertOptions,
) -> Result<Inversion> {
    let graph = model.graph();
    let ne = model.n_emitters();
    if graph.n_states() == 0 {
        return Err(ModelError::Invalid("model graph has no states".into()));
    }
    if graph.n_emissions() > ne {
        return Err(ModelError::Invalid(format!(
            "graph refers to emitter {} of {ne}",
            graph.n_emissions() - 1
        )));
    }
    check_estimate(init, n_frames)?;
    let mut v: Vec<f64> = init.to_vec();
    let mut em = vec![0.0f64; n_frames * ne];
    let mut lls: Vec<f64> = Vec::new();
    let mut iterations = 0usize;
    let mut reverted = false;
    // Per-frame scratch of the M-step.
    let mut gsum = vec![0.0f64; ne];
    let mut touched: Vec<usize> = Vec::new();
    let mut num = vec![0.0f64; VISUAL_DIM];
    let mut den = vec![0.0f64; VISUAL_DIM];
    let mut prev_v: Vec<f64> = Vec::new();
    loop {
        for t in 0..n_frames {
            model.log_emissions(
                cache,
                t,
                &v[t * VISUAL_DIM..(t + 1) * VISUAL_DIM],
                &mut em[t * ne..(t + 1) * ne],
            );
        }
        if let Some((t, e)) = em
            .iter()
            .position(|x| x.is_nan() || *x == f64::INFINITY)
            .map(|i| (i / ne, i % ne))
        {
            return Err(ModelError::Invalid(format!(
                "emitter {e} gave a non-finite log-likelihood at frame {t}"
            )));
        }
        let post = e_step(graph, &em, n_frames, ne, opts.beam)?;
        let ll = post.log_likelihood();
        if let Some(&last) = lls.last() {
            if ll < last {
                // Only possible with a beam (or by rounding at convergence): undo the last
                // update and stop.
                reverted = last - ll > 1e-9 * last.abs().max(1.0);
                v = std::mem::take(&mut prev_v);
                iterations -= 1;
                break;
            }
            lls.push(ll);
            if (ll - last) / (n_frames as f64) < opts.tol {
                break;
            }
        } else {
            lls.push(ll);
        }
        if iterations >= opts.max_iters {
            break;
        }
        // M-step (eq. 8).
        prev_v.clone_from(&v);
        let mut new_v = v.clone();
        for t in 0..n_frames {
            let (states, gammas) = post.frame(t);
            for (&s, &g) in states.iter().zip(gammas) {
                let e = graph.emission(s as usize);
                if gsum[e] == 0.0 {
                    touched.push(e);
                }
                gsum[e] += g;
            }
            num.iter_mut().for_each(|x| *x = 0.0);
            den.iter_mut().for_each(|x| *x = 0.0);
            let vt = &v[t * VISUAL_DIM..(t + 1) * VISUAL_DIM];
            for &e in &touched {
                let g = gsum[e];
                gsum[e] = 0.0;
                if g > 1e-12 {
                    model.accumulate_visual(cache, t, e, vt, g, &mut num, &mut den);
                }
            }
            touched.clear();
            let out = &mut new_v[t * VISUAL_DIM..(t + 1) * VISUAL_DIM];
            for d in 0..VISUAL_DIM {
                if den[d] > 1e-300 && num[d].is_finite() && den[d].is_finite() {
                    let x = num[d] / den[d];
                    if x.is_finite() {
                        out[d] = x;
                    }
                }
            }
        }
        v = new_v;
        iterations += 1;
    }
    Ok(Inversion {
        visual: visual_of(&v, n_frames, opts.smooth),
        log_likelihoods: lls,
        iterations,
        reverted,
    })
}

/// Inversion from the chosen starting point: the paper's global mean, or the audio-only
/// posterior mean ([`AvStructure::audio_only_visual`]). One routine for every structure.
pub fn invert_with<S: AvStructure>(
    model: &S,
    audio: &[f32],
    n_frames: usize,
    init: Init,
    opts: &InvertOptions,
) -> Result<Inversion> {
    match init {
        Init::GlobalMean => invert(model, audio, n_frames, opts),
        Init::AudioOnly => {
            let (cache, v0) = audio_only_start(model, audio, n_frames, opts)?;
            invert_from_cache(model, &cache, n_frames, &v0, opts)
        }
    }
}

/// The visual estimate of [`invert_with`] without the likelihoods an [`Inversion`] reports.
/// From the audio-only start with no re-estimation (`max_iters == 0`, how the shipped models
/// invert) that start is the estimate, and the E-step `invert_with` runs only to measure its
/// likelihood is skipped: the same values at about half the cost.
pub fn estimate_with<S: AvStructure>(
    model: &S,
    audio: &[f32],
    n_frames: usize,
    init: Init,
    opts: &InvertOptions,
) -> Result<Vec<f32>> {
    if init != Init::AudioOnly || opts.max_iters > 0 {
        return invert_with(model, audio, n_frames, init, opts).map(|i| i.visual);
    }
    let (_, v0) = audio_only_start(model, audio, n_frames, opts)?;
    check_estimate(&v0, n_frames)?;
    Ok(visual_of(&v0, n_frames, opts.smooth))
}

/// The checked input's audio cache and the audio-only start of inversion from it.
fn audio_only_start<S: AvStructure>(
    model: &S,
    audio: &[f32],
    n_frames: usize,
    opts: &InvertOptions,
) -> Result<(S::AudioCache, Vec<f64>)> {
    validate_audio(audio, n_frames)?;
    validate_options(opts)?;
    let cache = model.audio_cache(audio, n_frames);
    let v0 = model.audio_only_visual_cached(&cache, n_frames, opts.beam)?;
    Ok((cache, v0))
}

/// An estimate must be `n_frames × 90` finite values.
fn check_estimate(v: &[f64], n_frames: usize) -> Result<()> {
    if v.len() != n_frames * VISUAL_DIM || v.iter().any(|x| !x.is_finite()) {
        return Err(ModelError::Invalid(format!(
            "initial visual estimate has {} values (expected {n_frames} × {VISUAL_DIM}) or is \
             not finite",
            v.len()
        )));
    }
    Ok(())
}

/// The returned estimate: in `f32`, with the paper's 3-frame filter when asked for.
fn visual_of(v: &[f64], n_frames: usize, smooth: bool) -> Vec<f32> {
    let mut visual: Vec<f32> = v.iter().map(|&x| x as f32).collect();
    if smooth {
        smooth3(&mut visual, n_frames);
    }
    visual
}

/// Inversion as a method of every [`AvStructure`] (AVPM, AVTM, AVAM, a clamped AVAM): the one
/// routine of this module, so `model.invert_with(..)` reads the same for HMMI and DBNI.
pub trait Invert: AvStructure + Sized {
    /// Inversion from the global visual mean (the paper's start), [`invert`].
    fn invert(&self, audio: &[f32], n_frames: usize, opts: &InvertOptions) -> Result<Inversion> {
        invert(self, audio, n_frames, opts)
    }
    /// Inversion from the chosen starting point, [`invert_with`].
    fn invert_with(
        &self,
        audio: &[f32],
        n_frames: usize,
        init: Init,
        opts: &InvertOptions,
    ) -> Result<Inversion> {
        invert_with(self, audio, n_frames, init, opts)
    }
    /// The estimate alone, [`estimate_with`].
    fn estimate_with(
        &self,
        audio: &[f32],
        n_frames: usize,
        init: Init,
        opts: &InvertOptions,
    ) -> Result<Vec<f32>> {
        estimate_with(self, audio, n_frames, init, opts)
    }
}

impl<S: AvStructure> Invert for S {}
