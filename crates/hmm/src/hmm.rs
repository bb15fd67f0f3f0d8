//! Phone HMMs, model sets, utterance graphs and embedded Baum–Welch.
//!
//! ## HTK conventions
//!
//! A [`PhoneHmm`] has `N` emitting states (3 by default in [`crate::align`])
//! in a left-to-right chain with a self-loop and a *next* transition per
//! state and no skips — HTK's standard 5-state prototype (entry and exit
//! states are non-emitting in HTK; here they are folded away: the entry is
//! the initial probability / the incoming arc of the first state, the exit
//! transition of the last state is its *next* transition). Every state
//! therefore lasts at least one frame, a phone at least `N` frames.
//!
//! States refer to emitters (GMMs) by id in a pool owned by the [`HmmSet`],
//! exactly like HTK's shared `~s` macros: tying states (sp tied to the middle
//! of sil, clustered triphone states, shared DBN factors) is just giving them
//! the same emitter id, and re-estimation pools their statistics.
//!
//! ## Utterance graphs
//!
//! An [`UtteranceSpec`] is a sequence of segments (words), each with one or
//! more alternative phone sequences (pronunciations; an empty alternative
//! makes the segment optional, like HTK's tee models) and an optional time
//! window shared by all its states. [`HmmSet::build_graph`] compiles it into a
//! [`StateGraph`] by concatenation; alternatives become parallel branches with
//! weight `1/n_alternatives`, so each state's outgoing probabilities still sum
//! to one and Baum–Welch remains exact EM. The [`GraphMap`] tells for each
//! graph state which model/state/segment/alternative it came from.
//!
//! ## Embedded re-estimation (HERest)
//!
//! [`HmmSet::accumulate`] runs forward–backward on every utterance (rayon,
//! fixed chunking independent of the number of threads, chunk accumulators
//! reduced in order: bitwise deterministic) and gathers mixture statistics
//! (`γ_t(s) · P(m | o_t)`) and transition counts; [`HmmSet::reestimate`] is the
//! M-step. Utterances without a path are skipped and reported.

use crate::engine::{self, Emissions, EngineOptions, Posteriors, ViterbiPath};
use crate::error::{HmmError, Result};
use crate::gmm::{DiagGmm, GmmAccumulator, GmmUpdateOptions, VarianceFloor};
use crate::graph::{GraphBuilder, StateGraph, ALWAYS};
use crate::{check_features, log_add, Sample};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::collections::HashMap;
use std::ops::Range;

/// Left-to-right phone model: state `i` uses emitter `emitters[i]`, stays with
/// probability `exp(log_self[i])` and moves on (to state `i + 1`, or out of
/// the model for the last state) with probability `exp(log_next[i])`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PhoneHmm {
    /// Model name (phone symbol).
    pub name: String,
    /// Emitter id of every emitting state.
    pub emitters: Vec<usize>,
    /// `ln a_ii`.
    pub log_self: Vec<f64>,
    /// `ln a_i,i+1` (`ln a_N,exit` for the last state).
    pub log_next: Vec<f64>,
}

impl PhoneHmm {
    /// HTK-topology model with the same self-loop probability in every state.
    pub fn left_to_right(
        name: impl Into<String>,
        emitters: Vec<usize>,
        self_prob: f64,
    ) -> Result<Self> {
        if emitters.is_empty() {
            return Err(HmmError::EmptyData("phone model without states"));
        }
        if !(self_prob > 0.0 && self_prob < 1.0) {
            return Err(HmmError::InvalidParameter(format!(
                "self-loop probability {self_prob} not in (0, 1)"
            )));
        }
        let n = emitters.len();
        Ok(Self {
            name: name.into(),
            emitters,
            log_self: vec![self_prob.ln(); n],
            log_next: vec![(1.0 - self_prob).ln(); n],
        })
    }

    /// Number of emitting states.
    pub fn n_states(&self) -> usize {
        self.emitters.len()
    }

    /// Self-loop probability of state `s`.
    pub fn self_prob(&self, s: usize) -> f64 {
        self.log_self[s].exp()
    }

