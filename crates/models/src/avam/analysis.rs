//! What an AVAM decoding view says about an utterance: posteriors over the graph given the
//! audio and a visual estimate, the per-frame posteriors of every articulator value, and the
//! one-pass audio-only analysis lip sync uses.

use super::articulators::{Config, CARDINALITIES, N_ARTICULATORS};
use super::decoder::AvamDecoder;
use super::emissions::AvamAudioCache;
use super::view::View;
use crate::data::{AUDIO_DIM, VISUAL_DIM};
use crate::error::{ModelError, Result};
use crate::structure::AvStructure;
use mouthsync_hmm::{forward_backward, EmissionMatrix, EngineOptions, Posteriors};

impl AvamDecoder<'_> {
    /// Engine posteriors over the decoding graph for audio (`T × 39`) and a visual estimate
    /// (`T × 90`), with the view's engine options (a beam is retried exactly if it loses every
    /// path).
    pub fn posteriors(&self, audio: &[f32], visual: &[f64]) -> Result<Posteriors> {
        let n = check_inputs(audio, visual)?;
        let cache = self.audio_cache(audio, n);
        let ne = self.n_emitters();
        let mut data = vec![0.0; n * ne];
        for t in 0..n {
            self.log_emissions(
                &cache,
                t,
                &visual[t * VISUAL_DIM..(t + 1) * VISUAL_DIM],
                &mut data[t * ne..(t + 1) * ne],
            );
        }
        let em = EmissionMatrix::new(n, ne, data)?;
        Ok(mouthsync_hmm::with_beam_retry(&self.opts, |o| {
            forward_backward(&self.view.graph, &em, o)
        })?)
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
        Ok(articulator_marginals(&self.view, &post))
    }

    /// One pass for lip sync: the posteriors over the decoding graph given the audio alone
    /// (beam retried exactly if it loses every path) and the visual estimate made from them —
    /// the DBNI result of the audio-only start with no re-estimation: forward–backward with the
    /// visual stream marginalised (audio emissions only), then one eq. 8 step without a visual
    /// observation. Row-major `T × 90`, with the posteriors.
    pub fn audio_only_analysis(
        &self,
        audio: &[f32],
        beam: Option<f64>,
    ) -> Result<(Posteriors, Vec<f64>)> {
        let n_frames = audio.len() / AUDIO_DIM;
        if n_frames == 0 || audio.len() != n_frames * AUDIO_DIM {
            return Err(ModelError::Invalid(format!(
                "audio has {} values, expected {n_frames} × {AUDIO_DIM}",
                audio.len()
            )));
        }
        if audio.iter().any(|v| !v.is_finite()) {
            return Err(ModelError::Invalid("non-finite audio value".into()));
        }
        let cache = self.audio_cache(audio, n_frames);
        self.audio_only_from_cache(&cache, beam)
    }

    /// [`Self::audio_only_analysis`] from the utterance's cache.
    pub(super) fn audio_only_from_cache(
        &self,
        cache: &AvamAudioCache,
        beam: Option<f64>,
    ) -> Result<(Posteriors, Vec<f64>)> {
        let view = &self.view;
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
        let mut slot_mean = vec![0.0; VISUAL_DIM];
        let mean = &self.model.d.visual_mean;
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
                    self.model.visual_cpd().add_prior_stats(
                        &view.visual_sets,
                        cache,
                        j,
                        t,
                        *g,
                        &mut num,
                        &mut den,
                        &mut slot_mean,
                    );
                }
                *g = 0.0;
            }
            for dd in 0..VISUAL_DIM {
                out.push(if den[dd] > 0.0 {
                    num[dd] / den[dd]
                } else {
                    mean[dd]
                });
            }
        }
        Ok((post, out))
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
