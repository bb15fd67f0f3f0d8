//! An AVAM seen through one of its decoding graphs — its own (free `q`) or one with `q` clamped
//! to a label sequence — the one [`AvStructure`] of the model ([`super::emissions`]).

use super::articulators::{Config, N_ARTICULATORS};
use super::compile;
use super::emissions::AvamAudioCache;
use super::model::Avam;
use super::view::{View, VisualSets};
use crate::error::Result;
use crate::packed::Packed;
use crate::structure::AvStructure;
use mouthsync_hmm::{EngineOptions, Posteriors, StateGraph};
use std::borrow::Cow;

/// An [`Avam`] on a decoding graph: the model's own ([`Avam`] itself is the structure on its
/// graph) or one with `q` clamped to labels ([`Avam::clamped`]).
pub struct AvamDecoder<'a> {
    pub(super) model: &'a Avam,
    pub(super) view: Cow<'a, View>,
    /// The view's audio slots ([`View::audio_slots`]).
    pub(super) audio: Cow<'a, Packed>,
    /// Engine options of [`Self::posteriors`].
    pub(super) opts: EngineOptions,
}

/// An [`Avam`] with `q` clamped to a label sequence (see [`Avam::clamped`]).
pub type ClampedAvam<'a> = AvamDecoder<'a>;

impl AvamDecoder<'_> {
    /// `(q, configuration)` of decoding-graph state `s`.
    pub fn state(&self, s: usize) -> Option<(usize, Config)> {
        let q = *self.view.state_q.get(s)? as usize;
        let c = Config::from_index(*self.view.state_config.get(s)? as usize)?;
        Some((q, c))
    }
}

impl Avam {
    /// The model on its own decoding graph, with its beam.
    fn decoder(&self) -> AvamDecoder<'_> {
        AvamDecoder {
            model: self,
            view: Cow::Borrowed(&self.d.view),
            audio: Cow::Borrowed(&self.ap),
            opts: self.engine_options(),
        }
    }

    /// The model with `q` clamped to a label sequence (one `(phone, state)` per frame): a
    /// structure for inversion with known phone states, articulators still hidden (lag/lead
    /// over `context_runs` label runs), its posteriors exact. Works for any phone, seen in
    /// training or not.
    pub fn clamped(&self, states: &[(u16, u8)], context_runs: usize) -> Result<ClampedAvam<'_>> {
        let pg = compile::build_clamped(
            &self.d.map,
            &self.d.cpds,
            states,
            context_runs,
            self.d.config.em_max_configs,
        )?;
        let view = View::new(
            pg,
            &self.d.audio,
            &VisualSets::of(&self.d.visual, self.d.regression.as_ref()),
        )?;
        Ok(AvamDecoder {
            model: self,
            audio: Cow::Owned(view.audio_slots(&self.d.audio)),
            view: Cow::Owned(view),
            opts: EngineOptions::exact(),
        })
    }

    /// `(q, configuration)` of decoding-graph state `s`.
    pub fn state(&self, s: usize) -> Option<(usize, Config)> {
        self.decoder().state(s)
    }

    /// Engine posteriors over the decoding graph for audio (`T × 39`) and a visual estimate
    /// (`T × 90`); with the model's beam, retried exactly if the beam loses every path.
    pub fn posteriors(&self, audio: &[f32], visual: &[f64]) -> Result<Posteriors> {
        self.decoder().posteriors(audio, visual)
    }

    /// Per-frame posterior of every value of every articulator (see
    /// [`AvamDecoder::articulator_posteriors`]).
    pub fn articulator_posteriors(
        &self,
        audio: &[f32],
        visual_estimate: &[f64],
    ) -> Result<Vec<[Vec<f64>; N_ARTICULATORS]>> {
        self.decoder()
            .articulator_posteriors(audio, visual_estimate)
    }

    /// One pass for lip sync (see [`AvamDecoder::audio_only_analysis`]).
    pub fn audio_only_analysis(
        &self,
        audio: &[f32],
        beam: Option<f64>,
    ) -> Result<(Posteriors, Vec<f64>)> {
        self.decoder().audio_only_analysis(audio, beam)
    }
}

/// The model as the structure on its own graph: [`AvamDecoder`]'s.
impl AvStructure for Avam {
    type AudioCache = AvamAudioCache;

    fn graph(&self) -> &StateGraph {
        &self.d.view.graph
    }

    fn n_emitters(&self) -> usize {
        self.d.view.emitters.len()
    }

    fn audio_cache(&self, audio: &[f32], n_frames: usize) -> AvamAudioCache {
        self.decoder().audio_cache(audio, n_frames)
    }

    fn log_emissions(&self, cache: &AvamAudioCache, t: usize, visual: &[f64], out: &mut [f64]) {
        self.decoder().log_emissions(cache, t, visual, out)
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
        self.decoder()
            .accumulate_visual(cache, t, e, visual, gamma, num, den)
    }

    fn visual_global_mean(&self) -> Vec<f64> {
        self.d.visual_mean.clone()
    }

    fn audio_only_visual_cached(
        &self,
        cache: &AvamAudioCache,
        n_frames: usize,
        beam: Option<f64>,
    ) -> Result<Vec<f64>> {
        self.decoder()
            .audio_only_visual_cached(cache, n_frames, beam)
    }
}