    fn validate(&self, n_emitters: usize) -> Result<()> {
        let n = self.emitters.len();
        if n == 0 {
            return Err(HmmError::EmptyData("phone model without states"));
        }
        if self.log_self.len() != n || self.log_next.len() != n {
            return Err(HmmError::DimensionMismatch {
                what: "phone model transitions",
                expected: n,
                got: self.log_self.len().min(self.log_next.len()),
            });
        }
        for &e in &self.emitters {
            if e >= n_emitters {
                return Err(HmmError::IndexOutOfRange {
                    what: "emitter id of phone model",
                    index: e,
                    len: n_emitters,
                });
            }
        }
        for (i, (&a, &b)) in self.log_self.iter().zip(&self.log_next).enumerate() {
            if a.is_nan()
                || b.is_nan()
                || a > 0.0
                || b > 0.0
                || (a.exp() + b.exp() - 1.0).abs() > 1e-6
            {
                return Err(HmmError::InvalidParameter(format!(
                    "transitions of state {i} of {} are not a distribution",
                    self.name
                )));
            }
        }
        Ok(())
    }
}

/// Serialised form of an [`HmmSet`] (validated on load).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct HmmSetParts {
    /// Observation dimension.
    pub dim: usize,
    /// Emitter pool.
    pub emitters: Vec<DiagGmm>,
    /// Models in id order.
    pub models: Vec<PhoneHmm>,
}

/// A set of phone models sharing a pool of emitters.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "HmmSetParts", into = "HmmSetParts")]
pub struct HmmSet {
    dim: usize,
    emitters: Vec<DiagGmm>,
    models: Vec<PhoneHmm>,
    index: HashMap<String, usize>,
}

impl From<HmmSet> for HmmSetParts {
    fn from(s: HmmSet) -> Self {
        HmmSetParts {
            dim: s.dim,
            emitters: s.emitters,
            models: s.models,
        }
    }
}

impl TryFrom<HmmSetParts> for HmmSet {
    type Error = HmmError;
    fn try_from(p: HmmSetParts) -> Result<Self> {
        let mut set = HmmSet::new(p.dim)?;
        for g in p.emitters {
            set.add_emitter(g)?;
        }
        for m in p.models {
            set.add_model(m)?;
        }
        Ok(set)
    }
}

/// Where a graph state came from.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct StateInfo {
    /// Model id in the [`HmmSet`].
    pub model: usize,
    /// State index within the model.
    pub state: usize,
    /// Segment (word) index in the [`UtteranceSpec`].
    pub segment: usize,
    /// Alternative (pronunciation) index within the segment.
    pub alternative: usize,
    /// Phone position within the alternative.
    pub position: usize,
}

/// Graph state → model state mapping produced by [`HmmSet::build_graph`].
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct GraphMap {
    /// One entry per graph state.
    pub states: Vec<StateInfo>,
}

impl GraphMap {
    /// For each segment of `spec`, the alternative a state path (one graph
    /// state per frame) went through; a segment the path skipped reports its
    /// first empty alternative (or 0).
    pub fn segment_choices(&self, path: &[usize], spec: &UtteranceSpec) -> Vec<usize> {
        let mut out: Vec<Option<usize>> = vec![None; spec.segments.len()];
        for &s in path {
            if let Some(info) = self.states.get(s) {
                if let Some(o) = out.get_mut(info.segment) {
                    o.get_or_insert(info.alternative);
                }
            }
        }
        out.into_iter()
            .enumerate()
            .map(|(k, o)| {
                o.unwrap_or_else(|| {
                    spec.segments[k]
                        .alternatives
                        .iter()
                        .position(|a| a.is_empty())
                        .unwrap_or(0)
                })
            })
            .collect()
    }
}

/// One segment of an utterance: alternative phone sequences and the frames
/// its states may occupy.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct SegmentSpec {
    /// Alternative phone-id sequences (at least one; an empty one makes the
    /// segment optional).
    pub alternatives: Vec<Vec<usize>>,
    /// Window `[lo, hi)` for all states of the segment (`None`: anywhere).
    pub window: Option<(usize, usize)>,
}

/// The structure of one training / alignment utterance.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct UtteranceSpec {
    /// Segments in temporal order.
    pub segments: Vec<SegmentSpec>,
}

impl UtteranceSpec {
    /// A plain phone sequence without constraints.
    pub fn from_phones(phones: &[usize]) -> Self {
        Self {
            segments: vec![SegmentSpec {
                alternatives: vec![phones.to_vec()],
                window: None,
            }],
        }
    }
}

