//! The tables of a decoding view: a compiled product graph over `(q, A)` tied to the
//! model's sets, each emitter (a configuration) pointing at one audio and one visual slot, each
//! slot at a set of the audio bank and of the visual stream.

use super::articulators::{self, Config, N_Q};
use super::bank::GmmBank;
use super::compile::ProductGraph;
use super::regress::VisualRegression;
use crate::data::AUDIO_DIM;
use crate::error::{ModelError, Result};
use crate::packed::Packed;
use mouthsync_hmm::StateGraph;
use serde::{Deserialize, Serialize};

/// A product graph tied to GMM sets: the part of the model inversion works on.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub(super) struct View {
    pub(super) graph: StateGraph,
    pub(super) state_q: Vec<u8>,
    pub(super) state_config: Vec<u16>,
    /// Configuration of every emitter.
    pub(super) emitters: Vec<u16>,
    /// Audio slot / visual slot of every emitter.
    pub(super) emitter_audio: Vec<u32>,
    pub(super) emitter_visual: Vec<u32>,
    /// Bank set of every audio / visual slot.
    pub(super) audio_sets: Vec<u32>,
    pub(super) visual_sets: Vec<u32>,
}

fn slots(sets: impl Iterator<Item = usize>) -> (Vec<u32>, Vec<u32>) {
    let mut of_set: Vec<u32> = Vec::new();
    let mut slot_sets = Vec::new();
    let mut out = Vec::new();
    for s in sets {
        if s >= of_set.len() {
            of_set.resize(s + 1, u32::MAX);
        }
        if of_set[s] == u32::MAX {
            of_set[s] = slot_sets.len() as u32;
            slot_sets.push(s as u32);
        }
        out.push(of_set[s]);
    }
    (out, slot_sets)
}

impl View {
    pub(super) fn new(pg: ProductGraph, audio: &GmmBank, visual: &VisualSets<'_>) -> Result<Self> {
        let mut a_sets = Vec::with_capacity(pg.emitters.len());
        let mut v_sets = Vec::with_capacity(pg.emitters.len());
        for &c in &pg.emitters {
            let cfg = Config::from_index(c as usize)
                .ok_or_else(|| ModelError::Invalid("bad configuration index".into()))?;
            let a = audio
                .resolve(c as usize)
                .ok_or_else(|| ModelError::Invalid("audio GMM bank is empty".into()))?;
            let v = visual
                .resolve(&cfg)
                .ok_or_else(|| ModelError::Invalid("visual stream has no sets".into()))?;
            a_sets.push(a);
            v_sets.push(v);
        }
        let (emitter_audio, audio_sets) = slots(a_sets.into_iter());
        let (emitter_visual, visual_sets) = slots(v_sets.into_iter());
        Ok(Self {
            graph: pg.builder.build()?,
            state_q: pg.state_q,
            state_config: pg.state_config,
            emitters: pg.emitters,
            emitter_audio,
            emitter_visual,
            audio_sets,
            visual_sets,
        })
    }

    /// The audio sets of the view's slots, packed in slot order (set `j` = audio slot `j`): a
    /// frame's audio cache evaluates only the components the graph can reach.
    pub(super) fn audio_slots(&self, audio: &GmmBank) -> Packed {
        Packed::new(
            self.audio_sets.iter().map(|&s| audio.set(s as usize)),
            0..AUDIO_DIM,
            true,
        )
    }

    pub(super) fn validate(&self, audio: &GmmBank, visual: &VisualSets<'_>) -> Result<()> {
        let n = self.graph.n_states();
        let ne = self.emitters.len();
        let ok = self.state_q.len() == n
            && self.state_config.len() == n
            && self.graph.n_emissions() <= ne
            && self.emitter_audio.len() == ne
            && self.emitter_visual.len() == ne
            && self.state_q.iter().all(|&q| (q as usize) < N_Q)
            && self
                .state_config
                .iter()
                .chain(&self.emitters)
                .all(|&c| (c as usize) < articulators::N_CONFIGS)
            && self
                .emitter_audio
                .iter()
                .all(|&s| (s as usize) < self.audio_sets.len())
            && self
                .emitter_visual
                .iter()
                .all(|&s| (s as usize) < self.visual_sets.len())
            && self
                .audio_sets
                .iter()
                .all(|&s| (s as usize) < audio.n_sets())
            && self
                .visual_sets
                .iter()
                .all(|&s| (s as usize) < visual.n_sets());
        if ok {
            Ok(())
        } else {
            Err(ModelError::Invalid("inconsistent AVAM graph tables".into()))
        }
    }
}

/// The sets the visual stream's emitters point at: the GMM bank's, or the regression's.
pub(super) enum VisualSets<'a> {
    Mixture(&'a GmmBank),
    Regression(&'a VisualRegression),
}

impl VisualSets<'_> {
    pub(super) fn of<'a>(
        visual: &'a GmmBank,
        regression: Option<&'a VisualRegression>,
    ) -> VisualSets<'a> {
        match regression {
            Some(r) => VisualSets::Regression(r),
            None => VisualSets::Mixture(visual),
        }
    }
    fn resolve(&self, c: &Config) -> Option<usize> {
        match self {
            VisualSets::Mixture(b) => b.resolve(b.key(c)),
            VisualSets::Regression(r) => r.resolve(r.space().key(c)),
        }
    }
    fn n_sets(&self) -> usize {
        match self {
            VisualSets::Mixture(b) => b.n_sets(),
            VisualSets::Regression(r) => r.n_sets(),
        }
    }
}
