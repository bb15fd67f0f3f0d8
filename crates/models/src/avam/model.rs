//! The trained AVAM: its parameters, their serialised form and its checks on load, and the
//! compiled decoding graph (recompiled on demand from the stored training posteriors).

use super::articulators::{ArticulatorMap, Config, N_ARTICULATORS, N_Q};
use super::bank::GmmBank;
use super::compile::{self, CompileConfig};
use super::config::AvamConfig;
use super::cpd::{ArticulatorCpds, PhoneLoop};
use super::regress::{VisualRegression, VisualStream};
use super::view::{View, VisualSets};
use crate::clg::Precisions;
use crate::data::{AUDIO_DIM, VISUAL_DIM};
use crate::error::{ModelError, Result};
use crate::packed::Packed;
use mouthsync_hmm::EngineOptions;
use serde::{Deserialize, Serialize};

/// What training did.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct AvamReport {
    /// Training frames.
    pub n_frames: usize,
    /// Audio GMM sets (configurations with their own set).
    pub n_audio_sets: usize,
    /// Visual GMM sets.
    pub n_visual_sets: usize,
    /// Sets of the CLG visual stream (0 for the paper's mixture stream).
    pub n_regression_sets: usize,
    /// Audio / visual sets after the supervised stage, before EM.
    pub n_audio_sets_supervised: usize,
    pub n_visual_sets_supervised: usize,
    /// Average log-likelihood per frame of every EM iteration (clamped `q`).
    pub em_log_likelihood_per_frame: Vec<f64>,
    /// Expected fraction of frames where at least one articulator is off its canonical value,
    /// per EM iteration (the asynchrony actually used).
    pub off_canonical_fraction: Vec<f64>,
    /// Same, per articulator, in the last EM iteration.
    pub off_canonical_per_articulator: [f64; N_ARTICULATORS],
    /// Phones with no training frame (their states use the canonical configuration).
    pub unseen_phones: Vec<String>,
    /// Decoding graph size.
    pub n_states: usize,
    pub n_arcs: usize,
    pub n_emitters: usize,
    /// Wall-clock training time.
    pub seconds: f64,
}

/// Serialised form of [`Avam`].
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub(super) struct AvamData {
    pub(super) config: AvamConfig,
    pub(super) map: ArticulatorMap,
    pub(super) cpds: ArticulatorCpds,
    pub(super) phone_loop: PhoneLoop,
    pub(super) audio: GmmBank,
    pub(super) visual: GmmBank,
    /// The CLG visual stream, if the structure has one (then the emitters' visual sets are
    /// its sets, not the GMM bank's).
    pub(super) regression: Option<VisualRegression>,
    /// Training posterior occupancy of (q, configuration), sparse per q.
    pub(super) occupancy: Vec<Vec<(u16, f64)>>,
    pub(super) view: View,
    pub(super) visual_mean: Vec<f64>,
    pub(super) visual_min: Vec<f64>,
    pub(super) visual_max: Vec<f64>,
    pub(super) report: AvamReport,
}

/// A trained audio-visual articulatory model with its compiled decoding graph.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "AvamData", into = "AvamData")]
pub struct Avam {
    pub(super) d: AvamData,
    /// Packed copies of the GMM sets for fast evaluation (derived, not serialised): the audio
    /// sets of the model's own decoding graph in its slot order, and the visual bank.
    pub(super) ap: Packed,
    pub(super) vp: Packed,
    /// The regression's sets' Gaussians given their means (derived).
    pub(super) rp: Option<Precisions>,
}

impl From<Avam> for AvamData {
    fn from(a: Avam) -> Self {
        a.d
    }
}

impl TryFrom<AvamData> for Avam {
    type Error = ModelError;
    fn try_from(d: AvamData) -> Result<Self> {
        d.config.validate()?;
        d.map.validate()?;
        d.cpds.validate()?;
        d.phone_loop.validate()?;
        d.audio.validate(AUDIO_DIM)?;
        d.visual.validate(VISUAL_DIM)?;
        match (&d.config.visual_stream, &d.regression) {
            (VisualStream::Mixture, None) => {}
            (VisualStream::Regression(c), Some(r)) if c == r.config() => {
                r.validate()?;
                if r.space().parents() != *c.parents.as_ref().unwrap_or(&d.config.visual_parents) {
                    return Err(ModelError::Invalid(
                        "AVAM visual regression parents differ from the config".into(),
                    ));
                }
            }
            _ => {
                return Err(ModelError::Invalid(
                    "AVAM visual stream and its parameters disagree".into(),
                ))
            }
        }
        d.view
            .validate(&d.audio, &VisualSets::of(&d.visual, d.regression.as_ref()))?;
        if d.visual_mean.len() != VISUAL_DIM
            || d.visual_min.len() != VISUAL_DIM
            || d.visual_max.len() != VISUAL_DIM
            || d.occupancy.len() != N_Q
        {
            return Err(ModelError::Invalid("AVAM visual statistics".into()));
        }
        let ap = d.view.audio_slots(&d.audio);
        let vp = d.visual.packed(VISUAL_DIM);
        let rp = d.regression.as_ref().map(|r| r.tables().precisions());
        Ok(Avam { d, ap, vp, rp })
    }
}