/// [`Emissions`] of an [`HmmSet`]'s emitters on a row-major feature matrix,
/// optionally evaluating only a contiguous range of the model dimensions
/// (then each feature frame holds just those dimensions).
pub struct FeatureEmissions<'a, T: Sample = f32> {
    set: &'a HmmSet,
    features: &'a [T],
    stride: usize,
    n_frames: usize,
    dims: Option<Range<usize>>,
}

impl<T: Sample> Emissions for FeatureEmissions<'_, T> {
    fn n_frames(&self) -> usize {
        self.n_frames
    }
    fn n_emissions(&self) -> usize {
        self.set.emitters.len()
    }
    #[inline]
    fn log_likelihood(&self, t: usize, e: usize) -> f64 {
        let x = &self.features[t * self.stride..(t + 1) * self.stride];
        match &self.dims {
            None => self.set.emitters[e].log_likelihood(x),
            Some(r) => self.set.emitters[e].log_likelihood_dims(x, r.clone()),
        }
    }
}

impl<T: Sample> FeatureEmissions<'_, T> {
    /// Feature vector of frame `t`.
    pub fn frame(&self, t: usize) -> &[T] {
        &self.features[t * self.stride..(t + 1) * self.stride]
    }
}

/// One training utterance: features (row-major, `dim` of the set per frame)
/// and its structure.
#[derive(Clone, Copy, Debug)]
pub struct TrainUtterance<'a, T: Sample = f32> {
    /// Row-major `T × dim` features.
    pub features: &'a [T],
    /// Segments / pronunciations / windows.
    pub spec: &'a UtteranceSpec,
}

/// Options of Baum–Welch re-estimation.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct TrainOptions {
    /// Engine options (beam). A utterance that loses its path in the beam is
    /// retried without beam.
    pub engine: EngineOptions,
    /// Mixture update policy.
    pub gmm: GmmUpdateOptions,
    /// Re-estimate transition probabilities.
    pub update_transitions: bool,
    /// Transition probabilities are kept within `[p, 1 − p]`.
    pub min_transition_prob: f64,
    /// Occupancies `γ_t(s)` at or below this are not accumulated.
    pub min_gamma: f64,
    /// Number of work chunks (fixed, so results do not depend on threads).
    pub chunks: usize,
}

impl Default for TrainOptions {
    fn default() -> Self {
        Self {
            engine: EngineOptions::default(),
            gmm: GmmUpdateOptions::default(),
            update_transitions: true,
            min_transition_prob: 1e-4,
            min_gamma: 0.0,
            chunks: 64,
        }
    }
}

/// Sufficient statistics of an [`HmmSet`] over a corpus.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct HmmAccumulator {
    /// One accumulator per emitter.
    pub gmm: Vec<GmmAccumulator>,
    /// `[model][state] = [self-loop count, next count]`.
    pub trans: Vec<Vec<[f64; 2]>>,
    /// Σ of utterance log-likelihoods.
    pub log_likelihood: f64,
    /// Frames accumulated.
    pub frames: usize,
    /// Utterances accumulated.
    pub utterances: usize,
    /// Indices of utterances skipped for having no path.
    pub failed: Vec<usize>,
}

impl HmmAccumulator {
    /// Empty statistics for `set`.
    pub fn new(set: &HmmSet) -> Self {
        Self {
            gmm: set.emitters.iter().map(GmmAccumulator::new).collect(),
            trans: set
                .models
                .iter()
                .map(|m| vec![[0.0; 2]; m.n_states()])
                .collect(),
            log_likelihood: 0.0,
            frames: 0,
            utterances: 0,
            failed: Vec::new(),
        }
    }

    /// Adds `other` (same set).
    pub fn merge(&mut self, other: &HmmAccumulator) -> Result<()> {
        if self.gmm.len() != other.gmm.len() || self.trans.len() != other.trans.len() {
            return Err(HmmError::DimensionMismatch {
                what: "merged HMM accumulators",
                expected: self.gmm.len(),
                got: other.gmm.len(),
            });
        }
        for (a, b) in self.gmm.iter_mut().zip(&other.gmm) {
            a.merge(b)?;
        }
        for (a, b) in self.trans.iter_mut().zip(&other.trans) {
            if a.len() != b.len() {
                return Err(HmmError::DimensionMismatch {
                    what: "merged transition accumulators",
                    expected: a.len(),
                    got: b.len(),
                });
            }
            for (x, y) in a.iter_mut().zip(b) {
                x[0] += y[0];
                x[1] += y[1];
            }
        }
        self.log_likelihood += other.log_likelihood;
        self.frames += other.frames;
        self.utterances += other.utterances;
        self.failed.extend_from_slice(&other.failed);
        Ok(())
    }

