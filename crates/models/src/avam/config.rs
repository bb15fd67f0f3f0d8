//! The AVAM's training configuration and its checks.

use super::articulators;
use super::bank::{self, KeySpace};
use super::compile::CompileConfig;
use super::cpd::CpdPrior;
use super::regress::{RegressionConfig, VisualStream};
use crate::error::{ModelError, Result};
use serde::{Deserialize, Serialize};

/// Training configuration of the AVAM.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct AvamConfig {
    /// Mixture components of every audio GMM set (paper: 5).
    pub n_mix_audio: usize,
    /// Mixture components of every visual GMM set (paper: 5).
    pub n_mix_visual: usize,
    /// Parent articulators of the visual stream (indices into Table I, ascending): the
    /// visible ones `[3, 4, 5]` (lipRounding, tongueShow, teethShow) in the paper's Fig. 2b.
    pub visual_parents: Vec<usize>,
    /// What the visual stream is given its parents: the paper's GMM with its own mixture
    /// variable, or a conditional linear Gaussian that also depends on the audio window
    /// ([`super::regress`]). The GMM sets are trained either way (EM uses them, and they give every
    /// configuration its typical mouth, [`super::Avam::visual_mean_of`]).
    pub visual_stream: VisualStream,
    /// A configuration owns a GMM set if it has at least this many (expected) training frames;
    /// otherwise it backs off ([`bank`]).
    pub min_frames_per_set: f64,
    /// A set gets at most one component per this many frames.
    pub min_frames_per_mix: f64,
    /// EM passes after every mixture split.
    pub split_iterations: usize,
    /// Variance floor as a fraction of the global variance (HTK's 0.01).
    pub variance_floor: f64,
    /// Prior of the articulator CPDs.
    pub cpd_prior: CpdPrior,
    /// Prior strength (frames) of the sub-phone state transitions.
    pub loop_prior_strength: f64,
    /// Sub-phone state transitions below this probability are dropped.
    pub min_loop_prob: f64,
    /// EM iterations with hidden articulators and `q` clamped to the labels (0 = supervised
    /// only).
    pub em_iterations: usize,
    /// Articulators may take the canonical values of labels up to this many runs (sub-phone
    /// state segments) away: the reach of lag and lead during EM.
    pub em_context_runs: usize,
    /// At most this many candidate configurations per run during EM.
    pub em_max_configs: usize,
    /// Beam (nats) of the EM forward–backward (`None`: exact).
    pub em_beam: Option<f64>,
    /// The decoding graph.
    pub compile: CompileConfig,
}

impl Default for AvamConfig {
    fn default() -> Self {
        Self {
            n_mix_audio: 5,
            n_mix_visual: 5,
            visual_parents: articulators::VISIBLE.to_vec(),
            visual_stream: VisualStream::Regression(RegressionConfig::default()),
            min_frames_per_set: 50.0,
            min_frames_per_mix: 20.0,
            split_iterations: 3,
            variance_floor: 0.01,
            cpd_prior: CpdPrior::default(),
            loop_prior_strength: 1.0,
            min_loop_prob: 1e-4,
            em_iterations: 2,
            em_context_runs: 3,
            em_max_configs: 64,
            em_beam: Some(30.0),
            compile: CompileConfig::default(),
        }
    }
}

impl AvamConfig {
    /// The structure of the paper's Fig. 2b: the visual GMM sets hang on the visible
    /// articulators only, with their own mixture variable.
    pub fn paper() -> Self {
        Self {
            visual_stream: VisualStream::Mixture,
            ..Self::default()
        }
    }

    pub(crate) fn validate(&self) -> Result<()> {
        let bad = |m: &str| Err(ModelError::Invalid(format!("AVAM config: {m}")));
        if self.n_mix_audio == 0 || self.n_mix_visual == 0 {
            return bad("mixture counts must be > 0");
        }
        KeySpace::new(bank::Stream::Visual, &self.visual_parents)?;
        if let VisualStream::Regression(r) = &self.visual_stream {
            r.validate()?;
        }
        if !(self.min_frames_per_set.is_finite() && self.min_frames_per_set >= 1.0) {
            return bad("min_frames_per_set must be >= 1");
        }
        if !(self.min_frames_per_mix.is_finite() && self.min_frames_per_mix >= 1.0) {
            return bad("min_frames_per_mix must be >= 1");
        }
        if !(self.variance_floor.is_finite() && self.variance_floor >= 0.0) {
            return bad("variance_floor must be >= 0");
        }
        let p = &self.cpd_prior;
        if !(p.strength.is_finite()
            && p.strength > 0.0
            && p.hold > 0.0
            && p.lead > 0.0
            && p.hold + p.lead < 1.0)
        {
            return bad("cpd_prior needs strength > 0, hold > 0, lead > 0, hold + lead < 1");
        }
        if !(self.loop_prior_strength.is_finite() && self.loop_prior_strength > 0.0) {
            return bad("loop_prior_strength must be > 0");
        }
        if !(self.min_loop_prob.is_finite() && (0.0..0.5).contains(&self.min_loop_prob)) {
            return bad("min_loop_prob must be in [0, 0.5)");
        }
        if self.em_max_configs == 0 {
            return bad("em_max_configs must be > 0");
        }
        for b in [self.em_beam, self.compile.beam].into_iter().flatten() {
            if b.is_nan() || b <= 0.0 {
                return bad("beams must be > 0");
            }
        }
        let c = &self.compile;
        if !(c.min_config_share.is_finite()
            && c.min_config_share >= 0.0
            && c.min_config_frames.is_finite()
            && c.min_arc_prob.is_finite()
            && (0.0..1.0).contains(&c.min_arc_prob)
            && c.max_configs_per_q > 0)
        {
            return bad("compile settings out of range");
        }
        Ok(())
    }
}