impl Avam {
    /// The training configuration.
    pub fn config(&self) -> &AvamConfig {
        &self.d.config
    }
    /// The phone-state → articulator mapping.
    pub fn mapping(&self) -> &ArticulatorMap {
        &self.d.map
    }
    /// The articulator CPDs.
    pub fn cpds(&self) -> &ArticulatorCpds {
        &self.d.cpds
    }
    /// The sub-phone state dynamics.
    pub fn phone_loop(&self) -> &PhoneLoop {
        &self.d.phone_loop
    }
    /// The audio GMM sets (keyed by full configuration).
    pub fn audio_bank(&self) -> &GmmBank {
        &self.d.audio
    }
    /// The visual GMM sets (keyed by visible configuration).
    pub fn visual_bank(&self) -> &GmmBank {
        &self.d.visual
    }
    /// The CLG visual stream, if the model's structure has one.
    pub fn visual_regression(&self) -> Option<&VisualRegression> {
        self.d.regression.as_ref()
    }
    /// What training did.
    pub fn report(&self) -> &AvamReport {
        &self.d.report
    }
    /// Per-dimension minimum and maximum of the training visual parameters (the PNME
    /// normalisation of eq. 9).
    pub fn visual_range(&self) -> (&[f64], &[f64]) {
        (&self.d.visual_min, &self.d.visual_max)
    }
    /// Engine options recommended for inversion with [`Avam::graph`] (its beam).
    pub fn engine_options(&self) -> EngineOptions {
        EngineOptions {
            beam: self.d.config.compile.beam,
        }
    }
    /// Configuration of emitter `e`.
    pub fn emitter_config(&self, e: usize) -> Option<Config> {
        Config::from_index(*self.d.view.emitters.get(e)? as usize)
    }
    /// The configurations the decoding graph keeps for `q`.
    pub fn configs_of(&self, q: usize) -> Vec<Config> {
        let v = &self.d.view;
        (0..v.state_q.len())
            .filter(|&s| v.state_q[s] as usize == q)
            .filter_map(|s| Config::from_index(v.state_config[s] as usize))
            .collect()
    }
    /// Mean of the visual GMM used by a configuration (the mixture's weighted mean).
    pub fn visual_mean_of(&self, config: &Config) -> Option<Vec<f64>> {
        let g = self.d.visual.gmm(self.d.visual.key(config))?;
        let mut m = vec![0.0; VISUAL_DIM];
        for (k, &w) in g.weights().iter().enumerate() {
            for (o, &x) in m.iter_mut().zip(g.mean(k)) {
                *o += w * x;
            }
        }
        Some(m)
    }

    /// Recompiles the decoding graph with other settings (graph size against speed), from the
    /// training posteriors stored in the model; no retraining.
    pub fn recompile(&mut self, cfg: &CompileConfig) -> Result<()> {
        let mut c = self.d.config.clone();
        c.compile = cfg.clone();
        c.validate()?;
        let kept = compile::kept_configs(
            &self.d.map,
            &self.d.cpds,
            &self.d.phone_loop,
            &self.d.occupancy,
            cfg,
        );
        let pg =
            compile::compile_decoder(&self.d.map, &self.d.cpds, &self.d.phone_loop, &kept, cfg)?;
        self.d.view = View::new(
            pg,
            &self.d.audio,
            &VisualSets::of(&self.d.visual, self.d.regression.as_ref()),
        )?;
        self.d.config = c;
        self.d.report.n_states = self.d.view.graph.n_states();
        self.d.report.n_arcs = self.d.view.graph.n_arcs();
        self.d.report.n_emitters = self.d.view.emitters.len();
        Ok(())
    }
}