    /// Occupancy of every emitter.
    pub fn emitter_occupancy(&self) -> Vec<f64> {
        self.gmm.iter().map(|g| g.occupancy()).collect()
    }
}

/// What an M-step did.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct UpdateReport {
    /// Emitters left unchanged for lack of data.
    pub unchanged_emitters: usize,
    /// Mixture components dropped (weight below `min_weight`).
    pub dropped_components: usize,
    /// Components that kept their old mean/variance (low occupancy).
    pub kept_old_components: usize,
    /// Variance values raised to the floor.
    pub floored_values: usize,
    /// Occupancy of every emitter.
    pub occupancy: Vec<f64>,
}

/// One Baum–Welch iteration.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct IterationReport {
    /// Σ log-likelihood of the utterances under the models *before* the
    /// update (as HERest prints it).
    pub log_likelihood: f64,
    /// Frames of the utterances that had a path.
    pub frames: usize,
    /// Utterances that had a path.
    pub utterances: usize,
    /// Utterances without a path (skipped).
    pub failed: Vec<usize>,
    /// M-step summary.
    pub update: UpdateReport,
}

impl IterationReport {
    /// Average log-likelihood per frame.
    pub fn log_likelihood_per_frame(&self) -> f64 {
        if self.frames == 0 {
            f64::NEG_INFINITY
        } else {
            self.log_likelihood / self.frames as f64
        }
    }
}

impl HmmSet {
    /// Empty set for observations of dimension `dim`.
    pub fn new(dim: usize) -> Result<Self> {
        if dim == 0 {
            return Err(HmmError::InvalidParameter(
                "HMM set dimension must be > 0".into(),
            ));
        }
        Ok(Self {
            dim,
            emitters: Vec::new(),
            models: Vec::new(),
            index: HashMap::new(),
        })
    }

    /// Flat start (HCompV): one model per name, `n_states` states each with
    /// its own copy of `proto`, self-loop probability `self_prob`.
    pub fn flat_start(
        names: &[String],
        n_states: usize,
        proto: &DiagGmm,
        self_prob: f64,
    ) -> Result<Self> {
        let mut set = Self::new(proto.dim())?;
        for name in names {
            set.add_left_to_right(name, vec![proto.clone(); n_states], self_prob)?;
        }
        Ok(set)
    }

    /// Adds an emitter to the pool; returns its id.
    pub fn add_emitter(&mut self, gmm: DiagGmm) -> Result<usize> {
        if gmm.dim() != self.dim {
            return Err(HmmError::DimensionMismatch {
                what: "emitter dimension",
                expected: self.dim,
                got: gmm.dim(),
            });
        }
        self.emitters.push(gmm);
        Ok(self.emitters.len() - 1)
    }

    /// Replaces emitter `id`.
    pub fn set_emitter(&mut self, id: usize, gmm: DiagGmm) -> Result<()> {
        if gmm.dim() != self.dim {
            return Err(HmmError::DimensionMismatch {
                what: "emitter dimension",
                expected: self.dim,
                got: gmm.dim(),
            });
        }
        let len = self.emitters.len();
        *self.emitters.get_mut(id).ok_or(HmmError::IndexOutOfRange {
            what: "emitter",
            index: id,
            len,
        })? = gmm;
        Ok(())
    }

    /// Adds a model whose states refer to existing emitters; returns its id.
    pub fn add_model(&mut self, model: PhoneHmm) -> Result<usize> {
        model.validate(self.emitters.len())?;
        if self.index.contains_key(&model.name) {
            return Err(HmmError::InvalidParameter(format!(
                "duplicate model name {}",
                model.name
            )));
        }
        self.index.insert(model.name.clone(), self.models.len());
        self.models.push(model);
        Ok(self.models.len() - 1)
    }

    /// Adds a left-to-right model with new (untied) emitters.
    pub fn add_left_to_right(
        &mut self,
        name: &str,
        states: Vec<DiagGmm>,
        self_prob: f64,
    ) -> Result<usize> {
        let mut ids = Vec::with_capacity(states.len());
        let first = self.emitters.len();
        for g in states {
            match self.add_emitter(g) {
                Ok(id) => ids.push(id),
                Err(e) => {
                    self.emitters.truncate(first);
                    return Err(e);
                }
            }
        }
        match PhoneHmm::left_to_right(name, ids, self_prob).and_then(|m| self.add_model(m)) {
            Ok(id) => Ok(id),
            Err(e) => {
                self.emitters.truncate(first);
                Err(e)
            }
        }
    }

    /// Observation dimension.
    pub fn dim(&self) -> usize {
        self.dim
    }
    /// Number of models.
    pub fn n_models(&self) -> usize {
        self.models.len()
    }
    /// Models in id order.
    pub fn models(&self) -> &[PhoneHmm] {
        &self.models
    }
    /// Model by id.
    pub fn model(&self, id: usize) -> Option<&PhoneHmm> {
        self.models.get(id)
    }
    /// Model id by name.
    pub fn model_id(&self, name: &str) -> Option<usize> {
        self.index.get(name).copied()
    }
    /// Emitter pool.
    pub fn emitters(&self) -> &[DiagGmm] {
        &self.emitters
    }
    /// Emitter by id.
    pub fn emitter(&self, id: usize) -> Option<&DiagGmm> {
        self.emitters.get(id)
    }

    /// HHEd `MU target`: split every emitter up to `target` components.
    pub fn mix_up(&mut self, target: usize) {
        for g in &mut self.emitters {
            g.mix_up(target);
        }
    }

    /// Compiles an utterance structure into a state graph (see module docs).
    pub fn build_graph(&self, spec: &UtteranceSpec) -> Result<(StateGraph, GraphMap)> {
        if spec.segments.is_empty() {
            return Err(HmmError::EmptyData("utterance without segments"));
        }
        let mut b = GraphBuilder::new();
        let mut infos: Vec<StateInfo> = Vec::new();
        let mut init: Vec<f64> = Vec::new();
        // (source state or utterance start, accumulated log weight)
        let mut frontier: Vec<(Option<usize>, f64)> = vec![(None, 0.0)];
        let log_next = |infos: &Vec<StateInfo>, s: usize| {
            let i = infos[s];
            self.models[i.model].log_next[i.state]
        };
        for (k, seg) in spec.segments.iter().enumerate() {
            if seg.alternatives.is_empty() {
                return Err(HmmError::InvalidSegment {
                    segment: k,
                    reason: "no pronunciation".into(),
                });
            }
            let (lo, hi) = seg.window.unwrap_or(ALWAYS);
            let w = -(seg.alternatives.len() as f64).ln();
            let mut next_frontier = Vec::new();
            for (ai, alt) in seg.alternatives.iter().enumerate() {
                if alt.is_empty() {
                    next_frontier.extend(frontier.iter().map(|&(f, lp)| (f, lp + w)));
                    continue;
                }
                let mut prev_last: Option<usize> = None;
                for (pi, &phone) in alt.iter().enumerate() {
                    let model = self.models.get(phone).ok_or(HmmError::IndexOutOfRange {
                        what: "phone id",
                        index: phone,
                        len: self.models.len(),
                    })?;
                    for (si, &e) in model.emitters.iter().enumerate() {
                        let s = b.add_state(e);
                        init.push(f64::NEG_INFINITY);
                        infos.push(StateInfo {
                            model: phone,
                            state: si,
                            segment: k,
                            alternative: ai,
                            position: pi,
                        });
                        b.set_window(s, lo, hi)?;
                        b.add_arc(s, s, model.log_self[si])?;
                        if si > 0 {
                            b.add_arc(s - 1, s, model.log_next[si - 1])?;
                        } else if let Some(pl) = prev_last {
                            b.add_arc(pl, s, log_next(&infos, pl))?;
                        } else {
                            for &(f, lp) in &frontier {
                                match f {
                                    None => init[s] = log_add(init[s], lp + w),
                                    Some(f) => {
                                        b.add_arc(f, s, lp + w + log_next(&infos, f))?;
                                    }
                                }
                            }
                        }
                    }
                    prev_last = Some(b.n_states() - 1);
                }
                if let Some(pl) = prev_last {
                    next_frontier.push((Some(pl), 0.0));
                }
            }
            frontier = next_frontier;
        }
        if b.n_states() == 0 {
            return Err(HmmError::EmptyData("utterance without phones"));
        }
        let mut exit = vec![f64::NEG_INFINITY; b.n_states()];
        for &(f, lp) in &frontier {
            if let Some(f) = f {
                exit[f] = log_add(exit[f], lp + log_next(&infos, f));
            }
        }
        for (s, (&i, &x)) in init.iter().zip(&exit).enumerate() {
            b.set_initial(s, i)?;
            b.set_final(s, x)?;
        }
        Ok((b.build()?, GraphMap { states: infos }))
    }

    /// Emissions of this set on a row-major `T × dim` feature matrix
    /// (validated: shape and finiteness, errors name the frame).
    pub fn emissions<'a, T: Sample>(
        &'a self,
        features: &'a [T],
    ) -> Result<FeatureEmissions<'a, T>> {
        let n_frames = check_features(features, self.dim, "features")?;
        if n_frames == 0 {
            return Err(HmmError::EmptyData("no frames"));
        }
        Ok(FeatureEmissions {
            set: self,
            features,
            stride: self.dim,
            n_frames,
            dims: None,
        })
    }

    /// Emissions evaluated on the marginal over model dimensions `dims`;
    /// `features` holds `dims.len()` values per frame (e.g. audio-only
    /// decoding with joint audio-visual models).
    pub fn emissions_dims<'a, T: Sample>(
        &'a self,
        features: &'a [T],
        dims: Range<usize>,
    ) -> Result<FeatureEmissions<'a, T>> {
        if dims.start >= dims.end || dims.end > self.dim {
            return Err(HmmError::InvalidParameter(format!(
                "dimension range {dims:?} not within 0..{}",
                self.dim
            )));
        }
        let n_frames = check_features(features, dims.len(), "features")?;
        if n_frames == 0 {
            return Err(HmmError::EmptyData("no frames"));
        }
        Ok(FeatureEmissions {
            set: self,
            features,
            stride: dims.len(),
            n_frames,
            dims: Some(dims),
        })
    }

    /// Forward–backward of one utterance; returns posteriors with the graph
    /// and map they refer to. Retries without beam if the beam lost the path.
    pub fn forward_backward<T: Sample>(
        &self,
        features: &[T],
        spec: &UtteranceSpec,
        opts: &EngineOptions,
    ) -> Result<(Posteriors, StateGraph, GraphMap)> {
        let em = self.emissions(features)?;
        let (graph, map) = self.build_graph(spec)?;
        let post = with_beam_retry(opts, |o| engine::forward_backward(&graph, &em, o))?;
        Ok((post, graph, map))
    }

    /// Viterbi alignment of one utterance (retries without beam on failure).
    pub fn viterbi<T: Sample>(
        &self,
        features: &[T],
        spec: &UtteranceSpec,
        opts: &EngineOptions,
    ) -> Result<(ViterbiPath, GraphMap)> {
        let em = self.emissions(features)?;
        let (graph, map) = self.build_graph(spec)?;
        let path = with_beam_retry(opts, |o| engine::viterbi(&graph, &em, o))?;
        Ok((path, map))
    }

    fn accumulate_one<T: Sample>(
        &self,
        acc: &mut HmmAccumulator,
        utt: &TrainUtterance<'_, T>,
        opts: &TrainOptions,
        scratch: &mut Vec<f64>,
    ) -> Result<()> {
        let (post, graph, map) = self.forward_backward(utt.features, utt.spec, &opts.engine)?;
        let dim = self.dim;
        for t in 0..post.n_frames() {
            let x = &utt.features[t * dim..(t + 1) * dim];
            let (states, gammas) = post.frame(t);
            for (&s, &g) in states.iter().zip(gammas) {
                if g <= opts.min_gamma || g <= 0.0 {
                    continue;
                }
                let e = graph.emission(s as usize);
                acc.gmm[e].add_posterior(&self.emitters[e], x, g, scratch)?;
            }
        }
        for (a, &c) in post.arc_counts().iter().enumerate() {
            if c > 0.0 {
                let arc = graph.arc(a);
                let i = map.states[arc.from];
                acc.trans[i.model][i.state][usize::from(arc.from != arc.to)] += c;
            }
        }
        for &(s, c) in post.exit_counts() {
            let i = map.states[s];
            acc.trans[i.model][i.state][1] += c;
        }
        acc.log_likelihood += post.log_likelihood();
        acc.frames += post.n_frames();
        acc.utterances += 1;
        Ok(())
    }

    /// E-step over a corpus, in parallel and deterministic. Utterances without
    /// a path are listed in [`HmmAccumulator::failed`]; any other error aborts
    /// and names the utterance.
    pub fn accumulate<T: Sample>(
        &self,
        data: &[TrainUtterance<'_, T>],
        opts: &TrainOptions,
    ) -> Result<HmmAccumulator> {
        if data.is_empty() {
            return Err(HmmError::EmptyData("no training utterances"));
        }
        let n_chunks = opts.chunks.clamp(1, data.len());
        let chunk = data.len().div_ceil(n_chunks);
        let parts: Vec<Result<HmmAccumulator>> = data
            .par_chunks(chunk)
            .enumerate()
            .map(|(ci, ch)| {
                let mut acc = HmmAccumulator::new(self);
                let mut scratch = Vec::new();
                for (k, u) in ch.iter().enumerate() {
                    let idx = ci * chunk + k;
                    match self.accumulate_one(&mut acc, u, opts, &mut scratch) {
                        Ok(()) => {}
                        Err(e) if e.is_no_path() => acc.failed.push(idx),
                        Err(e) => return Err(e.in_utterance(idx)),
                    }
                }
                Ok(acc)
            })
            .collect();
        let mut total = HmmAccumulator::new(self);
        for p in parts {
            total.merge(&p?)?;
        }
        Ok(total)
    }

    /// M-step from accumulated statistics.
    pub fn reestimate(
        &mut self,
        acc: &HmmAccumulator,
        floor: &VarianceFloor,
        opts: &TrainOptions,
    ) -> Result<UpdateReport> {
        if acc.gmm.len() != self.emitters.len() || acc.trans.len() != self.models.len() {
            return Err(HmmError::DimensionMismatch {
                what: "accumulator of another HMM set",
                expected: self.emitters.len(),
                got: acc.gmm.len(),
            });
        }
        let mut rep = UpdateReport {
            occupancy: acc.emitter_occupancy(),
            ..Default::default()
        };
        for (g, a) in self.emitters.iter_mut().zip(&acc.gmm) {
            let st = a.update(g, floor, &opts.gmm)?;
            rep.unchanged_emitters += usize::from(st.unchanged);
            rep.dropped_components += st.dropped;
            rep.kept_old_components += st.kept_old;
            rep.floored_values += st.floored;
        }
        if opts.update_transitions {
            let pmin = opts.min_transition_prob.clamp(0.0, 0.5);
            for (m, t) in self.models.iter_mut().zip(&acc.trans) {
                if t.len() != m.n_states() {
                    return Err(HmmError::DimensionMismatch {
                        what: "transition accumulator",
                        expected: m.n_states(),
                        got: t.len(),
                    });
                }
                for (s, &[cs, cn]) in t.iter().enumerate() {
                    let tot = cs + cn;
                    if tot > 0.0 && tot.is_finite() {
                        let p = (cs / tot).clamp(pmin, 1.0 - pmin);
                        m.log_self[s] = p.ln();
                        m.log_next[s] = (1.0 - p).ln();
                    }
                }
            }
        }
        Ok(rep)
    }

    /// Posterior estimate of some dimensions of the observation from state
    /// and mixture posteriors — the building block of Baum–Welch inversion
    /// (re-estimating the missing visual part of a joint audio-visual vector).
    ///
    /// `features` holds, per frame, the model dimensions `obs_dims` (e.g. only
    /// the audio dims, or the full joint vector with the current visual
    /// estimate); `post` / `graph` come from forward–backward on those
    /// features (see [`HmmSet::emissions_dims`]). For each frame and each
    /// target dimension `d` the result is
    ///
    /// * `Σ_{s,m} γ_t(s) P(m | s, o_t) μ_{s,m,d}` (posterior mean), or, with
    ///   `precision_weighted`,
    /// * `Σ γ P μ / σ² ÷ Σ γ P / σ²`, the maximiser over `x_d` of the EM
    ///   auxiliary function `Σ γ_t(s,m) ln N(x; μ_sm, Σ_sm)` — one inversion
    ///   M-step.
    ///
    /// With diagonal covariances, `P(m | s, o_t)` uses the marginal over
    /// `obs_dims`. Returns a row-major `T × target_dims.len()` matrix.
    pub fn estimate_dims<T: Sample>(
        &self,
        post: &Posteriors,
        graph: &StateGraph,
        features: &[T],
        obs_dims: Range<usize>,
        target_dims: Range<usize>,
        precision_weighted: bool,
    ) -> Result<Vec<f64>> {
        for r in [&obs_dims, &target_dims] {
            if r.start >= r.end || r.end > self.dim {
                return Err(HmmError::InvalidParameter(format!(
                    "dimension range {r:?} not within 0..{}",
                    self.dim
                )));
            }
        }
        let stride = obs_dims.len();
        let n_frames = check_features(features, stride, "features")?;
        if n_frames != post.n_frames() {
            return Err(HmmError::DimensionMismatch {
                what: "frames of posteriors vs features",
                expected: n_frames,
                got: post.n_frames(),
            });
        }
        if graph.n_emissions() > self.emitters.len() {
            return Err(HmmError::IndexOutOfRange {
                what: "emission id of graph state",
                index: graph.n_emissions() - 1,
                len: self.emitters.len(),
            });
        }
        let nd = target_dims.len();
        let mut out = vec![0.0; n_frames * nd];
        let mut num = vec![0.0; nd];
        let mut den = vec![0.0; nd];
        let mut scratch = Vec::new();
        for t in 0..n_frames {
            let x = &features[t * stride..(t + 1) * stride];
            num.iter_mut().for_each(|v| *v = 0.0);
            den.iter_mut().for_each(|v| *v = 0.0);
            let (states, gammas) = post.frame(t);
            for (&s, &g) in states.iter().zip(gammas) {
                if s as usize >= graph.n_states() {
                    return Err(HmmError::IndexOutOfRange {
                        what: "posterior state",
                        index: s as usize,
                        len: graph.n_states(),
                    });
                }
                if g <= 0.0 {
                    continue;
                }
                let gmm = &self.emitters[graph.emission(s as usize)];
                scratch.resize(gmm.n_components(), 0.0);
                let total =
                    gmm.component_log_likelihoods_dims(x, obs_dims.clone(), &mut scratch)?;
                if total == f64::NEG_INFINITY {
                    scratch.copy_from_slice(gmm.weights());
                } else {
                    crate::gmm::normalise_posteriors(&mut scratch, total);
                }
                for (m, &p) in scratch.iter().enumerate() {
                    let w = g * p;
                    if w == 0.0 {
                        continue;
                    }
                    let mu = &gmm.mean(m)[target_dims.clone()];
                    if precision_weighted {
                        let iv =
                            &gmm.inv_vars()[m * self.dim..(m + 1) * self.dim][target_dims.clone()];
                        for d in 0..nd {
                            num[d] += w * iv[d] * mu[d];
                            den[d] += w * iv[d];
                        }
                    } else {
                        for d in 0..nd {
                            num[d] += w * mu[d];
                            den[d] += w;
                        }
                    }
                }
            }
            for d in 0..nd {
                out[t * nd + d] = if den[d] > 0.0 { num[d] / den[d] } else { 0.0 };
            }
        }
        Ok(out)
    }

    /// One embedded Baum–Welch iteration (HERest): E-step, then M-step.
    pub fn baum_welch_iteration<T: Sample>(
        &mut self,
        data: &[TrainUtterance<'_, T>],
        floor: &VarianceFloor,
        opts: &TrainOptions,
    ) -> Result<IterationReport> {
        let acc = self.accumulate(data, opts)?;
        if acc.utterances == 0 {
            return Err(HmmError::EmptyData(
                "no training utterance has a path through its graph",
            ));
        }
        let update = self.reestimate(&acc, floor, opts)?;
        Ok(IterationReport {
            log_likelihood: acc.log_likelihood,
            frames: acc.frames,
            utterances: acc.utterances,
            failed: acc.failed,
            update,
        })
    }
}

/// Runs `f` with `opts`; if that fails with no path under a beam, once more
/// without beam: the one rule every beamed search of the project falls back by.
pub fn with_beam_retry<R>(
    opts: &EngineOptions,
    f: impl Fn(&EngineOptions) -> Result<R>,
) -> Result<R> {
    match f(opts) {
        Err(e) if e.is_no_path() && opts.beam.is_some() => f(&EngineOptions::exact()),
        r => r,
    }
}
